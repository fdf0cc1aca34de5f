"""Type stubs of the `ramus` module (python/ramus_module.cpp)."""
from typing import Any, Optional, Tuple

import numpy as np
import numpy.typing as npt

def read_mesh(path: str) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]:
    """(V, F) of a mesh file, as the file has them. FileNotFoundError, ValueError.

    Tunes this process's malloc as parameterize does."""

class Parameterization:
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int32]: ...
    @property
    def g(self) -> npt.NDArray[np.float64]: ...
    @property
    def u(self) -> npt.NDArray[np.float64]: ...
    @property
    def feature(self) -> npt.NDArray[np.uint8]: ...
    @property
    def root(self) -> int: ...
    @property
    def roots(self) -> list[int]: ...
    @property
    def root_source(self) -> str: ...
    @property
    def source(self) -> dict[str, Any]: ...
    @property
    def endpoints(self) -> npt.NDArray[np.int32]: ...
    @property
    def feature_endpoints(self) -> npt.NDArray[np.int32]: ...
    @property
    def branch_points(self) -> npt.NDArray[np.int32]: ...
    @property
    def critical(self) -> dict[str, int]: ...
    @property
    def timings(self) -> dict[str, float]: ...
    def tree(self) -> dict[str, Any]: ...
    def reroot(self, vertex: int) -> "Parameterization": ...

def parameterize(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    root: Optional[int] = None,
    components: str = "largest",
    threads: int = 0,
    reusable: bool = True,
) -> Parameterization:
    """Cleans and parameterizes a mesh as `ramus param` does. ValueError on bad input.

    threads: 0 the defaults, 1 everything on the calling thread (when the caller's own threads
    or processes fill the cores), N the sphere test on N; the results are the same.

    reusable=False: one use, as `ramus param` (the heat factorization is released during the
    solve and every other once U is solved: less memory and time); reroot() then raises
    ValueError. The results are the same.

    Tunes this process's malloc as the command line does (freed memory is kept for reuse, on
    huge pages): the process keeps its peak heap."""

def write_mesh(
    path: str,
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    fields: dict[str, npt.ArrayLike] = ...,
    ascii: bool = False,
) -> None:
    """Writes a mesh by extension with per-vertex fields."""

def write_param(path: str, parameterization: Parameterization) -> None:
    """The file `ramus param --out` writes."""

def write_centerlines(path: str, parameterization: Parameterization) -> None:
    """The VTK polydata `ramus param --centerlines` writes."""

def render(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    u: npt.ArrayLike,
    style: str = "hatching",
    size: Tuple[int, int] = (1024, 768),
    camera: Optional[Tuple[float, float, float]] = None,
    branch: Optional[npt.ArrayLike] = None,
) -> npt.NDArray[np.uint8]:
    """The illustrative frame as an (h, w, 4) uint8 RGBA array (headless)."""
