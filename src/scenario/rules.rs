//! User constraints on modes: `[[require]]` and `[[forbid]]` entries of a
//! scenario. Each names a unit (by index) or a box (by name), a mode and an
//! optional range of knots; the MIP fixes the mode binaries accordingly and
//! the checker verifies the plan honours them.

use serde::de::IntoDeserializer;
use serde::{Deserialize, Serialize};

use super::Scenario;
use crate::error::{Error, Result};
use crate::formulation::{BoxMode, UnitMode};

/// A user constraint on the mode of one unit or one box over a range of knots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeRule {
    /// The unit it applies to (index from 0); give this or `box`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<usize>,
    /// The box it applies to (by name); give this or `unit`.
    #[serde(rename = "box", default, skip_serializing_if = "Option::is_none")]
    pub box_name: Option<String>,
    /// A box mode (`stable`, `free`, `manipulated`, `quadruped_body`) with
    /// `box`, or a unit mode (`free`, `arm`, `add_arm`, `leg`, `add_leg`)
    /// with `unit`.
    pub mode: String,
    /// Knots `[first, last]`, inclusive; default every knot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<[usize; 2]>,
}

/// A [`ModeRule`] resolved against its scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleTarget {
    /// Unit index and mode.
    Unit(usize, UnitMode),
    /// Box index and mode.
    Box(usize, BoxMode),
}

/// Whether a rule demands or excludes its mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleKind {
    /// `[[require]]`: the mode holds at every knot of the range.
    Require,
    /// `[[forbid]]`: the mode holds at no knot of the range.
    Forbid,
}

impl RuleKind {
    /// The TOML array name.
    pub fn section(self) -> &'static str {
        match self {
            RuleKind::Require => "require",
            RuleKind::Forbid => "forbid",
        }
    }
}

/// A validated rule: what it constrains and over which knots.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResolvedRule {
    /// Require or forbid.
    pub kind: RuleKind,
    /// Position in its array (for messages: `forbid[0]`).
    pub index: usize,
    /// The unit or box and the mode.
    pub target: RuleTarget,
    /// First and last knot, inclusive.
    pub first: usize,
    /// Last knot, inclusive.
    pub last: usize,
}

impl ResolvedRule {
    /// `forbid[0]`-style label.
    pub fn label(&self) -> String {
        format!("{}[{}]", self.kind.section(), self.index)
    }

    /// Whether the rule covers every knot of a horizon of `t_n` knots.
    pub fn covers_all(&self, t_n: usize) -> bool {
        self.first == 0 && self.last + 1 >= t_n
    }
}

fn parse_mode<'de, T: Deserialize<'de>>(name: &'de str) -> Option<T> {
    let d: serde::de::value::StrDeserializer<'de, serde::de::value::Error> =
        name.into_deserializer();
    T::deserialize(d).ok()
}

impl ModeRule {
    /// Checks the rule against `s` and resolves names; errors name the field.
    pub fn resolve(
        &self,
        s: &Scenario,
        kind: RuleKind,
        index: usize,
        origin: &str,
    ) -> Result<ResolvedRule> {
        let field = |f: &str| format!("{}[{index}].{f}", kind.section());
        let target = match (self.unit, &self.box_name) {
            (Some(l), None) => {
                if l >= s.units.count {
                    return Err(Error::invalid(
                        origin,
                        field("unit"),
                        l,
                        format!("a unit index below units.count = {}", s.units.count),
                    ));
                }
                let mode = parse_mode::<UnitMode>(&self.mode).ok_or_else(|| {
                    Error::invalid(
                        origin,
                        field("mode"),
                        format!("\"{}\"", self.mode),
                        "a unit mode: free, arm, add_arm, leg or add_leg",
                    )
                })?;
                RuleTarget::Unit(l, mode)
            }
            (None, Some(name)) => {
                let b = s
                    .boxes
                    .iter()
                    .position(|b| &b.name == name)
                    .ok_or_else(|| {
                        let names: Vec<&str> = s.boxes.iter().map(|b| b.name.as_str()).collect();
                        Error::invalid(
                            origin,
                            field("box"),
                            format!("\"{name}\""),
                            format!("the name of a box: {}", names.join(", ")),
                        )
                    })?;
                let mode = parse_mode::<BoxMode>(&self.mode).ok_or_else(|| {
                    Error::invalid(
                        origin,
                        field("mode"),
                        format!("\"{}\"", self.mode),
                        "a box mode: stable, free, manipulated or quadruped_body",
                    )
                })?;
                RuleTarget::Box(b, mode)
            }
            _ => {
                return Err(Error::invalid(
                    origin,
                    field("unit"),
                    format!("unit = {:?}, box = {:?}", self.unit, self.box_name),
                    "exactly one of `unit` (an index) or `box` (a name)",
                ))
            }
        };
        let (first, last) = match self.steps {
            None => (0, s.horizon.saturating_sub(1)),
            Some([a, b]) => {
                if a > b || b >= s.horizon {
                    return Err(Error::invalid(
                        origin,
                        field("steps"),
                        format!("[{a}, {b}]"),
                        format!(
                            "[first, last] with first ≤ last ≤ {} (horizon − 1)",
                            s.horizon.saturating_sub(1)
                        ),
                    ));
                }
                (a, b)
            }
        };
        Ok(ResolvedRule {
            kind,
            index,
            target,
            first,
            last,
        })
    }
}

impl Scenario {
    /// Every `[[require]]` and `[[forbid]]` entry, validated and resolved.
    pub fn mode_rules(&self, origin: &str) -> Result<Vec<ResolvedRule>> {
        let mut out = Vec::new();
        for (kind, list) in [
            (RuleKind::Require, &self.require),
            (RuleKind::Forbid, &self.forbid),
        ] {
            for (i, r) in list.iter().enumerate() {
                out.push(r.resolve(self, kind, i, origin)?);
            }
        }
        Ok(out)
    }
}
