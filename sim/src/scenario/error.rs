use std::path::PathBuf;

use super::Issue;
use crate::ground_motion::GroundMotionError;

/// Why a scenario or layout cannot be used. Every message ends with the file.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read the file: {source} in {}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The file is not a well-formed document of the expected type.
    #[error("line {line}, column {column}: {}{message} in {}", field_prefix(field), path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// Path of the field being read, e.g. `operators[0].start_m`, when known.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The document parsed but describes something impossible.
    #[error("{} in {}", join(issues), path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Every problem found.
        issues: Vec<Issue>,
    },
    /// The ground motion could not be loaded.
    #[error(transparent)]
    GroundMotion(#[from] GroundMotionError),
}

fn field_prefix(field: &str) -> String {
    if field.is_empty() || field == "." {
        String::new()
    } else {
        format!("{field}: ")
    }
}

fn join(issues: &[Issue]) -> String {
    issues.iter().map(Issue::to_string).collect::<Vec<_>>().join("; ")
}
