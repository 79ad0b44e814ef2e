//! Hostile input: for each case, the exact outcome — the error's kind,
//! location and message, or, where the input is a legal mesh, that it is
//! accepted and what the report and the analysis say about it.
//! docs/robustness.md#hostile-input lists the same cases in a table.
//! (Headers claiming 10^12 elements: tests/huge_headers.rs, which counts
//! allocations and so needs a test binary of its own.)

use bfg_mesh::analyse::{analyse, AnalyseOptions};
use bfg_mesh::read::{read_obj, read_off, read_ply, read_stl};
use bfg_mesh::{report, Location, MeshError, MeshErrorKind as Kind, TriMesh};

type Reader = fn(&[u8]) -> Result<TriMesh, MeshError>;

fn off(b: &[u8]) -> Result<TriMesh, MeshError> {
    read_off(b)
}
fn obj(b: &[u8]) -> Result<TriMesh, MeshError> {
    read_obj(b)
}
fn ply(b: &[u8]) -> Result<TriMesh, MeshError> {
    read_ply(b)
}
fn stl(b: &[u8]) -> Result<TriMesh, MeshError> {
    read_stl(b)
}

/// The error of `r` on `input`, as (kind, location, message).
#[track_caller]
fn refused(r: Reader, input: impl AsRef<[u8]>) -> (Kind, Option<Location>, String) {
    match r(input.as_ref()) {
        Ok(m) => panic!(
            "accepted: {} vertices, {} faces",
            m.vertex_count(),
            m.face_count()
        ),
        Err(e) => (e.kind(), e.location(), e.message().to_string()),
    }
}

fn line(n: usize) -> Option<Location> {
    Some(Location::Line(n))
}
fn byte(n: u64) -> Option<Location> {
    Some(Location::Byte(n))
}

const PLY_HEAD: &str = "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n";

fn ply_header(fmt: &str, nv: u64, nf: u64) -> Vec<u8> {
    PLY_HEAD
        .replace("{fmt}", fmt)
        .replace("{nv}", &nv.to_string())
        .replace("{nf}", &nf.to_string())
        .into_bytes()
}

/// A binary PLY of a tetrahedron (`big`: big-endian bytes), header saying
/// `fmt`.
fn ply_tet(fmt: &str, big: bool) -> Vec<u8> {
    let mut b = ply_header(fmt, 4, 4);
    for p in TET_V {
        for c in p {
            let c = c as f32;
            b.extend(if big {
                c.to_be_bytes()
            } else {
                c.to_le_bytes()
            });
        }
    }
    for t in TET_F {
        b.push(3);
        for i in t {
            let i = i as i32;
            b.extend(if big {
                i.to_be_bytes()
            } else {
                i.to_le_bytes()
            });
        }
    }
    b
}

const TET_V: [[f64; 3]; 4] = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
const TET_F: [[u32; 3]; 4] = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];

/// A binary STL of `tris` with `count` in its header.
fn stl_binary(tris: &[[[f32; 3]; 3]], count: u32) -> Vec<u8> {
    let mut b = vec![b' '; 80];
    b.extend(count.to_le_bytes());
    for t in tris {
        b.extend([0u8; 12]);
        for c in t.iter().flatten() {
            b.extend(c.to_le_bytes());
        }
        b.extend([0, 0]);
    }
    b
}

fn stl_tet() -> Vec<[[f32; 3]; 3]> {
    TET_F
        .iter()
        .map(|t| t.map(|i| TET_V[i as usize].map(|c| c as f32)))
        .collect()
}

fn off_text(v: &[[f64; 3]], f: &[Vec<u32>]) -> String {
    let mut s = format!("OFF\n{} {} 0\n", v.len(), f.len());
    for p in v {
        s += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    for x in f {
        s += &format!("{}", x.len());
        for i in x {
            s += &format!(" {i}");
        }
        s += "\n";
    }
    s
}

#[test]
fn empty_files() {
    assert_eq!(
        refused(off, ""),
        (
            Kind::Empty,
            line(0),
            "empty file: expected an OFF header ('OFF', 'COFF', 'NOFF', …)".into()
        )
    );
    // Blank lines and comments only: as empty.
    assert_eq!(refused(off, "\n  \n# nothing\n").0, Kind::Empty);
    assert_eq!(
        refused(obj, ""),
        (
            Kind::Empty,
            line(0),
            "no vertices: expected 'v x y z' lines in an OBJ file".into()
        )
    );
    assert_eq!(refused(ply, "").0, Kind::InvalidHeader);
    assert_eq!(
        refused(stl, ""),
        (
            Kind::Empty,
            None,
            "empty file: expected an ASCII ('solid …') or binary STL".into()
        )
    );
}

#[test]
fn headers_only() {
    assert_eq!(
        refused(off, "OFF\n"),
        (
            Kind::UnexpectedEof,
            line(1),
            "file ends in the header: expected the counts 'V F E'".into()
        )
    );
    assert_eq!(
        refused(off, "OFF\n3 1 0\n"),
        (
            Kind::UnexpectedEof,
            line(2),
            "file ends after 0 of 3 vertices".into()
        )
    );
    // OFF with zero counts is a legal, empty mesh.
    let m = read_off(&b"OFF\n0 0 0\n"[..]).unwrap();
    assert_eq!((m.vertex_count(), m.face_count()), (0, 0));
    // OBJ with only comments and other statements has no vertex.
    assert_eq!(refused(obj, "# x\nmtllib a.mtl\no thing\n").0, Kind::Empty);
    assert_eq!(
        refused(ply, ply_header("ascii", 3, 1)),
        (
            Kind::UnexpectedEof,
            line(9),
            "file ends after 0 of 3 vertices".into()
        )
    );
    let h = ply_header("binary_little_endian", 3, 1);
    let at = h.len() as u64;
    assert_eq!(
        refused(ply, &h),
        (
            Kind::UnexpectedEof,
            byte(at),
            "file ends after 0 of 3 vertices".into()
        )
    );
    // The PLY header without end_header.
    assert_eq!(
        refused(ply, "ply\nformat ascii 1.0\nelement vertex 3\n").0,
        Kind::InvalidHeader
    );
    // "solid x" and nothing else: ASCII STL with no facets; an STL header
    // of 84 bytes with count 0 is a legal empty binary STL.
    let m = read_stl(&b"solid x\nendsolid x\n"[..]).unwrap();
    assert_eq!(m.face_count(), 0);
    let m = read_stl(&stl_binary(&[], 0)[..]).unwrap();
    assert_eq!((m.vertex_count(), m.face_count()), (0, 0));
    assert_eq!(
        refused(stl, vec![b' '; 50]),
        (
            Kind::UnexpectedEof,
            byte(50),
            "file ends after 50 of the 84 bytes of a binary STL header".into()
        )
    );
}

#[test]
fn truncated_binary_bodies() {
    let full = ply_tet("binary_little_endian", false);
    let head = ply_header("binary_little_endian", 4, 4).len();
    // Cut inside the third vertex, inside the second face, in the last index.
    let cut = head + 2 * 12 + 5;
    assert_eq!(
        refused(ply, &full[..cut]),
        (
            Kind::UnexpectedEof,
            byte(cut as u64),
            "file ends after 2 of 4 vertices".into()
        )
    );
    let cut = head + 4 * 12 + 13 + 3;
    assert_eq!(
        refused(ply, &full[..cut]),
        (
            Kind::UnexpectedEof,
            byte(cut as u64),
            "file ends after 1 of 4 faces".into()
        )
    );
    assert_eq!(refused(ply, &full[..full.len() - 1]).0, Kind::UnexpectedEof);
    let s = stl_binary(&stl_tet(), 4);
    let cut = s.len() - 7;
    assert_eq!(
        refused(stl, &s[..cut]),
        (
            Kind::UnexpectedEof,
            byte(cut as u64),
            "file ends after 3 of 4 faces".into()
        )
    );
}

#[test]
fn wrong_endianness_flags() {
    // Little-endian bytes under a big-endian header: 1.0f32 LE read BE is a
    // subnormal (finite), and index 2 reads as 33554432 — out of range, at
    // the first byte of that face's record (binary PLY errors name the
    // record's first byte).
    let lie = ply_tet("binary_big_endian", false);
    let head = ply_header("binary_big_endian", 4, 4).len() as u64;
    let (kind, loc, msg) = refused(ply, &lie);
    assert_eq!(kind, Kind::IndexOutOfRange);
    assert_eq!(loc, byte(head + 48));
    assert_eq!(
        msg,
        "face 0: vertex index 33554432 is out of range (expected 0..4)"
    );
    // The truth read the right way round gives the tetrahedron both ways.
    for big in [false, true] {
        let fmt = if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let m = read_ply(&ply_tet(fmt, big)[..]).unwrap();
        assert_eq!(m.positions(), TET_V);
        assert_eq!(m.triangles(), TET_F);
    }
    // An encoding that does not exist.
    assert_eq!(
        refused(ply, ply_tet("binary_middle_endian", false)).0,
        Kind::InvalidHeader
    );
}

#[test]
fn counts_that_disagree_with_the_data() {
    // Fewer vertices than announced: the faces are read as vertices first.
    let t = off_text(&TET_V, &TET_F.map(|f| f.to_vec()));
    let fewer = t.replacen("4 4 0", "5 4 0", 1);
    let (kind, loc, _) = refused(off, &fewer);
    assert_eq!((kind, loc), (Kind::UnexpectedEof, line(10)));
    // More faces than announced: the extra lines are ignored (documented).
    let more = t.replacen("4 4 0", "4 2 0", 1);
    assert_eq!(read_off(more.as_bytes()).unwrap().face_count(), 2);
    // A face announcing more corners than it has.
    let short = t.replacen("3 0 2 1", "4 0 2 1", 1);
    assert_eq!(
        refused(off, &short),
        (
            Kind::CountMismatch,
            line(7),
            "face 0: expected 4 vertex indices, found 3".into()
        )
    );
    // A vertex with two coordinates.
    assert_eq!(
        refused(off, "OFF\n1 0 0\n1 2\n"),
        (
            Kind::CountMismatch,
            line(3),
            "vertex 0: expected 3 coordinates, found 2".into()
        )
    );
    // Binary STL whose count says fewer faces than the body holds: the
    // count wins, the rest is ignored (a file larger than 84 + 50n).
    let s = stl_binary(&stl_tet(), 3);
    assert_eq!(read_stl(&s[..]).unwrap().face_count(), 3);
    // PLY with data after the last element: ignored.
    let mut p = ply_tet("binary_little_endian", false);
    p.extend([1, 2, 3]);
    assert_eq!(read_ply(&p[..]).unwrap().face_count(), 4);
}

#[test]
fn nan_and_infinite_coordinates() {
    for (tok, shown) in [
        ("nan", "nan"),
        ("inf", "inf"),
        ("-Infinity", "-Infinity"),
        ("1e400", "1e400"),
    ] {
        let t = format!("OFF\n3 1 0\n0 0 0\n1 {tok} 0\n0 1 0\n3 0 1 2\n");
        assert_eq!(
            refused(off, &t),
            (
                Kind::NonFiniteCoordinate,
                line(4),
                format!("vertex 1: coordinate '{shown}' is not finite (expected a finite number)")
            )
        );
        let t = format!("v 0 0 0\nv 1 0 {tok}\nv 0 1 0\nf 1 2 3\n");
        let (kind, loc, _) = refused(obj, &t);
        assert_eq!((kind, loc), (Kind::NonFiniteCoordinate, line(2)));
    }
    let mut p = ply_header("binary_little_endian", 1, 0);
    let at = p.len() as u64;
    p.extend(0f32.to_le_bytes());
    p.extend(f32::NAN.to_le_bytes());
    p.extend(0f32.to_le_bytes());
    let (kind, loc, _) = refused(ply, &p);
    assert_eq!((kind, loc), (Kind::NonFiniteCoordinate, byte(at)));
    let mut t = stl_tet();
    t[1][2][0] = f32::INFINITY;
    let (kind, loc, msg) = refused(stl, stl_binary(&t, 4));
    assert_eq!(
        (kind, loc),
        (Kind::NonFiniteCoordinate, byte(84 + 50 + 12 + 24))
    );
    assert_eq!(
        msg,
        "face 1, corner 2: coordinate x = inf is not finite (expected a finite number)"
    );
}

#[test]
fn indices_out_of_range_or_negative() {
    let base = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
    for (idx, shown) in [
        ("3", "3"),
        ("-1", "-1"),
        ("99999999999999999999999", "99999999999999999999999"),
    ] {
        let (kind, loc, msg) = refused(off, format!("{base}3 0 1 {idx}\n"));
        if idx.len() > 19 {
            assert_eq!((kind, loc), (Kind::InvalidNumber, line(6)), "{msg}");
        } else {
            assert_eq!(
                (kind, loc, msg),
                (
                    Kind::IndexOutOfRange,
                    line(6),
                    format!("face 0: vertex index {shown} is out of range (expected 0..3)")
                )
            );
        }
    }
    let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for f in ["f 1 2 4", "f 0 1 2", "f 1 2 -4"] {
        let (kind, loc, msg) = refused(obj, format!("{v}{f}\n"));
        assert_eq!((kind, loc), (Kind::IndexOutOfRange, line(4)), "{f}: {msg}");
    }
    let mut p = ply_header("binary_little_endian", 3, 1);
    for c in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        p.extend(c.to_le_bytes());
    }
    let at = p.len() as u64;
    p.push(3);
    for i in [0i32, -1, 2] {
        p.extend(i.to_le_bytes());
    }
    assert_eq!(
        refused(ply, &p),
        (
            Kind::IndexOutOfRange,
            byte(at),
            "face 0: vertex index -1 is out of range (expected 0..3)".into()
        )
    );
}

/// Legal meshes with odd topology: accepted, and the report says what they
/// are; the analysis runs on each and labels every vertex.
#[test]
fn odd_topology_is_accepted_and_reported() {
    // Repeated vertices in a face: kept as a degenerate triangle.
    let m = read_off(&b"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 0 1\n"[..]).unwrap();
    let r = report(&m);
    assert_eq!(
        (r.faces, r.degenerate_faces, r.repeated_index_faces),
        (2, 1, 1)
    );
    // A non-manifold edge: three triangles on edge 0–1.
    let m = read_off(
        off_text(
            &[
                [0., 0., 0.],
                [1., 0., 0.],
                [0., 1., 0.],
                [0., -1., 0.],
                [0., 0., 1.],
            ],
            &[vec![0, 1, 2], vec![1, 0, 3], vec![0, 1, 4]],
        )
        .as_bytes(),
    )
    .unwrap();
    let r = report(&m);
    assert_eq!(
        (r.non_manifold_edges, r.boundary_edges, r.genus.clone()),
        (1, 6, vec![None])
    );
    // A non-manifold vertex: two triangles touching at vertex 0 (a bow tie).
    let m = read_off(
        off_text(
            &[
                [0., 0., 0.],
                [1., 0., 0.],
                [1., 1., 0.],
                [-1., 0., 0.],
                [-1., -1., 0.],
            ],
            &[vec![0, 1, 2], vec![0, 3, 4]],
        )
        .as_bytes(),
    )
    .unwrap();
    let r = report(&m);
    assert_eq!(
        (r.non_manifold_vertices, r.non_manifold_edges, r.components),
        (1, 0, 1)
    );
    // Boundaries: one open quad.
    let m = read_off(&b"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"[..]).unwrap();
    assert_eq!(report(&m).boundary_edges, 4);
    // Isolated and duplicate vertices.
    let m = read_off(&b"OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n0 1 0\n7 7 7\n3 0 1 2\n"[..]).unwrap();
    let r = report(&m);
    assert_eq!((r.isolated_vertices, r.duplicate_positions), (2, 1));
    // Every vertex is labelled, the isolated ones too (a lone front each).
    let a = analyse(&m, &AnalyseOptions::default());
    assert!(a.segmentation.labels.iter().all(|&l| l != bfg::NONE));
    assert_eq!(a.analysis.bfg.kind_counts()[0], 2);
}

#[test]
fn thousands_of_tiny_components() {
    // 5000 disjoint triangles.
    let n = 5000;
    let v: Vec<[f64; 3]> = (0..n)
        .flat_map(|k| {
            let x = k as f64 * 3.0;
            [[x, 0., 0.], [x + 1., 0., 0.], [x, 1., 0.]]
        })
        .collect();
    let f: Vec<Vec<u32>> = (0..n as u32)
        .map(|k| vec![3 * k, 3 * k + 1, 3 * k + 2])
        .collect();
    let m = read_off(off_text(&v, &f).as_bytes()).unwrap();
    let r = report(&m);
    assert_eq!((r.components, r.boundary_edges), (n, 3 * n));
    let a = analyse(&m, &AnalyseOptions::default());
    // One BFG component per mesh component; each triangle is one segment.
    assert_eq!(a.analysis.components.len(), n);
    assert_eq!(a.analysis.bfg.component_count(), n);
    assert_eq!(a.segmentation.segment_count(), n);
    assert_eq!(a.skeleton.component_count(), n);
}

#[test]
fn one_triangle() {
    let m = read_off(&b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"[..]).unwrap();
    // The literal segmentation keeps the triangle whole; the default refined
    // one (front-size windows, decision D34) cuts the seed vertex's cap from
    // the opposite edge: on a 3-vertex mesh its windows are under one front.
    let literal = AnalyseOptions {
        segment: bfg::SegmentMethod::Literal,
        ..AnalyseOptions::default()
    };
    let a = analyse(&m, &literal);
    assert_eq!(a.segmentation.labels, vec![0, 0, 0]);
    assert_eq!(a.segmentation.segment_count(), 1);
    // With the default's geodesic seeds (D62) vertex 0 is the primer seed,
    // 1 and 2 tie at distance 1 and touch, so 1 (the smaller id) is the one
    // maximum and the only final seed: the cut separates 1's cap from the
    // front {0, 2}.
    let a = analyse(&m, &AnalyseOptions::default());
    assert_eq!(a.analysis.final_seeds, vec![1]);
    assert_eq!(a.segmentation.labels, vec![0, 1, 0]);
    assert_eq!(a.segmentation.segment_count(), 2);
    // SPEC §4's seeds: the cap {1, 2} of the primer from 0.
    let spec = AnalyseOptions {
        seeding: bfg::SeedOptions::default(),
        ..AnalyseOptions::default()
    };
    let a = analyse(&m, &spec);
    assert_eq!(a.segmentation.labels, vec![0, 1, 1]);
    let r = report(&m);
    assert_eq!(
        (r.components, r.boundary_edges, r.genus.clone()),
        (1, 3, vec![None])
    );
}

#[test]
fn empty_and_one_vertex_meshes() {
    // No vertices at all: an empty analysis, no panic.
    let m = read_off(&b"OFF\n0 0 0\n"[..]).unwrap();
    let a = analyse(&m, &AnalyseOptions::default());
    assert_eq!(
        (
            a.analysis.bfg.front_count(),
            a.segmentation.segment_count(),
            a.skeleton.node_count()
        ),
        (0, 0, 0)
    );
    // One vertex, no face: one lone front, one body segment.
    let m = read_off(&b"OFF\n1 0 0\n0 0 0\n"[..]).unwrap();
    let a = analyse(&m, &AnalyseOptions::default());
    assert_eq!(a.analysis.bfg.kind_counts(), [1, 0, 0, 0]);
    assert_eq!(a.segmentation.labels, vec![0]);
    assert_eq!(a.segmentation.kinds, vec![bfg::PartKind::Body]);
    assert_eq!(report(&m).isolated_vertices, 1);
}

/// Found by the fuzz targets `off` and `ply_binary`: coordinates beyond
/// ~1e154 are finite but their squared differences overflow, so skeleton
/// radii become +inf. Documented (docs/robustness.md#numerical-range):
/// the analysis runs and labels every vertex; radii are +inf, not NaN.
#[test]
fn regression_huge_finite_coordinates_overflow_to_infinity_not_nan() {
    let big = "2".repeat(198);
    let t = format!("OFF\n4 2 0\n0 0 0\n1 0 0\n{big}0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n");
    let m = read_off(t.as_bytes()).unwrap();
    assert!(m.positions()[2][0] > 1e198);
    // The default (geodesic seeds, D62: its infinite edge lengths leave
    // the far vertex the farthest) runs and gives no NaN either.
    let a = analyse(&m, &AnalyseOptions::default());
    assert!(a.segmentation.labels.iter().all(|&l| l != bfg::NONE));
    assert!(a.skeleton.radii().iter().all(|r| !r.is_nan()));
    // SPEC §4's seeds put a skeleton node where the radius overflows.
    let spec = AnalyseOptions {
        seeding: bfg::SeedOptions::default(),
        ..AnalyseOptions::default()
    };
    let a = analyse(&m, &spec);
    assert!(a.segmentation.labels.iter().all(|&l| l != bfg::NONE));
    let radii = a.skeleton.radii();
    assert!(radii.iter().all(|r| !r.is_nan()), "{radii:?}");
    assert!(radii.iter().any(|r| r.is_infinite()), "{radii:?}");
}
