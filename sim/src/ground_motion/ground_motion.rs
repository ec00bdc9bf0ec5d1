//! The record type: three acceleration components on one uniform time grid.

use glam::DVec3;

use super::error::GroundMotionError;
use super::jma_intensity::{JmaIntensity, jma_intensity_of};

/// A three-component acceleration record on a uniform time grid.
///
/// Sample `i` of a component is the acceleration at `t = i · dt_secs`. The
/// record is what the floor does (MODEL.md §1: the building is rigid, the floor
/// moves with `a0(t)`), so everything is in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundMotion {
    /// Sampling interval, s.
    pub dt_secs: f64,
    /// m/s², axes [x, y, z]: geographic [east, north, up] as loaded, floor axes
    /// after [`GroundMotion::rotated_onto_floor`].
    /// Components may differ in length (El Centro's do): after a component ends
    /// that axis is still.
    pub components_m_s2: [Vec<f64>; 3],
    /// Human-readable provenance: file paths, or preset and seed.
    pub source: String,
}

impl GroundMotion {
    /// Length in samples of the longest component.
    pub fn len_samples(&self) -> usize {
        self.components_m_s2.iter().map(Vec::len).max().unwrap_or(0)
    }

    /// Floor acceleration at time `t_secs`, m/s², by linear interpolation
    /// (MODEL.md §5).
    ///
    /// Zero before `t = 0`; a component of `n` samples ends at `n · dt`, and
    /// between its last sample and that end it ramps linearly to zero, so the
    /// floor comes to rest without a jump. Never panics: a NaN or negative time,
    /// or an invalid `dt_secs`, gives zero. O(1): the simulator calls this every
    /// integration step.
    pub fn acceleration_at(&self, t_secs: f64) -> DVec3 {
        if t_secs.is_nan() || t_secs < 0.0 || self.dt_secs.is_nan() || self.dt_secs <= 0.0 {
            return DVec3::ZERO;
        }
        let pos = t_secs / self.dt_secs;
        if !pos.is_finite() {
            return DVec3::ZERO;
        }
        // Saturating float-to-int conversion: huge times map to usize::MAX and
        // fall past every component's end. `pos` is finite and not negative,
        // so truncation is its floor, and below 2⁵³ `i as f64` is that floor
        // exactly; above it `pos` is a whole number (and past any record's
        // end). `f64::floor` is a libm call on the baseline x86-64 target, and
        // this runs at every step.
        let i = pos as usize;
        let frac = pos - i as f64;
        let at = |c: &Vec<f64>| -> f64 {
            let Some(&a0) = c.get(i) else {
                return 0.0;
            };
            let a1 = c.get(i.wrapping_add(1)).copied().unwrap_or(0.0);
            a0 + frac * (a1 - a0)
        };
        let [x, y, z] = &self.components_m_s2;
        DVec3::new(at(x), at(y), at(z))
    }

    /// Duration of the longest component, s (`n · dt`).
    pub fn duration_secs(&self) -> f64 {
        self.len_samples() as f64 * self.dt_secs
    }

    /// Sampling rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        1.0 / self.dt_secs
    }

    /// Peak |a| of each component, m/s².
    pub fn pga_m_s2(&self) -> [f64; 3] {
        self.components_m_s2
            .each_ref()
            .map(|c| c.iter().fold(0.0_f64, |m, a| m.max(a.abs())))
    }

    /// |a| of the acceleration vector (triaxial composite) at sample `i`; a
    /// component that has ended counts as zero.
    pub fn composite_at_sample(&self, i: usize) -> f64 {
        let [x, y, z] = self
            .components_m_s2
            .each_ref()
            .map(|c| c.get(i).copied().unwrap_or(0.0));
        (x * x + y * y + z * z).sqrt()
    }

    /// Peak over the samples of the |a| vector (triaxial composite), m/s².
    pub fn composite_peak_m_s2(&self) -> f64 {
        (0..self.len_samples())
            .map(|i| self.composite_at_sample(i))
            .fold(0.0, f64::max)
    }

    /// Time, s, of the sample where the composite is largest (the first one on a tie).
    pub fn composite_peak_time_secs(&self) -> f64 {
        let mut best = (0, 0.0);
        for i in 0..self.len_samples() {
            let c = self.composite_at_sample(i);
            if c > best.1 {
                best = (i, c);
            }
        }
        best.0 as f64 * self.dt_secs
    }

    /// Time of the first *sample* whose composite |a| is at least
    /// `threshold_m_s2`; `None` if no sample reaches it (or the threshold is
    /// NaN). This is the walking trigger of MODEL.md §7 (60 cm/s²).
    pub fn first_time_composite_reaches(&self, threshold_m_s2: f64) -> Option<f64> {
        (0..self.len_samples())
            .find(|&i| self.composite_at_sample(i) >= threshold_m_s2)
            .map(|i| i as f64 * self.dt_secs)
    }

    /// JMA instrumental seismic intensity of the whole record (MODEL.md §5).
    pub fn jma_intensity(&self) -> JmaIntensity {
        let [x, y, z] = &self.components_m_s2;
        jma_intensity_of([x, y, z], self.dt_secs)
    }

    /// The record with every sample multiplied by `factor`.
    pub fn scaled(&self, factor: f64) -> GroundMotion {
        GroundMotion {
            dt_secs: self.dt_secs,
            components_m_s2: self
                .components_m_s2
                .each_ref()
                .map(|c| c.iter().map(|a| a * factor).collect()),
            source: format!("{} scaled by {factor}", self.source),
        }
    }

    /// The record scaled so that the largest single-component peak (any of the
    /// three) equals `target_m_s2`.
    ///
    /// Errors if the record is still or the target is negative or not finite.
    pub fn scaled_to_pga(&self, target_m_s2: f64) -> Result<GroundMotion, GroundMotionError> {
        if !(target_m_s2.is_finite() && target_m_s2 >= 0.0) {
            return Err(self.cannot_scale(format!(
                "target PGA {target_m_s2} m/s² is not a finite non-negative number"
            )));
        }
        let peak = self.pga_m_s2().into_iter().fold(0.0, f64::max);
        if !(peak > 0.0 && peak.is_finite()) {
            return Err(self.cannot_scale(format!("the record's peak is {peak} m/s²")));
        }
        Ok(self.scaled(target_m_s2 / peak))
    }

    /// The record scaled so that its JMA intensity is `target`.
    ///
    /// Exact, not iterative: the JMA filter is linear and the 0.3-s level
    /// scales with the record, so the unrounded intensity becomes
    /// `I0 + 2 log10(s)` for a factor `s`. The factor aims the unrounded value
    /// 0.001 above `target` (kept inside the target's tenth), so the reported
    /// value, which truncates, equals `target` truncated to one decimal; that is
    /// checked on the scaled record, and a mismatch is an error.
    pub fn scaled_to_jma_intensity(&self, target: f64) -> Result<GroundMotion, GroundMotionError> {
        if !target.is_finite() {
            return Err(self.cannot_scale(format!("target intensity {target} is not finite")));
        }
        let current = self.jma_intensity();
        if !current.raw.is_finite() {
            return Err(self.cannot_scale("the record is still (its JMA intensity is undefined)".to_owned()));
        }
        let tenth = (target * 10.0 + 1e-9).floor() / 10.0;
        let aim = (target + 0.001).clamp(tenth + 0.001, tenth + 0.094);
        let factor = 10f64.powf((aim - current.raw) / 2.0);
        let scaled = self.scaled(factor);
        let got = scaled.jma_intensity();
        if (got.value - tenth).abs() > 1e-9 {
            return Err(self.cannot_scale(format!(
                "scaling by {factor} gave intensity {} (raw {}) instead of {tenth}",
                got.value, got.raw
            )));
        }
        Ok(scaled)
    }

    /// The record expressed in floor axes, for a building whose floor +x axis
    /// points `angle_rad` counter-clockwise from geographic east (MODEL.md §1):
    /// `a_x = a_E cos + a_N sin`, `a_y = -a_E sin + a_N cos`, z unchanged.
    ///
    /// The two horizontal outputs mix both inputs, so both get the longer
    /// horizontal length (the shorter one counts as still after it ends).
    pub fn rotated_onto_floor(&self, angle_rad: f64) -> GroundMotion {
        let (sin, cos) = angle_rad.sin_cos();
        let [east, north, up] = &self.components_m_s2;
        let n = east.len().max(north.len());
        let get = |c: &Vec<f64>, i: usize| c.get(i).copied().unwrap_or(0.0);
        let x = (0..n).map(|i| get(east, i) * cos + get(north, i) * sin).collect();
        let y = (0..n).map(|i| -get(east, i) * sin + get(north, i) * cos).collect();
        GroundMotion {
            dt_secs: self.dt_secs,
            components_m_s2: [x, y, up.clone()],
            source: if angle_rad == 0.0 {
                self.source.clone()
            } else {
                format!("{}, floor x at {:.1}° from east", self.source, angle_rad.to_degrees())
            },
        }
    }

    /// The samples whose times lie in `[start_secs, end_secs]`, re-origined so
    /// that the first of them (the first sample at or after `start_secs`) is at
    /// `t = 0`. A start before 0 counts as 0; an empty or inverted window, or a
    /// NaN bound, gives an empty record.
    pub fn windowed(&self, start_secs: f64, end_secs: f64) -> GroundMotion {
        // A sample exactly on a bound counts as inside, even after rounding.
        let eps = 1e-9;
        let range = if self.dt_secs > 0.0 && start_secs <= end_secs && end_secs >= 0.0 {
            let first = (start_secs.max(0.0) / self.dt_secs - eps).ceil();
            let last = (end_secs / self.dt_secs + eps).floor();
            // Saturating conversions keep huge bounds harmless.
            Some((first as usize, (last as usize).saturating_add(1)))
        } else {
            None
        };
        let components_m_s2 = self.components_m_s2.each_ref().map(|c| match range {
            Some((first, end)) if first < c.len() => c[first..end.min(c.len())].to_vec(),
            _ => Vec::new(),
        });
        GroundMotion {
            dt_secs: self.dt_secs,
            components_m_s2,
            source: format!("{}, {start_secs}-{end_secs} s", self.source),
        }
    }

    fn cannot_scale(&self, what: String) -> GroundMotionError {
        GroundMotionError::CannotScale {
            what,
            source_description: self.source.clone(),
        }
    }
}
