//! User rules: the `[[require]]` and `[[forbid]]` entries of a scenario (and
//! the `--require` / `--forbid` flags of the CLI, see [`super::flags`]).
//!
//! One entry states one of five things over an optional range of knots
//! (`steps = [first, last]`, inclusive), optionally only at the knots where a
//! condition holds (`when = { box = "box", mode = "quadruped_body" }`):
//!
//! | entry | `[[require]]` | `[[forbid]]` |
//! |---|---|---|
//! | `unit` or `box` + `mode` / `modes` | the mode is one of `modes` | the mode is none of `modes` |
//! | `unit`?, `end`?, `to` (a latch) | some matching connection is made | no matching connection is made |
//! | `count`, `at_least`?, `at_most`? | the number of units in mode `count` (or `swinging`) is in range | — |
//! | `gait = [units]` | legs swing one at a time, in this cyclic order | — |
//!
//! A unit is *swinging* at a knot when it is in leg mode and its foot stands
//! on nothing: no end in ground contact and no add-leg latched to it (such a
//! leg carries no force). The rules become MIP constraints
//! ([`crate::formulation::mip`]), and `limms check` verifies them on the plan.

use serde::de::IntoDeserializer;
use serde::{Deserialize, Serialize};

use super::Scenario;
use crate::error::{Error, Result};
use crate::formulation::{BoxMode, ContactKind, UnitMode};
use crate::model::{End, BOX_FACES, FACE_NAMES};

/// One `[[require]]` / `[[forbid]]` entry as written (see the module doc).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UserRule {
    /// The unit (index from 0) a mode rule is about, or the unit whose end a
    /// latch rule is about (omitted there: any unit).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<usize>,
    /// The box (by name) a mode rule is about.
    #[serde(rename = "box", default, skip_serializing_if = "Option::is_none")]
    pub box_name: Option<String>,
    /// One mode: a box mode (`stable`, `free`, `manipulated`,
    /// `quadruped_body`) with `box`, a unit mode (`free`, `arm`, `add_arm`,
    /// `leg`, `add_leg`, `mounted`) with `unit`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<String>,
    /// A set of modes (instead of `mode`): require = allowed set, forbid =
    /// excluded set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes: Option<Vec<String>>,
    /// Latch rule: which end of `unit` (default `any`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end: Option<EndSpec>,
    /// Latch rule: what the end is latched to.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<LatchTarget>,
    /// Count rule: a unit mode, or `swinging`, whose units are counted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub count: Option<String>,
    /// Count rule: at least this many units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_least: Option<usize>,
    /// Count rule: at most this many units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_most: Option<usize>,
    /// Gait rule: the crawl order, a cyclic list of distinct units. At most
    /// one of them swings at a knot, and after unit `gait[i]` has swung the
    /// next to swing is `gait[i + 1]` (then `gait[0]` again).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gait: Option<Vec<usize>>,
    /// The rule applies only at the knots where this mode holds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub when: Option<Condition>,
    /// Knots `[first, last]`, inclusive; default every knot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<[usize; 2]>,
    /// Set by the CLI for a rule given as a flag (e.g. `--forbid #1`); it
    /// names the rule in messages instead of its position in the array.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flag: Option<String>,
}

/// An end of a unit, or either.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EndSpec {
    /// Frame 0.
    Base,
    /// Frame 7.
    Tip,
    /// Either end.
    Any,
}

impl EndSpec {
    /// The end, `None` for `any`.
    pub fn end(self) -> Option<End> {
        match self {
            EndSpec::Base => Some(End::Base),
            EndSpec::Tip => Some(End::Tip),
            EndSpec::Any => None,
        }
    }
}

/// What a latch rule's end is latched to: give `anchor`, `box` or `unit`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatchTarget {
    /// A wall or ground anchor, by name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anchor: Option<String>,
    /// A box, by name.
    #[serde(rename = "box", default, skip_serializing_if = "Option::is_none")]
    pub box_name: Option<String>,
    /// With `box`: the face 0…3 = +x, −x, +y, −y (default any face).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face: Option<usize>,
    /// With `box`: `arm`, `leg` or `mount` contact (default any).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<ContactKind>,
    /// Another unit (index).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<usize>,
    /// With `unit`: which of its ends (default `any`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end: Option<EndSpec>,
}

/// The condition of a `when` clause: a unit or box in a mode.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// The unit (index); give this or `box`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<usize>,
    /// The box (name); give this or `unit`.
    #[serde(rename = "box", default, skip_serializing_if = "Option::is_none")]
    pub box_name: Option<String>,
    /// The mode.
    pub mode: String,
}

/// A unit or box in one mode (a `when` condition; also what precheck asks
/// a rule about).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleTarget {
    /// Unit index and mode.
    Unit(usize, UnitMode),
    /// Box index and mode.
    Box(usize, BoxMode),
}

/// Whether a rule demands or excludes what it states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleKind {
    /// `[[require]]`: it holds at every knot of the range.
    Require,
    /// `[[forbid]]`: it holds at no knot of the range.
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

/// What a latch rule's end is latched to, resolved to indices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LatchTo {
    /// Wall or ground anchor index.
    Anchor(usize),
    /// A face of a box (`None`: any face / either contact).
    Box {
        /// Box index.
        box_index: usize,
        /// Face, or any.
        face: Option<usize>,
        /// Contact kind, or either.
        contact: Option<ContactKind>,
    },
    /// An end of another unit (`None`: either end).
    Unit {
        /// Unit index.
        unit: usize,
        /// End, or either.
        end: Option<End>,
    },
}

/// The connections a latch rule is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LatchPattern {
    /// The unit whose end latches (`None`: any unit).
    pub unit: Option<usize>,
    /// Its end (`None`: either).
    pub end: Option<End>,
    /// The target.
    pub to: LatchTo,
}

impl LatchPattern {
    /// Whether every connection this pattern matches also matches `other`.
    pub fn within(&self, other: &LatchPattern) -> bool {
        let opt = |mine: Option<usize>, theirs: Option<usize>| theirs.is_none() || mine == theirs;
        let end = |mine: Option<End>, theirs: Option<End>| theirs.is_none() || mine == theirs;
        let to = match (self.to, other.to) {
            (LatchTo::Anchor(a), LatchTo::Anchor(b)) => a == b,
            (
                LatchTo::Box {
                    box_index: a,
                    face: fa,
                    contact: ca,
                },
                LatchTo::Box {
                    box_index: b,
                    face: fb,
                    contact: cb,
                },
            ) => a == b && opt(fa, fb) && (cb.is_none() || ca == cb),
            (LatchTo::Unit { unit: a, end: ea }, LatchTo::Unit { unit: b, end: eb }) => {
                a == b && end(ea, eb)
            }
            _ => false,
        };
        to && opt(self.unit, other.unit) && end(self.end, other.end)
    }
}

/// What a count rule counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Counted {
    /// Units in this mode.
    Mode(UnitMode),
    /// Swinging units: leg mode, foot on nothing (see the module doc).
    Swinging,
}

/// What a resolved rule states.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RuleSubject {
    /// The unit's mode is (require) / is not (forbid) one of these.
    UnitModes(usize, Vec<UnitMode>),
    /// The box's mode is (require) / is not (forbid) one of these.
    BoxModes(usize, Vec<BoxMode>),
    /// Some (require) / no (forbid) connection matches.
    Latch(LatchPattern),
    /// The number of counted units lies in `[at_least, at_most]` (require only).
    Count {
        /// What is counted.
        counted: Counted,
        /// Lower bound (0 when omitted).
        at_least: usize,
        /// Upper bound, if any.
        at_most: Option<usize>,
    },
    /// Crawl order of swinging legs (require only).
    Gait(Vec<usize>),
}

/// A validated rule: what it constrains, where and when.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResolvedRule {
    /// Require or forbid.
    pub kind: RuleKind,
    /// Position in its array.
    pub index: usize,
    /// The CLI flag that gave it (`--forbid #1`), if any.
    pub flag: Option<String>,
    /// What it states.
    pub subject: RuleSubject,
    /// Only at knots where this holds (`None`: every knot of the range).
    pub when: Option<RuleTarget>,
    /// First knot, inclusive.
    pub first: usize,
    /// Last knot, inclusive.
    pub last: usize,
}

fn end_text(e: Option<End>) -> &'static str {
    e.map_or("any", End::name)
}

impl std::fmt::Display for RuleTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            RuleTarget::Unit(l, m) => write!(f, "unit {l} is {}", m.name()),
            RuleTarget::Box(b, m) => write!(f, "box {b} is {}", m.name()),
        }
    }
}

impl ResolvedRule {
    /// `forbid[0]`-style label, or the flag (`--forbid #1`).
    pub fn label(&self) -> String {
        self.flag
            .clone()
            .unwrap_or_else(|| format!("{}[{}]", self.kind.section(), self.index))
    }

    /// Names field `f` of the rule in errors: `require[0].f`, or
    /// `--require #1 (f)` for a flag.
    pub fn field(&self, f: &str) -> String {
        field_name(&self.label(), self.flag.is_some(), f)
    }

    /// The origin of errors about the rule: `origin` for a file rule,
    /// `command line` for a flag.
    pub fn origin<'a>(&self, origin: &'a str) -> &'a str {
        if self.flag.is_some() {
            "command line"
        } else {
            origin
        }
    }

    /// Whether the rule covers every knot of a horizon of `t_n` knots.
    pub fn covers_all(&self, t_n: usize) -> bool {
        self.first == 0 && self.last + 1 >= t_n
    }

    /// Whether the rule, wherever it applies, excludes `target` (a unit or
    /// box mode) unconditionally.
    pub fn excludes(&self, target: RuleTarget) -> bool {
        if self.when.is_some() {
            return false;
        }
        let listed = match (&self.subject, target) {
            (RuleSubject::UnitModes(l, ms), RuleTarget::Unit(u, m)) if *l == u => ms.contains(&m),
            (RuleSubject::BoxModes(b, ms), RuleTarget::Box(c, m)) if *b == c => ms.contains(&m),
            _ => return false,
        };
        match self.kind {
            RuleKind::Require => !listed,
            RuleKind::Forbid => listed,
        }
    }

    /// What the rule states, in words (for messages).
    pub fn describe(&self, s: &Scenario) -> String {
        let neg = self.kind == RuleKind::Forbid;
        let modes = |names: Vec<&str>| {
            let list = names.join(", ");
            match (neg, names.len()) {
                (false, 1) => format!("in {list}"),
                (false, _) => format!("in one of {list}"),
                (true, 1) => format!("never in {list}"),
                (true, _) => format!("in none of {list}"),
            }
        };
        let body = match &self.subject {
            RuleSubject::UnitModes(l, ms) => {
                format!("unit {l} {}", modes(ms.iter().map(|&m| m.name()).collect()))
            }
            RuleSubject::BoxModes(b, ms) => format!(
                "box `{}` {}",
                s.boxes.get(*b).map_or("?", |x| x.name.as_str()),
                modes(ms.iter().map(|&m| m.name()).collect())
            ),
            RuleSubject::Latch(p) => {
                let who = p
                    .unit
                    .map_or_else(|| "any unit".to_string(), |l| format!("unit {l}"));
                let to = match p.to {
                    LatchTo::Anchor(w) => format!(
                        "anchor `{}`",
                        s.anchors.get(w).map_or("?", |a| a.name.as_str())
                    ),
                    LatchTo::Box {
                        box_index,
                        face,
                        contact,
                    } => format!(
                        "box `{}` face {}{}",
                        s.boxes.get(box_index).map_or("?", |x| x.name.as_str()),
                        face.map_or_else(
                            || "any".to_string(),
                            |f| format!("{f} ({})", FACE_NAMES.get(f).copied().unwrap_or("?"))
                        ),
                        contact.map_or("", |c| match c {
                            ContactKind::Arm => " as an arm",
                            ContactKind::Leg => " as a leg",
                            ContactKind::Mount => " as a mount",
                        })
                    ),
                    LatchTo::Unit { unit, end } => {
                        format!("unit {unit} ({} end)", end_text(end))
                    }
                };
                format!(
                    "{who} ({} end) {} latched to {to}",
                    end_text(p.end),
                    if neg { "never" } else { "is" }
                )
            }
            RuleSubject::Count {
                counted,
                at_least,
                at_most,
            } => {
                let what = match counted {
                    Counted::Mode(m) => format!("units in {}", m.name()),
                    Counted::Swinging => "swinging units".to_string(),
                };
                match at_most {
                    Some(hi) if *at_least > 0 => format!("{at_least} to {hi} {what}"),
                    Some(hi) => format!("at most {hi} {what}"),
                    None => format!("at least {at_least} {what}"),
                }
            }
            RuleSubject::Gait(order) => format!(
                "legs swing one at a time in the order {}",
                order
                    .iter()
                    .map(|l| format!("unit {l}"))
                    .collect::<Vec<_>>()
                    .join(" → ")
            ),
        };
        let when = self
            .when
            .map(|c| format!(" whenever {c}"))
            .unwrap_or_default();
        format!("{body} at knots {}..{}{when}", self.first, self.last)
    }
}

fn parse_name<'de, T: Deserialize<'de>>(name: &'de str) -> Option<T> {
    let d: serde::de::value::StrDeserializer<'de, serde::de::value::Error> =
        name.into_deserializer();
    T::deserialize(d).ok()
}

const UNIT_MODES: &str = "a unit mode: free, arm, add_arm, leg, add_leg or mounted";
const BOX_MODES: &str = "a box mode: stable, free, manipulated or quadruped_body";

/// Field `f` of the rule labelled `label`: `require[0].f`, or
/// `--require #1 (f)` for a flag.
fn field_name(label: &str, flag: bool, f: &str) -> String {
    if flag {
        format!("{label} ({f})")
    } else {
        format!("{label}.{f}")
    }
}

/// Names a field of one rule in errors: `require[0].mode`, or
/// `--require #1 (mode)` for a flag.
struct Fields<'a> {
    origin: &'a str,
    prefix: String,
    flag: bool,
}

impl Fields<'_> {
    fn name(&self, f: &str) -> String {
        field_name(&self.prefix, self.flag, f)
    }

    fn err(&self, f: &str, value: impl std::fmt::Display, expected: impl Into<String>) -> Error {
        Error::invalid(self.origin, self.name(f), value, expected)
    }

    fn unit(&self, s: &Scenario, f: &str, l: usize) -> Result<usize> {
        if l < s.units.count {
            Ok(l)
        } else {
            Err(self.err(
                f,
                l,
                format!("a unit index below units.count = {}", s.units.count),
            ))
        }
    }

    fn box_index(&self, s: &Scenario, f: &str, name: &str) -> Result<usize> {
        s.boxes.iter().position(|b| b.name == name).ok_or_else(|| {
            let names: Vec<&str> = s.boxes.iter().map(|b| b.name.as_str()).collect();
            self.err(
                f,
                format!("\"{name}\""),
                format!("the name of a box: {}", names.join(", ")),
            )
        })
    }

    fn unit_mode(&self, f: &str, name: &str) -> Result<UnitMode> {
        parse_name(name).ok_or_else(|| self.err(f, format!("\"{name}\""), UNIT_MODES))
    }

    fn box_mode(&self, f: &str, name: &str) -> Result<BoxMode> {
        parse_name(name).ok_or_else(|| self.err(f, format!("\"{name}\""), BOX_MODES))
    }
}

impl UserRule {
    /// Whether every unit the rule names (`unit`, `to.unit`, `when.unit`,
    /// `gait`) and its `at_least` fit a team of `units` units.
    pub fn fits_team(&self, units: usize) -> bool {
        let mut named = self
            .unit
            .into_iter()
            .chain(self.to.as_ref().and_then(|t| t.unit))
            .chain(self.when.as_ref().and_then(|c| c.unit))
            .chain(self.gait.iter().flatten().copied());
        named.all(|l| l < units) && self.at_least.is_none_or(|n| n <= units)
    }

    /// Checks the rule against `s` and resolves names; errors name the
    /// field, the value and what would be valid.
    pub fn resolve(
        &self,
        s: &Scenario,
        kind: RuleKind,
        index: usize,
        origin: &str,
    ) -> Result<ResolvedRule> {
        let fields = match &self.flag {
            Some(flag) => Fields {
                origin: "command line",
                prefix: flag.clone(),
                flag: true,
            },
            None => Fields {
                origin,
                prefix: format!("{}[{index}]", kind.section()),
                flag: false,
            },
        };
        let fs = &fields;
        let has_modes = self.mode.is_some() || self.modes.is_some();
        let what = [
            has_modes,
            self.to.is_some(),
            self.count.is_some(),
            self.gait.is_some(),
        ];
        if what.iter().filter(|&&w| w).count() != 1 {
            return Err(fs.err(
                "mode",
                format!(
                    "{} of `mode`/`modes`, `to`, `count`, `gait`",
                    what.iter().filter(|&&w| w).count()
                ),
                "exactly one of `mode` or `modes` (a mode rule), `to` (a latch rule), `count` (a count rule) or `gait` (a crawl order)",
            ));
        }
        let stray = |present: bool, f: &str, why: &str| -> Result<()> {
            if present {
                Err(fs.err(f, "given", why.to_string()))
            } else {
                Ok(())
            }
        };
        if self.to.is_none() {
            stray(
                self.end.is_some(),
                "end",
                "no `end` except in a latch rule (with `to`)",
            )?;
        }
        if self.count.is_none() {
            stray(
                self.at_least.is_some() || self.at_most.is_some(),
                if self.at_least.is_some() {
                    "at_least"
                } else {
                    "at_most"
                },
                "`at_least` / `at_most` only in a count rule (with `count`)",
            )?;
        }
        let subject = if has_modes {
            self.mode_subject(s, fs)?
        } else if let Some(to) = &self.to {
            stray(
                self.box_name.is_some(),
                "box",
                "no `box` in a latch rule: the box goes in `to`",
            )?;
            let unit = self.unit.map(|l| fs.unit(s, "unit", l)).transpose()?;
            let to = resolve_target(s, fs, to, unit)?;
            RuleSubject::Latch(LatchPattern {
                unit,
                end: self.end.and_then(EndSpec::end),
                to,
            })
        } else if let Some(name) = &self.count {
            stray(
                self.unit.is_some() || self.box_name.is_some(),
                if self.unit.is_some() { "unit" } else { "box" },
                "no `unit` or `box` in a count rule: it counts every unit",
            )?;
            self.only_required(kind, fs, "count")?;
            let counted = if name == "swinging" {
                Counted::Swinging
            } else {
                Counted::Mode(parse_name(name).ok_or_else(|| {
                    fs.err(
                        "count",
                        format!("\"{name}\""),
                        "a unit mode (free, arm, add_arm, leg, add_leg) or swinging",
                    )
                })?)
            };
            let n = s.units.count;
            let at_least = self.at_least.unwrap_or(0);
            if self.at_least.is_none() && self.at_most.is_none() {
                return Err(fs.err(
                    "at_least",
                    "missing",
                    "`at_least`, `at_most` or both in a count rule",
                ));
            }
            if at_least > n {
                return Err(fs.err("at_least", at_least, format!("a count ≤ units.count = {n}")));
            }
            if let Some(hi) = self.at_most {
                if hi < at_least {
                    return Err(fs.err("at_most", hi, format!("a count ≥ at_least = {at_least}")));
                }
            }
            RuleSubject::Count {
                counted,
                at_least,
                at_most: self.at_most,
            }
        } else {
            let order = self.gait.clone().unwrap_or_default();
            stray(
                self.unit.is_some() || self.box_name.is_some(),
                if self.unit.is_some() { "unit" } else { "box" },
                "no `unit` or `box` in a gait rule: `gait` lists the units",
            )?;
            self.only_required(kind, fs, "gait")?;
            stray(
                self.when.is_some(),
                "when",
                "no `when` in a gait rule: it applies wherever legs swing",
            )?;
            if order.len() < 2 {
                return Err(fs.err(
                    "gait",
                    format!("{order:?}"),
                    "a list of at least 2 distinct unit indices",
                ));
            }
            for (i, &l) in order.iter().enumerate() {
                fs.unit(s, &format!("gait[{i}]"), l)?;
                if order[..i].contains(&l) {
                    return Err(fs.err(
                        &format!("gait[{i}]"),
                        l,
                        "a unit not listed before (the order lists each unit once)",
                    ));
                }
            }
            RuleSubject::Gait(order)
        };
        let when = self
            .when
            .as_ref()
            .map(|c| resolve_condition(s, fs, c))
            .transpose()?;
        let (first, last) = match self.steps {
            None => (0, s.horizon.saturating_sub(1)),
            Some([a, b]) => {
                if a > b || b >= s.horizon {
                    return Err(fs.err(
                        "steps",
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
            flag: self.flag.clone(),
            subject,
            when,
            first,
            last,
        })
    }

    fn only_required(&self, kind: RuleKind, fs: &Fields, f: &str) -> Result<()> {
        if kind == RuleKind::Forbid {
            return Err(fs.err(
                f,
                "in [[forbid]]",
                format!("a `{f}` rule in [[require]] (it states what must hold)"),
            ));
        }
        Ok(())
    }

    fn mode_subject(&self, s: &Scenario, fs: &Fields) -> Result<RuleSubject> {
        let (names, field): (Vec<&str>, &str) = match (&self.mode, &self.modes) {
            (Some(m), None) => (vec![m.as_str()], "mode"),
            (None, Some(ms)) if !ms.is_empty() => {
                (ms.iter().map(String::as_str).collect(), "modes")
            }
            (None, Some(_)) => {
                return Err(fs.err("modes", "[]", "a non-empty list of modes"));
            }
            _ => {
                return Err(fs.err(
                    "modes",
                    "both `mode` and `modes`",
                    "one of `mode` (one mode) or `modes` (a list)",
                ))
            }
        };
        let at = |i: usize| {
            if field == "mode" {
                "mode".to_string()
            } else {
                format!("modes[{i}]")
            }
        };
        match (self.unit, &self.box_name) {
            (Some(l), None) => {
                let l = fs.unit(s, "unit", l)?;
                let ms = names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| fs.unit_mode(&at(i), n))
                    .collect::<Result<_>>()?;
                Ok(RuleSubject::UnitModes(l, ms))
            }
            (None, Some(name)) => {
                let b = fs.box_index(s, "box", name)?;
                let ms = names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| fs.box_mode(&at(i), n))
                    .collect::<Result<_>>()?;
                Ok(RuleSubject::BoxModes(b, ms))
            }
            _ => Err(fs.err(
                "unit",
                format!("unit = {:?}, box = {:?}", self.unit, self.box_name),
                "exactly one of `unit` (an index) or `box` (a name) in a mode rule",
            )),
        }
    }
}

fn resolve_target(
    s: &Scenario,
    fs: &Fields,
    to: &LatchTarget,
    unit: Option<usize>,
) -> Result<LatchTo> {
    let given = [
        to.anchor.is_some(),
        to.box_name.is_some(),
        to.unit.is_some(),
    ];
    if given.iter().filter(|&&g| g).count() != 1 {
        return Err(fs.err(
            "to",
            format!(
                "anchor = {:?}, box = {:?}, unit = {:?}",
                to.anchor, to.box_name, to.unit
            ),
            "exactly one of `anchor` (a name), `box` (a name, with optional `face` and `contact`) or `unit` (an index, with optional `end`)",
        ));
    }
    let box_only = |present: bool, f: &str| -> Result<()> {
        if present && to.box_name.is_none() {
            Err(fs.err(
                &format!("to.{f}"),
                "given",
                format!("`to.{f}` only with `to.box`"),
            ))
        } else {
            Ok(())
        }
    };
    box_only(to.face.is_some(), "face")?;
    box_only(to.contact.is_some(), "contact")?;
    if to.end.is_some() && to.unit.is_none() {
        return Err(fs.err("to.end", "given", "`to.end` only with `to.unit`"));
    }
    if let Some(name) = &to.anchor {
        let w = s
            .anchors
            .iter()
            .position(|a| &a.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = s.anchors.iter().map(|a| a.name.as_str()).collect();
                fs.err(
                    "to.anchor",
                    format!("\"{name}\""),
                    if names.is_empty() {
                        "the name of an anchor, but the scenario has none".to_string()
                    } else {
                        format!("the name of an anchor: {}", names.join(", "))
                    },
                )
            })?;
        return Ok(LatchTo::Anchor(w));
    }
    if let Some(name) = &to.box_name {
        let b = fs.box_index(s, "to.box", name)?;
        if let Some(f) = to.face {
            if f >= BOX_FACES {
                return Err(fs.err("to.face", f, "a face 0, 1, 2 or 3 (+x, −x, +y, −y)"));
            }
        }
        return Ok(LatchTo::Box {
            box_index: b,
            face: to.face,
            contact: to.contact,
        });
    }
    let m = fs.unit(s, "to.unit", to.unit.unwrap_or(0))?;
    if unit == Some(m) {
        return Err(fs.err(
            "to.unit",
            m,
            format!("a unit other than `unit` = {m} (a unit does not latch to itself)"),
        ));
    }
    Ok(LatchTo::Unit {
        unit: m,
        end: to.end.and_then(EndSpec::end),
    })
}

fn resolve_condition(s: &Scenario, fs: &Fields, c: &Condition) -> Result<RuleTarget> {
    match (c.unit, &c.box_name) {
        (Some(l), None) => Ok(RuleTarget::Unit(
            fs.unit(s, "when.unit", l)?,
            fs.unit_mode("when.mode", &c.mode)?,
        )),
        (None, Some(name)) => Ok(RuleTarget::Box(
            fs.box_index(s, "when.box", name)?,
            fs.box_mode("when.mode", &c.mode)?,
        )),
        _ => Err(fs.err(
            "when",
            format!("unit = {:?}, box = {:?}", c.unit, c.box_name),
            "exactly one of `unit` (an index) or `box` (a name)",
        )),
    }
}

/// The modes a unconditional mode rule leaves for its entity.
fn allowed<M: Copy + PartialEq>(kind: RuleKind, all: &[M], listed: &[M]) -> Vec<M> {
    all.iter()
        .copied()
        .filter(|m| listed.contains(m) == (kind == RuleKind::Require))
        .collect()
}

/// Why rules `a` and `b` (both unconditional, over overlapping knots)
/// cannot both hold, if they cannot.
fn contradiction(a: &ResolvedRule, b: &ResolvedRule) -> Option<String> {
    use RuleSubject as S;
    match (&a.subject, &b.subject) {
        (S::UnitModes(la, ma), S::UnitModes(lb, mb)) if la == lb => {
            let left = allowed(a.kind, &UnitMode::ALL, ma);
            allowed(b.kind, &left, mb)
                .is_empty()
                .then(|| format!("no mode is left for unit {la}"))
        }
        (S::BoxModes(ba, ma), S::BoxModes(bb, mb)) if ba == bb => {
            let left = allowed(a.kind, &BoxMode::ALL, ma);
            allowed(b.kind, &left, mb)
                .is_empty()
                .then(|| format!("no mode is left for box {ba}"))
        }
        (S::Latch(pa), S::Latch(pb)) => {
            let (req, forb) = match (a.kind, b.kind) {
                (RuleKind::Require, RuleKind::Forbid) => (pa, pb),
                (RuleKind::Forbid, RuleKind::Require) => (pb, pa),
                _ => return None,
            };
            req.within(forb)
                .then(|| "every connection the require rule accepts is forbidden".to_string())
        }
        (
            S::Count {
                counted: ca,
                at_least: la,
                at_most: ha,
            },
            S::Count {
                counted: cb,
                at_least: lb,
                at_most: hb,
            },
        ) if ca == cb => {
            let lo = (*la).max(*lb);
            let hi = ha.unwrap_or(usize::MAX).min(hb.unwrap_or(usize::MAX));
            (lo > hi).then(|| format!("at least {lo} and at most {hi} units"))
        }
        _ => None,
    }
}

/// Whether a rule can hold at knot 0 (the start state: every unit free, no
/// connection, every box stable), when it applies there unconditionally.
fn holds_at_start(r: &ResolvedRule, units: usize) -> bool {
    use RuleSubject as S;
    let listed_unit = |ms: &[UnitMode]| ms.contains(&UnitMode::Free);
    let listed_box = |ms: &[BoxMode]| ms.contains(&BoxMode::Stable);
    match (&r.subject, r.kind) {
        (S::UnitModes(_, ms), k) => listed_unit(ms) == (k == RuleKind::Require),
        (S::BoxModes(_, ms), k) => listed_box(ms) == (k == RuleKind::Require),
        (S::Latch(_), k) => k == RuleKind::Forbid,
        (
            S::Count {
                counted,
                at_least,
                at_most,
            },
            _,
        ) => {
            let n = match counted {
                Counted::Mode(UnitMode::Free) => units,
                _ => 0,
            };
            n >= *at_least && at_most.is_none_or(|hi| n <= hi)
        }
        (S::Gait(_), _) => true,
    }
}

impl Scenario {
    /// The name of a box whose goal demands `stable` at the last knot, if
    /// rule `r` (applying there unconditionally) excludes that.
    fn stable_goal_excluded(&self, r: &ResolvedRule) -> Option<&str> {
        let RuleSubject::BoxModes(b, _) = r.subject else {
            return None;
        };
        let spec = self.boxes.get(b)?;
        (spec.goal.mode == super::GoalMode::Stable
            && r.excludes(RuleTarget::Box(b, BoxMode::Stable)))
        .then_some(spec.name.as_str())
    }

    /// The label of a user rule that excludes box mode `mode` of box `b` at
    /// every knot (none when the rules do not resolve: validation says why).
    pub fn forbidding_throughout(&self, b: usize, mode: BoxMode) -> Option<String> {
        let rules = self.mode_rules("scenario").ok()?;
        rules
            .iter()
            .find(|r| r.excludes(RuleTarget::Box(b, mode)) && r.covers_all(self.horizon))
            .map(|r| r.label())
    }

    /// Every `[[require]]` and `[[forbid]]` entry, validated and resolved.
    /// Also rejects a rule that contradicts the start state at knot 0, or
    /// another rule over common knots.
    pub fn mode_rules(&self, origin: &str) -> Result<Vec<ResolvedRule>> {
        let mut out: Vec<ResolvedRule> = Vec::new();
        // File rules first, then flags: a flag that contradicts the file is
        // the one reported.
        let mut entries: Vec<(RuleKind, usize, &UserRule)> = Vec::new();
        for (kind, list) in [
            (RuleKind::Require, &self.require),
            (RuleKind::Forbid, &self.forbid),
        ] {
            entries.extend(list.iter().enumerate().map(|(i, r)| (kind, i, r)));
        }
        entries.sort_by_key(|e| e.2.flag.is_some());
        for (kind, i, r) in entries {
            let resolved = r.resolve(self, kind, i, origin)?;
            if resolved.first == 0
                && resolved.when.is_none()
                && !holds_at_start(&resolved, self.units.count)
            {
                return Err(Error::invalid(
                    resolved.origin(origin),
                    resolved.field("steps"),
                    format!("[{}, {}] ({})", resolved.first, resolved.last, resolved.describe(self)),
                    "a range starting at knot ≥ 1: knot 0 is the start state (every unit free and unlatched, every box stable), which this rule excludes",
                ));
            }
            let t_last = self.horizon.saturating_sub(1);
            if resolved.last == t_last && resolved.when.is_none() {
                if let Some(b) = self.stable_goal_excluded(&resolved) {
                    return Err(Error::invalid(
                        resolved.origin(origin),
                        resolved.field("steps"),
                        format!("[{}, {}] ({})", resolved.first, resolved.last, resolved.describe(self)),
                        format!("a range ending before knot {t_last}: box `{b}` must be stable at the last knot (its goal has mode = \"stable\"), which this rule excludes"),
                    ));
                }
            }
            for other in out.iter().filter(|o| o.when.is_none()) {
                if resolved.when.is_some()
                    || other.last < resolved.first
                    || resolved.last < other.first
                {
                    continue;
                }
                if let Some(why) = contradiction(other, &resolved) {
                    return Err(Error::invalid(
                        resolved.origin(origin),
                        resolved.label(),
                        format!("\"{}\"", resolved.describe(self)),
                        format!(
                            "a rule compatible with {} (\"{}\"): at knots {}..{} {why}",
                            other.label(),
                            other.describe(self),
                            other.first.max(resolved.first),
                            other.last.min(resolved.last)
                        ),
                    ));
                }
            }
            out.push(resolved);
        }
        Ok(out)
    }
}
