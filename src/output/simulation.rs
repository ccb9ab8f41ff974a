//! `simulation.json`: the physics judge's report on a plan (`limms
//! simulate`, [`crate::simulate`]; format in docs/outputs.md). The types
//! live here, beside plan.json's, so the viewer can read the report that
//! lies beside a plan.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::scenario::GoalMode;
use crate::{Error, Result};

/// File name of the report beside its plan.
pub const SIMULATION_FILE: &str = "simulation.json";

/// The judge's thresholds (fixed; recorded in every report).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thresholds {
    /// Largest distance between the simulated and the planned box centre
    /// at any knot (and, for goal mode `any`, at the end), m.
    pub deviation: f64,
    /// A box whose goal mode is `stable` must end slower than this, m/s.
    pub rest_speed: f64,
    /// How far a corner of a box may end outside its goal region, m.
    pub goal_slack: f64,
}

/// The judge's thresholds: 2 cm, 0.05 m/s, 1 cm.
pub const THRESHOLDS: Thresholds = Thresholds {
    deviation: 0.02,
    rest_speed: 0.05,
    goal_slack: 0.01,
};

/// The simulated state of one box at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSample {
    /// The knot whose time this is (absent for the end state).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knot: Option<usize>,
    /// Simulation time, s (the plan's clock).
    pub time: f64,
    /// Centre, m.
    pub position: [f64; 3],
    /// Linear velocity, m/s.
    pub velocity: [f64; 3],
    /// Angle between the box's z axis and the world's, rad (the plan's
    /// boxes do not rotate).
    pub tilt: f64,
}

/// The verdict on one box.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxVerdict {
    /// Box name.
    pub name: String,
    /// Its goal mode (`scenario.boxes[i].goal.mode`).
    pub goal_mode: GoalMode,
    /// Largest distance between simulated and planned centre over the knots, m.
    pub worst_deviation: f64,
    /// The knot of `worst_deviation`.
    pub worst_knot: usize,
    /// Distance of the end state from the last knot's planned centre, m.
    pub end_deviation: f64,
    /// Centre at the end (after the settle time), m.
    pub final_position: [f64; 3],
    /// Speed at the end, m/s.
    pub final_speed: f64,
    /// Largest tilt over the knots and the end, rad.
    pub max_tilt: f64,
    /// How far the box's worst corner lies outside its goal region at the
    /// end, m (≤ 0 inside).
    pub goal_excess: f64,
    /// `goal_excess` ≤ the goal slack.
    pub inside_goal: bool,
    /// The box passes (see [`crate::simulate`]).
    pub passed: bool,
    /// Why it fails (empty when it passes).
    pub failures: Vec<String>,
    /// The simulated state at every knot time.
    pub samples: Vec<SimSample>,
    /// The simulated state at the end.
    pub end: SimSample,
}

/// The engine and the contact model the report was measured with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    /// `mujoco.__version__`.
    pub mujoco_version: String,
    /// Simulation time step, s.
    pub timestep: f64,
    /// Contact `solref` (time constant s, damping ratio).
    pub solref: Vec<f64>,
    /// Contact `solimp`.
    pub solimp: Vec<f64>,
    /// Friction cone (`elliptic`).
    pub cone: String,
    /// Multi-point convex collision: a face on a face touches at a patch of
    /// points, not at one.
    pub multiccd: bool,
}

/// `simulation.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationReport {
    /// The engine and contact model.
    pub engine: Engine,
    /// Seconds simulated after the last knot.
    pub settle: f64,
    /// The thresholds of the verdict.
    pub thresholds: Thresholds,
    /// Every box passes.
    pub passed: bool,
    /// One per box, in scenario order.
    pub boxes: Vec<BoxVerdict>,
}

/// `simulation.json` in the plan's directory, if there is one.
pub fn simulation_beside(plan_path: &Path) -> Option<PathBuf> {
    super::file_beside(plan_path, SIMULATION_FILE)
}

/// Writes a report as pretty JSON, atomically.
pub fn write_simulation(path: &Path, report: &SimulationReport) -> Result<()> {
    let text = serde_json::to_string_pretty(report).map_err(|e| Error::Plan(e.to_string()))?;
    super::write_atomic(path, text.as_bytes())
}

/// Reads a `simulation.json`.
pub fn read_simulation(path: &Path) -> Result<SimulationReport> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|e| Error::Plan(format!("{}: {e}", path.display())))
}

/// File name of the execution report beside its plan.
pub const EXECUTION_FILE: &str = "execution.json";

/// Largest gap between a latched end and what it is latched to, at any
/// knot of an execution, m.
pub const LATCH_GAP: f64 = 0.02;

/// The servo law of every actuated joint: τ = kp·e + kd·ė + ki·∫e, with
/// e = θ_ref − θ and the integral clipped to ±`integral_limit`, the torque
/// to ±`robot.joint_torque`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ServoGains {
    /// Proportional gain, N·m/rad.
    pub kp: f64,
    /// Derivative gain, N·m·s/rad.
    pub kd: f64,
    /// Integral gain, N·m/(rad·s).
    pub ki: f64,
    /// Bound of the integral ∫e, rad·s.
    pub integral_limit: f64,
}

/// The executed clock: the plan's, or retimed to the joint speed limit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExecutedClock {
    /// Retimed to the joint speed limit (as `limms export --rate`).
    pub retimed: bool,
    /// First to last knot on the executed clock, s.
    pub duration: f64,
    /// First to last knot on the plan's clock, s.
    pub plan_duration: f64,
    /// The executed time of every knot, s.
    pub knot_times: Vec<f64>,
}

/// The gap of one latch weld at the knots it holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatchGaps {
    /// The weld (`export::mjcf::LatchWeld::name`).
    pub name: String,
    /// Largest distance between the latched end and its target, m.
    pub worst: f64,
    /// The knot of `worst`.
    pub worst_knot: usize,
    /// The gap at every knot the weld is active, m.
    pub gaps: Vec<KnotGap>,
}

/// A latch gap at one knot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KnotGap {
    /// Knot t.
    pub knot: usize,
    /// Distance between the end's latch point and its target, m.
    pub gap: f64,
}

/// What one servo did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointExecution {
    /// Joint k, 1…6.
    pub joint: usize,
    /// Largest |τ| applied, N·m.
    pub max_torque: f64,
    /// Time the command was at the torque limit, s.
    pub saturated: f64,
    /// Longest stretch at the torque limit, s.
    pub longest_saturation: f64,
    /// Start of that stretch (executed clock), s.
    pub longest_from: f64,
    /// Largest |θ_ref − θ|, rad.
    pub max_error: f64,
}

/// What one unit's servos did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitExecution {
    /// `unit<l>`.
    pub name: String,
    /// The largest |θ_ref − θ| over its joints at every knot, rad.
    pub knot_errors: Vec<f64>,
    /// One per joint.
    pub joints: Vec<JointExecution>,
}

/// `execution.json`: a plan executed by actuated units (`limms simulate
/// --execute`, [`crate::simulate::execute`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExecutionReport {
    /// The engine and contact model.
    pub engine: Engine,
    /// Seconds simulated after the last knot.
    pub settle: f64,
    /// The executed clock.
    pub clock: ExecutedClock,
    /// The servo law.
    pub gains: ServoGains,
    /// The box thresholds of the verdict (as `limms simulate`'s).
    pub thresholds: Thresholds,
    /// Largest latch gap allowed, m ([`LATCH_GAP`]).
    pub latch_gap: f64,
    /// Longest time a servo may stay at its torque limit, s: the shortest
    /// step of the executed clock (or the settle time, if shorter).
    pub saturation_allowed: f64,
    /// Every box, latch and servo passes.
    pub passed: bool,
    /// Why the execution fails (empty when it passes).
    pub failures: Vec<String>,
    /// One per box, in scenario order.
    pub boxes: Vec<BoxVerdict>,
    /// One per latch weld, in the schedule's order.
    pub latches: Vec<LatchGaps>,
    /// One per unit.
    pub units: Vec<UnitExecution>,
    /// When MuJoCo found the motion unstable (a huge acceleration, after
    /// which it resets the state), s on the executed clock.
    pub unstable_at: Option<f64>,
}

/// Writes an execution report as pretty JSON, atomically.
pub fn write_execution(path: &Path, report: &ExecutionReport) -> Result<()> {
    let text = serde_json::to_string_pretty(report).map_err(|e| Error::Plan(e.to_string()))?;
    super::write_atomic(path, text.as_bytes())
}
