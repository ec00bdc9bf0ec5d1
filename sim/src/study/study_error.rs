use std::path::PathBuf;

use crate::scenario::{Issue, ScenarioError};

/// Why a study cannot be run. Every message names the file, and the field
/// where there is one.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The study file, or its base scenario, could not be read or parsed.
    #[error(transparent)]
    Document(#[from] ScenarioError),
    /// The study parsed but names something impossible.
    #[error("{} in {}", join(issues), path.display())]
    Invalid {
        /// The study file.
        path: PathBuf,
        /// Every problem found.
        issues: Vec<Issue>,
    },
}

fn join(issues: &[Issue]) -> String {
    issues.iter().map(Issue::to_string).collect::<Vec<_>>().join("; ")
}
