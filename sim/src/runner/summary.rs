use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::Event;
use crate::ground_motion::JmaClass;

/// The result of a run, as `summary.json` holds it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Integration step, s: the contact step under step control.
    pub dt_secs: f64,
    /// The coarse step of step control, s; `None` for the fixed step
    /// (docs/step-control.md).
    #[serde(default)]
    pub coarse_dt_secs: Option<f64>,
    /// Simulated time, s.
    pub duration_secs: f64,
    /// Contact steps in the simulated time (`duration_secs / dt_secs`).
    pub steps: u64,
    /// Steps the operators actually took, fine and coarse, not counting
    /// bodies at rest: the work done.
    #[serde(default)]
    pub operator_steps: u64,
    /// Whether the run was stopped before its end.
    pub cancelled: bool,
    /// How contact forces entered the equations.
    pub contact_formulation: String,
    /// The floor's motion as used.
    pub ground_motion: GroundMotionSummary,
    /// Every operator, in scenario order.
    pub operators: Vec<OperatorSummary>,
    /// The strongest body-body or body-obstacle contact of the run.
    pub worst_contact: Option<WorstContact>,
    /// Everything that happened, in time order.
    pub events: Vec<Event>,
}

/// The floor's motion as the run used it (after scaling, rotation and windowing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundMotionSummary {
    /// Where it came from.
    pub source: String,
    /// Peak per floor axis `[x, y, z]`, gal.
    pub pga_gal: [f64; 3],
    /// Peak of the triaxial composite, gal.
    pub composite_peak_gal: f64,
    /// JMA instrumental intensity of the motion used.
    pub jma_intensity: f64,
    /// Its class, e.g. `5弱`.
    pub jma_class: JmaClass,
    /// Walking threshold, gal.
    pub walk_threshold_gal: f64,
    /// When the composite first reached the threshold, s.
    pub walk_trigger_secs: Option<f64>,
}

/// What happened to one operator.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OperatorSummary {
    /// Name.
    pub name: String,
    /// When the operator set off, s.
    pub walking_started_secs: Option<f64>,
    /// Whether the operator fell.
    pub fell: bool,
    /// When, s.
    pub fall_secs: Option<f64>,
    /// Which way, in the body frame.
    pub fall_direction: Option<super::FallDirection>,
    /// When the falling head or hip first touched the floor, s.
    pub floor_contact_secs: Option<f64>,
    /// The head's speed towards the floor at its first floor contact, m/s
    /// (MODEL.md §3.4).
    pub head_impact_speed_m_s: Option<f64>,
    /// The hip's speed towards the floor at its first floor contact, m/s.
    pub hip_impact_speed_m_s: Option<f64>,
    /// When the fallen body came to rest on the floor and was frozen, s.
    pub down_secs: Option<f64>,
    /// When the operator reached the goal, s.
    pub reached_goal_secs: Option<f64>,
    /// Largest horizontal distance of the head from where it started, m.
    pub peak_head_displacement_m: f64,
    /// Peak body-body and body-obstacle contact force per particle, body frame.
    pub peak_contact_force_n: ParticlePeaks,
    /// Peak floor impact force per particle after a fall, body frame.
    pub peak_floor_impact_n: ParticlePeaks,
    /// When the first body-body or body-obstacle contact began, s.
    pub first_contact_secs: Option<f64>,
    /// The obstacle this operator hit hardest, and how hard.
    pub worst_obstacle: Option<ObstacleHit>,
    /// What the operator suffered (MODEL.md §8).
    pub injury: crate::injury::InjuryAssessment,
}

/// Force peaks of the three particles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParticlePeaks {
    /// Head.
    pub head: ForcePeak,
    /// Hip.
    pub hip: ForcePeak,
    /// Foot.
    pub foot: ForcePeak,
}

impl ParticlePeaks {
    /// The peak of a particle by index (head, hip, foot).
    pub fn get_mut(&mut self, index: usize) -> &mut ForcePeak {
        match index {
            0 => &mut self.head,
            1 => &mut self.hip,
            _ => &mut self.foot,
        }
    }

    /// The peaks in index order (head, hip, foot).
    pub fn all(&self) -> [&ForcePeak; 3] {
        [&self.head, &self.hip, &self.foot]
    }
}

/// Maxima of the absolute body-frame components of a force, and of its
/// magnitude, with when each came (MODEL.md §6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ForcePeak {
    /// Forward-backward, N.
    pub fb: f64,
    /// Left-right, N.
    pub lr: f64,
    /// Vertical, N.
    pub vertical: f64,
    /// Magnitude, N.
    pub magnitude: f64,
    /// When the forward-backward peak came, s.
    pub fb_secs: Option<f64>,
    /// When the left-right peak came, s.
    pub lr_secs: Option<f64>,
    /// When the vertical peak came, s.
    pub vertical_secs: Option<f64>,
    /// When the magnitude peak came, s.
    pub magnitude_secs: Option<f64>,
}

impl ForcePeak {
    /// Takes in a body-frame force at time `secs`.
    pub fn observe(&mut self, body_n: DVec3, secs: f64) {
        let update = |peak: &mut f64, at: &mut Option<f64>, value: f64| {
            if value.abs() > *peak {
                *peak = value.abs();
                *at = Some(secs);
            }
        };
        update(&mut self.fb, &mut self.fb_secs, body_n.x);
        update(&mut self.lr, &mut self.lr_secs, body_n.y);
        update(&mut self.vertical, &mut self.vertical_secs, body_n.z);
        update(&mut self.magnitude, &mut self.magnitude_secs, body_n.length());
    }
}

/// An obstacle an operator hit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObstacleHit {
    /// The obstacle's name.
    pub obstacle: String,
    /// The particle that hit it.
    pub particle: crate::operator::ParticleKind,
    /// Peak force magnitude, N.
    pub peak_force_n: f64,
    /// When, s.
    pub secs: f64,
}

/// The strongest contact of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorstContact {
    /// When the peak came, s.
    pub secs: f64,
    /// The operator.
    pub operator: String,
    /// The operator's particle.
    pub particle: crate::operator::ParticleKind,
    /// Who or what it hit: `model-2's head` or `"desk-3"`.
    pub other: String,
    /// Peak force magnitude, N.
    pub peak_force_n: f64,
}
