use serde::{Deserialize, Serialize};

/// Passive and control parameters of one planar pendulum (MODEL.md §2.1, §3.1, §3.3).
///
/// In a file every field is optional: missing ones take the default of the
/// plane they belong to (see [`PlaneParamsPatch`]).
#[derive(Clone, Debug, PartialEq, Serialize, schemars::JsonSchema)]
pub struct PlaneParams {
    /// `μc`: cart (CoP) viscosity, in N·s/m.
    pub cart_viscosity_n_s_per_m: f64,
    /// `μp`: hip viscosity, in N·m·s/rad.
    pub hip_viscosity_n_m_s_per_rad: f64,
    /// `kp`: hip spring that stops the trunk arching backwards, in N·m/rad.
    /// Zero in the frontal plane.
    pub hip_spring_n_m_per_rad: f64,
    /// `s_max`: the step-out limit on the CoP's lead over its reference, in m (MODEL.md §3.3).
    pub step_out_m: f64,
    /// Largest cart force the controller may apply, `|fc|`, in N (MODEL.md §3.1).
    pub max_cart_force_n: f64,
    /// Largest hip torque the controller may apply, `|τ|`, in N·m (MODEL.md §3.1).
    pub max_hip_torque_n_m: f64,
    /// How the state-feedback gains are obtained.
    pub control: PlaneControl,
}

/// The state-feedback gains of one plane: from LQR weights, or given outright (MODEL.md §3.1).
///
/// The state is `(ξ, θ1, θ2, ξ̇, θ̇1, θ̇2)` in m, rad, m/s, rad/s and the
/// control `(fc, τ)` in N and N·m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum PlaneControl {
    /// LQR on the model linearised about upright stance.
    Lqr {
        /// Diagonal of the state weight `Q`.
        q_diag: [f64; 6],
        /// Diagonal of the control weight `R`.
        r_diag: [f64; 2],
    },
    /// Explicit gains `K` (2 rows: `fc`, `τ`; 6 columns: the state).
    Gains {
        /// The gain matrix, row by row.
        k: [[f64; 6]; 2],
    },
    /// No balance control at all: the body is a passive double pendulum.
    Off,
}

impl PlaneControl {
    /// The default LQR weights of MODEL.md §3.1.
    pub const DEFAULT_LQR: Self = Self::Lqr {
        q_diag: [1e4, 1e4, 1e3, 10.0, 10.0, 10.0],
        r_diag: [1e-3, 1e-2],
    };
}

impl Default for PlaneControl {
    fn default() -> Self {
        Self::DEFAULT_LQR
    }
}

impl PlaneParams {
    /// Forward-backward defaults (MODEL.md §2.4, §3.1, §3.3).
    pub fn sagittal_default() -> Self {
        Self {
            cart_viscosity_n_s_per_m: 50.0,
            hip_viscosity_n_m_s_per_rad: 10.0,
            hip_spring_n_m_per_rad: 800.0,
            step_out_m: 0.60,
            max_cart_force_n: 250.0,
            max_hip_torque_n_m: 150.0,
            control: PlaneControl::DEFAULT_LQR,
        }
    }

    /// Left-right defaults: as forward-backward but no hip spring and a
    /// shorter step-out (MODEL.md §2.1, §3.3).
    pub fn frontal_default() -> Self {
        Self {
            hip_spring_n_m_per_rad: 0.0,
            step_out_m: 0.40,
            ..Self::sagittal_default()
        }
    }
}

/// A partial [`PlaneParams`] as written in a file: each field present
/// replaces the plane's default. Forward-backward and left-right have
/// different defaults, so a plain `#[serde(default)]` would give the frontal
/// plane the sagittal hip spring.
///
/// It goes by the name `PlaneParams`, because files written with struct
/// names (as the editor saves them) name the plane `PlaneParams(…)`, and RON
/// rejects a struct name that differs from the one it reads into.
#[derive(Clone, Debug, Default, Deserialize, schemars::JsonSchema)]
#[serde(rename = "PlaneParams", deny_unknown_fields)]
pub struct PlaneParamsPatch {
    /// See [`PlaneParams::cart_viscosity_n_s_per_m`].
    pub cart_viscosity_n_s_per_m: Option<f64>,
    /// See [`PlaneParams::hip_viscosity_n_m_s_per_rad`].
    pub hip_viscosity_n_m_s_per_rad: Option<f64>,
    /// See [`PlaneParams::hip_spring_n_m_per_rad`].
    pub hip_spring_n_m_per_rad: Option<f64>,
    /// See [`PlaneParams::step_out_m`].
    pub step_out_m: Option<f64>,
    /// See [`PlaneParams::max_cart_force_n`].
    pub max_cart_force_n: Option<f64>,
    /// See [`PlaneParams::max_hip_torque_n_m`].
    pub max_hip_torque_n_m: Option<f64>,
    /// See [`PlaneParams::control`].
    pub control: Option<PlaneControl>,
}

impl PlaneParamsPatch {
    /// The patch applied over `base`.
    pub fn apply(self, base: PlaneParams) -> PlaneParams {
        PlaneParams {
            cart_viscosity_n_s_per_m: self.cart_viscosity_n_s_per_m.unwrap_or(base.cart_viscosity_n_s_per_m),
            hip_viscosity_n_m_s_per_rad: self
                .hip_viscosity_n_m_s_per_rad
                .unwrap_or(base.hip_viscosity_n_m_s_per_rad),
            hip_spring_n_m_per_rad: self.hip_spring_n_m_per_rad.unwrap_or(base.hip_spring_n_m_per_rad),
            step_out_m: self.step_out_m.unwrap_or(base.step_out_m),
            max_cart_force_n: self.max_cart_force_n.unwrap_or(base.max_cart_force_n),
            max_hip_torque_n_m: self.max_hip_torque_n_m.unwrap_or(base.max_hip_torque_n_m),
            control: self.control.unwrap_or(base.control),
        }
    }
}

/// `deserialize_with` for [`super::Body::sagittal`].
pub(crate) fn deserialize_sagittal<'de, D: serde::Deserializer<'de>>(d: D) -> Result<PlaneParams, D::Error> {
    Ok(PlaneParamsPatch::deserialize(d)?.apply(PlaneParams::sagittal_default()))
}

/// `deserialize_with` for [`super::Body::frontal`].
pub(crate) fn deserialize_frontal<'de, D: serde::Deserializer<'de>>(d: D) -> Result<PlaneParams, D::Error> {
    Ok(PlaneParamsPatch::deserialize(d)?.apply(PlaneParams::frontal_default()))
}
