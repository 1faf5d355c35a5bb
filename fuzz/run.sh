#!/usr/bin/env bash
# Runs the scenario fuzzer for SECONDS over a seed corpus of the reproducers (fuzz/corpus) and
# every example scenario, and prints its executions. Fails on any finding: libFuzzer then
# leaves the input as crash-*/timeout-*/oom-* in the work folder (add it to fuzz/corpus once
# fixed). Usage: fuzz/run.sh FUZZER SECONDS WORK_DIR
set -euo pipefail
fuzzer=$(realpath "$1") seconds=$2 work=$3
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work/corpus" "$work/seeds"
work=$(cd "$work" && pwd)  # absolute: the fuzzer runs inside it
cp "$root"/fuzz/corpus/* "$work/seeds/"
for f in $(cd "$root/examples" && find . -name '*.yaml'); do cp "$root/examples/$f" "$work/seeds/${f//\//_}"; done
cd "$work"
# -timeout: a parse longer than 10 s is a hang; -rss_limit_mb: a parse that grows past 2 GB is
# unbounded memory (both count as findings)
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -dict="$root/fuzz/scenario.dict" -print_final_stats=1 -artifact_prefix="$work/" \
  corpus seeds 2> fuzz.log || { tail -n 60 fuzz.log; echo "fuzz: FINDING (see $work)"; exit 1; }
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' fuzz.log)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' fuzz.log)
echo "fuzz OK: $runs executions in $seconds s ($rate per second), $(ls corpus | wc -l) inputs in the corpus"
