//! Intersections of planar curves: with a line (roots of the signed distance), with another
//! curve and with itself (subdivision of x/y-monotone pieces with a Newton finish).

use glam::DVec2;

use super::bbox::coord_extrema;
use super::bezier::Bez;
use super::nearest::nearest_bez;
use super::roots::{for_each_root, Bernstein, COMPACT, MAX_COEFFS, U};
use super::{check_point, check_tol, FixedVec, Planar, Tiered};
use crate::curve::Curve;
use crate::error::Error;
use crate::float::Float;

/// Capacity of [`Curve::intersect_line`]: a degree-`n` curve meets a line at most `n ≤ 24`
/// times (or lies on it).
pub const LINE_CAPACITY: usize = 24;

/// Capacity of [`Curve::intersect`]: two curves of degrees `n, m ≤ 24` meet at most `n·m ≤ 576`
/// times (Bézout) unless they overlap.
pub const INTERSECTION_CAPACITY: usize = 576;

/// Capacity of the small list [`Curve::intersect`] tries first ([`Tiered`]).
pub const INTERSECTION_SMALL_CAPACITY: usize = 16;

/// Capacity of [`Curve::self_intersections`]: a degree-`n` curve has at most
/// `(n − 1)(n − 2)/2 ≤ 253` double points.
pub const SELF_INTERSECTION_CAPACITY: usize = 256;

/// Pairs of pieces are subdivided until both control boxes are below
/// `max(tol/2, 2⁻²⁰·size)` (then a Newton finish), at most this deep.
const MAX_DEPTH: u32 = 160;
/// Relative leaf size (of the larger curve's box diagonal).
const LEAF_LEVEL: f64 = 1.0 / (1u64 << 20) as f64;
/// How far (in parameter) outside a pair's box a Newton hit still counts as the pair's own:
/// a crossing on the boundary of two boxes, found from either side.
const BOX_SLACK: f64 = 1e-12;
/// A pair of pieces with more leaves than this shares a piece of positive length (overlap).
const LEAF_BUDGET: usize = 2048;
/// A tolerance below `256·(n + m + 2)·u·max|coordinate|` is raised to it (the rounding of
/// evaluating the curves: no smaller gap can be told from zero).
const ROUNDING_FLOOR: f64 = 256.0;
/// At most this many pairs are visited per call (all pieces together): a bound on the work
/// for pathological inputs (ordinary pairs of cubics visit a few dozen).
const VISIT_BUDGET: usize = 1 << 18;
/// Parameter window within which two solutions may be one (see [`Search::same`]).
const SAME_WINDOW: f64 = 1.0 / (1u64 << 16) as f64;

// ------------------------------------------------------------------------------------------
// Line
// ------------------------------------------------------------------------------------------

/// The signed distance to the line through `a` with direction `d`, times `|d|`:
/// `d × (Vᵢ − a)` as a Bernstein polynomial of the curve's degree. Rounding: the differences,
/// the direction, the two products and their difference, at most `5u·(|dₓ||wᵧ| + |dᵧ||wₓ|)`.
/// (On the curve's cached polygon itself: no copy of it is made.)
fn line_distance<P: Planar, const N: usize>(v: &[P], a: DVec2, d: DVec2) -> Bernstein<N> {
    Bernstein::from_fn(v.len().saturating_sub(1), |i| {
        let w = v[i].to_f64v() - a;
        let c = d.x * w.y - d.y * w.x;
        (
            c,
            5.05 * U * (d.x.abs() * w.y.abs() + d.y.abs() * w.x.abs()),
        )
    })
}

// ------------------------------------------------------------------------------------------
// Curve–curve
// ------------------------------------------------------------------------------------------

/// A solution `(t, u, |p(t) − r(u)|)`.
type Hit = (f64, f64, f64);

/// The split parameters of `b` into x- and y-monotone pieces: `0`, the extrema, `1`.
/// The order of solution pairs: by `t`, then `u`.
fn by_t_then_u(x: &(f64, f64), y: &(f64, f64)) -> bool {
    x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)).is_lt()
}

fn monotone_cuts<const N: usize>(b: &Bez<DVec2, N>) -> FixedVec<f64, 50> {
    let mut cuts: FixedVec<f64, 50> = FixedVec::new();
    cuts.push(0.0);
    for k in 0..2 {
        coord_extrema(b, k, (true, true), |t| {
            cuts.push(t);
        });
    }
    cuts.push(1.0);
    cuts.sort_by(|x, y| x.total_cmp(y).is_lt());
    let mut last = f64::NEG_INFINITY;
    cuts.retain(|&t| {
        let keep = t - last > 1e-12 || t == 1.0 && last < 1.0;
        if keep {
            last = t;
        }
        keep
    });
    if cuts.len() >= 2 {
        let n = cuts.len();
        cuts.as_mut_slice()[n - 1] = 1.0;
    }
    cuts
}

/// At most one intersection of the two pieces: every hodograph difference of one crosses every
/// one of the other with the same strict sign. Then `p′ × r′` never vanishes, no chord of one
/// is parallel to a chord of the other, and two intersection points would give a common chord.
fn at_most_one<const N: usize>(pa: &Bez<DVec2, N>, pb: &Bez<DVec2, N>) -> bool {
    let (va, vb) = (pa.points(), pb.points());
    let mut sign = 0.0;
    for wa in va.windows(2) {
        let da = wa[1] - wa[0];
        for wb in vb.windows(2) {
            let db = wb[1] - wb[0];
            let c = da.x * db.y - da.y * db.x;
            let bound = 4.0 * U * (da.x.abs() * db.y.abs() + da.y.abs() * db.x.abs());
            if c.abs() <= bound || c.is_nan() {
                return false;
            }
            let s = c.signum();
            if sign == 0.0 {
                sign = s;
            } else if s != sign {
                return false;
            }
        }
    }
    sign != 0.0
}

/// `pb` lies strictly outside the fat line of `pa` (the band around the chord of `pa` that holds
/// its control polygon, hence the piece: convex hull) by more than `margin`: no intersection.
fn fat_line_separates<const N: usize>(pa: &Bez<DVec2, N>, pb: &Bez<DVec2, N>, margin: f64) -> bool {
    let (p0, d) = (pa.start(), pa.end() - pa.start());
    let len = d.length();
    if len.is_nan() || len <= 0.0 {
        return false;
    }
    let nrm = DVec2::new(-d.y, d.x) / len;
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for &p in pa.points() {
        let x = nrm.dot(p - p0);
        lo = lo.min(x);
        hi = hi.max(x);
    }
    let (mut blo, mut bhi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &p in pb.points() {
        let x = nrm.dot(p - p0);
        blo = blo.min(x);
        bhi = bhi.max(x);
    }
    blo > hi + margin || bhi < lo - margin
}

/// The end points of a piece.
type Ends = (DVec2, DVec2);

/// `b(t)` at each cut `t` (once per curve, not once per pair of pieces).
fn points_at<const N: usize>(b: &Bez<DVec2, N>, cuts: &[f64]) -> FixedVec<DVec2, 50> {
    let mut out = FixedVec::new();
    for &t in cuts {
        out.push(b.eval(t));
    }
    out
}

/// The search over pairs of pieces of `a` and `b` (equal for self-intersections).
struct Search<'a, 'o, const N: usize, const C: usize> {
    a: &'a Bez<DVec2, N>,
    b: &'a Bez<DVec2, N>,
    ha: Bez<DVec2, N>,
    hb: Bez<DVec2, N>,
    tol: f64,
    /// Rounding margin of the box test.
    margin: f64,
    /// Box size at which a pair is a leaf.
    leaf: f64,
    leaves: usize,
    visits: usize,
    overlap: bool,
    /// Set when a solution did not fit in `out`.
    full: bool,
    /// The solutions `(t, u)` (their gaps are recomputed when needed: no second array), in
    /// the caller's list (a 9 KiB array: built once, not moved).
    out: &'o mut FixedVec<(f64, f64), C>,
}

impl<'a, 'o, const N: usize, const C: usize> Search<'a, 'o, N, C> {
    fn new(
        a: &'a Bez<DVec2, N>,
        b: &'a Bez<DVec2, N>,
        tol: f64,
        out: &'o mut FixedVec<(f64, f64), C>,
    ) -> Self {
        let scale = a.max_abs().max(b.max_abs());
        let diag = |c: &Bez<DVec2, N>| {
            let (lo, hi) = c.control_box();
            (hi - lo).length()
        };
        let size = diag(a).max(diag(b));
        let deg = (a.degree() + b.degree() + 2) as f64;
        // No gap below the rounding of the coordinates can be measured: the floor.
        let tol = tol.max(ROUNDING_FLOOR * deg * U * scale);
        Search {
            a,
            b,
            ha: a.hodograph(),
            hb: b.hodograph(),
            tol,
            margin: 4.0 * deg * MAX_DEPTH as f64 * U * scale,
            leaf: (0.5 * tol).max(LEAF_LEVEL * size),
            leaves: 0,
            visits: 0,
            overlap: false,
            full: false,
            out,
        }
    }

    /// `|p(t) − r(u)|`.
    fn gap(&self, t: f64, u: f64) -> f64 {
        (self.a.eval(t) - self.b.eval(u)).length()
    }

    /// Newton's method on `p(t) − r(u) = 0` from `(t, u)`, kept inside the rectangle `ta × tb`
    /// widened by a quarter on each side: the iterate of smallest gap, if that is `≤ tol`.
    fn newton(&self, mut t: f64, mut u: f64, ta: (f64, f64), tb: (f64, f64)) -> Option<Hit> {
        let (wa, wb) = (0.25 * (ta.1 - ta.0), 0.25 * (tb.1 - tb.0));
        let (t_lo, t_hi) = ((ta.0 - wa).max(0.0), (ta.1 + wa).min(1.0));
        let (u_lo, u_hi) = ((tb.0 - wb).max(0.0), (tb.1 + wb).min(1.0));
        let mut best: Option<Hit> = None;
        let mut last = false;
        for iter in 0..48 {
            let f = self.a.eval(t) - self.b.eval(u);
            let g = f.length();
            if best.is_none_or(|b| g < b.2) {
                best = Some((t, u, g));
            }
            if g == 0.0 || last {
                break;
            }
            let (pa, rb) = (self.ha.eval(t), self.hb.eval(u));
            // [p′  −r′] (dt, du) = −f, by Cramer's rule; with (nearly) parallel or vanishing
            // tangents, a projection step onto one curve instead (alternating, towards the
            // faster one first): a zero-length curve, a cusp, a tangency.
            let det = rb.x * pa.y - pa.x * rb.y;
            let (na, nb) = (pa.dot(pa), rb.dot(rb));
            let (dt, du) = if det.abs() > 1e-10 * Float::sqrt(na * nb) && det.is_finite() {
                (
                    (f.x * rb.y - rb.x * f.y) / det,
                    (pa.y * f.x - pa.x * f.y) / det,
                )
            } else if nb > 0.0 && (iter % 2 == 0 || na == 0.0) {
                (0.0, f.dot(rb) / nb)
            } else if na > 0.0 {
                (-f.dot(pa) / na, 0.0)
            } else {
                break;
            };
            t += dt;
            u += du;
            if !(t >= t_lo && t <= t_hi && u >= u_lo && u <= u_hi) {
                break;
            }
            last = dt.abs() <= 4.0 * f64::EPSILON && du.abs() <= 4.0 * f64::EPSILON;
        }
        best.filter(|b| b.2 <= self.tol)
    }

    /// Two solutions are one when their parameters are within [`SAME_WINDOW`] and the gap
    /// stays `≤ tol` along the straight parameter segment between them (seven samples): e.g.
    /// the points a tangency's leaves converge to.
    fn same(&self, x: &Hit, y: &Hit) -> bool {
        if (x.0 - y.0).abs() > SAME_WINDOW || (x.1 - y.1).abs() > SAME_WINDOW {
            return false;
        }
        (1..8).all(|k| {
            let s = k as f64 / 8.0;
            self.gap(x.0 + s * (y.0 - x.0), x.1 + s * (y.1 - x.1)) <= self.tol
        })
    }

    fn push(&mut self, x: Hit) {
        let dup = self
            .out
            .iter()
            .position(|y| self.same(&x, &(y.0, y.1, 0.0)));
        match dup {
            Some(i) => {
                let y = self.out[i];
                if x.2 < self.gap(y.0, y.1) {
                    self.out.as_mut_slice()[i] = (x.0, x.1);
                }
            }
            None => {
                if !self.out.push((x.0, x.1)) {
                    self.full = true;
                }
            }
        }
    }

    /// Subdivision of the pair `pa` (parameters `ta` of `a`) × `pb` (`tb` of `b`).
    fn visit(
        &mut self,
        pa: &Bez<DVec2, N>,
        ta: (f64, f64),
        pb: &Bez<DVec2, N>,
        tb: (f64, f64),
        depth: u32,
    ) {
        self.visits += 1;
        if self.overlap || self.visits > VISIT_BUDGET {
            return;
        }
        let ((alo, ahi), (blo, bhi)) = (pa.control_box(), pb.control_box());
        let m = self.margin;
        if alo.x > bhi.x + m || blo.x > ahi.x + m || alo.y > bhi.y + m || blo.y > ahi.y + m {
            return;
        }
        if fat_line_separates(pa, pb, m) || fat_line_separates(pb, pa, m) {
            return;
        }
        let (sa, sb) = ((ahi - alo).length(), (bhi - blo).length());
        let mid = |r: (f64, f64)| 0.5 * (r.0 + r.1);
        let small = sa.max(sb) <= self.leaf || depth >= MAX_DEPTH;
        if at_most_one(pa, pb) {
            if let Some(x) = self.newton(mid(ta), mid(tb), ta, tb) {
                self.push(x);
                // Newton may leave the pair's box (by up to a quarter of its width) and
                // converge to a crossing of a neighbouring pair: only a hit inside the box is
                // this pair's one crossing; otherwise the pair is still searched.
                let inside = |v: f64, r: (f64, f64)| v >= r.0 - BOX_SLACK && v <= r.1 + BOX_SLACK;
                if inside(x.0, ta) && inside(x.1, tb) {
                    return;
                }
            }
            if small {
                return;
            }
        } else if small {
            self.leaves += 1;
            if self.leaves > LEAF_BUDGET {
                self.overlap = true;
                return;
            }
            if let Some(x) = self.newton(mid(ta), mid(tb), ta, tb) {
                self.push(x);
            }
            return;
        }
        if sa >= sb {
            let (l, r) = pa.split(0.5);
            let tm = mid(ta);
            self.visit(&l, (ta.0, tm), pb, tb, depth + 1);
            self.visit(&r, (tm, ta.1), pb, tb, depth + 1);
        } else {
            let (l, r) = pb.split(0.5);
            let um = mid(tb);
            self.visit(pa, ta, &l, (tb.0, um), depth + 1);
            self.visit(pa, ta, &r, (um, tb.1), depth + 1);
        }
    }

    /// The overlap of the pieces `ta` of `a` and `tb` of `b`, which share a piece of positive
    /// length: its end points are end points of the pieces lying on the other piece (within
    /// `tol`); those are the solutions reported.
    fn overlap_ends(&mut self, ta: (f64, f64), tb: (f64, f64)) {
        let pa: Bez<DVec2> = self.a.subsegment(ta.0, ta.1).resized();
        let pb: Bez<DVec2> = self.b.subsegment(tb.0, tb.1).resized();
        for (s, t) in [(0.0, ta.0), (1.0, ta.1)] {
            let (v, d) = nearest_bez(&pb, pa.eval(s), 0.25 * self.tol);
            if d <= self.tol {
                self.push((t, tb.0 + v * (tb.1 - tb.0), d));
            }
        }
        for (s, u) in [(0.0, tb.0), (1.0, tb.1)] {
            let (v, d) = nearest_bez(&pa, pb.eval(s), 0.25 * self.tol);
            if d <= self.tol {
                self.push((ta.0 + v * (ta.1 - ta.0), u, d));
            }
        }
    }

    /// One pair of pieces: subdivision, or its overlap's end points; `(a0, a1)`, `(b0, b1)`
    /// are the pieces' end points.
    fn pieces(&mut self, ta: (f64, f64), tb: (f64, f64), (a0, a1): Ends, (b0, b1): Ends) {
        // A monotone piece's box is spanned by its end points: a cheap first test.
        let m = self.margin;
        let (alo, ahi, blo, bhi) = (a0.min(a1), a0.max(a1), b0.min(b1), b0.max(b1));
        if alo.x > bhi.x + m || blo.x > ahi.x + m || alo.y > bhi.y + m || blo.y > ahi.y + m {
            return;
        }
        let (pa, pb) = (self.a.subsegment(ta.0, ta.1), self.b.subsegment(tb.0, tb.1));
        let before = self.out.len();
        self.leaves = 0;
        self.overlap = false;
        self.visit(&pa, ta, &pb, tb, 0);
        if self.overlap {
            self.out.truncate(before);
            self.overlap_ends(ta, tb);
        }
    }

    /// The solutions, sorted by `t`, then `u`.
    fn sort(self) {
        self.out.sort_by(by_t_then_u);
    }
}

/// [`intersect_bez`] into the small list (not generic, so that it is compiled once, in this
/// crate, with this crate's settings: the `.wasm` builds the core at `opt-level = "z"`).
#[cfg(not(feature = "compact"))]
fn intersect_small(
    a: &Bez<DVec2>,
    b: &Bez<DVec2>,
    tol: f64,
    out: &mut FixedVec<(f64, f64), INTERSECTION_SMALL_CAPACITY>,
) -> bool {
    intersect_bez(a, b, tol, out)
}

/// [`intersect_bez`] into the list of the bound (not generic: see [`intersect_small`]).
fn intersect_large(
    a: &Bez<DVec2>,
    b: &Bez<DVec2>,
    tol: f64,
    out: &mut FixedVec<(f64, f64), INTERSECTION_CAPACITY>,
) -> bool {
    intersect_bez(a, b, tol, out)
}

/// Every intersection of `a` and `b` ([`Curve::intersect`]) into `out`; `false` when they did
/// not all fit (then `out` is incomplete).
fn intersect_bez<const C: usize>(
    a: &Bez<DVec2>,
    b: &Bez<DVec2>,
    tol: f64,
    out: &mut FixedVec<(f64, f64), C>,
) -> bool {
    // Small polygons for low degrees.
    match a.degree().max(b.degree()) {
        _ if COMPACT => intersect_in(a, b, tol, out),
        0..=3 => intersect_in::<4, C>(&a.resized(), &b.resized(), tol, out),
        4..=7 => intersect_in::<8, C>(&a.resized(), &b.resized(), tol, out),
        _ => intersect_in(a, b, tol, out),
    }
}

fn intersect_in<const N: usize, const C: usize>(
    a: &Bez<DVec2, N>,
    b: &Bez<DVec2, N>,
    tol: f64,
    out: &mut FixedVec<(f64, f64), C>,
) -> bool {
    let (ca, cb) = (monotone_cuts(a), monotone_cuts(b));
    let (pa, pb) = (points_at(a, &ca), points_at(b, &cb));
    let mut s = Search::new(a, b, tol, out);
    for (i, wa) in ca.windows(2).enumerate() {
        for (j, wb) in cb.windows(2).enumerate() {
            let ends = ((pa[i], pa[i + 1]), (pb[j], pb[j + 1]));
            s.pieces((wa[0], wa[1]), (wb[0], wb[1]), ends.0, ends.1);
        }
    }
    let complete = !s.full;
    s.sort();
    complete
}

/// Every self-intersection of `a` ([`Curve::self_intersections`]).
pub(crate) fn self_intersections_bez(
    a: &Bez<DVec2>,
    tol: f64,
) -> FixedVec<(f64, f64), SELF_INTERSECTION_CAPACITY> {
    if !COMPACT && a.degree() <= 7 {
        self_intersections_in::<8>(&a.resized(), tol)
    } else {
        self_intersections_in(a, tol)
    }
}

fn self_intersections_in<const N: usize>(
    a: &Bez<DVec2, N>,
    tol: f64,
) -> FixedVec<(f64, f64), SELF_INTERSECTION_CAPACITY> {
    let cuts = monotone_cuts(a);
    let at = points_at(a, &cuts);
    let mut all: FixedVec<(f64, f64), INTERSECTION_CAPACITY> = FixedVec::new();
    let mut s = Search::new(a, a, tol, &mut all);
    let k = cuts.len().saturating_sub(1);
    for i in 0..k {
        for j in i + 1..k {
            let ends = ((at[i], at[i + 1]), (at[j], at[j + 1]));
            s.pieces(
                (cuts[i], cuts[i + 1]),
                (cuts[j], cuts[j + 1]),
                ends.0,
                ends.1,
            );
        }
    }
    // Drop the trivial solutions t ≈ u (the joints of adjacent pieces, cusps, loops within
    // tol): those whose arc between t and u stays within tol of p(t).
    let tol2 = tol;
    let trivial = |x: &Hit| {
        let (t, u) = (x.0.min(x.1), x.0.max(x.1));
        let p = a.eval(t);
        (u - t) <= SAME_WINDOW
            && (1..=8).all(|k| (a.eval(t + (u - t) * k as f64 / 8.0) - p).length() <= 2.0 * tol2)
    };
    s.sort();
    let mut out = FixedVec::new();
    for (t, u) in all.iter() {
        let (t, u) = (t.min(*u), t.max(*u));
        if !trivial(&(t, u, 0.0)) {
            out.push((t, u));
        }
    }
    out.sort_by(by_t_then_u);
    out
}

impl<P: Planar> Curve<P> {
    /// Every parameter `t ∈ [0, 1]` where the curve meets the infinite line through `a` and
    /// `b`, ascending.
    ///
    /// The roots of the signed distance `(b − a) × (p(t) − a)`, a polynomial of the curve's
    /// degree `n` in Bernstein form (over the Bézier polygon `V = P·M`), from the shared root
    /// isolation: transversal crossings are refined to a few ulps; a tangential touching (a
    /// double root) is listed once. A curve lying on the line (within the rounding bound of
    /// the polynomial's coefficients) returns `[0, 1]`, the ends of the overlap.
    ///
    /// Errors: [`Error::NonFinite`] for a non-finite `a` or `b`; [`Error::Range`] (named
    /// `b - a`) for `a == b`, which define no line.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // y = 4t(1 − t) meets y = ¾ at t = ¼ and ¾, and touches y = 1 at t = ½.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// let ts = c.intersect_line(DVec2::new(0.0, 0.75), DVec2::new(1.0, 0.75))?;
    /// assert_eq!(ts.len(), 2);
    /// assert!((ts[0] - 0.25).abs() < 1e-15 && (ts[1] - 0.75).abs() < 1e-15);
    /// let touch = c.intersect_line(DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0))?;
    /// assert_eq!(touch.len(), 1);
    /// assert!((touch[0] - 0.5).abs() < 1e-12);
    /// assert!(c.intersect_line(DVec2::ONE, DVec2::ONE).is_err());
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn intersect_line(&self, a: P, b: P) -> Result<FixedVec<f64, LINE_CAPACITY>, Error> {
        let a = check_point("a", a.to_f64v())?;
        let b = check_point("b", b.to_f64v())?;
        // Half the direction: the same line, and no overflow for finite a, b.
        let d = 0.5 * b - 0.5 * a;
        if d == DVec2::ZERO {
            return Err(Error::Range {
                name: "b - a",
                value: 0.0,
                allowed: "a nonzero vector (a and b must be distinct points)",
            });
        }
        let v = self.bezier_points();
        let mut out = FixedVec::new();
        let mut push = |t| {
            out.push(t);
        };
        let found = if !COMPACT && v.len() <= 8 {
            for_each_root(&line_distance::<P, 8>(v, a, d), &mut push)
        } else if !COMPACT {
            for_each_root(&line_distance::<P, 25>(v, a, d), &mut push)
        } else {
            for_each_root(&line_distance::<P, MAX_COEFFS>(v, a, d), &mut push)
        };
        if !found {
            out.push(0.0);
            out.push(1.0);
        }
        Ok(out)
    }

    /// Every intersection `(t, u)`, `p(t) = r(u)`, of this curve `p` with `other` `r` (any
    /// families and degrees), sorted by `t`, then `u`.
    ///
    /// **Method**: each curve is cut at its extrema ([`extrema`](Self::extrema)) into x- and
    /// y-monotone pieces; each pair of pieces whose control boxes meet and neither of which
    /// lies outside the other's fat line (the band around its chord holding its control
    /// polygon) is subdivided (the larger piece halved, de Casteljau) until the pair provably has at most one intersection
    /// (every pair of hodograph edges crosses with one strict sign) and Newton's method on
    /// `p(t) − r(u) = 0` converges inside it, or until both boxes are below
    /// `max(tol/2, 2⁻²⁰·size)` (a tangential or clustered leaf: Newton from its middle).
    ///
    /// **Guarantees** (`tol` a distance in the units of the points, finite and `> 0`): every
    /// returned pair satisfies `|p(t) − r(u)| ≤ tol`, measured. A `tol` below the rounding
    /// floor `256·(n + m + 2)·2⁻⁵³·max|coordinate|` (`≈ 2e−11` for cubics with coordinates
    /// ≤ 100) is raised to that floor, since no smaller gap can be told from zero. Pruning uses only the convex
    /// hull property (with a rounding margin), so every transversal intersection is found, to
    /// Newton's accuracy (ulps); solutions within `2⁻¹⁶` in both parameters with a gap `≤ tol`
    /// all along between them are one (a tangency's cluster comes out once, at the best point).
    /// A tangency where the curves come within `tol` but do not meet is reported as a touching.
    ///
    /// **Overlap**: two curves sharing a piece of positive length (e.g. one is a sub-curve of
    /// the other) have infinitely many intersections; for each pair of monotone pieces that
    /// overlap, the result holds the end points of the overlap — the pairs `(t, u)` where an
    /// end point of one piece lies on the other within `tol` — instead of the points between.
    ///
    /// **Work bound**: at most `2¹⁸` pairs of sub-pieces are examined per call; only
    /// pathological inputs (e.g. degree-24 curves wound into each other at extreme
    /// coordinates) reach it, and then the intersections found so far are returned.
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0`.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// let p = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// // The mirror image y = 1 − 4t(1 − t) crosses it where 4t(1 − t) = ½.
    /// let r = Curve::bezier(&[DVec2::new(0.0, 1.0), DVec2::new(0.5, -1.0), DVec2::new(1.0, 1.0)])?;
    /// let tu = r.intersect(&p, 1e-12)?;
    /// assert_eq!(tu.len(), 2);
    /// let t0 = 0.5 - 0.5_f64.sqrt() / 2.0;
    /// assert!((tu[0].0 - t0).abs() < 1e-12 && (tu[0].1 - t0).abs() < 1e-12);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn intersect<Q: Planar>(
        &self,
        other: &Curve<Q>,
        tol: f64,
    ) -> Result<Tiered<(f64, f64), INTERSECTION_SMALL_CAPACITY, INTERSECTION_CAPACITY>, Error> {
        let tol = check_tol("tol", tol)?;
        let a = Bez::from_points(self.bezier_points());
        let b = Bez::from_points(other.bezier_points());
        // The small list first (natively; the compact build keeps one search), the whole
        // bound when it overflows.
        #[cfg(not(feature = "compact"))]
        {
            let mut small = FixedVec::new();
            if intersect_small(&a, &b, tol, &mut small) {
                return Ok(Tiered::Small(small));
            }
        }
        let mut out = FixedVec::new();
        intersect_large(&a, &b, tol, &mut out);
        Ok(Tiered::Large(out))
    }

    /// Every self-intersection: the pairs `t < u` with `p(t) = p(u)`, sorted.
    ///
    /// The curve is cut into x- and y-monotone pieces (which cannot cross themselves) and
    /// every pair of distinct pieces is intersected as in [`intersect`](Self::intersect), with
    /// the same guarantees (`|p(t) − p(u)| ≤ tol`). The trivial solutions `t ≈ u` are dropped:
    /// those whose arc from `t` to `u` stays within `2·tol` of `p(t)` — the joints of the
    /// pieces, **cusps** (a cusp is not a double point), and loops smaller than `tol`. A
    /// curve that retraces itself (overlap) reports the end points of the retraced part.
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0`.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // A loop, symmetric about x = ½ (x(t) + x(1 − t) = 1): its double point has t + u = 1.
    /// let c = Curve::bezier(&[
    ///     DVec2::new(0.0, 0.0), DVec2::new(2.0, 1.0), DVec2::new(-1.0, 1.0), DVec2::new(1.0, 0.0),
    /// ])?;
    /// let s = c.self_intersections(1e-12)?;
    /// assert_eq!(s.len(), 1);
    /// let (t, u) = s[0];
    /// assert!(t < u && (c.eval(t) - c.eval(u)).length() <= 1e-12);
    /// assert!((t + u - 1.0).abs() < 1e-12); // symmetric
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn self_intersections(
        &self,
        tol: f64,
    ) -> Result<FixedVec<(f64, f64), SELF_INTERSECTION_CAPACITY>, Error> {
        let tol = check_tol("tol", tol)?;
        Ok(self_intersections_bez(
            &Bez::from_points(self.bezier_points()),
            tol,
        ))
    }
}
