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
//! use inbetween::{Curve, CurveSpec, Data};
//!
//! let json = r#"{ "kind": "natural", "points": [[0, 0], [100, 80], [200, 0]] }"#;
//! let curve = Curve::new(&CurveSpec::from_data(Data::from_json(json)?)?)?;
//! assert_eq!(curve.point_at(0.5).to_array(), [100.0, 80.0, 0.0]);
//! # Ok::<(), inbetween::SpecError>(())
//! ```

// `f64::clamp` is disallowed (clippy.toml: it adds std's float formatting to the wasm), so
// the clamps are written out as `max`/`min`.
#![allow(clippy::manual_clamp)]

mod animation;
mod arclen;
mod curve;
mod ease;
mod export;
mod geom;
mod kinds;
pub mod rotation;
mod spec;
mod spring;
mod subdivision;
mod track;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use animation::{
    Animation, LoopMode, Orient, Place, Speed, Timing, JOINT_GRID, JOINT_TIME_ACCURACY,
    MAX_DURATION, MAX_FRAMES, MIN_DURATION, MIN_KEY_GAP,
};
pub use arclen::{ArcTable, ARC_ACCURACY};
pub use curve::{
    CatmullRom, Continuity, Curve, Joint, CONTINUITY_TOLERANCE, MAX_COORDINATE, ROUNDING_FLOOR,
};
pub use ease::{Dual, Ease, Family, Mode, MAX_STEPS};
pub use export::css::{CSS_POSITION_TOLERANCE, CSS_TOLERANCE};
pub use export::gltf::GLTF_TOLERANCE;
pub use geom::basis::{Basis, Matrix4};
pub use geom::cubic::CubicBez;
pub use geom::nearest::NEAREST_ACCURACY;
pub use geom::segment::Segment;
pub use kinds::Kind;
pub use rotation::UNIT_TOLERANCE;
pub use rotation::{QuatMode, QuatSpline};
pub use spec::data::Data;
pub use spec::error::SpecError;
pub use spec::{AnimationSpec, CurveSpec, Value, MAX_POINTS};
pub use spring::Spring;
pub use subdivision::{
    FlattenError, Leaf, MAX_DEPTH as MAX_FLATTEN_DEPTH, MAX_FLATTEN_POINTS, MIN_RELATIVE_TOLERANCE,
};
pub use track::{
    Extrapolation, Handle, HandleMode, Interpolation, Key, Overshoot, Track, TrackError,
    TrackJoint, ValueRange, EASE_CURVATURE_TOLERANCE, EASE_EXTREMA_SAMPLES, TIME_ACCURACY,
};

/// The types are `Send + Sync`: a curve's arc table is built once, on first use, behind a
/// `std::sync::OnceLock`, so curves and animations may be shared between threads. Checked
/// when the crate compiles.
const _: () = {
    const fn send_sync<T: Send + Sync>() {}
    send_sync::<Curve>();
    send_sync::<Animation>();
    send_sync::<Track>();
    send_sync::<Ease>();
    send_sync::<Spring>();
    send_sync::<Segment>();
};
