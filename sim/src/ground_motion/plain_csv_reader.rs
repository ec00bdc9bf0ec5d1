//! The plain CSV record format: the simplest way to bring any record in.
//!
//! Format ([`super::RecordFormat::Csv`]):
//!
//! ```text
//! # comment lines and blank lines are ignored anywhere
//! t_s,ax_gal,ay_gal,az_gal
//! 0.00, 1.2, -0.4, 0.1
//! 0.01, 1.5, -0.2, 0.0
//! ```
//!
//! - The header names the four columns `t_s`, `ax_<unit>`, `ay_<unit>`,
//!   `az_<unit>`; `<unit>` is `gal` (also `cm_s2`), `g` (9.80665 m/s²) or
//!   `m_s2`, and may differ per column. Case and spaces around fields do not
//!   matter.
//! - x = east, y = north, z = up (geographic axes, as every loaded record;
//!   rotate onto the floor afterwards).
//! - Time in seconds may start anywhere; the record is re-origined to its
//!   first row. Steps must be uniform: each step may differ from the first by
//!   at most 1e-6 of it, otherwise the line is reported. Print times with
//!   enough digits.

use std::path::Path;

use super::error::GroundMotionError;
use super::ground_motion::GroundMotion;
use super::text::{bad_header, missing_header, numbered_lines, parse_sample};

/// The header as documented, for error messages.
const HEADER: &str = "t_s,ax_<unit>,ay_<unit>,az_<unit>";
/// Allowed relative deviation of a step from the first one.
const STEP_TOLERANCE: f64 = 1e-6;

/// Reads a plain CSV record.
pub(crate) fn read_plain_csv(text: &str, path: &Path) -> Result<GroundMotion, GroundMotionError> {
    let mut lines = numbered_lines(text).filter(|(_, line)| {
        let trimmed = line.trim();
        !trimmed.is_empty() && !trimmed.starts_with('#')
    });
    let (header_line, header) = lines.next().ok_or_else(|| missing_header(HEADER, path))?;
    let factors = parse_header(header, header_line, path)?;

    let mut components: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    let mut t_first = 0.0;
    let mut t_previous = 0.0;
    let mut step = 0.0;
    let mut rows = 0usize;
    for (line_no, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() < 4 {
            return Err(GroundMotionError::TooFewValues {
                line: line_no,
                expected: 4,
                found: fields.len(),
                path: path.to_path_buf(),
            });
        }
        let t = parse_sample(fields[0], line_no, path)?;
        match rows {
            0 => t_first = t,
            1 => {
                step = t - t_first;
                if step <= 0.0 {
                    return Err(bad_header(line_no, "time step (time must increase)", fields[0], path));
                }
            }
            _ => {
                let this_step = t - t_previous;
                if (this_step - step).abs() > STEP_TOLERANCE * step {
                    return Err(GroundMotionError::NonUniformStep {
                        line: line_no,
                        expected_secs: step,
                        found_secs: this_step,
                        path: path.to_path_buf(),
                    });
                }
            }
        }
        t_previous = t;
        for axis in 0..3 {
            components[axis].push(parse_sample(fields[axis + 1], line_no, path)? * factors[axis]);
        }
        rows += 1;
    }
    if rows < 2 {
        return Err(GroundMotionError::NotEnoughSamples {
            found: rows,
            needed: 2,
            path: path.to_path_buf(),
        });
    }
    Ok(GroundMotion {
        dt_secs: step,
        components_m_s2: components,
        source: format!("CSV {}", path.display()),
    })
}

/// `t_s,ax_gal,ay_gal,az_gal` → m/s² per unit of each acceleration column.
fn parse_header(header: &str, line: usize, path: &Path) -> Result<[f64; 3], GroundMotionError> {
    let bad = || bad_header(line, &format!("header (expected {HEADER})"), header, path);
    let fields: Vec<String> = header
        .split(',')
        .map(|f| f.trim().to_ascii_lowercase().replace(' ', ""))
        .collect();
    if fields.len() != 4 || fields[0] != "t_s" {
        return Err(bad());
    }
    let mut factors = [0.0; 3];
    for (axis, prefix) in ["ax_", "ay_", "az_"].iter().enumerate() {
        let unit = fields[axis + 1].strip_prefix(prefix).ok_or_else(bad)?;
        factors[axis] = match unit {
            "gal" | "cm_s2" => 0.01,
            "g" => 9.80665,
            "m_s2" => 1.0,
            _ => return Err(bad()),
        };
    }
    Ok(factors)
}
