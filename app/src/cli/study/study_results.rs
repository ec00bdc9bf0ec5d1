use std::path::{Path, PathBuf};

use anyhow::Context as _;
use quakesway_sim::study::Study;
use serde::de::DeserializeOwned;

use super::{FragilityReport, RiskMap, StudyManifest};

/// What `study collect` wrote in a study's output directory, read back: the
/// editor's Studies tab shows it.
#[derive(Debug)]
pub struct StudyResults {
    /// The output directory.
    pub dir: PathBuf,
    /// `study.json`.
    pub manifest: StudyManifest,
    /// `fragility.json`.
    pub fragility: FragilityReport,
    /// `risk-map.json`, when the study places operators on grids.
    pub risk_map: Option<RiskMap>,
    /// The study's base scenario, when the study file is still there.
    pub scenario: Option<PathBuf>,
}

fn read_json<T: DeserializeOwned>(path: &Path) -> anyhow::Result<T> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    serde_json::from_slice(&bytes).with_context(|| format!("{} is not what quakesway writes there", path.display()))
}

impl StudyResults {
    /// Reads the results in `dir`; an error names the file that is missing
    /// or wrong (no `fragility.json`: run `study collect` first).
    pub fn open(dir: &Path) -> anyhow::Result<Self> {
        let manifest: StudyManifest = read_json(&dir.join("study.json"))
            .with_context(|| format!("{} holds no study's results", dir.display()))?;
        let fragility_path = dir.join("fragility.json");
        if !fragility_path.exists() {
            anyhow::bail!(
                "{} has no fragility.json: run `quakesway study collect {}` first",
                dir.display(),
                dir.display()
            );
        }
        let fragility = read_json(&fragility_path)?;
        let map_path = dir.join("risk-map.json");
        let risk_map = if map_path.exists() {
            Some(read_json(&map_path)?)
        } else {
            None
        };
        let scenario = Study::from_path(&manifest.study_file)
            .ok()
            .and_then(|s| manifest.study_file.parent().map(|d| d.join(s.scenario)))
            .map(|p| std::fs::canonicalize(&p).unwrap_or(p));
        Ok(Self {
            dir: dir.to_owned(),
            manifest,
            fragility,
            risk_map,
            scenario,
        })
    }
}
