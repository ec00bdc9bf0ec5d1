use serde::{Deserialize, Serialize};

use super::PlaneParams;

/// The body of one operator: segment masses, lengths, inertias, particle radii
/// and the per-plane passive and control parameters (MODEL.md §2.4).
///
/// Every field has the default of MODEL.md §2.4 (adult male, 1.70 m, 65 kg),
/// so a scenario only names what differs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Body {
    /// `mc`: feet, the cart, in kg.
    pub cart_mass_kg: f64,
    /// `m1`: legs, in kg.
    pub leg_mass_kg: f64,
    /// `l1`: ankle to the legs' centre of mass, in m.
    pub leg_com_m: f64,
    /// `L1`: ankle to hip, in m.
    pub leg_length_m: f64,
    /// `J1`: legs' rotational inertia about their centre of mass, in kg·m².
    pub leg_inertia_kg_m2: f64,
    /// `mhip`: pelvis point mass at the hip, in kg.
    pub hip_mass_kg: f64,
    /// `m2`: trunk and arms, in kg.
    pub trunk_mass_kg: f64,
    /// `l2`: hip to the trunk's centre of mass, in m.
    pub trunk_com_m: f64,
    /// `L2`: hip to the head point, in m.
    pub trunk_length_m: f64,
    /// `J2`: trunk's rotational inertia about its centre of mass, in kg·m².
    pub trunk_inertia_kg_m2: f64,
    /// `mhead`: head and neck point mass, in kg.
    pub head_mass_kg: f64,
    /// `r_head`: radius of the head particle, in m.
    pub head_radius_m: f64,
    /// `r_hip`: radius of the hip particle, in m.
    pub hip_radius_m: f64,
    /// `r_foot`: radius of the foot particle, in m.
    pub foot_radius_m: f64,
    /// `g`: gravitational acceleration, in m/s².
    pub gravity_m_s2: f64,
    /// Forward-backward (sagittal) plane.
    #[serde(deserialize_with = "super::plane_params::deserialize_sagittal")]
    #[schemars(with = "super::plane_params::PlaneParamsPatch")]
    pub sagittal: PlaneParams,
    /// Left-right (frontal) plane.
    #[serde(deserialize_with = "super::plane_params::deserialize_frontal")]
    #[schemars(with = "super::plane_params::PlaneParamsPatch")]
    pub frontal: PlaneParams,
    /// Fall when |θ1| or |θ2| in either plane exceeds this, in degrees (MODEL.md §3.4).
    pub fall_angle_deg: f64,
    /// Fall when the head centre drops below this fraction of `L1 + L2` (MODEL.md §3.4).
    pub fall_head_height_fraction: f64,
    /// Largest rate at which the heading turns towards the route, in deg/s (MODEL.md §2.2).
    pub max_turn_rate_deg_per_s: f64,
}

impl Default for Body {
    fn default() -> Self {
        Self {
            cart_mass_kg: 1.9,
            leg_mass_kg: 19.0,
            leg_com_m: 0.52,
            leg_length_m: 0.835,
            leg_inertia_kg_m2: 1.05,
            hip_mass_kg: 9.2,
            trunk_mass_kg: 29.6,
            trunk_com_m: 0.33,
            trunk_length_m: 0.69,
            trunk_inertia_kg_m2: 1.47,
            head_mass_kg: 5.3,
            head_radius_m: 0.09,
            hip_radius_m: 0.16,
            foot_radius_m: 0.10,
            gravity_m_s2: 9.80665,
            sagittal: PlaneParams::sagittal_default(),
            frontal: PlaneParams::frontal_default(),
            fall_angle_deg: 35.0,
            fall_head_height_fraction: 0.6,
            max_turn_rate_deg_per_s: 90.0,
        }
    }
}

/// A person's height and mass, from which a body is scaled (MODEL.md §2.4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Stature {
    /// Standing height, in m.
    pub height_m: f64,
    /// Body mass, in kg.
    pub mass_kg: f64,
}

impl Stature {
    /// The stature the default body describes.
    pub const DEFAULT: Self = Self {
        height_m: 1.70,
        mass_kg: 65.0,
    };
}

impl Body {
    /// Total mass, in kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.cart_mass_kg + self.leg_mass_kg + self.hip_mass_kg + self.trunk_mass_kg + self.head_mass_kg
    }

    /// Standing height of the head point above the ankle, `L1 + L2`, in m.
    pub fn standing_head_height_m(&self) -> f64 {
        self.leg_length_m + self.trunk_length_m
    }

    /// This body scaled geometrically to another stature: lengths and radii
    /// with height, masses with mass, inertias with mass × height². Passive
    /// and control parameters are kept, because they describe the person's
    /// reflexes rather than their size.
    pub fn scaled_to(&self, from: Stature, to: Stature) -> Self {
        let h = to.height_m / from.height_m;
        let m = to.mass_kg / from.mass_kg;
        Self {
            cart_mass_kg: self.cart_mass_kg * m,
            leg_mass_kg: self.leg_mass_kg * m,
            leg_com_m: self.leg_com_m * h,
            leg_length_m: self.leg_length_m * h,
            leg_inertia_kg_m2: self.leg_inertia_kg_m2 * m * h * h,
            hip_mass_kg: self.hip_mass_kg * m,
            trunk_mass_kg: self.trunk_mass_kg * m,
            trunk_com_m: self.trunk_com_m * h,
            trunk_length_m: self.trunk_length_m * h,
            trunk_inertia_kg_m2: self.trunk_inertia_kg_m2 * m * h * h,
            head_mass_kg: self.head_mass_kg * m,
            head_radius_m: self.head_radius_m * h,
            hip_radius_m: self.hip_radius_m * h,
            foot_radius_m: self.foot_radius_m * h,
            ..self.clone()
        }
    }

    /// Radius of a particle, in m.
    pub fn particle_radius_m(&self, kind: super::ParticleKind) -> f64 {
        match kind {
            super::ParticleKind::Head => self.head_radius_m,
            super::ParticleKind::Hip => self.hip_radius_m,
            super::ParticleKind::Foot => self.foot_radius_m,
        }
    }

    /// The parameters of one plane.
    pub fn plane(&self, plane: super::Plane) -> &PlaneParams {
        match plane {
            super::Plane::Sagittal => &self.sagittal,
            super::Plane::Frontal => &self.frontal,
        }
    }
}
