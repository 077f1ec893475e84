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
use crate::geom::segment::Segment;
use glam::DVec3;

pub fn segments(c: &[DVec3], closed: bool) -> Vec<Segment> {
    let d = if closed {
        periodic_tangents(c)
    } else {
        open_tangents(c)
    };
    hermite::segments(c, &d, closed)
}

/// Solve the tridiagonal system with every off-diagonal entry 1 and the diagonal
/// `[first, 4, …, 4, last]` (the Thomas algorithm: forward elimination, back substitution).
fn solve_141(first: f64, last: f64, r: &[DVec3]) -> Vec<DVec3> {
    let n = r.len();
    let diag = |i: usize| {
        if i == 0 {
            first
        } else if i == n - 1 {
            last
        } else {
            4.0
        }
    };
    // cp[i] = c[i] / denom; x holds the eliminated right-hand side, then the solution.
    let mut cp = Vec::with_capacity(n);
    let mut x = Vec::with_capacity(n);
    let mut denom = diag(0);
    cp.push(1.0 / denom);
    x.push(r[0] / denom);
    for i in 1..n {
        denom = diag(i) - cp[i - 1];
        cp.push(1.0 / denom);
        x.push((r[i] - x[i - 1]) / denom);
    }
    for i in (0..n - 1).rev() {
        x[i] = x[i] - cp[i] * x[i + 1];
    }
    x
}

fn open_tangents(c: &[DVec3]) -> Vec<DVec3> {
    let n = c.len();
    let r: Vec<DVec3> = (0..n)
        .map(|i| 3.0 * (c[(i + 1).min(n - 1)] - c[i.saturating_sub(1)]))
        .collect();
    solve_141(2.0, 2.0, &r)
}

fn periodic_tangents(c: &[DVec3]) -> Vec<DVec3> {
    let n = c.len();
    let r: Vec<DVec3> = (0..n)
        .map(|i| 3.0 * (c[(i + 1) % n] - c[(i + n - 1) % n]))
        .collect();
    // A = T + u vᵀ with u = [γ, 0, …, 0, 1], v = [1, 0, …, 0, 1/γ] and γ = −4
    // (Numerical Recipes, §2.7): solve T x = r and T z = u, then x − z (v·x)/(1 + v·z).
    let gamma = -4.0;
    let (first, last) = (4.0 - gamma, 4.0 - 1.0 / gamma);
    let x = solve_141(first, last, &r);
    let mut u = vec![DVec3::ZERO; n];
    u[0] = DVec3::splat(gamma);
    u[n - 1] = DVec3::ONE;
    let z = solve_141(first, last, &u);
    let factor = (x[0] + x[n - 1] / gamma) / (DVec3::ONE + z[0] + z[n - 1] / gamma);
    x.iter().zip(&z).map(|(x, z)| *x - factor * *z).collect()
}
