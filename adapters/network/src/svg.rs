//! An SVG picture of a summary graph (docs/networks.md#picture): node area
//! proportional to its vertex count, edge width growing with the number of
//! original edges, colour by kind.

use std::fmt::Write as _;

use crate::summary::Quotient;

/// Nodes above which the force layout gives way to the level layout.
const FORCE_MAX: usize = 1500;

/// Draws `q` as an SVG of `width` × `width` pixels. Up to 1500 nodes are
/// placed by a deterministic force layout (Fruchterman–Reingold, 80
/// iterations, started from the level layout); more by BFS level (x) and
/// order within the level (y). Node radii are scaled so that the largest
/// node has radius `width / 12` and areas stay proportional to vertex
/// counts; `title` is written at the top. Deterministic bytes.
///
/// Cost: O(k² · 80) for the force layout of `k` nodes, O(k + edges) else.
///
/// ```
/// let g = bfg::Csr::from_edges(5, [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]).unwrap();
/// let s = bfg_network::summarise(&g, &Default::default());
/// let svg = bfg_network::summary_svg(&s.fronts, 400.0, "a 5-cycle");
/// assert!(svg.starts_with("<svg") && svg.contains("<circle"));
/// ```
pub fn summary_svg(q: &Quotient, width: f64, title: &str) -> String {
    let k = q.node_count();
    let mut pos = level_layout(q);
    if k <= FORCE_MAX && k > 1 {
        force(q, &mut pos);
    }
    // Fit into the frame.
    let margin = width * 0.1;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &pos {
        for d in 0..2 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    let span = (0..2)
        .map(|d| (hi[d] - lo[d]).max(1e-9))
        .fold(0.0f64, f64::max);
    let scale = (width - 2.0 * margin) / span;
    let xy = |p: [f64; 2]| {
        [
            margin + (p[0] - lo[0]) * scale,
            margin + 20.0 + (p[1] - lo[1]) * scale,
        ]
    };
    let max_size = q.sizes.iter().copied().max().unwrap_or(1).max(1) as f64;
    let r_max = width / 12.0;
    let radius = |s: u64| (r_max * (s as f64 / max_size).sqrt()).max(1.0);
    let max_w = q.edges.iter().map(|e| e.2).max().unwrap_or(1) as f64;
    let mut out = String::new();
    let h = width + 40.0;
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {width:.0} {h:.0}\">"
    );
    let _ = writeln!(out, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(
        out,
        "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">{}</text>",
        quick_xml::escape::escape(title)
    );
    for &(a, b, w) in &q.edges {
        let (p, r) = (xy(pos[a as usize]), xy(pos[b as usize]));
        let sw = 0.5 + 3.5 * ((w as f64).ln_1p() / max_w.ln_1p());
        let _ = writeln!(
            out,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"#999\" stroke-width=\"{sw:.2}\"/>",
            p[0], p[1], r[0], r[1]
        );
    }
    for i in 0..k {
        let p = xy(pos[i]);
        let _ = writeln!(
            out,
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"{}\" fill-opacity=\"0.8\" stroke=\"#333\" stroke-width=\"0.5\"><title>{} {i}: {} vertices, level {}</title></circle>",
            p[0], p[1], radius(q.sizes[i]), colour(q.kinds[i]), q.kinds[i], q.sizes[i], q.levels[i]
        );
    }
    out.push_str("</svg>\n");
    out
}

fn colour(kind: &str) -> &'static str {
    match kind {
        "cap" | "tip" => "#1f77b4",
        "pipe" | "body" => "#2ca02c",
        "junction" | "site" => "#d62728",
        _ => "#7f7f7f",
    }
}

/// x = BFS level, y = order of the node within its level.
fn level_layout(q: &Quotient) -> Vec<[f64; 2]> {
    let mut count: std::collections::BTreeMap<u32, f64> = Default::default();
    q.levels
        .iter()
        .map(|&l| {
            let c = count.entry(l).or_insert(0.0);
            *c += 1.0;
            [l as f64, *c - 1.0]
        })
        .collect()
}

/// Fruchterman–Reingold on the unit of the level layout; deterministic.
fn force(q: &Quotient, pos: &mut [[f64; 2]]) {
    let k = pos.len();
    let area = k as f64;
    let kk = (area / k as f64).sqrt().max(1.0);
    let mut temp = (k as f64).sqrt();
    let mut disp = vec![[0.0f64; 2]; k];
    for _ in 0..80 {
        for d in disp.iter_mut() {
            *d = [0.0, 0.0];
        }
        for i in 0..k {
            for j in (i + 1)..k {
                let dx = [pos[i][0] - pos[j][0], pos[i][1] - pos[j][1]];
                let dist = (dx[0] * dx[0] + dx[1] * dx[1]).sqrt().max(0.01);
                let f = kk * kk / dist;
                for d in 0..2 {
                    disp[i][d] += dx[d] / dist * f;
                    disp[j][d] -= dx[d] / dist * f;
                }
            }
        }
        for &(a, b, _) in &q.edges {
            let (a, b) = (a as usize, b as usize);
            let dx = [pos[a][0] - pos[b][0], pos[a][1] - pos[b][1]];
            let dist = (dx[0] * dx[0] + dx[1] * dx[1]).sqrt().max(0.01);
            let f = dist * dist / kk;
            for d in 0..2 {
                disp[a][d] -= dx[d] / dist * f;
                disp[b][d] += dx[d] / dist * f;
            }
        }
        for i in 0..k {
            let len = (disp[i][0].powi(2) + disp[i][1].powi(2)).sqrt().max(1e-9);
            for d in 0..2 {
                pos[i][d] += disp[i][d] / len * len.min(temp);
            }
        }
        temp *= 0.95;
    }
}
