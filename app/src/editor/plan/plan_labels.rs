use egui::{Color32, Painter, Pos2, Rect, pos2, vec2};

use super::LabelPlacer;
use super::paint_text::{
    fitted_galley, galley_at_least_readable, paint_turned, paint_wrapped, rotated_bounds, upright, wrapped_galley,
};

/// Which labels give way to which: earlier ranks are placed first and keep
/// their place; later ones move or are left out where they would overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum LabelRank {
    /// The selected items' names, always shown.
    Selected,
    /// Operators' names: who is where matters most on the plan.
    Operator,
    /// Doors: the exits.
    Door,
    /// Furniture, named inside its footprint.
    Furniture,
    /// Walls, named along their outer side.
    Wall,
}

#[derive(Clone, Debug)]
enum Anchor {
    /// One line centred on a point and turned, shrunk to fit `max_width`;
    /// left out if it cannot fit even at the smallest readable size.
    Along { centre: Pos2, angle: f32, max_width: f32 },
    /// Wrapped to `wrap_width` below a round body of `radius` points, or
    /// above, beside, or a line further out when below is taken.
    Around { centre: Pos2, radius: f32, wrap_width: f32 },
}

#[derive(Clone, Debug)]
struct PlanLabel {
    rank: LabelRank,
    text: String,
    size: f32,
    color: Color32,
    anchor: Anchor,
}

/// The plan's labels for one frame, gathered while the shapes are painted
/// and painted together at the end, so that they can be kept from piling
/// up on each other (see [`LabelPlacer`]) whatever order the shapes are
/// drawn in.
#[derive(Clone, Debug, Default)]
pub struct PlanLabels {
    labels: Vec<PlanLabel>,
}

impl PlanLabels {
    /// A one-line label turned by `angle` (screen radians, clockwise) and
    /// centred on `centre`, at most `max_width` points long.
    #[allow(clippy::too_many_arguments)]
    pub fn along(
        &mut self,
        rank: LabelRank,
        text: &str,
        centre: Pos2,
        angle: f32,
        size: f32,
        max_width: f32,
        color: Color32,
    ) {
        self.labels.push(PlanLabel {
            rank,
            text: text.to_owned(),
            size,
            color,
            anchor: Anchor::Along {
                centre,
                angle: upright(angle),
                max_width,
            },
        });
    }

    /// A wrapped label beside a round body at `centre` of `radius` points.
    #[allow(clippy::too_many_arguments)]
    pub fn around(
        &mut self,
        rank: LabelRank,
        text: &str,
        centre: Pos2,
        radius: f32,
        size: f32,
        wrap_width: f32,
        color: Color32,
    ) {
        self.labels.push(PlanLabel {
            rank,
            text: text.to_owned(),
            size,
            color,
            anchor: Anchor::Around {
                centre,
                radius,
                wrap_width,
            },
        });
    }

    /// Places and paints the labels, most important first. Returns each
    /// shown label's text and screen rectangle.
    pub fn paint(mut self, painter: &Painter) -> Vec<(String, Rect)> {
        self.labels.sort_by_key(|l| l.rank);
        let mut placer = LabelPlacer::default();
        let mut shown = Vec::new();
        for label in self.labels {
            let must_show = label.rank == LabelRank::Selected;
            match label.anchor {
                Anchor::Along {
                    centre,
                    angle,
                    max_width,
                } => {
                    let fitted = if must_show {
                        Some(galley_at_least_readable(painter, &label.text, label.size, max_width))
                    } else {
                        fitted_galley(painter, &label.text, label.size, max_width)
                    };
                    let Some((galley, size)) = fitted else {
                        continue;
                    };
                    let rect = rotated_bounds(centre, galley.size(), angle);
                    if must_show {
                        placer.force(rect);
                    } else if placer.place(&[rect]).is_none() {
                        continue;
                    }
                    paint_turned(painter, centre, angle, &label.text, size, label.color);
                    shown.push((label.text, rect));
                }
                Anchor::Around {
                    centre,
                    radius,
                    wrap_width,
                } => {
                    let size = wrapped_galley(painter, &label.text, label.size, wrap_width).size();
                    let gap = 2.0;
                    let side = 0.5 * size.y;
                    // Below first, as names are usually read; then above, to
                    // the sides, and a line further out, before giving up.
                    let below = Rect::from_min_size(pos2(centre.x - 0.5 * size.x, centre.y + radius + gap), size);
                    let above = below.translate(vec2(0.0, -(2.0 * (radius + gap) + size.y)));
                    let right = Rect::from_min_size(pos2(centre.x + radius + 2.0 * gap, centre.y - side), size);
                    let left = right.translate(vec2(-(2.0 * (radius + 2.0 * gap) + size.x), 0.0));
                    let further = vec2(0.0, size.y + gap);
                    let candidates = [
                        below,
                        above,
                        right,
                        left,
                        below.translate(further),
                        above.translate(-further),
                        right.translate(further),
                        left.translate(further),
                    ];
                    let rect = if must_show {
                        placer.force(candidates[0]);
                        candidates[0]
                    } else if let Some(rect) = placer.place(&candidates) {
                        rect
                    } else {
                        continue;
                    };
                    // Rows are centred on the galley's x = 0: paint from the top centre.
                    paint_wrapped(
                        painter,
                        rect.center_top(),
                        &label.text,
                        label.size,
                        wrap_width,
                        label.color,
                    );
                    shown.push((label.text, rect));
                }
            }
        }
        shown
    }
}
