"""sepdyn from Python: load a scenario, change its fields, run, analyse and sweep it.

    import sepdyn
    s = sepdyn.load("examples/paper/case1.yaml")
    s.set("controller.kp", 600)
    r = sepdyn.run(s)
    r.timeseries["th1"]          # a NumPy array per column of timeseries.csv
    r.summary["final"]["th1"]    # summary.json as a dict

Errors in the input raise sepdyn.InputError (a ValueError) with the command line's message,
which names the field, the value and what was expected. The simulating calls release the GIL.
See docs/python.md.
"""

import json
import os
import warnings

from . import _sepdyn

InputError = _sepdyn.InputError
SimulationError = _sepdyn.SimulationError

__all__ = ["load", "run", "analyze", "sweep", "Scenario", "Result", "Analysis", "InputError",
           "SimulationError"]


def _value_text(value):
    """A Python value as the text of a --set: YAML reads it back to the same value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    return str(value)


class Scenario:
    """A scenario file (or YAML text) and the fields set on it, checked as they are set."""

    def __init__(self, path, text, sets=()):
        self._path, self._text, self._sets = path, text, list(sets)
        self._check()

    def _check(self):
        resolved, said, self.name = _sepdyn.check(self._path, self._text, self._sets)
        self._resolved = json.loads(resolved)
        for w in said:
            warnings.warn(w, stacklevel=3)

    def set(self, path, value):
        """Sets a field, as `--set path=value` does; raises InputError naming it if it is bad.
        Returns the scenario, so that calls chain."""
        sets = self._sets + [f"{path}={_value_text(value)}"]
        try:
            resolved, _, name = _sepdyn.check(self._path, self._text, sets)
        except InputError as e:
            raise _in_python_terms(e, [(f"--set '{sets[-1]}'", f"set({path!r}, {value!r})")]) \
                from None
        self._sets, self._resolved, self.name = sets, json.loads(resolved), name
        return self

    @property
    def sets(self):
        """The --set arguments that reproduce this scenario from its file."""
        return list(self._sets)

    @property
    def resolved(self):
        """Every field as the run uses it, defaults filled in (a dict)."""
        return self._resolved

    def copy(self):
        return Scenario(self._path, self._text, self._sets)

    def __repr__(self):
        where = self._path or "<string>"
        return f"sepdyn.Scenario({where!r}, sets={self._sets!r})"


def load(path_or_text):
    """A Scenario from a scenario file's path, or from YAML text (anything with a line break or a
    colon that is not a file)."""
    if not isinstance(path_or_text, (str, os.PathLike)):
        raise TypeError("sepdyn.load: expected a path or YAML text, got "
                        + type(path_or_text).__name__)
    text = os.fspath(path_or_text)
    if os.path.exists(text) or ("\n" not in text and ":" not in text):
        return Scenario(text, "")
    return Scenario("", text)


class Result:
    """One run: `timeseries` (a dict of NumPy arrays, one per column of timeseries.csv), `units`,
    `summary` (summary.json as a dict), `events` (summary.json's events, a list of dicts), `completed`, `error`."""

    def __init__(self, timeseries, units, summary, completed, error):
        self.timeseries, self.units = timeseries, units
        self.summary = json.loads(summary)
        self.events = self.summary["events"]  # summary.json's, entry for entry
        self.completed, self.error = completed, error

    def to_pandas(self):
        """The time series as a pandas DataFrame indexed by time (pandas must be installed)."""
        import pandas
        return pandas.DataFrame(self.timeseries).set_index("time")

    def __repr__(self):
        n = len(self.timeseries.get("time", []))
        return f"sepdyn.Result({n} samples, {len(self.events)} events, completed={self.completed})"


def _scenario(s):
    return s if isinstance(s, Scenario) else load(s)


def run(scenario):
    """Runs a Scenario (or a path or YAML text) and returns its Result."""
    s = _scenario(scenario)
    return Result(*_sepdyn.run(s._path, s._text, s._sets))


class Analysis(dict):
    """analysis.json as a dict, with NumPy views: `eigenvalues` (complex), `A`, `B`, `C`, `D`,
    `equilibrium` (a dict) and `lyapunov` (the domain-of-attraction estimate, or None). Under a
    periodic disturbance there is no equilibrium: `multipliers` (complex) and `monodromy` hold
    the Floquet analysis instead, and the equilibrium's views are None."""

    def __init__(self, text):
        import numpy
        super().__init__(json.loads(text))
        self.multipliers = self.monodromy = None
        self.eigenvalues = self.A = self.B = self.C = self.D = None
        self.equilibrium = self.lyapunov = None
        if "floquet_multipliers" in self:
            self.multipliers = numpy.array(
                [complex(m["real"], m["imag"]) for m in self["floquet_multipliers"]])
            self.monodromy = numpy.array(self["monodromy"], dtype=float)
            return
        lin = self["linearization"]
        self.eigenvalues = numpy.array([complex(e["real"], e["imag"]) for e in self["eigenvalues"]])
        for name in ("A", "B", "C", "D"):  # B and D have no columns without actuators
            rows = lin[name]
            setattr(self, name, numpy.array(rows, dtype=float) if rows else numpy.zeros((0, 0)))
        self.equilibrium = self["equilibrium"]
        self.lyapunov = self.get("lyapunov")


def analyze(scenario):
    """`sepdyn analyze` without its options: the equilibrium, its linearisation (A, B, C, D), the
    eigenvalues, the delay margin of delayed feedback and the Lyapunov estimate of the domain of
    attraction; under a periodic disturbance, the Floquet multipliers."""
    s = _scenario(scenario)
    return Analysis(_sepdyn.analyze(s._path, s._text, s._sets))


def _in_python_terms(error, wordings):
    """The error with the command line's wording of what Python gave (`--set 'PATH=VALUE'`,
    `grid = PATH=FROM:TO:COUNT`) put as it was given: pairs (command line's, Python's)."""
    text = str(error)
    for command_line, python in wordings:
        text = text.replace(command_line, python)
    return InputError(text)


def _sweep_wordings(scenario, grid, random):
    """_in_python_terms' pairs for a sweep: the scenario's set() calls, and each axis given as a
    dict entry, as the whole axis and as one run's value of it."""
    out = [(f"--set '{a}'", "set({!r}, {})".format(*a.split("=", 1))) for a in scenario._sets]
    for name, axes in (("grid", grid), ("random", random)):
        if not isinstance(axes, dict):
            continue
        for path, spec in axes.items():
            given = f"{name}[{path!r}]"
            out += [(f"{name} = {a}", f"{given} = {spec!r}") for a in _axes({path: spec}, name)]
            out += [(f"{name} {path}:", f"{given}:"), (f"--set '{path}=", f"{given} at '")]
    return out


def _axes(axes, name):
    if axes is None:
        return []
    if isinstance(axes, dict):
        out = []
        for path, spec in axes.items():
            if name == "grid" and isinstance(spec, (tuple, list)):
                if len(spec) != 3:
                    raise InputError(f"grid[{path!r}] = {spec!r}: expected (from, to, count)")
                spec = f"{_value_text(spec[0])}:{_value_text(spec[1])}:{spec[2]}"
            out.append(f"{path}={spec}")
        return out
    if isinstance(axes, str):  # one axis, "PATH=FROM:TO:COUNT" (not a list of its characters)
        return [axes]
    return list(axes)


def sweep(scenario, grid=None, random=None, samples=1, seed=1, lhs=False, metrics=(), threads=0,
          runs=None, fixed_seeds=False, keep=0, keep_if="", keep_folder=""):
    """Many runs of one scenario, as `sepdyn sweep`: `grid` maps a field to (from, to, count)
    (or gives "PATH=FROM:TO:COUNT" texts), `random` maps a field to a distribution text
    ("uniform:A:B", "normal:M:SD", "lognormal:MU:S", "list:V,..."), drawn `samples` times from
    `seed` (Latin hypercube with `lhs`). Each run's noise and sea seeds are drawn from `seed` and
    its index (recorded in its `set`), unless `fixed_seeds`. Returns the table as a dict of
    columns (NumPy arrays for numbers, lists for texts), one row per run in run order; the same
    rows as sweep.csv. `runs` (indices) runs only those rows: a caller that spreads a sweep over
    workers (Dask, say) gets each run's row exactly as the whole sweep would. `keep` (the first
    runs) and `keep_if` (an expression over the row, as --keep-if) write those runs' time series
    into `keep_folder`/run-<index>/."""
    s = _scenario(scenario)
    if samples < 1:
        raise InputError(f"samples = {samples}: must be at least 1")
    if threads < 0:
        raise InputError(f"threads = {threads}: must be >= 0 (0: every core)")
    if keep < 0:
        raise InputError(f"keep = {keep}: must be >= 0 (runs kept)")
    if not 0 <= seed < 2**64:
        raise InputError(f"seed = {seed}: must be a whole number from 0 to 2**64 - 1")
    for r in runs or ():
        if int(r) < 0:
            raise InputError(f"runs = {r}: must be a run index (0, 1, ...)")
    try:
        return _sepdyn.sweep(s._path, s._text, s._sets, _axes(grid, "grid"),
                             _axes(random, "random"), int(samples), int(seed), bool(lhs),
                             bool(fixed_seeds), list(metrics), int(threads),
                             None if runs is None else [int(r) for r in runs], int(keep),
                             str(keep_if), os.fspath(keep_folder))
    except InputError as e:
        raise _in_python_terms(e, _sweep_wordings(s, grid, random)) from None
