//! The exactly optimal shape parameter for fixed control points (SPEC §9).
//!
//! Both families are affine in their parameter ([`Family::blend`]): with the control points
//! fixed, `p_α = K₀ + α·(K₁ − K₀)` where `K₀`, `K₁` are the two blended classic curves of the
//! same points (α: `K₀` Wang-Ball, `K₁` Said-Ball; β: Said-Ball and Bézier). Write
//! `W = K₀`, `D = K₁ − K₀` (as Bézier polygons). Then every quadratic objective is a quadratic
//! in the parameter with a closed-form minimizer:
//!
//! - energy ([`Energy`]): `E(α) = A + 2Bα + Cα²`, `B = ⟨W⁽ʳ⁾, D⁽ʳ⁾⟩`, `C = ⟨D⁽ʳ⁾, D⁽ʳ⁾⟩`
//!   (`⟨·,·⟩` the `L²[0,1]` inner product, computed by the Gram formula of
//!   [`energy`](super::energy)), vertex `α* = −B/C`;
//! - least squares to samples `(tⱼ, qⱼ)`: `α* = Σⱼ (qⱼ − W(tⱼ))·D(tⱼ) / Σⱼ |D(tⱼ)|²`.
//!
//! **Restriction to the admissible interval** `(lo, 1]` ([`crate::domain`]); the objective is
//! a convex parabola (`C ≥ 0`), so:
//! - vertex inside: the vertex;
//! - vertex above 1: `1` (the closed upper end is the constrained minimizer);
//! - vertex at or below the *open* lower end: the infimum over `(lo, 1]` is approached as the
//!   parameter tends to `lo` but never attained, and every admissible value has a better one
//!   closer to `lo`. There is no minimizer to return, so the call fails with
//!   [`Error::NoOptimum`] carrying the vertex (`vertex: Some(v)`); a caller who wants a usable
//!   value can take any admissible parameter near the end, knowing that the curve degenerates
//!   there (the conversion matrix is singular at `lo`).
//! - objective independent of the parameter (`C = 0`, e.g. α for `n ≤ 3` where Wang-Ball and
//!   Said-Ball coincide, or samples where `D` vanishes): [`Error::NoOptimum`] with
//!   `vertex: None`. "Independent" means `C ≤ 10⁻¹² · Σ|Q_ab| ‖D_a‖ ‖D_b‖`, below which `C` is
//!   rounding noise of that sum.
//!
//! The `family` argument selects α or β; its parameter **value is ignored** (the points alone
//! determine the optimum). Classic families have no parameter: [`Error::Unsupported`] naming
//! `family`.

use super::energy::{derivative_inner, dot, inner_and_scale};
use super::Energy;
use crate::basis::{check_degree, Family, MAX_POINTS};
use crate::convert::to_bezier_unchecked;
use crate::domain::{self, Interval};
use crate::error::{check_finite, Error};
use crate::eval::horner_unchecked;
use crate::point::{Point, Scalar};
use crate::{AlphaCurve, BetaCurve, Curve};

/// Relative size below which a quadratic coefficient counts as zero (see module docs).
const DEGENERATE: f64 = 1e-12;

/// The parameter's dependence on the points: Bézier polygons of `W = K₀` and `D = K₁ − K₀`.
struct Affine<P> {
    name: &'static str,
    degree: usize,
    interval: Interval,
    base: [P; MAX_POINTS],
    diff: [P; MAX_POINTS],
}

impl<P: Point> Affine<P> {
    fn new(family: Family, points: &[P]) -> Result<Self, Error> {
        let (name, interval_of): (_, fn(usize) -> Interval) = match family {
            Family::Alpha(_) => ("alpha", domain::alpha),
            Family::Beta(_) => ("beta", domain::beta),
            f => {
                return Err(Error::Unsupported {
                    name: "family",
                    given: f.name(),
                    allowed: "Family::Alpha(_) or Family::Beta(_) (the value is ignored)",
                })
            }
        };
        if points.is_empty() {
            return Err(Error::Length {
                name: "points",
                expected: 2,
                actual: 0,
            });
        }
        let n = points.len() - 1;
        check_degree(n)?;
        check_finite("points", points)?;
        let [(_, k0), (_, k1)] = family.blend();
        let mut base = [P::ORIGIN; MAX_POINTS];
        let mut other = [P::ORIGIN; MAX_POINTS];
        to_bezier_unchecked(k0.into(), points, &mut base[..=n]);
        to_bezier_unchecked(k1.into(), points, &mut other[..=n]);
        let mut diff = [P::ORIGIN; MAX_POINTS];
        for i in 0..=n {
            diff[i] = other[i] - base[i];
        }
        Ok(Affine {
            name,
            degree: n,
            interval: interval_of(n),
            base,
            diff,
        })
    }

    fn base(&self) -> &[P] {
        &self.base[..=self.degree]
    }

    fn diff(&self) -> &[P] {
        &self.diff[..=self.degree]
    }

    /// The minimizer of `c·x² + 2b·x + const` over the admissible interval (module docs).
    fn restrict(&self, b: f64, c: f64, c_scale: f64) -> Result<f64, Error> {
        let no_optimum = |vertex| Error::NoOptimum {
            name: self.name,
            degree: self.degree,
            vertex,
            interval: self.interval,
        };
        if c.is_nan() || c <= DEGENERATE * c_scale {
            return Err(no_optimum(None));
        }
        let v = -b / c;
        if !v.is_finite() {
            return Err(no_optimum(None));
        }
        if self.interval.contains(v) {
            Ok(v)
        } else if v > self.interval.hi_f64() {
            Ok(self.interval.hi_f64())
        } else {
            Err(no_optimum(Some(v)))
        }
    }
}

/// The parameter of `family` (α or β; degree `points.len() − 1`) minimizing `energy` for the
/// fixed control points `points`: the vertex `−B/C` of `E = A + 2Bα + Cα²`, restricted to the
/// admissible interval (module docs for the ends and the degenerate case).
///
/// ```
/// use ballcurve::{fit::{self, Energy}, AlphaCurve, Family, glam::DVec2};
/// let p = [(0., 0.), (1., 2.), (2., 0.), (3., 2.), (4., 0.), (5., 2.), (6., 0.)]
///     .map(|(x, y)| DVec2::new(x, y));
/// let a = fit::min_energy_parameter(Family::Alpha(0.0), &p, Energy::Bending)?;
/// let e = |a: f64| fit::bending_energy(&AlphaCurve::new(p, a).unwrap().to_curve());
/// assert!(e(a) <= e(a + 1e-3) && e(a) <= e(a - 1e-3));
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn min_energy_parameter<P: Point>(
    family: Family,
    points: &[P],
    energy: Energy,
) -> Result<f64, Error> {
    let f = Affine::new(family, points)?;
    let r = energy.order();
    let b = derivative_inner(f.base(), f.diff(), r);
    let (c, c_scale) = inner_and_scale(f.diff(), f.diff(), r);
    f.restrict(b, c, c_scale)
}

/// The least-squares parameter of `family` (α or β) for the fixed control points `points` and
/// target samples `(tⱼ, qⱼ)`: minimizes `Σⱼ |p(tⱼ) − qⱼ|²`, closed form
/// `α* = Σⱼ (qⱼ − W(tⱼ))·D(tⱼ) / Σⱼ |D(tⱼ)|²`, restricted like [`min_energy_parameter`].
/// Samples must be finite and at least one.
///
/// ```
/// use ballcurve::{fit, BetaCurve, Family, glam::DVec2};
/// let q = [(0., 0.), (1., 3.), (2., 1.), (3., 3.), (4., 1.), (5., 3.), (6., 0.)]
///     .map(|(x, y)| DVec2::new(x, y));
/// let target = BetaCurve::new(q, 0.3)?;
/// let samples: Vec<(f64, DVec2)> = (0..=10).map(|j| j as f64 / 10.0)
///     .map(|t| (t, target.eval(t))).collect();
/// let b = fit::best_parameter(Family::Beta(0.0), &q, &samples)?;
/// assert!((b - 0.3).abs() < 1e-12);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn best_parameter<P: Point>(
    family: Family,
    points: &[P],
    samples: &[(f64, P)],
) -> Result<f64, Error> {
    let f = Affine::new(family, points)?;
    if samples.is_empty() {
        return Err(Error::Length {
            name: "samples",
            expected: 1,
            actual: 0,
        });
    }
    if let Some(index) = samples
        .iter()
        .position(|(t, q)| !t.is_finite() || !q.is_finite_point())
    {
        return Err(Error::NonFinite {
            name: "samples",
            index,
        });
    }
    let (mut num, mut den, mut scale) = (0.0, 0.0, 0.0);
    for &(t, q) in samples {
        let t = P::Scalar::from_f64(t);
        let d = horner_unchecked(f.diff(), t);
        num += dot(q - horner_unchecked(f.base(), t), d);
        den += dot(d, d);
        scale += d.max_abs().to_f64() * d.max_abs().to_f64() * P::DIM as f64;
    }
    // Σ|q − W − αD|² = const − 2α·num + α²·den: b = −num, c = den.
    f.restrict(-num, den, scale)
}

impl<P: Point> Curve<P> {
    /// The same control points with the bending-energy-minimizing parameter
    /// ([`min_energy_parameter`](crate::fit::min_energy_parameter)); errors for classic families
    /// and when no admissible minimizer exists.
    pub fn with_min_energy(&self) -> Result<Self, Error> {
        let p = min_energy_parameter(self.family(), self.points(), Energy::Bending)?;
        self.with_parameter(p)
    }
}

impl<P: Point> AlphaCurve<P> {
    /// The same control points with the α minimizing the bending energy
    /// ([`min_energy_parameter`](crate::fit::min_energy_parameter)).
    pub fn with_min_energy(&self) -> Result<Self, Error> {
        let a = min_energy_parameter(self.family(), self.points(), Energy::Bending)?;
        self.with_alpha(a)
    }
}

impl<P: Point> BetaCurve<P> {
    /// The same control points with the β minimizing the bending energy
    /// ([`min_energy_parameter`](crate::fit::min_energy_parameter)).
    pub fn with_min_energy(&self) -> Result<Self, Error> {
        let b = min_energy_parameter(self.family(), self.points(), Energy::Bending)?;
        self.with_beta(b)
    }
}
