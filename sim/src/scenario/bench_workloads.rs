//! The workloads speed is measured on: `quakesway bench`'s cases and the
//! `profile_case` example (for callgrind) build the same scenarios from here.

use crate::ground_motion::{DEFAULT_SEED, SyntheticPreset};
use crate::scenario::{Furniture, FurnitureKind, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, Scenario};

/// One operator standing through the whole tohoku-like record.
pub fn standing_record() -> Scenario {
    let operators = vec![OperatorSpec::standing("op-0", [2.0, 2.0])];
    let motion = GroundMotionSpec::synthetic(SyntheticPreset::TohokuLike, DEFAULT_SEED, None);
    Scenario::new(LayoutSource::Inline(Layout::open_floor([4.0, 4.0])), operators, motion)
}

/// The strong part of the tohoku-like record's first packet, from 30 s.
fn shaking(steps: u64) -> GroundMotionSpec {
    let window = [30.0, 30.0 + steps as f64 * Scenario::DEFAULT_DT_SECS + 1.0];
    GroundMotionSpec::synthetic(SyntheticPreset::TohokuLike, DEFAULT_SEED, Some(window))
}

/// `n` operators standing 2 m apart on an open floor through `steps` fixed
/// steps of the strong shaking: standing control only, no contact.
pub fn standing(n: usize, steps: u64) -> Scenario {
    let side = (n as f64).sqrt().ceil() as usize;
    let spacing = 2.0;
    let floor = side as f64 * spacing + 2.0;
    let operators = (0..n)
        .map(|i| {
            let (row, col) = (i / side, i % side);
            OperatorSpec::standing(
                format!("op-{i}"),
                [1.0 + spacing * col as f64 + 0.5, 1.0 + spacing * row as f64 + 0.5],
            )
        })
        .collect();
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([floor, floor])),
        operators,
        shaking(steps),
    );
    scenario.duration_secs = Some(steps as f64 * scenario.dt_secs);
    scenario
}

/// Operators packed at 1.5 per m² in a walled room with rows of desks,
/// alternate rows walking north and south into each other: a crowd in which
/// contacts happen within the first seconds.
pub fn crowd(n: usize, steps: u64) -> Scenario {
    let spacing = (1.0_f64 / 1.5).sqrt();
    let per_row = ((n as f64).sqrt().ceil() as usize).max(1);
    let rows = n.div_ceil(per_row);
    // Aisles of desks every four rows of people.
    let desk_depth = 0.6;
    let band = 4;
    let bands = rows.div_ceil(band);
    let width = per_row as f64 * spacing + 1.0;
    let depth = rows as f64 * spacing + bands as f64 * (desk_depth + 0.4) + 1.0;
    let mut layout = Layout::open_floor([width + 0.4, depth + 0.4]);
    layout.name = "dense crowd".to_owned();
    let (x0, y0, x1, y1) = (0.1, 0.1, width + 0.3, depth + 0.3);
    layout.enclose([x0, y0], [x1, y1], ["south", "east", "north", "west"]);
    let mut operators = Vec::with_capacity(n);
    let mut y = y0 + 0.6;
    for b in 0..bands {
        for r in 0..band {
            let row = b * band + r;
            for c in 0..per_row {
                if operators.len() == n || row >= rows {
                    break;
                }
                let i = operators.len();
                // Stagger alternate rows so neighbours are not lined up.
                let x = x0 + 0.5 + c as f64 * spacing + if row % 2 == 1 { 0.5 * spacing } else { 0.0 };
                // Rows walk in turn north and south, into each other's path.
                let x = x.min(x1 - 0.4);
                let north = row % 2 == 0;
                let mut op = OperatorSpec::standing(format!("op-{i}"), [x, y]);
                let goal_y = if north { y + 2.0 * spacing } else { y - 2.0 * spacing };
                op.goal_m = Some([x, goal_y.clamp(y0 + 0.4, y1 - 0.4)]);
                op.walking_speed_m_s = 0.4;
                op.heading_deg = Some(if north { 90.0 } else { 270.0 });
                operators.push(op);
            }
            y += spacing;
        }
        let mut x = x0 + 0.8;
        let mut k = 0;
        while x + 1.2 < x1 - 0.2 {
            layout.furniture.push(Furniture {
                name: format!("desk-{b}-{k}"),
                kind: FurnitureKind::Desk,
                centre_m: [x + 0.6, y + 0.1 + 0.5 * desk_depth],
                size_m: [1.2, desk_depth, 0.72],
                yaw_deg: 0.0,
            });
            x += 2.0;
            k += 1;
        }
        y += desk_depth + 0.4;
    }
    let mut scenario = Scenario::new(LayoutSource::Inline(layout), operators, shaking(steps));
    scenario.duration_secs = Some(steps as f64 * scenario.dt_secs);
    scenario.walk_threshold_gal = 1.0;
    scenario
}
