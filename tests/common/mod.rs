//! Helpers shared by the integration tests (native and wasm32).
#![allow(dead_code)]

use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};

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
