//! Property tests of `Track` over random keys (native only: proptest needs an OS random
//! source). Each property is checked against an independent computation: the key values
//! themselves, dense sampling, de Casteljau's construction.
#![cfg(not(target_arch = "wasm32"))]

use inbetween::Continuity;
use inbetween::{Extrapolation, Handle, HandleMode, Interpolation, Key, Track};
use proptest::prelude::*;

/// `n` keys at increasing times (gaps 0.05 to 5) with `dim`-component values in ±1000.
fn keys(dim: usize) -> impl Strategy<Value = Vec<(f64, [f64; 4])>> {
    prop::collection::vec(
        (0.05..5.0f64, prop::array::uniform4(-1000.0..1000.0f64)),
        1..12,
    )
    .prop_map(move |raw| {
        let mut t = -3.0;
        raw.into_iter()
            .map(|(gap, mut v)| {
                t += gap;
                v[dim..].iter_mut().for_each(|x| *x = 0.0);
                (t, v)
            })
            .collect()
    })
}

fn modes() -> impl Strategy<Value = HandleMode> {
    prop_oneof![
        Just(HandleMode::Auto),
        Just(HandleMode::AutoClamped),
        Just(HandleMode::Monotone),
        Just(HandleMode::Vector),
        (-1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64).prop_map(|(tension, continuity, bias)| {
            HandleMode::Tcb {
                tension,
                continuity,
                bias,
            }
        }),
    ]
}

fn extrapolations() -> impl Strategy<Value = Extrapolation> {
    prop_oneof![
        Just(Extrapolation::Constant),
        Just(Extrapolation::Linear),
        Just(Extrapolation::Cycle),
        Just(Extrapolation::CycleOffset),
        Just(Extrapolation::Mirror),
    ]
}

fn build(
    dim: usize,
    k: &[(f64, [f64; 4])],
    mode: HandleMode,
    ex: (Extrapolation, Extrapolation),
) -> Track {
    let keys = k
        .iter()
        .map(|&(t, v)| Key::new(t, v).with_handles(mode))
        .collect();
    Track::try_new(dim, keys, ex.0, ex.1).unwrap()
}

/// The times of `count` samples inside stretch `i`, ends excluded.
fn inside(k: &[(f64, [f64; 4])], i: usize, count: usize) -> impl Iterator<Item = f64> + '_ {
    let (a, b) = (k[i].0, k[i + 1].0);
    (1..count).map(move |j| a + (b - a) * j as f64 / count as f64)
}

proptest! {
    #[test]
    fn passes_through_its_keys(dim in 1usize..=4, k in keys(4), mode in modes(), ex in (extrapolations(), extrapolations())) {
        let t = build(dim, &k, mode, ex);
        for (time, v) in &k {
            let got = t.value_at(*time);
            for j in 0..4 {
                let want = if j < dim { v[j] } else { 0.0 };
                // Exactly at the key (the end value of the last stretch is returned as is).
                let tol = 1e-12 * t.value_scale();
                prop_assert!((got[j] - want).abs() <= tol, "{time}: {got:?} vs {v:?}");
            }
        }
    }

    #[test]
    fn clamped_and_monotone_never_overshoot(dim in 1usize..=4, k in keys(4), clamped in any::<bool>()) {
        let mode = if clamped { HandleMode::AutoClamped } else { HandleMode::Monotone };
        let t = build(dim, &k, mode, (Extrapolation::Constant, Extrapolation::Constant));
        for o in t.overshoot() {
            prop_assert_eq!(o.above, [0.0; 4]);
            prop_assert_eq!(o.below, [0.0; 4]);
        }
        for i in 0..k.len().saturating_sub(1) {
            let (a, b) = (k[i].1, k[i + 1].1);
            for time in inside(&k, i, 64) {
                let v = t.value_at(time);
                for j in 0..dim {
                    let (lo, hi) = (a[j].min(b[j]), a[j].max(b[j]));
                    let tol = 1e-12 * a[j].abs().max(b[j].abs()).max(1e-300);
                    prop_assert!(v[j] >= lo - tol && v[j] <= hi + tol, "stretch {i} at {time}: {} outside [{lo}, {hi}]", v[j]);
                }
            }
        }
    }

    #[test]
    fn continuous_where_the_kind_promises(k in keys(1), mode in modes(), linear in any::<bool>()) {
        let keys: Vec<Key> = k.iter().map(|&(t, v)| {
            let key = Key::new(t, v).with_handles(mode);
            if linear { key.with_interpolation(Interpolation::Linear) } else { key }
        }).collect();
        let t = Track::try_new(1, keys, Extrapolation::Constant, Extrapolation::Constant).unwrap();
        let c1 = match mode {
            HandleMode::Tcb { continuity, .. } => continuity == 0.0,
            HandleMode::Vector => false,
            _ => true,
        };
        for j in t.continuity().iter().skip(1).take(k.len().saturating_sub(2)) {
            prop_assert!(j.class >= Continuity::C0, "{j:?}");
            if c1 && !linear {
                prop_assert!(j.class >= Continuity::C1, "{mode:?}: {j:?}");
            }
        }
    }

    #[test]
    fn hold_is_constant_on_each_stretch(k in keys(2)) {
        let keys = k.iter().map(|&(t, v)| Key::new(t, v).with_interpolation(Interpolation::Hold)).collect();
        let t = Track::try_new(2, keys, Extrapolation::Constant, Extrapolation::Constant).unwrap();
        for i in 0..k.len().saturating_sub(1) {
            for time in inside(&k, i, 16) {
                prop_assert_eq!(t.value_at(time), k[i].1);
                prop_assert_eq!(t.deriv(time), [0.0; 4]);
            }
        }
    }

    #[test]
    fn sampling_and_range_agree_with_value_at(
        dim in 1usize..=4, k in keys(4), mode in modes(), ex in (extrapolations(), extrapolations()),
        a in -20.0..20.0f64, b in -20.0..20.0f64, n in 2usize..400,
    ) {
        let t = build(dim, &k, mode, ex);
        let out = t.sample(a, b, n);
        prop_assert_eq!(out.len(), n * dim);
        let r = t.range(a, b);
        let s = t.value_scale().max(k.iter().flat_map(|p| p.1).fold(0.0f64, |m, x| m.max(x.abs())));
        for (i, chunk) in out.chunks(dim).enumerate() {
            let time = if i + 1 == n { b } else { a + (b - a) / (n - 1) as f64 * i as f64 };
            let v = t.value_at(time);
            for j in 0..dim {
                // Offset cycles grow with the cycle count: scale by the value's size too.
                let tol = 1e-10 * s.max(v[j].abs());
                prop_assert!((chunk[j] - v[j]).abs() <= tol, "{time}: {} vs {}", chunk[j], v[j]);
                prop_assert!(v[j] >= r.min[j] - tol && v[j] <= r.max[j] + tol, "{time}: {} outside {r:?}", v[j]);
            }
        }
    }

    #[test]
    fn cycles_repeat(k in keys(1), mode in modes(), x in 0.0..1.0f64, cycles in -1_000_000i64..1_000_000) {
        let t = build(1, &k, mode, (Extrapolation::Cycle, Extrapolation::Cycle));
        let p = t.period();
        if k.len() < 2 {
            return Ok(());
        }
        let local = t.start() + x * p;
        let far = local + cycles as f64 * p;
        let (got, want) = (t.value_at(far)[0], t.value_at(local)[0]);
        // The far time carries its own rounding, |far|·ε/2, times the slope.
        let slack = t.deriv(local)[0].abs() * far.abs() * f64::EPSILON * 4.0;
        prop_assert!((got - want).abs() <= 1e-9 * t.value_scale() + slack, "{got} vs {want}");
    }

    #[test]
    fn free_bezier_stretches_match_de_casteljau(
        k in keys(1),
        handles in prop::collection::vec((0.0..1.5f64, -500.0..500.0f64, 0.0..1.5f64, -500.0..500.0f64), 12),
    ) {
        let n = k.len();
        let keys: Vec<Key> = (0..n).map(|i| {
            let gap = |j: usize| k[j + 1].0 - k[j].0;
            let (fi, dvi, fo, dvo) = handles[i];
            let dt0 = if i > 0 { gap(i - 1) } else { 1.0 };
            let dt1 = if i + 1 < n { gap(i) } else { 1.0 };
            Key::new(k[i].0, k[i].1).with_handles(HandleMode::Free {
                in_handle: Handle::scalar(-fi * dt0, dvi),
                out_handle: Handle::scalar(fo * dt1, dvo),
            })
        }).collect();
        let t = Track::try_new(1, keys, Extrapolation::Constant, Extrapolation::Constant).unwrap();
        for (i, bz) in t.to_bezier().iter().enumerate() {
            let p = bz.points(0);
            // Time never turns back after the correction.
            prop_assert!(p[0][0] <= p[1][0] && p[1][0] <= p[2][0] + 1e-12 && p[2][0] <= p[3][0]);
            for time in inside(&k, i, 32) {
                let at = |s: f64, c: usize| {
                    let u = 1.0 - s;
                    u * u * u * p[0][c] + 3.0 * u * u * s * p[1][c] + 3.0 * u * s * s * p[2][c] + s * s * s * p[3][c]
                };
                let (mut lo, mut hi) = (0.0f64, 1.0f64);
                for _ in 0..200 {
                    let m = 0.5 * (lo + hi);
                    if at(m, 0) < time { lo = m } else { hi = m }
                }
                let want = at(0.5 * (lo + hi), 1);
                let got = t.value_at(time)[0];
                let slope = t.deriv(time)[0].abs();
                let tol = 1e-11 * t.value_scale() + slope * (p[3][0] - p[0][0]) * 1e-13;
                prop_assert!((got - want).abs() <= tol, "stretch {i} at {time}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn every_output_is_finite(
        dim in 1usize..=4, k in keys(4), mode in modes(), ex in (extrapolations(), extrapolations()),
        times in prop::collection::vec(-1e12..1e12f64, 8),
    ) {
        let t = build(dim, &k, mode, ex);
        for &time in &times {
            prop_assert!(t.value_at(time).iter().all(|x| x.is_finite()));
            prop_assert!(t.deriv(time).iter().all(|x| x.is_finite()));
        }
        prop_assert!(t.continuity().iter().all(|j| !j.value_jump.is_nan() && !j.slope_jump.is_nan()));
        let r = t.range(times[0], times[1]);
        prop_assert!(r.min.iter().chain(&r.max).all(|x| x.is_finite()));
    }
}
