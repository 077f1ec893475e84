//! Chains of cubic Bézier segments that share their end points.
//!
//! Open: `3m + 1` points, segment `i` is `p[3i] … p[3i+3]`. Closed: `3m` points, and the
//! last segment ends on `p[0]`.

use crate::geom::basis::Basis;
use crate::geom::segment::Segment;
use glam::DVec3;

/// The segments of a chain; the count (`3m + 1` or `3m`) is checked by the caller.
pub fn segments(p: &[DVec3], closed: bool) -> Vec<Segment> {
    let n = p.len();
    let m = if closed { n / 3 } else { (n - 1) / 3 };
    (0..m)
        .map(|i| {
            let k = 3 * i;
            Segment::new(Basis::Bezier, [p[k], p[k + 1], p[k + 2], p[(k + 3) % n]])
        })
        .collect()
}
