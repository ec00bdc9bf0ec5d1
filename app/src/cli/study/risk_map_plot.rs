use plotters::prelude::*;
use quakesway_sim::scenario::Layout;

use super::fragility_plot::measure_label;
use super::plot_canvas::{PLOT_FONT, PlotArea, plot_png, risk_colour};
use super::{RiskMap, RiskOutcome};

/// Pixels per metre of floor in each panel.
const PX_PER_M: f64 = 20.0;

/// The outcomes mapped, each a row of panels.
const ROWS: [RiskOutcome; 2] = [RiskOutcome::Fall, RiskOutcome::Serious];

/// `risk-map.png`: the room's plan once per level (columns) and outcome
/// (rows), each position-grid cell filled with the fraction of its cases
/// that fell or were seriously hurt (MODEL.md §8), on the same scale; grey
/// where a cell had no case at that level, the floor's white where the grid
/// has no point (too near furniture or another operator).
pub fn risk_map_png(map: &RiskMap, layout: &Layout) -> anyhow::Result<Vec<u8>> {
    let [fx, fy] = layout.floor_size_m;
    let caption_px = 36;
    let panel_w = (fx * PX_PER_M) as u32 + 60;
    let panel_h = (fy * PX_PER_M) as u32 + 40 + caption_px;
    let columns = map.levels.len().max(1) as u32;
    let scale_w = 150;
    let title_h = 50;
    let width = panel_w * columns + scale_w;
    let height = title_h + panel_h * ROWS.len() as u32;
    plot_png(width, height, |root| {
        let (title, body) = root.split_vertically(title_h);
        let text = format!(
            "risk map, {} cells: where in the room it is dangerous to stand",
            map.cells.len()
        );
        title.titled(&text, (PLOT_FONT, 28))?;
        let (panels, scale) = body.split_horizontally(panel_w * columns);
        let grid = panels.split_evenly((ROWS.len(), columns as usize));
        for (r, outcome) in ROWS.iter().enumerate() {
            for (l, level) in map.levels.iter().enumerate() {
                let caption = format!("{} at {} {level}", outcome.label(), measure_label(map.measure));
                let values: Vec<(usize, f64)> = map
                    .cells
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        let at = c.by_level.get(l).filter(|at| at.cases > 0);
                        (i, at.map_or(f64::NAN, |at| outcome.of(at)))
                    })
                    .collect();
                plan_panel(&grid[r * columns as usize + l], &caption, map, layout, &values)?;
            }
        }
        colour_scale(&scale)?;
        Ok(())
    })
}

fn plan_panel(
    area: &PlotArea<'_>,
    caption: &str,
    map: &RiskMap,
    layout: &Layout,
    values: &[(usize, f64)],
) -> anyhow::Result<()> {
    let [fx, fy] = layout.floor_size_m;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (PLOT_FONT, 20))
        .margin(8)
        .x_label_area_size(22)
        .y_label_area_size(30)
        .build_cartesian_2d(0.0..fx, 0.0..fy)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .label_style((PLOT_FONT, 14))
        .x_labels(5)
        .y_labels(5)
        .draw()?;
    // The cells under the room, so walls and furniture stay visible.
    for &(i, p) in values {
        let cell = &map.cells[i];
        let half = 0.5 * map.cell_side_m(cell);
        let [x, y] = cell.point_m;
        let colour = if p.is_finite() {
            let [r, g, b] = risk_colour(p);
            RGBColor(r, g, b).filled()
        } else {
            RGBColor(200, 200, 200).filled()
        };
        chart.draw_series(std::iter::once(Rectangle::new(
            [(x - half, y - half), (x + half, y + half)],
            colour,
        )))?;
    }
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), (fx, 0.0), (fx, fy), (0.0, fy), (0.0, 0.0)],
        RGBColor(160, 160, 160).stroke_width(1),
    )))?;
    let furniture = RGBColor(52, 96, 150);
    for f in &layout.furniture {
        let (s, c) = f.yaw_deg.to_radians().sin_cos();
        let [w, d] = [0.5 * f.size_m[0], 0.5 * f.size_m[1]];
        let corners: Vec<(f64, f64)> = [(-w, -d), (w, -d), (w, d), (-w, d), (-w, -d)]
            .iter()
            .map(|&(u, v)| (f.centre_m[0] + c * u - s * v, f.centre_m[1] + s * u + c * v))
            .collect();
        chart.draw_series(std::iter::once(PathElement::new(corners, furniture.stroke_width(2))))?;
    }
    for w in &layout.walls {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(w.from_m[0], w.from_m[1]), (w.to_m[0], w.to_m[1])],
            BLACK.stroke_width(3),
        )))?;
    }
    Ok(())
}

fn colour_scale(area: &PlotArea<'_>) -> anyhow::Result<()> {
    let (w, h) = area.dim_in_pixel();
    let top = 60;
    let bottom = h.saturating_sub(60).max(top + 10);
    let x0 = 30;
    let x1 = (x0 + 30).min(w);
    for y in top..bottom {
        let p = f64::from(bottom - y) / f64::from(bottom - top);
        let [r, g, b] = risk_colour(p);
        area.draw(&PathElement::new(
            vec![(x0 as i32, y as i32), (x1 as i32, y as i32)],
            RGBColor(r, g, b),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x0 as i32, top as i32), (x1 as i32, bottom as i32)],
        BLACK,
    ))?;
    for k in 0..=4 {
        let p = f64::from(k) / 4.0;
        let y = bottom as i32 - (p * f64::from(bottom - top)) as i32;
        area.draw(&Text::new(
            format!("{p:.2}"),
            (x1 as i32 + 8, y - 8),
            (PLOT_FONT, 16).into_font(),
        ))?;
    }
    area.draw(&Text::new(
        "probability",
        (x0 as i32 - 10, top as i32 - 30),
        (PLOT_FONT, 18).into_font(),
    ))?;
    area.draw(&Text::new(
        "grey: no case",
        (x0 as i32 - 10, bottom as i32 + 16),
        (PLOT_FONT, 14).into_font(),
    ))?;
    Ok(())
}
