//! The `executability` section: joint speeds between knots and static joint
//! torques against the robot's limits (`src/motion/limits.rs` has the
//! equations), reported per unit and joint, and the stray of latched ends
//! from their box faces between knots (`contact_stray`,
//! [`super::contact_path`]). `joint_speed` and `joint_torque` count in
//! `passed` when the plan says it was made to hold them
//! ([`crate::output::plan::PolishSection`]); `contact_stray` never does.

use super::v3::g;
use super::Acc;
use crate::motion::{joint_speeds, joint_torques, plan_motions, JOINTS};
use crate::output::plan::{ExecutabilityReport, JointExtremes, Plan};

/// Names of the executability families, in report order.
pub const EXECUTABILITY_FAMILIES: [&str; 3] = ["joint_speed", "joint_torque", "contact_stray"];

fn nan_as_inf(v: f64) -> f64 {
    if v.is_nan() {
        f64::INFINITY
    } else {
        v
    }
}

/// The largest value of a series and its index (0 and `None` when empty).
fn peak(values: &[f64]) -> (f64, Option<usize>) {
    values
        .iter()
        .enumerate()
        .fold((0.0, None), |best, (i, &v)| {
            if best.1.is_none() || v > best.0 {
                (v, Some(i))
            } else {
                best
            }
        })
}

/// The executability section of a plan, or `None` when its frames cannot be
/// read (the `structure` family says why).
pub fn executability(plan: &Plan, tolerance: f64) -> Option<ExecutabilityReport> {
    let robot = &plan.scenario.robot;
    let motions = plan_motions(plan).ok()?;
    let torques: Vec<Vec<[f64; JOINTS]>> = plan
        .steps
        .iter()
        .map(|s| joint_torques(robot, plan.scenario.limits.gravity, s))
        .collect();
    let (w_lim, t_lim) = (robot.joint_speed, robot.joint_torque);
    let mut speed = Acc::new("joint_speed", true);
    let mut torque = Acc::new("joint_torque", true);
    let mut joints = Vec::with_capacity(motions.len() * JOINTS);
    for m in &motions {
        let l = m.unit;
        let w = joint_speeds(m);
        for k in 0..JOINTS {
            let mut e = JointExtremes {
                unit: l,
                joint: k + 1,
                max_speed: 0.0,
                speed_step: None,
                max_torque: 0.0,
                torque_knot: None,
            };
            let speeds: Vec<f64> = w.iter().map(|wt| nan_as_inf(wt[k])).collect();
            (e.max_speed, e.speed_step) = peak(&speeds);
            for (t, &v) in speeds.iter().enumerate() {
                speed.add(v - w_lim, || {
                    let j = k + 1;
                    format!(
                        "unit {l}, joint {j}, knots {t}→{}: {} rad/s (limit {} rad/s)",
                        t + 1,
                        g(v),
                        g(w_lim)
                    )
                });
            }
            let taus: Vec<f64> = torques
                .iter()
                .map(|tau| nan_as_inf(tau.get(l).map_or(0.0, |x| x[k])))
                .collect();
            (e.max_torque, e.torque_knot) = peak(&taus);
            for (t, &v) in taus.iter().enumerate() {
                torque.add(v - t_lim, || {
                    let j = k + 1;
                    format!(
                        "knot {t}, unit {l}, joint {j}: {} N·m (limit {} N·m)",
                        g(v),
                        g(t_lim)
                    )
                });
            }
            joints.push(e);
        }
    }
    let families = vec![
        speed.finish(tolerance),
        torque.finish(tolerance),
        super::contact_path::contact_stray(plan, tolerance),
    ];
    let counted = [
        ("joint_speed", plan.polish.joint_speed_enforced),
        ("joint_torque", plan.polish.joint_torque_enforced),
    ]
    .into_iter()
    .filter(|&(_, held)| held)
    .map(|(name, _)| name.to_string())
    .collect();
    Some(ExecutabilityReport {
        within_limits: families.iter().all(|f| f.passed),
        counted,
        joint_speed_limit: w_lim,
        joint_torque_limit: t_lim,
        angle_residual: motions.iter().map(|m| m.residual).fold(0.0, f64::max),
        families,
        joints,
    })
}
