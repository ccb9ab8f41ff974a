//! Polyhedral approximations of the Euclidean ball used by the MIP: the 13
//! directions of the axes, face diagonals and body diagonals of a cube.
//! `|d·x| ≤ r` for all 13 d is an outer approximation of ‖x‖ ≤ r (used for
//! link lengths and speeds); scaled by [`inner_scale`] it becomes an inner one
//! (used for ‖f‖ ≤ f_max, so MIP forces never exceed the exact limit).

use std::sync::OnceLock;

/// The 13 unit directions (one of each ± pair).
pub fn directions() -> &'static [[f64; 3]; 13] {
    static DIRS: OnceLock<[[f64; 3]; 13]> = OnceLock::new();
    DIRS.get_or_init(|| {
        let s2 = 1.0 / 2f64.sqrt();
        let s3 = 1.0 / 3f64.sqrt();
        [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [s2, s2, 0.0],
            [s2, -s2, 0.0],
            [s2, 0.0, s2],
            [s2, 0.0, -s2],
            [0.0, s2, s2],
            [0.0, s2, -s2],
            [s3, s3, s3],
            [s3, s3, -s3],
            [s3, -s3, s3],
            [-s3, s3, s3],
        ]
    })
}

/// Factor c < 1 such that {x : |d·x| ≤ c·r ∀d} lies inside the ball of radius r:
/// the reciprocal of the largest vertex norm of {x : |d·x| ≤ 1}.
pub fn inner_scale() -> f64 {
    static SCALE: OnceLock<f64> = OnceLock::new();
    *SCALE.get_or_init(|| {
        let d = directions();
        let mut planes: Vec<[f64; 3]> = Vec::new();
        for v in d {
            planes.push(*v);
            planes.push([-v[0], -v[1], -v[2]]);
        }
        let mut worst: f64 = 0.0;
        for i in 0..planes.len() {
            for j in i + 1..planes.len() {
                for k in j + 1..planes.len() {
                    let (a, b, c) = (planes[i], planes[j], planes[k]);
                    let det = a[0] * (b[1] * c[2] - b[2] * c[1])
                        - a[1] * (b[0] * c[2] - b[2] * c[0])
                        + a[2] * (b[0] * c[1] - b[1] * c[0]);
                    if det.abs() < 1e-9 {
                        continue;
                    }
                    // Solve [a; b; c] x = 1 by Cramer's rule.
                    let col = |m: [[f64; 3]; 3]| {
                        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
                    };
                    let x = [
                        col([[1.0, a[1], a[2]], [1.0, b[1], b[2]], [1.0, c[1], c[2]]]) / det,
                        col([[a[0], 1.0, a[2]], [b[0], 1.0, b[2]], [c[0], 1.0, c[2]]]) / det,
                        col([[a[0], a[1], 1.0], [b[0], b[1], 1.0], [c[0], c[1], 1.0]]) / det,
                    ];
                    let inside = planes
                        .iter()
                        .all(|p| p[0] * x[0] + p[1] * x[1] + p[2] * x[2] <= 1.0 + 1e-9);
                    if inside {
                        worst = worst.max((x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt());
                    }
                }
            }
        }
        1.0 / worst
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inner_polytope_lies_in_the_ball_and_is_not_too_small() {
        let c = inner_scale();
        assert!(c > 0.85 && c < 1.0, "scale {c}");
        // Random directions: the inner polytope's boundary point is within the ball.
        for i in 0..200 {
            let t = i as f64 * 0.37;
            let u = [
                t.sin() * (2.0 * t).cos(),
                t.sin() * (2.0 * t).sin(),
                t.cos(),
            ];
            let m = directions()
                .iter()
                .map(|d| (d[0] * u[0] + d[1] * u[1] + d[2] * u[2]).abs())
                .fold(0.0, f64::max);
            let r = c / m; // largest s with s·u inside the polytope
            assert!(r <= 1.0 + 1e-9);
        }
    }
}
