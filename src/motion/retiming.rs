//! Retiming: one clock τ(t) for all units that stretches the motion
//! intervals too fast for the joint speed limit (docs/outputs.md
//! "Trajectory export").
//!
//! **Shared clock.** The units hold the same boxes, so they share one
//! clock. Its intervals are those of the union of all units' motion times
//! (the plan's knots, plus a refined gait's sub-steps, which only the legs
//! have). τ is piecewise linear and increasing over that union, with
//! τ(t₀) = t₀ at the first knot; an interval is only ever stretched, never
//! shortened.
//!
//! **Stretching.** Each unit's joint curves ([`Hermite`]) are rebuilt on its
//! motion times mapped to τ. A unit interval whose largest |θ̇| (exact: θ̇ is
//! quadratic on a cubic piece) is above [`RETIME_TRIGGER`] × the limit asks
//! for its τ-duration to grow by its overshoot ratio |θ̇| / ([`RETIME_TARGET`]
//! × limit), spread over the stretchable clock intervals it covers (each
//! clock interval takes the largest factor any unit asks of it). Stretching
//! changes the PCHIP tangents of the neighbours, so this repeats on the new
//! times until no stretchable interval is over, at most [`MAX_ROUNDS`]
//! rounds.
//!
//! **Kept intervals.** Where timing matters physically the plan's duration
//! is kept ([`keep_rule`]): the interval between knots t and t+1 is not
//! stretched when some box is `free` (in flight) at knot t or t+1, or when
//! it goes free at knot t+2 (t+1 is the release of a throw, whose velocity
//! the interval builds up). A kept interval that is too fast stays too fast
//! and the report says so. Gait sub-steps lie inside quadruped segments
//! (box `quadruped_body`) and are stretchable.
//!
//! A stretched interval moves the boxes more slowly than planned: the
//! contact forces were planned for the faster motion and are not recomputed.

use serde::Serialize;

use crate::formulation::BoxMode;
use crate::output::plan::Plan;

use super::joint_angles::{UnitMotion, JOINTS};
use super::trajectory::Hermite;

/// Fraction of the joint speed limit a stretched interval is aimed at.
pub const RETIME_TARGET: f64 = 0.98;
/// Fraction of the joint speed limit above which an interval is stretched
/// (between [`RETIME_TARGET`] and 1: an interval a round leaves just above
/// the target is not stretched again for nothing).
pub const RETIME_TRIGGER: f64 = 0.99;
/// Largest number of stretching rounds.
pub const MAX_ROUNDS: usize = 30;
/// Motion times closer than this are one time of the shared clock, s.
pub const MERGE_TOLERANCE: f64 = 1e-9;

/// Which clock an exported trajectory runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Timing {
    /// Retimed to the joint speed limit (the default of `limms export`).
    #[default]
    Retimed,
    /// The plan's own knot times (`limms export --plan-time`).
    Plan,
}

/// Why an interval keeps its planned duration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum KeepReason {
    /// The box is `free` at one of the interval's knots: flight lasts what
    /// gravity says.
    Flight,
    /// The box goes free at the knot after the interval's last one: the
    /// interval builds up the release velocity.
    Release,
}

/// The rule that keeps the plan interval from knot t to t+1: which box and why.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct KeepRule {
    /// Box index.
    #[serde(rename = "box")]
    pub box_index: usize,
    /// Flight or release.
    pub reason: KeepReason,
}

impl KeepRule {
    /// Short text for the report, e.g. "box 0 in flight".
    pub fn describe(&self) -> String {
        match self.reason {
            KeepReason::Flight => format!("box {} in flight", self.box_index),
            KeepReason::Release => format!("box {} about to be released", self.box_index),
        }
    }
}

/// Whether the plan interval from knot `t` to `t + 1` keeps its planned
/// duration: a box `free` at knot t or t+1 ([`KeepReason::Flight`]), else a
/// box `free` at knot t+2 ([`KeepReason::Release`]); the first such box.
pub fn keep_rule(plan: &Plan, t: usize) -> Option<KeepRule> {
    let free_at = |k: usize| -> Option<usize> {
        plan.steps
            .get(k)?
            .boxes
            .iter()
            .position(|b| b.mode == BoxMode::Free)
    };
    let rule = |box_index, reason| KeepRule { box_index, reason };
    free_at(t)
        .or_else(|| free_at(t + 1))
        .map(|b| rule(b, KeepReason::Flight))
        .or_else(|| free_at(t + 2).map(|b| rule(b, KeepReason::Release)))
}

/// A plan interval kept at its planned duration, with its speed after
/// retiming.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KeptInterval {
    /// Knot t.
    pub first_knot: usize,
    /// Knot t + 1.
    pub last_knot: usize,
    /// Why it is kept.
    #[serde(flatten)]
    pub rule: KeepRule,
    /// Largest |θ̇| of any joint on the unit intervals that overlap it, rad/s
    /// (exact maximum of the curves, not of the samples).
    pub max_speed: f64,
    /// The unit of that maximum.
    pub unit: usize,
    /// Its joint, 1…6.
    pub joint: usize,
    /// Whether `max_speed` ≤ the limit.
    pub within_limit: bool,
}

/// What retiming did (`trajectory.json` `retiming`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetimingReport {
    /// Number of intervals of the shared clock.
    pub intervals: usize,
    /// How many of them were stretched.
    pub stretched: usize,
    /// How many were kept at their planned duration.
    pub kept: usize,
    /// Stretching rounds run.
    pub rounds: usize,
    /// Whether every stretchable interval ended within the limit.
    pub converged: bool,
    /// The kept plan intervals, one per plan interval.
    pub kept_intervals: Vec<KeptInterval>,
}

/// The shared clock: plan time t ↦ trajectory time τ, piecewise linear
/// over the union of all units' motion times.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    /// The union of the motion times, plan clock, s (increasing).
    pub plan_times: Vec<f64>,
    /// τ at each of `plan_times`, s.
    pub times: Vec<f64>,
    /// Per clock interval: the rule that keeps it at its planned duration.
    pub kept: Vec<Option<KeepRule>>,
    /// Stretching rounds run (0 on the plan's clock).
    pub rounds: usize,
    /// Whether every stretchable interval ended within the limit (true on
    /// the plan's clock, which does not try).
    pub converged: bool,
}

/// y at `x` on the polyline through (xs, ys), exact at its vertices;
/// slope 1 beyond its ends.
fn polyline(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    match xs.binary_search_by(|a| a.total_cmp(&x)) {
        Ok(i) => ys[i],
        Err(0) => ys.first().map_or(x, |&y0| y0 + x - xs[0]),
        Err(p) if p == xs.len() => ys[p - 1] + x - xs[p - 1],
        Err(p) => {
            let u = (x - xs[p - 1]) / (xs[p] - xs[p - 1]);
            ys[p - 1] + u * (ys[p] - ys[p - 1])
        }
    }
}

/// The joint curves θ_k(s) of a motion over the given times (one per joint).
pub fn joint_curves(times: &[f64], motion: &UnitMotion) -> Vec<Hermite> {
    (0..JOINTS)
        .map(|k| {
            let y: Vec<f64> = motion.angles.iter().map(|a| a[k]).collect();
            Hermite::new(times, &y)
        })
        .collect()
}

/// Largest |θ̇| of any joint on piece `i` of the curves: (speed, joint 1…6).
fn piece_speed(curves: &[Hermite], i: usize) -> (f64, usize) {
    curves
        .iter()
        .enumerate()
        .map(|(k, c)| (c.max_slope(i), k + 1))
        .fold((0.0, 1), |best, x| if x.0 > best.0 { x } else { best })
}

impl Clock {
    /// The plan's own clock over the motions' times: τ = t.
    pub fn identity(plan: &Plan, motions: &[UnitMotion]) -> Clock {
        let plan_times = union_times(plan, motions);
        let kept = vec![None; plan_times.len().saturating_sub(1)];
        Clock {
            times: plan_times.clone(),
            plan_times,
            kept,
            rounds: 0,
            converged: true,
        }
    }

    /// The clock retimed to `limit` rad/s (module doc): every stretchable
    /// interval stretched until the motions' joint curves stay within it.
    /// Motion times must increase; a limit that is not > 0 leaves the plan's
    /// clock, not converged.
    pub fn retimed(plan: &Plan, motions: &[UnitMotion], limit: f64) -> Clock {
        let mut clock = Clock::identity(plan, motions);
        let knots: Vec<f64> = plan.steps.iter().map(|s| s.time).collect();
        for (j, w) in clock.plan_times.windows(2).enumerate() {
            let mid = 0.5 * (w[0] + w[1]);
            let t = knots.partition_point(|&k| k <= mid).saturating_sub(1);
            clock.kept[j] = keep_rule(plan, t);
        }
        if !(limit.is_finite() && limit > 0.0) {
            clock.converged = false;
            return clock;
        }
        clock.stretch(motions, limit);
        clock
    }

    /// The stretching rounds (module doc).
    fn stretch(&mut self, motions: &[UnitMotion], limit: f64) {
        let mut durations: Vec<f64> = self.plan_times.windows(2).map(|w| w[1] - w[0]).collect();
        // Each motion time's index in the clock (every one is a member, up
        // to MERGE_TOLERANCE).
        let members: Vec<Vec<usize>> = motions
            .iter()
            .map(|m| m.times.iter().map(|&t| self.nearest(t)).collect())
            .collect();
        for round in 0..=MAX_ROUNDS {
            let mut factor = vec![1.0_f64; durations.len()];
            let mut over = false;
            for (m, idx) in motions.iter().zip(&members) {
                let tau: Vec<f64> = m.times.iter().map(|&t| self.time_at(t)).collect();
                let curves = joint_curves(&tau, m);
                for (i, w) in idx.windows(2).enumerate() {
                    let (speed, _) = piece_speed(&curves, i);
                    if speed.is_nan() || speed <= RETIME_TRIGGER * limit {
                        continue;
                    }
                    let span = w[0]..w[1];
                    let total: f64 = durations[span.clone()].iter().sum();
                    let kept: f64 = span
                        .clone()
                        .filter(|&j| self.kept[j].is_some())
                        .map(|j| durations[j])
                        .sum();
                    let stretchable = total - kept;
                    if stretchable <= 0.0 {
                        continue; // a kept interval: reported, not stretched
                    }
                    over = true;
                    let wanted = speed / (RETIME_TARGET * limit) * total;
                    let f = (wanted - kept) / stretchable;
                    for j in span.filter(|&j| self.kept[j].is_none()) {
                        factor[j] = factor[j].max(f);
                    }
                }
            }
            if !over {
                self.converged = true;
                return;
            }
            if round == MAX_ROUNDS {
                self.converged = false;
                return;
            }
            for (d, f) in durations.iter_mut().zip(&factor) {
                *d *= f;
            }
            let mut tau = self.plan_times[0];
            for (j, d) in durations.iter().enumerate() {
                tau += d;
                self.times[j + 1] = tau;
            }
            self.rounds = round + 1;
        }
    }

    /// Index of the clock time nearest to plan time `t`.
    fn nearest(&self, t: f64) -> usize {
        let p = self.plan_times.partition_point(|&x| x < t);
        match (p.checked_sub(1), self.plan_times.get(p)) {
            (Some(q), Some(&x)) if t - self.plan_times[q] < x - t => q,
            (Some(q), None) => q,
            _ => p,
        }
    }

    /// τ(t): trajectory time of plan time `t`, s.
    pub fn time_at(&self, t: f64) -> f64 {
        polyline(&self.plan_times, &self.times, t)
    }

    /// t(τ): plan time of trajectory time `tau`, s (the inverse of [`Clock::time_at`]).
    pub fn plan_time_at(&self, tau: f64) -> f64 {
        polyline(&self.times, &self.plan_times, tau)
    }

    /// Number of clock intervals.
    pub fn intervals(&self) -> usize {
        self.plan_times.len().saturating_sub(1)
    }

    /// Number of clock intervals longer in τ than in plan time.
    pub fn stretched(&self) -> usize {
        (0..self.intervals())
            .filter(|&j| {
                let (dt, dtau) = (
                    self.plan_times[j + 1] - self.plan_times[j],
                    self.times[j + 1] - self.times[j],
                );
                dtau > dt * (1.0 + 1e-12)
            })
            .count()
    }

    /// The motion on this clock: its times mapped to τ.
    pub fn apply(&self, motion: &UnitMotion) -> UnitMotion {
        UnitMotion {
            times: motion.times.iter().map(|&t| self.time_at(t)).collect(),
            ..motion.clone()
        }
    }

    /// The kept plan intervals with their speed on this clock: for each,
    /// the largest |θ̇| over the unit intervals of the (plan-clock) motions
    /// that overlap it.
    pub fn kept_intervals(
        &self,
        plan: &Plan,
        motions: &[UnitMotion],
        limit: f64,
    ) -> Vec<KeptInterval> {
        let curves: Vec<(usize, &UnitMotion, Vec<Hermite>)> = motions
            .iter()
            .map(|m| {
                let tau: Vec<f64> = m.times.iter().map(|&t| self.time_at(t)).collect();
                (m.unit, m, joint_curves(&tau, m))
            })
            .collect();
        let mut out = Vec::new();
        for (t, w) in plan.steps.windows(2).enumerate() {
            let Some(rule) = keep_rule(plan, t) else {
                continue;
            };
            let (a, b) = (w[0].time, w[1].time);
            let mut worst = (0.0, 0, 1);
            for (unit, m, c) in &curves {
                for (i, s) in m.times.windows(2).enumerate() {
                    if s[0] < b && s[1] > a {
                        let (speed, joint) = piece_speed(c, i);
                        if speed > worst.0 {
                            worst = (speed, *unit, joint);
                        }
                    }
                }
            }
            out.push(KeptInterval {
                first_knot: t,
                last_knot: t + 1,
                rule,
                max_speed: worst.0,
                unit: worst.1,
                joint: worst.2,
                within_limit: worst.0 <= limit,
            });
        }
        out
    }

    /// What retiming did, with the kept intervals' speeds
    /// ([`Clock::kept_intervals`]).
    pub fn report(&self, plan: &Plan, motions: &[UnitMotion], limit: f64) -> RetimingReport {
        RetimingReport {
            intervals: self.intervals(),
            stretched: self.stretched(),
            kept: self.kept.iter().filter(|k| k.is_some()).count(),
            rounds: self.rounds,
            converged: self.converged,
            kept_intervals: self.kept_intervals(plan, motions, limit),
        }
    }
}

/// The plan's knot times and every motion time, sorted, times closer than
/// [`MERGE_TOLERANCE`] merged.
fn union_times(plan: &Plan, motions: &[UnitMotion]) -> Vec<f64> {
    let mut all: Vec<f64> = plan
        .steps
        .iter()
        .map(|s| s.time)
        .chain(motions.iter().flat_map(|m| m.times.iter().copied()))
        .collect();
    all.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::with_capacity(all.len());
    for t in all {
        if out.last().is_none_or(|&last| t - last > MERGE_TOLERANCE) {
            out.push(t);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::rotation::IDENTITY;
    use crate::motion::{Angles, Pose};

    #[test]
    fn polyline_is_exact_at_vertices_and_inverts() {
        let xs = [0.0, 1.0, 3.0];
        let ys = [0.0, 2.0, 3.0];
        assert_eq!(polyline(&xs, &ys, 1.0), 2.0);
        assert_eq!(polyline(&xs, &ys, 2.0), 2.5);
        assert_eq!(polyline(&ys, &xs, 2.5), 2.0);
        assert_eq!(polyline(&xs, &ys, 4.0), 4.0);
        assert_eq!(polyline(&xs, &ys, -1.0), -1.0);
    }

    /// The throwing fixture's knots (0, 1, 1.5, 2, 2.1, …, 3 s) with every
    /// box `stable` except at the knots in `free`.
    fn plan_with_free_box_at(free: &[usize]) -> Plan {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fixtures/throwing.plan.json"
        );
        let mut plan = crate::output::read_plan(std::path::Path::new(path)).unwrap();
        for (t, step) in plan.steps.iter_mut().enumerate() {
            for b in &mut step.boxes {
                b.mode = if free.contains(&t) {
                    BoxMode::Free
                } else {
                    BoxMode::Stable
                };
            }
        }
        plan
    }

    /// A unit whose joint 1 takes `angle(t)` at `times` (the others stay 0).
    fn motion(unit: usize, times: &[f64], angle: impl Fn(f64) -> f64) -> UnitMotion {
        let pose = Pose {
            position: [0.0; 3],
            rotation: IDENTITY,
        };
        UnitMotion {
            unit,
            times: times.to_vec(),
            angles: times
                .iter()
                .map(|&t| {
                    let mut a: Angles = [0.0; JOINTS];
                    a[0] = angle(t);
                    a
                })
                .collect(),
            base: vec![pose; times.len()],
            residual: 0.0,
        }
    }

    /// Largest |θ̇| of a motion's joint curves on the clock.
    fn max_speed(clock: &Clock, m: &UnitMotion) -> f64 {
        let on_clock = clock.apply(m);
        let curves = joint_curves(&on_clock.times, &on_clock);
        (0..on_clock.times.len() - 1)
            .map(|i| piece_speed(&curves, i).0)
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_shared_clock_covers_every_units_times_and_stretches_only_what_is_too_fast() {
        let plan = plan_with_free_box_at(&[]);
        let knots: Vec<f64> = plan.steps.iter().map(|s| s.time).collect();
        // Unit 0 turns 1 rad between knots 1 and 2 (0.5 s: 2 rad/s on
        // average, faster at the middle); unit 1 has two sub-steps between
        // knots 5 and 6 (like a gait's legs) and jumps 0.5 rad in 10 ms.
        let arm = motion(0, &knots, |t| if t >= 1.5 { 1.0 } else { 0.0 });
        let mut leg_times = knots.clone();
        leg_times.splice(6..6, [2.21, 2.22]);
        let leg = motion(1, &leg_times, |t| if t >= 2.22 { 0.5 } else { 0.0 });
        let motions = [arm.clone(), leg.clone()];
        let clock = Clock::retimed(&plan, &motions, 2.0);
        assert!(clock.converged && clock.rounds >= 1);
        assert_eq!(clock.intervals(), knots.len() + 1);
        assert_eq!(clock.times[0], knots[0]);
        for t in &leg_times {
            assert!(clock.plan_times.contains(t), "{t}");
        }
        for m in &motions {
            let speed = max_speed(&clock, m);
            assert!(speed <= RETIME_TRIGGER * 2.0, "unit {}: {speed}", m.unit);
        }
        // Only the two moves stretch: knots 1–2 and the leg's sub-step
        // 2.21–2.22 s (clock interval 6). Their neighbours are still (PCHIP
        // tangents 0 at a flat side), every other interval keeps its duration.
        let dtau = |j: usize| clock.times[j + 1] - clock.times[j];
        let dt = |j: usize| clock.plan_times[j + 1] - clock.plan_times[j];
        let stretched: Vec<usize> = (0..clock.intervals())
            .filter(|&j| dtau(j) > dt(j) * (1.0 + 1e-12))
            .collect();
        assert_eq!(stretched, [1, 6]);
        assert_eq!(clock.stretched(), 2);
        for j in 0..clock.intervals() {
            assert!(dtau(j) >= dt(j) * (1.0 - 1e-12), "interval {j}");
        }
        // The mapped motion has the same angles at the mapped times.
        let on_clock = clock.apply(&arm);
        for (i, &t) in arm.times.iter().enumerate() {
            assert_eq!(on_clock.times[i], clock.time_at(t));
            assert!((clock.plan_time_at(on_clock.times[i]) - t).abs() < 1e-12);
        }
        assert_eq!(on_clock.angles, arm.angles);
    }

    #[test]
    fn flight_and_release_intervals_keep_their_durations() {
        // A box free at knot 4: intervals 3–4 and 4–5 are flight, 2–3 the
        // release.
        let plan = plan_with_free_box_at(&[4]);
        assert_eq!(keep_rule(&plan, 1), None);
        let rule = |reason| {
            Some(KeepRule {
                box_index: 0,
                reason,
            })
        };
        assert_eq!(keep_rule(&plan, 2), rule(KeepReason::Release));
        assert_eq!(keep_rule(&plan, 3), rule(KeepReason::Flight));
        assert_eq!(keep_rule(&plan, 4), rule(KeepReason::Flight));
        assert_eq!(keep_rule(&plan, 5), None);
        assert_eq!(keep_rule(&plan, 13), None);
        let knots: Vec<f64> = plan.steps.iter().map(|s| s.time).collect();
        // 1 rad in the 0.5 s of 1–2 (stretchable), and in the 0.1 s of 3–4
        // (flight: kept).
        let arm = motion(0, &knots, |t| {
            if t >= 2.05 {
                2.0
            } else if t >= 1.25 {
                1.0
            } else {
                0.0
            }
        });
        let clock = Clock::retimed(&plan, std::slice::from_ref(&arm), 2.0);
        for j in 2..5 {
            let dtau = clock.times[j + 1] - clock.times[j];
            assert!((dtau - (knots[j + 1] - knots[j])).abs() < 1e-12, "{j}");
        }
        assert!(clock.times[2] - clock.times[1] > 0.5);
        assert_eq!(clock.stretched(), 1);
        assert!(clock.converged);
        let report = clock.report(&plan, std::slice::from_ref(&arm), 2.0);
        assert_eq!(report.kept, 3);
        let kept: Vec<(usize, bool)> = report
            .kept_intervals
            .iter()
            .map(|k| (k.first_knot, k.within_limit))
            .collect();
        assert_eq!(kept, [(2, true), (3, false), (4, true)]);
        let flight = &report.kept_intervals[1];
        assert!(flight.max_speed > 10.0, "{flight:?}");
        assert_eq!((flight.unit, flight.joint), (0, 1));
    }

    #[test]
    fn a_limit_that_is_not_positive_leaves_the_plans_clock() {
        let plan = plan_with_free_box_at(&[]);
        let knots: Vec<f64> = plan.steps.iter().map(|s| s.time).collect();
        let arm = motion(0, &knots, |t| t);
        let clock = Clock::retimed(&plan, std::slice::from_ref(&arm), 0.0);
        assert!(!clock.converged);
        assert_eq!(clock.times, clock.plan_times);
    }
}
