//! The latched end follows the box between knots: the mid-step sub-knots
//! (`limms::sub_knots`), the export's interpolation through them, the
//! checker family `contact_path` (the sub-knots, counted) and the
//! executability family `contact_stray` (the interpolation's stray from the
//! face, reported), on the committed plans of the current model
//! (tests/fixtures/README.md: their sub-knots were added by
//! `limms sub-knots`).

use limms::check::{check_plan, largest_stray, STRAY_TOLERANCE};
use limms::motion::{sub_knot_time, Timing, Trajectory};
use limms::output::plan::{FamilyCheck, Plan};
use limms::output::read_plan;
use limms::sub_knots::{add_sub_knots, followers};

use crate::common::{limms, temp_dir};

/// The fixtures of the current model, whose latched ends follow the box.
const PLANS: [&str; 4] = ["throwing", "heavy-box", "quadruped-walk", "truck-jump"];

fn fixture(name: &str) -> Plan {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(format!("{name}.plan.json"));
    read_plan(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn contact_path(p: &Plan) -> FamilyCheck {
    check_plan(p, 1e-6)
        .families
        .into_iter()
        .find(|f| f.family == "contact_path")
        .expect("contact_path is a family")
}

/// The `contact_stray` family of the executability section.
fn contact_stray(p: &Plan) -> FamilyCheck {
    check_plan(p, 1e-6)
        .executability
        .expect("the section")
        .families
        .into_iter()
        .find(|f| f.family == "contact_stray")
        .expect("contact_stray is reported")
}

fn without_sub_knots(p: &Plan) -> Plan {
    let mut q = p.clone();
    for s in &mut q.steps {
        s.sub_knot = None;
    }
    q
}

/// The steps that need a sub-knot: some end latched to one box face at both knots.
fn following_steps(p: &Plan) -> Vec<usize> {
    (0..p.steps.len().saturating_sub(1))
        .filter(|&t| !followers(p, t).is_empty())
        .collect()
}

#[test]
fn the_committed_plans_have_sub_knots_and_pass_contact_path() {
    for name in PLANS {
        let p = fixture(name);
        let steps = following_steps(&p);
        assert!(!steps.is_empty(), "{name}: no end follows a box");
        let with: Vec<usize> = (0..p.steps.len())
            .filter(|&t| p.steps[t].sub_knot.is_some())
            .collect();
        assert_eq!(with, steps, "{name}: steps with a sub-knot");
        for &t in &steps {
            let placed: Vec<usize> = p.steps[t]
                .sub_knot
                .as_ref()
                .unwrap()
                .units
                .iter()
                .map(|u| u.unit)
                .collect();
            assert_eq!(placed, followers(&p, t), "{name} step {t}");
        }
        let f = contact_path(&p);
        assert!(f.passed, "{name}: {f:?}");
        assert!(check_plan(&p, 1e-6).passed, "{name}");
        // The stray through the sub-knots is reported against its own
        // tolerance, not counted (README "Box physics": one sub-knot does
        // not keep these plans' ends on their faces).
        let (stray, at) = largest_stray(&p).expect("interpolates");
        let f = contact_stray(&p);
        assert_eq!(f.passed, stray <= STRAY_TOLERANCE, "{name}: {f:?}");
        assert!(at.contains("through the step's sub-knot"), "{name}: {at}");
    }
}

#[test]
fn without_sub_knots_the_interpolated_knots_stray_from_the_face() {
    // What the checker reports for a plan written before sub-knots: the
    // knots alone interpolated, and the stray named. README "Box physics"
    // quotes these numbers.
    for name in PLANS {
        let p = fixture(name);
        let (with, _) = largest_stray(&p).expect("interpolates");
        let old = without_sub_knots(&p);
        let (stray, at) = largest_stray(&old).expect("interpolates");
        println!("{name}: largest stray {stray:.4} m without sub-knots ({at}); {with:.4} m with");
        assert!(stray > with, "{name}: {stray} vs {with}");
        assert!(at.contains("no sub-knot"), "{name}: {at}");
        assert!(contact_path(&old).passed, "{name}: no sub-knot to fail");
        assert!(
            check_plan(&old, 1e-6).passed,
            "{name}: an old plan still passes"
        );
        let f = contact_stray(&old);
        assert!(
            !f.passed && (f.max_violation - (stray - STRAY_TOLERANCE)).abs() < 1e-12,
            "{name}: {f:?}"
        );
        assert!(
            f.worst.contains("step ")
                && f.worst.contains(" end on box ")
                && f.worst.contains(" m from the face"),
            "{f:?}"
        );
    }
}

#[test]
fn sub_knots_computed_for_an_old_plan_pass() {
    // The library entry point on plans read without sub-knots: it gives
    // every following step one, and the plan then passes.
    for name in ["throwing", "truck-jump"] {
        let mut p = without_sub_knots(&fixture(name));
        let (before, _) = largest_stray(&p).expect("interpolates");
        let report =
            add_sub_knots(&mut p, &limms::polish::default_settings()).expect("well formed");
        assert!(report.failed.is_empty(), "{name}: {report:?}");
        assert_eq!(report.added, following_steps(&p), "{name}");
        let f = contact_path(&p);
        assert!(f.passed, "{name}: {f:?}");
        assert!(check_plan(&p, 1e-6).passed, "{name}");
        let (after, _) = largest_stray(&p).expect("interpolates");
        assert!(after < before, "{name}: {after} vs {before}");
    }
}

#[test]
fn a_sub_knot_moved_off_the_face_fails() {
    let mut p = fixture("throwing");
    let t = following_steps(&p)[0];
    let sub = p.steps[t].sub_knot.as_mut().expect("a sub-knot");
    let l = sub.units[0].unit;
    // A rigid shift of the whole unit: its kinematics stay exact, its
    // latched end leaves the face by 1 cm.
    for f in &mut sub.units[0].frames {
        f.position[1] += 0.01;
    }
    let f = contact_path(&p);
    assert!(!f.passed, "{f:?}");
    assert!((f.max_violation - 0.01).abs() < 1e-6, "{f:?}");
    assert!(
        f.worst
            .contains(&format!("sub-knot of step {t}→{}, unit {l}", t + 1))
            && f.worst.contains("box 0 face"),
        "{f:?}"
    );
    assert!(!check_plan(&p, 1e-6).passed);
}

#[test]
fn export_interpolates_through_the_sub_knot() {
    let p = fixture("throwing");
    let robot = &p.scenario.robot;
    let traj = Trajectory::from_plan_with_timing(&p, 50.0, Timing::Plan).expect("exports");
    for t in following_steps(&p) {
        let time = sub_knot_time(&p, t).expect("a step");
        for su in &p.steps[t].sub_knot.as_ref().unwrap().units {
            let frames = traj.frames_at(robot, su.unit, time).expect("a unit");
            for (a, b) in frames.iter().zip(&su.frames) {
                let d = (0..3)
                    .map(|k| (a.position[k] - b.position[k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(d < 1e-6, "step {t} unit {}: {d}", su.unit);
            }
        }
    }
}

#[test]
fn an_old_plan_reads_and_the_cli_adds_its_sub_knots() {
    let dir = temp_dir("sub-knots-cli");
    let old = without_sub_knots(&fixture("throwing"));
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, &old).expect("writes");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(!text.contains("sub_knot"), "an old plan has no sub-knots");
    assert_eq!(read_plan(&path).expect("an old plan reads"), old);
    let out = dir.join("with.json");
    let (code, stdout, stderr) = limms(&[
        "sub-knots",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(
        stdout.contains("contact_stray before:") && stdout.contains("no sub-knot"),
        "{stdout}"
    );
    assert!(
        stdout.contains("contact_path after:") && stdout.contains("check passed"),
        "{stdout}"
    );
    let p = read_plan(&out).expect("reads");
    assert!(p.check.passed);
    assert_eq!(
        (0..p.steps.len())
            .filter(|&t| p.steps[t].sub_knot.is_some())
            .collect::<Vec<_>>(),
        following_steps(&p)
    );
}
