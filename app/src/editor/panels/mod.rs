//! The panels around the plan view: menus, tools and palette, properties, ground motion, run, results (operators, contacts and their inspector, injury findings), issues and the status bar.

mod contact_curve_ui;
mod contact_inspector;
mod contacts_table;
mod fields;
mod findings_list;
mod ground_motion_panel;
mod issues_panel;
mod menu_bar;
mod operator_properties;
mod operator_results;
mod plot_ticks;
mod properties_panel;
mod results_panel;
mod run_panel;
mod side_panel;
mod status_bar;
mod studies_panel;
mod tools_panel;

pub use ground_motion_panel::ground_motion_ui;
pub use issues_panel::issues_panel_ui;
pub use menu_bar::menu_bar_ui;
pub use properties_panel::properties_ui;
pub use results_panel::results_panel_ui;
pub use run_panel::{progress_text, run_panel_ui};
pub use side_panel::side_panel_ui;
pub use status_bar::status_bar_ui;
pub use studies_panel::studies_panel_ui;
pub use tools_panel::tools_panel_ui;
