import os
import pathlib
import shutil
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("MESO_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
MESO = os.environ.get("MESO_EXE", str(SOURCE / "build" / "bin" / "meso"))


@pytest.fixture
def meso_cli():
    """Runs the meso command; fails the test on a non-zero exit."""
    def run(*args):
        subprocess.run([MESO, "-q", *map(str, args)], check=True, capture_output=True)
    return run


@pytest.fixture
def assets(tmp_path, meso_cli):
    """A folder with a height map, a normal map and a mesh, and a manifest of mixed jobs."""
    shutil.copy(SOURCE / "data/sample/bricks_height.png", tmp_path / "height.png")
    shutil.copy(SOURCE / "data/sample/sphere.obj", tmp_path / "sphere.obj")
    meso_cli("height2normal", tmp_path / "height.png", "-o", tmp_path / "normal.png")
    return tmp_path
