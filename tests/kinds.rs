//! Every kind against independent values. These bodies run natively and, compiled to
//! wasm32, under wasm-bindgen-test in headless Chromium and in Node.

mod common;

use common::*;
use glam::DVec3;
use inbetween::Data;
use inbetween::{Continuity, Curve, CurveSpec, Kind};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const ALL_KINDS: [Kind; 6] = Kind::ALL;

fn spec(kind: Kind, n: usize, closed: bool) -> CurveSpec {
    let mut s = CurveSpec::from_2d(kind, &KEYS[..n]);
    s.closed = closed;
    if kind == Kind::Hermite {
        s.tangents = Some([1.0, 0.0].repeat(n));
    }
    s
}

#[test]
fn degenerate_point_counts_are_rejected_with_the_field() {
    for kind in ALL_KINDS {
        let e = Curve::new(&spec(kind, 0, false)).unwrap_err();
        assert_eq!(e.field, "points", "{kind:?}");
        let e = Curve::new(&spec(kind, 1, false)).unwrap_err();
        assert_eq!(e.field, "points", "{kind:?}");
        assert!(e.rule.contains("got 1"), "{e}");
        let e = Curve::new(&spec(kind, 2, true)).unwrap_err();
        assert!(e.rule.contains("closed"), "{e}");
    }
}

#[test]
fn fewest_points_per_kind() {
    let two = [
        Kind::Linear,
        Kind::Hermite,
        Kind::CatmullRom,
        Kind::Natural,
        Kind::BSpline,
    ];
    for kind in two {
        assert!(Curve::new(&spec(kind, 2, false)).is_ok(), "{kind:?}");
    }
    assert!(Curve::new(&spec(Kind::Bezier, 3, false)).is_err());
    assert_eq!(
        Curve::new(&spec(Kind::Bezier, 4, false))
            .unwrap()
            .segment_count(),
        1
    );
    assert!(Curve::new(&spec(Kind::Bezier, 5, false)).is_err());
    let mut plain = spec(Kind::BSpline, 3, false);
    plain.clamped = Some(false);
    assert!(Curve::new(&plain).is_err());
    for kind in ALL_KINDS {
        assert!(
            Curve::new(&spec(kind, 3, true)).is_ok(),
            "{kind:?} closed with 3"
        );
    }
}

#[test]
fn bad_points_name_the_coordinate() {
    let mut s = CurveSpec::from_2d(Kind::Linear, &[[0.0, 0.0], [1.0, f64::NAN]]);
    assert_eq!(Curve::new(&s).unwrap_err().field, "points[1][1]");
    // Mixed dimensions are caught where specs are read.
    let json = r#"{"kind": "linear", "points": [[0, 0], [1, 2, 3]]}"#;
    let e = CurveSpec::from_data(Data::from_json(json).unwrap()).unwrap_err();
    assert_eq!(e.field, "points[1]");
    assert!(e.rule.contains("2 coordinates"), "{e}");
    s = CurveSpec::new(Kind::Linear, 1, vec![0.0, 1.0]);
    assert!(Curve::new(&s).unwrap_err().rule.contains("2 or 3"));
    s = CurveSpec::new(Kind::Linear, 2, vec![0.0, 0.0, 1.0]);
    assert_eq!(
        Curve::new(&s).unwrap_err().to_string(),
        "points: must hold 2 numbers per point, got 3"
    );
    s = CurveSpec::from_2d(Kind::Linear, &[[0.0, 0.0], [1e300, 0.0]]);
    assert_eq!(Curve::new(&s).unwrap_err().field, "points[1][0]");
    let mut h = spec(Kind::Hermite, 3, false);
    h.tangents = Some(vec![0.0; 4]);
    assert_eq!(Curve::new(&h).unwrap_err().field, "tangents");
    h.tangents = None;
    assert_eq!(Curve::new(&h).unwrap_err().field, "tangents");
    let mut c = spec(Kind::CatmullRom, 3, false);
    c.alpha = Some(2.0);
    assert_eq!(Curve::new(&c).unwrap_err().field, "alpha");
    c.alpha = None;
    c.tension = Some(f64::INFINITY);
    assert_eq!(Curve::new(&c).unwrap_err().field, "tension");
}

#[test]
fn u_maps_to_segments_and_clamps_or_wraps() {
    let open = curve(Kind::Linear, &KEYS[..3], false);
    assert_eq!(open.locate(0.25), (0, 0.5));
    assert_eq!(open.locate(0.5), (1, 0.0));
    assert_eq!(open.locate(1.0), (1, 1.0));
    close(open.point_at(-3.0), v2(0.0, 0.0), 0.0);
    close(open.point_at(7.0), v2(5.0, 3.5), 0.0);
    let closed = curve(Kind::Linear, &KEYS[..3], true);
    assert_eq!(closed.segment_count(), 3);
    close(closed.point_at(1.25), closed.point_at(0.25), 1e-15);
    close(closed.point_at(-0.25), closed.point_at(0.75), 1e-15);
    close(closed.point_at(1.0), v2(0.0, 0.0), 0.0);
}

#[test]
fn linear_is_the_lerp_between_keys() {
    let c = curve(Kind::Linear, &KEYS, false);
    let m = 5.0;
    for (i, w) in KEYS.windows(2).enumerate() {
        for k in 0..=4 {
            let t = k as f64 / 4.0;
            let want = v2(
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            );
            close(c.point_at((i as f64 + t) / m), want, 1e-14);
        }
    }
}

#[test]
fn hermite_meets_positions_and_tangents() {
    let mut s = CurveSpec::from_2d(Kind::Hermite, &[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]);
    s.tangents = Some(pts(&[[3.0, 3.0], [0.0, 2.0], [-1.0, 0.0]]));
    let c = Curve::new(&s).unwrap();
    close(c.point_at(0.0), v2(0.0, 0.0), 0.0);
    close(c.point_at(0.5), v2(4.0, 0.0), 0.0);
    close(c.deriv(0.0), v2(3.0, 3.0), 1e-14);
    close(c.deriv(0.5), v2(0.0, 2.0), 1e-14);
    close(c.deriv(1.0), v2(-1.0, 0.0), 1e-14);
    // Closed form of the first segment at t = ½: h00 = h01 = ½, h10 = ⅛, h11 = −⅛.
    let want =
        0.5 * v2(0.0, 0.0) + 0.5 * v2(4.0, 0.0) + 0.125 * v2(3.0, 3.0) - 0.125 * v2(0.0, 2.0);
    close(c.point_at(0.25), want, 1e-14);
}

#[test]
fn bezier_is_bernstein() {
    let p = [
        [0.0, 0.0],
        [1.0, 3.0],
        [4.0, 3.0],
        [5.0, 0.0],
        [6.0, -3.0],
        [9.0, -1.0],
        [10.0, 0.0],
    ];
    let c = curve(Kind::Bezier, &p, false);
    assert_eq!(c.segment_count(), 2);
    let t: f64 = 0.3;
    let u = 1.0 - t;
    let b = |a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]| {
        v2(
            u * u * u * a[0] + 3.0 * u * u * t * b[0] + 3.0 * u * t * t * c[0] + t * t * t * d[0],
            u * u * u * a[1] + 3.0 * u * u * t * b[1] + 3.0 * u * t * t * c[1] + t * t * t * d[1],
        )
    };
    close(c.point_at(0.15), b(p[0], p[1], p[2], p[3]), 1e-13);
    close(c.point_at(0.65), b(p[3], p[4], p[5], p[6]), 1e-13);
    let closed = curve(Kind::Bezier, &p[..6], true);
    assert_eq!(closed.segment_count(), 2);
    close(closed.point_at(1.0 - 1e-12), v2(0.0, 0.0), 1e-9);
}

#[test]
fn bspline_ends_and_segment_starts() {
    let c = curve(Kind::BSpline, &KEYS, false);
    assert_eq!(c.segment_count(), KEYS.len() + 1);
    close(c.point_at(0.0), v2(0.0, 0.0), 1e-15);
    close(c.point_at(1.0), v2(11.0, 2.0), 1e-15);
    let closed = curve(Kind::BSpline, &KEYS, true);
    assert_eq!(closed.segment_count(), KEYS.len());
    let n = KEYS.len();
    for i in 0..n {
        let b = |k: usize| v2(KEYS[k % n][0], KEYS[k % n][1]);
        let want = (b(i + n - 1) + 4.0 * b(i) + b(i + 1)) / 6.0;
        close(closed.point_at(i as f64 / n as f64), want, 1e-14);
    }
    let mut plain = CurveSpec::from_2d(Kind::BSpline, &KEYS);
    plain.clamped = Some(false);
    let plain = Curve::new(&plain).unwrap();
    assert_eq!(plain.segment_count(), KEYS.len() - 3);
    let want = (v2(0.0, 0.0) + 4.0 * v2(2.0, 3.0) + v2(5.0, 3.5)) / 6.0;
    close(plain.point_at(0.0), want, 1e-14);
}

#[test]
fn catmull_rom_tangents_and_ends() {
    let c = curve(Kind::CatmullRom, &KEYS, false);
    let m = (KEYS.len() - 1) as f64;
    for (i, k) in KEYS.iter().enumerate() {
        close(c.point_at(i as f64 / m), v2(k[0], k[1]), 1e-14);
    }
    close(c.deriv(0.0), v2(2.0, 3.0), 1e-14);
    close(c.deriv(1.0), v2(2.0, 3.0), 1e-14);
    // Interior tangent at key 2: (C3 − C1)/2.
    close(c.deriv(2.0 / m), v2(2.0, -1.25), 1e-14);
    // Tension 1 makes every tangent zero.
    let mut s = CurveSpec::from_2d(Kind::CatmullRom, &KEYS);
    s.tension = Some(1.0);
    let tight = Curve::new(&s).unwrap();
    close(
        tight.deriv(0.4) * 0.0 + tight.deriv(2.0 / m),
        DVec3::ZERO,
        1e-14,
    );
}

#[test]
fn catmull_rom_alpha_zero_agrees_with_the_non_uniform_formula() {
    // alpha → 0 of the Barry–Goldman form is the uniform spline.
    let mut a = CurveSpec::from_2d(Kind::CatmullRom, &KEYS);
    a.alpha = Some(1e-12);
    let near = Curve::new(&a).unwrap();
    let uniform = curve(Kind::CatmullRom, &KEYS, false);
    for k in 0..=50 {
        let u = k as f64 / 50.0;
        close(near.point_at(u), uniform.point_at(u), 1e-9);
    }
}

#[test]
fn repeated_points_give_no_nan() {
    let p = [[0.0, 0.0], [0.0, 0.0], [3.0, 1.0], [3.0, 1.0], [5.0, 0.0]];
    for alpha in [0.0, 0.5, 1.0] {
        for closed in [false, true] {
            let mut s = CurveSpec::from_2d(Kind::CatmullRom, &p);
            s.alpha = Some(alpha);
            s.closed = closed;
            let c = Curve::new(&s).unwrap();
            for k in 0..=100 {
                assert!(c.point_at(k as f64 / 100.0).is_finite(), "alpha {alpha}");
                assert!(c.deriv2(k as f64 / 100.0).is_finite());
            }
        }
    }
    for kind in ALL_KINDS {
        let mut s = CurveSpec::from_2d(kind, &[[1.0, 1.0]; 4]);
        s.tangents = Some(vec![0.0; 8]);
        let c = Curve::new(&s).unwrap();
        close(c.point_at(0.3), v2(1.0, 1.0), 1e-14);
    }
}

#[test]
fn natural_spline_solves_its_system() {
    let c = curve(Kind::Natural, &KEYS, false);
    let m = (KEYS.len() - 1) as f64;
    for (i, k) in KEYS.iter().enumerate() {
        close(c.point_at(i as f64 / m), v2(k[0], k[1]), 1e-14);
    }
    let size = c.size();
    close(c.deriv2(0.0), DVec3::ZERO, 1e-12 * size);
    close(c.deriv2(1.0), DVec3::ZERO, 1e-12 * size);
    for j in c.continuity() {
        assert_eq!(j.class, Continuity::C2, "{j:?}");
    }
    // Keys evenly spaced on a line: the spline is that line, at constant speed.
    let line: Vec<[f64; 2]> = (0..7).map(|i| [2.0 * i as f64, 1.0 + i as f64]).collect();
    let l = curve(Kind::Natural, &line, false);
    for k in 0..=30 {
        let u = k as f64 / 30.0;
        close(l.point_at(u), v2(12.0 * u, 1.0 + 6.0 * u), 1e-12);
    }
}

#[test]
fn periodic_natural_spline_is_symmetric_on_a_regular_polygon() {
    let n = 8;
    let poly: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    let c = curve(Kind::Natural, &poly, true);
    // By symmetry D[i] ⟂ C[i] and D[i−1] + D[i+1] = 2 cos θ D[i], so the row
    // D[i−1] + 4 D[i] + D[i+1] = 3 (C[i+1] − C[i−1]) gives |D| = 6 sin θ / (4 + 2 cos θ).
    let theta = std::f64::consts::TAU / n as f64;
    let want = 6.0 * theta.sin() / (4.0 + 2.0 * theta.cos());
    for (i, key) in poly.iter().enumerate() {
        let d = c.deriv(i as f64 / n as f64);
        assert!((d.length() - want).abs() < 1e-14, "{}", d.length());
        assert!(d.dot(v2(key[0], key[1])).abs() < 1e-14);
    }
    for j in c.continuity() {
        assert_eq!(j.class, Continuity::C2, "{j:?}");
    }
}

#[test]
fn continuity_classes_per_kind() {
    let expect = [
        (Kind::BSpline, Continuity::C2),
        (Kind::Natural, Continuity::C2),
        (Kind::CatmullRom, Continuity::C1),
        (Kind::Hermite, Continuity::C1),
        (Kind::Linear, Continuity::C0),
    ];
    for (kind, class) in expect {
        for closed in [false, true] {
            let c = curve(kind, &KEYS, closed);
            let joints = c.continuity();
            assert_eq!(joints.len(), c.segment_count() - usize::from(!closed));
            for j in joints {
                if kind == Kind::Hermite && closed && j.joint == 0 {
                    continue; // the test tangents are all alike, the seam as well
                }
                assert!(
                    j.class >= class && (j.class == class || kind == Kind::Hermite),
                    "{kind:?} {j:?}"
                );
            }
        }
    }
    for alpha in [0.5, 1.0] {
        let mut s = CurveSpec::from_2d(Kind::CatmullRom, &KEYS);
        s.alpha = Some(alpha);
        for j in Curve::new(&s).unwrap().continuity() {
            assert_eq!(j.class, Continuity::G1, "alpha {alpha} {j:?}");
        }
    }
    let broken = curve(
        Kind::Bezier,
        &[
            [0.0, 0.0],
            [1.0, 1.0],
            [2.0, 1.0],
            [3.0, 0.0],
            [3.0, -1.0],
            [5.0, 0.0],
            [6.0, 0.0],
        ],
        false,
    );
    assert_eq!(broken.continuity()[0].class, Continuity::C0);
}

#[test]
fn to_bezier_by_de_casteljau_equals_point_at() {
    for kind in ALL_KINDS {
        for closed in [false, true] {
            let n = if kind == Kind::Bezier {
                if closed {
                    6
                } else {
                    4
                }
            } else {
                KEYS.len()
            };
            let c = curve(kind, &KEYS[..n], closed);
            let v = c.to_bezier();
            let m = c.segment_count();
            assert_eq!(v.len(), 3 * m + 1);
            let mut flat = Vec::new();
            c.to_bezier_into(&mut flat);
            let want: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y]).collect();
            assert_eq!(flat, want);
            for i in 0..m {
                let bez =
                    inbetween::CubicBez::new(v[3 * i], v[3 * i + 1], v[3 * i + 2], v[3 * i + 3]);
                for k in 0..=10 {
                    let t = k as f64 / 10.0;
                    close(
                        bez.eval(t),
                        c.point_at((i as f64 + t) / m as f64),
                        1e-12 * c.size(),
                    );
                }
            }
            if closed {
                assert_eq!(v[3 * m], v[0], "{kind:?} closed chain returns to its start");
            }
        }
    }
}

#[test]
fn three_dimensional_points_keep_z() {
    let s = CurveSpec::from_3d(
        Kind::CatmullRom,
        &[[0.0, 0.0, 0.0], [1.0, 1.0, 2.0], [2.0, 0.0, 4.0]],
    );
    let c = Curve::new(&s).unwrap();
    assert_eq!(c.dim(), 3);
    close(c.point_at(0.5), DVec3::new(1.0, 1.0, 2.0), 0.0);
    let mut out = Vec::new();
    c.sample_into(3, &mut out);
    assert_eq!(out, vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 0.0, 4.0]);
}

#[test]
fn sample_is_point_at_on_the_grid() {
    for closed in [false, true] {
        let c = curve(Kind::CatmullRom, &KEYS, closed);
        for count in [2, 3, 7, 100, 101] {
            let mut out = Vec::new();
            c.sample_into(count, &mut out);
            assert_eq!(out.len(), 2 * count);
            for k in 0..count {
                let p = c.point_at(k as f64 / (count - 1) as f64);
                close(v2(out[2 * k], out[2 * k + 1]), p, 1e-13);
            }
        }
    }
}

#[test]
fn nearest_finds_the_closest_point() {
    let c = curve(
        Kind::Linear,
        &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]],
        false,
    );
    let (u, d) = c.nearest(v2(4.0, 3.0));
    assert!(
        (u - 0.2).abs() < 1e-12 && (d - 3.0).abs() < 1e-12,
        "{u} {d}"
    );
    let (u, d) = c.nearest(v2(13.0, 5.0));
    assert!(
        (u - 0.75).abs() < 1e-12 && (d - 3.0).abs() < 1e-12,
        "{u} {d}"
    );
    let (u, _) = c.nearest(v2(-5.0, -5.0));
    assert_eq!(u, 0.0);
    // A curve: the nearest point's offset is perpendicular to the tangent.
    let cr = curve(Kind::CatmullRom, &KEYS, false);
    for p in [v2(3.0, 1.0), v2(7.0, 4.0), v2(10.0, -3.0)] {
        let (u, d) = cr.nearest(p);
        let q = cr.point_at(u);
        assert!((q.distance(p) - d).abs() < 1e-12);
        let tan = cr.deriv(u).normalize();
        assert!((q - p).normalize().dot(tan).abs() < 1e-9, "{p}");
        for k in 0..=2000 {
            assert!(cr.point_at(k as f64 / 2000.0).distance(p) >= d - 1e-12);
        }
    }
}

#[test]
fn curvature_matches_the_parabolas_closed_form() {
    // Q(t) = (t, t²) as a Hermite segment: κ = 2 / (1 + 4t²)^{3/2}, turning counter-clockwise.
    let mut s = CurveSpec::from_2d(Kind::Hermite, &[[0.0, 0.0], [1.0, 1.0]]);
    s.tangents = Some(pts(&[[1.0, 0.0], [1.0, 2.0]]));
    let c = Curve::new(&s).unwrap();
    for j in 0..=10 {
        let t = j as f64 / 10.0;
        let exact = 2.0 / (1.0 + 4.0 * t * t).powf(1.5);
        assert!((c.curvature_at(t) - exact).abs() < 1e-14, "κ at {t}");
        let v = c.curvature_vector(t);
        assert!((v.length() - exact).abs() < 1e-14);
        // The normal points into the parabola: perpendicular to the tangent (1, 2t), upwards.
        assert!(v.dot(v2(1.0, 2.0 * t)).abs() < 1e-14 && v.y > 0.0);
    }
    let line = curve(Kind::Linear, &[[0.0, 0.0], [5.0, 5.0]], false);
    assert_eq!(line.curvature_at(0.3), 0.0);
    let cw = curve(
        Kind::CatmullRom,
        &[[0.0, 0.0], [5.0, 5.0], [10.0, 0.0]],
        false,
    );
    assert!(cw.curvature_at(0.5) < 0.0, "turning clockwise is negative");
}

/// The parabola `λ(t, t²)` has `κ = 2 / (λ (1 + 4t²)^{3/2})`: computed without overflow or
/// underflow at λ = 5e99 (tangents of 1e100, the largest accepted), 1e-100 and 1e-300, to the same
/// relative accuracy as at λ = 1 (scaling the derivatives by powers of two is exact).
#[test]
fn curvature_at_any_scale() {
    for lambda in [5e99, 1e-100, 1e-300, 1.0] {
        let mut s = CurveSpec::from_2d(Kind::Hermite, &[[0.0, 0.0], [lambda, lambda]]);
        s.tangents = Some(pts(&[[lambda, 0.0], [lambda, 2.0 * lambda]]));
        let c = Curve::new(&s).unwrap();
        for j in 0..=10 {
            let t = j as f64 / 10.0;
            let exact = 2.0 / (lambda * (1.0 + 4.0 * t * t).powf(1.5));
            let k = c.curvature_at(t);
            assert!(
                (k - exact).abs() <= 1e-14 * exact,
                "λ {lambda:e}: κ {k:e} vs {exact:e}"
            );
            let v = c.curvature_vector(t);
            let len = v.x.hypot(v.y);
            assert!(
                (len - exact).abs() <= 1e-14 * exact,
                "λ {lambda:e}: |κN| {len:e}"
            );
            assert!(v.y > 0.0);
        }
    }
}

#[test]
fn svg_path_reads_back_as_the_bezier_points() {
    for closed in [false, true] {
        let c = curve(Kind::CatmullRom, &KEYS, closed);
        let d = c.to_svg_path().unwrap();
        // A small parser: commands M, C and Z with numbers separated by spaces.
        let mut nums = Vec::new();
        let mut cmds = String::new();
        for tok in d.split(' ') {
            let (cmd, rest) = tok.split_at(if tok.starts_with(['M', 'C', 'Z']) {
                1
            } else {
                0
            });
            cmds += cmd;
            if !rest.is_empty() {
                nums.push(rest.parse::<f64>().unwrap());
            }
        }
        let v: Vec<f64> = c.to_bezier().iter().flat_map(|p| [p.x, p.y]).collect();
        assert_eq!(nums, v, "the numbers read back exactly");
        let m = c.segment_count();
        assert_eq!(
            cmds,
            format!("M{}{}", "C".repeat(m), if closed { "Z" } else { "" })
        );
    }
    let s = CurveSpec::from_3d(Kind::Linear, &[[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]);
    assert!(Curve::new(&s).unwrap().to_svg_path().is_none());
}
