"""pip install --no-build-isolation of the checkout into a fresh venv (--system-site-packages, for
Debian's NumPy), then import screwmesh there from a folder outside the checkout, with no
PYTHONPATH: the wheel holds the package and its extension. setup.py reuses SCREWMESH_BUILD_DIR
(ctest sets it to the build tree), so the module is only brought up to date, not rebuilt."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

pytestmark = pytest.mark.install


def test_pip_install_into_a_venv_and_import_from_outside_the_checkout(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    r = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-deps", "-q",
                        str(SOURCE_DIR)], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    probe = ("import json, screwmesh; "
             "r = screwmesh.synthesize(relative_screws=json.load(open(%r))['relative_screws']); "
             "print(screwmesh.__file__); print(repr(r['bennett']['r']))" % str(SOURCE_DIR / "samples" / "tsai_roth.json"))
    r = subprocess.run([str(python), "-c", probe], cwd=outside, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    where, bennett_r = r.stdout.split()
    assert where.startswith(str(venv)) and "site-packages" in where
    assert float(bennett_r) == pytest.approx(0.7649541536, abs=5e-11)
