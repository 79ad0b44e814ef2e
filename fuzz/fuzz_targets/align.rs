//! Alignment on arbitrary feature and point sets and small meshes:
//! `kabsch` (any lengths, any bit patterns: an `Ok` is a finite proper
//! similarity — orthogonal up to its scale, determinant > 0), `spread`,
//! `Prepared::new` on a mesh drawn from the bytes (one to 40 vertices,
//! degenerate and repeated faces, huge coordinates), `align` of it to a
//! second mesh — a drawn rigid motion of the first, or another drawn mesh —
//! and `icp` / `principal_axes_align`: no panic, and the transforms are
//! finite when the coordinates are below `FINITE_RANGE` (1e150).
#![no_main]
use bfg_fuzz::Draw;
use bfg_mesh::align::{
    align, icp, kabsch, principal_axes_align, spread, transform_mesh, AlignOptions, Method,
    Prepared, Transform,
};
use bfg_mesh::TriMesh;
use libfuzzer_sys::fuzz_target;

fn points(d: &mut Draw, n: usize) -> Vec<[f64; 3]> {
    (0..n).map(|_| [d.coord(), d.coord(), d.coord()]).collect()
}

fn mesh(d: &mut Draw) -> Option<TriMesh> {
    let nv = usize::from(d.u8() % 40) + 1;
    let nf = usize::from(d.u8() % 60);
    let pos = points(d, nv);
    let tris = (0..nf)
        .map(|_| [0; 3].map(|_: u32| d.below(nv) as u32))
        .collect();
    TriMesh::new(pos, tris).ok()
}

fn check_similarity(t: &Transform, scale: bool) {
    assert!(t.is_finite());
    let l = t.linear();
    let s = t.scale();
    if scale {
        // Umeyama's s is 0 when the target points coincide (the least-squares
        // fit collapses the source onto them); then there is no rotation to
        // check.
        assert!(s >= 0.0, "a reflection: det^(1/3) = {s}");
        if s < 1e-6 {
            return;
        }
    } else {
        assert!((s - 1.0).abs() < 1e-6, "scale {s} without scaling");
    }
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| l[k][i] * l[k][j]).sum::<f64>() / (s * s);
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((dot - want).abs() < 1e-6, "not orthogonal: {l:?}");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut d = Draw::new(data);
    // Feature sets: any sizes, any values.
    let (ns, nd) = (usize::from(d.u8() % 9), usize::from(d.u8() % 9));
    let nd = if d.u8() % 4 == 0 { nd } else { ns };
    let src = points(&mut d, ns);
    let dst = points(&mut d, nd);
    let scale = d.u8() % 2 == 0;
    if let Ok((t, _)) = kabsch(&src, &dst, scale) {
        // Sums of huge but finite values may still round; only judge the
        // shape of the transform when the inputs are of moderate size.
        if src.iter().chain(&dst).flatten().all(|c| c.abs() < 1e100) {
            check_similarity(&t, scale);
        } else {
            assert!(t.is_finite());
        }
    }
    let _ = spread(&src);

    let Some(a) = mesh(&mut d) else { return };
    let b = if d.u8() % 2 == 0 {
        let (c, s) = (f64::from(d.u8()) / 40.0).sin_cos();
        let x = Transform::from_parts(
            [[s, -c, 0.0], [c, s, 0.0], [0.0, 0.0, 1.0]],
            [d.coord(), d.coord(), d.coord()],
        );
        if !x.is_finite() {
            return;
        }
        transform_mesh(&a, &x)
    } else {
        match mesh(&mut d) {
            Some(b) => b,
            None => return,
        }
    };
    let opts = AlignOptions {
        samples: usize::from(d.u8()) + 1,
        icp_iterations: usize::from(d.u8() % 8),
        screen_iterations: usize::from(d.u8() % 4),
        hypotheses: usize::from(d.u8() % 4) + 1,
        method: if d.u8() % 2 == 0 {
            Method::Auto
        } else {
            Method::Topo(u64::from(d.u16()))
        },
        scale: d.u8() % 4 == 0,
        ..AlignOptions::default()
    };
    if std::env::var_os("BFG_FUZZ_DEBUG").is_some() {
        // To turn a crash into a regression test: the meshes and options.
        eprintln!(
            "a = {:?}\nb = {:?}\nopts = {opts:?}",
            a.positions(),
            b.positions()
        );
        eprintln!(
            "a faces = {:?}\nb faces = {:?}",
            a.triangles(),
            b.triangles()
        );
    }
    let (Ok(p), Ok(q)) = (Prepared::new(&a, &opts), Prepared::new(&b, &opts)) else {
        return;
    };
    assert!(p.diagonal().is_finite() || a.bounding_box_diagonal().is_infinite());
    // Finite results are promised for coordinates below FINITE_RANGE
    // (docs/robustness.md#numerical-range): beyond it sums of coordinates
    // (centroids) may overflow, and only "no panic" is asserted.
    let finite = [&a, &b].iter().all(|m| {
        m.positions()
            .iter()
            .flatten()
            .all(|c| c.abs() < bfg_fuzz::invariants::FINITE_RANGE)
    });
    if let Ok(r) = align(&p, &q, &opts) {
        assert!(
            r.transform.is_finite() || !finite,
            "align gave a non-finite transform"
        );
    }
    let r = icp(&p, &q, &Transform::identity(), &opts);
    assert!(
        r.transform.is_finite() || !finite,
        "icp gave a non-finite transform"
    );
    let r = principal_axes_align(&p, &q, &opts);
    assert!(
        r.transform.is_finite() || !finite,
        "principal axes gave a non-finite transform"
    );
});
