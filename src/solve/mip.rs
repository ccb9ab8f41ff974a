//! A mixed-integer linear model and the backend trait every MIP solver
//! adapter implements.

use super::expr::{Expr, Var};

/// Bounds and type of one MIP column.
#[derive(Debug, Clone, PartialEq)]
pub struct MipColumn {
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Integer (binary when bounds are 0..1).
    pub integer: bool,
    /// Objective coefficient.
    pub objective: f64,
}

/// One row lower ≤ Σ aᵢ·xᵢ ≤ upper.
#[derive(Debug, Clone, PartialEq)]
pub struct MipRow {
    /// Sparse coefficients, sorted by variable, no duplicates.
    pub terms: Vec<(Var, f64)>,
    /// Lower bound (may be −∞).
    pub lower: f64,
    /// Upper bound (may be +∞).
    pub upper: f64,
}

/// A minimisation MILP.
#[derive(Debug, Clone, Default)]
pub struct MipModel {
    /// Columns.
    pub columns: Vec<MipColumn>,
    /// Rows.
    pub rows: Vec<MipRow>,
    /// Constant added to the objective.
    pub objective_constant: f64,
}

impl MipModel {
    /// A new continuous variable.
    pub fn continuous(&mut self, lower: f64, upper: f64) -> Var {
        self.column(lower, upper, false)
    }

    /// A new binary variable.
    pub fn binary(&mut self) -> Var {
        self.column(0.0, 1.0, true)
    }

    fn column(&mut self, lower: f64, upper: f64, integer: bool) -> Var {
        self.columns.push(MipColumn {
            lower,
            upper,
            integer,
            objective: 0.0,
        });
        Var(self.columns.len() as u32 - 1)
    }

    /// lower ≤ e ≤ upper (the constant of `e` moves to the bounds).
    pub fn range(&mut self, e: Expr, lower: f64, upper: f64) {
        assert!(e.is_linear(), "MIP rows must be linear");
        let e = e.simplified();
        if e.linear.is_empty() {
            debug_assert!(
                e.constant >= lower - 1e-9 && e.constant <= upper + 1e-9,
                "constant row violated"
            );
            return;
        }
        self.rows.push(MipRow {
            terms: e.linear,
            lower: lower - e.constant,
            upper: upper - e.constant,
        });
    }

    /// e ≤ 0.
    pub fn le(&mut self, e: Expr) {
        self.range(e, f64::NEG_INFINITY, 0.0);
    }

    /// e ≥ 0.
    pub fn ge(&mut self, e: Expr) {
        self.range(e, 0.0, f64::INFINITY);
    }

    /// e = 0.
    pub fn eq(&mut self, e: Expr) {
        self.range(e, 0.0, 0.0);
    }

    /// Adds `e` to the objective.
    pub fn minimize(&mut self, e: Expr) {
        assert!(e.is_linear(), "MIP objective must be linear");
        self.objective_constant += e.constant;
        for (v, a) in e.linear {
            self.columns[v.index()].objective += a;
        }
    }

    /// Fixes every integer column to its (rounded) value in `x`: with the
    /// modes held the rest is an LP.
    pub fn fix_integers(&mut self, x: &[f64]) {
        for j in 0..self.columns.len() {
            if self.columns[j].integer {
                self.fix(Var(j as u32), x[j].round());
            }
        }
    }

    /// Fixes a variable to a value (lower = upper).
    pub fn fix(&mut self, v: Var, value: f64) {
        let c = &mut self.columns[v.index()];
        c.lower = value;
        c.upper = value;
    }

    /// Number of integer columns.
    pub fn integer_count(&self) -> usize {
        self.columns.iter().filter(|c| c.integer).count()
    }

    /// Objective value at `x`.
    pub fn objective_value(&self, x: &[f64]) -> f64 {
        self.objective_constant
            + self
                .columns
                .iter()
                .zip(x)
                .map(|(c, v)| c.objective * v)
                .sum::<f64>()
    }

    /// Largest violation of bounds, rows and integrality at `x`.
    pub fn max_violation(&self, x: &[f64]) -> f64 {
        let mut worst: f64 = 0.0;
        for (c, &v) in self.columns.iter().zip(x) {
            worst = worst.max(c.lower - v).max(v - c.upper);
            if c.integer {
                worst = worst.max((v - v.round()).abs());
            }
        }
        for r in &self.rows {
            let a: f64 = r.terms.iter().map(|&(v, c)| c * x[v.index()]).sum();
            worst = worst.max(r.lower - a).max(a - r.upper);
        }
        worst
    }

    /// Writes the model in free MPS format (for trying other solvers).
    pub fn to_mps(&self) -> String {
        use std::fmt::Write;
        let mut s = String::from("NAME limms\nROWS\n N obj\n");
        for (i, r) in self.rows.iter().enumerate() {
            let kind = match (r.lower.is_finite(), r.upper.is_finite()) {
                (true, true) if r.lower == r.upper => "E",
                (_, true) => "L",
                (true, false) => "G",
                (false, false) => "N",
            };
            let _ = writeln!(s, " {kind} r{i}");
        }
        let mut by_col: Vec<Vec<(usize, f64)>> = vec![Vec::new(); self.columns.len()];
        for (i, r) in self.rows.iter().enumerate() {
            for &(v, a) in &r.terms {
                by_col[v.index()].push((i, a));
            }
        }
        s.push_str("COLUMNS\n");
        let mut in_int = false;
        for (j, c) in self.columns.iter().enumerate() {
            if c.integer != in_int {
                let which = if c.integer { "INTORG" } else { "INTEND" };
                let _ = writeln!(s, " M{j} 'MARKER' '{which}'");
                in_int = c.integer;
            }
            if c.objective != 0.0 || by_col[j].is_empty() {
                let _ = writeln!(s, " x{j} obj {}", c.objective);
            }
            for &(i, a) in &by_col[j] {
                let _ = writeln!(s, " x{j} r{i} {a}");
            }
        }
        if in_int {
            s.push_str(" Mend 'MARKER' 'INTEND'\n");
        }
        s.push_str("RHS\n");
        for (i, r) in self.rows.iter().enumerate() {
            let rhs = if r.upper.is_finite() {
                r.upper
            } else {
                r.lower
            };
            if rhs.is_finite() && rhs != 0.0 {
                let _ = writeln!(s, " rhs r{i} {rhs}");
            }
        }
        s.push_str("RANGES\n");
        for (i, r) in self.rows.iter().enumerate() {
            if r.lower.is_finite() && r.upper.is_finite() && r.lower != r.upper {
                let _ = writeln!(s, " rng r{i} {}", r.upper - r.lower);
            }
        }
        s.push_str("BOUNDS\n");
        for (j, c) in self.columns.iter().enumerate() {
            if c.lower == c.upper {
                let _ = writeln!(s, " FX bnd x{j} {}", c.lower);
                continue;
            }
            if c.lower.is_finite() {
                let _ = writeln!(s, " LO bnd x{j} {}", c.lower);
            } else {
                let _ = writeln!(s, " MI bnd x{j}");
            }
            if c.upper.is_finite() {
                let _ = writeln!(s, " UP bnd x{j} {}", c.upper);
            }
        }
        s.push_str("ENDATA\n");
        s
    }
}

/// How a MIP solve ended. Every backend reason keeps its own variant.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MipStatus {
    /// Proven optimal within the relative gap.
    Optimal,
    /// Time limit reached with a feasible solution.
    TimeLimitFeasible,
    /// Time limit reached without any feasible solution.
    TimeLimitNoSolution,
    /// Node / iteration / solution limit reached with a feasible solution.
    WorkLimitFeasible,
    /// Node / iteration / solution limit reached without a solution.
    WorkLimitNoSolution,
    /// Proven infeasible.
    Infeasible,
    /// Unbounded relaxation.
    Unbounded,
    /// Presolve proved the model infeasible or unbounded without telling which.
    InfeasibleOrUnbounded,
    /// Interrupted by the user.
    Interrupted,
    /// Any other solver status, with the solver's own text.
    Other(String),
}

impl MipStatus {
    /// Whether the solve returned a usable (feasible) point.
    pub fn has_solution(&self) -> bool {
        matches!(
            self,
            MipStatus::Optimal | MipStatus::TimeLimitFeasible | MipStatus::WorkLimitFeasible
        )
    }
}

impl std::fmt::Display for MipStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MipStatus::Other(s) => write!(f, "other({s})"),
            s => write!(
                f,
                "{}",
                serde_json::to_value(s)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default()
            ),
        }
    }
}

/// Settings of one MIP solve.
#[derive(Debug, Clone, PartialEq)]
pub struct MipSettings {
    /// Wall-clock limit, s (default 60). A safety net: runs that end on it
    /// are not reproducible, so the work limit below should end a solve first.
    pub time_limit: f64,
    /// Branch-and-bound node limit (default 100): the deterministic bound on
    /// the work of one solve; the incumbent is used when it is hit.
    pub node_limit: Option<usize>,
    /// Relative optimality gap at which to stop (default 1e-3).
    pub relative_gap: f64,
    /// Solver threads (default 1, for determinism).
    pub threads: usize,
    /// Stop after this many improving solutions (default none: run to the
    /// gap or the time limit).
    pub solution_limit: Option<usize>,
    /// Print the solver log.
    pub log: bool,
}

impl Default for MipSettings {
    fn default() -> Self {
        MipSettings {
            time_limit: 60.0,
            node_limit: Some(100),
            relative_gap: 1e-3,
            threads: 1,
            solution_limit: None,
            log: false,
        }
    }
}

/// Result of a MIP solve.
#[derive(Debug, Clone)]
pub struct MipSolution {
    /// How it ended.
    pub status: MipStatus,
    /// Column values when `status.has_solution()`.
    pub values: Option<Vec<f64>>,
    /// Objective value of `values`.
    pub objective: f64,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// A MIP solver.
pub trait MipBackend: Send + Sync {
    /// Short name (`cbc`, `highs`).
    fn name(&self) -> &'static str;
    /// Solves `model`, optionally starting from the feasible point `start`.
    fn solve(&self, model: &MipModel, start: Option<&[f64]>, settings: &MipSettings)
        -> MipSolution;
}

/// Column-compressed matrix of a model: (starts, row indices, values).
pub fn column_major(model: &MipModel) -> (Vec<i32>, Vec<i32>, Vec<f64>) {
    let mut counts = vec![0usize; model.columns.len()];
    for r in &model.rows {
        for &(v, _) in &r.terms {
            counts[v.index()] += 1;
        }
    }
    let mut starts = vec![0i32; model.columns.len() + 1];
    for j in 0..model.columns.len() {
        starts[j + 1] = starts[j] + counts[j] as i32;
    }
    let nnz = starts[model.columns.len()] as usize;
    let mut index = vec![0i32; nnz];
    let mut value = vec![0f64; nnz];
    let mut fill: Vec<usize> = starts[..model.columns.len()]
        .iter()
        .map(|&s| s as usize)
        .collect();
    for (i, r) in model.rows.iter().enumerate() {
        for &(v, a) in &r.terms {
            let k = fill[v.index()];
            index[k] = i as i32;
            value[k] = a;
            fill[v.index()] += 1;
        }
    }
    (starts, index, value)
}
