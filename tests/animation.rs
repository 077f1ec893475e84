//! Eases, timing, loops and rotations of `Animation`; native and wasm32.

mod common;

use common::*;
use glam::{DQuat, DVec3};
use inbetween::Data;
use inbetween::Ease;
use inbetween::{Animation, AnimationSpec};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn anim(json: &str) -> Result<Animation, inbetween::SpecError> {
    let spec = AnimationSpec::from_data(Data::from_json(json)?)?;
    Animation::new(&spec)
}

fn ease(json: &str) -> Ease {
    Ease::from_data(Data::from_json(json).unwrap()).unwrap()
}

const PATH: &str =
    r#"{"kind":"catmull-rom","points":[[0,0],[100,60],[220,40],[300,160],[180,260]]}"#;
const LOOP: &str = r#"{"kind":"catmull-rom","closed":true,"points":[[0,0],[100,60],[220,40],[300,160],[180,260]]}"#;

fn all_eases() -> Vec<Ease> {
    let mut v: Vec<Ease> = Ease::names()
        .iter()
        .map(|n| Ease::try_from_name(n).unwrap())
        .collect();
    for j in [
        r#"{"accelerate":0.2,"decelerate":0.3}"#,
        r#"{"accelerate":0.5,"decelerate":0.5}"#,
        r#"{"sineCruise":[0.25,0.75]}"#,
        r#"{"sineCruise":[0,1]}"#,
        r#"{"cubicBezier":[0.25,0.1,0.25,1]}"#,
        r#"{"cubicBezier":[0.68,-0.55,0.27,1.55]}"#,
        r#"{"steps":4}"#,
    ] {
        v.push(ease(j));
    }
    v
}

#[test]
fn every_ease_starts_at_0_ends_at_1_and_is_monotone_where_its_family_is() {
    for e in all_eases() {
        assert_eq!(e.eval(0.0), 0.0, "{e:?}");
        assert_eq!(e.eval(1.0), 1.0, "{e:?}");
        let vals: Vec<f64> = (0..=1000).map(|k| e.eval(k as f64 / 1000.0)).collect();
        assert!(vals.iter().all(|v| v.is_finite()));
        if e.is_monotone() {
            assert!(
                vals.windows(2).all(|w| w[1] >= w[0] - 1e-15),
                "{e:?} is not monotone"
            );
        }
    }
}

#[test]
fn ease_derivatives_agree_with_their_values() {
    for e in all_eases() {
        if matches!(e, Ease::Steps(_)) {
            continue;
        }
        for k in 1..100 {
            let t = k as f64 / 100.0 + 0.001;
            let h = 1e-7;
            let fd = (e.eval(t + h) - e.eval(t - h)) / (2.0 * h);
            let d = e.eval_dual(t).d;
            assert!(
                (fd - d).abs() <= 1e-5 * (1.0 + d.abs()),
                "{e:?} at {t}: {d} vs {fd}"
            );
        }
    }
}

/// CSS cubic-bezier by plain bisection: an independent solver.
fn css_reference(x1: f64, y1: f64, x2: f64, y2: f64, tau: f64) -> f64 {
    let b = |s: f64, p1: f64, p2: f64| {
        let r = 1.0 - s;
        3.0 * r * r * s * p1 + 3.0 * r * s * s * p2 + s * s * s
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if b(mid, x1, x2) < tau {
            lo = mid
        } else {
            hi = mid
        }
    }
    b(0.5 * (lo + hi), y1, y2)
}

#[test]
fn cubic_bezier_is_css_timing_for_the_keywords() {
    let keywords = [
        (0.25, 0.1, 0.25, 1.0),
        (0.42, 0.0, 1.0, 1.0),
        (0.0, 0.0, 0.58, 1.0),
        (0.42, 0.0, 0.58, 1.0),
    ];
    for (x1, y1, x2, y2) in keywords {
        let e = ease(&format!(r#"{{"cubicBezier":[{x1},{y1},{x2},{y2}]}}"#));
        for k in 0..=100 {
            let t = k as f64 / 100.0;
            assert!(
                (e.eval(t) - css_reference(x1, y1, x2, y2, t)).abs() <= 1e-9,
                "({x1},{y1},{x2},{y2}) at {t}"
            );
        }
    }
    let in_out = ease(r#"{"cubicBezier":[0.42,0,0.58,1]}"#);
    assert!((in_out.eval(0.5) - 0.5).abs() < 1e-12);
    let (ein, eout) = (
        ease(r#"{"cubicBezier":[0.42,0,1,1]}"#),
        ease(r#"{"cubicBezier":[0,0,0.58,1]}"#),
    );
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        assert!((eout.eval(t) - (1.0 - ein.eval(1.0 - t))).abs() < 1e-9);
    }
}

#[test]
fn closed_forms_of_named_eases() {
    let t: f64 = 0.3;
    assert!(
        (ease(r#""sine""#).eval(t)
            - ((std::f64::consts::PI * t - std::f64::consts::FRAC_PI_2).sin() + 1.0) / 2.0)
            .abs()
            < 1e-15
    );
    assert!((ease(r#""smoothstep""#).eval(t) - (3.0 * t * t - 2.0 * t * t * t)).abs() < 1e-15);
    assert!((ease(r#""cubic-in""#).eval(t) - t.powi(3)).abs() < 1e-15);
    assert!((ease(r#""quad-out""#).eval(t) - (1.0 - (1.0 - t).powi(2))).abs() < 1e-15);
    assert!((ease(r#""back-in""#).eval(t) - t * t * (2.70158 * t - 1.70158)).abs() < 1e-15);
    assert_eq!(ease(r#"{"steps":4}"#).eval(0.3), 0.25);
    assert_eq!(ease(r#"{"steps":4}"#).eval(0.99), 0.75);
    // Constant acceleration: at the end of the ramp a/2 · v with v = 1/(1 − a/2 − d/2).
    let acc = ease(r#"{"accelerate":0.2,"decelerate":0.3}"#);
    let v = 1.0 / (1.0 - 0.1 - 0.15);
    assert!((acc.eval(0.2) - 0.1 * v).abs() < 1e-15);
    assert!(
        (acc.eval_dual(0.5).d - v).abs() < 1e-12,
        "cruise at the peak speed"
    );
    assert!(ease(r#""back-in""#).eval(0.2) < 0.0, "back overshoots");
    assert!(ease(r#""elastic-out""#).eval(0.2) > 1.0);
}

#[test]
fn bad_eases_name_the_field() {
    for (json, needle) in [
        (
            r#"{"path":PATH,"duration":2,"ease":"wobble"}"#,
            "unknown ease \"wobble\"",
        ),
        (
            r#"{"path":PATH,"duration":2,"ease":{"steps":2.5}}"#,
            "steps: must be an integer",
        ),
        (
            r#"{"path":PATH,"duration":2,"ease":{"accelerate":0.7,"decelerate":0.6}}"#,
            "at most 1",
        ),
        (
            r#"{"path":PATH,"duration":2,"ease":{"cubicBezier":[1.2,0,0.5,1]}}"#,
            "cubicBezier[0]",
        ),
        (
            r#"{"path":PATH,"duration":2,"ease":{"spin":1}}"#,
            "unknown ease object key",
        ),
    ] {
        let e = anim(&json.replace("PATH", PATH)).unwrap_err();
        assert!(
            e.field.starts_with("ease") && e.to_string().contains(needle),
            "{e}"
        );
    }
}

#[test]
fn bad_animation_specs_name_the_field() {
    for (json, field) in [
        (r#"{"path":PATH,"duration":0}"#, "duration"),
        (r#"{"path":PATH,"duration":-1}"#, "duration"),
        (
            r#"{"path":PATH,"duration":2,"keyTimes":[0,1,1,1.5,2]}"#,
            "keyTimes[2]",
        ),
        (
            r#"{"path":PATH,"duration":2,"keyTimes":[0,1,2]}"#,
            "keyTimes",
        ),
        (
            r#"{"path":PATH,"duration":2,"keyTimes":[0.1,1,1.2,1.5,2]}"#,
            "keyTimes[0]",
        ),
        (
            r#"{"path":PATH,"duration":2,"keyTimes":[0,1,1.2,1.5,3]}"#,
            "keyTimes[4]",
        ),
        (r#"{"path":PATH,"duration":2,"speed":"fast"}"#, "speed"),
        (r#"{"path":PATH,"duration":2,"loop":"forever"}"#, "loop"),
        (
            r#"{"path":PATH,"duration":2,"rotations":[0,1]}"#,
            "rotations",
        ),
        (
            r#"{"path":PATH,"duration":2,"channels":{"scale":[1,2]}}"#,
            "channels.scale",
        ),
        (
            r#"{"path":{"kind":"linear","points":[[0,0]]},"duration":2}"#,
            "path.points",
        ),
    ] {
        let e = anim(&json.replace("PATH", PATH)).unwrap_err();
        assert_eq!(e.field, field, "{json}: {e}");
    }
    let e = anim(&format!(r#"{{"path":{PATH},"duration":2,"extra":1}}"#)).unwrap_err();
    assert!(e.to_string().contains("unknown field `extra`"), "{e}");
    let q = r#"{"path":{"kind":"linear","points":[[0,0,0],[1,0,0]]},"duration":1,"rotations":[[0,0,0,2],[0,0,0,1]]}"#;
    let e = anim(q).unwrap_err();
    assert_eq!(e.field, "rotations[0]");
    assert!(e.rule.contains("unit quaternion"));
}

#[test]
fn keyed_timing_passes_every_key_at_its_time() {
    let a = anim(&format!(
        r#"{{"path":{PATH},"duration":4,"keyTimes":[0,0.5,2,3,4]}}"#
    ))
    .unwrap();
    let keys = [
        [0.0, 0.0],
        [100.0, 60.0],
        [220.0, 40.0],
        [300.0, 160.0],
        [180.0, 260.0],
    ];
    for (k, t) in keys.iter().zip([0.0, 0.5, 2.0, 3.0, 4.0]) {
        close(a.position_at(t), v2(k[0], k[1]), 1e-12);
    }
    let closed = anim(&format!(r#"{{"path":{LOOP},"duration":5}}"#)).unwrap();
    for (i, k) in keys.iter().enumerate() {
        close(closed.position_at(i as f64), v2(k[0], k[1]), 1e-12);
    }
}

#[test]
fn constant_speed_is_constant() {
    for path in [PATH, LOOP] {
        let a = anim(&format!(
            r#"{{"path":{path},"duration":3,"speed":"constant"}}"#
        ))
        .unwrap();
        let len = a.path().length();
        let want = len / 3.0;
        for k in 0..=300 {
            let t = 3.0 * k as f64 / 300.0 * 0.999;
            assert!(
                (a.speed_at(t) - want).abs() <= 1e-8 * want,
                "speed {} vs {want}",
                a.speed_at(t)
            );
        }
        // Equal time steps give equal arc lengths.
        let n = 60;
        for k in 0..n {
            let (t0, t1) = (3.0 * k as f64 / n as f64, 3.0 * (k + 1) as f64 / n as f64);
            let ds = a.distance_at(t1.min(3.0 - 1e-12)) - a.distance_at(t0);
            assert!((ds - len / n as f64).abs() <= 1e-8 * len, "{ds}");
        }
    }
}

#[test]
fn ease_in_out_shapes_distance_over_time() {
    let a = anim(&format!(
        r#"{{"path":{PATH},"duration":2,"speed":"constant","ease":"smoothstep"}}"#
    ))
    .unwrap();
    let len = a.path().length();
    for k in 0..=20 {
        let tau: f64 = k as f64 / 20.0;
        let want = (3.0 * tau * tau - 2.0 * tau.powi(3)) * len;
        assert!((a.distance_at(2.0 * tau) - want).abs() <= 1e-9 * len);
    }
    assert!(a.speed_at(0.0) < 1e-9 && a.speed_at(2.0) < 1e-9);
}

#[test]
fn repeat_and_pingpong_are_continuous_at_the_wrap() {
    let r = anim(&format!(
        r#"{{"path":{LOOP},"duration":2,"loop":"repeat"}}"#
    ))
    .unwrap();
    let size = r.path().size();
    let h = 1e-6;
    for k in 1..4 {
        let t = 2.0 * k as f64;
        let step = 2.0 * h * r.speed_at(t);
        close(
            r.position_at(t - h),
            r.position_at(t + h),
            1.001 * step + 1e-9 * size,
        );
        assert!(
            (r.speed_at(t - h) - r.speed_at(t + h)).abs() <= 1e-4 * r.speed_at(t + h),
            "velocity jumps at {t}"
        );
        let v_before = (r.position_at(t) - r.position_at(t - h)) / h;
        let v_after = (r.position_at(t + h) - r.position_at(t)) / h;
        assert!((v_before - v_after).length() <= 1e-3 * v_after.length());
    }
    let p = anim(&format!(
        r#"{{"path":{PATH},"duration":2,"loop":"pingpong"}}"#
    ))
    .unwrap();
    close(p.position_at(2.0 - h), p.position_at(2.0 + h), 1e-3);
    close(p.position_at(3.0), p.position_at(1.0), 1e-12);
    close(p.position_at(4.0), p.position_at(0.0), 1e-12);
    let once = anim(&format!(r#"{{"path":{PATH},"duration":2}}"#)).unwrap();
    close(once.position_at(5.0), v2(180.0, 260.0), 0.0);
    close(once.position_at(-1.0), v2(0.0, 0.0), 0.0);
    assert_eq!(once.speed_at(5.0), 0.0);
}

#[test]
fn repeat_has_no_drift_at_large_times() {
    let r = anim(&format!(
        r#"{{"path":{LOOP},"duration":2.5,"loop":"repeat","ease":"sine"}}"#
    ))
    .unwrap();
    let size = r.path().size();
    for t in [0.3, 1.1, 2.2] {
        let k = 4_000_000.0;
        close(r.position_at(t), r.position_at(t + k * 2.5), 1e-9 * size);
    }
}

#[test]
fn overshoot_holds_open_paths_and_carries_closed_ones_around() {
    let open = anim(&format!(
        r#"{{"path":{PATH},"duration":1,"ease":"back-in"}}"#
    ))
    .unwrap();
    close(open.position_at(0.2), v2(0.0, 0.0), 0.0);
    let closed = anim(&format!(
        r#"{{"path":{LOOP},"duration":1,"ease":"back-in","speed":"constant"}}"#
    ))
    .unwrap();
    let e = Ease::try_from_name("back-in").unwrap().eval(0.2);
    assert!(e < 0.0);
    let len = closed.path().length();
    close(
        closed.position_at(0.2),
        closed.path().point_at_distance(len + e * len),
        1e-9 * len,
    );
}

#[test]
fn path_orientation_follows_the_tangent_in_2d() {
    let a = anim(&format!(
        r#"{{"path":{PATH},"duration":2,"orient":"path","rotations":[0,0,0,0,1]}}"#
    ))
    .unwrap();
    let mut s = Vec::new();
    a.state_into(0.0, &mut s);
    let d = a.path().deriv(0.0);
    assert!((s[2] - d.y.atan2(d.x)).abs() < 1e-12);
    s.clear();
    a.state_into(2.0, &mut s);
    let d = a.path().deriv(1.0);
    assert!(
        (s[2] - (d.y.atan2(d.x) + 1.0)).abs() < 1e-12,
        "key rotation on top"
    );
}

#[test]
fn angle_keys_take_the_shorter_arc_and_loop_with_their_winding() {
    let a = anim(&format!(
        r#"{{"path":{LOOP},"duration":5,"loop":"repeat","rotations":[0,1.5,3.0,4.5,6.0]}}"#
    ))
    .unwrap();
    let angle = |t: f64| {
        let mut s = Vec::new();
        a.state_into(t, &mut s);
        s[2]
    };
    assert!((angle(1.0) - 1.5).abs() < 1e-12);
    // 4.5 → 6.0 is +1.5; 6.0 back to 0 is +0.283 (mod 2π): the loop winds once.
    let h = 1e-6;
    let jump = inbetween::wrap_angle(angle(5.0 + h) - angle(5.0 - h));
    assert!(jump.abs() < 1e-4, "no jump at the seam");
}

#[test]
fn quaternion_paths_stay_unit_and_never_flip() {
    let q = |axis: [f64; 3], a: f64| {
        let r = DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), a);
        format!("[{},{},{},{}]", r.x, r.y, r.z, r.w)
    };
    // The third key is given in the far hemisphere (−q): it must not flip the object.
    let keys = [
        q([0.0, 0.0, 1.0], 0.0),
        q([0.0, 1.0, 1.0], 1.2),
        {
            let r = -DQuat::from_axis_angle(DVec3::X, 2.0);
            format!("[{},{},{},{}]", r.x, r.y, r.z, r.w)
        },
        q([1.0, 1.0, 0.0], 2.8),
    ];
    for kind in ["linear", "catmull-rom"] {
        let spec = format!(
            r#"{{"path":{{"kind":"{kind}","points":[[0,0,0],[1,2,0],[3,1,1],[4,3,2]]}},"duration":3,"orient":"path","rotations":[{}]}}"#,
            keys.join(",")
        );
        let a = anim(&spec).unwrap();
        let mut prev: Option<DQuat> = None;
        for k in 0..=3000 {
            let mut s = Vec::new();
            a.state_into(3.0 * k as f64 / 3000.0, &mut s);
            let cur = DQuat::from_xyzw(s[3], s[4], s[5], s[6]);
            assert!((cur.length() - 1.0).abs() < 1e-12);
            if let Some(p) = prev {
                assert!(
                    p.dot(cur) > 0.99,
                    "{kind}: a flip at frame {k}: {}",
                    p.dot(cur)
                );
            }
            prev = Some(cur);
        }
    }
}

#[test]
fn channels_follow_the_path_timing() {
    let a = anim(&format!(r#"{{"path":{PATH},"duration":4,"channels":{{"scale":[1,2,3,4,5],"colour":[[1,0,0],[0,1,0],[0,0,1],[1,1,0],[0,1,1]]}}}}"#)).unwrap();
    let c = a.channels_at(1.0);
    let colour = c.iter().find(|c| c.0 == "colour").unwrap();
    let scale = c.iter().find(|c| c.0 == "scale").unwrap();
    assert!(scale.1 && scale.2 == vec![2.0]);
    assert!(!colour.1 && colour.2 == vec![0.0, 1.0, 0.0]);
    let mid = a.channels_at(0.5);
    let scale = mid.iter().find(|c| c.0 == "scale").unwrap();
    assert!(scale.2[0] > 1.0 && scale.2[0] < 2.0);
}

#[test]
fn inbetweens_are_the_frame_times_of_one_cycle() {
    let a = anim(&format!(r#"{{"path":{PATH},"duration":2}}"#)).unwrap();
    let t = a.frame_times(12.0).unwrap();
    assert_eq!(t.len(), 24);
    assert_eq!(t[1], 1.0 / 12.0);
    assert_eq!(a.frame_times(0.0).unwrap_err().field, "fps");
    assert_eq!(a.frame_times(1e9).unwrap_err().field, "fps");
}

#[test]
fn css_keyframes_follow_the_animation_within_half_a_percent() {
    let a = anim(&format!(
        r#"{{"path":{LOOP},"duration":4,"loop":"repeat","ease":"sine","orient":"path"}}"#
    ))
    .unwrap();
    let css = a.to_css_keyframes("orbit").unwrap();
    assert!(css.starts_with("/* animation: orbit 4s linear infinite; */\n@keyframes orbit {"));
    // Read the keyframes back and play them as a browser would: linear between them.
    let frames: Vec<(f64, f64, f64)> = css
        .lines()
        .filter_map(|l| {
            let (pct, rest) = l.trim().split_once("% { transform: translate(")?;
            let (x, rest) = rest.split_once("px, ")?;
            let (y, _) = rest.split_once("px)")?;
            Some((
                pct.parse::<f64>().ok()? / 100.0 * 4.0,
                x.parse().ok()?,
                y.parse().ok()?,
            ))
        })
        .collect();
    assert!(frames.len() > 10);
    let size = a.path().size();
    for k in 0..=4000 {
        let t = 4.0 * k as f64 / 4000.0 * (1.0 - 1e-9);
        let i = frames
            .partition_point(|f| f.0 <= t)
            .clamp(1, frames.len() - 1);
        let (f0, f1) = (frames[i - 1], frames[i]);
        let s = (t - f0.0) / (f1.0 - f0.0);
        let css_p = v2(f0.1 + s * (f1.1 - f0.1), f0.2 + s * (f1.2 - f0.2));
        let d = css_p.distance(a.position_at(t));
        assert!(d <= 0.005 * size, "{d} at {t}");
    }
    assert_eq!(a.to_css_keyframes("9lives").unwrap_err().field, "name");
    assert_eq!(a.to_css_keyframes("a b").unwrap_err().field, "name");
}

/// Exports sample until straight moves stay within a tolerance relative to the path's size;
/// a path of size 0 (or below what f64 resolves at its coordinates) still has a floor, so a
/// few keyframes are enough rather than 2¹⁸.
#[test]
fn exports_of_a_degenerate_path_stay_small() {
    let paths = [
        r#"{"kind":"linear","points":[[123.456,0],[123.456,0]]}"#,
        r#"{"kind":"catmull-rom","points":[[1e90,-1e90],[1e90,-1e90],[1e90,-1e90]]}"#,
        r#"{"kind":"natural","points":[[1e6,0,5],[1e6,1e-12,5],[1e6,0,5]]}"#,
        r#"{"kind":"linear","points":[[0,0],[1e-300,0]]}"#,
    ];
    for path in paths {
        for ease in ["linear", "bounce-in", "elastic-out"] {
            for speed in ["keyed", "constant"] {
                let a = anim(&format!(
                    r#"{{"path":{path},"duration":1,"ease":"{ease}","speed":"{speed}"}}"#
                ))
                .unwrap();
                let css = a.to_css_keyframes("k").unwrap();
                let frames = css.lines().filter(|l| l.contains("% {")).count();
                assert!(frames <= 3, "{path} {ease} {speed}: {frames} CSS keyframes");
                if !path.contains("1e90") {
                    let gltf = a.to_gltf().unwrap();
                    assert!(
                        gltf.len() < 2000,
                        "{path} {ease} {speed}: {} bytes",
                        gltf.len()
                    );
                }
            }
        }
    }
}

/// A track whose values differ by less than f64 resolves (1 and 1 + 1e-14, or by a
/// subnormal) is resampled against a tolerance floored at its values' resolution, not
/// 0.5 % of its tiny extent: the 64 pieces a resampled window always has, not 2¹⁸.
#[test]
fn exports_of_a_nearly_constant_track_stay_small() {
    for (a, b) in [
        ("1", "1.00000000000001"),
        ("-1e90", "-1.0000000000000001e90"),
        ("0", "1e-310"),
    ] {
        let keys = format!(
            r#"{{"keys":[{{"time":-0.5,"value":{a},"interpolation":"elastic-out"}},{{"time":0.5,"value":{b}}}],"after":"cycle"}}"#
        );
        let spec = format!(
            r#"{{"path":{{"kind":"linear","points":[[0,0,0],[10,0,0]]}},"duration":1,"channels":{{"opacity":{keys},"scale":{keys}}}}}"#
        );
        let anim = anim(&spec).unwrap();
        let css = anim.to_css_keyframes("k").unwrap();
        let frames = css.lines().filter(|l| l.contains("% {")).count();
        // The path's 2 keyframes, and 65 for each channel (either is resampled).
        assert!(frames <= 2 + 2 * 65, "{a} → {b}: {frames} CSS keyframes");
        match anim.to_gltf() {
            Ok(gltf) => assert!(gltf.len() < 4000, "{a} → {b}: {} bytes of glTF", gltf.len()),
            // A scale of 1e90 is beyond glTF's float32.
            Err(e) => assert!(a.contains("e90") && e.field == "channels.scale", "{e}"),
        }
    }
}

/// glTF stores float32: coordinates beyond its range (±3.4e38, while paths accept ±1e100)
/// are an error naming the path, not ±Infinity in the buffer.
#[test]
fn gltf_refuses_what_float32_cannot_hold() {
    let ok =
        anim(r#"{"path":{"kind":"linear","points":[[0,0],[3e38,-3e38]]},"duration":1}"#).unwrap();
    assert!(ok.to_gltf().is_ok());
    for (path, ease) in [
        (r#"{"kind":"linear","points":[[0,0],[1e39,0]]}"#, "linear"),
        (
            r#"{"kind":"catmull-rom","points":[[0,0],[1,1],[0,-1e100]]}"#,
            "sine",
        ),
    ] {
        let a = anim(&format!(
            r#"{{"path":{path},"duration":1,"ease":"{ease}"}}"#
        ))
        .unwrap();
        let e = a.to_gltf().unwrap_err();
        assert_eq!(
            e.to_string(),
            "path: coordinates beyond ±3.4e38 cannot be written as glTF float32"
        );
    }
    // Within range, but moving faster than float32 holds in a CUBICSPLINE tangent.
    let fast =
        anim(r#"{"path":{"kind":"linear","points":[[0,0],[3e38,0],[0,0]]},"duration":1e-6}"#)
            .unwrap();
    let e = fast.to_gltf().unwrap_err();
    assert_eq!(e.field, "path");
    assert!(e.rule.contains("per second"), "{e}");
    // A scale track beyond float32, in its values or its slopes (found in review 25: written
    // as Infinity into the buffer).
    let line = r#"{"kind":"linear","points":[[0,0],[100,0]]}"#;
    for scale in [
        r#"{"interpolation":"linear","keys":[{"time":0,"value":1},{"time":1,"value":1e39}]}"#,
        r#"{"handles":"auto","keys":[{"time":0,"value":0},{"time":1e-9,"value":1e30},{"time":1,"value":2e30}]}"#,
    ] {
        let a = anim(&format!(
            r#"{{"path":{line},"duration":1,"channels":{{"scale":{scale}}}}}"#
        ))
        .unwrap();
        let e = a.to_gltf().unwrap_err();
        assert_eq!(e.field, "channels.scale", "{e}");
        assert!(e.rule.contains("beyond ±3.4e38"), "{e}");
    }
}

/// glTF's sampler input times are float32 and must increase strictly: times a spec tells
/// apart that float32 does not are an error naming them (review 25: written as equal).
#[test]
fn gltf_refuses_times_float32_cannot_tell_apart() {
    let path = r#"{"kind":"catmull-rom","points":[[0,0],[100,60],[200,0],[300,60]]}"#;
    for (spec, field) in [
        (
            format!(r#"{{"path":{path},"duration":1,"keyTimes":[0,0.5,0.500000002,1]}}"#),
            "keyTimes",
        ),
        (
            format!(r#"{{"path":{path},"duration":1e9,"keyTimes":[0,999999998,999999999,1e9]}}"#),
            "keyTimes",
        ),
        (
            format!(
                r#"{{"path":{path},"duration":2,"channels":{{"scale":{{"interpolation":"linear","keys":[{{"time":1,"value":1}},{{"time":1.000000001,"value":2}},{{"time":2,"value":1}}]}}}}}}"#
            ),
            "channels.scale",
        ),
    ] {
        let e = anim(&spec).unwrap().to_gltf().unwrap_err();
        assert_eq!(e.field, field, "{spec}: {e}");
        assert!(e.rule.contains("one time in glTF's float32"), "{e}");
    }
    // Far enough apart for float32, the same animations export.
    let ok = format!(r#"{{"path":{path},"duration":1,"keyTimes":[0,0.5,0.5001,1]}}"#);
    assert!(anim(&ok).unwrap().to_gltf().is_ok());
}

/// At each joint time the object has reached its joint (`u = j/m`, or past it), and a
/// moment earlier (the solver's tolerance, 2⁻⁴⁴ of the cycle) it had not: the first
/// arrival, for keyed and constant speed, open and closed paths, and eases that are
/// monotone, that overshoot (back) and that jump (steps).
#[test]
fn joint_times_are_when_the_object_first_reaches_each_joint() {
    let eases = [
        r#""linear""#,
        r#""sine""#,
        r#"{"cubicBezier":[0.25,0.1,0.25,1]}"#,
        r#"{"cubicBezier":[0.68,-0.55,0.27,1.55]}"#,
        // Down to −0.69 first: round a loop backwards, through its last joints.
        r#"{"cubicBezier":[0.3,-2,0.7,1]}"#,
        r#""back-in""#,
        r#""back-out""#,
        r#""elastic-in-out""#,
        r#"{"steps":3}"#,
    ];
    let key_times = r#","keyTimes":[0,0.2,1.5,2,3.6,4]"#;
    for path in [PATH, LOOP] {
        for (speed, kt) in [("keyed", ""), ("keyed", key_times), ("constant", "")] {
            for ease in eases {
                if kt == key_times && path == PATH {
                    continue; // five points: five key times for an open path
                }
                let json = format!(
                    r#"{{"path":{path},"duration":4,"speed":"{speed}","ease":{ease}{kt}}}"#
                );
                let a = anim(&json).unwrap();
                let times = a.joint_times();
                let m = a.path().segment_count();
                assert_eq!(times.len(), m + 1);
                assert_eq!(times[0], 0.0);
                let len = a.path().length();
                // Arc length to joint j (u = 1 wraps to 0 on a closed path: the length).
                let to = |j: usize| {
                    if j == m {
                        len
                    } else {
                        a.path().distance_at(j as f64 / m as f64)
                    }
                };
                let shortest = (0..m)
                    .map(|i| to(i + 1) - to(i))
                    .fold(f64::INFINITY, f64::min);
                // u from the arc-length table is exact to 1e-12 of the length (arclen.rs).
                let eta = if speed == "constant" {
                    1e-12 * len / shortest / m as f64
                } else {
                    4.0 * f64::EPSILON
                };
                let closed = a.path().is_closed();
                // Progress along the path in units of u, unwrapped over a closed path's seam
                // (below 0 backwards, above 1 after a whole lap), step by step.
                let step = |p: f64, from: f64, to: f64| {
                    let (u0, u1) = (a.place(from).u, a.place(to).u);
                    let mut d = u1 - u0;
                    if closed && d > 0.5 {
                        d -= 1.0;
                    } else if closed && d < -0.5 {
                        d += 1.0;
                    }
                    p + d
                };
                for (j, &t) in times.iter().enumerate().skip(1) {
                    assert!((0.0..=4.0).contains(&t), "{json}: joint {j} at {t}");
                    let goal = j as f64 / m as f64;
                    let back = closed && j < m;
                    let past = |p: f64| p > goal + eta || (back && p < goal - 1.0 - eta);
                    // Not past the joint at any earlier time sampled, nor a tolerance earlier.
                    let n = 1000;
                    let grid = |k: usize| t * k as f64 / n as f64;
                    let mut p = 0.0;
                    for k in 1..n {
                        p = step(p, grid(k - 1), grid(k));
                        assert!(
                            !past(p),
                            "{json}: joint {j} passed at {} before {t}",
                            grid(k)
                        );
                    }
                    let before = (t - 4.0 * 2f64.powi(-44)).max(grid(n - 1));
                    let p_before = step(p, grid(n - 1), before);
                    assert!(
                        t == 0.0 || !past(p_before),
                        "{json}: joint {j} passed before {t}"
                    );
                    let p = step(p_before, before, t);
                    assert!(
                        p >= goal - eta || (back && p <= goal - 1.0 + eta),
                        "{json}: joint {j} at {t}: progress {p}"
                    );
                }
            }
        }
    }
}

#[test]
fn path_orientation_at_a_clamped_b_splines_ends_follows_the_motion() {
    // The speed vanishes at both ends (G repeats the end point): the object still points
    // the way it goes, as just after the start and just before the end.
    let a = anim(r#"{"path":{"kind":"bspline","points":[[170,300],[330,120],[560,170],[800,110]]},"duration":6,"orient":"path"}"#).unwrap();
    let angle = |t: f64| {
        let mut s = Vec::new();
        a.state_into(t, &mut s);
        s[2]
    };
    assert!(
        (angle(0.0) - angle(1e-6)).abs() < 1e-4,
        "{} vs {}",
        angle(0.0),
        angle(1e-6)
    );
    assert!(
        (angle(6.0) - angle(6.0 - 1e-6)).abs() < 1e-4,
        "{} vs {}",
        angle(6.0),
        angle(6.0 - 1e-6)
    );
}

/// A repeated key at constant speed: the segment of no length takes no time, so the motion's
/// continuity there is that of the segments around it, every number finite (review 25:
/// the acceleration was ∞ or NaN, and a NaN was classed C1).
#[test]
fn motion_continuity_is_finite_at_repeated_keys() {
    let cases = [
        (
            r#"{"kind":"linear","points":[[0,0],[100,0],[100,0],[100,100]]}"#,
            "C0",
        ),
        (
            r#"{"kind":"catmull-rom","alpha":0.5,"points":[[0,0],[0,0],[0,0],[1,1],[1,1]]}"#,
            "",
        ),
        (
            r#"{"kind":"catmull-rom","tension":1,"points":[[0,0],[100,50],[200,0],[300,80]]}"#,
            "",
        ),
    ];
    for (path, corner) in cases {
        for speed in ["keyed", "constant"] {
            let a = anim(&format!(
                r#"{{"path":{path},"duration":2,"speed":"{speed}"}}"#
            ))
            .unwrap();
            for j in a.motion_continuity() {
                for x in [j.position, j.velocity, j.acceleration] {
                    assert!(x.is_finite(), "{path} {speed}: {j:?}");
                }
                if !corner.is_empty() && speed == "constant" && j.joint == Some(1) {
                    assert_eq!(j.class.name(), corner, "{path}: {j:?}");
                }
            }
        }
    }
}
