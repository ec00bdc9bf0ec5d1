//! Ground motion: reading records, JMA intensity, synthetic records, scaling and rotation (MODEL.md §5).
//!
//! - [`GroundMotion`]: three components (east, north, up as loaded) on a
//!   uniform grid, sampled by [`GroundMotion::acceleration_at`], scaled,
//!   rotated onto the floor, windowed.
//! - [`GroundDisplacement`]: the floor's displacement from the record, by
//!   baseline-corrected double integration (for showing the motion).
//! - [`load_record`]: JMA CSV, K-NET/KiK-net ASCII, PEER AT2 and plain CSV
//!   files ([`RecordFormat`], [`detect_format`]).
//! - [`JmaIntensity`], [`JmaClass`]: JMA's instrumental intensity and its classes.
//! - [`synthetic`]: the seeded `tohoku-like` record ([`SyntheticPreset`],
//!   parameters in [`SyntheticParams`]).

mod at2_reader;
mod component;
mod displacement;
mod error;
// The record type's file is named after the type, as every other file here.
#[allow(clippy::module_inception)]
mod ground_motion;
mod jma_class;
mod jma_csv_reader;
mod jma_intensity;
mod knet_reader;
mod load_record;
mod plain_csv_reader;
mod record_format;
mod spectral;
mod synthetic;
mod synthetic_calibration;
mod synthetic_noise;
mod synthetic_params;
mod text;

pub use displacement::GroundDisplacement;
pub use error::GroundMotionError;
pub use ground_motion::GroundMotion;
pub use jma_class::JmaClass;
pub use jma_intensity::{JmaIntensity, jma_filter_gain, reported_value};
pub use load_record::load_record;
pub use record_format::{RecordFormat, detect_format};
pub use synthetic::{DEFAULT_SEED, SyntheticPreset, synthetic, synthetic_with};
pub use synthetic_params::{Envelope, GroundFilter, PacketParams, SyntheticParams};
