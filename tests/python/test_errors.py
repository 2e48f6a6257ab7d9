"""Bad input: screwmesh.InputError (a ValueError) naming the argument as the command line's message
names the field, with the same reason; never a crash of the interpreter."""

import json
import math

import numpy as np
import pytest

import screwmesh
from conftest import cli, sample, tsai_roth_positions


def synth_error(inp):
    """The command line's message for synth of inp, without its "screwmesh: error: "."""
    code, _, err = cli("synth", "-", stdin=json.dumps(inp))
    assert code == 2
    prefix = "screwmesh: error: "
    assert err.startswith(prefix) and err.count("\n") == 1
    return err[len(prefix):].rstrip("\n")


def raised(call, **kwargs):
    with pytest.raises(screwmesh.InputError) as e:
        call(**kwargs)
    return e.value


def test_input_error_is_a_value_error_that_names_its_argument():
    assert issubclass(screwmesh.InputError, ValueError)
    positions = [p.tolist() for p in tsai_roth_positions()]
    positions[1][0][0] += 0.05  # no longer a rotation
    e = raised(screwmesh.synthesize, positions=positions)
    assert e.argument == "positions[1]"
    assert e.reason.startswith("rotation part is not orthonormal")
    assert str(e) == synth_error({"positions": positions}) == e.argument + ": " + e.reason


@pytest.mark.parametrize("kwargs, argument", [
    ({}, "input"),
    ({"positions": [], "relative_screws": []}, "relative_screws"),
    ({"positions": [np.eye(4)]}, "positions"),
    ({"relative_screws": "S12"}, "relative_screws"),
])
def test_the_same_messages_as_synth(kwargs, argument):
    e = raised(screwmesh.synthesize, **kwargs)
    assert e.argument == argument
    inp = {k: (v if not isinstance(v, list) else [np.asarray(x).tolist() for x in v]) for k, v in kwargs.items()}
    assert str(e) == synth_error(inp)


def test_a_degenerate_task_names_the_screw():
    screws = sample("tsai_roth.json")["relative_screws"]
    screws[1]["direction"] = [0, 0, 1]
    e = raised(screwmesh.synthesize, relative_screws=screws)
    assert e.argument == "relative_screws[1]" and "parallel" in e.reason


def test_values_that_are_no_json_name_the_element():
    positions = [p.tolist() for p in tsai_roth_positions()]
    positions[2][1][3] = object()
    assert raised(screwmesh.synthesize, positions=positions).argument == "positions[2][1][3]"
    positions[2][1][3] = math.nan
    assert raised(screwmesh.synthesize, positions=positions).argument.startswith("positions[2]")
    positions[2][1][3] = 10 ** 400  # beyond a double: refused by magnitude, as the same digits in a file
    assert raised(screwmesh.synthesize, positions=positions).argument.startswith("positions[2]")
    screws = sample("tsai_roth.json")["relative_screws"]
    screws[0] = {1: "a"}
    assert raised(screwmesh.synthesize, relative_screws=screws).argument == "relative_screws[0]"


def test_nesting_too_deep_is_refused_not_a_crash():
    deep = []
    for _ in range(100000):
        deep = [deep]
    e = raised(screwmesh.synthesize, positions=deep)
    assert e.argument.startswith("positions[0][0]")


def test_screw_names_from_as_python_spells_it():
    assert raised(screwmesh.screw, from_=[[1, 0, 0]], to=np.eye(4)).argument.startswith("from_")
    assert raised(screwmesh.screw, transform=np.eye(4), to=np.eye(4)).argument == "transform"
    e = raised(screwmesh.screw, transform=np.zeros((4, 4)))
    assert e.argument == "transform"


def test_cylindroid_and_check_errors():
    assert raised(screwmesh.cylindroid).argument == "input"
    e = raised(screwmesh.cylindroid, screws=[{"direction": [0, 0, 1], "point": [0, 0, 0], "pitch": 1}])
    assert e.argument == "screws"
    e = raised(screwmesh.check, paths=["/nonexistent/part.stl"])
    assert e.argument == "/nonexistent/part.stl"


def test_read_image_of_a_file_that_is_no_png_names_the_file(tmp_path):
    path = tmp_path / "not.png"
    path.write_bytes(b"GIF89a\n")
    e = raised(screwmesh.read_image, path=str(path))
    assert e.argument == str(path)
    assert e.reason.startswith("cannot read PNG: ")
    assert str(e) == e.argument + ": " + e.reason and "\n" not in str(e)
