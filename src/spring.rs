//! `Spring`: the damped harmonic oscillator as an ease, solved exactly.
//!
//! A unit mass-spring-damper released at `x(0) = 0` with velocity `x′(0) = v₀`, pulled
//! toward `x = 1`:
//!
//! ```text
//! m x″ = −k (x − 1) − c x′        γ = c / 2m,   ω₀² = k / m,   q = ω₀² − γ²
//! ```
//!
//! With `y = x − 1` this is `y″ + 2γ y′ + ω₀² y = 0`, `y(0) = −1`, `y′(0) = v₀`, whose
//! solution in all three regimes is one formula (Boyce & DiPrima, *Elementary Differential
//! Equations*, §3.8, written with the even and odd solutions of `u″ = −q u`):
//!
//! ```text
//! x(τ)  = 1 − e^{−γτ} [ C(τ) + (γ − v₀) S(τ) ]
//! x′(τ) =     e^{−γτ} [ v₀ C(τ) + (ω₀² − γ v₀) S(τ) ]
//!
//! C(τ) = cos(√q τ),     S(τ) = sin(√q τ) / √q        (q > 0: under-damped, ζ < 1)
//! C(τ) = 1,             S(τ) = τ                     (q = 0: critically damped, ζ = 1)
//! C(τ) = cosh(√−q τ),   S(τ) = sinh(√−q τ) / √−q     (q < 0: over-damped, ζ > 1)
//! ```
//!
//! `C` and `S` are entire functions of `q τ²` (`C = Σ (−qτ²)ⁿ / (2n)!`,
//! `S = τ Σ (−qτ²)ⁿ / (2n+1)!`), so for `|q| τ² < 1` they are summed as these series: no
//! division by a vanishing `√q`, no cancellation, and the value is continuous across
//! `ζ = 1` (tested at `ζ = 1 ± 1e-9`). Beyond that, the over-damped products
//! `e^{−γτ} cosh`, `e^{−γτ} sinh` are taken as the two decaying exponentials
//! `e^{−(γ∓√−q)τ}`, the slow rate written `ω₀² / (γ + √−q)` (the same number without the
//! cancellation of `γ − √−q`), so nothing overflows however long `τ` is.
//!
//! Time `τ` is in seconds (or whatever unit `stiffness` and `damping` are per).

#![warn(missing_docs)]

use std::f64::consts::TAU;

/// A damped spring from 0 toward 1: `m x″ = −k (x − 1) − c x′`, `x(0) = 0`,
/// `x′(0) = velocity`.
///
/// Preconditions (not checked by the fields; see [`Spring::try_new`]): `stiffness ≥ 0`,
/// `damping ≥ 0`, `mass > 0`, all finite. Outside them the formulas still return numbers,
/// never panic, but they mean nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    /// `k`, force per unit of displacement.
    pub stiffness: f64,
    /// `c`, force per unit of velocity.
    pub damping: f64,
    /// `m`, default 1.
    pub mass: f64,
    /// `x′(0)`, in units of the whole distance per second; default 0.
    pub velocity: f64,
}

impl Default for Spring {
    /// Motion's defaults: stiffness 100, damping 10, mass 1, at rest.
    fn default() -> Self {
        Spring::new(100.0, 10.0)
    }
}

impl Spring {
    /// A spring of unit mass, released at rest.
    pub const fn new(stiffness: f64, damping: f64) -> Spring {
        Spring {
            stiffness,
            damping,
            mass: 1.0,
            velocity: 0.0,
        }
    }

    /// The spring with its preconditions checked: `None` unless `stiffness ≥ 0`,
    /// `damping ≥ 0`, `mass > 0` and `velocity` are finite.
    pub fn try_new(stiffness: f64, damping: f64, mass: f64, velocity: f64) -> Option<Spring> {
        let ok = stiffness.is_finite()
            && damping.is_finite()
            && mass.is_finite()
            && velocity.is_finite()
            && stiffness >= 0.0
            && damping >= 0.0
            && mass > 0.0;
        ok.then_some(Spring {
            stiffness,
            damping,
            mass,
            velocity,
        })
    }

    /// The same spring with another mass.
    pub const fn with_mass(self, mass: f64) -> Spring {
        Spring { mass, ..self }
    }

    /// The same spring released with another initial velocity.
    pub const fn with_velocity(self, velocity: f64) -> Spring {
        Spring { velocity, ..self }
    }

    /// SwiftUI's `Spring(duration:bounce:)`: mass 1, and with `d = settle`
    ///
    /// ```text
    /// stiffness = (2π / d)²
    /// damping   = (1 − bounce) · 4π / d         bounce ≥ 0  (ζ = 1 − bounce)
    /// damping   = 4π / (d · (1 + bounce))       bounce < 0  (ζ = 1 / (1 + bounce))
    /// ```
    ///
    /// so `ω₀ = 2π / d` (the period of the undamped spring is `d`) and bounce 0 is critical
    /// damping. Apple documents the round trip `Spring(duration: 0.5, bounce: 0.3)` →
    /// `(mass, stiffness, damping) = (1.0, 157.9, 17.6)` and `Spring(mass: 1, stiffness: 100,
    /// damping: 10)` → `(duration, bounce) = (0.63, 0.5)`
    /// (developer.apple.com/documentation/swiftui/spring), which this mapping reproduces
    /// (tested). `settle` is in the same time unit as the spring's `τ`.
    ///
    /// Motion (motion.dev, `spring({ visualDuration, bounce })`) uses the same damping ratio
    /// `ζ = 1 − bounce` but `ω₀ = 2π / (1.2 · visualDuration)`: see
    /// [`Spring::from_visual_duration`].
    ///
    /// Preconditions: `settle > 0`, `bounce ∈ [0, 1)` (SwiftUI's negative bounces, down to
    /// `−1` exclusive, give over-damped springs by the second line); see
    /// [`Spring::try_from_bounce`].
    pub fn from_bounce(bounce: f64, settle: f64) -> Spring {
        let omega = TAU / settle;
        let zeta = if bounce >= 0.0 {
            1.0 - bounce
        } else {
            1.0 / (1.0 + bounce)
        };
        Spring::new(omega * omega, 2.0 * zeta * omega)
    }

    /// [`Spring::from_bounce`] with its preconditions checked: `None` unless `settle` is
    /// finite and positive and `bounce ∈ (−1, 1)`.
    pub fn try_from_bounce(bounce: f64, settle: f64) -> Option<Spring> {
        let ok = settle.is_finite() && settle > 0.0 && bounce > -1.0 && bounce < 1.0;
        ok.then(|| Spring::from_bounce(bounce, settle))
    }

    /// Motion's `spring({ visualDuration, bounce })` (motion-dom's
    /// `generators/spring/index.ts`): mass 1,
    /// `stiffness = (2π / (1.2 · visualDuration))²`,
    /// `damping = 2 · max(0.05, min(1, 1 − bounce)) · √stiffness`. Precondition:
    /// `visual_duration > 0`.
    pub fn from_visual_duration(bounce: f64, visual_duration: f64) -> Spring {
        let omega = TAU / (1.2 * visual_duration);
        let zeta = (1.0 - bounce).max(0.05).min(1.0);
        Spring::new(omega * omega, 2.0 * zeta * omega)
    }

    /// SwiftUI's `duration`: `2π √(m / k)`, the period of the undamped spring.
    pub fn duration(&self) -> f64 {
        TAU / self.natural_frequency()
    }

    /// SwiftUI's `bounce`: `1 − ζ` for `ζ ≤ 1`, `1/ζ − 1` above.
    pub fn bounce(&self) -> f64 {
        let zeta = self.damping_ratio();
        if zeta <= 1.0 {
            1.0 - zeta
        } else {
            1.0 / zeta - 1.0
        }
    }

    /// `ω₀ = √(k / m)`, radians per second.
    pub fn natural_frequency(&self) -> f64 {
        (self.stiffness / self.mass).sqrt()
    }

    /// `ζ = c / (2 √(k m))`: below 1 the spring oscillates, 1 is critical, above it creeps.
    pub fn damping_ratio(&self) -> f64 {
        self.damping / (2.0 * (self.stiffness * self.mass).sqrt())
    }

    /// `x(τ)`: 0 at `τ = 0`, tending to 1. `τ < 0` is taken as 0.
    pub fn value(&self, tau: f64) -> f64 {
        self.eval(tau).0
    }

    /// `x′(τ)`, per unit of `τ`: `velocity` at `τ = 0`.
    pub fn deriv(&self, tau: f64) -> f64 {
        self.eval(tau).1
    }

    /// `(x(τ), x′(τ))` together (one exponential, one sine). `τ` is taken in
    /// `[0, f64::MAX]` (NaN as 0), so the result is finite for every spring that meets the
    /// preconditions.
    pub fn eval(&self, tau: f64) -> (f64, f64) {
        let tau = tau.max(0.0).min(f64::MAX);
        let m = self.mass;
        let gamma = self.damping / (2.0 * m);
        let w2 = self.stiffness / m;
        let q = w2 - gamma * gamma;
        let v0 = self.velocity;
        // e^{−γτ}·C and e^{−γτ}·S.
        let (ec, es) = damped_even_odd(gamma, w2, q, tau);
        (
            1.0 - (ec + (gamma - v0) * es),
            v0 * ec + (w2 - gamma * v0) * es,
        )
    }
}

/// `e^{−γτ} C(τ)` and `e^{−γτ} S(τ)` of the module docs, `q = ω₀² − γ²`.
fn damped_even_odd(gamma: f64, w2: f64, q: f64, tau: f64) -> (f64, f64) {
    let z = q * tau * tau;
    if z.abs() < 1.0 {
        // C = Σ (−z)ⁿ/(2n)!, S/τ = Σ (−z)ⁿ/(2n+1)!: 13 terms leave less than 1/26! < 1e-26.
        let (mut c, mut s, mut term_c, mut term_s) = (1.0, 1.0, 1.0, 1.0);
        for n in 1..14 {
            let n = n as f64;
            term_c *= -z / ((2.0 * n - 1.0) * (2.0 * n));
            term_s *= -z / ((2.0 * n) * (2.0 * n + 1.0));
            c += term_c;
            s += term_s;
        }
        let e = (-gamma * tau).exp();
        return (e * c, e * s * tau);
    }
    if q > 0.0 {
        let w = q.sqrt();
        let e = (-gamma * tau).exp();
        if e == 0.0 {
            return (0.0, 0.0);
        }
        let (sin, cos) = (w * tau).sin_cos();
        (e * cos, e * sin / w)
    } else {
        // Over-damped: e^{−γτ} cosh(wτ) = (e^{−r₁τ} + e^{−r₂τ}) / 2, sinh likewise, with the
        // rates r₁ = γ − w = ω₀² / (γ + w) and r₂ = γ + w.
        let w = (-q).sqrt();
        let (r1, r2) = (w2 / (gamma + w), gamma + w);
        let (e1, e2) = ((-r1 * tau).exp(), (-r2 * tau).exp());
        (0.5 * (e1 + e2), 0.5 * (e1 - e2) / w)
    }
}

impl Spring {
    /// The regime, for messages and menus: `"under-damped"`, `"critically damped"` (ζ within 1e-12 of 1) or `"over-damped"`.
    pub fn regime(&self) -> &'static str {
        let zeta = self.damping_ratio();
        if (zeta - 1.0).abs() <= 1e-12 {
            "critically damped"
        } else if zeta < 1.0 {
            "under-damped"
        } else {
            "over-damped"
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Closed forms in each regime written the textbook way, independently of the shared
    /// formula above.
    fn textbook(s: &Spring, t: f64) -> f64 {
        let (k, c, m, v0) = (s.stiffness, s.damping, s.mass, s.velocity);
        let w0 = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let a = -1.0; // y(0)
        let y = if zeta < 1.0 {
            let wd = w0 * (1.0 - zeta * zeta).sqrt();
            let b = (v0 + zeta * w0 * a) / wd;
            (-zeta * w0 * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
        } else if zeta == 1.0 {
            (-w0 * t).exp() * (a + (v0 + w0 * a) * t)
        } else {
            // y = A e^{λ₁t} + B e^{λ₂t}, λ = −ζω₀ ± ω₀√(ζ²−1).
            let r = w0 * (zeta * zeta - 1.0).sqrt();
            let (l1, l2) = (-zeta * w0 + r, -zeta * w0 - r);
            let bb = (v0 - l1 * a) / (l2 - l1);
            let aa = a - bb;
            aa * (l1 * t).exp() + bb * (l2 * t).exp()
        };
        1.0 + y
    }

    fn springs() -> Vec<Spring> {
        vec![
            Spring::new(100.0, 10.0),
            Spring::new(100.0, 20.0), // critical
            Spring::new(100.0, 35.0),
            Spring::new(300.0, 4.0).with_mass(2.0).with_velocity(3.0),
            Spring::new(50.0, 30.0).with_velocity(-4.0),
            Spring::new(10.0, 0.0),
            Spring::from_bounce(0.3, 0.5),
            Spring::from_bounce(0.0, 1.2).with_velocity(2.0),
        ]
    }

    #[test]
    fn starts_at_zero_with_its_velocity() {
        for s in springs() {
            let (x, v) = s.eval(0.0);
            assert_eq!(x, 0.0, "{s:?}");
            assert_eq!(v, s.velocity, "{s:?}");
        }
    }

    #[test]
    fn matches_the_textbook_closed_forms() {
        for s in springs() {
            for k in 0..=400 {
                let t = k as f64 * 0.01;
                let (got, want) = (s.value(t), textbook(&s, t));
                assert!((got - want).abs() <= 1e-12, "{s:?} at {t}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn satisfies_the_differential_equation() {
        // x″ by central differences of the exact x′ (h = 1e-5: truncation h² x⁗/6 and
        // rounding ε/h are both below 1e-8 for these springs' frequencies, ω₀ ≤ 17/s).
        for s in springs() {
            let (c, k, m) = (s.damping, s.stiffness, s.mass);
            let h = 1e-5;
            for i in 1..=300 {
                let t = i as f64 * 0.01;
                let (x, v) = s.eval(t);
                let a = (s.deriv(t + h) - s.deriv(t - h)) / (2.0 * h);
                let residual = a + (c / m) * v + (k / m) * (x - 1.0);
                // Relative to the size of the terms, k/m (the force at unit displacement).
                assert!(
                    residual.abs() <= 1e-6 * (k / m),
                    "{s:?} at {t}: {residual:e}"
                );
                // x′ is the derivative of x.
                let fd = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
                assert!((fd - v).abs() <= 1e-7 * (1.0 + v.abs()), "{s:?} at {t}");
            }
        }
    }

    #[test]
    fn is_continuous_across_critical_damping() {
        for v0 in [0.0, 2.5, -7.0] {
            let crit = Spring::new(100.0, 20.0).with_velocity(v0);
            let under = Spring::new(100.0, 20.0 * (1.0 - 1e-9)).with_velocity(v0);
            let over = Spring::new(100.0, 20.0 * (1.0 + 1e-9)).with_velocity(v0);
            for k in 0..=300 {
                let t = k as f64 * 0.01;
                let (a, b, c) = (under.eval(t), crit.eval(t), over.eval(t));
                // dx/dζ is at most about τ e^{-ω₀τ}·2ω₀ ≤ 1: a change of 2e-8 in ζ moves x
                // by under 2e-8; the computed values differ by no more.
                assert!(
                    (a.0 - b.0).abs() <= 2e-8 && (c.0 - b.0).abs() <= 2e-8,
                    "{t}"
                );
                assert!(
                    (a.1 - b.1).abs() <= 1e-6 && (c.1 - b.1).abs() <= 1e-6,
                    "{t}"
                );
            }
            // And the critical value itself is the textbook (1 + ω₀τ) form, exactly so.
            let w0 = 10.0;
            for k in 0..=100 {
                let t = k as f64 * 0.02;
                let want = 1.0 - (-w0 * t).exp() * (1.0 + (w0 - v0) * t);
                assert!((crit.value(t) - want).abs() <= 1e-14, "{t}");
            }
        }
    }

    #[test]
    fn long_times_settle_without_overflow() {
        for s in [
            Spring::new(1.0, 1e6),
            Spring::new(1e4, 1.0),
            Spring::new(0.0, 3.0),
        ] {
            for t in [1e3, 1e9, 1e300, f64::INFINITY] {
                let (x, v) = s.eval(t);
                assert!(x.is_finite() && v.is_finite(), "{s:?} at {t}");
            }
        }
        // A stiff over-damped spring creeps toward 1 at the slow rate k/c.
        let s = Spring::new(1.0, 1e6);
        let t = 1e6;
        assert!((s.value(t) - (1.0 - (-1.0f64).exp())).abs() < 1e-9);
        // No spring at all: uniform motion at v₀, then the damper's exponential approach.
        let free = Spring::new(0.0, 0.0).with_velocity(2.0);
        assert_eq!(free.value(3.0), 6.0);
        let damped = Spring::new(0.0, 4.0).with_velocity(2.0);
        let want = 2.0 / 4.0 * (1.0 - (-4.0f64 * 1.5).exp());
        assert!((damped.value(1.5) - want).abs() < 1e-14);
    }

    #[test]
    fn from_bounce_is_swiftuis_mapping() {
        // Apple's documented example, to the digits it prints.
        let s = Spring::from_bounce(0.3, 0.5);
        assert_eq!(s.mass, 1.0);
        assert!((s.stiffness - 157.9).abs() < 0.05, "{}", s.stiffness);
        assert!((s.damping - 17.6).abs() < 0.05, "{}", s.damping);
        assert!((s.stiffness - (TAU / 0.5).powi(2)).abs() < 1e-12);
        assert!((s.damping - 0.7 * 4.0 * PI / 0.5).abs() < 1e-12);
        // And back: Spring(mass: 1, stiffness: 100, damping: 10) → (0.63, 0.5).
        let s = Spring::new(100.0, 10.0);
        assert!((s.duration() - 0.63).abs() < 0.005);
        assert!((s.bounce() - 0.5).abs() < 1e-15);
        // The round trip for every bounce, negative ones over-damped.
        for b in [-0.9, -0.5, -0.1, 0.0, 0.1, 0.5, 0.99] {
            let s = Spring::from_bounce(b, 0.8);
            assert!((s.bounce() - b).abs() < 1e-14, "{b}");
            assert!((s.duration() - 0.8).abs() < 1e-14, "{b}");
        }
        assert_eq!(Spring::from_bounce(0.0, 1.0).regime(), "critically damped");
        assert_eq!(Spring::from_bounce(0.2, 1.0).regime(), "under-damped");
        assert_eq!(Spring::from_bounce(-0.2, 1.0).regime(), "over-damped");
        assert!(Spring::try_from_bounce(1.0, 1.0).is_none());
        assert!(Spring::try_from_bounce(0.5, 0.0).is_none());
        assert!(Spring::try_from_bounce(0.5, f64::NAN).is_none());
        assert!(Spring::try_from_bounce(0.5, 2.0).is_some());
        assert!(Spring::try_new(1.0, 1.0, 0.0, 0.0).is_none());
        assert!(Spring::try_new(-1.0, 1.0, 1.0, 0.0).is_none());
        assert!(Spring::try_new(1.0, 1.0, 1.0, 0.0).is_some());
    }

    #[test]
    fn from_visual_duration_is_motions_mapping() {
        let s = Spring::from_visual_duration(0.3, 0.5);
        let root = TAU / (0.5 * 1.2);
        assert!((s.stiffness - root * root).abs() < 1e-12);
        assert!((s.damping - 2.0 * 0.7 * root).abs() < 1e-12);
        // Motion clamps the damping ratio to [0.05, 1].
        assert!((Spring::from_visual_duration(1.0, 0.5).damping_ratio() - 0.05).abs() < 1e-15);
        assert!((Spring::from_visual_duration(-1.0, 0.5).damping_ratio() - 1.0).abs() < 1e-15);
        // visualDuration v is SwiftUI's duration 1.2 v at the same bounce.
        let a = Spring::from_visual_duration(0.25, 0.4);
        let b = Spring::from_bounce(0.25, 0.48);
        assert!((a.stiffness - b.stiffness).abs() < 1e-9 && (a.damping - b.damping).abs() < 1e-12);
    }
}
