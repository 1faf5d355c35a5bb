#!/usr/bin/env bash
# The command's contract: overrides reach the run, exit codes mean what --help says, a failed
# input names the field, and the outputs appear.
#   check_cli.sh SEPDYN SOURCE_DIR WORKDIR
set -uo pipefail
sepdyn=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $1"; exit 1; }

"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/kp" --set controller.kp=600 --set simulation.end_time=1 > "$work/out.txt" || fail "run with --set"
grep -q '"kp": 600' "$work/kp/summary.json" || fail "--set controller.kp=600 not in summary.json"
grep -q '"end_time": 1' "$work/kp/summary.json" || fail "--set simulation.end_time=1 not in summary.json"
for f in timeseries.csv summary.json report.html; do [ -s "$work/kp/$f" ] || fail "$f missing"; done
head -1 "$work/kp/timeseries.csv" | grep -q 'time,x,y,th1,th2,th3,beta,xd,yd,th1d' || fail "csv header"
head -1 "$work/kp/timeseries.csv" | grep -q 'foot2.shear,foot2.normal,foot3.shear,foot3.normal' || fail "force columns"

"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/bad" --set simulation.end_time=-1 2> "$work/err.txt"
[ $? -eq 2 ] || fail "invalid input must exit 2"
grep -q -- "--set 'simulation.end_time=-1': simulation.end_time = -1: must be > start_time" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"

"$sepdyn" run "$src/examples/paper/case2.yaml" -q -o "$work/erk" --set simulation.end_time=1 \
  --set simulation.integrator=arkode-erk --set simulation.erk_method=dormand-prince-5-4 > /dev/null || fail "run with erk_method"
grep -q '"erk_method": "dormand-prince-5-4"' "$work/erk/summary.json" || fail "erk_method not in summary.json"

# malformed overrides and non-finite starts are input errors (exit 2) naming the argument
for bad in 'controller.kp=[' 'x={a: 1' 'contacts[abc].x=1' 'contacts[].x=1' \
           'contacts[999999999999999999999].x=1' 'initial.q.th1=nan'; do
  "$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/bad2" --set "$bad" 2> "$work/err3.txt"
  code=$?
  [ $code -eq 2 ] || fail "--set '$bad' must exit 2, not $code: $(cat "$work/err3.txt")"
  grep -q 'internal error' "$work/err3.txt" && fail "--set '$bad': $(cat "$work/err3.txt")"
done

# runs that could not work are refused before they start: too many samples (without
# --allow-large), an interval below the start time's resolution, an overflowing step count
for bad in 'simulation.output_interval=1e-9' 'simulation.max_steps=1e19' \
           'simulation.start_time=1e15' 'simulation.step=1e-300'; do
  extra=()
  [ "$bad" = 'simulation.start_time=1e15' ] && extra=(--set 'simulation.end_time=1e15+1')
  [ "$bad" = 'simulation.step=1e-300' ] && extra=(--set simulation.integrator=rk4)
  "$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/bad3" --set "$bad" "${extra[@]}" 2> "$work/err4.txt"
  code=$?
  [ $code -eq 2 ] || fail "--set '$bad' must exit 2, not $code: $(cat "$work/err4.txt")"
done
# a span too long for its samples names the span as well as the interval
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/bad3" --set simulation.end_time=1e308 2> "$work/err5.txt"
[ $? -eq 2 ] || fail "end_time=1e308 must exit 2: $(cat "$work/err5.txt")"
grep -q 'too many samples over the run from start_time 0 s to end_time 1e+308 s' "$work/err5.txt" ||
  fail "end_time=1e308 must name the span: $(cat "$work/err5.txt")"
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/bad3" --set simulation.output_interval=1e-9 2> "$work/err5.txt"
grep -q -- '--allow-large' "$work/err5.txt" || fail "the sample limit must name --allow-large: $(cat "$work/err5.txt")"
[ -z "$(ls -A "$work/bad3" 2> /dev/null)" ] || fail "a refused run must leave its folder as it was: $(ls "$work/bad3")"
# the limit is the scenario's own (simulation.max_samples)
"$sepdyn" check "$src/examples/paper/case1.yaml" --set simulation.max_samples=500 > /dev/null 2> "$work/err7.txt"
grep -q 'more than the limit of 500' "$work/err7.txt" || fail "simulation.max_samples sets the limit: $(cat "$work/err7.txt")"

# results are never mixed: a folder with an earlier run's is refused (exit 2, naming --force);
# --force removes sepdyn's own files only, and the default folder is out/<scenario name>
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/again" > /dev/null || fail "first run"
touch "$work/again/notes.txt"
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/again" > /dev/null 2> "$work/again.txt"
[ $? -eq 2 ] && grep -q -- '--force' "$work/again.txt" || fail "a reused folder must be refused: $(cat "$work/again.txt")"
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/again" --force \
  --set outputs.csv=false > /dev/null || fail "--force must replace the earlier results"
[ -e "$work/again/timeseries.csv" ] && fail "--force must remove the stale timeseries.csv"
[ -e "$work/again/notes.txt" ] || fail "--force must leave other files alone"
(cd "$work" && "$sepdyn" run "$src/examples/bodies/wheel.yaml" -q > /dev/null) || fail "default folder"
[ -e "$work/out/wheel/summary.json" ] || fail "the default folder must be out/<scenario name>"
touch "$work/a_file"
"$sepdyn" analyze "$src/examples/paper/case1.yaml" -q --no-basin -o "$work/a_file" 2> "$work/err6.txt"
[ $? -eq 2 ] || fail "analyze -o EXISTING_FILE must exit 2: $(cat "$work/err6.txt")"

"$sepdyn" run "$work/nonexistent.yaml" -q 2> "$work/err2.txt"
[ $? -eq 2 ] || fail "missing file must exit 2"

"$sepdyn" check "$src/examples/paper/case3.yaml" | grep -q 'valid' || fail "check"
"$sepdyn" list > "$work/list.txt" && grep -q 'examples/paper/case4.yaml' "$work/list.txt" || fail "list"  # (no pipe: grep -q would close it early)
"$sepdyn" run --help > "$work/help.txt" && grep -q -- '--set' "$work/help.txt" || fail "help"
"$sepdyn" compare "$src/examples/paper/case1.yaml" -q -o "$work/cmp" --inertias 100,1000 --gains 1e6,1e8 --set simulation.end_time=1 > "$work/cmp.txt" || fail "compare"
head -1 "$work/cmp/compare.csv" | grep -q 'inertia_kgm2,gain_Nm_per_rad,completed,max_err_angle_rad,max_err_force_N' || fail "compare.csv header"
head -1 "$work/cmp/compare.csv" | grep -q 'max_err_th1_rad' || fail "compare.csv angle column"
head -1 "$work/cmp/compare.csv" | grep -q 'max_err_foot2.normal_N' || fail "compare.csv force column"
[ "$(wc -l < "$work/cmp/compare.csv")" -eq 5 ] || fail "compare.csv rows"
grep -q '"compare"' "$work/cmp/report.html" || fail "compare plot data in report.html"
"$sepdyn" analyze "$src/examples/paper/case1.yaml" -o "$work/an" > "$work/an.txt" 2>&1 || fail "analyze"
grep -q 'stable (margin .*); predicted 2 % settling time' "$work/an.txt" || fail "analyze output: $(cat "$work/an.txt")"
grep -q 'Lyapunov estimate of the domain of attraction' "$work/an.txt" || fail "no Lyapunov estimate: $(cat "$work/an.txt")"
grep -q 'starts inside the Lyapunov estimate' "$work/an.txt" || fail "no basin map: $(cat "$work/an.txt")"
for key in '"eigenvalues"' '"lyapunov"' '"basin"' '"C"'; do
  grep -q "$key" "$work/an/analysis.json" || fail "analysis.json has no $key"
done
for f in report.html timeseries.csv summary.json; do [ -s "$work/an/$f" ] || fail "analyze wrote no $f"; done
"$sepdyn" analyze "$src/examples/separation/drop.yaml" -o "$work/drop" > "$work/drop.txt" 2>&1
code=$?
[ "$code" = 3 ] || fail "analyzing a body in free fall must exit 3 (no equilibrium), got $code"
grep -q "no equilibrium found" "$work/drop.txt" || fail "the error must say why: $(cat "$work/drop.txt")"
# a platform-speed kick: the sprung cart's rate as a basin axis, about the cart's equilibrium
"$sepdyn" analyze "$src/examples/analysis/cart.yaml" -o "$work/cart" --basin-x q.th1=-0.3:0.3:5 \
  --basin-y qd.xb=-1:1:5 > "$work/cart.txt" 2>&1 || fail "analyze cart: $(cat "$work/cart.txt")"
grep -q 'xb = 0.04525' "$work/cart.txt" || fail "the cart's equilibrium: $(cat "$work/cart.txt")"
grep -q 'basin map over q.th1 \[-0.3, 0.3\] rad x qd.xb \[-1, 1\] m/s' "$work/cart.txt" ||
  fail "the cart's basin axes: $(cat "$work/cart.txt")"
# a platform made to turn has no equilibrium at rest: exit 3, naming the coordinate
"$sepdyn" analyze "$src/examples/paper/case1.yaml" -o "$work/turning" --set base.spin.mode=dynamic \
  --set base.spin.inertia=200 > "$work/turning.txt" 2>&1
code=$?
[ "$code" = 3 ] || fail "a moving dynamic base must exit 3, got $code"
grep -q "dynamic base coordinate 'beta' moves" "$work/turning.txt" ||
  fail "the error must name the moving coordinate: $(cat "$work/turning.txt")"
"$sepdyn" analyze "$src/examples/paper/case1.yaml" -o "$work/an-bad" --basin-x q.th7=0:1:3 > "$work/bad.txt" 2>&1
code=$?
[ "$code" = 2 ] || fail "a bad --basin-x must exit 2, got $code"
grep -q -- "--basin-x" "$work/bad.txt" || fail "the error must name --basin-x: $(cat "$work/bad.txt")"
"$sepdyn" analyze "$src/examples/paper/case3.yaml" -o "$work/lqr" --set "controller[1].kp=0" --set "controller[1].kd=0" > "$work/lqr.txt" 2>&1 || fail "analyze case 3"
grep -q 'UNSTABLE' "$work/lqr.txt" || fail "case 3 without the ankle must be unstable"
"$sepdyn" analyze "$src/examples/paper/case3.yaml" -o "$work/lqr" --force --set "controller[1].kp=0" --set "controller[1].kd=0" \
  --design lqr --actuators u12,u13,u23 > "$work/lqr.txt" 2>&1 || fail "design lqr: $(cat "$work/lqr.txt")"
grep -q 'closed loop stable' "$work/lqr.txt" || fail "LQR closed loop: $(cat "$work/lqr.txt")"
"$sepdyn" run "$work/lqr/designed.yaml" -q -o "$work/lqr/run" > /dev/null || fail "running the designed scenario"
# a scenario whose controller is one map (not a list): designed.yaml keeps it, once
"$sepdyn" analyze "$src/examples/analysis/inverted-pendulum.yaml" -o "$work/lqr1" --no-basin \
  --design lqr > "$work/lqr1.txt" 2>&1 || fail "design lqr on one controller: $(cat "$work/lqr1.txt")"
grep -q '&' "$work/lqr1/designed.yaml" && fail "designed.yaml has an anchor: $(head -30 "$work/lqr1/designed.yaml")"
"$sepdyn" run "$work/lqr1/designed.yaml" -q -o "$work/lqr1/run" > /dev/null || fail "running the designed one-controller scenario"

# a 20 000-character expression is cut in the message, not echoed whole
long=$(printf '1+%.0s' $(seq 10000))x
"$sepdyn" check "$src/examples/paper/case1.yaml" --set "controller.kp=$long" 2> "$work/long.txt"
[ $? -eq 2 ] || fail "a bad long expression must exit 2"
[ "$(wc -c < "$work/long.txt")" -lt 400 ] || fail "the message echoes the expression whole"

# SIGINT ends a long run within its next step: exit 130, what was recorded written, marked
# interrupted; while it runs, the folder's summary says the run has not finished
"$sepdyn" run "$src/examples/paper/case2.yaml" -q -o "$work/int" --set simulation.end_time=1e5 \
  --set simulation.output_interval=1 \
  > /dev/null 2> "$work/int.txt" &
pid=$!
for _ in $(seq 100); do grep -q '"running": true' "$work/int/summary.json" 2>/dev/null && break; sleep 0.1; done
grep -q '"running": true' "$work/int/summary.json" || fail "a running run must mark its folder"
sleep 1
kill -INT $pid
{ wait $pid; } 2> /dev/null
code=$?
[ "$code" = 130 ] || fail "an interrupted run must exit 130, got $code: $(cat "$work/int.txt")"
grep -q '"interrupted": true' "$work/int/summary.json" || fail "summary.json must say interrupted"
grep -q '"completed": false' "$work/int/summary.json" || fail "an interrupted run is not completed"
[ "$(wc -l < "$work/int/timeseries.csv")" -gt 10 ] || fail "the recorded samples must be written"
ls "$work/int" | grep -q partial && fail "no .partial file may stay behind"

# SIGTERM is handled as SIGINT is: exit 128 + 15, the recorded samples written
"$sepdyn" run "$src/examples/paper/case2.yaml" -q -o "$work/term" --set simulation.end_time=1e5 \
  --set simulation.output_interval=1 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do grep -q '"running": true' "$work/term/summary.json" 2>/dev/null && break; sleep 0.1; done
sleep 0.5
kill -TERM $pid
{ wait $pid; } 2> /dev/null
code=$?
[ "$code" = 143 ] || fail "a run ended by SIGTERM must exit 143, got $code"
grep -q '"interrupted": true' "$work/term/summary.json" || fail "SIGTERM: summary.json must say interrupted"

# a run killed outright (SIGKILL) leaves its rows up to the last block on disk, whole rows only,
# beside a summary that says the run did not finish
"$sepdyn" run "$src/examples/paper/case2.yaml" -q -o "$work/kill" --set simulation.end_time=1e5 \
  --set simulation.output_interval=0.1 --allow-large > /dev/null 2>&1 &
pid=$!
for _ in $(seq 300); do
  [ "$(wc -l 2> /dev/null < "$work/kill/timeseries.csv.partial" || echo 0)" -gt 200 ] && break
  sleep 0.1
done
kill -KILL $pid 2> /dev/null && {
  { wait $pid; } 2> /dev/null
  partial="$work/kill/timeseries.csv.partial"
  [ "$(wc -l < "$partial")" -gt 200 ] || fail "a run streams its rows to disk as it goes"
  [ "$(tail -c 1 "$partial" | od -An -c | tr -d ' ')" = '\n' ] || fail "the streamed CSV ends mid-row"
  grep -q '"running": true' "$work/kill/summary.json" || fail "a killed run's summary must say running"
}
# a sweep: Ctrl-C writes the runs finished (exit 130), --resume runs the rest, a folder that
# holds a sweep is refused without --resume or --force
# case 2's sweep into folder $1 on $2 threads with the further arguments, stopped by signal $3
# after 1.5 s; sets `code` (its exit code) and `rows` (the rows its sweep.csv then holds)
sweep_stopped() {
  local dir=$1 threads=$2 signal=$3
  "$sepdyn" sweep "$src/examples/paper/case2.yaml" -q -o "$dir" --threads "$threads" \
    --set simulation.end_time=40 --grid controller.kp=300:500:400 > /dev/null 2>&1 &
  local pid=$!
  sleep 1.5
  kill "-$signal" $pid
  { wait $pid; } 2> /dev/null
  code=$?
  rows=$(($(wc -l < "$dir/sweep.csv") - 1))
}
resume_sweep() {
  "$sepdyn" sweep "$src/examples/paper/case2.yaml" -q -o "$1" --threads 2 \
    --set simulation.end_time=40 --grid controller.kp=300:500:400 --resume > /dev/null 2>&1
}
sweep_stopped "$work/sweep" 1 INT
[ "$code" = 130 ] || fail "an interrupted sweep must exit 130, got $code"
[ "$rows" -gt 0 ] && [ "$rows" -lt 400 ] || fail "the interrupted sweep must keep its finished runs ($rows)"
resume_sweep "$work/sweep" || fail "resume"
[ "$(($(wc -l < "$work/sweep/sweep.csv") - 1))" = 400 ] || fail "a resumed sweep must end with every run"
[ "$(cut -d, -f1 "$work/sweep/sweep.csv" | tail -n +2 | tr '\n' ' ')" = "$(seq 0 399 | tr '\n' ' ')" ] \
  || fail "a resumed sweep must hold each run once, in run order"
# killed outright (no handler runs): the rows finished are on disk, and --resume completes them
sweep_stopped "$work/sweep-killed" 2 KILL
[ "$rows" -gt 0 ] && [ "$rows" -lt 400 ] || fail "a killed sweep must keep its finished runs ($rows)"
resume_sweep "$work/sweep-killed" || fail "resume after a kill"
[ "$(cut -d, -f1-9,11- "$work/sweep-killed/sweep.csv")" = "$(cut -d, -f1-9,11- "$work/sweep/sweep.csv")" ] \
  || fail "a killed and resumed sweep must end with the table of an interrupted and resumed one"
"$sepdyn" sweep "$src/examples/paper/case2.yaml" -q -o "$work/sweep" --grid controller.kp=1:2:2 \
  > /dev/null 2>&1
[ $? = 2 ] || fail "a folder with a sweep must be refused without --resume or --force"
# --resume continues the same sweep only: another grid, or the scenario file edited, would mix two
# sweeps' rows in one table (same columns, other runs)
resumed=$("$sepdyn" sweep "$src/examples/paper/case2.yaml" -q -o "$work/sweep" --threads 2 \
  --set simulation.end_time=40 --grid controller.kp=300:600:400 --resume 2>&1)
[ $? = 2 ] && grep -q 'holds another sweep (its grid is .*"to":500.0.*, this one.s .*"to":600.0' <<< "$resumed" \
  || fail "resuming with another grid must be refused: $resumed"
sed 's/kp: 400/kp: 401/' "$src/examples/paper/case2.yaml" > "$work/case2-edited.yaml"
grep -q "kp: 401" "$work/case2-edited.yaml" || fail "the edited copy of case 2 must differ"
cp "$src/examples/paper/case2.yaml" "$work/case2-copy.yaml"
"$sepdyn" sweep "$work/case2-copy.yaml" -q -o "$work/sweep-copy" --grid controller.kp=1:2:2 \
  --set simulation.end_time=0.1 > /dev/null || fail "a sweep of the copy of case 2"
cp "$work/case2-edited.yaml" "$work/case2-copy.yaml"
resumed=$("$sepdyn" sweep "$work/case2-copy.yaml" -q -o "$work/sweep-copy" --grid controller.kp=1:2:2 \
  --set simulation.end_time=0.1 --resume 2>&1)
[ $? = 2 ] && grep -q "it ran another text of the scenario file" <<< "$resumed" \
  || fail "resuming after the scenario file was edited must be refused: $resumed"
# another metric would shift the table's columns
resumed=$("$sepdyn" sweep "$src/examples/paper/case2.yaml" -q -o "$work/sweep" --threads 2 \
  --set simulation.end_time=40 --grid controller.kp=300:500:400 --metrics th1:max --resume 2>&1)
[ $? = 2 ] && grep -q 'holds another sweep (its metrics is .*"th1:max"' <<< "$resumed" \
  || fail "resuming another sweep's table must be refused: $resumed"
# off a terminal, progress is a plain line each tenth of the runs (and each minute between)
progress=$("$sepdyn" sweep "$src/examples/paper/case1.yaml" -o "$work/progress" --force \
  --grid controller.kp=300:700:25 --set simulation.end_time=0.5 2>&1 > /dev/null)
lines=$(grep -c '^sepdyn: sweep [0-9]* / 25 runs, [0-9.]* runs/s, [0-9]* s left$' <<< "$progress")
[ "$lines" = 10 ] && grep -q '^sepdyn: sweep 25 / 25 runs' <<< "$progress" \
  || fail "a sweep off a terminal must print a progress line each tenth of its runs: $progress"
# --keep and --keep-if keep the time series of exactly the runs they name (case 1: kp = 100 lets
# foot3 slip, so its least normal force is far below the others'); --force clears them
"$sepdyn" sweep "$src/examples/paper/case1.yaml" -q -o "$work/keep" --grid controller.kp=100:700:4 \
  --set simulation.end_time=3 --keep 1 --keep-if 'event || controller_kp > 600' > /dev/null \
  || fail "a sweep with --keep"
[ "$(ls "$work/keep/runs" | tr '\n' ' ')" = "run-0 run-3 " ] || fail "kept $(ls "$work/keep/runs")"
[ "$(($(wc -l < "$work/keep/runs/run-3/timeseries.csv") - 1))" = 301 ] || fail "a kept run's time series"
grep -q '"set": "--set controller.kp=700"' "$work/keep/runs/run-3/summary.json" || fail "a kept run names its set"
# the runs compute only their rows' columns; one kept by --keep-if is run again whole: the
# time series `sepdyn run` writes for its set
"$sepdyn" run "$src/examples/paper/case1.yaml" -q -o "$work/keep-alone" --set simulation.end_time=3 \
  --set controller.kp=700 --set outputs.report=false > /dev/null || fail "the kept run alone"
cmp -s "$work/keep/runs/run-3/timeseries.csv" "$work/keep-alone/timeseries.csv" \
  || fail "a run kept by --keep-if must be the whole run"
[ -f "$work/keep/sweep.json" ] && [ -f "$work/keep/report.html" ] || fail "sweep.json and report.html"
"$sepdyn" sweep "$src/examples/paper/case1.yaml" -q -o "$work/keep" --grid controller.kp=100:700:2 \
  --set simulation.end_time=1 --force > /dev/null || fail "--force"
[ ! -e "$work/keep/runs" ] || fail "--force must remove the earlier sweep's kept runs"
"$sepdyn" sweep "$src/examples/paper/case1.yaml" -q -o "$work/keep2" --grid controller.kp=100:700:2 \
  --keep-if 'min_normal < 3' 2> "$work/keep-err.txt"
[ $? = 2 ] && grep -q "min_normal_N" "$work/keep-err.txt" || fail "a bad --keep-if must exit 2 naming the variables"
[ ! -e "$work/keep2/sweep.csv" ] || fail "a refused sweep writes no table"

# every usage error is exit 2 (not CLI11's own codes); --help is exit 0
for args in "run --bogus" "frob" "" "analyze --design nope" "check" "run -o"; do
  "$sepdyn" $args > /dev/null 2>&1
  code=$?
  [ "$code" = 2 ] || fail "usage error '$args' must exit 2, got $code"
done
"$sepdyn" run --help > /dev/null || fail "--help must exit 0"
# a usage error or a number out of range is named in sepdyn's words: the option, the value, the
# rule (CLI11's own range checks printed their bounds as 300-digit numbers, and let a negative
# count wrap around into a huge one)
case1="$src/examples/paper/case1.yaml"
grid="--grid controller.kp=300:400:2"
while IFS='|' read -r args expected; do
  message=$("$sepdyn" $args -q -o "$work/usage" 2>&1)
  code=$?
  [ "$code" = 2 ] && [ "$(head -c 15 <<< "$message")" = "sepdyn: error: " ] \
    && grep -qF -- "$expected" <<< "$message" && ! grep -qE '[0-9]{30}' <<< "$message" \
    || fail "'$args' must exit 2 with '$expected', got $code: $message"
done <<EOF2
sweep $case1 --random controller.kp=uniform:300:400 --samples 0|--samples = 0: must be at least 1
sweep $case1 --random controller.kp=uniform:300:400 --samples -3|--samples = -3: must be at least 1
sweep $case1 $grid --threads -1|--threads = -1: must be >= 0
sweep $case1 $grid --keep -1|--keep = -1: must be >= 0
sweep $case1 $grid --seed -1|--seed: must be a whole number from 0 to 2^64 - 1, not -1
sweep $case1 $grid --threads abc|Could not convert: --threads = abc
analyze $case1 --delay-max -1|--delay-max = -1: must be > 0 s
analyze $case1 --basin-horizon -1|--basin-horizon = -1: must be >= 0 s
analyze $case1 --threads -2|--threads = -2: must be >= 0
analyze $case1 --chart controller.kp=300:400:2 --chart controller.kp=1:2:2|--chart = controller.kp: is the x axis's field too
sweep $case1 $grid --grid controller.kp=500:600:2|--grid = controller.kp: is already an axis of the sweep (--grid)
sweep $case1 $grid --set controller.kp=100|--set = controller.kp=100: controller.kp is an axis of the sweep
analyze $case1 --chart controller.kp=300:400:2|--chart: given 1 times
analyze $case1 --along controller.kp=300:400:2 --set controller.kp=1|--set = controller.kp=1: controller.kp is the --along field
analyze $case1 --along controller.kp=3:1:2|--along = controller.kp=3:1:2: the range must be
run --bogus|Run 'sepdyn run --help'
frob|'frob' is not a command (expected one of: run, check, compare, analyze, sweep, report, list)
EOF2
[ ! -e "$work/usage" ] || fail "a refused command must not make its folder"
# a subcommand's help shows its own examples, not every command's
for cmd in run check compare analyze sweep report list; do
  help=$("$sepdyn" $cmd --help)
  grep -q "  sepdyn $cmd" <<< "$help" || fail "$cmd --help must show an example of $cmd"
  others=$(grep -E '^  sepdyn [a-z]+' <<< "$help" | grep -v -E "^  sepdyn ($cmd|run)( |$)" || true)
  [ -z "$others" ] || fail "$cmd --help shows other commands' examples: $others"
done
# a study: every variant into its folder, then the overlay; never silently mixed with an earlier one
"$sepdyn" run "$src/examples/standing/deficits-compared.yaml" -q -o "$work/study" > /dev/null \
  || fail "a study must run"
for v in healthy vestibular-loss eyes-closed neuropathy slowed-reflexes; do
  [ -f "$work/study/$v/summary.json" ] || fail "the study's run $v must have its folder"
done
[ -f "$work/study/overlay.html" ] || fail "a study must write overlay.html"
"$sepdyn" run "$src/examples/standing/deficits-compared.yaml" -q -o "$work/study" > /dev/null 2>&1
[ $? = 2 ] || fail "a study's folder must be refused without --force"
"$sepdyn" check "$src/examples/standing/deficits-compared.yaml" | grep -q "5 runs" \
  || fail "check must list a study's runs"
# the default page goes beside the folders, also when one is given with a trailing slash
"$sepdyn" report -q --force "$work/study/healthy/" "$work/study/neuropathy" > /dev/null \
  && [ -f "$work/study/overlay.html" ] && [ ! -f "$work/study/healthy/overlay.html" ] \
  || fail "report must write overlay.html beside the run folders"
"$sepdyn" report "$work/nowhere" > /dev/null 2>&1
[ $? = 2 ] || fail "report on a folder that is not a run must exit 2"

echo "cli OK"
