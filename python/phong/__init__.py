"""phong: the Phong lighting model of chapter IX ("Lighting") of J. Han's *Introduction to
Computer Graphics with OpenGL ES*, on OpenGL ES 3 (gl) and on its own CPU pipeline (soft).

    import phong
    scene = phong.builtin("teapot")                 # or phong.load("mesh.obj"), a Scene
    scene.lights.append(phong.Light.point((0, 40, 0), diffuse=(1, 0.3, 0.2)))
    renderer = phong.Renderer("auto")               # reuse it across frames
    rgba = renderer.render(scene, 256, 256)         # (256, 256, 4) uint8 numpy array
    phong.write_png(rgba, "teapot.png")

The compiled part is phong._phong (pybind11, over libphong.so); this package re-exports it
and adds the exceptions (phong.errors) and phong.probe.
"""

import json as _json

from .errors import BackendError, Error, InputError, UsageError
from ._phong import (
    Camera,
    Light,
    Material,
    Mesh,
    Object,
    Renderer,
    Scene,
    Texture,
    __version__,
    aov_names,
    builtin,
    load,
    read_image,
    write_png,
)
from . import _phong


def probe(scene, x, y, width=800, height=600, *, shading="fragment", specular="phong", cull="none",
          two_sided=False):
    """Explain pixel (x, y) (top-left origin) of `scene` drawn at width x height: a dict with the
    fields of `phong probe --pixel X,Y --json` (the soft pipeline's numbers: object, triangle,
    barycentric, n, v, each light's l, r and terms, colour, rgba8, ...). Raises phong.UsageError
    when the pixel is outside the image."""
    text = _phong._probe_json(scene, x, y, width, height, shading=shading, specular=specular, cull=cull,
                              two_sided=two_sided)
    return _json.loads(text)


__all__ = [
    "BackendError", "Camera", "Error", "InputError", "Light", "Material", "Mesh", "Object", "Renderer", "Scene", "Texture", "UsageError", "__version__", "aov_names", "builtin", "load",
    "probe", "read_image", "write_png",
]
