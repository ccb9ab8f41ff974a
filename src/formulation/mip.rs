//! The mixed-integer side: modes, connections and logic rules 1–12, region
//! membership, box dynamics with explicit integration, contact forces with
//! shutdown, friction pyramids and polyhedral force limits, the linear latch
//! moment balance of manipulated boxes, ground and point speed limits,
//! continuity of connections, and polyhedral relaxations of the kinematics.
//!
//! Paper symbols: box mode z_B,i → [`MipVars::box_mode`], unit mode z_L,i →
//! [`MipVars::unit_mode`], box-anchor connection z_S,2/3 (and mounts) →
//! [`MipVars::box_anchor`], wall connection z_W,2 → [`MipVars::wall`],
//! chaining z_Ac / z_Lc → [`MipVars::chains`], region binaries δ →
//! [`MipVars::box_region`] / [`MipVars::point_region`], forces f_i →
//! [`MipVars::force`].
//!
//! Mounted mode (DESIGN.md, "Mounted mode") is offered only where it can
//! matter, see [`offers_mounting`]: elsewhere the MIP has no mount columns
//! or rows at all, so scenes without a use for it get the same model (and
//! the same branch-and-bound path) as without the mode.

use super::directions::{directions, inner_scale};
use super::{BoxMode, Chain, ContactKind, StepModes, UnitMode};
use crate::model::{
    box_gap, chain_length, face_offset, End, World, BOX_FACES, FACE_NORMALS, FRAMES,
    LANDING_MARGIN, LINKS, PATH_CLEARANCE,
};
use crate::scenario::{Counted, GoalMode, LatchTo, RuleSubject, RuleTarget, Scenario};
use crate::solve::{Expr, MipModel, Var};

mod leg_moments;
mod user_rules;

/// Three variables of a 3-vector.
pub type Var3 = [Var; 3];

/// A box-anchor connection binary: unit `unit`'s end `end` on face `face` of box `box_index`.
#[derive(Debug, Clone, Copy)]
pub struct BoxAnchorVar {
    /// Unit.
    pub unit: usize,
    /// End of the unit.
    pub end: End,
    /// Box.
    pub box_index: usize,
    /// Face.
    pub face: usize,
    /// Arm (z_S,2), leg (z_S,3) or mount.
    pub kind: ContactKind,
    /// The binary.
    pub var: Var,
}

/// The separating-plane sides of one pair of boxes (b1, b2), per step:
/// `[t][2k + s]` (see [`MipVars::box_pair_side`]).
pub type BoxPairSides = ((usize, usize), Vec<[Var; 6]>);

/// Handles of every MIP variable, indexed `[entity][t]…`.
#[derive(Debug, Clone, Default)]
pub struct MipVars {
    /// z_B: one-hot box mode `[b][t][BoxMode index]`.
    pub box_mode: Vec<Vec<[Var; 4]>>,
    /// p_B: box centre `[b][t]`.
    pub box_position: Vec<Vec<Var3>>,
    /// Box velocity at knot t (after a possible landing) `[b][t]`.
    pub box_velocity: Vec<Vec<Var3>>,
    /// Box velocity arriving at knot t from the step before `[b][t]` (t ≥ 1).
    pub box_arrival: Vec<Vec<Var3>>,
    /// δ_B: region of the whole box `[b][t][r]`.
    pub box_region: Vec<Vec<Vec<Var>>>,
    /// Region holding the whole box along its path of step t → t+1 (the
    /// hull of the path's Bézier control points) `[b][t][r]`.
    pub box_path_region: Vec<Vec<Vec<Var>>>,
    /// The side of an axis-aligned plane that separates two boxes' paths
    /// over step t → t+1, per pair (b1 < b2): `[(b1, b2)][t][2k + s]` is 1
    /// when box b1 lies on the + (s = 0) or − (s = 1) side of b2 along axis k.
    pub box_pair_side: Vec<BoxPairSides>,
    /// z_L: one-hot unit mode `[l][t][UnitMode index]`; without
    /// [`MipFormulation::mounting`] the [`UnitMode::Mounted`] entry is absent.
    pub unit_mode: Vec<Vec<Vec<Var>>>,
    /// p_L: joint points `[l][t][j]`.
    pub point: Vec<Vec<[Var3; FRAMES]>>,
    /// δ_L: region of each joint point `[l][t][j][r]`.
    pub point_region: Vec<Vec<Vec<Vec<Var>>>>,
    /// End (base, tip) standing on a floor `[l][t][end]`.
    pub ground_contact: Vec<Vec<[Var; 2]>>,
    /// z_W,2: `(unit, end, anchor, var)` per knot.
    pub wall: Vec<Vec<(usize, End, usize, Var)>>,
    /// z_S,2 / z_S,3 (and mounts) per knot, in the same order at every knot.
    pub box_anchor: Vec<Vec<BoxAnchorVar>>,
    /// z_Ac / z_Lc per knot.
    pub chains: Vec<Vec<(Chain, Var)>>,
    /// f: force on box b through face s `[b][s][t]`, from whichever unit
    /// is latched there (a face hosts at most one unit).
    pub force: Vec<Vec<Vec<Var3>>>,
    /// τ: latch moment on box b at face s `[b][s][t]`.
    pub latch_moment: Vec<Vec<Vec<Var3>>>,
    /// Per box and step t → t+1, the path's clearance c from its region's
    /// faces and its shortfall from [`PATH_CLEARANCE`] where the box moves
    /// `[b][t]` ([`MipFormulation::enable_path_clearance`]).
    pub path_clearance: Vec<Vec<(Var, Var)>>,
}

/// The MIP of a scenario.
#[derive(Debug, Clone)]
pub struct MipFormulation {
    /// The model.
    pub model: MipModel,
    /// Variable handles.
    pub vars: MipVars,
    /// Number of knots.
    pub horizon: usize,
    /// Whether the model carries mounted mode ([`offers_mounting`]).
    pub mounting: bool,
    /// The (wall anchor, box, face) pairs whose planar-arm rows the model
    /// carries ([`MipFormulation::add_broken_planar_rows`]).
    planar_pairs: std::collections::BTreeSet<(usize, usize, usize)>,
    /// The rows of the linearised leg moment balance per (box, knot)
    /// ([`MipFormulation::linearise_leg_moments`]).
    leg_moments: std::collections::BTreeMap<(usize, usize), leg_moments::LegMomentSlot>,
}

impl MipVars {
    /// The binary of unit `l` being in mode `m` at knot `t`, if the model has
    /// one (a mode the model does not carry is 0).
    pub fn unit_mode_var(&self, l: usize, t: usize, m: UnitMode) -> Option<Var> {
        self.unit_mode[l][t].get(m.index()).copied()
    }
}

/// The floors a free unit can drive onto: those its start region touches,
/// and from there any floor within one step of ground travel (its base is
/// on a floor at every free knot and moves at most ground_speed·Δt).
pub fn drivable_floors(s: &Scenario, world: &World) -> Vec<bool> {
    let n = world.regions.len();
    let stride = s.limits.ground_speed * s.step_durations().iter().cloned().fold(0.0, f64::max);
    let start = world.start_region.bounds();
    let mut drivable: Vec<bool> = (0..n)
        .map(|r| {
            world
                .floor_bounds(r)
                .is_some_and(|f| box_gap(f, start) <= 1e-9)
        })
        .collect();
    let mut changed = true;
    while changed {
        changed = false;
        for r in 0..n {
            let Some(f) = world.floor_bounds(r) else {
                continue;
            };
            let near = (0..n).any(|q| {
                drivable[q]
                    && world
                        .floor_bounds(q)
                        .is_some_and(|g| box_gap(f, g) <= stride)
            });
            if near && !drivable[r] {
                drivable[r] = true;
                changed = true;
            }
        }
    }
    drivable
}

/// Whether the MIP of `s` carries mounted mode. A mounted unit exerts no
/// force; it is the way to latch a box first and a wall anchor second, which
/// adds reach only for an anchor a free unit cannot latch from where it
/// stands: one farther than the chain length from every floor it can drive
/// onto ([`drivable_floors`]). Where every anchor is within that reach, a
/// wall-first latch makes every arm a mount-first one would, and the mode is
/// left out, unless a user rule names it (`mounted` mode or a `mount`
/// contact).
pub fn offers_mounting(s: &Scenario, world: &World) -> bool {
    let reach = chain_length(&s.robot);
    let drivable = drivable_floors(s, world);
    let high = s
        .anchors
        .iter()
        .any(|a| world.floor_distance(a.position, |r| drivable[r]) > reach);
    let named = s
        .mode_rules("scenario")
        .unwrap_or_default()
        .iter()
        .any(|r| {
            let mode = |t: &RuleTarget| matches!(t, RuleTarget::Unit(_, UnitMode::Mounted));
            r.when.as_ref().is_some_and(mode)
                || match &r.subject {
                    RuleSubject::UnitModes(_, ms) => ms.contains(&UnitMode::Mounted),
                    RuleSubject::Count { counted, .. } => {
                        *counted == Counted::Mode(UnitMode::Mounted)
                    }
                    RuleSubject::Latch(p) => matches!(
                        p.to,
                        LatchTo::Box {
                            contact: Some(ContactKind::Mount),
                            ..
                        }
                    ),
                    RuleSubject::BoxModes(..) | RuleSubject::Gait(_) => false,
                }
        });
    high || named
}

/// Objective cost per metre of a moving box's path clearance that the MIP
/// does not keep (see the `regions` family): large against the goal
/// distance's 1 per metre, so that the MIP keeps it wherever it can.
const CLEARANCE_SHORTFALL_COST: f64 = 1000.0;

/// Adds |e| ≤ m·(1 − active) (two rows): e = 0 whenever `active` = 1.
fn implies_zero(model: &mut MipModel, e: Expr, active: Expr, m: f64) {
    model.le(e.clone() - m * (1.0 - active.clone()));
    model.le(-e - m * (1.0 - active));
}

/// Adds e ≤ m·(1 − active): e ≤ 0 whenever `active` = 1.
fn implies_le(model: &mut MipModel, e: Expr, active: Expr, m: f64) {
    model.le(e - m * (1.0 - active));
}

fn sum_vars<'a>(vars: impl IntoIterator<Item = &'a Var>) -> Expr {
    Expr::sum(vars.into_iter().map(|&v| (v, 1.0)))
}

fn dot_var(d: [f64; 3], v: Var3) -> Expr {
    Expr::sum([(v[0], d[0]), (v[1], d[1]), (v[2], d[2])])
}

/// Slope α of the cap f_z + α·(|f_x| + |f_y|) ≤ r on the friction pyramid
/// |f_x|, |f_y| ≤ c·f_z: the least α that keeps the pyramid's capped
/// vertices, (c, 0, 1)·r/(1 + α·c) and (c, c, 1)·r/(1 + 2α·c), inside the
/// ball of radius r.
fn leg_cap_slope(c: f64) -> f64 {
    let edge = ((1.0 + c * c).sqrt() - 1.0) / c;
    let diagonal = ((1.0 + 2.0 * c * c).sqrt() - 1.0) / (2.0 * c);
    edge.max(diagonal)
}

/// Big-M of point positions: the workspace's largest span plus a unit's
/// length (an end point may lie that far outside the regions' box).
fn big_m(world: &World, robot: &crate::scenario::Robot) -> f64 {
    let (lo, hi) = world.bounds;
    (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) + chain_length(robot)
}

impl MipFormulation {
    /// Builds the MIP of a validated scenario.
    pub fn new(s: &Scenario, world: &World) -> MipFormulation {
        let mut b = Builder {
            s,
            world,
            m: MipModel::default(),
            v: MipVars::default(),
            dt: s.step_durations(),
            horizon: s.horizon,
            mounting: offers_mounting(s, world),
        };
        b.stage("variables", Builder::variables);
        b.stage("logic", Builder::logic);
        b.stage("regions", Builder::regions);
        b.stage("box separation", Builder::box_separation);
        b.stage("kinematics", Builder::kinematic_relaxations);
        b.stage("latching", Builder::latching);
        b.stage("forces", Builder::forces_and_dynamics);
        b.stage("continuity", Builder::continuity);
        b.stage("start/goal", Builder::initial_and_goal);
        b.stage("user rules", Builder::user_rules);
        MipFormulation {
            model: b.m,
            vars: b.v,
            horizon: s.horizon,
            mounting: b.mounting,
            planar_pairs: Default::default(),
            leg_moments: Default::default(),
        }
    }

    /// The planar-arm rows of wall anchor `w` and face `face` of box `b`, as
    /// (e, active) with e = 0 required when active = 1, for every knot, unit
    /// and end; none when the pair's normals are parallel or the robot is not
    /// planar.
    ///
    /// A unit whose interior joints (2–5) all bend is planar: its bends share
    /// one axis and its end joints only turn the latches about the end links,
    /// so its two end links lie in one plane. With one end on anchor w (end
    /// link along n_w from a_w) and the other on face s (along n_s from the
    /// face centre p_B + o_s), the two lines are coplanar:
    /// (p_B + o_s − a_w)·(n_w × n_s) = 0, active when z_W + z_S − 1 = 1.
    fn planar_arm_rows(&self, s: &Scenario, w: usize, b: usize, face: usize) -> Vec<(Expr, Expr)> {
        let planar = crate::model::middle_joints_bend(&s.robot);
        let a = &s.anchors[w];
        let n = crate::model::cross(a.normal, FACE_NORMALS[face]);
        let len = crate::model::dot(n, n).sqrt();
        if !planar || len < 1e-9 {
            return Vec::new();
        }
        let n = n.map(|x| x / len);
        let from_anchor = crate::model::sub(face_offset(s.boxes[b].size, face), a.position);
        let v = &self.vars;
        let mut rows = Vec::new();
        for t in 0..self.horizon {
            for &(l, end, _, zw) in v.wall[t].iter().filter(|c| c.2 == w) {
                let faces = v.box_anchor[t].iter().filter(|c| {
                    c.unit == l && c.end == end.other() && c.box_index == b && c.face == face
                });
                for c in faces {
                    let off_plane =
                        dot_var(n, v.box_position[b][t]) + crate::model::dot(n, from_anchor);
                    rows.push((off_plane, Expr::from(zw) + c.var - 1.0));
                }
            }
        }
        rows
    }

    /// Adds the planar-arm rows ([`Self::planar_arm_rows`]) of every (wall
    /// anchor, box face) pair that solution `x` breaks by more than 1e-6 m,
    /// at all knots, units and ends, and returns how many pairs were added.
    ///
    /// They are lazy rows: valid for every plan, but added only once an
    /// iterate needs them, since carrying all of them from the start changes
    /// the first solutions the MIP finds in scenarios they never constrain
    /// (throwing then latched its box at a 0.1 s step it could not follow).
    pub fn add_broken_planar_rows(&mut self, s: &Scenario, world: &World, x: &[f64]) -> usize {
        let mut added = 0;
        for w in 0..s.anchors.len() {
            for b in 0..s.boxes.len() {
                for face in 0..BOX_FACES {
                    if self.planar_pairs.contains(&(w, b, face)) {
                        continue;
                    }
                    let rows = self.planar_arm_rows(s, w, b, face);
                    let broken = rows
                        .iter()
                        .any(|(e, active)| active.eval(x) > 0.5 && e.eval(x).abs() > 1e-6);
                    if !broken {
                        continue;
                    }
                    let m = big_m(world, &s.robot)
                        + s.boxes[b].size.iter().cloned().fold(0.0, f64::max);
                    for (e, active) in rows {
                        implies_zero(&mut self.model, e, active, m);
                    }
                    self.planar_pairs.insert((w, b, face));
                    added += 1;
                }
            }
        }
        added
    }

    /// Reads the discrete decisions of knot `t` from a solution vector.
    pub fn step_modes(&self, x: &[f64], t: usize) -> StepModes {
        let on = |v: Var| x[v.index()] > 0.5;
        let argmax = |vs: &[Var]| {
            let mut best = 0;
            for (i, v) in vs.iter().enumerate() {
                if x[v.index()] > x[vs[best].index()] {
                    best = i;
                }
            }
            best
        };
        let v = &self.vars;
        StepModes {
            box_modes: v
                .box_mode
                .iter()
                .map(|m| BoxMode::ALL[argmax(&m[t])])
                .collect(),
            box_regions: v.box_region.iter().map(|r| argmax(&r[t])).collect(),
            box_path_regions: v
                .box_path_region
                .iter()
                .map(|r| r.get(t).map(|regs| argmax(regs)))
                .collect(),
            box_pair_sides: v
                .box_pair_side
                .iter()
                .filter_map(|&((b1, b2), ref sides)| {
                    let side = argmax(sides.get(t)?);
                    Some((b1, b2, side / 2, if side % 2 == 0 { 1.0 } else { -1.0 }))
                })
                .collect(),
            unit_modes: v
                .unit_mode
                .iter()
                .map(|m| UnitMode::ALL[argmax(&m[t])])
                .collect(),
            point_regions: v
                .point_region
                .iter()
                .map(|pr| std::array::from_fn(|j| argmax(&pr[t][j])))
                .collect(),
            ground_contact: v
                .ground_contact
                .iter()
                .map(|g| [on(g[t][0]), on(g[t][1])])
                .collect(),
            wall: v.wall[t]
                .iter()
                .filter(|c| on(c.3))
                .map(|c| (c.0, c.1, c.2))
                .collect(),
            box_anchor: v.box_anchor[t]
                .iter()
                .filter(|c| on(c.var))
                .map(|c| (c.unit, c.end, c.box_index, c.face, c.kind))
                .collect(),
            opening: match v.box_anchor.get(t + 1) {
                Some(next) => v.box_anchor[t]
                    .iter()
                    .filter(|c| on(c.var) && c.kind.carries_force())
                    .filter(|c| {
                        !next.iter().any(|n| {
                            on(n.var)
                                && n.kind.carries_force()
                                && (n.unit, n.end, n.box_index, n.face)
                                    == (c.unit, c.end, c.box_index, c.face)
                        })
                    })
                    .map(|c| (c.unit, c.end, c.box_index, c.face))
                    .collect(),
                None => Vec::new(),
            },
            chains: v.chains[t]
                .iter()
                .filter(|c| on(c.1))
                .map(|c| c.0)
                .collect(),
        }
    }

    /// The binaries of each knot `[t]`: box and unit modes and regions, the
    /// path regions of step t → t+1, ground contacts and connections.
    /// (User-rule auxiliaries belong to no knot.) The stages of
    /// [`crate::solve::relax_fix`].
    pub fn binaries_by_knot(&self) -> Vec<Vec<Var>> {
        let v = &self.vars;
        (0..self.horizon)
            .map(|t| {
                let mut out: Vec<Var> = Vec::new();
                for b in 0..v.box_mode.len() {
                    out.extend(v.box_mode[b][t]);
                    out.extend(&v.box_region[b][t]);
                    if let Some(mid) = v.box_path_region[b].get(t) {
                        out.extend(mid);
                    }
                }
                for l in 0..v.unit_mode.len() {
                    out.extend(&v.unit_mode[l][t]);
                    out.extend(v.point_region[l][t].iter().flatten());
                    out.extend(v.ground_contact[l][t]);
                }
                for (_, sides) in &v.box_pair_side {
                    if let Some(side) = sides.get(t) {
                        out.extend(side);
                    }
                }
                out.extend(v.wall[t].iter().map(|c| c.3));
                out.extend(v.box_anchor[t].iter().map(|c| c.var));
                out.extend(v.chains[t].iter().map(|c| c.1));
                out
            })
            .collect()
    }

    /// Frees every moving box's path clearance (see the `regions` rows) up
    /// to [`PATH_CLEARANCE`] and costs its shortfall in the objective,
    /// [`CLEARANCE_SHORTFALL_COST`] per metre; returns the costed columns.
    /// Until then the clearance is held at 0, so the search for a first
    /// solution meets the model without it, and that solution stays
    /// feasible.
    pub fn enable_path_clearance(&mut self) -> Vec<Var> {
        let mut costed = Vec::new();
        for &(clear, short) in self.vars.path_clearance.iter().flatten() {
            self.model.columns[clear.index()].upper = PATH_CLEARANCE;
            self.model.columns[short.index()].objective = CLEARANCE_SHORTFALL_COST;
            costed.push(short);
        }
        costed
    }

    /// Keeps units `first..` out of the plan: free at every knot and standing
    /// still in their start pose. A plan of the remaining units is a plan of
    /// the whole team, so its solution is a valid start for the full MIP.
    pub fn park_units(&mut self, first: usize) {
        let free = 0;
        for l in first..self.vars.unit_mode.len() {
            for t in 0..self.horizon {
                self.model.fix(self.vars.unit_mode[l][t][free], 1.0);
                if t == 0 {
                    continue;
                }
                for j in 0..FRAMES {
                    for k in 0..3 {
                        let (a, b) = (self.vars.point[l][t][j][k], self.vars.point[l][0][j][k]);
                        self.model.eq(Expr::from(a) - b);
                    }
                    for (r, &d) in self.vars.point_region[l][t][j].iter().enumerate() {
                        self.model
                            .eq(Expr::from(d) - self.vars.point_region[l][0][j][r]);
                    }
                }
            }
        }
    }
}

struct Builder<'a> {
    s: &'a Scenario,
    world: &'a World,
    m: MipModel,
    v: MipVars,
    dt: Vec<f64>,
    horizon: usize,
    /// [`offers_mounting`].
    mounting: bool,
}

impl Builder<'_> {
    /// Runs one family of constraints and logs its size (debug level).
    fn stage(&mut self, name: &str, family: fn(&mut Self)) {
        let (rows, cols) = (self.m.rows.len(), self.m.columns.len());
        family(self);
        tracing::debug!(
            "mip {name}: {} rows, {} columns",
            self.m.rows.len() - rows,
            self.m.columns.len() - cols
        );
    }

    fn units(&self) -> usize {
        self.s.units.count
    }

    fn boxes(&self) -> usize {
        self.s.boxes.len()
    }

    /// Span of the workspace per axis (big-M of position differences).
    fn span(&self) -> [f64; 3] {
        let (lo, hi) = self.world.bounds;
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
    }

    /// Rows of δ ⇒ a box of half-size `half` centred at `centre` lies in
    /// region r: for each facet (n, d) shrunk by `half`, centre(n) − d ≤
    /// M·(1 − δ). M is the facet's largest value over the workspace corners,
    /// plus `slack`·‖n‖₁ when the centre may leave the workspace by `slack`
    /// per axis (a mid-step point).
    fn inside_region(
        &mut self,
        delta: Var,
        r: usize,
        half: [f64; 3],
        slack: f64,
        centre: impl Fn([f64; 3]) -> Expr,
    ) {
        let (lo, hi) = self.world.bounds;
        for f in self.world.regions[r].shrunk_facets(half) {
            let corners = (0..8).map(|i| -> [f64; 3] {
                std::array::from_fn(|k| if (i >> k) & 1 == 1 { hi[k] } else { lo[k] })
            });
            let workspace = corners
                .map(|c| f.normal[0] * c[0] + f.normal[1] * c[1] + f.normal[2] * c[2] - f.offset)
                .fold(0.0, f64::max);
            let reach: f64 = f.normal.iter().map(|n| n.abs()).sum::<f64>() * slack;
            implies_le(
                &mut self.m,
                centre(f.normal) - f.offset,
                delta.into(),
                workspace + reach,
            );
        }
    }

    fn big_m(&self) -> f64 {
        big_m(self.world, &self.s.robot)
    }

    fn point3(&mut self) -> Var3 {
        let (lo, hi) = self.world.bounds;
        [
            self.m.continuous(lo[0], hi[0]),
            self.m.continuous(lo[1], hi[1]),
            self.m.continuous(lo[2], hi[2]),
        ]
    }

    fn free3(&mut self, bound: f64) -> Var3 {
        [
            self.m.continuous(-bound, bound),
            self.m.continuous(-bound, bound),
            self.m.continuous(-bound, bound),
        ]
    }

    /// Bound on box speeds per axis: held boxes move with arm tips (≤
    /// point_speed); a falling box gains at most g·(total time); with
    /// `limits.box_speed` set, that bound.
    fn speed_bound(&self) -> f64 {
        let total: f64 = self.dt.iter().sum();
        let moving = self.s.limits.point_speed + self.s.limits.gravity * total + 1.0;
        self.s.limits.box_speed.map_or(moving, |vb| vb.min(moving))
    }

    fn variables(&mut self) {
        let (t_n, l_n, b_n, r_n) = (
            self.horizon,
            self.units(),
            self.boxes(),
            self.world.regions.len(),
        );
        let vmax = self.speed_bound();
        for _ in 0..b_n {
            let mut modes = Vec::new();
            let mut pos = Vec::new();
            let mut vel = Vec::new();
            let mut arr = Vec::new();
            let mut reg = Vec::new();
            for _ in 0..t_n {
                modes.push(std::array::from_fn(|_| self.m.binary()));
                pos.push(self.point3());
                vel.push(self.free3(vmax));
                arr.push(self.free3(vmax));
                reg.push((0..r_n).map(|_| self.m.binary()).collect());
            }
            self.v.box_mode.push(modes);
            self.v.box_position.push(pos);
            self.v.box_velocity.push(vel);
            self.v.box_arrival.push(arr);
            self.v.box_region.push(reg);
            self.v.box_path_region.push(Vec::new());
        }
        let unit_modes = if self.mounting {
            UnitMode::ALL.len()
        } else {
            UnitMode::ALL.len() - 1
        };
        let kinds = self.contact_kinds();
        for _ in 0..l_n {
            let mut modes = Vec::new();
            let mut pts = Vec::new();
            let mut reg = Vec::new();
            let mut contact = Vec::new();
            for _ in 0..t_n {
                modes.push((0..unit_modes).map(|_| self.m.binary()).collect());
                pts.push(std::array::from_fn(|_| self.point3()));
                reg.push(
                    (0..FRAMES)
                        .map(|_| (0..r_n).map(|_| self.m.binary()).collect())
                        .collect(),
                );
                contact.push([self.m.binary(), self.m.binary()]);
            }
            self.v.unit_mode.push(modes);
            self.v.point.push(pts);
            self.v.point_region.push(reg);
            self.v.ground_contact.push(contact);
        }
        for _ in 0..t_n {
            let mut wall = Vec::new();
            let mut boxc = Vec::new();
            let mut chains = Vec::new();
            for l in 0..l_n {
                for e in End::BOTH {
                    for w in 0..self.s.anchors.len() {
                        wall.push((l, e, w, self.m.binary()));
                    }
                    for b in 0..b_n {
                        for face in 0..BOX_FACES {
                            for &kind in &kinds {
                                boxc.push(BoxAnchorVar {
                                    unit: l,
                                    end: e,
                                    box_index: b,
                                    face,
                                    kind,
                                    var: self.m.binary(),
                                });
                            }
                        }
                    }
                }
            }
            for kind in [ContactKind::Arm, ContactKind::Leg] {
                for leader in 0..l_n {
                    for follower in 0..l_n {
                        if leader == follower {
                            continue;
                        }
                        for leader_end in End::BOTH {
                            for follower_end in End::BOTH {
                                chains.push((
                                    Chain {
                                        leader,
                                        leader_end,
                                        follower,
                                        follower_end,
                                        kind,
                                    },
                                    self.m.binary(),
                                ));
                            }
                        }
                    }
                }
            }
            self.v.wall.push(wall);
            self.v.box_anchor.push(boxc);
            self.v.chains.push(chains);
        }
        let fmax = self.s.limits.force_max;
        let tmax = self.s.limits.latch_moment_max;
        for _ in 0..b_n {
            let mut per_face = Vec::new();
            let mut moments = Vec::new();
            for _ in 0..BOX_FACES {
                per_face.push((0..t_n).map(|_| self.free3(fmax)).collect());
                moments.push((0..t_n).map(|_| self.free3(tmax.max(1e-9))).collect());
            }
            self.v.force.push(per_face);
            self.v.latch_moment.push(moments);
        }
    }

    /// The contact kinds of box-anchor binaries: arm and leg, and mount
    /// when the model offers mounting.
    fn contact_kinds(&self) -> Vec<ContactKind> {
        let mut kinds = vec![ContactKind::Arm, ContactKind::Leg];
        if self.mounting {
            kinds.push(ContactKind::Mount);
        }
        kinds
    }

    /// All connection binaries touching unit l's end e at knot t.
    fn end_connections(&self, t: usize, l: usize, e: End) -> Vec<Var> {
        let mut out: Vec<Var> = self.v.wall[t]
            .iter()
            .filter(|c| c.0 == l && c.1 == e)
            .map(|c| c.3)
            .collect();
        out.extend(
            self.v.box_anchor[t]
                .iter()
                .filter(|c| c.unit == l && c.end == e)
                .map(|c| c.var),
        );
        out.extend(
            self.v.chains[t]
                .iter()
                .filter(|(c, _)| {
                    (c.leader == l && c.leader_end == e) || (c.follower == l && c.follower_end == e)
                })
                .map(|c| c.1),
        );
        out
    }

    fn box_conns(&self, t: usize, pred: impl Fn(&BoxAnchorVar) -> bool) -> Vec<Var> {
        self.v.box_anchor[t]
            .iter()
            .filter(|c| pred(c))
            .map(|c| c.var)
            .collect()
    }

    /// The wall-anchor binaries at knot t whose (unit, end, anchor) satisfy `pred`.
    fn wall_vars(&self, t: usize, pred: impl Fn(usize, End, usize) -> bool) -> Vec<Var> {
        self.v.wall[t]
            .iter()
            .filter(|c| pred(c.0, c.1, c.2))
            .map(|c| c.3)
            .collect()
    }

    fn chain_vars(&self, t: usize, pred: impl Fn(&Chain) -> bool) -> Vec<Var> {
        self.v.chains[t]
            .iter()
            .filter(|(c, _)| pred(c))
            .map(|c| c.1)
            .collect()
    }

    /// Logic rules 1–12 of the paper and the capacity rules of ends and
    /// anchors; rule 12 as DESIGN.md reads it with mounted mode: a stable box
    /// hosts no arm or leg, only mounted units, and a mounted unit sits on a
    /// stable box.
    fn logic(&mut self) {
        use ContactKind::{Arm, Leg, Mount};
        let (t_n, l_n, b_n) = (self.horizon, self.units(), self.boxes());
        const ARM: usize = 1;
        const ADD_ARM: usize = 2;
        const LEG: usize = 3;
        const ADD_LEG: usize = 4;
        const STABLE: usize = 0;
        const FREE: usize = 1;
        const MANIP: usize = 2;
        const QUAD: usize = 3;
        // Chain depth (MTZ-style) forbids cycles of add-arm / add-leg chains.
        let depth: Vec<Vec<Var>> = (0..l_n)
            .map(|_| {
                (0..t_n)
                    .map(|_| self.m.continuous(0.0, l_n as f64))
                    .collect()
            })
            .collect();
        for t in 0..t_n {
            for b in 0..b_n {
                self.m.eq(sum_vars(&self.v.box_mode[b][t]) - 1.0);
            }
            for l in 0..l_n {
                self.m.eq(sum_vars(&self.v.unit_mode[l][t]) - 1.0);
                // Each end holds at most one connection.
                for e in End::BOTH {
                    let c = self.end_connections(t, l, e);
                    self.m.le(sum_vars(&c) - 1.0);
                }
                // A unit holds at most one box anchor (paper: Σ_b Σ_s z_S ≤ 1).
                let held = self.box_conns(t, |c| c.unit == l);
                self.m.le(sum_vars(&held) - 1.0);
                let mode = self.v.unit_mode[l][t].clone();
                // Rule 3: leg connection ⇒ unit in leg mode.
                for c in self.box_conns(t, |c| c.unit == l && c.kind == Leg) {
                    self.m.le(c - mode[LEG]);
                }
                // Rule 4: leg mode ⇒ exactly one leg connection.
                let legs = self.box_conns(t, |c| c.unit == l && c.kind == Leg);
                self.m.eq(sum_vars(&legs) - mode[LEG]);
                // Rule 6: arm connection ⇒ unit in arm or add-arm mode.
                for c in self.box_conns(t, |c| c.unit == l && c.kind == Arm) {
                    self.m.le(c - mode[ARM] - mode[ADD_ARM]);
                }
                // Mounted mode ⇔ exactly one mount connection (its other end
                // holds nothing: walls need arm mode, chains arm/leg modes).
                if let Some(mounted) = self.v.unit_mode_var(l, t, UnitMode::Mounted) {
                    let mounts = self.box_conns(t, |c| c.unit == l && c.kind == Mount);
                    self.m.eq(sum_vars(&mounts) - mounted);
                }
                // Rule 7: arm mode ⇒ exactly one wall/ground anchor (rule 8 below
                // makes wall latches imply arm mode).
                let walls: Vec<Var> = self.v.wall[t]
                    .iter()
                    .filter(|c| c.0 == l)
                    .map(|c| c.3)
                    .collect();
                self.m.eq(sum_vars(&walls) - mode[ARM]);
                // Rule 8 (with z_L,2[l,t], the paper prints [1,t]).
                for &w in &walls {
                    self.m.le(w - mode[ARM]);
                }
                // Rule 9: add-arm ⇒ attached to exactly one leader; likewise add-leg.
                let into_arm = self.chain_vars(t, |c| c.follower == l && c.kind == Arm);
                self.m.eq(sum_vars(&into_arm) - mode[ADD_ARM]);
                let into_leg = self.chain_vars(t, |c| c.follower == l && c.kind == Leg);
                self.m.eq(sum_vars(&into_leg) - mode[ADD_LEG]);
                // Rule 11: a leader of an add-arm holds no box.
                let out_arm = self.chain_vars(t, |c| c.leader == l && c.kind == Arm);
                let arm_box = self.box_conns(t, |c| c.unit == l && c.kind == Arm);
                self.m.le(sum_vars(&out_arm) + sum_vars(&arm_box) - 1.0);
                // An add-leg stands on its free end (or carries a further add-leg).
                let out_leg = self.chain_vars(t, |c| c.leader == l && c.kind == Leg);
                let gc = self.v.ground_contact[l][t];
                self.m
                    .le(mode[ADD_LEG] - gc[0] - gc[1] - sum_vars(&out_leg));
                // A free (wheeled) unit has its base on the floor (paper: δ_Lg[j=0]).
                self.m.le(mode[0] - gc[0]);
                // A floor contact needs a free end.
                for e in End::BOTH {
                    let c = self.end_connections(t, l, e);
                    self.m.le(sum_vars(&c) + gc[e.index()] - 1.0);
                }
            }
            // Rule 10: chain ⇒ leader in arm/add-arm (leg/add-leg), follower add-arm (add-leg).
            let chains = self.v.chains[t].clone();
            for (c, var) in chains {
                let lead = self.v.unit_mode[c.leader][t].clone();
                let fol = self.v.unit_mode[c.follower][t].clone();
                match c.kind {
                    Arm => {
                        self.m.le(var - lead[ARM] - lead[ADD_ARM]);
                        self.m.le(var - fol[ADD_ARM]);
                    }
                    Leg => {
                        self.m.le(var - lead[LEG] - lead[ADD_LEG]);
                        self.m.le(var - fol[ADD_LEG]);
                    }
                    // Chains are arm or leg chains only ([`Builder::variables`]).
                    Mount => {}
                }
                let n = l_n as f64;
                // depth[follower] ≥ depth[leader] + 1 when chained.
                self.m.ge(depth[c.follower][t] - depth[c.leader][t] - 1.0
                    + (n + 1.0) * (1.0 - Expr::from(var)));
            }
            for w in 0..self.s.anchors.len() {
                let users: Vec<Var> = self.v.wall[t]
                    .iter()
                    .filter(|c| c.2 == w)
                    .map(|c| c.3)
                    .collect();
                self.m.le(sum_vars(&users) - 1.0);
            }
            for b in 0..b_n {
                let mode = self.v.box_mode[b][t];
                for face in 0..BOX_FACES {
                    // At most one unit per anchor.
                    let users = self.box_conns(t, |c| c.box_index == b && c.face == face);
                    self.m.le(sum_vars(&users) - 1.0);
                    // Rule 1: quadruped ⇒ every anchor holds a leg.
                    let legs =
                        self.box_conns(t, |c| c.box_index == b && c.face == face && c.kind == Leg);
                    self.m.ge(sum_vars(&legs) - mode[QUAD]);
                    // The knot where a carried box becomes stable or free
                    // may keep its latches closed (they carry no force):
                    // the force of the knot before acts over its whole
                    // step, so its contact lasts until this knot.
                    let released = Expr::from(mode[STABLE]) + mode[FREE];
                    let before = (t > 0).then(|| self.v.box_mode[b][t - 1]);
                    // Rule 2: a leg on the box ⇒ quadruped (or just released
                    // by one).
                    for &lg in &legs {
                        match before {
                            Some(prev) => {
                                self.m.le(lg - mode[QUAD] - released.clone());
                                self.m.le(lg - mode[QUAD] - prev[QUAD]);
                            }
                            None => self.m.le(lg - mode[QUAD]),
                        }
                    }
                    // Rule 12: stable or free ⇒ no arm or leg on the anchor,
                    // but at the knot of a release.
                    let held = self.box_conns(t, |c| {
                        c.box_index == b && c.face == face && c.kind.carries_force()
                    });
                    let mut rule12 = sum_vars(&held) + released.clone() - 1.0;
                    if let Some(prev) = before {
                        rule12 -= Expr::from(prev[MANIP]) + prev[QUAD];
                    }
                    self.m.le(rule12);
                    // … and a mount only while the box is stable.
                    let mounts = self
                        .box_conns(t, |c| c.box_index == b && c.face == face && c.kind == Mount);
                    if !mounts.is_empty() {
                        self.m.le(sum_vars(&mounts) - mode[STABLE]);
                    }
                }
                // Rule 5: manipulated ⇒ at least one arm connection.
                let arms = self.box_conns(t, |c| c.box_index == b && c.kind == Arm);
                self.m.ge(sum_vars(&arms) - mode[MANIP]);
                // Arms hold a box only while it is manipulated (quadruped
                // anchors are full of legs), or at the knot it is released.
                let released = Expr::from(mode[STABLE]) + mode[FREE];
                for &a in &arms {
                    if t > 0 {
                        self.m.le(a - mode[MANIP] - released.clone());
                        self.m
                            .le(a - mode[MANIP] - self.v.box_mode[b][t - 1][MANIP]);
                    } else {
                        self.m.le(a - mode[MANIP]);
                    }
                }
            }
        }
    }

    /// Every box (all corners) in one region, every joint point in one region;
    /// stable boxes and ground contacts at the floor height of their region.
    fn regions(&mut self) {
        let (t_n, l_n, b_n) = (self.horizon, self.units(), self.boxes());
        let zspan = self.span()[2];
        for b in 0..b_n {
            let half = [
                self.s.boxes[b].size[0] / 2.0,
                self.s.boxes[b].size[1] / 2.0,
                self.s.boxes[b].size[2] / 2.0,
            ];
            for t in 0..t_n {
                let regs = self.v.box_region[b][t].clone();
                self.m.eq(sum_vars(&regs) - 1.0);
                let p = self.v.box_position[b][t];
                let stable = self.v.box_mode[b][t][0];
                for (r, &delta) in regs.iter().enumerate() {
                    self.inside_region(delta, r, half, 0.0, |n| dot_var(n, p));
                    match self.world.floors[r] {
                        Some(z) => {
                            // stable ∧ δ_r ⇒ bottom on the floor z.
                            let e = Expr::from(p[2]) - (z + half[2]);
                            let both = Expr::from(stable) + delta - 1.0;
                            implies_zero(&mut self.m, e, both, zspan + half[2]);
                        }
                        None => self.m.le(stable + delta - 1.0),
                    }
                }
            }
        }
        // The path between knots stays in free space. Under constant
        // acceleration the centre follows the quadratic Bézier curve with
        // control points p[t], p[t] + v[t]·Δt/2 and p[t+1], which lies in
        // their convex hull: all three, with the box's extent, in one region
        // per step. The middle point is the chord's midpoint plus
        // (v[t] − v⁻[t+1])·Δt/4 (by the trapezoid rule), so it leaves the
        // workspace by at most min(2·v_max, a_max·Δt)·Δt/4 per axis (its
        // big-M).
        let vmax = self.speed_bound();
        for b in 0..b_n {
            let half = [
                self.s.boxes[b].size[0] / 2.0,
                self.s.boxes[b].size[1] / 2.0,
                self.s.boxes[b].size[2] / 2.0,
            ];
            self.v.path_clearance.push(Vec::new());
            for t in 0..t_n.saturating_sub(1) {
                let dt = self.dt[t];
                let (p, q, v, arr) = (
                    self.v.box_position[b][t],
                    self.v.box_position[b][t + 1],
                    self.v.box_velocity[b][t],
                    self.v.box_arrival[b][t + 1],
                );
                let a_max = BOX_FACES as f64 * self.s.limits.force_max / self.s.boxes[b].mass
                    + self.s.limits.gravity;
                let slack = (2.0 * vmax).min(a_max * dt) * dt / 4.0;
                let regs: Vec<Var> = (0..self.world.regions.len())
                    .map(|_| self.m.binary())
                    .collect();
                self.m.eq(sum_vars(&regs) - 1.0);
                // A box not stable at knots t−1, t and t+1 keeps
                // PATH_CLEARANCE from the region's faces (but a ground
                // floor, `World::clearance_inset`): each facet moves in
                // by ‖n‖₁·c for a clearance c with c + short ≥
                // PATH_CLEARANCE·(1 − Σ z_stable over those knots). c is
                // held at 0 until `enable_path_clearance` frees it up to
                // PATH_CLEARANCE and costs the shortfall `short`.
                let clear = self.m.continuous(0.0, 0.0);
                let short = self.m.continuous(0.0, PATH_CLEARANCE);
                self.v.path_clearance[b].push((clear, short));
                let stable_near = sum_vars(
                    self.v.box_mode[b][t.saturating_sub(1)..=t + 1]
                        .iter()
                        .map(|m| &m[0]),
                );
                self.m
                    .ge(Expr::from(clear) + short - PATH_CLEARANCE * (1.0 - stable_near));
                let world = self.world;
                let gap = |r: usize, n: [f64; 3]| {
                    world
                        .clearance_inset(r, n)
                        .map_or_else(Expr::zero, |inset| inset * Expr::from(clear))
                };
                for (r, &delta) in regs.iter().enumerate() {
                    for point in [p, q] {
                        self.inside_region(delta, r, half, PATH_CLEARANCE, |n| {
                            dot_var(n, point) + gap(r, n)
                        });
                    }
                    self.inside_region(delta, r, half, slack + PATH_CLEARANCE, |n| {
                        0.5 * (dot_var(n, p) + dot_var(n, q))
                            + (dt / 4.0) * (dot_var(n, v) - dot_var(n, arr))
                            + gap(r, n)
                    });
                }
                self.v.box_path_region[b].push(regs);
            }
        }
        for l in 0..l_n {
            for t in 0..t_n {
                for j in 0..FRAMES {
                    let regs = self.v.point_region[l][t][j].clone();
                    self.m.eq(sum_vars(&regs) - 1.0);
                    let p = self.v.point[l][t][j];
                    for (r, &delta) in regs.iter().enumerate() {
                        self.inside_region(delta, r, [0.0; 3], 0.0, |n| dot_var(n, p));
                    }
                }
                for e in End::BOTH {
                    let contact = self.v.ground_contact[l][t][e.index()];
                    let j = e.frame();
                    let p = self.v.point[l][t][j];
                    let regs = self.v.point_region[l][t][j].clone();
                    for (r, &delta) in regs.iter().enumerate() {
                        match self.world.floors[r] {
                            Some(z) => {
                                let both = Expr::from(contact) + delta - 1.0;
                                implies_zero(&mut self.m, Expr::from(p[2]) - z, both, zspan);
                            }
                            None => self.m.le(contact + delta - 1.0),
                        }
                    }
                }
            }
        }
    }

    /// Boxes never overlap, at the knots or along their paths: for each pair
    /// and step one axis-aligned plane x_k = c (a continuous c) with every
    /// Bézier control point of one box's path (p[t], p[t] + v[t]·Δt/2,
    /// p[t+1]) on one side, the other's on the other, each by its half-size:
    /// σ·(P_k − c) ≥ h1_k and σ·(c − Q_k) ≥ h2_k for the chosen side
    /// (σ = ±1, six one-hot binaries per pair and step).
    fn box_separation(&mut self) {
        let (t_n, b_n) = (self.horizon, self.boxes());
        let span = self.span();
        let vmax = self.speed_bound();
        for b1 in 0..b_n {
            for b2 in b1 + 1..b_n {
                let mut per_step = Vec::new();
                for t in 0..t_n.saturating_sub(1) {
                    let dt = self.dt[t];
                    let side: [Var; 6] = std::array::from_fn(|_| self.m.binary());
                    self.m.eq(sum_vars(&side) - 1.0);
                    let (lo, hi) = self.world.bounds;
                    let c = [
                        self.m.continuous(lo[0], hi[0]),
                        self.m.continuous(lo[1], hi[1]),
                        self.m.continuous(lo[2], hi[2]),
                    ];
                    let points = |b: usize, k: usize| -> [Expr; 3] {
                        let (p, q, v) = (
                            self.v.box_position[b][t][k],
                            self.v.box_position[b][t + 1][k],
                            self.v.box_velocity[b][t][k],
                        );
                        [p.into(), q.into(), Expr::from(p) + (dt / 2.0) * v]
                    };
                    for k in 0..3 {
                        let (h1, h2) = (
                            self.s.boxes[b1].size[k] / 2.0,
                            self.s.boxes[b2].size[k] / 2.0,
                        );
                        let m = 2.0 * (span[k] + vmax * dt) + h1 + h2;
                        for (i, sign) in [1.0, -1.0].into_iter().enumerate() {
                            let on = Expr::from(side[2 * k + i]);
                            for p in points(b1, k) {
                                // σ(P_k − c) ≥ h1 when on.
                                implies_le(
                                    &mut self.m,
                                    h1 - sign * (p - Expr::from(c[k])),
                                    on.clone(),
                                    m,
                                );
                            }
                            for q in points(b2, k) {
                                implies_le(
                                    &mut self.m,
                                    h2 - sign * (Expr::from(c[k]) - q),
                                    on.clone(),
                                    m,
                                );
                            }
                        }
                    }
                    per_step.push(side);
                }
                self.v.box_pair_side.push(((b1, b2), per_step));
            }
        }
    }

    /// Valid relaxations of the NLP kinematics: ‖p[j+1] − p[j]‖ ≤ ℓ_j (13
    /// directions, outer), point speeds between knots, ground speed of free
    /// units; and one exact part, the collinear end links of twist end joints.
    fn kinematic_relaxations(&mut self) {
        let (t_n, l_n) = (self.horizon, self.units());
        let lengths = self.s.robot.link_lengths.clone();
        let vp = self.s.limits.point_speed;
        let vg = self.s.limits.ground_speed;
        let span = self.span();
        // Ends whose twist joint (at the end's inner frame) turns the end
        // link's neighbour about their common axis: the two links stay
        // collinear, so the frame between them is the fixed-ratio point of
        // the two beside it.
        let collinear: Vec<[usize; 3]> = End::BOTH
            .into_iter()
            .filter(|e| crate::model::joint_is_twist(&self.s.robot, e.inner_frame()))
            .map(|e| {
                let (end, inner) = (e.frame(), e.inner_frame());
                [end, inner, 2 * inner - end]
            })
            .collect();
        for l in 0..l_n {
            for t in 0..t_n {
                for &[end, inner, next] in &collinear {
                    // p_inner = (ℓ_next·p_end + ℓ_end·p_next) / (ℓ_end + ℓ_next).
                    let (len_end, len_next) = (lengths[end.min(inner)], lengths[inner.min(next)]);
                    let p = &self.v.point[l][t];
                    for k in 0..3 {
                        let e = len_next * Expr::from(p[end][k]) + len_end * Expr::from(p[next][k])
                            - (len_end + len_next) * Expr::from(p[inner][k]);
                        self.m.eq(e);
                    }
                }
                for (j, &len) in lengths.iter().enumerate().take(LINKS) {
                    let (a, b) = (self.v.point[l][t][j], self.v.point[l][t][j + 1]);
                    for d in directions() {
                        let e = dot_var(*d, b) - dot_var(*d, a);
                        self.m.range(e, -len, len);
                    }
                }
                // Reach between the ends of the chain and between the inner
                // frames of the end links, restricted to the inner polytope of
                // the ball of the chain length: MIP positions then stay inside
                // the true reach instead of exploiting the outer relaxation.
                let inner = inner_scale();
                let spans = [(0, FRAMES - 1), (1, FRAMES - 2)];
                for (i, j) in spans {
                    let reach: f64 = lengths[i..j].iter().sum();
                    let (a, b) = (self.v.point[l][t][i], self.v.point[l][t][j]);
                    for d in directions() {
                        let e = dot_var(*d, b) - dot_var(*d, a);
                        self.m.range(e, -inner * reach, inner * reach);
                    }
                }
                if t + 1 < t_n {
                    let step = self.dt[t];
                    // Speeds use the inner polytope: a MIP motion then also
                    // meets the exact (Euclidean) limits that polish enforces.
                    // Rows that the workspace bounds already imply are left out.
                    for j in 0..FRAMES {
                        let (a, b) = (self.v.point[l][t][j], self.v.point[l][t + 1][j]);
                        for d in directions() {
                            let reach: f64 = (0..3).map(|k| d[k].abs() * span[k]).sum();
                            if inner * vp * step >= reach {
                                continue;
                            }
                            let e = dot_var(*d, b) - dot_var(*d, a);
                            self.m.range(e, -inner * vp * step, inner * vp * step);
                        }
                    }
                    // Free at t and t+1 ⇒ base moves at most ground_speed·Δt.
                    let (f0, f1) = (self.v.unit_mode[l][t][0], self.v.unit_mode[l][t + 1][0]);
                    let (a, b) = (self.v.point[l][t][0], self.v.point[l][t + 1][0]);
                    let mm = span[0].max(span[1]).max(span[2]) * 2.0;
                    for d in directions() {
                        let both = Expr::from(f0) + f1 - 1.0;
                        let e = dot_var(*d, b) - dot_var(*d, a);
                        implies_le(&mut self.m, e.clone() - inner * vg * step, both.clone(), mm);
                        implies_le(&mut self.m, -e - inner * vg * step, both, mm);
                    }
                }
            }
        }
    }

    /// Latching: a latched end sits on its anchor and its end link points out
    /// of it. An end holds at most one connection, so the rows are aggregated
    /// per end and target class: p_end = Σ_w z_W,w·a_w when Σ_w z_W,w = 1
    /// (walls), p_end = p_B + Σ_s z_S,s·o_s when Σ_s z_S,s = 1 (box b), and
    /// one set of rows per pair of unit ends for chains (either direction,
    /// arm or leg). A unit latched to a box face keeps its other end on the
    /// face's outer side.
    fn latching(&mut self) {
        let (t_n, l_n, b_n) = (self.horizon, self.units(), self.boxes());
        let lengths = self.s.robot.link_lengths.clone();
        let mm = self.big_m();
        for t in 0..t_n {
            for l in 0..l_n {
                for e in End::BOTH {
                    let p_end = self.v.point[l][t][e.frame()];
                    let p_in = self.v.point[l][t][e.inner_frame()];
                    let len = lengths[e.link()];
                    // Wall / ground anchors.
                    let walls: Vec<(usize, Var)> = self.v.wall[t]
                        .iter()
                        .filter(|c| c.0 == l && c.1 == e)
                        .map(|c| (c.2, c.3))
                        .collect();
                    if !walls.is_empty() {
                        let active = Expr::sum(walls.iter().map(|&(_, v)| (v, 1.0)));
                        for k in 0..3 {
                            let mut at = Expr::from(p_end[k]);
                            let mut inward = Expr::from(p_in[k]);
                            for &(w, var) in &walls {
                                let a = &self.s.anchors[w];
                                at -= a.position[k] * Expr::from(var);
                                inward -= (a.position[k] + len * a.normal[k]) * Expr::from(var);
                            }
                            implies_zero(&mut self.m, at, active.clone(), mm);
                            implies_zero(&mut self.m, inward, active.clone(), mm);
                        }
                    }
                    // Box faces, per box.
                    for b in 0..b_n {
                        let conns: Vec<(usize, Var)> = self.v.box_anchor[t]
                            .iter()
                            .filter(|c| c.unit == l && c.end == e && c.box_index == b)
                            .map(|c| (c.face, c.var))
                            .collect();
                        if conns.is_empty() {
                            continue;
                        }
                        let size = self.s.boxes[b].size;
                        let mm = mm + size.iter().cloned().fold(0.0, f64::max);
                        let pb = self.v.box_position[b][t];
                        let active = Expr::sum(conns.iter().map(|&(_, v)| (v, 1.0)));
                        for k in 0..3 {
                            let mut at = Expr::from(p_end[k]) - pb[k];
                            let mut inward = Expr::from(p_in[k]) - pb[k];
                            for &(face, var) in &conns {
                                let o = face_offset(size, face);
                                let n = FACE_NORMALS[face];
                                at -= o[k] * Expr::from(var);
                                inward -= (o[k] + len * n[k]) * Expr::from(var);
                            }
                            implies_zero(&mut self.m, at, active.clone(), mm);
                            implies_zero(&mut self.m, inward, active.clone(), mm);
                        }
                        // The unit's other end stays on the outer side of
                        // the face it is latched to: n_s·(p_other − p_B) ≥
                        // n_s·o_s, one row of the NLP's (linear) unit–box
                        // separation of a latched pair. Without it the MIP
                        // routes a chain from one wall round the box to the
                        // far face, which no NLP can untangle. (With a row
                        // for every frame, seven per binary, wide-truck's
                        // first window found no solution in 120 s, beside a
                        // second run; with this one row, 79 s alone.)
                        let other = self.v.point[l][t][e.other().frame()];
                        for &(face, var) in &conns {
                            let n = FACE_NORMALS[face];
                            let outer = crate::model::dot(n, face_offset(size, face));
                            let depth = outer - (dot_var(n, other) - dot_var(n, pb));
                            implies_le(&mut self.m, depth, Expr::from(var), mm);
                        }
                    }
                }
            }
            // Chains: the two ends coincide, and the two end links are
            // collinear and point away from each other.
            let mut pairs: std::collections::BTreeMap<(usize, usize, usize, usize), Vec<Var>> =
                Default::default();
            for (c, var) in &self.v.chains[t] {
                let a = (c.leader, c.leader_end.index());
                let b = (c.follower, c.follower_end.index());
                let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                pairs
                    .entry((lo.0, lo.1, hi.0, hi.1))
                    .or_default()
                    .push(*var);
            }
            for ((la, ea, lb, eb), vars) in pairs {
                let (ea, eb) = (End::BOTH[ea], End::BOTH[eb]);
                let a_end = self.v.point[la][t][ea.frame()];
                let a_in = self.v.point[la][t][ea.inner_frame()];
                let b_end = self.v.point[lb][t][eb.frame()];
                let b_in = self.v.point[lb][t][eb.inner_frame()];
                let ratio = lengths[eb.link()] / lengths[ea.link()];
                let active = sum_vars(&vars);
                for k in 0..3 {
                    implies_zero(&mut self.m, a_end[k] - b_end[k], active.clone(), mm);
                    let e = (b_in[k] - b_end[k]) + ratio * (a_in[k] - a_end[k]);
                    implies_zero(&mut self.m, e, active.clone(), mm);
                }
            }
        }
    }

    /// Force shutdown, polyhedral force / moment limits, friction pyramids of
    /// legs, box dynamics with explicit integration, and the linear moment
    /// balance of manipulated boxes.
    fn forces_and_dynamics(&mut self) {
        let (t_n, l_n, b_n) = (self.horizon, self.units(), self.boxes());
        let fmax = self.s.limits.force_max;
        let tmax = self.s.limits.latch_moment_max;
        let mu = self.s.limits.friction;
        // A leg's inner friction pyramid |f_x|, |f_y| ≤ c·f_z and its cap's slope.
        let c = mu / 2f64.sqrt();
        let alpha = leg_cap_slope(c);
        let g = self.s.limits.gravity;
        let inner = inner_scale();
        let vmax = self.speed_bound();
        for b in 0..b_n {
            let mass = self.s.boxes[b].mass;
            let size = self.s.boxes[b].size;
            let legs_stand = l_n >= BOX_FACES
                && self
                    .s
                    .forbidding_throughout(b, BoxMode::QuadrupedBody)
                    .is_none();
            for t in 0..t_n {
                let mode = self.v.box_mode[b][t];
                let mut total = [Expr::zero(), Expr::zero(), Expr::zero()];
                let mut moment = [Expr::zero(), Expr::zero(), Expr::zero()];
                for face in 0..BOX_FACES {
                    let o = face_offset(size, face);
                    let tau = self.v.latch_moment[b][face][t];
                    let (loaded, arms_here) = self.loaded_latches(b, face, t);
                    for d in directions() {
                        let e = dot_var(*d, tau);
                        let lim = tmax * inner;
                        self.m.le(e.clone() - lim * sum_vars(&arms_here));
                        self.m.le(-e - lim * sum_vars(&arms_here));
                    }
                    for k in 0..3 {
                        moment[k] += Expr::from(tau[k]);
                    }
                    let f = self.v.force[b][face][t];
                    let legs = self.box_conns(t, |c| {
                        c.box_index == b && c.face == face && c.kind == ContactKind::Leg
                    });
                    // Shutdown (no loaded latch, no force) and polyhedral
                    // inner ‖f‖ ≤ f_max; where legs can stand (a quadruped
                    // has a leg on every side face, so four units, and no
                    // rule forbids it), a loaded leg gets the outer polytope
                    // here, as its cap below keeps it inside the ball.
                    let bound = if legs_stand {
                        let loaded_legs = loaded.iter().filter(|y| !arms_here.contains(y));
                        fmax * inner * sum_vars(&arms_here) + fmax * sum_vars(loaded_legs)
                    } else {
                        fmax * inner * sum_vars(&loaded)
                    };
                    for d in directions() {
                        let e = dot_var(*d, f);
                        self.m.le(e.clone() - bound.clone());
                        self.m.le(-e - bound.clone());
                    }
                    // A leg pushes only while its foot stands on a floor (or on
                    // an add-leg): f_z ≤ f_max·(1 − leg[l,s] + support[l]).
                    for l in 0..l_n {
                        let leg = self.box_conns(t, |c| {
                            c.box_index == b
                                && c.face == face
                                && c.unit == l
                                && c.kind == ContactKind::Leg
                        });
                        let gc = self.v.ground_contact[l][t];
                        let out_leg =
                            self.chain_vars(t, |c| c.leader == l && c.kind == ContactKind::Leg);
                        let support = Expr::from(gc[0]) + gc[1] + sum_vars(&out_leg);
                        self.m
                            .le(Expr::from(f[2]) - fmax * (1.0 - sum_vars(&leg) + support));
                    }
                    // Friction pyramid of a leg (4 facets, inner: |f_x|,|f_y| ≤ μ/√2·f_z).
                    let is_leg = sum_vars(&legs);
                    let mm = fmax * (1.0 + c);
                    implies_le(&mut self.m, -Expr::from(f[2]), is_leg.clone(), mm);
                    for k in 0..2 {
                        implies_le(&mut self.m, f[k] - c * f[2], is_leg.clone(), mm);
                        implies_le(
                            &mut self.m,
                            -Expr::from(f[k]) - c * f[2],
                            is_leg.clone(),
                            mm,
                        );
                    }
                    // The pyramid's cap: f_z + α·(±f_x ± f_y) ≤ f_max, inside
                    // the ball ‖f‖ ≤ f_max and touching it at the vertical, so
                    // a leg pushes up with the whole f_max (the inner
                    // polytope alone allows only inner·f_max).
                    if legs_stand {
                        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                            implies_le(
                                &mut self.m,
                                f[2] + alpha * sx * f[0] + alpha * sy * f[1] - fmax,
                                is_leg.clone(),
                                fmax * (1.0 + 2.0 * alpha),
                            );
                        }
                    }
                    for k in 0..3 {
                        total[k] += Expr::from(f[k]);
                    }
                    // o × f (linear: o is constant).
                    moment[0] += o[1] * f[2] - o[2] * f[1];
                    moment[1] += o[2] * f[0] - o[0] * f[2];
                    moment[2] += o[0] * f[1] - o[1] * f[0];
                }
                // Moment balance of a manipulated box: Σ o×f + Σ τ = 0.
                let mmom = 2.0
                    * (BOX_FACES as f64)
                    * (fmax * size.iter().cloned().fold(0.0, f64::max) + tmax);
                for k in 0..3 {
                    implies_zero(&mut self.m, moment[k].clone(), mode[2].into(), mmom);
                }
                // Stable ⇒ at rest.
                let vel = self.v.box_velocity[b][t];
                for k in 0..3 {
                    implies_zero(&mut self.m, vel[k].into(), mode[0].into(), vmax);
                }
                // ‖v[t]‖ ≤ v_box and ‖v⁻[t]‖ ≤ v_box (inner polytope, so the
                // MIP's boxes also meet the exact limit the checker applies).
                if let Some(vb) = self.s.limits.box_speed {
                    let arr_now = self.v.box_arrival[b][t];
                    for d in directions() {
                        self.m.range(dot_var(*d, vel), -inner * vb, inner * vb);
                        if t > 0 {
                            self.m.range(dot_var(*d, arr_now), -inner * vb, inner * vb);
                        }
                    }
                }
                if t + 1 < t_n {
                    let dt = self.dt[t];
                    let arr = self.v.box_arrival[b][t + 1];
                    let p0 = self.v.box_position[b][t];
                    let p1 = self.v.box_position[b][t + 1];
                    let v1 = self.v.box_velocity[b][t + 1];
                    for k in 0..3 {
                        // m (v⁻[t+1] − v[t]) / Δt = Σ f − m g (1 − z_stable).
                        let mut e = Expr::from(arr[k]) - vel[k] - (dt / mass) * total[k].clone();
                        if k == 2 {
                            e += g * dt * (1.0 - Expr::from(mode[0]));
                        }
                        self.m.eq(e);
                        // p[t+1] = p[t] + ½ (v[t] + v⁻[t+1]) Δt.
                        self.m.eq(p1[k] - p0[k] - (0.5 * dt) * (vel[k] + arr[k]));
                        // v[t+1] = v⁻[t+1] unless the box lands (stable at t+1).
                        let stable_next = self.v.box_mode[b][t + 1][0];
                        implies_zero(
                            &mut self.m,
                            v1[k] - arr[k],
                            1.0 - Expr::from(stable_next),
                            2.0 * vmax,
                        );
                    }
                    // A landing (stable at t+1) is stopped by the floor's
                    // impulse with no restitution and no slip: v⁻_z ≤ 0 and
                    // v⁻ in the friction cone of c = margin·μ, as its inner
                    // octagon: n_i·v⁻_xy ≤ c·cos(π/8)·(−v⁻_z) with
                    // n_i = (cos θ_i, sin θ_i), θ_i = (2i + 1)·π/8.
                    let landed = Expr::from(self.v.box_mode[b][t + 1][0]);
                    let c = LANDING_MARGIN * mu;
                    let apothem = c * (std::f64::consts::PI / 8.0).cos();
                    implies_le(&mut self.m, arr[2].into(), landed.clone(), vmax);
                    for i in 0..8 {
                        let theta = (2 * i + 1) as f64 * std::f64::consts::PI / 8.0;
                        implies_le(
                            &mut self.m,
                            theta.cos() * arr[0]
                                + theta.sin() * Expr::from(arr[1])
                                + apothem * arr[2],
                            landed.clone(),
                            vmax * (1.0 + c),
                        );
                    }
                } else {
                    // The plan ends at rest: every box still, and one that is
                    // not on a floor held in static equilibrium, Σ f = m g ẑ
                    // (its moment balance holds by the rows above).
                    for k in 0..3 {
                        self.m.fix(vel[k], 0.0);
                        let mut e = total[k].clone();
                        if k == 2 {
                            e -= mass * g * (1.0 - Expr::from(mode[0]));
                        }
                        self.m.eq(e);
                    }
                }
            }
        }
    }

    /// The latches on face `face` of box `b` that carry its force at knot t,
    /// all kinds and then the arms: one continuous y ∈ [0, 1] per arm or leg
    /// latch c, y ≤ c[t]. A force at t acts over the step [t, t+1], so its
    /// latch is closed at t+1 too: y ≤ Σ (the same unit end on the same face
    /// at t+1); and a stable or free box takes no force: Σ y ≤ z_manip +
    /// z_quad. At the last knot there is no step after.
    fn loaded_latches(&mut self, b: usize, face: usize, t: usize) -> (Vec<Var>, Vec<Var>) {
        let latches: Vec<BoxAnchorVar> = self.v.box_anchor[t]
            .iter()
            .filter(|c| c.box_index == b && c.face == face && c.kind.carries_force())
            .copied()
            .collect();
        let next = self.v.box_anchor.get(t + 1).cloned();
        let (mut all, mut arms) = (Vec::new(), Vec::new());
        for c in latches {
            let y = self.m.continuous(0.0, 1.0);
            self.m.le(y - c.var);
            if let Some(next) = &next {
                let kept: Vec<Var> = next
                    .iter()
                    .filter(|n| {
                        (n.unit, n.end, n.box_index, n.face) == (c.unit, c.end, b, face)
                            && n.kind.carries_force()
                    })
                    .map(|n| n.var)
                    .collect();
                self.m.le(y - sum_vars(&kept));
            }
            all.push(y);
            if c.kind == ContactKind::Arm {
                arms.push(y);
            }
        }
        let mode = self.v.box_mode[b][t];
        self.m.le(sum_vars(&all) - mode[2] - mode[3]);
        (all, arms)
    }

    /// Continuity: a connection made at t is kept for n knots (or to the end).
    /// A mount may become the arm of the same latch (unit end on box face)
    /// at any knot: its series is mount + that arm binary.
    fn continuity(&mut self) {
        let n = self.s.limits.continuity;
        let t_n = self.horizon;
        if n <= 1 {
            return;
        }
        let series: Vec<Vec<Expr>> = {
            let mut s = Vec::new();
            let count_w = self.v.wall[0].len();
            for i in 0..count_w {
                s.push((0..t_n).map(|t| self.v.wall[t][i].3.into()).collect());
            }
            for i in 0..self.v.box_anchor[0].len() {
                s.push(
                    (0..t_n)
                        .map(|t| {
                            let c = self.v.box_anchor[t][i];
                            let mut e = Expr::from(c.var);
                            if c.kind == ContactKind::Mount {
                                for v in self.box_conns(t, |a| {
                                    a.kind == ContactKind::Arm
                                        && (a.unit, a.end, a.box_index, a.face)
                                            == (c.unit, c.end, c.box_index, c.face)
                                }) {
                                    e += Expr::from(v);
                                }
                            }
                            e
                        })
                        .collect(),
                );
            }
            for i in 0..self.v.chains[0].len() {
                s.push((0..t_n).map(|t| self.v.chains[t][i].1.into()).collect());
            }
            s
        };
        for c in series {
            for t in 0..t_n {
                for k in 1..n {
                    if t + k >= t_n {
                        break;
                    }
                    // c[t+k] ≥ c[t] − c[t−1]
                    let mut e = c[t + k].clone() - c[t].clone();
                    if t > 0 {
                        e += c[t - 1].clone();
                    }
                    self.m.ge(e);
                }
            }
        }
    }

    /// Start state (boxes stable at their start, units free in the start
    /// region) and the goal (constraint and L1 distance cost).
    fn initial_and_goal(&mut self) {
        let (t_n, l_n, b_n) = (self.horizon, self.units(), self.boxes());
        for b in 0..b_n {
            let spec = &self.s.boxes[b];
            let p = self.v.box_position[b][0];
            for k in 0..3 {
                self.m.fix(p[k], spec.start[k]);
                self.m.fix(self.v.box_velocity[b][0][k], 0.0);
                self.m.fix(self.v.box_arrival[b][0][k], 0.0);
            }
            self.m.fix(self.v.box_mode[b][0][0], 1.0);
            let goal = &self.world.goals[b];
            let half = [spec.size[0] / 2.0, spec.size[1] / 2.0, spec.size[2] / 2.0];
            let last = self.v.box_position[b][t_n - 1];
            if spec.goal.required {
                for f in goal.shrunk_facets(half) {
                    self.m.le(dot_var(f.normal, last) - f.offset);
                }
            }
            if spec.goal.mode == GoalMode::Stable {
                self.m.fix(self.v.box_mode[b][t_n - 1][0], 1.0);
            }
            let centre = goal.centroid();
            let w = self.s.objective.goal_distance;
            for k in 0..3 {
                let d = self.m.continuous(0.0, f64::INFINITY);
                self.m.ge(d - last[k] + centre[k]);
                self.m.ge(d + last[k] - centre[k]);
                self.m.minimize(w * d);
            }
            // Small effort term on forces (L1, scaled by 1/f_max).
            let we = self.s.objective.force_effort / self.s.limits.force_max;
            if we > 0.0 {
                for face in 0..BOX_FACES {
                    for t in 0..t_n {
                        let f = self.v.force[b][face][t];
                        for k in 0..3 {
                            let a = self.m.continuous(0.0, f64::INFINITY);
                            self.m.ge(a - f[k]);
                            self.m.ge(a + f[k]);
                            self.m.minimize(we * a);
                        }
                    }
                }
            }
        }
        let start = self.world.start_region.clone();
        for l in 0..l_n {
            self.m.fix(self.v.unit_mode[l][0][0], 1.0);
            for j in 0..FRAMES {
                let p = self.v.point[l][0][j];
                for f in &start.facets {
                    self.m.le(dot_var(f.normal, p) - f.offset);
                }
            }
        }
    }
}
