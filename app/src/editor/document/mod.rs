//! The edited document (scenario and room), kept apart from runtime state, and the edits on it.

#[allow(clippy::module_inception)]
mod document;
mod edits;
mod furniture_template;
mod history;
mod item_id;
mod live_check;
mod selection;
mod snap;

pub use document::Document;
pub use edits::{ClipItem, items_label};
pub use furniture_template::FurnitureTemplate;
pub use history::{History, Restored};
pub use item_id::ItemId;
pub use live_check::LiveCheck;
pub use selection::Selection;
pub use snap::{Snap, normalise_deg, tidy};
