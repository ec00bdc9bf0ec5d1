use glam::DVec2;

/// Grid and angle snapping for placing, moving, rotating and resizing.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Snap {
    /// Whether positions and sizes snap to the grid.
    pub grid: bool,
    /// Grid step for positions and sizes, m.
    pub grid_step_m: f64,
    /// Whether yaws and headings snap.
    pub angle: bool,
    /// Angle step, degrees.
    pub angle_step_deg: f64,
}

impl Default for Snap {
    fn default() -> Self {
        Self {
            grid: true,
            grid_step_m: 0.1,
            angle: true,
            angle_step_deg: 15.0,
        }
    }
}

impl Snap {
    /// A position on the grid (when grid snapping is on), rounded to the
    /// millimetre so that saved files hold tidy numbers.
    pub fn point(&self, p: DVec2) -> DVec2 {
        DVec2::new(self.length(p.x), self.length(p.y))
    }

    /// A length or coordinate on the grid.
    pub fn length(&self, v: f64) -> f64 {
        if self.grid && self.grid_step_m > 0.0 {
            tidy((v / self.grid_step_m).round() * self.grid_step_m)
        } else {
            tidy(v)
        }
    }

    /// A size on the grid, never below one step (or 1 cm without snapping).
    pub fn size(&self, v: f64) -> f64 {
        let min = if self.grid { self.grid_step_m.max(0.01) } else { 0.01 };
        self.length(v).max(min)
    }

    /// An angle on the angle grid, degrees in (-180, 180].
    pub fn angle_deg(&self, deg: f64) -> f64 {
        let snapped = if self.angle && self.angle_step_deg > 0.0 {
            (deg / self.angle_step_deg).round() * self.angle_step_deg
        } else {
            deg
        };
        tidy(normalise_deg(snapped))
    }
}

/// An angle in (-180, 180] degrees.
pub fn normalise_deg(deg: f64) -> f64 {
    let a = deg.rem_euclid(360.0);
    if a > 180.0 { a - 360.0 } else { a }
}

/// Rounds to 1e-6 so that `0.1 * 3` is saved as `0.3`.
pub fn tidy(v: f64) -> f64 {
    let r = (v * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

#[cfg(test)]
mod tests {
    use glam::DVec2;

    use super::Snap;

    #[test]
    fn snapping_rounds_to_the_grid_and_to_fifteen_degrees() {
        let snap = Snap::default();
        assert_eq!(snap.point(DVec2::new(1.234, -0.06)), DVec2::new(1.2, -0.1));
        assert_eq!(snap.angle_deg(52.0), 45.0);
        assert_eq!(snap.angle_deg(-176.0), 180.0);
        assert_eq!(snap.angle_deg(-172.0), -165.0);
        assert_eq!(snap.size(0.01), 0.1);
        let off = Snap {
            grid: false,
            angle: false,
            ..Snap::default()
        };
        assert_eq!(off.point(DVec2::new(1.2345678, 0.0)), DVec2::new(1.234568, 0.0));
        assert_eq!(off.angle_deg(52.0), 52.0);
    }
}
