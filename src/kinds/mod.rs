//! The spline kinds: each file turns a kind's points into segments `T · M · G`, and this one
//! holds the rule of each kind's point count ([`Kind::min_points`], [`Kind::segment_count`]).

pub(crate) mod bezier;
pub(crate) mod bspline;
pub(crate) mod catmull_rom;
pub(crate) mod hermite;
pub(crate) mod linear;
pub(crate) mod natural;

use crate::geom::basis::Basis;

/// The interpolation kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Straight segments between consecutive keys.
    Linear,
    /// Keys with a tangent each.
    Hermite,
    /// A chain of cubic Béziers: `3m + 1` control points (`3m` closed).
    Bezier,
    /// A uniform cubic B-spline over de Boor points.
    BSpline,
    /// Catmull-Rom (cardinal) splines, uniform, centripetal or chordal.
    CatmullRom,
    /// The natural C2 spline through the keys.
    Natural,
}

impl Kind {
    /// Every kind, in the order of the menus.
    pub const ALL: [Kind; 6] = [
        Kind::Linear,
        Kind::Hermite,
        Kind::Bezier,
        Kind::BSpline,
        Kind::CatmullRom,
        Kind::Natural,
    ];

    /// The name used in specs.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Linear => "linear",
            Kind::Hermite => "hermite",
            Kind::Bezier => "bezier",
            Kind::BSpline => "bspline",
            Kind::CatmullRom => "catmull-rom",
            Kind::Natural => "natural",
        }
    }

    /// The kind named `name`, as in specs.
    pub fn try_from_name(name: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Whether the curve passes through every point of the spec.
    pub fn is_interpolating(self) -> bool {
        !matches!(self, Kind::Bezier | Kind::BSpline)
    }

    /// The basis matrix the kind's segments use (natural splines are Hermite segments, and
    /// Catmull-Rom's is the cardinal one, shown at tension 0).
    pub fn basis(self) -> Basis {
        match self {
            Kind::Linear => Basis::Linear,
            Kind::Hermite | Kind::Natural => Basis::Hermite,
            Kind::Bezier => Basis::Bezier,
            Kind::BSpline => Basis::BSpline,
            Kind::CatmullRom => Basis::Cardinal(0.0),
        }
    }

    /// The rule of the kind's point count, open or `closed` (`clamped` counts for
    /// B-splines only): `n ≥ min_points` points, with `n + offset` a multiple of `per`, make
    /// `(n + offset) / per` segments. A closed curve has one segment per point (a closed
    /// Bézier chain one per three); an open one `n − 1`, except a Bézier chain's
    /// `(n − 1) / 3` (so `3m + 1` points) and a B-spline's `n + 1` (clamped: each end
    /// repeated) or `n − 3`. Every kind takes at least 2 points open and 3 closed; an open
    /// Bézier chain 4 (one cubic), an unclamped B-spline 4.
    pub const fn count_rule(self, closed: bool, clamped: bool) -> CountRule {
        let min_points = match self {
            Kind::BSpline if !clamped => 4,
            Kind::Bezier if !closed => 4,
            _ if closed => 3,
            _ => 2,
        };
        let (per, offset) = match (self, closed) {
            (Kind::Bezier, true) => (3, 0),
            (Kind::Bezier, false) => (3, -1),
            (_, true) => (1, 0),
            (Kind::BSpline, false) if clamped => (1, 1),
            (Kind::BSpline, false) => (1, -3),
            _ => (1, -1),
        };
        CountRule {
            min_points,
            per,
            offset,
        }
    }

    /// The fewest points a curve of this kind takes ([`Kind::count_rule`]).
    pub fn min_points(self, closed: bool, clamped: bool) -> usize {
        self.count_rule(closed, clamped).min_points
    }

    /// How many segments `n` points make, or `None` when a curve of this kind cannot have
    /// `n` points: fewer than [`Kind::min_points`], or a Bézier chain of other than `3m + 1`
    /// points (`3m` closed). See [`Kind::count_rule`].
    pub fn segment_count(self, n: usize, closed: bool, clamped: bool) -> Option<usize> {
        self.count_rule(closed, clamped).segments(n)
    }
}

/// A kind's rule of point counts ([`Kind::count_rule`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CountRule {
    /// The fewest points.
    pub min_points: usize,
    /// `n + offset` must be a multiple of this (3 for Bézier chains, else 1).
    pub per: usize,
    /// Added to the point count before dividing by `per`.
    pub offset: isize,
}

impl CountRule {
    /// The segments `n` points make, or `None` when the rule does not take `n`.
    pub fn segments(self, n: usize) -> Option<usize> {
        let k = n as isize + self.offset;
        (n >= self.min_points && k % self.per as isize == 0).then(|| k as usize / self.per)
    }
}

/// The index `i` wrapped into `[0, n)`, for closed curves (`i` may be −1).
#[inline]
pub(crate) fn wrap(i: isize, n: usize) -> usize {
    i.rem_euclid(n as isize) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_counts_follow_the_kinds_rules() {
        assert_eq!(Kind::Linear.segment_count(1, false, true), None);
        assert_eq!(Kind::Linear.segment_count(2, false, true), Some(1));
        assert_eq!(Kind::Linear.segment_count(2, true, true), None);
        assert_eq!(Kind::Natural.segment_count(3, true, true), Some(3));
        assert_eq!(Kind::Bezier.segment_count(4, false, true), Some(1));
        assert_eq!(Kind::Bezier.segment_count(5, false, true), None);
        assert_eq!(Kind::Bezier.segment_count(7, false, true), Some(2));
        assert_eq!(Kind::Bezier.segment_count(3, true, true), Some(1));
        assert_eq!(Kind::Bezier.segment_count(4, true, true), None);
        assert_eq!(Kind::BSpline.segment_count(2, false, true), Some(3));
        assert_eq!(Kind::BSpline.segment_count(3, false, false), None);
        assert_eq!(Kind::BSpline.segment_count(4, false, false), Some(1));
        assert_eq!(Kind::BSpline.segment_count(3, true, false), None);
        for k in Kind::ALL {
            for (closed, clamped) in [(false, true), (true, true), (false, false), (true, false)] {
                let n = k.min_points(closed, clamped);
                assert!(k.segment_count(n, closed, clamped).is_some(), "{k:?}");
                assert_eq!(k.segment_count(n - 1, closed, clamped), None, "{k:?}");
            }
        }
    }
}
