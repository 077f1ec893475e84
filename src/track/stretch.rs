//! One stretch of a track, from key `i` to key `i + 1`, in its normalized time
//! `τ = (t − tᵢ) / Δt ∈ [0, 1]`.
//!
//! Every shape but an ease is a cubic in a parameter `s ∈ [0, 1]`, stored in power form
//! relative to the start value, `v(s) = c₀ + ((c₃ s + c₂) s + c₁) s` (so the stretch's own
//! variation, not the size of its values, sets the rounding):
//!
//! * `Poly`: `s = τ` (hold, linear, and Bézier stretches whose handles are both a third of
//!   the stretch long in time: then `τ(s) = s` exactly and the stretch is the cubic Hermite
//!   of its two slopes);
//! * `Bezier`: `τ(s) = ((a s + b) s + c) s`, the time cubic of the control times
//!   `0, x₁, x₂, 1`, monotone because `x₁ ≤ x₂` (the handle correction of the track sees to
//!   it); `s` is found for `τ` by [`solve`];
//! * `Ease`: `v = c₀ + c₁ · ease(τ)`.

use crate::ease::Ease;
use crate::geom::numeric::{solve_increasing, Tolerance};
use glam::DVec4;

/// The time solve of a Bézier stretch ends with `|τ(s) − τ| ≤ TIME_ACCURACY` (in units of
/// the stretch's length; up to the rounding of evaluating `τ`, 4ε), so a value is off by at
/// most its slope times `TIME_ACCURACY · Δt`. Newton's method converges quadratically, so
/// this costs hardly more than 1e-12 would (3.4 against 3.2 evaluations on average).
pub const TIME_ACCURACY: f64 = 1e-14;

/// The extrema of a non-monotone ease stretch (for [`Track::range`] and
/// [`Track::overshoot`]) come from this many samples of the ease's exact derivative over
/// the interval, every sign change refined by bisection to 1e-15 of `τ` and evaluated
/// there: every extremum farther than 1/256 of the interval from the next is found to
/// rounding (all of [`Ease`]'s are, over a whole stretch; the samples' own values count
/// too). Monotone eases need only the ends.
///
/// [`Track::range`]: super::Track::range
/// [`Track::overshoot`]: super::Track::overshoot
pub const EASE_EXTREMA_SAMPLES: usize = 256;

/// How `s` and the value follow from `τ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shape {
    Poly,
    Bezier,
    Ease(Ease),
}

/// A stretch, ready to evaluate. The fields a value needs come first, in order (`repr(C)`),
/// so that evaluating touches three cache lines.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub(crate) struct Stretch {
    pub t0: f64,
    pub inv_dt: f64,
    /// The time cubic's `a, b, c` (Bézier only).
    pub x: [f64; 3],
    /// `c₀ … c₃` (for an ease `c₀ = a`, `c₁ = b − a`).
    pub c: [DVec4; 4],
    pub shape: Shape,
    /// The next key's value, returned exactly at `τ = 1`.
    pub end: DVec4,
    /// `dv/ds` and `dτ/ds` at `s = 1`, from the handles rather than the power form, so
    /// that the end slope is exact (a flat handle gives exactly 0, a vertical one exactly
    /// ∞).
    pub end_ds: DVec4,
    pub end_dx: f64,
}

/// Value and derivatives with respect to time (not `τ`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Jet {
    pub v: DVec4,
    pub d: DVec4,
    pub d2: DVec4,
}

/// The time cubic's coefficients from its inner control times `x₁ ≤ x₂` in `[0, 1]`:
/// `c = 3x₁`, `b = 3x₂ − 6x₁`, `a = 1 − b − c`.
pub(crate) fn time_cubic(x1: f64, x2: f64) -> [f64; 3] {
    let (c, b) = (3.0 * x1, 3.0 * x2 - 6.0 * x1);
    [1.0 - b - c, b, c]
}

/// The power form of a cubic from its Bézier offsets `d₁ = y₁ − y₀`, `d₂ = y₂ − y₀`,
/// `d₃ = y₃ − y₀`: `c₁ = 3d₁`, `c₂ = 3(d₂ − 2d₁)`, `c₃ = d₃ − 3d₂ + 3d₁`.
pub(crate) fn value_cubic(y0: DVec4, d1: DVec4, d2: DVec4, d3: DVec4) -> [DVec4; 4] {
    [
        y0,
        3.0 * d1,
        3.0 * (d2 - 2.0 * d1),
        d3 - 3.0 * d2 + 3.0 * d1,
    ]
}

/// The `s ∈ [0, 1]` with `τ(s) = τ` for the monotone time cubic `x`, starting from
/// `guess`: Newton's method kept inside a shrinking bracket (bisection when a step would
/// leave it), stopped at `|τ(s) − τ| ≤` [`TIME_ACCURACY`], or as soon as a Newton step's
/// own error bound `max|τ″| f² / (2τ′²)` is within it (that step's end is then the answer,
/// without evaluating `τ` there); a bracket narrower than half an ulp of 1 ends it too.
pub(crate) fn solve(x: &[f64; 3], tau: f64, guess: f64) -> f64 {
    solve_counted(x, tau, guess).0
}

/// [`solve`], with the number of evaluations of `τ(s)` it took.
pub(crate) fn solve_counted(x: &[f64; 3], tau: f64, guess: f64) -> (f64, u32) {
    if tau <= 0.0 || tau.is_nan() {
        return (0.0, 0);
    }
    if tau >= 1.0 {
        return (1.0, 0);
    }
    let [a, b, c] = *x;
    // After a Newton step |τ(s) − τ| ≤ max|τ″| f² / (2τ′²), the max over the step (τ″ is
    // linear, so at one of its ends): within the tolerance, the step is the answer without
    // another evaluation.
    let tol = Tolerance {
        value: TIME_ACCURACY,
        step_error: TIME_ACCURACY,
        step: 0.0,
        width: f64::EPSILON * 0.5,
        iterations: 100,
    };
    solve_increasing(
        |s| ((a * s + b) * s + c) * s - tau,
        |s| (3.0 * a * s + 2.0 * b) * s + c,
        |s| (6.0 * a * s + 2.0 * b).abs(),
        guess.max(0.0).min(1.0),
        (0.0, 1.0),
        &tol,
    )
}

/// [`solve`] from a guess close to the answer: Newton steps, each taken as the answer when
/// its own error bound `max|τ″| f² / (2τ′²)` is within [`TIME_ACCURACY`] (the test
/// [`solve`] applies); after three, or a step that would leave `[0, 1]` or meets a slope
/// that is not positive, [`solve`] itself from there. Returns `s` and `1/τ′` at the last
/// point the slope was taken, for the next guess's predictor.
#[inline]
pub(crate) fn solve_near(x: &[f64; 3], tau: f64, guess: f64) -> (f64, f64) {
    let [a, b, c] = *x;
    let mut s = guess;
    let mut r = 0.0;
    for _ in 0..3 {
        let f = ((a * s + b) * s + c) * s - tau;
        let d = (3.0 * a * s + 2.0 * b) * s + c;
        if d.is_nan() || d <= 0.0 {
            break;
        }
        r = 1.0 / d;
        let next = s - f * r;
        if !(0.0..=1.0).contains(&next) {
            break;
        }
        let (m0, m1) = ((6.0 * a * s + 2.0 * b).abs(), (6.0 * a * next + 2.0 * b).abs());
        let m = if m0 > m1 { m0 } else { m1 };
        s = next;
        if m * f * f <= 2.0 * TIME_ACCURACY * d * d {
            return (s, r);
        }
    }
    (solve(x, tau, s), r)
}

/// A first guess at the `s` with `τ(s) = τ` for the time cubic `((a s + b) s + c) s`: the
/// inverse of its control polygon `(0, 0), (⅓, x₁), (⅔, x₂), (1, 1)` (`x₁ = c/3`,
/// `x₂ = (b + 2c)/3`), which the cubic stays near.
#[inline]
fn polygon_inverse(b: f64, c: f64, tau: f64) -> f64 {
    let (x1, x2) = (c / 3.0, (b + 2.0 * c) / 3.0);
    let (lo, hi, s0) = if tau < x1 {
        (0.0, x1, 0.0)
    } else if tau < x2 {
        (x1, x2, 1.0 / 3.0)
    } else {
        (x2, 1.0, 2.0 / 3.0)
    };
    let w = hi - lo;
    if w > 0.0 {
        s0 + (tau - lo) / w * (1.0 / 3.0)
    } else {
        s0
    }
}

/// How a [`Lane`] gives its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum LaneKind {
    /// The value cubic at `s = τ`.
    Poly,
    /// The value cubic at the `s` of the time cubic.
    Bezier,
    /// An ease: the [`Stretch`] itself is evaluated.
    Other,
}

/// A scalar stretch as sampling reads it, in one cache line: what evaluating needs and
/// nothing else (a [`Stretch`] holds four components and the end rules, five lines), so that
/// a walk through 10⁵ stretches reads a fifth of the memory. The start time is the track's
/// key time.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub(crate) struct Lane {
    inv_dt: f64,
    c: [f64; 4],
    /// The time cubic's `b, c` (its `a = 1 − b − c`, as [`time_cubic`] makes it).
    xb: f64,
    xc: f64,
    kind: LaneKind,
}

impl Lane {
    /// The first component of `st`.
    pub fn new(st: &Stretch) -> Lane {
        Lane {
            inv_dt: st.inv_dt,
            c: [st.c[0].x, st.c[1].x, st.c[2].x, st.c[3].x],
            xb: st.x[1],
            xc: st.x[2],
            kind: match st.shape {
                Shape::Poly => LaneKind::Poly,
                Shape::Bezier => LaneKind::Bezier,
                Shape::Ease(_) => LaneKind::Other,
            },
        }
    }

    /// The values at the times `time(k)`, `k` from `k0` on, while the times stay before the
    /// stretch's end `t_end` (they increase, and the first is in the stretch, which starts
    /// at `t_start`), into `out[k]`; returns the first `k` not written. `st` is the stretch
    /// itself, for an ease.
    ///
    /// A Bézier lane's time solve starts from an earlier solve `(τ, s, 1/τ′)`, stepped on to
    /// `τ` by the inverse function's Taylor series `Δs = Δτ/τ′ − τ″Δτ²/(2τ′³)`, which is off
    /// by `O(Δτ³)`, so that for close samples one Newton step ([`solve_near`]) ends it:
    /// while the samples are close (four of them within [`DENSE`]) from the one four back, so
    /// that four solves are under way at once rather than each waiting for the one before;
    /// else from the last one; the first from `τ` itself.
    #[inline]
    pub fn run(
        &self,
        st: &Stretch,
        (t_start, t_end): (f64, f64),
        time: impl Fn(usize) -> f64,
        k0: usize,
        out: &mut [f64],
    ) -> usize {
        let [c0, c1, c2, c3] = self.c;
        let inv_dt = self.inv_dt;
        let n = out.len();
        let mut k = k0;
        let mut t = time(k);
        // τ ∈ [0, 1), by comparison rather than a clamp call.
        let tau = |t: f64| {
            let tau = (t - t_start) * inv_dt;
            if tau < 1.0 {
                tau
            } else {
                1.0
            }
        };
        macro_rules! each {
            (|$tau:ident| $value:expr) => {
                loop {
                    let $tau = tau(t);
                    out[k] = $value;
                    k += 1;
                    if k == n {
                        break;
                    }
                    t = time(k);
                    if t >= t_end || t.is_nan() {
                        break;
                    }
                }
            };
        }
        match self.kind {
            LaneKind::Poly => each!(|s| c0 + ((c3 * s + c2) * s + c1) * s),
            LaneKind::Bezier => {
                let (b, c) = (self.xb, self.xc);
                let x = [1.0 - b - c, b, c];
                let a = x[0];
                // (τ, s, 1/τ′) of the last four solves, the first a cold start.
                let mut past = [(f64::NAN, 0.0, 0.0); 4];
                let mut j = 0;
                each!(|t| {
                    let (four, one) = (past[j & 3], past[(j + 3) & 3]);
                    let from = if j >= 4 && t - four.0 <= DENSE { four } else { one };
                    let guess = if j == 0 {
                        polygon_inverse(b, c, t)
                    } else {
                        let (last, s, r) = from;
                        let step = (t - last) * r;
                        s + step - 0.5 * (6.0 * a * s + 2.0 * b) * step * step * r
                    };
                    let (s, r) = solve_near(&x, t, guess);
                    past[j & 3] = (t, s, r);
                    j += 1;
                    c0 + ((c3 * s + c2) * s + c1) * s
                })
            }
            LaneKind::Other => each!(|t| st.value(t, t).x),
        }
        k
    }
}

/// Samples this close in `τ`, four apart, let a Bézier lane's solve start from four back
/// ([`Lane::run`]): its start is then off by about `τ‴/6 · Δτ³` (1e-8 for `τ‴` up to 50),
/// and one Newton step squares that.
const DENSE: f64 = 0.2;

/// `dv/dτ` and `d²v/dτ²` of the parametric cubic `(τ(s), v(s))` from the derivatives of
/// both in `s` — `xd = [τ′, τ″, τ‴]`, `yd = [v′, v″, v‴]` — for one component:
/// `v′/τ′` and `(v″τ′ − v′τ″) / τ′³` where `τ′ > 0`. Where `τ′ = 0` (only at an end
/// whose handle has zero length in time) the one-sided limits, from the Taylor expansions
/// of both cubics on the side `side` (+1 at `s = 0`, −1 at `s = 1`): finite when the
/// value's expansion starts no earlier than the time's, else ±∞ (a vertical tangent).
fn ratio(xd: [f64; 3], yd: [f64; 3], side: f64) -> (f64, f64) {
    let [x1, x2, x3] = xd;
    let [y1, y2, y3] = yd;
    if x1 > 0.0 {
        return (y1 / x1, (y2 * x1 - y1 * x2) / (x1 * x1 * x1));
    }
    let inf = |sign: f64| {
        if sign == 0.0 {
            0.0
        } else {
            f64::INFINITY.copysign(sign)
        }
    };
    // With e = s − s* on the given side: τ′ = x₂e + x₃e²/2, v′ = y₁ + y₂e + y₃e²/2.
    if x2 != 0.0 {
        if y1 != 0.0 {
            // v′/τ′ ≈ y₁ / (x₂ e); the second derivative ≈ −y₁ / (x₂² e³).
            return (inf(y1 * x2 * side), inf(-y1 * side));
        }
        // v′/τ′ → y₂/x₂; the second derivative ≈ (x₂y₃ − y₂x₃) / (2 x₂³ e).
        return (y2 / x2, inf((x2 * y3 - y2 * x3) * x2 * side));
    }
    // τ′ = x₃e²/2 (x₃ > 0 where τ is increasing).
    if y1 != 0.0 {
        return (inf(y1 * x3), inf(-y1 * x3 * side));
    }
    if y2 != 0.0 {
        return (inf(y2 * x3 * side), inf(-y2 * x3));
    }
    if x3 != 0.0 {
        (y3 / x3, 0.0)
    } else {
        (0.0, 0.0)
    }
}

/// The real roots of `a s² + b s + c` (with `a = 0` the linear root), without the
/// cancellation of the textbook formula: `q = −(b + sign(b)√(b² − 4ac)) / 2`, roots `q/a`
/// and `c/q` (Press et al., *Numerical Recipes*, §5.6).
pub(crate) fn quadratic_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return [(b != 0.0).then(|| -c / b), None];
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    if q == 0.0 {
        return [Some(0.0), None];
    }
    [Some(q / a), Some(c / q)]
}

impl Stretch {
    /// `τ` for the time `t`, in `[0, 1]`.
    #[inline]
    pub fn tau(&self, t: f64) -> f64 {
        ((t - self.t0) * self.inv_dt).max(0.0).min(1.0)
    }

    /// The parameter `s` of the cubic at `τ` (`τ` itself for `Poly` and eases).
    #[inline]
    pub fn s_at(&self, tau: f64, guess: f64) -> f64 {
        match self.shape {
            Shape::Bezier => solve(&self.x, tau, guess),
            _ => tau,
        }
    }

    /// The value at `τ` with the cubic's parameter `s` already found ([`Stretch::s_at`]).
    #[inline]
    pub fn value(&self, tau: f64, s: f64) -> DVec4 {
        match &self.shape {
            Shape::Ease(e) => self.c[0] + self.c[1] * e.eval(tau),
            _ => self.cubic(s),
        }
    }

    /// The value cubic at `s`, by itself (no end rule): what [`Stretch::extrema`] compares.
    #[inline]
    pub fn cubic(&self, s: f64) -> DVec4 {
        let [c0, c1, c2, c3] = self.c;
        c0 + ((c3 * s + c2) * s + c1) * s
    }

    /// Value, `d/dt` and `d²/dt²` at `τ` (one-sided at the ends: from inside the stretch).
    pub fn jet(&self, tau: f64) -> Jet {
        let [c0, c1, c2, c3] = self.c;
        let k = self.inv_dt;
        match self.shape {
            Shape::Poly => {
                let s = tau;
                let ds = if s == 1.0 {
                    self.end_ds
                } else {
                    (3.0 * c3 * s + 2.0 * c2) * s + c1
                };
                Jet {
                    v: self.value(tau, s),
                    d: ds * k,
                    d2: (6.0 * c3 * s + 2.0 * c2) * k * k,
                }
            }
            Shape::Bezier => {
                let s = solve(&self.x, tau, tau);
                let [a, b, c] = self.x;
                let end = s == 1.0;
                let xd = [
                    if end {
                        self.end_dx
                    } else {
                        (3.0 * a * s + 2.0 * b) * s + c
                    },
                    6.0 * a * s + 2.0 * b,
                    6.0 * a,
                ];
                let y1 = if end {
                    self.end_ds
                } else {
                    (3.0 * c3 * s + 2.0 * c2) * s + c1
                }
                .to_array();
                let y2 = (6.0 * c3 * s + 2.0 * c2).to_array();
                let y3 = (6.0 * c3).to_array();
                let side = if s >= 0.5 { -1.0 } else { 1.0 };
                let (mut d, mut d2) = ([0.0; 4], [0.0; 4]);
                for j in 0..4 {
                    let (r1, r2) = ratio(xd, [y1[j], y2[j], y3[j]], side);
                    d[j] = r1 * k;
                    d2[j] = r2 * k * k;
                }
                Jet {
                    v: self.value(tau, s),
                    d: DVec4::from_array(d),
                    d2: DVec4::from_array(d2),
                }
            }
            Shape::Ease(e) => {
                let dual = e.eval_dual(tau);
                Jet {
                    v: c0 + c1 * dual.v,
                    d: c1 * (dual.d * k),
                    d2: c1 * (ease_second(&e, tau) * k * k),
                }
            }
        }
    }

    /// The least and greatest value of each component over `τ ∈ [τa, τb]` (within
    /// `[0, 1]`), of the stretch's own function continued to its ends (a hold stays at its
    /// key's value at `τ = 1`).
    ///
    /// Cubics: the ends and the roots of `dv/ds` (per component, a quadratic in `s`) within
    /// the interval, evaluated in the cubic: exact up to rounding (and at the ends, up to
    /// the time solve's tolerance). Eases: the ends when the ease is monotone; otherwise
    /// also [`EASE_EXTREMA_SAMPLES`] samples of the ease's exact derivative over the
    /// interval, every sign change refined by bisection to 1e-15 of `τ`, which finds every
    /// extremum that lies farther than 1/256 of the interval from the next one (all of
    /// [`Ease`]'s do, over a whole stretch).
    pub fn extrema(&self, tau_a: f64, tau_b: f64) -> (DVec4, DVec4) {
        let (ta, tb) = (tau_a.max(0.0).min(1.0), tau_b.max(0.0).min(1.0));
        let (ta, tb) = (ta.min(tb), ta.max(tb));
        let mut lo = DVec4::INFINITY;
        let mut hi = DVec4::NEG_INFINITY;
        let add = |v: DVec4, lo: &mut DVec4, hi: &mut DVec4| {
            *lo = lo.min(v);
            *hi = hi.max(v);
        };
        match self.shape {
            Shape::Poly | Shape::Bezier => {
                let (sa, sb) = (self.s_at(ta, ta), self.s_at(tb, tb));
                add(self.cubic(sa), &mut lo, &mut hi);
                add(self.cubic(sb), &mut lo, &mut hi);
                let [_, c1, c2, c3] = self.c;
                let (c1, c2, c3) = (c1.to_array(), c2.to_array(), c3.to_array());
                let (mut l, mut h) = (lo.to_array(), hi.to_array());
                for j in 0..4 {
                    for s in quadratic_roots(3.0 * c3[j], 2.0 * c2[j], c1[j])
                        .into_iter()
                        .flatten()
                    {
                        if s > sa && s < sb {
                            let v = self.cubic(s).to_array()[j];
                            l[j] = l[j].min(v);
                            h[j] = h[j].max(v);
                        }
                    }
                }
                (DVec4::from_array(l), DVec4::from_array(h))
            }
            Shape::Ease(e) => {
                let [c0, c1, _, _] = self.c;
                let at = |tau: f64| c0 + c1 * e.eval(tau);
                add(at(ta), &mut lo, &mut hi);
                add(at(tb), &mut lo, &mut hi);
                if e.is_monotone() || c1 == DVec4::ZERO || ta == tb {
                    return (lo, hi);
                }
                let n = EASE_EXTREMA_SAMPLES;
                let tau = |k: usize| ta + (tb - ta) * k as f64 / n as f64;
                let mut prev = (ta, e.eval_dual(ta).d);
                for k in 1..=n {
                    let t = tau(k);
                    let d = e.eval_dual(t).d;
                    add(at(t), &mut lo, &mut hi);
                    if (prev.1 > 0.0 && d <= 0.0) || (prev.1 < 0.0 && d >= 0.0) {
                        // Bisect the sign change of the derivative.
                        let (mut a, mut b) = (prev.0, t);
                        let up = prev.1 > 0.0;
                        while b - a > 1e-15 {
                            let m = 0.5 * (a + b);
                            if m <= a || m >= b {
                                break;
                            }
                            if (e.eval_dual(m).d > 0.0) == up {
                                a = m;
                            } else {
                                b = m;
                            }
                        }
                        add(at(a), &mut lo, &mut hi);
                        add(at(b), &mut lo, &mut hi);
                    }
                    prev = (t, d);
                }
                (lo, hi)
            }
        }
    }
}

/// `d² ease / dτ²`, from the ease's exact first derivative: a central difference with
/// Richardson's extrapolation, `D = (4 D(h/2) − D(h)) / 3` with `h = 1e-3` (error
/// `O(h⁴)`), one-sided (the three-point forward or backward formula, extrapolated the same
/// way, `O(h³)`) within `h` of an end. About 1e-9 relative for the smooth eases (tested on
/// sine and smoothstep); across a kink of a piecewise ease within `h`, a mixture.
pub(crate) fn ease_second(e: &Ease, tau: f64) -> f64 {
    const H: f64 = 1e-3;
    let g = |t: f64| e.eval_dual(t).d;
    let tau = tau.max(0.0).min(1.0);
    if (H..=1.0 - H).contains(&tau) {
        let c = |h: f64| (g(tau + h) - g(tau - h)) / (2.0 * h);
        (4.0 * c(H / 2.0) - c(H)) / 3.0
    } else {
        // Forward from τ (or backward, h < 0): (−3g₀ + 4g(h) − g(2h)) / 2h.
        let dir = if tau < H { 1.0 } else { -1.0 };
        let g0 = g(tau);
        let f = |h: f64| (-3.0 * g0 + 4.0 * g(tau + h) - g(tau + 2.0 * h)) / (2.0 * h);
        let (h1, h2) = (dir * H / 2.0, dir * H);
        (4.0 * f(h1) - f(h2)) / 3.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ease::{Family, Mode};

    fn bez(x1: f64, x2: f64) -> [f64; 3] {
        time_cubic(x1, x2)
    }

    fn at(x: &[f64; 3], s: f64) -> f64 {
        ((x[0] * s + x[1]) * s + x[2]) * s
    }

    #[test]
    fn solve_meets_its_tolerance_on_every_monotone_time_cubic() {
        // Inner control times over [0, 1] with x1 ≤ x2 and x1 + (1 − x2) ≤ 1 — including
        // zero-length handles (x1 = 0, x2 = 1) and the corner where τ′ vanishes inside.
        for i in 0..=10 {
            for j in 0..=10 {
                let (x1, x2) = (i as f64 / 10.0, j as f64 / 10.0);
                if x1 > x2 {
                    continue;
                }
                let x = bez(x1, x2);
                for k in 0..=1000 {
                    let tau = k as f64 / 1000.0;
                    for guess in [tau, 0.0, 1.0, 0.5] {
                        let s = solve(&x, tau, guess);
                        // The tolerance, plus the rounding of evaluating the cubic.
                        let err = (at(&x, s) - tau).abs();
                        assert!(
                            err <= TIME_ACCURACY + 4.0 * f64::EPSILON,
                            "{x1} {x2} τ {tau}: {err:e}"
                        );
                    }
                }
            }
        }
        assert_eq!(solve(&bez(0.2, 0.3), f64::NAN, 0.5), 0.0);
    }

    #[test]
    fn quadratic_roots_are_accurate() {
        assert_eq!(quadratic_roots(0.0, 2.0, -1.0), [Some(0.5), None]);
        assert_eq!(quadratic_roots(0.0, 0.0, 1.0), [None, None]);
        assert_eq!(quadratic_roots(1.0, 0.0, 1.0), [None, None]);
        let [a, b] = quadratic_roots(1.0, -3.0, 2.0);
        let mut r = [a.unwrap(), b.unwrap()];
        r.sort_by(f64::total_cmp);
        assert_eq!(r, [1.0, 2.0]);
        // Widely separated roots, where the textbook formula loses the small one.
        let [a, b] = quadratic_roots(1.0, -1e8, 1.0);
        let small = a.unwrap().min(b.unwrap());
        assert!((small - 1e-8).abs() < 1e-22);
    }

    #[test]
    fn ratio_limits_at_zero_speed() {
        // τ = s², v = 3s²: the slope is 3 everywhere, the curvature 0.
        let (d, d2) = ratio([0.0, 2.0, 0.0], [0.0, 6.0, 0.0], 1.0);
        assert_eq!((d, d2), (3.0, 0.0));
        // τ = s², v = s: v = √τ, vertical at 0 with d² → −∞.
        let (d, d2) = ratio([0.0, 2.0, 0.0], [1.0, 0.0, 0.0], 1.0);
        assert_eq!((d, d2), (f64::INFINITY, f64::NEG_INFINITY));
        // τ = s³, v = s³ + s²·0: slope 1.
        let (d, _) = ratio([0.0, 0.0, 6.0], [0.0, 0.0, 6.0], 1.0);
        assert_eq!(d, 1.0);
        // The ordinary case.
        let (d, d2) = ratio([2.0, 1.0, 0.0], [4.0, 3.0, 0.0], 1.0);
        assert_eq!(d, 2.0);
        assert!((d2 - (3.0 * 2.0 - 4.0 * 1.0) / 8.0).abs() < 1e-15);
    }

    #[test]
    fn ease_second_derivative_matches_closed_forms() {
        use std::f64::consts::PI;
        for k in 0..=100 {
            let t = k as f64 / 100.0;
            // smoothstep″ = 6 − 12t; sine″ = −(π²/2) sin(πt − π/2); quart-in″ = 12t².
            let s = ease_second(&Ease::Smoothstep, t);
            assert!((s - (6.0 - 12.0 * t)).abs() < 1e-8, "smoothstep {t}: {s}");
            let want = -(PI * PI / 2.0) * (PI * t - PI / 2.0).sin();
            let s = ease_second(&Ease::Sine, t);
            assert!((s - want).abs() < 1e-8, "sine {t}: {s} vs {want}");
            let want = 12.0 * t * t;
            let s = ease_second(&Ease::Penner(Family::Quart, Mode::In), t);
            assert!((s - want).abs() < 1e-8, "quart {t}: {s} vs {want}");
        }
    }

    #[test]
    fn ease_extrema_are_found() {
        // back-out: 1 + (s+1)(t−1)³ + s(t−1)², peak where the derivative vanishes.
        let e = Ease::Penner(Family::Back, Mode::Out);
        let st = Stretch {
            shape: Shape::Ease(e),
            t0: 0.0,
            inv_dt: 1.0,
            x: [0.0; 3],
            c: [DVec4::ZERO, DVec4::ONE, DVec4::ZERO, DVec4::ZERO],
            end: DVec4::ONE,
            end_ds: DVec4::ZERO,
            end_dx: 0.0,
        };
        let (lo, hi) = st.extrema(0.0, 1.0);
        // Closed form: with u = t − 1, d/du [(s+1)u³ + s u²] = 0 → u = −2s / (3(s+1)).
        let s = 1.70158;
        let u = -2.0 * s / (3.0 * (s + 1.0));
        let peak = 1.0 + (s + 1.0) * u * u * u + s * u * u;
        assert!((hi.x - peak).abs() < 1e-14, "{} vs {peak}", hi.x);
        assert_eq!(lo.x, 0.0);
    }
}
