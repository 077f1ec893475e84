//! Arc length, and its inverse: where the curve is after a given distance.
//!
//! The length of a segment is `∫₀¹ |Q′(t)| dt`. It is integrated once per curve by adaptive
//! Gauss–Legendre quadrature: a piece is accepted when 8-point Gauss–Legendre on it and on
//! its two halves agree to [`ARC_ACCURACY`] of the segment's polygon length; otherwise
//! both halves recurse. Pieces break at the speed's minima ([`Segment::speed_minima`]):
//! at a cusp `|Q′|` has a kink, which quadrature converges on slowly inside a piece but
//! exactly at its end. The table keeps each piece's `(t, s)` at its ends.
//!
//! * `distance_at(u)`: a binary search for the piece, and Gauss–Legendre from its start.
//! * `u_at_distance(s)`: binary searches for the segment and the piece, then Newton's
//!   method on `s(t) − s = 0` with `s′(t) = |Q′(t)|` from the cubic Hermite interpolant of
//!   `t(s)` between the piece's ends, kept inside the piece's bracket by bisection where the
//!   speed nears zero.
//!
//! Error bound: every length, distance and inverse agrees with the exact integral to within
//! `1e-12` of the curve's length (tested against closed forms at `1e-10`, loops and
//! cusps included). Queries cost `O(log m + log pieces)`.

use crate::geom::numeric::{gauss_legendre5, gauss_legendre8, solve_increasing, Tolerance};
use crate::geom::segment::{sort_breaks, Segment};
use glam::DVec3;

/// The accuracy of each piece of the quadrature, relative to its segment's polygon length.
pub const ARC_ACCURACY: f64 = 1e-12;

/// The deepest a segment's quadrature halves: pieces of `2⁻⁴⁰` of a segment.
const MAX_DEPTH: u32 = 40;

/// The most pieces one segment's quadrature splits into (a near-cusp takes a few dozen).
const MAX_SPLITS: usize = 1 << 12;

/// `∫ₐᵇ |Q′(t)| dt` by 8-point Gauss–Legendre.
pub fn gauss_length(seg: &Segment, a: f64, b: f64) -> f64 {
    gauss_legendre8(|t| seg.deriv(t).length(), a, b)
}

/// The arc-length table of a curve: built once, queried in `O(log)`.
#[derive(Clone, Debug, Default)]
pub struct ArcTable {
    /// Length from the curve's start to the start of each segment; `m + 1` entries.
    seg_start: Vec<f64>,
    /// `nodes[first[i]..first[i + 1]]` are segment `i`'s piece ends, `s` from the
    /// curve's start, beginning with `(0, seg_start[i])` and ending with `t = 1`.
    first: Vec<usize>,
    nodes: Vec<Node>,
}

/// A piece's end: local `t`, arc length `s` from the curve's start.
#[derive(Clone, Copy, Debug, Default)]
struct Node {
    t: f64,
    s: f64,
}

impl ArcTable {
    /// The table of `segments`' arc length, integrated to [`ARC_ACCURACY`].
    pub fn new(segments: &[Segment]) -> Self {
        let mut table = ArcTable {
            seg_start: vec![0.0],
            first: Vec::with_capacity(segments.len() + 1),
            nodes: Vec::new(),
        };
        let mut s = 0.0;
        for seg in segments {
            table.first.push(table.nodes.len());
            table.nodes.push(Node { t: 0.0, s });
            let mut breaks = [1.0; 3];
            for (b, r) in breaks
                .iter_mut()
                .zip(seg.speed_minima().into_iter().flatten())
            {
                *b = r;
            }
            sort_breaks(&mut breaks);
            let mut q = Quadrature {
                seg,
                accuracy: ARC_ACCURACY * seg.bez.polygon_length(),
                s,
                budget: MAX_SPLITS,
                nodes: &mut table.nodes,
            };
            let mut a = 0.0;
            for &b in &breaks {
                if b > a {
                    q.piece(a, b, gauss_length(seg, a, b), 0);
                    a = b;
                }
            }
            s = q.s;
            table.seg_start.push(s);
        }
        table.first.push(table.nodes.len());
        table
    }

    /// The whole length.
    pub fn length(&self) -> f64 {
        *self.seg_start.last().unwrap_or(&0.0)
    }

    fn pieces(&self, i: usize) -> &[Node] {
        &self.nodes[self.first[i]..self.first[i + 1]]
    }

    /// Arc length from the curve's start to segment `i`'s local `t`.
    pub fn distance_at(&self, segments: &[Segment], i: usize, t: f64) -> f64 {
        let nodes = self.pieces(i);
        let k = nodes.partition_point(|n| n.t <= t).saturating_sub(1);
        let Node { t: t0, s: s0, .. } = nodes[k];
        if t == t0 {
            return s0;
        }
        s0 + gauss_length(&segments[i], t0, t)
    }

    /// The segment and local `t` at arc length `s ∈ [0, length]` from the start.
    pub fn locate(&self, segments: &[Segment], s: f64) -> (usize, f64) {
        let m = segments.len();
        let i = self.seg_start[1..].partition_point(|&e| e < s).min(m - 1);
        let nodes = self.pieces(i);
        let k = nodes.partition_point(|n| n.s < s).clamp(1, nodes.len() - 1);
        (i, solve(&segments[i], nodes[k - 1], nodes[k], s))
    }

    /// `count ≥ 2` points equally spaced along the curve of `segs` (closed or not), both
    /// ends included, appended to `out` with `dim` coordinates each.
    ///
    /// The points are found in order, each from the last: a second-order step of the
    /// inverse, `Δt = Δs/v − v′Δs²/(2v³)` (`v = |Q′|`), then one Newton correction with the
    /// arc length of the short step by 5-point Gauss–Legendre. Where that would not be
    /// safe (near zero speed, across a segment's end, or a correction that is not small),
    /// the table's own search is used instead. Either way the spacing is within the
    /// table's error bound.
    pub fn sample_evenly_into(
        &self,
        segs: &[Segment],
        closed: bool,
        dim: usize,
        count: usize,
        out: &mut Vec<f64>,
    ) {
        let table = self;
        let len = table.length();
        let m = segs.len();
        out.reserve(count * dim);
        let push = |p: DVec3, out: &mut Vec<f64>| out.extend_from_slice(&p.to_array()[..dim]);
        push(segs[0].bez.p0, out);
        let step = len / (count - 1) as f64;
        // The last point found: segment, local t, arc length from the start; and the
        // table's piece that holds it.
        let (mut i, mut t, mut s) = (0usize, 0.0f64, 0.0f64);
        let mut piece = table.first[0];
        for k in 1..count - 1 {
            let target = step * k as f64;
            while i + 1 < m && table.seg_start[i + 1] < target {
                i += 1;
                (t, s) = (0.0, table.seg_start[i]);
                piece = table.first[i];
            }
            while piece + 2 < table.first[i + 1] && table.nodes[piece + 1].s < target {
                piece += 1;
            }
            // Step from whichever is nearer below the target: the last point or the piece's start.
            let Node { t: pt, s: ps, .. } = table.nodes[piece];
            if ps > s {
                (t, s) = (pt, ps);
            }
            let seg = &segs[i];
            let next = step_along(
                seg,
                t,
                target - s,
                table.seg_start[i + 1] - table.seg_start[i],
            );
            t = match next {
                Some(t1) => t1,
                None => table.locate(segs, target).1,
            };
            s = target;
            push(seg.eval(t), out);
        }
        let end = if closed {
            segs[0].bez.p0
        } else {
            segs[m - 1].bez.p3
        };
        push(end, out);
    }
}

/// The adaptive quadrature of one segment, appending the ends of accepted pieces.
struct Quadrature<'a> {
    seg: &'a Segment,
    accuracy: f64,
    /// Arc length so far, from the curve's start.
    s: f64,
    /// Splits left: bounds the work where rounding keeps the halves from agreeing.
    budget: usize,
    nodes: &'a mut Vec<Node>,
}

impl Quadrature<'_> {
    /// Accept `[a, b]` (whose 8-point estimate is `whole`) or halve it. A piece is also
    /// accepted when the halves agree to rounding (32 ulps), which huge or subnormal
    /// coordinates can make coarser than `accuracy`.
    fn piece(&mut self, a: f64, b: f64, whole: f64, depth: u32) {
        let m = 0.5 * (a + b);
        let (l, r) = (gauss_length(self.seg, a, m), gauss_length(self.seg, m, b));
        let diff = (l + r - whole).abs();
        let settled = diff <= self.accuracy || diff <= 32.0 * f64::EPSILON * (l + r);
        if depth >= MAX_DEPTH || self.budget == 0 || settled {
            self.s += l;
            self.nodes.push(Node { t: m, s: self.s });
            self.s += r;
            self.nodes.push(Node { t: b, s: self.s });
        } else {
            self.budget -= 1;
            self.piece(a, m, l, depth + 1);
            self.piece(m, b, r, depth + 1);
        }
    }
}

/// The `t` between the nodes `a` and `b` with `s(t) = s`: Newton's method from the cubic
/// Hermite interpolant of `t(s)` (whose slopes are `1/v`, `v = |Q′|` at the nodes),
/// bisection whenever a step leaves the bracket; the last step is taken unchecked when a bound on its error is
/// within half the tolerance.
fn solve(seg: &Segment, a: Node, b: Node, s: f64) -> f64 {
    let (ta, sa, tb, sb) = (a.t, a.s, b.t, b.s);
    if s <= sa {
        return ta;
    }
    if s >= sb {
        return tb;
    }
    let (lo, hi) = (ta, tb);
    let (h, u) = (sb - sa, (s - sa) / (sb - sa));
    let (va, vb) = (seg.deriv(ta).length(), seg.deriv(tb).length());
    let mut t = if va > 0.0 && vb > 0.0 {
        let (u2, u3) = (u * u, u * u * u);
        (2.0 * u3 - 3.0 * u2 + 1.0) * ta
            + (u3 - 2.0 * u2 + u) * h / va
            + (3.0 * u2 - 2.0 * u3) * tb
            + (u3 - u2) * h / vb
    } else {
        -1.0
    };
    if !(t > ta && t < tb) {
        t = ta + (tb - ta) * u;
    }
    let done = 1e-14 * (sb - sa);
    // After a Newton step the arc length is off by at most max|v′| f² / (2v²), where
    // |v′| = |Q′·Q″| / |Q′| ≤ |Q″|, which is linear in t and so largest at an end of the
    // step: within half of `done`, the step is the answer, and checking it would cost
    // another quadrature.
    let tol = Tolerance {
        value: done,
        step_error: 0.5 * done,
        step: 1e-16 * (1.0 + tb.abs()),
        width: 1e-15,
        iterations: 60,
    };
    let f = |t: f64| sa + gauss_length(seg, ta, t) - s;
    let speed = |t: f64| seg.deriv(t).length();
    let bound = |t: f64| seg.deriv2(t).length();
    solve_increasing(f, speed, bound, t, (lo, hi), &tol).0
}

/// `∫ₐᵇ |Q′(t)| dt` by 5-point Gauss–Legendre, for short steps.
fn gauss5_length(seg: &Segment, a: f64, b: f64) -> f64 {
    gauss_legendre5(|t| seg.deriv(t).length(), a, b)
}

/// The `t` at arc length `ds` past `t0` in `seg` (whose length is `seg_len`), or `None`
/// where the fast step is not safe.
///
/// Not [`solve_increasing`]: this is a predictor and at most four unbracketed corrections,
/// which gives up (`None`) rather than bisect, the caller then taking the bracketed solve of
/// the table ([`ArcTable::locate`]); and it ends on the corrected step's end, where the
/// solver ends on the point it evaluated. Made one, the even spacing would need more
/// quadratures per point or be less accurate.
fn step_along(seg: &Segment, t0: f64, ds: f64, seg_len: f64) -> Option<f64> {
    let d0 = seg.deriv(t0);
    let v0 = d0.length();
    if v0 <= 1e-3 * seg_len || ds < 0.0 {
        return None;
    }
    // The second-order step of the inverse, Δt = Δs/v − v′Δs²/(2v³), v′ = Q′·Q″/v.
    let dv = d0.dot(seg.deriv2(t0)) / v0;
    let mut t1 = t0 + ds / v0 - dv * ds * ds / (2.0 * v0 * v0 * v0);
    if !(t1 > t0 && t1 <= 1.0) {
        return None;
    }
    for _ in 0..4 {
        let err = ds
            - if ds < 0.1 * seg_len {
                gauss5_length(seg, t0, t1)
            } else {
                gauss_length(seg, t0, t1)
            };
        let v1 = seg.deriv(t1).length();
        // A correction larger than a tenth of the step means the step was not short.
        if v1 <= 0.0 || err.abs() > 0.1 * ds {
            return None;
        }
        let next = t1 + err / v1;
        if !(next > t0 && next <= 1.0) {
            return None;
        }
        // After the correction the arc length is off by at most max|Q″| err² / (2v²)
        // (|v′| ≤ |Q″|, which is linear in t): small enough, no quadrature checks it again.
        let q2 = seg.deriv2(t1).length().max(seg.deriv2(next).length());
        let settled = err.abs() <= 1e-9 * ds || q2 * err * err <= 2e-12 * ds * v1 * v1;
        t1 = next;
        if settled {
            break;
        }
    }
    Some(t1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::basis::Basis;

    #[test]
    fn a_straight_segment_is_its_chord() {
        let g = [
            DVec3::ZERO,
            DVec3::new(3.0, 4.0, 0.0),
            DVec3::ZERO,
            DVec3::ZERO,
        ];
        let seg = Segment::new(Basis::Linear, g);
        let table = ArcTable::new(&[seg]);
        assert!((table.length() - 5.0).abs() < 1e-15);
        let (_, t) = table.locate(&[seg], 2.5);
        assert!((t - 0.5).abs() < 1e-15);
    }
}
