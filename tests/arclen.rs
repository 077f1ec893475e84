//! Arc length against closed forms, loops and cusps included; native and wasm32.

mod common;

use common::*;
use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn hermite(p: [[f64; 2]; 2], d: [[f64; 2]; 2]) -> Curve {
    let mut s = CurveSpec::from_2d(Kind::Hermite, &p);
    s.tangents = Some(pts(&d));
    Curve::new(&s).unwrap()
}

/// `∫ₐᵇ |Q′|` by composite 8-point Gauss–Legendre on `n` equal pieces of every segment: an
/// independent reference, exact to rounding for smooth speeds when `n` is large.
fn reference_length(c: &Curve, n: usize) -> f64 {
    let x = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    let w = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let mut total = 0.0;
    for seg in c.segments() {
        for j in 0..n {
            let (a, b) = (j as f64 / n as f64, (j + 1) as f64 / n as f64);
            let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
            for k in 0..4 {
                total += h
                    * w[k]
                    * (seg.deriv(m - h * x[k]).length() + seg.deriv(m + h * x[k]).length());
            }
        }
    }
    total
}

#[test]
fn degenerate_curves_have_length_zero() {
    let c = curve(Kind::Linear, &[[3.0, 3.0], [3.0, 3.0]], false);
    assert_eq!(c.length(), 0.0);
    assert_eq!(c.u_at_distance(1.0), 0.0);
    close(c.point_at_distance(0.5), v2(3.0, 3.0), 0.0);
    let mut out = Vec::new();
    c.sample_evenly_into(3, &mut out);
    assert_eq!(out, vec![3.0; 6]);
}

#[test]
fn polyline_length_is_exact() {
    let c = curve(Kind::Linear, &[[0.0, 0.0], [3.0, 4.0], [3.0, 10.0]], false);
    assert!((c.length() - 11.0).abs() < 1e-14);
    assert!((c.distance_at(0.5) - 5.0).abs() < 1e-14);
    assert!((c.u_at_distance(8.0) - 0.75).abs() < 1e-14);
    close(c.point_at_distance(8.0), v2(3.0, 7.0), 1e-13);
    // Open: s clamps.
    close(c.point_at_distance(-5.0), v2(0.0, 0.0), 0.0);
    close(c.point_at_distance(50.0), v2(3.0, 10.0), 0.0);
    let closed = curve(Kind::Linear, &[[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]], true);
    assert!((closed.length() - 12.0).abs() < 1e-14);
    close(closed.point_at_distance(14.0), v2(2.0, 0.0), 1e-13);
    close(
        closed.point_at_distance(-1.0),
        closed.point_at_distance(11.0),
        1e-13,
    );
}

#[test]
fn parabola_matches_its_closed_form() {
    // Q(t) = (t, t²): L = √5/2 + asinh(2)/4.
    let c = hermite([[0.0, 0.0], [1.0, 1.0]], [[1.0, 0.0], [1.0, 2.0]]);
    let exact = 5f64.sqrt() / 2.0 + 2f64.asinh() / 4.0;
    assert!(
        (c.length() - exact).abs() <= 1e-10 * exact,
        "{}",
        c.length() - exact
    );
    // Partial: ∫₀ᵗ √(1 + 4τ²) dτ = t/2 √(1 + 4t²) + asinh(2t)/4.
    let partial = |t: f64| t / 2.0 * (1.0 + 4.0 * t * t).sqrt() + (2.0 * t).asinh() / 4.0;
    for k in 0..=10 {
        let t = k as f64 / 10.0;
        assert!((c.distance_at(t) - partial(t)).abs() <= 1e-12 * exact);
        assert!((c.u_at_distance(partial(t)) - t).abs() <= 1e-12);
    }
}

#[test]
fn semicubical_cusp_matches_its_closed_form() {
    // Q(t) = (x², x³) with x = 2t − 1: a cusp at t = ½; L = 2 (13^{3/2} − 8) / 27.
    let c = hermite([[1.0, -1.0], [1.0, 1.0]], [[-4.0, 6.0], [4.0, 6.0]]);
    close(c.point_at(0.5), DVec3::ZERO, 1e-15);
    let exact = 2.0 * (13f64.powf(1.5) - 8.0) / 27.0;
    assert!(
        (c.length() - exact).abs() <= 1e-10 * exact,
        "{:e}",
        (c.length() - exact) / exact
    );
    assert!((c.distance_at(0.5) - exact / 2.0).abs() <= 1e-10 * exact);
    // At the cusp s(t) − s(½) grows like (t − ½)², so u is only defined to √ε there; the
    // point is not: it is within 1e-9 of the cusp.
    close(c.point_at_distance(exact / 2.0), DVec3::ZERO, 1e-9);
}

#[test]
fn loops_and_near_cusps_match_a_fine_reference() {
    let loops = [
        curve(
            Kind::Bezier,
            &[[0.0, 0.0], [150.0, 100.0], [-50.0, 100.0], [100.0, 0.0]],
            false,
        ),
        curve(
            Kind::Bezier,
            &[[0.0, 0.0], [100.0, 100.0], [0.0, 100.0], [100.0, 0.001]],
            false,
        ),
        curve(
            Kind::Bezier,
            &[[0.0, 0.0], [100.0, 100.0], [1e-3, 100.0], [100.0, 0.0]],
            false,
        ),
        curve(Kind::CatmullRom, &KEYS, true),
        curve(Kind::Natural, &KEYS, true),
        curve(Kind::BSpline, &KEYS, false),
    ];
    for c in &loops {
        let reference = reference_length(c, 20_000);
        let err = (c.length() - reference).abs() / reference;
        assert!(err <= 1e-10, "relative error {err:e}");
    }
}

#[test]
fn distance_and_its_inverse_round_trip() {
    for closed in [false, true] {
        let c = curve(Kind::CatmullRom, &KEYS, closed);
        let len = c.length();
        for k in 0..=100 {
            let u = k as f64 / 100.0;
            let s = c.distance_at(u);
            let back = c.u_at_distance(s);
            assert!(
                (c.point_at(back) - c.point_at(u)).length() <= 1e-9 * len,
                "u {u}"
            );
        }
        assert!((c.distance_at(1.0 - 1e-15) - len).abs() < 1e-9 * len);
    }
}

/// A closed Catmull-Rom loop and a Bézier cubic with a loop in it.
fn loops() -> [Curve; 2] {
    [
        curve(Kind::CatmullRom, &KEYS, true),
        curve(
            Kind::Bezier,
            &[[0.0, 0.0], [100.0, 100.0], [0.0, 100.0], [100.0, 0.0]],
            false,
        ),
    ]
}

#[test]
fn sample_evenly_spaces_points_equally() {
    for c in loops() {
        let n = 257;
        let mut out = Vec::new();
        c.sample_evenly_into(n, &mut out);
        assert_eq!(out.len(), 2 * n);
        let len = c.length();
        let step = len / (n - 1) as f64;
        let mut prev_s = 0.0;
        for k in 1..n {
            let p = v2(out[2 * k], out[2 * k + 1]);
            let (u, _) = c.nearest(p);
            // The arc length up to each point, from the point's own parameter.
            let s = if k + 1 == n { len } else { c.distance_at(u) };
            assert!(
                ((s - prev_s) - step).abs() <= 1e-8 * len,
                "spacing {} vs {step}",
                s - prev_s
            );
            prev_s = s;
        }
    }
}

#[test]
fn distance_and_its_inverse_round_trip_everywhere() {
    // Through a cusp and a loop as well as smooth stretches.
    let cusp = curve(
        Kind::Bezier,
        &[[0.0, 0.0], [100.0, 50.0], [0.0, 50.0], [100.0, 0.0]],
        false,
    );
    for c in loops().into_iter().chain([cusp]) {
        let len = c.length();
        // A closed curve's length wraps to 0, so its end is its start.
        let last = if c.is_closed() { 999 } else { 1000 };
        for k in 0..=last {
            let s = len * k as f64 / 1000.0;
            let back = c.distance_at(c.u_at_distance(s));
            assert!((back - s).abs() <= 1e-12 * len, "{s}: {back}");
        }
    }
}
