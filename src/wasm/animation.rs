//! `Animation` for JS: reads its arguments (`args`), delegates to [`crate::animation`],
//! returns states as `Float64Array`s, or as views of the view arena (`view`).

use super::{args, coords, err, set, view, MAX_TIMES, MAX_VIEW_TIMES};
use crate::animation::Animation;
use crate::export::css::idl_name;
use crate::export::number::Num;
use crate::motion::MatchVelocityError;
use crate::spec::error::SpecError;
use crate::spec::AnimationSpec;
use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

/// A keyframed animation. `new Animation({ path, duration, keyTimes?, speed?, ease?, loop?,
/// orient?, rotations?, channels? })`.
#[wasm_bindgen(js_name = Animation)]
pub struct JsAnimation {
    inner: Animation,
}

impl JsAnimation {
    /// The states at `times`, one after another, into `out` (exactly `times.len()` states):
    /// written into the slice, so that nothing can reallocate the view arena.
    fn states_into(&self, times: &[f64], out: &mut [f64]) {
        let mut state = Vec::with_capacity(7);
        for (&t, slot) in times
            .iter()
            .zip(out.chunks_exact_mut(self.inner.state_len()))
        {
            state.clear();
            self.inner.state_into(t, &mut state);
            for (to, &x) in slot.iter_mut().zip(&state) {
                *to = x;
            }
        }
    }
}

#[wasm_bindgen(js_class = Animation)]
impl JsAnimation {
    /// The animation a spec describes; throws an Error naming the field and the rule it
    /// breaks.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "AnimationSpec")] spec: &JsValue,
    ) -> Result<JsAnimation, JsError> {
        let spec = AnimationSpec::from_data(args::data(spec, "spec")?).map_err(err)?;
        Ok(JsAnimation {
            inner: Animation::new(&spec).map_err(err)?,
        })
    }

    /// The same animation with its per-point channels and 2D key angles as tracks of their
    /// own, keyed at the moments the object passes the joints: equal to rounding where the
    /// speed is keyed with the linear ease, else within 1e-6 of the largest of 1 and the
    /// channel's values (the angles up to whole turns). A new Animation; this one is kept.
    #[wasm_bindgen(js_name = toTracks)]
    pub fn to_tracks(&self) -> Result<JsAnimation, JsError> {
        match self.inner.to_tracks() {
            Ok(inner) => Ok(JsAnimation { inner }),
            Err(e) => Err(err(SpecError::new("animation", e.to_string()))),
        }
    }

    /// One cycle, in seconds.
    #[wasm_bindgen(getter)]
    pub fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// The key times: the time of each joint under keyed speed (`spec.keyTimes`, or even).
    #[wasm_bindgen(getter, js_name = keyTimes)]
    pub fn key_times(&self) -> Vec<f64> {
        self.inner.key_times().to_vec()
    }

    /// The times within one cycle at which the object passes each joint (each key of the
    /// interpolating kinds), after the speed mode and the ease: the first arrival of each.
    #[wasm_bindgen(js_name = jointTimes)]
    pub fn joint_times(&self) -> Vec<f64> {
        self.inner.joint_times()
    }

    /// The path's length.
    #[wasm_bindgen(getter, js_name = pathLength)]
    pub fn path_length(&self) -> f64 {
        self.inner.path().length()
    }

    /// The position at time `t` (seconds).
    #[wasm_bindgen(js_name = positionAt)]
    pub fn position_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let p = self.inner.position_at(args::number(t, "t")?);
        Ok(coords(p, self.inner.path().dim()))
    }

    /// Arc length travelled along the path so far in this cycle.
    #[wasm_bindgen(js_name = distanceAt)]
    pub fn distance_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.distance_at(args::number(t, "t")?))
    }

    /// The speed, ≥ 0, in the path's units per second.
    #[wasm_bindgen(js_name = speedAt)]
    pub fn speed_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.speed_at(args::number(t, "t")?))
    }

    /// 2D: `[x, y, angle]`; 3D: `[x, y, z, qx, qy, qz, qw]`.
    #[wasm_bindgen(js_name = stateAt)]
    pub fn state_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let mut out = Vec::with_capacity(7);
        self.inner.state_into(args::number(t, "t")?, &mut out);
        Ok(out)
    }

    /// The states at each of `times` (at most 2^21), concatenated.
    #[wasm_bindgen(js_name = sampleStates)]
    pub fn sample_states(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] times: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let times = args::numbers(times, "times", MAX_TIMES)?;
        let mut out = Vec::with_capacity(times.len() * self.inner.state_len());
        for &t in &times {
            self.inner.state_into(t, &mut out);
        }
        Ok(out)
    }

    /// The states at the frame times `k / fps` of one cycle.
    pub fn inbetweens(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] fps: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let fps = args::any_number(fps, "fps")?;
        let times = self.inner.frame_times(fps).map_err(err)?;
        let mut out = Vec::with_capacity(times.len() * self.inner.state_len());
        for t in times {
            self.inner.state_into(t, &mut out);
        }
        Ok(out)
    }

    /// `stateAt(t)` without copying: a `Float64Array` view of wasm memory, valid until the
    /// next call into inbetween: read it at once, or copy it with `slice()`. The views of
    /// every animation share one buffer that nothing else uses and that is never freed: a
    /// view kept longer shows what a later view call wrote, or an outgrown buffer, or is
    /// empty (detached) once wasm memory has grown; writing into it can change what a view
    /// shows, never what inbetween computes.
    #[wasm_bindgen(js_name = stateView)]
    pub fn state_view(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<Float64Array, JsError> {
        let t = args::number(t, "t")?;
        Ok(view::view(self.inner.state_len(), |out| {
            self.states_into(&[t], out)
        }))
    }

    /// `sampleStates(times)` without copying the output, a view of the same buffer as
    /// `stateView`'s and under the same contract: the states of a crowd of objects in one
    /// frame, say; at most 2^16 times.
    #[wasm_bindgen(js_name = statesView)]
    pub fn states_view(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] times: &JsValue,
    ) -> Result<Float64Array, JsError> {
        let times = args::numbers(times, "times", MAX_VIEW_TIMES)?;
        let len = times.len() * self.inner.state_len();
        Ok(view::view(len, |out| self.states_into(&times, out)))
    }

    /// `{ name: value }` of every channel at time `t`: numbers, or arrays for vectors.
    #[wasm_bindgen(js_name = channelsAt, unchecked_return_type = "Record<string, number | Float64Array>")]
    pub fn channels_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<Object, JsError> {
        // As own data properties, whatever the names (`__proto__` too): Object.fromEntries.
        let entries = Array::new();
        for (name, scalar, v) in self.inner.channels_at(args::number(t, "t")?) {
            let value: JsValue = if scalar {
                v[0].into()
            } else {
                Float64Array::from(&v[..]).into()
            };
            entries.push(&Array::of2(&name.into(), &value));
        }
        Object::from_entries(&entries).map_err(|_| JsError::new("channels: could not be listed"))
    }

    /// The path's `u` where the object is at time `t`.
    #[wasm_bindgen(js_name = uAt)]
    pub fn u_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.place(args::number(t, "t")?).u)
    }

    /// CSS `@keyframes name { … }` moving an element along the animation (within 0.5 % of
    /// the path's size), with a comment giving the `animation` declaration.
    #[wasm_bindgen(js_name = toCssKeyframes)]
    pub fn to_css_keyframes(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: &JsValue,
    ) -> Result<String, JsError> {
        let name = args::string(name, "name")?;
        self.inner.to_css_keyframes(&name).map_err(err)
    }

    /// A glTF 2.0 document (JSON, buffer embedded) animating one node along the path; an
    /// error when a coordinate lies beyond float32's range.
    #[wasm_bindgen(js_name = toGltf)]
    pub fn to_gltf(&self) -> Result<String, JsError> {
        self.inner.to_gltf().map_err(err)
    }

    /// The ease as CSS: `cubic-bezier()`/`steps()` where exact, else `linear()` within 0.5 %.
    #[wasm_bindgen(js_name = easeCss)]
    pub fn ease_css(&self) -> String {
        self.inner.ease().to_css()
    }

    /// The ease at normalized time `tau ∈ [0, 1]`.
    #[wasm_bindgen(js_name = easeAt)]
    pub fn ease_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] tau: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.ease().eval(args::number(tau, "tau")?))
    }

    /// The motion's continuity in time at every joint it passes (and every key of its
    /// timing track): `[{ time, joint, key, position, velocity, acceleration, class }]`,
    /// the jumps of position, velocity and acceleration there; `joint`, `key` −1 where
    /// none.
    #[wasm_bindgen(js_name = motionContinuity, unchecked_return_type = "MotionJoint[]")]
    pub fn motion_continuity(&self) -> Array {
        let out = Array::new();
        let index = |i: Option<usize>| i.map_or(-1.0, |i| i as f64);
        for j in self.inner.motion_continuity() {
            let o = Object::new();
            set(&o, "time", j.time);
            set(&o, "joint", index(j.joint));
            set(&o, "key", index(j.key));
            set(&o, "position", j.position);
            set(&o, "velocity", j.velocity);
            set(&o, "acceleration", j.acceleration);
            set(&o, "class", j.class.name());
            out.push(&o);
        }
        out
    }

    /// `{ timing, speed: undefined, ease: undefined, keyTimes: undefined }`: a timing track that makes the speed
    /// continuous at joint `joint`, keeping every joint's time and place; spread it over the
    /// spec (`new Animation({ ...spec, ...a.matchVelocity(2) })`).
    #[wasm_bindgen(js_name = matchVelocity, unchecked_return_type = "{ timing: TrackSpec; speed: undefined; ease: undefined; keyTimes: undefined }")]
    pub fn match_velocity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] joint: &JsValue,
    ) -> Result<Object, JsError> {
        let path = self.inner.path();
        let m = path.segment_count();
        let closed = path.is_closed();
        let inner = if closed {
            format!("an integer in [0, {}] (0: the seam)", m - 1)
        } else {
            format!("an integer in [1, {}]", m.saturating_sub(1))
        };
        let refuse = |rule: String| Err(err(SpecError::new("joint", rule)));
        if m < 2 && !closed {
            return refuse("names an inner joint, and a path of one segment has none".into());
        }
        let joint = match args::count(joint, "joint", 0, m) {
            Ok(j) => j,
            Err(_) => {
                let got = args::any_number(joint, "joint")?;
                return refuse(format!("must be {inner}, got {}", Num(got)));
            }
        };
        let track = match self.inner.match_velocity(joint) {
            Ok(track) => track,
            Err(MatchVelocityError::NotAJoint) => {
                return refuse(format!("must be {inner} (an inner joint), got {joint}"));
            }
            Err(MatchVelocityError::NoLength) => {
                return refuse("the path has no length: there is no speed to match".into());
            }
            Err(MatchVelocityError::SameMoment { joint: j }) => return refuse(same_moment(j)),
        };
        let timing = super::track::track_data(&track, true);
        let o = Object::new();
        set(&o, "timing", timing);
        set(&o, "speed", JsValue::UNDEFINED);
        set(&o, "ease", JsValue::UNDEFINED);
        set(&o, "keyTimes", JsValue::UNDEFINED);
        Ok(o)
    }

    /// One of the animation's tracks as spec data (`new Track(data)` reads it back): `"timing"`
    /// (the timing track, or the one `Animation::joint_timing` makes of the speed and
    /// ease), `"rotation"` (2D angles given as a track, or made one by `toTracks`), or a
    /// channel given as a track.
    #[wasm_bindgen(js_name = trackData, unchecked_return_type = "TrackSpec")]
    pub fn track_data(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: &JsValue,
    ) -> Result<Object, JsError> {
        let name = args::string(name, "name")?;
        let a = &self.inner;
        let found = match name.as_str() {
            "timing" => match a.joint_timing() {
                Ok(t) => return Ok(super::track::track_data(&t, true)),
                Err(MatchVelocityError::SameMoment { joint: j }) => {
                    return Err(err(SpecError::new("timing", same_moment(j))));
                }
                Err(_) => {
                    return Err(err(SpecError::new(
                        "timing",
                        "the path has no length: there is no timing to key",
                    )));
                }
            },
            "rotation" => a.angle_track().map(|t| (t, true)),
            _ => a
                .track_channels()
                .find(|(n, _, _)| *n == name)
                .map(|(_, s, t)| (t, s)),
        };
        match found {
            Some((t, scalar)) => Ok(super::track::track_data(t, scalar)),
            None => Err(err(SpecError::new(
                "name",
                "must be \"timing\", \"rotation\" (2D angles given as a track) or a channel given as a track (toTracks() makes per-point ones tracks)",
            ))),
        }
    }

    /// `{ keyframes, options }` for `element.animate(...)`: the `transform` keyframes of
    /// `toCssKeyframes` (unrounded), and each channel CSS can carry as keyframes of its own
    /// property, all in order of offset; duration in ms, `iterations` ∞ and `direction`
    /// `alternate` as the loop mode says.
    #[wasm_bindgen(js_name = toWebAnimation, unchecked_return_type = "WebAnimation")]
    pub fn to_web_animation(&self) -> Object {
        let mut out = Vec::new();
        for (offset, transform) in self.inner.transform_keyframes(false) {
            let o = Object::new();
            set(&o, "offset", offset);
            set(&o, "transform", transform);
            set(&o, "easing", "linear");
            out.push((offset, o));
        }
        for (property, frames) in self.inner.css_channels() {
            super::track::web_keyframes(&idl_name(property), &frames, &mut out);
        }
        super::track::web_animation(out, self.inner.css_timing())
    }
}

/// Why no timing track keys a motion that passes joint `j` no later than joint `j − 1`.
fn same_moment(j: usize) -> String {
    format!(
        "the motion passes joint {j} no later than joint {} (a steps ease, a stop, or a joint \
         never reached): no timing track can key it",
        j - 1
    )
}

/// An exercise's conditions measured on an animation: `checkTask(task, animation)`, both
/// specs as a scene document holds them (`doc.task`, `doc.animation`). `{ pass, results }`,
/// `results[i]` `{ pass, measured, time?, class? }` for `task.conditions[i]` (see
/// `Condition` in the Rust docs for what each measures); errors name the spec's field.
#[wasm_bindgen(js_name = checkTask, unchecked_return_type = "TaskResult")]
pub fn check_task(
    #[wasm_bindgen(unchecked_param_type = "TaskSpec")] task: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "AnimationSpec")] animation: &JsValue,
) -> Result<Object, JsError> {
    let task = crate::spec::task::task_from_data(args::data(task, "task")?).map_err(err)?;
    // Errors about the spec object itself name `animation` (the reader calls it `spec`).
    let within = |e: SpecError| match e.field.as_str() {
        "spec" => SpecError::new("animation", e.rule),
        _ => e.within("animation"),
    };
    let spec = AnimationSpec::from_data(args::data(animation, "animation")?)
        .map_err(|e| err(within(e)))?;
    let a = Animation::new(&spec).map_err(|e| err(e.within("animation")))?;
    let outcomes = task.check(&a);
    let results = Array::new();
    for o in &outcomes {
        let r = Object::new();
        set(&r, "pass", o.pass);
        set(&r, "measured", o.measured);
        if let Some(t) = o.time {
            set(&r, "time", t);
        }
        if let Some(c) = o.class {
            set(&r, "class", c.name());
        }
        results.push(&r);
    }
    let out = Object::new();
    set(&out, "pass", outcomes.iter().all(|o| o.pass));
    set(&out, "results", results);
    Ok(out)
}
