/// Why a fragility curve cannot be fitted to a set of outcomes.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// No case finished.
    #[error("no cases to fit")]
    NoCases,
    /// A lognormal needs positive levels.
    #[error("level {0} is not positive, and a lognormal fragility needs positive levels")]
    NonPositiveLevel(f64),
    /// All cases are at one level: no slope to fit.
    #[error("every case is at level {0}: a curve needs at least two levels")]
    OneLevel(f64),
    /// The outcome never happened.
    #[error("none of the {0} cases had it: nothing to fit a curve to")]
    NoEvents(u64),
    /// The outcome always happened.
    #[error("all {0} cases had it: nothing to fit a curve to")]
    AllEvents(u64),
    /// Every case up to one level is without the outcome and every case from
    /// it on has it: the likelihood grows without bound as β goes to 0.
    #[error(
        "the outcomes separate: no case above level {below} is without it and no case below level {above} has it, so β goes to 0; add levels in between"
    )]
    Separated {
        /// The highest level with a case without the outcome.
        below: f64,
        /// The lowest level with a case with it.
        above: f64,
    },
    /// The fitted curve falls with the level.
    #[error("the fraction falls as the level rises: no increasing lognormal curve fits")]
    NotIncreasing,
    /// Fisher scoring did not settle.
    #[error("the fit did not converge in {0} iterations")]
    NoConvergence(usize),
}
