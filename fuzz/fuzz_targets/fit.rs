//! Energies, the optimal shape parameters and fitting: `ballcurve::fit`.
#![no_main]

use ballcurve::fit::{self, Energy};
use ballcurve::glam::DVec2;
use ballcurve::Curve;
use ballcurve_fuzz::{check_error, family_in_range, points_in_range, Input};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    let n = inp.degree().min(30);
    let family = inp.family(n.min(24));
    let pts: Vec<DVec2> = inp.points(n + 1);
    let energy = if inp.byte() % 2 == 0 {
        Energy::Bending
    } else {
        Energy::Jerk
    };
    if let Ok(c) = Curve::new(family, &pts) {
        let (b, j) = (fit::bending_energy(&c), fit::jerk_energy(&c));
        if points_in_range(&pts) && family_in_range::<f64>(family, n) {
            // |V| ≤ 1e106 in range, so the energies stay below 1e250
            assert!(
                b.is_finite() && j.is_finite() && b >= -1e-9 * b.abs().max(1.0),
                "{b} {j}"
            );
        }
        match c.with_min_energy() {
            Ok(m) => assert_eq!(m.points(), c.points()),
            Err(e) => check_error(&e),
        }
    }
    match fit::min_energy_parameter(family, &pts, energy) {
        Ok(p) => assert!(
            family.with_parameter(p).validate(n).is_ok(),
            "{p} inadmissible"
        ),
        Err(e) => check_error(&e),
    }
    let samples: Vec<(f64, DVec2)> = (0..inp.byte() % 12)
        .map(|_| (inp.t(), inp.point()))
        .collect();
    match fit::best_parameter(family, &pts, &samples) {
        Ok(p) => assert!(
            family.with_parameter(p).validate(n).is_ok(),
            "{p} inadmissible"
        ),
        Err(e) => check_error(&e),
    }
    // fitting on a short point sequence
    let len = (inp.byte() % 24) as usize;
    let data: Vec<DVec2> = inp.points(len);
    let tol = match inp.byte() % 4 {
        0 => inp.float(),
        _ => 10f64.powi(-((inp.byte() % 10) as i32)),
    };
    let degree = (inp.byte() % 9) as usize;
    match fit::fit_curve(&data, family, degree, tol) {
        Ok(f) => {
            assert_eq!(f.parameters.len(), data.len());
            assert!(f.max_error.is_finite());
        }
        Err(e) => check_error(&e),
    }
    match fit::fit_spline(&data, family, degree, tol) {
        Ok(s) => assert!(s.len() >= 1 && s.len() < data.len()),
        Err(e) => check_error(&e),
    }
});
