use glam::{DVec2, DVec3};

use super::{OperatorState, PlaneState, angle_sin_cos};

/// Sines and cosines of one plane's angles.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlaneTrig {
    /// `sin θ1`.
    pub sin1: f64,
    /// `cos θ1`.
    pub cos1: f64,
    /// `sin θ2`.
    pub sin2: f64,
    /// `cos θ2`.
    pub cos2: f64,
}

impl PlaneTrig {
    /// The trigonometry of `state`'s angles.
    pub fn of(state: &PlaneState) -> Self {
        let (sin1, cos1) = angle_sin_cos(state.theta1_rad);
        let (sin2, cos2) = angle_sin_cos(state.theta2_rad);
        Self { sin1, cos1, sin2, cos2 }
    }
}

/// Every sine and cosine an operator's step needs: the heading's axes and
/// both planes' angles. A step evaluates the equations at the state the
/// last step's particle positions were computed for, so computing these
/// once per state saves half the trigonometry of the hot path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatorTrig {
    /// `e_f = (cos ψ, sin ψ)`.
    pub forward: DVec2,
    /// Sagittal then frontal.
    pub planes: [PlaneTrig; 2],
    /// The heading `forward` is of, rad.
    heading_rad: f64,
}

impl OperatorTrig {
    /// The trigonometry of `state`.
    pub fn of(state: &OperatorState) -> Self {
        Self {
            forward: state.forward(),
            planes: [PlaneTrig::of(&state.sagittal), PlaneTrig::of(&state.frontal)],
            heading_rad: state.heading_rad,
        }
    }

    /// Makes this the trigonometry of `state`, keeping the heading's axes
    /// when the heading has not changed: a standing operator never turns and
    /// a walking one seldom, so this saves a fifth of the hot path's
    /// trigonometry. The same heading gives the same axes bit for bit.
    pub fn update(&mut self, state: &OperatorState) {
        if state.heading_rad.to_bits() != self.heading_rad.to_bits() {
            self.forward = state.forward();
            self.heading_rad = state.heading_rad;
        }
        self.planes = [PlaneTrig::of(&state.sagittal), PlaneTrig::of(&state.frontal)];
    }

    /// `e_f` of `state`: these axes when they are of its heading, bit for
    /// bit what [`OperatorState::forward`] gives without its sine and cosine.
    pub fn forward_of(&self, state: &OperatorState) -> DVec2 {
        if state.heading_rad.to_bits() == self.heading_rad.to_bits() {
            self.forward
        } else {
            state.forward()
        }
    }

    /// [`OperatorState::to_body_frame`] with [`Self::forward_of`]'s axes.
    pub fn to_body_frame(&self, state: &OperatorState, v: DVec3) -> DVec3 {
        OperatorState::to_body_frame_along(self.forward_of(state), v)
    }

    /// `e_l = (−sin ψ, cos ψ)`.
    pub fn left(&self) -> DVec2 {
        self.forward.perp()
    }
}
