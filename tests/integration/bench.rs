//! `limms bench` on one tiny scenario (2 units, 3 knots, 1 ADMM
//! iteration): the table and the JSON report agree with each other and
//! with the scenario. The figures themselves are measured by the bench,
//! not asserted here.

use crate::common::{limms, temp_dir};

#[test]
fn bench_prints_the_table_and_writes_the_json_report() {
    let dir = temp_dir("bench");
    let json = dir.join("bench.json");
    let (code, stdout, stderr) = limms(&[
        "bench",
        "tests/fixtures/scenario-logic.toml",
        "--iterations",
        "1",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("machine: "), "{stdout}");
    let header = stdout
        .lines()
        .find(|l| l.starts_with("scenario"))
        .expect("a table header");
    for column in ["MIP s", "NLP s", "polish s", "total s", "max viol", "check"] {
        assert!(header.contains(column), "{header}");
    }
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let runs = report["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 1);
    let run = &runs[0];
    assert_eq!(run["scenario"], "logic-seed");
    assert_eq!(run["config"], "limms");
    assert_eq!(run["knots"], 3);
    assert_eq!(run["units"], 2);
    assert_eq!(run["iterations"], 1);
    assert!(run["binary"].as_u64().unwrap() > 0);
    let status = run["status"].as_str().unwrap();
    assert!(
        status == "feasible" || status == "check_failed",
        "{status}: {}",
        run["reason"]
    );
    // The parts of the time are within the total.
    let secs = |k: &str| run[k].as_f64().unwrap();
    assert!(
        secs("mip_seconds") + secs("nlp_seconds") + secs("polish_seconds")
            <= secs("total_seconds") + 1e-9
    );
    // One repeat: the median row is the run itself, and it is in the table.
    assert_eq!(report["rows"][0]["repeats"], 1);
    assert_eq!(
        report["rows"][0]["median"]["total_seconds"],
        run["total_seconds"]
    );
    let row = stdout
        .lines()
        .find(|l| l.starts_with("logic-seed"))
        .expect("a row for the scenario");
    assert!(
        row.contains(&format!("{:.3}", secs("total_seconds"))),
        "{row}"
    );
}

#[test]
fn bench_rejects_zero_repeats_and_unknown_scenarios() {
    let (code, _, stderr) = limms(&["bench", "throwing", "--repeat", "0"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--repeat"), "{stderr}");
    let (code, _, stderr) = limms(&["bench", "no-such-scenario"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("no-such-scenario"), "{stderr}");
}
