//! Exact-arithmetic references for `ballcurve` (workspace-internal, `publish = false`).
//!
//! One set of closed forms ([`closed_forms`]: the three classic bases as `c · tᵃ · sᵇ`,
//! written from SPEC §1 independently of the crate under test), evaluated two ways:
//!
//! - [`rational`]: polynomials in `t` with `BigRational` coefficients, Bernstein matrices
//!   solved from the power basis, exact determinants and sign tests — the integration tests'
//!   reference (`use ballcurve_exact::rational as common;` in `tests/*.rs`; default feature
//!   `rational`).
//! - [`dyadic`]: exact dyadic numbers `m · 2^e` (every `f64` and every value the accuracy
//!   reference needs is one), the random cases and the evaluation paths of the accuracy study
//!   — used by `cargo xtask accuracy` and `tests/accuracy.rs`.
//!
//! [`cases`] maps proptest's numbers to admissible families (the property tests' one
//! generator). Both decode `f64` through [`closed_forms::f64_parts`] and draw random cases from the one
//! [`Rng`].

pub mod cases;
pub mod closed_forms;
pub mod dyadic;
#[cfg(feature = "rational")]
pub mod rational;
mod rng;

pub use rng::Rng;
