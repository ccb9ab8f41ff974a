//! Executable motions: the joint angles a unit runs, its joint-level limits
//! (speed, static torque), and the trajectory export (`limms export`).
//!
//! - [`joint_angles`]: θ₁…θ₆ from a unit's frames, forward kinematics, and
//!   the unwrapped per-unit motion over the knots (the zero configuration
//!   and the latch gauge are defined there).
//! - [`limits`]: joint speeds between knots and static joint torques.
//! - [`trajectory`]: the plan sampled at a rate with smooth (cubic Hermite)
//!   interpolation, latch events, CSV / JSON writers.
//! - [`retiming`]: the shared clock that stretches the intervals too fast
//!   for the joint speed limit (except where a box flies or is released).
//!
//! The checker reports the limits in its `executability` section
//! (`check::executability`); they do not decide whether a plan passes.

pub mod joint_angles;
pub mod limits;
pub mod retiming;
pub mod rotation;
pub mod trajectory;

pub use joint_angles::{
    forward_kinematics, plan_motions, plan_motions_with_sub_knots, recover_joint_angles,
    sub_knot_time, unit_motion, unit_motion_with_sub_knots, Angles, KnotAngles, Pose, UnitMotion,
    JOINTS,
};
pub use limits::{joint_speeds, joint_torques, supports, Support, SupportKind};
pub use retiming::{Clock, Timing};
pub use trajectory::{write_trajectory, Trajectory};
