//! K-NET and KiK-net ASCII records (NIED), one component per file (MODEL.md §5).
//!
//! Layout: 17 header lines, `Name   value`, then integer counts, 8 per line.
//! `Sampling Freq(Hz) 100Hz` (200 Hz also exists); `Scale Factor
//! 7845(gal)/8223790` converts counts to gal as counts × 7845 / 8223790;
//! `Dir.` is `N-S`, `E-W` or `U-D` (K-NET) or `1`-`6` (KiK-net: 1-3 the
//! borehole N-S, E-W, U-D sensors, 4-6 the surface ones). The counts carry
//! the logger's offset: removing the mean of the whole record makes the peak
//! equal the header's `Max. Acc.`, which is what NIED's own processing does.

use std::path::Path;

use super::component::{Component, Direction};
use super::error::GroundMotionError;
use super::text::{bad_header, missing_header, numbered_lines, parse_rate_hz, parse_sample};

/// The header lines, in file order.
const HEADER_NAMES: [&str; 17] = [
    "Origin Time",
    "Lat.",
    "Long.",
    "Depth. (km)",
    "Mag.",
    "Station Code",
    "Station Lat.",
    "Station Long.",
    "Station Height(m)",
    "Record Time",
    "Sampling Freq(Hz)",
    "Duration Time(s)",
    "Dir.",
    "Scale Factor",
    "Max. Acc. (gal)",
    "Last Correction",
    "Memo.",
];
/// Values per data line, as NIED writes them.
const VALUES_PER_LINE: usize = 8;
/// m/s² per gal.
const M_S2_PER_GAL: f64 = 0.01;

/// Reads one K-NET/KiK-net component.
pub(crate) fn read_knet(text: &str, path: &Path) -> Result<Component, GroundMotionError> {
    let lines: Vec<(usize, &str)> = numbered_lines(text).collect();
    let header = |name: &str| -> Result<(usize, &str), GroundMotionError> {
        lines
            .iter()
            .take(HEADER_NAMES.len())
            .find_map(|&(n, line)| line.strip_prefix(name).map(|rest| (n, rest.trim())))
            .ok_or_else(|| missing_header(name, path))
    };
    // Every header line must be there, by name, even those we do not use:
    // their absence means the file is not what it claims to be.
    for name in HEADER_NAMES {
        header(name)?;
    }
    let (rate_line, rate_text) = header("Sampling Freq(Hz)")?;
    let rate_hz = parse_rate_hz(rate_text, rate_line, path)?;
    let (dir_line, dir_text) = header("Dir.")?;
    let (direction, dir_label) = parse_direction(dir_text, dir_line, path)?;
    let (scale_line, scale_text) = header("Scale Factor")?;
    let gal_per_count = parse_scale_factor(scale_text, scale_line, path)?;
    let (duration_line, duration_text) = header("Duration Time(s)")?;
    let duration_secs = match duration_text.parse::<f64>() {
        Ok(d) if d.is_finite() && d >= 0.0 => d,
        _ => return Err(bad_header(duration_line, "duration", duration_text, path)),
    };

    let data: Vec<(usize, &str)> = lines
        .iter()
        .skip(HEADER_NAMES.len())
        .copied()
        .filter(|(_, line)| !line.trim().is_empty())
        .collect();
    let mut counts = Vec::with_capacity(data.len() * VALUES_PER_LINE);
    for (index, &(line_no, line)) in data.iter().enumerate() {
        let before = counts.len();
        for token in line.split_whitespace() {
            counts.push(parse_sample(token, line_no, path)?);
        }
        let found = counts.len() - before;
        // Only the last line may be short; a short line inside the data means
        // lost samples, which would shift everything after it in time.
        if found < VALUES_PER_LINE && index + 1 < data.len() {
            return Err(GroundMotionError::TooFewValues {
                line: line_no,
                expected: VALUES_PER_LINE,
                found,
                path: path.to_path_buf(),
            });
        }
    }
    if counts.is_empty() {
        return Err(GroundMotionError::NoSamples {
            path: path.to_path_buf(),
        });
    }
    // `Duration Time(s)` is whole seconds; allow one second of slack so that
    // a record whose length is not a whole number of seconds still reads, but
    // a truncated file does not.
    let expected = (duration_secs * rate_hz).round();
    if (counts.len() as f64 - expected).abs() > rate_hz {
        return Err(GroundMotionError::CountMismatch {
            expected: expected as usize,
            found: counts.len(),
            path: path.to_path_buf(),
        });
    }

    let mean_gal = counts.iter().sum::<f64>() / counts.len() as f64 * gal_per_count;
    let samples_m_s2 = counts
        .iter()
        .map(|&c| (c * gal_per_count - mean_gal) * M_S2_PER_GAL)
        .collect();
    Ok(Component {
        direction,
        dt_secs: 1.0 / rate_hz,
        samples_m_s2,
        path: path.to_path_buf(),
        label: format!("K-NET/KiK-net {dir_label}"),
    })
}

/// `7845(gal)/8223790` → gal per count.
fn parse_scale_factor(value: &str, line: usize, path: &Path) -> Result<f64, GroundMotionError> {
    let bad = || bad_header(line, "scale factor", value, path);
    let (numerator, denominator) = value.split_once('/').ok_or_else(bad)?;
    let numerator = numerator.trim().trim_end_matches("(gal)").trim();
    let numerator: f64 = numerator.parse().map_err(|_| bad())?;
    let denominator: f64 = denominator.trim().parse().map_err(|_| bad())?;
    let gal_per_count = numerator / denominator;
    if gal_per_count.is_finite() && gal_per_count != 0.0 {
        Ok(gal_per_count)
    } else {
        Err(bad())
    }
}

/// `N-S`/`E-W`/`U-D`, or KiK-net `1`-`6`, to a direction and a label.
fn parse_direction(value: &str, line: usize, path: &Path) -> Result<(Direction, String), GroundMotionError> {
    let key: String = value
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '-')
        .collect::<String>()
        .to_ascii_uppercase();
    let north = Direction::Horizontal { azimuth_deg: 0.0 };
    let east = Direction::Horizontal { azimuth_deg: 90.0 };
    let up = Direction::Vertical { up_sign: 1.0 };
    let (direction, label) = match key.as_str() {
        "NS" => (north, "N-S"),
        "EW" => (east, "E-W"),
        "UD" => (up, "U-D"),
        "1" => (north, "borehole N-S (Dir. 1)"),
        "2" => (east, "borehole E-W (Dir. 2)"),
        "3" => (up, "borehole U-D (Dir. 3)"),
        "4" => (north, "surface N-S (Dir. 4)"),
        "5" => (east, "surface E-W (Dir. 5)"),
        "6" => (up, "surface U-D (Dir. 6)"),
        _ => return Err(bad_header(line, "direction", value, path)),
    };
    Ok((direction, label.to_owned()))
}
