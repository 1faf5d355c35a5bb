#!/usr/bin/env bash
# Opens report.html pages in headless Chromium and checks their self-tests: three plots holding
# every sample of the run and a fourth of the signal picker's choice, which the picker switches;
# PNG and SVG exports that make images; an animation that advances and moves the plots' time
# cursor; a world view that turns with the platform; no console errors; screenshots of each page
# kind that are not blank; a sweep's heat map and scatter. For the report of `sepdyn analyze`, the
# eigenvalue map and the basin map with the Lyapunov estimate drawn, and a root locus along a
# parameter; for a deck, the motion sickness dose and the interruptions; for `sepdyn report` over
# two runs, every plot with both runs' series.
#   check_report.sh SEPDYN CHROMIUM WORKDIR
set -euo pipefail
sepdyn=$1 chromium=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$sepdyn" run -q -o "$work/run" > /dev/null
samples=$(($(wc -l < "$work/run/timeseries.csv") - 1))
selftest_of() {
  local dom
  dom=$(timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" --virtual-time-budget=5000 --dump-dom "file://$1" 2>/dev/null)
  printf '%s' "$dom" | grep -o 'data-selftest="[^"]*"' | sed -e 's/^data-selftest="//' -e 's/"$//' -e 's/&quot;/"/g'
}
# a screenshot of the page's first screen: the share of its pixels that are not blank (white or
# near it), read by Pillow. A blank page reads below 0.005, so the check can fail.
inked_screenshot() {
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" --window-size=1200,1000 --virtual-time-budget=5000 \
    --screenshot="$work/shot.png" "file://$1" > /dev/null 2>&1
  /usr/bin/python3 -c '
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("L")
print(round(sum(1 for v in im.getdata() if v < 235) / (im.width * im.height), 4))' "$work/shot.png"
}
screenshot_check() {
  local share
  share=$(inked_screenshot "$1")
  echo "screenshot of $(basename "$(dirname "$1")")/$(basename "$1"): $share of its pixels drawn"
  awk -v s="$share" -v lo="$2" 'BEGIN { exit !(s >= lo) }' || { echo "FAIL: the screenshot of $1 is blank ($share < $2)"; exit 1; }
}
printf '<!DOCTYPE html><html><body></body></html>' > "$work/blank.html"
blank=$(inked_screenshot "$work/blank.html")
awk -v s="$blank" 'BEGIN { exit !(s < 0.005) }' || { echo "FAIL: a blank page reads $blank"; exit 1; }
screenshot_check "$work/run/report.html" 0.03
selftest=$(selftest_of "$work/run/report.html")
echo "self-test: $selftest"
[ -n "$selftest" ] || { echo "FAIL: the page did not run its self-test"; exit 1; }
expect() { printf '%s' "$selftest" | grep -q -- "$1" || { echo "FAIL: expected $1"; exit 1; }; }
expect '"plots":4'
expect '"runs":1'
expect "\"points\":\[$samples,$samples,$samples,$samples\]"
expect '"series":\[3,4,3,1\]'
expect '"switched":true'
expect '"exports":{"png":true,"svg":true}'
expect '"cursorLinked":true'
# the canvases are drawn on: at least 1 % of their pixels inked
printf '%s' "$selftest" | grep -o '"inked":[0-9.]*' | awk -F: '{ exit !($2 >= 0.01) }' \
  || { echo "FAIL: the page's canvases are blank"; exit 1; }

expect '"advanced":true'
# the world view beside the platform's frame: drawn, and from above turning with the spin (case 1
# spins the platform at 1 rad/s)
expect '"fromAbove":true,"turns":true'
printf '%s' "$selftest" | grep -o '"world":{"inked":[0-9.]*' | awk -F: '{ exit !($3 >= 0.005) }' \
  || { echo "FAIL: the world view is blank"; exit 1; }
expect '"errors":\[\]'
expect '"analysis":{"eigenvalues":0,"cells":0,"trace":0,"locus":0}'
# the analysis report: two eigenvalues (case 1 has one minimal coordinate), 7 x 5 basin cells
"$sepdyn" analyze -q -o "$work/analyze" --basin-x q.th1=-0.3:0.3:7 --basin-y qd.th1=-3:3:5 > /dev/null
selftest=$(selftest_of "$work/analyze/report.html")
echo "analysis self-test: $selftest"
expect '"errors":\[\]'
expect '"analysis":{"eigenvalues":2,"cells":35,"trace":[1-9][0-9]*,"locus":0}'
expect '"verdict":true'
screenshot_check "$work/analyze/report.html" 0.03
# the root locus along a parameter: a dot per eigenvalue per value (the skateboard's speed)
"$sepdyn" analyze -q -o "$work/along" "$(dirname "$0")/../../examples/skateboard/critical-speed.yaml" \
  --along model.parameters.speed=0:4:9 > /dev/null
roots=$(/usr/bin/python3 -c 'import json, sys; print(sum(map(len, json.load(open(sys.argv[1]))["along"]["eigenvalues_real"])))' "$work/along/analysis.json")
selftest=$(selftest_of "$work/along/report.html")
echo "root locus self-test: $selftest"
expect '"errors":\[\]'
expect "\"locus\":$roots}"
[ "$roots" -gt 0 ] || { echo "FAIL: the locus has no roots"; exit 1; }
screenshot_check "$work/along/report.html" 0.03
# a deck's ergonomics: the motion sickness dose as it builds, and the tipping margin with every
# interruption marked (sea state 5 tips the crew member once in the first minute)
"$sepdyn" run -q -o "$work/ship" "$(dirname "$0")/../../examples/deck/ship-sea-state-5.yaml" \
  --set simulation.end_time=60 > /dev/null
interruptions=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["motion_induced_interruptions"]["count"])' "$work/ship/summary.json")
selftest=$(selftest_of "$work/ship/report.html")
echo "deck self-test: $selftest"
expect '"errors":\[\]'
expect "\"ergonomics\":{\"dose\":[1-9][0-9]*,\"interruptions\":$interruptions}"
[ "$interruptions" -gt 0 ] || { echo "FAIL: the deck was meant to interrupt the crew member"; exit 1; }
# a run with contact events lists them, one row each (and a header)
"$sepdyn" run -q -o "$work/drop" "$(dirname "$0")/../../examples/separation/drop.yaml" > /dev/null
events=$(/usr/bin/python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["events"]))' "$work/drop/summary.json")
selftest=$(selftest_of "$work/drop/report.html")
echo "events self-test: $selftest"
expect '"errors":\[\]'
expect "\"eventRows\":$((events + 1))"
# the overlay of two runs: each figure has both runs' signals (case 1: 3 angles, 2 contacts'
# shear and normal, 3 torques), the picker one per run
"$sepdyn" run -q -o "$work/kp600" --set controller.kp=600 > /dev/null
"$sepdyn" report -q "$work/run" "$work/kp600" -o "$work/overlay.html" > /dev/null
selftest=$(selftest_of "$work/overlay.html")
echo "overlay self-test: $selftest"
expect '"errors":\[\]'
expect '"runs":2'
screenshot_check "$work/overlay.html" 0.02
expect '"series":\[6,8,6,2\]'
expect "\"points\":\[$samples,$samples,$samples,$samples\]"
expect '"switched":true'
# a sweep's report: a 2-D grid as a heat map (a cell per run, the failed ones listed: case 1's feet
# slip once the platform spins at 1.5 rad/s), and a grid with a random axis as a scatter
"$sepdyn" sweep "$(dirname "$0")/../../examples/paper/case1.yaml" -q -o "$work/sweep2" \
  --grid base.spin.profile.rate=0:1.5:4 --grid controller.kp=200:800:4 --set simulation.end_time=5 > /dev/null
failed=$(grep -c ',failed,\|,invalid,' "$work/sweep2/sweep.csv" || true)
[ "$failed" -gt 0 ] || { echo "FAIL: the sweep was meant to have failures"; exit 1; }
selftest=$(selftest_of "$work/sweep2/report.html")
echo "sweep self-test: $selftest"
expect '"errors":\[\]'
expect '"runs":16,"points":0,"cells":16'
expect "\"failures\":$((failed + 1))"
screenshot_check "$work/sweep2/report.html" 0.05
"$sepdyn" sweep "$(dirname "$0")/../../examples/paper/case1.yaml" -q -o "$work/sweep1" \
  --grid controller.kp=200:800:4 --random controller.kd=uniform:20:60 --samples 3 --set simulation.end_time=2 > /dev/null
selftest=$(selftest_of "$work/sweep1/report.html")
echo "sweep scatter self-test: $selftest"
expect '"errors":\[\]'
expect '"runs":12,"points":12,"cells":0,"failures":0,"heatMap":false'
echo "report OK ($samples samples)"
