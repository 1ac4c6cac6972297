//! The accuracy study's machinery, shared by `cargo xtask accuracy` (10⁵ cases per row, in
//! release mode) and `tests/accuracy.rs` (a fixed-seed sample, in CI):
//!
//! - [`Dy`]: exact dyadic numbers `m · 2^e` (`m` a big integer). Every `f64` is one, and so is
//!   every value the reference needs: `t = T/2^K`, the exact `s = 1 − t = (2^K − T)/2^K`, the
//!   shape parameter and `1 − α`, and so every basis value `c tᵃ sᵇ` and the whole sum
//!   `Σ Pᵢ fᵢ(t)`. So the reference is exact, with no rounding anywhere, and needs no fractions.
//! - The three classic bases as the closed forms `c tᵃ sᵇ` of [`crate::closed_forms`] (written
//!   from SPEC §1 **independently of the crate**; the crate's own tables are what is under
//!   test), and the families as the blends of SPEC §2–3 and §6. `tests/accuracy.rs` checks these closed forms
//!   exactly: partition of unity, symmetry, and the paper's Definitions 1 and 3 at `n = 6`.
//! - The random cases (polygons, parameters, `t`), including the hard kinds the study must
//!   cover, from a seeded SplitMix64 so every run sees the same cases.
//! - The evaluation paths of the crate, each with its documented error bound.

use ballcurve::glam::DVec2;
use ballcurve::{algorithms, batch, domain, eval, AlphaCurve, BetaCurve, Curve, Family};
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::closed_forms::f64_parts;
pub use crate::closed_forms::{binom, term, Classic, Term};
pub use crate::Rng;

// ---------------------------------------------------------------------------------------------
// Exact dyadic arithmetic
// ---------------------------------------------------------------------------------------------

/// The exact number `m · 2^e` (equality compares values, not representations).
#[derive(Clone, Debug)]
pub struct Dy {
    /// Integer mantissa.
    pub m: BigInt,
    /// Binary exponent.
    pub e: i64,
}

impl PartialEq for Dy {
    fn eq(&self, o: &Dy) -> bool {
        self.sub(o).is_zero()
    }
}

impl Eq for Dy {}

impl Dy {
    /// Zero.
    pub fn zero() -> Dy {
        Dy {
            m: BigInt::zero(),
            e: 0,
        }
    }

    /// An integer.
    pub fn int(k: i64) -> Dy {
        Dy {
            m: BigInt::from(k),
            e: 0,
        }
    }

    /// The exact value of a finite `f64`.
    pub fn from_f64(x: f64) -> Dy {
        let (m, e) = f64_parts(x);
        Dy { m, e }
    }

    /// Exact sum.
    pub fn add(&self, o: &Dy) -> Dy {
        if self.m.is_zero() {
            return o.clone();
        }
        if o.m.is_zero() {
            return self.clone();
        }
        let e = self.e.min(o.e);
        let a = &self.m << (self.e - e) as usize;
        let b = &o.m << (o.e - e) as usize;
        Dy { m: a + b, e }
    }

    /// Exact difference.
    pub fn sub(&self, o: &Dy) -> Dy {
        self.add(&o.neg())
    }

    /// Exact product.
    pub fn mul(&self, o: &Dy) -> Dy {
        Dy {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }

    /// Negation.
    pub fn neg(&self) -> Dy {
        Dy {
            m: -&self.m,
            e: self.e,
        }
    }

    /// Absolute value.
    pub fn abs(&self) -> Dy {
        Dy {
            m: self.m.abs(),
            e: self.e,
        }
    }

    /// `⌊log₂ |x|⌋` (`None` for 0).
    pub fn ilog2(&self) -> Option<i64> {
        if self.m.is_zero() {
            None
        } else {
            Some(self.m.bits() as i64 - 1 + self.e)
        }
    }

    /// Nearest `f64` of `|x| · 2^k` up to one rounding (for reporting ratios; not exact).
    pub fn abs_to_f64_scaled(&self, k: i64) -> f64 {
        if self.m.is_zero() {
            return 0.0;
        }
        let mut m = self.m.abs();
        let mut e = self.e + k;
        let b = m.bits() as i64;
        if b > 64 {
            m >>= (b - 64) as usize;
            e += b - 64;
        }
        let mut x = m.to_f64().unwrap_or(f64::INFINITY);
        while e > 1000 {
            x *= 2f64.powi(1000);
            e -= 1000;
        }
        while e < -1000 {
            x *= 2f64.powi(-1000);
            e += 1000;
        }
        x * 2f64.powi(e as i32)
    }

    /// Is the value exactly zero?
    pub fn is_zero(&self) -> bool {
        self.m.is_zero()
    }
}

// ---------------------------------------------------------------------------------------------
// The families as blends of the closed forms (crate::closed_forms)
// ---------------------------------------------------------------------------------------------

/// A family as a blend `Σ w_k · K_k` of classic bases with exact weights (SPEC §2, §3, §6):
/// `α`: `(1 − α) W + α S`, `β`: `(1 − β) S + β B`.
pub fn blend(family: Family) -> Vec<(Dy, Classic)> {
    let one = Dy::int(1);
    match family {
        Family::Bernstein => vec![(one, Classic::Bernstein)],
        Family::SaidBall => vec![(one, Classic::Said)],
        Family::WangBall => vec![(one, Classic::Wang)],
        Family::Alpha(a) => {
            let a = Dy::from_f64(a);
            vec![(one.sub(&a), Classic::Wang), (a, Classic::Said)]
        }
        Family::Beta(b) => {
            let b = Dy::from_f64(b);
            vec![(one.sub(&b), Classic::Said), (b, Classic::Bernstein)]
        } // `Family` is exhaustive today; a new variant must be added here deliberately.
    }
}

/// Exact values of the `n + 1` basis functions of `family` at `t ∈ [0, 1]`, with the exact
/// `s = 1 − t` (not its rounded `f64`).
pub fn basis_exact(family: Family, n: usize, t: f64) -> Vec<Dy> {
    assert!((0.0..=1.0).contains(&t), "the reference is for t in [0, 1]");
    // t = T / 2^K, s = (2^K − T) / 2^K.
    let td = Dy::from_f64(t);
    let (tm, k) = if td.is_zero() {
        (BigInt::zero(), 0i64)
    } else {
        let tz = td.m.trailing_zeros().unwrap_or(0) as i64;
        (&td.m >> tz as usize, -(td.e + tz))
    };
    let k = k.max(0);
    let sm = (BigInt::from(1u32) << k as usize) - &tm;
    let mut tp = vec![BigInt::from(1u32)];
    let mut sp = vec![BigInt::from(1u32)];
    for j in 1..=n {
        tp.push(&tp[j - 1] * &tm);
        sp.push(&sp[j - 1] * &sm);
    }
    let weights = blend(family);
    (0..=n)
        .map(|i| {
            let mut f = Dy::zero();
            for (w, basis) in &weights {
                let Term { coeff, a, b } = term(*basis, n, i);
                // c tᵃ sᵇ = c Tᵃ Sᵇ 2^(K(n−a−b)) / 2^(Kn)
                let num = (coeff * &tp[a] * &sp[b]) << (k as usize * (n - a - b));
                f = f.add(&w.mul(&Dy {
                    m: num,
                    e: -k * n as i64,
                }));
            }
            f
        })
        .collect()
}

/// Exact `Σ Pᵢ fᵢ(t)` per coordinate, and the magnitude `Σ |Pᵢ| |fᵢ(t)|` that scales the
/// rounding error of any summation of the terms.
pub fn reference(family: Family, points: &[DVec2], t: f64) -> [(Dy, Dy); 2] {
    let f = basis_exact(family, points.len() - 1, t);
    let coord = |k: usize| {
        let mut sum = Dy::zero();
        let mut mag = Dy::zero();
        for (p, fi) in points.iter().zip(&f) {
            let x = Dy::from_f64(if k == 0 { p.x } else { p.y });
            let term = x.mul(fi);
            mag = mag.add(&term.abs());
            sum = sum.add(&term);
        }
        (sum, mag)
    };
    [coord(0), coord(1)]
}

// ---------------------------------------------------------------------------------------------
// Error measures
// ---------------------------------------------------------------------------------------------

/// The error of one computed point against the exact value, in three units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measure {
    /// `|err| / ulp(exact)`, worst coordinate (∞ if the exact value is 0 and the result not).
    pub ulps_result: f64,
    /// `|err| / (ε · ‖P‖∞)`, `ε = 2⁻⁵²`: ulps of the polygon size.
    pub ulps_polygon: f64,
    /// `|err| / (ε · Σ |Pᵢ| |fᵢ(t)|)`: error relative to the magnitude of the terms.
    pub ulps_terms: f64,
    /// The worst coordinate's condition `Σ |Pᵢ| |fᵢ(t)| / |p(t)|` (∞ for `p(t) = 0`).
    pub condition: f64,
}

impl Measure {
    /// No error at all.
    pub const NONE: Measure = Measure {
        ulps_result: 0.0,
        ulps_polygon: 0.0,
        ulps_terms: 0.0,
        condition: 0.0,
    };

    /// The component-wise worse of two measures of the same case.
    pub fn worst(self, o: Measure) -> Measure {
        Measure {
            ulps_result: self.ulps_result.max(o.ulps_result),
            ulps_polygon: self.ulps_polygon.max(o.ulps_polygon),
            ulps_terms: self.ulps_terms.max(o.ulps_terms),
            condition: self.condition.max(o.condition),
        }
    }
}

/// Measures `computed` against `exact` (from [`reference`]) for a polygon of size `scale`.
pub fn measure(computed: DVec2, exact: &[(Dy, Dy); 2], scale: f64) -> Measure {
    let mut m = Measure::NONE;
    for (k, (ex, mag)) in exact.iter().enumerate() {
        let c = if k == 0 { computed.x } else { computed.y };
        if !c.is_finite() {
            return Measure {
                ulps_result: f64::INFINITY,
                ulps_polygon: f64::INFINITY,
                ulps_terms: f64::INFINITY,
                condition: f64::INFINITY,
            };
        }
        let diff = Dy::from_f64(c).sub(ex);
        // Every ratio is formed from exactly scaled numbers near 1, so nothing under- or
        // overflows (t = 2⁻¹⁰⁷⁴ makes terms far below the f64 range).
        let ratio = |num: &Dy, den: &Dy, k: i64| match den.ilog2() {
            None if num.is_zero() => 0.0,
            None => f64::INFINITY,
            Some(l) => num.abs_to_f64_scaled(k - l) / den.abs_to_f64_scaled(-l),
        };
        let ur = match ex.ilog2() {
            None if diff.is_zero() => 0.0,
            None => f64::INFINITY,
            Some(l) => diff.abs_to_f64_scaled(-(l - 52).max(-1074)),
        };
        let up = ratio(&diff, &Dy::from_f64(scale), 52);
        let ut = ratio(&diff, mag, 52);
        let cond = if mag.is_zero() {
            1.0
        } else {
            ratio(mag, ex, 0)
        };
        m.ulps_result = m.ulps_result.max(ur);
        m.ulps_polygon = m.ulps_polygon.max(up);
        m.ulps_terms = m.ulps_terms.max(ut);
        m.condition = m.condition.max(cond);
    }
    m
}

// ---------------------------------------------------------------------------------------------
// Random cases
// ---------------------------------------------------------------------------------------------

/// The next `f64` above `x` (finite `x`).
pub fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let b = x.to_bits();
    f64::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

/// The next `f64` below `x` (finite `x`).
pub fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// The kinds of parameter `t` drawn (each a fifth of the cases, roughly).
pub const T_KINDS: [&str; 5] = [
    "uniform in [0, 1]",
    "near 0: u·2⁻ᵏ, k ≤ 60",
    "near 1: 1 − u·2⁻ᵏ",
    "near 1/2: 1/2 ± u·2⁻ᵏ",
    "exactly 0, 1/2, 1, their neighbours, 2⁻¹⁰⁷⁴",
];

/// Draws `t ∈ [0, 1]` of the given kind.
pub fn draw_t(rng: &mut Rng, kind: u64) -> f64 {
    let tiny = |rng: &mut Rng| rng.unit() * 2f64.powi(-(1 + rng.below(60) as i32));
    match kind {
        0 => rng.unit(),
        1 => tiny(rng),
        2 => 1.0 - tiny(rng),
        3 => 0.5 + rng.sign() * tiny(rng) / 2.0,
        _ => match rng.below(8) {
            0 => 0.0,
            1 => 1.0,
            2 => 0.5,
            3 => next_up(0.5),
            4 => next_down(0.5),
            5 => next_down(1.0),
            6 => f64::from_bits(1),
            _ => 2f64.powi(-1 - rng.below(100) as i32),
        },
    }
}

/// The kinds of polygon drawn.
pub const POLYGON_KINDS: [&str; 5] = [
    "uniform in [−1, 1]²",
    "far from the origin: (±10⁶, ±10⁶) + [−1, 1]²",
    "nearly collinear: a line plus 10⁻¹⁰ noise",
    "wide dynamic range: ±u·10ᵏ, |k| ≤ 30",
    "zig-zag: (i, ±u)",
];

/// Draws a polygon of `n + 1` points of the given kind.
pub fn draw_polygon(rng: &mut Rng, n: usize, kind: u64) -> Vec<DVec2> {
    match kind {
        0 => (0..=n)
            .map(|_| DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
            .collect(),
        1 => {
            let c = DVec2::new(rng.sign() * 1e6, rng.sign() * 1e6);
            (0..=n)
                .map(|_| c + DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
                .collect()
        }
        2 => {
            let a = DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let d = DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let perp = DVec2::new(-d.y, d.x);
            (0..=n)
                .map(|_| a + d * rng.range(-1.0, 1.0) + perp * (1e-10 * rng.range(-1.0, 1.0)))
                .collect()
        }
        3 => (0..=n)
            .map(|_| {
                let mut c = || rng.sign() * rng.unit() * 10f64.powi(rng.below(61) as i32 - 30);
                DVec2::new(c(), c())
            })
            .collect(),
        _ => (0..=n)
            .map(|i| DVec2::new(i as f64, rng.sign() * rng.unit()))
            .collect(),
    }
}

/// The kinds of shape parameter drawn (α and β families).
pub const PARAM_KINDS: [&str; 6] = [
    "uniform in the admissible interval",
    "upper end 1",
    "lower end, 1–4 ulps inside",
    "0",
    "uniform in the paper's [0, 1]",
    "±10ᵏ, k ≤ 300, where every value is admissible (α: n ≤ 3, β: n ≤ 2), else uniform",
];

/// The interval from which the shape parameter of `family` at degree `n` is drawn: the
/// admissible interval, with `[−1, 1]` where it is unbounded (degrees where the parameter
/// has no effect); the last kind of [`PARAM_KINDS`] adds huge values there.
fn param_range(family: Family, n: usize) -> (f64, f64, domain::Interval) {
    let iv = match family {
        Family::Alpha(_) => domain::alpha(n),
        _ => domain::beta(n),
    };
    let lo = iv.lo_f64();
    let lo = if lo.is_finite() { lo } else { -1.0 };
    let hi = iv.hi_f64();
    let hi = if hi.is_finite() { hi } else { 1.0 };
    (lo, hi, iv)
}

/// Draws a shape parameter of the given kind for `family` (α or β) at degree `n`.
pub fn draw_param(rng: &mut Rng, family: Family, n: usize, kind: u64) -> f64 {
    let (lo, hi, iv) = param_range(family, n);
    let p = match kind {
        0 => rng.range(lo, hi),
        1 => hi,
        2 => {
            // The smallest admissible f64, then up to 3 more ulps.
            let mut x = lo;
            while !iv.contains(x) {
                x = next_up(x);
            }
            for _ in 0..rng.below(4) {
                x = next_up(x);
            }
            x
        }
        3 => 0.0,
        4 => rng.unit(),
        _ if iv == domain::Interval::ALL => rng.sign() * 10f64.powi(rng.below(301) as i32),
        _ => rng.range(lo, hi),
    };
    debug_assert!(iv.contains(p));
    p
}

/// The families of the study (the parameter is a placeholder, drawn per case).
pub const FAMILIES: [Family; 5] = [
    Family::Bernstein,
    Family::WangBall,
    Family::SaidBall,
    Family::Alpha(0.0),
    Family::Beta(0.0),
];

/// The degrees of the study.
pub const DEGREES: [usize; 4] = [3, 6, 12, 24];

/// One random case.
#[derive(Clone, Debug)]
pub struct Case {
    /// The family with its drawn parameter.
    pub family: Family,
    /// Control points (`n + 1`).
    pub points: Vec<DVec2>,
    /// Evaluation parameter in `[0, 1]`.
    pub t: f64,
}

/// Case number `index` of the sample for (`family`, `n`, `seed`): independent of how the
/// cases are split between threads.
pub fn case(seed: u64, family: Family, n: usize, index: u64) -> Case {
    let fam_id = FAMILIES
        .iter()
        .position(|f| f.name() == family.name())
        .unwrap_or(0) as u64;
    let mut rng = Rng::new(
        seed ^ (fam_id << 56) ^ ((n as u64) << 48) ^ index.wrapping_mul(0xA24B_AED4_963E_E407),
    );
    rng.next_u64();
    let pk = rng.below(POLYGON_KINDS.len() as u64);
    let tk = rng.below(T_KINDS.len() as u64);
    let points = draw_polygon(&mut rng, n, pk);
    let t = draw_t(&mut rng, tk);
    let family = match family {
        Family::Alpha(_) | Family::Beta(_) => {
            let kk = rng.below(PARAM_KINDS.len() as u64);
            family.with_parameter(draw_param(&mut rng, family, n, kk))
        }
        f => f,
    };
    Case { family, points, t }
}

// ---------------------------------------------------------------------------------------------
// The paths under test and their bounds
// ---------------------------------------------------------------------------------------------

/// An evaluation path of the crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// `eval::basis_sum(family, P, t)`: `Σ Pᵢ fᵢ(t)` from the basis values.
    BasisSum,
    /// `eval::de_casteljau(V, t)` on Bézier points.
    DeCasteljau,
    /// `eval::horner(V, t)` on Bézier points (Volk–Schumaker).
    Horner,
    /// `Curve::new(family, P)?.eval(t)`: conversion `V = P·M` (in `f64`), then Horner.
    CurveEval,
    /// `Curve::new(family, P)?.construction(t).point()`: conversion, then de Casteljau.
    Construction,
    /// `AlphaCurve::eval` / `BetaCurve::eval` (degree 6).
    SexticEval,
    /// `algorithms::eval_wang_ball(P, t)`: the Wang-Ball recursion, `⌊3n/2⌋` interpolations.
    WangBallNative,
    /// `algorithms::eval_said_ball(P, t)`: the Said-Ball recursion.
    SaidBallNative,
    /// `algorithms::eval_native(family, P, t)`: the blend of the classic native evaluations.
    EvalNative,
    /// `batch::eval_many(V, ts, out)` on Bézier points: `t` in a batch of `LANES + 1` equal
    /// parameters, so that both the vector kernel (first result) and the scalar tail (last)
    /// are measured.
    EvalMany,
    /// `Curve::new(family, P)?.eval_many(ts, out)`, batched like [`Path::EvalMany`].
    CurveEvalMany,
}

impl Path {
    /// Every path.
    pub const ALL: [Path; 11] = [
        Path::BasisSum,
        Path::DeCasteljau,
        Path::Horner,
        Path::CurveEval,
        Path::Construction,
        Path::SexticEval,
        Path::WangBallNative,
        Path::SaidBallNative,
        Path::EvalNative,
        Path::EvalMany,
        Path::CurveEvalMany,
    ];

    /// The path's name in the tables.
    pub fn name(self) -> &'static str {
        match self {
            Path::BasisSum => "eval::basis_sum",
            Path::DeCasteljau => "eval::de_casteljau",
            Path::Horner => "eval::horner",
            Path::CurveEval => "Curve::eval",
            Path::Construction => "Curve::construction",
            Path::SexticEval => "AlphaCurve/BetaCurve::eval",
            Path::WangBallNative => "algorithms::eval_wang_ball",
            Path::SaidBallNative => "algorithms::eval_said_ball",
            Path::EvalNative => "algorithms::eval_native",
            Path::EvalMany => "batch::eval_many",
            Path::CurveEvalMany => "Curve::eval_many",
        }
    }

    /// Whether the path is measured for `family` at degree `n`. The Bézier-only algorithms
    /// are measured on Bézier polygons (the Bernstein rows); for Bernstein, `Curve::eval` is
    /// `horner` and the construction is `de_casteljau`.
    pub fn applies(self, family: Family, n: usize) -> bool {
        let bern = family == Family::Bernstein;
        match self {
            Path::BasisSum | Path::CurveEval => true,
            Path::DeCasteljau | Path::Horner => bern,
            Path::Construction => !bern,
            Path::SexticEval => n == 6 && matches!(family, Family::Alpha(_) | Family::Beta(_)),
            Path::WangBallNative => family == Family::WangBall,
            Path::SaidBallNative => family == Family::SaidBall,
            // Not for |p| > 3 (only admissible where the blended bases coincide, α at n ≤ 3):
            // the blend of two separate evaluations loses everything there (ACCURACY.md,
            // finding 7).
            Path::EvalNative => !bern && family.parameter().is_none_or(|p| p.abs() <= 3.0),
            Path::EvalMany => bern,
            Path::CurveEvalMany => true,
        }
    }

    /// Evaluates the case along this path: one result, or several where the path has
    /// several code paths for the same input (all are measured). `None` if the crate refused
    /// the input (which the study counts as a failure: every case is valid).
    pub fn eval(self, c: &Case) -> Option<Vec<DVec2>> {
        let pts = &c.points[..];
        let t = c.t;
        let one = |p: Option<DVec2>| p.map(|p| vec![p]);
        match self {
            Path::BasisSum => one(eval::basis_sum(c.family, pts, t).ok()),
            Path::DeCasteljau => one(eval::de_casteljau(pts, t).ok()),
            Path::Horner => one(eval::horner(pts, t).ok()),
            Path::CurveEval => one(Curve::new(c.family, pts).ok().map(|k| k.eval(t))),
            Path::Construction => one(Curve::new(c.family, pts)
                .ok()
                .map(|k| k.construction(t).point())),
            Path::SexticEval => {
                let p: [DVec2; 7] = pts.try_into().ok()?;
                one(match c.family {
                    Family::Alpha(a) => AlphaCurve::new(p, a).ok().map(|k| k.eval(t)),
                    Family::Beta(b) => BetaCurve::new(p, b).ok().map(|k| k.eval(t)),
                    _ => None,
                })
            }
            Path::WangBallNative => one(algorithms::eval_wang_ball(pts, t).ok()),
            Path::SaidBallNative => one(algorithms::eval_said_ball(pts, t).ok()),
            Path::EvalNative => one(algorithms::eval_native(c.family, pts, t).ok()),
            Path::EvalMany => batched(t, |ts, out| batch::eval_many(pts, ts, out).is_ok()),
            Path::CurveEvalMany => {
                let k = Curve::new(c.family, pts).ok()?;
                batched(t, |ts, out| k.eval_many(ts, out).is_ok())
            }
        }
    }

    /// The documented bound on `|err| / (ε ‖P‖∞)` at degree `n`: the largest error measured
    /// over 10⁵ cases per row (ACCURACY.md), with a margin of about 2, as a line in `n`.
    /// ACCURACY.md also gives the first-order worst-case estimate each one sits under.
    pub fn bound(self, n: usize) -> f64 {
        let n = n as f64;
        match self {
            Path::BasisSum | Path::Horner => n + 4.0,
            Path::CurveEval | Path::SexticEval => n + 6.0,
            Path::DeCasteljau => 2.0 * n + 2.0,
            Path::Construction => 2.0 * n + 4.0,
            Path::WangBallNative => n / 2.0 + 4.0,
            Path::SaidBallNative => n + 6.0,
            Path::EvalNative => 2.0 * n + 8.0,
            // Centred power form up to POWER_MAX_DEGREE (conditioned like 2^⌈n/2⌉), relative
            // Volk–Schumaker above.
            Path::EvalMany | Path::CurveEvalMany if n as usize <= batch::POWER_MAX_DEGREE => {
                4.0 * n + 8.0
            }
            Path::EvalMany | Path::CurveEvalMany => n + 6.0,
        }
    }
}

/// `t` evaluated in a batch of `LANES + 1` equal parameters by `f(ts, out)`: the first result
/// comes from the vector kernel, the last from the scalar tail; both are returned.
fn batched(t: f64, f: impl FnOnce(&[f64], &mut [DVec2]) -> bool) -> Option<Vec<DVec2>> {
    let ts = [t; batch::LANES + 1];
    let mut out = [DVec2::ZERO; batch::LANES + 1];
    f(&ts, &mut out).then(|| vec![out[0], out[batch::LANES]])
}

/// The polygon size `‖P‖∞`.
pub fn scale(points: &[DVec2]) -> f64 {
    points
        .iter()
        .fold(0.0f64, |m, p| m.max(p.x.abs()).max(p.y.abs()))
}

/// Measures every applicable path on one case: `(path, measure)`, or `None` for a path that
/// refused the case.
pub fn measure_case(c: &Case) -> Vec<(Path, Option<Measure>)> {
    let n = c.points.len() - 1;
    let exact = reference(c.family, &c.points, c.t);
    let sc = scale(&c.points);
    Path::ALL
        .iter()
        .filter(|p| p.applies(c.family, n))
        .map(|&p| {
            let m = p.eval(c).map(|vs| {
                vs.into_iter()
                    .map(|v| measure(v, &exact, sc))
                    .reduce(Measure::worst)
                    .unwrap_or(Measure::NONE)
            });
            (p, m)
        })
        .collect()
}
