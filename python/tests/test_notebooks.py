"""The example notebooks run (issue 13: they cannot rot): every
examples/notebooks/*.ipynb executed by nbconvert (Debian's
python3-nbconvert) in a Python 3 kernel on this build; a cell that raises
(the notebooks assert what they show) fails the test."""
import glob
import os
import subprocess
import sys

import pytest

from conftest import SRC

NOTEBOOKS = sorted(glob.glob(os.path.join(SRC, "examples", "notebooks",
                                          "*.ipynb")))


def test_there_is_a_notebook():
    assert NOTEBOOKS


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=os.path.basename)
def test_notebook_executes(nb, tmp_path):
    import coning
    env = dict(os.environ)
    # the kernel runs in the notebook's directory: the package this test
    # imports, by absolute path
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(
        os.path.abspath(coning.__file__)))
    p = subprocess.run(
        [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
         "--ExecutePreprocessor.timeout=600",
         "--ExecutePreprocessor.kernel_name=python3",
         "--output-dir", str(tmp_path), nb],
        capture_output=True, text=True, cwd=os.path.dirname(nb), env=env)
    assert p.returncode == 0, p.stderr[-3000:]
    out = tmp_path / os.path.basename(nb)
    assert out.exists()
    # no error outputs were kept (allow_errors is off: belt and braces)
    import json
    cells = json.loads(out.read_text())["cells"]
    for c in cells:
        for o in c.get("outputs", []):
            assert o.get("output_type") != "error", o
