//! The plan view: camera, tools, hit testing, drags and the painting of the room, operators, runs, a study's risk map and issues.

mod hit_test;
mod label_placer;
mod paint_grid;
mod paint_layout;
mod paint_marks;
mod paint_operators;
mod paint_risk_map;
mod paint_text;
mod placement_preview;
mod plan_camera;
mod plan_drag;
mod plan_labels;
mod plan_style;
mod plan_view;
mod tool;

pub use hit_test::{Handle, Hit, closest_on_segment, distance_to_segment, handles, hit_test, items_in_box};
pub use label_placer::LabelPlacer;
pub use placement_preview::PlacementPreview;
pub use plan_camera::PlanCamera;
pub use plan_drag::{DragKind, PlanDrag};
pub use plan_style::PlanStyle;
pub use plan_view::plan_view_ui;
pub use tool::Tool;
