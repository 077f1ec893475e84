//! Property-based fuzzing of specs and queries (native): nasty numbers everywhere — NaN,
//! ±∞, 1e308, subnormals, duplicate points, zero tangents, huge counts. Nothing panics;
//! every spec is either an error naming a field or a curve whose every output is finite.
//!
//! The test command runs 256 cases per property from a fixed seed, the same every run; the
//! long run is `PROPTEST_CASES=1000000 PROPTEST_RNG_SEED=$RANDOM cargo test --release --test fuzz`
//! (any seed; the environment overrides the fixed one).
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec3;
use inbetween::Data;
use inbetween::Ease;
use inbetween::{Animation, AnimationSpec, ChannelSpec, LoopMode, Orient, Speed, Value};
use inbetween::{Curve, CurveSpec, Kind, SpecError};
use proptest::prelude::*;
use proptest::strategy::ValueTree;

/// Numbers a careless or hostile caller sends: mostly ordinary, some at the edges of
/// f64, a few invalid (so that most specs build and the queries get exercised).
fn nasty() -> impl Strategy<Value = f64> {
    prop_oneof![
        120 => -1000.0..1000.0f64,
        20 => -1e6..1e6f64,
        4 => Just(0.0),
        4 => Just(-0.0),
        4 => Just(1e100),
        4 => Just(-1e100),
        4 => Just(5e-324),
        4 => Just(1e-310),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e308),
    ]
}

/// Mostly well-formed points, some of another dimension, some repeated.
fn points() -> impl Strategy<Value = Vec<Vec<f64>>> {
    (
        prop::collection::vec((prop::collection::vec(nasty(), 2..=3), any::<u8>()), 0..10),
        2usize..=3,
    )
        .prop_map(|(raw, dim)| {
            let mut out: Vec<Vec<f64>> = Vec::new();
            for (mut p, how) in raw {
                match how % 8 {
                    0 if !out.is_empty() => p = out[out.len() - 1].clone(), // a duplicate
                    1 => {}                                                 // any dimension
                    _ => p.resize(dim, 0.0),
                }
                out.push(p);
            }
            out
        })
}

fn kind() -> impl Strategy<Value = Kind> {
    prop::sample::select(Kind::ALL.to_vec())
}

/// A curve spec as plain data, read as from JS: a spec, or the error that names the field
/// (points of mixed dimensions are caught here).
fn curve_spec() -> impl Strategy<Value = Result<CurveSpec, SpecError>> {
    (
        kind(),
        points(),
        any::<bool>(),
        any::<u8>(),
        nasty(),
        nasty(),
        any::<Option<bool>>(),
    )
        .prop_map(|(kind, points, closed, t, alpha, tension, clamped)| {
            let rows = |f: &dyn Fn(f64) -> f64| {
                let rows = points
                    .iter()
                    .map(|p| Data::Numbers(p.iter().map(|x| f(*x)).collect()));
                Data::array(rows.collect())
            };
            let tangents = match t % 4 {
                0 => Data::Null,
                1 => rows(&|_| 0.0), // zero tangents
                _ => rows(&|x| x * 0.5 - 3.0),
            };
            let alpha = if alpha.is_finite() {
                alpha.abs().fract()
            } else {
                alpha
            };
            let tension = if tension.is_finite() {
                tension.fract()
            } else {
                tension
            };
            let field = |k: &str, d: Data| (k.to_string(), d);
            let mut fields = vec![
                field("kind", Data::String(kind.name().to_string())),
                field("points", rows(&|x| x)),
                field("closed", Data::Bool(closed)),
                field("tangents", tangents),
                field("alpha", Data::Number(alpha)),
                field("tension", Data::Number(tension)),
            ];
            if let Some(c) = clamped {
                fields.push(field("clamped", Data::Bool(c)));
            }
            CurveSpec::from_data(Data::Object(fields))
        })
}

fn finite(v: DVec3) -> bool {
    v.is_finite()
}

/// Every query on a built curve, with finite arguments (the binding rejects the others).
fn exercise(c: &Curve, u: f64, count: usize, p: DVec3) -> Result<(), TestCaseError> {
    prop_assert!(finite(c.point_at(u)));
    prop_assert!(finite(c.deriv(u)) && finite(c.deriv2(u)));
    let mut out = Vec::new();
    c.sample_into(count, &mut out);
    prop_assert!(out.iter().all(|x| x.is_finite()));
    prop_assert!(c.to_bezier().iter().all(|p| finite(*p)));
    for j in c.continuity() {
        prop_assert!(j.position.is_finite() && j.first.is_finite() && j.second.is_finite());
    }
    let (bez, t) = c.bezier_at(u);
    let (a, b) = bez.split(t);
    prop_assert!(a.to_array().iter().chain(&b.to_array()).all(|p| finite(*p)));
    let (nu, nd) = c.nearest(p);
    prop_assert!(nu.is_finite() && nd.is_finite());
    let len = c.length();
    prop_assert!(len.is_finite() && len >= 0.0);
    prop_assert!(c.distance_at(u).is_finite());
    prop_assert!(c.u_at_distance(u * len).is_finite());
    prop_assert!(finite(c.point_at_distance(u * len)));
    out.clear();
    c.sample_evenly_into(count, &mut out);
    prop_assert!(out.iter().all(|x| x.is_finite()));
    if let Ok(poly) = c.flatten(0.01) {
        prop_assert!(poly.iter().all(|p| finite(*p)));
    }
    let tol = (c.size() * 1e-3).max(1e-300);
    if let Ok(poly) = c.flatten_tolerance(tol) {
        prop_assert!(poly.iter().all(|p| finite(*p)));
    }
    Ok(())
}

/// 256 cases (or `PROPTEST_CASES`) from a fixed seed (or `PROPTEST_RNG_SEED`).
fn config() -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var("PROPTEST_RNG_SEED").is_err() {
        c.rng_seed = proptest::test_runner::RngSeed::Fixed(0x1b_e7_3e_e4);
    }
    c
}

proptest! {
    #![proptest_config(config())]

    /// Any text: JSON or an error naming `json` and the byte; and a spec read from JSON is
    /// a curve or an error naming a field. Fragments of specs make most texts nearly valid.
    #[test]
    fn any_text_reads_as_json_or_says_where_not(
        parts in prop::collection::vec(prop_oneof![
            Just("{".to_string()), Just("}".to_string()), Just("[".to_string()), Just("]".to_string()),
            Just(",".to_string()), Just(":".to_string()), Just("\"kind\"".to_string()),
            Just("\"points\"".to_string()), Just("\"natural\"".to_string()), Just("null".to_string()),
            Just("true".to_string()), Just("-0.5e3".to_string()), Just("1e999".to_string()),
            Just("\"\\u00e9\\ud800\"".to_string()), any::<String>(), "[0-9.eE+-]{1,8}",
            // String escapes: pairs, lone halves of pairs, truncated and malformed ones.
            Just("\"".to_string()), Just("\\".to_string()), Just("\\uD83D\\uDE00".to_string()),
            Just("\\uD800".to_string()), Just("\\uDC00".to_string()), Just("\\u".to_string()),
            "\\\\[\"\\\\/bfnrtux]", "\\\\u[0-9a-fA-FdD+-]{0,5}",
        ], 0..24),
    ) {
        let text = parts.concat();
        match Data::from_json(&text) {
            Err(e) => prop_assert!(e.field == "json" && e.rule.contains(" at byte "), "{}", e),
            Ok(d) => {
                if let Ok(spec) = CurveSpec::from_data(d) {
                    if let Err(e) = Curve::new(&spec) {
                        prop_assert!(!e.field.is_empty() && !e.rule.is_empty());
                    }
                }
            }
        }
    }

    /// Any UTF-16 code units written as `\\u` escapes (sometimes between plain text) read back
    /// as the standard library decodes them, or, where it finds a lone surrogate, as an error
    /// naming `json` and a byte.
    #[test]
    fn unicode_escapes_decode_as_utf16_does(
        units in prop::collection::vec(prop_oneof![
            4 => any::<u16>(),
            2 => 0xD800u16..0xE000,
            1 => Just(0xD83Du16),
            1 => Just(0xDE00u16),
        ], 0..12),
        plain in prop::collection::vec(any::<bool>(), 12),
    ) {
        let mut text = String::from("\"");
        for (i, u) in units.iter().enumerate() {
            text += &format!("\\u{u:04x}");
            if plain[i] {
                text.push('é');
            }
        }
        text.push('"');
        let mut expected = Vec::new();
        for (i, u) in units.iter().enumerate() {
            expected.push(*u);
            if plain[i] {
                expected.push(0xE9); // é
            }
        }
        let decoded: Result<String, _> = char::decode_utf16(expected.iter().copied()).collect();
        match (Data::from_json(&text), decoded) {
            (Ok(d), Ok(want)) => prop_assert_eq!(d, Data::String(want)),
            (Err(e), Err(_)) => prop_assert!(e.field == "json" && e.rule.contains(" at byte "), "{}", e),
            (got, want) => prop_assert!(false, "{}: {:?} but UTF-16 says {:?}", text, got, want),
        }
    }

    /// Any string, written with every character escaped or not at random (escapes as
    /// UTF-16, pairs beyond U+FFFF), reads back as itself.
    #[test]
    fn strings_round_trip_through_json_escapes(s in any::<String>(), pick in any::<u64>()) {
        let mut text = String::from("\"");
        for (i, c) in s.chars().enumerate() {
            let escape = (pick >> (i % 64)) & 1 == 1 || c == '"' || c == '\\' || c < ' ';
            if escape {
                for u in c.encode_utf16(&mut [0; 2]) {
                    text += &format!("\\u{u:04X}");
                }
            } else {
                text.push(c);
            }
        }
        text.push('"');
        prop_assert_eq!(Data::from_json(&text), Ok(Data::String(s)));
    }

    #[test]
    fn curves_build_or_say_why_and_then_answer_finitely(
        spec in curve_spec(),
        u in -3.0..3.0f64,
        count in 2usize..300,
        q in prop::collection::vec(-2000.0..2000.0f64, 3),
    ) {
        match spec.and_then(|s| Curve::new(&s)) {
            Err(e) => prop_assert!(!e.field.is_empty() && !e.rule.is_empty()),
            Ok(c) => exercise(&c, u, count, DVec3::new(q[0], q[1], if c.dim() == 3 { q[2] } else { 0.0 }))?,
        }
    }

    #[test]
    fn animations_build_or_say_why_and_then_answer_finitely(
        path in curve_spec(),
        duration in nasty(),
        key_times in prop::option::of(prop::collection::vec(nasty(), 0..12)),
        speed in prop::sample::select(vec![Speed::Keyed, Speed::Constant]),
        ease_pick in 0usize..40,
        ease_args in prop::collection::vec(nasty(), 4),
        looping in prop::sample::select(vec![LoopMode::Once, LoopMode::Repeat, LoopMode::Pingpong]),
        orient in prop::sample::select(vec![Orient::Fixed, Orient::Path]),
        rot in prop::collection::vec(nasty(), 0..12),
        quat in any::<bool>(),
        times in prop::collection::vec(prop_oneof![-1e3..1e3f64, Just(1e7), Just(-1e15), Just(1e300)], 1..6),
    ) {
        let path = match path {
            Ok(p) => p,
            Err(e) => return { prop_assert!(!e.field.is_empty() && !e.rule.is_empty()); Ok(()) },
        };
        let names = Ease::names();
        // Object eases go through the parser, as from JS, so that its checks are exercised.
        let ease = if ease_pick < names.len() {
            Ease::try_from_name(&names[ease_pick])
        } else {
            let [a, b, c, d] = [ease_args[0], ease_args[1], ease_args[2], ease_args[3]];
            let field = |k: &str, d: Data| (k.to_string(), d);
            let fields = match ease_pick % 4 {
                0 => vec![field("accelerate", Data::Number(a)), field("decelerate", Data::Number(b))],
                1 => vec![field("cubicBezier", Data::Numbers(vec![a, b, c, d]))],
                2 => vec![field("sineCruise", Data::Numbers(vec![a, b]))],
                _ => vec![field("steps", Data::Number(a))],
            };
            Ease::from_data(Data::Object(fields)).ok()
        };
        let n = path.point_count();
        let rotations = (!rot.is_empty()).then(|| {
            (0..n).map(|i| {
                let x = rot[i % rot.len()];
                if quat { Value::Vector(vec![0.0, 0.0, x.sin(), x.cos()]) } else { Value::Scalar(x) }
            }).collect()
        }).map(ChannelSpec::PerPoint);
        let scale = ChannelSpec::PerPoint((0..n).map(|i| Value::Scalar(rot.get(i).copied().unwrap_or(1.0))).collect());
        let channels = vec![("scale".to_string(), scale)];
        let spec = AnimationSpec {
            path, duration, key_times, speed, ease, looping, orient, rotations, channels: Some(channels),
            timing: None,
        };
        match Animation::new(&spec) {
            Err(e) => prop_assert!(!e.field.is_empty() && !e.rule.is_empty()),
            Ok(a) => {
                for &t in &times {
                    prop_assert!(finite(a.position_at(t)), "position at {}", t);
                    prop_assert!(a.distance_at(t).is_finite());
                    let v = a.speed_at(t);
                    prop_assert!(v.is_finite() && v >= 0.0);
                    let mut s = Vec::new();
                    a.state_into(t, &mut s);
                    prop_assert!(s.iter().all(|x| x.is_finite()), "state {:?} at {}", s, t);
                    for (_, _, v) in a.channels_at(t) {
                        prop_assert!(v.iter().all(|x| x.is_finite()));
                    }
                }
            }
        }
    }
}

/// The properties above must reach the queries: a good share of the generated specs build.
#[test]
fn generated_specs_mostly_build() {
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut built = 0;
    for _ in 0..200 {
        let spec = curve_spec().new_tree(&mut runner).unwrap().current();
        built += usize::from(spec.and_then(|s| Curve::new(&s)).is_ok());
    }
    assert!(
        built >= 40,
        "only {built} of 200 generated curve specs build"
    );
}
