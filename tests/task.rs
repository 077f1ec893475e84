//! The exercises of www/exercises, checked by the core in Rust, natively and under
//! wasm-bindgen-test (in Node and headless Chromium): what a teacher's own wasm test of a
//! submission would do with `inbetween::check_scene`.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use inbetween::check_scene;

/// (name, the starting scene, its reference solution), as JSON text.
const EXERCISES: [(&str, &str, &str); 3] = [
    (
        "constant-speed",
        include_str!("../www/exercises/constant-speed.json"),
        include_str!("../www/exercises/solutions/constant-speed.json"),
    ),
    (
        "no-overshoot",
        include_str!("../www/exercises/no-overshoot.json"),
        include_str!("../www/exercises/solutions/no-overshoot.json"),
    ),
    (
        "c2-loop",
        include_str!("../www/exercises/c2-loop.json"),
        include_str!("../www/exercises/solutions/c2-loop.json"),
    ),
];

#[test]
fn each_start_fails_and_each_solution_passes() {
    for (name, start, solution) in EXERCISES {
        let (task, outcomes) = check_scene(start, None).unwrap();
        assert!(
            outcomes.iter().any(|o| !o.pass),
            "{name}: the start passes: {outcomes:?}"
        );
        // The solution graded on the exercise's own task, not its copy.
        let (_, outcomes) = check_scene(solution, Some(&task)).unwrap();
        assert!(
            outcomes.iter().all(|o| o.pass),
            "{name}: the solution fails: {outcomes:?}"
        );
        assert_eq!(outcomes.len(), task.conditions.len());
    }
}

#[test]
fn a_broken_submission_is_an_error_naming_the_field() {
    let e = check_scene(
        r#"{"animation":{"path":{"kind":"linear","points":[[0,0]]},"duration":1}}"#,
        None,
    )
    .unwrap_err();
    assert_eq!(e.field, "animation.path.points", "{e}");
    let e = check_scene(
        r#"{"animation":{"path":{"kind":"linear","points":[[0,0],[1,0]]},"duration":1}}"#,
        None,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "task: missing: a scene document has one");
    assert_eq!(check_scene("[1]", None).unwrap_err().field, "scene");
}
