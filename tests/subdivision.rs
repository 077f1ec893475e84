//! Subdivision for display: the flatness recursion and the tolerance method.
//! Native and wasm32 (wasm-bindgen-test), the same bodies.
#![allow(clippy::disallowed_methods)] // f64::clamp is fine outside the wasm build

mod common;

use common::*;
use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};
use inbetween::{MAX_FLATTEN_DEPTH as MAX_DEPTH, MAX_FLATTEN_POINTS};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn bezier(p: [[f64; 2]; 4]) -> Curve {
    Curve::new(&CurveSpec::from_2d(Kind::Bezier, &p)).unwrap()
}

/// Cubics a flattener gets wrong first: cusps, loops, all points equal, points that
/// double back along one line, tiny and huge, near-straight.
fn adversarial() -> Vec<Curve> {
    let sets = [
        [[0.0, 0.0], [100.0, 100.0], [0.0, 100.0], [100.0, 0.0]], // cusp
        [[0.0, 0.0], [150.0, 100.0], [-50.0, 100.0], [100.0, 0.0]], // loop
        [[50.0, 50.0], [50.0, 50.0], [50.0, 50.0], [50.0, 50.0]], // a point
        [[0.0, 0.0], [100.0, 0.0], [-50.0, 0.0], [50.0, 0.0]],    // collinear, doubles back
        [[0.0, 0.0], [100.0, 0.0], [100.0, 0.0], [0.0, 0.0]],     // there and back
        [[0.0, 0.0], [40.0, 60.0], [60.0, 60.0], [0.0, 0.0]],     // closed loop, zero chord
        [[0.0, 0.0], [1e-3, 2e-3], [3e-3, -1e-3], [4e-3, 0.0]],   // tiny
        [[0.0, 0.0], [3e6, 5e6], [7e6, -4e6], [1e7, 0.0]],        // huge
        [[0.0, 0.0], [33.0, 0.001], [66.0, -0.001], [100.0, 0.0]], // near straight, inflection
        [[0.0, 0.0], [0.0, 0.0], [100.0, 100.0], [100.0, 100.0]], // zero end tangents
    ];
    sets.iter().map(|p| bezier(*p)).collect()
}

/// A few pseudo-random cubics from a fixed seed (xorshift).
fn random(n: usize) -> Vec<Curve> {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut r = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 400.0 - 200.0
    };
    (0..n)
        .map(|_| bezier([[r(), r()], [r(), r()], [r(), r()], [r(), r()]]))
        .collect()
}

/// The largest distance from densely sampled curve points to the polyline.
fn max_distance(c: &Curve, poly: &[DVec3]) -> f64 {
    let to_segment = |p: DVec3, a: DVec3, b: DVec3| {
        let ab = b - a;
        let l2 = ab.length_squared();
        let s = if l2 > 0.0 {
            ((p - a).dot(ab) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        p.distance(a + s * ab)
    };
    (0..=3000)
        .map(|k| {
            let p = c.point_at(k as f64 / 3000.0);
            poly.windows(2)
                .map(|w| to_segment(p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

#[test]
fn tolerance_bound_holds_on_random_and_adversarial_cubics() {
    for c in adversarial().iter().chain(&random(40)) {
        for tol in [0.01, 0.25, 1.0] {
            let tol = tol * c.size().max(1e-300) / 100.0; // scale with the curve: tiny and huge alike
            let poly = c.flatten_tolerance(tol).unwrap();
            let d = max_distance(c, &poly);
            assert!(
                d <= tol * (1.0 + 1e-9),
                "distance {d:e} > tolerance {tol:e} on {:?}",
                c.segments()[0].bez
            );
        }
    }
}

#[test]
fn first_and_last_points_are_exact() {
    for c in adversarial().iter().chain(&random(10)) {
        let b = c.segments()[0].bez;
        for poly in [
            c.flatten_tolerance(0.1 * c.size().max(1e-9) / 100.0)
                .unwrap(),
            c.flatten(0.01).unwrap(),
        ] {
            assert_eq!(poly[0], b.p0);
            assert_eq!(*poly.last().unwrap(), b.p3);
        }
    }
    let closed = curve(Kind::CatmullRom, &KEYS, true);
    let poly = closed.flatten_tolerance(0.05).unwrap();
    assert_eq!(poly[0], poly[poly.len() - 1]);
}

#[test]
fn segment_counts_never_fall_as_the_tolerance_shrinks() {
    for c in adversarial().iter().chain(&random(40)) {
        let mut last = 0;
        for k in 0..24 {
            let tol = c.size().max(1e-9) * 0.05 * 0.7f64.powi(k);
            let n = c.flatten_tolerance(tol).unwrap().len();
            assert!(n >= last, "{n} points at {tol:e} after {last}");
            last = n;
        }
        let mut last = 0;
        for k in 0..16 {
            let n = c.flatten(0.5 * 0.6f64.powi(k)).unwrap().len();
            assert!(n >= last);
            last = n;
        }
    }
}

#[test]
fn flatness_recursion_leaves_tile_each_segment() {
    let c = curve(Kind::CatmullRom, &KEYS, true);
    let leaves = c.flatten_tree(0.001).unwrap();
    let mut expect = (0, 0.0);
    for l in &leaves {
        if l.segment != expect.0 {
            assert_eq!(expect.1, 1.0, "segment {} ends at t = 1", expect.0);
            expect = (l.segment, 0.0);
        }
        assert_eq!(l.t0, expect.1);
        assert!(l.depth <= MAX_DEPTH && l.t1 - l.t0 == 0.5f64.powi(l.depth as i32));
        close(l.from, c.segments()[l.segment].eval(l.t0), 1e-12 * c.size());
        expect.1 = l.t1;
        let sub = c.segments()[l.segment].bez.subsegment(l.t0, l.t1);
        assert!(sub.polygon_length() < 1.001 * sub.chord_length() + 1e-9);
    }
    assert_eq!(expect, (c.segment_count() - 1, 1.0));
    assert_eq!(c.flatten(0.001).unwrap().len(), leaves.len() + 1);
    // A flat segment is one leaf; a point is one leaf; a zero-chord loop is split.
    assert_eq!(
        curve(Kind::Linear, &KEYS, false)
            .flatten_tree(0.01)
            .unwrap()
            .len(),
        KEYS.len() - 1
    );
    for c in adversarial() {
        let leaves = c.flatten_tree(0.01).unwrap();
        assert!(leaves.iter().all(|l| l.depth <= MAX_DEPTH));
        let b = c.segments()[0].bez;
        if b.polygon_length() == 0.0 {
            assert_eq!(leaves.len(), 1);
        }
        if b.chord_length() == 0.0 && b.polygon_length() > 0.0 {
            assert!(leaves.len() > 1);
        }
    }
}

#[test]
fn bad_epsilon_and_tolerance_are_errors() {
    let c = curve(Kind::CatmullRom, &KEYS, false);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(c.flatten(bad).unwrap_err().field, "epsilon");
        assert_eq!(c.flatten_tolerance(bad).unwrap_err().field, "tolerance");
    }
    let e = c.flatten_tolerance(1e-12).unwrap_err();
    assert!(e.rule.contains("of the curve's size"), "{e}");
    let e = c.flatten(1e-300).unwrap_err();
    assert!(e.rule.contains(&MAX_FLATTEN_POINTS.to_string()), "{e}");
    let big: Vec<[f64; 2]> = (0..20_000)
        .map(|i| [i as f64, (i as f64 * 0.37).sin() * 1e3])
        .collect();
    let e = curve(Kind::CatmullRom, &big, false)
        .flatten_tolerance(1e-5)
        .unwrap_err();
    assert!(e.rule.contains("exceed"), "{e}");
}

#[test]
fn straight_and_gentle_segments_take_one_chord() {
    // A straight two-point line, and four collinear keys: one chord a segment.
    let line = curve(Kind::Linear, &[[0.0, 0.0], [100.0, 50.0]], false);
    assert_eq!(line.flatten_tolerance(0.1).unwrap().len(), 2);
    let keys = [[0.0, 0.0], [10.0, 5.0], [30.0, 15.0], [35.0, 17.5]];
    for kind in [Kind::Linear, Kind::CatmullRom, Kind::Natural] {
        let poly = curve(kind, &keys, false).flatten_tolerance(0.1).unwrap();
        assert_eq!(poly.len(), 4, "{kind:?}: {poly:?}");
    }
    // A gentle arc: 3(1 − s)s·1 strays at most ¾ from its chord, so at tolerance ¾ and above
    // one chord holds the bound, and below it one does not.
    let gentle = bezier([[0.0, 0.0], [33.0, 1.0], [66.0, 1.0], [100.0, 0.0]]);
    for tol in [0.75, 0.8, 1.0, 5.0] {
        assert_eq!(gentle.flatten_tolerance(tol).unwrap().len(), 2, "at {tol}");
    }
    assert!(gentle.flatten_tolerance(0.7).unwrap().len() > 2);
    // A point: one chord of length zero.
    let point = bezier([[5.0, 5.0]; 4]);
    assert_eq!(point.flatten_tolerance(0.1).unwrap().len(), 2);
}
