//! Relax-and-fix: a first feasible point of a time-indexed MIP, window by
//! window; and fix-and-optimize, which improves such a point the same way.
//!
//! The integer columns are split into stages (here: knots). Window `w` keeps
//! the integers of its stages integral, fixes those of earlier windows to the
//! values found before, and relaxes those of later windows to their bounds.
//! Each window is a much smaller integer problem than the whole, and the last
//! window's point satisfies every row of the original model, so it is a valid
//! MIP start. The relaxation of the later stages only looks ahead
//! approximately: when a window is infeasible, the previous fixings are undone
//! and the window is merged with the one before (down to the whole model).

use super::expr::Var;
use super::mip::{MipBackend, MipModel, MipSettings, MipStatus};

/// What a relax-and-fix run did.
#[derive(Debug, Clone)]
pub struct RelaxFixOutcome {
    /// A point feasible for the original model, when one was found.
    pub values: Option<Vec<f64>>,
    /// Status of the last solve.
    pub status: MipStatus,
    /// Window solves made.
    pub solves: usize,
    /// Wall-clock seconds over all solves.
    pub seconds: f64,
}

impl RelaxFixOutcome {
    /// Solves one window (the time limit applies to each window: a safety
    /// net, since each window ends on its own work limits) and records the
    /// solve.
    fn solve_window(
        &mut self,
        backend: &dyn MipBackend,
        m: &MipModel,
        start: Option<&[f64]>,
        settings: &MipSettings,
    ) -> super::mip::MipSolution {
        let sol = backend.solve(m, start, settings);
        self.solves += 1;
        self.seconds += sol.seconds;
        self.status = sol.status.clone();
        sol
    }
}

/// Runs relax-and-fix over `stages` (integer columns per stage, in order),
/// `window` stages at a time. Columns of `model` that are integer but in no
/// stage stay integer in every window. `settings` apply to each window solve
/// (the time limit too: a run ends on work, not on a shared clock, so a busy
/// machine does not change its outcome).
pub fn relax_and_fix(
    model: &MipModel,
    stages: &[Vec<Var>],
    window: usize,
    backend: &dyn MipBackend,
    settings: &MipSettings,
    stop: &std::sync::atomic::AtomicBool,
) -> RelaxFixOutcome {
    let window = window.max(1);
    let mut out = RelaxFixOutcome {
        values: None,
        status: MipStatus::Other("no window solved".into()),
        solves: 0,
        seconds: 0.0,
    };
    // Window boundaries as stage indices: [bounds[i], bounds[i+1]).
    let mut bounds: Vec<usize> = (0..stages.len()).step_by(window).collect();
    bounds.push(stages.len());
    // fixed[i]: the point found for window i (its stages' integers are then
    // fixed in later windows).
    let mut fixed: Vec<Vec<f64>> = Vec::new();
    let mut i = 0;
    while i + 1 < bounds.len() {
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            out.status = MipStatus::Interrupted;
            return out;
        }
        let mut m = model.clone();
        let previous = fixed.last();
        for (s, vars) in stages.iter().enumerate() {
            for &v in vars {
                if s < bounds[i] {
                    let x = previous.expect("earlier windows were solved")[v.index()].round();
                    m.fix(v, x);
                } else if s >= bounds[i + 1] {
                    m.columns[v.index()].integer = false;
                }
            }
        }
        let sol = out.solve_window(backend, &m, None, settings);
        match sol.values {
            Some(x) => {
                fixed.push(x);
                i += 1;
            }
            None if matches!(
                sol.status,
                MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded
            ) && i > 0 =>
            {
                // Undo the last fixing: merge window i into window i − 1.
                bounds.remove(i);
                fixed.pop();
                i -= 1;
            }
            None => return out,
        }
    }
    out.values = fixed.pop();
    out
}

/// Fix-and-optimize: improves the feasible point `start` window by window.
/// Window `w` frees the integers of its `window` stages, fixes every other
/// staged integer at its value in the current point, and solves from that
/// point; an improved solution becomes the current point. Each window is a
/// small MIP that ends on its node limit or gap rather than on the clock, so
/// the result does not depend on the machine's speed (unlike a node-limited
/// search of the whole model, whose root alone can outlast the time limit).
/// `settings` apply to each window solve, the time limit too.
pub fn fix_and_optimize(
    model: &MipModel,
    stages: &[Vec<Var>],
    window: usize,
    backend: &dyn MipBackend,
    settings: &MipSettings,
    start: &[f64],
    stop: &std::sync::atomic::AtomicBool,
) -> RelaxFixOutcome {
    let window = window.max(1);
    let mut current = start.to_vec();
    let mut objective = model.objective_value(&current);
    let mut out = RelaxFixOutcome {
        values: None,
        status: MipStatus::Other("no window solved".into()),
        solves: 0,
        seconds: 0.0,
    };
    for first in (0..stages.len()).step_by(window) {
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            out.status = MipStatus::Interrupted;
            break;
        }
        let mut m = model.clone();
        for (s, vars) in stages.iter().enumerate() {
            if (first..first + window).contains(&s) {
                continue;
            }
            for &v in vars {
                m.fix(v, current[v.index()].round());
            }
        }
        let sol = out.solve_window(backend, &m, Some(&current), settings);
        if let Some(x) = sol.values {
            if sol.objective < objective {
                objective = sol.objective;
                current = x;
            }
        }
    }
    out.values = Some(current);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::{highs::Highs, Expr};

    /// A chain x_t ∈ {0,1}, Σ x_t = 2, x_t + x_{t+1} ≤ 1, last one forced to 1:
    /// the relaxation of later stages lets early windows choose badly only
    /// if the look-ahead is wrong; any point returned must be feasible.
    #[test]
    fn finds_a_feasible_point_of_a_staged_model() {
        let mut m = MipModel::default();
        let xs: Vec<Var> = (0..6).map(|_| m.binary()).collect();
        m.eq(Expr::sum(xs.iter().map(|&v| (v, 1.0))) - 2.0);
        for w in xs.windows(2) {
            m.le(Expr::from(w[0]) + w[1] - 1.0);
        }
        m.eq(Expr::from(xs[5]) - 1.0);
        for (t, &v) in xs.iter().enumerate() {
            m.columns[v.index()].objective = -(t as f64);
        }
        let stages: Vec<Vec<Var>> = xs.iter().map(|&v| vec![v]).collect();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let out = relax_and_fix(&m, &stages, 2, &Highs, &MipSettings::default(), &stop);
        let x = out.values.expect("a point");
        assert!(m.max_violation(&x) < 1e-9);
        for &v in &xs {
            let value = x[v.index()];
            assert!((value - value.round()).abs() < 1e-9, "integral: {value}");
        }
        assert_eq!(out.solves, 3);
    }

    /// x0 + 2·x1 = 2, minimise −x0: with x1 relaxed the first window picks
    /// x0 = 1 (x1 = ½), which no integral x1 completes; the second window is
    /// infeasible, the windows merge and the one solution x = (0, 1) is found.
    #[test]
    fn merges_windows_when_a_fixing_is_a_dead_end() {
        let mut m = MipModel::default();
        let (a, b) = (m.binary(), m.binary());
        m.eq(Expr::from(a) + 2.0 * b - 2.0);
        m.columns[a.index()].objective = -1.0;
        let stop = std::sync::atomic::AtomicBool::new(false);
        let out = relax_and_fix(
            &m,
            &[vec![a], vec![b]],
            1,
            &Highs,
            &MipSettings::default(),
            &stop,
        );
        let x = out.values.expect("a point");
        assert_eq!((x[a.index()].round(), x[b.index()].round()), (0.0, 1.0));
        assert_eq!(out.solves, 3, "window 0, window 1 (infeasible), merged");
    }

    /// Fix-and-optimize improves a feasible start window by window to the
    /// optimum of a separable model (each stage's best value independent).
    #[test]
    fn fix_and_optimize_improves_each_window() {
        let mut m = MipModel::default();
        let xs: Vec<Var> = (0..6).map(|_| m.binary()).collect();
        // At most one of each pair x_{2k}, x_{2k+1}; the odd ones pay more.
        for k in 0..3 {
            m.le(Expr::from(xs[2 * k]) + xs[2 * k + 1] - 1.0);
            m.columns[xs[2 * k].index()].objective = -1.0;
            m.columns[xs[2 * k + 1].index()].objective = -2.0;
        }
        let start = vec![1.0, 0.0, 1.0, 0.0, 1.0, 0.0];
        let stages: Vec<Vec<Var>> = xs.iter().map(|&v| vec![v]).collect();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let out = fix_and_optimize(
            &m,
            &stages,
            2,
            &Highs,
            &MipSettings::default(),
            &start,
            &stop,
        );
        let x = out.values.expect("the start at least");
        assert!(m.max_violation(&x) < 1e-9);
        assert_eq!(
            x.iter().map(|v| v.round()).collect::<Vec<_>>(),
            [0.0, 1.0, 0.0, 1.0, 0.0, 1.0]
        );
        assert_eq!(out.solves, 3);
    }

    /// HiGHS on a machine so busy that every solve takes 90 % of its time
    /// limit; records the limit each solve was given.
    struct BusyMachine(std::sync::Mutex<Vec<f64>>);

    impl MipBackend for BusyMachine {
        fn name(&self) -> &'static str {
            "busy"
        }
        fn solve(
            &self,
            model: &MipModel,
            start: Option<&[f64]>,
            settings: &MipSettings,
        ) -> super::super::mip::MipSolution {
            self.0.lock().unwrap().push(settings.time_limit);
            let mut sol = Highs.solve(model, start, settings);
            sol.seconds = 0.9 * settings.time_limit;
            sol
        }
    }

    /// The time limit applies to each window: a slow machine does not cut
    /// later windows short (a shared budget would give the second window
    /// 10 % of it and stop before the third), so the outcome is the same.
    #[test]
    fn every_window_gets_the_whole_time_limit() {
        let mut m = MipModel::default();
        let xs: Vec<Var> = (0..6).map(|_| m.binary()).collect();
        for k in 0..3 {
            m.le(Expr::from(xs[2 * k]) + xs[2 * k + 1] - 1.0);
            m.columns[xs[2 * k].index()].objective = -1.0;
            m.columns[xs[2 * k + 1].index()].objective = -2.0;
        }
        let stages: Vec<Vec<Var>> = xs.iter().map(|&v| vec![v]).collect();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let settings = MipSettings::default();
        let busy = BusyMachine(std::sync::Mutex::new(Vec::new()));
        let first = relax_and_fix(&m, &stages, 2, &busy, &settings, &stop);
        let x = first.values.expect("a point");
        assert_eq!(first.solves, 3);
        let start = vec![1.0, 0.0, 1.0, 0.0, 1.0, 0.0];
        let improved = fix_and_optimize(&m, &stages, 2, &busy, &settings, &start, &stop);
        assert_eq!(improved.solves, 3);
        assert_eq!(
            improved.values.expect("the start at least"),
            x.iter().map(|v| v.round()).collect::<Vec<_>>()
        );
        let limits = busy.0.lock().unwrap();
        assert_eq!(limits.len(), 6);
        assert!(
            limits.iter().all(|&l| l == settings.time_limit),
            "time limits given: {limits:?}"
        );
    }

    /// An infeasible model is reported infeasible, not as a point.
    #[test]
    fn reports_an_infeasible_model() {
        let mut m = MipModel::default();
        let xs: Vec<Var> = (0..4).map(|_| m.binary()).collect();
        m.eq(Expr::sum(xs.iter().map(|&v| (v, 1.0))) - 5.0);
        let stages: Vec<Vec<Var>> = xs.iter().map(|&v| vec![v]).collect();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let out = relax_and_fix(&m, &stages, 1, &Highs, &MipSettings::default(), &stop);
        assert!(out.values.is_none());
        assert!(matches!(
            out.status,
            MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded
        ));
    }
}
