//! Solver faults end in a clean error that carries the solver's status and
//! the stage, never a panic: an injected failing MIP backend, a MIP that may
//! not run a single node, and the CLI's exit code for a solver failure.

use std::sync::atomic::AtomicBool;

use limms::admm::{run, AdmmOutcome, AdmmSettings};
use limms::formulation::mip::MipFormulation;
use limms::model::World;
use limms::scenario::Scenario;
use limms::solve::ripopt::Ripopt;
use limms::solve::{
    CompiledNlp, MipBackend, MipModel, MipSettings, MipSolution, MipStatus, NlpBackend,
    NlpSettings, NlpSolution, NlpStatus,
};
use limms::Error;

/// A MIP backend that always fails with a status of its own.
struct Failing;

impl MipBackend for Failing {
    fn name(&self) -> &'static str {
        "failing-stub"
    }
    fn solve(&self, _: &MipModel, _: Option<&[f64]>, _: &MipSettings) -> MipSolution {
        MipSolution {
            status: MipStatus::Other("injected fault".into()),
            values: None,
            objective: f64::NAN,
            seconds: 0.0,
        }
    }
}

/// An NLP backend that reports success with a NaN point.
struct NanNlp;

impl NlpBackend for NanNlp {
    fn name(&self) -> &'static str {
        "nan-stub"
    }
    fn solve(&self, problem: &CompiledNlp, _: &NlpSettings) -> NlpSolution {
        NlpSolution {
            status: NlpStatus::Optimal,
            x: vec![f64::NAN; problem.base.len()],
            objective: f64::NAN,
            iterations: 1,
            seconds: 0.0,
        }
    }
}

/// A solver that stops on its iteration limit where it started (the MIP's
/// relaxed-kinematics point, which no knot's constraints accept).
struct Stalled;

impl NlpBackend for Stalled {
    fn name(&self) -> &'static str {
        "stalled-stub"
    }
    fn solve(&self, problem: &CompiledNlp, _: &NlpSettings) -> NlpSolution {
        NlpSolution {
            status: NlpStatus::IterationLimit,
            x: problem.expand(&problem.initial),
            objective: 0.0,
            iterations: 200,
            seconds: 0.0,
        }
    }
}

/// Ripopt's point of every solve, under a status of the test's choosing.
struct Reporting(NlpStatus);

impl NlpBackend for Reporting {
    fn name(&self) -> &'static str {
        "reporting-stub"
    }
    fn solve(&self, problem: &CompiledNlp, settings: &NlpSettings) -> NlpSolution {
        NlpSolution {
            status: self.0.clone(),
            ..Ripopt.solve(problem, settings)
        }
    }
}

fn admm_with(backend: &dyn MipBackend, settings: &AdmmSettings) -> limms::Result<()> {
    admm_on("throwing", backend, &Ripopt, settings).map(|_| ())
}

fn admm_on(
    name: &str,
    backend: &dyn MipBackend,
    nlp: &dyn NlpBackend,
    settings: &AdmmSettings,
) -> limms::Result<AdmmOutcome> {
    let s = Scenario::load(name).unwrap();
    let world = World::new(&s);
    let mut mip = MipFormulation::new(&s, &world);
    run(
        &s,
        &world,
        &mut mip,
        backend,
        nlp,
        settings,
        &AtomicBool::new(false),
        &mut |_| {},
        &mut |_| false,
    )
}

#[test]
fn consensus_with_a_knot_nlp_that_did_not_converge_is_not_convergence() {
    // A tolerance every residual meets: ADMM stops after the first iteration
    // whose knot NLPs all converged, and not before.
    let settings = AdmmSettings {
        iterations: 3,
        tolerance: 1e9,
        ..AdmmSettings::default()
    };
    let highs = limms::solve::highs::Highs;
    let ok = admm_on(
        "hardware-lift",
        &highs,
        &Reporting(NlpStatus::Optimal),
        &settings,
    )
    .expect("hardware-lift runs");
    assert!(ok.converged);
    assert_eq!(ok.history.len(), 1, "converged at iteration 0");
    // Knots whose point meets every constraint count as converged whatever
    // the status; the others stay failed.
    let stuck = admm_on("hardware-lift", &highs, &Stalled, &settings).expect("hardware-lift runs");
    assert!(
        !stuck.converged,
        "residuals below 1e9, but knot NLPs that stopped on their iteration limit"
    );
    assert_eq!(stuck.history.len(), 3, "every iteration ran");
    let failures: Vec<usize> = stuck.history.iter().map(|r| r.nlp_failures).collect();
    assert!(
        failures.iter().all(|&n| n > 0),
        "failed knots per iteration: {failures:?}"
    );
}

#[test]
fn a_failing_mip_backend_is_reported_with_its_status_and_stage() {
    match admm_with(&Failing, &AdmmSettings::default()) {
        Err(Error::Solver {
            solver,
            stage,
            status,
        }) => {
            assert_eq!(solver, "failing-stub");
            assert!(stage.contains("ADMM iteration 0"), "{stage}");
            assert!(status.contains("injected fault"), "{status}");
        }
        other => panic!("expected a solver error, got {:?}", other.err()),
    }
}

#[test]
fn a_mip_without_time_for_a_solution_is_a_solver_error() {
    let mut settings = AdmmSettings::default();
    // 10 ms for the first MIP, and for its retry to the first solution.
    settings.first_mip.time_limit = 0.01;
    match admm_with(&limms::solve::highs::Highs, &settings) {
        Err(Error::Solver { solver, status, .. }) => {
            assert_eq!(solver, "highs");
            assert!(status.contains("no_solution"), "{status}");
        }
        other => panic!("expected a solver error, got {:?}", other.err()),
    }
}

#[cfg(feature = "cbc")]
#[test]
fn the_cli_exits_4_on_a_solver_failure() {
    let dir = std::env::temp_dir().join(format!("limms-fault-{}", std::process::id()));
    // CBC finds no point in 10 ms: a solver failure, not infeasibility.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args([
            "plan",
            "throwing",
            "--mip",
            "cbc",
            "--time-limit",
            "0.01",
            "--quiet",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{stderr}");
    assert!(
        stderr.contains("cbc failed in ADMM iteration 0 MIP"),
        "{stderr}"
    );
    // Stopped by the clock before any point: the message says which limit
    // and how to raise it.
    assert!(
        stderr.contains("0.01 s time limit") && stderr.contains("--time-limit SECONDS"),
        "{stderr}"
    );
    assert!(!dir.join("plan.json").exists());
}

#[test]
fn a_nan_in_an_nlp_iterate_stops_the_run_with_a_diagnosis() {
    match admm_on(
        "throwing",
        &limms::solve::highs::Highs,
        &NanNlp,
        &AdmmSettings::default(),
    ) {
        Err(Error::Solver {
            solver,
            stage,
            status,
        }) => {
            assert_eq!(solver, "nan-stub");
            assert!(stage.contains("ADMM iteration 0 NLP of knot"), "{stage}");
            assert!(
                status.contains("non-finite value in the iterate"),
                "{status}"
            );
        }
        other => panic!("expected a solver error, got {:?}", other.err()),
    }
}

#[test]
fn one_nlp_iteration_gives_a_plan_that_fails_the_checker_cleanly() {
    let s = Scenario::load("throwing").unwrap();
    let mut settings = limms::planner::PlanSettings::default();
    settings.admm.iterations = 1;
    settings.admm.nlp.max_iterations = 1;
    // Whatever polish makes of it, the result is a plan the checker judges
    // (or a typed error), never a panic.
    match limms::planner::plan(&s, &settings, &AtomicBool::new(false), &mut |_| {}) {
        Ok(p) => assert_eq!(p.check.passed, limms::check::check_plan(&p, 1e-6).passed),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

/// In a build without the `cbc` feature, `--mip cbc` is bad input: exit 2
/// before any work, with the field, the value and how to get CBC. (README's
/// test command builds CBC, so there the CBC test above runs instead.)
#[cfg(not(feature = "cbc"))]
#[test]
fn mip_cbc_without_the_feature_is_an_input_error() {
    let dir = std::env::temp_dir().join(format!("limms-no-cbc-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(["plan", "hardware-lift", "--mip", "cbc", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("`--mip` = cbc"), "{stderr}");
    assert!(stderr.contains("--features cbc"), "{stderr}");
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(!dir.exists());
}
