//! Specifications: the plain data a curve or an animation is built from.
//!
//! They are read from [`Data`] (a JS object in the binding, JSON elsewhere), naming the
//! path of a field of the wrong type; unknown fields are rejected. Building a
//! [`crate::Curve`] from a spec checks the rest.

pub mod data;
pub mod error;

use data::{Data, Fields};
use error::SpecError;

/// The most points a spec may have, and likewise tangents, rotations and the values of a
/// channel (key times: one more, for a closed path's return). Ten times what the page's
/// editor can show, and about 190 MB of segments natively; beyond it the wasm heap (2 GB of
/// 32-bit address space) runs out. Counted where a list is read, before anything
/// proportional to it is built.
pub const MAX_POINTS: usize = 1_000_000;

/// How many items the array `d` holds, without looking inside them (rows count as one
/// each); `None` for anything that is not an array.
fn array_len(d: &Data) -> Option<usize> {
    match d {
        Data::Numbers(v) => Some(v.len()),
        Data::Rows { width, values } => Some(values.len() / (*width).max(1)),
        Data::Array(items) => Some(items.len()),
        _ => None,
    }
}

/// An error naming `field` when the array `d` holds more than `max` items: `"points: at
/// most 1000000 points, got 1000001"`. Only counts (nothing is copied), so it goes before
/// anything is built from `d`.
pub(crate) fn at_most(field: &str, d: &Data, max: usize, what: &str) -> Result<(), SpecError> {
    match array_len(d) {
        Some(n) if n > max => Err(SpecError::new(
            field,
            format!("at most {max} {what}, got {n}"),
        )),
        _ => Ok(()),
    }
}

/// The interpolation kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Linear,
    Hermite,
    Bezier,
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
#[derive(Clone, Debug, PartialEq)]
pub struct CurveSpec {
    pub kind: Kind,
    /// The coordinates of each point: 2 or 3.
    pub dim: usize,
    /// Keys or control points, `dim` coordinates each, one point after another. Missing
    /// points are no points (and building says how many the kind needs).
    pub points: Vec<f64>,
    /// Loop back to the first point (default false).
    pub closed: bool,
    /// Hermite: one tangent per point, `dim` coordinates each.
    pub tangents: Option<Vec<f64>>,
    /// Catmull-Rom knot exponent: 0 uniform (default), 0.5 centripetal, 1 chordal.
    pub alpha: Option<f64>,
    /// Catmull-Rom (cardinal) tension: tangents scaled by `1 − tension` (default 0).
    pub tension: Option<f64>,
    /// B-spline: repeat each end point three times so the curve meets it (default true).
    pub clamped: Option<bool>,
}

impl CurveSpec {
    /// The fields a curve spec may have.
    pub const FIELDS: &'static [&'static str] = &[
        "kind", "points", "closed", "tangents", "alpha", "tension", "clamped",
    ];

    /// A spec with only `kind` and `points` (`dim` coordinates each, one after another).
    pub fn new(kind: Kind, dim: usize, points: Vec<f64>) -> Self {
        CurveSpec {
            kind,
            dim,
            points,
            closed: false,
            tangents: None,
            alpha: None,
            tension: None,
            clamped: None,
        }
    }

    /// A spec with only `kind` and 2D `points`.
    pub fn from_2d(kind: Kind, points: &[[f64; 2]]) -> Self {
        CurveSpec::new(kind, 2, points.concat())
    }

    /// A spec with only `kind` and 3D `points`.
    pub fn from_3d(kind: Kind, points: &[[f64; 3]]) -> Self {
        CurveSpec::new(kind, 3, points.concat())
    }

    /// How many points: `points.len() / dim`.
    pub fn point_count(&self) -> usize {
        self.points.len() / self.dim.max(1)
    }

    /// Read a spec, naming the bad field: `points[2][0]: invalid type: …`, or `spec: …`
    /// for the object itself.
    pub fn from_data(d: Data) -> Result<Self, SpecError> {
        Self::read(d).map_err(|e| e.or_whole("spec"))
    }

    /// [`CurveSpec::from_data`] with errors about the object itself unnamed, for specs
    /// that hold a curve spec.
    pub(crate) fn read(d: Data) -> Result<Self, SpecError> {
        let mut f = Fields::new(d, Self::FIELDS, "a curve spec object { kind, points, … }")?;
        let kinds = Kind::ALL.map(|k| (k.name(), k));
        // `require` leaves no null for `choice` to pass over.
        let kind = data::choice("kind", f.require("kind")?, &kinds)?.unwrap_or(Kind::Linear);
        // Counted first: reading irregular rows copies them.
        let points = f.take("points");
        at_most("points", &points, MAX_POINTS, "points")?;
        let tangents = f.take("tangents");
        at_most("tangents", &tangents, MAX_POINTS, "tangents")?;
        // Missing points are no points (and building says how many the kind needs).
        let (dim, points) = match data::vectors("points", points)? {
            Some((dim, points)) if !points.is_empty() => (dim, points),
            _ => (2, Vec::new()),
        };
        let tangents = match data::vectors("tangents", tangents)? {
            Some((d, t)) if d != dim && !t.is_empty() => {
                let rule = format!("must have {dim} coordinates like points[0], got {d}");
                return Err(SpecError::new("tangents[0]", rule));
            }
            t => t.map(|(_, t)| t),
        };
        Ok(CurveSpec {
            kind,
            dim,
            points,
            closed: data::boolean("closed", f.take("closed"))?.unwrap_or(false),
            tangents,
            alpha: data::number("alpha", f.take("alpha"))?,
            tension: data::number("tension", f.take("tension"))?,
            clamped: data::boolean("clamped", f.take("clamped"))?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> Result<CurveSpec, SpecError> {
        CurveSpec::from_data(Data::from_json(json).unwrap())
    }

    #[test]
    fn minimal_spec_parses_with_defaults() {
        let s = parse(r#"{"kind":"catmull-rom","points":[[0,0],[1,1]]}"#).unwrap();
        assert_eq!(
            s,
            CurveSpec::from_2d(Kind::CatmullRom, &[[0.0, 0.0], [1.0, 1.0]])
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
            Vec::<f64>::new()
        );
        let e = parse(r#"{"kind":"hermite","points":[[0,0]],"tangents":[[1,0,0]]}"#).unwrap_err();
        assert_eq!(
            e.to_string(),
            "tangents[0]: must have 2 coordinates like points[0], got 3"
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
