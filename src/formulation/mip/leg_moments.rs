//! The moment balance of a quadruped body, linearised about the knot NLPs'
//! iterate.
//!
//! A body on legs balances Σ_legs (p_foot − p_B) × f + Σ_arms (o_s × f + τ)
//! = 0 (massless legs, feet as point contacts), which is bilinear in the
//! foot and box positions and the forces: the MIP cannot hold it exactly, and
//! without it the MIP stands a body where no split of its forces over its
//! feet balances it. Once the knot NLPs have solved, ADMM writes, for each
//! knot whose box they held on legs, the balance's first-order expansion
//! about their values (r̄ = p̄_foot − p̄_B, f̄):
//!
//! M_lin = Σ_legs [r̄ × f + r × f̄ − r̄ × f̄] + Σ_arms (o_s × f + τ),
//!
//! exact at the NLP's point and along every direction that keeps either the
//! levers or the forces there. Each component of M_lin is bounded by a
//! slack σ_k ≥ |M_lin,k| whose cost enters the objective, active only while
//! the MIP keeps the NLP's legs on the same faces with their feet on the
//! ground (a big-M row per side): elsewhere the rows are void, so they never
//! make the MIP infeasible. A model whose NLPs never hold a body on legs
//! gets no such rows or columns at all.

use super::{implies_le, MipFormulation};
use crate::formulation::nlp::KnotState;
use crate::formulation::{BoxMode, ContactKind, StepModes};
use crate::model::{chain_length, cross, face_offset, BOX_FACES};
use crate::scenario::Scenario;
use crate::solve::expr::{const3, cross3, vec3, Vec3};
use crate::solve::mip::MipRow;
use crate::solve::{Expr, Var};

/// The rows and slacks of one (box, knot) pair.
#[derive(Debug, Clone)]
pub(super) struct LegMomentSlot {
    /// Index of the first of six rows (±M_lin,k − σ_k ≤ big-M·(1 − active)).
    first_row: usize,
    /// σ_k per component.
    slack: [Var; 3],
}

impl MipFormulation {
    /// The rows and slack of box `b` at knot `t`, made void on first use
    /// (their slack columns appended, and to `x` at 0).
    fn leg_moment_slot(&mut self, b: usize, t: usize, x: &mut Vec<f64>) -> LegMomentSlot {
        if let Some(slot) = self.leg_moments.get(&(b, t)) {
            return slot.clone();
        }
        let slack = std::array::from_fn(|_| self.model.continuous(0.0, f64::INFINITY));
        x.resize(self.model.columns.len(), 0.0);
        let first_row = self.model.rows.len();
        for &sigma in &slack {
            for _ in 0..2 {
                self.model.rows.push(void_row(sigma));
            }
        }
        let slot = LegMomentSlot { first_row, slack };
        self.leg_moments.insert((b, t), slot.clone());
        slot
    }

    /// Writes the linearised moment balance of knot `t` (see the module
    /// docs) about `state`, the knot NLP's solution under `modes`, for every
    /// box that `modes` holds on legs, with slack cost `cost` per N·m; the
    /// rows of the other boxes become void. The first such knot of a box
    /// appends its slack columns. `x` is a point of the model (extended to
    /// the new columns) whose slacks are set so that it stays feasible.
    pub fn linearise_leg_moments(
        &mut self,
        s: &Scenario,
        t: usize,
        modes: &StepModes,
        state: &KnotState,
        cost: f64,
        x: &mut Vec<f64>,
    ) {
        for b in 0..s.boxes.len() {
            let rows = self.leg_moment_rows(s, b, t, modes, state);
            if rows.is_none() && !self.leg_moments.contains_key(&(b, t)) {
                continue;
            }
            let slot = self.leg_moment_slot(b, t, x);
            for k in 0..3 {
                self.model.columns[slot.slack[k].index()].objective =
                    if rows.is_some() { cost } else { 0.0 };
            }
            let Some((moment, active, big)) = rows else {
                for (i, &sigma) in slot.slack.iter().enumerate() {
                    x[sigma.index()] = 0.0;
                    for side in 0..2 {
                        self.model.rows[slot.first_row + 2 * i + side] = void_row(sigma);
                    }
                }
                continue;
            };
            let on = active.eval(x) > 0.5;
            for (k, m) in moment.into_iter().enumerate() {
                let sigma = slot.slack[k];
                let at = self.model.rows.len();
                implies_le(&mut self.model, m.clone() - sigma, active.clone(), big);
                implies_le(&mut self.model, -m.clone() - sigma, active.clone(), big);
                let added: Vec<_> = self.model.rows.drain(at..).collect();
                for (side, row) in added.into_iter().enumerate() {
                    self.model.rows[slot.first_row + 2 * k + side] = row;
                }
                x[sigma.index()] = if on { m.eval(x).abs() } else { 0.0 };
            }
        }
    }

    /// M_lin of box `b` at knot `t`, the binary expression that is 1 when
    /// the MIP keeps `modes`' legs of the box, and the rows' big-M; `None`
    /// when `modes` does not hold the box on legs.
    fn leg_moment_rows(
        &self,
        s: &Scenario,
        b: usize,
        t: usize,
        modes: &StepModes,
        state: &KnotState,
    ) -> Option<(Vec3, Expr, f64)> {
        if modes.box_modes.get(b) != Some(&BoxMode::QuadrupedBody) {
            return None;
        }
        let v = &self.vars;
        let fmax = s.limits.force_max;
        let tmax = s.limits.latch_moment_max;
        // |r_k| ≤ a chain of every unit from a latch, plus the box's extent.
        let size = s.boxes[b].size;
        let lever = s.units.count as f64 * chain_length(&s.robot) + size[0] + size[1] + size[2];
        let pb_bar = state.box_position[b];
        let pb = v.box_position[b][t];
        let mut moment: Vec3 = [Expr::zero(), Expr::zero(), Expr::zero()];
        let mut gates: Vec<Var> = vec![v.box_mode[b][t][BoxMode::QuadrupedBody.index()]];
        let mut big = 0.0;
        let mut legs = 0;
        for face in 0..BOX_FACES {
            let Some((l, e, kind)) = modes.loaded_holder(b, face) else {
                continue;
            };
            let f = v.force[b][face][t];
            gates.extend(
                v.box_anchor[t]
                    .iter()
                    .filter(|c| {
                        (c.unit, c.end, c.box_index, c.face, c.kind) == (l, e, b, face, kind)
                    })
                    .map(|c| c.var),
            );
            match kind {
                ContactKind::Arm => {
                    let o = face_offset(s.boxes[b].size, face);
                    let tau = v.latch_moment[b][face][t];
                    let of = cross3(&const3(o), &vec3(f));
                    for k in 0..3 {
                        moment[k] += of[k].clone() + tau[k];
                    }
                    big += o.iter().map(|c| c.abs()).sum::<f64>() * fmax + 3.0 * tmax;
                }
                ContactKind::Leg => {
                    let (fu, fe) = modes.foot(l, e);
                    if !modes.ground_contact[fu][fe.index()] {
                        continue;
                    }
                    legs += 1;
                    gates.push(v.ground_contact[fu][t][fe.index()]);
                    let pf = v.point[fu][t][fe.frame()];
                    let pf_bar = state.points[fu][fe.frame()];
                    let f_bar = state.forces.get(&(b, face, l)).copied().unwrap_or([0.0; 3]);
                    let r_bar: [f64; 3] = std::array::from_fn(|k| pf_bar[k] - pb_bar[k]);
                    let r: Vec3 = std::array::from_fn(|k| Expr::from(pf[k]) - pb[k]);
                    let a = cross3(&const3(r_bar), &vec3(f));
                    let c = cross3(&r, &const3(f_bar));
                    let rf = cross(r_bar, f_bar);
                    for k in 0..3 {
                        moment[k] += a[k].clone() + c[k].clone() - rf[k];
                    }
                    let norm1 = |u: [f64; 3]| u.iter().map(|c| c.abs()).sum::<f64>();
                    big += norm1(r_bar) * fmax + lever * norm1(f_bar) + norm1(rf);
                }
                ContactKind::Mount => {}
            }
        }
        if legs == 0 {
            return None;
        }
        let active = Expr::sum(gates.iter().map(|&g| (g, 1.0))) - (gates.len() as f64 - 1.0);
        Some((moment, active, big))
    }
}

/// σ ≥ 0: a row that holds for every value of the model.
fn void_row(sigma: Var) -> MipRow {
    MipRow {
        terms: vec![(sigma, 1.0)],
        lower: 0.0,
        upper: f64::INFINITY,
    }
}
