//! Timing harness for `cargo xtask bench-compare` (no criterion): the sextic α-B curve of the
//! comparison, evaluated at `N` uniform parameters by `eval_many`, by an `eval` loop and by
//! the cheapest pass over the same buffers (read `t`, write a point).
//!
//! ```text
//! bench_batch curve                     # the curve: control points, α, Bézier polygon (JSON)
//! bench_batch time N [REPS]             # one JSON line of ns/point per method
//! bench_batch dump N FILE               # eval_many points at tᵢ = i/(N−1), f64 LE x,y pairs
//! ```
//!
//! Ratios are only meaningful between methods of the same run: the methods are interleaved
//! rep by rep, and the median of the reps is reported, with the min and max.

use std::hint::black_box;
use std::time::Instant;

use ballcurve::glam::DVec2;
use ballcurve::AlphaCurve;

/// The comparison curve: a sextic α-B curve with α = 1/2 (both exact in binary).
fn curve() -> AlphaCurve<DVec2> {
    let p = [
        (0.0, 0.0),
        (1.0, 3.0),
        (2.5, -1.0),
        (4.0, 4.0),
        (5.5, -0.5),
        (7.0, 2.5),
        (8.0, 0.0),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    match AlphaCurve::new(p, 0.5) {
        Ok(c) => c,
        Err(e) => panic!("comparison curve rejected: {e}"),
    }
}

fn params(n: usize) -> Vec<f64> {
    let m = (n.max(2) - 1) as f64;
    (0..n).map(|i| i as f64 / m).collect()
}

#[inline(never)]
fn buffer_pass(ts: &[f64], out: &mut [DVec2]) {
    for (o, &t) in out.iter_mut().zip(ts) {
        *o = DVec2::new(t, t);
    }
}

#[inline(never)]
fn eval_loop(c: &AlphaCurve<DVec2>, ts: &[f64], out: &mut [DVec2]) {
    for (o, &t) in out.iter_mut().zip(ts) {
        *o = c.eval(t);
    }
}

#[inline(never)]
fn eval_many(c: &AlphaCurve<DVec2>, ts: &[f64], out: &mut [DVec2]) {
    if let Err(e) = c.eval_many(ts, out) {
        panic!("{e}");
    }
}

fn stats(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0], v[v.len() - 1])
}

fn time(n: usize, reps: usize) {
    let c = curve();
    let ts = params(n);
    let mut out = vec![DVec2::ZERO; n];
    // Calls per timed sample so that one sample takes ~10 ms at 3 ns/point.
    let inner = (3_000_000 / n).max(1);
    let methods: [(&str, &dyn Fn(&[f64], &mut [DVec2])); 3] = [
        ("buffer_pass", &buffer_pass),
        ("eval_many", &|t, o| eval_many(&c, t, o)),
        ("eval_loop", &|t, o| eval_loop(&c, t, o)),
    ];
    let mut samples = vec![Vec::new(); methods.len()];
    for (_, f) in &methods {
        f(&ts, &mut out); // warm-up: page in the buffers
    }
    for _ in 0..reps {
        for ((_, f), s) in methods.iter().zip(&mut samples) {
            let t0 = Instant::now();
            for _ in 0..inner {
                f(black_box(&ts), black_box(&mut out));
            }
            s.push(t0.elapsed().as_secs_f64() * 1e9 / (inner * n) as f64);
        }
    }
    let fields: Vec<String> = methods
        .iter()
        .zip(samples)
        .map(|((name, _), s)| {
            let (med, lo, hi) = stats(s);
            format!("\"{name}\":[{med:.4},{lo:.4},{hi:.4}]")
        })
        .collect();
    println!("{{\"n\":{n},{}}}", fields.join(","));
}

fn dump(n: usize, file: &str) {
    let c = curve();
    let ts = params(n);
    let mut out = vec![DVec2::ZERO; n];
    eval_many(&c, &ts, &mut out);
    let bytes: Vec<u8> = out
        .iter()
        .flat_map(|p| [p.x, p.y])
        .flat_map(f64::to_le_bytes)
        .collect();
    if let Err(e) = std::fs::write(file, bytes) {
        panic!("writing {file}: {e}");
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: usize| -> usize {
        args.get(i)
            .map(|s| s.parse().unwrap_or_else(|_| panic!("bad number {s}")))
            .unwrap_or(d)
    };
    match args.first().map(String::as_str) {
        Some("curve") => {
            let c = curve();
            let list = |p: &[DVec2]| {
                p.iter()
                    .map(|p| format!("[{:?},{:?}]", p.x, p.y))
                    .collect::<Vec<_>>()
                    .join(",")
            };
            println!(
                "{{\"alpha\":{:?},\"points\":[{}],\"bezier\":[{}]}}",
                c.alpha(),
                list(c.points()),
                list(&c.to_bezier())
            );
        }
        Some("time") => time(num(1, 1_000_000), num(2, 11)),
        Some("dump") => dump(num(1, 10_000), args.get(2).map_or("points.bin", |s| s)),
        _ => eprintln!("usage: bench_batch curve | time N [REPS] | dump N FILE"),
    }
}
