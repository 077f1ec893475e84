//! Export of an [`Animation`] as a glTF 2.0 document (JSON, buffer embedded as base64):
//! one node, `"object"`, animated in translation and, where the animation turns the object,
//! in rotation.
//!
//! Keyed timing with the linear ease is exported exactly as a `CUBICSPLINE` sampler: each
//! segment is a cubic in time, with glTF's tangents the segment's derivatives per second
//! (`Q′(0)/Δ` out of a key, `Q′(1)/Δ` into the next). Everything else is sampled for a
//! `LINEAR` sampler at times placed by halving until the straight moves stay within
//! [`GLTF_TOLERANCE`] of the path's size (floored at its
//! [`crate::Curve::resolution`]). Rotations are always sampled, 32 per segment and at most
//! 2²⁰ in all (glTF slerps between them). Numbers are f32, as glTF requires: about 6e-8
//! relative.
//!
//! A `scale` channel that is a track of its own (a number, uniform, or 3 components) is
//! the node's scale, with a sampler of its own (`track_sampler`): `STEP` when every
//! stretch holds, `LINEAR` when every one is linear, `CUBICSPLINE` when each is linear or
//! a cubic Hermite in time (a Bézier stretch whose handles are a third of it long in time:
//! every found handle), all exact (tangents the slopes per second); otherwise, or where
//! keys lie outside the cycle or extrapolation other than constant shows in it (glTF holds
//! a sampler's ends), sampled for `LINEAR` by halving until the straight pieces stay within
//! [`GLTF_TOLERANCE`] of the track's value range, floored at its [`Track::resolution`].
//! Other channels have no glTF target and are left out.

use crate::animation::Animation;
use crate::ease::Ease;
use crate::export::number::Num;
use crate::geom::numeric::halve_until;
use crate::spec::error::SpecError;
use crate::track::{Extrapolation, Interpolation, Track};
use glam::{DQuat, DVec3};
use std::fmt::{self, Write};

/// The largest distance, relative to the path's size, of a sampled (`LINEAR`) translation.
pub const GLTF_TOLERANCE: f64 = 1e-4;

/// Rotation samples per segment of the path, evenly spaced in time.
const ROTATION_SAMPLES_PER_SEGMENT: usize = 32;
/// The most rotation samples in all (fewer per segment beyond 32,768 segments): 20 bytes
/// each in the buffer; without it a path-oriented path of 700,000 points ran wasm32 out of
/// memory.
const MAX_ROTATION_SAMPLES: usize = 1 << 20;

/// RFC 4648 base64 of `bytes`.
fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// `times` as glTF's float32 sampler input, which must increase strictly: or an error naming
/// `field` where two times f64 tells apart round to one float32.
fn input_times(times: &[f64], field: &str) -> Result<Vec<f32>, SpecError> {
    let t32: Vec<f32> = times.iter().map(|&t| t as f32).collect();
    match t32.windows(2).position(|w| w[1] <= w[0]) {
        None => Ok(t32),
        Some(i) => {
            let rule = format!(
                "times {} and {} s are one time in glTF's float32 (about 6e-8 relative): move them apart",
                Num(times[i]),
                Num(times[i + 1])
            );
            Err(SpecError::new(field, rule))
        }
    }
}

/// `values` as float32, or an error naming `field` for one beyond its range (±3.4e38).
fn output_values(values: &[f64], field: &str, what: &str) -> Result<Vec<f32>, SpecError> {
    let v32: Vec<f32> = values.iter().map(|&v| v as f32).collect();
    if v32.iter().all(|v| v.is_finite()) {
        Ok(v32)
    } else {
        let rule = format!("{what} beyond ±3.4e38 cannot be written as glTF float32");
        Err(SpecError::new(field, rule))
    }
}

/// One accessor's worth of f32 data in the buffer.
struct Block {
    offset: usize,
    count: usize,
    kind: &'static str,
    min_max: Option<(f32, f32)>,
}

struct Buffer {
    bytes: Vec<u8>,
    blocks: Vec<Block>,
}

impl Buffer {
    fn push(
        &mut self,
        values: &[f32],
        kind: &'static str,
        per: usize,
        scalar_range: bool,
    ) -> usize {
        let offset = self.bytes.len();
        for v in values {
            self.bytes.extend_from_slice(&v.to_le_bytes());
        }
        let min_max = scalar_range.then(|| {
            let lo = values.iter().copied().fold(f32::INFINITY, f32::min);
            let hi = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            (lo, hi)
        });
        self.blocks.push(Block {
            offset,
            count: values.len() / per,
            kind,
            min_max,
        });
        self.blocks.len() - 1
    }
}

impl Animation {
    /// Whether the object turns: along the path, or by key rotations.
    fn turns(&self, times: &[f64]) -> bool {
        let mut s = Vec::new();
        times.iter().any(|&t| {
            s.clear();
            self.state_into(t, &mut s);
            if s.len() == 3 {
                s[2] != 0.0
            } else {
                s[6] != 1.0
            }
        })
    }

    /// The animation as a glTF 2.0 JSON document, or an error naming `path` when a
    /// translation (or, for `CUBICSPLINE`, a tangent: a speed per second) lies beyond
    /// float32's range (±3.4e38), which glTF's buffers hold; paths accept coordinates up to
    /// ±1e100.
    pub fn to_gltf(&self) -> Result<String, SpecError> {
        let path = self.path();
        let m = path.segment_count();
        let kt = self.key_times();
        let mut buf = Buffer {
            bytes: Vec::new(),
            blocks: Vec::new(),
        };
        let v3 = |p: DVec3| [p.x as f32, p.y as f32, p.z as f32];
        let fits = |p: DVec3| v3(p).iter().all(|x| x.is_finite());
        let beyond = |what: &str| {
            let rule = format!("{what} beyond ±3.4e38 cannot be written as glTF float32");
            SpecError::new("path", rule)
        };
        let exact = self.is_keyed() && self.ease() == Ease::Linear;
        let (t_acc, v_acc, interpolation) = if exact {
            // CUBICSPLINE: per key, in-tangent, value, out-tangent (per second). The keys'
            // coordinates are checked first: out of range, the tangents are too.
            let keys = path.segments().iter().map(|s| s.bez.p0);
            if !keys.chain([path.segments()[m - 1].bez.p3]).all(fits) {
                return Err(beyond("coordinates"));
            }
            let mut out = Vec::with_capacity((m + 1) * 9);
            for k in 0..=m {
                let seg_in = (k > 0).then(|| &path.segments()[k - 1]);
                let seg_out = (k < m).then(|| &path.segments()[k]);
                let a = seg_in.map_or(DVec3::ZERO, |s| s.deriv(1.0) / (kt[k] - kt[k - 1]));
                let b = seg_out.map_or(DVec3::ZERO, |s| s.deriv(0.0) / (kt[k + 1] - kt[k]));
                let v = seg_out.map_or_else(|| path.segments()[m - 1].bez.p3, |s| s.bez.p0);
                if !(fits(a) && fits(b)) {
                    return Err(beyond("speeds (CUBICSPLINE tangents, per second)"));
                }
                out.extend(v3(a).into_iter().chain(v3(v)).chain(v3(b)));
            }
            let times = input_times(kt, "keyTimes")?;
            (
                buf.push(&times, "SCALAR", 1, true),
                buf.push(&out, "VEC3", 3, false),
                "CUBICSPLINE",
            )
        } else {
            let tol = path.relative_tolerance(GLTF_TOLERANCE);
            let times = self.sample_times(self.duration(), tol);
            let mut values: Vec<f32> = Vec::with_capacity(3 * times.len());
            for &t in &times {
                let p = self.position_at(t);
                if !fits(p) {
                    return Err(beyond("coordinates"));
                }
                values.extend(v3(p));
            }
            let t32 = input_times(&times, "duration")?;
            (
                buf.push(&t32, "SCALAR", 1, true),
                buf.push(&values, "VEC3", 3, false),
                "LINEAR",
            )
        };
        let n = (ROTATION_SAMPLES_PER_SEGMENT * m).min(MAX_ROTATION_SAMPLES);
        let rot_times: Vec<f64> = (0..=n)
            .map(|k| self.duration() * k as f64 / n as f64)
            .collect();
        let rot_t32 = input_times(&rot_times, "duration")?;
        let rotation = self.turns(&rot_times).then(|| {
            let mut s = Vec::new();
            let mut prev = DQuat::IDENTITY;
            let q: Vec<f32> = rot_times
                .iter()
                .flat_map(|&t| {
                    s.clear();
                    self.state_into(t, &mut s);
                    let mut q = if s.len() == 3 {
                        DQuat::from_rotation_z(s[2])
                    } else {
                        DQuat::from_xyzw(s[3], s[4], s[5], s[6])
                    };
                    if q.dot(prev) < 0.0 {
                        q = -q; // keep consecutive samples in one hemisphere
                    }
                    prev = q;
                    [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
                })
                .collect();
            (
                buf.push(&rot_t32, "SCALAR", 1, true),
                buf.push(&q, "VEC4", 4, false),
            )
        });

        let scale = match self
            .track_channels()
            .find(|(name, scalar, t)| *name == "scale" && (*scalar || t.dim() == 3))
        {
            None => None,
            Some((_, _, track)) => {
                let (times, values, interpolation) = track_sampler(track, self.duration());
                let field = "channels.scale";
                let t32 = input_times(&times, field)?;
                let v32 = output_values(&values, field, "values or slopes (per second)")?;
                Some((
                    buf.push(&t32, "SCALAR", 1, true),
                    buf.push(&v32, "VEC3", 3, false),
                    interpolation,
                ))
            }
        };

        let mut j = Json(String::with_capacity(buf.bytes.len() * 4 / 3 + 1024));
        j.raw(r#"{"asset":{"version":"2.0","generator":"inbetween"},"scene":0,"#);
        j.raw(r#""scenes":[{"nodes":[0]}],"nodes":[{"name":"object"}],"#);
        j.raw(r#""buffers":[{"byteLength":"#);
        j.num(buf.bytes.len());
        j.raw(r#","uri":"data:application/octet-stream;base64,"#);
        j.raw(&base64(&buf.bytes));
        j.raw(r#""}],"bufferViews":["#);
        for (i, b) in buf.blocks.iter().enumerate() {
            let per = match b.kind {
                "SCALAR" => 1,
                "VEC3" => 3,
                _ => 4,
            };
            j.comma(i);
            j.raw(r#"{"buffer":0,"byteOffset":"#);
            j.num(b.offset);
            j.raw(r#","byteLength":"#);
            j.num(b.count * 4 * per);
            j.raw("}");
        }
        j.raw(r#"],"accessors":["#);
        for (i, b) in buf.blocks.iter().enumerate() {
            j.comma(i);
            j.raw(r#"{"bufferView":"#);
            j.num(i);
            j.raw(r#","componentType":5126,"count":"#);
            j.num(b.count);
            j.raw(r#","type":""#);
            j.raw(b.kind);
            j.raw("\"");
            if let Some((lo, hi)) = b.min_max {
                // An f32 widened exactly: its shortest f64 digits read back as the same f32.
                j.raw(r#","min":["#);
                j.num(Num(f64::from(lo)));
                j.raw(r#"],"max":["#);
                j.num(Num(f64::from(hi)));
                j.raw("]");
            }
            j.raw("}");
        }
        j.raw(r#"],"animations":[{"name":"inbetween","samplers":["#);
        j.sampler(t_acc, v_acc, interpolation);
        if let Some((rt, rv)) = rotation {
            j.raw(",");
            j.sampler(rt, rv, "LINEAR");
        }
        if let Some((st, sv, interpolation)) = scale {
            j.raw(",");
            j.sampler(st, sv, interpolation);
        }
        j.raw(r#"],"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}"#);
        if rotation.is_some() {
            j.raw(r#",{"sampler":1,"target":{"node":0,"path":"rotation"}}"#);
        }
        if scale.is_some() {
            j.raw(r#",{"sampler":"#);
            j.num(1 + usize::from(rotation.is_some()));
            j.raw(r#","target":{"node":0,"path":"scale"}}"#);
        }
        j.raw("]}]}");
        Ok(j.0)
    }
}

/// A scale track's glTF sampler over one cycle `[0, duration]`: its input times, its
/// output (VEC3 per time; `CUBICSPLINE`: in-tangent, value, out-tangent per key) and its
/// interpolation (see the module's documentation for which is chosen).
pub(crate) fn track_sampler(track: &Track, duration: f64) -> (Vec<f64>, Vec<f64>, &'static str) {
    let vec3 = |v: [f64; 4]| {
        if track.dim() == 1 {
            [v[0]; 3]
        } else {
            [v[0], v[1], v[2]]
        }
    };
    let keys = track.resolved_keys();
    let n = keys.len();
    let stretches = &keys[..n.saturating_sub(1)];
    let all = |f: &dyn Fn(&crate::track::ResolvedKey) -> bool| stretches.iter().all(f);
    // Exact samplers need keys within the cycle, held beyond them as glTF holds a
    // sampler's ends (or at the cycle's very ends).
    let inside = n > 1 && keys.iter().all(|k| (0.0..=duration).contains(&k.time));
    let held = inside
        && (track.before() == Extrapolation::Constant || keys[0].time == 0.0)
        && (track.after() == Extrapolation::Constant || keys[n - 1].time == duration);
    if held {
        let times: Vec<f64> = keys.iter().map(|k| k.time).collect();
        if all(&|k| k.interpolation == Interpolation::Hold) {
            return (
                times,
                keys.iter().flat_map(|k| vec3(k.value)).collect(),
                "STEP",
            );
        }
        if all(&|k| k.interpolation == Interpolation::Linear) {
            return (
                times,
                keys.iter().flat_map(|k| vec3(k.value)).collect(),
                "LINEAR",
            );
        }
        let third = |k: usize| {
            let dt = keys[k + 1].time - keys[k].time;
            let ok = |h: f64| (h - dt / 3.0).abs() <= 1e-12 * dt;
            match keys[k].interpolation {
                Interpolation::Linear => true,
                Interpolation::Bezier => ok(keys[k].out_handle.dt) && ok(-keys[k + 1].in_handle.dt),
                _ => false,
            }
        };
        if (0..n - 1).all(third) {
            // Per key: the slope into it and out of it, per second (0 outside the keys).
            let slope = |k: usize, out: bool| -> [f64; 3] {
                let (i, dt) = if out {
                    (k, keys.get(k + 1).map(|x| x.time - keys[k].time))
                } else {
                    (
                        k.wrapping_sub(1),
                        k.checked_sub(1).map(|j| keys[k].time - keys[j].time),
                    )
                };
                let Some(dt) = dt else { return [0.0; 3] };
                let (a, b) = (vec3(keys[i].value), vec3(keys[i + 1].value));
                if keys[i].interpolation == Interpolation::Linear {
                    return [0, 1, 2].map(|j| (b[j] - a[j]) / dt);
                }
                let h = if out {
                    keys[k].out_handle
                } else {
                    keys[k].in_handle
                };
                let dv = vec3(h.dv);
                [0, 1, 2].map(|j| dv[j] / h.dt)
            };
            let out: Vec<f64> = (0..n)
                .flat_map(|k| {
                    let [a, v, b] = [slope(k, false), vec3(keys[k].value), slope(k, true)];
                    a.into_iter().chain(v).chain(b)
                })
                .collect();
            return (times, out, "CUBICSPLINE");
        }
    }
    // Sampled: halving until the chords stay within the tolerance of the value range.
    let range = track.range(0.0, duration);
    let extent = (0..track.dim())
        .map(|j| range.max[j] - range.min[j])
        .fold(0.0f64, f64::max);
    let tol = (GLTF_TOLERANCE * extent).max(track.resolution());
    let value = |t: f64| glam::DVec3::from_array(vec3(track.value_at(t)));
    let mut times = vec![0.0];
    halve_until(
        0.0,
        duration,
        18,
        &mut |a, b| {
            let (va, vb) = (value(a), value(b));
            (1..8).any(|k| {
                let s = k as f64 / 8.0;
                value(a + (b - a) * s).distance(va.lerp(vb, s)) > 0.9 * tol
            })
        },
        &mut |b| times.push(b),
    );
    let values = times
        .iter()
        .flat_map(|&t| vec3(track.value_at(t)))
        .collect();
    (times, values, "LINEAR")
}

/// The JSON of the document, written in order: constant parts as they are, numbers
/// (`usize`, or [`Num`] for the shortest digits that read back) typed.
struct Json(String);

impl Json {
    // Out of line: each call is then a few bytes of the download, not a copy of push_str.
    #[inline(never)]
    fn raw(&mut self, s: &str) {
        self.0.push_str(s);
    }

    #[inline(never)]
    fn num(&mut self, n: impl fmt::Display) {
        // Writing to a String cannot fail.
        let _ = write!(self.0, "{n}");
    }

    /// The comma before every item of a list but its first (`i = 0`).
    fn comma(&mut self, i: usize) {
        if i > 0 {
            self.0.push(',');
        }
    }

    fn sampler(&mut self, input: usize, output: usize, interpolation: &str) {
        self.raw(r#"{"input":"#);
        self.num(input);
        self.raw(r#","output":"#);
        self.num(output);
        self.raw(r#","interpolation":""#);
        self.raw(interpolation);
        self.raw(r#""}"#);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (raw, enc) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(raw.as_bytes()), enc);
        }
    }

    #[test]
    fn track_samplers_are_exact_where_gltf_can_say_it() {
        use crate::track::{HandleMode, Key};
        let keys = |i: Interpolation| {
            vec![
                Key::scalar(0.0, 1.0).with_interpolation(i),
                Key::scalar(1.0, 3.0).with_interpolation(i),
                Key::scalar(2.0, 2.0),
            ]
        };
        let c = Extrapolation::Constant;
        let hold = Track::new(1, keys(Interpolation::Hold), c, c);
        assert_eq!(
            track_sampler(&hold, 2.0),
            (
                vec![0.0, 1.0, 2.0],
                vec![1.0, 1.0, 1.0, 3.0, 3.0, 3.0, 2.0, 2.0, 2.0],
                "STEP"
            )
        );
        // Bessel's slope at the middle key, (1·2 + 1·(−1)) / 2 = 0.5, in and out.
        let auto: Vec<Key> = keys(Interpolation::Bezier)
            .into_iter()
            .map(|k| k.with_handles(HandleMode::Auto))
            .collect();
        let (times, out, kind) = track_sampler(&Track::new(1, auto, c, c), 2.0);
        assert_eq!((times.len(), kind), (3, "CUBICSPLINE"));
        let middle = &out[9..18];
        assert!(
            (middle[0] - 0.5).abs() < 1e-12 && (middle[8] - 0.5).abs() < 1e-12,
            "{middle:?}"
        );
        assert_eq!(middle[3], 3.0);
        // Keys beyond the cycle: sampled.
        let (_, _, kind) = track_sampler(&hold, 1.5);
        assert_eq!(kind, "LINEAR");
    }
}
