//! viewer.html in headless Chromium: the page renders a non-blank WebGL
//! scene, holds the plan's units, boxes and regions, and moving the time
//! slider moves the units, interpolating between knots.
//!
//! A separate test target that plain `cargo test` leaves out (`test = false`
//! in Cargo.toml): `cargo test --release --test browser` runs it, and then
//! a missing Chromium is a failure, not a skip. The browser is
//! `$LIMMS_CHROMIUM`, else the first of `chromium`, `chromium-browser`,
//! `google-chrome` on PATH.

#[path = "integration/common/mod.rs"]
mod common;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{decode_png, fixture, std_dev, temp_dir};
use limms::output::plan::Plan;

fn chromium() -> PathBuf {
    if let Some(p) = std::env::var_os("LIMMS_CHROMIUM") {
        return PathBuf::from(p);
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        for dir in std::env::split_paths(&path) {
            let candidate = dir.join(name);
            if candidate.is_file() {
                return candidate;
            }
        }
    }
    panic!(
        "the browser tests need Chromium and none was found (set LIMMS_CHROMIUM or \
         `apt-get install -y chromium`)"
    );
}

/// How long one Chromium run may take before the test fails.
const CHROMIUM_TIMEOUT: Duration = Duration::from_secs(120);

/// Runs headless Chromium on `url` with `mode` (`--dump-dom` or
/// `--screenshot=…`); returns stdout. Fails after [`CHROMIUM_TIMEOUT`].
fn run_chromium(url: &str, mode: &str, profile: &Path) -> String {
    let browser = chromium();
    let mut child = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--window-size=1280,800",
            "--virtual-time-budget=10000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(mode)
        .arg(url)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {}: {e}", browser.display()));
    let mut stdout = child.stdout.take().expect("piped stdout");
    let mut stderr = child.stderr.take().expect("piped stderr");
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stdout.read_to_string(&mut s);
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waits for chromium") {
            break status;
        }
        if start.elapsed() > CHROMIUM_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish within {CHROMIUM_TIMEOUT:?} on {url}");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let (out, err) = (
        out.join().unwrap_or_default(),
        err.join().unwrap_or_default(),
    );
    assert!(status.success(), "chromium failed ({status}): {err}");
    out
}

/// Writes viewer.html of the fixture into a fresh directory.
fn page(name: &str) -> (Plan, PathBuf) {
    let p = fixture();
    let dir = temp_dir(name);
    limms::output::write_renderings(&dir, &p).unwrap();
    (p, dir)
}

/// The selftest state the page writes into `<pre id="state">`.
fn selftest_state(dom: &str) -> serde_json::Value {
    let start = dom
        .find("<pre id=\"state\"")
        .and_then(|i| dom[i..].find('>').map(|j| i + j + 1))
        .unwrap_or_else(|| {
            panic!(
                "no #state element in the DOM:\n{}",
                &dom[..dom.len().min(2000)]
            )
        });
    let end = start + dom[start..].find("</pre>").expect("#state closes");
    let text = dom[start..end]
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("#state is not JSON ({e}): {text}"))
}

fn positions(v: &serde_json::Value) -> Vec<Vec<[f64; 3]>> {
    serde_json::from_value(v.clone()).expect("unit positions")
}

fn max_diff(a: &[Vec<[f64; 3]>], b: &[Vec<[f64; 3]>]) -> f64 {
    let mut m = 0.0f64;
    for (ua, ub) in a.iter().zip(b) {
        assert_eq!(ua.len(), ub.len());
        for (pa, pb) in ua.iter().zip(ub) {
            for k in 0..3 {
                m = m.max((pa[k] - pb[k]).abs());
            }
        }
    }
    m
}

/// Frame positions of every unit at knot `k`, linearly blended towards knot
/// `k + 1` by `s`.
fn plan_positions(p: &Plan, k: usize, s: f64) -> Vec<Vec<[f64; 3]>> {
    let next = (k + 1).min(p.steps.len() - 1);
    p.steps[k]
        .units
        .iter()
        .zip(&p.steps[next].units)
        .map(|(a, b)| {
            a.frames
                .iter()
                .zip(&b.frames)
                .map(|(fa, fb)| {
                    [0, 1, 2].map(|i| fa.position[i] + s * (fb.position[i] - fa.position[i]))
                })
                .collect()
        })
        .collect()
}

#[test]
fn viewer_holds_the_plan_and_the_slider_moves_the_units() {
    let (p, dir) = page("browser-dom");
    // Knot 0, halfway through step 0 (dt = 1 s), knot 3 (the arm pushes the
    // box: one force), the end, and knot 4 (the box still held, no force:
    // its latch opens before knot 5).
    let (t3, t4) = (p.steps[3].time, p.steps[4].time);
    let end = p.steps.last().unwrap().time;
    let half = p.steps[0].dt.unwrap() / 2.0;
    let url = format!(
        "file://{}#selftest=0,{half},{t3},{end},{t4}",
        dir.join("viewer.html").display()
    );
    let dom = run_chromium(&url, "--dump-dom", &dir.join("profile"));
    let state = selftest_state(&dom);
    assert_eq!(state["ok"], true, "{state}");

    let counts = &state["counts"];
    let s = &p.scenario;
    assert_eq!(counts["units"], s.units.count as u64, "{counts}");
    assert_eq!(counts["boxes"], s.boxes.len() as u64, "{counts}");
    assert_eq!(counts["regions"], s.regions.len() as u64, "{counts}");
    assert_eq!(counts["goals"], s.boxes.len() as u64, "{counts}");
    assert_eq!(counts["wall_anchors"], s.anchors.len() as u64, "{counts}");
    assert_eq!(counts["steps"], p.steps.len() as u64, "{counts}");
    assert_eq!(counts["sim_boxes"], 0, "no simulation.json: {counts}");
    assert!((state["duration"].as_f64().unwrap() - end).abs() < 1e-9);

    let samples = state["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 5);
    let at = |i: usize| positions(&samples[i]["units"]);
    // The slider shows the plan's frames at the knots and blends between them.
    assert!(max_diff(&at(0), &plan_positions(&p, 0, 0.0)) < 1e-9);
    assert!(max_diff(&at(1), &plan_positions(&p, 0, 0.5)) < 1e-9);
    assert!(max_diff(&at(2), &plan_positions(&p, 3, 0.0)) < 1e-9);
    assert!(max_diff(&at(4), &plan_positions(&p, 4, 0.0)) < 1e-9);
    let last = p.steps.len() - 1;
    assert!(max_diff(&at(3), &plan_positions(&p, last, 0.0)) < 1e-9);
    // Moving the slider changes the poses.
    assert!(max_diff(&at(0), &at(2)) > 0.1, "the unit did not move");
    assert_eq!(samples[2]["step"], 3);
    assert_eq!(samples[4]["step"], 4);
    assert_eq!(samples[0]["label"], "t=0: box stable, unit 0 free");
    assert_eq!(samples[2]["label"], "t=3: box manipulated, unit 0 arm");
    assert_eq!(samples[4]["label"], "t=4: box manipulated, unit 0 arm");
    assert_eq!(samples[2]["forces"], 1, "one contact-force arrow at knot 3");
    assert_eq!(samples[4]["forces"], 0, "no contact force at knot 4");
    assert_eq!(samples[0]["forces"], 0, "no contact force at knot 0");
    // The box follows the plan at the knots (it rises while pushed).
    for (i, knot) in [(2, 3), (4, 4)] {
        let b: Vec<f64> = serde_json::from_value(samples[i]["boxes"][0].clone()).unwrap();
        for k in 0..3 {
            assert!((b[k] - p.steps[knot].boxes[0].position[k]).abs() < 1e-9);
        }
    }
    // WebGL drew a scene, not a blank canvas.
    let canvas = &state["canvas"];
    assert!(
        canvas["std"].as_f64().unwrap() > 5.0,
        "blank canvas: {canvas}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn viewer_screenshot_is_not_blank() {
    let (p, dir) = page("browser-shot");
    let shot = dir.join("viewer.png");
    let url = format!(
        "file://{}#selftest={}",
        dir.join("viewer.html").display(),
        p.steps[4].time
    );
    run_chromium(
        &url,
        &format!("--screenshot={}", shot.display()),
        &dir.join("profile"),
    );
    let (w, h, luma) = decode_png(&shot);
    assert_eq!((w, h), (1280, 800));
    assert!(std_dev(&luma) > 10.0, "the screenshot looks blank");
    // The 3D view (the middle band between the panels) is not uniform either.
    let band: Vec<f64> = luma[(w * h / 3) as usize..(w * h / 2) as usize].to_vec();
    assert!(std_dev(&band) > 3.0, "the 3D view looks blank");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The real quadruped-walk plan (`tests/fixtures/quadruped-walk-idealised.plan.json`)
/// refined into a crawl: the viewer plays the gait's sub-steps, not the
/// knots, inside the quadruped segment.
/// With a physics report (here a made-up one: every simulated centre 0.1 m
/// beside the plan's), the page draws a ghost box per box at the simulated
/// centre of the knot shown.
#[test]
fn viewer_draws_the_simulated_boxes() {
    use limms::output::simulation::{BoxVerdict, Engine, SimSample, SimulationReport, THRESHOLDS};
    let p = fixture();
    let beside = |k: usize| {
        let mut q = p.steps[k].boxes[0].position;
        q[0] += 0.1;
        q
    };
    let sample = |k: usize| SimSample {
        knot: Some(k),
        time: p.steps[k].time,
        position: beside(k),
        velocity: [0.0; 3],
        tilt: 0.0,
    };
    let last = p.steps.len() - 1;
    let report = SimulationReport {
        engine: Engine {
            mujoco_version: "test".into(),
            timestep: 1e-3,
            solref: vec![],
            solimp: vec![],
            cone: "elliptic".into(),
            multiccd: true,
        },
        settle: 1.0,
        thresholds: THRESHOLDS,
        passed: false,
        boxes: vec![BoxVerdict {
            name: p.scenario.boxes[0].name.clone(),
            goal_mode: p.scenario.boxes[0].goal.mode,
            worst_deviation: 0.1,
            worst_knot: 0,
            end_deviation: 0.1,
            final_position: beside(last),
            final_speed: 0.0,
            max_tilt: 0.0,
            goal_excess: 0.0,
            inside_goal: true,
            passed: false,
            failures: vec![],
            samples: (0..p.steps.len()).map(sample).collect(),
            end: sample(last),
        }],
    };
    let dir = temp_dir("browser-simulation");
    limms::output::write_renderings_with(&dir, &p, None, Some(&report)).unwrap();
    let url = format!(
        "file://{}#selftest={}",
        dir.join("viewer.html").display(),
        p.steps[4].time
    );
    let dom = run_chromium(&url, "--dump-dom", &dir.join("profile"));
    let state = selftest_state(&dom);
    assert_eq!(state["ok"], true, "{state}");
    assert_eq!(state["counts"]["sim_boxes"], 1, "{state}");
    let ghost: Vec<f64> = serde_json::from_value(state["samples"][0]["sim_boxes"][0].clone())
        .expect("a simulated box position");
    for k in 0..3 {
        assert!((ghost[k] - beside(4)[k]).abs() < 1e-9, "{ghost:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn viewer_plays_the_refined_gait() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/quadruped-walk-idealised.plan.json");
    let p = limms::output::read_plan(&path).expect("the quadruped fixture reads");
    let gait = limms::gait::refine_gait(&p, &limms::gait::GaitSettings::default())
        .expect("the quadruped-walk plan refines");
    let dir = temp_dir("browser-gait");
    limms::output::write_renderings_with_gait(&dir, &p, Some(&gait)).unwrap();
    let seg = &gait.segments[0];
    // The first sub-step with a leg in the air, and halfway to the next one.
    let i = seg
        .substeps
        .iter()
        .position(|s| s.swing_unit.is_some() && s.knot.is_none())
        .expect("a swing");
    let (a, b) = (&seg.substeps[i], &seg.substeps[i + 1]);
    let mid = 0.5 * (a.time + b.time);
    let url = format!(
        "file://{}#selftest={},{mid}",
        dir.join("viewer.html").display(),
        a.time
    );
    let dom = run_chromium(&url, "--dump-dom", &dir.join("profile"));
    let state = selftest_state(&dom);
    assert_eq!(state["ok"], true, "{state}");
    let total: usize = gait.segments.iter().map(|s| s.substeps.len()).sum();
    assert_eq!(state["counts"]["gait_substeps"], total as u64);
    let samples = state["samples"].as_array().expect("samples");
    assert_eq!(samples[0]["gait"]["substep"], i as u64, "{}", samples[0]);
    assert_eq!(
        samples[0]["gait"]["swing_unit"],
        a.swing_unit.map(|u| u as u64).unwrap()
    );
    let units = |k: usize| positions(&samples[k]["units"]);
    let legs = |u: f64| -> Vec<(usize, Vec<[f64; 3]>)> {
        a.legs
            .iter()
            .zip(&b.legs)
            .map(|(la, lb)| {
                let pts = la
                    .points
                    .iter()
                    .zip(&lb.points)
                    .map(|(pa, pb)| [0, 1, 2].map(|k| pa[k] + u * (pb[k] - pa[k])))
                    .collect();
                (la.unit, pts)
            })
            .collect()
    };
    for (k, u) in [(0, 0.0), (1, 0.5)] {
        let shown = units(k);
        for (unit, want) in legs(u) {
            let d = max_diff(&shown[unit..=unit], &[want]);
            assert!(d < 1e-9, "sample {k}: unit {unit} is {d} m off the gait");
        }
    }
    // Between the knots the legs follow the gait, not the knots' blend.
    let t = a.time;
    let k = p.steps.iter().rposition(|s| s.time <= t).unwrap();
    let s = (t - p.steps[k].time) / (p.steps[k + 1].time - p.steps[k].time);
    assert!(
        max_diff(&units(0), &plan_positions(&p, k, s)) > 0.01,
        "the viewer shows the knots' blend, not the gait"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
