use std::collections::BTreeMap;

use quakesway_sim::obstacle::{ObstacleBox, ObstacleSet};
use quakesway_sim::scenario::{Issue, Issues, check_scenario, validate_layout};

use super::{Document, ItemId};

/// The checks of `quakesway check` (`validate_layout`, `check_scenario`),
/// run on the document as it is edited, and what the plan view draws from
/// them. Recomputed only when the document changes.
#[derive(Debug, Default)]
pub struct LiveCheck {
    checked: Option<Document>,
    /// Every problem found.
    pub issues: Issues,
    /// Walls (split at doors) and furniture as the simulation sees them.
    pub boxes: Vec<ObstacleBox>,
    /// The hip radius of each operator's body (after stature scaling), m.
    pub hip_radius_m: Vec<f64>,
    by_item: BTreeMap<ItemId, usize>,
}

impl LiveCheck {
    /// Re-checks `doc` if it changed since the last call.
    pub fn update(&mut self, doc: &Document) {
        if self.checked.as_ref() == Some(doc) {
            return;
        }
        let mut issues = Issues::default();
        let prefix = if doc.layout_is_inline() { "layout." } else { "" };
        validate_layout(&doc.layout, prefix, &mut issues);
        let boxes = ObstacleBox::from_layout(&doc.layout);
        let obstacles = ObstacleSet::new(boxes.clone());
        // The operators' checks need the room; they are run whatever the
        // room's own problems, so that every issue shows at once.
        check_scenario(&doc.scenario, &doc.layout, &obstacles, &mut issues);
        self.hip_radius_m = doc
            .scenario
            .operators
            .iter()
            .map(|o| o.effective_body().hip_radius_m)
            .collect();
        self.by_item.clear();
        for issue in issues.errors.iter().chain(&issues.warnings) {
            if let Some(item) = ItemId::from_field_path(&issue.field) {
                let severity = if issues.errors.contains(issue) { 2 } else { 1 };
                let entry = self.by_item.entry(item).or_default();
                *entry = (*entry).max(severity);
            }
        }
        self.issues = issues;
        self.boxes = boxes;
        self.checked = Some(doc.clone());
    }

    /// Whether the item has an error (2), only warnings (1) or nothing (0).
    pub fn severity(&self, item: ItemId) -> usize {
        self.by_item.get(&item).copied().unwrap_or(0)
    }

    /// Errors then warnings, each with whether it is an error.
    pub fn all(&self) -> impl Iterator<Item = (&Issue, bool)> {
        self.issues
            .errors
            .iter()
            .map(|i| (i, true))
            .chain(self.issues.warnings.iter().map(|i| (i, false)))
    }

    /// Forgets the cache, so the next update checks again.
    pub fn invalidate(&mut self) {
        self.checked = None;
    }
}
