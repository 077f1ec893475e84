//! Export of an [`Animation`] as a glTF 2.0 document (JSON, buffer embedded as base64):
//! one node, `"object"`, animated in translation and, where the animation turns the object,
//! in rotation.
//!
//! Keyed timing with the linear ease is exported exactly as a `CUBICSPLINE` sampler: each
//! segment is a cubic in time, with glTF's tangents the segment's derivatives per second
//! (`Q′(0)/Δ` out of a key, `Q′(1)/Δ` into the next). Everything else is sampled for a
//! `LINEAR` sampler at times placed by halving until the straight moves stay within
//! [`GLTF_TOLERANCE`] of the path's size (floored at its
//! [`crate::Curve::resolution`]). Rotations are always sampled, 32 per segment
//! (glTF slerps between them). Numbers are f32, as glTF requires: about 6e-8 relative.

use crate::animation::Animation;
use crate::ease::Ease;
use crate::export::number::Num;
use crate::spec::error::SpecError;
use glam::{DQuat, DVec3};
use std::fmt::{self, Write};

/// The largest distance, relative to the path's size, of a sampled (`LINEAR`) translation.
pub const GLTF_TOLERANCE: f64 = 1e-4;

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
            let times: Vec<f32> = kt.iter().map(|&t| t as f32).collect();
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
            let t32: Vec<f32> = times.iter().map(|&t| t as f32).collect();
            (
                buf.push(&t32, "SCALAR", 1, true),
                buf.push(&values, "VEC3", 3, false),
                "LINEAR",
            )
        };
        let rot_times: Vec<f64> = (0..=32 * m)
            .map(|k| self.duration() * k as f64 / (32 * m) as f64)
            .collect();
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
            let t32: Vec<f32> = rot_times.iter().map(|&t| t as f32).collect();
            (
                buf.push(&t32, "SCALAR", 1, true),
                buf.push(&q, "VEC4", 4, false),
            )
        });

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
        j.raw(r#"],"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}"#);
        if rotation.is_some() {
            j.raw(r#",{"sampler":1,"target":{"node":0,"path":"rotation"}}"#);
        }
        j.raw("]}]}");
        Ok(j.0)
    }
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
}
