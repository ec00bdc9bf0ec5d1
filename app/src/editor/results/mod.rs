//! The Results tab's models, apart from their drawing: a run's contact episodes, the contacts table's sort and filters, the injury findings a contact caused, and the selected contact's curve.

mod contact_column;
mod contact_episode;
mod contact_injury;
mod contact_table;
mod curve_loader;

pub use contact_column::ContactColumn;
pub use contact_episode::{ContactEpisode, pair_label};
pub use contact_injury::contact_injuries;
pub use contact_table::ContactTable;
pub use curve_loader::{CurveLoader, CurveState};
