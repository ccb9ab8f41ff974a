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
//! parameter 3τ² − 2τ³ (rest at every knot; a latched base does not turn).

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::check::v3::{g, V3};
use crate::formulation::{ContactKind, EndName, Target};
use crate::model::{End, FACE_NAMES};
use crate::output::plan::{Plan, UnitState};
use crate::output::write_atomic;
use crate::scenario::JointAxis;
use crate::{Error, Result};

use super::joint_angles::{plan_motions, Angles, UnitMotion, JOINTS};
use super::limits::joint_speeds;
use super::rotation::{quaternion, same_hemisphere, slerp};

/// Largest sample rate accepted, Hz.
pub const MAX_RATE: f64 = 10_000.0;
/// Largest number of samples per unit.
pub const MAX_SAMPLES: f64 = 1e7;
/// Version of the trajectory.json format.
pub const TRAJECTORY_VERSION: u32 = 1;
/// Header of `unit<l>.csv`: time, θ₁…θ₆, θ̇₁…θ̇₆, base position, base
/// orientation quaternion.
pub const CSV_HEADER: &str = "time,q1,q2,q3,q4,q5,q6,dq1,dq2,dq3,dq4,dq5,dq6,\
base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz";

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
}

/// One sample of a unit's trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// θ₁…θ₆, rad (zero configuration: the straight unit, see `motion`).
    pub angles: Angles,
    /// θ̇₁…θ̇₆, rad/s.
    pub velocities: Angles,
    /// Base frame origin p₀, m.
    pub base_position: V3,
    /// Base frame orientation R₀ as a unit quaternion [w, x, y, z].
    pub base_quaternion: [f64; 4],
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
    /// Time of knot t, s.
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
    /// Time of that sample, s.
    pub at_time: f64,
    /// max |Δθ_k| / Δt between the plan's knots, rad/s.
    pub knot_max_speed: f64,
    /// Whether `max_speed` ≤ the limit.
    pub within_limit: bool,
}

/// The sampled trajectory of one unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnitTrajectory {
    /// Unit index l.
    pub unit: usize,
    /// Samples at `rate`, from 0 to the duration.
    pub samples: Vec<Sample>,
    /// Latch events in time order.
    pub latch_events: Vec<LatchEvent>,
    /// One per joint.
    pub joint_speeds: Vec<JointSpeedSummary>,
    /// Largest round-trip residual of the joint-angle recovery at the knots.
    pub angle_residual: f64,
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
    /// Time of the last knot, s.
    pub duration: f64,
    /// The robot's joint axes (joints 1…6).
    pub joint_axes: Vec<JointAxis>,
    /// Joint speed limit, rad/s.
    pub joint_speed_limit: f64,
    /// One per unit.
    pub units: Vec<UnitTrajectory>,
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
                 this plan lasts {} s)",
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

fn unit_trajectory(plan: &Plan, motion: &UnitMotion, times: &[f64], limit: f64) -> UnitTrajectory {
    let kt = &motion.times;
    let joints: Vec<Hermite> = (0..JOINTS)
        .map(|k| Hermite::new(kt, &motion.angles.iter().map(|a| a[k]).collect::<Vec<_>>()))
        .collect();
    let base: Vec<Hermite> = (0..3)
        .map(|c| {
            let y: Vec<f64> = motion.base.iter().map(|b| b.position[c]).collect();
            Hermite::new(kt, &y)
        })
        .collect();
    let mut quats: Vec<[f64; 4]> = Vec::with_capacity(kt.len());
    for b in &motion.base {
        let q = quaternion(&b.rotation);
        quats.push(match quats.last() {
            Some(prev) => same_hemisphere(q, *prev),
            None => q,
        });
    }
    let samples: Vec<Sample> = times
        .iter()
        .map(|&s| {
            let eval: Vec<(f64, f64)> = joints.iter().map(|h| h.eval(s)).collect();
            let i = kt
                .partition_point(|&x| x <= s)
                .clamp(1, kt.len().max(2) - 1)
                - 1;
            let q = if kt.len() < 2 {
                quats[0]
            } else {
                let u = ((s - kt[i]) / (kt[i + 1] - kt[i])).clamp(0.0, 1.0);
                slerp(quats[i], quats[i + 1], smoothstep(u))
            };
            Sample {
                time: s,
                angles: std::array::from_fn(|k| eval[k].0),
                velocities: std::array::from_fn(|k| eval[k].1),
                base_position: std::array::from_fn(|c| base[c].eval(s).0),
                base_quaternion: q,
            }
        })
        .collect();
    let knot_speeds = joint_speeds(motion);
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
    UnitTrajectory {
        unit: motion.unit,
        samples,
        latch_events: latch_events(plan, motion.unit),
        joint_speeds,
        angle_residual: motion.residual,
    }
}

impl Trajectory {
    /// Samples every unit of a plan at `rate` Hz. Errors on a bad rate
    /// ([`validate_rate`]), and on a plan whose knots cannot be read (wrong
    /// frame counts, knot times not increasing).
    pub fn from_plan(plan: &Plan, rate: f64) -> Result<Trajectory> {
        let first = plan.steps.first().map_or(0.0, |s| s.time);
        let duration = plan.steps.last().map_or(0.0, |s| s.time) - first;
        validate_rate(rate, duration)?;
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
        Trajectory::from_motions(plan, &plan_motions(plan)?, rate)
    }

    /// Samples the given joint-space motions (one per unit, e.g. a plan's
    /// with a refined gait spliced in, `gait::motion`) at `rate` Hz, with
    /// the plan's latch events. Errors on a bad rate ([`validate_rate`]) and
    /// on motion times that do not increase.
    pub fn from_motions(plan: &Plan, motions: &[UnitMotion], rate: f64) -> Result<Trajectory> {
        let first = plan.steps.first().map_or(0.0, |s| s.time);
        let duration = plan.steps.last().map_or(0.0, |s| s.time) - first;
        validate_rate(rate, duration)?;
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
        let times: Vec<f64> = sample_times(duration, rate)
            .into_iter()
            .map(|s| s + first)
            .collect();
        let limit = plan.scenario.robot.joint_speed;
        let units = motions
            .iter()
            .map(|m| unit_trajectory(plan, m, &times, limit))
            .collect();
        Ok(Trajectory {
            version: TRAJECTORY_VERSION,
            scenario: plan.scenario.name.clone(),
            rate,
            duration,
            joint_axes: plan.scenario.robot.joint_axes.clone(),
            joint_speed_limit: limit,
            units,
        })
    }

    /// Whether every joint of every unit stays within the speed limit.
    pub fn within_speed_limit(&self) -> bool {
        self.units
            .iter()
            .all(|u| u.joint_speeds.iter().all(|j| j.within_limit))
    }

    /// The limit report: per unit and joint, the largest interpolated and
    /// knot-to-knot speed against the limit, one line each.
    pub fn speed_report(&self) -> String {
        let lim = self.joint_speed_limit;
        let mut out = format!(
            "joint speeds of the trajectory at {} Hz (limit {lim} rad/s; knots = |Δθ|/Δt between plan knots):\n",
            self.rate
        );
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
        out.push_str(if self.within_speed_limit() {
            "every joint is within the speed limit"
        } else {
            "the trajectory EXCEEDS the joint speed limit (not enforced by the planner; see README)"
        });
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
