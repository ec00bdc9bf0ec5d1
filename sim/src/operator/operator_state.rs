use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// One of the two planar pendulums of an operator (MODEL.md §2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Plane {
    /// Forward-backward, along the heading `e_f`.
    Sagittal,
    /// Left-right, along `e_l`.
    Frontal,
}

impl Plane {
    /// Both planes, sagittal first: the order of the generalised coordinates.
    pub const ALL: [Self; 2] = [Self::Sagittal, Self::Frontal];

    /// Index in [`Self::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// The angular state of one planar pendulum; the cart coordinate `ξ` is the
/// projection of the operator's CoP on the plane's axis (MODEL.md §2.2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlaneState {
    /// `θ1`, legs from vertical, positive towards the plane's positive axis, rad.
    pub theta1_rad: f64,
    /// `θ2`, trunk from vertical, rad.
    pub theta2_rad: f64,
    /// `θ̇1`, rad/s.
    pub theta1_rate_rad_s: f64,
    /// `θ̇2`, rad/s.
    pub theta2_rate_rad_s: f64,
}

/// What an operator is doing (MODEL.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OperatorMode {
    /// Balancing on the spot.
    Standing,
    /// Balancing while the CoP reference moves along the route.
    Walking,
    /// Past the fall angle: control is off and the body falls freely (MODEL.md §3.4).
    Falling,
    /// On the floor: frozen where it lies, an obstacle for the others.
    Down,
}

impl OperatorMode {
    /// Whether the pendulums still move.
    pub fn is_dynamic(self) -> bool {
        !matches!(self, Self::Down)
    }

    /// Whether balance control acts.
    pub fn is_controlled(self) -> bool {
        matches!(self, Self::Standing | Self::Walking)
    }
}

/// The full state of one operator in the floor frame (MODEL.md §2.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OperatorState {
    /// CoP position `p`, m.
    pub cop_m: DVec2,
    /// CoP velocity `ṗ`, m/s.
    pub cop_velocity_m_s: DVec2,
    /// Heading `ψ`, rad from +x.
    pub heading_rad: f64,
    /// Forward-backward pendulum.
    pub sagittal: PlaneState,
    /// Left-right pendulum.
    pub frontal: PlaneState,
    /// What the operator is doing.
    pub mode: OperatorMode,
}

impl OperatorState {
    /// Upright and still at `cop_m`, facing `heading_rad`.
    pub fn upright(cop_m: DVec2, heading_rad: f64) -> Self {
        Self {
            cop_m,
            cop_velocity_m_s: DVec2::ZERO,
            heading_rad,
            sagittal: PlaneState::default(),
            frontal: PlaneState::default(),
            mode: OperatorMode::Standing,
        }
    }

    /// Forward axis `e_f = (cos ψ, sin ψ)`.
    pub fn forward(&self) -> DVec2 {
        DVec2::from_angle(self.heading_rad)
    }

    /// The axis of a plane: `e_f` or `e_l = (−sin ψ, cos ψ)`.
    pub fn axis(&self, plane: Plane) -> DVec2 {
        let f = self.forward();
        match plane {
            Plane::Sagittal => f,
            Plane::Frontal => f.perp(),
        }
    }

    /// The pendulum of a plane.
    pub fn plane(&self, plane: Plane) -> &PlaneState {
        match plane {
            Plane::Sagittal => &self.sagittal,
            Plane::Frontal => &self.frontal,
        }
    }

    /// The pendulum of a plane, mutably.
    pub fn plane_mut(&mut self, plane: Plane) -> &mut PlaneState {
        match plane {
            Plane::Sagittal => &mut self.sagittal,
            Plane::Frontal => &mut self.frontal,
        }
    }

    /// A floor-frame vector in the body frame: (forward-backward, left-right, vertical).
    pub fn to_body_frame(&self, v: DVec3) -> DVec3 {
        Self::to_body_frame_along(self.forward(), v)
    }

    /// A floor-frame vector in the body frame of a heading whose forward
    /// axis `e_f` is `forward`.
    pub fn to_body_frame_along(forward: DVec2, v: DVec3) -> DVec3 {
        let l = forward.perp();
        DVec3::new(v.x * forward.x + v.y * forward.y, v.x * l.x + v.y * l.y, v.z)
    }
}
