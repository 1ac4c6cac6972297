//! Arc length `L = ∫ |p′(t)| dt`, its partial ranges and its inverse, with an absolute error
//! bound that is proved, not estimated.
//!
//! **Scheme.** The parameter range is subdivided (de Casteljau cuts of the hodograph's
//! Bézier polygon); a piece `[t₀, t₁]` of width `h` gets the budget `tol·h/(b − a)`, so the
//! budgets sum to `tol`. A piece is accepted by the first rigorous test it passes:
//!
//! 1. **Bracket.** With `Gⱼ` the hodograph's control points on the piece (degree `k = n − 1`),
//!    the piece's Bézier polygon has edges `h·Gⱼ/n`, so its chord `h|ΣGⱼ|/n` and its polygon
//!    length `h·Σ|Gⱼ|/n` bracket the piece's length (straight line ≤ curve ≤ polygon, by
//!    the convex-hull property under subdivision). When the bracket is no wider than twice
//!    the budget, its midpoint is within the budget.
//! 2. **Gauss–Legendre on the analyticity ellipse of the speed.** In the piece's variable
//!    `x ∈ [−1, 1]` the integrand is `√q`, `q = p′·p′` (degree `2k`). Once per call the
//!    complex zeros of `q` are enclosed in certified discs (`zeros.rs`:
//!    Laguerre approximations with deflation, Braess–Hadeler radii from the true polynomial; in 2D the
//!    zeros of `w = p′ₓ + i·p′_y` and their conjugates). The largest Bernstein ellipse
//!    `E_ρ` of the piece that meets no disc is computed exactly from the discs' focal
//!    distances; in it `q ≠ 0`, so `√q = |p′|` continues analytically, and
//!    `|√q| ≤ M = max|Gⱼ|·((ρ + ρ⁻¹)/2)ᵏ` (Minkowski's inequality on the Bernstein form).
//!    The `m`-point rule's error is then at most `(h/2)·64M/(15(1 − ρ⁻²)ρ²ᵐ)` (Trefethen,
//!    *Approximation Theory and Approximation Practice*, Thm 19.3; the tables are in
//!    `quadrature.rs`), and the smallest rule (4 … 64 points) meeting the budget is used;
//!    its value is clamped into the bracket of 1. A piece that fails is cut at the real part
//!    of the zero that limits its ellipse when that lies in its middle 60 %, which puts the
//!    zero at an end of both parts (where it narrows their ellipses least); a zero near an end
//!    (or beyond it) sets a geometric grading instead: the cut leaves next to it the widest
//!    part whose ellipse would still pass with the 32-point rule (`graded_cut`).
//! 3. **Fallback: the Taylor-disk test**, for polygons whose zeros cannot be certified (a
//!    leading coefficient below its rounding bound, e.g. a degree-elevated polygon, or
//!    overflow). With Taylor coefficients `dⱼ` of `p′` at the piece's centre and
//!    `q = Σ qₖ xᵏ`, on the disk `|z| ≤ R = (ρ + ρ⁻¹)/2` containing `E_ρ`,
//!    `|q(z) − q₀| ≤ D(R) = Σₖ≥₁ |qₖ| Rᵏ`; if `D(R) < q₀` then `q` has no zero there and
//!    `|√q| ≤ M = √(q₀ + D(R))`. The largest `ρ` of a fixed ladder with `D(R) ≤ 0.9·q₀` is
//!    taken, then the rule as in 2; the rounding of the `dⱼ` (from the exact Bernstein-to-Taylor
//!    matrix of the degree) is bounded and added to `D`.
//!
//! Near a cusp (`p′ = 0`, where `|p′|` is not analytic) the bracket test ends the
//! subdivision: the bracket of a piece of width `h` at a cusp shrinks like `h²`. After 48
//! levels of subdivision (not reached by curves whose bracket tests succeed earlier, i.e.
//! by every curve short of `tol` far below the rounding level) a piece is accepted by its
//! bracket midpoint.
//!
//! **What is guaranteed.** In exact arithmetic the result is within `tol` of the true
//! length. In floating point the evaluation of the quadrature sums (Horner on the Taylor
//! form, square roots, the running sum) and of the brackets adds rounding errors of order
//! `(n + 1)·ε·Lₚ` (`ε = 2⁻⁵²`, `Lₚ` the control-polygon length). A `tol` below the rounding
//! level `32(n + 1)·ε·Lₚ` (about `10⁻¹⁴·Lₚ` for a cubic) is raised to it.

use super::bezier::Bez;
use super::quadrature::{self, RULES, SIZES};
use super::roots::powi;
use super::zeros::{self, Cx, Discs};
use super::{check_tol, GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::float::Float;
use crate::math::binomial;
use crate::Curve;

/// Deepest subdivision: 48 levels of cuts.
const MAX_DEPTH: u32 = 48;
/// The analytic test asks `D(R) ≤ THETA·q₀` (strictly inside the no-zero condition `D < q₀`).
const THETA: f64 = 0.9;
/// The Bernstein-ellipse parameters tried, ascending.
const RHOS: [f64; 16] = [
    1.1, 1.25, 1.5, 1.8, 2.2, 2.7, 3.3, 4.0, 5.0, 6.5, 8.0, 10.0, 13.0, 16.0, 22.0, 32.0,
];
/// Cuts at a zero's real part only at local parameters in `[SPLIT_MIN, 1 − SPLIT_MIN]`
/// (elsewhere at the midpoint).
const SPLIT_MIN: f64 = 0.2;
/// The rule (index into [`SIZES`]) that [`graded_cut`] sizes the piece next to a zero for.
const GRADED_RULE: usize = 7;
/// The ellipse test's largest `ρ` (beyond it the 4-point rule's bound is far below any
/// budget the rounding level allows).
const RHO_MAX: f64 = 1e4;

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
struct Piece<'a, V, const N: usize> {
    t0: f64,
    t1: f64,
    g: &'a Bez<V, N>,
    d: &'a [V],
    method: Method,
    length: f64,
}

/// Per-degree constants of a walk: the degree `k < N` of the hodograph, `C(k, j)` as `f64`,
/// and (for the static tables of the small capacities) the matrix `T` that maps a Bézier
/// polygon of degree `k` on `s ∈ [0, 1]` to its Taylor coefficients at `s = ½` in
/// `x = 2s − 1`: `dⱼ = Σᵢ Tⱼᵢ Gᵢ`.
///
/// `Bᵢ(s) = C(k, i) sⁱ(1 − s)ᵏ⁻ⁱ = C(k, i)·2⁻ᵏ·Pᵢ(x)` with `Pᵢ = (1 + x)ⁱ(1 − x)ᵏ⁻ⁱ`, so
/// `Tⱼᵢ = C(k, i)·[xʲ]Pᵢ / 2ᵏ`: integers below `2²ᵏ` over a power of two, exact in `f64`.
/// `P₀ = (1 − x)ᵏ` and `Pᵢ₊₁ = Pᵢ·(1 + x)/(1 − x)` (multiply, then divide exactly by
/// running sums, [`next_column`]), `O(k²)` exact operations. Without the matrix
/// ([`Ctx::light`], the capacity of every degree, where the `N × N` matrix would be kilobytes
/// to clear per call) [`taylor_at_centre`] makes the same columns as it goes.
struct Ctx<const N: usize> {
    k: usize,
    binom: [f64; N],
    t: Option<[[f64; N]; N]>,
}

/// The coefficients of `(1 − x)ᵏ` (`k < N`): `P₀` of [`Ctx`].
const fn first_column<const N: usize>(k: usize, binom: &[f64; N]) -> [f64; N] {
    let mut p = [0.0; N];
    let mut j = 0;
    while j <= k {
        p[j] = if j % 2 == 0 { binom[j] } else { -binom[j] };
        j += 1;
    }
    p
}

/// `Pᵢ` to `Pᵢ₊₁` in place ([`Ctx`]): `·(1 + x)`, then `÷(1 − x)`: `q₀ = r₀`,
/// `qⱼ = rⱼ + qⱼ₋₁` (degree `k` again); exact.
const fn next_column<const N: usize>(p: &mut [f64; N], k: usize) {
    let mut j = k;
    while j >= 1 {
        p[j] += p[j - 1];
        j -= 1;
    }
    let mut j = 1;
    while j <= k {
        p[j] += p[j - 1];
        j += 1;
    }
}

impl<const N: usize> Ctx<N> {
    /// The degree and binomials (`k < N`; clamped so that the indexing is seen to stay in
    /// bounds), without the matrix.
    const fn light(k: usize) -> Self {
        let k = if k < N { k } else { N - 1 };
        let mut binom = [0.0; N];
        let mut j = 0;
        while j <= k {
            binom[j] = binomial(k, j) as f64;
            j += 1;
        }
        Ctx { k, binom, t: None }
    }

    /// With the matrix `T`.
    const fn new(k: usize) -> Self {
        let Ctx { k, binom, .. } = Ctx::<N>::light(k);
        let mut t = [[0.0; N]; N];
        let mut p = first_column(k, &binom);
        let inv = 1.0 / (1u64 << k) as f64;
        let mut i = 0;
        while i <= k {
            let mut j = 0;
            while j <= k {
                t[j][i] = binom[i] * p[j] * inv;
                j += 1;
            }
            if i < k {
                next_column(&mut p, k);
            }
            i += 1;
        }
        Ctx {
            k,
            binom,
            t: Some(t),
        }
    }

    /// The contexts of every degree `k < N`, built at compile time.
    const fn table() -> [Ctx<N>; N] {
        let mut out = [const {
            Ctx {
                k: 0,
                binom: [0.0; N],
                t: None,
            }
        }; N];
        let mut k = 0;
        while k < N {
            out[k] = Ctx::new(k);
            k += 1;
        }
        out
    }
}

/// The cubics' context: no matrix, as [`taylor_at_centre`] has their degree in closed form.
static CUBIC: Ctx<3> = Ctx::light(2);
/// The walks' contexts for the other small capacities (hodograph degrees below 4, 6 and 8).
static CTX6: [Ctx<6>; 6] = Ctx::table();
static CTX4: [Ctx<4>; 4] = Ctx::table();
static CTX8: [Ctx<8>; 8] = Ctx::table();

/// The chord/polygon bracket `[lo, hi]` of the part of a curve whose hodograph on it is `g`
/// (degree `k`), over a parameter width `h`.
#[inline]
fn bracket<V: Vector, const N: usize>(g: &Bez<V, N>, h: f64) -> (f64, f64) {
    let (lo, hi, _) = bracket_max(g, h);
    (lo, hi)
}

/// [`bracket`] and the largest `|Gⱼ|`.
#[inline]
fn bracket_max<V: Vector, const N: usize>(g: &Bez<V, N>, h: f64) -> (f64, f64, f64) {
    let mut sum = V::ORIGIN;
    let mut poly = 0.0;
    let mut max = 0.0f64;
    for p in g.points() {
        sum = sum + *p;
        let l = p.length();
        poly += l;
        max = max.max(l);
    }
    let scale = h / (g.degree() + 1) as f64;
    let lo = scale * sum.length();
    (lo, (scale * poly).max(lo), max)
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
    if u == 1.0 {
        return symmetric_sum(h, rule, |x2| {
            // Horner in x² on the pairs (d₂ᵢ, d₂ᵢ₊₁) from the top; an odd count starts the
            // even part with the top coefficient.
            let (mut even, mut odd) = (V::ORIGIN, V::ORIGIN);
            let (pairs, top) = (d.len() / 2, d.len() % 2 == 1);
            if top {
                even = d[d.len() - 1];
            }
            for pair in d[..2 * pairs].chunks_exact(2).rev() {
                odd = odd * x2 + pair[1];
                even = even * x2 + pair[0];
            }
            (even, odd)
        });
    }
    let mut acc = 0.0;
    for &(x, w) in rule {
        acc += w
            * (taylor_eval(d, -1.0 + u * (1.0 + x)).length()
                + taylor_eval(d, -1.0 + u * (1.0 - x)).length());
    }
    0.5 * h * u * acc
}

/// The rule over a whole piece of width `h` from the even and odd parts of `p′`:
/// `(h/2)·Σ wᵢ (|p′(xᵢ)| + |p′(−xᵢ)|)` with `p′(±x) = even(x²) ± x·odd(x²)`, `parts(x²)`
/// returning `(even, odd)`.
#[inline(always)]
fn symmetric_sum<V: Vector>(h: f64, rule: &[(f64, f64)], parts: impl Fn(f64) -> (V, V)) -> f64 {
    let mut acc = 0.0;
    for &(x, w) in rule {
        let (even, odd) = parts(x * x);
        let odd = odd * x;
        acc += w * ((even + odd).length() + (even - odd).length());
    }
    0.5 * h * acc
}

/// [`gauss`] over the whole piece (`u = 1`) on the coefficients `d[..=k]` of an array whose
/// entries beyond `k` are zero: for capacities up to 4, the even and odd parts of all four
/// (a loop of constant shape).
#[inline]
fn gauss_full<V: Vector, const N: usize>(d: &[V; N], k: usize, h: f64, rule: &[(f64, f64)]) -> f64 {
    if N > 4 {
        return gauss(&d[..=k], h, rule, 1.0);
    }
    let at = |j: usize| if j < N { d[j] } else { V::ORIGIN };
    let (d0, d1, d2, d3) = (at(0), at(1), at(2), at(3));
    if N <= 3 {
        // Degree 2 at most: the odd part is d₁.
        return symmetric_sum(h, rule, |x2| (d2 * x2 + d0, d1));
    }
    symmetric_sum(h, rule, |x2| (d2 * x2 + d0, d3 * x2 + d1))
}

/// The Taylor coefficients `dⱼ` of `g(s)` at `s = ½` in the variable `x = 2s − 1`
/// (`g = Σ dⱼ xʲ`), into `d[..=k]`, and a bound `δ` such that the rounding error of `dⱼ` is
/// at most `δ·C(k, j)`.
///
/// `dⱼ = Σᵢ Tⱼᵢ Gᵢ` with the exact matrix of [`Ctx`]: a sum of `k + 1` products, whose
/// rounding error is at most `γₖ₊₁ Σᵢ |Tⱼᵢ||Gᵢ|` per coordinate, and `Σᵢ |Tⱼᵢ| = C(k, j)`
/// (`Σᵢ C(k, i) Σₗ C(i, l) C(k − i, j − l) = 2ᵏ C(k, j)`, Vandermonde).
fn taylor_at_centre<V: Vector, const N: usize>(ctx: &Ctx<N>, g: &Bez<V, N>, d: &mut [V; N]) -> f64 {
    let k = ctx.k;
    let pts = g.points();
    let mut scale = 0.0f64;
    for p in pts {
        scale = scale.max(p.max_abs());
    }
    if k == 2 {
        // A cubic's matrix in closed form (entries ±¼, ±½), the same products summed in the
        // same order as below (the same values), without the columns' recurrence (in
        // `compact` builds most of the cost of a cubic's call).
        let (g0, g1, g2) = (pts[0], pts[1], pts[2]);
        d[0] = g0 * 0.25 + g1 * 0.5 + g2 * 0.25;
        d[1] = g0 * -0.5 + g2 * 0.5;
        d[2] = g0 * 0.25 + g1 * -0.5 + g2 * 0.25;
    } else if let (Some(t), false) = (&ctx.t, super::roots::COMPACT) {
        // (`compact` builds make only light contexts: no code for the matrix of `ctx`.)
        // Small capacities: the products over all `N` columns of a zero-padded copy (the
        // matrix is zero beyond column `k`), loops of a compile-time length.
        let mut pad = [V::ORIGIN; N];
        let cols: &[V] = if N <= 8 {
            pad[..=k].copy_from_slice(pts);
            &pad
        } else {
            pts
        };
        for (dj, row) in d.iter_mut().zip(t).take(k + 1) {
            let mut acc = V::ORIGIN;
            for (p, tji) in cols.iter().zip(row) {
                acc = acc + *p * *tji;
            }
            *dj = acc;
        }
    } else {
        // The same products `Gᵢ·Tⱼᵢ`, summed in the same order (ascending `i`), column by
        // column of `T` as the recurrence makes them: the same values.
        let mut p = first_column(k, &ctx.binom);
        let inv = 1.0 / (1u64 << k) as f64;
        for dj in d.iter_mut().take(k + 1) {
            *dj = V::ORIGIN;
        }
        for (i, gi) in pts.iter().enumerate() {
            for (dj, pj) in d.iter_mut().zip(&p).take(k + 1) {
                *dj = *dj + *gi * (ctx.binom[i] * *pj * inv);
            }
            if i < k {
                next_column(&mut p, k);
            }
        }
    }
    // γₖ₊₁ ≤ (k + 2)ε/2 per coordinate; the factor 4(k + 2)ε also covers the Euclidean norm
    // of a 2D or 3D vector (≤ √3 × the ∞-norm) with a wide margin.
    4.0 * (k + 2) as f64 * f64::EPSILON * scale
}

/// `Σⱼ cⱼ C(k, j) sʲ (1 − s)ᵏ⁻ʲ` at a complex `s` (Volk–Schumaker: Horner in `s/(1 − s)` or
/// `(1 − s)/s`, whichever has modulus ≤ 1), and a bound of its rounding error.
fn bernstein_cx<const N: usize>(ctx: &Ctx<N>, c: impl Fn(usize) -> Cx, s: Cx) -> (Cx, f64) {
    let k = ctx.k;
    let t = Cx::new(1.0 - s.re, -s.im);
    let forward = s.norm_sq() <= t.norm_sq();
    let (r, base) = if forward {
        (s.div(t), t)
    } else {
        (t.div(s), s)
    };
    let (ra, ba) = (r.abs(), base.abs());
    let (mut acc, mut mag) = (Cx::ZERO, 0.0);
    for i in 0..=k {
        let j = if forward { k - i } else { i };
        let cj = c(j).scale(ctx.binom[j]);
        acc = acc.mul(r).add(cj);
        mag = mag * ra + cj.abs();
    }
    let (mut pw, mut pa) = (Cx::new(1.0, 0.0), 1.0);
    for _ in 0..k {
        pw = pw.mul(base);
        pa *= ba;
    }
    // Each complex product and quotient rounds by ≤ 2√2 ε relative, each sum by ε; the
    // computed |r|, |base| by 2ε: 16(k + 2)ε covers the 2k + 2 operations in each term.
    (acc.mul(pw), 16.0 * (k + 2) as f64 * f64::EPSILON * mag * pa)
}

/// Discs in the local parameter `s ∈ [0, 1]` of the hodograph `g` holding every complex zero
/// of `q = g·g` (where `|g| = √q` stops being analytic; [`zeros`]) into `out` (empty on
/// entry), or `false` when they cannot be certified (a leading coefficient below its rounding bound, i.e. a polygon of
/// lower true degree, coincident approximations, overflow): the caller then uses the
/// Taylor-disk test instead.
///
/// In 2D `q = w·w̄` with `w = g_x + i·g_y` (degree `k`) and `w̄` its conjugate polynomial,
/// whose zeros are the conjugates of `w`'s; the ellipse test is symmetric under
/// conjugation, so the discs of `w` serve both. In 3D the zeros are those of `q` itself
/// (degree `2k`). The root finder runs in `x = 2s − 1` on the Taylor coefficients; the
/// certification evaluates the true polynomial from the control points.
fn speed_discs<V: Vector, const N: usize, const Z: usize>(
    ctx: &Ctx<N>,
    g: &Bez<V, N>,
    out: &mut Discs<Z>,
) -> bool {
    let k = ctx.k;
    if k == 0 {
        return true;
    }
    let pts = g.points();
    // Leading coefficient of each coordinate in s: Δᵏ G₀ = Σ (−1)ᵏ⁻ʲ C(k, j) Gⱼ, with its
    // rounding bound; in x it is divided by 2ᵏ (exactly).
    let (mut lc, mut lce) = ([0.0f64; 3], [0.0f64; 3]);
    for c in 0..V::DIM.min(3) {
        let (mut sum, mut mag) = (0.0, 0.0);
        for (j, p) in pts.iter().enumerate() {
            let v = ctx.binom[j] * p.coord(c);
            sum += if (k - j) % 2 == 0 { v } else { -v };
            mag += v.abs();
        }
        lc[c] = sum;
        lce[c] = 2.0 * (k + 2) as f64 * f64::EPSILON * mag;
    }
    let two_k = (1u64 << k) as f64;
    let mut d = [V::ORIGIN; N];
    let delta = taylor_at_centre(ctx, g, &mut d);
    // Z ≥ 2N: room for the 2k + 1 coefficients of q in 3D.
    let mut a = [Cx::ZERO; Z];
    let mut z = [Cx::ZERO; Z];
    if V::DIM == 2 {
        for (aj, dj) in a.iter_mut().zip(&d).take(k) {
            *aj = Cx::new(dj.coord(0), dj.coord(1));
        }
        a[k] = Cx::new(lc[0], lc[1]).scale(1.0 / two_k);
        let low = (Cx::new(lc[0], lc[1]).abs() - Cx::new(lce[0], lce[1]).abs()) / two_k;
        if low.is_nan() || low <= 0.0 || !zeros::approximate(&a[..=k], &mut z) {
            return false;
        }
        // w(x) on the Taylor form (Horner), with the bound of its coefficients' errors
        // (`δ·C(k, j)` from [`taylor_at_centre`], the lead's from its sum) times `|x|ʲ`, and
        // of the complex Horner's rounding (`≤ γ₄ₖ√2 Σ|aⱼ||x|ʲ`, within `8(k + 2)ε` of it).
        let lead_err = Cx::new(lce[0], lce[1]).abs() / two_k;
        let mut mods = [0.0f64; Z];
        for (m, aj) in mods.iter_mut().zip(&a).take(k + 1) {
            *m = aj.abs();
        }
        let eval = |x: Cx| {
            let xa = x.abs();
            let (mut acc, mut mag, mut err) = (a[k], mods[k], lead_err);
            for j in (0..k).rev() {
                acc = acc.mul(x).add(a[j]);
                mag = mag * xa + mods[j];
                err = err * xa + delta * ctx.binom[j];
            }
            let round = 8.0 * (k + 2) as f64 * f64::EPSILON;
            (acc, (err + round * mag) * (1.0 + round))
        };
        if !zeros::certify(&z[..k], low * (1.0 - 4.0 * f64::EPSILON), eval, out) {
            return false;
        }
    } else {
        for i in 0..=k {
            for j in 0..=k {
                a[i + j].re += d[i].dot(d[j]);
            }
        }
        let (mut lead, mut low) = (0.0, 0.0);
        for c in 0..3 {
            lead += lc[c] * lc[c];
            let l = (lc[c].abs() - lce[c]).max(0.0);
            low += l * l;
        }
        a[2 * k] = Cx::new(lead / (two_k * two_k), 0.0);
        let low = low / (two_k * two_k) * (1.0 - 8.0 * f64::EPSILON);
        if low.is_nan() || low <= 0.0 || !zeros::approximate(&a[..=2 * k], &mut z) {
            return false;
        }
        let eval = |x: Cx| {
            let s = Cx::new(0.5 * (1.0 + x.re), 0.5 * x.im);
            let (mut q, mut err, mut sq) = (Cx::ZERO, 0.0, 0.0);
            for c in 0..3 {
                let (gc, e) = bernstein_cx(ctx, |j| Cx::new(pts[j].coord(c), 0.0), s);
                q = q.add(gc.mul(gc));
                let m = gc.abs();
                err += 2.0 * m * e + e * e;
                sq += m * m;
            }
            (q, err + 8.0 * f64::EPSILON * sq)
        };
        if !zeros::certify(&z[..2 * k], low, eval, out) {
            return false;
        }
    }
    out.map(0.5, 0.5);
    true
}

/// The largest `ρ` such that the open Bernstein ellipse `E_ρ` of the piece `[t0, t1]` (foci
/// `t0`, `t1`, semi-axes summing to `ρ·(t1 − t0)/2`) meets none of the discs (`1` when one
/// touches the segment), the normalized semi-major axis `σ = (ρ + ρ⁻¹)/2` of that ellipse
/// (before `ρ` is capped at `RHO_MAX`), and the disc that limits it. A point `z` lies on the
/// ellipse of semi-major axis
/// `σ(z)·(t1 − t0)/2`, `σ(z) = (|z − t0| + |z − t1|)/(t1 − t0)`, and `σ` is
/// `2/(t1 − t0)`-Lipschitz, so a disc of radius `r` keeps `σ ≥ σ(c) − 2r/(t1 − t0)`; then
/// `ρ = σ + √(σ² − 1)`.
fn analytic_rho<const Z: usize>(discs: &Discs<Z>, t0: f64, t1: f64) -> (f64, f64, (Cx, f64)) {
    let h = t1 - t0;
    // The least σ·h over the discs, then one division (by h > 0, monotone).
    let (mut sigma_h, mut at) = (f64::INFINITY, (Cx::new(0.5 * (t0 + t1), 0.0), 0.0));
    for (c, r) in discs.iter() {
        let a = Cx::new(c.re - t0, c.im).abs();
        let b = Cx::new(c.re - t1, c.im).abs();
        // The moduli and differences round by a few ε of the magnitudes involved.
        let slack = 8.0 * f64::EPSILON * (a + b + t0.abs() + t1.abs());
        let s = a + b - 2.0 * r - slack;
        if s < sigma_h {
            (sigma_h, at) = (s, (c, r));
        }
    }
    let sigma = sigma_h / h;
    let rho = if sigma > 1.0 {
        (sigma + Float::sqrt(sigma * sigma - 1.0)).min(RHO_MAX)
    } else {
        1.0
    };
    (rho, sigma, at)
}

/// How many rules `m` of [`SIZES`] have `ρ²ᵐ < x` (`rho2 = ρ² > 1`): the ladder
/// `ρ⁸, ρ¹², …, ρ¹²⁸` by products of `ρ⁴, ρ⁸, …, ρ⁶⁴`, compared without branches (an
/// overflow to `∞` only ends the count).
#[inline]
fn powers_below(rho2: f64, x: f64) -> usize {
    // Each power from the squarings by at most one product (short dependency chains), for
    // the sizes 4, 6, 8, 12, 16, 20, 24, 32, 40, 48, 64 (the unit test checks the count
    // against the powers themselves).
    let r4 = rho2 * rho2;
    let r8 = r4 * r4;
    let r16 = r8 * r8;
    let r32 = r16 * r16;
    let r64 = r32 * r32;
    let ladder: [f64; SIZES.len()] = [
        r8,
        r8 * r4,
        r16,
        r16 * r8,
        r32,
        r32 * r8,
        r32 * r16,
        r64,
        r64 * r16,
        r64 * r32,
        r64 * r64,
    ];
    ladder.iter().map(|&pw| usize::from(pw < x)).sum()
}

/// The Gauss rule for a piece whose integrand is analytic in `E_ρ` for every `ρ < rho_max`
/// (the ellipse test; `sigma_max ≥ (ρ_max + ρ_max⁻¹)/2` its semi-axis), hodograph control points of modulus ≤ `gmax`, width `h`, `budget`:
/// the smallest rule of [`SIZES`] meeting the budget over `ρ ∈ {ρ_max} ∪ RHOS` (`< ρ_max`),
/// or `None`. On `E_ρ`, `|s| + |1 − s| ≤ a = (ρ + ρ⁻¹)/2` (`s = (1 + x)/2`), so each
/// coordinate `|gᶜ(s)| ≤ Σⱼ |Gⱼᶜ| C(k, j)|s|ʲ|1 − s|ᵏ⁻ʲ` and, by Minkowski's inequality over
/// the coordinates, `|√q| ≤ gmax·aᵏ = M`.
fn rule_for(
    k: usize,
    (rho_max, sigma_max): (f64, f64),
    gmax: f64,
    h: f64,
    budget: f64,
) -> Option<usize> {
    let need = |rho: f64, a: f64| {
        // The rule m meets the budget iff (h/2)·error_scale(M, ρ²)/ρ²ᵐ ≤ budget, M = gmax·aᵏ.
        let rho2 = rho * rho;
        let x = 0.5 * h * quadrature::error_scale(gmax * powi(a, k), rho2) / budget;
        // The rule m meets the budget iff ρ²ᵐ ≥ x: the smallest is the number of sizes
        // whose power falls short (the powers ascend with m), counted without branches.
        if !x.is_finite() {
            return None;
        }
        let idx = powers_below(rho2, x);
        (idx < SIZES.len()).then_some(idx)
    };
    // Slightly inside the open ellipse of the nearest disc.
    let rho = rho_max * (1.0 - 1e-9);
    if rho <= 1.0 {
        return None;
    }
    // The semi-axis `(ρ + ρ⁻¹)/2` of this ellipse is below that of `E_ρmax`, `σ_max`.
    let mut best = need(rho, sigma_max);
    // For k < 2m the bound decreases with ρ (aᵏ/ρ²ᵐ), so ρ_max is best; for higher degrees a
    // smaller ellipse can win.
    if k > 2 * SIZES[0] {
        for &r in RHOS.iter().filter(|&&r| r < rho) {
            if let Some(idx) = need(r, 0.5 * (r + 1.0 / r)) {
                if best.is_none_or(|b| idx < b) {
                    best = Some(idx);
                }
            }
        }
    }
    best
}

/// Where to cut a piece `[t0, t1]` whose limiting zero (disc `(c, r)`) lies near an end or
/// beyond it: at the width `w` from that end whose ellipse just reaches the zero with the
/// smallest `ρ` of [`RHOS`] at which the `GRADED_RULE`-point rule meets the budget (`σ = (ρ +
/// ρ⁻¹)/2`; with `A = |c − end| + 2r` and `X` the zero's offset into the piece,
/// `A + |c − end − w| = σw` gives `w = 2(σA − X)/(σ² − 1)`): a geometric grading towards the
/// zero, in place of halving. Only the place of the cut; each part is assessed as any
/// other. The local parameter, in `[1/16, 15/16]`.
fn graded_cut(k: usize, (c, r): (Cx, f64), (t0, t1): (f64, f64), gmax: f64, budget: f64) -> f64 {
    let h = t1 - t0;
    let m = SIZES[GRADED_RULE];
    // The rule's requirement depends on the width only through `budget/h`.
    let meets = |rho: f64| {
        let a = 0.5 * (rho + 1.0 / rho);
        let x = 0.5 * h * quadrature::error_scale(gmax * powi(a, k), rho * rho) / budget;
        powi(rho * rho, m) >= x
    };
    let rho = RHOS
        .iter()
        .copied()
        .find(|&r| meets(r))
        .unwrap_or(RHOS[RHOS.len() - 1]);
    let sigma = 0.5 * (rho + 1.0 / rho);
    let left = c.re - t0 < t1 - c.re;
    let (end, x) = if left {
        (t0, c.re - t0)
    } else {
        (t1, t1 - c.re)
    };
    let big_a = Cx::new(c.re - end, c.im).abs() + 2.0 * r;
    let w = 2.0 * (sigma * big_a - x) / (sigma * sigma - 1.0);
    let u = crate::float::clamp(w / h, 1.0 / 16.0, 0.5);
    if !u.is_finite() {
        0.5
    } else if left {
        u
    } else {
        1.0 - u
    }
}

/// The accepted method and length of a piece `[t0, t1]` (hodograph `g`, width `h`, `budget`),
/// or `Err(u)` when it must be cut at the local parameter `u`; `d` receives the Taylor coefficients of a Gauss piece.
/// With certified `discs` of the speed's zeros the Gauss rule comes from the ellipse test
/// ([`analytic_rho`], [`rule_for`]), otherwise from the Taylor-disk test.
fn assess<V: Vector, const N: usize, const Z: usize>(
    ctx: &Ctx<N>,
    g: &Bez<V, N>,
    (t0, t1): (f64, f64),
    budget: f64,
    discs: Option<&Discs<Z>>,
    d: &mut [V; N],
) -> Result<(Method, f64), f64> {
    let h = t1 - t0;
    let (lo, hi, gmax) = bracket_max(g, h);
    // A non-finite bracket is an overflow (coordinates near the largest float): no
    // subdivision can help, the result is ∞ or NaN.
    if hi - lo <= 2.0 * budget || !(hi - lo).is_finite() {
        return Ok((Method::Bracket, 0.5 * (lo + hi)));
    }
    let k = ctx.k;
    if let Some(discs) = discs {
        let (rho, sigma, (at, r)) = analytic_rho(discs, t0, t1);
        let Some(idx) = rule_for(k, (rho, sigma), gmax, h, budget) else {
            // Cut at the limiting zero's real part when it is well inside: the zero then
            // sits at an end of both halves, where it narrows their ellipses least.
            let u = (at.re - t0) / h;
            return Err(if (SPLIT_MIN..=1.0 - SPLIT_MIN).contains(&u) {
                u
            } else {
                graded_cut(k, (at, r), (t0, t1), gmax, budget)
            });
        };
        taylor_at_centre(ctx, g, d);
        let len = gauss_full(d, k, h, RULES[idx]);
        return Ok((Method::Gauss(idx), crate::float::clamp(len, lo, hi)));
    }
    let delta = taylor_at_centre(ctx, g, d);
    // The test is scale-free: run it on dⱼ/σ (σ = the largest coordinate), so that the
    // squares cannot overflow, and scale M back.
    let sigma = d[..=k].iter().map(|x| x.max_abs()).fold(0.0, f64::max);
    if !(sigma > 0.0 && sigma.is_finite()) {
        return Err(0.5);
    }
    let mut ds = [V::ORIGIN; N];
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
    match disk_rule(
        k,
        &ctx.binom[..=k],
        &q[..=2 * k],
        &dn[..=k],
        delta,
        sigma,
        h,
        budget,
    ) {
        Some(idx) => {
            let len = gauss(&d[..=k], h, RULES[idx], 1.0);
            Ok((Method::Gauss(idx), crate::float::clamp(len, lo, hi)))
        }
        None => Err(0.5),
    }
}

/// The rule of the Taylor-disk test ([`assess`]'s fallback) from the coordinates-free data
/// of the scaled Taylor form `dⱼ/σ`: the coefficients `q` of `q(x)/σ²`, the norms `dn` of the
/// `dⱼ/σ` and their rounding bound `delta` (per `C(k, j)`); `None` when no ellipse of the
/// ladder passes. Not generic (one copy for 2D and 3D).
#[allow(clippy::too_many_arguments)]
fn disk_rule(
    k: usize,
    binom: &[f64],
    q: &[f64],
    dn: &[f64],
    delta: f64,
    sigma: f64,
    h: f64,
    budget: f64,
) -> Option<usize> {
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
        for (dj, cj) in dn.iter().zip(binom) {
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
            return Some(idx);
        }
    }
    None
}

/// Visits the accepted pieces of `[t0, t1]` in order (hodograph `g` on that range, budget
/// `density·h` per piece of width `h`); stops when `f` returns `false` (and returns `false`).
fn walk<V: Vector, const N: usize, const Z: usize>(
    ctx: &Ctx<N>,
    g: &Bez<V, N>,
    (t0, t1): (f64, f64),
    density: f64,
    discs: Option<&Discs<Z>>,
    depth: u32,
    f: &mut impl FnMut(&Piece<V, N>) -> bool,
) -> bool {
    let h = t1 - t0;
    let mut d = [V::ORIGIN; N];
    let accepted = if depth >= MAX_DEPTH {
        let (lo, hi) = bracket(g, h);
        Ok((Method::Bracket, 0.5 * (lo + hi)))
    } else {
        assess(ctx, g, (t0, t1), density * h, discs, &mut d)
    };
    match accepted {
        Ok((method, length)) => f(&Piece {
            t0,
            t1,
            g,
            d: &d[..=ctx.k],
            method,
            length,
        }),
        Err(u) => {
            let (l, r) = g.split(u);
            let tm = t0 + u * h;
            walk(ctx, &l, (t0, tm), density, discs, depth + 1, f)
                && walk(ctx, &r, (tm, t1), density, discs, depth + 1, f)
        }
    }
}

impl<V: Vector, const N: usize> Piece<'_, V, N> {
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
fn rounding_level<V: Vector, const N: usize>(g: &Bez<V, N>, h: f64) -> f64 {
    let (_, poly) = bracket(g, h);
    32.0 * (g.degree() + 2) as f64 * f64::EPSILON * poly
}

/// The hodograph polygon of `p` on `[0, 1]`, in an array of capacity `N` (> its degree).
#[inline]
fn hodograph<P: GeoPoint, const N: usize>(c: &Curve<P>) -> Bez<P::F64, N> {
    let pts = c.bezier_points();
    let n = pts.len() - 1;
    let mut v = [<P::F64 as crate::point::Point>::ORIGIN; N];
    if n == 0 {
        return Bez::new(&v[..1]);
    }
    let k = n as f64;
    for (dst, w) in v.iter_mut().zip(pts.windows(2)) {
        *dst = (w[1].to_f64v() - w[0].to_f64v()) * k;
    }
    Bez::new(&v[..n])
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
        Ok(match self.degree() {
            _ if super::roots::COMPACT => length_in::<_, MAX_POINTS, { 2 * MAX_POINTS }>(
                &Ctx::light(self.degree().max(1) - 1),
                &hodograph(self),
                (a, b),
                tol,
            ),
            3 => length_in::<_, 3, 6>(&CUBIC, &hodograph(self), (a, b), tol),
            6 => length_in::<_, 6, 12>(&CTX6[5], &hodograph(self), (a, b), tol),
            n @ 0..=4 => length_in::<_, 4, 8>(&CTX4[n.max(1) - 1], &hodograph(self), (a, b), tol),
            n @ 5..=8 => length_in::<_, 8, 16>(&CTX8[n - 1], &hodograph(self), (a, b), tol),
            n => length_in::<_, MAX_POINTS, { 2 * MAX_POINTS }>(
                &Ctx::light(n - 1),
                &hodograph(self),
                (a, b),
                tol,
            ),
        })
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
        Ok(match self.degree() {
            _ if super::roots::COMPACT => inverse_in::<_, MAX_POINTS, { 2 * MAX_POINTS }>(
                &Ctx::light(self.degree().max(1) - 1),
                &hodograph(self),
                s,
                tol,
            ),
            3 => inverse_in::<_, 3, 6>(&CUBIC, &hodograph(self), s, tol),
            6 => inverse_in::<_, 6, 12>(&CTX6[5], &hodograph(self), s, tol),
            n @ 0..=4 => inverse_in::<_, 4, 8>(&CTX4[n.max(1) - 1], &hodograph(self), s, tol),
            n @ 5..=8 => inverse_in::<_, 8, 16>(&CTX8[n - 1], &hodograph(self), s, tol),
            n => inverse_in::<_, MAX_POINTS, { 2 * MAX_POINTS }>(
                &Ctx::light(n - 1),
                &hodograph(self),
                s,
                tol,
            ),
        })
    }
}

// The walks with arrays of capacity `N` (> the hodograph's degree): small arrays for low
// degrees, where copying the 25-point arrays would cost more than the arithmetic, and the
// exact capacity for the cubics and the sextics (no padded columns in the Taylor form:
// 23 % and 12–14 % fewer instructions per `arc_length(1e-9)` than in capacities 4 and 8);
// one capacity under the `compact` feature.

/// `arc_length_range` on `[a, b]`, `g` the hodograph's polygon on `[0, 1]`.
fn length_in<V: Vector, const N: usize, const Z: usize>(
    ctx: &Ctx<N>,
    g: &Bez<V, N>,
    (a, b): (f64, f64),
    tol: f64,
) -> f64 {
    let sub;
    let g = if (a, b) == (0.0, 1.0) {
        g
    } else {
        sub = g.subsegment(a, b);
        &sub
    };
    let tol = tol.max(rounding_level(g, b - a));
    let mut discs = Discs::<Z>::NONE;
    let certified = speed_discs(ctx, g, &mut discs);
    discs.map(a, b - a);
    let mut total = 0.0;
    walk(
        ctx,
        g,
        (a, b),
        tol / (b - a),
        certified.then_some(&discs),
        0,
        &mut |piece| {
            total += piece.length;
            true
        },
    );
    total
}

/// `inverse_arc_length` for `s > 0`, `g` the hodograph's polygon.
fn inverse_in<V: Vector, const N: usize, const Z: usize>(
    ctx: &Ctx<N>,
    g: &Bez<V, N>,
    s: f64,
    tol: f64,
) -> f64 {
    let tol = tol.max(rounding_level(g, 1.0));
    let mut discs = Discs::<Z>::NONE;
    let certified = speed_discs(ctx, g, &mut discs);
    let mut acc = 0.0;
    let mut found = 1.0;
    walk(
        ctx,
        g,
        (0.0, 1.0),
        0.5 * tol,
        certified.then_some(&discs),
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
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The branch-free count equals the count of sizes whose power `ρ²ᵐ` (by `powf`, a
    /// different route) falls short of `x`, over a grid of `ρ` and `x`, overflow included.
    #[test]
    fn powers_below_counts_the_failing_rules() {
        for i in 1..200 {
            let rho2 = 1.0 + 0.0137 * (i * i) as f64;
            for j in 0..120 {
                let x = 10f64.powf(0.25 * j as f64);
                let want = SIZES
                    .iter()
                    .filter(|&&m| rho2.powf(m as f64) < x * (1.0 - 1e-12))
                    .count();
                let near = SIZES
                    .iter()
                    .filter(|&&m| rho2.powf(m as f64) < x * (1.0 + 1e-12))
                    .count();
                let got = powers_below(rho2, x);
                assert!(
                    want <= got && got <= near,
                    "ρ² = {rho2}, x = {x}: {got} vs {want}"
                );
            }
        }
        // Powers overflowing to ∞ pass any finite x.
        assert_eq!(powers_below(1e200, 1e300), 0);
        assert_eq!(powers_below(2.0, 0.5), 0);
        // A bound that is not finite selects no rule.
        assert_eq!(rule_for(3, (2.0, 1.25), f64::INFINITY, 1.0, 1e-9), None);
        assert_eq!(rule_for(3, (2.0, 1.25), 1.0, 1.0, 0.0), None);
    }
}
