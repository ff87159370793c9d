"""Builds the Python module with CMake (target meso_python) for the interpreter running pip.

MESO_BUILD_DIR names the CMake build folder (default: build/, the one ./setup.sh makes; it is
configured if it does not exist)."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("MESO_BUILD_DIR", ROOT / "build")).resolve()
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                                   "-DCMAKE_BUILD_TYPE=Release",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "meso_python"])
        built = next((build / "python" / "meso").glob("_meso*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(packages=["meso"], package_dir={"": "python"},
      ext_modules=[Extension("meso._meso", sources=[])], cmdclass={"build_ext": CMakeBuild})
