"""synthesize: the papers' examples to their printed digits, the same dict as `screwmesh synth`,
NumPy positions, and arrays()."""

import json
import math

import numpy as np
import pytest

import screwmesh
from conftest import SOURCE_DIR, cli, sample, tsai_roth_positions


def test_tsai_roth_task_to_the_printed_digits():
    # Perez Gracia 5.3.1: Modified Yu's (a, b, c, κ) and the Bennett linkage, as samples/README.md prints them.
    r = screwmesh.synthesize(relative_screws=sample("tsai_roth.json")["relative_screws"])
    yu = r["dyads"][0]["modified_yu"]
    assert yu["a"] == pytest.approx(-1.220134870, abs=5e-10)
    assert yu["b"] == pytest.approx(0.9271547677, abs=5e-10)
    assert yu["c"] == pytest.approx(0.6453985164, abs=5e-10)
    assert yu["kappa_deg"] == pytest.approx(math.degrees(3.412931041), abs=5e-8)
    b = r["bennett"]
    assert b["r"] == pytest.approx(0.7649541536, abs=1e-10)
    assert b["p"] == pytest.approx(2.2236487496, abs=1e-10)
    assert b["rho_deg"] == pytest.approx(math.degrees(0.2676285290), abs=1e-8)
    assert b["xi_deg"] == pytest.approx(math.degrees(0.8768324025), abs=1e-8)
    assert b["sin_rho_over_r"] == pytest.approx(0.345700632, abs=1e-9)
    assert r["principal_frame"]["z0"] == pytest.approx(1.0807103604, abs=1e-10)
    assert r["principal_frame"]["sigma_deg"] == pytest.approx(math.degrees(1.1142826553), abs=1e-8)


def test_second_example_to_the_printed_digits():
    # Perez Gracia 5.3.2 (on docs/conventions.md, misprint 8's reading, samples/perez_gracia_example2.json).
    b = screwmesh.synthesize(relative_screws=sample("perez_gracia_example2.json")["relative_screws"])["bennett"]
    assert b["r"] == pytest.approx(1.845951180, abs=1e-9)
    assert b["p"] == pytest.approx(1.903605856, abs=1e-9)
    assert b["rho_deg"] == pytest.approx(math.degrees(0.644888867), abs=1e-7)
    assert b["xi_deg"] == pytest.approx(math.degrees(0.668595009), abs=1e-7)


@pytest.mark.parametrize("name", ["tsai_roth.json", "perez_gracia_example2.json"])
def test_the_same_dict_as_the_synth_subcommand(name):
    code, out, err = cli("synth", str(SOURCE_DIR / "samples" / name))
    assert code == 0, err
    assert screwmesh.synthesize(relative_screws=sample(name)["relative_screws"]) == json.loads(out)


def test_positions_as_numpy_arrays_give_the_same_dict_as_synth_and_the_same_dyads():
    positions = tsai_roth_positions()
    assert isinstance(positions[0], np.ndarray)
    from_arrays = screwmesh.synthesize(positions=positions)
    code, out, err = cli("synth", "-", stdin=json.dumps({"positions": [p.tolist() for p in positions]}))
    assert code == 0, err
    assert from_arrays == json.loads(out)
    by_screws = screwmesh.synthesize(relative_screws=sample("tsai_roth.json")["relative_screws"])
    for k in range(2):
        for axis in ("fixed_axis", "moving_axis"):
            for part in ("direction", "moment"):
                a = np.array(from_arrays["dyads"][k][axis][part])
                b = np.array(by_screws["dyads"][k][axis][part])
                assert np.linalg.norm(a - b) <= 1e-13


def test_one_stacked_array_of_positions_and_numpy_scalars_are_read_alike():
    stacked = np.stack(tsai_roth_positions())  # shape (3, 4, 4)
    as_lists = screwmesh.synthesize(positions=[p.tolist() for p in stacked])
    assert screwmesh.synthesize(positions=stacked) == as_lists
    screws = sample("tsai_roth.json")["relative_screws"]
    screws[0]["angle_deg"] = np.int64(40)
    screws[1]["translation"] = np.float32(0.5)  # another task: a float32 read at its value
    r = screwmesh.synthesize(relative_screws=screws)
    assert r["relative_screws"][0]["angle_deg"] == pytest.approx(40, abs=1e-12)
    assert r["relative_screws"][1]["translation"] == pytest.approx(0.5, abs=1e-12)


def test_arrays_turns_vectors_and_transforms_into_numpy():
    r = screwmesh.arrays(screwmesh.synthesize(relative_screws=sample("tsai_roth.json")["relative_screws"]))
    frame = r["principal_frame"]["transform"]
    assert isinstance(frame, np.ndarray) and frame.shape == (4, 4)
    assert np.allclose(frame[:3, :3] @ frame[:3, :3].T, np.eye(3), atol=1e-12)
    direction = r["dyads"][0]["fixed_axis"]["direction"]
    assert direction.shape == (3,) and np.linalg.norm(direction) == pytest.approx(1, abs=1e-15)
    assert isinstance(r["bennett"]["r"], float)
