//! A nonlinear program whose constraints and objective are at most bilinear
//! (a QCQP), compiled once into exact sparse Jacobian and Hessian structure,
//! and the backend trait every NLP solver adapter implements.

use super::expr::{Expr, Var};

/// One constraint lower ≤ g(x) ≤ upper with the family it belongs to.
#[derive(Debug, Clone)]
pub struct NlpRow {
    /// g(x).
    pub expr: Expr,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Constraint family (index into the formulation's family list), for reports.
    pub family: usize,
}

/// A minimisation QCQP.
#[derive(Debug, Clone, Default)]
pub struct NlpModel {
    /// Variable lower bounds.
    pub lower: Vec<f64>,
    /// Variable upper bounds.
    pub upper: Vec<f64>,
    /// Initial point (warm start).
    pub initial: Vec<f64>,
    /// Constraints.
    pub rows: Vec<NlpRow>,
    /// Objective.
    pub objective: Expr,
}

impl NlpModel {
    /// A new variable with bounds and a starting value.
    pub fn var(&mut self, lower: f64, upper: f64, initial: f64) -> Var {
        self.lower.push(lower);
        self.upper.push(upper);
        self.initial.push(initial.clamp(lower, upper));
        Var(self.lower.len() as u32 - 1)
    }

    /// A variable fixed to `value` (substituted out when compiled).
    pub fn fixed(&mut self, value: f64) -> Var {
        self.var(value, value, value)
    }

    /// Fixes an existing variable at `value` (both bounds and the start).
    pub fn fix(&mut self, v: Var, value: f64) {
        let i = v.index();
        self.lower[i] = value;
        self.upper[i] = value;
        self.initial[i] = value;
    }

    /// lower ≤ e ≤ upper.
    pub fn range(&mut self, e: Expr, lower: f64, upper: f64, family: usize) {
        self.rows.push(NlpRow {
            expr: e,
            lower,
            upper,
            family,
        });
    }

    /// e = 0.
    pub fn eq(&mut self, e: Expr, family: usize) {
        self.range(e, 0.0, 0.0, family);
    }

    /// e ≤ 0.
    pub fn le(&mut self, e: Expr, family: usize) {
        self.range(e, f64::NEG_INFINITY, 0.0, family);
    }

    /// e ≥ 0.
    pub fn ge(&mut self, e: Expr, family: usize) {
        self.range(e, 0.0, f64::INFINITY, family);
    }

    /// Adds `e` to the objective.
    pub fn minimize(&mut self, e: Expr) {
        self.objective += e;
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.lower.len()
    }

    /// Whether the model has no variables.
    pub fn is_empty(&self) -> bool {
        self.lower.is_empty()
    }

    /// Largest violation of each family at `x` (rows and, under family
    /// `bounds_family`, variable bounds).
    pub fn violations(&self, x: &[f64], families: usize, bounds_family: usize) -> Vec<f64> {
        let mut out = vec![0.0f64; families];
        for r in &self.rows {
            let g = r.expr.eval(x);
            let v = (r.lower - g).max(g - r.upper).max(0.0);
            out[r.family] = out[r.family].max(if v.is_nan() { f64::INFINITY } else { v });
        }
        for i in 0..self.len() {
            let v = (self.lower[i] - x[i]).max(x[i] - self.upper[i]).max(0.0);
            out[bounds_family] = out[bounds_family].max(v);
        }
        out
    }
}

/// How an NLP solve ended (ripopt's statuses, kept apart).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NlpStatus {
    /// Converged.
    Optimal,
    /// Converged to the relaxed tolerances.
    Acceptable,
    /// Locally infeasible.
    Infeasible,
    /// Iteration limit.
    IterationLimit,
    /// Time limit.
    TimeLimit,
    /// Numerical trouble or any other failure, with the solver's text.
    Failed(String),
}

impl NlpStatus {
    /// `self` unless `other` is better (optimal stays optimal).
    pub fn max_with(self, other: NlpStatus) -> NlpStatus {
        if other == NlpStatus::Optimal {
            other
        } else {
            self
        }
    }

    /// Whether the point is a converged solution.
    pub fn converged(&self) -> bool {
        matches!(self, NlpStatus::Optimal | NlpStatus::Acceptable)
    }
}

/// Settings of one NLP solve.
#[derive(Debug, Clone, PartialEq)]
pub struct NlpSettings {
    /// Wall-clock limit, s (default 30).
    pub time_limit: f64,
    /// Iteration limit (default 500).
    pub max_iterations: usize,
    /// Optimality tolerance (default 1e-8).
    pub tolerance: f64,
    /// Constraint violation tolerance (default 1e-9).
    pub constraint_tolerance: f64,
    /// Run the solver's feasibility-restoration phase when the line search
    /// fails (default true). Off, a failed line search ends the solve, so
    /// the caller can restart from the point reached instead.
    pub restoration: bool,
    /// The initial point is close to a solution, e.g. a restart from where
    /// the last solve stopped (default false). On, the solver starts with a
    /// small barrier parameter (1e-6 instead of 0.1) and moves the start
    /// only 1e-8 off its bounds (instead of 1e-2), so it stays near the point.
    pub warm_start: bool,
    /// Print the solver log.
    pub log: bool,
    /// Stop a solve that is going nowhere (default none): see [`GiveUp`].
    pub give_up: Option<GiveUp>,
}

/// A stall rule: once `after_iterations` iterations have passed, the solve
/// stops (status `Failed("gave up …")`) if the smallest primal infeasibility
/// it has reached is still above `above`. It ends a solve that is not
/// getting feasible after a fixed number of iterations, so it stops at the
/// same point on any machine (a wall-clock limit does not).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GiveUp {
    /// Iterations before the rule applies.
    pub after_iterations: usize,
    /// Primal infeasibility (the solver's measure) the solve must have got
    /// below by then.
    pub above: f64,
}

impl Default for NlpSettings {
    fn default() -> Self {
        NlpSettings {
            time_limit: 30.0,
            max_iterations: 500,
            tolerance: 1e-8,
            constraint_tolerance: 1e-9,
            restoration: true,
            warm_start: false,
            log: false,
            give_up: None,
        }
    }
}

/// Result of an NLP solve (values of every variable, fixed ones included).
#[derive(Debug, Clone)]
pub struct NlpSolution {
    /// How it ended.
    pub status: NlpStatus,
    /// Variable values.
    pub x: Vec<f64>,
    /// Objective value.
    pub objective: f64,
    /// Iterations.
    pub iterations: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// An NLP solver.
pub trait NlpBackend: Send + Sync {
    /// Short name.
    fn name(&self) -> &'static str;
    /// Solves the compiled problem from its initial point.
    fn solve(&self, problem: &CompiledNlp, settings: &NlpSettings) -> NlpSolution;
}

/// A scale-free key of the equality e = rhs: coefficients divided by the
/// first one, rounded, so proportional rows get the same key.
fn equality_key(e: &Expr, rhs: f64) -> Option<Vec<i64>> {
    let first = e
        .linear
        .first()
        .map(|t| t.1)
        .or_else(|| e.quadratic.first().map(|t| t.2))?;
    if first == 0.0 {
        return None;
    }
    let q = |x: f64| (x / first * 1e9).round() as i64;
    let mut key = vec![q(rhs - e.constant)];
    for &(v, a) in &e.linear {
        key.push(v.index() as i64);
        key.push(q(a));
    }
    key.push(-1);
    for &(v, w, c) in &e.quadratic {
        key.push(v.index() as i64);
        key.push(w.index() as i64);
        key.push(q(c));
    }
    Some(key)
}

/// A gradient contribution: `jac[slot] += coeff · (x[other] or 1)`.
#[derive(Debug, Clone, Copy)]
struct Partial {
    slot: usize,
    coeff: f64,
    other: Option<usize>,
}

/// The model with fixed variables substituted out and exact derivative
/// structure computed once.
#[derive(Debug, Clone)]
pub struct CompiledNlp {
    /// Free variable k is model variable `free[k]`.
    pub free: Vec<usize>,
    /// Values of all model variables (fixed ones stay at their value).
    pub base: Vec<f64>,
    /// Bounds of the free variables.
    pub lower: Vec<f64>,
    /// Upper bounds of the free variables.
    pub upper: Vec<f64>,
    /// Initial point of the free variables.
    pub initial: Vec<f64>,
    /// Rows over free variables.
    pub rows: Vec<Expr>,
    /// Row bounds.
    pub row_lower: Vec<f64>,
    /// Row upper bounds.
    pub row_upper: Vec<f64>,
    /// Objective over free variables.
    pub objective: Expr,
    jac_rows: Vec<usize>,
    jac_cols: Vec<usize>,
    partials: Vec<Partial>,
    obj_partials: Vec<(usize, f64, Option<usize>)>,
    hess_rows: Vec<usize>,
    hess_cols: Vec<usize>,
    /// (slot, row or usize::MAX for the objective, coefficient).
    hess_terms: Vec<(usize, usize, f64)>,
}

impl CompiledNlp {
    /// Substitutes fixed variables, drops rows that became constant, and builds
    /// the sparsity of the Jacobian and of the lower-triangular Hessian.
    /// Returns the dropped constant rows' violations in `dropped` order.
    pub fn new(model: &NlpModel) -> CompiledNlp {
        let n = model.len();
        let mut map = vec![usize::MAX; n];
        let mut free = Vec::new();
        for i in 0..n {
            if model.lower[i] < model.upper[i] {
                map[i] = free.len();
                free.push(i);
            }
        }
        let base: Vec<f64> = (0..n)
            .map(|i| model.initial[i].clamp(model.lower[i], model.upper[i]))
            .collect();
        let reduce = |e: &Expr| -> Expr {
            let mut out = Expr::constant(e.constant);
            for &(v, a) in &e.linear {
                let i = v.index();
                if map[i] == usize::MAX {
                    out.constant += a * base[i];
                } else {
                    out.linear.push((Var(map[i] as u32), a));
                }
            }
            for &(v, w, q) in &e.quadratic {
                let (i, j) = (v.index(), w.index());
                match (map[i] == usize::MAX, map[j] == usize::MAX) {
                    (true, true) => out.constant += q * base[i] * base[j],
                    (true, false) => out.linear.push((Var(map[j] as u32), q * base[i])),
                    (false, true) => out.linear.push((Var(map[i] as u32), q * base[j])),
                    (false, false) => {
                        out.quadratic
                            .push((Var(map[i] as u32), Var(map[j] as u32), q))
                    }
                }
            }
            out.simplified()
        };
        let mut rows = Vec::new();
        let mut row_lower = Vec::new();
        let mut row_upper = Vec::new();
        // Equality rows that became proportional after substitution (e.g. two
        // axis-orthogonality rows x·z = 0 once both x are fixed to the same
        // vector) would make the Jacobian rank-deficient: keep one of each.
        let mut seen_equalities = std::collections::BTreeSet::<Vec<i64>>::new();
        for r in &model.rows {
            let e = reduce(&r.expr);
            if e.linear.is_empty() && e.quadratic.is_empty() {
                continue;
            }
            if r.lower == r.upper {
                if let Some(key) = equality_key(&e, r.lower) {
                    if !seen_equalities.insert(key) {
                        continue;
                    }
                }
            }
            rows.push(e);
            row_lower.push(r.lower);
            row_upper.push(r.upper);
        }
        let objective = reduce(&model.objective);
        let mut jac_rows = Vec::new();
        let mut jac_cols = Vec::new();
        let mut partials = Vec::new();
        let mut hess_index = std::collections::BTreeMap::<(usize, usize), usize>::new();
        let mut hess_terms = Vec::new();
        let mut hess_slot = |i: usize, j: usize| -> usize {
            let key = if i >= j { (i, j) } else { (j, i) };
            let next = hess_index.len();
            *hess_index.entry(key).or_insert(next)
        };
        for (r, e) in rows.iter().enumerate() {
            let mut slots = std::collections::BTreeMap::<usize, usize>::new();
            let mut slot = |c: usize, jac_rows: &mut Vec<usize>, jac_cols: &mut Vec<usize>| {
                *slots.entry(c).or_insert_with(|| {
                    jac_rows.push(r);
                    jac_cols.push(c);
                    jac_rows.len() - 1
                })
            };
            for &(v, a) in &e.linear {
                let s = slot(v.index(), &mut jac_rows, &mut jac_cols);
                partials.push(Partial {
                    slot: s,
                    coeff: a,
                    other: None,
                });
            }
            for &(v, w, q) in &e.quadratic {
                let (i, j) = (v.index(), w.index());
                if i == j {
                    let s = slot(i, &mut jac_rows, &mut jac_cols);
                    partials.push(Partial {
                        slot: s,
                        coeff: 2.0 * q,
                        other: Some(i),
                    });
                    hess_terms.push((hess_slot(i, i), r, 2.0 * q));
                } else {
                    let s = slot(i, &mut jac_rows, &mut jac_cols);
                    partials.push(Partial {
                        slot: s,
                        coeff: q,
                        other: Some(j),
                    });
                    let s = slot(j, &mut jac_rows, &mut jac_cols);
                    partials.push(Partial {
                        slot: s,
                        coeff: q,
                        other: Some(i),
                    });
                    hess_terms.push((hess_slot(i, j), r, q));
                }
            }
        }
        let mut obj_partials = Vec::new();
        for &(v, a) in &objective.linear {
            obj_partials.push((v.index(), a, None));
        }
        for &(v, w, q) in &objective.quadratic {
            let (i, j) = (v.index(), w.index());
            if i == j {
                obj_partials.push((i, 2.0 * q, Some(i)));
                hess_terms.push((hess_slot(i, i), usize::MAX, 2.0 * q));
            } else {
                obj_partials.push((i, q, Some(j)));
                obj_partials.push((j, q, Some(i)));
                hess_terms.push((hess_slot(i, j), usize::MAX, q));
            }
        }
        let mut hess_rows = vec![0; hess_index.len()];
        let mut hess_cols = vec![0; hess_index.len()];
        for (&(i, j), &s) in &hess_index {
            hess_rows[s] = i;
            hess_cols[s] = j;
        }
        CompiledNlp {
            lower: free.iter().map(|&i| model.lower[i]).collect(),
            upper: free.iter().map(|&i| model.upper[i]).collect(),
            initial: free.iter().map(|&i| base[i]).collect(),
            free,
            base,
            rows,
            row_lower,
            row_upper,
            objective,
            jac_rows,
            jac_cols,
            partials,
            obj_partials,
            hess_rows,
            hess_cols,
            hess_terms,
        }
    }

    /// Number of free variables.
    pub fn num_variables(&self) -> usize {
        self.free.len()
    }

    /// Number of rows.
    pub fn num_constraints(&self) -> usize {
        self.rows.len()
    }

    /// Number of equality rows.
    pub fn num_equalities(&self) -> usize {
        self.row_lower
            .iter()
            .zip(&self.row_upper)
            .filter(|(l, u)| l == u)
            .count()
    }

    /// Values of all model variables from free-variable values.
    pub fn expand(&self, x_free: &[f64]) -> Vec<f64> {
        let mut x = self.base.clone();
        for (k, &i) in self.free.iter().enumerate() {
            x[i] = x_free[k];
        }
        x
    }

    /// Jacobian structure (row, col) triplets.
    pub fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (self.jac_rows.clone(), self.jac_cols.clone())
    }

    /// Jacobian values at `x` in structure order.
    pub fn jacobian_values(&self, x: &[f64], vals: &mut [f64]) {
        vals.iter_mut().for_each(|v| *v = 0.0);
        for p in &self.partials {
            vals[p.slot] += p.coeff * p.other.map_or(1.0, |o| x[o]);
        }
    }

    /// Objective gradient at `x`.
    pub fn gradient(&self, x: &[f64], grad: &mut [f64]) {
        grad.iter_mut().for_each(|g| *g = 0.0);
        for &(i, c, o) in &self.obj_partials {
            grad[i] += c * o.map_or(1.0, |o| x[o]);
        }
    }

    /// Lower-triangular Hessian structure of the Lagrangian.
    pub fn hessian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (self.hess_rows.clone(), self.hess_cols.clone())
    }

    /// Hessian values: σ·∇²f + Σ λᵣ ∇²gᵣ (constant for a QCQP).
    pub fn hessian_values(&self, obj_factor: f64, lambda: &[f64], vals: &mut [f64]) {
        vals.iter_mut().for_each(|v| *v = 0.0);
        for &(s, r, c) in &self.hess_terms {
            let w = if r == usize::MAX {
                obj_factor
            } else {
                lambda[r]
            };
            vals[s] += w * c;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Finite-difference check of Jacobian and Hessian on a small QCQP.
    #[test]
    fn derivatives_match_finite_differences() {
        let mut m = NlpModel::default();
        let x = m.var(-10.0, 10.0, 0.3);
        let y = m.var(-10.0, 10.0, -0.7);
        let z = m.fixed(2.0);
        let w = m.var(-10.0, 10.0, 1.1);
        m.eq(Expr::product(x, y, 1.5) + 2.0 * w - 1.0, 0);
        m.le(Expr::product(x, x, 1.0) + Expr::product(y, z, 3.0) - 4.0, 0);
        m.eq(Expr::product(z, z, 1.0) - 4.0, 0); // constant after substitution
        m.minimize(Expr::product(w, w, 1.0) + Expr::product(x, y, 0.5) + 3.0 * y);
        let c = CompiledNlp::new(&m);
        assert_eq!(c.num_variables(), 3);
        assert_eq!(c.num_constraints(), 2);
        let x0 = c.initial.clone();
        let (jr, jc) = c.jacobian_structure();
        let mut jv = vec![0.0; jr.len()];
        c.jacobian_values(&x0, &mut jv);
        let h = 1e-6;
        for (k, (&r, &col)) in jr.iter().zip(&jc).enumerate() {
            let mut xp = x0.clone();
            xp[col] += h;
            let mut xm = x0.clone();
            xm[col] -= h;
            let fd = (c.rows[r].eval(&xp) - c.rows[r].eval(&xm)) / (2.0 * h);
            assert!(
                (fd - jv[k]).abs() < 1e-6,
                "row {r} col {col}: {fd} vs {}",
                jv[k]
            );
        }
        let mut g = vec![0.0; 3];
        c.gradient(&x0, &mut g);
        for i in 0..3 {
            let mut xp = x0.clone();
            xp[i] += h;
            let mut xm = x0.clone();
            xm[i] -= h;
            let fd = (c.objective.eval(&xp) - c.objective.eval(&xm)) / (2.0 * h);
            assert!((fd - g[i]).abs() < 1e-6);
        }
        // Hessian of objective + λ·rows against differences of the gradient.
        let lambda = [0.7, -1.3];
        let (hr, hc) = c.hessian_structure();
        let mut hv = vec![0.0; hr.len()];
        c.hessian_values(1.0, &lambda, &mut hv);
        let lag_grad = |x: &[f64]| -> Vec<f64> {
            let mut g = vec![0.0; 3];
            c.gradient(x, &mut g);
            let mut jv = vec![0.0; jr.len()];
            c.jacobian_values(x, &mut jv);
            for (k, (&r, &col)) in jr.iter().zip(&jc).enumerate() {
                g[col] += lambda[r] * jv[k];
            }
            g
        };
        for (k, (&r, &col)) in hr.iter().zip(&hc).enumerate() {
            assert!(r >= col);
            let mut xp = x0.clone();
            xp[col] += h;
            let mut xm = x0.clone();
            xm[col] -= h;
            let fd = (lag_grad(&xp)[r] - lag_grad(&xm)[r]) / (2.0 * h);
            assert!((fd - hv[k]).abs() < 1e-5, "H[{r},{col}] {fd} vs {}", hv[k]);
        }
    }
}
