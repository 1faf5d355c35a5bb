#!/usr/bin/env bash
# One sweep three ways: on a thread pool, over 2 MPI ranks (mpirun --oversubscribe, as root with
# OpenMPI's allow-run-as-root settings), and from Python (when the package is built: PYTHON_DIR).
# The three tables must be identical in every column but the wall time. Then the refusals: ranks
# that run different sweeps, and a folder that holds an earlier sweep, exit 2 on every rank.
#   check_mpi.sh SEPDYN MPIRUN SOURCE_DIR WORKDIR [PYTHON_DIR]
set -euo pipefail
sepdyn=$1 mpirun=$2 src=$3 work=$4 python_dir=${5:-}
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "FAIL: $*"; exit 1; }
# a grid with a failing corner (kp = 100 slips) and a random axis drawn by Latin hypercube
args=("$src/examples/paper/case1.yaml" --grid controller.kp=100:700:4 --random controller.kd=uniform:20:60
      --samples 3 --lhs --seed 7 --metrics th1:max -q)
"$sepdyn" sweep "${args[@]}" -o "$work/threads" --threads 2 > /dev/null
"$mpirun" --oversubscribe -np 2 "$sepdyn" sweep "${args[@]}" -o "$work/mpi" --threads 1 > /dev/null
[ "$(wc -l < "$work/mpi/sweep.csv")" -eq 13 ] || fail "the MPI sweep has $(wc -l < "$work/mpi/sweep.csv") lines, not 12 runs and a header"
# every column but wall_time_s
without_wall() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_time_s") w = i } { $w = ""; print }' OFS=, "$1"
}
diff <(without_wall "$work/threads/sweep.csv") <(without_wall "$work/mpi/sweep.csv") \
  || fail "the MPI table differs from the threaded one"
if [ -n "$python_dir" ]; then
  PYTHONPATH=$python_dir /usr/bin/python3 - "$work/threads/sweep.csv" "$src" << 'PY'
import csv, math, sys
import sepdyn
rows = list(csv.DictReader(open(sys.argv[1])))
t = sepdyn.sweep(sys.argv[2] + "/examples/paper/case1.yaml", grid={"controller.kp": (100, 700, 4)},
                 random={"controller.kd": "uniform:20:60"}, samples=3, lhs=True, seed=7,
                 metrics=["th1:max"], threads=2)
assert len(rows) == len(t["run"]) == 12
for name, column in t.items():
    if name == "wall_time_s":
        continue
    for row, value in zip(rows, column):
        text = row[name]
        if isinstance(value, str):  # sweep.csv keeps a message's first 200 characters
            assert text == (value[:200] if name == "message" else value), (name, text, value)
        elif text == "":
            assert math.isnan(value), (name, value)
        else:
            assert float(text) == value, (name, text, value)
print("python: the same table")
PY
fi
# ranks that run different sweeps are refused, every one of them
set +e
"$mpirun" --oversubscribe -np 1 "$sepdyn" sweep "${args[@]}" -o "$work/odd" : \
  -np 1 "$sepdyn" sweep "${args[@]}" --metrics th2:max -o "$work/odd" > "$work/odd.txt" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] || fail "ranks running different sweeps exit $code, not 2"
grep -q "every rank must run the same sepdyn on the same sweep" "$work/odd.txt" || fail "no message for differing ranks"
[ ! -e "$work/odd/sweep.csv" ] || fail "a refused MPI sweep wrote a table"
# a folder holding an earlier sweep: refused on every rank, the table kept
set +e
"$mpirun" --oversubscribe -np 2 "$sepdyn" sweep "${args[@]}" -o "$work/mpi" > "$work/again.txt" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] || fail "an MPI sweep into a used folder exits $code, not 2"
[ "$(wc -l < "$work/mpi/sweep.csv")" -eq 13 ] || fail "the earlier table was touched"
echo "mpi OK"
