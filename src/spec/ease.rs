//! An ease from plain data: `"name"` or one of the object forms, checked.

use super::data::{self, Data};
use super::error::SpecError;
use crate::ease::{Ease, MAX_STEPS};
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
        const KEYS: [&str; 5] = [
            "accelerate",
            "decelerate",
            "sineCruise",
            "cubicBezier",
            "steps",
        ];
        if let Some((k, _)) = fields.iter().find(|(k, _)| !KEYS.contains(&k.as_str())) {
            return Err(format!(
                "unknown ease object key `{k}`, expected accelerate/decelerate, sineCruise, cubicBezier or steps"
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
