//! Error types of the library. Every failure the planner can report is one
//! variant here, so the CLI can map each class to a distinct exit code.

use std::path::PathBuf;

/// A scenario value that is outside its valid range.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidField {
    /// Dotted path of the offending field, e.g. `boxes[0].mass`.
    pub field: String,
    /// The value that was given, rendered for the message.
    pub value: String,
    /// What would be valid, e.g. `a number > 0`.
    pub expected: String,
}

impl std::fmt::Display for InvalidField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "field `{}` = {} is invalid: expected {}",
            self.field, self.value, self.expected
        )
    }
}

/// Why a scenario cannot possibly be planned, with the numbers that show it.
#[derive(Debug, Clone, PartialEq)]
pub struct Infeasibility {
    /// The constraint family that blocks the plan (e.g. `load vs f_max`).
    pub family: String,
    /// Human-readable explanation with numbers.
    pub detail: String,
}

impl std::fmt::Display for Infeasibility {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "infeasible ({}): {}", self.family, self.detail)
    }
}

/// All errors of the library.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// The scenario TOML could not be parsed (syntax, unknown field, wrong type).
    #[error("{origin}: {message}")]
    Parse {
        /// File name or built-in scenario name.
        origin: String,
        /// Parser message, including line and column.
        message: String,
    },
    /// The scenario parsed but a value is out of range.
    #[error("{origin}: {field}")]
    Invalid {
        /// File name or built-in scenario name.
        origin: String,
        /// The offending field.
        field: InvalidField,
    },
    /// No plan can exist (found by a pre-check or reported by the MIP solver).
    #[error("{0}")]
    Infeasible(Infeasibility),
    /// A solver returned a status other than optimal / feasible.
    #[error("{solver} failed in {stage}: status {status}")]
    Solver {
        /// Which solver (e.g. `cbc`, `highs`, `ripopt`).
        solver: String,
        /// Where in the pipeline (e.g. `ADMM iteration 3 MIP`).
        stage: String,
        /// The solver's own status.
        status: String,
    },
    /// A plan file is malformed or inconsistent.
    #[error("plan: {0}")]
    Plan(String),
    /// A plot or the viewer could not be drawn.
    #[error("{path}: cannot render: {message}")]
    Render {
        /// The output file concerned.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Result alias of the library.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for an [`Error::Invalid`].
    pub fn invalid(
        origin: &str,
        field: impl Into<String>,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Error::Invalid {
            origin: origin.to_string(),
            field: InvalidField {
                field: field.into(),
                value: value.to_string(),
                expected: expected.into(),
            },
        }
    }
}
