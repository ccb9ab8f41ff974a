//! `structure`: the plan is well formed — schema version, a valid embedded
//! scenario, one step per knot, one state per box and unit, 8 frames per
//! unit, times and step durations matching the scenario, every number finite,
//! every index in range.

use super::v3::{finite, g};
use super::{Acc, Ctx};
use crate::formulation::Target;
use crate::model::{FACE_NAMES, FRAMES};
use crate::output::plan::SCHEMA_VERSION;

const INF: f64 = f64::INFINITY;

pub(crate) fn structure(ctx: &Ctx, acc: &mut Acc) {
    let plan = ctx.plan;
    let s = ctx.s;
    acc.rule_inf(plan.schema_version != SCHEMA_VERSION, || {
        format!(
            "schema_version {} (this checker reads {SCHEMA_VERSION})",
            plan.schema_version
        )
    });
    if let Err(e) = s.validate("plan.scenario") {
        acc.add(INF, || format!("embedded scenario is invalid: {e}"));
    }
    acc.rule_inf(plan.steps.len() != s.horizon, || {
        format!("{} steps for horizon {}", plan.steps.len(), s.horizon)
    });
    let (nb, nu, na) = (ctx.box_count(), ctx.unit_count(), s.anchors.len());
    let mut expected_time = 0.0f64;
    for (t, step) in plan.steps.iter().enumerate() {
        acc.rule_inf(step.index != t, || {
            format!("step {t} has index {}", step.index)
        });
        // Time = Σ of the previous step durations.
        let dv = (step.time - expected_time).abs();
        acc.add(if step.time.is_finite() { dv } else { INF }, || {
            format!(
                "knot {t}: time {} vs {} (sum of previous dt)",
                g(step.time),
                g(expected_time)
            )
        });
        match (step.dt, ctx.scenario_dt(t)) {
            (Some(d), Some(e)) => acc.add(if d.is_finite() { (d - e).abs() } else { INF }, || {
                format!("knot {t}: dt {} vs {} in the scenario", g(d), g(e))
            }),
            (None, Some(e)) => {
                acc.add(INF, || format!("knot {t}: dt missing (scenario: {})", g(e)))
            }
            (Some(d), None) => acc.add(INF, || {
                format!("knot {t}: dt {} at the last knot (expected null)", g(d))
            }),
            (None, None) => {}
        }
        expected_time += ctx.scenario_dt(t).unwrap_or(0.0);

        acc.rule_inf(step.boxes.len() != nb, || {
            format!("knot {t}: {} box states for {nb} boxes", step.boxes.len())
        });
        for (b, bs) in step.boxes.iter().enumerate() {
            acc.rule_inf(!finite(bs.position) || !finite(bs.velocity), || {
                format!("knot {t}, box {b}: position or velocity not finite")
            });
            acc.rule_inf(!s.regions.iter().any(|r| r.name == bs.region), || {
                format!(
                    "knot {t}, box {b}: region \"{}\" is not a scenario region",
                    bs.region
                )
            });
        }
        acc.rule_inf(step.units.len() != nu, || {
            format!("knot {t}: {} unit states for {nu} units", step.units.len())
        });
        for (l, u) in step.units.iter().enumerate() {
            acc.rule_inf(u.frames.len() != FRAMES, || {
                format!(
                    "knot {t}, unit {l}: {} frames (expected {FRAMES})",
                    u.frames.len()
                )
            });
            for (j, f) in u.frames.iter().enumerate() {
                let ok = finite(f.position) && f.rotation.iter().all(|r| finite(*r));
                acc.rule_inf(!ok, || {
                    format!("knot {t}, unit {l}, frame {j}: number not finite")
                });
            }
            for (i, c) in u.connections.iter().enumerate() {
                let bad = match c.to {
                    Target::WallAnchor { anchor } => {
                        (anchor >= na).then(|| format!("anchor {anchor} of {na}"))
                    }
                    Target::BoxAnchor {
                        box_index, face, ..
                    } => {
                        if box_index >= nb {
                            Some(format!("box {box_index} of {nb}"))
                        } else if face >= FACE_NAMES.len() {
                            Some(format!("face {face} (0..4)"))
                        } else {
                            None
                        }
                    }
                    Target::Unit { unit, .. } => {
                        (unit >= nu).then(|| format!("unit {unit} of {nu}"))
                    }
                };
                if let Some(what) = bad {
                    acc.add(INF, || {
                        format!("knot {t}, unit {l}, connection {i}: no such {what}")
                    });
                }
            }
        }
        if let Some(sub) = &step.sub_knot {
            acc.rule_inf(t + 1 >= plan.steps.len(), || {
                format!("knot {t}: a sub-knot at the last knot (no step follows)")
            });
            for (i, su) in sub.units.iter().enumerate() {
                acc.rule_inf(su.unit >= nu, || {
                    format!(
                        "knot {t}, sub-knot entry {i}: no such unit {} of {nu}",
                        su.unit
                    )
                });
                acc.rule_inf(sub.units[..i].iter().any(|o| o.unit == su.unit), || {
                    format!("knot {t}, sub-knot: unit {} listed twice", su.unit)
                });
                acc.rule_inf(su.frames.len() != FRAMES, || {
                    format!(
                        "knot {t}, sub-knot, unit {}: {} frames (expected {FRAMES})",
                        su.unit,
                        su.frames.len()
                    )
                });
                for (j, f) in su.frames.iter().enumerate() {
                    let ok = finite(f.position) && f.rotation.iter().all(|r| finite(*r));
                    acc.rule_inf(!ok, || {
                        format!(
                            "knot {t}, sub-knot, unit {}, frame {j}: number not finite",
                            su.unit
                        )
                    });
                }
            }
        }
        for (k, f) in step.forces.iter().enumerate() {
            let bad = if f.box_index >= nb {
                Some(format!("box {} of {nb}", f.box_index))
            } else if f.face >= FACE_NAMES.len() {
                Some(format!("face {} (0..4)", f.face))
            } else if f.unit >= nu {
                Some(format!("unit {} of {nu}", f.unit))
            } else {
                None
            };
            if let Some(what) = bad {
                acc.add(INF, || format!("knot {t}, force {k}: no such {what}"));
            }
            let ok = finite(f.force) && f.latch_moment.is_none_or(finite);
            acc.rule_inf(!ok, || format!("knot {t}, force {k}: number not finite"));
        }
    }
}

impl Acc {
    /// A malformation: infinite violation.
    pub(crate) fn rule_inf(&mut self, broken: bool, at: impl FnOnce() -> String) {
        if broken {
            self.add(INF, at);
        }
    }
}
