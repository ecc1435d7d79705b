#!/usr/bin/env bash
# Runs the JMH benchmarks of src/test/java/org/raja/bench. Arguments go to JMH, e.g.
#   scripts/jmh.sh KernelBenchmark -prof gc
#   scripts/jmh.sh 'KernelBenchmark.shade.*' -p form=sphere
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mvn -q -B test-compile
cpfile="$(mktemp)"
trap 'rm -f "$cpfile"' EXIT
mvn -q -B dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile="$cpfile" >/dev/null
cp="$(cat "$cpfile")"
java -Draja.shared="${RAJA_SHARED:-$here/../shared}" -cp "target/test-classes:target/classes:$cp" \
    org.openjdk.jmh.Main "$@"
