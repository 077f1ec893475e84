//! The readers of JS arguments: every value an export takes arrives as a `JsValue` and is
//! read by one of these, so no wasm-bindgen glue coerces it or copies it into wasm memory
//! before it is checked.
//!
//! * numbers, counts, booleans: a JS number or boolean as it is and nothing else (no `"0.5"`,
//!   `null`, `[0.5]` or `true` read as a number), then the argument's rule. A number comes
//!   through `num` (JS: the number, or NaN for anything else), and only a NaN is looked at
//!   again with [`JsValue::as_f64`]; a boolean through [`JsValue::as_bool`];
//! * strings: their length checked before [`JsValue::as_string`] copies them;
//! * arrays of numbers and specs: read in JS (`boundary.js`) into arrays JS owns, then
//!   copied into wasm memory in one go.
//!
//! Each error is an `Error` whose message starts with the argument's name and a colon.

use super::{err, MAX_STRING};
use crate::curve::MAX_COORDINATE;
use crate::spec::curve::coordinate;
use crate::spec::data::Data;
use crate::spec::error::{self, finite, SpecError};
use glam::DVec3;
use js_sys::{Array, Float64Array, JsString};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen(module = "/src/wasm/boundary.js")]
extern "C" {
    /// `value` if it is a number, else NaN: one call, no copy through memory, where
    /// [`JsValue::as_f64`] writes its answer into wasm memory and costs 100 ns more.
    fn num(value: &JsValue) -> f64;
    #[wasm_bindgen(js_name = typeName)]
    fn type_name(value: &JsValue) -> String;
    /// A `Float64Array` JS owns, or the error (a string, without the argument's name).
    #[wasm_bindgen(catch, js_name = readNumbers)]
    fn read_numbers(value: &JsValue, max: u32) -> Result<JsValue, JsValue>;
    /// The tape (a `Float64Array`), or the error (a string, without the argument's name).
    #[wasm_bindgen(catch)]
    fn encode(value: &JsValue) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(js_name = encodedText)]
    fn encoded_text() -> String;
    /// The objects of `Curve.continuity()`.
    pub(super) fn joints(numbers: &Float64Array, names: &str) -> Array;
}

/// "`name`: must be `what`, got `string`": a value of the wrong type.
fn wrong_type(name: &str, what: &str, value: &JsValue) -> JsError {
    let got = type_name(value);
    err(SpecError::new(name, format!("must be {what}, got {got}")))
}

/// A JS number, finite or not (for arguments whose own rule says what is allowed).
pub fn any_number(value: &JsValue, name: &str) -> Result<f64, JsError> {
    match num(value) {
        x if !x.is_nan() => Ok(x),
        _ => exactly_number(value, name),
    }
}

/// A finite JS number.
pub fn number(value: &JsValue, name: &str) -> Result<f64, JsError> {
    match num(value) {
        x if x.is_finite() => Ok(x),
        _ => finite(name, exactly_number(value, name)?).map_err(err),
    }
}

/// The slow path of the number readers: the number itself, or the error for a non-number.
fn exactly_number(value: &JsValue, name: &str) -> Result<f64, JsError> {
    value
        .as_f64()
        .ok_or_else(|| wrong_type(name, "a number", value))
}

/// An integer JS number in `[lo, hi]`.
pub fn count(value: &JsValue, name: &str, lo: usize, hi: usize) -> Result<usize, JsError> {
    error::count(name, any_number(value, name)?, lo, hi).map_err(err)
}

/// A JS boolean.
pub fn boolean(value: &JsValue, name: &str) -> Result<bool, JsError> {
    value
        .as_bool()
        .ok_or_else(|| wrong_type(name, "a boolean", value))
}

/// A JS string of at most [`MAX_STRING`] UTF-16 units (a lone surrogate reads as U+FFFD).
pub fn string(value: &JsValue, name: &str) -> Result<String, JsError> {
    let s = value
        .dyn_ref::<JsString>()
        .ok_or_else(|| wrong_type(name, "a string", value))?;
    let units = s.length() as usize;
    if units > MAX_STRING {
        let rule = format!("must be a string of at most {MAX_STRING} characters, got {units}");
        return Err(err(SpecError::new(name, rule)));
    }
    Ok(value.as_string().unwrap_or_default())
}

/// The message a JS reader returned, with the argument's name in front.
fn failed(name: &str, tail: &JsValue) -> JsError {
    let tail = tail.as_string();
    let tail = tail.as_deref().unwrap_or(": could not be read");
    JsError::new(&format!("{name}{tail}"))
}

/// An array or a typed array of at most `max` finite numbers. Its length is checked before
/// anything is copied, getters run in JS before wasm allocates, and a rejected argument
/// leaves nothing behind in wasm memory.
pub fn numbers(value: &JsValue, name: &str, max: usize) -> Result<Vec<f64>, JsError> {
    let max = u32::try_from(max).unwrap_or(u32::MAX);
    let read = read_numbers(value, max).map_err(|_| failed(name, &JsValue::UNDEFINED))?;
    if read.is_string() {
        return Err(failed(name, &read));
    }
    Ok(read.unchecked_into::<Float64Array>().to_vec())
}

/// A point of `dim` coordinates, as an array or a typed array, each within the curves' own
/// ±[`MAX_COORDINATE`](crate::curve::MAX_COORDINATE) (so that no distance to it overflows).
pub fn point(value: &JsValue, name: &str, dim: usize) -> Result<DVec3, JsError> {
    let p = numbers(value, name, 3)?;
    if p.len() != dim {
        let rule = format!("must have {dim} coordinates, got {}", p.len());
        return Err(err(SpecError::new(name, rule)));
    }
    let mut v = [0.0; 3];
    for (i, (to, &x)) in v.iter_mut().zip(&p).enumerate() {
        *to = match x.abs() <= MAX_COORDINATE {
            true => x,
            false => coordinate(&format!("{name}[{i}]"), x).map_err(err)?,
        };
    }
    Ok(DVec3::from_array(v))
}

/// A JS value (a spec) as the core's plain data: encoded in JS in one go, decoded here.
pub fn data(value: &JsValue, name: &str) -> Result<Data, JsError> {
    if value.is_undefined() {
        // The tape reads undefined as null; a missing spec is said as such.
        return Err(JsError::new(&format!(
            "{name}: must be given, got undefined"
        )));
    }
    let tape = encode(value).map_err(|_| failed(name, &JsValue::UNDEFINED))?;
    if tape.is_string() {
        return Err(failed(name, &tape));
    }
    let nums = tape.unchecked_into::<Float64Array>().to_vec();
    let text = encoded_text();
    Ok(super::tape::Tape::new(&nums, &text).read())
}
