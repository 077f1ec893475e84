//! Tracks read from JSON specs, natively and in wasm (headless Chromium and Node): the
//! reader, the handle rules and the extrapolation give the same numbers in both.

use inbetween::Data;
use inbetween::TrackSpec;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn track(json: &str) -> TrackSpec {
    TrackSpec::from_data(Data::from_json(json).unwrap()).unwrap()
}

#[test]
fn a_track_from_json_evaluates_its_rules() {
    let s = track(
        r#"{"keys": [{"time": 0, "value": 0}, {"time": 1, "value": 3, "handles": "auto"},
                      {"time": 3, "value": 4, "interpolation": "hold"}, {"time": 4, "value": 0}],
            "after": "cycle"}"#,
    );
    let t = &s.track;
    assert!(s.scalar);
    // Bessel's slope at key 1: (Δt1·s0 + Δt0·s1) / (Δt0 + Δt1) = (2·3 + 1·0.5) / 3.
    let want = (2.0 * 3.0 + 0.5) / 3.0;
    assert!(
        (t.deriv(1.0)[0] - want).abs() < 1e-13,
        "{}",
        t.deriv(1.0)[0]
    );
    // The hold, and the cycle after the last key (period 4).
    assert_eq!(t.value_at(3.5)[0], 4.0);
    assert_eq!(t.value_at(7.5)[0], 4.0);
    assert!((t.value_at(5.0)[0] - 3.0).abs() < 1e-12);
}

#[test]
fn errors_name_the_key_and_field() {
    let e = TrackSpec::from_data(
        Data::from_json(
            r#"{"keys": [{"time": 0, "value": [0, 1]}, {"time": 1, "value": [1, "x"]}]}"#,
        )
        .unwrap(),
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "keys[1].value[1]: invalid type: string \"x\", expected a number"
    );
}
