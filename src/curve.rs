//! `Curve`: a whole spline of any kind, as a sequence of segments over `u ∈ [0, 1]`.
//!
//! Conventions, fixed for every kind:
//!
//! * `u ∈ [0, 1]` spans the whole curve. With `m` segments, segment `i` covers
//!   `[i/m, (i+1)/m]` with local parameter `t = u·m − i`. Outside `[0, 1]`, `u` is clamped for
//!   open curves and wrapped (`u mod 1`) for closed ones.
//! * Derivatives are with respect to the local `t`. At a joint, the segment that starts
//!   there is used (the last segment at `u = 1` of an open curve).
//! * 2D curves are stored with `z = 0`; `dim` says how many coordinates go out.

use crate::arclen::ArcTable;
use crate::geom::cubic::CubicBez;
use crate::geom::nearest::nearest_on_cubic;
use crate::geom::scale::{self, exponent, ldexp, ldexp3};
use crate::geom::segment::Segment;
use crate::kinds::{self, Kind};
use glam::DVec3;

/// The largest coordinate magnitude accepted, so that squared distances cannot overflow.
pub const MAX_COORDINATE: f64 = 1e100;

/// Joints whose jumps are below this fraction of the curve's size (or of the derivatives
/// compared) count as continuous. Values computed from one set of inputs agree to a few
/// ulps (~1e-15); any real break is far larger.
pub const CONTINUITY_TOLERANCE: f64 = 1e-9;

/// The finest distance a tolerance may ask for, relative to the largest coordinate magnitude
/// of the curve's control points. The curve's points are computed to a few ulps (2.2e-16
/// each) of that magnitude, so a tolerance below about 1e-15 of it can never be met and
/// halving against it runs to its depth limit everywhere (a path of size 0 at
/// `[123.456, 0]` once gave 2¹⁸ CSS keyframes, 17 MB). Every tolerance given relative to the
/// curve's size is floored here ([`Curve::relative_tolerance`]); 1e-12 keeps a margin of a
/// thousand over the rounding.
pub const ROUNDING_FLOOR: f64 = 1e-12;

/// Where a curve keeps its arc table, built on first use: a `std::sync::OnceLock`, so that
/// curves are `Send + Sync`, except on wasm32 without the `atomics` feature, where no memory
/// is shared between threads and a `OnceCell` does the same in 0.4 KB less of the download.
#[cfg(not(all(target_arch = "wasm32", not(target_feature = "atomics"))))]
type ArcCell = std::sync::OnceLock<ArcTable>;

#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[derive(Clone, Debug)]
struct ArcCell(std::cell::OnceCell<ArcTable>);

// SAFETY: wasm32 without the `atomics` feature runs one thread: nothing is ever shared.
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
unsafe impl Sync for ArcCell {}

#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
impl ArcCell {
    fn new() -> Self {
        ArcCell(std::cell::OnceCell::new())
    }

    fn get_or_init(&self, f: impl FnOnce() -> ArcTable) -> &ArcTable {
        self.0.get_or_init(f)
    }
}

/// A spline curve: segments over `u ∈ [0, 1]`, built by a typed constructor
/// ([`Curve::catmull_rom`] and the like) or from a spec ([`Curve::new`]).
#[derive(Clone, Debug)]
pub struct Curve {
    kind: Kind,
    dim: usize,
    closed: bool,
    /// The kind's options, for curves of the same kind through other values ([`Curve::keyed`]).
    options: Options,
    segments: Vec<Segment>,
    size: f64,
    /// The largest coordinate magnitude of the control points.
    magnitude: f64,
    /// The arc-length table, built on first use (see [`crate::arclen`]).
    arc: ArcCell,
}

/// The continuity class of a joint, from strongest to weakest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    /// The curve breaks: the segments do not meet.
    None,
    /// The segments meet; the tangents differ in direction.
    C0,
    /// Tangent directions agree, lengths do not.
    G1,
    /// First derivatives agree.
    C1,
    /// First and second derivatives agree.
    C2,
}

impl Continuity {
    /// `"none"`, `"C0"`, `"G1"`, `"C1"` or `"C2"`.
    pub fn name(self) -> &'static str {
        match self {
            Continuity::None => "none",
            Continuity::C0 => "C0",
            Continuity::G1 => "G1",
            Continuity::C1 => "C1",
            Continuity::C2 => "C2",
        }
    }
}

/// What happens at one joint: the lengths of the jumps in `Q`, `dQ/dt` and `d²Q/dt²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// Joint `k` lies between segments `k − 1` and `k`; joint 0 is a closed curve's seam.
    pub joint: usize,
    /// The distance between the segments' ends.
    pub position: f64,
    /// The length of the jump in `dQ/dt`.
    pub first: f64,
    /// The length of the jump in `d²Q/dt²`.
    pub second: f64,
    /// The continuity class these jumps make (see [`CONTINUITY_TOLERANCE`]).
    pub class: Continuity,
}

/// Catmull-Rom's options: the knot exponent `alpha` (0 uniform, 0.5 centripetal, 1
/// chordal) and the cardinal `tension` (tangents scaled by `1 − tension`). The default is the
/// uniform spline at tension 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CatmullRom {
    /// The knot exponent, in `[0, 1]`.
    pub alpha: f64,
    /// The tension, in `[-1, 1]`.
    pub tension: f64,
}

/// Checks a constructor's precondition `ok`, panicking with `rule` when it is broken. Only
/// natively: in the wasm the spec reader has checked every rule before, and a broken one
/// would trap there anyway (`panic = "abort"`), so the check would be bytes of the download
/// that never act.
#[inline]
fn precondition(ok: bool, rule: &'static str) {
    if cfg!(not(target_arch = "wasm32")) && !ok {
        panic!("{rule}")
    }
}

/// The typed constructors' `dim`: 2 when every `z` is 0, else 3.
fn dim_of(points: &[DVec3]) -> usize {
    if points.iter().all(|p| p.z == 0.0) {
        2
    } else {
        3
    }
}

/// The options of the kinds that have them: a B-spline's `clamped` (default true) and
/// Catmull-Rom's [`CatmullRom`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Options {
    pub clamped: bool,
    pub catmull_rom: CatmullRom,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            clamped: true,
            catmull_rom: CatmullRom::default(),
        }
    }
}

/// The typed constructors: each builds the curve of one kind through `points` (2D points
/// have `z = 0`, and the curve's [`Curve::dim`] is then 2, else 3; [`Curve::with_dim`] sets
/// it). They cannot fail; their precondition is the kind's point count
/// ([`Kind::segment_count`] is `Some`), and they panic without it. Coordinates are expected
/// finite and within ±[`MAX_COORDINATE`] (beyond, distances may overflow); the spec reader
/// ([`Curve::new`]) checks all of this and says which field breaks which rule.
impl Curve {
    /// Straight segments between consecutive points; closed adds the one back to the first.
    pub fn linear(points: &[DVec3], closed: bool) -> Curve {
        Curve::of_kind(
            Kind::Linear,
            points,
            &[],
            closed,
            Options::default(),
            dim_of(points),
        )
    }

    /// Hermite segments through `points`, with one tangent per point (per unit of the
    /// segment's own `t`).
    ///
    /// # Panics
    /// When `tangents` and `points` differ in length, or the count is too small.
    pub fn hermite(points: &[DVec3], tangents: &[DVec3], closed: bool) -> Curve {
        Curve::of_kind(
            Kind::Hermite,
            points,
            tangents,
            closed,
            Options::default(),
            dim_of(points),
        )
    }

    /// A chain of cubic Béziers, `V0 V1 V2 V3=W0 W1 …`: `3m + 1` points, or `3m` closed (the
    /// last segment ends on the first point).
    pub fn bezier(points: &[DVec3], closed: bool) -> Curve {
        Curve::of_kind(
            Kind::Bezier,
            points,
            &[],
            closed,
            Options::default(),
            dim_of(points),
        )
    }

    /// The uniform cubic B-spline over the de Boor `points`; `clamped` repeats each end of
    /// an open spline three times, so that the curve meets it.
    pub fn bspline(points: &[DVec3], closed: bool, clamped: bool) -> Curve {
        let options = Options {
            clamped,
            ..Options::default()
        };
        Curve::of_kind(Kind::BSpline, points, &[], closed, options, dim_of(points))
    }

    /// The Catmull-Rom spline through `points` with `options` (see [`CatmullRom`]; the
    /// ranges are a precondition, checked by the spec reader).
    pub fn catmull_rom(points: &[DVec3], options: CatmullRom, closed: bool) -> Curve {
        let options = Options {
            catmull_rom: options,
            ..Options::default()
        };
        Curve::of_kind(
            Kind::CatmullRom,
            points,
            &[],
            closed,
            options,
            dim_of(points),
        )
    }

    /// The natural C2 spline through `points` (zero curvature at the ends of an open one).
    pub fn natural(points: &[DVec3], closed: bool) -> Curve {
        Curve::of_kind(
            Kind::Natural,
            points,
            &[],
            closed,
            Options::default(),
            dim_of(points),
        )
    }

    /// The curve of `kind` through `points` (`tangents`: hermite's), with `dim` coordinates
    /// going out. One body for every kind, which the
    /// constructors and the spec reader share.
    pub(crate) fn of_kind(
        kind: Kind,
        points: &[DVec3],
        tangents: &[DVec3],
        closed: bool,
        options: Options,
        dim: usize,
    ) -> Curve {
        let Options {
            clamped,
            catmull_rom: CatmullRom { alpha, tension },
        } = options;
        let fits = kind.segment_count(points.len(), closed, clamped).is_some();
        precondition(fits, "a point count the kind takes (Kind::segment_count)");
        let segments = match kind {
            Kind::Linear => kinds::linear::segments(points, closed),
            Kind::Hermite => {
                precondition(tangents.len() == points.len(), "one tangent per point");
                kinds::hermite::segments(points, tangents, closed)
            }
            Kind::Bezier => kinds::bezier::segments(points, closed),
            Kind::BSpline => kinds::bspline::segments(points, closed, clamped),
            Kind::CatmullRom => kinds::catmull_rom::segments(points, closed, alpha, tension),
            Kind::Natural => kinds::natural::segments(points, closed),
        };
        let mut curve = Curve::from_segments(kind, dim, closed, segments);
        curve.options = options;
        curve
    }

    /// A curve of this one's kind and options through other values, one per point of this
    /// curve (an animation's rotations and channels), with `dim` coordinates going out.
    /// Hermite, which has no tangents for them, gives them Catmull-Rom's.
    pub(crate) fn keyed(&self, values: &[DVec3], dim: usize) -> Curve {
        let kind = match self.kind {
            Kind::Hermite => Kind::CatmullRom,
            k => k,
        };
        Curve::of_kind(kind, values, &[], self.closed, self.options, dim)
    }

    /// The same curve with `dim` coordinates going out (1 to 3: animation channels use 1);
    /// only the output changes, and in 2D the sign of [`Curve::curvature_at`].
    pub fn with_dim(mut self, dim: usize) -> Curve {
        self.dim = dim;
        self
    }

    /// A curve from segments already built.
    ///
    /// # Panics
    /// When `segments` is empty: every curve has at least one.
    pub fn from_segments(kind: Kind, dim: usize, closed: bool, segments: Vec<Segment>) -> Curve {
        precondition(!segments.is_empty(), "a curve has at least one segment");
        let (lo, hi) = segments
            .iter()
            .flat_map(|s| s.bez.to_array())
            .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p), hi.max(p))
            });
        Curve {
            kind,
            dim,
            closed,
            options: Options::default(),
            segments,
            size: lo.distance(hi),
            magnitude: lo.abs().max(hi.abs()).max_element(),
            arc: ArcCell::new(),
        }
    }

    /// The kind the curve was built as.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// 2 or 3.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Whether the curve loops back to its first point.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// How many segments: `m`.
    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }

    /// The segments, in order of `u`.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The diagonal of the bounding box of the Bézier control points: the scale against
    /// which relative tolerances are judged.
    pub fn size(&self) -> f64 {
        self.size
    }

    /// The finest distance f64 resolves at this curve's coordinates:
    /// [`ROUNDING_FLOOR`] times their largest magnitude, and at least the smallest positive
    /// normal `f64`.
    pub fn resolution(&self) -> f64 {
        (ROUNDING_FLOOR * self.magnitude).max(f64::MIN_POSITIVE)
    }

    /// `relative · size()`, floored at [`Curve::resolution`]: the tolerance the exports
    /// halve against, which a path of size 0 must also have.
    pub fn relative_tolerance(&self, relative: f64) -> f64 {
        (relative * self.size).max(self.resolution())
    }

    /// `u` clamped (open) or wrapped (closed) into `[0, 1]`.
    pub fn normalize_u(&self, u: f64) -> f64 {
        if self.closed {
            u - u.floor()
        } else {
            u.max(0.0).min(1.0)
        }
    }

    /// The segment that holds `u` and the local `t` there.
    pub fn locate(&self, u: f64) -> (usize, f64) {
        let m = self.segments.len();
        let s = self.normalize_u(u) * m as f64;
        let i = (s as usize).min(m - 1);
        (i, s - i as f64)
    }

    /// `u` at segment `i`, local `t`.
    pub fn u_of(&self, i: usize, t: f64) -> f64 {
        (i as f64 + t) / self.segments.len() as f64
    }

    /// `Q(u)`.
    pub fn point_at(&self, u: f64) -> DVec3 {
        let (i, t) = self.locate(u);
        self.segments[i].eval(t)
    }

    /// `dQ/dt` at `u`: the derivative in the local `t` of the segment that holds `u` (see
    /// the module's conventions for joints).
    pub fn deriv(&self, u: f64) -> DVec3 {
        let (i, t) = self.locate(u);
        self.segments[i].deriv(t)
    }

    /// `d²Q/dt²` at `u`, as for [`Curve::deriv`].
    pub fn deriv2(&self, u: f64) -> DVec3 {
        let (i, t) = self.locate(u);
        self.segments[i].deriv2(t)
    }

    /// The curvature vector `κ N = (Q′ × Q″) × Q′ / |Q′|⁴` at `u` (zero where the speed is).
    /// Its length is the curvature `κ = |Q′ × Q″| / |Q′|³`, the inverse of the radius of
    /// the osculating circle; it points to that circle's centre. Computed without overflow
    /// or underflow at any scale (see [`Curve::curvature_at`]).
    pub fn curvature_vector(&self, u: f64) -> DVec3 {
        let Some((d1, d2, k)) = self.scaled_derivatives(u) else {
            return DVec3::ZERO;
        };
        let s2 = d1.length_squared();
        ldexp3(d1.cross(d2).cross(d1) / (s2 * s2), k)
    }

    /// A curvature comb: at `count ≥ 2` even steps of `u` over `[0, 1]`, the point and
    /// the curvature vector ([`Curve::curvature_vector`]), `2·dim` numbers each, appended
    /// to `out`.
    pub fn curvature_comb_into(&self, count: usize, out: &mut Vec<f64>) {
        let dim = self.dim();
        out.reserve(count * 2 * dim);
        let last = count.max(2) - 1;
        for k in 0..count {
            let u = k as f64 / last as f64;
            out.extend_from_slice(&self.point_at(u).to_array()[..dim]);
            out.extend_from_slice(&self.curvature_vector(u).to_array()[..dim]);
        }
    }

    /// The signed curvature at `u`: in 2D positive where the curve turns counter-clockwise
    /// (in y-up axes), in 3D the curvature `κ ≥ 0`; 0 where the speed is.
    ///
    /// `Q′` and `Q″` are first scaled by powers of two to magnitudes in `[1, 2)`,
    /// `Q′ = 2ᵃ A`, `Q″ = 2ᵇ B`, so that neither `|Q′ × Q″|` nor `|Q′|³` overflows or
    /// underflows at any scale (coordinates of 1e100 have squared cross products of 1e400);
    /// then `κ = |A × B| / |A|³ · 2^(b − 2a)`, exactly as scaled. Only a curvature itself
    /// beyond the range of `f64` is ±∞ (or 0).
    pub fn curvature_at(&self, u: f64) -> f64 {
        let Some((d1, d2, k)) = self.scaled_derivatives(u) else {
            return 0.0;
        };
        let speed = d1.length();
        let c = d1.cross(d2);
        let kappa = ldexp(c.length() / (speed * speed * speed), k);
        if self.dim == 2 && c.z < 0.0 {
            -kappa
        } else {
            kappa
        }
    }

    /// `Q′(u) = 2ᵃ A` and `Q″(u) = 2ᵇ B` scaled to largest coordinates in `[1, 2)` (a zero
    /// `Q″` stays zero), and `b − 2a`, the power of two the curvature is scaled by; `None`
    /// where the speed is zero.
    fn scaled_derivatives(&self, u: f64) -> Option<(DVec3, DVec3, i32)> {
        let (i, t) = self.locate(u);
        let (d1, d2) = (self.segments[i].deriv(t), self.segments[i].deriv2(t));
        let m1 = d1.abs().max_element();
        if m1 == 0.0 || !m1.is_finite() {
            return None;
        }
        let a = exponent(m1);
        let m2 = d2.abs().max_element();
        let b = if m2 > 0.0 { exponent(m2) } else { 0 };
        Some((ldexp3(d1, -a), ldexp3(d2, -b), b - 2 * a))
    }

    /// `count` points at `u = k / (count − 1)`, interleaved with `dim` coordinates each,
    /// appended to `out`. `count ≥ 2`.
    pub fn sample_into(&self, count: usize, out: &mut Vec<f64>) {
        let m = self.segments.len();
        let dim = self.dim;
        out.reserve(count * dim);
        let step = m as f64 / (count - 1) as f64;
        let mut k = 0;
        // Walk the segments in order, so no point needs a search or a floor.
        for (i, seg) in self.segments.iter().enumerate() {
            let end = if i + 1 == m {
                count - 1
            } else {
                // The first k with k·step ≥ i + 1 belongs to the next segment.
                (((i + 1) as f64 / step).ceil() as usize).min(count - 1)
            };
            while k < end {
                let t = (k as f64 * step - i as f64).max(0.0);
                let p = seg.eval(t);
                out.extend_from_slice(&p.to_array()[..dim]);
                k += 1;
            }
        }
        let last = if self.closed {
            self.segments[0].bez.p0
        } else {
            self.segments[m - 1].bez.p3
        };
        out.extend_from_slice(&last.to_array()[..dim]);
    }

    /// The Bézier control points of every segment, `V0 V1 V2 V3=W0 W1 W2 W3 …` (3m + 1 points).
    pub fn to_bezier(&self) -> Vec<DVec3> {
        let mut out = Vec::with_capacity(3 * self.segments.len() + 1);
        out.push(self.segments[0].bez.p0);
        for s in &self.segments {
            out.extend_from_slice(&[s.bez.p1, s.bez.p2, s.bez.p3]);
        }
        out
    }

    /// [`Curve::to_bezier`]'s points with `dim` coordinates each, appended to `out`.
    pub fn to_bezier_into(&self, out: &mut Vec<f64>) {
        let dim = self.dim;
        out.reserve((3 * self.segments.len() + 1) * dim);
        out.extend_from_slice(&self.segments[0].bez.p0.to_array()[..dim]);
        for s in &self.segments {
            for p in [s.bez.p1, s.bez.p2, s.bez.p3] {
                out.extend_from_slice(&p.to_array()[..dim]);
            }
        }
    }

    /// The segment holding `u` as a Bézier cubic, and the local `t`.
    pub fn bezier_at(&self, u: f64) -> (CubicBez, f64) {
        let (i, t) = self.locate(u);
        (self.segments[i].bez, t)
    }

    /// The jumps at every joint: joints `1 … m−1`, and for closed curves joint 0, the seam.
    pub fn continuity(&self) -> Vec<Joint> {
        let m = self.segments.len();
        let first = if self.closed { 0 } else { 1 };
        (first..m)
            .map(|k| {
                let a = &self.segments[(k + m - 1) % m];
                let b = &self.segments[k];
                let tol = |x: DVec3, y: DVec3| {
                    CONTINUITY_TOLERANCE * self.size.max(x.length()).max(y.length())
                };
                let (pa, pb) = (a.eval(1.0), b.eval(0.0));
                let (da, db) = (a.deriv(1.0), b.deriv(0.0));
                let (sa, sb) = (a.deriv2(1.0), b.deriv2(0.0));
                let (position, first, second) = (pa.distance(pb), da.distance(db), sa.distance(sb));
                let class = if position > tol(pa, pb) {
                    Continuity::None
                } else if first <= tol(da, db) {
                    if second <= tol(sa, sb) {
                        Continuity::C2
                    } else {
                        Continuity::C1
                    }
                } else {
                    let (ua, ub) = (da.normalize_or_zero(), db.normalize_or_zero());
                    if ua.dot(ub) > 0.0 && ua.cross(ub).length() <= CONTINUITY_TOLERANCE {
                        Continuity::G1
                    } else {
                        Continuity::C0
                    }
                };
                Joint {
                    joint: k,
                    position,
                    first,
                    second,
                    class,
                }
            })
            .collect()
    }

    /// The arc-length table, built on first use.
    pub fn arc_table(&self) -> &ArcTable {
        self.arc.get_or_init(|| ArcTable::new(&self.segments))
    }

    /// The curve's length.
    pub fn length(&self) -> f64 {
        self.arc_table().length()
    }

    /// Arc length from the start to `u` (clamped or wrapped as for `point_at`).
    pub fn distance_at(&self, u: f64) -> f64 {
        let (i, t) = self.locate(u);
        self.arc_table().distance_at(self.segments(), i, t)
    }

    /// `s` clamped to `[0, length]` (open) or wrapped (closed).
    pub fn normalize_distance(&self, s: f64) -> f64 {
        let len = self.length();
        if self.is_closed() && len > 0.0 {
            s.rem_euclid(len)
        } else {
            s.max(0.0).min(len)
        }
    }

    /// The `u` at arc length `s` from the start.
    pub fn u_at_distance(&self, s: f64) -> f64 {
        let s = self.normalize_distance(s);
        let (i, t) = self.arc_table().locate(self.segments(), s);
        self.u_of(i, t)
    }

    /// The point at arc length `s` from the start.
    pub fn point_at_distance(&self, s: f64) -> DVec3 {
        let s = self.normalize_distance(s);
        let (i, t) = self.arc_table().locate(self.segments(), s);
        self.segments()[i].eval(t)
    }

    /// `count ≥ 2` points equally spaced along the curve, both ends included, appended to
    /// `out` with `dim` coordinates each (see [`ArcTable::sample_evenly_into`]).
    pub fn sample_evenly_into(&self, count: usize, out: &mut Vec<f64>) {
        self.arc_table()
            .sample_evenly_into(&self.segments, self.closed, self.dim, count, out);
    }

    /// The `u` of the curve point nearest to `p`, and the distance: exact by construction,
    /// each segment's candidates being the roots of the quintic `(Q − p)·Q′` and its ends
    /// (see [`crate::geom::nearest`]). The distance `d` returned is that of `Q(u)` and satisfies
    /// `d² ≤ d_min² + NEAREST_ACCURACY · S²` with `NEAREST_ACCURACY = 2⁻³⁸ ≈ 3.6e-12` and `S`
    /// the farthest Bézier control point, from `p`, of the segment holding the nearest point
    /// (`S ≤ d_min + size()`): so `d − d_min ≤ 2⁻³⁸ S² / (d + d_min)`. Any finite `p` is
    /// computed without overflow (the problem is scaled); a non-finite `p` gives `u = 0`
    /// and a distance of ∞ (NaN for NaN). Of points equally near, the least `u` is returned.
    pub fn nearest(&self, p: DVec3) -> (f64, f64) {
        if !p.is_finite() {
            return (0.0, if p.is_nan() { f64::NAN } else { f64::INFINITY });
        }
        // The control polygon's bounding box holds the segment: a segment whose box is
        // farther than the best point found so far is skipped. The nearest box goes first.
        let box_distance = |seg: &Segment| {
            let b = seg.bez.to_array();
            let lo = b[1..].iter().fold(b[0], |a, q| a.min(*q));
            let hi = b[1..].iter().fold(b[0], |a, q| a.max(*q));
            scale::length(p.clamp(lo, hi) - p)
        };
        let (first, _) =
            self.segments
                .iter()
                .enumerate()
                .fold((0, f64::INFINITY), |(bi, bd), (i, seg)| {
                    let d = box_distance(seg);
                    if d < bd {
                        (i, d)
                    } else {
                        (bi, bd)
                    }
                });
        let (t, d) = nearest_on_cubic(&self.segments[first].bez, p);
        let mut best = (self.u_of(first, t), d);
        for (i, seg) in self.segments.iter().enumerate() {
            if i == first || box_distance(seg) > best.1 {
                continue;
            }
            let (t, d) = nearest_on_cubic(&seg.bez, p);
            let u = self.u_of(i, t);
            if d < best.1 || (d == best.1 && u < best.0) {
                best = (u, d);
            }
        }
        best
    }

}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_comb_is_the_points_and_curvature_vectors_at_even_steps() {
        let c = Curve::natural(
            &[DVec3::ZERO, DVec3::new(100.0, 80.0, 0.0), DVec3::new(200.0, 0.0, 0.0)],
            false,
        );
        let mut out = vec![7.0];
        c.curvature_comb_into(5, &mut out);
        assert_eq!(out.len(), 1 + 5 * 4);
        for k in 0..5 {
            let u = k as f64 / 4.0;
            let (p, n) = (c.point_at(u), c.curvature_vector(u));
            assert_eq!(out[1 + 4 * k..5 + 4 * k], [p.x, p.y, n.x, n.y]);
        }
    }
}
