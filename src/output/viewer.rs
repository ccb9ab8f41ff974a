//! `viewer.html`: one self-contained page that replays a plan in 3D and
//! works offline. three.js (`assets/three/`, MIT) and the viewer script
//! (`assets/viewer/viewer.js`) are embedded inline together with the plan and
//! the facet polygons of every region and goal; the page loads nothing.

use serde::Serialize;

use super::plan::Plan;
use super::simulation::SimulationReport;
use crate::gait::Gait;
use crate::model::Polytope;
use crate::scenario::Shape;
use crate::{Error, Result};

const TEMPLATE: &str = include_str!("../../assets/viewer/viewer.html");
const VIEWER_JS: &str = include_str!("../../assets/viewer/viewer.js");
const THREE_JS: &str = include_str!("../../assets/three/three.module.min.js");

/// The placeholders of the template, each replaced exactly once.
const SLOT_THREE: &str = "@@THREE_JS@@";
const SLOT_DATA: &str = "@@VIEWER_DATA@@";
const SLOT_VIEWER: &str = "@@VIEWER_JS@@";

/// What the page reads: the plan and the geometry it cannot compute itself.
#[derive(Serialize)]
struct ViewerData<'a> {
    plan: &'a Plan,
    /// The refined gait, when there is one (`gait.json`).
    #[serde(skip_serializing_if = "Option::is_none")]
    gait: Option<&'a Gait>,
    /// The physics judge's report, when there is one (`simulation.json`):
    /// the page draws the simulated boxes.
    #[serde(skip_serializing_if = "Option::is_none")]
    simulation: Option<&'a SimulationReport>,
    /// Facet polygons of `plan.scenario.regions[i]`.
    regions: Vec<Vec<Vec<[f64; 3]>>>,
    /// Facet polygons of `plan.scenario.boxes[i].goal`.
    goals: Vec<Vec<Vec<[f64; 3]>>>,
}

fn polygons(shape: &Shape, what: &str) -> Result<Vec<Vec<[f64; 3]>>> {
    Polytope::from_shape(shape)
        .map(|p| p.faces())
        .map_err(|e| Error::Plan(format!("{what}: {e}")))
}

/// Escapes JSON for a `<script type="application/json">` element: `<` only
/// occurs inside JSON strings, where `\u003c` means the same character, so
/// the text can never close the element.
fn script_safe_json(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// The complete `viewer.html` of a plan.
///
/// Fails only on a region or goal whose shape is not a valid polytope (a
/// plan whose embedded scenario validates always has valid shapes).
pub fn viewer_html(plan: &Plan) -> Result<String> {
    viewer_html_with_gait(plan, None)
}

/// The complete `viewer.html` of a plan that plays its refined gait, if
/// given: within each refined segment the box and the legs follow the
/// gait's sub-steps.
pub fn viewer_html_with_gait(plan: &Plan, gait: Option<&Gait>) -> Result<String> {
    viewer_html_with(plan, gait, None)
}

/// [`viewer_html_with_gait`] that also draws the boxes as the physics
/// judge simulated them (`limms simulate`), if given: a translucent ghost
/// box at each box's simulated centre. A report whose boxes or knots do
/// not match the plan's (a stale `simulation.json`) is not drawn.
pub fn viewer_html_with(
    plan: &Plan,
    gait: Option<&Gait>,
    simulation: Option<&SimulationReport>,
) -> Result<String> {
    let s = &plan.scenario;
    let regions = s
        .regions
        .iter()
        .enumerate()
        .map(|(i, r)| polygons(&r.shape, &format!("scenario.regions[{i}]")))
        .collect::<Result<Vec<_>>>()?;
    let goals = s
        .boxes
        .iter()
        .enumerate()
        .map(|(i, b)| polygons(&b.goal.shape, &format!("scenario.boxes[{i}].goal")))
        .collect::<Result<Vec<_>>>()?;
    let simulation = simulation.filter(|r| {
        r.boxes.len() == s.boxes.len()
            && r.boxes.iter().all(|b| b.samples.len() == plan.steps.len())
    });
    let data = ViewerData {
        plan,
        gait,
        simulation,
        regions,
        goals,
    };
    let json = serde_json::to_string(&data).map_err(|e| Error::Plan(e.to_string()))?;
    let title = html_escape(&format!("limms — {}", s.name));
    // Replace the three slots in one pass over the template, so text that is
    // inserted is never searched for the next slot.
    let mut out = String::with_capacity(TEMPLATE.len() + THREE_JS.len() + json.len() + 64_000);
    let mut rest = TEMPLATE.replacen("@@TITLE@@", &title, 1);
    for (slot, text) in [
        (SLOT_THREE, THREE_JS.to_string()),
        (SLOT_DATA, script_safe_json(&json)),
        (SLOT_VIEWER, VIEWER_JS.to_string()),
    ] {
        let Some(at) = rest.find(slot) else {
            return Err(Error::Plan(format!("viewer template lacks {slot}")));
        };
        out.push_str(&rest[..at]);
        out.push_str(&text);
        rest = rest[at + slot.len()..].to_string();
    }
    out.push_str(&rest);
    Ok(out)
}

/// Escapes text for HTML element content.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_scripts_cannot_close_their_element() {
        for (name, text) in [("three.js", THREE_JS), ("viewer.js", VIEWER_JS)] {
            assert!(
                !text.to_ascii_lowercase().contains("</script"),
                "{name} contains </script"
            );
            assert!(!text.contains("<!--"), "{name} contains <!--");
        }
        assert_eq!(
            script_safe_json(r#"{"a":"</script>"}"#),
            r#"{"a":"\u003c/script>"}"#
        );
    }

    #[test]
    fn template_has_every_slot_once() {
        for slot in [SLOT_THREE, SLOT_DATA, SLOT_VIEWER, "@@TITLE@@"] {
            assert_eq!(TEMPLATE.matches(slot).count(), 1, "{slot}");
        }
    }
}
