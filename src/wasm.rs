//! The JavaScript binding: converts, validates arguments, delegates to the core.
//!
//! Every export returns `Result<_, JsError>`, so bad input throws an `Error` whose message
//! names the field or argument; nothing here can panic on user input.

use crate::basis::Basis;
use crate::curve::Curve;
use crate::error::{count, finite, SpecError};
use crate::spec::{CurveSpec, Kind};
use glam::DVec3;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The most points `sample` returns: 2^24, 128 MiB of 3D output.
pub const MAX_SAMPLES: usize = 1 << 24;

fn err(e: SpecError) -> JsError {
    JsError::new(&e.to_string())
}

fn arg(name: &str, x: f64) -> Result<f64, JsError> {
    finite(name, x).map_err(err)
}

fn coords(p: DVec3, dim: usize) -> Float64Array {
    Float64Array::from(&p.to_array()[..dim])
}

fn flat(points: &[DVec3], dim: usize) -> Vec<f64> {
    points
        .iter()
        .flat_map(|p| p.to_array()[..dim].to_vec())
        .collect()
}

/// serde-wasm-bindgen reads only the fields a struct names, so unknown keys of a JS
/// spec object are caught here, with serde's wording.
fn check_keys(value: &JsValue, fields: &[&str], at: &str) -> Result<(), JsError> {
    if !value.is_object() || Array::is_array(value) {
        return Ok(()); // the deserializer reports the wrong type
    }
    for key in Object::keys(value.unchecked_ref::<Object>()).iter() {
        let key = key.as_string().unwrap_or_default();
        if !fields.contains(&key.as_str()) {
            let expected: Vec<String> = fields.iter().map(|f| format!("`{f}`")).collect();
            let rule = format!(
                "unknown field `{key}`, expected one of {}",
                expected.join(", ")
            );
            return Err(err(SpecError::new(at, rule)));
        }
    }
    Ok(())
}

fn curve_spec(value: JsValue) -> Result<CurveSpec, JsError> {
    check_keys(&value, CurveSpec::FIELDS, "spec")?;
    CurveSpec::from_deserializer(serde_wasm_bindgen::Deserializer::from(value)).map_err(err)
}

fn set(obj: &Object, key: &str, value: impl Into<JsValue>) {
    // Setting a plain data property on a fresh object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), &value.into());
}

/// A spline curve. `new Curve({ kind, points, closed?, tangents?, alpha?, tension?, clamped? })`.
#[wasm_bindgen(js_name = Curve)]
pub struct JsCurve {
    inner: Curve,
}

impl JsCurve {
    fn point_arg(&self, name: &str, p: &[f64]) -> Result<DVec3, JsError> {
        if p.len() != self.inner.dim() {
            let rule = format!(
                "must have {} coordinates, got {}",
                self.inner.dim(),
                p.len()
            );
            return Err(err(SpecError::new(name, rule)));
        }
        let mut v = [0.0; 3];
        for (i, x) in p.iter().enumerate() {
            v[i] = arg(&format!("{name}[{i}]"), *x)?;
        }
        Ok(DVec3::from_array(v))
    }
}

#[wasm_bindgen(js_class = Curve)]
impl JsCurve {
    #[wasm_bindgen(constructor)]
    pub fn new(spec: JsValue) -> Result<JsCurve, JsError> {
        let spec = curve_spec(spec)?;
        Ok(JsCurve {
            inner: Curve::new(&spec).map_err(err)?,
        })
    }

    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.inner.dim()
    }

    #[wasm_bindgen(getter, js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.inner.segment_count()
    }

    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> bool {
        self.inner.is_closed()
    }

    #[wasm_bindgen(getter)]
    pub fn kind(&self) -> String {
        self.inner.kind().name().to_string()
    }

    /// `Q(u)` as `dim` numbers.
    #[wasm_bindgen(js_name = pointAt)]
    pub fn point_at(&self, u: f64) -> Result<Float64Array, JsError> {
        let u = arg("u", u)?;
        Ok(coords(self.inner.point_at(u), self.inner.dim()))
    }

    /// `dQ/dt` (order 1) or `d²Q/dt²` (order 2) at `u`.
    #[wasm_bindgen(js_name = derivativeAt)]
    pub fn derivative_at(&self, u: f64, order: f64) -> Result<Float64Array, JsError> {
        let u = arg("u", u)?;
        let order = count("order", order, 1, 2).map_err(err)?;
        Ok(coords(
            self.inner.derivative_at(u, order as u8),
            self.inner.dim(),
        ))
    }

    /// `count` points at `u = k/(count − 1)`, interleaved; `count` an integer in [2, 2^24].
    pub fn sample(&self, count_: f64) -> Result<Vec<f64>, JsError> {
        let n = count("count", count_, 2, MAX_SAMPLES).map_err(err)?;
        let mut out = Vec::new();
        self.inner.sample_into(n, &mut out);
        Ok(out)
    }

    /// The Bézier control points of every segment, (3m + 1)·dim numbers.
    #[wasm_bindgen(js_name = toBezier)]
    pub fn to_bezier(&self) -> Vec<f64> {
        flat(&self.inner.to_bezier(), self.inner.dim())
    }

    /// `[{ joint, position, first, second, class }]` for every joint.
    pub fn continuity(&self) -> Array {
        self.inner
            .continuity()
            .iter()
            .map(|j| {
                let o = Object::new();
                set(&o, "joint", j.joint as f64);
                set(&o, "position", j.position);
                set(&o, "first", j.first);
                set(&o, "second", j.second);
                set(&o, "class", j.class.name());
                JsValue::from(o)
            })
            .collect()
    }

    /// de Casteljau's levels at `u` in the segment holding it: 4, 3, 2 and 1 points.
    #[wasm_bindgen(js_name = deCasteljau)]
    pub fn de_casteljau(&self, u: f64) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(arg("u", u)?);
        let (l0, l1, l2, q) = bez.de_casteljau(t);
        let dim = self.inner.dim();
        let levels: [&[DVec3]; 4] = [&l0, &l1, &l2, &[q]];
        Ok(levels
            .iter()
            .map(|l| JsValue::from(Float64Array::from(&flat(l, dim)[..])))
            .collect())
    }

    /// The two Bézier halves of the segment holding `u`, split there.
    pub fn split(&self, u: f64) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(arg("u", u)?);
        let (a, b) = bez.split(t);
        let dim = self.inner.dim();
        Ok([a, b]
            .iter()
            .map(|h| JsValue::from(Float64Array::from(&flat(&h.to_array(), dim)[..])))
            .collect())
    }

    /// `{ u, distance }` of the curve point nearest to `point`.
    pub fn nearest(&self, point: Vec<f64>) -> Result<Object, JsError> {
        let p = self.point_arg("point", &point)?;
        let (u, distance) = self.inner.nearest(p);
        let o = Object::new();
        set(&o, "u", u);
        set(&o, "distance", distance);
        Ok(o)
    }
}

fn basis_of(kind: &str) -> Result<Basis, JsError> {
    let kind = Kind::try_from_name(kind).ok_or_else(|| {
        let names: Vec<_> = Kind::ALL.iter().map(|k| k.name()).collect();
        err(SpecError::new(
            "kind",
            format!("must be one of {}, got {kind:?}", names.join(", ")),
        ))
    })?;
    Ok(match kind {
        Kind::Linear => Basis::Linear,
        Kind::Hermite | Kind::Natural => Basis::Hermite,
        Kind::Bezier => Basis::Bezier,
        Kind::BSpline => Basis::BSpline,
        Kind::CatmullRom => Basis::Cardinal(0.0),
    })
}

/// The kind's basis matrix `M` as 4 rows of 4 numbers (natural splines use Hermite's).
#[wasm_bindgen(js_name = basisMatrix)]
pub fn basis_matrix(kind: &str) -> Result<Array, JsError> {
    Ok(basis_of(kind)?
        .matrix()
        .iter()
        .map(|row| JsValue::from(Array::from_iter(row.iter().map(|x| JsValue::from(*x)))))
        .collect())
}

/// The blending functions `B(t) = T · M`: the weight of each of the four geometry rows.
#[wasm_bindgen]
pub fn blend(kind: &str, t: f64) -> Result<Vec<f64>, JsError> {
    Ok(basis_of(kind)?.blend(arg("t", t)?).to_vec())
}
