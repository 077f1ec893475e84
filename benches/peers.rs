//! inbetween against the Rust crates a native user would pick instead, on the same inputs:
//! `cargo bench --bench peers`. Median of several runs after a warm-up; ratios are peer time
//! over ours (above 1× means inbetween is faster). Flattening is in `benches/flatten.rs`.
//!
//! * eval: 1,000,000 points of a 100-segment Bézier chain, against kurbo's `CubicBez::eval`;
//! * arc length: 2,000 cubics, against kurbo's `arclen` at the same accuracy (1e-12 of each
//!   cubic's control polygon), with the largest disagreement between the two;
//! * Catmull-Rom sampling: 1,000,000 points over 10 to 100,000 keys, against the `splines`
//!   crate (one spline per coordinate, as it interpolates scalars).

mod common;

use common::{median, Rng};
use inbetween::{Curve, CurveSpec, Kind};
use kurbo::{ParamCurve, ParamCurveArclen, Point};
use splines::{Interpolation, Key, Spline};
use std::hint::black_box;
use std::time::Instant;

fn keys(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = i as f64 * 0.7;
            [i as f64 * 10.0 + 30.0 * a.sin(), 200.0 * (a * 0.31).cos()]
        })
        .collect()
}

fn row(what: &str, ours: f64, peer: f64, note: &str) {
    println!(
        "| {what} | {:.3} | {:.3} | {:.2}× | {note} |",
        ours * 1e3,
        peer * 1e3,
        peer / ours
    );
}

fn main() {
    // Half a second of work first, so that the first row does not run at a lower clock.
    let start = Instant::now();
    let mut spin = 0.0f64;
    while start.elapsed().as_secs_f64() < 0.5 {
        spin = black_box(spin.sin() + 1.0);
    }
    println!("| operation | inbetween (ms) | peer (ms) | peer / ours | note |");
    println!("| --- | ---: | ---: | ---: | --- |");

    // Eval: a Bézier chain of 100 cubics, 1,000,000 points evenly in the curve's parameter.
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let chain: Vec<[f64; 2]> = (0..301)
        .map(|_| [500.0 * rng.signed(), 500.0 * rng.signed()])
        .collect();
    let curve = Curve::new(&CurveSpec::from_2d(Kind::Bezier, &chain)).unwrap();
    let cubics: Vec<kurbo::CubicBez> = chain
        .windows(4)
        .step_by(3)
        .map(|w| {
            let p = |i: usize| Point::new(w[i][0], w[i][1]);
            kurbo::CubicBez::new(p(0), p(1), p(2), p(3))
        })
        .collect();
    const N: usize = 1_000_000;
    let mut out = Vec::with_capacity(2 * N);
    let ours = median(15, || {
        out.clear();
        curve.sample_into(N, &mut out);
        black_box(&out);
    });
    let mut pts: Vec<Point> = Vec::with_capacity(N);
    let peer = median(15, || {
        pts.clear();
        let m = cubics.len();
        for k in 0..N {
            let u = k as f64 / (N - 1) as f64 * m as f64;
            let i = (u as usize).min(m - 1);
            pts.push(cubics[i].eval(u - i as f64));
        }
        black_box(&pts);
    });
    row(
        "eval 1,000,000 points of 100 cubics",
        ours,
        peer,
        "kurbo CubicBez::eval per point",
    );

    // Arc length of 2,000 cubics at the same relative accuracy.
    let set: Vec<[[f64; 2]; 4]> = (0..2000)
        .map(|_| std::array::from_fn(|_| [400.0 * rng.signed(), 400.0 * rng.signed()]))
        .collect();
    let ours_curves: Vec<Curve> = set
        .iter()
        .map(|c| Curve::new(&CurveSpec::from_2d(Kind::Bezier, c)).unwrap())
        .collect();
    let kurbo_cubics: Vec<kurbo::CubicBez> = set
        .iter()
        .map(|c| {
            let p = |i: usize| Point::new(c[i][0], c[i][1]);
            kurbo::CubicBez::new(p(0), p(1), p(2), p(3))
        })
        .collect();
    let accuracy: Vec<f64> = ours_curves
        .iter()
        .map(|c| 1e-12 * c.segments()[0].bez.polygon_length())
        .collect();
    let mut lengths = vec![0.0; set.len()];
    let ours = median(9, || {
        for (l, c) in lengths.iter_mut().zip(&set) {
            // A fresh curve each time: its arc-length table is built once and cached.
            let spec = CurveSpec::from_2d(Kind::Bezier, c);
            *l = Curve::new(&spec).unwrap().length();
        }
        black_box(&lengths);
    });
    let build = median(9, || {
        for c in &set {
            let spec = CurveSpec::from_2d(Kind::Bezier, c);
            black_box(Curve::new(&spec).unwrap());
        }
    });
    let mut kl = vec![0.0; set.len()];
    let peer = median(9, || {
        for ((l, c), a) in kl.iter_mut().zip(&kurbo_cubics).zip(&accuracy) {
            *l = c.arclen(*a);
        }
        black_box(&kl);
    });
    let worst = lengths
        .iter()
        .zip(&kl)
        .map(|(a, b)| ((a - b) / b).abs())
        .fold(0.0, f64::max);
    row(
        "arc length of 2,000 cubics",
        ours - build,
        peer,
        &format!("kurbo arclen(1e-12 · polygon); largest relative disagreement {worst:.1e}"),
    );

    // Catmull-Rom sampling from 10 to 100,000 keys.
    for n in [10, 100, 1_000, 10_000, 100_000] {
        let pts = keys(n);
        let c = Curve::new(&CurveSpec::from_2d(Kind::CatmullRom, &pts)).unwrap();
        let ours = median(9, || {
            out.clear();
            c.sample_into(N, &mut out);
            black_box(&out);
        });
        let spline = |d: usize| {
            Spline::from_vec(
                pts.iter()
                    .enumerate()
                    .map(|(i, p)| Key::new(i as f64, p[d], Interpolation::CatmullRom))
                    .collect(),
            )
        };
        let (sx, sy) = (spline(0), spline(1));
        let mut xy: Vec<f64> = Vec::with_capacity(2 * N);
        let peer = median(9, || {
            xy.clear();
            // splines samples between the second key and the one before last.
            for k in 0..N {
                let t = 1.0 + (n - 3) as f64 * k as f64 / (N - 1) as f64;
                xy.push(sx.sample(t).unwrap_or(0.0));
                xy.push(sy.sample(t).unwrap_or(0.0));
            }
            black_box(&xy);
        });
        row(
            &format!("catmull-rom sample 1,000,000 points, {n} keys"),
            ours,
            peer,
            "splines: Spline<f64, f64> per coordinate",
        );
    }
}
