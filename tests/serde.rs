//! The `serde` impls (feature `serde`): the JSON shape, bit-for-bit round trips through
//! serde_json's shortest round-trip float formatting, and validation on reading exactly like
//! the constructors (the constructor's message, never an invalid value).

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{domain, AlphaCurve, BetaCurve, Curve, Family, Point, Scalar};
use ciborium::Value;
use proptest::prelude::*;
use serde::de::DeserializeOwned;

fn json<T: serde::Serialize>(x: &T) -> String {
    serde_json::to_string(x).unwrap()
}

fn read<T: DeserializeOwned>(s: &str) -> Result<T, String> {
    serde_json::from_str(s).map_err(|e| e.to_string())
}

/// Every coordinate's bits, degree and family (parameter bits) of a curve.
fn bits<P: Point>(c: &Curve<P>) -> (String, Option<u64>, Vec<u64>) {
    let f = c.family();
    let coords = c
        .points()
        .iter()
        .flat_map(|p| (0..P::DIM).map(move |k| p.coord(k).to_f64().to_bits()))
        .collect();
    (
        f.name().to_string(),
        f.parameter().map(f64::to_bits),
        coords,
    )
}

#[test]
fn the_json_shape() {
    let p = [DVec2::new(0.0, 0.5), DVec2::new(-1.25, 2.0)];
    assert_eq!(
        json(&Curve::bezier(&p).unwrap()),
        r#"{"family":"bernstein","points":[[0.0,0.5],[-1.25,2.0]]}"#
    );
    assert_eq!(
        json(&Curve::wang_ball(&p).unwrap()),
        r#"{"family":"wang-ball","points":[[0.0,0.5],[-1.25,2.0]]}"#
    );
    assert_eq!(
        json(&Curve::said_ball(&p).unwrap()),
        r#"{"family":"said-ball","points":[[0.0,0.5],[-1.25,2.0]]}"#
    );
    let c = Curve::new(Family::Alpha(0.25), &p).unwrap();
    assert_eq!(
        json(&c),
        r#"{"family":"alpha","parameter":0.25,"points":[[0.0,0.5],[-1.25,2.0]]}"#
    );
    let p3 = [DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, 5.0, 6.5)];
    assert_eq!(
        json(&Curve::new(Family::Beta(-1.5), &p3).unwrap()),
        r#"{"family":"beta","parameter":-1.5,"points":[[1.0,2.0,3.0],[4.0,5.0,6.5]]}"#
    );
    // One-dimensional points are bare numbers.
    assert_eq!(
        json(&Curve::bezier(&[1.0, 2.0, 0.5]).unwrap()),
        r#"{"family":"bernstein","points":[1.0,2.0,0.5]}"#
    );
    // The sextic types: the same object as their Curve, so either type reads it.
    let q: [DVec2; 7] = core::array::from_fn(|i| DVec2::new(i as f64, (i * i) as f64));
    let a = AlphaCurve::new(q, 0.5).unwrap();
    assert_eq!(json(&a), json(&a.to_curve()));
    assert!(json(&a).starts_with(r#"{"family":"alpha","parameter":0.5,"points":[[0.0,0.0],"#));
    let b = BetaCurve::new(q, -1.0).unwrap();
    assert_eq!(json(&b), json(&b.to_curve()));
    assert_eq!(read::<Curve<DVec2>>(&json(&b)).unwrap(), b.to_curve());
    assert_eq!(read::<BetaCurve<DVec2>>(&json(&b.to_curve())).unwrap(), b);
    // A family alone.
    assert_eq!(json(&Family::SaidBall), r#"{"family":"said-ball"}"#);
    assert_eq!(
        json(&Family::Beta(0.75)),
        r#"{"family":"beta","parameter":0.75}"#
    );
    for f in [
        Family::Bernstein,
        Family::SaidBall,
        Family::WangBall,
        Family::Alpha(-0.5),
        Family::Beta(1.0),
    ] {
        assert_eq!(read::<Family>(&json(&f)).unwrap(), f);
    }
    // Reading: any field order, whitespace.
    let c2: Curve<DVec2> =
        read(r#"{ "points": [[0, 0.5], [-1.25, 2]], "parameter": 0.25, "family": "alpha" }"#)
            .unwrap();
    assert_eq!(c2, c);
}

/// Values at the edges of f64 formatting: shortest round-trip digits must read back exactly.
#[test]
fn edge_floats_round_trip_exactly() {
    let xs = [
        0.0,
        -0.0,
        5e-324,
        -2.2250738585072014e-308,
        2.225073858507201e-308, // largest subnormal
        f64::MAX,
        f64::MIN,
        0.1,
        1.0 / 3.0,
        2.0 / 3.0 - 1.0,
        9007199254740993.0, // 2^53 + 1 rounds to 2^53
        1e21,
        1e-7,
        123456789.12345679,
        // serde_json's default parser reads this one 1 ulp off (found by the property test
        // below): bit-exact reading needs its `float_roundtrip` feature.
        937.5245441013425,
    ];
    let pts: Vec<DVec2> = xs.windows(2).map(|w| DVec2::new(w[0], w[1])).collect();
    let c = Curve::new(Family::Beta(f64::from_bits(0.3f64.to_bits() + 1)), &pts).unwrap();
    let back: Curve<DVec2> = read(&json(&c)).unwrap();
    assert_eq!(bits(&back), bits(&c));
    assert_eq!(json(&back), json(&c));
}

/// The constructor's message for `Curve::new(family, points)`.
fn ctor_error<P: Point>(family: Family, points: &[P]) -> String {
    Curve::new(family, points).unwrap_err().to_string()
}

/// `result` is an error whose message begins with the constructor's message `want`
/// (serde_json appends the position).
fn assert_refused<T: core::fmt::Debug>(result: Result<T, String>, want: &str) {
    match result {
        Ok(v) => panic!("accepted {v:?}; expected the error {want:?}"),
        Err(e) => assert!(e.starts_with(want), "{e:?} does not start with {want:?}"),
    }
}

#[test]
fn parameters_are_validated_like_the_constructors() {
    let p7 = r#"[[0,0],[1,2],[2,0],[3,2],[4,0],[5,2],[6,0]]"#;
    let q: [DVec2; 7] = read(p7).unwrap();
    for (fam, x) in [
        ("alpha", 2.0),
        ("alpha", -0.7),
        ("beta", 1.5),
        ("beta", -2.0),
    ] {
        let s = format!(r#"{{"family":"{fam}","parameter":{x},"points":{p7}}}"#);
        let (f, want) = if fam == "alpha" {
            (
                Family::Alpha(x),
                AlphaCurve::new(q, x).unwrap_err().to_string(),
            )
        } else {
            (
                Family::Beta(x),
                BetaCurve::new(q, x).unwrap_err().to_string(),
            )
        };
        assert_eq!(want, ctor_error(f, &q));
        assert_refused(read::<Curve<DVec2>>(&s), &want);
        if fam == "alpha" {
            assert_refused(read::<AlphaCurve<DVec2>>(&s), &want);
        } else {
            assert_refused(read::<BetaCurve<DVec2>>(&s), &want);
        }
    }
    // The interval is the degree's: α = −0.9 is admissible at n = 8 only if domain says so.
    let p9: Vec<DVec2> = (0..9).map(|i| DVec2::new(i as f64, 0.0)).collect();
    let lo = domain::alpha(8).lo_f64();
    for x in [lo, lo - 0.01, lo + 0.01, 1.0, 1.0 + 1e-12] {
        let s = format!(
            r#"{{"family":"alpha","parameter":{x},"points":{}}}"#,
            json(&p9)
        );
        match Curve::new(Family::Alpha(x), &p9) {
            Ok(c) => assert_eq!(read::<Curve<DVec2>>(&s).unwrap(), c),
            Err(e) => assert_refused(read::<Curve<DVec2>>(&s), &e.to_string()),
        }
    }
}

#[test]
fn points_are_validated_like_the_constructors() {
    let two = r#"[[0,0],[1,1]]"#;
    // No points, one point (degree 0), 26 points (degree 25).
    let none: [DVec2; 0] = [];
    assert_refused(
        read::<Curve<DVec2>>(r#"{"family":"bernstein","points":[]}"#),
        &ctor_error(Family::Bernstein, &none),
    );
    assert_refused(
        read::<Curve<DVec2>>(r#"{"family":"bernstein","points":[[1,2]]}"#),
        &ctor_error(Family::Bernstein, &[DVec2::ONE]),
    );
    let many = vec![DVec2::ONE; 26];
    let s = format!(r#"{{"family":"said-ball","points":{}}}"#, json(&many));
    assert_refused(
        read::<Curve<DVec2>>(&s),
        &ctor_error(Family::SaidBall, &many),
    );
    let s = format!(
        r#"{{"family":"said-ball","points":{}}}"#,
        json(&&many[..25])
    );
    assert_eq!(read::<Curve<DVec2>>(&s).unwrap().degree(), 24);
    // The sextic types need exactly 7.
    for k in [0, 2, 6, 8, 30] {
        let s = format!(
            r#"{{"family":"alpha","parameter":0.5,"points":{}}}"#,
            json(&vec![DVec2::ONE; k])
        );
        assert_refused(
            read::<AlphaCurve<DVec2>>(&s),
            &format!("points has length {k}; expected 7"),
        );
    }
    // JSON has no NaN or ∞: null, strings, bare NaN/Infinity and overflowing numbers are
    // refused by the parser, before any curve exists.
    for bad in [
        "null",
        r#""1""#,
        r#""NaN""#,
        "NaN",
        "Infinity",
        "-Infinity",
        "1e999",
        "[]",
    ] {
        let s = format!(r#"{{"family":"bernstein","points":[[0,0],[1,{bad}]]}}"#);
        assert!(read::<Curve<DVec2>>(&s).is_err(), "{s}");
        let s = format!(r#"{{"family":"alpha","parameter":{bad},"points":{two}}}"#);
        assert!(read::<Curve<DVec2>>(&s).is_err(), "{s}");
    }
    // Mixed dimensions: every point must have the point type's arity.
    for pts in [
        r#"[[0,0],[1,2,3]]"#,
        r#"[[0,0],[1]]"#,
        r#"[[0,0],3]"#,
        r#"[0,1]"#,
    ] {
        let s = format!(r#"{{"family":"bernstein","points":{pts}}}"#);
        assert!(read::<Curve<DVec2>>(&s).is_err(), "{s}");
    }
    assert!(read::<Curve<DVec3>>(&format!(r#"{{"family":"bernstein","points":{two}}}"#)).is_err());
    assert!(read::<Curve<f64>>(&format!(r#"{{"family":"bernstein","points":{two}}}"#)).is_err());
}

/// The message of a CBOR value's error (its `Display` is `Debug`).
fn cbor_message(e: ciborium::value::Error) -> String {
    let ciborium::value::Error::Custom(m) = e;
    m
}

/// A format that carries NaN and ∞ (CBOR): the constructor's finiteness checks.
#[test]
fn non_finite_values_are_refused_with_the_constructors_message() {
    let cbor = |family: &str, parameter: Option<f64>, pts: &[[f64; 2]]| {
        let mut m = vec![(Value::Text("family".into()), Value::Text(family.into()))];
        if let Some(p) = parameter {
            m.push((Value::Text("parameter".into()), Value::Float(p)));
        }
        let pts = pts
            .iter()
            .map(|p| Value::Array(p.iter().map(|x| Value::Float(*x)).collect()))
            .collect();
        m.push((Value::Text("points".into()), Value::Array(pts)));
        Value::Map(m)
    };
    let q = [
        [0.0, 0.0],
        [1.0, 2.0],
        [2.0, 0.0],
        [3.0, 2.0],
        [4.0, 0.0],
        [5.0, 2.0],
        [6.0, 0.0],
    ];
    let dq = q.map(DVec2::from);
    let ok = cbor("alpha", Some(0.5), &q)
        .deserialized::<AlphaCurve<DVec2>>()
        .unwrap();
    assert_eq!(ok, AlphaCurve::new(dq, 0.5).unwrap());
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let want = AlphaCurve::new(dq, x).unwrap_err().to_string();
        let got = cbor("alpha", Some(x), &q).deserialized::<AlphaCurve<DVec2>>();
        assert_refused(got.map_err(cbor_message), &want);
        let got = cbor("alpha", Some(x), &q).deserialized::<Curve<DVec2>>();
        assert_refused(got.map_err(cbor_message), &want);
        let mut bad = q;
        bad[3][1] = x;
        let want = AlphaCurve::new(bad.map(DVec2::from), 0.5)
            .unwrap_err()
            .to_string();
        assert_eq!(
            want,
            "points[3] is not finite (NaN or infinite); all entries must be finite"
        );
        for v in [
            cbor("alpha", Some(0.5), &bad)
                .deserialized::<AlphaCurve<DVec2>>()
                .map(|c| c.to_curve()),
            cbor("alpha", Some(0.5), &bad).deserialized::<Curve<DVec2>>(),
        ] {
            assert_refused(v.map_err(cbor_message), &want);
        }
        let got = cbor("beta", Some(0.5), &bad).deserialized::<BetaCurve<DVec2>>();
        assert_refused(got.map_err(cbor_message), &want);
    }
}

#[test]
fn families_and_fields_are_checked() {
    let two = r#"[[0,0],[1,1]]"#;
    let err = |s: String| read::<Curve<DVec2>>(&s).unwrap_err();
    assert!(err(format!(r#"{{"family":"bezier","points":{two}}}"#))
        .contains("unknown variant `bezier`"));
    assert!(err(format!(r#"{{"family":"alpha","points":{two}}}"#))
        .starts_with("family alpha needs a `parameter` field"));
    assert!(err(format!(
        r#"{{"family":"bernstein","parameter":0.5,"points":{two}}}"#
    ))
    .starts_with("family bernstein has no shape parameter"));
    // `"parameter": null` is the field absent.
    let s = format!(r#"{{"family":"bernstein","parameter":null,"points":{two}}}"#);
    assert_eq!(
        read::<Curve<DVec2>>(&s).unwrap(),
        Curve::bezier(&[DVec2::ZERO, DVec2::ONE]).unwrap()
    );
    assert!(err(format!(
        r#"{{"family":"bernstein","points":{two},"bezier":{two}}}"#
    ))
    .contains("unknown field `bezier`"));
    assert!(err(r#"{"family":"bernstein"}"#.to_string()).contains("missing field `points`"));
    assert!(err(format!(r#"{{"points":{two}}}"#)).contains("missing field `family`"));
    // A sextic type reads only its own family.
    let p7 = json(&vec![DVec2::ONE; 7]);
    let s = format!(r#"{{"family":"beta","parameter":0.5,"points":{p7}}}"#);
    assert!(read::<AlphaCurve<DVec2>>(&s)
        .unwrap_err()
        .starts_with(r#"family = "beta" is not supported by AlphaCurve; allowed: "alpha""#));
    let s = format!(r#"{{"family":"said-ball","points":{p7}}}"#);
    assert!(read::<BetaCurve<DVec2>>(&s)
        .unwrap_err()
        .starts_with(r#"family = "said-ball" is not supported by BetaCurve; allowed: "beta""#));
    assert!(read::<BetaCurve<DVec2>>(&s.replace("said-ball", "beta")).is_err());
    // A Family alone: the same field rules, no degree (its parameter is checked by a curve).
    assert_eq!(
        read::<Family>(r#"{"family":"alpha","parameter":5}"#).unwrap(),
        Family::Alpha(5.0)
    );
    assert!(read::<Family>(r#"{"family":"alpha"}"#).is_err());
    assert!(read::<Family>(r#"{"family":"wang-ball","parameter":0}"#).is_err());
    assert!(read::<Family>(r#"{"family":"wang-ball","points":[]}"#).is_err());
}

/// A family with a parameter inside its interval for degree `n` (from `u ∈ [0, 1]`), or a
/// classic one.
fn family(kind: usize, n: usize, u: f64) -> Family {
    let pick = |i: domain::Interval| {
        // Unbounded ends (every parameter is admissible for n ≤ 3): ±1e9.
        let (lo, hi) = (i.lo_f64().max(-1e9), i.hi_f64().min(1e9));
        let x = lo + u * (hi - lo);
        if i.contains(x) {
            x
        } else {
            hi
        }
    };
    match kind {
        0 => Family::Bernstein,
        1 => Family::SaidBall,
        2 => Family::WangBall,
        3 => Family::Alpha(pick(domain::alpha(n))),
        _ => Family::Beta(pick(domain::beta(n))),
    }
}

/// Any finite f64 (every exponent, subnormals, ±0), or a short decimal.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>()
            .prop_map(f64::from_bits)
            .prop_filter("finite", |x| x.is_finite()),
        (-1000i32..1000).prop_map(|k| k as f64 / 8.0),
        -1e3..1e3f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Rust → JSON → Rust is bit for bit (every coordinate and the parameter), and writing
    /// the value read gives the same text.
    #[test]
    fn round_trip_bit_for_bit(kind in 0..5usize, n in 1..=24usize, u in 0.0..=1.0f64,
                              xs in prop::collection::vec(coordinate(), 3 * 25)) {
        let f = family(kind, n, u);
        let p2: Vec<DVec2> = (0..=n).map(|i| DVec2::new(xs[3 * i], xs[3 * i + 1])).collect();
        let p3: Vec<DVec3> = (0..=n).map(|i| DVec3::new(xs[3 * i], xs[3 * i + 1], xs[3 * i + 2])).collect();
        let c2 = Curve::new(f, &p2).unwrap();
        let s = json(&c2);
        let back: Curve<DVec2> = read(&s).unwrap();
        prop_assert_eq!(bits(&back), bits(&c2));
        prop_assert_eq!(json(&back), s);
        let c3 = Curve::new(f, &p3).unwrap();
        let back: Curve<DVec3> = read(&json(&c3)).unwrap();
        prop_assert_eq!(bits(&back), bits(&c3));
        let c1 = Curve::new(f, &xs[..=n]).unwrap();
        let back: Curve<f64> = read(&json(&c1)).unwrap();
        prop_assert_eq!(bits(&back), bits(&c1));
        // The sextic types.
        let q: [DVec2; 7] = core::array::from_fn(|i| p2[i % p2.len()]);
        let a = AlphaCurve::new(q, match family(3, 6, u) { Family::Alpha(x) => x, _ => unreachable!() }).unwrap();
        let back: AlphaCurve<DVec2> = read(&json(&a)).unwrap();
        prop_assert_eq!(bits(&back.to_curve()), bits(&a.to_curve()));
        let b = BetaCurve::new(q, match family(4, 6, u) { Family::Beta(x) => x, _ => unreachable!() }).unwrap();
        let back: BetaCurve<DVec2> = read(&json(&b)).unwrap();
        prop_assert_eq!(bits(&back.to_curve()), bits(&b.to_curve()));
    }
}
