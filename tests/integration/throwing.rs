//! End to end, paper experiment 1: the unit throws the box onto a shelf
//! beyond its reach. Checked with the independent checker and on the
//! behaviour the scenario is about.

use std::sync::atomic::AtomicBool;

use limms::check::check_plan;
use limms::formulation::BoxMode;
use limms::planner::{plan, PlanSettings};
use limms::progress::Progress;
use limms::scenario::Scenario;

#[test]
fn throwing_releases_the_box_in_flight_into_the_goal_beyond_reach() {
    let s = Scenario::load("throwing").unwrap();
    let mut settings = PlanSettings::default();
    // The defaults, as `limms plan throwing` uses them: work limits (MIP
    // nodes, NLP iterations) end every solve, so the run is reproducible.
    settings.admm.iterations = 15;
    let mut events = Vec::new();
    let p = plan(&s, &settings, &AtomicBool::new(false), &mut |e| {
        events.push(match e {
            Progress::Stage { iteration, stage } => format!("{iteration} {stage:?}"),
            Progress::Iteration(r) => format!("{} done", r.iteration),
        })
    })
    .unwrap();
    // The progress hook sees every step of every iteration, in order.
    let expected: Vec<String> = (0..p.admm.iterations.len())
        .flat_map(|i| ["Mip", "Nlp", "done", "Iterate"].map(|s| format!("{i} {s}")))
        .collect();
    assert_eq!(events, expected);

    // Verified: the plan's own report and a fresh run of the checker agree.
    assert!(
        p.polish.max_violation_after <= 1e-6,
        "polish left {}",
        p.polish.max_violation_after
    );
    let report = check_plan(&p, 1e-6);
    assert!(report.passed, "{:#?}", report.families);
    assert!(p.check.passed);
    // And physics agrees: MuJoCo under the plan's own forces.
    crate::simulate::assert_physics_agrees("throwing", &p);

    let boxes: Vec<_> = p.steps.iter().map(|st| &st.boxes[0]).collect();
    let last = boxes.len() - 1;
    // Lands in the goal, at rest.
    assert_eq!(boxes[last].mode, BoxMode::Stable);
    crate::common::assert_box_inside_goal(&s, boxes[last].position, "throwing");
    // The goal lies beyond the unit's reach from its anchor.
    let anchor = s.anchors[0].position;
    let reach = limms::model::chain_length(&s.robot) + (3.0f64).sqrt() * 0.15;
    let d = ((0..3)
        .map(|k| (boxes[last].position[k] - anchor[k]).powi(2))
        .sum::<f64>())
    .sqrt();
    assert!(d > reach + 0.3, "goal distance {d} vs reach {reach}");
    // The final approach is a throw: held (manipulated) at some knot, then in
    // free flight — no force, with a release velocity, and no connection but
    // at the knot of the release, where the latch may still be closed
    // carrying nothing — for at least one knot before the landing.
    // The landing: the first knot from which the box stays at rest.
    let mut landing = last;
    while landing > 0 && boxes[landing - 1].mode == BoxMode::Stable {
        landing -= 1;
    }
    assert!(landing > 0, "the box never moved");
    let mut k = landing - 1;
    while boxes[k].mode == BoxMode::Free {
        assert!(p.steps[k].forces.is_empty());
        let release = k > 0 && boxes[k - 1].mode == BoxMode::Manipulated;
        assert!(
            release
                || p.steps[k].units.iter().all(|u| u
                    .connections
                    .iter()
                    .all(|c| !matches!(c.to, limms::formulation::Target::BoxAnchor { .. }))),
            "knot {k}: latched to the box in flight"
        );
        k -= 1;
    }
    assert!(k < landing - 1, "no free-flight knot before the landing");
    assert_eq!(
        boxes[k].mode,
        BoxMode::Manipulated,
        "the flight does not start from a throw"
    );
    let release = &boxes[k + 1];
    let speed = release.velocity.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(speed > 1.0, "release speed {speed} m/s");
    // Gravity only in flight: the velocity changes by g·Δt downwards per step.
    for t in k + 1..landing - 1 {
        let dt = p.steps[t].dt.unwrap();
        let dv = boxes[t + 1].velocity[2] - boxes[t].velocity[2];
        assert!(
            (dv + s.limits.gravity * dt).abs() < 1e-6,
            "knot {t}: dv_z {dv}"
        );
    }
}
