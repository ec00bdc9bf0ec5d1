use quakesway_sim::operator::{OperatorMode, ParticleKind};
use quakesway_sim::scenario::ResolvedOperator;
use rerun::EntityPath;

use super::EntityPaths;
use super::sparse_series::SparseSeries;

/// One operator as the recording worker follows it: its per-frame entities,
/// built once, and what was last logged for it.
#[derive(Clone, Debug)]
pub(crate) struct OperatorTrack {
    /// Legs and trunk, head, centre of pressure.
    pub body: EntityPath,
    /// Head, hip and foot contact spheres.
    pub contact_spheres: EntityPath,
    /// Head radius, m: where the trunk ends below the head's centre.
    pub head_radius_m: f64,
    /// Contact force per particle (head, hip, foot).
    pub contact_force: [EntityPath; 3],
    /// Floor impact force of head and hip.
    pub floor_impact: [EntityPath; 2],
    /// Free-head acceleration.
    pub head_acceleration: EntityPath,
    /// Angles.
    pub angles: EntityPath,
    /// CoP displacement from its reference.
    pub cop_displacement: EntityPath,
    /// The state whose colour the body has.
    pub mode: Option<OperatorMode>,
    /// Rows of each contact force series logged so far.
    pub contact_force_rows: [SparseSeries; 3],
    /// Rows of each floor impact series logged so far.
    pub floor_impact_rows: [SparseSeries; 2],
    /// Rows of the free-head acceleration logged so far.
    pub head_acceleration_rows: SparseSeries,
}

impl OperatorTrack {
    /// Operator `op`, nothing logged yet.
    pub fn new(op: &ResolvedOperator) -> Self {
        let name = &op.name;
        Self {
            body: EntityPaths::operator(name, "body"),
            contact_spheres: EntityPaths::contact_spheres(name),
            head_radius_m: op.body.head_radius_m,
            contact_force: ParticleKind::ALL.map(|k| EntityPaths::contact_force(name, k)),
            floor_impact: [ParticleKind::Head, ParticleKind::Hip].map(|k| EntityPaths::floor_impact(name, k)),
            head_acceleration: EntityPaths::head_acceleration(name),
            angles: EntityPaths::angles(name),
            cop_displacement: EntityPaths::cop_displacement(name),
            mode: None,
            contact_force_rows: [SparseSeries::default(); 3],
            floor_impact_rows: [SparseSeries::default(); 2],
            head_acceleration_rows: SparseSeries::default(),
        }
    }
}
