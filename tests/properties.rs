//! Property tests over random keys (native only: proptest needs an OS random source).
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{close, nearest_reference};
use glam::DVec3;
use inbetween::NEAREST_ACCURACY;
use inbetween::{Continuity, Curve, CurveSpec, Kind};
use proptest::prelude::*;

fn keys(min: usize, max: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(-1000.0..1000.0f64, 2), min..max)
}

fn keys3(min: usize, max: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(-1000.0..1000.0f64, 3), min..max)
}

fn build(kind: Kind, points: &[Vec<f64>], closed: bool, alpha: f64) -> Curve {
    let mut s = CurveSpec::new(kind, points[0].len(), points.concat());
    s.closed = closed;
    s.alpha = Some(alpha);
    if kind == Kind::Hermite {
        s.tangents = Some(points.concat().iter().map(|x| x * 0.3 + 1.0).collect());
    }
    Curve::new(&s).unwrap()
}

fn v(p: &[f64]) -> DVec3 {
    DVec3::new(p[0], p[1], p.get(2).copied().unwrap_or(0.0))
}

/// Keys with every consecutive pair (and the seam) at least `gap` apart, so that the
/// continuity classes are decided by the kind and not by a repeated key.
fn spread(points: &[Vec<f64>], gap: f64) -> bool {
    let n = points.len();
    (0..n).all(|i| v(&points[i]).distance(v(&points[(i + 1) % n])) > gap)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn interpolating_kinds_pass_through_every_key(p in keys(3, 12), closed: bool, alpha in 0.0..=1.0f64) {
        for kind in [Kind::Linear, Kind::Hermite, Kind::CatmullRom, Kind::Natural] {
            let c = build(kind, &p, closed, alpha);
            let m = c.segment_count() as f64;
            for (i, key) in p.iter().enumerate() {
                close(c.point_at(i as f64 / m), v(key), 1e-12 * c.size().max(1.0));
            }
        }
    }

    #[test]
    fn bspline_segments_stay_in_the_convex_hull(p in keys(4, 10), closed: bool) {
        // In 2D: every point lies on the inner side of each hull edge of its four de Boor points.
        let c = build(Kind::BSpline, &p, closed, 0.0);
        let n = p.len();
        for i in 0..c.segment_count() {
            let g: Vec<DVec3> = if closed {
                (0..4).map(|k| v(&p[(i + n - 1 + k) % n])).collect()
            } else {
                let idx = |j: isize| j.clamp(0, n as isize - 1) as usize;
                (0..4).map(|k| v(&p[idx(i as isize - 2 + k)])).collect()
            };
            for k in 0..=20 {
                let q = c.segments()[i].eval(k as f64 / 20.0);
                prop_assert!(in_hull(q, &g), "segment {} point {} outside {:?}", i, q, g);
            }
        }
    }

    #[test]
    fn continuity_classes_hold_at_every_joint(p in keys(4, 12), closed: bool) {
        prop_assume!(spread(&p, 1.0));
        let expect = [
            (Kind::BSpline, 0.0, Continuity::C2),
            (Kind::Natural, 0.0, Continuity::C2),
            (Kind::CatmullRom, 0.0, Continuity::C1),
            (Kind::Hermite, 0.0, Continuity::C1),
        ];
        for (kind, alpha, class) in expect {
            for j in build(kind, &p, closed, alpha).continuity() {
                prop_assert!(j.class >= class, "{:?} {:?}", kind, j);
            }
        }
        for alpha in [0.5, 1.0] {
            for j in build(Kind::CatmullRom, &p, closed, alpha).continuity() {
                prop_assert!(j.class >= Continuity::G1, "alpha {} {:?}", alpha, j);
            }
        }
    }

    #[test]
    fn moving_one_key_changes_only_the_segments_local_control_allows(
        p in keys(8, 14), pick in 0usize..100, closed: bool,
    ) {
        let n = p.len();
        let k = pick % n;
        let mut moved = p.clone();
        moved[k][0] += 37.0;
        for kind in [Kind::Linear, Kind::CatmullRom, Kind::BSpline, Kind::Natural] {
            let (a, b) = (build(kind, &p, closed, 0.0), build(kind, &moved, closed, 0.0));
            let m = a.segment_count();
            let changed: Vec<usize> = (0..m)
                .filter(|&i| a.segments()[i].bez != b.segments()[i].bez)
                .collect();
            // Which segments key k may touch: linear i ∈ {k−1, k}; catmull-rom k−2 … k+1;
            // bspline, whose clamped list is shifted by two, the four windows holding k.
            let allowed = |i: usize| -> bool {
                let d = |lo: isize, hi: isize| {
                    let i = i as isize;
                    let k = k as isize;
                    if closed {
                        (lo..=hi).any(|o| (k + o).rem_euclid(m as isize) == i)
                    } else {
                        (k + lo..=k + hi).contains(&i)
                    }
                };
                match kind {
                    Kind::Linear => d(-1, 0),
                    Kind::CatmullRom => d(-2, 1),
                    Kind::BSpline if closed => d(-2, 1),
                    Kind::BSpline => d(-1, 2),
                    _ => true,
                }
            };
            for i in &changed {
                prop_assert!(allowed(*i), "{:?} key {} changed segment {}", kind, k, i);
            }
            if kind == Kind::Natural {
                prop_assert_eq!(changed.len(), m, "natural: every segment moves");
            }
        }
    }

    #[test]
    fn split_halves_rejoin(p in keys3(2, 8), u in 0.0..1.0f64, kind_pick in 0usize..6) {
        let kind = Kind::ALL[kind_pick];
        let pts: Vec<Vec<f64>> = if kind == Kind::Bezier { p.iter().cycle().take(4).cloned().collect() } else { p.clone() };
        let c = build(kind, &pts, false, 0.0);
        let (bez, t) = c.bezier_at(u);
        let (a, b) = bez.split(t);
        prop_assert_eq!(a.p3, b.p0);
        let scale = c.size().max(1.0);
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            close(a.eval(s), bez.eval(t * s), 1e-12 * scale);
            close(b.eval(s), bez.eval(t + (1.0 - t) * s), 1e-12 * scale);
        }
    }

    /// The curve's bound: `d² ≤ d_min² + NEAREST_ACCURACY · S²` with `S ≤ d_min + size`; any
    /// sample's distance is an upper bound of `d_min` (to the rounding of its coordinates).
    #[test]
    fn nearest_is_never_beaten_by_dense_sampling(p in keys(2, 8), q in prop::collection::vec(-1200.0..1200.0f64, 2)) {
        let c = build(Kind::CatmullRom, &p, false, 0.5);
        let target = v(&q);
        let (u, d) = c.nearest(target);
        let round = 16.0 * f64::EPSILON * (target.length() + c.size());
        prop_assert!((c.point_at(u).distance(target) - d).abs() <= round);
        let reach = d + c.size();
        for k in 0..=4000 {
            let s = c.point_at(k as f64 / 4000.0).distance(target) + round;
            prop_assert!(d * d <= s * s + NEAREST_ACCURACY * reach * reach, "sample {} beats nearest {} by {}", k, d, d - s);
        }
    }

    /// Random cubics, a control point sometimes repeated (zero speed at an end, or a cusp),
    /// and random points near them and on them, against the reference.
    #[test]
    fn nearest_on_random_cubics_is_exact_within_its_bound(
        p in keys3(4, 5), q in prop::collection::vec(-1200.0..1200.0f64, 3), dup in 0usize..6,
        on in 0.0..=1.0f64, flat: bool,
    ) {
        let mut pts = p.clone();
        if dup < 3 {
            pts[dup + 1] = pts[dup].clone();
        }
        if flat {
            for r in &mut pts {
                r[2] = 0.0;
            }
        }
        let c = build(Kind::Bezier, &pts, false, 0.0);
        let bez = c.segments()[0].bez;
        for target in [v(&q), bez.eval(on)] {
            let target = if flat { DVec3::new(target.x, target.y, 0.0) } else { target };
            let (u, d) = c.nearest(target);
            let s = bez.to_array().iter().map(|v| v.distance(target)).fold(0.0, f64::max);
            let round = 16.0 * f64::EPSILON * (target.length() + s);
            prop_assert!((c.point_at(u).distance(target) - d).abs() <= round);
            let r = nearest_reference(&bez, target) + round;
            prop_assert!(d * d <= r * r + NEAREST_ACCURACY * s * s, "{} on {:?}: {} vs {}", target, bez, d, r);
        }
    }
}

/// Whether `q` is inside the convex hull of `g` (2D, with a small tolerance).
fn in_hull(q: DVec3, g: &[DVec3]) -> bool {
    let mut pts: Vec<DVec3> = g.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    let cross =
        |o: DVec3, a: DVec3, b: DVec3| (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    // Andrew's monotone chain.
    let mut hull: Vec<DVec3> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &DVec3>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    let scale = g.iter().map(|p| p.length()).fold(1.0, f64::max);
    let tol = 1e-9 * scale * scale;
    if hull.len() < 3 {
        // Degenerate hull: a segment or a point; q must be on it.
        let (a, b) = (pts[0], pts[pts.len() - 1]);
        return cross(a, b, q).abs() <= tol;
    }
    (0..hull.len()).all(|i| cross(hull[i], hull[(i + 1) % hull.len()], q) >= -tol)
}
