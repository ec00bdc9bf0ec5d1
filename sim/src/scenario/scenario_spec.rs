use serde::{Deserialize, Serialize};

use super::{GroundMotionSpec, Layout, OperatorSpec};
use crate::contact::ContactParams;
use crate::injury::InjuryParams;
use crate::operator::{ContactFormulation, KineticEnergy};

/// A runnable scenario: a room, the operators in it and the floor's motion.
///
/// The shipped format is RON with comments; JSON is accepted too. Fields with
/// defaults may be left out, so older files keep loading.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name used in reports; defaults to the file name.
    #[serde(default)]
    pub name: String,
    /// What the scenario shows, and any calibration behind its numbers.
    #[serde(default)]
    pub description: String,
    /// The room.
    pub layout: LayoutSource,
    /// The operators.
    pub operators: Vec<OperatorSpec>,
    /// The floor's motion.
    pub ground_motion: GroundMotionSpec,
    /// Operators set off when the triaxial composite floor acceleration first
    /// reaches this, in gal (cm/s²) (MODEL.md §3.2).
    #[serde(default = "Scenario::default_walk_threshold_gal")]
    pub walk_threshold_gal: f64,
    /// Integration step, s (MODEL.md §6).
    #[serde(default = "Scenario::default_dt_secs")]
    pub dt_secs: f64,
    /// Step control (docs/step-control.md): operators that nothing can touch
    /// within this step, s, and that are near no fall, walking start or goal,
    /// advance by it; the rest advance by `dt_secs`, the contact step. A whole
    /// multiple of `dt_secs`, and a whole fraction of the output period.
    /// `None`, the default, is MODEL.md §6's fixed step: `dt_secs` throughout.
    #[serde(default)]
    pub coarse_dt_secs: Option<f64>,
    /// Simulated time, s. Defaults to the ground-motion window (or record) length.
    #[serde(default)]
    pub duration_secs: Option<f64>,
    /// Frames per second in the outputs; `1 / (rate × dt)` must be a whole number.
    #[serde(default = "Scenario::default_output_rate_hz")]
    pub output_rate_hz: f64,
    /// Whether vertical floor motion changes gravity in the pendulums (MODEL.md §2.1).
    #[serde(default)]
    pub vertical_motion: bool,
    /// Which kinetic energy the pendulum equations come from (MODEL.md §2.1):
    /// `full` (the default) or the paper's `horizontal`.
    #[serde(default)]
    pub kinetic_energy: KineticEnergy,
    /// How contact forces enter the equations of motion (MODEL.md §2.3).
    #[serde(default)]
    pub contact_formulation: ContactFormulation,
    /// Contact law parameters (MODEL.md §4).
    #[serde(default)]
    pub contact: ContactParams,
    /// Injury thresholds and risk curves (MODEL.md §8).
    #[serde(default)]
    pub injury: InjuryParams,
}

/// Where a scenario's layout comes from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub enum LayoutSource {
    /// A layout file, relative to the scenario file.
    File(String),
    /// The layout written out in the scenario.
    Inline(Layout),
}

impl Scenario {
    /// MODEL.md §3.2: the paper's 60 cm/s².
    pub const DEFAULT_WALK_THRESHOLD_GAL: f64 = 60.0;
    /// MODEL.md §6.
    pub const DEFAULT_DT_SECS: f64 = 1e-4;
    /// The coarse step the shipped scenarios use, s (docs/step-control.md):
    /// fifty contact steps, taken by fourth-order Runge-Kutta, still 6
    /// steps per period of the fastest closed-loop pole (about 33 s⁻¹,
    /// MODEL.md §3.1, `h·λ ≈ 0.17`) and 1-4 per record sample (100-200 Hz,
    /// linear in between, so a window that starts on a sample never spans
    /// a kink); the largest that the accuracy checks of
    /// sim/tests/step_control_accuracy.rs allow, and a divisor of the
    /// default output period.
    pub const RECOMMENDED_COARSE_DT_SECS: f64 = 5e-3;
    /// MODEL.md §6.
    pub const DEFAULT_OUTPUT_RATE_HZ: f64 = 100.0;

    fn default_walk_threshold_gal() -> f64 {
        Self::DEFAULT_WALK_THRESHOLD_GAL
    }
    fn default_dt_secs() -> f64 {
        Self::DEFAULT_DT_SECS
    }
    fn default_output_rate_hz() -> f64 {
        Self::DEFAULT_OUTPUT_RATE_HZ
    }

    /// A scenario with defaults for everything but the essentials.
    pub fn new(layout: LayoutSource, operators: Vec<OperatorSpec>, ground_motion: GroundMotionSpec) -> Self {
        Self {
            name: String::new(),
            description: String::new(),
            layout,
            operators,
            ground_motion,
            walk_threshold_gal: Self::DEFAULT_WALK_THRESHOLD_GAL,
            dt_secs: Self::DEFAULT_DT_SECS,
            coarse_dt_secs: None,
            duration_secs: None,
            output_rate_hz: Self::DEFAULT_OUTPUT_RATE_HZ,
            vertical_motion: false,
            kinetic_energy: KineticEnergy::default(),
            contact_formulation: ContactFormulation::default(),
            contact: ContactParams::default(),
            injury: InjuryParams::default(),
        }
    }
}
