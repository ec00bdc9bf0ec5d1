use super::RiskAtLevel;

/// What a risk map shows per cell: the fraction of its cases that fell, or
/// that were hurt at a severity of MODEL.md §8 or worse.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RiskOutcome {
    /// The operator fell.
    #[default]
    Fall,
    /// Hurt `minor` or worse.
    MinorOrWorse,
    /// Hurt `serious`.
    Serious,
}

impl RiskOutcome {
    /// Every outcome, in the order the editor lists them.
    pub const ALL: [Self; 3] = [Self::Fall, Self::MinorOrWorse, Self::Serious];

    /// `P(fall)`, `P(minor+)`, `P(serious)`.
    pub fn label(self) -> &'static str {
        match self {
            Self::Fall => "P(fall)",
            Self::MinorOrWorse => "P(minor+)",
            Self::Serious => "P(serious)",
        }
    }

    /// Its fraction in one cell at one level.
    pub fn of(self, at: &RiskAtLevel) -> f64 {
        match self {
            Self::Fall => at.p_fall,
            Self::MinorOrWorse => at.p_minor_or_worse,
            Self::Serious => at.p_serious,
        }
    }
}
