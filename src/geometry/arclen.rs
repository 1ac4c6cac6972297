//! Arc length `L = ∫ |p′(t)| dt`, its partial ranges and its inverse, with an absolute error
//! bound that is proved, not estimated.
//!
//! **Scheme.** The parameter range is subdivided (de Casteljau halving of the hodograph's
//! Bézier polygon); a piece `[t₀, t₁]` of width `h` gets the budget `tol·h/(b − a)`, so the
//! budgets sum to `tol`. A piece is accepted by the first of two rigorous tests it passes:
//!
//! 1. **Bracket.** With `Gⱼ` the hodograph's control points on the piece (degree `n − 1`),
//!    the piece's Bézier polygon has edges `h·Gⱼ/n`, so its chord `h|ΣGⱼ|/n` and its polygon
//!    length `h·Σ|Gⱼ|/n` bracket the piece's length (straight line ≤ curve ≤ polygon, by
//!    the convex-hull property under subdivision). When the bracket is no wider than twice
//!    the budget, its midpoint is within the budget.
//! 2. **Gauss–Legendre with an analytic bound.** Write `p′` on the piece as a polynomial in
//!    `x ∈ [−1, 1]` (Taylor coefficients `dⱼ` at the piece's centre) and `q = p′·p′ = Σ qₖ xᵏ`
//!    (degree `2n − 2`). On the disk `|z| ≤ R`, `R = (ρ + ρ⁻¹)/2`, which contains the
//!    Bernstein ellipse `E_ρ`, `|q(z) − q₀| ≤ D(R) = Σₖ≥₁ |qₖ| Rᵏ`. If `D(R) < q₀` then `q` has
//!    no zero there, `√q = |p′|` continues analytically (principal branch, `Re q > 0`) and
//!    `|√q| ≤ M = √(q₀ + D(R))`, so the `m`-point rule's error is at most
//!    `(h/2)·64M/(15(1 − ρ⁻²)ρ²ᵐ)` (Trefethen, *Approximation Theory and Approximation
//!    Practice*, Thm 19.3; the tables are in `quadrature.rs`). The largest `ρ` of a fixed
//!    ladder with `D(R) ≤ 0.9·q₀` is taken, then the smallest rule (4 … 32 points) whose
//!    bound meets the budget. The rounding of the `dⱼ` (computed from the de Casteljau triangle at the centre)
//!    is bounded and added to `D`; the rule's value is clamped into the bracket of 1.
//!
//! A piece passing neither test is halved. Near a cusp (`p′ = 0`, where `|p′|` is not
//! analytic) the bracket test ends the subdivision: the bracket of a piece of width `h` at
//! a cusp shrinks like `h²`. Pieces narrower than `2⁻⁴⁸` (not reached by curves whose
//! bracket tests succeed earlier, i.e. by every curve short of `tol` far below the rounding
//! level) are accepted by their bracket midpoint.
//!
//! **What is guaranteed.** In exact arithmetic the result is within `tol` of the true
//! length. In floating point the evaluation of the quadrature sums (Horner on the Taylor
//! form, square roots, the running sum) and of the brackets adds rounding errors of order
//! `(n + 1)·ε·Lₚ` (`ε = 2⁻⁵²`, `Lₚ` the control-polygon length). A `tol` below the rounding
//! level `32(n + 1)·ε·Lₚ` (about `10⁻¹⁴·Lₚ` for a cubic) is raised to it.

use super::bezier::Bez;
use super::quadrature::{self, RULES, SIZES};
use super::{check_tol, GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::float::Float;
use crate::math::binomial;
use crate::Curve;

/// Deepest subdivision: pieces of parameter width `2⁻⁴⁸`.
const MAX_DEPTH: u32 = 48;
/// The analytic test asks `D(R) ≤ THETA·q₀` (strictly inside the no-zero condition `D < q₀`).
const THETA: f64 = 0.9;
/// The Bernstein-ellipse parameters tried, ascending.
const RHOS: [f64; 16] = [
    1.1, 1.25, 1.5, 1.8, 2.2, 2.7, 3.3, 4.0, 5.0, 6.5, 8.0, 10.0, 13.0, 16.0, 22.0, 32.0,
];

/// How a piece's length was obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    /// Midpoint of the chord/polygon bracket.
    Bracket,
    /// Gauss–Legendre with the rule `RULES[k]`.
    Gauss(usize),
}

/// An accepted piece `[t0, t1]` of the curve: `g` is `p′` on it as a Bézier polygon in the
/// local parameter `s ∈ [0, 1]` (`t = t0 + s·(t1 − t0)`), `d` its Taylor coefficients in
/// `x = 2s − 1` (for Gauss pieces), `length` its length within the piece's budget.
struct Piece<'a, V> {
    t0: f64,
    t1: f64,
    g: &'a Bez<V>,
    d: &'a [V],
    method: Method,
    length: f64,
}

/// Per-degree constants of a walk: the degree `k` of the hodograph and `C(k, j)` as `f64`.
struct Ctx {
    k: usize,
    binom: [f64; MAX_POINTS],
}

impl Ctx {
    fn new(k: usize) -> Self {
        let mut binom = [0.0; MAX_POINTS];
        for (j, b) in binom.iter_mut().enumerate().take(k + 1) {
            *b = binomial(k, j) as f64;
        }
        Ctx { k, binom }
    }
}

/// The chord/polygon bracket `[lo, hi]` of the part of a curve whose hodograph on it is `g`
/// (degree `k`), over a parameter width `h`.
#[inline]
fn bracket<V: Vector>(g: &Bez<V>, h: f64) -> (f64, f64) {
    let mut sum = V::ORIGIN;
    let mut poly = 0.0;
    for p in g.points() {
        sum = sum + *p;
        poly += p.length();
    }
    let scale = h / (g.degree() + 1) as f64;
    let lo = scale * sum.length();
    (lo, (scale * poly).max(lo))
}

/// `Σ dⱼ yʲ` (Horner).
#[inline(always)]
fn taylor_eval<V: Vector>(d: &[V], y: f64) -> V {
    let mut acc = V::ORIGIN;
    for dj in d.iter().rev() {
        acc = acc * y + *dj;
    }
    acc
}

/// The length of the piece from `x = −1` to `x = −1 + 2u` (`0 < u ≤ 1`), width `h`, by the
/// rule `rule` on the Taylor form `d` of `p′`: `(h/2)·u·Σ wᵢ (|p′(yᵢ⁺)| + |p′(yᵢ⁻)|)`,
/// `yᵢ^± = −1 + u(1 ± xᵢ)`. For `u = 1` the even and odd parts are evaluated once per pair.
#[inline]
fn gauss<V: Vector>(d: &[V], h: f64, rule: &[(f64, f64)], u: f64) -> f64 {
    let mut acc = 0.0;
    if u == 1.0 {
        for &(x, w) in rule {
            let x2 = x * x;
            let (mut even, mut odd) = (V::ORIGIN, V::ORIGIN);
            let mut j = d.len();
            while j > 0 {
                j -= 1;
                if j % 2 == 0 {
                    even = even * x2 + d[j];
                } else {
                    odd = odd * x2 + d[j];
                }
            }
            // p′(±x) = even(x²) ± x·odd(x²).
            let odd = odd * x;
            acc += w * ((even + odd).length() + (even - odd).length());
        }
    } else {
        for &(x, w) in rule {
            acc += w
                * (taylor_eval(d, -1.0 + u * (1.0 + x)).length()
                    + taylor_eval(d, -1.0 + u * (1.0 - x)).length());
        }
    }
    0.5 * h * u * acc
}
/// The Taylor coefficients `dⱼ` of `g(s)` at `s = ½` in the variable `x = 2s − 1`
/// (`g = Σ dⱼ xʲ`), into `d[..=k]`, and a bound `δ` such that the rounding error of `dⱼ` is
/// at most `δ·C(k, j)`.
///
/// `dⱼ = C(k, j)·Δʲ b⁽ᵏ⁻ʲ⁾₀ / 2ʲ` with `b⁽ʳ⁾` the de Casteljau points of level `r` at `½`
/// (`g⁽ʲ⁾(½) = k!/(k−j)!·Δʲb⁽ᵏ⁻ʲ⁾₀`, and `d/dx = ½ d/ds`).
fn taylor_at_centre<V: Vector>(ctx: &Ctx, g: &Bez<V>, d: &mut [V; MAX_POINTS]) -> f64 {
    let k = ctx.k;
    let mut level = *d;
    level[..=k].copy_from_slice(g.points());
    let mut diff = level;
    let mut scale = 0.0f64;
    for p in g.points() {
        scale = scale.max(p.max_abs());
    }
    for j in (0..=k).rev() {
        // `level` holds the j + 1 points of level k − j.
        diff[..=j].copy_from_slice(&level[..=j]);
        for l in 1..=j {
            for i in 0..=j - l {
                diff[i] = diff[i + 1] - diff[i];
            }
        }
        d[j] = diff[0] * (ctx.binom[j] / (1u64 << j) as f64);
        for i in 0..j {
            level[i] = (level[i] + level[i + 1]) * 0.5;
        }
    }
    // The level-r points carry errors ≤ rε·scale, each of the j difference levels doubles
    // the magnitude and adds ε: |error of Δʲ| ≤ (k + 2)ε·2ʲ·scale, then × C(k, j)/2ʲ; the
    // factor 4 covers the Euclidean norm of a 2D or 3D vector (≤ √3 × the ∞-norm) twice over.
    4.0 * (k + 2) as f64 * f64::EPSILON * scale
}

/// The accepted method and length of a piece (hodograph `g`, width `h`, `budget`), or `None`
/// when it must be halved; `d` receives the Taylor coefficients of a Gauss piece.
fn assess<V: Vector>(
    ctx: &Ctx,
    g: &Bez<V>,
    h: f64,
    budget: f64,
    d: &mut [V; MAX_POINTS],
) -> Option<(Method, f64)> {
    let (lo, hi) = bracket(g, h);
    // A non-finite bracket is an overflow (coordinates near the largest float): no
    // subdivision can help, the result is ∞ or NaN.
    if hi - lo <= 2.0 * budget || !(hi - lo).is_finite() {
        return Some((Method::Bracket, 0.5 * (lo + hi)));
    }
    let k = ctx.k;
    let delta = taylor_at_centre(ctx, g, d);
    // The test is scale-free: run it on dⱼ/σ (σ = the largest coordinate), so that the
    // squares cannot overflow, and scale M back.
    let sigma = d[..=k].iter().map(|x| x.max_abs()).fold(0.0, f64::max);
    if !(sigma > 0.0 && sigma.is_finite()) {
        return None;
    }
    let mut ds = [V::ORIGIN; MAX_POINTS];
    for (x, dj) in ds.iter_mut().zip(d.iter()).take(k + 1) {
        *x = *dj * (1.0 / sigma);
    }
    let delta = delta / sigma;
    // qₘ = Σᵢ₊ⱼ₌ₘ dᵢ·dⱼ, m ≤ 2k.
    let mut q = [0.0f64; 2 * MAX_POINTS];
    for i in 0..=k {
        q[2 * i] += ds[i].dot(ds[i]);
        for j in i + 1..=k {
            q[i + j] += 2.0 * ds[i].dot(ds[j]);
        }
    }
    let mut dn = [0.0f64; MAX_POINTS];
    for (x, dj) in dn.iter_mut().zip(ds.iter()).take(k + 1) {
        *x = dj.length();
    }
    let d0 = dn[0];
    let q0_low = (d0 - delta).max(0.0);
    let q0_low = q0_low * q0_low;
    if q0_low == 0.0 {
        return None;
    }
    // D_eff(R): D(R) = Σₘ≥₁ |qₘ| Rᵐ plus the effect of the rounding of the dⱼ: with
    // S = Σ|dⱼ|Rʲ and e = Σ δ C(k, j) Rʲ, |q(z) − q(0)| grows by at most 2Se + 2|d₀|δ + 2e².
    let d_eff = |r: f64| {
        let (mut s, mut e, mut rj) = (0.0, 0.0, 1.0);
        for (dj, cj) in dn.iter().zip(&ctx.binom).take(k + 1) {
            s += dj * rj;
            e += cj * rj;
            rj *= r;
        }
        let e = e * delta;
        let mut dr = 0.0;
        for qm in q[1..=2 * k].iter().rev() {
            dr = (dr + qm.abs()) * r;
        }
        (dr + 2.0 * s * e + 2.0 * d0 * delta + 2.0 * e * e) * (1.0 + 1e-12)
    };
    let radius = |rho: f64| 0.5 * (rho + 1.0 / rho);
    // Largest admissible ρ of the ladder (D_eff increases with R): binary search.
    let limit = THETA * q0_low;
    if d_eff(radius(RHOS[0])) > limit {
        return None;
    }
    let (mut ok, mut bad) = (0usize, RHOS.len());
    while bad - ok > 1 {
        let mid = (ok + bad) / 2;
        if d_eff(radius(RHOS[mid])) <= limit {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    let rho = RHOS[ok];
    let big_m = sigma * Float::sqrt((d0 + delta) * (d0 + delta) + d_eff(radius(rho)));
    let rho2 = rho * rho;
    let mut rho2m = 1.0;
    let mut m_done = 0;
    for (idx, &m) in SIZES.iter().enumerate() {
        while m_done < m {
            rho2m *= rho2;
            m_done += 1;
        }
        if 0.5 * h * quadrature::error_bound(big_m, rho2, rho2m) <= budget {
            let len = gauss(&d[..=k], h, RULES[idx], 1.0);
            return Some((Method::Gauss(idx), crate::float::clamp(len, lo, hi)));
        }
    }
    None
}

/// Visits the accepted pieces of `[t0, t1]` in order (hodograph `g` on that range, budget
/// `density·h` per piece of width `h`); stops when `f` returns `false` (and returns `false`).
fn walk<V: Vector>(
    ctx: &Ctx,
    g: &Bez<V>,
    (t0, t1): (f64, f64),
    density: f64,
    depth: u32,
    f: &mut impl FnMut(&Piece<V>) -> bool,
) -> bool {
    let h = t1 - t0;
    let mut d = [V::ORIGIN; MAX_POINTS];
    let accepted = if depth >= MAX_DEPTH {
        let (lo, hi) = bracket(g, h);
        Some((Method::Bracket, 0.5 * (lo + hi)))
    } else {
        assess(ctx, g, h, density * h, &mut d)
    };
    match accepted {
        Some((method, length)) => f(&Piece {
            t0,
            t1,
            g,
            d: &d[..=ctx.k],
            method,
            length,
        }),
        None => {
            let (l, r) = g.split(0.5);
            let tm = 0.5 * (t0 + t1);
            walk(ctx, &l, (t0, tm), density, depth + 1, f)
                && walk(ctx, &r, (tm, t1), density, depth + 1, f)
        }
    }
}

impl<V: Vector> Piece<'_, V> {
    /// The length from the piece's start to local parameter `u ∈ [0, 1]`, within the
    /// piece's budget: the same rule on the sub-interval (whose analytic region, relative to
    /// its size, is at least as large as the piece's: an ellipse `E_ρ′` about `[−1, 2u − 1]`
    /// with `ρ′ ≥ ρ` fits in the same disk), or the bracket of the sub-piece (no wider than
    /// the piece's, since brackets only narrow under subdivision).
    fn partial(&self, u: f64) -> f64 {
        let h = self.t1 - self.t0;
        if u <= 0.0 {
            return 0.0;
        }
        match self.method {
            Method::Gauss(idx) => gauss(self.d, h, RULES[idx], u.min(1.0)),
            Method::Bracket => {
                let (left, _) = self.g.split(u.min(1.0));
                let (lo, hi) = bracket(&left, h * u);
                0.5 * (lo + hi)
            }
        }
    }

    /// The local parameter `u` where `partial(u) = r` (`0 ≤ r ≤ length`) within `tol`:
    /// Newton (derivative `h·|g(u)|`) safeguarded by bisection.
    fn solve(&self, r: f64, tol: f64) -> f64 {
        let h = self.t1 - self.t0;
        let (mut a, mut b) = (0.0f64, 1.0f64);
        let mut u = if self.length > 0.0 {
            crate::float::clamp(r / self.length, 0.0, 1.0)
        } else {
            0.0
        };
        for _ in 0..200 {
            let f = self.partial(u) - r;
            if f.abs() <= tol {
                return u;
            }
            if f < 0.0 {
                a = u;
            } else {
                b = u;
            }
            if b - a <= f64::EPSILON * 0.25 {
                return u;
            }
            let speed = h * self.g.eval(u).length();
            let next = u - f / speed;
            u = if speed > 0.0 && next > a && next < b {
                next
            } else {
                0.5 * (a + b)
            };
        }
        u
    }
}

/// The rounding level of the length of a piece with hodograph `g` over a parameter width
/// `h`: `32(n + 1)·ε` times its control-polygon length. A smaller `tol` is raised to it (the
/// rounding of the sums is of that order anyway, and the subdivision stays finite).
fn rounding_level<V: Vector>(g: &Bez<V>, h: f64) -> f64 {
    let (_, poly) = bracket(g, h);
    32.0 * (g.degree() + 2) as f64 * f64::EPSILON * poly
}

/// The hodograph polygon of `p` on `[0, 1]`.
#[inline]
fn hodograph<P: GeoPoint>(c: &Curve<P>) -> Bez<P::F64> {
    Bez::<_>::from_points(c.bezier_points()).hodograph()
}

fn check_t(name: &'static str, t: f64) -> Result<f64, Error> {
    if (0.0..=1.0).contains(&t) {
        Ok(t)
    } else {
        Err(Error::Range {
            name,
            value: t,
            allowed: "0 ≤ t ≤ 1",
        })
    }
}

impl<P: GeoPoint> Curve<P> {
    /// The arc length `L = ∫₀¹ |p′(t)| dt`, with `|result − L| ≤ tol` (absolute, in length
    /// units).
    ///
    /// The bound is proved for every curve, cusps and straight pieces included: adaptive
    /// subdivision where each piece is accepted by the chord ≤ length ≤ polygon bracket of
    /// its Bézier polygon or by Gauss–Legendre with a rigorous analytic error bound
    /// ([module docs](crate::geometry::arclen): *Scheme*); floating-point rounding adds
    /// about `(n + 1)·ε` times the control-polygon length, and a `tol` below
    /// `32(n + 1)·ε` times it is raised to that level.
    ///
    /// `tol` must be finite and `> 0`, else [`Error::Range`].
    ///
    /// ```
    /// use ballcurve::{Curve, Family, glam::DVec2};
    /// // The quadratic Bézier (0,0) (1,1) (2,0): p′ = (2, 2 − 4t), L = √2 + asinh(1).
    /// let c = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(1., 1.), DVec2::new(2., 0.)])?;
    /// let exact = 2f64.sqrt() + 1f64.asinh();
    /// assert!((c.arc_length(1e-12)? - exact).abs() <= 1e-12);
    /// assert!(c.arc_length(0.0).is_err());
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn arc_length(&self, tol: f64) -> Result<f64, Error> {
        self.arc_length_range(0.0, 1.0, tol)
    }

    /// The length of the curve between the parameters `t0` and `t1` (either order; both in
    /// `[0, 1]`), within `tol` (absolute), as [`arc_length`](Self::arc_length).
    ///
    /// `t0`, `t1` outside `[0, 1]` or NaN, and a bad `tol`, give [`Error::Range`].
    ///
    /// ```
    /// use ballcurve::{Curve, Family, glam::DVec2};
    /// let pts = [(0., 0.), (1., 2.), (3., 2.), (4., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let c = Curve::new(Family::SaidBall, &pts)?;
    /// let (a, b) = (c.arc_length_range(0.0, 0.4, 1e-12)?, c.arc_length_range(0.4, 1.0, 1e-12)?);
    /// assert!((a + b - c.arc_length(1e-12)?).abs() <= 3e-12);
    /// assert_eq!(c.arc_length_range(0.7, 0.2, 1e-9)?, c.arc_length_range(0.2, 0.7, 1e-9)?);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn arc_length_range(&self, t0: f64, t1: f64, tol: f64) -> Result<f64, Error> {
        let tol = check_tol("tol", tol)?;
        let (t0, t1) = (check_t("t0", t0)?, check_t("t1", t1)?);
        let (a, b) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        if a == b {
            return Ok(0.0);
        }
        let g = hodograph(self).subsegment(a, b);
        let tol = tol.max(rounding_level(&g, b - a));
        let mut total = 0.0;
        walk(
            &Ctx::new(g.degree()),
            &g,
            (a, b),
            tol / (b - a),
            0,
            &mut |piece| {
                total += piece.length;
                true
            },
        );
        Ok(total)
    }

    /// The parameter `t` at which the length from `p(0)` is `s`: `|L(0, t) − s| ≤ tol`
    /// (absolute, in length units; `L(0, t)` the exact length of the curve on `[0, t]`).
    ///
    /// `s` is clamped to `[0, L]`: `s ≤ 0` gives `0`, `s ≥ L` gives `1` (a caller may pass
    /// the result of [`arc_length`](Self::arc_length), rounding and all). Half of `tol` goes
    /// to the length of the pieces before `t` (the scheme of `arc_length`), half to the
    /// safeguarded Newton solve inside the piece containing `t`. Where the curve stops
    /// (`p′ = 0` on an interval cannot happen for a polynomial, but a zero-length curve has
    /// `L = 0`) the smallest such `t` is not promised, only the length condition.
    ///
    /// Non-finite `s` or a bad `tol` give [`Error::Range`].
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // A straight Bézier line traversed at non-uniform speed: x(t) = 3t² − 2t³.
    /// let c = Curve::bezier(&[DVec2::ZERO, DVec2::ZERO, DVec2::X, DVec2::X])?;
    /// let t = c.inverse_arc_length(0.5, 1e-12)?;
    /// assert!((t - 0.5).abs() <= 1e-11); // by symmetry
    /// assert_eq!(c.inverse_arc_length(2.0, 1e-9)?, 1.0);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn inverse_arc_length(&self, s: f64, tol: f64) -> Result<f64, Error> {
        let tol = check_tol("tol", tol)?;
        if !s.is_finite() {
            return Err(Error::Range {
                name: "s",
                value: s,
                allowed: "a finite length (clamped to [0, arc length])",
            });
        }
        if s <= 0.0 {
            return Ok(0.0);
        }
        let g = hodograph(self);
        let tol = tol.max(rounding_level(&g, 1.0));
        let mut acc = 0.0;
        let mut found = 1.0;
        walk(
            &Ctx::new(g.degree()),
            &g,
            (0.0, 1.0),
            0.5 * tol,
            0,
            &mut |piece| {
                if acc + piece.length >= s {
                    let u = piece.solve(s - acc, 0.5 * tol);
                    found = piece.t0 + (piece.t1 - piece.t0) * u;
                    false
                } else {
                    acc += piece.length;
                    true
                }
            },
        );
        Ok(found)
    }
}
