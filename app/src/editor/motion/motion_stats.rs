use std::path::Path;

use quakesway_sim::ground_motion::{GroundMotion, JmaIntensity};
use quakesway_sim::scenario::{GroundMotionSource, GroundMotionSpec};

/// What the ground-motion panel shows of a record, in gal, with the plot
/// decimated to a few thousand points.
#[derive(Clone, Debug)]
pub struct MotionStats {
    /// Where it came from.
    pub source: String,
    /// Duration, s.
    pub duration_secs: f64,
    /// Peak of each floor axis x, y, z, gal.
    pub pga_gal: [f64; 3],
    /// Peak of the triaxial composite, gal.
    pub composite_peak_gal: f64,
    /// JMA instrumental intensity of the motion as run.
    pub jma: JmaIntensity,
    /// When the composite first reaches the walking threshold, s.
    pub trigger_secs: Option<f64>,
    /// The walking threshold the trigger is for, gal.
    pub threshold_gal: f64,
    /// `(t, a)` points of x, y, z and the composite, gal.
    pub plot: [Vec<[f64; 2]>; 4],
}

/// Points per plotted line at most: more than a panel has pixels.
const PLOT_POINTS: usize = 3000;

impl MotionStats {
    /// Loads the motion `spec` describes, as a run uses it.
    pub fn compute(spec: &GroundMotionSpec, base: &Path, threshold_gal: f64) -> anyhow::Result<Self> {
        let motion = motion_as_run(spec, base)?;
        let [x, y, z] = &motion.components_m_s2;
        let n = motion.len_samples();
        let composite: Vec<f64> = (0..n).map(|i| motion.composite_at_sample(i)).collect();
        let dt = motion.dt_secs;
        let pga = motion.pga_m_s2();
        Ok(Self {
            source: motion.source.clone(),
            duration_secs: motion.duration_secs(),
            pga_gal: pga.map(|a| a * 100.0),
            composite_peak_gal: composite.iter().fold(0.0_f64, |m, a| m.max(*a)) * 100.0,
            jma: motion.jma_intensity(),
            trigger_secs: motion.first_time_composite_reaches(threshold_gal * 0.01),
            threshold_gal,
            plot: [
                decimate(x, dt),
                decimate(y, dt),
                decimate(z, dt),
                decimate(&composite, dt),
            ],
        })
    }
}

/// The motion after scaling, rotation onto the floor and windowing, exactly
/// as a run uses it.
pub fn motion_as_run(spec: &GroundMotionSpec, base: &Path) -> anyhow::Result<GroundMotion> {
    if let GroundMotionSource::Record { files, .. } = &spec.source
        && files.is_empty()
    {
        anyhow::bail!("no record file chosen");
    }
    Ok(spec.load(base)?)
}

/// At most [`PLOT_POINTS`] points: per bucket, the sample of largest
/// magnitude, so peaks survive the thinning.
fn decimate(samples: &[f64], dt: f64) -> Vec<[f64; 2]> {
    let bucket = samples.len().div_ceil(PLOT_POINTS).max(1);
    samples
        .chunks(bucket)
        .enumerate()
        .map(|(k, chunk)| {
            let (j, a) =
                chunk.iter().enumerate().fold(
                    (0, 0.0_f64),
                    |best, (j, a)| if a.abs() > best.1.abs() { (j, *a) } else { best },
                );
            [((k * bucket + j) as f64) * dt, a * 100.0]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::decimate;

    #[test]
    fn decimation_keeps_the_peak() {
        let mut samples = vec![0.0; 10_000];
        samples[4321] = -2.0;
        let points = decimate(&samples, 0.01);
        assert!(points.len() <= super::PLOT_POINTS);
        assert!(points.iter().any(|p| p[1] == -200.0 && (p[0] - 43.21).abs() < 1e-9));
    }
}
