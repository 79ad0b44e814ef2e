//! The per-configuration diagnosis printouts: `PERMESH` (the meshes whose
//! copy differs most from the original) and `STRUCT` (the difference split
//! by whether the literal structure is the same at both resolutions).

use bfg::{segment, SegmentMethod};
use rayon::prelude::*;

use crate::prepare::{literal_counts, literal_structure, Item, Res};
use crate::score::Row;

/// The [`Row`] column of the copy compared: `resq` with `AT=q`, else `res4`.
pub fn column(quarter: bool) -> usize {
    if quarter {
        14
    } else {
        13
    }
}

/// `PERMESH=N`: the `n` meshes whose copy's segmentation differs most, with
/// the literal part counts [tip, junction, body] at both resolutions and
/// the segment counts of this configuration.
pub fn per_mesh(items: &[Item], per: &[Row], m: &SegmentMethod, quarter: bool, n: usize) {
    let col = column(quarter);
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&x, &y| per[y][col].total_cmp(&per[x][col]));
    for &x in order.iter().take(n) {
        let it = &items[x];
        let other = it.other(quarter);
        let cnt = |r: &Res| segment(&r.graph, &r.bfg, m).segment_count();
        println!(
            "  mesh {} {}: res {:.3} ri_o {:.3} ri_c {:.3} literal {:?} -> {:?} segments {} -> {} seeds {} -> {}",
            it.id,
            it.class,
            per[x][col],
            per[x][4],
            per[x][if col == 13 { 7 } else { 10 }],
            literal_counts(&it.orig),
            literal_counts(other),
            cnt(&it.orig),
            cnt(other),
            it.orig.seeds.len(),
            other.seeds.len()
        );
    }
}

/// `STRUCT`: the copy's difference (`res_f`) split by whether the literal
/// structure (tip and junction counts) is the same at both resolutions,
/// and the share of the meshes junction-free at one resolution only.
pub fn structure(items: &[Item], per: &[Row], quarter: bool) {
    let col = column(quarter);
    let same: Vec<bool> = items
        .par_iter()
        .map(|it| literal_structure(&it.orig) == literal_structure(it.other(quarter)))
        .collect();
    let part = |want: bool| {
        let v: Vec<f64> = per
            .iter()
            .zip(&same)
            .filter(|(_, &s)| s == want)
            .map(|(p, _)| p[col])
            .collect();
        (
            v.len(),
            v.iter().sum::<f64>() / v.len().max(1) as f64,
            v.iter().sum::<f64>() / per.len() as f64,
        )
    };
    let jf: Vec<bool> = items
        .par_iter()
        .map(|it| {
            let j = |r: &Res| literal_counts(r)[1] == 0;
            j(&it.orig) != j(it.other(quarter))
        })
        .collect();
    let jsum: f64 = per
        .iter()
        .zip(&jf)
        .filter(|(_, &x)| x)
        .map(|(p, _)| p[col])
        .sum();
    println!(
        "  junction-free at one resolution only: {} meshes, share of mesh mean res_f {:.3}; mesh mean {:.3}",
        jf.iter().filter(|&&x| x).count(),
        jsum / per.len() as f64,
        per.iter().map(|p| p[col]).sum::<f64>() / per.len() as f64
    );
    let (ns, ms, cs) = part(true);
    let (nd, md, cd) = part(false);
    println!(
        "  same literal tips+junctions: {ns} meshes, mean res_f {ms:.3} (share of mesh mean {cs:.3}); different: {nd}, {md:.3} ({cd:.3})"
    );
}
