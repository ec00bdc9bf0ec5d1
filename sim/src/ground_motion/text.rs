//! Text helpers shared by the readers: lenient decoding, numbered lines,
//! sample parsing with the errors of MODEL.md §5's readers.

use std::path::Path;

use super::error::GroundMotionError;

/// Reads a file as text, leniently.
///
/// JMA CSV files are Shift_JIS and K-NET memo lines may be too. The readers
/// only need ASCII fields, so invalid UTF-8 becomes U+FFFD instead of an
/// error. Lossy decoding never swallows an ASCII byte (UTF-8 continuation
/// bytes are all ≥ 0x80), so commas, digits and newlines survive, and so do
/// line numbers. A UTF-8 byte-order mark is dropped. A file holding only
/// whitespace is [`GroundMotionError::Empty`].
pub(crate) fn read_text(path: &Path) -> Result<String, GroundMotionError> {
    let bytes = std::fs::read(path).map_err(|source| GroundMotionError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let text = decode_lenient(&bytes);
    if text.trim().is_empty() {
        return Err(GroundMotionError::Empty {
            path: path.to_path_buf(),
        });
    }
    Ok(text)
}

/// Lossy UTF-8 decoding without a byte-order mark.
pub(crate) fn decode_lenient(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(bytes);
    text.strip_prefix('\u{feff}').unwrap_or(&text).to_owned()
}

/// The lines of `text` with their 1-based numbers (`\r\n` endings handled).
pub(crate) fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines().enumerate().map(|(i, line)| (i + 1, line))
}

/// Parses one sample; a token that is not a number, or is NaN or infinite
/// (including an overflow such as `1e999`), is an error naming the line.
pub(crate) fn parse_sample(token: &str, line: usize, path: &Path) -> Result<f64, GroundMotionError> {
    let value: f64 = token.trim().parse().map_err(|_| GroundMotionError::NonNumeric {
        line,
        token: token.trim().to_owned(),
        path: path.to_path_buf(),
    })?;
    if !value.is_finite() {
        return Err(GroundMotionError::NonFinite {
            line,
            token: token.trim().to_owned(),
            path: path.to_path_buf(),
        });
    }
    Ok(value)
}

/// Parses a sampling rate such as `100Hz` or `200 Hz`; it must be positive and finite.
pub(crate) fn parse_rate_hz(value: &str, line: usize, path: &Path) -> Result<f64, GroundMotionError> {
    let trimmed = value.trim();
    let number = trimmed
        .strip_suffix("Hz")
        .or_else(|| trimmed.strip_suffix("HZ"))
        .or_else(|| trimmed.strip_suffix("hz"))
        .unwrap_or(trimmed)
        .trim();
    match number.parse::<f64>() {
        Ok(rate) if rate.is_finite() && rate > 0.0 => Ok(rate),
        _ => Err(bad_header(line, "sampling rate", value, path)),
    }
}

/// A [`GroundMotionError::BadHeader`].
pub(crate) fn bad_header(line: usize, field: &str, value: &str, path: &Path) -> GroundMotionError {
    GroundMotionError::BadHeader {
        line,
        field: field.to_owned(),
        value: value.trim().to_owned(),
        path: path.to_path_buf(),
    }
}

/// A [`GroundMotionError::MissingHeader`].
pub(crate) fn missing_header(name: &str, path: &Path) -> GroundMotionError {
    GroundMotionError::MissingHeader {
        name: name.to_owned(),
        path: path.to_path_buf(),
    }
}
