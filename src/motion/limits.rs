//! Joint-level limits of a plan: joint speeds between knots and static
//! joint torques at each knot.
//!
//! **Speed.** ω_k[t] = |θ_k[t+1] − θ_k[t]| / Δt[t] from the unwrapped
//! [`UnitMotion`] angles, against `robot.joint_speed`.
//!
//! **Torque.** τ_k = |a_k · M_k|: the moment about joint k's world axis a_k
//! (x_k for a twist, z_k for a bend) at the joint point p_k of every load on
//! the part of the structure beyond the joint, seen from the unit's
//! *supported end*, M_k = Σ (c − p_k) × F + Σ M. The loads are gravity of
//! each link (m_j at the link's midpoint, [`Robot::link_mass`]), the
//! reaction of every box contact (−f and −τ_latch of the plan's
//! ContactForce, at the latched end) and everything hanging from the
//! unit's far end (add-arm / add-leg units, with their own links and box
//! contacts). Link inertia is ignored (static torque). The supported end
//! is, in this order: an end latched to a wall or ground anchor; an end in
//! `ground_contact` (a free unit's base, a leg's foot); an end latched to a
//! unit that is itself supported (chains, searched from the anchored units
//! outwards); an end latched to a box (the unit hangs from it); the base.

use crate::check::v3::{add, cross, dot, neg, scale, sub, V3};
use crate::formulation::{self, Target};
pub use crate::formulation::{Support, SupportKind};
use crate::model::{End, FRAMES, LINKS};
use crate::output::plan::{Step, UnitState};
use crate::scenario::Robot;

use super::joint_angles::{check_robot_shape, joint_axis, UnitMotion, JOINTS};
use super::rotation::axis_of;

/// The supported end of every unit at a knot (rules in the module doc).
pub fn supports(step: &Step) -> Vec<Support> {
    formulation::supports(
        step.units.len(),
        |l, e| step.units[l].connection(e).copied(),
        |l| step.units[l].ground_contact.first().map(|e| End::from(*e)),
    )
}

/// A load on a unit: force F (N) at point c (m) and a free moment M (N·m).
#[derive(Debug, Clone, Copy)]
struct Load {
    point: V3,
    force: V3,
    moment: V3,
}

/// What the torque of a knot is computed from.
struct Statics<'a> {
    robot: &'a Robot,
    gravity: f64,
    step: &'a Step,
    supports: Vec<Support>,
}

impl Statics<'_> {
    /// Appends the loads on unit `l` beyond its joint `k` (its links there
    /// and its far end) and on every unit hanging from that far end; `k = 0`
    /// takes the whole unit.
    fn loads_beyond(&self, l: usize, k: usize, depth: usize, out: &mut Vec<Load>) {
        let (Some(unit), Some(s)) = (self.step.units.get(l), self.supports.get(l)) else {
            return;
        };
        if unit.frames.len() != FRAMES || depth > self.step.units.len() {
            return;
        }
        let p = |j: usize| unit.frames[j].position;
        let links = match (k, s.end) {
            (0, _) => 0..LINKS,
            (_, End::Base) => k..LINKS,
            (_, End::Tip) => 0..k,
        };
        for j in links {
            out.push(Load {
                point: scale(add(p(j), p(j + 1)), 0.5),
                force: [0.0, 0.0, -self.robot.link_mass(j) * self.gravity],
                moment: [0.0; 3],
            });
        }
        let far = s.end.other();
        match unit.connection(far) {
            Some(Target::BoxAnchor {
                box_index, face, ..
            }) => {
                for f in self
                    .step
                    .forces
                    .iter()
                    .filter(|f| f.unit == l && f.box_index == *box_index && f.face == *face)
                {
                    out.push(Load {
                        point: p(far.frame()),
                        force: neg(f.force),
                        moment: neg(f.latch_moment.unwrap_or([0.0; 3])),
                    });
                }
            }
            Some(Target::Unit { unit: child, .. })
                if self.supports.get(*child).map(|c| c.kind) == Some(SupportKind::Unit(l)) =>
            {
                self.loads_beyond(*child, 0, depth + 1, out);
            }
            _ => {}
        }
    }
}

/// τ_k = |a_k · M_k| of the six joints of every unit at a knot, N·m, in
/// unit order (see the module doc); zeros for a malformed unit, and for
/// every unit of a malformed robot ([`check_robot_shape`]).
pub fn joint_torques(robot: &Robot, gravity: f64, step: &Step) -> Vec<[f64; JOINTS]> {
    if check_robot_shape(robot).is_err() {
        return vec![[0.0; JOINTS]; step.units.len()];
    }
    let statics = Statics {
        robot,
        gravity,
        step,
        supports: supports(step),
    };
    let unit_torques = |(l, unit): (usize, &UnitState)| {
        let mut tau = [0.0; JOINTS];
        if unit.frames.len() != FRAMES {
            return tau;
        }
        for k in 1..=JOINTS {
            let mut loads = Vec::new();
            statics.loads_beyond(l, k, 0, &mut loads);
            let pk = unit.frames[k].position;
            let m = loads.iter().fold([0.0; 3], |m, ld| {
                add(add(m, cross(sub(ld.point, pk), ld.force)), ld.moment)
            });
            let a = axis_of(&unit.frames[k].rotation, joint_axis(robot, k));
            tau[k - 1] = dot(a, m).abs();
        }
        tau
    };
    step.units.iter().enumerate().map(unit_torques).collect()
}

/// ω_k[t] = |θ_k[t+1] − θ_k[t]| / Δt[t], rad/s, one entry per step t → t+1.
pub fn joint_speeds(motion: &UnitMotion) -> Vec<[f64; JOINTS]> {
    motion
        .angles
        .windows(2)
        .zip(motion.times.windows(2))
        .map(|(a, t)| std::array::from_fn(|k| (a[1][k] - a[0][k]).abs() / (t[1] - t[0])))
        .collect()
}
