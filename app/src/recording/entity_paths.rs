use quakesway_sim::operator::ParticleKind;
use rerun::{EntityPath, EntityPathPart};

/// The entity paths of a recording and what each holds. Everything spatial
/// is under [`Self::WORLD`], in metres, in the floor frame of MODEL.md §1
/// (x east, y north, z up); every time series is under `series/`, on the
/// `sim_time` timeline (seconds).
///
/// Static (logged once):
/// - `world`: `ViewCoordinates` right-handed, z up.
/// - `world/room/floor`: the floor, a thin solid box.
/// - `world/room/walls`, `world/room/furniture`: solid boxes labelled with
///   their names (walls split at doors).
/// - `world/room/operators/<name>/route`: the route from the start through
///   the waypoints to the goal; `…/goal`: the goal, labelled.
/// - `world/rest_outline`: the floor's outline where it stands at rest (the
///   absolute view only).
/// - `legend`: a text document with the colours and the force arrow scale.
///
/// The blueprint plots every series with min/max aggregation, so a peak
/// shows at any zoom.
///
/// Per frame (the output rate, plus the steps around every lively contact:
/// a new one, or one whose overlap or force changes within 50 ms, with a
/// 20 ms pre-roll of the steps before it starts; resting contacts stay at
/// the output rate):
/// - `world/room/operators/<name>/body`, the operator drawn as a person:
///   legs (foot → hip) and trunk (hip → neck) as capsules (`Capsules3D`),
///   their radii from mass and length at the density of water, and the head
///   as a sphere (`Ellipsoids3D`), in the operator's own colour, brighter or
///   darker by state (standing, walking, falling, down); and, at the output
///   rate, the centre of pressure on the floor (`Points3D`).
/// - `world/room/operators/<name>/contact_spheres`: the head, hip and foot
///   particles at their contact radii, translucent (a layer to switch on).
/// - `world/room/contacts/<operator>.<particle>--<other>`: one entity per
///   contact episode (a repeat of the same pair gets `_2`, `_3`): an arrow
///   on each party at the contact point, its length growing by
///   0.15 m per decade of force above 100 N and capped at 0.6 m, labelled
///   with the pair and the force (`head ↔ "console-3" 9.2 kN`); cleared
///   when the episode ends.
/// - `series/contacts/{force,overlap,closing_speed,impulse}/<episode>`: each
///   episode's normal and tangential force (N), overlap (mm), closing speed
///   (m/s) and impulse (N·s), at the rows the episode was logged at, with a
///   zero row at its end.
/// - `world/room`: the floor's displacement as a translation (the absolute
///   view only).
/// - `series/<name>/contact_force/{head,hip,foot}`: body-body and
///   body-obstacle contact force in the body frame: forward-backward,
///   left-right, vertical, N; only the rows where the force is not zero, with
///   the zero rows just before and after (a line plot is the same as of
///   every row, and a particle that never touches logs nothing).
/// - `series/<name>/floor_impact/{head,hip}`: the same for floor impacts after
///   a fall.
/// - `series/<name>/head_acceleration`: the free-head acceleration of
///   MODEL.md §8 (resultant contact force on the head over the head mass), g;
///   sparse in the same way.
/// - `series/<name>/angles`: θ1 and θ2 forward-backward, θ1 and θ2
///   left-right, degrees (at the output rate: smooth on that scale).
/// - `series/<name>/cop`: CoP displacement from its reference in the body
///   frame: forward-backward, left-right, m (at the output rate).
///
/// Whole-run series (sent in columns at the start):
/// - `series/floor/acceleration`: floor acceleration x, y, z and the
///   triaxial composite, gal, at the record's samples.
/// - `series/floor/walk_threshold`: the walking threshold, gal.
/// - `series/floor/displacement`: the floor's displacement x, y, z, cm.
///
/// Events: `events/<name>`, a text log per operator (walking start, contact
/// start and end with both parties, falls, landings, goals reached), shown
/// together in the Events view and marked on the time panel per operator;
/// at the end `summary`, the run's text summary.
///
/// Injury findings (MODEL.md §8), logged at the end of the run, each at its
/// own time on `sim_time`:
/// - `findings`: a text log, one line per finding (fall, head, hip) naming
///   the operator, at level WARN for a minor operator and ERROR for a
///   serious one (INFO for a fall that hurt no one).
/// - `world/room/findings/<name>/{head,hip}`: a marker (`Points3D`, radius
///   0.08 m) where the head or hip hit, coloured by the operator's severity
///   (none grey-green, minor amber, serious red) and labelled with the hit,
///   e.g. `model-1: head ↔ "console-3" HIC15 12`. Under `world/room`, so that
///   it moves with the room in the absolute view.
#[derive(Clone, Debug)]
pub struct EntityPaths;

impl EntityPaths {
    /// The 3D space.
    pub const WORLD: &'static str = "world";
    /// The room: everything in the floor frame.
    pub const ROOM: &'static str = "world/room";
    /// The floor.
    pub const FLOOR: &'static str = "world/room/floor";
    /// Wall pieces.
    pub const WALLS: &'static str = "world/room/walls";
    /// Furniture.
    pub const FURNITURE: &'static str = "world/room/furniture";
    /// Active contacts.
    pub const CONTACTS: &'static str = "world/room/contacts";
    /// The floor's outline at rest (absolute view).
    pub const REST_OUTLINE: &'static str = "world/rest_outline";
    /// Floor acceleration.
    pub const FLOOR_ACCELERATION: &'static str = "series/floor/acceleration";
    /// The walking threshold.
    pub const WALK_THRESHOLD: &'static str = "series/floor/walk_threshold";
    /// Floor displacement.
    pub const FLOOR_DISPLACEMENT: &'static str = "series/floor/displacement";
    /// Floor series.
    pub const FLOOR_SERIES: &'static str = "series/floor";
    /// The event logs, one per operator below it.
    pub const EVENTS: &'static str = "events";
    /// The legend.
    pub const LEGEND: &'static str = "legend";
    /// The run's summary.
    pub const SUMMARY: &'static str = "summary";
    /// The injury findings' text log.
    pub const FINDINGS: &'static str = "findings";

    /// `events/<operator>`: the events of one operator (of a contact, its
    /// first party).
    pub fn events_of(operator: &str) -> EntityPath {
        Self::join(&["events"], operator, &[])
    }

    /// `world/room/operators/<operator>/<leaf>`: `body`, `route` or `goal`.
    pub fn operator(operator: &str, leaf: &str) -> EntityPath {
        Self::join(&["world", "room", "operators"], operator, &[leaf])
    }

    /// `world/room/contacts/<episode>`: one contact episode, named
    /// `<operator>.<particle>--<other>` (see [`Self`]).
    pub fn contact(episode: &str) -> EntityPath {
        Self::join(&["world", "room", "contacts"], episode, &[])
    }

    /// `series/contacts/<leaf>/<episode>`: a series of one contact episode,
    /// `leaf` one of `force`, `overlap`, `closing_speed` and `impulse` (one
    /// subtree per quantity, so that a plot shows one unit).
    pub fn contact_series(leaf: &str, episode: &str) -> EntityPath {
        Self::join(&["series", "contacts", leaf], episode, &[])
    }

    /// `series/contacts/<leaf>`: the series of every episode.
    pub fn contact_series_of_all(leaf: &str) -> EntityPath {
        EntityPath::from(format!("series/contacts/{leaf}").as_str())
    }

    /// `world/room/operators/<operator>/contact_spheres`.
    pub fn contact_spheres(operator: &str) -> EntityPath {
        Self::operator(operator, "contact_spheres")
    }

    /// `series/<operator>`.
    pub fn operator_series(operator: &str) -> EntityPath {
        Self::join(&["series"], operator, &[])
    }

    /// `series/<operator>/contact_force`.
    pub fn contact_forces(operator: &str) -> EntityPath {
        Self::join(&["series"], operator, &["contact_force"])
    }

    /// `series/<operator>/contact_force/<particle>`.
    pub fn contact_force(operator: &str, particle: ParticleKind) -> EntityPath {
        Self::join(&["series"], operator, &["contact_force", particle.name()])
    }

    /// `series/<operator>/floor_impact/<particle>`.
    pub fn floor_impact(operator: &str, particle: ParticleKind) -> EntityPath {
        Self::join(&["series"], operator, &["floor_impact", particle.name()])
    }

    /// `series/<operator>/head_acceleration`.
    pub fn head_acceleration(operator: &str) -> EntityPath {
        Self::join(&["series"], operator, &["head_acceleration"])
    }

    /// `world/room/findings/<operator>/<particle>`: the marker of a head or
    /// hip finding.
    pub fn finding(operator: &str, particle: ParticleKind) -> EntityPath {
        Self::join(&["world", "room", "findings"], operator, &[particle.name()])
    }

    /// `series/<operator>/angles`.
    pub fn angles(operator: &str) -> EntityPath {
        Self::join(&["series"], operator, &["angles"])
    }

    /// `series/<operator>/cop`.
    pub fn cop_displacement(operator: &str) -> EntityPath {
        Self::join(&["series"], operator, &["cop"])
    }

    fn join(before: &[&str], name: &str, after: &[&str]) -> EntityPath {
        let parts: Vec<EntityPathPart> = before
            .iter()
            .map(|p| EntityPathPart::from(*p))
            .chain(std::iter::once(EntityPathPart::new(name)))
            .chain(after.iter().map(|p| EntityPathPart::from(*p)))
            .collect();
        EntityPath::new(parts)
    }
}
