//! Bad scenario input gets a one-line error naming the field and the valid
//! range — never a panic, never a silent default.

use limms::scenario::{builtin, builtin_names, Scenario};
use limms::Error;

fn throwing() -> String {
    builtin("throwing").expect("built-in").toml.to_string()
}

fn error_of(text: &str) -> String {
    match Scenario::from_toml(text, "test.toml") {
        Ok(_) => panic!("scenario was accepted"),
        Err(e) => {
            let msg = e.to_string();
            assert!(!msg.contains('\n'), "multi-line error: {msg}");
            msg
        }
    }
}

#[test]
fn every_builtin_scenario_parses_and_validates() {
    for name in builtin_names() {
        let b = builtin(name).unwrap();
        let s = Scenario::from_toml(b.toml, b.name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s.name, name);
        assert!(!s.description.is_empty());
    }
}

#[test]
fn malformed_toml_names_the_line() {
    let msg = error_of("name = \"x\"\nhorizon = [1,\n");
    assert!(msg.starts_with("test.toml:3:1: "), "{msg}");
    assert!(msg.contains("expected `]`"), "{msg}");
}

#[test]
fn unknown_field_is_rejected() {
    let text = throwing().replace("horizon = 14", "horizon = 14\nhorizn = 3");
    let msg = error_of(&text);
    assert!(msg.contains("horizn"), "{msg}");
}

#[test]
fn wrong_type_is_rejected() {
    let text = throwing().replace("horizon = 14", "horizon = \"fourteen\"");
    let msg = error_of(&text);
    assert!(msg.contains("horizon") || msg.contains("integer"), "{msg}");
}

#[test]
fn negative_mass_names_field_and_range() {
    let text = throwing().replace("mass = 0.5", "mass = -0.5");
    let msg = error_of(&text);
    assert!(msg.contains("boxes[0].mass"), "{msg}");
    assert!(msg.contains("-0.5"), "{msg}");
    assert!(msg.contains("> 0"), "{msg}");
}

#[test]
fn zero_horizon_is_rejected() {
    let text = throwing().replace("horizon = 14", "horizon = 0");
    let msg = error_of(&text);
    assert!(msg.contains("horizon"), "{msg}");
    assert!(msg.contains("≥ 2"), "{msg}");
}

#[test]
fn step_list_of_wrong_length_is_rejected() {
    let text = throwing().replace("horizon = 14", "horizon = 10");
    let msg = error_of(&text);
    assert!(msg.contains("dt"), "{msg}");
    assert!(msg.contains("horizon − 1 = 9"), "{msg}");
}

#[test]
fn empty_region_is_rejected() {
    let text = throwing().replace("max = [1.4, 1.0, 2.5]", "max = [0.0, 1.0, 2.5]");
    let msg = error_of(&text);
    assert!(msg.contains("regions[0]"), "{msg}");
    assert!(msg.contains("min[0] must be smaller than max[0]"), "{msg}");
}

#[test]
fn degenerate_vertex_region_is_rejected() {
    let text = throwing().replace(
        "min = [0.0, -1.0, 0.0]\nmax = [1.4, 1.0, 2.5]",
        "vertices = [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]",
    );
    let msg = error_of(&text);
    assert!(msg.contains("zero volume"), "{msg}");
}

#[test]
fn anchor_off_every_surface_is_rejected() {
    let text = throwing().replace("position = [0.0, 0.0, 0.3]", "position = [0.5, 0.0, 0.3]");
    let msg = error_of(&text);
    assert!(msg.contains("anchors[0].position"), "{msg}");
}

#[test]
fn goal_outside_every_region_is_rejected() {
    let text = throwing()
        .replace("min = [2.0, -0.3, 0.6]", "min = [5.0, -0.3, 0.6]")
        .replace("max = [2.6, 0.3, 1.0]", "max = [5.6, 0.3, 1.0]");
    let msg = error_of(&text);
    assert!(msg.contains("boxes[0].goal"), "{msg}");
}

#[test]
fn floating_start_is_rejected() {
    let text = throwing().replace("start = [0.55, 0.0, 0.15]", "start = [0.55, 0.0, 0.5]");
    let msg = error_of(&text);
    assert!(msg.contains("boxes[0].start"), "{msg}");
}

#[test]
fn nan_is_rejected() {
    let text = throwing().replace("force_max = 20.0", "force_max = nan");
    let msg = error_of(&text);
    assert!(msg.contains("limits.force_max"), "{msg}");
}

#[test]
fn non_positive_box_speed_is_rejected() {
    let text = throwing().replace("force_max = 20.0", "force_max = 20.0\nbox_speed = -0.5");
    let msg = error_of(&text);
    assert!(msg.contains("limits.box_speed"), "{msg}");
    assert!(msg.contains("-0.5"), "{msg}");
    assert!(msg.contains("a number > 0"), "{msg}");
}

#[test]
fn unknown_scenario_name_lists_builtins() {
    let e = Scenario::load("no-such-scenario").unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }));
    assert!(e.to_string().contains("throwing"), "{e}");
}

/// Line and column (1-based) of the first occurrence of `needle` in `text`.
fn line_col(text: &str, needle: &str) -> (usize, usize) {
    let at = text.find(needle).expect("needle in text");
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before[before.rfind('\n').map_or(0, |i| i + 1)..]
        .chars()
        .count()
        + 1;
    (line, col)
}

#[test]
fn validation_errors_give_line_and_column_of_the_field() {
    let text = throwing().replace("mass = 0.5", "mass = -0.5");
    let (line, col) = line_col(&text, "-0.5");
    let msg = error_of(&text);
    assert!(
        msg.starts_with(&format!(
            "test.toml:{line}:{col}: field `boxes[0].mass` = -0.5"
        )),
        "{msg}"
    );
}

#[test]
fn list_elements_are_located() {
    let text = throwing().replace("dt = [1.0, 0.5, 0.5, 0.1,", "dt = [1.0, 0.5, 0.5, -0.1,");
    let (line, col) = line_col(&text, "-0.1");
    let msg = error_of(&text);
    assert!(
        msg.starts_with(&format!("test.toml:{line}:{col}: field `dt[3]`")),
        "{msg}"
    );
}

#[test]
fn syntax_error_gives_line_and_column() {
    let msg = error_of("name = \"x\"\nhorizon = = 3\n");
    assert!(msg.starts_with("test.toml:2:11: "), "{msg}");
}

#[test]
fn wrong_type_names_line_column_and_field() {
    let text = throwing().replace("horizon = 14", "horizon = \"fourteen\"");
    let (line, col) = line_col(&text, "\"fourteen\"");
    let msg = error_of(&text);
    assert!(
        msg.starts_with(&format!(
            "test.toml:{line}:{col}: field `horizon`: invalid type"
        )),
        "{msg}"
    );
}

#[test]
fn unknown_field_names_its_line() {
    let text = throwing().replace("mass = 0.5", "mass = 0.5\nmas = 1.0");
    let (line, _) = line_col(&text, "mas = 1.0");
    let msg = error_of(&text);
    assert!(msg.starts_with(&format!("test.toml:{line}:")), "{msg}");
    assert!(msg.contains("unknown field `mas`"), "{msg}");
}

#[test]
fn builtin_scenarios_report_their_name_as_the_file() {
    let e =
        Scenario::from_toml(&throwing().replace("count = 1", "count = 0"), "throwing").unwrap_err();
    let msg = e.to_string();
    let (line, col) = line_col(&throwing(), "1\n# The unit starts");
    assert!(
        msg.starts_with(&format!("throwing:{line}:{col}: field `units.count` = 0")),
        "{msg}"
    );
}

#[test]
fn collinear_and_interior_vertices_are_rejected() {
    let collinear = throwing().replace(
        "min = [0.0, -1.0, 0.0]\nmax = [1.4, 1.0, 2.5]",
        "vertices = [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]",
    );
    let msg = error_of(&collinear);
    assert!(msg.contains("regions[0].vertices"), "{msg}");
    assert!(msg.contains("zero volume"), "{msg}");
    let interior = throwing().replace(
        "min = [0.0, -1.0, 0.0]\nmax = [1.4, 1.0, 2.5]",
        "vertices = [[0,-1,0],[1.4,-1,0],[0,1,0],[0,-1,2.5],[0.1,-0.9,0.1]]",
    );
    let msg = error_of(&interior);
    assert!(msg.contains("regions[0].vertices[4]"), "{msg}");
    assert!(msg.contains("not convex"), "{msg}");
}

#[test]
fn infinite_and_huge_numbers_are_rejected() {
    let text = throwing().replace("start = [0.55, 0.0, 0.15]", "start = [inf, 0.0, 0.15]");
    assert!(error_of(&text).contains("boxes[0].start"));
    let text = throwing().replace("mass = 0.5", "mass = 1e300");
    let msg = error_of(&text);
    assert!(
        msg.contains("boxes[0].mass") && msg.contains("≤ 1e9"),
        "{msg}"
    );
}

#[test]
fn oversized_problems_are_rejected() {
    let text = throwing().replace("count = 1", "count = 5000");
    let msg = error_of(&text);
    assert!(msg.contains("units.count"), "{msg}");
    assert!(msg.contains("binary MIP columns"), "{msg}");
    let msg = error_of(&throwing().replace("horizon = 14", "horizon = 100000"));
    assert!(msg.contains("≤ 1000"), "{msg}");
}

#[test]
fn goal_smaller_than_the_box_is_rejected() {
    let text = throwing().replace("max = [2.6, 0.3, 1.0]", "max = [2.2, 0.3, 1.0]");
    let msg = error_of(&text);
    assert!(msg.contains("boxes[0].goal"), "{msg}");
    assert!(msg.contains("at least as large as the box"), "{msg}");
}

/// Runs the `limms` binary; returns its exit code and standard error.
fn run_limms(args: &[&str]) -> (Option<i32>, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(args)
        .output()
        .expect("limms runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bad_scenario_file_exits_2_with_file_line_column() {
    let dir = std::env::temp_dir().join(format!("limms-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    let text = throwing().replace("mass = 0.5", "mass = 0.0");
    std::fs::write(&path, &text).unwrap();
    let (line, col) = line_col(&text, "0.0\nstart");
    let shown = path.display().to_string();
    for command in ["plan", "export-mip"] {
        let mut args = vec![command, shown.as_str()];
        if command == "export-mip" {
            args.push("/dev/null");
        }
        let (code, err) = run_limms(&args);
        assert_eq!(code, Some(2), "{command}: {err}");
        assert!(
            err.contains(&format!("{shown}:{line}:{col}: field `boxes[0].mass`")),
            "{err}"
        );
    }
    std::fs::write(&path, "name = \"x\"\nhorizon = [\n").unwrap();
    let (code, err) = run_limms(&["plan", &shown]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains(&format!("{shown}:3:1: ")), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn unknown_scenario_exits_2() {
    let (code, err) = run_limms(&["plan", "no-such-scenario"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no-such-scenario"), "{err}");
    assert!(err.contains("throwing"), "{err}");
}

#[test]
fn malformed_plan_exits_2_with_file_line_column() {
    let dir = std::env::temp_dir().join(format!("limms-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plan.json");
    std::fs::write(
        &path,
        "{\n  \"schema_version\": 1,\n  \"complete\": tru\n}\n",
    )
    .unwrap();
    let shown = path.display().to_string();
    let (code, err) = run_limms(&["check", &shown]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains(&format!("plan: {shown}:4:1: expected ident")),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn certainly_infeasible_scenario_exits_3() {
    let dir = std::env::temp_dir().join(format!("limms-heavy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("heavy.toml");
    std::fs::write(&path, throwing().replace("mass = 0.5", "mass = 50.0")).unwrap();
    let (code, err) = run_limms(&["plan", &path.display().to_string(), "--quiet"]);
    assert_eq!(code, Some(3), "{err}");
    assert!(err.contains("load vs f_max"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn mode_rules_are_validated_by_name_and_range() {
    let with = |rule: &str| format!("{}\n[[forbid]]\n{rule}\n", throwing());
    let e = error_of(&with("box = \"crate\"\nmode = \"free\""));
    assert!(
        e.contains("forbid[0].box") && e.contains("the name of a box: box"),
        "{e}"
    );
    let e = error_of(&with("box = \"box\"\nmode = \"arm\""));
    assert!(
        e.contains("forbid[0].mode") && e.contains("a box mode"),
        "{e}"
    );
    let e = error_of(&with("unit = 3\nmode = \"arm\""));
    assert!(
        e.contains("forbid[0].unit") && e.contains("units.count = 1"),
        "{e}"
    );
    let e = error_of(&with("unit = 0\nmode = \"arm\"\nsteps = [2, 40]"));
    assert!(e.contains("forbid[0].steps") && e.contains("≤ 13"), "{e}");
    let e = error_of(&with("unit = 0\nbox = \"box\"\nmode = \"arm\""));
    assert!(e.contains("exactly one of `unit`"), "{e}");
    // The valid form parses.
    Scenario::from_toml(&with("unit = 0\nmode = \"leg\""), "rule").unwrap();
}

/// A log filter that does not parse is bad input (exit 2) naming the
/// variable, before anything runs or is written.
#[test]
fn a_malformed_log_filter_is_an_input_error() {
    let dir = crate::common::temp_dir("bad-log-filter");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(["plan", "hardware-lift", "--out", dir.to_str().unwrap()])
        .env("LIMMS_LOG", "limms=loud")
        .output()
        .expect("runs limms");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("LIMMS_LOG") && stderr.contains("limms=loud"),
        "{stderr}"
    );
    assert!(!dir.join("plan.json").exists());
}
