//! `Curve` for JS: reads its arguments (`args`), delegates to [`crate::Curve`], returns
//! numbers as `Float64Array`s.

use super::args;
use super::{coords, err, flat, set, MAX_COMB, MAX_DISTANCES, MAX_SAMPLES};
use crate::curve::{Continuity, Curve};
use crate::export::number::Num;
use crate::spec::error::SpecError;
use crate::spec::CurveSpec;
use glam::DVec3;
use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

/// A spline curve. `new Curve({ kind, points, closed?, tangents?, alpha?, tension?, clamped? })`.
#[wasm_bindgen(js_name = Curve)]
pub struct JsCurve {
    inner: Curve,
}

/// The continuity classes in the order of their discriminants, the code `continuity()`
/// sends for each joint.
const CLASSES: [Continuity; 5] = [
    Continuity::None,
    Continuity::C0,
    Continuity::G1,
    Continuity::C1,
    Continuity::C2,
];
const _: () = assert!(Continuity::None as usize == 0 && Continuity::C2 as usize == 4);

#[wasm_bindgen(js_class = Curve)]
impl JsCurve {
    /// The curve a spec describes; throws an Error naming the field and the rule it breaks.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "CurveSpec")] spec: &JsValue,
    ) -> Result<JsCurve, JsError> {
        let spec = CurveSpec::from_data(args::data(spec, "spec")?).map_err(err)?;
        Ok(JsCurve {
            inner: Curve::new(&spec).map_err(err)?,
        })
    }

    /// 2 or 3: the coordinates of each point.
    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// The number of segments.
    #[wasm_bindgen(getter, js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.inner.segment_count()
    }

    /// Whether the curve loops back to its first point.
    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> bool {
        self.inner.is_closed()
    }

    /// The kind, as in specs.
    #[wasm_bindgen(getter, unchecked_return_type = "Kind")]
    pub fn kind(&self) -> String {
        self.inner.kind().name().to_string()
    }

    /// `Q(u)` as `dim` numbers.
    #[wasm_bindgen(js_name = pointAt)]
    pub fn point_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let u = args::number(u, "u")?;
        Ok(coords(self.inner.point_at(u), self.inner.dim()))
    }

    /// `dQ/dt` (order 1) or `d²Q/dt²` (order 2) at `u`.
    #[wasm_bindgen(js_name = derivativeAt)]
    pub fn derivative_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] order: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let u = args::number(u, "u")?;
        let order = args::count(order, "order", 1, 2)?;
        let (i, t) = self.inner.locate(u);
        let seg = &self.inner.segments()[i];
        let d = if order == 1 {
            seg.deriv(t)
        } else {
            seg.deriv2(t)
        };
        Ok(coords(d, self.inner.dim()))
    }

    /// `count` points at `u = k/(count − 1)`, interleaved; `count` an integer in [2, 2^22].
    pub fn sample(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let n = args::count(count, "count", 2, MAX_SAMPLES)?;
        let mut out = Vec::new();
        self.inner.sample_into(n, &mut out);
        Ok(out)
    }

    /// The signed curvature at `u` (2D: positive turning counter-clockwise in y-up axes).
    #[wasm_bindgen(js_name = curvatureAt)]
    pub fn curvature_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.curvature_at(args::number(u, "u")?))
    }

    /// The curvature vector `κN` at `u`: towards the centre of the osculating circle.
    #[wasm_bindgen(js_name = curvatureVectorAt)]
    pub fn curvature_vector_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        Ok(coords(
            self.inner.curvature_vector(args::number(u, "u")?),
            self.inner.dim(),
        ))
    }

    /// A curvature comb: at `count` values of `u`, the point and the curvature vector `κN`,
    /// `2·dim` numbers each; `count` an integer in [2, 2^21].
    #[wasm_bindgen(js_name = curvatureComb)]
    pub fn curvature_comb(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let n = args::count(count, "count", 2, MAX_COMB)?;
        let mut out = Vec::new();
        self.inner.curvature_comb_into(n, &mut out);
        Ok(out)
    }

    /// The Bézier control points of every segment, (3m + 1)·dim numbers.
    #[wasm_bindgen(js_name = toBezier)]
    pub fn to_bezier(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.inner.to_bezier_into(&mut out);
        out
    }

    /// The SVG path data (`d`) of the curve as exact cubic Béziers (2D curves).
    #[wasm_bindgen(js_name = toSvgPath)]
    pub fn to_svg_path(&self) -> Result<String, JsError> {
        self.inner
            .to_svg_path()
            .ok_or_else(|| err(SpecError::new("toSvgPath", "needs a 2D curve")))
    }

    /// `[{ joint, position, first, second, class }]` for every joint: the numbers cross as
    /// one `Float64Array` and the objects are made in JS.
    #[wasm_bindgen(unchecked_return_type = "Joint[]")]
    pub fn continuity(&self) -> Array {
        let joints = self.inner.continuity();
        let mut numbers = Vec::with_capacity(5 * joints.len());
        for j in &joints {
            let class = j.class as usize as f64;
            numbers.extend_from_slice(&[j.joint as f64, j.position, j.first, j.second, class]);
        }
        let mut names = String::new();
        for c in CLASSES {
            if !names.is_empty() {
                names.push(' ');
            }
            names.push_str(c.name());
        }
        args::joints(&Float64Array::from(&numbers[..]), &names)
    }

    /// de Casteljau's levels at `u` in the segment holding it: 4, 3, 2 and 1 points.
    #[wasm_bindgen(js_name = deCasteljau, unchecked_return_type = "Float64Array[]")]
    pub fn de_casteljau(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(args::number(u, "u")?);
        let (l0, l1, l2, q) = bez.de_casteljau(t);
        let dim = self.inner.dim();
        let levels: [&[DVec3]; 4] = [&l0, &l1, &l2, &[q]];
        Ok(levels
            .iter()
            .map(|l| JsValue::from(Float64Array::from(&flat(l, dim)[..])))
            .collect())
    }

    /// The two Bézier halves of the segment holding `u`, split there.
    #[wasm_bindgen(unchecked_return_type = "[Float64Array, Float64Array]")]
    pub fn split(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<Array, JsError> {
        let (bez, t) = self.inner.bezier_at(args::number(u, "u")?);
        let (a, b) = bez.split(t);
        let dim = self.inner.dim();
        Ok([a, b]
            .iter()
            .map(|h| JsValue::from(Float64Array::from(&flat(&h.to_array(), dim)[..])))
            .collect())
    }

    /// Segment `segment` in the form `Q(t) = T · M · G`, at its local `t ∈ [0, 1]`:
    /// `{ basis, rows, matrix, geometry, T, blend, point }` — its basis's name, the names of
    /// `G`'s rows, `M` as 4 rows of 4 numbers, `G` as `4 · dim` numbers (the rows one after
    /// another), `T = [t³ t² t 1]`, the blending functions `B(t) = T · M` and `Q(t)` itself.
    /// The basis is the segment's own: a centripetal or chordal Catmull-Rom segment is
    /// Hermite's, with the tangents its knots give; a clamped B-spline's end segments repeat
    /// the end point in `G`; a natural spline's are Hermite's with the solved tangents.
    #[wasm_bindgen(
        js_name = segmentBasis,
        unchecked_return_type = "{ basis: string; rows: string[]; matrix: number[][]; geometry: Float64Array; T: Float64Array; blend: Float64Array; point: Float64Array }"
    )]
    pub fn segment_basis(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] segment: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
    ) -> Result<Object, JsError> {
        let m = self.inner.segment_count();
        let i = args::count(segment, "segment", 0, m - 1)?;
        let t = args::number(t, "t")?;
        if !(0.0..=1.0).contains(&t) {
            return Err(err(SpecError::new(
                "t",
                format!("must be in [0, 1], got {}", Num(t)),
            )));
        }
        let s = &self.inner.segments()[i];
        let dim = self.inner.dim();
        let o = Object::new();
        set(&o, "basis", s.basis.name());
        let rows: Array = s
            .basis
            .row_names()
            .iter()
            .map(|r| JsValue::from(*r))
            .collect();
        set(&o, "rows", rows);
        set(&o, "matrix", super::matrix(&s.basis.matrix()));
        set(&o, "geometry", Float64Array::from(&flat(&s.g, dim)[..]));
        set(&o, "T", Float64Array::from(&[t * t * t, t * t, t, 1.0][..]));
        set(&o, "blend", Float64Array::from(&s.basis.blend(t)[..]));
        set(
            &o,
            "point",
            Float64Array::from(&flat(&[s.eval(t)], dim)[..]),
        );
        Ok(o)
    }

    /// The polyline of the flatness recursion with ratio `1 + epsilon`.
    pub fn flatten(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] epsilon: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let epsilon = args::any_number(epsilon, "epsilon")?;
        let points = self.inner.flatten(epsilon).map_err(|e| err(e.into()))?;
        Ok(flat(&points, self.inner.dim()))
    }

    /// The recursion's leaves, `4 + 2·dim` numbers each:
    /// `segment, t0, t1, depth, from (dim), to (dim)`.
    #[wasm_bindgen(js_name = flattenTree)]
    pub fn flatten_tree(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] epsilon: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let epsilon = args::any_number(epsilon, "epsilon")?;
        let dim = self.inner.dim();
        let leaves = self
            .inner
            .flatten_tree(epsilon)
            .map_err(|e| err(e.into()))?;
        let mut out = Vec::with_capacity(leaves.len() * (4 + 2 * dim));
        for l in &leaves {
            out.extend_from_slice(&[l.segment as f64, l.t0, l.t1, l.depth as f64]);
            out.extend_from_slice(&l.from.to_array()[..dim]);
            out.extend_from_slice(&l.to.to_array()[..dim]);
        }
        Ok(out)
    }

    /// A polyline within `tolerance` of the curve, with close to the fewest segments.
    #[wasm_bindgen(js_name = flattenTolerance)]
    pub fn flatten_tolerance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] tolerance: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let tolerance = args::any_number(tolerance, "tolerance")?;
        let points = self
            .inner
            .flatten_tolerance(tolerance)
            .map_err(|e| err(e.into()))?;
        Ok(flat(&points, self.inner.dim()))
    }

    /// The arc length of the whole curve.
    pub fn length(&self) -> f64 {
        self.inner.length()
    }

    /// Arc length from the start to `u`.
    #[wasm_bindgen(js_name = distanceAt)]
    pub fn distance_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.distance_at(args::number(u, "u")?))
    }

    /// The `u` at arc length `s` (clamped open, wrapped closed).
    #[wasm_bindgen(js_name = uAtDistance)]
    pub fn u_at_distance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] s: &JsValue,
    ) -> Result<f64, JsError> {
        Ok(self.inner.u_at_distance(args::number(s, "s")?))
    }

    /// The point at arc length `s`.
    #[wasm_bindgen(js_name = pointAtDistance)]
    pub fn point_at_distance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] s: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        Ok(coords(
            self.inner.point_at_distance(args::number(s, "s")?),
            self.inner.dim(),
        ))
    }

    /// The points at each of the arc lengths `distances` (at most 2^22), concatenated (`dim`
    /// numbers each): one call for many, where `pointAtDistance` costs a crossing per point.
    #[wasm_bindgen(js_name = pointsAtDistances)]
    pub fn points_at_distances(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] distances: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let distances = args::numbers(distances, "distances", MAX_DISTANCES)?;
        let dim = self.inner.dim();
        let mut out = Vec::with_capacity(distances.len() * dim);
        for &s in &distances {
            let p = self.inner.point_at_distance(s);
            out.extend_from_slice(&p.to_array()[..dim]);
        }
        Ok(out)
    }

    /// `count` points equally spaced along the curve, both ends included; `count` an integer
    /// in [2, 2^22].
    #[wasm_bindgen(js_name = sampleEvenly)]
    pub fn sample_evenly(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
    ) -> Result<Vec<f64>, JsError> {
        let n = args::count(count, "count", 2, MAX_SAMPLES)?;
        let mut out = Vec::new();
        self.inner.sample_evenly_into(n, &mut out);
        Ok(out)
    }

    /// `{ u, distance }` of the curve point nearest to `point`.
    #[wasm_bindgen(unchecked_return_type = "{ u: number; distance: number }")]
    pub fn nearest(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Numbers")] point: &JsValue,
    ) -> Result<Object, JsError> {
        let p = args::point(point, "point", self.inner.dim())?;
        let (u, distance) = self.inner.nearest(p);
        let o = Object::new();
        set(&o, "u", u);
        set(&o, "distance", distance);
        Ok(o)
    }
}
