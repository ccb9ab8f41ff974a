//! The `limms` command line: parses arguments, calls the library, prints.

mod terminal;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use clap::{Parser, Subcommand};

use limms::admm::ModeSearch;
use limms::bench::scaling::{scaling, Sweep};
use limms::bench::{bench, BenchConfig};
use limms::compare::{compare, Variant};
use limms::output::plan::{EarlyStop, Plan};
use limms::planner::{plan, PlanSettings};
use limms::scenario::{builtin, builtin_names, Scenario};
use limms::solve::MipSolverChoice;
use limms::Error;
use terminal::{Output, Reporter};

/// Exit codes (documented in README.md).
mod exit {
    pub const CHECK_FAILED: u8 = 1;
    pub const INVALID_INPUT: u8 = 2;
    pub const INFEASIBLE: u8 = 3;
    pub const SOLVER_FAILURE: u8 = 4;
    pub const INTERRUPTED: u8 = 5;
    pub const IO: u8 = 6;
    pub const PHYSICS: u8 = 7;
}

#[derive(Parser)]
#[command(
    name = "limms",
    version,
    about = "Multi-modal multi-agent planner for LIMMS latching modular robots"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in scenarios.
    Scenarios,
    /// Plan a scenario (built-in name or TOML path) and write DIR/plan.json.
    Plan {
        /// Built-in scenario name or path to a TOML file.
        scenario: String,
        /// Output directory (default: out/<scenario name>).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        settings: SettingsArgs,
        #[command(flatten)]
        rules: RuleArgs,
        /// After planning, refine the quadruped segments into a crawl gait
        /// (DIR/gait.json; see `limms refine-gait`).
        #[arg(long)]
        refine_gait: bool,
        #[command(flatten)]
        gait: GaitArgs,
        /// Print nothing but errors.
        #[arg(long, conflicts_with = "json_log")]
        quiet: bool,
        /// Print one JSON object per line on stdout instead of the human
        /// output: one per ADMM iteration, then a final `done` (docs/outputs.md).
        #[arg(long)]
        json_log: bool,
    },
    /// Plan a scenario under several variants of rule flags and print a
    /// side-by-side table (result, iterations, time, goal distance, modes).
    Compare {
        /// Built-in scenario name or path to a TOML file.
        scenario: String,
        /// One variant: zero or more `--require RULE` / `--forbid RULE`
        /// flags in one argument ("" = the scenario as written). Repeat.
        #[arg(long = "variant", allow_hyphen_values = true, required = true)]
        variants: Vec<String>,
        #[command(flatten)]
        settings: SettingsArgs,
        /// Also write the comparison as JSON to this file.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Plan scenarios and print the paper's Table III figures (median over
    /// repeats); with `--compare paper`, also a paper-like configuration and
    /// the time ratio; with `--scaling`, time versus horizon or team size.
    Bench {
        /// Built-in scenario names or TOML paths (default: every built-in).
        scenarios: Vec<String>,
        /// Runs per scenario and configuration.
        #[arg(long, default_value_t = 1)]
        repeat: usize,
        /// Also run this configuration and print paper / limms time ratios.
        #[arg(long, value_enum, conflicts_with = "config")]
        compare: Option<CompareArg>,
        /// Instead of scenarios, plan the family of scenarios/scaling.toml at
        /// growing horizon T (10, 15, 20, 30; 1 unit) or unit count L (1, 2,
        /// 4, 8 at T = 5; extra units held free) and plot the seconds
        /// (DIR/scaling-<sweep>.png).
        #[arg(long, value_enum, conflicts_with_all = ["scenarios", "compare"])]
        scaling: Option<ScalingArg>,
        /// The sizes to sweep instead of the defaults, comma-separated
        /// (T from 2 to 60, L from 1 to 8).
        #[arg(long, value_delimiter = ',', requires = "scaling")]
        sizes: Vec<usize>,
        /// Directory of the scaling plot (default: out/scaling).
        #[arg(long, requires = "scaling")]
        out: Option<PathBuf>,
        #[command(flatten)]
        settings: SettingsArgs,
        /// Also write every run and the medians as JSON to this file.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Rebuild viewer.html and the plots (convergence.png/.svg, forces.png) from a plan.json.
    Render {
        /// plan.json to render.
        plan: PathBuf,
        /// Output directory (default: the plan's directory).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Export a plan: joint trajectories (--rate: DIR/unit<l>.csv per unit and
    /// DIR/trajectory.json, retimed to the joint speed limit unless
    /// --plan-time), the unit and its boxes as URDF (--urdf), a
    /// MuJoCo scene with one keyframe per knot and the latch schedule (--mjcf).
    #[command(group(clap::ArgGroup::new("format").required(true).multiple(true).args(["rate", "urdf", "mjcf"])))]
    Export {
        /// plan.json to export.
        plan: PathBuf,
        /// Sample rate of the joint trajectories, Hz (> 0, ≤ 10000). The
        /// trajectories are retimed to the joint speed limit: intervals too
        /// fast for it are stretched, except those with a box in flight or
        /// about to be released, which keep their planned duration.
        #[arg(long, allow_negative_numbers = true)]
        rate: Option<f64>,
        /// Keep the plan's own clock instead of retiming the trajectories
        /// (a plan that is too fast stays too fast; the report says so).
        #[arg(long, requires = "rate")]
        plan_time: bool,
        /// Output directory of the trajectories (default: the plan's directory).
        #[arg(long, requires = "rate")]
        out: Option<PathBuf>,
        /// Write limms_unit.urdf and box<i>.urdf into this directory.
        #[arg(long)]
        urdf: Option<PathBuf>,
        /// Write the MuJoCo (MJCF) scene of the plan to this file.
        #[arg(long)]
        mjcf: Option<PathBuf>,
    },
    /// Write the scenario's first ADMM MIP (modes, regions, dynamics) as free MPS.
    ExportMip {
        /// Built-in scenario name or path to a TOML file.
        scenario: String,
        /// Output file.
        file: PathBuf,
    },
    /// Refine the quadruped segments of a plan into a crawl gait: write
    /// DIR/gait.json (and viewer.html with the gait), check it, print the
    /// figures.
    RefineGait {
        /// plan.json to refine.
        plan: PathBuf,
        /// Output directory (default: the plan's directory).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        gait: GaitArgs,
    },
    /// Replay the plan's boxes in MuJoCo under the plan's contact forces and
    /// judge them (README "Physics replay"): write simulation.json, print one
    /// line per box; exit 0 when every box passes, 1 when one fails. With
    /// --execute, the units execute the plan instead: servo-driven joints
    /// within the joint speed and torque limits, latches as welds, the boxes
    /// moved only by the units; writes execution.json.
    Simulate {
        /// plan.json to simulate.
        plan: PathBuf,
        /// Execute the plan with actuated units (execution.json) instead of
        /// replaying the boxes under the plan's forces.
        #[arg(long)]
        execute: bool,
        /// Python interpreter with the pinned `mujoco` (default:
        /// $LIMMS_PYTHON, else python3).
        #[arg(long)]
        python: Option<PathBuf>,
        /// Seconds to simulate after the last knot (> 0, ≤ 60).
        #[arg(long, default_value_t = limms::simulate::DEFAULT_SETTLE, allow_negative_numbers = true)]
        settle: f64,
        /// Report file (default: simulation.json, with --execute
        /// execution.json, beside the plan).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Compute the mid-step sub-knots of a plan written without them (the
    /// latched ends on their box faces at each step's middle; `limms plan`
    /// adds them itself), re-check it and write it; prints the
    /// `contact_path` family before and after. Exit 0 when the plan passes
    /// the checker, 1 when not.
    SubKnots {
        /// plan.json to complete.
        plan: PathBuf,
        /// Output file (default: the plan itself).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Re-verify a plan; exits 0 only if every constraint family holds.
    Check {
        /// plan.json to verify.
        plan: PathBuf,
        /// Also verify that the plan's embedded scenario equals this file (or built-in name).
        #[arg(long)]
        scenario: Option<String>,
        /// Tolerance in SI units.
        #[arg(long, default_value_t = 1e-6)]
        tolerance: f64,
    },
}

/// Solver settings shared by `plan` and `compare`.
#[derive(clap::Args)]
struct SettingsArgs {
    /// Maximum ADMM iterations.
    #[arg(long, default_value_t = 15)]
    iterations: usize,
    /// Safety time limit of every MIP solve, seconds (the incumbent is
    /// used when it is hit; such runs are not reproducible).
    #[arg(long, default_value_t = 120.0)]
    time_limit: f64,
    /// Branch-and-bound node limit of every MIP solve after the first:
    /// the deterministic work bound.
    #[arg(long, default_value_t = 100)]
    mip_nodes: usize,
    /// MIP solver (`cbc` needs a build with `--features cbc`).
    #[arg(long, value_enum, default_value_t = MipArg::Highs)]
    mip: MipArg,
    /// When the MIP searches modes: in iteration 0 and after a stalled
    /// iteration (the other iterations solve an LP with the modes held),
    /// or in every iteration as in the paper.
    #[arg(long, value_enum, default_value_t = ModesArg::WhenStalled)]
    modes: ModesArg,
    /// Solver configuration: limms's, or the paper's (the MIP searches
    /// modes in every iteration from scratch, with no smaller-team seed and
    /// no relax-and-fix, and the NLP step is one NLP over the whole
    /// horizon); applied after the flags above.
    #[arg(long, value_enum, default_value_t = ConfigArg::Limms)]
    config: ConfigArg,
    /// Wall-clock budget of each planning run, seconds: once spent, the run
    /// ends after its ADMM iteration in progress with the best plan so far
    /// (`"complete": false`, exit 5), as after Ctrl-C. Default: none.
    #[arg(long, value_name = "SECONDS")]
    max_time: Option<f64>,
    /// Joint speed limit (`robot.joint_speed`): `report` leaves the joints
    /// free and `limms check` reports their speeds; `enforce` makes polish
    /// hold every joint's turn per step to ω·Δt/1.5, so the exported curve
    /// through the knots stays within ω on the plan's own clock.
    #[arg(long, value_enum, default_value_t = LimitArg::Report)]
    joint_speed: LimitArg,
    /// Static joint torque limit (`robot.joint_torque`, with the links'
    /// weights and the loads chained to them): `enforce` makes every knot
    /// NLP (ADMM's and polish's) hold each joint's torque within it and
    /// `limms check` count it; `report` leaves the torques free and the
    /// checker only reports them.
    #[arg(long, value_enum, default_value_t = LimitArg::Enforce)]
    joint_torque: LimitArg,
}

/// `--joint-speed`, `--joint-torque`: whether a robot limit is only
/// reported or held by the planner.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum LimitArg {
    Report,
    Enforce,
}

/// Settings of the gait refinement (`limms refine-gait`, `limms plan --refine-gait`).
#[derive(clap::Args)]
struct GaitArgs {
    /// Height of a swinging foot above the floor, m.
    #[arg(long, default_value_t = 0.05)]
    clearance: f64,
    /// Largest foot travel of one swing, m (longer steps get more cycles).
    #[arg(long, default_value_t = 0.25)]
    stride: f64,
    /// Horizontal distance of a neutral foothold from its box face, m.
    #[arg(long, default_value_t = 0.4)]
    spread: f64,
    /// Stability margin the body aims for during a swing, m.
    #[arg(long, default_value_t = 0.02)]
    margin: f64,
    /// Crawl order, unit indices (e.g. 2,0,1,3); default: the scenario's
    /// gait rule, else the best of the six cyclic orders.
    #[arg(long, value_delimiter = ',')]
    order: Option<Vec<usize>>,
}

impl GaitArgs {
    fn settings(&self) -> limms::gait::GaitSettings {
        limms::gait::GaitSettings {
            clearance: self.clearance,
            stride: self.stride,
            spread: self.spread,
            margin: self.margin,
            order: self.order.clone(),
            ..Default::default()
        }
    }
}

/// User rules given on the command line (grammar in README.md).
#[derive(clap::Args)]
struct RuleArgs {
    /// Add a `[[require]]` rule, e.g. `unit0=arm@1..4` (repeatable).
    #[arg(long = "require", allow_hyphen_values = true)]
    require: Vec<String>,
    /// Add a `[[forbid]]` rule, e.g. `box-mode=quadruped_body` (repeatable).
    #[arg(long = "forbid", allow_hyphen_values = true)]
    forbid: Vec<String>,
}

impl SettingsArgs {
    /// The planner settings, or an input error naming the flag.
    fn plan_settings(&self) -> Result<PlanSettings, Error> {
        if self.iterations == 0 {
            return Err(Error::invalid(
                "command line",
                "--iterations",
                0,
                "an integer ≥ 1",
            ));
        }
        if !(self.time_limit.is_finite() && self.time_limit > 0.0) {
            return Err(Error::invalid(
                "command line",
                "--time-limit",
                self.time_limit,
                "a number of seconds > 0",
            ));
        }
        if let Some(b) = self.max_time.filter(|b| !(b.is_finite() && *b > 0.0)) {
            return Err(Error::invalid(
                "command line",
                "--max-time",
                b,
                "a number of seconds > 0",
            ));
        }
        let mut settings = PlanSettings {
            time_budget: self.max_time,
            joint_speed: match self.joint_speed {
                LimitArg::Report => limms::polish::JointSpeed::Report,
                LimitArg::Enforce => limms::polish::JointSpeed::Enforce,
            },
            ..PlanSettings::default()
        };
        settings.admm.joint_torque = self.joint_torque == LimitArg::Enforce;
        settings.admm.iterations = self.iterations;
        settings.admm.mip.time_limit = self.time_limit;
        settings.admm.first_mip.time_limit = self.time_limit;
        settings.admm.mip.node_limit = Some(self.mip_nodes.max(1));
        settings.admm.mode_search = match self.modes {
            ModesArg::WhenStalled => settings.admm.mode_search,
            ModesArg::EveryIteration => ModeSearch::EveryIteration,
        };
        settings.mip_solver = match self.mip {
            MipArg::Cbc => MipSolverChoice::Cbc,
            MipArg::Highs => MipSolverChoice::Highs,
        };
        // A solver this build lacks is bad input: say so before any work.
        settings.mip_solver.backend()?;
        Ok(self.config.bench_config().settings(&settings))
    }
}

/// Sets a flag when Ctrl-C is pressed.
fn stop_on_ctrl_c() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    stop
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum MipArg {
    Highs,
    Cbc,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum CompareArg {
    Paper,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ScalingArg {
    Horizon,
    Units,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ConfigArg {
    Limms,
    Paper,
}

impl ConfigArg {
    /// The library's configuration of this flag value.
    fn bench_config(self) -> BenchConfig {
        match self {
            ConfigArg::Limms => BenchConfig::Limms,
            ConfigArg::Paper => BenchConfig::Paper,
        }
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ModesArg {
    WhenStalled,
    EveryIteration,
}

fn code_of(e: &Error) -> u8 {
    match e {
        Error::Parse { .. } | Error::Invalid { .. } | Error::Plan(_) => exit::INVALID_INPUT,
        Error::Infeasible(_) => exit::INFEASIBLE,
        Error::Solver { .. } => exit::SOLVER_FAILURE,
        Error::Stopped { .. } => exit::INTERRUPTED,
        Error::Io { .. } | Error::Render { .. } => exit::IO,
        Error::PhysicsUnavailable { .. } | Error::Physics { .. } => exit::PHYSICS,
    }
}

fn fail(e: Error) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(code_of(&e))
}

/// Restores the default action of SIGPIPE, which Rust programs ignore: a
/// reader that closes the pipe early (`limms check PLAN | head`) then ends
/// limms quietly, as it ends any Unix tool, instead of `println!`
/// panicking on the broken pipe.
fn quiet_on_broken_pipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread starts; it
    // only sets one signal's disposition to the default.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// Sends the library's log events to stderr: `LIMMS_LOG` is a filter of
/// targets and levels (`debug`, `limms::polish=debug,limms::gait=trace`;
/// tracing's `Targets` syntax), `LIMMS_DEBUG=1` is short for
/// `limms=debug`; without either nothing is logged.
fn init_logging() -> Result<(), Error> {
    use tracing_subscriber::prelude::*;
    let spec = match (std::env::var("LIMMS_LOG"), std::env::var_os("LIMMS_DEBUG")) {
        (Ok(spec), _) => spec,
        (Err(_), Some(_)) => "limms=debug".to_string(),
        (Err(_), None) => return Ok(()),
    };
    let filter: tracing_subscriber::filter::Targets = spec.parse().map_err(|_| {
        Error::invalid(
            "environment",
            "LIMMS_LOG",
            &spec,
            "a level (error, warn, info, debug, trace) or target=level pairs separated by commas",
        )
    })?;
    let layer = tracing_subscriber::fmt::layer()
        .with_writer(std::io::stderr)
        .with_ansi(false)
        .without_time();
    tracing_subscriber::registry()
        .with(layer.with_filter(filter))
        .init();
    Ok(())
}

fn main() -> ExitCode {
    quiet_on_broken_pipe();
    let cli = Cli::parse();
    if let Err(e) = init_logging() {
        return fail(e);
    }
    match cli.command {
        Command::Scenarios => {
            let width = builtin_names().iter().map(|n| n.len()).max().unwrap_or(0);
            for name in builtin_names() {
                let desc = builtin(name)
                    .and_then(|b| Scenario::from_toml(b.toml, b.name).ok())
                    .map(|s| s.description)
                    .unwrap_or_default();
                println!("{name:<width$}  {desc}");
            }
            ExitCode::SUCCESS
        }
        Command::Plan {
            scenario,
            out,
            settings,
            rules,
            refine_gait,
            gait,
            quiet,
            json_log,
        } => {
            let output = match (quiet, json_log) {
                (_, true) => Output::Json,
                (true, false) => Output::Quiet,
                (false, false) => Output::Human,
            };
            let gait = refine_gait.then(|| gait.settings());
            run_plan(&scenario, out, &settings, &rules, output, gait.as_ref())
        }
        Command::Compare {
            scenario,
            variants,
            settings,
            json,
        } => run_compare(&scenario, &variants, &settings, json.as_deref()),
        Command::Bench {
            scaling: Some(sweep),
            repeat,
            sizes,
            out,
            settings,
            json,
            ..
        } => {
            let sweep = match sweep {
                ScalingArg::Horizon => Sweep::Horizon,
                ScalingArg::Units => Sweep::Units,
            };
            let out = out.unwrap_or_else(|| PathBuf::from("out/scaling"));
            run_scaling(sweep, &sizes, repeat, &settings, &out, json.as_deref())
        }
        Command::Bench {
            scenarios,
            repeat,
            compare,
            settings,
            json,
            ..
        } => run_bench(&scenarios, repeat, compare, &settings, json.as_deref()),
        Command::Render { plan, out } => run_render(&plan, out),
        Command::Simulate {
            plan,
            execute,
            python,
            settle,
            out,
        } => run_simulate(&plan, execute, python, settle, out),
        Command::Export {
            plan,
            rate,
            plan_time,
            out,
            urdf,
            mjcf,
        } => {
            let timing = if plan_time {
                limms::motion::Timing::Plan
            } else {
                limms::motion::Timing::Retimed
            };
            run_export(&plan, rate, timing, out, urdf.as_deref(), mjcf.as_deref())
        }
        Command::ExportMip { scenario, file } => {
            let s = match Scenario::load(&scenario) {
                Ok(s) => s,
                Err(e) => return fail(e),
            };
            let world = limms::model::World::new(&s);
            let mip = limms::formulation::mip::MipFormulation::new(&s, &world);
            match limms::output::write_atomic(&file, mip.model.to_mps().as_bytes()) {
                Ok(()) => {
                    println!(
                        "wrote {} ({} columns, {} binary, {} rows)",
                        file.display(),
                        mip.model.columns.len(),
                        mip.model.integer_count(),
                        mip.model.rows.len()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(e),
            }
        }
        Command::RefineGait { plan, out, gait } => {
            let dir = out.unwrap_or_else(|| plan_dir(&plan));
            match read_well_formed(&plan) {
                Ok(p) => run_refine(&p, &dir, &gait.settings()),
                Err(e) => fail(e),
            }
        }
        Command::SubKnots { plan, out } => {
            let out = out.unwrap_or_else(|| plan.clone());
            run_sub_knots(&plan, &out)
        }
        Command::Check {
            plan,
            scenario,
            tolerance,
        } => run_check(&plan, scenario.as_deref(), tolerance),
    }
}

fn run_plan(
    name: &str,
    out: Option<PathBuf>,
    settings: &SettingsArgs,
    rules: &RuleArgs,
    output: Output,
    gait: Option<&limms::gait::GaitSettings>,
) -> ExitCode {
    let mut scenario = match Scenario::load(name) {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    if let Err(e) = scenario.add_flag_rules(&rules.require, &rules.forbid) {
        return fail(e);
    }
    let settings = match settings.plan_settings() {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    let stop = stop_on_ctrl_c();
    let dir = out.unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    let mut reporter = Reporter::new(output);
    reporter.line(&format!(
        "planning `{}`: T = {} knots, {} unit(s), {} box(es)",
        scenario.name,
        scenario.horizon,
        scenario.units.count,
        scenario.boxes.len()
    ));
    let result = plan(&scenario, &settings, &stop, &mut |e| reporter.progress(e));
    reporter.finish();
    let p = match result {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    let path = dir.join("plan.json");
    if let Err(e) = limms::output::write_plan(&path, &p) {
        return fail(e);
    }
    let rendered = match limms::output::write_renderings(&dir, &p) {
        Ok(files) => files,
        Err(e) => return fail(e),
    };
    if output == Output::Human {
        print_summary(&p);
        println!("wrote {}", path.display());
        for f in &rendered {
            println!("wrote {}", f.display());
        }
    }
    reporter.json(
        "done",
        serde_json::json!({
            "plan": path,
            "files": rendered,
            "complete": p.complete,
            "stopped_early": p.stopped_early,
            "check_passed": p.check.passed,
            "max_violation": p.check.max_violation,
            "iterations": p.admm.iterations.len(),
            "total_seconds": p.stats.total_seconds,
        }),
    );
    if !p.complete {
        let why = match p.stopped_early {
            Some(EarlyStop::TimeBudget) => "time budget (--max-time) spent",
            _ => "interrupted",
        };
        eprintln!("{why}: wrote the best plan so far (\"complete\": false)");
        return ExitCode::from(exit::INTERRUPTED);
    }
    if !p.check.passed {
        let failed: Vec<String> = p
            .check
            .failures()
            .iter()
            .map(|f| format!("{} ({:.3e}: {})", f.family, f.max_violation, f.worst))
            .collect();
        eprintln!(
            "the plan does not pass the checker: {}; see `limms check {}`",
            failed.join("; "),
            path.display()
        );
        if let Some(why) = &p.polish.blocked_by {
            eprintln!("a joint limit blocks it: {why}");
        }
        return ExitCode::from(exit::CHECK_FAILED);
    }
    match gait {
        Some(settings) => run_refine(&p, &dir, settings),
        None => ExitCode::SUCCESS,
    }
}

fn run_compare(
    name: &str,
    variants: &[String],
    settings: &SettingsArgs,
    json: Option<&Path>,
) -> ExitCode {
    let scenario = match Scenario::load(name) {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    let parsed: Result<Vec<Variant>, Error> = variants
        .iter()
        .enumerate()
        .map(|(i, v)| Variant::parse(v, i + 1))
        .collect();
    let (parsed, settings) = match (parsed, settings.plan_settings()) {
        (Ok(p), Ok(s)) => (p, s),
        (Err(e), _) | (_, Err(e)) => return fail(e),
    };
    let stop = stop_on_ctrl_c();
    let mut reporter = Reporter::new(Output::Human);
    let mut current = usize::MAX;
    let result = compare(&scenario, &parsed, &settings, &stop, &mut |i, e| {
        if i != current {
            current = i;
            reporter.line(&format!(
                "variant {}: `{}`",
                i + 1,
                parsed.get(i).map_or("", |v| v.text.as_str())
            ));
        }
        reporter.progress(e)
    });
    reporter.finish();
    let table = match result {
        Ok(t) => t,
        Err(e) => return fail(e),
    };
    print!("{table}");
    report_end(&table, json, &stop)
}

/// Writes `report` as JSON to `json` (if given) and returns the exit code:
/// interrupted when Ctrl-C stopped the run early.
fn report_end(report: &impl serde::Serialize, json: Option<&Path>, stop: &AtomicBool) -> ExitCode {
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(report).unwrap_or_default();
        if let Err(e) = limms::output::write_atomic(path, text.as_bytes()) {
            return fail(e);
        }
        println!("wrote {}", path.display());
    }
    if stop.load(Ordering::SeqCst) {
        return ExitCode::from(exit::INTERRUPTED);
    }
    ExitCode::SUCCESS
}

/// `--repeat 0` as an error, else `None`.
fn check_repeat(repeat: usize) -> Option<Error> {
    (repeat == 0).then(|| Error::invalid("command line", "--repeat", 0, "an integer ≥ 1"))
}

fn run_scaling(
    sweep: Sweep,
    sizes: &[usize],
    repeat: usize,
    settings: &SettingsArgs,
    out: &Path,
    json: Option<&Path>,
) -> ExitCode {
    if let Some(e) = check_repeat(repeat) {
        return fail(e);
    }
    let settings = match settings.plan_settings() {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    let sizes = if sizes.is_empty() {
        sweep.default_sizes()
    } else {
        sizes
    };
    let stop = stop_on_ctrl_c();
    let mut reporter = Reporter::new(Output::Human);
    let mut current = (String::new(), usize::MAX);
    let report = scaling(sweep, sizes, repeat, &settings, &stop, &mut |name, k, e| {
        if (name, k) != (current.0.as_str(), current.1) {
            current = (name.to_string(), k);
            reporter.line(&format!("bench: `{name}` (run {})", k + 1));
        }
        reporter.progress(e)
    });
    reporter.finish();
    let report = match report {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    print!("{report}");
    match report.write_png(out) {
        Ok(path) => println!("wrote {}", path.display()),
        Err(e) => return fail(e),
    }
    report_end(&report, json, &stop)
}

fn run_bench(
    names: &[String],
    repeat: usize,
    compare: Option<CompareArg>,
    settings: &SettingsArgs,
    json: Option<&Path>,
) -> ExitCode {
    if let Some(e) = check_repeat(repeat) {
        return fail(e);
    }
    let names: Vec<String> = if names.is_empty() {
        builtin_names().iter().map(|n| n.to_string()).collect()
    } else {
        names.to_vec()
    };
    let scenarios: Result<Vec<Scenario>, Error> = names.iter().map(|n| Scenario::load(n)).collect();
    let config = settings.config;
    let (scenarios, settings) = match (scenarios, settings.plan_settings()) {
        (Ok(s), Ok(p)) => (s, p),
        (Err(e), _) | (_, Err(e)) => return fail(e),
    };
    let mut configs = vec![config.bench_config()];
    if let Some(CompareArg::Paper) = compare {
        configs.push(BenchConfig::Paper);
    }
    let stop = stop_on_ctrl_c();
    let mut reporter = Reporter::new(Output::Human);
    let mut current = (String::new(), BenchConfig::Limms, usize::MAX);
    let report = bench(
        &scenarios,
        &configs,
        repeat,
        &settings,
        &stop,
        &mut |name, c, k, e| {
            if (name, c, k) != (current.0.as_str(), current.1, current.2) {
                current = (name.to_string(), c, k);
                reporter.line(&format!("bench: `{name}` ({}, run {})", c.name(), k + 1));
            }
            reporter.progress(e)
        },
    );
    reporter.finish();
    print!("{report}");
    report_end(&report, json, &stop)
}

fn print_summary(p: &Plan) {
    let st = &p.stats;
    let last = p.admm.iterations.last();
    println!("summary:");
    println!(
        "  ADMM iterations      {}{}",
        p.admm.iterations.len(),
        match (p.admm.converged, p.stopped_early) {
            (true, _) => " (converged)".to_string(),
            (_, Some(cause)) => format!(" (stopped: {cause})"),
            _ => String::new(),
        }
    );
    if let Some(r) = last {
        println!(
            "  final residuals      r_pB mean {:.3e} max {:.3e} m | r_pL mean {:.3e} max {:.3e} m | r_RL mean {:.3e} max {:.3e}",
            r.residuals.box_position.mean,
            r.residuals.box_position.max,
            r.residuals.joint_position.mean,
            r.residuals.joint_position.max,
            r.residuals.joint_rotation.mean,
            r.residuals.joint_rotation.max
        );
    }
    let coupled = p
        .polish
        .coupled_from
        .map(|k| format!("; knots {k}.. re-solved coupled"))
        .unwrap_or_default();
    println!(
        "  max violation        before polish {:.3e}, after polish {:.3e} (polish {}{coupled})",
        p.polish.max_violation_before, p.polish.max_violation_after, p.polish.status
    );
    println!(
        "  seconds              MIP {:.2} | NLP {:.2} | polish {:.2} | total {:.2}",
        st.mip_seconds, st.nlp_seconds, st.polish_seconds, st.total_seconds
    );
    println!("  wall-clock limits    {}", st.time_limits_hit);
    println!(
        "  MIP ({})            {} continuous + {} binary columns, {} rows",
        st.mip_solver, st.mip_continuous, st.mip_binary, st.mip_rows
    );
    println!(
        "  polish NLP ({})  {} variables, {} equality + {} inequality rows",
        st.nlp_solver, st.nlp_variables, st.nlp_equalities, st.nlp_inequalities
    );
    let held: Vec<usize> = (1..p.steps.len().saturating_sub(1))
        .filter(|&t| !limms::sub_knots::followers(p, t).is_empty())
        .collect();
    let missing: Vec<String> = held
        .iter()
        .filter(|&&t| p.steps[t].sub_knot.is_none())
        .map(|t| t.to_string())
        .collect();
    println!(
        "  sub-knots            {} of {} held steps{}",
        held.len() - missing.len(),
        held.len(),
        if missing.is_empty() {
            String::new()
        } else {
            format!(
                " (none solved at step {}: the checker interpolates the knots there)",
                missing.join(", ")
            )
        }
    );
    println!(
        "  check                {} (max violation {:.3e}, tolerance {:.0e})",
        if p.check.passed { "passed" } else { "FAILED" },
        p.check.max_violation,
        p.check.tolerance
    );
    if let Some(e) = &p.check.executability {
        let max = |f: fn(&limms::output::plan::JointExtremes) -> f64| {
            e.joints.iter().map(f).fold(0.0, f64::max)
        };
        println!(
            "  executability        joint speed max {:.3} rad/s (limit {}), joint torque max {:.3} N·m (limit {}): {} ({}; {})",
            max(|j| j.max_speed),
            e.joint_speed_limit,
            max(|j| j.max_torque),
            e.joint_torque_limit,
            if e.within_limits {
                "within".to_string()
            } else {
                let over: Vec<&str> = e
                    .families
                    .iter()
                    .filter(|f| !f.passed)
                    .map(|f| f.family.as_str())
                    .collect();
                format!("EXCEEDED: {}", over.join(", "))
            },
            match (p.polish.joint_speed_enforced, p.polish.joint_torque_enforced) {
                (true, true) => "joint speed enforced in polish, torque in every NLP",
                (true, false) => "joint speed enforced in polish, torque not",
                (false, true) => "torque enforced in every NLP, joint speed not",
                (false, false) => "not enforced",
            },
            counted_note(e)
        );
    }
}

fn run_check(path: &Path, scenario: Option<&str>, tolerance: f64) -> ExitCode {
    let p = match limms::output::read_plan(path) {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    if let Some(name) = scenario {
        match Scenario::load(name) {
            Ok(s) if s == p.scenario.without_flag_rules() => {}
            Ok(_) => {
                eprintln!("error: the plan's embedded scenario differs from `{name}`");
                return ExitCode::from(exit::CHECK_FAILED);
            }
            Err(e) => return fail(e),
        }
    }
    if let Err(e) = p.scenario.validate("plan.scenario") {
        return fail(e);
    }
    let report = limms::check::check_plan(&p, tolerance);
    for f in &report.families {
        print_family(f, "FAIL", "worst");
    }
    println!(
        "{} (max violation {:.3e}, tolerance {:.0e})",
        if report.passed {
            "plan passes"
        } else {
            "plan FAILS"
        },
        report.max_violation,
        tolerance
    );
    if let Some(e) = &report.executability {
        print_executability(e);
    }
    let mut passed = report.passed;
    if let Some(gait_path) = limms::gait::gait_beside(path) {
        let gait = match limms::gait::read_gait(&gait_path) {
            Ok(g) => g,
            Err(e) => return fail(e),
        };
        println!("{}:", gait_path.display());
        let r = limms::check::gait::check_gait(&p, &gait, tolerance);
        print_gait_check(&r);
        passed &= r.passed;
    }
    if passed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(exit::CHECK_FAILED)
    }
}

/// The plan's directory, or `.` for a bare file name.
fn plan_dir(path: &Path) -> PathBuf {
    path.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Reads a plan that is well-formed enough to render or export.
fn read_well_formed(path: &Path) -> limms::Result<Plan> {
    let p = limms::output::read_plan(path)?;
    limms::check::require_well_formed(&p, &path.display().to_string())?;
    Ok(p)
}

/// One line of `limms check`: family, verdict (`bad` when it fails), the
/// number (`what`: worst violation or excess) and where.
fn print_family(f: &limms::output::plan::FamilyCheck, bad: &str, what: &str) {
    println!(
        "{:<12} {:<6} {what} {:.3e}  {}",
        f.family,
        if f.passed { "ok" } else { bad },
        f.max_violation,
        f.worst
    );
}

/// Which executability families count in the verdict, for the CLI.
fn counted_note(e: &limms::output::plan::ExecutabilityReport) -> String {
    if e.counted.is_empty() {
        "reported, not counted in the verdict".into()
    } else {
        format!(
            "{} counted in the verdict, as the plan was made to hold {}; the rest reported",
            e.counted.join(" and "),
            if e.counted.len() == 1 { "it" } else { "them" }
        )
    }
}

fn print_executability(e: &limms::output::plan::ExecutabilityReport) {
    println!("executability ({}):", counted_note(e));
    for f in &e.families {
        let counted = e.counted.contains(&f.family);
        print_family(f, if counted { "FAIL" } else { "OVER" }, "excess");
    }
    for j in &e.joints {
        let at = |k: Option<usize>| k.map_or("-".to_string(), |k| k.to_string());
        println!(
            "  unit {} joint {}: max speed {:.3} rad/s (step {}), max torque {:.3} N·m (knot {})",
            j.unit,
            j.joint,
            j.max_speed,
            at(j.speed_step),
            j.max_torque,
            at(j.torque_knot)
        );
    }
    // The joint limits alone: `contact_stray` has its own line above.
    let over: Vec<&str> = e
        .families
        .iter()
        .filter(|f| !f.passed && f.family != "contact_stray")
        .map(|f| f.family.as_str())
        .collect();
    println!(
        "limits: joint speed {} rad/s, joint torque {} N·m: {}",
        e.joint_speed_limit,
        e.joint_torque_limit,
        if over.is_empty() {
            "within".to_string()
        } else {
            format!("EXCEEDED ({})", over.join(", "))
        }
    );
}

/// Refines the plan's gait into `dir`, prints the figures and the gait
/// check; exit 1 when the check fails.
fn run_refine(p: &Plan, dir: &Path, settings: &limms::gait::GaitSettings) -> ExitCode {
    let refined = match limms::gait::refine_and_write(p, dir, settings) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    for f in &refined.files {
        println!("wrote {}", f.display());
    }
    println!("{}", limms::gait::describe(&refined.gait));
    print_gait_check(&refined.check);
    if refined.check.passed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(exit::CHECK_FAILED)
    }
}

fn print_gait_check(r: &limms::check::gait::GaitCheckReport) {
    println!("gait check:");
    for f in &r.families {
        print_family(f, "FAIL", "worst");
    }
    println!(
        "gait {} (max violation {:.3e}, tolerance {:.0e}); min stability margin {:.4} m; max joint speed {:.3} rad/s (limit {}, reported)",
        if r.passed { "passes" } else { "FAILS" },
        r.max_violation,
        r.tolerance,
        r.min_margin,
        r.max_joint_speed,
        r.joint_speed_limit
    );
    println!(
        "between sub-steps (reported): largest joint step {:.3} rad; a leg blended half-way drifts at most {:.2e} m at its far end",
        r.max_joint_step, r.max_blend_drift
    );
}

fn run_sub_knots(path: &Path, out: &Path) -> ExitCode {
    let mut p = match read_well_formed(path) {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    let tolerance = if p.check.tolerance > 0.0 {
        p.check.tolerance
    } else {
        1e-6
    };
    let contact_path = |r: &limms::output::plan::CheckReport| {
        r.families
            .iter()
            .find(|f| f.family == "contact_path")
            .map_or("?".to_string(), |f| {
                format!(
                    "{:.3e} ({}): {}",
                    f.max_violation,
                    if f.passed { "pass" } else { "FAIL" },
                    f.worst
                )
            })
    };
    let stray = |r: &limms::output::plan::CheckReport| {
        r.executability
            .iter()
            .flat_map(|e| &e.families)
            .find(|f| f.family == "contact_stray")
            .map_or("?".to_string(), |f| f.worst.clone())
    };
    let before = limms::check::check_plan(&p, tolerance);
    println!("contact_path before: {}", contact_path(&before));
    println!("contact_stray before: {}", stray(&before));
    let report = match limms::sub_knots::add_sub_knots(&mut p, &limms::polish::default_settings()) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    println!(
        "sub-knots at steps {:?} ({:.1} s){}",
        report.added,
        report.seconds,
        if report.failed.is_empty() {
            String::new()
        } else {
            format!(
                "; none at {}",
                report
                    .failed
                    .iter()
                    .map(|(t, v)| format!("step {t} (NLP violation {v:.1e})"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    );
    p.check = limms::check::check_plan(&p, tolerance);
    println!("contact_path after: {}", contact_path(&p.check));
    println!("contact_stray after: {}", stray(&p.check));
    if let Err(e) = limms::output::write_plan(out, &p) {
        return fail(e);
    }
    println!("wrote {}", out.display());
    if p.check.passed {
        println!("check passed");
        ExitCode::SUCCESS
    } else {
        println!("check FAILED (max violation {:.3e})", p.check.max_violation);
        ExitCode::from(exit::CHECK_FAILED)
    }
}

fn run_render(path: &Path, out: Option<PathBuf>) -> ExitCode {
    // The viewer needs a well-formed plan (counts, indices, finite numbers);
    // the other checker families may fail: the page shows the plan's verdict.
    let p = match read_well_formed(path) {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    let dir = out.unwrap_or_else(|| plan_dir(path));
    let gait = match limms::gait::gait_beside(path)
        .map(|g| limms::gait::read_gait(&g))
        .transpose()
    {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    let simulation = match limms::output::simulation::simulation_beside(path)
        .map(|s| limms::output::simulation::read_simulation(&s))
        .transpose()
    {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    match limms::output::write_renderings_with(&dir, &p, gait.as_ref(), simulation.as_ref()) {
        Ok(files) => {
            for f in files {
                println!("wrote {}", f.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

fn run_export(
    path: &Path,
    rate: Option<f64>,
    timing: limms::motion::Timing,
    out: Option<PathBuf>,
    urdf: Option<&Path>,
    mjcf: Option<&Path>,
) -> ExitCode {
    let dir = out.unwrap_or_else(|| plan_dir(path));
    let request = limms::export::ExportRequest {
        trajectory: rate.map(|r| (r, dir.as_path())),
        timing,
        urdf,
        mjcf,
    };
    let gait_path = limms::gait::gait_beside(path);
    let exported = read_well_formed(path).and_then(|p| {
        let gait = gait_path
            .as_deref()
            .map(limms::gait::read_gait)
            .transpose()?;
        limms::export::export_with_gait(&p, gait.as_ref(), &request)
    });
    if let (Some(g), Some(_)) = (&gait_path, rate) {
        println!(
            "joint trajectories follow the refined gait in {}",
            g.display()
        );
    }
    match exported {
        Ok(e) => {
            for f in &e.files {
                match &e.scene {
                    Some(s) if Some(f.as_path()) == mjcf => println!(
                        "wrote {} ({} keyframes, {} latch welds)",
                        f.display(),
                        s.keyframes,
                        s.latches.len()
                    ),
                    _ => println!("wrote {}", f.display()),
                }
            }
            if let Some(traj) = &e.trajectory {
                println!("{}", traj.speed_report());
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

/// One box of a physics report: its worst deviation and its end state.
fn box_line(b: &limms::output::simulation::BoxVerdict) -> String {
    let [x, y, z] = b.final_position;
    format!(
        "box {}: worst deviation {:.4} m (knot {}), final speed {:.3} m/s, final position ({x:.3}, {y:.3}, {z:.3}), inside goal {}",
        b.name,
        b.worst_deviation,
        b.worst_knot,
        b.final_speed,
        if b.inside_goal { "yes" } else { "no" },
    )
}

/// `limms simulate --execute`: prints the executed clock, every box, the
/// worst latch gap and every servo that reached its limit.
fn run_execute(
    path: &Path,
    plan: &limms::output::plan::Plan,
    settings: &limms::simulate::SimulateSettings,
    out: Option<PathBuf>,
) -> ExitCode {
    use limms::output::simulation::{write_execution, EXECUTION_FILE};
    let report = match limms::simulate::execute::execute(plan, settings) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    let out = out.unwrap_or_else(|| plan_dir(path).join(EXECUTION_FILE));
    if let Err(e) = write_execution(&out, &report) {
        return fail(e);
    }
    let c = &report.clock;
    println!(
        "MuJoCo {}: step {} s; the units execute the plan on {} clock ({:.3} s, the plan {:.3} s), settle {} s",
        report.engine.mujoco_version,
        report.engine.timestep,
        if c.retimed { "the retimed" } else { "the plan's" },
        c.duration,
        c.plan_duration,
        report.settle
    );
    for b in &report.boxes {
        println!("{}", box_line(b));
    }
    if let Some(w) = report
        .latches
        .iter()
        .max_by(|a, b| a.worst.total_cmp(&b.worst))
    {
        println!(
            "latches: worst gap {:.4} m ({}, knot {})",
            w.worst, w.name, w.worst_knot
        );
    }
    for u in &report.units {
        let (k, worst) = u
            .joints
            .iter()
            .map(|j| (j.joint, j.max_torque))
            .fold((0, 0.0), |b, j| if j.1 > b.1 { j } else { b });
        let at_limit: Vec<String> = u
            .joints
            .iter()
            .filter(|j| j.saturated > 0.0)
            .map(|j| {
                format!(
                    "joint {} {:.3} s (longest {:.3} s)",
                    j.joint, j.saturated, j.longest_saturation
                )
            })
            .collect();
        println!(
            "{}: largest torque {worst:.2} N·m (joint {k}), largest tracking error {:.4} rad; at the limit: {}",
            u.name,
            u.joints.iter().map(|j| j.max_error).fold(0.0, f64::max),
            if at_limit.is_empty() { "none".to_string() } else { at_limit.join(", ") }
        );
    }
    for f in &report.failures {
        println!("  {f}");
    }
    println!("wrote {}", out.display());
    if report.passed {
        println!("the executed plan agrees with the plan");
        ExitCode::SUCCESS
    } else {
        println!("the executed plan does NOT agree with the plan");
        ExitCode::from(exit::CHECK_FAILED)
    }
}

fn run_simulate(
    path: &Path,
    execute: bool,
    python: Option<PathBuf>,
    settle: f64,
    out: Option<PathBuf>,
) -> ExitCode {
    use limms::simulate::{default_python, simulate, valid_settle, SimulateSettings, SETTLE_RANGE};
    if !valid_settle(settle) {
        return fail(Error::invalid(
            "command line",
            "--settle",
            settle,
            SETTLE_RANGE,
        ));
    }
    let p = match read_well_formed(path) {
        Ok(p) => p,
        Err(e) => return fail(e),
    };
    let settings = SimulateSettings {
        python: python.unwrap_or_else(default_python),
        settle,
    };
    if execute {
        return run_execute(path, &p, &settings, out);
    }
    let report = match simulate(&p, &settings) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    let out =
        out.unwrap_or_else(|| plan_dir(path).join(limms::output::simulation::SIMULATION_FILE));
    if let Err(e) = limms::output::simulation::write_simulation(&out, &report) {
        return fail(e);
    }
    println!(
        "MuJoCo {}: step {} s, settle {} s after the last knot",
        report.engine.mujoco_version, report.engine.timestep, report.settle
    );
    for b in &report.boxes {
        println!(
            "{}, {}",
            box_line(b),
            if b.passed { "PASS" } else { "FAIL" }
        );
        for f in &b.failures {
            println!("  {f}");
        }
    }
    println!("wrote {}", out.display());
    if report.passed {
        println!("physics agrees with the plan");
        ExitCode::SUCCESS
    } else {
        println!("physics does NOT agree with the plan");
        ExitCode::from(exit::CHECK_FAILED)
    }
}
