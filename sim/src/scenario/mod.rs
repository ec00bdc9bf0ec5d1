//! Scenario and layout files: the schema, parsing with field paths, and the checks `quakesway check` runs.

pub mod bench_workloads;
mod document;
mod error;
mod ground_motion_spec;
mod issue;
mod layout;
mod operator_spec;
mod resolved_scenario;
mod scenario_spec;
mod validate;

pub use document::{DocumentFormat, DocumentKind, parse_document, read_text, write_document};
pub use error::ScenarioError;
pub use ground_motion_spec::{GroundMotionSource, GroundMotionSpec, Scaling};
pub use issue::{Issue, Issues};
pub use layout::{Door, Furniture, FurnitureKind, Layout, Wall};
pub use operator_spec::OperatorSpec;
pub use resolved_scenario::{MIN_STEPS_PER_CONTACT, ResolvedOperator, ResolvedScenario, check_scenario};
pub use scenario_spec::{LayoutSource, Scenario};
pub use validate::{validate_body, validate_contact, validate_layout};
