//! One operator: body parameters, the two planar pendulums and their 3D combination (MODEL.md §2).

mod angle_sin_cos;
mod body;
mod contact_formulation;
mod kinetic_energy;
mod operator_state;
mod operator_trig;
mod particle;
mod plane_coefficients;
mod plane_dynamics;
mod plane_params;

use angle_sin_cos::angle_sin_cos;
pub use body::{Body, Stature};
pub use contact_formulation::ContactFormulation;
pub use kinetic_energy::KineticEnergy;
pub use operator_state::{OperatorMode, OperatorState, Plane, PlaneState};
pub use operator_trig::{OperatorTrig, PlaneTrig};
pub use particle::{ParticleGeometry, ParticleKind, ParticleKinematics};
pub use plane_coefficients::PlaneCoefficients;
pub use plane_dynamics::{PlaneAccelerations, PlaneForces, plane_accelerations, plane_accelerations_with_trig};
pub use plane_params::{PlaneControl, PlaneParams, PlaneParamsPatch};
