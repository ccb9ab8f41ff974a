//! The `executability` section: joint speeds between knots and static joint
//! torques against the robot's limits (`src/motion/limits.rs` has the
//! equations). Reported per unit and joint; not counted in `passed`.

use super::v3::g;
use super::Acc;
use crate::motion::{joint_speeds, joint_torques, plan_motions, JOINTS};
use crate::output::plan::{ExecutabilityReport, JointExtremes, Plan};

/// Names of the executability families, in report order.
pub const EXECUTABILITY_FAMILIES: [&str; 2] = ["joint_speed", "joint_torque"];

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
            for (t, wt) in w.iter().enumerate() {
                let v = if wt[k].is_nan() { f64::INFINITY } else { wt[k] };
                if e.speed_step.is_none() || v > e.max_speed {
                    (e.max_speed, e.speed_step) = (v, Some(t));
                }
                speed.add(v - w_lim, || {
                    format!(
                        "unit {l}, joint {}, knots {t}→{}: {} rad/s (limit {} rad/s)",
                        k + 1,
                        t + 1,
                        g(v),
                        g(w_lim)
                    )
                });
            }
            for (t, tau) in torques.iter().enumerate() {
                let v = tau.get(l).map_or(0.0, |x| x[k]);
                let v = if v.is_nan() { f64::INFINITY } else { v };
                if e.torque_knot.is_none() || v > e.max_torque {
                    (e.max_torque, e.torque_knot) = (v, Some(t));
                }
                torque.add(v - t_lim, || {
                    format!(
                        "knot {t}, unit {l}, joint {}: {} N·m (limit {} N·m)",
                        k + 1,
                        g(v),
                        g(t_lim)
                    )
                });
            }
            joints.push(e);
        }
    }
    let families = vec![speed.finish(tolerance), torque.finish(tolerance)];
    Some(ExecutabilityReport {
        within_limits: families.iter().all(|f| f.passed),
        joint_speed_limit: w_lim,
        joint_torque_limit: t_lim,
        angle_residual: motions.iter().map(|m| m.residual).fold(0.0, f64::max),
        families,
        joints,
    })
}
