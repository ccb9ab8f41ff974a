//! A plan's joint-space motion with its refined gait spliced in: within
//! each refined segment the legs follow the gait's sub-steps instead of the
//! plan's knots. The gait starts in the plan's configuration at the
//! segment's first knot; at its later knots it has the plan's body and
//! feet, but a leg may reach its face in another configuration, from which
//! the motion goes on to the plan's next knot. `limms export --rate`
//! samples these motions when a `gait.json` lies beside the plan.

use super::Gait;
use crate::check::gait::check_gait;
use crate::motion::{plan_motions_with_sub_knots, Pose, Timing, Trajectory, UnitMotion};
use crate::output::plan::Plan;
use crate::{Error, Result};

/// `Ok` when the gait belongs to the plan and can be read (its `structure`
/// family holds); otherwise an error naming the problem.
pub fn require_readable(plan: &Plan, gait: &Gait, origin: &str) -> Result<()> {
    let report = check_gait(plan, gait, 1e-6);
    match report.families.first() {
        Some(f) if f.passed => Ok(()),
        Some(f) => Err(Error::Plan(format!(
            "{origin}: not a gait of this plan: {}",
            f.worst
        ))),
        None => Err(Error::Plan(format!(
            "{origin}: the gait check found no families"
        ))),
    }
}

/// Every unit's [`UnitMotion`] through the plan's sub-knots
/// (`motion::plan_motions_with_sub_knots`), with each leg's
/// knots of every segment replaced by the segment's sub-steps (base frame at
/// the gait's point 0, the gait's angles). The gait must be readable
/// ([`require_readable`]).
pub fn motions_with_gait(plan: &Plan, gait: &Gait) -> Result<Vec<UnitMotion>> {
    require_readable(plan, gait, "gait")?;
    let mut motions = plan_motions_with_sub_knots(plan)?;
    for seg in &gait.segments {
        let (ta, tb) = (
            plan.steps[seg.first_knot].time,
            plan.steps[seg.last_knot].time,
        );
        for (n, leg) in seg.legs.iter().enumerate() {
            let m = &mut motions[leg.unit];
            let from = m.times.partition_point(|&t| t < ta);
            let to = m.times.partition_point(|&t| t <= tb);
            let subs = &seg.substeps;
            m.times.splice(from..to, subs.iter().map(|s| s.time));
            m.angles
                .splice(from..to, subs.iter().map(|s| s.legs[n].angles));
            m.base.splice(
                from..to,
                subs.iter().map(|s| Pose {
                    position: s.legs[n].points[0],
                    rotation: s.legs[n].base_rotation,
                }),
            );
        }
    }
    Ok(motions)
}

/// The plan sampled at `rate` Hz with its gait spliced in
/// ([`motions_with_gait`], `Trajectory::from_motions_with_timing`), on the
/// clock `timing` asks for (retimed to the joint speed limit, or the plan's).
pub fn gait_trajectory(plan: &Plan, gait: &Gait, rate: f64, timing: Timing) -> Result<Trajectory> {
    Trajectory::from_motions_with_timing(plan, &motions_with_gait(plan, gait)?, rate, timing)
}
