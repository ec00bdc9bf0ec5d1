use std::path::Path;

use serde::Serialize;
use serde::de::DeserializeOwned;

use super::{Layout, Scenario, ScenarioError};

/// The text formats scenarios and layouts are written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DocumentFormat {
    /// RON, with comments: the shipped format.
    Ron,
    /// JSON.
    Json,
}

impl DocumentFormat {
    /// JSON for `.json` files, RON otherwise.
    pub fn of_path(path: &Path) -> Self {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("json") => Self::Json,
            _ => Self::Ron,
        }
    }
}

/// Which kind of document a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DocumentKind {
    /// A [`Scenario`].
    Scenario,
    /// A [`Layout`].
    Layout,
}

impl DocumentKind {
    /// Tells a layout from a scenario: by the RON struct name (`Layout(…)`),
    /// or for unnamed RON and JSON by a layout's required `floor_size_m`
    /// field at the top level.
    pub fn detect(text: &str, format: DocumentFormat) -> Self {
        match format {
            DocumentFormat::Ron => {
                let body = strip_ron_comments(text);
                let head = body.trim_start();
                if head.starts_with("Layout") {
                    Self::Layout
                } else if head.starts_with("Scenario") {
                    Self::Scenario
                } else if head.contains("floor_size_m") && !head.contains("operators") {
                    Self::Layout
                } else {
                    Self::Scenario
                }
            }
            DocumentFormat::Json => match serde_json::from_str::<serde_json::Value>(text) {
                Ok(serde_json::Value::Object(map)) if map.contains_key("floor_size_m") => Self::Layout,
                _ => Self::Scenario,
            },
        }
    }
}

/// Reads a whole text file.
pub fn read_text(path: &Path) -> Result<String, ScenarioError> {
    std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
        path: path.to_owned(),
        source,
    })
}

/// Parses a document, reporting the failing field's path and position.
pub fn parse_document<T: DeserializeOwned>(
    text: &str,
    format: DocumentFormat,
    path: &Path,
) -> Result<T, ScenarioError> {
    let parse_error = |line: usize, column: usize, field: String, message: String| ScenarioError::Parse {
        path: path.to_owned(),
        line,
        column,
        field,
        message,
    };
    match format {
        DocumentFormat::Ron => {
            let mut de = ron::Deserializer::from_str_with_options(text, &ron_options())
                .map_err(|e| parse_error(e.span.start.line, e.span.start.col, String::new(), e.code.to_string()))?;
            let value: T = match serde_path_to_error::deserialize(&mut de) {
                Ok(value) => value,
                Err(e) => {
                    let field = e.path().to_string();
                    let spanned = de.span_error(e.into_inner());
                    return Err(parse_error(
                        spanned.span.start.line,
                        spanned.span.start.col,
                        field,
                        spanned.code.to_string(),
                    ));
                }
            };
            de.end()
                .map_err(|e| {
                    let spanned = de.span_error(e);
                    parse_error(
                        spanned.span.start.line,
                        spanned.span.start.col,
                        String::new(),
                        format!("{} after the document", spanned.code),
                    )
                })
                .map(|()| value)
        }
        DocumentFormat::Json => {
            let mut de = serde_json::Deserializer::from_str(text);
            let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
                let field = e.path().to_string();
                let inner = e.into_inner();
                parse_error(inner.line(), inner.column(), field, strip_json_position(&inner))
            })?;
            de.end()
                .map_err(|e| parse_error(e.line(), e.column(), String::new(), strip_json_position(&e)))?;
            Ok(value)
        }
    }
}

/// Serialises a document in the given format, the way the editor saves it.
pub fn write_document<T: Serialize>(value: &T, format: DocumentFormat) -> String {
    match format {
        DocumentFormat::Ron => {
            let config = ron::ser::PrettyConfig::new()
                .struct_names(true)
                .indentor("    ".to_owned())
                .separate_tuple_members(false)
                .enumerate_arrays(false);
            // Serialising plain data with finite floats cannot fail.
            let mut text = ron::Options::default()
                .to_string_pretty(value, config)
                .unwrap_or_default();
            text.push('\n');
            text
        }
        DocumentFormat::Json => {
            let mut text = serde_json::to_string_pretty(value).unwrap_or_default();
            text.push('\n');
            text
        }
    }
}

fn ron_options() -> ron::Options {
    // A body's planes are read into patches of optional fields; files (and
    // `write_document`) give them as plain numbers, `step_out_m: 0.6`.
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

/// serde_json appends " at line L column C"; we report the position ourselves.
fn strip_json_position(e: &serde_json::Error) -> String {
    let text = e.to_string();
    match text.rfind(" at line ") {
        Some(i) => text[..i].to_owned(),
        None => text,
    }
}

fn strip_ron_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("//") {
            rest = after.split_once('\n').map_or("", |(_, r)| r);
        } else if let Some(after) = rest.strip_prefix("/*") {
            rest = after.split_once("*/").map_or("", |(_, r)| r);
        } else {
            let mut chars = rest.chars();
            if let Some(c) = chars.next() {
                out.push(c);
            }
            rest = chars.as_str();
        }
    }
    out
}

impl Scenario {
    /// Reads and parses a scenario file (RON, or JSON for `.json`). This
    /// checks the syntax and field names only; [`super::ResolvedScenario`]
    /// checks the physics.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = read_text(path)?;
        parse_document(&text, DocumentFormat::of_path(path), path)
    }
}

impl Layout {
    /// Reads and parses a layout file (RON, or JSON for `.json`).
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = read_text(path)?;
        parse_document(&text, DocumentFormat::of_path(path), path)
    }
}
