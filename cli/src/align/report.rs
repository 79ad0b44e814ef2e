//! What `bfg align` prints and what it and `bfg align-batch` write as JSON:
//! the transform and the diagnostics of one alignment.

use std::fmt::Write as _;

use serde_json::{json, Map, Value};

use bfg_mesh::align::{AlignOptions, Alignment, Method, Refinement};

/// Seconds spent on one pair: reading and preparing its source and target
/// (`[source, target]`; in a batch, the one-time cost of each mesh, shared
/// by all its pairs) and aligning it. All 0 with `--no-timing`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Reading each mesh.
    pub read: [f64; 2],
    /// Preparing each mesh (BFG, skeleton, features, surface samples).
    pub prepare: [f64; 2],
    /// Correspondence, fit and refinement of the pair.
    pub align: f64,
}

/// What the diagnostics say about each prepared mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshFacts {
    /// Feature points (caps and junctions).
    pub features: usize,
    /// Bounding-box diagonal.
    pub diagonal: f64,
    /// The shape of its skeleton: branched, path, cycle or single.
    pub skeleton: &'static str,
}

/// The CLI name of a refinement (`--refine`).
pub fn refine_name(r: Refinement) -> &'static str {
    match r {
        Refinement::None => "none",
        Refinement::PointToPoint => "point",
        Refinement::PointToPlane => "plane",
    }
}

/// The options of a run as JSON.
pub fn options_json(o: &AlignOptions) -> Value {
    json!({
        "method": o.method.name(),
        "seed": match o.method { Method::Topo(s) => Some(s), Method::Auto => None },
        "refine": refine_name(o.refine),
        "scale": o.scale,
        "hypotheses": o.hypotheses,
        "samples": o.samples,
    })
}

/// The transform and diagnostics of one alignment: `transform` (16
/// numbers, row-major, source → target), `path`, `drms`, `correspondences`
/// (`[source feature, target feature]` pairs), `reflection_repaired`,
/// `rmse`, `inlier_fraction`, `score` (`null` when not measured), `scale`,
/// `features`, `diagonal` and `skeleton` (each `{source, target}`) and
/// `seconds`.
pub fn alignment_json(a: &Alignment, facts: [MeshFacts; 2], t: &Timings) -> Map<String, Value> {
    let m = a.transform.row_major();
    let v = json!({
        "transform": m,
        "path": a.path.name(),
        "drms": a.drms,
        "correspondences": a.correspondences.iter().map(|&(s, t)| [s, t]).collect::<Vec<_>>(),
        "reflection_repaired": a.reflection_repaired,
        "rmse": a.rmse,
        "inlier_fraction": a.inlier_fraction,
        "score": a.score,
        "scale": a.transform.scale(),
        "features": { "source": facts[0].features, "target": facts[1].features },
        "diagonal": { "source": facts[0].diagonal, "target": facts[1].diagonal },
        "skeleton": { "source": facts[0].skeleton, "target": facts[1].skeleton },
        "seconds": {
            "read_source": t.read[0],
            "read_target": t.read[1],
            "prepare_source": t.prepare[0],
            "prepare_target": t.prepare[1],
            "align": t.align,
        },
    });
    match v {
        Value::Object(o) => o,
        _ => unreachable!("json! of an object"),
    }
}

/// `v` with the keys of every object in sorted order, whatever map type
/// serde_json was built with (its `preserve_order` feature keeps insertion
/// order), so the JSON is the same bytes for the same values.
pub fn sorted(v: Value) -> Value {
    match v {
        Value::Object(o) => {
            let mut entries: Vec<(String, Value)> = o.into_iter().collect();
            entries.sort_by(|a, b| a.0.cmp(&b.0));
            Value::Object(entries.into_iter().map(|(k, v)| (k, sorted(v))).collect())
        }
        Value::Array(a) => Value::Array(a.into_iter().map(sorted).collect()),
        other => other,
    }
}

/// `v` as indented JSON (two spaces a level, one member a line, a newline
/// at the end) but with arrays of numbers (and of arrays of numbers) on one
/// line, so a transform reads as 16 numbers rather than 16 lines. Keys in
/// the order of `v` (see [`sorted`]).
pub fn pretty(v: &Value) -> String {
    fn flat(v: &Value) -> bool {
        match v {
            Value::Array(a) => a.iter().all(|x| !x.is_object() && flat(x)),
            Value::Object(_) => false,
            _ => true,
        }
    }
    fn go(v: &Value, depth: usize, out: &mut String) {
        match v {
            Value::Object(o) if !o.is_empty() => {
                out.push_str("{\n");
                for (i, (k, x)) in o.iter().enumerate() {
                    out.push_str(&"  ".repeat(depth + 1));
                    out.push_str(&Value::String(k.clone()).to_string());
                    out.push_str(": ");
                    go(x, depth + 1, out);
                    out.push_str(if i + 1 < o.len() { ",\n" } else { "\n" });
                }
                out.push_str(&"  ".repeat(depth));
                out.push('}');
            }
            Value::Array(a) if !a.is_empty() && !flat(v) => {
                out.push_str("[\n");
                for (i, x) in a.iter().enumerate() {
                    out.push_str(&"  ".repeat(depth + 1));
                    go(x, depth + 1, out);
                    out.push_str(if i + 1 < a.len() { ",\n" } else { "\n" });
                }
                out.push_str(&"  ".repeat(depth));
                out.push(']');
            }
            _ => out.push_str(&inline(v)),
        }
    }
    fn inline(v: &Value) -> String {
        match v {
            Value::Array(a) => {
                let items: Vec<String> = a.iter().map(inline).collect();
                format!("[{}]", items.join(", "))
            }
            _ => v.to_string(),
        }
    }
    let mut out = String::new();
    go(v, 0, &mut out);
    out.push('\n');
    out
}

/// A number as JSON writes it: the shortest text that reads back as the
/// same `f64` (`null` when not finite).
pub fn num(x: f64) -> String {
    Value::from(x).to_string()
}

/// The transform and diagnostics as `bfg align` prints them.
pub fn alignment_text(a: &Alignment, facts: [MeshFacts; 2], t: &Timings) -> String {
    let m = a.transform.row_major();
    let cells: Vec<String> = m.iter().map(|&x| num(x)).collect();
    let width = cells.iter().map(String::len).max().unwrap_or(1);
    let mut s = String::from("transform (source -> target, row-major):\n");
    for row in cells.chunks(4) {
        let row: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        let _ = writeln!(s, "  {}", row.join("  "));
    }
    let opt = |x: Option<f64>| x.map_or_else(|| "-".to_string(), num);
    let _ = writeln!(
        s,
        "path: {} (skeletons: source {}, target {})",
        a.path.name(),
        facts[0].skeleton,
        facts[1].skeleton
    );
    let _ = writeln!(s, "dRMS: {}", opt(a.drms));
    let pairs: Vec<String> = a
        .correspondences
        .iter()
        .map(|&(s, t)| format!("{s}->{t}"))
        .collect();
    let _ = writeln!(
        s,
        "correspondences: {} of {} source and {} target features{}{}",
        pairs.len(),
        facts[0].features,
        facts[1].features,
        if pairs.is_empty() { "" } else { ": " },
        pairs.join(" ")
    );
    let yes = |b: bool| if b { "yes" } else { "no" };
    let _ = writeln!(s, "reflection repaired: {}", yes(a.reflection_repaired));
    let rel = match a.rmse {
        Some(r) if facts[1].diagonal > 0.0 => format!(
            " ({:.3}% of the target's bounding-box diagonal)",
            100.0 * r / facts[1].diagonal
        ),
        _ => String::new(),
    };
    let _ = writeln!(s, "RMSE: {}{rel}", opt(a.rmse));
    let _ = writeln!(s, "inlier fraction: {}", opt(a.inlier_fraction));
    let _ = writeln!(
        s,
        "score (trimmed mean surface distance / target diagonal): {}",
        opt(a.score)
    );
    let _ = writeln!(s, "scale: {}", num(a.transform.scale()));
    let _ = writeln!(
        s,
        "seconds: read {:.3} + {:.3}, prepare {:.3} + {:.3} (source + target), align {:.4}",
        t.read[0], t.read[1], t.prepare[0], t.prepare[1], t.align
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorted_keys_and_exact_numbers() {
        let v = sorted(json!({"b": 1, "a": {"d": [ {"z": 0, "y": 1} ], "c": 0.1}}));
        assert_eq!(
            serde_json::to_string(&v).unwrap(),
            r#"{"a":{"c":0.1,"d":[{"y":1,"z":0}]},"b":1}"#
        );
        for x in [0.1, -1e-300, 1.0 / 3.0, 12345.678] {
            assert_eq!(num(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(num(f64::NAN), "null");
    }

    #[test]
    fn pretty_keeps_number_arrays_on_one_line() {
        let v = json!({"a": [1.5, -2.0], "b": [[0, 1], [2, 3]], "c": {"d": null, "e": []},
                       "f": [{"g": 1}], "h": {}});
        assert_eq!(
            pretty(&v),
            "{\n  \"a\": [1.5, -2.0],\n  \"b\": [[0, 1], [2, 3]],\n  \"c\": {\n    \"d\": null,\n    \
             \"e\": []\n  },\n  \"f\": [\n    {\n      \"g\": 1\n    }\n  ],\n  \"h\": {}\n}\n"
        );
        let back: Value = serde_json::from_str(&pretty(&v)).unwrap();
        assert_eq!(back, v);
    }
}
