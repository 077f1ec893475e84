//! Uniform cubic B-splines over de Boor points.
//!
//! Segment `i` uses four consecutive de Boor points `G = [B0, B1, B2, B3]` with the B-spline
//! basis; neighbouring segments share three of them, which makes the curve C2.
//!
//! * clamped (default): each end point is repeated three times, so the curve starts on the
//!   first point and ends on the last; `n` points give `n + 1` segments;
//! * plain (`clamped: false`): `n − 3` segments, the curve starts near `B1` and ends near `B[n−2]`;
//! * closed: the points wrap, `n` segments, segment `i` uses `B[i−1] … B[i+2]` and begins near `B[i]`.

use super::wrap;
use crate::geom::basis::Basis;
use crate::geom::segment::Segment;
use glam::DVec3;

pub fn segments(b: &[DVec3], closed: bool, clamped: bool) -> Vec<Segment> {
    let n = b.len();
    if closed {
        return (0..n as isize)
            .map(|i| {
                let g = [-1, 0, 1, 2].map(|k| b[wrap(i + k, n)]);
                Segment::new(Basis::BSpline, g)
            })
            .collect();
    }
    let points: Vec<DVec3> = if clamped {
        let (first, last) = (b[0], b[n - 1]);
        [first, first]
            .into_iter()
            .chain(b.iter().copied())
            .chain([last, last])
            .collect()
    } else {
        b.to_vec()
    };
    points
        .windows(4)
        .map(|w| Segment::new(Basis::BSpline, [w[0], w[1], w[2], w[3]]))
        .collect()
}
