#![allow(clippy::needless_range_loop)]
//! Executable motions (src/motion/): joint-angle recovery round trips,
//! unwrapping and the latch gauge, the static joint torques on a
//! hand-computed pose, the checker's executability section, and
//! `limms export` (sample counts, CSV shape, latch events, bad input).
//! Runs on synthetic frames and the committed fixture plan (no planning).

use std::f64::consts::PI;

use crate::common::{fixture, limms, temp_dir, FIXTURE};
use limms::formulation::nlp::KnotState;
use limms::formulation::StepModes;
use limms::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use limms::motion::rotation::{from_quaternion, mul, transpose, Axis, IDENTITY};
use limms::motion::trajectory::{latch_events, Hermite, LatchAction, LatchTarget, CSV_HEADER};
use limms::motion::{
    forward_kinematics, joint_torques, recover_joint_angles, supports, unit_motion, Angles, Pose,
    SupportKind, Trajectory, JOINTS,
};
use limms::output::plan::{BoxState, Connection, ContactForce, Frame, Plan, Step, UnitState};
use limms::scenario::{JointAxis, Robot};
use proptest::prelude::*;

const TOL: f64 = 1e-9;

fn max_diff(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (a[i][j] - b[i][j]).abs())
        .fold(0.0, f64::max)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|c| (a[c] - b[c]).powi(2)).sum::<f64>().sqrt()
}

fn robot_with(axes: [bool; 6]) -> Robot {
    Robot {
        joint_axes: axes
            .iter()
            .map(|&t| if t { JointAxis::Twist } else { JointAxis::Bend })
            .collect(),
        ..Robot::default()
    }
}

fn rotation(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    from_quaternion(q.map(|c| c / n))
}

fn angles_strategy() -> impl Strategy<Value = Angles> {
    // Open interval (−π, π): the recovered angle is then the same number.
    prop::array::uniform6(-PI + 1e-6..PI - 1e-6)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// FK of random angles from a random base, recovered, FK again: the
    /// angles come back and every frame (rotation and position) to 1e-9.
    #[test]
    fn recovered_angles_reproduce_the_frames(
        angles in angles_strategy(),
        axes in prop::array::uniform6(any::<bool>()),
        q in prop::array::uniform4(-1.0..1.0f64).prop_filter("nonzero", |q| q.iter().map(|c| c * c).sum::<f64>() > 1e-3),
        p in prop::array::uniform3(-3.0..3.0f64),
    ) {
        let robot = robot_with(axes);
        let base = Pose { position: p, rotation: rotation(q) };
        let frames = forward_kinematics(&robot, &base, &angles);
        prop_assert_eq!(frames.len(), 8);
        let rec = recover_joint_angles(&robot, &frames).unwrap();
        for k in 0..JOINTS {
            prop_assert!((rec.angles[k] - angles[k]).abs() < TOL, "joint {}: {} vs {}", k + 1, rec.angles[k], angles[k]);
        }
        prop_assert!(rec.residual < TOL, "residual {}", rec.residual);
        let again = forward_kinematics(&robot, &base, &rec.angles);
        for (a, b) in frames.iter().zip(&again) {
            prop_assert!(dist(a.position, b.position) < TOL);
            prop_assert!(max_diff(&a.rotation, &b.rotation) < TOL);
        }
    }

    /// The cubic Hermite interpolant passes through its knots, never leaves
    /// the range of the two knots around it (monotone tangents), starts and
    /// ends at rest, and its derivative matches a finite difference.
    #[test]
    fn hermite_interpolates_without_overshoot(
        ys in prop::collection::vec(-5.0..5.0f64, 2..12),
        hs in prop::collection::vec(0.05..1.0f64, 12),
    ) {
        let mut ts = vec![0.0];
        for i in 1..ys.len() {
            ts.push(ts[i - 1] + hs[i]);
        }
        let h = Hermite::new(&ts, &ys);
        for i in 0..ys.len() {
            prop_assert!((h.eval(ts[i]).0 - ys[i]).abs() < 1e-12);
        }
        prop_assert!(h.eval(ts[0]).1.abs() < 1e-12);
        prop_assert!(h.eval(*ts.last().unwrap()).1.abs() < 1e-12);
        for i in 0..ys.len() - 1 {
            let (lo, hi) = (ys[i].min(ys[i + 1]), ys[i].max(ys[i + 1]));
            for j in 1..20 {
                let s = ts[i] + (ts[i + 1] - ts[i]) * j as f64 / 20.0;
                let (y, dy) = h.eval(s);
                prop_assert!(y >= lo - 1e-12 && y <= hi + 1e-12, "{} outside [{}, {}]", y, lo, hi);
                let e = 1e-6;
                let fd = (h.eval(s + e).0 - h.eval(s - e).0) / (2.0 * e);
                prop_assert!((fd - dy).abs() < 1e-5 * (1.0 + dy.abs()), "{} vs {}", fd, dy);
            }
        }
    }
}

/// The fixture with unit 0's frames replaced by FK of `angles(t)` from
/// `base(t)`, everything else (connections, times) kept.
fn plan_with_frames(frames: impl Fn(usize) -> Vec<Frame>) -> Plan {
    let mut p = fixture();
    for (t, s) in p.steps.iter_mut().enumerate() {
        s.units[0].frames = frames(t);
    }
    p
}

#[test]
fn angles_are_unwrapped_across_knots() {
    // Joints 2–5 turn by 0.9 rad per knot, far past ±π over 14 knots; an
    // unlatched unit (connections removed) keeps its twists constant.
    let robot = Robot::default();
    let synth = |t: usize| -> Angles {
        let a = 0.9 * t as f64;
        [0.3, a, -a, 0.5 * a, 2.0 * a - 3.0, -0.2]
    };
    let base = Pose {
        position: [0.5, 0.0, 0.2],
        rotation: IDENTITY,
    };
    let mut p = plan_with_frames(|t| forward_kinematics(&robot, &base, &synth(t)));
    for s in &mut p.steps {
        s.units[0].connections.clear();
    }
    let m = unit_motion(&p, 0).unwrap();
    assert_eq!(m.angles.len(), p.steps.len());
    for (t, a) in m.angles.iter().enumerate() {
        for k in 0..JOINTS {
            assert!(
                (a[k] - synth(t)[k]).abs() < TOL,
                "knot {t} joint {}: {} vs {}",
                k + 1,
                a[k],
                synth(t)[k]
            );
        }
    }
    assert!(
        m.angles.last().unwrap()[1] > 11.0,
        "no 2π wrap: {:?}",
        m.angles.last()
    );
    for w in m.angles.windows(2) {
        for k in 0..JOINTS {
            assert!((w[1][k] - w[0][k]).abs() < PI);
        }
    }
}

#[test]
fn a_latched_end_keeps_its_roll_and_the_twist_joint_takes_it() {
    // The planner's gauge: the end links share their neighbour's frame
    // (θ₁ = θ₆ = 0 in the frames). The fixture's unit 0 has its base on the
    // box's −x face at knots 2…4 (boxes never rotate: a fixed latch too) and
    // on the wall anchor at 7…9 and 13, its tip on the wall at 2…6.
    // Synthetic motion: the physical base frame R₀ is fixed and joint 1
    // turns; written in the planner's gauge, frame 0 turns with link 1.
    let robot = Robot::default();
    let r0 = rotation([0.9, 0.1, -0.3, 0.2]);
    let theta1 = |t: usize| 0.25 * t as f64 - 1.0;
    let synth = |t: usize| -> Angles {
        let a = 0.1 * t as f64;
        [theta1(t), 0.4 + a, -0.3, 0.2 - a, 0.5, 0.0]
    };
    let base = Pose {
        position: [0.0, 0.0, 0.15],
        rotation: r0,
    };
    let gauge = |t: usize| {
        let mut f = forward_kinematics(&robot, &base, &synth(t));
        f[0].rotation = f[1].rotation;
        f
    };
    let p = plan_with_frames(gauge);
    let m = unit_motion(&p, 0).unwrap();
    let base_on = |t: usize, wall: bool| {
        p.steps[t].units[0].connections.iter().any(|c| {
            c.end == EndName::Base
                && match c.to {
                    Target::WallAnchor { .. } => wall,
                    Target::BoxAnchor { face: 1, .. } => !wall,
                    _ => false,
                }
        })
    };
    let on_box: Vec<usize> = (0..p.steps.len()).filter(|&t| base_on(t, false)).collect();
    let on_wall: Vec<usize> = (0..p.steps.len()).filter(|&t| base_on(t, true)).collect();
    assert_eq!(on_box, [2, 3, 4]);
    assert_eq!(on_wall, [7, 8, 9, 13]);
    for (first, last) in [(2, 4), (7, 9), (13, 13)] {
        for t in first..=last {
            // Base orientation constant over a latch; joint 1 moves as the synthetic one.
            assert!(
                max_diff(&m.base[t].rotation, &m.base[first].rotation) < TOL,
                "knot {t}"
            );
            let d = m.angles[t][0] - m.angles[first][0];
            assert!(
                (d - (theta1(t) - theta1(first))).abs() < TOL,
                "knot {t}: Δθ₁ {d}"
            );
        }
    }
    // Before the first latch (knots 0…1), unlatched (5…6, 10…12) and at the
    // knot it latches (2, 7 and 13, each to a different target than the
    // knot before), the twist holds its value and the free end turns
    // instead.
    for (from, knots) in [(0, 1..=2), (4, 5..=7), (9, 10..=13)] {
        for t in knots {
            assert_eq!(m.angles[t][0], m.angles[from][0], "knot {t}");
        }
    }
    assert!(
        (m.angles[4][0] - m.angles[0][0]).abs() > 0.1,
        "joint 1 turned in the box latch"
    );
    // The base does not roll in its latch: relative to the physical R₀ it
    // differs only by the (constant) twist at the latch knot.
    let rel = mul(&transpose(&r0), &m.base[2].rotation);
    let roll = limms::motion::rotation::angle_about(Axis::X, &rel);
    assert!(max_diff(&rel, &limms::motion::rotation::about(Axis::X, roll)) < TOL);
    // FK of the recovered motion reproduces every position and the frames
    // 1…5; the end frames only up to a roll about their own axis.
    for t in 0..p.steps.len() {
        let fk = forward_kinematics(&robot, &m.base[t], &m.angles[t]);
        let f = &p.steps[t].units[0].frames;
        for j in 0..8 {
            assert!(
                dist(fk[j].position, f[j].position) < TOL,
                "knot {t} frame {j}"
            );
        }
        for j in 1..=5 {
            assert!(
                max_diff(&fk[j].rotation, &f[j].rotation) < TOL,
                "knot {t} frame {j}"
            );
        }
    }
}

#[test]
fn the_fixture_plan_round_trips_to_its_own_violation_level() {
    let p = fixture();
    let robot = &p.scenario.robot;
    let m = unit_motion(&p, 0).unwrap();
    // The checker puts the plan's kinematics violation at 1e-9.
    assert!(m.residual < 1e-7, "residual {}", m.residual);
    for t in 0..p.steps.len() {
        let fk = forward_kinematics(robot, &m.base[t], &m.angles[t]);
        let f = &p.steps[t].units[0].frames;
        for j in 0..8 {
            assert!(
                dist(fk[j].position, f[j].position) < 1e-7,
                "knot {t} frame {j}"
            );
        }
        for j in 1..=5 {
            assert!(
                max_diff(&fk[j].rotation, &f[j].rotation) < 1e-7,
                "knot {t} frame {j}"
            );
        }
        let raw = recover_joint_angles(robot, f).unwrap();
        assert!(raw.residual < 1e-7);
    }
    for w in m.angles.windows(2) {
        for k in 0..JOINTS {
            assert!((w[1][k] - w[0][k]).abs() <= PI + 1e-12);
        }
    }
}

// ---------------------------------------------------------------- torque

/// A straight unit along +x from the origin, bend axes along +y (so gravity
/// loads the bend joints), latched to a wall anchor at `wall` and to the
/// box's −x face at the other end; the arm pushes the box up with 5 N.
fn horizontal_arm(wall: EndName) -> Step {
    let robot = Robot::default();
    // Columns x = +x, y = z × x = −z, z = +y.
    let r = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]];
    let frames = forward_kinematics(
        &robot,
        &Pose {
            position: [0.0; 3],
            rotation: r,
        },
        &[0.0; 6],
    );
    let other = if wall == EndName::Base {
        EndName::Tip
    } else {
        EndName::Base
    };
    Step {
        index: 0,
        time: 0.0,
        dt: None,
        boxes: vec![BoxState {
            position: [1.136, 0.0, 0.0],
            velocity: [0.0; 3],
            mode: BoxMode::Manipulated,
            region: "room".into(),
        }],
        units: vec![UnitState {
            mode: UnitMode::Arm,
            frames,
            connections: vec![
                Connection {
                    end: wall,
                    to: Target::WallAnchor { anchor: 0 },
                },
                Connection {
                    end: other,
                    to: Target::BoxAnchor {
                        box_index: 0,
                        face: 1,
                        contact: ContactKind::Arm,
                    },
                },
            ],
            ground_contact: Vec::new(),
        }],
        forces: vec![ContactForce {
            box_index: 0,
            face: 1,
            unit: 0,
            kind: ContactKind::Arm,
            force: [0.0, 0.0, 5.0],
            latch_moment: Some([0.0; 3]),
        }],
        sub_knot: None,
    }
}

#[test]
fn static_torque_of_a_horizontal_arm_by_hand() {
    // Links 0.05 0.074 0.33 0.078 0.33 0.074 0.05 (Σ 0.986 m), m_j = 4.14 kg
    // · ℓ_j / 0.986 at the link midpoints, g = 9.81; frames at
    // s = 0, 0.05, 0.124, 0.454, 0.532, 0.862, 0.936, 0.986. Base on the
    // wall: τ_k = Σ_{j ≥ k} m_j g (mid_j − s_k) + 5 N · (0.986 − s_k).
    // Joint 2 (s = 0.124): 4.198783 · 9.81 · 0.371522 + 5 · 0.862 = 19.6130 N·m.
    let robot = Robot::default();
    let s = [0.0, 0.05, 0.124, 0.454, 0.532, 0.862, 0.936, 0.986];
    let len = &robot.link_lengths;
    let by_hand = |k: usize, links: std::ops::Range<usize>, box_at: f64| {
        let grav: f64 = links
            .map(|j| 4.14 * len[j] / 0.986 * 9.81 * ((s[j] + s[j + 1]) / 2.0 - s[k]))
            .sum();
        (grav + 5.0 * (box_at - s[k])).abs()
    };
    // Held from the tip instead, joint 2 carries only links 0–1 and the
    // box's reaction at the base: |Σ_{j<2} m_j g (mid_j − 0.124) + 5 · (0 −
    // 0.124)| = 0.9367 N·m.
    type Beyond = fn(usize) -> std::ops::Range<usize>;
    let cases: [(EndName, f64, Beyond, f64); 2] = [
        (EndName::Base, 19.613013787829615, |k| k..7, 0.986),
        (EndName::Tip, 0.9366691878296145, |k| 0..k, 0.0),
    ];
    for (wall, tau2, beyond, box_at) in cases {
        let step = horizontal_arm(wall);
        let sup = supports(&step)[0];
        assert_eq!((sup.end, sup.kind), (wall.into(), SupportKind::Anchor));
        let tau = joint_torques(&robot, 9.81, &step)[0];
        assert!((tau[1] - tau2).abs() < 1e-9, "{wall:?}: τ₂ = {}", tau[1]);
        for k in 2..=5 {
            let expect = by_hand(k, beyond(k), box_at);
            assert!((tau[k - 1] - expect).abs() < 1e-9, "{wall:?} joint {k}");
        }
        // Twists about the horizontal link axis carry no gravity moment here.
        assert!(tau[0].abs() < 1e-12 && tau[5].abs() < 1e-12);
    }
}

/// One knot of wide-truck's four units in every support the torques know:
/// unit 0 an arm on wall anchor 0 with unit 1 chained to its tip, unit 1
/// holding face 1 of the box (force and latch moment), unit 2 a leg on
/// face 0 standing on its base, unit 3 free. Each unit's pose comes from
/// its own joint angles (the latches need not close: only the loads'
/// arithmetic is compared). Returns the knot's modes and NLP state and the
/// same knot as a plan step.
fn four_supports(
    angles: &[[f64; JOINTS]; 4],
    forces: [[f64; 3]; 3],
) -> (StepModes, KnotState, Step) {
    use limms::formulation::Chain;
    use limms::model::End;
    let robot = Robot::default();
    let mut state = KnotState {
        box_position: vec![[1.0, 0.2, 0.4]],
        box_velocity: vec![[0.0; 3]],
        ..KnotState::default()
    };
    let mut units = Vec::new();
    for (l, a) in angles.iter().enumerate() {
        let yaw = 0.7 * l as f64;
        let (c, s) = (yaw.cos(), yaw.sin());
        let base = Pose {
            position: [0.3 * l as f64, -0.4, 0.2],
            rotation: [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        };
        let mut a = *a;
        (a[0], a[5]) = (0.0, 0.0);
        let frames = forward_kinematics(&robot, &base, &a);
        let column = |k: usize, i: usize| std::array::from_fn(|r| frames[k].rotation[r][i]);
        state
            .points
            .push(std::array::from_fn(|j| frames[j].position));
        state.axes.push(std::array::from_fn(|k| column(k, 0)));
        state.bends.push(std::array::from_fn(|k| column(k, 2)));
        units.push(UnitState {
            mode: [
                UnitMode::Arm,
                UnitMode::AddArm,
                UnitMode::Leg,
                UnitMode::Free,
            ][l],
            frames,
            connections: Vec::new(),
            ground_contact: Vec::new(),
        });
    }
    let arm_face = Target::BoxAnchor {
        box_index: 0,
        face: 1,
        contact: ContactKind::Arm,
    };
    let leg_face = Target::BoxAnchor {
        box_index: 0,
        face: 0,
        contact: ContactKind::Leg,
    };
    let connect = |end: EndName, to: Target| Connection { end, to };
    units[0].connections = vec![
        connect(EndName::Base, Target::WallAnchor { anchor: 0 }),
        connect(
            EndName::Tip,
            Target::Unit {
                unit: 1,
                end: EndName::Base,
            },
        ),
    ];
    units[1].connections = vec![
        connect(
            EndName::Base,
            Target::Unit {
                unit: 0,
                end: EndName::Tip,
            },
        ),
        connect(EndName::Tip, arm_face),
    ];
    units[2].connections = vec![connect(EndName::Tip, leg_face)];
    units[2].ground_contact = vec![EndName::Base];
    units[3].ground_contact = vec![EndName::Base];
    state.forces.insert((0, 1, 1), forces[0]);
    state.forces.insert((0, 0, 2), forces[1]);
    state.latch_moments.insert((0, 1), forces[2]);
    let step = Step {
        index: 1,
        time: 1.0,
        dt: None,
        boxes: vec![BoxState {
            position: state.box_position[0],
            velocity: [0.0; 3],
            mode: BoxMode::Manipulated,
            region: "truck".into(),
        }],
        units,
        forces: vec![
            ContactForce {
                box_index: 0,
                face: 1,
                unit: 1,
                kind: ContactKind::Arm,
                force: forces[0],
                latch_moment: Some(forces[2]),
            },
            ContactForce {
                box_index: 0,
                face: 0,
                unit: 2,
                kind: ContactKind::Leg,
                force: forces[1],
                latch_moment: None,
            },
        ],
        sub_knot: None,
    };
    let modes = StepModes {
        box_modes: vec![BoxMode::Manipulated],
        box_regions: vec![0],
        box_path_regions: vec![Some(0)],
        box_pair_sides: Vec::new(),
        unit_modes: step.units.iter().map(|u| u.mode).collect(),
        point_regions: vec![[0; 8]; 4],
        ground_contact: vec![[false; 2], [false; 2], [true, false], [true, false]],
        wall: vec![(0, End::Base, 0)],
        box_anchor: vec![
            (1, End::Tip, 0, 1, ContactKind::Arm),
            (2, End::Tip, 0, 0, ContactKind::Leg),
        ],
        opening: Vec::new(),
        chains: vec![Chain {
            leader: 0,
            leader_end: End::Tip,
            follower: 1,
            follower_end: End::Base,
            kind: ContactKind::Arm,
        }],
    };
    (modes, state, step)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The NLP's joint torques (`--joint-torque enforce`: τ_k = a_k·M_k
    /// with M_k an auxiliary vector tied to the loads beyond joint k) are
    /// the torques `limms check` reports, in every kind of support and
    /// through a chain, and a knot written from a state puts M_k at its
    /// loads.
    #[test]
    fn the_nlp_holds_the_torques_the_checker_reports(
        a in proptest::array::uniform4(proptest::array::uniform6(-3.1f64..3.1)),
        f in proptest::array::uniform3(proptest::array::uniform3(-20.0f64..20.0)),
    ) {
        use limms::formulation::nlp::NlpBuilder;
        let s = limms::scenario::Scenario::load("wide-truck").unwrap();
        let world = limms::model::World::new(&s);
        let (modes, state, step) = four_supports(&a, f);
        let mut nb = NlpBuilder::new(&s, &world);
        nb.joint_torque = true;
        let k = nb.add_knot(1, &modes, &state);
        let kv = nb.knots[k].clone();
        let mut x = nb.model.initial.clone();
        kv.write(&state, &[], &mut x);
        let checked = joint_torques(&s.robot, s.limits.gravity, &step);
        for (l, unit) in kv.joint_moments.iter().enumerate() {
            prop_assert_eq!(unit.len(), JOINTS);
            for jm in unit {
                let m: [f64; 3] = std::array::from_fn(|c| x[jm.moment[c].index()]);
                let axis = match s.robot.joint_axes[jm.joint - 1] {
                    JointAxis::Twist => state.axes[l][jm.joint],
                    JointAxis::Bend => state.bends[l][jm.joint],
                };
                let tau = (axis[0] * m[0] + axis[1] * m[1] + axis[2] * m[2]).abs();
                let want = checked[l][jm.joint - 1];
                prop_assert!(
                    (tau - want).abs() < 1e-9 * (1.0 + want),
                    "unit {} joint {}: NLP {} vs checker {}", l, jm.joint, tau, want
                );
            }
        }
    }
}

#[test]
fn link_masses_from_the_config_replace_the_length_share() {
    let robot = Robot {
        link_masses: Some(vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]),
        ..Robot::default()
    };
    // Only the 2 kg tip link (midpoint s = 0.961) and the 5 N box load joint 2.
    let tau = joint_torques(&robot, 9.81, &horizontal_arm(EndName::Base))[0];
    let expect = 2.0 * 9.81 * (0.961 - 0.124) + 5.0 * 0.862;
    assert!((tau[1] - expect).abs() < 1e-9, "{} vs {expect}", tau[1]);
}

// ---------------------------------------------------------------- checker

#[test]
fn the_checker_reports_executability_without_failing_the_plan() {
    // The fixture was written with the section; a plan from before it (the
    // fixture with the section taken out of its JSON) still reads, without it.
    let fresh = fixture();
    assert!(fresh.check.executability.is_some());
    let mut json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(FIXTURE).unwrap()).unwrap();
    let removed = json["check"]
        .as_object_mut()
        .unwrap()
        .remove("executability");
    assert!(removed.is_some(), "the fixture has the section");
    let p = limms::output::plan_from_json(&json.to_string(), "old.json").unwrap();
    assert!(
        p.check.executability.is_none(),
        "an old plan reads without the section"
    );
    let r = limms::check::check_plan(&p, 1e-6);
    assert!(r.passed, "executability must not decide `passed`");
    let e = r.executability.expect("the section is there");
    let names: Vec<&str> = e.families.iter().map(|f| f.family.as_str()).collect();
    assert_eq!(names, limms::check::EXECUTABILITY_FAMILIES);
    assert_eq!(e.joints.len(), p.scenario.units.count * JOINTS);
    assert_eq!(e.joint_speed_limit, 2.0);
    assert_eq!(e.joint_torque_limit, 31.0);
    assert!(e.angle_residual < 1e-7);
    // The throwing plan swings the arm far faster than 2 rad/s (speeds are
    // not constrained by the planner): the family says so, with the place.
    let speed = &e.families[0];
    let worst = e.joints.iter().map(|j| j.max_speed).fold(0.0, f64::max);
    assert!(worst > 2.0);
    assert!(!speed.passed && (speed.max_violation - (worst - 2.0)).abs() < 1e-9);
    assert!(speed.worst.contains("joint"), "{}", speed.worst);
    assert!(!e.within_limits);
    // The section survives a JSON round trip.
    let mut q = p.clone();
    q.check = limms::check::check_plan(&p, 1e-6);
    let text = serde_json::to_string(&q).unwrap();
    let back = limms::output::plan_from_json(&text, "x").unwrap();
    assert_eq!(back.check, q.check);
}

#[test]
fn a_limit_the_plan_was_made_to_hold_counts_in_the_verdict() {
    // The throwing fixture turns its joints at up to 31 rad/s with its
    // torques within 31 N·m. Marked as polished with the speeds held, the
    // same frames fail the check on `joint_speed` alone.
    let mut p = fixture();
    p.polish.joint_speed_enforced = true;
    let r = limms::check::check_plan(&p, 1e-6);
    let e = r.executability.as_ref().expect("the section is there");
    assert_eq!(e.counted, ["joint_speed"]);
    let speed = &e.families[0];
    assert!(
        !speed.passed && !r.passed,
        "an enforced limit decides `passed`"
    );
    assert!(r.families.iter().all(|f| f.passed), "nothing else fails");
    assert_eq!(r.max_violation, speed.max_violation);
    // --tolerance applies to it like to the other families.
    let loose = limms::check::check_plan(&p, speed.max_violation + 1e-9);
    assert!(loose.passed);
    // Marked as held too, the torques are counted and within the limit.
    p.polish.joint_torque_enforced = true;
    let e = limms::check::check_plan(&p, 1e-6).executability.unwrap();
    assert_eq!(e.counted, ["joint_speed", "joint_torque"]);
    assert!(e.families[1].passed);
    // The CLI fails the plan (exit 1) and names the unit, joint, knots and
    // speed.
    let dir = temp_dir("enforced-speed-check");
    let path = dir.join("plan.json");
    std::fs::write(&path, serde_json::to_string(&p).unwrap()).unwrap();
    let (code, out, _) = limms(&["check", path.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("plan FAILS"), "{out}");
    let line = out
        .lines()
        .find(|l| l.starts_with("joint_speed"))
        .expect("a joint_speed line");
    assert!(
        line.contains("FAIL")
            && line.contains("unit 0, joint")
            && line.contains("rad/s (limit 2 rad/s)"),
        "{line}"
    );
}

#[test]
fn speeds_in_the_report_are_the_knot_differences() {
    let p = fixture();
    let m = unit_motion(&p, 0).unwrap();
    let e = limms::check::check_plan(&p, 1e-6).executability.unwrap();
    for k in 0..JOINTS {
        let j = &e.joints[k];
        let t = j.speed_step.unwrap();
        let dt = p.steps[t + 1].time - p.steps[t].time;
        let w = (m.angles[t + 1][k] - m.angles[t][k]).abs() / dt;
        assert!((j.max_speed - w).abs() < 1e-12);
        for t in 0..p.steps.len() - 1 {
            let dt = p.steps[t + 1].time - p.steps[t].time;
            assert!((m.angles[t + 1][k] - m.angles[t][k]).abs() / dt <= j.max_speed + 1e-12);
        }
    }
}

// ---------------------------------------------------------------- export

#[test]
fn export_samples_at_the_rate_and_passes_through_the_knots() {
    let p = fixture();
    let duration = p.steps.last().unwrap().time;
    let traj = Trajectory::from_plan(&p, 100.0).unwrap();
    let u = &traj.units[0];
    assert_eq!(u.samples.len(), (duration * 100.0).round() as usize + 1);
    assert_eq!(u.samples.len(), 301);
    // At rest at both ends. The last knot is at 3.000000000000001 s (a sum
    // of the dt), the last sample at 3 s, 1e-15 s before it; the fixture's
    // last step turns joints at ~30 rad/s, so the cubic's velocity there is
    // ~1e-12 rad/s, not 0: at the knot times themselves it is 0.
    for s in [&u.samples[0], u.samples.last().unwrap()] {
        assert!(
            s.velocities.iter().all(|v| v.abs() < 1e-9),
            "{:?}",
            s.velocities
        );
    }
    for time in [p.steps[0].time, duration] {
        let s = traj.sample_at(0, time).unwrap();
        assert!(
            s.velocities.iter().all(|v| v.abs() < 1e-12),
            "t = {time}: {:?}",
            s.velocities
        );
    }
    // Knot times are multiples of 0.01 s: the samples there are the knots
    // (of the motion through the sub-knots, which the export follows).
    let m = limms::motion::unit_motion_with_sub_knots(&p, 0).unwrap();
    for step in &p.steps {
        let i = (step.time * 100.0).round() as usize;
        let t = m
            .times
            .iter()
            .position(|&x| x == step.time)
            .expect("a knot time");
        for k in 0..JOINTS {
            assert!((u.samples[i].angles[k] - m.angles[t][k]).abs() < 1e-9);
        }
        assert!(dist(u.samples[i].base_position, m.base[t].position) < 1e-9);
    }
    // Velocities are the derivative of the sampled angles (central
    // differences at 1 kHz; a cubic's error is h²·y'''/6).
    let fine = Trajectory::from_plan(&p, 1000.0).unwrap();
    for w in fine.units[0].samples.windows(3) {
        // The curves are C¹, not C²: skip differences across a knot or a
        // sub-knot.
        if m.times.iter().any(|&x| x > w[0].time && x < w[2].time) {
            continue;
        }
        for k in 0..JOINTS {
            let fd = (w[2].angles[k] - w[0].angles[k]) / (w[2].time - w[0].time);
            let v = w[1].velocities[k];
            assert!(
                (fd - v).abs() < 0.02 * (1.0 + v.abs()),
                "t = {}: {fd} vs {v}",
                w[1].time
            );
        }
    }
    let report = traj.speed_report();
    assert!(report.contains("unit 0 joint 6"), "{report}");
    // Mean value theorem: somewhere in each step the curve is as fast as
    // the step's secant |Δθ|/Δt (sampled: nearly).
    for j in &u.joint_speeds {
        assert!(j.max_speed >= 0.95 * j.knot_max_speed, "{j:?}");
        assert_eq!(j.within_limit, j.max_speed <= 2.0);
    }
}

#[test]
fn latch_events_follow_the_connections() {
    let p = fixture();
    let ev = latch_events(&p, 0);
    let wall = LatchTarget::WallAnchor {
        anchor: 0,
        name: p.scenario.anchors[0].name.clone(),
    };
    let face = LatchTarget::BoxAnchor {
        box_index: 0,
        name: "box".into(),
        face: 1,
        face_name: "-x".into(),
        contact: ContactKind::Arm,
    };
    let got: Vec<(usize, LatchAction, EndName, &LatchTarget)> = ev
        .iter()
        .map(|e| (e.knot, e.event, e.end, &e.target))
        .collect();
    use EndName::{Base, Tip};
    use LatchAction::{Latch, Unlatch};
    assert_eq!(
        got,
        // The fixture: the base grasps the box's −x face and the tip the
        // wall at knot 2; the box is released at 5; the unit swaps ends on
        // the wall at 7, lets go at 10 and latches its base again at 13 (the
        // last knot: no final unlatch).
        vec![
            (2, Latch, Base, &face),
            (2, Latch, Tip, &wall),
            (5, Unlatch, Base, &face),
            (7, Latch, Base, &wall),
            (7, Unlatch, Tip, &wall),
            (10, Unlatch, Base, &wall),
            (13, Latch, Base, &wall),
        ]
    );
    for e in &ev {
        assert_eq!(e.time, p.steps[e.knot].time);
        // An event at knot t is exactly a change of that end's connection.
        let at = |t: usize| {
            p.steps[t].units[0]
                .connections
                .iter()
                .any(|c| c.end == e.end)
        };
        assert_eq!(at(e.knot), e.event == Latch);
        assert_eq!(at(e.knot - 1), e.event == Unlatch);
    }
}

#[test]
fn export_command_writes_csv_and_json() {
    let dir = temp_dir("export-cli");
    let (code, stdout, stderr) = limms(&[
        "export",
        FIXTURE,
        "--rate",
        "50",
        "--plan-time",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("unit0.csv") && stdout.contains("trajectory.json"),
        "{stdout}"
    );
    assert!(
        stdout.contains("joint speeds") && stdout.contains("limit 2 rad/s"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(dir.join("unit0.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], CSV_HEADER);
    assert_eq!(lines.len(), 1 + 151, "3 s at 50 Hz: 151 rows");
    let cols = CSV_HEADER.split(',').count();
    assert_eq!(cols, 21);
    assert!(CSV_HEADER.ends_with(",plan_time"));
    for l in &lines[1..] {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v.len(), cols);
        assert!(v.iter().all(|x| x.is_finite()));
        // On the plan's clock the plan time is the time.
        assert_eq!(v[20], v[0], "{l}");
    }
    assert!(lines[2].starts_with("0.020000000,"), "{}", lines[2]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("trajectory.json")).unwrap())
            .unwrap();
    assert_eq!(
        json["version"],
        limms::motion::trajectory::TRAJECTORY_VERSION
    );
    assert_eq!(json["retimed"], false);
    assert!((json["duration"].as_f64().unwrap() - 3.0).abs() < 1e-9);
    assert_eq!(json["plan_duration"], json["duration"]);
    assert_eq!(json["rate"], 50.0);
    assert_eq!(json["units"][0]["samples"].as_array().unwrap().len(), 151);
    // The fixture's first latch events: at knot 2 the base on the box's −x
    // face, then the tip on the wall anchor.
    let events = &json["units"][0]["latch_events"];
    assert_eq!(events.as_array().unwrap().len(), 7);
    for (i, end, kind) in [(0, "base", "box_anchor"), (1, "tip", "wall_anchor")] {
        let e = &events[i];
        assert_eq!(
            (&e["event"], &e["knot"], &e["end"], &e["target"]["kind"]),
            (
                &serde_json::json!("latch"),
                &serde_json::json!(2),
                &serde_json::json!(end),
                &serde_json::json!(kind)
            ),
            "{e}"
        );
    }
    assert_eq!(events[0]["target"]["face"], 1);
    // No temporary files left behind.
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains(".tmp")), "{names:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn export_command_rejects_bad_input() {
    let dir = temp_dir("export-bad");
    for rate in ["0", "-5", "NaN", "inf", "1e9"] {
        let (code, stdout, stderr) = limms(&[
            "export",
            FIXTURE,
            "--rate",
            rate,
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "rate {rate}: {stderr}");
        assert!(
            stderr.contains("--rate") && stderr.contains("≤ 10000"),
            "{stderr}"
        );
        assert!(stdout.is_empty());
    }
    let (code, _, stderr) = limms(&["export", FIXTURE, "--rate", "fast"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        std::fs::read_dir(&dir).unwrap().next().is_none(),
        "nothing written"
    );

    let missing = dir.join("missing.json");
    let (code, _, stderr) = limms(&["export", missing.to_str().unwrap(), "--rate", "10"]);
    assert_eq!(code, 6, "{stderr}");
    assert!(stderr.contains("missing.json"), "{stderr}");

    let garbage = dir.join("garbage.json");
    std::fs::write(&garbage, "{ not json").unwrap();
    let (code, _, stderr) = limms(&["export", garbage.to_str().unwrap(), "--rate", "10"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("garbage.json"), "{stderr}");

    let mut p = fixture();
    p.steps[3].units[0].frames.truncate(5);
    let broken = dir.join("broken.json");
    limms::output::write_plan(&broken, &p).unwrap();
    let (code, _, stderr) = limms(&["export", broken.to_str().unwrap(), "--rate", "10"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("broken.json") && stderr.contains("well-formed"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn library_errors_instead_of_panicking_on_unreadable_knots() {
    let mut p = fixture();
    p.steps[4].units[0].frames.pop();
    assert!(unit_motion(&p, 0).is_err());
    assert!(Trajectory::from_plan(&p, 10.0).is_err());
    assert!(limms::check::check_plan(&p, 1e-6).executability.is_none());
    let mut p = fixture();
    p.steps[6].time = p.steps[5].time;
    assert!(Trajectory::from_plan(&p, 10.0).is_err());
}

#[test]
fn link_masses_are_validated() {
    let base = limms::scenario::builtin("throwing").unwrap().toml;
    let with = |masses: &str| {
        let text = format!("{base}\n[robot]\nlink_masses = {masses}\n");
        limms::scenario::Scenario::from_toml(&text, "masses.toml")
    };
    let ok = with("[0.2, 0.3, 1.4, 0.3, 1.4, 0.3, 0.2]").unwrap();
    assert_eq!(ok.robot.link_mass(2), 1.4);
    let e = with("[1.0, 2.0]").unwrap_err().to_string();
    assert!(
        e.contains("robot.link_masses") && e.contains("7 link masses"),
        "{e}"
    );
    let e = with("[0.2, 0.3, 1.4, -0.3, 1.4, 0.3, 0.2]")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("robot.link_masses[3]") && e.contains("≥ 0"),
        "{e}"
    );
    // Absent, the length share of the 4.14 kg unit: m_2 = 4.14 · 0.33 / 0.986.
    let share = Robot::default().link_mass(2);
    assert!((share - 4.14 * 0.33 / 0.986).abs() < 1e-12);
}
