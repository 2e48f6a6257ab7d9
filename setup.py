"""Builds the extension screwmesh._core with the project's CMake (docs/python.md, "Installing").

The build folder is $SCREWMESH_BUILD_DIR when set, else the checkout's build/ when scripts/setup
has configured it (the module is then rebuilt only if out of date: seconds), else a folder of its
own, build-python/, configured with the library and the module only (no tests, benchmarks or
fuzzer). CMake builds with $SCREWMESH_JOBS jobs (default 2). Nothing is fetched.
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent


def build_folder():
    given = os.environ.get("SCREWMESH_BUILD_DIR")
    if given:
        return Path(given).resolve(), False
    configured = SOURCE / "build"
    if (configured / "CMakeCache.txt").exists():
        return configured, False
    return SOURCE / "build-python", True


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        folder, own = build_folder()
        configure = ["cmake", "-S", str(SOURCE), "-B", str(folder), "-DSCREWMESH_BUILD_PYTHON=ON"]
        if own or not (folder / "CMakeCache.txt").exists():
            configure += ["-DCMAKE_BUILD_TYPE=Release", "-DSCREWMESH_BUILD_TESTS=OFF", "-DSCREWMESH_BUILD_BENCH=OFF",
                          "-DSCREWMESH_BUILD_FUZZ=OFF", "-DPython3_EXECUTABLE=" + os.path.realpath(sys.executable)]
        subprocess.run(configure, check=True)
        jobs = os.environ.get("SCREWMESH_JOBS", "2")
        subprocess.run(["cmake", "--build", str(folder), "--target", "screwmesh_python", "-j", jobs], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = folder / "python" / "screwmesh" / ("_core" + suffix)
        if not built.exists():
            sys.exit(f"setup.py: {built} was not built: the build folder {folder} is for another Python than "
                     f"{sys.executable}; set SCREWMESH_BUILD_DIR to a folder of its own")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


# setuptools' own scratch (build/lib.*, bdist.*, the egg-info) in the CMake build folder, not in
# the checkout beside the sources.
SCRATCH = build_folder()[0] / "setuptools"
SCRATCH.mkdir(parents=True, exist_ok=True)
setup(ext_modules=[CMakeExtension("screwmesh._core")], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(SCRATCH)}, "egg_info": {"egg_base": str(SCRATCH)}})
