/// How a run is recorded.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordingOptions {
    /// Log every simulation step around a lively contact (one that starts,
    /// or whose overlap or force changes within 50 ms), not only the
    /// output-rate frames, so that a collision can be stepped through at full
    /// resolution; a resting contact stays at the output rate. Default: true.
    pub every_step_during_contact: bool,
    /// With [`Self::every_step_during_contact`]: how much of the approach to
    /// a contact is logged at step resolution before it starts, s. Default:
    /// 0.02 s, about an arm's length at walking speed; 0 logs none.
    pub pre_roll_secs: f64,
    /// The absolute view: the room and everything in it move with the floor's
    /// displacement (baseline-corrected double integration of the record)
    /// instead of standing still in the floor frame. Default: false.
    pub absolute_view: bool,
    /// The Rerun application id: recordings of one application share
    /// blueprints in the viewer. Default: `quakesway`.
    pub application_id: String,
    /// The recording id; recordings sent with the same id (say, to a file and
    /// to a viewer) are one recording. Default: `None`, a random id.
    pub recording_id: Option<String>,
    /// The recording's display name. Default: `None`, the scenario's name.
    pub recording_name: Option<String>,
    /// Send the default blueprint ([`super::default_blueprint`]) and make it
    /// active. Default: true.
    pub blueprint: bool,
    /// LZ4-compress a file or standard-output recording: 31-45 % smaller
    /// for up to about 15 % more wall time than uncompressed in the shipped
    /// scenarios (see BENCHMARKS.md). Default: false, so that recording
    /// slows the run as little as possible; `rerun rrd optimize FILE -o
    /// SMALLER` compresses a file afterwards. A live viewer's stream is
    /// always compressed by the SDK.
    pub compress: bool,
}

impl Default for RecordingOptions {
    fn default() -> Self {
        Self {
            every_step_during_contact: true,
            pre_roll_secs: 0.02,
            absolute_view: false,
            application_id: "quakesway".to_owned(),
            recording_id: None,
            recording_name: None,
            blueprint: true,
            compress: false,
        }
    }
}
