//! Helpers of the fuzz targets: the checks every accepted mesh must pass,
//! the PLY and STL templates the binary-format targets wrap their input in,
//! and a cursor that draws small numbers from the fuzzer's bytes.
//!
//! The invariant checkers of the core are the integration tests' own
//! (`tests/invariants.rs` against `tests/reference.rs`), included here so
//! the fuzz targets and `cargo test` assert the same SPEC invariants.

#[path = "../../tests/reference.rs"]
#[allow(dead_code)]
pub mod reference;

#[path = "../../tests/invariants.rs"]
pub mod invariants;

use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::{dual_graph, report, DualKind, TriMesh};

/// Meshes up to this many vertices also go through the whole analysis.
const ANALYSE_MAX: usize = 4096;

/// What any mesh a reader accepts must satisfy: indices in range, finite
/// coordinates; the report, the graph and the three duals build without a
/// panic and agree on counts; small meshes are analysed on the vertices and
/// the fan dual, and the analysis keeps the invariants.
pub fn check_mesh(m: &TriMesh) {
    let n = m.vertex_count();
    assert!(m.triangles().iter().flatten().all(|&i| (i as usize) < n));
    assert!(m.positions().iter().flatten().all(|c| c.is_finite()));
    let r = report(m);
    assert_eq!((r.vertices, r.faces), (n, m.face_count()));
    let g = m.graph();
    assert_eq!(g.vertex_count(), n);
    for kind in [DualKind::Edge, DualKind::Fan, DualKind::Vertex] {
        assert_eq!(dual_graph(m, kind).vertex_count(), m.face_count());
    }
    if n <= ANALYSE_MAX && m.face_count() <= ANALYSE_MAX {
        for domain in [Domain::Vertices, Domain::Faces(DualKind::Fan)] {
            let opts = AnalyseOptions {
                domain,
                ..AnalyseOptions::default()
            };
            let a = analyse(m, &opts);
            let (dg, _) = bfg_mesh::analyse::domain_graph(m, domain);
            invariants::check_analysis(&dg, &a.analysis);
            invariants::check_segmentation(&a.analysis.bfg, &a.segmentation);
            let finite = m
                .positions()
                .iter()
                .flatten()
                .all(|c| c.abs() < invariants::FINITE_RANGE);
            invariants::check_skeleton(&a.analysis.bfg, &a.skeleton, finite);
        }
    }
}

/// A reader that hands out at most `chunk` bytes per read, so the text
/// readers' block lexer sees its buffer refilled, and partial lines carried
/// over, at every position of the input.
pub struct Trickle<'a> {
    data: &'a [u8],
    chunk: usize,
}

impl<'a> Trickle<'a> {
    /// Reads of at most `chunk` (at least 1) bytes of `data`.
    pub fn new(data: &'a [u8], chunk: usize) -> Self {
        Trickle {
            data,
            chunk: chunk.max(1),
        }
    }
}

impl std::io::Read for Trickle<'_> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let n = self.data.len().min(self.chunk).min(out.len());
        out[..n].copy_from_slice(&self.data[..n]);
        self.data = &self.data[n..];
        Ok(n)
    }
}

impl std::io::BufRead for Trickle<'_> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        let n = self.data.len().min(self.chunk);
        Ok(&self.data[..n])
    }
    fn consume(&mut self, n: usize) {
        self.data = &self.data[n..];
    }
}

/// Reads `data` with `read` whole and in chunks of 1 + `data.len() % 13`
/// bytes; the two must agree (same mesh, or the same error message), and
/// an accepted mesh must pass [`check_mesh`].
pub fn same_in_chunks(
    data: &[u8],
    read: impl Fn(&mut dyn std::io::BufRead) -> Result<TriMesh, bfg_mesh::MeshError>,
) {
    let whole = read(&mut &data[..]);
    let chunked = read(&mut Trickle::new(data, 1 + data.len() % 13));
    match (&whole, &chunked) {
        (Ok(a), Ok(b)) => assert!(a == b, "chunked read gave another mesh"),
        (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
        _ => panic!(
            "whole and chunked reads disagree: {:?} / {:?}",
            whole.as_ref().err().map(ToString::to_string),
            chunked.as_ref().err().map(ToString::to_string)
        ),
    }
    if let Ok(m) = whole {
        check_mesh(&m);
    }
}

/// Draws numbers from the fuzzer's bytes; zeros once they run out.
pub struct Draw<'a> {
    data: &'a [u8],
}

impl<'a> Draw<'a> {
    /// A cursor at the start of `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Draw { data }
    }
    /// The next byte (0 at the end).
    pub fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }
    /// The next two bytes, little-endian.
    pub fn u16(&mut self) -> u16 {
        u16::from(self.u8()) | (u16::from(self.u8()) << 8)
    }
    /// A number in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        usize::from(self.u16()) % n
    }
    /// A coordinate: a small integer most of the time, sometimes any `f64`
    /// bit pattern (NaN, infinities, subnormals, huge values).
    pub fn coord(&mut self) -> f64 {
        let tag = self.u8();
        if tag < 200 {
            f64::from(tag % 16) - 8.0 + f64::from(self.u8()) / 256.0
        } else {
            let mut b = [0u8; 8];
            for x in &mut b {
                *x = self.u8();
            }
            f64::from_le_bytes(b)
        }
    }
    /// Whether bytes remain.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
    /// The bytes not drawn yet.
    pub fn rest(&self) -> &'a [u8] {
        self.data
    }
}

/// PLY headers (without the `format` line's encoding) the PLY targets
/// wrap their input in: `{fmt}` is the encoding, `{nv}` / `{nf}` the counts.
pub const PLY_HEADERS: [&str; 5] = [
    "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n",
    "ply\nformat {fmt} 1.0\ncomment fuzz\nelement vertex {nv}\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face {nf}\nproperty list uint8 uint32 vertex_index\nend_header\n",
    "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty short x\nproperty int y\nproperty uchar z\nelement face {nf}\nproperty list ushort uint vertex_indices\nproperty float quality\nend_header\n",
    "ply\nformat {fmt} 1.0\nelement material 1\nproperty list uchar uchar name\nelement vertex {nv}\nproperty float z\nproperty float y\nproperty float x\nelement face {nf}\nproperty list char short vertex_indices\nelement edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n",
    "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float32 x\nproperty float32 y\nproperty float32 z\nelement face {nf}\nproperty list int int vertex_indices\nend_header\n",
];

/// A PLY file: header template `which` with encoding `fmt` and the given
/// counts, followed by `body`.
pub fn ply_file(which: usize, fmt: &str, nv: u64, nf: u64, body: &[u8]) -> Vec<u8> {
    let h = PLY_HEADERS[which % PLY_HEADERS.len()]
        .replace("{fmt}", fmt)
        .replace("{nv}", &nv.to_string())
        .replace("{nf}", &nf.to_string());
    let mut v = h.into_bytes();
    v.extend_from_slice(body);
    v
}

/// The whole PLY file a PLY target reads: with the first byte odd and above
/// 200 the rest of the input as it is, otherwise one of the header templates
/// in the format `fmt(first byte)` with drawn counts, followed by the rest.
pub fn ply_input(data: &[u8], fmt: impl Fn(u8) -> &'static str) -> Vec<u8> {
    let mut d = Draw::new(data);
    let sel = d.u8();
    if sel > 200 && sel % 2 == 1 {
        return d.rest().to_vec();
    }
    let (nv, nf) = (header_count(&mut d), header_count(&mut d));
    ply_file(usize::from(sel), fmt(sel), nv, nf, d.rest())
}

/// A count for a PLY header: small most of the time, sometimes enormous
/// (up to 10^12), to exercise the refusal of header counts.
pub fn header_count(d: &mut Draw) -> u64 {
    match d.u8() {
        0..=239 => u64::from(d.u8() % 32),
        240..=249 => u64::from(d.u16()),
        _ => 1_000_000_000_000,
    }
}

/// Networks up to this many vertices are also summarised.
const SUMMARY_MAX: usize = 4096;

/// What any network a reader accepts must satisfy: a graph of its vertex
/// count; small ones are summarised (see [`check_summary`]).
pub fn check_network(net: &bfg_network::Network, d: &mut Draw) {
    let g = net.graph();
    if g.vertex_count() <= SUMMARY_MAX {
        check_summary(g, d);
    }
}

/// The network summary of `g` with drawn options: one label of each kind
/// per vertex, every label below its quotient's node count, quotient sizes
/// summing to the vertex count, finite diagnostics; the β sweep with β
/// increasing and sites not increasing; deterministic.
pub fn check_summary(g: &bfg::Csr, d: &mut Draw) {
    use bfg_network::{summarise, sweep, SiteMethod, SiteRule, SummaryOptions};
    let n = g.vertex_count();
    let k = d.below(6);
    let opts = SummaryOptions {
        seed: u64::from(d.u16()),
        sites: if d.u8() % 2 == 0 {
            SiteRule::Beta(k)
        } else {
            SiteRule::Target(k)
        },
        method: if d.u8() % 2 == 0 {
            SiteMethod::Nearest
        } else {
            SiteMethod::Refined
        },
    };
    let s = summarise(g, &opts);
    for (labels, q) in [
        (&s.labels.front, &s.fronts),
        (&s.labels.segment, &s.segments),
        (&s.labels.site, &s.sites),
    ] {
        assert_eq!(labels.len(), n);
        assert!(labels.iter().all(|&l| (l as usize) < q.node_count()));
        assert_eq!(q.sizes.iter().sum::<u64>(), n as u64);
    }
    assert_eq!(s.diagnostics.vertices, n);
    assert!(s.diagnostics.modularity.iter().all(|m| !m.is_nan()));
    assert_eq!(summarise(g, &opts).labels.site, s.labels.site);
    let rows = sweep(g, opts.seed, opts.method);
    assert!(rows
        .windows(2)
        .all(|w| w[0].beta < w[1].beta && w[0].sites >= w[1].sites));
}
