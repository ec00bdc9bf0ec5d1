use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};
use rayon::prelude::*;

use super::{CaseResult, StudyManifest};
use crate::output::write_atomically;

/// A study's output directory: `study.json`, then one file per case under
/// `cases/`, a thousand to a folder, each written under a temporary name and
/// renamed into place when complete, so a killed run leaves only whole results.
pub struct ResultDir {
    root: PathBuf,
}

impl ResultDir {
    /// The directory at `root` (it need not exist yet).
    pub fn new(root: &Path) -> Self {
        Self { root: root.to_owned() }
    }

    /// The root.
    pub fn root(&self) -> &Path {
        &self.root
    }

    fn manifest_path(&self) -> PathBuf {
        self.root.join("study.json")
    }

    /// Where case `id`'s result goes.
    pub fn case_path(&self, id: u64) -> PathBuf {
        self.root
            .join("cases")
            .join(format!("{:06}", id / 1000))
            .join(format!("{id:010}.json"))
    }

    /// Creates the directory and writes the manifest, refusing a directory
    /// that holds another study's results.
    pub fn prepare(&self, manifest: &StudyManifest) -> anyhow::Result<()> {
        if let Some(existing) = self.read_manifest_if_any()? {
            let same = existing.cases == manifest.cases
                && existing.measure == manifest.measure
                && existing.levels == manifest.levels
                && existing.operators == manifest.operators;
            if !same {
                bail!(
                    "{} holds the results of another study ({}, {} cases); use another --out",
                    self.root.display(),
                    existing.study_file.display(),
                    existing.cases
                );
            }
        }
        std::fs::create_dir_all(&self.root)
            .with_context(|| format!("cannot create the output directory {}", self.root.display()))?;
        let json = serde_json::to_string_pretty(manifest)?;
        write_atomically(&self.manifest_path(), json.as_bytes())
    }

    /// The manifest, if the directory has one.
    pub fn read_manifest_if_any(&self) -> anyhow::Result<Option<StudyManifest>> {
        let path = self.manifest_path();
        match std::fs::read(&path) {
            Ok(bytes) => serde_json::from_slice(&bytes)
                .with_context(|| format!("{} is not a study manifest", path.display()))
                .map(Some),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
        }
    }

    /// The manifest; an error if the directory has none.
    pub fn read_manifest(&self) -> anyhow::Result<StudyManifest> {
        self.read_manifest_if_any()?.with_context(|| {
            format!(
                "{} has no study.json: is it the --out of a `quakesway study run`?",
                self.root.display()
            )
        })
    }

    /// Case `id`'s result, if it was written.
    pub fn read_case(&self, id: u64) -> anyhow::Result<Option<CaseResult>> {
        let path = self.case_path(id);
        match std::fs::read(&path) {
            Ok(bytes) => serde_json::from_slice(&bytes)
                .with_context(|| format!("{} is not a case result", path.display()))
                .map(Some),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
        }
    }

    /// Every case's result, in id order, `None` where none was written: read
    /// on the current rayon pool, a study being tens of thousands of files.
    pub fn read_cases(&self, cases: u64) -> anyhow::Result<Vec<Option<CaseResult>>> {
        (0..cases).into_par_iter().map(|id| self.read_case(id)).collect()
    }

    /// Writes a case's result atomically.
    pub fn write_case(&self, result: &CaseResult) -> anyhow::Result<()> {
        let path = self.case_path(result.case.id);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        }
        let json = serde_json::to_vec(result)?;
        write_atomically(&path, &json)
    }
}
