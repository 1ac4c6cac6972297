//! Exact reference values, derived independently of the code under test.
//!
//! - The sextic α-B basis (paper Definition 1 with the errata of SPEC §8) and β-B basis
//!   (Definition 3) typed here as the paper's explicit polynomials, evaluated in exact rational
//!   arithmetic, against `AlphaBasis`/`BetaBasis` and `basis::alpha`/`basis::beta`.
//! - `M(α)` and `N(β)` typed from SPEC §2–3 against the crate's matrices.
//! - Every degree 1..=24: the classic bases and the families, from the closed forms of SPEC §1
//!   in exact arithmetic (`common`), with matrices obtained by solving the change of basis.
//! - Sextic curve points and Bézier polygons (paper eq. 7 and 15 written out).
//!
//! Tolerances are stated per test as `k · ε · scale`, where `ε = 2⁻⁵²` and `scale` is the sum
//! of the absolute values of the terms a floating-point evaluation adds up (exact), so the
//! bounds are relative to the condition of the quantity, not to a fudge factor.

use ballcurve_exact::rational as common;

use ballcurve::basis::{self, Family};
use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{AlphaBasis, AlphaCurve, BetaBasis, BetaCurve};
use common::*;
use num_traits::{One, Signed, Zero};

const EPS: f64 = f64::EPSILON;

/// A family, its exact typed matrix, the crate's matrix, the parameter.
type MatrixCase = (Family, Vec<Vec<Q>>, [[f64; 7]; 7], f64);
/// The paper's polynomials, exact V (eq. 7/15), the crate's V, and `t ↦ [eval, basis sum,
/// deriv]` of the crate's curve.
type SexticCase = (
    Vec<Poly>,
    Vec<QPoint>,
    [DVec2; 7],
    Box<dyn Fn(f64) -> [DVec2; 3]>,
);

// ---------------------------------------------------------------------------------------------
// The paper's polynomials, typed from SPEC §2 and §3
// ---------------------------------------------------------------------------------------------

/// Definition 1, corrected (SPEC §2):
/// `b0 = (1 − 2αt + αt²) s²`, `b1 = (2 + 2α − 4αt) t s³`, `b2 = (4 + 6α) t² s⁴`,
/// `b3 = (8 + 12α) t³ s³`, `b4 = (4 + 6α) t⁴ s²`, `b5 = (2 − 2α + 4αt) t³ s`,
/// `b6 = (1 − α + αt²) t²`.
fn paper_alpha(a: &Q) -> Vec<Poly> {
    let one = Q::one();
    let z = Q::zero();
    let mono = |c: Poly, ta: usize, sb: usize| &c * &monomial(Q::one(), ta, sb);
    vec![
        mono(Poly::lin(&[one.clone(), qi(-2) * a, a.clone()]), 0, 2),
        mono(Poly::lin(&[qi(2) + qi(2) * a, qi(-4) * a]), 1, 3),
        mono(Poly::constant(qi(4) + qi(6) * a), 2, 4),
        mono(Poly::constant(qi(8) + qi(12) * a), 3, 3),
        mono(Poly::constant(qi(4) + qi(6) * a), 4, 2),
        mono(Poly::lin(&[qi(2) - qi(2) * a, qi(4) * a]), 3, 1),
        mono(Poly::lin(&[&one - a, z, a.clone()]), 2, 0),
    ]
}

/// Definition 3 (SPEC §3):
/// `c0 = (1 − 2βt + βt²) s⁴`, `c1 = (4 + 2β − 6βt) t s⁴`, `c2 = (10 + 5β) t² s⁴`,
/// `c3 = 20 t³ s³`, `c4 = (10 + 5β) t⁴ s²`, `c5 = (4 − 4β + 6βt) t⁴ s`, `c6 = (1 − β + βt²) t⁴`.
fn paper_beta(b: &Q) -> Vec<Poly> {
    let one = Q::one();
    let z = Q::zero();
    let mono = |c: Poly, ta: usize, sb: usize| &c * &monomial(Q::one(), ta, sb);
    vec![
        mono(Poly::lin(&[one.clone(), qi(-2) * b, b.clone()]), 0, 4),
        mono(Poly::lin(&[qi(4) + qi(2) * b, qi(-6) * b]), 1, 4),
        mono(Poly::constant(qi(10) + qi(5) * b), 2, 4),
        mono(Poly::constant(qi(20)), 3, 3),
        mono(Poly::constant(qi(10) + qi(5) * b), 4, 2),
        mono(Poly::lin(&[qi(4) - qi(4) * b, qi(6) * b]), 4, 1),
        mono(Poly::lin(&[&one - b, z, b.clone()]), 4, 0),
    ]
}

/// Rows 0..=3 of `M(α)` from SPEC §2, rows 4..=6 by `row_{6−i}[6−j] = row_i[j]`.
fn paper_m(a: &Q) -> Vec<Vec<Q>> {
    let z = Q::zero;
    let top = vec![
        vec![
            Q::one(),
            (qi(4) - qi(2) * a) / qi(6),
            (qi(6) - qi(5) * a) / qi(15),
            (qi(4) - qi(4) * a) / qi(20),
            (Q::one() - a) / qi(15),
            z(),
            z(),
        ],
        vec![
            z(),
            (qi(2) + qi(2) * a) / qi(6),
            q(4, 15),
            (qi(2) - qi(2) * a) / qi(20),
            z(),
            z(),
            z(),
        ],
        vec![z(), z(), (qi(4) + qi(6) * a) / qi(15), z(), z(), z(), z()],
        vec![z(), z(), z(), (qi(8) + qi(12) * a) / qi(20), z(), z(), z()],
    ];
    mirror_rows(top)
}

/// Rows 0..=3 of `N(β)` from SPEC §3, rows 4..=6 mirrored.
fn paper_n(b: &Q) -> Vec<Vec<Q>> {
    let z = Q::zero;
    let top = vec![
        vec![
            Q::one(),
            (qi(2) - qi(2) * b) / qi(6),
            (Q::one() - b) / qi(15),
            z(),
            z(),
            z(),
            z(),
        ],
        vec![
            z(),
            (qi(4) + qi(2) * b) / qi(6),
            (qi(4) - qi(4) * b) / qi(15),
            z(),
            z(),
            z(),
            z(),
        ],
        vec![z(), z(), (qi(10) + qi(5) * b) / qi(15), z(), z(), z(), z()],
        vec![z(), z(), z(), Q::one(), z(), z(), z()],
    ];
    mirror_rows(top)
}

fn mirror_rows(mut top: Vec<Vec<Q>>) -> Vec<Vec<Q>> {
    for i in 4..=6 {
        let row = (0..=6).map(|j| top[6 - i][6 - j].clone()).collect();
        top.push(row);
    }
    top
}

/// Parameters used for the sextic: the paper's range and admissible negative values.
const ALPHAS: [f64; 11] = [
    -0.666,
    -0.6,
    -0.5,
    -1.0 / 3.0,
    -0.1,
    0.0,
    0.25,
    0.5,
    0.7,
    0.9,
    1.0,
];
const BETAS: [f64; 11] = [
    -1.999,
    -1.75,
    -1.5,
    -1.0,
    -0.3,
    0.0,
    1.0 / 3.0,
    0.5,
    2.0 / 3.0,
    0.9,
    1.0,
];

/// `t` samples in `[0, 1]`: the ends, a dyadic grid, non-dyadic decimals and random doubles.
fn t_samples() -> Vec<f64> {
    let mut ts: Vec<f64> = (0..=32).map(|k| k as f64 / 32.0).collect();
    ts.extend([0.1, 0.3, 1.0 / 3.0, 0.7, 0.9, 1e-3, 0.999, 1e-9]);
    let mut rng = Rng(7);
    ts.extend((0..16).map(|_| rng.uniform(0.0, 1.0)));
    ts
}

// ---------------------------------------------------------------------------------------------
// Self-checks of the reference
// ---------------------------------------------------------------------------------------------

#[test]
fn reference_self_checks() {
    assert_eq!(f64_to_q(0.5), q(1, 2));
    assert_eq!(f64_to_q(-3.0), qi(-3));
    assert_eq!(f64_to_q(0.1), Q::from_float(0.1).expect("finite"));
    assert_eq!(
        f64_to_q(-2.5e-310),
        Q::from_float(-2.5e-310).expect("finite")
    );
    assert_eq!(f64_to_q(1e300), Q::from_float(1e300).expect("finite"));
    // Each classic basis has n+1 functions, sums to 1 and is symmetric, for every degree.
    for n in 1..=24 {
        for kind in [Kind::Bernstein, Kind::Said, Kind::Wang] {
            let b = classic(kind, n);
            assert_eq!(b.len(), n + 1, "{kind:?} n={n}");
            let sum = b.iter().fold(Poly::zero(), |a, p| &a + p);
            assert_eq!(sum, Poly::constant(Q::one()), "{kind:?} n={n}: sum");
            for i in 0..=n {
                assert_eq!(b[n - i], b[i].mirror(), "{kind:?} n={n} i={i}: symmetry");
                assert!(b[i].degree() <= n, "{kind:?} n={n} i={i}: degree");
            }
        }
    }
    // SPEC §1: the sextic lower halves.
    let t = Poly::t;
    let lower = |kind| classic(kind, 6)[..4].to_vec();
    let x = |c: i64, a: usize, b: usize| monomial(qi(c), a, b);
    assert_eq!(
        lower(Kind::Wang),
        [x(1, 0, 2), x(2, 1, 3), x(4, 2, 4), x(8, 3, 3)]
    );
    assert_eq!(
        lower(Kind::Said),
        [x(1, 0, 4), x(4, 1, 4), x(10, 2, 4), x(20, 3, 3)]
    );
    assert_eq!(
        lower(Kind::Bernstein),
        [x(1, 0, 6), x(6, 1, 5), x(15, 2, 4), x(20, 3, 3)]
    );
    // n ≤ 3: Wang = Said; n ≤ 2: both = Bernstein.
    for n in 1..=3 {
        assert_eq!(classic(Kind::Wang, n), classic(Kind::Said, n), "n={n}");
    }
    for n in 1..=2 {
        assert_eq!(classic(Kind::Said, n), classic(Kind::Bernstein, n), "n={n}");
    }
    assert_eq!(Poly::s().mirror(), t());
    // The conversion of the Bernstein basis is the identity.
    let id = matrix(&Fam::Classic(Kind::Bernstein), 7);
    for (i, row) in id.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            assert_eq!(*e, if i == j { Q::one() } else { Q::zero() });
        }
    }
    // Determinants.
    assert_eq!(det(&[vec![qi(2), qi(1)], vec![qi(1), qi(3)]]), qi(5));
    assert_eq!(det(&[vec![qi(0), qi(1)], vec![qi(1), qi(0)]]), qi(-1));
    assert_eq!(
        det(&[vec![q(1, 2), q(1, 3)], vec![q(1, 4), q(1, 5)]]),
        q(1, 10) - q(1, 12)
    );
}

/// SPEC §2–3: the typed definitions are the blends `(1−α)W + αS`, `(1−β)S + βB`, and the typed
/// matrices are what solving the change of basis gives; the determinants are the stated
/// closed forms. All exact.
#[test]
fn paper_definitions_are_the_blends() {
    for a in ALPHAS
        .iter()
        .map(|&a| f64_to_q(a))
        .chain([q(-2, 3), q(-1, 1), q(3, 7)])
    {
        let fam = Fam::Alpha(a.clone());
        assert_eq!(paper_alpha(&a), fam.polys(6), "alpha = {a}");
        let sum = paper_alpha(&a).iter().fold(Poly::zero(), |s, p| &s + p);
        assert_eq!(
            sum,
            Poly::constant(Q::one()),
            "alpha = {a}: partition of unity"
        );
        assert_eq!(paper_m(&a), matrix(&fam, 6), "M({a})");
        let expect = qi(4) * pow_q(&(&a + qi(1)), 2) * pow_q(&(qi(3) * &a + qi(2)), 3) / qi(10125);
        assert_eq!(det(&paper_m(&a)), expect, "det M({a})");
    }
    for b in BETAS
        .iter()
        .map(|&b| f64_to_q(b))
        .chain([q(-2, 1), q(-5, 3), q(3, 7)])
    {
        let fam = Fam::Beta(b.clone());
        assert_eq!(paper_beta(&b), fam.polys(6), "beta = {b}");
        assert_eq!(paper_n(&b), matrix(&fam, 6), "N({b})");
        assert_eq!(
            det(&paper_n(&b)),
            pow_q(&(&b + qi(2)), 4) / qi(81),
            "det N({b})"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// (a) Sextic bases against the typed polynomials
// ---------------------------------------------------------------------------------------------

/// Values within `16 ε · scale_i` and derivatives within `32 ε · dscale_i`, where
/// `scale_i = |1−α| |W_i(t)| + |α| |S_i(t)|` (resp. the derivative's term magnitudes); in
/// `f32` the same with `ε₃₂ = 2⁻²³` plus the rounding of `t` and `α` to `f32`, so `32 ε₃₂`.
#[test]
fn sextic_alpha_basis_against_definition_1() {
    let mut val = ErrorTracker::new("AlphaBasis::eval", 16.0, EPS);
    let mut fun = ErrorTracker::new("basis::alpha(6)", 16.0, EPS);
    let mut der = ErrorTracker::new("AlphaBasis::deriv", 32.0, EPS);
    let mut v32 = ErrorTracker::new("AlphaBasis::eval::<f32>", 32.0, f32::EPSILON as f64);
    for &a in &ALPHAS {
        let aq = f64_to_q(a);
        let paper = paper_alpha(&aq);
        let fam = Fam::Alpha(aq.clone());
        let b = AlphaBasis::new(a).expect("admissible");
        assert_eq!(b.alpha(), a);
        for &t in &t_samples() {
            let tq = f64_to_q(t);
            let exact = eval_all(&paper, &tq);
            let dexact = deriv_all(&paper, &tq);
            let scale = fam.value_scales(6, t);
            let dscale = fam.deriv_scales(6, t);
            let v: [f64; 7] = b.eval(t);
            let d: [f64; 7] = b.deriv(t);
            let mut out = [0.0; 7];
            basis::alpha(6, a, t, &mut out).expect("valid");
            let t32 = t as f32;
            let v32v: [f32; 7] = b.eval(t32);
            let exact32 = eval_all(&paper, &f32_to_q(t32));
            let s32 = fam.value_scales(6, t32 as f64);
            for i in 0..7 {
                let w = || format!("alpha={a} t={t} i={i}");
                val.check(v[i], &exact[i], scale[i], w);
                fun.check(out[i], &exact[i], scale[i], w);
                der.check(d[i], &dexact[i], dscale[i], w);
                v32.check(v32v[i] as f64, &exact32[i], s32[i], w);
            }
        }
    }
    for tr in [&val, &fun, &der, &v32] {
        tr.report();
    }
}

/// The single-monomial functions of Definitions 1 and 3 (`b2 = (4 + 6α) t²s⁴`,
/// `b3 = (8 + 12α) t³s³`, `b4`; `c2 = (10 + 5β) t²s⁴`, `c3 = 20 t³s³`, `c4`) have relative
/// accuracy `16 ε · |exact|` at every admissible parameter, also near the lower end where
/// `4 + 6α → 0` (a naive blend `(1−α)·W + α·S` loses up to ~250 ulp there).
#[test]
fn sextic_single_monomials_relative_accuracy() {
    let mut tr = ErrorTracker::new("b2..b4, c2..c4 (units eps*|exact|)", 16.0, EPS);
    let near_end = [-0.666, -0.6666, -0.66666, -1.999, -1.9999];
    for (k, &p) in ALPHAS.iter().chain(&BETAS).chain(&near_end).enumerate() {
        let is_alpha = k < ALPHAS.len() || (k >= ALPHAS.len() + BETAS.len() && p > -1.0);
        let pq = f64_to_q(p);
        let paper = if is_alpha {
            paper_alpha(&pq)
        } else {
            paper_beta(&pq)
        };
        for &t in &t_samples() {
            let tq = f64_to_q(t);
            let v: [f64; 7] = if is_alpha {
                AlphaBasis::new(p).expect("admissible").eval(t)
            } else {
                BetaBasis::new(p).expect("admissible").eval(t)
            };
            for i in 2..=4 {
                let e = paper[i].eval(&tq);
                tr.check(v[i], &e, q_to_f64(&e.abs()), || {
                    format!("p={p} t={t} i={i}")
                });
            }
        }
    }
    tr.report();
}

/// Same tolerances as the α test.
#[test]
fn sextic_beta_basis_against_definition_3() {
    let mut val = ErrorTracker::new("BetaBasis::eval", 16.0, EPS);
    let mut fun = ErrorTracker::new("basis::beta(6)", 16.0, EPS);
    let mut der = ErrorTracker::new("BetaBasis::deriv", 32.0, EPS);
    for &bv in &BETAS {
        let bq = f64_to_q(bv);
        let paper = paper_beta(&bq);
        let fam = Fam::Beta(bq.clone());
        let b = BetaBasis::new(bv).expect("admissible");
        assert_eq!(b.beta(), bv);
        for &t in &t_samples() {
            let tq = f64_to_q(t);
            let exact = eval_all(&paper, &tq);
            let dexact = deriv_all(&paper, &tq);
            let scale = fam.value_scales(6, t);
            let dscale = fam.deriv_scales(6, t);
            let v: [f64; 7] = b.eval(t);
            let d: [f64; 7] = b.deriv(t);
            let mut out = [0.0; 7];
            basis::beta(6, bv, t, &mut out).expect("valid");
            for i in 0..7 {
                let w = || format!("beta={bv} t={t} i={i}");
                val.check(v[i], &exact[i], scale[i], w);
                fun.check(out[i], &exact[i], scale[i], w);
                der.check(d[i], &dexact[i], dscale[i], w);
            }
        }
    }
    for tr in [&val, &fun, &der] {
        tr.report();
    }
}

// ---------------------------------------------------------------------------------------------
// (b) M(α), N(β) entry for entry
// ---------------------------------------------------------------------------------------------

/// Every entry within 2 ulp of the exact typed entry (`|err| ≤ 2 ε |exact|`), for every
/// parameter including negative ones where the blend cancels (e.g. `(4 + 6α)/15` at
/// `α = −0.666`), and exact zeros where the paper has zeros.
#[test]
fn sextic_matrices_entry_for_entry() {
    let deg = Degree::new(6);
    let mut rel = ErrorTracker::new("M/N entries (units of eps*|exact|)", 2.0, EPS);
    let cases: Vec<MatrixCase> = ALPHAS
        .iter()
        .map(|&a| {
            let m = AlphaBasis::new(a).expect("admissible").bernstein_matrix();
            (Family::Alpha(a), paper_m(&f64_to_q(a)), m, a)
        })
        .chain(BETAS.iter().map(|&b| {
            let m = BetaBasis::new(b).expect("admissible").bernstein_matrix();
            (Family::Beta(b), paper_n(&f64_to_q(b)), m, b)
        }))
        .collect();
    for (family, exact, m, p) in cases {
        let mut flat = [0.0; 49];
        basis::bernstein_matrix(family, 6, &mut flat).expect("valid");
        let fam = match family {
            Family::Alpha(a) => Fam::Alpha(f64_to_q(a)),
            _ => Fam::Beta(f64_to_q(p)),
        };
        let scale = deg.matrix_scale(&fam);
        for i in 0..7 {
            for j in 0..7 {
                assert_eq!(
                    flat[i * 7 + j],
                    m[i][j],
                    "{family:?} [{i}][{j}] flat vs array"
                );
                let w = || format!("{family:?} [{i}][{j}]");
                if exact[i][j].is_zero() && scale[i][j] == 0.0 {
                    assert_eq!(m[i][j], 0.0, "{}", w());
                } else {
                    rel.check(m[i][j], &exact[i][j], q_to_f64(&exact[i][j].abs()), w);
                }
            }
        }
    }
    rel.report();
}

// ---------------------------------------------------------------------------------------------
// (c) Degree n = 1..=24 against the closed forms
// ---------------------------------------------------------------------------------------------

/// Parameters spread over the admissible interval `(lo, 1]` of degree `n`: `0.97·lo` (near
/// the lower end), `lo/2`, 0, 0.6 and 1 when `lo` is finite, else a fixed set (for `n ≤ 3`
/// the α family does not depend on α, for `n ≤ 2` neither does β).
fn params(lo: f64) -> Vec<f64> {
    if lo.is_finite() {
        vec![lo * 0.97, lo / 2.0, 0.0, 0.6, 1.0]
    } else {
        vec![-3.0, -0.5, 0.4, 1.0, 2.5]
    }
}

fn families(n: usize) -> Vec<(Family, Fam)> {
    let mut v = vec![
        (Family::Bernstein, Fam::Classic(Kind::Bernstein)),
        (Family::SaidBall, Fam::Classic(Kind::Said)),
        (Family::WangBall, Fam::Classic(Kind::Wang)),
    ];
    for a in params(ballcurve::domain::alpha(n).lo_f64()) {
        v.push((Family::Alpha(a), Fam::Alpha(f64_to_q(a))));
    }
    for b in params(ballcurve::domain::beta(n).lo_f64()) {
        v.push((Family::Beta(b), Fam::Beta(f64_to_q(b))));
    }
    v
}

/// Values: `|err| ≤ 4(n+2) ε · scale_i`; derivatives `≤ 4(n+2) ε · dscale_i` (scale = term
/// magnitudes as above, so e.g. at `t` where a function is tiny but its terms are not, the
/// bound is relative to the terms). Matrix entries: `≤ 2 ε |exact|` (2 ulp relative).
#[test]
fn degree_n_bases_values_derivatives_and_matrices() {
    let mut rng = Rng(11);
    let mut val = ErrorTracker::new("degree-n values (units eps*scale/(n+2))", 4.0, EPS);
    let mut der = ErrorTracker::new("degree-n derivatives (units eps*scale/(n+2))", 4.0, EPS);
    let mut mat = ErrorTracker::new("degree-n matrices", 2.0, EPS);
    for n in 1..=24 {
        let deg = Degree::new(n);
        let mut ts: Vec<f64> = vec![0.0, 1.0, 0.5, 1.0 / 3.0];
        ts.extend((0..4).map(|_| rng.uniform(0.0, 1.0)));
        for (family, fam) in families(n) {
            let polys = deg.polys(&fam);
            let dpolys: Vec<Poly> = polys.iter().map(Poly::deriv).collect();
            let scaler = fam.scaler(n);
            let mut out = vec![0.0; n + 1];
            let mut dout = vec![0.0; n + 1];
            for &t in &ts {
                let tq = f64_to_q(t);
                basis::eval(family, n, t, &mut out).expect("valid");
                basis::deriv(family, n, t, &mut dout).expect("valid");
                match family {
                    Family::Bernstein => {
                        let mut o2 = vec![0.0; n + 1];
                        basis::bernstein(n, t, &mut o2).expect("valid");
                        assert_eq!(o2, out);
                    }
                    Family::SaidBall => {
                        let mut o2 = vec![0.0; n + 1];
                        basis::said_ball(n, t, &mut o2).expect("valid");
                        assert_eq!(o2, out);
                    }
                    Family::WangBall => {
                        let mut o2 = vec![0.0; n + 1];
                        basis::wang_ball(n, t, &mut o2).expect("valid");
                        assert_eq!(o2, out);
                    }
                    Family::Alpha(a) => {
                        let mut o2 = vec![0.0; n + 1];
                        basis::alpha(n, a, t, &mut o2).expect("valid");
                        assert_eq!(o2, out);
                    }
                    Family::Beta(b) => {
                        let mut o2 = vec![0.0; n + 1];
                        basis::beta(n, b, t, &mut o2).expect("valid");
                        assert_eq!(o2, out);
                    }
                }
                let k = (n + 2) as f64;
                let scale = scaler.values(t);
                let dscale = scaler.derivs(t);
                for i in 0..=n {
                    let w = || format!("{family:?} n={n} t={t} i={i}");
                    val.check(out[i], &polys[i].eval(&tq), scale[i] * k, w);
                    der.check(dout[i], &dpolys[i].eval(&tq), dscale[i] * k, w);
                }
            }
            let exact = deg.matrix(&fam);
            let scale = deg.matrix_scale(&fam);
            let mut m = vec![0.0; (n + 1) * (n + 1)];
            basis::bernstein_matrix(family, n, &mut m).expect("valid");
            for i in 0..=n {
                for j in 0..=n {
                    let e = &exact[i][j];
                    let w = || format!("{family:?} n={n} M[{i}][{j}]");
                    if e.is_zero() && scale[i][j] == 0.0 {
                        assert_eq!(m[i * (n + 1) + j], 0.0, "{}", w());
                    } else {
                        mat.check(m[i * (n + 1) + j], e, q_to_f64(&e.abs()), w);
                    }
                }
            }
        }
    }
    val.report();
    der.report();
    mat.report();
}

// ---------------------------------------------------------------------------------------------
// (d) Curve points (paper eq. 7 and 15 written out)
// ---------------------------------------------------------------------------------------------

/// Paper eq. 7: `V0 = P0`, `V1 = ((4−2α)P0 + (2+2α)P1)/6`,
/// `V2 = ((6−5α)P0 + 4P1 + (4+6α)P2 + (1−α)P6)/15`,
/// `V3 = ((4−4α)(P0+P6) + (2−2α)(P1+P5) + (8+12α)P3)/20`, `V4..V6` mirror.
fn eq7(p: &[QPoint], a: &Q) -> Vec<QPoint> {
    let lc = |terms: &[(Q, usize)], den: i64| -> QPoint {
        let pts: Vec<QPoint> = terms.iter().map(|(_, i)| p[*i].clone()).collect();
        let w: Vec<Q> = terms.iter().map(|(c, _)| c / qi(den)).collect();
        combine(&pts, &w)
    };
    let one = Q::one();
    let half = |r: usize| -> Vec<QPoint> {
        // r = 0: lower half as written; r = 6: mirrored indices.
        let ix = |i: usize| if r == 0 { i } else { 6 - i };
        vec![
            p[ix(0)].clone(),
            lc(&[(qi(4) - qi(2) * a, ix(0)), (qi(2) + qi(2) * a, ix(1))], 6),
            lc(
                &[
                    (qi(6) - qi(5) * a, ix(0)),
                    (qi(4), ix(1)),
                    (qi(4) + qi(6) * a, ix(2)),
                    (&one - a, ix(6)),
                ],
                15,
            ),
        ]
    };
    let v3 = lc(
        &[
            (qi(4) - qi(4) * a, 0),
            (qi(4) - qi(4) * a, 6),
            (qi(2) - qi(2) * a, 1),
            (qi(2) - qi(2) * a, 5),
            (qi(8) + qi(12) * a, 3),
        ],
        20,
    );
    let lo = half(0);
    let hi = half(6);
    vec![
        lo[0].clone(),
        lo[1].clone(),
        lo[2].clone(),
        v3,
        hi[2].clone(),
        hi[1].clone(),
        hi[0].clone(),
    ]
}

/// Paper eq. 15 (`V = Q·N(β)`): `V0 = Q0`, `V1 = ((2−2β)Q0 + (4+2β)Q1)/6`,
/// `V2 = ((1−β)Q0 + (4−4β)Q1 + (10+5β)Q2)/15`, `V3 = Q3`, `V4..V6` mirror.
fn eq15(p: &[QPoint], b: &Q) -> Vec<QPoint> {
    let lc = |terms: &[(Q, usize)], den: i64| -> QPoint {
        let pts: Vec<QPoint> = terms.iter().map(|(_, i)| p[*i].clone()).collect();
        let w: Vec<Q> = terms.iter().map(|(c, _)| c / qi(den)).collect();
        combine(&pts, &w)
    };
    let one = Q::one();
    let side = |ix: &dyn Fn(usize) -> usize| {
        (
            lc(&[(qi(2) - qi(2) * b, ix(0)), (qi(4) + qi(2) * b, ix(1))], 6),
            lc(
                &[
                    (&one - b, ix(0)),
                    (qi(4) - qi(4) * b, ix(1)),
                    (qi(10) + qi(5) * b, ix(2)),
                ],
                15,
            ),
        )
    };
    let (v1, v2) = side(&|i| i);
    let (v5, v4) = side(&|i| 6 - i);
    vec![p[0].clone(), v1, v2, p[3].clone(), v4, v5, p[6].clone()]
}

fn polygon2() -> [DVec2; 7] {
    [
        (0.1, 0.2),
        (1.3, 2.9),
        (2.05, -0.7),
        (3.3, 3.1),
        (4.7, 0.15),
        (5.5, 2.45),
        (6.9, -0.3),
    ]
    .map(|(x, y)| DVec2::new(x, y))
}

/// `to_bezier` within `8 ε · max|P|` of eq. 7/15 (each coordinate); `eval`, `eval_basis_sum`
/// within `32 ε · max|P|` and `deriv` within `256 ε · max|P|` of the exact `Σ P_i b_i(t)`;
/// `f32` (`Vec2`) `eval` within `64 ε₃₂ · max|P|`.
#[test]
fn sextic_curve_points_and_bezier_polygons() {
    let p = polygon2();
    let pq: Vec<QPoint> = p.iter().map(|&x| dvec2_q(x)).collect();
    let size = q_to_f64(&max_abs(&pq));
    let mut bez = ErrorTracker::new("to_bezier (units eps*max|P|)", 8.0, EPS);
    let mut pt = ErrorTracker::new("curve eval (units eps*max|P|)", 32.0, EPS);
    let mut ds = ErrorTracker::new("curve deriv (units eps*max|P|)", 256.0, EPS);
    let mut p32 = ErrorTracker::new(
        "f32 curve eval (units eps32*max|P|)",
        64.0,
        f32::EPSILON as f64,
    );
    let p32pts = p.map(|v| Vec2::new(v.x as f32, v.y as f32));
    let p32q: Vec<QPoint> = p32pts
        .iter()
        .map(|v| vec![f32_to_q(v.x), f32_to_q(v.y)])
        .collect();
    for (k, &param) in ALPHAS.iter().chain(BETAS.iter()).enumerate() {
        let is_alpha = k < ALPHAS.len();
        let aq = f64_to_q(param);
        let (polys, v_exact, v, c_eval): SexticCase = if is_alpha {
            let c = AlphaCurve::new(p, param).expect("admissible");
            assert_eq!(c.alpha(), param);
            (
                paper_alpha(&aq),
                eq7(&pq, &aq),
                c.to_bezier(),
                Box::new(move |t| [c.eval(t), c.eval_basis_sum(t), c.deriv(t)]),
            )
        } else {
            let c = BetaCurve::new(p, param).expect("admissible");
            assert_eq!(c.beta(), param);
            (
                paper_beta(&aq),
                eq15(&pq, &aq),
                c.to_bezier(),
                Box::new(move |t| [c.eval(t), c.eval_basis_sum(t), c.deriv(t)]),
            )
        };
        // The written-out equations are V = P·M exactly, and the Bézier curve of V is the curve.
        let fam = if is_alpha {
            Fam::Alpha(aq.clone())
        } else {
            Fam::Beta(aq.clone())
        };
        assert_eq!(
            v_exact,
            points_times_matrix(&pq, &matrix(&fam, 6)),
            "param {param}"
        );
        for j in 0..7 {
            for d in 0..2 {
                bez.check(v[j][d], &v_exact[j][d], size, || {
                    format!("param {param} V{j}[{d}]")
                });
            }
        }
        let bern = classic(Kind::Bernstein, 6);
        for &t in t_samples().iter().step_by(2) {
            let tq = f64_to_q(t);
            let exact = combine(&pq, &eval_all(&polys, &tq));
            let via_v = combine(&v_exact, &eval_all(&bern, &tq));
            assert_eq!(exact, via_v, "param {param} t={t}: Bézier of V = curve");
            let dexact = combine(&pq, &deriv_all(&polys, &tq));
            let [e, bs, d] = c_eval(t);
            for c in 0..2 {
                let w = || format!("param {param} t={t} coord {c}");
                pt.check(e[c], &exact[c], size, w);
                pt.check(bs[c], &exact[c], size, w);
                ds.check(d[c], &dexact[c], size, w);
            }
            // f32 curve, exact reference for the f32 inputs.
            let t32 = t as f32;
            let t32q = f32_to_q(t32);
            let e32 = if is_alpha {
                AlphaCurve::new(p32pts, param)
                    .expect("admissible")
                    .eval(t32)
            } else {
                BetaCurve::new(p32pts, param).expect("admissible").eval(t32)
            };
            let fam32 = if is_alpha {
                paper_alpha(&aq)
            } else {
                paper_beta(&aq)
            };
            let x32 = combine(&p32q, &eval_all(&fam32, &t32q));
            for c in 0..2 {
                p32.check(e32[c] as f64, &x32[c], size, || {
                    format!("f32 param {param} t={t}")
                });
            }
        }
    }
    // A 3-D polygon, one parameter each.
    let p3: [DVec3; 7] = core::array::from_fn(|i| {
        let x = i as f64;
        DVec3::new(x * 0.7 + 0.1, (x * 1.3).sin(), 1.0 / (x + 3.0))
    });
    let p3q: Vec<QPoint> = p3.iter().map(|&x| dvec3_q(x)).collect();
    let size3 = q_to_f64(&max_abs(&p3q));
    let a = f64_to_q(0.3);
    let b = f64_to_q(-1.2);
    let ca = AlphaCurve::new(p3, 0.3).expect("admissible");
    let cb = BetaCurve::new(p3, -1.2).expect("admissible");
    let (va, vb) = (eq7(&p3q, &a), eq15(&p3q, &b));
    for j in 0..7 {
        for d in 0..3 {
            bez.check(ca.to_bezier()[j][d], &va[j][d], size3, || {
                format!("3d alpha V{j}")
            });
            bez.check(cb.to_bezier()[j][d], &vb[j][d], size3, || {
                format!("3d beta V{j}")
            });
        }
    }
    for &t in &t_samples() {
        let tq = f64_to_q(t);
        let ea = combine(&p3q, &eval_all(&paper_alpha(&a), &tq));
        let eb = combine(&p3q, &eval_all(&paper_beta(&b), &tq));
        for d in 0..3 {
            pt.check(ca.eval(t)[d], &ea[d], size3, || format!("3d alpha t={t}"));
            pt.check(cb.eval(t)[d], &eb[d], size3, || format!("3d beta t={t}"));
        }
    }
    for tr in [&bez, &pt, &ds, &p32] {
        tr.report();
    }
}
