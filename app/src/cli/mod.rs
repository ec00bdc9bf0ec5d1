//! The headless command line: `run`, `view`, `check`, `motion`, `schema`, `bench` and `study`.

mod bench;
mod check_command;
mod motion_command;
mod run_command;
mod scenario_run;
mod schema_command;
pub mod study;
mod view_command;

use std::path::PathBuf;

use quakesway_sim::ground_motion::GroundMotionError;
use quakesway_sim::scenario::ScenarioError;
use quakesway_sim::study::StudyError;

/// Command-line arguments.
#[derive(Debug, clap::Parser)]
#[command(
    name = "quakesway",
    version,
    about = "Operators in a room during a strong earthquake: who stands, who falls, who hits what, and how hard."
)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Cli {
    /// What to do; without one, the editor opens.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// The scenario (or layout) the editor opens [default: scenarios/control-room-evacuation.ron].
    pub scenario: Option<PathBuf>,
    /// Render the editor, save a PNG of its window to this file and exit (for CI and the README).
    #[arg(long, value_name = "FILE")]
    pub screenshot: Option<PathBuf>,
    /// A study's output folder (after `study collect`) to open in the editor's
    /// Studies tab, its risk map over the plan.
    #[arg(long, value_name = "DIR")]
    pub study: Option<PathBuf>,
}

/// The subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Run a scenario headless and write summary.json and timeseries.csv.
    Run(run_command::RunArgs),
    /// Open a run's recording in a new Rerun viewer, at a time or at the worst collision.
    View(view_command::ViewArgs),
    /// Check scenario or layout files and report every problem with its field.
    Check {
        /// Scenario or layout files (RON, or JSON for .json).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Describe ground-motion records: rate, duration, peaks, trigger time, JMA intensity.
    Motion(motion_command::MotionArgs),
    /// Print the JSON Schema of scenario, layout or study files.
    Schema {
        /// Which document: scenario, layout, both of those (the default), or study.
        #[arg(value_enum, default_value_t = schema_command::Which::Both)]
        which: schema_command::Which,
    },
    /// Measure simulation speed, with step control and at the fixed step.
    Bench(bench::BenchArgs),
    /// Risk studies: many runs over records, levels, orientations and placements.
    #[command(subcommand)]
    Study(study::StudyCommand),
}

/// Runs the command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        None => crate::editor::run_editor(crate::editor::EditorOptions {
            open: Some(cli.scenario.unwrap_or_else(default_scenario)),
            // A screenshot leaves the user's recent files alone.
            settings_path: cli
                .screenshot
                .is_none()
                .then(crate::editor::files::EditorSettings::default_path)
                .flatten(),
            recovery_dir: cli
                .screenshot
                .is_none()
                .then(crate::editor::files::RecoveryStore::default_dir)
                .flatten(),
            screenshot: cli.screenshot,
            study: cli.study,
        }),
        Some(Command::Run(args)) => run_command::run(&args),
        Some(Command::View(args)) => view_command::run(&args),
        Some(Command::Check { files }) => check_command::run(&files),
        Some(Command::Motion(args)) => motion_command::run(&args),
        Some(Command::Schema { which }) => schema_command::run(which),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Study(command)) => study::run(&command),
    }
}

/// The scenario the editor opens without arguments: `scenarios/control-room-evacuation.ron`
/// in the current folder, or else in the source tree, so that `cargo run --release`
/// works from anywhere in the repository.
pub fn default_scenario() -> PathBuf {
    let name = "scenarios/control-room-evacuation.ron";
    let here = PathBuf::from(name);
    if here.exists() {
        return here;
    }
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(name);
    if repo.exists() { repo } else { here }
}

/// Marks an error as the user's input being wrong, for exit code 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct InvalidInput(pub String);

/// 2 for invalid input (a bad scenario, layout, study or record), 1 for anything else.
pub fn exit_code(err: &anyhow::Error) -> u8 {
    let invalid = err.chain().any(|cause| {
        cause.is::<ScenarioError>()
            || cause.is::<GroundMotionError>()
            || cause.is::<StudyError>()
            || cause.is::<InvalidInput>()
    });
    if invalid { 2 } else { 1 }
}
