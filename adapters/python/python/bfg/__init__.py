"""bfg: breadth-first graphs of triangle meshes — segmentation into parts,
curve-skeletons and rigid alignment — from numpy arrays or mesh files; and
BFG summaries of networks (``bfg.summary(G)`` for a networkx graph, an edge
array or a network file).

The computations are the Rust library's (the same code as the ``bfg``
command line), so results are identical to ``bfg segment``, ``bfg skeleton``
``bfg align`` and ``bfg network`` with the same options; every call releases the GIL.

>>> import bfg
>>> mesh = bfg.shape("star", size=3000, arms=5)      # or bfg.read_mesh("a.off")
>>> labels = mesh.segment(faces=True)                # one int64 label per face
>>> int(labels.max()) + 1 == mesh.analyse(faces=True).n_segments
True

See docs/python.md for the guide.
"""

import numpy as _numpy  # noqa: F401  (loaded now, not at the first array a call returns)

from ._bfg import (
    AlignError,
    Alignment,
    Analysis,
    BfgError,
    Mesh,
    MeshError,
    NetworkError,
    Skeleton,
    __version__,
    align,
    align_many,
    analyse_many,
    read_mesh,
    segment_colors,
    shape,
)

from .network import Quotient, SmallWorldWarning, Summary, summary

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
