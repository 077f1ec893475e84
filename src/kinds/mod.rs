//! The spline kinds: each file turns a spec's points into segments `T · M · G`.

pub mod bezier;
pub mod bspline;
pub mod catmull_rom;
pub mod hermite;
pub mod linear;
pub mod natural;

use crate::spec::error::SpecError;

/// The error for too few points, or a count that does not fit the kind.
pub(crate) fn check_count(n: usize, ok: bool, rule: &str) -> Result<(), SpecError> {
    if ok {
        Ok(())
    } else {
        Err(SpecError::new("points", format!("{rule}, got {n}")))
    }
}

/// The index `i` wrapped into `[0, n)`, for closed curves (`i` may be −1).
#[inline]
pub(crate) fn wrap(i: isize, n: usize) -> usize {
    i.rem_euclid(n as isize) as usize
}
