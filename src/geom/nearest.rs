//! The nearest point of a curve to a point, exact by construction.
//!
//! On one cubic segment with Bézier points `V0 … V3`, the squared distance
//! `d²(t) = |Q(t) − p|²` is least at `t = 0`, at `t = 1`, or at a root of its half-derivative
//!
//! `f(t) = (Q(t) − p) · Q′(t)`, a quintic.
//!
//! With `A_i = V_i − p` and `D_j = V_{j+1} − V_j`, `Q − p = Σ B³_i A_i` and
//! `Q′ = 3 Σ B²_j D_j` (`Bⁿ_k` the Bernstein polynomials), so `f = 3 Σ_{i,j} B³_i B²_j A_i·D_j`;
//! and since `B³_i B²_j = C(3,i) C(2,j) / C(5,i+j) · B⁵_{i+j}` (the product of Bernstein
//! polynomials: Farouki & Rajan, *Algorithms for polynomials in Bernstein form*, 1988), `f` is
//! the Bernstein quintic `Σ c_k B⁵_k` with `c_k = 3 Σ_{i+j=k} C(3,i) C(2,j) / C(5,k) · A_i·D_j`:
//!
//! ```text
//! c0 = 3 A0·D0                          c3 = (9 A1·D2 + 18 A2·D1 + 3 A3·D0) / 10
//! c1 = (6 A0·D1 + 9 A1·D0) / 5          c4 = (9 A2·D2 + 6 A3·D1) / 5
//! c2 = (3 A0·D2 + 18 A1·D1 + 9 A2·D0) / 10    c5 = 3 A3·D2
//! ```
//!
//! **Root isolation** by subdivision (Lane & Riesenfeld, *Bounds on a polynomial*, 1981): by
//! the variation-diminishing property a Bernstein polynomial has at most as many roots in
//! `(a, b)` as its coefficients over `[a, b]` have sign changes, and the same parity. So an
//! interval whose coefficients keep their sign holds no root and one with a single sign
//! change holds exactly one; any other is halved, its coefficients split by de Casteljau's
//! algorithm. A single root where `f` turns from − to + (a minimum of `d²`) is polished by
//! Newton's method, kept inside its bracket by bisection; one where `f` turns from + to −
//! (a maximum) is passed over. An interval narrower than [`WIDTH`] that still changes sign
//! more than once (a multiple root, where `d²` is flat) gives its midpoint, and a split point
//! where `f` is exactly 0 is itself a root. The distance at every root found and at both ends
//! is evaluated, and the least kept: no minimum is sampled for, so none is missed.
//!
//! **Scale.** The `A_i` are scaled by a power of two (exactly) to `max |A_i|∞ ∈ [1, 2)`, so no
//! product overflows or underflows for any finite `p` (the curve's coordinates are within
//! ±1e100), and the distance is scaled back at the end.
//!
//! **Accuracy.** Write `S = max_i |V_i − p|` (so `|Q − p| ≤ S` and `|Q′| ≤ 3 max|D_j| ≤ 6S`
//! everywhere on the segment, and `|f| ≤ 6S²`) and `d_min` for the least distance.
//!
//! * In exact arithmetic every local minimum of `d²` inside `(0, 1)` is within `W = 2⁻⁴⁶`
//!   in `t` of a candidate (a polished root, a split point, or the midpoint of a narrowest
//!   interval), and `|(d²)′| = 2|f| ≤ 12 S²`, so some candidate's `d²` is within
//!   `12 S² W < 2⁻⁴² S²` of the least.
//! * In floating point the algorithm sees, in place of `f`, the piecewise quintic `g` of the
//!   computed coefficients (continuous: halves share their split value). Each coefficient is
//!   within `e` of the exact one, `e ≤ 1500 ε · S² < 2⁻⁴¹ S²`: about 120 ε from forming the
//!   coefficients (dot products of scaled vectors), and at most 5 roundings of numbers up to
//!   `6S²` per halving over at most 46 halvings (the averages themselves only mix earlier
//!   errors, never grow them). So `|g − f| ≤ e`, and `G = d²(0) + 2∫g` is within `2e` of
//!   `d²` on all of `[0, 1]`. The candidates hold `G`'s least value (the exact argument
//!   applied to `g`), at `t_g` say, so `d²(t_g) ≤ G(t_g) + 2e ≤ G(t*) + 2e ≤ d_min² + 4e`.
//!
//! Together, with the rounding of the final evaluation (a few ε S²), the returned distance
//! `d` satisfies
//!
//! `d² ≤ d_min² + NEAREST_ACCURACY · S²`, `NEAREST_ACCURACY = 2⁻³⁸ ≈ 3.6e-12`,
//!
//! that is `d − d_min ≤ 2⁻³⁸ S² / (d + d_min)`: for a point off the curve about
//! `2e-12 · S²/d_min`, and at most `2⁻¹⁹ S ≈ 1.9e-6 S` for one on it (where `f` is flattest,
//! at a cusp, its sign is least sure). Measured on 20,000 random cubics with a point near
//! each and one on each, against the golden-section reference: `(d² − d_min²)/S²` at most
//! 7e-16, and `d/S` at most 5e-15 for the points on the curve.

use crate::geom::cubic::CubicBez;
use crate::geom::scale::{exponent, ldexp, ldexp3};
use glam::DVec3;

/// The narrowest interval of `t` the root isolation halves.
pub const WIDTH: f64 = 1.0 / (1u64 << 46) as f64;

/// The most intervals the root isolation examines. In exact arithmetic it never needs so
/// many: only intervals near one of the quintic's at most five roots keep more than one sign
/// change as they shrink, a few a root at each of at most 46 levels. The cap bounds the
/// work where rounding alone makes signs change (`f` within rounding of 0 over a stretch,
/// where `d²` is flat to rounding): past it, such intervals give their midpoints.
pub const MAX_INTERVALS: usize = 1024;

/// The bound on [`nearest_on_cubic`]'s squared distance, relative to `S²` (module docs).
pub const NEAREST_ACCURACY: f64 = 1.0 / (1u64 << 38) as f64;

/// The scaled problem: the control points relative to `p`, their differences, and `f`'s
/// Bernstein coefficients.
struct Scaled {
    a: [DVec3; 4],
    d: [DVec3; 3],
}

impl Scaled {
    /// `Q(t) − p`, by de Casteljau (exact at the ends).
    fn offset(&self, t: f64) -> DVec3 {
        let a = self.a;
        if t == 1.0 {
            return a[3];
        }
        let l1 = [a[0].lerp(a[1], t), a[1].lerp(a[2], t), a[2].lerp(a[3], t)];
        let l2 = [l1[0].lerp(l1[1], t), l1[1].lerp(l1[2], t)];
        l2[0].lerp(l2[1], t)
    }

    /// `f`'s Bernstein coefficients over `[0, 1]` (module docs).
    fn coefficients(&self) -> [f64; 6] {
        let [a0, a1, a2, a3] = self.a;
        let [d0, d1, d2] = self.d;
        [
            3.0 * a0.dot(d0),
            (6.0 * a0.dot(d1) + 9.0 * a1.dot(d0)) / 5.0,
            (3.0 * a0.dot(d2) + 18.0 * a1.dot(d1) + 9.0 * a2.dot(d0)) / 10.0,
            (9.0 * a1.dot(d2) + 18.0 * a2.dot(d1) + 3.0 * a3.dot(d0)) / 10.0,
            (9.0 * a2.dot(d2) + 6.0 * a3.dot(d1)) / 5.0,
            3.0 * a3.dot(d2),
        ]
    }
}

/// The quintic with Bernstein coefficients `c` over `[0, 1]` at `s` (de Casteljau), and its
/// derivative in `s`.
fn quintic(c: &[f64; 6], s: f64) -> (f64, f64) {
    let mut w = *c;
    for n in (2..=5).rev() {
        for j in 0..n {
            w[j] += s * (w[j + 1] - w[j]);
        }
    }
    (w[0] + s * (w[1] - w[0]), 5.0 * (w[1] - w[0]))
}

/// The root in `(0, 1)` of the quintic `c`, whose coefficients change sign once, from −
/// (or 0 followed by −) to +: Newton's method from the secant, bisection whenever a step
/// would leave the bracket, until a step or the bracket is below ε (an ulp of 1). `c` itself, not the cubic, is evaluated, so the signs agree with
/// the ones that isolated the root: a root at an end of the interval (where `c0` or `c5`
/// is 0) cannot capture the iteration.
///
/// Its own loop rather than [`crate::geom::numeric::solve_increasing`]: that solver
/// measured the nearest point 1.5× slower (`cargo bench --bench core`), where this loop's
/// end on a converged step, before the bracket's test, saves iterations.
fn polish(c: &[f64; 6]) -> f64 {
    // The secant of the ends' values, kept off the ends (where a root of the interval's end
    // may sit): a start one or two Newton steps nearer than the middle.
    let secant = c[0] / (c[0] - c[5]);
    let s0 = if secant.is_finite() {
        secant.max(0.125).min(0.875)
    } else {
        0.5
    };
    let (mut lo, mut hi, mut s) = (0.0, 1.0, s0);
    for _ in 0..100 {
        let (f, fp) = quintic(c, s);
        if f < 0.0 {
            lo = s;
        } else if f > 0.0 {
            hi = s;
        } else {
            return s;
        }
        let step = f / fp;
        if fp > 0.0 && step.abs() <= f64::EPSILON {
            // Converged: the step is below an ulp of 1.
            return (s - step).max(0.0).min(1.0);
        }
        s = if fp > 0.0 && s - step > lo && s - step < hi {
            s - step
        } else {
            0.5 * (lo + hi)
        };
        if hi - lo <= f64::EPSILON {
            return s;
        }
    }
    s
}

/// The number of sign changes of `c`, zeros skipped, and the sign of its first non-zero
/// coefficient (0 when all are zero).
fn sign_changes(c: &[f64; 6]) -> (u32, f64) {
    let (mut n, mut prev, mut first) = (0, 0.0f64, 0.0);
    for &x in c {
        if x != 0.0 {
            if prev != 0.0 && (x < 0.0) != (prev < 0.0) {
                n += 1;
            }
            if first == 0.0 {
                first = x;
            }
            prev = x;
        }
    }
    (n, first)
}

/// The halves of a Bernstein quintic over `[0, ½]` and `[½, 1]` (de Casteljau at ½; the
/// halvings of coefficients at most `2S²` in size are exact but for the rounding of sums).
fn halve(c: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
    let mut w = *c;
    let (mut left, mut right) = ([0.0; 6], [0.0; 6]);
    for k in 0..6 {
        left[k] = w[0];
        right[5 - k] = w[5 - k];
        for j in 0..5 - k {
            w[j] = 0.5 * (w[j] + w[j + 1]);
        }
    }
    (left, right)
}

/// The `t` of the point of `bez` nearest to `p`, and its distance, within the bound of the
/// module documentation. `p` must be finite (else the distance is NaN or ∞, at `t = 0`).
pub fn nearest_on_cubic(bez: &CubicBez, p: DVec3) -> (f64, f64) {
    if !p.is_finite() {
        return (0.0, if p.is_nan() { f64::NAN } else { f64::INFINITY });
    }
    let raw = bez.to_array().map(|v| v - p);
    let s = raw
        .iter()
        .map(|a| a.abs().max_element())
        .fold(0.0, f64::max);
    if s == 0.0 {
        return (0.0, 0.0);
    }
    let e = exponent(s);
    let a = raw.map(|v| ldexp3(v, -e));
    // The differences from the points themselves: where p is far, `a` has lost their detail.
    let [v0, v1, v2, v3] = bez.to_array();
    let scaled = Scaled {
        a,
        d: [v1 - v0, v2 - v1, v3 - v2].map(|v| ldexp3(v, -e)),
    };
    let mut best = (0.0, a[0].length_squared());
    let mut consider = |t: f64| {
        let d2 = scaled.offset(t).length_squared();
        if d2 < best.1 {
            best = (t, d2);
        }
    };
    consider(1.0);
    // Depth-first over the halvings, right halves waiting on a stack: at most one a level.
    let mut stack = [([0.0; 6], 0.0, 0.0); 64];
    stack[0] = (scaled.coefficients(), 0.0, 1.0);
    let (mut top, mut examined) = (1, 0);
    while top > 0 {
        top -= 1;
        examined += 1;
        let (c, lo, hi) = stack[top];
        let (changes, first) = sign_changes(&c);
        match changes {
            0 if first == 0.0 => consider(lo), // f ≡ 0: d² is constant here
            0 => {}
            1 if first < 0.0 => consider(lo + (hi - lo) * polish(&c)),
            1 => {} // a maximum of d²
            _ if hi - lo <= WIDTH || top + 2 > stack.len() || examined >= MAX_INTERVALS => {
                consider(0.5 * (lo + hi))
            }
            _ => {
                let (l, r) = halve(&c);
                let mid = 0.5 * (lo + hi);
                if l[5] == 0.0 {
                    consider(mid);
                }
                stack[top] = (r, mid, hi);
                stack[top + 1] = (l, lo, mid);
                top += 2;
            }
        }
    }
    (best.0, ldexp(best.1.sqrt(), e))
}

#[cfg(test)]
mod tests {
    use crate::geom::cubic::CubicBez;
    use crate::{Curve, CurveSpec, Kind};
    use glam::DVec3;

    /// The bound tested, as stated on [`crate::Curve::nearest`]: `d² ≤ d_min² + ACC·S²`.
    const ACC: f64 = super::NEAREST_ACCURACY;

    fn bezier(p: [[f64; 2]; 4]) -> Curve {
        Curve::new(&CurveSpec::from_2d(Kind::Bezier, &p)).unwrap()
    }

    fn v2(x: f64, y: f64) -> DVec3 {
        DVec3::new(x, y, 0.0)
    }

    /// An upper bound of the least distance from `p` to `bez`, close to it: the least of
    /// 1,001 samples, each sampled local minimum refined by golden-section search on `d²`
    /// over its two neighbouring intervals. Every value it returns is the distance of a point
    /// of the curve, so it can never be below the true least distance.
    fn reference(bez: &CubicBez, p: DVec3) -> f64 {
        let n = 1000;
        let d2 = |t: f64| bez.eval(t).distance_squared(p);
        let s: Vec<f64> = (0..=n).map(|k| d2(k as f64 / n as f64)).collect();
        let mut best = s.iter().copied().fold(f64::INFINITY, f64::min);
        for k in 0..=n {
            let left = if k == 0 { f64::INFINITY } else { s[k - 1] };
            let right = if k == n { f64::INFINITY } else { s[k + 1] };
            // The first sample of a plateau only (a point-like curve is one plateau).
            if s[k] >= left || s[k] > right {
                continue;
            }
            let g = 0.5 * (5f64.sqrt() - 1.0);
            let (mut a, mut b) = (
                k.saturating_sub(1) as f64 / n as f64,
                (k + 1).min(n) as f64 / n as f64,
            );
            for _ in 0..80 {
                let (x1, x2) = (b - g * (b - a), a + g * (b - a));
                if d2(x1) < d2(x2) {
                    b = x2;
                } else {
                    a = x1;
                }
            }
            best = best.min(d2(0.5 * (a + b)));
        }
        best.sqrt()
    }

    /// `S`: the farthest Bézier control point of `bez` from `p`.
    fn reach(bez: &CubicBez, p: DVec3) -> f64 {
        bez.to_array()
            .iter()
            .map(|v| v.distance(p))
            .fold(0.0, f64::max)
    }

    /// `nearest` on a one-segment curve: the returned `u` gives the returned distance, and
    /// no curve point the reference finds beats it by more than the bound.
    #[track_caller]
    fn check(c: &Curve, p: DVec3) -> (f64, f64) {
        let bez = c.segments()[0].bez;
        let (u, d) = c.nearest(p);
        let at = c.point_at(u).distance(p);
        let s = reach(&bez, p);
        // `point_at` evaluates the power form, whose rounding is relative to the
        // coordinates (at most |p| + S), a few ulps of them.
        assert!(
            (at - d).abs() <= 16.0 * f64::EPSILON * (s + p.length()),
            "Q(u) is {at}, not {d}"
        );
        // The reference evaluates the curve in absolute coordinates: its distances carry
        // the rounding of coordinates of size |p| + S, which `nearest` (relative to p) does not.
        let r = reference(&bez, p) + 8.0 * f64::EPSILON * (p.length() + s);
        assert!(
            d * d <= r * r + ACC * s * s,
            "{p} on {bez:?}: nearest {d} (u {u}), reference {r}"
        );
        (u, d)
    }

    /// The two misses reported, against the least distance from the roots of the quintic
    /// found in 40-digit arithmetic (sympy's `nroots` on the exact rational control points).
    #[test]
    fn the_reported_misses_are_found() {
        let cases = [
            (
                [[0.0, 0.0], [0.0, 0.0], [50.0, 70.0], [100.0, 100.0]],
                v2(0.1, 0.15),
                0.026_584_621_915_475_87,
                0.006_249_246_886_865_606,
            ),
            (
                [
                    [0.0, 0.0],
                    [200.0 / 3.0, 200.0 / 3.0],
                    [205.0 / 3.0, 200.0 / 3.0],
                    [5.0, 0.0],
                ],
                v2(51.0, 49.0),
                0.564_058_969_037_980_6,
                0.291_543_732_584_913_7,
            ),
        ];
        for (pts, p, u_exact, d_exact) in cases {
            let c = bezier(pts);
            let (u, d) = check(&c, p);
            let s = reach(&c.segments()[0].bez, p);
            // The f64 control points are within 0.5 ulp(67) = 7.1e-15 of the rational ones,
            // which moves the least distance by as much.
            assert!(d >= d_exact - 7.1e-15, "{d} below {d_exact}");
            assert!(d * d <= d_exact * d_exact + ACC * s * s, "{d} vs {d_exact}");
            // A simple minimum: d² − d_min² ≈ f′(t*) δt² with f′ = |Q′|² + (Q − p)·Q″, so the
            // bound on d² bounds δt (measured: 1e-16).
            let (q, d1, d2) = (c.point_at(u) - p, c.deriv(u), c.deriv2(u));
            let fp = d1.length_squared() + q.dot(d2);
            assert!(
                (u - u_exact).abs() <= s * (ACC / fp).sqrt(),
                "{u} vs {u_exact}"
            );
        }
    }

    /// `S` for a point on the curve is at most the control polygon's box diagonal.
    #[test]
    fn points_on_the_curve_are_at_distance_zero_within_the_bound() {
        let curves = [
            bezier([[0.0, 0.0], [0.0, 0.0], [50.0, 70.0], [100.0, 100.0]]),
            bezier([
                [0.0, 0.0],
                [200.0 / 3.0, 200.0 / 3.0],
                [205.0 / 3.0, 200.0 / 3.0],
                [5.0, 0.0],
            ]),
            bezier([[0.0, 0.0], [100.0, 100.0], [0.0, 100.0], [100.0, 0.0]]), // cusp
        ];
        for (c, n) in curves.iter().zip([100_000, 100_000, 20_000]) {
            // S ≤ size for a point on the curve; the points are rounded to coordinates ≤ 142.
            let bound = ACC.sqrt() * c.size() + 8.0 * f64::EPSILON * 142.0;
            let mut worst = 0.0f64;
            for k in 0..=n {
                let p = c.point_at(k as f64 / n as f64);
                let (_, d) = c.nearest(p);
                worst = worst.max(d);
            }
            assert!(worst <= bound, "{worst:e} > {bound:e}");
        }
    }

    #[test]
    fn catmull_rom_with_zero_speed_at_the_keys() {
        let mut s = CurveSpec::from_2d(
            Kind::CatmullRom,
            &[[0.0, 0.0], [100.0, 30.0], [140.0, 120.0], [20.0, 90.0]],
        );
        s.tension = Some(1.0);
        let c = Curve::new(&s).unwrap();
        let n = 20_000;
        let mut worst = 0.0f64;
        for k in 0..=n {
            let p = c.point_at(k as f64 / n as f64);
            worst = worst.max(c.nearest(p).1);
        }
        assert!(worst <= ACC.sqrt() * c.size(), "{worst:e}");
        for i in 0..c.segment_count() {
            let one = Curve::from_segments(Kind::Bezier, 2, false, vec![c.segments()[i]]);
            for k in 0..40 {
                let a = k as f64 * 0.61;
                check(
                    &one,
                    c.point_at((i as f64 + 0.37) / 3.0) + 3.0 * v2(a.cos(), a.sin()),
                );
            }
        }
    }

    /// Cubics where sampling and Newton's method go wrong: cusps, loops, zero-speed ends
    /// (repeated control points), a point where speed and acceleration both vanish, curves
    /// that double back on a line, nearly straight, nearly a point; in 2D and 3D.
    fn adversarial() -> Vec<CubicBez> {
        let sets: [[[f64; 3]; 4]; 13] = [
            [
                [0.0, 0.0, 0.0],
                [100.0, 100.0, 0.0],
                [0.0, 100.0, 0.0],
                [100.0, 0.0, 0.0],
            ], // cusp
            [
                [0.0, 0.0, 0.0],
                [150.0, 100.0, 0.0],
                [-50.0, 100.0, 0.0],
                [100.0, 0.0, 0.0],
            ], // loop
            [
                [0.0, 0.0, 0.0],
                [40.0, 60.0, 0.0],
                [60.0, 60.0, 0.0],
                [0.0, 0.0, 0.0],
            ], // closed loop
            [
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [100.0, 100.0, 0.0],
                [100.0, 100.0, 0.0],
            ], // zero end speeds
            [
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [100.0, 40.0, 0.0],
            ], // t³
            // (t − ½)³ along a line: speed and acceleration vanish at t = ½.
            [
                [-12.5, -12.5, 0.0],
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [12.5, 12.5, 0.0],
            ],
            [
                [0.0, 0.0, 0.0],
                [100.0, 0.0, 0.0],
                [-50.0, 0.0, 0.0],
                [50.0, 0.0, 0.0],
            ], // doubles back
            [
                [0.0, 0.0, 0.0],
                [100.0, 0.0, 0.0],
                [100.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
            ], // there and back
            [
                [0.0, 0.0, 0.0],
                [33.0, 1e-3, 0.0],
                [66.0, -1e-3, 0.0],
                [100.0, 0.0, 0.0],
            ], // nearly straight
            [
                [5.0, 5.0, 0.0],
                [5.0 + 1e-9, 5.0, 0.0],
                [5.0, 5.0 + 1e-9, 0.0],
                [5.0, 5.0, 0.0],
            ], // nearly a point
            [
                [7.0, -3.0, 0.0],
                [7.0, -3.0, 0.0],
                [7.0, -3.0, 0.0],
                [7.0, -3.0, 0.0],
            ], // a point
            [
                [0.0, 0.0, 0.0],
                [100.0, 0.0, 50.0],
                [0.0, 100.0, -50.0],
                [100.0, 100.0, 0.0],
            ], // 3D
            [
                [0.0, 0.0, 0.0],
                [60.0, 0.0, 0.0],
                [100.0, 40.0, 0.0],
                [100.0, 100.0, 0.0],
            ], // a quarter turn
        ];
        sets.iter()
            .map(|s| CubicBez::from_array(s.map(DVec3::from_array)))
            .collect()
    }

    fn one(bez: CubicBez) -> Curve {
        let seg = crate::Segment::new(crate::Basis::Bezier, bez.to_array());
        Curve::from_segments(Kind::Bezier, 3, false, vec![seg])
    }

    #[test]
    fn adversarial_cubics_agree_with_the_reference() {
        for bez in adversarial() {
            let c = one(bez);
            let (lo, hi) = bez
                .to_array()
                .iter()
                .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(*p), hi.max(*p))
                });
            let pad = (hi - lo).max(DVec3::splat(1.0)) * 0.3;
            let n = 10;
            for i in 0..=n {
                for j in 0..=n {
                    let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
                    let z = if bez.p1.z != 0.0 { (x - y) * 40.0 } else { 0.0 };
                    let p = (lo - pad) + (hi - lo + 2.0 * pad) * DVec3::new(x, y, 0.0);
                    check(&c, p + DVec3::new(0.0, 0.0, z));
                }
            }
            // On the curve, and just off it (a point's own offset along the normal).
            for k in 0..=100 {
                let t = k as f64 / 100.0;
                let q = bez.eval(t);
                let (_, d) = check(&c, q);
                // q itself is the curve point rounded to coordinates of size |q|.
                let bound = ACC.sqrt() * reach(&bez, q) + 8.0 * f64::EPSILON * q.length();
                assert!(d <= bound, "{d:e} on the curve");
                check(&c, q + DVec3::new(0.3, -0.2, 0.1));
            }
        }
    }

    /// Scaling by a power of two is exact, and so is the problem: the same distance scaled,
    /// from 1e-300 to 1e100 coordinates, and for any finite point (no overflow).
    #[test]
    fn any_finite_point_at_any_scale() {
        let bez = adversarial()[1];
        let base = one(bez);
        let p = DVec3::new(30.0, 40.0, 0.0);
        let (u, d) = base.nearest(p);
        for k in [-996, -500, -100, 100, 300] {
            let f = 2f64.powi(k);
            let scaled = CubicBez::from_array(bez.to_array().map(|v| v * f));
            let (us, ds) = one(scaled).nearest(p * f);
            assert_eq!((us, ds), (u, d * f), "2^{k}");
        }
        // A point far beyond the curve's coordinates: the distance is all of it.
        let c = bezier([[0.0, 0.0], [0.0, 0.0], [50.0, 70.0], [100.0, 100.0]]);
        for p in [
            v2(7.4, -1e308),
            v2(1e308, 1e308),
            v2(-1e308, 1e308),
            v2(1e200, -3.0),
        ] {
            let (u, d) = c.nearest(p);
            let at = crate::geom::scale::length(c.point_at(u) - p);
            let far = crate::geom::scale::length(p);
            assert!(
                d.is_finite() && (d - at).abs() <= 4.0 * f64::EPSILON * d,
                "{p}: {d}"
            );
            // Every curve point is within 142 of the origin, so the distance is |p| ± 142.
            assert!(
                (d - far).abs() <= 142.0 + 4.0 * f64::EPSILON * far,
                "{p}: {d} vs {far}"
            );
        }
        let (_, d) = c.nearest(v2(1e-310, 5e-324));
        assert_eq!(d, 0.0);
        assert!(c.nearest(v2(f64::INFINITY, 0.0)).1.is_infinite());
        assert!(c.nearest(v2(f64::NAN, 0.0)).1.is_nan());
    }
}
