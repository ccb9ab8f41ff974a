//! "What if" comparisons: plan one scenario under several sets of rule flags
//! (`limms compare SCENARIO --variant "" --variant "--forbid box-mode=quadruped_body"`)
//! and report, per variant, whether it is feasible (or why not), the ADMM
//! iterations, the time, the final goal distance and the modes used.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};

use serde::Serialize;

use crate::error::{Error, Result};
use crate::formulation::{BoxMode, UnitMode};
use crate::model::World;
use crate::output::plan::{EarlyStop, Plan};
use crate::planner::{plan, PlanSettings};
use crate::progress::Progress;
use crate::scenario::Scenario;

/// One variant: the rule flags added to the scenario.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Variant {
    /// The variant as given (`""` for the scenario as written).
    pub text: String,
    /// Texts of its `--require` flags.
    pub require: Vec<String>,
    /// Texts of its `--forbid` flags.
    pub forbid: Vec<String>,
}

/// Splits `text` into words at whitespace; single and double quotes group
/// words (`--require 'count(leg)>=3 when box=quadruped_body'`).
pub fn split_words(text: &str) -> std::result::Result<Vec<String>, String> {
    let mut words = Vec::new();
    let mut word: Option<String> = None;
    let mut quote: Option<char> = None;
    for c in text.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.get_or_insert_with(String::new).push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                word.get_or_insert_with(String::new);
            }
            (None, c) if c.is_whitespace() => words.extend(word.take()),
            (None, c) => word.get_or_insert_with(String::new).push(c),
        }
    }
    if let Some(q) = quote {
        return Err(format!("an unclosed {q} quote"));
    }
    words.extend(word);
    Ok(words)
}

impl Variant {
    /// Parses a variant: zero or more `--require RULE` / `--forbid RULE`
    /// flags (also `--require=RULE`), quoted like a shell. `position` (from
    /// 1) names it in errors.
    pub fn parse(text: &str, position: usize) -> Result<Variant> {
        let field = format!("--variant #{position}");
        let bad = |what: String| {
            Error::invalid(
                "command line",
                field.clone(),
                format!("`{text}`"),
                format!("zero or more `--require RULE` / `--forbid RULE` flags: {what}"),
            )
        };
        let words = split_words(text).map_err(&bad)?;
        let mut v = Variant {
            text: text.to_string(),
            require: Vec::new(),
            forbid: Vec::new(),
        };
        let mut it = words.into_iter();
        while let Some(w) = it.next() {
            let (flag, inline) = match w.split_once('=') {
                Some((f, r)) if f.starts_with("--") => (f.to_string(), Some(r.to_string())),
                _ => (w.clone(), None),
            };
            let list = match flag.as_str() {
                "--require" => &mut v.require,
                "--forbid" => &mut v.forbid,
                _ => return Err(bad(format!("`{w}` is neither"))),
            };
            match inline.or_else(|| it.next()) {
                Some(rule) => list.push(rule),
                None => return Err(bad(format!("`{flag}` needs a RULE after it"))),
            }
        }
        Ok(v)
    }

    /// The scenario with this variant's rules added (and validated).
    pub fn apply(&self, s: &Scenario) -> Result<Scenario> {
        let mut out = s.clone();
        out.add_flag_rules(&self.require, &self.forbid)?;
        Ok(out)
    }
}

/// How a variant's run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VariantStatus {
    /// A plan that passes the checker.
    Feasible,
    /// A plan was made but fails the checker.
    CheckFailed,
    /// No plan exists (pre-check or MIP).
    Infeasible,
    /// A solver failed.
    SolverFailure,
    /// Interrupted (Ctrl-C); the numbers are those of the best plan so far.
    Interrupted,
    /// Its time budget ran out; the numbers are those of the best plan so far.
    TimeBudget,
}

impl VariantStatus {
    /// Words for the table: `feasible`, `check failed`, …
    pub fn label(self) -> &'static str {
        match self {
            VariantStatus::Feasible => "feasible",
            VariantStatus::CheckFailed => "check failed",
            VariantStatus::Infeasible => "infeasible",
            VariantStatus::SolverFailure => "solver failure",
            VariantStatus::Interrupted => "interrupted",
            VariantStatus::TimeBudget => "time budget",
        }
    }

    /// The status of a run that `cause` stopped early.
    pub fn stopped_by(cause: EarlyStop) -> VariantStatus {
        match cause {
            EarlyStop::Interrupted => VariantStatus::Interrupted,
            EarlyStop::TimeBudget => VariantStatus::TimeBudget,
        }
    }
}

/// The result of one variant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantResult {
    /// The variant as given.
    pub variant: String,
    /// How the run ended.
    pub status: VariantStatus,
    /// Why it is not feasible (one line), if it is not.
    pub reason: Option<String>,
    /// ADMM iterations run (`None` when no plan was made).
    pub iterations: Option<usize>,
    /// Wall-clock seconds of the run.
    pub seconds: f64,
    /// Final distance of the box centre to its goal centre, m (the largest
    /// over boxes; `None` when no plan was made).
    pub goal_distance: Option<f64>,
    /// Per box (by name), the modes it takes at some knot, in the paper's order.
    pub box_modes: BTreeMap<String, Vec<BoxMode>>,
    /// Per unit mode other than free, how many units take it at some knot.
    pub unit_modes: BTreeMap<String, usize>,
}

/// The results of every variant, in order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Scenario name.
    pub scenario: String,
    /// One per variant.
    pub variants: Vec<VariantResult>,
}

/// How a planning run ended: its status, the one-line reason when it is not
/// feasible, and the plan when one was made.
pub fn outcome(result: Result<Plan>) -> (VariantStatus, Option<String>, Option<Plan>) {
    match result {
        Ok(p) => {
            if !p.complete {
                // A plan written before `stopped_early` existed was interrupted.
                let status = p
                    .stopped_early
                    .map_or(VariantStatus::Interrupted, VariantStatus::stopped_by);
                let why = format!(
                    "stopped after {} ADMM iteration(s) in {:.1} s; best plan so far: max violation {:.3e}",
                    p.admm.iterations.len(),
                    p.stats.total_seconds,
                    p.check.max_violation
                );
                (status, Some(why), Some(p))
            } else if !p.check.passed {
                let worst = p.check.families.iter().find(|f| !f.passed);
                let why = format!(
                    "max violation {:.3e}{}",
                    p.check.max_violation,
                    worst.map_or_else(String::new, |f| format!(" ({}: {})", f.family, f.worst))
                );
                (VariantStatus::CheckFailed, Some(why), Some(p))
            } else {
                (VariantStatus::Feasible, None, Some(p))
            }
        }
        Err(Error::Infeasible(why)) => (VariantStatus::Infeasible, Some(why.to_string()), None),
        Err(e @ Error::Stopped { cause, .. }) => {
            (VariantStatus::stopped_by(cause), Some(e.to_string()), None)
        }
        Err(e) => (VariantStatus::SolverFailure, Some(e.to_string()), None),
    }
}

/// The modes a plan uses and its final goal distance.
fn summarize(s: &Scenario, p: &Plan, r: &mut VariantResult) {
    let world = World::new(s);
    r.iterations = Some(p.admm.iterations.len());
    r.goal_distance = p.steps.last().map(|last| {
        last.boxes
            .iter()
            .zip(&world.goals)
            .map(|(b, g)| {
                let c = g.centroid();
                (0..3)
                    .map(|k| (b.position[k] - c[k]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max)
    });
    for (i, spec) in s.boxes.iter().enumerate() {
        let used: Vec<BoxMode> = BoxMode::ALL
            .into_iter()
            .filter(|&m| {
                p.steps
                    .iter()
                    .any(|st| st.boxes.get(i).is_some_and(|b| b.mode == m))
            })
            .collect();
        r.box_modes.insert(spec.name.clone(), used);
    }
    for m in UnitMode::ALL.into_iter().filter(|&m| m != UnitMode::Free) {
        let n = (0..s.units.count)
            .filter(|&l| {
                p.steps
                    .iter()
                    .any(|st| st.units.get(l).is_some_and(|u| u.mode == m))
            })
            .count();
        if n > 0 {
            r.unit_modes.insert(m.name().to_string(), n);
        }
    }
}

/// Plans `s` under every variant, one after another. Every variant is
/// parsed and validated first, so a bad one fails before any planning.
/// `progress` sees the variant's position (0-based) and its planner events;
/// `stop` ends the current run early and skips the rest.
pub fn compare(
    s: &Scenario,
    variants: &[Variant],
    settings: &PlanSettings,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(usize, Progress<'_>),
) -> Result<Comparison> {
    let scenarios = variants
        .iter()
        .map(|v| v.apply(s))
        .collect::<Result<Vec<_>>>()?;
    let mut out = Comparison {
        scenario: s.name.clone(),
        variants: Vec::new(),
    };
    for (i, (v, sv)) in variants.iter().zip(&scenarios).enumerate() {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let clock = std::time::Instant::now();
        let result = plan(sv, settings, stop, &mut |e| progress(i, e));
        let mut r = VariantResult {
            variant: v.text.clone(),
            status: VariantStatus::Feasible,
            reason: None,
            iterations: None,
            seconds: 0.0,
            goal_distance: None,
            box_modes: BTreeMap::new(),
            unit_modes: BTreeMap::new(),
        };
        let (status, reason, made) = outcome(result);
        r.status = status;
        r.reason = reason;
        if let Some(p) = made {
            summarize(sv, &p, &mut r);
        }
        r.seconds = clock.elapsed().as_secs_f64();
        out.variants.push(r);
    }
    Ok(out)
}

impl VariantResult {
    /// "box: stable,manipulated; units: arm×2" (empty when no plan was made).
    pub fn modes_text(&self) -> String {
        if self.iterations.is_none() {
            return "—".into();
        }
        let boxes: Vec<String> = self
            .box_modes
            .iter()
            .map(|(name, ms)| {
                let list: Vec<&str> = ms.iter().map(|&m| m.name()).collect();
                format!("{name}: {}", list.join(","))
            })
            .collect();
        let units: Vec<String> = self
            .unit_modes
            .iter()
            .map(|(m, n)| format!("{m}×{n}"))
            .collect();
        let units = if units.is_empty() {
            "all free".to_string()
        } else {
            units.join(", ")
        };
        format!("{}; units: {units}", boxes.join("; "))
    }
}

impl std::fmt::Display for Comparison {
    /// A side-by-side table, one row per variant, then the reasons of the
    /// variants that are not feasible.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let header = [
            "variant",
            "result",
            "iterations",
            "seconds",
            "goal distance",
            "modes used",
        ];
        let rows: Vec<Vec<String>> = self
            .variants
            .iter()
            .map(|r| {
                vec![
                    if r.variant.trim().is_empty() {
                        "(as written)".to_string()
                    } else {
                        r.variant.clone()
                    },
                    r.status.label().to_string(),
                    r.iterations.map_or_else(|| "—".into(), |n| n.to_string()),
                    format!("{:.1}", r.seconds),
                    r.goal_distance
                        .map_or_else(|| "—".into(), |d| format!("{d:.3} m")),
                    r.modes_text(),
                ]
            })
            .collect();
        writeln!(f, "scenario `{}`", self.scenario)?;
        write!(f, "{}", crate::output::table::render(&header, &rows))?;
        for (i, r) in self.variants.iter().enumerate() {
            if let Some(why) = &r.reason {
                writeln!(f, "variant {}: {why}", i + 1)?;
            }
        }
        Ok(())
    }
}
