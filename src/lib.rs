//! limms: a multi-modal multi-agent motion planner for LIMMS latching modular
//! robots. A scenario is split by ADMM into a MIP (modes, connections,
//! contacts, box dynamics, environment regions) and per-time-step NLPs
//! (rotation-matrix kinematics, separating planes, moment balance); a polish
//! step makes the final plan feasible and an independent checker verifies it.
#![warn(missing_docs)]
// Index loops over x/y/z components and knots read like the math here.
#![allow(clippy::needless_range_loop)]

#[cfg(feature = "cbc")]
extern crate cbc_src;

pub mod admm;
pub mod bench;
pub mod check;
pub mod compare;
pub mod error;
pub mod export;
pub mod formulation;
pub mod gait;
pub mod model;
pub mod motion;
pub mod output;
pub mod planner;
pub mod polish;
pub mod precheck;
pub mod progress;
pub mod scenario;
pub mod simulate;
pub mod solve;
pub mod sub_knots;

pub use error::{Error, Result};
