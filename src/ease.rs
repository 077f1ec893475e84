//! Easing: the distance–time profile, a map of normalized time `τ ∈ [0, 1]` to the
//! fraction of the way travelled, with `ease(0) = 0` and `ease(1) = 1` exactly.
//!
//! Every ease is written once, over [`Dual`] numbers, so its derivative (the speed
//! profile) comes with its value and cannot disagree with it.

use crate::geom::numeric::{solve_increasing, Tolerance};
use crate::spring::Spring;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A value and its derivative with respect to `τ`: forward-mode differentiation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual {
    /// The value.
    pub v: f64,
    /// The derivative.
    pub d: f64,
}

impl Dual {
    /// The value `v` with derivative `d`.
    pub const fn new(v: f64, d: f64) -> Self {
        Dual { v, d }
    }
    /// A constant: derivative 0.
    pub const fn constant(v: f64) -> Self {
        Dual { v, d: 0.0 }
    }
    fn sin(self) -> Self {
        Dual::new(self.v.sin(), self.d * self.v.cos())
    }
    fn cos(self) -> Self {
        Dual::new(self.v.cos(), -self.d * self.v.sin())
    }
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        Dual::new(r, if r > 0.0 { self.d / (2.0 * r) } else { 0.0 })
    }
    /// `2^self`.
    fn exp2(self) -> Self {
        let e = self.v.exp2();
        Dual::new(e, self.d * e * std::f64::consts::LN_2)
    }
    fn powi(self, n: i32) -> Self {
        Dual::new(self.v.powi(n), self.d * n as f64 * self.v.powi(n - 1))
    }
}

macro_rules! dual_ops {
    ($($tr:ident $f:ident $body:expr;)*) => {$(
        impl std::ops::$tr for Dual {
            type Output = Dual;
            fn $f(self, o: Dual) -> Dual {
                let f: fn(Dual, Dual) -> Dual = $body;
                f(self, o)
            }
        }
        impl std::ops::$tr<f64> for Dual {
            type Output = Dual;
            fn $f(self, o: f64) -> Dual {
                std::ops::$tr::$f(self, Dual::constant(o))
            }
        }
        impl std::ops::$tr<Dual> for f64 {
            type Output = Dual;
            fn $f(self, o: Dual) -> Dual {
                std::ops::$tr::$f(Dual::constant(self), o)
            }
        }
    )*};
}

dual_ops! {
    Add add |a, b| Dual::new(a.v + b.v, a.d + b.d);
    Sub sub |a, b| Dual::new(a.v - b.v, a.d - b.d);
    Mul mul |a, b| Dual::new(a.v * b.v, a.d * b.v + a.v * b.d);
    Div div |a, b| Dual::new(a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v));
}

impl std::ops::Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual::new(-self.v, -self.d)
    }
}

/// Robert Penner's easing families.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `τ²`.
    Quad,
    /// `τ³`.
    Cubic,
    /// `τ⁴`.
    Quart,
    /// `τ⁵`.
    Quint,
    /// `1 − cos(πτ/2)`.
    Sine,
    /// `2^(10(τ − 1))`.
    Expo,
    /// `1 − √(1 − τ²)`.
    Circ,
    /// Overshooting back first (Penner's `s = 1.70158`).
    Back,
    /// A decaying spring (period 0.3).
    Elastic,
    /// Bounces (Penner's four arcs).
    Bounce,
}

/// Which end of the motion a Penner ease shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The family's curve.
    In,
    /// Mirrored: `1 − f(1 − τ)`.
    Out,
    /// The first half in, the second out.
    InOut,
}

/// A distance–time profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ease {
    /// `τ`.
    Linear,
    /// `(sin(πτ − π/2) + 1) / 2`.
    Sine,
    /// `3τ² − 2τ³`.
    Smoothstep,
    /// Constant acceleration over the first fraction `a` of the time, cruise, constant
    /// deceleration over the last `d`; the velocity is continuous (Parent, *Computer
    /// Animation*, §3.2.4).
    Accelerate {
        /// The fraction of the time spent accelerating.
        a: f64,
        /// The fraction spent decelerating (`a + d ≤ 1`).
        d: f64,
    },
    /// Sinusoidal ease-in to `k1`, constant speed, sinusoidal ease-out from `k2` (Parent,
    /// *Computer Animation*, §3.2.4), velocity continuous.
    SineCruise {
        /// The end of the ease-in (`0 ≤ k1 ≤ k2 ≤ 1`).
        k1: f64,
        /// The start of the ease-out.
        k2: f64,
    },
    /// CSS's `cubic-bezier(x1, y1, x2, y2)`: the Bézier from (0, 0) to (1, 1), `y` at the
    /// parameter whose `x` is `τ`, solved to 1e-12.
    CubicBezier {
        /// The first control point's time, in `[0, 1]`.
        x1: f64,
        /// Its value.
        y1: f64,
        /// The second control point's time, in `[0, 1]`.
        x2: f64,
        /// Its value.
        y2: f64,
    },
    /// CSS's `steps(n)` (jump-end): `⌊nτ⌋ / n`.
    Steps(u32),
    /// A Penner ease with his constants.
    Penner(Family, Mode),
    /// A damped spring from 0 toward 1 ([`Spring`], solved exactly), at `τ · seconds` of
    /// its own time: `Some(seconds)` for a spring whose constants are per second (an
    /// animation or a track stretch sets `seconds` to its duration, see
    /// [`Ease::with_duration`]; 1 until then), `None` for one whose time unit is the
    /// duration itself (`{ bounce, settle }`). At `τ = 1` the ease is 1: a spring that has
    /// not settled by then jumps the rest of the way.
    Spring {
        /// The oscillator.
        spring: Spring,
        /// Seconds per unit of `τ`, or `None`: `τ` itself.
        seconds: Option<f64>,
    },
}

const BACK_S: f64 = 1.701_58;
const ELASTIC_PERIOD: f64 = 0.3;
/// The largest `steps` count accepted.
pub const MAX_STEPS: u32 = 1 << 20;

impl Ease {
    /// The ease at `τ` (clamped to [0, 1]) with its derivative `d ease / dτ`.
    pub fn eval_dual(&self, tau: f64) -> Dual {
        if tau <= 0.0 {
            return Dual::new(0.0, self.eval_raw(Dual::new(0.0, 1.0)).d);
        }
        if tau >= 1.0 {
            return Dual::new(1.0, self.eval_raw(Dual::new(1.0, 1.0)).d);
        }
        self.eval_raw(Dual::new(tau, 1.0))
    }

    /// The ease at `τ`, exact at 0 and 1.
    pub fn eval(&self, tau: f64) -> f64 {
        self.eval_dual(tau).v
    }

    /// The ease at `τ = k / (count − 1)`, `k = 0 … count − 1` (`count ≥ 2`): `eval` at each
    /// τ, within the tolerance of its solve. A cubic-bezier ease starts each solve of
    /// `x(s) = τ` from the one before, extrapolated from the two before, which takes one or two Newton steps where a cold start takes five.
    pub fn sample(&self, count: usize) -> Vec<f64> {
        let last = count.max(2) - 1;
        let tau = |k: usize| k as f64 / last as f64;
        match *self {
            Ease::CubicBezier { x1, y1, x2, y2 } => {
                let c = CubicEase::new(x1, y1, x2, y2);
                // The last two solutions, extrapolated, start the next solve.
                let (mut before, mut s) = (0.0f64, 0.0f64);
                (0..=last)
                    .map(|k| match k {
                        0 => 0.0,
                        _ if k == last => 1.0,
                        _ => {
                            let t = tau(k);
                            let guess = (2.0 * s - before).max(s).min(1.0);
                            (before, s) = (s, c.solve(t, s, guess));
                            c.y.at(s)
                        }
                    })
                    .collect()
            }
            _ => (0..=last).map(|k| self.eval(tau(k))).collect(),
        }
    }

    /// Whether the ease never decreases (all but back, elastic and bounce).
    pub fn is_monotone(&self) -> bool {
        match self {
            Ease::Penner(f, _) => !matches!(f, Family::Back | Family::Elastic | Family::Bounce),
            Ease::CubicBezier { y1, y2, .. } => {
                (0.0..=1.0).contains(y1) && (0.0..=1.0).contains(y2)
            }
            // At least critically damped, released toward the target: x′ ≥ 0 throughout.
            Ease::Spring { spring, .. } => {
                spring.damping_ratio() >= 1.0 && spring.velocity >= 0.0
            }
            _ => true,
        }
    }

    fn eval_raw(&self, t: Dual) -> Dual {
        match *self {
            Ease::Linear => t,
            Ease::Sine => ((PI * t - FRAC_PI_2).sin() + 1.0) * 0.5,
            Ease::Smoothstep => t * t * (3.0 - 2.0 * t),
            Ease::Accelerate { a, d } => accelerate(t, a, d),
            Ease::SineCruise { k1, k2 } => sine_cruise(t, k1, k2),
            Ease::CubicBezier { x1, y1, x2, y2 } => cubic_bezier(t, x1, y1, x2, y2),
            Ease::Steps(n) => Dual::constant((t.v * n as f64).floor() / n as f64),
            Ease::Penner(family, mode) => penner(family, mode, t),
            Ease::Spring { spring, seconds } => {
                let k = seconds.unwrap_or(1.0);
                let (x, dx) = spring.eval(t.v * k);
                Dual::new(x, dx * k * t.d)
            }
        }
    }

    /// The same ease for an animation or stretch of `duration` seconds: a spring whose
    /// constants are per second runs for that long; every other ease is unit-free.
    pub fn with_duration(self, duration: f64) -> Ease {
        match self {
            Ease::Spring {
                spring,
                seconds: Some(_),
            } => Ease::Spring {
                spring,
                seconds: Some(duration),
            },
            e => e,
        }
    }

}

fn accelerate(t: Dual, a: f64, d: f64) -> Dual {
    // Peak speed v: the area under the trapezoid of speeds is 1.
    let v = 1.0 / (1.0 - 0.5 * a - 0.5 * d);
    if t.v < a {
        v * t * t / (2.0 * a)
    } else if t.v <= 1.0 - d {
        v * (t - 0.5 * a)
    } else {
        let r = 1.0 - t;
        1.0 - v * r * r / (2.0 * d)
    }
}

fn sine_cruise(t: Dual, k1: f64, k2: f64) -> Dual {
    let f = k1 * 2.0 / PI + (k2 - k1) + (1.0 - k2) * 2.0 / PI;
    let s = if t.v < k1 {
        k1 * (2.0 / PI) * ((t / k1 * FRAC_PI_2 - FRAC_PI_2).sin() + 1.0)
    } else if t.v <= k2 {
        k1 * 2.0 / PI + (t - k1)
    } else {
        k1 * 2.0 / PI
            + (k2 - k1)
            + (1.0 - k2) * (2.0 / PI) * ((t - k2) / (1.0 - k2) * FRAC_PI_2).sin()
    };
    s / f
}

/// The Bernstein cubic with end values 0 and 1 and inner values `p1`, `p2`, in power
/// form: `B(s) = ((a s + b) s + c) s` with `c = 3 p1`, `b = 3 p2 − 6 p1`, `a = 1 − b − c`.
#[derive(Clone, Copy)]
struct Unit3 {
    a: f64,
    b: f64,
    c: f64,
}

impl Unit3 {
    fn new(p1: f64, p2: f64) -> Self {
        let (c, b) = (3.0 * p1, 3.0 * p2 - 6.0 * p1);
        Unit3 {
            a: 1.0 - b - c,
            b,
            c,
        }
    }
    fn at(self, s: f64) -> f64 {
        ((self.a * s + self.b) * s + self.c) * s
    }
    fn slope(self, s: f64) -> f64 {
        (3.0 * self.a * s + 2.0 * self.b) * s + self.c
    }
    /// `B″(s)`.
    fn second(self, s: f64) -> f64 {
        6.0 * self.a * s + 2.0 * self.b
    }
}

/// CSS's `cubic-bezier(x1, y1, x2, y2)`: the curve `(x(s), y(s))` from (0, 0) to (1, 1), and
/// the ease is `y` where `x(s) = τ`.
#[derive(Clone, Copy)]
struct CubicEase {
    x: Unit3,
    y: Unit3,
}

impl CubicEase {
    fn new(x1: f64, y1: f64, x2: f64, y2: f64) -> Self {
        CubicEase {
            x: Unit3::new(x1, x2),
            y: Unit3::new(y1, y2),
        }
    }

    /// The `s ∈ [lo, 1]` with `|x(s) − τ| ≤ 1e-15`, starting from `s0`: `x` is monotone for
    /// `x1, x2 ∈ [0, 1]`, so Newton's method, with bisection of the bracket as the fallback.
    fn solve(self, tau: f64, lo: f64, s0: f64) -> f64 {
        // After a Newton step |x(s) − τ| ≤ max|x″| f² / (2x′²), the max over the step (x″
        // is linear, so at one of its ends): within half the tolerance, the step is the
        // answer without another evaluation.
        let tol = Tolerance {
            value: 1e-15,
            step_error: 0.5e-15,
            step: 0.0,
            width: 1e-15,
            iterations: 100,
        };
        let x = self.x;
        let f = |s: f64| x.at(s) - tau;
        solve_increasing(
            f,
            |s| x.slope(s),
            |s| x.second(s).abs(),
            s0,
            (lo, 1.0),
            &tol,
        )
        .0
    }

    /// The ease at `t` from the solution `s`, with `dy/dτ = y′(s) / x′(s)` chained onto
    /// `t`'s own derivative.
    fn at(self, t: Dual, s: f64) -> Dual {
        let dx = self.x.slope(s);
        let slope = if dx > 0.0 { self.y.slope(s) / dx } else { 0.0 };
        Dual::new(self.y.at(s), slope * t.d)
    }
}

fn cubic_bezier(t: Dual, x1: f64, y1: f64, x2: f64, y2: f64) -> Dual {
    let c = CubicEase::new(x1, y1, x2, y2);
    c.at(t, c.solve(t.v, 0.0, t.v))
}

fn bounce_out(t: Dual) -> Dual {
    const N: f64 = 7.5625;
    const D: f64 = 2.75;
    if t.v < 1.0 / D {
        N * t * t
    } else if t.v < 2.0 / D {
        let u = t - 1.5 / D;
        N * u * u + 0.75
    } else if t.v < 2.5 / D {
        let u = t - 2.25 / D;
        N * u * u + 0.9375
    } else {
        let u = t - 2.625 / D;
        N * u * u + 0.984_375
    }
}

/// The "in" shape of each family; "out" and "in-out" follow from it except where Penner
/// gave in-out its own constants (back, elastic).
fn penner_in(f: Family, t: Dual) -> Dual {
    match f {
        Family::Quad => t.powi(2),
        Family::Cubic => t.powi(3),
        Family::Quart => t.powi(4),
        Family::Quint => t.powi(5),
        Family::Sine => 1.0 - (t * FRAC_PI_2).cos(),
        Family::Expo => {
            if t.v == 0.0 {
                Dual::constant(0.0)
            } else {
                (10.0 * (t - 1.0)).exp2()
            }
        }
        Family::Circ => 1.0 - (1.0 - t * t).sqrt(),
        Family::Back => back_in(t, BACK_S),
        Family::Elastic => elastic_in(t, ELASTIC_PERIOD),
        Family::Bounce => 1.0 - bounce_out(1.0 - t),
    }
}

fn back_in(t: Dual, s: f64) -> Dual {
    t * t * ((s + 1.0) * t - s)
}

/// Penner's elastic with amplitude 1: `−2^{10(t−1)} sin((t − 1 − p/4) 2π / p)`.
fn elastic_in(t: Dual, p: f64) -> Dual {
    if t.v == 0.0 || t.v == 1.0 {
        return Dual::new(t.v, 0.0);
    }
    -(10.0 * (t - 1.0)).exp2() * ((t - 1.0 - p / 4.0) * (TAU / p)).sin()
}

fn penner(f: Family, mode: Mode, t: Dual) -> Dual {
    match mode {
        Mode::In => penner_in(f, t),
        Mode::Out if f == Family::Bounce => bounce_out(t),
        Mode::Out => 1.0 - penner_in(f, 1.0 - t),
        Mode::InOut => {
            let (inner, scale): (fn(Dual) -> Dual, bool) = match f {
                Family::Back => (|t| back_in(t, BACK_S * 1.525), true),
                Family::Elastic => (|t| elastic_in(t, ELASTIC_PERIOD * 1.5), true),
                _ => (|t| t, false),
            };
            let g = |t: Dual| if scale { inner(t) } else { penner_in(f, t) };
            if t.v < 0.5 {
                0.5 * g(2.0 * t)
            } else {
                1.0 - 0.5 * g(2.0 - 2.0 * t)
            }
        }
    }
}

const FAMILIES: [(&str, Family); 10] = [
    ("quad", Family::Quad),
    ("cubic", Family::Cubic),
    ("quart", Family::Quart),
    ("quint", Family::Quint),
    ("sine", Family::Sine),
    ("expo", Family::Expo),
    ("circ", Family::Circ),
    ("back", Family::Back),
    ("elastic", Family::Elastic),
    ("bounce", Family::Bounce),
];

impl Ease {
    /// Every ease that has a name: "linear", "sine", "smoothstep" and the Penner names.
    pub fn names() -> Vec<String> {
        let mut out = vec!["linear".to_string(), "sine".into(), "smoothstep".into()];
        for (f, _) in FAMILIES {
            for m in ["in", "out", "in-out"] {
                out.push(format!("{f}-{m}"));
            }
        }
        out
    }

    /// The ease called `name`.
    pub fn try_from_name(name: &str) -> Option<Ease> {
        match name {
            "linear" => return Some(Ease::Linear),
            "sine" => return Some(Ease::Sine),
            "smoothstep" => return Some(Ease::Smoothstep),
            _ => {}
        }
        let (family, mode) = name.split_once('-')?;
        let family = FAMILIES.iter().find(|(n, _)| *n == family)?.1;
        let mode = match mode {
            "in" => Mode::In,
            "out" => Mode::Out,
            "in-out" => Mode::InOut,
            _ => return None,
        };
        Some(Ease::Penner(family, mode))
    }

    /// The ease's name, for the eases that have one ([`Ease::try_from_name`]'s inverse).
    pub fn name(&self) -> Option<String> {
        match *self {
            Ease::Linear => Some("linear".into()),
            Ease::Sine => Some("sine".into()),
            Ease::Smoothstep => Some("smoothstep".into()),
            Ease::Penner(family, mode) => {
                let f = FAMILIES.iter().find(|(_, g)| *g == family)?.0;
                let m = ["in", "out", "in-out"][mode as usize];
                Some(format!("{f}-{m}"))
            }
            _ => None,
        }
    }

}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_numbers_differentiate() {
        let t = Dual::new(0.3, 1.0);
        let f = (t * t).sin() / (1.0 + t);
        let h = 1e-6;
        let g = |x: f64| (x * x).sin() / (1.0 + x);
        assert!((f.d - (g(0.3 + h) - g(0.3 - h)) / (2.0 * h)).abs() < 1e-9);
    }

    #[test]
    fn cubic_bezier_solves_x_to_its_tolerance() {
        // x1, x2 over [0, 1] in steps of 1/8 (flat ends, inflections, near-steps), τ dense.
        for i in 0..=8 {
            for j in 0..=8 {
                let c = CubicEase::new(i as f64 / 8.0, 0.3, j as f64 / 8.0, 0.7);
                for k in 0..=1000 {
                    let tau = k as f64 / 1000.0;
                    let s = c.solve(tau, 0.0, tau);
                    let err = (c.x.at(s) - tau).abs();
                    assert!(err <= 1e-15, "x1 {i}/8, x2 {j}/8, τ {tau}: {err:e}");
                }
            }
        }
    }

    #[test]
    fn sampling_matches_eval() {
        let beziers = [
            (0.25, 0.1, 0.25, 1.0),
            (0.0, 0.0, 1.0, 1.0),
            (0.42, 0.0, 0.58, 1.0),
            (0.0, 1.0, 0.0, 1.0),
        ];
        let mut eases: Vec<Ease> = beziers
            .iter()
            .map(|&(x1, y1, x2, y2)| Ease::CubicBezier { x1, y1, x2, y2 })
            .collect();
        eases.push(Ease::Sine);
        for e in eases {
            for n in [2, 3, 10, 1001] {
                let v = e.sample(n);
                assert_eq!(v.len(), n);
                assert_eq!((v[0], v[n - 1]), (0.0, 1.0));
                for (k, y) in v.iter().enumerate() {
                    // Both solves stop within 1e-15 of τ in x; y differs by at most the
                    // slope (≤ 3 max|y′| / min x′ here) times that.
                    let want = e.eval(k as f64 / (n - 1) as f64);
                    assert!((y - want).abs() <= 1e-11, "{e:?} {k}/{n}: {y} vs {want}");
                }
            }
        }
    }

    #[test]
    fn names_parse_and_unknown_names_do_not() {
        for n in Ease::names() {
            assert!(Ease::try_from_name(&n).is_some(), "{n}");
        }
        assert_eq!(Ease::names().len(), 33);
        assert!(Ease::try_from_name("cubic").is_none());
        assert!(Ease::try_from_name("cubic-sideways").is_none());
    }
}
