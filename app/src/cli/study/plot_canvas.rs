use std::io::Cursor;
use std::sync::Once;

use anyhow::Context as _;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The drawing area a study plot draws on: an RGB buffer in memory.
pub type PlotArea<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// The font every plot's text uses: egui's own (already in the build), so a
/// plot needs no system fonts and looks the same on every machine.
pub const PLOT_FONT: &str = "sans-serif";

static FONT: Once = Once::new();

/// Draws a `width` × `height` plot with `draw` and encodes it as PNG.
pub fn plot_png(
    width: u32,
    height: u32,
    draw: impl FnOnce(&PlotArea<'_>) -> anyhow::Result<()>,
) -> anyhow::Result<Vec<u8>> {
    FONT.call_once(|| {
        // Ubuntu Light parses (it is egui's default text font); a failure
        // here would leave the text out and show up in every plot's test.
        let _ = plotters::style::register_font(PLOT_FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    });
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        draw(&root)?;
        root.present()?;
    }
    let image = image::RgbImage::from_raw(width, height, rgb).context("the plot buffer has the wrong size")?;
    let mut png = Cursor::new(Vec::new());
    image
        .write_to(&mut png, image::ImageFormat::Png)
        .context("cannot encode the plot as PNG")?;
    Ok(png.into_inner())
}

/// The colour of a probability on the risk scale: ColorBrewer's YlOrRd
/// (Brewer 2002, colorbrewer2.org), light yellow at 0 through orange to dark
/// red at 1, so that a cell at 0 stands apart from the white of the floor
/// (the editor's layer uses it too).
pub fn risk_colour(p: f64) -> [u8; 3] {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [255.0, 255.0, 178.0]),
        (0.25, [254.0, 204.0, 92.0]),
        (0.5, [253.0, 141.0, 60.0]),
        (0.75, [240.0, 59.0, 32.0]),
        (1.0, [189.0, 0.0, 38.0]),
    ];
    let p = if p.is_finite() { p.clamp(0.0, 1.0) } else { 0.0 };
    let i = STOPS
        .iter()
        .rposition(|(x, _)| *x <= p)
        .unwrap_or(0)
        .min(STOPS.len() - 2);
    let ((x0, c0), (x1, c1)) = (STOPS[i], STOPS[i + 1]);
    let t = (p - x0) / (x1 - x0);
    [0, 1, 2].map(|k| (c0[k] + t * (c1[k] - c0[k])).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_risk_scale_runs_from_light_yellow_to_dark_red_and_is_monotone_in_green() {
        assert_eq!(risk_colour(0.0), [255, 255, 178]);
        assert_eq!(risk_colour(1.0), [189, 0, 38]);
        assert_eq!(risk_colour(f64::NAN), risk_colour(0.0));
        let greens: Vec<u8> = (0..=100).map(|i| risk_colour(f64::from(i) / 100.0)[1]).collect();
        assert!(greens.windows(2).all(|w| w[1] <= w[0]), "{greens:?}");
    }

    #[test]
    fn a_plot_is_a_png_of_the_size_asked_with_its_text_drawn() {
        let png = plot_png(200, 100, |area| {
            area.draw(&Text::new("β 0.25", (10, 40), (PLOT_FONT, 30).into_font()))?;
            Ok(())
        })
        .unwrap();
        let image = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(image.dimensions(), (200, 100));
        let dark = image.pixels().filter(|p| p.0.iter().all(|c| *c < 128)).count();
        assert!(dark > 50, "the text is drawn: {dark} dark pixels");
    }
}
