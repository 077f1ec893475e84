//! CSS: an ease as a timing function, an animation as `@keyframes`.

use super::number::Num;
use crate::animation::{Animation, LoopMode};
use crate::ease::{Ease, Family, Mode};
use crate::geom::numeric::halve_until;
use crate::spec::error::SpecError;
use glam::DQuat;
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

/// `x` to 6 decimals, without trailing zeros (CSS numbers need no more).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

impl Animation {
    /// CSS `@keyframes` named `name` that move an element along one cycle: `translate`
    /// (and `rotate`) keyframes, linear between them, placed by halving the cycle until the
    /// straight moves between keyframes stay within [`CSS_POSITION_TOLERANCE`] of the
    /// path's size of the animation (checked at 8 points of every piece), and at least
    /// the path's [`crate::Curve::resolution`] (a path of size 0 gets two keyframes). A comment gives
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
        let d = self.duration();
        let tol = self.path().relative_tolerance(CSS_POSITION_TOLERANCE);
        let times = self.sample_times(d * (1.0 - 1e-12), tol);
        let count = match self.looping() {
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
            // Writing to a String cannot fail.
            let _ = if self.path().dim() == 2 {
                writeln!(
                    css,
                    "  {pct}% {{ transform: translate({}px, {}px) rotate({}rad); }}",
                    r(state[0]),
                    r(state[1]),
                    r(state[2])
                )
            } else {
                let q = DQuat::from_xyzw(state[3], state[4], state[5], state[6]);
                let (axis, angle) = q.to_axis_angle();
                writeln!(
                    css,
                    "  {pct}% {{ transform: translate3d({}px, {}px, {}px) rotate3d({}, {}, {}, {}rad); }}",
                    r(state[0]),
                    r(state[1]),
                    r(state[2]),
                    r(axis.x),
                    r(axis.y),
                    r(axis.z),
                    r(angle)
                )
            };
        }
        css += "}\n";
        Ok(css)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
