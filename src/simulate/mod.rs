//! The physics judge of a plan (`limms simulate PLAN`; README "Physics
//! replay"): the plan's boxes replayed in MuJoCo under the plan's own
//! contact forces, and compared with the plan.
//!
//! **What runs.** [`simulate`] writes, into a fresh temporary directory,
//! the plan's MJCF scene ([`crate::export::mjcf::scene`]), the plan, the
//! loads (the step durations and every box's net contact wrench per knot,
//! from [`crate::check::box_wrenches`]: the force sum and its moment about
//! the box centre) and the embedded script `assets/mujoco/simulate.py`,
//! and runs it with [`SimulateSettings::python`], which must import the
//! pinned `mujoco` ([`requirement`]). The script switches every latch weld
//! off (units are kinematic and do not collide), starts every box in its
//! knot-0 state, applies knot t's wrench constant over step t, and then
//! runs on for [`SimulateSettings::settle`] seconds: without forces for a
//! box whose goal mode is `stable`, holding the last knot's wrench for
//! goal mode `any`. It reports each box's simulated state at every knot
//! time and at the end.
//!
//! **The verdict** ([`THRESHOLDS`]). A box passes when its simulated centre
//! is within 2 cm of the plan's at every knot and, for goal mode `stable`,
//! it ends at rest (slower than 0.05 m/s) with every corner inside its goal
//! region to 1 cm; for goal mode `any`, it ends within 2 cm of the last
//! knot's planned centre. The plan passes when every box does.
//!
//! [`execute`] is the stricter judge: the units themselves, actuated,
//! execute the plan and move the boxes.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::Deserialize;

use crate::check::v3::{add, dist, norm};
use crate::model::{corner_offsets, Polytope};
use crate::output::plan::Plan;
use crate::output::simulation::{BoxVerdict, Engine, SimSample, SimulationReport, THRESHOLDS};
use crate::scenario::GoalMode;
use crate::{Error, Result};

pub mod execute;

/// The replay script, embedded.
pub const SCRIPT: &str = include_str!("../../assets/mujoco/simulate.py");
/// The pinned Python requirements of the script (and of the tests).
pub const REQUIREMENTS: &str = include_str!("../../assets/mujoco/requirements.txt");
/// The pinned `mujoco` requirement, e.g. `mujoco==3.3.7` (the one line
/// of [`REQUIREMENTS`]).
pub fn requirement() -> &'static str {
    REQUIREMENTS.trim()
}
/// Environment variable naming the default interpreter.
pub const PYTHON_ENV: &str = "LIMMS_PYTHON";
/// Default settle time after the last knot, s.
pub const DEFAULT_SETTLE: f64 = 1.0;
/// Longest settle time accepted, s.
pub const MAX_SETTLE: f64 = 60.0;
/// The valid settle times, for messages.
pub const SETTLE_RANGE: &str = "a number of seconds > 0 and ≤ 60";

/// How to run the judge.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateSettings {
    /// The Python interpreter with `mujoco` (default: `$LIMMS_PYTHON`,
    /// else `python3` on PATH).
    pub python: PathBuf,
    /// Seconds simulated after the last knot (default [`DEFAULT_SETTLE`];
    /// valid: > 0 and ≤ [`MAX_SETTLE`]).
    pub settle: f64,
}

impl Default for SimulateSettings {
    fn default() -> Self {
        SimulateSettings {
            python: default_python(),
            settle: DEFAULT_SETTLE,
        }
    }
}

/// `$LIMMS_PYTHON`, else `python3`.
pub fn default_python() -> PathBuf {
    std::env::var_os(PYTHON_ENV)
        .filter(|p| !p.is_empty())
        .map_or_else(|| PathBuf::from("python3"), PathBuf::from)
}

/// Whether `settle` is a valid settle time ([`SETTLE_RANGE`]).
pub fn valid_settle(settle: f64) -> bool {
    settle.is_finite() && settle > 0.0 && settle <= MAX_SETTLE
}

impl SimulateSettings {
    /// `Ok` when the settings are usable; else an input error naming the field.
    pub fn validate(&self) -> Result<()> {
        if !valid_settle(self.settle) {
            return Err(Error::invalid(
                "simulate settings",
                "settle",
                self.settle,
                SETTLE_RANGE,
            ));
        }
        Ok(())
    }
}

/// The script's report (measurements only).
#[derive(Deserialize)]
struct Measured {
    engine: Engine,
    boxes: Vec<MeasuredBox>,
}

#[derive(Deserialize)]
struct MeasuredBox {
    name: String,
    samples: Vec<SimSample>,
    end: SimSample,
}

/// A temporary directory removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Result<TempDir> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let dir = std::env::temp_dir().join(format!(
            "limms-simulate-{}-{}-{nanos}",
            std::process::id(),
            COUNT.fetch_add(1, Ordering::SeqCst)
        ));
        std::fs::create_dir_all(&dir).map_err(|source| Error::Io {
            path: dir.clone(),
            source,
        })?;
        Ok(TempDir(dir))
    }

    fn write(&self, name: &str, text: &str) -> Result<PathBuf> {
        let path = self.0.join(name);
        std::fs::write(&path, text).map_err(|source| Error::Io {
            path: path.clone(),
            source,
        })?;
        Ok(path)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The last non-empty line of a text (Python's error line).
fn last_line(text: &str) -> String {
    text.lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("no output")
        .trim()
        .to_string()
}

fn unavailable(python: &Path, detail: String) -> Error {
    Error::PhysicsUnavailable {
        python: python.to_path_buf(),
        detail,
        requirement: requirement().to_string(),
    }
}

/// Checks that `python` runs and imports `mujoco`.
fn probe(python: &Path) -> Result<()> {
    let out = Command::new(python)
        .args(["-c", "import mujoco"])
        .output()
        .map_err(|e| unavailable(python, format!("cannot start it: {e}")))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(unavailable(
            python,
            format!(
                "`import mujoco` failed: {}",
                last_line(&String::from_utf8_lossy(&out.stderr))
            ),
        ))
    }
}

/// The loads the script applies (see the script's doc).
fn loads(plan: &Plan, settle: f64) -> serde_json::Value {
    let wrenches: Vec<Vec<serde_json::Value>> = crate::check::box_wrenches(plan)
        .iter()
        .map(|at| {
            at.iter()
                .map(|w| serde_json::json!({"force": w.force, "moment": w.moment}))
                .collect()
        })
        .collect();
    let boxes: Vec<serde_json::Value> = plan
        .scenario
        .boxes
        .iter()
        .map(|b| {
            let hold = b.goal.mode == GoalMode::Any;
            serde_json::json!({"name": b.name, "hold_last": hold})
        })
        .collect();
    serde_json::json!({
        "durations": crate::check::step_durations(plan),
        "settle": settle,
        "boxes": boxes,
        "wrenches": wrenches,
    })
}

/// Replays the plan's boxes in MuJoCo and judges them (see the module docs).
///
/// Errors: [`Error::Invalid`] on bad settings, [`Error::Plan`] when the
/// plan has no knots or its scene cannot be built,
/// [`Error::PhysicsUnavailable`] when the interpreter is missing or lacks
/// `mujoco`, [`Error::Physics`] (with the script's stderr) when the replay
/// fails or reports something unreadable.
pub fn simulate(plan: &Plan, settings: &SimulateSettings) -> Result<SimulationReport> {
    settings.validate()?;
    if plan.steps.is_empty() {
        return Err(Error::Plan("the plan has no knots to simulate".into()));
    }
    let scene = crate::export::mjcf::scene(plan)?;
    probe(&settings.python)?;
    let dir = TempDir::new()?;
    let scene_path = dir.write("scene.xml", &scene.xml)?;
    let plan_path = dir.write("plan.json", &to_json(plan)?)?;
    let loads_path = dir.write("loads.json", &to_json(&loads(plan, settings.settle))?)?;
    let script = dir.write("simulate.py", SCRIPT)?;
    let (measured, stderr): (Measured, String) = run_script(
        settings,
        &dir,
        &script,
        &[&scene_path, &plan_path, &loads_path],
    )?;
    judge(plan, measured, settings.settle).map_err(|status| Error::Physics { status, stderr })
}

/// Runs `script` in `dir` with its inputs and `--report DIR/report.json`,
/// and reads the report: (the report, the script's stderr). Errors with
/// [`Error::PhysicsUnavailable`] when the interpreter cannot start,
/// [`Error::Physics`] (with the stderr) when the script fails or its report
/// is missing or unreadable.
fn run_script<T: serde::de::DeserializeOwned>(
    settings: &SimulateSettings,
    dir: &TempDir,
    script: &Path,
    inputs: &[&Path],
) -> Result<(T, String)> {
    let report_path = dir.0.join("report.json");
    // In the temporary directory: MuJoCo writes MUJOCO_LOG.TXT into the
    // working directory when a simulation turns unstable.
    let out = Command::new(&settings.python)
        .current_dir(&dir.0)
        .arg(script)
        .args(inputs)
        .arg("--report")
        .arg(&report_path)
        .output()
        .map_err(|e| unavailable(&settings.python, format!("cannot start it: {e}")))?;
    let stderr = String::from_utf8_lossy(&out.stderr).trim().to_string();
    if !out.status.success() {
        return Err(Error::Physics {
            status: out.status.to_string(),
            stderr,
        });
    }
    let text = std::fs::read_to_string(&report_path).map_err(|e| Error::Physics {
        status: format!("no report ({e})"),
        stderr: stderr.clone(),
    })?;
    let report = serde_json::from_str(&text).map_err(|e| Error::Physics {
        status: format!("unreadable report ({e})"),
        stderr: stderr.clone(),
    })?;
    Ok((report, stderr))
}

/// A value as JSON text for the script.
fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string(v).map_err(|e| Error::Plan(e.to_string()))
}

/// `x ≤ limit` (false for NaN).
fn within(x: f64, limit: f64) -> bool {
    x <= limit
}

/// `x < limit` (false for NaN).
fn below(x: f64, limit: f64) -> bool {
    x < limit
}

/// The verdict on the measurements; `Err` names what does not match the plan.
fn judge(
    plan: &Plan,
    measured: Measured,
    settle: f64,
) -> std::result::Result<SimulationReport, String> {
    let s = &plan.scenario;
    if measured.boxes.len() != s.boxes.len() {
        return Err(format!(
            "the report has {} boxes, the plan {}",
            measured.boxes.len(),
            s.boxes.len()
        ));
    }
    let mut boxes = Vec::with_capacity(s.boxes.len());
    for (i, m) in measured.boxes.into_iter().enumerate() {
        boxes.push(box_verdict(plan, i, m)?);
    }
    Ok(SimulationReport {
        engine: measured.engine,
        settle,
        thresholds: THRESHOLDS,
        passed: boxes.iter().all(|b| b.passed),
        boxes,
    })
}

/// The verdict on box `i` from its measured states at the knots and at the
/// end (see the module docs); `Err` when the samples do not match the knots.
fn box_verdict(plan: &Plan, i: usize, m: MeasuredBox) -> std::result::Result<BoxVerdict, String> {
    let spec = &plan.scenario.boxes[i];
    let th = THRESHOLDS;
    if m.samples.len() != plan.steps.len() {
        return Err(format!(
            "box {}: {} samples for {} knots",
            m.name,
            m.samples.len(),
            plan.steps.len()
        ));
    }
    let planned = |t: usize| plan.steps[t].boxes[i].position;
    let (mut worst, mut worst_knot) = (0.0_f64, 0);
    for (t, smp) in m.samples.iter().enumerate() {
        let e = dist(smp.position, planned(t));
        if e > worst || e.is_nan() {
            (worst, worst_knot) = (e, t);
        }
    }
    let last = plan.steps.len() - 1;
    let end_deviation = dist(m.end.position, planned(last));
    let final_speed = norm(m.end.velocity);
    let max_tilt = m
        .samples
        .iter()
        .chain([&m.end])
        .map(|x| x.tilt)
        .fold(0.0, f64::max);
    let goal_excess = Polytope::from_shape(&spec.goal.shape).map_or(f64::INFINITY, |p| {
        corner_offsets(spec.size)
            .iter()
            .map(|c| p.violation(add(m.end.position, *c)))
            .fold(f64::NEG_INFINITY, f64::max)
    });
    let inside_goal = goal_excess <= th.goal_slack;
    let mut failures = Vec::new();
    if !within(worst, th.deviation) {
        failures.push(format!(
            "{worst:.4} m from the plan at knot {worst_knot} (> {} m)",
            th.deviation
        ));
    }
    match spec.goal.mode {
        GoalMode::Stable => {
            if !below(final_speed, th.rest_speed) {
                failures.push(format!(
                    "not at rest at the end: {final_speed:.3} m/s (≥ {} m/s)",
                    th.rest_speed
                ));
            }
            if !inside_goal {
                failures.push(format!(
                    "ends {goal_excess:.4} m outside its goal (> {} m)",
                    th.goal_slack
                ));
            }
        }
        GoalMode::Any => {
            if !within(end_deviation, th.deviation) {
                failures.push(format!(
                    "ends {end_deviation:.4} m from the last knot's centre (> {} m)",
                    th.deviation
                ));
            }
        }
    }
    Ok(BoxVerdict {
        name: m.name,
        goal_mode: spec.goal.mode,
        worst_deviation: worst,
        worst_knot,
        end_deviation,
        final_position: m.end.position,
        final_speed,
        max_tilt,
        goal_excess,
        inside_goal,
        passed: failures.is_empty(),
        failures,
        samples: m.samples,
        end: m.end,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requirement_is_the_pinned_mujoco() {
        assert!(requirement().starts_with("mujoco=="), "{}", requirement());
        assert!(!requirement().contains('\n'));
    }

    #[test]
    fn settle_range() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 60.5] {
            assert!(!valid_settle(bad), "{bad}");
        }
        for ok in [1e-3, 1.0, 60.0] {
            assert!(valid_settle(ok), "{ok}");
        }
    }
}
