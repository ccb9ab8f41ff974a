//! Scenario files: parsing (TOML, unknown fields rejected), validation with
//! errors naming the field and the valid range, and the built-in paper
//! scenarios shipped under `scenarios/`.

mod builtin;
mod flags;
mod locate;
mod rules;
mod validate;

pub use builtin::{builtin, builtin_names, BuiltinScenario};
pub use flags::FLAG_GRAMMAR;
pub use rules::{
    Condition, Counted, EndSpec, LatchPattern, LatchTarget, LatchTo, ResolvedRule, RuleKind,
    RuleSubject, RuleTarget, UserRule,
};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Origin, Result};

/// A planning problem: environment, anchors, boxes, units, horizon and limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name, used for the default output directory.
    pub name: String,
    /// One-line description shown by `limms scenarios`.
    #[serde(default)]
    pub description: String,
    /// Number of knots (time steps) T ≥ 2; knot 0 is the start state.
    pub horizon: usize,
    /// Step durations Δt in seconds: one number for all T−1 steps or a list of T−1.
    pub dt: StepDurations,
    /// Physical limits.
    #[serde(default)]
    pub limits: Limits,
    /// Robot geometry; the defaults are the LIMMS prototype.
    #[serde(default)]
    pub robot: Robot,
    /// Convex free-space regions; every box corner and joint point lies in one.
    pub regions: Vec<Region>,
    /// Latch points on walls and the ground.
    #[serde(default)]
    pub anchors: Vec<Anchor>,
    /// Boxes to move.
    pub boxes: Vec<BoxSpec>,
    /// The LIMMS units.
    pub units: Units,
    /// Objective weights.
    #[serde(default)]
    pub objective: ObjectiveWeights,
    /// User rules that must hold (`[[require]]`): modes, latches, counts,
    /// a gait.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub require: Vec<UserRule>,
    /// User rules that must not hold (`[[forbid]]`): modes, latches.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub forbid: Vec<UserRule>,
}

/// Step durations: a single Δt or one per step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum StepDurations {
    /// The same Δt for every step.
    Uniform(f64),
    /// One Δt per step (T − 1 entries).
    PerStep(Vec<f64>),
}

/// Physical limits (paper values as defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Limits {
    /// f_max: bound on the norm of every contact force, N (default 20).
    pub force_max: f64,
    /// μ: friction coefficient of a foot on the ground (default 0.6).
    pub friction: f64,
    /// ΔP/Δt: speed of a free (wheeled) unit's base on the ground, m/s (default 0.5).
    pub ground_speed: f64,
    /// Speed bound of every joint point of every unit, m/s (default 4; an
    /// assumption: 2 rad/s joints on a ≤ 1 m chain).
    pub point_speed: f64,
    /// τ_max: bound on the norm of the moment a latch transmits to a box, N·m (default 5).
    pub latch_moment_max: f64,
    /// n: minimum number of knots a connection is kept once made (default 3).
    pub continuity: usize,
    /// g: gravitational acceleration, m/s² (default 9.81).
    pub gravity: f64,
    /// Bound on the speed of every box, m/s: its velocity v at every knot and
    /// the velocity v⁻ it arrives with at the next one (default: none, so a
    /// box may be thrown). Set it for boxes that must be carried or placed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub box_speed: Option<f64>,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            force_max: 20.0,
            friction: 0.6,
            ground_speed: 0.5,
            point_speed: 4.0,
            latch_moment_max: 5.0,
            continuity: 3,
            gravity: 9.81,
            box_speed: None,
        }
    }
}

/// Kind of a revolute joint, relative to the link it follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointAxis {
    /// Rotation about the link axis (local x).
    Twist,
    /// Rotation about the local z axis, perpendicular to the link; all bend
    /// joints of a chain without a twist between them stay parallel.
    Bend,
}

/// The LIMMS unit: a symmetric 7-link, 6-joint chain with a latch at both ends.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Robot {
    /// The 7 link lengths from base latch to tip latch, m.
    pub link_lengths: Vec<f64>,
    /// The 6 joint axes (joints 1..6). The real prototype's axes are not public.
    pub joint_axes: Vec<JointAxis>,
    /// Unit mass, kg.
    pub mass: f64,
    /// m_j: mass of each of the 7 links, kg, for the static joint torques.
    /// Optional: the real mass distribution is not public, so by default
    /// (absent) `mass` is spread over the links in proportion to their
    /// lengths, m_j = mass · ℓ_j / Σℓ, each at its link's midpoint
    /// ([`Robot::link_mass`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub link_masses: Option<Vec<f64>>,
    /// Joint speed limit, rad/s.
    pub joint_speed: f64,
    /// Joint torque limit, N·m.
    pub joint_torque: f64,
}

impl Default for Robot {
    fn default() -> Self {
        Robot {
            link_lengths: vec![0.05, 0.074, 0.33, 0.078, 0.33, 0.074, 0.05],
            joint_axes: vec![
                JointAxis::Twist,
                JointAxis::Bend,
                JointAxis::Bend,
                JointAxis::Bend,
                JointAxis::Bend,
                JointAxis::Twist,
            ],
            mass: 4.14,
            link_masses: None,
            joint_speed: 2.0,
            joint_torque: 31.0,
        }
    }
}

impl Robot {
    /// m_j: mass of link `j` (0..7), kg: `link_masses[j]` when given, else
    /// the length share of the unit mass, mass · ℓ_j / Σℓ.
    pub fn link_mass(&self, j: usize) -> f64 {
        match &self.link_masses {
            Some(m) => m[j],
            None => self.mass * self.link_lengths[j] / self.link_lengths.iter().sum::<f64>(),
        }
    }
}

/// What a region's bottom face is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RegionKind {
    /// The bottom face is a floor: a box may rest on it, a foot may push on it.
    Ground,
    /// Free space without support.
    Air,
}

/// A convex polytope given by its vertices, or by `min` / `max` corners.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shape {
    /// Vertices of the convex hull (at least 4, not coplanar).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<[f64; 3]>>,
    /// Lower corner of an axis-aligned box (with `max`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<[f64; 3]>,
    /// Upper corner of an axis-aligned box (with `min`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<[f64; 3]>,
}

/// A convex free-space region of the environment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    /// Name used in messages and the viewer.
    pub name: String,
    /// Ground (has a floor) or air.
    pub kind: RegionKind,
    /// Geometry.
    #[serde(flatten)]
    pub shape: Shape,
}

/// Surface an anchor is mounted on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Surface {
    /// A wall.
    Wall,
    /// The ground.
    Ground,
}

/// A latch point fixed in the environment (s_w in the paper).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Anchor {
    /// Name, e.g. `w1`.
    pub name: String,
    /// Position of the latch point, m.
    pub position: [f64; 3],
    /// Outward unit normal of the surface (pointing into free space).
    pub normal: [f64; 3],
    /// Wall or ground.
    pub surface: Surface,
}

/// Mode a box must have at the final knot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GoalMode {
    /// Resting on the floor of the goal region.
    Stable,
    /// Any mode.
    Any,
}

/// Where a box has to go.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// Goal region: the whole box must be inside at the final knot.
    #[serde(flatten)]
    pub shape: Shape,
    /// `true` (default): being in the goal is a constraint; `false`: only the cost.
    #[serde(default = "default_true")]
    pub required: bool,
    /// Mode required at the final knot (default `any`).
    #[serde(default = "default_goal_mode")]
    pub mode: GoalMode,
}

fn default_true() -> bool {
    true
}

fn default_goal_mode() -> GoalMode {
    GoalMode::Any
}

fn default_box_size() -> [f64; 3] {
    [0.3, 0.3, 0.3]
}

/// A box (B in the paper): does not rotate, 4 anchors at its side-face centres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Name.
    pub name: String,
    /// Edge lengths, m (default 0.3 cube).
    #[serde(default = "default_box_size")]
    pub size: [f64; 3],
    /// Mass, kg.
    pub mass: f64,
    /// Centre at knot 0; the box starts at rest (stable).
    pub start: [f64; 3],
    /// Goal.
    pub goal: Goal,
}

/// The LIMMS units of the scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Units {
    /// Number of units L.
    pub count: usize,
    /// Every joint point of every unit lies in this region at knot 0, with the
    /// units in free mode (base end on the ground).
    pub start_region: Shape,
}

/// Weights of the objective.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObjectiveWeights {
    /// Weight of the L1 distance of the final box centre to the goal centre (per m).
    pub goal_distance: f64,
    /// Weight of the L1 force effort (per unit of f / f_max, summed over contacts and knots).
    pub force_effort: f64,
}

impl Default for ObjectiveWeights {
    fn default() -> Self {
        ObjectiveWeights {
            goal_distance: 1.0,
            force_effort: 0.01,
        }
    }
}

impl Scenario {
    /// Parses and validates a scenario from TOML text; `origin` names it in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Scenario> {
        let source = locate::Source::new(text);
        let scenario: Scenario = toml::from_str(text).map_err(|e| {
            let offset = e.span().map(|r| r.start);
            Error::Parse {
                origin: Origin {
                    name: origin.to_string(),
                    position: offset.map(|o| source.position(o)),
                },
                field: offset.and_then(|o| source.field_at(o)),
                message: e.message().trim_end().replace('\n', " "),
            }
        })?;
        scenario.validate(origin).map_err(|e| source.place(e))?;
        Ok(scenario)
    }

    /// Loads a built-in scenario by name, or a TOML file by path.
    pub fn load(name_or_path: &str) -> Result<Scenario> {
        if let Some(b) = builtin(name_or_path) {
            return Scenario::from_toml(b.toml, b.name);
        }
        let path = std::path::Path::new(name_or_path);
        if !path.exists() {
            return Err(Error::Invalid {
                origin: Origin::new(name_or_path),
                field: crate::error::InvalidField {
                    field: "SCENARIO".into(),
                    value: format!("`{name_or_path}`"),
                    expected: format!(
                        "a built-in scenario ({}) or the path of a TOML file",
                        builtin_names().join(", ")
                    ),
                },
            });
        }
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Scenario::from_toml(&text, &path.display().to_string())
    }

    /// Validates every value; errors name the field and the valid range.
    pub fn validate(&self, origin: &str) -> Result<()> {
        validate::validate(self, origin)
    }

    /// Step durations Δt[t] for t = 0..T−2.
    pub fn step_durations(&self) -> Vec<f64> {
        match &self.dt {
            StepDurations::Uniform(d) => vec![*d; self.horizon.saturating_sub(1)],
            StepDurations::PerStep(v) => v.clone(),
        }
    }
}
