//! Solver layer: expressions, the MIP and NLP models, and one adapter per
//! solver behind the small [`MipBackend`] / [`NlpBackend`] traits.

#[cfg(feature = "cbc")]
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
    /// The backend object; CBC only in a build with the `cbc` feature
    /// (otherwise an [`crate::error::Error::Invalid`] that says how to get it).
    pub fn backend(self) -> crate::error::Result<Box<dyn MipBackend>> {
        match self {
            #[cfg(feature = "cbc")]
            MipSolverChoice::Cbc => Ok(Box::new(cbc::Cbc)),
            #[cfg(not(feature = "cbc"))]
            MipSolverChoice::Cbc => Err(crate::error::Error::invalid(
                "command line",
                "--mip",
                "cbc",
                "highs: this build has no CBC (build limms with `--features cbc`, \
                 e.g. `cargo build --release --features cbc`)",
            )),
            MipSolverChoice::Highs => Ok(Box::new(highs::Highs)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cbc_is_there_exactly_when_built_with_its_feature() {
        let cbc = MipSolverChoice::Cbc.backend();
        assert_eq!(cbc.is_ok(), cfg!(feature = "cbc"));
        if let Err(e) = cbc {
            let message = e.to_string();
            assert!(message.contains("--mip"), "{message}");
            assert!(message.contains("--features cbc"), "{message}");
        }
        assert!(MipSolverChoice::Highs.backend().is_ok());
    }
}
