"""underact from Python: a robot's dynamics, kinematics and torque laws on NumPy arrays, and
simulation runs of scenarios.

    import underact
    robot = underact.load("robots/uarm2.yaml")
    M = robot.mass_matrix([0.1, 0.2])                 # (2, 2)
    tau_a, status = robot.joint_torque(q, qd, qc_dd)  # eq. (20); q: (N, n) for N states
    run = underact.simulate("scenarios/J1.yaml")
    run.trajectory["t"], run.summary["brake_times_s"]

The reference is docs/python.md.
"""

import dataclasses
import os
import typing

# An installed package finds underact-gen (for arms that are not compiled in) beside its
# underact program; _install_paths.py is written by `cmake --install` only.
try:
    from . import _install_paths
except ImportError:
    _install_paths = None
if _install_paths is not None and "UNDERACT_GEN" not in os.environ:
    _gen = os.path.normpath(os.path.join(os.path.dirname(__file__), _install_paths.UNDERACT_GEN))
    if os.path.isfile(_gen):
        os.environ["UNDERACT_GEN"] = _gen

import numpy

from ._underact import Robot, SpecError, excite, identify, load, to_yaml, _simulate, _sweep

def _derivatives(self, q, qd, tau):
    """(dqdd_dq, dqdd_dqd, Minv) of the forward dynamics qdd = M^-1 (tau - b), eq. (1) solved:
    forward_dynamics_derivatives under a shorter name (docs/python.md)."""
    return self.forward_dynamics_derivatives(q, qd, tau)


Robot.derivatives = _derivatives

__all__ = [
    "Robot", "SpecError", "SimulationResult", "SweepResult", "excite", "identify", "load",
    "simulate", "sweep", "to_yaml"
]


@dataclasses.dataclass(frozen=True)
class SimulationResult:
    """One run: `trajectory` maps each column of trajectory.csv (docs/scenario.md, "Outputs")
    to a float64 array over the logged rows; `summary` is summary.json's dict."""

    trajectory: typing.Dict[str, numpy.ndarray]
    summary: typing.Dict[str, typing.Any]

    @property
    def columns(self) -> typing.List[str]:
        """The trajectory's column names, in trajectory.csv's order."""
        return list(self.trajectory)

    def __repr__(self) -> str:
        rows = len(self.trajectory["t"]) if "t" in self.trajectory else 0
        return (f"<underact.SimulationResult {self.summary.get('scenario')!r}: {rows} rows, "
                f"{len(self.trajectory)} columns, converged {self.summary.get('converged')}>")


def _result(trajectory, summary) -> SimulationResult:
    columns, values = trajectory
    return SimulationResult({name: values[i] for i, name in enumerate(columns)}, summary)


def simulate(scenario, backend=None) -> SimulationResult:
    """Runs one scenario, as `underact simulate` does (writing nothing).

    scenario: a path (str or os.PathLike) to a scenario file, or a dict in the scenario schema
    (docs/scenario.md): it is written as YAML (to_yaml) and read by the same parser, so its
    errors are the file's, named `<dict>:LINE:COL` (LINE:COL in to_yaml's text), and its
    relative paths (robot, match_peak_torque) are relative to the current folder.
    backend: None (generated kernels where available), 'numeric' or 'generated'.
    Raises SpecError for a bad scenario.
    """
    return _result(*_simulate(scenario, backend))


@dataclasses.dataclass(frozen=True)
class SweepResult:
    """A sweep's cases and summary (docs/sweep.md, "Outputs"). `cases` maps each column of
    cases.csv to its values over the cases, in case order: a float64 array where every cell is
    a number or a bool (1.0, 0.0) or empty (NaN), else a list (str and None: `scenario`, `status`,
    `error`, `diagnosis`). `case_summaries[i]` is case i's summary.json dict (None for a case
    that failed at run time); `summary` is the sweep's summary.json dict."""

    cases: typing.Dict[str, typing.Any]
    case_summaries: typing.List[typing.Optional[typing.Dict[str, typing.Any]]]
    summary: typing.Dict[str, typing.Any]

    @property
    def columns(self) -> typing.List[str]:
        """cases.csv's column names, in its order."""
        return list(self.cases)

    def __len__(self) -> int:
        return len(self.case_summaries)

    def __repr__(self) -> str:
        return (f"<underact.SweepResult {self.summary.get('sweep')!r}: {len(self)} cases, "
                f"{len(self.cases)} columns>")


def sweep(path, threads=0) -> SweepResult:
    """Runs a sweep file, as `underact sweep` does, on `threads` threads (0: every core),
    writing nothing (no journal, outputs or figures). The cases are the same whatever the thread
    count. Raises SpecError for a bad sweep file or a value a scenario rejects (every case is
    checked before any runs); a case that fails at run time is recorded, not raised."""
    columns, cases, summaries, summary = _sweep(path, threads)
    return SweepResult({name: cases[name] for name in columns}, summaries, summary)
