"""The Python results against the CLI's files: the same labels, skeleton and
transform, on the built-in shapes and on Princeton benchmark meshes."""

import json

import numpy as np
import pytest

import bfg
from conftest import run

# Options as (Python keywords, CLI flags); each is checked on faces and vertices.
VARIANTS = [
    ({}, []),
    ({"literal": True}, ["--literal"]),
    ({"method": "topo", "seed": 3}, ["--method", "topo", "--seed", "3"]),
    ({"tips": "deepest", "smooth": 0}, ["--tips", "deepest", "--smooth", "0"]),
    ({"cap_rule": "sigma", "limb_share": 0.0}, ["--cap-rule", "sigma", "--limb-share", "0"]),
    ({"cap_rule": "persist:0.15", "snap": True}, ["--cap-rule", "persist:0.15", "--snap"]),
    ({"snap": False}, ["--no-snap"]),
    ({"bridge_ratio": 0.0}, ["--bridge-ratio", "0"]),
    ({"trimmed_elongation": float("inf")}, ["--trimmed-elongation", "inf"]),
    ({"limb_rest": float("inf")}, ["--limb-rest", "inf"]),
    ({"trimmed_split": False}, ["--no-trimmed-split"]),
    ({"trimmed_body": float("inf")}, ["--trimmed-body", "inf"]),
    ({"trimmed_body": 0.05}, ["--trimmed-body", "0.05"]),
    ({"literal": True, "snap": True}, ["--literal", "--snap"]),
    ({"levels": "geodesic:10"}, ["--levels", "geodesic:10"]),
]


def test_bad_cap_rule_and_limb_share_are_refused():
    mesh = bfg.shape("figure", size=2000)
    with pytest.raises(ValueError, match="geodesic:T"):
        mesh.analyse(cap_rule="geodesic")
    with pytest.raises(ValueError, match="limb_share"):
        mesh.analyse(literal=True, limb_share=0.2)
    with pytest.raises(ValueError, match="bridge_ratio"):
        mesh.analyse(absorb_junctions=True, bridge_ratio=0.3)
    with pytest.raises(ValueError, match="trimmed_elongation"):
        mesh.analyse(literal=True, trimmed_elongation=0.9)
    with pytest.raises(ValueError, match="limb_rest"):
        mesh.analyse(absorb_junctions=True, limb_rest=6.0)
    with pytest.raises(ValueError, match="trimmed_split"):
        mesh.analyse(literal=True, trimmed_split=False)
    with pytest.raises(ValueError, match="trimmed_body"):
        mesh.analyse(absorb_junctions=True, trimmed_body=0.2)
    with pytest.raises(ValueError, match="geodesic:K"):
        mesh.analyse(levels="geodesic:0")


def cli_segment(cli, path, out, faces, flags, dual=None):
    args = ["segment", path, "-o", out, "--no-timing", *flags]
    if faces:
        args.append("--faces")
    if dual:
        args += ["--dual", dual]
    code, _, err = run(cli, *args)
    assert code == 0, err
    stem = path.stem
    labels = np.loadtxt(out / f"{stem}.{'seg' if faces else 'labels'}", dtype=np.int64)
    summary = json.loads((out / f"{stem}.json").read_text())
    return labels, summary


def check_same(cli, path, tmp_path, kwargs, flags, faces, dual=None):
    mesh = bfg.read_mesh(path)
    kw = dict(kwargs, **({"dual": dual} if dual else {}))
    a = mesh.analyse(faces=faces, **kw)
    labels, summary = cli_segment(cli, path, tmp_path, faces, flags, dual)
    assert len(a.labels) == (mesh.n_faces if faces else mesh.n_vertices)
    np.testing.assert_array_equal(a.labels, labels)
    np.testing.assert_array_equal(mesh.segment(faces=faces, **kw), labels)
    assert a.n_segments == summary["segments"]
    ours = a.summary()
    for key, value in ours.items():
        assert summary[key] == value, key
    sk = a.skeleton
    assert (sk.n_nodes, len(sk.edges), sk.loops) == (
        summary["skeleton_nodes"],
        summary["skeleton_edges"],
        summary["skeleton_loops"],
    )
    report = mesh.report()
    for key in ("vertices", "faces", "components", "genus", "boundary_edges", "non_manifold_edges"):
        assert report[key] == summary[key], key


@pytest.mark.parametrize("name", ["star", "figure", "double_torus"])
@pytest.mark.parametrize("faces", [True, False])
@pytest.mark.parametrize("variant", range(len(VARIANTS)))
def test_builtin_shapes_match_cli(cli, tmp_path, name, faces, variant):
    # OBJ keeps the f64 positions exactly, so the CLI reads the same mesh.
    path = tmp_path / f"{name}.obj"
    bfg.shape(name, size=4000).write(path)
    out = tmp_path / "out"
    kwargs, flags = VARIANTS[variant]
    check_same(cli, path, out, kwargs, flags, faces)


PSB_IDS = [1, 24, 81, 121, 181, 241, 301, 381]


@pytest.mark.parametrize("mesh_id", PSB_IDS)
def test_psb_faces_match_cli(cli, psb, tmp_path, mesh_id):
    path = psb / "off" / f"{mesh_id}.off"
    check_same(cli, path, tmp_path, {}, [], True)
    check_same(cli, path, tmp_path / "v", {"method": "topo", "seed": 1}, ["--method", "topo", "--seed", "1"], False)


@pytest.mark.parametrize("dual", ["fan", "edge", "vertex"])
def test_psb_duals_match_cli(cli, psb, tmp_path, dual):
    check_same(cli, psb / "off" / "24.off", tmp_path, {}, [], True, dual=dual)


def test_psb_skeleton_matches_cli(cli, psb, tmp_path):
    path = psb / "off" / "1.off"
    out = tmp_path / "s.obj"
    code, _, err = run(cli, "skeleton", path, "-o", out)
    assert code == 0, err
    nodes = [l.split()[1:4] for l in out.read_text().splitlines() if l.startswith("v ")]
    edges = [l.split()[1:3] for l in out.read_text().splitlines() if l.startswith("l ")]
    sk = bfg.read_mesh(path).skeleton()
    np.testing.assert_allclose(sk.positions, np.array(nodes, dtype=float), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(sk.edges + 1, np.array(edges, dtype=np.int64))
    assert sk.kinds.count("cap") >= 2


def test_psb_align_matches_cli(cli, psb, tmp_path):
    src, tgt = psb / "off" / "2.off", psb / "off" / "3.off"
    out = tmp_path / "a.json"
    code, _, err = run(cli, "align", src, tgt, "--json", out, "--no-timing")
    assert code == 0, err
    expect = json.loads(out.read_text())
    a = bfg.align(src, tgt)
    np.testing.assert_allclose(a.transform.ravel(), expect["transform"], rtol=0, atol=1e-12)
    d = a.as_dict()
    for key in ("path", "correspondences", "reflection_repaired", "features", "skeleton"):
        assert d[key] == expect[key], key
    assert d["rmse"] == pytest.approx(expect["rmse"], abs=1e-12)
    # The same with meshes instead of paths, and with refine="none".
    b = bfg.align(bfg.read_mesh(src), bfg.read_mesh(tgt))
    np.testing.assert_array_equal(a.transform, b.transform)
    code, _, err = run(cli, "align", src, tgt, "--refine", "none", "--json", out, "--no-timing")
    assert code == 0, err
    c = bfg.align(src, tgt, refine="none")
    np.testing.assert_allclose(c.transform.ravel(), json.loads(out.read_text())["transform"], rtol=0, atol=1e-12)


def test_broken_file_error_matches_cli(cli, tmp_path):
    bad = tmp_path / "broken.off"
    bad.write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 zz\n")
    with pytest.raises(bfg.MeshError) as e:
        bfg.read_mesh(bad)
    code, _, err = run(cli, "info", bad)
    assert code == 1
    assert str(e.value) in err
    assert e.value.line == 5 and e.value.path == str(bad)
