//! The animation spec, `{ path, duration, keyTimes?, speed?, ease?, timing?, loop?, orient?,
//! rotations?, channels? }`: read from plain data, checked, and built by [`Animation::new`] on
//! the typed constructors.

use super::curve::{catmull_rom, coordinate, CurveSpec};
use super::data::{self, Data, Fields};
use super::error::{finite, SpecError};
use super::track::TrackSpec;
use super::{at_most, MAX_POINTS};
use crate::animation::{
    Animation, LoopMode, Orient, Speed, Timing, MAX_DURATION, MAX_FRAMES, MIN_DURATION, MIN_KEY_GAP,
};
use crate::curve::{Curve, MAX_COORDINATE};
use crate::ease::Ease;
use crate::export::number::Num;
use crate::kinds::Kind;
use crate::rotation::{is_unit, UNIT_TOLERANCE};
use crate::track::{Extrapolation, Track};
use glam::{DQuat, DVec3};

/// A keyed value: a number or a vector of numbers.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// One number.
    Scalar(f64),
    /// Numbers.
    Vector(Vec<f64>),
}

impl Value {
    fn as_slice(&self) -> &[f64] {
        match self {
            Value::Scalar(x) => std::slice::from_ref(x),
            Value::Vector(v) => v,
        }
    }

    /// Per-point values at `field`: numbers, or arrays of numbers; `None` for null.
    fn read_all(field: &str, d: Data) -> Result<Option<Vec<Value>>, SpecError> {
        match d {
            Data::Null => Ok(None),
            Data::Numbers(v) => Ok(Some(v.into_iter().map(Value::Scalar).collect())),
            Data::Rows { width, values } => Ok(Some(
                values
                    .chunks_exact(width)
                    .map(|r| Value::Vector(r.to_vec()))
                    .collect(),
            )),
            Data::Array(items) => {
                let mut out = Vec::with_capacity(items.len());
                for (i, item) in items.into_iter().enumerate() {
                    out.push(match item {
                        Data::Number(x) => Value::Scalar(x),
                        Data::Numbers(v) => Value::Vector(v),
                        d => {
                            let field = format!("{field}[{i}]");
                            return Err(data::invalid(
                                &field,
                                &d,
                                "a number or an array of numbers",
                            ));
                        }
                    });
                }
                Ok(Some(out))
            }
            d => Err(data::invalid(field, &d, "an array, one value per point")),
        }
    }
}

/// A keyed parameter of an animation: one value per point of the path (interpolated with the
/// path's kind at the same segment and local `t` as the position), or a track with keys and
/// times of its own (evaluated at the time within the cycle).
#[derive(Clone, Debug, PartialEq)]
pub enum ChannelSpec {
    /// One value per point.
    PerPoint(Vec<Value>),
    /// A track.
    Track(Box<TrackSpec>),
}

impl ChannelSpec {
    /// A track spec (an object) or per-point values (an array); `None` for null.
    fn read(field: &str, d: Data) -> Result<Option<ChannelSpec>, SpecError> {
        match d {
            Data::Object(_) => Ok(Some(ChannelSpec::Track(Box::new(
                TrackSpec::read(d).map_err(|e| e.within(field))?,
            )))),
            d => Ok(Value::read_all(field, d)?.map(ChannelSpec::PerPoint)),
        }
    }
}

/// An animation: `{ path, duration, keyTimes?, speed?, ease?, timing?, loop?, orient?,
/// rotations?, channels? }`.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationSpec {
    /// The path.
    pub path: CurveSpec,
    /// One cycle, in seconds.
    pub duration: f64,
    /// The time of each joint (default: equal steps).
    pub key_times: Option<Vec<f64>>,
    /// `keyed` (default) or `constant`.
    pub speed: Speed,
    /// The ease (default linear).
    pub ease: Option<Ease>,
    /// `loop` in specs.
    pub looping: LoopMode,
    /// `fixed` (default) or `path`.
    pub orient: Orient,
    /// One rotation per point: an angle (2D) or a unit quaternion (3D); or a track of them.
    pub rotations: Option<ChannelSpec>,
    /// Named channels, in the order given.
    pub channels: Option<Vec<(String, ChannelSpec)>>,
    /// The distance travelled as a fraction of the path's length against the time within
    /// the cycle (instead of `speed`, `ease` and `keyTimes`).
    pub timing: Option<TrackSpec>,
}

impl AnimationSpec {
    /// The fields an animation spec may have (see [`CurveSpec::FIELDS`]).
    pub const FIELDS: &'static [&'static str] = &[
        "path",
        "duration",
        "keyTimes",
        "speed",
        "ease",
        "loop",
        "orient",
        "rotations",
        "channels",
        "timing",
    ];

    /// Read a spec, naming the bad field (`path.points[1]`, `keyTimes`), or `spec` for the
    /// object itself.
    pub fn from_data(d: Data) -> Result<Self, SpecError> {
        Self::read(d).map_err(|e| e.or_whole("spec"))
    }

    fn read(d: Data) -> Result<Self, SpecError> {
        let what = "an animation spec object { path, duration, … }";
        let mut f = Fields::new(d, Self::FIELDS, what)?;
        // Every list is counted before any is read (reading copies them, rotations and
        // channels one value at a time). A closed path of MAX_POINTS points has one key time
        // more.
        let key_times = f.take("keyTimes");
        at_most("keyTimes", &key_times, MAX_POINTS + 1, "times")?;
        let rotations = f.take("rotations");
        at_most("rotations", &rotations, MAX_POINTS, "rotations")?;
        let channels = f.take("channels");
        if let Data::Object(fields) = &channels {
            for (name, values) in fields {
                at_most(&format!("channels.{name}"), values, MAX_POINTS, "values")?;
            }
        }
        let path = CurveSpec::read(f.require("path")?).map_err(|e| e.within("path"))?;
        let duration = data::number("duration", f.require("duration")?)?.unwrap_or(f64::NAN);
        let speeds = [("keyed", Speed::Keyed), ("constant", Speed::Constant)];
        let loops = [
            ("once", LoopMode::Once),
            ("repeat", LoopMode::Repeat),
            ("pingpong", LoopMode::Pingpong),
        ];
        let orients = [("fixed", Orient::Fixed), ("path", Orient::Path)];
        let ease = match f.take("ease") {
            Data::Null => None,
            d => Some(Ease::from_data(d)?),
        };
        let speed = f.take("speed");
        let timing = match f.take("timing") {
            Data::Null => None,
            _ if ease.is_some() || speed != Data::Null || key_times != Data::Null => {
                let rule = "replaces speed, ease and keyTimes: give timing, or those";
                return Err(SpecError::new("timing", rule));
            }
            d => Some(TrackSpec::read(d).map_err(|e| e.within("timing"))?),
        };
        let channels = match channels {
            Data::Null => None,
            Data::Object(fields) => {
                let mut out = Vec::with_capacity(fields.len());
                for (name, values) in fields {
                    let field = format!("channels.{name}");
                    if out.iter().any(|(n, _)| *n == name) {
                        // JSON may repeat a name; JS cannot, but two names that differ only
                        // in lone surrogates read the same (each one as U+FFFD).
                        return Err(SpecError::new(field, "a channel of this name is given twice"));
                    }
                    let values = ChannelSpec::read(&field, values)?;
                    out.push((name, values.unwrap_or(ChannelSpec::PerPoint(Vec::new()))));
                }
                Some(out)
            }
            d => return Err(data::invalid("channels", &d, "an object { name: values }")),
        };
        Ok(AnimationSpec {
            path,
            duration,
            key_times: data::numbers("keyTimes", key_times)?,
            speed: data::choice("speed", speed, &speeds)?.unwrap_or_default(),
            ease,
            looping: data::choice("loop", f.take("loop"), &loops)?.unwrap_or_default(),
            orient: data::choice("orient", f.take("orient"), &orients)?.unwrap_or_default(),
            rotations: ChannelSpec::read("rotations", rotations)?,
            channels,
            timing,
        })
    }
}

fn increasing(field: &str, v: &[f64], first: f64, last: f64) -> Result<(), SpecError> {
    // Named only on failure: a name for each of a million times is slow to build.
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        finite(&format!("{field}[{i}]"), v[i])?;
    }
    if v[0] != first {
        return Err(SpecError::new(
            format!("{field}[0]"),
            format!("must be 0, got {}", Num(v[0])),
        ));
    }
    let n = v.len();
    if v[n - 1] != last {
        let rule = format!("must equal duration ({}), got {}", Num(last), Num(v[n - 1]));
        return Err(SpecError::new(format!("{field}[{}]", n - 1), rule));
    }
    for i in 1..n {
        if v[i] <= v[i - 1] {
            let rule = format!(
                "must be strictly increasing, got {} after {}",
                Num(v[i]),
                Num(v[i - 1])
            );
            return Err(SpecError::new(format!("{field}[{i}]"), rule));
        }
        if v[i] - v[i - 1] < MIN_KEY_GAP * last {
            let rule = format!(
                "must be at least {} of the duration after the one before",
                Num(MIN_KEY_GAP)
            );
            return Err(SpecError::new(format!("{field}[{i}]"), rule));
        }
    }
    Ok(())
}

impl Animation {
    /// Build the animation a spec describes, or say which field breaks which rule.
    pub fn new(spec: &AnimationSpec) -> Result<Animation, SpecError> {
        let path = Curve::new(&spec.path).map_err(|e| e.within("path"))?;
        let duration = finite("duration", spec.duration)?;
        if duration <= 0.0 {
            return Err(SpecError::new(
                "duration",
                format!("must be > 0, got {}", Num(duration)),
            ));
        }
        if !(MIN_DURATION..=MAX_DURATION).contains(&duration) {
            let rule = format!(
                "must be in [{}, {}] seconds, got {}",
                Num(MIN_DURATION),
                Num(MAX_DURATION),
                Num(duration)
            );
            return Err(SpecError::new("duration", rule));
        }
        let m = path.segment_count();
        if let Some(kt) = &spec.key_times {
            if kt.len() != m + 1 {
                let rule = format!(
                    "must have one time per key{} ({}), got {}",
                    if path.is_closed() {
                        " and one for the return to the first"
                    } else {
                        ""
                    },
                    m + 1,
                    kt.len()
                );
                return Err(SpecError::new("keyTimes", rule));
            }
            increasing("keyTimes", kt, 0.0, duration)?;
        }
        let timing = Timing {
            duration,
            key_times: spec.key_times.clone(),
            speed: spec.speed,
            ease: spec.ease.unwrap_or(Ease::Linear),
            looping: spec.looping,
        };
        // Each part is checked, then added; the orientation last, as its frames are the
        // work.
        let mut anim = Animation::from_path(path, timing);
        if let Some(t) = &spec.timing {
            anim = anim.with_timing(timing_track(t)?);
        }
        anim = match &spec.rotations {
            None => anim,
            Some(ChannelSpec::Track(t)) => rotation_track(anim, t)?,
            Some(ChannelSpec::PerPoint(keys)) => match rotations(spec, keys, anim.path())? {
                Rotations::Angles(a) => anim.with_angles(&a),
                Rotations::Quats(q) => anim.with_quaternions(&q),
            },
        };
        for (name, values) in spec.channels.iter().flatten() {
            anim = match values {
                ChannelSpec::PerPoint(v) => {
                    let (pts, dim, scalar) = channel(spec, name, v)?;
                    anim.with_channel(name, &pts, dim, scalar)
                }
                ChannelSpec::Track(t) => anim.with_track_channel(name, t.track.clone(), t.scalar),
            };
        }
        Ok(anim.with_orient(spec.orient))
    }
}

impl Animation {
    /// The frame times `k / fps` of one cycle ([`Animation::try_frame_times`]), or an error
    /// naming `fps` when it is not a finite number > 0 or gives more than [`MAX_FRAMES`].
    pub fn frame_times(&self, fps: f64) -> Result<Vec<f64>, SpecError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(SpecError::new(
                "fps",
                format!("must be a finite number > 0, got {}", Num(fps)),
            ));
        }
        self.try_frame_times(fps).ok_or_else(|| {
            let rule = format!("too high for this duration: more than {MAX_FRAMES} frames");
            SpecError::new("fps", rule)
        })
    }
}

/// Key rotations, checked.
enum Rotations {
    Angles(Vec<f64>),
    Quats(Vec<DQuat>),
}

/// A timing track: numbers, and no handle with a value offset whose length in time is none,
/// or rounds to none at its key's time, or gives a slope beyond f64 (a vertical tangent:
/// infinite speed).
fn timing_track(t: &TrackSpec) -> Result<Track, SpecError> {
    if !t.scalar {
        let rule = "must be numbers: fractions of the path's length";
        return Err(SpecError::new("timing.keys[0].value", rule));
    }
    for (i, k) in t.track.resolved_keys().iter().enumerate() {
        for (name, h) in [("in", k.in_handle), ("out", k.out_handle)] {
            let none = k.time + h.dt == k.time || !(h.dv[0] / h.dt).is_finite();
            if none && h.dv[0] != 0.0 {
                let rule = "a handle of no length in time would make the speed infinite";
                return Err(SpecError::new(format!("timing.keys[{i}].{name}"), rule));
            }
        }
    }
    Ok(t.track.clone())
}

/// `q` when it is a unit quaternion (within [`UNIT_TOLERANCE`]), else the error at the
/// field `field()` names (named only on failure).
fn unit(q: DQuat, field: impl Fn() -> String) -> Result<DQuat, SpecError> {
    if is_unit(q) {
        return Ok(q);
    }
    let rule = format!(
        "must be a unit quaternion (|q| = 1 ± {}), got |q| = {}",
        Num(UNIT_TOLERANCE),
        Num(q.length())
    );
    Err(SpecError::new(field(), rule))
}

/// A rotation track: angles (2D) or unit quaternions `[x, y, z, w]` (3D), checked.
fn rotation_track(anim: Animation, t: &TrackSpec) -> Result<Animation, SpecError> {
    let track = &t.track;
    if anim.path().dim() == 2 {
        if !t.scalar {
            let rule = "a 2D rotation is an angle in radians";
            return Err(SpecError::new("rotations.keys[0].value", rule));
        }
        return Ok(anim.with_angle_track(track.clone()));
    }
    if t.scalar || track.dim() != 4 {
        let rule = "a 3D rotation is a unit quaternion [x, y, z, w]";
        return Err(SpecError::new("rotations.keys[0].value", rule));
    }
    for (name, e) in [("before", track.before()), ("after", track.after())] {
        if matches!(e, Extrapolation::Linear | Extrapolation::CycleOffset) {
            let rule = "a rotation track extrapolates by constant, cycle or mirror";
            return Err(SpecError::new(format!("rotations.{name}"), rule));
        }
    }
    for (i, k) in track.keys().iter().enumerate() {
        unit(DQuat::from_array(k.value), || format!("rotations.keys[{i}].value"))?;
    }
    Ok(anim.with_quaternion_track(track))
}

/// A hermite path gives its rotations and channels Catmull-Rom curves, whose options are
/// checked then, naming `field`.
fn keyed_options(spec: &AnimationSpec, field: &str) -> Result<(), SpecError> {
    if spec.path.kind == Kind::Hermite {
        catmull_rom(&spec.path).map_err(|e| e.within(field))?;
    }
    Ok(())
}

fn rotations(spec: &AnimationSpec, keys: &[Value], path: &Curve) -> Result<Rotations, SpecError> {
    let n = spec.path.point_count();
    if keys.len() != n {
        let rule = format!("must have one rotation per point ({n}), got {}", keys.len());
        return Err(SpecError::new("rotations", rule));
    }
    if path.dim() == 2 {
        let mut angles = Vec::with_capacity(n);
        for (i, k) in keys.iter().enumerate() {
            match k {
                Value::Scalar(a) if a.is_finite() && a.abs() <= MAX_COORDINATE => angles.push(*a),
                Value::Scalar(a) => {
                    coordinate(&format!("rotations[{i}]"), *a)?;
                }
                Value::Vector(_) => {
                    let rule = "a 2D rotation is an angle in radians";
                    return Err(SpecError::new(format!("rotations[{i}]"), rule));
                }
            }
        }
        keyed_options(spec, "rotations")?;
        return Ok(Rotations::Angles(angles));
    }
    if !spec.path.kind.is_interpolating() {
        let rule =
            "3D rotations need a path through its keys (linear, hermite, catmull-rom, natural)";
        return Err(SpecError::new("rotations", rule));
    }
    let mut quats = Vec::with_capacity(n);
    for (i, k) in keys.iter().enumerate() {
        // Named only on failure.
        let field = || format!("rotations[{i}]");
        let v = match k {
            Value::Vector(v) if v.len() == 4 => v,
            _ => {
                return Err(SpecError::new(
                    field(),
                    "a 3D rotation is a unit quaternion [x, y, z, w]",
                ))
            }
        };
        if let Some(j) = v.iter().position(|x| !x.is_finite()) {
            finite(&format!("{}[{j}]", field()), v[j])?;
        }
        quats.push(unit(DQuat::from_xyzw(v[0], v[1], v[2], v[3]), field)?.normalize());
    }
    Ok(Rotations::Quats(quats))
}

/// A channel's values, checked: the points, their dimension, and whether they are scalars.
fn channel(
    spec: &AnimationSpec,
    name: &str,
    values: &[Value],
) -> Result<(Vec<DVec3>, usize, bool), SpecError> {
    let field = format!("channels.{name}");
    let n = spec.path.point_count();
    if values.len() != n {
        let rule = format!("must have one value per point ({n}), got {}", values.len());
        return Err(SpecError::new(field, rule));
    }
    let dim = values[0].as_slice().len();
    if !(1..=3).contains(&dim) {
        return Err(SpecError::new(
            format!("{field}[0]"),
            format!("must have 1 to 3 components, got {dim}"),
        ));
    }
    let scalar = matches!(values[0], Value::Scalar(_));
    let mut pts = Vec::with_capacity(n);
    for (i, v) in values.iter().enumerate() {
        let s = v.as_slice();
        if s.len() != dim || matches!(v, Value::Scalar(_)) != scalar {
            return Err(SpecError::new(
                format!("{field}[{i}]"),
                format!("must be like {field}[0]"),
            ));
        }
        let mut p = [0.0; 3];
        for (j, &x) in s.iter().enumerate() {
            // Named only on failure.
            p[j] = if x.is_finite() && x.abs() <= MAX_COORDINATE {
                x
            } else {
                coordinate(&format!("{field}[{i}]"), x)?
            };
        }
        pts.push(DVec3::from_array(p));
    }
    keyed_options(spec, &field)?;
    Ok((pts, dim, scalar))
}
