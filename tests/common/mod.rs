//! Helpers shared by the integration tests (native and wasm32).
#![allow(dead_code)]

use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};

pub fn pts(p: &[[f64; 2]]) -> Vec<Vec<f64>> {
    p.iter().map(|q| q.to_vec()).collect()
}

pub fn pts3(p: &[[f64; 3]]) -> Vec<Vec<f64>> {
    p.iter().map(|q| q.to_vec()).collect()
}

pub fn curve(kind: Kind, p: &[[f64; 2]], closed: bool) -> Curve {
    let mut spec = CurveSpec::new(kind, pts(p));
    spec.closed = closed;
    if kind == Kind::Hermite {
        spec.tangents = Some(p.iter().map(|_| vec![1.0, 0.5]).collect());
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
