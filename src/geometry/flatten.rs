//! Flattening: a polyline within a guaranteed Hausdorff distance of the curve, with close to
//! the fewest segments (adaptive), or with uniform parameter steps from Wang's bound.
//!
//! **Adaptive** ([`Curve::flatten`]). A chord of a short arc with curvature `κ` and length
//! `Δs` deviates by `≈ κΔs²/8`, so the fewest on-curve vertices for a tolerance `tol` are
//! spaced evenly in `F(t) = ∫₀ᵗ √|p′×p″| / √|p′| dt` (`= ∫ √|κ| ds`), `√(8·tol)` apart: the
//! asymptotic optimum `F(1)/√(8·tol)` segments (SPEC §9). `F` is estimated cheaply (a 2-point
//! Gauss rule on 6 intervals for walks of fewer than 16 planned segments, else on
//! `max(8, 4n)`, and on 32 where the integrand varies sharply within them, piecewise linear on their halves there
//! (with the density linear between each interval's two nodes: a third of the failed
//! segments of a constant one), from the Taylor coefficients of
//! `p′` at `½` and a division-free quarter root — a plan, which no bound relies on); each
//! segment is planned `√(8·σ·tol)` further in `F` (`σ = 0.85` leaves room for the estimate's
//! error and the curvature's variation) and **verified**: a segment that fails is shortened
//! (by the square root of the ratio, the bounds being quadratic in the length — for the quick
//! bound's `h⁴` term, of the ratio that lands both terms on `tol`) and verified again. Never is an unverified segment emitted. The verification is a quick bound from
//! `p′`, `p″` at the segment's ends (see `flatten_bez`); the tight bound below decides only
//! where the quick one cannot (the arc's projection onto the chord not shown monotone, as
//! near a cusp, or a closed piece), or where only its term from the global bound of `p⁗`
//! fails (long segments of high degrees) — elsewhere, on these curves, computing the sub-polygon
//! costs more than the few segments it saves.
//!
//! **The per-segment bound.** The segment's Bézier polygon `W₀…Wₙ` (de Casteljau) has
//! signed distances `dᵢ` to the chord line `W₀Wₙ`, `d₀ = dₙ = 0`, so the distance of the curve to that line is the Bernstein polynomial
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
//! the evaluations and de Casteljau splits, the bound's own arithmetic and (for `f32`
//! points) the rounding of the emitted vertices; a `tol` not above four times that margin
//! (about `10⁻¹³` times the coordinates in `f64`, `10⁻⁶` in `f32`) is refused. The bounds
//! are computed without overflow for coordinates up to about `10¹⁵⁰`; beyond, where squares
//! of lengths overflow, a segment whose bound is not finite is taken as is (the call
//! still ends and never panics, but the tolerance is then not guaranteed).

use super::bezier::{Bez, Jet};
use super::{check_tol, GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::float::Float;
use crate::Curve;

/// The planned deviation as a fraction of the tolerance.
const SIGMA: f64 = 0.85;
/// The density estimate is refined when the node values' differences within the intervals,
/// summed, exceed this fraction of the values' sum (a sharp turn, whose peak of curvature
/// the coarse estimate would smear: the plan then costs up to 1.7 × the optimum count of
/// segments for tight quadratics, against 1.17 refined, in a study of 7326 random Bézier
/// curves of degrees 1–12 at `tol = 10⁻⁴`).
const ROUGH: f64 = 0.15;
/// The number of intervals of the refined estimate.
const REFINED: usize = 32;
/// The estimate is not refined for walks of fewer planned segments than this (the refinement
/// costs more than the segments it saves).
const FEW: f64 = 16.0;
/// The number of intervals of the first, coarse estimate: kept for walks of fewer than
/// [`FEW`] planned steps, else replaced by `max(8, 4n)`. For such short walks the finer
/// estimate costs more than it saves: 1000 random cubics in a 100 × 100 box at `tol = 0.25`
/// take 12 % fewer instructions per curve for 0.7 % more segments (5000 random Bézier
/// curves of degrees 1–12 in a 200 × 200 box: −0.1 to +0.6 % segments at `tol` 0.1–10).
const COARSE: usize = 6;
/// The most pieces of the density's piecewise linear `F`: two per interval.
const PIECES: usize = 4 * MAX_POINTS;

/// The rounding margin of the flattening and cubic export of `b`, and the refusal of a `tol`
/// not above four times it.
pub(crate) fn margin<P: GeoPoint, const N: usize>(
    b: &Bez<P::F64, N>,
    tol: f64,
) -> Result<f64, Error> {
    let tol = check_tol("tol", tol)?;
    let n = b.degree() as f64;
    // Euclidean norm ≤ 2 × ∞-norm in 2D and 3D; an evaluation or a split errs by ≤ (n + 1)ε
    // of it per point, and the bounds' arithmetic by a few ε more.
    let scale = 2.0 * b.max_abs();
    let m = (32.0 * (n + 1.0) * f64::EPSILON + 2.0 * P::ROUNDING) * scale;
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

/// The weights `(n(n−1)/(i(n−i)))²` of the deviation bound for one degree (module docs:
/// `gᵢ₋₁ = dᵢ·n(n−1)/(i(n−i))`).
pub(crate) struct Weights {
    w2: [f64; MAX_POINTS],
}

impl Weights {
    pub(crate) fn new(n: usize) -> Self {
        let mut w2 = [0.0; MAX_POINTS];
        for (i, w) in w2.iter_mut().enumerate().take(n).skip(1) {
            let g = (n * (n - 1)) as f64 / (i * (n - i)) as f64;
            *w = g * g;
        }
        Weights { w2 }
    }

    /// An upper bound of the Hausdorff distance between the curve of the Bézier polygon `w`
    /// and the segment `w₀wₙ` (module docs), or `None` when it is at most `tol`. With the
    /// unit chord `ĉ` and `v = wᵢ − w₀`: `|dᵢ| = |ĉ × v|`, and the projection leaves the
    /// segment where `ĉ·v < 0` or `ĉ·v > |c|`.
    #[inline]
    pub(crate) fn exceeds<V: Vector, const N: usize>(
        &self,
        w: &Bez<V, N>,
        tol: f64,
    ) -> Option<f64> {
        let pts = w.points();
        let n = pts.len() - 1;
        if n <= 1 {
            return None;
        }
        let a = pts[0];
        let c = pts[n] - a;
        let l2 = c.dot(c);
        if l2.is_nan() || l2 <= 0.0 {
            // A closed (or zero-length) piece: the convex hull's distance to the point.
            let d = pts.iter().map(|p| (*p - a).length()).fold(0.0, f64::max);
            return if d <= tol { None } else { Some(d) };
        }
        // With the unit chord ĉ (squares stay in range): ĉ·v and |ĉ × v|.
        let l = Float::sqrt(l2);
        let e = c * (1.0 / l);
        let (mut g2, mut lo, mut hi) = (0.0f64, 0.0f64, l);
        for (p, w2) in pts[1..n].iter().zip(&self.w2[1..n]) {
            let v = *p - a;
            let u = v.dot(e);
            g2 = g2.max(e.cross_sq(v) * w2);
            lo = lo.min(u);
            hi = hi.max(u);
        }
        // ¼·max|gⱼ| ≤ tol  ⇔  max gⱼ² ≤ 16·tol².
        let inside = lo >= 0.0 && hi <= l;
        if inside && g2 <= 16.0 * tol * tol {
            return None;
        }
        let line = 0.25 * Float::sqrt(g2);
        let dev = if inside {
            line
        } else {
            let over = (-lo).max(hi - l);
            Float::sqrt(line * line + over * over)
        };
        if dev <= tol {
            None
        } else {
            Some(dev)
        }
    }
}

/// The piecewise linear estimate of `F(t) = ∫₀ᵗ √|p′×p″|/√|p′|` on the halves of
/// `K = max(8, 4n)` equal intervals (at most 50; 32 when `K` is smaller and the integrand
/// rough, see [`ROUGH`]), each half's increment from the density linear through its
/// interval's two Gauss nodes; for walks of fewer than [`FEW`] steps on [`COARSE`]
/// intervals themselves, unrefined. Only the plan of the walk, never a bound, rests on it.
struct Density {
    /// The number of pieces, `2K` (or `K`).
    k: usize,
    cum: [f64; PIECES + 1],
    /// The inverse on piece `i`: `t = base[i] + slope[i]·F` (`slope[i] = 0` for an empty
    /// piece).
    base: [f64; PIECES],
    slope: [f64; PIECES],
    /// Piece of the last lookup (targets increase from there).
    cursor: usize,
}

impl Density {
    /// The estimate for `b` (degree `n ≥ 1`), for a walk of `step` in `F` (the refinement
    /// is skipped where the coarse `F(1)` is below [`FEW`] steps).
    fn new<V: Vector, const N: usize>(b: &Bez<V, N>, step: f64) -> Self {
        let n = b.degree();
        // p′ scaled by 4⁻ᵐ ≈ 1/max|p′| (exact), so that the powers below stay in range; the
        // integrand scales by 2⁻ᵐ, undone at the end.
        let h = b.hodograph();
        let m = (exponent(h.max_abs()) / 2).clamp(-500, 500);
        let (down, up) = (pow2(-2 * m), pow2(m));
        let d = h.degree();
        // Taylor coefficients of the scaled p′ in v = 2t − 1: the polygon of [½, 1] (de
        // Casteljau) and its forward differences, cₖ = C(d, k)·Δᵏr₀.
        let mut w = [V::ORIGIN; N];
        for (dst, src) in w.iter_mut().zip(h.points()) {
            *dst = *src * down;
        }
        let mut r = [V::ORIGIN; N];
        r[d] = w[d];
        for level in 1..=d {
            for i in 0..=d - level {
                w[i] = (w[i] + w[i + 1]) * 0.5;
            }
            r[d - level] = w[d - level];
        }
        let mut coef = [V::ORIGIN; N];
        for (j, (c, binom)) in coef
            .iter_mut()
            .zip(crate::math::binomial_row(d))
            .enumerate()
        {
            *c = r[0] * *binom;
            for i in 0..d - j {
                r[i] = r[i + 1] - r[i];
            }
        }
        // 2-point Gauss nodes (1 ± 1/√3)/2 of each interval; the integrand
        // √(|p′×p″|/|p′|) = c²·(c⁶s)^(−¼) with c² = |p′×p″|², s = |p′|² (no division).
        let r3 = 0.5 / Float::sqrt(3.0);
        let (x0, x1) = (0.5 - r3, 0.5 + r3);
        let mut c2s = [0.0; 4 * MAX_POINTS];
        // `c⁶s`, then (in place) the integrand's values.
        let mut f = [0.0; 4 * MAX_POINTS];
        let exact = !super::roots::COMPACT && N >= 2 && d + 2 == N;
        // `COARSE` intervals, kept for a walk of fewer than `FEW` steps; else `max(8, 4n)`;
        // where the integrand varies sharply within them (the differences of the node pairs
        // more than `ROUGH` of their sum: a tight turn), once more on `REFINED` intervals.
        let full = (4 * n).clamp(8, 2 * MAX_POINTS);
        let mut k = COARSE.min(full);
        let mut dt = 1.0 / k as f64;
        loop {
            for (i, (c2, x)) in c2s.iter_mut().zip(f.iter_mut()).enumerate().take(2 * k) {
                let node = if i % 2 == 0 { x0 } else { x1 };
                let v = 2.0 * ((i / 2) as f64 + node) * dt - 1.0;
                // Degree N − 2 exactly: a slice of constant length (the loop unrolls).
                let (d1, d2) = if exact {
                    horner_with_derivative(&coef[..N.saturating_sub(1)], v)
                } else {
                    horner_with_derivative(&coef[..=d], v)
                };
                *c2 = d1.cross_sq(d2 * 2.0);
                *x = *c2 * *c2 * *c2 * d1.dot(d1);
            }
            // A separate pass of plain arithmetic (it vectorizes).
            for (x, c2) in f.iter_mut().zip(&c2s).take(2 * k) {
                let y = *c2 * inv_fourth_root(*x) * up;
                *x = if *x > 1e-250 { y } else { 0.0 };
            }
            let (mut var, mut sum) = (0.0, 0.0);
            for p in f[..2 * k].chunks_exact(2) {
                var += (p[0] - p[1]).abs();
                sum += p[0] + p[1];
            }
            let short = 0.5 * dt * sum < FEW * step;
            if k < full && !short {
                k = full;
                dt = 1.0 / k as f64;
                continue;
            }
            if k >= REFINED {
                break;
            }
            let rough = var > ROUGH * sum;
            if !rough || short {
                break;
            }
            k = REFINED;
            dt = 1.0 / k as f64;
        }
        // F on the halves of the intervals, from the linear density through each
        // interval's two node values: ∫ over the first half = ½·dt·f(¼), f(¼) =
        // f₀ + c·(f₁ − f₀), c = (¼ − x₀)/(x₁ − x₀) (the halves sum to the interval's rule).
        // (Whole intervals for walks of fewer than FEW steps, where the halves cost more
        // than the failed segments they save.)
        let c = (0.25 - x0) / (x1 - x0);
        let half = 0.5 * dt;
        let mut cum = [0.0; PIECES + 1];
        let coarse: f64 = half * f[..2 * k].iter().sum::<f64>();
        let split = coarse >= FEW * step;
        let (pieces, width) = if split { (2 * k, half) } else { (k, dt) };
        for i in 0..k {
            let (f0, f1) = (f[2 * i], f[2 * i + 1]);
            if split {
                cum[2 * i + 1] = cum[2 * i] + half * (f0 + c * (f1 - f0));
                cum[2 * i + 2] = cum[2 * i] + half * (f0 + f1);
            } else {
                cum[i + 1] = cum[i] + half * (f0 + f1);
            }
        }
        if !cum[pieces].is_finite() {
            // Overflow (coordinates near the largest float): plan uniformly in t.
            for (i, c) in cum.iter_mut().enumerate().take(pieces + 1) {
                *c = i as f64 / pieces as f64;
            }
        }
        let (mut base, mut slope) = ([0.0; PIECES], [0.0; PIECES]);
        for i in 0..pieces {
            let w = cum[i + 1] - cum[i];
            // An empty piece maps to its end.
            (base[i], slope[i]) = if w > 0.0 {
                let s = width / w;
                (i as f64 * width - cum[i] * s, s)
            } else {
                ((i + 1) as f64 * width, 0.0)
            };
        }
        Density {
            k: pieces,
            cum,
            base,
            slope,
            cursor: 0,
        }
    }

    fn total(&self) -> f64 {
        self.cum[self.k]
    }

    /// `F(t)` (`0 ≤ t ≤ 1`); the lookups restart from its interval.
    fn at(&mut self, t: f64) -> f64 {
        let x = t * self.k as f64;
        let i = ((x as i32).max(0) as usize).min(self.k - 1);
        self.cursor = i;
        self.cum[i] + (x - i as f64) * (self.cum[i + 1] - self.cum[i])
    }

    /// The `t` with `F(t) = target` (`F` at the last lookup `≤ target < total`).
    fn inverse(&mut self, target: f64) -> f64 {
        while self.cursor + 1 < self.k && self.cum[self.cursor + 1] <= target {
            self.cursor += 1;
        }
        let i = self.cursor;
        self.base[i] + self.slope[i] * target
    }
}

/// `Σ cₖvᵏ` and its derivative in `v` (Horner).
#[inline(always)]
fn horner_with_derivative<V: Vector>(c: &[V], v: f64) -> (V, V) {
    let mut a = V::ORIGIN;
    let mut da = V::ORIGIN;
    for ck in c.iter().rev() {
        da = da * v + a;
        a = a * v + *ck;
    }
    (a, da)
}

/// The binary exponent of a positive `x` (`⌊log₂ x⌋` for normal numbers).
fn exponent(x: f64) -> i32 {
    ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023
}

/// `2ᵏ` for `−1022 ≤ k ≤ 1023`.
fn pow2(k: i32) -> f64 {
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// `x^(−¼)` for a positive normal `x`, within a relative 2·10⁻⁵: the exponent quartered
/// through the bits (within 3.3 %), then two Newton steps `y ← y·(5 − x·y⁴)/4`, whose
/// relative error `e` becomes `−2.5e²` (a plan, not a bound, uses it).
#[inline(always)]
fn inv_fourth_root(x: f64) -> f64 {
    let mut y = f64::from_bits(0x4feb_0000_0000_0000 - (x.to_bits() >> 2));
    for _ in 0..2 {
        let y2 = y * y;
        y *= 1.25 - 0.25 * x * y2 * y2;
    }
    y
}

/// `(M₃, M₄)`: the largest norms of the 3rd and 4th hodographs' points (the differences times
/// `n!/(n−k)!`), bounds of `|b‴|`, `|b⁗|` on `[0, 1]` (convex hull); 0 above the degree (the
/// hodograph of a degree-0 polygon is the zero polygon).
fn derivative_bounds<V: Vector, const N: usize>(b: &Bez<V, N>) -> (f64, f64) {
    let largest = |d: &Bez<V, N>| d.points().iter().map(|p| p.length()).fold(0.0, f64::max);
    let h3 = b.hodograph().hodograph().hodograph();
    (largest(&h3), largest(&h3.hodograph()))
}

/// The adaptive flattening of `b` (module docs): calls `emit` with `b(0)`, then each
/// vertex, the last being exactly `b(1)`; every segment within `tol − margin`.
///
/// Each candidate segment `[a, c]` (width `h`, chord `q = p(c) − p(a)`, unit `q̂`) is first
/// tested with the derivatives at its two ends and the global bounds `M₃ ≥ |p‴|`,
/// `M₄ ≥ |p⁗|`: the distance `d(s)` of the arc to the chord line has `d(0) = d(1) = 0` and
/// `d″ = h²·p″×q̂`, which is the linear interpolant of its end values `h²A`, `h²B` up to
/// `h⁴/8·M₄` (exact for a cubic, `M₄ = 0`); so
/// `|d| ≤ h²·min(max(A, B)/8, 0.06416(A + B)) + h⁴M₄/64` (Green's function of `d″`); where
/// `p′·q̂ > 0` on the segment (its end values minus `h²/8·M₃`) the arc's projection onto the
/// chord is monotone, so the distance to the line is the distance to the segment. A segment
/// failing this quick test is shortened by the ratio of its bound, except where only the
/// monotonicity failed with the line bound at most `1.25·tol` (near a cusp, or a closed
/// piece), or where the arc is monotone and only the `h⁴M₄` term fails: there the tight
/// sub-polygon bound ([`Weights::exceeds`]) decides (and gives the ratio).
///
/// The vertices are planned and evaluated `B` at a time ([`batch`]).
pub(crate) fn flatten_bez<V: Vector, const N: usize, const B: usize>(
    b: &Bez<V, N>,
    tol: f64,
    margin: f64,
    mut emit: impl FnMut(V),
) {
    emit(b.start());
    if b.degree() <= 1 {
        emit(b.end());
        return;
    }
    let tol_eff = tol - margin;
    let jet = Jet::new(b);
    let (m3, m4) = derivative_bounds(b);
    let step = Float::sqrt(8.0 * SIGMA * tol_eff);
    let mut density = Density::new(b, step);
    let total = density.total();
    let bounds = (m3, m4);
    // Batches pay off on long walks: for the sextics (capacities 5–7) a short walk goes one
    // vertex at a time.
    if B > 1 && N > 4 && total < LONG_WALK * step {
        walk::<V, N, 1>(b, &jet, &mut density, bounds, (tol_eff, step), emit)
    } else {
        walk::<V, N, B>(b, &jet, &mut density, bounds, (tol_eff, step), emit)
    }
}

/// The walk of [`flatten_bez`] from `b(0)` (already emitted), `B` planned vertices at a time.
fn walk<V: Vector, const N: usize, const B: usize>(
    b: &Bez<V, N>,
    jet: &Jet<V, N>,
    density: &mut Density,
    bounds: (f64, f64),
    (tol_eff, step): (f64, f64),
    mut emit: impl FnMut(V),
) {
    let total = density.total();
    let (mut cur, mut f_cur) = (0.0f64, 0.0f64);
    let mut at_cur = jet.at(0.0); // at_cur[0] = b(0) exactly
    loop {
        // The next `B` planned vertices, `step` apart in F, evaluated together:
        // their evaluations are independent, so they overlap in the processor instead of
        // each waiting for the previous segment's test (the plan does not depend on the
        // tests unless one fails, which discards the rest of the batch). The vertices are
        // those of planning one at a time.
        let mut ts = [1.0f64; B];
        let mut fs = [0.0f64; B];
        let mut count = 0;
        let (mut t, mut f) = (cur, f_cur);
        while count < B {
            f += step;
            fs[count] = f;
            if f >= total - 0.25 * step {
                count += 1;
                break;
            }
            t = density.inverse(f).max(t + (1.0 - t) * 1e-9);
            ts[count] = t;
            count += 1;
        }
        let mut at = [[V::ORIGIN; 3]; B];
        for (a, t) in at.iter_mut().zip(&ts).take(count) {
            // At t = 1 the jet gives b(1) exactly (as b(0) at 0).
            *a = jet.at(*t);
        }
        let mut shrink = None;
        for ((next, at_next), f) in ts.iter().zip(&at).zip(&fs).take(count) {
            if let Some(s) = segment_verdict(b, tol_eff, bounds, (cur, &at_cur), (*next, at_next)) {
                shrink = Some((s, *next - cur));
                break;
            }
            emit(at_next[0]);
            if *next >= 1.0 {
                return;
            }
            (cur, at_cur) = (*next, *at_next);
            // The planned vertex is at F = f (up to the clamp above, which only moves it
            // where F is flat).
            f_cur = *f;
        }
        // A failed segment: shortened until it passes; F is then looked up afresh.
        if let Some((mut s, mut h)) = shrink {
            loop {
                let next = cur + h * s;
                let at_next = jet.at(next);
                match segment_verdict(b, tol_eff, bounds, (cur, &at_cur), (next, &at_next)) {
                    Some(s2) => (s, h) = (s2, next - cur),
                    None => {
                        emit(at_next[0]);
                        if next >= 1.0 {
                            return;
                        }
                        (cur, at_cur) = (next, at_next);
                        f_cur = density.at(cur);
                        break;
                    }
                }
            }
        }
    }
}

/// The lowest degree at which a segment that fails only by the quick bound's `h⁴M₄` term
/// (at least a quarter of the tolerance) is decided by its sub-polygon's tight bound rather
/// than shortened: for high degrees the global bound `M₄` is crude (random curves of degrees
/// 22–24 took up to 1.28 × the optimum count of segments at `tol = 10⁻³`, 1.14 × with the
/// tight bound); for the sextics the sub-polygon costs more than the segments it saves
/// (28 % more instructions at `tol = 0.25` for 5 % fewer segments).
const TIGHT_DEGREE: usize = 8;

/// Walks of capacities 5–7 (the sextics) with fewer planned segments than this go one vertex
/// at a time.
const LONG_WALK: f64 = 32.0;

/// [`flatten_bez`] with the vertices planned and evaluated 4 at a time for capacities
/// `N ≤ 7`, one at a time for the larger jets of higher degrees. For the cubics (`N ≤ 4`)
/// batches take about a fifth less time per segment at `tol = 10⁻³` than one at a time with
/// the same plan, the same at `0.25`, as one segment's evaluation and test no longer wait on
/// the previous one's (batches of 2 or 3 were slower). For the sextics (`N` 5–7), since the
/// jet's evaluation has no division, batches of 4 take 0.83–0.88 of the time at `10⁻³`
/// (batches of 2: 0.98) but are slower on short walks, which go one at a time
/// ([`LONG_WALK`]).
fn batch<V: Vector, const N: usize>(b: &Bez<V, N>, tol: f64, margin: f64, emit: impl FnMut(V)) {
    if N <= 7 {
        flatten_bez::<V, N, 4>(b, tol, margin, emit)
    } else {
        flatten_bez::<V, N, 1>(b, tol, margin, emit)
    }
}

/// The verification of the segment from `b(cur)` to `b(next)` (with the jets `[b, b′, b″]`
/// at both ends) by the quick bound, or where it cannot decide by the sub-polygon's
/// ([`flatten_bez`]): `None` when it is within `tol_eff` (or is taken as is: shorter than
/// `10⁻¹²`, or a non-finite bound), else the factor by which to shorten it.
#[inline(always)]
fn segment_verdict<V: Vector, const N: usize>(
    b: &Bez<V, N>,
    tol_eff: f64,
    (m3, m4): (f64, f64),
    (cur, [p_cur, d1_cur, d2_cur]): (f64, &[V; 3]),
    (next, [p, d1, d2]): (f64, &[V; 3]),
) -> Option<f64> {
    let q = *p - *p_cur;
    let l = q.length();
    let h = next - cur;
    let slack = 0.125 * h * h;
    // Scaled by |q|: with A, B the end values of |p″×q| (d″ = h²·p″×q̂ is linear up to
    // h²·slack·M₄), d = −∫G·d″ gives |d(s)| ≤ h²·s(1−s)(A(2−s) + B(1+s))/6 ≤
    // h²·0.06416·(A + B) (max of s(1−s)(2−s) is 0.38490…), and ≤ h²·max(A, B)/8.
    let (ea, eb) = (d2_cur.curvature_cross(q).abs(), d2.curvature_cross(q).abs());
    let bend = (0.125 * ea.max(eb)).min(0.06416 * (ea + eb));
    let bent = h * h * bend;
    let quartic = slack * slack * m4 * l;
    let line = bent + quartic;
    let monotone = d1.dot(q).min(d1_cur.dot(q)) > slack * m3 * l;
    let dev = if line <= tol_eff * l && monotone {
        None
    } else if if monotone {
        bent > tol_eff * l || quartic < 0.25 * tol_eff * l || b.degree() < TIGHT_DEGREE
    } else {
        line > 1.25 * tol_eff * l
    } {
        // Too long: shorten by the quick bound.
        // The deviation at which the shrink by √(tol/dev) lands the two terms (∝ h², ∝ h⁴)
        // on tol: (Q + √(Q² + 4·R·tol))/2 (= line/|q| for a cubic).
        let (quad, quart) = (bent / l, slack * slack * m4);
        Some(0.5 * (quad + Float::sqrt(quad * quad + 4.0 * quart * tol_eff)))
    } else {
        // Not monotone (or closed), or only the global `M₄` term fails, being at least a
        // quarter of tol, for a degree ≥ TIGHT_DEGREE: the tight bound of the sub-polygon.
        Weights::new(b.degree()).exceeds(&b.subsegment(cur, next), tol_eff)
    };
    // A piece this short deviates far below any admissible tol (|p″|h²/8 with h < 10⁻¹²),
    // and a non-finite bound means an overflow (coordinates near the largest float):
    // either way the segment is taken, so the walk always ends.
    match dev {
        Some(dev) if dev.is_finite() && h >= 1e-12 => Some(crate::float::clamp(
            0.95 * Float::sqrt(tol_eff / dev),
            0.1,
            0.95,
        )),
        _ => None,
    }
}

/// [`Curve::flatten`] of the Bézier polygon `pts` (degree `< N`) in arrays of capacity `N`.
fn flatten_in<P: GeoPoint, const N: usize>(
    pts: &[P],
    tol: f64,
    emit: impl FnMut(P::F64),
) -> Result<(), Error> {
    let b = Bez::<_, N>::from_points(pts);
    let m = margin::<P, N>(&b, tol)?;
    batch(&b, tol, m, emit);
    Ok(())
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
    /// for vertices on the curve ([module docs](crate::geometry::flatten)).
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
        // The ends are the widened end control points: exactly p(0), p(1) again after
        // rounding back (f32 → f64 → f32 is the identity).
        let emit = |v| f(P::from_f64v(v));
        let pts = self.bezier_points();
        // Small arrays for low degrees (the copies of 25-point polygons would dominate), the
        // exact capacity for the sextics and degree 7 (the loops unroll).
        match pts.len() - 1 {
            _ if super::roots::COMPACT => flatten_in::<P, 25>(pts, tol, emit),
            0..=3 => flatten_in::<P, 4>(pts, tol, emit),
            4..=5 => flatten_in::<P, 8>(pts, tol, emit),
            6 => flatten_in::<P, 7>(pts, tol, emit),
            7 => flatten_in::<P, 8>(pts, tol, emit),
            _ => flatten_in::<P, 25>(pts, tol, emit),
        }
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
        let b = Bez::<_>::from_points(self.bezier_points());
        let m = margin::<P, 25>(&b, tol)?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn quarter_root_is_within_its_stated_error() {
        for e in -4000..4000 {
            let x = 2f64.powf(e as f64 * 0.2497);
            let r = inv_fourth_root(x) * x.powf(0.25);
            assert!((r - 1.0).abs() <= 2e-5, "x = {x:e}: {r}");
        }
    }

    /// `F(1)` from the Taylor coefficients against the same Gauss rule on the Bernstein form
    /// (the jet), for each capacity class and far scales.
    #[test]
    fn density_matches_the_integrand_of_the_jet() {
        fn direct<const N: usize>(b: &Bez<DVec2, N>) -> f64 {
            let jet = Jet::new(b);
            let k = (4 * b.degree()).clamp(8, 2 * MAX_POINTS);
            let r = 0.5 / 3f64.sqrt();
            let f = |t: f64| {
                let [_, d1, d2] = jet.at(t);
                (d1.cross_norm(d2) / d1.length()).sqrt()
            };
            (0..k)
                .map(|i| {
                    let a = i as f64 / k as f64;
                    0.5 / k as f64 * (f(a + (0.5 - r) / k as f64) + f(a + (0.5 + r) / k as f64))
                })
                .sum()
        }
        fn check<const N: usize>(pts: &[DVec2]) {
            for s in [1.0, 2f64.powi(-300), 2f64.powi(300)] {
                let scaled: Vec<DVec2> = pts.iter().map(|p| *p * s).collect();
                let b = Bez::<DVec2, N>::new(&scaled);
                let (got, want) = (Density::new(&b, 0.0).total(), direct(&b));
                assert!((got - want).abs() <= 1e-4 * want, "{got} vs {want}");
            }
        }
        let pts: Vec<DVec2> = (0..11)
            .map(|i| {
                let t = i as f64;
                DVec2::new(10.0 * t + 3.0 * (1.3 * t).sin(), 20.0 * (0.7 * t).cos())
            })
            .collect();
        check::<4>(&pts[..4]);
        check::<8>(&pts[..6]);
        check::<7>(&pts[..7]);
        check::<8>(&pts[..8]);
        check::<25>(&pts);
    }
}
