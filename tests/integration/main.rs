//! The integration tests, one module per area, built as one test binary:
//! one link instead of one per file, and libtest spreads every test over the
//! same worker threads. `cargo test --release --test integration throwing::`
//! runs one module's tests. The browser tests of viewer.html are a separate
//! binary (`tests/browser.rs`, see Cargo.toml).

mod common;

mod bench;
mod check;
mod contact_path;
mod determinism;
mod execute;
mod export;
mod gait;
mod hardware_lift;
mod input_fuzz;
mod interrupt;
mod kinematics;
mod logic_rules;
mod motion;
mod mujoco;
mod outputs;
mod paper_plans;
mod paper_scenarios;
mod polish;
mod precheck;
mod scenario_input;
mod simulate;
mod solver_faults;
mod steering;
mod throwing;
mod two_boxes;
