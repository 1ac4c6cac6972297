//! Tests of the bindings against hand-derived exact values (SPEC §2–3) and every error path.
//! Included by `node.rs` and `browser.rs`, so each runs in Node and in headless Chromium.

use ballcurve_wasm::{
    admissible_interval, alpha_basis, alpha_geometry, alpha_matrix, basis, basis_deriv,
    basis_matrix, beta_basis, beta_matrix, AlphaCurve, BetaCurve, Curve, Error, Samples,
};
use js_sys::Reflect;
use wasm_bindgen::convert::TryFromJsValue;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

/// A zig-zag polygon of 7 points in 2D with small integer coordinates.
const ZIGZAG: [f64; 14] = [0., 0., 1., 2., 2., 0., 3., 2., 4., 0., 5., 2., 6., 0.];

/// A `Float64Array` holding `v`.
fn arr(v: &[f64]) -> JsValue {
    js_sys::Float64Array::from(v).into()
}

fn fam(s: &str) -> JsValue {
    JsValue::from_str(s)
}

/// The thrown JavaScript value is a `RangeError` whose message contains `needle`.
fn assert_range<T: core::fmt::Debug>(r: Result<T, Error>, needle: &str) {
    assert_thrown::<js_sys::RangeError, T>(r, needle)
}

/// The thrown JavaScript value is a `TypeError` whose message contains `needle`.
fn assert_type<T: core::fmt::Debug>(r: Result<T, Error>, needle: &str) {
    assert_thrown::<js_sys::TypeError, T>(r, needle)
}

fn assert_thrown<E: JsCast, T: core::fmt::Debug>(r: Result<T, Error>, needle: &str) {
    let e = JsValue::from(r.expect_err("expected an error"));
    assert!(e.is_instance_of::<E>(), "wrong error class: {e:?}");
    let msg: String = e.unchecked_into::<js_sys::Error>().message().into();
    assert!(msg.contains(needle), "message {msg:?} lacks {needle:?}");
}

fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).expect("property")
}

#[wasm_bindgen_test]
fn alpha_basis_at_half_is_exact() {
    // t = s = 1/2, α = 1/2: b0 = (1 − α + α/4)/4 = 5/32, b1 = 2/16, b2 = (4 + 6α)/64 = 7/64,
    // b3 = (8 + 12α)/64 = 14/64; symmetric.
    let b = alpha_basis(0.5, 0.5).unwrap().to_vec();
    let want = [
        5. / 32.,
        1. / 8.,
        7. / 64.,
        14. / 64.,
        7. / 64.,
        1. / 8.,
        5. / 32.,
    ];
    assert_eq!(b, want);
}

#[wasm_bindgen_test]
fn beta_basis_at_half_is_exact() {
    // β = 1/2: c0 = (1 − β + β/4)/16 = 5/128, c1 = (4 − β)/32 = 7/64, c2 = (10 + 5β)/64,
    // c3 = 20/64.
    let c = beta_basis(0.5, 0.5).unwrap().to_vec();
    let want = [
        5. / 128.,
        7. / 64.,
        25. / 128.,
        5. / 16.,
        25. / 128.,
        7. / 64.,
        5. / 128.,
    ];
    assert_eq!(c, want);
}

#[wasm_bindgen_test]
fn matrices_match_spec() {
    // SPEC §2 row 0 of M(α) at α = 1/2: 1, (4−2α)/6, (6−5α)/15, (4−4α)/20, (1−α)/15, 0, 0.
    let m = alpha_matrix(0.5).unwrap().to_vec();
    let row0 = [1., 3. / 6., 3.5 / 15., 2. / 20., 0.5 / 15., 0., 0.];
    for (j, w) in row0.iter().enumerate() {
        assert!((m[j] - w).abs() <= 1e-16, "M[0][{j}] = {}", m[j]);
        // mirror: row 6, column 6 − j
        assert!((m[6 * 7 + 6 - j] - w).abs() <= 1e-16);
    }
    assert!((m[3 * 7 + 3] - 14. / 20.).abs() <= 1e-16);
    // N(1) is the identity (β = 1 is Bernstein).
    let n = beta_matrix(1.0).unwrap().to_vec();
    for i in 0..7 {
        for j in 0..7 {
            assert_eq!(n[i * 7 + j], if i == j { 1.0 } else { 0.0 });
        }
    }
    // basisMatrix("beta", 6, 0) row 1: 0, 4/6, 4/15, 0, …
    let n0 = basis_matrix(fam("beta"), 6.0, Some(0.0)).unwrap().to_vec();
    assert_eq!(n0.len(), 49);
    assert_eq!(n0[7 + 1], 4. / 6.);
    assert_eq!(n0[7 + 2], 4. / 15.);
}

#[wasm_bindgen_test]
fn general_basis_values() {
    assert_eq!(
        basis(fam("bernstein"), 2.0, 0.5, None).unwrap().to_vec(),
        [0.25, 0.5, 0.25]
    );
    // Wang-Ball degree 6 at 1/2: W0 = s² = 1/4.
    assert_eq!(
        basis(fam("wang-ball"), 6.0, 0.5, None).unwrap().to_vec()[0],
        0.25
    );
    // Said-Ball degree 6: S3 = 20 t³ s³ = 20/64.
    assert_eq!(
        basis(fam("said-ball"), 6.0, 0.5, None).unwrap().to_vec()[3],
        20. / 64.
    );
    // α family at degree 6 equals alphaBasis.
    assert_eq!(
        basis(fam("alpha"), 6.0, 0.5, Some(0.5)).unwrap().to_vec(),
        alpha_basis(0.5, 0.5).unwrap().to_vec()
    );
    // b0'(0) = −(2α + 2)
    assert_eq!(
        basis_deriv(fam("alpha"), 6.0, 0.0, Some(0.5))
            .unwrap()
            .to_vec()[0],
        -3.0
    );
}

#[wasm_bindgen_test]
fn alpha_curve_values() {
    let c = AlphaCurve::new(&arr(&ZIGZAG), 0.5).unwrap();
    assert_eq!((c.dim(), c.degree(), c.alpha()), (2, 6, 0.5));
    assert_eq!(c.points().to_vec(), ZIGZAG);
    assert_eq!(c.eval(0.0).unwrap().to_vec(), [0.0, 0.0]);
    assert_eq!(c.eval(1.0).unwrap().to_vec(), [6.0, 0.0]);
    // p(1/2) = Σ Pᵢ bᵢ(1/2) with the exact basis values above:
    // x = (1·4 + 2·3.5 + 3·7 + 4·3.5 + 5·4 + 6·5)/32 = 96/32 = 3,
    // y = 2·(4 + 7 + 4)/32 = 30/32.
    let p = c.eval(0.5).unwrap().to_vec();
    assert!(
        (p[0] - 3.0).abs() < 1e-14 && (p[1] - 30. / 32.).abs() < 1e-14,
        "{p:?}"
    );
    // p'(0) = (2α + 2)(P1 − P0) = 3·(1, 2)
    let d = c.deriv(0.0).unwrap().to_vec();
    assert!(
        (d[0] - 3.0).abs() < 1e-13 && (d[1] - 6.0).abs() < 1e-13,
        "{d:?}"
    );
    // V1 = ((4 − 2α)P0 + (2 + 2α)P1)/6 = (3·P0 + 3·P1)/6 = (1/2, 1)
    let v = c.to_bezier().to_vec();
    assert_eq!(v.len(), 14);
    assert!((v[2] - 0.5).abs() < 1e-15 && (v[3] - 1.0).abs() < 1e-15);
}

#[wasm_bindgen_test]
fn eval_many_equals_eval() {
    let c3: Vec<f64> = (0..21).map(|k| ((k * 7) % 5) as f64).collect();
    let c = BetaCurve::new(&arr(&c3), 0.25).unwrap();
    assert_eq!(c.dim(), 3);
    let ts: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0 - 0.1).collect();
    let many = c.eval_many(&arr(&ts)).unwrap().to_vec();
    let dmany = c.deriv_many(&arr(&ts)).unwrap().to_vec();
    assert_eq!(many.len(), ts.len() * 3);
    // evalMany runs the core's vectorised batch kernel, eval the scalar Horner scheme: equal
    // up to rounding relative to the Bézier polygon's size D (n·D for the derivative).
    let d = c
        .to_bezier()
        .to_vec()
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    for (k, t) in ts.iter().enumerate() {
        let (p, q) = (c.eval(*t).unwrap().to_vec(), c.deriv(*t).unwrap().to_vec());
        for i in 0..3 {
            assert!((many[3 * k + i] - p[i]).abs() <= 1e-14 * d, "evalMany[{k}]");
            assert!(
                (dmany[3 * k + i] - q[i]).abs() <= 6e-14 * d,
                "derivMany[{k}]"
            );
        }
    }
    assert_eq!(c.eval_many(&arr(&[])).unwrap().to_vec(), Vec::<f64>::new());
    // evalManyInto / derivManyInto write the same numbers into the caller's array.
    let out = js_sys::Float64Array::new_with_length(many.len() as u32);
    c.eval_many_into(&arr(&ts), &out).unwrap();
    assert_eq!(out.to_vec(), many);
    c.deriv_many_into(&arr(&ts), &out).unwrap();
    assert_eq!(out.to_vec(), dmany);
}

#[wasm_bindgen_test]
fn eval_many_into_errors_leave_out_unchanged() {
    let c = AlphaCurve::new(&arr(&ZIGZAG), 0.5).unwrap();
    let ts = arr(&[0.0, 0.5, 1.0]);
    for len in [0, 5, 7, 9] {
        let out = js_sys::Float64Array::from(vec![3.0; len].as_slice());
        assert_range(c.eval_many_into(&ts, &out), "out has length");
        assert_range(c.deriv_many_into(&ts, &out), "expected 6");
        assert!(out.to_vec().iter().all(|v| *v == 3.0));
    }
    let out = js_sys::Float64Array::from([3.0; 6].as_slice());
    assert_range(
        c.eval_many_into(&arr(&[0.0, f64::NAN, 1.0]), &out),
        "ts[1] is not finite",
    );
    assert_type(c.deriv_many_into(&JsValue::NULL, &out), "ts must be");
    assert!(out.to_vec().iter().all(|v| *v == 3.0));
    c.eval_many_into(&ts, &out).unwrap();
    assert_eq!(out.to_vec(), c.eval_many(&ts).unwrap().to_vec());
}

#[wasm_bindgen_test]
fn construction_and_split() {
    let c = AlphaCurve::new(&arr(&ZIGZAG), 1.0).unwrap();
    let tri = c.construction(0.5).unwrap().to_vec();
    assert_eq!(tri.len(), 28 * 2);
    assert_eq!(&tri[..14], c.to_bezier().to_vec().as_slice());
    assert_eq!(&tri[54..], c.eval(0.5).unwrap().to_vec().as_slice());
    let parts: Vec<AlphaCurve> = c
        .split(0.25)
        .unwrap()
        .iter()
        .map(|v| AlphaCurve::try_from_js_value(v).unwrap())
        .collect();
    assert_eq!(parts.len(), 2);
    let mid = c.eval(0.25).unwrap().to_vec();
    let (l, r) = (
        parts[0].eval(1.0).unwrap().to_vec(),
        parts[1].eval(0.0).unwrap().to_vec(),
    );
    for k in 0..2 {
        assert!((l[k] - mid[k]).abs() < 1e-12 && (r[k] - mid[k]).abs() < 1e-12);
    }
    assert_eq!(parts[0].alpha(), 1.0);
}

#[wasm_bindgen_test]
fn general_curve() {
    // The quadratic Bézier (0,0), (1,2), (2,0): p(1/2) = (1, 1).
    let mut c = Curve::new(fam("bernstein"), 2.0, &arr(&[0., 0., 1., 2., 2., 0.]), None).unwrap();
    assert_eq!(
        (c.family().as_str(), c.parameter(), c.degree()),
        ("bernstein", None, 2)
    );
    assert_eq!(c.eval(0.5).unwrap().to_vec(), [1.0, 1.0]);
    assert_eq!(c.construction(0.5).unwrap().to_vec().len(), 6 * 2);
    assert_type(c.set_parameter(0.5), "has no shape parameter");
    let mut a = Curve::new(fam("alpha"), 6.0, &arr(&ZIGZAG), Some(0.5)).unwrap();
    let sextic = AlphaCurve::new(&arr(&ZIGZAG), 0.5).unwrap();
    assert_eq!(
        a.eval(0.3).unwrap().to_vec(),
        sextic.eval(0.3).unwrap().to_vec()
    );
    a.set_parameter(0.0).unwrap();
    assert_eq!(a.parameter(), Some(0.0));
    assert_range(a.set_parameter(-0.7), "alpha = -0.7");
    assert_eq!(a.parameter(), Some(0.0));
    assert_eq!(a.split(0.5).unwrap().length(), 2);
}

#[wasm_bindgen_test]
fn intervals_and_geometry() {
    let i = admissible_interval(fam("alpha"), 6.0).unwrap();
    assert_eq!(get(&i, "text").as_string().unwrap(), "(-2/3, 1]");
    assert_eq!(get(&i, "lo").as_f64().unwrap(), -2.0 / 3.0);
    assert_eq!(get(&i, "hiClosed").as_bool(), Some(true));
    assert_eq!(get(&i, "loClosed").as_bool(), Some(false));
    let i3 = admissible_interval(fam("alpha"), 3.0).unwrap();
    assert_eq!(get(&i3, "lo").as_f64().unwrap(), f64::NEG_INFINITY);
    assert_eq!(
        get(&admissible_interval(fam("beta"), 6.0).unwrap(), "text")
            .as_string()
            .unwrap(),
        "(-2, 1]"
    );
    assert_type(
        admissible_interval(fam("said-ball"), 6.0),
        "has no shape parameter",
    );
    // α = 1/2: v1 = P0 + (1 + α)/3 (P1 − P0) = (1/2, 1)
    let g = alpha_geometry(&arr(&ZIGZAG), 0.5).unwrap();
    let v1: js_sys::Float64Array = get(&g, "v1").unchecked_into();
    assert_eq!(v1.to_vec(), [0.5, 1.0]);
}

#[wasm_bindgen_test]
fn every_error_path_throws_and_module_stays_usable() {
    assert_range(
        AlphaCurve::new(&arr(&ZIGZAG[..13]), 0.5),
        "points has length 13; expected 14",
    );
    let mut nan = ZIGZAG;
    nan[3] = f64::NAN;
    assert_range(AlphaCurve::new(&arr(&nan), 0.5), "points[3] is not finite");
    nan[3] = f64::INFINITY;
    assert_range(BetaCurve::new(&arr(&nan), 0.5), "points[3] is not finite");
    assert_range(
        AlphaCurve::new(&arr(&ZIGZAG), 1.5),
        "alpha = 1.5 is outside",
    );
    assert_range(AlphaCurve::new(&arr(&ZIGZAG), f64::NAN), "alpha = NaN");
    assert_range(BetaCurve::new(&arr(&ZIGZAG), -2.0), "beta = -2 is outside");
    let mut c = AlphaCurve::new(&arr(&ZIGZAG), 0.5).unwrap();
    assert_range(c.set_alpha(-0.7), "(-2/3");
    assert_eq!(c.alpha(), 0.5);
    assert_range(c.eval(f64::NAN), "t = NaN");
    assert_range(c.deriv(f64::INFINITY), "t = inf");
    assert_range(c.construction(f64::NAN), "t = NaN");
    assert_range(c.split(f64::NAN), "t = NaN");
    assert_range(
        c.eval_many(&arr(&[0.0, 0.5, f64::NAN])),
        "ts[2] is not finite",
    );
    assert_range(
        c.deriv_many(&arr(&[f64::NEG_INFINITY])),
        "ts[0] is not finite",
    );
    assert_range(alpha_basis(2.0, 0.5), "alpha = 2");
    assert_range(beta_basis(0.5, f64::NAN), "t = NaN");
    assert_range(alpha_matrix(-1.0), "alpha = -1");
    assert_range(beta_matrix(f64::INFINITY), "beta = inf");
    assert_range(basis(fam("bezier"), 3.0, 0.5, None), "family = \"bezier\"");
    assert_type(
        basis(JsValue::from_f64(3.0), 3.0, 0.5, None),
        "family must be a string",
    );
    assert_type(basis(fam("alpha"), 6.0, 0.5, None), "parameter is required");
    assert_type(
        basis(fam("bernstein"), 6.0, 0.5, Some(0.5)),
        "has no shape parameter",
    );
    for d in [0.0, 25.0, 2.5, -1.0, f64::NAN] {
        assert_range(
            basis(fam("bernstein"), d, 0.5, None),
            "allowed: an integer in 1..=24",
        );
        assert_range(
            Curve::new(fam("bernstein"), d, &arr(&[0.0; 4]), None),
            "degree",
        );
    }
    assert_range(basis_matrix(fam("beta"), 6.0, Some(-3.0)), "beta = -3");
    assert_range(
        Curve::new(fam("wang-ball"), 3.0, &arr(&[0.0; 7]), None),
        "expected 8",
    );
    assert_range(
        alpha_geometry(&arr(&ZIGZAG[..12]), 0.5),
        "points has length 12",
    );
    for bad in [
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::from_f64(14.0),
        "abc".into(),
    ] {
        assert_type(
            AlphaCurve::new(&bad, 0.5),
            "points must be a Float64Array or an array",
        );
        assert_type(
            c.eval_many(&bad),
            "ts must be a Float64Array or an array of numbers",
        );
    }
    // A plain array is accepted like a Float64Array.
    let plain: js_sys::Array = ZIGZAG.iter().map(|x| JsValue::from_f64(*x)).collect();
    assert_eq!(
        BetaCurve::new(&plain, 0.5).unwrap().points().to_vec(),
        BetaCurve::new(&arr(&ZIGZAG), 0.5)
            .unwrap()
            .points()
            .to_vec()
    );
    // Still usable after all of the above.
    assert_eq!(c.eval(1.0).unwrap().to_vec(), [6.0, 0.0]);
    c.set_alpha(1.0).unwrap();
    assert_eq!(c.alpha(), 1.0);
}

/// Finite test numbers: special values, both ends of the exponent range, the switch points
/// of JavaScript's exponent notation (1e21, 1e-7), and 3000 pseudo-random bit patterns
/// (xorshift64, all magnitudes).
fn message_numbers() -> Vec<f64> {
    let mut values = vec![
        0.0,
        -0.0,
        0.5,
        1.5,
        -7.0,
        24.5,
        25.0,
        0.1 + 0.2,
        1e-6,
        1e-7,
        123_456_789.0,
        1e20,
        1e21,
        1e22,
        1e300,
        -2.5e-300,
        f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
    ];
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    while values.len() < 3000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let v = f64::from_bits(x);
        if v.is_finite() {
            values.push(v);
        }
    }
    values
}

/// The wrapper writes the numbers in its messages with JavaScript's digits (no Rust float
/// formatting in the `.wasm`); the text is still exactly Rust's `{}`: the core's `Display`
/// for core errors, `degree = {d}` for the wrapper's own.
#[wasm_bindgen_test]
fn messages_write_numbers_exactly_as_rust_does() {
    for v in message_numbers() {
        if !(v.fract() == 0.0 && (1.0..=24.0).contains(&v)) {
            let e = Curve::new(fam("bernstein"), v, &arr(&[0.0; 4]), None).unwrap_err();
            let want = format!("degree = {v} is not supported; allowed: an integer in 1..=24");
            assert_eq!(e.to_string(), want);
        }
        let a = 1.0 + v.abs();
        if a > 1.0 && a.is_finite() {
            let e = AlphaCurve::new(&arr(&ZIGZAG), a).unwrap_err();
            let core = ballcurve::Error::Parameter {
                name: "alpha",
                value: a,
                degree: 6,
                interval: ballcurve::domain::alpha(6),
            };
            assert_eq!(e.to_string(), core.to_string());
            let thrown: String = JsValue::from(e)
                .unchecked_into::<js_sys::Error>()
                .message()
                .into();
            assert_eq!(thrown, core.to_string());
        }
        let b = -2.0 - v.abs();
        if b.is_finite() {
            let e = BetaCurve::new(&arr(&ZIGZAG), b).unwrap_err();
            let core = ballcurve::Error::Parameter {
                name: "beta",
                value: b,
                degree: 6,
                interval: ballcurve::domain::beta(6),
            };
            assert_eq!(e.to_string(), core.to_string());
        }
    }
    for (t, text) in [
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
        (f64::NEG_INFINITY, "-inf"),
    ] {
        let e = AlphaCurve::new(&arr(&ZIGZAG), 0.5)
            .unwrap()
            .eval(t)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("t = {text} is out of range; allowed: a finite number")
        );
    }
}

/// A copy of a view of the module's memory, made in JavaScript first: `to_vec` on the view
/// itself would allocate (and may grow the memory, detaching the view) before copying.
fn snapshot(v: &js_sys::Float64Array) -> Vec<f64> {
    js_sys::Float64Array::new(v).to_vec()
}

/// `Samples` in this engine: views of the module's memory, evaluation in place equal to
/// `evalMany` bit for bit in 2D and 3D, detached views after a memory growth, typed errors.
#[wasm_bindgen_test]
fn samples_evaluate_in_place_like_eval_many() {
    let c3: Vec<f64> = (0..21).map(|k| ((k * 7) % 5) as f64).collect();
    let ts: Vec<f64> = (0..5000).map(|k| (k as f64 * 0.37) % 1.2 - 0.1).collect();
    let beta = BetaCurve::new(&arr(&c3), 0.25).unwrap();
    let alpha = AlphaCurve::new(&arr(&ZIGZAG), 0.5).unwrap();
    for dim in [2.0, 3.0] {
        let mut s = Samples::new(ts.len() as f64, Some(dim)).unwrap();
        assert_eq!(s.dim(), dim as usize);
        assert!(snapshot(&s.points()).iter().all(|&v| v == 0.0));
        s.ts().copy_from(&ts);
        let (many, dmany) = if dim == 2.0 {
            alpha.eval_samples(&mut s).unwrap();
            let p = snapshot(&s.points());
            alpha.deriv_samples(&mut s).unwrap();
            (p, alpha.deriv_many(&arr(&ts)).unwrap().to_vec())
        } else {
            beta.eval_samples(&mut s).unwrap();
            let p = snapshot(&s.points());
            beta.deriv_samples(&mut s).unwrap();
            (p, beta.deriv_many(&arr(&ts)).unwrap().to_vec())
        };
        let want = if dim == 2.0 {
            alpha.eval_many(&arr(&ts)).unwrap().to_vec()
        } else {
            beta.eval_many(&arr(&ts)).unwrap().to_vec()
        };
        assert_eq!(many, want);
        assert_eq!(snapshot(&s.points()), dmany);
    }
    // A view made before the memory grows is detached; a fresh one sees the same numbers.
    let s = Samples::new(100.0, None).unwrap();
    let old = s.ts();
    old.copy_from(&ts[..100]);
    let big = Samples::new(4_000_000.0, None).unwrap();
    assert_eq!(old.length(), 0);
    assert_eq!(snapshot(&s.ts()), ts[..100].to_vec());
    drop(big);
    // Errors: bad length or dim, another dim than the curve's, a non-finite t.
    assert_range(Samples::new(-1.0, None), "length = -1 is out of range");
    assert_range(Samples::new(0.5, None), "length = 0.5 is out of range");
    assert_range(
        Samples::new(10.0, Some(1.0)),
        "dim = 1 is out of range; allowed: 2 or 3",
    );
    let mut s3 = Samples::new(4.0, Some(3.0)).unwrap();
    assert_range(
        alpha.eval_samples(&mut s3),
        "samples.dim = 3 is out of range",
    );
    let mut s2 = Samples::new(4.0, None).unwrap();
    s2.ts().copy_from(&[0.0, 0.5, f64::NAN, 1.0]);
    assert_range(alpha.eval_samples(&mut s2), "samples.ts[2] is not finite");
    assert_eq!(snapshot(&s2.points()), vec![0.0; 8]);
}
