use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use quakesway_sim::ground_motion::{
    GroundMotion, RecordFormat, SyntheticPreset, detect_format, load_record, synthetic,
};
use serde::Serialize;

use super::InvalidInput;

/// Arguments of `quakesway motion`.
#[derive(Debug, clap::Args)]
pub struct MotionArgs {
    /// Record files. One-component files (K-NET/KiK-net, PEER .AT2) are grouped
    /// into records: K-NET by file stem, .AT2 by folder.
    pub files: Vec<PathBuf>,
    /// Also describe a synthetic record.
    #[arg(long, value_enum)]
    pub preset: Option<PresetArg>,
    /// Seed of the synthetic record.
    #[arg(long, default_value_t = quakesway_sim::ground_motion::DEFAULT_SEED)]
    pub seed: u64,
    /// The walking threshold whose first crossing is reported, gal.
    #[arg(long, default_value_t = 60.0)]
    pub threshold_gal: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Synthetic presets on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PresetArg {
    /// The two-packet subduction-like record of MODEL.md §5.
    TohokuLike,
}

/// What `quakesway motion` reports of one record.
#[derive(Debug, Serialize)]
struct MotionReport {
    source: String,
    sample_rate_hz: f64,
    duration_secs: f64,
    /// East, north, up.
    pga_gal: [f64; 3],
    composite_peak_gal: f64,
    composite_peak_secs: f64,
    threshold_gal: f64,
    threshold_reached_secs: Option<f64>,
    jma_intensity: f64,
    jma_intensity_unrounded: f64,
    jma_class: String,
}

/// `quakesway motion`.
pub fn run(args: &MotionArgs) -> anyhow::Result<()> {
    if args.files.is_empty() && args.preset.is_none() {
        return Err(InvalidInput("name record files, or a synthetic record with --preset".to_owned()).into());
    }
    let mut reports = Vec::new();
    for group in group_files(&args.files)? {
        let motion = load_record(&group, None)?;
        reports.push(report(&motion, args.threshold_gal));
    }
    if let Some(PresetArg::TohokuLike) = args.preset {
        reports.push(report(
            &synthetic(SyntheticPreset::TohokuLike, args.seed)?,
            args.threshold_gal,
        ));
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&reports)?);
    } else {
        for r in &reports {
            println!("{}", r.source);
            println!(
                "  sampling rate      {} Hz, duration {:.2} s",
                r.sample_rate_hz, r.duration_secs
            );
            println!(
                "  PGA                E {:.1}, N {:.1}, U {:.1} gal",
                r.pga_gal[0], r.pga_gal[1], r.pga_gal[2]
            );
            println!(
                "  composite peak     {:.1} gal at {:.2} s",
                r.composite_peak_gal, r.composite_peak_secs
            );
            match r.threshold_reached_secs {
                Some(t) => println!("  reaches {} gal     at {t:.2} s", r.threshold_gal),
                None => println!("  reaches {} gal     never", r.threshold_gal),
            }
            println!("  JMA intensity      {:.1} ({})", r.jma_intensity, r.jma_class);
        }
    }
    Ok(())
}

fn report(motion: &GroundMotion, threshold_gal: f64) -> MotionReport {
    let intensity = motion.jma_intensity();
    MotionReport {
        source: motion.source.clone(),
        sample_rate_hz: motion.sample_rate_hz(),
        duration_secs: motion.duration_secs(),
        pga_gal: motion.pga_m_s2().map(|a| a * 100.0),
        composite_peak_gal: motion.composite_peak_m_s2() * 100.0,
        composite_peak_secs: motion.composite_peak_time_secs(),
        threshold_gal,
        threshold_reached_secs: motion.first_time_composite_reaches(threshold_gal * 0.01),
        jma_intensity: intensity.value,
        jma_intensity_unrounded: intensity.raw,
        jma_class: intensity.class.label().to_owned(),
    }
}

/// Groups files into records, in the order they were first named.
fn group_files(files: &[PathBuf]) -> anyhow::Result<Vec<Vec<PathBuf>>> {
    let mut order: Vec<String> = Vec::new();
    let mut groups: BTreeMap<String, Vec<PathBuf>> = BTreeMap::new();
    for path in files {
        let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        let text = String::from_utf8_lossy(&bytes[..bytes.len().min(4096)]).into_owned();
        let key = match detect_format(path, &text) {
            Some(RecordFormat::Knet) => format!("knet:{}", stem(path)),
            Some(RecordFormat::At2) => format!("at2:{}", path.parent().unwrap_or(Path::new("")).display()),
            _ => format!("file:{}", path.display()),
        };
        if !groups.contains_key(&key) {
            order.push(key.clone());
        }
        groups.entry(key).or_default().push(path.clone());
    }
    Ok(order.into_iter().filter_map(|k| groups.remove(&k)).collect())
}

fn stem(path: &Path) -> String {
    let parent = path.parent().unwrap_or(Path::new("")).display().to_string();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!("{parent}/{stem}")
}
