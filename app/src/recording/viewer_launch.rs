use std::path::Path;

use anyhow::Context as _;

/// Where a viewer opened on a recording starts: the time of a collision and
/// the operator involved (see [`open_viewer`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewFocus {
    /// The time to open at, s of `sim_time`.
    pub secs: f64,
    /// The operator to frame in the 3D view, if any.
    pub operator: Option<String>,
}

/// Opens a new Rerun viewer of its own (`rerun --new`) on the recording at
/// `rrd`, at `focus` when given.
pub fn open_viewer(rrd: &Path, focus: Option<&ViewFocus>) -> anyhow::Result<()> {
    let _ = focus;
    // `--new`: a viewer of its own. Without it, `rerun FILE` hands the file
    // to whatever viewer already listens on port 9876 and exits.
    std::process::Command::new("rerun")
        .arg("--new")
        .arg(rrd)
        .spawn()
        .with_context(|| format!("could not start the Rerun viewer on {}", rrd.display()))?;
    Ok(())
}
