"""Type stubs of bfg (the native module bfg._bfg, re-exported)."""

import os
from typing import Iterable, Literal, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike[str]]
MeshLike = Union["Mesh", PathLike]
Method = Literal["auto", "topo"]
Dual = Literal["primal", "edge", "fan", "vertex"]
Tips = Literal["core", "vert", "deepest"]
Centroid = Literal["core", "vert"]
Refine = Literal["none", "point", "plane"]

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

class Report(TypedDict):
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

class Mesh:
    """A triangle mesh: vertices (n, 3) float64 and faces (m, 3) int; immutable."""

    def __init__(self, vertices: npt.ArrayLike, faces: npt.ArrayLike) -> None: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int64]: ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def n_faces(self) -> int: ...
    def report(self) -> Report:
        """The mesh report of ``bfg info --json``."""
    def analyse(
        self,
        faces: bool = False,
        *,
        dual: Dual = "primal",
        method: Method = "auto",
        seed: int = 0,
        tips: Tips = "core",
        literal: bool = False,
        absorb_junctions: bool = False,
        centroid: Centroid = "core",
        smooth: int = 10,
    ) -> Analysis:
        """AutoBFG/TopoBFG, segmentation and skeleton with the options of ``bfg segment``."""
    def segment(
        self,
        faces: bool = True,
        *,
        dual: Dual = "primal",
        method: Method = "auto",
        seed: int = 0,
        tips: Tips = "core",
        literal: bool = False,
        absorb_junctions: bool = False,
        centroid: Centroid = "core",
        smooth: int = 10,
    ) -> npt.NDArray[np.int64]:
        """One label per face (``bfg segment --faces``) or per vertex."""
    def skeleton(
        self,
        faces: bool = False,
        *,
        dual: Dual = "primal",
        method: Method = "auto",
        seed: int = 0,
        tips: Tips = "core",
        literal: bool = False,
        absorb_junctions: bool = False,
        centroid: Centroid = "core",
        smooth: int = 10,
    ) -> Skeleton:
        """The curve-skeleton of ``bfg skeleton`` with the same options."""
    def write(self, path: PathLike) -> None:
        """Writes .ply (binary) or .obj by extension."""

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

def read_mesh(path: PathLike, weld: bool = False) -> Mesh:
    """Reads .off, .obj, .ply or .stl; raises MeshError naming file and line or byte."""

def shape(
    name: Literal["figure", "star", "double_torus", "icosphere", "torus", "tetrahedron"],
    size: int = 5000,
    arms: int = 5,
    subdivisions: int = 3,
) -> Mesh:
    """A built-in example mesh."""

def analyse_many(
    meshes: Iterable[MeshLike],
    faces: bool = True,
    jobs: int | None = None,
    errors: Literal["raise", "return"] = "raise",
    *,
    dual: Dual = "primal",
    method: Method = "auto",
    seed: int = 0,
    tips: Tips = "core",
    literal: bool = False,
    absorb_junctions: bool = False,
    centroid: Centroid = "core",
    smooth: int = 10,
) -> list[Analysis | BfgError]:
    """Analyses many meshes in parallel."""

def align(
    source: MeshLike,
    target: MeshLike,
    refine: Refine | None = None,
    *,
    method: Method = "auto",
    seed: int = 0,
    scale: bool = False,
    literal: bool = False,
    hypotheses: int | None = None,
    samples: int | None = None,
) -> Alignment:
    """Aligns source onto target as ``bfg align`` does."""

def align_many(
    pairs: Iterable[tuple[MeshLike, MeshLike]],
    refine: Refine | None = None,
    jobs: int | None = None,
    errors: Literal["raise", "return"] = "raise",
    *,
    method: Method = "auto",
    seed: int = 0,
    scale: bool = False,
    literal: bool = False,
    hypotheses: int | None = None,
    samples: int | None = None,
) -> list[Alignment | BfgError]:
    """Aligns many pairs, preparing each distinct mesh once."""

def segment_colors(labels: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """The CLI's colour of each label, (n, 3) uint8."""

__all__: Sequence[str]
