//! The one error type: a specification that breaks a rule, naming the field.

use crate::export::number::Num;
use crate::subdivision::FlattenError;
use std::fmt;

/// A rejected specification or argument: `field` names what was wrong (`points[3][1]`,
/// `keyTimes`, `count`), `rule` says what it must be.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpecError {
    /// What was wrong: `points[3][1]`, `keyTimes`, `count`.
    pub field: String,
    /// What it must be.
    pub rule: String,
}

impl SpecError {
    /// The error naming `field`, with its `rule`.
    pub fn new(field: impl Into<String>, rule: impl Into<String>) -> Self {
        SpecError {
            field: field.into(),
            rule: rule.into(),
        }
    }

    /// The same error one level down: `points` inside `path` becomes `path.points`.
    pub fn within(self, parent: &str) -> Self {
        let field = if self.field.starts_with('[') || self.field.is_empty() {
            format!("{parent}{}", self.field)
        } else {
            format!("{parent}.{}", self.field)
        };
        SpecError { field, ..self }
    }

    /// An error about a whole object (an empty `field`) named `name`; others unchanged.
    pub fn or_whole(self, name: &str) -> Self {
        if self.field.is_empty() {
            SpecError::new(name, self.rule)
        } else {
            self
        }
    }
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.rule)
        } else {
            write!(f, "{}: {}", self.field, self.rule)
        }
    }
}

impl std::error::Error for SpecError {}

impl From<FlattenError> for SpecError {
    fn from(e: FlattenError) -> Self {
        SpecError::new(e.field, e.rule)
    }
}

/// `Ok(x)` when `x` is finite, else an error naming `field`.
pub(crate) fn finite(field: &str, x: f64) -> Result<f64, SpecError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(SpecError::new(
            field,
            format!("must be a finite number, got {}", Num(x)),
        ))
    }
}

/// A count argument given as a JS number: an integer in `[lo, hi]` (read by the binding).
#[cfg_attr(not(all(target_arch = "wasm32", feature = "js")), allow(dead_code))]
pub(crate) fn count(field: &str, x: f64, lo: usize, hi: usize) -> Result<usize, SpecError> {
    if x.fract() != 0.0 || !(lo as f64..=hi as f64).contains(&x) {
        return Err(SpecError::new(
            field,
            format!("must be an integer in [{lo}, {hi}], got {}", Num(x)),
        ));
    }
    Ok(x as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_field() {
        let e = SpecError::new("points[2]", "must have 2 or 3 coordinates");
        assert_eq!(e.to_string(), "points[2]: must have 2 or 3 coordinates");
        assert_eq!(e.clone().within("path").field, "path.points[2]");
        assert_eq!(
            SpecError::new("[1]", "x").within("tangents").field,
            "tangents[1]"
        );
    }

    #[test]
    fn count_rejects_what_u32_would_silently_accept() {
        assert!(count("count", 2.5, 2, 10).is_err());
        assert!(count("count", -1.0, 2, 10).is_err());
        assert!(count("count", f64::NAN, 2, 10).is_err());
        assert!(count("count", 11.0, 2, 10).is_err());
        assert_eq!(count("count", 10.0, 2, 10), Ok(10));
        assert!(finite("u", f64::INFINITY)
            .unwrap_err()
            .to_string()
            .starts_with("u: "));
    }
}
