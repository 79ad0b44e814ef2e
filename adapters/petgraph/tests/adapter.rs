//! The wrapper against hand-built CSRs, and the exports against the BFG.

// Parallel per-vertex arrays read better indexed.
#![allow(clippy::needless_range_loop)]

use bfg::{
    auto_bfg, topo_bfg, Bfg, Csr, FrontKind, Graph as _, SeedOptions, Skeleton, SkeletonOptions,
};
use bfg_petgraph::{bfg_to_petgraph, skeleton_to_petgraph, FrontNode, PetGraph};
use petgraph::graph::{DiGraph, NodeIndex, UnGraph};
use petgraph::graphmap::{DiGraphMap, UnGraphMap};
use petgraph::stable_graph::{StableDiGraph, StableUnGraph};
use petgraph::visit::EdgeRef;
use proptest::prelude::*;

fn nbrs<G: bfg::Graph>(g: &G, v: usize) -> Vec<usize> {
    g.neighbors(v).collect()
}

#[test]
fn ungraph_matches_hand_csr_dropping_loops_and_parallel_edges() {
    // 0 – 1 twice, a loop on 2, 1 – 2, and 3 isolated.
    let mut g = UnGraph::<(), ()>::new_undirected();
    for _ in 0..4 {
        g.add_node(());
    }
    g.extend_with_edges([(0, 1), (1, 0), (2, 2), (1, 2)]);
    let pg = PetGraph::from_graph(&g);
    assert_eq!(pg.vertex_count(), 4);
    assert_eq!(pg.csr(), &Csr::from_edges(4, [(0, 1), (1, 2)]).unwrap());
    assert_eq!(pg.csr().edge_count(), 2);
    assert_eq!(nbrs(&pg, 3), Vec::<usize>::new());
    assert!(pg.as_csr().is_some());
    assert_eq!(pg.node_of(2), Some(NodeIndex::new(2)));
    assert_eq!(pg.node_of(4), None);
    assert_eq!(pg.id_of(NodeIndex::new(3)), Some(3));
    assert_eq!(pg.id_of(NodeIndex::new(9)), None);
}

#[test]
fn digraph_is_symmetrised() {
    // A directed 4-cycle 0 → 1 → 2 → 3 → 0 plus the arc 2 → 0 and its reverse 0 → 2.
    let g = DiGraph::<(), ()>::from_edges([(0, 1), (1, 2), (2, 3), (3, 0), (2, 0), (0, 2)]);
    let pg = PetGraph::from_graph(&g);
    assert_eq!(nbrs(&pg, 0), vec![1, 2, 3]);
    assert_eq!(nbrs(&pg, 1), vec![0, 2]);
    assert_eq!(nbrs(&pg, 2), vec![0, 1, 3]);
    assert_eq!(nbrs(&pg, 3), vec![0, 2]);
    let hand = Csr::from_edges(4, [(0, 1), (1, 2), (2, 3), (0, 3), (0, 2)]).unwrap();
    assert_eq!(pg.csr(), &hand);
    assert_eq!(Bfg::new(&pg, &[1]).unwrap(), Bfg::new(&hand, &[1]).unwrap());
}

#[test]
fn stable_graph_holes_are_isolated_vertices() {
    // Path 0 – 1 – 2 – 3 – 4 – 5 plus chord 1 – 4. Remove node 2 (a hole),
    // node 5 (the last index: not a vertex any more) and edge 0 – 1 (an edge hole).
    let mut g = StableUnGraph::<u8, ()>::default();
    let n: Vec<_> = (0..6).map(|i| g.add_node(i)).collect();
    let e01 = g.add_edge(n[0], n[1], ());
    for (a, b) in [(1, 2), (2, 3), (3, 4), (4, 5), (1, 4)] {
        g.add_edge(n[a], n[b], ());
    }
    g.remove_node(n[2]);
    g.remove_node(n[5]);
    g.remove_edge(e01);
    assert_eq!(g.node_count(), 4);

    let pg = PetGraph::from_stable_graph(&g);
    assert_eq!(pg.vertex_count(), 5); // node_bound: indices 0..=4
    assert_eq!(nbrs(&pg, 2), Vec::<usize>::new());
    assert_eq!(nbrs(&pg, 0), Vec::<usize>::new());
    let hand = Csr::from_edges(5, [(3, 4), (1, 4)]).unwrap();
    assert_eq!(pg.csr(), &hand);
    assert_eq!(pg.node_of(2), None);
    assert_eq!(pg.node_of(5), None);
    assert_eq!(pg.node_of(4), Some(n[4]));
    assert_eq!(pg.id_of(n[2]), None);
    assert_eq!(pg.id_of(n[3]), Some(3));

    // The hole is a one-vertex component: a lone front of its own, and the
    // BFG equals the hand CSR's.
    let a = topo_bfg(&pg, 3, &SeedOptions::default());
    assert_eq!(a, topo_bfg(&hand, 3, &SeedOptions::default()));
    let f = a.bfg.front_of(2).unwrap();
    assert_eq!(a.bfg.kind(f), FrontKind::Lone);
    assert_eq!(a.bfg.core(f), &[2]);
}

#[test]
fn stable_digraph_is_symmetrised() {
    let mut g = StableDiGraph::<(), ()>::from_edges([(0, 1), (2, 1), (3, 2)]);
    g.remove_node(NodeIndex::new(0));
    let pg = PetGraph::from_stable_graph(&g);
    assert_eq!(pg.csr(), &Csr::from_edges(4, [(1, 2), (2, 3)]).unwrap());
}

#[test]
fn graphmap_keys_map_to_dense_ids_in_node_order() {
    // Keys far apart; ids follow insertion (= `nodes()`) order: 1000→0, 5→1, 42→2, 7→3.
    let mut g = UnGraphMap::<u32, f32>::new();
    for k in [1000, 5, 42, 7] {
        g.add_node(k);
    }
    g.add_edge(5, 1000, 1.0);
    g.add_edge(42, 5, 1.0);
    g.add_edge(7, 7, 1.0); // self-loop: dropped
    let pg = PetGraph::from_graphmap(&g);
    assert_eq!(pg.vertex_count(), 4);
    assert_eq!(
        (0..4).map(|i| pg.node_of(i).unwrap()).collect::<Vec<_>>(),
        vec![1000, 5, 42, 7]
    );
    assert_eq!(
        [1000, 5, 42, 7].map(|k| pg.id_of(k)),
        [Some(0), Some(1), Some(2), Some(3)]
    );
    assert_eq!(pg.id_of(6), None);
    assert_eq!(pg.node_of(4), None);
    assert_eq!(pg.csr(), &Csr::from_edges(4, [(0, 1), (1, 2)]).unwrap());
    assert_eq!(nbrs(&pg, 3), Vec::<usize>::new());

    // After a removal petgraph renumbers (swap_remove): 7 takes 1000's place.
    g.remove_node(1000);
    let pg = PetGraph::from_graphmap(&g);
    assert_eq!(pg.id_of(7), Some(0));
    assert_eq!(pg.csr(), &Csr::from_edges(3, [(1, 2)]).unwrap());
}

#[test]
fn digraphmap_is_symmetrised() {
    let g = DiGraphMap::<char, ()>::from_edges([('a', 'b'), ('c', 'b'), ('b', 'a')]);
    let pg = PetGraph::from_graphmap(&g);
    let b = pg.id_of('b').unwrap();
    let mut around: Vec<char> = pg.neighbors(b).map(|w| pg.node_of(w).unwrap()).collect();
    around.sort();
    assert_eq!(around, vec!['a', 'c']);
    assert_eq!(pg.csr().edge_count(), 2);
}

/// The "T" of the crate docs: bar 0..=6, stem 7..=9 below vertex 3.
fn t_shape() -> (Vec<(usize, usize)>, Vec<[f64; 3]>) {
    let mut edges: Vec<(usize, usize)> = (0..6).map(|i| (i, i + 1)).collect();
    edges.extend([(3, 7), (7, 8), (8, 9)]);
    let mut pos: Vec<[f64; 3]> = (0..7).map(|i| [i as f64, 0.0, 0.0]).collect();
    pos.extend((1..=3).map(|i| [3.0, -(i as f64), 0.0]));
    (edges, pos)
}

#[test]
fn bfg_of_petgraph_equals_bfg_of_csr() {
    let (edges, pos) = t_shape();
    let csr = Csr::from_edges(10, edges.iter().copied()).unwrap();
    let g = UnGraph::<(), ()>::from_edges(edges.iter().map(|&(a, b)| (a as u32, b as u32)));
    let pg = PetGraph::from_graph(&g);
    let opts = SeedOptions::default();
    assert_eq!(auto_bfg(&pg, &pos, &opts), auto_bfg(&csr, &pos, &opts));
    for seed in 0..5 {
        assert_eq!(topo_bfg(&pg, seed, &opts), topo_bfg(&csr, seed, &opts));
    }
    // Same through a GraphMap with shuffled keys: the BFG is the same up to
    // renaming, so compare front shapes.
    let keys = [90u32, 3, 55, 12, 8, 71, 40, 21, 66, 1];
    let gm = UnGraphMap::<u32, ()>::from_edges(edges.iter().map(|&(a, b)| (keys[a], keys[b])));
    let pm = PetGraph::from_graphmap(&gm);
    let a = auto_bfg(
        &pm,
        &(0..10)
            .map(|i| {
                pos[keys
                    .iter()
                    .position(|&k| k == pm.node_of(i).unwrap())
                    .unwrap()]
            })
            .collect::<Vec<_>>(),
        &opts,
    );
    assert_eq!(
        a.bfg.kind_counts(),
        auto_bfg(&csr, &pos, &opts).bfg.kind_counts()
    );
}

#[test]
fn bfg_export_has_fronts_as_nodes() {
    // Path 0 – 1 – 2 – 3 – 4 seeded at 2: fronts {2} (level 0), {1}, {3}
    // (level 1), {0}, {4} (level 2); edges 0–1, 0–2, 1–3, 2–4.
    let g = Csr::from_edges(5, [(0, 1), (1, 2), (2, 3), (3, 4)]).unwrap();
    let b = Bfg::new(&g, &[2]).unwrap();
    let p = bfg_to_petgraph(&b);
    let nodes: Vec<FrontNode> = p.node_weights().copied().collect();
    let fnode = |level, kind| FrontNode {
        level,
        kind,
        size: 1,
    };
    use FrontKind::*;
    assert_eq!(
        nodes,
        vec![
            fnode(0, Pipe),
            fnode(1, Pipe),
            fnode(1, Pipe),
            fnode(2, Cap),
            fnode(2, Cap)
        ]
    );
    let edges: Vec<[usize; 2]> = p
        .edge_references()
        .map(|e| [e.source().index(), e.target().index()])
        .collect();
    assert_eq!(edges, vec![[0, 1], [0, 2], [1, 3], [2, 4]]);

    // A distilled BFG: sizes count absorbed vertices, and add up to V.
    let (edges, pos) = t_shape();
    let csr = Csr::from_edges(10, edges).unwrap();
    let a = auto_bfg(&csr, &pos, &SeedOptions::default());
    let p = bfg_to_petgraph(&a.bfg);
    assert_eq!(p.node_count(), a.bfg.front_count());
    assert_eq!(p.edge_count(), a.bfg.edges().len());
    assert_eq!(p.node_weights().map(|n| n.size).sum::<usize>(), 10);
    for f in 0..a.bfg.front_count() {
        let n = p[NodeIndex::new(f)];
        assert_eq!(
            (n.level, n.kind, n.size),
            (a.bfg.front_level(f), a.bfg.kind(f), a.bfg.vert_len(f))
        );
        assert_eq!(p.neighbors(NodeIndex::new(f)).count(), a.bfg.degree(f));
    }
}

#[test]
fn skeleton_export_weights_are_lengths() {
    // Path 0 – 1 – 2 seeded at 0 with no smoothing: nodes at the vertices.
    let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
    let pos = vec![[0.0, 0.0, 0.0], [0.0, 3.0, 4.0], [2.0, 3.0, 4.0]];
    let opts = SkeletonOptions {
        iterations: 0,
        ..SkeletonOptions::default()
    };
    let s = Skeleton::new(&Bfg::new(&g, &[0]).unwrap(), &pos, &opts);
    let p = skeleton_to_petgraph(&s);
    assert_eq!(p.node_count(), 3);
    let w: Vec<f64> = p.edge_weights().copied().collect();
    assert_eq!(w, vec![5.0, 2.0]);
    assert_eq!(p[NodeIndex::new(2)].position, [2.0, 3.0, 4.0]);
    assert_eq!(p[NodeIndex::new(2)].kind, FrontKind::Cap);
    assert_eq!(p[NodeIndex::new(1)].kind, FrontKind::Pipe);
    assert_eq!(p[NodeIndex::new(1)].radius, 0.0);
}

fn graph_strategy() -> impl Strategy<Value = (usize, Vec<(usize, usize)>)> {
    (1usize..40).prop_flat_map(|n| (Just(n), prop::collection::vec((0..n, 0..n), 0..80)))
}

proptest! {
    #[test]
    fn ungraph_bfg_equals_csr_bfg((n, edges) in graph_strategy(), seed in any::<u64>()) {
        let mut g = UnGraph::<(), ()>::with_capacity(n, edges.len());
        for _ in 0..n {
            g.add_node(());
        }
        g.extend_with_edges(edges.iter().map(|&(a, b)| (a as u32, b as u32)));
        let pg = PetGraph::from_graph(&g);
        let csr = Csr::from_edges(n, edges.iter().copied()).unwrap();
        prop_assert_eq!(pg.csr(), &csr);
        let opts = SeedOptions::default();
        prop_assert_eq!(topo_bfg(&pg, seed, &opts), topo_bfg(&csr, seed, &opts));
        let v0 = (seed % n as u64) as usize;
        prop_assert_eq!(Bfg::new(&pg, &[v0]).unwrap(), Bfg::new(&csr, &[v0]).unwrap());
    }

    #[test]
    fn stable_graph_with_holes_equals_hand_csr(
        (n, edges) in graph_strategy(),
        removed in prop::collection::vec(any::<bool>(), 40),
    ) {
        let mut g = StableUnGraph::<(), ()>::default();
        for _ in 0..n {
            g.add_node(());
        }
        for &(a, b) in &edges {
            g.add_edge(NodeIndex::new(a), NodeIndex::new(b), ());
        }
        for v in 0..n {
            if removed[v] {
                g.remove_node(NodeIndex::new(v));
            }
        }
        let bound = (0..n).rev().find(|&v| !removed[v]).map_or(0, |v| v + 1);
        let kept = edges.iter().copied().filter(|&(a, b)| !removed[a] && !removed[b]);
        let hand = Csr::from_edges(bound, kept).unwrap();
        let pg = PetGraph::from_stable_graph(&g);
        prop_assert_eq!(pg.csr(), &hand);
        for v in 0..bound {
            prop_assert_eq!(pg.node_of(v).is_some(), !removed[v]);
        }
        let opts = SeedOptions::default();
        prop_assert_eq!(topo_bfg(&pg, 1, &opts), topo_bfg(&hand, 1, &opts));
    }
}
