//! Trajectory export: a plan's knots sampled at a fixed rate as joint angles,
//! joint velocities, base pose and latch events, per unit (`unit<l>.csv`)
//! and for all units (`trajectory.json`); see docs/outputs.md.
//!
//! **Interpolation.** Each joint angle and each base coordinate is a
//! piecewise cubic Hermite curve through its knot values: the monotone
//! (Fritsch–Carlson / PCHIP) tangents at interior knots, so a curve never
//! overshoots its knot values, and zero tangents at the first and the last
//! knot, so the motion starts and ends at rest (the plan's first and last
//! knots are poses held still). Velocities are the curve's exact derivative.
//! The base orientation is slerped between knots with the smoothstep
//! parameter 3u² − 2u³ (rest at every knot; a latched base does not turn).
//!
//! **Clock.** By default ([`Timing::Retimed`]) the curves run on the shared
//! clock τ(t) of [`super::retiming`]: the plan's intervals (and a gait's
//! sub-steps) that are too fast for the joint speed limit are stretched,
//! except those kept at their planned duration because a box is in flight
//! or about to be released. The path is the plan's: the curves pass
//! through the same knot values, at the knots' mapped times.
//! [`Timing::Plan`] samples on the plan's own knot times. Every sample also
//! carries its plan time t(τ).

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::check::v3::{g, V3};
use crate::formulation::{ContactKind, EndName, Target};
use crate::model::{End, FACE_NAMES};
use crate::output::plan::{Frame, Plan, UnitState};
use crate::output::write_atomic;
use crate::scenario::JointAxis;
use crate::{Error, Result};

use super::joint_angles::{
    forward_kinematics, plan_motions_with_sub_knots, Angles, Pose, UnitMotion, JOINTS,
};
use super::limits::joint_speeds;
use super::retiming::{joint_curves, Clock, KeptInterval, RetimingReport, Timing};
use super::rotation::{from_quaternion, quaternion, same_hemisphere, slerp};

/// Largest sample rate accepted, Hz.
pub const MAX_RATE: f64 = 10_000.0;
/// Largest number of samples per unit.
pub const MAX_SAMPLES: f64 = 1e7;
/// Version of the trajectory.json format (2: `time` and `duration` are on
/// the retimed clock by default; `plan_time`, `plan_duration`, `retimed`,
/// `knot_times` and `retiming` added).
pub const TRAJECTORY_VERSION: u32 = 2;
/// Header of `unit<l>.csv`: time (the trajectory's clock), θ₁…θ₆, θ̇₁…θ̇₆,
/// base position, base orientation quaternion, then the plan time of the
/// sample.
pub const CSV_HEADER: &str = "time,q1,q2,q3,q4,q5,q6,dq1,dq2,dq3,dq4,dq5,dq6,\
base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,plan_time";

/// A piecewise cubic Hermite curve y(s) through knots (t_i, y_i) with
/// monotone interior tangents and zero end tangents.
#[derive(Debug, Clone, PartialEq)]
pub struct Hermite {
    t: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
}

impl Hermite {
    /// The curve through `(t[i], y[i])`; `t` strictly increasing, same length as `y`.
    pub fn new(t: &[f64], y: &[f64]) -> Hermite {
        let n = t.len();
        let mut m = vec![0.0; n];
        for i in 1..n.saturating_sub(1) {
            let (h0, h1) = (t[i] - t[i - 1], t[i + 1] - t[i]);
            let (d0, d1) = ((y[i] - y[i - 1]) / h0, (y[i + 1] - y[i]) / h1);
            if d0 * d1 > 0.0 {
                // Fritsch–Butland weighted harmonic mean (as in PCHIP).
                let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
                m[i] = (w0 + w1) / (w0 / d0 + w1 / d1);
            }
        }
        Hermite {
            t: t.to_vec(),
            y: y.to_vec(),
            m,
        }
    }

    /// (y(s), y'(s)), s clamped to the knot range.
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let n = self.t.len();
        if n < 2 {
            return (self.y.first().copied().unwrap_or(0.0), 0.0);
        }
        let s = s.clamp(self.t[0], self.t[n - 1]);
        let i = self.t.partition_point(|&x| x <= s).clamp(1, n - 1) - 1;
        let h = self.t[i + 1] - self.t[i];
        let u = (s - self.t[i]) / h;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i] * h, self.m[i + 1] * h);
        let (u2, u3) = (u * u, u * u * u);
        let y = (2.0 * u3 - 3.0 * u2 + 1.0) * y0
            + (u3 - 2.0 * u2 + u) * m0
            + (-2.0 * u3 + 3.0 * u2) * y1
            + (u3 - u2) * m1;
        let dy = ((6.0 * u2 - 6.0 * u) * y0
            + (3.0 * u2 - 4.0 * u + 1.0) * m0
            + (-6.0 * u2 + 6.0 * u) * y1
            + (3.0 * u2 - 2.0 * u) * m1)
            / h;
        (y, dy)
    }

    /// Number of cubic pieces (knot intervals).
    pub fn pieces(&self) -> usize {
        self.t.len().saturating_sub(1)
    }

    /// Largest |y'| on piece `i` (from knot i to i+1), exact: y' is a
    /// quadratic, so the maximum is at an end or at its vertex. 0 when there
    /// is no such piece.
    pub fn max_slope(&self, i: usize) -> f64 {
        if i + 1 >= self.t.len() {
            return 0.0;
        }
        let h = self.t[i + 1] - self.t[i];
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i] * h, self.m[i + 1] * h);
        // h·y'(u) = a u² + b u + c on u ∈ [0, 1] (the derivative in `eval`).
        let a = 6.0 * y0 + 3.0 * m0 - 6.0 * y1 + 3.0 * m1;
        let b = -6.0 * y0 - 4.0 * m0 + 6.0 * y1 - 2.0 * m1;
        let c = m0;
        let mut best = c.abs().max((a + b + c).abs());
        if a != 0.0 {
            let u = -b / (2.0 * a);
            if u > 0.0 && u < 1.0 {
                best = best.max((a * u * u + b * u + c).abs());
            }
        }
        best / h
    }
}

/// One sample of a unit's trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Time on the trajectory's clock (retimed or the plan's), s.
    pub time: f64,
    /// θ₁…θ₆, rad (zero configuration: the straight unit, see `motion`).
    pub angles: Angles,
    /// θ̇₁…θ̇₆, rad/s.
    pub velocities: Angles,
    /// Base frame origin p₀, m.
    pub base_position: V3,
    /// Base frame orientation R₀ as a unit quaternion [w, x, y, z].
    pub base_quaternion: [f64; 4],
    /// The plan time of `time`, t(τ), s (= `time` on the plan's clock).
    pub plan_time: f64,
}

/// Whether an end latches or lets go.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LatchAction {
    /// The end latches at this time.
    Latch,
    /// The end lets go at this time.
    Unlatch,
}

/// What a latch event's end latches to, with names from the scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LatchTarget {
    /// A wall or ground anchor.
    WallAnchor {
        /// Index into `scenario.anchors`.
        anchor: usize,
        /// Its name.
        name: String,
    },
    /// A box's side-face anchor.
    BoxAnchor {
        /// Box index.
        #[serde(rename = "box")]
        box_index: usize,
        /// Box name.
        name: String,
        /// Face 0…3.
        face: usize,
        /// `+x`, `-x`, `+y` or `-y`.
        face_name: String,
        /// Arm or leg.
        contact: ContactKind,
    },
    /// Another unit's end.
    Unit {
        /// Unit index.
        unit: usize,
        /// Its end.
        end: EndName,
    },
}

/// A connection made or broken: the plan's connections differ between knot
/// t−1 and knot t (at t = 0: every connection of knot 0 latches).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LatchEvent {
    /// Time of knot t, s: the plan's ([`latch_events`]), or the
    /// trajectory's clock in a [`UnitTrajectory`].
    pub time: f64,
    /// Knot t.
    pub knot: usize,
    /// Latch or unlatch.
    pub event: LatchAction,
    /// Which end of the unit.
    pub end: EndName,
    /// What it latches to or lets go of.
    pub target: LatchTarget,
}

/// Speed of one joint over a unit's trajectory against the limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointSpeedSummary {
    /// Joint k, 1…6.
    pub joint: usize,
    /// max |θ̇_k| over the samples, rad/s.
    pub max_speed: f64,
    /// Time of that sample, s (trajectory clock).
    pub at_time: f64,
    /// max |Δθ_k| / Δt between the unit's knots (plan knots or gait
    /// sub-steps), Δt on the trajectory's clock, rad/s.
    pub knot_max_speed: f64,
    /// Whether `max_speed` ≤ the limit.
    pub within_limit: bool,
}

/// The sampled trajectory of one unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnitTrajectory {
    /// Unit index l.
    pub unit: usize,
    /// Samples at `rate`, from the first knot to the end (trajectory clock).
    pub samples: Vec<Sample>,
    /// Latch events in time order, at their knots' trajectory times.
    pub latch_events: Vec<LatchEvent>,
    /// One per joint.
    pub joint_speeds: Vec<JointSpeedSummary>,
    /// Largest round-trip residual of the joint-angle recovery at the knots.
    pub angle_residual: f64,
    /// The joint-space motion the samples follow, its times on the
    /// trajectory's clock (not written to trajectory.json).
    #[serde(skip)]
    pub motion: UnitMotion,
}

/// A plan sampled as executable joint trajectories (`trajectory.json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trajectory {
    /// [`TRAJECTORY_VERSION`].
    pub version: u32,
    /// Scenario name.
    pub scenario: String,
    /// Sample rate, Hz.
    pub rate: f64,
    /// Duration on the trajectory's clock (first to last knot), s.
    pub duration: f64,
    /// Duration of the plan (first to last knot), s.
    pub plan_duration: f64,
    /// Whether the clock is retimed to the joint speed limit
    /// ([`Timing::Retimed`]) rather than the plan's.
    pub retimed: bool,
    /// Trajectory time of every plan knot, s.
    pub knot_times: Vec<f64>,
    /// What retiming did; `None` on the plan's clock.
    pub retiming: Option<RetimingReport>,
    /// The robot's joint axes (joints 1…6).
    pub joint_axes: Vec<JointAxis>,
    /// Joint speed limit, rad/s.
    pub joint_speed_limit: f64,
    /// One per unit.
    pub units: Vec<UnitTrajectory>,
    /// The clock τ(t) (not written to trajectory.json).
    #[serde(skip)]
    pub clock: Clock,
}

/// Checks a sample rate: finite, > 0, ≤ [`MAX_RATE`], and at most
/// [`MAX_SAMPLES`] samples over `duration`.
pub fn validate_rate(rate: f64, duration: f64) -> Result<()> {
    let ok = rate.is_finite() && rate > 0.0 && rate <= MAX_RATE;
    if !ok || duration * rate > MAX_SAMPLES {
        return Err(Error::invalid(
            "command line",
            "--rate",
            rate,
            format!(
                "a sample rate in Hz, > 0 and ≤ {MAX_RATE} (and at most {MAX_SAMPLES:e} samples: \
                 this trajectory lasts {} s)",
                g(duration)
            ),
        ));
    }
    Ok(())
}

/// Sample times 0, 1/rate, …: ⌊D·rate⌋ + 1 of them, plus D itself when D is
/// not a multiple of 1/rate.
pub fn sample_times(duration: f64, rate: f64) -> Vec<f64> {
    let n = (duration * rate + 1e-9).floor() as usize;
    let mut times: Vec<f64> = (0..=n).map(|i| (i as f64 / rate).min(duration)).collect();
    if duration - n as f64 / rate > 1e-9 {
        times.push(duration);
    }
    times
}

fn target(plan: &Plan, to: &Target) -> LatchTarget {
    let s = &plan.scenario;
    match *to {
        Target::WallAnchor { anchor } => LatchTarget::WallAnchor {
            anchor,
            name: s.anchors.get(anchor).map_or("?", |a| &a.name).to_string(),
        },
        Target::BoxAnchor {
            box_index,
            face,
            contact,
        } => LatchTarget::BoxAnchor {
            box_index,
            name: s.boxes.get(box_index).map_or("?", |b| &b.name).to_string(),
            face,
            face_name: FACE_NAMES.get(face).copied().unwrap_or("?").to_string(),
            contact,
        },
        Target::Unit { unit, end } => LatchTarget::Unit { unit, end },
    }
}

/// The latch events of unit `l`, from the plan's connections knot by knot.
pub fn latch_events(plan: &Plan, l: usize) -> Vec<LatchEvent> {
    let conn = |u: Option<&UnitState>, end: End| u.and_then(|u| u.connection(end)).copied();
    let mut events = Vec::new();
    for (t, step) in plan.steps.iter().enumerate() {
        let before = t.checked_sub(1).and_then(|p| plan.steps[p].units.get(l));
        let now = step.units.get(l);
        for end in End::BOTH {
            let (was, is) = (conn(before, end), conn(now, end));
            // A mount that becomes an arm on the same face stays latched.
            let same = match (&was, &is) {
                (Some(w), Some(i)) => w.same_latch(i),
                (w, i) => w == i,
            };
            if same {
                continue;
            }
            let mut push = |event, to: &Target| {
                events.push(LatchEvent {
                    time: step.time,
                    knot: t,
                    event,
                    end: end.into(),
                    target: target(plan, to),
                })
            };
            if let Some(w) = was {
                push(LatchAction::Unlatch, &w);
            }
            if let Some(i) = is {
                push(LatchAction::Latch, &i);
            }
        }
    }
    events
}

fn smoothstep(u: f64) -> f64 {
    u * u * (3.0 - 2.0 * u)
}

/// The curves of one unit's motion: joint angles and base position
/// ([`Hermite`]), base orientation (smoothstep slerp between knots).
struct UnitCurves<'a> {
    times: &'a [f64],
    joints: Vec<Hermite>,
    base: Vec<Hermite>,
    quaternions: Vec<[f64; 4]>,
}

impl<'a> UnitCurves<'a> {
    fn new(motion: &'a UnitMotion) -> UnitCurves<'a> {
        let times = &motion.times;
        let base = (0..3)
            .map(|c| {
                let y: Vec<f64> = motion.base.iter().map(|b| b.position[c]).collect();
                Hermite::new(times, &y)
            })
            .collect();
        let mut quaternions: Vec<[f64; 4]> = Vec::with_capacity(times.len());
        for b in &motion.base {
            let q = quaternion(&b.rotation);
            quaternions.push(match quaternions.last() {
                Some(prev) => same_hemisphere(q, *prev),
                None => q,
            });
        }
        UnitCurves {
            times,
            joints: joint_curves(times, motion),
            base,
            quaternions,
        }
    }

    /// The sample at time `s` of the curves' clock, with its plan time.
    fn sample(&self, s: f64, plan_time: f64) -> Sample {
        let kt = self.times;
        let eval: Vec<(f64, f64)> = self.joints.iter().map(|h| h.eval(s)).collect();
        let q = if kt.len() < 2 {
            self.quaternions[0]
        } else {
            let i = kt.partition_point(|&x| x <= s).clamp(1, kt.len() - 1) - 1;
            let u = ((s - kt[i]) / (kt[i + 1] - kt[i])).clamp(0.0, 1.0);
            slerp(self.quaternions[i], self.quaternions[i + 1], smoothstep(u))
        };
        Sample {
            time: s,
            angles: std::array::from_fn(|k| eval[k].0),
            velocities: std::array::from_fn(|k| eval[k].1),
            base_position: std::array::from_fn(|c| self.base[c].eval(s).0),
            base_quaternion: q,
            plan_time,
        }
    }
}

/// Unit `motion` (on the plan's clock) sampled at `times` of `clock`.
fn unit_trajectory(
    plan: &Plan,
    motion: &UnitMotion,
    clock: &Clock,
    times: &[f64],
    limit: f64,
) -> UnitTrajectory {
    let motion = clock.apply(motion);
    let curves = UnitCurves::new(&motion);
    let samples: Vec<Sample> = times
        .iter()
        .map(|&s| curves.sample(s, clock.plan_time_at(s)))
        .collect();
    let knot_speeds = joint_speeds(&motion);
    let joint_speeds = (0..JOINTS)
        .map(|k| {
            let (at_time, max_speed) = samples
                .iter()
                .map(|s| (s.time, s.velocities[k].abs()))
                .fold((0.0, 0.0), |best, x| if x.1 > best.1 { x } else { best });
            JointSpeedSummary {
                joint: k + 1,
                max_speed,
                at_time,
                knot_max_speed: knot_speeds.iter().map(|w| w[k]).fold(0.0, f64::max),
                within_limit: max_speed <= limit,
            }
        })
        .collect();
    let latch_events = latch_events(plan, motion.unit)
        .into_iter()
        .map(|e| LatchEvent {
            time: clock.time_at(e.time),
            ..e
        })
        .collect();
    UnitTrajectory {
        unit: motion.unit,
        samples,
        latch_events,
        joint_speeds,
        angle_residual: motion.residual,
        motion,
    }
}

/// The 8 frames of a sample: the forward kinematics of its joint angles
/// from its base pose.
fn sample_frames(robot: &crate::scenario::Robot, s: &Sample) -> Vec<Frame> {
    let base = Pose {
        position: s.base_position,
        rotation: from_quaternion(s.base_quaternion),
    };
    forward_kinematics(robot, &base, &s.angles)
}

/// The curves `limms export --rate` samples, through the knots and the
/// sub-knots, on the plan's own clock, evaluated at any time without
/// sampling the whole trajectory (whose cost grows with its duration).
#[derive(Debug, Clone)]
pub struct PlanCurves {
    motions: Vec<UnitMotion>,
}

impl PlanCurves {
    /// The curves of every unit of `plan`; errors as
    /// [`Trajectory::from_plan`] does on knot times that do not increase or
    /// frames that give no joint angles.
    pub fn new(plan: &Plan) -> Result<PlanCurves> {
        check_knot_times(plan)?;
        Ok(PlanCurves {
            motions: plan_motions_with_sub_knots(plan)?,
        })
    }

    /// The 8 frames of unit `index` at plan time `time`, or `None` without
    /// such a unit.
    pub fn frames_at(
        &self,
        robot: &crate::scenario::Robot,
        index: usize,
        time: f64,
    ) -> Option<Vec<Frame>> {
        let m = self.motions.get(index)?;
        Some(sample_frames(robot, &UnitCurves::new(m).sample(time, time)))
    }
}

/// Errors unless the plan has knots and their times increase.
fn check_knot_times(plan: &Plan) -> Result<()> {
    if let Some(w) = plan
        .steps
        .windows(2)
        .find(|w| w[1].time.partial_cmp(&w[0].time) != Some(std::cmp::Ordering::Greater))
    {
        return Err(Error::Plan(format!(
            "knot times must increase: knot {} at {} s, knot {} at {} s",
            w[0].index, w[0].time, w[1].index, w[1].time
        )));
    }
    if plan.steps.is_empty() {
        return Err(Error::Plan("the plan has no knots".into()));
    }
    Ok(())
}

impl Trajectory {
    /// Samples every unit of a plan at `rate` Hz on the plan's clock
    /// ([`Trajectory::from_plan_with_timing`] with [`Timing::Plan`]).
    pub fn from_plan(plan: &Plan, rate: f64) -> Result<Trajectory> {
        Trajectory::from_plan_with_timing(plan, rate, Timing::Plan)
    }

    /// Samples every unit of a plan at `rate` Hz on the given clock. Errors
    /// on a bad rate ([`validate_rate`]), and on a plan whose knots cannot
    /// be read (wrong frame counts, knot times not increasing).
    pub fn from_plan_with_timing(plan: &Plan, rate: f64, timing: Timing) -> Result<Trajectory> {
        let plan_duration =
            plan.steps.last().map_or(0.0, |s| s.time) - plan.steps.first().map_or(0.0, |s| s.time);
        validate_rate(rate, plan_duration)?;
        check_knot_times(plan)?;
        Trajectory::from_motions_with_timing(
            plan,
            &plan_motions_with_sub_knots(plan)?,
            rate,
            timing,
        )
    }

    /// Samples the given joint-space motions on the plan's clock
    /// ([`Trajectory::from_motions_with_timing`] with [`Timing::Plan`]).
    pub fn from_motions(plan: &Plan, motions: &[UnitMotion], rate: f64) -> Result<Trajectory> {
        Trajectory::from_motions_with_timing(plan, motions, rate, Timing::Plan)
    }

    /// Samples the given joint-space motions (one per unit, on the plan's
    /// clock, e.g. a plan's with a refined gait spliced in, `gait::motion`)
    /// at `rate` Hz on the given clock, with the plan's latch events. Errors
    /// on a bad rate ([`validate_rate`], also against the retimed
    /// duration), on knot times or motion times that do not increase.
    pub fn from_motions_with_timing(
        plan: &Plan,
        motions: &[UnitMotion],
        rate: f64,
        timing: Timing,
    ) -> Result<Trajectory> {
        let first = plan.steps.first().map_or(0.0, |s| s.time);
        let last = plan.steps.last().map_or(0.0, |s| s.time);
        validate_rate(rate, last - first)?;
        check_knot_times(plan)?;
        if let Some(m) = motions.iter().find(|m| {
            m.times.is_empty()
                || m.times
                    .windows(2)
                    .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        }) {
            return Err(Error::Plan(format!(
                "the motion of unit {} has no times or times that do not increase",
                m.unit
            )));
        }
        let limit = plan.scenario.robot.joint_speed;
        let (clock, retiming) = match timing {
            Timing::Plan => (Clock::identity(plan, motions), None),
            Timing::Retimed => {
                let clock = Clock::retimed(plan, motions, limit);
                let report = clock.report(plan, motions, limit);
                (clock, Some(report))
            }
        };
        let duration = clock.time_at(last) - first;
        validate_rate(rate, duration)?;
        let times: Vec<f64> = sample_times(duration, rate)
            .into_iter()
            .map(|s| s + first)
            .collect();
        let units = motions
            .iter()
            .map(|m| unit_trajectory(plan, m, &clock, &times, limit))
            .collect();
        Ok(Trajectory {
            version: TRAJECTORY_VERSION,
            scenario: plan.scenario.name.clone(),
            rate,
            duration,
            plan_duration: last - first,
            retimed: timing == Timing::Retimed,
            knot_times: plan.steps.iter().map(|s| clock.time_at(s.time)).collect(),
            retiming,
            joint_axes: plan.scenario.robot.joint_axes.clone(),
            joint_speed_limit: limit,
            units,
            clock,
        })
    }

    /// The sample of `self.units[index]` at trajectory time `time` (any
    /// time, not only the rate's), or `None` without such a unit.
    pub fn sample_at(&self, index: usize, time: f64) -> Option<Sample> {
        let u = self.units.get(index)?;
        Some(UnitCurves::new(&u.motion).sample(time, self.clock.plan_time_at(time)))
    }

    /// The 8 frames of `self.units[index]` at trajectory time `time`: the
    /// forward kinematics of the interpolated joint angles from the
    /// interpolated base pose ([`Trajectory::sample_at`]), or `None`
    /// without such a unit.
    pub fn frames_at(
        &self,
        robot: &crate::scenario::Robot,
        index: usize,
        time: f64,
    ) -> Option<Vec<Frame>> {
        Some(sample_frames(robot, &self.sample_at(index, time)?))
    }

    /// The kept intervals that are over the limit (retimed only).
    pub fn kept_over_limit(&self) -> Vec<&KeptInterval> {
        self.retiming
            .iter()
            .flat_map(|r| &r.kept_intervals)
            .filter(|k| !k.within_limit)
            .collect()
    }

    /// Whether every joint of every unit stays within the speed limit: at
    /// every sample, and when retimed also on every kept interval (exact
    /// maximum) and with the stretching converged.
    pub fn within_speed_limit(&self) -> bool {
        self.units
            .iter()
            .all(|u| u.joint_speeds.iter().all(|j| j.within_limit))
            && self.kept_over_limit().is_empty()
            && self.retiming.as_ref().is_none_or(|r| r.converged)
    }

    /// The clock line of the report: retimed (durations, stretched and kept
    /// intervals) or the plan's.
    fn clock_summary(&self) -> String {
        let lim = g(self.joint_speed_limit);
        let Some(r) = &self.retiming else {
            return format!(
                "on the plan's clock (--plan-time), not retimed: {:.3} s",
                self.duration
            );
        };
        let mut kept: Vec<String> = Vec::new();
        let mut groups: Vec<(usize, usize, String)> = Vec::new();
        for k in &r.kept_intervals {
            let text = k.rule.describe();
            match groups.last_mut() {
                Some(g) if g.1 == k.first_knot && g.2 == text => g.1 = k.last_knot,
                _ => groups.push((k.first_knot, k.last_knot, text)),
            }
        }
        for (a, b, text) in groups {
            kept.push(format!("knots {a}–{b}, {text}"));
        }
        let kept = if kept.is_empty() {
            "none kept".to_string()
        } else {
            format!("{} kept: {}", r.kept, kept.join("; "))
        };
        let rounds = match r.rounds {
            1 => "1 round".to_string(),
            n => format!("{n} rounds"),
        };
        format!(
            "retimed to the {lim} rad/s limit: {:.3} s instead of {:.3} s ({} of {} intervals stretched in {rounds}; {kept})",
            self.duration, self.plan_duration, r.stretched, r.intervals,
        )
    }

    /// The limit report: the clock (retimed or the plan's), then per unit
    /// and joint the largest interpolated and knot-to-knot speed against the
    /// limit, one line each, the kept intervals that are over it, and the
    /// verdict with its reason.
    pub fn speed_report(&self) -> String {
        let lim = self.joint_speed_limit;
        let mut out = format!(
            "joint speeds of the trajectory at {} Hz (limit {lim} rad/s; knots = |Δθ|/Δt between knots):\n",
            self.rate
        );
        out.push_str(&self.clock_summary());
        out.push('\n');
        for u in &self.units {
            for j in &u.joint_speeds {
                let verdict = if j.within_limit {
                    "ok".to_string()
                } else {
                    format!("OVER ({:.1}× the limit)", j.max_speed / lim)
                };
                out.push_str(&format!(
                    "unit {} joint {}: max {:8.3} rad/s at t = {:.3} s, knots {:8.3} rad/s  {verdict}\n",
                    u.unit, j.joint, j.max_speed, j.at_time, j.knot_max_speed
                ));
            }
        }
        let kept_over = self.kept_over_limit();
        for k in &kept_over {
            out.push_str(&format!(
                "kept interval knots {}–{} ({}): unit {} joint {} reaches {:.3} rad/s  OVER ({:.1}× the limit)\n",
                k.first_knot,
                k.last_knot,
                k.rule.describe(),
                k.unit,
                k.joint,
                k.max_speed,
                k.max_speed / lim
            ));
        }
        if self.within_speed_limit() {
            out.push_str("every joint is within the speed limit");
        } else if self.retiming.is_none() {
            out.push_str(
                "the trajectory EXCEEDS the joint speed limit (on the plan's clock; \
                 without --plan-time the export retimes it)",
            );
        } else if !kept_over.is_empty() {
            out.push_str(&format!(
                "the trajectory EXCEEDS the joint speed limit: {} kept interval(s) (a box in \
                 flight or about to be released keeps its planned timing) are over it",
                kept_over.len()
            ));
        } else if self.retiming.as_ref().is_some_and(|r| !r.converged) {
            out.push_str(&format!(
                "the trajectory EXCEEDS the joint speed limit: retiming did not converge in {} rounds",
                super::retiming::MAX_ROUNDS
            ));
        } else {
            out.push_str("the trajectory EXCEEDS the joint speed limit");
        }
        out
    }
}

/// `unit<l>.csv`: [`CSV_HEADER`], then one row per sample.
pub fn unit_csv(u: &UnitTrajectory) -> String {
    let mut out = String::with_capacity(64 + u.samples.len() * 240);
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in &u.samples {
        let row: Vec<String> = std::iter::once(s.time)
            .chain(s.angles)
            .chain(s.velocities)
            .chain(s.base_position)
            .chain(s.base_quaternion)
            .chain(std::iter::once(s.plan_time))
            .map(|x| format!("{x:.9}"))
            .collect();
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// Writes `unit<l>.csv` per unit and `trajectory.json` into `dir`, each
/// atomically; returns the paths in that order.
pub fn write_trajectory(dir: &Path, traj: &Trajectory) -> Result<Vec<PathBuf>> {
    let mut written = Vec::with_capacity(traj.units.len() + 1);
    for u in &traj.units {
        let path = dir.join(format!("unit{}.csv", u.unit));
        write_atomic(&path, unit_csv(u).as_bytes())?;
        written.push(path);
    }
    let path = dir.join("trajectory.json");
    let text = serde_json::to_string_pretty(traj).map_err(|e| Error::Plan(e.to_string()))?;
    write_atomic(&path, text.as_bytes())?;
    written.push(path);
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_slope_is_the_largest_derivative_on_the_piece() {
        let t = [0.0, 0.4, 1.0, 1.3, 2.0];
        let y = [0.0, 1.0, 1.5, -0.5, -0.2];
        let h = Hermite::new(&t, &y);
        assert_eq!(h.pieces(), 4);
        for i in 0..h.pieces() {
            let dense = (0..=4000)
                .map(|n| h.eval(t[i] + (t[i + 1] - t[i]) * n as f64 / 4000.0).1.abs())
                .fold(0.0, f64::max);
            let exact = h.max_slope(i);
            assert!(exact >= dense - 1e-12, "piece {i}: {exact} < {dense}");
            assert!(
                exact <= dense * (1.0 + 1e-6),
                "piece {i}: {exact} ≫ {dense}"
            );
        }
        assert_eq!(h.max_slope(4), 0.0);
    }

    #[test]
    fn the_csv_row_ends_with_the_plan_time() {
        let sample = Sample {
            time: 2.5,
            angles: [0.0; JOINTS],
            velocities: [0.0; JOINTS],
            base_position: [0.0; 3],
            base_quaternion: [1.0, 0.0, 0.0, 0.0],
            plan_time: 1.25,
        };
        let unit = UnitTrajectory {
            unit: 0,
            samples: vec![sample],
            latch_events: Vec::new(),
            joint_speeds: Vec::new(),
            angle_residual: 0.0,
            motion: UnitMotion {
                unit: 0,
                times: vec![0.0],
                angles: vec![[0.0; JOINTS]],
                base: Vec::new(),
                residual: 0.0,
            },
        };
        let csv = unit_csv(&unit);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], CSV_HEADER);
        assert!(lines[1].starts_with("2.500000000,"), "{}", lines[1]);
        assert!(lines[1].ends_with(",1.250000000"), "{}", lines[1]);
        assert_eq!(lines[1].split(',').count(), CSV_HEADER.split(',').count());
    }
}
