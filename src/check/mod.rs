//! Independent checker: verifies a plan from plan.json alone.
//!
//! Every constraint family is recomputed from the plan's own numbers and its
//! embedded scenario, with nothing shared with the formulations (no MIP/NLP
//! code), so a formulation bug cannot hide behind its own check. Families, in
//! report order (see docs/plan-format.md for the exact equations):
//! `structure`, `logic`, `initial`, `kinematics`, `latching`, `regions`,
//! `collision`, `forces`, `moments`, `dynamics`, `landing`, `path`,
//! `contact_path`, `speed`, `goal`, `rest`.
//!
//! A separate `executability` section (`joint_speed`, `joint_torque`,
//! `contact_stray`) reports the joint-level limits per unit and joint and
//! the stray of latched ends from their box faces between knots. Of it,
//! `joint_speed` and `joint_torque` count towards `passed` when the plan
//! was made to hold them (`--joint-speed enforce`, `--joint-torque
//! enforce`); the rest is reported only (see README, "Executable motions").
//!
//! [`gait`] checks a refined gait (`gait.json`) against its plan.
//!
//! The checker never panics: a malformed plan (wrong counts, NaN, dangling
//! indices) is reported as an infinite violation of `structure`, and the other
//! families skip what they cannot read.

mod contact_path;
mod executability;
pub mod gait;
mod geometry;
mod logic;
mod physics;
mod separation;
mod structure;
pub(crate) mod v3;

pub use contact_path::{largest_stray, STRAY_SAMPLES, STRAY_TOLERANCE};
pub use executability::{executability, EXECUTABILITY_FAMILIES};
pub use separation::overlap_depth;

use crate::formulation::{BoxMode, UnitMode};
use crate::model::{Polytope, BOX_FACES, FRAMES, LINKS};
use crate::output::plan::{BoxState, CheckReport, FamilyCheck, Frame, Plan, Step, UnitState};
use crate::scenario::{RegionKind, Scenario};

/// Names of the families, in report order.
pub const FAMILIES: [&str; 16] = [
    "structure",
    "logic",
    "initial",
    "kinematics",
    "latching",
    "regions",
    "collision",
    "forces",
    "moments",
    "dynamics",
    "landing",
    "path",
    "contact_path",
    "speed",
    "goal",
    "rest",
];

/// Verifies a plan from its own data against its embedded scenario.
pub fn check_plan(plan: &Plan, tolerance: f64) -> CheckReport {
    let ctx = Ctx::new(plan);
    let mut families: Vec<FamilyCheck> = Vec::with_capacity(FAMILIES.len());
    let run = |name: &'static str, counted: bool, f: &dyn Fn(&Ctx, &mut Acc)| {
        let mut acc = Acc::new(name, counted);
        // The checker must never take the caller down: a bug here is reported
        // as an infinite violation of the family rather than a panic.
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&ctx, &mut acc)));
        if outcome.is_err() {
            acc.add(f64::INFINITY, || {
                format!("internal error of the `{name}` check (please report)")
            });
        }
        acc.finish(tolerance)
    };
    families.push(run("structure", true, &structure::structure));
    families.push(run("logic", true, &|c: &Ctx, a: &mut Acc| {
        logic::logic(c, a);
        logic::user_rules(c, a);
    }));
    families.push(run("initial", false, &geometry::initial));
    families.push(run("kinematics", false, &geometry::kinematics));
    families.push(run("latching", false, &geometry::latching));
    families.push(run("regions", false, &geometry::regions));
    families.push(run("collision", false, &geometry::collision));
    families.push(run("forces", false, &physics::forces));
    families.push(run("moments", false, &physics::moments));
    families.push(run("dynamics", false, &physics::dynamics));
    families.push(run("landing", false, &physics::landing));
    families.push(run("path", false, &physics::path));
    families.push(run("contact_path", false, &contact_path::sub_knots));
    families.push(run("speed", false, &|c: &Ctx, a: &mut Acc| {
        geometry::speed(c, a);
        physics::box_speed(c, a);
    }));
    families.push(run("goal", false, &geometry::goal));
    families.push(run("rest", false, &physics::rest));
    // A bug in the executability report must not take the caller down either.
    let executability = std::panic::catch_unwind(|| executability(plan, tolerance))
        .ok()
        .flatten();
    let mut report = CheckReport {
        passed: false,
        max_violation: 0.0,
        tolerance,
        families,
        executability,
    };
    report.max_violation = report
        .verdict()
        .map(|f| f.max_violation)
        .fold(0.0, f64::max);
    report.passed = report.failures().is_empty();
    report
}

/// The net contact wrench on one box at one knot (see [`box_wrenches`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BoxWrench {
    /// Sum of the box's contact forces, N.
    pub force: [f64; 3],
    /// Their moment about the box centre, N·m: o × f + τ for an arm (o the
    /// face-centre offset, τ its latch moment), (p_foot − p_B) × f for a
    /// leg (the foot as in the `forces` family), nothing for a mount.
    pub moment: [f64; 3],
}

/// The net contact wrench on every box at every knot, `[t][b]`, as the
/// `moments` and `dynamics` families read it (zero where a box has no
/// force entry; entries with out-of-range indices are skipped).
pub fn box_wrenches(plan: &Plan) -> Vec<Vec<BoxWrench>> {
    let ctx = Ctx::new(plan);
    (0..plan.steps.len())
        .map(|t| {
            (0..plan.scenario.boxes.len())
                .map(|b| {
                    physics::box_wrench(&ctx, t, b)
                        .map(|(force, moment)| BoxWrench { force, moment })
                        .unwrap_or_default()
                })
                .collect()
        })
        .collect()
}

/// The duration of every step t → t + 1, s, as the checker integrates it:
/// the scenario's `dt`, else the plan's own (NaN when neither has one).
pub fn step_durations(plan: &Plan) -> Vec<f64> {
    let ctx = Ctx::new(plan);
    (0..plan.steps.len().saturating_sub(1))
        .map(|t| ctx.dt(t))
        .collect()
}

/// The centre of box `b` at fraction `u` ∈ [0, 1] of step t → t+1, on the
/// path the `path` family checks: under the step's constant acceleration,
/// the quadratic Bézier curve with control points p[t], p[t] + v[t]·Δt/2
/// and p[t+1] (`None` past the last step or without such a box).
pub fn box_path_point(plan: &Plan, t: usize, b: usize, u: f64) -> Option<[f64; 3]> {
    let ctx = Ctx::new(plan);
    if t + 1 >= plan.steps.len() {
        return None;
    }
    let now = ctx.box_state(t, b)?;
    (b < ctx.box_count()).then(|| physics::path_point(&ctx, t, b, now, u))
}

/// `Ok` when a plan is well-formed enough to be rendered or exported (its
/// `structure` family holds: counts, indices, finite numbers); otherwise a
/// [`crate::Error::Plan`] naming `origin` and the problem.
pub fn require_well_formed(plan: &Plan, origin: &str) -> crate::Result<()> {
    let mut acc = Acc::new("structure", true);
    let ctx = Ctx::new(plan);
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        structure::structure(&ctx, &mut acc)
    }));
    // The tolerance of `limms check` and `render` (time errors within it pass).
    let f = acc.finish(1e-6);
    match outcome {
        Ok(()) if f.passed => Ok(()),
        Ok(()) => Err(crate::Error::Plan(format!(
            "{origin}: not a well-formed plan: {}",
            f.worst
        ))),
        Err(_) => Err(crate::Error::Plan(format!(
            "{origin}: not a well-formed plan (internal error of the structure check)"
        ))),
    }
}

/// Accumulates the largest violation of one family and where it occurs.
pub(crate) struct Acc {
    name: &'static str,
    counted: bool,
    max: f64,
    worst: String,
    count: usize,
}

impl Acc {
    fn new(name: &'static str, counted: bool) -> Acc {
        Acc {
            name,
            counted,
            max: 0.0,
            worst: String::new(),
            count: 0,
        }
    }

    /// Records a violation `v` (≤ 0 when the constraint holds; NaN counts as ∞).
    /// `at` describes the location; it is only evaluated for a new worst.
    pub(crate) fn add(&mut self, v: f64, at: impl FnOnce() -> String) {
        let v = if v.is_nan() { f64::INFINITY } else { v };
        if v > 0.0 {
            self.count += 1;
        }
        if v > self.max {
            self.max = v;
            self.worst = at();
        }
    }

    /// A broken discrete rule (violation 1).
    pub(crate) fn rule(&mut self, broken: bool, at: impl FnOnce() -> String) {
        if broken {
            self.add(1.0, at);
        }
    }

    fn finish(self, tolerance: f64) -> FamilyCheck {
        let mut worst = if self.max > 0.0 {
            self.worst
        } else {
            "none".to_string()
        };
        if self.counted && self.count > 1 {
            worst.push_str(&format!(" (and {} more)", self.count - 1));
        }
        FamilyCheck {
            family: self.name.to_string(),
            max_violation: self.max,
            worst,
            passed: self.max <= tolerance,
        }
    }
}

/// The plan plus the geometry derived from its embedded scenario, with
/// accessors that return `None` instead of indexing out of range.
pub(crate) struct Ctx<'a> {
    pub plan: &'a Plan,
    pub s: &'a Scenario,
    /// Environment regions (None where the shape is unusable).
    pub regions: Vec<Option<Polytope>>,
    /// Floor height of each ground region.
    pub floors: Vec<Option<f64>>,
    /// Goal polytope of each box.
    pub goals: Vec<Option<Polytope>>,
    /// Start region of the units.
    pub start: Option<Polytope>,
}

impl<'a> Ctx<'a> {
    fn new(plan: &'a Plan) -> Ctx<'a> {
        let s = &plan.scenario;
        let regions: Vec<Option<Polytope>> = s
            .regions
            .iter()
            .map(|r| Polytope::from_shape(&r.shape).ok())
            .collect();
        let floors = s
            .regions
            .iter()
            .zip(&regions)
            .map(|(r, p)| match (r.kind, p) {
                (RegionKind::Ground, Some(p)) => p.floor(),
                _ => None,
            })
            .collect();
        let goals = s
            .boxes
            .iter()
            .map(|b| Polytope::from_shape(&b.goal.shape).ok())
            .collect();
        let start = Polytope::from_shape(&s.units.start_region).ok();
        Ctx {
            plan,
            s,
            regions,
            floors,
            goals,
            start,
        }
    }

    pub fn steps(&self) -> &'a [Step] {
        &self.plan.steps
    }

    pub fn unit(&self, t: usize, l: usize) -> Option<&'a UnitState> {
        self.plan.steps.get(t)?.units.get(l)
    }

    /// The 8 frames of unit `l` at knot `t` (None if the count is wrong).
    pub fn frames(&self, t: usize, l: usize) -> Option<&'a [Frame]> {
        let u = self.unit(t, l)?;
        (u.frames.len() == FRAMES).then_some(&u.frames[..])
    }

    pub fn box_state(&self, t: usize, b: usize) -> Option<&'a BoxState> {
        self.plan.steps.get(t)?.boxes.get(b)
    }

    /// Expected Δt of step t from the scenario (None past the last step).
    pub fn scenario_dt(&self, t: usize) -> Option<f64> {
        if t + 1 >= self.s.horizon {
            return None;
        }
        match &self.s.dt {
            crate::scenario::StepDurations::Uniform(d) => Some(*d),
            crate::scenario::StepDurations::PerStep(v) => v.get(t).copied(),
        }
    }

    /// Δt used between knots t and t+1: the scenario's, else the plan's own.
    pub fn dt(&self, t: usize) -> f64 {
        self.scenario_dt(t)
            .or_else(|| self.plan.steps.get(t).and_then(|s| s.dt))
            .unwrap_or(f64::NAN)
    }

    /// Link length j (None when the robot has the wrong link count).
    pub fn link(&self, j: usize) -> Option<f64> {
        let l = &self.s.robot.link_lengths;
        (l.len() == LINKS).then(|| l[j])
    }

    pub fn box_count(&self) -> usize {
        self.s.boxes.len()
    }

    pub fn unit_count(&self) -> usize {
        self.s.units.count
    }

    /// Whether a face index is one of the four side faces.
    pub fn face_ok(face: usize) -> bool {
        face < BOX_FACES
    }

    pub fn mode(&self, t: usize, l: usize) -> Option<UnitMode> {
        self.unit(t, l).map(|u| u.mode)
    }
}

/// snake_case name of a unit mode (as in plan.json).
pub(crate) fn mode_name(m: UnitMode) -> &'static str {
    m.name()
}

/// snake_case name of a box mode (as in plan.json).
pub(crate) fn box_mode_name(m: BoxMode) -> &'static str {
    m.name()
}
