//! PEER NGA `.AT2` records, one component per file, in units of g (MODEL.md §5).
//!
//! Layout: line 1 `PEER NGA STRONG MOTION DATABASE RECORD`; line 2 event,
//! date, station and, after the last comma, the component's orientation (an
//! azimuth in degrees clockwise from north such as `180`, or `UP`); line 3
//! `ACCELERATION TIME SERIES IN UNITS OF G`; line 4 `NPTS=   5372, DT=   .0100
//! SEC` (the older `5372    0.0100    NPTS, DT` is read too); then the samples,
//! whitespace-separated. The number of samples must equal NPTS.

use std::path::Path;

use super::component::{Component, Direction};
use super::error::GroundMotionError;
use super::text::{bad_header, missing_header, numbered_lines, parse_sample};

/// Standard gravity, m/s² per g.
const G_M_S2: f64 = 9.80665;
/// Header lines before the samples.
const HEADER_LINES: usize = 4;

/// Reads one AT2 component.
pub(crate) fn read_at2(text: &str, path: &Path) -> Result<Component, GroundMotionError> {
    let lines: Vec<(usize, &str)> = numbered_lines(text).collect();
    let header_line = |index: usize, name: &str| lines.get(index).copied().ok_or_else(|| missing_header(name, path));
    let (title_line, title) = header_line(0, "PEER NGA STRONG MOTION DATABASE RECORD")?;
    if !title.to_ascii_uppercase().contains("PEER") {
        return Err(bad_header(title_line, "AT2 title (expected PEER ...)", title, path));
    }
    let (dir_line, description) = header_line(1, "event, station, component")?;
    let (direction, label) = parse_orientation(description, dir_line, path)?;
    let (units_line, units) = header_line(2, "ACCELERATION TIME SERIES IN UNITS OF G")?;
    if !units.to_ascii_uppercase().contains("UNITS OF G") {
        return Err(bad_header(units_line, "units (expected UNITS OF G)", units, path));
    }
    let (count_line, count_text) = header_line(3, "NPTS=, DT=")?;
    let (npts, dt_secs) = parse_npts_dt(count_text, count_line, path)?;

    let mut samples_m_s2 = Vec::with_capacity(npts.min(50_000_000));
    for &(line_no, line) in lines.iter().skip(HEADER_LINES) {
        for token in line.split_whitespace() {
            samples_m_s2.push(parse_sample(token, line_no, path)? * G_M_S2);
        }
    }
    if samples_m_s2.is_empty() {
        return Err(GroundMotionError::NoSamples {
            path: path.to_path_buf(),
        });
    }
    if samples_m_s2.len() != npts {
        return Err(GroundMotionError::CountMismatch {
            expected: npts,
            found: samples_m_s2.len(),
            path: path.to_path_buf(),
        });
    }
    Ok(Component {
        direction,
        dt_secs,
        samples_m_s2,
        path: path.to_path_buf(),
        label: format!("PEER AT2 {label}"),
    })
}

/// The orientation after the last comma of line 2: an azimuth, or a vertical keyword.
fn parse_orientation(description: &str, line: usize, path: &Path) -> Result<(Direction, String), GroundMotionError> {
    let field = description.rsplit(',').next().unwrap_or(description).trim();
    // Some files put more words in the last field; the orientation is its last word.
    let word = field.split_whitespace().last().unwrap_or(field);
    let key = word.to_ascii_uppercase();
    let direction = match key.as_str() {
        "UP" | "UD" | "U-D" | "V" | "VER" | "VERT" | "Z" => Direction::Vertical { up_sign: 1.0 },
        "DWN" | "DOWN" => Direction::Vertical { up_sign: -1.0 },
        _ => match key.parse::<f64>() {
            // The azimuth is where positive values point: 180 is south, so the
            // file contributes to −north; 270 to −east.
            Ok(azimuth_deg) if azimuth_deg.is_finite() => Direction::Horizontal { azimuth_deg },
            _ => {
                return Err(bad_header(
                    line,
                    "component orientation (an azimuth or UP, after the last comma)",
                    field,
                    path,
                ));
            }
        },
    };
    Ok((direction, word.to_owned()))
}

/// `NPTS=   5372, DT=   .0100 SEC` or `5372    0.0100    NPTS, DT`.
fn parse_npts_dt(text: &str, line: usize, path: &Path) -> Result<(usize, f64), GroundMotionError> {
    let upper = text.to_ascii_uppercase();
    let (npts_text, dt_text) = if upper.contains("NPTS=") || upper.contains("NPTS =") {
        (value_after(&upper, "NPTS"), value_after(&upper, "DT"))
    } else if upper.contains("NPTS") {
        let mut words = upper.split_whitespace();
        (words.next(), words.next())
    } else {
        return Err(missing_header("NPTS=, DT=", path));
    };
    let npts = npts_text
        .and_then(|t| t.parse::<usize>().ok())
        .ok_or_else(|| bad_header(line, "NPTS", text, path))?;
    let dt_secs = dt_text
        .and_then(|t| t.parse::<f64>().ok())
        .filter(|dt| dt.is_finite() && *dt > 0.0)
        .ok_or_else(|| bad_header(line, "DT", text, path))?;
    Ok((npts, dt_secs))
}

/// The number after `key` and its `=` in `text`, e.g. `NPTS=   5372,` → `5372`.
fn value_after<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    let start = text.find(key)? + key.len();
    let rest = text[start..].trim_start().strip_prefix('=')?.trim_start();
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'E')))
        .unwrap_or(rest.len());
    Some(&rest[..end])
}
