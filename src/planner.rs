//! The pipeline: scenario → MIP + per-knot NLPs → ADMM → polish → plan,
//! verified by the independent checker.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::admm::{self, AdmmOutcome, AdmmSettings};
use crate::error::{Error, Infeasibility};
use crate::formulation::mip::MipFormulation;
use crate::formulation::nlp::KnotState;
use crate::formulation::{ContactKind, EndName, Family, StepModes};
use crate::model::{World, LINKS};
use crate::output::plan::{
    AdmmSection, BoxState, Connection, ContactForce, EarlyStop, Frame, Plan, PolishSection, Stats,
    Step, TimeLimitsHit, UnitState, SCHEMA_VERSION,
};
use crate::polish::{self, JointSpeed, PolishOutcome, PolishScope};
use crate::scenario::{ResolvedRule, RuleKind, Scenario};
use crate::solve::{MipBackend, MipSettings, MipSolverChoice, MipStatus, NlpSettings};
use crate::Result;

/// Settings of a planning run, with documented defaults.
#[derive(Debug, Clone)]
pub struct PlanSettings {
    /// ADMM settings (15 iterations, ρ = 1.3, W⁰ = 1, tolerance 1 mm).
    pub admm: AdmmSettings,
    /// Polish NLP settings ([`crate::polish::default_settings`]: 300
    /// iterations, 300 s safety limit, tolerances 1e-9).
    pub polish: NlpSettings,
    /// MIP solver (default HiGHS).
    pub mip_solver: MipSolverChoice,
    /// Checker tolerance in SI units (default 1e-6).
    pub check_tolerance: f64,
    /// Wall-clock budget of the whole run, s (default `None`: no budget).
    /// Like Ctrl-C it is polled between solver calls: once it is spent,
    /// ADMM ends after the iteration in progress (at least one runs, so
    /// that there is a plan; each solve keeps its own time limit) and the
    /// best plan so far is returned, not complete, with
    /// [`EarlyStop::TimeBudget`].
    pub time_budget: Option<f64>,
    /// Whether polish holds the joints to `robot.joint_speed` (default
    /// [`JointSpeed::Report`]: reported by the checker, not held).
    pub joint_speed: JointSpeed,
}

impl Default for PlanSettings {
    fn default() -> Self {
        PlanSettings {
            admm: AdmmSettings::default(),
            polish: polish::default_settings(),
            mip_solver: MipSolverChoice::Highs,
            check_tolerance: 1e-6,
            time_budget: None,
            joint_speed: JointSpeed::Report,
        }
    }
}

/// Plans a scenario end to end. `stop` ends ADMM early (Ctrl-C), and so
/// does a spent [`PlanSettings::time_budget`]; the plan is then marked
/// incomplete, with the reason in [`Plan::stopped_early`]. `progress` sees
/// every ADMM iteration and the start of every long solver step.
pub fn plan(
    s: &Scenario,
    settings: &PlanSettings,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(crate::progress::Progress<'_>),
) -> Result<Plan> {
    let clock = Instant::now();
    // A budget too large for a `Duration` is no budget.
    let budget = settings
        .time_budget
        .and_then(|b| Duration::try_from_secs_f64(b.max(0.0)).ok());
    let Some(deadline) = budget.and_then(|b| clock.checked_add(b)) else {
        return plan_until(s, settings, stop, None, clock, progress);
    };
    // A watcher raises the run's own flag on Ctrl-C or once the budget is
    // spent, whichever comes first; the run polls that flag.
    let halt = AtomicBool::new(false);
    let spent = AtomicBool::new(false);
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        scope.spawn(|| {
            while !done.load(Ordering::SeqCst) {
                if Instant::now() >= deadline {
                    spent.store(true, Ordering::SeqCst);
                    halt.store(true, Ordering::SeqCst);
                    break;
                }
                if stop.load(Ordering::SeqCst) {
                    halt.store(true, Ordering::SeqCst);
                    break;
                }
                std::thread::sleep(Duration::from_millis(20));
            }
        });
        // Set on drop, so that a panic in the run also ends the watcher
        // (the scope joins it before the panic goes on).
        struct SetOnDrop<'a>(&'a AtomicBool);
        impl Drop for SetOnDrop<'_> {
            fn drop(&mut self) {
                self.0.store(true, Ordering::SeqCst);
            }
        }
        let _done = SetOnDrop(&done);
        plan_until(s, settings, &halt, Some(&spent), clock, progress)
    })
}

/// [`plan`] polling `stop`; `budget_spent` says whether a raised `stop`
/// means the time budget (else an interrupt).
fn plan_until(
    s: &Scenario,
    settings: &PlanSettings,
    stop: &AtomicBool,
    budget_spent: Option<&AtomicBool>,
    clock: Instant,
    progress: &mut dyn FnMut(crate::progress::Progress<'_>),
) -> Result<Plan> {
    // What a raised `stop` means.
    let cause = || {
        if budget_spent.is_some_and(|b| b.load(Ordering::SeqCst)) {
            EarlyStop::TimeBudget
        } else {
            EarlyStop::Interrupted
        }
    };
    let mip_backend = settings.mip_solver.backend()?;
    crate::precheck::precheck(s)?;
    let world = World::new(s);
    let mut mip = MipFormulation::new(s, &world);
    let (mip_continuous, mip_binary, mip_rows) = (
        mip.model.columns.len() - mip.model.integer_count(),
        mip.model.integer_count(),
        mip.model.rows.len(),
    );
    let nlp_backend = crate::solve::ripopt::Ripopt;
    // Try to polish every ADMM iterate, up to its first knot that stays
    // infeasible; stop at the first one that polishes to a plan that passes
    // the checker.
    // Otherwise the iterate that got furthest (ties: the smaller violation,
    // then the later iterate) is polished over all knots as the best effort.
    // An iterate whose plan passes ranks above every one whose plan does not:
    // `best` keeps whether its plan passed the checker, and the sub-knots
    // that plan was checked with (the final plan reuses them).
    let mut best: Option<(AdmmOutcome, PolishOutcome, bool, Option<SubKnots>)> = None;
    let mut polish_seconds = 0.0;
    let mut polish_time_limits = 0;
    let mut planned = false;
    let mut on_iterate = |o: &AdmmOutcome| {
        let pol = polish::polish(
            s,
            &world,
            o,
            &nlp_backend,
            &settings.polish,
            PolishScope::UntilFirstFailure,
            settings.joint_speed,
        );
        polish_seconds += pol.seconds;
        polish_time_limits += pol.time_limits;
        // Feasible: every knot polished, and the plan they make passes the
        // independent checker (which measures some families otherwise than
        // the NLP's rows do).
        let checked = (pol.failed_knot.is_none()
            && pol.max_violation_after() <= settings.check_tolerance)
            .then(|| {
                with_sub_knots(
                    assemble(s, o, &pol, None),
                    &settings.polish,
                    &mut polish_seconds,
                )
            });
        let feasible = checked
            .as_ref()
            .is_some_and(|p| crate::check::check_plan(p, settings.check_tolerance).passed);
        let sub_knots: Option<SubKnots> =
            checked.map(|p| p.steps.into_iter().map(|st| st.sub_knot).collect());
        // A plan that passes beats one that does not, whatever their
        // polish violations (a coupled tail can polish every knot and still
        // fail the checker).
        let better = best
            .as_ref()
            .is_none_or(|(_, b, b_feasible, _)| rank(&pol, feasible) >= rank(b, *b_feasible));
        if better {
            best = Some((o.clone(), pol, feasible, sub_knots));
        }
        planned |= feasible;
        feasible
    };
    let last = admm::run(
        s,
        &world,
        &mut mip,
        mip_backend.as_ref(),
        &nlp_backend,
        &settings.admm,
        stop,
        progress,
        &mut on_iterate,
    )
    .map_err(|e| match e {
        Error::Infeasible(why) => Error::Infeasible(blame_rules(
            s,
            mip_backend.as_ref(),
            &settings.admm.first_mip,
            why,
        )),
        Error::Stopped { stage, .. } => Error::Stopped {
            cause: cause(),
            stage,
        },
        e => e,
    })?;
    let interrupted = stop.load(Ordering::SeqCst);
    // A stop raised during the iteration that planned stopped nothing.
    let stopped_early = (interrupted && !planned).then(cause);
    let (mut outcome, mut pol, _, mut sub_knots) = best.expect("ADMM offers every iterate");
    // After Ctrl-C the best plan so far is returned as it is: the knots
    // after its first failed one keep their ADMM poses.
    if pol.failed_knot.is_some() && !interrupted {
        pol = polish::polish(
            s,
            &world,
            &outcome,
            &nlp_backend,
            &settings.polish,
            PolishScope::AllKnots,
            settings.joint_speed,
        );
        polish_seconds += pol.seconds;
        polish_time_limits += pol.time_limits;
        sub_knots = None;
    }
    let time_limits_hit = TimeLimitsHit {
        mip: last
            .history
            .iter()
            .filter(|r| r.mip_status.starts_with("time_limit"))
            .count(),
        nlp: last.history.iter().map(|r| r.nlp_time_limits).sum(),
        polish: polish_time_limits,
    };
    outcome.history = last.history;
    outcome.mip_seconds = last.mip_seconds;
    outcome.nlp_seconds = last.nlp_seconds;
    outcome.converged = last.converged;
    let blocked_by = if pol.failed_knot.is_some() && !interrupted {
        let clock = Instant::now();
        let why = blocking_limit(s, &world, &outcome, &nlp_backend, settings);
        polish_seconds += clock.elapsed().as_secs_f64();
        why
    } else {
        None
    };
    let mut plan = assemble(s, &outcome, &pol, stopped_early);
    plan.polish.blocked_by = blocked_by;
    match sub_knots {
        Some(subs) => {
            for (step, sub) in plan.steps.iter_mut().zip(subs) {
                step.sub_knot = sub;
            }
        }
        None => plan = with_sub_knots(plan, &settings.polish, &mut polish_seconds),
    }
    plan.stats = Stats {
        mip_solver: mip_backend.name().into(),
        nlp_solver: "ripopt".into(),
        mip_continuous,
        mip_binary,
        mip_rows,
        nlp_variables: pol.size.0,
        nlp_equalities: pol.size.1,
        nlp_inequalities: pol.size.2,
        mip_seconds: outcome.mip_seconds,
        nlp_seconds: outcome.nlp_seconds,
        polish_seconds,
        total_seconds: clock.elapsed().as_secs_f64(),
        time_limits_hit,
    };
    plan.check = crate::check::check_plan(&plan, settings.check_tolerance);
    Ok(plan)
}

/// Which held joint limit keeps polish from passing on `outcome`, the
/// iterate it failed on: each held limit in turn (the torque, then the
/// speed) is released and polish run again; the first release that makes
/// it pass names its limit, with the checker's worst excess of the plan
/// it then makes. `None` when no limit is held or no release both passes
/// and needs more than its limit.
fn blocking_limit(
    s: &Scenario,
    world: &World,
    outcome: &AdmmOutcome,
    nlp_backend: &dyn crate::solve::NlpBackend,
    settings: &PlanSettings,
) -> Option<String> {
    let torque = outcome.joint_torque;
    let speed = settings.joint_speed == JointSpeed::Enforce;
    let releases = [
        ("joint_torque", torque, false, settings.joint_speed),
        ("joint_speed", speed, torque, JointSpeed::Report),
    ];
    for (family, held, keep_torque, joint_speed) in releases {
        if !held {
            continue;
        }
        let mut released = outcome.clone();
        released.joint_torque = keep_torque;
        let pol = polish::polish(
            s,
            world,
            &released,
            nlp_backend,
            &settings.polish,
            PolishScope::UntilFirstFailure,
            joint_speed,
        );
        if pol.failed_knot.is_some() {
            continue;
        }
        let plan = assemble(s, &released, &pol, None);
        let report = crate::check::check_plan(&plan, settings.check_tolerance);
        let Some(worst) = report
            .executability
            .iter()
            .flat_map(|e| &e.families)
            .find(|f| f.family == family && !f.passed)
        else {
            // Released, the plan still keeps within this limit: it was not
            // the one that blocked; try the next.
            continue;
        };
        return Some(format!(
            "polish passes without holding {family}, and that plan needs {}",
            worst.worst
        ));
    }
    None
}

/// The sub-knot of every step of a plan (`None` where a step has none).
type SubKnots = Vec<Option<crate::output::plan::SubKnot>>;

/// `plan` with its mid-step sub-knots ([`crate::sub_knots::add_sub_knots`]),
/// their seconds added to `seconds`; a plan they cannot be computed for
/// (not well formed) is returned as it is, for the checker to judge.
fn with_sub_knots(mut plan: Plan, settings: &NlpSettings, seconds: &mut f64) -> Plan {
    let clock = Instant::now();
    let _ = crate::sub_knots::add_sub_knots(&mut plan, settings);
    *seconds += clock.elapsed().as_secs_f64();
    plan
}

/// Whether the MIP of `s` has a feasible point (the first one found within
/// `settings`' time limit; a time-out counts as "not shown infeasible").
fn mip_feasible(s: &Scenario, backend: &dyn MipBackend, settings: &MipSettings) -> bool {
    let world = World::new(s);
    let mut mip = MipFormulation::new(s, &world);
    for c in &mut mip.model.columns {
        c.objective = 0.0;
    }
    let first = MipSettings {
        node_limit: None,
        solution_limit: Some(1),
        ..settings.clone()
    };
    let sol = backend.solve(&mip.model, None, &first);
    !matches!(
        sol.status,
        MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded
    )
}

/// `s` without user rule `(kind, index)`.
fn without_rule(s: &Scenario, r: &ResolvedRule) -> Scenario {
    let mut t = s.clone();
    let list = match r.kind {
        RuleKind::Require => &mut t.require,
        RuleKind::Forbid => &mut t.forbid,
    };
    if r.index < list.len() {
        list.remove(r.index);
    }
    t
}

/// When the MIP has no feasible point and the scenario has user rules,
/// names the rules responsible: if the MIP without any rule is feasible, a
/// deletion filter (drop each rule in turn while the rest stay infeasible)
/// leaves a smallest set of rules that conflicts with the MIP's physics
/// (logic rules, reach, forces, regions). Otherwise `why` is returned as it is.
fn blame_rules(
    s: &Scenario,
    backend: &dyn MipBackend,
    settings: &MipSettings,
    why: Infeasibility,
) -> Infeasibility {
    let Ok(rules) = s.mode_rules("scenario") else {
        return why;
    };
    if why.family != "mode plan" || rules.is_empty() {
        return why;
    }
    let mut bare = s.clone();
    bare.require.clear();
    bare.forbid.clear();
    if !mip_feasible(&bare, backend, settings) {
        return why;
    }
    // Drop rules from the back so that indices of the ones kept stay valid.
    let mut current = s.clone();
    let mut needed = Vec::new();
    for r in rules.iter().rev() {
        let candidate = without_rule(&current, r);
        if mip_feasible(&candidate, backend, settings) {
            needed.push(r);
        } else {
            current = candidate;
        }
    }
    needed.reverse();
    let list: Vec<String> = needed
        .iter()
        .map(|r| format!("{} ({})", r.label(), r.describe(s)))
        .collect();
    Infeasibility {
        family: "user rules".into(),
        detail: format!(
            "{} cannot hold {}with the logic rules, reach, force and region limits of the MIP: without {} it has a feasible point, with {} it has none ({})",
            list.join(" and "),
            if needed.len() > 1 { "together " } else { "" },
            if needed.len() > 1 { "any one of them" } else { "it" },
            if needed.len() > 1 { "all of them" } else { "it" },
            why.detail
        ),
    }
}

fn family_map(v: &[f64]) -> BTreeMap<String, f64> {
    Family::ALL
        .iter()
        .zip(v)
        .map(|(f, x)| {
            let name = serde_json::to_value(f)
                .ok()
                .and_then(|j| j.as_str().map(String::from))
                .unwrap_or_default();
            (name, *x)
        })
        .collect()
}

/// The 8 frames of unit `l` in a knot state: each link's rotation
/// [x, z × x, z] from its axes, frame 7 with link 6's.
pub(crate) fn frames_of(state: &KnotState, l: usize) -> Vec<Frame> {
    (0..crate::model::FRAMES)
        .map(|j| {
            let k = j.min(LINKS - 1);
            let x = state.axes[l][k];
            let z = state.bends[l][k];
            let y = [
                z[1] * x[2] - z[2] * x[1],
                z[2] * x[0] - z[0] * x[2],
                z[0] * x[1] - z[1] * x[0],
            ];
            Frame {
                position: state.points[l][j],
                rotation: [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]],
            }
        })
        .collect()
}

fn connections_of(modes: &StepModes, l: usize) -> Vec<Connection> {
    crate::model::End::BOTH
        .iter()
        .filter_map(|&e| {
            modes
                .target(l, e)
                .map(|to| Connection { end: e.into(), to })
        })
        .collect()
}

/// Builds the plan (plan.json's content, its `stats` left empty) from the
/// ADMM modes and the polished states. `stopped_early`: why the run ended
/// early, if it did (the plan is then not complete).
pub fn assemble(
    s: &Scenario,
    admm: &AdmmOutcome,
    pol: &PolishOutcome,
    stopped_early: Option<EarlyStop>,
) -> Plan {
    let dt = s.step_durations();
    let mut time = 0.0;
    let mut steps = Vec::new();
    for (t, modes) in admm.modes.iter().enumerate() {
        let st = &pol.states[t];
        let boxes = (0..s.boxes.len())
            .map(|b| BoxState {
                position: st.box_position[b],
                velocity: st.box_velocity[b],
                mode: modes.box_modes[b],
                region: s.regions[modes.box_regions[b]].name.clone(),
            })
            .collect();
        let units = (0..s.units.count)
            .map(|l| {
                let on_floor = modes.on_floor(l);
                let contact: Vec<EndName> = crate::model::End::BOTH
                    .into_iter()
                    .filter(|e| on_floor[e.index()])
                    .map(EndName::from)
                    .collect();
                UnitState {
                    mode: modes.unit_modes[l],
                    frames: frames_of(st, l),
                    connections: connections_of(modes, l),
                    ground_contact: contact,
                }
            })
            .collect();
        let forces = modes
            .loaded_latches()
            .map(|&(l, _e, b, face, kind)| ContactForce {
                box_index: b,
                face,
                unit: l,
                kind,
                force: st.forces.get(&(b, face, l)).copied().unwrap_or([0.0; 3]),
                latch_moment: match kind {
                    ContactKind::Arm => Some(
                        st.latch_moments
                            .get(&(b, face))
                            .copied()
                            .unwrap_or([0.0; 3]),
                    ),
                    ContactKind::Leg | ContactKind::Mount => None,
                },
            })
            .collect();
        steps.push(Step::new(t, time, dt.get(t).copied(), boxes, units, forces));
        time += dt.get(t).copied().unwrap_or(0.0);
    }
    Plan {
        schema_version: SCHEMA_VERSION,
        limms_version: env!("CARGO_PKG_VERSION").into(),
        complete: stopped_early.is_none(),
        stopped_early,
        scenario: s.clone(),
        steps,
        admm: AdmmSection {
            iterations: admm.history.clone(),
            converged: admm.converged,
        },
        polish: PolishSection {
            status: format!("{:?}", pol.status).to_lowercase(),
            max_violation_before: pol.max_violation_before(),
            max_violation_after: pol.max_violation_after(),
            violation_before: family_map(&pol.violation_before),
            violation_after: family_map(&pol.violation_after),
            iterations: pol.iterations,
            coupled_from: pol.coupled_from,
            joint_speed_enforced: pol.joint_speed == JointSpeed::Enforce,
            joint_torque_enforced: admm.joint_torque,
            blocked_by: None,
        },
        stats: Stats {
            mip_solver: String::new(),
            nlp_solver: String::new(),
            mip_continuous: 0,
            mip_binary: 0,
            mip_rows: 0,
            nlp_variables: 0,
            nlp_equalities: 0,
            nlp_inequalities: 0,
            mip_seconds: 0.0,
            nlp_seconds: 0.0,
            polish_seconds: 0.0,
            total_seconds: 0.0,
            time_limits_hit: TimeLimitsHit::default(),
        },
        check: crate::output::plan::CheckReport {
            passed: false,
            max_violation: f64::NAN,
            tolerance: 0.0,
            families: Vec::new(),
            executability: None,
        },
    }
}
/// How a polished iterate ranks, highest best: a plan that passes the
/// checker (`feasible`) first, then the one whose knot-by-knot polish got
/// furthest (its first failed knot, none above all), then the smaller
/// largest violation.
fn rank(pol: &PolishOutcome, feasible: bool) -> (bool, usize, f64) {
    (
        feasible,
        pol.failed_knot.unwrap_or(usize::MAX),
        -pol.max_violation_after(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polished(failed_knot: Option<usize>, worst: f64) -> PolishOutcome {
        PolishOutcome {
            status: crate::solve::NlpStatus::Optimal,
            failed_knot,
            states: Vec::new(),
            violation_before: vec![1.0],
            violation_after: vec![worst, worst / 2.0],
            iterations: 0,
            coupled_from: None,
            time_limits: 0,
            seconds: 0.0,
            size: (0, 0, 0),
            joint_speed: JointSpeed::Report,
        }
    }

    /// A coupled tail can polish every knot and still fail the checker
    /// (light-box once broke `box_speed` so): the passing plan must win.
    #[test]
    fn a_plan_that_passes_the_checker_outranks_one_that_polished_better() {
        let passing = rank(&polished(None, 5e-8), true);
        let failing = rank(&polished(None, 8e-9), false);
        assert!(passing > failing);
        // Among plans that fail: the furthest polish, then the smaller violation.
        let to_knot_7 = rank(&polished(Some(7), 1e-2), false);
        let to_knot_3 = rank(&polished(Some(3), 1e-9), false);
        assert!(to_knot_7 > to_knot_3);
        assert!(failing > to_knot_7);
        assert!(rank(&polished(Some(7), 1e-3), false) > to_knot_7);
    }
}
