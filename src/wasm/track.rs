//! `Track` for JS: reads its spec ([`TrackSpec`]), delegates to [`crate::track`], answers
//! in the form of the spec's values: a number for number values, a `Float64Array` for
//! arrays.

use super::{args, err, set, view, MAX_SAMPLES, MAX_VIEW_NUMBERS};
use crate::ease::Ease;
use crate::export::css::{css_property, idl_name, CssKeyframe, CssTiming};
use crate::export::number::Num;
use crate::spec::error::SpecError;
use crate::spec::track::{handle_name, TrackSpec, EXTRAPOLATION_NAMES};
use crate::track::{Extrapolation, Handle, HandleMode, Interpolation, Track};
use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

/// One parameter over time: keys, the stretches between them, and what happens outside.
/// `new Track({ keys: [{ time, value, interpolation?, handles?, in?, out?, tension?,
/// continuity?, bias? }], interpolation?, handles?, before?, after? })`.
#[wasm_bindgen(js_name = Track)]
pub struct JsTrack {
    inner: Track,
    scalar: bool,
}

impl JsTrack {
    /// A value (or slope, offset) in the form of the spec's values.
    fn value(&self, v: [f64; 4]) -> JsValue {
        if self.scalar {
            JsValue::from_f64(v[0])
        } else {
            Float64Array::from(&v[..self.inner.dim()]).into()
        }
    }

    /// [`JsTrack::value`] of a value at time `t` (argument `name`), or the error when it
    /// overflows: far enough out, linear and cycle-offset extrapolation leave the numbers.
    fn value_at_time(&self, v: [f64; 4], t: f64, name: &str) -> Result<JsValue, JsError> {
        finite_at(&v[..self.inner.dim()], t, name)?;
        Ok(self.value(v))
    }

    /// `sample`'s arguments: `t0`, `t1` and a count of 1 to `max`.
    fn sampling(
        &self,
        t0: &JsValue,
        t1: &JsValue,
        count: &JsValue,
        max: usize,
    ) -> Result<(f64, f64, usize), JsError> {
        let (t0, t1) = (args::number(t0, "t0")?, args::number(t1, "t1")?);
        Ok((t0, t1, args::count(count, "count", 1, max)?))
    }

    /// Whether the samples from `t0` to `t1` are all finite: certainly so when both are
    /// within the keys (every stretch is bounded by its finite control values), else looked
    /// at, as linear and offset extrapolation can pass the largest double.
    fn finite(&self, t0: f64, t1: f64, values: &[f64]) -> bool {
        let keys = self.inner.start()..=self.inner.end();
        (keys.contains(&t0) && keys.contains(&t1)) || values.iter().all(|v| v.is_finite())
    }

    /// The error of `count` samples that are not all finite, at the farther end of `t0`..`t1`
    /// (at `t0`, the one time sampled, for one).
    fn finite_or_error(&self, finite: bool, t0: f64, t1: f64, count: usize) -> Result<(), JsError> {
        if finite {
            return Ok(());
        }
        let (name, t) = if count == 1 {
            ("t0", t0)
        } else {
            farther(t0, t1)
        };
        Err(beyond(t, name))
    }

    fn handle(&self, h: Handle) -> Array {
        Array::of2(&JsValue::from_f64(h.dt), &self.value(h.dv))
    }
}

/// Of an interval's two ends, the one farther from 0, with its argument's name: where an
/// extrapolated value leaves the numbers first.
fn farther(t0: f64, t1: f64) -> (&'static str, f64) {
    if t0.abs() > t1.abs() {
        ("t0", t0)
    } else {
        ("t1", t1)
    }
}

/// `Ok` when every value is finite, else the error at argument `name` (time `t`).
fn finite_at(values: &[f64], t: f64, name: &str) -> Result<(), JsError> {
    if values.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    Err(beyond(t, name))
}

/// The error of a value at time `t` (argument `name`) beyond the doubles.
fn beyond(t: f64, name: &str) -> JsError {
    let rule = format!(
        "the track's value at {} is beyond the range of numbers (extrapolated too far)",
        Num(t)
    );
    err(SpecError::new(name, rule))
}

/// An interpolation as a spec writes it: `"hold"`, `"linear"`, `"bezier"`, an ease's name
/// or its object form.
fn interpolation(i: Interpolation) -> JsValue {
    let ease = match i {
        Interpolation::Hold => return "hold".into(),
        Interpolation::Linear => return "linear".into(),
        Interpolation::Bezier => return "bezier".into(),
        Interpolation::Ease(e) => e,
    };
    if let Some(name) = ease.name() {
        return name.into();
    }
    let o = Object::new();
    let list = |v: &[f64]| Array::from_iter(v.iter().map(|&x| JsValue::from_f64(x)));
    match ease {
        Ease::Accelerate { a, d } => {
            set(&o, "accelerate", a);
            set(&o, "decelerate", d);
        }
        Ease::SineCruise { k1, k2 } => set(&o, "sineCruise", list(&[k1, k2])),
        Ease::CubicBezier { x1, y1, x2, y2 } => set(&o, "cubicBezier", list(&[x1, y1, x2, y2])),
        Ease::Steps(n) => set(&o, "steps", n),
        Ease::Spring { spring, seconds } => {
            let form = Object::new();
            if seconds.is_some() {
                set(&form, "stiffness", spring.stiffness);
                set(&form, "damping", spring.damping);
                set(&form, "mass", spring.mass);
                set(&form, "velocity", spring.velocity);
            } else {
                set(&form, "bounce", spring.bounce());
                set(&form, "settle", spring.duration());
            }
            set(&o, "spring", form);
        }
        // Every other ease has a name.
        _ => {}
    }
    o.into()
}

/// A track as the spec `new Track(spec)` reads back into the same track: `{ keys: [{ time,
/// value, interpolation, handles, in?, out?, tension?, continuity?, bias? }], before,
/// after }`, values numbers when `scalar`, else arrays of `dim`.
pub(super) fn track_data(track: &Track, scalar: bool) -> Object {
    let dim = track.dim();
    // `+ 0.0` writes −0 (an in handle of no length) as 0, as JSON would.
    let value = |v: [f64; 4]| -> JsValue {
        if scalar {
            (v[0] + 0.0).into()
        } else {
            v[..dim]
                .iter()
                .map(|&x| JsValue::from_f64(x + 0.0))
                .collect::<Array>()
                .into()
        }
    };
    let pair = |h: &Handle| Array::of2(&(h.dt + 0.0).into(), &value(h.dv));
    let keys = Array::new();
    for k in track.keys() {
        let o = Object::new();
        set(&o, "time", k.time);
        set(&o, "value", value(k.value));
        set(&o, "interpolation", interpolation(k.interpolation));
        set(&o, "handles", handle_name(&k.handles));
        match &k.handles {
            HandleMode::Free {
                in_handle,
                out_handle,
            }
            | HandleMode::Aligned {
                in_handle,
                out_handle,
            } => {
                set(&o, "in", pair(in_handle));
                set(&o, "out", pair(out_handle));
            }
            HandleMode::Tcb {
                tension,
                continuity,
                bias,
            } => {
                set(&o, "tension", *tension);
                set(&o, "continuity", *continuity);
                set(&o, "bias", *bias);
            }
            _ => {}
        }
        keys.push(&o);
    }
    let name = |e: Extrapolation| {
        EXTRAPOLATION_NAMES
            .iter()
            .find(|(_, x)| *x == e)
            .map_or("constant", |(n, _)| n)
    };
    let o = Object::new();
    set(&o, "keys", keys);
    set(&o, "before", name(track.before()));
    set(&o, "after", name(track.after()));
    o
}

/// Each keyframe as `(offset, { offset, [property]: value, easing })`, merged into `out`
/// by offset (both in order: Web Animations wants them so; a merge, since a sort would add
/// kilobytes to the download).
pub(super) fn web_keyframes(property: &str, frames: &[CssKeyframe], out: &mut Vec<(f64, Object)>) {
    let mut merged = Vec::with_capacity(out.len() + frames.len());
    let mut old = std::mem::take(out).into_iter().peekable();
    for f in frames {
        while let Some(o) = old.next_if(|o| o.0 <= f.offset) {
            merged.push(o);
        }
        let o = Object::new();
        set(&o, "offset", f.offset);
        set(&o, property, f.value);
        set(&o, "easing", f.easing.as_str());
        merged.push((f.offset, o));
    }
    merged.extend(old);
    *out = merged;
}

/// `{ keyframes, options }` for `element.animate(keyframes, options)`: times in ms.
pub(super) fn web_animation(frames: Vec<(f64, Object)>, t: CssTiming) -> Object {
    let options = Object::new();
    set(&options, "duration", 1e3 * t.duration);
    set(&options, "delay", 1e3 * t.delay);
    set(&options, "fill", "both");
    set(&options, "iterations", t.iterations);
    set(
        &options,
        "direction",
        if t.alternate { "alternate" } else { "normal" },
    );
    let o = Object::new();
    set(
        &o,
        "keyframes",
        Array::from_iter(frames.into_iter().map(|f| f.1)),
    );
    set(&o, "options", options);
    o
}

#[wasm_bindgen(js_class = Track)]
impl JsTrack {
    /// The track a spec describes, or an `Error` naming the field and the rule.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "TrackSpec")] spec: &JsValue,
    ) -> Result<JsTrack, JsError> {
        let TrackSpec { track, scalar } =
            TrackSpec::from_data(args::data(spec, "spec")?).map_err(err)?;
        Ok(JsTrack {
            inner: track,
            scalar,
        })
    }

    /// Components per value: 1 to 4.
    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// The first key's time.
    #[wasm_bindgen(getter)]
    pub fn start(&self) -> f64 {
        self.inner.start()
    }

    /// The last key's time.
    #[wasm_bindgen(getter)]
    pub fn end(&self) -> f64 {
        self.inner.end()
    }

    /// The value at time `t`: a number, or a `Float64Array` of `dim` numbers.
    #[wasm_bindgen(js_name = valueAt, unchecked_return_type = "number | Float64Array")]
    pub fn value_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<JsValue, JsError> {
        let t = args::number(t, "t")?;
        self.value_at_time(self.inner.value_at(t), t, "t")
    }

    /// d value / d time at `t` (the right derivative at a key; the left one at the last).
    #[wasm_bindgen(js_name = derivativeAt, unchecked_return_type = "number | Float64Array")]
    pub fn derivative_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<JsValue, JsError> {
        Ok(self.value(self.inner.deriv(args::number(t, "t")?)))
    }

    /// `count` values at even times from `t0` to `t1` (both included), `dim` numbers each.
    pub fn sample(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t0: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] t1: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<Float64Array, JsError> {
        let (t0, t1, n) = self.sampling(t0, t1, count, MAX_SAMPLES)?;
        let mut finite = true;
        let out = view::copied(|out| {
            self.inner.sample_into(t0, t1, n, out);
            finite = self.finite(t0, t1, out);
        });
        self.finite_or_error(finite, t0, t1, n)?;
        Ok(out)
    }

    /// `sample(t0, t1, count)` without copying: a `Float64Array` view of wasm memory under
    /// `stateView`'s contract (the same buffer; valid until the next call into inbetween);
    /// at most 7·2^16 numbers (`count · dim`).
    #[wasm_bindgen(js_name = sampleView)]
    pub fn sample_view(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t0: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] t1: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<Float64Array, JsError> {
        let (t0, t1, n) = self.sampling(t0, t1, count, MAX_VIEW_NUMBERS / self.inner.dim())?;
        let mut finite = true;
        let out = view::view(n * self.inner.dim(), |out| {
            self.inner.fill_samples(t0, t1, out);
            finite = self.finite(t0, t1, out);
        });
        self.finite_or_error(finite, t0, t1, n)?;
        Ok(out)
    }

    /// Every key with its handles as found and corrected: `[{ time, value, interpolation,
    /// handles, in: [dt, dv], out: [dt, dv] }]`.
    #[wasm_bindgen(js_name = resolvedKeys, unchecked_return_type = "ResolvedKey[]")]
    pub fn resolved_keys(&self) -> Array {
        let keys = self.inner.keys();
        let out = Array::new();
        for (k, r) in keys.iter().zip(self.inner.resolved_keys()) {
            let o = Object::new();
            set(&o, "time", r.time);
            set(&o, "value", self.value(r.value));
            set(&o, "interpolation", interpolation(r.interpolation));
            set(&o, "handles", handle_name(&k.handles));
            set(&o, "in", self.handle(r.in_handle));
            set(&o, "out", self.handle(r.out_handle));
            out.push(&o);
        }
        out
    }

    /// Each stretch as a cubic Bézier in (time, value): `{ points, exact }`, `points` the
    /// four control points of every stretch, `(time, value…)` each (`4·(1 + dim)` numbers
    /// a stretch), `exact[i]` whether stretch `i` is that cubic (else an ease that is not a
    /// cubic, drawn as the Hermite of its end slopes).
    #[wasm_bindgen(js_name = toBezier, unchecked_return_type = "{ points: Float64Array; exact: boolean[] }")]
    pub fn to_bezier(&self) -> Object {
        let stretches = self.inner.to_bezier();
        let dim = self.inner.dim();
        let mut points = Vec::with_capacity(stretches.len() * 4 * (1 + dim));
        let exact = Array::new();
        for s in &stretches {
            for k in 0..4 {
                points.push(s.times[k]);
                points.extend_from_slice(&s.values[k][..dim]);
            }
            exact.push(&s.exact.into());
        }
        let o = Object::new();
        set(&o, "points", Float64Array::from(&points[..]));
        set(&o, "exact", exact);
        o
    }

    /// The least and greatest value over `[t0, t1]`, per component, exact: `{ min, max }`.
    #[wasm_bindgen(
        unchecked_return_type = "{ min: number | Float64Array; max: number | Float64Array }"
    )]
    pub fn range(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t0: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] t1: &JsValue,
    ) -> Result<Object, JsError> {
        let (t0, t1) = (args::number(t0, "t0")?, args::number(t1, "t1")?);
        let r = self.inner.range(t0, t1);
        let far = farther(t0, t1);
        let o = Object::new();
        set(&o, "min", self.value_at_time(r.min, far.1, far.0)?);
        set(&o, "max", self.value_at_time(r.max, far.1, far.0)?);
        Ok(o)
    }

    /// For each stretch, how far it leaves the interval of its two keys' values:
    /// `[{ above, below }]`, each ≥ 0 per component.
    #[wasm_bindgen(
        unchecked_return_type = "{ above: number | Float64Array; below: number | Float64Array }[]"
    )]
    pub fn overshoot(&self) -> Array {
        let out = Array::new();
        for s in self.inner.overshoot() {
            let o = Object::new();
            set(&o, "above", self.value(s.above));
            set(&o, "below", self.value(s.below));
            out.push(&o);
        }
        out
    }

    /// The track as a function of time at every key: `[{ key, time, value, slope,
    /// curvature, class }]`, the jumps of the value and its first and second derivatives
    /// there, and the strongest class that holds.
    #[wasm_bindgen(unchecked_return_type = "TrackJoint[]")]
    pub fn continuity(&self) -> Array {
        let out = Array::new();
        for j in self.inner.continuity() {
            let o = Object::new();
            set(&o, "key", j.key);
            set(&o, "time", j.time);
            set(&o, "value", j.value_jump);
            set(&o, "slope", j.slope_jump);
            set(&o, "curvature", j.curvature_jump);
            set(&o, "class", j.class.name());
            out.push(&o);
        }
        out
    }

    /// CSS: a comment with the `animation` declaration, then `@keyframes name { … }` of
    /// `property` (a CSS property of plain numbers: `opacity`, `--x`), one keyframe per key
    /// with the timing function of the stretch after it, exact (an ease that is not a cubic
    /// or steps: `linear()` within 0.5 % of it).
    #[wasm_bindgen(js_name = toCssKeyframes)]
    pub fn to_css_keyframes(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] property: &JsValue,
    ) -> Result<String, JsError> {
        let (name, property) = (
            args::string(name, "name")?,
            args::string(property, "property")?,
        );
        self.inner.to_css_keyframes(&name, &property).map_err(err)
    }

    /// `{ keyframes, options }` for `element.animate(...)`: the keyframes of
    /// `toCssKeyframes`, with `property` in camel case (`zIndex`), duration and delay in ms.
    #[wasm_bindgen(js_name = toWebAnimation, unchecked_return_type = "WebAnimation")]
    pub fn to_web_animation(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] property: &JsValue,
    ) -> Result<Object, JsError> {
        let property = args::string(property, "property")?;
        css_property(&property).map_err(err)?;
        let (frames, timing) = self.inner.css_keyframes().map_err(err)?;
        let mut out = Vec::with_capacity(frames.len());
        web_keyframes(&idl_name(&property), &frames, &mut out);
        Ok(web_animation(out, timing))
    }
}
