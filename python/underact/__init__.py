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

from ._underact import Robot, SpecError, load, to_yaml, _simulate

__all__ = ["Robot", "SpecError", "SimulationResult", "load", "simulate", "to_yaml"]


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


# underact.sweep (the sweep issue) is not here yet: it will be one more binding beside
# _simulate, returning its runs' summaries through the same conversion (simulate.h, to_python).
