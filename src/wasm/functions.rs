//! The exported functions: eases, bases, quaternions.

use super::{args, err, MAX_EASE_SAMPLES, MAX_QUATERNION_KEYS};
use crate::ease::Ease;
use crate::export::number::Num;
use crate::geom::basis::Basis;
use crate::kinds::Kind;
use crate::rotation::{interpolate, is_unit, QuatMode};
use crate::spec::data::list;
use crate::spec::error::SpecError;
use glam::DQuat;
use js_sys::Array;
use wasm_bindgen::prelude::*;

/// `count` values of an ease (a name or an ease object) at `τ = k / (count − 1)`; `count`
/// an integer in [2, 2^24].
#[wasm_bindgen(js_name = sampleEase)]
pub fn sample_ease(
    #[wasm_bindgen(unchecked_param_type = "Ease")] ease: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] count: &JsValue,
) -> Result<Vec<f64>, JsError> {
    let ease = Ease::from_data(args::data(ease, "ease")?).map_err(err)?;
    let n = args::count(count, "count", 2, MAX_EASE_SAMPLES)?;
    Ok(ease.sample(n))
}

/// The rotation at `u` over quaternion keys (`[x, y, z, w]` each, flattened; at most 2^16
/// keys), by `mode`: `"slerp"`, `"squad"` or `"naive"` (component-wise lerp of the keys as
/// given).
#[wasm_bindgen(js_name = interpolateQuaternions)]
pub fn interpolate_quaternions(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] keys: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "boolean")] closed: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"slerp\" | \"squad\" | \"naive\"")] mode: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] u: &JsValue,
) -> Result<Vec<f64>, JsError> {
    let keys = args::numbers(keys, "keys", 4 * MAX_QUATERNION_KEYS)?;
    let closed = args::boolean(closed, "closed")?;
    let mode = match args::string(mode, "mode")?.as_str() {
        "slerp" => QuatMode::Slerp,
        "squad" => QuatMode::Squad,
        "naive" => QuatMode::Naive,
        other => {
            let rule = format!("must be slerp, squad or naive, got \"{other}\"");
            return Err(err(SpecError::new("mode", rule)));
        }
    };
    let u = args::number(u, "u")?;
    let least = if closed { 3 } else { 2 };
    if keys.len() % 4 != 0 || keys.len() < 4 * least {
        let rule = format!(
            "must be at least {least} quaternions of 4 numbers, got {} numbers",
            keys.len()
        );
        return Err(err(SpecError::new("keys", rule)));
    }
    let mut qs = Vec::with_capacity(keys.len() / 4);
    for (i, c) in keys.chunks_exact(4).enumerate() {
        let q = DQuat::from_xyzw(c[0], c[1], c[2], c[3]);
        if !is_unit(q) {
            return Err(err(SpecError::new(
                format!("keys[{i}]"),
                "must be a unit quaternion",
            )));
        }
        qs.push(q);
    }
    let q = interpolate(&qs, closed, mode, u);
    Ok(vec![q.x, q.y, q.z, q.w])
}

/// The rotation matrix of a unit quaternion `[x, y, z, w]`: its columns, the images of the
/// x, y and z axes (9 numbers).
#[wasm_bindgen(js_name = rotationAxes)]
pub fn rotation_axes(
    #[wasm_bindgen(unchecked_param_type = "Numbers")] q: &JsValue,
) -> Result<Vec<f64>, JsError> {
    let q = args::numbers(q, "q", 4)?;
    let [x, y, z, w] = q[..] else {
        let rule = format!("must have 4 numbers, got {}", q.len());
        return Err(err(SpecError::new("q", rule)));
    };
    let m = crate::rotation::try_axes(DQuat::from_xyzw(x, y, z, w))
        .ok_or_else(|| err(SpecError::new("q", "must not be zero")))?;
    Ok(m.to_cols_array().to_vec())
}

/// Every ease name, for menus.
#[wasm_bindgen(js_name = easeNames)]
pub fn ease_names() -> Vec<String> {
    Ease::names()
}

fn basis_of(kind: &JsValue) -> Result<Basis, JsError> {
    let name = args::string(kind, "kind")?;
    let kind = Kind::try_from_name(&name).ok_or_else(|| {
        let names = list(Kind::ALL.iter().map(|k| k.name()), "");
        let rule = format!("must be one of {names}, got \"{name}\"");
        err(SpecError::new("kind", rule))
    })?;
    Ok(kind.basis())
}

/// The kinds' rules of point counts, the core's own (`Kind::count_rule`): for each kind in
/// the order of `Kind` (linear, hermite, bezier, bspline, catmull-rom, natural), for each of
/// open, closed, open unclamped and closed unclamped (unclamped counts for bspline only),
/// `minPoints, per, offset`: `n ≥ minPoints` points, with `n + offset` a multiple of `per`,
/// make `(n + offset) / per` segments. 72 numbers.
#[wasm_bindgen(js_name = kindRules)]
pub fn kind_rules() -> Vec<f64> {
    KIND_RULES.iter().map(|&x| f64::from(x)).collect()
}

/// [`kind_rules`]' table, computed when the crate compiles.
const KIND_RULES: [i8; 72] = {
    let mut out = [0; 72];
    let mut k = 0;
    while k < 24 {
        let r = Kind::ALL[k / 4].count_rule(k % 2 == 1, k % 4 < 2);
        out[3 * k] = r.min_points as i8;
        out[3 * k + 1] = r.per as i8;
        out[3 * k + 2] = r.offset as i8;
        k += 1;
    }
    out
};

/// The kind's basis matrix `M` as 4 rows of 4 numbers (natural splines use Hermite's).
#[wasm_bindgen(js_name = basisMatrix, unchecked_return_type = "number[][]")]
pub fn basis_matrix(
    #[wasm_bindgen(unchecked_param_type = "Kind")] kind: &JsValue,
) -> Result<Array, JsError> {
    Ok(super::matrix(&basis_of(kind)?.matrix()))
}

/// The blending functions `B(t) = T · M`: the weight of each of the four geometry rows, at
/// `t ∈ [0, 1]`.
#[wasm_bindgen]
pub fn blend(
    #[wasm_bindgen(unchecked_param_type = "Kind")] kind: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] t: &JsValue,
) -> Result<Vec<f64>, JsError> {
    let basis = basis_of(kind)?;
    let t = args::number(t, "t")?;
    if !(0.0..=1.0).contains(&t) {
        let rule = format!("must be in [0, 1], got {}", Num(t));
        return Err(err(SpecError::new("t", rule)));
    }
    Ok(basis.blend(t).to_vec())
}
