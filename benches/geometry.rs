//! Criterion bench of the measuring geometry (arc length, flattening) side by side with kurbo,
//! and of cubic–cubic intersection side by side with lyon_geom (kurbo has none), on the same
//! 1000 random cubic Béziers in a 100 × 100 box, and ballcurve alone on sextic α/β curves.
//! The root-finder operations (bounding box, nearest point, line crossings, inflections) are
//! in `benches/geometry_roots.rs`. Each sample runs over all 1000 curves: criterion's time per
//! iteration / 1000 is the time per call.
//!
//! ```text
//! cargo bench --bench geometry                  # full run
//! cargo bench --bench geometry -- --test        # every bench once (CI)
//! cargo run --release --example bench_geometry  # the table: time, segment counts, errors
//! ```

use std::hint::black_box;
use std::time::Duration;

use ballcurve::glam::DVec2;
use ballcurve::Family;
use criterion::{criterion_main, Criterion, Throughput};
use kurbo::{ParamCurveArclen, Shape};

#[path = "support/workload.rs"]
mod workload;

fn cubic(c: &mut Criterion) {
    let pts = workload::cubics(1);
    let ours = workload::ours(&pts);
    let kur = workload::kurbo(&pts);
    let lyon = workload::lyon(&pts);
    let mut g = c.benchmark_group("geometry/cubic");
    g.throughput(Throughput::Elements(workload::CURVES as u64));
    for tol in [1e-9, 1e-6] {
        g.bench_function(format!("arc_length_{tol:e}/ballcurve"), |b| {
            b.iter(|| {
                ours.iter()
                    .map(|c| c.arc_length(black_box(tol)).unwrap_or(0.0))
                    .sum::<f64>()
            })
        });
        g.bench_function(format!("arc_length_{tol:e}/kurbo"), |b| {
            b.iter(|| kur.iter().map(|c| c.arclen(black_box(tol))).sum::<f64>())
        });
    }
    for tol in [0.25, 1e-3] {
        g.bench_function(format!("flatten_{tol}/ballcurve"), |b| {
            b.iter(|| {
                let mut k = 0usize;
                for c in &ours {
                    let _ = c.flatten(tol, |p: DVec2| {
                        black_box(p);
                        k += 1
                    });
                }
                k
            })
        });
        g.bench_function(format!("flatten_{tol}/kurbo"), |b| {
            b.iter(|| {
                let mut k = 0usize;
                for c in &kur {
                    kurbo::flatten(c.path_elements(tol), tol, |el| {
                        black_box(el);
                        k += 1
                    });
                }
                k
            })
        });
    }
    // Pairs (i, i + 1): every curve against the next one.
    g.bench_function("intersect/ballcurve", |b| {
        b.iter(|| {
            let mut k = 0usize;
            for i in 0..ours.len() - 1 {
                k += ours[i].intersect(&ours[i + 1], 1e-9).map_or(0, |r| r.len());
            }
            k
        })
    });
    g.bench_function("intersect/lyon_geom", |b| {
        b.iter(|| {
            let mut k = 0usize;
            for i in 0..lyon.len() - 1 {
                k += lyon[i].cubic_intersections_t(&lyon[i + 1]).len();
            }
            k
        })
    });
    g.finish();
}

fn sextic(c: &mut Criterion) {
    for (name, family) in [("alpha", Family::Alpha(0.25)), ("beta", Family::Beta(0.5))] {
        let curves = workload::sextics(3, family);
        let mut g = c.benchmark_group(format!("geometry/sextic_{name}"));
        g.throughput(Throughput::Elements(workload::CURVES as u64));
        g.bench_function("arc_length_1e-9", |b| {
            b.iter(|| {
                curves
                    .iter()
                    .map(|c| c.arc_length(1e-9).unwrap_or(0.0))
                    .sum::<f64>()
            })
        });
        for tol in [0.25, 1e-3] {
            g.bench_function(format!("flatten_{tol}"), |b| {
                b.iter(|| {
                    let mut k = 0usize;
                    for c in &curves {
                        let _ = c.flatten(tol, |p: DVec2| {
                            black_box(p);
                            k += 1
                        });
                    }
                    k
                })
            });
        }
        g.finish();
    }
}

fn all(c: &mut Criterion) {
    cubic(c);
    sextic(c);
}

// In a private module: the generated `pub fn benches` needs no docs there.
mod group {
    criterion::criterion_group!(
        name = benches;
        config = criterion::Criterion::default()
            .warm_up_time(super::Duration::from_millis(500))
            .measurement_time(super::Duration::from_secs(2))
            .sample_size(20);
        targets = super::all
    );
}
criterion_main!(group::benches);
