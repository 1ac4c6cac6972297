//! Plain JavaScript objects built from Rust values.

use js_sys::{Object, Reflect};
use wasm_bindgen::JsValue;

use crate::error::Error;

/// A plain object `{ key: value, … }`.
pub(crate) fn object(entries: &[(&str, JsValue)]) -> Result<JsValue, Error> {
    let o = Object::new();
    for (key, value) in entries {
        Reflect::set(&o, &JsValue::from_str(key), value).map_err(Error::Js)?;
    }
    Ok(o.into())
}
