//! Rerun recordings of a run: bodies, contacts and time series streamed to a viewer or saved as `.rrd`.
//!
//! [`RerunSink`] is a [`quakesway_sim::runner::FrameSink`]: give it a
//! [`RecordingTarget`] and [`RecordingOptions`], feed it a run (alone or
//! beside other sinks through a [`FanOutSink`]), then call
//! [`RerunSink::finish`]. What the recording holds, entity by entity, is in
//! [`EntityPaths`]; the default blueprint is [`default_blueprint`].
//!
//! The simulation thread only copies each frame into a block; a named worker
//! thread turns blocks into columns (`send_columns`) for the Rerun SDK, whose
//! own threads encode them. A live viewer that cannot be reached never stops
//! or stalls a run: [`RerunSink::new`] fails with [`ViewerUnavailable`], which
//! a caller reports (with [`viewer_install_hint`]) before running without it.
//!
//! Read back: [`ContactCurve`] gives one contact episode's series of a saved
//! recording (the editor's contact inspector), and [`open_viewer`] opens a
//! viewer of its own on one, focused on a collision (`quakesway view`).

mod arrow_columns;
mod blueprint;
mod contact_curve;
mod contact_episodes;
mod entity_paths;
mod fan_out_sink;
mod frame_block;
mod grpc_guard;
mod grpc_link;
mod operator_track;
mod palette;
mod recorded_contacts;
mod recording_options;
mod recording_target;
mod recording_worker;
mod rerun_sink;
mod rrd_writer;
mod sparse_series;
mod static_scene;
mod step_triage;
mod viewer_launch;
mod viewer_unavailable;
mod worker_message;

pub use blueprint::default_blueprint;
pub use contact_curve::ContactCurve;
pub use entity_paths::EntityPaths;
pub use fan_out_sink::FanOutSink;
pub use recording_options::RecordingOptions;
pub use recording_target::RecordingTarget;
pub use rerun_sink::RerunSink;
pub use viewer_launch::{ViewFocus, focused_copy, open_viewer, write_focused_copy};
pub use viewer_unavailable::ViewerUnavailable;

/// The Rerun SDK version recordings are written with; a viewer must share
/// its major and minor version.
pub const SDK_VERSION: &str = "0.36.3";

/// The timeline every recording uses: simulated time, seconds.
pub const TIMELINE: &str = "sim_time";

/// What to do when no Rerun viewer is installed or reachable.
pub fn viewer_install_hint() -> &'static str {
    "install the Rerun viewer of the same version with `pip install rerun-sdk==0.36.3` \
     (it puts `rerun` on PATH), then either pass --spawn to start it, or start `rerun` yourself \
     and pass --connect; or save the recording with --rrd FILE and open it later with `rerun FILE`"
}
