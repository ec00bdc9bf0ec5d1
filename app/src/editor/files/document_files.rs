use std::path::{Path, PathBuf};

use anyhow::Context as _;
use quakesway_sim::scenario::{
    DocumentFormat, DocumentKind, Layout, LayoutSource, Scenario, parse_document, read_text, write_document,
};

use super::relative_path::{normalised, relative_path};
use super::{LayoutWrite, Saved};
use crate::editor::document::Document;
use crate::output::write_atomically;

/// Where the document came from and what was last written, to tell unsaved
/// changes and to keep a file's own text (and its comments) when it did not
/// change.
#[derive(Clone, Debug, Default)]
pub struct DocumentFiles {
    /// The scenario file, once it has one.
    pub scenario_path: Option<PathBuf>,
    /// The layout file, when the room is a separate file (absolute).
    pub layout_path: Option<PathBuf>,
    saved: Option<Document>,
    scenario_text: Option<(Scenario, String)>,
    layout_text: Option<(Layout, String)>,
}

/// What opening a file gave.
#[derive(Debug)]
pub enum Opened {
    /// A scenario and its room (boxed: the files keep a copy of what was read).
    Scenario(Box<Document>, Box<DocumentFiles>),
    /// A room on its own.
    Layout(Layout, PathBuf),
}

impl DocumentFiles {
    /// The files of a new, never saved document.
    pub fn unsaved() -> Self {
        Self::default()
    }

    /// Whether `doc` differs from what was last loaded or saved.
    pub fn is_dirty(&self, doc: &Document) -> bool {
        self.saved.as_ref() != Some(doc)
    }

    /// The folder relative paths in the scenario start from.
    pub fn base_dir(&self) -> PathBuf {
        self.scenario_path
            .as_deref()
            .and_then(Path::parent)
            .map(Path::to_owned)
            .unwrap_or_else(|| PathBuf::from("."))
    }

    /// A name for the title bar: the scenario's file name, or `untitled`.
    pub fn display_name(&self) -> String {
        self.scenario_path
            .as_deref()
            .and_then(Path::file_name)
            .map_or_else(|| "untitled".to_owned(), |n| n.to_string_lossy().into_owned())
    }

    /// Opens a scenario (with its layout file, if it has one) or a layout.
    pub fn open(path: &Path) -> anyhow::Result<Opened> {
        let text = read_text(path)?;
        let format = DocumentFormat::of_path(path);
        match DocumentKind::detect(&text, format) {
            DocumentKind::Layout => {
                let layout: Layout = parse_document(&text, format, path)?;
                Ok(Opened::Layout(layout, normalised(path)))
            }
            DocumentKind::Scenario => {
                let scenario: Scenario = parse_document(&text, format, path)?;
                let base = path.parent().unwrap_or(Path::new("."));
                let mut files = DocumentFiles {
                    scenario_path: Some(normalised(path)),
                    scenario_text: Some((scenario.clone(), text)),
                    ..Self::default()
                };
                let layout = match &scenario.layout {
                    LayoutSource::Inline(layout) => layout.clone(),
                    LayoutSource::File(file) => {
                        let layout_path = base.join(file);
                        let layout_text = read_text(&layout_path)?;
                        let layout: Layout =
                            parse_document(&layout_text, DocumentFormat::of_path(&layout_path), &layout_path)?;
                        files.layout_path = Some(normalised(&layout_path));
                        files.layout_text = Some((layout.clone(), layout_text));
                        layout
                    }
                };
                let doc = Document::new(scenario, layout);
                files.saved = Some(doc.clone());
                Ok(Opened::Scenario(Box::new(doc), Box::new(files)))
            }
        }
    }

    /// Uses the room in `layout_path` for this scenario (File → Open layout).
    pub fn link_layout(&mut self, doc: &mut Document, layout: Layout, layout_path: PathBuf) {
        let text = read_text(&layout_path).ok();
        doc.scenario.layout = LayoutSource::File(relative_path(&self.base_dir(), &layout_path));
        doc.layout = layout.clone();
        self.layout_text = text.map(|t| (layout, t));
        self.layout_path = Some(layout_path);
    }

    /// Saves the scenario to `path`. A layout file of its own is written only
    /// when the room changed and `layout` is [`LayoutWrite::Update`]; with
    /// [`LayoutWrite::Ask`] a changed room writes nothing and says so.
    pub fn save_scenario(&mut self, doc: &mut Document, path: &Path, layout: LayoutWrite) -> anyhow::Result<Saved> {
        let path = normalised(path);
        let dir = path.parent().unwrap_or(Path::new(".")).to_owned();
        if let Some(layout_path) = self.layout_path.clone() {
            if layout == LayoutWrite::Ask && self.layout_changed(&doc.layout, &layout_path) {
                let users = scenarios_using(&dir, &layout_path, &path);
                return Ok(Saved::LayoutChanged { layout_path, users });
            }
            // The scenario refers to its room relative to itself.
            doc.scenario.layout = LayoutSource::File(relative_path(&dir, &layout_path));
            self.write_layout(&doc.layout, &layout_path)?;
        }
        let scenario = doc.scenario_for_save();
        let text = match &self.scenario_text {
            Some((original, text)) if *original == scenario => text.clone(),
            _ => write_document(&scenario, DocumentFormat::of_path(&path)),
        };
        write_atomically(&path, text.as_bytes()).with_context(|| format!("cannot save {}", path.display()))?;
        self.scenario_text = Some((scenario, text));
        self.scenario_path = Some(path);
        self.saved = Some(doc.clone());
        Ok(Saved::Done)
    }

    /// Saves the room on its own to `path`, and makes the scenario use that
    /// file; other scenarios can then use it too.
    pub fn save_layout_as(&mut self, doc: &mut Document, path: &Path) -> anyhow::Result<()> {
        let path = normalised(path);
        self.layout_text = None;
        self.write_layout(&doc.layout, &path)?;
        doc.scenario.layout = LayoutSource::File(relative_path(&self.base_dir(), &path));
        self.layout_path = Some(path);
        if let Some(saved) = &mut self.saved {
            saved.layout = doc.layout.clone();
        }
        Ok(())
    }

    /// Keeps the room inside the scenario file from the next save on.
    pub fn make_layout_inline(&mut self, doc: &mut Document) {
        doc.scenario.layout = LayoutSource::Inline(Layout::open_floor([0.0, 0.0]));
        self.layout_path = None;
        self.layout_text = None;
    }

    /// Whether writing `layout` to `path` would change the file.
    fn layout_changed(&self, layout: &Layout, path: &Path) -> bool {
        !matches!(&self.layout_text, Some((original, _)) if original == layout && path.exists())
    }

    fn write_layout(&mut self, layout: &Layout, path: &Path) -> anyhow::Result<()> {
        if !self.layout_changed(layout, path) {
            // Unchanged: leave the file, comments and all.
            return Ok(());
        }
        let text = write_document(layout, DocumentFormat::of_path(path));
        write_atomically(path, text.as_bytes()).with_context(|| format!("cannot save {}", path.display()))?;
        self.layout_text = Some((layout.clone(), text));
        Ok(())
    }
}

/// The scenario files in `dir`, other than `except`, whose room is the
/// layout file `layout_path`. Files that cannot be read or parsed are passed
/// over: this only names users for the question, it decides nothing.
fn scenarios_using(dir: &Path, layout_path: &Path, except: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut users: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| normalised(&e.path()))
        .filter(|p| p != except && matches!(p.extension().and_then(|e| e.to_str()), Some("ron" | "json")))
        .filter(|p| {
            let format = DocumentFormat::of_path(p);
            let Ok(text) = read_text(p) else { return false };
            if DocumentKind::detect(&text, format) != DocumentKind::Scenario {
                return false;
            }
            match parse_document::<Scenario>(&text, format, p).map(|s| s.layout) {
                Ok(LayoutSource::File(file)) => normalised(&dir.join(file)) == layout_path,
                _ => false,
            }
        })
        .collect();
    users.sort();
    users
}

#[cfg(test)]
mod tests {
    use quakesway_sim::scenario::{
        DocumentFormat, GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, Scaling, Scenario,
        write_document,
    };

    use super::{DocumentFiles, Opened};
    use crate::editor::document::Document;
    use crate::editor::files::LayoutWrite;

    #[test]
    fn a_changed_body_and_an_inline_room_survive_save_and_reload_byte_for_byte() {
        let dir = tempfile::tempdir().unwrap();
        let mut op = OperatorSpec::standing("tall", [2.0, 2.0]);
        op.body.frontal.step_out_m = 0.45;
        op.body.hip_radius_m = 0.18;
        op.heading_deg = Some(30.0);
        let scenario = Scenario::new(
            LayoutSource::Inline(Layout::open_floor([0.0, 0.0])),
            vec![op, OperatorSpec::standing("default", [3.0, 3.0])],
            GroundMotionSpec {
                source: GroundMotionSource::Still,
                scale: Scaling::JmaIntensity(5.5),
                axis_rotation_deg: 12.5,
                window_secs: Some([1.0, 2.5]),
            },
        );
        let mut doc = Document::new(scenario, Layout::open_floor([6.0, 5.0]));
        let mut files = DocumentFiles::unsaved();
        let path = dir.path().join("s.ron");
        files.save_scenario(&mut doc, &path, LayoutWrite::Ask).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let text = String::from_utf8(bytes.clone()).unwrap();
        assert!(text.contains("step_out_m: 0.45"), "{text}");
        assert_eq!(text.matches("Body(").count(), 1, "a default body is not written out");
        let Ok(Opened::Scenario(reloaded, mut files2)) = DocumentFiles::open(&path) else {
            panic!("reload failed");
        };
        assert_eq!(*reloaded, doc);
        let mut reloaded = *reloaded;
        files2.save_scenario(&mut reloaded, &path, LayoutWrite::Ask).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), bytes);
        assert_eq!(
            write_document(&reloaded.scenario_for_save(), DocumentFormat::Ron).as_bytes(),
            bytes.as_slice()
        );
    }
}
