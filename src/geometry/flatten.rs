//! Flattening: a polyline within a guaranteed Hausdorff distance of the curve, with close to
//! the fewest segments (adaptive), or with uniform parameter steps from Wang's bound.
//!
//! **Adaptive** ([`Curve::flatten`]). A chord of a short arc with curvature `κ` and length
//! `Δs` deviates by `≈ κΔs²/8`, so the fewest on-curve vertices for a tolerance `tol` are
//! spaced evenly in `F(t) = ∫₀ᵗ √|p′×p″| / √|p′| dt` (`= ∫ √|κ| ds`), `√(8·tol)` apart: the
//! asymptotic optimum `F(1)/√(8·tol)` segments (SPEC §9). `F` is estimated cheaply (a 2-point
//! Gauss rule on `max(8, 2n)` intervals, piecewise linear); each segment is planned
//! `√(8·σ·tol)` further in `F` (`σ = 0.9` leaves room for the estimate's error and the
//! curvature's variation), corrected by the ratio the previous segment actually achieved,
//! and **verified**: a segment that fails the bound below is shortened (by the square root
//! of the ratio, the bound being quadratic in the length) and verified again. Never is an
//! unverified segment emitted.
//!
//! **The per-segment bound.** The segment's Bézier polygon `W₀…Wₙ` (one de Casteljau split
//! of the remaining curve) has signed distances `dᵢ` to the chord line `W₀Wₙ`, `d₀ = dₙ = 0`,
//! so the distance of the curve to that line is the Bernstein polynomial
//! `d(t) = Σ dᵢBᵢⁿ(t) = t(1−t)·Σⱼ gⱼ Bⱼⁿ⁻²(t)`, `gⱼ = dⱼ₊₁·n(n−1)/((j+1)(n−1−j))`, hence
//! `|d(t)| ≤ ¼·maxⱼ|gⱼ|` (exact for a parabola, asymptotically tight; in 3D the `dᵢ` are the
//! perpendicular vectors and the bound holds for their norms). Where the polygon's
//! projections on the chord leave it by at most `o`, the curve's do too (convex hull), so the
//! distance to the *segment* is at most `√((¼ max|gⱼ|)² + o²)`. That bounds the distance
//! from the arc to the segment; the other direction follows because the arc's projection
//! onto the chord line covers the segment (it joins its two ends), each segment point being
//! within `|d(t)|` of the arc point projecting onto it. So the Hausdorff distance of each
//! arc to its segment, and of the curve to the polyline, is at most the bound.
//!
//! **Uniform** ([`Curve::flatten_uniform`]): vertices `p(i/N)` with
//! `N = ⌈√(n(n−1)·maxᵢ|Δ²Vᵢ| / (8·tol))⌉` — a linear interpolant in `t` of step `h` deviates
//! by at most `h²/8·max|p″|` and `|p″| ≤ n(n−1)·max|Δ²Vᵢ|` (SPEC §9). Cheap and guaranteed, but
//! more segments where the curvature varies.
//!
//! **Rounding** is accounted for: the bound is compared with `tol` minus a margin covering
//! the de Casteljau splits, the bound's own arithmetic and (for `f32` points) the rounding of
//! the emitted vertices; a `tol` not above four times that margin (about `10⁻¹³` times the
//! coordinates in `f64`, `10⁻⁶` in `f32`) is refused.

use super::bezier::Bez;
use super::{check_tol, GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::float::Float;
use crate::Curve;

/// The planned deviation as a fraction of the tolerance.
const SIGMA: f64 = 0.9;
/// The remaining curve is re-cut from the original polygon every this many segments, so the
/// rounding of repeated splits stays bounded.
const RESEED: u32 = 16;

/// The rounding margin of the flattening and cubic export of `b`, and the refusal of a `tol`
/// not above four times it.
pub(crate) fn margin<P: GeoPoint>(b: &Bez<P::F64>, tol: f64) -> Result<f64, Error> {
    let tol = check_tol("tol", tol)?;
    let n = b.degree() as f64;
    // Euclidean norm ≤ 2 × ∞-norm in 2D and 3D; each split adds ≤ (n + 1)ε of it per point.
    let scale = 2.0 * b.max_abs();
    let m = ((2 * RESEED + 8) as f64 * (n + 1.0) * f64::EPSILON + 2.0 * P::ROUNDING) * scale;
    if tol > 4.0 * m {
        Ok(m)
    } else {
        Err(Error::Range {
            name: "tol",
            value: tol,
            allowed: "a finite number > 0 above the rounding level of the curve's coordinates \
                      (about 1e-13 times them for f64 points, 1e-6 for f32)",
        })
    }
}

/// An upper bound of the Hausdorff distance between the curve of the Bézier polygon `w` and
/// the segment `w₀wₙ` (module docs).
#[inline]
pub(crate) fn segment_deviation<V: Vector>(w: &Bez<V>) -> f64 {
    let pts = w.points();
    let n = pts.len() - 1;
    if n <= 1 {
        return 0.0;
    }
    let a = pts[0];
    let c = pts[n] - a;
    let l2 = c.dot(c);
    if !(l2 > 0.0) {
        // A closed (or zero-length) piece: the convex hull's distance to the point.
        return pts.iter().map(|p| (*p - a).length()).fold(0.0, f64::max);
    }
    let l = Float::sqrt(l2);
    let e = c * (1.0 / l);
    let nn = (n * (n - 1)) as f64;
    let (mut g, mut over) = (0.0f64, 0.0f64);
    for (i, p) in pts.iter().enumerate().take(n).skip(1) {
        let v = *p - a;
        let u = v.dot(e);
        let perp = (v - e * u).length();
        g = g.max(perp * (nn / (i * (n - i)) as f64));
        over = over.max(-u).max(u - l);
    }
    let line = 0.25 * g;
    if over > 0.0 {
        Float::sqrt(line * line + over * over)
    } else {
        line
    }
}

/// The piecewise linear estimate of `F(t) = ∫₀ᵗ √|p′×p″|/√|p′|` on `K` equal intervals.
struct Density {
    k: usize,
    cum: [f64; 2 * MAX_POINTS + 1],
    /// Interval of the last inverse lookup (targets only increase).
    cursor: usize,
}

impl Density {
    fn new<V: Vector>(b: &Bez<V>) -> Self {
        let k = (2 * b.degree()).clamp(8, 2 * MAX_POINTS);
        let h1 = b.hodograph();
        let h2 = h1.hodograph();
        let f = |t: f64| {
            let (d1, d2) = (h1.eval(t), h2.eval(t));
            let speed = d1.length();
            if speed > 0.0 {
                Float::sqrt(d1.cross_norm(d2) / speed)
            } else {
                0.0
            }
        };
        let mut cum = [0.0; 2 * MAX_POINTS + 1];
        let dt = 1.0 / k as f64;
        // 2-point Gauss nodes (1 ± 1/√3)/2 of each interval.
        let r = 0.5 / Float::sqrt(3.0);
        let (x0, x1) = (0.5 - r, 0.5 + r);
        for i in 0..k {
            let a = i as f64 * dt;
            cum[i + 1] = cum[i] + 0.5 * dt * (f(a + x0 * dt) + f(a + x1 * dt));
        }
        Density { k, cum, cursor: 0 }
    }

    fn total(&self) -> f64 {
        self.cum[self.k]
    }

    /// `F(t)`.
    fn at(&self, t: f64) -> f64 {
        let x = t * self.k as f64;
        let i = (x as usize).min(self.k - 1);
        self.cum[i] + (x - i as f64) * (self.cum[i + 1] - self.cum[i])
    }

    /// The `t` with `F(t) = target` (`0 ≤ target < total`).
    fn inverse(&mut self, target: f64) -> f64 {
        while self.cursor > 0 && self.cum[self.cursor] > target {
            self.cursor -= 1;
        }
        while self.cursor + 1 < self.k && self.cum[self.cursor + 1] <= target {
            self.cursor += 1;
        }
        let i = self.cursor;
        let (a, b) = (self.cum[i], self.cum[i + 1]);
        let frac = if b > a {
            ((target - a) / (b - a)).clamp(0.0, 1.0)
        } else {
            1.0
        };
        (i as f64 + frac) / self.k as f64
    }
}

/// The adaptive flattening of `b` (module docs): calls `emit` with `b(0)`, then each
/// vertex, the last being exactly `b(1)`; every segment within `tol − margin`.
pub(crate) fn flatten_bez<V: Vector>(b: &Bez<V>, tol: f64, margin: f64, mut emit: impl FnMut(V)) {
    emit(b.start());
    if b.degree() <= 1 {
        emit(b.end());
        return;
    }
    let tol_eff = tol - margin;
    let mut density = Density::new(b);
    let total = density.total();
    let step = Float::sqrt(8.0 * SIGMA * tol_eff);
    let mut rem = *b;
    let mut seg = *b;
    let (mut cur, mut f_cur, mut lam) = (0.0f64, 0.0f64, 1.0f64);
    let mut since_reseed = 0;
    loop {
        let target = f_cur + lam * step;
        let mut next = if target >= total - 0.25 * step {
            1.0
        } else {
            density.inverse(target).max(cur + (1.0 - cur) * 1e-9)
        };
        loop {
            let u = if next >= 1.0 {
                1.0
            } else {
                (next - cur) / (1.0 - cur)
            };
            let mut right = rem;
            if u < 1.0 {
                right.split_in_place(u, &mut seg);
            } else {
                seg = rem;
            }
            let dev = segment_deviation(&seg);
            // A piece this short deviates far below any admissible tol (|p″|h²/8 with
            // h < 2⁻⁴⁰): the guard only stops a NaN from looping.
            if dev <= tol_eff || !(dev == dev) || next - cur < 1e-12 {
                if u >= 1.0 {
                    emit(b.end());
                    return;
                }
                emit(seg.end());
                let ratio = (dev / tol_eff).max(1e-3);
                lam = (lam * Float::sqrt(SIGMA / ratio)).clamp(0.25, 4.0);
                cur = next;
                f_cur = density.at(cur);
                since_reseed += 1;
                rem = if since_reseed == RESEED {
                    since_reseed = 0;
                    b.split(cur).1
                } else {
                    right
                };
                break;
            }
            let shrink = (0.95 * Float::sqrt(tol_eff / dev)).clamp(0.1, 0.95);
            lam *= shrink;
            next = cur + (next - cur) * shrink;
        }
    }
}

/// Wang's uniform segment count for `b` at `tol_eff` (module docs).
pub(crate) fn uniform_count<V: Vector>(b: &Bez<V>, tol_eff: f64) -> f64 {
    let pts = b.points();
    let n = pts.len() - 1;
    let max_d2 = pts
        .windows(3)
        .map(|w| (w[2] - w[1] * 2.0 + w[0]).length())
        .fold(0.0, f64::max);
    Float::ceil(Float::sqrt(
        (n * n.saturating_sub(1)) as f64 * max_d2 / (8.0 * tol_eff),
    ))
    .max(1.0)
}

impl<P: GeoPoint> Curve<P> {
    /// Flattens the curve to a polyline whose Hausdorff distance to the curve is at most
    /// `tol` (in length units) — guaranteed, rounding included — with close to the fewest
    /// segments: about `1.05 × ∫√(|κ|/(8·tol)) ds` for small `tol`, the asymptotic optimum
    /// for vertices on the curve (module [`geometry::flatten`](crate::geometry) docs).
    ///
    /// Calls `f` with each vertex in order: first exactly `p(0)`, last exactly `p(1)` (the
    /// end control points), every vertex a point of the curve. Works for every degree,
    /// cusps, loops and straight or degenerate curves (a zero-length curve gives `p(0)`,
    /// `p(1)`).
    ///
    /// `tol` must be finite, `> 0` and above the rounding level of the coordinates
    /// (about `10⁻¹³` of them for `f64` points, `10⁻⁶` for `f32`), else [`Error::Range`].
    ///
    /// ```
    /// use ballcurve::{Curve, Family, glam::DVec2};
    /// let pts = [(0., 0.), (10., 25.), (25., 30.), (40., -5.), (55., 10.), (70., 40.), (80., 0.)]
    ///     .map(|(x, y)| DVec2::new(x, y));
    /// let c = Curve::new(Family::Alpha(0.25), &pts)?;
    /// let mut poly = Vec::new();
    /// c.flatten(1e-2, |p| poly.push(p))?;
    /// assert_eq!((poly[0], *poly.last().unwrap()), (pts[0], pts[6]));
    /// assert!(poly.len() < 60);
    /// assert!(c.flatten(0.0, |_| ()).is_err());
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn flatten(&self, tol: f64, mut f: impl FnMut(P)) -> Result<(), Error> {
        let b = Bez::from_points(self.bezier_points());
        let m = margin::<P>(&b, tol)?;
        // The ends are the widened end control points: exactly p(0), p(1) again after
        // rounding back (f32 → f64 → f32 is the identity).
        flatten_bez(&b, tol, m, |v| f(P::from_f64v(v)));
        Ok(())
    }

    /// Flattens with uniform parameter steps: the vertices `p(i/N)`, `i = 0…N`, with Wang's
    /// bound generalized to degree `n`: `N = ⌈√(n(n−1)·maxᵢ|Δ²Vᵢ| / (8·tol))⌉` over the Bézier
    /// polygon `V` (SPEC §9). The Hausdorff distance is at most `tol` (guaranteed, rounding
    /// included); cheaper per vertex than [`flatten`](Self::flatten) but with more segments
    /// where the curvature is uneven. First vertex exactly `p(0)`, last exactly `p(1)`.
    ///
    /// Errors as [`flatten`](Self::flatten).
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // p = (2t, 2t²): |p″| = 4, so N = ⌈√(2·1·2/(8·0.01))⌉ = ⌈√50⌉ = 8.
    /// let c = Curve::bezier(&[DVec2::ZERO, DVec2::new(1., 0.), DVec2::new(2., 2.)])?;
    /// let mut n = 0;
    /// c.flatten_uniform(0.01, |_| n += 1)?;
    /// assert_eq!(n, 9);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn flatten_uniform(&self, tol: f64, mut f: impl FnMut(P)) -> Result<(), Error> {
        let b = Bez::from_points(self.bezier_points());
        let m = margin::<P>(&b, tol)?;
        let count = uniform_count(&b, tol - m);
        // Counts beyond 2⁵³ cannot be stepped; the margin check keeps them far below.
        let count = count.min(9.0e15) as u64;
        let pts = self.bezier_points();
        f(pts[0]);
        for i in 1..count {
            f(P::from_f64v(b.eval(i as f64 / count as f64)));
        }
        f(pts[self.degree()]);
        Ok(())
    }
}
