//! Criterion benches of the core operations, for degrees n ∈ {3, 6, 12, 20} and f32 / f64:
//! basis evaluation, each evaluation algorithm, conversion, construction, split, and batch
//! evaluation (with the buffer-pass baseline measured in the same run).
//!
//! ```text
//! cargo bench --bench core                       # full run
//! cargo bench --bench core -- --quick            # criterion's quick mode
//! cargo bench --bench core -- --test             # run every bench once (CI)
//! cargo bench --bench core -- 'batch/sextic'     # the issue-6 target: eval_many vs pass
//! ```
//!
//! Ball-native single-point evaluation has its own bench (`benches/native.rs`).

use std::hint::black_box;
use std::time::Duration;

use ballcurve::glam::{DVec2, Vec2};
use ballcurve::{basis, convert, eval, AlphaCurve, Curve, Family, Point};
use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};

const DEGREES: [usize; 4] = [3, 6, 12, 20];
const T: f64 = 0.3;

/// The families benchmarked, with a parameter admissible for every degree used (`α = 1/2`
/// and `β = 1/2` lie in the admissible intervals of all degrees; `new` below checks it).
fn families() -> [Family; 5] {
    [
        Family::Bernstein,
        Family::SaidBall,
        Family::WangBall,
        Family::Alpha(0.5),
        Family::Beta(0.5),
    ]
}

/// A wavy polygon of degree `n` with coordinates in [0, n] × [−1, 1].
fn polygon<P: Point>(n: usize) -> Vec<P> {
    (0..=n)
        .map(|i| {
            let mut p = P::ORIGIN;
            p.set_coord(0, <P::Scalar as ballcurve::Scalar>::from_f64(i as f64));
            let y = if i % 2 == 0 { 1.0 } else { -1.0 } * (1.0 + 0.1 * i as f64);
            p.set_coord(1, <P::Scalar as ballcurve::Scalar>::from_f64(y));
            p
        })
        .collect()
}

fn curve<P: Point>(family: Family, n: usize) -> Curve<P> {
    match Curve::new(family, &polygon::<P>(n)) {
        Ok(c) => c,
        Err(e) => panic!("bench curve {family:?} n = {n}: {e}"),
    }
}

/// Shared group settings: short runs, there are many benches.
fn configure(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_secs(1));
    g.sample_size(20);
}

macro_rules! for_scalars {
    ($body:ident, $c:expr) => {
        $body::<DVec2>($c, "f64");
        $body::<Vec2>($c, "f32");
    };
}

fn bench_basis<P: Point>(c: &mut Criterion, ty: &str) {
    let mut g = c.benchmark_group(format!("basis/{ty}"));
    configure(&mut g);
    let t = <P::Scalar as ballcurve::Scalar>::from_f64(T);
    for fam in families() {
        for n in DEGREES {
            let mut out = vec![<P::Scalar as ballcurve::Scalar>::ZERO; n + 1];
            g.bench_with_input(BenchmarkId::new(fam.name(), n), &n, |b, &n| {
                b.iter(|| basis::eval(black_box(fam), n, black_box(t), &mut out))
            });
        }
    }
    g.finish();
}

fn bench_eval<P: Point>(c: &mut Criterion, ty: &str) {
    let mut g = c.benchmark_group(format!("eval/{ty}"));
    configure(&mut g);
    let t = <P::Scalar as ballcurve::Scalar>::from_f64(T);
    for n in DEGREES {
        let cu = curve::<P>(Family::Alpha(0.5), n);
        let pts = cu.points().to_vec();
        let v = cu.bezier_points().to_vec();
        g.bench_with_input(BenchmarkId::new("basis_sum", n), &n, |b, _| {
            b.iter(|| eval::basis_sum(Family::Alpha(0.5), black_box(&pts), black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("de_casteljau", n), &n, |b, _| {
            b.iter(|| eval::de_casteljau(black_box(&v), black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("horner", n), &n, |b, _| {
            b.iter(|| eval::horner(black_box(&v), black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("horner_deriv", n), &n, |b, _| {
            b.iter(|| eval::horner_deriv(black_box(&v), black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("curve_eval", n), &n, |b, _| {
            b.iter(|| black_box(&cu).eval(black_box(t)))
        });
    }
    g.finish();
}

fn bench_convert<P: Point>(c: &mut Criterion, ty: &str) {
    let mut g = c.benchmark_group(format!("convert/{ty}"));
    configure(&mut g);
    for fam in [Family::Alpha(0.5), Family::Beta(0.5), Family::WangBall] {
        for n in DEGREES {
            let p = polygon::<P>(n);
            let mut out = vec![P::ORIGIN; n + 1];
            g.bench_with_input(
                BenchmarkId::new(format!("to_bezier/{}", fam.name()), n),
                &n,
                |b, _| b.iter(|| convert::to_bezier(black_box(fam), black_box(&p), &mut out)),
            );
            g.bench_with_input(
                BenchmarkId::new(format!("from_bezier/{}", fam.name()), n),
                &n,
                |b, _| b.iter(|| convert::from_bezier(black_box(fam), black_box(&p), &mut out)),
            );
            g.bench_with_input(
                BenchmarkId::new(format!("construct_curve/{}", fam.name()), n),
                &n,
                |b, _| b.iter(|| Curve::new(black_box(fam), black_box(&p))),
            );
        }
    }
    g.finish();
}

fn bench_construction<P: Point>(c: &mut Criterion, ty: &str) {
    let mut g = c.benchmark_group(format!("construction/{ty}"));
    configure(&mut g);
    let t = <P::Scalar as ballcurve::Scalar>::from_f64(T);
    for n in DEGREES {
        let cu = curve::<P>(Family::Alpha(0.5), n);
        g.bench_with_input(BenchmarkId::new("triangle", n), &n, |b, _| {
            b.iter(|| black_box(&cu).construction(black_box(t)))
        });
        g.bench_with_input(BenchmarkId::new("split", n), &n, |b, _| {
            b.iter(|| black_box(&cu).split(black_box(t)))
        });
    }
    g.finish();
}

/// Batch evaluation of 10⁴ parameters per degree, and the buffer pass over the same buffers.
fn bench_batch<P: Point>(c: &mut Criterion, ty: &str) {
    const N: usize = 10_000;
    let mut g = c.benchmark_group(format!("batch/{ty}"));
    configure(&mut g);
    g.throughput(Throughput::Elements(N as u64));
    let ts: Vec<P::Scalar> = (0..N)
        .map(|i| <P::Scalar as ballcurve::Scalar>::from_f64(i as f64 / (N - 1) as f64))
        .collect();
    let mut out = vec![P::ORIGIN; N];
    g.bench_function("buffer_pass", |b| {
        b.iter(|| buffer_pass(black_box(&ts), black_box(&mut out)))
    });
    for n in DEGREES {
        let cu = curve::<P>(Family::Alpha(0.5), n);
        g.bench_with_input(BenchmarkId::new("eval_many", n), &n, |b, _| {
            b.iter(|| black_box(&cu).eval_many(black_box(&ts), black_box(&mut out)))
        });
        g.bench_with_input(BenchmarkId::new("deriv_many", n), &n, |b, _| {
            b.iter(|| black_box(&cu).deriv_many(black_box(&ts), black_box(&mut out)))
        });
        g.bench_with_input(BenchmarkId::new("sample_uniform", n), &n, |b, _| {
            b.iter(|| black_box(&cu).sample_uniform(black_box(&mut out)))
        });
        g.bench_with_input(BenchmarkId::new("eval_loop", n), &n, |b, _| {
            b.iter(|| {
                for (o, &t) in out.iter_mut().zip(black_box(&ts)) {
                    *o = cu.eval(t);
                }
            })
        });
    }
    g.finish();
}

/// The cheapest pass over the batch buffers: read `t`, write a point.
#[inline(never)]
fn buffer_pass<P: Point>(ts: &[P::Scalar], out: &mut [P]) {
    for (o, &t) in out.iter_mut().zip(ts) {
        let mut p = P::ORIGIN;
        for k in 0..P::DIM {
            p.set_coord(k, t);
        }
        *o = p;
    }
}

/// The issue-6 targets on the sextic α-B curve, 2D f64: `eval_many` at 10⁶ parameters
/// against the buffer pass over the same buffers, and the single-point `eval`.
fn bench_sextic(c: &mut Criterion) {
    const N: usize = 1_000_000;
    let p: [DVec2; 7] = match polygon::<DVec2>(6).try_into() {
        Ok(p) => p,
        Err(_) => unreachable!("polygon(6) has 7 points"),
    };
    let cu = match AlphaCurve::new(p, 0.5) {
        Ok(c) => c,
        Err(e) => panic!("{e}"),
    };
    let ts: Vec<f64> = (0..N).map(|i| i as f64 / (N - 1) as f64).collect();
    let mut out = vec![DVec2::ZERO; N];
    let mut g = c.benchmark_group("batch/sextic");
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(3));
    g.sample_size(20);
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("buffer_pass_1e6", |b| {
        b.iter(|| buffer_pass(black_box(&ts), black_box(&mut out)))
    });
    g.bench_function("eval_many_1e6", |b| {
        b.iter(|| black_box(&cu).eval_many(black_box(&ts), black_box(&mut out)))
    });
    g.bench_function("sample_uniform_1e6", |b| {
        b.iter(|| black_box(&cu).sample_uniform(black_box(&mut out)))
    });
    g.finish();
    let mut g = c.benchmark_group("eval/sextic");
    configure(&mut g);
    g.bench_function("alpha_eval_f64", |b| {
        b.iter(|| black_box(&cu).eval(black_box(T)))
    });
    g.finish();
}

fn all(c: &mut Criterion) {
    for_scalars!(bench_basis, c);
    for_scalars!(bench_eval, c);
    for_scalars!(bench_convert, c);
    for_scalars!(bench_construction, c);
    for_scalars!(bench_batch, c);
    bench_sextic(c);
}

// In a private module: the generated `pub fn benches` needs no docs there.
mod group {
    criterion::criterion_group!(benches, super::all);
}
criterion_main!(group::benches);
