"""run, report, check, read_mesh and read_image on a small job of the default task: the same
files as `screwmesh run` of the same spec, and the output folder's rules."""

import json
from pathlib import Path

import numpy as np
import pytest

import screwmesh
from conftest import cli, sample

SPEC = dict(sample("default.json"), formats=["stl", "glb"],
            figures=[{"name": "linkage", "preset": "perez-gracia-fig6.2", "width": 160, "height": 90, "samples": 1}])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The spec run through Python and through the command line, into two folders."""
    root = tmp_path_factory.mktemp("runs")
    manifest = screwmesh.run(SPEC, str(root / "python"))
    spec_file = root / "spec.json"
    spec_file.write_text(json.dumps(SPEC))
    code, _, err = cli("run", str(spec_file), "--out", str(root / "cli"))
    assert code == 0, err
    return manifest, root / "python", root / "cli"


def files_of(folder):
    return sorted(p.relative_to(folder) for p in folder.rglob("*") if p.is_file())


def test_run_returns_the_manifest_and_writes_the_same_files_as_the_command(runs):
    manifest, py_dir, cli_dir = runs
    assert manifest == json.loads((py_dir / "manifest.json").read_text())
    parts = {o["part"] for o in manifest["outputs"]}
    assert {"link-1", "link-2", "link-3", "link-4"} <= parts
    assert all(o["valid"] for o in manifest["outputs"])
    assert [f["path"] for f in manifest["figures"]] == ["figures/linkage.png"]
    assert files_of(py_dir) == files_of(cli_dir)
    for rel in files_of(cli_dir):
        if rel.name != "report.html":  # the page names its folder
            assert (py_dir / rel).read_bytes() == (cli_dir / rel).read_bytes(), rel


def test_report_is_report_json_without_a_file(runs):
    _, py_dir, _ = runs
    report = screwmesh.report(SPEC)
    assert report == json.loads((py_dir / "report.json").read_text())
    assembly = report["assembly"]
    assert assembly["full_turn"] is True and assembly["certified"] is True
    assert assembly["min_clearance_mm"] == pytest.approx(0.80, abs=0.005)  # README: 0.80 mm for the default


def test_check_read_mesh_and_read_image_on_the_files(runs):
    manifest, py_dir, _ = runs
    stl = [o for o in manifest["outputs"] if o["format"] == "stl"]
    checked = screwmesh.check([str(py_dir / o["path"]) for o in stl], print=True)
    assert [c["valid"] for c in checked] == [True] * len(stl)
    assert [c["triangles"] for c in checked] == [o["triangles"] for o in stl]
    assert all(c["print"]["verdict"] in ("free", "needs support", "fused") for c in checked)
    link = next(o for o in stl if o["part"] == "link-1")
    (part,) = screwmesh.read_mesh(py_dir / link["path"])
    assert part["vertices"].dtype == np.float64 and part["vertices"].shape[1] == 3
    assert part["triangles"].shape == (link["triangles"], 3) and part["triangles"].dtype == np.uint32
    assert part["triangles"].max() < len(part["vertices"])
    image = screwmesh.read_image(str(py_dir / "figures" / "linkage.png"))
    assert image.shape == (90, 160, 3) and image.dtype == np.uint8
    assert (image < 250).any(axis=2).mean() > 0.05  # something drawn on the white background


def test_a_bad_spec_names_its_path_and_leaves_no_folder(tmp_path):
    spec = json.loads(json.dumps(SPEC))
    spec["task"]["relative_screws"][1]["angle_deg"] = "70"
    out = tmp_path / "out"
    with pytest.raises(screwmesh.InputError) as e:
        screwmesh.run(spec, str(out))
    assert e.value.argument == "task.relative_screws[1].angle_deg"
    assert not out.exists()
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(spec))
    code, _, err = cli("run", str(spec_file), "--out", str(out))
    assert code == 2 and err == "screwmesh: error: " + str(e.value) + "\n"


def test_a_folder_that_holds_something_else_is_refused_as_out_and_left_alone(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(screwmesh.InputError) as e:
        screwmesh.run(SPEC, str(tmp_path))
    assert e.value.argument == "out"
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]
    with pytest.raises(screwmesh.InputError) as e:
        screwmesh.run([SPEC], str(tmp_path / "x"))
    assert e.value.argument == "spec"
