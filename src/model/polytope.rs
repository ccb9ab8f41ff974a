//! Convex polytopes: vertex and facet representations.

use crate::scenario::Shape;

/// A facet plane a·x ≤ b with unit normal a (pointing out of the polytope).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Facet {
    /// Outward unit normal.
    pub normal: [f64; 3],
    /// Offset: a·x ≤ offset for points inside.
    pub offset: f64,
}

/// A convex polytope with non-zero volume, in both representations.
#[derive(Debug, Clone, PartialEq)]
pub struct Polytope {
    /// Vertices as given (after converting `min`/`max`).
    pub vertices: Vec<[f64; 3]>,
    /// Facets of the convex hull.
    pub facets: Vec<Facet>,
}

/// a − b.
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a × b.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a · b.
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Why a vertex list is not a usable convex region.
#[derive(Debug, Clone, PartialEq)]
pub enum PolytopeError {
    /// Fewer than 4 vertices.
    TooFewVertices(usize),
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// All vertices on one plane (zero volume).
    Degenerate,
    /// `min` not below `max` on some axis.
    EmptyBox(usize),
    /// Neither `vertices` nor `min`+`max`, or both.
    Ambiguous,
    /// A listed vertex lies strictly inside the hull (the list is not the
    /// vertex set of a convex polytope).
    InteriorVertex(usize),
}

impl std::fmt::Display for PolytopeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PolytopeError::TooFewVertices(n) => {
                write!(
                    f,
                    "{n} vertices given; a region needs at least 4 not on one plane"
                )
            }
            PolytopeError::NotFinite => write!(f, "a coordinate is NaN or infinite"),
            PolytopeError::Degenerate => {
                write!(f, "all vertices lie on one plane (zero volume)")
            }
            PolytopeError::EmptyBox(k) => {
                write!(f, "min[{k}] must be smaller than max[{k}]")
            }
            PolytopeError::Ambiguous => {
                write!(f, "give either `vertices` or both `min` and `max`")
            }
            PolytopeError::InteriorVertex(i) => {
                write!(
                    f,
                    "vertex {i} lies inside the hull of the others (not convex position)"
                )
            }
        }
    }
}

const TOL: f64 = 1e-9;

impl Polytope {
    /// Builds a polytope from a scenario shape.
    pub fn from_shape(shape: &Shape) -> Result<Polytope, PolytopeError> {
        match (&shape.vertices, shape.min, shape.max) {
            (Some(v), None, None) => Polytope::from_vertices(v.clone()),
            (None, Some(lo), Some(hi)) => Polytope::aabb(lo, hi),
            _ => Err(PolytopeError::Ambiguous),
        }
    }

    /// An axis-aligned box.
    pub fn aabb(lo: [f64; 3], hi: [f64; 3]) -> Result<Polytope, PolytopeError> {
        for k in 0..3 {
            if !lo[k].is_finite() || !hi[k].is_finite() {
                return Err(PolytopeError::NotFinite);
            }
            if lo[k] >= hi[k] {
                return Err(PolytopeError::EmptyBox(k));
            }
        }
        let mut v = Vec::with_capacity(8);
        for i in 0..8 {
            let pick = |k: usize| if (i >> k) & 1 == 1 { hi[k] } else { lo[k] };
            v.push([pick(0), pick(1), pick(2)]);
        }
        Polytope::from_vertices(v)
    }

    /// Computes the facets of the convex hull of `vertices` (brute force over
    /// vertex triples; regions have few vertices).
    pub fn from_vertices(vertices: Vec<[f64; 3]>) -> Result<Polytope, PolytopeError> {
        if vertices.iter().flatten().any(|x| !x.is_finite()) {
            return Err(PolytopeError::NotFinite);
        }
        if vertices.len() < 4 {
            return Err(PolytopeError::TooFewVertices(vertices.len()));
        }
        let scale = vertices
            .iter()
            .flatten()
            .fold(1.0f64, |m, x| m.max(x.abs()));
        let tol = TOL * scale;
        let n = vertices.len();
        let mut facets: Vec<Facet> = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let c = cross(sub(vertices[j], vertices[i]), sub(vertices[k], vertices[i]));
                    let len = dot(c, c).sqrt();
                    if len <= tol * scale {
                        continue;
                    }
                    let mut a = [c[0] / len, c[1] / len, c[2] / len];
                    let mut b = dot(a, vertices[i]);
                    let (mut above, mut below) = (false, false);
                    for v in &vertices {
                        let s = dot(a, *v) - b;
                        above |= s > tol;
                        below |= s < -tol;
                    }
                    if above && below {
                        continue;
                    }
                    if !below && !above {
                        continue; // all coplanar with this triple
                    }
                    if above {
                        a = [-a[0], -a[1], -a[2]];
                        b = -b;
                    }
                    let dup = facets
                        .iter()
                        .any(|f| dot(f.normal, a) > 1.0 - 1e-9 && (f.offset - b).abs() <= tol);
                    if !dup {
                        facets.push(Facet {
                            normal: a,
                            offset: b,
                        });
                    }
                }
            }
        }
        if facets.len() < 4 {
            return Err(PolytopeError::Degenerate);
        }
        for (i, v) in vertices.iter().enumerate() {
            if facets.iter().all(|f| dot(f.normal, *v) < f.offset - tol) {
                return Err(PolytopeError::InteriorVertex(i));
            }
        }
        Ok(Polytope { vertices, facets })
    }

    /// Largest violation of the facet inequalities at `p` (≤ 0 inside).
    pub fn violation(&self, p: [f64; 3]) -> f64 {
        self.facets
            .iter()
            .map(|f| dot(f.normal, p) - f.offset)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Whether `p` lies inside (within `tol`).
    pub fn contains(&self, p: [f64; 3], tol: f64) -> bool {
        self.violation(p) <= tol
    }

    /// Support value h(a) = max over the axis-aligned box of half-extents `half`
    /// of a·x, for each facet: the facets of the region the box centre must stay
    /// in for the whole box to be inside.
    pub fn shrunk_facets(&self, half: [f64; 3]) -> Vec<Facet> {
        self.facets
            .iter()
            .map(|f| Facet {
                normal: f.normal,
                offset: f.offset
                    - (f.normal[0].abs() * half[0]
                        + f.normal[1].abs() * half[1]
                        + f.normal[2].abs() * half[2]),
            })
            .collect()
    }

    /// Height of the floor: `Some(z)` if the polytope has a horizontal bottom facet.
    pub fn floor(&self) -> Option<f64> {
        self.facets
            .iter()
            .find(|f| f.normal[2] < -1.0 + 1e-9)
            .map(|f| -f.offset)
    }

    /// Centroid of the vertices.
    pub fn centroid(&self) -> [f64; 3] {
        let n = self.vertices.len() as f64;
        let mut c = [0.0; 3];
        for v in &self.vertices {
            for k in 0..3 {
                c[k] += v[k] / n;
            }
        }
        c
    }

    /// Axis-aligned bounds of the vertices.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }

    /// The polygon of every facet: the vertices on its plane, ordered
    /// counter-clockwise seen from outside (for drawing).
    pub fn faces(&self) -> Vec<Vec<[f64; 3]>> {
        let scale = self
            .vertices
            .iter()
            .flatten()
            .fold(1.0f64, |m, x| m.max(x.abs()));
        let mut out = Vec::with_capacity(self.facets.len());
        for f in &self.facets {
            let on: Vec<[f64; 3]> = self
                .vertices
                .iter()
                .copied()
                .filter(|v| (dot(f.normal, *v) - f.offset).abs() <= 1e-6 * scale)
                .collect();
            let Some(&first) = on.first() else { continue };
            let n = on.len() as f64;
            let c = on.iter().fold([0.0; 3], |c, v| {
                [c[0] + v[0] / n, c[1] + v[1] / n, c[2] + v[2] / n]
            });
            let u = sub(first, c);
            let w = cross(f.normal, u);
            let angle = |v: &[f64; 3]| {
                let d = sub(*v, c);
                dot(d, w).atan2(dot(d, u))
            };
            let mut poly = on.clone();
            poly.sort_by(|a, b| angle(a).total_cmp(&angle(b)));
            out.push(poly);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_has_six_facets_and_floor() {
        let p = Polytope::aabb([0.0, 0.0, 0.0], [1.0, 2.0, 3.0]).unwrap();
        assert_eq!(p.facets.len(), 6);
        assert_eq!(p.floor(), Some(0.0));
        assert!(p.contains([0.5, 1.0, 1.0], 0.0));
        assert!(!p.contains([1.5, 1.0, 1.0], 1e-9));
        let s = p.shrunk_facets([0.25, 0.25, 0.25]);
        assert!(s
            .iter()
            .any(|f| f.normal[0] > 0.99 && (f.offset - 0.75).abs() < 1e-12));
        let faces = p.faces();
        assert_eq!(faces.len(), 6);
        for (face, f) in faces.iter().zip(&p.facets) {
            assert_eq!(face.len(), 4);
            // Counter-clockwise seen from outside: the polygon's normal is the facet's.
            let n = cross(sub(face[1], face[0]), sub(face[2], face[0]));
            assert!(dot(n, f.normal) > 0.0);
        }
    }

    #[test]
    fn tetrahedron_and_degenerate() {
        let t = Polytope::from_vertices(vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ])
        .unwrap();
        assert_eq!(t.facets.len(), 4);
        let flat = Polytope::from_vertices(vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ]);
        assert_eq!(flat, Err(PolytopeError::Degenerate));
        let inner = Polytope::from_vertices(vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.1, 0.1, 0.1],
        ]);
        assert_eq!(inner, Err(PolytopeError::InteriorVertex(4)));
    }
}
