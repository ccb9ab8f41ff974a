//! Geometry of the world the planner reasons about: convex polytopes
//! (environment regions, goal and start regions), boxes with their side-face
//! anchors, and the robot chain.

mod polytope;

pub(crate) use polytope::{cross, dot, sub};
pub use polytope::{Facet, Polytope, PolytopeError};

use crate::scenario::{JointAxis, Robot, Scenario};

/// Number of frames of a unit: base latch (0), six joints (1..6), tip latch (7).
pub const FRAMES: usize = 8;
/// Number of links of a unit.
pub const LINKS: usize = 7;
/// Number of side-face anchors of a box.
pub const BOX_FACES: usize = 4;

/// The planner's share of the friction cone at a landing: a box becomes
/// stable only with arrival velocity v⁻ inside the cone of
/// `LANDING_MARGIN`·μ, |v⁻_t| ≤ `LANDING_MARGIN`·μ·(−v⁻_n), so that a
/// soft-contact simulator does not slide it. The checker tests the cone of μ.
pub const LANDING_MARGIN: f64 = 0.9;

/// The gap (m) a box in motion keeps from the faces of the region that
/// holds its path: over a step t → t+1 at whose knots t−1, t and t+1 the
/// box is not stable, the planner keeps the path's Bézier hull with the box
/// inflated by this much inside one region, so that a moving box does not
/// graze a ledge it passes (a simulator's box meets the ledge's edge, tips
/// and falls). The floor of a ground region is exempt
/// ([`World::clearance_inset`]). A box that rests at knot t−1 stands there
/// at knot t still (a stable box takes no force), so that step is exempt
/// too. The checker tests the paths without it.
pub const PATH_CLEARANCE: f64 = 0.005;

/// One end of a unit; either may latch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum End {
    /// Frame 0.
    Base,
    /// Frame 7.
    Tip,
}

impl End {
    /// Both ends, base first.
    pub const BOTH: [End; 2] = [End::Base, End::Tip];

    /// Index of the end's frame.
    pub fn frame(self) -> usize {
        match self {
            End::Base => 0,
            End::Tip => FRAMES - 1,
        }
    }

    /// Index of the frame next to the end (the end link's other point).
    pub fn inner_frame(self) -> usize {
        match self {
            End::Base => 1,
            End::Tip => FRAMES - 2,
        }
    }

    /// Index of the end link.
    pub fn link(self) -> usize {
        match self {
            End::Base => 0,
            End::Tip => LINKS - 1,
        }
    }

    /// The other end.
    pub fn other(self) -> End {
        match self {
            End::Base => End::Tip,
            End::Tip => End::Base,
        }
    }

    /// Name used in plan.json.
    pub fn name(self) -> &'static str {
        match self {
            End::Base => "base",
            End::Tip => "tip",
        }
    }

    /// 0 for base, 1 for tip.
    pub fn index(self) -> usize {
        match self {
            End::Base => 0,
            End::Tip => 1,
        }
    }
}

/// Outward unit normals of a box's four side faces, in anchor order
/// (+x, −x, +y, −y). Anchor s sits at the centre of face s.
pub const FACE_NORMALS: [[f64; 3]; BOX_FACES] = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
];

/// Names of the four side faces, in anchor order.
pub const FACE_NAMES: [&str; BOX_FACES] = ["+x", "-x", "+y", "-y"];

/// o[s]: offset from a box centre to the centre of side face s.
pub fn face_offset(size: [f64; 3], face: usize) -> [f64; 3] {
    let n = FACE_NORMALS[face];
    [
        n[0] * size[0] / 2.0,
        n[1] * size[1] / 2.0,
        n[2] * size[2] / 2.0,
    ]
}

/// Offsets from a box centre to its 8 corners.
pub fn corner_offsets(size: [f64; 3]) -> [[f64; 3]; 8] {
    let h = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
    let mut out = [[0.0; 3]; 8];
    for (i, c) in out.iter_mut().enumerate() {
        for k in 0..3 {
            c[k] = if (i >> k) & 1 == 1 { h[k] } else { -h[k] };
        }
    }
    out
}

/// Sum of the link lengths: the largest distance between a unit's two ends.
pub fn chain_length(robot: &Robot) -> f64 {
    robot.link_lengths.iter().sum()
}

/// Whether joint `k` (1..=6, between link k−1 and link k) twists about the link axis.
pub fn joint_is_twist(robot: &Robot, joint: usize) -> bool {
    robot.joint_axes[joint - 1] == JointAxis::Twist
}

/// Whether the middle joints (2–5) all bend: their axes are one, so the
/// links between frames 1 and 6 move in one plane.
pub fn middle_joints_bend(robot: &Robot) -> bool {
    (2..=FRAMES - 3).all(|j| !joint_is_twist(robot, j))
}

/// The geometry derived once from a scenario and shared by every formulation.
#[derive(Debug, Clone)]
pub struct World {
    /// Environment regions in scenario order.
    pub regions: Vec<Polytope>,
    /// Floor height of each region (`Some` for ground regions).
    pub floors: Vec<Option<f64>>,
    /// Goal region of each box.
    pub goals: Vec<Polytope>,
    /// Start region of the units.
    pub start_region: Polytope,
    /// Axis-aligned bounds of everything (regions), used for big-M values.
    pub bounds: ([f64; 3], [f64; 3]),
}

impl World {
    /// How far, per metre of clearance, a moving box's centre moves in from
    /// the facet of region `r` with outward `normal`: ‖n‖₁ (the box's
    /// support grows by c along every axis), or `None` for a ground
    /// region's floor, which a carried box may skim (its contact there is a
    /// plane under it that takes no load, where an edge across its way
    /// would stop it). The MIP and the NLPs both inset facets by this.
    pub fn clearance_inset(&self, r: usize, normal: [f64; 3]) -> Option<f64> {
        let floor = self.floors[r].is_some() && normal[2] < -1.0 + 1e-9;
        (!floor).then(|| normal.iter().map(|c| c.abs()).sum())
    }

    /// The facets of region `r` that keep the centre of a box of half
    /// extents `half` inside it, each moved in by its
    /// [`World::clearance_inset`] times [`PATH_CLEARANCE`] where the box is
    /// `moving`.
    pub fn path_facets(&self, r: usize, half: [f64; 3], moving: bool) -> Vec<Facet> {
        let mut facets = self.regions[r].shrunk_facets(half);
        if moving {
            for f in &mut facets {
                if let Some(inset) = self.clearance_inset(r, f.normal) {
                    f.offset -= inset * PATH_CLEARANCE;
                }
            }
        }
        facets
    }

    /// Builds the geometry of a validated scenario.
    pub fn new(scenario: &Scenario) -> World {
        let regions: Vec<Polytope> = scenario
            .regions
            .iter()
            .map(|r| Polytope::from_shape(&r.shape).expect("validated"))
            .collect();
        let floors = scenario
            .regions
            .iter()
            .zip(&regions)
            .map(|(r, p)| match r.kind {
                crate::scenario::RegionKind::Ground => p.floor(),
                crate::scenario::RegionKind::Air => None,
            })
            .collect();
        let goals = scenario
            .boxes
            .iter()
            .map(|b| Polytope::from_shape(&b.goal.shape).expect("validated"))
            .collect();
        let start_region = Polytope::from_shape(&scenario.units.start_region).expect("validated");
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &regions {
            for v in &p.vertices {
                for k in 0..3 {
                    lo[k] = lo[k].min(v[k]);
                    hi[k] = hi[k].max(v[k]);
                }
            }
        }
        World {
            regions,
            floors,
            goals,
            start_region,
            bounds: (lo, hi),
        }
    }

    /// Distance from `p` to the nearest floor (the bottom face of a ground
    /// region) among the regions `among` accepts, m; infinite if none.
    pub fn floor_distance(&self, p: [f64; 3], among: impl Fn(usize) -> bool) -> f64 {
        let mut best = f64::INFINITY;
        for (r, (region, floor)) in self.regions.iter().zip(&self.floors).enumerate() {
            let Some(z) = *floor else { continue };
            if !among(r) {
                continue;
            }
            let on_floor = [p[0], p[1], z];
            if region.contains(on_floor, 1e-9) {
                best = best.min((p[2] - z).abs());
                continue;
            }
            // Outside the floor polygon: the nearest point is on its boundary.
            for face in region.faces() {
                if face.iter().any(|v| (v[2] - z).abs() > 1e-9) {
                    continue;
                }
                for (i, &a) in face.iter().enumerate() {
                    let b = face[(i + 1) % face.len()];
                    best = best.min(segment_distance(p, a, b));
                }
            }
        }
        best
    }

    /// Axis-aligned bounds of the floor face of region `r` (`None` for an
    /// air region).
    pub fn floor_bounds(&self, r: usize) -> Option<([f64; 3], [f64; 3])> {
        let z = self.floors[r]?;
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in self.regions[r]
            .vertices
            .iter()
            .filter(|v| (v[2] - z).abs() <= 1e-9)
        {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        Some((lo, hi))
    }

    /// The largest extent of the workspace along any axis, m.
    pub fn extent(&self) -> f64 {
        (0..3)
            .map(|k| self.bounds.1[k] - self.bounds.0[k])
            .fold(0.0, f64::max)
    }
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = sub(b, a);
    let len2 = dot(ab, ab);
    let u = if len2 > 0.0 {
        (dot(sub(p, a), ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + u * ab[0], a[1] + u * ab[1], a[2] + u * ab[2]];
    let d = sub(p, q);
    dot(d, d).sqrt()
}

/// Euclidean distance between two axis-aligned boxes (0 when they touch).
pub fn box_gap(a: ([f64; 3], [f64; 3]), b: ([f64; 3], [f64; 3])) -> f64 {
    (0..3)
        .map(|k| (a.0[k] - b.1[k]).max(b.0[k] - a.1[k]).max(0.0).powi(2))
        .sum::<f64>()
        .sqrt()
}
