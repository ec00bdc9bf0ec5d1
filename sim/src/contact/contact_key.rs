use serde::{Deserialize, Serialize};

use crate::operator::ParticleKind;

/// A particle: which operator (by index in the scenario) and where on the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct ParticleId {
    /// Operator index.
    pub operator: u32,
    /// Head, hip or foot.
    pub kind: ParticleKind,
}

/// The stable identity of a contact, which keys its history (the tangential
/// spring, its start and its peak) from step to step, however the detection
/// happens to order the contacts (MODEL.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ContactKey {
    /// Two particles of different operators, the lower id first.
    Pair(ParticleId, ParticleId),
    /// A particle and an obstacle (index in the obstacle set).
    Obstacle(ParticleId, u32),
    /// A particle and the floor.
    Floor(ParticleId),
}

impl ContactKey {
    /// The pair key of two particles, in canonical order.
    pub fn pair(a: ParticleId, b: ParticleId) -> Self {
        if a <= b { Self::Pair(a, b) } else { Self::Pair(b, a) }
    }

    /// The first particle: the one the reported force acts on.
    pub fn first(&self) -> ParticleId {
        match *self {
            Self::Pair(a, _) | Self::Obstacle(a, _) | Self::Floor(a) => a,
        }
    }

    /// What kind of pair this is.
    pub fn pair_kind(&self) -> PairKind {
        match self {
            Self::Pair(..) => PairKind::BodyBody,
            Self::Obstacle(..) => PairKind::BodyObstacle,
            Self::Floor(..) => PairKind::BodyFloor,
        }
    }
}

/// The three pair kinds of MODEL.md §4, each with its own damping and friction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PairKind {
    /// Particles of two operators (a body lying on the floor included).
    BodyBody,
    /// A particle and a wall or furniture.
    BodyObstacle,
    /// A falling body's head or hip and the floor.
    BodyFloor,
}
