//! The robot and a plan in the formats robotics tools read (README "URDF
//! and MuJoCo", docs/outputs.md):
//!
//! - [`urdf`]: one LIMMS unit and every box of a scenario as URDF files;
//! - [`mjcf`]: a MuJoCo scene of a plan — environment, units, boxes, one
//!   keyframe per knot and the latch schedule;
//! - [`xml`]: the small XML writer both use.
//!
//! Both describe a link the same way ([`link_inertial`]): a solid cylinder
//! of radius [`LINK_RADIUS`] along the link axis (local x), from the joint
//! frame to the next one, with the link's mass ([`Robot::link_mass`]) at its
//! midpoint. The radius is an assumption (the prototype's geometry is not
//! public).

pub mod mjcf;
pub mod urdf;
pub mod xml;

use std::path::{Path, PathBuf};

use crate::check::v3::V3;
use crate::motion::joint_angles::joint_axis;
use crate::motion::rotation::{axis_of, IDENTITY};
use crate::motion::{plan_motions_with_sub_knots, write_trajectory, Timing, Trajectory};
use crate::output::plan::Plan;
use crate::output::write_atomic;
use crate::scenario::Robot;
use crate::Result;

/// What `limms export` writes; `None` skips that format.
#[derive(Debug, Clone, Copy, Default)]
pub struct ExportRequest<'a> {
    /// Joint trajectories: sample rate (Hz) and output directory
    /// (`motion::trajectory`).
    pub trajectory: Option<(f64, &'a Path)>,
    /// The clock of the joint trajectories: retimed to the joint speed
    /// limit (the default) or the plan's (`motion::retiming`).
    pub timing: Timing,
    /// Directory of the URDF files ([`urdf::write_urdf`]).
    pub urdf: Option<&'a Path>,
    /// File of the MuJoCo scene ([`mjcf::scene`]).
    pub mjcf: Option<&'a Path>,
}

/// What [`export`] wrote.
#[derive(Debug, Clone)]
pub struct Exported {
    /// Every file written: URDF files, the MJCF scene, then the trajectories.
    pub files: Vec<PathBuf>,
    /// The sampled trajectories, when requested.
    pub trajectory: Option<Trajectory>,
    /// The MJCF scene, when requested.
    pub scene: Option<mjcf::MjcfScene>,
}

/// Exports a well-formed plan (`check::require_well_formed`) in the
/// requested formats. Everything is computed before anything is written, so
/// bad input (a sample rate out of range, unreadable frames) writes
/// nothing; each file is written atomically.
pub fn export(plan: &Plan, request: &ExportRequest) -> Result<Exported> {
    export_with_gait(plan, None, request)
}

/// [`export`], with the joint trajectories following a refined gait where
/// one is given (`gait::motion::motions_with_gait`; the gait must belong to
/// the plan), on the request's clock.
pub fn export_with_gait(
    plan: &Plan,
    gait: Option<&crate::gait::Gait>,
    request: &ExportRequest,
) -> Result<Exported> {
    let trajectory = request
        .trajectory
        .map(|(rate, _)| {
            let motions = match gait {
                Some(g) => crate::gait::motion::motions_with_gait(plan, g)?,
                None => plan_motions_with_sub_knots(plan)?,
            };
            Trajectory::from_motions_with_timing(plan, &motions, rate, request.timing)
        })
        .transpose()?;
    let scene = request.mjcf.map(|_| mjcf::scene(plan)).transpose()?;
    let mut files = Vec::new();
    if let Some(dir) = request.urdf {
        files.extend(urdf::write_urdf(dir, &plan.scenario)?);
    }
    if let (Some(file), Some(scene)) = (request.mjcf, &scene) {
        write_atomic(file, scene.xml.as_bytes())?;
        files.push(file.to_path_buf());
    }
    if let (Some((_, dir)), Some(traj)) = (request.trajectory, &trajectory) {
        files.extend(write_trajectory(dir, traj)?);
    }
    Ok(Exported {
        files,
        trajectory,
        scene,
    })
}

/// Radius of the cylinder that stands for every link (visual, collision
/// and inertia), m. An assumption: the prototype's geometry is not public.
pub const LINK_RADIUS: f64 = 0.03;

/// Mass properties of a link or a box, in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the body frame, m.
    pub com: V3,
    /// Principal moments of inertia about the centre of mass, along the
    /// body axes x, y, z, kg·m².
    pub diagonal: V3,
}

/// Link `j` (0…6): a solid cylinder of radius [`LINK_RADIUS`] and length
/// ℓ_j along x, mass m_j at (ℓ_j/2, 0, 0): I_xx = m r²/2,
/// I_yy = I_zz = m (3r² + ℓ²)/12.
pub fn link_inertial(robot: &Robot, j: usize) -> Inertial {
    let (m, l, r) = (robot.link_mass(j), robot.link_lengths[j], LINK_RADIUS);
    let side = m * (3.0 * r * r + l * l) / 12.0;
    Inertial {
        mass: m,
        com: [l / 2.0, 0.0, 0.0],
        diagonal: [m * r * r / 2.0, side, side],
    }
}

/// A solid box of edge lengths `size` and mass `mass`, centred on its frame:
/// I_xx = m (b² + c²)/12 and so on.
pub fn box_inertial(mass: f64, size: [f64; 3]) -> Inertial {
    let [a, b, c] = size.map(|s| s * s);
    Inertial {
        mass,
        com: [0.0; 3],
        diagonal: [b + c, a + c, a + b].map(|s| mass * s / 12.0),
    }
}

/// The axis joint `k` (1…6) turns about, in the frame of link k−1 (which is
/// link k's frame at θ_k = 0): x for a twist, z for a bend joint.
pub fn joint_axis_vector(robot: &Robot, k: usize) -> V3 {
    axis_of(&IDENTITY, joint_axis(robot, k))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn link_inertia_is_the_solid_cylinder() {
        let robot = Robot::default();
        let i = link_inertial(&robot, 2);
        let m = robot.link_mass(2);
        assert!((i.mass - 4.14 * 0.33 / 0.986).abs() < 1e-12);
        assert_eq!(i.com, [0.165, 0.0, 0.0]);
        assert!((i.diagonal[0] - m * 0.03 * 0.03 / 2.0).abs() < 1e-15);
        assert!((i.diagonal[1] - m * (3.0 * 0.0009 + 0.33 * 0.33) / 12.0).abs() < 1e-15);
        assert_eq!(i.diagonal[1], i.diagonal[2]);
    }

    #[test]
    fn cube_inertia_and_joint_axes() {
        let i = box_inertial(0.5, [0.3, 0.3, 0.3]);
        for d in i.diagonal {
            assert!((d - 0.5 * 0.18 / 12.0).abs() < 1e-15);
        }
        let robot = Robot::default();
        assert_eq!(joint_axis_vector(&robot, 1), [1.0, 0.0, 0.0]);
        assert_eq!(joint_axis_vector(&robot, 3), [0.0, 0.0, 1.0]);
    }
}
