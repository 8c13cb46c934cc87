"""fivelink: the five-link biped harness from Python.

    import fivelink
    robot = fivelink.Robot("muwu2004")          # analytic model, numpy in/out
    D = robot.mass_matrix(theta)
    r = fivelink.run("scenarios/baseline_muwu_stand.toml")
    r.status, r.summary["metrics"], r.trace["t"]
    r = fivelink.run({"plant": {"robot": "dehghani"}, ...}, controller=MyController())

Model (Robot(name, stance="left")): mass_matrix D(θ), coriolis C(θ,θ̇)θ̇,
coriolis_matrix, gravity G(θ), bias = C(θ,θ̇)θ̇ + G(θ) (so D θ̈ + bias =
τ_gen, generalised forces on the absolute angles; joint torques map through
joint_torque_map()), inverse_dynamics, forward_dynamics, energies, zeta,
com, hip, swing_foot, Jacobians, kinematics (dict), impact (rigid impact
then relabelling: the post-impact state) and relabel. Angles are absolute
(docs/conventions.md), the stance foot sits at the origin, g = 9.81 m/s².

Runs: run(scenario, controller=None, out=None) with a scenario file or a dict
of the same keys as the TOML (parsed by the same parser: a bad key raises
ScenarioError with the parser's one-line message). With a Python controller
(see PythonController below) the scenario's [controller] table is ignored.
sweep(sweep_file, out, jobs) runs a sweep as `jobs` processes of the
fivelink program (one shard each) and merges them.
"""
import os as _os

from . import _paths

if _paths.DATA_DIR and _os.path.isdir(_paths.DATA_DIR):
    _os.environ.setdefault("FIVELINK_DATA_DIR", _paths.DATA_DIR)

import json as _json  # noqa: E402
import shutil as _shutil  # noqa: E402
import subprocess as _subprocess  # noqa: E402

from ._core import (  # noqa: E402,F401
    Observation,
    Robot,
    ScenarioError,
    joint_torque_map,
    robot_names,
)
from . import _core  # noqa: E402

__all__ = ["Robot", "Observation", "ScenarioError", "RunResult", "PythonController", "joint_torque_map",
           "robot_names", "run", "sweep", "bench_step", "program"]


class PythonController:
    """The interface a Python controller implements (duck-typed: any object
    with these methods works; subclassing is optional).

    obs (fivelink.Observation): t (s), stance (0 left / 1 right), theta,
    dtheta (absolute, rad, rad/s), p_W_base, v_W_base, p_W_hip, v_W_hip
    (m, m/s), foot_force_W (2 x 2, N, per leg), foot_contact (2 bool). The
    arrays are read-only numpy views onto the harness's buffers, valid during
    the call only (copy them to keep values).
    """

    def stance(self):
        """Chain-base leg: 0 / "left" or 1 / "right"."""
        return 0

    def reset(self, obs):
        """Called once before the first compute()."""

    def compute(self, obs, dt):
        """Return the 5 joint torques (N m): stance ankle, stance knee,
        stance hip, swing hip, swing knee (model::jointTorqueMap order)."""
        raise NotImplementedError

    def walks(self):
        """True: the harness detects touchdowns and calls on_touchdown()."""
        return False

    def touchdown_armed(self):
        """Whether a touchdown may be detected now (walking controllers)."""
        return True

    def on_touchdown(self, obs):
        """State relabelled onto the new stance leg; switch stance() here."""

    # Optional: signals() -> list of dicts {name, unit, quantity, meaning,
    # index, foot, axis, coordinate} (controllers/controller.h SignalInfo)
    # and signal_values() -> one number per signal, read after each call.


class RunResult:
    """A finished run: status (str), summary (the summary.json object),
    trace (dict column -> numpy array, full double precision), trace_columns
    (list of {name, unit, quantity, meaning}), steps (per-step dicts of a
    walking run, else []), error (str, "" unless status is "error"),
    out (the output folder or None)."""

    def __init__(self, raw, out):
        self.status = raw["status"]
        self.summary = _json.loads(raw["summary_json"])
        self.trace_columns = raw["trace_columns"]
        data = raw["trace_data"]
        self.trace = {c["name"]: data[:, j].copy() for j, c in enumerate(self.trace_columns)}
        self.steps = list(self.summary.get("per_step") or [])
        self.error = self.summary.get("error", "") or ""
        self.out = out

    def __repr__(self):
        return f"RunResult(status={self.status!r}, rows={len(next(iter(self.trace.values()), []))})"


def run(scenario, controller=None, out=None, plots=False, render=False, trace=True):
    """Run one scenario (a path or a dict of scenario keys) with its own
    controller, or with `controller` (a Python object, see PythonController).
    With `out`, write the normal outputs there (summary.json, schema.json,
    trace.csv, scenario.resolved.toml, error.log after a Python exception;
    plots/ when plots=True, frames with render=True). Returns a RunResult."""
    raw = _core.run(scenario if isinstance(scenario, dict) else _os.fspath(scenario), controller,
                    "" if out is None else _os.fspath(out), plots, render, trace)
    return RunResult(raw, out)


def bench_step(scenario, controller=None, batches=21, steps=200):
    """Median thread-CPU ns per bare engine step and per harness step with
    `controller` (None = the scenario's own), and their ratio (dict)."""
    return _core.bench_step(scenario if isinstance(scenario, dict) else _os.fspath(scenario), controller,
                            batches, steps)


def program():
    """Path of the fivelink program: $FIVELINK_PROGRAM, the one beside this
    package (build tree or install prefix), else `fivelink` on PATH."""
    for candidate in (_os.environ.get("FIVELINK_PROGRAM"), _paths.PROGRAM):
        if candidate and _os.access(candidate, _os.X_OK):
            return candidate
    found = _shutil.which("fivelink")
    if not found:
        raise FileNotFoundError("fivelink program not found (set FIVELINK_PROGRAM)")
    return found


def sweep(sweep_file, out, jobs=1):
    """Run a sweep file as `jobs` processes of `fivelink sweep --shard K/jobs
    --jobs 1` (shard folders out/shards/K), then `fivelink merge` them into
    `out` (results.csv, summary.json, sweep.json). Returns the merged summary.json object;
    raises RuntimeError with the program's stderr when a process fails."""
    exe = program()
    out = _os.fspath(out)
    jobs = max(1, int(jobs))
    if jobs == 1:
        _check(_subprocess.run([exe, "sweep", _os.fspath(sweep_file), "--out", out, "--jobs", "1",
                                "--no-progress"], capture_output=True, text=True))
    else:
        shards = [_os.path.join(out, "shards", f"{k}") for k in range(1, jobs + 1)]
        procs = [_subprocess.Popen([exe, "sweep", _os.fspath(sweep_file), "--out", d, "--jobs", "1",
                                    "--shard", f"{k}/{jobs}", "--no-progress"],
                                   stdout=_subprocess.PIPE, stderr=_subprocess.PIPE, text=True)
                 for k, d in enumerate(shards, 1)]
        for p in procs:
            stdout, stderr = p.communicate()
            _check(_subprocess.CompletedProcess(p.args, p.returncode, stdout, stderr))
        _check(_subprocess.run([exe, "merge", *shards, "--out", out], capture_output=True, text=True))
    with open(_os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return _json.load(f)


def _check(done):
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(done.args)} exited with {done.returncode}: {done.stderr.strip()}")
