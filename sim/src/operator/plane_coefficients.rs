use super::{Body, PlaneParams};

/// The constant coefficients of one planar pendulum's equations of motion,
/// `d1 … d11` of MODEL.md §2.1 (paper eq. 7), with the passive parameters of
/// that plane.
///
/// `d4` and `d8` depend on the angles (`d4 = d6 cos²θ1 + J1`,
/// `d8 = d9 cos²θ2 + J2`) and `d7`, `d10` on the effective gravity, so they
/// are formed when the equations are evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneCoefficients {
    /// `d1 = mc + m1 + mhip + m2 + mhead`, kg.
    pub d1: f64,
    /// `d2 = m1 l1 + (mhip + m2 + mhead) L1`, kg·m.
    pub d2: f64,
    /// `d3 = m2 l2 + mhead L2`, kg·m.
    pub d3: f64,
    /// `d5 = (m2 l2 + mhead L2) L1`, kg·m².
    pub d5: f64,
    /// `d6 = m1 l1² + L1² (mhip + m2 + mhead)`, kg·m².
    pub d6: f64,
    /// `d7 / g = m1 l1 + L1 (mhip + m2 + mhead)`, kg·m.
    pub d7_per_g: f64,
    /// `d9 = m2 l2² + mhead L2²`, kg·m².
    pub d9: f64,
    /// `d10 / g = m2 l2 + mhead L2`, kg·m.
    pub d10_per_g: f64,
    /// `d11 = mhip + m2 + mhead`, kg.
    pub d11: f64,
    /// `J1`, kg·m².
    pub j1: f64,
    /// `J2`, kg·m².
    pub j2: f64,
    /// `μc`, N·s/m.
    pub mu_c: f64,
    /// `μp`, N·m·s/rad.
    pub mu_p: f64,
    /// `kp`, N·m/rad.
    pub k_p: f64,
    /// `L1`, m.
    pub leg_length_m: f64,
    /// `L2`, m.
    pub trunk_length_m: f64,
}

impl PlaneCoefficients {
    /// The coefficients of `body` in the plane described by `plane`.
    pub fn new(body: &Body, plane: &PlaneParams) -> Self {
        let (mc, m1, mhip, m2, mhead) = (
            body.cart_mass_kg,
            body.leg_mass_kg,
            body.hip_mass_kg,
            body.trunk_mass_kg,
            body.head_mass_kg,
        );
        let (l1, big_l1, l2, big_l2) = (body.leg_com_m, body.leg_length_m, body.trunk_com_m, body.trunk_length_m);
        let above_legs = mhip + m2 + mhead;
        Self {
            d1: mc + m1 + mhip + m2 + mhead,
            d2: m1 * l1 + above_legs * big_l1,
            d3: m2 * l2 + mhead * big_l2,
            d5: (m2 * l2 + mhead * big_l2) * big_l1,
            d6: m1 * l1 * l1 + big_l1 * big_l1 * above_legs,
            d7_per_g: m1 * l1 + big_l1 * above_legs,
            d9: m2 * l2 * l2 + mhead * big_l2 * big_l2,
            d10_per_g: m2 * l2 + mhead * big_l2,
            d11: above_legs,
            j1: body.leg_inertia_kg_m2,
            j2: body.trunk_inertia_kg_m2,
            mu_c: plane.cart_viscosity_n_s_per_m,
            mu_p: plane.hip_viscosity_n_m_s_per_rad,
            k_p: plane.hip_spring_n_m_per_rad,
            leg_length_m: big_l1,
            trunk_length_m: big_l2,
        }
    }

    /// The apparent mass the upright articulated body presents at a particle
    /// horizontally, `1 / (J M⁻¹ Jᵀ)`, kg: the mass the contact damping ratio
    /// refers to (MODEL.md §4). About 5.8, 26.6 and 14.5 kg at the foot, hip
    /// and head of the default body.
    pub fn apparent_mass_kg(&self, kind: super::ParticleKind) -> f64 {
        let j = match kind {
            super::ParticleKind::Foot => [1.0, 0.0, 0.0],
            super::ParticleKind::Hip => [1.0, self.leg_length_m, 0.0],
            super::ParticleKind::Head => [1.0, self.leg_length_m, self.trunk_length_m],
        };
        let m = [self.d1, self.d2, self.d3, self.d6 + self.j1, self.d5, self.d9 + self.j2];
        let x = super::plane_dynamics::solve_spd3(m, j);
        1.0 / (j[0] * x[0] + j[1] * x[1] + j[2] * x[2])
    }

    /// `d4 = d6 cos²θ1 + J1`.
    pub fn d4(&self, cos_theta1: f64) -> f64 {
        self.d6 * cos_theta1 * cos_theta1 + self.j1
    }

    /// `d8 = d9 cos²θ2 + J2`.
    pub fn d8(&self, cos_theta2: f64) -> f64 {
        self.d9 * cos_theta2 * cos_theta2 + self.j2
    }

    /// The hip spring torque `τp` of paper eq. 6: it acts only while the trunk
    /// arches backwards (`θ2 − θ1 < 0`).
    pub fn hip_spring_torque(&self, theta1: f64, theta2: f64) -> f64 {
        let bend = theta2 - theta1;
        if bend < 0.0 { self.k_p * bend } else { 0.0 }
    }
}
