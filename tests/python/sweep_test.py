"""underact.sweep: the command line's cases.csv and summary.json, on any thread count, and
errors with the sweep file's message."""

import csv
import json
import math

import numpy
import pytest

import underact
from conftest import SOURCE_DIR, run_underact


def write_sweep(tmp_path, source_dir, axes, name="small"):
    """A sweep of short J1 and J2 runs (0.3 s each) over `axes` (YAML lines)."""
    path = tmp_path / f"{name}.yaml"
    scenarios = source_dir / "scenarios"
    path.write_text(
        f"scenarios: [{scenarios / 'J1.yaml'}, {scenarios / 'J2.yaml'}]\n"
        "axes:\n"
        "  - {key: duration_s, values: [0.3]}\n" + axes)
    return path


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    path = write_sweep(tmp, SOURCE_DIR, "  - {key: delta, values: [0.8, 1.2]}\n"
                                        "  - {key: 'initial_deg[1]', values: [80, 100]}\n")
    out = tmp / "out"
    cli = run_underact("sweep", path, "--out", out, "--threads", 1)
    assert cli.returncode == 0, cli.stderr
    return path, out


def test_sweep_equals_the_command_line(small):
    path, out = small
    result = underact.sweep(path, threads=2)
    assert isinstance(result, underact.SweepResult)
    assert len(result) == 2 * 2 * 2
    assert result.summary == json.loads((out / "summary.json").read_text())
    with open(out / "cases.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert result.columns == rows[0]
    for c, name in enumerate(rows[0]):
        values = result.cases[name]
        cells = [row[c] for row in rows[1:]]
        if isinstance(values, numpy.ndarray):
            assert values.dtype == numpy.float64 and values.shape == (len(result),)
            for v, cell in zip(values, cells):
                if cell == "":
                    assert math.isnan(v), name
                else:
                    expected = {"true": 1.0, "false": 0.0}.get(cell)
                    assert v == (expected if expected is not None else float(cell)), name
        else:
            assert [("" if v is None else str(v)) for v in values] == cells, name
    for i, s in enumerate(result.case_summaries):
        assert s is not None and s["converged"] == bool(result.cases["converged"][i])


def test_sweep_is_the_same_on_one_and_two_threads(small):
    path, _ = small
    one, two = underact.sweep(path, threads=1), underact.sweep(path, threads=2)
    assert one.summary == two.summary
    assert one.case_summaries == two.case_summaries


def test_sweep_errors_carry_the_sweep_files_message(tmp_path, source_dir):
    path = write_sweep(tmp_path, source_dir, "  - {key: delta, values: [1.0, -2]}\n", "bad")
    with pytest.raises(underact.SpecError) as e:
        underact.sweep(path)
    cli = run_underact("sweep", path, "--out", tmp_path / "out")
    assert cli.returncode == 2
    assert str(e.value) == cli.stderr.strip()
    assert e.value.file == str(path) and e.value.line == 4
    assert not (tmp_path / "out").exists()
    with pytest.raises(ValueError, match="threads"):
        underact.sweep(path, threads=-1)
