//! Single-point evaluation per degree: de Casteljau, O(n) Bernstein (Volk–Schumaker Horner),
//! Wang-Ball native, Said-Ball native, and the α-B / β-B curves evaluated natively (blend of
//! the classic schemes) against convert-once (cached Bézier polygon, then Horner).
//!
//! `cargo bench --bench native -- --warm-up-time 1 --measurement-time 2`

use std::hint::black_box;

use ballcurve::algorithms::{eval_native, eval_said_ball, eval_wang_ball};
use ballcurve::glam::DVec2;
use ballcurve::{convert, eval, AlphaCurve, BetaCurve, Curve, Family};
use criterion::{criterion_main, BenchmarkId, Criterion};

fn polygon(n: usize) -> Vec<DVec2> {
    (0..=n)
        .map(|i| {
            let x = i as f64 / n as f64;
            DVec2::new(x * 10.0, ((i * 7) % 5) as f64 - 2.0)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("eval");
    let (alpha, beta) = (0.5, 0.5);
    for n in [3usize, 6, 12, 20] {
        let p = polygon(n);
        let fa = Family::Alpha(alpha);
        let fb = Family::Beta(beta);
        let ca = Curve::new(fa, &p).unwrap();
        let cb = Curve::new(fb, &p).unwrap();
        let t = 0.37;
        // the classic schemes, each on the same n + 1 points
        g.bench_with_input(BenchmarkId::new("de_casteljau", n), &p, |b, p| {
            b.iter(|| eval::de_casteljau(black_box(p), black_box(t)).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("bernstein_horner", n), &p, |b, p| {
            b.iter(|| eval::horner(black_box(p), black_box(t)).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("wang_ball_native", n), &p, |b, p| {
            b.iter(|| eval_wang_ball(black_box(p), black_box(t)).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("said_ball_native", n), &p, |b, p| {
            b.iter(|| eval_said_ball(black_box(p), black_box(t)).unwrap())
        });
        // the curve type of the classic Ball families: what Curve::eval does by default
        let cw = Curve::wang_ball(&p).unwrap();
        let cs = Curve::said_ball(&p).unwrap();
        g.bench_with_input(BenchmarkId::new("wang_ball_curve_eval", n), &cw, |b, c| {
            b.iter(|| black_box(c).eval(black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("said_ball_curve_eval", n), &cs, |b, c| {
            b.iter(|| black_box(c).eval(black_box(t)))
        });
        // α-B: native (validates α on each call) and its two schemes alone, against
        // convert-once (Curve caches V = P·M and runs Horner) and convert-each-time
        g.bench_with_input(BenchmarkId::new("alpha_native", n), &p, |b, p| {
            b.iter(|| eval_native(black_box(fa), black_box(p), black_box(t)).unwrap())
        });
        g.bench_with_input(
            BenchmarkId::new("alpha_native_schemes_only", n),
            &p,
            |b, p| {
                b.iter(|| {
                    let (p, t) = (black_box(p), black_box(t));
                    let w = eval_wang_ball(p, t).unwrap();
                    let s = eval_said_ball(p, t).unwrap();
                    w * (1.0 - alpha) + s * alpha
                })
            },
        );
        g.bench_with_input(BenchmarkId::new("alpha_convert_once", n), &ca, |b, c| {
            b.iter(|| black_box(c).eval(black_box(t)))
        });
        g.bench_with_input(
            BenchmarkId::new("alpha_convert_each_time", n),
            &p,
            |b, p| {
                let mut v = vec![DVec2::ZERO; n + 1];
                b.iter(|| {
                    convert::to_bezier(black_box(fa), black_box(p), &mut v).unwrap();
                    eval::horner(&v, black_box(t)).unwrap()
                })
            },
        );
        // β-B: native (Said-Ball + Horner on the same points) against convert-once
        g.bench_with_input(BenchmarkId::new("beta_native", n), &p, |b, p| {
            b.iter(|| eval_native(black_box(fb), black_box(p), black_box(t)).unwrap())
        });
        g.bench_with_input(
            BenchmarkId::new("beta_native_schemes_only", n),
            &p,
            |b, p| {
                b.iter(|| {
                    let (p, t) = (black_box(p), black_box(t));
                    let s = eval_said_ball(p, t).unwrap();
                    let z = eval::horner(p, t).unwrap();
                    s * (1.0 - beta) + z * beta
                })
            },
        );
        g.bench_with_input(BenchmarkId::new("beta_convert_once", n), &cb, |b, c| {
            b.iter(|| black_box(c).eval(black_box(t)))
        });
        if n == 6 {
            // the paper's fixed-size sextic types (convert once, Horner on [P; 7])
            let pa: [DVec2; 7] = p.clone().try_into().unwrap();
            let sa = AlphaCurve::new(pa, alpha).unwrap();
            let sb = BetaCurve::new(pa, beta).unwrap();
            g.bench_with_input(BenchmarkId::new("alpha_curve_sextic", n), &sa, |b, c| {
                b.iter(|| black_box(c).eval(black_box(t)))
            });
            g.bench_with_input(BenchmarkId::new("beta_curve_sextic", n), &sb, |b, c| {
                b.iter(|| black_box(c).eval(black_box(t)))
            });
        }
    }
    g.finish();
}

mod group {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(group::benches);
