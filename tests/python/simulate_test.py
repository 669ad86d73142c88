"""underact.simulate: the command line's summary and trajectory, scenario dicts, and errors
with the file's message."""

import csv
import json
import os

import numpy
import pytest

import underact
from conftest import run_underact

J1 = {  # scenarios/J1.yaml as a dict (the robot relative to the source tree)
    "name": "J1",
    "robot": "robots/uarm2.yaml",
    "delta": 1.0,
    "duration_s": 10.0,
    "control_period_s": 0.001,
    "substeps": 4,
    "initial_deg": [-45, 90],
    "friction": {"viscous": 0.001, "coulomb": 0.002},
    "friction_smoothing_rad_s": 0.01,
    "torque_limit": 50.0,
    "controller": {
        "type": "joint_vsc",
        "setpoint_deg": [90, 0],
        "controlled": {"gamma": 12, "P": 25, "eps": 0.1},
        "braked": {"gamma": 12, "P": 25, "eps": 0.1},
        "brake": {"position_rad": 0.0015, "velocity_rad_s": 0.001},
        "wrap_after_brake": "once",
    },
}


def copy(d):
    return json.loads(json.dumps(d))


@pytest.fixture(scope="module")
def j1_cli(tmp_path_factory):
    """`underact simulate scenarios/J1.yaml`: its summary.json and trajectory.csv."""
    out = tmp_path_factory.mktemp("j1")
    source = os.environ.get("UNDERACT_SOURCE_DIR")
    cli = run_underact("simulate", f"{source}/scenarios/J1.yaml", "--out", out)
    assert cli.returncode == 0, cli.stderr
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    return json.loads((out / "summary.json").read_text()), rows


def test_simulate_j1_equals_the_command_line(source_dir, j1_cli):
    summary, rows = j1_cli
    run = underact.simulate(source_dir / "scenarios/J1.yaml")
    assert run.summary == summary
    assert run.summary["converged"] and run.summary["brake_times_s"] == [1.423]
    assert repr(run) == "<underact.SimulationResult 'J1': 10001 rows, 14 columns, converged True>"
    assert run.columns == rows[0]
    values = numpy.array(rows[1:], dtype=float)  # 17 significant digits: exact
    for i, name in enumerate(run.columns):
        column = run.trajectory[name]
        assert column.dtype == numpy.float64 and column.shape == (len(rows) - 1,), name
        numpy.testing.assert_array_equal(column, values[:, i], err_msg=name)


def test_a_scenario_dict_runs_like_its_file(source_dir, j1_cli, monkeypatch):
    monkeypatch.chdir(source_dir)  # a dict's relative paths are relative to the current folder
    run = underact.simulate(J1)
    assert run.summary == j1_cli[0]
    numpy_j1 = copy(J1)
    numpy_j1["initial_deg"] = numpy.array([-45.0, 90.0])
    numpy_j1["controller"]["controlled"]["P"] = numpy.float64(25)
    numpy_j1["substeps"] = numpy.int64(4)
    numpy_j1["robot"] = source_dir / "robots/uarm2.yaml"  # os.PathLike
    assert underact.simulate(numpy_j1).summary == j1_cli[0]


def test_a_dict_without_name_is_named_after_dict(source_dir, monkeypatch):
    monkeypatch.chdir(source_dir)
    d = copy(J1)
    del d["name"]
    d["duration_s"] = 0.01
    assert underact.simulate(d).summary["scenario"] == "<dict>"


def test_backend_numeric_gives_the_same_run(source_dir, j1_cli):
    run = underact.simulate(source_dir / "scenarios/J1.yaml", backend="numeric")
    assert run.summary["backend"] == "numeric"
    assert run.summary["brake_times_s"] == j1_cli[0]["brake_times_s"]
    assert run.summary["settle_time_s"] == j1_cli[0]["settle_time_s"]


def test_to_yaml_writes_the_schema(source_dir):
    text = underact.to_yaml(J1)
    assert text.startswith('name: "J1"\nrobot: "robots/uarm2.yaml"\ndelta: 1.0\n')
    assert "initial_deg: [-45, 90]\n" in text
    assert '  wrap_after_brake: "once"\n' in text
    assert underact.to_yaml({"a": None, "b": True, "c": [1e-05, 2 ** 70]}) == \
        "a: ~\nb: true\nc: [1e-05, 1180591620717411303424]\n"


def test_errors_in_a_dict_name_its_line_in_the_yaml_text(source_dir, monkeypatch):
    monkeypatch.chdir(source_dir)
    d = copy(J1)
    d["controller"]["controlled"]["gamma"] = -1
    with pytest.raises(underact.SpecError) as e:
        underact.simulate(d)
    line = underact.to_yaml(d).splitlines().index("    gamma: -1") + 1
    assert str(e.value) == f"<dict>:{line}:12: error: controller.controlled.gamma: must be " \
                           "positive, got '-1'"
    assert (e.value.file, e.value.line, e.value.column) == ("<dict>", line, 12)


def test_a_quoted_number_is_an_error_as_in_a_file(source_dir, monkeypatch):
    monkeypatch.chdir(source_dir)
    d = copy(J1)
    d["delta"] = "1.0"
    with pytest.raises(underact.SpecError) as e:
        underact.simulate(d)
    assert e.value.message.startswith("delta: ")
    assert "'1.0'" in e.value.message


def test_a_scenario_files_error_is_the_command_lines(tmp_path, source_dir):
    bad = tmp_path / "bad.yaml"
    bad.write_text((source_dir / "scenarios/J1.yaml").read_text()
                   .replace("../robots/uarm2.yaml", str(source_dir / "robots/uarm2.yaml"))
                   .replace("substeps: 4", "substeps: 0"))
    cli = run_underact("simulate", bad, "--out", tmp_path / "out")
    assert cli.returncode == 2
    with pytest.raises(underact.SpecError) as e:
        underact.simulate(bad)
    assert str(e.value) == cli.stderr.strip()
    assert e.value.file == str(bad) and e.value.line == 7
    with pytest.raises(underact.SpecError) as e:
        underact.simulate(tmp_path / "missing.yaml")
    assert e.value.message == "cannot open file"


def test_values_that_are_not_yaml_are_type_errors():
    with pytest.raises(TypeError) as e:
        underact.simulate({"controller": {"gains": object()}})
    assert str(e.value) == "scenario['controller']['gains']: cannot write a object as YAML"
    with pytest.raises(TypeError) as e:
        underact.simulate({1: 2})
    assert str(e.value) == "scenario: keys must be str, got 1"
    with pytest.raises(ValueError) as e:
        underact.simulate("scenarios/J1.yaml", backend=3)
    assert str(e.value) == "backend: 3 is not a backend (None, 'numeric' or 'generated')"
