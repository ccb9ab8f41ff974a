//! The same scenario and settings give the same plan: every solve ends on a
//! work limit (MIP nodes, NLP iterations), so two runs — here with 1 and 2
//! worker threads for the per-knot NLPs — agree in every number but the
//! timings. Three ADMM iterations of throwing (a MIP, two LPs, the NLPs and
//! each iterate's polish with its coupled tail) cover every kind of solve;
//! the whole run (11 iterations, 141 s) would add nothing but time.

use std::sync::atomic::AtomicBool;

use limms::planner::{plan, PlanSettings};
use limms::scenario::Scenario;

fn plan_with_threads(threads: usize) -> serde_json::Value {
    let s = Scenario::load("throwing").unwrap();
    let mut settings = PlanSettings::default();
    settings.admm.iterations = 3;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let p = pool
        .install(|| plan(&s, &settings, &AtomicBool::new(false), &mut |_| {}))
        .unwrap();
    let mut v = serde_json::to_value(&p).unwrap();
    strip_timings(&mut v);
    v
}

/// Removes every field whose name says it is a wall-clock time.
fn strip_timings(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.retain(|k, _| !k.contains("seconds"));
            m.values_mut().for_each(strip_timings);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_timings),
        _ => {}
    }
}

#[test]
fn throwing_plans_identically_with_one_and_two_threads() {
    let one = plan_with_threads(1);
    let two = plan_with_threads(2);
    assert!(one["steps"].as_array().is_some_and(|s| !s.is_empty()));
    // The premise: no solve stopped on its wall-clock limit.
    assert_eq!(
        one["stats"]["time_limits_hit"],
        serde_json::json!({"mip": 0, "nlp": 0, "polish": 0})
    );
    assert_eq!(one, two);
}

#[test]
fn a_run_whose_solves_stop_on_their_time_limit_says_so() {
    let s = Scenario::load("throwing").unwrap();
    let mut settings = PlanSettings::default();
    settings.admm.iterations = 1;
    settings.admm.nlp.time_limit = 1e-9;
    let p = plan(&s, &settings, &AtomicBool::new(false), &mut |_| {}).unwrap();
    let hit = p.stats.time_limits_hit;
    // Every knot NLP of the one iteration ran out of time.
    assert_eq!(hit.nlp, s.horizon, "{hit:?}");
    assert_eq!(p.admm.iterations[0].nlp_time_limits, s.horizon);
    assert!(hit.to_string().contains("another run may differ"), "{hit}");
}
