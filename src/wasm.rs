//! The JavaScript binding: converts, validates arguments, delegates to the core.
//!
//! Every export returns `Result<_, JsError>`, so bad input throws an `Error` whose message
//! names the field or argument; nothing here can panic on user input.

use crate::animation::{Animation, AnimationSpec};
use crate::basis::Basis;
use crate::curve::Curve;
use crate::data::Data;
use crate::ease::Ease;
use crate::error::{count, finite, SpecError};
use crate::rotation::{interpolate, QuatMode};
use crate::spec::{CurveSpec, Kind};
use glam::DVec3;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const SPEC_TYPES: &'static str = r#"
/** The interpolation kinds. */
export type Kind = "linear" | "hermite" | "bezier" | "bspline" | "catmull-rom" | "natural";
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
  | { steps: number };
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
  /** One per point: angles in radians (2D) or unit quaternions [x, y, z, w] (3D). */
  rotations?: (number | [number, number, number, number])[];
  /** Other keyed values, one per point: numbers or vectors of 1 to 3 numbers. */
  channels?: Record<string, (number | number[])[]>;
}
"#;

/// The most points `sample` returns: 2^24, 128 MiB of 3D output.
pub const MAX_SAMPLES: usize = 1 << 24;

fn err(e: SpecError) -> JsError {
    JsError::new(&e.to_string())
}

fn arg(name: &str, x: f64) -> Result<f64, JsError> {
    finite(name, x).map_err(err)
}

/// Every number of `xs` finite, or the error for the first that is not, at `name[i]`
/// (named only on failure: a name for each of many numbers is slow to build).
fn finite_all(name: &str, xs: &[f64]) -> Result<(), JsError> {
    match xs.iter().position(|x| !x.is_finite()) {
        Some(i) => arg(&format!("{name}[{i}]"), xs[i]).map(|_| ()),
        None => Ok(()),
    }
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

#[wasm_bindgen(inline_js = r#"
// A JS value as plain data for the core, in two crossings: a Float64Array "tape" of tags and
// numbers, and its strings (keys, names) joined into one, each on the tape as its length in
// UTF-16 units:
//   0 null or undefined · 1 false · 2 true · 3 number, x · 4 string, its length ·
//   5 array of numbers, n, x₁ … xₙ · 6 other array, n, items · 7 object, n, (key, value)s ·
//   8 anything else, the length of its typeof ·
//   9 array of arrays of m ≥ 1 numbers each (points), n, m, the n·m numbers.
// One tape, grown as needed (to the largest spec read) and reused: Rust copies it out
// before the next call.
let tape = new Float64Array(1024);
let n = 0;
let parts = null;
// Values walked before the rest reads as too large: shared sub-arrays (or a value that
// contains itself) could otherwise make the walk exponential. Arrays of points count once;
// 100,000 points that are not all arrays of numbers take less than half of it.
const BUDGET = 1 << 18;
let budget = 0;

function str(s) {
  parts.push(s);
  tape[n++] = s.length;
}

function room(k) {
  if (n + k > tape.length) {
    const grown = new Float64Array(Math.max(2 * tape.length, n + k));
    grown.set(tape.subarray(0, n));
    tape = grown;
  }
}

/** Whether `v` is an array or a typed array (whose items are numbers, or bigints). */
function list(v) {
  return Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
}

/** Whether every item of the array `v` is a list of numbers. */
function rows(v) {
  for (const row of v) {
    if (!list(row)) return false;
    for (let j = 0; j < row.length; j++) if (typeof row[j] !== "number") return false;
  }
  return true;
}

function walk(v, depth) {
  room(2);
  const type = typeof v;
  if (type === "number") { tape[n++] = 3; tape[n++] = v; }
  else if (v === null || v === undefined) tape[n++] = 0;
  else if (type === "boolean") tape[n++] = v ? 2 : 1;
  else if (type === "string") { tape[n++] = 4; str(v); }
  else if (depth > 64) { tape[n++] = 8; str("a value nested too deeply"); }
  else if (--budget < 0) { tape[n++] = 8; str("a value too large to read"); }
  else if (list(v)) {
    const len = v.length;
    let i = 0;
    while (i < len && typeof v[i] === "number") i++;
    if (i === len) {
      room(len);
      tape[n++] = 5; tape[n++] = len;
      for (i = 0; i < len; i++) tape[n++] = v[i];
    } else if (rows(v)) {
      // Points: every item an array of numbers, written in one go.
      const m = v[0].length;
      let size = 3, same = m > 0;
      for (i = 0; i < len; i++) {
        size += 2 + v[i].length;
        same = same && v[i].length === m;
      }
      room(size);
      if (same) {
        tape[n++] = 9; tape[n++] = len; tape[n++] = m;
        for (i = 0; i < len; i++) {
          const row = v[i];
          for (let j = 0; j < m; j++) tape[n++] = row[j];
        }
      } else {
        tape[n++] = 6; tape[n++] = len;
        for (i = 0; i < len; i++) {
          const row = v[i], k = row.length;
          tape[n++] = 5; tape[n++] = k;
          for (let j = 0; j < k; j++) tape[n++] = row[j];
        }
      }
    } else {
      tape[n++] = 6; tape[n++] = len;
      for (i = 0; i < len; i++) walk(v[i], depth + 1);
    }
  } else if (type === "object") {
    const keys = Object.keys(v);
    tape[n++] = 7; tape[n++] = keys.length;
    for (const k of keys) { room(1); str(k); walk(v[k], depth + 1); }
  } else { tape[n++] = 8; str(type); }
}

/** Encode `value`: returns the strings, joined; `encoded()` then gives the tape. */
export function encode(value) {
  n = 0;
  parts = [];
  budget = BUDGET;
  walk(value, 0);
  const text = parts.join("");
  parts = null;
  return text;
}

export function encoded() {
  return tape.subarray(0, n);
}
"#)]
extern "C" {
    #[wasm_bindgen(catch)]
    fn encode(value: &JsValue) -> Result<String, JsValue>;
    fn encoded() -> Float64Array;
}

/// A JS value as the core's plain data: encoded in JS in one go, decoded here.
fn data(value: &JsValue) -> Result<Data, JsError> {
    let text = encode(value)
        .map_err(|_| err(SpecError::new("spec", "could not be read: a getter threw")))?;
    let tape = encoded().to_vec();
    Ok(Tape {
        nums: &tape,
        text: &text,
        at: 0,
        text_at: 0,
    }
    .read())
}

/// The decoder of `encode`'s tape. It cannot fail: a short tape reads as nulls.
struct Tape<'a> {
    nums: &'a [f64],
    text: &'a str,
    at: usize,
    /// Where the next string starts in `text`, in bytes.
    text_at: usize,
}

impl Tape<'_> {
    fn next(&mut self) -> f64 {
        let x = self.nums.get(self.at).copied().unwrap_or(f64::NAN);
        self.at += 1;
        x
    }

    /// A count, at most what is left of the tape.
    fn len(&mut self) -> usize {
        (self.next() as usize).min(self.left())
    }

    fn left(&self) -> usize {
        self.nums.len().saturating_sub(self.at)
    }

    /// The next `n` numbers (fewer if the tape ends first).
    fn numbers(&mut self, n: usize) -> Vec<f64> {
        let v = self.nums.get(self.at..).unwrap_or(&[]);
        let v = v.get(..n).unwrap_or(v).to_vec();
        self.at += n;
        v
    }

    /// The next string: as many chars of `text` as make its length in UTF-16 units (a JS
    /// string's lone surrogate arrives as U+FFFD, one unit, so the count holds).
    fn string(&mut self) -> String {
        let units = self.next() as usize;
        // `get`, not indexing: a str slicing panic would bring std's string escaping along.
        let rest = self.text.get(self.text_at..).unwrap_or("");
        let (mut count, mut end) = (0, rest.len());
        for (i, c) in rest.char_indices() {
            if count >= units {
                end = i;
                break;
            }
            count += c.len_utf16();
        }
        self.text_at += end;
        rest.get(..end).unwrap_or("").to_string()
    }

    fn read(&mut self) -> Data {
        match self.next() as u8 {
            1 => Data::Bool(false),
            2 => Data::Bool(true),
            3 => Data::Number(self.next()),
            4 => Data::String(self.string()),
            5 => {
                let n = self.len();
                Data::Numbers(self.numbers(n))
            }
            6 => {
                let n = self.len();
                Data::Array((0..n).map(|_| self.read()).collect())
            }
            7 => {
                let n = self.len();
                Data::Object((0..n).map(|_| (self.string(), self.read())).collect())
            }
            8 => Data::Other(self.string()),
            9 => {
                let rows = self.next() as usize;
                let width = (self.next() as usize).max(1);
                let n = rows.saturating_mul(width).min(self.left());
                Data::Rows {
                    width,
                    values: self.numbers(n - n % width),
                }
            }
            _ => Data::Null,
        }
    }
}

fn set(obj: &Object, key: &str, value: impl Into<JsValue>) {
    // Setting a plain data property on a fresh object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), &value.into());
}

/// A spline curve. `new Curve({ kind, points, closed?, tangents?, alpha?, tension?, clamped? })`.
#[wasm_bindgen(js_name = Curve)]
pub struct JsCurve {
    inner: Curve,
}

impl JsCurve {
    fn point_arg(&self, name: &str, p: &[f64]) -> Result<DVec3, JsError> {
        if p.len() != self.inner.dim() {
            let rule = format!(
                "must have {} coordinates, got {}",
                self.inner.dim(),
                p.len()
            );
            return Err(err(SpecError::new(name, rule)));
        }
        finite_all(name, p)?;
        let mut v = [0.0; 3];
        v[..p.len()].copy_from_slice(p);
        Ok(DVec3::from_array(v))
    }
}

#[wasm_bindgen(js_class = Curve)]
impl JsCurve {
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "CurveSpec")] spec: JsValue,
    ) -> Result<JsCurve, JsError> {
        let spec = CurveSpec::from_data(data(&spec)?).map_err(err)?;
        Ok(JsCurve {
            inner: Curve::new(&spec).map_err(err)?,
        })
    }

    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.inner.dim()
    }

    #[wasm_bindgen(getter, js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.inner.segment_count()
    }

    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> bool {
        self.inner.is_closed()
    }

    #[wasm_bindgen(getter)]
    pub fn kind(&self) -> String {
        self.inner.kind().name().to_string()
    }

    /// `Q(u)` as `dim` numbers.
    #[wasm_bindgen(js_name = pointAt)]
    pub fn point_at(&self, u: f64) -> Result<Vec<f64>, JsError> {
        let u = arg("u", u)?;
        Ok(coords(self.inner.point_at(u), self.inner.dim()))
    }

    /// `dQ/dt` (order 1) or `d²Q/dt²` (order 2) at `u`.
    #[wasm_bindgen(js_name = derivativeAt)]
    pub fn derivative_at(&self, u: f64, order: f64) -> Result<Vec<f64>, JsError> {
        let u = arg("u", u)?;
        let order = count("order", order, 1, 2).map_err(err)?;
        Ok(coords(
            self.inner.derivative_at(u, order as u8),
            self.inner.dim(),
        ))
    }

    /// `count` points at `u = k/(count − 1)`, interleaved; `count` an integer in [2, 2^24].
    pub fn sample(&self, count_: f64) -> Result<Vec<f64>, JsError> {
        let n = count("count", count_, 2, MAX_SAMPLES).map_err(err)?;
        let mut out = Vec::new();
        self.inner.sample_into(n, &mut out);
        Ok(out)
    }

    /// The signed curvature at `u` (2D: positive turning counter-clockwise in y-up axes).
    #[wasm_bindgen(js_name = curvatureAt)]
    pub fn curvature_at(&self, u: f64) -> Result<f64, JsError> {
        Ok(self.inner.curvature_at(arg("u", u)?))
    }

    /// The curvature vector `κN` at `u`: towards the centre of the osculating circle.
    #[wasm_bindgen(js_name = curvatureVectorAt)]
    pub fn curvature_vector_at(&self, u: f64) -> Result<Vec<f64>, JsError> {
        Ok(coords(
            self.inner.curvature_vector(arg("u", u)?),
            self.inner.dim(),
        ))
    }

    /// A curvature comb: at `count` values of `u`, the point and the curvature vector `κN`,
    /// `2·dim` numbers each.
    #[wasm_bindgen(js_name = curvatureComb)]
    pub fn curvature_comb(&self, count_: f64) -> Result<Vec<f64>, JsError> {
        let n = count("count", count_, 2, MAX_SAMPLES).map_err(err)?;
        let dim = self.inner.dim();
        let mut out = Vec::with_capacity(n * 2 * dim);
        for k in 0..n {
            let u = k as f64 / (n - 1) as f64;
            out.extend_from_slice(&self.inner.point_at(u).to_array()[..dim]);
            out.extend_from_slice(&self.inner.curvature_vector(u).to_array()[..dim]);
        }
        Ok(out)
    }

    /// The Bézier control points of every segment, (3m + 1)·dim numbers.
    #[wasm_bindgen(js_name = toBezier)]
    pub fn to_bezier(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.inner.to_bezier_into(&mut out);
        out
    }

    /// The SVG path data (`d`) of the curve as exact cubic Béziers (2D curves).
    #[wasm_bindgen(js_name = toSvgPath)]
    pub fn to_svg_path(&self) -> Result<String, JsError> {
        self.inner
            .to_svg_path()
            .ok_or_else(|| err(SpecError::new("toSvgPath", "needs a 2D curve")))
    }

    /// `[{ joint, position, first, second, class }]` for every joint.
    pub fn continuity(&self) -> Array {
        self.inner
            .continuity()
            .iter()
            .map(|j| {
                let o = Object::new();
                set(&o, "joint", j.joint as f64);
                set(&o, "position", j.position);
                set(&o, "first", j.first);
                set(&o, "second", j.second);
                set(&o, "class", j.class.name());
                JsValue::from(o)
            })
            .collect()
    }

    /// de Casteljau's levels at `u` in the segment holding it: 4, 3, 2 and 1 points.
    #[wasm_bindgen(js_name = deCasteljau)]
    pub fn de_casteljau(&self, u: f64) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(arg("u", u)?);
        let (l0, l1, l2, q) = bez.de_casteljau(t);
        let dim = self.inner.dim();
        let levels: [&[DVec3]; 4] = [&l0, &l1, &l2, &[q]];
        Ok(levels
            .iter()
            .map(|l| JsValue::from(Float64Array::from(&flat(l, dim)[..])))
            .collect())
    }

    /// The two Bézier halves of the segment holding `u`, split there.
    pub fn split(&self, u: f64) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(arg("u", u)?);
        let (a, b) = bez.split(t);
        let dim = self.inner.dim();
        Ok([a, b]
            .iter()
            .map(|h| JsValue::from(Float64Array::from(&flat(&h.to_array(), dim)[..])))
            .collect())
    }

    /// The polyline of the flatness recursion with ratio `1 + epsilon`.
    pub fn flatten(&self, epsilon: f64) -> Result<Vec<f64>, JsError> {
        let points = self.inner.flatten(epsilon).map_err(err)?;
        Ok(flat(&points, self.inner.dim()))
    }

    /// The recursion's leaves, `4 + 2·dim` numbers each:
    /// `segment, t0, t1, depth, from (dim), to (dim)`.
    #[wasm_bindgen(js_name = flattenTree)]
    pub fn flatten_tree(&self, epsilon: f64) -> Result<Vec<f64>, JsError> {
        let dim = self.inner.dim();
        let leaves = self.inner.flatten_tree(epsilon).map_err(err)?;
        let mut out = Vec::with_capacity(leaves.len() * (4 + 2 * dim));
        for l in &leaves {
            out.extend_from_slice(&[l.segment as f64, l.t0, l.t1, l.depth as f64]);
            out.extend_from_slice(&l.from.to_array()[..dim]);
            out.extend_from_slice(&l.to.to_array()[..dim]);
        }
        Ok(out)
    }

    /// A polyline within `tolerance` of the curve, with close to the fewest segments.
    #[wasm_bindgen(js_name = flattenTolerance)]
    pub fn flatten_tolerance(&self, tolerance: f64) -> Result<Vec<f64>, JsError> {
        let points = self.inner.flatten_tolerance(tolerance).map_err(err)?;
        Ok(flat(&points, self.inner.dim()))
    }

    /// The arc length of the whole curve.
    pub fn length(&self) -> f64 {
        self.inner.length()
    }

    /// Arc length from the start to `u`.
    #[wasm_bindgen(js_name = distanceAt)]
    pub fn distance_at(&self, u: f64) -> Result<f64, JsError> {
        Ok(self.inner.distance_at(arg("u", u)?))
    }

    /// The `u` at arc length `s` (clamped open, wrapped closed).
    #[wasm_bindgen(js_name = uAtDistance)]
    pub fn u_at_distance(&self, s: f64) -> Result<f64, JsError> {
        Ok(self.inner.u_at_distance(arg("s", s)?))
    }

    /// The point at arc length `s`.
    #[wasm_bindgen(js_name = pointAtDistance)]
    pub fn point_at_distance(&self, s: f64) -> Result<Vec<f64>, JsError> {
        Ok(coords(
            self.inner.point_at_distance(arg("s", s)?),
            self.inner.dim(),
        ))
    }

    /// The points at each of the arc lengths `distances`, concatenated (`dim` numbers each):
    /// one call for many, where `pointAtDistance` costs a crossing per point.
    #[wasm_bindgen(js_name = pointsAtDistances)]
    pub fn points_at_distances(&self, distances: &[f64]) -> Result<Vec<f64>, JsError> {
        let dim = self.inner.dim();
        finite_all("distances", distances)?;
        let mut out = Vec::with_capacity(distances.len() * dim);
        for &s in distances {
            let p = self.inner.point_at_distance(s);
            out.extend_from_slice(&p.to_array()[..dim]);
        }
        Ok(out)
    }

    /// `count` points equally spaced along the curve, both ends included.
    #[wasm_bindgen(js_name = sampleEvenly)]
    pub fn sample_evenly(&self, count_: f64) -> Result<Vec<f64>, JsError> {
        let n = count("count", count_, 2, MAX_SAMPLES).map_err(err)?;
        let mut out = Vec::new();
        self.inner.sample_evenly_into(n, &mut out);
        Ok(out)
    }

    /// `{ u, distance }` of the curve point nearest to `point`.
    pub fn nearest(&self, point: Vec<f64>) -> Result<Object, JsError> {
        let p = self.point_arg("point", &point)?;
        let (u, distance) = self.inner.nearest(p);
        let o = Object::new();
        set(&o, "u", u);
        set(&o, "distance", distance);
        Ok(o)
    }
}

/// A keyframed animation. `new Animation({ path, duration, keyTimes?, speed?, ease?, loop?,
/// orient?, rotations?, channels? })`.
#[wasm_bindgen(js_name = Animation)]
pub struct JsAnimation {
    inner: Animation,
    /// What the `*View` methods return a view of, reused from call to call.
    frame: Vec<f64>,
}

#[wasm_bindgen(js_class = Animation)]
impl JsAnimation {
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "AnimationSpec")] spec: JsValue,
    ) -> Result<JsAnimation, JsError> {
        let spec = AnimationSpec::from_data(data(&spec)?).map_err(err)?;
        Ok(JsAnimation {
            inner: Animation::new(&spec).map_err(err)?,
            frame: Vec::new(),
        })
    }

    #[wasm_bindgen(getter)]
    pub fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// The time at which the object passes each joint (each key of interpolating kinds).
    #[wasm_bindgen(getter, js_name = keyTimes)]
    pub fn key_times(&self) -> Vec<f64> {
        self.inner.key_times().to_vec()
    }

    /// The path's length.
    #[wasm_bindgen(getter, js_name = pathLength)]
    pub fn path_length(&self) -> f64 {
        self.inner.path().length()
    }

    /// The position at time `t` (seconds).
    #[wasm_bindgen(js_name = positionAt)]
    pub fn position_at(&self, t: f64) -> Result<Vec<f64>, JsError> {
        let p = self.inner.position_at(arg("t", t)?);
        Ok(coords(p, self.inner.path().dim()))
    }

    /// Arc length travelled along the path so far in this cycle.
    #[wasm_bindgen(js_name = distanceAt)]
    pub fn distance_at(&self, t: f64) -> Result<f64, JsError> {
        Ok(self.inner.distance_at(arg("t", t)?))
    }

    /// The speed, ≥ 0, in the path's units per second.
    #[wasm_bindgen(js_name = speedAt)]
    pub fn speed_at(&self, t: f64) -> Result<f64, JsError> {
        Ok(self.inner.speed_at(arg("t", t)?))
    }

    /// 2D: `[x, y, angle]`; 3D: `[x, y, z, qx, qy, qz, qw]`.
    #[wasm_bindgen(js_name = stateAt)]
    pub fn state_at(&self, t: f64) -> Result<Vec<f64>, JsError> {
        let mut out = Vec::with_capacity(7);
        self.inner.state_into(arg("t", t)?, &mut out);
        Ok(out)
    }

    /// The states at each of `times`, concatenated.
    #[wasm_bindgen(js_name = sampleStates)]
    pub fn sample_states(&self, times: Vec<f64>) -> Result<Vec<f64>, JsError> {
        finite_all("times", &times)?;
        let mut out = Vec::with_capacity(times.len() * self.inner.state_len());
        for &t in &times {
            self.inner.state_into(t, &mut out);
        }
        Ok(out)
    }

    /// The states at the frame times `k / fps` of one cycle.
    pub fn inbetweens(&self, fps: f64) -> Result<Vec<f64>, JsError> {
        let times = self.inner.frame_times(fps).map_err(err)?;
        let mut out = Vec::with_capacity(times.len() * self.inner.state_len());
        for t in times {
            self.inner.state_into(t, &mut out);
        }
        Ok(out)
    }

    /// `stateAt(t)` without copying: the state is written into this animation's own
    /// buffer and returned as a `Float64Array` view of wasm memory. The view is valid until
    /// the next call into inbetween (which may reuse the buffer, or grow wasm memory and
    /// detach it): read it at once, or copy it with `slice()`.
    #[wasm_bindgen(js_name = stateView)]
    pub fn state_view(&mut self, t: f64) -> Result<Float64Array, JsError> {
        let t = arg("t", t)?;
        self.frame.clear();
        self.inner.state_into(t, &mut self.frame);
        Ok(self.view())
    }

    /// `sampleStates(times)` without copying the output, as `stateView`: the states of a
    /// crowd of objects in one frame, say.
    #[wasm_bindgen(js_name = statesView)]
    pub fn states_view(&mut self, times: &[f64]) -> Result<Float64Array, JsError> {
        finite_all("times", times)?;
        self.frame.clear();
        for &t in times {
            self.inner.state_into(t, &mut self.frame);
        }
        Ok(self.view())
    }

    /// `{ name: value }` of every channel at time `t`: numbers, or arrays for vectors.
    #[wasm_bindgen(js_name = channelsAt)]
    pub fn channels_at(&self, t: f64) -> Result<Object, JsError> {
        let o = Object::new();
        for (name, scalar, v) in self.inner.channels_at(arg("t", t)?) {
            if scalar {
                set(&o, name, v[0]);
            } else {
                set(&o, name, Float64Array::from(&v[..]));
            }
        }
        Ok(o)
    }

    /// The path's `u` where the object is at time `t`.
    #[wasm_bindgen(js_name = uAt)]
    pub fn u_at(&self, t: f64) -> Result<f64, JsError> {
        Ok(self.inner.place(arg("t", t)?).u)
    }

    /// CSS `@keyframes name { … }` moving an element along the animation (within 0.5 % of
    /// the path's size), with a comment giving the `animation` declaration.
    #[wasm_bindgen(js_name = toCssKeyframes)]
    pub fn to_css_keyframes(&self, name: &str) -> Result<String, JsError> {
        self.inner.to_css_keyframes(name).map_err(err)
    }

    /// A glTF 2.0 document (JSON, buffer embedded) animating one node along the path.
    #[wasm_bindgen(js_name = toGltf)]
    pub fn to_gltf(&self) -> String {
        self.inner.to_gltf()
    }

    /// The ease as CSS: `cubic-bezier()`/`steps()` where exact, else `linear()` within 0.5 %.
    #[wasm_bindgen(js_name = easeCss)]
    pub fn ease_css(&self) -> String {
        self.inner.ease().to_css()
    }

    /// The ease at normalized time `tau ∈ [0, 1]`.
    #[wasm_bindgen(js_name = easeAt)]
    pub fn ease_at(&self, tau: f64) -> Result<f64, JsError> {
        Ok(self.inner.ease().eval(arg("tau", tau)?))
    }
}

impl JsAnimation {
    fn view(&self) -> Float64Array {
        // SAFETY: the view aliases `frame`, which nothing changes or frees before the next
        // call on this animation, and nothing allocates between here and the return to JS;
        // the contract of the `*View` methods (read before calling in again) covers the rest.
        unsafe { Float64Array::view(&self.frame) }
    }
}

/// `count` values of an ease (a name or an ease object) at `τ = k / (count − 1)`.
#[wasm_bindgen(js_name = sampleEase)]
pub fn sample_ease(
    #[wasm_bindgen(unchecked_param_type = "Ease")] ease: JsValue,
    count_: f64,
) -> Result<Vec<f64>, JsError> {
    let n = count("count", count_, 2, MAX_SAMPLES).map_err(err)?;
    let ease = Ease::from_data(data(&ease)?).map_err(err)?;
    Ok(ease.sample(n))
}

/// The rotation at `u` over quaternion keys (`[x, y, z, w]` each, flattened), by `mode`:
/// `"slerp"`, `"squad"` or `"naive"` (component-wise lerp of the keys as given).
#[wasm_bindgen(js_name = interpolateQuaternions)]
pub fn interpolate_quaternions(
    keys: Vec<f64>,
    closed: bool,
    mode: &str,
    u: f64,
) -> Result<Vec<f64>, JsError> {
    let mode = match mode {
        "slerp" => QuatMode::Slerp,
        "squad" => QuatMode::Squad,
        "naive" => QuatMode::Naive,
        _ => {
            return Err(err(SpecError::new(
                "mode",
                format!("must be slerp, squad or naive, got \"{mode}\""),
            )))
        }
    };
    let n = keys.len() / 4;
    if keys.len() % 4 != 0 || n < if closed { 3 } else { 2 } {
        let rule = format!(
            "must be at least {} quaternions of 4 numbers, got {} numbers",
            if closed { 3 } else { 2 },
            keys.len()
        );
        return Err(err(SpecError::new("keys", rule)));
    }
    let mut qs = Vec::with_capacity(n);
    for (i, c) in keys.chunks(4).enumerate() {
        for (j, x) in c.iter().enumerate() {
            arg(&format!("keys[{}]", 4 * i + j), *x)?;
        }
        let q = glam::DQuat::from_xyzw(c[0], c[1], c[2], c[3]);
        if (q.length() - 1.0).abs() > crate::animation::UNIT_TOLERANCE {
            return Err(err(SpecError::new(
                format!("keys[{i}]"),
                "must be a unit quaternion",
            )));
        }
        qs.push(q);
    }
    let q = interpolate(&qs, closed, mode, arg("u", u)?);
    Ok(vec![q.x, q.y, q.z, q.w])
}

/// The rotation matrix of a unit quaternion `[x, y, z, w]`: its columns, the images of the
/// x, y and z axes (9 numbers).
#[wasm_bindgen(js_name = rotationAxes)]
pub fn rotation_axes(q: Vec<f64>) -> Result<Vec<f64>, JsError> {
    if q.len() != 4 {
        return Err(err(SpecError::new(
            "q",
            format!("must have 4 numbers, got {}", q.len()),
        )));
    }
    finite_all("q", &q)?;
    let m = glam::DMat3::from_quat(glam::DQuat::from_xyzw(q[0], q[1], q[2], q[3]).normalize());
    Ok(m.to_cols_array().to_vec())
}

/// Every ease name, for menus.
#[wasm_bindgen(js_name = easeNames)]
pub fn ease_names() -> Vec<String> {
    Ease::names()
}

fn basis_of(kind: &str) -> Result<Basis, JsError> {
    let kind = Kind::try_from_name(kind).ok_or_else(|| {
        let names: Vec<String> = Kind::ALL.iter().map(|k| k.name().to_string()).collect();
        err(SpecError::new(
            "kind",
            format!("must be one of {}, got \"{kind}\"", names.join(", ")),
        ))
    })?;
    Ok(match kind {
        Kind::Linear => Basis::Linear,
        Kind::Hermite | Kind::Natural => Basis::Hermite,
        Kind::Bezier => Basis::Bezier,
        Kind::BSpline => Basis::BSpline,
        Kind::CatmullRom => Basis::Cardinal(0.0),
    })
}

/// The kind's basis matrix `M` as 4 rows of 4 numbers (natural splines use Hermite's).
#[wasm_bindgen(js_name = basisMatrix)]
pub fn basis_matrix(kind: &str) -> Result<Array, JsError> {
    Ok(basis_of(kind)?
        .matrix()
        .iter()
        .map(|row| JsValue::from(Array::from_iter(row.iter().map(|x| JsValue::from(*x)))))
        .collect())
}

/// The blending functions `B(t) = T · M`: the weight of each of the four geometry rows.
#[wasm_bindgen]
pub fn blend(kind: &str, t: f64) -> Result<Vec<f64>, JsError> {
    Ok(basis_of(kind)?.blend(arg("t", t)?).to_vec())
}
