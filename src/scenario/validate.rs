//! Range and consistency checks of a parsed scenario.

use super::{RegionKind, Scenario};
use crate::error::{Error, Result};
use crate::model::{corner_offsets, Polytope, PolytopeError, BOX_FACES, FRAMES, LINKS};

/// Largest magnitude accepted for any physical quantity (mass, force, speed,
/// Δt, weights …): beyond it the MIP's big-M products lose all precision.
pub const MAX_VALUE: f64 = 1e9;
/// Largest magnitude accepted for a coordinate or length, m.
pub const MAX_LENGTH: f64 = 1e4;
/// Largest horizon T accepted.
pub const MAX_HORIZON: usize = 1000;
/// Largest number of vertices of one region (the hull is brute force).
pub const MAX_VERTICES: usize = 64;
/// Largest number of binary MIP columns a scenario may need.
pub const MAX_BINARIES: usize = 200_000;

fn positive(origin: &str, field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 && v <= MAX_VALUE {
        Ok(())
    } else {
        Err(Error::invalid(
            origin,
            field,
            v,
            format!("a number > 0 and ≤ {MAX_VALUE:e}"),
        ))
    }
}

fn non_negative(origin: &str, field: &str, v: f64) -> Result<()> {
    if v.is_finite() && (0.0..=MAX_VALUE).contains(&v) {
        Ok(())
    } else {
        Err(Error::invalid(
            origin,
            field,
            v,
            format!("a number ≥ 0 and ≤ {MAX_VALUE:e}"),
        ))
    }
}

fn length(origin: &str, field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 && v <= MAX_LENGTH {
        Ok(())
    } else {
        Err(Error::invalid(
            origin,
            field,
            v,
            format!("a length > 0 and ≤ {MAX_LENGTH:e} m"),
        ))
    }
}

fn finite3(origin: &str, field: &str, v: [f64; 3]) -> Result<()> {
    if v.iter().all(|x| x.is_finite() && x.abs() <= MAX_LENGTH) {
        Ok(())
    } else {
        Err(Error::invalid(
            origin,
            field,
            format!("{v:?}"),
            format!("three finite coordinates with |x| ≤ {MAX_LENGTH:e} m"),
        ))
    }
}

/// Field of a shape that a polytope error is about.
fn shape_field(field: &str, e: &PolytopeError) -> String {
    match e {
        PolytopeError::EmptyBox(k) => format!("{field}.max[{k}]"),
        PolytopeError::InteriorVertex(i) => format!("{field}.vertices[{i}]"),
        PolytopeError::TooFewVertices(_) | PolytopeError::Degenerate => {
            format!("{field}.vertices")
        }
        PolytopeError::NotFinite | PolytopeError::Ambiguous => field.to_string(),
    }
}

fn shape(origin: &str, field: &str, s: &super::Shape) -> Result<Polytope> {
    if let Some(v) = &s.vertices {
        if v.len() > MAX_VERTICES {
            return Err(Error::invalid(
                origin,
                format!("{field}.vertices"),
                format!("{} vertices", v.len()),
                format!("at most {MAX_VERTICES} vertices"),
            ));
        }
        for (i, p) in v.iter().enumerate() {
            finite3(origin, &format!("{field}.vertices[{i}]"), *p)?;
        }
    }
    for (name, corner) in [("min", s.min), ("max", s.max)] {
        if let Some(c) = corner {
            finite3(origin, &format!("{field}.{name}"), c)?;
        }
    }
    Polytope::from_shape(s).map_err(|e| {
        let given = match (&s.vertices, s.min, s.max) {
            (Some(v), None, None) => format!("{v:?}"),
            (None, Some(lo), Some(hi)) => format!("min {lo:?}, max {hi:?}"),
            _ => "a shape".to_string(),
        };
        Error::invalid(
            origin,
            shape_field(field, &e),
            given,
            format!("a convex polytope: {e}"),
        )
    })
}

/// Binary MIP columns the scenario needs (see `formulation::mip`): per knot,
/// box modes and regions, unit modes, point regions and ground contacts,
/// wall and box-anchor connections, and unit-to-unit chains.
fn binary_count(s: &Scenario) -> usize {
    let (t, l, b) = (s.horizon, s.units.count, s.boxes.len());
    let (r, a) = (s.regions.len(), s.anchors.len());
    let per_knot = b
        .saturating_mul(4 + r)
        .saturating_add(l.saturating_mul(7 + FRAMES * r))
        .saturating_add(l.saturating_mul(2 * a))
        .saturating_add(l.saturating_mul(b).saturating_mul(4 * BOX_FACES))
        .saturating_add(l.saturating_mul(l.saturating_sub(1)).saturating_mul(8));
    t.saturating_mul(per_knot)
}

fn unique<'a>(origin: &str, field: &str, names: impl Iterator<Item = &'a str>) -> Result<()> {
    let mut seen = std::collections::BTreeSet::new();
    for (i, n) in names.enumerate() {
        if n.is_empty() {
            return Err(Error::invalid(
                origin,
                format!("{field}[{i}].name"),
                "\"\"",
                "a non-empty name",
            ));
        }
        if !seen.insert(n) {
            return Err(Error::invalid(
                origin,
                format!("{field}[{i}].name"),
                format!("\"{n}\""),
                "a name not used by another entry",
            ));
        }
    }
    Ok(())
}

/// Checks every field of `s`; the first problem found is returned.
pub fn validate(s: &Scenario, origin: &str) -> Result<()> {
    if !(2..=MAX_HORIZON).contains(&s.horizon) {
        return Err(Error::invalid(
            origin,
            "horizon",
            s.horizon,
            format!("an integer ≥ 2 (knot 0 is the start) and ≤ {MAX_HORIZON}"),
        ));
    }
    match &s.dt {
        super::StepDurations::Uniform(d) => positive(origin, "dt", *d)?,
        super::StepDurations::PerStep(v) => {
            if v.len() != s.horizon - 1 {
                return Err(Error::invalid(
                    origin,
                    "dt",
                    format!("a list of {}", v.len()),
                    format!(
                        "one number, or a list of horizon − 1 = {} step durations",
                        s.horizon - 1
                    ),
                ));
            }
            for (i, d) in v.iter().enumerate() {
                positive(origin, &format!("dt[{i}]"), *d)?;
            }
        }
    }
    let l = &s.limits;
    positive(origin, "limits.force_max", l.force_max)?;
    positive(origin, "limits.friction", l.friction)?;
    positive(origin, "limits.ground_speed", l.ground_speed)?;
    positive(origin, "limits.point_speed", l.point_speed)?;
    positive(origin, "limits.gravity", l.gravity)?;
    if let Some(v) = l.box_speed {
        positive(origin, "limits.box_speed", v)?;
    }
    non_negative(origin, "limits.latch_moment_max", l.latch_moment_max)?;
    if l.continuity == 0 {
        return Err(Error::invalid(
            origin,
            "limits.continuity",
            0,
            "an integer ≥ 1 (knots a connection is kept)",
        ));
    }
    let r = &s.robot;
    if r.link_lengths.len() != LINKS {
        return Err(Error::invalid(
            origin,
            "robot.link_lengths",
            format!("{} entries", r.link_lengths.len()),
            format!("{LINKS} link lengths"),
        ));
    }
    for (i, v) in r.link_lengths.iter().enumerate() {
        length(origin, &format!("robot.link_lengths[{i}]"), *v)?;
    }
    if r.joint_axes.len() != LINKS - 1 {
        return Err(Error::invalid(
            origin,
            "robot.joint_axes",
            format!("{} entries", r.joint_axes.len()),
            format!("{} joint axes (\"twist\" or \"bend\")", LINKS - 1),
        ));
    }
    positive(origin, "robot.mass", r.mass)?;
    if let Some(m) = &r.link_masses {
        if m.len() != LINKS {
            return Err(Error::invalid(
                origin,
                "robot.link_masses",
                format!("{} entries", m.len()),
                format!("{LINKS} link masses, kg"),
            ));
        }
        for (i, v) in m.iter().enumerate() {
            non_negative(origin, &format!("robot.link_masses[{i}]"), *v)?;
        }
    }
    positive(origin, "robot.joint_speed", r.joint_speed)?;
    positive(origin, "robot.joint_torque", r.joint_torque)?;

    if s.regions.is_empty() {
        return Err(Error::invalid(
            origin,
            "regions",
            "[]",
            "at least one region",
        ));
    }
    unique(origin, "regions", s.regions.iter().map(|r| r.name.as_str()))?;
    let mut regions = Vec::new();
    for (i, reg) in s.regions.iter().enumerate() {
        let p = shape(origin, &format!("regions[{i}]"), &reg.shape)?;
        if reg.kind == RegionKind::Ground && p.floor().is_none() {
            return Err(Error::invalid(
                origin,
                format!("regions[{i}].kind"),
                "\"ground\"",
                "\"air\", or a region with a horizontal bottom face (its floor)",
            ));
        }
        regions.push(p);
    }
    unique(origin, "anchors", s.anchors.iter().map(|a| a.name.as_str()))?;
    for (i, a) in s.anchors.iter().enumerate() {
        finite3(origin, &format!("anchors[{i}].position"), a.position)?;
        finite3(origin, &format!("anchors[{i}].normal"), a.normal)?;
        let n = a.normal;
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if (len - 1.0).abs() > 1e-6 {
            return Err(Error::invalid(
                origin,
                format!("anchors[{i}].normal"),
                format!("{n:?} (length {len:.6})"),
                "a unit vector pointing into free space",
            ));
        }
        let on_boundary = regions.iter().any(|p| {
            p.contains(a.position, 1e-6)
                && p.facets.iter().any(|f| {
                    let d = f.normal[0] * a.position[0]
                        + f.normal[1] * a.position[1]
                        + f.normal[2] * a.position[2]
                        - f.offset;
                    let align = f.normal[0] * n[0] + f.normal[1] * n[1] + f.normal[2] * n[2];
                    d.abs() <= 1e-6 && align < -1.0 + 1e-6
                })
        });
        if !on_boundary {
            return Err(Error::invalid(
                origin,
                format!("anchors[{i}].position"),
                format!("{:?}", a.position),
                "a point on a face of some region, with `normal` pointing into that region",
            ));
        }
    }
    if s.boxes.is_empty() {
        return Err(Error::invalid(origin, "boxes", "[]", "at least one box"));
    }
    unique(origin, "boxes", s.boxes.iter().map(|b| b.name.as_str()))?;
    for (i, b) in s.boxes.iter().enumerate() {
        for k in 0..3 {
            length(origin, &format!("boxes[{i}].size[{k}]"), b.size[k])?;
        }
        positive(origin, &format!("boxes[{i}].mass"), b.mass)?;
        finite3(origin, &format!("boxes[{i}].start"), b.start)?;
        let corners = corner_offsets(b.size);
        let resting = s.regions.iter().zip(&regions).any(|(reg, p)| {
            reg.kind == RegionKind::Ground
                && corners.iter().all(|c| {
                    p.contains(
                        [b.start[0] + c[0], b.start[1] + c[1], b.start[2] + c[2]],
                        1e-6,
                    )
                })
                && p.floor()
                    .is_some_and(|z| (b.start[2] - b.size[2] / 2.0 - z).abs() <= 1e-6)
        });
        if !resting {
            return Err(Error::invalid(
                origin,
                format!("boxes[{i}].start"),
                format!("{:?}", b.start),
                "a centre at which the whole box lies in one ground region, resting on its floor",
            ));
        }
        let goal = shape(origin, &format!("boxes[{i}].goal"), &b.goal.shape)?;
        let (lo, hi) = goal.bounds();
        for k in 0..3 {
            if hi[k] - lo[k] < b.size[k] - 1e-9 {
                return Err(Error::invalid(
                    origin,
                    format!("boxes[{i}].goal"),
                    format!("extent {:.3} m along axis {k}", hi[k] - lo[k]),
                    format!("a region at least as large as the box ({:.3} m)", b.size[k]),
                ));
            }
        }
        let c = goal.centroid();
        if !regions.iter().any(|p| p.contains(c, 1e-6)) {
            return Err(Error::invalid(
                origin,
                format!("boxes[{i}].goal"),
                format!("centred at {c:?}"),
                "a goal region overlapping some environment region",
            ));
        }
    }
    if s.units.count == 0 {
        return Err(Error::invalid(origin, "units.count", 0, "an integer ≥ 1"));
    }
    let start = shape(origin, "units.start_region", &s.units.start_region)?;
    let c = start.centroid();
    if !regions.iter().any(|p| p.contains(c, 1e-6)) {
        return Err(Error::invalid(
            origin,
            "units.start_region",
            format!("centred at {c:?}"),
            "a region overlapping some environment region",
        ));
    }
    let o = &s.objective;
    non_negative(origin, "objective.goal_distance", o.goal_distance)?;
    non_negative(origin, "objective.force_effort", o.force_effort)?;
    let binaries = binary_count(s);
    if binaries > MAX_BINARIES {
        return Err(Error::invalid(
            origin,
            "units.count",
            format!(
                "{} (with horizon {}, {} box(es), {} region(s), {} anchor(s): {binaries} binary MIP columns)",
                s.units.count,
                s.horizon,
                s.boxes.len(),
                s.regions.len(),
                s.anchors.len()
            ),
            format!("a scenario needing at most {MAX_BINARIES} binary MIP columns: fewer units, knots, boxes, regions or anchors"),
        ));
    }
    s.mode_rules(origin)?;
    Ok(())
}
