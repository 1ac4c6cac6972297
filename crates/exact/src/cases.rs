//! The curve families the property tests draw: one mapping from proptest's numbers to an
//! admissible family of degree `n`, shared by `tests/properties.rs`, `tests/geometry_roots.rs`
//! and `tests/geometry_measure.rs`.

use ballcurve::domain::{self, Interval};
use ballcurve::Family;

/// Maps `u ∈ [0, 1]` into the admissible interval `iv`: for a bounded lower end `lo`, into
/// `[lo + 3 %·(1 − lo), 1]` (the open lower end itself excluded with a margin); for an
/// unbounded one (`lo = −∞`), into `[−3, 3]`.
pub fn param_in(iv: Interval, u: f64) -> f64 {
    let lo = iv.lo_f64();
    if lo.is_finite() {
        let a = lo + 0.03 * (1.0 - lo);
        (a + (1.0 - a) * u).min(1.0)
    } else {
        -3.0 + 6.0 * u
    }
}

/// The family `kind` (0 Bernstein, 1 Said-Ball, 2 Wang-Ball, 3 α, else β) of degree `n`, with
/// the shape parameter [`param_in`] its admissible interval at `u`.
pub fn make_family(n: usize, kind: u8, u: f64) -> Family {
    match kind {
        0 => Family::Bernstein,
        1 => Family::SaidBall,
        2 => Family::WangBall,
        3 => Family::Alpha(param_in(domain::alpha(n), u)),
        _ => Family::Beta(param_in(domain::beta(n), u)),
    }
}
