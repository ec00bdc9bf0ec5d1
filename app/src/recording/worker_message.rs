use quakesway_sim::runner::Summary;

use super::frame_block::FrameBlock;
use super::static_scene::StaticScene;

/// What the simulation thread sends the recording worker, in this order:
/// one `Begin`, any number of `Block`s, at most one `End`.
// A block is recycled through a return channel rather than boxed: moving its
// couple of hundred bytes once per block costs nothing, an allocation per
// block would.
#[allow(clippy::large_enum_variant)]
pub(crate) enum WorkerMessage {
    /// The run starts.
    Begin(Box<StaticScene>),
    /// Frames and events.
    Block(FrameBlock),
    /// The run ended with this summary.
    End(Box<Summary>),
}
