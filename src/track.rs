//! `Track`: one animated parameter over time, as keys and what happens between them — the
//! F-curve of Blender, the animation curve of Maya and After Effects.
//!
//! A track has keys `(tᵢ, vᵢ)` with strictly increasing times and values of 1 to 4
//! components (`[f64; 4]` and the track's `dim`; components from `dim` on are 0). Each key
//! says how the stretch from it to the next key is interpolated ([`Interpolation`]):
//!
//! * `Hold`: `vᵢ` on `[tᵢ, tᵢ₊₁)`;
//! * `Linear`: `vᵢ + (vᵢ₊₁ − vᵢ) τ`, with `τ = (t − tᵢ) / Δt`;
//! * `Bezier`: the cubic Bézier in (time, value) space, as Blender's F-curves, from
//!   `(tᵢ, vᵢ)` over the key's out handle `(tᵢ, vᵢ) + out` and the next key's in handle
//!   `(tᵢ₊₁, vᵢ₊₁) + in` to `(tᵢ₊₁, vᵢ₊₁)`. The value at `t` is the value cubic at the
//!   parameter `s` where the time cubic reaches `t` (one time cubic shared by all
//!   components); see [`stretch`] for the solve;
//! * `Ease(e)`: `vᵢ + (vᵢ₊₁ − vᵢ) · e(τ)`, any [`Ease`].
//!
//! and how its handles are found ([`HandleMode`]): as given (free, aligned), pointing at the
//! neighbours (vector), or from a slope `m` — Bessel's (auto), clamped (auto-clamped),
//! PCHIP's (monotone), Kochanek–Bartels' (TCB) — as `out = [Δt₁/3, m·Δt₁/3]`,
//! `in = [−Δt₀/3, −m·Δt₀/3]`. The formulas, their sources and the cyclic end rule are in
//! [`handles`]. Where a stretch's two handles together reach beyond it in time they are
//! scaled down jointly ([`handles`]'s correction), so time never turns back.
//!
//! Outside the keys, [`Extrapolation`] for each side (Blender's extrapolation and Cycles
//! modifier): constant, linear (the end slope), cycle, cycle with offset, mirror. Cyclic
//! times are reduced with care: `t − t_first` is formed exactly as a sum of two doubles,
//! the cycle index `k = ⌊(t − t_first) / P⌋`, and the phase `t − t_first − kP` by a fused
//! multiply-add on that pair; so the phase carries only its own rounding, and a cycle
//! 1e7 periods away agrees with the first to 1e-9 of the track's values (tested).
//!
//! Derivatives are with respect to time. At a key the stretch that starts there is used
//! (its right derivative), at the last key the last stretch's left one.
//!
//! ```
//! use inbetween::track::{Extrapolation, HandleMode, Interpolation, Key, Track};
//!
//! let keys = vec![
//!     Key::scalar(0.0, 0.0),
//!     Key::scalar(1.0, 10.0).with_handles(HandleMode::Monotone),
//!     Key::scalar(3.0, 4.0).with_interpolation(Interpolation::Linear),
//!     Key::scalar(4.0, 4.0),
//! ];
//! let track = Track::try_new(1, keys, Extrapolation::Constant, Extrapolation::Cycle).unwrap();
//! assert_eq!(track.value_at(1.0)[0], 10.0);
//! assert_eq!(track.value_at(3.5)[0], 4.0);
//! // After the last key the track starts again, every 4 time units.
//! assert_eq!(track.value_at(5.0)[0], track.value_at(1.0)[0]);
//! ```

#![warn(missing_docs)]

mod analysis;
pub mod handles;
pub mod stretch;

pub use analysis::{Overshoot, TrackJoint, ValueRange, EASE_CURVATURE_TOLERANCE};
pub use stretch::TIME_ACCURACY;

use crate::ease::{Ease, Family, Mode, MAX_STEPS};
use glam::DVec4;
use handles::Found;
use std::fmt;
use stretch::{Shape, Stretch};

/// A handle: the offset of its control point from its key in time (`dt`: ≤ 0 for an in
/// handle, ≥ 0 for an out handle) and in value (`dv`, per component).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Handle {
    /// Time offset.
    pub dt: f64,
    /// Value offset, per component.
    pub dv: [f64; 4],
}

impl Handle {
    /// No offset.
    pub const ZERO: Handle = Handle {
        dt: 0.0,
        dv: [0.0; 4],
    };

    /// A handle with these offsets.
    pub const fn new(dt: f64, dv: [f64; 4]) -> Handle {
        Handle { dt, dv }
    }

    /// A handle of a one-component track.
    pub const fn scalar(dt: f64, dv: f64) -> Handle {
        Handle {
            dt,
            dv: [dv, 0.0, 0.0, 0.0],
        }
    }
}

/// How a key's handles are found, for the Bézier stretches on either side of it. Each
/// found handle's time offset is a third of its stretch; given handles keep theirs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum HandleMode {
    /// In and out as given.
    Free {
        /// The in handle, `dt ≤ 0`.
        in_handle: Handle,
        /// The out handle, `dt ≥ 0`.
        out_handle: Handle,
    },
    /// As given, but the in handle turned to point opposite to the out handle, its length
    /// kept. Lengths are Euclidean in (time, value) space, one time unit counting as one
    /// value unit, as Blender measures them; the direction rule itself is unit-free
    /// (opposite vectors stay opposite when either axis is scaled). A zero out handle
    /// leaves the in handle as given.
    Aligned {
        /// The in handle; only its length is used.
        in_handle: Handle,
        /// The out handle, `dt ≥ 0`.
        out_handle: Handle,
    },
    /// Each handle a third of the way to the neighbouring key, on the whole vector: the
    /// stretch between two vector keys is the straight line.
    Vector,
    /// Bessel's slope `(Δt₁ s₀ + Δt₀ s₁) / (Δt₀ + Δt₁)`; at an end key the secant slope of
    /// its stretch.
    Auto,
    /// As `Auto`, but 0 at a local extremum (`s₀ s₁ ≤ 0`) and at most `3 min(|s₀|, |s₁|)`
    /// in magnitude, so no stretch overshoots its keys' values; 0 at an end key (as
    /// Blender).
    #[default]
    AutoClamped,
    /// PCHIP's slopes, exactly as scipy's `PchipInterpolator` (Fritsch–Carlson with
    /// Fritsch–Butland's weighted harmonic mean and the three-point end formula).
    Monotone,
    /// Kochanek–Bartels: tension, continuity and bias, each in `[−1, 1]` (all 0: the
    /// Catmull–Rom slope, adjusted for uneven key times). An end key sees a phantom key
    /// reflected through it.
    Tcb {
        /// `t`: 1 flattens the slope to 0, −1 doubles it.
        tension: f64,
        /// `c`: ≠ 0 gives different in and out slopes (a corner).
        continuity: f64,
        /// `b`: > 0 weights the incoming stretch, < 0 the outgoing one.
        bias: f64,
    },
}

/// How the stretch from a key to the next is interpolated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Interpolation {
    /// The key's value until the next key's time (exclusive).
    Hold,
    /// The straight line.
    Linear,
    /// The cubic Bézier in (time, value) through the key's out handle and the next key's
    /// in handle.
    #[default]
    Bezier,
    /// `a + (b − a) · ease((t − t₀) / Δt)`.
    Ease(Ease),
}

/// What the track does before its first key or after its last.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Extrapolation {
    /// The end key's value.
    #[default]
    Constant,
    /// The straight line with the track's slope at its end key (0 where that slope is
    /// infinite).
    Linear,
    /// Repeat the keys with period `P = t_last − t_first`.
    Cycle,
    /// Repeat, each cycle shifted in value by `v_last − v_first`.
    CycleOffset,
    /// Back and forth: each other cycle time-reversed.
    Mirror,
}

impl Extrapolation {
    /// Cycle or cycle with offset.
    pub fn is_cyclic(self) -> bool {
        matches!(self, Extrapolation::Cycle | Extrapolation::CycleOffset)
    }
}

/// One key of a track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    /// Its time.
    pub time: f64,
    /// Its value; the components from the track's `dim` on are ignored.
    pub value: [f64; 4],
    /// The stretch from this key to the next.
    pub interpolation: Interpolation,
    /// How its handles are found.
    pub handles: HandleMode,
}

impl Key {
    /// A key with Bézier interpolation and auto-clamped handles (Blender's default).
    pub const fn new(time: f64, value: [f64; 4]) -> Key {
        Key {
            time,
            value,
            interpolation: Interpolation::Bezier,
            handles: HandleMode::AutoClamped,
        }
    }

    /// A key of a one-component track.
    pub const fn scalar(time: f64, value: f64) -> Key {
        Key::new(time, [value, 0.0, 0.0, 0.0])
    }

    /// The same key with another interpolation after it.
    pub const fn with_interpolation(self, interpolation: Interpolation) -> Key {
        Key {
            interpolation,
            ..self
        }
    }

    /// The same key with another handle mode.
    pub const fn with_handles(self, handles: HandleMode) -> Key {
        Key { handles, ..self }
    }
}

/// A key with its handles as found and corrected: what the track evaluates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResolvedKey {
    /// The key's time.
    pub time: f64,
    /// The key's value.
    pub value: [f64; 4],
    /// The stretch after it.
    pub interpolation: Interpolation,
    /// The in handle (the first key's belongs to no stretch: it is given the length of
    /// the key's one stretch, or, in a cyclic track, of the wrapped one).
    pub in_handle: Handle,
    /// The out handle (likewise at the last key).
    pub out_handle: Handle,
}

/// One stretch as a cubic Bézier in (time, value): the four control points share their
/// times; `values[k]` is control point `k`'s value vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BezierStretch {
    /// Control times: the key's, its out handle's, the next key's in handle's, the next
    /// key's.
    pub times: [f64; 4],
    /// Control values, `values[k][component]`.
    pub values: [[f64; 4]; 4],
    /// Whether the cubic is the stretch itself. True for Bézier and linear stretches, for
    /// holds (the flat cubic at the key's value: the jump comes at the stretch's end), and
    /// for the eases that are cubics (linear, smoothstep, cubic-bezier, quad and cubic in
    /// and out). Other eases get the cubic Hermite with the ease's end values and slopes,
    /// an approximation.
    pub exact: bool,
}

impl BezierStretch {
    /// The four (time, value) control points of one component.
    pub fn points(&self, component: usize) -> [[f64; 2]; 4] {
        let j = component.min(3);
        [0, 1, 2, 3].map(|k| [self.times[k], self.values[k][j]])
    }
}

/// A field of a key, as [`TrackError`] names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyField {
    /// `time`.
    Time,
    /// `value[j]`.
    Value(usize),
    /// The given in handle.
    InHandle,
    /// The given out handle.
    OutHandle,
    /// TCB tension.
    Tension,
    /// TCB continuity.
    Continuity,
    /// TCB bias.
    Bias,
    /// The ease of an ease stretch.
    Ease,
}

impl KeyField {
    /// The field's name: `time`, `value[1]`, `in`, `out`, `tension`, `continuity`, `bias`,
    /// `ease`.
    pub fn name(self) -> String {
        match self {
            KeyField::Time => "time".into(),
            KeyField::Value(j) => format!("value[{j}]"),
            KeyField::InHandle => "in".into(),
            KeyField::OutHandle => "out".into(),
            KeyField::Tension => "tension".into(),
            KeyField::Continuity => "continuity".into(),
            KeyField::Bias => "bias".into(),
            KeyField::Ease => "ease".into(),
        }
    }
}

/// Why [`Track::try_new`] refused its keys: the key and field, and the rule broken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackError {
    /// No keys at all.
    NoKeys,
    /// `dim` is not 1 to 4.
    Dim(usize),
    /// A time, value component, handle offset or TCB parameter that is NaN or infinite.
    NotFinite {
        /// Which key.
        key: usize,
        /// Which of its fields.
        field: KeyField,
    },
    /// A key's time is not greater than the one before it.
    NotIncreasing {
        /// The later key.
        key: usize,
    },
    /// An in handle with `dt > 0`, or an out handle with `dt < 0`.
    HandleSide {
        /// Which key.
        key: usize,
        /// `InHandle` or `OutHandle`.
        field: KeyField,
    },
    /// A TCB parameter outside `[−1, 1]`.
    OutOfRange {
        /// Which key.
        key: usize,
        /// `Tension`, `Continuity` or `Bias`.
        field: KeyField,
    },
    /// An ease whose parameters break its rules: cubic-bezier `x1`, `x2` in `[0, 1]`,
    /// `steps` 1 to 2²⁰, accelerate/decelerate in `[0, 1]` with sum ≤ 1,
    /// `0 ≤ k1 ≤ k2 ≤ 1`, all finite.
    BadEase {
        /// Which key.
        key: usize,
    },
}

impl TrackError {
    /// The key the error is about, if one.
    pub fn key(&self) -> Option<usize> {
        match *self {
            TrackError::NoKeys | TrackError::Dim(_) => None,
            TrackError::NotFinite { key, .. }
            | TrackError::NotIncreasing { key }
            | TrackError::HandleSide { key, .. }
            | TrackError::OutOfRange { key, .. }
            | TrackError::BadEase { key } => Some(key),
        }
    }

    /// The field the error is about, if one.
    pub fn field(&self) -> Option<KeyField> {
        match *self {
            TrackError::NotFinite { field, .. }
            | TrackError::HandleSide { field, .. }
            | TrackError::OutOfRange { field, .. } => Some(field),
            TrackError::NotIncreasing { .. } => Some(KeyField::Time),
            TrackError::BadEase { .. } => Some(KeyField::Ease),
            TrackError::NoKeys | TrackError::Dim(_) => None,
        }
    }
}

impl fmt::Display for TrackError {
    /// `keys[3].time: must be greater than keys[2].time` and the like (no numbers are
    /// printed, which keeps float formatting out of the wasm).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = |key: usize, field: KeyField| format!("keys[{key}].{}", field.name());
        match *self {
            TrackError::NoKeys => write!(f, "keys: a track needs at least one key"),
            TrackError::Dim(d) => write!(f, "dim: must be 1 to 4, got {d}"),
            TrackError::NotFinite { key, field } => {
                write!(f, "{}: must be finite", at(key, field))
            }
            TrackError::NotIncreasing { key } => write!(
                f,
                "{}: must be greater than keys[{}].time",
                at(key, KeyField::Time),
                key.saturating_sub(1)
            ),
            TrackError::HandleSide { key, field } => {
                let rule = if field == KeyField::InHandle {
                    "its time offset must be at most 0"
                } else {
                    "its time offset must be at least 0"
                };
                write!(f, "{}: {rule}", at(key, field))
            }
            TrackError::OutOfRange { key, field } => {
                write!(f, "{}: must be in [-1, 1]", at(key, field))
            }
            TrackError::BadEase { key } => write!(
                f,
                "{}: parameters out of range (cubic-bezier x in [0, 1], steps 1 to 2^20, \
                 accelerate + decelerate at most 1, 0 <= k1 <= k2 <= 1)",
                at(key, KeyField::Ease)
            ),
        }
    }
}

impl std::error::Error for TrackError {}

/// An ease's parameters within their rules (those of [`Ease`]'s own reader).
fn ease_ok(e: &Ease) -> bool {
    let unit = |x: f64| (0.0..=1.0).contains(&x);
    match *e {
        Ease::CubicBezier { x1, y1, x2, y2 } => {
            unit(x1) && unit(x2) && y1.is_finite() && y2.is_finite()
        }
        Ease::Steps(n) => (1..=MAX_STEPS).contains(&n),
        Ease::Accelerate { a, d } => unit(a) && unit(d) && a + d <= 1.0,
        Ease::SineCruise { k1, k2 } => unit(k1) && unit(k2) && k1 <= k2,
        _ => true,
    }
}

/// The eases that are cubics `τ(s), e(s)` with control points `(0,0), (x1,y1), (x2,y2),
/// (1,1)`, as `(x1, y1, x2, y2)` (the forms `Ease::to_css` writes exactly).
fn ease_cubic(e: &Ease) -> Option<[f64; 4]> {
    const T: f64 = 1.0 / 3.0;
    match *e {
        Ease::Linear => Some([T, T, 2.0 * T, 2.0 * T]),
        Ease::Smoothstep => Some([T, 0.0, 2.0 * T, 1.0]),
        Ease::CubicBezier { x1, y1, x2, y2 } => Some([x1, y1, x2, y2]),
        Ease::Penner(Family::Quad, Mode::In) => Some([T, 0.0, 2.0 * T, T]),
        Ease::Penner(Family::Quad, Mode::Out) => Some([T, 2.0 * T, 2.0 * T, 1.0]),
        Ease::Penner(Family::Cubic, Mode::In) => Some([T, 0.0, 2.0 * T, 0.0]),
        Ease::Penner(Family::Cubic, Mode::Out) => Some([T, 1.0, 2.0 * T, 1.0]),
        _ => None,
    }
}

/// A track: keys, the stretches between them with every handle resolved, and the
/// extrapolation on either side. Built once ([`Track::new`], [`Track::try_new`]); after
/// that it cannot fail. `Send + Sync`, plain data.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    dim: usize,
    before: Extrapolation,
    after: Extrapolation,
    keys: Vec<Key>,
    times: Vec<f64>,
    /// `[in, out]` per key, as found and corrected.
    handles: Vec<[Found; 2]>,
    stretches: Vec<Stretch>,
    /// `v_last − v_first`, the shift of each cycle with offset.
    cycle_change: DVec4,
    /// The track's slope at its first and last key, from inside (0 where infinite).
    end_slopes: [DVec4; 2],
    scale: f64,
}

/// Where a time falls: on the keys (at local time `t`, `cycles` periods away, time-reversed
/// when `flip`), or beyond an end with constant or linear extrapolation.
#[derive(Clone, Copy, Debug)]
enum Place {
    Inside {
        t: f64,
        cycles: f64,
        flip: bool,
    },
    /// Before the first key, `dt = t − t_first < 0`; linear when `linear`.
    Before {
        dt: f64,
        linear: bool,
    },
    /// After the last key, `dt = t − t_last > 0`.
    After {
        dt: f64,
        linear: bool,
    },
}

/// `t − origin` as the exact pair `hi + lo` (Knuth's two-sum), and from it the cycle
/// index `k = ⌊(t − origin) / P⌋` and the phase `r = t − origin − kP ∈ [0, P]`, the phase
/// by a fused multiply-add so that `kP` is never rounded.
pub(crate) fn reduce(t: f64, origin: f64, period: f64) -> (f64, f64) {
    let b = -origin;
    let hi = t + b;
    let bb = hi - t;
    let lo = (t - (hi - bb)) + (b - bb);
    let mut k = (hi / period).floor();
    let mut r = (-k).mul_add(period, hi) + lo;
    if r < 0.0 {
        k -= 1.0;
        r += period;
    } else if r >= period {
        k += 1.0;
        r -= period;
    }
    (k, r.max(0.0).min(period))
}

/// Where sampling left off: the stretch, and its last `τ` and `s` (a warm start for the
/// next time solve).
#[derive(Clone, Copy, Debug)]
struct Cursor {
    stretch: usize,
    tau: f64,
    s: f64,
}

impl Track {
    /// The track through `keys`, `dim` components per value (1 to 4), extrapolated by
    /// `before` and `after`.
    ///
    /// Preconditions, which [`Track::try_new`] checks: at least one key, times finite and
    /// strictly increasing, values, handles and TCB parameters finite, TCB parameters in
    /// `[−1, 1]`, eases within their rules. Given handles on the wrong side of their key in
    /// time are moved onto the key's time (as Blender does), `dim` is taken into `1..=4`,
    /// and no keys count as one key `(0, 0)`; other broken preconditions give meaningless
    /// numbers, never a panic.
    pub fn new(dim: usize, keys: Vec<Key>, before: Extrapolation, after: Extrapolation) -> Track {
        let dim = dim.max(1).min(4);
        let mut keys = keys;
        if keys.is_empty() {
            keys.push(Key::new(0.0, [0.0; 4]));
        }
        // Components beyond dim are 0, in values and given handles alike.
        let mask = |v: &mut [f64; 4]| v[dim..].iter_mut().for_each(|x| *x = 0.0);
        for k in &mut keys {
            mask(&mut k.value);
            if let HandleMode::Free {
                in_handle,
                out_handle,
            }
            | HandleMode::Aligned {
                in_handle,
                out_handle,
            } = &mut k.handles
            {
                mask(&mut in_handle.dv);
                mask(&mut out_handle.dv);
            }
        }
        let n = keys.len();
        let cyclic = before.is_cyclic() || after.is_cyclic();
        let mut handles = handles::find(&keys, dim, cyclic);
        let times: Vec<f64> = keys.iter().map(|k| k.time).collect();
        let mut stretches = Vec::with_capacity(n - 1);
        for i in 0..n - 1 {
            let (left, right) = handles.split_at_mut(i + 1);
            let (out, inn) = (&mut left[i][1], &mut right[0][0]);
            stretches.push(build_stretch(&keys[i], &keys[i + 1], out, inn));
        }
        let value = |i: usize| DVec4::from_array(keys[i].value);
        let cycle_change = value(n - 1) - value(0);
        let finite = |d: DVec4| DVec4::select(d.is_finite_mask(), d, DVec4::ZERO);
        let end_slopes = match (stretches.first(), stretches.last()) {
            (Some(a), Some(b)) => [finite(a.jet(0.0).d), finite(b.jet(1.0).d)],
            _ => [DVec4::ZERO; 2],
        };
        let mut track = Track {
            dim,
            before,
            after,
            keys,
            times,
            handles,
            stretches,
            cycle_change,
            end_slopes,
            scale: 1.0,
        };
        track.scale = track.compute_scale();
        track
    }

    /// [`Track::new`] with its preconditions checked, or the first key and field that
    /// breaks one (in key order).
    pub fn try_new(
        dim: usize,
        keys: Vec<Key>,
        before: Extrapolation,
        after: Extrapolation,
    ) -> Result<Track, TrackError> {
        if keys.is_empty() {
            return Err(TrackError::NoKeys);
        }
        if !(1..=4).contains(&dim) {
            return Err(TrackError::Dim(dim));
        }
        for (i, k) in keys.iter().enumerate() {
            let not_finite = |field| Err(TrackError::NotFinite { key: i, field });
            if !k.time.is_finite() {
                return not_finite(KeyField::Time);
            }
            if i > 0 && k.time <= keys[i - 1].time {
                return Err(TrackError::NotIncreasing { key: i });
            }
            if let Some(j) = k.value[..dim].iter().position(|x| !x.is_finite()) {
                return not_finite(KeyField::Value(j));
            }
            match k.handles {
                HandleMode::Free {
                    in_handle,
                    out_handle,
                }
                | HandleMode::Aligned {
                    in_handle,
                    out_handle,
                } => {
                    for (h, field) in [
                        (in_handle, KeyField::InHandle),
                        (out_handle, KeyField::OutHandle),
                    ] {
                        if !h.dt.is_finite() || h.dv[..dim].iter().any(|x| !x.is_finite()) {
                            return not_finite(field);
                        }
                    }
                    if in_handle.dt > 0.0 {
                        let field = KeyField::InHandle;
                        return Err(TrackError::HandleSide { key: i, field });
                    }
                    if out_handle.dt < 0.0 {
                        let field = KeyField::OutHandle;
                        return Err(TrackError::HandleSide { key: i, field });
                    }
                }
                HandleMode::Tcb {
                    tension,
                    continuity,
                    bias,
                } => {
                    for (x, field) in [
                        (tension, KeyField::Tension),
                        (continuity, KeyField::Continuity),
                        (bias, KeyField::Bias),
                    ] {
                        if !x.is_finite() {
                            return not_finite(field);
                        }
                        if !(-1.0..=1.0).contains(&x) {
                            return Err(TrackError::OutOfRange { key: i, field });
                        }
                    }
                }
                _ => {}
            }
            if let Interpolation::Ease(e) = &k.interpolation {
                if !ease_ok(e) {
                    return Err(TrackError::BadEase { key: i });
                }
            }
        }
        Ok(Track::new(dim, keys, before, after))
    }

    /// Components per value, 1 to 4.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The keys as given (components beyond `dim` zeroed).
    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    /// The extrapolation before the first key.
    pub fn before(&self) -> Extrapolation {
        self.before
    }

    /// The extrapolation after the last key.
    pub fn after(&self) -> Extrapolation {
        self.after
    }

    /// The first key's time.
    pub fn start(&self) -> f64 {
        self.times[0]
    }

    /// The last key's time.
    pub fn end(&self) -> f64 {
        self.times[self.times.len() - 1]
    }

    /// `end − start`, the period of the cyclic extrapolations (mirror: half its period).
    pub fn period(&self) -> f64 {
        self.end() - self.start()
    }

    /// The scale against which [`Track::continuity`] judges jumps: the largest extent
    /// (max − min) of any component over the key values and the inner control values of
    /// the Bézier stretches; if that is 0, the largest magnitude of a key value; if that
    /// is 0, 1.
    pub fn value_scale(&self) -> f64 {
        self.scale
    }

    fn compute_scale(&self) -> f64 {
        let mut lo = DVec4::INFINITY;
        let mut hi = DVec4::NEG_INFINITY;
        let mut big = 0.0f64;
        for (i, k) in self.keys.iter().enumerate() {
            let v = DVec4::from_array(k.value);
            lo = lo.min(v);
            hi = hi.max(v);
            big = big.max(v.abs().max_element());
            if i + 1 < self.keys.len() && k.interpolation == Interpolation::Bezier {
                let b = DVec4::from_array(self.keys[i + 1].value);
                for p in [v + self.handles[i][1].dv, b + self.handles[i + 1][0].dv] {
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
        }
        let extent = (hi - lo).to_array()[..self.dim]
            .iter()
            .fold(0.0f64, |a, &b| a.max(b));
        if extent > 0.0 && extent.is_finite() {
            extent
        } else if big > 0.0 && big.is_finite() {
            big
        } else {
            1.0
        }
    }

    /// Where `t` falls (see [`Place`]).
    fn place(&self, t: f64) -> Place {
        let (first, last) = (self.start(), self.end());
        if t >= first && t <= last {
            return Place::Inside {
                t,
                cycles: 0.0,
                flip: false,
            };
        }
        let before = t < first;
        let mode = if before { self.before } else { self.after };
        let period = last - first;
        let linear = mode == Extrapolation::Linear;
        if period <= 0.0
            || period.is_nan()
            || matches!(mode, Extrapolation::Constant | Extrapolation::Linear)
        {
            return if before {
                Place::Before {
                    dt: t - first,
                    linear,
                }
            } else {
                Place::After {
                    dt: t - last,
                    linear,
                }
            };
        }
        let (k, r) = reduce(t, first, period);
        let flip = mode == Extrapolation::Mirror && k.rem_euclid(2.0) == 1.0;
        Place::Inside {
            t: if flip { last - r } else { first + r },
            cycles: if mode == Extrapolation::CycleOffset {
                k
            } else {
                0.0
            },
            flip,
        }
    }

    /// The stretch that holds local time `t`: `tᵢ ≤ t < tᵢ₊₁`, the last one up to and
    /// including the last key, the first one before the first key.
    fn locate(&self, t: f64) -> usize {
        let j = self.times.partition_point(|&x| x <= t);
        j.saturating_sub(1)
            .min(self.stretches.len().saturating_sub(1))
    }

    /// [`Track::locate`], starting from the stretch `hint`: that one or the next, or a
    /// galloping search forward from it (steps 1, 2, 4, … then a binary search within the
    /// last step), so a walk through the stretches in order costs `O(log gap)` per time,
    /// not `O(log n)`. Times before the hint get the plain binary search.
    #[inline]
    fn locate_from(&self, hint: usize, t: f64) -> usize {
        let m = self.stretches.len();
        let times = &self.times;
        if hint >= m || times[hint] > t || t.is_nan() {
            return self.locate(t);
        }
        if hint + 1 == m || t < times[hint + 1] {
            return hint;
        }
        // times[hint + 1] ≤ t: gallop over the stretch starts.
        let (mut lo, mut step) = (hint + 1, 1);
        while lo + step < m && times[lo + step] <= t {
            lo += step;
            step *= 2;
        }
        // The answer is in [lo, min(lo + step, m)).
        let hi = (lo + step).min(m);
        lo + times[lo..hi].partition_point(|&x| x <= t) - 1
    }

    /// The value at local time `t`, in the stretch found from the cursor.
    #[inline]
    fn value_local(&self, t: f64, cur: &mut Cursor) -> DVec4 {
        let Some(_) = self.stretches.first() else {
            return DVec4::from_array(self.keys[0].value);
        };
        let i = self.locate_from(cur.stretch, t);
        let st = &self.stretches[i];
        if t >= self.times[i + 1] {
            cur.stretch = i;
            return st.end;
        }
        let tau = st.tau(t);
        let v = match &st.shape {
            Shape::Poly => st.cubic(tau),
            Shape::Bezier => {
                let [a, b, c] = st.x;
                let guess = if i == cur.stretch && cur.tau.is_finite() {
                    // The inverse function's Taylor step from the last solution,
                    // Δs = Δτ/τ′ − τ″Δτ²/(2τ′³): off by O(Δτ³), so that one Newton step
                    // (whose bound then accepts it unevaluated) finishes the solve.
                    let s = cur.s;
                    let d = (3.0 * a * s + 2.0 * b) * s + c;
                    let d2 = 6.0 * a * s + 2.0 * b;
                    let dt = tau - cur.tau;
                    if d > 0.0 {
                        let r = 1.0 / d;
                        let step = dt * r;
                        s + step - 0.5 * d2 * step * step * r
                    } else {
                        tau
                    }
                } else {
                    tau
                };
                let s = stretch::solve(&st.x, tau, guess);
                (cur.tau, cur.s) = (tau, s);
                st.cubic(s)
            }
            Shape::Ease(e) => st.c[0] + st.c[1] * e.eval(tau),
        };
        if i != cur.stretch {
            cur.stretch = i;
            if !matches!(st.shape, Shape::Bezier) {
                cur.tau = f64::NAN;
            }
        }
        v
    }

    fn value_cursor(&self, t: f64, cur: &mut Cursor) -> DVec4 {
        let n = self.keys.len();
        if n == 1 {
            return DVec4::from_array(self.keys[0].value);
        }
        match self.place(t) {
            Place::Inside { t, cycles, .. } => {
                let v = self.value_local(t, cur);
                if cycles != 0.0 {
                    v + cycles * self.cycle_change
                } else {
                    v
                }
            }
            Place::Before { dt, linear } => {
                let v = DVec4::from_array(self.keys[0].value);
                if linear {
                    v + self.end_slopes[0] * dt
                } else {
                    v
                }
            }
            Place::After { dt, linear } => {
                let v = DVec4::from_array(self.keys[n - 1].value);
                if linear {
                    v + self.end_slopes[1] * dt
                } else {
                    v
                }
            }
        }
    }

    fn new_cursor() -> Cursor {
        Cursor {
            stretch: 0,
            tau: f64::NAN,
            s: 0.0,
        }
    }

    /// The value at time `t` (components from `dim` on are 0).
    pub fn value_at(&self, t: f64) -> [f64; 4] {
        self.value_cursor(t, &mut Self::new_cursor()).to_array()
    }

    /// Value, first and second derivative at `t`, with respect to time.
    fn jet(&self, t: f64) -> stretch::Jet {
        let n = self.keys.len();
        let flat = |v: DVec4, d: DVec4| stretch::Jet {
            v,
            d,
            d2: DVec4::ZERO,
        };
        if n == 1 {
            return flat(DVec4::from_array(self.keys[0].value), DVec4::ZERO);
        }
        match self.place(t) {
            Place::Inside { t, cycles, flip } => {
                let Some(_) = self.stretches.first() else {
                    return flat(DVec4::from_array(self.keys[0].value), DVec4::ZERO);
                };
                let i = self.locate(t);
                let st = &self.stretches[i];
                let mut j = st.jet(st.tau(t));
                if t >= self.times[i + 1] {
                    j.v = st.end;
                }
                j.v += cycles * self.cycle_change;
                if flip {
                    j.d = -j.d;
                }
                j
            }
            Place::Before { dt, linear } => {
                let v = DVec4::from_array(self.keys[0].value);
                let m = if linear {
                    self.end_slopes[0]
                } else {
                    DVec4::ZERO
                };
                flat(v + m * dt, m)
            }
            Place::After { dt, linear } => {
                let v = DVec4::from_array(self.keys[n - 1].value);
                let m = if linear {
                    self.end_slopes[1]
                } else {
                    DVec4::ZERO
                };
                flat(v + m * dt, m)
            }
        }
    }

    /// `dv/dt` at `t`. Exact for every shape but at a key whose handle has zero length in
    /// time, where it is the one-sided limit: finite when the handle's value offset is 0
    /// too, ±∞ otherwise (a vertical tangent).
    pub fn deriv(&self, t: f64) -> [f64; 4] {
        self.jet(t).d.to_array()
    }

    /// `d²v/dt²` at `t`. Exact for cubic stretches (±∞ at a zero-length handle, where the
    /// curvature is unbounded); for an ease stretch from a difference of the ease's exact
    /// derivative (see [`stretch::ease_second`]), about 1e-9 relative.
    pub fn deriv2(&self, t: f64) -> [f64; 4] {
        self.jet(t).d2.to_array()
    }

    /// `count` values at evenly spaced times from `t0` to `t1` (both included; `t1` exactly;
    /// one value, at `t0`, for `count = 1`), `dim` numbers each, appended to `out`. The
    /// stretches are walked in order, each time solve starting from the last one's answer,
    /// so a sample costs no search.
    pub fn sample_into(&self, t0: f64, t1: f64, count: usize, out: &mut Vec<f64>) {
        let dim = self.dim;
        out.reserve(count * dim);
        let step = if count > 1 {
            (t1 - t0) / (count - 1) as f64
        } else {
            0.0
        };
        let mut cur = Self::new_cursor();
        for k in 0..count {
            let t = if k + 1 == count && count > 1 {
                t1
            } else {
                t0 + step * k as f64
            };
            let v = self.value_cursor(t, &mut cur);
            match dim {
                1 => out.push(v.x),
                _ => out.extend_from_slice(&v.to_array()[..dim]),
            }
        }
    }

    /// [`Track::sample_into`] into a new vector.
    pub fn sample(&self, t0: f64, t1: f64, count: usize) -> Vec<f64> {
        let mut out = Vec::new();
        self.sample_into(t0, t1, count, &mut out);
        out
    }

    /// Every key with its handles as found and corrected.
    pub fn resolved_keys(&self) -> Vec<ResolvedKey> {
        self.keys
            .iter()
            .zip(&self.handles)
            .map(|(k, h)| ResolvedKey {
                time: k.time,
                value: k.value,
                interpolation: k.interpolation,
                in_handle: h[0].to_handle(),
                out_handle: h[1].to_handle(),
            })
            .collect()
    }

    /// Each stretch as a cubic Bézier in (time, value) (see [`BezierStretch`] for which are
    /// exact).
    pub fn to_bezier(&self) -> Vec<BezierStretch> {
        (0..self.stretches.len())
            .map(|i| {
                let (k0, k1) = (&self.keys[i], &self.keys[i + 1]);
                let (t0, t1) = (k0.time, k1.time);
                let dt = t1 - t0;
                let (a, b) = (DVec4::from_array(k0.value), DVec4::from_array(k1.value));
                let unit = |x: [f64; 4], y: [f64; 4], exact: bool| BezierStretch {
                    times: x.map(|x| t0 + dt * x),
                    values: y.map(|y| (a + (b - a) * y).to_array()),
                    exact,
                };
                const T: f64 = 1.0 / 3.0;
                let thirds = [0.0, T, 2.0 * T, 1.0];
                match k0.interpolation {
                    Interpolation::Hold => BezierStretch {
                        times: thirds.map(|x| t0 + dt * x),
                        values: [a.to_array(); 4],
                        exact: true,
                    },
                    Interpolation::Linear => unit(thirds, thirds, true),
                    Interpolation::Bezier => {
                        let (out, inn) = (self.handles[i][1], self.handles[i + 1][0]);
                        BezierStretch {
                            times: [t0, t0 + out.dt, t1 + inn.dt, t1],
                            values: [a, a + out.dv, b + inn.dv, b].map(|v| v.to_array()),
                            exact: true,
                        }
                    }
                    Interpolation::Ease(e) => match ease_cubic(&e) {
                        Some([x1, y1, x2, y2]) => {
                            unit([0.0, x1, x2, 1.0], [0.0, y1, y2, 1.0], true)
                        }
                        None => {
                            let (d0, d1) = (e.eval_dual(0.0).d, e.eval_dual(1.0).d);
                            unit(thirds, [0.0, d0 * T, 1.0 - d1 * T, 1.0], false)
                        }
                    },
                }
            })
            .collect()
    }
}

/// The stretch from `k0` to `k1`, correcting the handles that meet in it.
fn build_stretch(k0: &Key, k1: &Key, out: &mut Found, inn: &mut Found) -> Stretch {
    let (t0, dt) = (k0.time, k1.time - k0.time);
    let (a, b) = (DVec4::from_array(k0.value), DVec4::from_array(k1.value));
    handles::correct(out, inn, dt);
    let z = DVec4::ZERO;
    let mut st = Stretch {
        shape: Shape::Poly,
        t0,
        inv_dt: 1.0 / dt,
        x: [0.0; 3],
        c: [a, z, z, z],
        end: b,
        end_ds: z,
        end_dx: 1.0,
    };
    match k0.interpolation {
        Interpolation::Hold => {}
        Interpolation::Linear => {
            st.c[1] = b - a;
            st.end_ds = b - a;
        }
        Interpolation::Ease(e) => {
            st.shape = Shape::Ease(e);
            st.c[1] = b - a;
        }
        Interpolation::Bezier => {
            st.c = stretch::value_cubic(a, out.dv, (b - a) + inn.dv, b - a);
            // v′(1) = 3(y₃ − y₂) = −3·in.dv.
            st.end_ds = -3.0 * inn.dv;
            if !(out.third && inn.third) {
                st.shape = Shape::Bezier;
                let x1 = (out.dt / dt).max(0.0).min(1.0);
                let x2 = (1.0 + inn.dt / dt).max(x1).min(1.0);
                st.x = stretch::time_cubic(x1, x2);
                st.end_dx = 3.0 * (1.0 - x2);
            }
        }
    }
    st
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Continuity;

    mod pchip {
        include!("../tests/reference/pchip.rs");
    }

    fn scalar_track(keys: Vec<Key>, before: Extrapolation, after: Extrapolation) -> Track {
        Track::try_new(1, keys, before, after).unwrap()
    }

    fn constant(keys: Vec<Key>) -> Track {
        scalar_track(keys, Extrapolation::Constant, Extrapolation::Constant)
    }

    fn v(t: &Track, time: f64) -> f64 {
        t.value_at(time)[0]
    }

    fn d(t: &Track, time: f64) -> f64 {
        t.deriv(time)[0]
    }

    /// Keys at uneven times with an extremum, a flat stretch and sign changes.
    const KEYS: [(f64, f64); 7] = [
        (0.0, 0.0),
        (0.7, 2.0),
        (1.0, 5.0),
        (2.5, 5.0),
        (3.1, -1.0),
        (4.0, 0.5),
        (6.0, 3.0),
    ];

    fn keyed(mode: HandleMode) -> Vec<Key> {
        KEYS.iter()
            .map(|&(t, x)| Key::scalar(t, x).with_handles(mode))
            .collect()
    }

    /// The value at time `t` of the Bézier with control points `p` in (time, value), by a
    /// bisection on de Casteljau's time coordinate (monotone) and de Casteljau's value:
    /// independent of the track's power forms and Newton solve.
    fn de_casteljau(p: [[f64; 2]; 4], t: f64) -> f64 {
        let at = |s: f64, c: usize| {
            let l = |a: f64, b: f64| a + (b - a) * s;
            let q = [
                l(p[0][c], p[1][c]),
                l(p[1][c], p[2][c]),
                l(p[2][c], p[3][c]),
            ];
            let r = [l(q[0], q[1]), l(q[1], q[2])];
            l(r[0], r[1])
        };
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if at(m, 0) < t {
                lo = m;
            } else {
                hi = m;
            }
        }
        at(0.5 * (lo + hi), 1)
    }

    #[test]
    fn one_key_is_constant_everywhere() {
        for mode in [
            Extrapolation::Constant,
            Extrapolation::Linear,
            Extrapolation::Cycle,
            Extrapolation::CycleOffset,
            Extrapolation::Mirror,
        ] {
            let t =
                Track::try_new(2, vec![Key::new(1.0, [3.0, -2.0, 0.0, 0.0])], mode, mode).unwrap();
            for time in [-1e9, -1.0, 0.0, 1.0, 1.5, 1e9, f64::NAN] {
                assert_eq!(t.value_at(time), [3.0, -2.0, 0.0, 0.0], "{mode:?} {time}");
                assert_eq!(t.deriv(time), [0.0; 4]);
                assert_eq!(t.deriv2(time), [0.0; 4]);
            }
            assert_eq!(t.sample(0.0, 2.0, 3), vec![3.0, -2.0, 3.0, -2.0, 3.0, -2.0]);
            let r = t.range(-5.0, 5.0);
            assert_eq!(
                (r.min, r.max),
                ([3.0, -2.0, 0.0, 0.0], [3.0, -2.0, 0.0, 0.0])
            );
            assert!(t.overshoot().is_empty() && t.to_bezier().is_empty());
            let c = t.continuity();
            assert_eq!(c.len(), 1);
            assert_eq!(c[0].class, Continuity::C2);
            assert_eq!(t.resolved_keys()[0].value, [3.0, -2.0, 0.0, 0.0]);
        }
        // An empty key list is an error for try_new, a single (0, 0) key for new.
        assert_eq!(
            Track::try_new(1, vec![], Extrapolation::Constant, Extrapolation::Constant),
            Err(TrackError::NoKeys)
        );
        let t = Track::new(1, vec![], Extrapolation::Cycle, Extrapolation::Linear);
        assert_eq!(t.value_at(4.0), [0.0; 4]);
    }

    #[test]
    fn two_keys_and_equal_values() {
        // Two keys: every slope mode but clamped gives the straight line; clamped is flat
        // at both ends (smoothstep in time).
        for mode in [
            HandleMode::Auto,
            HandleMode::Monotone,
            HandleMode::Vector,
            HandleMode::Tcb {
                tension: 0.0,
                continuity: 0.0,
                bias: 0.0,
            },
        ] {
            let t = constant(vec![
                Key::scalar(1.0, 2.0).with_handles(mode),
                Key::scalar(3.0, 6.0).with_handles(mode),
            ]);
            for k in 0..=20 {
                let time = 1.0 + k as f64 * 0.1;
                assert!(
                    (v(&t, time) - (2.0 + 2.0 * (time - 1.0))).abs() < 1e-14,
                    "{mode:?}"
                );
                assert!((d(&t, time) - 2.0).abs() < 1e-13, "{mode:?}");
            }
        }
        let t = constant(vec![Key::scalar(1.0, 2.0), Key::scalar(3.0, 6.0)]);
        for k in 0..=20 {
            let tau = k as f64 / 20.0;
            let want = 2.0 + 4.0 * (3.0 * tau * tau - 2.0 * tau * tau * tau);
            assert!((v(&t, 1.0 + 2.0 * tau) - want).abs() < 1e-14);
        }
        // Equal values: every mode is flat.
        for mode in [
            HandleMode::Auto,
            HandleMode::AutoClamped,
            HandleMode::Monotone,
            HandleMode::Vector,
            HandleMode::Tcb {
                tension: 0.3,
                continuity: -0.2,
                bias: 0.5,
            },
        ] {
            let keys = [0.0, 0.5, 2.0, 2.1]
                .map(|time| Key::scalar(time, 7.0).with_handles(mode))
                .to_vec();
            let t = constant(keys);
            for k in 0..=50 {
                assert_eq!(v(&t, -1.0 + k as f64 * 0.07), 7.0, "{mode:?}");
            }
            assert!(t
                .overshoot()
                .iter()
                .all(|o| o.above == [0.0; 4] && o.below == [0.0; 4]));
        }
    }

    #[test]
    fn hold_linear_and_ease_stretches() {
        let smooth = Ease::Smoothstep;
        let t = constant(vec![
            Key::scalar(0.0, 1.0).with_interpolation(Interpolation::Hold),
            Key::scalar(2.0, 3.0).with_interpolation(Interpolation::Linear),
            Key::scalar(3.0, -1.0).with_interpolation(Interpolation::Ease(smooth)),
            Key::scalar(5.0, 4.0),
        ]);
        // Hold: the key's value up to the next key's time, exclusive.
        for k in 0..200 {
            assert_eq!(v(&t, k as f64 * 0.01), 1.0);
            assert_eq!(d(&t, k as f64 * 0.01), 0.0);
        }
        assert_eq!(v(&t, 2.0 - 1e-15), 1.0);
        assert_eq!(v(&t, 2.0), 3.0);
        // Linear and ease.
        for k in 0..=100 {
            let tau = k as f64 / 100.0;
            let lin = v(&t, 2.0 + tau);
            assert!((lin - (3.0 - 4.0 * tau)).abs() < 1e-14);
            let e = v(&t, 3.0 + 2.0 * tau);
            assert!((e - (-1.0 + 5.0 * smooth.eval(tau))).abs() < 1e-14);
            let de = d(&t, 3.0 + 2.0 * tau);
            assert!((de - 5.0 * 6.0 * tau * (1.0 - tau) / 2.0).abs() < 1e-13);
        }
        assert_eq!(v(&t, 5.0), 4.0);
        let c = t.continuity();
        assert_eq!(c[1].class, Continuity::None);
        assert!((c[1].value_jump - 2.0).abs() < 1e-15);
        assert_eq!(c[2].class, Continuity::C0);
        // Smoothstep ends flat, as the constant extrapolation, but curved (e″(1) = −6).
        assert_eq!(c[3].class, Continuity::C1);
    }

    #[test]
    fn bezier_stretches_match_de_casteljau() {
        let h = |dt: f64, dv: f64| Handle::scalar(dt, dv);
        let keys = vec![
            Key::scalar(0.0, 0.0).with_handles(HandleMode::Free {
                in_handle: h(-0.2, 0.0),
                out_handle: h(0.9, 3.0),
            }),
            Key::scalar(1.5, 2.0).with_handles(HandleMode::Free {
                in_handle: h(-0.1, 1.5),
                out_handle: h(0.0, 0.0),
            }),
            Key::scalar(2.0, -1.0).with_handles(HandleMode::Free {
                in_handle: h(-0.5, 0.0),
                out_handle: h(1.2, -4.0),
            }),
            Key::scalar(3.0, 1.0).with_handles(HandleMode::Free {
                in_handle: h(0.0, 2.0),
                out_handle: h(0.3, 0.0),
            }),
        ];
        let t = constant(keys.clone());
        let bez = t.to_bezier();
        assert!(bez.iter().all(|b| b.exact));
        for (i, b) in bez.iter().enumerate() {
            let p = b.points(0);
            for k in 0..=200 {
                let time = p[0][0] + (p[3][0] - p[0][0]) * k as f64 / 200.0;
                let want = match k {
                    0 => p[0][1],
                    200 => p[3][1],
                    _ => de_casteljau(p, time),
                };
                let got = v(&t, time);
                // The reference's own error: the slope times the rounding of its time.
                let tol = 1e-12 + d(&t, time).abs() * 4.0 * f64::EPSILON * time.abs();
                assert!(
                    (got - want).abs() < tol,
                    "stretch {i} at {time}: {got} vs {want}"
                );
            }
        }
        // The control points are the keys and the handles as given (these fit).
        assert_eq!(
            bez[0].points(0),
            [[0.0, 0.0], [0.9, 3.0], [1.4, 3.5], [1.5, 2.0]]
        );
        // Stretch 2's handles reach 1.2 + 0 ≤ 1.0? No: 1.2 > 1.0, so both are scaled by
        // 1/1.2, directions kept.
        let r = t.resolved_keys();
        assert!((r[2].out_handle.dt - 1.0).abs() < 1e-15);
        assert!((r[2].out_handle.dv[0] - -4.0 / 1.2).abs() < 1e-14);
        assert_eq!(r[3].in_handle.dt, 0.0);
        assert!((r[3].in_handle.dv[0] - 2.0 / 1.2).abs() < 1e-14);
        // A vertical tangent (zero dt, nonzero dv) at key 3 from the left: its in handle
        // points up, so the track comes down into the key.
        assert_eq!(d(&t, 3.0), f64::NEG_INFINITY);
        assert!(d(&t, 3.0 - 1e-9) < -1e3);
        // Derivatives against differences of the value, inside every stretch.
        for k in 1..300 {
            let time = k as f64 * 0.01;
            if [1.5, 2.0].iter().any(|kt| (time - kt).abs() < 0.02) {
                continue;
            }
            let hh = 1e-6;
            let fd = (v(&t, time + hh) - v(&t, time - hh)) / (2.0 * hh);
            let got = d(&t, time);
            assert!(
                (got - fd).abs() < 1e-5 * (1.0 + got.abs()),
                "{time}: {got} vs {fd}"
            );
            let fd2 = (d(&t, time + hh) - d(&t, time - hh)) / (2.0 * hh);
            let got2 = t.deriv2(time)[0];
            assert!(
                (got2 - fd2).abs() < 1e-4 * (1.0 + got2.abs()),
                "{time}: {got2} vs {fd2}"
            );
        }
    }

    #[test]
    fn handle_correction_keeps_time_monotone() {
        // Out and in handles each shorter than the stretch but together longer: Blender
        // would keep them (each ≤ Δt); the joint rule scales both by Δt / (out − in).
        let h = |dt: f64, dv: f64| Handle::scalar(dt, dv);
        let keys = vec![
            Key::scalar(0.0, 0.0).with_handles(HandleMode::Free {
                in_handle: h(0.0, 0.0),
                out_handle: h(0.8, 1.0),
            }),
            Key::scalar(1.0, 1.0).with_handles(HandleMode::Free {
                in_handle: h(-0.7, 0.5),
                out_handle: h(0.0, 0.0),
            }),
        ];
        let t = constant(keys);
        let r = t.resolved_keys();
        let k = 1.0 / 1.5;
        assert!((r[0].out_handle.dt - 0.8 * k).abs() < 1e-15);
        assert!((r[0].out_handle.dv[0] - 1.0 * k).abs() < 1e-15);
        assert!((r[1].in_handle.dt - -0.7 * k).abs() < 1e-15);
        assert!((r[1].in_handle.dv[0] - 0.5 * k).abs() < 1e-15);
        // The time cubic is increasing: sampled times of the control polygon's curve rise.
        let p = t.to_bezier()[0].points(0);
        let x = |s: f64| {
            let u = 1.0 - s;
            u * u * u * p[0][0]
                + 3.0 * u * u * s * p[1][0]
                + 3.0 * u * s * s * p[2][0]
                + s * s * s * p[3][0]
        };
        for i in 0..1000 {
            assert!(x((i + 1) as f64 / 1000.0) > x(i as f64 / 1000.0));
        }
    }

    #[test]
    fn auto_is_bessels_tangent() {
        let t = constant(keyed(HandleMode::Auto));
        let r = t.resolved_keys();
        for i in 1..KEYS.len() - 1 {
            // The slope of the parabola through the three keys at the middle one, from the
            // derivatives of its Lagrange basis.
            let [(x0, y0), (x1, y1), (x2, y2)] = [KEYS[i - 1], KEYS[i], KEYS[i + 1]];
            let l0 = (x1 - x2) / ((x0 - x1) * (x0 - x2));
            let l1 = (2.0 * x1 - x0 - x2) / ((x1 - x0) * (x1 - x2));
            let l2 = (x1 - x0) / ((x2 - x0) * (x2 - x1));
            let m = y0 * l0 + y1 * l1 + y2 * l2;
            assert!(
                (d(&t, x1) - m).abs() < 1e-12,
                "key {i}: {} vs {m}",
                d(&t, x1)
            );
            assert!(
                (d(&t, x1 - 1e-300) - m).abs() < 1e-12,
                "key {i} from the left"
            );
            let (h0, h1) = (x1 - x0, x2 - x1);
            assert!((r[i].in_handle.dt + h0 / 3.0).abs() < 1e-15);
            assert!((r[i].out_handle.dt - h1 / 3.0).abs() < 1e-15);
            assert!((r[i].out_handle.dv[0] - m * h1 / 3.0).abs() < 1e-12);
        }
        // Ends: the secant slope of the end stretch.
        let (a, b) = (KEYS[0], KEYS[1]);
        assert!((d(&t, 0.0) - (b.1 - a.1) / (b.0 - a.0)).abs() < 1e-12);
        let (a, b) = (KEYS[5], KEYS[6]);
        assert!((d(&t, 6.0) - (b.1 - a.1) / (b.0 - a.0)).abs() < 1e-12);
        // Each stretch is the cubic Hermite of its end slopes, in time.
        for i in 0..KEYS.len() - 1 {
            let [(x0, y0), (x1, y1)] = [KEYS[i], KEYS[i + 1]];
            let (m0, m1) = (d(&t, x0), d(&t, x1 - 1e-300));
            let m1 = if i + 2 == KEYS.len() { d(&t, x1) } else { m1 };
            let h = x1 - x0;
            for k in 0..=10 {
                let s = k as f64 / 10.0;
                let hermite = (2.0 * s * s * s - 3.0 * s * s + 1.0) * y0
                    + (s * s * s - 2.0 * s * s + s) * h * m0
                    + (-2.0 * s * s * s + 3.0 * s * s) * y1
                    + (s * s * s - s * s) * h * m1;
                assert!((v(&t, x0 + s * h) - hermite).abs() < 1e-12, "{i} {s}");
            }
        }
        let c = t.continuity();
        assert!(c[1..6].iter().all(|j| j.class >= Continuity::C1), "{c:?}");
    }

    #[test]
    fn auto_clamped_flattens_extrema_and_limits_slopes() {
        let t = constant(keyed(HandleMode::AutoClamped));
        for i in 1..KEYS.len() - 1 {
            let [(x0, y0), (x1, y1), (x2, y2)] = [KEYS[i - 1], KEYS[i], KEYS[i + 1]];
            let (s0, s1) = ((y1 - y0) / (x1 - x0), (y2 - y1) / (x2 - x1));
            let bessel = (s0 * (x2 - x1) + s1 * (x1 - x0)) / (x2 - x0);
            let want = if s0 * s1 <= 0.0 {
                0.0
            } else {
                bessel.signum() * bessel.abs().min(3.0 * s0.abs().min(s1.abs()))
            };
            assert!((d(&t, x1) - want).abs() < 1e-12, "key {i}");
        }
        // Flat at the ends.
        assert_eq!(d(&t, 0.0), 0.0);
        assert_eq!(d(&t, 6.0), 0.0);
        // Key 1 (0 → 2 → 5, slopes 2.857 and 10): Bessel 7.5 is under 3·2.857, kept; a key
        // between a gentle and a steep stretch is limited.
        let steep = constant(vec![
            Key::scalar(0.0, 0.0),
            Key::scalar(1.0, 0.1),
            Key::scalar(1.1, 10.0),
        ]);
        assert!((d(&steep, 1.0) - 0.3).abs() < 1e-14);
        for o in t.overshoot().iter().chain(steep.overshoot().iter()) {
            assert_eq!((o.above, o.below), ([0.0; 4], [0.0; 4]));
        }
    }

    #[test]
    fn monotone_matches_scipy_pchip() {
        for case in pchip::CASES {
            let (name, x, y) = (case.name, case.times, case.values);
            let (ts, vs, ds) = (case.at, case.value, case.deriv);
            let keys = x
                .iter()
                .zip(y)
                .map(|(&t, &v)| Key::scalar(t, v).with_handles(HandleMode::Monotone))
                .collect();
            let t = constant(keys);
            let scale = y.iter().fold(1.0f64, |a, b| a.max(b.abs()));
            for k in 0..ts.len() {
                let (got, want) = (v(&t, ts[k]), vs[k]);
                assert!(
                    (got - want).abs() <= 1e-12 * scale,
                    "{name} value at {}: {got} vs {want}",
                    ts[k]
                );
                let (got, want) = (d(&t, ts[k]), ds[k]);
                let dscale = scale / (x[x.len() - 1] - x[0]) * x.len() as f64;
                assert!(
                    (got - want).abs() <= 1e-12 * dscale.max(want.abs()),
                    "{name} slope at {}: {got} vs {want}",
                    ts[k]
                );
            }
            for o in t.overshoot() {
                assert_eq!((o.above, o.below), ([0.0; 4], [0.0; 4]), "{name}");
            }
        }
    }

    /// Kochanek–Bartels' tangents written as in their paper: source TSᵢ (outgoing) and
    /// destination TDᵢ (incoming), in value per stretch, with the adjustment for uneven
    /// spacing, then divided by the stretch's length.
    fn kb_slopes(p: [(f64, f64); 3], tcb: (f64, f64, f64)) -> (f64, f64) {
        let (t, c, b) = tcb;
        let [(x0, y0), (x1, y1), (x2, y2)] = p;
        let (n0, n1) = (x1 - x0, x2 - x1);
        let ts = (1.0 - t) * (1.0 + c) * (1.0 + b) / 2.0 * (y1 - y0)
            + (1.0 - t) * (1.0 - c) * (1.0 - b) / 2.0 * (y2 - y1);
        let td = (1.0 - t) * (1.0 - c) * (1.0 + b) / 2.0 * (y1 - y0)
            + (1.0 - t) * (1.0 + c) * (1.0 - b) / 2.0 * (y2 - y1);
        let ts = ts * 2.0 * n1 / (n0 + n1);
        let td = td * 2.0 * n0 / (n0 + n1);
        (td / n0, ts / n1)
    }

    #[test]
    fn tcb_matches_kochanek_bartels() {
        for tcb in [
            (0.0, 0.0, 0.0),
            (0.5, 0.0, 0.0),
            (-0.3, 0.4, -0.6),
            (0.2, -1.0, 1.0),
        ] {
            let mode = HandleMode::Tcb {
                tension: tcb.0,
                continuity: tcb.1,
                bias: tcb.2,
            };
            let t = constant(keyed(mode));
            for i in 0..KEYS.len() {
                // An end key sees a phantom key reflected through it.
                let p = if i == 0 {
                    let (a, b) = (KEYS[0], KEYS[1]);
                    [(2.0 * a.0 - b.0, 2.0 * a.1 - b.1), a, b]
                } else if i + 1 == KEYS.len() {
                    let (a, b) = (KEYS[i - 1], KEYS[i]);
                    [a, b, (2.0 * b.0 - a.0, 2.0 * b.1 - a.1)]
                } else {
                    [KEYS[i - 1], KEYS[i], KEYS[i + 1]]
                };
                let (m_in, m_out) = kb_slopes(p, tcb);
                let x = KEYS[i].0;
                if i + 1 < KEYS.len() {
                    assert!((d(&t, x) - m_out).abs() < 1e-12, "{tcb:?} key {i} out");
                }
                if i > 0 {
                    let left = t.stretches[i - 1].jet(1.0).d.x;
                    assert!((left - m_in).abs() < 1e-12, "{tcb:?} key {i} in");
                }
            }
            // C1 where the in and out slopes agree (always, for continuity 0), else C0.
            let c = t.continuity();
            for i in 1..KEYS.len() - 1 {
                let (m_in, m_out) = kb_slopes([KEYS[i - 1], KEYS[i], KEYS[i + 1]], tcb);
                let want = if (m_in - m_out).abs() > 1e-9 {
                    Continuity::C0
                } else {
                    Continuity::C1
                };
                assert_eq!(c[i].class.min(Continuity::C1), want, "{tcb:?} key {i}");
                if tcb.1 == 0.0 {
                    assert_eq!(want, Continuity::C1);
                }
            }
        }
    }

    #[test]
    fn vector_and_aligned_act_on_the_whole_vector() {
        let k = |t: f64, v: [f64; 4], m: HandleMode| Key::new(t, v).with_handles(m);
        let t = Track::try_new(
            3,
            vec![
                k(0.0, [0.0, 0.0, 0.0, 9.0], HandleMode::Vector),
                k(1.0, [3.0, 1.0, -2.0, 9.0], HandleMode::Vector),
                k(3.0, [0.0, 5.0, 1.0, 9.0], HandleMode::Vector),
            ],
            Extrapolation::Constant,
            Extrapolation::Constant,
        )
        .unwrap();
        // Straight lines between vector keys; the 4th component is beyond dim: 0.
        for i in 0..=30 {
            let time = i as f64 * 0.1;
            let want: [f64; 4] = if time <= 1.0 {
                [3.0 * time, time, -2.0 * time, 0.0]
            } else {
                let s = (time - 1.0) / 2.0;
                [3.0 - 3.0 * s, 1.0 + 4.0 * s, -2.0 + 3.0 * s, 0.0]
            };
            let got = t.value_at(time);
            for j in 0..4 {
                assert!(
                    (got[j] - want[j]).abs() < 1e-14,
                    "{time}: {got:?} vs {want:?}"
                );
            }
        }
        let r = t.resolved_keys();
        assert_eq!(r[1].in_handle.dt, -1.0 / 3.0);
        assert_eq!(r[1].out_handle.dv, [-1.0, 4.0 / 3.0, 1.0, 0.0]);
        // Aligned: the in handle is turned opposite to the out handle, its length kept, in
        // (time, value) space over the track's components.
        let out_handle = Handle::new(0.4, [0.3, 0.0, 1.2, 5.0]);
        let in_handle = Handle::new(-0.2, [0.0, 0.6, 0.0, 0.0]);
        let t = Track::try_new(
            3,
            vec![
                k(0.0, [0.0; 4], HandleMode::Vector),
                k(
                    1.0,
                    [1.0; 4],
                    HandleMode::Aligned {
                        in_handle,
                        out_handle,
                    },
                ),
                k(2.0, [0.0; 4], HandleMode::Vector),
            ],
            Extrapolation::Constant,
            Extrapolation::Constant,
        )
        .unwrap();
        let r = t.resolved_keys();
        let len = |h: &Handle| (h.dt * h.dt + h.dv[..3].iter().map(|x| x * x).sum::<f64>()).sqrt();
        let (a, b) = (r[1].in_handle, r[1].out_handle);
        assert!((len(&a) - (0.04f64 + 0.36).sqrt()).abs() < 1e-15);
        let k = len(&a) / len(&b);
        assert!((a.dt + b.dt * k).abs() < 1e-15);
        for j in 0..3 {
            assert!((a.dv[j] + b.dv[j] * k).abs() < 1e-15);
        }
        assert_eq!(b.dv[3], 0.0);
        // Aligned handles make the key C1 (same slope in every component on both sides).
        assert!(t.continuity()[1].class >= Continuity::C1);
    }

    #[test]
    fn extrapolation_over_ten_periods() {
        let keys = keyed(HandleMode::Auto);
        let (first, last) = (0.0, 6.0);
        let p = last - first;
        let change = 3.0;
        for (before, after) in [
            (Extrapolation::Constant, Extrapolation::Linear),
            (Extrapolation::Cycle, Extrapolation::Cycle),
            (Extrapolation::CycleOffset, Extrapolation::CycleOffset),
            (Extrapolation::Mirror, Extrapolation::Mirror),
            (Extrapolation::Linear, Extrapolation::CycleOffset),
        ] {
            let t = scalar_track(keys.clone(), before, after);
            let inside = constant(keys.clone());
            for i in -1000..=1000 {
                let time = i as f64 * 0.0601 + 0.003;
                let mode = if time < first {
                    before
                } else if time > last {
                    after
                } else {
                    Extrapolation::Constant
                };
                let k = ((time - first) / p).floor();
                let r = time - first - k * p;
                let (want, dwant) = match mode {
                    _ if (first..=last).contains(&time) => (v(&t, time), d(&t, time)),
                    Extrapolation::Constant => {
                        let end = if time < first { first } else { last };
                        (v(&t, end), 0.0)
                    }
                    Extrapolation::Linear => {
                        let end = if time < first { first } else { last };
                        let m = d(&t, end);
                        (v(&t, end) + m * (time - end), m)
                    }
                    Extrapolation::Cycle => (v(&t, first + r), d(&t, first + r)),
                    Extrapolation::CycleOffset => (v(&t, first + r) + k * change, d(&t, first + r)),
                    Extrapolation::Mirror => {
                        if k.rem_euclid(2.0) == 1.0 {
                            (v(&t, last - r), -d(&t, last - r))
                        } else {
                            (v(&t, first + r), d(&t, first + r))
                        }
                    }
                };
                let got = v(&t, time);
                assert!(
                    (got - want).abs() < 1e-11,
                    "{before:?}/{after:?} at {time}: {got} vs {want}"
                );
                assert!(
                    (d(&t, time) - dwant).abs() < 1e-9,
                    "{before:?}/{after:?} d at {time}"
                );
                if (first..=last).contains(&time) && !before.is_cyclic() && !after.is_cyclic() {
                    assert_eq!(got, v(&inside, time));
                }
            }
        }
    }

    #[test]
    fn cycles_are_exact_a_million_periods_away() {
        // Key times and period that are not dyadic, so t = t0 + kP + x is rounded when
        // formed; the reference phase is computed exactly, in integers at 2⁻⁶⁰.
        let keys: Vec<Key> = [(0.3, 1.0), (1.0, 4.0), (1.7, -2.0), (2.45, 1.5)]
            .iter()
            .map(|&(t, x)| Key::scalar(t, x).with_handles(HandleMode::Auto))
            .collect();
        let exact = |x: f64| (x * (1u64 << 60) as f64) as i128;
        for mode in [
            Extrapolation::Cycle,
            Extrapolation::CycleOffset,
            Extrapolation::Mirror,
        ] {
            let t = scalar_track(keys.clone(), mode, mode);
            let (t0, p) = (t.start(), t.period());
            for k in [
                1i64,
                7,
                1000,
                123_457,
                9_999_999,
                10_000_000,
                -10_000_000,
                -3,
            ] {
                for x in [0.001, 0.123, 0.7, 1.0999, 2.1] {
                    let time = t0 + k as f64 * p + x;
                    // Exact phase of the rounded time.
                    let rem = exact(time) - exact(t0) - k as i128 * exact(p);
                    let phase = rem as f64 / (1u64 << 60) as f64;
                    let (kk, phase) = if phase < 0.0 {
                        (k - 1, phase + p)
                    } else if phase >= p {
                        (k + 1, phase - p)
                    } else {
                        (k, phase)
                    };
                    let local = if mode == Extrapolation::Mirror && kk.rem_euclid(2) == 1 {
                        t.end() - phase
                    } else {
                        t0 + phase
                    };
                    let shift = if mode == Extrapolation::CycleOffset {
                        kk as f64 * 0.5
                    } else {
                        0.0
                    };
                    let want = v(&t, local) + shift;
                    let got = v(&t, time);
                    let scale = t.value_scale().max(shift.abs());
                    assert!(
                        (got - want).abs() <= 1e-9 * scale,
                        "{mode:?} k {k} x {x}: {got} vs {want}"
                    );
                    // And against the intended phase x, within the slope times the
                    // rounding of the time itself.
                    let intended = v(&t, t0 + x.min(p))
                        + k as f64
                            * if mode == Extrapolation::CycleOffset {
                                0.5
                            } else {
                                0.0
                            };
                    if mode != Extrapolation::Mirror && x < p {
                        let slack = 20.0 * (time.abs() * f64::EPSILON) * 10.0;
                        assert!(
                            (got - intended).abs() <= 1e-9 * scale + slack,
                            "{mode:?} {k} {x}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn cyclic_auto_handles_join_smoothly() {
        // The end values agree, so a plain cycle is continuous; the wrapped neighbours make
        // it C1 at the seam for every slope mode.
        let pts = [(0.0, 1.0), (0.6, 3.0), (1.5, -1.0), (2.0, 0.5), (3.0, 1.0)];
        for mode in [
            HandleMode::Auto,
            HandleMode::Monotone,
            HandleMode::Tcb {
                tension: 0.0,
                continuity: 0.0,
                bias: 0.0,
            },
            HandleMode::AutoClamped,
        ] {
            let keys: Vec<Key> = pts
                .iter()
                .map(|&(t, x)| Key::scalar(t, x).with_handles(mode))
                .collect();
            let t = scalar_track(keys, Extrapolation::Cycle, Extrapolation::Cycle);
            let c = t.continuity();
            for j in &c {
                assert!(j.class >= Continuity::C1, "{mode:?}: {j:?}");
            }
            // Without the cycle the ends see no neighbours and the seam breaks C1.
            let keys: Vec<Key> = pts
                .iter()
                .map(|&(t, x)| Key::scalar(t, x).with_handles(mode))
                .collect();
            let open = scalar_track(keys, Extrapolation::Constant, Extrapolation::Cycle);
            assert!((d(&t, 0.0) - d(&t, 3.0)).abs() < 1e-12, "{mode:?}");
            assert!((d(&open, 0.0) - d(&open, 3.0)).abs() < 1e-12);
        }
        // With an offset: the track rises by 2 per cycle and joins C1 too.
        let keys: Vec<Key> = [(0.0, 0.0), (1.0, 1.5), (2.0, 1.0), (3.0, 2.0)]
            .iter()
            .map(|&(t, x)| Key::scalar(t, x).with_handles(HandleMode::Auto))
            .collect();
        let t = scalar_track(keys, Extrapolation::CycleOffset, Extrapolation::CycleOffset);
        for j in t.continuity() {
            assert!(j.class >= Continuity::C1, "{j:?}");
        }
        assert!((v(&t, 4.0) - (v(&t, 1.0) + 2.0)).abs() < 1e-14);
    }

    #[test]
    fn sampling_matches_value_at() {
        let h = |dt: f64, dv: f64| Handle::scalar(dt, dv);
        let mut keys = keyed(HandleMode::Monotone);
        keys[2] = keys[2].with_handles(HandleMode::Free {
            in_handle: h(-0.1, 1.0),
            out_handle: h(0.9, -2.0),
        });
        keys[4] = keys[4]
            .with_interpolation(Interpolation::Ease(Ease::Penner(Family::Back, Mode::InOut)));
        keys[5] = keys[5].with_interpolation(Interpolation::Hold);
        for (before, after) in [
            (Extrapolation::Constant, Extrapolation::Constant),
            (Extrapolation::Mirror, Extrapolation::CycleOffset),
        ] {
            let t = scalar_track(keys.clone(), before, after);
            for (t0, t1, n) in [
                (-3.0, 15.0, 5001),
                (0.0, 6.0, 2),
                (6.0, 0.0, 777),
                (2.0, 2.0, 3),
                (1.0, 9.0, 1),
            ] {
                let out = t.sample(t0, t1, n);
                assert_eq!(out.len(), n);
                for (k, got) in out.iter().enumerate() {
                    let time = if k + 1 == n && n > 1 {
                        t1
                    } else {
                        t0 + (t1 - t0) / (n.max(2) - 1) as f64 * k as f64
                    };
                    let want = v(&t, time);
                    assert!(
                        (got - want).abs() <= 1e-12 * t.value_scale(),
                        "{time}: {got} vs {want}"
                    );
                }
                assert_eq!(out[n - 1], if n > 1 { v(&t, t1) } else { v(&t, t0) });
            }
        }
        let mut out = vec![1.0];
        constant(keyed(HandleMode::Auto)).sample_into(0.0, 1.0, 0, &mut out);
        assert_eq!(out, vec![1.0]);
    }

    #[test]
    fn range_is_exact_and_contains_every_sample() {
        let mut keys = keyed(HandleMode::Auto);
        keys[4] = keys[4].with_interpolation(Interpolation::Ease(Ease::Penner(
            Family::Elastic,
            Mode::Out,
        )));
        keys[1] = keys[1].with_interpolation(Interpolation::Hold);
        for (before, after) in [
            (Extrapolation::Constant, Extrapolation::Linear),
            (Extrapolation::CycleOffset, Extrapolation::Mirror),
            (Extrapolation::Cycle, Extrapolation::Cycle),
        ] {
            let t = scalar_track(keys.clone(), before, after);
            for (a, b) in [
                (0.0, 6.0),
                (0.35, 2.9),
                (-13.0, 25.0),
                (-7.5, -1.25),
                (7.0, 11.5),
                (3.2, 3.3),
                (1.0, 1.0),
            ] {
                let r = t.range(a, b);
                let n = 20_000;
                let (mut lo, mut hi, mut steep) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
                for k in 0..=n {
                    let time = a + (b - a) * k as f64 / n as f64;
                    let x = v(&t, time);
                    lo = lo.min(x);
                    hi = hi.max(x);
                    steep = steep.max(d(&t, time).abs());
                }
                let s = t.value_scale();
                assert!(
                    r.min[0] <= lo + 1e-12 * s && r.max[0] >= hi - 1e-12 * s,
                    "{a} {b}: {r:?} vs {lo} {hi}"
                );
                // Exact: the sampled extremes come within the sampling error of the range,
                // the steepest slope times the step (at a corner; at a smooth extremum
                // far less).
                let slack = steep * (b - a) / n as f64 + 1e-12 * s;
                assert!(
                    r.min[0] >= lo - slack && r.max[0] <= hi + slack,
                    "{before:?} {a} {b}: {r:?} vs {lo} {hi}"
                );
                assert_eq!(r, t.range(b, a));
            }
        }
        // A closed form: one Bézier stretch 0 → 0 with handles up 3 and down 3 has its
        // extremes at s = (3 ∓ √3)/6 of the value cubic 9 s (1 − s)(1 − 2s)... here
        // v(s) = 9s(1−s)² − 9s²(1−s) = 9s(1−s)(1−2s), v′ = 0 at s = (3 ∓ √3)/6.
        let h = |dt: f64, dv: f64| Handle::scalar(dt, dv);
        let t = constant(vec![
            Key::scalar(0.0, 0.0).with_handles(HandleMode::Free {
                in_handle: h(0.0, 0.0),
                out_handle: h(1.0, 3.0),
            }),
            Key::scalar(3.0, 0.0).with_handles(HandleMode::Free {
                in_handle: h(-1.0, -3.0),
                out_handle: h(0.0, 0.0),
            }),
        ]);
        let s = (3.0 - 3f64.sqrt()) / 6.0;
        let peak = 9.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
        let r = t.range(0.0, 3.0);
        assert!(
            (r.max[0] - peak).abs() < 1e-15 && (r.min[0] + peak).abs() < 1e-15,
            "{r:?}"
        );
        let o = t.overshoot();
        assert!((o[0].above[0] - peak).abs() < 1e-15 && (o[0].below[0] - peak).abs() < 1e-15);
    }

    #[test]
    fn overshoot_of_auto_but_not_of_clamped() {
        let auto = constant(keyed(HandleMode::Auto));
        let o = auto.overshoot();
        // Stretch 2 (5 → 5, flat keys between rising and falling ones) bulges with Auto.
        assert!(o[2].above[0] > 0.1, "{o:?}");
        // Against dense sampling.
        for (i, o) in o.iter().enumerate() {
            let (t0, t1) = (KEYS[i].0, KEYS[i + 1].0);
            let (a, b) = (KEYS[i].1, KEYS[i + 1].1);
            let mut hi = a.max(b);
            let mut lo = a.min(b);
            for k in 0..=10_000 {
                let x = v(&auto, t0 + (t1 - t0) * k as f64 / 10_000.0);
                hi = hi.max(x);
                lo = lo.min(x);
            }
            assert!((o.above[0] - (hi - a.max(b))).abs() < 1e-6, "{i}");
            assert!((o.below[0] - (a.min(b) - lo)).abs() < 1e-6, "{i}");
        }
    }

    #[test]
    fn continuity_classes() {
        let lin = constant(
            keyed(HandleMode::Auto)
                .into_iter()
                .map(|k| k.with_interpolation(Interpolation::Linear))
                .collect(),
        );
        let c = lin.continuity();
        assert!(c[1..6].iter().all(|j| j.class == Continuity::C0), "{c:?}");
        // Natural-looking joins: a linear track through collinear keys is C2.
        let line = constant(
            [0.0, 1.0, 3.0]
                .iter()
                .map(|&t| Key::scalar(t, 2.0 * t).with_interpolation(Interpolation::Linear))
                .collect(),
        );
        assert_eq!(line.continuity()[1].class, Continuity::C2);
        // Ends: constant extrapolation after a sloped end is C0, linear is C1.
        let t = scalar_track(
            keyed(HandleMode::Auto),
            Extrapolation::Constant,
            Extrapolation::Linear,
        );
        let c = t.continuity();
        assert_eq!(c[0].class, Continuity::C0);
        assert!(c[6].class >= Continuity::C1);
        // A vertical tangent on both sides of a key: G1, no NaN anywhere.
        let h = |dt: f64, dv: f64| Handle::scalar(dt, dv);
        let t = constant(vec![
            Key::scalar(0.0, 0.0),
            Key::scalar(1.0, 1.0).with_handles(HandleMode::Free {
                in_handle: h(0.0, -0.5),
                out_handle: h(0.0, 0.5),
            }),
            Key::scalar(2.0, 2.0),
        ]);
        let c = t.continuity();
        assert_eq!(c[1].class, Continuity::G1, "{c:?}");
        assert!(c
            .iter()
            .all(|j| !j.value_jump.is_nan() && !j.slope_jump.is_nan()));
        assert_eq!(d(&t, 1.0), f64::INFINITY);
    }

    #[test]
    fn try_new_names_the_key_and_rule() {
        let k = |t: f64| Key::scalar(t, 0.0);
        let c = Extrapolation::Constant;
        assert_eq!(
            Track::try_new(5, vec![k(0.0)], c, c),
            Err(TrackError::Dim(5))
        );
        let e = Track::try_new(1, vec![k(0.0), k(1.0), k(1.0)], c, c).unwrap_err();
        assert_eq!(e, TrackError::NotIncreasing { key: 2 });
        assert_eq!(
            e.to_string(),
            "keys[2].time: must be greater than keys[1].time"
        );
        assert_eq!(e.key(), Some(2));
        let e = Track::try_new(1, vec![k(0.0), Key::scalar(1.0, f64::NAN)], c, c).unwrap_err();
        assert_eq!(e.to_string(), "keys[1].value[0]: must be finite");
        // NaN beyond dim does not matter.
        assert!(Track::try_new(1, vec![Key::new(0.0, [1.0, f64::NAN, 0.0, 0.0])], c, c).is_ok());
        let free = HandleMode::Free {
            in_handle: Handle::scalar(0.1, 0.0),
            out_handle: Handle::ZERO,
        };
        let e = Track::try_new(1, vec![k(0.0).with_handles(free)], c, c).unwrap_err();
        assert_eq!(
            e.to_string(),
            "keys[0].in: its time offset must be at most 0"
        );
        let tcb = HandleMode::Tcb {
            tension: 0.0,
            continuity: 1.5,
            bias: 0.0,
        };
        let e = Track::try_new(1, vec![k(0.0), k(1.0).with_handles(tcb)], c, c).unwrap_err();
        assert_eq!(
            e,
            TrackError::OutOfRange {
                key: 1,
                field: KeyField::Continuity
            }
        );
        let bad = Interpolation::Ease(Ease::Steps(0));
        let e = Track::try_new(1, vec![k(0.0).with_interpolation(bad), k(1.0)], c, c).unwrap_err();
        assert_eq!(e, TrackError::BadEase { key: 0 });
        let e = Track::try_new(1, vec![Key::scalar(f64::INFINITY, 0.0)], c, c).unwrap_err();
        assert_eq!(e.field(), Some(KeyField::Time));
        // new() with broken preconditions: numbers, no panic.
        let t = Track::new(
            9,
            vec![k(1.0), k(0.0), k(0.5)],
            Extrapolation::Mirror,
            Extrapolation::Cycle,
        );
        for x in [-2.0, 0.25, 0.75, 3.0, f64::NAN] {
            let _ = (t.value_at(x), t.deriv(x), t.range(x, 2.0));
        }
        let _ = (t.continuity(), t.overshoot(), t.sample(-1.0, 2.0, 10));
    }

    #[test]
    fn to_bezier_of_eases_and_holds() {
        let eases = [
            Ease::Linear,
            Ease::Smoothstep,
            Ease::CubicBezier {
                x1: 0.25,
                y1: 0.1,
                x2: 0.25,
                y2: 1.0,
            },
            Ease::Penner(Family::Quad, Mode::In),
            Ease::Penner(Family::Quad, Mode::Out),
            Ease::Penner(Family::Cubic, Mode::In),
            Ease::Penner(Family::Cubic, Mode::Out),
            Ease::Sine,
        ];
        for e in eases {
            let t = constant(vec![
                Key::scalar(1.0, 2.0).with_interpolation(Interpolation::Ease(e)),
                Key::scalar(3.0, -4.0),
            ]);
            let b = t.to_bezier()[0];
            assert_eq!(b.exact, e != Ease::Sine, "{e:?}");
            let p = b.points(0);
            let mut worst = 0.0f64;
            for k in 0..=100 {
                let time = 1.0 + 2.0 * k as f64 / 100.0;
                worst = worst.max((de_casteljau(p, time) - v(&t, time)).abs());
            }
            if b.exact {
                assert!(worst < 1e-12, "{e:?}: {worst}");
            } else {
                // The Hermite of the ease's end slopes: within 2 % of the value change.
                assert!(worst < 0.02 * 6.0, "{e:?}: {worst}");
            }
        }
        let t = constant(vec![
            Key::scalar(0.0, 1.0).with_interpolation(Interpolation::Hold),
            Key::scalar(1.0, 2.0),
        ]);
        assert_eq!(t.to_bezier()[0].values, [[1.0, 0.0, 0.0, 0.0]; 4]);
    }
}
