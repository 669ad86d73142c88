"""underact.excite: the exciting run `underact excite` writes, the same scenario for the same
options (its keywords the command's flags), written to `out` or only returned; a bad option is a
ValueError naming the keyword."""

import pytest

import underact
from conftest import SOURCE_DIR, run_underact

# A short, cheap run: 2 s, two harmonics, one start of 10 iterations.
OPTIONS = dict(duration=2, harmonics=2, restarts=1, iterations=10)
FLAGS = ["--duration", "2", "--harmonics", "2", "--restarts", "1", "--iterations", "10"]


def test_excite_writes_the_commands_scenario(source_dir, tmp_path):
    robot = source_dir / "robots/uarm2.yaml"
    out = tmp_path / "py" / "excite.yaml"
    out.parent.mkdir()
    run = underact.excite(robot, out=out, **OPTIONS)
    assert out.read_text() == run["scenario"]
    assert "  type: trajectory\n" in run["scenario"]
    assert run["condition"] >= 1 and run["evaluations"] > 1
    assert run["a"].shape == run["b"].shape == (1, 2)
    assert run["q0"].shape == run["peak_speed"].shape == (2,)
    assert run["peak_torque"][0] <= run["torque_limit"][0] == 5.0
    # The command with the same flags writes the same file (beside it, the same robot: path).
    cli = tmp_path / "cli" / "excite.yaml"
    cli.parent.mkdir()
    r = run_underact("excite", "--robot", robot, "--out", cli, *FLAGS)
    assert r.returncode == 0, r.stderr
    assert cli.read_text() == run["scenario"]
    # It plays: simulate runs the written scenario with the tracker.
    assert underact.simulate(out).summary["controller"] == "trajectory"


def test_excite_under_another_gravity_plays_under_it(source_dir, tmp_path):
    # The U-ARM lies horizontal: the run is optimised and written under gravity 0, 0, and the
    # command with --gravity writes the same file.
    robot = source_dir / "robots/uarm2.yaml"
    out = tmp_path / "excite.yaml"
    run = underact.excite(robot, out=out, gravity=[0, 0], **OPTIONS)
    assert "\ngravity: [0, 0]\n" in run["scenario"]
    cli = tmp_path / "cli.yaml"
    r = run_underact("excite", "--robot", robot, "--out", cli, "--gravity", "0,0", *FLAGS)
    assert r.returncode == 0, r.stderr
    assert cli.read_text() == run["scenario"]
    with pytest.raises(ValueError, match="^gravity: expected 2 values for the planar arm"):
        underact.excite(robot, gravity=[0, 0, -9.81], **OPTIONS)


def test_excite_without_out_writes_nothing(source_dir, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run = underact.excite(source_dir / "robots/uarm2.yaml", **OPTIONS)
    assert run["scenario"].startswith("# An exciting run of uarm2")
    assert list(tmp_path.iterdir()) == []


def test_a_bad_option_is_a_value_error_naming_the_keyword(source_dir, tmp_path):
    robot = source_dir / "robots/uarm2.yaml"
    with pytest.raises(ValueError, match=r"^duration: -1 is not in \(0, 10000\]$"):
        underact.excite(robot, out=tmp_path / "x.yaml", duration=-1)
    with pytest.raises(ValueError, match="initial_deg: 3 values, robot 'uarm2' has 2 joints"):
        underact.excite(robot, initial_deg=[1, 2, 3])
    with pytest.raises(ValueError, match="raise max_speed, max_passive_speed, max_torque"):
        underact.excite(robot, max_torque=0.01, duration=1, restarts=1, iterations=5)
    assert not (tmp_path / "x.yaml").exists()
