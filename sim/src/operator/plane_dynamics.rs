use super::{KineticEnergy, PlaneCoefficients, PlaneState, PlaneTrig};

/// Everything that pushes on one planar pendulum besides gravity, inertia and
/// its own viscosity: the control inputs and the contact generalised forces
/// (MODEL.md §2.1, §2.3).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlaneForces {
    /// `wf · fc`: the cart force after the step-out limit, in N.
    pub cart_force_n: f64,
    /// `τ`: hip torque, `+τ` on the trunk and `−τ` on the legs, in N·m.
    pub hip_torque_n_m: f64,
    /// `(Qξ, Qθ1, Qθ2)`: contact generalised forces, in N, N·m, N·m.
    pub generalised: [f64; 3],
}

/// The accelerations of one planar pendulum.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlaneAccelerations {
    /// `ξ̈`, the cart acceleration relative to the floor, in m/s².
    pub xi_m_s2: f64,
    /// `θ̈1`, in rad/s².
    pub theta1_rad_s2: f64,
    /// `θ̈2`, in rad/s².
    pub theta2_rad_s2: f64,
}

/// Solves one plane's equations of motion (MODEL.md §2.1) for its
/// accelerations: the full-kinetic-energy form, or the paper's equations
/// (1)-(3) with `KineticEnergy::Horizontal`.
///
/// `xi_dot_m_s` is `ξ̇`, `floor_m_s2` the floor acceleration along the plane's
/// axis `ξ̈0`, and `gravity_m_s2` the effective gravity (`g`, or `g + a_z` when
/// vertical motion is on).
pub fn plane_accelerations(
    c: &PlaneCoefficients,
    kinetic_energy: KineticEnergy,
    state: &PlaneState,
    xi_dot_m_s: f64,
    floor_m_s2: f64,
    gravity_m_s2: f64,
    forces: &PlaneForces,
) -> PlaneAccelerations {
    plane_accelerations_with_trig(
        c,
        kinetic_energy,
        state,
        &PlaneTrig::of(state),
        xi_dot_m_s,
        floor_m_s2,
        gravity_m_s2,
        forces,
    )
}

/// [`plane_accelerations`] with the sines and cosines of the state's angles
/// already at hand.
// Always inlined into the rates: not inlined, its accelerations came back
// through memory, and `perf annotate` put a quarter of the rates' samples on
// the two instructions that read them back; inlined, Case B and the standing
// record ran a few per cent faster in interleaved runs (BENCHMARKS.md).
#[inline(always)]
pub fn plane_accelerations_with_trig(
    c: &PlaneCoefficients,
    kinetic_energy: KineticEnergy,
    state: &PlaneState,
    trig: &PlaneTrig,
    xi_dot_m_s: f64,
    floor_m_s2: f64,
    gravity_m_s2: f64,
    forces: &PlaneForces,
) -> PlaneAccelerations {
    let PlaneTrig {
        sin1: s1,
        cos1: c1,
        sin2: s2,
        cos2: c2,
    } = *trig;
    let w1 = state.theta1_rate_rad_s;
    let w2 = state.theta2_rate_rad_s;
    let tau_p = c.hip_spring_torque(state.theta1_rad, state.theta2_rad);
    let hip_damping = c.mu_p * (w2 - w1);
    let [q_xi, q_t1, q_t2] = forces.generalised;
    let tau = forces.hip_torque_n_m;

    // Unknowns: (ξ̈0 + ξ̈, θ̈1, θ̈2). The mass matrix is symmetric positive
    // definite in both forms, and the same at upright.
    let m11 = c.d1;
    let m12 = c.d2 * c1;
    let m13 = c.d3 * c2;
    let b1 = c.d2 * w1 * w1 * s1 + c.d3 * w2 * w2 * s2 + forces.cart_force_n + q_xi - c.mu_c * xi_dot_m_s;
    let gravity1 = c.d7_per_g * gravity_m_s2 * s1;
    let gravity2 = c.d10_per_g * gravity_m_s2 * s2;
    let passive1 = -tau + q_t1 + tau_p + hip_damping;
    let passive2 = tau + q_t2 - tau_p - hip_damping;
    let (m22, m23, m33, b2, b3) = match kinetic_energy {
        // MODEL.md §2.1, full kinetic energy: the segments' own θ̇² terms
        // cancel and the coupling goes with cos(θ1 − θ2).
        KineticEnergy::Full => {
            let s12 = s1 * c2 - c1 * s2;
            let c12 = c1 * c2 + s1 * s2;
            (
                c.d6 + c.j1,
                c.d5 * c12,
                c.d9 + c.j2,
                gravity1 - c.d5 * w2 * w2 * s12 + passive1,
                gravity2 + c.d5 * w1 * w1 * s12 + passive2,
            )
        }
        // Paper eqs. (1)-(3): horizontal motion only, hence d4 and d8.
        KineticEnergy::Horizontal => (
            c.d4(c1),
            c.d5 * c1 * c2,
            c.d8(c2),
            gravity1 + c.d5 * w2 * w2 * c1 * s2 + c.d6 * w1 * w1 * s1 * c1 + passive1,
            c.d9 * w2 * w2 * s2 * c2 + gravity2 + c.d5 * w1 * w1 * s1 * c2 + passive2,
        ),
    };

    let [a, t1, t2] = solve_spd3([m11, m12, m13, m22, m23, m33], [b1, b2, b3]);
    PlaneAccelerations {
        xi_m_s2: a - floor_m_s2,
        theta1_rad_s2: t1,
        theta2_rad_s2: t2,
    }
}

/// Solves `M x = b` for a symmetric positive definite 3×3 `M` given as its
/// upper triangle `[m11, m12, m13, m22, m23, m33]`.
#[inline]
pub(crate) fn solve_spd3(m: [f64; 6], b: [f64; 3]) -> [f64; 3] {
    // Cramer's rule through the adjugate: one division where LDLᵀ had six in
    // a dependent chain, whose `divsd` was a fifth of this function's samples
    // in a perf profile of Case B (BENCHMARKS.md). The mass matrix is
    // symmetric positive definite and well conditioned (MODEL.md §2.1).
    let [m11, m12, m13, m22, m23, m33] = m;
    let a11 = m22 * m33 - m23 * m23;
    let a12 = m13 * m23 - m12 * m33;
    let a13 = m12 * m23 - m13 * m22;
    let a22 = m11 * m33 - m13 * m13;
    let a23 = m12 * m13 - m11 * m23;
    let a33 = m11 * m22 - m12 * m12;
    let inv_det = 1.0 / (m11 * a11 + m12 * a12 + m13 * a13);
    [
        (a11 * b[0] + a12 * b[1] + a13 * b[2]) * inv_det,
        (a12 * b[0] + a22 * b[1] + a23 * b[2]) * inv_det,
        (a13 * b[0] + a23 * b[1] + a33 * b[2]) * inv_det,
    ]
}

#[cfg(test)]
mod tests {
    use super::solve_spd3;

    #[test]
    fn spd3_solve_matches_the_matrix() {
        let m = [4.0, 1.0, 0.5, 3.0, 0.2, 2.0];
        let b = [1.0, -2.0, 0.7];
        let x = solve_spd3(m, b);
        let r = [
            m[0] * x[0] + m[1] * x[1] + m[2] * x[2] - b[0],
            m[1] * x[0] + m[3] * x[1] + m[4] * x[2] - b[1],
            m[2] * x[0] + m[4] * x[1] + m[5] * x[2] - b[2],
        ];
        for v in r {
            assert!(v.abs() < 1e-14, "residual {v}");
        }
    }
}
