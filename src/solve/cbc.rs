//! CBC (COIN-OR branch and cut) adapter, built from source by `cbc-src`.

use coin_cbc::raw::{Model, SecondaryStatus, Status};

use super::mip::{column_major, MipBackend, MipModel, MipSettings, MipSolution, MipStatus};

/// The CBC backend.
#[derive(Debug, Clone, Copy, Default)]
pub struct Cbc;

impl MipBackend for Cbc {
    fn name(&self) -> &'static str {
        "cbc"
    }

    fn solve(&self, model: &MipModel, start: Option<&[f64]>, s: &MipSettings) -> MipSolution {
        let clock = std::time::Instant::now();
        let mut m = Model::new();
        let (starts, index, value) = column_major(model);
        let lower: Vec<f64> = model.columns.iter().map(|c| c.lower).collect();
        let upper: Vec<f64> = model.columns.iter().map(|c| c.upper).collect();
        let obj: Vec<f64> = model.columns.iter().map(|c| c.objective).collect();
        let row_lower: Vec<f64> = model.rows.iter().map(|r| r.lower).collect();
        let row_upper: Vec<f64> = model.rows.iter().map(|r| r.upper).collect();
        m.load_problem(
            model.columns.len(),
            model.rows.len(),
            &starts,
            &index,
            &value,
            Some(&lower),
            Some(&upper),
            Some(&obj),
            Some(&row_lower),
            Some(&row_upper),
        );
        for (j, c) in model.columns.iter().enumerate() {
            if c.integer {
                m.set_integer(j);
            }
        }
        let param = |m: &mut Model, k: &str, v: String| {
            let k = std::ffi::CString::new(k).expect("no NUL");
            let v = std::ffi::CString::new(v).expect("no NUL");
            m.set_parameter(&k, &v);
        };
        param(&mut m, "seconds", format!("{}", s.time_limit.max(0.01)));
        param(&mut m, "ratioGap", format!("{}", s.relative_gap));
        if let Some(n) = s.node_limit {
            param(&mut m, "maxNodes", format!("{}", n.max(1)));
        }
        if let Some(n) = s.solution_limit {
            param(&mut m, "maxSolutions", format!("{}", n.max(1)));
        }
        if s.threads > 1 {
            param(&mut m, "threads", format!("{}", s.threads));
        }
        param(&mut m, "log", if s.log { "1".into() } else { "0".into() });
        if !s.log {
            m.set_log_level(0);
        }
        if let Some(x) = start {
            m.set_initial_solution(x);
        }
        m.solve();
        let values = m.col_solution().to_vec();
        let feasible = model.max_violation(&values) <= 1e-6;
        let status = match (m.status(), m.secondary_status()) {
            (_, _) if m.is_proven_optimal() => MipStatus::Optimal,
            (_, _) if m.is_proven_infeasible() => MipStatus::Infeasible,
            (_, SecondaryStatus::LinearRelaxationInfeasible) => MipStatus::Infeasible,
            (_, SecondaryStatus::LinearRelaxationUnbounded) => MipStatus::Unbounded,
            (_, _) if m.is_continuous_unbounded() => MipStatus::Unbounded,
            (_, SecondaryStatus::StoppedOnTime) => {
                if feasible {
                    MipStatus::TimeLimitFeasible
                } else {
                    MipStatus::TimeLimitNoSolution
                }
            }
            (_, SecondaryStatus::StoppedOnGap) if feasible => MipStatus::Optimal,
            (_, SecondaryStatus::StoppedOnNodes)
            | (_, SecondaryStatus::StoppedOnIterationLimit)
            | (_, SecondaryStatus::StoppedOnSolutions)
            | (_, SecondaryStatus::StoppedOnGap) => {
                if feasible {
                    MipStatus::WorkLimitFeasible
                } else {
                    MipStatus::WorkLimitNoSolution
                }
            }
            (Status::UserEvent, _) | (_, SecondaryStatus::StoppedOnUserEvent) => {
                MipStatus::Interrupted
            }
            (st, sec) => MipStatus::Other(format!("{st:?}/{sec:?}")),
        };
        let values = status.has_solution().then_some(values);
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
