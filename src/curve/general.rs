use super::{check_t, map_points};
use crate::basis::{Family, MAX_POINTS};
use crate::construction::Construction;
use crate::convert::{from_bezier_unchecked, to_bezier_unchecked};
use crate::error::{check_finite, Error};
use crate::eval::{basis_sum_unchecked, hodograph_into, horner_deriv_unchecked, horner_unchecked};
use crate::point::{Point, Scalar};

/// A curve of any [`Family`] and any degree `1 ≤ n ≤ 24` chosen at run time:
/// `c(t) = Σᵢ Pᵢ fᵢ(t)` over the family's basis functions `fᵢ`.
///
/// Fixed capacity (25 points), no allocation; `Copy`.
///
/// ```
/// use ballcurve::{Curve, Family, glam::DVec2};
/// let pts: Vec<DVec2> = (0..9).map(|i| DVec2::new(i as f64, (i % 2) as f64)).collect();
/// let c = Curve::new(Family::Alpha(0.25), &pts)?;     // degree 8
/// assert_eq!(c.degree(), 8);
/// assert_eq!(c.eval(1.0), pts[8]);
/// let w = Curve::wang_ball(&pts)?;
/// let a0 = Curve::new(Family::Alpha(0.0), &pts)?;
/// approx::assert_abs_diff_eq!(w.eval(0.3).distance(a0.eval(0.3)), 0.0, epsilon = 1e-14);
/// # Ok::<(), ballcurve::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curve<P> {
    family: Family,
    degree: usize,
    points: [P; MAX_POINTS],
    bezier: [P; MAX_POINTS],
    /// Low parts of the Bézier polygon (`V ≈ bezier + bezier_lo` in double-double) and the
    /// bound on `|V − bezier − bezier_lo|` per coordinate, for the compensated evaluation
    /// ([`crate::accurate`]).
    bezier_lo: [P; MAX_POINTS],
    bezier_err: P,
}

impl<P: Point> Curve<P> {
    /// A curve with control points `points` (degree `points.len() − 1`, `1..=24`) in
    /// `family`. Validates the degree, the family's parameter and the points' finiteness.
    pub fn new(family: Family, points: &[P]) -> Result<Self, Error> {
        if points.is_empty() {
            return Err(Error::Length {
                name: "points",
                expected: 2,
                actual: 0,
            });
        }
        family.validate(points.len() - 1)?;
        check_finite("points", points)?;
        Ok(Self::new_unchecked(family, points))
    }

    pub(crate) fn new_unchecked(family: Family, points: &[P]) -> Self {
        let n = points.len() - 1;
        let mut c = Curve {
            family,
            degree: n,
            points: [P::ORIGIN; MAX_POINTS],
            bezier: [P::ORIGIN; MAX_POINTS],
            bezier_lo: [P::ORIGIN; MAX_POINTS],
            bezier_err: P::ORIGIN,
        };
        c.points[..=n].copy_from_slice(points);
        to_bezier_unchecked(family, points, &mut c.bezier[..=n]);
        c.bezier_err = crate::accurate::bezier::residual(
            family,
            points,
            &c.bezier[..=n],
            &mut c.bezier_lo[..=n],
        );
        c
    }

    /// A Bézier curve (Bernstein basis).
    pub fn bezier(points: &[P]) -> Result<Self, Error> {
        Self::new(Family::Bernstein, points)
    }

    /// A Wang-Ball curve.
    pub fn wang_ball(points: &[P]) -> Result<Self, Error> {
        Self::new(Family::WangBall, points)
    }

    /// A Said-Ball curve.
    pub fn said_ball(points: &[P]) -> Result<Self, Error> {
        Self::new(Family::SaidBall, points)
    }

    /// The curve of `family` whose Bézier polygon is `bezier` (`P = V·M⁻¹`).
    pub fn from_bezier(family: Family, bezier: &[P]) -> Result<Self, Error> {
        let mut pts = [P::ORIGIN; MAX_POINTS];
        let k = bezier.len().min(MAX_POINTS);
        if bezier.len() > MAX_POINTS {
            family.validate(bezier.len() - 1)?;
        }
        crate::convert::from_bezier(family, bezier, &mut pts[..k])?;
        check_finite("points", &pts[..k])?;
        Ok(Self::new_unchecked(family, &pts[..k]))
    }

    /// The family.
    #[inline]
    pub fn family(&self) -> Family {
        self.family
    }

    /// The degree `n`.
    #[inline]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The `n + 1` control points.
    #[inline]
    pub fn points(&self) -> &[P] {
        &self.points[..=self.degree]
    }

    /// The equivalent Bézier polygon `V = P·M` (`n + 1` points).
    #[inline]
    pub fn bezier_points(&self) -> &[P] {
        &self.bezier[..=self.degree]
    }

    /// The double-double polygon: the cached polygon, its low parts and their error bound
    /// ([`crate::accurate`]).
    #[inline]
    pub(crate) fn bezier_dd(&self) -> (&[P], &[P], P) {
        let n = self.degree;
        (&self.bezier[..=n], &self.bezier_lo[..=n], self.bezier_err)
    }

    /// The point at `t`: for a Wang-Ball curve the native scheme on the control points
    /// ([`algorithms::eval_wang_ball`](crate::algorithms::eval_wang_ball), `⌊3n/2⌋`
    /// interpolations; measured ~3× faster than Horner at every degree, BENCHMARKS.md), for
    /// every other family Volk–Schumaker on the cached Bézier polygon.
    #[inline]
    pub fn eval(&self, t: P::Scalar) -> P {
        if self.family == Family::WangBall {
            return crate::algorithms::wang_ball_eval_unchecked(self.points(), t);
        }
        horner_unchecked(self.bezier_points(), t)
    }

    /// The point at `t` by the definition `Σ Pᵢ fᵢ(t)` (slower; for cross-checks).
    pub fn eval_basis_sum(&self, t: P::Scalar) -> P {
        basis_sum_unchecked(self.family, self.points(), t)
    }

    /// The first derivative at `t`.
    #[inline]
    pub fn deriv(&self, t: P::Scalar) -> P {
        horner_deriv_unchecked(self.bezier_points(), t)
    }

    /// `out[j] = eval(ts[j])` for every parameter, vectorized and allocation-free
    /// ([`crate::batch`]). Errors with [`Error::Length`] if `out.len() != ts.len()`.
    #[inline]
    pub fn eval_many(&self, ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
        crate::batch::check_batch(ts, out)?;
        crate::batch::eval_many_unchecked::<P, { crate::batch::DYNAMIC }>(
            self.bezier_points(),
            ts,
            out,
        );
        Ok(())
    }

    /// `out[j] = deriv(ts[j])` for every parameter ([`crate::batch`]). Errors with
    /// [`Error::Length`] if `out.len() != ts.len()`.
    #[inline]
    pub fn deriv_many(&self, ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
        crate::batch::check_batch(ts, out)?;
        crate::batch::deriv_many_unchecked::<P, { crate::batch::DYNAMIC }>(
            self.bezier_points(),
            ts,
            out,
        );
        Ok(())
    }

    /// `out[i] = eval(i / (len − 1))` with `len = out.len()`; `len = 1` samples `t = 0`
    /// ([`crate::batch::sample_uniform`]).
    #[inline]
    pub fn sample_uniform(&self, out: &mut [P]) {
        crate::batch::sample_uniform_unchecked::<P, { crate::batch::DYNAMIC }>(
            self.bezier_points(),
            out,
        );
    }

    /// The derivative curve (hodograph) as a Bézier curve of degree `n − 1`; for `n = 1` the
    /// constant derivative as a degree-1 curve with two equal points.
    pub fn hodograph(&self) -> Curve<P> {
        let n = self.degree;
        let mut h = [P::ORIGIN; MAX_POINTS];
        hodograph_into(self.bezier_points(), &mut h);
        if n == 1 {
            h[1] = h[0];
            return Curve::new_unchecked(Family::Bernstein, &h[..2]);
        }
        Curve::new_unchecked(Family::Bernstein, &h[..n])
    }

    /// `c'(0) = n (V1 − V0)`.
    #[inline]
    pub fn start_tangent(&self) -> P {
        self.deriv(P::Scalar::ZERO)
    }

    /// `c'(1) = n (Vn − Vn−1)`.
    #[inline]
    pub fn end_tangent(&self) -> P {
        self.deriv(P::Scalar::ONE)
    }

    /// The same curve traversed backwards: reversed control points, same family (the
    /// bases' symmetry `f_{n−i}(t) = f_i(1 − t)`), so `reverse().eval(t) = eval(1 − t)`.
    pub fn reverse(&self) -> Self {
        let mut p = [P::ORIGIN; MAX_POINTS];
        let n = self.degree;
        for (i, q) in p.iter_mut().enumerate().take(n + 1) {
            *q = self.points[n - i];
        }
        Self::new_unchecked(self.family, &p[..=n])
    }

    /// The curve with `f` applied to every control point. For an affine `f` this is the
    /// image of the curve (affine invariance, paper §2.2). Errors if a result is not finite.
    pub fn transform(&self, f: impl FnMut(P) -> P) -> Result<Self, Error> {
        let mut p = self.points;
        map_points(&mut p[..=self.degree], f)?;
        Ok(Self::new_unchecked(self.family, &p[..=self.degree]))
    }

    /// The same control points with another shape parameter (classic families unchanged).
    pub fn with_parameter(&self, p: f64) -> Result<Self, Error> {
        let f = self.family.with_parameter(p);
        f.validate(self.degree)?;
        Ok(Self::new_unchecked(f, self.points()))
    }

    /// The same curve in another family of the same degree (`P' = V·M'⁻¹`).
    pub fn to_family(&self, family: Family) -> Result<Self, Error> {
        Self::from_bezier(family, self.bezier_points())
    }

    /// The paper's geometric drawing method: the de Casteljau triangle of the Bézier polygon
    /// at `t` (level 0 is `V`, the last level is the curve point).
    pub fn construction(&self, t: P::Scalar) -> Construction<P, 325> {
        Construction::new_unchecked(self.bezier_points(), t)
    }

    /// Splits at `t` into the parts `[0, t]` and `[t, 1]`, each reparametrised to `[0, 1]`,
    /// in the same family and degree. Errors for non-finite `t` or a non-finite result.
    pub fn split(&self, t: P::Scalar) -> Result<(Self, Self), Error> {
        check_t(t)?;
        let c: Construction<P, 325> = self.construction(t);
        let n = self.degree;
        let (mut l, mut r) = ([P::ORIGIN; MAX_POINTS], [P::ORIGIN; MAX_POINTS]);
        c.left(&mut l[..=n]);
        c.right(&mut r[..=n]);
        check_finite("split", &l[..=n])?;
        check_finite("split", &r[..=n])?;
        let (mut pl, mut pr) = ([P::ORIGIN; MAX_POINTS], [P::ORIGIN; MAX_POINTS]);
        from_bezier_unchecked(self.family, &l[..=n], &mut pl[..=n]);
        from_bezier_unchecked(self.family, &r[..=n], &mut pr[..=n]);
        check_finite("split", &pl[..=n])?;
        check_finite("split", &pr[..=n])?;
        Ok((
            Self::new_unchecked(self.family, &pl[..=n]),
            Self::new_unchecked(self.family, &pr[..=n]),
        ))
    }
}
