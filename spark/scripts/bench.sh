#!/usr/bin/env bash
# Times one render of a scene: raja render, the Spark job in local[N], or the Spark job in
# local-cluster[E,1,1024] (E executor JVMs of one core each), and checks that the PNG is the
# one raja render writes. Run from the repository root after
#   mvn -B -q install -DskipTests && mvn -B -q package -DskipTests -f spark/pom.xml
# Usage: spark/scripts/bench.sh raja|local|cluster N SCENE WxH LEVEL
# (N: threads of raja render, task threads of local[N], executors of local-cluster).
# Prints: MODE N SIZE wall-seconds [job-seconds] identical|DIFFERENT
set -euo pipefail
mode=$1; n=$2; scene=$3; size=$4; level=$5
root=$(pwd)
work=${TMPDIR:-/tmp}/raja-bench; mkdir -p "$work"
cli=target/raja-0.5.0-SNAPSHOT-cli.jar
ref="$work/ref-$(basename "$scene" .raj)-$size-a$level.png"
if [ ! -f "$ref" ]; then
  java -jar "$cli" render "$scene" -q -r "$size" -a "$level" -o "$ref"
fi
cp_file=spark/target/bench-classpath.txt
if [ ! -f "$cp_file" ]; then
  mvn -B -q -o -f spark/pom.xml dependency:build-classpath -Dmdep.outputFile="$root/$cp_file" -Dmdep.includeScope=test >/dev/null
fi
# the library of this checkout, not the one in ~/.m2 (which another checkout may install over)
cp="$root/spark/target/classes:$(sed "s#[^:]*/org/raja/raja/[^:]*/raja-[^:/]*\.jar#$root/target/raja-0.5.0-SNAPSHOT.jar#" "$cp_file")"
opens=$(sed -n 's:.*<spark.java17.opens>\(.*\)</spark.java17.opens>.*:\1:p' spark/pom.xml)
out="$work/out-$mode-$n.png"; rm -f "$out"
log="$work/log-$mode-$n.txt"
t0=$(date +%s.%N)
case $mode in
  raja) java -jar "$cli" render "$scene" -q -r "$size" -a "$level" --threads "$n" -o "$out" 2>"$log" ;;
  local) java $opens -Xss16m -cp "$cp" -Dspark.master="local[$n]" -Dspark.ui.enabled=false \
           org.raja.spark.SparkRender "$scene" -r "$size" -a "$level" -o "$out" 2>"$log" ;;
  cluster) mkdir -p "$work/spark-home/jars"
           SPARK_HOME="$work/spark-home" SPARK_SCALA_VERSION=2.12 java $opens -Xss16m -cp "$cp" \
             -Dspark.master="local-cluster[$n,1,1024]" -Dspark.ui.enabled=false -Dspark.executor.memory=768m \
             -Dspark.executor.extraClassPath="$cp" -Dspark.executor.extraJavaOptions=-Xss16m \
             org.raja.spark.SparkRender "$scene" -r "$size" -a "$level" -o "$out" 2>"$log" ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
t1=$(date +%s.%N)
job=$(sed -n 's/.*tasks, \([0-9.]*\) s).*/\1/p' "$log" | tail -1)
same=DIFFERENT; cmp -s "$ref" "$out" && same=identical
printf '%s %s %s %.1f %s %s\n' "$mode" "$n" "$size" "$(echo "$t1 - $t0" | bc)" "${job:--}" "$same"
