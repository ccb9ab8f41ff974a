//! Physics pre-checks run before any solver: they catch scenarios that no
//! plan can satisfy and say why, with numbers.

use crate::error::{Error, Infeasibility};
use crate::model::World;
use crate::scenario::Scenario;
use crate::Result;

/// Fails with an [`Error::Infeasible`] when a scenario is certainly infeasible.
pub fn precheck(s: &Scenario) -> Result<()> {
    let fmax = s.limits.force_max;
    let units = s.units.count;
    let world = World::new(s);
    for (i, b) in s.boxes.iter().enumerate() {
        let weight = b.mass * s.limits.gravity;
        let available = units.min(crate::model::BOX_FACES) as f64 * fmax;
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
                    units.min(crate::model::BOX_FACES), fmax
                ),
            }));
        }
    }
    Ok(())
}
