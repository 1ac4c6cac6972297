//! Companion of `benches/native.rs` for shared machines: the same single-point evaluations,
//! timed as the minimum over 300 batches of 2000 calls (the least-disturbed batch), which is
//! stable when other processes compete for the cores. Prints one table row per degree.
//!
//! `cargo bench --bench native_min` (with `-- --test`, as criterion's smoke mode: one call
//! per measurement, for CI).

use std::hint::black_box;
use std::time::Instant;

use ballcurve::algorithms::{eval_native, eval_said_ball, eval_wang_ball};
use ballcurve::glam::DVec2;
use ballcurve::{eval, AlphaCurve, BetaCurve, Curve, Family};

fn min_ns(mut f: impl FnMut() -> DVec2) -> f64 {
    let smoke = std::env::args().any(|a| a == "--test");
    let (batches, calls) = if smoke { (1, 1) } else { (300, 2000) };
    let mut best = f64::INFINITY;
    for _ in 0..batches {
        let start = Instant::now();
        for _ in 0..calls {
            black_box(f());
        }
        best = best.min(start.elapsed().as_nanos() as f64 / calls as f64);
    }
    best
}

fn polygon(n: usize) -> Vec<DVec2> {
    (0..=n)
        .map(|i| DVec2::new(i as f64 * 10.0 / n as f64, ((i * 7) % 5) as f64 - 2.0))
        .collect()
}

fn main() {
    let (alpha, beta, t) = (0.5, 0.5, 0.37);
    let (fa, fb) = (Family::Alpha(alpha), Family::Beta(beta));
    println!(
        "| n | de Casteljau | Horner | Wang-Ball native | Said-Ball native | Curve::eval Wang-Ball \
         | α native | α schemes only | α convert-once | β native | β schemes only | β convert-once |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for n in [3usize, 6, 12, 20] {
        let p = polygon(n);
        let cw = Curve::wang_ball(&p).unwrap();
        let ca = Curve::new(fa, &p).unwrap();
        let cb = Curve::new(fb, &p).unwrap();
        let row = [
            min_ns(|| eval::de_casteljau(black_box(&p), black_box(t)).unwrap()),
            min_ns(|| eval::horner(black_box(&p), black_box(t)).unwrap()),
            min_ns(|| eval_wang_ball(black_box(&p), black_box(t)).unwrap()),
            min_ns(|| eval_said_ball(black_box(&p), black_box(t)).unwrap()),
            min_ns(|| black_box(&cw).eval(black_box(t))),
            min_ns(|| eval_native(black_box(fa), black_box(&p), black_box(t)).unwrap()),
            min_ns(|| {
                let (p, t) = (black_box(&p), black_box(t));
                eval_wang_ball(p, t).unwrap() * (1.0 - alpha)
                    + eval_said_ball(p, t).unwrap() * alpha
            }),
            min_ns(|| black_box(&ca).eval(black_box(t))),
            min_ns(|| eval_native(black_box(fb), black_box(&p), black_box(t)).unwrap()),
            min_ns(|| {
                let (p, t) = (black_box(&p), black_box(t));
                eval_said_ball(p, t).unwrap() * (1.0 - beta) + eval::horner(p, t).unwrap() * beta
            }),
            min_ns(|| black_box(&cb).eval(black_box(t))),
        ];
        let cells: Vec<String> = row.iter().map(|x| format!("{x:.1}")).collect();
        println!("| {n} | {} |", cells.join(" | "));
    }
    for n in [6usize, 20] {
        let f = Family::Alpha(black_box(alpha));
        let ns = min_ns(|| {
            black_box(f).validate(black_box(n)).unwrap();
            DVec2::ZERO
        });
        println!("Family::Alpha(0.5).validate({n}): {ns:.1} ns");
    }
    let p: [DVec2; 7] = polygon(6).try_into().unwrap();
    let (sa, sb) = (
        AlphaCurve::new(p, alpha).unwrap(),
        BetaCurve::new(p, beta).unwrap(),
    );
    println!(
        "\nsextic types (convert once, Horner on [P; 7]): AlphaCurve::eval {:.1} ns, BetaCurve::eval {:.1} ns",
        min_ns(|| black_box(&sa).eval(black_box(t))),
        min_ns(|| black_box(&sb).eval(black_box(t)))
    );
}
