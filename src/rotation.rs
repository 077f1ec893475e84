//! Rotation keys: 2D angles and 3D unit quaternions, and rotation-minimizing frames.
//!
//! Angles are in radians. A sequence of angle keys is unwrapped so that each step takes
//! the shorter arc. A sequence of quaternion keys is made hemisphere-consistent
//! (`q` and `−q` are one rotation; each key takes the sign nearer its predecessor), so
//! that nothing flips; between keys it is slerped (Shoemake, *Animating rotation with
//! quaternion curves*, 1985) or, for a smooth C1 path, joined by squad (Shoemake, 1987):
//!
//! `squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t), slerp(s_i, s_{i+1}, t), 2t(1 − t))`
//! with `s_i = q_i · exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4)`.

use glam::{DMat3, DQuat, DVec3, DVec4};
use std::f64::consts::{PI, TAU};

/// The largest quaternion norm error accepted for a "unit" quaternion key.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// Whether `q` is a unit quaternion to within [`UNIT_TOLERANCE`].
pub fn is_unit(q: DQuat) -> bool {
    (q.length() - 1.0).abs() <= UNIT_TOLERANCE
}

/// `a` wrapped into `(−π, π]`.
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// The angles unwrapped: each differs from the one before by at most π.
pub fn unwrap_angles(angles: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(angles.len());
    for &a in angles {
        let next = match out.last() {
            Some(&prev) => prev + wrap_angle(a - prev),
            None => a,
        };
        out.push(next);
    }
    out
}

/// `q / |q|`, for any finite non-zero `q`: scaled by a power of two to a largest component in
/// `[1, 2)` first, so that `|q|²` neither underflows (`[1e-200, 0, 0, 0]`) nor overflows
/// (`[1e200, 1e200, 0, 0]`). `None` for the zero quaternion (no rotation) and for a
/// non-finite one.
pub fn try_unit(q: DQuat) -> Option<DQuat> {
    let v = DVec4::from(q);
    let m = v.abs().max_element();
    if !(v.is_finite() && m > 0.0) {
        return None;
    }
    let e = crate::geom::scale::exponent(m);
    let s = v.to_array().map(|x| crate::geom::scale::ldexp(x, -e));
    let s = DVec4::from_array(s);
    Some(DQuat::from_vec4(s / s.length()))
}

/// The rotation matrix of `q` (any finite non-zero quaternion, normalized by [`try_unit`]):
/// its columns are the images of the x, y and z axes. `None` for the zero quaternion.
pub fn try_axes(q: DQuat) -> Option<DMat3> {
    try_unit(q).map(DMat3::from_quat)
}

/// `log q` of a unit quaternion: the pure quaternion `axis · angle/2`, as a vector.
fn log(q: DQuat) -> DVec3 {
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-300 {
        return DVec3::ZERO;
    }
    v * (s.atan2(q.w) / s)
}

/// `exp v` of a pure quaternion given as a vector.
fn exp(v: DVec3) -> DQuat {
    let a = v.length();
    if a < 1e-300 {
        return DQuat::IDENTITY;
    }
    let s = a.sin() / a;
    DQuat::from_xyzw(v.x * s, v.y * s, v.z * s, a.cos())
}

/// The keys with signs chosen so that consecutive keys have a non-negative dot product.
pub fn consistent_hemisphere(keys: &[DQuat]) -> Vec<DQuat> {
    let mut out: Vec<DQuat> = Vec::with_capacity(keys.len());
    for &q in keys {
        let q = match out.last() {
            Some(prev) if prev.dot(q) < 0.0 => -q,
            _ => q,
        };
        out.push(q);
    }
    out
}

/// A chain of quaternion keys, one per segment joint, interpolated per segment.
#[derive(Clone, Debug)]
pub struct QuatSpline {
    keys: Vec<DQuat>,
    /// Squad's inner quadrangle points; `None` for slerp.
    inner: Option<Vec<DQuat>>,
    closed: bool,
}

impl QuatSpline {
    /// `keys` are unit quaternions, one per joint (`m + 1` open, `m` closed).
    pub fn new(keys: &[DQuat], closed: bool, smooth: bool) -> Self {
        let keys = consistent_hemisphere(keys);
        let n = keys.len();
        let at = |i: isize| -> DQuat {
            if closed {
                let q = keys[i.rem_euclid(n as isize) as usize];
                // Across the seam the same rotation may carry the other sign.
                let near = keys[(i.clamp(0, n as isize - 1)) as usize];
                if q.dot(near) < 0.0 {
                    -q
                } else {
                    q
                }
            } else {
                keys[i.clamp(0, n as isize - 1) as usize]
            }
        };
        let inner = smooth.then(|| {
            (0..n as isize)
                .map(|i| {
                    let q = at(i);
                    let inv = q.inverse();
                    let (next, prev) = (at(i + 1), at(i - 1));
                    let next = if q.dot(next) < 0.0 { -next } else { next };
                    let prev = if q.dot(prev) < 0.0 { -prev } else { prev };
                    q * exp(-(log(inv * next) + log(inv * prev)) / 4.0)
                })
                .collect()
        });
        QuatSpline {
            keys,
            inner,
            closed,
        }
    }

    /// The rotation in segment `i` at local `t`.
    pub fn eval(&self, i: usize, t: f64) -> DQuat {
        let n = self.keys.len();
        let j = if self.closed {
            (i + 1) % n
        } else {
            (i + 1).min(n - 1)
        };
        let (a, mut b) = (self.keys[i.min(n - 1)], self.keys[j]);
        if a.dot(b) < 0.0 {
            b = -b; // the seam of a closed chain
        }
        match &self.inner {
            None => a.slerp(b, t),
            Some(s) => {
                let (sa, mut sb) = (s[i.min(n - 1)], s[j]);
                if sa.dot(sb) < 0.0 {
                    sb = -sb;
                }
                let outer = slerp_raw(a, b, t);
                let inner = slerp_raw(sa, sb, t);
                slerp_raw(outer, inner, 2.0 * t * (1.0 - t))
            }
        }
        .normalize()
    }
}

/// How to interpolate a chain of quaternion keys, for comparing them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuatMode {
    /// Slerp on the shorter arc between consistent keys: C0, constant angular speed.
    Slerp,
    /// Squad between consistent keys: C1.
    Squad,
    /// The naive way: lerp the four components of the keys as given, then normalize. Keys
    /// from opposite hemispheres (`q` and `−q`, one rotation) send it the long way round,
    /// through a sudden flip: the "painful twist".
    Naive,
}

/// The rotation at `u ∈ [0, 1]` over the keys (one per joint, `m + 1` open, `m` closed).
pub fn interpolate(keys: &[DQuat], closed: bool, mode: QuatMode, u: f64) -> DQuat {
    let n = keys.len();
    let m = if closed { n } else { n - 1 };
    let u = if closed {
        u - u.floor()
    } else {
        u.max(0.0).min(1.0)
    };
    let x = u * m as f64;
    let i = (x as usize).min(m - 1);
    let t = x - i as f64;
    match mode {
        QuatMode::Naive => {
            let (a, b) = (keys[i], keys[(i + 1) % n]);
            let q = a + (b - a) * t;
            let len = q.length();
            if len > 1e-12 {
                q / len
            } else {
                DQuat::IDENTITY // exactly opposite keys meet at the origin
            }
        }
        _ => QuatSpline::new(keys, closed, mode == QuatMode::Squad).eval(i, t),
    }
}

/// Slerp without the shorter-arc flip (squad's construction needs the path it is given).
fn slerp_raw(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let dot = a.dot(b).max(-1.0).min(1.0);
    if dot > 1.0 - 1e-12 {
        return (a + (b - a) * t).normalize();
    }
    let theta = dot.acos();
    let s = theta.sin();
    a * (((1.0 - t) * theta).sin() / s) + b * ((t * theta).sin() / s)
}

/// Rotation-minimizing frames along sampled tangents by the double reflection method
/// (Wang, Jüttler, Zheng, Liu, *Computation of rotation minimizing frames*, 2008), as
/// rotations that take +x to the tangent. `closed` spreads the loop's leftover twist
/// evenly, so that the last frame meets the first.
pub fn rotation_minimizing_frames(
    points: &[DVec3],
    tangents: &[DVec3],
    closed: bool,
) -> Vec<DQuat> {
    let n = points.len();
    let unit = |t: DVec3| t.try_normalize().unwrap_or(DVec3::X);
    let t0 = unit(tangents[0]);
    let mut r = t0.any_orthonormal_vector();
    let mut frames: Vec<(DVec3, DVec3)> = vec![(t0, r)];
    for i in 1..n {
        let (ti, ri) = frames[i - 1];
        let v1 = points[i] - points[i - 1];
        let c1 = v1.length_squared();
        let (rl, tl) = if c1 > 0.0 {
            (
                ri - (2.0 / c1) * v1.dot(ri) * v1,
                ti - (2.0 / c1) * v1.dot(ti) * v1,
            )
        } else {
            (ri, ti)
        };
        let tn = unit(tangents[i]);
        let v2 = tn - tl;
        let c2 = v2.length_squared();
        r = if c2 > 0.0 {
            rl - (2.0 / c2) * v2.dot(rl) * v2
        } else {
            rl
        };
        // Re-orthogonalize against rounding.
        r = (r - r.dot(tn) * tn)
            .try_normalize()
            .unwrap_or(tn.any_orthonormal_vector());
        frames.push((tn, r));
    }
    if closed && n > 1 {
        let (t_end, r_end) = frames[n - 1];
        let (_, r0) = frames[0];
        // The twist from the transported frame to the first one, about the tangent.
        let r0p = (r0 - r0.dot(t_end) * t_end)
            .try_normalize()
            .unwrap_or(r_end);
        let twist = t_end.dot(r_end.cross(r0p)).atan2(r_end.dot(r0p));
        for (i, f) in frames.iter_mut().enumerate() {
            let angle = twist * i as f64 / (n - 1) as f64;
            f.1 = DQuat::from_axis_angle(f.0, angle) * f.1;
        }
    }
    frames
        .into_iter()
        .map(|(t, r)| DQuat::from_mat3(&DMat3::from_cols(t, r, t.cross(r))).normalize())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_unwrap_along_the_shorter_arc() {
        let u = unwrap_angles(&[3.0, -3.0, 0.5]);
        assert!((u[1] - (TAU - 3.0)).abs() < 1e-15);
        assert!((u[2] - 0.5).abs() < 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
    }

    #[test]
    fn log_and_exp_are_inverse() {
        let q = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 2.0).normalize(), 1.2);
        let back = exp(log(q));
        assert!(back.dot(q) > 1.0 - 1e-15);
    }

    #[test]
    fn squad_meets_its_keys_and_stays_unit() {
        let keys: Vec<DQuat> = (0..5)
            .map(|i| {
                DQuat::from_axis_angle(DVec3::new(1.0, i as f64, 0.5).normalize(), i as f64 * 0.9)
            })
            .collect();
        for closed in [false, true] {
            let s = QuatSpline::new(&keys, closed, true);
            for (i, k) in keys.iter().enumerate().take(4) {
                assert!(s.eval(i, 0.0).dot(*k).abs() > 1.0 - 1e-12);
            }
            for k in 0..=40 {
                let q = s.eval(k / 10, (k % 10) as f64 / 10.0);
                assert!((q.length() - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn naive_lerp_flips_where_slerp_does_not() {
        // The same rotation given with opposite signs: naive lerp passes through the origin.
        let a = DQuat::from_axis_angle(DVec3::Z, 0.2);
        let b = -DQuat::from_axis_angle(DVec3::Z, 0.4);
        let keys = [a, b];
        let s = interpolate(&keys, false, QuatMode::Slerp, 0.5);
        assert!(s.dot(DQuat::from_axis_angle(DVec3::Z, 0.3)).abs() > 1.0 - 1e-12);
        let mut turned = 0.0f64;
        let mut prev = interpolate(&keys, false, QuatMode::Naive, 0.0);
        for k in 1..=100 {
            let q = interpolate(&keys, false, QuatMode::Naive, k as f64 / 100.0);
            turned = turned.max(prev.angle_between(q));
            prev = q;
        }
        assert!(
            turned > 0.5,
            "naive interpolation jumps by {turned} in one step"
        );
    }

    #[test]
    fn frames_along_a_circle_do_not_twist() {
        let n = 200;
        let pts: Vec<DVec3> = (0..n)
            .map(|i| {
                let a = TAU * i as f64 / (n - 1) as f64;
                DVec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let tans: Vec<DVec3> = (0..n)
            .map(|i| {
                let a = TAU * i as f64 / (n - 1) as f64;
                DVec3::new(-a.sin(), a.cos(), 0.0)
            })
            .collect();
        let f = rotation_minimizing_frames(&pts, &tans, true);
        for (q, t) in f.iter().zip(&tans) {
            assert!((*q * DVec3::X - *t).length() < 1e-9);
        }
        assert!(f[0].dot(f[n - 1]).abs() > 1.0 - 1e-9, "the loop closes");
        // The twist itself: from one frame to the next, the normal turns about the tangent
        // by no more than the least rotation that carries the tangent along (an RMF has no
        // angular velocity about its tangent); and a planar curve's RMF keeps its normal at
        // one angle to the plane, all the way round.
        let mut total = 0.0f64;
        for i in 1..n {
            let (t0, t1) = (f[i - 1] * DVec3::X, f[i] * DVec3::X);
            let carried = DQuat::from_rotation_arc(t0, t1) * (f[i - 1] * DVec3::Y);
            let r1 = f[i] * DVec3::Y;
            let twist = t1.dot(carried.cross(r1)).atan2(carried.dot(r1));
            assert!(
                twist.abs() < 1e-9,
                "twist {twist:e} rad between frames {} and {i}",
                i - 1
            );
            total += twist;
            let tilt = (f[i] * DVec3::Y).dot(DVec3::Z) - (f[0] * DVec3::Y).dot(DVec3::Z);
            assert!(
                tilt.abs() < 1e-9,
                "the normal tilts by {tilt:e} at frame {i}"
            );
        }
        assert!(
            total.abs() < 1e-9,
            "a total twist of {total:e} rad round the loop"
        );
    }

    #[test]
    fn axes_of_any_nonzero_quaternion_and_none_for_zero() {
        let half = std::f64::consts::FRAC_1_SQRT_2;
        // A half turn about x, at every scale a finite quaternion can have.
        for x in [1.0, 1e-200, 5e-324, 1e200, f64::MAX] {
            let m = try_axes(DQuat::from_xyzw(x, 0.0, 0.0, 0.0)).unwrap();
            assert_eq!(m, DMat3::from_cols(DVec3::X, -DVec3::Y, -DVec3::Z), "{x:e}");
        }
        // A quarter turn about z, from a quaternion whose squared length overflows.
        let m = try_axes(DQuat::from_xyzw(0.0, 0.0, 1e200, 1e200)).unwrap();
        let want = DMat3::from_cols(DVec3::Y, -DVec3::X, DVec3::Z);
        assert!((m - want).to_cols_array().iter().all(|e| e.abs() < 1e-15));
        assert!(
            (try_unit(DQuat::from_xyzw(0.0, 0.0, 3e-300, 3e-300))
                .unwrap()
                .w
                - half)
                .abs()
                < 1e-16
        );
        for q in [
            DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
            DQuat::from_xyzw(-0.0, 0.0, 0.0, -0.0),
            DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0),
            DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 1.0),
        ] {
            assert_eq!(try_axes(q), None, "{q}");
        }
    }
}
