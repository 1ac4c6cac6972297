//! The shared root finder: scalar polynomials in Bernstein form on `[0, 1]`, root isolation by
//! subdivision with the variation-diminishing sign test, and a safeguarded Newton refinement.
//!
//! Every geometry operation that needs the zeros of a polynomial (extrema: a hodograph
//! coordinate; inflections: `x′y″ − y′x″`; nearest point: the derivative of `|p − q|²`,
//! `2(p − q)·p′`; line crossings: the signed distance) builds a [`Bernstein`] polynomial —
//! products, sums, derivatives are exact in form, and each carries a **running bound `err` on
//! the absolute error of its coefficients** — and calls [`for_each_root`] (or [`roots`]), or,
//! for the nearest point, walks its own branch and bound over the same primitives
//! ([`Bernstein::classify`], [`Bernstein::split_half`], [`Bernstein::refine_root`]).
//!
//! **Isolation** (Lane–Riesenfeld subdivision): `p(t) = Σ cᵢ Bᵢᵏ(t)` on an interval lies in the
//! convex hull of its coefficients, and has at most as many roots in the open interval as the
//! sequence `cᵢ` has sign changes (Descartes' rule in Bernstein form, the variation-diminishing
//! property). A coefficient is *certain* when `|cᵢ| > err`: then its sign is that of the exact
//! polynomial's coefficient. An interval is
//! - discarded when every coefficient is certain with one sign (no root, even for the exact
//!   polynomial);
//! - *isolating* when every coefficient is certain with exactly one sign change: exactly one
//!   simple root, refined by Newton's method safeguarded by bisection on the bracket;
//! - *flat* when every coefficient is within `err` of 0: `|p| ≤ err` on the whole interval, so
//!   every point of it is a root within rounding (a cluster);
//! - otherwise halved (de Casteljau at ½), down to a width of `2⁻⁴⁴`, below which it is a
//!   cluster too.
//!
//! Degrees 1 and 2 with every coefficient certain and (for 2) well-separated roots are solved
//! in closed form (then one Newton step); degree 3 between its critical points (the closed
//! form of its derivative's roots: monotone pieces, each with a sign change holding one
//! simple root) when its end coefficients and its values there are certain and the critical
//! points well separated, else by the general isolation (always, in `compact` builds). Newton stops as soon as its step is
//! provably converged (a bound on the next error from `max |p″|`), without a confirming
//! evaluation. A coefficient `c₀` (or `cₖ`) within `err` of 0 at an
//! end of an interval, with all the others clearly nonzero (beyond `(k + 1)·err`), is a simple
//! root at that end within rounding: it is reported and divided out (`p = t·q`, *deflation*),
//! so simple roots at `0`, `1` and the split points cost nothing extra (a multiple root there
//! has `c₁` uncertain too and is found as a cluster). Adjacent clusters merge; a cluster
//! reports the root of `p′` in it when `p′` changes sign across it (a double root is a simple
//! root of `p′`), else a sign change of `p` (odd multiplicity), else the point of smallest `|p|`
//! among its ends and middles.
//!
//! **Guarantee**: every root of the exact polynomial in `[0, 1]` lies in a part that is not
//! discarded, so it is reported — as an isolated root (refined to a few ulps), or inside a
//! cluster whose reported parameter is within the cluster's width of it (a cluster is where
//! `|p|` is below the rounding bound `err`: roots closer together than that are not
//! distinguishable from the coefficients and come out once). A polynomial with every
//! coefficient within `err` of 0 *vanishes*: no roots are listed for it.

use super::fixed::FixedVec;

/// Largest number of coefficients (degree `≤ 48`: `|p(t) − q|²` of a degree-24 curve).
pub(crate) const MAX_COEFFS: usize = 49;

/// With the `compact` feature, every operation uses one capacity ([`MAX_COEFFS`]
/// coefficients, 25 control points) whatever the degree, instead of small arrays for low
/// degrees: one compiled copy of each routine (the `.wasm` of the npm package), at some speed
/// for low degrees. The dispatches test this constant, so the unused capacities are never
/// instantiated.
pub(crate) const COMPACT: bool = cfg!(feature = "compact");

/// Unit roundoff `2⁻⁵³`.
pub(crate) const U: f64 = f64::EPSILON * 0.5;

/// Subdivision stops at this interval width (`2⁻⁴⁴ ≈ 5.7e−14`); narrower undecided intervals
/// are clusters.
pub(crate) const MIN_WIDTH: f64 = 1.0 / (1u64 << 44) as f64;

/// At most this many intervals are visited per call; after that, undecided intervals are
/// clusters (a guard against pathological inputs; ordinary inputs visit far fewer).
pub(crate) const BUDGET: usize = 4096;

/// A polynomial `p(t) = Σᵢ cᵢ Bᵢᵏ(t)` of degree `k ≤ 48` in Bernstein form, with a bound `err` on
/// the absolute error of every coefficient (the exact polynomial has coefficients within `err`
/// of `cᵢ`).
///
/// The capacity `N` (coefficients, `k < N ≤ 49`) is chosen by the caller from the degree, so
/// that low degrees copy and subdivide small arrays.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bernstein<const N: usize = MAX_COEFFS> {
    k: usize,
    c: [f64; N],
    err: f64,
}

/// How the sign test classifies an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Class {
    /// Every coefficient certainly `> 0`: `p > 0`.
    Positive,
    /// Every coefficient certainly `< 0`: `p < 0`.
    Negative,
    /// Every coefficient certain, exactly one sign change: exactly one simple root inside.
    OneRoot,
    /// Every coefficient within `err` of 0: `|p| ≤ err`.
    Flat,
    /// None of the above: subdivide.
    Unknown,
}

/// `C(k, i)`, `i = 0..=k`, exact in `f64` for `k ≤ 48` (`C(48, 24) < 2⁵³`;
/// [`crate::math::binomial_row`]).
#[inline(always)]
fn binomials(k: usize) -> &'static [f64] {
    crate::math::binomial_row(k)
}

/// The root in `[0, 1]` of `c₀(1 − t)² + 2c₁t(1 − t) + c₂t²` when `c₀`, `c₂` have opposite
/// signs (then exactly one): `At² + Bt + C` with `A = c₀ − 2c₁ + c₂`, `B = 2(c₁ − c₀)`,
/// `C = c₀`, by the cancellation-free form of the quadratic formula.
fn quadratic_root(c0: f64, c1: f64, c2: f64) -> f64 {
    let (a, b, c) = (c0 - 2.0 * c1 + c2, 2.0 * (c1 - c0), c0);
    let disc = (b * b - 4.0 * a * c).max(0.0);
    let q = -0.5 * (b + b.signum() * crate::float::Float::sqrt(disc));
    let (r1, r2) = (q / a, c / q);
    if (0.0..=1.0).contains(&r1) {
        r1
    } else {
        r2
    }
}

/// De Casteljau at ½ of the coefficients `c[..=k]`: those of the halves `[0, ½]` and `[½, 1]`,
/// each reparametrised to `[0, 1]` (each level's values are midpoints: one rounding of at most
/// `u·max|c|` per level, `γ(k)·max|c|` in all) — the halving of [`Bernstein::split_half`] on a
/// bare array, for the bounding box's branch and bound on a coordinate (`bbox.rs`).
/// `split_half` keeps its own copy of these lines: written as a call to this function, it was
/// no longer inlined into the isolation (`Collector::visit`) and the root finder's users
/// (inflections, line crossings) were slower.
#[inline(always)]
pub(crate) fn halves<const N: usize>(c: &[f64; N], k: usize) -> ([f64; N], [f64; N]) {
    let mut w = *c;
    let mut left = [0.0; N];
    let mut right = [0.0; N];
    left[0] = w[0];
    right[k] = w[k];
    for level in 1..=k {
        for i in 0..=k - level {
            w[i] = 0.5 * (w[i] + w[i + 1]);
        }
        left[level] = w[0];
        right[k - level] = w[k - level];
    }
    (left, right)
}

/// `γ(m) = m·u/(1 − m·u)`, rounded up generously.
#[inline]
pub(crate) fn gamma(m: usize) -> f64 {
    1.01 * m as f64 * U
}

/// `(p, p′, p″)` at `t` of the cubic `c[..4]` by de Casteljau (six interpolations
/// `s·a + t·b`, no division; within the rounding bound of the Volk–Schumaker evaluation).
#[inline(always)]
fn cubic_jet(c: &[f64], t: f64) -> (f64, f64, f64) {
    let s = 1.0 - t;
    let (a0, a1, a2) = (
        s * c[0] + t * c[1],
        s * c[1] + t * c[2],
        s * c[2] + t * c[3],
    );
    let (b0, b1) = (s * a0 + t * a1, s * a1 + t * a2);
    (s * b0 + t * b1, 3.0 * (b1 - b0), 6.0 * (a2 - 2.0 * a1 + a0))
}

/// `xⁿ` by repeated squaring.
#[inline]
pub(crate) fn powi(mut x: f64, mut n: usize) -> f64 {
    let mut r = 1.0;
    while n > 0 {
        if n & 1 == 1 {
            r *= x;
        }
        x *= x;
        n >>= 1;
    }
    r
}

impl<const N: usize> Bernstein<N> {
    /// The polynomial with coefficients `c` (`1 ≤ len ≤ 49`) and coefficient error bound `err`.
    #[inline]
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) fn new(c: &[f64], err: f64) -> Self {
        let len = c.len().clamp(1, N);
        let mut a = [0.0; N];
        a[..len.min(c.len())].copy_from_slice(&c[..len.min(c.len())]);
        Bernstein {
            k: len - 1,
            c: a,
            err,
        }
    }

    /// The polynomial of degree `k < N` with the coefficients `c[..=k]` (the rest are
    /// ignored) and coefficient error bound `err`.
    #[inline(always)]
    pub(crate) fn from_array(k: usize, c: [f64; N], err: f64) -> Self {
        Bernstein {
            k: k.min(N - 1),
            c,
            err,
        }
    }

    /// The polynomial from a closure `i ↦ (cᵢ, error bound of cᵢ)`, `i = 0..=k`.
    #[inline]
    pub(crate) fn from_fn(k: usize, mut f: impl FnMut(usize) -> (f64, f64)) -> Self {
        let k = k.min(N - 1);
        let mut c = [0.0; N];
        let mut err: f64 = 0.0;
        for (i, x) in c.iter_mut().enumerate().take(k + 1) {
            let (v, e) = f(i);
            *x = v;
            err = err.max(e);
        }
        Bernstein { k, c, err }
    }

    /// The degree `k`.
    #[inline(always)]
    pub(crate) fn degree(&self) -> usize {
        self.k
    }

    /// The `k + 1` coefficients.
    #[inline(always)]
    pub(crate) fn coeffs(&self) -> &[f64] {
        &self.c[..=self.k]
    }

    /// The `k + 1` coefficients, to fill in place.
    #[inline(always)]
    pub(crate) fn coeffs_mut(&mut self) -> &mut [f64] {
        &mut self.c[..=self.k]
    }

    /// The coefficient error bound.
    #[inline(always)]
    pub(crate) fn err(&self) -> f64 {
        self.err
    }

    /// `maxᵢ |cᵢ|` (a bound of `|p|` on `[0, 1]`, convex hull property).
    #[inline]
    pub(crate) fn max_abs(&self) -> f64 {
        self.coeffs().iter().fold(0.0, |m: f64, x| m.max(x.abs()))
    }

    /// `minᵢ cᵢ` (a lower bound of `p` on `[0, 1]`).
    #[inline]
    pub(crate) fn min_coeff(&self) -> f64 {
        self.coeffs()
            .iter()
            .fold(f64::INFINITY, |m: f64, &x| m.min(x))
    }

    /// `p(t)` (Volk–Schumaker Horner, `O(k)`).
    #[inline]
    pub(crate) fn eval(&self, t: f64) -> f64 {
        crate::eval::horner_unchecked(self.coeffs(), t)
    }

    /// The derivative `p′ = k Σ (cᵢ₊₁ − cᵢ) Bᵢᵏ⁻¹` (degree `k − 1`; the zero constant for `k = 0`).
    /// (Built in place: no copy of the array, which is large in `compact` builds.)
    pub(crate) fn deriv(&self) -> Self {
        let k = self.k;
        let mut d = Bernstein {
            k: k.saturating_sub(1),
            c: [0.0; N],
            err: 0.0,
        };
        let kf = k as f64;
        let mut big: f64 = 0.0;
        for i in 0..k {
            let x = kf * (self.c[i + 1] - self.c[i]);
            d.c[i] = x;
            big = big.max(x.abs());
        }
        // Each input error enters twice, times k; a subtraction and a product round.
        d.err = if k == 0 {
            0.0
        } else {
            2.0 * kf * self.err + gamma(2) * big
        };
        d
    }

    /// The product `p·q` (degree `k + l ≤ 48`): `(pq)ₘ = Σ_{i+j=m} C(k,i)C(l,j)/C(k+l,m) pᵢ qⱼ`.
    /// The weights of each `m` are positive and sum to 1, so the error is at most
    /// `‖p‖·err_q + ‖q‖·err_p + err_p·err_q` plus `γ(k+l+4)·‖p‖·‖q‖` of rounding.
    pub(crate) fn mul<const M: usize>(&self, o: &Bernstein<M>) -> Self {
        let (k, l) = (self.k, o.k);
        let m = (k + l).min(N - 1);
        let (bk, bl, bm) = (binomials(k), binomials(l), binomials(m));
        let mut c = [0.0; N];
        for i in 0..=k {
            let a = self.c[i] * bk[i];
            for j in 0..=l.min(m - i) {
                c[i + j] += a * o.c[j] * bl[j];
            }
        }
        for (x, b) in c.iter_mut().zip(bm.iter()).take(m + 1) {
            *x /= *b;
        }
        let (pa, pb) = (self.max_abs(), o.max_abs());
        // The weighted sums above are formed as Σ (C(k,i)pᵢ)(C(l,j)qⱼ) / C(k+l,m): the same
        // terms, so the same relative rounding bound (the binomials are exact).
        let err = pa * o.err + pb * self.err + self.err * o.err + gamma(m + 4) * pa * pb;
        Bernstein { k: m, c, err }
    }

    /// `p + s·q` for polynomials of the same degree (`s = ±1` or any factor).
    pub(crate) fn add_scaled(&self, o: &Self, s: f64) -> Self {
        debug_assert_eq!(self.k, o.k);
        let mut c = self.c;
        for (x, y) in c.iter_mut().zip(o.c.iter()).take(self.k + 1) {
            *x += s * *y;
        }
        let sa = s.abs();
        let err = self.err + sa * o.err + gamma(2) * (self.max_abs() + sa * o.max_abs());
        Bernstein { k: self.k, c, err }
    }

    /// The two halves on `[0, ½]` and `[½, 1]`, each reparametrised to `[0, 1]` (de Casteljau
    /// at ½: each level's values are midpoints, one rounding of at most `u·max|c|` each), by
    /// [`Bernstein::split_half_in_place`] on a copy.
    #[inline]
    pub(crate) fn split_half(&self) -> (Self, Self) {
        let mut right = *self;
        let left = right.split_half_in_place();
        (left, right)
    }

    /// [`Bernstein::split_half`] in place: `self` becomes the right half, the left half is
    /// returned (no copy of the coefficients: what a search that no longer needs the whole
    /// piece uses). Level `j` of de Casteljau leaves its last value at `k − j`, which no
    /// later level touches: the right half is the working array itself.
    #[inline(never)]
    pub(crate) fn split_half_in_place(&mut self) -> Self {
        let k = self.k;
        self.err += gamma(k) * (self.max_abs() + self.err);
        let mut left = Bernstein {
            k,
            c: [0.0; N],
            err: self.err,
        };
        let right = &mut self.c;
        left.c[0] = right[0];
        #[allow(clippy::needless_range_loop)]
        for level in 1..=k {
            for i in 0..=k - level {
                right[i] = 0.5 * (right[i] + right[i + 1]);
            }
            left.c[level] = right[0];
        }
        left
    }

    /// Divides out a root at 0: with `c₀` replaced by 0 (a change of at most `|c₀|`, within
    /// `err` when the caller checked), `p = t·q`, `qᵢ = cᵢ₊₁·k/(i + 1)`.
    fn deflate_start(&self) -> Self {
        self.deflated(|i| (i + 1, i + 1))
    }

    /// Divides out a root at 1: `p = (1 − t)·q`, `qᵢ = cᵢ·k/(k − i)`.
    fn deflate_end(&self) -> Self {
        let k = self.k;
        self.deflated(|i| (i, k - i))
    }

    /// The quotient `qᵢ = c_{src(i)}·k/div(i)`, `i < k` (`at(i) = (src, div)`), of degree
    /// `k − 1`, with its error bound: `k·err` carried, plus two roundings of each `qᵢ`.
    #[inline]
    fn deflated(&self, at: impl Fn(usize) -> (usize, usize)) -> Self {
        let k = self.k;
        let kf = k as f64;
        let mut c = [0.0; N];
        for (i, x) in c.iter_mut().enumerate().take(k) {
            let (src, div) = at(i);
            *x = self.c[src] * (kf / div as f64);
        }
        let q = Bernstein {
            k: k - 1,
            c,
            err: 0.0,
        };
        let err = kf * self.err + gamma(2) * q.max_abs();
        Bernstein { err, ..q }
    }

    /// The sign test (module docs).
    pub(crate) fn classify(&self) -> Class {
        let e = self.err;
        let (mut pos, mut neg, mut changes) = (0usize, 0usize, 0usize);
        let mut last = 0i8;
        for &x in self.coeffs() {
            let s = if x > e {
                1
            } else if x < -e {
                -1
            } else if x.is_nan() {
                return Class::Unknown;
            } else {
                0
            };
            match s {
                1 => pos += 1,
                -1 => neg += 1,
                _ => {}
            }
            if s != 0 {
                if last != 0 && s != last {
                    changes += 1;
                }
                last = s;
            }
        }
        let len = self.k + 1;
        if pos == len {
            Class::Positive
        } else if neg == len {
            Class::Negative
        } else if pos + neg == 0 {
            Class::Flat
        } else if pos + neg == len && changes == 1 {
            Class::OneRoot
        } else {
            Class::Unknown
        }
    }

    /// `(p(t), p′(t))` by two Volk–Schumaker Horner passes without divisions but one, on the
    /// coefficients times their binomials (formed as they are used: nothing is stored),
    /// `aᵢ = C(k, i)·cᵢ` and `bᵢ = C(k − 1, i)·(cᵢ₊₁ − cᵢ)`: `p = sᵏ Σ aᵢ (t/s)ⁱ`,
    /// `p′ = k sᵏ⁻¹ Σ bᵢ (t/s)ⁱ` for `t ≤ ½` (in `s/t` and powers of `t` above), `s = 1 − t`.
    #[inline]
    fn value_slope(&self, t: f64) -> (f64, f64) {
        let k = self.k;
        let c = &self.c[..=k];
        if k == 0 {
            return (c[0], 0.0);
        }
        let (bk, bd) = (binomials(k), binomials(k - 1));
        let s = 1.0 - t;
        if t <= 0.5 {
            let u = t / s;
            let (mut p, mut q) = (bk[k] * c[k], bd[k - 1] * (c[k] - c[k - 1]));
            for i in (0..k - 1).rev() {
                p = p * u + bk[i + 1] * c[i + 1];
                q = q * u + bd[i] * (c[i + 1] - c[i]);
            }
            p = p * u + bk[0] * c[0];
            let sk1 = powi(s, k - 1);
            (p * sk1 * s, k as f64 * q * sk1)
        } else {
            let v = s / t;
            let (mut p, mut q) = (bk[0] * c[0], bd[0] * (c[1] - c[0]));
            for i in 1..k {
                p = p * v + bk[i] * c[i];
                q = q * v + bd[i] * (c[i + 1] - c[i]);
            }
            p = p * v + bk[k] * c[k];
            let tk1 = powi(t, k - 1);
            (p * tk1 * t, k as f64 * q * tk1)
        }
    }

    /// A bound `M₂ ≥ |p″|` on `[0, 1]`: `p″ = k(k − 1) Σ Δ²cᵢ Bᵢᵏ⁻²` lies in the convex hull
    /// of its coefficients, so `M₂ = k(k − 1)·maxᵢ |cᵢ₊₂ − 2cᵢ₊₁ + cᵢ|`, rounded up by
    /// `16u·maxᵢ |cᵢ|` for the rounding of the differences (0 for `k < 2`).
    fn second_derivative_bound(&self) -> f64 {
        let k = self.k;
        if k < 2 {
            return 0.0;
        }
        let c = &self.c[..=k];
        let (mut d2, mut m): (f64, f64) = (0.0, 0.0);
        for w in c.windows(3) {
            d2 = d2.max((w[2] - 2.0 * w[1] + w[0]).abs());
            m = m.max(w[0].abs());
        }
        m = m.max(c[k - 1].abs()).max(c[k].abs());
        (k * (k - 1)) as f64 * (d2 + 16.0 * U * m)
    }

    /// The root in `(0, 1)` of a polynomial with `c₀` and `cₖ` of certain opposite signs
    /// ([`Class::OneRoot`]): [`Bernstein::newton`] to a few ulps.
    pub(crate) fn refine_root(&self) -> f64 {
        self.newton(0.0).0
    }

    /// [`Bernstein::refine_root`] and `|p′|` at the last Newton iterate (within the last step
    /// of the root: the slope is for the conditioning of the root, not to full precision).
    pub(crate) fn refine_root_with_slope(&self) -> (f64, f64) {
        self.newton(0.0)
    }

    /// A point `x` of the bracket of the root `r` of a [`Class::OneRoot`] polynomial with
    /// `|∫ᵣˣ p| ≤ budget` (within rounding, below): what a minimum of `D` needs of a root of
    /// its derivative `p = D′` (`nearest.rs`, where `budget` is from the distance tolerance);
    /// also stops at the ulps of [`Bernstein::refine_root`], whichever comes first.
    pub(crate) fn refine_root_within(&self, budget: f64) -> f64 {
        self.newton(budget).0
    }

    /// [`Bernstein::newton_in`] on `(0, 1)` from the zero crossing of the control polygon (for
    /// `k = 2` from the closed form, so that one step polishes it).
    fn newton(&self, budget: f64) -> (f64, f64) {
        let k = self.k;
        let (c0, ck) = (self.c[0], self.c[k]);
        let x = if k == 2 {
            quadratic_root(c0, self.c[1], ck)
        } else {
            // Where the control polygon crosses zero (its one sign change).
            let c = self.coeffs();
            let j = (0..k)
                .find(|&j| (c[j] < 0.0) != (c[j + 1] < 0.0))
                .unwrap_or(0);
            (j as f64 + c[j] / (c[j] - c[j + 1])) / k as f64
        };
        self.newton_in((0.0, 1.0), x, c0 < 0.0, budget)
    }

    /// The root of `p` in a bracket `(lo, hi) ⊆ [0, 1]` holding its only root there (`p(lo) < 0`
    /// when `neg_at_a`), from `x` (the middle when `x` is not inside), and `|p′|` at the last
    /// iterate. Newton's method (for `k = 3` Halley's step `x − δ/(1 − δp″/(2p′))` where its
    /// correction is at most ½, `p″` coming with de Casteljau), safeguarded by the bracket (a
    /// step outside it, or one not at most half the previous step, is replaced by bisection),
    /// until `|p|` is below its rounding bound (then one last step), or the step or the
    /// bracket is below a few ulps of `t`, or the Newton step is **provably** converged: from
    /// `x` with `f = p(x)`, `m = |p′(x)|`, step `δ = f/p′(x)`, and `M₂ ≥ |p″|` on `[0, 1]`
    /// ([`Bernstein::second_derivative_bound`]), when `4M₂|δ| ≤ m` then `|p′| ≥ m/2` within
    /// `2|δ|` of `x`, so `p(x − 2δ)` has the sign opposite to `f` (or vanishes) and the root
    /// `r` lies between (the only one in `(lo, hi)`, when `x − 2δ` is inside it):
    /// `|x − r| ≤ 2|δ|`, and Taylor's formula at `x` gives for `x′ = x − δ`
    /// `|x′ − r| = |p″(ξ)|(x − r)²/(2m) ≤ e = 2M₂δ²/m`. The iteration ends at `x′` when
    /// `e ≤ ε|x′|` (below an ulp of `x′`), or when `∫ᵣ^x′ |p| ≤ (m + M₂·3|δ|)·e²/2 ≤ m·e²`
    /// (plus the coefficient error `err`'s share: the root of the exact polynomial is within
    /// `2·err/m` of `r`) is within `budget`. These bounds are for the computed polynomial in
    /// exact arithmetic: the evaluation's rounding moves the iterates by up to its bound over
    /// `m`, as for the other stops. Not inlined: one copy for every caller (the line
    /// crossings', the cubic's and the nearest point's refinements).
    #[inline(never)]
    fn newton_in(
        &self,
        (mut a, mut b): (f64, f64),
        mut x: f64,
        neg_at_a: bool,
        budget: f64,
    ) -> (f64, f64) {
        let k = self.k;
        let (lo, hi) = (a, b);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        // |p(x)| below this is at the rounding floor of the evaluation (the coefficients are
        // taken as given: Newton converges to the root of the computed polynomial).
        let noise = gamma(4 * (k + 1)) * self.max_abs();
        let m2 = self.second_derivative_bound();
        let mut prev_step = f64::INFINITY;
        let mut slope = 0.0;
        for _ in 0..128 {
            // p″ for Halley's step where it is free (the cubic's de Casteljau), else NaN.
            let (f, df, ddf) = if k == 3 {
                cubic_jet(&self.c[..4], x)
            } else {
                let (f, df) = self.value_slope(x);
                (f, df, f64::NAN)
            };
            slope = df.abs();
            if f.abs() <= noise {
                // One more Newton step from a root within rounding, if it stays in the
                // bracket.
                let nx = x - f / df;
                return (if nx > a && nx < b { nx } else { x }, slope);
            }
            if (f < 0.0) == neg_at_a {
                a = x;
            } else {
                b = x;
            }
            let small = 2.0 * f64::EPSILON * x.abs().max(f64::MIN_POSITIVE);
            if b - a <= small {
                return (0.5 * (a + b), slope);
            }
            let step = f / df;
            let nx = x - step;
            // Newton while it stays in the bracket and its steps at least halve; else
            // bisect.
            if nx > a && nx < b && step.abs() <= 0.5 * prev_step {
                if step.abs() <= small {
                    return (nx, slope);
                }
                let far = x - 2.0 * step;
                if 4.0 * m2 * step.abs() <= slope && far > lo && far < hi {
                    let e = 2.0 * m2 * step * step / slope;
                    if e <= f64::EPSILON * nx {
                        return (nx, slope);
                    }
                    let e = e + 2.0 * self.err / slope;
                    if e * (slope * e + self.err) <= budget {
                        return (nx, slope);
                    }
                }
                // Halley's step x − δ/(1 − δp″/(2p′)) (cubic convergence) when its correction
                // is moderate and it stays in the bracket.
                let mut next = nx;
                if k == 3 {
                    let h = step * ddf / (2.0 * df);
                    let hx = x - step / (1.0 - h);
                    if h.abs() <= 0.5 && hx > a && hx < b {
                        next = hx;
                    }
                }
                prev_step = (x - next).abs();
                x = next;
            } else {
                x = 0.5 * (a + b);
                prev_step = b - a;
            }
        }
        (x, slope)
    }
}

impl<const N: usize> Bernstein<N> {
    /// Newton steps from `x ∈ (lo, hi)`, a root of this polynomial isolated in `(lo, hi)`
    /// and refined on a subdivided piece, on the **compensated** value of this (the whole)
    /// polynomial — compensated Volk–Schumaker ([`crate::accurate`]): as if in twice the
    /// working precision, its coefficients taken as exact — with the slope from the plain
    /// evaluation; at most 3 steps, each kept only while it stays in `(lo, hi)` and shrinks
    /// the compensated `|p|`. The piece's coefficients carry the rounding of the subdivision
    /// (`err`, relative to the whole polynomial's size), which moves a root where `p′` is
    /// small — near a double root — by `≈ err/|p′|`; this removes that error (`ACCURACY.md`,
    /// "Compensated root refinement").
    pub(crate) fn polish_compensated(&self, mut x: f64, (lo, hi): (f64, f64)) -> f64 {
        let k = self.k;
        let bk = binomials(k);
        let (mut h, mut l) = ([0.0; N], [0.0; N]);
        for i in 0..=k {
            h[i] = self.c[i];
            // C(k, i)·cᵢ = fl(C(k, i)·cᵢ) + l exactly (TwoProd).
            l[i] = crate::accurate::eft::two_prod(bk[i], self.c[i]).1;
        }
        let value = |t: f64| {
            let r = crate::accurate::horner::eval::<f64, false>(&h[..=k], &l[..=k], 0.0, t);
            r.v + r.e
        };
        let mut f = value(x);
        for _ in 0..3 {
            if f == 0.0 {
                break;
            }
            let (_, df) = self.value_slope(x);
            let nx = x - f / df;
            if !(nx > lo && nx < hi) || nx == x {
                break;
            }
            let nf = value(nx);
            if nf.abs() >= f.abs() {
                break;
            }
            (x, f) = (nx, nf);
        }
        x
    }
}

/// The sign change of `f` in `[a, b]` (`f(a) < 0` when `neg_at_a`) by bisection, to adjacent
/// floats.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, neg_at_a: bool) -> f64 {
    for _ in 0..128 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let v = f(m);
        if v == 0.0 {
            return m;
        }
        if (v < 0.0) == neg_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The roots of a polynomial on `[0, 1]` ([`roots`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RootSet {
    /// Ascending, in `[0, 1]`, end points included when they are roots.
    pub(crate) roots: FixedVec<f64, MAX_COEFFS>,
    /// The polynomial is within its error bound of 0 on all of `[0, 1]` (no roots listed).
    pub(crate) vanishes: bool,
}

/// The collector of [`roots`]: isolated roots and merged clusters, in ascending order.
///
/// Not generic over the callbacks (`dyn`: one root per call, nothing to inline), so that the
/// subdivision is compiled once per capacity `N`, not once per call site.
struct Collector<'a, const N: usize> {
    out: &'a mut dyn FnMut(f64),
    /// Whether a simple root where `p` falls (`true`: from `+` to `−`) or rises is wanted.
    want: &'a dyn Fn(bool) -> bool,
    /// The last parameter passed to `out`.
    last: f64,
    /// The whole polynomial on `[0, 1]`.
    poly: &'a Bernstein<N>,
    /// A pending cluster `(lo, hi, best t, |p(best t)|)`.
    cluster: Option<(f64, f64, f64, f64)>,
    visits: usize,
    /// Polish ill-conditioned isolated roots on the whole polynomial's compensated value.
    compensate: bool,
}

impl<const N: usize> Collector<'_, N> {
    fn push(&mut self, t: f64) {
        if self.last != t {
            self.last = t;
            (self.out)(t);
        }
    }

    /// Ends the pending cluster `[a, b]`: its parameter is — when the derivative of the whole
    /// polynomial changes sign across it — the root of `p′` there (by bisection on `p′`, well
    /// conditioned at a double root of `p`), else — when `p` changes sign across it (an odd
    /// multiplicity) — a sign change of `p` (bisection), else the best point found in it.
    fn flush(&mut self) {
        if let Some((a, b, t, _)) = self.cluster.take() {
            let deriv = self.poly.deriv();
            let (da, db) = (deriv.eval(a), deriv.eval(b));
            let (pa, pb) = (self.poly.eval(a), self.poly.eval(b));
            let t = if b > a && da * db < 0.0 {
                bisect(|x| deriv.eval(x), a, b, da < 0.0)
            } else if b > a && pa * pb < 0.0 {
                bisect(|x| self.poly.eval(x), a, b, pa < 0.0)
            } else {
                t
            };
            self.push(t);
        }
    }

    fn root(&mut self, t: f64) {
        self.flush();
        self.push(t);
    }

    fn cluster(&mut self, lo: f64, hi: f64, t: f64, v: f64) {
        match &mut self.cluster {
            Some(c) if c.1 >= lo => {
                c.1 = c.1.max(hi);
                if v < c.3 {
                    c.2 = t;
                    c.3 = v;
                }
            }
            _ => {
                self.flush();
                self.cluster = Some((lo, hi, t, v));
            }
        }
    }

    /// Reports the cluster `[lo, hi]` of `p` (local parameter on `[0, 1]`).
    fn cluster_of(&mut self, p: &Bernstein<N>, lo: f64, hi: f64) {
        let w = hi - lo;
        let k = p.degree();
        let mut best = (lo, p.coeffs()[0].abs());
        let mut consider = |s: f64, v: f64| {
            if v < best.1 {
                best = (lo + w * s, v);
            }
        };
        consider(1.0, p.coeffs()[k].abs());
        consider(0.5, p.eval(0.5).abs());
        if k >= 2 {
            let d = p.deriv();
            if d.classify() == Class::OneRoot {
                let s = d.refine_root();
                consider(s, p.eval(s).abs());
            }
        }
        self.cluster(lo, hi, best.0, best.1);
    }

    fn visit(&mut self, input: &Bernstein<N>, lo: f64, hi: f64) {
        self.visits += 1;
        // The deflated quotient, when there is one (no copy otherwise).
        let mut quotient: Bernstein<N>;
        let mut p = input;
        // Roots at the ends (within rounding): report and divide out.
        let mut end_roots = 0;
        let mut start_root = false;
        while p.k >= 1 {
            let (e, k) = (p.err, p.k);
            // Every other coefficient beyond (k + 1)·err: the quotient is certain everywhere
            // (its coefficients are cᵢ₊₁·k/(i + 1), its error bound k·err).
            let clear =
                |r: core::ops::Range<usize>| p.c[r].iter().all(|x| x.abs() > (k + 1) as f64 * e);
            if p.c[0].abs() <= e && clear(1..k + 1) {
                if !start_root {
                    self.cluster(lo, lo, lo, 0.0);
                    start_root = true;
                }
                quotient = p.deflate_start();
                p = &quotient;
            } else if p.c[k].abs() <= e && clear(0..k) {
                end_roots += 1;
                quotient = p.deflate_end();
                p = &quotient;
            } else {
                break;
            }
        }
        match p.classify() {
            Class::Positive | Class::Negative => {}
            Class::Flat => self.cluster_of(p, lo, hi),
            Class::OneRoot => {
                if (self.want)(p.c[0] > 0.0) {
                    let (s, slope) = p.refine_root_with_slope();
                    let mut t = lo + (hi - lo) * s;
                    // The piece's coefficient error can move the root by `≈ err/|p′|` (in
                    // `s`): when that is beyond `256ε` of `t` (near a double root; a simple
                    // root of a piece of the first levels: a few ε), polish on the whole
                    // polynomial.
                    if self.compensate && hi - lo < 1.0 {
                        let moved = (k_err(p) / slope) * (hi - lo);
                        if moved > 256.0 * f64::EPSILON * t.abs() {
                            t = self.poly.polish_compensated(t, (lo, hi));
                        }
                    }
                    self.root(t);
                }
            }
            Class::Unknown => {
                if hi - lo <= MIN_WIDTH || self.visits >= BUDGET {
                    self.cluster_of(p, lo, hi);
                } else {
                    let mid = 0.5 * (lo + hi);
                    let (l, r) = p.split_half();
                    self.visit(&l, lo, mid);
                    self.visit(&r, mid, hi);
                }
            }
        }
        if end_roots > 0 {
            self.cluster(hi, hi, hi, 0.0);
        }
    }
}

/// The rounding bound of a piece's value: its coefficient error plus the evaluation's.
fn k_err<const N: usize>(p: &Bernstein<N>) -> f64 {
    p.err + gamma(4 * (p.k + 1)) * p.max_abs()
}

/// Calls `f` with every root of `p` in `[0, 1]`, ascending (module docs: isolation, clusters,
/// guarantee); returns `false` (and calls nothing) when `p` vanishes.
pub(crate) fn for_each_root<const N: usize>(p: &Bernstein<N>, f: impl FnMut(f64)) -> bool {
    for_each_root_where(p, |_| true, f)
}

/// [`for_each_root`], skipping the simple roots (isolated, or of the closed forms) where `p`
/// falls from `+` to `−` when `want(true)` is false, and those where it rises when
/// `want(false)` is: a skipped root costs no refinement (the bounding box needs only the
/// maxima of a coordinate, or only its minima, where only one side of its control polygon
/// overhangs the end points). Roots at the ends and clusters (where the direction is not
/// certain) are always reported.
pub(crate) fn for_each_root_where<const N: usize>(
    p: &Bernstein<N>,
    want: impl Fn(bool) -> bool,
    mut f: impl FnMut(f64),
) -> bool {
    // Degrees 1 and 2 with certain coefficients in closed form, before the (not inlined)
    // general isolation: the common case of the boxes of cubics pays no call into it.
    if p.k <= 2 && p.coeffs().iter().all(|x| x.abs() > p.err) {
        if let Some(done) = low_degree(p, &want, &mut f) {
            return done;
        }
    }
    if !COMPACT && p.k == 3 {
        if let Some(done) = cubic(p, &want, &mut f) {
            return done;
        }
    }
    collect(p, &want, &mut f, true)
}

/// Degree 3 between its critical points, without subdivision: the roots of
/// `p′/3 = Σ (cᵢ₊₁ − cᵢ) Bᵢ²` in `(0, 1)` (none when those three differences are certainly of
/// one sign, or the discriminant is certainly negative; else the cancellation-free quadratic
/// formula) cut `[0, 1]` into pieces on which `p` is monotone, and each piece whose end
/// values have certain opposite signs (beyond the rounding bound of the coefficients and
/// the evaluation, `err + γ(16)·max|cᵢ|`) holds exactly one root, a simple one, refined by
/// [`Bernstein::newton_in`] on the whole polynomial (from the crossing of the control
/// polygon when there is one piece, of the chord of the piece's end values else), then the
/// compensated polish when the rounding bound over the slope is beyond `256ε` of it, as for
/// an isolated root of the general isolation. A piece with end values of one certain sign
/// has no root. `None` (the general isolation decides: clusters, roots at the ends) when an
/// end coefficient or a value at a critical point is within that bound of 0, or when the
/// discriminant is within `10⁻⁸` of its scale (two critical points too close for the
/// formula: at rounding level, the computed critical points are then within a relative
/// `≈ u·10⁴` of the exact ones, and `p` there within `≈ u²·10⁸·max|cᵢ|`, far below the bound,
/// of its extremum). Not inlined: one copy per capacity, not one per caller's closures. Not
/// in `compact` builds: in the npm package it measured no faster `intersectLine` beyond the
/// noise of interleaved runs for about 2 KB more `.wasm` (wasm/README.md, "Size"); those
/// cubics take the general isolation.
#[inline(never)]
fn cubic<const N: usize>(
    p: &Bernstein<N>,
    want: &dyn Fn(bool) -> bool,
    f: &mut dyn FnMut(f64),
) -> Option<bool> {
    let c = p.coeffs();
    let floor = k_err(p);
    if !(c[0].abs() > floor && c[3].abs() > floor) {
        return None;
    }
    let (d0, d1, d2) = (c[1] - c[0], c[2] - c[1], c[3] - c[2]);
    // The differences' own error: the two coefficient errors and one rounding.
    let de = 2.0 * p.err + gamma(1) * p.max_abs();
    let monotone = (d0 > de && d1 > de && d2 > de) || (d0 < -de && d1 < -de && d2 < -de);
    // The cuts 0, the critical points in (0, 1), 1, and p there.
    let (mut cuts, mut vals, mut n) = ([0.0f64; 4], [0.0f64; 4], 1);
    vals[0] = c[0];
    if !monotone {
        let (a, b, cc) = (d0 - 2.0 * d1 + d2, 2.0 * (d1 - d0), d0);
        let disc = b * b - 4.0 * a * cc;
        let scale = b * b + (4.0 * a * cc).abs();
        if disc.is_nan() || disc.abs() <= 1e-8 * scale {
            return None;
        }
        if disc > 0.0 {
            let q = -0.5 * (b + b.signum() * crate::float::Float::sqrt(disc));
            let (mut r1, mut r2) = (q / a, cc / q);
            if r1 > r2 {
                core::mem::swap(&mut r1, &mut r2);
            }
            for r in [r1, r2] {
                if r > 0.0 && r < 1.0 {
                    let v = cubic_jet(c, r).0;
                    if v.is_nan() || v.abs() <= floor {
                        return None;
                    }
                    cuts[n] = r;
                    vals[n] = v;
                    n += 1;
                }
            }
        }
    }
    cuts[n] = 1.0;
    vals[n] = c[3];
    for i in 0..n {
        let ((u, w), (pu, pw)) = ((cuts[i], cuts[i + 1]), (vals[i], vals[i + 1]));
        if (pu < 0.0) != (pw < 0.0) && want(pu > 0.0) {
            // The start: the crossing of the control polygon on the monotone [0, 1]; else
            // from the shape of p between its ends, ρ = pu/(pu − pw) ∈ (0, 1) the fraction of
            // the rise: between two critical points p is exactly pu + (pw − pu)(3σ² − 2σ³),
            // whose inverse is ≈ √(ρ/3)(1 + 0.45ρ) (within 0.006 for ρ ≤ ½, mirrored above);
            // with one critical end it is ≈ a parabola with its vertex there.
            let rho = pu / (pu - pw);
            let sigma = |r: f64| crate::float::Float::sqrt(r / 3.0) * (1.0 + 0.45 * r);
            let x = if n == 1 {
                let j = (0..3)
                    .find(|&j| (c[j] < 0.0) != (c[j + 1] < 0.0))
                    .unwrap_or(0);
                (j as f64 + c[j] / (c[j] - c[j + 1])) / 3.0
            } else if i > 0 && i + 1 < n {
                let f = if rho <= 0.5 {
                    sigma(rho)
                } else {
                    1.0 - sigma(1.0 - rho)
                };
                u + (w - u) * f
            } else if i > 0 {
                u + (w - u) * crate::float::Float::sqrt(rho)
            } else {
                w - (w - u) * crate::float::Float::sqrt(1.0 - rho)
            };
            let (mut t, slope) = p.newton_in((u, w), x, pu < 0.0, 0.0);
            if floor / slope > 256.0 * f64::EPSILON * t {
                t = p.polish_compensated(t, (u, w));
            }
            f(t);
        }
    }
    Some(true)
}

/// The general isolation of [`for_each_root_where`] (after its closed forms), with the
/// callbacks behind `dyn` (compiled once per capacity).
#[inline(never)]
fn collect<const N: usize>(
    p: &Bernstein<N>,
    want: &dyn Fn(bool) -> bool,
    f: &mut dyn FnMut(f64),
    compensate: bool,
) -> bool {
    if p.classify() == Class::Flat {
        return false;
    }
    let mut c = Collector {
        out: f,
        want,
        last: f64::NAN,
        poly: p,
        cluster: None,
        visits: 0,
        compensate,
    };
    c.visit(p, 0.0, 1.0);
    c.flush();
    true
}

/// Degrees 1 and 2 with every coefficient certain (so no root at 0 or 1) in closed form, each
/// root polished by one Newton step; `None` (use the general isolation) for a quadratic whose
/// discriminant is within `10⁻⁸` of its scale (two roots too close for the formula).
fn low_degree<const N: usize>(
    p: &Bernstein<N>,
    want: &dyn Fn(bool) -> bool,
    f: &mut dyn FnMut(f64),
) -> Option<bool> {
    let c = p.coeffs();
    if p.k == 0 {
        return Some(true);
    }
    if p.k == 1 {
        if (c[0] < 0.0) != (c[1] < 0.0) && want(c[0] > 0.0) {
            f(c[0] / (c[0] - c[1]));
        }
        return Some(true);
    }
    let (a, b, cc) = (c[0] - 2.0 * c[1] + c[2], 2.0 * (c[1] - c[0]), c[0]);
    let disc = b * b - 4.0 * a * cc;
    let scale = b * b + (4.0 * a * cc).abs();
    if disc.abs() <= 1e-8 * scale {
        return None;
    }
    if disc < 0.0 {
        return Some(true);
    }
    let q = -0.5 * (b + b.signum() * crate::float::Float::sqrt(disc));
    let (mut r1, mut r2) = (q / a, cc / q);
    if r1 > r2 {
        core::mem::swap(&mut r1, &mut r2);
    }
    for r in [r1, r2] {
        // Falling where the derivative 2ar + b is negative.
        if r > 0.0 && r < 1.0 && want(2.0 * a * r + b < 0.0) {
            let (v, d) = ((a * r + b) * r + cc, 2.0 * a * r + b);
            let x = r - v / d;
            f(if x > 0.0 && x < 1.0 { x } else { r });
        }
    }
    Some(true)
}

/// Every root of `p` in `[0, 1]`, ascending, as a list ([`for_each_root`]).
pub(crate) fn roots<const N: usize>(p: &Bernstein<N>) -> RootSet {
    let mut out = FixedVec::new();
    let vanishes = !for_each_root(p, |t| {
        out.push(t);
    });
    RootSet {
        roots: out,
        vanishes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Π (t − rᵢ)` in Bernstein form, as a product of exact linear factors.
    fn product(rs: &[f64]) -> Bernstein {
        rs.iter()
            .fold(Bernstein::<MAX_COEFFS>::new(&[1.0], 0.0), |p, &r| {
                p.mul(&Bernstein::<2>::new(&[-r, 1.0 - r], 0.0))
            })
    }

    fn found(p: &Bernstein) -> Vec<f64> {
        roots(p).roots.to_vec()
    }

    #[test]
    fn simple_roots_of_a_product() {
        let rs = [0.1, 0.25, 0.5, 0.9];
        let got = found(&product(&rs));
        assert_eq!(got.len(), 4, "{got:?}");
        for (g, r) in got.iter().zip(rs) {
            assert!((g - r).abs() < 1e-15, "{g} vs {r}");
        }
    }

    /// Degree 3 between the critical points (`cubic`): three simple roots, the `want`
    /// filter by direction, a double root (the general isolation's cluster) and roots at the
    /// ends (deflation), against the exact factors.
    #[test]
    fn cubics_between_critical_points() {
        let p = product(&[0.1, 0.5, 0.9]);
        assert_eq!(p.degree(), 3);
        let got = found(&p);
        assert_eq!(got.len(), 3, "{got:?}");
        for (g, r) in got.iter().zip([0.1, 0.5, 0.9]) {
            assert!((g - r).abs() < 1e-15, "{g} vs {r}");
        }
        // p < 0 at 0: rising at 0.1 and 0.9, falling at 0.5.
        let pick = |falling: bool| {
            let mut v = Vec::new();
            for_each_root_where(&p, |f| f == falling, |t| v.push(t));
            v
        };
        // The wanted roots are always reported; the cubic path (not in compact builds, where
        // 0.5 is a root at a split point, always reported) skips the others.
        let (fall, rise) = (pick(true), pick(false));
        let has = |v: &[f64], r: f64| v.iter().any(|t| (t - r).abs() < 1e-15);
        assert!(
            has(&fall, 0.5) && has(&rise, 0.1) && has(&rise, 0.9),
            "{fall:?} {rise:?}"
        );
        if !COMPACT {
            assert!(fall.len() == 1 && rise.len() == 2, "{fall:?} {rise:?}");
        }
        let got = found(&product(&[0.3, 0.3, 0.8]));
        assert_eq!(got.len(), 2, "{got:?}");
        assert!(
            (got[0] - 0.3).abs() < 1e-7 && (got[1] - 0.8).abs() < 1e-14,
            "{got:?}"
        );
        assert_eq!(found(&product(&[0.0, 0.5, 1.0])), vec![0.0, 0.5, 1.0]);
    }

    /// The refinement to a budget on `|∫ᵣˣ p|`: `p = (t − r)(t + 1)(t + 2)`, whose integral
    /// from `r` is `F(x) − F(r)` with `F(t) = t⁴/4 + (3 − r)t³/3 + (2 − 3r)t²/2 − 2rt`.
    #[test]
    fn refinement_within_a_budget() {
        for r in [0.3, 0.71, 0.05, 0.97] {
            let p = product(&[r, -1.0, -2.0]);
            let f = |t: f64| {
                t.powi(4) / 4.0 + (3.0 - r) * t.powi(3) / 3.0 + (2.0 - 3.0 * r) * t * t / 2.0
                    - 2.0 * r * t
            };
            for budget in [1e-1, 1e-3, 1e-6, 1e-10, 0.0] {
                let x = p.refine_root_within(budget);
                let got = f(x) - f(r);
                assert!(
                    (0.0..=budget + 1e-15).contains(&got.abs()) && (0.0..=1.0).contains(&x),
                    "r = {r}, budget {budget}: x = {x}, ∫ = {got}"
                );
            }
            assert!((p.refine_root() - r).abs() <= 2.0 * f64::EPSILON * r);
        }
    }

    #[test]
    fn double_root_once() {
        let got = found(&product(&[0.3, 0.3]));
        assert_eq!(got.len(), 1, "{got:?}");
        assert!((got[0] - 0.3).abs() < 1e-12, "{got:?}");
    }

    #[test]
    fn roots_at_and_near_the_ends() {
        let got = found(&product(&[0.0, 1.0]));
        assert_eq!(got, vec![0.0, 1.0]);
        let got = found(&product(&[1e-12, 1.0 - 1e-12]));
        assert_eq!(got.len(), 2, "{got:?}");
        assert!((got[0] - 1e-12).abs() < 1e-24, "{got:?}");
        assert!((got[1] - (1.0 - 1e-12)).abs() < 2e-16, "{got:?}");
    }

    #[test]
    fn clustered_double_and_triple_roots() {
        // A double root at a split point, and one next to a simple root.
        let got = found(&product(&[0.5, 0.5]));
        assert_eq!(got.len(), 1, "{got:?}");
        assert!((got[0] - 0.5).abs() < 1e-12, "{got:?}");
        // Two roots 1e-9 apart: below the rounding resolution of the coefficients, one
        // parameter within 1e-9 of both, or both to 1e-12.
        let (a, b) = (0.5, 0.5 + 1e-9);
        let got = found(&product(&[a, b]));
        match got.len() {
            1 => assert!(
                (got[0] - a).abs() <= 1e-9 && (got[0] - b).abs() <= 1e-9,
                "{got:?}"
            ),
            2 => assert!(
                (got[0] - a).abs() < 1e-12 && (got[1] - b).abs() < 1e-12,
                "{got:?}"
            ),
            _ => panic!("{got:?}"),
        }
        let got = found(&product(&[0.2, 0.7, 0.7, 0.7]));
        assert_eq!(got.len(), 2, "{got:?}");
        assert!(
            (got[0] - 0.2).abs() < 1e-14 && (got[1] - 0.7).abs() < 1e-5,
            "{got:?}"
        );
    }

    #[test]
    fn wilkinson_like() {
        // Π (t − j/21), j = 1..=20: 20 simple, evenly spaced roots (degree 20).
        let rs: Vec<f64> = (1..=20).map(|j| j as f64 / 21.0).collect();
        let got = found(&product(&rs));
        assert_eq!(got.len(), 20, "{got:?}");
        for (g, r) in got.iter().zip(&rs) {
            assert!((g - r).abs() < 1e-10, "{g} vs {r}");
        }
    }

    /// The compensated polish on near-double roots. Cubics `K·(t − r₁)(t − r₂)(t + 1)` in
    /// Bernstein form (`r₂ = r₁ + δ`), their coefficients rounded to integers (`K = 2⁵²`,
    /// exact in `f64`): the computed polynomial is the exact one, and its roots are found by
    /// bisection on the exact sign (`BigInt`, `t = m/2⁶⁴`) to `2⁻⁶⁴`. The roots are isolated by
    /// the root finder without and with the compensated polish. The polish must never be
    /// worse (beyond 2 ulps) and must leave every root within 2 ulps; `--nocapture` prints the
    /// table of ACCURACY.md ("Compensated root refinement").
    #[test]
    fn compensated_polish_near_double_roots() {
        use num_bigint::BigInt;
        // The exact sign of Σ cᵢ C(3, i) tⁱ (1 − t)³⁻ⁱ at t = m/2⁶⁴, times 2¹⁹².
        let sign_at = |c: &[f64; 4], m: u64| {
            let t = BigInt::from(m);
            let s: BigInt = (BigInt::from(1u8) << 64usize) - &t;
            let mut sum = BigInt::from(0u8);
            for (i, ci) in c.iter().enumerate() {
                let w = BigInt::from(*ci as i64) * BigInt::from([1u8, 3, 3, 1][i]);
                sum += w * t.pow(i as u32) * s.pow(3 - i as u32);
            }
            sum.sign()
        };
        // The root in [lo, hi] (a sign change there) to 2⁻⁶⁴, as f64.
        let exact_root = |c: &[f64; 4], lo: f64, hi: f64| {
            let scale = 18446744073709551616.0; // 2⁶⁴
            let (mut a, mut b) = ((lo * scale) as u64, (hi * scale) as u64);
            let sa = sign_at(c, a);
            while b - a > 1 {
                let m = a + (b - a) / 2;
                if sign_at(c, m) == sa {
                    a = m;
                } else {
                    b = m;
                }
            }
            a as f64 / scale
        };
        let mut unit = crate::geometry::test_uniform(0x2026_1217);
        std::println!(
            "| δ = r₂ − r₁ | roots | plain: max / median error (ulps of r) | polished: max / median (ulps) | roots polished |"
        );
        std::println!("|---|---|---|---|---|");
        for e in 1..=6 {
            let delta = 10f64.powi(-e);
            let (mut plain, mut comp, mut polished) = (Vec::new(), Vec::new(), 0usize);
            for _ in 0..300 {
                let r1 = 0.1 + 0.7 * unit();
                let r2 = r1 + delta;
                // (t − r₁)(t − r₂)(t + 1): its Bernstein coefficients (blossom at 0/1 triples).
                let blossom = |u: [f64; 3]| {
                    let (e1, e2, e3) = (
                        u[0] + u[1] + u[2],
                        u[0] * u[1] + u[0] * u[2] + u[1] * u[2],
                        u[0] * u[1] * u[2],
                    );
                    // t³ − (r₁ + r₂ − 1)t² + (r₁r₂ − r₁ − r₂)t + r₁r₂, blossomed.
                    let (b2, b1, b0) = (-(r1 + r2 - 1.0), r1 * r2 - r1 - r2, r1 * r2);
                    e3 + b2 * e2 / 3.0 + b1 * e1 / 3.0 + b0
                };
                let k = (1u64 << 52) as f64 / 4.0;
                let c = [
                    (k * blossom([0.0, 0.0, 0.0])).round(),
                    (k * blossom([0.0, 0.0, 1.0])).round(),
                    (k * blossom([0.0, 1.0, 1.0])).round(),
                    (k * blossom([1.0, 1.0, 1.0])).round(),
                ];
                let p = Bernstein::<4>::new(&c, 0.0);
                let found = |compensate: bool| {
                    let mut v = Vec::new();
                    assert!(collect(&p, &|_| true, &mut |t| v.push(t), compensate));
                    v
                };
                let (plain_roots, comp_roots) = (found(false), found(true));
                assert_eq!(plain_roots.len(), comp_roots.len());
                for (&tp, &tc) in plain_roots.iter().zip(&comp_roots) {
                    // The exact root next to tp: bracketed within 2⁻³⁰ (the roots are ≥ δ apart).
                    let w = (delta * 0.25).min(1e-9);
                    let r = exact_root(&c, tp - w, tp + w);
                    let ulp = f64::EPSILON * r;
                    let (ep, ec) = ((tp - r).abs() / ulp, (tc - r).abs() / ulp);
                    assert!(
                        ec <= ep.max(2.0),
                        "δ = {delta:e}, r = {r}: {ec} ulps > {ep}"
                    );
                    assert!(ec <= 2.0, "δ = {delta:e}, r = {r}: {ec} ulps");
                    polished += usize::from(tp != tc);
                    plain.push(ep);
                    comp.push(ec);
                }
            }
            let stats = |v: &mut Vec<f64>| {
                v.sort_by(f64::total_cmp);
                (v[v.len() - 1], v[v.len() / 2])
            };
            let (n, (pm, pmed), (cm, cmed)) = (plain.len(), stats(&mut plain), stats(&mut comp));
            std::println!(
                "| 1e-{e} | {n} | {pm:.3e} / {pmed:.3e} | {cm:.2} / {cmed:.2} | {polished} |"
            );
        }
    }

    #[test]
    fn vanishing_and_rootless() {
        assert!(roots(&Bernstein::<3>::new(&[0.0, 0.0, 0.0], 0.0)).vanishes);
        let r = roots(&Bernstein::<3>::new(&[1.0, -0.5, 1.0], 0.0));
        assert!(!r.vanishes);
        assert!(r.roots.is_empty());
    }
}
