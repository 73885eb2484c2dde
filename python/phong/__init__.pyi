# Type stubs of `import phong` (the compiled phong._phong re-exported, plus phong.errors and
# phong.probe), so that editors and type checkers know the API. Keep beside src/python/*.cpp.
from typing import Any, Iterable, Literal, Optional, Sequence

import numpy as np
import numpy.typing as npt

from .errors import BackendError as BackendError
from .errors import Error as Error
from .errors import InputError as InputError
from .errors import UsageError as UsageError

__version__: str

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
Vec4 = tuple[float, float, float, float]
Vec3Like = Sequence[float] | npt.ArrayLike
Vec4Like = Sequence[float] | npt.ArrayLike
Shading = Literal["fragment", "vertex", "none", "flat"]
Specular = Literal["phong", "blinn"]
CullMode = Literal["none", "back", "front"]
Backend = Literal["auto", "gl", "soft"]
AovName = Literal["diffuse", "specular", "ambient", "emissive", "normal", "view", "reflect", "ndotl", "rdotv",
                  "depth", "uv"]

class Mesh:
    def __init__(self, positions: npt.ArrayLike, normals: Optional[npt.ArrayLike] = None,
                 uvs: Optional[npt.ArrayLike] = None, indices: Optional[npt.ArrayLike] = None,
                 name: str = "", colours: Optional[npt.ArrayLike] = None) -> None: ...
    @property
    def positions(self) -> npt.NDArray[np.float32]: ...
    @property
    def normals(self) -> npt.NDArray[np.float32]: ...
    @property
    def uvs(self) -> npt.NDArray[np.float32]: ...
    @property
    def colours(self) -> npt.NDArray[np.float32]: ...
    @property
    def indices(self) -> npt.NDArray[np.uint32]: ...
    @property
    def name(self) -> str: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def triangle_count(self) -> int: ...
    def bounds(self) -> tuple[Vec3, Vec3]: ...

class Texture:
    def __init__(self, array: npt.NDArray[np.uint8], wrap: Literal["repeat", "clamp"] = "repeat",
                 filter: Literal["trilinear", "bilinear", "nearest"] = "trilinear", name: str = "") -> None: ...
    @staticmethod
    def load(path: str) -> Texture: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def levels(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def array(self) -> npt.NDArray[np.uint8]: ...

class Material:
    diffuse: Vec3
    specular: Vec3
    ambient: Vec3
    emissive: Vec3
    shininess: float
    diffuse_map: Optional[Texture]
    specular_map: Optional[Texture]
    emissive_map: Optional[Texture]
    def __init__(self, diffuse: Vec3Like = (1, 1, 1), specular: Vec3Like = (1, 1, 1),
                 ambient: Vec3Like = (0.2, 0.2, 0.2), emissive: Vec3Like = (0, 0, 0), shininess: float = 3,
                 diffuse_map: Optional[Texture] = None, specular_map: Optional[Texture] = None,
                 emissive_map: Optional[Texture] = None) -> None: ...

class Light:
    type: Literal["directional", "point", "spot"]
    direction: Vec3
    position: Vec3
    diffuse: Vec3
    specular: Vec3
    ambient: Vec3
    attenuation: Vec3
    spot_direction: Vec3
    cos_inner: float
    cos_outer: float
    def __init__(self) -> None: ...
    @staticmethod
    def directional(direction: Vec3Like = (1, 1, 1), diffuse: Vec3Like = (0.9, 0.9, 0.9),
                    specular: Vec3Like = (1, 1, 1), ambient: Vec3Like = (0.2, 0.2, 0.2)) -> Light: ...
    @staticmethod
    def point(position: Vec3Like, diffuse: Vec3Like = (0.9, 0.9, 0.9), specular: Vec3Like = (1, 1, 1),
              ambient: Vec3Like = (0.2, 0.2, 0.2), attenuation: Vec3Like = (1, 0, 0)) -> Light: ...
    @staticmethod
    def spot(position: Vec3Like, direction: Vec3Like = (0, -1, 0), inner: float = 20, outer: float = 30,
             diffuse: Vec3Like = (0.9, 0.9, 0.9), specular: Vec3Like = (1, 1, 1),
             ambient: Vec3Like = (0.2, 0.2, 0.2), attenuation: Vec3Like = (1, 0, 0)) -> Light: ...

class Camera:
    eye: Vec3
    at: Vec3
    up: Vec3
    fovy: float
    near: float
    far: float
    def __init__(self, eye: Vec3Like = (30, 30, 30), at: Vec3Like = (0, 0, 0), up: Vec3Like = (0, 1, 0),
                 fovy: float = 60, near: float = 5, far: float = 300) -> None: ...
    def view(self) -> npt.NDArray[np.float32]: ...
    def projection(self, aspect: float) -> npt.NDArray[np.float32]: ...

class Object:
    mesh: Mesh
    material: Material
    world: npt.NDArray[np.float32]
    def __init__(self, mesh: Mesh, material: Material = ..., world: Optional[npt.ArrayLike] = None) -> None: ...

class Scene:
    camera: Camera
    background: Vec4
    def __init__(self, objects: Optional[Iterable[Object]] = None, lights: Optional[Iterable[Light]] = None,
                 camera: Camera = ..., background: Vec4Like = (0.1, 0.1, 0.1, 1)) -> None: ...
    @property
    def objects(self) -> list[Object]: ...
    @objects.setter
    def objects(self, value: Iterable[Object]) -> None: ...
    @property
    def lights(self) -> list[Light]: ...
    @lights.setter
    def lights(self, value: Iterable[Light]) -> None: ...
    def copy(self) -> Scene: ...

class Renderer:
    def __init__(self, backend: Backend = "auto", threads: int = 0) -> None: ...
    def render(self, scene: Scene, width: int = 800, height: int = 600, *, shading: Shading = "fragment",
               specular: Specular = "phong", cull: CullMode = "none",
               two_sided: bool = False) -> npt.NDArray[np.uint8]: ...
    def aovs(self, scene: Scene, names: Sequence[AovName], width: int = 800, height: int = 600, *,
             shading: Shading = "fragment", specular: Specular = "phong", cull: CullMode = "none",
             two_sided: bool = False) -> dict[str, npt.NDArray[np.float32]]: ...
    @property
    def backend(self) -> Literal["gl", "soft"]: ...
    @property
    def threads(self) -> int: ...
    @property
    def description(self) -> str: ...
    @property
    def last_render_ms(self) -> float: ...
    def close(self) -> None: ...
    def __enter__(self) -> Renderer: ...
    def __exit__(self, *args: Any) -> None: ...

def load(path: str, aspect: float = 4 / 3, allow_any_path: bool = False) -> Scene: ...
def builtin(name: Literal["teapot", "sphere", "cube", "plane"] = "teapot", level: int = 0) -> Scene: ...
def probe(scene: Scene, x: int, y: int, width: int = 800, height: int = 600, *, shading: Shading = "fragment",
          specular: Specular = "phong", cull: CullMode = "none", two_sided: bool = False) -> dict[str, Any]: ...
def aov_names() -> list[str]: ...
def read_image(path: str) -> npt.NDArray[np.uint8]: ...
def write_png(array: npt.NDArray[np.uint8], path: str) -> None: ...
