//! Property tests of the input paths: generated and mutated scenario files go
//! through parse + validate + pre-check (+ MIP build for valid ones), and
//! mutated plan files through the plan reader + validate + `check`. No input
//! may panic; every rejection is a typed error with a one-line message.
//!
//! Seeds: the built-in `throwing` scenario and the fixtures under
//! `tests/fixtures/`. The RNG seed is fixed, so a run is reproducible; set
//! `PROPTEST_CASES` to run more (or fewer) cases.

use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use serde_json::Value;

use limms::check::check_plan;
use limms::formulation::mip::MipFormulation;
use limms::model::World;
use limms::output::plan_from_json;
use limms::precheck::precheck;
use limms::scenario::{builtin, Scenario};
use limms::Error;

/// Cases per kind (scenario, plan) unless `PROPTEST_CASES` says otherwise.
const CASES: u32 = 10_000;

fn config() -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(CASES);
    Config {
        cases,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(0x11_4d_5a),
        max_shrink_iters: 2_000,
        ..Config::default()
    }
}

fn seeds() -> Vec<String> {
    vec![
        builtin("throwing").expect("built-in").toml.to_string(),
        include_str!("../fixtures/scenario-logic.toml").to_string(),
        include_str!("../fixtures/scenario-vertices.toml").to_string(),
    ]
}

/// Replacement values for a number: signs, zero, NaN, infinities, extremes,
/// and values of other types.
const NUMBERS: &[&str] = &[
    "0",
    "-0.0",
    "-1",
    "-0.5",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "9223372036854775807",
    "18446744073709551616",
    "1000001",
    "2",
    "0.001",
    "1.5",
    "\"7\"",
    "true",
    "[]",
    "[1, 2, 3]",
    "{}",
    "1979-05-27",
];

/// One edit of a TOML text.
#[derive(Debug, Clone)]
enum Edit {
    DeleteLine(Index),
    DuplicateLine(Index),
    SwapLines(Index, Index),
    /// Replace the i-th number of the text.
    Number(Index, Index),
    /// Replace the value of the i-th `key = value` line.
    Value(Index, Index),
    /// Rename the key of the i-th `key = value` line (typo or other key).
    RenameKey(Index, String),
    Truncate(Index),
    Insert(Index, String),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        1 => any::<Index>().prop_map(Edit::DeleteLine),
        1 => any::<Index>().prop_map(Edit::DuplicateLine),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        3 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::Number(a, b)),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::Value(a, b)),
        1 => (any::<Index>(), "[a-z_]{0,12}").prop_map(|(a, k)| Edit::RenameKey(a, k)),
        1 => any::<Index>().prop_map(Edit::Truncate),
        1 => (any::<Index>(), prop_oneof![
            "[\\[\\]{}=\"',.#\\n\\t a-z0-9-]{1,6}",
            any::<String>().prop_map(|s| s.chars().take(4).collect()),
        ])
            .prop_map(|(a, s)| Edit::Insert(a, s)),
    ]
}

/// Byte ranges of the numbers in `text`.
fn numbers(text: &str) -> Vec<std::ops::Range<usize>> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts =
            b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let in_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if starts && !in_word {
            let j = i
                + 1
                + b[i + 1..]
                    .iter()
                    .take_while(|c| {
                        c.is_ascii_digit() || matches!(c, b'.' | b'e' | b'E' | b'+' | b'-')
                    })
                    .count();
            out.push(i..j);
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// Byte offset of the char boundary at or before `i`.
fn boundary(text: &str, mut i: usize) -> usize {
    i = i.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &str, e: &Edit) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    let assignments: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].contains(" = ") && !lines[i].trim_start().starts_with('#'))
        .collect();
    match e {
        Edit::DeleteLine(i) if !lines.is_empty() => {
            lines.remove(i.index(lines.len()));
            lines.join("\n")
        }
        Edit::DuplicateLine(i) if !lines.is_empty() => {
            let k = i.index(lines.len());
            lines.insert(k, lines[k]);
            lines.join("\n")
        }
        Edit::SwapLines(a, b) if !lines.is_empty() => {
            let n = lines.len();
            lines.swap(a.index(n), b.index(n));
            lines.join("\n")
        }
        Edit::Number(i, v) => {
            let nums = numbers(text);
            if nums.is_empty() {
                return text.to_string();
            }
            let r = nums[i.index(nums.len())].clone();
            format!("{}{}{}", &text[..r.start], v.get(NUMBERS), &text[r.end..])
        }
        Edit::Value(i, v) if !assignments.is_empty() => {
            let k = assignments[i.index(assignments.len())];
            let key = lines[k].split(" = ").next().unwrap_or_default();
            let line = format!("{key} = {}", v.get(NUMBERS));
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            out[k] = line;
            out.join("\n")
        }
        Edit::RenameKey(i, key) if !assignments.is_empty() => {
            let k = assignments[i.index(assignments.len())];
            let value = lines[k].split_once(" = ").map_or("", |(_, v)| v);
            let line = format!("{key} = {value}");
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            out[k] = line;
            out.join("\n")
        }
        Edit::Truncate(i) => text[..boundary(text, i.index(text.len() + 1))].to_string(),
        Edit::Insert(i, s) => {
            let at = boundary(text, i.index(text.len() + 1));
            format!("{}{s}{}", &text[..at], &text[at..])
        }
        _ => text.to_string(),
    }
}

/// A generated scenario: one floor, an optional wall anchor, one box and its
/// goal, with numbers drawn around (and beyond) their valid ranges.
fn generated() -> impl Strategy<Value = String> {
    (
        (0usize..7, prop_oneof![Just(1.0f64), Just(0.1), -1.0f64..2.0]),
        (0usize..4, 0.05f64..0.6, -1.0f64..3.0),
        (-0.5f64..2.5, -0.5f64..2.5, 0.0f64..1.5, 0.1f64..1.2),
        (any::<bool>(), any::<bool>(), 0.0f64..0.5),
        prop_oneof![Just(20.0f64), 0.0f64..100.0],
    )
        .prop_map(
            |((horizon, dt), (units, size, mass), (bx, gx, gz, gw), (anchor, stable, az), fmax)| {
                let anchors = if anchor {
                    format!("[[anchors]]\nname = \"w\"\nposition = [0.0, 0.0, {az}]\nnormal = [1.0, 0.0, 0.0]\nsurface = \"wall\"\n")
                } else {
                    String::new()
                };
                let mode = if stable { "stable" } else { "any" };
                format!(
                    "name = \"gen\"\nhorizon = {horizon}\ndt = {dt}\n\n[limits]\nforce_max = {fmax}\n\n\
                     [[regions]]\nname = \"floor\"\nkind = \"ground\"\nmin = [0.0, -1.0, 0.0]\nmax = [3.0, 1.0, 2.0]\n\n\
                     {anchors}\n[[boxes]]\nname = \"b\"\nsize = [{size}, {size}, {size}]\nmass = {mass}\nstart = [{bx}, 0.0, {}]\n\n\
                     [boxes.goal]\nmin = [{gx}, -0.5, {gz}]\nmax = [{}, 0.5, {}]\nmode = \"{mode}\"\n\n\
                     [units]\ncount = {units}\nstart_region = {{ min = [0.0, -1.0, 0.0], max = [3.0, -0.5, 0.5] }}\n",
                    size / 2.0,
                    gx + gw,
                    gz + gw
                )
            },
        )
}

/// A scenario text: a seed with 0–3 edits, or a generated one with 0–2.
fn scenario_text() -> impl Strategy<Value = String> {
    let mutated = (0..3usize, prop::collection::vec(edit(), 0..4)).prop_map(|(seed, edits)| {
        let mut text = seeds()[seed].clone();
        for e in &edits {
            text = apply(&text, e);
        }
        text
    });
    let made = (generated(), prop::collection::vec(edit(), 0..3)).prop_map(|(mut text, edits)| {
        for e in &edits {
            text = apply(&text, e);
        }
        text
    });
    prop_oneof![3 => mutated, 1 => made]
}

/// Outcome counts, reported at the end of each test.
#[derive(Default)]
struct Tally {
    parse: AtomicUsize,
    invalid: AtomicUsize,
    infeasible: AtomicUsize,
    built: AtomicUsize,
    valid: AtomicUsize,
}

impl Tally {
    fn bump(c: &AtomicUsize) {
        c.fetch_add(1, Ordering::Relaxed);
    }

    fn get(c: &AtomicUsize) -> usize {
        c.load(Ordering::Relaxed)
    }
}

fn one_line(e: &Error) -> Result<String, TestCaseError> {
    let msg = e.to_string();
    prop_assert!(!msg.contains('\n'), "multi-line error: {msg}");
    Ok(msg)
}

/// Every valid scenario up to this size is given to the MIP builder; larger
/// ones only when the case number is a multiple of 8 (keeps the test fast).
const BUILD_ALWAYS_KNOTS: usize = 16;

#[test]
fn generated_and_mutated_scenarios_never_panic() {
    let tally = Tally::default();
    let counter = AtomicUsize::new(0);
    let mut runner = TestRunner::new(config());
    let result = runner.run(&scenario_text(), |text| {
        let case = counter.fetch_add(1, Ordering::Relaxed);
        let build = |s: &Scenario| s.horizon <= BUILD_ALWAYS_KNOTS || case % 8 == 0;
        match scenario_outcome(&text, &build)? {
            Outcome::Parse => Tally::bump(&tally.parse),
            Outcome::Invalid => Tally::bump(&tally.invalid),
            Outcome::Valid { infeasible, built } => {
                Tally::bump(&tally.valid);
                if infeasible {
                    Tally::bump(&tally.infeasible);
                }
                if built {
                    Tally::bump(&tally.built);
                }
            }
        }
        Ok(())
    });
    let t = &tally;
    println!(
        "scenario cases {}: {} parse errors, {} invalid, {} valid ({} infeasible by pre-check), {} MIPs built",
        Tally::get(&counter),
        Tally::get(&t.parse),
        Tally::get(&t.invalid),
        Tally::get(&t.valid),
        Tally::get(&t.infeasible),
        Tally::get(&t.built)
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    let cases = Tally::get(&counter);
    assert!(
        Tally::get(&t.built) * 20 >= cases,
        "fewer than 5% of the cases reached the MIP builder"
    );
}

/// One edit of a plan's JSON value (or, last, of its text).
#[derive(Debug, Clone)]
enum PlanEdit {
    /// Replace the node at the i-th path with the j-th replacement.
    Replace(Index, Index),
    /// Negate or scale the number at the i-th numeric path.
    Scale(Index, Index),
    /// Remove the i-th node from its object or array.
    Remove(Index),
    /// Duplicate an array element (at the i-th path inside an array).
    Duplicate(Index),
    /// Rename the key of the i-th node in an object.
    Rename(Index, String),
}

fn plan_edit() -> impl Strategy<Value = PlanEdit> {
    prop_oneof![
        2 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| PlanEdit::Replace(a, b)),
        3 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| PlanEdit::Scale(a, b)),
        1 => any::<Index>().prop_map(PlanEdit::Remove),
        1 => any::<Index>().prop_map(PlanEdit::Duplicate),
        1 => (any::<Index>(), "[a-z_]{0,10}").prop_map(|(a, k)| PlanEdit::Rename(a, k)),
    ]
}

/// JSON pointers of every node below the root, and of the numeric ones.
fn pointers(v: &Value, at: String, all: &mut Vec<String>, numeric: &mut Vec<String>) {
    let children: Vec<(String, &Value)> = match v {
        Value::Object(m) => m.iter().map(|(k, c)| (format!("{at}/{k}"), c)).collect(),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .map(|(i, c)| (format!("{at}/{i}"), c))
            .collect(),
        _ => Vec::new(),
    };
    for (p, c) in children {
        if c.is_number() {
            numeric.push(p.clone());
        }
        all.push(p.clone());
        pointers(c, p, all, numeric);
    }
}

fn replacements() -> Vec<Value> {
    serde_json::from_str(
        r#"[null, 0, -1, 1e300, -1e300, 18446744073709551615, -9223372036854775808, 2.5,
            "x", "", true, [], {}, [0, 0, 0], [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            "arm", "stable", "wall_anchor"]"#,
    )
    .expect("replacement list")
}

const SCALES: &[f64] = &[-1.0, 0.0, 1e6, 1e-6, 1.0 + 1e-3, 1e300, -1e300];

fn split(pointer: &str) -> (&str, &str) {
    pointer.rsplit_once('/').unwrap_or(("", pointer))
}

fn apply_plan(v: &mut Value, e: &PlanEdit, all: &[String], numeric: &[String]) {
    let pick =
        |list: &[String], i: &Index| (!list.is_empty()).then(|| list[i.index(list.len())].clone());
    match e {
        PlanEdit::Replace(i, r) => {
            if let Some(p) = pick(all, i) {
                if let Some(node) = v.pointer_mut(&p) {
                    *node = r.get(&replacements()).clone();
                }
            }
        }
        PlanEdit::Scale(i, s) => {
            if let Some(p) = pick(numeric, i) {
                if let Some(node) = v.pointer_mut(&p) {
                    let x = node.as_f64().unwrap_or(1.0) * s.get(SCALES);
                    *node = serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number);
                }
            }
        }
        PlanEdit::Remove(i) | PlanEdit::Duplicate(i) | PlanEdit::Rename(i, _) => {
            let Some(p) = pick(all, i) else { return };
            let (parent, last) = split(&p);
            let Some(container) = v.pointer_mut(parent) else {
                return;
            };
            match (container, e) {
                (Value::Object(m), PlanEdit::Remove(_)) => {
                    m.remove(last);
                }
                (Value::Object(m), PlanEdit::Rename(_, key)) => {
                    if let Some(x) = m.remove(last) {
                        m.insert(key.clone(), x);
                    }
                }
                (Value::Array(a), PlanEdit::Remove(_)) => {
                    if let Ok(k) = last.parse::<usize>() {
                        if k < a.len() {
                            a.remove(k);
                        }
                    }
                }
                (Value::Array(a), PlanEdit::Duplicate(_)) => {
                    if let Some(x) = last.parse::<usize>().ok().and_then(|k| a.get(k).cloned()) {
                        a.push(x);
                    }
                }
                _ => {}
            }
        }
    }
}

/// A plan of the built-in `throwing` scenario (minified), written by
/// `limms plan throwing --time-limit 10`; it passes the checker (max
/// violation 1e-10), so each mutation starts from a real, feasible plan.
const PLAN: &str = include_str!("../fixtures/throwing.plan.json");

/// A plan text: 1–3 value edits, or a text edit (truncation, inserted bytes,
/// a number turned into NaN) of the pretty-printed plan.
fn plan_text() -> impl Strategy<Value = String> {
    let base: Value = serde_json::from_str(PLAN).expect("fixture plan parses");
    let (mut all, mut numeric) = (Vec::new(), Vec::new());
    pointers(&base, String::new(), &mut all, &mut numeric);
    let by_value = prop::collection::vec(plan_edit(), 1..4).prop_map(move |edits| {
        let mut v = base.clone();
        for e in &edits {
            apply_plan(&mut v, e, &all, &numeric);
        }
        serde_json::to_string(&v).expect("a JSON value serialises")
    });
    let by_text = edit().prop_map(|e| apply(PLAN, &e));
    prop_oneof![4 => by_value, 1 => by_text]
}

/// Reads a plan text like `limms check` does, renders it like `limms
/// render`, and checks it even when its embedded scenario is invalid: `None` when the reader rejects it (with a
/// typed, located, one-line error), else whether the checker passes it.
fn plan_outcome(text: &str) -> Result<Option<bool>, TestCaseError> {
    let plan = match plan_from_json(text, "fuzz.json") {
        Ok(p) => p,
        Err(e) => {
            let msg = one_line(&e)?;
            prop_assert!(matches!(e, Error::Plan(_)), "{e:?}");
            prop_assert!(msg.starts_with("plan: fuzz.json:"), "{msg}");
            return Ok(None);
        }
    };
    if let Err(e) = plan.scenario.validate("plan.scenario") {
        one_line(&e)?;
        prop_assert!(matches!(e, Error::Invalid { .. }), "{e:?}");
    }
    // What `limms render` builds from a plan must not panic either: the
    // viewer page and the plots (SVG, in memory).
    let _ = limms::output::viewer::viewer_html(&plan);
    let _ = limms::output::plots::convergence_svg(&plan, std::path::Path::new("fuzz.svg"));
    let _ = limms::output::plots::force_series(&plan);
    // Nor what `limms export` builds (joint angles, torques, the sampled
    // trajectory); the checker's executability section is called directly
    // here, without the checker's panic guard.
    let _ = limms::check::executability(&plan, 1e-6);
    let _ = limms::motion::Trajectory::from_plan(&plan, 10.0);
    let report = check_plan(&plan, 1e-6);
    for f in &report.families {
        prop_assert!(
            !f.worst.contains("internal error"),
            "the `{}` check panicked",
            f.family
        );
    }
    Ok(Some(report.passed))
}

/// The fixture reads, and the checker reproduces the verdict recorded in it.
#[test]
fn the_fixture_plan_reads_and_checks_as_recorded() {
    let plan = plan_from_json(PLAN, "throwing.plan.json").expect("fixture plan reads");
    plan.scenario
        .validate("plan.scenario")
        .expect("embedded scenario");
    let report = check_plan(&plan, plan.check.tolerance);
    assert_eq!(report.passed, plan.check.passed);
    assert!((report.max_violation - plan.check.max_violation).abs() <= 1e-9);
}

#[test]
fn mutated_plans_never_panic() {
    let (read, rejected, passed, failed) = (
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
    );
    let counter = AtomicUsize::new(0);
    let mut runner = TestRunner::new(config());
    let result = runner.run(&plan_text(), |text| {
        Tally::bump(&counter);
        match plan_outcome(&text)? {
            None => Tally::bump(&rejected),
            Some(ok) => {
                Tally::bump(&read);
                Tally::bump(if ok { &passed } else { &failed });
            }
        }
        Ok(())
    });
    println!(
        "plan cases {}: {} rejected by the reader, {} read ({} pass the checker, {} fail it)",
        Tally::get(&counter),
        Tally::get(&rejected),
        Tally::get(&read),
        Tally::get(&passed),
        Tally::get(&failed)
    );
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Every node of the embedded scenario and of the first two knots replaced
/// by every replacement value, one at a time (deterministic sweep).
#[test]
fn every_scenario_field_of_a_plan_replaced_never_panics() {
    let base: Value = serde_json::from_str(PLAN).expect("fixture plan parses");
    let (mut all, mut numeric) = (Vec::new(), Vec::new());
    pointers(&base, String::new(), &mut all, &mut numeric);
    let swept: Vec<&String> = all
        .iter()
        .filter(|p| {
            p.starts_with("/scenario") || p.starts_with("/steps/0/") || p.starts_with("/steps/1/")
        })
        .collect();
    let mut cases = 0;
    for p in swept {
        for r in replacements() {
            let mut v = base.clone();
            *v.pointer_mut(p).expect("pointer") = r;
            let text = serde_json::to_string(&v).expect("serialises");
            cases += 1;
            if let Err(e) = plan_outcome(&text) {
                panic!("{p}: {e}");
            }
        }
    }
    println!("plan sweep: {cases} cases");
}

/// What became of one scenario text.
enum Outcome {
    Parse,
    Invalid,
    Valid { infeasible: bool, built: bool },
}

/// Checks one scenario text: a typed, located, one-line error, or a valid
/// scenario that pre-checks and (if `build` says so) builds its MIP, all
/// without panicking.
fn scenario_outcome(
    text: &str,
    build: &dyn Fn(&Scenario) -> bool,
) -> Result<Outcome, TestCaseError> {
    match Scenario::from_toml(text, "fuzz.toml") {
        Err(e) => {
            let msg = one_line(&e)?;
            prop_assert!(msg.starts_with("fuzz.toml"), "{msg}");
            match &e {
                Error::Parse { .. } => Ok(Outcome::Parse),
                Error::Invalid { origin, .. } => {
                    prop_assert!(origin.position.is_some(), "no line:column: {msg}");
                    Ok(Outcome::Invalid)
                }
                other => Err(TestCaseError::fail(format!("untyped rejection {other:?}"))),
            }
        }
        Ok(s) => {
            let infeasible = match precheck(&s) {
                Ok(()) => false,
                Err(e) => {
                    one_line(&e)?;
                    prop_assert!(matches!(e, Error::Infeasible(_)), "{e:?}");
                    true
                }
            };
            let built = build(&s);
            if built {
                let world = World::new(&s);
                let mip = MipFormulation::new(&s, &world);
                prop_assert!(!mip.model.columns.is_empty());
            }
            Ok(Outcome::Valid { infeasible, built })
        }
    }
}

/// Every number of every seed replaced by every value of [`NUMBERS`], one at
/// a time (deterministic sweep).
#[test]
fn every_number_of_every_seed_replaced_never_panics() {
    let (mut cases, mut valid) = (0, 0);
    for seed in seeds() {
        for r in numbers(&seed) {
            for v in NUMBERS {
                let text = format!("{}{v}{}", &seed[..r.start], &seed[r.end..]);
                cases += 1;
                match scenario_outcome(&text, &|_| true) {
                    Ok(Outcome::Valid { .. }) => valid += 1,
                    Ok(_) => {}
                    Err(e) => panic!("{e}\n--- input ---\n{text}"),
                }
            }
        }
    }
    println!("scenario sweep: {cases} cases, {valid} valid (MIP built)");
}
