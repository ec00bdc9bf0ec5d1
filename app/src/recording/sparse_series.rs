/// Which rows of a series that is mostly zero a recording logs: every row
/// that is not zero, the zero row just before each run of them and the zero
/// row just after. A line plot of that is the plot of every row (a zero row
/// is followed by zeros until the row before the next run), the peaks are all
/// there, and a series that is zero throughout logs nothing.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct SparseSeries {
    /// Whether the last row seen was not zero.
    shown: bool,
    /// The time of the last zero row seen and not logged, s.
    unlogged_secs: Option<f64>,
}

impl SparseSeries {
    /// Offers the row at `secs` with `values`, the next after those offered
    /// before; appends to `at` and `logged` the rows to log for it.
    pub fn offer<const N: usize>(&mut self, secs: f64, values: [f64; N], at: &mut Vec<f64>, logged: &mut Vec<f64>) {
        let nonzero = values.iter().any(|v| *v != 0.0);
        if nonzero
            && !self.shown
            && let Some(before) = self.unlogged_secs
        {
            at.push(before);
            logged.extend([0.0; N]);
        }
        if nonzero || self.shown {
            at.push(secs);
            logged.extend(values);
            self.unlogged_secs = None;
        } else {
            self.unlogged_secs = Some(secs);
        }
        self.shown = nonzero;
    }
}

#[cfg(test)]
mod tests {
    use super::SparseSeries;

    #[test]
    fn only_the_non_zero_rows_and_the_zeros_around_them_are_logged() {
        let rows = [0.0, 0.0, 0.0, 5.0, 7.0, 0.0, 0.0, 0.0, 2.0, 0.0];
        let mut series = SparseSeries::default();
        let (mut at, mut logged) = (Vec::new(), Vec::new());
        for (i, v) in rows.iter().enumerate() {
            series.offer(i as f64, [*v], &mut at, &mut logged);
        }
        assert_eq!(at, [2.0, 3.0, 4.0, 5.0, 7.0, 8.0, 9.0]);
        assert_eq!(logged, [0.0, 5.0, 7.0, 0.0, 0.0, 2.0, 0.0]);

        let mut quiet = SparseSeries::default();
        let (mut at, mut logged) = (Vec::new(), Vec::new());
        for i in 0..100 {
            quiet.offer(f64::from(i), [0.0, 0.0], &mut at, &mut logged);
        }
        assert!(at.is_empty() && logged.is_empty(), "an all-zero series logs nothing");
    }
}
