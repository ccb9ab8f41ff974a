//! Polish: with every binary of the last MIP fixed (modes, connections,
//! regions, contacts), one NLP over the whole horizon with the constraints of
//! both sides — kinematics, latching, collisions, forces, moments, regions,
//! box dynamics and speed limits — started from and kept close to the ADMM
//! iterate, so the returned plan is feasible to tolerance.

use crate::admm::AdmmOutcome;
use crate::formulation::nlp::{KnotState, NlpBuilder};
use crate::formulation::Family;
use crate::model::World;
use crate::scenario::Scenario;
use crate::solve::{CompiledNlp, NlpBackend, NlpSettings, NlpStatus};

/// Result of the polish step.
#[derive(Debug, Clone)]
pub struct PolishOutcome {
    /// Solver status.
    pub status: NlpStatus,
    /// States of every knot after polish.
    pub states: Vec<KnotState>,
    /// Largest violation per family at the ADMM iterate (before polish).
    pub violation_before: Vec<f64>,
    /// Largest violation per family after polish.
    pub violation_after: Vec<f64>,
    /// Solver iterations.
    pub iterations: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Continuous variables and (equality, inequality) rows of the polish NLP.
    pub size: (usize, usize, usize),
}

/// Default polish settings: tight tolerances.
pub fn default_settings() -> NlpSettings {
    NlpSettings {
        time_limit: 60.0,
        max_iterations: 1000,
        tolerance: 1e-8,
        constraint_tolerance: 1e-9,
        log: false,
    }
}

/// Runs the polish NLP from the ADMM outcome.
pub fn polish(
    s: &Scenario,
    world: &World,
    admm: &AdmmOutcome,
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
) -> PolishOutcome {
    let clock = std::time::Instant::now();
    let mut nb = NlpBuilder::new(s, world);
    nb.coupled = true;
    for (t, modes) in admm.modes.iter().enumerate() {
        let mut guess = admm.states[t].clone();
        // Box trajectory and forces from the MIP: they satisfy the dynamics
        // exactly; the unit poses come from the NLPs.
        guess.box_position = admm.mip_box_position[t].clone();
        guess.forces = admm.mip_states[t].forces.clone();
        guess.latch_moments = admm.mip_states[t].latch_moments.clone();
        nb.add_knot(t, modes, &guess);
    }
    nb.add_couplings(&admm.modes, &admm.box_velocity, &admm.box_arrival);
    // Stay close to the ADMM iterate: points from the NLPs, boxes from the MIP.
    for t in 0..admm.modes.len() {
        let kv = nb.knots[t].clone();
        for (l, pts) in kv.points.iter().enumerate() {
            for (j, p) in pts.iter().enumerate() {
                for k in 0..3 {
                    nb.track(p[k], admm.states[t].points[l][j][k], 1.0);
                }
            }
        }
        for (b, p) in kv.box_position.iter().enumerate() {
            for k in 0..3 {
                nb.track(p[k], admm.mip_box_position[t][b][k], 1.0);
            }
        }
    }
    nb.add_proximal();
    let families = Family::ALL.len();
    let bounds = Family::Bounds.index();
    let violation_before = nb.model.violations(&nb.model.initial, families, bounds);
    let compiled = CompiledNlp::new(&nb.model);
    let size = (
        compiled.num_variables(),
        compiled.num_equalities(),
        compiled.num_constraints() - compiled.num_equalities(),
    );
    let sol = backend.solve(&compiled, settings);
    let violation_after = nb.model.violations(&sol.x, families, bounds);
    if std::env::var("LIMMS_DEBUG").is_ok() {
        eprintln!("polish {:?} it {} {:.1}s before {:?} after {:?}", sol.status, sol.iterations, sol.seconds,
            violation_before.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>(),
            violation_after.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>());
    }
    let states = nb.knots.iter().map(|k| k.read(&sol.x)).collect();
    PolishOutcome {
        status: sol.status,
        states,
        violation_before,
        violation_after,
        iterations: sol.iterations,
        seconds: clock.elapsed().as_secs_f64(),
        size,
    }
}
