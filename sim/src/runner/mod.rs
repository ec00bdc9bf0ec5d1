//! The runner: stepping every operator, events, frames for sinks, and the run summary (MODEL.md §3, §6).

mod advanced;
mod event;
mod frame;
mod frame_sink;
mod injury_observer;
mod metric_observer;
mod operator_advance;
mod operator_step;
mod run_tracker;
mod sim_operator;
mod simulation;
mod step_control;
mod summary;
mod window_choice;

pub use event::{Event, EventKind, FallDirection};
pub use frame::{Frame, OperatorFrame};
pub use frame_sink::{FrameSink, NullSink, TeeSink};
pub use injury_observer::InjuryObserver;
pub use metric_observer::{MetricObserver, ObservedStep};
pub(crate) use run_tracker::RunTracker;
pub use sim_operator::{CoarseStep, SimOperator, StepContext, StepEvents};
pub use simulation::Simulation;
pub use summary::{ForcePeak, GroundMotionSummary, ObstacleHit, OperatorSummary, ParticlePeaks, Summary, WorstContact};
