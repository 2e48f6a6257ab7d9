"""screw and cylindroid: the samples' numbers and the same dicts as the subcommands."""

import json
import math

import numpy as np
import pytest

import screwmesh
from conftest import SOURCE_DIR, cli, sample


def test_quarter_turn_with_a_slide_of_three():
    s = sample("screw_quarter_turn.json")
    r = screwmesh.screw(from_=s["from"], to=s["to"])
    assert r["kind"] == "screw"
    assert r["angle_deg"] == pytest.approx(90, abs=1e-12)
    assert r["translation"] == pytest.approx(3, abs=1e-12)
    assert r["pitch"] == pytest.approx(3 / (math.pi / 2), abs=1e-12)
    assert r["parkin_pitch"] == pytest.approx(1.5, abs=1e-12)
    code, out, err = cli("screw", str(SOURCE_DIR / "samples" / "screw_quarter_turn.json"))
    assert code == 0, err
    assert r == json.loads(out)


def test_the_screw_of_a_numpy_transform_is_the_screw_it_was_made_of():
    m = screwmesh.transform_of({"direction": [1, 0, math.sqrt(3)], "point": [0, 1, 0], "angle_deg": 70,
                                "translation": 0.6})
    r = screwmesh.screw(m)
    assert r["angle_deg"] == pytest.approx(70, abs=1e-12)
    assert r["translation"] == pytest.approx(0.6, abs=1e-12)
    assert np.allclose(r["direction"], [0.5, 0, math.sqrt(0.75)], atol=1e-14)
    assert np.allclose(r["point"], [0, 1, 0], atol=1e-14)  # the foot from the origin: the axis meets y at (0, 1, 0)
    assert screwmesh.screw(np.eye(4))["kind"] == "identity"
    pure = np.eye(4)
    pure[:3, 3] = [0, 0, 2]
    t = screwmesh.screw(pure)
    assert t["kind"] == "translation" and t["pitch"] is None


def test_ramahi_tokad_example_2_combination():
    # eqs. 36-37: e1 = 1, e2 = 4 combined with μ1 = 5, μ2 = 6.5 (samples/README.md's digits).
    s = sample("cylindroid_ramahi_tokad_example2.json")
    r = screwmesh.cylindroid(line_displacement=s["line_displacement"], combine=s["combine"])
    code, out, err = cli("cylindroid", str(SOURCE_DIR / "samples" / "cylindroid_ramahi_tokad_example2.json"))
    assert code == 0, err
    assert r == json.loads(out)
    c = r["combination"]
    assert c["slope"] == pytest.approx(1.925162, abs=5e-7)
    assert math.radians(c["alpha_deg"]) == pytest.approx(2.061057, abs=5e-7)
    assert c["normalising_factor"] == pytest.approx(0.460959, abs=5e-7)
    assert c["translation"] == pytest.approx(-6.487926, abs=5e-7)
    assert c["pitch"] == pytest.approx(-0.863332, abs=5e-7)
    assert math.radians(c["angle_deg"]) == pytest.approx(2.621381, abs=5e-7)


def test_ramahi_tokad_example_1_cylindroid():
    s = sample("cylindroid_ramahi_tokad_example1.json")
    r = screwmesh.cylindroid(**s)
    assert r["d"] == pytest.approx(8, abs=1e-13)
    assert r["h"] == pytest.approx(2, abs=1e-13)
    assert r["beta_deg"] == pytest.approx(60, abs=1e-12)
