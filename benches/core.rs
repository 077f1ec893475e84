//! Native benchmark of the interpolation core: `cargo bench --bench core`.
//!
//! Prints the median of several timed runs after a warm-up, for sampling a 100-key
//! Catmull-Rom curve (by `u` and equally spaced) and for building natural splines of
//! growing size.

mod common;

use common::median;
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
