//! Per-point channels as tracks of their own: [`Animation::to_tracks`].
//!
//! A per-point channel (a key angle of a 2D path, or a channel given one value per point)
//! is a curve of the path's kind, evaluated where the object is: `v(t) = Cᵢ(lt(t))` in
//! segment `i` at its local `lt`. Between the moments the object passes two joints, `v` is
//! as smooth as the timing; where the timing is keyed with the linear ease (and no timing
//! track), `lt` is affine in time within each segment, so `v` is a cubic in time there.
//!
//! The track is keyed at those moments (the key times themselves when keyed and linear,
//! else [`Animation::joint_times`]) and each stretch between two keys is the cubic in time
//! through `v` at its ends and thirds — a Bézier stretch with both handles a third of it
//! long, whose inner control values are `(−5v₀ + 18v₁ − 9v₂ + 2v₃)/6` and
//! `(2v₀ − 9v₁ + 18v₂ − 5v₃)/6` (the cubic through four equally spaced values, in Bézier
//! form). A cubic is its own fit, so for keyed, linear timing the track *is* the channel,
//! up to rounding. Otherwise each stretch is compared with `v` at three points ([`CHECKS`])
//! and halved until it is within a quarter of [`TO_TRACKS_TOLERANCE`] there (the error of
//! a cubic fit falls as the fourth power of the stretch), at least [`MIN_HALVINGS`] and at
//! most [`MAX_HALVINGS`] times; the halves reuse the values already found (three
//! evaluations a piece). A check by samples, not a proof: a feature of the timing narrower
//! than a piece can fall between its checks (the tests measure the bound at 3,000 times).

use super::{Animation, ChannelValues, Rotations};
use crate::ease::Ease;
use crate::track::{Extrapolation, Handle, HandleMode, Key, Track, MAX_KEYS as MAX_TRACK_KEYS};
use std::fmt;

/// A channel's track stays within `TO_TRACKS_TOLERANCE · max(1, m)` of the per-point
/// channel at the points where it is checked, `m` the largest magnitude among the channel's
/// values at the keys: 1e-6 of a radian, of a unit of scale — a millionth of an object's
/// size, far below a pixel.
pub const TO_TRACKS_TOLERANCE: f64 = 1e-6; // its text is in ToTracksError's message

/// A stretch between two joints is halved at most this often: a piece is then 2⁻³⁶ of it
/// (1.5e-11, wider than a track spec's least gap between keys, 1e-12 of their times). Only
/// the pieces that stray are halved, so this depth is reached only at a jump of the
/// timing (a `steps` ease), which no cubic follows: there the track ramps across the jump
/// within that width instead.
pub const MAX_HALVINGS: u32 = 36;


/// No two keys of a made track are closer than this share of their times (ten times a
/// track spec's least gap, `spec::track::MIN_GAP`, so that `trackData` reads back through
/// `new Track`): a break time closer to the one before is dropped, and a piece this narrow
/// is not halved.
pub const MIN_PIECE: f64 = 1e-11;

/// Whether `b` lies far enough after `a` to be a key of its own ([`MIN_PIECE`]).
fn apart(a: f64, b: f64) -> bool {
    b - a > MIN_PIECE * a.abs().max(b.abs())
}

/// Every stretch between joints is halved at least this often (into 4 pieces) before a
/// piece's checks may end it: so that a feature narrower than the stretch (an ease that
/// turns back near its end) falls between checks less easily.
pub const MIN_HALVINGS: u32 = 2;

/// A piece's fit ends it when within this share of the tolerance at every check.
const CHECK_SHARE: f64 = 0.25;

/// Where a piece's fit is compared with the channel, as fractions of it: the points that,
/// with the piece's ends and thirds, are the ends and thirds of its halves. The error of a
/// cubic through four equally spaced values, `x(x − ⅓)(x − ⅔)(x − 1)` times the fourth
/// derivative over 24, is largest at `½ ± √5/6`; a sixth from an end it is 0.94 of that,
/// and the comparison is with a quarter of the tolerance ([`CHECK_SHARE`]), so that the
/// largest error of a smooth piece is well within it, and one of a piece with a kink (where
/// the timing is held, or a bounce lands) too, up to four times the error at the nearest
/// check.
const CHECKS: [f64; 3] = [1.0 / 6.0, 0.5, 5.0 / 6.0];

/// Why [`Animation::to_tracks`] gave up.
#[derive(Clone, Debug, PartialEq)]
pub enum ToTracksError {
    /// The channel (`None`: the key angles) would need more than [`MAX_TRACK_KEYS`](crate::track::MAX_KEYS) keys.
    TooManyKeys(Option<String>),
}

impl fmt::Display for ToTracksError {
    // Written without `{:e}` or `{:?}`, which would bring the standard float and string
    // formatting into the wasm (25 KB); the tolerance is a constant, so its text is too.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ToTracksError::TooManyKeys(name) = self;
        match name {
            Some(n) => write!(f, "channel \"{n}\"")?,
            None => f.write_str("the key angles")?,
        }
        write!(
            f,
            " would need more than {MAX_TRACK_KEYS} track keys (one at each joint, and more to stay within 1e-6 of the channel)"
        )
    }
}

impl std::error::Error for ToTracksError {}

/// Which per-point values a track is made of, and their number of components.
#[derive(Clone, Copy)]
enum Source {
    Angles,
    Channel(usize, usize),
}

impl Source {
    fn dim(self) -> usize {
        match self {
            Source::Angles => 1,
            Source::Channel(_, dim) => dim,
        }
    }
}

impl Animation {
    /// The same animation with its per-point channels and 2D key angles as tracks of their
    /// own, keyed at the moments the object passes the joints (see the module's docs for
    /// how, and how closely). Tracks, timing and 3D rotations are kept as they are.
    pub fn to_tracks(&self) -> Result<Animation, ToTracksError> {
        let mut sources = Vec::new();
        if let Rotations::Angles { .. } = self.rotations {
            sources.push(Source::Angles);
        }
        for (i, c) in self.channels.iter().enumerate() {
            if let ChannelValues::Path(curve) = &c.values {
                sources.push(Source::Channel(i, curve.dim()));
            }
        }
        let mut out = self.clone();
        if sources.is_empty() {
            return Ok(out);
        }
        // The first channel past the limit: they share their keys, so the first.
        let too_many = || {
            ToTracksError::TooManyKeys(match sources[0] {
                Source::Angles => None,
                Source::Channel(i, _) => Some(self.channels[i].name.clone()),
            })
        };
        let keys = if self.is_keyed() && self.ease == Ease::Linear {
            if self.path.segment_count() >= MAX_TRACK_KEYS {
                return Err(too_many());
            }
            self.exact_keys(&sources)
        } else {
            self.fitted_keys(&sources).ok_or_else(too_many)?
        };
        let c = Extrapolation::Constant;
        for (source, keys) in sources.iter().zip(keys) {
            let track = Track::new(source.dim(), keys, c, c);
            match *source {
                Source::Angles => out.rotations = Rotations::AngleTrack(track),
                Source::Channel(i, _) => out.channels[i].values = ChannelValues::Track(track),
            }
        }
        Ok(out)
    }

    /// Keyed speed and the linear ease: segment `i` runs over `[keyTimes[i], keyTimes[i+1]]`
    /// by its own `t`, affine in time, so each source's stretch is the segment's own cubic:
    /// its Bézier control values, at thirds of the stretch (the angles plus the winding's
    /// share, `winding · u`, linear in `t`).
    fn exact_keys(&self, sources: &[Source]) -> Vec<Vec<Key>> {
        let kt = &self.key_times;
        let m = self.path.segment_count();
        sources
            .iter()
            .map(|&source| {
                let (curve, winding) = match (source, &self.rotations) {
                    (Source::Angles, Rotations::Angles { curve, winding }) => (curve, *winding),
                    (Source::Channel(i, _), _) => match &self.channels[i].values {
                        ChannelValues::Path(curve) => (curve, 0.0),
                        ChannelValues::Track(_) => unreachable!("a per-point source"),
                    },
                    _ => unreachable!("angles are a source only when per point"),
                };
                let control = |i: usize, j: usize| {
                    let b = curve.segments()[i].bez;
                    let p = [b.p0, b.p1, b.p2, b.p3][j].to_array();
                    let line = winding * (i as f64 + j as f64 / 3.0) / m as f64;
                    [p[0] + line, p[1], p[2], 0.0]
                };
                let pieces = (0..m).map(|i| (kt[i + 1], [0, 1, 2, 3].map(|j| control(i, j))));
                keys_of(kt[0], pieces)
            })
            .collect()
    }

    /// Any other timing: the break times halved until a cubic through four values of every
    /// source follows them all (see the module's docs), or `None` past [`MAX_TRACK_KEYS`](crate::track::MAX_KEYS).
    fn fitted_keys(&self, sources: &[Source]) -> Option<Vec<Vec<Key>>> {
        let times = self.break_times();
        let at = |t: f64| self.per_point(sources, t);
        // Each value's tolerance, from the largest of 1 and its source's values at the keys.
        let mut largest = vec![1.0_f64; sources.len()];
        for &t in &times {
            let v = at(t);
            let mut k = 0;
            for (l, s) in largest.iter_mut().zip(sources) {
                for x in &v[k..k + s.dim()] {
                    *l = l.max(x.abs());
                }
                k += s.dim();
            }
        }
        let tolerance: Vec<f64> = sources
            .iter()
            .zip(&largest)
            .flat_map(|(s, l)| std::iter::repeat_n(TO_TRACKS_TOLERANCE * l, s.dim()))
            .collect();
        let mut pieces: Vec<(f64, Fit)> = Vec::new();
        let mut v0 = at(times[0]);
        for w in times.windows(2) {
            let (a, b) = (w[0], w[1]);
            let h = b - a;
            let v3 = at(b);
            let values = [v0, at(a + h / 3.0), at(b - h / 3.0), v3.clone()];
            let mut fit = Fitting {
                at: &at,
                tolerance: &tolerance,
                pieces: &mut pieces,
            };
            fit.piece(a, b, values, 0);
            if pieces.len() >= MAX_TRACK_KEYS {
                return None;
            }
            v0 = v3;
        }
        // Each source's keys from its components of the pieces' control values.
        let mut offset = 0;
        let keys = sources
            .iter()
            .map(|s| {
                let dim = s.dim();
                let part = |p: &[f64]| {
                    let mut v = [0.0; 4];
                    v[..dim].copy_from_slice(&p[offset..offset + dim]);
                    v
                };
                let out = pieces.iter().map(|(end, fit)| (*end, fit.p.each_ref().map(|p| part(p))));
                let keys = keys_of(times[0], out);
                offset += dim;
                keys
            })
            .collect();
        Some(keys)
    }

    /// The moments the object passes the joints, strictly increasing from 0 to the duration
    /// (a joint reached at the same moment as the one before adds none).
    fn break_times(&self) -> Vec<f64> {
        let d = self.duration;
        // The jumps of a steps ease too, where no cubic can follow: each is a stretch's end,
        // crossed within 2⁻³⁶ of that stretch, rather than somewhere inside one, where the
        // checks may fall on its plateaus. Both lists increase: merged.
        let steps = match (&self.timing, self.ease) {
            (None, Ease::Steps(n)) => (1..n).map(|k| d * k as f64 / n as f64).collect(),
            _ => Vec::new(),
        };
        let joints = self.joint_times();
        let (mut i, mut j) = (0, 0);
        let mut times = vec![0.0];
        while i < joints.len() || j < steps.len() {
            let t = if j == steps.len() || (i < joints.len() && joints[i] <= steps[j]) {
                i += 1;
                joints[i - 1]
            } else {
                j += 1;
                steps[j - 1]
            };
            let t = t.max(0.0).min(d);
            if apart(times[times.len() - 1], t) {
                times.push(t);
            }
        }
        // The duration is positive, so there are at least two; a break a hair before it
        // gives way to it.
        let last = times.len() - 1;
        if last > 0 && !apart(times[last], d) {
            times[last] = d;
        } else if d > times[last] {
            times.push(d);
        }
        times
    }

    /// The per-point values of every source at time `time` of the first cycle, run
    /// forwards, one after another.
    ///
    /// The key angles of a closed path carry its winding over every lap the object has
    /// made (`winding · (laps + u)`), where the state's angle counts only this lap's
    /// (`winding · u`): the two differ by whole turns, which look the same, and the track
    /// is continuous where the object crosses the seam (at the end of the cycle, or within
    /// it by an ease that overshoots).
    fn per_point(&self, sources: &[Source], time: f64) -> Vec<f64> {
        let tau = time / self.duration;
        let p = self.place_in_cycle(tau, 1.0, true);
        let mut v = Vec::with_capacity(4 * sources.len());
        for &source in sources {
            match (source, &self.rotations) {
                (Source::Angles, Rotations::Angles { curve, winding }) => {
                    let laps = if self.path.is_closed() {
                        self.progress_at(tau).floor()
                    } else {
                        0.0
                    };
                    v.push(curve.segments()[p.segment].eval(p.t).x + winding * (laps + p.u));
                }
                (Source::Channel(i, dim), _) => {
                    if let ChannelValues::Path(curve) = &self.channels[i].values {
                        let e = curve.segments()[p.segment].eval(p.t).to_array();
                        v.extend_from_slice(&e[..dim]);
                    }
                }
                _ => {}
            }
        }
        v
    }
}

/// Keys from `start` through pieces `(end, control values)`: key `j` at the start of piece
/// `j` (and one at the last end), its out-handle to the piece's first inner control value,
/// its in-handle from the piece before's second, both a third of their piece in time.
fn keys_of(start: f64, pieces: impl Iterator<Item = (f64, [[f64; 4]; 4])>) -> Vec<Key> {
    let mut keys = Vec::new();
    let mut start = start;
    let mut inn = Handle::new(0.0, [0.0; 4]);
    let mut end_value = None;
    for (end, p) in pieces {
        let third = (end - start) / 3.0;
        keys.push(Key::new(start, p[0]).with_handles(HandleMode::Free {
            in_handle: inn,
            out_handle: Handle::new(third, sub(p[1], p[0])),
        }));
        inn = Handle::new(-third, sub(p[2], p[3]));
        end_value = Some(p[3]);
        start = end;
    }
    keys.push(Key::new(start, end_value.unwrap_or([0.0; 4])).with_handles(HandleMode::Free {
        in_handle: inn,
        out_handle: Handle::new(0.0, [0.0; 4]),
    }));
    keys
}

fn sub(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

/// The halving of [`Animation::fitted_keys`]: a piece's fit is checked at a sixth, a half
/// and five sixths of it ([`CHECKS`]); when it strays, those values and the fit's own at the
/// thirds are exactly the values each half needs at its ends and thirds, so a piece costs
/// three evaluations of the channels, whatever its depth.
struct Fitting<'a, F: Fn(f64) -> Vec<f64>> {
    at: &'a F,
    tolerance: &'a [f64],
    pieces: &'a mut Vec<(f64, Fit)>,
}

impl<F: Fn(f64) -> Vec<f64>> Fitting<'_, F> {
    /// The piece from `a` to `b` with its `values` at the ends and thirds, `depth` halvings
    /// deep. Past [`MAX_TRACK_KEYS`] pieces it stops (the caller gives up).
    fn piece(&mut self, a: f64, b: f64, values: [Vec<f64>; 4], depth: u32) {
        if self.pieces.len() >= MAX_TRACK_KEYS {
            return;
        }
        let fit = Fit::new(&values);
        let h = b - a;
        let checks = CHECKS.map(|f| (self.at)(a + h * f));
        let strays = CHECKS.iter().zip(&checks).any(|(&f, want)| {
            let got = fit.eval(f);
            (0..want.len()).any(|j| (got[j] - want[j]).abs() > CHECK_SHARE * self.tolerance[j])
        });
        let m = a + 0.5 * h;
        let narrowest = !apart(a, m) || !apart(m, b);
        if (!strays && depth >= MIN_HALVINGS) || depth == MAX_HALVINGS || narrowest {
            self.pieces.push((b, fit));
            return;
        }
        let [v0, v1, v2, v3] = values;
        let [c1, c2, c3] = checks;
        self.piece(a, m, [v0, c1, v1, c2.clone()], depth + 1);
        self.piece(m, b, [c2, v2, c3, v3], depth + 1);
    }
}

/// The cubic through four equally spaced values of a stretch, as its Bézier control values
/// (every component of every source).
#[derive(Clone)]
struct Fit {
    p: [Vec<f64>; 4],
}

impl Fit {
    fn new(v: &[Vec<f64>; 4]) -> Fit {
        let width = v[0].len();
        let (mut p1, mut p2) = (vec![0.0; width], vec![0.0; width]);
        for j in 0..width {
            let [v0, v1, v2, v3] = [v[0][j], v[1][j], v[2][j], v[3][j]];
            p1[j] = (-5.0 * v0 + 18.0 * v1 - 9.0 * v2 + 2.0 * v3) / 6.0;
            p2[j] = (2.0 * v0 - 9.0 * v1 + 18.0 * v2 - 5.0 * v3) / 6.0;
        }
        Fit {
            p: [v[0].clone(), p1, p2, v[3].clone()],
        }
    }

    /// The cubic at the fraction `f` of its stretch (Bernstein form, for the check).
    fn eval(&self, f: f64) -> Vec<f64> {
        let g = 1.0 - f;
        let [b0, b1, b2, b3] = [g * g * g, 3.0 * f * g * g, 3.0 * f * f * g, f * f * f];
        let [p0, p1, p2, p3] = &self.p;
        (0..p0.len())
            .map(|j| b0 * p0[j] + b1 * p1[j] + b2 * p2[j] + b3 * p3[j])
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::animation::{LoopMode, Speed, Timing};
    use crate::curve::Curve;
    use crate::ease::{Family, Mode};
    use crate::curve::CatmullRom;
    use glam::DVec3;

    fn path(closed: bool) -> Curve {
        let pts: Vec<DVec3> = [
            (170.0, 300.0),
            (330.0, 120.0),
            (560.0, 170.0),
            (800.0, 110.0),
            (780.0, 440.0),
            (480.0, 480.0),
            (300.0, 420.0),
        ]
        .iter()
        .map(|&(x, y)| DVec3::new(x, y, 0.0))
        .collect();
        let cr = CatmullRom {
            alpha: 0.5,
            tension: 0.0,
        };
        Curve::catmull_rom(&pts, cr, closed)
    }

    fn animation(closed: bool, speed: Speed, ease: Ease, looping: LoopMode) -> Animation {
        let p = path(closed);
        let n = 7;
        let angles: Vec<f64> = (0..n).map(|i| (i as f64 * 1.7).sin() * 3.0).collect();
        let scale: Vec<DVec3> = (0..n)
            .map(|i| DVec3::new(1.0 + 0.3 * (i as f64).cos(), 0.0, 0.0))
            .collect();
        let timing = Timing {
            speed,
            ease,
            looping,
            ..Timing::new(6.0)
        };
        Animation::from_path(p, timing)
            .with_angles(&angles)
            .with_channel("scale", &scale, 1, true)
    }

    /// The largest difference of state and channels between `a` and `b` over `n` times of
    /// two cycles.
    fn largest_difference(a: &Animation, b: &Animation, n: usize) -> f64 {
        let mut worst = 0.0_f64;
        let (mut sa, mut sb) = (Vec::new(), Vec::new());
        for k in 0..=n {
            let t = 12.0 * k as f64 / n as f64;
            sa.clear();
            sb.clear();
            a.state_into(t, &mut sa);
            b.state_into(t, &mut sb);
            // The angle (the last number of a 2D state) up to whole turns.
            let turn = std::f64::consts::TAU;
            let da = sa[2] - sb[2];
            worst = worst.max((da - (da / turn).round() * turn).abs());
            for (x, y) in sa[..2].iter().zip(&sb) {
                worst = worst.max((x - y).abs());
            }
            for (x, y) in a.channels_at(t).iter().zip(b.channels_at(t)) {
                assert_eq!(x.0, y.0);
                for (p, q) in x.2.iter().zip(&y.2) {
                    worst = worst.max((p - q).abs());
                }
            }
        }
        worst
    }

    #[test]
    fn keyed_linear_timing_gives_the_channel_itself() {
        for closed in [false, true] {
            for looping in [LoopMode::Once, LoopMode::Repeat, LoopMode::Pingpong] {
                let a = animation(closed, Speed::Keyed, Ease::Linear, looping);
                let b = a.to_tracks().unwrap();
                assert!(matches!(b.rotations, Rotations::AngleTrack(_)));
                assert!(b.track_channels().count() == 1);
                // One key per joint, and the values to rounding (angles up to 3 rad, scales
                // near 1: 1e-12 is a few thousand ulps).
                let joints = a.path().segment_count() + 1;
                let Rotations::AngleTrack(t) = &b.rotations else {
                    unreachable!()
                };
                assert_eq!(t.keys().len(), joints);
                let d = largest_difference(&a, &b, 20_000);
                assert!(d < 1e-12, "closed {closed}, {looping:?}: {d}");
            }
        }
    }

    #[test]
    fn other_timings_stay_within_the_tolerance() {
        let eases = [
            Ease::Linear,
            Ease::Penner(Family::Sine, Mode::InOut),
            Ease::Penner(Family::Back, Mode::InOut),
            Ease::Penner(Family::Bounce, Mode::Out),
            Ease::Penner(Family::Elastic, Mode::Out),
            Ease::Penner(Family::Expo, Mode::In),
            Ease::Accelerate { a: 0.3, d: 0.3 },
            Ease::Steps(6),
        ];
        for closed in [false, true] {
            for speed in [Speed::Keyed, Speed::Constant] {
                for ease in eases {
                    let a = animation(closed, speed, ease, LoopMode::Repeat);
                    let b = a.to_tracks().unwrap();
                    // The bound of the channel with the largest values, the angles (the
                    // scale's is smaller: 1e-6 of values up to 1.3).
                    let Rotations::AngleTrack(t) = &b.rotations else {
                        unreachable!()
                    };
                    let largest = t.keys().iter().fold(1.0_f64, |m, k| m.max(k.value[0].abs()));
                    let d = largest_difference(&a, &b, 20_000);
                    let bound = TO_TRACKS_TOLERANCE * largest;
                    eprintln!("{closed} {speed:?} {ease:?}: {d:.2e} ({} keys)", t.keys().len());
                    assert!(d <= bound, "{closed} {speed:?} {ease:?}: {d} > {bound}");
                }
            }
        }
    }

    /// The largest difference of the channel `name` between `a` and `b` over `n` times of
    /// one cycle, skipping times within `skip` of one of `jumps`.
    fn channel_difference(a: &Animation, b: &Animation, n: usize, jumps: &[f64], skip: f64) -> f64 {
        let d = a.duration();
        (0..=n)
            .map(|k| d * k as f64 / n as f64)
            .filter(|t| jumps.iter().all(|j| (t - j).abs() > skip))
            .map(|t| (a.channels_at(t)[0].2[0] - b.channels_at(t)[0].2[0]).abs())
            .fold(0.0, f64::max)
    }

    fn line(points: &[(f64, f64)], closed: bool) -> Curve {
        let p: Vec<DVec3> = points.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
        Curve::linear(&p, closed)
    }

    fn with_values(path: Curve, timing: Timing, values: &[f64]) -> Animation {
        let v: Vec<DVec3> = values.iter().map(|&x| DVec3::new(x, 0.0, 0.0)).collect();
        Animation::from_path(path, timing).with_channel("c", &v, 1, true)
    }

    #[test]
    fn review_steps_springs_small_values_and_degenerate_paths() {
        // A steps ease: its checks used to fall on its plateaus; its jumps are break times
        // now, crossed within 2⁻³⁶ of a stretch.
        for (n, pts) in [(6, vec![(0.0, 0.0), (1.0, 0.0)]), (100, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)])] {
            let values: Vec<f64> = (0..pts.len()).map(|i| i as f64).collect();
            let timing = Timing { ease: Ease::Steps(n), ..Timing::new(1.0) };
            let a = with_values(line(&pts, false), timing, &values);
            let b = a.to_tracks().unwrap();
            let jumps: Vec<f64> = (1..n).map(|k| k as f64 / n as f64).collect();
            let d = channel_difference(&a, &b, 9_973, &jumps, 1e-9);
            assert!(d <= TO_TRACKS_TOLERANCE * 2.0, "steps({n}): {d}");
            // Its keys read back as a spec's: none closer than MIN_PIECE (a joint found a
            // rounding from a jump once gave two keys 2.8e-14 s apart).
            for (_, _, t) in b.track_channels() {
                for w in t.keys().windows(2) {
                    let gap = crate::spec::track::MIN_GAP * w[1].time.abs();
                    assert!(w[1].time - w[0].time >= gap, "steps({n}): keys at {} and {}", w[0].time, w[1].time);
                }
            }
        }
        // The page's case: a closed centripetal loop at keyed speed, steps(6) and steps(100).
        for n in [6, 100] {
            let pts = [(170.0, 300.0), (330.0, 120.0), (560.0, 170.0), (800.0, 110.0), (780.0, 440.0), (480.0, 480.0), (300.0, 420.0)];
            let options = crate::curve::CatmullRom { alpha: 0.5, tension: 0.0 };
            let path = Curve::catmull_rom(&pts.map(|(x, y)| DVec3::new(x, y, 0.0)), options, true);
            let timing = Timing { ease: Ease::Steps(n), ..Timing::new(6.0) };
            let b = with_values(path, timing, &[1.0, 1.3, 1.0, 1.6, 1.0, 0.8, 1.0]).to_tracks().unwrap();
            for (_, _, t) in b.track_channels() {
                for w in t.keys().windows(2) {
                    let gap = crate::spec::track::MIN_GAP * w[1].time.abs();
                    assert!(w[1].time - w[0].time >= gap, "steps({n}): keys at {} and {}", w[0].time, w[1].time);
                }
            }
        }
        // A spring not settled by the end, on an open path: it turns back after its first
        // arrival, between the checks of one stretch.
        let spring = Ease::Spring { spring: crate::spring::Spring::from_bounce(0.45, 0.95), seconds: None };
        let path = line(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], false);
        let a = with_values(path, Timing { ease: spring, ..Timing::new(1.0) }, &[0.0, 1.0, 2.0]);
        let d = channel_difference(&a, &a.to_tracks().unwrap(), 9_973, &[1.0], 1e-9);
        assert!(d <= 2.0 * TO_TRACKS_TOLERANCE, "spring: {d}");
        // Values far below 1: the tolerance is 1e-6 absolute there.
        let path = line(&[(0.0, 0.0), (1000.0, 0.0), (0.0, 1000.0)], true);
        let expo = Ease::Penner(Family::Expo, Mode::InOut);
        let a = with_values(path, Timing { ease: expo, ..Timing::new(1.0) }, &[-3.46e-4, 2.4e-4, 4.2e-4]);
        let d = channel_difference(&a, &a.to_tracks().unwrap(), 9_973, &[], 0.0);
        assert!(d <= TO_TRACKS_TOLERANCE, "small values: {d}");
        // A repeated point at constant speed with a spring that has not moved by the end:
        // an answer or the error, at once, never the 4 GB the halving once took.
        let path = line(&[(0.0, 0.0), (0.0, 0.0), (1.0, 0.0)], false);
        let slow = Ease::Spring { spring: crate::spring::Spring::new(1.0, 7.66), seconds: Some(1e-6) };
        let timing = Timing { speed: Speed::Constant, ease: slow, ..Timing::new(1e-6) };
        let a = with_values(path, timing, &[0.0, 1.0, 2.0]);
        let start = std::time::Instant::now();
        let _ = a.to_tracks();
        assert!(start.elapsed().as_secs_f64() < 5.0, "took {:?}", start.elapsed());
    }

    #[test]
    fn no_track_has_more_keys_than_a_spec_may() {
        // Keyed linear timing keys each joint: a path of MAX_TRACK_KEYS points fits, one
        // more does not (the track could not be read back through `trackData`).
        for (n, fits) in [(MAX_TRACK_KEYS, true), (MAX_TRACK_KEYS + 1, false)] {
            let pts: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, (i % 7) as f64)).collect();
            let values: Vec<f64> = (0..n).map(|i| (i % 3) as f64).collect();
            let b = with_values(line(&pts, false), Timing::new(1.0), &values).to_tracks();
            match b {
                Ok(b) => {
                    assert!(fits, "{n} points made a track");
                    let keys = b.track_channels().next().unwrap().2.keys().len();
                    assert_eq!(keys, n);
                }
                Err(e) => {
                    assert!(!fits, "{n} points: {e}");
                    assert!(e.to_string().starts_with("channel \"c\" would need more than 131072 track keys"), "{e}");
                }
            }
        }
    }

    #[test]
    fn tracks_and_3d_rotations_are_kept() {
        // Nothing per point: the same animation.
        let a = Animation::from_path(path(false), Timing::new(2.0));
        let b = a.to_tracks().unwrap();
        assert!(matches!(b.rotations, Rotations::None));
        assert_eq!(largest_difference(&a, &b, 100), 0.0);
    }
}
