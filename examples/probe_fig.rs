use bfg_mesh::analyse::{analyse, AnalyseOptions};
fn main() {
    for thick in [0.5, f64::INFINITY] {
        let mut out = vec![];
        for size in [
            5_000usize, 10_000, 20_000, 30_000, 50_000, 100_000, 200_000, 400_000,
        ] {
            let mesh = bfg_mesh::shapes::figure(size);
            let mut o = AnalyseOptions::default();
            o.segment.refine.as_mut().unwrap().thick_tip = thick;
            let a = analyse(&mesh, &o);
            out.push((
                a.segmentation.kind_counts()[0],
                a.segmentation.segment_count(),
            ));
        }
        println!("thick {thick}: tips {:?}", out);
    }
}
