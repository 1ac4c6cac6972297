//! Compensated evaluation (`ballcurve::accurate`) against plain `eval` in the same run: the
//! sextic α/β curves and runtime-degree curves of degree 3, 12, 24, `DVec2` points; the
//! construction (which computes the double-double polygon's low parts) against the plain
//! conversion `to_bezier`.
//!
//! `cargo bench --bench accurate -- --warm-up-time 1 --measurement-time 2`
//! (FMA row: `RUSTFLAGS='-C target-cpu=native' cargo bench --bench accurate -- …`; the
//! error-free products then use one fused multiply-add instead of Dekker's 15 operations).

use std::hint::black_box;

use ballcurve::glam::DVec2;
use ballcurve::{accurate, AlphaCurve, BetaCurve, Curve, Family};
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
    let mut g = c.benchmark_group(if accurate::eft::USE_FMA {
        "accurate_fma"
    } else {
        "accurate"
    });
    let t = 0.37;
    let p6: [DVec2; 7] = polygon(6).try_into().unwrap();
    let a = AlphaCurve::new(p6, 0.5).unwrap();
    let b = BetaCurve::new(p6, 0.5).unwrap();
    g.bench_function("alpha6/eval", |x| {
        x.iter(|| black_box(&a).eval(black_box(t)))
    });
    g.bench_function("alpha6/eval_accurate", |x| {
        x.iter(|| black_box(&a).eval_accurate(black_box(t)))
    });
    g.bench_function("alpha6/eval_with_error_bound", |x| {
        x.iter(|| black_box(&a).eval_with_error_bound(black_box(t)))
    });
    g.bench_function("alpha6/eval_bezier_dd", |x| {
        x.iter(|| accurate::eval_bezier_dd(Family::Alpha(0.5), black_box(&p6), black_box(t)))
    });
    g.bench_function("alpha6/deriv", |x| {
        x.iter(|| black_box(&a).deriv(black_box(t)))
    });
    g.bench_function("alpha6/deriv_accurate", |x| {
        x.iter(|| black_box(&a).deriv_accurate(black_box(t)))
    });
    g.bench_function("alpha6/new", |x| {
        x.iter(|| AlphaCurve::new(black_box(p6), black_box(0.5)))
    });
    g.bench_function("alpha6/to_bezier", |x| {
        let mut out = [DVec2::ZERO; 7];
        x.iter(|| ballcurve::convert::to_bezier(Family::Alpha(0.5), black_box(&p6), &mut out))
    });
    g.bench_function("beta6/eval", |x| {
        x.iter(|| black_box(&b).eval(black_box(t)))
    });
    g.bench_function("beta6/eval_accurate", |x| {
        x.iter(|| black_box(&b).eval_accurate(black_box(t)))
    });
    g.bench_function("beta6/eval_with_error_bound", |x| {
        x.iter(|| black_box(&b).eval_with_error_bound(black_box(t)))
    });
    for n in [3usize, 12, 24] {
        let c = Curve::new(Family::Alpha(0.5), &polygon(n)).unwrap();
        g.bench_with_input(BenchmarkId::new("alpha/eval", n), &c, |x, c| {
            x.iter(|| black_box(c).eval(black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("alpha/eval_accurate", n), &c, |x, c| {
            x.iter(|| black_box(c).eval_accurate(black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("alpha/new", n), &c, |x, c| {
            x.iter(|| Curve::new(c.family(), black_box(c.points())))
        });
        g.bench_with_input(BenchmarkId::new("alpha/eval_bezier_dd", n), &c, |x, c| {
            x.iter(|| accurate::eval_bezier_dd(c.family(), black_box(c.points()), black_box(t)))
        });
    }
    g.finish();
}

fn benches() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
}

criterion_main!(benches);
