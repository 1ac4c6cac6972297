//! The error policy (ACCURACY.md, "Error policy"), checked call by call, and random and
//! extreme inputs through the whole public API: no panic, the documented error for invalid
//! input, and finite results whenever the inputs are finite and in range.
//!
//! In range (the same definition as the fuzz targets, `fuzz/src/lib.rs`): coordinates
//! `|x| ≤ 1e100`, `|t| ≤ 16`, the shape parameter admissible and `|α|, |β| ≤ 10⁶`, degree
//! `1..=24`.

use ballcurve::algorithms;
use ballcurve::basis::{self, Classic, MAX_DEGREE};
use ballcurve::construction::{alpha_geometry, beta_geometry};
use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{
    convert, domain, eval, AlphaBasis, AlphaCurve, BetaBasis, BetaCurve, Construction, Curve,
    Error, Family,
};

// ---------------------------------------------------------------------------------------------
// The policy, call by call
// ---------------------------------------------------------------------------------------------

fn zigzag(n: usize) -> Vec<DVec2> {
    (0..=n)
        .map(|i| DVec2::new(i as f64, if i % 2 == 0 { 0.0 } else { 1.0 }))
        .collect()
}

fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// The smallest admissible `f64` of an interval with a finite lower end.
fn lowest_admissible(iv: domain::Interval) -> f64 {
    let mut x = iv.lo_f64();
    while !iv.contains(x) {
        x = next_up(x);
    }
    x
}

#[test]
fn constructors_validate_degree_length_parameter_and_finiteness() {
    // Degree: 1..=24 from the number of points.
    assert!(matches!(
        Curve::new(Family::Bernstein, &[] as &[DVec2]),
        Err(Error::Length { actual: 0, .. })
    ));
    assert!(matches!(
        Curve::new(Family::Bernstein, &zigzag(0)),
        Err(Error::Degree { degree: 0, .. })
    ));
    assert!(matches!(
        Curve::new(Family::Bernstein, &zigzag(25)),
        Err(Error::Degree { degree: 25, .. })
    ));
    assert!(Curve::new(Family::Bernstein, &zigzag(24)).is_ok());
    assert!(Curve::new(Family::Bernstein, &zigzag(1)).is_ok());

    // Non-finite control points, with the index of the first.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut p = zigzag(6);
        p[4].y = bad;
        assert!(matches!(
            Curve::new(Family::WangBall, &p),
            Err(Error::NonFinite { index: 4, .. })
        ));
        let a: [DVec2; 7] = p.clone().try_into().unwrap();
        assert!(matches!(
            AlphaCurve::new(a, 0.5),
            Err(Error::NonFinite { index: 4, .. })
        ));
        assert!(matches!(
            BetaCurve::new(a, 0.5),
            Err(Error::NonFinite { index: 4, .. })
        ));
        assert!(matches!(
            Curve::from_bezier(Family::SaidBall, &p),
            Err(Error::NonFinite { index: 4, .. })
        ));
    }

    // Shape parameters: exact interval ends, NaN and infinities refused.
    let p: [DVec2; 7] = zigzag(6).try_into().unwrap();
    let lo_a = lowest_admissible(domain::alpha(6));
    let lo_b = lowest_admissible(domain::beta(6));
    assert!(AlphaCurve::new(p, lo_a).is_ok());
    assert!(AlphaCurve::new(p, 1.0).is_ok());
    assert!(BetaCurve::new(p, lo_b).is_ok());
    assert!(BetaCurve::new(p, 1.0).is_ok());
    for bad in [
        next_down(lo_a),
        -2.0 / 3.0 - 1e-12,
        next_up(1.0),
        f64::NAN,
        f64::INFINITY,
    ] {
        assert!(
            matches!(
                AlphaCurve::new(p, bad),
                Err(Error::Parameter {
                    name: "alpha",
                    degree: 6,
                    ..
                })
            ),
            "alpha = {bad}"
        );
        assert!(AlphaBasis::new(bad).is_err());
    }
    for bad in [
        next_down(lo_b),
        -2.0,
        next_up(1.0),
        f64::NAN,
        f64::NEG_INFINITY,
    ] {
        assert!(
            matches!(
                BetaCurve::new(p, bad),
                Err(Error::Parameter { name: "beta", .. })
            ),
            "beta = {bad}"
        );
        assert!(BetaBasis::new(bad).is_err());
    }
    // Where the parameter has no effect every finite value is admissible, no non-finite one.
    assert!(Curve::new(Family::Alpha(1e300), &zigzag(3)).is_ok());
    assert!(Curve::new(Family::Beta(-1e300), &zigzag(2)).is_ok());
    assert!(Curve::new(Family::Alpha(f64::NAN), &zigzag(3)).is_err());
    assert!(Curve::new(Family::Beta(f64::INFINITY), &zigzag(2)).is_err());

    // Every error has a message naming the argument.
    let e = AlphaCurve::new(p, 2.0).unwrap_err().to_string();
    assert!(e.contains("alpha") && e.contains("2"), "{e}");
    let e = Curve::new(Family::Bernstein, &zigzag(30))
        .unwrap_err()
        .to_string();
    assert!(e.contains("degree") && e.contains("30"), "{e}");
}

#[test]
fn setters_validate_and_leave_the_curve_unchanged_on_error() {
    let p: [DVec2; 7] = zigzag(6).try_into().unwrap();
    let mut a = AlphaCurve::new(p, 0.25).unwrap();
    let before = a;
    assert!(a.set_alpha(-0.7).is_err());
    assert!(a.set_alpha(f64::NAN).is_err());
    assert_eq!(a, before);
    assert!(a.with_alpha(1.5).is_err());
    a.set_alpha(-0.5).unwrap();
    assert_eq!(a.alpha(), -0.5);
    let mut b = BetaCurve::new(p, 0.0).unwrap();
    let before = b;
    assert!(b.set_beta(-2.0).is_err());
    assert_eq!(b, before);
    let c = Curve::new(Family::Alpha(0.5), &zigzag(8)).unwrap();
    assert!(c.with_parameter(-0.3).is_err()); // (−8/27, 1] at n = 8
    assert!(c.with_parameter(-0.29).is_ok());
    // Classic families have no parameter: with_parameter keeps them as they are.
    let w = Curve::wang_ball(&zigzag(8)).unwrap();
    assert_eq!(w.with_parameter(123.0).unwrap().family(), Family::WangBall);
}

#[test]
fn evaluation_takes_any_t() {
    let c = Curve::new(Family::Alpha(0.5), &zigzag(6)).unwrap();
    let a = AlphaCurve::new(zigzag(6).try_into().unwrap(), 0.5).unwrap();
    // NaN in, NaN out, in every coordinate; no error, no panic.
    for p in [
        c.eval(f64::NAN),
        c.deriv(f64::NAN),
        c.eval_basis_sum(f64::NAN),
        a.eval(f64::NAN),
        c.construction(f64::NAN).point(),
    ] {
        assert!(p.x.is_nan() && p.y.is_nan(), "{p:?}");
    }
    // ±∞ gives non-finite values.
    for t in [f64::INFINITY, f64::NEG_INFINITY] {
        assert!(!c.eval(t).is_finite());
    }
    // Outside [0, 1] the polynomial is extrapolated: every path agrees.
    for t in [-1.0, 1.5, 2.0, -16.0, 16.0] {
        let h = c.eval(t);
        let s = c.eval_basis_sum(t);
        let d = eval::de_casteljau(c.bezier_points(), t).unwrap();
        let scale = h.abs().max_element().max(1.0);
        assert!(
            approx::abs_diff_eq!(h, s, epsilon = 1e-9 * scale),
            "t={t}: {h} vs {s}"
        );
        assert!(
            approx::abs_diff_eq!(h, d, epsilon = 1e-9 * scale),
            "t={t}: {h} vs {d}"
        );
    }
    // Basis values at any t, NaN for NaN.
    let mut out = [0.0; 7];
    basis::eval(Family::Beta(0.5), 6, f64::NAN, &mut out).unwrap();
    assert!(out.iter().all(|x| x.is_nan()));
    basis::eval(Family::Beta(0.5), 6, 3.0, &mut out).unwrap();
    approx::assert_abs_diff_eq!(out.iter().sum::<f64>(), 1.0, epsilon = 1e-9); // partition of unity everywhere
}

#[test]
fn split_and_transform_refuse_non_finite() {
    let c = Curve::new(Family::Beta(0.5), &zigzag(12)).unwrap();
    for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(c.split(t), Err(Error::Range { name: "t", .. })));
    }
    // Any finite t splits, also outside [0, 1]: the pieces are extrapolations.
    let (l, r) = c.split(2.0).unwrap();
    // Euclidean distance, relative to |c(2)| (at least 1).
    let tol = 1e-9 * c.eval(2.0).length().max(1.0);
    approx::assert_abs_diff_eq!(l.eval(1.0).distance(c.eval(2.0)), 0.0, epsilon = tol);
    approx::assert_abs_diff_eq!(r.eval(0.0).distance(c.eval(2.0)), 0.0, epsilon = tol);
    // A split whose pieces overflow is refused, not returned with infinities.
    let big: Vec<DVec2> = (0..=24)
        .map(|i| DVec2::splat(1e300 * (i as f64 - 12.0)))
        .collect();
    let b = Curve::bezier(&big).unwrap();
    assert!(matches!(b.split(1e10), Err(Error::NonFinite { .. })));
    // Transform results must be finite.
    assert!(matches!(
        c.transform(|p| p * 1e308 * 1e308),
        Err(Error::NonFinite { .. })
    ));
    assert!(c.transform(|p| p * 2.0 + DVec2::ONE).is_ok());
}

#[test]
fn slice_functions_validate_lengths_and_parameters() {
    let pts = zigzag(6);
    let mut out = vec![DVec2::ZERO; 6];
    assert!(matches!(
        convert::to_bezier(Family::Bernstein, &pts, &mut out),
        Err(Error::Length {
            name: "out",
            expected: 7,
            actual: 6
        })
    ));
    assert!(matches!(
        convert::from_bezier(Family::Alpha(5.0), &pts, &mut [DVec2::ZERO; 7]),
        Err(Error::Parameter { .. })
    ));
    let mut nanpts = pts.clone();
    nanpts[2].x = f64::NAN;
    // from_bezier checks finiteness; to_bezier and the eval functions propagate NaN.
    assert!(matches!(
        convert::from_bezier(Family::Bernstein, &nanpts, &mut [DVec2::ZERO; 7]),
        Err(Error::NonFinite { index: 2, .. })
    ));
    let mut v = [DVec2::ZERO; 7];
    convert::to_bezier(Family::Bernstein, &nanpts, &mut v).unwrap();
    assert!(v[2].x.is_nan());
    assert!(eval::horner(&nanpts, 0.5).unwrap().x.is_nan());
    assert!(eval::basis_sum(Family::WangBall, &nanpts, 0.5)
        .unwrap()
        .x
        .is_nan());
    for f in [
        eval::horner::<DVec2>,
        eval::de_casteljau,
        eval::horner_deriv,
    ] {
        assert!(matches!(f(&[], 0.5), Err(Error::Length { .. })));
        assert!(matches!(f(&zigzag(25), 0.5), Err(Error::Degree { .. })));
    }
    let mut m = [0.0; 48];
    assert!(matches!(
        basis::bernstein_matrix(Family::Bernstein, 6, &mut m),
        Err(Error::Length { expected: 49, .. })
    ));
    let mut b = [0.0; 7];
    assert!(matches!(
        basis::eval(Family::Alpha(0.0), 0, 0.5, &mut b),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        Construction::<DVec2, 28>::new(&zigzag(7), 0.5),
        Err(Error::Length { .. })
    ));
    assert!(Construction::<DVec2, 28>::new(&zigzag(6), 0.5).is_ok());
}

// ---------------------------------------------------------------------------------------------
// Random and extreme inputs
// ---------------------------------------------------------------------------------------------

/// SplitMix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, k: u64) -> u64 {
        self.next() % k
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Special values, raw bits, and `±u·10ᵏ` with `|k| ≤ 120`.
    fn float(&mut self) -> f64 {
        match self.below(16) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => -0.0,
            4 => f64::MAX,
            5 => -f64::MIN_POSITIVE,
            6 => f64::from_bits(1),
            7 => f64::from_bits(self.next()),
            _ => self.moderate(),
        }
    }
    fn moderate(&mut self) -> f64 {
        let k = self.below(241) as i32 - 120;
        let s = if self.next() & 1 == 0 { 1.0 } else { -1.0 };
        s * self.unit() * 10f64.powi(k)
    }
    fn coord(&mut self) -> f64 {
        match self.below(10) {
            0 => self.float(),
            1 => 1e6 + self.unit(),
            2..=4 => self.moderate(),
            _ => self.unit() * 2.0 - 1.0,
        }
    }
    fn t(&mut self) -> f64 {
        match self.below(10) {
            0 => 0.0,
            1 => 1.0,
            2 => 0.5,
            3 => self.unit() * 2f64.powi(-(self.below(60) as i32)),
            4 => 1.0 - self.unit() * 2f64.powi(-(self.below(60) as i32)),
            5 => (self.unit() - 0.5) * 40.0,
            6 => self.float(),
            _ => self.unit(),
        }
    }
    fn param(&mut self, alpha: bool, n: usize) -> f64 {
        let iv = if n > MAX_DEGREE {
            domain::Interval::ALL
        } else if alpha {
            domain::alpha(n)
        } else {
            domain::beta(n)
        };
        let lo = iv.lo_f64().max(-3.0);
        let hi = iv.hi_f64().min(3.0);
        match self.below(8) {
            0 => lo,
            1 => hi,
            2 => next_up(lo),
            3 => next_up(hi),
            4 => 0.0,
            5 => self.float(),
            _ => lo + (hi - lo) * self.unit(),
        }
    }
    fn family(&mut self, n: usize) -> Family {
        match self.below(5) {
            0 => Family::Bernstein,
            1 => Family::SaidBall,
            2 => Family::WangBall,
            3 => Family::Alpha(self.param(true, n)),
            _ => Family::Beta(self.param(false, n)),
        }
    }
}

fn in_range_pts(p: &[DVec2]) -> bool {
    p.iter()
        .all(|q| q.is_finite() && q.abs().max_element() <= 1e100)
}

fn in_range_t(t: f64) -> bool {
    t.is_finite() && t.abs() <= 16.0
}

fn in_range_family(f: Family, n: usize) -> bool {
    f.validate(n).is_ok() && f.parameter().is_none_or(|p| p.abs() <= 1e6)
}

#[track_caller]
fn finite(what: &str, ps: &[DVec2]) {
    assert!(
        ps.iter().all(|p| p.is_finite()),
        "{what}: non-finite result {ps:?}"
    );
}

/// The error a constructor must return for `points` in `family` (`None`: must succeed).
fn expected_error(family: Family, pts: &[DVec2]) -> Option<&'static str> {
    if pts.is_empty() {
        Some("length")
    } else if !(1..=MAX_DEGREE).contains(&(pts.len() - 1)) {
        Some("degree")
    } else if family.validate(pts.len() - 1).is_err() {
        Some("parameter")
    } else if pts.iter().any(|p| !p.is_finite()) {
        Some("non-finite")
    } else {
        None
    }
}

fn kind(e: &Error) -> &'static str {
    match e {
        Error::Length { .. } => "length",
        Error::Degree { .. } => "degree",
        Error::Parameter { .. } => "parameter",
        Error::NonFinite { .. } => "non-finite",
        Error::Range { .. } => "range",
        _ => "other",
    }
}

fn exercise_curve(rng: &mut Rng, c: &Curve<DVec2>) {
    let t = rng.t();
    let n = c.degree();
    let ok = in_range_pts(c.points()) && in_range_family(c.family(), n);
    let ok_t = ok && in_range_t(t);
    let vals = [
        c.eval(t),
        c.deriv(t),
        c.eval_basis_sum(t),
        c.reverse().eval(t),
        c.hodograph().eval(t),
        c.construction(t).point(),
    ];
    if ok {
        finite("bezier_points", c.bezier_points());
        finite("tangents", &[c.start_tangent(), c.end_tangent()]);
    }
    if ok_t {
        finite("eval/deriv/…", &vals);
    }
    match c.split(t) {
        Ok((l, r)) => {
            finite("split", l.points());
            finite("split", r.points());
        }
        Err(e) => assert!(
            !t.is_finite() || kind(&e) == "non-finite",
            "split({t}) refused with {e}"
        ),
    }
    let f = rng.family(n);
    match c.to_family(f) {
        Ok(k) => finite("to_family", k.points()),
        Err(e) => assert!(matches!(kind(&e), "parameter" | "non-finite"), "{e}"),
    }
    let p = rng.param(matches!(c.family(), Family::Alpha(_)), n);
    if let Ok(k) = c.with_parameter(p) {
        assert_eq!(k.points(), c.points());
    }
}

#[test]
fn random_and_extreme_inputs() {
    let mut rng = Rng(0x0B0B_5EED);
    let mut accepted = 0u32;
    // 8000 keeps a debug run short; `ROBUSTNESS_ITERS=200000 cargo test --release --test
    // robustness` is the long run (ACCURACY.md reports it).
    let iters: u32 = std::env::var("ROBUSTNESS_ITERS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(8000);
    for _ in 0..iters {
        let len = if rng.below(16) == 0 {
            rng.below(40) as usize
        } else {
            1 + rng.below(25) as usize
        };
        let n = len.wrapping_sub(1);
        let family = rng.family(n);
        let pts: Vec<DVec2> = (0..len)
            .map(|_| DVec2::new(rng.coord(), rng.coord()))
            .collect();
        let t = rng.t();
        let ok = (2..=25).contains(&len)
            && in_range_pts(&pts)
            && in_range_family(family, n)
            && in_range_t(t);

        // Constructors: the documented error, or a curve.
        match (Curve::new(family, &pts), expected_error(family, &pts)) {
            (Ok(c), None) => {
                accepted += 1;
                exercise_curve(&mut rng, &c);
            }
            (Err(e), Some(k)) => assert_eq!(kind(&e), k, "{family:?} {} points: {e}", len),
            (r, k) => panic!("{family:?}, {len} points: got {r:?}, expected {k:?}"),
        }
        if let Ok(c) = Curve::from_bezier(family, &pts) {
            exercise_curve(&mut rng, &c);
        }

        // Slice functions.
        for r in [
            eval::basis_sum(family, &pts, t),
            eval::de_casteljau(&pts, t),
            eval::horner(&pts, t),
            eval::horner_deriv(&pts, t),
        ] {
            match r {
                Ok(p) if ok => finite("eval::*", &[p]),
                Ok(_) => {}
                Err(e) => assert!(matches!(kind(&e), "length" | "degree" | "parameter"), "{e}"),
            }
        }
        let mut v = vec![DVec2::ZERO; len];
        if convert::to_bezier(family, &pts, &mut v).is_ok() && ok {
            finite("to_bezier", &v);
        }
        let _ = convert::from_bezier(family, &pts, &mut v);
        if let Ok(c) = Construction::<DVec2, 325>::new(&pts, t) {
            if ok {
                finite("construction", c.points());
            }
        }
        let mut out = vec![0.0; len];
        if basis::eval(family, n, t, &mut out).is_ok() && ok {
            assert!(out.iter().all(|x| x.is_finite()));
        }
        let _ = basis::deriv(family, n, t, &mut out);
        let mut m = vec![0.0; len * len];
        if basis::bernstein_matrix(family, n, &mut m).is_ok() {
            assert!(m.iter().all(|x| x.is_finite()));
        }

        // The native algorithms: evaluation, elevation, reduction.
        for r in [
            algorithms::eval_wang_ball(&pts, t),
            algorithms::eval_said_ball(&pts, t),
            algorithms::eval_native(family, &pts, t),
            algorithms::deriv_native(family, &pts, t),
        ] {
            match r {
                Ok(p) if ok => finite("algorithms::*", &[p]),
                Ok(_) => {}
                Err(e) => assert!(matches!(kind(&e), "length" | "degree" | "parameter"), "{e}"),
            }
        }
        let mut up = vec![DVec2::ZERO; len + 1];
        if algorithms::elevate(family, &pts, Family::Bernstein, &mut up).is_ok() && ok {
            finite("elevate", &up);
        }
        let mut down = vec![DVec2::ZERO; len.saturating_sub(1)];
        let _ = algorithms::reduce_best(family, &pts, Family::Bernstein, &mut down);

        // Sextic curves and their geometry.
        if len == 7 {
            let p: [DVec2; 7] = pts.clone().try_into().unwrap();
            let a = rng.param(true, 6);
            let b = rng.param(false, 6);
            let ok7 = in_range_pts(&pts) && in_range_t(t);
            let g = alpha_geometry(&p, a);
            let h = beta_geometry(&p, b);
            if ok7 && domain::alpha(6).contains(a) && domain::beta(6).contains(b) {
                finite("geometry", &[g.v1, g.v3, g.v5, h.v1, h.v2, h.v4, h.v5]);
            }
            if let Ok(c) = AlphaCurve::new(p, a) {
                let v = [c.eval(t), c.deriv(t), c.construction(t).point()];
                if ok7 {
                    finite("AlphaCurve", &v);
                }
                let _ = c.split(t);
            }
            if let Ok(c) = BetaCurve::new(p, b) {
                let v = [c.eval(t), c.deriv(t), c.hodograph().eval(t)];
                if ok7 {
                    finite("BetaCurve", &v);
                }
                let _ = c.split(t);
            }
        }
    }
    // The generator must produce plenty of valid curves, not only rejections.
    assert!(accepted > iters / 3, "only {accepted} valid curves");
}

#[test]
fn extreme_but_in_range_inputs_stay_finite() {
    // The corners of the in-range box: |x| = 1e100, |t| = 16, degree 24, parameters at the
    // ends of their intervals.
    let pts: Vec<DVec3> = (0..=24)
        .map(|i| {
            let s = if i % 2 == 0 { 1e100 } else { -1e100 };
            DVec3::new(s, -s, 1e100)
        })
        .collect();
    for n in [1, 2, 3, 6, 7, 12, 23, 24] {
        let ia = domain::alpha(n);
        let ib = domain::beta(n);
        let mut fams = vec![Family::Bernstein, Family::SaidBall, Family::WangBall];
        for iv_fam in [(ia, true), (ib, false)] {
            let (iv, alpha) = iv_fam;
            let lo = if iv.lo_f64().is_finite() {
                lowest_admissible(iv)
            } else {
                -1e6
            };
            for p in [
                lo,
                1.0,
                0.0,
                if iv.hi_f64().is_finite() { 1.0 } else { 1e6 },
            ] {
                fams.push(if alpha {
                    Family::Alpha(p)
                } else {
                    Family::Beta(p)
                });
            }
        }
        for f in fams {
            let c = Curve::new(f, &pts[..=n]).unwrap();
            for t in [-16.0, -1.0, 0.0, 0.5, 1.0, 2.0, 16.0] {
                for (what, p) in [
                    ("eval", c.eval(t)),
                    ("deriv", c.deriv(t)),
                    ("eval_basis_sum", c.eval_basis_sum(t)),
                    ("construction", c.construction(t).point()),
                ] {
                    assert!(p.is_finite(), "{f:?} n={n} t={t}: {what} = {p}");
                }
            }
        }
    }
    // The classic term tables at every supported degree (documented preconditions i ≤ n).
    for n in 1..=MAX_DEGREE {
        for i in 0..=n {
            for k in [Classic::Bernstein, Classic::SaidBall, Classic::WangBall] {
                let m = k.term(n, i);
                assert!(m.t_pow + m.s_pow <= n);
            }
        }
    }
}
