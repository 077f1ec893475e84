//! Numbers in text: error messages, SVG paths, CSS and glTF all write an `f64` the way
//! JavaScript's `String(x)` does (ECMA-262 `Number::toString`): the shortest digits that
//! read back as the same `f64`, positional for `1e-6 ≤ |x| < 1e21`, else `1.5e+21`, and
//! `NaN`, `Infinity`, `-Infinity`.
//!
//! The shortest digits come from [zmij](https://docs.rs/zmij) (Schubfach), whose tables are
//! 200 bytes when optimized for size: `std`'s float formatting would add about 20 KB to the
//! wasm download.

use std::fmt;

/// An `f64` that displays as JavaScript prints it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "Infinity" } else { "-Infinity" });
        }
        if x == 0.0 {
            return f.write_str("0"); // and -0, as in JS
        }
        let mut buffer = zmij::Buffer::new();
        let (digits, n) = decimal(buffer.format_finite(x.abs()));
        let digits = digits.as_slice();
        if x < 0.0 {
            f.write_str("-")?;
        }
        // The value is 0.d₁d₂…d_k × 10ⁿ.
        let k = digits.len() as i32;
        let zeros =
            |f: &mut fmt::Formatter<'_>, count: i32| (0..count).try_for_each(|_| f.write_str("0"));
        if (k..=21).contains(&n) {
            f.write_str(ascii(digits))?;
            zeros(f, n - k)
        } else if (1..=21).contains(&n) {
            let (int, frac) = digits.split_at(n as usize);
            write!(f, "{}.{}", ascii(int), ascii(frac))
        } else if (-5..=0).contains(&n) {
            f.write_str("0.")?;
            zeros(f, -n)?;
            f.write_str(ascii(digits))
        } else {
            let (first, rest) = digits.split_at(1);
            f.write_str(ascii(first))?;
            if !rest.is_empty() {
                write!(f, ".{}", ascii(rest))?;
            }
            let e = n - 1;
            write!(f, "e{}{}", if e < 0 { '-' } else { '+' }, e.unsigned_abs())
        }
    }
}

/// Digits as text. (Byte slices, not `str` slicing: its panic path would bring `std`'s
/// string escaping and Unicode tables into the wasm.)
fn ascii(digits: &[u8]) -> &str {
    std::str::from_utf8(digits).unwrap_or("")
}

/// The significant digits of a positive number as zmij prints it (`123.45`, `0.00012`,
/// `1.2e-7`), without leading or trailing zeros, and `n` with value `0.digits × 10ⁿ`.
fn decimal(printed: &str) -> (Vec<u8>, i32) {
    let mut digits = Vec::with_capacity(17);
    let (mut n, mut point, mut exp, mut exp_sign, mut in_exp) = (0, false, 0, 1, false);
    for &b in printed.as_bytes() {
        match b {
            b'0'..=b'9' if in_exp => exp = exp * 10 + i32::from(b - b'0'),
            // A leading zero: it only shifts the point when it follows it.
            b'0' if digits.is_empty() => n -= i32::from(point),
            b'0'..=b'9' => {
                digits.push(b);
                n += i32::from(!point);
            }
            b'.' => point = true,
            b'e' | b'E' => in_exp = true,
            b'-' => exp_sign = -1,
            _ => {}
        }
    }
    while digits.last() == Some(&b'0') {
        digits.pop();
    }
    (digits, n + exp_sign * exp)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn js(x: f64) -> String {
        Num(x).to_string()
    }

    #[test]
    fn writes_numbers_as_javascript_does() {
        // Each pair is (x, String(x)) in JavaScript.
        let cases = [
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-1.0, "-1"),
            (2.5, "2.5"),
            (0.1, "0.1"),
            (0.1 + 0.2, "0.30000000000000004"),
            (100.0, "100"),
            (123456789.0, "123456789"),
            (1e20, "100000000000000000000"),
            (1e21, "1e+21"),
            (1.5e21, "1.5e+21"),
            (1e-6, "0.000001"),
            (1.25e-6, "0.00000125"),
            (1e-7, "1e-7"),
            (1.5e-7, "1.5e-7"),
            (1e-300, "1e-300"),
            (1e100, "1e+100"),
            (f64::MAX, "1.7976931348623157e+308"),
            (5e-324, "5e-324"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "Infinity"),
            (f64::NEG_INFINITY, "-Infinity"),
            (1.0 / 3.0, "0.3333333333333333"),
            (33.333333333333336, "33.333333333333336"),
            (-0.000123, "-0.000123"),
        ];
        for (x, want) in cases {
            assert_eq!(js(x), want, "{}", x);
        }
    }

    #[test]
    fn reads_back_as_the_same_number() {
        let mut x = 1.234_567_890_123e-310_f64;
        while x < 1e300 {
            for y in [
                x,
                -x,
                x * 1.000_000_000_000_1,
                f64::from_bits(x.to_bits() + 1),
            ] {
                assert_eq!(js(y).parse::<f64>().unwrap(), y, "{y:e}");
            }
            x *= 7.3;
        }
    }
}
