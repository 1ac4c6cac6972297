//! Flat `Float64Array` coordinates ↔ points, and the one curve type behind every class.
//!
//! All three JavaScript classes hold a [`Shape`]: a core [`Curve<DVec3>`] (a 2D curve is
//! stored with `z = 0`) and its dimension. The core's arithmetic is coordinate-wise, so the
//! `x`, `y` of a 2D curve stored this way are bit for bit those of a `Curve<DVec2>`, and the
//! sextic classes' `Curve` with `Family::Alpha(α)` / `Family::Beta(β)` at degree 6 runs the
//! same code as the core's `AlphaCurve` / `BetaCurve` (the agreement test compares them bit
//! for bit). One non-generic type keeps the `.wasm` small: almost every operation exists
//! once (the arc length and the nearest point also for `Curve<DVec2>`, for 2D curves:
//! `geometry.rs`).
//!
//! Batch evaluation (`evalMany`, `derivMany` and their `Into` twins) runs the core's
//! vectorised [`Sampler`], one `Sampler<DVec2>` instance for both dimensions (`Batch`),
//! prepared once per curve and kept in the `Shape`.

use core::cell::OnceCell;

use ballcurve::basis::{MAX_DEGREE, MAX_POINTS};
use ballcurve::batch::Sampler;
use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{Curve, Family, Point};
use js_sys::{Array, Float64Array};
use wasm_bindgen::JsValue;

use crate::args::{check_t, space_of, Space};
use crate::error::Error;

/// The point with coordinates `c` (2 or 3 of them), `z = 0` in 2D.
#[inline]
pub(crate) fn read3(c: &[f64]) -> DVec3 {
    let mut p = DVec3::ZERO;
    for (k, v) in c.iter().enumerate().take(3) {
        p.set_coord(k, *v);
    }
    p
}

/// The points of `flat` (`dim` coordinates each) with `z = 0` in 2D, into `out`.
fn read_points(flat: &[f64], dim: usize, out: &mut [DVec3]) {
    for (p, c) in out.iter_mut().zip(flat.chunks_exact(dim.max(1))) {
        *p = read3(c);
    }
}

/// The first `dim` coordinates of each point, flat, as a new `Float64Array` (at most
/// [`MAX_TRIANGLE`] points).
#[inline(never)]
pub(crate) fn to_flat(pts: &[DVec3], dim: usize) -> Float64Array {
    let mut buf = [0.0; 3 * MAX_TRIANGLE];
    let mut len = 0;
    for (p, o) in pts.iter().zip(buf.chunks_exact_mut(dim.clamp(1, 3))) {
        o.copy_from_slice(&p.to_array()[..o.len()]);
        len += o.len();
    }
    Float64Array::from(buf.get(..len).unwrap_or_default())
}

/// The coordinates of one point (`dim` of them) as a new `Float64Array`.
#[inline(never)]
pub(crate) fn point_flat(p: DVec3, dim: usize) -> Float64Array {
    Float64Array::from(&p.to_array()[..dim.clamp(1, 3)])
}

/// The most points a flat result holds: the de Casteljau triangle of degree 24.
const MAX_TRIANGLE: usize = MAX_POINTS * (MAX_POINTS + 1) / 2;

/// The points of `flat`, a 2D or 3D array of `count` points (all finite), with `z = 0` in 2D,
/// and the dimension. Errors name the argument `name`.
pub(crate) fn points_arg(
    name: &'static str,
    count: usize,
    flat: &[f64],
) -> Result<([DVec3; MAX_POINTS], usize), Error> {
    let dim = match space_of(name, count, flat)? {
        Space::D2 => 2,
        Space::D3 => 3,
    };
    let mut pts = [DVec3::ZERO; MAX_POINTS];
    read_points(flat, dim, &mut pts);
    Ok((pts, dim))
}

/// The batch evaluators of a curve: one kernel instance, `Sampler<DVec2>`, serves both
/// dimensions (half the code of a `DVec3` instance besides): `xy` evaluates `(x, y)` and, for
/// a 3D curve, `z` evaluates `(z, z)`. Every coordinate is computed on its own (its own
/// reference point and coefficients), so the results are bit for bit those of a
/// `Sampler<DVec3>`.
#[derive(Clone, Copy, Debug)]
struct Batch {
    xy: Sampler<DVec2>,
    z: Option<Sampler<DVec2>>,
}

/// The sampler of the curve (or, with `derivative`, of its derivative) whose Bézier polygon
/// is `bezier` projected by `f`.
fn sampler(
    bezier: &[DVec3],
    derivative: bool,
    f: fn(DVec3) -> DVec2,
) -> Result<Sampler<DVec2>, ballcurve::Error> {
    let mut v = [DVec2::ZERO; MAX_POINTS];
    for (d, s) in v.iter_mut().zip(bezier) {
        *d = f(*s);
    }
    let v = v.get(..bezier.len()).unwrap_or_default();
    if derivative {
        Sampler::derivative(v)
    } else {
        Sampler::new(v)
    }
}

impl Batch {
    /// The evaluators of the curve (or, with `derivative`, of its derivative) with Bézier
    /// polygon `bezier`, in `dim` dimensions.
    #[inline(never)]
    fn new(bezier: &[DVec3], dim: usize, derivative: bool) -> Result<Batch, ballcurve::Error> {
        Ok(Batch {
            xy: sampler(bezier, derivative, DVec3::truncate)?,
            z: if dim == 3 {
                Some(sampler(bezier, derivative, |p| DVec2::splat(p.z))?)
            } else {
                None
            },
        })
    }
}

/// Parameters evaluated per kernel call in `many`: the chunk of 4096 `DVec3` outputs is
/// 96 KiB (the kernel's coefficients are prepared once per curve, so the chunk length only
/// trades the buffers' size against the per-chunk calls into JavaScript).
pub(crate) const CHUNK: usize = 4096;

/// A curve of any family and degree, 2D or 3D: what every class holds.
#[derive(Clone, Debug)]
pub(crate) struct Shape {
    curve: Curve<DVec3>,
    dim: usize,
    /// The batch evaluators, prepared at the first `evalMany` / `derivMany`.
    eval: OnceCell<Batch>,
    deriv: OnceCell<Batch>,
    /// The planar curve of a 2D shape's Bézier polygon, made at the first 2D-only geometry,
    /// arc-length or nearest-point call (`geometry.rs`).
    pub(crate) planar: OnceCell<Curve<DVec2>>,
}

impl Shape {
    /// A curve of `family` and degree `n` from the flat control points `flat` (argument
    /// `"points"`).
    #[inline(never)]
    pub(crate) fn new(family: Family, n: usize, flat: &[f64]) -> Result<Shape, Error> {
        let n = n.min(MAX_DEGREE);
        let (pts, dim) = points_arg("points", n + 1, flat)?;
        Ok(Shape::from_curve(Curve::new(family, &pts[..=n])?, dim))
    }

    pub(crate) fn from_curve(curve: Curve<DVec3>, dim: usize) -> Shape {
        Shape {
            curve,
            dim,
            eval: OnceCell::new(),
            deriv: OnceCell::new(),
            planar: OnceCell::new(),
        }
    }

    /// The core curve (a 2D curve with `z = 0`).
    pub(crate) fn curve(&self) -> &Curve<DVec3> {
        &self.curve
    }

    /// 2 or 3.
    pub(crate) fn dim(&self) -> usize {
        self.dim
    }

    /// The degree `n`.
    pub(crate) fn degree(&self) -> usize {
        self.curve.degree()
    }

    /// The family with its shape parameter.
    pub(crate) fn family(&self) -> Family {
        self.curve.family()
    }

    /// The same control points with the shape parameter `p` (validated by the core for the
    /// family and degree).
    #[inline(never)]
    pub(crate) fn with_parameter(&self, p: f64) -> Result<Shape, Error> {
        Ok(Shape::from_curve(self.curve.with_parameter(p)?, self.dim))
    }

    /// The control points, flat.
    #[inline(never)]
    pub(crate) fn points(&self) -> Float64Array {
        to_flat(self.curve.points(), self.dim)
    }

    /// The equivalent Bézier control points, flat.
    #[inline(never)]
    pub(crate) fn to_bezier(&self) -> Float64Array {
        to_flat(self.curve.bezier_points(), self.dim)
    }

    /// The point at `t`.
    #[inline(never)]
    pub(crate) fn eval(&self, t: f64) -> Result<Float64Array, Error> {
        check_t(t)?;
        Ok(point_flat(self.curve.eval(t), self.dim))
    }

    /// The first derivative at `t`.
    #[inline(never)]
    pub(crate) fn deriv(&self, t: f64) -> Result<Float64Array, Error> {
        check_t(t)?;
        Ok(point_flat(self.curve.deriv(t), self.dim))
    }

    /// The compensated point (or derivative) at `t`, flat.
    #[inline(never)]
    pub(crate) fn accurate(&self, t: f64, deriv: bool) -> Result<Float64Array, Error> {
        check_t(t)?;
        // the certified versions (bit for bit the same values): one compiled copy of the
        // compensated schemes per quantity type instead of two
        let p = if deriv {
            self.curve.deriv_accurate_certified(t).value
        } else {
            self.eval_certified(t).value
        };
        Ok(to_flat(&[p], self.dim))
    }

    /// The compensated point at `t` with its bound: one compiled copy for `evalAccurate` and
    /// `evalWithErrorBound` (the core's `#[inline]` method would be inlined into both).
    #[inline(never)]
    fn eval_certified(&self, t: f64) -> ballcurve::accurate::Accurate<DVec3> {
        self.curve.eval_accurate_certified(t)
    }

    /// The JavaScript array `[point, bound, faithful]` of the compensated point at `t`
    /// (faithfulness over the first `dim` coordinates: the `z = 0` of a 2D curve, an exact 0,
    /// is not asked).
    #[inline(never)]
    pub(crate) fn accurate_with_bound(&self, t: f64) -> Result<Array, Error> {
        check_t(t)?;
        let r = self.eval_certified(t);
        let (v, b) = (r.value.to_array(), r.bound.to_array());
        let faithful = (0..self.dim).all(|k| ballcurve::accurate::certifies_faithful(v[k], b[k]));
        Ok(Array::of3(
            &to_flat(&[r.value], self.dim),
            &to_flat(&[r.bound], self.dim),
            &JsValue::from_bool(faithful),
        ))
    }

    /// The de Casteljau triangle at `t`, level by level, flat.
    #[inline(never)]
    pub(crate) fn construction(&self, t: f64) -> Result<Float64Array, Error> {
        check_t(t)?;
        Ok(to_flat(self.curve.construction(t).points(), self.dim))
    }

    /// Subdivision at `t` into two curves of the same family, degree and dimension, as the
    /// JavaScript array `[wrap(left), wrap(right)]` (`wrap` makes the class object).
    #[inline(never)]
    pub(crate) fn split(&self, t: f64, wrap: fn(Shape) -> JsValue) -> Result<Array, Error> {
        check_t(t)?;
        let (l, r) = self.curve.split(t)?;
        Ok(Array::of2(
            &wrap(Shape::from_curve(l, self.dim)),
            &wrap(Shape::from_curve(r, self.dim)),
        ))
    }

    /// The batch evaluators of the curve or its derivative, prepared on first use.
    fn batch(&self, derivative: bool) -> Result<&Batch, Error> {
        let cell = if derivative { &self.deriv } else { &self.eval };
        if let Some(b) = cell.get() {
            return Ok(b);
        }
        let b = Batch::new(self.curve.bezier_points(), self.dim, derivative)?;
        Ok(cell.get_or_init(|| b))
    }

    /// The points (or derivatives) at the parameters `ts` (all finite), flat, into `out`
    /// (`ts.len() · dim` numbers); a 3D curve needs `scratch` for `2 · ts.len()` points
    /// (callers pass at most [`CHUNK`] parameters in 3D).
    #[inline(never)]
    pub(crate) fn sample(
        &self,
        derivative: bool,
        ts: &[f64],
        out: &mut [f64],
        scratch: &mut [DVec2],
    ) -> Result<(), Error> {
        let b = self.batch(derivative)?;
        let Some(z) = &b.z else {
            // 2D: the points straight into `out` (`DVec2` is `#[repr(C)]` `[f64; 2]`).
            let actual = out.len();
            let pts: &mut [DVec2] = bytemuck::try_cast_slice_mut(out).map_err(|_| {
                Error::Core(ballcurve::Error::Length {
                    name: "out",
                    expected: 2 * ts.len(),
                    actual,
                })
            })?;
            b.xy.eval_many(ts, pts)?;
            return Ok(());
        };
        let (xy, zz) = scratch.split_at_mut(scratch.len() / 2);
        let (xy, zz) = match (xy.get_mut(..ts.len()), zz.get_mut(..ts.len())) {
            (Some(xy), Some(zz)) => (xy, zz),
            _ => return Err(Error::OutOfMemory(3 * ts.len())),
        };
        b.xy.eval_many(ts, xy)?;
        z.eval_many(ts, zz)?;
        for ((o, p), q) in out.chunks_exact_mut(3).zip(&*xy).zip(&*zz) {
            o.copy_from_slice(&[p.x, p.y, q.x]);
        }
        Ok(())
    }
}
