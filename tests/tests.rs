//! Integration tests of the core (one test binary, as ripgrep does).

mod props;
mod reference;
