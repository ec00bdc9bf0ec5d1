use egui::{Pos2, Rect, Vec2, pos2};
use glam::DVec2;

/// The plan view's camera: which floor point is at the centre of the view
/// and how many screen points a metre takes. The floor frame has y north
/// (up on screen), so y flips.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanCamera {
    /// Floor point at the centre of the view, m.
    pub centre_m: DVec2,
    /// Zoom, points per metre.
    pub points_per_m: f64,
    /// The view's screen rectangle in the last frame.
    pub rect: Rect,
    /// Whether the view has been fitted to the floor yet.
    pub fitted: bool,
}

impl Default for PlanCamera {
    fn default() -> Self {
        Self {
            centre_m: DVec2::ZERO,
            points_per_m: 40.0,
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::splat(100.0)),
            fitted: false,
        }
    }
}

impl PlanCamera {
    /// Zoom limits, points per metre: a 2 km site to a 5 cm detail.
    pub const ZOOM_RANGE: (f64, f64) = (0.3, 2000.0);

    /// Screen position of a floor point.
    pub fn to_screen(&self, p_m: DVec2) -> Pos2 {
        let c = self.rect.center();
        let d = (p_m - self.centre_m) * self.points_per_m;
        pos2(c.x + d.x as f32, c.y - d.y as f32)
    }

    /// Floor point under a screen position.
    pub fn to_floor(&self, p: Pos2) -> DVec2 {
        let c = self.rect.center();
        self.centre_m + DVec2::new(f64::from(p.x - c.x), f64::from(c.y - p.y)) / self.points_per_m
    }

    /// A floor length in screen points.
    pub fn length(&self, m: f64) -> f32 {
        (m * self.points_per_m) as f32
    }

    /// Shows the whole floor `size_m` with a margin.
    pub fn fit(&mut self, size_m: [f64; 2]) {
        let [w, h] = size_m.map(|v| v.max(0.5));
        // Room for the rulers and for names drawn outside the walls.
        let margin = 60.0;
        let sx = (f64::from(self.rect.width()) - 2.0 * margin).max(50.0) / w;
        let sy = (f64::from(self.rect.height()) - 2.0 * margin).max(50.0) / h;
        self.points_per_m = sx.min(sy).clamp(Self::ZOOM_RANGE.0, Self::ZOOM_RANGE.1);
        self.centre_m = DVec2::new(0.5 * w, 0.5 * h);
        self.fitted = true;
    }

    /// Zooms by `factor`, keeping the floor point under `at` in place.
    pub fn zoom_at(&mut self, factor: f64, at: Pos2) {
        let before = self.to_floor(at);
        self.points_per_m = (self.points_per_m * factor).clamp(Self::ZOOM_RANGE.0, Self::ZOOM_RANGE.1);
        let after = self.to_floor(at);
        self.centre_m += before - after;
    }

    /// Pans by a screen drag of `delta`.
    pub fn pan(&mut self, delta: Vec2) {
        self.centre_m -= DVec2::new(f64::from(delta.x), -f64::from(delta.y)) / self.points_per_m;
    }
}

#[cfg(test)]
mod tests {
    use egui::{Rect, pos2};
    use glam::DVec2;

    use super::PlanCamera;

    #[test]
    fn screen_and_floor_are_inverse_and_y_points_up() {
        let mut cam = PlanCamera {
            rect: Rect::from_min_max(pos2(0.0, 0.0), pos2(400.0, 300.0)),
            ..PlanCamera::default()
        };
        cam.fit([20.0, 16.0]);
        let p = DVec2::new(3.0, 4.0);
        assert!((cam.to_floor(cam.to_screen(p)) - p).length() < 1e-4);
        assert!(cam.to_screen(DVec2::new(0.0, 10.0)).y < cam.to_screen(DVec2::ZERO).y);
        let at = pos2(100.0, 100.0);
        let under = cam.to_floor(at);
        cam.zoom_at(2.0, at);
        assert!((cam.to_floor(at) - under).length() < 1e-4);
    }
}
