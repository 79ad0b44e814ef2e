"""Python call overhead against the CLI on one mesh (one run each, after a
warm-up run that fills the file cache):

    python adapters/python/bench/overhead.py [MESH] [CLI]

MESH defaults to the largest Princeton benchmark mesh, 305.off (BFG_PSB or
../shared/data/psb); CLI to target/release/bfg. Prints, in milliseconds:
the CLI's `bfg segment --faces` (process start, reading, analysis, writing
its four files) and the same analysis from Python: import numpy, import bfg, read_mesh,
segment(faces=True), and the part of segment() that is not the library's
analysis (array conversion, option parsing, GIL release).
"""

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]


def main():
    psb = Path(os.environ.get("BFG_PSB") or REPO.parent / "shared" / "data" / "psb")
    mesh = Path(sys.argv[1]) if len(sys.argv) > 1 else psb / "off" / "305.off"
    cli = Path(sys.argv[2]) if len(sys.argv) > 2 else REPO / "target" / "release" / "bfg"
    out = Path(tempfile.mkdtemp())
    cmd = [str(cli), "segment", "--faces", str(mesh), "-o", str(out), "-j", "1"]
    subprocess.run(cmd, check=True, capture_output=True)  # warm-up
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    t_cli = time.perf_counter() - t

    t = time.perf_counter()
    import numpy  # noqa: F401  (a numpy user has it loaded; timed on its own)

    t_numpy = time.perf_counter() - t
    t = time.perf_counter()
    import bfg

    t_import = time.perf_counter() - t
    t = time.perf_counter()
    m = bfg.read_mesh(mesh)
    t_read = time.perf_counter() - t
    t = time.perf_counter()
    a = m.analyse(faces=True)
    labels = a.labels
    t_seg = time.perf_counter() - t
    t_lib = a.seconds
    print(f"mesh: {mesh} ({m.n_vertices} vertices, {m.n_faces} faces, {a.n_segments} segments)")
    print(f"CLI bfg segment --faces (whole process):   {1e3 * t_cli:8.1f} ms")
    print(f"Python import numpy:                       {1e3 * t_numpy:8.1f} ms")
    print(f"Python import bfg:                         {1e3 * t_import:8.1f} ms")
    print(f"Python bfg.read_mesh:                      {1e3 * t_read:8.1f} ms")
    print(f"Python mesh.analyse(faces=True).labels:    {1e3 * t_seg:8.1f} ms")
    print(f"  of which the library's analysis:         {1e3 * t_lib:8.1f} ms")
    print(f"  binding overhead (the rest):             {1e3 * (t_seg - t_lib):8.1f} ms")
    print(f"Python read + segment:                     {1e3 * (t_read + t_seg):8.1f} ms")
    assert len(labels) == m.n_faces


if __name__ == "__main__":
    main()
