//! Bounding box and extrema: the tight axis-aligned box of the curve over `t ∈ [0, 1]`, and
//! the roots of the hodograph's coordinates (the shared root finder, `geometry/roots.rs`).
//!
//! **The box** is computed per coordinate `f(t) = Σ cᵢBᵢⁿ(t)` of the Bézier polygon, read in
//! place. The end values start its range; a coordinate whose interior control values lie
//! within their range needs nothing more (convex hull). Otherwise:
//! - degrees 2 and 3: `f` at the roots of `f′` in closed form;
//! - higher degrees: a branch and bound over the Bernstein coefficients of `f` on halved
//!   intervals (de Casteljau at ½, as the root finder's isolation), from the two halves of
//!   `[0, 1]` (the whole interval, overhanging, rarely holds a single extremum at these
//!   degrees: it is halved untested). A piece whose coefficients lie within the range found
//!   so far cannot extend it (convex hull) and is dropped. A piece where the coefficient
//!   differences (those of `f′`, up to a factor) have certain signs with exactly one change
//!   holds one simple extremum: refined by Halley's method on `f′`, safeguarded by the
//!   bracket, until the quadratic model puts `f(x)` within `u·maxᵢ|cᵢ|` of the extreme value
//!   (or the cubic convergence of the last two steps puts the next iterate there: that
//!   iterate is taken, without a further step), the value at the last iterate joining the
//!   range — and only when it is a maximum that the piece's coefficients put above the range,
//!   or a minimum below it. Other pieces are halved, the value at the split point (a point of
//!   the curve) joining the range.
//!
//! Every value taken is the coordinate at a computed parameter, so the box is never wider
//! than the exact one beyond the rounding of evaluation; a dropped piece is inside it up to
//! the rounding of the halvings that made its coefficients (a few ulps of `maxᵢ|cᵢ|`).

use super::bezier::Bez;
use super::roots::{for_each_root_where, gamma, halves, Bernstein, BUDGET, MIN_WIDTH, U};
use super::{FixedVec, GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::curve::Curve;
use crate::point::Point;

/// Capacity of [`Curve::extrema`]: 3 coordinates × at most 23 roots of a hodograph coordinate
/// (degree `n − 1 ≤ 23`).
pub const EXTREMA_CAPACITY: usize = 69;

/// Roots closer than this (`64 ε ≈ 1.4e−14`) are one extremum in [`Curve::extrema`] (e.g. a
/// cusp, where every coordinate's derivative vanishes at the same `t`).
const SAME_ROOT: f64 = 64.0 * f64::EPSILON;

/// Coordinate `k` of the hodograph, up to the factor `n`: `dᵢ = Vᵢ₊₁,ₖ − Vᵢ,ₖ` (each difference
/// rounds once, so `|error| ≤ u·|dᵢ|`). `None` for a degree-0 polygon.
pub(crate) fn hodograph_coord<V: Vector, const M: usize, const N: usize>(
    b: &Bez<V, M>,
    k: usize,
) -> Option<Bernstein<N>> {
    let n = b.degree();
    if n == 0 {
        return None;
    }
    let v = b.points();
    Some(Bernstein::from_fn(n - 1, |i| {
        let d = v[i + 1].coord(k) - v[i].coord(k);
        (d, 0.5 * f64::EPSILON * d.abs())
    }))
}

/// The parameters in `(0, 1)` where coordinate `k`'s derivative vanishes (ascending; none for a
/// constant coordinate); with `(maxima, minima)` false, the simple roots where the coordinate
/// has a maximum (its derivative falls), resp. a minimum, are skipped.
pub(crate) fn coord_extrema<V: Vector, const M: usize>(
    b: &Bez<V, M>,
    k: usize,
    wanted: (bool, bool),
    f: impl FnMut(f64),
) {
    // Small arrays for low degrees (the hodograph has n coefficients).
    if !super::roots::COMPACT && b.degree() <= 8 {
        coord_extrema_in::<V, M, 8>(b, k, wanted, f)
    } else if !super::roots::COMPACT {
        coord_extrema_in::<V, M, 25>(b, k, wanted, f)
    } else {
        coord_extrema_in::<V, M, { super::roots::MAX_COEFFS }>(b, k, wanted, f)
    }
}

fn coord_extrema_in<V: Vector, const M: usize, const N: usize>(
    b: &Bez<V, M>,
    k: usize,
    (maxima, minima): (bool, bool),
    mut f: impl FnMut(f64),
) {
    if let Some(h) = hodograph_coord::<V, M, N>(b, k) {
        let want = |falling: bool| if falling { maxima } else { minima };
        for_each_root_where(&h, want, |t| {
            if t > 0.0 && t < 1.0 {
                f(t)
            }
        });
    }
}

/// The tight box `(min, max)` over `[0, 1]` of the Bézier curve with control points `v`
/// (`1 ≤ len ≤ 25`), read in place (module docs).
pub(crate) fn bounding_box_of<P: GeoPoint>(v: &[P]) -> (P::F64, P::F64) {
    let compact = super::roots::COMPACT;
    // One compiled copy per number of points 3…8 (unrolled loops), one for the others; with
    // `compact`, the cubic's (the package's common case: its `__bbox` 0.73 of the time, for
    // 0.7 KB raw, 0.26 KB gzipped) and the general one (the other five copies would be
    // 2.4 KB).
    match v.len() {
        3 if !compact => box_of::<P, 3>(v),
        4 => box_of::<P, 4>(v),
        5 if !compact => box_of::<P, 5>(v),
        6 if !compact => box_of::<P, 6>(v),
        7 if !compact => box_of::<P, 7>(v),
        8 if !compact => box_of::<P, 8>(v),
        _ => box_of::<P, MAX_POINTS>(v),
    }
}

/// [`bounding_box_of`] for `len ≤ N` points: `N` is either the length (a copy per degree:
/// the loops unroll) or [`MAX_POINTS`] (any degree).
#[inline(always)]
fn box_of<P: GeoPoint, const N: usize>(v: &[P]) -> (P::F64, P::F64) {
    let len = if N == MAX_POINTS { v.len() } else { N };
    let v = &v[..len];
    let n = len - 1;
    let (s, e) = (v[0].to_f64v(), v[n].to_f64v());
    let (mut lo, mut hi) = (s.min_v(e), s.max_v(e));
    for k in 0..P::DIM {
        let (l, h) = (lo.coord(k), hi.coord(k));
        // Convex hull: interior control values within the end range, the end points are
        // extreme (every value tested: no branch per point).
        let mut inside = true;
        for p in &v[1..n.max(1)] {
            let x = p.to_f64v().coord(k);
            inside &= (x >= l) & (x <= h);
        }
        if inside {
            continue;
        }
        let c = coords::<P, N>(v, k);
        let (l, h) = match n {
            2 => quadratic_range([c[0], c[1], c[2]], (l, h)),
            3 => cubic_range([c[0], c[1], c[2], c[3]], (l, h)),
            _ => coord_range::<N>(&c, n, (l, h)),
        };
        lo.set_coord(k, l);
        hi.set_coord(k, h);
    }
    (lo, hi)
}

/// Coordinate `k` of the points `v` (`len ≤ N`).
#[inline(always)]
fn coords<P: GeoPoint, const N: usize>(v: &[P], k: usize) -> [f64; N] {
    let mut c = [0.0; N];
    for (x, p) in c.iter_mut().zip(v) {
        *x = p.to_f64v().coord(k);
    }
    c
}

/// `(l, h)` widened by the value of `Σ cᵢBᵢ²` at the root of its derivative
/// `2((c₁ − c₀)(1 − t) + (c₂ − c₁)t)` (in `[0, 1]` when `c₁` overhangs).
#[inline]
fn quadratic_range(c: [f64; 3], (mut l, mut h): (f64, f64)) -> (f64, f64) {
    let (d0, d1) = (c[1] - c[0], c[2] - c[1]);
    let t = d0 / (d0 - d1);
    if (0.0..=1.0).contains(&t) {
        let s = 1.0 - t;
        let v = s * (s * c[0] + 2.0 * t * c[1]) + t * t * c[2];
        l = min(l, v);
        h = max(h, v);
    }
    (l, h)
}

/// `(l, h)` widened by the values of the cubic `Σ cᵢBᵢ³` at the roots in `[0, 1]` of its
/// derivative `3 Σ dᵢBᵢ²` (`dᵢ = cᵢ₊₁ − cᵢ`): `At² + Bt + C` with `A = d₀ − 2d₁ + d₂`,
/// `B = 2(d₁ − d₀)`, `C = d₀`, by the cancellation-free quadratic formula. Where the
/// discriminant is negative within `10⁻⁸` of its scale (two roots too close to separate, or
/// none), the vertex `−B/2A` is taken instead: between two close roots the value differs from
/// theirs by far less than its rounding, and any point of the curve is inside its box.
#[inline]
fn cubic_range(c: [f64; 4], (mut l, mut h): (f64, f64)) -> (f64, f64) {
    let (d0, d1, d2) = (c[1] - c[0], c[2] - c[1], c[3] - c[2]);
    let (a, b, cc) = (d0 - 2.0 * d1 + d2, 2.0 * (d1 - d0), d0);
    let disc = b * b - 4.0 * a * cc;
    let mut at = |t: f64| {
        if (0.0..=1.0).contains(&t) {
            let s = 1.0 - t;
            let v = s * s * (s * c[0] + 3.0 * t * c[1]) + t * t * (3.0 * s * c[2] + t * c[3]);
            l = min(l, v);
            h = max(h, v);
        }
    };
    if disc >= 0.0 {
        let q = -0.5 * (b + b.signum() * crate::float::Float::sqrt(disc));
        at(q / a);
        at(cc / q);
    } else if -disc <= 1e-8 * (b * b + (4.0 * a * cc).abs()) {
        at(-0.5 * b / a);
    }
    (l, h)
}

/// `(l, h)` widened to the range over `[0, 1]` of `f = Σ cᵢBᵢⁿ` (`4 ≤ n < N`): the branch and
/// bound of the module docs. `N` is either `n + 1` (a copy per degree: the loops unroll) or
/// [`MAX_POINTS`] (any degree).
#[inline(never)]
fn coord_range<const N: usize>(c: &[f64; N], n: usize, lh: (f64, f64)) -> (f64, f64) {
    let mut r = Range::new(c, n, lh);
    // The whole interval is halved at once: its interior control values overhang the end
    // range (why it is here), and at these degrees it rarely holds a single extremum.
    let e = gamma(n) * r.scale;
    r.split(c, e, 0.0, 1.0);
    (r.l, r.h)
}

/// The branch and bound of [`coord_range`]: the range `[l, h]` found so far, and `f`
/// prepared for Halley's method on `f′` — three derivatives in one division-free Horner pass
/// ([`Range::jet`]), the value in another ([`Range::value`]) — over `aᵢ = C(n, i)·cᵢ`,
/// `bᵢ = n·C(n − 1, i)·Δcᵢ`, `dᵢ = n(n − 1)·C(n − 2, i)·Δ²cᵢ`,
/// `gᵢ = n(n − 1)(n − 2)·C(n − 3, i)·Δ³cᵢ`.
struct Range<const N: usize> {
    n: usize,
    a: [f64; N],
    b: [f64; N],
    d: [f64; N],
    g: [f64; N],
    l: f64,
    h: f64,
    /// `maxᵢ|cᵢ|`.
    scale: f64,
    /// `u·maxᵢ|cᵢ|`: a refinement stops once `f(x)` is this close to the extreme value.
    target: f64,
    visits: usize,
}

impl<const N: usize> Range<N> {
    /// The degree: `N − 1` for the capacities of one degree, `n` for [`MAX_POINTS`].
    #[inline(always)]
    fn degree(&self) -> usize {
        if N == MAX_POINTS {
            self.n
        } else {
            N - 1
        }
    }

    fn new(c: &[f64; N], n: usize, (l, h): (f64, f64)) -> Self {
        let (bn, b1, b2, b3) = (
            binomial(n),
            binomial(n - 1),
            binomial(n - 2),
            binomial(n - 3),
        );
        let (n1, n2, n3) = (
            n as f64,
            (n * (n - 1)) as f64,
            (n * (n - 1) * (n - 2)) as f64,
        );
        let (mut a, mut b, mut d, mut g) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
        let (mut d1, mut d2) = ([0.0; N], [0.0; N]);
        for i in 0..=n {
            a[i] = bn[i] * c[i];
            if i < n {
                d1[i] = c[i + 1] - c[i];
                b[i] = n1 * b1[i] * d1[i];
            }
        }
        for i in 0..n - 1 {
            d2[i] = d1[i + 1] - d1[i];
            d[i] = n2 * b2[i] * d2[i];
        }
        for i in 0..n - 2 {
            g[i] = n3 * b3[i] * (d2[i + 1] - d2[i]);
        }
        let scale = c[..=n].iter().fold(0.0, |m: f64, x| max(m, x.abs()));
        Range {
            n,
            a,
            b,
            d,
            g,
            l,
            h,
            scale,
            target: U * scale,
            visits: 0,
        }
    }

    /// `(f′, f″, f‴)` at `t`: `Σ bᵢ tⁱ sⁿ⁻¹⁻ⁱ` (`s = 1 − t`) and its like for `d`, `g`, by the
    /// division-free Horner scheme `r ← r·s + bᵢ·tⁱ` (every term a positive multiple of its
    /// coefficient on `[0, 1]`: the rounding of Volk–Schumaker's, without its division `t/s`
    /// and its two branches).
    #[inline]
    fn jet(&self, t: f64) -> (f64, f64, f64) {
        let n = self.degree();
        let s = 1.0 - t;
        let (b, d, g) = (&self.b[..n], &self.d[..n - 1], &self.g[..n - 2]);
        let (mut p1, mut p2, mut p3) = (b[0], d[0], g[0]);
        let mut tk = 1.0;
        for i in 1..n - 2 {
            tk *= t;
            p1 = p1 * s + b[i] * tk;
            p2 = p2 * s + d[i] * tk;
            p3 = p3 * s + g[i] * tk;
        }
        tk *= t;
        p1 = p1 * s + b[n - 2] * tk;
        p2 = p2 * s + d[n - 2] * tk;
        tk *= t;
        p1 = p1 * s + b[n - 1] * tk;
        (p1, p2, p3)
    }

    /// `f(t) = Σ aᵢ tⁱ sⁿ⁻ⁱ`, by the scheme of [`Range::jet`].
    #[inline]
    fn value(&self, t: f64) -> f64 {
        let n = self.degree();
        let s = 1.0 - t;
        let (mut p, mut tk) = (self.a[0], 1.0);
        for i in 1..=n {
            tk *= t;
            p = p * s + self.a[i] * tk;
        }
        p
    }

    #[inline(always)]
    fn include(&mut self, f: f64) {
        self.l = min(self.l, f);
        self.h = max(self.h, f);
    }

    /// `q` is `f` on `[lo, hi]`: its Bernstein coefficients there, each within `e` of the
    /// exact ones (the rounding of the halvings that made them). Its end values are in the
    /// range already (`f(0)`, `f(1)` or split points).
    fn visit(&mut self, q: &[f64; N], e: f64, lo: f64, hi: f64) {
        self.visits += 1;
        let n = self.degree();
        // Two running minima and maxima (even and odd indices: pairs of lanes).
        let (mut mn, mut mx) = ([q[0], q[1]], [q[0], q[1]]);
        let mut i = 2;
        while i < n {
            for l in 0..2 {
                mn[l] = min(mn[l], q[i + l]);
                mx[l] = max(mx[l], q[i + l]);
            }
            i += 2;
        }
        if i == n {
            mn[0] = min(mn[0], q[n]);
            mx[0] = max(mx[0], q[n]);
        }
        let (qmin, qmax) = (min(mn[0], mn[1]), max(mx[0], mx[1]));
        // f lies within [qmin, qmax] on the piece (convex hull): inside the range found so
        // far, it cannot extend it.
        let (up, down) = (qmax > self.h, qmin < self.l);
        if !(up || down) {
            return;
        }
        // The sign test of `Bernstein::classify` on f′'s coefficients on the piece (up to the
        // factor n/(hi − lo)): the differences dᵢ = qᵢ₊₁ − qᵢ, each within 2e of the exact
        // ones and rounded once, so of certain sign beyond 2e(1 + 2u). Branch free, on bit
        // masks: bit i of `flips` set where dᵢ and dᵢ₊₁ differ in sign.
        let tol = 2.0 * e * (1.0 + 2.0 * U);
        let (mut neg, mut big, mut small) = (0u32, 0u32, 0u32);
        for i in 0..n {
            let d = q[i + 1] - q[i];
            neg |= ((d < 0.0) as u32) << i;
            big |= ((d.abs() > tol) as u32) << i;
            small |= ((d.abs() <= tol) as u32) << i;
        }
        let all = (1u32 << n) - 1;
        let (certain, flat) = (big == all, small == all);
        let flips = (neg ^ (neg >> 1)) & (all >> 1);
        // At most one change; exactly one, the first between d_j and d_{j+1}.
        let (few, one) = (flips & flips.wrapping_sub(1) == 0, flips != 0);
        let j = flips.trailing_zeros() as usize;
        if certain && few {
            // No change: f monotone, its ends extreme (not reached: the convex hull test has
            // returned). One change: one simple extremum, a maximum when f rises first.
            let max = q[1] > q[0];
            if one && ((max && up) || (!max && down)) {
                // From where f′'s control polygon crosses zero.
                let (d0, d1) = (q[j + 1] - q[j], q[j + 2] - q[j + 1]);
                let dd = d0 - d1;
                let s = (j as f64 * dd + d0) / (dd * (n - 1) as f64);
                let t = self.refine(lo, hi, lo + (hi - lo) * s, max);
                let f = self.value(t);
                self.include(f);
            }
        } else if flat || hi - lo <= MIN_WIDTH || self.visits >= BUDGET {
            // f′ within its rounding of 0 on the piece (or the guards of the root finder): f
            // is within rounding of its value anywhere on it.
            let f = self.value(0.5 * (lo + hi));
            self.include(f);
        } else {
            self.split(q, e + gamma(n) * (max(qmax, -qmin) + e), lo, hi);
        }
    }

    /// Halves the piece `q` on `[lo, hi]` and visits both halves, `e` the error bound of
    /// their coefficients.
    #[inline(always)]
    fn split(&mut self, q: &[f64; N], e: f64, lo: f64, hi: f64) {
        let (left, right) = halve(q, self.degree());
        // The value at the split point: a point of the curve (de Casteljau).
        self.include(right[0]);
        let mid = 0.5 * (lo + hi);
        self.visit(&left, e, lo, mid);
        self.visit(&right, e, mid, hi);
    }

    /// The parameter of the extremum of `f` in `(lo, hi)` (a maximum when `max`: `f′ > 0` at
    /// `lo`, `< 0` at `hi`) by Halley's method on `f′` from `x` (derivatives only: the caller
    /// takes the value at the result), safeguarded by bisection on the bracket (a step outside
    /// it, or one not at most half the previous step, is replaced by bisection). Returns the
    /// iterate where the quadratic model puts `f` within `target` of the extreme value —
    /// `f′²/(2|f″|) ≤ target`, with `f″` of the extremum's sign and `|f′/f″| ≤ 10⁻⁷` (where
    /// the model holds) — or where the bracket is a few ulps wide; or the next iterate, unseen,
    /// when two Halley steps in a row, `δ₀` then `δ₁` (`|δ₁| ≤ 10⁻³`), show the cubic
    /// convergence that puts it within `e = |δ₁|⁴/|δ₀|³` of the extremum (the error constant
    /// `δ₁/δ₀³`) with `|f″|e²/2 ≤ target/1000`.
    #[inline(never)]
    fn refine(&self, lo: f64, hi: f64, mut x: f64, max: bool) -> f64 {
        let (mut a, mut b) = (lo, hi);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        let mut prev = f64::INFINITY;
        // The size of the last step when it was Halley's (else 0).
        let mut halley = 0.0;
        for _ in 0..128 {
            let (f1, f2, f3) = self.jet(x);
            let curving = if max { f2 < 0.0 } else { f2 > 0.0 };
            let converged =
                curving && f1.abs() <= 1e-7 * f2.abs() && 0.5 * f1 * f1 <= self.target * f2.abs();
            if f1 == 0.0 || converged {
                return x;
            }
            if (f1 > 0.0) == max {
                a = x;
            } else {
                b = x;
            }
            if b - a <= 4.0 * f64::EPSILON * x.abs().max(f64::MIN_POSITIVE) {
                return x;
            }
            let nx = x - 2.0 * f1 * f2 / (2.0 * f2 * f2 - f1 * f3);
            let step = (x - nx).abs();
            if curving && nx > a && nx < b && step <= 0.5 * prev {
                // e = δ₁⁴/δ₀³: |f″|e²/2 ≤ target/1000 without the division.
                let (s2, h2) = (step * step, halley * halley);
                let (s4, h3) = (s2 * s2, h2 * halley);
                if step <= 1e-3 && 500.0 * f2.abs() * (s4 * s4) <= self.target * (h3 * h3) {
                    return nx;
                }
                prev = step;
                halley = step;
                x = nx;
            } else {
                prev = b - a;
                halley = 0.0;
                x = 0.5 * (a + b);
            }
        }
        x
    }
}

/// [`halves`] of `c[..=n]`; for the capacities of one degree (`N = n + 1`) every level runs
/// over the whole array (constant trip counts: the loops unroll; the values past a level's
/// last are never read), the same operations on the values kept, so the same bits.
#[inline(always)]
fn halve<const N: usize>(c: &[f64; N], n: usize) -> ([f64; N], [f64; N]) {
    if N == MAX_POINTS {
        return halves(c, n);
    }
    let mut w = *c;
    let mut left = [0.0; N];
    let mut right = [0.0; N];
    left[0] = w[0];
    right[N - 1] = w[N - 1];
    for level in 1..N {
        for i in 0..N - 1 {
            w[i] = 0.5 * (w[i] + w[i + 1]);
        }
        left[level] = w[0];
        right[N - 1 - level] = w[N - 1 - level];
    }
    (left, right)
}

/// The smaller of `a`, `b` by one comparison (`a` when `b` is NaN: as `f64::min` on the
/// finite coordinates here, without its NaN handling on both sides).
#[inline(always)]
fn min(a: f64, b: f64) -> f64 {
    if b < a {
        b
    } else {
        a
    }
}

/// The larger of `a`, `b` by one comparison (`a` when `b` is NaN).
#[inline(always)]
fn max(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

/// `C(n, i)`, `i = 0..=n`, exact.
#[inline(always)]
fn binomial(n: usize) -> &'static [f64] {
    crate::math::binomial_row(n)
}

impl<P: GeoPoint> Curve<P> {
    /// The tight axis-aligned bounding box `[min, max]` of the curve over `t ∈ [0, 1]`.
    ///
    /// Per coordinate the minimum and maximum of the end points and of the coordinate where
    /// its derivative vanishes ([`extrema`](Self::extrema)); a coordinate whose
    /// control-polygon range lies within its end points' range (convex hull property of the
    /// Bézier polygon `V = P·M`, paper eq. 6) needs no root finding, and parts of the curve
    /// whose subdivided polygon lies within the range found so far are skipped
    /// ([module docs](crate::geometry::bbox)). Each face is the curve's coordinate at a
    /// computed parameter, refined until it is within `u·max|Vᵢ|` of the extreme value, so the
    /// box is tight up to the rounding of evaluation (a few ulps). `f32` curves are computed
    /// in `f64` and rounded to nearest.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // x = t, y = 4t(1 − t): a parabola with its top y = 1 at t = ½.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// let [lo, hi] = c.bounding_box();
    /// assert_eq!(lo, DVec2::new(0.0, 0.0));
    /// assert!((hi - DVec2::new(1.0, 1.0)).length() < 1e-15);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn bounding_box(&self) -> [P; 2] {
        let (lo, hi) = bounding_box_of(self.bezier_points());
        [P::from_f64v(lo), P::from_f64v(hi)]
    }

    /// The parameters in the open interval `(0, 1)` where some coordinate's derivative
    /// vanishes (`x′(t) = 0` or `y′(t) = 0` …): the roots of the hodograph's coordinates, found
    /// by the shared Bernstein root isolation, ascending, with roots closer than `64 ε` merged.
    /// A coordinate that is constant along the curve contributes none; a double root (an
    /// inflection of a coordinate) is listed once.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // x = t, y = 4t(1 − t): y′ = 0 at t = ½, x′ never.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// assert_eq!(&c.extrema()[..], &[0.5]);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn extrema(&self) -> FixedVec<f64, EXTREMA_CAPACITY> {
        let b: Bez<P::F64> = Bez::from_points(self.bezier_points());
        let mut out: FixedVec<f64, EXTREMA_CAPACITY> = FixedVec::new();
        for k in 0..P::DIM {
            coord_extrema(&b, k, (true, true), |t| {
                out.push(t);
            });
        }
        out.sort_by(|x, y| x.total_cmp(y).is_lt());
        let mut last = f64::NEG_INFINITY;
        out.retain(|&t| {
            let keep = t - last > SAME_ROOT;
            if keep {
                last = t;
            }
            keep
        });
        out
    }
}
