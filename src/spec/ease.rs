//! An ease from plain data: `"name"` or one of the object forms, checked.

use super::data::{self, Data};
use super::error::SpecError;
use crate::ease::{Ease, MAX_STEPS};
use crate::spring::Spring;
use crate::export::number::Num;

impl Ease {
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
                    let names = data::list(Ease::names().iter().map(String::as_str), "");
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
                let d = fields.into_iter().next().map_or(Data::Null, |(_, d)| d);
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

#[cfg(test)]
mod tests {
    use super::*;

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
