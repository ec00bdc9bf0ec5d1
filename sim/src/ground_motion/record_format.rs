//! The record file formats and how to tell them apart.

use std::path::Path;

use serde::{Deserialize, Serialize};

/// A ground-motion file format (MODEL.md §5).
#[derive(Serialize, Deserialize, schemars::JsonSchema, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RecordFormat {
    /// JMA strong-motion CSV (`SITE CODE=` …, `NS,EW,UD`): three components in one file.
    JmaCsv,
    /// K-NET and KiK-net ASCII (NIED): one component per file.
    Knet,
    /// PEER NGA `.AT2`, in g: one component per file.
    At2,
    /// Plain CSV `t_s,ax_<unit>,ay_<unit>,az_<unit>`: three components in one file.
    Csv,
}

impl RecordFormat {
    /// Whether one file of this format holds all three components.
    pub fn is_three_component(self) -> bool {
        matches!(self, RecordFormat::JmaCsv | RecordFormat::Csv)
    }

    /// Human-readable name.
    pub fn name(self) -> &'static str {
        match self {
            RecordFormat::JmaCsv => "JMA CSV",
            RecordFormat::Knet => "K-NET/KiK-net ASCII",
            RecordFormat::At2 => "PEER AT2",
            RecordFormat::Csv => "plain CSV",
        }
    }
}

/// Tells a record's format from its content first (K-NET's `Origin Time`
/// first line, `PEER` in an AT2's first line, JMA's `SITE CODE=`, the plain
/// CSV's `t_s` header), and from the extension only when the content says
/// nothing (`.AT2`; `.csv`; K-NET `.NS`/`.EW`/`.UD`, KiK-net `.NS1` … `.UD2`).
pub fn detect_format(path: &Path, text: &str) -> Option<RecordFormat> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut meaningful = text
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty() && !line.starts_with('#'));
    let first = text.lines().map(str::trim).find(|line| !line.is_empty()).unwrap_or("");
    if first.starts_with("Origin Time") {
        return Some(RecordFormat::Knet);
    }
    if first.to_ascii_uppercase().contains("PEER") {
        return Some(RecordFormat::At2);
    }
    let head: Vec<&str> = text.lines().take(20).collect();
    if head
        .iter()
        .any(|line| line.trim_start().to_ascii_uppercase().starts_with("SITE CODE"))
    {
        return Some(RecordFormat::JmaCsv);
    }
    if meaningful
        .next()
        .is_some_and(|line| line.to_ascii_lowercase().replace(' ', "").starts_with("t_s,"))
    {
        return Some(RecordFormat::Csv);
    }
    let extension = path.extension()?.to_str()?.to_ascii_uppercase();
    match extension.as_str() {
        "AT2" => Some(RecordFormat::At2),
        "CSV" => Some(RecordFormat::Csv),
        "NS" | "EW" | "UD" | "NS1" | "EW1" | "UD1" | "NS2" | "EW2" | "UD2" => Some(RecordFormat::Knet),
        _ => None,
    }
}
