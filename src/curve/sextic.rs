use super::{check_t, map_points, Curve};
use crate::basis::Family;
use crate::construction::{
    alpha_geometry, beta_geometry, AlphaGeometry, BetaGeometry, Construction,
};
use crate::convert::{from_bezier_unchecked, to_bezier_unchecked};
use crate::error::{check_finite, Error};
use crate::eval::{basis_sum_unchecked, horner_deriv_unchecked, horner_unchecked};
use crate::point::{Point, Scalar};

macro_rules! sextic_curve {
    ($(#[$doc:meta])* $name:ident, $variant:ident, $param:ident, $with:ident, $set:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name<P> {
            points: [P; 7],
            $param: f64,
            bezier: [P; 7],
            /// Low parts of the Bézier polygon and their error bound (compensated
            /// evaluation, [`crate::accurate`]).
            bezier_lo: [P; 7],
            bezier_err: P,
        }

        impl<P: Point> $name<P> {
            /// A curve from seven control points; validates the parameter (admissible interval
            /// for degree 6) and that every point is finite.
            pub fn new(points: [P; 7], $param: f64) -> Result<Self, Error> {
                Family::$variant($param).validate(6)?;
                check_finite("points", &points)?;
                Ok(Self::new_unchecked(points, $param))
            }

            fn new_unchecked(points: [P; 7], $param: f64) -> Self {
                let mut bezier = [P::ORIGIN; 7];
                let family = Family::$variant($param);
                to_bezier_unchecked(family, &points, &mut bezier);
                let mut bezier_lo = [P::ORIGIN; 7];
                let bezier_err =
                    crate::accurate::bezier::residual(family, &points, &bezier, &mut bezier_lo);
                Self { points, $param, bezier, bezier_lo, bezier_err }
            }

            /// The curve whose equivalent Bézier polygon is `bezier` (`P = V·M⁻¹`).
            pub fn from_bezier(bezier: [P; 7], $param: f64) -> Result<Self, Error> {
                let mut points = [P::ORIGIN; 7];
                crate::convert::from_bezier(Family::$variant($param), &bezier, &mut points)?;
                check_finite("points", &points)?;
                Ok(Self::new_unchecked(points, $param))
            }

            /// The seven control points.
            #[inline]
            pub fn points(&self) -> &[P; 7] {
                &self.points
            }

            /// The shape parameter.
            #[inline]
            pub fn $param(&self) -> f64 {
                self.$param
            }

            /// The degree-generic family of this curve.
            #[inline]
            pub fn family(&self) -> Family {
                Family::$variant(self.$param)
            }

            /// The same control points with another shape parameter.
            pub fn $with(&self, $param: f64) -> Result<Self, Error> {
                Family::$variant($param).validate(6)?;
                Ok(Self::new_unchecked(self.points, $param))
            }

            /// Changes the shape parameter in place, keeping the control points.
            /// On error the curve is unchanged.
            pub fn $set(&mut self, $param: f64) -> Result<(), Error> {
                *self = self.$with($param)?;
                Ok(())
            }

            /// The equivalent Bézier polygon `V = P·M` (cached at construction).
            #[inline]
            pub fn to_bezier(&self) -> [P; 7] {
                self.bezier
            }

            /// The double-double polygon: the cached polygon, its low parts and their error
            /// bound ([`crate::accurate`]).
            #[inline]
            pub(crate) fn bezier_dd(&self) -> (&[P], &[P], P) {
                (&self.bezier, &self.bezier_lo, self.bezier_err)
            }

            /// The point at `t`: Volk–Schumaker Horner on the cached Bézier polygon.
            #[inline]
            pub fn eval(&self, t: P::Scalar) -> P {
                horner_unchecked(&self.bezier, t)
            }

            /// The point at `t` by the definition `Σ Pᵢ fᵢ(t)` (slower; for cross-checks).
            pub fn eval_basis_sum(&self, t: P::Scalar) -> P {
                basis_sum_unchecked(self.family(), &self.points, t)
            }

            /// The first derivative at `t`.
            #[inline]
            pub fn deriv(&self, t: P::Scalar) -> P {
                horner_deriv_unchecked(&self.bezier, t)
            }

            /// `out[j] = eval(ts[j])` for every parameter, vectorized and allocation-free
            /// ([`crate::batch`]). Errors with [`Error::Length`] if `out.len() != ts.len()`.
            #[inline]
            pub fn eval_many(&self, ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
                crate::batch::check_batch(ts, out)?;
                crate::batch::eval_many_unchecked::<P, { crate::batch::SEXTIC }>(
                    &self.bezier, ts, out,
                );
                Ok(())
            }

            /// `out[j] = deriv(ts[j])` for every parameter ([`crate::batch`]). Errors with
            /// [`Error::Length`] if `out.len() != ts.len()`.
            #[inline]
            pub fn deriv_many(&self, ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
                crate::batch::check_batch(ts, out)?;
                crate::batch::deriv_many_unchecked::<P, { crate::batch::QUINTIC }>(
                    &self.bezier, ts, out,
                );
                Ok(())
            }

            /// `out[i] = eval(i / (len − 1))` with `len = out.len()`; `len = 1` samples
            /// `t = 0` ([`crate::batch::sample_uniform`]).
            #[inline]
            pub fn sample_uniform(&self, out: &mut [P]) {
                crate::batch::sample_uniform_unchecked::<P, { crate::batch::SEXTIC }>(
                    &self.bezier, out,
                );
            }

            /// The derivative curve (hodograph) as a quintic Bézier curve.
            pub fn hodograph(&self) -> Curve<P> {
                Curve::new_unchecked(Family::Bernstein, &self.bezier).hodograph()
            }

            /// The start tangent `p'(0)` (paper §2.2: `(2α+2)(P1 − P0)`; §3.2: `(2β+4)(Q1 − Q0)`).
            #[inline]
            pub fn start_tangent(&self) -> P {
                self.deriv(P::Scalar::ZERO)
            }

            /// The end tangent `p'(1)` (`(2α+2)(P6 − P5)`, `(2β+4)(Q6 − Q5)`).
            #[inline]
            pub fn end_tangent(&self) -> P {
                self.deriv(P::Scalar::ONE)
            }

            /// The reversed curve: control points `P6 … P0`, `reverse().eval(t) = eval(1 − t)`
            /// (the paper's symmetry property).
            pub fn reverse(&self) -> Self {
                let mut p = self.points;
                p.reverse();
                Self::new_unchecked(p, self.$param)
            }

            /// `f` applied to every control point (affine invariance). Errors if a result is
            /// not finite.
            pub fn transform(&self, f: impl FnMut(P) -> P) -> Result<Self, Error> {
                let mut p = self.points;
                map_points(&mut p, f)?;
                Ok(Self::new_unchecked(p, self.$param))
            }

            /// The same curve as a runtime-degree [`Curve`].
            pub fn to_curve(&self) -> Curve<P> {
                Curve::new_unchecked(self.family(), &self.points)
            }

            /// The geometric drawing method (paper §2.5, §3.5, Figures 3 and 6): the 28 points
            /// of the de Casteljau triangle of `V` at `t`.
            pub fn construction(&self, t: P::Scalar) -> Construction<P, 28> {
                Construction::new_unchecked(&self.bezier, t)
            }

            /// Splits at `t` into two curves of the same family, parameter and degree covering
            /// `[0, t]` and `[t, 1]`. Errors for non-finite `t` or a non-finite result.
            pub fn split(&self, t: P::Scalar) -> Result<(Self, Self), Error> {
                check_t(t)?;
                let c = self.construction(t);
                let (mut l, mut r) = ([P::ORIGIN; 7], [P::ORIGIN; 7]);
                c.left(&mut l);
                c.right(&mut r);
                let (mut pl, mut pr) = ([P::ORIGIN; 7], [P::ORIGIN; 7]);
                from_bezier_unchecked(self.family(), &l, &mut pl);
                from_bezier_unchecked(self.family(), &r, &mut pr);
                check_finite("split", &pl)?;
                check_finite("split", &pr)?;
                Ok((Self::new_unchecked(pl, self.$param), Self::new_unchecked(pr, self.$param)))
            }
        }
    };
}

sextic_curve!(
    /// The paper's α-B curve `p(t) = Σ Pᵢ bᵢ,₆(t)` (Definition 2, eq. 2), `α ∈ (−2/3, 1]`.
    ///
    /// `α = 0` is the sextic Wang-Ball curve, `α = 1` the Said-Ball curve; as `α` grows the
    /// curve approaches its control polygon (paper §2.4).
    ///
    /// ```
    /// use ballcurve::{AlphaCurve, glam::DVec2};
    /// let p = [0., 1., 2., 3., 4., 5., 6.].map(|x| DVec2::new(x, x * x));
    /// let c = AlphaCurve::new(p, 0.25)?;
    /// // p'(0) = (2α + 2)(P1 − P0)
    /// approx::assert_abs_diff_eq!(c.start_tangent().distance(2.5 * (p[1] - p[0])), 0.0, epsilon = 1e-13);
    /// let v = c.to_bezier();                                  // V = P·M(α), eq. 6
    /// approx::assert_abs_diff_eq!(v[1].distance(((4.0 - 0.5) * p[0] + (2.0 + 0.5) * p[1]) / 6.0), 0.0, epsilon = 1e-15);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    AlphaCurve,
    Alpha,
    alpha,
    with_alpha,
    set_alpha
);

sextic_curve!(
    /// The paper's β-B curve `q(t) = Σ Qᵢ cᵢ,₆(t)` (Definition 4, eq. 10), `β ∈ (−2, 1]`.
    ///
    /// `β = 0` is the sextic Said-Ball curve, `β = 1` the Bézier curve.
    ///
    /// ```
    /// use ballcurve::{BetaCurve, glam::DVec2};
    /// let q = [0., 1., 2., 3., 4., 5., 6.].map(|x| DVec2::new(x, -x));
    /// let c = BetaCurve::new(q, 1.0)?;
    /// assert_eq!(c.to_bezier(), q);                           // β = 1: Bézier
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    BetaCurve,
    Beta,
    beta,
    with_beta,
    set_beta
);

impl<P: Point> AlphaCurve<P> {
    /// The geometric meaning of `α` for this polygon (paper §2.3, Figure 1).
    pub fn geometry(&self) -> AlphaGeometry<P> {
        alpha_geometry(&self.points, self.alpha)
    }
}

impl<P: Point> BetaCurve<P> {
    /// The geometric meaning of `β` for this polygon (paper §3.3, Figure 4).
    pub fn geometry(&self) -> BetaGeometry<P> {
        beta_geometry(&self.points, self.beta)
    }
}
