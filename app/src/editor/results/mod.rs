//! The Results tab's models, apart from their drawing: a run's contact episodes, the contacts table's sort and filters, and the injury findings a contact caused.

mod contact_column;
mod contact_episode;
mod contact_injury;
mod contact_table;

pub use contact_column::ContactColumn;
pub use contact_episode::{ContactEpisode, pair_label};
pub use contact_injury::contact_injuries;
pub use contact_table::ContactTable;
