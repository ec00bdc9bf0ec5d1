use serde::{Deserialize, Serialize};

use crate::scenario::{Issues, Scaling};

/// The shaking levels every record is scaled to (MODEL.md §5's scalings).
/// One measure per study: the fragility curves are fitted in it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum Levels {
    /// JMA instrumental intensities of the whole record, e.g. `[4.5, 5.0, 5.5]`.
    JmaIntensity(Vec<f64>),
    /// Largest single-component peaks, gal (cm/s²).
    PgaGal(Vec<f64>),
    /// Factors on the record as recorded.
    Factor(Vec<f64>),
}

/// What a study's levels measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LevelMeasure {
    /// JMA instrumental intensity.
    JmaIntensity,
    /// Peak ground acceleration, gal.
    PgaGal,
    /// Scale factor.
    Factor,
}

impl LevelMeasure {
    /// The name used in files and tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::JmaIntensity => "jma_intensity",
            Self::PgaGal => "pga_gal",
            Self::Factor => "factor",
        }
    }
}

impl Levels {
    /// What the levels measure.
    pub fn measure(&self) -> LevelMeasure {
        match self {
            Self::JmaIntensity(_) => LevelMeasure::JmaIntensity,
            Self::PgaGal(_) => LevelMeasure::PgaGal,
            Self::Factor(_) => LevelMeasure::Factor,
        }
    }

    /// The values, in file order.
    pub fn values(&self) -> &[f64] {
        match self {
            Self::JmaIntensity(v) | Self::PgaGal(v) | Self::Factor(v) => v,
        }
    }

    /// The scenario scaling for level `value`.
    pub fn scaling(&self, value: f64) -> Scaling {
        match self {
            Self::JmaIntensity(_) => Scaling::JmaIntensity(value),
            Self::PgaGal(_) => Scaling::PgaGal(value),
            Self::Factor(_) => Scaling::Factor(value),
        }
    }

    /// Checks every level against the range a scenario accepts; levels must
    /// be positive, for the lognormal fit, and distinct.
    pub fn check(&self, field: &str, issues: &mut Issues) {
        let values = self.values();
        if values.is_empty() {
            issues.error(field, "name at least one level");
        }
        for (i, v) in values.iter().enumerate() {
            let f = format!("{field}[{i}]");
            match self {
                // A lognormal fit needs positive levels; 7.5 is where MODEL.md §5's scale ends.
                Self::JmaIntensity(_) => issues.within(&f, *v, 0.5, 7.5, "JMA intensity"),
                Self::PgaGal(_) => issues.within(&f, *v, 0.01, 10_000.0, "gal (cm/s²), not g"),
                Self::Factor(_) => issues.positive(&f, *v),
            }
            if values[..i].contains(v) {
                issues.error(f, format!("{v} is listed twice"));
            }
        }
    }
}
