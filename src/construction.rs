//! The paper's geometric drawing method (§2.5, §3.5, Figures 3 and 6), splitting, and the
//! geometric meaning of the shape parameters (§2.3, §3.3, Figures 1 and 4).
//!
//! Drawing method: convert the control points to the equivalent Bézier polygon `V`
//! ([`crate::convert`]), then run de Casteljau at `t`: level 0 is `V`, level `k` has
//! `n + 1 − k` points `V^k_i = (1 − t) V^(k−1)_i + t V^(k−1)_(i+1)`, and the single point of
//! level `n` is the curve point. [`Construction`] holds the whole triangle.

use crate::error::Error;
use crate::point::{Point, Scalar};

/// The de Casteljau triangle of a degree-`n` Bézier polygon at one `t`, level by level,
/// in a fixed-capacity buffer (`CAP ≥ (n+1)(n+2)/2`; 28 for the sextic, 325 for degree 24).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Construction<P, const CAP: usize> {
    degree: usize,
    t: f64,
    points: [P; CAP],
}

/// Index of level `k`'s first point in the flat buffer.
#[inline]
const fn level_start(n: usize, k: usize) -> usize {
    // Σ_{l<k} (n + 1 − l) = k(n + 1) − k(k − 1)/2
    k * (n + 1) - k * (k.saturating_sub(1)) / 2
}

/// The largest `k` with `k(k + 1)/2 ≤ cap`: the longest polygon whose triangle fits `cap`.
const fn max_len(cap: usize) -> usize {
    let mut k = 0;
    while (k + 1) * (k + 2) / 2 <= cap {
        k += 1;
    }
    k
}

impl<P: Point, const CAP: usize> Construction<P, CAP> {
    /// Builds the triangle of `bezier` (degree `bezier.len() − 1`) at `t`.
    ///
    /// Errors ([`Error::Length`], naming the longest polygon that fits) when the triangle
    /// does not fit `CAP` or `bezier` is empty.
    ///
    /// ```
    /// use ballcurve::Construction;
    /// let c = Construction::<f64, 10>::new(&[0.0, 1.0, 1.0, 0.0], 0.5)?;
    /// assert_eq!(c.level(1), &[0.5, 1.0, 0.5]);
    /// assert_eq!(c.point(), 0.75);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn new(bezier: &[P], t: P::Scalar) -> Result<Self, Error> {
        let k = bezier.len();
        let need = k * (k + 1) / 2;
        if k == 0 || need > CAP {
            return Err(Error::Length {
                name: "bezier",
                // The longest polygon whose triangle fits (at least 1 point is needed).
                expected: if k == 0 { 1 } else { max_len(CAP) },
                actual: k,
            });
        }
        Ok(Self::new_unchecked(bezier, t))
    }

    pub(crate) fn new_unchecked(bezier: &[P], t: P::Scalar) -> Self {
        let n = bezier.len() - 1;
        let mut points = [P::ORIGIN; CAP];
        points[..=n].copy_from_slice(bezier);
        for k in 1..=n {
            let prev = level_start(n, k - 1);
            let cur = level_start(n, k);
            for i in 0..=n - k {
                points[cur + i] = points[prev + i].lerp_to(points[prev + i + 1], t);
            }
        }
        Construction {
            degree: n,
            t: t.to_f64(),
            points,
        }
    }

    /// The degree `n` (there are `n + 1` levels).
    #[inline]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The parameter the triangle was built at.
    #[inline]
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Level `k` (`0 ≤ k ≤ n`): `n + 1 − k` points; level 0 is the Bézier polygon.
    /// An out-of-range `k` gives an empty slice.
    #[inline]
    pub fn level(&self, k: usize) -> &[P] {
        if k > self.degree {
            return &[];
        }
        let s = level_start(self.degree, k);
        &self.points[s..s + self.degree + 1 - k]
    }

    /// All `(n+1)(n+2)/2` points, level by level.
    #[inline]
    pub fn points(&self) -> &[P] {
        let k = self.degree + 1;
        &self.points[..k * (k + 1) / 2]
    }

    /// The curve point (the last level).
    #[inline]
    pub fn point(&self) -> P {
        self.level(self.degree)[0]
    }

    /// Bézier polygon of the part `[0, t]`: the first point of every level.
    pub fn left(&self, out: &mut [P]) {
        for (k, o) in out.iter_mut().enumerate().take(self.degree + 1) {
            *o = self.level(k)[0];
        }
    }

    /// Bézier polygon of the part `[t, 1]`: the last point of every level, from level `n`
    /// back to level 0.
    pub fn right(&self, out: &mut [P]) {
        let n = self.degree;
        for (i, o) in out.iter_mut().enumerate().take(n + 1) {
            let lv = self.level(n - i);
            *o = lv[lv.len() - 1];
        }
    }
}

/// The geometric meaning of α (paper §2.3, eq. 7–8, Figure 1) for a sextic α-B polygon `P`:
/// the points of the equivalent Bézier polygon written as constructions on `P`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaGeometry<P> {
    /// `V1 = P0 + (1+α)/3 · (P1 − P0)`: divides `P0P1` in the ratio `(1+α) : (2−α)`.
    pub v1: P,
    /// `V5 = P6 + (1+α)/3 · (P5 − P6)`: divides `P5P6` in the ratio `(2−α) : (1+α)`.
    pub v5: P,
    /// `Q1' = (P0 + P6)/2`.
    pub q1: P,
    /// `Q2' = (P1 + P5)/2`.
    pub q2: P,
    /// `V3 = P3 + (2−2α)/5 · (Q1' − P3) + (1−α)/5 · (Q2' − P3)` (eq. 8): the far corner of
    /// the parallelogram on `P3` with those two edges.
    pub v3: P,
    /// The ratio `(1+α, 2−α)` in which `V1` divides `P0P1`.
    pub ratio: (f64, f64),
}

/// The constructions of [`AlphaGeometry`] for control points `p` and parameter `alpha`.
///
/// ```
/// use ballcurve::construction::alpha_geometry;
/// let p = [0.0_f64, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0];
/// let g = alpha_geometry(&p, 0.5);
/// assert_eq!(g.v1, 1.5);                 // (1 + α)/3 · 3
/// assert_eq!(g.ratio, (1.5, 1.5));
/// ```
pub fn alpha_geometry<P: Point>(p: &[P; 7], alpha: f64) -> AlphaGeometry<P> {
    let f = |x: f64| P::Scalar::from_f64(x);
    let half = P::Scalar::HALF;
    let q1 = (p[0] + p[6]) * half;
    let q2 = (p[1] + p[5]) * half;
    AlphaGeometry {
        v1: p[0].lerp_to(p[1], f((1.0 + alpha) / 3.0)),
        v5: p[6].lerp_to(p[5], f((1.0 + alpha) / 3.0)),
        q1,
        q2,
        v3: p[3]
            + (q1 - p[3]) * f((2.0 - 2.0 * alpha) / 5.0)
            + (q2 - p[3]) * f((1.0 - alpha) / 5.0),
        ratio: (1.0 + alpha, 2.0 - alpha),
    }
}

/// The geometric meaning of β (paper §3.3, eq. 15–17, Figure 4) for a sextic β-B polygon `Q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BetaGeometry<P> {
    /// `V1 = Q0 + (2+β)/3 · (Q1 − Q0)`: divides `Q0Q1` in the ratio `(2+β) : (1−β)`.
    pub v1: P,
    /// `V5 = Q6 + (2+β)/3 · (Q5 − Q6)`: divides `Q5Q6` in the ratio `(1−β) : (2+β)`
    /// (the paper misprints this edge as `Q3Q4`, SPEC errata 3).
    pub v5: P,
    /// `V2 = Q1 + (1−β)/15 · (Q0 − Q1) + (10+5β)/15 · (Q2 − Q1)` (eq. 16).
    pub v2: P,
    /// `V4 = Q5 + (10+5β)/15 · (Q4 − Q5) + (1−β)/15 · (Q6 − Q5)` (eq. 17).
    pub v4: P,
    /// The ratio `(2+β, 1−β)` in which `V1` divides `Q0Q1`.
    pub ratio: (f64, f64),
}

/// The constructions of [`BetaGeometry`] for control points `q` and parameter `beta`.
///
/// ```
/// use ballcurve::construction::beta_geometry;
/// let q = [0.0_f64, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0];
/// let g = beta_geometry(&q, 1.0);
/// assert_eq!(g.v1, 3.0);                 // β = 1: V1 = Q1 (Bézier)
/// ```
pub fn beta_geometry<P: Point>(q: &[P; 7], beta: f64) -> BetaGeometry<P> {
    let f = |x: f64| P::Scalar::from_f64(x);
    BetaGeometry {
        v1: q[0].lerp_to(q[1], f((2.0 + beta) / 3.0)),
        v5: q[6].lerp_to(q[5], f((2.0 + beta) / 3.0)),
        v2: q[1]
            + (q[0] - q[1]) * f((1.0 - beta) / 15.0)
            + (q[2] - q[1]) * f((10.0 + 5.0 * beta) / 15.0),
        v4: q[5]
            + (q[4] - q[5]) * f((10.0 + 5.0 * beta) / 15.0)
            + (q[6] - q[5]) * f((1.0 - beta) / 15.0),
        ratio: (2.0 + beta, 1.0 - beta),
    }
}
