use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::{Body, OperatorState, OperatorTrig};

/// Where a distinct-element particle sits on the body (MODEL.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ParticleKind {
    /// The head point, top of the trunk.
    Head,
    /// The hip, top of the legs.
    Hip,
    /// The feet, at the CoP.
    Foot,
}

impl ParticleKind {
    /// All particles of an operator, in index order.
    pub const ALL: [Self; 3] = [Self::Head, Self::Hip, Self::Foot];

    /// Index in [`Self::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name, as used in files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Head => "head",
            Self::Hip => "hip",
            Self::Foot => "foot",
        }
    }
}

/// The particle centres of one operator, their velocities and the Jacobian
/// `∂P/∂q` of the 3D combination of MODEL.md §2.2.
///
/// The generalised coordinates are ordered `q = (ξf, θ1f, θ2f, ξl, θ1l, θ2l)`.
/// The heading is kinematic, so `∂P/∂ψ` is left out, as §2.2 says.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleGeometry {
    /// Particle centres in the floor frame, m, indexed by [`ParticleKind::index`].
    pub position_m: [DVec3; 3],
    /// Particle centre velocities relative to the floor, m/s.
    pub velocity_m_s: [DVec3; 3],
    /// `∂P/∂q` per particle: six columns, one per generalised coordinate.
    pub jacobian: [[DVec3; 6]; 3],
}

impl ParticleGeometry {
    /// The geometry of `state` for `body` (MODEL.md §2.2).
    pub fn new(body: &Body, state: &OperatorState) -> Self {
        Self::with_trig(body, state, &OperatorTrig::of(state))
    }

    /// [`Self::new`] with the state's sines and cosines already at hand.
    // Inlined so that a caller keeping only positions and velocities does not
    // copy the Jacobian out (it showed up as memmove in the standing benchmark).
    #[inline(always)]
    pub fn with_trig(body: &Body, state: &OperatorState, trig: &OperatorTrig) -> Self {
        let f2 = trig.forward;
        let ef = DVec3::new(f2.x, f2.y, 0.0);
        let el = DVec3::new(-f2.y, f2.x, 0.0);
        let [sag, fro] = trig.planes;
        let (s1f, c1f, s2f, c2f) = (sag.sin1, sag.cos1, sag.sin2, sag.cos2);
        let (s1l, c1l, s2l, c2l) = (fro.sin1, fro.cos1, fro.sin2, fro.cos2);
        let l1 = body.leg_length_m;
        let l2 = body.trunk_length_m;
        let p = DVec3::new(state.cop_m.x, state.cop_m.y, 0.0);

        let foot = p + DVec3::Z * body.foot_radius_m;
        let hip = p + l1 * (s1f * ef + s1l * el) + DVec3::Z * (l1 * c1f * c1l);
        let head = hip + l2 * (s2f * ef + s2l * el) + DVec3::Z * (l2 * c2f * c2l);

        let d_theta1f = l1 * (c1f * ef - DVec3::Z * (s1f * c1l));
        let d_theta1l = l1 * (c1l * el - DVec3::Z * (c1f * s1l));
        let d_theta2f = l2 * (c2f * ef - DVec3::Z * (s2f * c2l));
        let d_theta2l = l2 * (c2l * el - DVec3::Z * (c2f * s2l));
        let zero = DVec3::ZERO;
        let jacobian = [
            [ef, d_theta1f, d_theta2f, el, d_theta1l, d_theta2l],
            [ef, d_theta1f, zero, el, d_theta1l, zero],
            [ef, zero, zero, el, zero, zero],
        ];

        // Ṗ = J q̇, written out along the Jacobian's sparsity: the foot moves
        // with the CoP, the hip adds the legs' rotation, the head the trunk's.
        let [xf, t1f, t2f, xl, t1l, t2l] = generalised_velocities(state, f2);
        let foot_v = ef * xf + el * xl;
        let hip_v = foot_v + d_theta1f * t1f + d_theta1l * t1l;
        let head_v = hip_v + d_theta2f * t2f + d_theta2l * t2l;
        let velocity_m_s = [head_v, hip_v, foot_v];
        Self {
            position_m: [head, hip, foot],
            velocity_m_s,
            jacobian,
        }
    }

    /// `Q = Σ (∂P/∂q)ᵀ F` for forces on the three particles, per plane
    /// `(Qξ, Qθ1, Qθ2)`: the virtual-work rule of MODEL.md §2.3.
    // Inlined, with `ContactFormulation::generalised_forces`, into the
    // contact step, which builds a geometry for its Jacobian alone: the
    // positions and velocities beside it, and the products with its zero
    // columns, are then left out. 4.8 % of Case B's instructions
    // (BENCHMARKS.md), the same bits.
    #[inline]
    pub fn virtual_work(&self, forces_n: &[DVec3; 3]) -> [[f64; 3]; 2] {
        let mut q = [0.0; 6];
        for (columns, force) in self.jacobian.iter().zip(forces_n) {
            if *force == DVec3::ZERO {
                continue;
            }
            for (qi, column) in q.iter_mut().zip(columns) {
                *qi += column.dot(*force);
            }
        }
        [[q[0], q[1], q[2]], [q[3], q[4], q[5]]]
    }

    /// The centre of a particle, m.
    pub fn position(&self, kind: ParticleKind) -> DVec3 {
        self.position_m[kind.index()]
    }
}

/// `q̇ = (ξ̇f, θ̇1f, θ̇2f, ξ̇l, θ̇1l, θ̇2l)` with `ξ̇ = ṗ · e` (MODEL.md §2.2).
fn generalised_velocities(state: &OperatorState, f: DVec2) -> [f64; 6] {
    let l = f.perp();
    [
        state.cop_velocity_m_s.dot(f),
        state.sagittal.theta1_rate_rad_s,
        state.sagittal.theta2_rate_rad_s,
        state.cop_velocity_m_s.dot(l),
        state.frontal.theta1_rate_rad_s,
        state.frontal.theta2_rate_rad_s,
    ]
}

/// The particle centres and velocities of one operator, without the Jacobian:
/// what a running simulation keeps per operator between steps, the Jacobian
/// being needed only in the steps that have contact forces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleKinematics {
    /// Particle centres in the floor frame, m, indexed by [`ParticleKind::index`].
    pub position_m: [DVec3; 3],
    /// Particle centre velocities relative to the floor, m/s.
    pub velocity_m_s: [DVec3; 3],
}

impl ParticleKinematics {
    /// The kinematics of a full geometry.
    pub fn of(geometry: &ParticleGeometry) -> Self {
        Self {
            position_m: geometry.position_m,
            velocity_m_s: geometry.velocity_m_s,
        }
    }

    /// A body lying still where it fell.
    pub fn frozen(position_m: [DVec3; 3]) -> Self {
        Self {
            position_m,
            velocity_m_s: [DVec3::ZERO; 3],
        }
    }

    /// The centre of a particle, m.
    pub fn position(&self, kind: ParticleKind) -> DVec3 {
        self.position_m[kind.index()]
    }
}
