//! Nearest point: the global minimum of the distance from a query point to the curve, by
//! branch and bound over the Bernstein form of the squared distance.

use super::bezier::Bez;
use super::roots::{gamma, Bernstein, Class, BUDGET, MIN_WIDTH};
use super::{check_point, check_tol, GeoPoint, Vector};
use crate::curve::Curve;
use crate::error::Error;
use crate::float::Float;

/// The lower bound `max(0, min − err)` of `D` on an interval from its smallest coefficient
/// `min` and their rounding bound `err` (convex hull).
fn lower_bound(min: f64, err: f64) -> f64 {
    (min - err).max(0.0)
}

/// `D(t) = |b(t) − q|²` as a Bernstein polynomial of degree `2n`, in one pass over the pairs
/// of control points: with `aᵢ = C(n, i)·(Vᵢ − q)`,
/// `dₘ = Σ_{i+j=m} aᵢ·aⱼ / C(2n, m)` (each pair `i < j` once, doubled). Rounding: with
/// `Aₖ = maxᵢ |Vᵢ,ₖ − qₖ|` and `M = Σₖ Aₖ²`, every `|aᵢ·aⱼ| ≤ C(n,i)C(n,j)·M`, whose sum
/// over `i + j = m` is `C(2n, m)·M` (Vandermonde), and each term carries the roundings of the
/// difference and the binomial factor (twice), the dot product, the sum and the division:
/// `err = γ(n + dim + 6)·M`.
fn squared_distance<V: Vector, const N: usize>(b: &Bez<V>, q: V) -> Bernstein<N> {
    let v = b.points();
    // At most N − 1 = 2n coefficients fit: the degree the capacity allows.
    let n = b.degree().min((N - 1) / 2);
    let bn = crate::math::binomial_row(n);
    let mut a = [V::ORIGIN; N];
    let mut big = V::ORIGIN;
    for i in 0..=n {
        let w = v[i] - q;
        big = big.max_v(w.max_v(w * -1.0));
        a[i] = w * bn[i];
    }
    let mut d = Bernstein::from_array(2 * n, [0.0; N], gamma(n + V::DIM + 6) * big.dot(big));
    let c = d.coeffs_mut();
    for i in 0..=n {
        let ai = a[i];
        c[2 * i] += ai.dot(ai);
        for j in i + 1..=n {
            c[i + j] += 2.0 * ai.dot(a[j]);
        }
    }
    let b2 = crate::math::binomial_row(2 * n);
    for (x, d) in c.iter_mut().zip(b2) {
        *x /= *d;
    }
    d
}

/// The branch and bound state: the best `(t, |b(t) − q|)` so far.
struct Search<'a, V, const N: usize> {
    b: &'a Bez<V>,
    q: V,
    tol: f64,
    best: (f64, f64),
    visits: usize,
}

impl<V: Vector, const N: usize> Search<'_, V, N> {
    /// Measures the distance at `t` on the curve itself (not from `D`'s coefficients).
    fn candidate(&mut self, t: f64) {
        let d = (self.b.eval(t) - self.q).length();
        if d < self.best.1 {
            self.best = (t, d);
        }
    }

    /// `D ≥ lb = minᵢ dᵢ − err` on the interval (convex hull, `min` its smallest coefficient);
    /// prune when that lower bound cannot beat the best distance by more than `tol`.
    fn prunable(&self, min: f64, err: f64) -> bool {
        Float::sqrt(lower_bound(min, err)) >= self.best.1 - self.tol
    }

    /// Where `D′` is below its rounding bound (a flat minimum: a cusp, `q` at a centre of
    /// curvature) the squared distance cannot locate the minimum to better than `√err`: branch
    /// and bound on the piece `sub` of the curve itself, with the distance from `q` to its
    /// control box as the lower bound (convex hull), halving until that bound cannot beat the
    /// best by more than `tol` or the box is below `tol`.
    fn geometric(&mut self, sub: &Bez<V>, lo: f64, hi: f64, depth: u32) {
        let mid = 0.5 * (lo + hi);
        self.candidate(mid);
        let (blo, bhi) = sub.control_box();
        if (bhi - blo).length() <= self.tol || depth >= 64 {
            return;
        }
        let (l, r) = sub.split(0.5);
        let (bl, br) = (box_distance(&l, self.q), box_distance(&r, self.q));
        let (first, second) = if bl <= br {
            ((l, bl, lo, mid), (r, br, mid, hi))
        } else {
            ((r, br, mid, hi), (l, bl, lo, mid))
        };
        for (p, b, a, c) in [first, second] {
            if b < self.best.1 - self.tol {
                self.geometric(&p, a, c, depth + 1);
            }
        }
    }

    /// `dp` is `D` on `[lo, hi]`; the sign of `D′ ∝ (b − q)·b′` decides where its minimum is.
    fn visit(&mut self, dp: &mut Bernstein<N>, lo: f64, hi: f64) {
        self.visits += 1;
        let f = dp.deriv();
        let mid = 0.5 * (lo + hi);
        match f.classify() {
            // D increasing: the minimum is at lo; decreasing: at hi.
            Class::Positive => self.candidate(lo),
            Class::Negative => self.candidate(hi),
            Class::OneRoot => {
                if f.coeffs()[0] < 0.0 {
                    // − to +: the minimum of D on the interval is at the root r of D′.
                    // A point x with D(x) − D(r) ≤ ε(2√lb + ε) has |b(x) − q| ≤ |b(r) − q| + ε
                    // (as D(r) ≥ lb): with ε = tol/4, a candidate as good as the root within
                    // a quarter of the tolerance, which is all the search needs of it.
                    let eps = 0.25 * self.tol;
                    let lb = lower_bound(dp.min_coeff(), dp.err());
                    let budget = eps * (2.0 * Float::sqrt(lb) + eps);
                    self.candidate(lo + (hi - lo) * f.refine_root_within(budget));
                } else {
                    self.candidate(lo);
                    self.candidate(hi);
                }
            }
            Class::Flat => self.geometric(&self.b.subsegment(lo, hi), lo, hi, 0),
            Class::Unknown => {
                if hi - lo <= MIN_WIDTH || self.visits >= BUDGET {
                    self.geometric(&self.b.subsegment(lo, hi), lo, hi, 0);
                    return;
                }
                // Halved in place (dp becomes the right half): the half with the smaller
                // bound first, by reference (no copies of the halves).
                let mut l = dp.split_half_in_place();
                let (lm, rm) = (l.min_coeff(), dp.min_coeff());
                let order = if lm <= rm {
                    [(&mut l, lm, lo, mid), (dp, rm, mid, hi)]
                } else {
                    [(dp, rm, mid, hi), (&mut l, lm, lo, mid)]
                };
                for (p, m, a, b) in order {
                    if !self.prunable(m, p.err()) {
                        self.visit(p, a, b);
                    }
                }
            }
        }
    }
}

/// The distance from `q` to the control box of `b` (a lower bound of its distance to `b`).
fn box_distance<V: Vector>(b: &Bez<V>, q: V) -> f64 {
    let (lo, hi) = b.control_box();
    let below = lo - q;
    let above = q - hi;
    below.max_v(above).max_v(V::ORIGIN).length()
}

/// The global nearest point `(t, |b(t) − q|)` of `b` to `q` (finite), with the distance within
/// `tol > 0` of the true minimum ([`Curve::nearest`]).
pub(crate) fn nearest_bez<V: Vector>(b: &Bez<V>, q: V, tol: f64) -> (f64, f64) {
    // D has 2n + 1 coefficients: small arrays for low degrees.
    let n = b.degree();
    if !super::roots::COMPACT && n <= 3 {
        nearest_in::<V, 8>(b, q, tol)
    } else if !super::roots::COMPACT && n <= 7 {
        nearest_in::<V, 16>(b, q, tol)
    } else {
        nearest_in::<V, { super::roots::MAX_COEFFS }>(b, q, tol)
    }
}

fn nearest_in<V: Vector, const N: usize>(b: &Bez<V>, q: V, tol: f64) -> (f64, f64) {
    let mut s = Search::<V, N> {
        b,
        q,
        tol,
        best: (0.0, (b.start() - q).length()),
        visits: 0,
    };
    s.candidate(1.0);
    let mut d = squared_distance::<V, N>(b, q);
    // A first interior candidate where D's control polygon is lowest (the Bernstein
    // coefficient dᵢ sits over t = i/2n): a good best distance early prunes more.
    let c = d.coeffs();
    let i = (0..c.len()).fold(0, |m, i| if c[i] < c[m] { i } else { m });
    if i > 0 && i < d.degree() {
        s.candidate(i as f64 / d.degree() as f64);
    }
    if !s.prunable(d.min_coeff(), d.err()) {
        s.visit(&mut d, 0.0, 1.0);
    }
    s.best
}

impl<P: GeoPoint> Curve<P> {
    /// The globally nearest point of the curve to `q` over `t ∈ [0, 1]`: `(t, distance)`.
    ///
    /// **Tolerance**: `tol` (a distance, in the units of the points; finite, `> 0`) bounds the
    /// distance error: the returned distance `d = |p(t) − q|` (measured at the returned `t`,
    /// so the returned point is at that distance up to the rounding of evaluation) satisfies
    /// `d − tol ≤ min_{s∈[0,1]} |p(s) − q| ≤ d`. It is never a local minimum that is farther
    /// than the global one by more than `tol`. The parameter is what achieves that distance:
    /// near a minimum the distance is flat, so `t` itself is only as close to the exact
    /// minimizer as `|d(t) − d(t*)| ≤ tol` implies (about `√(2·tol/d″)`).
    ///
    /// **Method**: `D(t) = |p(t) − q|²` in Bernstein form (degree `2n`, from the Bézier polygon
    /// `V = P·M`); its derivative `D′ = 2 (p − q)·p′` (degree `2n − 1`) vanishes at every
    /// interior local extremum. Branch and bound over `[0, 1]`: an interval whose lower bound
    /// `minᵢ dᵢ` (convex hull, minus the rounding bound of the coefficients) cannot beat the best
    /// distance found so far by more than `tol` is pruned; otherwise the variation-diminishing
    /// sign test on `D′` proves `D` monotone (minimum at an end), isolates one root (refined by
    /// safeguarded Newton only until the distance there is provably within `tol/4` of the
    /// interval's minimum: `D(x) − D(r) ≤ ε(2√lb + ε)`, `ε = tol/4`, `lb` the interval's lower
    /// bound of `D`), or halves the interval (the half with the smaller bound first). The
    /// end points are candidates too. Where `D′` is flat within its rounding bound (a cusp, `q`
    /// at a centre of curvature) the squared distance is too coarse, and the search continues
    /// on the curve's own sub-polygons with the distance to their control boxes as the bound. Query points on the curve, at a cusp, and zero-length
    /// curves need no special case.
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0`,
    /// [`Error::NonFinite`] for a non-finite `q`.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // y = 4t(1 − t) over x = t: the top (½, 1) is nearest to (½, 2), at distance 1.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// let (t, d) = c.nearest(DVec2::new(0.5, 2.0), 1e-12)?;
    /// assert!((d - 1.0).abs() <= 1e-12 && (t - 0.5).abs() < 1e-5);
    /// assert!(c.nearest(DVec2::new(0.5, 2.0), 0.0).is_err());
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn nearest(&self, q: P, tol: f64) -> Result<(f64, f64), Error> {
        let tol = check_tol("tol", tol)?;
        let q = check_point("q", q.to_f64v())?;
        Ok(nearest_bez(&Bez::from_points(self.bezier_points()), q, tol))
    }
}
