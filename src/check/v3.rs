//! Small 3-vector and rotation helpers of the checker (kept here so the
//! checker depends on nothing but the plan and the geometry module).

pub type V3 = [f64; 3];

pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

pub fn neg(a: V3) -> V3 {
    [-a[0], -a[1], -a[2]]
}

pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

pub fn dist(a: V3, b: V3) -> f64 {
    norm(sub(a, b))
}

/// `a / ‖a‖`, or `a` unchanged when it has no length.
pub fn unit(a: V3) -> V3 {
    let n = norm(a);
    if n > 0.0 && n.is_finite() {
        scale(a, 1.0 / n)
    } else {
        a
    }
}

pub fn finite(a: V3) -> bool {
    a.iter().all(|x| x.is_finite())
}

/// Column `c` of a rotation stored as rows.
pub fn col(r: &[[f64; 3]; 3], c: usize) -> V3 {
    [r[0][c], r[1][c], r[2][c]]
}

/// Largest entry of |RᵀR − I|.
pub fn orthonormality_error(r: &[[f64; 3]; 3]) -> f64 {
    let mut worst: f64 = 0.0;
    for a in 0..3 {
        for b in 0..3 {
            let g = dot(col(r, a), col(r, b));
            let e = (g - if a == b { 1.0 } else { 0.0 }).abs();
            worst = if e.is_nan() {
                f64::INFINITY
            } else {
                worst.max(e)
            };
        }
    }
    worst
}

pub fn det(r: &[[f64; 3]; 3]) -> f64 {
    dot(col(r, 0), cross(col(r, 1), col(r, 2)))
}

/// Largest entry of |A − B|.
pub fn max_abs_diff(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let e = (a[i][j] - b[i][j]).abs();
            worst = if e.is_nan() {
                f64::INFINITY
            } else {
                worst.max(e)
            };
        }
    }
    worst
}

/// Short human-readable number: 6 decimals, or scientific for tiny / huge values.
pub fn g(x: f64) -> String {
    if x == 0.0 || (x.abs() >= 1e-3 && x.abs() < 1e6) {
        let s = format!("{x:.6}");
        let s = s.trim_end_matches('0');
        let s = s.strip_suffix('.').unwrap_or(s);
        if s == "-0" {
            "0".into()
        } else {
            s.to_string()
        }
    } else {
        format!("{x:.3e}")
    }
}

/// A vector as "(x, y, z)".
pub fn gv(a: V3) -> String {
    format!("({}, {}, {})", g(a[0]), g(a[1]), g(a[2]))
}
