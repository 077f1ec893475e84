//! Reading a [`Task`] from plain data: `{ id?, title?, text?, conditions: [ … ] }`, each
//! condition an object led by one of these fields (every error naming its field,
//! `conditions[2].between[1]`):
//!
//! | condition | reads as |
//! | --- | --- |
//! | `{ "passes": [x, y], "between": [t0, t1], "within": r }` | [`Condition::Passes`] |
//! | `{ "arrives": "still", "within"?: v }` (default 1e-6 units/s) | [`Condition::ArrivesStill`] |
//! | `{ "overshoot": "none", "within"?: e }` (default 0) | [`Condition::NoOvershoot`] |
//! | `{ "continuity": "C1" }` (`"C0"`, `"G1"`, `"C1"`, `"C2"`) | [`Condition::Continuity`] |
//! | `{ "inside": [x0, y0, x1, y1] }` (3D: `[x0, y0, z0, x1, y1, z1]`) | [`Condition::Inside`] |
//! | `{ "length": [min, max] }` | [`Condition::Length`] |
//! | `{ "speed": "constant", "within": 0.01 }` | [`Condition::ConstantSpeed`] |
//!
//! `id`, `title` and `text` are strings for the people (a grader matches tasks by `id`);
//! the core reads and checks them but measures only the conditions.

use super::curve::coordinate;
use super::data::{self, Data, Fields};
use super::error::SpecError;
use super::AnimationSpec;
use crate::animation::Animation;
use crate::curve::Continuity;
use crate::task::{Condition, Outcome, Task};
use glam::DVec3;

/// The most conditions a task may have.
pub const MAX_CONDITIONS: usize = 64;

/// The fields that lead a condition, and what each must be.
const LEADS: [&str; 7] = ["passes", "arrives", "overshoot", "continuity", "inside", "length", "speed"];

/// A task read from data; every error's field starts with `task` (`task.conditions[2]`).
pub fn task_from_data(d: Data) -> Result<Task, SpecError> {
    read(d).map_err(|e| e.within("task"))
}

/// A scene document's own check, for graders and tests (a wasm-bindgen test, a Rust tool):
/// the JSON text of `{ animation, task, … }` as the playground exports it, its `task`
/// checked on its `animation`. With `task` given, that task is checked instead of the
/// document's own (a teacher's, on a student's scene). Errors name the field
/// (`animation.path.points`, `task.conditions[0]`).
pub fn check_scene(json: &str, task: Option<&Task>) -> Result<(Task, Vec<Outcome>), SpecError> {
    let mut doc = match Data::from_json(json)? {
        Data::Object(fields) => fields,
        d => return Err(data::invalid("scene", &d, "a scene document object")),
    };
    let mut take = |name: &str| match doc.iter().position(|(k, _)| k == name) {
        Some(i) => Ok(doc.swap_remove(i).1),
        None => Err(SpecError::new(name, "missing: a scene document has one")),
    };
    let animation = AnimationSpec::from_data(take("animation")?).map_err(|e| e.within("animation"))?;
    let a = Animation::new(&animation).map_err(|e| e.within("animation"))?;
    let task = match task {
        Some(t) => t.clone(),
        None => task_from_data(take("task")?)?,
    };
    let outcomes = task.check(&a);
    Ok((task, outcomes))
}

fn read(d: Data) -> Result<Task, SpecError> {
    let mut f = Fields::new(d, &["id", "title", "text", "conditions"], "a task object { conditions, … }")?;
    for name in ["id", "title", "text"] {
        match f.take(name) {
            Data::Null | Data::String(_) => {}
            d => return Err(data::invalid(name, &d, "a string")),
        }
    }
    let items = match f.require("conditions").map_err(|e| e.or_whole("conditions"))? {
        Data::Array(items) => items,
        Data::Numbers(v) if v.is_empty() => Vec::new(),
        d => return Err(data::invalid("conditions", &d, "an array of conditions")),
    };
    if items.is_empty() || items.len() > MAX_CONDITIONS {
        let rule = format!("must have 1 to {MAX_CONDITIONS} conditions, got {}", items.len());
        return Err(SpecError::new("conditions", rule));
    }
    let conditions = items
        .into_iter()
        .enumerate()
        .map(|(i, d)| condition(d).map_err(|e| e.or_whole("").within(&format!("conditions[{i}]"))))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Task { conditions })
}

/// A number field: finite, and at least 0 when `nonnegative`.
fn number(f: &mut Fields, name: &str, default: Option<f64>) -> Result<f64, SpecError> {
    let x = match (data::number(name, f.take(name))?, default) {
        (Some(x), _) => x,
        (None, Some(x)) => x,
        (None, None) => return Err(SpecError::new("", format!("missing field `{name}`"))),
    };
    if !x.is_finite() || x < 0.0 {
        return Err(SpecError::new(name, "must be a finite number ≥ 0"));
    }
    Ok(x)
}

/// An array field of exactly one of `lengths` numbers, each a coordinate.
fn coordinates(f: &mut Fields, name: &str, lengths: &[usize]) -> Result<Vec<f64>, SpecError> {
    let v = match data::numbers(name, f.take(name))? {
        Some(v) => v,
        None => return Err(SpecError::new("", format!("missing field `{name}`"))),
    };
    if !lengths.contains(&v.len()) {
        let want: Vec<String> = lengths.iter().map(|n| n.to_string()).collect();
        return Err(SpecError::new(name, format!("must have {} numbers, got {}", want.join(" or "), v.len())));
    }
    v.iter()
        .enumerate()
        .map(|(i, &x)| coordinate(&format!("{name}[{i}]"), x))
        .collect()
}

/// A string field that must be `word`.
fn word(f: &mut Fields, name: &str, word: &str) -> Result<(), SpecError> {
    match f.take(name) {
        Data::String(s) if s == word => Ok(()),
        d => Err(data::invalid(name, &d, &format!("\"{word}\""))),
    }
}

fn point(v: &[f64]) -> DVec3 {
    DVec3::new(v[0], v[1], v.get(2).copied().unwrap_or(0.0))
}

fn condition(d: Data) -> Result<Condition, SpecError> {
    let names: Vec<&str> = LEADS.iter().copied().chain(["between", "within"]).collect();
    let lead = match &d {
        Data::Object(fields) => {
            let found: Vec<&str> = LEADS.iter().copied().filter(|l| fields.iter().any(|(k, _)| k == l)).collect();
            if found.len() != 1 {
                let rule = format!("must have exactly one of {}, got {}", data::list(LEADS, "`"), found.len());
                return Err(SpecError::new("", rule));
            }
            found[0]
        }
        d => return Err(data::invalid("", d, "a condition object")),
    };
    let mut f = Fields::new(d, &names, "a condition object")?;
    let no = |f: &mut Fields, name: &str| match f.take(name) {
        Data::Null => Ok(()),
        _ => Err(SpecError::new(name, format!("is not read by a `{lead}` condition"))),
    };
    let c = match lead {
        "passes" => {
            let p = coordinates(&mut f, "passes", &[2, 3])?;
            let t = coordinates(&mut f, "between", &[2])?;
            if t[0] > t[1] {
                return Err(SpecError::new("between", "must be [t0, t1] with t0 ≤ t1"));
            }
            Condition::Passes { point: point(&p), t0: t[0], t1: t[1], within: number(&mut f, "within", None)? }
        }
        "arrives" => {
            word(&mut f, "arrives", "still")?;
            no(&mut f, "between")?;
            Condition::ArrivesStill { within: number(&mut f, "within", Some(1e-6))? }
        }
        "overshoot" => {
            word(&mut f, "overshoot", "none")?;
            no(&mut f, "between")?;
            Condition::NoOvershoot { within: number(&mut f, "within", Some(0.0))? }
        }
        "continuity" => {
            let classes = [("C0", Continuity::C0), ("G1", Continuity::G1), ("C1", Continuity::C1), ("C2", Continuity::C2)];
            let class = data::choice("continuity", f.take("continuity"), &classes)?
                .ok_or_else(|| SpecError::new("continuity", "must be one of `C0`, `G1`, `C1`, `C2`"))?;
            no(&mut f, "between")?;
            no(&mut f, "within")?;
            Condition::Continuity { class }
        }
        "inside" => {
            let v = coordinates(&mut f, "inside", &[4, 6])?;
            let (lo, hi) = v.split_at(v.len() / 2);
            if lo.iter().zip(hi).any(|(a, b)| a > b) {
                return Err(SpecError::new("inside", "must be the least corner, then the greatest"));
            }
            no(&mut f, "between")?;
            no(&mut f, "within")?;
            Condition::Inside { min: point(lo), max: point(hi), dims: lo.len() }
        }
        "length" => {
            let v = coordinates(&mut f, "length", &[2])?;
            if v[0] < 0.0 || v[0] > v[1] {
                return Err(SpecError::new("length", "must be [min, max] with 0 ≤ min ≤ max"));
            }
            no(&mut f, "between")?;
            no(&mut f, "within")?;
            Condition::Length { min: v[0], max: v[1] }
        }
        _ => {
            word(&mut f, "speed", "constant")?;
            no(&mut f, "between")?;
            Condition::ConstantSpeed { within: number(&mut f, "within", None)? }
        }
    };
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(json: &str) -> Result<Task, String> {
        task_from_data(Data::from_json(json).unwrap()).map_err(|e| e.to_string())
    }

    #[test]
    fn every_condition_reads() {
        let t = read(
            r#"{ "id": "all", "title": "All", "conditions": [
            { "passes": [300, 200], "between": [1, 1.4], "within": 5 },
            { "arrives": "still" }, { "overshoot": "none", "within": 0.5 },
            { "continuity": "C1" }, { "inside": [0, 0, 960, 600] }, { "length": [0, 900] },
            { "speed": "constant", "within": 0.01 } ] }"#,
        )
        .unwrap();
        assert_eq!(t.conditions.len(), 7);
        assert_eq!(t.conditions[0], Condition::Passes { point: DVec3::new(300.0, 200.0, 0.0), t0: 1.0, t1: 1.4, within: 5.0 });
        assert_eq!(t.conditions[1], Condition::ArrivesStill { within: 1e-6 });
        assert_eq!(t.conditions[3], Condition::Continuity { class: Continuity::C1 });
    }

    #[test]
    fn each_error_names_its_field() {
        let cases = [
            (r#"{}"#, "task.conditions: missing field `conditions`"),
            (r#"{ "conditions": [] }"#, "task.conditions: must have 1 to 64 conditions, got 0"),
            (r#"{ "conditions": [{ "passes": [1, 2] }] }"#, "task.conditions[0]: missing field `between`"),
            (r#"{ "conditions": [{ "passes": [1, 2], "between": [2, 1], "within": 1 }] }"#, "task.conditions[0].between: must be [t0, t1] with t0 ≤ t1"),
            (r#"{ "conditions": [{ "passes": [1, "x"], "between": [0, 1], "within": 1 }] }"#, "task.conditions[0].passes[1]: invalid type: string \"x\", expected a number"),
            (r#"{ "conditions": [{ "length": [0, 9], "speed": "constant" }] }"#, "task.conditions[0]: must have exactly one of `passes`, `arrives`, `overshoot`, `continuity`, `inside`, `length`, `speed`, got 2"),
            (r#"{ "conditions": [{ "arrives": "fast" }] }"#, "task.conditions[0].arrives: invalid type: string \"fast\", expected \"still\""),
            (r#"{ "conditions": [{ "continuity": "C3" }] }"#, "task.conditions[0].continuity: unknown variant `C3`, expected one of `C0`, `G1`, `C1`, `C2`"),
            (r#"{ "conditions": [{ "inside": [10, 0, 0, 10] }] }"#, "task.conditions[0].inside: must be the least corner, then the greatest"),
            (r#"{ "conditions": [{ "speed": "constant", "within": -1 }] }"#, "task.conditions[0].within: must be a finite number ≥ 0"),
            (r#"{ "conditions": [{ "length": [0, 9], "within": 1 }] }"#, "task.conditions[0].within: is not read by a `length` condition"),
            (r#"{ "title": 5, "conditions": [{ "length": [0, 9] }] }"#, "task.title: invalid type: number 5, expected a string"),
            (r#"{ "conditions": [{ "continuity": null }] }"#, "task.conditions[0].continuity: must be one of `C0`, `G1`, `C1`, `C2`"),
            (r#"{ "conditions": [{ "colour": "red" }] }"#, "task.conditions[0]: must have exactly one of `passes`, `arrives`, `overshoot`, `continuity`, `inside`, `length`, `speed`, got 0"),
        ];
        for (json, want) in cases {
            assert_eq!(read(json).unwrap_err(), want, "{json}");
        }
    }
}
