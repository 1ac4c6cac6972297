//! debug
use ballcurve::{glam::DVec2, Curve};
fn main() {
    let v = DVec2::new;
    let cusp = Curve::bezier(&[v(0.0, 0.0), v(1.0, 1.0), v(0.0, 1.0), v(1.0, 0.0)]).unwrap();
    println!(
        "{:?} {:?} {:?}",
        cusp.nearest(cusp.eval(0.5), 1e-12),
        cusp.eval(0.5),
        cusp.deriv(0.5)
    );
}
