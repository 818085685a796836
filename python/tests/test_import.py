"""Importing coning maps no MPI and no PLplot (issue 13): read from the
process's own /proc/self/maps, in a fresh interpreter. PLplot is mapped
once a run writes plots (libconing_plot opened on first use), which shows
the check can see it."""
import json
import os
import subprocess
import sys

from conftest import CLI, SRC, cli

PROBE = r"""
import sys
import coning
def libs():
    with open("/proc/self/maps") as fh:
        return sorted({l.split()[-1] for l in fh if ".so" in l})
print("IMPORT", *[l for l in libs()])
if len(sys.argv) > 1:
    coning.run(sys.argv[1], out=sys.argv[2], timeseries=False)
    print("RUN", *[l for l in libs()])
"""


def _maps(*args):
    p = subprocess.run([sys.executable, "-c", PROBE] + list(args),
                       capture_output=True, text=True, env=os.environ)
    assert p.returncode == 0, p.stderr
    out = {}
    for line in p.stdout.splitlines():
        k, *libs = line.split()
        out[k] = libs
    return out


def _has(libs, stem):
    return [l for l in libs if os.path.basename(l).startswith(stem)]


def test_import_maps_no_mpi_no_plplot(tmp_path):
    m = _maps("examples/aec/gyrostat_rigid.yaml", str(tmp_path / "o"))
    imp = m["IMPORT"]
    assert _has(imp, "libconing.so"), "the probe must see libconing itself"
    for stem in ("libmpi", "libopen-pal", "libplplot", "libcairo",
                 "libconing_plot", "libconing_mpi"):
        assert not _has(imp, stem), "import coning mapped %s" % _has(imp, stem)
    # a run that plots opens libconing_plot (and with it PLplot), no MPI
    assert _has(m["RUN"], "libplplot"), "plots written without PLplot?"
    assert not _has(m["RUN"], "libmpi")
    assert os.path.exists(tmp_path / "o" / "histories.png")


def test_catalogue_is_the_cli_json():
    import coning
    p = cli("models", "--json")
    assert p.returncode == 0
    assert coning.models() == json.loads(p.stdout)
    p = cli("analyses", "--json")
    assert coning.analyses() == json.loads(p.stdout)


def test_catalogue_against_the_text_listing():
    """Every model `coning models --brief` names is in the catalogue, and
    each parameter `coning models NAME` prints has the same SI unit."""
    import coning
    names = [l.split()[0] for l in cli("models", "--brief").stdout.splitlines()
             if l and not l.startswith(" ") and not l.startswith("`")]
    cat = {m["name"]: m for m in coning.models()}
    assert sorted(names) == sorted(cat)
    text = cli("models", "aec_bearing").stdout
    units = {}
    for line in text.split("  derived:")[0].splitlines():
        # "    %-16s %-12s ...": key, SI unit (fixed columns: units have
        # spaces, "kg m^2")
        if line.startswith("    ") and line[4] != " " and len(line) > 33:
            units[line[4:20].strip()] = line[21:33].strip()
    for p in cat["aec_bearing"]["parameters"]:
        if p["key"] in units:
            want = units[p["key"]].replace("-", "1")
            assert p["unit"].replace("-", "1") == want, (p["key"], want)
    outs = {o["name"]: o for o in cat["aec_bearing"]["outputs"]}
    assert outs["cone"]["unit"] == "rad" and outs["cone"]["display_unit"] == "deg"
    an = {a["name"]: a for a in coning.analyses()}
    st = {s["key"]: s for s in an["simulate"]["settings"]}
    assert st["t_end"]["unit"] == "s" and st["t_end"]["default"] == 600
    assert "rk8pd" in st["method"]["choices"]
