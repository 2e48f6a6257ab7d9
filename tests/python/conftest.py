"""The Python module's suite (docs/python.md). ctest runs it with PYTHONPATH on the build tree's
package (build/python), SCREWMESH_EXE the command line to compare with, SCREWMESH_SOURCE_DIR the
checkout (tests/CMakeLists.txt)."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import screwmesh

SOURCE_DIR = Path(os.environ.get("SCREWMESH_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def sample(name):
    """A file of samples/ as a dict."""
    return json.loads((SOURCE_DIR / "samples" / name).read_text())


def cli(*args, stdin=None):
    """screwmesh ARGS…: (exit code, standard output, standard error)."""
    exe = os.environ.get("SCREWMESH_EXE")
    if not exe:
        pytest.fail("SCREWMESH_EXE is not set: run the suite through ctest (tests/CMakeLists.txt)")
    r = subprocess.run([exe, *args], input=stdin, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def tsai_roth_positions():
    """Tsai and Roth's task (Perez Gracia 5.3.1) as three positions: a first one, then S12 and S13 of
    the ch. 5 table applied to it (as tests/cli/test_cli_synth.cpp builds it)."""
    screws = sample("tsai_roth.json")["relative_screws"]
    p1 = screwmesh.transform_of({"direction": [0, 1, 1], "point": [0, 0, 0], "angle_deg": np.degrees(0.4),
                                 "translation": 0})
    p1[:3, 3] = [3, -1, 2]
    return [p1] + [screwmesh.transform_of(s) @ p1 for s in screws]
