/// How one operator advances in one call of [`super::Simulation::step`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum OperatorStep {
    /// Not at all: it took the whole coarse step at the window's start.
    Skip,
    /// By the contact step, `dt_secs`.
    Fine,
    /// By the coarse step, to the end of the window.
    Coarse,
    /// By every contact step of the window at once, without contact forces:
    /// at the contact step for an event of its own, with nothing in reach
    /// (docs/step-control.md).
    Alone,
    /// By every contact step of the window at once, with its own contacts
    /// with obstacles and the floor, after the window start's contacts:
    /// no other body can reach it through the window (docs/step-control.md).
    Apart,
}
