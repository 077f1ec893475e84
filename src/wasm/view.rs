//! The view arena: the one buffer `stateView` and `statesView` write into and return a
//! `Float64Array` view of, shared by every animation.
//!
//! A view is valid until the next call into inbetween, which may overwrite it (the next view
//! call) or detach it (a call that grows wasm memory). A view held longer, and written into,
//! must not corrupt anything: so the arena is only ever used for views, never freed and
//! never shrunk. When a call needs more room it is grown geometrically, to twice its size
//! but never past the largest view there can be ([`MAX_VIEW_NUMBERS`]), and the outgrown
//! buffer is leaked on purpose rather than freed, so no later allocation can reuse the
//! memory an old view still points at. The outgrown buffers add up to less than the arena
//! itself, so all of them together stay within twice [`MAX_VIEW_NUMBERS`] (7 MiB).

use super::MAX_VIEW_NUMBERS;
use js_sys::Float64Array;
use std::cell::UnsafeCell;

/// The arena's buffer (its length is its capacity).
struct Arena(UnsafeCell<Vec<f64>>);

// SAFETY: wasm32-unknown-unknown (built without the atomics feature) has one thread.
unsafe impl Sync for Arena {}

static ARENA: Arena = Arena(UnsafeCell::new(Vec::new()));

/// The smallest arena: a 3D state is 7 numbers.
const MIN_LEN: usize = 64;

/// `fill` writes `len` numbers into the arena; returns a view of them.
///
/// `fill` must not call into JS, so that nothing can re-enter the arena while it is
/// borrowed here.
pub fn view(len: usize, fill: impl FnOnce(&mut [f64])) -> Float64Array {
    // SAFETY: one thread, and no re-entry (above): this is the only reference.
    let arena = unsafe { &mut *ARENA.0.get() };
    if arena.len() < len {
        // Doubling, but never past the largest view there can be.
        let grown = len
            .max((2 * arena.len()).min(MAX_VIEW_NUMBERS))
            .max(MIN_LEN);
        // Leaked, not freed: a stale view may still point at it (see the module's docs).
        std::mem::forget(std::mem::replace(arena, vec![0.0; grown]));
    }
    let out = &mut arena[..len];
    fill(out);
    // SAFETY: the view aliases arena memory, which is never freed, reallocated or used for
    // anything but views; nothing allocates between here and the return to JS.
    unsafe { Float64Array::view(out) }
}

/// The scratch buffer of [`copied`]: reused by every call, so a result is written into
/// memory that is already there rather than a new allocation, zeroed, then freed.
struct Scratch(UnsafeCell<Vec<f64>>);

// SAFETY: as for the arena, one thread.
unsafe impl Sync for Scratch {}

static SCRATCH: Scratch = Scratch(UnsafeCell::new(Vec::new()));

/// The largest result kept in the scratch buffer (1 MB); a larger one gets its own, freed
/// after the call, so that one big call does not hold its memory for good.
const SCRATCH_MAX: usize = 1 << 17;

/// `fill` appends a result to an empty vector; returns a copy of it in a new
/// `Float64Array`, which JS owns. No view escapes, so unlike [`view`]'s, the result is the
/// caller's to keep.
///
/// `fill` must not call into JS (nothing may re-enter the scratch buffer while it is
/// borrowed here).
pub fn copied(fill: impl FnOnce(&mut Vec<f64>)) -> Float64Array {
    // SAFETY: one thread, and no re-entry (above): this is the only reference.
    let scratch = unsafe { &mut *SCRATCH.0.get() };
    scratch.clear();
    fill(scratch);
    let out = Float64Array::from(&scratch[..]);
    if scratch.capacity() > SCRATCH_MAX {
        *scratch = Vec::new();
    }
    out
}
