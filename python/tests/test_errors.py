"""Bad input raises the exception the CLI's exit status names, with the
CLI's message and its fields (issue 13): every deck of
tests/decks/bad/EXPECTED (the list the CLI tests check), the position
taken apart from the message independently of the fields; a numerical
failure carries the time, the state and the partial time series."""
import os
import re

import pytest

import coning
from conftest import SRC, cli, leaves

UNIT_DECKS = {"deg_for_mass.yaml", "hz_for_time.yaml", "unknown_unit.yaml",
              "wrong_dimension.yaml", "cone_limit_unit.yaml"}


def _expected():
    out = []
    with open(os.path.join(SRC, "tests", "decks", "bad", "EXPECTED")) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            name, msg = line.rstrip("\n").split("\t", 1)
            out.append((name, msg))
    return out


@pytest.mark.parametrize("name,msg", _expected())
def test_bad_deck_raises_like_the_cli(name, msg, tmp_path):
    path = "tests/decks/bad/" + name
    with pytest.raises(coning.DeckError) as ei:
        coning.run(path, out=tmp_path / "o", progress=False)
    e = ei.value
    assert str(e) == msg
    # the CLI says the same (the EXPECTED file is what it prints)
    p = cli("check", path)
    assert p.returncode == 2
    assert p.stderr.splitlines()[0] == "coning: error: " + msg
    # fields against the message's own "file:line:col: key: ..." prefix
    m = re.match(r"^([^:]+):(\d+):(\d+): ([^:]+):", msg)
    assert m, msg
    assert e.file == m.group(1)
    assert (e.line, e.column) == (int(m.group(2)), int(m.group(3)))
    key = m.group(4)
    if e.key is not None:  # YAML-level errors (duplicate key) carry none
        assert e.key == key
    assert e.where() == "%s:%s:%s" % m.group(1, 2, 3)
    assert isinstance(e, coning.UnitError) == (name in UNIT_DECKS)
    assert not (tmp_path / "o").exists()  # nothing written


def test_bad_deck_leaves_a_good_run_alone(tmp_path):
    out = tmp_path / "o"
    coning.run("examples/aec/gyrostat_rigid.yaml", out=out, progress=False)
    before = (out / "summary.json").read_bytes()
    with pytest.raises(coning.DeckError):
        coning.run("tests/decks/bad/unknown_key.yaml", out=out)
    assert (out / "summary.json").read_bytes() == before


def test_set_errors_name_the_key():
    d = coning.Deck.load("examples/aec/aec_table1.yaml")
    d.set("parameters.c", "25 kg m^2/s")  # a unit string, converted in run
    with pytest.raises(coning.UnitError) as ei:
        coning.run(d.copy().set("parameters.c", "3 furlongs"))
    assert ei.value.key == "parameters.c"
    assert ei.value.line is None  # --set: not in the file
    with pytest.raises(coning.DeckError) as ei:
        coning.run(d.copy().set("parameters.cc", 1.0))
    assert "parameters.cc" in str(ei.value)


def test_from_dict_same_as_the_yaml():
    """A dict shaped like the deck, with unit strings, gives the summary of
    a hand-written YAML deck with the same values in SI."""
    d = {"model": "gyrostat",
         "parameters": {"J11": "100 kg m^2", "J22": 120.0, "J33": 80,
                        "rotor_axes": [0, 0, 1], "rotor_C": ["2 kg m^2"]},
         "initial": {"w": ["0.1 rad/s", 0, "2 rad/s"],
                     "rotor_spin": ["600 rpm"]},
         "analysis": "simulate",
         "run": {"t_end": "2 s", "dt_out": 0.5, "plots": False}}
    text = """model: gyrostat
parameters:
  J11: 100
  J22: 120
  J33: 80
  rotor_axes: [0, 0, 1]
  rotor_C: [2]
initial:
  w: [0.1, 0, 2]
  rotor_spin: [62.83185307179586]
analysis: simulate
run: {t_end: 2, dt_out: 0.5, plots: false}
"""
    a = coning.run(d, progress=False)
    b = coning.run(coning.Deck.from_text(text, "hand.yaml"), progress=False)
    la = dict(leaves(a.summary_text))
    lb = dict(leaves(b.summary_text))
    # 600 rpm is 20 pi rad/s: the last digit of its conversion may differ
    # from the literal, so compare the numbers to 1e-12
    assert la.keys() == lb.keys()
    for k in la:
        try:
            assert float(la[k]) == pytest.approx(float(lb[k]), rel=1e-12,
                                                 abs=1e-300), k
        except ValueError:
            assert la[k] == lb[k], k
    assert len(a.timeseries) == 5


BLOW = ["parameters.c=0.05", "parameters.rho_bar=0.02", "initial.cone=0.3 deg"]


def test_numerical_error_carries_the_partial_series(tmp_path):
    d = coning.Deck.load("examples/aec/aec_table1.yaml")
    for s in BLOW:
        d.set(s)
    with pytest.raises(coning.NumericalError) as ei:
        coning.run(d, progress=False)
    e = ei.value
    # the message for a person, as the CLI prints it
    p = cli("run", "examples/aec/aec_table1.yaml", "--out",
            str(tmp_path / "o"), "--quiet", *sum([["--set", s] for s in BLOW],
                                                 []))
    assert p.returncode == 3
    assert p.stderr.splitlines()[0] == "coning: error: " + str(e)
    m = re.search(r"numerical failure at t = (\S+) s", str(e))
    assert m and float(m.group(1)) == pytest.approx(e.time, rel=1e-8)
    # the state: every component the message prints (%.6g), by name
    named = dict(re.findall(r" (\w+(?:\[\d+\])?)=(\S+)", str(e)))
    assert "u1" in e.state and named
    for k, v in named.items():
        if k in e.state and v not in ("nan", "inf", "-inf"):
            assert e.state[k] == pytest.approx(float(v), rel=1e-5, abs=1e-300)
    # the partial result: the samples up to the failure, as the CLI kept
    ts = e.timeseries
    assert ts is not None and len(ts) > 10
    assert ts.index[-1] <= e.time
    with open(tmp_path / "o" / "timeseries.csv") as fh:
        assert len(fh.readlines()) - 1 == len(ts)
    assert e.result.status == "numeric"
