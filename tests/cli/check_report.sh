#!/usr/bin/env bash
# Opens a report.html in headless Chromium and checks the page's self-test: three plots holding
# every sample of the run, an animation that advances, and no console errors.
#   check_report.sh SEPDYN CHROMIUM WORKDIR
set -euo pipefail
sepdyn=$1 chromium=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$sepdyn" run -q -o "$work/run" > /dev/null
samples=$(($(wc -l < "$work/run/timeseries.csv") - 1))
dom=$(timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$work/profile" --virtual-time-budget=5000 --dump-dom "file://$work/run/report.html" 2>/dev/null)
selftest=$(printf '%s' "$dom" | grep -o 'data-selftest="[^"]*"' | sed -e 's/^data-selftest="//' -e 's/"$//' -e 's/&quot;/"/g')
echo "self-test: $selftest"
[ -n "$selftest" ] || { echo "FAIL: the page did not run its self-test"; exit 1; }
expect() { printf '%s' "$selftest" | grep -q -- "$1" || { echo "FAIL: expected $1"; exit 1; }; }
expect '"plots":3'
expect "\"points\":\[$samples,$samples,$samples\]"
expect '"advanced":true'
expect '"errors":\[\]'
echo "report OK ($samples samples)"
