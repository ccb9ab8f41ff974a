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
    assert!(msg.starts_with("test.toml:"), "{msg}");
    assert!(msg.contains("line"), "{msg}");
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
fn unknown_scenario_name_lists_builtins() {
    let e = Scenario::load("no-such-scenario").unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }));
    assert!(e.to_string().contains("throwing"), "{e}");
}
