//! Basis matrices of the cubic spline kinds.
//!
//! Every segment of every kind is the product `Q(t) = T · M · G` (Foley, van Dam et al.,
//! *Computer Graphics: Principles and Practice*, §11.2) with
//!
//! * `T = [t³ t² t 1]`, the monomials of the local parameter `t ∈ [0, 1]`;
//! * `M`, the kind's 4×4 basis matrix (rows as multiplied by `T`);
//! * `G`, the geometry matrix: four points or vectors, one per row.
//!
//! `B(t) = T · M` are the blending functions: the weight of each geometry row at `t`.
//!
//! Each basis also carries its exact conversion to Bézier control points, `V = Z · G`
//! with `Z = M_bezier⁻¹ · M`, written out as exact rationals rather than computed, so
//! that the Bézier points of interpolating kinds land exactly on the keys.

/// A 4×4 matrix, rows as multiplied by `T = [t³ t² t 1]`.
pub type Matrix4 = [[f64; 4]; 4];

/// One of the cubic bases; `G`'s rows are named in each variant's documentation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Basis {
    /// `G = [P0, P1, 0, 0]`: the straight line `P0 + t (P1 − P0)`.
    Linear,
    /// `G = [P1, P4, R1, R4]`: end points and end tangents (Foley's notation).
    Hermite,
    /// `G = [V0, V1, V2, V3]`: the Bernstein form `Σ C(3,k) (1 − t)^(3−k) t^k V_k`.
    Bezier,
    /// `G = [B0, B1, B2, B3]`: four consecutive de Boor points of a uniform cubic B-spline.
    BSpline,
    /// `G = [P0, P1, P2, P3]`: the cardinal spline from `P1` to `P2`, its tangents
    /// `(1 − tension)(P2 − P0)/2` and `(1 − tension)(P3 − P1)/2`. Tension 0 is Catmull-Rom.
    Cardinal(f64),
}

const THIRD: f64 = 1.0 / 3.0;
const TWO_THIRDS: f64 = 2.0 / 3.0;
const SIXTH: f64 = 1.0 / 6.0;

/// `M_bezier`, the Bernstein polynomials in monomial form.
pub const BEZIER: Matrix4 = [
    [-1.0, 3.0, -3.0, 1.0],
    [3.0, -6.0, 3.0, 0.0],
    [-3.0, 3.0, 0.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// `M_hermite`: `h00 = 2t³ − 3t² + 1`, `h01 = −2t³ + 3t²`, `h10 = t³ − 2t² + t`, `h11 = t³ − t²`.
pub const HERMITE: Matrix4 = [
    [2.0, -2.0, 1.0, 1.0],
    [-3.0, 3.0, -2.0, -1.0],
    [0.0, 0.0, 1.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// `M_bspline = 1/6 [[−1 3 −3 1] [3 −6 3 0] [−3 0 3 0] [1 4 1 0]]`.
pub const BSPLINE: Matrix4 = [
    [-SIXTH, 0.5, -0.5, SIXTH],
    [0.5, -1.0, 0.5, 0.0],
    [-0.5, 0.0, 0.5, 0.0],
    [SIXTH, 2.0 * THIRD, SIXTH, 0.0],
];

/// The linear "basis": only the `t` and `1` rows are non-zero.
pub const LINEAR: Matrix4 = [
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [-1.0, 1.0, 0.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// The cardinal basis with `s = (1 − tension) / 2`; `s = ½` is Catmull-Rom's matrix
/// `½ [[−1 3 −3 1] [2 −5 4 −1] [−1 0 1 0] [0 2 0 0]]`.
pub fn cardinal_matrix(tension: f64) -> Matrix4 {
    let s = 0.5 * (1.0 - tension);
    [
        [-s, 2.0 - s, s - 2.0, s],
        [2.0 * s, s - 3.0, 3.0 - 2.0 * s, -s],
        [-s, 0.0, s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
    ]
}

impl Basis {
    /// The basis's name, as the JS API writes it: `"linear"`, `"hermite"`, `"bezier"`,
    /// `"bspline"`, `"cardinal"`.
    pub fn name(self) -> &'static str {
        match self {
            Basis::Linear => "linear",
            Basis::Hermite => "hermite",
            Basis::Bezier => "bezier",
            Basis::BSpline => "bspline",
            Basis::Cardinal(_) => "cardinal",
        }
    }

    /// The names of `G`'s rows, as each variant's documentation gives them (Foley's for
    /// Hermite; `"0"` for a row the basis does not use).
    pub fn row_names(self) -> [&'static str; 4] {
        match self {
            Basis::Linear => ["P0", "P1", "0", "0"],
            Basis::Hermite => ["P1", "P4", "R1", "R4"],
            Basis::Bezier => ["V0", "V1", "V2", "V3"],
            Basis::BSpline => ["B0", "B1", "B2", "B3"],
            Basis::Cardinal(_) => ["P0", "P1", "P2", "P3"],
        }
    }

    /// The basis matrix `M`.
    pub fn matrix(self) -> Matrix4 {
        match self {
            Basis::Linear => LINEAR,
            Basis::Hermite => HERMITE,
            Basis::Bezier => BEZIER,
            Basis::BSpline => BSPLINE,
            Basis::Cardinal(tension) => cardinal_matrix(tension),
        }
    }

    /// `Z = M_bezier⁻¹ · M`: the Bézier control points are `V = Z · G`.
    pub fn to_bezier_matrix(self) -> Matrix4 {
        match self {
            // V1, V2 at the thirds of the chord.
            Basis::Linear => [
                [1.0, 0.0, 0.0, 0.0],
                [TWO_THIRDS, THIRD, 0.0, 0.0],
                [THIRD, TWO_THIRDS, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
            ],
            // V1 = P1 + R1/3, V2 = P4 − R4/3.
            Basis::Hermite => [
                [1.0, 0.0, 0.0, 0.0],
                [1.0, 0.0, THIRD, 0.0],
                [0.0, 1.0, 0.0, -THIRD],
                [0.0, 1.0, 0.0, 0.0],
            ],
            Basis::Bezier => [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ],
            // The thirds of B1B2 are V1, V2; V0 and V3 are midpoints of the neighbouring thirds.
            Basis::BSpline => [
                [SIXTH, 2.0 * THIRD, SIXTH, 0.0],
                [0.0, TWO_THIRDS, THIRD, 0.0],
                [0.0, THIRD, TWO_THIRDS, 0.0],
                [0.0, SIXTH, 2.0 * THIRD, SIXTH],
            ],
            // V1 = P1 + R1/3 with R1 = (1 − tension)(P2 − P0)/2; likewise V2 = P2 − R2/3.
            Basis::Cardinal(tension) => {
                let s = (1.0 - tension) * SIXTH;
                [
                    [0.0, 1.0, 0.0, 0.0],
                    [-s, 1.0, s, 0.0],
                    [0.0, s, 1.0, -s],
                    [0.0, 0.0, 1.0, 0.0],
                ]
            }
        }
    }

    /// The blending functions `B(t) = T · M`: the weight of each geometry row at `t`. They
    /// are defined on the segment, so `t` is clamped to `[0, 1]` (as `Curve` clamps `u`);
    /// outside it the cubics grow like `t³` and overflow (`blend(1e200)` would be NaN).
    /// NaN counts as 0.
    pub fn blend(self, t: f64) -> [f64; 4] {
        let t = t.max(0.0).min(1.0);
        let m = self.matrix();
        let tt = [t * t * t, t * t, t, 1.0];
        let mut w = [0.0; 4];
        for (col, wc) in w.iter_mut().enumerate() {
            *wc = (0..4).map(|row| tt[row] * m[row][col]).sum();
        }
        w
    }
}

/// `A · B` for 4×4 matrices (the tests' check of the conversions).
#[cfg(test)]
fn mul(a: &Matrix4, b: &Matrix4) -> Matrix4 {
    let mut c = [[0.0; 4]; 4];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `M_bezier⁻¹`: `V0 = d`, `V1 = d + c/3`, `V2 = d + 2c/3 + b/3`, `V3 = a + b + c + d`.
    const BEZIER_INV: Matrix4 = [
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, THIRD, 1.0],
        [0.0, THIRD, TWO_THIRDS, 1.0],
        [1.0, 1.0, 1.0, 1.0],
    ];

    fn all() -> [Basis; 7] {
        [
            Basis::Linear,
            Basis::Hermite,
            Basis::Bezier,
            Basis::BSpline,
            Basis::Cardinal(0.0),
            Basis::Cardinal(0.5),
            Basis::Cardinal(-0.3),
        ]
    }

    #[test]
    fn bezier_inverse_is_an_inverse() {
        let id = mul(&BEZIER, &BEZIER_INV);
        for (i, row) in id.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert!((v - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn written_bezier_conversions_equal_the_product() {
        for basis in all() {
            let z = mul(&BEZIER_INV, &basis.matrix());
            let written = basis.to_bezier_matrix();
            for i in 0..4 {
                for j in 0..4 {
                    assert!(
                        (z[i][j] - written[i][j]).abs() < 1e-15,
                        "{basis:?} [{i}][{j}]"
                    );
                }
            }
        }
    }

    #[test]
    fn catmull_rom_is_the_textbook_matrix() {
        let m = cardinal_matrix(0.0);
        let textbook = [
            [-1.0, 3.0, -3.0, 1.0],
            [2.0, -5.0, 4.0, -1.0],
            [-1.0, 0.0, 1.0, 0.0],
            [0.0, 2.0, 0.0, 0.0],
        ];
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(m[i][j], 0.5 * textbook[i][j]);
            }
        }
    }

    #[test]
    fn blending_functions_partition_unity_for_point_bases() {
        // Hermite's tangent rows carry no position weight, so only h00 + h01 = 1.
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            for basis in [
                Basis::Linear,
                Basis::Bezier,
                Basis::BSpline,
                Basis::Cardinal(0.2),
            ] {
                let s: f64 = basis.blend(t).iter().sum();
                assert!((s - 1.0).abs() < 1e-15, "{basis:?} at {t}");
            }
            let h = Basis::Hermite.blend(t);
            assert!((h[0] + h[1] - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn blend_matches_closed_forms() {
        let t: f64 = 0.3;
        let u = 1.0 - t;
        let b = Basis::Bezier.blend(t);
        let want = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
        let h = Basis::Hermite.blend(t);
        let want_h = [
            2.0 * t.powi(3) - 3.0 * t * t + 1.0,
            -2.0 * t.powi(3) + 3.0 * t * t,
            t.powi(3) - 2.0 * t * t + t,
            t.powi(3) - t * t,
        ];
        let s = Basis::BSpline.blend(t);
        let want_s = [
            u.powi(3) / 6.0,
            (3.0 * t.powi(3) - 6.0 * t * t + 4.0) / 6.0,
            (-3.0 * t.powi(3) + 3.0 * t * t + 3.0 * t + 1.0) / 6.0,
            t.powi(3) / 6.0,
        ];
        for k in 0..4 {
            assert!((b[k] - want[k]).abs() < 1e-15);
            assert!((h[k] - want_h[k]).abs() < 1e-15);
            assert!((s[k] - want_s[k]).abs() < 1e-15);
        }
    }

    #[test]
    fn blend_clamps_t_to_the_segment() {
        for basis in all() {
            assert_eq!(basis.blend(1e200), basis.blend(1.0), "{basis:?}");
            assert_eq!(basis.blend(1.5), basis.blend(1.0), "{basis:?}");
            assert_eq!(basis.blend(-1e300), basis.blend(0.0), "{basis:?}");
            assert!(basis.blend(f64::MAX).iter().all(|w| w.is_finite()));
        }
    }
}
