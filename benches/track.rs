//! Native benchmark of `Track`: `cargo bench --bench track`.
//!
//! For 10 to 100,000 keys at uneven times, with monotone (PCHIP) handles — stretches that are
//! cubics in time, no solve — and with free Bézier handles of random lengths — a Newton
//! solve of the time cubic per value: `value_at` at 100,000 random times, and
//! `sample_into` of 100,000 evenly spaced times over the whole track. Prints the median of
//! several runs, in ns per value.

mod common;

use common::{median, Rng};
use inbetween::{Extrapolation, Handle, HandleMode, Key, Track};
use std::hint::black_box;

fn track(n: usize, bezier: bool, rng: &mut Rng) -> Track {
    let mut t = 0.0;
    let times: Vec<f64> = (0..n)
        .map(|_| {
            t += 0.2 + rng.next();
            t
        })
        .collect();
    let keys = (0..n)
        .map(|i| {
            let key = Key::scalar(times[i], 100.0 * rng.signed());
            if bezier {
                // Handles up to the whole neighbouring stretch in time (the joint
                // correction scales the longest down), any slope.
                let dt0 = if i > 0 { times[i] - times[i - 1] } else { 1.0 };
                let dt1 = if i + 1 < n {
                    times[i + 1] - times[i]
                } else {
                    1.0
                };
                key.with_handles(HandleMode::Free {
                    in_handle: Handle::scalar(-dt0 * rng.next(), 50.0 * rng.signed()),
                    out_handle: Handle::scalar(dt1 * rng.next(), 50.0 * rng.signed()),
                })
            } else {
                key.with_handles(HandleMode::Monotone)
            }
        })
        .collect();
    Track::new(1, keys, Extrapolation::Constant, Extrapolation::Constant)
}

fn main() {
    println!("| keys | handles | value_at, random times | sample_into, 100,000 values |");
    println!("| ---: | --- | ---: | ---: |");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for n in [10, 100, 1_000, 10_000, 100_000] {
        for bezier in [false, true] {
            let tr = track(n, bezier, &mut rng);
            let (a, b) = (tr.start(), tr.end());
            let times: Vec<f64> = (0..100_000).map(|_| a + (b - a) * rng.next()).collect();
            let random = median(11, || {
                let mut s = 0.0;
                for &t in &times {
                    s += tr.value_at(black_box(t))[0];
                }
                black_box(s);
            });
            let mut out = Vec::with_capacity(100_000);
            let sample = median(31, || {
                out.clear();
                tr.sample_into(black_box(a), b, 100_000, &mut out);
                black_box(&out);
            });
            println!(
                "| {n} | {} | {:.1} ns | {:.1} ns |",
                if bezier { "free bezier" } else { "monotone" },
                random * 1e9 / times.len() as f64,
                sample * 1e9 / 1e5
            );
        }
    }
}
