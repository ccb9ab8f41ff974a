//! Polish: with every binary of the last MIP fixed (modes, connections,
//! regions, contacts), make the plan feasible to tolerance.
//!
//! The couplings between knots are the box dynamics (linear) and the speed
//! limits. ADMM ends with the fixed-mode LP, whose box trajectory, forces and
//! latch moments satisfy the dynamics exactly; polish then solves the knots in
//! order, each an NLP with every per-knot constraint (kinematics, latching,
//! collisions, regions, force norms, moment balance), the box and forces held
//! at the LP values, and exact speed limits relative to the knot before. Each
//! knot stays close to its ADMM pose. When a knot stays infeasible (the box
//! held where the LP put it is out of the legs' reach, say), the rest of the
//! horizon from two knots before it (at most 24 unit-knots, a box moving
//! in them) is solved as one NLP with the couplings (box dynamics, speed
//! limits), box and forces free, the knots before held at their polished
//! states. With the joint speeds held, a knot that neither passes may be
//! swept back: solved without the limit to the knot
//! before, then the knots before it re-solved towards it. The result is
//! checked against one reference model over the whole
//! horizon that holds the constraints of both sides; its violation is
//! reported before (at the ADMM iterate) and after.

use crate::admm::AdmmOutcome;
use crate::formulation::nlp::{held_end_links, joint_cos_sin, KnotState, NlpBuilder};
use crate::formulation::{BoxMode, Family, StepModes, UnitMode};
use crate::model::{World, FRAMES, LINKS};
use crate::scenario::Scenario;
use crate::solve::{CompiledNlp, GiveUp, NlpBackend, NlpModel, NlpSettings, NlpStatus};

/// Result of the polish step.
#[derive(Debug, Clone)]
pub struct PolishOutcome {
    /// `Optimal` when every knot solved to tolerance; otherwise the status of
    /// the first knot that did not.
    pub status: NlpStatus,
    /// Knot whose NLP failed first, if any.
    pub failed_knot: Option<usize>,
    /// States of every knot after polish.
    pub states: Vec<KnotState>,
    /// Largest violation per family at the ADMM iterate (before polish).
    pub violation_before: Vec<f64>,
    /// Largest violation per family after polish.
    pub violation_after: Vec<f64>,
    /// Solver iterations, summed over knots.
    pub iterations: usize,
    /// The first knot of the coupled tail, when the knot-by-knot solve
    /// failed and the tail from two knots before the failure passed.
    pub coupled_from: Option<usize>,
    /// Attempts stopped by their wall-clock limit (not reproducible to the
    /// digit; the iteration limit should end them first).
    pub time_limits: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Free variables and (equality, inequality) rows of the reference model.
    pub size: (usize, usize, usize),
    /// Whether the joint speeds were held to the limit.
    pub joint_speed: JointSpeed,
}

impl PolishOutcome {
    /// Largest violation over the families at the ADMM iterate.
    pub fn max_violation_before(&self) -> f64 {
        self.violation_before.iter().cloned().fold(0.0, f64::max)
    }

    /// Largest violation over the families after polish.
    pub fn max_violation_after(&self) -> f64 {
        self.violation_after.iter().cloned().fold(0.0, f64::max)
    }
}

/// Largest violation a polished knot may keep: ten times inside the
/// checker's 1e-6. (At 1e-8, wide-truck's knot 2 failed at 1.16e-8 after
/// two restarts, ripopt stopping `Acceptable` each time.)
pub(crate) const TOLERANCE: f64 = 1e-7;

/// A knot attempt that ends this close to feasible is restarted from its own
/// result before the next kind of attempt. (At 1e-4, heavy-box's knots that
/// stopped at 2.3e-4, 4.0e-4 and 5.2e-4 went on to other starts; restarted
/// warm, each finished at once, at 1e-9 to 4e-9.)
const REFINE_BELOW: f64 = 1e-3;

/// Restarts of near misses per knot: a restart is made while each attempt
/// ends closer to feasible than every attempt before it, and a warm restart
/// that did not is repeated cold; both count (truck-jump's knot
/// 13 went 5.7e-5 → 8.5e-8 in its first restart, on the iteration limit;
/// wide-truck's knot 4 went 9.7e-5 → 6.6e-6 → 2.3e-6 → 4.6e-8 in three).
const MAX_RESTARTS: usize = 5;

/// Default polish settings: tight tolerances; the iteration limit, not the
/// (generous, safety-only) time limit, ends an attempt, so the same iterate
/// polishes the same way on a busy machine. No restoration phase: a failed
/// line search ends the attempt, and a near miss is restarted from where it
/// stopped (cheaper than ripopt's restoration, which ran hundreds of
/// iterations without progress on these knots).
pub fn default_settings() -> NlpSettings {
    NlpSettings {
        time_limit: 300.0,
        max_iterations: 300,
        tolerance: 1e-9,
        constraint_tolerance: 1e-9,
        restoration: false,
        warm_start: false,
        log: false,
        give_up: None,
    }
}

/// One polish attempt at a knot: where the solver starts, which poses the
/// objective tracks, and whether the start is a near solution (a restart).
struct Attempt {
    start: KnotState,
    target: KnotState,
    warm: bool,
}

impl Attempt {
    /// A cold start at `start`, tracking `target`.
    fn cold(start: KnotState, target: KnotState) -> Attempt {
        Attempt {
            start,
            target,
            warm: false,
        }
    }
}

/// The ADMM iterate's guess of knot t: unit poses from the NLPs, box states,
/// forces and latch moments from the fixed-mode LP.
fn guess(admm: &AdmmOutcome, t: usize) -> KnotState {
    let mut g = admm.states[t].clone();
    g.box_position = admm.mip_box_position[t].clone();
    g.box_velocity = admm.box_velocity[t].clone();
    g.forces = admm.mip_states[t].forces.clone();
    g.latch_moments = admm.mip_states[t].latch_moments.clone();
    g
}

/// What the whole-horizon models of one polish are built from.
struct Horizon<'a> {
    s: &'a Scenario,
    world: &'a World,
    admm: &'a AdmmOutcome,
    /// Whether the joint speeds are held ([`JointSpeed::Enforce`]).
    joint_speed: bool,
}

/// The whole-horizon model with all constraints of both sides (the
/// reference that measures violations, and the coupled tail's NLP), its
/// knots started from `starts` (indexed by knot).
fn whole_horizon<'a>(h: &Horizon<'a>, starts: &[KnotState]) -> NlpBuilder<'a> {
    let mut nb = NlpBuilder::new(h.s, h.world);
    nb.coupled = true;
    nb.friction_pyramid = true;
    nb.joint_speed = h.joint_speed;
    nb.joint_torque = h.admm.joint_torque;
    for (t, modes) in h.admm.modes.iter().enumerate() {
        nb.add_knot(t, modes, &starts[t]);
    }
    nb.add_couplings(&h.admm.modes, &h.admm.box_velocity, &h.admm.box_arrival);
    nb
}

/// The violation per family of `states` in the reference model `nb`, with
/// every box-pair plane placed for them.
fn evaluate(nb: &NlpBuilder, states: &[KnotState], arrivals: &[Vec<[f64; 3]>]) -> Vec<f64> {
    let mut x = nb.model.initial.clone();
    for (t, kv) in nb.knots.iter().enumerate() {
        kv.write(&states[t], &arrivals[t], &mut x);
    }
    nb.place_box_pair_planes(&mut x);
    violations(&nb.model, &x)
}

fn violations(m: &NlpModel, x: &[f64]) -> Vec<f64> {
    m.violations(x, Family::ALL.len(), Family::Bounds.index())
}

/// How far the joints of unit `l` turn from `prev` to the link axes `x`
/// and bend axes `z` (modes `prev_modes`, `modes`): Σ (1 − cos Δθ) over its
/// joints, the rolls of end links held in the same latch included.
fn joint_travel(
    s: &Scenario,
    prev: &KnotState,
    (x, z): (&[[f64; 3]; LINKS], &[[f64; 3]; LINKS]),
    prev_modes: &StepModes,
    modes: &StepModes,
    l: usize,
) -> f64 {
    let axes = &s.robot.joint_axes;
    let joints: f64 = (1..LINKS)
        .filter_map(|k| {
            let (c0, s0, _) = joint_cos_sin(axes[k - 1], k, &prev.axes[l], &prev.bends[l])?;
            let (c1, s1, _) = joint_cos_sin(axes[k - 1], k, x, z)?;
            Some(1.0 - (c0 * c1 + s0 * s1))
        })
        .sum();
    let ends: f64 = held_end_links(&s.robot, prev_modes, modes, l)
        .into_iter()
        .map(|link| 1.0 - crate::model::dot(prev.bends[l][link], z[link]))
        .sum();
    joints + ends
}

/// Turns over the bend axes of every unit of `st` (z → −z on every link)
/// where that makes its joints travel less from `prev` ([`joint_travel`]).
/// The points, link axes and every row of the NLP are the same either way
/// (the bend angles change sign, twist angles do not): the turned pose is
/// the same pose reached with less joint motion.
fn align_joints(
    s: &Scenario,
    prev: &KnotState,
    prev_modes: &StepModes,
    modes: &StepModes,
    st: &mut KnotState,
) {
    for l in 0..st.bends.len() {
        let turned = st.bends[l].map(|z| z.map(|c| -c));
        let travel = |z| joint_travel(s, prev, (&st.axes[l], z), prev_modes, modes, l);
        if travel(&turned) < travel(&st.bends[l]) {
            st.bends[l] = turned;
        }
    }
}

/// `st` with unit `l`'s middle links (frames 2 to 5) turned by π about the
/// line through frames 2 and 5: the same end links and the other elbow, as
/// a reflection of the middle frames in the unit's plane. Every bend axis
/// turns to −z, so each joint keeps its shared axis. `None` when the
/// middle joints (2–5) do not all bend (the turn would not keep their
/// axes shared) or frames 2 and 5 coincide.
fn other_elbow(s: &Scenario, st: &KnotState, l: usize) -> Option<KnotState> {
    if !crate::model::middle_joints_bend(&s.robot) {
        return None;
    }
    let (a, b) = (2, FRAMES - 3);
    let pts = &st.points[l];
    let d = crate::model::sub(pts[b], pts[a]);
    let len = crate::model::dot(d, d).sqrt();
    if len < 1e-6 {
        return None;
    }
    let u = d.map(|c| c / len);
    // v ↦ 2(u·v)u − v: the half turn about u.
    let turn = |v: [f64; 3]| {
        let k = 2.0 * crate::model::dot(u, v);
        [k * u[0] - v[0], k * u[1] - v[1], k * u[2] - v[2]]
    };
    let mut out = st.clone();
    for j in a + 1..b {
        let r = turn(crate::model::sub(pts[j], pts[a]));
        out.points[l][j] = [pts[a][0] + r[0], pts[a][1] + r[1], pts[a][2] + r[2]];
    }
    for k in a..b {
        out.axes[l][k] = turn(st.axes[l][k]);
    }
    out.bends[l] = st.bends[l].map(|z| z.map(|c| -c));
    Some(out)
}

/// Adds Σ ‖p − p_target‖² over every joint point of knot `k` to the objective.
fn track_pose(nb: &mut NlpBuilder, k: usize, target: &KnotState) {
    for (l, pts) in nb.knots[k].points.clone().iter().enumerate() {
        for (j, p) in pts.iter().enumerate() {
            for c in 0..3 {
                nb.track(p[c], target.points[l][j][c], 1.0);
            }
        }
    }
}

/// The joint speed limit of a sub-knot under `--joint-speed enforce`: the
/// states of its units at the two knots of its step (fixed) and the step's
/// Δt. Each half step turns every joint by at most ω·(Δt/2)/1.5, as polish
/// holds a whole step to ω·Δt/1.5, so the exported curve through the
/// sub-knot keeps the limit too.
#[derive(Debug, Clone)]
pub struct SubKnotSpeed {
    /// The states at knots t and t+1.
    pub knots: [KnotState; 2],
    /// Δt of step t → t+1, s.
    pub dt: f64,
}

/// Solves one sub-knot (the middle of a step, `crate::sub_knots`) with the
/// per-knot NLP of knot `t`: `modes` are the latches that hold over the
/// step, with no contact force (every box latch in `modes.opening`), the
/// boxes are held at `start`'s positions (their mid-step path points), and
/// the joint points, link axes and bend axes track `start`'s (the warm
/// start). A near miss is
/// restarted warm from where it stopped, as a polished knot is, while it
/// improves (a warm restart that does not is repeated cold). With
/// `joint_speed`, every joint turns within the limit from both knots of
/// the step ([`SubKnotSpeed`]). Returns the best state and its largest
/// violation.
#[allow(clippy::too_many_arguments)]
pub fn solve_sub_knot(
    s: &Scenario,
    world: &World,
    t: usize,
    modes: &StepModes,
    start: &KnotState,
    joint_speed: Option<&SubKnotSpeed>,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
) -> (KnotState, f64) {
    let mut from = start.clone();
    let mut warm = false;
    let mut best: Option<(f64, KnotState)> = None;
    for _ in 0..=MAX_RESTARTS {
        let mut nb = NlpBuilder::new(s, world);
        nb.friction_pyramid = true;
        nb.joint_speed = joint_speed.is_some();
        let k = nb.add_knot(t, modes, &from);
        if let Some(speed) = joint_speed {
            for knot in &speed.knots {
                nb.joint_speed_from(k, knot, modes, modes, speed.dt / 2.0);
            }
        }
        nb.hold_box_and_forces(k, start);
        track_pose(&mut nb, k, start);
        track_rotations(&mut nb, k, start);
        let kv = nb.knots[k].clone();
        nb.add_proximal();
        let compiled = CompiledNlp::new(&nb.model);
        let run = NlpSettings {
            warm_start: warm,
            ..settings.clone()
        };
        let sol = backend.solve(&compiled, &run);
        let worst = violations(&nb.model, &sol.x)
            .into_iter()
            .fold(0.0, f64::max);
        let st = kv.read(&sol.x);
        let improved = best.as_ref().is_none_or(|b| worst < b.0);
        if improved {
            best = Some((worst, st.clone()));
        }
        if worst <= TOLERANCE || worst > REFINE_BELOW {
            break;
        }
        if improved {
            from = st;
            warm = true;
        } else if warm {
            // A warm restart that did not improve is repeated cold.
            from = best.as_ref().expect("set").1.clone();
            warm = false;
        } else {
            break;
        }
    }
    let (worst, st) = best.expect("at least one attempt");
    (st, worst)
}

/// Adds Σ ‖x − x_target‖² + ‖z − z_target‖² over every link axis and bend
/// axis of knot `k` to the objective: the joint angles stay near the
/// target's (a unit whose bend axes all turn to −z has the same points but
/// the opposite bend angles and twists of π).
fn track_rotations(nb: &mut NlpBuilder, k: usize, target: &KnotState) {
    let kv = nb.knots[k].clone();
    for l in 0..kv.axes.len() {
        for j in 0..LINKS {
            for c in 0..3 {
                nb.track(kv.axes[l][j][c], target.axes[l][j][c], 1.0);
                nb.track(kv.bends[l][j][c], target.bends[l][j][c], 1.0);
            }
        }
    }
}

/// Whether polish holds the joints to the robot's speed limit
/// (`robot.joint_speed`, ω).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JointSpeed {
    /// Not held: the checker reports the joint speeds (executability).
    #[default]
    Report,
    /// Every joint turns by at most ω·Δt/1.5 per step
    /// ([`crate::formulation::nlp::INTERPOLATION_PEAK`]),
    /// so the curve `limms export --rate` draws through the knots stays
    /// within ω on the plan's own clock; each knot's pose starts with its
    /// bend axes turned to the side that travels less from the knot before.
    Enforce,
}

/// How far polish goes when a knot fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PolishScope {
    /// Polish every knot (the best effort for a plan that will not pass),
    /// knot by knot only: the coupled tail is not tried.
    AllKnots,
    /// Stop at the first knot that stays infeasible, after trying the
    /// coupled tail from two knots before it: the later knots keep their
    /// ADMM poses. Cheap for an iterate that is only being tried.
    UntilFirstFailure,
}

/// Runs polish from the ADMM outcome.
pub fn polish(
    s: &Scenario,
    world: &World,
    admm: &AdmmOutcome,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
    scope: PolishScope,
    joint_speed: JointSpeed,
) -> PolishOutcome {
    let clock = std::time::Instant::now();
    let enforce = joint_speed == JointSpeed::Enforce;
    let mut before: Vec<KnotState> = (0..admm.modes.len()).map(|t| guess(admm, t)).collect();
    for t in (1..before.len()).filter(|_| enforce) {
        let (done, rest) = before.split_at_mut(t);
        align_joints(
            s,
            &done[t - 1],
            &admm.modes[t - 1],
            &admm.modes[t],
            &mut rest[0],
        );
    }
    let horizon = Horizon {
        s,
        world,
        admm,
        joint_speed: enforce,
    };
    let reference_model = whole_horizon(&horizon, &before);
    let violation_before = evaluate(&reference_model, &before, &admm.box_arrival);
    let compiled = CompiledNlp::new(&reference_model.model);
    let size = (
        compiled.num_variables(),
        compiled.num_equalities(),
        compiled.num_constraints() - compiled.num_equalities(),
    );
    let dt = s.step_durations();
    let mut states: Vec<KnotState> = Vec::new();
    // Box arrival velocities per knot: the LP's, unless the tail moved the box.
    let mut arrivals = admm.box_arrival.clone();
    let mut coupled_from = None;
    let mut status = NlpStatus::Optimal;
    let mut failed_knot = None;
    let mut iterations = 0;
    let mut time_limits = 0;
    for (t, modes) in admm.modes.iter().enumerate() {
        let mut g = before[t].clone();
        if t > 0 && enforce {
            align_joints(s, &states[t - 1], &admm.modes[t - 1], modes, &mut g);
        }
        if failed_knot.is_some() && scope == PolishScope::UntilFirstFailure {
            states.push(g);
            continue;
        }
        // Attempts: from the ADMM pose; then, when that fails (typically a
        // speed limit to the knot before), from the previous knot's polished
        // pose, tracking the ADMM pose and then the previous pose.
        let cold = Attempt::cold;
        let mut attempts = vec![cold(g.clone(), g.clone())];
        if t > 0 {
            let mut from_prev = g.clone();
            let prev = &states[t - 1];
            from_prev.points = prev.points.clone();
            from_prev.axes = prev.axes.clone();
            from_prev.bends = prev.bends.clone();
            attempts.push(cold(from_prev.clone(), g.clone()));
            attempts.push(cold(from_prev.clone(), from_prev));
        }
        // Then the LP's own (relaxed-kinematics) points as start and target.
        let mut from_lp = admm.mip_states[t].clone();
        from_lp.box_velocity = g.box_velocity.clone();
        from_lp.planes = g.planes.clone();
        attempts.push(cold(from_lp.clone(), from_lp));
        // Last, the ADMM pose with one held unit's other elbow: a chain
        // folded the wrong way (down against a floor, say) is a local
        // minimum that no start near it leaves.
        let elbows: Vec<(usize, KnotState)> = (0..s.units.count)
            .filter(|&l| modes.unit_modes[l] != UnitMode::Free)
            .filter_map(|l| other_elbow(s, &g, l).map(|turned| (l, turned)))
            .collect();
        for (_, turned) in &elbows {
            attempts.push(cold(turned.clone(), turned.clone()));
        }
        if t > 0 && enforce {
            // With the joint speeds held, a held unit whose other elbow is
            // nearer the previous knot's joints starts there first: the
            // knot NLPs of ADMM do not see the speed limit and may flip an
            // elbow between knots (hardware-lift's knot 5).
            let prev = &states[t - 1];
            let travel = |st: &KnotState, l: usize| {
                let axes = (&st.axes[l], &st.bends[l]);
                joint_travel(s, prev, axes, &admm.modes[t - 1], modes, l)
            };
            for (l, mut turned) in elbows {
                align_joints(s, prev, &admm.modes[t - 1], modes, &mut turned);
                if travel(&turned, l) < travel(&g, l) {
                    attempts.insert(0, cold(turned.clone(), turned));
                }
            }
        }
        let prev = (t > 0).then(|| Neighbour {
            state: &states[t - 1],
            modes: &admm.modes[t - 1],
            dt: dt[t - 1],
        });
        let solved = solve_knot(&horizon, backend, settings, t, &g, attempts, prev, None);
        iterations += solved.iterations;
        time_limits += solved.time_limits;
        let (mut worst, mut st, mut st_status) = (solved.worst, solved.state, solved.status);
        if worst > TOLERANCE && failed_knot.is_none() && scope == PolishScope::UntilFirstFailure {
            // The box held where the fixed-mode LP put it may be out of the
            // legs' reach: solve the rest of the horizon as one coupled NLP
            // in which the box moves by its dynamics.
            debug_assert_eq!(states.len(), t, "every knot before t is done");
            let tail = polish_tail(&horizon, backend, settings, &before, &states);
            iterations += tail.iterations;
            time_limits += tail.time_limits;
            if let Some(done) = tail.solved {
                states.truncate(done.from);
                states.extend(done.states);
                arrivals.truncate(done.from);
                arrivals.extend(done.arrivals);
                coupled_from = Some(done.from);
                break;
            }
        }
        if worst > TOLERANCE && enforce && t > 1 {
            // When no coupled tail passes, the limit to the knot before may
            // be what no start meets: the knots before move towards this
            // one (hardware-lift's knot 5 with the joint torques held too,
            // where the tip reaches the wall from a mounted pose that ADMM
            // left far from it).
            let swept = sweep_back(&horizon, backend, settings, t, &g, &states);
            iterations += swept.iterations;
            time_limits += swept.time_limits;
            if let Some(mut joined) = swept.joined {
                st = joined.pop().expect("the sweep ends at knot t");
                states.truncate(t - joined.len());
                states.extend(joined);
                (worst, st_status) = (swept.worst, NlpStatus::Optimal);
            }
        }
        if worst > TOLERANCE && failed_knot.is_none() {
            failed_knot = Some(t);
            status = if st_status.converged() {
                NlpStatus::Failed(format!("violation {worst:.1e}"))
            } else {
                st_status
            };
        }
        states.push(st);
    }
    let violation_after = evaluate(&reference_model, &states, &arrivals);
    PolishOutcome {
        status,
        failed_knot,
        states,
        violation_before,
        violation_after,
        iterations,
        coupled_from,
        time_limits,
        seconds: clock.elapsed().as_secs_f64(),
        size,
        joint_speed,
    }
}

/// A knot a polished knot is tied to by the speed limits.
#[derive(Clone, Copy)]
struct Neighbour<'a> {
    state: &'a KnotState,
    modes: &'a StepModes,
    /// The step between the two knots, s.
    dt: f64,
}

/// The best of a knot's attempts.
struct SolvedKnot {
    /// Its largest violation.
    worst: f64,
    state: KnotState,
    status: NlpStatus,
    iterations: usize,
    time_limits: usize,
}

/// Polishes knot t: its attempts in order (each near miss restarted, see
/// [`MAX_RESTARTS`]) until one is feasible to [`TOLERANCE`], with the box and
/// forces held at `g`'s and the speed limits to the neighbouring knots
/// given; returns the best attempt.
#[allow(clippy::too_many_arguments)]
fn solve_knot(
    h: &Horizon,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
    t: usize,
    g: &KnotState,
    attempts: Vec<Attempt>,
    prev: Option<Neighbour>,
    next: Option<Neighbour>,
) -> SolvedKnot {
    let (s, world, admm, enforce) = (h.s, h.world, h.admm, h.joint_speed);
    let modes = &admm.modes[t];
    let (mut iterations, mut time_limits) = (0, 0);
    let mut best: Option<(f64, KnotState, NlpStatus)> = None;
    let mut attempts = std::collections::VecDeque::from(attempts);
    let mut restarts = 0;
    let warm_settings = NlpSettings {
        warm_start: true,
        ..settings.clone()
    };
    while let Some(Attempt {
        start,
        target,
        warm,
    }) = attempts.pop_front()
    {
        let mut nb = NlpBuilder::new(s, world);
        nb.friction_pyramid = true;
        nb.joint_speed = enforce;
        nb.joint_torque = admm.joint_torque;
        let k = nb.add_knot(t, modes, &start);
        nb.hold_box_and_forces(k, g);
        for n in prev.iter().chain(&next) {
            if enforce {
                nb.joint_speed_from(k, n.state, n.modes, modes, n.dt);
            }
            let free_both: Vec<bool> = (0..s.units.count)
                .map(|l| {
                    modes.unit_modes[l] == UnitMode::Free && n.modes.unit_modes[l] == UnitMode::Free
                })
                .collect();
            nb.speed_from(k, n.state, n.dt, &free_both);
        }
        track_pose(&mut nb, k, &target);
        let kv = nb.knots[k].clone();
        nb.add_proximal();
        let compiled = CompiledNlp::new(&nb.model);
        let sol = backend.solve(&compiled, if warm { &warm_settings } else { settings });
        iterations += sol.iterations;
        time_limits += usize::from(sol.status == NlpStatus::TimeLimit);
        let per_family = violations(&nb.model, &sol.x);
        let (worst_family, worst) =
            per_family
                .iter()
                .enumerate()
                .fold((0, 0.0), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
        tracing::debug!(
            "polish knot {t}{}: {:?} it {} {:.2}s worst {worst:.2e} ({:?})",
            if warm { " (warm)" } else { "" },
            sol.status,
            sol.iterations,
            sol.seconds,
            Family::ALL[worst_family]
        );
        let mut st = kv.read(&sol.x);
        st.box_velocity = g.box_velocity.clone();
        // A near miss (an `Acceptable` stop, a failed line search or the
        // iteration limit close to the end) usually finishes when
        // restarted from where it stopped, as long as it keeps improving.
        // The restart is warm (it stays near the point); when a warm
        // restart does not improve, the same point is restarted cold.
        let improved = best.as_ref().is_none_or(|b| worst < b.0);
        if worst > TOLERANCE && restarts < MAX_RESTARTS {
            if worst <= REFINE_BELOW && improved {
                restarts += 1;
                attempts.push_front(Attempt {
                    start: st.clone(),
                    target,
                    warm: true,
                });
            } else if warm {
                restarts += 1;
                attempts.push_front(Attempt::cold(start, target));
            }
        }
        if improved {
            best = Some((worst, st, sol.status.clone()));
        }
        if worst <= TOLERANCE {
            break;
        }
    }
    let (worst, state, status) = best.expect("at least one attempt");
    SolvedKnot {
        worst,
        state,
        status,
        iterations,
        time_limits,
    }
}

/// Knots before a failed one that [`sweep_back`] may re-solve.
const SWEEP_BACK: usize = 4;

/// What [`sweep_back`] did.
struct Swept {
    /// The re-solved knots `t − len + 1 ..= t`, when the sweep joined the
    /// polished ones.
    joined: Option<Vec<KnotState>>,
    /// The largest violation of the joined knots.
    worst: f64,
    iterations: usize,
    time_limits: usize,
}

/// Knot t solved without the speed limits to the knot before, then the
/// knots before it re-solved backwards, each within the limits of the knot
/// after it, until one also meets those of its own polished predecessor
/// (at most [`SWEEP_BACK`] knots, never knot 0). Nothing is joined when
/// knot t fails on its own or no knot of the sweep joins the polished ones.
fn sweep_back(
    h: &Horizon,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
    t: usize,
    g: &KnotState,
    done: &[KnotState],
) -> Swept {
    let (admm, dt) = (h.admm, h.s.step_durations());
    let cold = |st: &KnotState| Attempt::cold(st.clone(), st.clone());
    let own = solve_knot(h, backend, settings, t, g, vec![cold(g)], None, None);
    let mut out = Swept {
        joined: None,
        worst: own.worst,
        iterations: own.iterations,
        time_limits: own.time_limits,
    };
    if own.worst > TOLERANCE {
        return out;
    }
    let mut states = vec![own.state];
    for j in (t.saturating_sub(SWEEP_BACK).max(1)..t).rev() {
        let next = Neighbour {
            state: states.last().expect("knot t is solved"),
            modes: &admm.modes[j + 1],
            dt: dt[j],
        };
        let prev = Neighbour {
            state: &done[j - 1],
            modes: &admm.modes[j - 1],
            dt: dt[j - 1],
        };
        let start = || vec![cold(&done[j])];
        let both = solve_knot(
            h,
            backend,
            settings,
            j,
            &done[j],
            start(),
            Some(prev),
            Some(next),
        );
        out.iterations += both.iterations;
        out.time_limits += both.time_limits;
        if both.worst <= TOLERANCE {
            states.push(both.state);
            states.reverse();
            out.worst = out.worst.max(both.worst);
            out.joined = Some(states);
            return out;
        }
        let alone = solve_knot(h, backend, settings, j, &done[j], start(), None, Some(next));
        out.iterations += alone.iterations;
        out.time_limits += alone.time_limits;
        if alone.worst > TOLERANCE {
            return out;
        }
        out.worst = out.worst.max(alone.worst);
        states.push(alone.state);
    }
    out
}

/// Knots before a failed one that the coupled tail also re-solves, so that
/// their forces can move the box the failed knot needs (knot 0, where the box
/// starts at rest, is never re-solved).
const TAIL_BACK: usize = 2;

/// Most unit-knots (knots × units) a coupled tail may span: its NLP grows
/// with both, and its solver iterations cost more than the knots' own
/// together. With 4 units: heavy-box's passing tail of 6 knots took 870
/// iterations in 67–74 s; wide-truck's of 14 knots ran 140 iterations in
/// 346 s to the wall-clock limit, far from feasible, and one of 7 knots 284
/// iterations in 300 s (beside another job). One unit's tails of 7 knots
/// took 0.1–11 s.
const MAX_TAIL_UNIT_KNOTS: usize = 24;

/// When a coupled tail gives up: after 100 iterations whose primal
/// infeasibility (ripopt's measure) never fell below 1e-2. wide-truck's tail
/// on iterate 0 never got below 0.85 in its first 100 iterations (7 s); run
/// to the 299-iteration limit it took 353 s, its multipliers grew to 1e15,
/// and it still broke the constraints by 0.11. The tails that passed
/// (wide-truck's iterate 1, truck-jump's, light-box's) are not cut.
const TAIL_GIVE_UP: GiveUp = GiveUp {
    after_iterations: 100,
    above: 1e-2,
};

/// A coupled tail that reached tolerance.
struct SolvedTail {
    /// Its first knot.
    from: usize,
    /// States of that knot and every later one.
    states: Vec<KnotState>,
    /// Their box arrival velocities.
    arrivals: Vec<Vec<[f64; 3]>>,
}

/// What [`polish_tail`] did.
struct TailOutcome {
    solved: Option<SolvedTail>,
    iterations: usize,
    time_limits: usize,
}

/// The rest of the horizon from `failed − TAIL_BACK` in one NLP with the
/// couplings of the reference model (box dynamics, speed limits): the box
/// positions and contact forces are free, the knots before it are held at
/// their polished states `done` (every knot before the failed one). Each
/// knot's points track their ADMM pose in `guesses`.
/// Not tried when the tail would span more than [`MAX_TAIL_UNIT_KNOTS`], or when
/// every box rests from its first knot to the failed one (hardware-lift's
/// knot 3, the box on its shelf: eight tails, 35 s, none feasible).
fn polish_tail(
    h: &Horizon,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
    guesses: &[KnotState],
    done: &[KnotState],
) -> TailOutcome {
    let (s, admm) = (h.s, h.admm);
    // The knot that failed is the first one not done.
    let failed = done.len();
    let from = failed.saturating_sub(TAIL_BACK).max(1).min(failed);
    let mut out = TailOutcome {
        solved: None,
        iterations: 0,
        time_limits: 0,
    };
    let t_n = admm.modes.len();
    // Only a box that moves somewhere in from..=failed can be placed
    // otherwise by the tail; resting boxes stay where they are.
    let box_moves = admm.modes[from..=failed]
        .iter()
        .any(|m| m.box_modes.iter().any(|&b| b != BoxMode::Stable));
    if from == 0 || (t_n - from) * s.units.count > MAX_TAIL_UNIT_KNOTS || !box_moves {
        return out;
    }
    let starts: Vec<KnotState> = done.iter().chain(&guesses[failed..]).cloned().collect();
    let mut nb = whole_horizon(h, &starts);
    for (t, st) in done.iter().enumerate().take(from) {
        nb.hold_knot(t, st, &admm.box_arrival[t]);
    }
    for (t, target) in guesses.iter().enumerate().skip(from) {
        track_pose(&mut nb, t, target);
    }
    nb.add_proximal();
    let mut warm = false;
    let mut best = f64::INFINITY;
    for _ in 0..=MAX_RESTARTS {
        let compiled = CompiledNlp::new(&nb.model);
        // The knots' own time limit for each knot of the tail (a safety net,
        // as for the whole-horizon ADMM NLP): the iteration limit ends the
        // solve, so the tail does not depend on the machine's speed.
        // (wide-truck's first tail of 6 knots ran 220 iterations in 300 s.)
        let run = NlpSettings {
            warm_start: warm,
            time_limit: settings.time_limit * (t_n - from) as f64,
            give_up: Some(TAIL_GIVE_UP),
            ..settings.clone()
        };
        let sol = backend.solve(&compiled, &run);
        out.iterations += sol.iterations;
        out.time_limits += usize::from(sol.status == NlpStatus::TimeLimit);
        let worst = violations(&nb.model, &sol.x)
            .into_iter()
            .fold(0.0, f64::max);
        tracing::debug!(
            "polish knots {from}-{} coupled{}: {:?} it {} {:.2}s worst {worst:.2e}",
            t_n - 1,
            if warm { " (warm)" } else { "" },
            sol.status,
            sol.iterations,
            sol.seconds
        );
        if worst <= TOLERANCE {
            let states = nb.knots[from..].iter().map(|kv| kv.read(&sol.x)).collect();
            let arrivals = nb.knots[from..]
                .iter()
                .map(|kv| {
                    kv.box_arrival
                        .iter()
                        .map(|a| a.map_or([0.0; 3], |a| a.map(|v| sol.x[v.index()])))
                        .collect()
                })
                .collect();
            out.solved = Some(SolvedTail {
                from,
                states,
                arrivals,
            });
            break;
        }
        if worst > REFINE_BELOW || worst >= best {
            break;
        }
        best = worst;
        warm = true;
        nb.model.initial = sol.x;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// throwing's knot-2 arm, folded up (the committed plan's pose): base
    /// on the box's −x face at (0.4, 0, 0.15), tip on the wall at
    /// (0, 0, 0.3).
    fn folded_up() -> KnotState {
        let mut st = KnotState {
            points: vec![[
                [0.4, 0.0, 0.15],
                [0.35, 0.0, 0.15],
                [0.276, 0.0, 0.15],
                [0.306, 0.0, 0.479],
                [0.342, 0.0, 0.548],
                [0.124, 0.0, 0.3],
                [0.05, 0.0, 0.3],
                [0.0, 0.0, 0.3],
            ]],
            ..KnotState::default()
        };
        st.derive_rotations();
        st
    }

    #[test]
    fn the_other_elbow_keeps_the_end_links_and_every_link_length() {
        let s = Scenario::load("throwing").unwrap();
        let st = folded_up();
        let turned = other_elbow(&s, &st, 0).expect("the default robot's middle joints bend");
        let (p, q) = (&st.points[0], &turned.points[0]);
        for j in [0, 1, 2, 5, 6, 7] {
            assert_eq!(p[j], q[j], "frame {j} moved");
        }
        let dist = |a: [f64; 3], b: [f64; 3]| {
            crate::model::dot(crate::model::sub(a, b), crate::model::sub(a, b)).sqrt()
        };
        for k in 0..LINKS {
            assert!(
                (dist(p[k], p[k + 1]) - dist(q[k], q[k + 1])).abs() < 1e-12,
                "link {k}"
            );
            let (x, z) = (turned.axes[0][k], turned.bends[0][k]);
            assert!(crate::model::dot(x, z).abs() < 1e-12, "link {k}: x·z");
            assert_eq!(z, st.bends[0][k].map(|c| -c), "link {k}: bend axis");
        }
        // Frames 3 and 4 mirrored in the unit's plane (y = 0) across the
        // line through frames 2 and 5: the fold now points down and back.
        assert!(q[3][1].abs() < 1e-12 && q[4][1].abs() < 1e-12);
        assert!(dist(p[3], q[3]) > 0.3, "frame 3 stayed at {:?}", q[3]);
        let u = crate::model::sub(p[5], p[2]);
        let side = |r: [f64; 3]| {
            let w = crate::model::sub(r, p[2]);
            u[0] * w[2] - u[2] * w[0]
        };
        assert!(
            side(p[3]) * side(q[3]) < 0.0,
            "frame 3 on the same side of the line"
        );
        // Turned twice, the pose is the one it started from.
        let back = other_elbow(&s, &turned, 0).unwrap();
        for j in 0..FRAMES {
            assert!(dist(back.points[0][j], p[j]) < 1e-12, "frame {j}");
        }
    }
}
