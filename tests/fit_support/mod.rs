//! Proptest strategies shared by tests/fit.rs and tests/spline.rs.

use ballcurve::glam::DVec2;
use ballcurve::{domain, Family};
use proptest::prelude::*;

/// Points on a 1/8 grid in [−8, 8]² (exact in `f64`).
pub fn grid_point() -> impl Strategy<Value = DVec2> {
    (-64i32..=64, -64i32..=64).prop_map(|(x, y)| DVec2::new(x as f64 / 8.0, y as f64 / 8.0))
}

/// Any family of degree `n`, with an admissible parameter (at least −3).
pub fn family_for(n: usize) -> impl Strategy<Value = Family> {
    let (alo, blo) = (
        domain::alpha(n).lo_f64().max(-3.0),
        domain::beta(n).lo_f64().max(-3.0),
    );
    prop_oneof![
        Just(Family::Bernstein),
        Just(Family::SaidBall),
        Just(Family::WangBall),
        (0.001f64..1.0).prop_map(move |u| Family::Alpha(alo + u * (1.0 - alo))),
        (0.001f64..1.0).prop_map(move |u| Family::Beta(blo + u * (1.0 - blo))),
    ]
}
