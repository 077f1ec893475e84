//! Catmull-Rom splines: interpolating, local control.
//!
//! Uniform (`alpha = 0`): the cardinal basis over `G = [C[i−1], C[i], C[i+1], C[i+2]]`, with
//! tangents `(1 − tension)(C[i+1] − C[i−1]) / 2` at the keys; C1 at the joints.
//!
//! Non-uniform (`alpha > 0`): knots `t[i+1] = t[i] + |C[i+1] − C[i]|^alpha` (0.5 centripetal,
//! 1 chordal). The tangent at `C[1]` of the segment `C[1] → C[2]` is the derivative of the
//! Barry–Goldman pyramid (Yuksel, Schaefer, Keyser, *Parameterization and applications of
//! Catmull–Rom curves*, 2011):
//!
//! `m1 = (C1 − C0)/Δ0 − (C2 − C0)/(Δ0 + Δ1) + (C2 − C1)/Δ1`,
//!
//! scaled by `Δ1 (1 − tension)` to the segment's own `t ∈ [0, 1]` and used as a Hermite
//! segment. In that local `t` the joints are G1 (tangent directions agree, lengths differ by
//! the ratio of neighbouring knot intervals). A repeated point (a zero interval) falls back to
//! the chord direction, so nothing divides 0 by 0.
//!
//! Open ends use phantom points `C[−1] = 2C[0] − C[1]` and `C[n] = 2C[n−1] − C[n−2]`, which for
//! the uniform spline gives the end tangents `C[1] − C[0]` and `C[n−1] − C[n−2]`.

use super::wrap;
use crate::geom::basis::Basis;
use crate::geom::segment::Segment;
use glam::DVec3;

pub fn segments(c: &[DVec3], closed: bool, alpha: f64, tension: f64) -> Vec<Segment> {
    let n = c.len();
    // The points with one neighbour before and after each segment's pair.
    let ext: Vec<DVec3> = if closed {
        (-1..=n as isize + 1).map(|i| c[wrap(i, n)]).collect()
    } else {
        let before = 2.0 * c[0] - c[1];
        let after = 2.0 * c[n - 1] - c[n - 2];
        [before]
            .into_iter()
            .chain(c.iter().copied())
            .chain([after])
            .collect()
    };
    let m = if closed { n } else { n - 1 };
    (0..m)
        .map(|i| {
            let g = [ext[i], ext[i + 1], ext[i + 2], ext[i + 3]];
            if alpha == 0.0 {
                Segment::new(Basis::Cardinal(tension), g)
            } else {
                let [r1, r4] = tangents(g, alpha, 1.0 - tension);
                Segment::new(Basis::Hermite, [g[1], g[2], r1, r4])
            }
        })
        .collect()
}

/// The Hermite tangents at `p1` and `p2` of the non-uniform segment `p1 → p2`, per unit `t`.
fn tangents([p0, p1, p2, p3]: [DVec3; 4], alpha: f64, scale: f64) -> [DVec3; 2] {
    let knot = |a: DVec3, b: DVec3| a.distance(b).powf(alpha);
    let (d0, d1, d2) = (knot(p0, p1), knot(p1, p2), knot(p2, p3));
    if d1 == 0.0 {
        return [DVec3::ZERO; 2]; // p1 = p2: the segment is a point
    }
    let chord = (p2 - p1) / d1;
    let m1 = if d0 == 0.0 {
        chord
    } else {
        (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + chord
    };
    let m2 = if d2 == 0.0 {
        chord
    } else {
        chord - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2
    };
    [m1 * d1 * scale, m2 * d1 * scale]
}
