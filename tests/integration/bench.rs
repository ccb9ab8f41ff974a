//! `limms bench` on one tiny scenario (2 units, 3 knots, 1 ADMM
//! iteration): the table and the JSON report agree with each other and
//! with the scenario. The figures themselves are measured by the bench,
//! not asserted here.

use std::path::Path;

use crate::common::{assert_no_temp_files, decode_png, limms, std_dev, temp_dir};

/// Runs `limms bench ARGS --json DIR/bench.json`, asserts exit 0 and a
/// table header with `columns`, and returns stdout and the parsed JSON.
fn bench_json(dir: &Path, args: &[&str], columns: &[&str]) -> (String, serde_json::Value) {
    let json = dir.join("bench.json");
    let mut all = vec!["bench"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--json", json.to_str().unwrap()]);
    let (code, stdout, stderr) = limms(&all);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("machine: "), "{stdout}");
    let header = stdout
        .lines()
        .find(|l| l.starts_with("scenario"))
        .expect("a table header");
    for column in columns {
        assert!(header.contains(column), "{header}");
    }
    let report = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    (stdout, report)
}

#[test]
fn bench_prints_the_table_and_writes_the_json_report() {
    let dir = temp_dir("bench");
    let (stdout, report) = bench_json(
        &dir,
        &["tests/fixtures/scenario-logic.toml", "--iterations", "1"],
        &["MIP s", "NLP s", "polish s", "total s", "max viol", "check"],
    );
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

/// `--compare paper` runs the scenario in both configurations, prints the
/// time ratio, and the paper's configuration solves one NLP over the whole
/// horizon per ADMM iteration (the `limms::admm` debug log names the knots
/// of every solve)
/// where limms's solves one per knot.
#[test]
fn bench_compare_paper_runs_a_whole_horizon_nlp_beside_the_per_knot_ones() {
    let dir = temp_dir("bench-paper");
    let json = dir.join("bench.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args([
            "bench",
            "tests/fixtures/scenario-logic.toml",
            "--iterations",
            "1",
            "--compare",
            "paper",
            "--json",
            json.to_str().unwrap(),
        ])
        .env("LIMMS_LOG", "limms::admm=debug")
        .output()
        .expect("runs limms");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let configs: Vec<&str> = report["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["config"].as_str().unwrap())
        .collect();
    assert_eq!(configs, ["limms", "paper"]);
    assert!(
        stdout.contains("logic-seed: paper / limms total time = "),
        "{stdout}"
    );
    // The limms run's log comes first: three per-knot NLPs (3 knots, 1
    // iteration), then the paper run's one NLP over knots 0-2.
    const PREFIX: &str = "DEBUG limms::admm: ";
    let lines: Vec<&str> = stderr
        .lines()
        .filter_map(|l| l.strip_prefix(PREFIX))
        .collect();
    assert!(!lines.is_empty(), "{stderr}");
    let per_knot: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].starts_with("knot "))
        .collect();
    let whole: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].starts_with("knots "))
        .collect();
    assert_eq!(per_knot.len(), 3, "{stderr}");
    assert_eq!(whole.len(), 1, "{stderr}");
    assert!(lines[whole[0]].starts_with("knots 0-2: "), "{stderr}");
    assert!(per_knot.iter().all(|&i| i < whole[0]), "{stderr}");
    // `--config paper` is the configuration of the whole bench, so it cannot
    // be compared with itself.
    let (code, _, stderr) = limms(&[
        "bench",
        "throwing",
        "--config",
        "paper",
        "--compare",
        "paper",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--config"), "{stderr}");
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

/// `limms bench --scaling horizon` on the two smallest horizons, one ADMM
/// iteration each: a table row per size, a drawn PNG, and a JSON report
/// whose runs carry the swept horizon.
#[test]
fn bench_scaling_prints_a_row_per_size_and_plots_it() {
    let dir = temp_dir("bench-scaling");
    let out = dir.to_str().unwrap();
    let (stdout, report) = bench_json(
        &dir,
        &[
            "--scaling",
            "horizon",
            "--sizes",
            "2,3",
            "--iterations",
            "1",
            "--out",
            out,
        ],
        &[
            "T", "cont.", "bin.", "rows", "iter", "MIP s", "NLP s", "polish s", "total s",
            "max viol", "check",
        ],
    );
    assert!(
        stdout.contains("scaling: horizon T (knots) = 2, 3 on `scaling`"),
        "{stdout}"
    );
    for name in ["scaling-T2 ", "scaling-T3 "] {
        assert!(
            stdout.lines().any(|l| l.starts_with(name)),
            "{name}: {stdout}"
        );
    }
    // The plot: a PNG (magic bytes), drawn on (not blank).
    let png = dir.join("scaling-horizon.png");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let (w, h, luma) = decode_png(&png);
    assert_eq!((w, h), (960, 600));
    assert!(std_dev(&luma) > 1.0);
    assert_no_temp_files(&dir);
    assert_eq!(report["sweep"], "horizon");
    assert_eq!(report["family"], "scaling");
    assert_eq!(report["sizes"], serde_json::json!([2, 3]));
    assert!(report["machine"].as_str().unwrap().contains("cores"));
    let runs = report["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for (run, t) in runs.iter().zip([2, 3]) {
        assert_eq!(run["knots"], t);
        assert_eq!(run["units"], 1);
        for k in ["continuous", "binary", "rows", "iterations"] {
            assert!(run[k].is_u64(), "{k}: {run}");
        }
        for k in [
            "mip_seconds",
            "nlp_seconds",
            "polish_seconds",
            "total_seconds",
        ] {
            assert!(run[k].is_f64(), "{k}: {run}");
        }
        assert!(run["status"].is_string(), "{run}");
    }
    assert_eq!(report["rows"].as_array().unwrap().len(), 2);
}

#[test]
fn bench_scaling_rejects_sizes_out_of_range() {
    let (code, _, stderr) = limms(&["bench", "--scaling", "units", "--sizes", "2,9"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--sizes") && stderr.contains("1 to 8"),
        "{stderr}"
    );
}
