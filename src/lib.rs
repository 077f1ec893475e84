//! inbetween: keyframe interpolation, subdivision and speed control.
//!
//! Conventions, stated once:
//!
//! * all computation is in `f64`; points are `glam::DVec3` (2D curves have `z = 0`);
//! * `u ∈ [0, 1]` spans a whole curve, `t ∈ [0, 1]` one segment (see [`curve`]);
//! * angles are in radians; times in seconds;
//! * construction validates and returns `Result<_, SpecError>`; after that the math
//!   cannot fail.
//!
//! The pure core knows nothing of JavaScript; `wasm` (only on `wasm32`) is the binding.
//!
//! ```
//! use inbetween::{data::Data, Curve, CurveSpec};
//!
//! let json = r#"{ "kind": "natural", "points": [[0, 0], [100, 80], [200, 0]] }"#;
//! let curve = Curve::new(&CurveSpec::from_data(Data::from_json(json)?)?)?;
//! assert_eq!(curve.point_at(0.5).to_array(), [100.0, 80.0, 0.0]);
//! # Ok::<(), inbetween::SpecError>(())
//! ```

// `f64::clamp` is disallowed (clippy.toml: it adds std's float formatting to the wasm), so
// the clamps are written out as `max`/`min`.
#![allow(clippy::manual_clamp)]

pub mod animation;
pub mod arclen;
pub mod basis;
pub mod cubic;
pub mod curve;
pub mod data;
pub mod ease;
pub mod error;
pub mod gltf;
pub mod kinds;
pub mod motion;
pub mod nearest;
pub mod number;
pub mod rotation;
pub mod scale;
pub mod segment;
pub mod spec;
pub mod spring;
pub mod subdivision;
pub mod track;
pub mod track_spec;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use basis::Basis;
pub use cubic::CubicBez;
pub use curve::{Continuity, Curve, Joint};
pub use error::SpecError;
pub use segment::Segment;
pub use spec::{CurveSpec, Kind, MAX_POINTS};
pub use spring::Spring;
pub use subdivision::Leaf;
pub use track::{Extrapolation, Handle, HandleMode, Interpolation, Key, Track, TrackError};
