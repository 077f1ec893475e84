//! Exact scaling by powers of two, so that squares and products neither overflow nor
//! underflow: multiplying by `2ᵏ` changes only the exponent, so a problem scaled to
//! magnitude about 1, solved, and scaled back loses nothing (while the results are normal
//! numbers). The nearest point and curvature use it for any finite input.

use glam::DVec3;

/// `2ᵏ` for `−1022 ≤ k ≤ 1023` (normal numbers only).
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// `x · 2ᵏ` for any `k`: exact while the result is a normal number (every intermediate step
/// moves the same way as the whole, so none rounds first), else the rounded or infinite
/// result.
pub fn ldexp(mut x: f64, mut k: i32) -> f64 {
    while k > 1000 {
        x *= pow2(1000);
        k -= 1000;
    }
    while k < -1000 {
        x *= pow2(-1000);
        k += 1000;
    }
    x * pow2(k)
}

/// `⌊log₂ s⌋` of a finite `s > 0`, subnormals included.
pub fn exponent(s: f64) -> i32 {
    let bits = s.to_bits();
    let field = ((bits >> 52) & 0x7ff) as i32;
    if field == 0 {
        (63 - bits.leading_zeros() as i32) - 1074
    } else {
        field - 1023
    }
}

/// `v · 2ᵏ`, each coordinate by [`ldexp`].
pub fn ldexp3(v: DVec3, k: i32) -> DVec3 {
    DVec3::new(ldexp(v.x, k), ldexp(v.y, k), ldexp(v.z, k))
}

/// `|v|` without overflow or underflow in the squares: scaled by a power of two first
/// when its largest coordinate is outside `[1e-150, 1e150]`.
pub fn length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if (1e-150..=1e150).contains(&m) {
        v.length()
    } else if m > 0.0 && m.is_finite() {
        let e = exponent(m);
        ldexp(ldexp3(v, -e).length(), e)
    } else {
        m
    }
}
