//! Polish on an ADMM iterate it cannot take knot by knot: the coupled tail
//! (the rest of the horizon as one NLP with the box dynamics) repairs it.

use std::sync::atomic::AtomicBool;

use limms::admm::{run, AdmmOutcome, AdmmSettings};
use limms::check::check_plan;
use limms::formulation::mip::MipFormulation;
use limms::formulation::BoxMode;
use limms::model::World;
use limms::planner::assemble;
use limms::polish::{default_settings, polish, JointSpeed, PolishScope};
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
                JointSpeed::Report,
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
        JointSpeed::Report,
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
        JointSpeed::Report,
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

/// tests/scenarios/two-boxes.toml with no units: the collision rows are the
/// two boxes' only.
fn two_boxes_alone() -> Scenario {
    let mut s = Scenario::from_toml(
        include_str!("../scenarios/two-boxes.toml"),
        "two-boxes.toml",
    )
    .unwrap();
    s.units.count = 0;
    s
}

/// The modes of a knot of [`two_boxes_alone`]: both boxes in the room, with
/// these modes, path region and pair sides.
fn two_box_modes(
    box_modes: [BoxMode; 2],
    sides: Vec<(usize, usize, usize, f64)>,
    path: Option<usize>,
) -> limms::formulation::StepModes {
    limms::formulation::StepModes {
        box_modes: box_modes.to_vec(),
        box_regions: vec![0, 0],
        box_path_regions: vec![path; 2],
        box_pair_sides: sides,
        unit_modes: Vec::new(),
        point_regions: Vec::new(),
        ground_contact: Vec::new(),
        wall: Vec::new(),
        box_anchor: Vec::new(),
        opening: Vec::new(),
        chains: Vec::new(),
    }
}

/// Polish measures an iterate's violations (and so whether the planner takes
/// it) by writing the polished knot states into the whole-horizon model. The
/// plane x_k = c between two boxes' paths belongs to no knot, so it must be
/// placed for the states written: left where the model started it (between
/// the boxes as the fixed-mode LP had them), it reported 0.09 m of
/// `collision` on every two-box iterate whose coupled tail moved a box up to
/// the other (tests/scenarios/two-boxes.toml), and the planner took none of
/// them although the checker passed them.
#[test]
fn the_plane_between_two_boxes_is_placed_for_the_states_measured() {
    use limms::formulation::nlp::{KnotState, NlpBuilder};
    use limms::formulation::Family;

    let s = two_boxes_alone();
    let world = World::new(&s);
    // Box a (0) on the −y side of box b (1) over steps 0 → 1 and 1 → 2.
    let stable = [BoxMode::Stable; 2];
    let modes = |sides, path| two_box_modes(stable, sides, path);
    let apart = vec![(0, 1, 1, -1.0)];
    let modes = [
        modes(apart.clone(), Some(0)),
        modes(apart, Some(0)),
        modes(Vec::new(), None),
    ];
    // Knot 0 holds the boxes at their starts (a at y = −0.35, b at 0.05);
    // b then stands at 0.26 (its −y face at 0.11).
    let state = |a_y: f64, b_y: f64| KnotState {
        box_position: vec![[0.85, a_y, 0.15], [0.85, b_y, 0.15]],
        box_velocity: vec![[0.0; 3]; 2],
        ..KnotState::default()
    };
    let knots = |a_last: f64| [state(-0.35, 0.05), state(-0.35, 0.26), state(a_last, 0.26)];
    // Built around a at its start at every knot ...
    let mut nb = NlpBuilder::new(&s, &world);
    for (t, (m, st)) in modes.iter().zip(knots(-0.35)).enumerate() {
        nb.add_knot(t, m, &st);
    }
    let zeros = vec![vec![[0.0; 3]; 2]; 3];
    nb.add_couplings(&modes, &zeros, &zeros);
    assert_eq!(nb.box_pair_planes.len(), 2);
    let collision = |x: &[f64]| {
        nb.model
            .violations(x, Family::ALL.len(), Family::Bounds.index())[Family::Collision.index()]
    };
    assert!(collision(&nb.model.initial) < 1e-12);
    // ... and measured with a set down at y = −0.04 at knot 2, its +y face
    // on b's −y face: apart, touching.
    let measured = |a_last: f64| {
        let mut x = nb.model.initial.clone();
        for (t, st) in knots(a_last).iter().enumerate() {
            nb.knots[t].write(st, &[[0.0; 3]; 2], &mut x);
        }
        let stale = collision(&x);
        nb.place_box_pair_planes(&mut x);
        (stale, collision(&x))
    };
    let (stale, placed) = measured(-0.04);
    // Step 1 → 2's plane where the start put it, midway between a's +y face
    // (−0.2) and b's −y face (0.11), cuts the set-down box by 0.155 m;
    // placed for it, at 0.11, nothing.
    assert!((stale - 0.155).abs() < 1e-9, "{stale}");
    assert!(placed < 1e-12, "{placed}");
    // Placing the plane hides no real overlap: a set down 4 cm into b
    // breaks both sides by half of it.
    let (_, overlap) = measured(0.0);
    assert!((overlap - 0.02).abs() < 1e-9, "{overlap}");
}

/// A knot NLP of ADMM sees no neighbour, so it keeps its boxes on the sides
/// of the MIP's planes of the two steps that meet at it (box a on the −y
/// side of b: a_y + 0.3 ≤ b_y), one row for a side both steps chose; the
/// box b, stable at both knots, stands where the MIP has it.
#[test]
fn a_knot_nlp_keeps_its_boxes_on_the_sides_the_mip_chose() {
    use limms::formulation::nlp::{KnotState, NlpBuilder};
    use limms::formulation::Family;

    let s = two_boxes_alone();
    let world = World::new(&s);
    let apart = vec![(0, 1, 1, -1.0)];
    let modes = two_box_modes(
        [BoxMode::Manipulated, BoxMode::Stable],
        apart.clone(),
        Some(0),
    );
    let state = |a_y: f64| KnotState {
        box_position: vec![[0.85, a_y, 0.3], [0.85, 0.26, 0.15]],
        box_velocity: vec![[0.0; 3]; 2],
        ..KnotState::default()
    };
    let mut nb = NlpBuilder::new(&s, &world);
    let k = nb.add_knot(1, &modes, &state(-0.35));
    let rows = nb.model.rows.len();
    nb.boxes_apart_at(k, apart.iter().chain(&apart));
    assert_eq!(nb.model.rows.len(), rows + 1);
    let collision = |a_y: f64| {
        let mut x = nb.model.initial.clone();
        nb.knots[k].write(&state(a_y), &[[0.0; 3]; 2], &mut x);
        nb.model
            .violations(&x, Family::ALL.len(), Family::Bounds.index())[Family::Collision.index()]
    };
    // Touching (a's +y face at b's −y face, 0.11) is apart; 4 cm further
    // is 4 cm into b.
    assert!(collision(-0.04) < 1e-12, "{}", collision(-0.04));
    assert!((collision(0.0) - 0.04).abs() < 1e-9, "{}", collision(0.0));
}

/// A moving box keeps [`PATH_CLEARANCE`] from every facet of its path's
/// region but the floor of a ground region, over which a carried box may
/// skim: in light-box the air above the ledge's height keeps it at its
/// bottom (its floor runs into the ledge's edge at x = 1.8), the lower
/// floor region at its sides and top but not at its floor.
#[test]
fn a_moving_box_keeps_clearance_from_every_face_but_a_ground_floor() {
    use limms::model::PATH_CLEARANCE;
    let s = Scenario::load("light-box").unwrap();
    let world = World::new(&s);
    let region = |name: &str| s.regions.iter().position(|r| r.name == name).unwrap();
    let half = [0.15; 3];
    for name in ["floor", "ledge", "air"] {
        let r = region(name);
        let still = world.path_facets(r, half, false);
        let moving = world.path_facets(r, half, true);
        assert_eq!(still, world.regions[r].shrunk_facets(half));
        for (a, b) in still.iter().zip(&moving) {
            assert_eq!(a.normal, b.normal);
            let floor = a.normal[2] < -1.0 + 1e-9;
            let exempt = floor && name != "air";
            let inward = a.offset - b.offset;
            let expected = if exempt { 0.0 } else { PATH_CLEARANCE };
            assert!(
                (inward - expected).abs() < 1e-12,
                "{name} facet {:?}: moved in by {inward}",
                a.normal
            );
        }
    }
}
