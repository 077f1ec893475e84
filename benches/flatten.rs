//! Flattening cubics into polylines: inbetween's two methods against kurbo and lyon_geom.
//! `cargo bench --bench flatten`.
//!
//! A fixed, seeded set of 10,000 cubics (random, loops, cusps, near-straight, tiny, huge).
//! For each tolerance and method: total segments, the worst distance / tolerance found by
//! dense sampling of every cubic against its polyline, and ns per curve (median of runs).
#![allow(clippy::disallowed_methods)] // f64::clamp is fine outside the wasm build

mod common;

use common::Rng;
use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};
use std::hint::black_box;
use std::time::Instant;

type Cubic = [[f64; 2]; 4];

fn cubics() -> Vec<Cubic> {
    let mut r = Rng(0x2545_F491_4F6C_DD1D);
    let mut out = Vec::new();
    for i in 0..10_000 {
        let c = match i % 6 {
            0 => [
                r.point(500.0),
                r.point(500.0),
                r.point(500.0),
                r.point(500.0),
            ],
            1 => {
                // A loop: the inner points cross over.
                let (a, w, h) = (
                    r.point(300.0),
                    100.0 + r.next() * 200.0,
                    50.0 + r.next() * 200.0,
                );
                [
                    a,
                    [a[0] + 1.5 * w, a[1] + h],
                    [a[0] - 0.5 * w, a[1] + h],
                    [a[0] + w, a[1]],
                ]
            }
            2 => {
                // A cusp (or nearly): the inner points swapped symmetrically.
                let (a, w, h, j) = (
                    r.point(300.0),
                    100.0 + r.next() * 200.0,
                    100.0 + r.next() * 200.0,
                    (r.next() - 0.5) * 2.0,
                );
                [
                    a,
                    [a[0] + w + j, a[1] + h],
                    [a[0], a[1] + h],
                    [a[0] + w, a[1]],
                ]
            }
            3 => {
                let (a, w) = (r.point(300.0), 100.0 + r.next() * 300.0);
                let e = || 0.0;
                let _ = e;
                [
                    a,
                    [a[0] + w / 3.0, a[1] + (r.next() - 0.5) * 0.5],
                    [a[0] + 2.0 * w / 3.0, a[1] + (r.next() - 0.5) * 0.5],
                    [a[0] + w, a[1]],
                ]
            }
            4 => [r.point(2.0), r.point(2.0), r.point(2.0), r.point(2.0)],
            _ => [r.point(2e4), r.point(2e4), r.point(2e4), r.point(2e4)],
        };
        out.push(c);
    }
    out
}

fn v(p: [f64; 2]) -> DVec3 {
    DVec3::new(p[0], p[1], 0.0)
}

fn bez(c: &Cubic) -> inbetween::CubicBez {
    inbetween::CubicBez::new(v(c[0]), v(c[1]), v(c[2]), v(c[3]))
}

/// The worst distance from the cubic to the polyline, over dense samples of the curve.
/// Each sample is first measured against the chords near the last nearest one (a window
/// that follows the curve); when that finds nothing within the tolerance, against every
/// chord. So a reported worst above the tolerance is exact for its sample, and a worst
/// within it is an upper bound of the true one.
fn worst_distance(c: &Cubic, poly: &[DVec3], tol: f64) -> f64 {
    let b = bez(c);
    let to_seg = |p: DVec3, a: DVec3, q: DVec3| {
        let ab = q - a;
        let l2 = ab.length_squared();
        let s = if l2 > 0.0 {
            ((p - a).dot(ab) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        p.distance(a + s * ab)
    };
    let segs = poly.len() - 1;
    let n = (16 * segs).max(2048);
    let mut j = 0usize;
    let mut worst: f64 = 0.0;
    for k in 0..=n {
        let p = b.eval(k as f64 / n as f64);
        let (lo, hi) = (j.saturating_sub(2), (j + 16).min(segs - 1));
        let (mut best, mut arg) = (f64::INFINITY, j);
        for i in lo..=hi {
            let d = to_seg(p, poly[i], poly[i + 1]);
            if d < best {
                best = d;
                arg = i;
            }
        }
        if best > tol {
            for i in 0..segs {
                let d = to_seg(p, poly[i], poly[i + 1]);
                if d < best {
                    best = d;
                    arg = i;
                }
            }
        }
        j = arg;
        worst = worst.max(best);
    }
    worst
}

/// The windowed checker against brute force (every sample against every chord)
/// on the first 300 cubics: it must never report less than brute force does.
fn validate_checker(set: &[Cubic], curves: &[Curve]) {
    let mut worst_gap: f64 = 0.0;
    for (c, k) in set.iter().zip(curves).take(300) {
        for tol in [0.25, 1.0] {
            let mut kp = Vec::new();
            kurbo_flatten(c, tol, &mut kp);
            for poly in [k.flatten_tolerance(tol).unwrap(), kp] {
                let b = bez(c);
                let brute = (0..=4000)
                    .map(|j| {
                        let p = b.eval(j as f64 / 4000.0);
                        poly.windows(2)
                            .map(|w| {
                                let ab = w[1] - w[0];
                                let l2 = ab.length_squared();
                                let s = if l2 > 0.0 {
                                    ((p - w[0]).dot(ab) / l2).clamp(0.0, 1.0)
                                } else {
                                    0.0
                                };
                                p.distance(w[0] + s * ab)
                            })
                            .fold(f64::INFINITY, f64::min)
                    })
                    .fold(0.0, f64::max);
                worst_gap = worst_gap.max((brute - worst_distance(c, &poly, tol)) / tol);
            }
        }
    }
    println!("checker: on 300 cubics it finds at least brute force's worst distance, less at most {worst_gap:.4} tolerances");
}

fn curve_of(c: &Cubic) -> Curve {
    Curve::new(&CurveSpec::from_2d(Kind::Bezier, c)).unwrap()
}

/// The largest ε (a power of two) whose recursion keeps within `tol` on this cubic, by
/// bisection on the exponent: the recursion tuned as well as it can be, per curve. Each
/// leaf knows its `t` range, so it is checked against its own chord by sampling.
fn tuned_epsilon(curve: &Curve, tol: f64) -> f64 {
    let seg = curve.segments()[0];
    let within = |eps: f64| {
        curve.flatten_tree(eps).is_ok_and(|leaves| {
            leaves.iter().all(|l| {
                (1..16).all(|j| {
                    let p = seg.eval(l.t0 + (l.t1 - l.t0) * j as f64 / 16.0);
                    let ab = l.to - l.from;
                    let l2 = ab.length_squared();
                    let s = if l2 > 0.0 {
                        ((p - l.from).dot(ab) / l2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    p.distance(l.from + s * ab) <= tol
                })
            })
        })
    };
    let (mut ok, mut bad) = (-44i32, 0i32);
    while ok + 1 < bad {
        let mid = (ok + bad) / 2;
        if within(2f64.powi(mid)) {
            ok = mid
        } else {
            bad = mid
        }
    }
    2f64.powi(ok)
}

fn kurbo_flatten(c: &Cubic, tol: f64, out: &mut Vec<DVec3>) {
    use kurbo::{PathEl, Point};
    let p = |q: [f64; 2]| Point::new(q[0], q[1]);
    out.clear();
    let path = [
        PathEl::MoveTo(p(c[0])),
        PathEl::CurveTo(p(c[1]), p(c[2]), p(c[3])),
    ];
    kurbo::flatten(path, tol, |el| match el {
        PathEl::MoveTo(q) | PathEl::LineTo(q) => out.push(DVec3::new(q.x, q.y, 0.0)),
        _ => {}
    });
}

fn lyon_flatten(c: &Cubic, tol: f64, out: &mut Vec<DVec3>) {
    use lyon_geom::{point, CubicBezierSegment};
    let p = |q: [f64; 2]| point(q[0], q[1]);
    let seg = CubicBezierSegment {
        from: p(c[0]),
        ctrl1: p(c[1]),
        ctrl2: p(c[2]),
        to: p(c[3]),
    };
    out.clear();
    out.push(v(c[0]));
    seg.for_each_flattened(tol, &mut |l| out.push(DVec3::new(l.to.x, l.to.y, 0.0)));
}

fn main() {
    if let Ok(t) = std::env::var("PROFILE_TOL") {
        // Only ours, many times, for a profiler.
        let tol: f64 = t.parse().unwrap();
        let curves: Vec<Curve> = cubics().iter().map(curve_of).collect();
        for _ in 0..20 {
            for c in &curves {
                black_box(c.flatten_tolerance(tol).unwrap());
            }
        }
        return;
    }
    let set = cubics();
    let curves: Vec<Curve> = set.iter().map(curve_of).collect();
    println!(
        "{} cubics; segments relative to kurbo; worst = max distance / tolerance found",
        set.len()
    );
    if std::env::var("QUICK").is_err() {
        validate_checker(&set, &curves);
    }
    println!();
    println!("| tolerance | method | segments | × kurbo | worst | ns/curve |");
    println!("| --- | --- | ---: | ---: | ---: | ---: |");
    for tol in [0.01, 0.25, 1.0] {
        let quick = std::env::var("QUICK").is_ok();
        let eps: Vec<f64> = if quick {
            vec![]
        } else {
            curves.iter().map(|k| tuned_epsilon(k, tol)).collect()
        };
        let mut rows: Vec<(&str, usize, f64, f64)> = Vec::new();
        let mut out = Vec::new();
        let mut run = |name: &'static str, f: &mut dyn FnMut(usize, &mut Vec<DVec3>)| {
            let (mut segs, mut worst) = (0usize, 0.0f64);
            for (i, c) in set.iter().enumerate() {
                f(i, &mut out);
                segs += out.len() - 1;
                worst = worst.max(worst_distance(c, &out, tol) / tol);
            }
            let mut times: Vec<f64> = (0..7)
                .map(|_| {
                    let start = Instant::now();
                    for i in 0..set.len() {
                        f(black_box(i), &mut out);
                        black_box(&out);
                    }
                    start.elapsed().as_secs_f64() * 1e9 / set.len() as f64
                })
                .collect();
            times.sort_by(f64::total_cmp);
            rows.push((name, segs, worst, times[3]));
        };
        run("inbetween flattenTolerance", &mut |i, out| {
            *out = curves[i].flatten_tolerance(tol).unwrap()
        });
        if !quick {
            run(
                "inbetween flatten(ε), ε tuned per cubic",
                &mut |i, out| *out = curves[i].flatten(eps[i]).unwrap(),
            );
        }
        run("kurbo flatten", &mut |i, out| {
            kurbo_flatten(&set[i], tol, out)
        });
        run("lyon_geom for_each_flattened (Wang)", &mut |i, out| {
            lyon_flatten(&set[i], tol, out)
        });
        let kurbo = rows.iter().find(|r| r.0 == "kurbo flatten").unwrap().1 as f64;
        for (name, segs, worst, ns) in rows {
            println!(
                "| {tol} | {name} | {segs} | {:.3} | {worst:.3} | {ns:.0} |",
                segs as f64 / kurbo
            );
        }
    }
}
