//! Bending and jerk energy in closed form from the Bézier polygon (SPEC §9).
//!
//! For a Bézier curve of degree `n` with polygon `V₀ … Vₙ`, the `r`-th derivative is the
//! Bézier curve of degree `k = n − r` with points `n!/(n−r)! · ΔʳVᵢ`, so
//!
//! `∫₀¹ u⁽ʳ⁾(t)·v⁽ʳ⁾(t) dt = (n!/(n−r)!)² Σᵢⱼ ΔʳUᵢ·ΔʳVⱼ · Gᵢⱼ`,
//! `Gᵢⱼ = ∫₀¹ Bᵢᵏ Bⱼᵏ = C(k,i) C(k,j) / ((2k+1) C(2k, i+j))` (the Bernstein Gram matrix).
//!
//! Every entry of `G` is one correctly rounded division of two integers that are exact in
//! `f64` (`k ≤ 23`), so the energy is a short dot product with rounding errors of a few ulps
//! of `Σ |Q_ab| |V_a| |V_b|` (`Q = (n!/(n−r)!)² DᵀGD` the matrix of the form, `D` the
//! `r`-th difference operator).

use crate::basis::MAX_POINTS;
use crate::math::binomial;
use crate::point::{Point, Scalar};
use crate::Curve;

/// Which derivative's squared norm is integrated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Energy {
    /// Bending energy `∫₀¹ |p″(t)|² dt`.
    Bending,
    /// Jerk energy `∫₀¹ |p‴(t)|² dt`.
    Jerk,
}

impl Energy {
    /// The order `r` of the derivative (2 for bending, 3 for jerk).
    #[inline]
    pub const fn order(self) -> usize {
        match self {
            Energy::Bending => 2,
            Energy::Jerk => 3,
        }
    }

    /// `∫₀¹ |c⁽ʳ⁾(t)|² dt` of `curve` (0 when the degree is below `r`).
    ///
    /// ```
    /// use ballcurve::{Curve, fit::Energy, glam::DVec2};
    /// // p(t) = (t, t²): p″ = (0, 2), ∫|p″|² = 4.
    /// let c = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(0.5, 0.), DVec2::new(1., 1.)])?;
    /// assert!((Energy::Bending.of(&c) - 4.0).abs() < 1e-14);
    /// assert_eq!(Energy::Jerk.of(&c), 0.0);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn of<P: Point>(self, curve: &Curve<P>) -> f64 {
        let v = curve.bezier_points();
        derivative_inner(v, v, self.order())
    }
}

/// Bending energy `∫₀¹ |p″(t)|² dt = n²(n−1)² Σᵢⱼ Δ²Vᵢ·Δ²Vⱼ Gᵢⱼ` (SPEC §9), exact up to
/// rounding, from the curve's Bézier polygon; 0 for degree 1.
///
/// ```
/// use ballcurve::{fit, AlphaCurve, glam::DVec2};
/// let p = [0., 1., 2., 3., 4., 5., 6.].map(|x| DVec2::new(x, 0.0));
/// // Equally spaced collinear points: a Wang-Ball curve that is a straight line, but not
/// // with uniform speed unless the polygon is the Bézier one; the energy is ≥ 0 and finite.
/// let e = fit::bending_energy(&AlphaCurve::new(p, 0.0)?.to_curve());
/// assert!(e.is_finite() && e >= 0.0);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn bending_energy<P: Point>(curve: &Curve<P>) -> f64 {
    Energy::Bending.of(curve)
}

/// Jerk energy `∫₀¹ |p‴(t)|² dt = (n(n−1)(n−2))² Σᵢⱼ Δ³Vᵢ·Δ³Vⱼ Gᵢⱼ` (Gram matrix of degree
/// `n − 3`); 0 for degree ≤ 2.
pub fn jerk_energy<P: Point>(curve: &Curve<P>) -> f64 {
    Energy::Jerk.of(curve)
}

/// The matrix `Q` of the quadratic form `∫₀¹ u⁽ʳ⁾·v⁽ʳ⁾ dt = Σ_ab Q_ab U_a·V_b` on Bézier
/// polygons of degree `n` (`n + 1` points each), written to `q[..=n][..=n]`:
/// `Q = (n!/(n−r)!)² Dᵀ G D` with `D` the `r`-th difference operator (`(ΔʳV)ᵢ =
/// Σ_p (−1)^(r−p) C(r,p) V_(i+p)`) and `G` the Gram matrix of degree `n − r`. All zero for
/// `n < r`. `n ≤ 24`.
pub(crate) fn energy_matrix(n: usize, r: usize, q: &mut [[f64; MAX_POINTS]; MAX_POINTS]) {
    for row in q.iter_mut().take(n + 1) {
        row[..=n].fill(0.0);
    }
    if n < r {
        return;
    }
    let k = n - r;
    let factor: f64 = (0..r).map(|i| (n - i) as f64).product();
    let factor = factor * factor;
    // Signed difference weights (−1)^(r−p) C(r, p).
    let mut d = [0.0f64; 4];
    for (p, w) in d.iter_mut().enumerate().take(r + 1) {
        let c = binomial(r, p) as f64;
        *w = if (r - p) % 2 == 0 { c } else { -c };
    }
    for i in 0..=k {
        for j in 0..=k {
            let g = (binomial(k, i) * binomial(k, j)) as f64
                / ((2 * k + 1) as u64 * binomial(2 * k, i + j)) as f64;
            let g = g * factor;
            for (p, dp) in d.iter().enumerate().take(r + 1) {
                for (s, ds) in d.iter().enumerate().take(r + 1) {
                    q[i + p][j + s] += dp * ds * g;
                }
            }
        }
    }
}

/// `∫₀¹ u⁽ʳ⁾(t)·v⁽ʳ⁾(t) dt` for two Bézier polygons of the same degree (`r ≤ 3`).
pub(crate) fn derivative_inner<P: Point>(u: &[P], v: &[P], r: usize) -> f64 {
    inner_and_scale(u, v, r).0
}

/// [`derivative_inner`] and `DIM · Σ_ab |Q_ab| ‖U_a‖∞ ‖V_b‖∞ ≥ Σ_ab |Q_ab| |U_a·V_b|`, the
/// magnitude against which it rounds (used to tell a zero form from rounding noise).
pub(crate) fn inner_and_scale<P: Point>(u: &[P], v: &[P], r: usize) -> (f64, f64) {
    let n = u.len().saturating_sub(1);
    if u.is_empty() || n < r || u.len() != v.len() {
        return (0.0, 0.0);
    }
    let mut q = [[0.0f64; MAX_POINTS]; MAX_POINTS];
    energy_matrix(n, r, &mut q);
    let (mut acc, mut scale) = (0.0, 0.0);
    for (a, ua) in u.iter().enumerate() {
        for (b, vb) in v.iter().enumerate() {
            acc += q[a][b] * dot(*ua, *vb);
            scale += q[a][b].abs() * ua.max_abs().to_f64() * vb.max_abs().to_f64();
        }
    }
    (acc, scale * P::DIM as f64)
}

/// The Euclidean dot product of two points' coordinates, in `f64`.
#[inline]
pub(crate) fn dot<P: Point>(a: P, b: P) -> f64 {
    (0..P::DIM)
        .map(|k| a.coord(k).to_f64() * b.coord(k).to_f64())
        .sum()
}
