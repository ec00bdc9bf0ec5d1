use serde::{Deserialize, Serialize};

/// One selectable thing in the document, by its index in the layout or the
/// scenario's operator list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum ItemId {
    /// `layout.walls[i]`.
    Wall(usize),
    /// `layout.furniture[i]`.
    Furniture(usize),
    /// `layout.doors[i]`.
    Door(usize),
    /// `scenario.operators[i]`.
    Operator(usize),
}

impl ItemId {
    /// The item a checker's field path points at, e.g. `operators[2].start_m`
    /// or `layout.furniture[0].size_m[1]`.
    pub fn from_field_path(field: &str) -> Option<Self> {
        let field = field.strip_prefix("layout.").unwrap_or(field);
        let (head, rest) = field.split_once('[')?;
        let index: usize = rest.split_once(']')?.0.parse().ok()?;
        match head {
            "walls" => Some(Self::Wall(index)),
            "furniture" => Some(Self::Furniture(index)),
            "doors" => Some(Self::Door(index)),
            "operators" => Some(Self::Operator(index)),
            _ => None,
        }
    }

    /// Whether the item belongs to the layout (rather than the scenario).
    pub fn is_layout_item(self) -> bool {
        !matches!(self, Self::Operator(_))
    }
}

#[cfg(test)]
mod tests {
    use super::ItemId;

    #[test]
    fn field_paths_name_their_items() {
        assert_eq!(
            ItemId::from_field_path("operators[2].start_m"),
            Some(ItemId::Operator(2))
        );
        assert_eq!(
            ItemId::from_field_path("layout.furniture[10].size_m[1]"),
            Some(ItemId::Furniture(10))
        );
        assert_eq!(ItemId::from_field_path("doors[0].centre_m"), Some(ItemId::Door(0)));
        assert_eq!(ItemId::from_field_path("dt_secs"), None);
    }
}
