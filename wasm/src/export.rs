//! Export of a curve as other programs draw it: `flatten` (a polyline), `toCubics` (cubic
//! Bézier pieces) and `toSVGPath` (their SVG path data), through the core's
//! `Curve::flatten` / `Curve::to_cubics` on the shape's `Curve<DVec3>`.
//!
//! No float is formatted in the `.wasm`: `toSVGPath` rounds the coordinates to `digits`
//! decimals in Rust and has JavaScript's `Array.prototype.join` write them (its shortest
//! round-trip number text).

use ballcurve::glam::DVec3;
use js_sys::{Float64Array, JsString};
use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::flat::Shape;

/// The most coordinates `flatten`, `toCubics` and `toSVGPath` return (2²⁴ numbers, 128 MiB):
/// a tolerance that would need more is refused before any work.
const MAX_OUTPUT: usize = 1 << 24;

#[wasm_bindgen]
extern "C" {
    /// `Float64Array.prototype.join.call(v, sep)`: the numbers as JavaScript writes them
    /// (shortest round-trip text), separated by `sep`.
    #[wasm_bindgen(js_namespace = ["Float64Array", "prototype", "join"], js_name = call)]
    fn join_numbers(v: &Float64Array, sep: &str) -> JsString;
}

/// `10^digits` for `digits` an integer in `0..=15`, else a `RangeError` naming `digits`.
fn digits_scale(digits: f64) -> Result<f64, Error> {
    if digits.fract() == 0.0 && (0.0..=15.0).contains(&digits) {
        Ok(10f64.powi(digits as i32))
    } else {
        Err(ballcurve::Error::Range {
            name: "digits",
            value: digits,
            allowed: "an integer in 0..=15",
        }
        .into())
    }
}

/// `x` rounded to the decimals of `scale` (`10^digits`), `−0` as `0`; unchanged where
/// `x · scale` is too large to have a fraction.
#[inline]
fn round_to(x: f64, scale: f64) -> f64 {
    let y = x * scale;
    let r = if y.abs() < 4.5e15 {
        y.round() / scale
    } else {
        x
    };
    r + 0.0
}

/// The coordinates the callback-based export `f` emits, flat, refusing more than
/// [`MAX_OUTPUT`] numbers.
fn collect(
    f: impl FnOnce(&mut dyn FnMut(&[f64])) -> Result<(), ballcurve::Error>,
) -> Result<Vec<f64>, Error> {
    let mut out = Vec::new();
    let mut full = false;
    f(&mut |c: &[f64]| {
        if out.len() + c.len() > MAX_OUTPUT {
            full = true;
        } else {
            out.extend_from_slice(c);
        }
    })?;
    if full {
        return Err(Error::OutOfMemory(MAX_OUTPUT));
    }
    Ok(out)
}

/// A polyline, flat (`dim` numbers per vertex), from a core `flatten` on `DVec3` points.
pub(crate) fn polyline(
    dim: usize,
    flatten: impl FnOnce(&mut dyn FnMut(DVec3)) -> Result<(), ballcurve::Error>,
) -> Result<Float64Array, Error> {
    let out = collect(|emit| flatten(&mut |p: DVec3| emit(&p.to_array()[..dim])))?;
    Ok(Float64Array::from(&out[..]))
}

/// Cubic Bézier pieces, flat (4 points of `dim` numbers per piece), from a core `to_cubics`
/// on `DVec3` points.
pub(crate) fn cubics_flat(
    dim: usize,
    to_cubics: impl FnOnce(&mut dyn FnMut([DVec3; 4])) -> Result<(), ballcurve::Error>,
) -> Result<Vec<f64>, Error> {
    collect(|emit| {
        to_cubics(&mut |seg: [DVec3; 4]| {
            for p in seg {
                emit(&p.to_array()[..dim]);
            }
        })
    })
}

impl Shape {
    /// A polyline within `tol` of the curve, flat.
    #[inline(never)]
    pub(crate) fn flatten(&self, tol: f64) -> Result<Float64Array, Error> {
        polyline(self.dim(), |f| self.curve().flatten(tol, f))
    }

    /// Cubic Bézier pieces within `tol` of the curve, flat, 4 points per piece.
    #[inline(never)]
    pub(crate) fn to_cubics_flat(&self, tol: f64) -> Result<Vec<f64>, Error> {
        cubics_flat(self.dim(), |f| self.curve().to_cubics(tol, f))
    }

    /// `toCubics` as a `Float64Array`.
    #[inline(never)]
    pub(crate) fn to_cubics(&self, tol: f64) -> Result<Float64Array, Error> {
        Ok(Float64Array::from(&self.to_cubics_flat(tol)?[..]))
    }

    /// The SVG path `M x0 y0 C x1 y1 x2 y2 x3 y3 …` of `toCubics(tol)` (2D; one `C` command,
    /// its coordinate sextuples repeated for the following pieces), coordinates rounded to
    /// `digits` decimals (`None`: JavaScript's shortest round-trip text of each number).
    #[inline(never)]
    pub(crate) fn to_svg_path(&self, tol: f64, digits: Option<f64>) -> Result<JsString, Error> {
        self.planar("this")?;
        let scale = svg_scale(digits)?;
        svg_path(self.to_cubics_flat(tol)?, scale)
    }
}

/// The SVG path data of planar cubic pieces `c` (flat, 8 numbers per piece, each starting
/// where the previous ends), rounded to the decimals of `scale` (`10^digits`) if given.
pub(crate) fn svg_path(mut c: Vec<f64>, scale: Option<f64>) -> Result<JsString, Error> {
    if let Some(scale) = scale {
        for x in &mut c {
            *x = round_to(*x, scale);
        }
    }
    // Pieces of 8 numbers; the start of each piece after the first repeats the end of the
    // previous one and is left out.
    let mut rest = Vec::with_capacity(c.len());
    for piece in c.chunks_exact(8) {
        rest.extend_from_slice(&piece[2..]);
    }
    let head = Float64Array::from(c.get(..2).unwrap_or_default());
    let rest = Float64Array::from(&rest[..]);
    let d = JsString::from("M ").concat(&join_numbers(&head, " "));
    Ok(if rest.length() > 0 {
        d.concat(&" C ".into()).concat(&join_numbers(&rest, " "))
    } else {
        d
    })
}

/// `digits` as the scale `10^digits` of [`svg_path`] (`None` stays `None`).
pub(crate) fn svg_scale(digits: Option<f64>) -> Result<Option<f64>, Error> {
    digits.map(digits_scale).transpose()
}
