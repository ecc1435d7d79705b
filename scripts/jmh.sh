#!/usr/bin/env bash
# Runs the benchmarks of src/jmh/java (compiled with the test sources, see pom.xml).
# Arguments go to JMH, e.g.
#   scripts/jmh.sh KernelBenchmark -prof gc
#   scripts/jmh.sh 'KernelBenchmark.shade.*' -p form=sphere
#   scripts/jmh.sh KernelBenchmark -f 0 -wi 0 -i 1 -r 100ms     (a quick smoke run)
# or, with --main, to a benchmark that is a plain program rather than JMH:
#   scripts/jmh.sh --main org.raja.form.TorusSolverBenchmark [W H RUNS]
# KernelBenchmark reads ../shared/scenes/original/transparency.raj (override: RAJA_SHARED=DIR).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mvn -q -B test-compile
cpfile="$(mktemp)"
trap 'rm -f "$cpfile"' EXIT
mvn -q -B dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile="$cpfile" >/dev/null
cp="$(cat "$cpfile")"
main=org.openjdk.jmh.Main
if [[ "${1:-}" == "--main" ]]; then
    main="${2:?--main needs a class name}"
    shift 2
fi
java -Draja.shared="${RAJA_SHARED:-$here/../shared}" -cp "target/test-classes:target/classes:$cp" \
    "$main" "$@"
