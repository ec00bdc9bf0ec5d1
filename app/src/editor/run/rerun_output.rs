use std::path::Path;

use quakesway_sim::runner::FrameSink;

use super::RunOptions;
use super::run_output::RunOutput;
use crate::recording::{RecordingOptions, RecordingTarget, RerunSink};

/// A Rerun recording fed by a run: `run.rrd` in the scratch folder, or a
/// spawned live viewer.
struct RerunOutput {
    sink: RerunSink,
    name: &'static str,
    records_rrd: bool,
}

impl RunOutput for RerunOutput {
    fn as_sink(&mut self) -> &mut dyn FrameSink {
        &mut self.sink
    }
    fn name(&self) -> &'static str {
        self.name
    }
    fn records_rrd(&self) -> bool {
        self.records_rrd
    }
    fn finish(self: Box<Self>) -> anyhow::Result<()> {
        self.sink.finish()
    }
}

/// The Rerun outputs `options` ask for. A viewer that cannot be started is a
/// note, not an error: the run goes on and "Save .rrd" still works.
pub(super) fn make(options: &RunOptions, scratch: &Path) -> (Vec<Box<dyn RunOutput>>, Vec<String>) {
    let mut outputs: Vec<Box<dyn RunOutput>> = Vec::new();
    let mut notes = Vec::new();
    // The file and the live stream are one recording to the viewer.
    let recording = RecordingOptions {
        recording_id: Some(rerun::external::re_log_types::RecordingId::random().to_string()),
        ..RecordingOptions::default()
    };
    if options.record_rrd {
        match RerunSink::new(RecordingTarget::File(scratch.join("run.rrd")), recording.clone()) {
            Ok(sink) => outputs.push(Box::new(RerunOutput {
                sink,
                name: "run.rrd",
                records_rrd: true,
            })),
            Err(e) => notes.push(format!("no .rrd recording: {e:#}")),
        }
    }
    if options.stream_to_rerun {
        match RerunSink::new(RecordingTarget::Spawn, recording) {
            Ok(sink) => {
                if let Some(url) = sink.joined_viewer() {
                    notes.push(format!(
                        "streamed live into the Rerun viewer already running at {url}, not a new one"
                    ));
                }
                outputs.push(Box::new(RerunOutput {
                    sink,
                    name: "Rerun viewer",
                    records_rrd: false,
                }));
            }
            Err(e) => notes.push(format!(
                "no live Rerun viewer: {e:#}. Use \"Save .rrd…\" after the run instead."
            )),
        }
    }
    (outputs, notes)
}

/// How to install the Rerun viewer.
pub fn viewer_install_hint() -> &'static str {
    crate::recording::viewer_install_hint()
}
