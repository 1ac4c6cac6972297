//! Curvature `κ(t)`: signed in the plane, unsigned in space.

use super::bezier::Bez;
use super::{GeoPoint, Vector};
use crate::Curve;

impl<P: GeoPoint> Curve<P> {
    /// The curvature at `t`: `κ = (x′y″ − y′x″)/|p′|³` in 2D (signed: positive where the
    /// curve turns counter-clockwise), `κ = |p′ × p″|/|p′|³ ≥ 0` in 3D.
    ///
    /// `p′`, `p″` come from the hodographs of the Bézier polygon (`n·ΔVᵢ`, `n(n−1)·Δ²Vᵢ`), in
    /// `f64` for every point type. Where the curve stops (`p′(t) = 0`: a cusp, coincident
    /// control points, a zero-length curve) the curvature is undefined and the result is
    /// **NaN**; arbitrarily close to such a point it is finite and large. `t` outside
    /// `[0, 1]` evaluates the polynomial continuation; a NaN `t` gives NaN.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::{DVec2, DVec3}};
    /// // p = (t, t²) (quadratic Bézier): κ(0) = 2.
    /// let c = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(0.5, 0.), DVec2::new(1., 1.)])?;
    /// assert!((c.curvature(0.0) - 2.0).abs() < 1e-14);
    /// assert!((c.reverse().curvature(1.0) + 2.0).abs() < 1e-14); // the other way: clockwise
    /// // A cusp: p′(½) = 0.
    /// let cusp = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(1., 1.), DVec2::new(0., 1.), DVec2::new(1., 0.)])?;
    /// assert!(cusp.curvature(0.5).is_nan());
    /// let s = Curve::bezier(&[DVec3::ZERO, DVec3::new(0.5, 0., 0.), DVec3::new(1., 0., 1.)])?;
    /// assert!((s.curvature(0.0) - 2.0).abs() < 1e-14);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn curvature(&self, t: f64) -> f64 {
        // Inlined (in `compact` builds these two are compiled once, a call each).
        let h = Bez::<_>::from_points_inline(self.bezier_points()).hodograph_inline();
        let d1 = h.eval(t);
        let d2 = h.hodograph_inline().eval(t);
        let speed = d1.length();
        d1.curvature_cross(d2) / (speed * speed * speed)
    }
}
