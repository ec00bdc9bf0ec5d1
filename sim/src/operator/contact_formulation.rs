use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Body, OperatorState, ParticleGeometry, Plane};

/// How contact forces at the particles enter the pendulum equations (MODEL.md §2.3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactFormulation {
    /// `Q = (∂P/∂q)ᵀ F`: sound by construction, conserves momentum in a
    /// collision. The default.
    #[default]
    VirtualWork,
    /// The paper's printed terms: `f_foot` in the cart equation, `f_hip L1` in
    /// the θ1 equation, `(f_head − f_hip) L2` in the θ2 equation, horizontal
    /// components along each plane's axis, no cos factors. Not conservative:
    /// meant only for reproducing the paper's figures.
    Paper,
}

impl ContactFormulation {
    /// The generalised forces `(Qξ, Qθ1, Qθ2)` per plane, sagittal first, of
    /// floor-frame forces on the head, hip and foot.
    // Inlined for the contact step: see `ParticleGeometry::virtual_work`.
    #[inline]
    pub fn generalised_forces(
        self,
        body: &Body,
        state: &OperatorState,
        geometry: &ParticleGeometry,
        forces_n: &[DVec3; 3],
    ) -> [[f64; 3]; 2] {
        match self {
            Self::VirtualWork => geometry.virtual_work(forces_n),
            Self::Paper => Plane::ALL.map(|plane| {
                let e = state.axis(plane);
                let along = |f: DVec3| f.x * e.x + f.y * e.y;
                let [head, hip, foot] = forces_n.map(along);
                [foot, hip * body.leg_length_m, (head - hip) * body.trunk_length_m]
            }),
        }
    }
}
