//! What a planning run reports while it works, for a front end to render
//! (the CLI draws a spinner and one line per ADMM iteration; the library
//! itself prints nothing).

use crate::admm::IterationReport;

/// A long step of an ADMM iteration that is about to start.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// The MIP solve (and the LP with its modes fixed).
    Mip,
    /// The per-knot NLPs, in parallel.
    Nlp,
    /// The iterate is finished (fixed-mode LP) and offered to the caller,
    /// which polishes it.
    Iterate,
}

/// One progress event of a planning run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Progress<'a> {
    /// Stage `stage` of ADMM iteration `iteration` (0-based) starts.
    Stage {
        /// ADMM iteration, 0-based.
        iteration: usize,
        /// What starts.
        stage: Stage,
    },
    /// An ADMM iteration finished its MIP and NLP steps.
    Iteration(&'a IterationReport),
}
