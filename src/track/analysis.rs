//! What a track does as a whole: its exact range over an interval, how far each stretch
//! overshoots its keys, and its continuity at every key.

use super::stretch::{Jet, Shape};
use super::{Extrapolation, Track};
use crate::curve::{Continuity, CONTINUITY_TOLERANCE};
use glam::DVec4;

/// [`Track::continuity`]'s tolerance on second-derivative jumps next to an ease stretch,
/// whose second derivative is a finite difference (see [`Track::deriv2`]).
pub const EASE_CURVATURE_TOLERANCE: f64 = 1e-6;

/// The least and greatest value of each component over an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueRange {
    /// Per component (0 from `dim` on).
    pub min: [f64; 4],
    /// Per component (0 from `dim` on).
    pub max: [f64; 4],
}

/// How far one stretch leaves the interval of its two keys' values, per component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overshoot {
    /// `max(0, max − max(a, b))`.
    pub above: [f64; 4],
    /// `max(0, min(a, b) − min)`.
    pub below: [f64; 4],
}

/// What happens at one key, the track taken as a function of time: the jumps between the
/// left and the right limits (Euclidean lengths over the components) of the value, the
/// slope and the second derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackJoint {
    /// The key's index.
    pub key: usize,
    /// Its time.
    pub time: f64,
    /// `|v(t⁺) − v(t⁻)|`.
    pub value_jump: f64,
    /// `|v′(t⁺) − v′(t⁻)|` (∞ where one side is vertical and the other not).
    pub slope_jump: f64,
    /// `|v″(t⁺) − v″(t⁻)|`.
    pub curvature_jump: f64,
    /// The strongest class that holds (see [`Track::continuity`]).
    pub class: Continuity,
}

/// Running minima and maxima.
struct Acc {
    lo: DVec4,
    hi: DVec4,
}

impl Acc {
    fn add(&mut self, lo: DVec4, hi: DVec4) {
        self.lo = self.lo.min(lo);
        self.hi = self.hi.max(hi);
    }
}

/// `|a − b|` over the components, with equal infinities counting as no jump.
fn jump(a: DVec4, b: DVec4) -> f64 {
    let (a, b) = (a.to_array(), b.to_array());
    norm((0..4).map(|j| if a[j] != b[j] { a[j] - b[j] } else { 0.0 }))
}

/// The Euclidean length of `v`, scaled by its largest component first so that no square
/// overflows (a jump of 1e200 is 1e200, not ∞) or underflows.
fn norm(v: impl Iterator<Item = f64> + Clone) -> f64 {
    let big = v.clone().fold(0.0f64, |m, x| if x.abs() > m || x.is_nan() { x.abs() } else { m });
    if big == 0.0 || !big.is_finite() {
        return big;
    }
    big * v.map(|x| (x / big) * (x / big)).sum::<f64>().sqrt()
}

/// The unit tangent of the graph `(t, v(t))` for the slope `d`: `(1, d) / |(1, d)|`, and
/// where `d` has infinite components, the limit (their signs, normalized).
fn graph_direction(d: DVec4) -> [f64; 5] {
    if d.is_finite() {
        let k = 1.0 / (1.0 + d.length_squared()).sqrt();
        let d = d.to_array();
        return [k, d[0] * k, d[1] * k, d[2] * k, d[3] * k];
    }
    let s = d
        .to_array()
        .map(|x| if x.is_infinite() { x.signum() } else { 0.0 });
    let k = 1.0 / s.iter().map(|x| x * x).sum::<f64>().sqrt();
    [0.0, s[0] * k, s[1] * k, s[2] * k, s[3] * k]
}

impl Track {
    /// The exact least and greatest value of each component over `[t0, t1]` (either
    /// order), extrapolation included: the values at the ends, every key inside, and the
    /// extrema of each stretch met — for cubics the roots of `dv/ds` (a quadratic in `s`),
    /// evaluated in the cubic, exact up to rounding; for eases see
    /// [`super::EASE_EXTREMA_SAMPLES`] (exact for monotone eases). Cyclic
    /// extrapolation reduces to partial cycles at the ends and, between them, whole cycles
    /// (with an offset, the first and last of those bound the rest). A hold's jump counts
    /// from the time it happens; a limit approached but not reached (the end of a hold,
    /// an end of an open cycle) counts as reached.
    pub fn range(&self, t0: f64, t1: f64) -> ValueRange {
        let (a, b) = (t0.min(t1), t0.max(t1));
        let mut acc = Acc {
            lo: DVec4::INFINITY,
            hi: DVec4::NEG_INFINITY,
        };
        let (first, last) = (self.start(), self.end());
        if self.stretches.is_empty() || a.is_nan() || b.is_nan() {
            let v = DVec4::from_array(self.value_at(a));
            acc.add(v, v);
        } else {
            if a < first {
                self.range_outside(true, a, b.min(first), &mut acc);
            }
            if b >= first && a <= last {
                self.range_inside(a.max(first), b.min(last), DVec4::ZERO, &mut acc);
            }
            if b > last {
                self.range_outside(false, a.max(last), b, &mut acc);
            }
        }
        let mask = |v: DVec4| {
            let mut v = v.to_array();
            v[self.dim..].iter_mut().for_each(|x| *x = 0.0);
            v
        };
        ValueRange {
            min: mask(acc.lo),
            max: mask(acc.hi),
        }
    }

    /// Over local times `[a, b]` within the keys, shifted by `offset`.
    fn range_inside(&self, a: f64, b: f64, offset: DVec4, acc: &mut Acc) {
        let (i0, i1) = (self.locate(a), self.locate(b));
        for i in i0..=i1 {
            let st = &self.stretches[i];
            let lo_t = a.max(self.times[i]);
            let hi_t = b.min(self.times[i + 1]);
            let (lo, hi) = st.extrema(st.tau(lo_t), st.tau(hi_t));
            acc.add(lo + offset, hi + offset);
        }
        // The value at b itself: a key reached by a hold, or the last key.
        let mut cur = Self::new_cursor();
        let v = self.value_local(b, &mut cur) + offset;
        acc.add(v, v);
    }

    /// Over `[a, b]` beyond one end of the keys.
    fn range_outside(&self, before: bool, a: f64, b: f64, acc: &mut Acc) {
        let mode = if before { self.before } else { self.after };
        let (first, last) = (self.start(), self.end());
        let period = last - first;
        let end = if before { first } else { last };
        let v = DVec4::from_array(self.value_at(end));
        let slope = self.end_slopes[if before { 0 } else { 1 }];
        match mode {
            Extrapolation::Constant => acc.add(v, v),
            Extrapolation::Linear => {
                let (va, vb) = (v + slope * (a - end), v + slope * (b - end));
                acc.add(va.min(vb), va.max(vb));
            }
            Extrapolation::Cycle | Extrapolation::CycleOffset | Extrapolation::Mirror => {
                let (ka, ra, odd_a) = super::reduce(a, first, period);
                // The open end at the first key is the limit of cycle −1 at its end.
                let (kb, rb, odd_b) = if before && b >= first {
                    (-1.0, period, true)
                } else {
                    super::reduce(b, first, period)
                };
                let offset = |k: f64| {
                    if mode == Extrapolation::CycleOffset {
                        k * self.cycle_change
                    } else {
                        DVec4::ZERO
                    }
                };
                let piece = |k: f64, odd: bool, r0: f64, r1: f64, acc: &mut Acc| {
                    let flip = mode == Extrapolation::Mirror && odd;
                    let (l0, l1) = if flip {
                        (last - r1, last - r0)
                    } else {
                        (first + r0, first + r1)
                    };
                    self.range_inside(l0.max(first), l1.min(last), offset(k), acc);
                };
                if ka == kb && odd_a == odd_b && ra <= rb {
                    piece(ka, odd_a, ra, rb, acc);
                } else {
                    piece(ka, odd_a, ra, period, acc);
                    piece(kb, odd_b, 0.0, rb, acc);
                    // Whole cycles between (mirror: both directions cover the same values).
                    if kb - ka >= 2.0 || odd_a == odd_b {
                        let mut whole = Acc {
                            lo: DVec4::INFINITY,
                            hi: DVec4::NEG_INFINITY,
                        };
                        self.range_inside(first, last, DVec4::ZERO, &mut whole);
                        for k in [ka + 1.0, kb - 1.0] {
                            acc.add(whole.lo + offset(k), whole.hi + offset(k));
                        }
                    }
                }
            }
        }
    }

    /// For each stretch, how far its values leave `[min(a, b), max(a, b)]` of its two keys'
    /// values `a`, `b`, per component, from its exact extrema
    /// ([`super::EASE_EXTREMA_SAMPLES`] for eases). An excess within the rounding
    /// bound of evaluating the cubic, `8ε Σ|cₖ|` over its power-form coefficients, counts
    /// as 0.
    pub fn overshoot(&self) -> Vec<Overshoot> {
        self.stretches
            .iter()
            .map(|st| {
                let (lo, hi) = st.extrema(0.0, 1.0);
                let (a, b) = (st.c[0], st.end);
                let noise = 8.0 * f64::EPSILON * st.c.iter().map(|c| c.abs()).sum::<DVec4>();
                let keep = |x: DVec4| DVec4::select(x.cmpgt(noise), x, DVec4::ZERO);
                Overshoot {
                    above: keep(hi - a.max(b)).to_array(),
                    below: keep(a.min(b) - lo).to_array(),
                }
            })
            .collect()
    }

    /// The first and second derivatives at key `i` from the left and from the right:
    /// `[d⁻, d2⁻, d⁺, d2⁺]`.
    pub(crate) fn key_sides(&self, i: usize) -> [[f64; 4]; 4] {
        let (l, r) = self.sides(i);
        [l.d, l.d2, r.d, r.d2].map(|v| v.to_array())
    }

    /// Left and right limits of value and derivatives at key `i`.
    fn sides(&self, i: usize) -> (Jet, Jet) {
        let n = self.keys.len();
        let m = self.stretches.len();
        let value = |k: usize| DVec4::from_array(self.keys[k].value);
        let flat = |v: DVec4, d: DVec4| Jet {
            v,
            d,
            d2: DVec4::ZERO,
        };
        if m == 0 {
            let j = flat(value(0), DVec4::ZERO);
            return (j, j);
        }
        let at_end = |k: usize| {
            let mut j = self.stretches[k].jet(1.0);
            if !matches!(self.keys[k].interpolation, super::Interpolation::Hold) {
                j.v = self.stretches[k].end;
            }
            j
        };
        let at_start = |k: usize| self.stretches[k].jet(0.0);
        let reflect = |mut j: Jet| {
            j.d = -j.d;
            j
        };
        let shift = |mut j: Jet, k: f64, mode: Extrapolation| {
            if mode == Extrapolation::CycleOffset {
                j.v += k * self.cycle_change;
            }
            j
        };
        let left = if i > 0 {
            at_end(i - 1)
        } else {
            match self.before {
                Extrapolation::Constant => flat(value(0), DVec4::ZERO),
                Extrapolation::Linear => flat(value(0), self.end_slopes[0]),
                Extrapolation::Mirror => reflect(at_start(0)),
                mode => shift(at_end(m - 1), -1.0, mode),
            }
        };
        let right = if i + 1 < n {
            at_start(i)
        } else {
            match self.after {
                Extrapolation::Constant => flat(value(n - 1), DVec4::ZERO),
                Extrapolation::Linear => flat(value(n - 1), self.end_slopes[1]),
                Extrapolation::Mirror => reflect(at_end(m - 1)),
                mode => shift(at_start(0), 1.0, mode),
            }
        };
        (left, right)
    }

    /// The continuity at every key, the first and last included (where the extrapolation
    /// meets the keys), the track taken as a function of time. Tolerances, with
    /// `S` = [`Track::value_scale`], `h` the longer stretch next to the key and
    /// `τ` = [`CONTINUITY_TOLERANCE`] (1e-9):
    ///
    /// * `None` when the value jumps by more than `τ S`;
    /// * `C1` when, besides, the slope jump is at most `τ · max(|v′⁻|, |v′⁺|, S/h)`;
    /// * `C2` when, besides, the second-derivative jump is at most
    ///   `τ · max(|v″⁻|, |v″⁺|, S/h²)` ([`EASE_CURVATURE_TOLERANCE`] for `τ` next to an
    ///   ease stretch);
    /// * `G1` when the slopes differ but the graph's tangent directions `(1, v′)/|(1, v′)|`
    ///   agree within `τ`: for a graph, only where both sides are vertical alike;
    /// * `C0` otherwise.
    pub fn continuity(&self) -> Vec<TrackJoint> {
        let n = self.keys.len();
        let m = self.stretches.len();
        (0..n)
            .map(|i| {
                let (l, r) = self.sides(i);
                let dt = |k: usize| self.times[k + 1] - self.times[k];
                let h = match (i > 0, i < m) {
                    (true, true) => dt(i - 1).max(dt(i)),
                    (true, false) => dt(i - 1),
                    (false, true) => dt(i),
                    (false, false) => 1.0,
                };
                let is_ease = |k: usize| {
                    self.stretches
                        .get(k)
                        .is_some_and(|s| matches!(s.shape, Shape::Ease(_)))
                };
                let near_ease = (i > 0 && is_ease(i - 1)) || is_ease(i);
                let s = self.scale;
                let tol = CONTINUITY_TOLERANCE;
                let tol2 = if near_ease {
                    EASE_CURVATURE_TOLERANCE
                } else {
                    tol
                };
                let (value_jump, slope_jump, curvature_jump) =
                    (jump(l.v, r.v), jump(l.d, r.d), jump(l.d2, r.d2));
                let length = |v: DVec4| norm(v.to_array().into_iter());
                let big = |a: DVec4, b: DVec4, floor: f64| length(a).max(length(b)).max(floor);
                let class = if value_jump > tol * s || value_jump.is_nan() {
                    Continuity::None
                } else if slope_jump <= tol * big(l.d, r.d, s / h)
                    && l.d.is_finite()
                    && r.d.is_finite()
                {
                    if curvature_jump <= tol2 * big(l.d2, r.d2, s / (h * h))
                        && l.d2.is_finite()
                        && r.d2.is_finite()
                    {
                        Continuity::C2
                    } else {
                        Continuity::C1
                    }
                } else {
                    let (a, b) = (graph_direction(l.d), graph_direction(r.d));
                    let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
                    let gap: f64 = a.iter().zip(&b).map(|(x, y)| (x - y) * (x - y)).sum();
                    if dot > 0.0 && gap.sqrt() <= tol {
                        Continuity::G1
                    } else {
                        Continuity::C0
                    }
                };
                TrackJoint {
                    key: i,
                    time: self.times[i],
                    value_jump,
                    slope_jump,
                    curvature_jump,
                    class,
                }
            })
            .collect()
    }
}
