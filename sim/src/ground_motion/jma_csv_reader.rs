//! JMA strong-motion CSV records (気象庁 強震波形), all three components in
//! one file (MODEL.md §5).
//!
//! Layout, as JMA publishes it:
//!
//! ```text
//! SITE CODE= 3A0
//! LAT.= 38.5410
//! LON.= 141.1660
//! SAMPLING RATE= 100Hz
//! UNIT = gal
//! INITIAL TIME = 2011 03 11 14 46 20
//! NS,EW,UD
//!   -0.012,  0.004, -0.007
//! ```
//!
//! The file is Shift_JIS and a header line may hold Japanese text; only the
//! ASCII fields are used, so it is decoded leniently. Header keys are matched
//! by name (case and spacing around `=` do not matter); other header lines
//! are ignored. The column line may list NS, EW and UD in any order. JMA's
//! samples are already offset-corrected, so nothing is removed.

use std::collections::HashMap;
use std::path::Path;

use super::error::GroundMotionError;
use super::ground_motion::GroundMotion;
use super::text::{bad_header, missing_header, numbered_lines, parse_rate_hz, parse_sample};

/// Header keys the format requires, as written in the file.
const REQUIRED: [&str; 6] = ["SITE CODE", "LAT.", "LON.", "SAMPLING RATE", "UNIT", "INITIAL TIME"];

/// Reads a JMA CSV record into east, north, up.
pub(crate) fn read_jma_csv(text: &str, path: &Path) -> Result<GroundMotion, GroundMotionError> {
    let mut headers: HashMap<String, (usize, String)> = HashMap::new();
    let mut lines = numbered_lines(text);
    // Axis index (0 east, 1 north, 2 up) of each CSV column.
    let mut columns: Option<[usize; 3]> = None;
    for (line_no, line) in lines.by_ref() {
        if let Some(order) = column_order(line) {
            columns = Some(order);
            break;
        }
        if let Some((key, value)) = line.split_once('=') {
            let key = key
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
                .to_ascii_uppercase();
            headers.insert(key, (line_no, value.trim().to_owned()));
        }
    }
    for name in REQUIRED {
        if !headers.contains_key(name) {
            return Err(missing_header(&format!("{name}="), path));
        }
    }
    let columns = columns.ok_or_else(|| missing_header("NS,EW,UD", path))?;
    let header = |name: &str| headers.get(name).map(|(n, v)| (*n, v.as_str())).unwrap_or((0, ""));
    let (rate_line, rate_text) = header("SAMPLING RATE");
    let rate_hz = parse_rate_hz(rate_text, rate_line, path)?;
    let (unit_line, unit_text) = header("UNIT");
    let m_s2_per_unit = match unit_text.to_ascii_lowercase().replace(' ', "").as_str() {
        "gal" | "cm/s2" | "cm/s/s" | "cm/s^2" => 0.01,
        "m/s2" | "m/s/s" | "m/s^2" => 1.0,
        _ => {
            return Err(bad_header(unit_line, "unit (expected gal)", unit_text, path));
        }
    };

    let mut components: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for (line_no, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let mut fields: Vec<&str> = line.split(',').map(str::trim).collect();
        // A trailing comma leaves an empty last field; it is not a value.
        while fields.last().is_some_and(|f| f.is_empty()) {
            fields.pop();
        }
        if fields.len() < 3 {
            return Err(GroundMotionError::TooFewValues {
                line: line_no,
                expected: 3,
                found: fields.len(),
                path: path.to_path_buf(),
            });
        }
        for (column, field) in fields.iter().take(3).enumerate() {
            let value = parse_sample(field, line_no, path)? * m_s2_per_unit;
            components[columns[column]].push(value);
        }
    }
    if components[0].is_empty() {
        return Err(GroundMotionError::NoSamples {
            path: path.to_path_buf(),
        });
    }
    Ok(GroundMotion {
        dt_secs: 1.0 / rate_hz,
        components_m_s2: components,
        source: format!("JMA CSV {}", path.display()),
    })
}

/// If `line` is the column line (NS, EW, UD in some order), the axis of each column.
fn column_order(line: &str) -> Option<[usize; 3]> {
    let names: Vec<String> = line
        .split(',')
        .map(|f| f.trim().to_ascii_uppercase())
        .filter(|f| !f.is_empty())
        .collect();
    if names.len() != 3 {
        return None;
    }
    let mut order = [0; 3];
    let mut seen = [false; 3];
    for (column, name) in names.iter().enumerate() {
        let axis = match name.as_str() {
            "EW" => 0,
            "NS" => 1,
            "UD" => 2,
            _ => return None,
        };
        if seen[axis] {
            return None;
        }
        seen[axis] = true;
        order[column] = axis;
    }
    Some(order)
}
