//! The geometry toolkit of the core ([`ballcurve::geometry`]) on a [`Shape`]: bounding box,
//! extrema, arc length, area, curvature, inflections, nearest point, line and curve
//! intersections (the export operations are in `export.rs`).
//!
//! Operations that exist in any dimension (box, extrema, flattening, cubic export, unsigned
//! curvature) run on the shape's `Curve<DVec3>` (a 2D curve has `z = 0`, which changes none
//! of them); the planar ones (area, signed curvature, inflections, intersections) on a
//! `Curve<DVec2>` of the same Bézier polygon's `(x, y)`, built at the first such call and kept
//! in the shape. A 3D curve there is refused with a `TypeError` naming it (`this` or
//! `other`). The arc length (`length`, `lengthRange`, `tAtLength`) and the nearest point
//! (`project`) of a 2D curve run on that planar curve too, where they are markedly faster
//! (`Shape::plane`); a 3D curve's on its `Curve<DVec3>`.
//!
//! `bbox`, `project` and `intersectLine` are small calls whose cost was mostly making their
//! result objects and arrays through the boundary: their raw versions here write plain
//! numbers to a scratch buffer that the package's JavaScript glue (`scripts/glue.js`,
//! appended to the generated module by the build) reads into the result.

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{Curve, Family};
use core::cell::Cell;

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::args::{check_finite, check_t};
use crate::error::Error;
use crate::flat::Shape;

/// The default tolerance of `length`, `lengthRange`, `tAtLength`, `project`, `intersect` and
/// `selfIntersections` (length units).
pub(crate) const DEFAULT_TOL: f64 = 1e-9;

#[wasm_bindgen]
extern "C" {
    /// A curve object of this package as seen from Rust: only `toBezier()` is called.
    type CurveLike;

    /// `c.toBezier()`, exceptions caught (a freed curve, a foreign object).
    #[wasm_bindgen(catch, method, structural, js_name = toBezier)]
    fn to_bezier_of(c: &CurveLike) -> Result<JsValue, JsValue>;

    /// `c.dim`, exceptions caught.
    #[wasm_bindgen(catch, method, structural, getter, js_name = dim)]
    fn dim_of(c: &CurveLike) -> Result<JsValue, JsValue>;

}

/// `tol`: the default when omitted (`undefined`), else a number (checked by the core: finite
/// and `> 0`); anything else (`null` too) is a `TypeError` naming `tol` (never coerced, so
/// that `length(true)` is not `length(1)`).
pub(crate) fn tol_arg(tol: JsValue) -> Result<f64, Error> {
    let kind = match tol.as_f64() {
        Some(_) => 0,
        None if tol.is_undefined() => 1,
        None => 2,
    };
    Tol(tol.as_f64().unwrap_or(0.0), kind).value()
}

/// A tolerance from the glue (`scripts/glue.js`, `__bcTolKind`), passed as plain numbers instead
/// of a `JsValue` (whose reading through the boundary was a twentieth of a `length()` or
/// `project()` call): `Tol(x, 0)` for a number `x`, `Tol(_, 1)` for `undefined` (the
/// default), `Tol(_, 2)` for anything else, a `TypeError` naming `tol` ([`tol_arg`]'s rule),
/// raised here so that the other arguments are checked first, as before.
pub(crate) struct Tol(pub(crate) f64, pub(crate) u32);

impl Tol {
    fn value(self) -> Result<f64, Error> {
        match self.1 {
            0 => Ok(self.0),
            1 => Ok(DEFAULT_TOL),
            _ => Err(Error::NumberType("tol")),
        }
    }
}

/// A query point from the glue: `[len, x, y, z]`, `len` the length of the caller's array
/// (`-1`: not an array), its first three entries converted by JavaScript (`NaN` where
/// missing). Accepted when `len = dim` and the `dim` coordinates are finite (`z = 0` in 2D).
fn point_arg(name: &'static str, dim: usize, v: [f64; 4]) -> Result<DVec3, Error> {
    let [len, x, y, z] = v;
    if len.is_nan() || len < 0.0 {
        return Err(Error::ArrayType(name));
    }
    if len != dim as f64 {
        return Err(ballcurve::Error::Length {
            name,
            expected: dim,
            actual: len as usize,
        }
        .into());
    }
    let c = [x, y, if dim == 3 { z } else { 0.0 }];
    // The common case without a call; the error names the first bad coordinate.
    if !(x.is_finite() && y.is_finite() && c[2].is_finite()) {
        check_finite(name, &c[..dim])?;
    }
    Ok(DVec3::from_array(c))
}

/// Numbers the raw calls (`bbox`, `project`, `intersectLine`) leave for the JavaScript glue.
pub(crate) const SCRATCH: usize = 32;

thread_local! {
    /// The raw calls' results, read by the glue through a view of the module's memory at
    /// [`scratch_address`]: no array or object is made in Rust, and none crosses the
    /// boundary (those were most of the time of a `bbox()` or `intersectLine()` call).
    static SCRATCH_BUF: Cell<[f64; SCRATCH]> = const { Cell::new([0.0; SCRATCH]) };
}

/// `values` into the start of the scratch buffer (the rest is left as it is: the glue reads
/// only what the call reports).
#[inline(always)]
fn write_scratch(values: &[f64]) {
    SCRATCH_BUF.with(|s| {
        let s: &Cell<[f64]> = s;
        for (c, v) in s.as_slice_of_cells().iter().zip(values) {
            c.set(*v);
        }
    });
}

/// The address of the scratch buffer in the module's memory (for the glue's view).
#[wasm_bindgen(js_name = "__scratchAddress", skip_typescript)]
pub fn scratch_address() -> usize {
    SCRATCH_BUF.with(|s| s.as_ptr() as usize)
}

/// The planar curve of a 2D Bézier polygon (`Family::Bernstein`: the polygon is its own
/// control polygon, so the curve is the same polynomial bit for bit), at most
/// `MAX_POINTS` points.
fn planar_from_bezier(v: impl Iterator<Item = DVec2>) -> Result<Curve<DVec2>, Error> {
    let mut pts = [DVec2::ZERO; ballcurve::basis::MAX_POINTS];
    let mut n = 0;
    for (p, c) in pts.iter_mut().zip(v) {
        *p = c;
        n += 1;
    }
    Ok(Curve::new(Family::Bernstein, &pts[..n])?)
}

/// The planar curve of `other`, a live 2D curve of this package (its `toBezier()`), else a
/// `TypeError` naming `other`. A freed curve (`__wbg_ptr` is 0) is refused before any of its
/// methods is called.
fn planar_of(other: &JsValue) -> Result<Curve<DVec2>, Error> {
    let not_curve = || Error::CurveType("other");
    if !other.is_object() {
        return Err(not_curve());
    }
    let ptr =
        js_sys::Reflect::get(other, &JsValue::from_str("__wbg_ptr")).map_err(|_| not_curve())?;
    if ptr.as_f64().is_none() {
        return Err(not_curve());
    }
    if ptr.as_f64() == Some(0.0) {
        return Err(Error::Freed("other"));
    }
    let o: &CurveLike = other.unchecked_ref();
    match o.dim_of().map(|d| d.as_f64()) {
        Ok(Some(2.0)) => {}
        Ok(Some(3.0)) => return Err(Error::NotPlanar("other")),
        _ => return Err(not_curve()),
    }
    let v = o
        .to_bezier_of()
        .ok()
        .and_then(|v| v.dyn_into::<Float64Array>().ok())
        .ok_or_else(not_curve)?;
    let len = v.length() as usize;
    if len % 2 != 0 || !(4..=2 * ballcurve::basis::MAX_POINTS).contains(&len) {
        return Err(not_curve());
    }
    let v = v.to_vec();
    check_finite("other", &v)?;
    planar_from_bezier(v.chunks_exact(2).map(|c| DVec2::new(c[0], c[1])))
}

/// Pairs `(t, u)` flat: `[t0, u0, t1, u1, …]`.
fn pairs_flat(tu: &[(f64, f64)]) -> Float64Array {
    let flat: Vec<f64> = tu.iter().flat_map(|&(t, u)| [t, u]).collect();
    Float64Array::from(&flat[..])
}

impl Shape {
    /// The planar curve of this 2D shape, made once; `TypeError` naming `name` for a 3D one.
    pub(crate) fn planar(&self, name: &'static str) -> Result<&Curve<DVec2>, Error> {
        if self.dim() != 2 {
            return Err(Error::NotPlanar(name));
        }
        if let Some(c) = self.planar.get() {
            return Ok(c);
        }
        let c = planar_from_bezier(self.curve().bezier_points().iter().map(|p| p.truncate()))?;
        Ok(self.planar.get_or_init(|| c))
    }

    /// The planar curve of a 2D shape (`None` in 3D), for the arc length and the nearest
    /// point: on the `z = 0` curve in 3D the arc length finds the zeros of `q = p′·p′`
    /// (degree `2k`) where in 2D it needs those of `w = p′ₓ + i·p′_y` (degree `k`), and the
    /// squared distance of the nearest point has one more coordinate. wasm/README.md, "Size":
    /// what the second copy of these two costs and gains.
    fn plane(&self) -> Option<&Curve<DVec2>> {
        if self.dim() == 2 {
            self.planar("this").ok()
        } else {
            None
        }
    }

    /// The tight bounding box over `t ∈ [0, 1]` into the scratch buffer (`[min x, min y,
    /// min z, max x, max y, max z]`); returns `dim` (`bbox()` in the glue reads it).
    #[inline(never)]
    pub(crate) fn bbox_raw(&self) -> usize {
        let [lo, hi] = self.curve().bounding_box();
        write_scratch(&[lo.x, lo.y, lo.z, hi.x, hi.y, hi.z]);
        self.dim()
    }

    /// The parameters in `(0, 1)` where a coordinate's derivative vanishes, ascending (the
    /// `z` of a 2D curve vanishes identically and contributes none).
    #[inline(never)]
    pub(crate) fn extrema(&self) -> Float64Array {
        Float64Array::from(&self.curve().extrema()[..])
    }

    /// The arc length over `[t0, t1]` (`None`: `[0, 1]`) within `tol`.
    #[inline(never)]
    pub(crate) fn length(&self, range: Option<(f64, f64)>, tol: Tol) -> Result<f64, Error> {
        let tol = tol.value()?;
        let (t0, t1) = range.unwrap_or((0.0, 1.0));
        Ok(match self.plane() {
            Some(c) => c.arc_length_range(t0, t1, tol)?,
            None => self.curve().arc_length_range(t0, t1, tol)?,
        })
    }

    /// The `t` whose arc length from 0 is `s`, within `tol` in length.
    #[inline(never)]
    pub(crate) fn t_at_length(&self, s: f64, tol: Tol) -> Result<f64, Error> {
        let tol = tol.value()?;
        Ok(match self.plane() {
            Some(c) => c.inverse_arc_length(s, tol)?,
            None => self.curve().inverse_arc_length(s, tol)?,
        })
    }

    /// The signed area between the curve and its chord (2D).
    #[inline(never)]
    pub(crate) fn area(&self) -> Result<f64, Error> {
        Ok(self.planar("this")?.signed_area())
    }

    /// The curvature at `t`: signed in 2D, `|p′ × p″| / |p′|³` in 3D.
    #[inline(never)]
    pub(crate) fn curvature(&self, t: f64) -> Result<f64, Error> {
        check_t(t)?;
        Ok(if self.dim() == 2 {
            self.planar("this")?.curvature(t)
        } else {
            self.curve().curvature(t)
        })
    }

    /// The parameters in `(0, 1)` where the curvature changes sign (2D).
    #[inline(never)]
    pub(crate) fn inflections(&self) -> Result<Float64Array, Error> {
        Ok(Float64Array::from(&self.planar("this")?.inflections()[..]))
    }

    /// The global nearest point of the curve to `q` (`[len, x, y, z]`, see [`point_arg`])
    /// into the scratch buffer (`[t, distance, px, py, pz]`); returns `dim` (`project()`
    /// in the glue reads it).
    #[inline(never)]
    pub(crate) fn project_raw(&self, q: [f64; 4], tol: Tol) -> Result<usize, Error> {
        let q = point_arg("q", self.dim(), q)?;
        let tol = tol.value()?;
        let (t, distance, p) = match self.plane() {
            Some(c) => {
                let (t, d) = c.nearest(q.truncate(), tol)?;
                (t, d, c.eval(t).extend(0.0))
            }
            None => {
                let (t, d) = self.curve().nearest(q, tol)?;
                (t, d, self.curve().eval(t))
            }
        };
        write_scratch(&[t, distance, p.x, p.y, p.z]);
        Ok(self.dim())
    }

    /// The parameters where the curve meets the line through `a` and `b` (2D), into the
    /// scratch buffer; returns their number (`intersectLine()` in the glue reads them).
    #[inline(never)]
    pub(crate) fn intersect_line_raw(&self, a: [f64; 4], b: [f64; 4]) -> Result<usize, Error> {
        let c = self.planar("this")?;
        let a = point_arg("a", 2, a)?.truncate();
        let b = point_arg("b", 2, b)?.truncate();
        let ts = c.intersect_line(a, b)?;
        let n = ts.len().min(SCRATCH);
        write_scratch(&ts[..n]);
        Ok(n)
    }

    /// `[t0, u0, t1, u1, …]` with `this(t) = other(u)` (2D); `other` any curve of this package.
    #[inline(never)]
    pub(crate) fn intersect(&self, other: &JsValue, tol: JsValue) -> Result<Float64Array, Error> {
        let c = self.planar("this")?;
        let o = planar_of(other)?;
        Ok(pairs_flat(&c.intersect(&o, tol_arg(tol)?)?))
    }

    /// `[t0, u0, …]` with `t < u` and `this(t) = this(u)` (2D).
    #[inline(never)]
    pub(crate) fn self_intersections(&self, tol: JsValue) -> Result<Float64Array, Error> {
        let c = self.planar("this")?;
        Ok(pairs_flat(&c.self_intersections(tol_arg(tol)?)?))
    }
}
