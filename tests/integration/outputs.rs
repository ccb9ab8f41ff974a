//! What `limms plan` and `limms render` write next to plan.json: the plots
//! decode at their documented size and plot exactly the plan's numbers, the
//! viewer is one self-contained page, and `limms render` fails cleanly on
//! bad input. Runs on the committed fixture plan (no planning).

use std::path::Path;

use crate::common::{assert_no_temp_files, decode_png, fixture, limms, std_dev, temp_dir, FIXTURE};
use limms::output::plots::{
    convergence_series, force_series, Series, CONVERGENCE_SIZE, FORCES_SIZE,
};

#[test]
fn fixture_plan_passes_the_checker() {
    // The fixture must stay a valid plan of the current schema and checker;
    // tests/fixtures/README.md says how to regenerate it.
    let p = fixture();
    let report = limms::check::check_plan(&p, 1e-6);
    assert!(report.passed, "{:#?}", report.families);
}

#[test]
fn convergence_series_are_the_plans_residuals() {
    let p = fixture();
    let series = convergence_series(&p);
    let labels: Vec<&str> = series.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "r_pB mean",
            "r_pB max",
            "r_pL mean",
            "r_pL max",
            "r_RL mean",
            "r_RL max"
        ]
    );
    let its = &p.admm.iterations;
    assert!(!its.is_empty());
    for s in &series {
        assert_eq!(s.points.len(), its.len(), "{}", s.label);
    }
    for (i, it) in its.iter().enumerate() {
        let r = &it.residuals;
        let expected = [
            r.box_position.mean,
            r.box_position.max,
            r.joint_position.mean,
            r.joint_position.max,
            r.joint_rotation.mean,
            r.joint_rotation.max,
        ];
        for (s, want) in series.iter().zip(expected) {
            assert_eq!(s.points[i], (it.iteration as f64, want), "{}", s.label);
        }
    }
}

/// Every plotted point is the norm of the force the plan lists for that
/// contact at that knot, and every listed force is plotted once.
fn assert_series_are_the_force_norms(p: &limms::output::plan::Plan) -> Vec<Series> {
    let series = force_series(p);
    let listed: usize = p.steps.iter().map(|s| s.forces.len()).sum();
    let plotted: usize = series.iter().map(|s| s.points.len()).sum();
    assert_eq!(plotted, listed);
    for s in &series {
        for &(t, n) in &s.points {
            let step = p.steps.iter().find(|st| st.time == t).expect("a knot time");
            let f = step
                .forces
                .iter()
                .find(|f| format!("box {} face {} unit {}", f.box_index, f.face, f.unit) == s.label)
                .expect("the contact at that knot");
            let norm = f.force.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert_eq!(n, norm);
        }
    }
    series
}

fn runs(series: &[Series]) -> Vec<(&str, Vec<f64>)> {
    series
        .iter()
        .map(|s| (s.label.as_str(), s.points.iter().map(|p| p.0).collect()))
        .collect()
}

#[test]
fn force_series_are_the_plans_force_norms() {
    // The throwing plan pushes the box with one contact (unit 0's base on
    // face 1) at knots 2 and 3 (1.5 s, 2.0 s), before the throw: one run.
    let p = fixture();
    let series = assert_series_are_the_force_norms(&p);
    assert_eq!(runs(&series), [("box 0 face 1 unit 0", vec![1.5, 2.0])]);
    assert!(
        series[0].points.iter().all(|&(_, n)| n > 1.0),
        "{:?}",
        series[0].points
    );

    // The fixture holds the box only once; a synthetic second grasp of the
    // same contact at knots 9–10 (the knot-2 force copied there) is a second
    // run with the same label, and a second contact (face 0 at knot 3, half
    // the force) a series of its own, sorted after face 0 < face 1.
    let mut q = p.clone();
    let grasp = q.steps[2].forces[0].clone();
    for t in [9, 10] {
        q.steps[t].forces.push(grasp.clone());
    }
    let mut other = q.steps[3].forces[0].clone();
    other.face = 0;
    other.force = other.force.map(|x| x / 2.0);
    q.steps[3].forces.push(other);
    let series = assert_series_are_the_force_norms(&q);
    let (t9, t10) = (q.steps[9].time, q.steps[10].time);
    assert_eq!(
        runs(&series),
        [
            ("box 0 face 0 unit 0", vec![2.0]),
            ("box 0 face 1 unit 0", vec![1.5, 2.0]),
            ("box 0 face 1 unit 0", vec![t9, t10]),
        ]
    );
}

#[test]
fn renderings_decode_at_their_size_and_are_not_blank() {
    let p = fixture();
    let dir = temp_dir("renderings");
    let files = limms::output::write_renderings(&dir, &p).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "viewer.html",
            "convergence.png",
            "convergence.svg",
            "forces.png"
        ]
    );
    for (name, size) in [
        ("convergence.png", CONVERGENCE_SIZE),
        ("forces.png", FORCES_SIZE),
    ] {
        let (w, h, luma) = decode_png(&dir.join(name));
        assert_eq!((w, h), size, "{name}");
        // White background with axes, text and coloured lines.
        assert!(std_dev(&luma) > 10.0, "{name} looks blank");
        let dark = luma.iter().filter(|&&y| y < 128.0).count();
        assert!(dark > 2000, "{name}: only {dark} dark pixels (no text?)");
    }
    let svg = std::fs::read_to_string(dir.join("convergence.svg")).unwrap();
    assert!(svg.contains("<svg"), "not an SVG");
    assert!(svg.contains("r_pB mean") && svg.contains("ADMM iteration"));
    // No temporary files left behind by the atomic writes.
    assert_no_temp_files(&dir);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn viewer_is_one_offline_page_with_the_plan() {
    let p = fixture();
    let html = limms::output::viewer::viewer_html(&p).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    // Everything inline: no external script or style sheet, and the page's
    // own parts (all but the three.js library) request nothing.
    assert!(!html.contains("<script src") && !html.contains("<link"));
    let lib_start = html.find("id=\"three-src\">").expect("three.js element");
    let lib_end = lib_start + html[lib_start..].find("</script>").unwrap();
    let own = format!("{}{}", &html[..lib_start], &html[lib_end..]);
    for needle in [
        "fetch(",
        "XMLHttpRequest",
        "http://",
        "https://",
        "import(\"",
        "src=",
    ] {
        assert!(!own.contains(needle), "viewer.html contains {needle}");
    }
    assert!(html.contains("window.limmsViewer"));
    assert!(html.contains("\"name\":\"throwing\""));
    // Exactly the three script elements of the template.
    assert_eq!(html.matches("<script").count(), 3);
    assert_eq!(html.matches("</script>").count(), 3);
}

#[test]
fn render_command_rebuilds_the_outputs() {
    let dir = temp_dir("render-cli");
    let (code, stdout, stderr) = limms(&["render", FIXTURE, "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    for name in [
        "viewer.html",
        "convergence.png",
        "convergence.svg",
        "forces.png",
    ] {
        assert!(dir.join(name).is_file(), "{name} missing");
        assert!(stdout.contains(name), "{stdout}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_command_rejects_bad_input_with_the_file_name() {
    let dir = temp_dir("render-bad");
    let missing = dir.join("missing.json");
    let (code, _, stderr) = limms(&["render", missing.to_str().unwrap()]);
    assert_eq!(code, 6, "{stderr}");
    assert!(stderr.contains("missing.json"), "{stderr}");

    let garbage = dir.join("garbage.json");
    std::fs::write(&garbage, "{ not json").unwrap();
    let (code, _, stderr) = limms(&["render", garbage.to_str().unwrap()]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("garbage.json"), "{stderr}");

    // Valid JSON, wrong shape: a unit with 3 frames instead of 8.
    let mut p = fixture();
    p.steps[2].units[0].frames.truncate(3);
    let broken = dir.join("broken.json");
    limms::output::write_plan(&broken, &p).unwrap();
    let (code, _, stderr) = limms(&["render", broken.to_str().unwrap()]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("broken.json") && stderr.contains("not a well-formed plan"),
        "{stderr}"
    );
    assert!(!Path::new(&dir.join("viewer.html")).exists());
    assert!(!stderr.contains("panicked"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plan_command_writes_the_renderings_and_a_json_log() {
    let dir = temp_dir("plan-json-log");
    // One ADMM iteration on the default work limits (a wall-clock limit
    // would make the test depend on the machine's load): the plan may fail
    // the checker (exit 1), but every file is written and the log is complete.
    let (code, stdout, stderr) = limms(&[
        "plan",
        "throwing",
        "--iterations",
        "1",
        "--json-log",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(code == 0 || code == 1, "exit {code}: {stderr}");
    for name in [
        "plan.json",
        "viewer.html",
        "convergence.png",
        "convergence.svg",
        "forces.png",
    ] {
        assert!(dir.join(name).is_file(), "{name} missing");
    }
    let lines: Vec<serde_json::Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("not JSON ({e}): {l}")))
        .collect();
    let events: Vec<&str> = lines.iter().map(|l| l["event"].as_str().unwrap()).collect();
    assert_eq!(events, ["iteration", "done"], "{stdout}");
    let p = limms::output::read_plan(&dir.join("plan.json")).unwrap();
    let it: limms::admm::IterationReport = serde_json::from_value(lines[0].clone()).unwrap();
    assert_eq!(it, p.admm.iterations[0]);
    assert_eq!(lines[1]["check_passed"], p.check.passed);
    assert!(lines[1]["elapsed_seconds"].as_f64().unwrap() > 0.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn quiet_and_json_log_exclude_each_other() {
    let (code, _, stderr) = limms(&["plan", "throwing", "--quiet", "--json-log"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--json-log"), "{stderr}");
}

/// A plan with absurd residuals (1e300, infinite, NaN) and iteration
/// numbers still plots its convergence, at once, on a finite log axis.
#[test]
fn absurd_residuals_still_plot() {
    let mut plan = fixture();
    let n = plan.admm.iterations.len();
    assert!(n >= 2, "the fixture has iterations");
    plan.admm.iterations[0].residuals.box_position.max = 1e300;
    plan.admm.iterations[0].residuals.joint_position.mean = f64::INFINITY;
    plan.admm.iterations[1].residuals.joint_rotation.max = f64::NAN;
    plan.admm.iterations[1].iteration = usize::MAX / 2;
    let dir = temp_dir("absurd-residuals");
    let svg = limms::output::plots::convergence_svg(&plan, &dir.join("c.svg")).unwrap();
    assert!(svg.contains("<svg"), "{}", &svg[..svg.len().min(200)]);
}

/// A reader that closes the pipe before limms writes (`limms check PLAN |
/// head -0`) ends limms by SIGPIPE, quietly, as any Unix tool: no panic
/// about a broken pipe on stderr.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_limms_quietly() {
    use std::os::unix::process::ExitStatusExt;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(["check", FIXTURE])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.signal(), Some(libc::SIGPIPE), "{:?}", out.status);
}
