//! How each key's handles are found from its [`HandleMode`], and the correction that keeps
//! a Bézier stretch's time monotone.
//!
//! Notation at key `i`: the incoming stretch has length `Δt₀` and value change `Δv₀`
//! (secant slope `s₀ = Δv₀/Δt₀`), the outgoing one `Δt₁`, `Δv₁`, `s₁`. In a cyclic track
//! (either extrapolation [`Extrapolation::Cycle`] or [`Extrapolation::CycleOffset`]) the
//! first key's incoming stretch is the last stretch and the last key's outgoing stretch is
//! the first: Blender's `cycle_offset_triple` shifts the neighbour by one period in time
//! and by the cycle's value change `v_last − v_first` in value, which leaves exactly those
//! differences. Both ends then see the same numbers, so their slopes agree and the cycle
//! joins C1 (for a plain cycle, wherever the two end values agree).
//!
//! A slope `m` becomes the handles `in = [−Δt₀/3, −m·Δt₀/3]`, `out = [Δt₁/3, m·Δt₁/3]`, so a
//! stretch between two slope-mode keys is the cubic Hermite with those slopes, exactly, in
//! time. An end key's outer handle (which no stretch uses) is given the length of its one
//! stretch.
//!
//! [`Extrapolation::Cycle`]: super::Extrapolation::Cycle
//! [`Extrapolation::CycleOffset`]: super::Extrapolation::CycleOffset
//! [`HandleMode`]: super::HandleMode

use super::{Handle, HandleMode, Key};
use glam::DVec4;

/// A handle as found: the offset from its key, and whether its time offset is a third of
/// its stretch by construction (two such handles make the stretch's time cubic `τ = s`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Found {
    pub dt: f64,
    pub dv: DVec4,
    pub third: bool,
}

impl Found {
    fn given(h: &Handle) -> Found {
        Found {
            dt: h.dt,
            dv: DVec4::from_array(h.dv),
            third: false,
        }
    }

    pub fn to_handle(self) -> Handle {
        Handle {
            dt: self.dt,
            dv: self.dv.to_array(),
        }
    }
}

/// Bessel's tangent (the slope at the middle point of the parabola through three keys):
/// `(Δt₁ s₀ + Δt₀ s₁) / (Δt₀ + Δt₁)` (de Boor, *A Practical Guide to Splines*, ch. IV).
pub(crate) fn bessel(h0: f64, h1: f64, s0: f64, s1: f64) -> f64 {
    (h1 * s0 + h0 * s1) / (h0 + h1)
}

/// Bessel's tangent, but 0 where the key is a local extremum (`s₀ s₁ ≤ 0`) and at most
/// `3 min(|s₀|, |s₁|)` in magnitude otherwise: inside Fritsch and Carlson's region of
/// monotone cubics (`α, β ≤ 3`, *Monotone Piecewise Cubic Interpolation*, SIAM J. Numer.
/// Anal. 17, 1980), so neither stretch leaves the interval of its two keys' values.
pub(crate) fn clamped(h0: f64, h1: f64, s0: f64, s1: f64) -> f64 {
    if s0 * s1 <= 0.0 {
        return 0.0;
    }
    let m = bessel(h0, h1, s0, s1);
    let limit = 3.0 * s0.abs().min(s1.abs());
    m.max(-limit).min(limit)
}

/// PCHIP's slope at an inner key, as scipy's `PchipInterpolator._find_derivatives`:
/// 0 where `s₀`, `s₁` differ in sign or either is 0, else Fritsch and Butland's weighted
/// harmonic mean `1/d = (w₁/s₀ + w₂/s₁) / (w₁ + w₂)` with `w₁ = 2Δt₁ + Δt₀`,
/// `w₂ = Δt₁ + 2Δt₀` (the same operations in the same order, so it agrees to rounding).
pub(crate) fn pchip_inner(h0: f64, h1: f64, s0: f64, s1: f64) -> f64 {
    if s0.signum() != s1.signum() || s0 == 0.0 || s1 == 0.0 {
        return 0.0;
    }
    let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
    let whmean = (w1 / s0 + w2 / s1) / (w1 + w2);
    1.0 / whmean
}

/// PCHIP's slope at an end key, scipy's `_edge_case` (Moler, *Numerical Computing with
/// MATLAB*, §3.6, `pchiptx`): the three-point estimate
/// `d = ((2h₀ + h₁) m₀ − h₀ m₁) / (h₀ + h₁)` from the end stretch (`h₀`, `m₀`) and the one
/// beyond it (`h₁`, `m₁`), set to 0 when its sign differs from `m₀`'s, and to `3m₀` when
/// `m₀`, `m₁` differ in sign and `|d| > 3|m₀|`.
pub(crate) fn pchip_end(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    // numpy's sign: −1, 0 or 1 (f64::signum gives ±1 at ±0).
    let sign = |x: f64| {
        if x > 0.0 {
            1.0
        } else if x < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

/// Kochanek and Bartels' incoming and outgoing slopes (*Interpolating Splines with Local
/// Tension, Continuity, and Bias Control*, SIGGRAPH 1984, eqs. 8–9 and the adjustment for
/// uneven key spacing, §4), from the value changes `d₀ = Pᵢ − Pᵢ₋₁`, `d₁ = Pᵢ₊₁ − Pᵢ`:
///
/// ```text
/// out = (1−t)(1+b)(1+c)/2 · d₀ + (1−t)(1−b)(1−c)/2 · d₁      (value per stretch)
/// in  = (1−t)(1+b)(1−c)/2 · d₀ + (1−t)(1−b)(1+c)/2 · d₁
/// ```
///
/// each scaled by `2Δt/(Δt₀ + Δt₁)` of its own stretch and divided by that stretch's `Δt`
/// to be a slope: `m = 2·(…) / (Δt₀ + Δt₁)`. Returns `(in, out)`.
pub(crate) fn tcb(
    t: f64,
    c: f64,
    b: f64,
    h0: f64,
    h1: f64,
    d0: DVec4,
    d1: DVec4,
) -> (DVec4, DVec4) {
    let k = 1.0 - t;
    let out = k * (1.0 + b) * (1.0 + c) * 0.5 * d0 + k * (1.0 - b) * (1.0 - c) * 0.5 * d1;
    let inn = k * (1.0 + b) * (1.0 - c) * 0.5 * d0 + k * (1.0 - b) * (1.0 + c) * 0.5 * d1;
    let scale = 2.0 / (h0 + h1);
    (inn * scale, out * scale)
}

/// `f` on each of the first `dim` lanes.
fn lanes(dim: usize, a: DVec4, b: DVec4, f: impl Fn(f64, f64) -> f64) -> DVec4 {
    let (a, b) = (a.to_array(), b.to_array());
    let mut out = [0.0; 4];
    for j in 0..dim {
        out[j] = f(a[j], b[j]);
    }
    DVec4::from_array(out)
}

/// The Euclidean length of a handle in (time, value) space, over the first `dim` values.
fn length(h: &Found) -> f64 {
    (h.dt * h.dt + h.dv.length_squared()).sqrt()
}

/// Every key's `[in, out]` handles, as its mode finds them (before the time correction).
/// `cyclic`: the end keys see the wrapped stretches. Components at and beyond `dim` are 0.
pub(crate) fn find(keys: &[Key], dim: usize, cyclic: bool) -> Vec<[Found; 2]> {
    let n = keys.len();
    let value = |i: usize| DVec4::from_array(keys[i].value);
    // (Δt, Δv) of stretch i.
    let stretch = |i: usize| (keys[i + 1].time - keys[i].time, value(i + 1) - value(i));
    let cyclic = cyclic && n >= 2;
    let mut out = Vec::with_capacity(n);
    for (i, key) in keys.iter().enumerate() {
        let prev = if i > 0 {
            Some(stretch(i - 1))
        } else if cyclic {
            Some(stretch(n - 2))
        } else {
            None
        };
        let next = if i + 1 < n {
            Some(stretch(i))
        } else if cyclic {
            Some(stretch(0))
        } else {
            None
        };
        // The stretch beyond the end one, for PCHIP's three-point end formula.
        let far = match (prev, next) {
            (None, Some(_)) if n >= 3 => Some(stretch(1)),
            (Some(_), None) if n >= 3 => Some(stretch(n - 3)),
            _ => None,
        };
        out.push(handles(&key.handles, dim, prev, next, far));
    }
    out
}

/// One key's handles from its mode and the stretches around it.
fn handles(
    mode: &HandleMode,
    dim: usize,
    prev: Option<(f64, DVec4)>,
    next: Option<(f64, DVec4)>,
    far: Option<(f64, DVec4)>,
) -> [Found; 2] {
    let len0 = prev.or(next).map_or(0.0, |p| p.0);
    let len1 = next.or(prev).map_or(0.0, |p| p.0);
    let from_slopes = |m_in: DVec4, m_out: DVec4| {
        [
            Found {
                dt: -len0 / 3.0,
                dv: -m_in * (len0 / 3.0),
                third: true,
            },
            Found {
                dt: len1 / 3.0,
                dv: m_out * (len1 / 3.0),
                third: true,
            },
        ]
    };
    let secant = |p: (f64, DVec4)| p.1 / p.0;
    let per_lane = |f: fn(f64, f64, f64, f64) -> f64| match (prev, next) {
        (Some(p), Some(q)) => {
            let m = lanes(dim, secant(p), secant(q), |s0, s1| f(p.0, q.0, s0, s1));
            from_slopes(m, m)
        }
        _ => from_slopes(DVec4::ZERO, DVec4::ZERO),
    };
    match *mode {
        HandleMode::Free {
            in_handle,
            out_handle,
        } => {
            let (mut a, mut b) = (Found::given(&in_handle), Found::given(&out_handle));
            // Blender keeps each handle on its side of the key.
            a.dt = a.dt.min(0.0);
            b.dt = b.dt.max(0.0);
            [a, b]
        }
        HandleMode::Aligned {
            in_handle,
            out_handle,
        } => {
            let (mut a, mut b) = (Found::given(&in_handle), Found::given(&out_handle));
            b.dt = b.dt.max(0.0);
            let (la, lb) = (length(&a), length(&b));
            if lb > 0.0 {
                let k = la / lb;
                a = Found {
                    dt: -b.dt * k,
                    dv: -b.dv * k,
                    third: false,
                };
            } else {
                a.dt = a.dt.min(0.0);
            }
            [a, b]
        }
        HandleMode::Vector => {
            let toward = |p: Option<(f64, DVec4)>, sign: f64| {
                p.map(|(dt, dv)| Found {
                    dt: sign * dt / 3.0,
                    dv: sign * dv / 3.0,
                    third: true,
                })
            };
            let zero = Found {
                dt: 0.0,
                dv: DVec4::ZERO,
                third: true,
            };
            let (a, b) = (toward(prev, -1.0), toward(next, 1.0));
            let flip = |h: Found| Found {
                dt: -h.dt,
                dv: -h.dv,
                third: true,
            };
            match (a, b) {
                (Some(a), Some(b)) => [a, b],
                (Some(a), None) => [a, flip(a)],
                (None, Some(b)) => [flip(b), b],
                (None, None) => [zero, zero],
            }
        }
        HandleMode::Auto => match (prev, next) {
            (Some(_), Some(_)) => per_lane(bessel),
            (Some(p), None) | (None, Some(p)) => from_slopes(secant(p), secant(p)),
            (None, None) => from_slopes(DVec4::ZERO, DVec4::ZERO),
        },
        HandleMode::AutoClamped => per_lane(clamped),
        HandleMode::Monotone => match (prev, next, far) {
            (Some(_), Some(_), _) => per_lane(pchip_inner),
            // The end formula, from the end stretch and the one beyond.
            (Some(p), None, Some(f)) | (None, Some(p), Some(f)) => {
                let m = lanes(dim, secant(p), secant(f), |m0, m1| {
                    pchip_end(p.0, f.0, m0, m1)
                });
                from_slopes(m, m)
            }
            // Two keys: the line through them.
            (Some(p), None, None) | (None, Some(p), None) => from_slopes(secant(p), secant(p)),
            (None, None, _) => from_slopes(DVec4::ZERO, DVec4::ZERO),
        },
        HandleMode::Tcb {
            tension,
            continuity,
            bias,
        } => {
            // An end key without a neighbour sees a phantom key reflected through it.
            let (p, q) = match (prev, next) {
                (Some(p), Some(q)) => (p, q),
                (Some(p), None) => (p, p),
                (None, Some(q)) => (q, q),
                (None, None) => return from_slopes(DVec4::ZERO, DVec4::ZERO),
            };
            let (m_in, m_out) = tcb(tension, continuity, bias, p.0, q.0, p.1, q.1);
            from_slopes(m_in, m_out)
        }
    }
}

/// Blender's rule that no stretch's time turns back, made joint: when the out handle of
/// the stretch's first key and the in handle of its second reach together beyond the
/// stretch, `out.dt − in.dt > Δt`, both handles (time and value offsets alike, so their
/// directions are kept) are multiplied by `Δt / (out.dt − in.dt)`. Their inner control
/// times then satisfy `x₁ ≤ x₂`, every Bernstein coefficient of `τ′(s)` is ≥ 0, and `τ` is
/// strictly increasing inside the stretch. Returns whether anything was scaled.
///
/// Blender's own `BKE_fcurve_correct_bezpart` scales each handle separately, only when it
/// alone is longer than `Δt`; that also keeps `τ` monotone, but lets `τ′` vanish inside
/// the stretch (a vertical tangent there). This rule keeps every handle Blender's keeps
/// wherever the two together fit.
pub(crate) fn correct(out: &mut Found, inn: &mut Found, dt: f64) -> bool {
    let reach = out.dt.max(0.0) - inn.dt.min(0.0);
    if reach > dt && reach > 0.0 {
        let k = dt / reach;
        for h in [out, inn] {
            h.dt *= k;
            h.dv *= k;
            h.third = false;
        }
        true
    } else {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pchip_rules_match_their_formulas() {
        // Equal spacing: the harmonic mean of the secants.
        let d = pchip_inner(1.0, 1.0, 1.0, 3.0);
        assert!((d - 2.0 / (1.0 / 1.0 + 1.0 / 3.0)).abs() < 1e-15);
        assert_eq!(pchip_inner(1.0, 2.0, 1.0, -1.0), 0.0);
        assert_eq!(pchip_inner(1.0, 2.0, 0.0, 1.0), 0.0);
        // The end formula and its two corrections.
        assert_eq!(pchip_end(1.0, 1.0, 1.0, 1.0), 1.0);
        assert_eq!(pchip_end(1.0, 1.0, 1.0, 4.0), 0.0); // d = (3 − 4)/2 < 0
        assert_eq!(pchip_end(1.0, 1.0, 1.0, -6.0), 3.0); // d = 4.5 > 3
    }

    #[test]
    fn clamped_slopes_stay_in_the_monotone_box() {
        assert_eq!(clamped(1.0, 1.0, 1.0, -1.0), 0.0);
        assert_eq!(clamped(1.0, 1.0, 0.0, 1.0), 0.0);
        assert_eq!(clamped(1.0, 1.0, 1.0, 3.0), 2.0);
        // Bessel would give (1·1 + 100·… ) — limited to 3·min.
        assert_eq!(clamped(1.0, 1.0, 1.0, 100.0), 3.0);
        assert_eq!(clamped(1.0, 1.0, -1.0, -100.0), -3.0);
    }

    #[test]
    fn correction_is_joint_and_keeps_directions() {
        let mk = |dt: f64, dv: f64| Found {
            dt,
            dv: DVec4::splat(dv),
            third: true,
        };
        let (mut o, mut i) = (mk(0.8, 2.0), mk(-0.6, 1.0));
        assert!(correct(&mut o, &mut i, 1.0));
        assert!((o.dt - i.dt - 1.0).abs() < 1e-15);
        assert!((o.dv.x / o.dt - 2.0 / 0.8).abs() < 1e-14);
        assert!((i.dv.x / i.dt - 1.0 / -0.6).abs() < 1e-14);
        assert!(!o.third && !i.third);
        // Handles that fit are left alone, each at most Δt or not.
        let (mut o, mut i) = (mk(0.5, 2.0), mk(-0.5, 1.0));
        assert!(!correct(&mut o, &mut i, 1.0));
        assert_eq!((o.dt, i.dt), (0.5, -0.5));
    }
}
