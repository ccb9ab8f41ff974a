//! Plots of a plan, drawn with `plotters`: `convergence.png` / `.svg` (the
//! ADMM consensus residuals per iteration, log scale, like the paper's
//! convergence figure) and `forces.png` (contact force norms over time with
//! the f_max line), and the seconds-versus-size plot of
//! `limms bench --scaling`.
//!
//! Text is rendered with `ab_glyph` and the DejaVu Sans font embedded from
//! `assets/fonts/`, so plotting needs no system font library.

use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use super::plan::Plan;
use crate::{Error, Result};

/// Pixel size of `convergence.png` (and the SVG's canvas), width × height.
pub const CONVERGENCE_SIZE: (u32, u32) = (960, 600);
/// Pixel size of `forces.png`, width × height.
pub const FORCES_SIZE: (u32, u32) = (960, 480);

/// Residuals at or below this are drawn at this value on the log axis.
const LOG_FLOOR: f64 = 1e-12;

/// Residuals at or above this (and non-finite ones) are drawn at this value
/// on the log axis: a plan with absurd residuals still plots, on a finite
/// axis of at most 24 decades.
const LOG_CEILING: f64 = 1e12;

/// Most iteration labels on the convergence plot's x axis.
const MAX_X_LABELS: usize = 32;

/// A residual as the log axis draws it, within [LOG_FLOOR, LOG_CEILING].
fn on_log_axis(y: f64) -> f64 {
    if y.is_nan() {
        LOG_CEILING
    } else {
        y.clamp(LOG_FLOOR, LOG_CEILING)
    }
}

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";

/// One plotted line: its legend label and its (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label, e.g. `r_pB mean`.
    pub label: String,
    /// Points in plot order.
    pub points: Vec<(f64, f64)>,
}

/// The six convergence series of a plan: r_pB, r_pL and r_RL (box position,
/// joint position, link rotation), each as `mean` then `max`, one point per
/// ADMM iteration (x = the 0-based iteration index, y = the residual as
/// `plan.admm.iterations` holds it).
pub fn convergence_series(plan: &Plan) -> Vec<Series> {
    type Pick = fn(&crate::admm::Residuals) -> crate::admm::Stat;
    let quantities: [(&str, Pick); 3] = [
        ("r_pB", |r| r.box_position),
        ("r_pL", |r| r.joint_position),
        ("r_RL", |r| r.joint_rotation),
    ];
    let mut out = Vec::new();
    for (name, pick) in quantities {
        for (stat, max) in [("mean", false), ("max", true)] {
            let points = plan
                .admm
                .iterations
                .iter()
                .map(|it| {
                    let s = pick(&it.residuals);
                    (it.iteration as f64, if max { s.max } else { s.mean })
                })
                .collect();
            out.push(Series {
                label: format!("{name} {stat}"),
                points,
            });
        }
    }
    out
}

/// Contact force norms over time, one series per contact (box, face, unit),
/// labelled `box B face F unit L`. A point (knot time, ‖f‖ in N) for every knot
/// where the contact is listed; knots where it is absent split the series
/// into runs, each run returned as its own [`Series`] with the same label.
pub fn force_series(plan: &Plan) -> Vec<Series> {
    let mut keys: Vec<(usize, usize, usize)> = Vec::new();
    for step in &plan.steps {
        for f in &step.forces {
            let key = (f.box_index, f.face, f.unit);
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
    }
    keys.sort_unstable();
    let mut out = Vec::new();
    for (b, face, unit) in keys {
        let label = format!("box {b} face {face} unit {unit}");
        let mut run: Vec<(f64, f64)> = Vec::new();
        for step in &plan.steps {
            let force = step
                .forces
                .iter()
                .find(|f| (f.box_index, f.face, f.unit) == (b, face, unit));
            match force {
                Some(f) => {
                    let n = f.force.iter().map(|x| x * x).sum::<f64>().sqrt();
                    run.push((step.time, n));
                }
                None if !run.is_empty() => out.push(Series {
                    label: label.clone(),
                    points: std::mem::take(&mut run),
                }),
                None => {}
            }
        }
        if !run.is_empty() {
            out.push(Series {
                label: label.clone(),
                points: run,
            });
        }
    }
    out
}

/// Registers the embedded font with plotters (once per process).
fn ensure_font() -> Drawn {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE
        .get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err("the embedded DejaVu Sans font does not load".into())
    }
}

fn render_error(path: &Path, message: impl std::fmt::Display) -> Error {
    Error::Render {
        path: path.to_path_buf(),
        message: message.to_string(),
    }
}

/// What a drawing function returns: plotters' error, as text.
type Drawn = std::result::Result<(), String>;
/// Draws a plot on a bitmap.
type BitmapDraw<'a> = dyn for<'b> Fn(&DrawingArea<BitMapBackend<'b>, Shift>) -> Drawn + 'a;
/// Draws a plot on an SVG document.
type SvgDraw<'a> = dyn for<'b> Fn(&DrawingArea<SVGBackend<'b>, Shift>) -> Drawn + 'a;

/// Draws into an RGB buffer and encodes it as PNG bytes.
fn png_bytes(path: &Path, size: (u32, u32), draw: &BitmapDraw) -> Result<Vec<u8>> {
    ensure_font().map_err(|e| render_error(path, e))?;
    let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        draw(&root).map_err(|e| render_error(path, e))?;
        root.present().map_err(|e| render_error(path, e))?;
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, size.0, size.1);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Best);
    enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    let mut writer = enc.write_header().map_err(|e| render_error(path, e))?;
    writer
        .write_image_data(&rgb)
        .map_err(|e| render_error(path, e))?;
    writer.finish().map_err(|e| render_error(path, e))?;
    Ok(out)
}

/// Draws into an SVG document.
fn svg_string(path: &Path, size: (u32, u32), draw: &SvgDraw) -> Result<String> {
    ensure_font().map_err(|e| render_error(path, e))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(&root).map_err(|e| render_error(path, e))?;
        root.present().map_err(|e| render_error(path, e))?;
    }
    Ok(svg)
}

/// Colour of series `i` (one per quantity or contact).
fn color(i: usize) -> RGBColor {
    const PALETTE: [RGBColor; 6] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
    ];
    PALETTE[i % PALETTE.len()]
}

/// Draws the legend box of a chart.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Drawn {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 14))
        .position(position)
        .draw()
        .map_err(|e| e.to_string())
}

fn draw_convergence<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, series: &[Series]) -> Drawn {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let ys = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| on_log_axis(p.1)));
    let (lo, hi) = ys.fold((f64::INFINITY, 0.0f64), |(lo, hi), y| {
        (lo.min(y), hi.max(y))
    });
    // Room below the data for the legend.
    let (lo, hi) = if lo.is_finite() && hi > 0.0 {
        (lo / 30.0, hi * 2.0)
    } else {
        (1e-6, 1.0)
    };
    let last = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .filter(|x| x.is_finite())
        .fold(0.0f64, f64::max);
    let mut chart = ChartBuilder::on(root)
        .caption("ADMM consensus residuals", (FAMILY, 24))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(72)
        .build_cartesian_2d(-0.2..last.max(1.0) + 0.2, (lo..hi).log_scale())
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("ADMM iteration")
        .y_desc("residual (m; r_RL unitless)")
        .x_labels((last as usize).saturating_add(2).min(MAX_X_LABELS))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .draw()
        .map_err(e)?;
    for (i, s) in series.iter().enumerate() {
        let c = color(i / 2);
        let max = i % 2 == 1;
        let pts: Vec<(f64, f64)> = s.points.iter().map(|&(x, y)| (x, on_log_axis(y))).collect();
        let style = c.stroke_width(2);
        if max {
            chart
                .draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))
                .map_err(e)?;
        } else {
            chart
                .draw_series(LineSeries::new(pts.clone(), style))
                .map_err(e)?;
        }
        let anno = chart
            .draw_series(pts.iter().map(|&p| {
                if max {
                    TriangleMarker::new(p, 4, c.filled()).into_dyn()
                } else {
                    Circle::new(p, 3, c.filled()).into_dyn()
                }
            }))
            .map_err(e)?;
        anno.label(s.label.clone());
        if max {
            anno.legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (9, 0)], c.stroke_width(2))
                    + PathElement::new(vec![(14, 0), (24, 0)], c.stroke_width(2))
            });
        } else {
            anno.legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(2))
            });
        }
    }
    draw_legend(&mut chart, SeriesLabelPosition::LowerLeft)
}

fn draw_forces<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    series: &[Series],
    force_max: f64,
    end_time: f64,
) -> Drawn {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let top = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(force_max, f64::max)
        * 1.1;
    let top = if top > 0.0 && top.is_finite() {
        top
    } else {
        1.0
    };
    let end = if end_time > 0.0 { end_time } else { 1.0 };
    let mut chart = ChartBuilder::on(root)
        .caption("Contact forces on boxes", (FAMILY, 24))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(0.0..end, 0.0..top)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("|f| (N)")
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .draw()
        .map_err(e)?;
    let red = RGBColor(214, 39, 40);
    chart
        .draw_series(DashedLineSeries::new(
            vec![(0.0, force_max), (end, force_max)],
            10,
            6,
            red.stroke_width(2),
        ))
        .map_err(e)?
        .label(format!("f_max = {force_max} N"))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], red.stroke_width(2)));
    // force_series returns the runs of one contact one after the other: one
    // colour and one legend entry per contact.
    let mut contact = 0;
    for (i, s) in series.iter().enumerate() {
        let first = i == 0 || series[i - 1].label != s.label;
        if first && i > 0 {
            contact += 1;
        }
        let c = color(contact);
        chart
            .draw_series(LineSeries::new(s.points.clone(), c.stroke_width(2)))
            .map_err(e)?;
        let anno = chart
            .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, c.filled())))
            .map_err(e)?;
        if first {
            anno.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3))
            });
        }
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}

/// Draws seconds versus a size: one line with markers per series (the
/// first, the total, thicker); the x axis is integral, labelled at the
/// sizes only.
fn draw_seconds<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_desc: &str,
    series: &[Series],
) -> Drawn {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    // (size, seconds) with the size rounded to an integer: sizes are counts.
    let finite = |s: &Series| -> Vec<(i64, f64)> {
        s.points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|p| (p.0.round() as i64, p.1))
            .collect()
    };
    let all: Vec<(i64, f64)> = series.iter().flat_map(finite).collect();
    let mut sizes: Vec<i64> = all.iter().map(|p| p.0).collect();
    sizes.sort_unstable();
    sizes.dedup();
    let (x_lo, x_hi) = match (sizes.first(), sizes.last()) {
        (Some(&lo), Some(&hi)) => (lo - 1, hi + 1),
        _ => (0, 2),
    };
    let top = all.iter().map(|p| p.1).fold(0.0f64, f64::max) * 1.1;
    let top = if top > 0.0 { top } else { 1.0 };
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FAMILY, 20))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x_lo..x_hi, 0.0..top)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("seconds")
        .x_labels((x_hi - x_lo + 1).clamp(2, 80) as usize)
        .x_label_formatter(&|x| {
            if sizes.contains(x) {
                x.to_string()
            } else {
                String::new()
            }
        })
        .max_light_lines(1)
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .draw()
        .map_err(e)?;
    for (i, s) in series.iter().enumerate() {
        let c = color(i);
        let width = if i == 0 { 3 } else { 2 };
        let pts = finite(s);
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(width)))
            .map_err(e)?;
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))
            .map_err(e)?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(width))
            });
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}

/// Pixel size of a seconds-versus-size plot ([`seconds_png`]).
pub const SECONDS_SIZE: (u32, u32) = (960, 600);

/// A plot of seconds versus a size (`limms bench --scaling`), as PNG bytes
/// ([`SECONDS_SIZE`]): `series` are (size, seconds) lines, the first drawn
/// thicker; `x_desc` labels the size axis. `path` only names the file in
/// errors.
pub fn seconds_png(title: &str, x_desc: &str, series: &[Series], path: &Path) -> Result<Vec<u8>> {
    png_bytes(path, SECONDS_SIZE, &|root| {
        draw_seconds(root, title, x_desc, series)
    })
}

/// `convergence.png` of a plan, as PNG bytes ([`CONVERGENCE_SIZE`]).
/// `path` only names the file in errors.
pub fn convergence_png(plan: &Plan, path: &Path) -> Result<Vec<u8>> {
    let series = convergence_series(plan);
    png_bytes(path, CONVERGENCE_SIZE, &|root| {
        draw_convergence(root, &series)
    })
}

/// `convergence.svg` of a plan, as an SVG document ([`CONVERGENCE_SIZE`]).
/// `path` only names the file in errors.
pub fn convergence_svg(plan: &Plan, path: &Path) -> Result<String> {
    let series = convergence_series(plan);
    svg_string(path, CONVERGENCE_SIZE, &|root| {
        draw_convergence(root, &series)
    })
}

/// `forces.png` of a plan, as PNG bytes ([`FORCES_SIZE`]).
/// `path` only names the file in errors.
pub fn forces_png(plan: &Plan, path: &Path) -> Result<Vec<u8>> {
    let series = force_series(plan);
    let end = plan.steps.last().map_or(0.0, |s| s.time);
    png_bytes(path, FORCES_SIZE, &|root| {
        draw_forces(root, &series, plan.scenario.limits.force_max, end)
    })
}
