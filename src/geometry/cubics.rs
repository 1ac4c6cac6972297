//! Export as cubic Bézier pieces within a verified Hausdorff distance (what SVG, Canvas,
//! PDF and font tools take).
//!
//! **Degree ≤ 3** curves are exported exactly, as one piece (degree elevation).
//!
//! **Higher degrees.** A piece of the curve with Bézier polygon `W₀…Wₙ` gets the cubic
//! Hermite interpolant of its ends and end derivatives, `C₀ = W₀`, `C₁ = W₀ + (n/3)(W₁ − W₀)`,
//! `C₂ = Wₙ − (n/3)(Wₙ − Wₙ₋₁)`, `C₃ = Wₙ` (same `p′` at both ends, so consecutive pieces are
//! C¹ up to the ratio of their parameter widths: G1 wherever `p′ ≠ 0`). The cubic elevated to
//! degree `n`, `Eᵢ = Σⱼ C(3,j)C(n−3,i−j)/C(n,i)·Cⱼ`, and the piece share the parameter, so
//! `|p(t) − c(t)| = |Σ (Wᵢ − Eᵢ)Bᵢⁿ(t)| ≤ maxᵢ|Wᵢ − Eᵢ|` (convex hull) for every `t`: a bound
//! of the distance in both directions, hence of the Hausdorff distance. A piece whose bound
//! exceeds the tolerance is cut into `k` equal parts, `k` from the error's `h⁴` scaling
//! (`k = ⌈1.1·(e/tol)^¼⌉`, 2 to 8), each verified in turn. Rounding is handled as in
//! [`super::flatten`].

use super::bezier::Bez;
use super::flatten::margin;
use super::{GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::float::Float;
use crate::math::binomial;
use crate::Curve;

/// The deepest recursion: pieces of parameter width about `8⁻²⁰` (never reached: their
/// Hermite error is far below any admissible tolerance).
const MAX_DEPTH: u32 = 20;

/// The degree-elevation weights of a cubic to degree `n`: `C(3,j)C(n−3,i−j)/C(n,i)`.
struct Elevation {
    n: usize,
    w: [[f64; 4]; MAX_POINTS],
}

impl Elevation {
    fn new(n: usize) -> Self {
        let mut w = [[0.0; 4]; MAX_POINTS];
        for (i, row) in w.iter_mut().enumerate().take(n + 1) {
            for (j, x) in row.iter_mut().enumerate() {
                if j <= i && i - j <= n - 3 {
                    *x = (binomial(3, j) * binomial(n - 3, i - j)) as f64 / binomial(n, i) as f64;
                }
            }
        }
        Elevation { n, w }
    }

    /// `maxᵢ |Wᵢ − Eᵢ|` for the cubic `c`.
    fn distance<V: Vector>(&self, w: &Bez<V>, c: &[V; 4]) -> f64 {
        let mut m = 0.0f64;
        for (p, row) in w.points().iter().zip(&self.w[..=self.n]) {
            let e = c[0] * row[0] + c[1] * row[1] + c[2] * row[2] + c[3] * row[3];
            m = m.max((*p - e).length());
        }
        m
    }
}

/// The cubic Hermite interpolant of the piece `w` (module docs).
#[inline]
fn hermite<V: Vector>(w: &Bez<V>) -> [V; 4] {
    let p = w.points();
    let n = p.len() - 1;
    let k = n as f64 / 3.0;
    [
        p[0],
        p[0] + (p[1] - p[0]) * k,
        p[n] - (p[n] - p[n - 1]) * k,
        p[n],
    ]
}

/// A curve of degree ≤ 3 as a cubic (exact degree elevation).
fn elevated<V: Vector>(b: &Bez<V>) -> [V; 4] {
    let p = b.points();
    match p.len() - 1 {
        0 => [p[0]; 4],
        1 => [
            p[0],
            p[0].lerp_to(p[1], 1.0 / 3.0),
            p[0].lerp_to(p[1], 2.0 / 3.0),
            p[1],
        ],
        2 => [
            p[0],
            p[0].lerp_to(p[1], 2.0 / 3.0),
            p[2].lerp_to(p[1], 2.0 / 3.0),
            p[2],
        ],
        _ => [p[0], p[1], p[2], p[3]],
    }
}

fn pieces<V: Vector>(
    el: &Elevation,
    w: &Bez<V>,
    tol: f64,
    depth: u32,
    emit: &mut impl FnMut([V; 4]),
) {
    let c = hermite(w);
    let e = el.distance(w, &c);
    // A non-finite bound is an overflow (coordinates near the largest float): taken as is.
    if e <= tol || depth >= MAX_DEPTH || !e.is_finite() {
        emit(c);
        return;
    }
    let k = crate::float::clamp(
        Float::ceil(1.1 * Float::sqrt(Float::sqrt(e / tol))),
        2.0,
        8.0,
    ) as usize;
    let mut rem = *w;
    let mut left = *w;
    for i in 0..k - 1 {
        // Cut off 1/(k − i) of what remains: equal parts of the piece.
        rem.split_in_place(1.0 / (k - i) as f64, &mut left);
        pieces(el, &left, tol, depth + 1, emit);
    }
    pieces(el, &rem, tol, depth + 1, emit);
}

/// The cubic pieces of `b` within `tol_eff`, in order; the first starts exactly at `b(0)`,
/// the last ends exactly at `b(1)`, consecutive pieces share their end points exactly.
pub(crate) fn cubics_bez<V: Vector>(b: &Bez<V>, tol_eff: f64, emit: &mut impl FnMut([V; 4])) {
    if b.degree() <= 3 {
        emit(elevated(b));
    } else {
        pieces(&Elevation::new(b.degree()), b, tol_eff, 0, emit);
    }
}

impl<P: GeoPoint> Curve<P> {
    /// Exports the curve as cubic Bézier pieces `[c₀, c₁, c₂, c₃]` (in order, `c₃` of one
    /// piece = `c₀` of the next) whose union is within Hausdorff distance `tol` of the curve
    /// (in length units) — verified for every piece by a convex-hull bound of the parametric
    /// difference, rounding included ([module docs](crate::geometry::cubics)).
    ///
    /// Pieces are cubic Hermite interpolants (end points and scaled end derivatives of the
    /// curve), so the export is G1 (C¹ up to scale) wherever the curve is smooth. The first
    /// piece starts exactly at `p(0)`, the last ends exactly at `p(1)`. Curves of degree ≤ 3
    /// give one piece, the same curve (degree elevation, rounded once).
    ///
    /// `tol` as for [`flatten`](Self::flatten), else [`Error::Range`].
    ///
    /// ```
    /// use ballcurve::{Curve, Family, glam::DVec2};
    /// let pts = [(0., 0.), (10., 25.), (25., 30.), (40., -5.), (55., 10.), (70., 40.), (80., 0.)]
    ///     .map(|(x, y)| DVec2::new(x, y));
    /// let c = Curve::new(Family::Beta(0.5), &pts)?;
    /// let mut segs = Vec::new();
    /// c.to_cubics(1e-3, |s| segs.push(s))?;
    /// assert_eq!(segs[0][0], pts[0]);
    /// assert_eq!(segs.last().unwrap()[3], pts[6]);
    /// assert!(segs.windows(2).all(|w| w[0][3] == w[1][0]));
    /// // A cubic is one piece: itself.
    /// let q = Curve::bezier(&pts[..4])?;
    /// q.to_cubics(1e-9, |s| assert_eq!(s, [pts[0], pts[1], pts[2], pts[3]]))?;
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn to_cubics(&self, tol: f64, mut f: impl FnMut([P; 4])) -> Result<(), Error> {
        let b = Bez::<_>::from_points(self.bezier_points());
        let m = margin::<P, 25>(&b, tol)?;
        cubics_bez(&b, tol - m, &mut |c: [P::F64; 4]| f(c.map(P::from_f64v)));
        Ok(())
    }
}
