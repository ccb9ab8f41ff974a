//! `limms bench --scaling horizon|units`: how the planning time grows with
//! the horizon T and with the number of units L on one scenario family.
//!
//! The family is data, not a planner mode: `scenarios/scaling.toml` (a
//! room, two wall anchors, one box that starts at the centre of its goal,
//! a goal that is only a cost) with its horizon set to T, or with L units.
//! Every unit but unit 0 is held in free mode by a `[[require]]` rule, so
//! the extra units stay idle on the floor (the separating planes keep them
//! apart) while the formulation carries all their variables. Nothing has
//! to move, so the sweep measures how the cost of the formulation grows,
//! not the difficulty of a task. Each size is planned by
//! [`bench`](super::bench), so the table, the JSON and the timing are
//! those of `limms bench`.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use serde::Serialize;

use super::{bench, BenchConfig, BenchReport, BenchRow};
use crate::error::{Error, Result};
use crate::output::plots::{seconds_png, Series};
use crate::output::write_atomic;
use crate::planner::PlanSettings;
use crate::progress::Progress;
use crate::scenario::{Scenario, UserRule};

/// The name of the family (its scenario's `name`).
pub const FAMILY: &str = "scaling";

/// The family's base scenario (T = 5, one unit).
const FAMILY_TOML: &str = include_str!("../../scenarios/scaling.toml");

/// The largest unit count of the units sweep: more idle units than this do
/// not fit in the family's start region side by side.
pub const MAX_UNITS: usize = 8;

/// The largest horizon of the horizon sweep (knots).
pub const MAX_HORIZON: usize = 60;

/// What a scaling bench varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sweep {
    /// The horizon T (knots), with one unit.
    Horizon,
    /// The number of units L, at the family's horizon.
    Units,
}

impl Sweep {
    /// Name on the command line, in tables, files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Sweep::Horizon => "horizon",
            Sweep::Units => "units",
        }
    }

    /// The sizes swept by default: T = 10, 15, 20, 30 or L = 1, 2, 4, 8.
    pub fn default_sizes(self) -> &'static [usize] {
        match self {
            Sweep::Horizon => &[10, 15, 20, 30],
            Sweep::Units => &[1, 2, 4, 8],
        }
    }

    /// The valid sizes, inclusive: T from 2 to [`MAX_HORIZON`], L from 1
    /// to [`MAX_UNITS`].
    pub fn range(self) -> (usize, usize) {
        match self {
            Sweep::Horizon => (2, MAX_HORIZON),
            Sweep::Units => (1, MAX_UNITS),
        }
    }

    /// Axis label of the plot.
    pub fn axis(self) -> &'static str {
        match self {
            Sweep::Horizon => "horizon T (knots)",
            Sweep::Units => "units L",
        }
    }

    /// The size of a run of this sweep.
    fn size(self, run: &super::BenchRun) -> usize {
        match self {
            Sweep::Horizon => run.knots,
            Sweep::Units => run.units,
        }
    }
}

/// The family's scenario at one size of `sweep`: `scenarios/scaling.toml`
/// with horizon `size` (one unit), or with `size` units (its own horizon)
/// and units 1… held free, named `scaling-T<size>` / `scaling-L<size>`.
/// Errors name the size and the valid range.
pub fn family_scenario(sweep: Sweep, size: usize) -> Result<Scenario> {
    let (lo, hi) = sweep.range();
    if !(lo..=hi).contains(&size) {
        return Err(Error::invalid(
            "command line",
            "--sizes",
            size,
            format!("{} from {lo} to {hi}", sweep.axis()),
        ));
    }
    let mut s = Scenario::from_toml(FAMILY_TOML, "scenarios/scaling.toml")?;
    let tag = match sweep {
        Sweep::Horizon => {
            s.horizon = size;
            "T"
        }
        Sweep::Units => {
            s.units.count = size;
            "L"
        }
    };
    s.name = format!("{FAMILY}-{tag}{size}");
    for unit in 1..s.units.count {
        s.require.push(UserRule {
            unit: Some(unit),
            mode: Some("free".into()),
            ..UserRule::default()
        });
    }
    s.validate(&s.name)?;
    Ok(s)
}

/// A scaling bench: the sweep, its sizes and the bench of every size.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScalingReport {
    /// What was varied.
    pub sweep: Sweep,
    /// The scenario the sizes are derived from.
    pub family: String,
    /// The sizes, in run order.
    pub sizes: Vec<usize>,
    /// The bench of the generated scenarios (one per size).
    #[serde(flatten)]
    pub bench: BenchReport,
}

/// Plans [`family_scenario`] at every size of `sizes` (in order) `repeat`
/// times with `base`'s settings. `stop` ends it after the current run;
/// `progress` sees the run's scenario name, repeat and planner events.
pub fn scaling(
    sweep: Sweep,
    sizes: &[usize],
    repeat: usize,
    base: &PlanSettings,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(&str, usize, Progress<'_>),
) -> Result<ScalingReport> {
    if sizes.is_empty() {
        return Err(Error::invalid(
            "command line",
            "--sizes",
            "(none)",
            "one or more sizes, comma-separated",
        ));
    }
    let scenarios = sizes
        .iter()
        .map(|&n| family_scenario(sweep, n))
        .collect::<Result<Vec<_>>>()?;
    let bench = bench(
        &scenarios,
        &[BenchConfig::Limms],
        repeat,
        base,
        stop,
        &mut |name, _, k, e| progress(name, k, e),
    );
    Ok(ScalingReport {
        sweep,
        family: FAMILY.into(),
        sizes: sizes.to_vec(),
        bench,
    })
}

impl ScalingReport {
    /// Median seconds versus size: `total`, `MIP`, `NLP` and `polish`, one
    /// point per size that was run.
    pub fn series(&self) -> Vec<Series> {
        type Pick = fn(&BenchRow) -> f64;
        let parts: [(&str, Pick); 4] = [
            ("total", |r| r.median.total_seconds),
            ("MIP", |r| r.median.mip_seconds),
            ("NLP", |r| r.median.nlp_seconds),
            ("polish", |r| r.median.polish_seconds),
        ];
        parts
            .iter()
            .map(|(label, pick)| Series {
                label: (*label).into(),
                points: self
                    .bench
                    .rows
                    .iter()
                    .map(|r| (self.sweep.size(&r.median) as f64, pick(r)))
                    .collect(),
            })
            .collect()
    }

    /// The plot of [`series`](Self::series) as PNG bytes; `path` only names
    /// the file in errors.
    pub fn png(&self, path: &Path) -> Result<Vec<u8>> {
        let title = format!(
            "limms bench --scaling {}: {} ({})",
            self.sweep.name(),
            self.family,
            self.bench.machine
        );
        seconds_png(&title, self.sweep.axis(), &self.series(), path)
    }

    /// Writes the plot to `dir/scaling-<sweep>.png` (a temporary file,
    /// then renamed) and returns its path.
    pub fn write_png(&self, dir: &Path) -> Result<PathBuf> {
        let path = dir.join(format!("scaling-{}.png", self.sweep.name()));
        write_atomic(&path, &self.png(&path)?)?;
        Ok(path)
    }
}

impl std::fmt::Display for ScalingReport {
    /// A line naming the sweep and family, then the bench table (its T or
    /// units column is the size).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let held = match self.sweep {
            Sweep::Horizon => "1 unit".to_string(),
            Sweep::Units => "units 1… held free".to_string(),
        };
        writeln!(
            f,
            "scaling: {} = {} on `{}` ({held})",
            self.sweep.axis(),
            self.sizes
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            self.family
        )?;
        write!(f, "{}", self.bench)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_change_only_the_swept_data() {
        let base = Scenario::from_toml(FAMILY_TOML, FAMILY).unwrap();
        let t = family_scenario(Sweep::Horizon, 12).unwrap();
        assert_eq!((t.horizon, t.units.count), (12, 1));
        assert_eq!(t.require.len(), base.require.len());
        assert_eq!(t.regions, base.regions);
        let l = family_scenario(Sweep::Units, 4).unwrap();
        assert_eq!((l.horizon, l.units.count), (base.horizon, 4));
        assert_eq!(l.require.len(), base.require.len() + 3);
    }

    #[test]
    fn sizes_out_of_range_name_the_range() {
        for (sweep, n) in [(Sweep::Units, 0), (Sweep::Units, 9), (Sweep::Horizon, 1)] {
            let e = family_scenario(sweep, n).unwrap_err().to_string();
            assert!(e.contains("--sizes") && e.contains(&n.to_string()), "{e}");
        }
    }
}
