//! Accurate evaluation: compensated algorithms whose result is as accurate as if computed in
//! twice the working precision and then rounded, with a certified error bound computed along
//! the way and a run-time test of faithful rounding. `f64` coordinates only.
//!
//! The plain paths ([`crate::eval`], [`crate::algorithms`]) are accurate to a few ulps of the
//! polygon size, so their error *relative to the result* grows with the condition number of
//! the point (near a root of a coordinate, up to `cond` ulps). The paths here keep it at
//! `u + O(u²)·cond`, `u = 2⁻⁵³`:
//!
//! | function | scheme (module) | a priori bound, `t ∈ [0, 1]` |
//! |---|---|---|
//! | the curves' `eval_accurate`, `deriv_accurate`, `eval_with_error_bound`, `eval_accurate_certified`; [`eval_bezier_dd`] (the same without a cache) | compensated Volk–Schumaker ([`horner`](self)) on the double-double polygon `hi + lo` ([`bezier`](self)), cached at construction | `|x − c| ≤ u|c| + K_n·mag`, `K_n = γ₂ₙ₊₃γ₃ₙ₊₇ + γ²₆₍ₙ₊₂₎ + (2n + 8)u²` |
//! | [`eval`], [`deriv`] (slices, no cache) | compensated native schemes ([`native`](self)): Wang-Ball `⌊3n/2⌋`, Said-Ball `m(m+2)`/`(m+1)²`, de Casteljau `n(n+1)/2` interpolations; α/β as compensated blends | `|x − c| ≤ u|c| + 2γ²₃₍ₙ₊₁₎·A` (classic), `≤ u|c| + (2γ²₃₍ₙ₊₁₎ + 4u²)(1 + 2|p|)(A₀ + A₁)` (α, β) |
//!
//! with `c = c(t)` the exact value (per coordinate), `γₖ = ku/(1 − ku)`, `A = Σᵢ |Pᵢ| fᵢ(t)`
//! for a classic basis `f` (nonnegative on `[0, 1]`), `Aₖ = Σᵢ |Pᵢ| Kₖ,ᵢ(t)` for the two
//! classic bases `K₀, K₁` of a blend with parameter `p` (`α` or `β`), and
//! `mag = (1 + 2|p|)(A₀ + A₁)` (`A` for a classic basis), which bounds
//! `Ā = Σⱼ (Σᵢ |Mᵢⱼ| |Pᵢ|) Bⱼ(t)` (the bases' Bernstein coefficients are nonnegative). Dividing
//! by `|c|` gives the bound `u + c·u²·cond` with the condition numbers `cond = A/|c|` and
//! `(1 + 2|p|)(A₀ + A₁)/|c|`, and the constants `c ≈ 6(n + 2)²` for the Volk–Schumaker path
//! (`γ₂ₙ₊₃γ₃ₙ₊₇`; derivation in [`horner`](self)) and `c ≈ 18(n + 1)²` for the native schemes
//! (`2·9(n+1)²` from `2γ²₃₍ₙ₊₁₎`). `tests/accurate.rs` checks every one of
//! them against exact rational values on a fixed-seed sample (ill-conditioned points
//! included), and ACCURACY.md reports the measured errors (*Compensated evaluation*).
//!
//! **Derivation of the native schemes' bound** (sketch, after Jiang et al. 2010 and Graillat,
//! Langlois & Louvet 2009). Each scheme is a network of interpolations `(1 − t)a + t b` ([`comp`](self) gives the
//! compensated one). The values `v` are what the plain scheme computes; the correction `e`
//! runs the same network, in floating point, on the exact local errors (`π₁, π₂, σ, ŝ·v_a`,
//! each at most `u` times the interpolation's terms). So `v + e` differs from the exact value
//! by the rounding of the correction network, at most `γ₃d` relative to the sum over the
//! network of its local errors times their weights, where `d` is the depth of the network
//! (`n` for de Casteljau, `≤ n + 1` for Wang-Ball and Said-Ball: every level — an
//! anti-diagonal of Said-Ball's states, a nested quadratic of Wang-Ball — is a cut of the
//! network whose weighted absolute values sum to at most `A`). That sum is at most `2γ₃d·A`;
//! the final `x = fl(v + e)` adds `u|c|`. A blend adds a TwoSum, a TwoProd and a TwoSum with
//! corrections rounded twice each (the `4u²` term), and weights `|1 − p| ≤ 1 + |p|`, `|p|`.
//!
//! **Running bound and faithful rounding.** Along the way every quantity carries a bound
//! `b ≥ |v + e − exact|` ([`comp`](self)). The result is `(x, δ) = TwoSum(v, e)` and the
//! certified bound is `|x − c| ≤ |δ| + b` (`x + δ = v + e` exactly), rounded upwards. The
//! result is certified *faithfully rounded* (no `f64` strictly between `x` and `c`) when
//! `|δ| + b < u|x|/2`, which is below the distance from `x` to either neighbouring `f64`
//! (Langlois & Louvet 2007; Rump, Ogita & Oishi 2008). The bound assumes no overflow and no
//! underflow (all intermediate magnitudes in `[2⁻⁹⁶⁹, 2⁹⁹⁶]`, the hypothesis of every
//! error-free transformation); certification is refused for `|x| < 2⁻⁹⁶⁰` unless the bound
//! is 0, and an overflow gives a non-finite bound, never a certificate.
//!
//! **Which scheme the curves run, and the cache** (BENCHMARKS.md, *Accurate evaluation*):
//! compensated Volk–Schumaker on the double-double polygon. Plain `eval` is Volk–Schumaker on
//! the `f64` polygon cached at construction; the curves also cache the polygon's low parts
//! (`n + 1` points) and one bound point, computed at construction by a compensated dot
//! product per entry of `M` ([`bezier`](self)). Per call the compensated scheme then costs
//! `n` compensated Horner steps (2 TwoProds, 1 TwoSum, 6 operations; with FMA a TwoProd is 2
//! operations, with Dekker's product 11 with one factor pre-split), against the native
//! schemes' 24 (α) or 36 (β) compensated interpolations for the sextic. The price is memory
//! and construction time: `Curve<DVec2>` grows from 824 to 1 240 bytes, `AlphaCurve<DVec2>`
//! and `BetaCurve<DVec2>` from 232 to 360, and construction (also `split`, `transform`, …)
//! runs the `O(n²)` compensated residual (BENCHMARKS.md). The slice functions [`eval`] and
//! [`deriv`] have no cache and run the native schemes (no `O(n²)` conversion per call).

pub(crate) mod bezier;
pub(crate) mod comp;
mod curve;
pub mod eft;
pub(crate) mod horner;
pub(crate) mod native;

pub use comp::{gamma, U};

/// `2⁻⁴⁰`.
const TWO_POW_M40: f64 = f64::from_bits((1023 - 40) << 52);
/// `2⁻⁹⁶⁰`: below, no certificate (underflow).
const TWO_POW_M960: f64 = f64::from_bits((1023 - 960) << 52);

use crate::algorithms::{check_points, validate};
use crate::basis::{Family, MAX_POINTS};
use crate::error::{check_finite, Error};
use crate::point::Point;
use comp::{Comp, CompJet};
use eft::{abs, two_sum};

/// A compensated result: the value, a certified bound on its error, and whether the value
/// is certified faithfully rounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accurate<P> {
    /// The computed value `x`.
    pub value: P,
    /// Per coordinate, `|x − c| ≤ bound` for the exact value `c` (module docs; assumes no
    /// overflow or underflow, and is then infinite or NaN).
    pub bound: P,
    /// Every coordinate of `x` is certified faithfully rounded: one of the two `f64`
    /// neighbours of the exact value (or the exact value itself). `false` means "not
    /// certified", not "not faithful".
    pub faithful: bool,
}

/// `(x, δ) = TwoSum(v, e)`; with `B`, the certified bound `(|δ| + b)(1 + 2⁻⁴⁰)` (the running
/// bound's own roundings, at most `32 (n + 1)²` of them on any path, are far below the
/// factor) and the faithful-rounding test of the module docs.
#[inline(always)]
pub(crate) fn finish<P: Point<Scalar = f64>, const B: bool>(c: Comp<P, B>) -> Accurate<P> {
    let (x, d) = two_sum(c.v, c.e);
    if !B {
        return Accurate {
            value: x,
            bound: P::ORIGIN,
            faithful: false,
        };
    }
    let bound = (abs(d) + c.b) * (1.0 + TWO_POW_M40);
    let faithful = (0..P::DIM).all(|k| certifies_faithful(x.coord(k), bound.coord(k)));
    Accurate {
        value: x,
        bound,
        faithful,
    }
}

/// The run-time test of faithful rounding (module docs): a value `x` with a certified error
/// bound `bound` is a faithful rounding of the exact value if `bound < u|x|/2` and
/// `|x| ≥ 2⁻⁹⁶⁰` (so an exact 0 is never certified). What [`Accurate::faithful`] checks in
/// every coordinate.
///
/// ```
/// use ballcurve::accurate::certifies_faithful;
/// assert!(certifies_faithful(1.0, 1e-17));
/// assert!(!certifies_faithful(1.0, 1e-16));
/// assert!(!certifies_faithful(0.0, 0.0));
/// ```
#[inline]
pub fn certifies_faithful(x: f64, bound: f64) -> bool {
    let x = x.abs();
    x >= TWO_POW_M960 && bound < 0.5 * U * x
}

/// Compensated point at `t` of the curve with control points `points` in `family` (native
/// schemes; no validation, `points.len()` in `2..=25`).
#[inline]
pub(crate) fn eval_unchecked<P: Point<Scalar = f64>, const B: bool>(
    family: Family,
    points: &[P],
    t: f64,
) -> Accurate<P> {
    let r = native::native(family, points.len() - 1, |i| Comp::exact(points[i]), t);
    finish::<P, B>(r)
}

/// Compensated first derivative at `t` (the native schemes on compensated jets; no
/// validation).
#[inline]
pub(crate) fn deriv_unchecked<P: Point<Scalar = f64>, const B: bool>(
    family: Family,
    points: &[P],
    t: f64,
) -> Accurate<P> {
    let r = native::native(family, points.len() - 1, |i| CompJet::exact(points[i]), t);
    finish::<P, B>(r.d)
}

fn check<P: Point<Scalar = f64>>(family: Family, points: &[P]) -> Result<(), Error> {
    let n = check_points("points", points)?;
    validate(family, n)?;
    check_finite("points", points)
}

/// The point at `t` of the curve with control points `points` in `family`, compensated
/// (module docs, first row), with its certified bound and faithful-rounding test.
///
/// Validates the degree (`1..=24`), the parameter and the points' finiteness; `t` may be any
/// number (outside `[0, 1]` the bound is still certified, the a priori bound does not apply;
/// NaN gives NaN and no certificate).
///
/// ```
/// use ballcurve::{accurate, Family};
/// // (2t − 1)³ as a cubic Said-Ball curve: P = (−1, 2, −2, 1)
/// let p = [-1.0_f64, 2.0, -2.0, 1.0];
/// let t = 0.5 + 1.0 / 1024.0;               // c(t) = 2⁻²⁷, cond ≈ 10⁸
/// let r = accurate::eval(Family::SaidBall, &p, t)?;
/// let exact = (2.0 * t - 1.0).powi(3);             // 2t − 1 is exact here
/// assert!((r.value - exact).abs() <= r.bound);
/// assert!(r.faithful);
/// assert!((r.value - exact).abs() <= 2.0 * f64::EPSILON * exact.abs());
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval<P: Point<Scalar = f64>>(
    family: Family,
    points: &[P],
    t: f64,
) -> Result<Accurate<P>, Error> {
    check(family, points)?;
    Ok(eval_unchecked::<P, true>(family, points, t))
}

/// The first derivative at `t`, compensated (the native schemes on compensated
/// (value, derivative) pairs), with its certified bound. Validates like [`eval`].
///
/// ```
/// use ballcurve::{accurate, Family};
/// // (2t − 1)³ as a cubic Said-Ball curve: c'(t) = 6 (2t − 1)²
/// let r = accurate::deriv(Family::SaidBall, &[-1.0_f64, 2.0, -2.0, 1.0], 0.25)?;
/// assert_eq!(r.value, 1.5);
/// assert!(r.faithful);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv<P: Point<Scalar = f64>>(
    family: Family,
    points: &[P],
    t: f64,
) -> Result<Accurate<P>, Error> {
    check(family, points)?;
    Ok(deriv_unchecked::<P, true>(family, points, t))
}

/// The point at `t` by the Bézier path without a cache: the polygon `V = P·M` in
/// double-double (the `f64` polygon and its low parts by compensated dot products with the
/// exact integer numerators of `M`), then compensated Volk–Schumaker (module docs, first
/// row): bit for bit what the curves' `eval_accurate_certified` return, at the price of the
/// `O(n²)` conversion per call. Validates like [`eval`].
///
/// ```
/// use ballcurve::{accurate, Curve, Family};
/// let p = [-1.0_f64, 2.0, -2.0, 1.0];
/// let c = Curve::new(Family::SaidBall, &p)?;
/// assert_eq!(accurate::eval_bezier_dd(Family::SaidBall, &p, 0.3)?, c.eval_accurate_certified(0.3));
/// # Ok::<(), ballcurve::Error>(())
/// ```
///
/// ```
/// use ballcurve::{accurate, Family};
/// let p = [-1.0_f64, 2.0, -2.0, 1.0];
/// let t = 0.5 + 1.0 / 1024.0;               // c(t) = 2⁻²⁷, cond ≈ 10⁸
/// let a = accurate::eval_bezier_dd(Family::SaidBall, &p, t)?;
/// let b = accurate::eval(Family::SaidBall, &p, t)?;
/// assert!((a.value - b.value).abs() <= a.bound + b.bound);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_bezier_dd<P: Point<Scalar = f64>>(
    family: Family,
    points: &[P],
    t: f64,
) -> Result<Accurate<P>, Error> {
    check(family, points)?;
    let n = points.len() - 1;
    let (mut hi, mut lo) = ([P::ORIGIN; MAX_POINTS], [P::ORIGIN; MAX_POINTS]);
    crate::convert::to_bezier_unchecked(family, points, &mut hi[..=n]);
    let err = bezier::residual(family, points, &hi[..=n], &mut lo[..=n]);
    Ok(finish::<P, true>(horner::eval(
        &hi[..=n],
        &lo[..=n],
        err,
        t,
    )))
}
