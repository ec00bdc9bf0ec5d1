/// Why state-feedback gains could not be formed (MODEL.md §3.1).
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ControlError {
    /// A weight of `Q` is negative or not finite, or one of `R` is not positive.
    #[error("LQR weights must be finite, Q ≥ 0 and R > 0, got Q = {q:?}, R = {r:?}")]
    BadWeights {
        /// The state weights.
        q: Vec<f64>,
        /// The control weights.
        r: Vec<f64>,
    },
    /// The Riccati solver did not converge or its residual is too large.
    #[error("the Riccati equation has no usable solution (relative residual {residual:e})")]
    NoSolution {
        /// `‖AᵀP + PA − PBR⁻¹BᵀP + Q‖ / ‖Q‖`.
        residual: f64,
    },
    /// The closed loop has an eigenvalue with a non-negative real part.
    #[error("the closed loop is unstable: eigenvalue with real part {real_part:e} s⁻¹")]
    Unstable {
        /// The largest real part among the closed-loop eigenvalues, s⁻¹.
        real_part: f64,
    },
}
