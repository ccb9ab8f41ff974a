//! Helpers shared by the integration tests (`tests/integration/*.rs`) and
//! the browser tests (`tests/browser.rs`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use limms::output::plan::Plan;

/// The committed plan of `limms plan throwing` (see tests/fixtures/README.md).
pub const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/throwing.plan.json"
);

/// Reads the fixture plan.
pub fn fixture() -> Plan {
    limms::output::read_plan(Path::new(FIXTURE)).expect("the fixture plan reads")
}

/// A fresh, empty directory under the system temp dir, unique to this
/// process and `name`.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("limms-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Asserts that `dir` holds no temporary file of an atomic write
/// (`output::write_atomic` names them `*.tmp`).
pub fn assert_no_temp_files(dir: &Path) {
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

/// Runs the `limms` binary: (exit code, stdout, stderr).
pub fn limms(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(args)
        .output()
        .expect("runs limms");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Decodes an 8-bit RGB or RGBA PNG: (width, height, luminance per pixel).
pub fn decode_png(path: &Path) -> (u32, u32, Vec<f64>) {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = decoder
        .read_info()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut buf)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(info.bit_depth, png::BitDepth::Eight, "{}", path.display());
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("{}: unexpected colour type {other:?}", path.display()),
    };
    let luma = buf[..info.buffer_size()]
        .chunks(channels)
        .map(|p| 0.299 * p[0] as f64 + 0.587 * p[1] as f64 + 0.114 * p[2] as f64)
        .collect();
    (info.width, info.height, luma)
}

/// Standard deviation of a sample.
pub fn std_dev(v: &[f64]) -> f64 {
    let n = v.len().max(1) as f64;
    let mean = v.iter().sum::<f64>() / n;
    (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt()
}

/// Asserts that a box of `s`'s first box's size centred at `position` has
/// every corner inside that box's goal (`what` names the plan in messages).
pub fn assert_box_inside_goal(s: &limms::scenario::Scenario, position: [f64; 3], what: &str) {
    assert_box_inside_its_goal(s, 0, position, what);
}

/// Asserts that box `b` of `s` centred at `position` has every corner inside
/// its goal (`what` names the plan in messages).
pub fn assert_box_inside_its_goal(
    s: &limms::scenario::Scenario,
    b: usize,
    position: [f64; 3],
    what: &str,
) {
    let goal = limms::model::Polytope::from_shape(&s.boxes[b].goal.shape).expect("goal");
    for c in limms::model::corner_offsets(s.boxes[b].size) {
        let q = [0, 1, 2].map(|k| position[k] + c[k]);
        assert!(
            goal.contains(q, 1e-6),
            "{what}: box {b}'s corner {q:?} outside its goal"
        );
    }
}
