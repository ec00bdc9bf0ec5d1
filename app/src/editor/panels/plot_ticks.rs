use egui_plot::{GridInput, GridMark};

/// Ticks at round values (1, 2 or 5 times a power of ten) far enough apart
/// on screen for their numbers to be drawn.
///
/// egui_plot's own spacer steps by powers of ten only: a 120 s record in a
/// 300-point-wide plot gets ticks 10 s apart (too close to be numbered) or
/// 100 s apart (one number), and ±700 gal in 200 points gets the same,
/// which left the time axis with one number and the acceleration axis
/// with none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotTicks {
    /// The least screen distance between numbered ticks, points.
    pub min_label_points: f64,
}

impl PlotTicks {
    /// The plot's `grid_spacing` minimum, points, which egui_plot folds into
    /// [`GridInput::base_step_size`]; the plot must be built with it.
    pub const GRID_MIN_POINTS: f32 = 8.0;

    /// The marks for the visible range: numbered ones `step` apart, and
    /// fainter lines between them.
    pub fn marks(&self, input: GridInput) -> Vec<GridMark> {
        let per_point = input.base_step_size / f64::from(Self::GRID_MIN_POINTS);
        let (lo, hi) = input.bounds;
        if !(per_point > 0.0 && per_point.is_finite() && lo.is_finite() && hi.is_finite() && hi > lo) {
            return Vec::new();
        }
        let step = nice_step(per_point * self.min_label_points);
        let minor = step / minor_divisions(step);
        let mut out = Vec::new();
        let first = (lo / minor).ceil() as i64;
        let last = (hi / minor).floor() as i64;
        // A pathological range (a huge zoom-out) is not worth thousands of lines.
        if last - first > 2_000 {
            return Vec::new();
        }
        for k in first..=last {
            let value = k as f64 * minor;
            let on_step = ((value / step).round() * step - value).abs() < 1e-6 * step;
            out.push(GridMark {
                value: if on_step { (value / step).round() * step } else { value },
                step_size: if on_step { step } else { minor },
            });
        }
        out
    }

    /// A tick's number, with as many decimals as its step needs.
    pub fn format(mark: GridMark) -> String {
        let decimals = (-mark.step_size.log10()).ceil().max(0.0) as usize;
        let text = format!("{:.*}", decimals, mark.value);
        // "-0.0" reads as a mistake, and "0.0" as more precise than it is.
        if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
            "0".to_owned()
        } else {
            text
        }
    }
}

/// The smallest of 1, 2, 5 × 10ⁿ at least `at_least`.
fn nice_step(at_least: f64) -> f64 {
    let power = 10f64.powf(at_least.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|s| *s >= at_least * (1.0 - 1e-9))
        .unwrap_or(10.0 * power)
}

/// Fainter lines between numbered ticks: fifths of a 1 or 5 step, quarters of a 2.
fn minor_divisions(step: f64) -> f64 {
    let mantissa = step / 10f64.powf(step.log10().floor());
    if (mantissa - 2.0).abs() < 1e-6 { 4.0 } else { 5.0 }
}

#[cfg(test)]
mod tests {
    use egui_plot::{GridInput, GridMark};

    use super::PlotTicks;

    /// The numbered ticks for `bounds` shown over `points` screen points.
    fn numbered(ticks: PlotTicks, bounds: (f64, f64), points: f64) -> Vec<GridMark> {
        let per_point = (bounds.1 - bounds.0) / points;
        let input = GridInput {
            bounds,
            base_step_size: per_point * f64::from(PlotTicks::GRID_MIN_POINTS),
        };
        let marks = ticks.marks(input);
        let step = marks.iter().map(|m| m.step_size).fold(0.0, f64::max);
        marks.into_iter().filter(|m| m.step_size == step).collect()
    }

    #[test]
    fn a_two_minute_record_in_a_narrow_plot_gets_several_numbers_on_each_axis() {
        // Time: 120 s over 300 points, numbers at least 60 points apart.
        let t = numbered(PlotTicks { min_label_points: 60.0 }, (-2.0, 122.0), 300.0);
        let texts: Vec<String> = t.iter().map(|m| PlotTicks::format(*m)).collect();
        assert_eq!(texts, ["0", "50", "100"], "{t:?}");
        let t = numbered(PlotTicks { min_label_points: 60.0 }, (-2.0, 122.0), 600.0);
        let texts: Vec<String> = t.iter().map(|m| PlotTicks::format(*m)).collect();
        assert_eq!(texts, ["0", "20", "40", "60", "80", "100", "120"]);
        // Acceleration: ±730 gal over 200 points, at least 30 points apart.
        let a = numbered(PlotTicks { min_label_points: 30.0 }, (-730.0, 730.0), 200.0);
        let texts: Vec<String> = a.iter().map(|m| PlotTicks::format(*m)).collect();
        assert_eq!(texts, ["-500", "0", "500"]);
        let per_point = 1460.0 / 200.0;
        assert!(a.windows(2).all(|w| (w[1].value - w[0].value) / per_point >= 30.0));
    }

    #[test]
    fn small_steps_get_decimals_and_no_minus_zero() {
        let marks = numbered(PlotTicks { min_label_points: 40.0 }, (-0.31, 0.29), 200.0);
        let texts: Vec<String> = marks.iter().map(|m| PlotTicks::format(*m)).collect();
        assert_eq!(texts, ["-0.2", "0", "0.2"]);
        assert!(
            PlotTicks { min_label_points: 40.0 }
                .marks(GridInput {
                    bounds: (0.0, 0.0),
                    base_step_size: 0.0
                })
                .is_empty()
        );
    }
}
