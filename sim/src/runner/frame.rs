use glam::{DVec2, DVec3};

use crate::contact::ActiveContact;
use crate::operator::{OperatorMode, PlaneState};

/// The state of the whole scenario at one instant, as sinks receive it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frame {
    /// Step index.
    pub step: u64,
    /// Simulated time, s.
    pub time_secs: f64,
    /// Whether this frame falls on the output rate; otherwise it is an extra
    /// frame logged because a contact is active.
    pub on_output_rate: bool,
    /// Floor acceleration, m/s², floor frame.
    pub floor_acceleration_m_s2: DVec3,
    /// Every operator, in scenario order.
    pub operators: Vec<OperatorFrame>,
    /// Every active contact, in key order.
    pub contacts: Vec<ActiveContact>,
}

impl Frame {
    /// Whether `sink` asked for this frame: every sink that wants frames at
    /// all ([`super::FrameSink::wants_frames`]) gets the output rate;
    /// the steps in between go to those that want every step, and, while a
    /// contact is active, to those that want every step of a contact.
    pub fn is_for(&self, sink: &dyn super::FrameSink) -> bool {
        Self::is_due(sink, self.on_output_rate, !self.contacts.is_empty())
    }

    /// [`Self::is_for`] before the frame is built: whether `sink` asks for a
    /// frame of a step that is `on_output_rate` or not, with a contact
    /// active or not. The runner asks this before it builds a frame at all.
    pub fn is_due(sink: &dyn super::FrameSink, on_output_rate: bool, contact_active: bool) -> bool {
        sink.wants_frames()
            && (on_output_rate || sink.every_step() || (contact_active && sink.every_step_during_contact()))
    }
}

/// One operator in a [`Frame`].
#[derive(Clone, Debug, PartialEq)]
pub struct OperatorFrame {
    /// What the operator is doing.
    pub mode: OperatorMode,
    /// CoP, m.
    pub cop_m: DVec2,
    /// CoP reference, m.
    pub cop_reference_m: DVec2,
    /// Heading, rad.
    pub heading_rad: f64,
    /// Forward-backward pendulum.
    pub sagittal: PlaneState,
    /// Left-right pendulum.
    pub frontal: PlaneState,
    /// Head, hip and foot centres, m.
    pub particle_m: [DVec3; 3],
    /// Body-body and body-obstacle contact force per particle in the body
    /// frame (forward-backward, left-right, vertical), N.
    pub contact_force_body_n: [DVec3; 3],
    /// Floor impact force per particle in the body frame, N.
    pub floor_force_body_n: [DVec3; 3],
    /// The free-head acceleration of MODEL.md §8, g: the resultant contact
    /// force on the head over the head mass.
    pub head_acceleration_g: f64,
}
