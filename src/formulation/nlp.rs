//! The nonlinear side, given the modes and connections of the MIP: rotation
//! kinematics of every unit, latching of ends to anchors and to each other,
//! separating planes (unit–unit, unit–box), force and latch-moment norms,
//! friction cones and the moment balance of every box. Built per knot, so the
//! ADMM step solves T small NLPs in parallel; the polish step builds all knots
//! into one model and adds the couplings (dynamics, speeds).
//!
//! Rotations: link k carries R_k = [x_k, z_k × x_k, z_k], with x_k the link
//! axis and z_k the bend axis. A twist joint shares x between its two links, a
//! bend joint shares z, so the paper's axis-alignment equation
//! R[j−1]·z = R[j]·z holds by construction and the remaining equations
//! (‖x‖ = ‖z‖ = 1, x·z = 0 for the vectors a link owns) are non-redundant.
//! Positions follow p[k+1] = p[k] + ℓ_k·x_k.

use std::collections::BTreeMap;

use super::{BoxMode, ContactKind, Family, StepModes, Support, SupportKind, Target, UnitMode};
use crate::model::{
    corner_offsets, cross, dot, face_offset, sub, End, World, BOX_FACES, FACE_NORMALS, FRAMES,
    LANDING_MARGIN, LINKS,
};
use crate::scenario::{JointAxis, Scenario};
use crate::solve::expr::{const3, cross3, dot3, vec3, Vec3};
use crate::solve::{Expr, NlpModel, Var};

/// Three variables of a 3-vector.
pub type Var3 = [Var; 3];

/// A body that takes part in collision avoidance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Body {
    /// A unit (its 8 joint points).
    Unit(usize),
    /// A box (its 8 corners).
    Box(usize),
}

/// Values of the NLP quantities at one knot: warm start in, solution out.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct KnotState {
    /// p_B per box.
    pub box_position: Vec<[f64; 3]>,
    /// Box velocity per box (polish only; zero elsewhere).
    pub box_velocity: Vec<[f64; 3]>,
    /// Joint points per unit.
    pub points: Vec<[[f64; 3]; FRAMES]>,
    /// Link axes x_k per unit.
    pub axes: Vec<[[f64; 3]; LINKS]>,
    /// Bend axes z_k per unit.
    pub bends: Vec<[[f64; 3]; LINKS]>,
    /// Contact forces on box b at face s from unit l, key (b, s, l).
    pub forces: BTreeMap<(usize, usize, usize), [f64; 3]>,
    /// Latch moments on box b at face s, key (b, s).
    pub latch_moments: BTreeMap<(usize, usize), [f64; 3]>,
    /// Separating planes (a, b) per pair of bodies.
    pub planes: BTreeMap<(Body, Body), ([f64; 3], f64)>,
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn normalize_or(v: [f64; 3], fallback: [f64; 3]) -> [f64; 3] {
    let n = norm(v);
    if n > 1e-9 {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        fallback
    }
}

/// A unit vector orthogonal to `x`, close to `hint`.
fn orthogonal_to(x: [f64; 3], hint: [f64; 3]) -> [f64; 3] {
    let h = sub(
        hint,
        [
            x[0] * dot(x, hint),
            x[1] * dot(x, hint),
            x[2] * dot(x, hint),
        ],
    );
    if norm(h) > 1e-6 {
        return normalize_or(h, [0.0, 0.0, 1.0]);
    }
    let alt = if x[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    normalize_or(cross(x, cross(alt, x)), [0.0, 1.0, 0.0])
}

impl KnotState {
    /// Derives link axes and bend axes from joint points (a warm start from
    /// the MIP's points, which obey only relaxed kinematics).
    pub fn derive_rotations(&mut self) {
        self.axes.clear();
        self.bends.clear();
        for pts in &self.points {
            let mut x = [[1.0, 0.0, 0.0]; LINKS];
            for k in 0..LINKS {
                let fallback = if k > 0 { x[k - 1] } else { [1.0, 0.0, 0.0] };
                x[k] = normalize_or(sub(pts[k + 1], pts[k]), fallback);
            }
            // Bend axis: normal of the plane of the bend links, when defined.
            let mut plane = [0.0; 3];
            for k in 1..LINKS - 1 {
                let c = cross(x[k], x[k + 1]);
                if norm(c) > norm(plane) {
                    plane = c;
                }
            }
            let mut z = [[0.0; 3]; LINKS];
            let hint = if norm(plane) > 1e-6 {
                plane
            } else {
                [0.0, 0.0, 1.0]
            };
            for k in 0..LINKS {
                z[k] = orthogonal_to(x[k], hint);
            }
            self.axes.push(x);
            self.bends.push(z);
        }
    }
}

/// Handles of the NLP variables of one knot.
#[derive(Debug, Clone, Default)]
pub struct KnotVars {
    /// Knot index.
    pub t: usize,
    /// p_B per box.
    pub box_position: Vec<Var3>,
    /// Box velocity per box (polish only).
    pub box_velocity: Vec<Option<Var3>>,
    /// Box arrival velocity per box (polish only, t ≥ 1).
    pub box_arrival: Vec<Option<Var3>>,
    /// Joint points per unit.
    pub points: Vec<[Var3; FRAMES]>,
    /// x_k per unit (shared across twist joints).
    pub axes: Vec<[Var3; LINKS]>,
    /// z_k per unit (shared across bend joints).
    pub bends: Vec<[Var3; LINKS]>,
    /// Forces of connected anchors, key (b, s, l).
    pub forces: BTreeMap<(usize, usize, usize), Var3>,
    /// Latch moments of arm-held anchors, key (b, s).
    pub latch_moments: BTreeMap<(usize, usize), Var3>,
    /// Separating planes (a, b) per pair.
    pub planes: BTreeMap<(Body, Body), (Var3, Var)>,
    /// Per unit, the joint angles the knot's own vectors carry, as cos θ
    /// and sin θ ([`NlpBuilder::joint_speed`] only; empty otherwise).
    pub joint_trig: Vec<Vec<JointTrig>>,
    /// Per unit, the static moment about each joint
    /// ([`NlpBuilder::joint_torque`] only; empty otherwise).
    pub joint_moments: Vec<Vec<JointMoment>>,
}

/// How much faster than its knot-to-knot average a joint may turn on the
/// curve `limms export --rate` draws between knots: 1.5. The curve is a
/// cubic Hermite with monotone tangents, each between the slopes of the
/// steps beside its knot (or 0), so on a step whose slope and tangents are
/// at most M the speed peaks at 1.5·M, mid-step, when both tangents are 0
/// (at rest at both knots). Polish bounds each step's turn by ω·Δt/1.5,
/// less 10 ppm so that its rows' 1e-7 tolerance cannot carry the curve's
/// peak over ω.
pub const INTERPOLATION_PEAK: f64 = 1.5 * (1.0 + 1e-5);

/// Joint k's angle θ_k at a knot, for its speed limit: with u and u′ the
/// vectors the joint turns (x_{k−1}, x_k about a shared bend axis z; z_{k−1},
/// z_k about a shared twist axis x) and a its axis, w = a × u, cos θ = u·u′
/// and sin θ = w·u′ (auxiliary variables, so every row stays bilinear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointTrig {
    /// Joint k (1…6): between links k−1 and k.
    pub joint: usize,
    /// The joint's kind (its axis is a bend or a twist axis).
    pub axis: JointAxis,
    /// w = a × u.
    pub w: Var3,
    /// cos θ_k.
    pub cos: Var,
    /// sin θ_k.
    pub sin: Var,
}

/// M_k, the static moment about joint k's point p_k of every load on the
/// part of the structure beyond the joint, seen from the unit's supported
/// end ([`crate::formulation::supports`]): the links' weights at their
/// midpoints, the reaction −f, −τ of the box latch at the far end, and
/// every unit chained to that end. An auxiliary 3-vector, so that the
/// torque τ_k = a_k·M_k stays bilinear.
#[derive(Debug, Clone)]
pub struct JointMoment {
    /// Joint k (1…6): between links k−1 and k.
    pub joint: usize,
    /// M_k, N·m.
    pub moment: Var3,
    /// M_k as an expression of the knot's points, contact forces and latch
    /// moments (the right-hand side of its defining rows).
    pub loads: Vec3,
}

/// The vectors joint k (1…6) turns and its axis, (u, u′, a), from link
/// vectors x (axes) and z (bends) of one unit; `None` for a twist next to a
/// latch (joint 1 or 6), whose angle the planner's gauge fixes at 0.
pub fn joint_vectors<T: Copy>(
    axis: JointAxis,
    k: usize,
    x: &[T; LINKS],
    z: &[T; LINKS],
) -> Option<(T, T, T)> {
    match axis {
        JointAxis::Twist if k == 1 || k == LINKS - 1 => None,
        JointAxis::Twist => Some((z[k - 1], z[k], x[k])),
        JointAxis::Bend => Some((x[k - 1], x[k], z[k])),
    }
}

/// (cos θ_k, sin θ_k, w) of joint k from one unit's link vectors, as
/// [`JointTrig`] defines them.
pub fn joint_cos_sin(
    axis: JointAxis,
    k: usize,
    x: &[[f64; 3]; LINKS],
    z: &[[f64; 3]; LINKS],
) -> Option<(f64, f64, [f64; 3])> {
    let (u, u2, a) = joint_vectors(axis, k, x, z)?;
    let w = cross(a, u);
    Some((dot(u, u2), dot(w, u2), w))
}

/// The end links of unit `l` whose roll is its twist joint's angle (joint
/// 1 or 6 a twist) and that stay in the same wall anchor or box face from
/// `before` to `after` (boxes never rotate, so the latch holds the link's
/// axis and the joint turns by the link's roll about it).
pub fn held_end_links(
    robot: &crate::scenario::Robot,
    before: &StepModes,
    after: &StepModes,
    l: usize,
) -> Vec<usize> {
    End::BOTH
        .into_iter()
        .filter(|&e| {
            crate::model::joint_is_twist(robot, e.inner_frame())
                && (before
                    .wall
                    .iter()
                    .any(|&(m, f, w)| (m, f) == (l, e) && after.wall.contains(&(m, f, w)))
                    || before.box_anchor.iter().any(|&(m, f, b, face, _)| {
                        (m, f) == (l, e)
                            && after.box_anchor.iter().any(|&(m2, f2, b2, face2, _)| {
                                (m2, f2, b2, face2) == (l, e, b, face)
                            })
                    }))
        })
        .map(|e| e.link())
        .collect()
}

impl KnotVars {
    /// Reads the knot's values from a solution vector.
    pub fn read(&self, x: &[f64]) -> KnotState {
        let v3 = |v: &Var3| [x[v[0].index()], x[v[1].index()], x[v[2].index()]];
        KnotState {
            box_position: self.box_position.iter().map(v3).collect(),
            box_velocity: self
                .box_velocity
                .iter()
                .map(|v| v.as_ref().map(v3).unwrap_or([0.0; 3]))
                .collect(),
            points: self
                .points
                .iter()
                .map(|p| std::array::from_fn(|j| v3(&p[j])))
                .collect(),
            axes: self
                .axes
                .iter()
                .map(|p| std::array::from_fn(|j| v3(&p[j])))
                .collect(),
            bends: self
                .bends
                .iter()
                .map(|p| std::array::from_fn(|j| v3(&p[j])))
                .collect(),
            forces: self.forces.iter().map(|(k, v)| (*k, v3(v))).collect(),
            latch_moments: self
                .latch_moments
                .iter()
                .map(|(k, v)| (*k, v3(v)))
                .collect(),
            planes: self
                .planes
                .iter()
                .map(|(k, (a, b))| (*k, (v3(a), x[b.index()])))
                .collect(),
        }
    }
}

impl KnotVars {
    /// Every variable of the knot, polish's box velocities and arrivals included.
    pub fn variables(&self) -> Vec<Var> {
        let mut out = Vec::new();
        let boxes = self.box_position.iter().copied();
        let velocities = self
            .box_velocity
            .iter()
            .chain(&self.box_arrival)
            .flatten()
            .copied();
        let links = self.axes.iter().chain(&self.bends).flatten().copied();
        let points = self.points.iter().flatten().copied();
        let contacts = self
            .forces
            .values()
            .chain(self.latch_moments.values())
            .copied();
        for v in boxes
            .chain(velocities)
            .chain(links)
            .chain(points)
            .chain(contacts)
        {
            out.extend(v);
        }
        for (a, b) in self.planes.values() {
            out.extend(a);
            out.push(*b);
        }
        for jt in self.joint_trig.iter().flatten() {
            out.extend(jt.w);
            out.extend([jt.cos, jt.sin]);
        }
        for jm in self.joint_moments.iter().flatten() {
            out.extend(jm.moment);
        }
        out
    }
}

impl KnotVars {
    /// Writes a knot's values into a solution vector (the inverse of [`KnotVars::read`]);
    /// `arrival` gives the box arrival velocities where the knot has them.
    pub fn write(&self, st: &KnotState, arrival: &[[f64; 3]], x: &mut [f64]) {
        fn put(x: &mut [f64], v: &Var3, val: [f64; 3]) {
            for k in 0..3 {
                x[v[k].index()] = val[k];
            }
        }
        for (b, v) in self.box_position.iter().enumerate() {
            put(x, v, st.box_position[b]);
        }
        for (b, v) in self.box_velocity.iter().enumerate() {
            if let Some(v) = v {
                put(x, v, st.box_velocity[b]);
            }
        }
        for (b, v) in self.box_arrival.iter().enumerate() {
            if let Some(v) = v {
                put(x, v, arrival[b]);
            }
        }
        for (l, pts) in self.points.iter().enumerate() {
            for (j, v) in pts.iter().enumerate() {
                put(x, v, st.points[l][j]);
            }
            for (k, v) in self.axes[l].iter().enumerate() {
                put(x, v, st.axes[l][k]);
            }
            for (k, v) in self.bends[l].iter().enumerate() {
                put(x, v, st.bends[l][k]);
            }
        }
        for (key, v) in &self.forces {
            put(x, v, st.forces.get(key).copied().unwrap_or([0.0; 3]));
        }
        for (key, v) in &self.latch_moments {
            put(x, v, st.latch_moments.get(key).copied().unwrap_or([0.0; 3]));
        }
        for (key, (a, b)) in &self.planes {
            if let Some((av, bv)) = st.planes.get(key) {
                put(x, a, *av);
                x[b.index()] = *bv;
            }
        }
        for (l, trig) in self.joint_trig.iter().enumerate() {
            for jt in trig {
                if let Some((c, sn, w)) =
                    joint_cos_sin(jt.axis, jt.joint, &st.axes[l], &st.bends[l])
                {
                    put(x, &jt.w, w);
                    x[jt.cos.index()] = c;
                    x[jt.sin.index()] = sn;
                }
            }
        }
        for jm in self.joint_moments.iter().flatten() {
            let value = std::array::from_fn(|c| jm.loads[c].eval(x));
            put(x, &jm.moment, value);
        }
    }
}

/// Builds NLPs knot by knot into one model.
pub struct NlpBuilder<'a> {
    s: &'a Scenario,
    world: &'a World,
    /// The model being built.
    pub model: NlpModel,
    /// Variables of every knot added, in order.
    pub knots: Vec<KnotVars>,
    /// Proximal weight on every variable towards its warm start.
    pub proximal: f64,
    /// Set when knots are coupled by dynamics (polish): a box resting at two
    /// consecutive knots then gets its floor equation only once.
    pub coupled: bool,
    /// Adds the outer pyramid |f_x|, |f_y| ≤ μ f_z of every standing leg's
    /// friction cone (polish). Redundant, but linear: a tiny force off its
    /// cone (f_z ≈ 0) then shows by its size in N, the checker's measure,
    /// not by its square, which the solver's tolerance let through
    /// (truck-jump: 2e-5 N across, 1e-10 N down).
    pub friction_pyramid: bool,
    /// Set to limit every joint's speed (polish): each knot gets the
    /// auxiliary [`JointTrig`] variables, and [`NlpBuilder::joint_speed_from`]
    /// and the couplings bound the turn of every joint between knots.
    pub joint_speed: bool,
    /// Set to hold every joint's static torque to `robot.joint_torque`
    /// (ADMM's knot NLPs and polish): each knot gets the auxiliary
    /// [`JointMoment`] variables and |a_k·M_k| ≤ τ_max.
    pub joint_torque: bool,
    /// The planes between two boxes' paths, one per pair and step
    /// ([`NlpBuilder::add_couplings`]).
    pub box_pair_planes: Vec<BoxPairPlane>,
    prev_box_modes: Option<Vec<BoxMode>>,
}

/// The axis-aligned plane x_k = c that keeps two boxes' paths apart over one
/// step: c ≥ e for every `floors` expression (the control points of the box
/// on the lower side, plus its half-size) and c ≤ e for every `ceilings` one
/// (the other box's, minus its half-size).
#[derive(Debug, Clone)]
pub struct BoxPairPlane {
    /// The plane's offset c, a free variable of the model.
    pub c: Var,
    /// Lower bounds of c.
    pub floors: Vec<Expr>,
    /// Upper bounds of c.
    pub ceilings: Vec<Expr>,
}

impl BoxPairPlane {
    /// The c that breaks the plane's rows least at `x` (the boxes' values):
    /// midway between its highest floor and lowest ceiling, so no row is
    /// broken when the boxes are apart and both sides equally when not.
    pub fn best(&self, x: &[f64]) -> f64 {
        let lo = self
            .floors
            .iter()
            .map(|e| e.eval(x))
            .fold(f64::NEG_INFINITY, f64::max);
        let hi = self
            .ceilings
            .iter()
            .map(|e| e.eval(x))
            .fold(f64::INFINITY, f64::min);
        0.5 * (lo + hi)
    }
}

fn fam(f: Family) -> usize {
    f.index()
}

impl<'a> NlpBuilder<'a> {
    /// An empty builder.
    pub fn new(s: &'a Scenario, world: &'a World) -> Self {
        NlpBuilder {
            s,
            world,
            model: NlpModel::default(),
            knots: Vec::new(),
            proximal: 1e-6,
            coupled: false,
            friction_pyramid: false,
            joint_speed: false,
            joint_torque: false,
            box_pair_planes: Vec::new(),
            prev_box_modes: None,
        }
    }

    fn var3(&mut self, lo: f64, hi: f64, init: [f64; 3]) -> Var3 {
        [
            self.model.var(lo, hi, init[0]),
            self.model.var(lo, hi, init[1]),
            self.model.var(lo, hi, init[2]),
        ]
    }

    fn point_var3(&mut self, init: [f64; 3]) -> Var3 {
        let (lo, hi) = self.world.bounds;
        [
            self.model.var(lo[0], hi[0], init[0]),
            self.model.var(lo[1], hi[1], init[1]),
            self.model.var(lo[2], hi[2], init[2]),
        ]
    }

    fn fix3(&mut self, v: Var3, value: [f64; 3]) {
        for k in 0..3 {
            self.model.fix(v[k], value[k]);
        }
    }

    fn eq3(&mut self, a: Vec3, b: Vec3, family: Family) {
        for (x, y) in a.into_iter().zip(b) {
            self.model.eq(x - y, fam(family));
        }
    }

    /// Adds the variables and per-knot constraints of knot `t` with modes
    /// `modes`, warm-started from `guess` (which must have rotations).
    pub fn add_knot(&mut self, t: usize, modes: &StepModes, guess: &KnotState) -> usize {
        let s = self.s;
        let robot = &s.robot;
        let (l_n, b_n) = (s.units.count, s.boxes.len());
        let fmax = s.limits.force_max;
        let tmax = s.limits.latch_moment_max;
        let mut kv = KnotVars {
            t,
            ..KnotVars::default()
        };
        for b in 0..b_n {
            let p = self.point_var3(guess.box_position[b]);
            kv.box_position.push(p);
            kv.box_velocity.push(None);
            kv.box_arrival.push(None);
        }
        // Units: points and owned rotation vectors.
        let mut owned: Vec<(usize, Var3)> = Vec::new(); // (unit, vector needing ‖·‖ = 1)
        let mut orth: Vec<(Var3, Var3)> = Vec::new();
        for l in 0..l_n {
            let pts: [Var3; FRAMES] = std::array::from_fn(|_| [Var(0); 3]);
            let mut pts = pts;
            for (j, p) in pts.iter_mut().enumerate() {
                *p = self.point_var3(guess.points[l][j]);
            }
            let mut x = [[Var(0); 3]; LINKS];
            let mut z = [[Var(0); 3]; LINKS];
            for k in 0..LINKS {
                if k == 0 {
                    x[0] = self.var3(-1.0, 1.0, guess.axes[l][0]);
                    z[0] = self.var3(-1.0, 1.0, guess.bends[l][0]);
                    owned.push((l, x[0]));
                    owned.push((l, z[0]));
                } else if robot.joint_axes[k - 1] == JointAxis::Twist && (k == 1 || k == LINKS - 1)
                {
                    // A twist next to a latch is indistinguishable from the
                    // latch's free rotation about its axis: the end link shares
                    // the whole frame of its neighbour (gauge fixed; joint 1 /
                    // 6 angles are recovered afterwards).
                    x[k] = x[k - 1];
                    z[k] = z[k - 1];
                } else if robot.joint_axes[k - 1] == JointAxis::Twist {
                    x[k] = x[k - 1];
                    z[k] = self.var3(-1.0, 1.0, guess.bends[l][k]);
                    owned.push((l, z[k]));
                } else {
                    z[k] = z[k - 1];
                    x[k] = self.var3(-1.0, 1.0, guess.axes[l][k]);
                    owned.push((l, x[k]));
                }
                if !orth.contains(&(x[k], z[k])) {
                    orth.push((x[k], z[k]));
                }
            }
            for k in 0..LINKS {
                // p[k+1] = p[k] + ℓ_k x_k
                let len = robot.link_lengths[k];
                for c in 0..3 {
                    self.model.eq(
                        pts[k + 1][c] - pts[k][c] - len * x[k][c],
                        fam(Family::Kinematics),
                    );
                }
            }
            kv.joint_trig.push(if self.joint_speed {
                self.joint_trig(l, &x, &z, guess)
            } else {
                Vec::new()
            });
            kv.points.push(pts);
            kv.axes.push(x);
            kv.bends.push(z);
        }
        // Latching.
        let mut tied: Vec<Var3> = Vec::new();
        let end_sign = |e: End| if e == End::Base { -1.0 } else { 1.0 };
        for &(l, e, w) in &modes.wall {
            let a = &s.anchors[w];
            self.fix3(kv.points[l][e.frame()], a.position);
            // outward(e) = sign(e)·x_end = −n  ⇒  x_end = −sign(e)·n.
            let sg = end_sign(e);
            let xe = kv.axes[l][e.link()];
            self.fix3(
                xe,
                [-sg * a.normal[0], -sg * a.normal[1], -sg * a.normal[2]],
            );
        }
        for &(l, e, b, face, kind) in &modes.box_anchor {
            let o = face_offset(s.boxes[b].size, face);
            let n = FACE_NORMALS[face];
            let pe = vec3(kv.points[l][e.frame()]);
            let pb = vec3(kv.box_position[b]);
            let target = [
                pb[0].clone() + o[0],
                pb[1].clone() + o[1],
                pb[2].clone() + o[2],
            ];
            self.eq3(pe, target, Family::Latching);
            let sg = end_sign(e);
            let xe = kv.axes[l][e.link()];
            self.fix3(xe, [-sg * n[0], -sg * n[1], -sg * n[2]]);
            if !modes.is_loaded(l, e, b, face, kind) {
                // Mounted, a latch still closed on a box that has just
                // become stable or free, or one that opens before the next
                // knot: pinned to the face centre, the end link pointing
                // into the face, and no force.
                continue;
            }
            let f = self.var3(
                -fmax,
                fmax,
                *guess.forces.get(&(b, face, l)).unwrap_or(&[0.0; 3]),
            );
            kv.forces.insert((b, face, l), f);
            if kind == ContactKind::Arm {
                let tau = self.var3(
                    -tmax,
                    tmax,
                    *guess.latch_moments.get(&(b, face)).unwrap_or(&[0.0; 3]),
                );
                kv.latch_moments.insert((b, face), tau);
            }
        }
        for c in &modes.chains {
            let (pa, pb) = (
                kv.points[c.leader][c.leader_end.frame()],
                kv.points[c.follower][c.follower_end.frame()],
            );
            self.eq3(vec3(pb), vec3(pa), Family::Latching);
            // s_L·x_L = −s_F·x_F  ⇒  x_F = −s_L·s_F·x_L; the follower's vector is tied.
            let xl = kv.axes[c.leader][c.leader_end.link()];
            let xf = kv.axes[c.follower][c.follower_end.link()];
            let k = -end_sign(c.leader_end) * end_sign(c.follower_end);
            for i in 0..3 {
                self.model.eq(xf[i] - k * xl[i], fam(Family::Latching));
            }
            tied.push(xf);
        }
        for (_, v) in &owned {
            if tied.contains(v) {
                continue;
            }
            let e = dot3(&vec3(*v), &vec3(*v)) - 1.0;
            self.model.eq(e, fam(Family::Kinematics));
        }
        for (xv, zv) in &orth {
            self.model
                .eq(dot3(&vec3(*xv), &vec3(*zv)), fam(Family::Kinematics));
        }
        self.regions_and_contacts(t, modes, &kv);
        self.collision(modes, &mut kv, guess);
        self.forces_and_moments(modes, &kv);
        if self.joint_torque {
            self.joint_torques(modes, &mut kv);
        }
        self.prev_box_modes = Some(modes.box_modes.clone());
        self.knots.push(kv);
        self.knots.len() - 1
    }

    /// Adds a·p ≤ b for each facet, skipping duplicates of facets already
    /// added for this point and, with `on_floor`, the floor facet (implied by
    /// the floor equality; both active at once would make the constraint
    /// gradients dependent).
    fn facet_rows(
        &mut self,
        p: &Vec3,
        facets: &[crate::model::Facet],
        on_floor: bool,
        seen: &mut Vec<crate::model::Facet>,
        family: Family,
    ) {
        for f in facets {
            if on_floor && f.normal[2] < -1.0 + 1e-9 {
                continue;
            }
            let dup = seen.iter().any(|g| {
                dot(g.normal, f.normal) > 1.0 - 1e-12 && (g.offset - f.offset).abs() < 1e-12
            });
            if dup {
                continue;
            }
            seen.push(*f);
            self.model
                .le(dot3(&const3(f.normal), p) - f.offset, fam(family));
        }
    }

    fn regions_and_contacts(&mut self, t: usize, modes: &StepModes, kv: &KnotVars) {
        let s = self.s;
        for (b, spec) in s.boxes.iter().enumerate() {
            let half = [spec.size[0] / 2.0, spec.size[1] / 2.0, spec.size[2] / 2.0];
            let p = vec3(kv.box_position[b]);
            if t == 0 {
                self.fix3(kv.box_position[b], spec.start);
            }
            let r = modes.box_regions[b];
            let stable = modes.box_modes[b] == BoxMode::Stable && self.world.floors[r].is_some();
            let mut seen = Vec::new();
            let facets = self.world.regions[r].shrunk_facets(half);
            self.facet_rows(&p, &facets, stable, &mut seen, Family::Regions);
            let rested_before = self.coupled
                && self
                    .prev_box_modes
                    .as_ref()
                    .is_some_and(|m| m[b] == BoxMode::Stable);
            if stable && !rested_before {
                let z = self.world.floors[r].expect("checked");
                self.model
                    .eq(p[2].clone() - (z + half[2]), fam(Family::Regions));
            }
            if t + 1 == s.horizon && spec.goal.required {
                let facets = self.world.goals[b].shrunk_facets(half);
                self.facet_rows(&p, &facets, stable, &mut seen, Family::Goal);
            }
        }
        for l in 0..s.units.count {
            let on_floor = modes.on_floor(l);
            for j in 0..FRAMES {
                let p = vec3(kv.points[l][j]);
                let r = modes.point_regions[l][j];
                let floor = self.world.floors[r];
                let contact = End::BOTH
                    .iter()
                    .any(|e| e.frame() == j && on_floor[e.index()])
                    && floor.is_some();
                let mut seen = Vec::new();
                let facets = self.world.regions[r].facets.clone();
                self.facet_rows(&p, &facets, contact, &mut seen, Family::Regions);
                if t == 0 {
                    let facets = self.world.start_region.facets.clone();
                    self.facet_rows(&p, &facets, contact, &mut seen, Family::Regions);
                }
                if contact {
                    self.model
                        .eq(p[2].clone() - floor.expect("checked"), fam(Family::Regions));
                }
            }
        }
    }

    /// Separating planes aᵀx = b with aᵀa ≥ 0.5 between every pair of units
    /// and between every unit and every box.
    fn collision(&mut self, modes: &StepModes, kv: &mut KnotVars, guess: &KnotState) {
        let s = self.s;
        let (l_n, b_n) = (s.units.count, s.boxes.len());
        let mut pairs = Vec::new();
        for l1 in 0..l_n {
            for l2 in l1 + 1..l_n {
                pairs.push((Body::Unit(l1), Body::Unit(l2)));
            }
            for b in 0..b_n {
                pairs.push((Body::Box(b), Body::Unit(l1)));
            }
        }
        for (first, second) in pairs {
            if let (Body::Box(b), Body::Unit(l)) = (first, second) {
                if let Some(&(_, e, _, face, _)) =
                    modes.box_anchor.iter().find(|c| c.0 == l && c.2 == b)
                {
                    // Latched to face s: the face plane separates them; the
                    // unit stays on its outer side (linear), the latched end
                    // lies on it by the latching equations.
                    let n = FACE_NORMALS[face];
                    let o = face_offset(s.boxes[b].size, face);
                    let pb = vec3(kv.box_position[b]);
                    let plane = dot3(&const3(n), &pb) + dot(n, o);
                    for j in 0..FRAMES {
                        if j == e.frame() {
                            continue;
                        }
                        let pj = vec3(kv.points[l][j]);
                        self.model.ge(
                            dot3(&const3(n), &pj) - plane.clone(),
                            fam(Family::Collision),
                        );
                    }
                    continue;
                }
            }
            let pts_of = |body: Body, state: &KnotState| -> Vec<[f64; 3]> {
                match body {
                    Body::Unit(l) => state.points[l].to_vec(),
                    Body::Box(b) => corner_offsets(s.boxes[b].size)
                        .iter()
                        .map(|c| {
                            let p = state.box_position[b];
                            [p[0] + c[0], p[1] + c[1], p[2] + c[2]]
                        })
                        .collect(),
                }
            };
            let (a0, b0) = guess
                .planes
                .get(&(first, second))
                .copied()
                .unwrap_or_else(|| {
                    let c = |v: Vec<[f64; 3]>| {
                        let n = v.len() as f64;
                        v.iter().fold([0.0; 3], |acc, p| {
                            [acc[0] + p[0] / n, acc[1] + p[1] / n, acc[2] + p[2] / n]
                        })
                    };
                    let (c1, c2) = (c(pts_of(first, guess)), c(pts_of(second, guess)));
                    let a = normalize_or(sub(c2, c1), [1.0, 0.0, 0.0]);
                    let mid = [
                        (c1[0] + c2[0]) / 2.0,
                        (c1[1] + c2[1]) / 2.0,
                        (c1[2] + c2[2]) / 2.0,
                    ];
                    (a, dot(a, mid))
                });
            let a = self.var3(-10.0, 10.0, a0);
            let span = self.world.extent() * 20.0 + 10.0;
            let bv = self.model.var(-span, span, b0);
            let av = vec3(a);
            let body_points = |body: Body, kv: &KnotVars| -> Vec<Vec3> {
                match body {
                    Body::Unit(l) => kv.points[l].iter().map(|p| vec3(*p)).collect(),
                    Body::Box(b) => corner_offsets(s.boxes[b].size)
                        .iter()
                        .map(|c| {
                            let p = vec3(kv.box_position[b]);
                            [
                                p[0].clone() + c[0],
                                p[1].clone() + c[1],
                                p[2].clone() + c[2],
                            ]
                        })
                        .collect(),
                }
            };
            for p in body_points(first, kv) {
                self.model.le(dot3(&av, &p) - bv, fam(Family::Collision));
            }
            for p in body_points(second, kv) {
                self.model.ge(dot3(&av, &p) - bv, fam(Family::Collision));
            }
            self.model.ge(dot3(&av, &av) - 0.5, fam(Family::Collision));
            kv.planes.insert((first, second), (a, bv));
        }
    }

    /// ‖f‖ ≤ f_max, ‖τ‖ ≤ τ_max, friction cones of standing legs (swinging
    /// legs carry no force), and the moment balance of every held box:
    /// Σ_arms (o_s × f + τ) + Σ_legs (p_foot − p_B) × f = 0.
    fn forces_and_moments(&mut self, modes: &StepModes, kv: &KnotVars) {
        let s = self.s;
        let fmax = s.limits.force_max;
        let tmax = s.limits.latch_moment_max;
        let mu = s.limits.friction;
        for b in 0..s.boxes.len() {
            let mut moment: Vec3 = [Expr::zero(), Expr::zero(), Expr::zero()];
            let mut any = false;
            for face in 0..BOX_FACES {
                let Some((l, e, kind)) = modes.loaded_holder(b, face) else {
                    continue;
                };
                let f = kv.forces[&(b, face, l)];
                let fv = vec3(f);
                any = true;
                self.model
                    .le(dot3(&fv, &fv) - fmax * fmax, fam(Family::Forces));
                match kind {
                    ContactKind::Arm => {
                        let tau = kv.latch_moments[&(b, face)];
                        let tv = vec3(tau);
                        self.model
                            .le(dot3(&tv, &tv) - tmax * tmax, fam(Family::Forces));
                        let o = const3(face_offset(s.boxes[b].size, face));
                        let m = cross3(&o, &fv);
                        for k in 0..3 {
                            moment[k] += m[k].clone() + tau[k];
                        }
                    }
                    ContactKind::Mount => {}
                    ContactKind::Leg => {
                        let (fu, fe) = modes.foot(l, e);
                        let standing = modes.ground_contact[fu][fe.index()];
                        if !standing {
                            self.fix3(f, [0.0; 3]);
                            continue;
                        }
                        // f_z ≥ 0 and f_x² + f_y² ≤ μ² f_z².
                        self.model.ge(Expr::from(f[2]), fam(Family::Forces));
                        let cone = Expr::product(f[0], f[0], 1.0) + Expr::product(f[1], f[1], 1.0)
                            - Expr::product(f[2], f[2], mu * mu);
                        self.model.le(cone, fam(Family::Forces));
                        if self.friction_pyramid {
                            for k in 0..2 {
                                let side = Expr::from(f[k]);
                                let down = Expr::from(f[2]) * mu;
                                self.model
                                    .le(side.clone() - down.clone(), fam(Family::Forces));
                                self.model.le(-side - down, fam(Family::Forces));
                            }
                        }
                        let pf = vec3(kv.points[fu][fe.frame()]);
                        let pb = vec3(kv.box_position[b]);
                        let r = [
                            pf[0].clone() - pb[0].clone(),
                            pf[1].clone() - pb[1].clone(),
                            pf[2].clone() - pb[2].clone(),
                        ];
                        let m = cross3(&r, &fv);
                        for k in 0..3 {
                            moment[k] += m[k].clone();
                        }
                    }
                }
            }
            if any {
                for m in moment {
                    self.model.eq(m, fam(Family::Moments));
                }
            }
        }
    }

    /// |τ_k| = |a_k·M_k| ≤ `robot.joint_torque` for the six joints of every
    /// unit, a_k the joint's world axis (x_k of a twist, z_k of a bend) and
    /// M_k its [`JointMoment`], the statics `limms check` reports.
    fn joint_torques(&mut self, modes: &StepModes, kv: &mut KnotVars) {
        let robot = &self.s.robot;
        let supports = modes.supports();
        for l in 0..self.s.units.count {
            let mut unit = Vec::new();
            for k in 1..LINKS {
                let pk = vec3(kv.points[l][k]);
                let mut loads: Vec3 = [Expr::zero(), Expr::zero(), Expr::zero()];
                self.moment_beyond(modes, &supports, kv, (l, k), &pk, 0, &mut loads);
                let initial = std::array::from_fn(|c| loads[c].eval(&self.model.initial));
                let moment = self.var3(f64::NEG_INFINITY, f64::INFINITY, initial);
                for (m, e) in moment.iter().zip(&loads) {
                    self.model
                        .eq(Expr::from(*m) - e.clone(), fam(Family::JointTorque));
                }
                let axis = match robot.joint_axes[k - 1] {
                    JointAxis::Twist => kv.axes[l][k],
                    JointAxis::Bend => kv.bends[l][k],
                };
                let tau = dot3(&vec3(axis), &vec3(moment));
                let limit = robot.joint_torque;
                self.model
                    .range(tau, -limit, limit, fam(Family::JointTorque));
                unit.push(JointMoment {
                    joint: k,
                    moment,
                    loads,
                });
            }
            kv.joint_moments.push(unit);
        }
    }

    /// Adds to `m` the moment about `pk` of the loads on unit `l` beyond
    /// its joint `k` (`k = 0`: the whole unit) and on every unit chained to
    /// its far end.
    #[allow(clippy::too_many_arguments)]
    fn moment_beyond(
        &self,
        modes: &StepModes,
        supports: &[Support],
        kv: &KnotVars,
        (l, k): (usize, usize),
        pk: &Vec3,
        depth: usize,
        m: &mut Vec3,
    ) {
        let (robot, gravity) = (&self.s.robot, self.s.limits.gravity);
        let Some(support) = supports.get(l).filter(|_| depth <= supports.len()) else {
            return;
        };
        let point = |j: usize| vec3(kv.points[l][j]);
        let links = match (k, support.end) {
            (0, _) => 0..LINKS,
            (_, End::Base) => k..LINKS,
            (_, End::Tip) => 0..k,
        };
        for j in links {
            // (c − p_k) × (0, 0, −w) = (−w·r_y, w·r_x, 0).
            let w = robot.link_mass(j) * gravity;
            let (a, b) = (point(j), point(j + 1));
            let r: Vec3 =
                std::array::from_fn(|c| 0.5 * (a[c].clone() + b[c].clone()) - pk[c].clone());
            m[0] -= w * r[1].clone();
            m[1] += w * r[0].clone();
        }
        let far = support.end.other();
        match modes.target(l, far) {
            Some(Target::BoxAnchor {
                box_index, face, ..
            }) => {
                if let Some(f) = kv.forces.get(&(box_index, face, l)) {
                    let pf = point(far.frame());
                    let r: Vec3 = std::array::from_fn(|c| pf[c].clone() - pk[c].clone());
                    let rf = cross3(&r, &vec3(*f));
                    for (mc, e) in m.iter_mut().zip(rf) {
                        *mc -= e;
                    }
                    if let Some(tau) = kv.latch_moments.get(&(box_index, face)) {
                        for (mc, t) in m.iter_mut().zip(tau) {
                            *mc -= Expr::from(*t);
                        }
                    }
                }
            }
            Some(Target::Unit { unit: child, .. })
                if supports.get(child).map(|c| c.kind) == Some(SupportKind::Unit(l)) =>
            {
                self.moment_beyond(modes, supports, kv, (child, 0), pk, depth + 1, m);
            }
            _ => {}
        }
    }

    /// Polish couplings across knots (requires every knot 0..T−1 added in order):
    /// box dynamics with explicit integration, point and ground speed limits.
    pub fn add_couplings(
        &mut self,
        modes: &[StepModes],
        guess_velocity: &[Vec<[f64; 3]>],
        guess_arrival: &[Vec<[f64; 3]>],
    ) {
        let s = self.s;
        let dt = s.step_durations();
        let g = s.limits.gravity;
        let t_n = self.knots.len();
        let vmax = s.limits.point_speed + g * dt.iter().sum::<f64>() + 1.0;
        for t in 0..t_n {
            for b in 0..s.boxes.len() {
                let v = self.var3(-vmax, vmax, guess_velocity[t][b]);
                if t == 0 || modes[t].box_modes[b] == BoxMode::Stable {
                    self.fix3(v, [0.0; 3]);
                }
                self.knots[t].box_velocity[b] = Some(v);
                if t > 0 {
                    let a = self.var3(-vmax, vmax, guess_arrival[t][b]);
                    self.knots[t].box_arrival[b] = Some(a);
                    if modes[t].box_modes[b] != BoxMode::Stable {
                        self.eq3(vec3(v), vec3(a), Family::Dynamics);
                    } else if modes[t - 1].box_modes[b] != BoxMode::Stable {
                        // A landing: v⁻_z ≤ 0 and v⁻ inside the friction
                        // cone of margin·μ (no restitution, no slip). A box
                        // that stays stable arrives at rest by the dynamics
                        // rows, so it needs no (degenerate) cone.
                        let c = LANDING_MARGIN * s.limits.friction;
                        self.model.le(Expr::from(a[2]), fam(Family::Dynamics));
                        self.model.le(
                            Expr::product(a[0], a[0], 1.0) + Expr::product(a[1], a[1], 1.0)
                                - Expr::product(a[2], a[2], c * c),
                            fam(Family::Dynamics),
                        );
                    }
                    // ‖v⁻[t]‖ ≤ v_box (`limits.box_speed`, as the checker
                    // applies it; v[t] is v⁻[t] or zero).
                    if let Some(vb) = s.limits.box_speed {
                        let a = vec3(a);
                        self.model.le(dot3(&a, &a) - vb * vb, fam(Family::Speed));
                    }
                }
            }
        }
        for t in 0..t_n.saturating_sub(1) {
            for (b, spec) in s.boxes.iter().enumerate() {
                let (k0, k1) = (&self.knots[t], &self.knots[t + 1]);
                let v0 = k0.box_velocity[b].expect("set");
                let a1 = k1.box_arrival[b].expect("set");
                let (p0, p1) = (k0.box_position[b], k1.box_position[b]);
                let forces: Vec<Var3> = k0
                    .forces
                    .iter()
                    .filter(|((bb, _, _), _)| *bb == b)
                    .map(|(_, v)| *v)
                    .collect();
                let stable = modes[t].box_modes[b] == BoxMode::Stable;
                for k in 0..3 {
                    let mut e = Expr::from(a1[k]) - v0[k];
                    for f in &forces {
                        e -= (dt[t] / spec.mass) * f[k];
                    }
                    if k == 2 && !stable {
                        e += Expr::constant(g * dt[t]);
                    }
                    self.model.eq(e, fam(Family::Dynamics));
                    self.model.eq(
                        p1[k] - p0[k] - (0.5 * dt[t]) * (v0[k] + a1[k]),
                        fam(Family::Dynamics),
                    );
                }
            }
            self.box_path(t, dt[t], modes);
            self.box_pairs_apart(t, dt[t], &modes[t]);
            self.joint_speed_between(t, dt[t], &modes[t], &modes[t + 1]);
            for l in 0..s.units.count {
                let vp = s.limits.point_speed * dt[t];
                for j in 0..FRAMES {
                    let (a, b) = (self.knots[t].points[l][j], self.knots[t + 1].points[l][j]);
                    let d: Vec3 = std::array::from_fn(|k| b[k] - a[k]);
                    self.model.le(dot3(&d, &d) - vp * vp, fam(Family::Speed));
                }
                if modes[t].unit_modes[l] == UnitMode::Free
                    && modes[t + 1].unit_modes[l] == UnitMode::Free
                {
                    let vg = s.limits.ground_speed * dt[t];
                    let (a, b) = (self.knots[t].points[l][0], self.knots[t + 1].points[l][0]);
                    let d: Vec3 = std::array::from_fn(|k| b[k] - a[k]);
                    self.model.le(dot3(&d, &d) - vg * vg, fam(Family::Speed));
                }
            }
        }
        if let Some(last) = modes.last() {
            self.rest_at_end(last);
        }
    }

    /// Joint speed limits over step t → t+1 with both knots free (the
    /// coupled form of [`NlpBuilder::joint_speed_from`]): per joint,
    /// cos θ[t]·cos θ[t+1] + sin θ[t]·sin θ[t+1] ≥ cos(ω·Δt/1.5), and
    /// z[t]·z[t+1] ≥ cos(ω·Δt/1.5) for an end link held in the same latch.
    /// Nothing unless [`NlpBuilder::joint_speed`] is set.
    fn joint_speed_between(
        &mut self,
        t: usize,
        dt: f64,
        modes_t: &StepModes,
        modes_next: &StepModes,
    ) {
        let Some(least) = self.least_cos(dt).filter(|_| self.joint_speed) else {
            return;
        };
        let (a, b) = (self.knots[t].clone(), self.knots[t + 1].clone());
        for l in 0..a.joint_trig.len() {
            for (ja, jb) in a.joint_trig[l].iter().zip(&b.joint_trig[l]) {
                self.model.ge(
                    Expr::product(ja.cos, jb.cos, 1.0) + Expr::product(ja.sin, jb.sin, 1.0) - least,
                    fam(Family::Speed),
                );
            }
            for link in held_end_links(&self.s.robot, modes_t, modes_next, l) {
                self.model.ge(
                    dot3(&vec3(a.bends[l][link]), &vec3(b.bends[l][link])) - least,
                    fam(Family::Speed),
                );
            }
        }
    }

    /// The path of every box over step t → t+1 in its path region: the
    /// Bézier control points p[t], p[t] + v[t]·Δt/2 and p[t+1], with the
    /// box's extent, inside `modes_t.box_path_regions` (their hull holds the
    /// path). Rows that the knots' own region rows already give are left
    /// out (a repeated active row would make the gradients dependent), and
    /// so is the middle point of a box at rest at t (it is p[t]).
    fn box_path(&mut self, t: usize, dt: f64, modes: &[StepModes]) {
        let s = self.s;
        let (modes_t, modes_next) = (&modes[t], &modes[t + 1]);
        for (b, spec) in s.boxes.iter().enumerate() {
            let Some(r) = modes_t.box_path_regions.get(b).copied().flatten() else {
                continue;
            };
            let half = [spec.size[0] / 2.0, spec.size[1] / 2.0, spec.size[2] / 2.0];
            let moving = modes[t.saturating_sub(1)..=t + 1]
                .iter()
                .all(|m| m.box_modes[b] != BoxMode::Stable);
            let facets = self.world.path_facets(r, half, moving);
            let (k0, k1) = (&self.knots[t], &self.knots[t + 1]);
            let (p0, p1) = (vec3(k0.box_position[b]), vec3(k1.box_position[b]));
            let v0 = k0.box_velocity[b].expect("set by add_couplings");
            let ends = [
                (p0.clone(), modes_t.box_regions[b], modes_t.box_modes[b]),
                (p1, modes_next.box_regions[b], modes_next.box_modes[b]),
            ];
            for (p, own, mode) in ends {
                let stable = mode == BoxMode::Stable && self.world.floors[own].is_some();
                let mut seen = self.world.regions[own].shrunk_facets(half);
                self.facet_rows(&p, &facets, stable, &mut seen, Family::Regions);
            }
            if modes_t.box_modes[b] != BoxMode::Stable {
                let mid: Vec3 = std::array::from_fn(|k| p0[k].clone() + (dt / 2.0) * v0[k]);
                self.facet_rows(&mid, &facets, false, &mut Vec::new(), Family::Regions);
            }
        }
    }

    /// Two boxes' paths over step t → t+1 on the two sides of the MIP's
    /// axis-aligned plane x_k = c (`modes_t.box_pair_sides`, c free):
    /// σ·(P_k − c) ≥ h1_k for the Bézier control points P of box b1's path
    /// and σ·(c − Q_k) ≥ h2_k for those of b2 (the middle point only for a
    /// box that moves at t). c starts at its [`BoxPairPlane::best`] value
    /// for the model's start.
    fn box_pairs_apart(&mut self, t: usize, dt: f64, modes_t: &StepModes) {
        let s = self.s;
        let (lo, hi) = self.world.bounds;
        for &(b1, b2, k, sign) in &modes_t.box_pair_sides {
            let (mut floors, mut ceilings) = (Vec::new(), Vec::new());
            for (b, away) in [(b1, sign), (b2, -sign)] {
                let half = s.boxes[b].size[k] / 2.0;
                let (k0, k1) = (&self.knots[t], &self.knots[t + 1]);
                let p0 = k0.box_position[b][k];
                let mut points = vec![Expr::from(p0), Expr::from(k1.box_position[b][k])];
                if modes_t.box_modes[b] != BoxMode::Stable {
                    let v0 = k0.box_velocity[b].expect("set by add_couplings")[k];
                    points.push(Expr::from(p0) + (dt / 2.0) * v0);
                }
                // away·(P − c) ≥ half: c ≤ P − half on the upper side
                // (away = +1), c ≥ P + half on the lower one.
                for p in points {
                    if away > 0.0 {
                        ceilings.push(p - half);
                    } else {
                        floors.push(p + half);
                    }
                }
            }
            let mut plane = BoxPairPlane {
                c: Var(0),
                floors,
                ceilings,
            };
            let start = plane.best(&self.model.initial);
            plane.c = self.model.var(lo[k], hi[k], start);
            let c = Expr::from(plane.c);
            for e in &plane.floors {
                self.model.le(e.clone() - c.clone(), fam(Family::Collision));
            }
            for e in &plane.ceilings {
                self.model.le(c.clone() - e.clone(), fam(Family::Collision));
            }
            self.box_pair_planes.push(plane);
        }
    }

    /// Knot `k`'s boxes on the sides of the MIP's separating planes of the
    /// steps that end and start at it (`sides` as in
    /// [`StepModes::box_pair_sides`]): σ·(p_b1 − p_b2)_axis ≥ (h_b1 + h_b2)_axis
    /// with h the boxes' half sizes. The one-knot form of the path rows
    /// polish adds, for a knot NLP that sees no neighbour; a side chosen by
    /// both steps gives one row.
    pub fn boxes_apart_at<'s>(
        &mut self,
        k: usize,
        sides: impl IntoIterator<Item = &'s (usize, usize, usize, f64)>,
    ) {
        let mut seen = std::collections::BTreeSet::new();
        for &(b1, b2, axis, sign) in sides {
            if !seen.insert((b1, b2, axis, sign.to_bits())) {
                continue;
            }
            let p = &self.knots[k].box_position;
            let (a, b) = (p[b1][axis], p[b2][axis]);
            let reach = (self.s.boxes[b1].size[axis] + self.s.boxes[b2].size[axis]) / 2.0;
            self.model.le(
                reach - sign * (Expr::from(a) - Expr::from(b)),
                fam(Family::Collision),
            );
        }
    }

    /// Sets every box-pair plane of `x` to its [`BoxPairPlane::best`] value
    /// for the box states in `x`. A plane's c belongs to no knot, so writing
    /// knot states (e.g. polished ones, to measure their violations) leaves
    /// it where the model started, between the boxes as they were.
    pub fn place_box_pair_planes(&self, x: &mut [f64]) {
        for plane in &self.box_pair_planes {
            let i = plane.c.index();
            x[i] = plane
                .best(x)
                .clamp(self.model.lower[i], self.model.upper[i]);
        }
    }

    /// The plan ends at rest: at the last knot every box has v = 0 (fixed
    /// by the caller for a stable box) and one that is not stable is held
    /// in static equilibrium, Σ f = m g ẑ.
    fn rest_at_end(&mut self, modes_last: &StepModes) {
        let s = self.s;
        let Some(last) = self.knots.last().cloned() else {
            return;
        };
        for (b, spec) in s.boxes.iter().enumerate() {
            if let Some(v) = last.box_velocity[b] {
                self.fix3(v, [0.0; 3]);
            }
            if modes_last.box_modes[b] == BoxMode::Stable {
                continue;
            }
            let mut total: Vec3 = [Expr::zero(), Expr::zero(), Expr::zero()];
            for (_, f) in last.forces.range((b, 0, 0)..(b + 1, 0, 0)) {
                for k in 0..3 {
                    total[k] += Expr::from(f[k]);
                }
            }
            let [fx, fy, fz] = total;
            self.model.eq(fx, fam(Family::Dynamics));
            self.model.eq(fy, fam(Family::Dynamics));
            self.model
                .eq(fz - spec.mass * s.limits.gravity, fam(Family::Dynamics));
        }
    }

    /// Holds knot `k`'s box positions and each box's total contact force
    /// Σ f at the values of `st` (the fixed-mode LP's exact dynamics, which
    /// see only the sum). How the total splits over the contacts, and the
    /// latch moments τ, stay free: the moment balance, friction cones and
    /// norm limits choose them, started from `st`'s split.
    pub fn hold_box_and_forces(&mut self, k: usize, st: &KnotState) {
        let kv = self.knots[k].clone();
        for (b, v) in kv.box_position.iter().enumerate() {
            self.fix3(*v, st.box_position[b]);
        }
        for b in 0..kv.box_position.len() {
            let mut total: Vec3 = [Expr::zero(), Expr::zero(), Expr::zero()];
            let mut value = [0.0; 3];
            let mut any = false;
            for (key, v) in kv.forces.range((b, 0, 0)..(b + 1, 0, 0)) {
                let f = st.forces.get(key).copied().unwrap_or([0.0; 3]);
                for c in 0..3 {
                    total[c] += Expr::from(v[c]);
                    value[c] += f[c];
                }
                any = true;
            }
            if any {
                for (c, e) in total.into_iter().enumerate() {
                    self.model.eq(e - value[c], fam(Family::Dynamics));
                }
            }
        }
    }

    /// Fixes every variable of knot `k` at its value in `st` (box arrival
    /// velocities at `arrival`): a polished knot that later knots start from.
    pub fn hold_knot(&mut self, k: usize, st: &KnotState, arrival: &[[f64; 3]]) {
        let kv = &self.knots[k];
        let mut x = self.model.initial.clone();
        kv.write(st, arrival, &mut x);
        for v in kv.variables() {
            let i = v.index();
            self.model.lower[i] = x[i];
            self.model.upper[i] = x[i];
            self.model.initial[i] = x[i];
        }
    }

    /// The [`JointTrig`] variables of unit `l` with link vectors `x`, `z`,
    /// started from `guess`, and their defining rows (kinematics).
    fn joint_trig(
        &mut self,
        l: usize,
        x: &[Var3; LINKS],
        z: &[Var3; LINKS],
        guess: &KnotState,
    ) -> Vec<JointTrig> {
        let mut out = Vec::new();
        for k in 1..LINKS {
            let axis = self.s.robot.joint_axes[k - 1];
            let (Some((u, u2, a)), Some((c0, s0, w0))) = (
                joint_vectors(axis, k, x, z),
                joint_cos_sin(axis, k, &guess.axes[l], &guess.bends[l]),
            ) else {
                continue;
            };
            let w = self.var3(-1.0, 1.0, w0);
            let cos = self.model.var(-1.0, 1.0, c0);
            let sin = self.model.var(-1.0, 1.0, s0);
            self.eq3(vec3(w), cross3(&vec3(a), &vec3(u)), Family::Kinematics);
            self.model.eq(
                Expr::from(cos) - dot3(&vec3(u), &vec3(u2)),
                fam(Family::Kinematics),
            );
            self.model.eq(
                Expr::from(sin) - dot3(&vec3(w), &vec3(u2)),
                fam(Family::Kinematics),
            );
            out.push(JointTrig {
                joint: k,
                axis,
                w,
                cos,
                sin,
            });
        }
        out
    }

    /// cos(ω·Δt / [`INTERPOLATION_PEAK`]), the least cosine of a joint's
    /// turn over a step of `dt` at the joint speed limit ω, so that the
    /// exported curve between the knots stays within ω too; `None` when the
    /// limit allows half a turn.
    fn least_cos(&self, dt: f64) -> Option<f64> {
        let turn = self.s.robot.joint_speed * dt / INTERPOLATION_PEAK;
        (turn < std::f64::consts::PI).then(|| turn.cos())
    }

    /// Joint speed limits of knot `k` relative to the fixed state `prev` of
    /// the knot before (modes `prev_modes`), over a step of `dt`: every
    /// joint's turn |θ − θ_prev| ≤ ω·Δt/1.5 ([`INTERPOLATION_PEAK`]), as
    /// cos θ_prev·cos θ + sin θ_prev·sin θ ≥ cos(ω·Δt/1.5); and the twist
    /// next to an end latched to the same wall anchor or box face at both
    /// knots (its angle is the end link's roll about its fixed axis) as
    /// z·z_prev ≥ cos(ω·Δt/1.5). Needs
    /// [`NlpBuilder::joint_speed`] set before the knot was added.
    pub fn joint_speed_from(
        &mut self,
        k: usize,
        prev: &KnotState,
        prev_modes: &StepModes,
        modes: &StepModes,
        dt: f64,
    ) {
        let Some(least) = self.least_cos(dt) else {
            return;
        };
        let kv = self.knots[k].clone();
        for (l, trig) in kv.joint_trig.iter().enumerate() {
            for jt in trig {
                let Some((c0, s0, _)) =
                    joint_cos_sin(jt.axis, jt.joint, &prev.axes[l], &prev.bends[l])
                else {
                    continue;
                };
                self.model
                    .ge(c0 * jt.cos + s0 * jt.sin - least, fam(Family::Speed));
            }
            for link in held_end_links(&self.s.robot, prev_modes, modes, l) {
                let z = vec3(kv.bends[l][link]);
                self.model.ge(
                    dot3(&z, &const3(prev.bends[l][link])) - least,
                    fam(Family::Speed),
                );
            }
        }
    }

    /// Speed limits of knot `k`'s points relative to fixed points of the
    /// previous knot: ‖p − p_prev‖ ≤ point_speed·Δt, and for a unit free at
    /// both knots ‖p_base − p_base,prev‖ ≤ ground_speed·Δt.
    pub fn speed_from(&mut self, k: usize, prev: &KnotState, dt: f64, free_both: &[bool]) {
        let s = self.s;
        let kv = self.knots[k].clone();
        for (l, pts) in kv.points.iter().enumerate() {
            for (j, p) in pts.iter().enumerate() {
                let d: Vec3 = std::array::from_fn(|c| p[c] - prev.points[l][j][c]);
                let vp = s.limits.point_speed * dt;
                self.model.le(dot3(&d, &d) - vp * vp, fam(Family::Speed));
                if j == 0 && free_both[l] {
                    let vg = s.limits.ground_speed * dt;
                    self.model.le(dot3(&d, &d) - vg * vg, fam(Family::Speed));
                }
            }
        }
    }

    /// Adds Σ w·(x − target)² to the objective.
    pub fn track(&mut self, v: Var, target: f64, weight: f64) {
        self.model.minimize(
            Expr::product(v, v, weight) - (2.0 * weight * target) * v + weight * target * target,
        );
    }

    /// Adds the proximal term ε·‖x − x₀‖² over every variable (regularises
    /// directions the objective leaves free, e.g. the twist of an end link).
    pub fn add_proximal(&mut self) {
        let eps = self.proximal;
        if eps <= 0.0 {
            return;
        }
        for i in 0..self.model.len() {
            let x0 = self.model.initial[i];
            self.track(Var(i as u32), x0, eps);
        }
    }
}
