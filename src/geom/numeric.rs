//! The numeric toolkit the layers share, each tool with its tolerances as arguments:
//!
//! * [`solve_increasing`]: Newton's method for a root of an increasing function, kept inside
//!   a shrinking bracket by bisection (the safeguarded Newton of *Numerical Recipes*,
//!   `rtsafe`, §9.4), with an early end where a step's own error bound is small enough;
//! * [`gauss_legendre8`] and [`gauss_legendre5`]: Gauss–Legendre quadrature on `[a, b]`
//!   (Abramowitz & Stegun, table 25.4);
//! * [`halve_until`]: adaptive halving of an interval until a test is met on every piece.

/// When [`solve_increasing`] stops. Each test is skipped by a 0 (and `value` 0 still ends
/// on an exact root).
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// `|f(x)| ≤ value` ends the solve at `x`.
    pub value: f64,
    /// A Newton step from `x` whose own error bound, `max|f″| f(x)² / (2 f′(x)²)` over the
    /// step, is at most this ends at the step's end, without evaluating `f` there.
    pub step_error: f64,
    /// A step of at most this (in `x`) ends at the step's end.
    pub step: f64,
    /// A bracket at most this wide ends at the next `x`.
    pub width: f64,
    /// The most evaluations of `f`.
    pub iterations: u32,
}

/// The `x ∈ [lo, hi]` where the increasing `f` crosses zero, from `x0`, and the number of
/// evaluations of `f` it took.
///
/// Each step evaluates `f(x)` and, unless that ends it, narrows the bracket to the side of
/// `x` the sign says, then takes the Newton step `x − f/f′` if `f′(x) > 0` and the step
/// stays strictly inside the bracket, else bisects. `bound(x)` is a bound on `|f″|` near `x`
/// (its larger value at the step's two ends is used, as for a function whose `|f″|` is
/// largest at an end, such as one with a linear `f″`): return `f64::INFINITY` to never end
/// early. `slope(x)` is only called right after `f(x)`, at the same `x` (so `f` may compute
/// both and keep the slope for it). The tests of [`Tolerance`] come in its fields' order. After `iterations`, the last
/// `x` is returned.
pub fn solve_increasing(
    mut f: impl FnMut(f64) -> f64,
    mut slope: impl FnMut(f64) -> f64,
    mut bound: impl FnMut(f64) -> f64,
    x0: f64,
    (mut lo, mut hi): (f64, f64),
    tol: &Tolerance,
) -> (f64, u32) {
    let mut x = x0;
    for n in 1..=tol.iterations {
        let v = f(x);
        if v.abs() <= tol.value {
            return (x, n);
        }
        if v < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let d = slope(x);
        let newton = x - v / d;
        let next = if d > 0.0 && newton > lo && newton < hi {
            // After the step |f| ≤ max|f″| v² / (2 d²): within `step_error`, the step's end
            // is the answer without another evaluation.
            let b = bound(x).max(bound(newton));
            if b * v * v <= 2.0 * tol.step_error * d * d {
                return (newton, n);
            }
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= tol.step || hi - lo <= tol.width {
            return (next, n);
        }
        x = next;
    }
    (x, tol.iterations)
}

/// 8-point Gauss–Legendre nodes on [−1, 1] (positive half) and weights.
pub const GL8_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
/// The weights of [`GL8_X`].
pub const GL8_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// 5-point Gauss–Legendre nodes (positive half, centre first) and weights.
pub const GL5_X: [f64; 3] = [0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
/// The weights of [`GL5_X`].
pub const GL5_W: [f64; 3] = [
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
];

/// `∫ₐᵇ g` by 8-point Gauss–Legendre: exact for polynomials of degree 15.
#[inline]
pub fn gauss_legendre8(mut g: impl FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sum = 0.0;
    for k in 0..4 {
        let dx = h * GL8_X[k];
        sum += GL8_W[k] * (g(c - dx) + g(c + dx));
    }
    sum * h
}

/// `∫ₐᵇ g` by 5-point Gauss–Legendre: exact for polynomials of degree 9.
#[inline]
pub fn gauss_legendre5(mut g: impl FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sum = GL5_W[0] * g(c);
    for k in 1..3 {
        let dx = h * GL5_X[k];
        sum += GL5_W[k] * (g(c - dx) + g(c + dx));
    }
    sum * h
}

/// Halve `[a, b]` while `strays(a, b)` says a piece is not yet within its tolerance, at most
/// `max_depth` times, and call `accept(b)` with the end of every piece kept, in order (the
/// start `a` is the caller's). The pieces are the leaves of a binary tree of depth at most
/// `max_depth`, so at most `2^max_depth` of them.
pub fn halve_until(
    a: f64,
    b: f64,
    max_depth: u32,
    strays: &mut impl FnMut(f64, f64) -> bool,
    accept: &mut impl FnMut(f64),
) {
    if max_depth > 0 && strays(a, b) {
        let m = 0.5 * (a + b);
        halve_until(a, m, max_depth - 1, strays, accept);
        halve_until(m, b, max_depth - 1, strays, accept);
    } else {
        accept(b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_weights_sum_to_two_and_integrate_degree_15() {
        let w: f64 = GL8_W.iter().sum::<f64>() * 2.0;
        assert!((w - 2.0).abs() < 1e-15);
        // ∫₋₁¹ x¹⁴ dx = 2/15.
        let s: f64 = (0..4).map(|k| 2.0 * GL8_W[k] * GL8_X[k].powi(14)).sum();
        assert!((s - 2.0 / 15.0).abs() < 1e-15);
        assert!((gauss_legendre8(|x| x.powi(14), -1.0, 1.0) - 2.0 / 15.0).abs() < 1e-15);
        // ∫₀¹ x⁸ dx = 1/9.
        assert!((gauss_legendre5(|x| x.powi(8), 0.0, 1.0) - 1.0 / 9.0).abs() < 1e-15);
    }

    #[test]
    fn the_solver_meets_each_tolerance() {
        // x³ + x − 1 = 0 at x ≈ 0.6823278038280193.
        let root = 0.682_327_803_828_019_3;
        let tol = Tolerance {
            value: 1e-15,
            step_error: 0.0,
            step: 0.0,
            width: 0.0,
            iterations: 100,
        };
        let f = |x: f64| x * x * x + x - 1.0;
        let (x, n) = solve_increasing(
            f,
            |x| 3.0 * x * x + 1.0,
            |_| f64::INFINITY,
            0.0,
            (0.0, 1.0),
            &tol,
        );
        assert!((x - root).abs() < 1e-15 && n < 10, "{x} {n}");
        // A slope of 0 at the start bisects; a bound ends on the step.
        let early = Tolerance {
            step_error: 1e-12,
            ..tol
        };
        let (y, m) = solve_increasing(
            f,
            |x| 3.0 * x * x + 1.0,
            |x| 6.0 * x.abs(),
            0.5,
            (0.0, 1.0),
            &early,
        );
        assert!(f(y).abs() <= 1e-12 && m <= n, "{y} {m}");
        let (z, _) = solve_increasing(
            |x| x - 0.25,
            |_| 0.0,
            |_| 0.0,
            1.0,
            (0.0, 1.0),
            &Tolerance {
                width: 1e-12,
                ..tol
            },
        );
        assert!((z - 0.25).abs() <= 1e-12);
    }

    #[test]
    fn halving_stops_at_its_depth_and_keeps_the_order() {
        let mut ends = Vec::new();
        halve_until(0.0, 1.0, 3, &mut |_, _| true, &mut |b| ends.push(b));
        assert_eq!(ends, (1..=8).map(|k| k as f64 / 8.0).collect::<Vec<_>>());
        ends.clear();
        halve_until(0.0, 1.0, 10, &mut |a, b| b - a > 0.3, &mut |b| ends.push(b));
        assert_eq!(ends, [0.25, 0.5, 0.75, 1.0]);
    }
}
