//! Easing: the distance–time profile, a map of normalized time `τ ∈ [0, 1]` to the
//! fraction of the way travelled, with `ease(0) = 0` and `ease(1) = 1` exactly.
//!
//! Every ease is written once, over [`Dual`] numbers, so its derivative (the speed
//! profile) comes with its value and cannot disagree with it.

use crate::data::{self, Data};
use crate::error::SpecError;
use crate::number::Num;
use crate::spring::Spring;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A value and its derivative with respect to `τ`: forward-mode differentiation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual {
    pub v: f64,
    pub d: f64,
}

impl Dual {
    pub const fn new(v: f64, d: f64) -> Self {
        Dual { v, d }
    }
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
    Quad,
    Cubic,
    Quart,
    Quint,
    Sine,
    Expo,
    Circ,
    Back,
    Elastic,
    Bounce,
}

/// Which end of the motion a Penner ease shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    In,
    Out,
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
    Accelerate { a: f64, d: f64 },
    /// Sinusoidal ease-in to `k1`, constant speed, sinusoidal ease-out from `k2` (Parent,
    /// *Computer Animation*, §3.2.4), velocity continuous.
    SineCruise { k1: f64, k2: f64 },
    /// CSS's `cubic-bezier(x1, y1, x2, y2)`: the Bézier from (0, 0) to (1, 1), `y` at the
    /// parameter whose `x` is `τ`, solved to 1e-12.
    CubicBezier { x1: f64, y1: f64, x2: f64, y2: f64 },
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
            Ease::Spring { spring, .. } => spring.damping_ratio() >= 1.0 && spring.velocity >= 0.0,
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
        let (mut lo, mut hi, mut s) = (lo, 1.0, s0);
        for _ in 0..100 {
            let f = self.x.at(s) - tau;
            if f.abs() <= 1e-15 {
                break;
            }
            if f < 0.0 {
                lo = s;
            } else {
                hi = s;
            }
            let d = self.x.slope(s);
            let newton = s - f / d;
            if d > 0.0 && newton > lo && newton < hi {
                // After the step |x(s) − τ| ≤ max|x″| f² / (2x′²), the max over the step
                // (x″ is linear, so at one of its ends): within half the tolerance, the step
                // is the answer without another evaluation.
                let x2 = self.x.second(s).abs().max(self.x.second(newton).abs());
                if x2 * f * f <= 1e-15 * d * d {
                    return newton;
                }
                s = newton;
            } else {
                s = 0.5 * (lo + hi);
            }
            if hi - lo <= 1e-15 {
                break;
            }
        }
        s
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

    /// Build and check the object forms.
    fn from_object(key: &str, values: &[f64]) -> Result<Ease, String> {
        let finite = values.iter().all(|v| v.is_finite());
        let want = |n: usize| {
            if values.len() == n && finite {
                Ok(())
            } else {
                Err(format!("{key}: must be {n} finite number(s)"))
            }
        };
        let unit = |name: &str, v: f64| {
            if (0.0..=1.0).contains(&v) {
                Ok(v)
            } else {
                Err(format!("{name}: must be in [0, 1], got {}", Num(v)))
            }
        };
        match key {
            "accelerate" => {
                let [a, d] = [values[0], values[1]];
                let (a, d) = (unit("accelerate", a)?, unit("decelerate", d)?);
                if a + d > 1.0 {
                    return Err(format!("accelerate + decelerate must be at most 1, got {}", Num(a + d)));
                }
                Ok(Ease::Accelerate { a, d })
            }
            "sineCruise" => {
                want(2)?;
                let (k1, k2) = (unit("sineCruise[0]", values[0])?, unit("sineCruise[1]", values[1])?);
                if k1 > k2 {
                    return Err(format!("sineCruise: k1 must not exceed k2, got [{}, {}]", Num(k1), Num(k2)));
                }
                Ok(Ease::SineCruise { k1, k2 })
            }
            "cubicBezier" => {
                want(4)?;
                let x1 = unit("cubicBezier[0]", values[0])?;
                let x2 = unit("cubicBezier[2]", values[2])?;
                Ok(Ease::CubicBezier { x1, y1: values[1], x2, y2: values[3] })
            }
            "steps" => {
                want(1)?;
                let n = values[0];
                if n.fract() != 0.0 || !(1.0..=MAX_STEPS as f64).contains(&n) {
                    return Err(format!("steps: must be an integer in [1, {MAX_STEPS}], got {}", Num(n)));
                }
                Ok(Ease::Steps(n as u32))
            }
            _ => Err(format!(
                "unknown ease object key `{key}`, expected accelerate/decelerate, sineCruise, cubicBezier or steps"
            )),
        }
    }
}

impl Ease {
    /// Read an ease: `"name"` or `{ accelerate, decelerate }`, `{ sineCruise: [k1, k2] }`,
    /// `{ cubicBezier: [x1, y1, x2, y2] }`, `{ steps: n }`. Errors are at `ease`, with the
    /// part that is wrong in the rule (`ease: steps: must be …`).
    pub fn from_data(d: Data) -> Result<Ease, SpecError> {
        Self::read(d).map_err(|rule| SpecError::new("ease", rule))
    }

    fn read(d: Data) -> Result<Ease, String> {
        let fields = match d {
            Data::String(s) => {
                return Ease::try_from_name(&s).ok_or_else(|| {
                    let names = Ease::names().join(", ");
                    format!("unknown ease \"{s}\", expected one of {names}")
                })
            }
            Data::Object(fields) => fields,
            Data::Numbers(_) | Data::Rows { .. } | Data::Array(_) => {
                return Err("an ease is a name or an object, not an array".into())
            }
            d => {
                let got = d.describe();
                return Err(format!(
                    "invalid type: {got}, expected an ease name or an ease object"
                ));
            }
        };
        if let [(k, _)] = fields.as_slice() {
            if k == "spring" {
                let d = fields
                    .into_iter()
                    .next()
                    .map(|(_, d)| d)
                    .unwrap_or(Data::Null);
                return spring(d);
            }
        }
        const KEYS: [&str; 6] = [
            "accelerate",
            "decelerate",
            "sineCruise",
            "cubicBezier",
            "steps",
            "spring",
        ];
        if let Some((k, _)) = fields.iter().find(|(k, _)| !KEYS.contains(&k.as_str())) {
            return Err(format!(
                "unknown ease object key `{k}`, expected accelerate/decelerate, sineCruise, cubicBezier, steps or spring"
            ));
        }
        // accelerate and decelerate are one form.
        let form = |k: &str| if k == "decelerate" { "accelerate" } else { k }.to_string();
        let key = form(&fields.first().ok_or("an empty ease object")?.0);
        if fields.iter().any(|(k, _)| form(k) != key) {
            return Err("an ease object has one form".into());
        }
        let mut values = if key == "accelerate" {
            vec![0.0; 2]
        } else {
            Vec::new()
        };
        for (k, v) in fields {
            let bad = |e: SpecError| e.to_string();
            match k.as_str() {
                "accelerate" => values[0] = data::number(&k, v).map_err(bad)?.unwrap_or(0.0),
                "decelerate" => values[1] = data::number(&k, v).map_err(bad)?.unwrap_or(0.0),
                "steps" => values = data::number(&k, v).map_err(bad)?.into_iter().collect(),
                _ => values = data::numbers(&k, v).map_err(bad)?.unwrap_or_default(),
            }
        }
        Ease::from_object(&key, &values)
    }
}

/// The largest spring constants accepted (stiffness, damping, mass and |velocity|): beyond
/// them a spring's motion is over before a frame, or takes longer than anything plays.
pub const MAX_SPRING: f64 = 1e9;
/// The shortest settle time of a `{ bounce, settle }` spring, in units of the duration (and
/// its inverse the longest): 1e-3.
pub const MIN_SETTLE: f64 = 1e-3;

/// `{ stiffness, damping, mass?, velocity? }` (per second) or `{ bounce, settle? }`
/// (settle time in units of the duration, default 1; SwiftUI's mapping, see
/// [`Spring::from_bounce`]).
fn spring(d: Data) -> Result<Ease, String> {
    let fields = match d {
        Data::Object(f) => f,
        d => {
            return Err(format!(
            "spring: invalid type: {}, expected {{ stiffness, damping }} or {{ bounce, settle }}",
            d.describe()
        ))
        }
    };
    let physical = ["stiffness", "damping", "mass", "velocity"];
    let visual = ["bounce", "settle"];
    let names = if fields.iter().any(|(k, _)| visual.contains(&k.as_str())) {
        &visual[..]
    } else {
        &physical[..]
    };
    let mut values = [f64::NAN, f64::NAN, 1.0, 0.0];
    if names.len() == 2 {
        values[1] = 1.0;
    }
    for (k, v) in fields {
        let Some(i) = names.iter().position(|n| *n == k) else {
            return Err(if physical.contains(&k.as_str()) {
                format!("spring: `{k}` with bounce and settle: give stiffness, damping, mass and velocity, or bounce and settle")
            } else {
                format!("spring: unknown field `{k}`, expected stiffness, damping, mass, velocity, or bounce and settle")
            });
        };
        let field = format!("spring.{k}");
        match data::number(&field, v).map_err(|e| e.to_string())? {
            Some(x) if x.is_finite() => values[i] = x,
            Some(x) => return Err(format!("{field}: must be a finite number, got {}", Num(x))),
            None => {}
        }
    }
    let within = |name: &str, x: f64, lo: f64, open: bool| {
        let ok = if open { x > lo } else { x >= lo };
        if ok && x.abs() <= MAX_SPRING {
            Ok(x)
        } else if x.is_nan() {
            Err(format!("spring.{name}: missing"))
        } else {
            let op = if open { ">" } else { "≥" };
            Err(format!(
                "spring.{name}: must be {op} {} and at most {}, got {}",
                Num(lo),
                Num(MAX_SPRING),
                Num(x)
            ))
        }
    };
    if names.len() == 2 {
        let bounce = values[0];
        if bounce.is_nan() {
            return Err("spring.bounce: missing".into());
        }
        if !(0.0..1.0).contains(&bounce) {
            return Err(format!(
                "spring.bounce: must be in [0, 1), got {}",
                Num(bounce)
            ));
        }
        let settle = values[1];
        if !(MIN_SETTLE..=1.0 / MIN_SETTLE).contains(&settle) {
            let (lo, hi) = (Num(MIN_SETTLE), Num(1.0 / MIN_SETTLE));
            return Err(format!(
                "spring.settle: must be in [{lo}, {hi}] (of the duration), got {}",
                Num(settle)
            ));
        }
        return Ok(Ease::Spring {
            spring: Spring::from_bounce(bounce, settle),
            seconds: None,
        });
    }
    let stiffness = within("stiffness", values[0], 0.0, true)?;
    let damping = within("damping", values[1], 0.0, false)?;
    let mass = within("mass", values[2], 1.0 / MAX_SPRING, false)?;
    let velocity = within("velocity", values[3], -MAX_SPRING, false)?;
    let spring = Spring {
        stiffness,
        damping,
        mass,
        velocity,
    };
    Ok(Ease::Spring {
        spring,
        seconds: Some(1.0),
    })
}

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
        self.css_stops(0.0, 1.0, 0, &mut stops);
        let body: Vec<String> = stops
            .iter()
            .map(|(t, v)| format!("{} {}%", Num(round6(*v)), Num(round6(100.0 * t))))
            .collect();
        format!("linear({})", body.join(", "))
    }

    /// Append the stops after `a` up to `b`, halving while the chord strays.
    fn css_stops(&self, a: f64, b: f64, depth: u32, out: &mut Vec<(f64, f64)>) {
        let (va, vb) = (self.eval(a), self.eval(b));
        let strays = (1..16).any(|k| {
            let t = a + (b - a) * k as f64 / 16.0;
            let chord = va + (vb - va) * (t - a) / (b - a);
            (self.eval(t) - chord).abs() > 0.9 * CSS_TOLERANCE
        });
        if strays && depth < 12 {
            let m = 0.5 * (a + b);
            self.css_stops(a, m, depth + 1, out);
            self.css_stops(m, b, depth + 1, out);
        } else {
            out.push((b, vb));
        }
    }
}

/// `x` to 6 decimals, without trailing zeros (CSS numbers need no more).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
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
            let e = Ease::try_from_name(&n).unwrap();
            assert_eq!(e.name().as_deref(), Some(n.as_str()));
        }
        assert_eq!(Ease::Steps(3).name(), None);
        assert_eq!(Ease::names().len(), 33);
        assert!(Ease::try_from_name("cubic").is_none());
        assert!(Ease::try_from_name("cubic-sideways").is_none());
    }

    fn spring_of(json: &str) -> Result<Ease, SpecError> {
        Ease::from_data(Data::from_json(json).unwrap())
    }

    #[test]
    fn springs_read_both_forms_and_solve_the_oscillator() {
        // Under-damped, per second, in an animation of 2 s: x(t) = 1 − e^{−γt}(cos ω_d t +
        // γ/ω_d sin ω_d t) at t = 2τ, with γ = c/2m and ω_d = √(k/m − γ²).
        let e = spring_of(r#"{"spring": {"stiffness": 100, "damping": 4}}"#)
            .unwrap()
            .with_duration(2.0);
        let (g, wd) = (2.0f64, (100.0f64 - 4.0).sqrt());
        for k in 0..=20 {
            let tau = k as f64 / 20.0;
            let t = 2.0 * tau;
            let want = 1.0 - (-g * t).exp() * ((wd * t).cos() + g / wd * (wd * t).sin());
            let want = if k == 20 { 1.0 } else { want };
            assert!(
                (e.eval(tau) - want).abs() < 1e-13,
                "{tau}: {} vs {want}",
                e.eval(tau)
            );
        }
        assert!(!e.is_monotone());
        // Critically damped with mass and velocity: x = 1 − e^{−ωt}(1 + (ω − v₀)t).
        let e =
            spring_of(r#"{"spring": {"stiffness": 400, "damping": 80, "mass": 4, "velocity": 3}}"#)
                .unwrap();
        let w = 10.0f64;
        for tau in [0.1, 0.37, 0.8] {
            let want = 1.0 - (-w * tau).exp() * (1.0 + (w - 3.0) * tau);
            assert!((e.eval(tau) - want).abs() < 1e-14, "{tau}");
        }
        assert!(e.is_monotone());
        // { bounce, settle }: in units of the duration, whatever the duration.
        let e = spring_of(r#"{"spring": {"bounce": 0.3, "settle": 0.5}}"#).unwrap();
        let s = Spring::from_bounce(0.3, 0.5);
        assert_eq!(e.with_duration(7.0), e);
        assert_eq!(e.eval(0.4), s.value(0.4));
        assert_eq!(
            spring_of(r#"{"spring": {"bounce": 0}}"#).unwrap().eval(0.5),
            Spring::from_bounce(0.0, 1.0).value(0.5)
        );
    }

    #[test]
    fn bad_springs_name_the_field() {
        for (json, message) in [
            (r#"{"spring": 5}"#, "ease: spring: invalid type: number 5, expected { stiffness, damping } or { bounce, settle }"),
            (r#"{"spring": {"stiffness": 100}}"#, "ease: spring.damping: missing"),
            (r#"{"spring": {"stiffness": 0, "damping": 1}}"#, "ease: spring.stiffness: must be > 0 and at most 1000000000, got 0"),
            (r#"{"spring": {"stiffness": 1, "damping": -1}}"#, "ease: spring.damping: must be ≥ 0 and at most 1000000000, got -1"),
            (r#"{"spring": {"stiffness": 1, "damping": 1, "mass": 0}}"#, "ease: spring.mass: must be ≥ 1e-9 and at most 1000000000, got 0"),
            (r#"{"spring": {"bounce": 1}}"#, "ease: spring.bounce: must be in [0, 1), got 1"),
            (r#"{"spring": {"bounce": 0.2, "settle": 0}}"#, "ease: spring.settle: must be in [0.001, 1000] (of the duration), got 0"),
            (r#"{"spring": {"bounce": 0.2, "settle": 1e-300}}"#, "ease: spring.settle: must be in [0.001, 1000] (of the duration), got 1e-300"),
            (r#"{"spring": {"bounce": 0.2, "stiffness": 3}}"#, "ease: spring: `stiffness` with bounce and settle: give stiffness, damping, mass and velocity, or bounce and settle"),
            (r#"{"spring": {"stiffness": 1, "damping": 1, "colour": 1}}"#, "ease: spring: unknown field `colour`, expected stiffness, damping, mass, velocity, or bounce and settle"),
            (r#"{"spring": {"stiffness": "a", "damping": 1}}"#, "ease: spring.stiffness: invalid type: string \"a\", expected a number"),
        ] {
            assert_eq!(spring_of(json).unwrap_err().to_string(), message, "{json}");
        }
    }
}
