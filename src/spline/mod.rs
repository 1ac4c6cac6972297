//! Splines: sequences of curves of one family and degree, each with its own shape parameter,
//! joined with a chosen continuity on a knot vector (feature `std`).
//!
//! A [`Spline`] with segments `c₀ … c_(k−1)` and knots `u₀ < u₁ < … < u_k` (default
//! `0, 1, …, k`) is `s(u) = cᵢ((u − uᵢ)/hᵢ)` on `[uᵢ, uᵢ₊₁]`, `hᵢ = uᵢ₊₁ − uᵢ`; derivatives are
//! with respect to the global parameter `u` (`s′ = cᵢ′/hᵢ`, `s″ = cᵢ″/hᵢ²`).
//!
//! **Continuity** ([`Continuity`]) is checked at every join by [`Spline::new`] with the
//! closed-form end derivatives of each family and degree (SPEC §9; table in the private
//! `ends` module, reproduced here): at `t = 0`, `p′(0) = a(b₁ − b₀)` with
//! `a = n` (Bernstein), `2` (Wang-Ball), `m + 1` (Said-Ball), `2 + (m−1)α` (α family),
//! `(m+1) + (n−m−1)β` (β family), `m = ⌊n/2⌋`; `p″(0)` is `n(n−1)(b₀ − 2b₁ + b₂)`
//! (Bernstein), `2b₀ − 12b₁ + 8b₂ + 2bₙ` (Wang-Ball, `n ≥ 4`: the far end point enters),
//! `(m+1)[m b₀ − 2(m+1) b₁ + (m+2) b₂]` (Said-Ball, `n ≥ 4`), `2b₀ − 8b₁ + 4b₂ + 2b₃` (both,
//! `n = 3`), blended like the bases; at `t = 1` mirror the indices and negate `p′`.
//!
//! A join of `P` (end) to `Q` (start) is accepted when, with `‖·‖` the ∞-norm and
//! [`JOIN_TOLERANCE`] `= 10⁻¹²`:
//! - G⁰: `‖Q(0) − P(1)‖ ≤ tol · S`, `S` the largest control-point coordinate of both segments;
//! - C¹: `‖Q′(0)/h_Q − P′(1)/h_P‖ ≤ tol · (M_P + M_Q)`, `M` the magnitude of the sum forming
//!   each derivative (`a(‖b₁‖ + ‖b₀‖)/h`), i.e. relative to the rounding scale of the formula;
//! - G¹: unit tangents equal, `‖T_Q − T_P‖ ≤ tol · (M_P/‖P′‖ + M_Q/‖Q′‖)` (a zero tangent
//!   fails);
//! - C²: C¹ and `‖Q″(0)/h_Q² − P″(1)/h_P²‖ ≤ tol · (M″_P + M″_Q)`, `M″ = Σ|cᵢ|‖bᵢ‖/h²`;
//! - G²: G¹ and equal curvature vectors `κ = (p″ − (p″·T)T)/|p′|²`, relative to
//!   `M″/|p′|² + 2|κ| M/|p′|` at both sides.
//!
//! Higher continuity implies the lower ones (`C² ⇒ G² ⇒ G¹`, `C² ⇒ C¹ ⇒ G¹ ⇒ G⁰`).
//!
//! **Local tension**: [`Spline::set_parameter`] changes one segment's shape parameter and
//! moves that segment's inner control points so that its end derivatives — and with them the
//! requested continuity — stay as they were (`b₁`, `bₙ₋₁` for G¹/C¹; also `b₂`, `bₙ₋₂` for
//! G²/C²).

mod continuity;
mod ends;
mod geometry;
mod interpolate;
mod tension;

pub use continuity::JOIN_TOLERANCE;
pub use ends::{derivatives_at_end, derivatives_at_start};
pub use interpolate::Ends;

use core::mem::discriminant;

use crate::basis::MAX_POINTS;
use crate::error::{check_finite, Error};
use crate::eval::horner_unchecked;
use crate::point::{Point, Scalar};
use crate::Curve;

/// The continuity required at the joins of a [`Spline`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Continuity {
    /// Positions meet.
    G0,
    /// Unit tangents agree (tangent lengths may differ).
    G1,
    /// First derivatives agree (with respect to the global parameter).
    C1,
    /// G¹ and the curvature vectors agree.
    G2,
    /// First and second derivatives agree.
    C2,
}

impl Continuity {
    /// `"G0"`, `"G1"`, `"C1"`, `"G2"`, `"C2"`.
    pub fn name(self) -> &'static str {
        match self {
            Continuity::G0 => "G0",
            Continuity::G1 => "G1",
            Continuity::C1 => "C1",
            Continuity::G2 => "G2",
            Continuity::C2 => "C2",
        }
    }
}

/// A sequence of curves of one family and degree (module docs).
///
/// ```
/// use ballcurve::{Curve, Family, glam::DVec2, spline::{Continuity, Spline}};
/// let a = [(0., 0.), (1., 1.), (2., 1.), (3., 0.)].map(|(x, y)| DVec2::new(x, y));
/// let b = [(3., 0.), (4., -1.), (5., -1.), (6., 0.)].map(|(x, y)| DVec2::new(x, y));
/// let s = Spline::new(
///     vec![Curve::new(Family::Alpha(0.5), &a)?, Curve::new(Family::Alpha(0.2), &b)?],
///     Continuity::C1,
/// )?;
/// assert_eq!(s.eval(1.0), DVec2::new(3.0, 0.0));
/// assert!((s.deriv(1.0 - 1e-9) - s.deriv(1.0)).length() < 1e-6);
/// # Ok::<(), ballcurve::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Spline<P> {
    segments: Vec<Curve<P>>,
    knots: Vec<f64>,
    continuity: Continuity,
    closed: bool,
}

impl<P: Point> Spline<P> {
    /// An open spline of `segments` on the knots `0, 1, …, k`; checks that all segments
    /// share degree and family (the parameters may differ) and the continuity at every join.
    pub fn new(segments: Vec<Curve<P>>, continuity: Continuity) -> Result<Self, Error> {
        let knots = (0..=segments.len()).map(|i| i as f64).collect();
        Self::build(segments, knots, continuity, false)
    }

    /// An open spline on the given knots (`segments.len() + 1` finite, strictly increasing).
    pub fn with_knots(
        segments: Vec<Curve<P>>,
        knots: Vec<f64>,
        continuity: Continuity,
    ) -> Result<Self, Error> {
        Self::build(segments, knots, continuity, false)
    }

    /// A closed spline on the knots `0, 1, …, k`: also the last segment's end joins the
    /// first segment's start with `continuity`.
    pub fn closed(segments: Vec<Curve<P>>, continuity: Continuity) -> Result<Self, Error> {
        let knots = (0..=segments.len()).map(|i| i as f64).collect();
        Self::build(segments, knots, continuity, true)
    }

    fn build(
        segments: Vec<Curve<P>>,
        knots: Vec<f64>,
        continuity: Continuity,
        closed: bool,
    ) -> Result<Self, Error> {
        let first = segments.first().ok_or(Error::Length {
            name: "segments",
            expected: 1,
            actual: 0,
        })?;
        for (index, s) in segments.iter().enumerate() {
            if s.degree() != first.degree() {
                return Err(Error::Mismatch {
                    name: "segments",
                    index,
                    what: "degree",
                });
            }
            if discriminant(&s.family()) != discriminant(&first.family()) {
                return Err(Error::Mismatch {
                    name: "segments",
                    index,
                    what: "family",
                });
            }
        }
        crate::error::check_len("knots", segments.len() + 1, knots.len())?;
        if let Some(index) = knots.iter().position(|k| !k.is_finite()) {
            return Err(Error::NonFinite {
                name: "knots",
                index,
            });
        }
        if let Some(w) = knots.windows(2).find(|w| w[1].is_nan() || w[1] <= w[0]) {
            return Err(Error::Range {
                name: "knots",
                value: w[1],
                allowed: "strictly increasing knots",
            });
        }
        let s = Spline {
            segments,
            knots,
            continuity,
            closed,
        };
        s.check(continuity)?;
        Ok(s)
    }

    /// A spline whose joins are known to have `continuity` by construction.
    pub(crate) fn new_unchecked(
        segments: Vec<Curve<P>>,
        knots: Vec<f64>,
        continuity: Continuity,
        closed: bool,
    ) -> Self {
        Spline {
            segments,
            knots,
            continuity,
            closed,
        }
    }

    /// Checks `continuity` at every join (and the closing join of a closed spline) with the
    /// tolerances of the module docs; [`Error::Continuity`] names the first failing join.
    pub fn check(&self, continuity: Continuity) -> Result<(), Error> {
        for join in 0..self.joins() {
            let mismatch = self.join_mismatch(join, continuity);
            if mismatch.is_nan() || mismatch > JOIN_TOLERANCE {
                return Err(Error::Continuity {
                    join,
                    continuity: continuity.name(),
                    mismatch,
                    tolerance: JOIN_TOLERANCE,
                });
            }
        }
        Ok(())
    }

    /// The number of joins: `k − 1` (open) or `k` (closed).
    pub fn joins(&self) -> usize {
        if self.closed {
            self.segments.len()
        } else {
            self.segments.len() - 1
        }
    }

    /// The relative mismatch of `continuity` at join `join` (between segment `join` and the
    /// next, cyclically for a closed spline), as defined in the module docs (∞ for a zero
    /// tangent under G¹/G²; 0 for an out-of-range join).
    pub fn join_mismatch(&self, join: usize, continuity: Continuity) -> f64 {
        if join >= self.joins() {
            return 0.0;
        }
        let k = self.segments.len();
        let next = (join + 1) % k;
        continuity::mismatch(
            &self.segments[join],
            self.interval_length(join),
            &self.segments[next],
            self.interval_length(next),
            continuity,
        )
    }

    /// The segments.
    #[inline]
    pub fn segments(&self) -> &[Curve<P>] {
        &self.segments
    }

    /// Segment `i`, if there is one.
    #[inline]
    pub fn segment(&self, i: usize) -> Option<&Curve<P>> {
        self.segments.get(i)
    }

    /// The number of segments `k`.
    #[inline]
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Always `false`: a spline has at least one segment.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The knots `u₀ < … < u_k`.
    #[inline]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The continuity the spline was built with (kept by [`Spline::set_parameter`]).
    #[inline]
    pub fn continuity(&self) -> Continuity {
        self.continuity
    }

    /// Whether the last segment joins the first.
    #[inline]
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The degree shared by all segments.
    #[inline]
    pub fn degree(&self) -> usize {
        self.segments[0].degree()
    }

    fn interval_length(&self, i: usize) -> f64 {
        self.knots[i + 1] - self.knots[i]
    }

    /// The segment index `i` and local parameter `t = (u − uᵢ)/hᵢ` of the global parameter
    /// `u`: `uᵢ ≤ u < uᵢ₊₁` (the last segment also takes `u = u_k`); before `u₀` and after
    /// `u_k` the first and last segments are extrapolated.
    pub fn locate(&self, u: f64) -> (usize, f64) {
        let k = self.segments.len();
        let i = self.knots[1..k].partition_point(|&x| x <= u);
        (i, (u - self.knots[i]) / self.interval_length(i))
    }

    /// The point `s(u)`.
    pub fn eval(&self, u: f64) -> P {
        let (i, t) = self.locate(u);
        self.segments[i].eval(P::Scalar::from_f64(t))
    }

    /// The first derivative `ds/du = cᵢ′(t)/hᵢ`.
    pub fn deriv(&self, u: f64) -> P {
        let (i, t) = self.locate(u);
        self.segments[i].deriv(P::Scalar::from_f64(t))
            * P::Scalar::from_f64(1.0 / self.interval_length(i))
    }

    /// The second derivative `d²s/du² = cᵢ″(t)/hᵢ²`.
    pub fn second_deriv(&self, u: f64) -> P {
        let (i, t) = self.locate(u);
        let h = self.interval_length(i);
        second_derivative(self.segments[i].bezier_points(), P::Scalar::from_f64(t))
            * P::Scalar::from_f64(1.0 / (h * h))
    }

    /// Splits at `u` (strictly between the first and last knot) into the parts before and
    /// after it, with the knots kept; a segment containing `u` is split with
    /// [`Curve::split`]. Both parts are open splines with the same continuity.
    pub fn split(&self, u: f64) -> Result<(Self, Self), Error> {
        let k = self.segments.len();
        if !(u > self.knots[0] && u < self.knots[k]) {
            return Err(Error::Range {
                name: "u",
                value: u,
                allowed: "strictly between the first and the last knot",
            });
        }
        let (i, t) = self.locate(u);
        let (mut left, mut right) = (self.segments[..i].to_vec(), Vec::new());
        let (mut lk, mut rk) = (self.knots[..=i].to_vec(), vec![u]);
        if t > 0.0 {
            let (a, b) = self.segments[i].split(P::Scalar::from_f64(t))?;
            left.push(a);
            lk.push(u);
            right.push(b);
        } else {
            right.push(self.segments[i]);
        }
        right.extend_from_slice(&self.segments[i + 1..]);
        rk.extend_from_slice(&self.knots[i + 1..]);
        let c = self.continuity;
        Ok((
            Spline::new_unchecked(left, lk, c, false),
            Spline::new_unchecked(right, rk, c, false),
        ))
    }
}

/// `p″(t) = n(n−1) Σ Δ²Vᵢ B^(n−2)_i(t)` of a Bézier polygon (0 for degree 1).
fn second_derivative<P: Point>(bezier: &[P], t: P::Scalar) -> P {
    let n = bezier.len() - 1;
    if n < 2 {
        return P::ORIGIN;
    }
    let mut d = [P::ORIGIN; MAX_POINTS];
    let f = P::Scalar::from_f64((n * (n - 1)) as f64);
    for i in 0..=n - 2 {
        d[i] = (bezier[i + 2] - bezier[i + 1] * P::Scalar::from_f64(2.0) + bezier[i]) * f;
    }
    horner_unchecked(&d[..=n - 2], t)
}

/// Checks interpolation data: at least `min` points, all finite, no point equal to its
/// predecessor.
pub(crate) fn check_data<P: Point>(
    name: &'static str,
    data: &[P],
    min: usize,
) -> Result<(), Error> {
    if data.len() < min {
        return Err(Error::Length {
            name,
            expected: min,
            actual: data.len(),
        });
    }
    check_finite(name, data)?;
    if let Some(i) = data.windows(2).position(|w| w[0] == w[1]) {
        return Err(Error::Repeated { name, index: i + 1 });
    }
    Ok(())
}
