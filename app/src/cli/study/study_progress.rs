use std::io::IsTerminal as _;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

/// Progress of a study run: a bar with the ETA on a terminal; elsewhere (a
/// batch job's log) a line at most every 30 s and at the end.
pub struct StudyProgress {
    bar: Option<ProgressBar>,
    started: Instant,
    total: u64,
    state: Mutex<(u64, u64, Instant)>,
    quiet: bool,
}

impl StudyProgress {
    /// Progress over `total` cases.
    pub fn new(total: u64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(total);
            bar.set_style(
                ProgressStyle::with_template("{bar:40.cyan/blue} {pos}/{len} cases, {per_sec}, ETA {eta} {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar
        });
        Self {
            bar,
            started: Instant::now(),
            total,
            state: Mutex::new((0, 0, Instant::now())),
            quiet,
        }
    }

    /// One case more is done; `failed` if it failed.
    pub fn case_done(&self, failed: bool) {
        let Ok(mut state) = self.state.lock() else {
            return;
        };
        state.0 += 1;
        state.1 += u64::from(failed);
        let (done, failures) = (state.0, state.1);
        if let Some(bar) = &self.bar {
            bar.inc(1);
            if failures > 0 {
                bar.set_message(format!("({failures} failed)"));
            }
        } else if !self.quiet && (state.2.elapsed() >= Duration::from_secs(30) || done == self.total) {
            state.2 = Instant::now();
            eprintln!("{}", self.line(done, failures));
        }
    }

    fn line(&self, done: u64, failures: u64) -> String {
        let wall = self.started.elapsed().as_secs_f64();
        let eta = if done > 0 {
            format!("{:.0} s", wall / done as f64 * (self.total - done) as f64)
        } else {
            "unknown".to_owned()
        };
        format!(
            "{done}/{} cases ({failures} failed), {wall:.0} s elapsed, ETA {eta}",
            self.total
        )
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
