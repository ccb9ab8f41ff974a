//! ripopt (pure-Rust interior point, after Ipopt) adapter.

use super::nlp::{CompiledNlp, NlpBackend, NlpSettings, NlpSolution, NlpStatus};

/// The ripopt backend.
#[derive(Debug, Clone, Copy, Default)]
pub struct Ripopt;

struct Problem<'a>(&'a CompiledNlp);

impl ripopt::NlpProblem for Problem<'_> {
    fn num_variables(&self) -> usize {
        self.0.num_variables()
    }
    fn num_constraints(&self) -> usize {
        self.0.num_constraints()
    }
    fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.copy_from_slice(&self.0.lower);
        x_u.copy_from_slice(&self.0.upper);
    }
    fn constraint_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&self.0.row_lower);
        g_u.copy_from_slice(&self.0.row_upper);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&self.0.initial);
    }
    fn objective(&self, x: &[f64], _new_x: bool, obj: &mut f64) -> bool {
        *obj = self.0.objective.eval(x);
        obj.is_finite()
    }
    fn gradient(&self, x: &[f64], _new_x: bool, grad: &mut [f64]) -> bool {
        self.0.gradient(x, grad);
        true
    }
    fn constraints(&self, x: &[f64], _new_x: bool, g: &mut [f64]) -> bool {
        for (gi, r) in g.iter_mut().zip(&self.0.rows) {
            *gi = r.eval(x);
        }
        g.iter().all(|v| v.is_finite())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        self.0.jacobian_structure()
    }
    fn jacobian_values(&self, x: &[f64], _new_x: bool, vals: &mut [f64]) -> bool {
        self.0.jacobian_values(x, vals);
        true
    }
    fn hessian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        self.0.hessian_structure()
    }
    fn hessian_values(
        &self,
        _x: &[f64],
        _new_x: bool,
        obj_factor: f64,
        lambda: &[f64],
        vals: &mut [f64],
    ) -> bool {
        self.0.hessian_values(obj_factor, lambda, vals);
        true
    }
}

/// What the per-iteration callback watches during one solve: the
/// [`GiveUp`] rule, if any, and the iterations of the solve and of its
/// restoration phase together (ripopt runs restoration as an inner solve of
/// up to 500 iterations per entry, not counted against `max_iter`).
struct Watch {
    rule: Option<super::nlp::GiveUp>,
    /// Smallest primal infeasibility of a regular iteration so far.
    best: f64,
    /// Iteration and best infeasibility when the rule stopped the solve.
    gave_up_at: Option<(usize, f64)>,
    /// Iterations so far, regular and restoration alike, and the most allowed.
    work: (usize, usize),
}

/// Restoration iterations a solve may add to its own `max_iter`, as a
/// multiple of it. In heavy-box's ADMM knot NLPs (limit 200) every solve
/// but one stayed within 1 026 iterations in all; that one ran 1 787
/// restoration iterations into the 30 s wall-clock limit, so its plan
/// depended on the machine.
const RESTORATION_WORK: usize = 4;

/// Removes this thread's ripopt callback when dropped.
struct ClearCallback;

impl Drop for ClearCallback {
    fn drop(&mut self) {
        ripopt::intermediate::set_intermediate_callback(None);
    }
}

/// ripopt's per-iteration callback: returns 0 (stop) once the [`Watch`] at
/// `user_data` says so, else 1.
unsafe extern "C" fn watch_iteration(
    alg_mod: std::os::raw::c_int,
    iteration: std::os::raw::c_int,
    _objective: f64,
    inf_pr: f64,
    _inf_du: f64,
    _mu: f64,
    _d_norm: f64,
    _regularization: f64,
    _alpha_du: f64,
    _alpha_pr: f64,
    _ls_trials: std::os::raw::c_int,
    user_data: *mut std::os::raw::c_void,
) -> std::os::raw::c_int {
    // SAFETY: set by `Ripopt::solve` to its live `Watch`, used by no one
    // else while the solve runs.
    let w = unsafe { &mut *(user_data as *mut Watch) };
    // alg_mod 1 would be the restoration phase, whose infeasibility is its
    // own; ripopt's restoration is an inner solve that reports alg_mod 0,
    // so the give-up rule is for solves without restoration (polish's).
    if alg_mod == 0 && inf_pr.is_finite() {
        w.best = w.best.min(inf_pr);
    }
    w.work.0 += 1;
    if w.work.0 > w.work.1 {
        return 0;
    }
    let iteration = iteration.max(0) as usize;
    if let Some(rule) = w.rule {
        if iteration >= rule.after_iterations && w.best > rule.above {
            w.gave_up_at = Some((iteration, w.best));
            return 0;
        }
    }
    1
}

impl NlpBackend for Ripopt {
    fn name(&self) -> &'static str {
        "ripopt"
    }

    fn solve(&self, problem: &CompiledNlp, s: &NlpSettings) -> NlpSolution {
        let clock = std::time::Instant::now();
        if problem.num_variables() == 0 {
            return NlpSolution {
                status: NlpStatus::Optimal,
                x: problem.base.clone(),
                objective: problem.objective.constant,
                iterations: 0,
                seconds: 0.0,
            };
        }
        let mut options = ripopt::SolverOptions {
            tol: s.tolerance,
            constr_viol_tol: s.constraint_tolerance,
            max_iter: s.max_iterations,
            max_wall_time: s.time_limit,
            disable_nlp_restoration: !s.restoration,
            print_level: if s.log || std::env::var("LIMMS_NLP_LOG").is_ok() {
                5
            } else {
                0
            },
            ..ripopt::SolverOptions::default()
        };
        // A warm start keeps the barrier small and the start where it is
        // (ripopt's defaults, μ₀ = 0.1 and bound push 1e-2, recentre it first).
        if s.warm_start {
            options.mu_init = 1e-6;
            options.bound_push = 1e-8;
            options.bound_frac = 1e-8;
            options.slack_bound_push = 1e-8;
            options.slack_bound_frac = 1e-8;
        }

        // A solve ends on work, not on the clock: its iterations and its
        // restoration's together are bounded ([`RESTORATION_WORK`]).
        let mut watch = Watch {
            rule: s.give_up,
            best: f64::INFINITY,
            gave_up_at: None,
            work: (0, (1 + RESTORATION_WORK) * s.max_iterations),
        };
        // SAFETY: the callback gets a pointer to `watch`, which outlives the
        // solve: `_clear` (declared after it, so dropped first) removes the
        // callback when this function returns or unwinds. ripopt calls it
        // only from this thread (the callback is thread-local) during
        // `ripopt::solve`.
        let _clear = ClearCallback;
        let data = &mut watch as *mut Watch as *mut std::os::raw::c_void;
        ripopt::intermediate::set_intermediate_callback(Some((
            watch_iteration as ripopt::c_api::IntermediateCb,
            data,
        )));
        let r = ripopt::solve(&Problem(problem), &options);
        use ripopt::SolveStatus as S;
        let status = match r.status {
            S::Optimal => NlpStatus::Optimal,
            S::Acceptable => NlpStatus::Acceptable,
            S::Infeasible | S::LocalInfeasibility => NlpStatus::Infeasible,
            S::MaxIterations => NlpStatus::IterationLimit,
            S::MaxTimeExceeded => NlpStatus::TimeLimit,
            S::UserRequestedStop => match watch.gave_up_at {
                Some((iteration, best)) => NlpStatus::Failed(format!(
                    "gave up at iteration {iteration}: primal infeasibility never below {best:.2e}"
                )),
                None if watch.work.0 > watch.work.1 => NlpStatus::IterationLimit,
                None => NlpStatus::Failed("UserRequestedStop".into()),
            },
            other => NlpStatus::Failed(format!("{other:?}")),
        };
        let x_free = if r.x.iter().all(|v| v.is_finite()) && r.x.len() == problem.num_variables() {
            r.x
        } else {
            problem.initial.clone()
        };
        NlpSolution {
            status,
            objective: problem.objective.eval(&x_free),
            x: problem.expand(&x_free),
            iterations: r.iterations,
            seconds: clock.elapsed().as_secs_f64(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::{Expr, GiveUp, NlpModel};

    /// min (x − 2)² + (y + 1)² over x ∈ [0, 1], x·y ≥ −0.8: the bound x ≤ 1
    /// is active at the solution (1, −0.8), started from `start`.
    fn problem(start: [f64; 2]) -> CompiledNlp {
        let mut m = NlpModel::default();
        let x = m.var(0.0, 1.0, start[0]);
        let y = m.var(-5.0, 5.0, start[1]);
        m.ge(Expr::product(x, y, 1.0) + 0.8, 0);
        m.minimize(Expr::product(x, x, 1.0) - 4.0 * x + Expr::product(y, y, 1.0) + 2.0 * y + 5.0);
        CompiledNlp::new(&m)
    }

    #[test]
    fn warm_start_from_a_solution_stays_there_in_fewer_iterations() {
        let cold = NlpSettings::default();
        let first = Ripopt.solve(&problem([0.5, 0.0]), &cold);
        assert_eq!(first.status, NlpStatus::Optimal);
        assert!((first.x[0] - 1.0).abs() < 1e-7 && (first.x[1] + 0.8).abs() < 1e-7);
        let at = [first.x[0], first.x[1]];
        let again_cold = Ripopt.solve(&problem(at), &cold);
        let warm = NlpSettings {
            warm_start: true,
            ..NlpSettings::default()
        };
        let again_warm = Ripopt.solve(&problem(at), &warm);
        assert_eq!(again_warm.status, NlpStatus::Optimal);
        for i in 0..2 {
            assert!((again_warm.x[i] - at[i]).abs() < 1e-7, "{:?}", again_warm.x);
        }
        assert!(
            again_warm.iterations < again_cold.iterations,
            "warm {} vs cold {} iterations from the solution",
            again_warm.iterations,
            again_cold.iterations
        );
    }

    /// x² + y² ≤ 1 and x + y ≥ 3 cannot both hold.
    fn infeasible() -> CompiledNlp {
        let mut m = NlpModel::default();
        let x = m.var(-5.0, 5.0, 0.0);
        let y = m.var(-5.0, 5.0, 0.0);
        m.le(Expr::product(x, x, 1.0) + Expr::product(y, y, 1.0) - 1.0, 0);
        m.ge(Expr::from(x) + y - 3.0, 0);
        m.minimize(Expr::from(x));
        CompiledNlp::new(&m)
    }

    /// The infeasible problem sends ripopt into restoration again and again:
    /// counted with its restoration iterations the solve reaches its work
    /// limit, 5 × 500, after 291 of its own iterations (without the bound it
    /// runs all 499 it may, plus every restoration).
    #[test]
    fn restoration_iterations_count_toward_the_solve_s_work_limit() {
        let settings = NlpSettings {
            max_iterations: 500,
            ..NlpSettings::default()
        };
        let sol = Ripopt.solve(&infeasible(), &settings);
        assert_eq!(sol.status, NlpStatus::IterationLimit);
        assert!(sol.iterations < 400, "{} iterations", sol.iterations);
    }

    #[test]
    fn give_up_stops_a_solve_that_stays_infeasible_and_spares_one_that_converges() {
        let rule = NlpSettings {
            restoration: false,
            give_up: Some(GiveUp {
                after_iterations: 5,
                above: 1e-3,
            }),
            ..NlpSettings::default()
        };
        let stopped = Ripopt.solve(&infeasible(), &rule);
        match &stopped.status {
            NlpStatus::Failed(why) => assert!(why.starts_with("gave up at iteration 5"), "{why}"),
            other => panic!("expected the rule to stop the solve, got {other:?}"),
        }
        assert!(stopped.iterations <= 6, "{} iterations", stopped.iterations);
        // A solve that gets feasible in time is not touched.
        let converged = Ripopt.solve(&problem([0.5, 0.0]), &rule);
        assert_eq!(converged.status, NlpStatus::Optimal);
        // And the rule is cleared after each solve: the next one without it
        // runs past iteration 5.
        let free = NlpSettings {
            restoration: false,
            ..NlpSettings::default()
        };
        let unruled = Ripopt.solve(&infeasible(), &free);
        assert!(
            unruled.iterations > 6,
            "{:?} after {} iterations",
            unruled.status,
            unruled.iterations
        );
    }
}
