//! Flat `Float64Array` coordinates ↔ points, and the curve operations shared by every class,
//! written once, generic over the point type.

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{AlphaCurve, BetaCurve, Curve, Point};

use crate::args::{check_finite, check_t};
use crate::error::Error;

/// A point with `f64` coordinates, read from and written to `DIM` consecutive numbers.
pub(crate) trait Flat: Point<Scalar = f64> {
    /// The point whose coordinates are `chunk` (`chunk.len() == DIM`).
    #[inline(always)]
    fn read(chunk: &[f64]) -> Self {
        let mut p = Self::ORIGIN;
        for (k, v) in chunk.iter().enumerate() {
            p.set_coord(k, *v);
        }
        p
    }

    /// Writes the coordinates to `chunk` (`chunk.len() == DIM`).
    #[inline(always)]
    fn write(self, chunk: &mut [f64]) {
        for (k, o) in chunk.iter_mut().enumerate() {
            *o = self.coord(k);
        }
    }
}

impl<P: Point<Scalar = f64>> Flat for P {}

/// The points of a flat array whose length is a multiple of `P::DIM`.
pub(crate) fn read_points<P: Flat>(flat: &[f64]) -> Vec<P> {
    flat.chunks_exact(P::DIM).map(P::read).collect()
}

/// Seven points from a flat array of length `7 · P::DIM`.
pub(crate) fn read_sextic<P: Flat>(flat: &[f64]) -> [P; 7] {
    let mut pts = [P::ORIGIN; 7];
    for (p, c) in pts.iter_mut().zip(flat.chunks_exact(P::DIM)) {
        *p = P::read(c);
    }
    pts
}

/// The flat coordinates of `pts`.
pub(crate) fn to_flat<P: Flat>(pts: &[P]) -> Vec<f64> {
    let mut out = vec![0.0; pts.len() * P::DIM];
    for (p, c) in pts.iter().zip(out.chunks_exact_mut(P::DIM)) {
        p.write(c);
    }
    out
}

/// Most points evaluated per call of the core's batch kernel, the size of [`sample_into`]'s
/// scratch buffer. The kernel computes its power-form coefficients once per call (a few
/// hundred ns), so the chunks are long: 4096 `DVec3` are 96 KiB.
const CHUNK: usize = 4096;

/// `f` for every parameter of `ts`, flat, into `out`: the loop behind `evalMany`,
/// `evalManyInto` and their `deriv` twins.
///
/// All `ts` are checked first (a NaN or infinite entry is a `RangeError` naming its index),
/// then `out.len() == ts.len() · P::DIM`; only then is anything written. `f` is the core's
/// vectorised batch kernel (`eval_many` / `deriv_many`), run on chunks of at most [`CHUNK`]
/// parameters into a scratch buffer of points (allocated once, fallibly) whose coordinates are
/// then copied to `out`, so no point type is reinterpreted as floats.
pub(crate) fn sample_into<P: Flat>(
    ts: &[f64],
    out: &mut [f64],
    f: impl Fn(&[f64], &mut [P]) -> Result<(), ballcurve::Error>,
) -> Result<(), Error> {
    check_finite("ts", ts)?;
    let expected = ts
        .len()
        .checked_mul(P::DIM)
        .ok_or(Error::OutOfMemory(usize::MAX))?;
    if out.len() != expected {
        return Err(Error::Core(ballcurve::Error::Length {
            name: "out",
            expected,
            actual: out.len(),
        }));
    }
    let len = ts.len().min(CHUNK);
    let mut buf = Vec::new();
    buf.try_reserve_exact(len)
        .map_err(|_| Error::OutOfMemory(len.saturating_mul(P::DIM)))?;
    buf.resize(len, P::ORIGIN);
    for (tc, oc) in ts.chunks(CHUNK).zip(out.chunks_mut(CHUNK * P::DIM)) {
        let pts = buf.get_mut(..tc.len()).unwrap_or_default();
        f(tc, pts)?;
        for (p, o) in pts.iter().zip(oc.chunks_exact_mut(P::DIM)) {
            p.write(o);
        }
    }
    Ok(())
}

/// Like [`sample_into`] (which checks `ts`), into a new array of `ts.len() · P::DIM` numbers
/// (allocated once, fallibly).
pub(crate) fn sample<P: Flat>(
    ts: &[f64],
    f: impl Fn(&[f64], &mut [P]) -> Result<(), ballcurve::Error>,
) -> Result<Vec<f64>, Error> {
    let len = ts
        .len()
        .checked_mul(P::DIM)
        .ok_or(Error::OutOfMemory(usize::MAX))?;
    let mut out = Vec::new();
    out.try_reserve_exact(len)
        .map_err(|_| Error::OutOfMemory(len))?;
    out.resize(len, 0.0);
    sample_into(ts, &mut out, f)?;
    Ok(out)
}

/// What the bindings need of a core curve type.
pub(crate) trait Shape<P: Flat> {
    /// The control points.
    fn control(&self) -> &[P];
    /// The equivalent Bézier control points, flat.
    fn bezier_flat(&self) -> Vec<f64>;
    /// The point at `t`.
    fn at(&self, t: f64) -> P;
    /// The first derivative at `t`.
    fn deriv_at(&self, t: f64) -> P;
    /// `out[j]` = the point at `ts[j]`, by the core's batch kernel.
    fn at_many(&self, ts: &[f64], out: &mut [P]) -> Result<(), ballcurve::Error>;
    /// `out[j]` = the first derivative at `ts[j]`, by the core's batch kernel.
    fn deriv_at_many(&self, ts: &[f64], out: &mut [P]) -> Result<(), ballcurve::Error>;
    /// The de Casteljau triangle at `t`, level by level, flat.
    fn triangle(&self, t: f64) -> Vec<f64>;
    /// The two halves of a subdivision at `t`.
    fn halves(&self, t: f64) -> Result<(Self, Self), ballcurve::Error>
    where
        Self: Sized;
}

macro_rules! impl_shape {
    ($ty:ident, $c:ident => control: $control:expr, bezier: $bezier:expr) => {
        impl<P: Flat> Shape<P> for $ty<P> {
            #[inline]
            fn control(&self) -> &[P] {
                let $c = self;
                $control
            }
            fn bezier_flat(&self) -> Vec<f64> {
                let $c = self;
                to_flat(&$bezier)
            }
            #[inline(always)]
            fn at(&self, t: f64) -> P {
                self.eval(t)
            }
            #[inline(always)]
            fn deriv_at(&self, t: f64) -> P {
                self.deriv(t)
            }
            #[inline(always)]
            fn at_many(&self, ts: &[f64], out: &mut [P]) -> Result<(), ballcurve::Error> {
                self.eval_many(ts, out)
            }
            #[inline(always)]
            fn deriv_at_many(&self, ts: &[f64], out: &mut [P]) -> Result<(), ballcurve::Error> {
                self.deriv_many(ts, out)
            }
            fn triangle(&self, t: f64) -> Vec<f64> {
                to_flat(self.construction(t).points())
            }
            fn halves(&self, t: f64) -> Result<(Self, Self), ballcurve::Error> {
                self.split(t)
            }
        }
    };
}

impl_shape!(AlphaCurve, c => control: c.points(), bezier: c.to_bezier());
impl_shape!(BetaCurve, c => control: c.points(), bezier: c.to_bezier());
impl_shape!(Curve, c => control: c.points(), bezier: c.bezier_points());

/// A curve in 2D or 3D: the one place where the dimension is dispatched.
#[derive(Clone, Debug)]
pub(crate) enum Dim<A, B> {
    /// Points are `DVec2`.
    Two(A),
    /// Points are `DVec3`.
    Three(B),
}

/// `body` with `$c` bound to the 2D or the 3D curve.
macro_rules! on_dim {
    ($d:expr, $c:ident => $body:expr) => {
        match $d {
            $crate::flat::Dim::Two($c) => $body,
            $crate::flat::Dim::Three($c) => $body,
        }
    };
}
pub(crate) use on_dim;

impl<A: Shape<DVec2>, B: Shape<DVec3>> Dim<A, B> {
    /// 2 or 3.
    pub(crate) fn dim(&self) -> usize {
        match self {
            Dim::Two(_) => 2,
            Dim::Three(_) => 3,
        }
    }

    /// The degree `n` (number of control points − 1).
    pub(crate) fn degree(&self) -> usize {
        on_dim!(self, c => c.control().len().saturating_sub(1))
    }

    pub(crate) fn points(&self) -> Vec<f64> {
        on_dim!(self, c => to_flat(c.control()))
    }

    pub(crate) fn to_bezier(&self) -> Vec<f64> {
        on_dim!(self, c => c.bezier_flat())
    }

    pub(crate) fn eval(&self, t: f64) -> Result<Vec<f64>, Error> {
        check_t(t)?;
        Ok(on_dim!(self, c => to_flat(&[c.at(t)])))
    }

    pub(crate) fn deriv(&self, t: f64) -> Result<Vec<f64>, Error> {
        check_t(t)?;
        Ok(on_dim!(self, c => to_flat(&[c.deriv_at(t)])))
    }

    pub(crate) fn eval_many(&self, ts: &[f64]) -> Result<Vec<f64>, Error> {
        on_dim!(self, c => sample(ts, |t, o| c.at_many(t, o)))
    }

    pub(crate) fn deriv_many(&self, ts: &[f64]) -> Result<Vec<f64>, Error> {
        on_dim!(self, c => sample(ts, |t, o| c.deriv_at_many(t, o)))
    }

    pub(crate) fn construction(&self, t: f64) -> Result<Vec<f64>, Error> {
        check_t(t)?;
        Ok(on_dim!(self, c => c.triangle(t)))
    }

    /// Subdivision at `t` into two curves of the same dimension.
    pub(crate) fn split(&self, t: f64) -> Result<(Self, Self), Error> {
        check_t(t)?;
        Ok(match self {
            Dim::Two(c) => {
                let (l, r) = c.halves(t)?;
                (Dim::Two(l), Dim::Two(r))
            }
            Dim::Three(c) => {
                let (l, r) = c.halves(t)?;
                (Dim::Three(l), Dim::Three(r))
            }
        })
    }
}
