//! Separation of two convex hulls of point sets, computed exactly (no solver).
//!
//! For point sets P and Q the best separating plane aᵀx = b (‖a‖ = 1) with
//! aᵀp + m ≤ b ≤ aᵀq − m maximises the margin
//! m = ½ · max_{‖a‖=1} min_{d ∈ D} aᵀd over the Minkowski difference
//! D = conv{q − p}. When the hulls are disjoint or touch, m ≥ 0. When they
//! overlap, the origin lies inside D and −m is half the distance from the
//! origin to the nearest facet of D, i.e. half the penetration depth (the
//! shortest translation of one body that separates them). The checker reports
//! max(0, −m): the amount by which the best plane is violated on each side.

use super::v3::{cross, dot, norm, sub, unit, V3};

/// Half the penetration depth of conv(`p`) and conv(`q`), m: 0 when some plane
/// separates them (touching allowed), `∞` when a coordinate is not finite.
///
/// With h(u) = max_q uᵀq − min_p uᵀp the support function of D, the hulls are
/// separable iff h(u) ≤ 0 for some unit u, and otherwise the penetration depth
/// is min_u h(u), attained at a facet normal of D. Every facet of a Minkowski
/// sum is a facet of one summand plus a vertex of the other, or the sum of two
/// non-parallel edges, so the normals of all point triples of P and of Q and
/// the cross products of all point pairs of P with all point pairs of Q
/// contain every facet normal of D; any extra candidate is a unit vector too,
/// so the minimum over the candidates is exactly min_u h(u).
pub fn overlap_depth(p: &[V3], q: &[V3]) -> f64 {
    if p.is_empty() || q.is_empty() {
        return 0.0;
    }
    if p.iter().chain(q).flatten().any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    let p = dedup(p);
    let q = dedup(q);
    let scale = p
        .iter()
        .chain(&q)
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let tiny = 1e-12 * (1.0 + scale * scale);
    // h(u) and h(−u) in one pass.
    let support = |u: V3| {
        let (mut qmax, mut qmin) = (f64::NEG_INFINITY, f64::INFINITY);
        for x in &q {
            let s = dot(u, *x);
            qmax = qmax.max(s);
            qmin = qmin.min(s);
        }
        let (mut pmax, mut pmin) = (f64::NEG_INFINITY, f64::INFINITY);
        for x in &p {
            let s = dot(u, *x);
            pmax = pmax.max(s);
            pmin = pmin.min(s);
        }
        (qmax - pmin).min(pmax - qmin)
    };
    let mut best = f64::INFINITY;
    // Whether some facet-normal candidate exists (else D is a point or a
    // segment, which a plane through the origin always contains).
    let mut structural = false;
    let mut consider = |c: V3, threshold: f64, is_structural: bool| {
        let len = norm(c);
        if len > threshold {
            best = best.min(support([c[0] / len, c[1] / len, c[2] / len]));
            structural |= is_structural;
        }
    };
    // Quick certificates first: the axes and the centroid difference.
    let centroid = |s: &[V3]| {
        let n = s.len() as f64;
        s.iter().fold([0.0; 3], |c, x| {
            [c[0] + x[0] / n, c[1] + x[1] / n, c[2] + x[2] / n]
        })
    };
    for c in [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        sub(centroid(&q), centroid(&p)),
    ] {
        consider(c, 0.0, false);
    }
    for set in [&p, &q] {
        let n = set.len();
        for i in 0..n {
            for j in i + 1..n {
                let e = sub(set[j], set[i]);
                for k in j + 1..n {
                    consider(cross(e, sub(set[k], set[i])), tiny, true);
                }
            }
        }
    }
    let edges = |s: &[V3]| {
        let mut out = Vec::new();
        for i in 0..s.len() {
            for j in i + 1..s.len() {
                out.push(unit(sub(s[j], s[i])));
            }
        }
        out
    };
    let (ep, eq) = (edges(&p), edges(&q));
    for a in &ep {
        for b in &eq {
            consider(cross(*a, *b), 1e-12, true);
        }
    }
    if !structural || !best.is_finite() || best <= 0.0 {
        // Separable, or D is a point or a segment (a plane containing it
        // separates the sets, touching).
        return 0.0;
    }
    best / 2.0
}

fn dedup(s: &[V3]) -> Vec<V3> {
    let mut out: Vec<V3> = Vec::with_capacity(s.len());
    for x in s {
        if !out.contains(x) {
            out.push(*x);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(c: V3, h: f64) -> Vec<V3> {
        (0..8)
            .map(|i| {
                let s = |k: usize| if (i >> k) & 1 == 1 { h } else { -h };
                [c[0] + s(0), c[1] + s(1), c[2] + s(2)]
            })
            .collect()
    }

    #[test]
    fn cubes() {
        let a = cube([0.0; 3], 0.5);
        assert_eq!(overlap_depth(&a, &cube([1.0, 0.0, 0.0], 0.5)), 0.0);
        assert_eq!(overlap_depth(&a, &cube([2.0, 0.3, 0.1], 0.5)), 0.0);
        let d = overlap_depth(&a, &cube([0.8, 0.0, 0.0], 0.5));
        assert!((d - 0.1).abs() < 1e-12, "{d}");
        let d = overlap_depth(&a, &cube([0.7, 0.9, 0.0], 0.5));
        assert!((d - 0.05).abs() < 1e-12, "{d}");
    }

    #[test]
    fn segments_touch() {
        let s1 = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let s2 = vec![[0.5, -0.5, 0.0], [0.5, 0.5, 0.0]];
        assert_eq!(overlap_depth(&s1, &s2), 0.0);
    }
}
