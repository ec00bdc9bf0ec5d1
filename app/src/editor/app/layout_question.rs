use std::path::{Path, PathBuf};

use egui::{Id, Modal};

/// A save that stopped because the room changed and lives in a layout file
/// of its own, which other scenarios may use: the user chooses what to write.
#[derive(Clone, Debug, PartialEq)]
pub struct LayoutQuestion {
    /// Where the scenario was being saved.
    pub scenario_path: PathBuf,
    /// The layout file the room came from.
    pub layout_path: PathBuf,
    /// Other scenarios in the scenario's folder that use it.
    pub users: Vec<PathBuf>,
}

/// What the user chose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayoutAnswer {
    /// Write the room into the shared file, for every scenario that uses it.
    UpdateShared,
    /// Write the room to a new layout file, for this scenario only.
    SaveAs,
    /// Write nothing.
    Cancel,
}

impl LayoutQuestion {
    /// The question as a modal; the answer once one is given.
    pub fn ui(&self, ctx: &egui::Context) -> Option<LayoutAnswer> {
        let mut answer = None;
        Modal::new(Id::unique("shared layout question")).show(ctx, |ui| {
            ui.heading("The room changed");
            ui.label(format!(
                "The room is kept in its own layout file, {}.",
                file_name(&self.layout_path)
            ));
            if self.users.is_empty() {
                ui.label("No other scenario in this folder uses it; scenarios elsewhere may.");
            } else {
                let names: Vec<String> = self.users.iter().map(|p| file_name(p)).collect();
                ui.label(format!("These scenarios use it too: {}.", names.join(", ")));
            }
            ui.horizontal(|ui| {
                if ui.button("Update shared layout").clicked() {
                    answer = Some(LayoutAnswer::UpdateShared);
                }
                if ui.button("Save layout as…").clicked() {
                    answer = Some(LayoutAnswer::SaveAs);
                }
                if ui.button("Cancel").clicked() {
                    answer = Some(LayoutAnswer::Cancel);
                }
            });
        });
        answer
    }
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned())
}
