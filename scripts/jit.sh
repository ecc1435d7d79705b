#!/usr/bin/env bash
# Where a process's JIT time goes: runs one ./raja command (its AOT cache, its flags) with JFR
# recording every compilation and deoptimisation, then prints the compile time per tier, the
# longest compilations and the deoptimisations of Raja's own code. The launcher's
# dontinline of the scene reader and the choice of its training render came from this.
#
# Usage: scripts/jit.sh [-n TOP] RAJA-ARGS...   e.g. scripts/jit.sh render scenes/nested-glass.raj -q -o /tmp/n.png
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
top=15
if [ "${1:-}" = -n ]; then top="$2"; shift 2; fi
[ $# -gt 0 ] || { echo "usage: $0 [-n TOP] RAJA-ARGS..." >&2; exit 2; }
jfr="$(ls /usr/lib/jvm/*25*/bin/jfr 2>/dev/null | head -n 1 || true)"
[ -n "$jfr" ] || jfr="$(command -v jfr)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
rec="-XX:StartFlightRecording:filename=$work/jit.jfr,settings=none,+jdk.Compilation#enabled=true"
rec="$rec,+jdk.Compilation#threshold=0ms,+jdk.Deoptimization#enabled=true,+jdk.Deoptimization#stackTrace=false"
RAJA_JAVA_OPTS="${RAJA_JAVA_OPTS:--Xmx4g} $rec -Xlog:jfr*=off" "$here/raja" "$@" >/dev/null
"$jfr" print --events jdk.Compilation,jdk.Deoptimization "$work/jit.jfr" | python3 -c '
import re, sys, collections
top = int(sys.argv[1])
events, cur = [], None
for line in sys.stdin:
    line = line.strip()
    if line.startswith("jdk.Compilation") or line.startswith("jdk.Deoptimization"):
        cur = {"event": line.split()[0]}
        events.append(cur)
        continue
    m = re.match(r"(\w+) = (.*)", line)
    if m and cur is not None:
        cur[m.group(1)] = m.group(2)
def ms(d):
    v, u = d.split()[0], d.split()[1]
    return float(v.replace(",", "")) * {"s": 1000, "ms": 1, "us": 0.001, "ns": 1e-6}.get(u, 1)
comp = [e for e in events if e["event"] == "jdk.Compilation"]
per = collections.Counter()
for e in comp:
    per["C1 tiers 1-3" if e.get("compileLevel") in ("1", "2", "3") else "C2 (tier 4)"] += ms(e.get("duration", "0 ms"))
print("compile time: " + ", ".join(f"{k} {v:.0f} ms" for k, v in sorted(per.items())))
print(f"longest compilations (of {len(comp)}):")
for e in sorted(comp, key=lambda e: -ms(e.get("duration", "0 ms")))[:top]:
    osr = " OSR" if e.get("isOsr") == "true" else ""
    d, lvl, m, size = ms(e["duration"]), e.get("compileLevel"), e.get("method"), e.get("codeSize")
    print(f"  {d:7.1f} ms  tier {lvl}{osr}  {m}  ({size} of code)")
deopt = collections.Counter((e.get("method"), e.get("lineNumber"), e.get("reason"))
                            for e in events if e["event"] == "jdk.Deoptimization" and "org.raja" in e.get("method", ""))
print(f"deoptimisations in org.raja ({sum(deopt.values())}):")
for (m, line, why), n in deopt.most_common(top):
    print(f"  {n:4d}  {m} line {line}: {why}")
' "$top"
