use plotters::prelude::*;
use quakesway_sim::study::{LevelMeasure, LognormalFragility, normal_cdf};

use super::plot_canvas::{PLOT_FONT, PlotArea, plot_png};
use super::{FragilityCurve, FragilityReport};

/// The band around a fitted curve: pointwise 95 %, ±1.96 standard deviations.
const BAND_Z: f64 = 1.96;

/// Colours of the curves, told apart in print and by most colour-blind
/// readers (matplotlib's tab10).
const CURVE_COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// The x axis' label for a level measure.
pub fn measure_label(measure: LevelMeasure) -> &'static str {
    match measure {
        LevelMeasure::JmaIntensity => "JMA instrumental intensity",
        LevelMeasure::PgaGal => "PGA, gal",
        LevelMeasure::Factor => "scale factor",
    }
}

/// The band drawn around the fitted curve at `x`: the curve is
/// `Φ(z)`, `z = (ln x − ln θ)/β`; by the delta method, with ln θ and β
/// taken as uncorrelated (the fit centres ln x to keep them nearly so),
/// `var z = (var ln θ + z² var β)/β²`, and the band is `Φ(z ± 1.96 sd z)`.
fn band_at(fit: &LognormalFragility, x: f64) -> (f64, f64) {
    let z = (x / fit.median).ln() / fit.beta;
    let sd = (fit.ln_median_se.powi(2) + z * z * fit.beta_se.powi(2)).sqrt() / fit.beta;
    (normal_cdf(z - BAND_Z * sd), normal_cdf(z + BAND_Z * sd))
}

/// The x range a plot of `curves` shows: their levels and a tenth more on
/// each side, kept above 0 (JMA intensity at 0 at the least); around the
/// level when there is only one, `0..1` when there is none. The PNG and the
/// editor's plot share it.
pub fn level_axis(curves: &[&FragilityCurve], measure: LevelMeasure) -> (f64, f64) {
    let levels = curves.iter().flat_map(|c| c.counts.iter().map(|n| n.level));
    let (lo, hi) = levels.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
    if lo.is_finite() && hi > lo {
        let pad = 0.1 * (hi - lo);
        let floor = if measure == LevelMeasure::JmaIntensity {
            0.0
        } else {
            1e-6
        };
        ((lo - pad).max(floor), hi + pad)
    } else if lo.is_finite() {
        (0.9 * lo, 1.1 * lo.max(1e-6))
    } else {
        (0.0, 1.0)
    }
}

/// `fragility.png`: on the left every outcome over all operators, on the
/// right falling per operator; for each curve the fraction per level as
/// points, the fitted lognormal as a line and its band.
pub fn fragility_png(report: &FragilityReport) -> anyhow::Result<Vec<u8>> {
    let overall: Vec<&FragilityCurve> = report.curves.iter().filter(|c| c.group == "overall").collect();
    let per_operator: Vec<&FragilityCurve> = report
        .curves
        .iter()
        .filter(|c| c.group == "operator" && c.outcome == "fell")
        .collect();
    plot_png(1600, 700, |root| {
        let (left, right) = root.split_horizontally(800);
        let title = format!("{}: all operators", report.study);
        curves_chart(&left, &title, report.measure, &overall, |c| c.outcome.replace('_', " "))?;
        curves_chart(&right, "fell, per operator", report.measure, &per_operator, |c| {
            c.name.clone()
        })?;
        Ok(())
    })
}

fn curves_chart(
    area: &PlotArea<'_>,
    title: &str,
    measure: LevelMeasure,
    curves: &[&FragilityCurve],
    label: impl Fn(&FragilityCurve) -> String,
) -> anyhow::Result<()> {
    let (lo, hi) = level_axis(curves, measure);
    let mut chart = ChartBuilder::on(area)
        .caption(title, (PLOT_FONT, 26))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(lo..hi, 0.0..1.0)?;
    chart
        .configure_mesh()
        .x_desc(measure_label(measure))
        .y_desc("probability")
        .label_style((PLOT_FONT, 18))
        .axis_desc_style((PLOT_FONT, 20))
        .draw()?;
    let xs: Vec<f64> = (0..=200).map(|i| lo + (hi - lo) * f64::from(i) / 200.0).collect();
    for (i, curve) in curves.iter().enumerate() {
        let colour = CURVE_COLOURS[i % CURVE_COLOURS.len()];
        if let Some(fit) = &curve.fit {
            let upper = xs.iter().map(|&x| (x, band_at(fit, x).1));
            let lower = xs.iter().rev().map(|&x| (x, band_at(fit, x).0));
            chart.draw_series(std::iter::once(Polygon::new(
                upper.chain(lower).collect::<Vec<_>>(),
                colour.mix(0.15).filled(),
            )))?;
        }
        let name = match (&curve.fit, &curve.problem) {
            (Some(f), _) => format!("{}: θ {:.2}, β {:.2}", label(curve), f.median, f.beta),
            // The reason's first clause; the whole of it is in fragility.json.
            (None, Some(p)) => format!("{}: no curve ({})", label(curve), p.split(':').next().unwrap_or(p)),
            (None, None) => label(curve),
        };
        let points = curve
            .counts
            .iter()
            .filter(|n| n.trials > 0)
            .map(|n| Circle::new((n.level, n.events as f64 / n.trials as f64), 5, colour.filled()));
        let series = chart.draw_series(points)?;
        series
            .label(name)
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, colour.filled()));
        if let Some(fit) = &curve.fit {
            chart.draw_series(LineSeries::new(
                xs.iter().map(|&x| (x, fit.probability(x))),
                colour.stroke_width(3),
            ))?;
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((PLOT_FONT, 18))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_holds_the_fitted_curve_and_narrows_with_the_standard_errors() {
        let fit = LognormalFragility {
            median: 6.0,
            beta: 0.1,
            log_likelihood: 0.0,
            ln_median_se: 0.01,
            beta_se: 0.01,
        };
        for x in [5.0, 5.8, 6.0, 6.3, 7.0] {
            let (lo, hi) = band_at(&fit, x);
            let p = fit.probability(x);
            assert!(lo <= p && p <= hi, "{lo} ≤ {p} ≤ {hi} at {x}");
        }
        let exact = LognormalFragility {
            ln_median_se: 0.0,
            beta_se: 0.0,
            ..fit
        };
        let (lo, hi) = band_at(&exact, 6.2);
        assert!((hi - lo).abs() < 1e-12);
    }
}
