//! Reading a [`Track`] from plain data: `{ keys: [{ time, value, … }], interpolation?,
//! handles?, before?, after? }`, every error naming its field (`keys[2].in[1]`).
//!
//! * `value`: a number, or an array of 1 to 4 numbers, of one form and length for every key;
//! * `interpolation` (per key, or the spec's default; else `"bezier"`): `"hold"`,
//!   `"linear"`, `"bezier"`, or an ease as [`Ease::from_data`] reads it (a name or an
//!   object);
//! * `handles` (likewise; else `"auto-clamped"`): `"free"`, `"aligned"`, `"vector"`,
//!   `"auto"`, `"auto-clamped"`, `"monotone"`, `"tcb"`;
//! * `in`, `out`: `[dt, dv]`, `dv` of the same form as `value`: required by `"free"` and
//!   `"aligned"` keys and refused by the others (their handles are found);
//! * `tension`, `continuity`, `bias` (default 0): only on `"tcb"` keys;
//! * `before`, `after`: `"constant"` (default), `"linear"`, `"cycle"`, `"cycle-offset"`,
//!   `"mirror"`.
//!
//! Times, values and handle offsets must be finite and within ±[`MAX_COORDINATE`] (as a
//! curve's coordinates), so that no difference of two of them overflows. The other rules
//! on numbers (increasing times, handle sides, TCB in `[−1, 1]`) are
//! [`Track::try_new`]'s; its errors are given the same field paths.

use super::curve::coordinate;
#[cfg(doc)]
use crate::curve::MAX_COORDINATE;
use super::data::{self, Data, Fields};
use crate::ease::Ease;
use super::at_most;
use super::error::SpecError;
use crate::track::{Extrapolation, Handle, HandleMode, Interpolation, Key, Track};

pub use crate::track::MAX_KEYS;

/// The least gap between two keys' times, relative to their size: so that `1/Δt` and the
/// slopes stay finite and each stretch has room for its time solve.
pub const MIN_GAP: f64 = 1e-12;
/// The least gap between two keys' times near 0.
pub const MIN_GAP_FLOOR: f64 = 1e-200;

/// A track read from data, and whether its values were numbers (rather than arrays), so
/// that a binding can answer in the same form.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackSpec {
    /// The track.
    pub track: Track,
    /// Every `value` was a number, not an array.
    pub scalar: bool,
}

/// The names of the handle modes, as specs write them.
pub const HANDLE_NAMES: [&str; 7] = [
    "free",
    "aligned",
    "vector",
    "auto",
    "auto-clamped",
    "monotone",
    "tcb",
];

/// The names of the extrapolation modes, as specs write them.
pub const EXTRAPOLATION_NAMES: [(&str, Extrapolation); 5] = [
    ("constant", Extrapolation::Constant),
    ("linear", Extrapolation::Linear),
    ("cycle", Extrapolation::Cycle),
    ("cycle-offset", Extrapolation::CycleOffset),
    ("mirror", Extrapolation::Mirror),
];

/// A handle mode's name.
pub fn handle_name(mode: &HandleMode) -> &'static str {
    HANDLE_NAMES[match mode {
        HandleMode::Free { .. } => 0,
        HandleMode::Aligned { .. } => 1,
        HandleMode::Vector => 2,
        HandleMode::Auto => 3,
        HandleMode::AutoClamped => 4,
        HandleMode::Monotone => 5,
        HandleMode::Tcb { .. } => 6,
    }]
}

impl TrackSpec {
    const FIELDS: &'static [&'static str] =
        &["keys", "interpolation", "handles", "before", "after"];
    const KEY_FIELDS: &'static [&'static str] = &[
        "time",
        "value",
        "interpolation",
        "handles",
        "in",
        "out",
        "tension",
        "continuity",
        "bias",
    ];

    /// Read and build a track, naming the bad field; errors about the object itself are
    /// at `spec`.
    pub fn from_data(d: Data) -> Result<TrackSpec, SpecError> {
        Self::read(d).map_err(|e| e.or_whole("spec"))
    }

    /// [`TrackSpec::from_data`] with errors about the object itself unnamed, for specs that
    /// hold a track.
    pub(crate) fn read(d: Data) -> Result<TrackSpec, SpecError> {
        let mut f = Fields::new(d, Self::FIELDS, "a track spec object { keys, … }")?;
        let interpolation = match f.take("interpolation") {
            Data::Null => Interpolation::Bezier,
            d => interpolation("interpolation", d)?,
        };
        let handles = data::choice("handles", f.take("handles"), &handle_choices())?
            .unwrap_or("auto-clamped");
        let side = |f: &mut Fields, name: &str| {
            let d = f.take(name);
            data::choice(name, d, &EXTRAPOLATION_NAMES).map(|e| e.unwrap_or_default())
        };
        let (before, after) = (side(&mut f, "before")?, side(&mut f, "after")?);
        let keys = f.require("keys").map_err(|e| e.or_whole("keys"))?;
        at_most("keys", &keys, MAX_KEYS, "keys")?;
        let items = match keys {
            Data::Array(items) => items,
            // Items that are not objects, to be named one by one.
            Data::Numbers(v) => v.into_iter().map(Data::Number).collect(),
            Data::Rows { width, values } => values
                .chunks(width.max(1))
                .map(|r| Data::Numbers(r.to_vec()))
                .collect(),
            d => return Err(data::invalid("keys", &d, "an array of key objects")),
        };
        let mut form = None;
        let mut keys = Vec::with_capacity(items.len());
        for (i, item) in items.into_iter().enumerate() {
            let at = format!("keys[{i}]");
            let key = read_key(item, &mut form, interpolation, handles).map_err(|e| {
                let e = e.or_whole("");
                SpecError::new(format!("{at}{}", dotted(&e.field)), e.rule)
            })?;
            keys.push(key);
        }
        for i in 1..keys.len() {
            let (a, b) = (keys[i - 1].time, keys[i].time);
            if b > a && b - a < MIN_GAP * a.abs().max(b.abs()).max(MIN_GAP_FLOOR / MIN_GAP) {
                let rule = format!(
                    "must be later than keys[{}].time by at least 1e-12 of its size (and 1e-200)",
                    i - 1
                );
                return Err(SpecError::new(format!("keys[{i}].time"), rule));
            }
        }
        let (dim, scalar) = form.map_or((1, true), |f: Form| (f.dim, f.scalar));
        let track = Track::try_new(dim, keys, before, after).map_err(|e| {
            let text = e.to_string();
            let (field, rule) = text.split_once(": ").unwrap_or(("keys", &text));
            SpecError::new(field, rule)
        })?;
        Ok(TrackSpec { track, scalar })
    }
}

/// `.field` for a field name, `[i]…` as it is.
fn dotted(field: &str) -> String {
    if field.is_empty() || field.starts_with('[') {
        field.to_string()
    } else {
        format!(".{field}")
    }
}

fn handle_choices() -> [(&'static str, &'static str); 7] {
    HANDLE_NAMES.map(|n| (n, n))
}

/// The form of the values: a number (`scalar`) or an array of `dim` numbers.
#[derive(Clone, Copy)]
struct Form {
    dim: usize,
    scalar: bool,
}

/// A value or a handle's value offset: in the form of the first key's value.
fn vector(field: &str, d: Data, form: &mut Option<Form>) -> Result<[f64; 4], SpecError> {
    let (values, scalar) = match d {
        Data::Number(x) => (vec![x], true),
        Data::Numbers(v) if (1..=4).contains(&v.len()) => (v, false),
        Data::Numbers(v) => {
            let rule = format!("must have 1 to 4 components, got {}", v.len());
            return Err(SpecError::new(field, rule));
        }
        // An array with an item that is not a number: the error at that item.
        d @ (Data::Array(_) | Data::Rows { .. }) => {
            let what = "a number or an array of numbers";
            return Err(data::numbers(field, d)
                .err()
                .unwrap_or_else(|| data::invalid(field, &Data::Array(Vec::new()), what)));
        }
        d => return Err(data::invalid(field, &d, "a number or an array of numbers")),
    };
    let want = *form.get_or_insert(Form {
        dim: values.len(),
        scalar,
    });
    if scalar != want.scalar || values.len() != want.dim {
        let like = if want.scalar {
            "a number like keys[0].value".to_string()
        } else {
            format!("an array of {} numbers like keys[0].value", want.dim)
        };
        return Err(SpecError::new(field, format!("must be {like}")));
    }
    let mut out = [0.0; 4];
    for (j, (slot, &x)) in out.iter_mut().zip(&values).enumerate() {
        *slot = if scalar {
            coordinate(field, x)?
        } else {
            coordinate(&format!("{field}[{j}]"), x)?
        };
    }
    Ok(out)
}

/// `[dt, dv]`.
fn handle(field: &str, d: Data, form: &mut Option<Form>) -> Result<Handle, SpecError> {
    let (dt, dv) = match d {
        Data::Numbers(v) if v.len() == 2 => (Data::Number(v[0]), Data::Number(v[1])),
        Data::Array(mut items) if items.len() == 2 => {
            let dv = items.pop().unwrap_or(Data::Null);
            (items.pop().unwrap_or(Data::Null), dv)
        }
        Data::Null => {
            return Err(SpecError::new(
                field,
                "missing: free and aligned keys give in and out",
            ))
        }
        d => return Err(data::invalid(field, &d, "[dt, dv]")),
    };
    let at = format!("{field}[0]");
    let dt = coordinate(&at, data::number(&at, dt)?.unwrap_or(f64::NAN))?;
    let dv = vector(&format!("{field}[1]"), dv, form)?;
    Ok(Handle::new(dt, dv))
}

/// An interpolation: a name of ours, or an ease.
fn interpolation(field: &str, d: Data) -> Result<Interpolation, SpecError> {
    if let Data::String(s) = &d {
        match s.as_str() {
            "hold" => return Ok(Interpolation::Hold),
            "linear" => return Ok(Interpolation::Linear),
            "bezier" => return Ok(Interpolation::Bezier),
            _ if Ease::try_from_name(s).is_none() => {
                let names = Ease::names().join(", ");
                let rule = format!(
                    "unknown interpolation \"{s}\", expected hold, linear, bezier, or an ease: {names}"
                );
                return Err(SpecError::new(field, rule));
            }
            _ => {}
        }
    }
    let ease = Ease::from_data(d).map_err(|e| SpecError::new(field, e.rule))?;
    Ok(Interpolation::Ease(ease))
}

fn read_key(
    d: Data,
    form: &mut Option<Form>,
    interpolation_default: Interpolation,
    handles_default: &str,
) -> Result<Key, SpecError> {
    let mut f = Fields::new(d, TrackSpec::KEY_FIELDS, "a key object { time, value, … }")?;
    let time = data::number("time", f.require("time").map_err(|e| e.or_whole("time"))?)?;
    let time = coordinate("time", time.unwrap_or(f64::NAN))?;
    let value = f.require("value").map_err(|e| e.or_whole("value"))?;
    let value = vector("value", value, form)?;
    let interpolation = match f.take("interpolation") {
        Data::Null => interpolation_default,
        d => interpolation("interpolation", d)?,
    };
    let mode =
        data::choice("handles", f.take("handles"), &handle_choices())?.unwrap_or(handles_default);
    let given = matches!(mode, "free" | "aligned");
    let (inn, out) = (f.take("in"), f.take("out"));
    if !given {
        for (name, d) in [("in", &inn), ("out", &out)] {
            if *d != Data::Null {
                let rule = format!(
                    "only free and aligned keys take given handles, this key's are \"{mode}\""
                );
                return Err(SpecError::new(name, rule));
            }
        }
    }
    let mut tcb = [0.0; 3];
    for (slot, name) in tcb.iter_mut().zip(["tension", "continuity", "bias"]) {
        match data::number(name, f.take(name))? {
            Some(_) if mode != "tcb" => {
                let rule = format!("only tcb keys take {name}, this key's handles are \"{mode}\"");
                return Err(SpecError::new(name, rule));
            }
            Some(x) => *slot = x,
            None => {}
        }
    }
    let handles = match mode {
        "free" | "aligned" => {
            let in_handle = handle("in", inn, form)?;
            let out_handle = handle("out", out, form)?;
            if mode == "free" {
                HandleMode::Free {
                    in_handle,
                    out_handle,
                }
            } else {
                HandleMode::Aligned {
                    in_handle,
                    out_handle,
                }
            }
        }
        "vector" => HandleMode::Vector,
        "auto" => HandleMode::Auto,
        "monotone" => HandleMode::Monotone,
        "tcb" => HandleMode::Tcb {
            tension: tcb[0],
            continuity: tcb[1],
            bias: tcb[2],
        },
        _ => HandleMode::AutoClamped,
    };
    Ok(Key {
        time,
        value,
        interpolation,
        handles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(json: &str) -> Result<TrackSpec, SpecError> {
        TrackSpec::from_data(Data::from_json(json).unwrap())
    }

    fn error(json: &str) -> String {
        read(json).unwrap_err().to_string()
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(
            error("5"),
            "spec: invalid type: number 5, expected a track spec object { keys, … }"
        );
        assert_eq!(error("{}"), "keys: missing field `keys`");
        assert_eq!(
            error(r#"{"keys": []}"#),
            "keys: a track needs at least one key"
        );
        let one = read(r#"{"keys": [{"time": 2, "value": 7}]}"#).unwrap();
        assert!(one.scalar);
        assert_eq!(one.track.value_at(-5.0)[0], 7.0);
        assert_eq!(one.track.value_at(9.0)[0], 7.0);
    }

    #[test]
    fn reads_every_field() {
        let s = read(
            r#"{"keys": [
                {"time": 0, "value": [0, 1], "handles": "free", "in": [-1, [0, 0]], "out": [0.5, [1, 2]]},
                {"time": 1, "value": [1, 0], "interpolation": "sine-in-out"},
                {"time": 2, "value": [2, 2], "handles": "tcb", "tension": 0.5, "bias": -1},
                {"time": 3, "value": [0, 0], "interpolation": {"cubicBezier": [0.1, 0, 0.2, 1]}}
            ], "handles": "monotone", "interpolation": "linear", "before": "cycle", "after": "mirror"}"#,
        )
        .unwrap();
        assert!(!s.scalar);
        let t = &s.track;
        assert_eq!(
            (t.dim(), t.before(), t.after()),
            (2, Extrapolation::Cycle, Extrapolation::Mirror)
        );
        let k = t.keys();
        assert_eq!(
            k[0].handles,
            HandleMode::Free {
                in_handle: Handle::new(-1.0, [0.0; 4]),
                out_handle: Handle::new(0.5, [1.0, 2.0, 0.0, 0.0]),
            }
        );
        assert_eq!(k[0].interpolation, Interpolation::Linear);
        assert_eq!(
            k[1].interpolation,
            Interpolation::Ease(Ease::try_from_name("sine-in-out").unwrap())
        );
        assert_eq!(k[1].handles, HandleMode::Monotone);
        assert_eq!(
            k[2].handles,
            HandleMode::Tcb {
                tension: 0.5,
                continuity: 0.0,
                bias: -1.0
            }
        );
        assert!(matches!(
            k[3].interpolation,
            Interpolation::Ease(Ease::CubicBezier { .. })
        ));
    }

    #[test]
    fn errors_name_the_field_and_the_rule() {
        for (json, message) in [
            (r#"{"keys": [{"time": 0}]}"#, "keys[0].value: missing field `value`"),
            (r#"{"keys": [{"value": 0}]}"#, "keys[0].time: missing field `time`"),
            (r#"{"keys": [{"time": 0, "value": 0, "colour": 1}]}"#,
             "keys[0]: unknown field `colour`, expected one of `time`, `value`, `interpolation`, `handles`, `in`, `out`, `tension`, `continuity`, `bias`"),
            (r#"{"keys": [{"time": 0, "value": 0}, {"time": 1, "value": [1]}]}"#,
             "keys[1].value: must be a number like keys[0].value"),
            (r#"{"keys": [{"time": 0, "value": [0, 1]}, {"time": 1, "value": [1]}]}"#,
             "keys[1].value: must be an array of 2 numbers like keys[0].value"),
            (r#"{"keys": [{"time": 0, "value": [1, 2, 3, 4, 5]}]}"#,
             "keys[0].value: must have 1 to 4 components, got 5"),
            (r#"{"keys": [{"time": 0, "value": [1, "a"]}]}"#,
             "keys[0].value[1]: invalid type: string \"a\", expected a number"),
            (r#"{"keys": [{"time": 0, "value": 0}, {"time": 0, "value": 1}]}"#,
             "keys[1].time: must be greater than keys[0].time"),
            (r#"{"keys": [{"time": 0, "value": 0, "interpolation": "wobble"}]}"#,
             "keys[0].interpolation: unknown interpolation \"wobble\", expected hold, linear, bezier, or an ease: linear, sine, smoothstep, quad-in, quad-out, quad-in-out, cubic-in, cubic-out, cubic-in-out, quart-in, quart-out, quart-in-out, quint-in, quint-out, quint-in-out, sine-in, sine-out, sine-in-out, expo-in, expo-out, expo-in-out, circ-in, circ-out, circ-in-out, back-in, back-out, back-in-out, elastic-in, elastic-out, elastic-in-out, bounce-in, bounce-out, bounce-in-out"),
            (r#"{"keys": [{"time": 0, "value": 0, "interpolation": {"steps": 0}}]}"#,
             "keys[0].interpolation: steps: must be an integer in [1, 1048576], got 0"),
            (r#"{"keys": [{"time": 0, "value": 0, "handles": "free"}]}"#,
             "keys[0].in: missing: free and aligned keys give in and out"),
            (r#"{"keys": [{"time": 0, "value": 0, "handles": "aligned", "in": [0, 0], "out": [1, [2]]}]}"#,
             "keys[0].out[1]: must be a number like keys[0].value"),
            (r#"{"keys": [{"time": 0, "value": 0, "handles": "free", "in": [1, 0], "out": [1, 0]}]}"#,
             "keys[0].in: its time offset must be at most 0"),
            (r#"{"keys": [{"time": 0, "value": 0, "in": [-1, 0]}]}"#,
             "keys[0].in: only free and aligned keys take given handles, this key's are \"auto-clamped\""),
            (r#"{"keys": [{"time": 0, "value": 0, "tension": 0.5}]}"#,
             "keys[0].tension: only tcb keys take tension, this key's handles are \"auto-clamped\""),
            (r#"{"keys": [{"time": 0, "value": 0, "handles": "tcb", "bias": 2}]}"#,
             "keys[0].bias: must be in [-1, 1]"),
            (r#"{"keys": [{"time": 0, "value": 0}], "after": "loop"}"#,
             "after: unknown variant `loop`, expected one of `constant`, `linear`, `cycle`, `cycle-offset`, `mirror`"),
            (r#"{"keys": [{"time": 0, "value": 0}], "handles": "smooth"}"#,
             "handles: unknown variant `smooth`, expected one of `free`, `aligned`, `vector`, `auto`, `auto-clamped`, `monotone`, `tcb`"),
            (r#"{"keys": [{"time": 1e101, "value": 0}]}"#,
             "keys[0].time: must be within ±1e+100, got 1e+101"),
            (r#"{"keys": [{"time": 0, "value": [0, -2e100]}]}"#,
             "keys[0].value[1]: must be within ±1e+100, got -2e+100"),
            (r#"{"keys": [{"time": 0, "value": 0, "handles": "free", "in": [-1e200, 0], "out": [0, 0]}]}"#,
             "keys[0].in[0]: must be within ±1e+100, got -1e+200"),
            (r#"{"keys": [{"time": 0, "value": 0}, {"time": 5e-324, "value": 1}]}"#,
             "keys[1].time: must be later than keys[0].time by at least 1e-12 of its size (and 1e-200)"),
            (r#"{"keys": [{"time": 1e6, "value": 0}, {"time": 1000000.0000001, "value": 1}]}"#,
             "keys[1].time: must be later than keys[0].time by at least 1e-12 of its size (and 1e-200)"),
            (r#"{"keys": 5}"#, "keys: invalid type: number 5, expected an array of key objects"),
            (r#"{"keys": [5]}"#, "keys[0]: invalid type: number 5, expected a key object { time, value, … }"),
        ] {
            assert_eq!(error(json), message, "{json}");
        }
    }

    #[test]
    fn handle_names_round_trip() {
        let modes = [
            HandleMode::Free {
                in_handle: Handle::ZERO,
                out_handle: Handle::ZERO,
            },
            HandleMode::Aligned {
                in_handle: Handle::ZERO,
                out_handle: Handle::ZERO,
            },
            HandleMode::Vector,
            HandleMode::Auto,
            HandleMode::AutoClamped,
            HandleMode::Monotone,
            HandleMode::Tcb {
                tension: 0.0,
                continuity: 0.0,
                bias: 0.0,
            },
        ];
        for (m, name) in modes.iter().zip(HANDLE_NAMES) {
            assert_eq!(handle_name(m), name);
        }
    }
}
