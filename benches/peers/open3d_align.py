#!/usr/bin/env python3
"""Open3D on the alignment benchmark of `bfg align-bench` (the dissertation's
Chapter 7), on exactly the same cases, so that the README's comparison is
reproducible. Not part of CI.

    python3 benches/peers/open3d_align.py -o out/open3d \
        [--data DIR] [--classes Human,Ant] [--limit N] [--conditions iii] [-j 2]
    target/release/bfg align-bench -o out/align --peers out/open3d/cases.csv

Methods (Open3D's own pipelines, the recipe of its global-registration
tutorial, voxel = 1/50 of the target's bounding-box diagonal):
  open3d-fpfh-ransac-icp: voxel downsampling, normals, FPFH features, RANSAC on
      feature matches (mutual filter, edge-length 0.9 and distance checkers,
      100,000 iterations, confidence 0.999), then point-to-plane ICP;
  open3d-fgr-icp: the same features, Fast Global Registration, then the same ICP.

The protocol (random rigid transforms, vertex noise, landmark error, cases) is
that of docs/benchmark.md (alignment benchmark) and `eval/src/align_bench/protocol.rs`, reimplemented
here line by line: SplitMix64, uniform = (next >> 11) * 2^-53, Box-Muller
normals in pairs, seeds 0x5EED_0000_0000_0000 ^ (c << 40) ^ (r << 32) ^ m and
0x0A15_E000_0000_0000 ^ m. Run `--self-test` to check it against hand values
that the Rust tests check too.

Outputs under -o, in the layout of `bfg align-bench`: cases.csv (same header;
read it back with `bfg align-bench --peers`), errors.csv (same header and
groups) and timing.csv.

Installing: if `import open3d` fails, the script creates a virtual environment
at target/open3d-venv (beside the workspace's build output, not committed),
runs `pip install $OPEN3D_PIP numpy` in it (default `open3d-cpu==0.20.0`, the
CPU build of Open3D 0.20: the same `open3d` module without the CUDA
libraries; set OPEN3D_PIP=open3d==0.20.0 for the full wheel) and re-runs
itself with that interpreter. Open3D's wheel links libusb-1.0 and libgomp: on
Debian/Ubuntu `apt-get install libusb-1.0-0 libgomp1` if the import fails with
`libusb-1.0.so.0: cannot open shared object file`.
"""

import argparse
import math
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
VENV = ROOT / "target" / "open3d-venv"
MASK = 0xFFFFFFFFFFFFFFFF
HEADLINE = ["Human", "Ant", "Octopus", "Hand", "Armadillo", "Fourleg", "Airplane", "Chair", "Bird"]
CASES_HEADER = "condition,method,class,p,q,value,error_pq,error_qp,path_pq,path_qp,failures"
ERRORS_HEADER = "condition,method,kind,group,n,mean,median,area,mean_cross,n_odd,mean_odd,failures"
CONDITIONS = {"i": 1, "ii": 2, "iii": 3}
METHODS = ["open3d-fpfh-ransac-icp", "open3d-fgr-icp"]


# ---------------------------------------------------------------- protocol

class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)


def uniform(rng):
    return (rng.next_u64() >> 11) * (1.0 / (1 << 53))


class Normals:
    """Box-Muller normals drawn in pairs and handed out in order."""

    def __init__(self, seed):
        self.rng = SplitMix64(seed)
        self.spare = None

    def next_normal(self):
        if self.spare is not None:
            z1, self.spare = self.spare, None
            return z1
        u1 = 1.0 - uniform(self.rng)
        u2 = uniform(self.rng)
        r = math.sqrt(-2.0 * math.log(u1))
        a = 2.0 * math.pi * u2
        self.spare = r * math.sin(a)
        return r * math.cos(a)

    def next_uniform(self):
        return uniform(self.rng)

    def unit_vector(self):
        while True:
            v = (self.next_normal(), self.next_normal(), self.next_normal())
            n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            if n >= 1e-12:
                return (v[0] / n, v[1] / n, v[2] / n)


def transform_seed(condition, role, mesh):
    return 0x5EED_0000_0000_0000 ^ (condition << 40) ^ (role << 32) ^ mesh


def noise_seed(mesh):
    return 0x0A15_E000_0000_0000 ^ mesh


def rotation_of_quaternion(q):
    n = math.sqrt(sum(c * c for c in q))
    w, x, y, z = (c / n for c in q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def random_rigid(condition, role, mesh, diagonal):
    """4x4 row-major [R | t]: 4 normals -> quaternion -> R, 3 uniforms -> t."""
    n = Normals(transform_seed(condition, role, mesh))
    while True:
        q = [n.next_normal() for _ in range(4)]
        if math.sqrt(sum(c * c for c in q)) >= 1e-12:
            break
    r = rotation_of_quaternion(q)
    m = [row[:] + [0.0] for row in r] + [[0.0, 0.0, 0.0, 1.0]]
    for i in range(3):
        m[i][3] = (2.0 * n.next_uniform() - 1.0) * diagonal
    return m


def add_noise(positions, mesh, diagonal):
    n = Normals(noise_seed(mesh))
    step = diagonal / 100.0
    out = []
    for p in positions:
        u = n.unit_vector()
        out.append((p[0] + u[0] * step, p[1] + u[1] * step, p[2] + u[2] * step))
    return out


def apply(m, p):
    return tuple(m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3))


def landmark_error(alpha, source, target, diagonal):
    """Eq. 7.5: mean_k |alpha(a_k) - b_k| / diagonal."""
    if not source or len(source) != len(target):
        return float("nan")
    s = 0.0
    for a, b in zip(source, target):
        x = apply(alpha, a)
        s += math.sqrt(sum((x[k] - b[k]) ** 2 for k in range(3)))
    return s / len(source) / diagonal


def self_test():
    r = SplitMix64(0)
    assert r.next_u64() == 0xE220A8397B1DCDAF
    assert uniform(SplitMix64(0)) == 0.8833108082136426
    n = Normals(0)
    z0, z1 = n.next_normal(), n.next_normal()
    assert abs(z0 - -1.883908) < 1e-5 and abs(z1 - 0.864507) < 1e-5, (z0, z1)
    assert transform_seed(3, 1, 81) == 0x5EED_0301_0000_0051
    assert noise_seed(0x51) == 0x0A15_E000_0000_0051
    r = rotation_of_quaternion([1.0, 1.0, 1.0, 1.0])
    want = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]
    assert all(abs(r[i][j] - want[i][j]) < 1e-15 for i in range(3) for j in range(3))
    m = random_rigid(1, 0, 7, 2.0)
    assert all(abs(m[i][3]) <= 2.0 for i in range(3))
    print("protocol self-test passed")


# ---------------------------------------------------------------- data

def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if tokens[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    k = 4
    pos = []
    for _ in range(nv):
        pos.append((float(tokens[k]), float(tokens[k + 1]), float(tokens[k + 2])))
        k += 3
    faces = []
    for _ in range(nf):
        c = int(tokens[k])
        faces.append(tuple(int(t) for t in tokens[k + 1 : k + 1 + c]))
        k += 1 + c
    return pos, faces


def diagonal(pos):
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    return math.sqrt(sum((hi[k] - lo[k]) ** 2 for k in range(3)))


def read_vts(path, vertices):
    ids = []
    for i, line in enumerate(open(path), 1):
        f = line.split()
        if not f:
            continue
        v = int(f[0])
        if not 0 <= v < vertices:
            raise ValueError(f"{path}:line {i}: vertex id {v} is not below {vertices}")
        ids.append(v)
    return ids


def cases(meshes, conditions):
    """(condition, class, p, q) in the order of eval/src/align_bench/cases.rs."""
    classes = sorted({c for _, c in meshes})
    out = []
    for cond in ["i", "ii", "iii"]:
        for cls in classes:
            ids = [m for m, c in meshes if c == cls]
            for i, p in enumerate(ids):
                if cond in conditions:
                    out.append((cond, cls, p, p))
                if cond == "iii":
                    for q in ids[i + 1 :]:
                        if cond in conditions:
                            out.append((cond, cls, p, q))
    return out


# ---------------------------------------------------------------- Open3D

def bootstrap():
    try:
        import open3d  # noqa: F401
        import numpy  # noqa: F401
        return
    except ImportError as e:
        if os.environ.get("BFG_OPEN3D_BOOTSTRAPPED"):
            sys.exit(f"open3d does not import even in {VENV}: {e}\n"
                     "(on Debian/Ubuntu: apt-get install libusb-1.0-0 libgomp1)")
    py = VENV / "bin" / "python"
    if not py.exists():
        subprocess.check_call([sys.executable, "-m", "venv", str(VENV)])
    pkg = os.environ.get("OPEN3D_PIP", "open3d-cpu==0.20.0")
    ok = subprocess.call([str(py), "-c", "import open3d, numpy"], stderr=subprocess.DEVNULL) == 0
    if not ok:
        subprocess.check_call([str(py), "-m", "pip", "install", "-q", pkg, "numpy"])
    env = dict(os.environ, BFG_OPEN3D_BOOTSTRAPPED="1")
    os.execve(str(py), [str(py), *sys.argv], env)


class Instance:
    def __init__(self, o3d, np, points, landmarks):
        pts = np.asarray(points, dtype=np.float64)
        self.landmarks = landmarks
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        self.diag_seen = float(np.linalg.norm(hi - lo))
        self.cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
        self.cache = {}

    def features(self, o3d, voxel, seconds):
        """Downsampled cloud with normals and its FPFH features at `voxel`
        (cached; the time of a new computation is appended to `seconds`)."""
        key = round(voxel, 12)
        if key not in self.cache:
            t0 = time.perf_counter()
            down = self.cloud.voxel_down_sample(voxel)
            down.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2 * voxel, max_nn=30))
            fpfh = o3d.pipelines.registration.compute_fpfh_feature(
                down, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100))
            self.cache[key] = (down, fpfh)
            seconds.append(time.perf_counter() - t0)
        return self.cache[key]


def align_pair(o3d, np, method, src, tgt, feature_seconds):
    reg = o3d.pipelines.registration
    # One voxel for both clouds: 1/50 of the target's bounding-box diagonal
    # as the aligner sees it (axis-aligned, after X1).
    voxel = tgt.diag_seen / 50.0
    s_down, s_fpfh = src.features(o3d, voxel, feature_seconds)
    t_down, t_fpfh = tgt.features(o3d, voxel, feature_seconds)
    o3d.utility.random.seed(0)
    if method == "open3d-fpfh-ransac-icp":
        dist = 1.5 * voxel
        g = reg.registration_ransac_based_on_feature_matching(
            s_down, t_down, s_fpfh, t_fpfh, True, dist,
            reg.TransformationEstimationPointToPoint(False), 3,
            [reg.CorrespondenceCheckerBasedOnEdgeLength(0.9),
             reg.CorrespondenceCheckerBasedOnDistance(dist)],
            reg.RANSACConvergenceCriteria(100000, 0.999))
    else:
        g = reg.registration_fgr_based_on_feature_matching(
            s_down, t_down, s_fpfh, t_fpfh,
            reg.FastGlobalRegistrationOption(maximum_correspondence_distance=0.5 * voxel))
    icp = reg.registration_icp(
        s_down, t_down, voxel, g.transformation,
        reg.TransformationEstimationPointToPlane(),
        reg.ICPConvergenceCriteria(max_iteration=50))
    return np.asarray(icp.transformation).tolist()


def run_chunk(args):
    """One (condition, class) chunk: prepare its instances once, align every case."""
    data, cond, cls, chunk, methods = args
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import numpy as np
    import open3d as o3d
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    c = CONDITIONS[cond]
    meshes = {}
    needed = sorted({m for _, _, p, q in chunk for m in (p, q)})
    for m in needed:
        pos, _ = read_off(Path(data) / "off" / f"{m}.off")
        lm = read_vts(Path(data) / "landmarks" / f"{m}.vts", len(pos))
        meshes[m] = (pos, lm, diagonal(pos))
    instances = {}
    prep_seconds = []

    def instance(m, role):
        if (m, role) not in instances:
            pos, lm, d = meshes[m]
            base = add_noise(pos, m, d) if (role == 1 and c >= 2) else pos
            x = random_rigid(c, role, m, d)
            pts = [apply(x, p) for p in base]
            t0 = time.perf_counter()
            inst = Instance(o3d, np, pts, [pts[v] for v in lm])
            prep_seconds.append(time.perf_counter() - t0)
            instances[(m, role)] = inst
        return instances[(m, role)]

    rows, align_seconds = [], {m: [] for m in methods}
    for (_, _, p, q) in chunk:
        for method in methods:
            dirs = []
            for s, t in ([(p, p)] if p == q else [(p, q), (q, p)]):
                src, tgt = instance(s, 0), instance(t, 1)
                feat = []
                t0 = time.perf_counter()
                try:
                    alpha = align_pair(o3d, np, method, src, tgt, feat)
                    path, failed = method, 0
                except Exception:  # an Open3D error fails the direction, not the run
                    alpha, path, failed = [[float(i == j) for j in range(4)] for i in range(4)], "failed", 1
                # Features are computed once per instance and voxel, on first
                # use: their time counts as analysis, not as alignment.
                secs = time.perf_counter() - t0 - sum(feat)
                prep_seconds.extend(feat)
                align_seconds[method].append(secs)
                e = landmark_error(alpha, src.landmarks, tgt.landmarks, meshes[t][2])
                dirs.append((e, path, failed))
            value = dirs[0][0] if len(dirs) == 1 else (dirs[0][0] + dirs[1][0]) / 2.0
            rows.append((cond, method, cls, p, q, value, dirs))
    return rows, prep_seconds, align_seconds


def fmt(x):
    if x != x:
        return ""
    if x != 0.0 and abs(x) < 1e-3:
        return f"{x:.6e}"
    return f"{x:.6f}"


def median(v):
    v = sorted(v)
    n = len(v)
    if n == 0:
        return float("nan")
    return v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2.0


def stats(rows):
    vals = [r[5] for r in rows if r[5] == r[5]]
    cross = [r[5] for r in rows if r[5] == r[5] and r[3] != r[4]]
    odd = [r[5] for r in rows if r[5] == r[5] and r[3] % 2 == 1 and r[4] % 2 == 1]
    mean = lambda v: sum(v) / len(v) if v else float("nan")  # noqa: E731
    fails = sum(d[2] for r in rows for d in r[6])
    return [str(len(vals)), fmt(mean(vals)), fmt(median(vals)), fmt(sum(vals)), fmt(mean(cross)),
            str(len(odd)), fmt(mean(odd)), str(fails)]


def write_outputs(a, results, conditions, methods):
    """Writes cases.csv, errors.csv and timing.csv from the chunks done so far."""
    results = [r for r in results if r is not None]
    rows = [r for res in results for r in res[0]]
    out = Path(a.output)
    out.mkdir(parents=True, exist_ok=True)
    # Each file is written beside its place and renamed over it, so that a
    # reader (bfg align-bench --peers) never sees half a file.
    def open_new(name):
        return open(out / (name + ".tmp"), "w")

    with open_new("cases.csv") as f:
        f.write(CASES_HEADER + "\n")
        for method in methods:
            for cond, m, cls, p, q, value, dirs in rows:
                if m != method:
                    continue
                d1 = dirs[1] if len(dirs) > 1 else ("", "", 0)
                f.write(",".join([cond, m, cls, str(p), str(q), fmt(value), fmt(dirs[0][0]),
                                  fmt(d1[0]) if d1[0] != "" else "", dirs[0][1], d1[1],
                                  str(sum(d[2] for d in dirs))]) + "\n")
    os.replace(out / "cases.csv.tmp", out / "cases.csv")
    with open_new("errors.csv") as f:
        f.write(ERRORS_HEADER + "\n")
        classes = sorted({r[2] for r in rows})
        groups = classes + (["HEADLINE"] if any(c in HEADLINE for c in classes) else []) + ["ALL"]
        for cond in [c for c in ["i", "ii", "iii"] if c in conditions]:
            for method in methods:
                for g in groups:
                    sel = [r for r in rows if r[0] == cond and r[1] == method and
                           (g == "ALL" or (g == "HEADLINE" and r[2] in HEADLINE) or r[2] == g)]
                    if sel:
                        f.write(",".join([cond, method, "peer", g, *stats(sel)]) + "\n")
    os.replace(out / "errors.csv.tmp", out / "errors.csv")
    with open_new("timing.csv") as f:
        f.write("stage,name,items,mean_ms,median_ms,p90_ms,total_s\n")
        prep = [s for res in results for s in res[1]]
        def line(stage, name, v):
            v = sorted(v)
            n = len(v)
            if n == 0:
                return
            p90 = v[min(max(math.ceil(n * 0.9), 1), n) - 1]
            f.write(f"{stage},{name},{n},{sum(v) / n * 1e3:.4f},{median(v) * 1e3:.4f},{p90 * 1e3:.4f},{sum(v):.3f}\n")
        line("analysis", "open3d-downsample-normals-fpfh", prep)
        for method in methods:
            line("align", method, [s for res in results for s in res[2][method]])
    os.replace(out / "timing.csv.tmp", out / "timing.csv")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", required=False)
    ap.add_argument("--data", default=os.environ.get("BFG_PSB") or str(ROOT / ".." / "shared" / "data" / "psb"))
    ap.add_argument("--classes", help="comma-separated; default every class with landmarks")
    ap.add_argument("--limit", type=int)
    ap.add_argument("--conditions", default="i,ii,iii")
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        self_test()
        return
    if not a.output:
        ap.error("-o is required")
    self_test()
    bootstrap()
    data = Path(a.data)
    lines = (data / "classes.csv").read_text().splitlines()[1:]
    entries = sorted((int(i), c.strip()) for i, c in (l.split(",", 1) for l in lines if l.strip()))
    if a.classes:
        want = a.classes.split(",")
        entries = [e for e in entries if e[1] in want]
    entries = [e for e in entries if (data / "landmarks" / f"{e[0]}.vts").is_file()]
    if a.limit is not None:
        seen = {}
        kept = []
        for m, c in entries:
            seen[c] = seen.get(c, 0) + 1
            if seen[c] <= a.limit:
                kept.append((m, c))
        entries = kept
    conditions = a.conditions.split(",")
    methods = a.methods.split(",")
    all_cases = cases(entries, conditions)
    chunks = []
    for cond in ["i", "ii", "iii"]:
        for cls in sorted({c for _, c in entries}):
            ch = [x for x in all_cases if x[0] == cond and x[1] == cls]
            if ch:
                chunks.append((str(data), cond, cls, ch, methods))
    # The largest chunks first, so that two workers finish together.
    order = sorted(range(len(chunks)), key=lambda k: -len(chunks[k][3]))
    start = time.time()
    results = [None] * len(chunks)
    done = 0
    if a.jobs > 1:
        import multiprocessing as mp
        with mp.get_context("spawn").Pool(a.jobs) as pool:
            for k, r in zip(order, pool.imap(run_chunk, [chunks[k] for k in order])):
                results[k] = r
                done += 1
                write_outputs(a, results, conditions, methods)  # partial results survive an interruption
                print(f"{done}/{len(chunks)} chunks, {time.time() - start:.0f} s", file=sys.stderr)
    else:
        for k in order:
            results[k] = run_chunk(chunks[k])
            done += 1
            write_outputs(a, results, conditions, methods)
            print(f"{done}/{len(chunks)} chunks, {time.time() - start:.0f} s", file=sys.stderr)
    rows = write_outputs(a, results, conditions, methods)
    print(f"{len(rows)} case values in {time.time() - start:.0f} s; wrote {a.output}/cases.csv, errors.csv, timing.csv")
    for cond in [c for c in ["i", "ii", "iii"] if c in conditions]:
        for method in methods:
            for g in ["HEADLINE", "ALL"]:
                sel = [r for r in rows if r[0] == cond and r[1] == method and (g == "ALL" or r[2] in HEADLINE)]
                if sel:
                    s = stats(sel)
                    print(f"({cond}) {method} {g}: mean {s[1]}, median {s[2]}, mean P!=Q {s[4]}, n {s[0]}")


if __name__ == "__main__":
    main()
