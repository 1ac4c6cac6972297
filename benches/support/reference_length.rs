//! The arc-length reference of the geometry tests and benchmarks: adaptive 10-point
//! Gauss–Legendre bisection, independent of ballcurve's scheme (shared by
//! `examples/bench_geometry.rs` and `tests/geometry_measure.rs`).

/// `∫ₐᵇ speed(t) dt` by adaptive 10-point Gauss–Legendre bisection until the whole piece and
/// its two halves agree to `tol` (the same absolute `tol` per piece: halving it would chase
/// rounding noise), with a floor of 8 ulps of the piece's length, at most 44 levels deep.
pub fn reference_length(speed: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64, depth: u32) -> f64 {
    const X: [f64; 5] = [
        0.1488743389816312,
        0.4333953941292472,
        0.6794095682990244,
        0.8650633666889845,
        0.9739065285171717,
    ];
    const W: [f64; 5] = [
        0.2955242247147529,
        0.2692667193099963,
        0.219086362515982,
        0.1494513491505806,
        0.0666713443086881,
    ];
    let gl = |a: f64, b: f64| {
        let (m, h) = ((a + b) / 2.0, (b - a) / 2.0);
        h * X
            .iter()
            .zip(W)
            .map(|(x, w)| w * (speed(m - h * x) + speed(m + h * x)))
            .sum::<f64>()
    };
    let m = (a + b) / 2.0;
    let (whole, left, right) = (gl(a, b), gl(a, m), gl(m, b));
    let floor = 8.0 * f64::EPSILON * (left + right).abs();
    if (whole - left - right).abs() <= tol.max(floor) || depth > 44 {
        left + right
    } else {
        reference_length(speed, a, m, tol, depth + 1)
            + reference_length(speed, m, b, tol, depth + 1)
    }
}
