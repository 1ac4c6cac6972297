//! Criterion benches of the root-finder geometry (bounding box, nearest point, line and curve
//! intersections, inflections) on 1000 random cubic Bézier curves in a 100 × 100 box, side by
//! side with kurbo 0.13 on the same curves in the same run, and on sextic α/β curves.
//!
//! ```text
//! cargo bench --bench geometry_roots -- --quick       # a short run
//! cargo bench --bench geometry_roots -- --test        # every bench once (CI)
//! ```
//!
//! Each sample is one pass over all 1000 curves: divide the time by 1000 for one call.

use std::hint::black_box;
use std::time::Duration;

use ballcurve::glam::DVec2;
use ballcurve::{Curve, Family};
use ballcurve_exact::Rng;
use criterion::{criterion_main, Criterion};
use kurbo::{CubicBez, ParamCurveExtrema, ParamCurveNearest, Point as KPoint};

const CURVES: usize = 1000;

/// A random point in the 100 × 100 box.
fn point(r: &mut Rng) -> DVec2 {
    DVec2::new(100.0 * r.unit(), 100.0 * r.unit())
}

fn kp(p: DVec2) -> KPoint {
    KPoint::new(p.x, p.y)
}

struct Case {
    cubic: Curve<DVec2>,
    other: Curve<DVec2>,
    kurbo: CubicBez,
    sextic: Curve<DVec2>,
    other_sextic: Curve<DVec2>,
    q: DVec2,
    line: (DVec2, DVec2),
}

fn cases() -> Vec<Case> {
    let mut r = Rng::new(1);
    (0..CURVES)
        .map(|i| {
            let p: Vec<DVec2> = (0..4).map(|_| point(&mut r)).collect();
            let o: Vec<DVec2> = (0..4).map(|_| point(&mut r)).collect();
            let s: Vec<DVec2> = (0..7).map(|_| point(&mut r)).collect();
            let s2: Vec<DVec2> = (0..7).map(|_| point(&mut r)).collect();
            let fam = if i % 2 == 0 {
                Family::Alpha(0.5)
            } else {
                Family::Beta(0.5)
            };
            Case {
                cubic: Curve::bezier(&p).unwrap(),
                other: Curve::bezier(&o).unwrap(),
                kurbo: CubicBez::new(kp(p[0]), kp(p[1]), kp(p[2]), kp(p[3])),
                sextic: Curve::new(fam, &s).unwrap(),
                other_sextic: Curve::new(fam, &s2).unwrap(),
                q: point(&mut r),
                line: (point(&mut r), point(&mut r)),
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let cs = cases();
    let mut g = c.benchmark_group("geometry_roots");
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(2));
    g.sample_size(20);

    g.bench_function("cubic/bounding_box/ballcurve", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| black_box(c.cubic.bounding_box())[1].x)
                .sum::<f64>()
        })
    });
    g.bench_function("cubic/bounding_box/kurbo", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| black_box(c.kurbo.bounding_box()).x1)
                .sum::<f64>()
        })
    });
    g.bench_function("cubic/nearest_1e-9/ballcurve", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.cubic.nearest(c.q, 1e-9).unwrap().1)
                .sum::<f64>()
        })
    });
    g.bench_function("cubic/nearest_1e-9/kurbo", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.kurbo.nearest(kp(c.q), 1e-9).distance_sq)
                .sum::<f64>()
        })
    });
    g.bench_function("cubic/intersect_line/ballcurve", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.cubic.intersect_line(c.line.0, c.line.1).unwrap().len())
                .sum::<usize>()
        })
    });
    g.bench_function("cubic/intersect_cubic_1e-9/ballcurve", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.cubic.intersect(&c.other, 1e-9).unwrap().len())
                .sum::<usize>()
        })
    });
    g.bench_function("cubic/inflections/ballcurve", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.cubic.inflections().len())
                .sum::<usize>()
        })
    });
    g.bench_function("sextic/bounding_box", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| black_box(c.sextic.bounding_box())[1].x)
                .sum::<f64>()
        })
    });
    g.bench_function("sextic/nearest_1e-9", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.sextic.nearest(c.q, 1e-9).unwrap().1)
                .sum::<f64>()
        })
    });
    g.bench_function("sextic/intersect_line", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.sextic.intersect_line(c.line.0, c.line.1).unwrap().len())
                .sum::<usize>()
        })
    });
    g.bench_function("sextic/intersect_sextic_1e-9", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.sextic.intersect(&c.other_sextic, 1e-9).unwrap().len())
                .sum::<usize>()
        })
    });
    g.bench_function("sextic/self_intersections_1e-9", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.sextic.self_intersections(1e-9).unwrap().len())
                .sum::<usize>()
        })
    });
    g.bench_function("sextic/inflections", |b| {
        b.iter(|| {
            cs.iter()
                .map(|c| c.sextic.inflections().len())
                .sum::<usize>()
        })
    });
    g.finish();
}

fn benches() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
}

criterion_main!(benches);
