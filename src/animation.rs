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

use crate::curve::Curve;
use crate::ease::Ease;
use crate::geom::numeric::halve_until;
use crate::kinds::Kind;
use crate::rotation::{rotation_minimizing_frames, unwrap_angles, wrap_angle, QuatSpline};
use crate::track::{Interpolation, Key, Track};
use glam::{DQuat, DVec3};

mod tracks;
pub use tracks::{ToTracksError, TO_TRACKS_TOLERANCE};

/// How the object's progress maps onto the path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Speed {
    #[default]
    /// Segment `i` is traversed by its own `t` between `keyTimes[i]` and `keyTimes[i + 1]`.
    Keyed,
    /// Arc length proportional to the eased time: constant speed for the linear ease.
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

/// The shortest and longest durations accepted, in seconds: beyond them speeds and key
/// times lose their meaning in f64.
pub const MIN_DURATION: f64 = 1e-6;
/// See [`MIN_DURATION`].
pub const MAX_DURATION: f64 = 1e9;

/// The smallest gap between key times, as a fraction of the duration.
pub const MIN_KEY_GAP: f64 = 1e-9;

/// The steps of `τ` on which [`Animation::joint_times`] looks for each joint's first
/// arrival before bisecting.
pub const JOINT_GRID: usize = 1024;

/// How closely [`Animation::joint_times`] brackets each time, as a fraction of the cycle:
/// 2⁻⁴⁴ ≈ 5.7e-14 (the grid's 2⁻¹⁰, halved 34 times).
pub const JOINT_TIME_ACCURACY: f64 = 1.0 / (1u64 << 44) as f64;

/// The most frames `inbetweens` returns.
pub const MAX_FRAMES: usize = 1 << 20;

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
    /// The segment of the path.
    pub segment: usize,
    /// The local `t` in that segment.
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

/// A ready-to-query animation: built by [`Animation::from_path`] and the `with_` methods,
/// or from a spec ([`Animation::new`]).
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

/// The timing of an animation: how long a cycle lasts, when the keys are passed, how the
/// progress maps onto the path, the ease, and what happens after a cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct Timing {
    /// One cycle, in seconds: within [[`MIN_DURATION`], [`MAX_DURATION`]].
    pub duration: f64,
    /// The time the object passes each joint of the path, `m + 1` for `m` segments: from 0
    /// to `duration`, increasing by at least [`MIN_KEY_GAP`] of it. `None`: equal steps.
    pub key_times: Option<Vec<f64>>,
    /// Keyed or constant speed.
    pub speed: Speed,
    /// The ease of each cycle.
    pub ease: Ease,
    /// What happens after one cycle.
    pub looping: LoopMode,
}

impl Timing {
    /// One cycle of `duration` seconds, keyed, equal key steps, the linear ease, once.
    pub fn new(duration: f64) -> Self {
        Timing {
            duration,
            key_times: None,
            speed: Speed::Keyed,
            ease: Ease::Linear,
            looping: LoopMode::Once,
        }
    }
}

/// The typed constructors: they cannot fail, and their preconditions are documented on
/// [`Timing`] and each method; the spec reader ([`Animation::new`]) checks them all and says
/// which field breaks which rule.
impl Animation {
    /// The object moved along `path` with `timing`, turned only by key rotations (see
    /// [`Animation::with_orient`]).
    pub fn from_path(path: Curve, timing: Timing) -> Animation {
        let m = path.segment_count();
        let Timing {
            duration,
            key_times,
            speed,
            ease,
            looping,
        } = timing;
        let key_times =
            key_times.unwrap_or_else(|| (0..=m).map(|i| duration * i as f64 / m as f64).collect());
        Animation {
            path,
            duration,
            key_times,
            speed,
            // A spring's constants are per second: it runs for the cycle's duration.
            ease: ease.with_duration(duration),
            looping,
            orient: Orient::Fixed,
            rotations: Rotations::None,
            channels: Vec::new(),
            frames: Vec::new(),
            timing: None,
        }
    }

    /// The distance travelled, as a fraction of the path's length, against the time within
    /// the cycle: `timing`'s value at `τ · duration`, in place of the speed mode and the
    /// ease. Preconditions: a one-component track with no handle of zero length in time
    /// and a value offset (a vertical tangent: an infinite speed). Beyond [0, 1] the object
    /// holds at the ends of an open path and wraps around a closed one; where the track
    /// goes down, the object goes back (and turns round with `orient: "path"`).
    pub fn with_timing(mut self, timing: Track) -> Animation {
        self.timing = Some(timing);
        self
    }

    /// The object turned as `orient` says: along the path's tangent (in 3D by
    /// rotation-minimizing frames, tabulated here), with the key rotations on top, or by
    /// the key rotations only.
    pub fn with_orient(mut self, orient: Orient) -> Animation {
        self.orient = orient;
        self.frames = if orient == Orient::Path && self.path.dim() == 3 {
            self.frame_table()
        } else {
            Vec::new()
        };
        self
    }

    /// 2D key rotations: one angle in radians per point of the path, unwrapped (each turn
    /// the shorter way round) and interpolated like the path.
    pub fn with_angles(mut self, angles: &[f64]) -> Animation {
        let n = angles.len();
        let mut un = unwrap_angles(angles);
        // A closed path carries its winding (a whole number of turns) separately, as
        // `winding · u`, so that the angle curve itself is periodic.
        let winding = if self.path.is_closed() {
            let last = un[n - 1];
            last + wrap_angle(un[0] - last) - un[0]
        } else {
            0.0
        };
        for (i, a) in un.iter_mut().enumerate() {
            *a -= winding * i as f64 / n as f64;
        }
        let pts: Vec<DVec3> = un.iter().map(|a| DVec3::new(*a, 0.0, 0.0)).collect();
        let curve = self.path.keyed(&pts, 1);
        self.rotations = Rotations::Angles { curve, winding };
        self
    }

    /// 3D key rotations: one unit quaternion per point of a path through its points (not
    /// Bézier or B-spline), interpolated by slerp (linear paths) or the quaternion spline.
    pub fn with_quaternions(mut self, keys: &[DQuat]) -> Animation {
        let smooth = self.path.kind() != Kind::Linear;
        self.rotations = Rotations::Quats(QuatSpline::new(keys, self.path.is_closed(), smooth));
        self
    }

    /// A keyed channel `name`: one value of `dim` components (1 to 3) per point of the path,
    /// interpolated like the path; `scalar` says whether it reads as a number or a vector.
    pub fn with_channel(
        mut self,
        name: &str,
        values: &[DVec3],
        dim: usize,
        scalar: bool,
    ) -> Animation {
        let curve = self.path.keyed(values, dim);
        self.channels.push(Channel {
            name: name.to_string(),
            scalar,
            values: ChannelValues::Path(curve),
        });
        self
    }

    /// A channel `name` with keys and times of its own, evaluated at the time within the
    /// cycle; `scalar` says whether it reads as a number or a vector.
    pub fn with_track_channel(mut self, name: &str, track: Track, scalar: bool) -> Animation {
        self.channels.push(Channel {
            name: name.to_string(),
            scalar,
            values: ChannelValues::Track(track),
        });
        self
    }

    /// 2D rotations from a track of angles in radians at the time within the cycle, as
    /// given (a track from 0 to 4π turns twice). Precondition: one component.
    pub fn with_angle_track(mut self, angles: Track) -> Animation {
        self.rotations = Rotations::AngleTrack(angles);
        self
    }

    /// 3D rotations from a track of unit quaternions `[x, y, z, w]` at the time within the
    /// cycle: slerp after linear keys, squad after Bézier and eased keys (at the eased
    /// fraction), held after hold keys. Preconditions: four components, unit quaternions,
    /// constant, cycle or mirror extrapolation.
    pub fn with_quaternion_track(mut self, track: &Track) -> Animation {
        let keys = track.keys();
        let quats: Vec<DQuat> = keys
            .iter()
            .map(|k| DQuat::from_array(k.value).normalize())
            .collect();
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
            .map(|k| matches!(k.interpolation, Interpolation::Bezier | Interpolation::Ease(_)))
            .collect();
        self.rotations = Rotations::QuatTrack(QuatTrack {
            index,
            slerp: QuatSpline::new(&quats, false, false),
            squad: QuatSpline::new(&quats, false, true),
            smooth,
        });
        self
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
        let d = self.path.deriv(u);
        if d.length_squared() > 0.0 {
            return d;
        }
        // Where the speed vanishes, the direction of motion is that of the first derivative
        // that does not: Q′(t ± ε) ≈ ±ε Q″(t) (after the point going forwards, before it at
        // the end of an open path), else ≈ ε²/2 Q‴ (a clamped B-spline's ends, where G
        // repeats the end point three times: Q′ = Q″ = 0 there).
        let d2 = self.path.deriv2(u);
        if d2.length_squared() > 0.0 {
            return if u >= 1.0 && !self.path.is_closed() { -d2 } else { d2 };
        }
        let (i, _) = self.path.locate(u);
        let d3 = self.path.segments()[i].coeffs[0];
        if d3.length_squared() > 0.0 {
            return d3;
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

    /// The path.
    pub fn path(&self) -> &Curve {
        &self.path
    }

    /// One cycle, in seconds.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The time the object passes each joint, `m + 1` of them.
    pub fn key_times(&self) -> &[f64] {
        &self.key_times
    }

    /// The ease of each cycle.
    pub fn ease(&self) -> Ease {
        self.ease
    }

    /// What happens after one cycle.
    pub fn looping(&self) -> LoopMode {
        self.looping
    }

    /// The timing track, if one was given (in place of speed and ease).
    pub fn timing(&self) -> Option<&Track> {
        self.timing.as_ref()
    }

    /// The 2D rotations' track of angles, when they are given as one (or made one by
    /// `to_tracks`).
    pub fn angle_track(&self) -> Option<&Track> {
        match &self.rotations {
            Rotations::AngleTrack(t) => Some(t),
            _ => None,
        }
    }

    /// The channels given as tracks of numbers (not per point), by name: what the CSS
    /// export writes as properties of their own.
    pub fn scalar_track_channels(&self) -> impl Iterator<Item = (&str, &Track)> {
        self.channels.iter().filter_map(|c| match &c.values {
            ChannelValues::Track(t) if t.dim() == 1 => Some((c.name.as_str(), t)),
            _ => None,
        })
    }

    /// The progress at normalized time `τ` in the cycle: the ease's value, or the timing
    /// track's at `τ · duration`.
    fn progress_at(&self, tau: f64) -> f64 {
        match &self.timing {
            Some(t) => t.value_at(tau * self.duration)[0],
            None => self.ease.eval(tau),
        }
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
        self.place_in_cycle(tau, direction, moving)
    }

    /// Where the object is at normalized time `τ` of a cycle run in `direction`, moving or
    /// held (see [`Animation::cycle`]).
    fn place_in_cycle(&self, tau: f64, direction: f64, moving: bool) -> Place {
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

    /// The object's position at time `t`.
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

    /// The frame times `k / fps` of one cycle, `k = 0 … ⌈duration · fps⌉ − 1`, for a
    /// finite `fps > 0`; `None` when they would be more than [`MAX_FRAMES`]. (The checked
    /// form, naming `fps`, is [`Animation::frame_times`].)
    pub fn try_frame_times(&self, fps: f64) -> Option<Vec<f64>> {
        let count = (self.duration * fps).ceil();
        if count > MAX_FRAMES as f64 {
            return None;
        }
        Some((0..count as usize).map(|k| k as f64 / fps).collect())
    }

    /// Times from 0 to `end`, halving until the straight moves between consecutive times stay
    /// within `tol` of the animation (checked at 8 points of every piece): the keyframes of
    /// the CSS and glTF exports. At most `2¹⁸ + 1` times; `tol` is floored at the path's
    /// resolution, below which rounding alone would send every piece to that depth.
    pub(crate) fn sample_times(&self, end: f64, tol: f64) -> Vec<f64> {
        let tol = tol.max(self.path.resolution());
        let mut out = vec![0.0];
        let strays = &mut |a: f64, b: f64| {
            let (pa, pb) = (self.position_at(a), self.position_at(b));
            (1..8).any(|k| {
                let s = k as f64 / 8.0;
                self.position_at(a + (b - a) * s).distance(pa.lerp(pb, s)) > 0.9 * tol
            })
        };
        halve_until(0.0, end, 18, strays, &mut |b| out.push(b));
        out
    }

    /// The channels that are tracks of their own: name, whether a scalar, the track.
    pub fn track_channels(&self) -> impl Iterator<Item = (&str, bool, &Track)> {
        self.channels.iter().filter_map(|c| match &c.values {
            ChannelValues::Track(t) => Some((c.name.as_str(), c.scalar, t)),
            ChannelValues::Path(_) => None,
        })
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
                    ChannelValues::Track(track) => {
                        track.value_at(p.time)[..track.dim()].to_vec()
                    }
                };
                (c.name.as_str(), c.scalar, v)
            })
            .collect()
    }
}
