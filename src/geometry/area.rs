//! Signed area between a planar curve and its chord (Green's theorem on the Bézier polygon).

use glam::DVec2;

use super::bezier::Bez;
use super::Planar;
use crate::math::binomial;
use crate::Curve;

/// The signed area of the closed loop "curve from `b(0)` to `b(1)`, then the chord back",
/// `½∮(x dy − y dx)`, from the Bézier polygon `V₀…Vₙ`.
///
/// With `Uᵢ = Vᵢ − V₀` (the loop's area does not depend on the origin, and with the origin
/// at `V₀` the chord contributes nothing), `½∫₀¹ (x y′ − y x′) dt = Σ_{i<k} aᵢₖ (Uᵢ × Uₖ)`
/// with `aᵢₖ = ∫₀¹ Bᵢⁿ (Bₖⁿ)′ dt` (the antisymmetric part of the bilinear form, since
/// `aᵢₖ + aₖᵢ = [BᵢBₖ]₀¹ = 0` for `i < k`). By `(Bₖⁿ)′ = n(Bₖ₋₁ⁿ⁻¹ − Bₖⁿ⁻¹)` and the Gram formula
/// `∫ Bᵢᵃ Bⱼᵇ = C(a,i)C(b,j)/((a+b+1)C(a+b,i+j))` (SPEC §9):
///
/// ```text
/// aᵢₖ = ½·C(n,i)·[C(n−1,k−1)/C(2n−1,i+k−1) − C(n−1,k)/C(2n−1,i+k)].
/// ```
///
/// Every binomial is an exact integer in `f64` (`C(47, 23) < 2⁵³`).
pub(crate) fn signed_area_of(b: &Bez<DVec2>) -> f64 {
    let v = b.points();
    let n = v.len() - 1;
    let o = v[0];
    let mut area = 0.0;
    for i in 1..n {
        let ui = v[i] - o;
        let ci = binomial(n, i) as f64;
        for (k, vk) in v.iter().enumerate().skip(i + 1) {
            let uk = *vk - o;
            let w = 0.5
                * ci
                * (binomial(n - 1, k - 1) as f64 / binomial(2 * n - 1, i + k - 1) as f64
                    - binomial(n - 1, k) as f64 / binomial(2 * n - 1, i + k) as f64);
            area += w * (ui.x * uk.y - ui.y * uk.x);
        }
    }
    area
}

impl<P: Planar> Curve<P> {
    /// The signed area of the region bounded by the curve and the straight chord from
    /// `p(1)` back to `p(0)`: `½∫₀¹ (x y′ − y x′) dt + ½(x(1)·y(0) − y(1)·x(0))`, positive when
    /// that loop runs counter-clockwise (a closed curve, `p(1) = p(0)`, gives its enclosed
    /// signed area; self-intersecting loops count each region with its winding number).
    ///
    /// Exact closed form, no quadrature: a bilinear form in the Bézier polygon with rational
    /// weights from the Gram matrix of the Bernstein basis (SPEC §9; the weights are in the
    /// source of `signed_area_of`); computed about `p(0)`, so translating the curve changes
    /// only the rounding.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // The parabola y = x(1 − x/2) on [0, 2], closed by the x axis, runs clockwise.
    /// let c = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(1., 1.), DVec2::new(2., 0.)])?;
    /// assert!((c.signed_area() + 2.0 / 3.0).abs() < 1e-15);
    /// assert!((c.reverse().signed_area() - 2.0 / 3.0).abs() < 1e-15);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn signed_area(&self) -> f64 {
        signed_area_of(&Bez::<_>::from_points(self.bezier_points()))
    }
}
