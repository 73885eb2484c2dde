"""Meshes and textures from numpy: equal to the same data read from files; bad arrays raise the
documented exception (TypeError for a dtype, phong.UsageError for shapes, values and indices)
and never crash."""

import numpy as np
import pytest

import phong

# A square pyramid with its own normals and uvs, one OBJ vertex per (v, vt, vn) triple, in the
# order the loader meets them, so that the loaded arrays are these arrays.
POSITIONS = np.array([[-8, 0, -8], [0, 12, 0], [8, 0, -8], [8, 0, 8], [-8, 0, 8]], np.float32)
NORMALS = np.array([[-1, 0.2, -1], [0, 1, 0], [1, 0.2, -1], [1, 0.2, 1], [-1, 0.2, 1]], np.float32)
UVS = np.array([[0, 0], [0.5, 0.5], [1, 0], [1, 1], [0, 1]], np.float32)
INDICES = np.array([[0, 1, 2], [2, 1, 3], [3, 1, 4], [4, 1, 0], [0, 2, 3], [0, 3, 4]], np.uint32)


def write_obj(path):
    lines = [f"v {x:g} {y:g} {z:g}" for x, y, z in POSITIONS]
    lines += [f"vt {u:g} {1 - v:g}" for u, v in UVS]  # OBJ's (0, 0) is the bottom-left
    lines += [f"vn {x:g} {y:g} {z:g}" for x, y, z in NORMALS]
    lines += ["f " + " ".join(f"{i + 1}/{i + 1}/{i + 1}" for i in tri) for tri in INDICES]
    path.write_text("\n".join(lines) + "\n")


def test_numpy_mesh_equals_obj_mesh(tmp_path):
    obj = tmp_path / "pyramid.obj"
    write_obj(obj)
    loaded = phong.load(str(obj))
    from_file = loaded.objects[0].mesh
    ours = phong.Mesh(POSITIONS, normals=NORMALS, uvs=UVS, indices=INDICES, name="pyramid")
    for field in ("positions", "normals", "uvs", "indices"):
        assert np.array_equal(getattr(ours, field), getattr(from_file, field)), field
    assert ours.triangle_count == 6 and ours.vertex_count == 5
    assert np.allclose(np.linalg.norm(ours.normals, axis=1), 1)  # normalized, like the loader's
    # The same frame from either mesh, with the file's material, camera and framed sun.
    scene = phong.Scene([phong.Object(ours, loaded.objects[0].material)], lights=loaded.lights, camera=loaded.camera)
    renderer = phong.Renderer("soft")
    assert np.array_equal(renderer.render(scene, 96, 72), renderer.render(loaded, 96, 72))


def test_dtypes_are_converted_where_exact():
    reference = phong.Mesh(POSITIONS, normals=NORMALS, uvs=UVS, indices=INDICES)
    converted = phong.Mesh(POSITIONS.astype(np.float64), normals=NORMALS.tolist(), uvs=UVS.astype(np.float16),
                           indices=INDICES.astype(np.int64))
    for field in ("positions", "normals", "uvs", "indices"):
        assert np.array_equal(getattr(reference, field), getattr(converted, field)), field


def test_non_contiguous_arrays_are_refused():
    wide = np.zeros((5, 6), np.float32)
    wide[:, ::2] = POSITIONS  # every other column: strided
    fortran = np.asfortranarray(INDICES)
    assert not wide[:, ::2].flags.c_contiguous and not fortran.flags.c_contiguous
    with pytest.raises(TypeError, match="positions: expected a C-contiguous array"):
        phong.Mesh(wide[:, ::2], indices=INDICES)
    with pytest.raises(TypeError, match="indices: expected a C-contiguous array"):
        phong.Mesh(POSITIONS, indices=fortran)
    mesh = phong.Mesh(np.ascontiguousarray(wide[:, ::2]), indices=np.ascontiguousarray(fortran))
    assert np.array_equal(mesh.positions, POSITIONS) and np.array_equal(mesh.indices, INDICES)


def test_without_indices_positions_are_a_triangle_list():
    mesh = phong.Mesh(POSITIONS[INDICES.ravel()])
    assert np.array_equal(mesh.indices.ravel(), np.arange(18)) and mesh.triangle_count == 6
    assert np.array_equal(mesh.uvs, np.zeros((0, 2), np.float32))  # none: (0, 0) when drawn


NAN = POSITIONS.copy()
NAN[2, 1] = np.nan
INF = POSITIONS.copy()
INF[0, 0] = np.inf


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(positions=POSITIONS[:, :2], indices=INDICES), phong.UsageError, r"positions: expected shape \(N, 3\), got \(5, 2\)"),
    (dict(positions=POSITIONS.ravel(), indices=INDICES), phong.UsageError, r"expected shape \(N, 3\), got \(15,\)"),
    (dict(positions=POSITIONS, indices=INDICES.ravel()), phong.UsageError, r"indices: expected shape \(N, 3\)"),
    (dict(positions=NAN, indices=INDICES), phong.UsageError, "positions: row 2 is not finite"),
    (dict(positions=INF, indices=INDICES), phong.UsageError, "positions: row 0 is not finite"),
    (dict(positions=POSITIONS, indices=INDICES + 1), phong.UsageError, "refers to vertex 5, but there are 5 vertices"),
    (dict(positions=POSITIONS, indices=INDICES.astype(np.int32) - 1), phong.UsageError, "refers to vertex -1"),
    (dict(positions=POSITIONS, indices=np.full((1, 3), 2**64 - 1, np.uint64)), phong.UsageError, "indices"),
    (dict(positions=POSITIONS, indices=INDICES.astype(np.float32)), TypeError, "indices: expected uint32 indices .* got dtype float32"),
    (dict(positions=POSITIONS.astype(bool), indices=INDICES), TypeError, "positions: expected float32 values, got dtype bool"),
    (dict(positions=POSITIONS.astype(complex), indices=INDICES), TypeError, "got dtype complex128"),
    (dict(positions=np.array([["a", "b", "c"]]), indices=None), TypeError, "got dtype <U1"),
    (dict(positions=POSITIONS, normals=NORMALS[:4], indices=INDICES), phong.UsageError, "normals: expected one row per position"),
    (dict(positions=POSITIONS, normals=NORMALS * 0, indices=INDICES), phong.UsageError, "normals: row 0 is zero"),
    (dict(positions=POSITIONS, uvs=UVS[:, :1], indices=INDICES), phong.UsageError, r"uvs: expected shape \(N, 2\)"),
    (dict(positions=POSITIONS[:4], indices=None), phong.UsageError, "3 vertices per triangle"),
    (dict(positions="not an array", indices=None), TypeError, "positions"),
])
def test_bad_mesh_arrays_raise(kwargs, error, message):
    with pytest.raises(error, match=message):
        phong.Mesh(**kwargs)


def test_usage_errors_are_value_errors():
    with pytest.raises(ValueError):
        phong.Mesh(POSITIONS[:, :2], indices=INDICES)


def test_texture_from_array_equals_texture_from_png(tmp_path):
    rng = np.random.default_rng(14)
    rgb = rng.integers(0, 256, (37, 53, 3), dtype=np.uint8)
    texture = phong.Texture(rgb)
    assert (texture.width, texture.height, texture.levels) == (53, 37, 6)
    assert np.array_equal(texture.array[..., :3], rgb) and (texture.array[..., 3] == 255).all()
    path = tmp_path / "t.png"
    phong.write_png(rgb, str(path))
    assert np.array_equal(phong.Texture.load(str(path)).array, texture.array)
    scene = phong.builtin("cube")
    renderer = phong.Renderer("soft")
    scene.objects[0].material.diffuse_map = texture
    from_array = renderer.render(scene, 64, 64)
    scene.objects[0].material.diffuse_map = phong.Texture.load(str(path))
    assert np.array_equal(renderer.render(scene, 64, 64), from_array)


@pytest.mark.parametrize("array, error, message", [
    (np.zeros((4, 4, 4), np.float32), TypeError, "expected dtype uint8, got float32"),
    (np.zeros((4, 4, 2), np.uint8), phong.UsageError, r"expected shape \(H, W, 3\) or \(H, W, 4\), got \(4, 4, 2\)"),
    (np.zeros((4, 4), np.uint8), phong.UsageError, r"got \(4, 4\)"),
    (np.zeros((0, 4, 4), np.uint8), phong.UsageError, r"got \(0, 4, 4\)"),
    (np.zeros((4, 4, 4), np.uint16), TypeError, "got uint16"),
])
def test_bad_texture_arrays_raise(array, error, message):
    with pytest.raises(error, match=message):
        phong.Texture(array)


def test_non_contiguous_texture_is_refused():
    rgba = np.arange(8 * 6 * 4, dtype=np.uint8).reshape(8, 6, 4)
    with pytest.raises(TypeError, match="expected a C-contiguous array"):
        phong.Texture(rgba[::-1])
    assert np.array_equal(phong.Texture(np.ascontiguousarray(rgba[::-1])).array, rgba[::-1])


def test_vertex_colours_equal_the_obj_files_and_are_checked(tmp_path):
    colours = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0.5, 0.5, 0.5]], np.float32)
    obj = tmp_path / "coloured.obj"
    write_obj(obj)
    lines = obj.read_text().splitlines()
    lines[:5] = [f"{line} {r:g} {g:g} {b:g}" for line, (r, g, b) in zip(lines[:5], colours)]  # v x y z r g b
    obj.write_text("\n".join(lines) + "\n")
    loaded = phong.load(str(obj))
    ours = phong.Mesh(POSITIONS, normals=NORMALS, uvs=UVS, indices=INDICES, colours=colours)
    assert np.array_equal(ours.colours, loaded.objects[0].mesh.colours)
    assert phong.Mesh(POSITIONS, indices=INDICES).colours.shape == (0, 3)
    scene = phong.Scene([phong.Object(ours, loaded.objects[0].material)], lights=loaded.lights, camera=loaded.camera)
    renderer = phong.Renderer("soft")
    assert np.array_equal(renderer.render(scene, 96, 72), renderer.render(loaded, 96, 72))
    with pytest.raises(phong.UsageError, match="colours: expected one row per position"):
        phong.Mesh(POSITIONS, indices=INDICES, colours=colours[:4])
    negative = colours.copy()
    negative[1, 2] = -0.5
    with pytest.raises(phong.UsageError, match="colours: row 1 is below 0"):
        phong.Mesh(POSITIONS, indices=INDICES, colours=negative)
