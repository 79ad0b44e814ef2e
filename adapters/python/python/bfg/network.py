"""Network summaries: ``bfg.summary(G, ...)`` for a networkx graph, an (m, 2)
edge array or a network file, computed by the Rust network crate (the same
code as ``bfg network``, without the GIL).

networkx is not a dependency: a graph is recognised by its interface
(iterating it gives the nodes, ``G.edges()`` the pairs), so any graph type
that behaves like networkx's works, and networkx is imported only by
:meth:`Quotient.to_networkx`.

>>> import numpy as np, bfg
>>> ring = np.array([(i, (i + 1) % 12) for i in range(12)])
>>> s = bfg.summary(ring)
>>> s.n_vertices, len(s.site_labels)
(12, 12)
>>> sorted(s.labels("front"))[:3]
[0, 1, 2]
"""

from __future__ import annotations

import os
import warnings
from typing import Any, Hashable, Literal, Union

import numpy as np
import numpy.typing as npt

from . import _bfg  # type: ignore[attr-defined]  # the native module has no stub of its own

_GRANULARITIES = ("front", "segment", "site")
_QUOTIENTS = {"front": "fronts", "segment": "segments", "site": "sites"}


class SmallWorldWarning(UserWarning):
    """The network is small-world: its largest front holds more than 25% of
    the vertices, so the BFG summary degenerates into a few huge nodes
    (``Summary.warning`` has the full text, naming Leiden)."""


class Quotient:
    """A quotient graph: one node per front, segment or site.

    ``sizes`` (vertices in each node), ``levels`` (smallest BFS level in it),
    ``kinds`` (``cap/pipe/junction/lone`` for fronts, ``tip/junction/body``
    for segments, ``site/component`` for sites), ``internal_edges`` (edges
    with both ends inside), ``edges`` ((e, 2) int64, ``a < b``, sorted) and
    ``weights`` (original edges between the two nodes), as in the CLI's
    ``summary.graphml``, ``segments.graphml`` and ``fronts.graphml``.
    """

    sizes: npt.NDArray[np.int64]
    levels: npt.NDArray[np.int64]
    kinds: list[str]
    internal_edges: npt.NDArray[np.int64]
    edges: npt.NDArray[np.int64]
    weights: npt.NDArray[np.int64]

    def __init__(self, data: dict[str, Any]) -> None:
        self.sizes = data["sizes"]
        self.levels = data["levels"]
        self.kinds = data["kinds"]
        self.internal_edges = data["internal_edges"]
        self.edges = data["edges"]
        self.weights = data["weights"]

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return len(self.sizes)

    def to_networkx(self) -> Any:
        """The quotient as a ``networkx.Graph``: nodes ``0..n_nodes`` with
        attributes ``size``, ``kind``, ``level``, ``internal_edges``; edges
        with ``weight``. Imports networkx (ImportError without it)."""
        import networkx as nx  # type: ignore  # optional, maybe without stubs

        g = nx.Graph()
        for i in range(self.n_nodes):
            g.add_node(i, size=int(self.sizes[i]), kind=self.kinds[i], level=int(self.levels[i]),
                       internal_edges=int(self.internal_edges[i]))
        g.add_weighted_edges_from(
            (int(a), int(b), int(w)) for (a, b), w in zip(self.edges, self.weights)
        )
        return g

    def __repr__(self) -> str:
        return f"<bfg.Quotient: {self.n_nodes} nodes, {len(self.edges)} edges>"


class Summary:
    """The BFG summary of a network (the result of :func:`summary`).

    Labels per vertex, int64, in vertex order (the graph's node order, the
    edge array's ids, or the file's order): ``front_labels``,
    ``segment_labels``, ``site_labels`` (``labels.csv`` of ``bfg network``);
    :meth:`labels` gives them as a dict keyed by the graph's own node ids
    and :meth:`partition` as sets of nodes. ``fronts``, ``segments``,
    ``sites`` are the :class:`Quotient` graphs. ``diagnostics`` is the dict
    of the CLI's ``diagnostics.json`` (without ``file``); the most used
    numbers are attributes too. ``nodes`` is the node id of each vertex
    (networkx nodes, the file's ids as strings) or None for an edge array
    (vertex ``i`` is id ``i``). ``sweep`` is the rows of ``sweep.csv``
    (``beta``, ``sites``, ``q``) with ``sweep=True``, else None.
    """

    nodes: list[Hashable] | None
    front_labels: npt.NDArray[np.int64]
    segment_labels: npt.NDArray[np.int64]
    site_labels: npt.NDArray[np.int64]
    fronts: Quotient
    segments: Quotient
    sites: Quotient
    diagnostics: dict[str, Any]
    sweep: list[dict[str, Any]] | None

    def __init__(self, data: dict[str, Any], nodes: list[Hashable] | None) -> None:
        self.nodes = nodes
        self.front_labels = data["front"]
        self.segment_labels = data["segment"]
        self.site_labels = data["site"]
        self.fronts = Quotient(data["fronts"])
        self.segments = Quotient(data["segments"])
        self.sites = Quotient(data["sites"])
        self.diagnostics = data["diagnostics"]
        self.sweep = data["sweep"]

    @property
    def n_vertices(self) -> int:
        """Vertices of the network."""
        return int(self.diagnostics["vertices"])

    @property
    def bfs_depth(self) -> int:
        """Levels of the final BFG (few on small-world networks)."""
        return int(self.diagnostics["bfs_depth"])

    @property
    def largest_front_share(self) -> float:
        """Share of the vertices in the largest front (warning above 0.25)."""
        return float(self.diagnostics["largest_front_share"])

    @property
    def compression(self) -> dict[str, float]:
        """Vertices per node at each granularity (``fronts``, ``segments``, ``sites``)."""
        return dict(self.diagnostics["compression"])

    @property
    def modularity(self) -> dict[str, float]:
        """Newman's Q of the fronts, segments and sites as partitions."""
        return dict(self.diagnostics["modularity"])

    @property
    def warning(self) -> str | None:
        """The small-world warning's text, or None."""
        w = self.diagnostics["warning"]
        return None if w is None else str(w)

    @property
    def notes(self) -> list[str]:
        """What the reader did (self-loops dropped, repeated edges merged, directed made undirected)."""
        return list(self.diagnostics["notes"])

    def label_array(self, granularity: Literal["front", "segment", "site"] = "site") -> npt.NDArray[np.int64]:
        """The int64 label of every vertex at ``"front"``, ``"segment"`` or ``"site"``."""
        return {"front": self.front_labels, "segment": self.segment_labels,
                "site": self.site_labels}[_check(granularity)]

    def quotient(self, granularity: Literal["front", "segment", "site"] = "site") -> Quotient:
        """The quotient graph at a granularity."""
        return getattr(self, _QUOTIENTS[_check(granularity)])  # type: ignore[no-any-return]

    def labels(self, granularity: Literal["front", "segment", "site"] = "site") -> dict[Hashable, int]:
        """``{node: label}`` keyed by the graph's own node ids (vertex index
        for an edge array). O(V)."""
        a = self.label_array(granularity).tolist()
        keys = self.nodes if self.nodes is not None else range(len(a))
        return dict(zip(keys, a))

    def partition(self, granularity: Literal["front", "segment", "site"] = "site") -> list[set[Hashable]]:
        """The clusters as sets of node ids, cluster ``i`` at index ``i``
        (networkx's community format: ``nx.community.modularity(G,
        s.partition())``). Vertices labelled -1 are left out. O(V)."""
        a = self.label_array(granularity).tolist()
        keys = self.nodes if self.nodes is not None else range(len(a))
        out: list[set[Hashable]] = [set() for _ in range(self.quotient(granularity).n_nodes)]
        for key, label in zip(keys, a):
            if label >= 0:
                out[label].add(key)
        return out

    def __repr__(self) -> str:
        c = self.diagnostics["counts"]
        return (f"<bfg.Summary: {self.n_vertices} vertices, {c['fronts']} fronts, "
                f"{c['segments']} segments, {c['sites']} sites, Q = {self.modularity['sites']:.3f}>")


def _check(granularity: str) -> str:
    if granularity not in _GRANULARITIES:
        raise ValueError(f"granularity={granularity!r}: expected one of 'front', 'segment', 'site'")
    return granularity


def _is_graph(g: object) -> bool:
    return (not isinstance(g, np.ndarray) and hasattr(g, "edges") and hasattr(g, "nodes")
            and hasattr(g, "__iter__") and hasattr(g, "__len__"))


def summary(
    graph: Union[Any, npt.ArrayLike, str, os.PathLike[str]],
    *,
    n: int | None = None,
    beta: int | None = None,
    sites: int | None = None,
    sweep: bool = False,
    method: Literal["refined", "nearest"] = "refined",
    seed: int = 0,
    ids: Literal["auto", "names", "0", "1"] = "auto",
    warn: bool = True,
) -> Summary:
    """The BFG summary of a network, as ``bfg network`` computes it.

    ``graph`` is a networkx graph (or anything that iterates its nodes and
    has ``edges()``; directed graphs are made undirected), an (m, 2)
    integer array of edges between vertices ``0..n`` (``n`` defaults to the
    largest id + 1), or the path of a GraphML, Matrix Market or edge-list
    file (``ids`` is ``--ids``, for edge lists). Options as the CLI's:
    ``beta`` (``--beta``: junctions of BFG degree above β are sites,
    default 2), ``sites`` (``--sites K``: the K junctions of highest
    degree), ``sweep`` (``--sweep``: every β, the summary at the highest Q),
    ``method`` (``"refined"`` or ``"nearest"``), ``seed`` (TopoBFG's).
    ``beta``, ``sites`` and ``sweep`` exclude each other.

    The labels equal ``labels.csv`` of ``bfg network`` for the same graph
    and options (for a networkx graph, the one whose nodes and edges are the
    file's, in the file's node order). On a small-world network (largest
    front above 25% of the vertices) a :class:`SmallWorldWarning` is issued
    unless ``warn=False``; the text is ``Summary.warning`` either way.

    Raises :class:`bfg.NetworkError` for an unreadable file (file, line,
    byte) or an edge naming a vertex outside ``0..n``, ``ValueError`` for
    bad options or a wrong shape, ``TypeError`` for non-integer edges.
    """
    opts: dict[str, Any] = dict(beta=beta, sites=sites, sweep=sweep, method=method, seed=seed)
    if ids != "auto" and not isinstance(graph, (str, os.PathLike)):
        raise ValueError("ids= is for edge-list files")
    if isinstance(graph, (str, os.PathLike)):
        if n is not None:
            raise ValueError("n= is for edge arrays; a file says its own vertices")
        data = _bfg._summary_file(os.fspath(graph), ids=ids, **opts)
        nodes: list[Hashable] | None = data["ids"]
    elif _is_graph(graph):
        if n is not None:
            raise ValueError("n= is for edge arrays; a graph has len(G) vertices")
        g: Any = graph
        nodes = list(g)
        index = {v: i for i, v in enumerate(nodes)}
        flat = [index[x] for e in g.edges() for x in e[:2]]
        edges = np.array(flat, dtype=np.int64).reshape(-1, 2)
        directed = bool(getattr(g, "is_directed", lambda: False)())
        data = _bfg._summary_edges(edges, len(nodes), directed=directed, **opts)
    else:
        data = _bfg._summary_edges(graph, n, **opts)
        nodes = None
    s = Summary(data, nodes)
    if warn and s.warning is not None:
        warnings.warn(s.warning, SmallWorldWarning, stacklevel=2)
    return s
