//! A plan executed by actuated units (`limms simulate PLAN --execute`;
//! README "Executed by the robots").
//!
//! **What runs.** [`execute`] writes the plan's actuated MJCF scene
//! ([`crate::export::mjcf::actuated_scene`]), the execution input and the
//! embedded scripts `assets/mujoco/execute.py` (with `simulate.py`, whose
//! contact model it shares) into a fresh temporary directory and runs them.
//! The units follow the plan's joint trajectories as `limms export --rate`
//! samples them at [`EXECUTION_RATE`], on the clock retimed to the joint
//! speed limit (a box's flight keeps its planned duration): each joint is a
//! servo ([`GAINS`]) rate-limited to `robot.joint_speed` and torque-limited
//! to `robot.joint_torque`. The latches are welds switched at the executed
//! knot times, a free unit's base is carried along the plan's base path,
//! a leg's foot stands on the floor with the scene's friction (no other
//! end touches it), and the boxes move only by what holds and touches
//! them: no wrench of the plan is applied.
//!
//! **The verdict.** Every box as in [`crate::simulate`] (within 2 cm of
//! the plan at every knot, at rest in its goal at the end); every latch
//! within [`LATCH_GAP`] of its target at every knot it holds; no servo at
//! its torque limit for longer than the shortest step of the executed
//! clock; and a motion MuJoCo never found unstable.

use serde::{Deserialize, Serialize};

use super::{probe, run_script, to_json, MeasuredBox, SimulateSettings, TempDir, SCRIPT};
use crate::export::mjcf::{actuated_scene, end_site, latch_schedule, target_site, LatchWeld};
use crate::formulation::UnitMode;
use crate::model::End;
use crate::motion::{Timing, Trajectory};
use crate::output::plan::{Plan, UnitState};
use crate::output::simulation::{
    Engine, ExecutedClock, ExecutionReport, KnotGap, LatchGaps, ServoGains, UnitExecution,
    LATCH_GAP, THRESHOLDS,
};
use crate::{Error, Result};

/// The execution script, embedded.
pub const EXECUTE_SCRIPT: &str = include_str!("../../assets/mujoco/execute.py");

/// Sample rate of the joint references handed to the servos, Hz.
pub const EXECUTION_RATE: f64 = 200.0;

/// The servo law: stiff enough to hold a 31 N·m load within 0.016 rad,
/// damped near critically on the joint's rotor inertia
/// ([`crate::export::mjcf::SERVO_ARMATURE`]), with an integral that removes
/// the steady error of a static load in about a second.
pub const GAINS: ServoGains = ServoGains {
    kp: 2000.0,
    kd: 10.0,
    ki: 4000.0,
    integral_limit: 0.01,
};

/// One weld as the script reads it.
#[derive(Serialize)]
struct WeldInput {
    name: String,
    from: f64,
    to: f64,
    site1: String,
    site2: String,
}

/// One unit as the script reads it.
#[derive(Serialize)]
struct UnitInput {
    name: String,
    torque_limit: f64,
    speed_limit: f64,
    time: Vec<f64>,
    angles: Vec<[f64; 6]>,
    base_position: Vec<[f64; 3]>,
    base_quaternion: Vec<[f64; 4]>,
    drive: Vec<[f64; 2]>,
    grip: Grip,
}

/// The intervals over which each foot of a unit grips the floor.
#[derive(Serialize)]
struct Grip {
    base: Vec<[f64; 2]>,
    tip: Vec<[f64; 2]>,
}

/// The script's input.
#[derive(Serialize)]
struct ExecutionInput {
    knot_times: Vec<f64>,
    settle: f64,
    gains: ServoGains,
    units: Vec<UnitInput>,
    welds: Vec<WeldInput>,
    boxes: Vec<serde_json::Value>,
}

fn weld_input(plan: &Plan, knots: &[f64], w: &LatchWeld) -> WeldInput {
    WeldInput {
        name: w.name.clone(),
        from: knots[w.first],
        to: knots[w.last],
        site1: end_site(w.unit, w.end.into()),
        site2: target_site(plan, &w.target),
    }
}

/// The steps that start at a knot where `unit` holds for unit `l`, as
/// intervals of the executed clock (a knot that is the last: to the end).
fn steps_where(
    plan: &Plan,
    knots: &[f64],
    l: usize,
    unit: impl Fn(&UnitState) -> bool,
) -> Vec<[f64; 2]> {
    let last = knots.len() - 1;
    (0..knots.len())
        .filter(|&t| unit(&plan.steps[t].units[l]))
        .map(|t| [knots[t], knots[(t + 1).min(last)]])
        .collect()
}

/// The intervals over which unit `l`'s base rides its carrier: every step
/// that starts with the unit free.
fn drive_intervals(plan: &Plan, knots: &[f64], l: usize) -> Vec<[f64; 2]> {
    steps_where(plan, knots, l, |u| u.mode == UnitMode::Free)
}

/// The intervals over which `end` of unit `l` is a leg's foot: every step
/// that starts with the unit a leg or add-leg and the end unlatched. At
/// other times the foot does not touch the floor: the unit hangs from its
/// latches or its carrier, as the planner's static torques assume.
fn grip_intervals(plan: &Plan, knots: &[f64], l: usize, end: End) -> Vec<[f64; 2]> {
    steps_where(plan, knots, l, |u| {
        matches!(u.mode, UnitMode::Leg | UnitMode::AddLeg) && u.connection(end).is_none()
    })
}

fn unit_input(plan: &Plan, trajectory: &Trajectory, l: usize) -> UnitInput {
    let robot = &plan.scenario.robot;
    let samples = &trajectory.units[l].samples;
    UnitInput {
        name: format!("unit{l}"),
        torque_limit: robot.joint_torque,
        speed_limit: robot.joint_speed,
        time: samples.iter().map(|s| s.time).collect(),
        angles: samples.iter().map(|s| s.angles).collect(),
        base_position: samples.iter().map(|s| s.base_position).collect(),
        base_quaternion: samples.iter().map(|s| s.base_quaternion).collect(),
        drive: drive_intervals(plan, &trajectory.knot_times, l),
        grip: Grip {
            base: grip_intervals(plan, &trajectory.knot_times, l, End::Base),
            tip: grip_intervals(plan, &trajectory.knot_times, l, End::Tip),
        },
    }
}

/// The script's report (measurements only).
#[derive(Deserialize)]
struct Measured {
    engine: Engine,
    boxes: Vec<MeasuredBox>,
    welds: Vec<MeasuredWeld>,
    units: Vec<UnitExecution>,
    unstable_at: Option<f64>,
}

#[derive(Deserialize)]
struct MeasuredWeld {
    name: String,
    gaps: Vec<KnotGap>,
}

/// Executes the plan with actuated units in MuJoCo and judges it (see the
/// module docs). Errors as [`crate::simulate::simulate`] does, and on a
/// plan whose joint trajectories cannot be sampled.
pub fn execute(plan: &Plan, settings: &SimulateSettings) -> Result<ExecutionReport> {
    settings.validate()?;
    if plan.steps.is_empty() {
        return Err(Error::Plan("the plan has no knots to execute".into()));
    }
    let scene = actuated_scene(plan)?;
    let trajectory = Trajectory::from_plan_with_timing(plan, EXECUTION_RATE, Timing::Retimed)?;
    probe(&settings.python)?;
    let knots = &trajectory.knot_times;
    let input = ExecutionInput {
        knot_times: knots.clone(),
        settle: settings.settle,
        gains: GAINS,
        units: (0..plan.scenario.units.count)
            .map(|l| unit_input(plan, &trajectory, l))
            .collect(),
        welds: latch_schedule(plan)
            .iter()
            .map(|w| weld_input(plan, knots, w))
            .collect(),
        boxes: plan
            .scenario
            .boxes
            .iter()
            .map(|b| serde_json::json!({"name": b.name}))
            .collect(),
    };
    let dir = TempDir::new()?;
    let scene_path = dir.write("scene.xml", &scene.xml)?;
    let input_path = dir.write("execution.json", &to_json(&input)?)?;
    dir.write("simulate.py", SCRIPT)?;
    let script = dir.write("execute.py", EXECUTE_SCRIPT)?;
    let (measured, stderr): (Measured, String) =
        run_script(settings, &dir, &script, &[&scene_path, &input_path])?;
    judge(plan, &trajectory, measured, settings.settle)
        .map_err(|status| Error::Physics { status, stderr })
}

/// The verdict on the measurements; `Err` names what does not match the plan.
fn judge(
    plan: &Plan,
    trajectory: &Trajectory,
    measured: Measured,
    settle: f64,
) -> std::result::Result<ExecutionReport, String> {
    let s = &plan.scenario;
    if measured.boxes.len() != s.boxes.len() || measured.units.len() != s.units.count {
        return Err(format!(
            "the report has {} boxes and {} units, the plan {} and {}",
            measured.boxes.len(),
            measured.units.len(),
            s.boxes.len(),
            s.units.count
        ));
    }
    if measured.units.iter().any(|u| u.joints.len() != 6) {
        return Err("a unit's report does not have six joints".into());
    }
    let knots = &trajectory.knot_times;
    // The shortest executed step (a plan of one knot: its settle time).
    let allowed = knots.windows(2).map(|w| w[1] - w[0]).fold(settle, f64::min);
    let mut failures = Vec::new();
    if let Some(at) = measured.unstable_at {
        failures.push(format!(
            "the motion became unstable at t = {at:.3} s: MuJoCo met a huge acceleration and \
             reset the state, so nothing after it is physics"
        ));
    }
    let mut boxes = Vec::with_capacity(s.boxes.len());
    for (i, m) in measured.boxes.into_iter().enumerate() {
        let b = super::box_verdict(plan, i, m)?;
        failures.extend(b.failures.iter().map(|f| format!("box {}: {f}", b.name)));
        boxes.push(b);
    }
    let latches: Vec<LatchGaps> = measured
        .welds
        .into_iter()
        .map(|w| {
            let (worst, worst_knot) = w.gaps.iter().fold((0.0_f64, 0), |b, g| {
                if g.gap > b.0 || g.gap.is_nan() {
                    (g.gap, g.knot)
                } else {
                    b
                }
            });
            LatchGaps {
                name: w.name,
                worst,
                worst_knot,
                gaps: w.gaps,
            }
        })
        .collect();
    for w in &latches {
        if w.worst.is_nan() || w.worst > LATCH_GAP {
            failures.push(format!(
                "latch {}: {:.4} m from its target at knot {} (> {LATCH_GAP} m)",
                w.name, w.worst, w.worst_knot
            ));
        }
    }
    for u in &measured.units {
        for j in &u.joints {
            if j.longest_saturation > allowed {
                failures.push(format!(
                    "{} joint {}: at its {} N·m limit for {:.3} s from t = {:.3} s (> one step, {:.3} s)",
                    u.name,
                    j.joint,
                    s.robot.joint_torque,
                    j.longest_saturation,
                    j.longest_from,
                    allowed
                ));
            }
        }
    }
    Ok(ExecutionReport {
        engine: measured.engine,
        settle,
        clock: ExecutedClock {
            retimed: trajectory.retimed,
            duration: trajectory.duration,
            plan_duration: trajectory.plan_duration,
            knot_times: knots.clone(),
        },
        gains: GAINS,
        thresholds: THRESHOLDS,
        latch_gap: LATCH_GAP,
        saturation_allowed: allowed,
        passed: failures.is_empty(),
        failures,
        boxes,
        latches,
        units: measured.units,
        unstable_at: measured.unstable_at,
    })
}
