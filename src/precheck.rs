//! Physics pre-checks run before any solver: they catch scenarios that no
//! plan can satisfy and say why, with numbers.

use crate::error::{Error, Infeasibility};
use crate::formulation::BoxMode;
use crate::model::{World, BOX_FACES};
use crate::scenario::{RuleKind, RuleTarget, Scenario};
use crate::Result;

/// Fails with an [`Error::Infeasible`] when a scenario is certainly infeasible.
pub fn precheck(s: &Scenario) -> Result<()> {
    let world = World::new(s);
    load(s, &world)?;
    rise(s, &world)?;
    Ok(())
}

/// The smallest number of units for which [`precheck`] finds nothing (at
/// least 1; the whole team when even that fails).
pub fn smallest_team(s: &Scenario) -> usize {
    (1..=s.units.count)
        .find(|&k| {
            let mut t = s.clone();
            t.units.count = k;
            // Rules about units the smaller team lacks do not apply to it.
            t.require.retain(|r| r.unit.is_none_or(|l| l < k));
            t.forbid.retain(|r| r.unit.is_none_or(|l| l < k));
            precheck(&t).is_ok()
        })
        .unwrap_or(s.units.count)
}

fn load(s: &Scenario, world: &World) -> Result<()> {
    let fmax = s.limits.force_max;
    let units = s.units.count;
    for (i, b) in s.boxes.iter().enumerate() {
        let weight = b.mass * s.limits.gravity;
        let available = units.min(BOX_FACES) as f64 * fmax;
        let start = world
            .regions
            .iter()
            .any(|r| r.contains(b.start, 1e-9) && r.contains(world.goals[i].centroid(), 1e-9));
        // A box that must leave its start needs to be lifted or carried at some point.
        if weight > available && !start {
            return Err(Error::Infeasible(Infeasibility {
                family: "load vs f_max".into(),
                detail: format!(
                    "box `{}` weighs {:.1} N ({} kg × {} m/s²) but {} unit(s) on at most 4 anchors provide at most {:.1} N ({} × f_max = {} N)",
                    b.name, weight, b.mass, s.limits.gravity, units, available,
                    units.min(BOX_FACES), fmax
                ),
            }));
        }
    }
    Ok(())
}

/// Whether a `[[forbid]]` rule excludes box mode `mode` of box `b` at every knot.
fn forbidden_throughout(s: &Scenario, b: usize, mode: BoxMode) -> Option<String> {
    let rules = s.mode_rules("scenario").ok()?;
    rules
        .iter()
        .find(|r| {
            r.kind == RuleKind::Forbid
                && r.target == RuleTarget::Box(b, mode)
                && r.covers_all(s.horizon)
        })
        .map(|r| r.label())
}

/// A box whose goal lies higher than its start must accelerate upwards at
/// some knot (it starts at rest, and only an upward velocity raises it), so
/// the contact forces must exceed its weight then. Arms need an environment
/// anchor each (add-arms extend a chain, they do not add one), so at most
/// min(units, anchors, 4) of them hold a box; a quadruped has exactly 4 legs.
fn rise(s: &Scenario, world: &World) -> Result<()> {
    let fmax = s.limits.force_max;
    let units = s.units.count;
    for (i, b) in s.boxes.iter().enumerate() {
        if !b.goal.required {
            continue;
        }
        let (goal_lo, _) = world.goals[i].bounds();
        let lowest_goal_centre = goal_lo[2] + b.size[2] / 2.0;
        if lowest_goal_centre <= b.start[2] + 1e-9 {
            continue;
        }
        let weight = b.mass * s.limits.gravity;
        let arms = units.min(s.anchors.len()).min(BOX_FACES);
        let arms_forbidden = forbidden_throughout(s, i, BoxMode::Manipulated);
        let quad_forbidden = forbidden_throughout(s, i, BoxMode::QuadrupedBody);
        let arm_force = if arms_forbidden.is_some() {
            0.0
        } else {
            arms as f64 * fmax
        };
        let quad_possible = quad_forbidden.is_none() && units >= BOX_FACES;
        let quad_force = if quad_possible {
            BOX_FACES as f64 * fmax
        } else {
            0.0
        };
        if arm_force.max(quad_force) > weight {
            continue;
        }
        let arms_text = match &arms_forbidden {
            Some(rule) => format!("manipulation is forbidden ({rule})"),
            None => format!(
                "at most {arms} arm(s) can hold it (one per environment anchor: {} anchor(s), {} unit(s)), {arms} × {fmax} N = {arm_force:.1} N",
                s.anchors.len(),
                units
            ),
        };
        let quad_text = match (&quad_forbidden, units >= BOX_FACES) {
            (Some(rule), _) => format!("quadruped_body is forbidden ({rule})"),
            (None, false) => format!("a quadruped needs 4 units, the scenario has {units}"),
            (None, true) => format!("4 legs give 4 × {fmax} N = {quad_force:.1} N"),
        };
        return Err(Error::Infeasible(Infeasibility {
            family: "load vs f_max".into(),
            detail: format!(
                "box `{}` must rise from z = {:.2} m to at least {:.2} m (its goal), which needs an upward force above its weight {:.1} N ({} kg × {} m/s²) at some knot; {arms_text}; {quad_text}",
                b.name, b.start[2], lowest_goal_centre, weight, b.mass, s.limits.gravity
            ),
        }));
    }
    Ok(())
}
