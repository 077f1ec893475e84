//! Specifications: the plain data a curve or an animation is built from.
//!
//! They are read from [`Data`] (a JS object in the binding, JSON elsewhere), naming the
//! path of a field of the wrong type; unknown fields are rejected. Building a
//! [`crate::Curve`] from a spec checks the rest.

pub mod animation;
pub mod curve;
pub(crate) mod data;
pub(crate) mod ease;
pub mod error;
pub mod task;
pub mod track;

pub use animation::{AnimationSpec, ChannelSpec, Value};
pub use curve::CurveSpec;
use data::Data;
use error::SpecError;

/// The most points a spec may have, and likewise tangents, rotations and the values of a
/// channel (key times: one more, for a closed path's return). Ten times what the page's
/// editor can show, and about 190 MB of segments natively; beyond it the wasm heap (2 GB of
/// 32-bit address space) runs out. Counted where a list is read, before anything
/// proportional to it is built.
pub const MAX_POINTS: usize = 1_000_000;

/// How many items the array `d` holds, without looking inside them (rows count as one
/// each); `None` for anything that is not an array.
fn array_len(d: &Data) -> Option<usize> {
    match d {
        Data::Numbers(v) => Some(v.len()),
        Data::Rows { width, values } => Some(values.len() / (*width).max(1)),
        Data::Array(items) => Some(items.len()),
        _ => None,
    }
}

/// An error naming `field` when the array `d` holds more than `max` items: `"points: at
/// most 1000000 points, got 1000001"`. Only counts (nothing is copied), so it goes before
/// anything is built from `d`.
pub(crate) fn at_most(field: &str, d: &Data, max: usize, what: &str) -> Result<(), SpecError> {
    match array_len(d) {
        Some(n) if n > max => Err(SpecError::new(
            field,
            format!("at most {max} {what}, got {n}"),
        )),
        _ => Ok(()),
    }
}
