//! One recorded component and its direction, as single-component formats
//! (K-NET/KiK-net ASCII, PEER AT2) deliver it.

use std::path::PathBuf;

/// Which way a component's positive values point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Direction {
    /// Horizontal, towards `azimuth_deg` degrees clockwise from north (0 = north, 90 = east).
    Horizontal {
        /// Degrees clockwise from north.
        azimuth_deg: f64,
    },
    /// Vertical; `up_sign` is +1 when positive values point up, −1 when down.
    Vertical {
        /// +1 or −1.
        up_sign: f64,
    },
}

impl Direction {
    /// Contribution of a unit sample to (east, north): `(sin α, cos α)`, with
    /// multiples of 90° snapped to exact 0/±1 so that a 180° component leaves
    /// the east axis untouched (and its length alone).
    pub(crate) fn east_north(azimuth_deg: f64) -> (f64, f64) {
        let quarter_turns = azimuth_deg / 90.0;
        if (quarter_turns - quarter_turns.round()).abs() < 1e-9 {
            match (quarter_turns.round() as i64).rem_euclid(4) {
                0 => (0.0, 1.0),
                1 => (1.0, 0.0),
                2 => (0.0, -1.0),
                _ => (-1.0, 0.0),
            }
        } else {
            azimuth_deg.to_radians().sin_cos()
        }
    }

    /// The axis a direction claims, for error messages.
    pub(crate) fn axis_name(self) -> String {
        match self {
            Direction::Vertical { .. } => "up-down".to_owned(),
            Direction::Horizontal { azimuth_deg } => match Direction::east_north(azimuth_deg) {
                (0.0, _) => "north-south".to_owned(),
                (_, 0.0) => "east-west".to_owned(),
                _ => format!("horizontal ({azimuth_deg}° from north)"),
            },
        }
    }
}

/// One component read from its own file.
#[derive(Clone, Debug)]
pub(crate) struct Component {
    /// Which way positive samples point.
    pub direction: Direction,
    /// Sampling interval, s.
    pub dt_secs: f64,
    /// Samples, m/s², in the file's own sense (see `direction`).
    pub samples_m_s2: Vec<f64>,
    /// The file it came from.
    pub path: PathBuf,
    /// Short description for the record's provenance, e.g. `K-NET E-W`.
    pub label: String,
}
