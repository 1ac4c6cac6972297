//! Basis functions, conversion matrices, the sextic basis types, admissible intervals,
//! exact rationals and error messages: `ballcurve::{basis, domain, AlphaBasis, BetaBasis,
//! Family, Error}`.
#![no_main]

use ballcurve::basis::{self, Classic, MAX_DEGREE, MAX_POINTS};
use ballcurve::domain::{self, Ratio};
use ballcurve::{AlphaBasis, BetaBasis, Family, Scalar};
use ballcurve_fuzz::{assert_finite_scalars, check_error, family_in_range, t_in_range, Input};
use libfuzzer_sys::fuzz_target;

fn run<S: Scalar>(inp: &mut Input, n: usize, family: Family, t: S) {
    let valid = family.validate(n).is_ok();
    if let Err(e) = family.validate(n) {
        check_error(&e);
    }
    let in_range = family_in_range::<S>(family, n) && t_in_range(t);
    // Output length: usually right, sometimes wrong.
    let len = if inp.byte() % 8 == 0 {
        inp.byte() as usize
    } else {
        n.wrapping_add(1).min(4096)
    };
    let mut out = vec![S::ZERO; len];
    type F<S> = fn(Family, usize, S, &mut [S]) -> Result<(), ballcurve::Error>;
    for (name, f) in [
        ("eval", basis::eval as F<S>),
        ("deriv", basis::deriv as F<S>),
    ] {
        match f(family, n, t, &mut out) {
            Ok(()) => {
                assert!(valid && out.len() == n + 1, "{name} accepted invalid input");
                if in_range {
                    assert_finite_scalars(name, &out);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    // The named shortcuts of the classic bases and families.
    let p = family.parameter().unwrap_or(0.0);
    let shortcuts = [
        basis::bernstein(n, t, &mut out),
        basis::said_ball(n, t, &mut out),
        basis::wang_ball(n, t, &mut out),
        basis::alpha(n, p, t, &mut out),
        basis::beta(n, p, t, &mut out),
    ];
    for r in shortcuts {
        if let Err(e) = r {
            check_error(&e);
        }
    }
    let mlen = if inp.byte() % 8 == 0 {
        inp.byte() as usize
    } else {
        n.saturating_add(1)
            .saturating_mul(n.saturating_add(1))
            .min(1 << 12)
    };
    let mut m = vec![0.0f64; mlen];
    match basis::bernstein_matrix(family, n, &mut m) {
        Ok(()) => assert_finite_scalars("bernstein_matrix", &m),
        Err(e) => check_error(&e),
    }
    // The helpers without a `Result`: total functions (NaN or `Monomial::ZERO` out of their
    // contract), so any degree, index and table length.
    // (Short of `usize::MAX`, a guard from before `eval_unchecked` saturated `n + 1`;
    // ACCURACY.md finding 4.)
    let nn = if inp.byte() % 4 == 0 {
        inp.u64() as usize
    } else {
        n
    }
    .min(usize::MAX - 1);
    let mut v = vec![S::ZERO; inp.byte() as usize % 40];
    family.eval_unchecked(nn, t, &mut v);
    family.deriv_unchecked(nn, t, &mut v);
    let i = if inp.byte() % 4 == 0 {
        inp.u64() as usize
    } else {
        inp.byte() as usize % (n.min(64) + 1)
    };
    // (Short of `usize::MAX`, a guard from before `Monomial::bernstein_coefficient(n, j)`
    // saturated `j + b`; ACCURACY.md finding 4.)
    let j = if inp.byte() % 4 == 0 {
        (inp.u64() >> 1) as usize
    } else {
        inp.byte() as usize % (n.min(64) + 1)
    };
    let e = family.bernstein_entry(nn, i, j);
    if valid && nn == n && i <= n && j <= n {
        assert!(e.is_finite(), "bernstein_entry({n}, {i}, {j}) = {e}");
    }
    let tp = vec![t; inp.byte() as usize % (MAX_POINTS + 2)];
    for k in [Classic::Bernstein, Classic::SaidBall, Classic::WangBall] {
        let mono = k.term(nn, i);
        if nn <= MAX_DEGREE && i <= nn {
            assert!(
                mono.t_pow + mono.s_pow <= nn,
                "{k:?} term({nn}, {i}) = {mono:?}"
            );
        }
        assert_eq!(mono.mirror().mirror(), mono);
        let c = mono.bernstein_coefficient(nn, j);
        if nn <= MAX_DEGREE && i <= nn && j <= nn {
            assert!(c.is_finite() && c >= 0.0, "{mono:?} coefficient {j}: {c}");
        }
        let _ = (mono.value(&tp, &tp), mono.derivative(&tp, &tp));
    }
    let _ = basis::check_degree(n).map_err(|e| check_error(&e));
    // The family's own accessors.
    let [(w0, _), (w1, _)] = family.blend();
    if let Some(p) = family.parameter() {
        assert!(w1.to_bits() == p.to_bits() || w1.is_nan());
        assert_eq!(family.with_parameter(p).name(), family.name());
    } else {
        assert_eq!((w0, w1), (1.0, 0.0));
        assert_eq!(family.with_parameter(inp.float()), family);
    }
}

fn sextic(inp: &mut Input, t: f64) {
    let a = inp.param(true, 6);
    match AlphaBasis::new(a) {
        Ok(b) => {
            assert!(domain::alpha(6).contains(a));
            let v: [f64; 7] = b.eval(t);
            let d: [f64; 7] = b.deriv(t);
            let f: [f32; 7] = b.eval(t as f32);
            let m = b.bernstein_matrix();
            assert_finite_scalars("AlphaBasis::bernstein_matrix", m.as_flattened());
            if t_in_range(t) && a.abs() <= 1e6 {
                assert_finite_scalars("AlphaBasis::eval", &v);
                assert_finite_scalars("AlphaBasis::deriv", &d);
            }
            if t_in_range(t as f32) && a.abs() <= 1e3 {
                assert_finite_scalars("AlphaBasis::eval f32", &f);
            }
            assert_eq!(b.alpha().to_bits(), a.to_bits());
            assert_eq!(b.family(), Family::Alpha(a));
        }
        Err(e) => check_error(&e),
    }
    let c = inp.param(false, 6);
    match BetaBasis::new(c) {
        Ok(b) => {
            assert!(domain::beta(6).contains(c));
            let v: [f64; 7] = b.eval(t);
            let d: [f64; 7] = b.deriv(t);
            let m = b.bernstein_matrix();
            assert_finite_scalars("BetaBasis::bernstein_matrix", m.as_flattened());
            if t_in_range(t) && c.abs() <= 1e6 {
                assert_finite_scalars("BetaBasis::eval", &v);
                assert_finite_scalars("BetaBasis::deriv", &d);
            }
            assert_eq!(b.beta().to_bits(), c.to_bits());
        }
        Err(e) => check_error(&e),
    }
}

fn intervals(inp: &mut Input) {
    // Any degree up to 62 (`domain::alpha`/`beta` still overflow from n = 63/64, ACCURACY.md
    // finding 4).
    let n = inp.byte() as usize % 63;
    let x = inp.float();
    for iv in [domain::alpha(n), domain::beta(n), domain::Interval::ALL] {
        let inside = iv.contains(x);
        if inside {
            assert!(x.is_finite());
            assert!(x >= iv.lo_f64() || iv.lo_f64().is_nan());
        }
        let _ = (iv.lo_closed(), iv.hi_closed(), iv.hi_f64(), iv.to_string());
    }
    // Exact rationals (the interval ends): any numerator, any positive denominator.
    let num = inp.u64() as i64;
    let den = inp.u64().max(1);
    let r = Ratio::new(num, den);
    assert!(r.den > 0, "{num}/{den} reduced to {r:?}");
    let _ = (r.to_f64(), r.to_string());
    let y = inp.float();
    if y.is_finite() {
        let _ = r.cmp_f64(y);
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    let n = inp.degree();
    let family = inp.family(n);
    let t = inp.t();
    match inp.byte() % 4 {
        0 => run::<f32>(&mut inp, n, family, t as f32),
        _ => run::<f64>(&mut inp, n, family, t),
    }
    sextic(&mut inp, t);
    intervals(&mut inp);
});
