//! `Samples`: parameter and point buffers that live in the module's own memory, for batch
//! evaluation with no copy across the JavaScript ↔ wasm boundary (`evalSamples`,
//! `derivSamples`).
//!
//! `evalManyInto` copies every `t` into wasm memory and every coordinate out (24 bytes a
//! point in 2D), which costs about as much as the kernel itself. A `Samples` owns both
//! buffers; its `ts` and `points` getters return `Float64Array` views of them (made afresh
//! on every access, from the current `WebAssembly.Memory` buffer), so JavaScript writes the
//! parameters and reads the points in place, and the kernel runs on them directly.
//!
//! A view is valid while its `Samples` is alive and until the wasm memory grows (any call
//! into the module may allocate and grow it; the old views are then detached, length 0).
//! The memory of a freed `Samples` is never handed back to the general allocator: it is kept
//! for later `Samples` ([`take`], [`Drop`]), so a view kept past `free()` (or past the
//! garbage collection of its `Samples`) can only ever see or overwrite sample numbers, never
//! the allocator's bookkeeping or a curve: the module stays usable whatever is done with
//! stale views.

use std::sync::Mutex;

use ballcurve::glam::DVec2;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::args::check_finite_at;
use crate::error::Error;
use crate::flat::{Shape, CHUNK};

/// The largest `length` of a `Samples` (2²⁸ parameters: 2 GiB of `f64`s with the points
/// of a 2D curve; the allocation fails before that on a 4 GiB wasm32 memory).
const MAX_LENGTH: f64 = (1u64 << 28) as f64;

/// Buffers of freed `Samples`, reused by later ones (see the module docs).
static SPARE: Mutex<Vec<Vec<f64>>> = Mutex::new(Vec::new());

/// A vector of `len` zeros, allocated fallibly.
fn zeros(len: usize) -> Result<Vec<f64>, Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| Error::OutOfMemory(len))?;
    v.resize(len, 0.0);
    Ok(v)
}

/// A buffer of `len` numbers (not zeroed when reused): a spare one that holds them, else a
/// new (zeroed) one.
fn take(len: usize) -> Result<Vec<f64>, Error> {
    let spare = SPARE.try_lock().ok().and_then(|mut s| {
        let i = s.iter().position(|v| v.capacity() >= len)?;
        Some(s.swap_remove(i))
    });
    match spare {
        Some(mut v) => {
            v.resize(len, 0.0);
            Ok(v)
        }
        None => zeros(len),
    }
}

/// A `Float64Array` view of `buf[start..start + len]` in the module's memory.
fn view(buf: &[f64], start: usize, len: usize) -> Float64Array {
    let v = buf.get(start..start + len).unwrap_or_default();
    let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
    Float64Array::new_with_byte_offset_and_length(
        &memory.buffer(),
        v.as_ptr() as usize as u32,
        v.len() as u32,
    )
}

/// Buffers for batch evaluation in the module's memory: `length` parameters (`ts`) and their
/// `length · dim` point coordinates (`points`), both zeroed at first.
///
/// ```js
/// const s = new Samples(1000, 2);
/// s.ts.set(myTs);             // or fill s.ts in place
/// curve.evalSamples(s);       // s.points = curve.evalMany(s.ts), with no copy
/// draw(s.points);             // a view: take it again after further calls into the module
/// ```
///
/// `ts` and `points` are views made afresh on each access; a view is valid while the
/// `Samples` is alive and the wasm memory does not grow (any call into the module can grow
/// it, which detaches old views), so take them after the last call. Writing through a stale
/// view never harms the module (see the module docs).
#[wasm_bindgen]
#[derive(Debug)]
pub struct Samples {
    /// `[ts (len) | points (len · dim) | 3D: scratch (4 · min(len, CHUNK))]`; the scratch
    /// holds the `(x, y)` and `(z, z)` points of one chunk (see `Shape::sample`).
    buf: Vec<f64>,
    len: usize,
    dim: usize,
}

#[wasm_bindgen]
impl Samples {
    /// Buffers for `length` parameters (an integer in `[0, 2²⁸]`) of a curve of dimension
    /// `dim` (2, the default, or 3). Throws `RangeError` for another `length` or `dim`, or
    /// when the memory cannot be allocated.
    #[wasm_bindgen(constructor)]
    pub fn new(length: f64, dim: Option<f64>) -> Result<Samples, Error> {
        if !(length.fract() == 0.0 && (0.0..=MAX_LENGTH).contains(&length)) {
            return Err(ballcurve::Error::Range {
                name: "length",
                value: length,
                allowed: "an integer in [0, 268435456]",
            }
            .into());
        }
        let d = dim.unwrap_or(2.0);
        if d != 2.0 && d != 3.0 {
            return Err(ballcurve::Error::Range {
                name: "dim",
                value: d,
                allowed: "2 or 3",
            }
            .into());
        }
        let mut s = Samples::alloc(length as usize, d as usize)?;
        s.buf.fill(0.0);
        // A spare buffer for the chunks of `evalMany` / `evalManyInto` (which take it and
        // give it back), so that those calls do not grow the memory and detach this
        // Samples' views when these are passed to them.
        let chunk = Samples::alloc(CHUNK, 3)?;
        drop(chunk);
        Ok(s)
    }

    /// The parameters, a `Float64Array(length)` view into the module's memory (write them
    /// here before `evalSamples`).
    #[wasm_bindgen(getter)]
    pub fn ts(&self) -> Float64Array {
        view(&self.buf, 0, self.len)
    }

    /// The points of the last `evalSamples` / `derivSamples`, flat, a
    /// `Float64Array(length * dim)` view into the module's memory.
    #[wasm_bindgen(getter)]
    pub fn points(&self) -> Float64Array {
        view(&self.buf, self.len, self.len * self.dim)
    }

    /// The dimension of the points: 2 or 3.
    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.dim
    }
}

impl Samples {
    /// Buffers for `len` parameters in `dim` (2 or 3) dimensions (not zeroed).
    pub(crate) fn alloc(len: usize, dim: usize) -> Result<Samples, Error> {
        let scratch = if dim == 3 { 4 * len.min(CHUNK) } else { 0 };
        // len ≤ 2²⁸ and dim ≤ 3 (the constructor; `fill`: len ≤ CHUNK): no overflow.
        Ok(Samples {
            buf: take(len * (1 + dim) + scratch)?,
            len,
            dim,
        })
    }

    /// `(ts, points, scratch)`, mutable.
    fn parts_mut(&mut self) -> (&mut [f64], &mut [f64], &mut [f64]) {
        let len = self.len.min(self.buf.len());
        let (ts, rest) = self.buf.split_at_mut(len);
        let (points, scratch) = rest.split_at_mut((len * self.dim).min(rest.len()));
        (ts, points, scratch)
    }

    /// A view of the first `n` parameters (see [`view`]).
    pub(crate) fn ts_view(&self, n: usize) -> Float64Array {
        view(&self.buf, 0, n)
    }

    /// A view of the first `n` points, flat.
    pub(crate) fn points_view(&self, n: usize) -> Float64Array {
        view(&self.buf, self.len, n * self.dim)
    }

    /// Evaluates `shape` (or its derivative; its dimension is `self.dim`) at the first `n`
    /// parameters into the first `n` points, after checking that they are finite (the error
    /// names `name[offset + index]`, and nothing is written then). With `check_only`, only the
    /// check.
    pub(crate) fn run(
        &mut self,
        shape: &Shape,
        derivative: bool,
        n: usize,
        name: &'static str,
        offset: usize,
        check_only: bool,
    ) -> Result<(), Error> {
        let dim = self.dim;
        let (ts, points, scratch) = self.parts_mut();
        let (Some(ts), Some(points)) = (ts.get(..n), points.get_mut(..n * dim)) else {
            return Err(Error::OutOfMemory(n));
        };
        check_finite_at(name, ts, offset)?;
        if check_only {
            return Ok(());
        }
        let scratch: &mut [DVec2] =
            bytemuck::try_cast_slice_mut(scratch).map_err(|_| Error::OutOfMemory(0))?;
        for (tc, oc) in ts.chunks(CHUNK).zip(points.chunks_mut(dim * CHUNK)) {
            shape.sample(derivative, tc, oc, scratch)?;
        }
        Ok(())
    }
}

impl Drop for Samples {
    fn drop(&mut self) {
        let buf = core::mem::take(&mut self.buf);
        if let Ok(mut s) = SPARE.try_lock() {
            s.push(buf);
        }
    }
}

/// The body of `evalSamples` / `derivSamples`: `s.points` = the points (or derivatives) of
/// `shape` at `s.ts`. Checks the dimension and that every `t` is finite before writing
/// anything, so a refused call leaves `s.points` unchanged.
pub(crate) fn eval_samples(shape: &Shape, derivative: bool, s: &mut Samples) -> Result<(), Error> {
    if s.dim != shape.dim() {
        return Err(ballcurve::Error::Range {
            name: "samples.dim",
            value: s.dim as f64,
            allowed: "the curve's dim",
        }
        .into());
    }
    s.run(shape, derivative, s.len, "samples.ts", 0, false)
}
