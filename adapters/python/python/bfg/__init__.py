"""bfg: breadth-first graphs of triangle meshes — segmentation into parts,
curve-skeletons and rigid alignment — from numpy arrays or mesh files.

The computations are the Rust library's (the same code as the ``bfg``
command line), so results are identical to ``bfg segment``, ``bfg skeleton``
and ``bfg align`` with the same options; every call releases the GIL.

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
    Skeleton,
    __version__,
    align,
    align_many,
    analyse_many,
    read_mesh,
    segment_colors,
    shape,
)

# Network summaries (``bfg.summary(G, ...)`` from a networkx graph or an edge
# array) will be added here from the network crate; see docs/python.md.

__all__ = [
    "AlignError",
    "Alignment",
    "Analysis",
    "BfgError",
    "Mesh",
    "MeshError",
    "Skeleton",
    "__version__",
    "align",
    "align_many",
    "analyse_many",
    "read_mesh",
    "segment_colors",
    "shape",
]
