use quakesway_sim::ground_motion::{DEFAULT_SEED, SyntheticPreset};
use quakesway_sim::scenario::{Door, GroundMotionSpec, Layout, LayoutSource, Scenario};

use crate::editor::document::Document;

/// File → New: a 10 m × 8 m room with four walls and a door, no operators
/// yet, and the tohoku-like record's first 62 s (the span the paper's cases use).
pub fn new_document() -> Document {
    let mut layout = Layout::open_floor([10.0, 8.0]);
    layout.name = "room".to_owned();
    let (x0, y0, x1, y1) = (0.2, 0.2, 9.8, 7.8);
    layout.enclose(
        [x0, y0],
        [x1, y1],
        ["south wall", "east wall", "north wall", "west wall"],
    );
    layout.doors.push(Door {
        name: "door".to_owned(),
        centre_m: [2.0, y0],
        width_m: 1.0,
    });
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([0.0, 0.0])),
        Vec::new(),
        GroundMotionSpec::synthetic(SyntheticPreset::TohokuLike, DEFAULT_SEED, Some([0.0, 62.0])),
    );
    scenario.name = "untitled".to_owned();
    Document::new(scenario, layout)
}
