//! Rotation-matrix helpers of the motion module (3 × 3, stored as rows like
//! plan.json): products, rotations about a local axis, quaternions. The
//! 3-vector helpers are the checker's (`check::v3`).

use crate::check::v3::{col, V3};

/// A rotation matrix, stored as rows (`r[i][j]` = R_ij).
pub type M3 = [[f64; 3]; 3];

/// The identity.
pub const IDENTITY: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A local axis of a frame: the link axis x or the bend axis z.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Column 0 of R: the link axis.
    X,
    /// Column 2 of R: the bend axis.
    Z,
}

/// A·B.
pub fn mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Aᵀ.
pub fn transpose(a: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// Rᵀv: a world vector in the frame R.
pub fn apply_transpose(r: &M3, v: V3) -> V3 {
    std::array::from_fn(|c| (0..3).map(|i| r[i][c] * v[i]).sum())
}

/// Rot(axis, θ): rotation by θ about the local x or z axis.
pub fn about(axis: Axis, angle: f64) -> M3 {
    let (c, s) = (angle.cos(), angle.sin());
    match axis {
        Axis::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        Axis::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// θ of the rotation about `axis` nearest to `rel` (Frobenius norm): for x,
/// θ = atan2(R₂₁ − R₁₂, R₁₁ + R₂₂); for z, θ = atan2(R₁₀ − R₀₁, R₀₀ + R₁₁).
/// Exact when `rel` is such a rotation; in (−π, π].
pub fn angle_about(axis: Axis, rel: &M3) -> f64 {
    match axis {
        Axis::X => (rel[2][1] - rel[1][2]).atan2(rel[1][1] + rel[2][2]),
        Axis::Z => (rel[1][0] - rel[0][1]).atan2(rel[0][0] + rel[1][1]),
    }
}

/// The world direction of a local axis of R.
pub fn axis_of(r: &M3, axis: Axis) -> V3 {
    match axis {
        Axis::X => col(r, 0),
        Axis::Z => col(r, 2),
    }
}

/// Unit quaternion [w, x, y, z] of R (Shepperd's method), with the sign
/// that makes w ≥ 0.
pub fn quaternion(r: &M3) -> [f64; 4] {
    let tr = r[0][0] + r[1][1] + r[2][2];
    let q = if tr > 0.0 {
        let s = 2.0 * (tr + 1.0).sqrt();
        [
            s / 4.0,
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
        ]
    } else if r[0][0] > r[1][1] && r[0][0] > r[2][2] {
        let s = 2.0 * (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt();
        [
            (r[2][1] - r[1][2]) / s,
            s / 4.0,
            (r[0][1] + r[1][0]) / s,
            (r[0][2] + r[2][0]) / s,
        ]
    } else if r[1][1] > r[2][2] {
        let s = 2.0 * (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt();
        [
            (r[0][2] - r[2][0]) / s,
            (r[0][1] + r[1][0]) / s,
            s / 4.0,
            (r[1][2] + r[2][1]) / s,
        ]
    } else {
        let s = 2.0 * (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt();
        [
            (r[1][0] - r[0][1]) / s,
            (r[0][2] + r[2][0]) / s,
            (r[1][2] + r[2][1]) / s,
            s / 4.0,
        ]
    };
    let q = normalize4(q);
    if q[0] < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}

/// R of a unit quaternion [w, x, y, z].
pub fn from_quaternion(q: [f64; 4]) -> M3 {
    let [w, x, y, z] = q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn dot4(a: [f64; 4], b: [f64; 4]) -> f64 {
    (0..4).map(|i| a[i] * b[i]).sum()
}

fn normalize4(q: [f64; 4]) -> [f64; 4] {
    let n = dot4(q, q).sqrt();
    if n > 0.0 {
        q.map(|c| c / n)
    } else {
        [1.0, 0.0, 0.0, 0.0]
    }
}

/// `q`, or −q when that is nearer to `reference` (the same rotation; keeps a
/// quaternion series continuous).
pub fn same_hemisphere(q: [f64; 4], reference: [f64; 4]) -> [f64; 4] {
    if dot4(q, reference) < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}

/// Spherical linear interpolation from `a` (s = 0) to `b` (s = 1) along the
/// shorter arc.
pub fn slerp(a: [f64; 4], b: [f64; 4], s: f64) -> [f64; 4] {
    let b = same_hemisphere(b, a);
    let c = dot4(a, b).min(1.0);
    if c > 1.0 - 1e-12 {
        return normalize4(std::array::from_fn(|i| a[i] + s * (b[i] - a[i])));
    }
    let omega = c.acos();
    let (wa, wb) = (
        ((1.0 - s) * omega).sin() / omega.sin(),
        (s * omega).sin() / omega.sin(),
    );
    normalize4(std::array::from_fn(|i| wa * a[i] + wb * b[i]))
}

/// The rotation a fraction `s` of the way from `a` to `b` along the shorter
/// arc ([`slerp`] of their quaternions).
pub fn slerp_rotation(a: &M3, b: &M3, s: f64) -> M3 {
    from_quaternion(slerp(quaternion(a), quaternion(b), s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::v3::max_abs_diff;

    #[test]
    fn quaternion_round_trip_in_every_branch() {
        let rs = [
            IDENTITY,
            about(Axis::X, 3.0),
            about(Axis::Z, -3.1),
            mul(&about(Axis::X, 2.9), &about(Axis::Z, 1.7)),
            mul(&about(Axis::Z, 3.1), &about(Axis::X, -0.4)),
        ];
        for r in rs {
            assert!(max_abs_diff(&from_quaternion(quaternion(&r)), &r) < 1e-14);
        }
    }

    #[test]
    fn angle_about_inverts_about() {
        for k in -31..=31 {
            let a = k as f64 * 0.1;
            assert!((angle_about(Axis::X, &about(Axis::X, a)) - a).abs() < 1e-14);
            assert!((angle_about(Axis::Z, &about(Axis::Z, a)) - a).abs() < 1e-14);
        }
    }

    #[test]
    fn slerp_ends_and_middle() {
        let a = quaternion(&IDENTITY);
        let b = quaternion(&about(Axis::Z, 1.0));
        assert!(max_abs_diff(&from_quaternion(slerp(a, b, 0.0)), &IDENTITY) < 1e-14);
        assert!(max_abs_diff(&from_quaternion(slerp(a, b, 1.0)), &about(Axis::Z, 1.0)) < 1e-14);
        assert!(max_abs_diff(&from_quaternion(slerp(a, b, 0.5)), &about(Axis::Z, 0.5)) < 1e-14);
    }
}
