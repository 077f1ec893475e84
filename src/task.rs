//! Exercises that check themselves: a [`Task`] is a list of [`Condition`]s that the core
//! measures on an [`Animation`], each answered with an [`Outcome`]: pass or fail, and the
//! number measured against the condition's bound.
//!
//! | condition | measured | exact? |
//! | --- | --- | --- |
//! | [`Condition::Passes`] a point between two times | the least distance of the object from the point over the window | sampled at [`TASK_SAMPLES`] times and refined by golden-section search: the distance is one the object reaches, so a pass is never wrong; a dip narrower than the window / [`TASK_SAMPLES`] can be missed |
//! | [`Condition::ArrivesStill`] | the speed at the end of the cycle (the limit from inside it) | exact |
//! | [`Condition::NoOvershoot`] | how far a path segment leaves the box of its two end points, or a track's stretch the interval of its two keys' values | exact (the cubics' extrema) |
//! | [`Condition::Continuity`] | the weakest class of the motion at the joints and timing keys ([`Animation::motion_continuity`]) | as that |
//! | [`Condition::Inside`] a rectangle | how far the path leaves it | exact (the segments' extrema) |
//! | [`Condition::Length`] | the path's arc length | to its stated bound |
//! | [`Condition::ConstantSpeed`] | `(max − min) / mean` of the speed over the cycle | sampled at [`TASK_SAMPLES`] times |
//!
//! Times are seconds within the first cycle, `[0, duration]`; distances are in the path's
//! units.

use crate::animation::{Animation, LoopMode};
use crate::curve::Continuity;
use crate::subdivision::extremes_cubic;
use glam::DVec3;

/// Times sampled over a window by the conditions that sample.
pub const TASK_SAMPLES: usize = 2048;

/// One measurable condition of a task.
#[derive(Clone, Debug, PartialEq)]
pub enum Condition {
    /// The object comes within `within` of `point` at some time in `[t0, t1]`.
    Passes {
        /// The point (2D: `z` = 0).
        point: DVec3,
        /// The window, in seconds within the cycle.
        t0: f64,
        /// Its end.
        t1: f64,
        /// The largest distance that passes.
        within: f64,
    },
    /// The object arrives at the end of the cycle at a speed of at most `within` (units/s).
    ArrivesStill {
        /// The largest speed that passes.
        within: f64,
    },
    /// No segment of the path leaves the box of its two end points, and no stretch of a
    /// track (the timing, a channel) the interval of its two keys' values, by more than
    /// `within`.
    NoOvershoot {
        /// The largest excess that passes.
        within: f64,
    },
    /// The motion is at least `class` at every joint and timing key.
    Continuity {
        /// The weakest class that passes.
        class: Continuity,
    },
    /// The path stays inside the box `[min, max]` in its first `dims` coordinates (a 2D box,
    /// `dims` 2, says nothing of a 3D path's `z`).
    Inside {
        /// The box's least corner.
        min: DVec3,
        /// Its greatest.
        max: DVec3,
        /// 2 or 3.
        dims: usize,
    },
    /// The path's length is in `[min, max]`.
    Length {
        /// The least length that passes.
        min: f64,
        /// The greatest.
        max: f64,
    },
    /// The speed over the cycle varies by at most `within` of its mean.
    ConstantSpeed {
        /// The largest `(max − min) / mean` that passes.
        within: f64,
    },
}

/// What a condition measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// Whether the condition holds.
    pub pass: bool,
    /// The number measured (see the module's table): compared with the condition's bound.
    pub measured: f64,
    /// The time it was measured at, where one is meant (the closest approach, the speed's
    /// extreme).
    pub time: Option<f64>,
    /// The weakest class found, for [`Condition::Continuity`].
    pub class: Option<Continuity>,
}

impl Outcome {
    fn of(pass: bool, measured: f64) -> Outcome {
        Outcome {
            pass,
            measured,
            time: None,
            class: None,
        }
    }
}

/// An exercise: every condition must hold.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    /// The conditions, in the order they are stated.
    pub conditions: Vec<Condition>,
}

impl Task {
    /// Each condition's outcome on `a`, in order.
    pub fn check(&self, a: &Animation) -> Vec<Outcome> {
        self.conditions.iter().map(|c| c.check(a)).collect()
    }
}

impl Condition {
    /// This condition's outcome on `a`.
    pub fn check(&self, a: &Animation) -> Outcome {
        let d = a.duration();
        match *self {
            Condition::Passes { point, t0, t1, within } => {
                // A window outside the cycle holds no moment of it: the condition fails
                // there, measured over the part of the window inside.
                let outside = t1 < 0.0 || t0 > d;
                let (t0, t1) = (t0.max(0.0).min(d), t1.max(0.0).min(d));
                let dist = |t: f64| a.position_at(t).distance(point);
                let (time, measured) = least(dist, t0, t1);
                Outcome {
                    time: Some(time),
                    ..Outcome::of(measured <= within && !outside, measured)
                }
            }
            Condition::ArrivesStill { within } => {
                let measured = a.speed_at(end_of_cycle(d));
                Outcome {
                    time: Some(d),
                    ..Outcome::of(measured <= within, measured)
                }
            }
            Condition::NoOvershoot { within } => {
                let measured = path_overshoot(a).max(tracks_overshoot(a));
                Outcome::of(measured <= within, measured)
            }
            Condition::Continuity { class } => {
                let weakest = a.motion_continuity().into_iter().min_by_key(|j| j.class);
                let (mut found, mut time) = weakest.map_or((Continuity::C2, None), |j| (j.class, Some(j.time)));
                // Where the cycle repeats, an open path's object jumps back to the start, and
                // pingpong turns it round: that moment counts too.
                if let Some(wrap) = wrap_class(a) {
                    if wrap < found {
                        (found, time) = (wrap, Some(d));
                    }
                }
                Outcome {
                    time,
                    class: Some(found),
                    ..Outcome::of(found >= class, 0.0)
                }
            }
            Condition::Inside { min, max, dims: box_dims } => {
                let (lo, hi) = path_box(a);
                let dims = a.path().dim();
                // A 2D box says nothing of z: on a 3D path only x and y are checked.
                let out = (0..dims.min(box_dims))
                    .map(|j| (min[j] - lo[j]).max(hi[j] - max[j]))
                    .fold(0.0f64, f64::max);
                Outcome::of(out <= 0.0, out)
            }
            Condition::Length { min, max } => {
                let l = a.path().length();
                Outcome::of(l >= min && l <= max, l)
            }
            Condition::ConstantSpeed { within } => {
                let n = TASK_SAMPLES;
                let speeds: Vec<f64> = (0..=n)
                    .map(|k| a.speed_at(end_of_cycle(d) * k as f64 / n as f64))
                    .collect();
                let (lo, hi) = speeds
                    .iter()
                    .fold((f64::INFINITY, 0.0f64), |(lo, hi), &s| (lo.min(s), hi.max(s)));
                let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
                // An object that never moves (or only jumps, a steps ease) has no speed to
                // keep: it varies by all of its mean, 100 %.
                let measured = if mean > 0.0 { (hi - lo) / mean } else { 1.0 };
                Outcome::of(measured <= within && mean > 0.0, measured)
            }
        }
    }
}

/// The motion's class where one cycle meets the next, when that moment is not a joint
/// [`Animation::motion_continuity`] already reports: an open path repeating jumps back
/// (none, unless it ends where it starts, then as a corner, C0); playing pingpong it turns
/// round (C0, unless it arrives still). `None` for a single run, or a closed path.
fn wrap_class(a: &Animation) -> Option<Continuity> {
    if a.path().is_closed() || a.looping() == LoopMode::Once {
        return None;
    }
    let d = a.duration();
    let still = a.speed_at(end_of_cycle(d)) <= 1e-9 * a.path().size().max(f64::MIN_POSITIVE);
    let repeat = a.looping() == LoopMode::Repeat;
    let back = a.position_at(end_of_cycle(d)).distance(a.position_at(0.0));
    Some(if repeat && back > 1e-9 * a.path().size() {
        Continuity::None
    } else if still && !repeat {
        Continuity::C2
    } else {
        Continuity::C0
    })
}

/// A moment just inside the end of a cycle of `d` seconds (at `d` itself a repeating
/// animation is back at its start): 2⁻⁴⁰ of it before.
fn end_of_cycle(d: f64) -> f64 {
    d * (1.0 - 1.0 / (1u64 << 40) as f64)
}

/// `(t, f(t))` for the least `f` over `[t0, t1]`: sampled at [`TASK_SAMPLES`] + 1 times,
/// then refined by golden-section search between the best sample's neighbours.
fn least(f: impl Fn(f64) -> f64, t0: f64, t1: f64) -> (f64, f64) {
    let n = TASK_SAMPLES;
    let at = |k: usize| t0 + (t1 - t0) * k as f64 / n as f64;
    let best = (0..=n)
        .map(|k| (k, f(at(k))))
        .fold((0, f64::INFINITY), |b, x| if x.1 < b.1 { x } else { b });
    let (mut a, mut b) = (at(best.0.saturating_sub(1)), at((best.0 + 1).min(n)));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut e) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fe) = (f(c), f(e));
    for _ in 0..80 {
        if fc < fe {
            b = e;
            (e, fe) = (c, fc);
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            (c, fc) = (e, fe);
            e = a + g * (b - a);
            fe = f(e);
        }
    }
    [(at(best.0), best.1), (c, fc), (e, fe)]
        .into_iter()
        .fold((t0, f64::INFINITY), |b, x| if x.1 < b.1 { x } else { b })
}

/// The per-coordinate Bézier control values of every segment of `a`'s path.
fn segment_coordinates(a: &Animation) -> impl Iterator<Item = [f64; 4]> + '_ {
    let dims = a.path().dim();
    a.path().segments().iter().flat_map(move |s| {
        let b = s.bez;
        (0..dims).map(move |j| [b.p0[j], b.p1[j], b.p2[j], b.p3[j]])
    })
}

/// How far a segment of the path leaves the box of its two end points, at most. An excess
/// within the rounding of evaluating the cubic, `8ε Σ|cₖ|`, counts as 0 (as
/// [`crate::Track::overshoot`]'s).
fn path_overshoot(a: &Animation) -> f64 {
    segment_coordinates(a)
        .map(|c| {
            let (lo, hi) = extremes_cubic(c);
            let excess = (c[0].min(c[3]) - lo).max(hi - c[0].max(c[3]));
            let noise = 8.0 * f64::EPSILON * c.iter().map(|x| x.abs()).sum::<f64>();
            if excess > noise {
                excess
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max)
}

/// How far a stretch of the timing or of a channel track leaves its keys' interval, at most.
fn tracks_overshoot(a: &Animation) -> f64 {
    let tracks = a.timing().into_iter().chain(a.track_channels().map(|(_, _, t)| t));
    tracks
        .flat_map(|t| t.overshoot())
        .flat_map(|o| o.above.into_iter().chain(o.below))
        .fold(0.0, f64::max)
}

/// The path's exact bounding box.
fn path_box(a: &Animation) -> (DVec3, DVec3) {
    let dims = a.path().dim();
    let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
    for (i, c) in segment_coordinates(a).enumerate() {
        let (l, h) = extremes_cubic(c);
        let j = i % dims;
        lo[j] = lo[j].min(l);
        hi[j] = hi[j].max(h);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::animation::{Speed, Timing};
    use crate::curve::{CatmullRom, Curve};
    use crate::ease::Ease;

    fn line(points: &[(f64, f64)]) -> Curve {
        let p: Vec<DVec3> = points.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
        Curve::linear(&p, false)
    }

    #[test]
    fn a_straight_line_at_constant_speed() {
        // (0, 0) → (100, 0) in 2 s: at (50, 0) at 1 s, 50 units/s throughout.
        let a = Animation::from_path(line(&[(0.0, 0.0), (100.0, 0.0)]), Timing::new(2.0));
        let passes = |x: f64, y: f64, t0, t1| Condition::Passes { point: DVec3::new(x, y, 0.0), t0, t1, within: 1.0 }.check(&a);
        let o = passes(50.0, 3.0, 0.0, 2.0);
        assert!((o.measured - 3.0).abs() < 1e-12 && (o.time.unwrap() - 1.0).abs() < 1e-9 && !o.pass, "{o:?}");
        // Outside the window the object is farther: at 0.5 s it is at (25, 0).
        let o = passes(50.0, 0.0, 0.0, 0.5);
        assert!((o.measured - 25.0).abs() < 1e-9 && (o.time.unwrap() - 0.5).abs() < 1e-12, "{o:?}");
        assert!(passes(50.0, 0.5, 0.9, 1.1).pass);
        let still = Condition::ArrivesStill { within: 1e-9 }.check(&a);
        assert!((still.measured - 50.0).abs() < 1e-9 && !still.pass, "{still:?}");
        let even = Condition::ConstantSpeed { within: 1e-9 }.check(&a);
        assert!(even.pass && even.measured < 1e-12, "{even:?}");
        let length = Condition::Length { min: 99.999, max: 100.001 }.check(&a);
        assert!(length.pass && (length.measured - 100.0).abs() < 1e-9, "{length:?}");
        assert!(!Condition::Length { min: 0.0, max: 99.9 }.check(&a).pass);
        let inside = |x0, y0, x1, y1| Condition::Inside { min: DVec3::new(x0, y0, 0.0), max: DVec3::new(x1, y1, 0.0), dims: 2 }.check(&a);
        assert!(inside(0.0, 0.0, 100.0, 0.0).pass);
        let o = inside(10.0, -5.0, 90.0, 5.0);
        assert!(!o.pass && (o.measured - 10.0).abs() < 1e-12, "{o:?}");
        assert!(Condition::NoOvershoot { within: 0.0 }.check(&a).pass);
    }

    #[test]
    fn an_ease_in_out_arrives_still_and_is_not_constant() {
        let timing = Timing { ease: Ease::Smoothstep, ..Timing::new(2.0) };
        let a = Animation::from_path(line(&[(0.0, 0.0), (100.0, 0.0)]), timing);
        let still = Condition::ArrivesStill { within: 1e-6 }.check(&a);
        assert!(still.pass, "{still:?}");
        // Smoothstep's speed runs from 0 to 1.5 × the mean and back.
        let even = Condition::ConstantSpeed { within: 0.1 }.check(&a);
        assert!(!even.pass && (even.measured - 1.5).abs() < 1e-3, "{even:?}");
    }

    #[test]
    fn catmull_rom_overshoots_its_keys_and_leaves_a_tight_box() {
        // Uniform Catmull-Rom through a step: the middle segment bulges past its keys.
        let pts = [(0.0, 0.0), (100.0, 0.0), (200.0, 100.0), (300.0, 100.0)];
        let keys: Vec<DVec3> = pts.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
        let path = Curve::catmull_rom(&keys, CatmullRom { alpha: 0.0, tension: 0.0 }, false);
        let a = Animation::from_path(path, Timing { speed: Speed::Keyed, ..Timing::new(3.0) });
        let o = Condition::NoOvershoot { within: 1e-9 }.check(&a);
        // Against dense sampling of each segment's own box.
        let mut worst = 0.0f64;
        for s in a.path().segments() {
            let (p0, p3) = (s.bez.p0, s.bez.p3);
            for k in 0..=10_000 {
                let p = s.eval(k as f64 / 10_000.0);
                for j in 0..2 {
                    worst = worst.max(p[j] - p0[j].max(p3[j])).max(p0[j].min(p3[j]) - p[j]);
                }
            }
        }
        assert!(!o.pass && worst > 1.0 && (o.measured - worst).abs() < 1e-6, "{o:?} vs {worst}");
        // The linear path through the same keys does not.
        let flat = Animation::from_path(line(&pts), Timing::new(3.0));
        assert!(Condition::NoOvershoot { within: 0.0 }.check(&flat).pass);
        // Nothing moving, or a window outside the cycle, never passes (review 25).
        let still = Animation::from_path(line(&[(5.0, 5.0), (5.0, 5.0)]), Timing { speed: Speed::Constant, ..Timing::new(1.0) });
        let o = Condition::ConstantSpeed { within: 0.5 }.check(&still);
        assert!(!o.pass && o.measured == 1.0, "{o:?}");
        let p = |t0, t1| Condition::Passes { point: DVec3::new(5.0, 5.0, 0.0), t0, t1, within: 1.0 };
        assert!(p(0.0, 1.0).check(&still).pass);
        assert!(!p(-10.0, -5.0).check(&still).pass && !p(2.0, 3.0).check(&still).pass);
        // An open path repeating jumps back: not C1 there; playing pingpong it turns round.
        let once = Animation::from_path(line(&[(0.0, 0.0), (100.0, 0.0)]), Timing::new(1.0));
        let c1 = Condition::Continuity { class: Continuity::C1 };
        assert!(c1.check(&once).pass);
        for looping in [crate::animation::LoopMode::Repeat, crate::animation::LoopMode::Pingpong] {
            let a = Animation::from_path(line(&[(0.0, 0.0), (100.0, 0.0)]), Timing { looping, ..Timing::new(1.0) });
            let o = c1.check(&a);
            assert!(!o.pass && o.time == Some(1.0), "{looping:?}: {o:?}");
        }
        // C1 in time: Catmull-Rom at keyed speed is, the polyline is not.
        let c1 = Condition::Continuity { class: Continuity::C1 };
        assert!(c1.check(&a).pass, "{:?}", c1.check(&a));
        let o = c1.check(&flat);
        assert!(!o.pass && o.class.unwrap() < Continuity::C1 && o.time.is_some(), "{o:?}");
    }
}
