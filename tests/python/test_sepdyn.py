"""The Python package against the command line, its errors, the GIL release, and a Dask sweep.

Run by CTest (tests/CMakeLists.txt) with PYTHONPATH=build/python and SEPDYN_CLI, SEPDYN_SOURCE.
"""

import csv
import json
import os
import subprocess
import sys
import threading
import time

import numpy
import pytest

import sepdyn

SOURCE = os.environ["SEPDYN_SOURCE"]
CLI = os.environ["SEPDYN_CLI"]
CASE1 = os.path.join(SOURCE, "examples", "paper", "case1.yaml")
CASE2 = os.path.join(SOURCE, "examples", "paper", "case2.yaml")


def cli_run(tmp_path, *args):
    out = tmp_path / "cli"
    subprocess.run([CLI, "run", CASE1, "-q", "-o", str(out), *args], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out / "summary.json") as f:
        summary = json.load(f)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    columns = {name: numpy.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}
    return summary, columns


def test_case1_matches_the_command_line(tmp_path):
    summary, columns = cli_run(tmp_path, "--set", "controller.kp=600")
    r = sepdyn.run(sepdyn.load(CASE1).set("controller.kp", 600))
    assert r.completed
    assert set(r.timeseries) == set(columns)
    # the CSV holds shortest round-trip doubles: the same run gives the very same numbers
    for name, values in columns.items():
        numpy.testing.assert_array_equal(r.timeseries[name], values, err_msg=name)
    assert r.summary["final"] == summary["final"]
    assert r.summary["contacts"] == summary["contacts"]
    assert r.units["th1"] == "rad"


def test_case1_physics(tmp_path):
    r = sepdyn.run(CASE1)
    ts = r.timeseries
    # both feet stay down (case 1 is double support throughout) and the platform spins at 1 rad/s
    assert ts["foot2.normal"].min() > 0 and ts["foot3.normal"].min() > 0
    assert r.events == []
    numpy.testing.assert_allclose(numpy.gradient(ts["beta"], ts["time"])[5:-5], 1.0, rtol=1e-6)


def test_events_are_the_command_lines(tmp_path):
    # the heaving platform throws the biped up: lift-offs, then touchdowns with impulses
    hop = os.path.join(SOURCE, "examples", "separation", "hop.yaml")
    r = sepdyn.run(hop)
    out = tmp_path / "hop"
    subprocess.run([CLI, "run", hop, "-q", "-o", str(out)], check=True, stdout=subprocess.DEVNULL)
    with open(out / "summary.json") as f:
        cli = json.load(f)["events"]
    assert r.events == cli
    kinds = {e["kind"] for e in r.events}
    assert {"lift-off", "touchdown"} <= kinds
    # a touchdown's impulse is compressive and its force entry is there
    down = next(e for e in r.events if e["kind"] == "touchdown")
    assert down["impulse_Ns"][1] > 0 and len(down["force_N"]) == 2


def test_analyze_matches_the_command_line(tmp_path):
    a = sepdyn.analyze(CASE1)
    out = tmp_path / "an"
    subprocess.run([CLI, "analyze", CASE1, "-q", "-o", str(out), "--no-basin"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out / "analysis.json") as f:
        cli = json.load(f)
    numpy.testing.assert_array_equal(a.A, numpy.array(cli["linearization"]["A"]))
    numpy.testing.assert_array_equal(
        a.eigenvalues, [complex(e["real"], e["imag"]) for e in cli["eigenvalues"]])
    assert a["verdict"] == cli["verdict"] == "stable"
    # the eigenvalues are those of A
    numpy.testing.assert_allclose(sorted(numpy.linalg.eigvals(a.A), key=lambda z: z.imag),
                                  sorted(a.eigenvalues, key=lambda z: z.imag), rtol=1e-9)
    assert a.lyapunov["level"] > 0
    assert a.B.shape == (2, 3) and a.C.shape[1] == 2


def cli_analysis(tmp_path, scenario):
    out = tmp_path / "an"
    subprocess.run([CLI, "analyze", scenario, "-q", "-o", str(out), "--no-basin"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out / "analysis.json") as f:
        return json.load(f)


def test_analyze_a_periodic_disturbance_as_the_command_line_does(tmp_path):
    # case 2's platform spins at betad = sin(pi t): no equilibrium, the Floquet multipliers of
    # the periodic response (an equilibrium frozen at t = 0 would call it stable for the wrong
    # reason)
    a = sepdyn.analyze(CASE2)
    cli = cli_analysis(tmp_path, CASE2)
    assert a.eigenvalues is None and a.equilibrium is None
    numpy.testing.assert_array_equal(
        a.multipliers, [complex(m["real"], m["imag"]) for m in cli["floquet_multipliers"]])
    numpy.testing.assert_array_equal(a.monodromy, numpy.array(cli["monodromy"]))
    # the multipliers are the monodromy matrix's eigenvalues
    numpy.testing.assert_allclose(sorted(numpy.abs(numpy.linalg.eigvals(a.monodromy))),
                                  sorted(numpy.abs(a.multipliers)), rtol=1e-9)
    assert a["verdict"] == cli["verdict"] == "stable" and a["period_s"] == 2.0


def test_analyze_gives_the_delay_margin_as_the_command_line_does(tmp_path):
    scenario = os.path.join(SOURCE, "examples", "standing", "delayed-pendulum.yaml")
    a = sepdyn.analyze(scenario)
    cli = cli_analysis(tmp_path, scenario)
    assert a["delay"]["delay_margin_s"] == cli["delay"]["delay_margin_s"] > 0
    assert a.lyapunov is None  # a quadratic form of the present state proves nothing delayed


def test_ctrl_c_stops_a_long_sweep_and_a_long_run():
    # Python runs signal handlers in the main thread only, between bytecodes: while the engine
    # held the main thread, Ctrl-C waited for the whole call. 100 000 runs of case 1 take over a
    # minute here, 100 000 s of case 2 about 50 s; each stops within a few steps
    import signal
    for call in (lambda: sepdyn.sweep(CASE1, grid={"controller.kp": (300, 700, 100000)},
                                      threads=2),
                 lambda: sepdyn.run(sepdyn.load(CASE2).set("simulation.end_time", 100000)
                                    .set("simulation.output_interval", 1))):
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        start = time.monotonic()
        with pytest.raises(KeyboardInterrupt):
            call()
        timer.join()
        assert time.monotonic() - start < 5.0
    # and the next call runs as usual
    assert sepdyn.run(CASE1).completed


def test_sweep_matches_the_command_line(tmp_path):
    table = sepdyn.sweep(CASE1, grid={"controller.kp": (400, 800, 3)}, threads=2)
    out = tmp_path / "sw"
    subprocess.run([CLI, "sweep", CASE1, "--grid", "controller.kp=400:800:3", "-q", "-o",
                    str(out)], check=True, stdout=subprocess.DEVNULL)
    with open(out / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    # the same columns, the standard figures among them
    assert list(rows[0].keys()) == list(table.keys())
    assert "th1:settle" in table and "base.beta.drive:peak" in table
    assert [int(r["run"]) for r in rows] == list(table["run"])
    assert [r["status"] for r in rows] == table["status"]
    # every column but the wall time, to the last bit (sweep.csv writes 17 digits)
    for name, column in table.items():
        if name == "wall_time_s":
            continue
        if isinstance(column, numpy.ndarray):
            numpy.testing.assert_array_equal(
                [float(r[name]) if r[name] else float("nan") for r in rows], column, err_msg=name)
        else:
            assert [r[name] for r in rows] == column, name


def test_errors_name_the_field():
    s = sepdyn.load(CASE1)
    with pytest.raises(sepdyn.InputError, match="controller.kp"):
        s.set("controller.kp", "abc")
    with pytest.raises(sepdyn.InputError, match="no_such_field"):
        s.set("controller.no_such_field", 1)
    assert s.sets == []  # a refused field leaves the scenario as it was
    with pytest.raises(sepdyn.InputError, match="missing.yaml"):
        sepdyn.load(os.path.join(SOURCE, "missing.yaml"))
    with pytest.raises(sepdyn.InputError):
        sepdyn.load("simulation: {end_time: -1}\n")
    with pytest.raises(sepdyn.InputError, match="samples"):
        sepdyn.sweep(s, random={"controller.kp": "uniform:400:800"}, samples=0)
    with pytest.raises(sepdyn.InputError, match="grid"):
        sepdyn.sweep(s, grid={"controller.kp": (800, 400, 0)})
    grid = {"controller.kp": (400, 800, 2)}
    with pytest.raises(sepdyn.InputError, match=r"threads = -1: must be >= 0"):
        sepdyn.sweep(s, grid=grid, threads=-1)
    with pytest.raises(sepdyn.InputError, match=r"keep = -1: must be >= 0"):
        sepdyn.sweep(s, grid=grid, keep=-1)
    with pytest.raises(sepdyn.InputError, match=r"seed = -1: must be a whole number"):
        sepdyn.sweep(s, grid=grid, seed=-1)
    with pytest.raises(sepdyn.InputError, match="metrics = th1:median: expected COLUMN:STATISTIC"):
        sepdyn.sweep(s, grid=grid, metrics=["th1:median"])
    with pytest.raises(sepdyn.InputError, match="metrics = th9:max: 'th9' is no column"):
        sepdyn.sweep(s, grid=grid, metrics=["th9:max"])
    with pytest.raises(sepdyn.InputError, match=r"runs = -1: must be a run index"):
        sepdyn.sweep(s, grid=grid, runs=[-1])
    # one axis as a text is that axis (not a list of its characters)
    one = sepdyn.sweep(s, grid="controller.kp=400:800:2")
    assert list(one["controller.kp"]) == [400.0, 800.0]
    # in Python's terms, not the command line's
    with pytest.raises(sepdyn.InputError,
                       match=r"^set\('controller.kp', 'abc'\): controller.kp = 'abc'"):
        s.set("controller.kp", "abc")
    with pytest.raises(sepdyn.InputError, match=r"grid\['controller.kp'\] = \(800, 400, 0\)"):
        sepdyn.sweep(s, grid={"controller.kp": (800, 400, 0)})
    with pytest.raises(sepdyn.InputError,
                       match=r"the first: grid\['controller.kq'\] at '400': controller.kq"):
        sepdyn.sweep(s, grid={"controller.kq": (400, 800, 2)})
    with pytest.raises(sepdyn.InputError, match=r"random\['controller.kp'\]: normal: the spread"):
        sepdyn.sweep(s, random={"controller.kp": "normal:1:-1"}, samples=2)
    with pytest.raises(sepdyn.InputError, match="lognormal"):
        sepdyn.sweep(s, random={"controller.kp": "lognormal:1:-2"}, samples=2)
    with pytest.raises(sepdyn.InputError, match="nothing = a map: unknown key"):
        sepdyn.sweep(s, grid={"nothing.here": (0, 1, 2)})
    with pytest.raises(TypeError):
        sepdyn.load(42)


def test_text_scenario_equals_its_file():
    with open(CASE1) as f:
        text = f.read()
    a, b = sepdyn.run(text), sepdyn.run(CASE1)
    numpy.testing.assert_array_equal(a.timeseries["th1"], b.timeseries["th1"])


def test_the_gil_is_released():
    s = sepdyn.load(CASE2)
    # deterministic: with a switch interval longer than the test, a thread holding the GIL is
    # never preempted, so the main thread could run only once the worker is done; it runs while
    # the worker is inside sepdyn.run only if run lets the GIL go
    long_run = sepdyn.load(CASE2)
    long_run.set("simulation.end_time", 60)
    started, done = threading.Event(), threading.Event()
    seen_running = []

    def one_long_run():
        started.set()
        sepdyn.run(long_run)
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=one_long_run)
        worker.start()
        started.wait()
        seen_running.append(not done.is_set())
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert seen_running == [True], "the main thread ran only after sepdyn.run returned"

    # and so two threads run faster than one (the best of up to ten rounds: another process may
    # hold a core for a while, as a build beside the tests does)
    n = 12

    def work():
        for _ in range(n):
            sepdyn.run(s)

    if (os.cpu_count() or 1) < 2:
        pytest.skip("one core: threads cannot run side by side")
    work()  # warm
    ratios = []
    for _ in range(10):
        start = time.perf_counter()
        work()
        work()
        serial = time.perf_counter() - start
        threads = [threading.Thread(target=work) for _ in range(2)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - start
        print(f"two threads: {parallel:.3f} s, one after the other: {serial:.3f} s")
        ratios.append(parallel / serial)
        if ratios[-1] < 0.8:
            break
    assert min(ratios) < 0.8


def test_dask_sweep_gives_the_same_table():
    distributed = pytest.importorskip("distributed")
    s = sepdyn.load(CASE1)
    grid = {"controller.kp": (400, 800, 3), "controller.kd": (80, 120, 2)}
    whole = sepdyn.sweep(s, grid=grid)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        futures = client.map(lambda i: sepdyn.sweep(s, grid=grid, runs=[i]), range(6))
        parts = client.gather(futures)
    for name, column in whole.items():
        if name == "wall_time_s":
            continue
        joined = [p[name][0] for p in parts]
        if isinstance(column, numpy.ndarray):
            numpy.testing.assert_array_equal(numpy.array(joined), column, err_msg=name)
        else:
            assert joined == column, name


def python_blocks(path):
    blocks, block = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("```python"):
                block = []
            elif line.startswith("```") and block is not None:
                blocks.append("".join(block))
                block = None
            elif block is not None:
                block.append(line)
    return blocks


@pytest.mark.parametrize("page", ["docs/python.md", "README.md"])
def test_the_docs_python_blocks_run(page, tmp_path, monkeypatch):
    blocks = python_blocks(os.path.join(SOURCE, page))
    assert blocks, f"{page} shows no Python"
    for entry in ("examples", "docs"):
        os.symlink(os.path.join(SOURCE, entry), tmp_path / entry)
    monkeypatch.chdir(tmp_path)  # where the examples' paths hold and a figure may be written
    for code in blocks:
        exec(compile(code, page, "exec"), {})
