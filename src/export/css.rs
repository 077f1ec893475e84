//! CSS: an ease as a timing function, an animation as `@keyframes`.

use super::number::Num;
use crate::animation::{Animation, LoopMode};
use crate::ease::{Ease, Family, Mode};
use crate::geom::cubic::CubicBez;
use crate::geom::numeric::halve_until;
use crate::spec::error::SpecError;
use crate::track::{Extrapolation, Interpolation, Track};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;
use std::fmt::Write;

/// How far CSS keyframes may stray from the animation, relative to the path's size.
pub const CSS_POSITION_TOLERANCE: f64 = 0.005;

/// The largest gap, in the ease's own units, between an ease and its CSS `linear()` form.
pub const CSS_TOLERANCE: f64 = 0.005;

impl Ease {
    /// The ease as a CSS timing function: `cubic-bezier()` or `steps()` where that is exact
    /// (including smoothstep and the quad and cubic Penner eases, which are cubics in τ),
    /// otherwise `linear()` with stops placed by halving until the polyline is within
    /// [`CSS_TOLERANCE`] of the ease everywhere (checked at 16 points of every piece).
    pub fn to_css(&self) -> String {
        const T: f64 = 1.0 / 3.0;
        let cubic = |y1: f64, y2: f64| Some((T, y1, 2.0 * T, y2));
        let exact = match *self {
            Ease::Linear => return "linear".into(),
            Ease::Steps(n) => return format!("steps({n}, jump-end)"),
            Ease::CubicBezier { x1, y1, x2, y2 } => Some((x1, y1, x2, y2)),
            // With x(s) = s, y is the Bernstein cubic with inner coefficients y1, y2.
            Ease::Smoothstep => cubic(0.0, 1.0),
            Ease::Penner(Family::Quad, Mode::In) => cubic(0.0, T),
            Ease::Penner(Family::Quad, Mode::Out) => cubic(2.0 * T, 1.0),
            Ease::Penner(Family::Cubic, Mode::In) => cubic(0.0, 0.0),
            Ease::Penner(Family::Cubic, Mode::Out) => cubic(1.0, 1.0),
            _ => None,
        };
        if let Some((x1, y1, x2, y2)) = exact {
            let [x1, y1, x2, y2] = [x1, y1, x2, y2].map(Num);
            return format!("cubic-bezier({x1}, {y1}, {x2}, {y2})");
        }
        let mut stops = vec![(0.0, 0.0)];
        // Halved while the chord strays (checked at 16 points of every piece), 12 deep at most.
        let strays = &mut |a: f64, b: f64| {
            let (va, vb) = (self.eval(a), self.eval(b));
            (1..16).any(|k| {
                let t = a + (b - a) * k as f64 / 16.0;
                let chord = va + (vb - va) * (t - a) / (b - a);
                (self.eval(t) - chord).abs() > 0.9 * CSS_TOLERANCE
            })
        };
        halve_until(0.0, 1.0, 12, strays, &mut |b| stops.push((b, self.eval(b))));
        let mut css = String::from("linear(");
        for (i, (t, v)) in stops.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            // Writing to a String cannot fail.
            let _ = write!(css, "{sep}{} {}%", Num(round6(*v)), Num(round6(100.0 * t)));
        }
        css + ")"
    }
}

/// How far the keyframes of a resampled track channel may stray from the track, relative
/// to its [`Track::value_scale`] (its values' range): only channels whose keys or cycles do
/// not fit the animation's cycle are resampled; every other stretch is exact, or an ease's
/// own CSS form ([`Ease::to_css`]).
pub const CSS_TRACK_TOLERANCE: f64 = 1e-3;

/// One keyframe of one property: its offset in [0, 1], the value there, and the timing
/// function of the stretch after it.
#[derive(Clone, Debug, PartialEq)]
pub struct CssKeyframe {
    /// `(t − t₀) / (t_last − t₀)`.
    pub offset: f64,
    /// The property's value: a plain number.
    pub value: f64,
    /// A CSS easing function: `linear`, `steps(1, end)`, `cubic-bezier(…)`, `linear(…)`.
    pub easing: String,
}

/// How keyframes play: `duration` and `delay` in seconds, `iterations` 1 or ∞, and whether
/// every other iteration runs backwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CssTiming {
    /// One iteration, in seconds.
    pub duration: f64,
    /// The time of the first keyframe, in seconds.
    pub delay: f64,
    /// 1, or ∞ for a cycle.
    pub iterations: f64,
    /// `direction: alternate` (mirror, pingpong).
    pub alternate: bool,
}

impl CssTiming {
    /// The `animation` shorthand's value after the name: duration, easing, delay, count,
    /// direction and fill (`both`: the first value before, the last after).
    fn shorthand(&self, name: &str) -> String {
        let count = if self.iterations.is_finite() {
            "1"
        } else {
            "infinite"
        };
        let dir = if self.alternate { " alternate" } else { "" };
        let (d, delay) = (Num(self.duration), Num(self.delay));
        format!("{name} {d}s linear {delay}s {count}{dir} both")
    }
}

/// `Ok` when `property` can name a CSS property whose keyframes carry numbers: a lowercase
/// letter, then lowercase letters and digits with single `-` between words (`opacity`,
/// `z-index`), or a custom property `--name` (letters, digits, `-`, `_`); at most 100
/// characters; not `offset`, `easing` or `composite`, which Web Animations reads as the
/// keyframe's own members.
pub fn css_property(property: &str) -> Result<(), SpecError> {
    let b = property.as_bytes();
    let custom = b.starts_with(b"--");
    // A standard name's `-` must follow a letter or digit and precede a letter or digit.
    let mut prev = if custom { b'-' } else { b'0' };
    let ok = b.len() <= 100
        && b.len() > 1 + usize::from(custom)
        && (custom || b[0].is_ascii_lowercase())
        && b.iter().skip(2 * usize::from(custom)).all(|&c| {
            let word = c.is_ascii_lowercase() || c.is_ascii_digit();
            let fits = word
                || c == b'-' && prev != b'-'
                || custom && (c == b'-' || c == b'_' || c.is_ascii_uppercase());
            prev = c;
            fits
        })
        && (custom || prev != b'-');
    if !ok {
        let rule = "must be a CSS property: lowercase words joined by - (z-index), or a custom property --name (at most 100 characters)";
        return Err(SpecError::new("property", rule));
    }
    if matches!(property, "offset" | "easing" | "composite") {
        let rule = format!(
            "must not be {property}: Web Animations reads it as the keyframe's own {property}"
        );
        return Err(SpecError::new("property", rule));
    }
    Ok(())
}

/// A property's name in a Web Animations keyframe: camel case (`z-index` → `zIndex`), a
/// custom property as it is (CSSOM's "CSS property to IDL attribute").
pub fn idl_name(property: &str) -> String {
    if property.starts_with("--") {
        return property.into();
    }
    let mut up = false;
    let mut out = String::with_capacity(property.len());
    for &c in property.as_bytes() {
        if c != b'-' {
            out.push(char::from(if up { c.to_ascii_uppercase() } else { c }));
        }
        up = c == b'-';
    }
    out
}

/// `Ok` when `name` is a CSS name: a letter or `_`, then letters, digits, `-` or `_`.
fn css_name(name: &str) -> Result<(), SpecError> {
    let ident = name.len() <= 100
        && name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    if ident {
        return Ok(());
    }
    let rule = "must be a CSS name: a letter or _, then letters, digits, - or _ (at most 100)";
    Err(SpecError::new("name", rule))
}

/// `@keyframes name { … }` of one property, each keyframe with its timing function.
fn keyframes_rule(css: &mut String, name: &str, property: &str, frames: &[CssKeyframe]) {
    let _ = writeln!(css, "@keyframes {name} {{");
    for f in frames {
        let (pct, v, e) = (Num(100.0 * f.offset), Num(f.value), &f.easing);
        // Writing to a String cannot fail.
        let _ = writeln!(
            css,
            "  {pct}% {{ {property}: {v}; animation-timing-function: {e}; }}"
        );
    }
    css.push_str("}\n");
}

impl Track {
    /// The track as the keyframes of one CSS property, with how they play: one keyframe per
    /// key at offset `(tᵢ − t₀) / (t_last − t₀)`, its timing function the stretch after it,
    /// exactly: a hold `steps(1, end)`, a linear stretch `linear`, a Bézier stretch one
    /// `cubic-bezier(x1, y1, x2, y2)` of its inner control points normalized to the stretch,
    /// `((t − tᵢ)/Δt, (v − vᵢ)/(vᵢ₊₁ − vᵢ))`, an ease its [`Ease::to_css`] (exact where it can
    /// be, else `linear()` within [`CSS_TOLERANCE`] of the ease). A Bézier stretch whose
    /// keys have the same value (or values so close that the normalized points pass 10⁶)
    /// is split at its extremum by de Casteljau into two such stretches, exact too.
    ///
    /// Before the first key the keyframes hold its value (`fill: both`, the delay is the
    /// first key's time); after the last they hold, repeat (`cycle`) or alternate (`mirror`).
    /// Errors: a vector track (`this`; CSS gives a property's components one timing
    /// function), and `after` `linear` or `cycle-offset`, which CSS cannot play.
    pub fn css_keyframes(&self) -> Result<(Vec<CssKeyframe>, CssTiming), SpecError> {
        if self.dim() != 1 {
            let rule = "must be a track of numbers: a CSS property's keyframes give all its components one timing function (make a track of each)";
            return Err(SpecError::new("this", rule));
        }
        let (iterations, alternate) = match self.after() {
            Extrapolation::Constant => (1.0, false),
            Extrapolation::Cycle => (f64::INFINITY, false),
            Extrapolation::Mirror => (f64::INFINITY, true),
            _ => {
                let rule = "must be constant, cycle or mirror for CSS, which holds, repeats or alternates keyframes";
                return Err(SpecError::new("after", rule));
            }
        };
        let timing = CssTiming {
            duration: self.period(),
            delay: self.start(),
            iterations,
            alternate,
        };
        Ok((self.keyframes_over(self.start(), self.end()), timing))
    }

    /// The keyframes over the window `[w0, w1]`, exact, for a track whose keys lie in it
    /// and which is constant or linear outside them (each a `linear` keyframe).
    fn keyframes_over(&self, w0: f64, w1: f64) -> Vec<CssKeyframe> {
        let v = |t: f64| value(self, t);
        if w1 <= w0 {
            let f = |offset| frame(offset, v(w0), "linear".into());
            return vec![f(0.0), f(1.0)];
        }
        let mut out = Vec::with_capacity(self.keys().len() + 2);
        let push = &mut |t: f64, value: f64, easing: String| {
            out.push(frame((t - w0) / (w1 - w0), value, easing));
        };
        if self.start() > w0 {
            push(w0, v(w0), "linear".into());
        }
        for (k, s) in self.keys().iter().zip(self.to_bezier()) {
            let easing = match k.interpolation {
                Interpolation::Hold => "steps(1, end)".into(),
                Interpolation::Linear => "linear".into(),
                Interpolation::Ease(e) => e.to_css(),
                Interpolation::Bezier => {
                    let p = s.points(0).map(|[t, v]| DVec3::new(t, v, 0.0));
                    bezier(CubicBez::new(p[0], p[1], p[2], p[3]), 1, push);
                    continue;
                }
            };
            push(k.time, k.value[0], easing);
        }
        push(self.end(), v(self.end()), "linear".into());
        if self.end() < w1 {
            push(w1, v(w1), "linear".into());
        }
        out
    }

    /// Linear keyframes over `[w0, w1]`, placed by halving (at least 64 pieces, 18 deep at
    /// most) until the chords stay within [`CSS_TRACK_TOLERANCE`] of the value scale,
    /// floored at [`Track::resolution`] (checked at 16 points of each piece): for a window
    /// the keys do not fit.
    fn resampled_keyframes(&self, w0: f64, w1: f64) -> Vec<CssKeyframe> {
        let v = |t: f64| value(self, t);
        let tol = 0.9 * self.relative_tolerance(CSS_TRACK_TOLERANCE);
        let strays = &mut |a: f64, b: f64| {
            let (va, vb) = (v(a), v(b));
            b - a > (w1 - w0) / 64.0
                || (1..16).any(|k| {
                    let s = k as f64 / 16.0;
                    (v(a + (b - a) * s) - (va + (vb - va) * s)).abs() > tol
                })
        };
        let mut out = vec![frame(0.0, v(w0), "linear".into())];
        let accept = &mut |b: f64| out.push(frame((b - w0) / (w1 - w0), v(b), "linear".into()));
        halve_until(w0, w1, 18, strays, accept);
        out
    }
}

/// The value of a track of numbers at `t`, called rather than inlined (smaller wasm).
#[inline(never)]
fn value(track: &Track, t: f64) -> f64 {
    track.value_at(t)[0]
}

fn frame(offset: f64, value: f64, easing: String) -> CssKeyframe {
    CssKeyframe {
        offset,
        value,
        easing,
    }
}

/// A Bézier stretch `c` in (time, value) as keyframes: its start with one `cubic-bezier()`,
/// or, when its values cannot be normalized (equal end values), its two halves split at
/// its extremum farthest from the start value, `depth` times at most.
fn bezier(c: CubicBez, depth: u32, push: &mut impl FnMut(f64, f64, String)) {
    let [p0, p1, p2, p3] = c.to_array();
    let (dt, dv) = (p3.x - p0.x, p3.y - p0.y);
    let y = [(p1.y - p0.y) / dv, (p2.y - p0.y) / dv];
    // Fails for NaN and infinities too.
    let normal = y[0].abs().max(y[1].abs()) <= 1e6;
    if [p1.y, p2.y, p3.y] == [p0.y; 3] || !normal && depth == 0 {
        return push(p0.x, p0.y, "linear".into());
    }
    if normal {
        let x = [p1.x, p2.x].map(|x| Num(((x - p0.x) / dt).max(0.0).min(1.0)));
        let [y1, y2] = y.map(Num);
        return push(
            p0.x,
            p0.y,
            format!("cubic-bezier({}, {y1}, {}, {y2})", x[0], x[1]),
        );
    }
    // dv/ds ∝ (1 − s)² d₀ + 2 (1 − s) s d₁ + s² d₂ = a s² + b s + d₀.
    let (d0, d1, d2) = (p1.y - p0.y, p2.y - p1.y, p3.y - p2.y);
    let (a, b) = (d0 - 2.0 * d1 + d2, 2.0 * (d1 - d0));
    let root = (b * b - 4.0 * a * d0).max(0.0).sqrt();
    let q = -0.5 * (b + root.copysign(b));
    let far = |s: f64| (c.eval(s).y - p0.y).abs();
    let s = [q / a, d0 / q]
        .into_iter()
        .filter(|s| *s > 0.0 && *s < 1.0)
        .fold(0.5, |best, s| if far(s) > far(best) { s } else { best });
    let (left, right) = c.split(s);
    bezier(left, depth - 1, push);
    bezier(right, depth - 1, push);
}

/// `x` to 6 decimals, without trailing zeros (CSS numbers need no more).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

impl Animation {
    /// CSS `@keyframes` named `name` that move an element along one cycle: `translate`
    /// (and `rotate`) keyframes, linear between them, placed by halving the cycle until the
    /// straight moves between keyframes stay within [`CSS_POSITION_TOLERANCE`] of the
    /// path's size of the animation (checked at 8 points of every piece), and at least
    /// the path's [`crate::Curve::resolution`] (a path of size 0 gets two keyframes). Then
    /// one `@keyframes name-property` for each of [`Animation::css_channels`], each keyframe
    /// with its `animation-timing-function`: a rule of its own, since keyframes of two
    /// properties at one offset with different timing functions would be merged into one.
    /// A comment gives the `animation` declaration that plays them with this loop mode.
    pub fn to_css_keyframes(&self, name: &str) -> Result<String, SpecError> {
        css_name(name)?;
        let d = self.duration();
        let count = match self.looping() {
            LoopMode::Once => "1 forwards",
            LoopMode::Repeat => "infinite",
            LoopMode::Pingpong => "infinite alternate",
        };
        let channels = self.css_channels();
        let mut decl = format!("{name} {}s linear {count}", Num(d));
        for (property, _) in &channels {
            let _ = write!(decl, ", {name}-{property} {}s linear {count}", Num(d));
        }
        let mut css = format!("/* animation: {decl}; */\n@keyframes {name} {{\n");
        for (offset, transform) in self.transform_keyframes(true) {
            let pct = Num((100.0 * offset * 1e4).round() / 1e4);
            // Writing to a String cannot fail.
            let _ = writeln!(css, "  {pct}% {{ transform: {transform}; }}");
        }
        css += "}\n";
        for (property, frames) in &channels {
            keyframes_rule(&mut css, &format!("{name}-{property}"), property, frames);
        }
        Ok(css)
    }

    /// The `transform` at offsets of one cycle (see [`Animation::to_css_keyframes`]);
    /// numbers to 4 decimals when `round`.
    pub fn transform_keyframes(&self, round: bool) -> Vec<(f64, String)> {
        let d = self.duration();
        let tol = self.path().relative_tolerance(CSS_POSITION_TOLERANCE);
        let times = self.sample_times(d * (1.0 - 1e-12), tol);
        let r = |x: f64| Num(if round { (x * 1e4).round() / 1e4 } else { x });
        let mut state = Vec::with_capacity(7);
        let mut out = Vec::with_capacity(times.len());
        // The 2D angle unwrapped from keyframe to keyframe: CSS interpolates the numbers, so
        // an angle that wraps from π to −π between two would turn the element the long way.
        let mut last = f64::NAN;
        for &t in &times {
            state.clear();
            self.state_into(t, &mut state);
            let s = if self.path().dim() == 2 {
                let mut a = state[2];
                if last.is_finite() {
                    a += ((last - a) / TAU + 0.5).floor() * TAU;
                }
                last = a;
                let [x, y, a] = [state[0], state[1], a].map(r);
                format!("translate({x}px, {y}px) rotate({a}rad)")
            } else {
                let q = DQuat::from_xyzw(state[3], state[4], state[5], state[6]);
                let (axis, angle) = q.to_axis_angle();
                let [x, y, z] = [state[0], state[1], state[2]].map(r);
                let [ax, ay, az, a] = [axis.x, axis.y, axis.z, angle].map(r);
                format!("translate3d({x}px, {y}px, {z}px) rotate3d({ax}, {ay}, {az}, {a}rad)")
            };
            out.push((t / d, s));
        }
        out
    }

    /// The channels CSS can carry as properties of their own: the tracks of numbers named
    /// as [`css_property`] allows (not `transform`, the path's), each as keyframes over one
    /// cycle: exact ([`Track::css_keyframes`]' rules) when its keys lie within the cycle and
    /// it is constant or linear outside them, else resampled within
    /// [`CSS_TRACK_TOLERANCE`] of its value scale.
    pub fn css_channels(&self) -> Vec<(&str, Vec<CssKeyframe>)> {
        let d = self.duration();
        let plain =
            |e, at_edge| at_edge || matches!(e, Extrapolation::Constant | Extrapolation::Linear);
        self.scalar_track_channels()
            .filter(|(name, _)| *name != "transform" && css_property(name).is_ok())
            .map(|(name, t)| {
                let (t0, t1) = (t.start(), t.end());
                let exact = t0 >= 0.0
                    && t1 <= d
                    && plain(t.before(), t0 == 0.0)
                    && plain(t.after(), t1 == d);
                let frames = match exact {
                    true => t.keyframes_over(0.0, d),
                    false => t.resampled_keyframes(0.0, d),
                };
                (name, frames)
            })
            .collect()
    }

    /// How the keyframes play: one cycle, repeated (`repeat`) or alternating (`pingpong`).
    pub fn css_timing(&self) -> CssTiming {
        let once = self.looping() == LoopMode::Once;
        CssTiming {
            duration: self.duration(),
            delay: 0.0,
            iterations: if once { 1.0 } else { f64::INFINITY },
            alternate: self.looping() == LoopMode::Pingpong,
        }
    }
}

impl Track {
    /// [`Track::css_keyframes`] as CSS: a comment with the `animation` declaration, then
    /// `@keyframes name { … }` of `property` (see [`css_property`]); `name` a CSS name.
    pub fn to_css_keyframes(&self, name: &str, property: &str) -> Result<String, SpecError> {
        css_name(name)?;
        css_property(property)?;
        let (frames, timing) = self.css_keyframes()?;
        let mut css = format!("/* animation: {}; */\n", timing.shorthand(name));
        keyframes_rule(&mut css, name, property, &frames);
        Ok(css)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::data::Data;
    use crate::spec::track::TrackSpec;
    use crate::spec::AnimationSpec;

    fn track(json: &str) -> Track {
        TrackSpec::from_data(Data::from_json(json).unwrap())
            .unwrap()
            .track
    }

    /// A CSS easing function at progress `p`, as browsers evaluate it.
    fn easing(css: &str, p: f64) -> f64 {
        if css == "linear" {
            return p;
        }
        if css == "steps(1, end)" {
            return if p < 1.0 { 0.0 } else { 1.0 };
        }
        if css.starts_with("linear(") {
            return css_linear(css, p);
        }
        let n: Vec<f64> = css["cubic-bezier(".len()..css.len() - 1]
            .split(", ")
            .map(|x| x.parse().unwrap())
            .collect();
        let [x1, y1, x2, y2] = [n[0], n[1], n[2], n[3]];
        Ease::CubicBezier { x1, y1, x2, y2 }.eval(p)
    }

    /// Keyframes played as Web Animations plays them, at offset `p`.
    fn play(frames: &[CssKeyframe], p: f64) -> f64 {
        let i = frames
            .partition_point(|f| f.offset <= p)
            .clamp(1, frames.len() - 1);
        let (a, b) = (&frames[i - 1], &frames[i]);
        let local = ((p - a.offset) / (b.offset - a.offset)).min(1.0);
        a.value + (b.value - a.value) * easing(&a.easing, local)
    }

    #[test]
    fn a_bezier_stretch_is_one_cubic_bezier_of_its_normalized_handles() {
        // Out handle (0.5, 2) of the key (0, 0), in handle (−1, 0) of the key (2, 4):
        // x1 = 0.5/2, y1 = 2/4, x2 = (2 − 1)/2, y2 = (4 + 0)/4.
        let t = track(
            r#"{"keys":[{"time":0,"value":0,"handles":"free","in":[0,0],"out":[0.5,2]},
                        {"time":2,"value":4,"handles":"free","in":[-1,0],"out":[0,0]}]}"#,
        );
        let (frames, timing) = t.css_keyframes().unwrap();
        assert_eq!(frames.len(), 2);
        assert_eq!(
            frames[0],
            frame(0.0, 0.0, "cubic-bezier(0.25, 0.5, 0.5, 1)".into())
        );
        assert_eq!(frames[1], frame(1.0, 4.0, "linear".into()));
        let want = CssTiming {
            duration: 2.0,
            delay: 0.0,
            iterations: 1.0,
            alternate: false,
        };
        assert_eq!(timing, want);
        for k in 0..=200 {
            let time = 2.0 * k as f64 / 200.0;
            let d = play(&frames, time / 2.0) - t.value_at(time)[0];
            assert!(d.abs() < 1e-12, "{d} at {time}");
        }
    }

    #[test]
    fn hold_linear_and_eases_take_their_own_css_forms() {
        let t = track(
            r#"{"keys":[{"time":1,"value":0,"interpolation":"hold"},
                        {"time":2,"value":1,"interpolation":"linear"},
                        {"time":3,"value":3,"interpolation":"quad-in"},
                        {"time":5,"value":2,"interpolation":"sine-in-out"},
                        {"time":6,"value":0}], "after":"mirror"}"#,
        );
        let (frames, timing) = t.css_keyframes().unwrap();
        let easings: Vec<&str> = frames.iter().map(|f| f.easing.as_str()).collect();
        let quad = "cubic-bezier(0.3333333333333333, 0, 0.6666666666666666, 0.3333333333333333)";
        assert_eq!(easings[..3], ["steps(1, end)", "linear", quad]);
        assert!(easings[3].starts_with("linear(0 0%, "), "{}", easings[3]);
        let offsets: Vec<f64> = frames.iter().map(|f| f.offset).collect();
        assert_eq!(offsets, [0.0, 0.2, 0.4, 0.8, 1.0]);
        assert_eq!((timing.delay, timing.duration), (1.0, 5.0));
        assert!(timing.iterations.is_infinite() && timing.alternate);
        // Exact but for the sine's linear(), within CSS_TOLERANCE of its stretch (Δv = 1).
        for k in 0..=1000 {
            let time = 1.0 + 5.0 * k as f64 / 1000.0;
            let d = (play(&frames, (time - 1.0) / 5.0) - t.value_at(time)[0]).abs();
            let tol = if (5.0..6.0).contains(&time) {
                CSS_TOLERANCE
            } else {
                1e-12
            };
            assert!(d <= tol, "{d} at {time}");
        }
    }

    #[test]
    fn a_stretch_between_equal_values_is_split_at_its_extremum_exactly() {
        // Both keys at 1, the handles make an S: up, then down below 1, then back.
        let t = track(
            r#"{"keys":[{"time":0,"value":1,"handles":"free","in":[0,0],"out":[0.3,2]},
                        {"time":1,"value":1,"handles":"free","in":[-0.3,2],"out":[0,0]}]}"#,
        );
        let (frames, _) = t.css_keyframes().unwrap();
        assert_eq!(frames.len(), 3, "{frames:?}");
        assert!(frames[..2]
            .iter()
            .all(|f| f.easing.starts_with("cubic-bezier(")));
        for k in 0..=1000 {
            let time = k as f64 / 1000.0;
            let d = (play(&frames, time) - t.value_at(time)[0]).abs();
            assert!(d < 1e-9, "{d} at {time}");
        }
        // A flat stretch is linear.
        let flat = track(r#"{"keys":[{"time":0,"value":1},{"time":1,"value":1}]}"#);
        assert_eq!(flat.css_keyframes().unwrap().0[0].easing, "linear");
    }

    #[test]
    fn degenerate_and_unplayable_tracks() {
        let one = track(r#"{"keys":[{"time":3,"value":0.5}]}"#);
        let (frames, timing) = one.css_keyframes().unwrap();
        let still = |offset| frame(offset, 0.5, "linear".into());
        assert_eq!(frames, [still(0.0), still(1.0)]);
        assert_eq!((timing.duration, timing.delay), (0.0, 3.0));
        let vector = track(r#"{"keys":[{"time":0,"value":[0,1]},{"time":1,"value":[1,0]}]}"#);
        assert_eq!(vector.css_keyframes().unwrap_err().field, "this");
        for after in ["linear", "cycle-offset"] {
            let t = track(&format!(
                r#"{{"keys":[{{"time":0,"value":0}},{{"time":1,"value":1}}],"after":"{after}"}}"#
            ));
            assert_eq!(t.css_keyframes().unwrap_err().field, "after");
        }
        let t = track(r#"{"keys":[{"time":0,"value":0},{"time":1,"value":1}],"after":"cycle"}"#);
        let css = t.to_css_keyframes("fade", "opacity").unwrap();
        let head = "/* animation: fade 1s linear 0s infinite both; */\n@keyframes fade {\n  \
                    0% { opacity: 0; animation-timing-function: cubic-bezier(";
        assert!(css.starts_with(head), "{css}");
        assert_eq!(
            t.to_css_keyframes("9", "opacity").unwrap_err().field,
            "name"
        );
        let hostile = [
            "",
            "Opacity",
            "z--index",
            "z-",
            "-x",
            "--",
            "a b",
            "offset",
            "easing",
            "composite",
            "x;y",
            "op\u{e4}city",
            "--x}",
            "opacity:1",
        ];
        for bad in hostile {
            let e = t.to_css_keyframes("fade", bad).unwrap_err();
            assert_eq!(e.field, "property", "{bad}");
        }
        for good in ["opacity", "z-index", "--x", "--my_var-2", "flex-grow"] {
            assert!(css_property(good).is_ok(), "{good}");
        }
        assert_eq!(idl_name("z-index"), "zIndex");
        assert_eq!(idl_name("--z-index"), "--z-index");
        assert_eq!(idl_name("stroke-dash-offset"), "strokeDashOffset");
    }

    #[test]
    fn animation_channels_are_exact_or_resampled_within_the_tolerance() {
        let json = r#"{"path":{"kind":"linear","points":[[0,0],[100,0]]},"duration":2,
            "loop":"repeat","channels":{
              "opacity":{"keys":[{"time":0.5,"value":0},{"time":1.5,"value":1}]},
              "--wave":{"keys":[{"time":0,"value":0},{"time":0.25,"value":3}],"after":"mirror"},
              "not a property":{"keys":[{"time":0,"value":0}]},
              "transform":{"keys":[{"time":0,"value":0}]},
              "scale":{"keys":[{"time":0,"value":[1,1]}]}}}"#;
        let spec = AnimationSpec::from_data(Data::from_json(json).unwrap()).unwrap();
        let a = Animation::new(&spec).unwrap();
        let channels = a.css_channels();
        let names: Vec<&str> = channels.iter().map(|c| c.0).collect();
        assert_eq!(names, ["opacity", "--wave"]);
        // opacity: keys inside the cycle, constant outside: exact, 4 keyframes; the wave
        // mirrors inside the cycle: resampled.
        assert_eq!(channels[0].1.len(), 4);
        for (name, frames) in &channels {
            let t = a.scalar_track_channels().find(|c| c.0 == *name).unwrap().1;
            let tol = match *name {
                "opacity" => 1e-12,
                _ => CSS_TRACK_TOLERANCE * t.value_scale(),
            };
            let mut worst = 0.0f64;
            for k in 0..=20000 {
                let time = 2.0 * k as f64 / 20000.0;
                worst = worst.max((play(frames, time / 2.0) - t.value_at(time)[0]).abs());
            }
            assert!(worst <= tol, "{name}: {worst} > {tol}");
            println!(
                "{name}: {} keyframes, within {worst:e} (tolerance {tol:e})",
                frames.len()
            );
        }
        let css = a.to_css_keyframes("glide").unwrap();
        let head = "/* animation: glide 2s linear infinite, glide-opacity 2s linear infinite, \
                    glide---wave 2s linear infinite; */";
        assert!(css.starts_with(head), "{css}");
        let opacity = "@keyframes glide-opacity {\n  0% { opacity: 0; animation-timing-function: \
                       linear; }\n  25% { opacity: 0; animation-timing-function: cubic-bezier(";
        assert!(css.contains(opacity), "{css}");
    }

    /// Evaluate a CSS `linear()` function the way browsers do: piecewise linear in the stops.
    fn css_linear(css: &str, t: f64) -> f64 {
        let inner = css
            .strip_prefix("linear(")
            .unwrap()
            .strip_suffix(')')
            .unwrap();
        let stops: Vec<(f64, f64)> = inner
            .split(", ")
            .map(|s| {
                let (v, p) = s.split_once(' ').unwrap();
                (
                    p.trim_end_matches('%').parse::<f64>().unwrap() / 100.0,
                    v.parse().unwrap(),
                )
            })
            .collect();
        let i = stops.partition_point(|s| s.0 < t).clamp(1, stops.len() - 1);
        let ((t0, v0), (t1, v1)) = (stops[i - 1], stops[i]);
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }

    #[test]
    fn css_forms_are_exact_or_within_the_tolerance() {
        assert_eq!(Ease::Linear.to_css(), "linear");
        assert_eq!(Ease::Steps(4).to_css(), "steps(4, jump-end)");
        let cb = Ease::CubicBezier {
            x1: 0.25,
            y1: 0.1,
            x2: 0.25,
            y2: 1.0,
        };
        assert_eq!(cb.to_css(), "cubic-bezier(0.25, 0.1, 0.25, 1)");
        // The cubic forms are exact: the CSS curve with those points is the ease itself.
        for name in ["smoothstep", "quad-in", "quad-out", "cubic-in", "cubic-out"] {
            let e = Ease::try_from_name(name).unwrap();
            let css = e.to_css();
            let nums: Vec<f64> = css["cubic-bezier(".len()..css.len() - 1]
                .split(", ")
                .map(|x| x.parse().unwrap())
                .collect();
            let as_css = Ease::CubicBezier {
                x1: nums[0],
                y1: nums[1],
                x2: nums[2],
                y2: nums[3],
            };
            for k in 0..=100 {
                let t = k as f64 / 100.0;
                assert!((as_css.eval(t) - e.eval(t)).abs() < 1e-12, "{name} at {t}");
            }
        }
        for name in Ease::names() {
            let e = Ease::try_from_name(&name).unwrap();
            let css = e.to_css();
            if !css.starts_with("linear(") {
                continue;
            }
            for k in 0..=2000 {
                let t = k as f64 / 2000.0;
                let d = (css_linear(&css, t) - e.eval(t)).abs();
                assert!(d <= CSS_TOLERANCE, "{name} at {t}: {d}");
            }
        }
    }

    #[test]
    fn a_path_oriented_angle_never_jumps_a_turn_between_keyframes() {
        // The default scene of the playground turns past ±π: the keyframes' angles follow on
        // from each other (the review found a jump of 2π between 65.625 % and 68.75 %).
        let data = Data::from_json(
            r#"{"path":{"kind":"catmull-rom","alpha":0.5,"closed":true,"points":[[170,300],[330,120],[560,170],[800,110],[780,440],[480,480],[300,420]]},
                "duration":6,"loop":"repeat","orient":"path"}"#,
        )
        .unwrap();
        let a = Animation::new(&AnimationSpec::from_data(data).unwrap()).unwrap();
        let angles: Vec<f64> = a
            .transform_keyframes(false)
            .iter()
            .map(|(_, t)| {
                let at = t.find("rotate(").unwrap() + 7;
                t[at..t.len() - 4].parse().unwrap()
            })
            .collect();
        assert!(angles.len() > 20);
        for w in angles.windows(2) {
            assert!((w[1] - w[0]).abs() < 1.0, "{} → {}", w[0], w[1]);
        }
    }
}
