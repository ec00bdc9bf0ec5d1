use std::io::IsTerminal as _;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// A progress bar with simulated time, speed and ETA, drawn only when
/// stderr is a terminal.
pub struct RunProgress {
    bar: Option<ProgressBar>,
    started: Instant,
    duration_secs: f64,
}

impl RunProgress {
    /// A bar for a run of `duration_secs` simulated seconds.
    pub fn new(duration_secs: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(1000);
            bar.set_style(
                ProgressStyle::with_template("{bar:40.cyan/blue} {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar
        });
        Self {
            bar,
            started: Instant::now(),
            duration_secs,
        }
    }

    /// Shows simulated time `time_secs`.
    pub fn update(&self, time_secs: f64) {
        let Some(bar) = &self.bar else {
            return;
        };
        let wall = self.started.elapsed().as_secs_f64();
        let speed = if wall > 0.0 { time_secs / wall } else { 0.0 };
        let eta = if speed > 0.0 {
            (self.duration_secs - time_secs) / speed
        } else {
            f64::NAN
        };
        bar.set_position((1000.0 * time_secs / self.duration_secs) as u64);
        bar.set_message(format!(
            "{time_secs:7.2} / {:.2} s simulated, {speed:.1}× real time, ETA {eta:.0} s",
            self.duration_secs
        ));
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }

    /// Wall time since the start, s.
    pub fn elapsed_secs(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }
}
