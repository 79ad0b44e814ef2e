//! Network summaries (docs/python.md#networks): the native halves of
//! `bfg.summary` — `_summary_edges` for an edge array (what
//! `bfg/network.py` makes of a networkx graph) and `_summary_file` for a
//! network file read by the crate's readers. Both return a plain dict of
//! numpy arrays, lists and numbers that `bfg.Summary` wraps; the summary is
//! `bfg_network::summarise` with the options `bfg network` builds from the
//! same flags, computed without the GIL.

use std::path::PathBuf;

use bfg_network::{
    best_beta, read_network, summarise, sweep, EdgeListOptions, IdMode, Ids, Network, Quotient,
    SiteMethod, SiteRule, Summary, SummaryOptions, SweepRow,
};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::analysis::labels_to_array;
use crate::errors::{bad_option, catch, internal, network_error, network_input_error};
use crate::mesh::{as_array, shape_of};

/// The site options of `bfg network`: `--beta`, `--sites`, `--sweep`
/// (mutually exclusive), `--method`, `--seed`.
#[derive(Clone, Copy)]
struct Request {
    beta: Option<usize>,
    sites: Option<usize>,
    sweep: bool,
    method: SiteMethod,
    seed: u64,
}

fn request(
    beta: Option<usize>,
    sites: Option<usize>,
    sweep: bool,
    method: &str,
    seed: u64,
) -> PyResult<Request> {
    let given = [beta.is_some(), sites.is_some(), sweep];
    if given.iter().filter(|&&g| g).count() > 1 {
        return Err(bad_option(
            "beta=, sites= and sweep=True exclude each other (as --beta, --sites and --sweep do)",
        ));
    }
    let method = match method {
        "refined" => SiteMethod::Refined,
        "nearest" => SiteMethod::Nearest,
        m => {
            return Err(bad_option(format!(
                "method={m:?}: expected one of \"refined\", \"nearest\""
            )))
        }
    };
    Ok(Request {
        beta,
        sites,
        sweep,
        method,
        seed,
    })
}

/// What the computation gives back: the summary, the sweep's rows, the rule
/// used and how it was chosen, and the summary's own time.
struct Outcome {
    summary: Summary,
    rows: Option<Vec<SweepRow>>,
    rule: SiteRule,
    chosen_by: &'static str,
    seconds: f64,
}

/// `bfg network`'s computation for one graph: the sweep when asked (then
/// the summary at its best β), else the summary with the rule given.
fn compute(net: &Network, r: Request) -> Outcome {
    let g = net.graph();
    let (rows, rule, chosen_by) = if r.sweep {
        let rows = sweep(g, r.seed, r.method);
        let rule = SiteRule::Beta(best_beta(&rows).unwrap_or(2));
        (Some(rows), rule, "sweep (highest Q)")
    } else if let Some(k) = r.sites {
        (None, SiteRule::Target(k), "target site count")
    } else {
        (None, SiteRule::Beta(r.beta.unwrap_or(2)), "beta")
    };
    let opts = SummaryOptions {
        seed: r.seed,
        sites: rule,
        method: r.method,
    };
    let t = std::time::Instant::now();
    let summary = summarise(g, &opts);
    Outcome {
        summary,
        rows,
        rule,
        chosen_by,
        seconds: t.elapsed().as_secs_f64(),
    }
}

fn run(py: Python<'_>, net: Network, r: Request, ids: bool) -> PyResult<Bound<'_, PyDict>> {
    let (net, out) = py
        .detach(move || {
            catch(move || {
                let out = compute(&net, r);
                (net, out)
            })
        })
        .map_err(internal)?;
    result_dict(py, &net, &out, r, ids)
}

fn quotient_dict<'py>(py: Python<'py>, q: &Quotient) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let ints = |v: &[u64]| PyArray1::from_iter(py, v.iter().map(|&x| x as i64));
    d.set_item("sizes", ints(&q.sizes))?;
    d.set_item("levels", labels_to_array(py, &q.levels))?;
    d.set_item("kinds", q.kinds.clone())?;
    d.set_item("internal_edges", ints(&q.internal))?;
    let flat: Vec<i64> = q
        .edges
        .iter()
        .flat_map(|&(a, b, _)| [a as i64, b as i64])
        .collect();
    d.set_item(
        "edges",
        PyArray1::from_vec(py, flat).reshape([q.edges.len(), 2])?,
    )?;
    d.set_item(
        "weights",
        PyArray1::from_iter(py, q.edges.iter().map(|e| e.2 as i64)),
    )?;
    Ok(d)
}

fn three<'py, T: IntoPyObject<'py> + Copy>(
    py: Python<'py>,
    v: [T; 3],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, x) in ["fronts", "segments", "sites"].into_iter().zip(v) {
        d.set_item(k, x)?;
    }
    Ok(d)
}

fn result_dict<'py>(
    py: Python<'py>,
    net: &Network,
    out: &Outcome,
    r: Request,
    ids: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let s = &out.summary;
    let d = &s.diagnostics;
    let res = PyDict::new(py);
    res.set_item("front", labels_to_array(py, &s.labels.front))?;
    res.set_item("segment", labels_to_array(py, &s.labels.segment))?;
    res.set_item("site", labels_to_array(py, &s.labels.site))?;
    res.set_item("fronts", quotient_dict(py, &s.fronts)?)?;
    res.set_item("segments", quotient_dict(py, &s.segments)?)?;
    res.set_item("sites", quotient_dict(py, &s.sites)?)?;
    // The keys and values of the CLI's diagnostics.json (without "file").
    let j = PyDict::new(py);
    j.set_item("vertices", d.vertices)?;
    j.set_item("edges", d.edges)?;
    j.set_item("components", d.components)?;
    j.set_item("directed_input", net.directed)?;
    j.set_item("notes", net.notes.clone())?;
    j.set_item("seed", r.seed)?;
    let rule = PyDict::new(py);
    let (beta, target) = match out.rule {
        SiteRule::Beta(b) => (Some(b), None),
        SiteRule::Target(k) => (None, Some(k)),
    };
    rule.set_item("beta", beta)?;
    rule.set_item("target_sites", target)?;
    rule.set_item("chosen_by", out.chosen_by)?;
    rule.set_item(
        "method",
        if r.method == SiteMethod::Nearest {
            "nearest"
        } else {
            "refined"
        },
    )?;
    rule.set_item("min_site_degree", d.min_site_degree)?;
    j.set_item("site_rule", rule)?;
    j.set_item("bfs_depth", d.bfs_depth)?;
    j.set_item("largest_front", d.largest_front)?;
    j.set_item("largest_front_share", d.largest_front_share)?;
    j.set_item("counts", three(py, d.counts)?)?;
    j.set_item("compression", three(py, d.compression)?)?;
    j.set_item("modularity", three(py, d.modularity)?)?;
    j.set_item("warning", d.warning.clone())?;
    j.set_item("summary_seconds", out.seconds)?;
    res.set_item("diagnostics", j)?;
    match &out.rows {
        Some(rows) => {
            let list = pyo3::types::PyList::empty(py);
            for row in rows {
                let e = PyDict::new(py);
                e.set_item("beta", row.beta)?;
                e.set_item("sites", row.sites)?;
                e.set_item("q", row.modularity)?;
                list.append(e)?;
            }
            res.set_item("sweep", list)?;
        }
        None => res.set_item("sweep", py.None())?,
    }
    if ids {
        let list: Vec<String> = (0..net.vertex_count())
            .map(|v| net.id(v).into_owned())
            .collect();
        res.set_item("ids", list)?;
    } else {
        res.set_item("ids", py.None())?;
    }
    Ok(res)
}

/// The BFG summary of the graph with vertices `0..n` and the rows of
/// `edges` ((m, 2) integers) as its edges: self-loops dropped, repeated and
/// reversed pairs merged (counted in the notes); `directed` only says so
/// in the notes (arcs are made undirected either way). `n` defaults to the largest
/// id + 1. Returns the dict `bfg.Summary` wraps. Cost: O(n + m) to convert,
/// then the summary's (O(V + E log E)); `n` vertices are allocated as
/// asked.
#[pyfunction]
#[pyo3(signature = (edges, n = None, *, directed = false, beta = None, sites = None, sweep = false, method = "refined", seed = 0))]
#[allow(clippy::too_many_arguments)]
pub fn _summary_edges<'py>(
    py: Python<'py>,
    edges: &Bound<'py, PyAny>,
    n: Option<usize>,
    directed: bool,
    beta: Option<usize>,
    sites: Option<usize>,
    sweep: bool,
    method: &str,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = request(beta, sites, sweep, method, seed)?;
    let np = py.import("numpy")?;
    let e0 = np.getattr("asarray")?.call1((edges,))?;
    let kind: String = e0.getattr("dtype")?.getattr("kind")?.extract()?;
    let size: usize = e0.getattr("size")?.extract()?;
    if size > 0 && kind != "i" && kind != "u" {
        return Err(PyTypeError::new_err(format!(
            "edges must be integers, got dtype {}",
            e0.getattr("dtype")?.str()?
        )));
    }
    let shape = shape_of(&e0);
    let e0 = if size == 0 {
        np.getattr("zeros")?.call1(((0, 2), "int64"))?
    } else {
        e0
    };
    let bad_shape =
        || PyValueError::new_err(format!("edges must have shape (m, 2), got {shape:?}"));
    let a = as_array(py, &e0, "int64")?;
    let a: PyReadonlyArray2<'_, i64> = a.extract().map_err(|_| bad_shape())?;
    if a.shape()[1] != 2 {
        return Err(bad_shape());
    }
    let view = a.as_array();
    let mut pairs: Vec<[u32; 2]> = Vec::with_capacity(view.nrows());
    let limit = i64::from(u32::MAX - 1);
    let mut largest: i64 = -1;
    for (i, row) in view.rows().into_iter().enumerate() {
        let (u, v) = (row[0], row[1]);
        if let Some(bad) = [u, v].into_iter().find(|&x| x < 0 || x >= limit) {
            return Err(network_input_error(
                py,
                match n {
                    Some(n) => format!("edges[{i}] has vertex {bad}, expected 0..{n}"),
                    None => format!("edges[{i}] has vertex {bad}, expected 0..{limit}"),
                },
            ));
        }
        largest = largest.max(u.max(v));
        pairs.push([u as u32, v as u32]);
    }
    let count = (largest + 1) as usize;
    let n = match n {
        Some(n) if n < count => {
            return Err(network_input_error(
                py,
                format!("an edge has vertex {largest}, expected 0..{n} (n={n})"),
            ))
        }
        Some(n) => n,
        None => count,
    };
    let net = Network::new(n, Ids::Index { base: 0 }, pairs, directed)
        .map_err(|e| network_input_error(py, e))?;
    run(py, net, r, false)
}

/// The BFG summary of a network file (GraphML, Matrix Market or an edge
/// list, as `bfg network` reads it; `ids` is `--ids`). The dict holds the
/// file's vertex ids as `"ids"`. Raises `NetworkError` with the reader's
/// message (file, line, byte).
#[pyfunction]
#[pyo3(signature = (path, *, ids = "auto", beta = None, sites = None, sweep = false, method = "refined", seed = 0))]
#[allow(clippy::too_many_arguments)]
pub fn _summary_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    ids: &str,
    beta: Option<usize>,
    sites: Option<usize>,
    sweep: bool,
    method: &str,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = request(beta, sites, sweep, method, seed)?;
    let ids = match ids {
        "auto" => IdMode::Auto,
        "names" => IdMode::Names,
        "0" => IdMode::Index { base: 0 },
        "1" => IdMode::Index { base: 1 },
        o => {
            return Err(bad_option(format!(
                "ids={o:?}: expected one of \"auto\", \"names\", \"0\", \"1\""
            )))
        }
    };
    let net = py
        .detach(|| read_network(&path, &EdgeListOptions { ids }))
        .map_err(|e| network_error(py, &e))?;
    run(py, net, r, true)
}
