"""fivelink: the five-link biped harness from Python.

The analytic model, numpy in and out (angles absolute, docs/conventions.md):

    >>> import numpy as np, fivelink
    >>> robot = fivelink.Robot("dehghani")
    >>> theta = np.array([0.15, 0.15, 0.0, np.pi - 0.15, np.pi - 0.15])
    >>> robot.mass_matrix(theta).shape
    (5, 5)

Robot(name, stance="left"): mass_matrix D(theta), coriolis C(theta,dtheta)
dtheta, coriolis_matrix, gravity G(theta), bias = C dtheta + G (so D
theta_ddot + bias = tau_gen, generalised forces on the absolute angles;
joint torques map through joint_torque_map()), inverse_dynamics,
forward_dynamics, energies, zeta, com, hip, swing_foot, Jacobians,
kinematics (dict), impact (rigid impact then relabelling) and relabel; the
stance foot sits at the origin, g = 9.81 m/s^2.

A whole run, of a scenario file or a dict of the same keys (parsed by the
same parser: a bad key raises ScenarioError with its one-line message; a
dict without "name" is named DICT_SCENARIO_NAME):

    >>> r = fivelink.run({"plant": {"robot": "dehghani"}, "stop": {"duration": 0.05}})
    >>> r.status, r.summary["scenario"]
    ('completed', 'python_scenario')

A run stepped from Python (Session: the same loop as run(); step(tau) holds
your 5 joint torques over one control period):

    >>> sim = fivelink.Session("scenarios/dehghani_nominal.toml")
    >>> obs = sim.reset(seed=0)
    >>> while not sim.done:
    ...     obs = sim.step()
    >>> sim.result().status
    'completed'

Gaits (fivelink.Gait), Gymnasium-style environments (fivelink.env.WalkEnv),
Python controllers (PythonController), sweeps in processes (sweep) and the
step cost (bench_step, fivelink.bench): python/README.md.
"""
import os as _os

from . import _paths

if _paths.DATA_DIR and _os.path.isdir(_paths.DATA_DIR):
    _os.environ.setdefault("FIVELINK_DATA_DIR", _paths.DATA_DIR)

import json as _json  # noqa: E402
import shutil as _shutil  # noqa: E402
import subprocess as _subprocess  # noqa: E402

from ._core import (  # noqa: E402,F401
    DICT_SCENARIO_NAME,
    Observation,
    Robot,
    ScenarioError,
    joint_torque_map,
    robot_names,
    score,
)
from . import _core  # noqa: E402
from ._results import RunResult, pandas_available, read_results_table  # noqa: E402,F401

__all__ = ["Robot", "Observation", "ScenarioError", "RunResult", "SweepResult", "Session", "Gait",
           "PythonController", "joint_torque_map", "robot_names", "run", "sweep", "bench_step", "program",
           "pandas_available", "DICT_SCENARIO_NAME", "score"]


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


class Gait(_core.Gait):
    """A gait file (models/gaits/*.json), read by the harness's gait-file
    reader; a relative path is looked up as scenario files do (from the
    working folder, then under the data folder).

    q(s), dq_ds(s), ddq_ds2(s): q_d(s) of seed 002 eq. (34) and its
    derivatives in s (rad; a number gives 5 values, a sequence of n an
    n x 5 array); sdot0 (1/s), robot (the robot it was designed for),
    stance, step_length (m), mu, coefficients (5 x 6);
    start_state(zeta_scale=1.0) -> (theta, dtheta), the start every walking
    run on this gait takes (initial.gait with initial.zeta_scale).

    >>> import numpy as np, fivelink
    >>> g = fivelink.Gait("models/gaits/dehghani_step035.json")
    >>> theta, dtheta = g.start_state()
    >>> bool(np.allclose(theta, g.q(0.0))), bool(np.allclose(dtheta, g.dq_ds(0.0) * g.sdot0))
    (True, True)
    >>> g.q([0.0, 0.5, 1.0]).shape
    (3, 5)
    """

    def __repr__(self):
        return f"Gait({self.path!r}, robot={self.robot!r}, sdot0={self.sdot0:.4f})"


class Session(_core.Session):
    """One run stepped from Python: Session(scenario, controller=None,
    trace=True) with a scenario file or dict and, optionally, a Python
    controller (then it, not the scenario's [controller], computes).

    reset(seed=None) -> obs: a fresh run from the scenario's start (a
    gait's start with initial.gait), disturbances armed; seed derives the
    seeds of the seeded disturbances (sensor noise, rough ground) as a sweep
    derives its runs' seeds; None keeps the scenario's.
    step() -> obs: one control period with the controller; step(tau): the
    controller still computes (its phase and touchdown arming stay current)
    but your 5 joint torques tau (N m, the current stance chain's stance
    ankle, stance knee, stance hip, swing hip, swing knee) are held over the
    period. Touchdowns, disturbances, evaluators and stop rules are run()'s.
    obs is one fivelink.Observation updated in place each step (its arrays
    are read-only views; copy them to keep values); it is the plant's true
    measurement, sensing disturbances act on what the controller sees.
    done, status, error, t, touchdowns, engine_steps, engine_steps_per_step,
    timestep, duration, max_steps.
    result(out=None, plots=False) -> RunResult once done: the same as run()
    of the scenario gives (with out, the same files).
    state() -> dict: the plant's full physics (t, qpos, qvel, act, ctrl,
    qacc_warmstart, qfrc_applied, xfrc_applied), theta/dtheta/stance, and
    what restores the rest; set_state(state) restores it by replaying the
    run to that step with the same torques (so the controller, the
    disturbances and the evaluators are where they were), then writes any
    plant values you edited in the dict (a perturbed rollout start).

    >>> import numpy as np, fivelink
    >>> sim = fivelink.Session("scenarios/dehghani_nominal.toml")
    >>> obs = sim.reset()
    >>> for _ in range(100):
    ...     obs = sim.step()
    >>> saved = sim.state()
    >>> a = [sim.step().theta.copy() for _ in range(50)]
    >>> sim.set_state(saved)
    >>> b = [sim.step().theta.copy() for _ in range(50)]
    >>> all(np.array_equal(x, y) for x, y in zip(a, b))
    True
    """

    def __init__(self, scenario, controller=None, trace=True):
        super().__init__(scenario if isinstance(scenario, dict) else _os.fspath(scenario), controller, trace)

    def result(self, out=None, plots=False):
        raw = super().result("" if out is None else _os.fspath(out), plots)
        return RunResult(raw, out)

    def __repr__(self):
        return f"Session({self.name!r}, t={self.t:.4f}, status={self.status!r}, done={self.done})"


class SweepResult(dict):
    """The merged summary.json object of a sweep (a dict), with `table`
    (results.csv: a pandas DataFrame when pandas is importable, else a list
    of dicts of strings) and `out` (the sweep folder)."""

    def __init__(self, summary, out):
        super().__init__(summary)
        self.out = out
        self.table = read_results_table(out)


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
    `out` (results.csv, summary.json, sweep.json). Returns a SweepResult:
    the merged summary.json object, with .table (results.csv as a pandas
    DataFrame when pandas is importable); raises RuntimeError with the
    program's stderr when a process fails."""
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
        return SweepResult(_json.load(f), out)


def _check(done):
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(done.args)} exited with {done.returncode}: {done.stderr.strip()}")


from . import env  # noqa: E402,F401  (fivelink.env.WalkEnv; imports without gymnasium)
