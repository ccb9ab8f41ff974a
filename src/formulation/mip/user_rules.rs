//! The `user rules` stage: every `[[require]]` / `[[forbid]]` rule of the
//! scenario (and of `--require` / `--forbid` flags) as MIP rows. With z the
//! binary of a rule's `when` condition at knot t (z = 1 without one):
//!
//! - mode set M of a unit or box: require Σ_{m∈M} z_m ≥ z; forbid z_m ≤ 1 − z
//!   for each m ∈ M;
//! - latch pattern with matching connection binaries c_i: require Σ c_i ≥ z;
//!   forbid c_i ≤ 1 − z;
//! - count N_t (units in a mode, or swinging): N_t ≥ lo·z and
//!   N_t ≤ hi + (L − hi)(1 − z);
//! - gait u_0 … u_{k−1}: a one-hot pointer n_i[t] (whose turn it is) with
//!   s_{u_i}[t] ≤ n_i[t]; the end of a swing e_i[t] = s_{u_i}[t] ∧ ¬s_{u_i}[t+1]
//!   passes the turn on: n_{i+1}[t+1] ≥ e_i[t], n_i[t+1] ≥ n_i[t] − e_i[t].
//!
//! Swinging s_l[t] = leg_l[t] ∧ ¬ground_base ∧ ¬ground_tip ∧ ¬(an add-leg
//! hangs from l), as an exact binary.

use super::Builder;
use crate::formulation::{ContactKind, UnitMode};
use crate::scenario::{
    Counted, LatchPattern, LatchTo, ResolvedRule, RuleKind, RuleSubject, RuleTarget,
};
use crate::solve::{Expr, Var};

impl Builder<'_> {
    /// Adds the rows of every user rule.
    pub(super) fn user_rules(&mut self) {
        // The scenario is validated before a MIP is built; an invalid rule
        // here would be a caller bug, and contributes nothing.
        let rules = self.s.mode_rules("scenario").unwrap_or_default();
        for r in &rules {
            let last = r.last.min(self.horizon - 1);
            if let RuleSubject::Gait(order) = &r.subject {
                self.gait(order, r.first, last);
                continue;
            }
            for t in r.first..=last {
                self.rule_at(r, t);
            }
        }
    }

    /// The value of a `when` condition at knot t: its binary, or 0 for a
    /// unit mode the model does not carry.
    fn condition(&self, c: RuleTarget, t: usize) -> Expr {
        match c {
            RuleTarget::Unit(l, m) => self
                .v
                .unit_mode_var(l, t, m)
                .map_or_else(Expr::zero, Expr::from),
            RuleTarget::Box(b, m) => self.v.box_mode[b][t][m.index()].into(),
        }
    }

    /// Σ vars ≥ z (require at least one of them). Rows, not fixed bounds,
    /// so that no other fix of the same binary can lift the rule.
    fn require_one(&mut self, vars: &[Var], z: &Expr) {
        self.m.ge(super::sum_vars(vars) - z.clone());
    }

    /// v ≤ 1 − z for each (forbid all of them).
    fn forbid_all(&mut self, vars: &[Var], z: &Expr) {
        for &v in vars {
            self.m.le(Expr::from(v) + z.clone() - 1.0);
        }
    }

    fn rule_at(&mut self, r: &ResolvedRule, t: usize) {
        // z: the condition's binary, or the constant 1.
        let z = r
            .when
            .map_or_else(|| Expr::from(1.0), |c| self.condition(c, t));
        let vars: Vec<Var> = match &r.subject {
            RuleSubject::UnitModes(l, ms) => ms
                .iter()
                .filter_map(|&m| self.v.unit_mode_var(*l, t, m))
                .collect(),
            RuleSubject::BoxModes(b, ms) => ms
                .iter()
                .map(|m| self.v.box_mode[*b][t][m.index()])
                .collect(),
            RuleSubject::Latch(p) => self.latch_vars(t, p),
            RuleSubject::Count {
                counted,
                at_least,
                at_most,
            } => {
                let n = self.units();
                let members: Vec<Var> = (0..n)
                    .filter_map(|l| match counted {
                        Counted::Mode(m) => self.v.unit_mode_var(l, t, *m),
                        Counted::Swinging => Some(self.swinging(l, t)),
                    })
                    .collect();
                let total = super::sum_vars(&members);
                if *at_least > 0 {
                    self.m.ge(total.clone() - *at_least as f64 * z.clone());
                }
                if let Some(hi) = at_most {
                    let slack = n.saturating_sub(*hi) as f64;
                    self.m.le(total - *hi as f64 - slack * (1.0 - z));
                }
                return;
            }
            RuleSubject::Gait(_) => return,
        };
        match r.kind {
            RuleKind::Require => self.require_one(&vars, &z),
            RuleKind::Forbid => self.forbid_all(&vars, &z),
        }
    }

    /// The connection binaries at knot t that a latch pattern matches. A
    /// unit-unit pattern matches a chain in either direction.
    fn latch_vars(&self, t: usize, p: &LatchPattern) -> Vec<Var> {
        let unit_ok = |l: usize| p.unit.is_none_or(|u| u == l);
        let end_ok = |e| p.end.is_none_or(|x| x == e);
        match p.to {
            LatchTo::Anchor(w) => self.wall_vars(t, |l, e, a| unit_ok(l) && end_ok(e) && a == w),
            LatchTo::Box {
                box_index,
                face,
                contact,
            } => self.box_conns(t, |c| {
                unit_ok(c.unit)
                    && end_ok(c.end)
                    && c.box_index == box_index
                    && face.is_none_or(|f| f == c.face)
                    && contact.is_none_or(|k| k == c.kind)
            }),
            LatchTo::Unit { unit: m, end: me } => {
                let other_ok = |e| me.is_none_or(|x| x == e);
                self.chain_vars(t, |c| {
                    (unit_ok(c.leader)
                        && end_ok(c.leader_end)
                        && c.follower == m
                        && other_ok(c.follower_end))
                        || (unit_ok(c.follower)
                            && end_ok(c.follower_end)
                            && c.leader == m
                            && other_ok(c.leader_end))
                })
            }
        }
    }

    /// A new binary s = 1 exactly when unit l swings at knot t: leg mode,
    /// neither end in ground contact, no add-leg hanging from it.
    fn swinging(&mut self, l: usize, t: usize) -> Var {
        let leg = self.v.unit_mode[l][t][UnitMode::Leg.index()];
        let ground = self.v.ground_contact[l][t];
        let carried = self.chain_vars(t, |c| c.leader == l && c.kind == ContactKind::Leg);
        let s = self.m.binary();
        self.m.le(Expr::from(s) - leg);
        for g in ground {
            self.m.le(Expr::from(s) + g - 1.0);
        }
        self.m.le(Expr::from(s) + super::sum_vars(&carried) - 1.0);
        self.m
            .ge(Expr::from(s) - leg + ground[0] + ground[1] + super::sum_vars(&carried));
        s
    }

    /// The crawl order over knots first..=last (see the module doc).
    fn gait(&mut self, order: &[usize], first: usize, last: usize) {
        let k = order.len();
        let swing: Vec<Vec<Var>> = (first..=last)
            .map(|t| order.iter().map(|&l| self.swinging(l, t)).collect())
            .collect();
        let turn: Vec<Vec<Var>> = (first..=last)
            .map(|_| (0..k).map(|_| self.m.binary()).collect())
            .collect();
        for i in 0..turn.len() {
            self.m.eq(super::sum_vars(&turn[i]) - 1.0);
            for j in 0..k {
                self.m.le(Expr::from(swing[i][j]) - turn[i][j]);
            }
            if i + 1 == turn.len() {
                continue;
            }
            for j in 0..k {
                let (now, next) = (swing[i][j], swing[i + 1][j]);
                let ended = self.m.continuous(0.0, 1.0);
                self.m.ge(Expr::from(ended) - now + next);
                self.m.le(Expr::from(ended) - now);
                self.m.le(Expr::from(ended) + next - 1.0);
                self.m.ge(Expr::from(turn[i + 1][j]) - turn[i][j] + ended);
                self.m.ge(Expr::from(turn[i + 1][(j + 1) % k]) - ended);
            }
        }
    }
}
