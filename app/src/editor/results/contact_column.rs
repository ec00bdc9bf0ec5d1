/// A column of the contacts table, which the rows can be sorted by.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ContactColumn {
    /// When the contact began.
    Start,
    /// The operator and its particle.
    Party,
    /// Who or what it touched.
    Other,
    /// The largest force of the contact.
    #[default]
    PeakForce,
    /// How long it lasted.
    Duration,
    /// How fast the parties closed at its start.
    ClosingSpeed,
}

impl ContactColumn {
    /// Every column, in table order.
    pub const ALL: [Self; 6] = [
        Self::Start,
        Self::Party,
        Self::Other,
        Self::PeakForce,
        Self::Duration,
        Self::ClosingSpeed,
    ];

    /// The header, short enough for the side panel's default width; "Speed"
    /// is the closing speed at the start.
    pub fn title(self) -> &'static str {
        match self {
            Self::Start => "Start s",
            Self::Party => "Operator",
            Self::Other => "Other",
            Self::PeakForce => "Peak kN",
            Self::Duration => "Dur s",
            Self::ClosingSpeed => "Speed m/s",
        }
    }

    /// What the column holds, for the header's hover text.
    pub fn hint(self) -> &'static str {
        match self {
            Self::Start => "when the contact began, s",
            Self::Party => "the operator and its particle",
            Self::Other => "the other operator's particle, the obstacle or the floor",
            Self::PeakForce => "the largest force of the contact, kN",
            Self::Duration => "how long it lasted, s; \"on\" if it was still on at the end",
            Self::ClosingSpeed => {
                "how fast the parties closed at the start, m/s; the summary keeps it for first floor impacts only"
            }
        }
    }

    /// What a header click sorts by first: the largest amounts on top, since
    /// the worst contacts are what the table is for; times and names in
    /// reading order.
    pub fn descending_first(self) -> bool {
        matches!(self, Self::PeakForce | Self::Duration | Self::ClosingSpeed)
    }
}
