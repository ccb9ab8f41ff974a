//! Outputs: plan.json and its atomic writer, and what is rendered from a
//! plan: `viewer.html` and the plots (documented in docs/outputs.md).

pub mod plan;
pub mod plots;
pub mod simulation;
pub mod table;
pub mod viewer;

use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// Writes `bytes` to `path` atomically: a temporary file in the same
/// directory, then a rename, so a killed run never leaves a truncated file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
    }
    let tmp = path.with_extension(format!("tmp.{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(|source| Error::Io {
        path: tmp.clone(),
        source,
    })?;
    std::fs::rename(&tmp, path).map_err(io)
}

/// The file `name` in the directory of `plan_path` (the current directory
/// for a bare file name), if it exists: a `gait.json` or `simulation.json`
/// beside its plan.
pub fn file_beside(plan_path: &Path, name: &str) -> Option<PathBuf> {
    let dir = plan_path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let path = dir.join(name);
    path.is_file().then_some(path)
}

/// Serialises a plan to pretty JSON and writes it atomically.
pub fn write_plan(path: &Path, plan: &plan::Plan) -> Result<()> {
    let text = serde_json::to_string_pretty(plan).map_err(|e| Error::Plan(e.to_string()))?;
    write_atomic(path, text.as_bytes())
}

/// Reads a plan file.
pub fn read_plan(path: &Path) -> Result<plan::Plan> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    plan_from_json(&text, &path.display().to_string())
}

/// Parses plan JSON text; `origin` (a file name) starts the error message,
/// followed by the line and column of the problem.
pub fn plan_from_json(text: &str, origin: &str) -> Result<plan::Plan> {
    serde_json::from_str(text).map_err(|e| {
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        let message = full.strip_suffix(&suffix).unwrap_or(&full);
        // serde_json counts a position just after a newline as column 0.
        Error::Plan(format!(
            "{origin}:{}:{}: {message}",
            e.line(),
            e.column().max(1)
        ))
    })
}

/// Writes everything rendered from a plan into `dir`, each file atomically:
/// `viewer.html`, `convergence.png`, `convergence.svg` and `forces.png`.
/// Returns the paths written, in that order.
pub fn write_renderings(dir: &Path, plan: &plan::Plan) -> Result<Vec<PathBuf>> {
    write_renderings_with_gait(dir, plan, None)
}

/// [`write_renderings`] with a refined gait the viewer plays
/// (`viewer::viewer_html_with_gait`).
pub fn write_renderings_with_gait(
    dir: &Path,
    plan: &plan::Plan,
    gait: Option<&crate::gait::Gait>,
) -> Result<Vec<PathBuf>> {
    write_renderings_with(dir, plan, gait, None)
}

/// [`write_renderings_with_gait`] with the physics judge's report, whose
/// simulated boxes the viewer draws (`viewer::viewer_html_with`).
pub fn write_renderings_with(
    dir: &Path,
    plan: &plan::Plan,
    gait: Option<&crate::gait::Gait>,
    simulation: Option<&simulation::SimulationReport>,
) -> Result<Vec<PathBuf>> {
    let html = dir.join("viewer.html");
    let conv_png = dir.join("convergence.png");
    let conv_svg = dir.join("convergence.svg");
    let forces = dir.join("forces.png");
    write_atomic(
        &html,
        viewer::viewer_html_with(plan, gait, simulation)?.as_bytes(),
    )?;
    write_atomic(&conv_png, &plots::convergence_png(plan, &conv_png)?)?;
    write_atomic(
        &conv_svg,
        plots::convergence_svg(plan, &conv_svg)?.as_bytes(),
    )?;
    write_atomic(&forces, &plots::forces_png(plan, &forces)?)?;
    Ok(vec![html, conv_png, conv_svg, forces])
}
