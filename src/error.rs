//! Error types of the library. Every failure the planner can report is one
//! variant here, so the CLI can map each class to a distinct exit code.

use std::path::PathBuf;

/// A 1-based line and column in a source text (columns count characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Position {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1, in characters.
    pub column: usize,
}

impl Position {
    /// The position of byte `offset` in `text` (clamped to the text, and to a
    /// character boundary at or before it).
    pub fn of_offset(text: &str, offset: usize) -> Position {
        let mut end = offset.min(text.len());
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let before = &text[..end];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Position {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

/// Where an input error is: the file (or built-in scenario name, or
/// `command line`) and, when known, the line and column in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Origin {
    /// File name or built-in scenario name.
    pub name: String,
    /// Line and column, when the error could be located in the text.
    pub position: Option<Position>,
}

impl Origin {
    /// An origin without a position.
    pub fn new(name: impl Into<String>) -> Origin {
        Origin {
            name: name.into(),
            position: None,
        }
    }
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.position {
            Some(p) => write!(f, "{}:{}:{}", self.name, p.line, p.column),
            None => write!(f, "{}", self.name),
        }
    }
}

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
    #[error("{origin}: {}{message}", field.as_ref().map(|f| format!("field `{f}`: ")).unwrap_or_default())]
    Parse {
        /// File, line and column.
        origin: Origin,
        /// Dotted path of the field the error is in, when the text is valid
        /// TOML and the error could be placed in it.
        field: Option<String>,
        /// Parser message (one line).
        message: String,
    },
    /// The scenario parsed but a value is out of range.
    #[error("{origin}: {field}")]
    Invalid {
        /// File, line and column of the field.
        origin: Origin,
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
    /// The run was stopped (Ctrl-C or its time budget) before it had any
    /// plan to return.
    #[error("{cause} before there was any plan to write (during {stage})")]
    Stopped {
        /// What stopped it.
        cause: crate::output::plan::EarlyStop,
        /// Where in the pipeline (e.g. `the search for a first MIP solution`).
        stage: String,
    },
    /// A plan file is malformed or inconsistent.
    #[error("plan: {0}")]
    Plan(String),
    /// The physics engine of `limms simulate` cannot be run: the Python
    /// interpreter is missing or cannot `import mujoco`.
    #[error(
        "cannot run the physics engine with `{}`: {detail}. Get it with \
         `python3 -m venv .venv && .venv/bin/pip install {requirement}`, then pass \
         `--python .venv/bin/python` or set LIMMS_PYTHON",
        python.display()
    )]
    PhysicsUnavailable {
        /// The interpreter tried.
        python: PathBuf,
        /// What went wrong (the OS error, or the last line of Python's stderr).
        detail: String,
        /// The pinned package, e.g. `mujoco==3.3.7`.
        requirement: String,
    },
    /// The physics replay script ran but failed.
    #[error("the physics replay failed ({status}): {stderr}")]
    Physics {
        /// Its exit status, or what about its report was wrong.
        status: String,
        /// Its stderr.
        stderr: String,
    },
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
            origin: Origin::new(origin),
            field: InvalidField {
                field: field.into(),
                value: value.to_string(),
                expected: expected.into(),
            },
        }
    }
}
