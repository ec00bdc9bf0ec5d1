//! `quakesway study`: plan, run (sharded, resumable), submit to Slurm or Kubernetes, collect into `cases.parquet`, fragility curves and a risk map, and compare two layouts.

mod case_result;
mod case_runner;
mod case_table;
mod collect_command;
mod compare_command;
mod fragility_plot;
mod fragility_report;
mod parquet_file;
mod plan_command;
mod plot_canvas;
mod result_dir;
mod risk_map;
mod risk_map_plot;
mod risk_outcome;
mod run_command;
mod shard;
mod study_manifest;
mod study_progress;
mod study_results;
mod submit_command;

pub use case_result::CaseResult;
pub use case_runner::run_case;
pub use case_table::{CaseRow, case_table};
pub use fragility_plot::{fragility_png, level_axis, measure_label};
pub use fragility_report::{FragilityCurve, FragilityReport};
pub use parquet_file::write_parquet;
pub use plot_canvas::risk_colour;
pub use result_dir::ResultDir;
pub use risk_map::{RiskAtLevel, RiskCell, RiskGrid, RiskMap};
pub use risk_map_plot::risk_map_png;
pub use risk_outcome::RiskOutcome;
pub use shard::Shard;
pub use study_manifest::StudyManifest;
pub use study_progress::StudyProgress;
pub use study_results::StudyResults;

/// `quakesway study` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum StudyCommand {
    /// Check a study, count its cases, estimate core-hours and list the first cases.
    Plan(plan_command::PlanArgs),
    /// Run a study's cases (or one shard of them) on all local cores; resumes where it stopped.
    Run(run_command::RunArgs),
    /// Merge a study's results into cases.parquet and fragility.json; report failed and missing cases.
    Collect(collect_command::CollectArgs),
    /// Compare two studies of the same cases on two layouts: the change in each probability per level, with a bootstrap interval.
    Compare(compare_command::CompareArgs),
    /// Write a Slurm job array (and a dependent collect job) and submit it, or a Kubernetes Indexed Job manifest.
    Submit(submit_command::SubmitArgs),
}

/// Runs a `quakesway study` subcommand.
pub fn run(command: &StudyCommand) -> anyhow::Result<()> {
    match command {
        StudyCommand::Plan(args) => plan_command::run(args),
        StudyCommand::Run(args) => run_command::run(args),
        StudyCommand::Collect(args) => collect_command::run(args),
        StudyCommand::Submit(args) => submit_command::run(args),
        StudyCommand::Compare(args) => compare_command::run(args),
    }
}
