"""The module's frames are `phong render`'s PNGs, byte for byte; arrays own phong's pixels;
phong.probe has `phong probe --json`'s fields; the per-term images recombine into the colour."""

import json
import sys

import numpy as np
import pytest

import phong
from conftest import run_phong


def render_both(tmp_path, backend, scene, cli_args, width=160, height=120, **options):
    """The module's frame written with phong.write_png, and `phong render`'s, as bytes."""
    rgba = phong.Renderer(backend, threads=2).render(scene, width, height, **options)
    ours = tmp_path / "module.png"
    phong.write_png(rgba, str(ours))
    theirs = tmp_path / "cli.png"
    run_phong("render", *cli_args, "--backend", backend, "--size", f"{width}x{height}", "-o", str(theirs))
    return ours.read_bytes(), theirs.read_bytes(), rgba


def test_teapot_png_equals_phong_render(tmp_path, backend):
    ours, theirs, rgba = render_both(tmp_path, backend, phong.builtin("teapot"), ["builtin:teapot"])
    assert ours == theirs
    assert rgba.shape == (120, 160, 4) and rgba.dtype == np.uint8
    assert (rgba[..., 3] == 255).all() and len(np.unique(rgba[..., 0])) > 50  # a lit, textured teapot


def test_lights_and_options_equal_phong_render(tmp_path, backend):
    scene = phong.builtin("sphere", level=24)
    scene.lights = [phong.Light.directional((1, 2, 1), diffuse=(0.5, 0.6, 0.9)),
                    phong.Light.point((0, 30, 10), diffuse=(1, 0.5, 0.2), specular=(1, 0.5, 0.2),
                                      attenuation=(1, 0, 0.001)),
                    phong.Light.spot((20, 20, 20), direction=(-1, -1, -1), inner=10, outer=25)]
    scene.objects[0].material.shininess = 12
    scene.objects[0].material.specular = (0.5, 0.5, 0.5)
    scene.background = (0, 0, 0.2, 1)
    cli = ["builtin:sphere:24", "--light", "directional:dir=1,2,1:diffuse=0.5,0.6,0.9",
           "--light", "point:pos=0,30,10:color=1,0.5,0.2:atten=1,0,0.001",
           "--light", "spot:pos=20,20,20:dir=-1,-1,-1:cone=10,25",
           "--shininess", "12", "--mat-specular", "0.5,0.5,0.5", "--background", "0,0,0.2,1",
           "--shading", "vertex", "--specular", "blinn", "--cull", "back"]
    ours, theirs, _ = render_both(tmp_path, backend, scene, cli, shading="vertex", specular="blinn", cull="back")
    assert ours == theirs


def test_loaded_obj_equals_phong_render(tmp_path, backend):
    obj = tmp_path / "quad.obj"
    obj.write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0.5\nf 1 2 3\nf 1 3 4\n")
    ours, theirs, _ = render_both(tmp_path, backend, phong.load(str(obj), aspect=160 / 120), [str(obj)])
    assert ours == theirs


def test_frame_owns_phong_image_without_copy():
    renderer = phong.Renderer("soft")
    rgba = renderer.render(phong.builtin("cube"), 64, 48)
    assert not rgba.flags.owndata and type(rgba.base).__name__ == "PyCapsule"  # phong's Image, not a copy
    assert rgba.flags.c_contiguous and rgba.flags.writeable and rgba.strides == (64 * 4, 4, 1)
    del renderer  # the frame outlives the renderer that drew it
    before = rgba.copy()
    rgba[0, 0] = (1, 2, 3, 4)
    assert (rgba[1:] == before[1:]).all() and tuple(rgba[0, 0]) == (1, 2, 3, 4)


def test_renderer_reuse_gives_identical_frames():
    renderer = phong.Renderer("soft", threads=2)
    scene = phong.builtin("teapot", level=6)
    first = renderer.render(scene, 96, 64)
    scene.camera.eye = (0, 20, 40)
    moved = renderer.render(scene, 96, 64)
    scene.camera.eye = (30, 30, 30)
    assert not np.array_equal(first, moved)
    assert np.array_equal(renderer.render(scene, 96, 64), first)


def test_probe_has_phong_probe_json_fields():
    scene = phong.builtin("teapot")
    ours = phong.probe(scene, 80, 60, 160, 120, specular="blinn")
    theirs = json.loads(run_phong("probe", "builtin:teapot", "--size", "160x120", "--pixel", "80,60",
                                  "--specular", "blinn", "--json"))
    assert ours == theirs
    assert ours["covered"] and "lights" in ours and ours["lights"][0]["n_dot_l"] == theirs["lights"][0]["n_dot_l"]
    assert phong.probe(scene, 0, 0, 160, 120)["covered"] is False
    with pytest.raises(phong.UsageError, match="outside|pixel"):
        phong.probe(scene, 160, 0, 160, 120)


def test_aovs_recombine_into_the_colour(backend):
    renderer = phong.Renderer(backend)
    scene = phong.builtin("teapot", level=8)
    terms = ["diffuse", "specular", "ambient", "emissive"]
    aovs = renderer.aovs(scene, terms + ["depth", "normal"], 80, 60)
    assert set(aovs) == set(terms + ["depth", "normal"])
    assert all(a.shape == (60, 80, 4) and a.dtype == np.float32 for a in aovs.values())
    covered = aovs["diffuse"][..., 3] == 1
    assert 200 < covered.sum() < 80 * 60
    colour = renderer.render(scene, 80, 60)[..., :3] / 255.0
    summed = np.clip(sum(aovs[t][..., :3] for t in terms), 0, 1)
    assert np.abs(summed[covered] - colour[covered]).max() <= 1.5 / 255
    depth = aovs["depth"][..., 0][covered]
    assert (depth > 0).all() and (depth < 1).all()
    with pytest.raises(phong.UsageError, match="aovs: expected diffuse"):
        renderer.aovs(scene, ["albedo"], 8, 8)


def test_errors_are_phong_exceptions_with_one_line_messages(tmp_path):
    with pytest.raises(phong.UsageError, match=r"^backend: expected auto\|gl\|soft, got 'vulkan'$"):
        phong.Renderer("vulkan")
    renderer = phong.Renderer("soft")
    scene = phong.builtin("cube")
    with pytest.raises(phong.UsageError, match="shading: expected fragment|vertex|none|flat, got 'phong'"):
        renderer.render(scene, 8, 8, shading="phong")
    with pytest.raises(ValueError, match="width, height"):  # UsageError is a ValueError too
        renderer.render(scene, 0, 8)
    scene.camera.eye = scene.camera.at
    with pytest.raises(phong.UsageError, match="must differ"):
        renderer.render(scene, 8, 8)
    with pytest.raises(phong.UsageError, match="shininess"):
        phong.Material(shininess=0)
    with pytest.raises(phong.UsageError, match="Material.diffuse"):
        scene.objects[0].material.diffuse = (-1, 0, 0)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    with pytest.raises(phong.InputError) as error:
        phong.load(str(bad))
    assert error.value.file == str(bad) and error.value.line == 4 and error.value.code == 3
    assert str(error.value).startswith(f"{bad}:4: ") and "\n" not in str(error.value)
    with pytest.raises(phong.InputError) as missing:
        phong.load(str(tmp_path / "missing.obj"))
    assert missing.value.file == str(tmp_path / "missing.obj") and missing.value.line is None
    assert issubclass(phong.BackendError, phong.Error) and issubclass(phong.InputError, phong.Error)


def test_write_png_failure_is_a_backend_error(tmp_path):
    with pytest.raises(phong.BackendError):
        phong.write_png(np.zeros((4, 4, 4), np.uint8), str(tmp_path / "no" / "such" / "dir.png"))


def test_docstrings_everywhere():
    for name in phong.__all__:
        item = getattr(phong, name)
        if callable(item):
            assert item.__doc__ and len(item.__doc__) > 20, name
    assert "owns the frame's memory" in phong.Renderer.render.__doc__
    assert "shading" in phong.Renderer.render.__doc__ and "(self: phong._phong.Renderer, scene" in phong.Renderer.render.__doc__


def test_scene_lists_are_plain_lists_whose_items_stay_valid():
    scene = phong.builtin("cube")
    first = scene.objects[0]
    for _ in range(100):  # a bound C++ vector would move its items here, leaving `first` dangling
        scene.objects.append(phong.Object(first.mesh, phong.Material(diffuse=(0, 0, 1))))
    first.material.diffuse = (1, 0, 0)
    del scene.objects[1:]
    red = phong.Renderer("soft").render(scene, 32, 32)
    r, g, b = (int(c) for c in red[16, 16, :3])
    assert r > 3 * g and g == b  # md = red: the change reached the scene (g, b: the ambient term alone)
    copy = scene.copy()
    copy.objects[0].material.diffuse = (0, 1, 0)
    assert scene.objects[0].material.diffuse == (1, 0, 0)  # copies own their objects
    scene.objects.append("not an object")
    with pytest.raises(TypeError, match="Scene.objects: expected phong.Object items, got str"):
        phong.Renderer("soft").render(scene, 8, 8)
    with pytest.raises(TypeError, match="Scene.lights"):
        scene.lights = [phong.Light(), 3]
