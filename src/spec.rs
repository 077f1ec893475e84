//! Specifications: the plain data a curve or an animation is built from.
//!
//! They deserialize with serde (from JS objects in the binding, from JSON in tests);
//! unknown fields are rejected. Building a [`crate::Curve`] from a spec validates it.

use crate::error::SpecError;
use serde::de::{Deserialize, Deserializer};
use serde::Deserialize as DeriveDeserialize;

/// The interpolation kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, DeriveDeserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Linear,
    Hermite,
    Bezier,
    #[serde(rename = "bspline")]
    BSpline,
    CatmullRom,
    Natural,
}

impl Kind {
    pub const ALL: [Kind; 6] = [
        Kind::Linear,
        Kind::Hermite,
        Kind::Bezier,
        Kind::BSpline,
        Kind::CatmullRom,
        Kind::Natural,
    ];

    /// The name used in specs.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Linear => "linear",
            Kind::Hermite => "hermite",
            Kind::Bezier => "bezier",
            Kind::BSpline => "bspline",
            Kind::CatmullRom => "catmull-rom",
            Kind::Natural => "natural",
        }
    }

    /// The kind named `name`, as in specs.
    pub fn try_from_name(name: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Whether the curve passes through every point of the spec.
    pub fn is_interpolating(self) -> bool {
        !matches!(self, Kind::Bezier | Kind::BSpline)
    }
}

/// A curve: `{ kind, points, closed?, tangents?, alpha?, tension?, clamped? }`.
#[derive(Clone, Debug, PartialEq, DeriveDeserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a curve spec object { kind, points, … }"
)]
pub struct CurveSpec {
    pub kind: Kind,
    /// Keys or control points, `[x, y]` or `[x, y, z]`, all of one dimension. Missing
    /// points are no points (and building says how many the kind needs).
    #[serde(default)]
    pub points: Vec<Vec<f64>>,
    /// Loop back to the first point (default false).
    #[serde(default)]
    pub closed: bool,
    /// Hermite: one tangent per point, of the points' dimension.
    #[serde(default)]
    pub tangents: Option<Vec<Vec<f64>>>,
    /// Catmull-Rom knot exponent: 0 uniform (default), 0.5 centripetal, 1 chordal.
    #[serde(default)]
    pub alpha: Option<f64>,
    /// Catmull-Rom (cardinal) tension: tangents scaled by `1 − tension` (default 0).
    #[serde(default)]
    pub tension: Option<f64>,
    /// B-spline: repeat each end point three times so the curve meets it (default true).
    #[serde(default)]
    pub clamped: Option<bool>,
}

impl CurveSpec {
    /// The fields a curve spec may have. serde-wasm-bindgen reads only the fields it is
    /// asked for, so the binding checks a JS object's keys against this list.
    pub const FIELDS: &'static [&'static str] = &[
        "kind", "points", "closed", "tangents", "alpha", "tension", "clamped",
    ];

    /// A spec with only `kind` and `points`.
    pub fn new(kind: Kind, points: Vec<Vec<f64>>) -> Self {
        CurveSpec {
            kind,
            points,
            closed: false,
            tangents: None,
            alpha: None,
            tension: None,
            clamped: None,
        }
    }

    /// Deserialize, naming the path of a bad field (`points[2][0]: invalid type …`).
    pub fn from_deserializer<'de, D: Deserializer<'de>>(d: D) -> Result<Self, SpecError> {
        deserialize_named(d)
    }
}

/// Deserialize any spec type with the failing field's path in the error.
pub fn deserialize_named<'de, T: Deserialize<'de>, D: Deserializer<'de>>(
    d: D,
) -> Result<T, SpecError> {
    serde_path_to_error::deserialize(d).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." {
            "spec".to_string()
        } else {
            path
        };
        // serde-wasm-bindgen's messages carry the JS "Error: " prefix; the caller adds its own.
        let rule = e.into_inner().to_string();
        let rule = rule.strip_prefix("Error: ").unwrap_or(&rule).to_string();
        // A JS string is iterable, so serde-wasm-bindgen walks it as a sequence and JS
        // itself throws: say what was expected instead.
        let rule = if rule.starts_with("TypeError") {
            "invalid type: expected an array".to_string()
        } else {
            rule
        };
        SpecError::new(field, rule)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> Result<CurveSpec, SpecError> {
        CurveSpec::from_deserializer(&mut serde_json::Deserializer::from_str(json))
    }

    #[test]
    fn minimal_spec_parses_with_defaults() {
        let s = parse(r#"{"kind":"catmull-rom","points":[[0,0],[1,1]]}"#).unwrap();
        assert_eq!(
            s,
            CurveSpec::new(Kind::CatmullRom, vec![vec![0.0, 0.0], vec![1.0, 1.0]])
        );
    }

    #[test]
    fn errors_name_the_field() {
        let e = parse(r#"{"kind":"spiral","points":[]}"#).unwrap_err();
        assert_eq!(e.field, "kind");
        let e = parse(r#"{"kind":"linear","points":[[0,"a"]]}"#).unwrap_err();
        assert_eq!(e.field, "points[0][1]");
        let e = parse(r#"{"kind":"linear","points":[],"colour":1}"#).unwrap_err();
        assert!(e.rule.contains("unknown field `colour`"), "{e}");
        let e = parse(r#"{"points":[]}"#).unwrap_err();
        assert!(e.rule.contains("missing field `kind`"), "{e}");
        assert_eq!(
            parse(r#"{"kind":"linear"}"#).unwrap().points,
            Vec::<Vec<f64>>::new()
        );
        let e = parse("5").unwrap_err();
        assert_eq!(e.field, "spec");
        assert!(e.rule.contains("invalid type"), "{e}");
    }

    #[test]
    fn field_list_matches_the_struct() {
        let e = parse(r#"{"kind":"linear","points":[],"zzz":1}"#).unwrap_err();
        let listed: Vec<&str> = e.rule.split('`').skip(3).step_by(2).collect();
        assert_eq!(listed, CurveSpec::FIELDS, "{e}");
    }

    #[test]
    fn kind_names_round_trip() {
        for k in Kind::ALL {
            assert_eq!(Kind::try_from_name(k.name()), Some(k));
            let json = format!(r#"{{"kind":"{}","points":[]}}"#, k.name());
            assert_eq!(parse(&json).unwrap().kind, k);
        }
        assert_eq!(Kind::try_from_name("Linear"), None);
    }
}
