//! The exact reference of the compensated-evaluation study: ill-conditioned cases and the
//! measures of a compensated result.
//!
//! Ill-conditioned cases for the compensated-evaluation study (`cargo xtask accuracy`,
//! *Compensated evaluation*) and `tests/accurate.rs`: curves whose `y` coordinate is, exactly,
//! `c·(t − r)ᵏ·h(t)` with a dyadic root `r` of multiplicity `k`, evaluated at `t` near `r`,
//! so that the condition number sweeps from 1 to beyond 10³⁰.
//!
//! The control points are solved for **exactly**: interpolation at the `n + 1` dyadic nodes
//! `xⱼ = j/32` with the exact basis values of [`super::exact::basis_exact`] (integers after
//! scaling each row by a power of two), fraction-free Gaussian elimination (Bareiss) in big
//! integers, and the primitive integer solution scaled by a power of two. A case is kept only
//! where every control point is an exact `f64` (53-bit integers times a power of two); shape
//! parameters are dyadic with 4 fractional bits so that the solution stays small.

use super::exact::{basis_exact, next_up, Dy, Rng};
use ballcurve::glam::DVec2;
use ballcurve::{domain, Family};
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// One ill-conditioned case: the family with its parameter, the control points and `t`.
#[derive(Clone, Debug)]
pub struct IllCase {
    /// The family (dyadic parameter).
    pub family: Family,
    /// Control points; `y` has the root.
    pub points: Vec<DVec2>,
    /// Evaluation parameter, near the root.
    pub t: f64,
    /// The control points are the exact solution (the root is exact, the condition number
    /// unbounded); else they were rounded (condition up to about `1/u`).
    pub exact_root: bool,
}

/// A dyadic parameter `k/16` of `family` admissible at degree `n` (drawn uniformly).
fn dyadic_param(rng: &mut Rng, family: Family, n: usize) -> f64 {
    let iv = match family {
        Family::Alpha(_) => domain::alpha(n),
        _ => domain::beta(n),
    };
    let lo = if iv.lo_f64().is_finite() {
        iv.lo_f64()
    } else {
        -1.0
    };
    let hi = if iv.hi_f64().is_finite() {
        iv.hi_f64()
    } else {
        1.0
    };
    let mut p = (rng.range(lo, hi) * 16.0).round() / 16.0;
    while !iv.contains(p) && p < hi {
        p += 1.0 / 16.0;
    }
    if iv.contains(p) {
        p
    } else {
        hi
    }
}

/// `x` as an integer times `2^e` for a common `e ≤ x.e` (shift left).
fn at_exponent(x: &Dy, e: i64) -> BigInt {
    if x.m.is_zero() {
        BigInt::zero()
    } else {
        &x.m << (x.e - e) as usize
    }
}

/// Solves `A y = det·b` exactly (Bareiss); returns `y ∝ A⁻¹ b`, or `None` if singular.
fn solve(mut a: Vec<Vec<BigInt>>) -> Option<Vec<BigInt>> {
    let k = a.len();
    let mut prev = BigInt::one();
    for c in 0..k {
        let piv = (c..k).find(|&r| !a[r][c].is_zero())?;
        a.swap(c, piv);
        for r in c + 1..k {
            for j in c + 1..=k {
                let v = (&a[r][j] * &a[c][c] - &a[r][c] * &a[c][j]) / &prev;
                a[r][j] = v;
            }
            a[r][c] = BigInt::zero();
        }
        prev = a[c][c].clone();
    }
    let det = prev;
    let mut y = vec![BigInt::zero(); k];
    for i in (0..k).rev() {
        let mut acc = &a[i][k] * &det;
        for j in i + 1..k {
            acc -= &a[i][j] * &y[j];
        }
        y[i] = acc / &a[i][i];
    }
    Some(y)
}

fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (mut a, mut b) = (a.abs(), b.abs());
    while !b.is_zero() {
        let r = &a % &b;
        a = b;
        b = r;
    }
    a
}

/// The exact control points (as integers, primitive) of the polynomial `target` (its exact
/// values at the nodes `j/32`) in `family` at degree `n`, and whether they fit in 53 bits
/// (else they are rounded to `f64`, and the curve has only an approximate multiple root).
fn points_of(family: Family, n: usize, target: impl Fn(&Dy) -> Dy) -> Option<(Vec<f64>, bool)> {
    let rows: Vec<(Vec<Dy>, Dy)> = (0..=n)
        .map(|j| {
            let x = j as f64 / 32.0;
            (basis_exact(family, n, x), target(&Dy::from_f64(x)))
        })
        .collect();
    let a: Vec<Vec<BigInt>> = rows
        .iter()
        .map(|(f, b)| {
            let e = f
                .iter()
                .chain([b])
                .filter(|d| !d.m.is_zero())
                .map(|d| d.e)
                .min()
                .unwrap_or(0);
            f.iter().chain([b]).map(|d| at_exponent(d, e)).collect()
        })
        .collect();
    let y = solve(a)?;
    let g = y.iter().fold(BigInt::zero(), |g, v| gcd(&g, v));
    if g.is_zero() {
        return None;
    }
    let limit = BigInt::one() << 53usize;
    let q: Vec<BigInt> = y.iter().map(|v| v / &g).collect();
    let exact = q.iter().all(|v| v.abs() < limit);
    // Too long for f64: scale to 60 bits and round (the root is then only approximate).
    let top = q.iter().map(|v| v.bits()).max().unwrap_or(0);
    let shift = top.saturating_sub(60) as usize;
    let pts = q
        .iter()
        .map(|v| (v >> shift).to_f64())
        .collect::<Option<Vec<f64>>>()?;
    Some((pts, exact))
}

/// The exact value `Σⱼ hⱼ C(m, j) xʲ (1 − x)^(m−j)` of the Bernstein polynomial `h`.
fn bernstein_value(h: &[i64], x: &Dy) -> Dy {
    let m = h.len() - 1;
    let s = Dy::int(1).sub(x);
    let mut acc = Dy::zero();
    for (j, &hj) in h.iter().enumerate() {
        let mut term = Dy::int(hj * super::exact::binom(m, j).to_i64().unwrap_or(0));
        for _ in 0..j {
            term = term.mul(x);
        }
        for _ in j..m {
            term = term.mul(&s);
        }
        acc = acc.add(&term);
    }
    acc
}

/// Ill-conditioned case number `index` for `family` (α/β get a dyadic parameter) and degree
/// `n`: `y(t) = c (t − r)ᵏ h(t)` with `r ∈ {3/8, 1/2, 5/8, 13/16}`, `k` between 2 and `n`,
/// `h` of degree `n − k` with small random integer Bézier coefficients, and `t = r + δ` with
/// `log₁₀|δ|` uniform in `[−34/k, −0.5]` (so `|y(t)| ~ |δ|ᵏ` goes down to about `10⁻³⁴`);
/// `x` is a random well-conditioned coordinate. Where the exact control points do not fit in
/// `f64` (large degrees with a parameter) they are rounded ([`IllCase::exact_root`] false).
/// `None` only for a singular system (never for admissible parameters).
pub fn ill_case(seed: u64, family: Family, n: usize, index: u64) -> Option<IllCase> {
    let mut rng =
        Rng::new(seed ^ 0x0111_C0DE ^ ((n as u64) << 40) ^ index.wrapping_mul(0x9E37_79B9));
    rng.next_u64();
    let family = match family {
        Family::Alpha(_) | Family::Beta(_) => {
            family.with_parameter(dyadic_param(&mut rng, family, n))
        }
        f => f,
    };
    let r = [0.375, 0.5, 0.625, 0.8125][rng.below(4) as usize];
    let k = 2 + rng.below((n - 1) as u64) as usize; // 2..=n
    let h: Vec<i64> = (0..=n - k).map(|_| 1 + rng.below(4) as i64).collect();
    let rd = Dy::from_f64(r);
    let (ys, exact_root) = points_of(family, n, |x| {
        let d = x.sub(&rd);
        let mut v = bernstein_value(&h, x);
        for _ in 0..k {
            v = v.mul(&d);
        }
        v
    })?;
    // Scale by a power of two so that max |y| is in [1, 2).
    let big = ys.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    let scale = 2f64.powi(-(big.log2().floor() as i32));
    let lg = rng.range(-34.0 / k as f64, -0.5);
    let mut t = r + rng.sign() * 10f64.powf(lg);
    t = t.clamp(0.0, 1.0);
    if t == r {
        t = next_up(t);
    }
    let points = ys
        .iter()
        .map(|&y| DVec2::new(rng.range(-1.0, 1.0), y * scale))
        .collect();
    Some(IllCase {
        family,
        points,
        t,
        exact_root,
    })
}

// ---------------------------------------------------------------------------------------------
// Measures of a compensated result
// ---------------------------------------------------------------------------------------------

/// The measures of one coordinate of a compensated result against the exact value.
#[derive(Clone, Copy, Debug)]
pub struct CoordMeasure {
    /// `|x − c| / |c|` (0 if both are 0, ∞ if only `c` is).
    pub rel_err: f64,
    /// `|x − c| / ulp(c)`.
    pub ulps: f64,
    /// `x` is one of the two `f64` neighbours of `c` (or `c`).
    pub faithful: bool,
    /// The returned bound is `≥ |x − c|` (exact comparison).
    pub bound_holds: bool,
    /// `bound / |x − c|` (∞ for an exact result with a positive bound, 1 for 0/0).
    pub overestimate: f64,
    /// `bound / max(|x − c|, u|c|)`: the over-estimation above the rounding unit of the
    /// result (∞ for `c = 0` with an exact result and a positive bound).
    pub overestimate_floor: f64,
    /// The result was certified faithful.
    pub certified: bool,
    /// `|c| < 2⁻⁹⁶⁰`: the exact value is (near) the subnormal range, where the a priori
    /// bounds and the faithful-rounding targets do not apply.
    pub underflow: bool,
    /// The condition number of the a priori bound, `cond = w·(A₀ + A₁)/|c|` (the crate's
    /// `accurate` module docs): `A/|c|` for a classic basis, `(1 + 2|p|)(A₀ + A₁)/|c|` for a
    /// blend with parameter `p`.
    pub cond: f64,
    /// `|x − c|` over the a priori bound `u|c| + k·cond·|c|` (`k` the scheme's constant):
    /// must be ≤ 1.
    pub apriori_ratio: f64,
}

/// Whether the blend of `family` at degree `n` is a genuine blend of two different bases
/// (else it is one classic basis and its own magnitude is `A`).
pub fn is_blend(family: Family, n: usize) -> bool {
    let p = family.parameter().unwrap_or(0.0);
    match family {
        Family::Alpha(_) => n > 3 && p != 0.0 && p != 1.0,
        Family::Beta(_) => n > 2 && p != 0.0 && p != 1.0,
        _ => false,
    }
}

/// The classic parts of a blend as families.
fn parts(family: Family) -> [Family; 2] {
    match family {
        Family::Alpha(_) => [Family::WangBall, Family::SaidBall],
        Family::Beta(_) => [Family::SaidBall, Family::Bernstein],
        f => [f, f],
    }
}

/// Per coordinate (x, y): the exact value `c` and the magnitude `w·(A₀ + A₁)` (or `A`) of
/// the a priori bound.
pub fn exact_and_magnitude(family: Family, points: &[DVec2], t: f64) -> [(Dy, f64); 2] {
    let r = super::exact::reference(family, points, t);
    let n = points.len() - 1;
    let mag = |k: usize| -> f64 {
        if is_blend(family, n) {
            let p = family.parameter().unwrap_or(0.0);
            let [a, b] = parts(family).map(|f| {
                super::exact::reference(f, points, t)[k]
                    .1
                    .abs_to_f64_scaled(0)
            });
            (1.0 + 2.0 * p.abs()) * (a + b)
        } else {
            r[k].1.abs_to_f64_scaled(0)
        }
    };
    [(r[0].0.clone(), mag(0)), (r[1].0.clone(), mag(1))]
}

/// `x` is a faithful rounding of `c`: no `f64` strictly between them.
pub fn is_faithful(x: f64, c: &Dy) -> bool {
    let xd = Dy::from_f64(x);
    let d = c.sub(&xd);
    if d.is_zero() {
        return true;
    }
    if d.m.is_positive() {
        !Dy::from_f64(next_up(x)).sub(c).m.is_negative()
    } else {
        !c.sub(&Dy::from_f64(super::exact::next_down(x)))
            .m
            .is_negative()
    }
}

/// Measures one coordinate: computed `x` with `bound` and certificate, exact `c`, magnitude
/// `mag` of the a priori bound with constant `k` (`|x − c| ≤ u|c| + k·mag`).
pub fn measure_coord(
    x: f64,
    bound: f64,
    certified: bool,
    c: &Dy,
    mag: f64,
    k: f64,
) -> CoordMeasure {
    let u = f64::EPSILON / 2.0;
    let diff = Dy::from_f64(x).sub(c).abs();
    let err = diff.abs_to_f64_scaled(0);
    let cabs = c.abs_to_f64_scaled(0);
    let bound_holds = bound.is_finite() && !Dy::from_f64(bound).sub(&diff).m.is_negative();
    let rel_err = if diff.is_zero() {
        0.0
    } else if c.is_zero() {
        f64::INFINITY
    } else {
        // ratio of exactly scaled numbers (no underflow)
        let l = c.ilog2().unwrap_or(0);
        diff.abs_to_f64_scaled(-l) / c.abs_to_f64_scaled(-l)
    };
    let ulps = rel_err / f64::EPSILON;
    let overestimate = if diff.is_zero() {
        if bound == 0.0 {
            1.0
        } else {
            f64::INFINITY
        }
    } else {
        bound / err
    };
    let cond = if c.is_zero() {
        f64::INFINITY
    } else {
        mag / cabs
    };
    let floor = err.max(u * cabs);
    let overestimate_floor = if floor > 0.0 {
        bound / floor
    } else if bound == 0.0 {
        1.0
    } else {
        f64::INFINITY
    };
    let underflow = cabs < 2f64.powi(-960);
    let apriori = u * cabs + k * mag;
    // The a priori bounds assume no underflow.
    let apriori_ratio = if diff.is_zero() || underflow {
        0.0
    } else {
        err / apriori
    };
    CoordMeasure {
        rel_err,
        ulps,
        faithful: is_faithful(x, c),
        bound_holds,
        overestimate,
        overestimate_floor,
        certified,
        underflow,
        cond,
        apriori_ratio,
    }
}

/// `γₖ = k u / (1 − k u)`.
pub fn gamma(k: f64) -> f64 {
    let u = f64::EPSILON / 2.0;
    k * u / (1.0 - k * u)
}

/// The a priori constant `k` of `|x − c| ≤ u|c| + k·mag` for the native path (crate docs):
/// `2γ²₃₍ₙ₊₁₎` for a classic basis, `2γ²₃₍ₙ₊₁₎ + 4u²` for a blend.
pub fn k_native(family: Family, n: usize) -> f64 {
    let u = f64::EPSILON / 2.0;
    let g = gamma(3.0 * (n + 1) as f64);
    2.0 * g * g
        + if is_blend(family, n) {
            4.0 * u * u
        } else {
            0.0
        }
}

/// The a priori constant of the curves' path (compensated Volk–Schumaker on the cached
/// double-double polygon, `src/accurate/horner.rs`):
/// `γ₂ₙ₊₃ γ₃ₙ₊₇ + γ²₆₍ₙ₊₂₎ + (2n + 8) u²`.
pub fn k_horner(n: usize) -> f64 {
    let u = f64::EPSILON / 2.0;
    let nf = n as f64;
    let h = gamma(6.0 * (nf + 2.0));
    gamma(2.0 * nf + 3.0) * gamma(3.0 * nf + 7.0) + h * h + (2.0 * nf + 8.0) * u * u
}
