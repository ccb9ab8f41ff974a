//! HiGHS adapter (through the `highs` crate on the vendored, cmake-free
//! `highs-sys` under `vendor/highs-sys`).

use highs::{ColProblem, HighsModelStatus, HighsSolutionStatus, Row, Sense};

use super::mip::{MipBackend, MipModel, MipSettings, MipSolution, MipStatus};

/// The HiGHS backend.
#[derive(Debug, Clone, Copy, Default)]
pub struct Highs;

impl MipBackend for Highs {
    fn name(&self) -> &'static str {
        "highs"
    }

    fn solve(&self, model: &MipModel, start: Option<&[f64]>, s: &MipSettings) -> MipSolution {
        let clock = std::time::Instant::now();
        let mut p = ColProblem::default();
        let rows: Vec<Row> = model
            .rows
            .iter()
            .map(|r| p.add_row(r.lower..=r.upper))
            .collect();
        let mut by_col: Vec<Vec<(Row, f64)>> = vec![Vec::new(); model.columns.len()];
        for (i, r) in model.rows.iter().enumerate() {
            for &(v, a) in &r.terms {
                by_col[v.index()].push((rows[i], a));
            }
        }
        for (c, factors) in model.columns.iter().zip(by_col) {
            p.add_column_with_integrality(c.objective, c.lower..=c.upper, factors, c.integer);
        }
        let mut m = p.optimise(Sense::Minimise);
        m.set_option("output_flag", s.log);
        m.set_option("log_to_console", s.log);
        m.set_option("time_limit", s.time_limit.max(0.01));
        m.set_option("mip_rel_gap", s.relative_gap);
        m.set_option("threads", s.threads.max(1) as i32);
        m.set_option("random_seed", 0);
        if let Some(n) = s.node_limit {
            m.set_option("mip_max_nodes", n.clamp(1, i32::MAX as usize) as i32);
        }
        if let Some(n) = s.solution_limit {
            m.set_option(
                "mip_max_improving_sols",
                n.clamp(1, i32::MAX as usize) as i32,
            );
        }
        if let Some(x) = start {
            if m.try_set_solution(Some(x), None, None, None).is_err() {
                // A start of the wrong length is a bug in the caller; solve cold.
                debug_assert!(false, "MIP start has the wrong length");
            }
        }
        let solved = m.solve();
        let has_point = solved.primal_solution_status() == HighsSolutionStatus::Feasible;
        use HighsModelStatus as H;
        let status = match solved.status() {
            H::Optimal => MipStatus::Optimal,
            H::Infeasible => MipStatus::Infeasible,
            H::Unbounded => MipStatus::Unbounded,
            H::UnboundedOrInfeasible => MipStatus::InfeasibleOrUnbounded,
            H::ReachedTimeLimit if has_point => MipStatus::TimeLimitFeasible,
            H::ReachedTimeLimit => MipStatus::TimeLimitNoSolution,
            H::ReachedIterationLimit | H::ReachedSolutionLimit if has_point => {
                MipStatus::WorkLimitFeasible
            }
            H::ReachedIterationLimit | H::ReachedSolutionLimit => MipStatus::WorkLimitNoSolution,
            H::ReachedInterrupt => MipStatus::Interrupted,
            other => MipStatus::Other(format!("{other:?}")),
        };
        let values = if status.has_solution() {
            Some(solved.get_solution().columns().to_vec())
        } else {
            None
        };
        MipSolution {
            objective: values
                .as_ref()
                .map(|x| model.objective_value(x))
                .unwrap_or(f64::NAN),
            status,
            values,
            seconds: clock.elapsed().as_secs_f64(),
        }
    }
}
