//! Distinct-element contacts: the spring-dashpot law, contact history and neighbour search (MODEL.md §4).

mod active_contact;
mod contact_body;
mod contact_key;
mod contact_law;
mod contact_params;
mod contact_record;
mod contact_search;
mod contact_set;
mod neighbour_grid;
mod neighbour_lists;
mod own_contacts;
mod search_step;
mod soft_tissue_params;
mod touch;
mod touch_resolution;

pub use active_contact::{ActiveContact, ContactEvent, ContactEventKind};
pub use contact_body::{ContactBody, Posture};
pub use contact_key::{ContactKey, PairKind, ParticleId};
pub use contact_law::{ContactForce, ContactLaw};
pub use contact_params::{ContactParams, Damping, PairParams, ParticleStiffness};
pub use contact_set::{ContactForces, ContactSet};
pub use neighbour_grid::NeighbourGrid;
pub(crate) use neighbour_lists::NeighbourLists;
pub(crate) use own_contacts::{OwnContacts, OwnSearch};
pub(crate) use search_step::SearchStep;
pub use soft_tissue_params::SoftTissueParams;
