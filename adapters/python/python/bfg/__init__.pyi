"""Type stubs of bfg (the native module bfg._bfg, re-exported)."""

import os
from typing import Iterable, Literal, TypedDict, Union, final

from typing_extensions import Unpack

import numpy as np
import numpy.typing as npt

__version__: str

_PathLike = Union[str, os.PathLike[str]]
_MeshLike = Union["Mesh", _PathLike]
_Method = Literal["auto", "topo"]
_Dual = Literal["primal", "edge", "fan", "vertex"]
_Tips = Literal["core", "vert", "deepest"]
_Centroid = Literal["core", "vert"]
_Refine = Literal["none", "point", "plane"]

class BfgError(Exception):
    """Base class of the errors raised by bfg."""

class MeshError(BfgError):
    """A mesh could not be read, written or built; str(e) names the file and line or byte."""

    path: str | None
    line: int | None
    offset: int | None
    kind: str
    reason: str

class AlignError(BfgError):
    """An alignment input or option was refused."""

class NetworkError(BfgError):
    """A network could not be read or built; str(e) names the file and line or byte."""

    path: str | None
    line: int | None
    offset: int | None
    reason: str

from .network import Quotient as Quotient
from .network import SmallWorldWarning as SmallWorldWarning
from .network import Summary as Summary
from .network import summary as summary

class _AnalysisOptions(TypedDict, total=False):
    """The flags of ``bfg segment`` / ``bfg skeleton`` as keywords."""

    dual: _Dual
    method: _Method
    seed: int
    tips: _Tips
    literal: bool
    absorb_junctions: bool
    centroid: _Centroid
    smooth: int
    loop_bridges: bool
    cap_rule: str
    levels: str
    limb_share: float
    bridge_ratio: float
    trimmed_elongation: float
    limb_rest: float
    trimmed_split: bool
    trimmed_body: float
    snap: bool | None

class _AlignOptions(TypedDict, total=False):
    """The flags of ``bfg align`` as keywords (besides ``refine``)."""

    method: _Method
    seed: int
    scale: bool
    literal: bool
    hypotheses: int
    samples: int

class _Report(TypedDict):
    vertices: int
    faces: int
    edges: int
    components: int
    genus: int | None
    genus_per_component: list[int | None]
    boundary_edges: int
    non_manifold_edges: int
    isolated_vertices: int
    degenerate_faces: int
    duplicate_positions: int
    closed_manifold: bool

@final
class Mesh:
    """A triangle mesh: vertices (n, 3) float64 and faces (m, 3) int; immutable."""

    def __new__(cls, vertices: npt.ArrayLike, faces: npt.ArrayLike) -> Mesh: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int64]: ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def n_faces(self) -> int: ...
    def report(self) -> _Report:
        """The mesh report of ``bfg info --json``."""
    def analyse(
        self,
        faces: bool = False,
        **options: Unpack[_AnalysisOptions],
    ) -> Analysis:
        """AutoBFG/TopoBFG, segmentation and skeleton with the options of ``bfg segment``."""
    def segment(
        self,
        faces: bool = True,
        **options: Unpack[_AnalysisOptions],
    ) -> npt.NDArray[np.int64]:
        """One label per face (``bfg segment --faces``) or per vertex."""
    def skeleton(
        self,
        faces: bool = False,
        **options: Unpack[_AnalysisOptions],
    ) -> Skeleton:
        """The curve-skeleton of ``bfg skeleton`` with the same options."""
    def write(self, path: _PathLike) -> None:
        """Writes .ply (binary) or .obj by extension."""

@final
class Analysis:
    """The result of Mesh.analyse."""

    @property
    def labels(self) -> npt.NDArray[np.int64]: ...
    @property
    def face_labels(self) -> npt.NDArray[np.int64]: ...
    @property
    def n_segments(self) -> int: ...
    @property
    def segment_kinds(self) -> list[Literal["tip", "junction", "body"]]: ...
    @property
    def skeleton(self) -> Skeleton: ...
    @property
    def seconds(self) -> float: ...
    def summary(self) -> dict[str, object]:
        """The numbers of the JSON summary ``bfg segment`` writes."""

@final
class Skeleton:
    """A BFG curve-skeleton."""

    @property
    def positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def edges(self) -> npt.NDArray[np.int64]: ...
    @property
    def kinds(self) -> list[Literal["lone", "cap", "pipe", "junction"]]: ...
    @property
    def kind_codes(self) -> npt.NDArray[np.uint8]: ...
    @property
    def radii(self) -> npt.NDArray[np.float64]: ...
    @property
    def n_nodes(self) -> int: ...
    @property
    def loops(self) -> int: ...
    @property
    def length(self) -> float: ...

@final
class Alignment:
    """The result of bfg.align."""

    @property
    def transform(self) -> npt.NDArray[np.float64]: ...
    @property
    def path(self) -> Literal["features", "degenerate-path", "fallback"]: ...
    @property
    def drms(self) -> float | None: ...
    @property
    def correspondences(self) -> npt.NDArray[np.int64]: ...
    @property
    def reflection_repaired(self) -> bool: ...
    @property
    def rmse(self) -> float | None: ...
    @property
    def inlier_fraction(self) -> float | None: ...
    @property
    def scale(self) -> float: ...
    @property
    def seconds(self) -> float: ...
    def as_dict(self) -> dict[str, object]:
        """The diagnostics as ``bfg align --json`` writes them."""

def read_mesh(path: _PathLike, weld: bool = False) -> Mesh:
    """Reads .off, .obj, .ply or .stl; raises MeshError naming file and line or byte."""

def shape(
    name: Literal["figure", "star", "double_torus", "icosphere", "torus", "tetrahedron"],
    size: int = 5000,
    arms: int = 5,
    subdivisions: int = 3,
) -> Mesh:
    """A built-in example mesh."""

def analyse_many(
    meshes: Iterable[_MeshLike],
    faces: bool = True,
    jobs: int | None = None,
    errors: Literal["raise", "return"] = "raise",
    **options: Unpack[_AnalysisOptions],
) -> list[Analysis | BfgError]:
    """Analyses many meshes in parallel."""

def align(
    source: _MeshLike,
    target: _MeshLike,
    refine: _Refine | None = None,
    **options: Unpack[_AlignOptions],
) -> Alignment:
    """Aligns source onto target as ``bfg align`` does."""

def align_many(
    pairs: Iterable[tuple[_MeshLike, _MeshLike]],
    refine: _Refine | None = None,
    jobs: int | None = None,
    errors: Literal["raise", "return"] = "raise",
    **options: Unpack[_AlignOptions],
) -> list[Alignment | BfgError]:
    """Aligns many pairs, preparing each distinct mesh once."""

def segment_colors(labels: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """The CLI's colour of each label, (n, 3) uint8."""

__all__ = [
    "AlignError",
    "Alignment",
    "Analysis",
    "BfgError",
    "Mesh",
    "MeshError",
    "NetworkError",
    "Quotient",
    "Skeleton",
    "SmallWorldWarning",
    "Summary",
    "__version__",
    "align",
    "align_many",
    "analyse_many",
    "read_mesh",
    "segment_colors",
    "shape",
    "summary",
]
