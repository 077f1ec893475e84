//! One spline segment in the basis-matrix form `Q(t) = T · M · G`.

use crate::geom::basis::{Basis, Matrix4};
use crate::geom::cubic::CubicBez;
use crate::geom::numeric::{solve_increasing, Tolerance};
use glam::DVec3;

/// A segment `Q(t) = T · M · G`, `t ∈ [0, 1]`.
///
/// The product `C = M · G` is formed once at construction, so evaluation is Horner's rule
/// on `Q(t) = ((C0 t + C1) t + C2) t + C3`. The equivalent Bézier control points
/// `V = M_bezier⁻¹ · M · G` are kept beside it for de Casteljau, splitting and flattening;
/// they are formed from `G` directly by exact rational weights, so interpolating kinds put
/// `V0` and `V3` exactly on their keys.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// `M · G`: the coefficients of `t³, t², t, 1`.
    pub coeffs: [DVec3; 4],
    /// The same cubic as Bézier control points.
    pub bez: CubicBez,
    /// The basis `M` it was made with: for a kind whose segments differ (non-uniform
    /// Catmull-Rom is Hermite's with its own tangents), this segment's.
    pub basis: Basis,
    /// The geometry rows `G`, as the basis names them.
    pub g: [DVec3; 4],
}

#[inline]
fn apply(m: &Matrix4, g: &[DVec3; 4]) -> [DVec3; 4] {
    let row = |r: &[f64; 4]| r[0] * g[0] + r[1] * g[1] + r[2] * g[2] + r[3] * g[3];
    [row(&m[0]), row(&m[1]), row(&m[2]), row(&m[3])]
}

impl Segment {
    /// The segment of `basis` over the geometry rows `g`.
    pub fn new(basis: Basis, g: [DVec3; 4]) -> Self {
        let bez = apply(&basis.to_bezier_matrix(), &g);
        Segment {
            coeffs: apply(&basis.matrix(), &g),
            bez: CubicBez::from_array(bez),
            basis,
            g,
        }
    }

    /// `Q(t)`; `t = 1` returns the exact end point.
    #[inline]
    pub fn eval(&self, t: f64) -> DVec3 {
        if t == 1.0 {
            return self.bez.p3;
        }
        let [a, b, c, d] = self.coeffs;
        ((a * t + b) * t + c) * t + d
    }

    /// `dQ/dt = 3 C0 t² + 2 C1 t + C2`.
    #[inline]
    pub fn deriv(&self, t: f64) -> DVec3 {
        let [a, b, c, _] = self.coeffs;
        (3.0 * a * t + 2.0 * b) * t + c
    }

    /// Where the speed `|Q′|` is least inside `(0, 1)`: the roots of
    /// `½ d|Q′|²/dt = Q′ · Q″`, a cubic, where it turns from negative to positive. Near a
    /// cusp, arc length and flattening densities change fastest there.
    pub fn speed_minima(&self) -> [Option<f64>; 2] {
        let [a, b, c, _] = self.coeffs;
        // (3a t² + 2b t + c) · (6a t + 2b)
        let k = [
            18.0 * a.dot(a),
            18.0 * a.dot(b),
            4.0 * b.dot(b) + 6.0 * a.dot(c),
            2.0 * b.dot(c),
        ];
        let f = |t: f64| ((k[0] * t + k[1]) * t + k[2]) * t + k[3];
        let df = |t: f64| (3.0 * k[0] * t + 2.0 * k[1]) * t + k[2];
        let mut roots = [None; 2];
        let mut found = 0;
        // |Q′|², a quartic, has at most two minima; each is a sign change on this grid
        // unless a minimum and the maximum share a cell, where the speed barely varies.
        const GRID: usize = 16;
        let mut prev = (0.0, f(0.0));
        for i in 1..=GRID {
            let t = i as f64 / GRID as f64;
            let next = (t, f(t));
            if found < 2 && prev.1 < 0.0 && next.1 >= 0.0 {
                // Newton's method from the secant, kept in the bracket.
                let (lo, hi) = (prev.0, next.0);
                let r0 = lo - prev.1 * (hi - lo) / (next.1 - prev.1);
                let tol = Tolerance {
                    value: 0.0,
                    step_error: 0.0,
                    step: 1e-16,
                    width: 1e-16,
                    iterations: 30,
                };
                let (r, _) = solve_increasing(f, df, |_| f64::INFINITY, r0, (lo, hi), &tol);
                roots[found] = Some(r);
                found += 1;
            }
            prev = next;
        }
        roots
    }

    /// `d²Q/dt² = 6 C0 t + 2 C1`.
    #[inline]
    pub fn deriv2(&self, t: f64) -> DVec3 {
        let [a, b, _, _] = self.coeffs;
        6.0 * a * t + 2.0 * b
    }
}

/// Sort the few break points of a segment (its density intervals and speed minima) in
/// place: insertion sort, which for a handful of numbers is as fast as any and adds far
/// less to the wasm than `sort_by`.
pub(crate) fn sort_breaks(v: &mut [f64]) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && v[j - 1].total_cmp(&v[j]).is_gt() {
            v.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g() -> [DVec3; 4] {
        [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(5.0, -1.0, 1.0),
            DVec3::new(6.0, 2.0, 0.0),
        ]
    }

    #[test]
    fn power_form_and_bezier_form_agree_for_every_basis() {
        for basis in [
            Basis::Linear,
            Basis::Hermite,
            Basis::Bezier,
            Basis::BSpline,
            Basis::Cardinal(0.0),
            Basis::Cardinal(0.7),
        ] {
            let s = Segment::new(basis, g());
            assert_eq!((s.basis, s.g), (basis, g()), "the segment keeps its M and G");
            for k in 0..=16 {
                let t = k as f64 / 16.0;
                assert!((s.eval(t) - s.bez.eval(t)).length() < 1e-13, "{basis:?}");
                assert!((s.deriv(t) - s.bez.deriv(t)).length() < 1e-12, "{basis:?}");
                let w = basis.blend(t);
                let tmg = w[0] * g()[0] + w[1] * g()[1] + w[2] * g()[2] + w[3] * g()[3];
                assert!((s.eval(t) - tmg).length() < 1e-13, "{basis:?}");
            }
        }
    }

    #[test]
    fn hermite_segment_meets_its_geometry() {
        let [p1, p4, r1, r4] = g();
        let s = Segment::new(Basis::Hermite, g());
        assert_eq!(s.eval(0.0), p1);
        assert_eq!(s.eval(1.0), p4);
        assert!((s.deriv(0.0) - r1).length() < 1e-14);
        assert!((s.deriv(1.0) - r4).length() < 1e-14);
    }

    #[test]
    fn second_derivative_matches_difference_of_first() {
        let s = Segment::new(Basis::BSpline, g());
        let h = 1e-6;
        let fd = (s.deriv(0.4 + h) - s.deriv(0.4 - h)) / (2.0 * h);
        assert!((s.deriv2(0.4) - fd).length() < 1e-8);
    }
}
