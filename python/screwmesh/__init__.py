"""screwmesh in Python: the library behind the ``screwmesh`` command line (docs/python.md).

Every function takes Python values or NumPy arrays where the command's JSON input has numbers
(a ``transform`` is a 4×4 array, a ``vec3`` three numbers) and returns what the command prints,
as plain Python values: the same keys, units (angles in degrees, ``*_deg``) and numbers, so that
``synthesize(positions=P) == json.loads(screwmesh synth ...)``.  ``arrays(result)`` turns its
vectors and matrices into NumPy arrays.  Bad input raises :class:`InputError`, a ``ValueError``
whose ``argument`` names the offending value as the command line does (``positions[1]``).
"""

from ._core import (InputError, InvalidMeshError, check, cylindroid, read_image, read_mesh, report, run, screw,
                    synthesize)

__all__ = ["InputError", "InvalidMeshError", "arrays", "check", "cylindroid", "read_image", "read_mesh", "report",
           "run", "screw", "synthesize", "transform_of"]


def _shape(value):
    """The shape of value as a NumPy array of numbers ((): a number), or None when it is not one
    (a bool, None, a string, an empty or ragged list)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return ()
    if not isinstance(value, list) or not value:
        return None
    first = _shape(value[0])
    if first is None or any(_shape(v) != first for v in value[1:]):
        return None
    return (len(value),) + first


def arrays(value):
    """value (a result of this module) with every list of numbers, and list of such lists of one
    shape (vec3, 4×4 transform), as a float64 NumPy array; dicts and other lists walked through."""
    import numpy as np

    if isinstance(value, dict):
        return {k: arrays(v) for k, v in value.items()}
    if isinstance(value, list):
        if _shape(value) is not None:
            return np.asarray(value, dtype=np.float64)
        return [arrays(v) for v in value]
    return value


def transform_of(displacement):
    """The 4×4 transform (NumPy) of a ``displacement`` dict {direction, point, angle_deg,
    translation}: the rotation by angle_deg about the axis (right hand), then the slide along it;
    what screw() gives back. The direction need not be unit."""
    import numpy as np

    d = np.asarray(displacement["direction"], dtype=np.float64)
    d = d / np.linalg.norm(d)
    a = np.radians(displacement["angle_deg"])
    k = np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])
    r = np.eye(3) + np.sin(a) * k + (1.0 - np.cos(a)) * (k @ k)  # Rodrigues
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = (np.eye(3) - r) @ np.asarray(displacement["point"], dtype=np.float64) + displacement["translation"] * d
    return m
