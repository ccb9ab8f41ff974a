//! The two halves of the MINLP. [`mip`] holds the logic rules, contacts, box
//! dynamics and environment regions; [`nlp`] holds the rotation-matrix
//! kinematics, latching, separating planes and moment balance. They share the
//! mode vocabulary defined here and meet in the consensus variables.

pub mod directions;
pub mod mip;
pub mod nlp;

use serde::{Deserialize, Serialize};

use crate::model::End;

/// Mode of a box (z_B,i in the paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoxMode {
    /// z_B,1: resting on a floor, gravity compensated by the ground.
    Stable,
    /// z_B,2: in the air under gravity only.
    Free,
    /// z_B,3: held by at least one arm.
    Manipulated,
    /// z_B,4: body of a quadruped, all four anchors hold legs.
    QuadrupedBody,
}

impl BoxMode {
    /// All box modes in the paper's order.
    pub const ALL: [BoxMode; 4] = [
        BoxMode::Stable,
        BoxMode::Free,
        BoxMode::Manipulated,
        BoxMode::QuadrupedBody,
    ];

    /// Position in [`BoxMode::ALL`] (the MIP's one-hot index).
    pub fn index(self) -> usize {
        BoxMode::ALL.iter().position(|&m| m == self).unwrap_or(0)
    }

    /// Whether the box is carried (manipulated or a quadruped body): the
    /// only modes in which contact forces act on it.
    pub fn is_carried(self) -> bool {
        matches!(self, BoxMode::Manipulated | BoxMode::QuadrupedBody)
    }

    /// snake_case name (as in scenario files and plan.json).
    pub fn name(self) -> &'static str {
        match self {
            BoxMode::Stable => "stable",
            BoxMode::Free => "free",
            BoxMode::Manipulated => "manipulated",
            BoxMode::QuadrupedBody => "quadruped_body",
        }
    }
}

/// Mode of a unit (z_L,i in the paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnitMode {
    /// z_L,1: wheeled on the ground, base end on the floor.
    Free,
    /// z_L,2: latched to a wall/ground anchor, may hold a box.
    Arm,
    /// z_L,3: latched to the free end of an arm (or add-arm), extends it.
    AddArm,
    /// z_L,4: latched to a box anchor, foot on the ground.
    Leg,
    /// z_L,5: latched to the foot of a leg (or add-leg), extends it.
    AddLeg,
    /// Not in the paper (DESIGN.md, "Mounted mode"): latched by one end to
    /// a side face of a *stable* box, which serves as its base; the other
    /// end is free (it may be reaching for a wall anchor). Carries no force.
    Mounted,
}

impl UnitMode {
    /// All unit modes: the paper's order, then [`UnitMode::Mounted`].
    pub const ALL: [UnitMode; 6] = [
        UnitMode::Free,
        UnitMode::Arm,
        UnitMode::AddArm,
        UnitMode::Leg,
        UnitMode::AddLeg,
        UnitMode::Mounted,
    ];

    /// Position in [`UnitMode::ALL`] (the MIP's one-hot index).
    pub fn index(self) -> usize {
        UnitMode::ALL.iter().position(|&m| m == self).unwrap_or(0)
    }

    /// snake_case name (as in scenario files and plan.json).
    pub fn name(self) -> &'static str {
        match self {
            UnitMode::Free => "free",
            UnitMode::Arm => "arm",
            UnitMode::AddArm => "add_arm",
            UnitMode::Leg => "leg",
            UnitMode::AddLeg => "add_leg",
            UnitMode::Mounted => "mounted",
        }
    }
}

/// Whether a box-anchor connection carries an arm or a leg (z_S,2 / z_S,3),
/// or mounts a unit on a stable box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// The unit holds the box as (part of) an arm.
    Arm,
    /// The unit carries the box as a leg.
    Leg,
    /// The unit uses the (stable) box as its base: no force, no moment.
    Mount,
}

impl ContactKind {
    /// snake_case name (as in scenario files and plan.json).
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::Arm => "arm",
            ContactKind::Leg => "leg",
            ContactKind::Mount => "mount",
        }
    }

    /// Whether the contact transmits force to the box (arms and legs do).
    pub fn carries_force(self) -> bool {
        self != ContactKind::Mount
    }
}

/// What an end of a unit is latched to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Target {
    /// Environment anchor s_w (index into `scenario.anchors`).
    WallAnchor {
        /// Anchor index.
        anchor: usize,
    },
    /// Side-face anchor s_b of a box.
    BoxAnchor {
        /// Box index.
        #[serde(rename = "box")]
        box_index: usize,
        /// Face index (0..4: +x, −x, +y, −y).
        face: usize,
        /// Arm, leg or mount.
        contact: ContactKind,
    },
    /// An end of another unit (add-arm / add-leg chaining, z_Ac / z_Lc).
    Unit {
        /// The other unit.
        unit: usize,
        /// Which of its ends.
        end: EndName,
    },
}

impl Target {
    /// Whether `self` and `other` are the same physical latch: equal, or the
    /// same box face held with another contact kind (a mount become an arm).
    pub fn same_latch(&self, other: &Target) -> bool {
        match (*self, *other) {
            (
                Target::BoxAnchor {
                    box_index: a,
                    face: f,
                    ..
                },
                Target::BoxAnchor {
                    box_index: b,
                    face: g,
                    ..
                },
            ) => a == b && f == g,
            _ => self == other,
        }
    }
}

/// Serializable unit end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EndName {
    /// Frame 0.
    Base,
    /// Frame 7.
    Tip,
}

impl From<End> for EndName {
    fn from(e: End) -> EndName {
        match e {
            End::Base => EndName::Base,
            End::Tip => EndName::Tip,
        }
    }
}

impl From<EndName> for End {
    fn from(e: EndName) -> End {
        match e {
            EndName::Base => End::Base,
            EndName::Tip => End::Tip,
        }
    }
}

/// A chain link between two units: `follower` attaches as add-arm/add-leg to
/// `leader`'s end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Chain {
    /// l_pr.
    pub leader: usize,
    /// End of l_pr used.
    pub leader_end: End,
    /// l_po.
    pub follower: usize,
    /// End of l_po used.
    pub follower_end: End,
    /// Arm chain (z_Ac) or leg chain (z_Lc).
    pub kind: ContactKind,
}

/// The discrete decisions of one knot, as chosen by the MIP.
#[derive(Debug, Clone, PartialEq)]
pub struct StepModes {
    /// Mode of each box.
    pub box_modes: Vec<BoxMode>,
    /// Region of each box (all corners inside).
    pub box_regions: Vec<usize>,
    /// Region holding each box's path over the step to the next knot (None
    /// at the last knot).
    pub box_path_regions: Vec<Option<usize>>,
    /// Per pair of boxes (b1, b2), the axis-aligned plane that separates
    /// their paths over the step to the next knot: (b1, b2, axis k, σ) with
    /// box b1 on the σ = ±1 side of b2 along axis k (none at the last knot).
    pub box_pair_sides: Vec<(usize, usize, usize, f64)>,
    /// Mode of each unit.
    pub unit_modes: Vec<UnitMode>,
    /// Region of each joint point, per unit.
    pub point_regions: Vec<[usize; crate::model::FRAMES]>,
    /// Whether each end (base, tip) of each unit stands on a floor.
    pub ground_contact: Vec<[bool; 2]>,
    /// Latches to wall anchors: (unit, end, anchor).
    pub wall: Vec<(usize, End, usize)>,
    /// Latches to box anchors: (unit, end, box, face, kind).
    pub box_anchor: Vec<(usize, End, usize, usize, ContactKind)>,
    /// The arm and leg latches of `box_anchor` that are open at the next
    /// knot: (unit, end, box, face). A force acts over its whole step, so
    /// these carry none.
    pub opening: Vec<(usize, End, usize, usize)>,
    /// Unit-to-unit chains.
    pub chains: Vec<Chain>,
}

impl StepModes {
    /// The target an end is latched to, if any.
    pub fn target(&self, unit: usize, end: End) -> Option<Target> {
        for &(l, e, w) in &self.wall {
            if l == unit && e == end {
                return Some(Target::WallAnchor { anchor: w });
            }
        }
        for &(l, e, b, s, k) in &self.box_anchor {
            if l == unit && e == end {
                return Some(Target::BoxAnchor {
                    box_index: b,
                    face: s,
                    contact: k,
                });
            }
        }
        for c in &self.chains {
            if c.leader == unit && c.leader_end == end {
                return Some(Target::Unit {
                    unit: c.follower,
                    end: c.follower_end.into(),
                });
            }
            if c.follower == unit && c.follower_end == end {
                return Some(Target::Unit {
                    unit: c.leader,
                    end: c.leader_end.into(),
                });
            }
        }
        None
    }

    /// Whether each end (base, tip) of unit `l` stands on a floor: its
    /// ground contacts, and the base of a free unit, which rolls on it.
    pub fn on_floor(&self, l: usize) -> [bool; 2] {
        let mut on = self.ground_contact.get(l).copied().unwrap_or([false; 2]);
        on[0] |= self.unit_modes.get(l) == Some(&UnitMode::Free);
        on
    }

    /// The first end of unit `l` on a floor ([`StepModes::on_floor`]), the
    /// base before the tip.
    pub fn ground_end(&self, l: usize) -> Option<End> {
        let on = self.on_floor(l);
        End::BOTH.into_iter().find(|e| on[e.index()])
    }

    /// The supported end of every unit ([`supports`]).
    pub fn supports(&self) -> Vec<Support> {
        supports(
            self.unit_modes.len(),
            |l, e| self.target(l, e),
            |l| self.ground_end(l),
        )
    }

    /// Whether box `b` is carried (manipulated or a quadruped body), so its
    /// arm and leg latches carry force. At the knot where a carried box
    /// becomes stable or free its latches may still be closed (the force of
    /// the knot before acts until then), but they carry none.
    pub fn is_carried(&self, b: usize) -> bool {
        self.box_modes.get(b).is_some_and(|m| m.is_carried())
    }

    /// Whether the latch of unit `l`'s end `e` on face `face` of box `b`
    /// carries a contact force at this knot: an arm or leg latch
    /// (`kind`) on a carried box ([`StepModes::is_carried`]) that is still
    /// closed at the next knot (not in [`StepModes::opening`]).
    pub fn is_loaded(&self, l: usize, e: End, b: usize, face: usize, kind: ContactKind) -> bool {
        kind.carries_force() && self.is_carried(b) && !self.opening.contains(&(l, e, b, face))
    }

    /// The box-anchor latches that carry a contact force at this knot
    /// ([`StepModes::is_loaded`]).
    pub fn loaded_latches(&self) -> impl Iterator<Item = &(usize, End, usize, usize, ContactKind)> {
        self.box_anchor
            .iter()
            .filter(|c| self.is_loaded(c.0, c.1, c.2, c.3, c.4))
    }

    /// The unit-end holding box anchor (b, s), if any.
    pub fn holder(&self, b: usize, s: usize) -> Option<(usize, End, ContactKind)> {
        self.box_anchor
            .iter()
            .find(|&&(_, _, bb, ss, _)| bb == b && ss == s)
            .map(|&(l, e, _, _, k)| (l, e, k))
    }

    /// The unit end holding box anchor (b, s) when its latch carries a
    /// contact force at this knot ([`StepModes::is_loaded`]).
    pub fn loaded_holder(&self, b: usize, s: usize) -> Option<(usize, End, ContactKind)> {
        self.holder(b, s)
            .filter(|&(l, e, kind)| self.is_loaded(l, e, b, s, kind))
    }

    /// The foot of the leg chain starting at unit `l` whose box end is `box_end`:
    /// follows add-leg chains to the last unit and returns its free end.
    pub fn foot(&self, l: usize, box_end: End) -> (usize, End) {
        let (mut unit, mut end) = (l, box_end.other());
        for _ in 0..self.unit_modes.len() {
            match self
                .chains
                .iter()
                .find(|c| c.kind == ContactKind::Leg && c.leader == unit && c.leader_end == end)
            {
                Some(c) => {
                    unit = c.follower;
                    end = c.follower_end.other();
                }
                None => break,
            }
        }
        (unit, end)
    }
}

/// Why an end is a unit's supported end, the end its loads are carried to
/// in the static joint torques.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportKind {
    /// Latched to a wall or ground anchor.
    Anchor,
    /// Standing on a floor (a free unit's base, a leg's foot).
    Ground,
    /// Latched to another unit that is itself supported: the parent.
    Unit(usize),
    /// Latched to a box only: the unit hangs from it.
    Box,
    /// Nothing holds the unit: the base, by convention.
    None,
}

/// A unit's supported end at one knot and why.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Support {
    /// The end the loads are carried to.
    pub end: End,
    /// What holds it.
    pub kind: SupportKind,
}

/// The supported end of each of `units` units, given what each end is
/// latched to (`target`) and which end stands on a floor (`ground`). In
/// this order: an end latched to a wall anchor; the end on the floor; an
/// end latched to a unit that is itself supported (chains, searched from
/// the held units outwards); an end latched to a box (the unit hangs from
/// it); the base.
pub fn supports(
    units: usize,
    target: impl Fn(usize, End) -> Option<Target>,
    ground: impl Fn(usize) -> Option<End>,
) -> Vec<Support> {
    let direct = |l: usize, pick: &dyn Fn(&Target) -> bool| {
        End::BOTH
            .into_iter()
            .find(|&e| target(l, e).as_ref().is_some_and(pick))
    };
    let mut out: Vec<Option<Support>> = (0..units)
        .map(|l| {
            if let Some(end) = direct(l, &|t| matches!(t, Target::WallAnchor { .. })) {
                Some(Support {
                    end,
                    kind: SupportKind::Anchor,
                })
            } else {
                ground(l).map(|end| Support {
                    end,
                    kind: SupportKind::Ground,
                })
            }
        })
        .collect();
    let fallback = |l: usize| match direct(l, &|t| matches!(t, Target::BoxAnchor { .. })) {
        Some(end) => Support {
            end,
            kind: SupportKind::Box,
        },
        None => Support {
            end: End::Base,
            kind: SupportKind::None,
        },
    };
    loop {
        let mut changed = true;
        while changed {
            changed = false;
            for l in 0..units {
                if out[l].is_some() {
                    continue;
                }
                let parent = End::BOTH.into_iter().find_map(|end| match target(l, end) {
                    Some(Target::Unit { unit, .. })
                        if out.get(unit).is_some_and(Option::is_some) =>
                    {
                        Some(Support {
                            end,
                            kind: SupportKind::Unit(unit),
                        })
                    }
                    _ => None,
                });
                if parent.is_some() {
                    out[l] = parent;
                    changed = true;
                }
            }
        }
        match out.iter().position(Option::is_none) {
            Some(l) => out[l] = Some(fallback(l)),
            None => break,
        }
    }
    out.into_iter().flatten().collect()
}

/// Constraint families, for violation reports (NLP and polish).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// Link lengths, joint axes, orthonormal frames.
    Kinematics,
    /// End pinned to its anchor, end link aligned.
    Latching,
    /// Points inside their regions, ground contacts on the floor.
    Regions,
    /// Separating planes between units and between units and boxes.
    Collision,
    /// Force and latch-moment norms, friction cones.
    Forces,
    /// Moment balance of every box.
    Moments,
    /// Box dynamics and integration.
    Dynamics,
    /// Point and ground speed limits between knots.
    Speed,
    /// Static joint torques within `robot.joint_torque`.
    JointTorque,
    /// Box inside its goal region at the final knot.
    Goal,
    /// Variable bounds.
    Bounds,
}

impl Family {
    /// All families in report order.
    pub const ALL: [Family; 11] = [
        Family::Kinematics,
        Family::Latching,
        Family::Regions,
        Family::Collision,
        Family::Forces,
        Family::Moments,
        Family::Dynamics,
        Family::Speed,
        Family::JointTorque,
        Family::Goal,
        Family::Bounds,
    ];

    /// Index in [`Family::ALL`].
    pub fn index(self) -> usize {
        Family::ALL.iter().position(|&f| f == self).expect("listed")
    }
}
