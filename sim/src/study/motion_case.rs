use crate::scenario::GroundMotionSource;

/// One record of a study, after directories and seeds are expanded.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionCase {
    /// How tables name it: the study's own spelling of its path, or
    /// `tohoku_like seed 2011`. The same on every machine.
    pub label: String,
    /// The source, with record files as absolute paths.
    pub source: GroundMotionSource,
    /// The part of the record to use, s.
    pub window_secs: Option<[f64; 2]>,
    /// Where in the study file it came from, e.g. `ground_motions[1]`.
    pub field: String,
}
