//! Native benchmark of the interpolation core: `cargo bench --bench core`.
//!
//! Prints the median of several timed runs after a warm-up, for sampling a 100-key
//! Catmull-Rom curve (by `u` and equally spaced), for the nearest point (on single random
//! cubics and on that curve) and for building natural splines of growing size.

mod common;

use common::{median, Rng};
use glam::DVec3;
use inbetween::{Curve, CurveSpec, Kind};
use std::hint::black_box;

/// `n` keys on a wobbly loop, deterministic.
fn keys(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = i as f64 * 0.7;
            [
                i as f64 * 10.0 + 30.0 * a.sin(),
                200.0 * (a * 0.31).cos() + 20.0 * (a * 3.0).sin(),
            ]
        })
        .collect()
}

fn main() {
    let c = Curve::new(&CurveSpec::from_2d(Kind::CatmullRom, &keys(100))).unwrap();
    let mut out = Vec::with_capacity(2_000_000);
    let s = median(15, || {
        out.clear();
        c.sample_into(1_000_000, &mut out);
        black_box(&out);
    });
    println!(
        "sample: 1,000,000 points of a 100-key catmull-rom: {:.2} ms, {:.0} M points/s",
        s * 1e3,
        1e-6 / s * 1e6
    );

    let s = median(15, || {
        out.clear();
        c.sample_evenly_into(10_000, &mut out);
        black_box(&out);
    });
    println!(
        "sample_evenly: 10,000 points of the same curve: {:.3} ms, {:.0} ns per point",
        s * 1e3,
        s * 1e9 / 1e4
    );

    // Nearest point: 2,000 random cubics, one target each near its control polygon (as in
    // bench/peers.mjs), curves built beforehand; then 1,000 targets on the 100-key curve.
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let cubics: Vec<Curve> = (0..2000)
        .map(|_| {
            let p: [[f64; 2]; 4] =
                std::array::from_fn(|_| [400.0 * rng.signed(), 400.0 * rng.signed()]);
            Curve::new(&CurveSpec::from_2d(Kind::Bezier, &p)).unwrap()
        })
        .collect();
    let targets: Vec<DVec3> = (0..2000)
        .map(|_| DVec3::new(400.0 * rng.signed(), 400.0 * rng.signed(), 0.0))
        .collect();
    let s = median(15, || {
        for (c, p) in cubics.iter().zip(&targets) {
            black_box(c.nearest(black_box(*p)));
        }
    });
    println!(
        "nearest: one point on each of 2,000 random cubics: {:.0} ns per call",
        s * 1e9 / 2000.0
    );
    let along: Vec<DVec3> = (0..1000)
        .map(|k| {
            let q = c.point_at(k as f64 / 999.0);
            q + DVec3::new(40.0 * rng.signed(), 40.0 * rng.signed(), 0.0)
        })
        .collect();
    let s = median(15, || {
        for p in &along {
            black_box(c.nearest(black_box(*p)));
        }
    });
    println!(
        "nearest: 1,000 points near the 100-key catmull-rom: {:.0} ns per call",
        s * 1e9 / 1000.0
    );

    let mut last = 0.0;
    for n in [1_000, 10_000, 100_000] {
        let spec = CurveSpec::from_2d(Kind::Natural, &keys(n));
        let s = median(9, || {
            black_box(Curve::new(black_box(&spec)).unwrap());
        });
        let ratio = if last > 0.0 {
            format!(", {:.1}× the previous", s / last)
        } else {
            String::new()
        };
        println!("natural build, {n:>7} keys: {:.3} ms{ratio}", s * 1e3);
        last = s;
    }
}
