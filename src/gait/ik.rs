//! Inverse kinematics of one leg of a quadruped: the base orientation R₀ and
//! joint angles θ₁…θ₆ that put the unit's base end (frame 0, the foot) at a
//! given point p_f and its tip latch (frame 7) on the box face anchor
//! p_B + o[s], with the tip's outward axis x₆ = −n_s (into the face); the
//! latch is radially symmetric, so rotation about n_s is free.
//!
//! The chain has 9 parameters (R₀: 3, θ: 6) for 5 task equations (tip
//! position 3, direction 2), so the solution is chosen: a Levenberg–Marquardt
//! solve of
//!
//! ```text
//! min ‖p₇ − a‖² + (s_d ‖x₆ − d‖)² + Σ_j max(0, z_floor − z_j)²
//!     + w² (‖θ − θ_ref‖² + ‖log(R_refᵀR₀)‖²)
//! ```
//!
//! from the previous sub-step's solution (the crawl also takes it as the
//! reference: continuity), where the floor rows keep frames 1…7
//! [`FLOOR_MARGIN`] above the floor, or at their starting height when that
//! is lower, followed by
//! minimum-norm Gauss–Newton steps on the task rows alone, which bring the
//! tip to the anchor to ≤ 1e-9 m. Forward kinematics is
//! [`crate::motion::forward_kinematics`]; derivatives are forward
//! differences.

use crate::check::v3::{add, dist, norm, scale, sub, V3};
use crate::model::FRAMES;
use crate::motion::rotation::{axis_of, mul, transpose, Axis, M3};
use crate::motion::{forward_kinematics, Angles, Pose, JOINTS};
use crate::output::plan::Frame;
use crate::scenario::Robot;

/// Parameters of the chain: a rotation vector applied to R₀ (3), then θ (6).
const PARAMS: usize = 3 + JOINTS;
/// Scale of the direction residual, m per unit of ‖x₆ − d‖.
const DIRECTION_SCALE: f64 = 0.1;
/// Weight w of the regularisation towards the reference configuration.
const REGULARISATION: f64 = 1e-2;
/// The least-squares stage keeps joints this far above the floor, m, so
/// the task-only stage that follows (which never goes below the floor)
/// has room.
const FLOOR_MARGIN: f64 = 0.02;
/// In the task-only stage, frames lower than this above the floor are held
/// there (m).
const FLOOR_ACTIVE: f64 = 1e-3;
/// Forward-difference step of the Jacobian.
const STEP: f64 = 1e-7;
/// The task is solved when tip position and direction errors are below this.
pub const TASK_TOLERANCE: f64 = 1e-9;

/// What one leg must do at a sub-step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegTask {
    /// p_f: the foot (frame 0) position, m.
    pub foot: V3,
    /// a = p_B + o[s]: the box face anchor the tip latches to, m.
    pub anchor: V3,
    /// d = −n_s: the tip's outward direction.
    pub direction: V3,
    /// Height of the floor the joints must stay above, m.
    pub floor: f64,
}

/// A leg's configuration: the base frame (at the foot) and θ₁…θ₆.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegPose {
    /// Base orientation R₀ (the base position is the foot).
    pub base: M3,
    /// θ₁…θ₆, rad, unwrapped (continuous over sub-steps).
    pub angles: Angles,
}

impl LegPose {
    /// The 8 frames of this pose with the foot at `foot`.
    pub fn frames(&self, robot: &Robot, foot: V3) -> Vec<Frame> {
        let base = Pose {
            position: foot,
            rotation: self.base,
        };
        forward_kinematics(robot, &base, &self.angles)
    }

    /// The pose moved by parameter step `delta` (rotation vector on R₀, then θ).
    fn step(&self, delta: &[f64; PARAMS]) -> LegPose {
        let rot = mul(&self.base, &rotation_vector([delta[0], delta[1], delta[2]]));
        LegPose {
            base: rot,
            angles: std::array::from_fn(|k| self.angles[k] + delta[3 + k]),
        }
    }
}

/// exp of the skew matrix of φ (Rodrigues).
pub fn rotation_vector(phi: V3) -> M3 {
    let th = norm(phi);
    let k = if th > 0.0 { scale(phi, 1.0 / th) } else { phi };
    let (s, c) = (th.sin(), 1.0 - th.cos());
    let kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    let kk = mul(&kx, &kx);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| f64::from(u8::from(i == j)) + s * kx[i][j] + c * kk[i][j])
    })
}

/// The rotation vector of a rotation near the identity (vee of its skew part).
fn small_log(r: &M3) -> V3 {
    [
        0.5 * (r[2][1] - r[1][2]),
        0.5 * (r[0][2] - r[2][0]),
        0.5 * (r[1][0] - r[0][1]),
    ]
}

/// Why a leg cannot be placed.
#[derive(Debug, Clone, PartialEq)]
pub enum IkFailure {
    /// The anchor is farther from the foot than the chain reaches.
    OutOfReach {
        /// Distance from the foot to frame 6 of the latched tip, m.
        distance: f64,
        /// Length of links 0…5, m.
        reach: f64,
    },
    /// The solver ended with this task error (m) above [`TASK_TOLERANCE`].
    NotConverged(f64),
}

impl std::fmt::Display for IkFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IkFailure::OutOfReach { distance, reach } => write!(
                f,
                "the box face is {distance:.3} m from the foot, beyond the {reach:.3} m the chain reaches"
            ),
            IkFailure::NotConverged(e) => {
                write!(f, "the leg's inverse kinematics ended {e:.2e} m off its box face")
            }
        }
    }
}

/// Residual rows of the task: tip position (3), then scaled direction (3).
fn task_rows_of(task: &LegTask, frames: &[Frame], out: &mut Vec<f64>) {
    let tip = sub(frames[FRAMES - 1].position, task.anchor);
    let dir = sub(
        axis_of(&frames[FRAMES - 2].rotation, Axis::X),
        task.direction,
    );
    out.extend(tip);
    out.extend(scale(dir, DIRECTION_SCALE));
}

/// The heights frames 1…7 are kept above in the least-squares stage:
/// [`FLOOR_MARGIN`] over the floor, or the frame's height in `start` when
/// that is lower (a link that starts near the floor may stay there, so the
/// solve does not jump to lift it).
fn floor_targets(robot: &Robot, task: &LegTask, start: &LegPose) -> [f64; FRAMES - 1] {
    let frames = start.frames(robot, task.foot);
    std::array::from_fn(|j| {
        (task.floor + FLOOR_MARGIN).min(frames[j + 1].position[2].max(task.floor))
    })
}

/// All residual rows: task, floor (frames 1…7 above `floor`), regularisation
/// (θ, R₀).
fn all_rows(
    robot: &Robot,
    task: &LegTask,
    pose: &LegPose,
    reference: &LegPose,
    floor: &[f64; FRAMES - 1],
    w: f64,
) -> Vec<f64> {
    let frames = pose.frames(robot, task.foot);
    let mut r = Vec::with_capacity(6 + 7 + PARAMS);
    task_rows_of(task, &frames, &mut r);
    r.extend(
        frames[1..]
            .iter()
            .zip(floor)
            .map(|(f, z)| (z - f.position[2]).max(0.0)),
    );
    r.extend((0..JOINTS).map(|k| w * (pose.angles[k] - reference.angles[k])));
    let rel = mul(&transpose(&reference.base), &pose.base);
    r.extend(small_log(&rel).map(|v| w * v));
    r
}

fn task_only(robot: &Robot, task: &LegTask, pose: &LegPose) -> Vec<f64> {
    let mut r = Vec::with_capacity(6);
    task_rows_of(task, &pose.frames(robot, task.foot), &mut r);
    r
}

/// Forward-difference Jacobian of `rows` at `pose`, one column per parameter.
fn jacobian(rows: &dyn Fn(&LegPose) -> Vec<f64>, pose: &LegPose, r0: &[f64]) -> Vec<Vec<f64>> {
    (0..PARAMS)
        .map(|i| {
            let mut d = [0.0; PARAMS];
            d[i] = STEP;
            let r = rows(&pose.step(&d));
            r.iter().zip(r0).map(|(a, b)| (a - b) / STEP).collect()
        })
        .collect()
}

fn sq(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Solves `a x = b` (dense, partial pivoting); `None` when singular.
pub fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for i in c + 1..n {
            let f = a[i][c] / a[c][c];
            for j in c..n {
                a[i][j] -= f * a[c][j];
            }
            b[i] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|j| a[i][j] * x[j]).sum();
        x[i] = (b[i] - s) / a[i][i];
    }
    Some(x)
}

/// How deep the lowest of frames 1…7 lies below the task's floor, m
/// (negative: its height above it).
fn penetration(robot: &Robot, task: &LegTask, pose: &LegPose) -> f64 {
    pose.frames(robot, task.foot)[1..]
        .iter()
        .map(|f| task.floor - f.position[2])
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The task error of a pose: max of ‖p₇ − a‖ and ‖x₆ − d‖.
pub fn task_error(robot: &Robot, task: &LegTask, pose: &LegPose) -> f64 {
    let frames = pose.frames(robot, task.foot);
    let dir = sub(
        axis_of(&frames[FRAMES - 2].rotation, Axis::X),
        task.direction,
    );
    dist(frames[FRAMES - 1].position, task.anchor).max(norm(dir))
}

/// (distance from the foot to the wrist, frame 6, of a latch on the task's
/// anchor; the length of links 0…5 that must span it), m.
pub fn wrist_distance(robot: &Robot, task: &LegTask) -> (f64, f64) {
    let last = robot.link_lengths[FRAMES - 2];
    let reach: f64 = robot.link_lengths[..FRAMES - 2].iter().sum();
    let wrist = add(task.anchor, scale(task.direction, -last));
    (dist(wrist, task.foot), reach)
}

/// Places a leg for `task`, starting from `start` and preferring `reference`
/// (see the module doc).
pub fn solve_leg(
    robot: &Robot,
    task: &LegTask,
    start: &LegPose,
    reference: &LegPose,
) -> Result<LegPose, IkFailure> {
    let (distance, reach) = wrist_distance(robot, task);
    if distance > reach {
        return Err(IkFailure::OutOfReach { distance, reach });
    }
    let mut pose = *start;
    let floor = floor_targets(robot, task, start);
    // Levenberg–Marquardt with a decreasing regularisation weight: the
    // first solve picks the configuration, the later ones tighten the task.
    for w in [REGULARISATION, REGULARISATION * 1e-2, REGULARISATION * 1e-4] {
        let rows = |p: &LegPose| all_rows(robot, task, p, reference, &floor, w);
        let mut r = rows(&pose);
        let mut mu = 1e-3;
        for _ in 0..40 {
            let j = jacobian(&rows, &pose, &r);
            let a: Vec<Vec<f64>> = (0..PARAMS)
                .map(|p| {
                    (0..PARAMS)
                        .map(|q| {
                            let jtj: f64 = j[p].iter().zip(&j[q]).map(|(x, y)| x * y).sum();
                            jtj + if p == q { mu } else { 0.0 }
                        })
                        .collect()
                })
                .collect();
            let g: Vec<f64> = (0..PARAMS)
                .map(|p| -j[p].iter().zip(&r).map(|(x, y)| x * y).sum::<f64>())
                .collect();
            let Some(delta) = solve_dense(a, g) else {
                break;
            };
            let delta: [f64; PARAMS] = std::array::from_fn(|i| delta[i]);
            let trial = pose.step(&delta);
            let rt = rows(&trial);
            if sq(&rt) < sq(&r) {
                let gain = sq(&r) - sq(&rt);
                pose = trial;
                r = rt;
                mu = (mu / 3.0).max(1e-12);
                if gain < 1e-28 || delta.iter().all(|d| d.abs() < 1e-13) {
                    break;
                }
            } else {
                mu *= 4.0;
                if mu > 1e6 {
                    break;
                }
            }
        }
    }
    // Minimum-norm (damped) Gauss–Newton on the task rows alone; a step is
    // taken only when it lowers the task error.
    let task_rows = |p: &LegPose| task_only(robot, task, p);
    let mut rt = task_rows(&pose);
    let mut lambda = 1e-12;
    for _ in 0..60 {
        if sq(&rt).sqrt() < 1e-13 {
            break;
        }
        // The frames within FLOOR_ACTIVE of the floor join the task as rows
        // that hold them at their height (not below the floor): the step
        // then slides along the floor instead of stopping at it.
        let active: Vec<(usize, f64)> = pose.frames(robot, task.foot)[1..]
            .iter()
            .enumerate()
            .filter(|(_, f)| f.position[2] < task.floor + FLOOR_ACTIVE)
            .map(|(j, f)| (j + 1, f.position[2].max(task.floor)))
            .collect();
        let rows = |p: &LegPose| {
            let frames = p.frames(robot, task.foot);
            let mut r = Vec::with_capacity(6 + active.len());
            task_rows_of(task, &frames, &mut r);
            r.extend(active.iter().map(|&(j, z)| frames[j].position[2] - z));
            r
        };
        let r0 = rows(&pose);
        let j = jacobian(&rows, &pose, &r0);
        let m = r0.len();
        let jjt: Vec<Vec<f64>> = (0..m)
            .map(|a| {
                (0..m)
                    .map(|b| {
                        let s: f64 = (0..PARAMS).map(|p| j[p][a] * j[p][b]).sum();
                        s + if a == b { lambda } else { 0.0 }
                    })
                    .collect()
            })
            .collect();
        let Some(y) = solve_dense(jjt, r0.iter().map(|x| -x).collect()) else {
            break;
        };
        let delta: [f64; PARAMS] =
            std::array::from_fn(|p| (0..m).map(|a| j[p][a] * y[a]).sum::<f64>());
        // A small step only (no jump across a singularity), and never into
        // the floor.
        let size = delta.iter().map(|d| d * d).sum::<f64>().sqrt();
        let delta = delta.map(|d| d * (5e-2 / size).min(1.0));
        let trial = pose.step(&delta);
        let r_trial = task_rows(&trial);
        if sq(&r_trial) < sq(&rt)
            && penetration(robot, task, &trial) <= penetration(robot, task, &pose).max(0.0)
        {
            pose = trial;
            rt = r_trial;
            lambda = (lambda / 10.0).max(1e-14);
        } else {
            lambda *= 100.0;
            if lambda > 1.0 {
                break;
            }
        }
    }
    let error = task_error(robot, task, &pose);
    if error > TASK_TOLERANCE {
        tracing::trace!(
            "ik: start error {:.3e} rows {:?}\n    end error {:.3e} rows {:?}",
            task_error(robot, task, start),
            all_rows(robot, task, start, reference, &floor, REGULARISATION),
            error,
            all_rows(robot, task, &pose, reference, &floor, REGULARISATION)
        );
    }
    if error <= TASK_TOLERANCE {
        Ok(pose)
    } else {
        Err(IkFailure::NotConverged(error))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::rotation::{about, IDENTITY};

    #[test]
    fn rotation_vector_is_a_rotation_about_its_axis() {
        let r = rotation_vector([0.0, 0.0, 0.7]);
        let z = about(Axis::Z, 0.7);
        for i in 0..3 {
            for j in 0..3 {
                assert!((r[i][j] - z[i][j]).abs() < 1e-15);
            }
        }
        assert_eq!(rotation_vector([0.0; 3]), IDENTITY);
    }

    #[test]
    fn a_leg_reaches_a_face_anchor_from_the_floor() {
        let robot = Robot::default();
        // A bent leg: foot 0.4 m in front of a +x face at 0.3 m height.
        let task = LegTask {
            foot: [0.55, 0.0, 0.0],
            anchor: [0.15, 0.0, 0.3],
            direction: [-1.0, 0.0, 0.0],
            floor: 0.0,
        };
        let start = LegPose {
            base: mul(&about(Axis::Z, std::f64::consts::PI), &about(Axis::X, 0.0)),
            angles: [0.0, 0.8, 0.8, -0.8, -0.8, 0.0],
        };
        let pose = solve_leg(&robot, &task, &start, &start).expect("reachable");
        assert!(task_error(&robot, &task, &pose) < 1e-10);
        let frames = pose.frames(&robot, task.foot);
        assert_eq!(frames[0].position, task.foot);
        assert!(frames.iter().all(|f| f.position[2] > -1e-9));
        let far = LegTask {
            foot: [1.5, 0.0, 0.0],
            ..task
        };
        assert!(matches!(
            solve_leg(&robot, &far, &start, &start),
            Err(IkFailure::OutOfReach { .. })
        ));
    }
}
