use nalgebra::{SMatrix, SVector};

use crate::operator::PlaneCoefficients;

/// One planar pendulum linearised about upright stance (θ = 0, τp off), in
/// state-space form `ẋ = A x + B u` with `x = (ξ, θ1, θ2, ξ̇, θ̇1, θ̇2)` and
/// `u = (fc, τ)` (MODEL.md §3.1).
///
/// The viscosities `μc`, `μp` are linear and stay in `A`.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearPlane {
    /// System matrix, 6×6.
    pub a: SMatrix<f64, 6, 6>,
    /// Input matrix, 6×2.
    pub b: SMatrix<f64, 6, 2>,
}

impl LinearPlane {
    /// The linearisation of the plane with coefficients `c` under gravity `g`.
    pub fn new(c: &PlaneCoefficients, gravity_m_s2: f64) -> Self {
        // At θ = 0: cos = 1, sin θ = θ, and every velocity-squared term vanishes.
        let mass = SMatrix::<f64, 3, 3>::new(c.d1, c.d2, c.d3, c.d2, c.d6 + c.j1, c.d5, c.d3, c.d5, c.d9 + c.j2);
        let stiffness = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::<f64, 3>::new(
            0.0,
            c.d7_per_g * gravity_m_s2,
            c.d10_per_g * gravity_m_s2,
        ));
        let damping = SMatrix::<f64, 3, 3>::new(c.mu_c, 0.0, 0.0, 0.0, c.mu_p, -c.mu_p, 0.0, -c.mu_p, c.mu_p);
        let input = SMatrix::<f64, 3, 2>::new(1.0, 0.0, 0.0, -1.0, 0.0, 1.0);
        // The mass matrix is positive definite for any physical body.
        let inv = mass.try_inverse().unwrap_or_else(SMatrix::zeros);
        let mut a = SMatrix::<f64, 6, 6>::zeros();
        a.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&SMatrix::<f64, 3, 3>::identity());
        a.fixed_view_mut::<3, 3>(3, 0).copy_from(&(inv * stiffness));
        a.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-(inv * damping)));
        let mut b = SMatrix::<f64, 6, 2>::zeros();
        b.fixed_view_mut::<3, 2>(3, 0).copy_from(&(inv * input));
        Self { a, b }
    }
}
