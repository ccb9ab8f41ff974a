//! Polish on an ADMM iterate it cannot take knot by knot: the coupled tail
//! (the rest of the horizon as one NLP with the box dynamics) repairs it.

use std::sync::atomic::AtomicBool;

use limms::admm::{run, AdmmOutcome, AdmmSettings};
use limms::check::check_plan;
use limms::formulation::mip::MipFormulation;
use limms::formulation::BoxMode;
use limms::model::World;
use limms::planner::assemble;
use limms::polish::{default_settings, polish, PolishScope};
use limms::scenario::Scenario;
use limms::solve::highs::Highs;
use limms::solve::ripopt::Ripopt;

use crate::common::assert_box_inside_goal;

/// hardware-lift's first ADMM iterate that polishes knot by knot.
fn polished_iterate(s: &Scenario, world: &World) -> AdmmOutcome {
    let mut mip = MipFormulation::new(s, world);
    let mut found = None;
    run(
        s,
        world,
        &mut mip,
        &Highs,
        &Ripopt,
        &AdmmSettings::default(),
        &AtomicBool::new(false),
        &mut |_| {},
        &mut |o| {
            let p = polish(
                s,
                world,
                o,
                &Ripopt,
                &default_settings(),
                PolishScope::UntilFirstFailure,
            );
            let clean = p.failed_knot.is_none() && p.coupled_from.is_none();
            if clean {
                found = Some(o.clone());
            }
            clean
        },
    )
    .unwrap();
    found.expect("hardware-lift polishes knot by knot")
}

#[test]
fn a_box_held_out_of_the_arms_reach_is_repaired_by_the_coupled_tail() {
    let s = Scenario::load("hardware-lift").unwrap();
    let world = World::new(&s);
    let mut o = polished_iterate(&s, &world);
    // The last knot at which the arm holds the box in the air, at least 3
    // knots in (the tail starts 2 before it and never at knot 0).
    let k = (3..s.horizon)
        .rev()
        .find(|&t| o.modes[t].box_modes[0] != BoxMode::Stable)
        .expect("the arm carries the box");
    // Hold it there 1 m above where the LP's dynamics put it: more than the
    // unit's 0.986 m length from any point it could reach the box from.
    let lp_z = o.mip_box_position[k][0][2];
    o.mip_box_position[k][0][2] += 1.0;

    let knot_by_knot = polish(
        &s,
        &world,
        &o,
        &Ripopt,
        &default_settings(),
        PolishScope::AllKnots,
    );
    assert_eq!(
        knot_by_knot.failed_knot,
        Some(k),
        "{:?}",
        knot_by_knot.status
    );

    let pol = polish(
        &s,
        &world,
        &o,
        &Ripopt,
        &default_settings(),
        PolishScope::UntilFirstFailure,
    );
    assert_eq!(pol.failed_knot, None, "{:?}", pol.status);
    assert_eq!(pol.coupled_from, Some(k - 2));
    // The tail moved the box by its dynamics, not to the held position.
    let z = pol.states[k].box_position[0][2];
    assert!((z - (lp_z + 1.0)).abs() > 0.5, "box at z = {z}");

    let plan = assemble(&s, &o, &pol, None);
    let report = check_plan(&plan, 1e-6);
    assert!(report.passed, "{report:?}");
    assert_box_inside_goal(
        &s,
        plan.steps.last().unwrap().boxes[0].position,
        "hardware-lift",
    );
}
