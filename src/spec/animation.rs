//! The animation spec, `{ path, duration, keyTimes?, speed?, ease?, loop?, orient?,
//! rotations?, channels? }`: read from plain data, checked, and built by [`Animation::new`] on
//! the typed constructors.

use super::curve::{catmull_rom, coordinate, CurveSpec};
use super::data::{self, Data, Fields};
use super::error::{finite, SpecError};
use super::{at_most, MAX_POINTS};
use crate::animation::{
    Animation, LoopMode, Orient, Speed, Timing, MAX_DURATION, MAX_FRAMES, MIN_DURATION, MIN_KEY_GAP,
};
use crate::curve::{Curve, MAX_COORDINATE};
use crate::ease::Ease;
use crate::export::number::Num;
use crate::kinds::Kind;
use crate::rotation::{is_unit, UNIT_TOLERANCE};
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

/// An animation: `{ path, duration, keyTimes?, speed?, ease?, loop?, orient?, rotations?, channels? }`.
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
    /// One rotation per point: an angle (2D) or a unit quaternion (3D).
    pub rotations: Option<Vec<Value>>,
    /// Named channels, in the order given.
    pub channels: Option<Vec<(String, Vec<Value>)>>,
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
        let channels = match channels {
            Data::Null => None,
            Data::Object(fields) => {
                let mut out = Vec::with_capacity(fields.len());
                for (name, values) in fields {
                    let field = format!("channels.{name}");
                    let values = Value::read_all(&field, values)?;
                    out.push((name, values.unwrap_or_default()));
                }
                Some(out)
            }
            d => return Err(data::invalid("channels", &d, "an object { name: values }")),
        };
        Ok(AnimationSpec {
            path,
            duration,
            key_times: data::numbers("keyTimes", key_times)?,
            speed: data::choice("speed", f.take("speed"), &speeds)?.unwrap_or_default(),
            ease,
            looping: data::choice("loop", f.take("loop"), &loops)?.unwrap_or_default(),
            orient: data::choice("orient", f.take("orient"), &orients)?.unwrap_or_default(),
            rotations: Value::read_all("rotations", rotations)?,
            channels,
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
        anim = match rotations(spec, anim.path())? {
            Rotations::None => anim,
            Rotations::Angles(a) => anim.with_angles(&a),
            Rotations::Quats(q) => anim.with_quaternions(&q),
        };
        for (name, values) in spec.channels.iter().flatten() {
            let (pts, dim, scalar) = channel(spec, name, values)?;
            anim = anim.with_channel(name, &pts, dim, scalar);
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
    None,
    Angles(Vec<f64>),
    Quats(Vec<DQuat>),
}

/// A hermite path gives its rotations and channels Catmull-Rom curves, whose options are
/// checked then, naming `field`.
fn keyed_options(spec: &AnimationSpec, field: &str) -> Result<(), SpecError> {
    if spec.path.kind == Kind::Hermite {
        catmull_rom(&spec.path).map_err(|e| e.within(field))?;
    }
    Ok(())
}

fn rotations(spec: &AnimationSpec, path: &Curve) -> Result<Rotations, SpecError> {
    let Some(keys) = &spec.rotations else {
        return Ok(Rotations::None);
    };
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
        let q = DQuat::from_xyzw(v[0], v[1], v[2], v[3]);
        if !is_unit(q) {
            let rule = format!(
                "must be a unit quaternion (|q| = 1 ± {}), got |q| = {}",
                Num(UNIT_TOLERANCE),
                Num(q.length())
            );
            return Err(SpecError::new(field(), rule));
        }
        quats.push(q.normalize());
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
