//! Progress output of the `limms` binary (not part of the library): renders
//! the planner's [`Progress`] events as human lines with a spinner, or as
//! JSON Lines for scripts (`--json-log`).

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use limms::admm::IterationReport;
use limms::progress::{Progress, Stage};

/// How the CLI reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// Errors only (stderr).
    Quiet,
    /// Human-readable lines on stdout; a spinner during long solver calls
    /// when stdout is a terminal.
    Human,
    /// One JSON object per line on stdout; nothing else there.
    Json,
}

/// Reports one planning run.
pub struct Reporter {
    output: Output,
    start: Instant,
    spinner: Option<ProgressBar>,
}

impl Reporter {
    /// A reporter; the clock of `elapsed` starts now.
    pub fn new(output: Output) -> Reporter {
        let spinner = (output == Output::Human && std::io::stdout().is_terminal()).then(|| {
            let pb = ProgressBar::with_draw_target(None, ProgressDrawTarget::stdout());
            if let Ok(style) = ProgressStyle::with_template("  {spinner} [{elapsed}] {msg}") {
                pb.set_style(style);
            }
            pb.enable_steady_tick(Duration::from_millis(120));
            pb
        });
        Reporter {
            output,
            start: Instant::now(),
            spinner,
        }
    }

    /// Seconds since the reporter was made.
    pub fn elapsed(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Prints a human line (nothing in quiet or JSON mode).
    pub fn line(&self, text: &str) {
        if self.output != Output::Human {
            return;
        }
        match &self.spinner {
            Some(pb) => pb.println(text),
            None => println!("{text}"),
        }
    }

    /// Prints one JSON object as a line (JSON mode only). `event` becomes the
    /// object's `"event"` field, and `"elapsed_seconds"` is added.
    pub fn json(&self, event: &str, value: serde_json::Value) {
        if self.output != Output::Json {
            return;
        }
        let mut obj = match value {
            serde_json::Value::Object(m) => m,
            other => {
                let mut m = serde_json::Map::new();
                m.insert("value".into(), other);
                m
            }
        };
        obj.insert("event".into(), event.into());
        obj.insert("elapsed_seconds".into(), self.elapsed().into());
        let mut out = std::io::stdout().lock();
        // A closed pipe must not take the run down; the plan is still written.
        let _ = writeln!(out, "{}", serde_json::Value::Object(obj));
        let _ = out.flush();
    }

    /// Renders one planner event.
    pub fn progress(&mut self, event: Progress<'_>) {
        match event {
            Progress::Stage { iteration, stage } => {
                if let Some(pb) = &self.spinner {
                    let what = match stage {
                        Stage::Mip => "solving the MIP",
                        Stage::Nlp => "solving the per-knot NLPs",
                        Stage::Iterate => "fixed-mode LP and polish",
                    };
                    pb.set_message(format!("iteration {iteration}: {what}"));
                }
            }
            Progress::Iteration(r) => {
                self.line(&iteration_line(r, self.elapsed()));
                self.json(
                    "iteration",
                    serde_json::to_value(r).unwrap_or(serde_json::Value::Null),
                );
            }
        }
    }

    /// Removes the spinner (call before the summary).
    pub fn finish(&mut self) {
        if let Some(pb) = self.spinner.take() {
            pb.finish_and_clear();
        }
    }
}

impl Drop for Reporter {
    fn drop(&mut self) {
        self.finish();
    }
}

/// The human line of one ADMM iteration.
fn iteration_line(r: &IterationReport, elapsed: f64) -> String {
    let res = &r.residuals;
    let mut failures = if r.nlp_failures > 0 {
        format!("  ({} knot NLPs not converged)", r.nlp_failures)
    } else {
        String::new()
    };
    if r.nlp_time_limits > 0 {
        failures.push_str(&format!(
            "  ({} at their wall-clock limit)",
            r.nlp_time_limits
        ));
    }
    format!(
        "  iter {:>2}  r_pB {:.2e}/{:.2e}  r_pL {:.2e}/{:.2e}  r_RL {:.2e}/{:.2e}  {} {:>6.2}s ({})  NLP {:>6.2}s  elapsed {:>7.1}s{}",
        r.iteration,
        res.box_position.mean,
        res.box_position.max,
        res.joint_position.mean,
        res.joint_position.max,
        res.joint_rotation.mean,
        res.joint_rotation.max,
        // "LP": the modes were held (ModeSearch::WhenStalled).
        if r.searched_modes { "MIP" } else { "LP " },
        r.mip_seconds,
        r.mip_status,
        r.nlp_seconds,
        elapsed,
        failures
    )
}
