"""Shared by the package's tests: where the sources, the CLI and the
golden-record flattening (tests/cli/lib/golden.py) are. Run from the
source directory (ctest does): deck paths are relative, as the CLI's
messages and tests/decks/bad/EXPECTED name them."""
import importlib.util
import os
import subprocess

import pytest

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("CONING_BINARY_DIR", os.path.join(SRC, "build"))
CLI = os.environ.get("CONING_CLI", os.path.join(BUILD, "coning"))


def _golden():
    spec = importlib.util.spec_from_file_location(
        "golden", os.path.join(SRC, "tests", "cli", "lib", "golden.py"))
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


golden = _golden()


def leaves(summary_text):
    """A summary as golden.py flattens it: (path, value as printed) for
    every leaf except wall-clock times, the version, the deck path and the
    docs -- numbers as the text cJSON printed, so equality is to the last
    digit."""
    dups = []
    out = []
    golden.leaves(golden.number_text(summary_text, dups), "", out)
    assert not dups, "keys written twice: %s" % dups
    return [(p, golden.fmt(v)) for p, v in out]


def cli(*args, **kw):
    return subprocess.run([CLI] + list(args), capture_output=True, text=True,
                          **kw)


def example_decks():
    out = []
    for root, _, files in os.walk(os.path.join(SRC, "examples")):
        for f in files:
            if not f.endswith(".yaml"):
                continue
            p = os.path.relpath(os.path.join(root, f), SRC)
            with open(os.path.join(SRC, p)) as fh:
                if any(line.startswith("model:") for line in fh):
                    out.append(p)
    return sorted(out)


@pytest.fixture(autouse=True)
def _in_source_dir(monkeypatch):
    monkeypatch.chdir(SRC)
