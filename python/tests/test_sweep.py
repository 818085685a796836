"""coning.sweep on concurrent.futures executors (issue 13): a process pool
writes results.csv byte for byte as `coning run` does; the DataFrame holds
the same numbers, in the grid's shape; threads, processes and chunk sizes
give the same table; per-case histories on request end where the case's
summary says."""
import concurrent.futures as cf
import csv
import io
import math
import os

import pytest

import coning
from conftest import SRC, cli


@pytest.fixture(scope="module")
def deck_file(tmp_path_factory):
    """examples/aec/sweep.yaml made smaller as tests/cli/sweep_mpi.sh does
    (4 min, 7 x 3 cases), and a case that fails (a negative damping c is
    outside its range) so that error rows are compared too."""
    with open(os.path.join(SRC, "examples", "aec", "sweep.yaml")) as fh:
        text = fh.read()
    text = text.replace('t_end: "20 min"', 't_end: "4 min"').replace(
        "n: 5, scale: log", "n: 7, scale: log")
    d = tmp_path_factory.mktemp("sweep")
    p = d / "deck.yaml"
    p.write_text(text)
    return p


@pytest.fixture(scope="module")
def cli_csv(deck_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "o"
    p = cli("run", str(deck_file), "--out", str(out), "--threads", "2",
            "--quiet")
    assert p.returncode == 0, p.stderr
    return (out / "results.csv").read_bytes()


def test_process_pool_equals_cli_byte_for_byte(deck_file, cli_csv, tmp_path):
    with cf.ProcessPoolExecutor(max_workers=2) as ex:
        df = coning.sweep(str(deck_file), executor=ex, out=tmp_path / "py",
                          progress=False)
    assert (tmp_path / "py" / "results.csv").read_bytes() == cli_csv
    # the frame: the grid's shape and the numbers of the CSV, exactly
    assert df.attrs["shape"] == (7, 3)
    assert len(df) == 21
    rows = list(csv.reader(io.StringIO(cli_csv.decode())))
    head, body = rows[0], rows[1:]
    assert head[1].startswith("parameters.c") and head[2].startswith(
        "initial.cone")
    names = list(df.columns)
    assert names[:3] == ["parameters.c", "initial.cone", "status"]
    assert df.attrs["units"]["coning_rate_end"] == "1/s"
    for k, row in enumerate(body):
        assert int(row[0]) == k
        assert df["parameters.c"].iloc[k] == float(row[1])
        assert df["initial.cone"].iloc[k] == float(row[2])
        assert df["status"].iloc[k] == row[3]
        for j, name in enumerate(names[3:-1]):
            v, c = df[name].iloc[k], float(row[4 + j])
            assert (math.isnan(v) and math.isnan(c)) or v == c, (k, name)
    # the first axis is the slowest: c constant over the 3 cones
    assert df["parameters.c"].iloc[0] == df["parameters.c"].iloc[2]
    assert df["initial.cone"].iloc[0] != df["initial.cone"].iloc[1]


def test_any_executor_same_table(deck_file, cli_csv, tmp_path):
    a = coning.sweep(str(deck_file), progress=False)  # threads, in-process
    with cf.ThreadPoolExecutor(max_workers=3) as ex:
        b = coning.sweep(coning.Deck.load(str(deck_file)), executor=ex,
                         chunksize=1, out=tmp_path / "t", progress=False)
    assert a.equals(b)
    assert (tmp_path / "t" / "results.csv").read_bytes() == cli_csv


def test_failed_cases_are_rows(tmp_path):
    """A case that fails is a row with its error, byte for byte with the
    CLI (positions in sweep_case.yaml)."""
    text = open(os.path.join(SRC, "examples", "aec", "sweep.yaml")).read()
    text = text.replace('t_end: "20 min"', 't_end: "30 s"').replace(
        'initial.cone: ["0.1 deg", "0.3 deg", "1 deg"]',
        'initial.cone: ["0.1 deg", "100 deg"]').replace(
        "n: 5, scale: log", "n: 2, scale: log")
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    r = cli("run", str(p), "--out", str(tmp_path / "cli"), "--quiet")
    assert r.returncode == 0, r.stderr
    with cf.ProcessPoolExecutor(max_workers=2) as ex:
        df = coning.sweep(str(p), executor=ex, out=tmp_path / "py",
                          progress=False)
    assert (tmp_path / "py" / "results.csv").read_bytes() == (
        tmp_path / "cli" / "results.csv").read_bytes()
    assert list(df["status"]) == ["ok", "failed", "ok", "failed"]
    assert "initial.cone" in df["error"].iloc[1]
    assert math.isnan(df["coning_rate_end"].iloc[1])


def test_histories_on_request(deck_file):
    d = coning.Deck.load(str(deck_file))
    d.set("sweep.results", "[cone_final, nutation_period]")
    df, hist = coning.sweep(d, histories=True, progress=False)
    assert len(hist) == len(df) == 21
    cat = coning.model("aec_bearing")
    scale = {o["name"]: o["display_scale"] for o in cat["outputs"]}
    for k in (0, 10, 20):
        h = hist[k]
        assert h.attrs["units"]["cone"] == "rad"
        assert h.index[-1] == pytest.approx(240.0)
        # the summary's cone_final (display unit, deg) is the history's last
        # cone (SI, rad) times the display scale, exactly
        assert df["cone_final"].iloc[k] == h["cone"].iloc[-1] * scale["cone"]
