//! petgraph adapter (in progress)
