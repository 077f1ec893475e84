//! Adaptive subdivision: a curve as a polyline that looks exact, with few segments.
//!
//! Two methods, both with exact first and last points (each segment's own end points):
//!
//! * [`Curve::flatten`], the classic recursion: a Bézier piece is flat enough when its
//!   control polygon is at most `1 + ε` times its chord,
//!   `(|V0V1| + |V1V2| + |V2V3|) / |V0V3| < 1 + ε`; otherwise it is split at `t = ½` by de
//!   Casteljau and both halves recurse. A chord of length zero (a closed loop, a cusp,
//!   coincident points) does not divide: a piece whose whole polygon is shorter than
//!   `ε · size · 2⁻¹⁰` is flat (nothing of it can be seen), and no piece splits deeper
//!   than [`MAX_DEPTH`].
//! * [`Curve::flatten_tolerance`], the fewest segments within a distance `tolerance` of the
//!   curve. A chord over an arc of curvature `κ` and length `L` strays `κL²/8` from it, so
//!   the fewest chords follow the density `√(κ / 8τ)` per unit length, in `t` the density
//!   `√(|Q′ × Q″| / |Q′|) / √(8τ)` (the same asymptotic optimum that Levien's parabola
//!   integral method reaches, <https://raphlinus.github.io/graphics/curves/2019/12/23/flatten-quadbez.html>).
//!   The vertices are placed at equal steps of that density's integral, and then every
//!   chord is checked against an upper bound of its true distance to the curve (below);
//!   a chord that fails is cut into equal pieces until each passes. So the bound holds
//!   on every curve, by construction, rather than on average.
//!
//! The distance bound of a piece `[t0, t1]`: its Bézier points are `q0 = Q(t0)`,
//! `q1 = q0 + Δ/3 Q′(t0)`, `q2 = q3 − Δ/3 Q′(t1)`, `q3 = Q(t1)` (`Δ = t1 − t0`). Across the
//! chord's direction the curve is `h(s) = 3(1 − s)s [(1 − s) a + s b]` with `a`, `b` the
//! offsets of `q1`, `q2` (in 3D their perpendicular lengths: the triangle inequality makes
//! it a bound), maximized where `h′(s) = 0`, a quadratic; along the chord, any excursion
//! `o` beyond its ends is found the same way, and the bound is `√(h_max² + o²)`.

use crate::curve::Curve;
use crate::export::number::Num;
use crate::geom::segment::{sort_breaks, Segment};
use glam::DVec3;
use std::fmt;

/// The deepest [`Curve::flatten`] splits a segment: pieces of `2⁻²⁴` of a segment.
pub const MAX_DEPTH: u32 = 24;

/// The most points a flattening returns; a smaller `epsilon` or `tolerance` is an error.
pub const MAX_FLATTEN_POINTS: usize = 1 << 20;

/// The smallest `tolerance`, relative to the curve's size: below it, rounding in `f64`
/// is of the order of the tolerance itself.
pub const MIN_RELATIVE_TOLERANCE: f64 = 1e-10;

/// [`Curve::flatten_tolerance`] tabulates the density over this many intervals per
/// segment, halving each until the density is linear to this accuracy (see
/// [`refine_density`]), or at most this deep.
const DENSITY_INTERVALS: usize = 4;
const DENSITY_ACCURACY: f64 = 0.1;
const DENSITY_MAX_DEPTH: u32 = 12;
const START_MARGIN: f64 = 1.03;

/// One leaf of the recursion of [`Curve::flatten`]: the piece `[t0, t1]` of `segment`,
/// reached after `depth` halvings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leaf {
    /// The segment.
    pub segment: usize,
    /// Where the piece starts, in the segment's `t`.
    pub t0: f64,
    /// Where it ends.
    pub t1: f64,
    /// How many halvings reached it.
    pub depth: u32,
    /// `Q(t0)`.
    pub from: DVec3,
    /// `Q(t1)`.
    pub to: DVec3,
}

/// A flattening refused: its argument (`field`, `"epsilon"` or `"tolerance"`) is not a
/// finite number > 0, or too small for the curve (a tolerance below
/// [`MIN_RELATIVE_TOLERANCE`] of its size, or a polyline of more than
/// [`MAX_FLATTEN_POINTS`] points); `rule` says which, as `"field: rule"` when displayed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FlattenError {
    /// The argument: `"epsilon"` or `"tolerance"`.
    pub field: &'static str,
    /// What it must be.
    pub rule: String,
}

impl fmt::Display for FlattenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.rule)
    }
}

impl std::error::Error for FlattenError {}

fn too_many(field: &'static str) -> FlattenError {
    let rule =
        format!("too small for this curve: the polyline would exceed {MAX_FLATTEN_POINTS} points");
    FlattenError { field, rule }
}

fn positive(field: &'static str, x: f64) -> Result<f64, FlattenError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        let rule = format!("must be a finite number > 0, got {}", Num(x));
        Err(FlattenError { field, rule })
    }
}

impl Curve {
    /// The leaves of the flatness recursion with ratio `1 + epsilon`, in curve order.
    pub fn flatten_tree(&self, epsilon: f64) -> Result<Vec<Leaf>, FlattenError> {
        let eps = positive("epsilon", epsilon)?;
        let tiny = eps * self.size() / 1024.0;
        let mut leaves = Vec::new();
        for (i, seg) in self.segments().iter().enumerate() {
            // An explicit stack, right half pushed first, keeps the leaves in order.
            let mut stack = vec![(seg.bez, 0.0, 1.0, 0u32)];
            while let Some((bez, t0, t1, depth)) = stack.pop() {
                let polygon = bez.polygon_length();
                if depth >= MAX_DEPTH
                    || polygon < (1.0 + eps) * bez.chord_length()
                    || polygon <= tiny
                {
                    if leaves.len() >= MAX_FLATTEN_POINTS {
                        return Err(too_many("epsilon"));
                    }
                    let (from, to) = (bez.p0, bez.p3);
                    leaves.push(Leaf {
                        segment: i,
                        t0,
                        t1,
                        depth,
                        from,
                        to,
                    });
                } else {
                    let (a, b) = bez.split(0.5);
                    let mid = 0.5 * (t0 + t1);
                    stack.push((b, mid, t1, depth + 1));
                    stack.push((a, t0, mid, depth + 1));
                }
            }
        }
        Ok(leaves)
    }

    /// The polyline of [`Curve::flatten_tree`]: the first point, then each leaf's end.
    pub fn flatten(&self, epsilon: f64) -> Result<Vec<DVec3>, FlattenError> {
        let leaves = self.flatten_tree(epsilon)?;
        let mut out = Vec::with_capacity(leaves.len() + 1);
        out.push(self.segments()[0].bez.p0);
        out.extend(leaves.iter().map(|l| l.to));
        Ok(out)
    }

    /// A polyline within `tolerance` (in the points' units) of the curve, with close to the
    /// fewest segments; see the module documentation.
    pub fn flatten_tolerance(&self, tolerance: f64) -> Result<Vec<DVec3>, FlattenError> {
        let tol = positive("tolerance", tolerance)?;
        if tol < MIN_RELATIVE_TOLERANCE * self.size() {
            let rule = format!(
                "must be at least {} of the curve's size ({}), got {}",
                Num(MIN_RELATIVE_TOLERANCE),
                Num(self.size()),
                Num(tol)
            );
            return Err(FlattenError {
                field: "tolerance",
                rule,
            });
        }
        // Wang's formula bounds the chords of equal steps of t from above, cheaply; only when
        // it passes the cap are the estimates needed before the work.
        let wang: f64 = self.segments().iter().map(|seg| wang_count(seg, tol)).sum();
        let mut table = Vec::new();
        if wang >= MAX_FLATTEN_POINTS as f64 {
            let mut total = 0.0;
            for seg in self.segments() {
                density_table(seg, tol, &mut table);
                total += estimate(&table, tol).ceil().max(1.0);
            }
            if total.ceil() >= MAX_FLATTEN_POINTS as f64 {
                return Err(too_many("tolerance"));
            }
        }
        let mut out = vec![self.segments()[0].bez.p0];
        for seg in self.segments() {
            let budget = MAX_FLATTEN_POINTS.saturating_sub(out.len());
            density_table(seg, tol, &mut table);
            segment_polyline(seg, &table, tol, self.dim(), budget, &mut out)?;
        }
        Ok(out)
    }
}

/// Wang's formula: `⌈√(3·2/8 · max |V[i] − 2V[i+1] + V[i+2]| / τ)⌉` chords of equal `t`
/// keep within `τ` (Wang, Kao, Wang, *Curves and surfaces in computer aided geometric
/// design*, 1988).
fn wang_count(seg: &Segment, tol: f64) -> f64 {
    let b = seg.bez;
    let m = (b.p0 - 2.0 * b.p1 + b.p2)
        .length()
        .max((b.p1 - 2.0 * b.p2 + b.p3).length());
    (0.75 * m / tol).sqrt().ceil().max(1.0)
}

/// The density `√(|Q′ × Q″| / |Q′|)` at `t`. At a cusp the speed vanishes and the density
/// peaks like `|t − t₀|^(−½)`, integrable; the speed is floored at 1e-9 of the segment's
/// control polygon so that a sample right at the cusp stays finite.
fn density(seg: &Segment, t: f64) -> f64 {
    let d1 = seg.deriv(t);
    let floor = 1e-9 * seg.bez.polygon_length();
    let speed = d1.length().max(floor);
    if speed == 0.0 {
        return 0.0; // the segment is a point
    }
    (d1.cross(seg.deriv2(t)).length() / speed).sqrt()
}

/// One entry of a density table: at `t`, the density `g` and its integral `cum` from 0.
#[derive(Clone, Copy, Debug)]
struct Node {
    t: f64,
    g: f64,
    cum: f64,
}

/// The density table of a segment: nodes between which the density is close to linear
/// (the midpoint within [`DENSITY_LINEARITY`] of the ends' mean), integrated by trapezoids.
/// Intervals break where the speed is least: near a cusp the density peaks there like
/// `|t − t₀|^(−½)`, which a node at the peak captures and a midpoint can step over.
fn density_table(seg: &Segment, tol: f64, table: &mut Vec<Node>) {
    let chord = (8.0 * tol).sqrt();
    table.clear();
    let mut breaks = [0.0; DENSITY_INTERVALS + 4];
    let mut nb = 0;
    for i in 1..DENSITY_INTERVALS {
        breaks[nb] = i as f64 / DENSITY_INTERVALS as f64;
        nb += 1;
    }
    for r in seg.speed_minima().into_iter().flatten() {
        breaks[nb] = r;
        nb += 1;
    }
    breaks[nb] = 1.0;
    nb += 1;
    let breaks = &mut breaks[..nb];
    sort_breaks(breaks);
    let mut left = Node {
        t: 0.0,
        g: density(seg, 0.0),
        cum: 0.0,
    };
    table.push(left);
    for &b in breaks.iter() {
        if b > left.t {
            let right = (b, density(seg, b));
            left = refine_density(seg, left, right, chord, 0, table);
        }
    }
}

/// Push the nodes of `(left, right]`, halving while the linear model's error in the
/// integral, about `h · |g(mid) − mean|`, exceeds [`DENSITY_ACCURACY`] of one chord
/// (`chord = √(8τ)` in units of the integral): finer than that cannot move a vertex.
fn refine_density(
    seg: &Segment,
    left: Node,
    (tb, gb): (f64, f64),
    chord: f64,
    depth: u32,
    table: &mut Vec<Node>,
) -> Node {
    let tm = 0.5 * (left.t + tb);
    let gm = density(seg, tm);
    let mean = 0.5 * (left.g + gb);
    let h = 0.5 * (tb - left.t);
    if depth < DENSITY_MAX_DEPTH && 2.0 * h * (gm - mean).abs() > DENSITY_ACCURACY * chord {
        let mid = refine_density(seg, left, (tm, gm), chord, depth + 1, table);
        return refine_density(seg, mid, (tb, gb), chord, depth + 1, table);
    }
    let mid = Node {
        t: tm,
        g: gm,
        cum: left.cum + h * 0.5 * (left.g + gm),
    };
    let right = Node {
        t: tb,
        g: gb,
        cum: mid.cum + h * 0.5 * (gm + gb),
    };
    table.push(mid);
    table.push(right);
    right
}

/// The estimated number of chords, `∫ density / √(8τ)` (not rounded: 0 for a straight
/// segment).
fn estimate(table: &[Node], tol: f64) -> f64 {
    let total = table.last().map_or(0.0, |e| e.cum);
    total / (8.0 * tol).sqrt()
}

/// The parameters `0 = t0 < … < tn = 1` at equal steps of the density's integral. Between
/// nodes the density is linear, so the integral is quadratic and inverts in closed form.
fn placement(table: &[Node], n: usize, ts: &mut Vec<f64>) {
    let total = table.last().map_or(0.0, |e| e.cum);
    ts.clear();
    ts.push(0.0);
    let mut i = 0;
    for j in 1..n {
        if total == 0.0 {
            ts.push(j as f64 / n as f64); // a straight segment: equal steps of t
            continue;
        }
        let target = total * j as f64 / n as f64;
        while table[i + 1].cum < target {
            i += 1;
        }
        let (a, b) = (table[i], table[i + 1]);
        // g(s) = a.g + (b.g − a.g) s / h; ∫₀ˢ g = Δ, solved in the stable form.
        let (h, delta) = (b.t - a.t, target - a.cum);
        let k = (b.g - a.g) / (2.0 * h);
        let disc = (a.g * a.g + 4.0 * k * delta).max(0.0);
        let s = 2.0 * delta / (a.g + disc.sqrt());
        let s = if s.is_finite() {
            s.max(0.0).min(h)
        } else {
            h * delta / (b.cum - a.cum)
        };
        ts.push(a.t + s);
    }
    ts.push(1.0);
}

/// The candidate counts tried from the estimate upwards: every count to 64, then steps of
/// about 1 %. The list does not depend on the tolerance, which keeps counts monotone.
fn next_candidate(n: usize) -> usize {
    if n < 64 {
        n + 1
    } else {
        n + n.div_ceil(100)
    }
}

/// The least candidate `≥ n` (see [`next_candidate`]).
fn candidate_at_least(n: usize) -> usize {
    let mut c = 1;
    while c < n {
        c = next_candidate(c);
    }
    c
}

/// Append the polyline of one segment after its first point: the fewest `n`, from the
/// density's estimate upwards, whose placement keeps every chord within `tol`. Taking the
/// least passing `n` makes the count monotone: a placement that passes at one tolerance
/// passes at every larger one, and the estimate only grows as the tolerance shrinks. The
/// count starts at one chord: a straight segment (estimate 0) is its own chord, and where
/// the estimate is below 2 the single chord is tried first (one check of its bound).
fn segment_polyline(
    seg: &Segment,
    table: &[Node],
    tol: f64,
    dim: usize,
    budget: usize,
    out: &mut Vec<DVec3>,
) -> Result<(), FlattenError> {
    // Start a little above the estimate: the κL²/8 model is asymptotic, and a first try
    // that passes saves a second pass over the segment.
    let first = (estimate(table, tol) * START_MARGIN).ceil().max(1.0);
    if first.is_nan() || first > budget as f64 {
        return Err(too_many("tolerance")); // also where the estimate is not finite
    }
    let mut n = if first <= 2.0 {
        1
    } else {
        candidate_at_least(first as usize)
    };
    let mut ts = Vec::with_capacity(n + 1);
    let start = out.len();
    let at = |t: f64| {
        let p = if t == 0.0 {
            seg.bez.p0
        } else if t == 1.0 {
            seg.bez.p3
        } else {
            seg.eval(t)
        };
        (t, p, seg.deriv(t))
    };
    loop {
        placement(table, n, &mut ts);
        let mut prev = at(0.0);
        let mut pass = true;
        for &t in &ts[1..] {
            let next = at(t);
            if chord_error(prev, next, dim, tol) > tol {
                pass = false;
                break;
            }
            out.push(next.1);
            prev = next;
        }
        if pass {
            return Ok(());
        }
        out.truncate(start);
        n = next_candidate(n);
        if n > budget {
            return Err(too_many("tolerance"));
        }
    }
}

/// An upper bound of the distance between the piece `(t, Q(t), Q′(t))` → `(…)` of a
/// cubic and the chord joining its ends.
fn chord_error(
    (t0, q0, d0): (f64, DVec3, DVec3),
    (t1, q3, d1): (f64, DVec3, DVec3),
    dim: usize,
    tol: f64,
) -> f64 {
    let third = (t1 - t0) / 3.0;
    let (q1, q2) = (q0 + third * d0, q3 - third * d1);
    let chord = q3 - q0;
    let len = chord.length();
    if len <= f64::MIN_POSITIVE {
        return q0.distance(q1).max(q0.distance(q2));
    }
    let e = chord / len;
    let (u1, u2) = (q1 - q0, q2 - q0);
    let (a, b) = if dim == 2 {
        let n = DVec3::new(-e.y, e.x, 0.0);
        (u1.dot(n), u2.dot(n))
    } else {
        ((u1 - u1.dot(e) * e).length(), (u2 - u2.dot(e) * e).length())
    };
    // Along the chord: w(s) from 0 to len with inner points u1·e, u2·e; within [0, len]
    // when they are (the convex hull), and then the distance is the offset alone.
    let (w1, w2) = (u1.dot(e), u2.dot(e));
    let inside = (0.0..=len).contains(&w1) && (0.0..=len).contains(&w2);
    // 3(1 − s)s[(1 − s)a + s b] never exceeds ¾ max(|a|, |b|): often that settles it.
    let quick = 0.75 * a.abs().max(b.abs());
    if inside && quick <= tol {
        return quick;
    }
    let h = max_abs_cubic([0.0, a, b, 0.0]);
    let (lo, hi) = extremes_cubic([0.0, w1, w2, len]);
    let over = (-lo).max(hi - len).max(0.0);
    if over > 0.0 {
        (h * h + over * over).sqrt()
    } else {
        h
    }
}

/// The cubic Bernstein polynomial with coefficients `c` at `s`.
fn bernstein(c: [f64; 4], s: f64) -> f64 {
    let r = 1.0 - s;
    r * r * r * c[0] + 3.0 * r * r * s * c[1] + 3.0 * r * s * s * c[2] + s * s * s * c[3]
}

/// The roots in `(0, 1)` of the derivative of the Bernstein cubic `c`.
fn critical_points(c: [f64; 4]) -> [Option<f64>; 2] {
    // p′(s)/3 = A s² + B s + C with the differences of the coefficients.
    let (d0, d1, d2) = (c[1] - c[0], c[2] - c[1], c[3] - c[2]);
    let (qa, qb, qc) = (d0 - 2.0 * d1 + d2, 2.0 * (d1 - d0), d0);
    let inside = |s: f64| (s > 0.0 && s < 1.0).then_some(s);
    if qa.abs() <= 1e-12 * (qb.abs() + qc.abs()) {
        return [if qb != 0.0 { inside(-qc / qb) } else { None }, None];
    }
    let disc = qb * qb - 4.0 * qa * qc;
    if disc < 0.0 {
        return [None, None];
    }
    // The stable form of the quadratic formula.
    let q = -0.5 * (qb + qb.signum() * disc.sqrt());
    let r1 = q / qa;
    let r2 = if q != 0.0 { qc / q } else { r1 };
    [inside(r1), inside(r2)]
}

/// `max |p(s)|` over `[0, 1]` of the Bernstein cubic `c`.
fn max_abs_cubic(c: [f64; 4]) -> f64 {
    critical_points(c)
        .iter()
        .flatten()
        .map(|&s| bernstein(c, s).abs())
        .fold(c[0].abs().max(c[3].abs()), f64::max)
}

/// `(min, max)` of the Bernstein cubic `c` over `[0, 1]`.
pub(crate) fn extremes_cubic(c: [f64; 4]) -> (f64, f64) {
    let ends = (c[0].min(c[3]), c[0].max(c[3]));
    critical_points(c)
        .iter()
        .flatten()
        .fold(ends, |(lo, hi), &s| {
            let v = bernstein(c, s);
            (lo.min(v), hi.max(v))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_extremes_match_dense_sampling() {
        for c in [
            [0.0, 3.0, -2.0, 0.0],
            [0.0, 1.0, 1.0, 0.0],
            [1.0, -4.0, 5.0, 2.0],
            [0.0, 0.0, 0.0, 0.0],
        ] {
            let dense = (0..=100_000).map(|k| bernstein(c, k as f64 / 1e5));
            let (lo, hi) = dense.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(v), h.max(v))
            });
            let (elo, ehi) = extremes_cubic(c);
            assert!((lo - elo).abs() < 1e-9 && (hi - ehi).abs() < 1e-9, "{c:?}");
            assert!((max_abs_cubic(c) - lo.abs().max(hi.abs())).abs() < 1e-9);
        }
    }

    #[test]
    fn parabola_chord_error_is_exact() {
        // The piece of y = x² over [−1, 1] strays 1 from its chord y = 1.
        let q = |t: f64| {
            (
                DVec3::new(2.0 * t - 1.0, (2.0 * t - 1.0).powi(2), 0.0),
                DVec3::new(2.0, 4.0 * (2.0 * t - 1.0), 0.0),
            )
        };
        let (p0, d0) = q(0.0);
        let (p1, d1) = q(1.0);
        let e = chord_error((0.0, p0, d0), (1.0, p1, d1), 2, 0.0);
        assert!((e - 1.0).abs() < 1e-15, "{e}");
    }
}
