use glam::{DVec2, DVec3};

use crate::scenario::{FurnitureKind, Layout};

/// What an obstacle is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObstacleKind {
    /// A piece of a wall (walls are split where doors cut them).
    Wall,
    /// Furniture.
    Furniture(FurnitureKind),
}

/// A box standing on the floor, in the floor frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleBox {
    /// Name for reports: the wall's or the furniture's.
    pub name: String,
    /// What it is.
    pub kind: ObstacleKind,
    /// Index of the wall or furniture it came from in the layout.
    pub source_index: usize,
    /// Centre, m (z is half the height).
    pub centre_m: DVec3,
    /// Half extents along the box's own axes, m.
    pub half_extents_m: DVec3,
    /// Rotation of the box's own x axis from the floor's +x, rad.
    pub yaw_rad: f64,
}

impl ObstacleBox {
    /// The boxes of a layout: furniture as given, walls along their centre
    /// lines with the door openings cut out.
    ///
    /// Wall pieces are lengthened by half their thickness at a real end (not
    /// at a door), so that two walls meeting at a corner close it.
    pub fn from_layout(layout: &Layout) -> Vec<Self> {
        let mut boxes = Vec::new();
        for (index, wall) in layout.walls.iter().enumerate() {
            let a = DVec2::from(wall.from_m);
            let b = DVec2::from(wall.to_m);
            let length = a.distance(b);
            let Some(u) = (b - a).try_normalize() else {
                continue;
            };
            let half_t = 0.5 * wall.thickness_m;
            let mut pieces = vec![(-half_t, length + half_t)];
            for door in &layout.doors {
                let c = DVec2::from(door.centre_m) - a;
                let along = c.dot(u);
                let across = c.perp_dot(u).abs();
                if across > half_t + DOOR_TOLERANCE_M {
                    continue;
                }
                let cut = (along - 0.5 * door.width_m, along + 0.5 * door.width_m);
                pieces = pieces
                    .into_iter()
                    .flat_map(|(s0, s1)| {
                        let mut kept = Vec::new();
                        if cut.0 > s0 {
                            kept.push((s0, s1.min(cut.0)));
                        }
                        if cut.1 < s1 {
                            kept.push((s0.max(cut.1), s1));
                        }
                        kept
                    })
                    .filter(|(s0, s1)| s1 - s0 > 1e-6)
                    .collect();
            }
            for (s0, s1) in pieces {
                let mid = a + u * (0.5 * (s0 + s1));
                boxes.push(Self {
                    name: layout.wall_name(index),
                    kind: ObstacleKind::Wall,
                    source_index: index,
                    centre_m: DVec3::new(mid.x, mid.y, 0.5 * wall.height_m),
                    half_extents_m: DVec3::new(0.5 * (s1 - s0), half_t, 0.5 * wall.height_m),
                    yaw_rad: u.to_angle(),
                });
            }
        }
        for (index, item) in layout.furniture.iter().enumerate() {
            let [w, d, h] = item.size_m;
            boxes.push(Self {
                name: layout.furniture_name(index),
                kind: ObstacleKind::Furniture(item.kind),
                source_index: index,
                centre_m: DVec3::new(item.centre_m[0], item.centre_m[1], 0.5 * h),
                half_extents_m: DVec3::new(0.5 * w, 0.5 * d, 0.5 * h),
                yaw_rad: item.yaw_deg.to_radians(),
            });
        }
        boxes
    }

    /// The four footprint corners, counter-clockwise, m.
    pub fn footprint_m(&self) -> [DVec2; 4] {
        let u = DVec2::from_angle(self.yaw_rad);
        let v = u.perp();
        let c = self.centre_m.truncate();
        let (hx, hy) = (self.half_extents_m.x, self.half_extents_m.y);
        [
            c - u * hx - v * hy,
            c + u * hx - v * hy,
            c + u * hx + v * hy,
            c - u * hx + v * hy,
        ]
    }
}

/// How far off a wall's centre line (beyond half its thickness) a door may be
/// placed and still cut it, m.
const DOOR_TOLERANCE_M: f64 = 0.05;

impl ObstacleBox {
    /// Whether the floor-plan segment `a → b` passes through this box's
    /// footprint (Liang-Barsky clipping in the box's own axes).
    pub fn footprint_crosses_segment(&self, a: DVec2, b: DVec2) -> bool {
        let u = DVec2::from_angle(self.yaw_rad);
        let c = self.centre_m.truncate();
        let to_local = |p: DVec2| {
            let d = p - c;
            DVec2::new(d.dot(u), d.dot(u.perp()))
        };
        let (p0, p1) = (to_local(a), to_local(b));
        let d = p1 - p0;
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for (start, delta, half) in [(p0.x, d.x, self.half_extents_m.x), (p0.y, d.y, self.half_extents_m.y)] {
            for (q, p) in [(start + half, -delta), (half - start, delta)] {
                if p == 0.0 {
                    if q < 0.0 {
                        return false;
                    }
                } else {
                    let r = q / p;
                    if p < 0.0 {
                        t0 = t0.max(r);
                    } else {
                        t1 = t1.min(r);
                    }
                }
            }
        }
        t0 < t1
    }
}
