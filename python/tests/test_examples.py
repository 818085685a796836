"""Every example deck run through coning.run gives the summary the CLI
writes, to the last printed digit (issue 13): the same leaves golden.py
compares (wall-clock times, the version, the deck path and docs left
out). The CLI runs in a subprocess while the package runs the same deck
in this process, so the two share the machine's two cores.

Where the CLI writes a main time series (MAIN_SERIES), the run must have
it in memory too, and it is checked against the CLI's file: same rows,
and each column in SI times its display scale equal to the CSV's value
to its 10 printed digits
(a second, independent path: the CSV writer formats the display values
with %.10g, so the tolerance is half a unit in the 10th digit)."""
import csv
import json
import math
import os
import subprocess

import pytest

import coning
from conftest import CLI, example_decks, leaves

DECKS = example_decks()

# the main series' file of each analysis that writes one: simulate, the
# stability runs, roll_resonance and despin (mode run) timeseries.csv, the
# projectile trajectory trajectory.csv, flex_response (history: true) the
# deck's case history.csv; the others' CSVs are not coning.run's series
MAIN_SERIES = {"simulate": "timeseries.csv",
               "missile_stability": "timeseries.csv",
               "projectile_stability": "timeseries.csv",
               "roll_resonance": "timeseries.csv",
               "despin": "timeseries.csv",
               "trajectory": "trajectory.csv",
               "flex_response": "history.csv"}
# analyses whose series has columns of their own (not the model's outputs)
OWN_COLUMNS = {"despin"}


def test_every_example_is_found():
    assert len(DECKS) > 70  # examples/**.yaml with a model: key


@pytest.mark.parametrize("deck", DECKS)
def test_example_same_summary_as_cli(deck, tmp_path):
    out = tmp_path / "cli"
    proc = subprocess.Popen([CLI, "run", deck, "--out", str(out), "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        r = coning.run(deck, progress=False)
        py_err = None
    except coning.ConingError as e:  # none is expected (all exit 0)
        r, py_err = None, e
    _, err = proc.communicate()
    assert proc.returncode == 0, err
    assert py_err is None, str(py_err)
    with open(out / "summary.json") as fh:
        want = leaves(fh.read())
    got = leaves(r.summary_text)
    assert got == want
    assert r.status == "ok"
    name = MAIN_SERIES.get(r.analysis)
    if name is not None and (out / name).exists():
        assert r.timeseries is not None, (r.analysis, name)
        _same_series(r, out / name)


def _same_series(r, path):
    # the series' own display scales: a configurable model's columns (the
    # spinner's dampers) depend on the case, not only on the catalogue
    scale = r.timeseries.attrs["display_scale"]
    cat = coning.model(r.model)
    if r.analysis not in OWN_COLUMNS and not any(
            p["type"].startswith("record") for p in cat["parameters"]):
        assert all(scale[o["name"]] == o["display_scale"]
                   for o in cat["outputs"])
    with open(path) as fh:
        rows = list(csv.reader(fh))
    head, body = rows[0], rows[1:]
    df = r.timeseries
    assert len(body) == len(df)
    # the file has t and the first outputs (missile_stability: 7 of them)
    assert 1 < len(head) <= 1 + len(df.columns)
    for j, name in enumerate((["t"] + list(df.columns))[:len(head)]):
        assert head[j] == name or head[j].startswith(name + "_"), (j, name)
        col = (df.index.values if j == 0 else df[name].values *
               scale.get(name, 1.0))
        for i in range(0, len(body), max(1, len(body) // 50)):
            c = float(body[i][j])
            v = col[i]
            if math.isnan(c):
                assert math.isnan(v)
                continue
            assert abs(v - c) <= 5e-10 * max(abs(c), 1e-300) + 1e-300 or \
                float("%.10g" % v) == c, (name, i, v, c)


@pytest.mark.parametrize("deck", ["examples/aec/gyrostat_rigid.yaml",
                                  "examples/coning/missile_finned.yaml"])
def test_run_with_out_writes_the_cli_files(deck, tmp_path):
    """coning.run(deck, out=DIR) writes the files `coning run DECK --out DIR`
    writes: the same names (manifest.json), every CSV byte for byte, the
    same summary leaves; Result.files points at them."""
    p = subprocess.run([CLI, "run", deck, "--out", str(tmp_path / "cli"),
                        "--quiet"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    r = coning.run(deck, out=tmp_path / "py", progress=False)
    man = {}
    for side in ("cli", "py"):
        with open(tmp_path / side / "manifest.json") as fh:
            man[side] = sorted(f["name"] for f in json.load(fh)["files"])
    assert man["py"] == man["cli"]
    assert sorted(r.files) == sorted(set(man["py"]) | {"summary.json"})
    for name in man["cli"]:
        if name.endswith(".csv"):
            assert (tmp_path / "py" / name).read_bytes() == (
                tmp_path / "cli" / name).read_bytes(), name
    with open(tmp_path / "cli" / "summary.json") as fh:
        assert leaves(r.summary_text) == leaves(fh.read())
    assert os.path.exists(r.files["summary.json"])
