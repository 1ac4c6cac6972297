//! The documented error bounds of ACCURACY.md, enforced on a fixed-seed sample against the
//! exact reference of `crates/exact` (`ballcurve_exact::dyadic`, the same code `cargo xtask accuracy` runs on 10⁵
//! cases per row), and the reference itself checked exactly against the paper.

use ballcurve_exact::dyadic as exact;

use ballcurve::glam::DVec2;
use ballcurve::Family;
use exact::{
    basis_exact, case, measure, measure_case, next_down, next_up, reference, Dy, Path, DEGREES,
    FAMILIES,
};

/// Dyadic parameters of every kind the study draws.
const TS: [f64; 9] = [
    0.0,
    1.0,
    0.5,
    0.25,
    0.375,
    0.999_999_999_999_999_9,
    1e-300,
    5e-324,
    0.123_456_789,
];

fn sum(v: &[Dy]) -> Dy {
    v.iter().fold(Dy::zero(), |a, b| a.add(b))
}

#[test]
fn reference_is_a_partition_of_unity_and_symmetric() {
    for n in 1..=24 {
        for fam in [
            Family::Bernstein,
            Family::WangBall,
            Family::SaidBall,
            Family::Alpha(-0.3),
            Family::Alpha(0.7),
            Family::Beta(-1.5),
            Family::Beta(0.25),
        ] {
            for t in TS {
                let f = basis_exact(fam, n, t);
                assert_eq!(sum(&f), Dy::int(1), "{fam:?} n={n} t={t}: Σ fᵢ ≠ 1");
                // f_{n−i}(t) = f_i(1 − t), whenever 1 − t is an f64 (always for t ≥ 1/2).
                let u = 1.0 - t;
                if Dy::from_f64(u) == Dy::int(1).sub(&Dy::from_f64(t)) {
                    let g = basis_exact(fam, n, u);
                    for i in 0..=n {
                        assert_eq!(f[n - i], g[i], "{fam:?} n={n} t={t} i={i}: not symmetric");
                    }
                }
            }
        }
    }
}

/// `Σ cₖ tᵏ` exactly.
fn poly(coeffs: &[Dy], t: &Dy) -> Dy {
    coeffs
        .iter()
        .rev()
        .fold(Dy::zero(), |acc, c| acc.mul(t).add(c))
}

fn pow(x: &Dy, k: usize) -> Dy {
    (0..k).fold(Dy::int(1), |a, _| a.mul(x))
}

#[test]
fn reference_matches_the_papers_definitions_1_and_3() {
    // Definition 1 (corrected, SPEC §2) and Definition 3 (SPEC §3), exactly, at dyadic t and
    // parameters: each basis function written as (polynomial factor) · tᵃ · sᵇ.
    let d = Dy::from_f64;
    let i = Dy::int;
    for p in [0.0, 1.0, 0.5, -0.625, 0.3, -1.75] {
        let a = d(p);
        let alpha: [(Vec<Dy>, usize, usize); 7] = [
            (vec![i(1), i(-2).mul(&a), a.clone()], 0, 2),
            (vec![i(2).add(&i(2).mul(&a)), i(-4).mul(&a)], 1, 3),
            (vec![i(4).add(&i(6).mul(&a))], 2, 4),
            (vec![i(8).add(&i(12).mul(&a))], 3, 3),
            (vec![i(4).add(&i(6).mul(&a))], 4, 2),
            (vec![i(2).sub(&i(2).mul(&a)), i(4).mul(&a)], 3, 1),
            (vec![i(1).sub(&a), i(0), a.clone()], 2, 0),
        ];
        let beta: [(Vec<Dy>, usize, usize); 7] = [
            (vec![i(1), i(-2).mul(&a), a.clone()], 0, 4),
            (vec![i(4).add(&i(2).mul(&a)), i(-6).mul(&a)], 1, 4),
            (vec![i(10).add(&i(5).mul(&a))], 2, 4),
            (vec![i(20)], 3, 3),
            (vec![i(10).add(&i(5).mul(&a))], 4, 2),
            (vec![i(4).sub(&i(4).mul(&a)), i(6).mul(&a)], 4, 1),
            (vec![i(1).sub(&a), i(0), a.clone()], 4, 0),
        ];
        for t in TS {
            let td = d(t);
            let sd = i(1).sub(&td);
            for (fam, def) in [(Family::Alpha(p), &alpha), (Family::Beta(p), &beta)] {
                let f = basis_exact(fam, 6, t);
                for (k, (c, ta, sb)) in def.iter().enumerate() {
                    let want = poly(c, &td).mul(&pow(&td, *ta)).mul(&pow(&sd, *sb));
                    assert_eq!(f[k], want, "{fam:?} t={t}: function {k}");
                }
            }
        }
    }
}

#[test]
fn measure_counts_ulps() {
    // A result k ulps off is measured as k ulps: the bound checks below can fail.
    let pts = [DVec2::new(0.75, -3.0), DVec2::new(0.75, -3.0)];
    let ex = reference(Family::Bernstein, &pts, 0.5);
    let exact_pt = DVec2::new(0.75, -3.0);
    let m = measure(exact_pt, &ex, 3.0);
    assert_eq!((m.ulps_result, m.ulps_polygon), (0.0, 0.0));
    let mut x = 0.75;
    for _ in 0..5 {
        x = next_up(x);
    }
    let m = measure(DVec2::new(x, -3.0), &ex, 3.0);
    assert_eq!(m.ulps_result, 5.0);
    // 5 ulps of 0.75 (2⁻⁵³ each) in ulps of ‖P‖ = 3 (ε·3): 5·2⁻⁵³ / (3·2⁻⁵²)
    approx::assert_abs_diff_eq!(m.ulps_polygon, 5.0 / 6.0, epsilon = 1e-12);
    let m = measure(DVec2::new(next_down(0.75), f64::NAN), &ex, 3.0);
    assert!(m.ulps_polygon.is_infinite());
}

/// Cases per family and degree: small enough for a debug build in CI, and the seed is
/// fixed, so the sample is the same on every run.
const CASES: u64 = 1000;
const SEED: u64 = 0x5EED_2026;

/// One measurement: path, degree, case index, ulps of the polygon size (`None`: refused).
type Sample = (Path, usize, u64, Option<f64>);

#[test]
fn documented_bounds_hold_on_a_fixed_sample() {
    let mut worst: Vec<(Path, usize, f64)> = Vec::new();
    let jobs: Vec<(Family, usize)> = DEGREES
        .iter()
        .flat_map(|&n| FAMILIES.iter().map(move |&f| (f, n)))
        .collect();
    let results: Vec<Vec<Sample>> = std::thread::scope(|s| {
        let handles: Vec<_> = jobs
            .chunks(jobs.len().div_ceil(2))
            .map(|chunk| {
                s.spawn(move || {
                    let mut out = Vec::new();
                    for &(family, n) in chunk {
                        for i in 0..CASES {
                            let c = case(SEED, family, n, i);
                            for (p, m) in measure_case(&c) {
                                out.push((p, n, i, m.map(|m| m.ulps_polygon)));
                            }
                        }
                    }
                    out
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("worker panicked"))
            .collect()
    });
    let mut count = 0;
    for (p, n, i, m) in results.into_iter().flatten() {
        count += 1;
        let m = m.unwrap_or_else(|| panic!("{} refused valid case {i} at n={n}", p.name()));
        assert!(
            m <= p.bound(n),
            "{} n={n} case {i}: {m} ulps of ‖P‖∞ > documented bound {}",
            p.name(),
            p.bound(n)
        );
        match worst.iter_mut().find(|(q, k, _)| *q == p && *k == n) {
            Some(w) => w.2 = w.2.max(m),
            None => worst.push((p, n, m)),
        }
    }
    // Every path at every degree was measured.
    for p in Path::ALL {
        for n in DEGREES {
            let applies = FAMILIES.iter().any(|&f| p.applies(f, n));
            assert_eq!(
                applies,
                worst.iter().any(|(q, k, _)| *q == p && *k == n),
                "{} n={n}",
                p.name()
            );
        }
    }
    assert!(count > 5 * CASES as usize * DEGREES.len());
}
