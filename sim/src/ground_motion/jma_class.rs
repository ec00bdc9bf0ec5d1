//! The ten classes of the JMA seismic intensity scale.

use serde::{Deserialize, Serialize};

/// A JMA seismic intensity class (震度階級), classified on the reported
/// (one-decimal) instrumental intensity, with the bounds of MODEL.md §5.
///
/// Serialized as its Japanese label (`"5弱"`); the ASCII label (`"5-lower"`)
/// is accepted when deserializing too.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum JmaClass {
    /// 震度0: below 0.5.
    #[serde(rename = "0")]
    Zero,
    /// 震度1: 0.5 to 1.5.
    #[serde(rename = "1")]
    One,
    /// 震度2: 1.5 to 2.5.
    #[serde(rename = "2")]
    Two,
    /// 震度3: 2.5 to 3.5.
    #[serde(rename = "3")]
    Three,
    /// 震度4: 3.5 to 4.5.
    #[serde(rename = "4")]
    Four,
    /// 震度5弱: 4.5 to 5.0 (people want to hold on to something).
    #[serde(rename = "5弱", alias = "5-lower")]
    Lower5,
    /// 震度5強: 5.0 to 5.5.
    #[serde(rename = "5強", alias = "5-upper")]
    Upper5,
    /// 震度6弱: 5.5 to 6.0 (hard to stay standing).
    #[serde(rename = "6弱", alias = "6-lower")]
    Lower6,
    /// 震度6強: 6.0 to 6.5 (impossible to stand).
    #[serde(rename = "6強", alias = "6-upper")]
    Upper6,
    /// 震度7: 6.5 and above.
    #[serde(rename = "7")]
    Seven,
}

impl JmaClass {
    /// All classes, weakest first.
    pub const ALL: [JmaClass; 10] = [
        JmaClass::Zero,
        JmaClass::One,
        JmaClass::Two,
        JmaClass::Three,
        JmaClass::Four,
        JmaClass::Lower5,
        JmaClass::Upper5,
        JmaClass::Lower6,
        JmaClass::Upper6,
        JmaClass::Seven,
    ];

    /// The class of a reported intensity value. Each lower bound belongs to
    /// its class (4.5 is 5弱). Reported values are exact tenths, and every
    /// bound is exactly representable, so plain comparisons are exact. NaN
    /// gives [`JmaClass::Zero`].
    pub fn from_value(value: f64) -> JmaClass {
        const LOWER_BOUNDS: [(f64, JmaClass); 9] = [
            (6.5, JmaClass::Seven),
            (6.0, JmaClass::Upper6),
            (5.5, JmaClass::Lower6),
            (5.0, JmaClass::Upper5),
            (4.5, JmaClass::Lower5),
            (3.5, JmaClass::Four),
            (2.5, JmaClass::Three),
            (1.5, JmaClass::Two),
            (0.5, JmaClass::One),
        ];
        LOWER_BOUNDS
            .iter()
            .find(|(bound, _)| value >= *bound)
            .map_or(JmaClass::Zero, |&(_, class)| class)
    }

    /// The label JMA uses: `"0"` … `"4"`, `"5弱"`, `"5強"`, `"6弱"`, `"6強"`, `"7"`.
    pub fn label(self) -> &'static str {
        match self {
            JmaClass::Zero => "0",
            JmaClass::One => "1",
            JmaClass::Two => "2",
            JmaClass::Three => "3",
            JmaClass::Four => "4",
            JmaClass::Lower5 => "5弱",
            JmaClass::Upper5 => "5強",
            JmaClass::Lower6 => "6弱",
            JmaClass::Upper6 => "6強",
            JmaClass::Seven => "7",
        }
    }

    /// An ASCII label for terminals and file names: `"5-lower"`, `"6-upper"`, etc.
    pub fn ascii_label(self) -> &'static str {
        match self {
            JmaClass::Lower5 => "5-lower",
            JmaClass::Upper5 => "5-upper",
            JmaClass::Lower6 => "6-lower",
            JmaClass::Upper6 => "6-upper",
            other => other.label(),
        }
    }
}

impl std::fmt::Display for JmaClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}
