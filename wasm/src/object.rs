//! Plain JavaScript objects built from Rust values.

use core::cell::RefCell;

use js_sys::{Object, Reflect};
use wasm_bindgen::JsValue;

use crate::error::Error;

thread_local! {
    /// The keys used so far as JavaScript strings, each made once: decoding a key's UTF-8 on
    /// every call was a third of the time of a small call such as `bbox()`.
    static KEYS: RefCell<Vec<(&'static str, JsValue)>> = const { RefCell::new(Vec::new()) };
}

/// The JavaScript string `k`.
fn key(k: &'static str) -> JsValue {
    KEYS.with(|keys| {
        let mut keys = keys.borrow_mut();
        if let Some((_, v)) = keys.iter().find(|(s, _)| *s == k) {
            return v.clone();
        }
        let v = JsValue::from_str(k);
        keys.push((k, v.clone()));
        v
    })
}

/// A plain object `{ key: value, … }`.
pub(crate) fn object(entries: &[(&'static str, JsValue)]) -> Result<JsValue, Error> {
    let o = Object::new();
    for (k, value) in entries {
        Reflect::set(&o, &key(k), value).map_err(Error::Js)?;
    }
    Ok(o.into())
}
