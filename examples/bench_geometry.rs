//! Side-by-side geometry table for BENCHMARKS.md: ballcurve against kurbo (and lyon_geom for
//! cubic–cubic intersection, which kurbo lacks) on the same 1000 random cubic Béziers in a
//! 100 × 100 box, then ballcurve alone on sextic α/β curves. For each operation: time per call
//! (median of interleaved reps, each rep one pass over all curves), and the measured error of
//! each library against references computed here independently of both (adaptive
//! Gauss–Legendre to 1e−14 for lengths, dense sampling + Newton for nearest distances,
//! dense sampling for flattening deviation), and segment counts.
//!
//! ```text
//! cargo run --release --example bench_geometry            # 15 reps
//! cargo run --release --example bench_geometry -- 3       # reps (CI smoke: 1)
//! ```
//! (`cargo xtask bench-compare --geometry` runs it.)

use std::hint::black_box;
use std::time::Instant;

use ballcurve::glam::DVec2;
use ballcurve::{Curve, Family};
use kurbo::{ParamCurve, ParamCurveArclen, ParamCurveNearest, Shape};

#[path = "../benches/support/workload.rs"]
mod workload;

#[path = "../benches/support/reference_length.rs"]
mod reference_length;
use reference_length::reference_length;

/// Median, min of `reps` timings (ns per call) of `f` run over `calls` calls.
fn time(reps: usize, calls: usize, mut f: impl FnMut() -> f64) -> (f64, f64) {
    let mut v: Vec<f64> = (0..reps)
        .map(|_| {
            black_box(f());
            let t0 = Instant::now();
            black_box(f());
            t0.elapsed().as_nanos() as f64 / calls as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0])
}

/// Distance from `q` to the curve: the best of 20 000 samples polished by Newton steps on
/// `(p − q)·p′` (reference only).
fn ref_distance(p: &dyn Fn(f64) -> DVec2, q: DVec2) -> f64 {
    let n = 20_000;
    let mut best = (f64::INFINITY, 0.0);
    for i in 0..=n {
        let t = i as f64 / n as f64;
        let d = (p(t) - q).length();
        if d < best.0 {
            best = (d, t);
        }
    }
    let h = 1e-6;
    let mut t: f64 = best.1;
    for _ in 0..20 {
        let f = |t: f64| (p(t) - q).length_squared();
        let (f0, fm, fp) = (f(t), f((t - h).max(0.0)), f((t + h).min(1.0)));
        let g = (fp - fm) / (2.0 * h);
        let c = (fp - 2.0 * f0 + fm) / (h * h);
        if c <= 0.0 {
            break;
        }
        t = (t - g / c).clamp(0.0, 1.0);
    }
    best.0.min((p(t) - q).length())
}

/// Largest distance between the curve and a polyline (both directions, dense samples).
fn deviation(p: &dyn Fn(f64) -> DVec2, poly: &[DVec2]) -> f64 {
    let seg = |a: DVec2, b: DVec2, x: DVec2| {
        let ab = b - a;
        let u = if ab.length_squared() > 0.0 {
            ((x - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + ab * u - x).length()
    };
    let mut worst: f64 = 0.0;
    for i in 0..=4000 {
        let x = p(i as f64 / 4000.0);
        let d = poly
            .windows(2)
            .map(|w| seg(w[0], w[1], x))
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(d);
    }
    // Polyline points (vertices and segment midpoints) to the curve.
    for w in poly.windows(2) {
        for x in [w[0], (w[0] + w[1]) / 2.0] {
            worst = worst.max(ref_distance(p, x));
        }
    }
    worst
}

fn cpu() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = info
        .lines()
        .find_map(|l| l.strip_prefix("model name"))
        .map(|l| l.trim_start_matches([' ', '\t', ':']).to_string())
        .unwrap_or_else(|| "unknown CPU".into());
    let mut feats: Vec<&str> = ["avx512f", "avx2", "fma"]
        .into_iter()
        .filter(|f| info.split_whitespace().any(|w| w == *f))
        .collect();
    feats.dedup();
    format!("{model} ({})", feats.join(", "))
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(15)
        .max(1);
    let pts = workload::cubics(1);
    let ours = workload::ours(&pts);
    let kur = workload::kurbo(&pts);
    let lyon = workload::lyon(&pts);
    let qs = workload::queries(2);
    let kq: Vec<kurbo::Point> = qs.iter().map(|q| kurbo::Point::new(q.x, q.y)).collect();
    let n = ours.len();
    let kpt = |p: kurbo::Point| DVec2::new(p.x, p.y);
    // The error study runs on the first ERR curves (the references are slow).
    const ERR: usize = 100;

    println!("Geometry, 1000 random cubic Béziers in a 100 × 100 box; {}; {reps} reps; `cargo run --release --example bench_geometry -- {reps}`\n", cpu());
    println!("| operation | ballcurve ns/call | kurbo ns/call | ratio kurbo/ballcurve | ballcurve max error | kurbo max error |");
    println!("|---|---|---|---|---|---|");

    for tol in [1e-9, 1e-6] {
        let (a, _) = time(reps, n, || {
            ours.iter().map(|c| c.arc_length(tol).unwrap_or(0.0)).sum()
        });
        let (b, _) = time(reps, n, || kur.iter().map(|c| c.arclen(tol)).sum());
        let (mut ea, mut eb) = (0.0f64, 0.0f64);
        for i in 0..ERR {
            let c = ours[i];
            let r = reference_length(&|t| c.deriv(t).length(), 0.0, 1.0, 1e-15, 0);
            ea = ea.max((c.arc_length(tol).unwrap_or(f64::NAN) - r).abs());
            eb = eb.max((kur[i].arclen(tol) - r).abs());
        }
        println!(
            "| `arc_length({tol:e})` / `arclen` | {a:.0} | {b:.0} | {:.2} | {ea:.1e} | {eb:.1e} |",
            b / a
        );
    }
    {
        let (a, _) = time(reps, n, || {
            ours.iter()
                .zip(&qs)
                .map(|(c, q)| c.nearest(*q, 1e-9).map_or(0.0, |r| r.1))
                .sum()
        });
        let (b, _) = time(reps, n, || {
            kur.iter()
                .zip(&kq)
                .map(|(c, q)| c.nearest(*q, 1e-9).distance_sq)
                .sum()
        });
        let (mut ea, mut eb) = (0.0f64, 0.0f64);
        for i in 0..ERR {
            let c = ours[i];
            let r = ref_distance(&|t| c.eval(t), qs[i]);
            ea = ea.max((c.nearest(qs[i], 1e-9).map_or(f64::NAN, |r| r.1) - r).abs());
            eb = eb.max((kur[i].nearest(kq[i], 1e-9).distance_sq.sqrt() - r).abs());
        }
        println!(
            "| `nearest(q, 1e-9)` | {a:.0} | {b:.0} | {:.2} | {ea:.1e} | {eb:.1e} |",
            b / a
        );
    }
    {
        let (a, _) = time(reps, n, || ours.iter().map(|c| c.bounding_box()[1].x).sum());
        let (b, _) = time(reps, n, || kur.iter().map(|c| c.bounding_box().x1).sum());
        let (mut ea, mut eb) = (0.0f64, 0.0f64);
        for i in 0..ERR {
            // Reference: dense samples (an inner box) widened by Newton on each coordinate.
            let c = ours[i];
            let [lo, hi] = c.bounding_box();
            let k = kur[i].bounding_box();
            let mut rlo = DVec2::splat(f64::INFINITY);
            let mut rhi = DVec2::splat(f64::NEG_INFINITY);
            for j in 0..=100_000 {
                let p = c.eval(j as f64 / 100_000.0);
                rlo = rlo.min(p);
                rhi = rhi.max(p);
            }
            let e = |x: DVec2, y: DVec2| (x - y).abs().max_element();
            ea = ea.max(e(lo, rlo)).max(e(hi, rhi));
            eb = eb
                .max(e(DVec2::new(k.x0, k.y0), rlo))
                .max(e(DVec2::new(k.x1, k.y1), rhi));
        }
        println!("| `bounding_box()` | {a:.0} | {b:.0} | {:.2} | {ea:.1e} (vs 10⁵ samples) | {eb:.1e} (vs 10⁵ samples) |", b / a);
    }
    for tol in [0.25, 1e-3] {
        let mut segs_a = 0usize;
        let mut segs_b = 0usize;
        let (a, _) = time(reps, n, || {
            let mut k = 0usize;
            for c in &ours {
                let _ = c.flatten(tol, |p: DVec2| {
                    black_box(p);
                    k += 1
                });
            }
            segs_a = k - n;
            k as f64
        });
        let (b, _) = time(reps, n, || {
            let mut k = 0usize;
            for c in &kur {
                kurbo::flatten(c.path_elements(tol), tol, |el| {
                    black_box(el);
                    k += 1
                });
            }
            segs_b = k - n;
            k as f64
        });
        let (mut ea, mut eb) = (0.0f64, 0.0f64);
        for i in 0..ERR.min(30) {
            let c = ours[i];
            let mut pa = Vec::new();
            let _ = c.flatten(tol, |p: DVec2| pa.push(p));
            let mut pb = Vec::new();
            kurbo::flatten(kur[i].path_elements(tol), tol, |el| match el {
                kurbo::PathEl::MoveTo(p) | kurbo::PathEl::LineTo(p) => pb.push(kpt(p)),
                _ => {}
            });
            ea = ea.max(deviation(&|t| c.eval(t), &pa));
            eb = eb.max(deviation(&|t| c.eval(t), &pb));
        }
        let (sa, sb) = (segs_a as f64 / n as f64, segs_b as f64 / n as f64);
        println!(
            "| `flatten({tol})`: ns/segment (segments/curve) | {:.1} ({sa:.1}) | {:.1} ({sb:.1}) | {:.2} per segment, {:.2} per curve | {ea:.2e} ≤ {tol} | {eb:.2e} |",
            a / sa, b / sb, (b / sb) / (a / sa), b / a
        );
    }
    {
        let pairs = n - 1;
        let (a, _) = time(reps, pairs, || {
            (0..pairs)
                .map(|i| ours[i].intersect(&ours[i + 1], 1e-9).map_or(0, |r| r.len()) as f64)
                .sum()
        });
        let (b, _) = time(reps, pairs, || {
            (0..pairs)
                .map(|i| lyon[i].cubic_intersections_t(&lyon[i + 1]).len() as f64)
                .sum()
        });
        let (mut ea, mut eb) = (0.0f64, 0.0f64);
        let (mut ka, mut kb) = (0usize, 0usize);
        for i in 0..pairs {
            let (c, d) = (ours[i], ours[i + 1]);
            if let Ok(r) = c.intersect(&d, 1e-9) {
                ka += r.len();
                for &(t, u) in r.iter() {
                    ea = ea.max((c.eval(t) - d.eval(u)).length());
                }
            }
            for (t, u) in lyon[i].cubic_intersections_t(&lyon[i + 1]) {
                kb += 1;
                eb = eb.max((c.eval(t) - d.eval(u)).length());
            }
        }
        println!("| cubic–cubic `intersect(1e-9)` vs lyon_geom `cubic_intersections_t` ({ka} / {kb} points) | {a:.0} | {b:.0} (lyon_geom) | {:.2} | {ea:.1e} (\\|p(t) − r(u)\\|) | {eb:.1e} |", b / a);
    }

    println!("\nSextic curves (ballcurve alone), 1000 random polygons in the box:\n");
    println!("| operation | α = 1/4 ns/call | β = 1/2 ns/call |");
    println!("|---|---|---|");
    let fams = [
        workload::sextics(3, Family::Alpha(0.25)),
        workload::sextics(3, Family::Beta(0.5)),
    ];
    type Measure<'a> = &'a dyn Fn(&[Curve<DVec2>]) -> (f64, f64);
    let row = |name: &str, f: Measure| {
        let (a, b) = (f(&fams[0]), f(&fams[1]));
        println!(
            "| {name} | {:.0}{} | {:.0}{} |",
            a.0,
            extra(a.1),
            b.0,
            extra(b.1)
        );
    };
    fn extra(segments: f64) -> String {
        if segments > 0.0 {
            format!(" per segment ({segments:.1} segments/curve)")
        } else {
            String::new()
        }
    }
    row("`arc_length(1e-9)`", &|cs| {
        (
            time(reps, n, || {
                cs.iter().map(|c| c.arc_length(1e-9).unwrap_or(0.0)).sum()
            })
            .0,
            0.0,
        )
    });
    row("`nearest(q, 1e-9)`", &|cs| {
        (
            time(reps, n, || {
                cs.iter()
                    .zip(&qs)
                    .map(|(c, q)| c.nearest(*q, 1e-9).map_or(0.0, |r| r.1))
                    .sum()
            })
            .0,
            0.0,
        )
    });
    row("`bounding_box()`", &|cs| {
        (
            time(reps, n, || cs.iter().map(|c| c.bounding_box()[1].x).sum()).0,
            0.0,
        )
    });
    for tol in [0.25, 1e-3] {
        let name = format!("`flatten({tol})`");
        row(&name, &|cs| {
            let mut segs = 0usize;
            let (t, _) = time(reps, n, || {
                let mut k = 0usize;
                for c in cs {
                    let _ = c.flatten(tol, |p: DVec2| {
                        black_box(p);
                        k += 1
                    });
                }
                segs = k - n;
                k as f64
            });
            let per = segs as f64 / n as f64;
            (t / per, per)
        });
    }
    let _ = kur[0].eval(0.5);
}
