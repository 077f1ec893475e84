//! inbetween: keyframe interpolation, subdivision and speed control.
//!
//! Conventions, stated once:
//!
//! * all computation is in `f64`; points are `glam::DVec3` (2D curves have `z = 0`);
//! * `u ∈ [0, 1]` spans a whole curve, `t ∈ [0, 1]` one segment (see [`curve`]); outside,
//!   `u` is clamped (open curves) or wrapped (closed);
//! * derivatives are in the segment's own `t`; angles are in radians, times in seconds;
//! * tolerances are explicit arguments: an *accuracy* bounds the error of a returned value,
//!   a *tolerance* is a distance in the points' units (flattening); the named constants
//!   ([`ARC_ACCURACY`], [`CONTINUITY_TOLERANCE`], [`NEAREST_ACCURACY`], …) say what each
//!   method guarantees;
//! * the typed constructors ([`Curve::catmull_rom`], [`Animation::from_path`], …) cannot fail:
//!   their preconditions are documented; reading a spec ([`Curve::new`], [`Animation::new`])
//!   checks everything and returns `Result<_, SpecError>`, naming the field. After
//!   construction the mathematics cannot fail.
//!
//! The layers, each using only those before it: [`geom`] (basis matrices, the cubic and de
//! Casteljau, one segment, the nearest point, the numeric toolkit), [`kinds`] (each kind's
//! points → segments, and its point-count rule), [`curve`] with [`arclen`] and
//! [`subdivision`], then [`ease`], [`rotation`], [`track`], [`spring`] and [`animation`];
//! [`spec`] reads plain data (JSON, or a JS value); the exports (SVG, CSS, glTF) and, on
//! `wasm32`, the JavaScript binding come last. `scripts/layers.mjs` checks the order.
//!
//! Each kind, built from points:
//!
//! ```
//! use glam::DVec3;
//! use inbetween::{CatmullRom, Continuity, Curve, Kind};
//!
//! let p = |x: f64, y: f64| DVec3::new(x, y, 0.0);
//! let keys = [p(0.0, 0.0), p(100.0, 80.0), p(200.0, 0.0), p(300.0, 60.0)];
//!
//! let linear = Curve::linear(&keys, false);
//! let natural = Curve::natural(&keys, false);
//! let centripetal = CatmullRom { alpha: 0.5, tension: 0.0 };
//! let catmull_rom = Curve::catmull_rom(&keys, centripetal, true); // closed: 4 segments
//! let tangents = [p(100.0, 0.0); 4];
//! let hermite = Curve::hermite(&keys, &tangents, false);
//! let bezier = Curve::bezier(&keys, false); // 3m + 1 control points: one cubic
//! let bspline = Curve::bspline(&keys, false, true); // clamped: it meets both ends
//!
//! assert_eq!(linear.point_at(0.5), p(150.0, 40.0));
//! assert_eq!(natural.point_at(1.0 / 3.0), keys[1]); // through every key
//! assert_eq!(catmull_rom.segment_count(), 4);
//! assert_eq!(hermite.deriv(0.0), tangents[0]);
//! assert_eq!(bezier.point_at(1.0), keys[3]);
//! assert_eq!(bspline.point_at(0.0), keys[0]);
//! assert_eq!(Kind::Bezier.segment_count(7, false, true), Some(2));
//! assert!(natural.continuity().iter().all(|j| j.class == Continuity::C2));
//! // Arc length, its inverse, and the nearest point.
//! let s = natural.distance_at(0.5);
//! assert!((natural.u_at_distance(s) - 0.5).abs() < 1e-12);
//! let (u, d) = linear.nearest(p(150.0, 40.0));
//! assert!((u - 0.5).abs() < 1e-12 && d < 1e-9);
//! ```
//!
//! An animation along a path, typed or from a spec:
//!
//! ```
//! use glam::DVec3;
//! use inbetween::{Animation, AnimationSpec, Curve, Data, Ease, LoopMode, Orient, Timing};
//!
//! let path = Curve::natural(&[DVec3::ZERO, DVec3::new(100.0, 80.0, 0.0), DVec3::new(200.0, 0.0, 0.0)], false);
//! let timing = Timing { ease: Ease::Sine, looping: LoopMode::Repeat, ..Timing::new(2.0) };
//! let a = Animation::from_path(path, timing).with_orient(Orient::Path);
//! assert_eq!(a.position_at(1.0), DVec3::new(100.0, 80.0, 0.0)); // the middle key, halfway
//! assert_eq!(a.position_at(3.0), a.position_at(1.0)); // repeating every 2 s
//!
//! let json = r#"{ "path": { "kind": "natural", "points": [[0, 0], [100, 80], [200, 0]] },
//!                 "duration": 2, "ease": "sine", "loop": "repeat", "orient": "path" }"#;
//! let b = Animation::new(&AnimationSpec::from_data(Data::from_json(json)?)?)?;
//! let (mut sa, mut sb) = (Vec::new(), Vec::new());
//! a.state_into(0.7, &mut sa);
//! b.state_into(0.7, &mut sb);
//! assert_eq!(sa, sb); // [x, y, angle]
//! # Ok::<(), inbetween::SpecError>(())
//! ```
//!
//! The pure core knows nothing of JavaScript; `wasm` (only on `wasm32`, with the `js`
//! feature) is the binding.

// `f64::clamp` is disallowed (clippy.toml: it adds std's float formatting to the wasm), so
// the clamps are written out as `max`/`min`.
#![allow(clippy::manual_clamp)]
#![warn(missing_docs)]

/// The layers' modules: public, for their documentation (the mathematics, with its
/// sources, lives in their module docs) beside the flat re-exports below; private in the
/// build of the JS binding (wasm32 with `js`), which nothing outside uses, where public
/// modules measured 0.4 KB more of the gzipped download.
macro_rules! layers {
    ($($m:ident),*) => {
        $(
            #[cfg(not(all(target_arch = "wasm32", feature = "js")))]
            pub mod $m;
            #[cfg(all(target_arch = "wasm32", feature = "js"))]
            mod $m;
        )*
    };
}

layers!(
    animation,
    arclen,
    curve,
    ease,
    geom,
    kinds,
    motion,
    rotation,
    spec,
    spring,
    subdivision,
    task,
    track
);
mod export;

#[cfg(all(target_arch = "wasm32", feature = "js"))]
pub mod wasm;

pub use animation::{
    Animation, LoopMode, Orient, Place, Speed, Timing, ToTracksError, JOINT_GRID,
    JOINT_TIME_ACCURACY, MAX_DURATION, MAX_FRAMES, MIN_DURATION, MIN_KEY_GAP, TO_TRACKS_TOLERANCE,
};
pub use arclen::{ArcTable, ARC_ACCURACY};
pub use curve::{
    CatmullRom, Continuity, Curve, Joint, CONTINUITY_TOLERANCE, MAX_COORDINATE, ROUNDING_FLOOR,
};
pub use ease::{Dual, Ease, Family, Mode, MAX_STEPS};
pub use export::css::{
    css_property, idl_name, CssKeyframe, CssTiming, CSS_POSITION_TOLERANCE, CSS_TOLERANCE,
    CSS_TRACK_TOLERANCE,
};
pub use export::gltf::GLTF_TOLERANCE;
pub use geom::basis::{Basis, Matrix4};
pub use geom::cubic::CubicBez;
pub use geom::nearest::NEAREST_ACCURACY;
pub use geom::segment::Segment;
pub use kinds::Kind;
pub use motion::{MatchVelocityError, MotionJoint};
pub use rotation::UNIT_TOLERANCE;
pub use rotation::{wrap_angle, QuatMode, QuatSpline};
pub use spec::data::Data;
pub use spec::error::SpecError;
pub use spec::task::{check_scene, task_from_data};
pub use spec::track::TrackSpec;
pub use spec::{AnimationSpec, ChannelSpec, CurveSpec, Value, MAX_POINTS};
pub use spring::Spring;
pub use subdivision::{
    FlattenError, Leaf, MAX_DEPTH as MAX_FLATTEN_DEPTH, MAX_FLATTEN_POINTS, MIN_RELATIVE_TOLERANCE,
};
pub use task::{Condition, Outcome, Task, TASK_SAMPLES};
pub use track::{
    Extrapolation, Handle, HandleMode, Interpolation, Key, Overshoot, Track, TrackError,
    TrackJoint, ValueRange, EASE_CURVATURE_TOLERANCE, EASE_EXTREMA_SAMPLES,
    MAX_KEYS as MAX_TRACK_KEYS, TIME_ACCURACY,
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
