//! Loading a record from one or more files and combining components.

use std::path::Path;

use super::at2_reader::read_at2;
use super::component::{Component, Direction};
use super::error::GroundMotionError;
use super::ground_motion::GroundMotion;
use super::jma_csv_reader::read_jma_csv;
use super::knet_reader::read_knet;
use super::plain_csv_reader::read_plain_csv;
use super::record_format::{RecordFormat, detect_format};
use super::text::read_text;

/// Relative tolerance for two files' sampling intervals to count as equal.
const DT_TOLERANCE: f64 = 1e-9;
/// Two horizontal components must be orthogonal to within this |cos| (0.06°).
const ORTHOGONALITY_TOLERANCE: f64 = 1e-3;

/// Loads a record in geographic axes (east, north, up), m/s² (MODEL.md §5).
///
/// A JMA CSV or plain CSV file holds all three components and must come
/// alone. K-NET/KiK-net and AT2 files hold one component each, oriented by
/// their own header (K-NET `Dir.`; AT2 azimuth, where `180` means positive
/// values point south and add to −north, `270` to −east, and a general
/// azimuth α contributes `a·(sin α, cos α)` to (east, north)). Two files
/// claiming the same axis (or two non-orthogonal horizontals), or files with
/// different sampling intervals, are errors naming both files. A missing
/// component is still (an empty axis). Components keep their own lengths:
/// nothing is zero-padded, and after a component ends its axis is still.
///
/// With `format` `None` each file's format is detected by [`detect_format`].
pub fn load_record(
    paths: &[impl AsRef<Path>],
    format: Option<RecordFormat>,
) -> Result<GroundMotion, GroundMotionError> {
    let listed = || {
        paths
            .iter()
            .map(|p| p.as_ref().display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    if paths.is_empty() {
        return Err(GroundMotionError::WrongFileCount {
            what: "no record file given".to_owned(),
            files: String::new(),
        });
    }
    let mut components = Vec::with_capacity(paths.len());
    for path in paths {
        let path = path.as_ref();
        let text = read_text(path)?;
        let file_format =
            format
                .or_else(|| detect_format(path, &text))
                .ok_or_else(|| GroundMotionError::UnknownFormat {
                    path: path.to_path_buf(),
                })?;
        if file_format.is_three_component() {
            if paths.len() != 1 {
                return Err(GroundMotionError::WrongFileCount {
                    what: format!(
                        "a {} file holds all three components and must be given alone, got {} files",
                        file_format.name(),
                        paths.len()
                    ),
                    files: listed(),
                });
            }
            return match file_format {
                RecordFormat::JmaCsv => read_jma_csv(&text, path),
                _ => read_plain_csv(&text, path),
            };
        }
        components.push(match file_format {
            RecordFormat::Knet => read_knet(&text, path)?,
            _ => read_at2(&text, path)?,
        });
    }
    combine(&components)
}

/// Puts single components onto east, north, up.
fn combine(components: &[Component]) -> Result<GroundMotion, GroundMotionError> {
    let Some(first) = components.first() else {
        return Err(GroundMotionError::WrongFileCount {
            what: "no record file given".to_owned(),
            files: String::new(),
        });
    };
    for (index, c) in components.iter().enumerate() {
        if ((c.dt_secs - first.dt_secs) / first.dt_secs).abs() > DT_TOLERANCE {
            return Err(GroundMotionError::MismatchedDt {
                first_dt_secs: first.dt_secs,
                first: first.path.clone(),
                second_dt_secs: c.dt_secs,
                second: c.path.clone(),
            });
        }
        for earlier in &components[..index] {
            if conflict(earlier.direction, c.direction) {
                return Err(GroundMotionError::DuplicateAxis {
                    axis: c.direction.axis_name(),
                    first: earlier.path.clone(),
                    second: c.path.clone(),
                });
            }
        }
    }

    let mut axes: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for c in components {
        let weights = match c.direction {
            Direction::Horizontal { azimuth_deg } => {
                let (east, north) = Direction::east_north(azimuth_deg);
                [east, north, 0.0]
            }
            Direction::Vertical { up_sign } => [0.0, 0.0, up_sign],
        };
        for (axis, weight) in axes.iter_mut().zip(weights) {
            if weight == 0.0 {
                continue;
            }
            if axis.len() < c.samples_m_s2.len() {
                axis.resize(c.samples_m_s2.len(), 0.0);
            }
            for (a, s) in axis.iter_mut().zip(&c.samples_m_s2) {
                *a += weight * s;
            }
        }
    }
    let source = components
        .iter()
        .map(|c| format!("{} ({})", c.path.display(), c.label))
        .collect::<Vec<_>>()
        .join(", ");
    Ok(GroundMotion {
        dt_secs: first.dt_secs,
        components_m_s2: axes,
        source,
    })
}

/// Whether two components cannot both be kept: two verticals, or two
/// horizontals that are not orthogonal (they would claim the same axis).
fn conflict(a: Direction, b: Direction) -> bool {
    match (a, b) {
        (Direction::Vertical { .. }, Direction::Vertical { .. }) => true,
        (Direction::Horizontal { azimuth_deg: x }, Direction::Horizontal { azimuth_deg: y }) => {
            (x - y).to_radians().cos().abs() > ORTHOGONALITY_TOLERANCE
        }
        _ => false,
    }
}
