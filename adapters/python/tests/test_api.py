"""The Python API on its own: arrays in and out, errors, determinism,
batches. Hand-checked facts of the built-in shapes, no CLI needed."""

import struct
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import bfg


@pytest.fixture(scope="module")
def star():
    return bfg.shape("star", size=3000, arms=5)


def test_mesh_round_trip_and_report(star):
    m = bfg.Mesh(star.vertices, star.faces)
    np.testing.assert_array_equal(m.vertices, star.vertices)
    np.testing.assert_array_equal(m.faces, star.faces)
    assert m.vertices.dtype == np.float64 and m.faces.dtype == np.int64
    # int32 faces and float32 vertices are converted (Open3D gives int32).
    m32 = bfg.Mesh(star.vertices.astype(np.float32), star.faces.astype(np.int32))
    assert (m32.n_vertices, m32.n_faces) == (star.n_vertices, star.n_faces)
    r = star.report()
    assert r["genus"] == 0 and r["components"] == 1 and r["closed_manifold"]
    assert r["vertices"] - r["edges"] + r["faces"] == 2  # Euler, sphere
    assert bfg.shape("double_torus", size=2000).report()["genus"] == 2


def test_star_has_five_tips_and_a_body(star):
    a = star.analyse(faces=True)
    assert a.n_segments == 6
    assert sorted(a.segment_kinds) == ["body"] + ["tip"] * 5
    labels = star.segment()
    assert labels.shape == (star.n_faces,) and labels.dtype == np.int64
    assert set(np.unique(labels)) == set(range(6))
    sk = star.skeleton()
    assert sk.kinds.count("cap") == 5 and sk.loops == 0
    assert sk.positions.shape == (sk.n_nodes, 3)
    assert sk.edges.shape == (sk.n_nodes - 1, 2)  # a tree
    assert sk.kind_codes.dtype == np.uint8
    assert len(sk.radii) == sk.n_nodes and sk.length > 0


def test_vertex_labels_and_face_majority(star):
    a = star.analyse(faces=False, snap=False)
    v = a.labels
    assert v.shape == (star.n_vertices,)
    f = a.face_labels
    # Unsnapped, each face takes a label held by at least two of its
    # corners, or the smallest.
    corners = v[star.faces]
    for face, lab in zip(corners[:500], f[:500]):
        vals, counts = np.unique(face, return_counts=True)
        assert lab == (vals[counts >= 2][0] if counts.max() >= 2 else vals.min())
    np.testing.assert_array_equal(f, star.segment(faces=True, snap=False))
    # By default the face labels are snapped (D95): the same vertex
    # segmentation, the same segments, boundaries moved.
    d = star.analyse(faces=False)
    np.testing.assert_array_equal(d.labels, v)
    np.testing.assert_array_equal(d.face_labels, star.segment(faces=True))
    assert set(d.face_labels) == set(f)
    assert (d.face_labels != f).any()


def test_deterministic_across_threads_and_jobs(star):
    fig = bfg.shape("figure", size=3000)
    serial = [m.segment() for m in (star, fig, star, fig)]
    with ThreadPoolExecutor(4) as ex:
        threaded = list(ex.map(lambda m: m.segment(), (star, fig, star, fig)))
    for a, b in zip(serial, threaded):
        np.testing.assert_array_equal(a, b)
    for jobs in (1, 2):
        many = bfg.analyse_many([star, fig], faces=True, jobs=jobs)
        for a, b in zip(many, serial[:2]):
            np.testing.assert_array_equal(a.labels, b)


def test_batch_keeps_going_past_a_bad_file(star, tmp_path):
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n")
    out = bfg.analyse_many([star, bad, str(bad)], errors="return")
    assert isinstance(out[0], bfg.Analysis)
    assert isinstance(out[1], bfg.MeshError) and out[1].line == 3
    with pytest.raises(bfg.MeshError, match="file ends after 1 of 3 vertices"):
        bfg.analyse_many([star, bad])


def test_align_recovers_a_rigid_motion(star):
    c, s = np.cos(0.7), np.sin(0.7)
    T = np.array([[c, -s, 0, 0.5], [s, c, 0, -1.0], [0, 0, 1, 2.0], [0, 0, 0, 1]])
    moved = bfg.Mesh(star.vertices @ T[:3, :3].T + T[:3, 3], star.faces)
    a = bfg.align(star, moved)
    assert a.transform.shape == (4, 4)
    np.testing.assert_allclose(a.transform, T, atol=1e-9)
    assert a.path == "features" and a.inlier_fraction == 1.0 and a.scale == pytest.approx(1.0)
    many = bfg.align_many([(star, moved), (moved, star)], jobs=2)
    np.testing.assert_array_equal(many[0].transform, a.transform)
    np.testing.assert_allclose(many[1].transform, np.linalg.inv(T), atol=1e-9)


def test_errors_are_python_exceptions(tmp_path, star):
    with pytest.raises(bfg.MeshError) as e:
        bfg.read_mesh(tmp_path / "missing.off")
    assert e.value.kind == "I/O error" and "missing.off" in str(e.value)
    with pytest.raises(bfg.MeshError, match="unsupported|extension"):
        bfg.read_mesh(tmp_path / "x.xyz")
    # A binary PLY cut short: the error carries the byte offset.
    ply = tmp_path / "cut.ply"
    header = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    ply.write_bytes(header + struct.pack("<6f", 0, 0, 0, 1, 0, 0))
    with pytest.raises(bfg.MeshError) as e:
        bfg.read_mesh(ply)
    assert e.value.offset is not None and e.value.line is None and str(e.value).startswith(str(ply))
    with pytest.raises(ValueError, match="shape"):
        bfg.Mesh(np.zeros((4, 2)), [[0, 1, 2]])
    with pytest.raises(TypeError, match="integers"):
        bfg.Mesh(np.zeros((3, 3)), [[0.0, 1.0, 2.0]])
    with pytest.raises(bfg.MeshError, match="non-finite"):
        bfg.Mesh([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    with pytest.raises(bfg.MeshError, match="corner index -1"):
        bfg.Mesh(np.zeros((3, 3)), [[0, 1, -1]])
    with pytest.raises(ValueError, match="expected one of"):
        star.segment(method="random")
    with pytest.raises(ValueError, match="faces=True"):
        star.segment(faces=False, dual="fan")
    with pytest.raises(TypeError, match="unexpected keyword"):
        star.segment(colour=True)
    with pytest.raises(bfg.AlignError, match="samples"):
        bfg.align(star, star, samples=0)
    with pytest.raises(bfg.AlignError, match="no faces"):
        bfg.align(bfg.Mesh(np.eye(3), np.zeros((0, 3), dtype=int)), star)
    assert issubclass(bfg.MeshError, bfg.BfgError)


def test_colours_match_the_cli_palette():
    c = bfg.segment_colors([0, 1, -1])
    assert c.dtype == np.uint8 and c.shape == (3, 3)
    assert c[0].tolist() == [230, 25, 75] and c[2].tolist() == [128, 128, 128]


def test_write_and_read_back(star, tmp_path):
    p = tmp_path / "s.obj"
    star.write(p)
    back = bfg.read_mesh(p)
    np.testing.assert_array_equal(back.vertices, star.vertices)
    np.testing.assert_array_equal(back.faces, star.faces)
    with pytest.raises(ValueError, match="expected .ply or .obj"):
        star.write(tmp_path / "s.stl")


def test_module_docstring_example():
    import doctest

    failed, attempted = doctest.testmod(bfg)
    assert attempted >= 3 and failed == 0


def test_help_shows_docstrings():
    assert "per face" in bfg.Mesh.segment.__doc__
    assert "MeshError" in bfg.read_mesh.__doc__
    assert "4×4" in bfg.Alignment.transform.__doc__


def test_type_stubs_match_the_module(tmp_path):
    """mypy's stubtest: every name, signature and class of the stub exists
    at run time with the same parameters, and nothing public is missing."""
    pytest.importorskip("mypy")
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "bfg"], capture_output=True,
                       text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
