//! Native side of the native ↔ wasm agreement check: evaluates a fixed-seed set of curves and
//! bases with the Rust API and writes inputs and outputs, every `f64` as its exact bit pattern,
//! to `target/agreement/native.json`. `wasm/test/agreement.test.mjs` feeds the same inputs to
//! the npm package and compares bit for bit (it runs this test first if the file is missing).
//!
//! The JSON mirrors the JavaScript API: `AlphaCurve`/`BetaCurve`/`Curve` constructors, `eval`,
//! `deriv`, `toBezier`, `construction`, `split`, and `basis`, `basisDeriv`, `basisMatrix`.

use std::fmt::Write as _;
use std::path::PathBuf;

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{basis, domain, AlphaCurve, BetaCurve, Curve, Family, Point};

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
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, k: u64) -> u64 {
        self.next() % k
    }
    fn coord(&mut self) -> f64 {
        match self.below(4) {
            0 => 1e6 + self.unit(),
            1 => (self.unit() - 0.5) * 10f64.powi(self.below(41) as i32 - 20),
            _ => self.unit() * 2.0 - 1.0,
        }
    }
    fn t(&mut self) -> f64 {
        match self.below(6) {
            0 => [0.0, 1.0, 0.5, -0.0][self.below(4) as usize],
            1 => self.unit() * 2f64.powi(-(self.below(50) as i32)),
            2 => 1.0 - self.unit() * 2f64.powi(-(self.below(50) as i32)),
            3 => (self.unit() - 0.5) * 8.0,
            _ => self.unit(),
        }
    }
}

fn hex(x: f64) -> String {
    format!("\"{:#018x}\"", x.to_bits())
}

fn list(xs: impl IntoIterator<Item = f64>) -> String {
    let v: Vec<String> = xs.into_iter().map(hex).collect();
    format!("[{}]", v.join(","))
}

fn flat<P: Point<Scalar = f64>>(ps: &[P]) -> Vec<f64> {
    ps.iter()
        .flat_map(|p| (0..P::DIM).map(move |k| p.coord(k)))
        .collect()
}

fn from_flat<P: Point<Scalar = f64>>(xs: &[f64]) -> Vec<P> {
    xs.chunks(P::DIM)
        .map(|c| {
            let mut p = P::ORIGIN;
            for (k, x) in c.iter().enumerate() {
                p.set_coord(k, *x);
            }
            p
        })
        .collect()
}

/// The outputs of one curve, as JSON fields.
/// `eval_many` / `deriv_many` of a curve (the batch kernel, which the wasm `evalMany` uses).
type Many<'a, P> = &'a dyn Fn(&[f64], &mut [P]) -> Result<(), ballcurve::Error>;

#[allow(clippy::too_many_arguments)]
fn curve_fields<P: Point<Scalar = f64>>(
    eval: impl Fn(f64) -> P,
    deriv: impl Fn(f64) -> P,
    eval_many: Many<'_, P>,
    deriv_many: Many<'_, P>,
    bezier: &[P],
    construction: &[P],
    split: Option<(Vec<P>, Vec<P>)>,
    ts: &[f64],
) -> String {
    let evals: Vec<String> = ts.iter().map(|&t| list(flat(&[eval(t)]))).collect();
    let derivs: Vec<String> = ts.iter().map(|&t| list(flat(&[deriv(t)]))).collect();
    let mut many = vec![P::ORIGIN; ts.len()];
    eval_many(ts, &mut many).unwrap();
    let eval_many = list(flat(&many));
    deriv_many(ts, &mut many).unwrap();
    let deriv_many = list(flat(&many));
    let split = match split {
        Some((l, r)) => format!("[{},{}]", list(flat(&l)), list(flat(&r))),
        None => "null".into(),
    };
    format!(
        "\"eval\":[{}],\"deriv\":[{}],\"evalMany\":{eval_many},\"derivMany\":{deriv_many},\
         \"bezier\":{},\"construction\":{},\"split\":{split}",
        evals.join(","),
        derivs.join(","),
        list(flat(bezier)),
        list(flat(construction)),
    )
}

fn case<P: Point<Scalar = f64>>(rng: &mut Rng, out: &mut String) -> usize {
    let fam = rng.below(7);
    let sextic = fam >= 5;
    let n = if sextic {
        6
    } else {
        1 + rng.below(24) as usize
    };
    let coords: Vec<f64> = (0..(n + 1) * P::DIM).map(|_| rng.coord()).collect();
    let pts: Vec<P> = from_flat(&coords);
    let ts: Vec<f64> = (0..8).map(|_| rng.t()).collect();
    let param = |rng: &mut Rng, iv: domain::Interval| {
        let lo = iv.lo_f64().max(-1.0);
        let hi = iv.hi_f64().min(1.0);
        let x = lo + (hi - lo) * rng.unit();
        if iv.contains(x) {
            x
        } else {
            hi
        }
    };
    let (kind, family) = match fam {
        0 => ("curve", Family::Bernstein),
        1 => ("curve", Family::SaidBall),
        2 => ("curve", Family::WangBall),
        3 => ("curve", Family::Alpha(param(rng, domain::alpha(n)))),
        4 => ("curve", Family::Beta(param(rng, domain::beta(n)))),
        5 => ("alpha", Family::Alpha(param(rng, domain::alpha(6)))),
        _ => ("beta", Family::Beta(param(rng, domain::beta(6)))),
    };
    let t0 = ts[0];
    let fields = match (kind, family) {
        ("alpha", Family::Alpha(a)) => {
            let c = AlphaCurve::new(pts.clone().try_into().unwrap(), a).unwrap();
            let s = c
                .split(t0)
                .ok()
                .map(|(l, r)| (l.points().to_vec(), r.points().to_vec()));
            curve_fields(
                |t| c.eval(t),
                |t| c.deriv(t),
                &|ts, out| c.eval_many(ts, out),
                &|ts, out| c.deriv_many(ts, out),
                &c.to_bezier(),
                c.construction(t0).points(),
                s,
                &ts,
            )
        }
        ("beta", Family::Beta(b)) => {
            let c = BetaCurve::new(pts.clone().try_into().unwrap(), b).unwrap();
            let s = c
                .split(t0)
                .ok()
                .map(|(l, r)| (l.points().to_vec(), r.points().to_vec()));
            curve_fields(
                |t| c.eval(t),
                |t| c.deriv(t),
                &|ts, out| c.eval_many(ts, out),
                &|ts, out| c.deriv_many(ts, out),
                &c.to_bezier(),
                c.construction(t0).points(),
                s,
                &ts,
            )
        }
        _ => {
            let c = Curve::new(family, &pts).unwrap();
            let s = c
                .split(t0)
                .ok()
                .map(|(l, r)| (l.points().to_vec(), r.points().to_vec()));
            curve_fields(
                |t| c.eval(t),
                |t| c.deriv(t),
                &|ts, out| c.eval_many(ts, out),
                &|ts, out| c.deriv_many(ts, out),
                c.bezier_points(),
                c.construction(t0).points(),
                s,
                &ts,
            )
        }
    };
    // The basis functions, derivatives and matrix of the same family and degree.
    let mut b = vec![0.0; n + 1];
    let mut values = Vec::new();
    let mut derivs = Vec::new();
    for &t in &ts {
        basis::eval(family, n, t, &mut b).unwrap();
        values.push(list(b.iter().copied()));
        basis::deriv(family, n, t, &mut b).unwrap();
        derivs.push(list(b.iter().copied()));
    }
    let mut m = vec![0.0; (n + 1) * (n + 1)];
    basis::bernstein_matrix(family, n, &mut m).unwrap();
    let param = family.parameter().map_or("null".into(), hex);
    write!(
        out,
        "{{\"kind\":\"{kind}\",\"family\":\"{}\",\"degree\":{n},\"param\":{param},\"dim\":{},\
         \"points\":{},\"ts\":{},{fields},\"basis\":[{}],\"basisDeriv\":[{}],\"matrix\":{}}}",
        family.name(),
        P::DIM,
        list(coords.iter().copied()),
        list(ts.iter().copied()),
        values.join(","),
        derivs.join(","),
        list(m.iter().copied()),
    )
    .unwrap();
    // Numbers written for this case (for the summary line of the Node test).
    (n + 1) * P::DIM
}

/// The output file (in the target directory, like the build).
fn output() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"));
    target.join("agreement").join("native.json")
}

const CASES: usize = 400;

#[test]
fn write_native_results_for_the_wasm_agreement_check() {
    let mut rng = Rng(0xA9EE_2026);
    let mut body = Vec::new();
    let mut numbers = 0;
    for i in 0..CASES {
        let mut s = String::new();
        numbers += if i % 2 == 0 {
            case::<DVec2>(&mut rng, &mut s)
        } else {
            case::<DVec3>(&mut rng, &mut s)
        };
        body.push(s);
    }
    let json = format!("{{\"cases\":[\n{}\n]}}\n", body.join(",\n"));
    // Every number in the file is a bit pattern that reads back to itself, and every result
    // is finite (the inputs are in range).
    for field in json.split('"').filter(|s| s.starts_with("0x")) {
        let bits = u64::from_str_radix(&field[2..], 16).expect("hex");
        assert!(f64::from_bits(bits).is_finite(), "non-finite value {field}");
    }
    assert!(numbers > CASES);
    let path = output();
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, json).unwrap();
}
