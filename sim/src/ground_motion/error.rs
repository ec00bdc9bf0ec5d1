//! Errors of the ground-motion module.
//!
//! Every message says what is wrong first, then the 1-based line where there
//! is one, and the file path (or the record's provenance) last, so that a user
//! reading a scenario error can fix the file without a debugger.

use std::path::PathBuf;

/// Why a record could not be read, combined, or scaled.
#[derive(Debug, thiserror::Error)]
pub enum GroundMotionError {
    /// The file could not be opened or read.
    #[error("cannot read the file ({source}): {}", path.display())]
    Io {
        /// File that failed.
        path: PathBuf,
        /// Underlying I/O error.
        source: std::io::Error,
    },
    /// The file holds no text at all.
    #[error("empty file: {}", path.display())]
    Empty {
        /// File that is empty.
        path: PathBuf,
    },
    /// The content matches none of the known formats and the extension does not help.
    #[error(
        "unknown record format (expected JMA CSV, K-NET/KiK-net ASCII, PEER AT2 or plain CSV): {}",
        path.display()
    )]
    UnknownFormat {
        /// File whose format could not be told.
        path: PathBuf,
    },
    /// A header line the format requires is absent.
    #[error("missing header line \"{name}\" in {}", path.display())]
    MissingHeader {
        /// The header's name as it appears in the format, e.g. `Scale Factor`.
        name: String,
        /// File that lacks it.
        path: PathBuf,
    },
    /// A header line is present but its value cannot be used.
    #[error("line {line}: invalid {field} \"{value}\" in {}", path.display())]
    BadHeader {
        /// 1-based line number.
        line: usize,
        /// What the header describes, e.g. `sampling rate`.
        field: String,
        /// The offending text.
        value: String,
        /// File.
        path: PathBuf,
    },
    /// A sample that does not parse as a number.
    #[error("line {line}: non-numeric sample \"{token}\" in {}", path.display())]
    NonNumeric {
        /// 1-based line number.
        line: usize,
        /// The offending token.
        token: String,
        /// File.
        path: PathBuf,
    },
    /// A sample that parses but is NaN or infinite (including overflow such as `1e999`).
    #[error("line {line}: sample \"{token}\" is not finite in {}", path.display())]
    NonFinite {
        /// 1-based line number.
        line: usize,
        /// The offending token.
        token: String,
        /// File.
        path: PathBuf,
    },
    /// A data row with fewer values than the format requires.
    #[error("line {line}: row has {found} values, expected {expected} in {}", path.display())]
    TooFewValues {
        /// 1-based line number.
        line: usize,
        /// Values the row must hold.
        expected: usize,
        /// Values it holds.
        found: usize,
        /// File.
        path: PathBuf,
    },
    /// The header states a number of samples that the data do not match.
    #[error("the header says {expected} samples but the file holds {found} in {}", path.display())]
    CountMismatch {
        /// Count stated by the header (AT2 `NPTS`, K-NET duration × rate).
        expected: usize,
        /// Count found.
        found: usize,
        /// File.
        path: PathBuf,
    },
    /// A header without any samples after it (a truncated file).
    #[error("no samples after the header (truncated file?) in {}", path.display())]
    NoSamples {
        /// File.
        path: PathBuf,
    },
    /// Too few samples to use the file (a plain CSV needs two rows to know its step).
    #[error("only {found} sample rows, at least {needed} needed in {}", path.display())]
    NotEnoughSamples {
        /// Rows found.
        found: usize,
        /// Rows needed.
        needed: usize,
        /// File.
        path: PathBuf,
    },
    /// A plain-CSV time column that is not uniformly spaced.
    #[error(
        "line {line}: time step {found_secs} s differs from the first step {expected_secs} s (the time grid must be uniform) in {}",
        path.display()
    )]
    NonUniformStep {
        /// 1-based line number.
        line: usize,
        /// The first step of the file.
        expected_secs: f64,
        /// The step ending at this line.
        found_secs: f64,
        /// File.
        path: PathBuf,
    },
    /// Two files claim the same (or a non-orthogonal) axis.
    #[error("two files claim the {axis} axis: {} and {}", first.display(), second.display())]
    DuplicateAxis {
        /// The axis both claim, e.g. `north-south`.
        axis: String,
        /// First file.
        first: PathBuf,
        /// Second file.
        second: PathBuf,
    },
    /// Files to be combined have different sampling intervals.
    #[error(
        "sampling intervals differ: {first_dt_secs} s in {} and {second_dt_secs} s in {}",
        first.display(),
        second.display()
    )]
    MismatchedDt {
        /// Interval of the first file.
        first_dt_secs: f64,
        /// First file.
        first: PathBuf,
        /// Interval of the second file.
        second_dt_secs: f64,
        /// Second file.
        second: PathBuf,
    },
    /// The number of files does not fit the format (a three-component format given
    /// with other files, or no file at all).
    #[error("{what}: {files}")]
    WrongFileCount {
        /// What is wrong.
        what: String,
        /// The files given, comma-separated (may be empty).
        files: String,
    },
    /// A scaling request that cannot be met (a still record, a non-finite target...).
    #[error("cannot scale: {what} in {source_description}")]
    CannotScale {
        /// What is wrong.
        what: String,
        /// The record's provenance ([`super::GroundMotion::source`]).
        source_description: String,
    },
    /// The synthetic generator's parameters are invalid, or its calibration
    /// could not meet its targets.
    #[error("synthetic record: {what} in {source_description}")]
    Synthetic {
        /// What is wrong.
        what: String,
        /// Preset/parameters and seed.
        source_description: String,
    },
}
