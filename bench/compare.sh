#!/usr/bin/env bash
# Interleaved A/B timing of two sepdyn_bench binaries on one core: this machine's speed drifts
# by up to 30 % between minutes, so the two are run in alternating rounds and each benchmark's
# best (least disturbed) CPU time is reported.
#   bench/compare.sh OLD_BINARY NEW_BINARY [ROUNDS=5] [FILTER=Rhs]
# One benchmark family per call (Google Benchmark's CSV header is set by the first family).
set -euo pipefail
old=$1 new=$2 rounds=${3:-5} filter=${4:-Rhs}
for _ in $(seq 1 "$rounds"); do
  for b in "$old" "$new"; do
    taskset -c 1 "$b" --benchmark_filter="$filter" --benchmark_min_time=0.2 \
      --benchmark_format=csv 2>/dev/null |
      awk -F, -v b="$b" 'NR > 1 { n = $1; gsub(/"/, "", n); print b, n, $4, $5 }'
  done
done | awk '{ k = $1 " " $2; if (!(k in m) || $3 < m[k]) { m[k] = $3; u[k] = $4 } }
            END { for (k in m) printf "%s %.4g %s\n", k, m[k], u[k] }' | sort -k2,2 -k1,1
