//! `evalMany`, `derivMany` and their `Into` twins: parameters from JavaScript into the core's
//! batch kernel and the points back, in chunks, with no whole-array copy on either side.
//!
//! The caller's arrays are read and written through *fresh* `Float64Array` views on their
//! buffers (or, for a plain array, one `Float64Array.from` copy), made by JavaScript
//! built-ins whose exceptions are caught: a subclass or proxy with throwing or lying
//! `length`/`buffer` getters, a detached buffer or a throwing array element becomes a
//! `TypeError`, never an exception unwinding through Rust frames (which would leave the wasm
//! stack pointer and `RefCell` borrows unrestored, and the module trapping after a few
//! hundred of them) and never a failed length assertion inside `js-sys` (a trap). The views'
//! own `length` is genuine, so every chunk copy (`TypedArray.prototype.set`) has matching
//! lengths.
//!
//! Per chunk of [`CHUNK`] parameters: one copy of the `t`s into wasm memory, the finiteness
//! check (a `RangeError` naming the first bad index), the kernel ([`Shape::sample`]), one
//! copy of the coordinates out.

use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::args::float64_array_from;
use crate::error::Error;
use crate::flat::{Shape, CHUNK};
use crate::samples::Samples;

#[wasm_bindgen]
extern "C" {
    /// `Float64Array`, for the constructors below.
    #[wasm_bindgen(extends = Float64Array, js_name = Float64Array)]
    type F64Array;

    /// `new Float64Array(buffer, byteOffset, length)`, exceptions caught.
    #[wasm_bindgen(catch, constructor, js_class = "Float64Array")]
    fn view(buffer: &JsValue, byte_offset: &JsValue, length: &JsValue)
        -> Result<F64Array, JsValue>;

    /// `new Float64Array(length)`, exceptions (an allocation failure) caught.
    #[wasm_bindgen(catch, constructor, js_class = "Float64Array")]
    fn zeroed(length: f64) -> Result<F64Array, JsValue>;

    /// `v.buffer`, exceptions caught (a subclass may override the getter).
    #[wasm_bindgen(catch, method, getter, js_name = buffer)]
    fn buffer_of(v: &F64Array) -> Result<JsValue, JsValue>;

    /// `v.byteOffset`, exceptions caught.
    #[wasm_bindgen(catch, method, getter, js_name = byteOffset)]
    fn byte_offset_of(v: &F64Array) -> Result<JsValue, JsValue>;

    /// `v.length`, exceptions caught.
    #[wasm_bindgen(catch, method, getter, js_name = length)]
    fn length_of(v: &F64Array) -> Result<JsValue, JsValue>;

    /// `v.subarray(begin, end)`, exceptions caught (a detached buffer).
    #[wasm_bindgen(catch, method, js_name = subarray)]
    fn part(v: &F64Array, begin: u32, end: u32) -> Result<F64Array, JsValue>;

    /// `v.set(src, offset)`, exceptions caught (a detached buffer).
    #[wasm_bindgen(catch, method, js_name = set)]
    fn put(v: &F64Array, src: &F64Array, offset: u32) -> Result<(), JsValue>;
}

/// `v` as the import type above.
fn f64a(v: &Float64Array) -> &F64Array {
    v.unchecked_ref()
}

/// A fresh view of the `Float64Array` `v` (same buffer, offset and length; `None` if `v` is
/// not a `Float64Array` or one of the steps throws).
fn view_of(v: &JsValue) -> Option<Float64Array> {
    let v: &F64Array = v.dyn_ref::<Float64Array>()?.unchecked_ref();
    let (buffer, offset, length) = (
        v.buffer_of().ok()?,
        v.byte_offset_of().ok()?,
        v.length_of().ok()?,
    );
    let view = F64Array::view(&buffer, &offset, &length).ok()?;
    Some(view.unchecked_into())
}

/// The numbers of `ts` (a `Float64Array`: a view; an array: converted as by
/// `Float64Array.from`) as a plain `Float64Array`.
fn ts_arg(ts: &JsValue) -> Result<Float64Array, Error> {
    let view = if Array::is_array(ts) {
        float64_array_from(ts).ok()
    } else {
        view_of(ts)
    };
    view.ok_or(Error::ArrayType("ts"))
}

/// `ts.len() · dim` as a typed-array length.
fn out_len(len: usize, dim: usize) -> Result<usize, Error> {
    len.checked_mul(dim)
        .filter(|&l| l <= u32::MAX as usize)
        .ok_or(Error::OutOfMemory(usize::MAX))
}

/// Chunked evaluation of `shape` (or its derivative) at the `ts` into `out`
/// (`out.length == ts.length · dim`) through the chunk buffers `s`, each chunk checked before
/// anything of it is written; with `out = None`, only the check (a first pass that keeps
/// `out` unchanged on a bad `t`). Nothing here allocates in wasm memory (the callers take `s`
/// before they make any view), so views of it (a `Samples`' `ts` or `points` passed as `ts`
/// or `out`) stay attached; copies from or to a detached buffer are caught (`TypeError`).
fn fill(
    shape: &Shape,
    derivative: bool,
    s: &mut Samples,
    ts: &Float64Array,
    out: Option<&Float64Array>,
) -> Result<(), Error> {
    let len = ts.length() as usize;
    let dim = shape.dim();
    let mut a = 0;
    while a < len {
        let b = (a + CHUNK).min(len);
        let chunk = f64a(ts).part(a as u32, b as u32).map_err(Error::Js)?;
        f64a(&s.ts_view(b - a)).put(&chunk, 0).map_err(Error::Js)?;
        s.run(shape, derivative, b - a, "ts", a, out.is_none())?;
        if let Some(out) = out {
            f64a(out)
                .put(f64a(&s.points_view(b - a)), (a * dim) as u32)
                .map_err(Error::Js)?;
        }
        a = b;
    }
    Ok(())
}

/// The body of `evalMany` / `derivMany`: a new `Float64Array(ts.length · dim)`.
pub(crate) fn many(shape: &Shape, derivative: bool, ts: &JsValue) -> Result<Float64Array, Error> {
    // The chunk buffers first: allocating after the views are made could detach them.
    let mut s = Samples::alloc(CHUNK, shape.dim())?;
    let ts = ts_arg(ts)?;
    let total = out_len(ts.length() as usize, shape.dim())?;
    let out: Float64Array = F64Array::zeroed(total as f64)
        .map_err(|_| Error::OutOfMemory(total))?
        .unchecked_into();
    // A refused call throws and drops `out`, so chunks may be checked as they come.
    fill(shape, derivative, &mut s, &ts, Some(&out))?;
    Ok(out)
}

/// The body of `evalManyInto` / `derivManyInto`: checks `ts` (all finite) and `out` (a
/// `Float64Array` of `ts.length · dim` numbers) before writing anything, so a refused call
/// leaves `out` unchanged.
pub(crate) fn many_into(
    shape: &Shape,
    derivative: bool,
    ts: &JsValue,
    out: &JsValue,
) -> Result<(), Error> {
    // The chunk buffers first: allocating after the views are made could detach them.
    let mut s = Samples::alloc(CHUNK, shape.dim())?;
    let ts = ts_arg(ts)?;
    let out = view_of(out).ok_or(Error::OutType)?;
    let len = ts.length() as usize;
    let expected = out_len(len, shape.dim())?;
    let actual = out.length() as usize;
    if actual != expected {
        return Err(Error::Core(ballcurve::Error::Length {
            name: "out",
            expected,
            actual,
        }));
    }
    // One chunk is checked before it is written; longer inputs are checked in a first pass.
    if len > CHUNK {
        fill(shape, derivative, &mut s, &ts, None)?;
    }
    fill(shape, derivative, &mut s, &ts, Some(&out))
}
