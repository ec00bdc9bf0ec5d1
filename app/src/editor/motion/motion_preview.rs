use std::path::PathBuf;
use std::sync::Arc;

use crossbeam_channel::{Receiver, bounded};
use quakesway_sim::scenario::GroundMotionSpec;

use super::MotionStats;

/// The ground motion of the document, loaded on a background thread when its
/// description changes (a synthetic record takes a moment to generate, a
/// record file to read), so the panel never blocks the UI.
#[derive(Debug, Default)]
pub struct MotionPreview {
    key: Option<(GroundMotionSpec, PathBuf, u64)>,
    pending: Option<Receiver<Result<MotionStats, String>>>,
    /// The latest result: the stats, or why there are none.
    pub current: Option<Result<Arc<MotionStats>, String>>,
}

impl MotionPreview {
    /// Asks for the stats of `spec` (relative to `base`) with walking
    /// threshold `threshold_gal`; starts loading if that is new.
    pub fn request(
        &mut self,
        spec: &GroundMotionSpec,
        base: PathBuf,
        threshold_gal: f64,
        repaint: impl Fn() + Send + 'static,
    ) {
        let key = (spec.clone(), base.clone(), threshold_gal.to_bits());
        if self.key.as_ref() == Some(&key) {
            return;
        }
        self.key = Some(key);
        let (tx, rx) = bounded(1);
        let spec = spec.clone();
        let spawned = std::thread::Builder::new()
            .name("quakesway-motion".to_owned())
            .spawn(move || {
                let stats = MotionStats::compute(&spec, &base, threshold_gal).map_err(|e| format!("{e:#}"));
                // A newer request may have replaced this one; then nobody listens.
                let _ = tx.send(stats);
                repaint();
            });
        match spawned {
            Ok(_) => self.pending = Some(rx),
            Err(e) => self.current = Some(Err(format!("cannot start loading: {e}"))),
        }
    }

    /// Takes in a finished load.
    pub fn poll(&mut self) {
        if let Some(rx) = &self.pending
            && let Ok(result) = rx.try_recv()
        {
            self.current = Some(result.map(Arc::new));
            self.pending = None;
        }
    }

    /// Whether a load is under way.
    pub fn is_loading(&self) -> bool {
        self.pending.is_some()
    }

    /// The stats, when loaded.
    pub fn stats(&self) -> Option<&Arc<MotionStats>> {
        self.current.as_ref().and_then(|r| r.as_ref().ok())
    }
}
