//! Gait refinement (paper exp. 5): a refinement stage after ADMM and polish
//! that turns each quadruped-mode segment of a coarse plan into a periodic
//! static **crawl gait** (`gait.json`, docs/outputs.md).
//!
//! A *segment* is a maximal run of ≥ 2 consecutive knots at which a box is
//! in `quadruped_body` mode on the same four `leg` units, each latched to
//! one of its side faces by one end (the other end is the foot). A leg
//! latched by its base is computed with its chain read from the foot
//! ([`reverse_chain`]) and written back in the unit's own convention. Between two
//! consecutive knots t → t+1 of a segment every leg swings once per *cycle*,
//! one at a time, in a cyclic crawl order; a step whose feet travel more
//! than [`GaitSettings::stride`] is split into several cycles with
//! footholds spaced evenly on the floor between the knots' footholds. Each
//! swing is
//! 1. a **shift**: the four (or three) stance feet fixed, the body moves so
//!    that the centre of mass c goes to a target c* inside the support
//!    triangle of the three feet that stay down, with margin
//!    ≥ [`GaitSettings::margin`] where the triangle allows (else the
//!    largest it allows, pushed from the nominal path towards its centre);
//! 2. the **swing** proper: the foot lifts vertically to the clearance
//!    height h ([`GaitSettings::clearance`]), travels to the next foothold
//!    at ≥ h above the floor, and lands vertically; the body keeps c at c*
//!    while the swinging leg's mass moves.
//!
//! After the last cycle a **settle** moves the body to the next knot's box
//! position. The body's height follows the knots linearly in time; boxes
//! never rotate. The gait starts in the plan's own state at the segment's
//! first knot (feet, box, and each leg's joint angles as
//! `motion::unit_motion` recovers them). At every later knot it has the
//! plan's box, feet and contacts, but each leg keeps the configuration it
//! walked into: the plan's is one of many that reach the same face from
//! the same foot, and snapping to it would jump. The motion after the
//! segment goes on from the gait's last configuration to the plan's next
//! knot.
//!
//! **Centre of mass.** c is the centre of mass of the box and the four leg
//! units (each link's mass [`Robot::link_mass`] at its midpoint), not the
//! box alone: the legs weigh 4 × 4.14 kg against the 7 kg box of
//! quadruped-walk, and a swinging leg moves c by centimetres. The
//! **stability margin** is the signed distance of c's ground projection to
//! the edges of the support polygon (convex hull of the stance feet):
//! positive inside (`check::gait::support_margin`).
//!
//! Each sub-step places every leg by inverse kinematics ([`ik`]) from the
//! previous sub-step: the foot is the chain's first frame, the latch stays
//! on its box face pointing into it, and the solution nearest the previous
//! one is taken (continuity; a move the local solve cannot follow is split
//! into smaller ones, and only as a last resort started from the plan's
//! configuration). Angles are kept within π of the previous sub-step's.
//! The body position of a shift or swing sub-step is the one whose c is at
//! its target (Newton on the two horizontal coordinates).
//!
//! **Bridges.** When the swinging leg still moves more than 0.05 rad
//! between two swing sub-steps (its configuration changed, or the foot
//! passed near a singular one), sub-steps are inserted that move it in
//! joint space read from its latch, which stays on the face, while the
//! body and the other legs wait; a foot that sags below its phase's height
//! is lifted back by inverse kinematics. The swinging foot travels 3 cm
//! above the clearance to leave room for that.
//!
//! The refinement keeps the plan's clock: a coarse step's duration is
//! divided evenly over its sub-steps, so joint speeds on that clock are
//! far above the limit ([`GaitSummary::max_joint_speed`], reported). The
//! gait is static, so it is valid at any speed: `limms export` retimes it
//! to the joint speed limit. `check::gait` verifies a gait independently
//! and reports the largest joint step between sub-steps and how far a leg
//! blended half-way between them drifts at its far end.

mod crawl;
pub mod ik;
pub mod motion;

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::check::v3::V3;
use crate::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use crate::model::{joint_is_twist, FRAMES};
use crate::motion::rotation::{mul, M3};
use crate::motion::{Angles, JOINTS};
use crate::output::plan::Plan;
use crate::output::write_atomic;
use crate::scenario::Robot;
use crate::{Error, Result};

/// Version of the gait.json format.
pub const GAIT_VERSION: u32 = 1;
/// File name of the refined gait, next to plan.json.
pub const GAIT_FILE: &str = "gait.json";

/// Settings of the gait refinement; every field has a documented default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitSettings {
    /// h: height of a swinging foot above the floor, m (default 0.05).
    pub clearance: f64,
    /// Largest horizontal foot travel of one swing, m (default 0.25); a
    /// longer step between knots gets more cycles.
    pub stride: f64,
    /// Horizontal distance of a neutral foothold from its face centre, m
    /// (default 0.4): where a leg steps before its last swing of a coarse
    /// step (the last lands on the next knot's foothold).
    pub spread: f64,
    /// Stability margin the body aims for during a swing, m (default 0.02);
    /// the checker requires ≥ 0.
    pub margin: f64,
    /// Sub-steps of each body shift before a swing (default 4).
    pub shift_substeps: usize,
    /// Sub-steps of each swing (default 10: lift, travel, land).
    pub swing_substeps: usize,
    /// Sub-steps of the settle at the end of a coarse step (default 4).
    pub settle_substeps: usize,
    /// Crawl order (unit indices, cyclic); default: the scenario's gait
    /// rule over these legs if it has one, else the order of the six with
    /// the largest smallest margin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub order: Option<Vec<usize>>,
}

impl Default for GaitSettings {
    fn default() -> Self {
        GaitSettings {
            clearance: 0.05,
            stride: 0.25,
            spread: 0.4,
            margin: 0.02,
            shift_substeps: 4,
            swing_substeps: 10,
            settle_substeps: 4,
            order: None,
        }
    }
}

impl GaitSettings {
    /// Checks every field: lengths finite, clearance and stride > 0, margin
    /// ≥ 0, at least 1 shift/settle and 4 swing sub-steps, at most 1000 each.
    pub fn validate(&self) -> Result<()> {
        let origin = "gait settings";
        let positive = |field: &str, v: f64, zero_ok: bool| {
            let ok = v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) && v <= 10.0;
            if ok {
                Ok(())
            } else {
                let bound = if zero_ok { "≥ 0" } else { "> 0" };
                Err(Error::invalid(
                    origin,
                    field,
                    v,
                    format!("a length in m, {bound} and ≤ 10"),
                ))
            }
        };
        positive("clearance", self.clearance, false)?;
        positive("stride", self.stride, false)?;
        positive("spread", self.spread, false)?;
        positive("margin", self.margin, true)?;
        for (field, v, min) in [
            ("shift_substeps", self.shift_substeps, 1),
            ("swing_substeps", self.swing_substeps, 4),
            ("settle_substeps", self.settle_substeps, 1),
        ] {
            if !(min..=1000).contains(&v) {
                return Err(Error::invalid(
                    origin,
                    field,
                    v,
                    format!("an integer ≥ {min} and ≤ 1000"),
                ));
            }
        }
        Ok(())
    }
}

/// What a foot does at a sub-step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FootPhase {
    /// On its foothold, fixed; part of the support polygon.
    Stance,
    /// Rising vertically from its foothold, below the clearance height.
    Lift,
    /// In the air at or above the clearance height.
    Swing,
    /// Descending vertically onto its foothold, below the clearance height.
    Land,
}

/// What the body does at a sub-step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SubStepKind {
    /// A coarse knot of the plan (the plan's own state).
    Knot,
    /// The body shifts the centre of mass before a swing.
    Shift,
    /// One leg swings.
    Swing,
    /// The body moves to the next knot's box position.
    Settle,
}

/// One leg at one sub-step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegSample {
    /// Unit index l.
    pub unit: usize,
    /// Stance, lift, swing or land.
    pub phase: FootPhase,
    /// p_f: the foot (the origin of frame 0, or of frame 7 for a leg
    /// latched by its base), m.
    pub foot: V3,
    /// R₀: orientation of the unit's frame 0 (rows).
    pub base_rotation: M3,
    /// θ₁…θ₆, rad (unwrapped; the latch gauge of `motion::unit_motion`).
    pub angles: Angles,
    /// The unit's 8 frame origins, base to tip: forward kinematics of
    /// (`points[0]`, R₀, θ), m.
    pub points: Vec<V3>,
}

/// One sub-step of a refined segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubStep {
    /// Time, s (the plan's time axis).
    pub time: f64,
    /// The plan knot this sub-step is, if any.
    pub knot: Option<usize>,
    /// Knot, shift, swing or settle.
    pub kind: SubStepKind,
    /// The unit whose foot is off the ground, if any.
    pub swing_unit: Option<usize>,
    /// p_B: the box centre, m.
    pub body: V3,
    /// c: centre of mass of the box and the four legs, m.
    pub com: V3,
    /// Signed distance of c's ground projection to the support polygon of
    /// the stance feet, m (positive inside).
    pub margin: f64,
    /// One per leg, in [`GaitSegment::legs`] order.
    pub legs: Vec<LegSample>,
}

/// A leg of a segment: a unit latched by one end to a box face; its other
/// end is the foot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitLeg {
    /// Unit index l.
    pub unit: usize,
    /// Box face s (0…3 = +x, −x, +y, −y).
    pub face: usize,
    /// The end latched to the face (default `tip`: the base is the foot).
    #[serde(default = "tip")]
    pub latch: EndName,
}

fn tip() -> EndName {
    EndName::Tip
}

impl GaitLeg {
    /// Index of the foot among the unit's 8 frames: 0 when the tip is
    /// latched, 7 when the base is.
    pub fn foot_frame(&self) -> usize {
        match self.latch {
            EndName::Tip => 0,
            EndName::Base => FRAMES - 1,
        }
    }
}

/// F = Rot(z, π): the frame of a link seen from its other end (x and y
/// flipped, z kept).
const FLIP: M3 = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];

/// Whether the unit reads the same from either end (link lengths and
/// joint kinds mirror), so that a chain can be reversed
/// ([`reverse_chain`]).
pub fn symmetric_unit(robot: &Robot) -> bool {
    let n = robot.link_lengths.len();
    (0..n).all(|j| robot.link_lengths[j] == robot.link_lengths[n - 1 - j])
        && (1..=JOINTS).all(|k| joint_is_twist(robot, k) == joint_is_twist(robot, FRAMES - 1 - k))
}

/// A symmetric unit's chain read from its other end: for frame 0 at
/// `base` with angles θ (rotation of frame 6 `last`), the reversed chain
/// has frame 0 at the old frame 7 with R′₀ = R₆·F and
/// θ′_k = ±θ_{7−k} (− for a bend, + for a twist joint), so that
/// p′_j = p_{7−j}. The map is its own inverse. The robot must be
/// [`symmetric_unit`].
pub fn reverse_chain(robot: &Robot, last: &M3, angles: &Angles) -> (M3, Angles) {
    let reversed = std::array::from_fn(|i| {
        let m = JOINTS - i;
        if joint_is_twist(robot, m) {
            angles[m - 1]
        } else {
            -angles[m - 1]
        }
    });
    (mul(last, &FLIP), reversed)
}

/// One refined quadruped segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitSegment {
    /// Box index.
    #[serde(rename = "box")]
    pub box_index: usize,
    /// First and last knot of the segment.
    pub first_knot: usize,
    /// Last knot (inclusive).
    pub last_knot: usize,
    /// The four legs, by unit index.
    pub legs: Vec<GaitLeg>,
    /// The crawl order (units, cyclic); every cycle starts with `order[0]`.
    pub order: Vec<usize>,
    /// Crawl cycles per coarse step t → t+1, first_knot ≤ t < last_knot.
    pub cycles: Vec<usize>,
    /// Swings over the segment.
    pub swings: usize,
    /// The sub-steps, in time order; the first and the last are knots.
    pub substeps: Vec<SubStep>,
}

/// Figures of a refinement run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitSummary {
    /// Sub-steps over all segments.
    pub substeps: usize,
    /// Swings over all segments.
    pub swings: usize,
    /// Smallest stability margin over all sub-steps, m.
    pub min_margin: f64,
    /// Largest |Δθ|/Δt between consecutive sub-steps, rad/s.
    pub max_joint_speed: f64,
    /// `robot.joint_speed`, rad/s (reported, not enforced).
    pub joint_speed_limit: f64,
    /// Wall-clock time of the refinement, s.
    pub seconds: f64,
}

/// A refined gait (`gait.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gait {
    /// [`GAIT_VERSION`].
    pub version: u32,
    /// Name of the plan's scenario.
    pub scenario: String,
    /// The settings it was refined with.
    pub settings: GaitSettings,
    /// One per quadruped segment, in time order.
    pub segments: Vec<GaitSegment>,
    /// Figures of the run.
    pub summary: GaitSummary,
}

/// A quadruped segment of a plan, before refinement.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Segment {
    /// Box index.
    pub box_index: usize,
    /// First knot.
    pub first_knot: usize,
    /// Last knot (inclusive, > `first_knot`).
    pub last_knot: usize,
    /// The four legs, sorted by unit index.
    pub legs: Vec<GaitLeg>,
}

/// The four legs under box `b` at knot `t` (latched by one end, sorted by unit),
/// or `None` when the box is not a quadruped body on four such legs.
fn legs_at(plan: &Plan, b: usize, t: usize) -> Option<Vec<GaitLeg>> {
    let step = plan.steps.get(t)?;
    if step.boxes.get(b)?.mode != BoxMode::QuadrupedBody {
        return None;
    }
    let mut legs = Vec::new();
    for (l, u) in step.units.iter().enumerate() {
        for c in &u.connections {
            if let Target::BoxAnchor {
                box_index,
                face,
                contact: ContactKind::Leg,
            } = c.to
            {
                if box_index != b {
                    continue;
                }
                let foot = match c.end {
                    EndName::Tip => EndName::Base,
                    EndName::Base => EndName::Tip,
                };
                if u.mode != UnitMode::Leg || u.connection(foot).is_some() {
                    return None;
                }
                legs.push(GaitLeg {
                    unit: l,
                    face,
                    latch: c.end,
                });
            }
        }
    }
    let mut faces: Vec<usize> = legs.iter().map(|g| g.face).collect();
    faces.sort_unstable();
    faces.dedup();
    (legs.len() == 4 && faces.len() == 4).then_some(legs)
}

/// The quadruped segments of a plan ([`Segment`]), in time order.
pub fn quadruped_segments(plan: &Plan) -> Vec<Segment> {
    let mut out = Vec::new();
    for b in 0..plan.scenario.boxes.len() {
        let mut t = 0;
        while t < plan.steps.len() {
            let Some(legs) = legs_at(plan, b, t) else {
                t += 1;
                continue;
            };
            let mut last = t;
            while legs_at(plan, b, last + 1).as_ref() == Some(&legs) {
                last += 1;
            }
            if last > t {
                out.push(Segment {
                    box_index: b,
                    first_knot: t,
                    last_knot: last,
                    legs,
                });
            }
            t = last + 1;
        }
    }
    out.sort_by_key(|s| (s.first_knot, s.box_index));
    out
}

/// "stable at knots 0–5, quadruped_body at 6–8, …" for box `b`.
fn mode_runs(plan: &Plan, b: usize) -> String {
    let modes: Vec<Option<BoxMode>> = plan
        .steps
        .iter()
        .map(|s| s.boxes.get(b).map(|x| x.mode))
        .collect();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < modes.len() {
        let mut j = i;
        while j + 1 < modes.len() && modes[j + 1] == modes[i] {
            j += 1;
        }
        let name = modes[i].map_or("?".to_string(), |m| {
            serde_json::to_value(m)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default()
        });
        runs.push(if i == j {
            format!("{name} at knot {i}")
        } else {
            format!("{name} at knots {i}–{j}")
        });
        i = j + 1;
    }
    runs.join(", ")
}

/// The error for a plan without a quadruped segment: names what is missing
/// and the box modes the plan has.
fn no_segment_error(plan: &Plan) -> Error {
    let boxes: Vec<String> = plan
        .scenario
        .boxes
        .iter()
        .enumerate()
        .map(|(b, x)| format!("box `{}`: {}", x.name, mode_runs(plan, b)))
        .collect();
    Error::Plan(format!(
        "no quadruped segment to refine in plan `{}`: gait refinement needs two or more \
         consecutive knots at which a box is in `quadruped_body` mode on the same four `leg` \
         units, each latched to a side face by one end (the other is the foot); {}",
        plan.scenario.name,
        if boxes.is_empty() {
            "the plan has no box".to_string()
        } else {
            boxes.join("; ")
        }
    ))
}

/// Refines every quadruped segment of a well-formed plan into a crawl gait
/// (module doc). Errors: invalid settings, a plan without a quadruped
/// segment (the message names what is missing), and a segment no crawl
/// order can walk (a leg out of reach, a margin below 0; the message
/// names the knot, the leg and why).
pub fn refine_gait(plan: &Plan, settings: &GaitSettings) -> Result<Gait> {
    settings.validate()?;
    crate::motion::joint_angles::check_robot_shape(&plan.scenario.robot)?;
    let start = Instant::now();
    let segments = quadruped_segments(plan);
    if segments.is_empty() {
        return Err(no_segment_error(plan));
    }
    let motions = crate::motion::plan_motions(plan)?;
    let refined = segments
        .iter()
        .map(|s| crawl::refine_segment(plan, &motions, s, settings))
        .collect::<Result<Vec<_>>>()?;
    let all = || refined.iter().flat_map(|s| &s.substeps);
    let swings = refined.iter().map(|s| s.swings).sum();
    let summary = GaitSummary {
        substeps: all().count(),
        swings,
        min_margin: all().map(|s| s.margin).fold(f64::INFINITY, f64::min),
        max_joint_speed: refined.iter().map(max_joint_speed).fold(0.0, f64::max),
        joint_speed_limit: plan.scenario.robot.joint_speed,
        seconds: start.elapsed().as_secs_f64(),
    };
    Ok(Gait {
        version: GAIT_VERSION,
        scenario: plan.scenario.name.clone(),
        settings: settings.clone(),
        segments: refined,
        summary,
    })
}

/// Largest |Δθ_k|/Δt of any leg and joint between consecutive sub-steps.
pub fn max_joint_speed(segment: &GaitSegment) -> f64 {
    segment
        .substeps
        .windows(2)
        .flat_map(|w| {
            let dt = w[1].time - w[0].time;
            w[0].legs.iter().zip(&w[1].legs).flat_map(move |(a, b)| {
                (0..a.angles.len()).map(move |k| (b.angles[k] - a.angles[k]).abs() / dt)
            })
        })
        .fold(0.0, f64::max)
}

/// Writes `gait.json` into `dir` atomically; returns its path.
pub fn write_gait(dir: &Path, gait: &Gait) -> Result<PathBuf> {
    let path = dir.join(GAIT_FILE);
    let text = serde_json::to_string_pretty(gait).map_err(|e| Error::Plan(e.to_string()))?;
    write_atomic(&path, text.as_bytes())?;
    Ok(path)
}

/// Reads a gait file.
pub fn read_gait(path: &Path) -> Result<Gait> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|e| {
        Error::Plan(format!(
            "{}:{}:{}: {e}",
            path.display(),
            e.line(),
            e.column().max(1)
        ))
    })
}

/// The gait next to a plan (`DIR/gait.json` for `DIR/plan.json`), if that
/// file exists.
pub fn gait_beside(plan_path: &Path) -> Option<PathBuf> {
    crate::output::file_beside(plan_path, GAIT_FILE)
}

/// What [`refine_and_write`] produced.
#[derive(Debug, Clone)]
pub struct Refined {
    /// The gait.
    pub gait: Gait,
    /// The independent check of it (`check::gait`).
    pub check: crate::check::gait::GaitCheckReport,
    /// The files written: gait.json, then viewer.html.
    pub files: Vec<PathBuf>,
}

/// Refines a plan's gait ([`refine_gait`]), checks it
/// (`check::gait::check_gait`, tolerance 1e-6) and writes `dir/gait.json`
/// and `dir/viewer.html` (the viewer plays the gait), each atomically.
pub fn refine_and_write(plan: &Plan, dir: &Path, settings: &GaitSettings) -> Result<Refined> {
    plan.scenario.validate("plan.scenario")?;
    let gait = refine_gait(plan, settings)?;
    let check = crate::check::gait::check_gait(plan, &gait, 1e-6);
    let mut files = vec![write_gait(dir, &gait)?];
    let html = dir.join("viewer.html");
    write_atomic(
        &html,
        crate::output::viewer::viewer_html_with_gait(plan, Some(&gait))?.as_bytes(),
    )?;
    files.push(html);
    Ok(Refined { gait, check, files })
}

/// A few lines on a gait: per segment the knots, legs, order, cycles and
/// sub-steps, then the summary.
pub fn describe(gait: &Gait) -> String {
    let mut out = String::new();
    for s in &gait.segments {
        out.push_str(&format!(
            "segment: box {} on units {:?} at knots {}–{}: crawl order {:?}, cycles per step {:?}, {} sub-steps\n",
            s.box_index,
            s.legs.iter().map(|l| l.unit).collect::<Vec<_>>(),
            s.first_knot,
            s.last_knot,
            s.order,
            s.cycles,
            s.substeps.len()
        ));
    }
    let m = &gait.summary;
    out.push_str(&format!(
        "gait: {} sub-steps, {} swings, min stability margin {:.4} m, max joint speed {:.3} rad/s (limit {}), refined in {:.2} s",
        m.substeps, m.swings, m.min_margin, m.max_joint_speed, m.joint_speed_limit, m.seconds
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::v3::dist;
    use crate::motion::rotation::{about, Axis};
    use crate::motion::{forward_kinematics, Pose};

    #[test]
    fn a_reversed_chain_has_the_same_points_read_from_the_other_end() {
        let robot = Robot::default();
        assert!(symmetric_unit(&robot));
        let base = Pose {
            position: [0.3, -0.2, 0.1],
            rotation: mul(&about(Axis::Z, 0.7), &about(Axis::X, -0.4)),
        };
        let angles = [0.3, -1.1, 0.8, 0.5, -0.6, 2.9];
        let frames = forward_kinematics(&robot, &base, &angles);
        let (rotation, reversed) = reverse_chain(&robot, &frames[FRAMES - 2].rotation, &angles);
        let back = forward_kinematics(
            &robot,
            &Pose {
                position: frames[FRAMES - 1].position,
                rotation,
            },
            &reversed,
        );
        for j in 0..FRAMES {
            assert!(dist(back[j].position, frames[FRAMES - 1 - j].position) < 1e-12);
        }
        // R′_j = R_{6−j}·F for the links.
        for j in 0..FRAMES - 1 {
            let want = mul(&frames[FRAMES - 2 - j].rotation, &FLIP);
            for r in 0..3 {
                assert!(dist(back[j].rotation[r], want[r]) < 1e-12);
            }
        }
        // Its own inverse.
        let (r0, again) = reverse_chain(&robot, &back[FRAMES - 2].rotation, &reversed);
        assert!(angles
            .iter()
            .zip(&again)
            .all(|(a, b)| (a - b).abs() < 1e-15));
        for r in 0..3 {
            assert!(dist(r0[r], base.rotation[r]) < 1e-12);
        }
        let mut lopsided = robot.clone();
        lopsided.link_lengths[0] = 0.06;
        assert!(!symmetric_unit(&lopsided));
    }
}
