use std::path::PathBuf;

use crate::recording::{ViewFocus, open_viewer, write_focused_copy};

/// `quakesway view`: open a recording in a new Rerun viewer, at a collision.
#[derive(Debug, clap::Args)]
pub struct ViewArgs {
    /// The recording (`.rrd`) of a run.
    pub rrd: PathBuf,
    /// Open at this simulated time, s: the time panel loops slowly over the
    /// half second around it.
    #[arg(long, value_name = "SECS", conflicts_with = "worst")]
    pub at: Option<f64>,
    /// Open at the peak of the contact with the largest force, following the
    /// operator in it.
    #[arg(long)]
    pub worst: bool,
    /// With --at: the operator a second 3D view follows.
    #[arg(long, value_name = "NAME", requires = "at")]
    pub operator: Option<String>,
    /// Write the recording as the viewer would get it (with the focused
    /// blueprint) to this file instead of starting a viewer.
    #[arg(long, value_name = "FILE")]
    pub save: Option<PathBuf>,
}

/// Runs `quakesway view`.
pub fn run(args: &ViewArgs) -> anyhow::Result<()> {
    if !args.rrd.is_file() {
        return Err(super::InvalidInput(format!("{}: no such recording", args.rrd.display())).into());
    }
    let focus = match (args.at, args.worst) {
        (Some(secs), _) => {
            if !(secs.is_finite() && secs >= 0.0) {
                return Err(super::InvalidInput(format!("--at must be a time of 0 s or later, got {secs}")).into());
            }
            Some(ViewFocus {
                secs,
                operator: args.operator.clone(),
            })
        }
        (None, true) => {
            let worst = ViewFocus::worst_in(&args.rrd)?;
            if worst.is_none() {
                return Err(super::InvalidInput(format!(
                    "{} holds no contact to open at: nobody touched anything or anyone",
                    args.rrd.display()
                ))
                .into());
            }
            worst
        }
        (None, false) => None,
    };
    if let Some(f) = &focus {
        eprintln!(
            "opening at {:.4} s{}",
            f.secs,
            f.operator
                .as_ref()
                .map_or(String::new(), |o| format!(", following {o}"))
        );
    }
    match &args.save {
        Some(out) => {
            let Some(focus) = &focus else {
                return Err(
                    super::InvalidInput("--save writes a focused copy: give --at SECS or --worst".to_owned()).into(),
                );
            };
            if out.canonicalize().ok() == args.rrd.canonicalize().ok() {
                return Err(super::InvalidInput(format!(
                    "--save {}: that is the recording itself; name another file",
                    out.display()
                ))
                .into());
            }
            write_focused_copy(&args.rrd, focus, out)?;
            eprintln!("wrote {}", out.display());
        }
        None => {
            let shown = open_viewer(&args.rrd, focus.as_ref())
                .map_err(|e| anyhow::anyhow!("{e:#}; {}", crate::recording::viewer_install_hint()))?;
            eprintln!("started a new Rerun viewer on {}", shown.display());
        }
    }
    Ok(())
}
