//! Limits on the size of specs ([`inbetween::MAX_POINTS`]): each list is counted before
//! anything proportional to it is built. A counting allocator measures what a rejected
//! spec costs: the error message, no more. Native only (the allocator is the host's).
#![cfg(not(target_arch = "wasm32"))]

use inbetween::Data;
use inbetween::{Animation, AnimationSpec};
use inbetween::{Curve, CurveSpec, Kind, SpecError, MAX_POINTS};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting the bytes this thread asks for.
struct Counting;

thread_local! {
    static ASKED: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ASKED.with(|a| a.set(a.get() + layout.size()));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// `f`'s result and the bytes it allocated on this thread.
fn measured<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ASKED.with(Cell::get);
    let out = f();
    (out, ASKED.with(Cell::get) - before)
}

fn rows(n: usize, width: usize) -> Data {
    Data::Rows {
        width,
        values: vec![1.0; n * width],
    }
}

fn object(fields: Vec<(&str, Data)>) -> Data {
    Data::Object(
        fields
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
    )
}

fn curve_data(points: Data) -> Data {
    object(vec![
        ("kind", Data::String("natural".into())),
        ("points", points),
    ])
}

/// A rejected spec allocates its error and nothing proportional to the input.
#[track_caller]
fn rejected<T>(f: impl FnOnce() -> Result<T, SpecError>, message: &str) {
    let (r, bytes) = measured(f);
    match r {
        Ok(_) => panic!("accepted, expected {message}"),
        Err(e) => assert_eq!(e.to_string(), message),
    }
    assert!(bytes < 4096, "{bytes} bytes allocated before the error");
}

#[test]
fn too_many_points_are_refused_before_they_are_copied() {
    let n = MAX_POINTS + 1;
    let too_many = format!("points: at most {MAX_POINTS} points, got {n}");
    let d = curve_data(rows(n, 2));
    rejected(|| CurveSpec::from_data(d), &too_many);
    // Irregular rows are copied one by one when read: counted first all the same.
    let mut items: Vec<Data> = (0..n).map(|_| Data::Numbers(vec![1.0, 2.0])).collect();
    items[n - 1] = Data::Null;
    let d = curve_data(Data::Array(items));
    rejected(|| CurveSpec::from_data(d), &too_many);
    let mut d = curve_data(rows(3, 2));
    if let Data::Object(f) = &mut d {
        f[0].1 = Data::String("hermite".into());
        f.push(("tangents".into(), rows(n, 2)));
    }
    rejected(
        || CurveSpec::from_data(d),
        &format!("tangents: at most {MAX_POINTS} tangents, got {n}"),
    );
    // A spec built in Rust rather than read is checked when the curve is built.
    let spec = CurveSpec::new(Kind::Linear, 2, vec![0.5; 2 * n]);
    rejected(|| Curve::new(&spec), &too_many);
}

#[test]
fn animation_lists_are_limited_too() {
    let n = MAX_POINTS + 1;
    let path = || curve_data(rows(4, 2));
    let spec = |field: &str, d: Data| {
        object(vec![
            ("path", path()),
            ("duration", Data::Number(1.0)),
            (field, d),
        ])
    };
    let d = object(vec![
        ("path", curve_data(rows(n, 3))),
        ("duration", Data::Number(1.0)),
    ]);
    rejected(
        || AnimationSpec::from_data(d),
        &format!("path.points: at most {MAX_POINTS} points, got {n}"),
    );
    // A closed path of MAX_POINTS points has MAX_POINTS + 1 key times.
    let d = spec("keyTimes", Data::Numbers(vec![0.0; n + 1]));
    rejected(
        || AnimationSpec::from_data(d),
        &format!("keyTimes: at most {n} times, got {}", n + 1),
    );
    let d = spec("rotations", rows(n, 4));
    rejected(
        || AnimationSpec::from_data(d),
        &format!("rotations: at most {MAX_POINTS} rotations, got {n}"),
    );
    let d = spec("rotations", Data::Numbers(vec![0.0; n]));
    rejected(
        || AnimationSpec::from_data(d),
        &format!("rotations: at most {MAX_POINTS} rotations, got {n}"),
    );
    let d = spec("channels", object(vec![("scale", rows(n, 2))]));
    rejected(
        || AnimationSpec::from_data(d),
        &format!("channels.scale: at most {MAX_POINTS} values, got {n}"),
    );
}

/// The limit itself is accepted (linear: the kind does not matter to the count).
#[test]
fn a_million_points_build() {
    let points: Vec<f64> = (0..2 * MAX_POINTS).map(|i| (i % 7) as f64).collect();
    let line = |points| {
        object(vec![
            ("kind", Data::String("linear".into())),
            ("points", points),
        ])
    };
    let d = line(Data::Rows {
        width: 2,
        values: points,
    });
    let c = Curve::new(&CurveSpec::from_data(d).unwrap()).unwrap();
    assert_eq!(c.segment_count(), MAX_POINTS - 1);
    // Read at the limit (building it is the curve's work again, slow in a debug build).
    let spec = AnimationSpec::from_data(object(vec![
        ("path", line(rows(MAX_POINTS, 2))),
        ("duration", Data::Number(1.0)),
        ("keyTimes", Data::Numbers(vec![0.5; MAX_POINTS])),
        ("rotations", Data::Numbers(vec![0.5; MAX_POINTS])),
        ("channels", object(vec![("scale", rows(MAX_POINTS, 2))])),
    ]));
    assert!(spec.is_ok());
    let small = AnimationSpec::from_data(object(vec![
        ("path", line(rows(3, 2))),
        ("duration", Data::Number(1.0)),
        ("rotations", Data::Numbers(vec![0.5; 3])),
    ]));
    assert!(Animation::new(&small.unwrap()).is_ok());
}
