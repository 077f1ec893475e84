//! The JavaScript binding: reads every argument, delegates to the core, returns numbers as
//! `Float64Array`s.
//!
//! Every export takes its arguments as `JsValue`s (or none) and reads them with the checked
//! readers of [`args`]: a number must be a JS number, a string a string, an array an array
//! or a typed array of numbers, each within the call's limit; anything else throws an
//! `Error` whose message starts with the argument's name and a colon. No wasm-bindgen glue
//! coerces a value or copies it into wasm memory before it is checked, user code (getters,
//! Proxy traps) runs only in JS while nothing borrows wasm memory, and every error path
//! frees what it allocated. Every export returns `Result<_, JsError>` or cannot fail;
//! nothing here can panic on user input.
//!
//! `boundary.js` is the JS half: the number fast path, the array reader, the spec encoder,
//! the names of JS types for messages, and `continuity()`'s objects. The receiver of every
//! method is checked in JS too, by the glue (`scripts/glue.mjs`): wasm-bindgen's own check
//! throws from inside wasm, which leaks wasm's stack pointers a little on each call.

mod animation;
mod args;
mod curve;
mod functions;
mod tape;
mod track;
mod view;

pub use animation::JsAnimation;
pub use curve::JsCurve;
pub use functions::*;
pub use track::JsTrack;

use crate::geom::basis::Matrix4;
use crate::spec::error::SpecError;
use glam::DVec3;
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const SPEC_TYPES: &'static str = r#"
/** The interpolation kinds. */
export type Kind = "linear" | "hermite" | "bezier" | "bspline" | "catmull-rom" | "natural";
/** Numbers, as an array or a typed array of numbers (not of bigints). */
export type Numbers = readonly number[] | Float64Array | Float32Array | Int32Array | Uint32Array
  | Int16Array | Uint16Array | Int8Array | Uint8Array | Uint8ClampedArray;
/** A point: [x, y] or [x, y, z], as an array or a typed array. */
export type Point = [number, number] | [number, number, number] | Float64Array | Float32Array;
/** A curve: keys or control points of one dimension, and the kind's options. */
export interface CurveSpec {
  kind: Kind;
  points: Point[];
  /** Loop back to the first point (default false). */
  closed?: boolean;
  /** Hermite: one tangent per point. */
  tangents?: Point[];
  /** Catmull-Rom knots: 0 uniform (default), 0.5 centripetal, 1 chordal. */
  alpha?: number;
  /** Catmull-Rom tension in [-1, 1] (default 0). */
  tension?: number;
  /** B-spline: repeat the end points (default true). */
  clamped?: boolean;
}
type PennerFamily = "quad" | "cubic" | "quart" | "quint" | "sine" | "expo" | "circ" | "back" | "elastic" | "bounce";
/** An ease: a name or one of the object forms. */
export type Ease =
  | "linear" | "sine" | "smoothstep"
  | `${PennerFamily}-${"in" | "out" | "in-out"}`
  | { accelerate: number; decelerate?: number }
  | { sineCruise: [number, number] }
  | { cubicBezier: [number, number, number, number] }
  | { steps: number }
  /** A damped spring from 0 to 1: constants per second (evaluated at τ · duration), or
   * SwiftUI's bounce in [0, 1) and settle time in units of the duration (default 1). */
  | { spring: { stiffness: number; damping: number; mass?: number; velocity?: number } | { bounce: number; settle?: number } };
/** One joint of a curve, as `continuity()` gives it: the jumps in Q, dQ/dt and d²Q/dt². */
export interface Joint {
  /** Joint k lies between segments k − 1 and k; joint 0 is a closed curve's seam. */
  joint: number;
  position: number;
  first: number;
  second: number;
  class: "C2" | "C1" | "G1" | "C0" | "none";
}
/** A keyframed animation along a path. */
export interface AnimationSpec {
  path: CurveSpec;
  /** Seconds in [1e-6, 1e9]. */
  duration: number;
  /** The time at each joint: strictly increasing from 0 to duration. */
  keyTimes?: number[];
  speed?: "keyed" | "constant";
  ease?: Ease;
  loop?: "once" | "repeat" | "pingpong";
  orient?: "fixed" | "path";
  /** One per point: angles in radians (2D) or unit quaternions [x, y, z, w] (3D); or a
   * track of its own (angles, or quaternions: slerp after linear keys, squad after Bézier
   * and eased ones). */
  rotations?: (number | [number, number, number, number])[] | TrackSpec;
  /** Other keyed values: one per point (numbers or vectors of 1 to 3 numbers), or a track
   * of its own, evaluated at the time within the cycle. */
  channels?: Record<string, (number | number[])[] | TrackSpec>;
  /** The distance travelled, as a fraction of the path's length, against the time within
   * the cycle: instead of speed and ease. */
  timing?: TrackSpec;
}
/** The motion's continuity in time at one moment, as `motionContinuity()` gives it. */
export interface MotionJoint {
  time: number;
  /** The path's joint passed then, or −1. */
  joint: number;
  /** The timing track's key then, or −1. */
  key: number;
  position: number;
  velocity: number;
  acceleration: number;
  class: "C2" | "C1" | "G1" | "C0" | "none";
}
/** The stretch after a key: hold, linear, bezier, or an ease. */
export type Interpolation = "hold" | "linear" | "bezier" | Ease;
/** How a key's handles are found. */
export type HandleMode = "free" | "aligned" | "vector" | "auto" | "auto-clamped" | "monotone" | "tcb";
/** A key's value: a number, or an array of 1 to 4 numbers (one form for every key). */
export type TrackValue = number | Numbers;
/** A handle: its time offset from the key (≤ 0 in, ≥ 0 out) and its value offset. */
export type TrackHandle = [number, TrackValue];
/** One key of a track. */
export interface TrackKey {
  time: number;
  value: TrackValue;
  /** The stretch to the next key (default: the spec's, else "bezier"). */
  interpolation?: Interpolation;
  /** Default: the spec's, else "auto-clamped". */
  handles?: HandleMode;
  /** Free and aligned keys only, and required there. */
  in?: TrackHandle;
  out?: TrackHandle;
  /** TCB keys only, each in [-1, 1] (default 0). */
  tension?: number;
  continuity?: number;
  bias?: number;
}
type Extrapolation = "constant" | "linear" | "cycle" | "cycle-offset" | "mirror";
/** One parameter over time. */
export interface TrackSpec {
  /** Times strictly increasing. */
  keys: TrackKey[];
  interpolation?: Interpolation;
  handles?: HandleMode;
  /** Before the first key and after the last (default "constant"). */
  before?: Extrapolation;
  after?: Extrapolation;
}
/** A key with its handles as found, as `resolvedKeys()` gives it. */
export interface ResolvedKey {
  time: number;
  value: number | Float64Array;
  interpolation: Interpolation;
  handles: HandleMode;
  in: [number, number | Float64Array];
  out: [number, number | Float64Array];
}
/** Keyframes and options for `element.animate(keyframes, options)`: each keyframe has
 * its offset, its easing (the stretch after it) and one property (camel case: `zIndex`;
 * a custom property as it is), a number, or the `transform` of an animation's path. */
export interface WebAnimation {
  keyframes: ({ offset: number; easing: string } & Record<string, number | string>)[];
  /** Duration and delay in milliseconds. */
  options: { duration: number; delay: number; fill: "both"; iterations: number; direction: "normal" | "alternate" };
}
/** A track's continuity at one key: the jumps of its value, slope and second derivative. */
export interface TrackJoint {
  key: number;
  time: number;
  value: number;
  slope: number;
  curvature: number;
  class: "C2" | "C1" | "G1" | "C0" | "none";
}
/** One measurable condition of an exercise (exactly one leading field). */
export type TaskCondition =
  | { passes: number[]; between: [number, number]; within: number }
  | { arrives: "still"; within?: number }
  | { overshoot: "none"; within?: number }
  | { continuity: "C0" | "G1" | "C1" | "C2" }
  | { inside: number[] }
  | { length: [number, number] }
  | { speed: "constant"; within: number };
/** An exercise: every condition must hold. */
export interface TaskSpec {
  id?: string;
  title?: string;
  text?: string;
  conditions: TaskCondition[];
}
/** What `checkTask` measured: one result per condition, in order. */
export interface TaskResult {
  pass: boolean;
  results: { pass: boolean; measured: number; time?: number; class?: "C2" | "C1" | "G1" | "C0" | "none" }[];
}
"#;

// The limits of the bulk calls. No call returns more than 2^24 numbers (128 MiB of f64), or
// reads more than that from an argument; each limit is in the call's error message.

/// `sample`, `sampleEvenly`: at most 2^22 points (at 3D, 12.6 million numbers: 96 MiB).
pub const MAX_SAMPLES: usize = 1 << 22;
/// `curvatureComb`: at most 2^21 teeth, `2·dim` numbers each (at 3D, 96 MiB).
pub const MAX_COMB: usize = 1 << 21;
/// `sampleEase`: at most 2^24 values (128 MiB).
pub const MAX_EASE_SAMPLES: usize = 1 << 24;
/// `pointsAtDistances`: at most 2^22 distances in (32 MiB), `dim` numbers each out (96 MiB).
pub const MAX_DISTANCES: usize = 1 << 22;
/// `sampleStates`: at most 2^21 times in (16 MiB), 7 numbers each out at 3D (112 MiB).
pub const MAX_TIMES: usize = 1 << 21;
/// `statesView`: at most 2^16 times, so the view arena never holds more than 7·2^16 numbers
/// (3.5 MiB), and its outgrown buffers together less than that again.
pub const MAX_VIEW_TIMES: usize = 1 << 16;
/// Any view: at most as many numbers as `statesView`'s largest (7·2^16).
pub const MAX_VIEW_NUMBERS: usize = 7 * MAX_VIEW_TIMES;
/// `interpolateQuaternions`: at most 2^16 keys (the spline over them is built on each call:
/// 8 MiB and a few milliseconds at the limit).
pub const MAX_QUATERNION_KEYS: usize = 1 << 16;
/// A string argument (a kind, a mode, a CSS name): at most 1024 UTF-16 units.
pub const MAX_STRING: usize = 1024;

fn err(e: SpecError) -> JsError {
    JsError::new(&e.to_string())
}

/// A point's `dim` coordinates, returned to JS as a `Float64Array`. (A `Vec` crosses as one
/// copy out of wasm memory; building a `Float64Array` here costs twice as much per call.)
fn coords(p: DVec3, dim: usize) -> Vec<f64> {
    p.to_array()[..dim].to_vec()
}

fn flat(points: &[DVec3], dim: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(points.len() * dim);
    for p in points {
        out.extend_from_slice(&p.to_array()[..dim]);
    }
    out
}

/// A 4×4 matrix as 4 arrays of 4 numbers (rows as multiplied by `T`).
fn matrix(m: &Matrix4) -> Array {
    m.iter()
        .map(|row| JsValue::from(row.iter().map(|x| JsValue::from(*x)).collect::<Array>()))
        .collect()
}

fn set(obj: &Object, key: &str, value: impl Into<JsValue>) {
    // Setting a plain data property on a fresh object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), &value.into());
}
