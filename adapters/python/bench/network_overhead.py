"""bfg.summary's call overhead against the CLI on one network (median of 5
runs each, after a warm-up run):

    python adapters/python/bench/network_overhead.py [NETWORK] [CLI]

NETWORK defaults to the power grid, power.edges ($BFG_NETWORKS or
../shared/data/networks); CLI to target/release/bfg. Prints, in
milliseconds: the CLI's whole `bfg network FILE -o DIR` process (start,
read, summary, six output files); from Python `bfg.summary(path)` (read +
summary), `bfg.summary(edges)` on the (m, 2) array and its part that is not
the library's summary (array conversion, building the graph, the result's
arrays and dicts, GIL release), and `bfg.summary(G)` on a networkx graph
(numbering its nodes in Python) when networkx is installed.
"""

import os
import statistics
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

import bfg

REPO = Path(__file__).resolve().parents[3]


def median_ms(f, runs=5):
    f()  # warm-up
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        r = f()
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times), r


def main():
    data = Path(os.environ.get("BFG_NETWORKS") or REPO.parent / "shared" / "data" / "networks")
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else data / "power.edges"
    cli = Path(sys.argv[2]) if len(sys.argv) > 2 else REPO / "target" / "release" / "bfg"
    out = tempfile.mkdtemp()
    warnings.simplefilter("ignore", bfg.SmallWorldWarning)
    t_cli, _ = median_ms(lambda: subprocess.run([str(cli), "network", str(path), "-o", out],
                                                check=True, capture_output=True))
    t_file, s = median_ms(lambda: bfg.summary(path))
    print(f"{path.name}: {s.n_vertices} vertices, {s.diagnostics['edges']} edges")
    print(f"CLI process `bfg network FILE -o DIR`: {t_cli:.1f} ms")
    print(f"bfg.summary(path) (read + summary):     {t_file:.1f} ms")
    ids = [int(i) for i in s.nodes] if all(i.isdigit() for i in s.nodes) else None
    if ids is not None:
        raw = np.loadtxt(path, dtype=np.int64, comments=("#", "%"), usecols=(0, 1))
        edges = np.searchsorted(np.array(ids), raw)
        t_arr, a = median_ms(lambda: bfg.summary(edges))
        lib = 1000 * a.diagnostics["summary_seconds"]
        print(f"bfg.summary(edges):                     {t_arr:.1f} ms, of which the library's "
              f"summary {lib:.1f} ms: overhead {t_arr - lib:.1f} ms")
        try:
            import networkx as nx
        except ImportError:
            return
        G = nx.Graph()
        G.add_nodes_from(ids)
        G.add_edges_from(raw.tolist())
        t_nx, _ = median_ms(lambda: bfg.summary(G))
        print(f"bfg.summary(G) (networkx):              {t_nx:.1f} ms")


if __name__ == "__main__":
    main()
