//! The Rust half of the JSON round trip Rust → JSON → JavaScript → JSON → Rust
//! (`cargo xtask test`, step `json-roundtrip`; the JavaScript half is
//! `wasm/scripts/json-roundtrip.mjs`):
//!
//! ```sh
//! cargo run --features serde --example json_curves -- write rust.json   # curves → JSON
//! node wasm/scripts/json-roundtrip.mjs rust.json js.json               # → the npm package → JSON
//! cargo run --features serde --example json_curves -- check js.json     # bit for bit?
//! ```
//!
//! The curves: a fixed pseudo-random set of every family, degree 1..=24, 2D and 3D, with
//! coordinates of random bit patterns (every exponent, subnormals; no `-0`, which
//! `JSON.stringify` writes as `0`), plus sextic `AlphaCurve`s and `BetaCurve`s. `check`
//! regenerates the set and compares every coordinate and parameter bit for bit.

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{domain, AlphaCurve, BetaCurve, Curve, Family, Point, Scalar};
use proptest::prelude::Rng as _;
use proptest::test_runner::{RngAlgorithm, TestRng};
use serde::{Deserialize, Serialize};

/// The four lists, one per class and dimension the JavaScript side reads.
#[derive(Serialize, Deserialize, PartialEq, Debug)]
struct Set {
    curve2: Vec<Curve<DVec2>>,
    curve3: Vec<Curve<DVec3>>,
    alpha: Vec<AlphaCurve<DVec2>>,
    beta: Vec<BetaCurve<DVec3>>,
}

/// A fixed sequence of 64-bit values (proptest's deterministic ChaCha generator), and the
/// curves' numbers drawn from it.
struct Rng(TestRng);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// A finite, non-(−0) f64: a random bit pattern, or (one in four) a short decimal.
    fn coordinate(&mut self) -> f64 {
        loop {
            let bits = self.next();
            let x = if bits % 4 == 0 {
                ((bits >> 8) % 20001) as f64 / 100.0 - 100.0
            } else {
                f64::from_bits(bits)
            };
            if x.is_finite() && !(x == 0.0 && x.is_sign_negative()) {
                return x;
            }
        }
    }

    /// A point of `[0, 1)`.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A parameter inside `interval` (unbounded ends: ±1e6).
    fn parameter(&mut self, interval: domain::Interval) -> f64 {
        let (lo, hi) = (interval.lo_f64().max(-1e6), interval.hi_f64().min(1e6));
        let x = lo + self.unit() * (hi - lo);
        if interval.contains(x) {
            x
        } else {
            hi
        }
    }

    fn family(&mut self, n: usize) -> Family {
        match self.next() % 5 {
            0 => Family::Bernstein,
            1 => Family::SaidBall,
            2 => Family::WangBall,
            3 => Family::Alpha(self.parameter(domain::alpha(n))),
            _ => Family::Beta(self.parameter(domain::beta(n))),
        }
    }
}

/// The fixed set of curves.
fn curves() -> Set {
    let mut r = Rng(TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let mut set = Set {
        curve2: Vec::new(),
        curve3: Vec::new(),
        alpha: Vec::new(),
        beta: Vec::new(),
    };
    for k in 0..240 {
        let n = 1 + k % 24;
        let f = r.family(n);
        let p2: Vec<DVec2> = (0..=n)
            .map(|_| DVec2::new(r.coordinate(), r.coordinate()))
            .collect();
        set.curve2
            .push(Curve::new(f, &p2).expect("valid by construction"));
        let f = r.family(n);
        let p3: Vec<DVec3> = (0..=n)
            .map(|_| DVec3::new(r.coordinate(), r.coordinate(), r.coordinate()))
            .collect();
        set.curve3
            .push(Curve::new(f, &p3).expect("valid by construction"));
    }
    for _ in 0..40 {
        let a = r.parameter(domain::alpha(6));
        let p = core::array::from_fn(|_| DVec2::new(r.coordinate(), r.coordinate()));
        set.alpha
            .push(AlphaCurve::new(p, a).expect("valid by construction"));
        let b = r.parameter(domain::beta(6));
        let q =
            core::array::from_fn(|_| DVec3::new(r.coordinate(), r.coordinate(), r.coordinate()));
        set.beta
            .push(BetaCurve::new(q, b).expect("valid by construction"));
    }
    set
}

/// The family name, then every float of a curve as bits: parameter (if any), coordinates.
fn curve_bits<P: Point>(c: &Curve<P>) -> (&'static str, Vec<u64>) {
    let f = c.family();
    let coords = c
        .points()
        .iter()
        .flat_map(|p| (0..P::DIM).map(move |k| p.coord(k).to_f64()));
    let floats = f.parameter().into_iter().chain(coords);
    (f.name(), floats.map(f64::to_bits).collect())
}

/// [`curve_bits`] of every curve of the set, in order.
fn set_bits(s: &Set) -> Vec<(&'static str, Vec<u64>)> {
    let c2 = s.curve2.iter().map(curve_bits);
    let c3 = s.curve3.iter().map(curve_bits);
    let a = s.alpha.iter().map(|c| curve_bits(&c.to_curve()));
    let b = s.beta.iter().map(|c| curve_bits(&c.to_curve()));
    c2.chain(c3).chain(a).chain(b).collect()
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [cmd, path] if cmd == "write" => {
            let json = serde_json::to_string(&curves()).map_err(|e| e.to_string())?;
            std::fs::write(path, json).map_err(|e| format!("{path}: {e}"))?;
            println!("wrote {path}");
            Ok(())
        }
        [cmd, path] if cmd == "check" => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            let back: Set = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
            let (want, got) = (set_bits(&curves()), set_bits(&back));
            if want.len() != got.len() {
                return Err(format!(
                    "{path}: {} curves, expected {}",
                    got.len(),
                    want.len()
                ));
            }
            for (i, (w, g)) in want.iter().zip(&got).enumerate() {
                if w != g {
                    return Err(format!("{path}: curve {i} differs: {g:?}, expected {w:?}"));
                }
            }
            println!("{path}: {} curves, bit for bit", got.len());
            Ok(())
        }
        _ => Err("usage: json_curves write FILE | check FILE".into()),
    }
}
