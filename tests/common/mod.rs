//! Helpers shared by the integration tests (native and wasm32).
#![allow(dead_code)]

use glam::DVec3;
use inbetween::{CubicBez, Curve, CurveSpec, Kind};

/// 2D points one after another, as specs hold them.
pub fn pts(p: &[[f64; 2]]) -> Vec<f64> {
    p.concat()
}

pub fn curve(kind: Kind, p: &[[f64; 2]], closed: bool) -> Curve {
    let mut spec = CurveSpec::from_2d(kind, p);
    spec.closed = closed;
    if kind == Kind::Hermite {
        spec.tangents = Some([1.0, 0.5].repeat(p.len()));
    }
    Curve::new(&spec).unwrap()
}

pub fn v2(x: f64, y: f64) -> DVec3 {
    DVec3::new(x, y, 0.0)
}

/// |a − b| ≤ tol, with a message naming both.
#[track_caller]
pub fn close(a: DVec3, b: DVec3, tol: f64) {
    assert!(
        a.distance(b) <= tol,
        "{a} vs {b} (|Δ| = {:e} > {tol:e})",
        a.distance(b)
    );
}

pub const KEYS: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [2.0, 3.0],
    [5.0, 3.5],
    [6.0, 0.5],
    [9.0, -1.0],
    [11.0, 2.0],
];

/// An upper bound of the least distance from `p` to `bez`, close to it: the least of 2,001
/// samples, each sampled local minimum refined by golden-section search on `d²` over its two
/// neighbouring intervals. Every value it returns is the distance of a point of the curve
/// (to the rounding of coordinates of size |p| + the curve's), so it is never below the
/// true least distance by more than that.
pub fn nearest_reference(bez: &CubicBez, p: DVec3) -> f64 {
    let n = 2000;
    let d2 = |t: f64| bez.eval(t).distance_squared(p);
    let s: Vec<f64> = (0..=n).map(|k| d2(k as f64 / n as f64)).collect();
    let mut best = s.iter().copied().fold(f64::INFINITY, f64::min);
    for k in 0..=n {
        let left = if k == 0 { f64::INFINITY } else { s[k - 1] };
        let right = if k == n { f64::INFINITY } else { s[k + 1] };
        if s[k] >= left || s[k] > right {
            continue;
        }
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (
            k.saturating_sub(1) as f64 / n as f64,
            (k + 1).min(n) as f64 / n as f64,
        );
        for _ in 0..80 {
            let (x1, x2) = (b - g * (b - a), a + g * (b - a));
            if d2(x1) < d2(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        best = best.min(d2(0.5 * (a + b)));
    }
    best.sqrt()
}
