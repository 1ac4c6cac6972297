//! The accuracy study's exact reference: the workspace crate `ballcurve-exact`
//! (`crates/exact`), module `dyadic` — re-exported here under its old path
//! (`crate::exact::…`, `#[path = "exact.rs"]`).

pub use ballcurve_exact::dyadic::*;
