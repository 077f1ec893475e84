//! SVG path data: a curve as the exact cubic Béziers of its segments.

use super::number::Num;
use crate::curve::Curve;
use std::fmt::Write;

impl Curve {
    /// The SVG path data of the curve as exact cubic Béziers: `M x y C x1 y1 x2 y2 x y …`,
    /// closed curves ending in `Z`. 2D curves only (`None` in 3D). Numbers are written in
    /// the shortest form that reads back to the same f64.
    pub fn to_svg_path(&self) -> Option<String> {
        if self.dim() != 2 {
            return None;
        }
        let v = self.to_bezier();
        let mut d = format!("M{} {}", Num(v[0].x), Num(v[0].y));
        for c in v[1..].chunks(3) {
            d += " C";
            for (k, p) in c.iter().enumerate() {
                let sep = if k == 0 { "" } else { " " };
                // Writing to a String cannot fail.
                let _ = write!(d, "{sep}{} {}", Num(p.x), Num(p.y));
            }
        }
        if self.is_closed() {
            d += " Z";
        }
        Some(d)
    }
}
