//! `bfg align` and `bfg align-batch` end to end, on the built-in figure and
//! star written to files under known rigid motions: the transform is
//! recovered (printed and in JSON), the outputs are written, a bad mesh fails
//! its pairs only, and the JSONL output does not depend on the thread count.

mod common;
use common::{bfg, scratch, write_off};

use std::path::{Path, PathBuf};
use std::process::Output;

use bfg_mesh::TriMesh;

/// A rigid motion `x -> R x + t`, as a row-major 4 × 4 matrix.
type Mat = [[f64; 4]; 4];

/// The rotation of the unit quaternion along `q`, then the translation `t`.
fn motion(q: [f64; 4], t: [f64; 3]) -> Mat {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
            t[0],
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
            t[1],
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
            t[2],
        ],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn apply(m: &Mat, p: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
}

fn mul(a: &Mat, b: &Mat) -> Mat {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The inverse of a rigid motion: `x -> Rᵀ (x − t)`.
fn inverse(m: &Mat) -> Mat {
    let mut r = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = m[j][i];
        }
        r[i][3] = -(0..3).map(|k| m[k][i] * m[k][3]).sum::<f64>();
    }
    r[3][3] = 1.0;
    r
}

fn moved(mesh: &TriMesh, m: &Mat) -> TriMesh {
    TriMesh::new(
        mesh.positions().iter().map(|&p| apply(m, p)).collect(),
        mesh.triangles().to_vec(),
    )
    .unwrap()
}

fn from_row_major(v: &[f64]) -> Mat {
    assert_eq!(v.len(), 16);
    std::array::from_fn(|i| std::array::from_fn(|j| v[4 * i + j]))
}

fn json_transform(v: &serde_json::Value) -> Mat {
    let t: Vec<f64> = v["transform"]
        .as_array()
        .expect("a transform")
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    from_row_major(&t)
}

/// Largest difference of `found` from `expected` in the rotation part, and
/// in the translation part divided by `diag`.
fn matrix_error(found: &Mat, expected: &Mat, diag: f64) -> f64 {
    let mut e: f64 = 0.0;
    for i in 0..4 {
        for j in 0..4 {
            let d = (found[i][j] - expected[i][j]).abs();
            e = e.max(if j == 3 { d / diag } else { d });
        }
    }
    e
}

/// The largest distance from a vertex of `a` to the nearest vertex of `b`,
/// divided by the bounding-box diagonal of `b` (brute force).
fn set_distance(a: &[[f64; 3]], b: &TriMesh) -> f64 {
    let d2 = |p: [f64; 3], q: [f64; 3]| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>();
    let worst = a
        .iter()
        .map(|&p| {
            b.positions()
                .iter()
                .map(|&q| d2(p, q))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    worst.sqrt() / b.bounding_box_diagonal()
}

/// The 4 × 4 matrix printed under `transform` on stdout.
fn printed_transform(stdout: &str) -> Mat {
    let mut lines = stdout.lines().skip_while(|l| !l.starts_with("transform"));
    lines.next().expect("a transform header");
    let v: Vec<f64> = lines
        .take(4)
        .flat_map(|l| l.split_whitespace().map(|x| x.parse::<f64>().unwrap()))
        .collect();
    from_row_major(&v)
}

/// The figure is symmetric under the half turn about z ((x, y) -> (−x, −y)),
/// so an alignment onto it is right up to that turn.
const HALF_TURN_Z: Mat = [
    [-1.0, 0.0, 0.0, 0.0],
    [0.0, -1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

const TOL: f64 = 1e-6;

struct Case {
    /// The source file: the target moved by `motion`.
    source: PathBuf,
    /// The target file.
    target: PathBuf,
    target_mesh: TriMesh,
    source_mesh: TriMesh,
    motion: Mat,
}

fn figure_case(dir: &Path) -> Case {
    let target_mesh = bfg_mesh::shapes::figure(3_000);
    let m = motion([0.8, 0.3, -0.4, 0.35], [2.0, -1.0, 3.5]);
    case(dir, "figure", target_mesh, m)
}

fn star_case(dir: &Path) -> Case {
    let target_mesh = bfg_mesh::shapes::star(5, 2_000);
    let m = motion([0.2, -0.7, 0.5, 0.1], [-4.0, 0.5, 1.0]);
    case(dir, "star", target_mesh, m)
}

fn case(dir: &Path, name: &str, target_mesh: TriMesh, m: Mat) -> Case {
    let source_mesh = moved(&target_mesh, &m);
    let source = dir.join(format!("{name}_moved.off"));
    let target = dir.join(format!("{name}.off"));
    write_off(&source, &source_mesh);
    write_off(&target, &target_mesh);
    Case {
        source,
        target,
        target_mesh,
        source_mesh,
        motion: m,
    }
}

/// Checks that `t` takes the case's source onto its target: every moved
/// source vertex lies on a target vertex; for the figure, `t` is the inverse
/// of the known motion up to the figure's half turn.
fn check_recovered(c: &Case, t: &Mat, figure: bool) {
    let diag = c.target_mesh.bounding_box_diagonal();
    let moved: Vec<[f64; 3]> = c
        .source_mesh
        .positions()
        .iter()
        .map(|&p| apply(t, p))
        .collect();
    let d = set_distance(&moved, &c.target_mesh);
    assert!(d <= TOL, "source lands {d} diagonals off the target");
    if figure {
        let want = inverse(&c.motion);
        let e = matrix_error(t, &want, diag).min(matrix_error(t, &mul(&HALF_TURN_Z, &want), diag));
        assert!(e <= TOL, "transform off the known motion by {e}");
    }
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn align_recovers_a_known_motion_and_writes_every_output() {
    let dir = scratch("align_figure");
    let c = figure_case(&dir);
    let (ply, json, png) = (
        dir.join("aligned.ply"),
        dir.join("out.json"),
        dir.join("overlay.png"),
    );
    let out = bfg()
        .arg("align")
        .args([&c.source, &c.target])
        .arg("-o")
        .arg(&ply)
        .arg("--json")
        .arg(&json)
        .arg("--png")
        .arg(&png)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    for key in [
        "path: ",
        "dRMS: ",
        "correspondences: ",
        "reflection repaired: ",
        "RMSE: ",
        "inlier fraction: ",
        "seconds: ",
    ] {
        assert!(text.contains(key), "{key:?} missing from\n{text}");
    }
    // The printed transform and the JSON one are the same numbers (up to
    // serde_json's float parser, which may be 1 ulp off).
    let printed = printed_transform(&text);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let t = json_transform(&v);
    assert!(
        matrix_error(&printed, &t, 1.0) < 1e-14,
        "{printed:?} vs {t:?}"
    );
    check_recovered(&c, &t, true);
    for key in [
        "correspondences",
        "drms",
        "inlier_fraction",
        "path",
        "reflection_repaired",
        "rmse",
        "scale",
        "seconds",
        "options",
        "features",
        "diagonal",
    ] {
        assert!(v.get(key).is_some(), "JSON key {key} missing: {v}");
    }
    assert_eq!(v["source"], c.source.display().to_string());
    assert_eq!(v["target"], c.target.display().to_string());
    assert!((v["scale"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    // Sorted keys: the file lists them in order.
    let raw = std::fs::read_to_string(&json).unwrap();
    let pos = |k: &str| raw.find(&format!("\n  \"{k}\"")).unwrap();
    assert!(pos("correspondences") < pos("drms") && pos("source") < pos("transform"));

    // The aligned PLY (float coordinates) is the source moved onto the target.
    let back = bfg_mesh::read_mesh(&ply, &Default::default()).unwrap();
    assert_eq!(back.triangles(), c.source_mesh.triangles());
    let diag = c.target_mesh.bounding_box_diagonal();
    for (p, q) in back.positions().iter().zip(c.source_mesh.positions()) {
        let want = apply(&t, *q);
        let d = (0..3).map(|k| (p[k] - want[k]).powi(2)).sum::<f64>().sqrt();
        assert!(d <= TOL * diag, "aligned vertex {d} off");
    }

    // The overlay is a valid PNG showing both colours.
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (960, 510));
    let px = &buf[..info.buffer_size()];
    let blue = px.chunks(3).filter(|p| p[2] > 150 && p[0] < 100).count();
    let orange = px.chunks(3).filter(|p| p[0] > 150 && p[2] < 100).count();
    assert!(
        blue > 1000 && orange > 1000,
        "{blue} blue, {orange} orange pixels"
    );
}

#[test]
fn align_star_writes_obj_and_no_timing_is_reproducible() {
    let dir = scratch("align_star");
    let c = star_case(&dir);
    let mut runs = Vec::new();
    for i in 0..2 {
        let (obj, json) = (
            dir.join(format!("a{i}.obj")),
            dir.join(format!("a{i}.json")),
        );
        let out = bfg()
            .arg("align")
            .args([&c.source, &c.target])
            .arg("-o")
            .arg(&obj)
            .arg("--json")
            .arg(&json)
            .arg("--no-timing")
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", stderr(&out));
        runs.push((
            out.stdout,
            std::fs::read(&obj).unwrap(),
            std::fs::read(&json).unwrap(),
        ));
    }
    assert!(runs[0] == runs[1], "two runs with --no-timing differ");
    let v: serde_json::Value = serde_json::from_slice(&runs[0].2).unwrap();
    assert_eq!(v["seconds"]["align"], 0.0);
    let t = json_transform(&v);
    check_recovered(&c, &t, false);
    // The OBJ holds exact coordinates: the source moved by the transform.
    // (serde_json's float parser may be 1 ulp off; the printed numbers
    // parse exactly.)
    let t = printed_transform(&String::from_utf8(runs[0].0.clone()).unwrap());
    let back = bfg_mesh::read_mesh(&dir.join("a0.obj"), &Default::default()).unwrap();
    let want: Vec<[f64; 3]> = c
        .source_mesh
        .positions()
        .iter()
        .map(|&p| apply(&t, p))
        .collect();
    assert_eq!(back.positions(), &want[..]);
}

#[test]
fn align_errors_name_the_file() {
    let dir = scratch("align_errors");
    let c = figure_case(&dir);
    let bad = dir.join("broken.off");
    std::fs::write(&bad, "OFF\n4 2 0\n0 0 0\n1 0 0\n").unwrap();
    let out = bfg()
        .arg("align")
        .arg(&c.source)
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(err.contains("broken.off") && err.contains("line"), "{err}");
    // An unknown output format is refused before any work (exit 2).
    let out = bfg()
        .arg("align")
        .args([&c.source, &c.target])
        .arg("-o")
        .arg(dir.join("x.xyz"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("x.xyz"));
}

/// The batch folder: figure and star cases, a broken mesh, and a PAIRS file
/// of relative paths (run with the folder as current directory).
fn batch_dir(name: &str) -> (PathBuf, Case, Case) {
    let dir = scratch(name);
    let f = figure_case(&dir);
    let s = star_case(&dir);
    std::fs::write(dir.join("broken.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n").unwrap();
    std::fs::write(
        dir.join("pairs.txt"),
        "# source target\n\
         figure_moved.off figure.off\n\
         \n\
         star_moved.off   ./star.off   # the star\n\
         broken.off figure.off\n\
         figure.off\tbroken.off\n\
         ./figure_moved.off figure.off\n",
    )
    .unwrap();
    (dir, f, s)
}

#[test]
fn align_batch_fails_only_the_pairs_of_a_bad_mesh() {
    let (dir, f, s) = batch_dir("align_batch");
    let out = bfg()
        .current_dir(&dir)
        .args(["align-batch", "--pairs", "pairs.txt", "--out", "t.jsonl"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    // The broken mesh is read once and reported once, with its line.
    assert_eq!(err.matches("broken.off").count(), 1, "{err}");
    assert!(
        err.contains("line") && err.contains("2 of 5 pairs failed"),
        "{err}"
    );
    let text = std::fs::read_to_string(dir.join("t.jsonl")).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 5);
    let names: Vec<(&str, &str)> = lines
        .iter()
        .map(|v| (v["source"].as_str().unwrap(), v["target"].as_str().unwrap()))
        .collect();
    assert_eq!(
        names,
        vec![
            ("figure_moved.off", "figure.off"),
            ("star_moved.off", "./star.off"),
            ("broken.off", "figure.off"),
            ("figure.off", "broken.off"),
            ("./figure_moved.off", "figure.off"),
        ]
    );
    for i in [2, 3] {
        let e = lines[i]["error"].as_str().unwrap();
        assert!(e.contains("broken.off") && e.contains("line"), "{e}");
        assert!(lines[i].get("transform").is_none());
    }
    for (i, c, figure) in [(0, &f, true), (1, &s, false), (4, &f, true)] {
        assert!(lines[i].get("error").is_none(), "{}", lines[i]);
        for key in [
            "path",
            "drms",
            "correspondences",
            "reflection_repaired",
            "rmse",
            "inlier_fraction",
        ] {
            assert!(lines[i].get(key).is_some(), "{key} missing: {}", lines[i]);
        }
        check_recovered(c, &json_transform(&lines[i]), figure);
    }
    // The same mesh spelled two ways is one mesh: the same alignment.
    assert_eq!(lines[0]["transform"], lines[4]["transform"]);
}

#[test]
fn align_batch_output_does_not_depend_on_the_thread_count() {
    let (dir, _, _) = batch_dir("align_batch_threads");
    let mut outs = Vec::new();
    for jobs in ["1", "2"] {
        let name = format!("t{jobs}.jsonl");
        let out = bfg()
            .current_dir(&dir)
            .args([
                "align-batch",
                "--no-timing",
                "-j",
                jobs,
                "--pairs",
                "pairs.txt",
                "--out",
                &name,
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        outs.push(std::fs::read(dir.join(&name)).unwrap());
    }
    assert!(outs[0] == outs[1], "-j 1 and -j 2 differ");
    assert!(String::from_utf8_lossy(&outs[0]).contains("\"align\":0.0"));
}

#[test]
fn align_batch_names_a_malformed_pairs_line() {
    let dir = scratch("align_batch_malformed");
    std::fs::write(dir.join("p.txt"), "a.off b.off\n\nonly_one.off\n").unwrap();
    let out = bfg()
        .current_dir(&dir)
        .args(["align-batch", "--pairs", "p.txt", "--out", "t.jsonl"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("p.txt:3:") && err.contains("only_one.off"),
        "{err}"
    );
}

#[test]
fn help_on_the_align_commands() {
    for cmd in ["align", "align-batch"] {
        let out = bfg().args([cmd, "--help"]).output().unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        for word in ["Usage:", "--refine", "--scale", "--method", "Defaults"] {
            assert!(text.contains(word), "{cmd}: {word} missing");
        }
    }
}
