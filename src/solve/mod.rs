//! Solver layer: expressions, the MIP and NLP models, and one adapter per
//! solver behind the small [`MipBackend`] / [`NlpBackend`] traits.

pub mod cbc;
pub mod expr;
pub mod highs;
pub mod mip;
pub mod nlp;
pub mod relax_fix;
pub mod ripopt;

pub use expr::{Expr, Var};
pub use mip::{MipBackend, MipModel, MipSettings, MipSolution, MipStatus};
pub use nlp::{CompiledNlp, GiveUp, NlpBackend, NlpModel, NlpSettings, NlpSolution, NlpStatus};

/// The MIP solvers limms can use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MipSolverChoice {
    /// COIN-OR CBC.
    Cbc,
    /// HiGHS (default).
    Highs,
}

impl MipSolverChoice {
    /// The backend object.
    pub fn backend(self) -> Box<dyn MipBackend> {
        match self {
            MipSolverChoice::Cbc => Box::new(cbc::Cbc),
            MipSolverChoice::Highs => Box::new(highs::Highs),
        }
    }
}
