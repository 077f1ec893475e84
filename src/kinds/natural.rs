//! The natural C2 interpolating spline.
//!
//! Hermite segments through every key whose tangents `D` make the second derivative
//! continuous (uniform parameter, one unit per segment). Open, with `Q″ = 0` at both ends,
//! `D` solves the tridiagonal system (Bartels, Beatty, Barsky, *An Introduction to Splines
//! for Use in Computer Graphics*, §3):
//!
//! ```text
//! [2 1          ] [D0  ]   [3 (C1 − C0)      ]
//! [1 4 1        ] [D1  ]   [3 (C2 − C0)      ]
//! [   …  …  …   ] [ …  ] = [ …               ]
//! [        1 4 1] [    ]   [3 (Cn − C[n−2])  ]
//! [          1 2] [Dn  ]   [3 (Cn − C[n−1])  ]
//! ```
//!
//! solved by forward elimination and back substitution (the Thomas algorithm) in O(n); the
//! matrix is diagonally dominant, so no pivoting is needed. Closed, every row is `[1 4 1]`
//! with wrap-around corners (the periodic spline), solved in O(n) by the Sherman–Morrison
//! correction of one tridiagonal solve. Every key moves every segment: no local control.

use super::hermite;
use crate::segment::Segment;
use glam::DVec3;

pub fn segments(c: &[DVec3], closed: bool) -> Vec<Segment> {
    let d = if closed {
        periodic_tangents(c)
    } else {
        open_tangents(c)
    };
    hermite::segments(c, &d, closed)
}

/// Solve `a[i] x[i−1] + b[i] x[i] + c[i] x[i+1] = r[i]` (`a[0]`, `c[n−1]` unused).
fn thomas(a: &[f64], b: &[f64], c: &[f64], r: &[DVec3]) -> Vec<DVec3> {
    let n = r.len();
    let mut cp = vec![0.0; n];
    let mut x = vec![DVec3::ZERO; n];
    let mut denom = b[0];
    cp[0] = c[0] / denom;
    x[0] = r[0] / denom;
    for i in 1..n {
        denom = b[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / denom;
        x[i] = (r[i] - a[i] * x[i - 1]) / denom;
    }
    for i in (0..n - 1).rev() {
        x[i] = x[i] - cp[i] * x[i + 1];
    }
    x
}

fn open_tangents(c: &[DVec3]) -> Vec<DVec3> {
    let n = c.len();
    let mut b = vec![4.0; n];
    b[0] = 2.0;
    b[n - 1] = 2.0;
    let ones = vec![1.0; n];
    let r: Vec<DVec3> = (0..n)
        .map(|i| 3.0 * (c[(i + 1).min(n - 1)] - c[i.saturating_sub(1)]))
        .collect();
    thomas(&ones, &b, &ones, &r)
}

fn periodic_tangents(c: &[DVec3]) -> Vec<DVec3> {
    let n = c.len();
    let r: Vec<DVec3> = (0..n)
        .map(|i| 3.0 * (c[(i + 1) % n] - c[(i + n - 1) % n]))
        .collect();
    // A = T + u vᵀ with u = [γ, 0, …, 0, 1], v = [1, 0, …, 0, 1/γ] and γ = −b[0]
    // (Numerical Recipes, §2.7): solve T x = r and T z = u, then x − z (v·x)/(1 + v·z).
    let gamma = -4.0;
    let ones = vec![1.0; n];
    let mut b = vec![4.0; n];
    b[0] -= gamma;
    b[n - 1] -= 1.0 / gamma;
    let x = thomas(&ones, &b, &ones, &r);
    let mut u = vec![DVec3::ZERO; n];
    u[0] = DVec3::splat(gamma);
    u[n - 1] = DVec3::ONE;
    let z = thomas(&ones, &b, &ones, &u);
    let factor = (x[0] + x[n - 1] / gamma) / (DVec3::ONE + z[0] + z[n - 1] / gamma);
    x.iter().zip(&z).map(|(x, z)| *x - factor * *z).collect()
}
