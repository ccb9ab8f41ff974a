//! plan.json: the self-contained, versioned result of a planning run
//! (schema documented in docs/plan-format.md).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::admm::IterationReport;
use crate::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use crate::scenario::Scenario;

/// Version of the plan.json schema.
pub const SCHEMA_VERSION: u32 = 1;

/// A plan: every knot's modes, connections, box states, unit frames and
/// contact forces, with the scenario it was planned for and the run report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// Schema version ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
    /// Version of limms that wrote it.
    pub limms_version: String,
    /// `false` when the run was stopped early and this is the best plan so far.
    pub complete: bool,
    /// What stopped the run early (only in a plan that is not complete).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stopped_early: Option<EarlyStop>,
    /// The scenario (with every default filled in) the plan was made for.
    pub scenario: Scenario,
    /// One entry per knot.
    pub steps: Vec<Step>,
    /// ADMM history.
    pub admm: AdmmSection,
    /// Polish report.
    pub polish: PolishSection,
    /// Sizes and timings.
    pub stats: Stats,
    /// Result of the independent checker on this plan.
    pub check: CheckReport,
}

/// Why a run ended before ADMM did: the plan is then the best so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EarlyStop {
    /// Ctrl-C (or the caller's stop flag).
    Interrupted,
    /// The run's wall-clock budget ([`crate::planner::PlanSettings::time_budget`]) was spent.
    TimeBudget,
}

impl std::fmt::Display for EarlyStop {
    /// `interrupted` or `time budget spent`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            EarlyStop::Interrupted => "interrupted",
            EarlyStop::TimeBudget => "time budget spent",
        })
    }
}

/// One knot of the plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Knot index t.
    pub index: usize,
    /// Time of the knot, s.
    pub time: f64,
    /// Duration of the step to the next knot, s (`null` at the last knot).
    pub dt: Option<f64>,
    /// State of every box.
    pub boxes: Vec<BoxState>,
    /// State of every unit.
    pub units: Vec<UnitState>,
    /// Contact forces acting on boxes during the step that starts here.
    pub forces: Vec<ContactForce>,
    /// The mid-step sub-knot of the step that starts here: the frames, at
    /// the step's middle, of the units that follow a box between the two
    /// knots (absent in older plans, at the last knot, and in steps where
    /// no end stays latched to a box face).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sub_knot: Option<SubKnot>,
}

impl Step {
    /// A knot without a sub-knot.
    pub fn new(
        index: usize,
        time: f64,
        dt: Option<f64>,
        boxes: Vec<BoxState>,
        units: Vec<UnitState>,
        forces: Vec<ContactForce>,
    ) -> Step {
        Step {
            index,
            time,
            dt,
            boxes,
            units,
            forces,
            sub_knot: None,
        }
    }
}

/// The middle of step t → t+1, at time (time[t] + time[t+1]) / 2: the
/// frames of every unit with an end latched to the same box face at both
/// knots, and of every unit chained to one, with the latched end on the
/// face at the box's mid-step position (docs/plan-format.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubKnot {
    /// One entry per unit the sub-knot places, in increasing unit order.
    pub units: Vec<SubKnotUnit>,
}

impl SubKnot {
    /// The frames of unit `l` at the sub-knot, if it places that unit.
    pub fn frames(&self, l: usize) -> Option<&[Frame]> {
        self.units
            .iter()
            .find(|u| u.unit == l)
            .map(|u| &u.frames[..])
    }
}

/// One unit's frames at a sub-knot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubKnotUnit {
    /// Unit index l.
    pub unit: usize,
    /// The 8 frames, as in [`UnitState::frames`].
    pub frames: Vec<Frame>,
}

/// The connections of a unit that hold over a whole step: those of `now`
/// (knot t) whose end is latched to the same target at `next` (knot t+1; a
/// mount that becomes an arm on the same face counts as the same latch).
pub fn held_connections<'a>(now: &'a UnitState, next: &UnitState) -> Vec<&'a Connection> {
    now.connections
        .iter()
        .filter(|c| {
            next.connections
                .iter()
                .any(|d| d.end == c.end && d.to.same_latch(&c.to))
        })
        .collect()
}

/// A box at one knot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxState {
    /// Centre p_B, m.
    pub position: [f64; 3],
    /// Velocity at the knot (after a landing), m/s.
    pub velocity: [f64; 3],
    /// Mode.
    pub mode: BoxMode,
    /// Name of the region containing the whole box.
    pub region: String,
}

/// A unit at one knot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitState {
    /// Mode.
    pub mode: UnitMode,
    /// The 8 frames: 0 base latch, 1..6 joints, 7 tip latch.
    pub frames: Vec<Frame>,
    /// Latched ends.
    pub connections: Vec<Connection>,
    /// Ends standing on a floor (a free unit's base; a leg's foot).
    pub ground_contact: Vec<EndName>,
}

impl UnitState {
    /// What `end` is latched to, if anything (the first connection of that end).
    pub fn connection(&self, end: impl Into<EndName>) -> Option<&Target> {
        let end = end.into();
        self.connections
            .iter()
            .find(|c| c.end == end)
            .map(|c| &c.to)
    }
}

/// A frame: origin and orientation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    /// Origin, m.
    pub position: [f64; 3],
    /// Rotation matrix, rows. Columns are the link axis x, y = z × x, and the
    /// bend axis z of link j (frame 7 carries link 6's orientation).
    pub rotation: [[f64; 3]; 3],
}

/// A latched end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    /// Which end of the unit.
    pub end: EndName,
    /// What it is latched to.
    pub to: Target,
}

/// A contact force on a box through one of its anchors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactForce {
    /// Box index.
    #[serde(rename = "box")]
    pub box_index: usize,
    /// Face (anchor) index.
    pub face: usize,
    /// Unit latched there.
    pub unit: usize,
    /// Arm or leg.
    pub kind: ContactKind,
    /// Force on the box, N.
    pub force: [f64; 3],
    /// Moment the latch transmits to the box (arms), N·m.
    pub latch_moment: Option<[f64; 3]>,
}

/// ADMM history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdmmSection {
    /// Per-iteration residuals and timings.
    pub iterations: Vec<IterationReport>,
    /// Whether the residual threshold was reached.
    pub converged: bool,
}

/// Polish report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolishSection {
    /// Solver status.
    pub status: String,
    /// Largest constraint violation at the ADMM iterate.
    pub max_violation_before: f64,
    /// Largest constraint violation after polish.
    pub max_violation_after: f64,
    /// Per family, before.
    pub violation_before: BTreeMap<String, f64>,
    /// Per family, after.
    pub violation_after: BTreeMap<String, f64>,
    /// Solver iterations.
    pub iterations: usize,
    /// The first knot of the coupled tail, when knot-by-knot polish failed
    /// there and the rest of the horizon was solved as one NLP.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coupled_from: Option<usize>,
    /// Whether polish ran with the joint speed limit `robot.joint_speed`
    /// (`limms plan --joint-speed enforce`; absent in older plans: false).
    /// Whether the limit holds is the polish status's and the checker's
    /// executability section's to say.
    #[serde(default)]
    pub joint_speed_enforced: bool,
    /// Whether the knot NLPs and polish ran with the static joint torques
    /// held to `robot.joint_torque` (`limms plan --joint-torque enforce`;
    /// absent in older plans: false).
    #[serde(default)]
    pub joint_torque_enforced: bool,
    /// When polish failed with a joint limit held: the limit whose release
    /// lets the same iterate polish, and what that plan needs, as the
    /// checker's worst excess (`polish passes without holding
    /// joint_torque, and that plan needs knot 6, unit 0, joint 3: 6.53 N·m
    /// (limit 3 N·m)`). Absent otherwise, and when releasing the limits
    /// does not help either.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blocked_by: Option<String>,
}

/// Sizes and timings of the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stats {
    /// MIP solver.
    pub mip_solver: String,
    /// NLP solver.
    pub nlp_solver: String,
    /// Continuous MIP columns.
    pub mip_continuous: usize,
    /// Binary MIP columns.
    pub mip_binary: usize,
    /// MIP rows.
    pub mip_rows: usize,
    /// Free variables of the polish NLP.
    pub nlp_variables: usize,
    /// Equality rows of the polish NLP.
    pub nlp_equalities: usize,
    /// Inequality rows of the polish NLP.
    pub nlp_inequalities: usize,
    /// Total MIP seconds.
    pub mip_seconds: f64,
    /// Total per-knot NLP seconds.
    pub nlp_seconds: f64,
    /// Seconds of every polish attempt (each ADMM iterate is polished until one passes).
    pub polish_seconds: f64,
    /// End-to-end seconds.
    pub total_seconds: f64,
    /// Solves that ended on their wall-clock limit (absent in older plans: 0).
    #[serde(default)]
    pub time_limits_hit: TimeLimitsHit,
}

/// Solves that ended on their wall-clock limit instead of a work limit
/// (MIP nodes, NLP iterations). Where such a solve stops depends on the
/// machine's speed, so a run with any may differ from the next; with none,
/// the same scenario and settings give the same plan.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeLimitsHit {
    /// MIP solves (ADMM iterations whose MIP status is a time limit).
    pub mip: usize,
    /// Per-knot NLPs of the ADMM iterations.
    pub nlp: usize,
    /// Polish attempts.
    pub polish: usize,
}

impl TimeLimitsHit {
    /// All of them.
    pub fn total(&self) -> usize {
        self.mip + self.nlp + self.polish
    }
}

impl std::fmt::Display for TimeLimitsHit {
    /// "none" or "3 (MIP 1, NLP 2, polish 0): another run may differ".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.total() == 0 {
            write!(f, "none")
        } else {
            write!(
                f,
                "{} (MIP {}, NLP {}, polish {}): another run may differ",
                self.total(),
                self.mip,
                self.nlp,
                self.polish
            )
        }
    }
}

/// The checker's verdict on one constraint family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FamilyCheck {
    /// Family name.
    pub family: String,
    /// Largest violation, SI units (0 when it holds exactly).
    pub max_violation: f64,
    /// Where the largest violation is (knot, unit, …).
    pub worst: String,
    /// Whether the family holds within the tolerance.
    pub passed: bool,
}

/// The checker's verdict on a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckReport {
    /// Every family of the verdict passed ([`CheckReport::verdict`]).
    pub passed: bool,
    /// Largest violation over the verdict's families.
    pub max_violation: f64,
    /// Tolerance used.
    pub tolerance: f64,
    /// Per family.
    pub families: Vec<FamilyCheck>,
    /// Joint-level limits (speed, torque), counted in `passed` where the
    /// plan was made to hold them ([`ExecutabilityReport::counted`]),
    /// reported otherwise. Absent in plans written before it existed, and
    /// when the plan's frames cannot be read.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub executability: Option<ExecutabilityReport>,
}

impl CheckReport {
    /// The families of the verdict, in report order: every family and the
    /// executability families counted in it.
    pub fn verdict(&self) -> impl Iterator<Item = &FamilyCheck> {
        let counted = self
            .executability
            .iter()
            .flat_map(|e| e.families.iter().filter(|f| e.counted.contains(&f.family)));
        self.families.iter().chain(counted)
    }

    /// The families of the verdict that fail.
    pub fn failures(&self) -> Vec<&FamilyCheck> {
        self.verdict().filter(|f| !f.passed).collect()
    }
}

/// Whether a plan's joint motion is executable by the robot: joint speeds
/// and static joint torques against the robot's limits. A limit the plan
/// was made to hold counts in [`CheckReport::passed`]; the others are
/// reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExecutabilityReport {
    /// Both families are within their limits (to the check tolerance).
    pub within_limits: bool,
    /// `robot.joint_speed`, rad/s.
    pub joint_speed_limit: f64,
    /// `robot.joint_torque`, N·m.
    pub joint_torque_limit: f64,
    /// Largest round-trip residual of the joint-angle recovery (m, or
    /// unitless for rotation entries): how far the frames are from any pose
    /// of the chain.
    pub angle_residual: f64,
    /// `joint_speed` and `joint_torque`: the largest excess over the limit
    /// (rad/s, N·m; 0 when within) and where.
    pub families: Vec<FamilyCheck>,
    /// The families of `families` that count in [`CheckReport::passed`]:
    /// `joint_speed` when the plan was polished with the joint speeds held
    /// ([`PolishSection::joint_speed_enforced`]), `joint_torque` when its
    /// NLPs held the torques; the others are reported only. Empty in plans
    /// written before it existed.
    #[serde(default)]
    pub counted: Vec<String>,
    /// One per unit and joint, unit-major.
    pub joints: Vec<JointExtremes>,
}

/// The largest speed and torque of one joint of one unit over the plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointExtremes {
    /// Unit l.
    pub unit: usize,
    /// Joint k, 1…6.
    pub joint: usize,
    /// max_t |θ_k[t+1] − θ_k[t]| / Δt[t], rad/s.
    pub max_speed: f64,
    /// The step t (t → t+1) of `max_speed` (`null` for a one-knot plan).
    pub speed_step: Option<usize>,
    /// max_t τ_k[t], N·m.
    pub max_torque: f64,
    /// The knot of `max_torque`.
    pub torque_knot: Option<usize>,
}
