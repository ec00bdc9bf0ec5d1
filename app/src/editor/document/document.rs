use quakesway_sim::scenario::{Door, Furniture, Layout, LayoutSource, OperatorSpec, Scenario, Wall};

use super::ItemId;

/// What the user edits and saves: the scenario and its room. Nothing here is
/// runtime state; selection, camera, history and runs live elsewhere.
///
/// The room is held apart from `scenario.layout`, which only says where it
/// comes from: for [`LayoutSource::Inline`] the copy inside the scenario is a
/// placeholder, and [`Self::scenario_for_save`] puts the room back in.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    /// The scenario as it will be written.
    pub scenario: Scenario,
    /// The room being edited.
    pub layout: Layout,
}

impl Document {
    /// Splits a parsed scenario and its (loaded or inline) layout into a document.
    pub fn new(mut scenario: Scenario, layout: Layout) -> Self {
        if let LayoutSource::Inline(inline) = &mut scenario.layout {
            // The room lives in `layout`; an empty placeholder keeps one copy only.
            *inline = Layout::open_floor([0.0, 0.0]);
        }
        Self { scenario, layout }
    }

    /// Whether the room is stored in the scenario file itself.
    pub fn layout_is_inline(&self) -> bool {
        matches!(self.scenario.layout, LayoutSource::Inline(_))
    }

    /// The scenario with the room written in, when the room is inline.
    pub fn scenario_for_save(&self) -> Scenario {
        let mut scenario = self.scenario.clone();
        if let LayoutSource::Inline(inline) = &mut scenario.layout {
            *inline = self.layout.clone();
        }
        scenario
    }

    /// The scenario with the room always inline: what a run uses, so that
    /// unsaved edits of the room are simulated too.
    pub fn scenario_for_run(&self) -> Scenario {
        let mut scenario = self.scenario.clone();
        scenario.layout = LayoutSource::Inline(self.layout.clone());
        scenario
    }

    /// Whether `item` exists.
    pub fn contains(&self, item: ItemId) -> bool {
        match item {
            ItemId::Wall(i) => i < self.layout.walls.len(),
            ItemId::Furniture(i) => i < self.layout.furniture.len(),
            ItemId::Door(i) => i < self.layout.doors.len(),
            ItemId::Operator(i) => i < self.scenario.operators.len(),
        }
    }

    /// The display name of an item.
    pub fn item_name(&self, item: ItemId) -> String {
        match item {
            ItemId::Wall(i) => self.layout.wall_name(i),
            ItemId::Furniture(i) => self.layout.furniture_name(i),
            ItemId::Door(i) => match self.layout.doors.get(i) {
                Some(d) if !d.name.is_empty() => d.name.clone(),
                _ => format!("door-{}", i + 1),
            },
            ItemId::Operator(i) => self
                .scenario
                .operators
                .get(i)
                .map(|o| o.name.clone())
                .unwrap_or_default(),
        }
    }

    /// Every item, layout first.
    pub fn all_items(&self) -> Vec<ItemId> {
        let mut items: Vec<ItemId> = (0..self.layout.walls.len()).map(ItemId::Wall).collect();
        items.extend((0..self.layout.furniture.len()).map(ItemId::Furniture));
        items.extend((0..self.layout.doors.len()).map(ItemId::Door));
        items.extend((0..self.scenario.operators.len()).map(ItemId::Operator));
        items
    }

    /// A wall by index.
    pub fn wall_mut(&mut self, i: usize) -> Option<&mut Wall> {
        self.layout.walls.get_mut(i)
    }

    /// A piece of furniture by index.
    pub fn furniture_mut(&mut self, i: usize) -> Option<&mut Furniture> {
        self.layout.furniture.get_mut(i)
    }

    /// A door by index.
    pub fn door_mut(&mut self, i: usize) -> Option<&mut Door> {
        self.layout.doors.get_mut(i)
    }

    /// An operator by index.
    pub fn operator_mut(&mut self, i: usize) -> Option<&mut OperatorSpec> {
        self.scenario.operators.get_mut(i)
    }

    /// A name like `console-7` that no furniture has yet.
    pub fn unique_furniture_name(&self, stem: &str) -> String {
        unique_name(stem, |n| self.layout.furniture.iter().any(|f| f.name == n))
    }

    /// A name like `operator-3` that no operator has yet.
    pub fn unique_operator_name(&self, stem: &str) -> String {
        unique_name(stem, |n| self.scenario.operators.iter().any(|o| o.name == n))
    }

    /// A name like `wall-5` that no wall has yet.
    pub fn unique_wall_name(&self, stem: &str) -> String {
        unique_name(stem, |n| self.layout.walls.iter().any(|w| w.name == n))
    }

    /// A name like `door-2` that no door has yet.
    pub fn unique_door_name(&self, stem: &str) -> String {
        unique_name(stem, |n| self.layout.doors.iter().any(|d| d.name == n))
    }
}

/// `stem-1`, `stem-2`, … : the first one `taken` says is free. A stem that
/// already ends in `-N` counts on from there.
fn unique_name(stem: &str, taken: impl Fn(&str) -> bool) -> String {
    let base = match stem.rsplit_once('-') {
        Some((head, tail)) if !head.is_empty() && tail.chars().all(|c| c.is_ascii_digit()) => head,
        _ => stem,
    };
    (1..)
        .map(|k| format!("{base}-{k}"))
        .find(|n| !taken(n))
        .unwrap_or_else(|| base.to_owned())
}

#[cfg(test)]
mod tests {
    use super::unique_name;

    #[test]
    fn unique_names_count_on() {
        let taken = ["console-1", "console-2"];
        assert_eq!(unique_name("console", |n| taken.contains(&n)), "console-3");
        assert_eq!(unique_name("console-1", |n| taken.contains(&n)), "console-3");
        assert_eq!(unique_name("desk", |n| taken.contains(&n)), "desk-1");
    }
}
