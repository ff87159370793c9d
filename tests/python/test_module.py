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


def test_bytes_in_memory_read_as_their_files(assets):
    png = (assets / "height.png").read_bytes()
    np.testing.assert_array_equal(meso.read_image_bytes(png, "pack#height.png"),
                                  meso.read_image(str(assets / "height.png")))
    obj = (assets / "sphere.obj").read_bytes()
    from_file = meso.read_mesh(str(assets / "sphere.obj"))
    from_bytes = meso.read_mesh_bytes(obj, "obj")
    np.testing.assert_array_equal(from_bytes["positions"], from_file["positions"])
    np.testing.assert_array_equal(from_bytes["indices"], from_file["indices"])
    with pytest.raises(meso.InputError, match="pack#cut.png"):
        meso.read_image_bytes(png[:len(png) // 2], "pack#cut.png")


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
    for name in ("read_image", "read_image_bytes", "write_image", "height_to_normal",
                 "normal_to_height", "encode_normal_map", "decode_normal_map", "flip_green",
                 "mips", "read_mesh", "read_mesh_bytes", "write_mesh", "tangents", "convert_space", "bake", "run_job", "read_manifest"):
        assert len(getattr(meso, name).__doc__ or "") > 40, name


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
    # The ray directions are job fields too: straight and averaged rays on a smooth sphere
    # bake nearly the same normals; an unknown mode is a usage error.
    straight = meso.bake(base_dir=str(assets), rays="straight", **options)
    averaged = meso.bake(base_dir=str(assets), rays="averaged", **options)
    assert np.abs(straight["normal"] - averaged["normal"]).max() < 0.05
    with pytest.raises(meso.UsageError, match="rays"):
        meso.bake(high="sphere.obj", low="sphere.obj", rays="curved", base_dir=str(assets))


def test_bake_presets_and_packs_in_memory(assets):
    # A preset's packed files come back by their names, with the maps they read; a job for
    # run_job takes the preset as any other field.
    maps = meso.bake(high="sphere.obj", low="sphere.obj", size=32, preset="unity-hdrp",
                     pack=["rm=roughness,1-metallic"], ao_rays=4, base_dir=str(assets))
    assert {"MaskMap", "BaseMap", "rm", "ao", "roughness", "metallic", "normal"} <= set(maps)
    mask = maps["MaskMap"]
    assert mask.shape == (32, 32, 4)
    # HDRP's mask map: metallic, AO, detail mask 1, smoothness = 1 - roughness.
    np.testing.assert_array_equal(mask[..., 0], np.clip(maps["metallic"][..., 0], 0, 1))
    np.testing.assert_array_equal(mask[..., 1], np.clip(maps["ao"][..., 0], 0, 1))
    assert (mask[..., 2] == 1).all()
    np.testing.assert_allclose(mask[..., 3], 1 - np.clip(maps["roughness"][..., 0], 0, 1))
    np.testing.assert_allclose(maps["rm"][..., 1], 1 - np.clip(maps["metallic"][..., 0], 0, 1))
    written = meso.run_job({"command": "bake", "high": "sphere.obj", "low": "sphere.obj",
                            "output": "hdrp.png", "size": 32, "preset": "unity-hdrp"},
                           base_dir=str(assets))
    assert sorted(p.rsplit("/", 1)[1] for p in written) == [
        "hdrp_BaseMap.png", "hdrp_Emission.png", "hdrp_MaskMap.png", "hdrp_Normal.png"]
    with pytest.raises(meso.UsageError, match="preset"):
        meso.bake(high="sphere.obj", low="sphere.obj", preset="frostbite", base_dir=str(assets))


def test_write_image_round_trips_sixteen_bit_codes(assets):
    ramp = np.linspace(0, 1, 64 * 32 * 3, dtype=np.float32).reshape(32, 64, 3)
    meso.write_image(str(assets / "ramp.png"), ramp, bits=16, metadata={"map": "data"})
    back = meso.read_image(str(assets / "ramp.png"))
    assert back.shape == (32, 64, 3)
    assert np.abs(back - ramp).max() <= 0.5 / 65535 + 1e-7
    with pytest.raises(meso.OutputError, match="ramp.xyz"):
        meso.write_image(str(assets / "ramp.xyz"), ramp)


def test_write_image_takes_every_block_format(assets):
    y, x = np.mgrid[0:64, 0:64].astype(np.float32) / 63
    colour = np.dstack([x, y, 1 - x, 0.5 + 0.5 * y]).astype(np.float32)
    for name, fmt in [("c.dds", "bc1"), ("c3.dds", "bc3"), ("c7.ktx2", "bc7"),
                      ("ca.ktx2", "astc6x6"), ("h.ktx2", "bc6h")]:
        meso.write_image(str(assets / name), colour, metadata={"map": "texture"},
                         block_format=fmt, zstd=3 if name.endswith(".ktx2") else 0)
        back = meso.read_image(str(assets / name))
        assert back.shape[:2] == (64, 64), (fmt, back.shape)
        error = np.abs(back[..., :3] - colour[..., :3]).mean()
        assert error < 0.02, (fmt, error)
    with pytest.raises(meso.UsageError, match="bc9"):
        meso.write_image(str(assets / "x.dds"), colour, block_format="bc9")
    with pytest.raises(meso.OutputError, match="DDS holds no ASTC"):
        meso.write_image(str(assets / "x.dds"), colour, block_format="astc4x4")
    assert not (assets / "x.dds").exists()


def test_encodings_match_the_convert_command(assets, meso_cli):
    meso_cli("convert", assets / "normal.png", "-o", assets / "oct.png", "--encoding", "oct16",
             "--dither", "none")
    command = meso.read_image(str(assets / "oct.png"))
    normals = meso.decode_normal_map(meso.read_image(str(assets / "normal.png")), "rgb8")
    np.testing.assert_allclose(np.linalg.norm(normals, axis=2), 1.0, atol=1e-5)
    codes = meso.encode_normal_map(normals, "oct16")
    assert np.array_equal(np.round(codes * 255), np.round(command[:, :, :codes.shape[2]] * 255))
    flipped = meso.flip_green(normals)
    assert np.array_equal(flipped[:, :, 1], -normals[:, :, 1])
    assert np.array_equal(meso.flip_green(flipped), normals)


def test_normal_to_height_recovers_the_heights(assets):
    y, x = np.mgrid[0:128, 0:128].astype(np.float32)
    heights = (np.sin(2 * np.pi * x / 32) * np.cos(2 * np.pi * y / 64)).astype(np.float32)
    normals = meso.height_to_normal(heights[:, :, None], height_scale=4.0)
    back, integrability = meso.normal_to_height(normals)
    assert back.shape == (128, 128, 1) and integrability < 0.05
    expected = 4.0 * (heights - heights.mean())  # texels: height_scale texels per value 1
    assert np.abs(back[:, :, 0] - expected).max() < 0.05 * np.ptp(expected)
    with pytest.raises(meso.UsageError, match="fourier or poisson"):
        meso.normal_to_height(normals, method="jacobi")


def test_mips_match_the_command_level_by_level(assets, meso_cli):
    meso_cli("mips", assets / "normal.png", "-o", assets / "m.png", "--method", "box")
    chain = meso.mips(meso.read_image(str(assets / "normal.png")), method="box")
    layout, levels = chain["textures"][""]
    assert [level.shape[:2] for level in levels[:3]] == [(256, 256), (128, 128), (64, 64)]
    assert len(chain["roughness"]) == len(levels)
    for k in (1, 4):
        command = meso.read_image(str(assets / f"m_mip{k}.png"))
        # the file's codes: round half up, as meso's PNG writer quantizes
        assert np.array_equal(np.floor(levels[k] * 255 + 0.5), np.floor(command * 255 + 0.5))


def test_mesh_arrays_and_tangents_match_the_command(assets, meso_cli):
    meso_cli("tangents", assets / "sphere.obj", "-o", assets / "sphere_t.gltf")
    mesh = meso.read_mesh(str(assets / "sphere.obj"))
    assert mesh["positions"].dtype == np.float32 and mesh["positions"].shape[1] == 3
    assert mesh["indices"].dtype == np.uint32 and mesh["indices"].shape[1] == 3
    assert "tangents" not in mesh
    with_tangents = meso.tangents(mesh)
    command = meso.read_mesh(str(assets / "sphere_t.gltf"))
    for key in ("positions", "indices"):
        assert np.array_equal(with_tangents[key], command[key]), key
    # glTF holds unit vectors: the writer renormalizes them, which moves the last bits.
    for key in ("normals", "tangents"):
        np.testing.assert_allclose(with_tangents[key], command[key], atol=1e-6, err_msg=key)
    meso.write_mesh(str(assets / "py.glb"), with_tangents)
    again = meso.read_mesh(str(assets / "py.glb"))
    assert np.array_equal(again["tangents"], command["tangents"])
    with pytest.raises(meso.UsageError, match="indices"):
        meso.tangents({"positions": mesh["positions"], "indices": mesh["indices"][:, :2]})


def test_space_conversion_matches_the_command(assets, meso_cli):
    meso_cli("convert", assets / "normal.png", "-o", assets / "object.png", "--space", "object",
             "--mesh", assets / "sphere.obj", "--encoding", "rgb16")
    command = meso.decode_normal_map(meso.read_image(str(assets / "object.png")), "rgb16")
    mesh = meso.read_mesh(str(assets / "sphere.obj"))
    tangent = meso.decode_normal_map(meso.read_image(str(assets / "normal.png")), "rgb8")
    object_space = meso.convert_space(tangent, mesh, to="object")
    assert object_space.shape == tangent.shape
    # rgb16 holds the command's vectors to 1/65535 a component.
    assert np.abs(object_space - command).max() < 1e-4
    # And back again, away from the poles, whose collapsed triangles have no frame to invert.
    back = meso.convert_space(object_space, mesh, to="tangent")
    assert np.abs(back - tangent)[16:-16].max() < 1e-4


def test_value_mips_keep_a_cut_outs_coverage():
    # Smooth leaves (blurred noise) with antialiased edges; half the texels pass a cut-off of
    # 0.7, which lies above alpha's mean, so box filtering thins them out.
    noise = np.random.default_rng(5).random((64, 64))
    for _ in range(3):
        noise = sum(np.roll(noise, s, a) for s, a in ((0, 0), (1, 0), (-1, 0), (1, 1), (-1, 1))) / 5
    alpha = np.clip(0.7 + 12 * (noise - np.median(noise)), 0, 1)
    image = np.zeros((64, 64, 4), np.float32)
    image[..., 1] = 0.6
    image[..., 3] = alpha
    target = (alpha >= 0.7).mean()
    plain = meso.value_mips(image)
    kept = meso.value_mips(image, filter="kaiser", alpha_cutoff=0.7)
    assert [level.shape[:2] for level in kept[:3]] == [(64, 64), (32, 32), (16, 16)]
    assert abs((plain[3][..., 3] >= 0.7).mean() - target) > 0.1
    for level in kept[1:4]:
        assert abs((level[..., 3] >= 0.7).mean() - target) <= max(0.01, 0.5 / level[..., 3].size)
    with pytest.raises(meso.UsageError, match="alpha_cutoff needs alpha"):
        meso.value_mips(image[..., :3], alpha_cutoff=0.5)
