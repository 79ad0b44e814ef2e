"""bfg.summary: hand-known facts on small graphs, the error paths, and the
labels and diagnostics against ``bfg network FILE -o DIR`` on the project's
networks (/work/shared/data/networks, or $BFG_NETWORKS; skipped when absent)."""

import csv
import json
import os
import warnings
from pathlib import Path

import numpy as np
import pytest

import bfg
from conftest import REPO, run


def _networks():
    for c in [os.environ.get("BFG_NETWORKS"), REPO.parent / "shared" / "data" / "networks"]:
        if c and (Path(c) / "karate.graphml").is_file():
            return Path(c)
    return None


@pytest.fixture(scope="session")
def networks():
    p = _networks()
    if p is None:
        pytest.skip("networks not found ($BFG_NETWORKS, ../shared/data/networks)")
    return p


def star(arms=3, length=4):
    """A star: vertex 0 and `arms` paths of `length` vertices."""
    e = []
    for a in range(arms):
        prev = 0
        for i in range(length):
            v = 1 + a * length + i
            e.append((prev, v))
            prev = v
    return np.array(e)


def test_star_by_hand():
    s = bfg.summary(star(3, 4))
    assert s.n_vertices == 13 and s.diagnostics["edges"] == 12 and s.diagnostics["components"] == 1
    assert s.warning is None and s.nodes is None
    # Labels nest: a front lies in one segment, a segment in one site.
    for fine, coarse in [(s.front_labels, s.segment_labels), (s.segment_labels, s.site_labels)]:
        pairs = set(zip(fine.tolist(), coarse.tolist()))
        assert len(pairs) == len(set(fine.tolist()))
    for g in ("front", "segment", "site"):
        q = s.quotient(g)
        labels = s.label_array(g)
        assert labels.dtype == np.int64 and labels.min() >= 0
        np.testing.assert_array_equal(q.sizes, np.bincount(labels, minlength=q.n_nodes))
        # Every original edge is inside a node or counted on a quotient edge.
        assert q.internal_edges.sum() + q.weights.sum() == 12
        assert q.edges.shape == (len(q.weights), 2) and (q.edges[:, 0] < q.edges[:, 1]).all()
        assert s.compression[g + "s"] == pytest.approx(13 / q.n_nodes)
    assert s.labels("site") == {i: int(x) for i, x in enumerate(s.site_labels)}
    assert sorted(len(p) for p in s.partition("front")) == sorted(s.fronts.sizes.tolist())


def test_repeated_edges_and_loops_are_noted():
    e = np.array([[0, 1], [1, 0], [1, 2], [2, 2], [1, 2]], dtype=np.int32)
    s = bfg.summary(e, n=5)  # vertices 3 and 4 isolated
    assert s.n_vertices == 5 and s.diagnostics["edges"] == 2 and s.diagnostics["components"] == 3
    assert any("self-loop" in n for n in s.notes) and any("repeated" in n for n in s.notes)


def test_options_and_rules():
    e = star(5, 3)
    assert bfg.summary(e, sites=0).sites.n_nodes == 1
    assert bfg.summary(e, beta=10).diagnostics["site_rule"]["beta"] == 10
    s = bfg.summary(e, sweep=True)
    assert s.sweep and all(set(r) == {"beta", "sites", "q"} for r in s.sweep)
    best = max(s.sweep, key=lambda r: (r["q"], -r["beta"]))
    assert s.diagnostics["site_rule"]["beta"] == best["beta"]
    assert bfg.summary(e, method="nearest").diagnostics["site_rule"]["method"] == "nearest"


def test_errors():
    with pytest.raises(bfg.NetworkError, match=r"edges\[1\] has vertex -3"):
        bfg.summary(np.array([[0, 1], [-3, 1]]))
    with pytest.raises(bfg.NetworkError, match="expected 0..2"):
        bfg.summary(np.array([[0, 5]]), n=2)
    with pytest.raises(TypeError, match="integers"):
        bfg.summary(np.array([[0.0, 1.5]]))
    with pytest.raises(ValueError, match=r"shape \(m, 2\)"):
        bfg.summary(np.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="exclude each other"):
        bfg.summary(star(), beta=3, sweep=True)
    with pytest.raises(ValueError, match="nearest"):
        bfg.summary(star(), method="closest")
    with pytest.raises(ValueError, match="granularity"):
        bfg.summary(star()).labels("cluster")


def test_broken_file_names_file_and_line(tmp_path):
    p = tmp_path / "bad.edges"
    p.write_text("0 1\n1\n")
    with pytest.raises(bfg.NetworkError) as e:
        bfg.summary(p)
    assert isinstance(e.value, bfg.BfgError)
    assert e.value.path == str(p) and e.value.line == 2 and e.value.offset == 4
    assert str(e.value).startswith(f"{p}: line 2 (byte 4): ")
    g = tmp_path / "bad.graphml"
    g.write_text('<graphml><graph><node id="a"/><edge source="a" target="b"/></graph></graphml>')
    with pytest.raises(bfg.NetworkError, match="bad.graphml: line 1"):
        bfg.summary(str(g))


def test_duck_typed_graph_without_networkx():
    class Tiny:
        """Iterates its nodes and has edges(), as networkx graphs do."""

        nodes = ["a", "b", "c", "d"]

        def __iter__(self):
            return iter(self.nodes)

        def __len__(self):
            return 4

        def edges(self):
            return [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")]

    s = bfg.summary(Tiny(), warn=False)
    r = bfg.summary(np.array([[0, 1], [1, 2], [2, 0], [2, 3]]), warn=False)
    assert s.labels("front") == dict(zip("abcd", r.front_labels.tolist()))
    assert s.nodes == ["a", "b", "c", "d"]


def test_small_world_warning():
    # A complete graph: one front after the seed holds almost everything.
    k = np.array([(i, j) for i in range(12) for j in range(i + 1, 12)])
    with pytest.warns(bfg.SmallWorldWarning, match="Leiden"):
        s = bfg.summary(k)
    assert s.largest_front_share > 0.25 and "small-world" in s.warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        bfg.summary(k, warn=False)


def cli_labels(cli, path, out, flags):
    code, _, err = run(cli, "network", path, "-o", out, *flags)
    assert code == 0, err
    with open(out / "labels.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["vertex", "front", "segment", "site"]
    ids = [r[0] for r in rows[1:]]
    labels = np.array([[int(x) for x in r[1:]] for r in rows[1:]], dtype=np.int64).reshape(-1, 3)
    return ids, labels, json.loads((out / "diagnostics.json").read_text())


def assert_same(s, ids, labels, diag):
    np.testing.assert_array_equal(s.front_labels, labels[:, 0])
    np.testing.assert_array_equal(s.segment_labels, labels[:, 1])
    np.testing.assert_array_equal(s.site_labels, labels[:, 2])
    for k in ("vertices", "edges", "components", "bfs_depth", "largest_front", "largest_front_share",
              "counts", "compression", "modularity", "warning", "site_rule", "seed"):
        assert s.diagnostics[k] == diag[k], k


FLAGS = [
    ({}, []),
    ({"beta": 4, "method": "nearest"}, ["--beta", "4", "--method", "nearest"]),
    ({"sites": 5, "seed": 3}, ["--sites", "5", "--seed", "3"]),
    ({"sweep": True}, ["--sweep"]),
]


@pytest.mark.parametrize("name", ["karate.graphml", "power.edges", "polbooks.graphml", "football.graphml"])
@pytest.mark.parametrize("variant", range(len(FLAGS)))
def test_file_matches_cli(cli, networks, tmp_path, name, variant):
    path = networks / name
    if not path.is_file():
        pytest.skip(f"{path} absent")
    kwargs, flags = FLAGS[variant]
    ids, labels, diag = cli_labels(cli, path, tmp_path, flags)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bfg.SmallWorldWarning)
        s = bfg.summary(path, **kwargs)
    assert s.nodes == ids
    assert_same(s, ids, labels, diag)
    assert s.notes == diag["notes"]


@pytest.mark.parametrize("name", ["karate.graphml", "polbooks.graphml", "football.graphml"])
def test_networkx_graph_matches_cli(cli, networks, tmp_path, name):
    nx = pytest.importorskip("networkx")
    path = networks / name
    if not path.is_file():
        pytest.skip(f"{path} absent")
    G = nx.read_graphml(path)
    ids, labels, diag = cli_labels(cli, path, tmp_path, ["--sweep"])
    s = bfg.summary(G, sweep=True, warn=False)
    assert list(G) == ids
    assert_same(s, ids, labels, diag)
    assert s.labels("site") == dict(zip(ids, labels[:, 2].tolist()))
    # The quotient as networkx sees it, and Q as networkx computes it.
    assert s.sites.to_networkx().number_of_nodes() == s.sites.n_nodes
    q = nx.community.modularity(G, s.partition("front"), weight=None)  # unweighted, as the crate
    assert q == pytest.approx(s.modularity["fronts"], abs=1e-12)


def test_edge_array_matches_cli(cli, networks, tmp_path):
    path = networks / "power.edges"
    if not path.is_file():
        pytest.skip(f"{path} absent")
    raw = np.loadtxt(path, dtype=np.int64, comments="#")
    # `--ids auto`: the distinct numbers in ascending order are the vertices.
    uniq, dense = np.unique(raw[:, :2], return_inverse=True)
    ids, labels, diag = cli_labels(cli, path, tmp_path, ["--beta", "8"])
    s = bfg.summary(dense.reshape(-1, 2), beta=8)
    assert [str(u) for u in uniq] == ids
    assert_same(s, ids, labels, diag)
