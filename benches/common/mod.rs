//! Helpers shared by the native benchmarks.
#![allow(dead_code)]

use std::time::Instant;

/// Median seconds of `runs` calls of `f`, after one warm-up call.
pub fn median<F: FnMut()>(runs: usize, mut f: F) -> f64 {
    f();
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

/// A deterministic generator (xorshift) of numbers in `[0, 1)`.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A number in `[-1, 1)`.
    pub fn signed(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }

    /// A point in `[0, scale)²`.
    pub fn point(&mut self, scale: f64) -> [f64; 2] {
        [self.next() * scale, self.next() * scale]
    }
}
