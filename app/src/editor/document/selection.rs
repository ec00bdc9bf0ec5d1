use std::collections::BTreeSet;

use super::ItemId;

/// The selected items: runtime state, never saved.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    items: BTreeSet<ItemId>,
}

impl Selection {
    /// Exactly `item`.
    pub fn only(item: ItemId) -> Self {
        Self {
            items: BTreeSet::from([item]),
        }
    }

    /// Selects exactly `item`.
    pub fn set(&mut self, item: ItemId) {
        self.items.clear();
        self.items.insert(item);
    }

    /// Adds `item` if absent, removes it if present (shift- or ctrl-click).
    pub fn toggle(&mut self, item: ItemId) {
        if !self.items.remove(&item) {
            self.items.insert(item);
        }
    }

    /// Adds `item`.
    pub fn add(&mut self, item: ItemId) {
        self.items.insert(item);
    }

    /// Selects nothing.
    pub fn clear(&mut self) {
        self.items.clear();
    }

    /// Whether `item` is selected.
    pub fn contains(&self, item: ItemId) -> bool {
        self.items.contains(&item)
    }

    /// Whether nothing is selected.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// How many items are selected.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// The selected items in index order.
    pub fn items(&self) -> impl Iterator<Item = ItemId> + '_ {
        self.items.iter().copied()
    }

    /// The one selected item, if exactly one is.
    pub fn single(&self) -> Option<ItemId> {
        if self.items.len() == 1 {
            self.items.first().copied()
        } else {
            None
        }
    }

    /// Drops items that no longer exist (after an undo, say).
    pub fn retain(&mut self, exists: impl Fn(ItemId) -> bool) {
        self.items.retain(|i| exists(*i));
    }
}
