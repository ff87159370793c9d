"""The Python module against the command line: same numbers, same bytes, meso's errors."""
import filecmp
import threading

import numpy as np
import pytest

import meso


def test_read_image_gives_float_arrays(assets):
    height = meso.read_image(str(assets / "height.png"))
    assert height.dtype == np.float32 and height.shape == (256, 256, 1)
    assert 0.0 <= height.min() < height.max() <= 1.0


def test_height_to_normal_matches_the_command(assets, meso_cli):
    meso_cli("height2normal", assets / "height.png", "-o", assets / "n16.png",
             "--encoding", "rgb16", "--filter", "sobel", "--height-scale", "3")
    command = meso.read_image(str(assets / "n16.png"))
    normals = meso.height_to_normal(meso.read_image(str(assets / "height.png")),
                                    filter="sobel", height_scale=3.0)
    assert normals.shape == (256, 256, 3)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=2), 1.0, atol=1e-5)
    # rgb16 stores (n + 1) / 2 in 16 bits: the arrays agree to that quantization.
    codes = np.round((normals.astype(np.float64) + 1) / 2 * 65535)
    assert np.abs(codes - np.round(command * 65535)).max() <= 1


def test_run_job_writes_the_commands_bytes(assets, meso_cli):
    meso_cli("height2normal", assets / "height.png", "-o", assets / "cli.png", "--filter", "scharr")
    written = meso.run_job({"command": "height2normal", "input": "height.png",
                            "output": "py.png", "filter": "scharr"}, base_dir=str(assets))
    assert written == [str(assets / "py.png")]
    assert filecmp.cmp(assets / "cli.png", assets / "py.png", shallow=False)


def test_jobs_run_in_threads_with_the_gil_released(assets):
    jobs = [{"command": "convert", "input": "normal.png", "output": f"c{i}.png", "y": "dx"}
            for i in range(4)]
    threads = [threading.Thread(target=meso.run_job, args=(job, str(assets))) for job in jobs]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(1, 4):
        assert filecmp.cmp(assets / "c0.png", assets / f"c{i}.png", shallow=False)


def test_errors_carry_the_line_and_the_class(assets):
    with pytest.raises(meso.InputError, match="missing.png"):
        meso.read_image(str(assets / "missing.png"))
    with pytest.raises(meso.UsageError, match="sobel"):
        meso.height_to_normal(np.zeros((4, 4), np.float32), filter="sobol")
    with pytest.raises(meso.UsageError, match="unknown command 'blur'"):
        meso.run_job({"command": "blur", "output": "x.png"})
    (assets / "broken.png").write_text("not a png")
    with pytest.raises(meso.InputError, match="broken.png") as caught:
        meso.run_job({"command": "convert", "input": "broken.png", "output": "x.png"},
                     base_dir=str(assets))
    assert isinstance(caught.value, meso.Error) and not (assets / "x.png").exists()


def test_docstrings():
    for name in ("read_image", "height_to_normal", "run_job", "read_manifest"):
        assert getattr(meso, name).__doc__


def test_bake_in_memory_gives_the_commands_floats(assets, meso_cli):
    options = {"high": "sphere.obj", "low": "sphere.obj", "size": 64, "samples": 4,
               "map": ["normal", "height"], "ao_rays": 4}
    meso_cli("bake", "--high", assets / "sphere.obj", "--low", assets / "sphere.obj",
             "-o", assets / "b.exr", "--size", "64", "--samples", "4", "--map", "normal",
             "--map", "height", "--bits", "32")
    maps = meso.bake(base_dir=str(assets), **options)
    assert sorted(maps) == ["height", "normal"] and not (assets / "bake.exr").exists()
    for name, array in maps.items():
        written = meso.read_image(str(assets / f"b_{name}.exr"))
        assert array.shape == written.shape and array.dtype == np.float32
        np.testing.assert_array_equal(array, written)
    with pytest.raises(meso.UsageError, match="samples"):
        meso.bake(high="sphere.obj", low="sphere.obj", samples=3, base_dir=str(assets))
