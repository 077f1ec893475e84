//! The curve spec, `{ kind, points, closed?, tangents?, alpha?, tension?, clamped? }`: read
//! from plain data, checked, and built by [`Curve::new`] on the typed constructors.

use super::data::{self, Data, Fields};
use super::error::{finite, SpecError};
use super::{at_most, MAX_POINTS};
use crate::curve::{CatmullRom, Curve, Options, MAX_COORDINATE};
use crate::export::number::Num;
use crate::kinds::Kind;
use glam::DVec3;

/// A curve: `{ kind, points, closed?, tangents?, alpha?, tension?, clamped? }`.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveSpec {
    /// The kind.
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

/// `x` as a coordinate: finite and within ±[`MAX_COORDINATE`], or an error naming `field`.
pub(crate) fn coordinate(field: &str, x: f64) -> Result<f64, SpecError> {
    finite(field, x)?;
    if x.abs() > MAX_COORDINATE {
        return Err(SpecError::new(
            field,
            format!("must be within ±{}, got {}", Num(MAX_COORDINATE), Num(x)),
        ));
    }
    Ok(x)
}

/// The `dim`-coordinate points of a spec, one after another, as vectors: checked finite and
/// within ±[`MAX_COORDINATE`].
fn vectors(field: &str, flat: &[f64], dim: usize) -> Result<Vec<DVec3>, SpecError> {
    if flat.len() % dim != 0 {
        let rule = format!("must hold {dim} numbers per point, got {}", flat.len());
        return Err(SpecError::new(field, rule));
    }
    let mut out = Vec::with_capacity(flat.len() / dim);
    for (i, p) in flat.chunks_exact(dim).enumerate() {
        let mut v = [0.0; 3];
        for (j, &x) in p.iter().enumerate() {
            // Named only on failure: building the name for every coordinate is slow.
            v[j] = if x.is_finite() && x.abs() <= MAX_COORDINATE {
                x
            } else {
                coordinate(&format!("{field}[{i}][{j}]"), x)?
            };
        }
        out.push(DVec3::from_array(v));
    }
    Ok(out)
}

impl Curve {
    /// Build the curve a spec describes, or say which field breaks which rule.
    pub fn new(spec: &CurveSpec) -> Result<Curve, SpecError> {
        let dim = spec.dim;
        if !(2..=3).contains(&dim) {
            let rule = format!("must have 2 or 3 coordinates, got {dim}");
            return Err(SpecError::new("points[0]", rule));
        }
        // A spec built in Rust rather than read: counted here, before anything is built.
        let n = spec.points.len() / dim;
        if n > MAX_POINTS {
            let rule = format!("at most {MAX_POINTS} points, got {n}");
            return Err(SpecError::new("points", rule));
        }
        let points = vectors("points", &spec.points, dim)?;
        let tangents = match (spec.kind, &spec.tangents) {
            (Kind::Hermite, None) => {
                return Err(SpecError::new(
                    "tangents",
                    "hermite needs one tangent per point",
                ))
            }
            (Kind::Hermite, Some(t)) if t.len() != spec.points.len() => {
                let rule = format!(
                    "must have one tangent per point ({n}), got {}",
                    t.len() / dim
                );
                return Err(SpecError::new("tangents", rule));
            }
            (Kind::Hermite, Some(t)) => Some(vectors("tangents", t, dim)?),
            _ => None,
        };
        build(spec, &points, tangents.as_deref(), dim)
    }
}

/// The curve of `spec`'s kind and options through `points`, vectors already checked, of
/// which `dim` coordinates count (1 to 3: animation channels use 1). `tangents` is required
/// for hermite; `spec.points` and `spec.tangents` are not read. Checks the point count
/// against the kind's rule ([`Kind::segment_count`]) and the options' ranges, then builds on
/// the typed constructors.
pub(crate) fn build(
    spec: &CurveSpec,
    points: &[DVec3],
    tangents: Option<&[DVec3]>,
    dim: usize,
) -> Result<Curve, SpecError> {
    let n = points.len();
    let closed = spec.closed;
    let clamped = spec.clamped.unwrap_or(true);
    if spec.kind.segment_count(n, closed, clamped).is_none() {
        return Err(count_error(spec.kind, n, closed, clamped));
    }
    let tangents = match (spec.kind, tangents) {
        (Kind::Hermite, None) => {
            return Err(SpecError::new("tangents", "hermite needs tangents"));
        }
        (_, t) => t.unwrap_or(&[]),
    };
    let mut options = Options {
        clamped,
        ..Options::default()
    };
    match spec.kind {
        Kind::CatmullRom => options.catmull_rom = catmull_rom(spec)?,
        // Unchecked: hermite has no use for them, unless an animation gives its rotations
        // and channels Catmull-Rom curves, and checks them then.
        Kind::Hermite => {
            options.catmull_rom = CatmullRom {
                alpha: spec.alpha.unwrap_or(0.0),
                tension: spec.tension.unwrap_or(0.0),
            }
        }
        _ => {}
    }
    let curve = Curve::of_kind(spec.kind, points, tangents, closed, options, dim);
    Ok(curve)
}

/// The Catmull-Rom options of `spec`, checked: `alpha` in [0, 1] (default 0), `tension` in
/// [-1, 1] (default 0).
pub(crate) fn catmull_rom(spec: &CurveSpec) -> Result<CatmullRom, SpecError> {
    let alpha = finite("alpha", spec.alpha.unwrap_or(0.0))?;
    if !(0.0..=1.0).contains(&alpha) {
        return Err(SpecError::new(
            "alpha",
            format!("must be in [0, 1], got {}", Num(alpha)),
        ));
    }
    let tension = finite("tension", spec.tension.unwrap_or(0.0))?;
    if !(-1.0..=1.0).contains(&tension) {
        return Err(SpecError::new(
            "tension",
            format!("must be in [-1, 1], got {}", Num(tension)),
        ));
    }
    Ok(CatmullRom { alpha, tension })
}

/// The rule that `n` points of `kind` break, naming `points`: `"points: bezier needs 3m + 1
/// points (4, 7, 10, …), got 5"`.
fn count_error(kind: Kind, n: usize, closed: bool, clamped: bool) -> SpecError {
    let rule = match kind {
        _ if closed && n < 3 => "a closed curve needs at least 3 points",
        Kind::Linear => "linear needs at least 2 points",
        Kind::Hermite => "hermite needs at least 2 points",
        Kind::Bezier if closed => "a closed bezier chain needs 3m points",
        Kind::Bezier => "bezier needs 3m + 1 points (4, 7, 10, …)",
        Kind::BSpline if clamped => "a clamped bspline needs at least 2 points",
        Kind::BSpline => "an unclamped bspline needs at least 4 points",
        Kind::CatmullRom => "catmull-rom needs at least 2 points",
        Kind::Natural => "natural needs at least 2 points",
    };
    SpecError::new("points", format!("{rule}, got {n}"))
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
