//! SVG path data (`std` only): `M x y C x₁ y₁ x₂ y₂ x₃ y₃ …`.

use core::fmt::Write;
use std::string::String;

use super::{GeoPoint, Planar};
use crate::error::Error;
use crate::Curve;

/// Appends `x` in the shortest form that reads back to the same number (Rust's `Display`),
/// as `f32` for `f32` points.
fn number<P: GeoPoint>(s: &mut String, x: f64) {
    // Writing to a String cannot fail.
    let _ = if P::ROUNDING > 0.0 {
        write!(s, "{}", x as f32)
    } else {
        write!(s, "{x}")
    };
}

impl<P: Planar> Curve<P> {
    /// The curve as SVG path data, `M x y C x₁ y₁ x₂ y₂ x₃ y₃ C …`, from
    /// [`to_cubics`](Self::to_cubics): within Hausdorff distance `tol` of the curve,
    /// numbers in the shortest form that reads back exactly (as `f32` for `f32` points).
    /// Also what Canvas `Path2D`, PDF and font tools take.
    ///
    /// Errors as [`to_cubics`](Self::to_cubics).
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// let c = Curve::bezier(&[DVec2::ZERO, DVec2::new(1.5, 2.), DVec2::new(3., 0.)])?;
    /// assert_eq!(c.to_svg_path(1e-3)?, "M0 0 C1 1.3333333333333333 2 1.3333333333333333 3 0");
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn to_svg_path(&self, tol: f64) -> Result<String, Error> {
        path_data(self.bezier_points()[0], |f| self.to_cubics(tol, f))
    }
}

/// `M x y C …` from the start point `p0` and the cubic pieces `cubics` emits (each starting
/// where the previous one ends): curves and splines alike.
pub(crate) fn path_data<P: Planar>(
    p0: P,
    cubics: impl FnOnce(&mut dyn FnMut([P; 4])) -> Result<(), Error>,
) -> Result<String, Error> {
    let mut s = String::from("M");
    let p0 = p0.to_f64v();
    number::<P>(&mut s, p0.x);
    s.push(' ');
    number::<P>(&mut s, p0.y);
    cubics(&mut |seg| {
        s.push_str(" C");
        for (i, p) in seg[1..].iter().enumerate() {
            let v = p.to_f64v();
            if i > 0 {
                s.push(' ');
            }
            number::<P>(&mut s, v.x);
            s.push(' ');
            number::<P>(&mut s, v.y);
        }
    })?;
    Ok(s)
}
