//! Cubic Bézier segments and de Casteljau's algorithm.

use glam::DVec3;

/// A cubic Bézier segment:
///
/// `∀ t ∈ [0, 1], P(t) = (1 − t)³ p0 + 3 (1 − t)² t p1 + 3 (1 − t) t² p2 + t³ p3`.
///
/// 2D curves use `z = 0` throughout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicBez {
    /// The start point.
    pub p0: DVec3,
    /// The first control point.
    pub p1: DVec3,
    /// The second control point.
    pub p2: DVec3,
    /// The end point.
    pub p3: DVec3,
}

impl CubicBez {
    /// The cubic of four points.
    pub const fn new(p0: DVec3, p1: DVec3, p2: DVec3, p3: DVec3) -> Self {
        CubicBez { p0, p1, p2, p3 }
    }

    /// The cubic of `[p0, p1, p2, p3]`.
    pub const fn from_array(p: [DVec3; 4]) -> Self {
        CubicBez::new(p[0], p[1], p[2], p[3])
    }

    /// `[p0, p1, p2, p3]`.
    pub const fn to_array(self) -> [DVec3; 4] {
        [self.p0, self.p1, self.p2, self.p3]
    }

    /// de Casteljau's construction at `t`: the four levels of points, 4, 3, 2 and 1 of them.
    /// Each level is the previous one's consecutive pairs lerped at `t`; the last is `P(t)`.
    pub fn de_casteljau(&self, t: f64) -> ([DVec3; 4], [DVec3; 3], [DVec3; 2], DVec3) {
        let l0 = self.to_array();
        let l1 = [
            l0[0].lerp(l0[1], t),
            l0[1].lerp(l0[2], t),
            l0[2].lerp(l0[3], t),
        ];
        let l2 = [l1[0].lerp(l1[1], t), l1[1].lerp(l1[2], t)];
        (l0, l1, l2, l2[0].lerp(l2[1], t))
    }

    /// `P(t)` by de Casteljau's algorithm (stable; exact at `t = 0` and `t = 1`).
    pub fn eval(&self, t: f64) -> DVec3 {
        if t == 1.0 {
            return self.p3;
        }
        self.de_casteljau(t).3
    }

    /// `P′(t) = 3 [(1 − t)² (p1 − p0) + 2 (1 − t) t (p2 − p1) + t² (p3 − p2)]`.
    pub fn deriv(&self, t: f64) -> DVec3 {
        let (d0, d1, d2) = (self.p1 - self.p0, self.p2 - self.p1, self.p3 - self.p2);
        let u = 1.0 - t;
        3.0 * (u * u * d0 + 2.0 * u * t * d1 + t * t * d2)
    }

    /// Split at `t` into the halves over `[0, t]` and `[t, 1]` (de Casteljau).
    pub fn split(&self, t: f64) -> (CubicBez, CubicBez) {
        let (l0, l1, l2, q) = self.de_casteljau(t);
        (
            CubicBez::new(l0[0], l1[0], l2[0], q),
            CubicBez::new(q, l2[1], l1[2], l0[3]),
        )
    }

    /// The piece over `[t0, t1]`, reparametrized to `[0, 1]`.
    pub fn subsegment(&self, t0: f64, t1: f64) -> CubicBez {
        let right = if t0 == 0.0 { *self } else { self.split(t0).1 };
        if t1 == 1.0 {
            return right;
        }
        let rel = (t1 - t0) / (1.0 - t0);
        right.split(rel).0
    }

    /// `|p0p1| + |p1p2| + |p2p3|`.
    pub fn polygon_length(&self) -> f64 {
        self.p0.distance(self.p1) + self.p1.distance(self.p2) + self.p2.distance(self.p3)
    }

    /// `|p0p3|`.
    pub fn chord_length(&self) -> f64 {
        self.p0.distance(self.p3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> CubicBez {
        CubicBez::new(
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 2.0, 0.5),
            DVec3::new(3.0, 2.0, -1.0),
            DVec3::new(4.0, 0.0, 0.0),
        )
    }

    fn bernstein(c: &CubicBez, t: f64) -> DVec3 {
        let u = 1.0 - t;
        u * u * u * c.p0 + 3.0 * u * u * t * c.p1 + 3.0 * u * t * t * c.p2 + t * t * t * c.p3
    }

    #[test]
    fn eval_equals_bernstein_form_and_is_exact_at_ends() {
        let c = sample();
        assert_eq!(c.eval(0.0), c.p0);
        assert_eq!(c.eval(1.0), c.p3);
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            assert!((c.eval(t) - bernstein(&c, t)).length() < 1e-14);
        }
    }

    #[test]
    fn derivative_matches_central_difference() {
        let c = sample();
        let h = 1e-6;
        for k in 1..10 {
            let t = k as f64 / 10.0;
            let fd = (bernstein(&c, t + h) - bernstein(&c, t - h)) / (2.0 * h);
            assert!((c.deriv(t) - fd).length() < 1e-8);
        }
    }

    #[test]
    fn split_halves_rejoin() {
        let c = sample();
        let (a, b) = c.split(0.3);
        assert_eq!(a.p3, b.p0);
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            assert!((a.eval(s) - c.eval(0.3 * s)).length() < 1e-14);
            assert!((b.eval(s) - c.eval(0.3 + 0.7 * s)).length() < 1e-14);
        }
    }

    #[test]
    fn subsegment_reparametrizes() {
        let c = sample();
        let s = c.subsegment(0.2, 0.7);
        for k in 0..=10 {
            let v = k as f64 / 10.0;
            assert!((s.eval(v) - c.eval(0.2 + 0.5 * v)).length() < 1e-13);
        }
    }

    #[test]
    fn polygon_bounds_chord() {
        let c = sample();
        assert!(c.polygon_length() >= c.chord_length());
        let p = DVec3::ONE;
        let point = CubicBez::new(p, p, p, p);
        assert_eq!(point.polygon_length(), 0.0);
        assert_eq!(point.eval(0.5), p);
    }
}
