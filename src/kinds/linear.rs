//! Linear in-betweens: `Q(t) = P0 + t (P1 − P0)` between consecutive keys.

use crate::geom::basis::Basis;
use crate::geom::segment::Segment;
use glam::DVec3;

/// One straight segment per pair of consecutive keys; closed adds the segment back to `p[0]`.
pub fn segments(p: &[DVec3], closed: bool) -> Vec<Segment> {
    let n = p.len();
    let m = if closed { n } else { n - 1 };
    (0..m)
        .map(|i| {
            Segment::new(
                Basis::Linear,
                [p[i], p[(i + 1) % n], DVec3::ZERO, DVec3::ZERO],
            )
        })
        .collect()
}
