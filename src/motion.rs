//! The motion as a viewer sees it: the object's position as a function of *time*, after the
//! speed mode, the ease or the timing track; its continuity at every key, and a timing
//! that makes the speed continuous at a chosen one.
//!
//! At a moment `t*` where the object passes a joint of the path (or a key of the timing
//! track), the position, velocity and acceleration from the left and from the right are
//! found in closed form. With `Q` the segment on that side at its end (`lt = 1` on the
//! left, `0` on the right) and `Q′`, `Q″` its derivatives in its own `lt`:
//!
//! * keyed speed: `lt` runs over the segment's key times, `x = e(τ)·D`,
//!   `lt = (x − kᵢ)/spanᵢ`, so `l̇t = e′(τ)/spanᵢ` and `l̈t = e″(τ)/(D·spanᵢ)`; then
//!   `v = Q′ l̇t`, `a = Q″ l̇t² + Q′ l̈t`;
//! * constant speed and timing tracks: the arc length `s` runs by `ṡ`, `s̈`
//!   (`e′L/D`, `e″L/D²` for the ease; `f′L`, `f″L` from the timing track, one-sided at its
//!   keys); with the unit tangent `T = Q′/|Q′|` and the curvature vector
//!   `κN = (Q″ − (Q″·T)T)/|Q′|²`, `v = T ṡ`, `a = κN ṡ² + T s̈`.
//!
//! `e″` is a finite difference of the ease's exact derivative (about 1e-9 relative; see
//! [`crate::track::EASE_CURVATURE_TOLERANCE`], which the acceleration's test allows).

use crate::animation::{Animation, LoopMode};
use crate::curve::{Continuity, CONTINUITY_TOLERANCE};
use crate::ease::Ease;
use crate::track::{
    ease_second, Extrapolation, Handle, HandleMode, Interpolation, Key, Track,
    EASE_CURVATURE_TOLERANCE,
};
use glam::DVec3;

/// The continuity of the motion at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionJoint {
    /// The time within the cycle, in seconds.
    pub time: f64,
    /// The path's joint passed then (joint `j` between segments `j − 1` and `j`), if one.
    pub joint: Option<usize>,
    /// The timing track's key then, if one.
    pub key: Option<usize>,
    /// `|p(t⁺) − p(t⁻)|`.
    pub position: f64,
    /// `|v(t⁺) − v(t⁻)|`.
    pub velocity: f64,
    /// `|a(t⁺) − a(t⁻)|`.
    pub acceleration: f64,
    /// C2: velocity and acceleration continuous; C1: velocity; G1: its direction only;
    /// C0: position only; none: the object jumps.
    pub class: Continuity,
}

/// Velocity and acceleration on one side of a moment.
#[derive(Clone, Copy, Debug)]
struct Side {
    v: DVec3,
    a: DVec3,
}

impl Animation {
    /// The motion's continuity at every moment the object passes an inner joint of the path
    /// (each joint's first arrival in a cycle, as [`Animation::joint_times`]; a closed
    /// path's seam too) and at every inner key of the timing track, in order of time.
    pub fn motion_continuity(&self) -> Vec<MotionJoint> {
        let path = self.path();
        let m = path.segment_count();
        let d = self.duration();
        let times = self.joint_times();
        // Inner joints the object reaches before the end of the cycle (an unreached one
        // has the duration for its time); the seam where a closed path repeats.
        let mut moments: Vec<MotionJoint> = (1..m)
            .filter(|&j| times[j] < d)
            .map(|j| self.moment(times[j], Some(j)))
            .collect();
        if path.is_closed() && self.looping() == LoopMode::Repeat {
            moments.push(self.moment(d, Some(0)));
        }
        if let Some(track) = self.timing() {
            for (k, key) in track.keys().iter().enumerate() {
                let t = key.time;
                if t > 0.0 && t < d && !moments.iter().any(|x| x.key == Some(k)) {
                    moments.push(self.moment(t, None));
                }
            }
        }
        moments.sort_by(|a, b| a.time.total_cmp(&b.time));
        for x in &mut moments {
            let (l, r, _) = self.sides(x);
            // Where the object is just before and at the moment: the progress itself may
            // jump (a hold, steps, a cycle of the timing track).
            let (before, after) = self.side_times(x);
            // The float just below `before` (0 at 0: the bits of 0.0 have none below).
            let below = if before > 0.0 { f64::from_bits(before.to_bits() - 1) } else { 0.0 };
            let dp = self.position_at(below).distance(self.position_at(after));
            let (dv, da) = (l.v.distance(r.v), l.a.distance(r.a));
            let size = path.size();
            let tol = CONTINUITY_TOLERANCE;
            let big = |a: DVec3, b: DVec3| a.length().max(b.length());
            x.position = dp;
            x.velocity = dv;
            x.acceleration = da;
            x.class = if dp > tol * size || dp.is_nan() {
                Continuity::None
            } else if dv <= tol * big(l.v, r.v) {
                // The acceleration's scale: its own, or that of turning at this speed on a
                // circle the path's size (so that a jump of rounding where the acceleration
                // is nearly 0, as on a straight stretch at constant speed, counts as none).
                let scale = big(l.a, r.a).max(big(l.v, r.v).powi(2) / size);
                if da <= EASE_CURVATURE_TOLERANCE * scale || da == 0.0 {
                    Continuity::C2
                } else {
                    Continuity::C1
                }
            } else {
                let (a, b) = (l.v.normalize_or_zero(), r.v.normalize_or_zero());
                if a.dot(b) > 0.0 && a.cross(b).length() <= tol {
                    Continuity::G1
                } else {
                    Continuity::C0
                }
            };
        }
        moments
    }

    /// The times of a moment's two sides: the same, but at a closed path's seam, where the
    /// cycle's end meets the next one's start.
    fn side_times(&self, x: &MotionJoint) -> (f64, f64) {
        if x.joint == Some(0) {
            (self.duration(), 0.0)
        } else {
            (x.time, x.time)
        }
    }

    /// A timing track that makes the speed continuous at joint `joint` (an inner joint,
    /// or 0 for a closed path's seam), keeping every joint's time and place: the track of
    /// [`Animation::joint_timing`], except at `joint`, where both sides get the mean of its
    /// two speeds. Used in place of `speed` and `ease`, it gives the same joints at the same
    /// times, the same speeds at every other joint, and one speed at `joint`; where the path
    /// itself is G1 there, the velocity is then continuous.
    ///
    /// An error when `joint` is not an inner joint (or the seam of a closed path), and
    /// [`Animation::joint_timing`]'s.
    pub fn match_velocity(&self, joint: usize) -> Result<Track, MatchVelocityError> {
        let m = self.path().segment_count();
        let inner = joint > 0 && joint < m;
        if !(inner || self.path().is_closed() && joint == 0) {
            return Err(MatchVelocityError::NotAJoint);
        }
        self.timing_through_joints(Some(joint))
    }

    /// The animation's timing as a timing track. A timing track already given is returned
    /// as it is. At constant speed the timing is exactly one stretch, from 0 at time 0 to 1
    /// at the duration, interpolated by the ease (the progress is `ease(τ)` of the length).
    /// Keyed: a key at each joint, at the time the object passes it
    /// ([`Animation::joint_times`]) and the fraction of the path's length there, with free
    /// handles a third of each stretch long whose slopes are the speeds the motion has on
    /// each side of the joint; between joints the timing is the cubic Hermite of those
    /// speeds (the motion's own there need not be a cubic: keyed speed runs each segment by
    /// its own `t`, through the ease).
    ///
    /// An error (keyed) when the path has no length, or when two joints are passed at the
    /// same moment (a `steps` ease, a joint never reached), which no track of joints keys.
    pub fn joint_timing(&self) -> Result<Track, MatchVelocityError> {
        if let Some(t) = self.timing() {
            return Ok(t.clone());
        }
        if self.is_keyed() {
            return self.timing_through_joints(None);
        }
        let ease = match self.ease() {
            Ease::Linear => Interpolation::Linear,
            e => Interpolation::Ease(e),
        };
        let keys = vec![
            Key::scalar(0.0, 0.0).with_interpolation(ease),
            Key::scalar(self.duration(), 1.0),
        ];
        Ok(Track::new(
            1,
            keys,
            Extrapolation::Constant,
            Extrapolation::Constant,
        ))
    }

    /// [`Animation::joint_timing`]'s track, with the two speeds at joint `matched` (if
    /// one) replaced by their mean.
    fn timing_through_joints(&self, matched: Option<usize>) -> Result<Track, MatchVelocityError> {
        let path = self.path();
        let m = path.segment_count();
        let len = path.length();
        if len == 0.0 {
            return Err(MatchVelocityError::NoLength);
        }
        let d = self.duration();
        let mut times = self.joint_times();
        // The cycle's ends, exactly (the search for an arrival stops a rounding short).
        times[m] = d;
        if let Some(j) = (1..=m).find(|&j| times[j] <= times[j - 1]) {
            return Err(MatchVelocityError::SameMoment { joint: j });
        }
        let arc = path.arc_table();
        // The signed speed, as a fraction of the length per second, on each side of each
        // joint: from the motion itself (at the ends: the cycle's start and end).
        let mut slopes: Vec<[f64; 2]> = (0..=m)
            .map(|j| {
                let (_, _, speeds) = self.sides(&self.moment(times[j], Some(j % m)));
                speeds.map(|v| v / len)
            })
            .collect();
        // The seam's two sides are the end's left and the start's right.
        let (arrive, leave) = (slopes[m][0], slopes[0][1]);
        slopes[0] = [leave; 2];
        slopes[m] = [arrive; 2];
        match matched {
            Some(0) => {
                let mean = 0.5 * (arrive + leave);
                slopes[0] = [mean; 2];
                slopes[m] = [mean; 2];
            }
            Some(j) => slopes[j] = [0.5 * (slopes[j][0] + slopes[j][1]); 2],
            None => {}
        }
        // (time, fraction of the length, slope arriving, slope leaving) at each joint.
        let mut points: Vec<Moment> = (0..=m)
            .map(|j| {
                let fraction = if j == m {
                    1.0
                } else {
                    arc.distance_at(path.segments(), j, 0.0) / len
                };
                (times[j], fraction, slopes[j][0], slopes[j][1])
            })
            .collect();
        if matched.is_none() {
            points = self.refined(&points, len);
        }
        let n = points.len();
        let keys: Vec<Key> = (0..n)
            .map(|k| {
                let (t, v, a, b) = points[k];
                let dt_in = if k > 0 { t - points[k - 1].0 } else { 0.0 };
                let dt_out = if k + 1 < n { points[k + 1].0 - t } else { 0.0 };
                Key::scalar(t, v).with_handles(HandleMode::Free {
                    in_handle: Handle::scalar(-dt_in / 3.0, -a * dt_in / 3.0),
                    out_handle: Handle::scalar(dt_out / 3.0, b * dt_out / 3.0),
                })
            })
            .collect();
        Ok(Track::new(
            1,
            keys,
            Extrapolation::Constant,
            Extrapolation::Constant,
        ))
    }

    /// The joints' moments with moments added between them wherever the cubic Hermite of
    /// two neighbours' fractions and slopes strays from the motion's own progress by more
    /// than ¾ of [`TIMING_TOLERANCE`] at a quarter, a half or three quarters of their
    /// stretch (so that it stays within all of it between them):
    /// the stretch is halved there (at most [`TIMING_HALVINGS`] times), the new moment at
    /// the motion's progress and speed. Hermite's error falls 16-fold a halving where the
    /// progress is smooth, so few are added (none where a stretch is already a cubic).
    fn refined(&self, joints: &[Moment], len: f64) -> Vec<Moment> {
        let d = self.duration();
        let progress = |t: f64| self.distance_at(t.min(d * (1.0 - 1e-12))) / len;
        let slope = |t: f64| {
            let (_, _, speeds) = self.sides(&self.moment(t, None));
            speeds.map(|v| v / len)
        };
        let hermite = |p: &Moment, q: &Moment, t: f64| {
            let h = q.0 - p.0;
            let x = (t - p.0) / h;
            let (x2, x3) = (x * x, x * x * x);
            p.1 * (2.0 * x3 - 3.0 * x2 + 1.0)
                + h * p.3 * (x3 - 2.0 * x2 + x)
                + q.1 * (-2.0 * x3 + 3.0 * x2)
                + h * q.2 * (x3 - x2)
        };
        fn halve(
            p: Moment,
            q: Moment,
            depth: u32,
            out: &mut Vec<Moment>,
            f: &dyn Fn(&Moment, &Moment) -> Option<Moment>,
        ) {
            if out.len() < crate::track::MAX_KEYS && depth < TIMING_HALVINGS {
                if let Some(mid) = f(&p, &q) {
                    halve(p, mid, depth + 1, out, f);
                    halve(mid, q, depth + 1, out, f);
                    return;
                }
            }
            out.push(q);
        }
        // The moment halving `p`..`q`, or None when the cubic follows the motion there.
        let split = |p: &Moment, q: &Moment| -> Option<Moment> {
            let h = q.0 - p.0;
            let strays = [0.25, 0.5, 0.75].iter().any(|&f| {
                let t = p.0 + f * h;
                // Checked at three points against ¾ of the tolerance, so that the cubic
                // stays within all of it between them (measured: 0.98 of it at worst).
                (hermite(p, q, t) - progress(t)).abs() > 0.75 * TIMING_TOLERANCE
            });
            let t = p.0 + 0.5 * h;
            let [a, b] = slope(t);
            strays.then_some((t, progress(t), a, b))
        };
        let mut out = vec![joints[0]];
        for w in joints.windows(2) {
            halve(w[0], w[1], 0, &mut out, &split);
        }
        out
    }

    /// The moment `time`, at joint `joint` if one, at the timing track's key there if one.
    fn moment(&self, time: f64, joint: Option<usize>) -> MotionJoint {
        let key = self
            .timing()
            .and_then(|track| key_at(track, time, self.duration()));
        MotionJoint {
            time,
            joint,
            key,
            position: 0.0,
            velocity: 0.0,
            acceleration: 0.0,
            class: Continuity::C2,
        }
    }

    /// The two sides of a moment: the segments on either side of its joint (or the one
    /// holding it), and the progress's one-sided rates.
    fn sides(&self, x: &MotionJoint) -> (Side, Side, [f64; 2]) {
        let path = self.path();
        let segs = path.segments();
        let m = segs.len();
        let d = self.duration();
        let (before, after) = self.side_times(x);
        // Segment and local t on each side.
        let (left, right) = match x.joint {
            Some(j) => (((j + m - 1) % m, 1.0), (j, 0.0)),
            None => {
                let p = self.place(x.time);
                ((p.segment, p.t), (p.segment, p.t))
            }
        };
        // The progress's rate and its rate, per side: d e/dt, d²e/dt² (e a fraction of the
        // path's length, or of its time for keyed speed).
        let keyed = self.timing().is_none() && self.is_keyed();
        let rates = [(before, 0), (after, 1)].map(|(t, side)| match self.timing() {
            Some(track) => timing_rates(track, t, side, d),
            None => {
                let (e, tau) = (self.ease(), t / d);
                [e.eval_dual(tau).d / d, ease_second(&e, tau) / (d * d)]
            }
        });
        let len = path.length();
        // At constant speed a segment of no length takes no time, and a point where the
        // segment stands still (Q′ = 0) has its curvature only as a limit: the side is the
        // nearest moving point, past such segments (a repeated key), or 2⁻²⁰ inside the
        // segment from where it stands still (review 25: the acceleration was ∞ or NaN).
        let moving = |(mut i, mut lt): (usize, f64), toward_end: bool| {
            // No longer than the finest distance f64 resolves at the path's coordinates.
            let still = |k: usize| segs[k].bez.polygon_length() <= path.resolution();
            for _ in 0..m {
                let next = match (toward_end, path.is_closed()) {
                    (true, _) if i + 1 < m => i + 1,
                    (true, true) => 0,
                    (false, _) if i > 0 => i - 1,
                    (false, true) => m - 1,
                    _ => break,
                };
                if !still(i) {
                    break;
                }
                (i, lt) = (next, if toward_end { 0.0 } else { 1.0 });
            }
            if still(i) {
                return None; // nothing moves on this side before the path's end
            }
            if segs[i].deriv(lt) == DVec3::ZERO {
                let inside = 1.0 / (1u64 << 20) as f64;
                lt = if lt >= 0.5 { lt - inside } else { lt + inside };
            }
            Some((i, lt))
        };
        let side = |(i, lt): (usize, f64), [r1, r2]: [f64; 2], toward_end: bool| {
            let (i, lt) = match keyed {
                true => (i, lt),
                false => moving((i, lt), toward_end)?,
            };
            let s = &segs[i];
            let (q1, q2) = (s.deriv(lt), s.deriv2(lt));
            if keyed {
                // x = e·D; lt = (x − kᵢ)/spanᵢ.
                let kt = self.key_times();
                let span = kt[i + 1] - kt[i];
                let (l1, l2) = (r1 * d / span, r2 * d / span);
                let side = Side {
                    v: q1 * l1,
                    a: q2 * l1 * l1 + q1 * l2,
                };
                return Some((side, q1.length() * l1));
            }
            let (s1, s2) = (r1 * len, r2 * len);
            let speed = q1.length();
            let t = if speed > 0.0 {
                q1 / speed
            } else {
                q2.normalize_or_zero()
            };
            let kappa_n = if speed > 0.0 {
                (q2 - t * q2.dot(t)) / (speed * speed)
            } else {
                DVec3::splat(f64::INFINITY)
            };
            let a = if s1 == 0.0 {
                t * s2
            } else {
                kappa_n * s1 * s1 + t * s2
            };
            Some((Side { v: t * s1, a }, s1))
        };
        // A side where nothing moves (the path's end beyond segments of no length) is the
        // other side: no jump.
        let still = (Side { v: DVec3::ZERO, a: DVec3::ZERO }, 0.0);
        let (l, r) = (side(left, rates[0], false), side(right, rates[1], true));
        let ((l, sl), (r, sr)) = (l.or(r).unwrap_or(still), r.or(l).unwrap_or(still));
        (l, r, [sl, sr])
    }
}

/// The timing track's key at time `t`, if one is within 1e-12 of the cycle's `duration`
/// of it (a joint time found by bisection lands that close to the key it is keyed by).
fn key_at(track: &Track, t: f64, duration: f64) -> Option<usize> {
    track
        .keys()
        .iter()
        .position(|k| (k.time - t).abs() <= 1e-12 * duration)
}

/// `[d f/dt, d²f/dt²]` of the timing track at time `t`, from the left (`side` 0) or the
/// right (1): one-sided at one of its keys.
fn timing_rates(track: &Track, t: f64, side: usize, duration: f64) -> [f64; 2] {
    match key_at(track, t, duration) {
        Some(k) => {
            let sides = track.key_sides(k);
            [sides[2 * side][0], sides[2 * side + 1][0]]
        }
        None => [track.deriv(t)[0], track.deriv2(t)[0]],
    }
}

/// Why [`Animation::match_velocity`] cannot give a timing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatchVelocityError {
    /// The joint is not an inner joint, nor a closed path's seam.
    NotAJoint,
    /// The path has no length: there is no speed to match.
    NoLength,
    /// The motion passes this joint no later than the one before (a `steps` ease, a timing
    /// that stops, a joint never reached): no timing track can key it.
    SameMoment {
        /// The later joint.
        joint: usize,
    },
}

/// A moment of a timing: its time, the fraction of the length travelled, and the slopes
/// (fractions per second) arriving and leaving.
type Moment = (f64, f64, f64, f64);

/// [`Animation::joint_timing`]'s track of joints follows the motion's progress to this
/// fraction of the path's length where it is checked: 1e-4 (a fifth of a pixel on a
/// 2,000-pixel path).
pub const TIMING_TOLERANCE: f64 = 1e-4;

/// A stretch between joints is halved at most this often for [`TIMING_TOLERANCE`].
pub const TIMING_HALVINGS: u32 = 16;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::data::Data;
    use crate::spec::AnimationSpec;

    fn anim(json: &str) -> Animation {
        Animation::new(&AnimationSpec::from_data(Data::from_json(json).unwrap()).unwrap()).unwrap()
    }

    #[test]
    fn a_clamped_b_spline_at_constant_speed_is_c2_in_time_where_its_acceleration_vanishes() {
        // Its first segments are straight: the acceleration there is 0 on both sides of the
        // joint but for rounding, which is no jump (the review found C1).
        let a = anim(
            r#"{"path": {"kind": "bspline", "points": [[170, 300], [330, 120], [560, 170], [800, 110], [780, 440]]},
                "duration": 6, "speed": "constant"}"#,
        );
        let m = a.motion_continuity();
        let first = m.iter().find(|j| j.joint == Some(1)).unwrap();
        assert_eq!(first.class, Continuity::C2, "{first:?}");
    }

    #[test]
    fn a_corner_of_a_polyline_turns_the_velocity() {
        // Keyed speed, 1 s a segment: v = (100, 0) before, (0, 100) after.
        let a = anim(
            r#"{"path": {"kind": "linear", "points": [[0, 0], [100, 0], [100, 100]]}, "duration": 2}"#,
        );
        let [j] = a.motion_continuity()[..] else {
            panic!()
        };
        assert_eq!((j.joint, j.key, j.class), (Some(1), None, Continuity::C0));
        assert!((j.time - 1.0).abs() < 1e-12);
        assert!(
            (j.velocity - 100.0 * 2f64.sqrt()).abs() < 1e-9,
            "{}",
            j.velocity
        );
        assert!(j.position < 1e-12);
    }

    #[test]
    fn constant_speed_on_a_polyline_keeps_the_speed_but_not_the_direction() {
        let a = anim(
            r#"{"path": {"kind": "linear", "points": [[0, 0], [100, 0], [100, 300]]}, "duration": 4, "speed": "constant"}"#,
        );
        let [j] = a.motion_continuity()[..] else {
            panic!()
        };
        // Speed L/D = 100 both sides, turned by 90°.
        assert!(
            (j.velocity - 100.0 * 2f64.sqrt()).abs() < 1e-9,
            "{}",
            j.velocity
        );
        assert_eq!(j.class, Continuity::C0);
    }

    #[test]
    fn matching_velocity_gives_one_speed_at_the_joint() {
        let a = anim(
            r#"{"path": {"kind": "natural", "points": [[0, 0], [100, 80], [200, 0]]}, "duration": 2, "keyTimes": [0, 0.5, 2]}"#,
        );
        let [before] = a.motion_continuity()[..] else {
            panic!()
        };
        assert_eq!(before.class, Continuity::G1);
        let timing = a.match_velocity(1).unwrap();
        assert_eq!(a.match_velocity(0), Err(MatchVelocityError::NotAJoint));
        assert_eq!(a.match_velocity(2), Err(MatchVelocityError::NotAJoint));
        let (_, _, [l, r]) = a.sides(&a.moment(before.time, Some(1)));
        // The new timing's slope at the joint: the mean of the two speeds, per length.
        let len = a.path().length();
        let [d_l, _, d_r, _] = timing.key_sides(1);
        assert!((d_l[0] - 0.5 * (l + r) / len).abs() < 1e-12);
        assert!((d_r[0] - d_l[0]).abs() < 1e-12);
    }

    #[test]
    fn joint_timing_passes_the_joints_when_the_motion_does_with_its_speeds() {
        let a = anim(
            r#"{"path": {"kind": "catmull-rom", "points": [[0, 0], [100, 80], [200, 0], [300, 60]], "alpha": 0.5},
                "duration": 3, "keyTimes": [0, 0.5, 2, 3]}"#,
        );
        let timing = a.joint_timing().unwrap();
        let len = a.path().length();
        let arc = a.path().arc_table();
        let times = a.joint_times();
        let keys = timing.keys();
        // Every joint is a key, at its time and its fraction of the length; keys between
        // them where the cubic of two joints would stray.
        for (j, &t) in times.iter().enumerate() {
            let k = keys.iter().find(|k| (k.time - t).abs() < 1e-12).expect("a key at each joint");
            let s = if j == 3 { len } else { arc.distance_at(a.path().segments(), j, 0.0) };
            assert!((k.value[0] - s / len).abs() < 1e-12, "{j}");
        }
        assert!(keys.len() > 4 && keys.len() < 40, "{} keys", keys.len());
        // The track follows the motion's progress within the tolerance (checked at three
        // points a piece; twice that between them, for the fourth-order error's shape).
        for k in 0..3000 {
            let t = 3.0 * k as f64 / 3000.0;
            let e = (timing.value_at(t)[0] - a.distance_at(t) / len).abs();
            assert!(e <= 2.0 * TIMING_TOLERANCE, "at {t}: {e}");
        }
        // Played in place of the keyed timing: the same joints at the same times, and the
        // same speeds on both sides of them (the motion's own, to the arc table's accuracy).
        let mut spec = AnimationSpec::from_data(Data::from_json(
            r#"{"path": {"kind": "catmull-rom", "points": [[0, 0], [100, 80], [200, 0], [300, 60]], "alpha": 0.5}, "duration": 3}"#,
        ).unwrap()).unwrap();
        spec.timing = Some(crate::spec::track::TrackSpec { track: timing.clone(), scalar: true });
        let b = Animation::new(&spec).unwrap();
        for &t in &times[1..3] {
            let (p, q) = (a.position_at(t), b.position_at(t));
            assert!((p - q).length() < 1e-9 * len, "{t}: {p} {q}");
            for dt in [-1e-7, 1e-7] {
                let (u, v) = (a.speed_at(t + dt), b.speed_at(t + dt));
                assert!((u - v).abs() < 1e-4 * u, "{t} {dt}: {u} {v}");
            }
        }
        // A timing track already given is the answer.
        assert_eq!(b.joint_timing().unwrap(), timing);
    }

    #[test]
    fn at_constant_speed_the_joint_timing_is_the_ease_itself() {
        for ease in [r#""linear""#, r#""bounce-out""#, r#""elastic-out""#, r#"{"steps": 6}"#] {
            let json = format!(
                r#"{{"path": {{"kind": "catmull-rom", "points": [[0, 0], [100, 80], [200, 0], [300, 60]], "closed": true}},
                    "duration": 3, "speed": "constant", "ease": {ease}}}"#
            );
            let a = anim(&json);
            let timing = a.joint_timing().unwrap();
            assert_eq!(timing.keys().len(), 2, "{ease}");
            let mut spec = AnimationSpec::from_data(Data::from_json(&json).unwrap()).unwrap();
            spec.timing = Some(crate::spec::track::TrackSpec { track: timing, scalar: true });
            let b = Animation::new(&spec).unwrap();
            for k in 0..=300 {
                let t = 3.0 * k as f64 / 300.0;
                let (p, q) = (a.position_at(t), b.position_at(t));
                assert!((p - q).length() < 1e-9, "{ease} at {t}: {p} {q}");
            }
        }
    }
}

#[cfg(test)]
mod review {
    use super::*;
    use crate::spec::data::Data;
    use crate::spec::AnimationSpec;

    fn anim(json: &str) -> Animation {
        Animation::new(&AnimationSpec::from_data(Data::from_json(json).unwrap()).unwrap()).unwrap()
    }

    const PATH: &str = r#"{"kind": "natural", "points": [[0, 0], [100, 80], [200, 0]]}"#;

    #[test]
    fn jumps_of_the_progress_are_jumps_of_the_position() {
        // A hold timing: the object jumps to the joint at t = 1.
        let a = anim(&format!(
            r#"{{"path": {PATH}, "duration": 2, "timing": {{"keys": [{{"time": 0, "value": 0}},
            {{"time": 1, "value": 0.5}}, {{"time": 2, "value": 1}}], "interpolation": "hold"}}}}"#
        ));
        let c = a.motion_continuity();
        assert!(
            c.iter()
                .any(|x| x.class == Continuity::None && x.position > 50.0),
            "{c:?}"
        );
        // A steps ease jumps at the joints it reaches.
        let a = anim(&format!(
            r#"{{"path": {PATH}, "duration": 2, "ease": {{"steps": 4}}}}"#
        ));
        assert!(a
            .motion_continuity()
            .iter()
            .all(|x| x.class == Continuity::None));
    }

    #[test]
    fn the_seam_of_a_closed_path_joins_the_end_of_a_cycle_to_the_next_start() {
        let spec = r#"{"path": {"kind": "catmull-rom", "closed": true, "points": [[0, 0], [100, 0], [100, 100], [0, 100]]},
            "duration": 4, "keyTimes": [0, 0.5, 2, 3, 4], "loop": "repeat"}"#;
        let a = anim(spec);
        let seam = *a.motion_continuity().last().unwrap();
        assert_eq!((seam.joint, seam.time), (Some(0), 4.0));
        assert_eq!(seam.class, Continuity::G1, "{seam:?}");
        let timing = a.match_velocity(0).unwrap();
        let (_, _, [arrive, _]) = a.sides(&a.moment(4.0, Some(0)));
        let (_, _, [_, leave]) = a.sides(&a.moment(0.0, Some(0)));
        let mean = 0.5 * (arrive + leave) / a.path().length();
        let n = timing.keys().len();
        assert!((timing.key_sides(0)[2][0] - mean).abs() < 1e-12);
        assert!((timing.key_sides(n - 1)[0][0] - mean).abs() < 1e-12);
        // Matching another joint keeps the seam's two speeds.
        let other = a.match_velocity(1).unwrap();
        let len = a.path().length();
        assert!((other.key_sides(0)[2][0] - leave / len).abs() < 1e-12);
        assert!((other.key_sides(n - 1)[0][0] - arrive / len).abs() < 1e-12);
        assert_eq!(other.keys()[n - 1].time, 4.0);
    }

    #[test]
    fn unreached_joints_are_not_moments() {
        let a = anim(&format!(
            r#"{{"path": {PATH}, "duration": 2, "timing": {{"keys": [{{"time": 0, "value": 0}},
            {{"time": 2, "value": 0.3}}], "interpolation": "linear"}}}}"#
        ));
        assert!(a.motion_continuity().iter().all(|x| x.joint.is_none()));
        assert_eq!(
            a.match_velocity(1),
            Err(MatchVelocityError::SameMoment { joint: 2 })
        );
    }
}
