//! Hermite segments: a position and a tangent per key.
//!
//! Segment `i` has `G = [P1, P4, R1, R4] = [C[i], C[i+1], D[i], D[i+1]]`: it starts on `C[i]`
//! with velocity `D[i]` and ends on `C[i+1]` with velocity `D[i+1]` (per unit of local `t`).

use crate::geom::basis::Basis;
use crate::geom::segment::Segment;
use glam::DVec3;

/// Segments through the keys `c` with tangents `d` (same length); closed wraps to `c[0]`.
pub fn segments(c: &[DVec3], d: &[DVec3], closed: bool) -> Vec<Segment> {
    let n = c.len();
    let m = if closed { n } else { n - 1 };
    (0..m)
        .map(|i| {
            let j = (i + 1) % n;
            Segment::new(Basis::Hermite, [c[i], c[j], d[i], d[j]])
        })
        .collect()
}
