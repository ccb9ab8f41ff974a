//! The `--require RULE` / `--forbid RULE` quick flags of `limms plan` and
//! `limms compare`: a one-line grammar for the user rules of
//! [`super::rules`]. A flag becomes a [`UserRule`] (marked with its flag,
//! e.g. `--forbid #1`, which then names it in every message) appended to the
//! scenario's `require` / `forbid` list, and is validated like a file rule.

use super::rules::{Condition, EndSpec, LatchTarget, RuleKind, UserRule};
use super::Scenario;
use crate::error::{Error, Result};
use crate::model::FACE_NAMES;

/// The grammar of a rule flag, as quoted in error messages.
pub const FLAG_GRAMMAR: &str = "RULE [@STEPS] [when COND] where RULE is ENTITY=MODE[,MODE…] (a mode rule; ENTITY is unitN, box or box:NAME, optionally followed by -mode), WHO~TARGET (a latch; WHO is unitN or any, optionally .base/.tip/.any; TARGET is anchor:NAME, box[.FACE], box:NAME[.FACE] with FACE 0–3 or +x/-x/+y/-y, or unitN[.base|.tip|.any]), count(MODE|swinging)>=N, <=N, =N or =A..B (a count), or gait(N,N,…) (a crawl order); STEPS is K, A..B, A.. or ..B (knots, inclusive); COND is ENTITY=MODE";

/// A parse failure: what is wrong and at which character (0-based).
struct Problem {
    at: usize,
    what: String,
}

fn problem(at: usize, what: impl Into<String>) -> Problem {
    Problem {
        at,
        what: what.into(),
    }
}

type Parsed<T> = std::result::Result<T, Problem>;

/// `unitN` → N.
fn unit_index(text: &str, at: usize) -> Parsed<usize> {
    let digits = text
        .strip_prefix("unit")
        .ok_or_else(|| problem(at, format!("`{text}` is not unitN")))?;
    digits.parse().map_err(|_| {
        problem(
            at + 4,
            format!("`{digits}` after `unit` is not a unit index"),
        )
    })
}

fn end_spec(text: &str, at: usize) -> Parsed<EndSpec> {
    match text {
        "base" => Ok(EndSpec::Base),
        "tip" => Ok(EndSpec::Tip),
        "any" => Ok(EndSpec::Any),
        _ => Err(problem(
            at,
            format!("`{text}` is not an end (base, tip or any)"),
        )),
    }
}

/// The subject of a mode rule or a condition.
enum Entity {
    Unit(usize),
    Box(String),
}

/// The one box of `s` for a bare `box`.
fn only_box(s: &Scenario, at: usize) -> Parsed<String> {
    match s.boxes.as_slice() {
        [b] => Ok(b.name.clone()),
        bs => Err(problem(
            at,
            format!(
                "`box` names the box only when there is one; this scenario has {}: write box:NAME ({})",
                bs.len(),
                bs.iter().map(|b| b.name.as_str()).collect::<Vec<_>>().join(", ")
            ),
        )),
    }
}

fn entity(s: &Scenario, text: &str, at: usize) -> Parsed<Entity> {
    let text = text.strip_suffix("-mode").unwrap_or(text);
    if text == "box" {
        return Ok(Entity::Box(only_box(s, at)?));
    }
    if let Some(name) = text.strip_prefix("box:") {
        return Ok(Entity::Box(name.to_string()));
    }
    if text.starts_with("unit") {
        return Ok(Entity::Unit(unit_index(text, at)?));
    }
    Err(problem(
        at,
        format!("`{text}` is not unitN, box or box:NAME"),
    ))
}

/// `ENTITY=MODE[,MODE…]` → (entity, modes).
fn entity_modes(s: &Scenario, text: &str, at: usize) -> Parsed<(Entity, Vec<String>)> {
    let (lhs, rhs) = text
        .split_once('=')
        .ok_or_else(|| problem(at, "expected `=` (ENTITY=MODE)"))?;
    let e = entity(s, lhs, at)?;
    let modes: Vec<String> = rhs.split(',').map(str::to_string).collect();
    if modes.iter().any(String::is_empty) {
        return Err(problem(at + lhs.len() + 1, "an empty mode name"));
    }
    Ok((e, modes))
}

fn face(text: &str, at: usize) -> Parsed<usize> {
    if let Some(i) = FACE_NAMES.iter().position(|&n| n == text) {
        return Ok(i);
    }
    text.parse().map_err(|_| {
        problem(
            at,
            format!("`{text}` is not a face (0–3 or +x, -x, +y, -y)"),
        )
    })
}

fn latch_target(s: &Scenario, text: &str, at: usize) -> Parsed<LatchTarget> {
    if let Some(name) = text.strip_prefix("anchor:") {
        return Ok(LatchTarget {
            anchor: Some(name.to_string()),
            ..LatchTarget::default()
        });
    }
    if text.starts_with("unit") {
        let (u, end) = match text.split_once('.') {
            Some((u, e)) => (u, Some(end_spec(e, at + u.len() + 1)?)),
            None => (text, None),
        };
        return Ok(LatchTarget {
            unit: Some(unit_index(u, at)?),
            end,
            ..LatchTarget::default()
        });
    }
    let named = text.strip_prefix("box:");
    if named.is_none() && !(text == "box" || text.starts_with("box.")) {
        return Err(problem(
            at,
            format!("`{text}` is not a target (anchor:NAME, box[.FACE], box:NAME[.FACE] or unitN[.END])"),
        ));
    }
    let rest = named.unwrap_or(&text[3..]);
    // A trailing `.FACE` (the name itself may contain dots).
    let (name, f) = match rest.rsplit_once('.') {
        Some((n, f)) if named.is_none() || face(f, 0).is_ok() => {
            (n, Some(face(f, at + text.len() - f.len())?))
        }
        _ => (rest, None),
    };
    let name = match named {
        Some(_) => name.to_string(),
        None => only_box(s, at)?,
    };
    Ok(LatchTarget {
        box_name: Some(name),
        face: f,
        ..LatchTarget::default()
    })
}

/// `count(WHAT)OP…` → (counted, at_least, at_most).
fn count(text: &str, at: usize) -> Parsed<(String, Option<usize>, Option<usize>)> {
    let inner = &text["count(".len()..];
    let close = inner
        .find(')')
        .ok_or_else(|| problem(at + text.len(), "expected `)` after count(MODE"))?;
    let what = inner[..close].to_string();
    let rest = &inner[close + 1..];
    let at_rest = at + "count(".len() + close + 1;
    let number = |t: &str, off: usize| -> Parsed<usize> {
        t.parse()
            .map_err(|_| problem(at_rest + off, format!("`{t}` is not a count")))
    };
    if let Some(n) = rest.strip_prefix(">=") {
        return Ok((what, Some(number(n, 2)?), None));
    }
    if let Some(n) = rest.strip_prefix("<=") {
        return Ok((what, None, Some(number(n, 2)?)));
    }
    if let Some(n) = rest.strip_prefix('=') {
        return match n.split_once("..") {
            Some((a, b)) => Ok((what, Some(number(a, 1)?), Some(number(b, 3 + a.len())?))),
            None => {
                let k = number(n, 1)?;
                Ok((what, Some(k), Some(k)))
            }
        };
    }
    Err(problem(
        at_rest,
        "expected >=N, <=N, =N or =A..B after count(…)",
    ))
}

fn gait(text: &str, at: usize) -> Parsed<Vec<usize>> {
    let inner = text["gait(".len()..]
        .strip_suffix(')')
        .ok_or_else(|| problem(at + text.len(), "expected `)` closing gait(…)"))?;
    let mut off = at + "gait(".len();
    let mut out = Vec::new();
    for part in inner.split(',') {
        let digits = part.strip_prefix("unit").unwrap_or(part);
        out.push(
            digits
                .parse()
                .map_err(|_| problem(off, format!("`{part}` is not a unit index")))?,
        );
        off += part.len() + 1;
    }
    Ok(out)
}

fn steps(text: &str, at: usize, horizon: usize) -> Parsed<[usize; 2]> {
    let num = |t: &str, off: usize| -> Parsed<usize> {
        t.parse()
            .map_err(|_| problem(at + off, format!("`{t}` is not a knot index")))
    };
    let last = horizon.saturating_sub(1);
    match text.split_once("..") {
        None => {
            let k = num(text, 0)?;
            Ok([k, k])
        }
        Some(("", b)) => Ok([0, num(b, 2)?]),
        Some((a, "")) => Ok([num(a, 0)?, last]),
        Some((a, b)) => Ok([num(a, 0)?, num(b, a.len() + 2)?]),
    }
}

fn apply_entity(rule: &mut UserRule, e: Entity) {
    match e {
        Entity::Unit(l) => rule.unit = Some(l),
        Entity::Box(name) => rule.box_name = Some(name),
    }
}

fn parse(s: &Scenario, text: &str) -> Parsed<UserRule> {
    let mut rule = UserRule::default();
    let (head, cond) = match text.find(" when ") {
        Some(i) => (&text[..i], Some((&text[i + 6..], i + 6))),
        None => (text, None),
    };
    let lead = head.len() - head.trim_start().len();
    let head = head.trim();
    let (body, range) = match head.rfind('@') {
        Some(i) => (&head[..i], Some((&head[i + 1..], lead + i + 1))),
        None => (head, None),
    };
    if body.is_empty() {
        return Err(problem(lead, "an empty rule"));
    }
    if body.contains(char::is_whitespace) {
        let i = body.find(char::is_whitespace).unwrap_or(0);
        return Err(problem(
            lead + i,
            "a space inside the rule (only ` when ` may separate a condition)",
        ));
    }
    if body.starts_with("count(") {
        let (what, lo, hi) = count(body, lead)?;
        rule.count = Some(what);
        rule.at_least = lo;
        rule.at_most = hi;
    } else if body.starts_with("gait(") {
        rule.gait = Some(gait(body, lead)?);
    } else if let Some((who, target)) = body.split_once('~') {
        let (unit, end) = match who.split_once('.') {
            Some((u, e)) => (u, Some(end_spec(e, lead + u.len() + 1)?)),
            None => (who, None),
        };
        if unit != "any" {
            rule.unit = Some(unit_index(unit, lead)?);
        }
        rule.end = end;
        rule.to = Some(latch_target(s, target, lead + who.len() + 1)?);
    } else {
        let (e, modes) = entity_modes(s, body, lead)?;
        apply_entity(&mut rule, e);
        if modes.len() == 1 {
            rule.mode = modes.into_iter().next();
        } else {
            rule.modes = Some(modes);
        }
    }
    if let Some((r, at)) = range {
        rule.steps = Some(steps(r.trim(), at, s.horizon)?);
    }
    if let Some((c, at)) = cond {
        let lead = c.len() - c.trim_start().len();
        let (e, mut modes) = entity_modes(s, c.trim(), at + lead)?;
        if modes.len() != 1 {
            return Err(problem(
                at + lead,
                "a condition names one mode (ENTITY=MODE)",
            ));
        }
        let mut when = Condition {
            mode: modes.remove(0),
            ..Condition::default()
        };
        match e {
            Entity::Unit(l) => when.unit = Some(l),
            Entity::Box(name) => when.box_name = Some(name),
        }
        rule.when = Some(when);
    }
    Ok(rule)
}

impl UserRule {
    /// Parses the text of a `--require` / `--forbid` flag (grammar:
    /// [`FLAG_GRAMMAR`]) against `s`. `label` names the flag in errors and
    /// is kept in the rule (e.g. `--forbid #1`). Only the syntax is checked
    /// here; [`Scenario::add_flag_rules`] validates the rule.
    pub fn from_flag(s: &Scenario, text: &str, label: &str) -> Result<UserRule> {
        let mut rule = parse(s, text).map_err(|p| {
            Error::invalid(
                "command line",
                label,
                format!("`{text}`"),
                format!(
                    "a rule: {} at character {}; grammar: {FLAG_GRAMMAR}",
                    p.what,
                    p.at + 1
                ),
            )
        })?;
        rule.flag = Some(label.to_string());
        Ok(rule)
    }
}

impl Scenario {
    /// Appends the rules of `--require` and `--forbid` flags (in order; the
    /// n-th flag of a kind is labelled `--require #n` / `--forbid #n`) and
    /// validates every rule again, so a flag that contradicts the file (or
    /// another flag) is an error naming both.
    pub fn add_flag_rules(&mut self, require: &[String], forbid: &[String]) -> Result<()> {
        for (kind, texts) in [(RuleKind::Require, require), (RuleKind::Forbid, forbid)] {
            for (i, text) in texts.iter().enumerate() {
                let label = format!("--{} #{}", kind.section(), i + 1);
                let rule = UserRule::from_flag(self, text, &label)?;
                match kind {
                    RuleKind::Require => self.require.push(rule),
                    RuleKind::Forbid => self.forbid.push(rule),
                }
            }
        }
        self.mode_rules("command line").map(|_| ())
    }

    /// The scenario without the rules CLI flags added: the file it was read from.
    pub fn without_flag_rules(&self) -> Scenario {
        let mut s = self.clone();
        s.require.retain(|r| r.flag.is_none());
        s.forbid.retain(|r| r.flag.is_none());
        s
    }
}
