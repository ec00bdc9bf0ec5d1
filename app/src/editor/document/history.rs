use super::{Document, Selection};

/// One undoable edit: its label and the document before it.
#[derive(Clone, Debug)]
struct Entry {
    label: String,
    before: Document,
    selection_before: Selection,
    /// Whether later changes with the same label still merge into this entry
    /// (a value being dragged, a name being typed).
    open: bool,
}

/// Labelled undo and redo, by whole-document snapshots: documents are a few
/// kilobytes, and snapshots cannot get out of step with the edits the way
/// inverse operations can.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<Entry>,
    redo: Vec<(Entry, Document, Selection)>,
}

/// What [`History::undo`] or [`History::redo`] restores.
#[derive(Clone, Debug)]
pub struct Restored {
    /// The document to show.
    pub document: Document,
    /// The selection that went with it.
    pub selection: Selection,
    /// The label of the edit undone or redone.
    pub label: String,
}

impl History {
    /// At most this many edits are kept.
    pub const MAX_ENTRIES: usize = 500;

    /// Records a finished edit labelled `label`, given the document before it.
    pub fn record(&mut self, label: impl Into<String>, before: Document, selection_before: Selection) {
        self.seal();
        self.push(label.into(), before, selection_before, false);
    }

    /// Records a change that merges with the previous one while it has the
    /// same label and is still open: a value dragged over many frames is one edit.
    pub fn record_coalesced(&mut self, label: impl Into<String>, before: Document, selection_before: Selection) {
        let label = label.into();
        if let Some(top) = self.undo.last()
            && top.open
            && top.label == label
        {
            self.redo.clear();
            return;
        }
        self.seal();
        self.push(label, before, selection_before, true);
    }

    /// Ends merging: the next change starts a new entry.
    pub fn seal(&mut self) {
        if let Some(top) = self.undo.last_mut() {
            top.open = false;
        }
    }

    fn push(&mut self, label: String, before: Document, selection_before: Selection, open: bool) {
        self.redo.clear();
        self.undo.push(Entry {
            label,
            before,
            selection_before,
            open,
        });
        if self.undo.len() > Self::MAX_ENTRIES {
            self.undo.remove(0);
        }
    }

    /// Undoes the last edit of `current`.
    pub fn undo(&mut self, current: &Document, selection: &Selection) -> Option<Restored> {
        let mut entry = self.undo.pop()?;
        entry.open = false;
        let restored = Restored {
            document: entry.before.clone(),
            selection: entry.selection_before.clone(),
            label: entry.label.clone(),
        };
        self.redo.push((entry, current.clone(), selection.clone()));
        Some(restored)
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self, current: &Document, selection: &Selection) -> Option<Restored> {
        let (mut entry, after, selection_after) = self.redo.pop()?;
        let restored = Restored {
            document: after,
            selection: selection_after,
            label: entry.label.clone(),
        };
        entry.before = current.clone();
        entry.selection_before = selection.clone();
        self.undo.push(entry);
        Some(restored)
    }

    /// How many edits are applied to the document shown: 0 is the document
    /// as opened, [`Self::len`] is after the last edit.
    pub fn position(&self) -> usize {
        self.undo.len()
    }

    /// How many edits can be stepped through, undone and redoable.
    pub fn len(&self) -> usize {
        self.undo.len() + self.redo.len()
    }

    /// Whether there is no edit to step through.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Undoes or redoes as many edits as it takes to bring `current` to the
    /// state after the first `position` edits (0: as opened); `None` if it
    /// is there already or `position` is beyond the last edit.
    pub fn go_to(&mut self, position: usize, current: &Document, selection: &Selection) -> Option<Restored> {
        if position == self.position() || position > self.len() {
            return None;
        }
        let mut document = current.clone();
        let mut selection = selection.clone();
        let mut last = None;
        while self.position() != position {
            let step = if position < self.position() {
                self.undo(&document, &selection)
            } else {
                self.redo(&document, &selection)
            }?;
            document = step.document.clone();
            selection = step.selection.clone();
            last = Some(step);
        }
        last
    }

    /// The label the next undo would undo.
    pub fn undo_label(&self) -> Option<&str> {
        self.undo.last().map(|e| e.label.as_str())
    }

    /// The label the next redo would redo.
    pub fn redo_label(&self) -> Option<&str> {
        self.redo.last().map(|(e, _, _)| e.label.as_str())
    }

    /// Labels of the undoable edits, oldest first.
    pub fn undo_labels(&self) -> impl Iterator<Item = &str> {
        self.undo.iter().map(|e| e.label.as_str())
    }

    /// Labels of the redoable edits, the next one first.
    pub fn redo_labels(&self) -> impl Iterator<Item = &str> {
        self.redo.iter().rev().map(|(e, _, _)| e.label.as_str())
    }

    /// Forgets everything (a new document was opened).
    pub fn clear(&mut self) {
        self.undo.clear();
        self.redo.clear();
    }
}

#[cfg(test)]
mod tests {
    use quakesway_sim::scenario::{GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, Scaling, Scenario};

    use super::{Document, History, Selection};

    fn doc(name: &str) -> Document {
        let mut scenario = Scenario::new(
            LayoutSource::Inline(Layout::open_floor([1.0, 1.0])),
            Vec::new(),
            GroundMotionSpec {
                source: GroundMotionSource::Still,
                scale: Scaling::None,
                axis_rotation_deg: 0.0,
                window_secs: None,
            },
        );
        scenario.name = name.to_owned();
        Document::new(scenario, Layout::open_floor([5.0, 5.0]))
    }

    #[test]
    fn undo_and_redo_walk_the_labelled_edits() {
        let mut h = History::default();
        let sel = Selection::default();
        h.record("first", doc("a"), sel.clone());
        h.record("second", doc("b"), sel.clone());
        let r = h.undo(&doc("c"), &sel).unwrap();
        assert_eq!((r.label.as_str(), r.document.scenario.name.as_str()), ("second", "b"));
        let r = h.redo(&doc("b"), &sel).unwrap();
        assert_eq!((r.label.as_str(), r.document.scenario.name.as_str()), ("second", "c"));
        assert_eq!(h.undo_labels().collect::<Vec<_>>(), ["first", "second"]);
    }

    #[test]
    fn going_to_an_entry_undoes_or_redoes_every_step_between() {
        let mut h = History::default();
        let sel = Selection::default();
        // Edits turn document a into b, b into c, c into d.
        h.record("to b", doc("a"), sel.clone());
        h.record("to c", doc("b"), sel.clone());
        h.record("to d", doc("c"), sel.clone());
        assert_eq!((h.position(), h.len()), (3, 3));
        let r = h.go_to(1, &doc("d"), &sel).unwrap();
        assert_eq!((r.document.scenario.name.as_str(), h.position()), ("b", 1));
        assert_eq!(h.redo_labels().collect::<Vec<_>>(), ["to c", "to d"]);
        let r = h.go_to(0, &r.document, &sel).unwrap();
        assert_eq!((r.document.scenario.name.as_str(), h.position()), ("a", 0));
        let r = h.go_to(3, &r.document, &sel).unwrap();
        assert_eq!((r.document.scenario.name.as_str(), h.position()), ("d", 3));
        assert!(h.go_to(3, &r.document, &sel).is_none(), "already there");
        assert!(h.go_to(4, &r.document, &sel).is_none(), "no such entry");
        assert_eq!(h.undo_labels().collect::<Vec<_>>(), ["to b", "to c", "to d"]);
    }

    #[test]
    fn coalesced_changes_merge_until_sealed() {
        let mut h = History::default();
        let sel = Selection::default();
        h.record_coalesced("Set x", doc("a"), sel.clone());
        h.record_coalesced("Set x", doc("b"), sel.clone());
        assert_eq!(h.undo_labels().count(), 1);
        h.seal();
        h.record_coalesced("Set x", doc("c"), sel.clone());
        assert_eq!(h.undo_labels().count(), 2);
        let r = h.undo(&doc("d"), &sel).unwrap();
        assert_eq!(r.document.scenario.name, "c");
        let r = h.undo(&doc("c"), &sel).unwrap();
        assert_eq!(r.document.scenario.name, "a");
    }
}
