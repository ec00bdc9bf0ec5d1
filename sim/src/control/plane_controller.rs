use nalgebra::SMatrix;

use super::{ControlError, LinearPlane, Lqr};
use crate::operator::{PlaneCoefficients, PlaneControl, PlaneParams};

/// The balance controller of one plane: state feedback `u = −K (x − r)`
/// with effort limits and the step-out limit `wf` (MODEL.md §3.1, §3.3).
#[derive(Clone, Debug, PartialEq)]
pub struct PlaneController {
    /// Gains, rows `fc` and `τ`, columns `(ξ, θ1, θ2, ξ̇, θ̇1, θ̇2)`. Zero when control is off.
    pub k: [[f64; 6]; 2],
    /// `|fc|` limit, N.
    pub max_cart_force_n: f64,
    /// `|τ|` limit, N·m.
    pub max_hip_torque_n_m: f64,
    /// `s_max`, m.
    pub step_out_m: f64,
}

/// What the controller asks of one plane in one step. The default is no
/// control at all (and no step-out limit acting).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutput {
    /// `wf · fc`, the cart force that acts, N.
    pub cart_force_n: f64,
    /// `τ`, N·m.
    pub hip_torque_n_m: f64,
    /// `wf`: 1, or 0 while the CoP is past the step-out limit and `fc` would push it further.
    pub wf: f64,
}

impl Default for ControlOutput {
    fn default() -> Self {
        Self {
            cart_force_n: 0.0,
            hip_torque_n_m: 0.0,
            wf: 1.0,
        }
    }
}

impl PlaneController {
    /// The controller of a plane: gains from LQR on the linearisation, or as given.
    pub fn new(
        coefficients: &PlaneCoefficients,
        params: &PlaneParams,
        gravity_m_s2: f64,
    ) -> Result<Self, ControlError> {
        let k = match &params.control {
            PlaneControl::Lqr { q_diag, r_diag } => {
                let plane = LinearPlane::new(coefficients, gravity_m_s2);
                let lqr = Lqr::solve(&plane, q_diag, r_diag)?;
                gains_rows(&lqr.k)
            }
            PlaneControl::Gains { k } => *k,
            PlaneControl::Off => [[0.0; 6]; 2],
        };
        Ok(Self {
            k,
            max_cart_force_n: params.max_cart_force_n,
            max_hip_torque_n_m: params.max_hip_torque_n_m,
            step_out_m: params.step_out_m,
        })
    }

    /// The control for state `x` and reference `r`, both `(ξ, θ1, θ2, ξ̇, θ̇1, θ̇2)`.
    #[inline]
    pub fn control(&self, x: &[f64; 6], r: &[f64; 6]) -> ControlOutput {
        let mut fc = 0.0;
        let mut tau = 0.0;
        for i in 0..6 {
            let e = x[i] - r[i];
            fc -= self.k[0][i] * e;
            tau -= self.k[1][i] * e;
        }
        // NaN-safe clamps: a NaN state must not turn into a finite force silently.
        let fc = fc.clamp(-self.max_cart_force_n, self.max_cart_force_n);
        let tau = tau.clamp(-self.max_hip_torque_n_m, self.max_hip_torque_n_m);
        let lead = x[0] - r[0];
        let pushes_further = fc * lead > 0.0;
        let wf = if lead.abs() > self.step_out_m && pushes_further {
            0.0
        } else {
            1.0
        };
        ControlOutput {
            cart_force_n: wf * fc,
            hip_torque_n_m: tau,
            wf,
        }
    }
}

fn gains_rows(k: &SMatrix<f64, 2, 6>) -> [[f64; 6]; 2] {
    [0, 1].map(|row| std::array::from_fn(|col| k[(row, col)]))
}
