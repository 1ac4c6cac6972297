//! Timing harness for `cargo xtask bench-compare` (no criterion): the sextic α-B curve of the
//! comparison, evaluated at `N` uniform parameters by `eval_many`, by an `eval` loop and by
//! the cheapest pass over the same buffers (read `t`, write a point).
//!
//! ```text
//! bench_batch curve        # POINTS x0,y0,…  ALPHA a  BEZIER x0,y0,… (one line each)
//! bench_batch time N REPS  # RESULT method N median min max (ns/point), then MEM N bytes
//! bench_batch dump N PREFIX  # PREFIX.eval_many.bin, PREFIX.eval_loop.bin: points at
//!                            # tᵢ = i/(N−1), f64 little-endian x,y pairs
//! ```
//!
//! `MEM N bytes` is the growth of the process's peak resident set (`VmHWM`) across three
//! `eval_many` calls made after the buffers were allocated and touched: 0 when `eval_many`
//! allocates nothing (any heap or stack growth of a page or more would show).
//!
//! Ratios are only meaningful between methods of the same run: the methods are interleaved
//! rep by rep (each timed sample preceded by one untimed call of its method), and the median
//! of the reps is reported, with the min and max (samples are short, ~1 ms, so that on a
//! loaded machine the min is an unpreempted sample).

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

/// Peak resident set size in bytes (`VmHWM` of /proc/self/status; 0 where unavailable).
fn peak_rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        .map_or(0, |kb| kb * 1024)
}

/// A timed method: fills `out` from `ts`.
type Method<'a> = dyn Fn(&[f64], &mut [DVec2]) + 'a;

fn time(n: usize, reps: usize) {
    let c = curve();
    let ts = params(n);
    let mut out = vec![DVec2::ZERO; n];
    // Calls per timed sample so that one sample takes ~1 ms at 3 ns/point: short samples
    // are often not preempted on a shared machine, so the minimum estimates the
    // uncontended cost.
    let inner = (300_000 / n).max(1);
    let methods: [(&str, &Method); 3] = [
        ("buffer_pass", &buffer_pass),
        ("eval_many", &|t, o| eval_many(&c, t, o)),
        ("eval_loop", &|t, o| eval_loop(&c, t, o)),
    ];
    let mut samples = vec![Vec::with_capacity(reps); methods.len()];
    for (_, f) in &methods {
        f(&ts, &mut out); // warm-up: page in the buffers
    }
    // Peak-RSS growth over eval_many calls alone, buffers already touched.
    let _ = peak_rss(); // the reader itself allocates: warm it up first
    let rss_before = peak_rss();
    for _ in 0..3 {
        eval_many(&c, black_box(&ts), black_box(&mut out));
    }
    let rss_growth = peak_rss().saturating_sub(rss_before);
    for _ in 0..reps {
        for ((_, f), s) in methods.iter().zip(&mut samples) {
            // One untimed call first: each method is timed in its own steady state (its
            // buffers and code as a caller evaluating repeatedly has them), not in the cache
            // state the previous method left.
            f(black_box(&ts), black_box(&mut out));
            let t0 = Instant::now();
            for _ in 0..inner {
                f(black_box(&ts), black_box(&mut out));
            }
            s.push(t0.elapsed().as_secs_f64() * 1e9 / (inner * n) as f64);
        }
    }
    for ((name, _), s) in methods.iter().zip(samples) {
        let (med, lo, hi) = stats(s);
        println!("RESULT {name} {n} {med:.4} {lo:.4} {hi:.4}");
    }
    println!("MEM {n} {rss_growth}");
}

fn write_points(file: &str, pts: &[DVec2]) {
    let bytes: Vec<u8> = pts
        .iter()
        .flat_map(|p| [p.x, p.y])
        .flat_map(f64::to_le_bytes)
        .collect();
    if let Err(e) = std::fs::write(file, bytes) {
        panic!("writing {file}: {e}");
    }
}

fn dump(n: usize, prefix: &str) {
    let c = curve();
    let ts = params(n);
    let mut out = vec![DVec2::ZERO; n];
    eval_many(&c, &ts, &mut out);
    write_points(&format!("{prefix}.eval_many.bin"), &out);
    eval_loop(&c, &ts, &mut out);
    write_points(&format!("{prefix}.eval_loop.bin"), &out);
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: usize| -> usize {
        args.get(i)
            .map(|s| s.parse().unwrap_or_else(|_| panic!("bad number {s}")))
            .unwrap_or(d)
    };
    let csv = |p: &[DVec2]| {
        p.iter()
            .map(|p| format!("{:?},{:?}", p.x, p.y))
            .collect::<Vec<_>>()
            .join(",")
    };
    match args.first().map(String::as_str) {
        Some("curve") => {
            let c = curve();
            println!("POINTS {}", csv(c.points()));
            println!("ALPHA {:?}", c.alpha());
            println!("BEZIER {}", csv(&c.to_bezier()));
        }
        Some("time") => time(num(1, 1_000_000), num(2, 11)),
        Some("dump") => dump(num(1, 1001), args.get(2).map_or("points", |s| s)),
        _ => eprintln!("usage: bench_batch curve | time N REPS | dump N PREFIX"),
    }
}
