#!/usr/bin/env bash
# Renders the benchmark workloads of docs/performance.md with the Raja command line and,
# when POV-Ray is installed, the same workloads with POV-Ray, in one run; prints medians
# and ratios.
# Whole process times (JVM start included), as the original's figures were measured.
#
# Usage: scripts/bench.sh [-n REPEATS] [--quick] [--grid-max N]
#   REPEATS  runs per workload (default 5); the median is reported
#   --quick  small subset (for a smoke test)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${RAJA_SHARED:-$here/../shared}"
repeats=5
quick=0
gridmax=1000
while [ $# -gt 0 ]; do
  case "$1" in
    -n) repeats="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    --grid-max) gridmax="$2"; shift 2 ;;
    *) echo "usage: $0 [-n REPEATS] [--quick] [--grid-max N]" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$here/raja" --version >/dev/null   # builds the jar if needed
jar="$(ls "$here"/target/raja-*-cli.jar | head -n 1)"

# time_cmd LABEL CMD... : runs CMD $repeats times, records wall seconds and peak RSS (KB)
results="$work/results.tsv"
: > "$results"
time_cmd() {
  local label="$1"; shift
  for _ in $(seq "$repeats"); do
    /usr/bin/time -f "%e %M" -o "$work/t" "$@" >/dev/null 2>"$work/err" || { echo "FAILED: $label" >&2; cat "$work/err" >&2; return 1; }
    read -r secs kb < "$work/t"
    printf '%s\t%s\t%s\n' "$label" "$secs" "$kb" >> "$results"
  done
}

# /usr/bin/time runs programs, not shell functions: spell the command out.
# As a user runs it: through the launcher (its Java 25 AOT cache, or AppCDS on Java 17).
export RAJA_JAVA_OPTS="${RAJA_JAVA_OPTS:--Xmx4g}"
raja=("$here/raja" render -q -d 5) # the original's depth; -a 1 below: its one ray per pixel
plain=(java $RAJA_JAVA_OPTS -jar "$jar" render -q -d 5) # the jar alone, on the default java

tr="$shared/scenes/original/transparency.raj"
time_cmd "raja transparency 1920x1440 a2" "${raja[@]}" "$tr" -r 1920x1440 -a 2 -o "$work/a.png"
time_cmd "raja transparency 1920x1440" "${raja[@]}" "$tr" -r 1920x1440 -a 1 -o "$work/a.png"
time_cmd "raja transparency 1920x1440 (java -jar)" "${plain[@]}" "$tr" -r 1920x1440 -a 1 -o "$work/a.png"
time_cmd "raja transparency 1280x960" "${raja[@]}" "$tr" -r 1280x960 -a 1 -o "$work/a.png"
time_cmd "raja transparency 1920x1440 threads1" "${raja[@]}" "$tr" -r 1920x1440 -a 1 --threads 1 -o "$work/a.png"
time_cmd "raja transparency 1920x1440 threads2" "${raja[@]}" "$tr" -r 1920x1440 -a 1 --threads 2 -o "$work/a.png"

# The README's first render, through the launcher (its AOT cache or AppCDS archive, the
# defaults), and the adaptive sampler against the grid at the same level (ratio below).
time_cmd "readme first render (launcher, defaults)" "$here/raja" render "$here/scenes/nested-glass.raj" -q -o "$work/n.png"

# The launcher on each Java against the jar alone on the same Java, alternated run by run
# (a slow minute of the machine then hits all three alike): the README's scene (CSG,
# nested dielectrics), the CSG showcase and spheres. The Java 17 launcher (RAJA_JDKS=none:
# its AppCDS archive) once made the README's render 4x slower than `java -jar` (issue 29).
# Ratios below: launcher / java -jar on Java 17, at most 1.
java17="$(command -v java)"
launch17=(env RAJA_JDKS=none JAVA_HOME= "$here/raja" render -q)
launch25=(env JAVA_HOME= "$here/raja" render -q)
jar17=("$java17" $RAJA_JAVA_OPTS -jar "$jar" render -q)
RAJA_JDKS=none JAVA_HOME= "$here/raja" --version >/dev/null    # builds the Java 17 archive once
alt_scenes=("readme:$here/scenes/nested-glass.raj:" "csg-showcase:$here/scenes/csg-showcase.raj:" "transparency 960x720:$tr:-r 960x720")
for _ in $(seq "$repeats"); do
  for entry in "${alt_scenes[@]}"; do
    name="${entry%%:*}"; rest="${entry#*:}"; file="${rest%%:*}"; extra="${rest#*:}"
    for who in "launcher java17" "java -jar java17" "launcher java25"; do
      case "$who" in
        "launcher java17") cmd=("${launch17[@]}") ;;
        "java -jar java17") cmd=("${jar17[@]}") ;;
        *) cmd=("${launch25[@]}") ;;
      esac
      saved="$repeats"; repeats=1
      # shellcheck disable=SC2086
      time_cmd "$name: $who" "${cmd[@]}" "$file" $extra -o "$work/l.png"
      repeats="$saved"
    done
  done
done
csg="$shared/scenes/original/csg.raj"
time_cmd "csg 640x480 adaptive -a 4" "${raja[@]}" "$csg" -r 640x480 --sampler adaptive -a 4 -o "$work/c.png"
time_cmd "csg 640x480 grid -a 4" "${raja[@]}" "$csg" -r 640x480 --sampler grid -a 4 -o "$work/c.png"

# The scenes users write: CSG and nested dielectrics with priorities, 640x480, one ray per
# pixel, Raja's default depth 8, beside their POV-Ray twins (scripts/twins/*.pov: same
# geometry, camera, lights, indices and depth; textures approximated, priorities modelled;
# each file's header says what matches). Times and ray counts are compared, not pixels.
for scene in nested-glass csg-showcase; do
  time_cmd "raja $scene 640x480 d8" "$here/raja" render -q -d 8 --sampler basic "$here/scenes/$scene.raj" \
    -r 640x480 -o "$work/u.png"
done

sizes="10 32 100 300 1000"
[ "$quick" = 1 ] && sizes="10 100"
for n in $sizes; do
  [ "$n" -gt "$gridmax" ] && continue
  python3 "$shared/bench/gen_grid.py" "$n" > "$work/grid$n.raj"
  time_cmd "raja grid N=$n 320x240" "${raja[@]}" "$work/grid$n.raj" -r 320x240 -a 1 -o "$work/g.png"
done

# Reading big scene files: the "read" phase of --stats (one streaming pass: parse, bind, indexes)
# on the 300x300 grid file, as MB/s of file; a tiny image so that the read is most of the run.
readrates="$work/read.tsv"
: > "$readrates"
if [ "$gridmax" -ge 300 ]; then
  [ -f "$work/grid300.raj" ] || python3 "$shared/bench/gen_grid.py" 300 > "$work/grid300.raj"
  bytes="$(stat -c %s "$work/grid300.raj")"
  for _ in $(seq "$repeats"); do
    "${raja[@]}" "$work/grid300.raj" -r 8x6 -a 1 --stats -o "$work/g.png" 2>"$work/stats" >/dev/null
    secs="$(awk '$1 == "read" { print $2 }' "$work/stats")"
    printf '%s\t%s\n' "$bytes" "$secs" >> "$readrates"
  done
fi

if command -v povray >/dev/null 2>&1; then
  pov=(povray -D +WT2 -GA +FN)
  cp "$shared/bench/transparency.pov" "$work/"
  time_cmd "povray transparency 1920x1440" "${pov[@]}" "+I$work/transparency.pov" "+O$work/p.png" +W1920 +H1440
  time_cmd "povray transparency 1920x1440 a2" "${pov[@]}" "+I$work/transparency.pov" "+O$work/p.png" +W1920 +H1440 +A0.0 +AM1 +R2
  for scene in nested-glass csg-showcase; do
    cp "$here/scripts/twins/$scene.pov" "$work/"
    time_cmd "povray $scene 640x480 d8" "${pov[@]}" "+I$work/$scene.pov" "+O$work/p.png" +W640 +H480 -A
  done
  for n in $sizes; do
    [ "$n" -gt "$gridmax" ] && continue
    [ "$n" -gt 300 ] && continue
    python3 "$shared/bench/gen_grid_pov.py" "$n" > "$work/grid$n.pov"
    time_cmd "povray grid N=$n 320x240" "${pov[@]}" "+I$work/grid$n.pov" "+O$work/p.png" +W320 +H240
  done
else
  echo "(POV-Ray not installed: apt-get install povray for the side-by-side figures)" >&2
fi

python3 - "$results" "$repeats" "$readrates" <<'PY'
import sys, statistics, collections
rows = collections.OrderedDict()
for line in open(sys.argv[1]):
    label, secs, kb = line.rstrip('\n').split('\t')
    rows.setdefault(label, []).append((float(secs), int(kb)))
med = {k: statistics.median(s for s, _ in v) for k, v in rows.items()}
peak = {k: max(m for _, m in v) for k, v in rows.items()}
# The original Raja on this machine kind (docs/original.md, "Measured on the original").
original = {"raja transparency 1920x1440 a2": 23.0, "raja transparency 1920x1440": 7.7,
            "raja transparency 1280x960": 4.3, "raja grid N=10 320x240": 1.1,
            "raja grid N=32 320x240": 2.7, "raja grid N=100 320x240": 46.0}
print(f"{'workload':40} {'median s':>9} {'min s':>7} {'max s':>7} {'peak MB':>8}  vs original  vs POV-Ray")
for k, v in rows.items():
    secs = [s for s, _ in v]
    o = original.get(k)
    p = med.get(k.replace("raja ", "povray ", 1))
    ro = f"{o / med[k]:9.1f}x" if o else " " * 10
    rp = f"{p / med[k]:9.2f}x" if p and k.startswith("raja") else ""
    print(f"{k:40} {med[k]:9.3f} {min(secs):7.3f} {max(secs):7.3f} {peak[k] / 1024:8.0f}  {ro}  {rp}")
t1 = med.get("raja transparency 1920x1440 threads1"); t2 = med.get("raja transparency 1920x1440 threads2")
if t1 and t2:
    print(f"speed-up from 1 to 2 threads (whole process): {t1 / t2:.2f}x")
g10 = med.get("raja grid N=10 320x240"); g100 = med.get("raja grid N=100 320x240")
if g10 and g100:
    print(f"grid N=100 / N=10 time ratio: {g100 / g10:.2f}")
p10 = med.get("povray grid N=10 320x240"); p100 = med.get("povray grid N=100 320x240")
if p10 and p100:
    print(f"POV-Ray grid N=100 / N=10 time ratio: {p100 / p10:.2f}")
reads = [line.split('\t') for line in open(sys.argv[3]) if line.strip()]
if reads:
    rates = [int(b) / 1e6 / float(t) for b, t in reads if float(t) > 0]
    print(f"read of the 300x300 grid file ({int(reads[0][0]) / 1e6:.1f} MB, --stats 'read'): median "
          f"{statistics.median(rates):.1f} MB/s (min {min(rates):.1f}, max {max(rates):.1f})")
for scene in ("readme", "csg-showcase", "transparency 960x720"):
    l17 = med.get(f"{scene}: launcher java17"); j17 = med.get(f"{scene}: java -jar java17")
    l25 = med.get(f"{scene}: launcher java25")
    if l17 and j17:
        extra = f", launcher on Java 25 / java -jar on 17: {l25 / j17:.2f}" if l25 else ""
        print(f"{scene}: launcher / java -jar on Java 17: {l17 / j17:.2f} (at most 1 wanted){extra}")
ad = med.get("csg 640x480 adaptive -a 4"); gr = med.get("csg 640x480 grid -a 4")
if ad and gr:
    print(f"csg 640x480, adaptive -a 4 / grid -a 4 time ratio (whole processes): {ad / gr:.2f}")
print(f"({sys.argv[2]} runs each; ratios are median against median)")
PY
