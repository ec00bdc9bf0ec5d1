//! Helpers for the end-to-end tests: running the binary, and reading a
//! recording back with the Rust decoder of the Rerun SDK (no `rerun` CLI
//! needed).

#![allow(dead_code)]

pub mod recording_reader;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `quakesway` with `args`, from the repository root.
pub fn quakesway(args: &[&str]) -> Output {
    quakesway_command(args).output().expect("the quakesway binary runs")
}

/// The command, to adjust before running.
pub fn quakesway_command(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_quakesway"));
    c.args(args).current_dir(repo());
    c
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A scenario on the repository's open floor lasting `secs` with no ground
/// motion and one operator walking a little, written into `dir`.
pub fn short_scenario(dir: &Path, secs: f64) -> PathBuf {
    let layout = repo().join("layouts/open-floor.ron");
    let text = format!(
        r#"Scenario(
    layout: File("{}"),
    operators: [OperatorSpec(name: "solo", start_m: (2.0, 2.0), goal_m: Some((4.0, 2.0)))],
    ground_motion: GroundMotionSpec(source: Still),
    duration_secs: Some({secs}),
)"#,
        layout.display()
    );
    let path = dir.join("short.ron");
    std::fs::write(&path, text).unwrap();
    path
}
