//! The keyframed animation: a path, its timing, its rotations and other keyed channels.
//!
//! Time `t` is in seconds, f64 throughout. One cycle lasts `duration`; `loop` decides what
//! happens outside `[0, duration]`. Within a cycle, the normalized time `τ = t / duration`
//! goes through the ease, `e = ease(τ)`, and then `speed` maps `e` onto the path:
//!
//! * `"keyed"`: the object passes joint `i` at `keyTimes[i]`; segment `i` is traversed by its
//!   own `t` during `[keyTimes[i], keyTimes[i+1]]`, at time `e · duration`;
//! * `"constant"`: the object is at arc length `e · length` (constant speed for the linear ease).
//!
//! An ease that overshoots (`e` outside `[0, 1]`) holds the object at the ends of an open
//! path and carries it on around a closed one. Rotations and channels are evaluated at the
//! same segment and local `t` as the position, so they share the path's kind and timing.

use crate::curve::{coordinate, Curve, MAX_COORDINATE};
use crate::data::{self, Data, Fields};
use crate::ease::Ease;
use crate::error::{finite, SpecError};
use crate::number::Num;
use crate::rotation::{rotation_minimizing_frames, unwrap_angles, wrap_angle, QuatSpline};
use crate::spec::{at_most, CurveSpec, Kind, MAX_POINTS};
use crate::track::{Extrapolation, Interpolation, Key, Track};
use crate::track_spec::TrackSpec;
use glam::{DQuat, DVec3};

/// How the object's progress maps onto the path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Speed {
    #[default]
    Keyed,
    Constant,
}

/// What happens after one cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LoopMode {
    /// Hold the last state.
    #[default]
    Once,
    /// Start again: `t` and `t + k · duration` are the same state.
    Repeat,
    /// Forward, then backward.
    Pingpong,
}

/// How the object is turned.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Orient {
    /// Only the key rotations.
    #[default]
    Fixed,
    /// Along the path's tangent (2D: its angle; 3D: a rotation-minimizing frame with +x on
    /// the tangent), with the key rotations on top.
    Path,
}

/// A keyed value: a number or a vector of numbers.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Scalar(f64),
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
    Track(TrackSpec),
}

impl ChannelSpec {
    /// A track spec (an object) or per-point values (an array); `None` for null.
    fn read(field: &str, d: Data) -> Result<Option<ChannelSpec>, SpecError> {
        match d {
            Data::Object(_) => Ok(Some(ChannelSpec::Track(
                TrackSpec::read(d).map_err(|e| e.within(field))?,
            ))),
            d => Ok(Value::read_all(field, d)?.map(ChannelSpec::PerPoint)),
        }
    }
}

/// An animation: `{ path, duration, keyTimes?, speed?, ease?, timing?, loop?, orient?,
/// rotations?, channels? }`.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationSpec {
    pub path: CurveSpec,
    pub duration: f64,
    pub key_times: Option<Vec<f64>>,
    pub speed: Speed,
    pub ease: Option<Ease>,
    /// `loop` in specs.
    pub looping: LoopMode,
    pub orient: Orient,
    pub rotations: Option<ChannelSpec>,
    /// Named channels, in the order given.
    pub channels: Option<Vec<(String, ChannelSpec)>>,
    /// The distance travelled as a fraction of the path's length against the time within
    /// the cycle (instead of `speed` and `ease`).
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

/// The shortest and longest durations accepted, in seconds: beyond them speeds and key
/// times lose their meaning in f64.
pub const MIN_DURATION: f64 = 1e-6;
pub const MAX_DURATION: f64 = 1e9;

/// The smallest gap between key times, as a fraction of the duration.
pub const MIN_KEY_GAP: f64 = 1e-9;

/// How far CSS keyframes may stray from the animation, relative to the path's size.
pub const CSS_POSITION_TOLERANCE: f64 = 0.005;

/// The steps of `τ` on which [`Animation::joint_times`] looks for each joint's first
/// arrival before bisecting.
pub const JOINT_GRID: usize = 1024;

/// How closely [`Animation::joint_times`] brackets each time, as a fraction of the cycle:
/// 2⁻⁴⁴ ≈ 5.7e-14 (the grid's 2⁻¹⁰, halved 34 times).
pub const JOINT_TIME_ACCURACY: f64 = 1.0 / (1u64 << 44) as f64;

/// The most frames `inbetweens` returns.
pub const MAX_FRAMES: usize = 1 << 20;

/// The largest quaternion norm error accepted for a "unit" quaternion key.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// Frames of the rotation-minimizing table per segment (3D, `orient: "path"`).
const FRAMES_PER_SEGMENT: usize = 32;
/// The most rotation-minimizing frames a path-oriented 3D animation keeps: about 100 bytes
/// each while they are built (point, tangent, frame), so 200 MiB at most; without a cap a
/// path of 700,000 points ran wasm32 out of memory.
const MAX_FRAME_SAMPLES: usize = 1 << 21;

/// Key rotations, interpolated per segment.
#[derive(Clone, Debug)]
enum Rotations {
    None,
    /// 2D: unwrapped angles as a 1D curve, plus the winding carried per unit of `u` on a
    /// closed path (so that the curve itself stays periodic).
    Angles {
        curve: Curve,
        winding: f64,
    },
    Quats(QuatSpline),
    /// 2D: a track of angles, as given (no shorter-arc unwrapping).
    AngleTrack(Track),
    /// 3D: keyed quaternions at times of their own.
    QuatTrack(QuatTrack),
}

/// Quaternion keys at times of their own: `index` is a track through `(tᵢ, i)` with the
/// keys' interpolations (a Bézier key's stretch linear in it), so its value `i + f` names the
/// stretch and how far into it; the stretch is then slerp (linear keys) or squad (Bézier
/// keys, and eases) at `f`, held for hold keys.
#[derive(Clone, Debug)]
struct QuatTrack {
    index: Track,
    slerp: QuatSpline,
    squad: QuatSpline,
    smooth: Vec<bool>,
}

impl QuatTrack {
    fn eval(&self, t: f64) -> DQuat {
        let n = self.smooth.len() + 1;
        let v = self.index.value_at(t)[0];
        if n == 1 || v <= 0.0 {
            return self.slerp.eval(0, 0.0);
        }
        let i = (v.floor() as usize).min(n - 2);
        let f = (v - i as f64).max(0.0).min(1.0);
        if self.smooth[i] {
            self.squad.eval(i, f)
        } else {
            self.slerp.eval(i, f)
        }
    }
}

/// What a channel's values are interpolated by.
#[derive(Clone, Debug)]
enum ChannelValues {
    /// A curve of the path's kind through one value per point.
    Path(Curve),
    /// A track of its own.
    Track(Track),
}

/// One keyed channel.
#[derive(Clone, Debug)]
struct Channel {
    name: String,
    scalar: bool,
    values: ChannelValues,
}

/// Where the object is at a moment: the segment, its local `t`, and how fast `t` runs.
#[derive(Clone, Copy, Debug)]
pub struct Place {
    pub segment: usize,
    pub t: f64,
    /// `u` on the path.
    pub u: f64,
    /// The speed `|dQ/dtime|` along the path.
    pub speed: f64,
    /// Arc length travelled in this cycle.
    pub travelled: f64,
    /// +1 forwards, −1 backwards (the second half of pingpong, or a timing track that
    /// goes back).
    pub direction: f64,
    /// The time within the cycle, `τ · duration`: where tracks are evaluated.
    pub time: f64,
}

/// A validated, ready-to-query animation.
#[derive(Clone, Debug)]
pub struct Animation {
    path: Curve,
    duration: f64,
    key_times: Vec<f64>,
    speed: Speed,
    ease: Ease,
    looping: LoopMode,
    orient: Orient,
    rotations: Rotations,
    channels: Vec<Channel>,
    frames: Vec<DQuat>,
    timing: Option<Track>,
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
        let key_times = match &spec.key_times {
            None => (0..=m).map(|i| duration * i as f64 / m as f64).collect(),
            Some(kt) => {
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
                kt.clone()
            }
        };
        let rotations = match &spec.rotations {
            Some(ChannelSpec::Track(t)) => Self::rotation_track(t, path.dim())?,
            Some(ChannelSpec::PerPoint(keys)) => Self::rotations(spec, keys, &path)?,
            None => Rotations::None,
        };
        let mut channels = Vec::new();
        for (name, values) in spec.channels.iter().flatten() {
            channels.push(match values {
                ChannelSpec::PerPoint(v) => Self::channel(spec, name, v)?,
                ChannelSpec::Track(t) => Channel {
                    name: name.clone(),
                    scalar: t.scalar,
                    values: ChannelValues::Track(t.track.clone()),
                },
            });
        }
        let timing = match &spec.timing {
            Some(t) => Some(Self::timing_track(t)?),
            None => None,
        };
        let mut anim = Animation {
            path,
            duration,
            key_times,
            speed: spec.speed,
            ease: spec.ease.unwrap_or(Ease::Linear).with_duration(duration),
            looping: spec.looping,
            orient: spec.orient,
            rotations,
            channels,
            frames: Vec::new(),
            timing,
        };
        if anim.orient == Orient::Path && anim.path.dim() == 3 {
            anim.frames = anim.frame_table();
        }
        Ok(anim)
    }

    /// A curve of the path's kind and options through per-point values (hermite, which has
    /// no tangents for them, gives them Catmull-Rom's).
    fn keyed_curve(
        spec: &AnimationSpec,
        values: &[DVec3],
        dim: usize,
        field: &str,
    ) -> Result<Curve, SpecError> {
        let mut s = spec.path.clone();
        if s.kind == Kind::Hermite {
            s.kind = Kind::CatmullRom;
        }
        Curve::from_vectors(&s, values, None, dim).map_err(|e| e.within(field))
    }

    /// A timing track: numbers, and no handle of zero length in time with a value offset
    /// (a vertical tangent: infinite speed).
    fn timing_track(t: &TrackSpec) -> Result<Track, SpecError> {
        if !t.scalar {
            let rule = "must be numbers: fractions of the path's length";
            return Err(SpecError::new("timing.keys[0].value", rule));
        }
        for (i, k) in t.track.resolved_keys().iter().enumerate() {
            for (name, h) in [("in", k.in_handle), ("out", k.out_handle)] {
                if h.dt == 0.0 && h.dv[0] != 0.0 {
                    let rule = "a handle of no length in time would make the speed infinite";
                    return Err(SpecError::new(format!("timing.keys[{i}].{name}"), rule));
                }
            }
        }
        Ok(t.track.clone())
    }

    /// A rotation track: angles (2D) or unit quaternions `[x, y, z, w]` (3D).
    fn rotation_track(t: &TrackSpec, dim: usize) -> Result<Rotations, SpecError> {
        let track = &t.track;
        if dim == 2 {
            if !t.scalar {
                let rule = "a 2D rotation is an angle in radians";
                return Err(SpecError::new("rotations.keys[0].value", rule));
            }
            return Ok(Rotations::AngleTrack(track.clone()));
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
        let keys = track.keys();
        let mut quats = Vec::with_capacity(keys.len());
        for (i, k) in keys.iter().enumerate() {
            let q = DQuat::from_array(k.value);
            if (q.length() - 1.0).abs() > UNIT_TOLERANCE {
                let rule = format!(
                    "must be a unit quaternion (|q| = 1 ± {}), got |q| = {}",
                    Num(UNIT_TOLERANCE),
                    Num(q.length())
                );
                return Err(SpecError::new(format!("rotations.keys[{i}].value"), rule));
            }
            quats.push(q.normalize());
        }
        let index_keys = keys
            .iter()
            .enumerate()
            .map(|(i, k)| {
                let interpolation = match k.interpolation {
                    Interpolation::Bezier => Interpolation::Linear,
                    other => other,
                };
                Key::scalar(k.time, i as f64).with_interpolation(interpolation)
            })
            .collect();
        let index = Track::new(1, index_keys, track.before(), track.after());
        let smooth = keys[..keys.len() - 1]
            .iter()
            .map(|k| {
                matches!(
                    k.interpolation,
                    Interpolation::Bezier | Interpolation::Ease(_)
                )
            })
            .collect();
        Ok(Rotations::QuatTrack(QuatTrack {
            index,
            slerp: QuatSpline::new(&quats, false, false),
            squad: QuatSpline::new(&quats, false, true),
            smooth,
        }))
    }

    fn rotations(
        spec: &AnimationSpec,
        keys: &[Value],
        path: &Curve,
    ) -> Result<Rotations, SpecError> {
        let n = spec.path.point_count();
        if keys.len() != n {
            let rule = format!("must have one rotation per point ({n}), got {}", keys.len());
            return Err(SpecError::new("rotations", rule));
        }
        if path.dim() == 2 {
            let mut angles = Vec::with_capacity(n);
            for (i, k) in keys.iter().enumerate() {
                match k {
                    Value::Scalar(a) if a.is_finite() && a.abs() <= MAX_COORDINATE => {
                        angles.push(*a)
                    }
                    Value::Scalar(a) => {
                        coordinate(&format!("rotations[{i}]"), *a)?;
                    }
                    Value::Vector(_) => {
                        let rule = "a 2D rotation is an angle in radians";
                        return Err(SpecError::new(format!("rotations[{i}]"), rule));
                    }
                }
            }
            let mut un = unwrap_angles(&angles);
            let closed = path.is_closed();
            // A closed path carries its winding (a whole number of turns) separately, as
            // `winding · u`, so that the angle curve itself is periodic.
            let winding = if closed {
                let last = un[n - 1];
                last + wrap_angle(un[0] - last) - un[0]
            } else {
                0.0
            };
            for (i, a) in un.iter_mut().enumerate() {
                *a -= winding * i as f64 / n as f64;
            }
            let pts: Vec<DVec3> = un.iter().map(|a| DVec3::new(*a, 0.0, 0.0)).collect();
            let curve = Self::keyed_curve(spec, &pts, 1, "rotations")?;
            return Ok(Rotations::Angles { curve, winding });
        }
        if !spec.path.kind.is_interpolating() {
            let rule =
                "3D rotations need a path through its keys (linear, hermite, catmull-rom, natural)";
            return Err(SpecError::new("rotations", rule));
        }
        let smooth = spec.path.kind != Kind::Linear;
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
            let q = DQuat::from_xyzw(v[0], v[1], v[2], v[3]);
            if (q.length() - 1.0).abs() > UNIT_TOLERANCE {
                let rule = format!(
                    "must be a unit quaternion (|q| = 1 ± {}), got |q| = {}",
                    Num(UNIT_TOLERANCE),
                    Num(q.length())
                );
                return Err(SpecError::new(field(), rule));
            }
            quats.push(q.normalize());
        }
        Ok(Rotations::Quats(QuatSpline::new(
            &quats,
            path.is_closed(),
            smooth,
        )))
    }

    fn channel(spec: &AnimationSpec, name: &str, values: &[Value]) -> Result<Channel, SpecError> {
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
        let curve = Self::keyed_curve(spec, &pts, dim, &field)?;
        Ok(Channel {
            name: name.to_string(),
            scalar,
            values: ChannelValues::Path(curve),
        })
    }

    /// Rotation-minimizing frames at `FRAMES_PER_SEGMENT` steps of `u` per segment, at most
    /// [`MAX_FRAME_SAMPLES`] in all (a long path gets fewer per segment, not more memory).
    fn frame_table(&self) -> Vec<DQuat> {
        let n = (self.path.segment_count() * FRAMES_PER_SEGMENT).min(MAX_FRAME_SAMPLES) + 1;
        let us: Vec<f64> = (0..n).map(|k| k as f64 / (n - 1) as f64).collect();
        let pts: Vec<DVec3> = us.iter().map(|&u| self.path.point_at(u)).collect();
        let tans: Vec<DVec3> = us.iter().map(|&u| self.tangent(u)).collect();
        rotation_minimizing_frames(&pts, &tans, self.path.is_closed())
    }

    /// The path's tangent direction at `u`, falling back to the neighbourhood where it vanishes.
    fn tangent(&self, u: f64) -> DVec3 {
        let d = self.path.derivative_at(u, 1);
        if d.length_squared() > 0.0 {
            return d;
        }
        let h = 1e-6;
        let u2 = if u + h <= 1.0 || self.path.is_closed() {
            u + h
        } else {
            u - h
        };
        let chord = self.path.point_at(u2) - self.path.point_at(u);
        if u2 < u {
            -chord
        } else {
            chord
        }
    }

    pub fn path(&self) -> &Curve {
        &self.path
    }

    pub fn duration(&self) -> f64 {
        self.duration
    }

    pub fn key_times(&self) -> &[f64] {
        &self.key_times
    }

    pub fn ease(&self) -> Ease {
        self.ease
    }

    /// What happens after a cycle.
    pub fn looping(&self) -> LoopMode {
        self.looping
    }

    /// The timing track, if the spec gave one (in place of speed and ease).
    pub fn timing(&self) -> Option<&Track> {
        self.timing.as_ref()
    }

    /// The times within one cycle, `0 ≤ t ≤ duration`, at which the object first reaches
    /// each joint `j = 0 … m` of the path (`u = j/m`), after the speed mode and the ease.
    ///
    /// Joint `j` lies at the progress `e_j` the timing gives it: `keyTimes[j] / duration`
    /// (keyed), or the arc length to it over the whole length (constant). Its time is the
    /// first `τ` at which `ease(τ) ≥ e_j`: for an ease that overshoots (back, elastic) the
    /// first arrival, for `steps` the jump that takes the object there or beyond; on a closed
    /// path also the first `τ` at which `ease(τ) ≤ e_j − 1`, where an ease that undershoots
    /// carries the object backwards over the seam to the joint. Joint 0 is at time 0.
    ///
    /// The ease is inverted by bracketing, so any ease works, monotone or not: its values at
    /// [`JOINT_GRID`] equal steps of `τ` find the first step in which it reaches the joint's
    /// progress, and bisection narrows that step to [`JOINT_TIME_ACCURACY`] of the cycle.
    /// The time returned is the end of the final bracket at which the joint is reached, so
    /// the object is at or just past it then and short of it the tolerance before. An
    /// excursion past the joint and back within one grid step (narrower than any ease's own
    /// features: elastic's half-period is 0.15, bounce's last arc 0.09) could be missed.
    /// A path of length 0 at constant speed never moves: all its joint times are 0.
    pub fn joint_times(&self) -> Vec<f64> {
        let m = self.path.segment_count();
        let len = self.path.length();
        let progress = |j: usize| match self.speed {
            Speed::Keyed if self.timing.is_none() => self.key_times[j] / self.duration,
            _ if len > 0.0 => {
                let table = self.path.arc_table();
                let s = if j == m {
                    len
                } else {
                    table.distance_at(self.path.segments(), j, 0.0)
                };
                s / len
            }
            _ => 0.0,
        };
        // The ease on the grid, with its running maximum and minimum: the first step at which
        // the ease reaches a level is a binary search in them.
        let n = JOINT_GRID;
        let grid: Vec<f64> = (0..=n)
            .map(|k| self.progress_at(k as f64 / n as f64))
            .collect();
        let mut high = grid.clone();
        let mut low = grid.clone();
        for k in 1..=n {
            high[k] = high[k].max(high[k - 1]);
            low[k] = low[k].min(low[k - 1]);
        }
        let closed = self.path.is_closed();
        let mut out = Vec::with_capacity(m + 1);
        out.push(0.0);
        for j in 1..=m {
            let e = progress(j);
            let back = closed && j < m;
            if e <= 0.0 && !(closed && j == m) {
                out.push(0.0);
                continue;
            }
            let reached = |v: f64| v >= e || (back && v <= e - 1.0);
            // The first grid point at which the level is reached (there is one: ease(1) = 1).
            let up = high.partition_point(|&v| v < e);
            let down = if back {
                low.partition_point(|&v| v > e - 1.0)
            } else {
                n + 1
            };
            let k = up.min(down).min(n);
            if k == 0 {
                out.push(0.0);
                continue;
            }
            // Bisection over [τ_{k−1}, τ_k]: reached at hi, not at lo.
            let (mut lo, mut hi) = ((k - 1) as f64 / n as f64, k as f64 / n as f64);
            while hi - lo > JOINT_TIME_ACCURACY {
                let mid = 0.5 * (lo + hi);
                if reached(self.progress_at(mid)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            out.push(hi * self.duration);
        }
        out
    }

    /// The progress at normalized time `τ` in the cycle: the ease's value, or the timing
    /// track's at `τ · duration`.
    fn progress_at(&self, tau: f64) -> f64 {
        match &self.timing {
            Some(t) => t.value_at(tau * self.duration)[0],
            None => self.ease.eval(tau),
        }
    }

    /// Whether segment `i` is traversed by its own `t` over `[keyTimes[i], keyTimes[i+1]]`.
    pub fn is_keyed(&self) -> bool {
        self.speed == Speed::Keyed && self.timing.is_none()
    }

    /// The normalized time within the cycle, the direction, and whether the object moves
    /// (false when `loop: "once"` holds it before the start or after the end).
    fn cycle(&self, t: f64) -> (f64, f64, bool) {
        let d = self.duration;
        match self.looping {
            LoopMode::Once => {
                if t < 0.0 {
                    (0.0, 1.0, false)
                } else if t > d {
                    (1.0, 1.0, false)
                } else {
                    (t / d, 1.0, true)
                }
            }
            LoopMode::Repeat => (t.rem_euclid(d) / d, 1.0, true),
            LoopMode::Pingpong => {
                let r = t.rem_euclid(2.0 * d);
                if r < d {
                    (r / d, 1.0, true)
                } else {
                    (1.0 - (r - d) / d, -1.0, true)
                }
            }
        }
    }

    /// Where the object is at time `t`.
    pub fn place(&self, t: f64) -> Place {
        let (tau, direction, moving) = self.cycle(t);
        let time = tau * self.duration;
        // A timing track that goes back turns the object around.
        let mut reverse = false;
        // The progress e (a fraction of the path: keyed, or of its length) and its rate.
        let (e, rate) = match &self.timing {
            Some(tr) => {
                let rate = tr.deriv(time)[0];
                reverse = rate < 0.0;
                (tr.value_at(time)[0], rate.abs())
            }
            None => {
                // d e / d time: dτ/dt = ±1/duration.
                let e = self.ease.eval_dual(tau);
                (e.v, e.d * direction / self.duration)
            }
        };
        let e = crate::ease::Dual::new(e, rate);
        let e_rate = if moving { e.d } else { 0.0 };
        let closed = self.path.is_closed();
        let m = self.path.segment_count();
        let len = self.path.length();
        // Overshoot: held at the ends of an open path, carried around a closed one.
        let (laps, frac) = if closed {
            (e.v.floor(), e.v - e.v.floor())
        } else {
            (0.0, e.v.max(0.0).min(1.0))
        };
        let held = !closed && (e.v < 0.0 || e.v > 1.0);
        let e_rate = if held { 0.0 } else { e_rate.abs() };
        let (segment, lt, speed) = match self.speed {
            Speed::Keyed if self.timing.is_none() => {
                // Segment i runs by its own t over [kt[i], kt[i+1]]: dt/dtime = ė·D/span.
                let x = frac * self.duration;
                let kt = &self.key_times;
                let i = kt[1..m].partition_point(|&k| k <= x);
                let span = kt[i + 1] - kt[i];
                let lt = ((x - kt[i]) / span).max(0.0).min(1.0);
                let v = self.path.segments()[i].deriv(lt).length();
                (i, lt, v * (e_rate * (self.duration / span)))
            }
            _ => {
                let (i, lt) = self
                    .path
                    .arc_table()
                    .locate(self.path.segments(), frac * len);
                (i, lt, e_rate * len)
            }
        };
        let u = self.path.u_of(segment, lt);
        let along = if !self.is_keyed() {
            frac * len
        } else {
            self.path
                .arc_table()
                .distance_at(self.path.segments(), segment, lt)
        };
        let forward = laps * len + along;
        let travelled = if direction < 0.0 {
            len - forward
        } else {
            forward
        };
        Place {
            segment,
            t: lt,
            u,
            speed,
            travelled,
            direction: if reverse { -direction } else { direction },
            time,
        }
    }

    pub fn position_at(&self, t: f64) -> DVec3 {
        let p = self.place(t);
        self.path.segments()[p.segment].eval(p.t)
    }

    /// Arc length travelled along the path so far in this cycle.
    pub fn distance_at(&self, t: f64) -> f64 {
        self.place(t).travelled
    }

    /// The speed `|dQ/dtime| ≥ 0`.
    pub fn speed_at(&self, t: f64) -> f64 {
        self.place(t).speed
    }

    /// 2D: `[x, y, angle]`; 3D: `[x, y, z, qx, qy, qz, qw]`.
    pub fn state_into(&self, t: f64, out: &mut Vec<f64>) {
        let p = self.place(t);
        let seg = &self.path.segments()[p.segment];
        let pos = seg.eval(p.t);
        if self.path.dim() == 2 {
            let mut angle = 0.0;
            if self.orient == Orient::Path {
                let d = self.tangent(p.u) * p.direction;
                angle = d.y.atan2(d.x);
            }
            match &self.rotations {
                Rotations::Angles { curve, winding } => {
                    angle += curve.segments()[p.segment].eval(p.t).x + winding * p.u;
                }
                Rotations::AngleTrack(track) => angle += track.value_at(p.time)[0],
                _ => {}
            }
            out.extend_from_slice(&[pos.x, pos.y, angle]);
        } else {
            let mut q = DQuat::IDENTITY;
            if self.orient == Orient::Path {
                q = self.frame_at(p.u);
                if p.direction < 0.0 {
                    q *= DQuat::from_rotation_z(std::f64::consts::PI);
                }
            }
            match &self.rotations {
                Rotations::Quats(s) => q *= s.eval(p.segment, p.t),
                Rotations::QuatTrack(s) => q *= s.eval(p.time),
                _ => {}
            }
            let q = q.normalize();
            out.extend_from_slice(&[pos.x, pos.y, pos.z, q.x, q.y, q.z, q.w]);
        }
    }

    /// Numbers per state: 3 in 2D, 7 in 3D.
    pub fn state_len(&self) -> usize {
        if self.path.dim() == 2 {
            3
        } else {
            7
        }
    }

    fn frame_at(&self, u: f64) -> DQuat {
        let n = self.frames.len() - 1;
        let x = self.path.normalize_u(u) * n as f64;
        let k = (x as usize).min(n - 1);
        self.frames[k].slerp(self.frames[k + 1], x - k as f64)
    }

    /// The frame times `k / fps` of one cycle, `k = 0 … ⌈duration · fps⌉ − 1`.
    pub fn frame_times(&self, fps: f64) -> Result<Vec<f64>, SpecError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(SpecError::new(
                "fps",
                format!("must be a finite number > 0, got {}", Num(fps)),
            ));
        }
        let count = (self.duration * fps).ceil();
        if count > MAX_FRAMES as f64 {
            let rule = format!("too high for this duration: more than {MAX_FRAMES} frames");
            return Err(SpecError::new("fps", rule));
        }
        Ok((0..count as usize).map(|k| k as f64 / fps).collect())
    }

    /// CSS `@keyframes` named `name` that move an element along one cycle: `translate`
    /// (and `rotate`) keyframes, linear between them, placed by halving the cycle until the
    /// straight moves between keyframes stay within [`CSS_POSITION_TOLERANCE`] of the
    /// path's size of the animation (checked at 8 points of every piece), and at least
    /// the path's [`Curve::resolution`] (a path of size 0 gets two keyframes). A comment gives
    /// the `animation` declaration that plays it with this loop mode.
    pub fn to_css_keyframes(&self, name: &str) -> Result<String, SpecError> {
        let ident = name.len() <= 100
            && name
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
        if !ident {
            let rule =
                "must be a CSS name: a letter or _, then letters, digits, - or _ (at most 100)";
            return Err(SpecError::new("name", rule));
        }
        let d = self.duration;
        let tol = self.path.relative_tolerance(CSS_POSITION_TOLERANCE);
        let times = self.sample_times(d * (1.0 - 1e-12), tol);
        let count = match self.looping {
            LoopMode::Once => "1 forwards",
            LoopMode::Repeat => "infinite",
            LoopMode::Pingpong => "infinite alternate",
        };
        let mut css = format!(
            "/* animation: {name} {}s linear {count}; */\n@keyframes {name} {{\n",
            Num(d)
        );
        let mut state = Vec::with_capacity(7);
        for &t in &times {
            state.clear();
            self.state_into(t, &mut state);
            let pct = Num((100.0 * t / d * 1e4).round() / 1e4);
            let r = |x: f64| Num((x * 1e4).round() / 1e4);
            let transform = if self.path.dim() == 2 {
                format!(
                    "translate({}px, {}px) rotate({}rad)",
                    r(state[0]),
                    r(state[1]),
                    r(state[2])
                )
            } else {
                let q = DQuat::from_xyzw(state[3], state[4], state[5], state[6]);
                let (axis, angle) = q.to_axis_angle();
                format!(
                    "translate3d({}px, {}px, {}px) rotate3d({}, {}, {}, {}rad)",
                    r(state[0]),
                    r(state[1]),
                    r(state[2]),
                    r(axis.x),
                    r(axis.y),
                    r(axis.z),
                    r(angle)
                )
            };
            css += &format!("  {pct}% {{ transform: {transform}; }}\n");
        }
        css += "}\n";
        Ok(css)
    }

    /// Times from 0 to `end`, halving until the straight moves between consecutive times stay
    /// within `tol` of the animation (checked at 8 points of every piece): the keyframes of
    /// the CSS and glTF exports. At most `2¹⁸ + 1` times; `tol` is floored at the path's
    /// resolution, below which rounding alone would send every piece to that depth.
    pub(crate) fn sample_times(&self, end: f64, tol: f64) -> Vec<f64> {
        let tol = tol.max(self.path.resolution());
        let mut out = vec![0.0];
        self.halve(0.0, end, tol, 0, &mut out);
        out
    }

    fn halve(&self, a: f64, b: f64, tol: f64, depth: u32, out: &mut Vec<f64>) {
        let (pa, pb) = (self.position_at(a), self.position_at(b));
        let strays = (1..8).any(|k| {
            let s = k as f64 / 8.0;
            self.position_at(a + (b - a) * s).distance(pa.lerp(pb, s)) > 0.9 * tol
        });
        if strays && depth < 18 {
            let m = 0.5 * (a + b);
            self.halve(a, m, tol, depth + 1, out);
            self.halve(m, b, tol, depth + 1, out);
        } else {
            out.push(b);
        }
    }

    /// The channels at time `t`: name, whether a scalar, and the value's components.
    pub fn channels_at(&self, t: f64) -> Vec<(&str, bool, Vec<f64>)> {
        let p = self.place(t);
        self.channels
            .iter()
            .map(|c| {
                let v = match &c.values {
                    ChannelValues::Path(curve) => {
                        let v = curve.segments()[p.segment].eval(p.t);
                        v.to_array()[..curve.dim()].to_vec()
                    }
                    ChannelValues::Track(track) => track.value_at(p.time)[..track.dim()].to_vec(),
                };
                (c.name.as_str(), c.scalar, v)
            })
            .collect()
    }
}
