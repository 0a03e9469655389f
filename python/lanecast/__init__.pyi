# Stubs of the compiled module `lanecast` (docs/design.md §16): the signatures pybind11 cannot
# give (it types arguments `handle`), with the module's own docstrings. tests/python/stubs_check.py
# holds them to the module: the same public names, parameter names, defaults and docstrings.
import os
from typing import Any, Literal, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

_Path = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]
_Precision = Literal["float", "double"]
_Quadratic = Literal["stable", "textbook"]
_Precisions = Literal["both", "float", "double"]
_Camera = Union[None, Literal["orthographic", "pinhole"], Mapping[str, Any]]
_Output = Literal["rgb", "ids", "t"]
_Limit = Union[None, float, npt.ArrayLike]
_Floats = npt.NDArray[Union[np.float32, np.float64]]

version: str
MAX_THREADS: int

class CastResult:
    """What Scene.cast_rays returns: read-only attributes
    t (R,) float32 or float64 (inf on a miss), ids (R,) int32 (-1 on a miss), points (R, 3) and
    normals (R, 3) of the query's dtype, or None when not asked for.
    """

    @property
    def t(self) -> _Floats:
        """(R,) ray parameters of the nearest hits; inf on a miss"""
    @property
    def ids(self) -> npt.NDArray[np.int32]:
        """(R,) int32 object ids; -1 on a miss"""
    @property
    def points(self) -> Optional[_Floats]:
        """(R, 3) hit points o + t*d (NaN on a miss), or None"""
    @property
    def normals(self) -> Optional[_Floats]:
        """(R, 3) unit outward normals (NaN on a miss), or None"""

class Scene:
    """An immutable scene of spheres and planes (docs/design.md §16).

    Scene(spheres, planes=None, colors=None, epsilon=1e-6, quadratic="stable", precisions="both")
    spheres: (N, 4) cx, cy, cz, r; planes: (M, 6) px, py, pz, nx, ny, nz; colors: (N + M, 3)
    (default white). Object ids: spheres 0..N-1, then planes N..N+M-1. quadratic: "stable" or
    "textbook"; precisions: "both", "float" or "double". Raises ValueError on a wrong shape or
    dtype, or with the kernel's validation message. Scenes pickle (by their objects and settings).
    """

    def __init__(self, spheres: npt.ArrayLike, planes: Optional[npt.ArrayLike] = None,
                 colors: Optional[npt.ArrayLike] = None, epsilon: float = 1e-06,
                 quadratic: _Quadratic = "stable", precisions: _Precisions = "both") -> None: ...
    @overload
    def intersect(self, origins: npt.ArrayLike, directions: npt.ArrayLike, tmin: _Limit = None,
                  tmax: _Limit = None, precision: Literal["float"] = "float",
                  threads: int = 0) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.float32]]:
        """Nearest hit of each ray: (ids, t), int32 and float32 (precision="float") or float64
        (precision="double") arrays of shape (R,); -1 and inf on a miss.

        origins, directions: (R, 3) arrays. Arrays already of the query's dtype are read in place (C-contiguous
        rows, or rows of a wider array such as rays[:, :3] and rays[:, 3:] of an (R, 6) array); other real
        dtypes are converted first (a copy: float64 rays in a float query are rounded to nearest float).
        tmin, tmax: None (the scene's epsilon, +inf), a scalar or an (R,) array; a root counts only if
        tmin < t < tmax. threads: split the rays over this many threads, 0 (all cores, the default) to
        lanecast.MAX_THREADS; the answers do not depend on it.

        The GIL is released while rays are cast, in chunks of 16384 rays; between chunks the calling thread
        runs Python's signal handlers, so Ctrl-C raises KeyboardInterrupt within about one chunk's time. The
        call then returns nothing: its inputs are only read and the partly written results are dropped.
        """
    @overload
    def intersect(self, origins: npt.ArrayLike, directions: npt.ArrayLike, tmin: _Limit = None,
                  tmax: _Limit = None, *, precision: Literal["double"],
                  threads: int = 0) -> tuple[npt.NDArray[np.int32], npt.NDArray[np.float64]]: ...
    def occluded(self, origins: npt.ArrayLike, directions: npt.ArrayLike, tmin: _Limit = None,
                 tmax: _Limit = None, precision: _Precision = "float",
                 threads: int = 0) -> npt.NDArray[np.bool_]:
        """Whether each ray hits anything with tmin < t < tmax: a bool array of shape (R,). Arguments, threads and Ctrl-C (KeyboardInterrupt, nothing returned) as intersect."""
    def cast_rays(self, rays: npt.ArrayLike, *, points: bool = False, normals: bool = False,
                  precision: _Precision = "float", threads: int = 0) -> CastResult:
        """Nearest hit of each row of rays, an (R, 6) array (ox, oy, oz, dx, dy, dz) or (R, 8)
        (..., tmin, tmax; else the scene's epsilon and +inf), as a CastResult: t and ids exactly as
        intersect(rays[:, :3], rays[:, 3:6], ...) gives them; with points=True, points = o + t*d computed
        in double and rounded to the query's dtype once; with normals=True, the unit outward normal at each
        hit, computed in double: (p - c)/|p - c| for a sphere of centre c, the plane's normalized normal
        (not turned towards the ray) for a plane. Rows of a miss are NaN in points and normals.
        precision, threads and Ctrl-C (KeyboardInterrupt, nothing returned) as intersect.
        """
    def describe(self) -> str:
        """The kernel variant chosen at build time, e.g. 'isa=avx512 quadratic=stable objects=35 ...'."""
    def __len__(self) -> int:
        """The number of objects."""
    @property
    def sphere_count(self) -> int:
        """The number of spheres (ids 0..sphere_count-1)."""
    @property
    def plane_count(self) -> int:
        """The number of planes (ids after the spheres')."""
    @property
    def epsilon(self) -> float:
        """The default tmin of every query (Scene's epsilon=)."""
    @property
    def name(self) -> str:
        """The scene file's name, or 'arrays'."""
    def __getstate__(self) -> tuple[Any, ...]: ...
    def __setstate__(self, arg0: tuple[Any, ...], /) -> None: ...

def load_scene(path: _Path, quadratic: _Quadratic = "stable", precisions: _Precisions = "both") -> Scene:
    """A scene file (the JSON format of `lanecast render --scene`; path a str or os.PathLike such as pathlib.Path) or a built-in scene name ('chapter3-opener', ...). Its view plane and camera are the defaults of render and camera_rays. Raises ValueError with the loader's message."""

@overload
def render(scene: Scene, hres: Optional[int] = None, vres: Optional[int] = None,
           pixel_size: Optional[float] = None, gamma: Optional[float] = None, zw: Optional[float] = None,
           tracer: Literal["colour", "depth", "normal", "id"] = "colour",
           tone: Literal["max-to-one", "clamp"] = "max-to-one", precision: _Precision = "float",
           threads: int = 0, binning: bool = True, camera: _Camera = None,
           outputs: None = None) -> npt.NDArray[np.uint8]:
    """Renders the scene through its view plane (the scene file's, else 200x200, pixel size 1,
    gamma 1, zw 100; each keyword overrides one field) and its camera to an (vres, hres, 3) uint8 array,
    rows top to bottom as `lanecast render` writes its PNG.

    tracer: "colour", "depth", "normal" or "id"; tone: "max-to-one" or "clamp"; threads: 0 = all cores
    (those that can be started, the default), else exactly that many, at most lanecast.MAX_THREADS
    (ValueError beyond; MemoryError when they cannot be started). camera: None (the scene's camera: a
    scene file's "camera", else orthographic), "orthographic" (the view plane's rays along -z from
    z = zw), "pinhole" or a pinhole camera dict(eye=(0, 0, 500), look_at=(0, 0, 0), up=(0, 1, 0),
    distance=400, zoom=1), any key omitted taking that default.

    outputs: None (the image alone), or a sequence of names from "rgb", "ids", "t": then a dict of those
    buffers, rows top to bottom like the image: "rgb" the image, "ids" (vres, hres) int32 object ids
    (-1 on a miss), "t" (vres, hres) float32 (precision="float") or float64 ray parameters (inf on a
    miss). Pixel [i, j] is the ray camera_rays(...)[i, j].

    The GIL is released while rendering, and the calling thread runs Python's signal handlers every
    20 ms: Ctrl-C stops the render within a few milliseconds after that (the rows of tiles being cast
    are finished) and raises KeyboardInterrupt; nothing is returned and no caller array is written.
    """
@overload
def render(scene: Scene, hres: Optional[int] = None, vres: Optional[int] = None,
           pixel_size: Optional[float] = None, gamma: Optional[float] = None, zw: Optional[float] = None,
           tracer: Literal["colour", "depth", "normal", "id"] = "colour",
           tone: Literal["max-to-one", "clamp"] = "max-to-one", precision: _Precision = "float",
           threads: int = 0, binning: bool = True, camera: _Camera = None, *,
           outputs: Sequence[_Output]) -> dict[str, npt.NDArray[Any]]: ...

@overload
def camera_rays(scene: Optional[Scene] = None, hres: Optional[int] = None, vres: Optional[int] = None,
                pixel_size: Optional[float] = None, zw: Optional[float] = None, camera: _Camera = None,
                precision: Literal["float"] = "float") -> npt.NDArray[np.float32]:
    """The rays render casts through a view: a (vres, hres, 6) array (ox, oy, oz, dx, dy, dz) of
    float32 (precision="float") or float64, rows top to bottom like render's image, equal bit for bit to
    the renderer's own rays, so that scene.cast_rays(rays.reshape(-1, 6)) gives render's "ids" and "t"
    buffers. The view is the scene's (its view plane and camera; without a scene 200x200, pixel size 1,
    zw 100, orthographic), each keyword overriding one field; camera as render's. Orthographic rays
    start on the view plane at z = zw and go along -z; pinhole rays start at the eye, unit directions.
    """
@overload
def camera_rays(scene: Optional[Scene] = None, hres: Optional[int] = None, vres: Optional[int] = None,
                pixel_size: Optional[float] = None, zw: Optional[float] = None, camera: _Camera = None, *,
                precision: Literal["double"]) -> npt.NDArray[np.float64]: ...
