//! The geometry workloads shared by the criterion bench `geometry` and the side-by-side
//! harness `examples/bench_geometry.rs`: the same curves for ballcurve and its peers
//! (kurbo, lyon_geom), from a fixed seed.

#![allow(dead_code)]

use ballcurve::glam::DVec2;
use ballcurve::{Curve, Family};

/// How many curves a workload holds.
pub const CURVES: usize = 1000;

/// A small deterministic generator (64-bit LCG, top 53 bits), so every run and every
/// library sees the same curves.
pub struct Lcg(u64);

impl Lcg {
    pub fn new(seed: u64) -> Self {
        Lcg(seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407))
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A point in the 100 × 100 box.
    pub fn point(&mut self) -> DVec2 {
        DVec2::new(100.0 * self.next_f64(), 100.0 * self.next_f64())
    }
}

/// `CURVES` random cubic Bézier control polygons in the 100 × 100 box.
pub fn cubics(seed: u64) -> Vec<[DVec2; 4]> {
    let mut g = Lcg::new(seed);
    (0..CURVES)
        .map(|_| [g.point(), g.point(), g.point(), g.point()])
        .collect()
}

/// `CURVES` random query points in the box.
pub fn queries(seed: u64) -> Vec<DVec2> {
    let mut g = Lcg::new(seed);
    (0..CURVES).map(|_| g.point()).collect()
}

/// `CURVES` random lines (two distinct points each) through the box.
pub fn lines(seed: u64) -> Vec<(DVec2, DVec2)> {
    let mut g = Lcg::new(seed);
    (0..CURVES).map(|_| (g.point(), g.point())).collect()
}

/// `CURVES` random sextic curves of `family` (α or β at the given value) in the box.
pub fn sextics(seed: u64, family: Family) -> Vec<Curve<DVec2>> {
    let mut g = Lcg::new(seed);
    (0..CURVES)
        .map(|_| {
            let p: Vec<DVec2> = (0..7).map(|_| g.point()).collect();
            Curve::new(family, &p).expect("admissible sextic")
        })
        .collect()
}

/// ballcurve's cubic Bézier curves of `cubics`.
pub fn ours(cubics: &[[DVec2; 4]]) -> Vec<Curve<DVec2>> {
    cubics
        .iter()
        .map(|c| Curve::bezier(c).expect("finite cubic"))
        .collect()
}

/// kurbo's `CubicBez` of the same control points.
pub fn kurbo(cubics: &[[DVec2; 4]]) -> Vec<kurbo::CubicBez> {
    let p = |v: DVec2| kurbo::Point::new(v.x, v.y);
    cubics
        .iter()
        .map(|c| kurbo::CubicBez::new(p(c[0]), p(c[1]), p(c[2]), p(c[3])))
        .collect()
}

/// lyon_geom's `CubicBezierSegment` of the same control points.
pub fn lyon(cubics: &[[DVec2; 4]]) -> Vec<lyon_geom::CubicBezierSegment<f64>> {
    let p = |v: DVec2| lyon_geom::point(v.x, v.y);
    cubics
        .iter()
        .map(|c| lyon_geom::CubicBezierSegment {
            from: p(c[0]),
            ctrl1: p(c[1]),
            ctrl2: p(c[2]),
            to: p(c[3]),
        })
        .collect()
}
