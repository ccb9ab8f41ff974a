//! `limms bench`: plans scenarios and prints the figures of the paper's
//! Table III (sizes, ADMM iterations, MIP / NLP / polish / total seconds,
//! residuals, violation, check) with the median over repeats, for the
//! limms configuration and, with `--compare paper`, a paper-like one, so
//! speed claims are ratios measured in one process. [`scaling`] runs it
//! over a scenario family of growing horizon or team size.

pub mod scaling;

use std::sync::atomic::{AtomicBool, Ordering};

use serde::Serialize;

use crate::admm::{ModeSearch, NlpSplit};
use crate::compare::{outcome, VariantStatus};
use crate::output::plan::TimeLimitsHit;
use crate::planner::{plan, PlanSettings};
use crate::progress::Progress;
use crate::scenario::Scenario;

/// A solver configuration the bench runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BenchConfig {
    /// The settings given (by default limms's: team-grown seed, warm
    /// starts, modes held while the residual falls).
    Limms,
    /// The paper's runs: the MIP searches modes in every iteration, from
    /// scratch (no warm start, no smaller-team seed, no relax-and-fix), and
    /// the NLP step is one NLP over the whole horizon
    /// ([`NlpSplit::WholeHorizon`]). It keeps limms's MIP encoding.
    Paper,
}

impl BenchConfig {
    /// Name in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            BenchConfig::Limms => "limms",
            BenchConfig::Paper => "paper",
        }
    }

    /// `base` changed to this configuration.
    pub fn settings(self, base: &PlanSettings) -> PlanSettings {
        let mut s = base.clone();
        if self == BenchConfig::Paper {
            s.admm.mode_search = ModeSearch::EveryIteration;
            s.admm.warm_start = false;
            s.admm.grow_team = false;
            s.admm.relax_and_fix = None;
            s.admm.nlp_split = NlpSplit::WholeHorizon;
        }
        s
    }
}

/// One planning run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchRun {
    /// Scenario name.
    pub scenario: String,
    /// Configuration.
    pub config: BenchConfig,
    /// Repeat index (0-based).
    pub repeat: usize,
    /// Knots T.
    pub knots: usize,
    /// Units.
    pub units: usize,
    /// How the run ended.
    pub status: VariantStatus,
    /// Why it did not give a checked plan, if it did not.
    pub reason: Option<String>,
    /// MIP continuous columns.
    pub continuous: usize,
    /// MIP binary columns.
    pub binary: usize,
    /// MIP rows.
    pub rows: usize,
    /// ADMM iterations.
    pub iterations: usize,
    /// Seconds in MIP solves (and held-mode LPs).
    pub mip_seconds: f64,
    /// Seconds in per-knot NLPs.
    pub nlp_seconds: f64,
    /// Seconds in polish.
    pub polish_seconds: f64,
    /// Wall-clock seconds of the whole run (pre-checks to checked plan).
    pub total_seconds: f64,
    /// Final r_pB mean and max, m.
    pub box_residual: [f64; 2],
    /// Final r_pL mean and max, m.
    pub joint_residual: [f64; 2],
    /// Largest violation after polish (checker).
    pub max_violation: f64,
    /// Solves that ended on their wall-clock limit: a run with any may not
    /// repeat to the digit.
    pub time_limits_hit: TimeLimitsHit,
}

/// The median over the repeats of one scenario and configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchRow {
    /// The first run (sizes, iterations, residuals, status: the same in
    /// every repeat of a deterministic run) with the median seconds.
    pub median: BenchRun,
    /// Runs it summarises.
    pub repeats: usize,
}

/// Everything a bench produced.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchReport {
    /// `nproc` and CPU model of the machine.
    pub machine: String,
    /// Every run.
    pub runs: Vec<BenchRun>,
    /// Medians per scenario and configuration, in run order.
    pub rows: Vec<BenchRow>,
    /// Per scenario run in both configurations: paper total / limms total
    /// (median seconds).
    pub ratios: Vec<TimeRatio>,
}

/// Paper total / limms total seconds of one scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeRatio {
    /// Scenario name.
    pub scenario: String,
    /// Median paper total / median limms total.
    pub paper_over_limms: f64,
    /// How the paper runs ended (the first repeat's status).
    pub paper: VariantStatus,
    /// How the limms runs ended.
    pub limms: VariantStatus,
}

impl TimeRatio {
    /// What the ratio measures: the time to a checked plan of each
    /// configuration only when both made one; a lower bound of it when limms
    /// made one and the paper run was cut by its time budget
    /// ([`PlanSettings::time_budget`]); otherwise the seconds of runs that
    /// did not both end in a plan.
    pub fn kind(&self) -> RatioKind {
        match (self.limms, self.paper) {
            (VariantStatus::Feasible, VariantStatus::Feasible) => RatioKind::Plans,
            (VariantStatus::Feasible, VariantStatus::TimeBudget) => RatioKind::LowerBound,
            _ => RatioKind::NotPlans,
        }
    }
}

/// See [`TimeRatio::kind`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RatioKind {
    /// Both configurations made a checked plan.
    Plans,
    /// limms made one; the paper run was cut by its budget.
    LowerBound,
    /// At least one of the two made no checked plan.
    NotPlans,
}

/// The median of `v` (mean of the middle two for an even count).
pub fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return f64::NAN;
    }
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// This machine in one line: core count and CPU model (Linux), for the
/// header of every report.
pub fn machine() -> String {
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    format!("{cores} cores, {model}")
}

/// One run of `s` in configuration `config`.
fn run_once(
    s: &Scenario,
    config: BenchConfig,
    repeat: usize,
    base: &PlanSettings,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(Progress<'_>),
) -> BenchRun {
    let clock = std::time::Instant::now();
    let result = plan(s, &config.settings(base), stop, progress);
    let (status, reason, made) = outcome(result);
    let mut r = BenchRun {
        scenario: s.name.clone(),
        config,
        repeat,
        knots: s.horizon,
        units: s.units.count,
        status,
        reason,
        continuous: 0,
        binary: 0,
        rows: 0,
        iterations: 0,
        mip_seconds: 0.0,
        nlp_seconds: 0.0,
        polish_seconds: 0.0,
        total_seconds: 0.0,
        box_residual: [f64::NAN; 2],
        joint_residual: [f64::NAN; 2],
        max_violation: f64::NAN,
        time_limits_hit: TimeLimitsHit::default(),
    };
    if let Some(p) = made {
        let st = &p.stats;
        (r.continuous, r.binary, r.rows) = (st.mip_continuous, st.mip_binary, st.mip_rows);
        (r.mip_seconds, r.nlp_seconds, r.polish_seconds) =
            (st.mip_seconds, st.nlp_seconds, st.polish_seconds);
        r.iterations = p.admm.iterations.len();
        if let Some(last) = p.admm.iterations.last() {
            let res = &last.residuals;
            r.box_residual = [res.box_position.mean, res.box_position.max];
            r.joint_residual = [res.joint_position.mean, res.joint_position.max];
        }
        r.max_violation = p.check.max_violation;
        r.time_limits_hit = st.time_limits_hit;
    }
    r.total_seconds = clock.elapsed().as_secs_f64();
    r
}

/// Plans every scenario `repeat` times in every configuration (scenario by
/// scenario, configurations interleaved per repeat so machine noise hits
/// both alike). `stop` ends the bench after the current run; `progress`
/// sees the run's position and its planner events.
pub fn bench(
    scenarios: &[Scenario],
    configs: &[BenchConfig],
    repeat: usize,
    base: &PlanSettings,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(&str, BenchConfig, usize, Progress<'_>),
) -> BenchReport {
    let mut runs = Vec::new();
    let mut rows = Vec::new();
    let mut ratios = Vec::new();
    for s in scenarios {
        let first = runs.len();
        for k in 0..repeat.max(1) {
            for &c in configs {
                if stop.load(Ordering::SeqCst) {
                    break;
                }
                let name = s.name.clone();
                runs.push(run_once(s, c, k, base, stop, &mut |e| {
                    progress(&name, c, k, e)
                }));
            }
        }
        let mut totals = Vec::new();
        for &c in configs {
            let mine: Vec<&BenchRun> = runs[first..].iter().filter(|r| r.config == c).collect();
            let Some(head) = mine.first() else { continue };
            let mid =
                |f: fn(&BenchRun) -> f64| median(&mine.iter().map(|r| f(r)).collect::<Vec<_>>());
            let mut m = (*head).clone();
            m.mip_seconds = mid(|r| r.mip_seconds);
            m.nlp_seconds = mid(|r| r.nlp_seconds);
            m.polish_seconds = mid(|r| r.polish_seconds);
            m.total_seconds = mid(|r| r.total_seconds);
            totals.push((c, m.total_seconds, m.status));
            rows.push(BenchRow {
                median: m,
                repeats: mine.len(),
            });
        }
        let total = |c| totals.iter().find(|t| t.0 == c).map(|t| (t.1, t.2));
        if let (Some((p, paper)), Some((l, limms))) =
            (total(BenchConfig::Paper), total(BenchConfig::Limms))
        {
            ratios.push(TimeRatio {
                scenario: s.name.clone(),
                paper_over_limms: p / l,
                paper,
                limms,
            });
        }
    }
    BenchReport {
        machine: machine(),
        runs,
        rows,
        ratios,
    }
}

/// Seconds in a table cell: 3 decimals, `—` when not a number.
fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.3}")
    } else {
        "—".into()
    }
}

impl std::fmt::Display for BenchReport {
    /// The Table-III-style table (medians), the paper/limms ratios, and the
    /// reasons of runs that gave no checked plan.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let header = [
            "scenario",
            "config",
            "T",
            "units",
            "cont.",
            "bin.",
            "rows",
            "iter",
            "MIP s",
            "NLP s",
            "polish s",
            "total s",
            "r_pB mean/max",
            "r_pL mean/max",
            "max viol",
            "check",
            "runs",
        ];
        let rows: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|row| {
                let r = &row.median;
                vec![
                    r.scenario.clone(),
                    r.config.name().into(),
                    r.knots.to_string(),
                    r.units.to_string(),
                    r.continuous.to_string(),
                    r.binary.to_string(),
                    r.rows.to_string(),
                    r.iterations.to_string(),
                    cell(r.mip_seconds),
                    cell(r.nlp_seconds),
                    cell(r.polish_seconds),
                    cell(r.total_seconds),
                    format!("{}/{}", sci(r.box_residual[0]), sci(r.box_residual[1])),
                    format!("{}/{}", sci(r.joint_residual[0]), sci(r.joint_residual[1])),
                    sci(r.max_violation),
                    r.status.label().into(),
                    row.repeats.to_string(),
                ]
            })
            .collect();
        writeln!(f, "machine: {}", self.machine)?;
        write!(f, "{}", crate::output::table::render(&header, &rows))?;
        for r in &self.ratios {
            let (name, ratio) = (&r.scenario, r.paper_over_limms);
            match r.kind() {
                RatioKind::Plans => writeln!(f, "{name}: paper / limms total time = {ratio:.2}")?,
                RatioKind::LowerBound => writeln!(
                    f,
                    "{name}: paper / limms total time ≥ {ratio:.2} (the paper run was stopped by its time budget)"
                )?,
                RatioKind::NotPlans => writeln!(
                    f,
                    "{name}: paper / limms total time = {ratio:.2}, not a ratio of plans (paper: {}, limms: {})",
                    r.paper.label(),
                    r.limms.label()
                )?,
            }
        }
        for r in &self.runs {
            let run = format!("{} ({}, run {})", r.scenario, r.config.name(), r.repeat + 1);
            if let Some(why) = &r.reason {
                writeln!(f, "{run}: {why}")?;
            }
            if r.time_limits_hit.total() > 0 {
                writeln!(
                    f,
                    "{run}: solves stopped on their wall-clock limit: {}",
                    r.time_limits_hit
                )?;
            }
        }
        Ok(())
    }
}

/// `x` as `1.23e-4`, `—` when not a number.
fn sci(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.2e}")
    } else {
        "—".into()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn median_of_odd_even_and_nan() {
        assert_eq!(super::median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(super::median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert_eq!(super::median(&[f64::NAN, 5.0]), 5.0);
        assert!(super::median(&[]).is_nan());
    }
}
