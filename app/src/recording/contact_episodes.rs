use std::collections::{BTreeMap, BTreeSet};

use quakesway_sim::contact::{ActiveContact, ContactKey, ParticleId};
use rerun::{Arrows3D, EntityPath, RecordingStream, Scalars, SeriesLines, TimeColumn};

use super::frame_block::FrameBlock;
use super::palette::{Palette, color};
use super::static_scene::f32x3;
use super::{EntityPaths, TIMELINE};

/// Every contact episode of a run as its own entity (see [`EntityPaths`]):
/// from the step its parties begin to touch to the step they part, a
/// labelled arrow on each body and the series of the contact itself.
///
/// Rows: every step of the episode while it is lively (see
/// [`super::step_triage::StepTriage`]), the output rate while it rests, and
/// a last row of zero force when it ends, with the arrows cleared.
#[derive(Debug)]
pub(crate) struct ContactEpisodes {
    operator_names: Vec<String>,
    obstacle_names: Vec<String>,
    open: BTreeMap<ContactKey, Episode>,
    names_used: BTreeSet<String>,
    seen: Vec<ContactKey>,
}

/// An episode in progress and its rows not yet sent.
#[derive(Debug)]
struct Episode {
    entity: EntityPath,
    /// Its series, in the order of [`SERIES`].
    series: [EntityPath; 4],
    label: String,
    last_secs: Option<f64>,
    last_normal_n: f64,
    impulse_n_s: f64,
    at: Vec<f64>,
    /// Normal and tangential force, N, per row.
    force_n: Vec<f64>,
    overlap_mm: Vec<f64>,
    closing_speed_m_s: Vec<f64>,
    impulse: Vec<f64>,
    arrow_origins: Vec<[f32; 3]>,
    arrow_vectors: Vec<[f32; 3]>,
    arrow_counts: Vec<usize>,
    /// The force last written in a label, N.
    labelled_n: Option<f64>,
    label_at: Vec<f64>,
    labels: Vec<String>,
    label_counts: Vec<usize>,
}

impl ContactEpisodes {
    /// Length of a force arrow per factor of ten in force above
    /// [`Self::ARROW_REFERENCE_N`], m: a 1 kN push is 0.16 m long, the 18 kN
    /// head impact of `console-impact` 0.34 m, so that both stay in view
    /// beside a 1.7 m body; the label gives the magnitude.
    pub const ARROW_M_PER_DECADE: f64 = 0.15;
    /// The force scale of the arrows, N: well below it an arrow is short,
    /// well above it the arrow grows by [`Self::ARROW_M_PER_DECADE`] per
    /// factor of ten (the length is `per_decade · log10(1 + F / reference)`).
    pub const ARROW_REFERENCE_N: f64 = 100.0;
    /// Longest arrow, m.
    pub const ARROW_MAX_M: f64 = 0.6;

    /// Episodes of a run with these operators and obstacles (walls and
    /// furniture, in obstacle-set order).
    pub fn new(operator_names: Vec<String>, obstacle_names: Vec<String>) -> Self {
        Self {
            operator_names,
            obstacle_names,
            open: BTreeMap::new(),
            names_used: BTreeSet::new(),
            seen: Vec::new(),
        }
    }

    /// The arrow length for a force of `force_n`, m.
    pub fn arrow_length_m(force_n: f64) -> f64 {
        (Self::ARROW_M_PER_DECADE * (1.0 + force_n.max(0.0) / Self::ARROW_REFERENCE_N).log10()).min(Self::ARROW_MAX_M)
    }

    /// Logs the contacts of `block`'s frames.
    pub fn log_block(&mut self, rec: &RecordingStream, block: &FrameBlock) -> anyhow::Result<()> {
        for f in 0..block.len() {
            if block.pre_roll[f] {
                continue;
            }
            let secs = block.times_secs[f];
            let output = block.on_output_rate[f];
            let (contacts, lively) = block.contacts_of(f);
            self.seen.clear();
            for (c, lively) in contacts.iter().zip(lively) {
                self.seen.push(c.key);
                let new = !self.open.contains_key(&c.key);
                if new {
                    let episode = self.start(rec, c.key)?;
                    self.open.insert(c.key, episode);
                }
                if let Some(e) = self.open.get_mut(&c.key) {
                    e.step(secs, c, new || output || *lively, output);
                }
            }
            // Those not seen in this frame have ended.
            let ended: Vec<ContactKey> = self.open.keys().filter(|k| !self.seen.contains(k)).copied().collect();
            for key in ended {
                if let Some(mut e) = self.open.remove(&key) {
                    e.end(secs);
                    e.send(rec)?;
                }
            }
        }
        for e in self.open.values_mut() {
            e.send(rec)?;
        }
        Ok(())
    }

    /// Ends every open episode at `secs` (the end of the run).
    pub fn finish(&mut self, rec: &RecordingStream, secs: f64) -> anyhow::Result<()> {
        for (_, mut e) in std::mem::take(&mut self.open) {
            e.end(secs);
            e.send(rec)?;
        }
        Ok(())
    }

    fn particle(&self, p: ParticleId) -> String {
        let name = self.operator_names.get(p.operator as usize).map_or("?", String::as_str);
        format!("{name}.{}", p.kind.name())
    }

    /// A new episode of `key`: its entity, named after its parties (a
    /// second episode of the same parties gets `_2`, and so on), with the
    /// styles of its series.
    fn start(&mut self, rec: &RecordingStream, key: ContactKey) -> anyhow::Result<Episode> {
        let first = self.particle(key.first());
        let (other, other_label) = match key {
            ContactKey::Pair(_, b) => (self.particle(b), self.particle(b)),
            ContactKey::Obstacle(_, o) => {
                let name = self.obstacle_names.get(o as usize).cloned().unwrap_or_default();
                (name.clone(), format!("\"{name}\""))
            }
            ContactKey::Floor(_) => ("floor".to_owned(), "floor".to_owned()),
        };
        let base = format!("{first}--{other}");
        let mut name = base.clone();
        let mut k = 1;
        while self.names_used.contains(&name) {
            k += 1;
            name = format!("{base}_{k}");
        }
        self.names_used.insert(name.clone());
        let entity = EntityPaths::contact(&name);
        let colour = color(Palette::contact(key.pair_kind()));
        rec.log_static(
            entity.clone(),
            &Arrows3D::update_fields()
                .with_radii([ARROW_RADIUS_M])
                .with_colors([colour]),
        )?;
        for (leaf, names) in [
            ("force", vec!["normal force (N)", "tangential force (N)"]),
            ("overlap", vec!["overlap (mm)"]),
            ("closing_speed", vec!["closing speed (m/s)"]),
            ("impulse", vec!["normal impulse (N·s)"]),
        ] {
            rec.log_static(
                EntityPaths::contact_series(leaf, &name),
                &SeriesLines::new().with_names(names.iter().map(|n| format!("{name}: {n}"))),
            )?;
        }
        Ok(Episode {
            series: SERIES.map(|leaf| EntityPaths::contact_series(leaf, &name)),
            entity,
            label: format!("{first} ↔ {other_label}"),
            last_secs: None,
            last_normal_n: 0.0,
            impulse_n_s: 0.0,
            at: Vec::new(),
            force_n: Vec::new(),
            overlap_mm: Vec::new(),
            closing_speed_m_s: Vec::new(),
            impulse: Vec::new(),
            arrow_origins: Vec::new(),
            arrow_vectors: Vec::new(),
            arrow_counts: Vec::new(),
            labelled_n: None,
            label_at: Vec::new(),
            labels: Vec::new(),
            label_counts: Vec::new(),
        })
    }
}

/// The series of an episode (see [`EntityPaths::contact_series`]).
const SERIES: [&str; 4] = ["force", "overlap", "closing_speed", "impulse"];

/// Shaft radius of a contact arrow, m.
const ARROW_RADIUS_M: f32 = 0.012;

impl Episode {
    /// One step of the contact `c` at `secs`; `logged` says whether it gets a row.
    fn step(&mut self, secs: f64, c: &ActiveContact, logged: bool, output: bool) {
        let normal_n = c.force_n.dot(c.normal);
        if let Some(last) = self.last_secs {
            // Trapezoids over the steps seen: every step while lively, the
            // output rate while the force rests steady.
            self.impulse_n_s += 0.5 * (normal_n + self.last_normal_n) * (secs - last);
        }
        self.last_secs = Some(secs);
        self.last_normal_n = normal_n;
        if !logged {
            return;
        }
        let tangential_n = (c.force_n - normal_n * c.normal).length();
        self.at.push(secs);
        self.force_n.extend([normal_n, tangential_n]);
        self.overlap_mm.push(c.overlap_m * 1e3);
        self.closing_speed_m_s.push(c.closing_speed_m_s);
        self.impulse.push(self.impulse_n_s);
        let magnitude_n = c.force_n.length();
        let direction = c.force_n.try_normalize().unwrap_or(c.normal);
        let arrow = direction * ContactEpisodes::arrow_length_m(magnitude_n);
        let origin = f32x3(c.point_m.to_array());
        let pair = matches!(c.key, ContactKey::Pair(..));
        self.arrow_origins.push(origin);
        self.arrow_vectors.push(f32x3(arrow.to_array()));
        if pair {
            // The other body feels the opposite force (Newton's third law).
            self.arrow_origins.push(origin);
            self.arrow_vectors.push(f32x3((-arrow).to_array()));
        }
        self.arrow_counts.push(if pair { 2 } else { 1 });
        // The label is text, the most bytes of a row: written again only
        // when the magnitude it gives is 5 % off, and at the output rate
        // (the viewer shows the latest label with each arrow).
        if output || self.labelled_n.is_none_or(|l| (magnitude_n - l).abs() > 0.05 * l) {
            self.labelled_n = Some(magnitude_n);
            self.label_at.push(secs);
            self.labels
                .push(format!("{} {:.1} kN", self.label, magnitude_n / 1000.0));
            if pair {
                self.labels.push(String::new());
            }
            self.label_counts.push(if pair { 2 } else { 1 });
        }
    }

    /// The contact ended at `secs`: a last row of zero force, and no arrows.
    fn end(&mut self, secs: f64) {
        self.at.push(secs);
        self.force_n.extend([0.0, 0.0]);
        self.overlap_mm.push(0.0);
        self.closing_speed_m_s.push(0.0);
        self.impulse.push(self.impulse_n_s);
        self.arrow_counts.push(0);
        self.label_at.push(secs);
        self.label_counts.push(0);
    }

    /// Sends the rows gathered, and forgets them.
    fn send(&mut self, rec: &RecordingStream) -> anyhow::Result<()> {
        if self.at.is_empty() {
            return Ok(());
        }
        let n = self.at.len();
        let times = || TimeColumn::new_duration_secs(TIMELINE, self.at.iter().copied());
        rec.send_columns(
            self.entity.clone(),
            [times()],
            Arrows3D::update_fields()
                .with_origins(std::mem::take(&mut self.arrow_origins))
                .with_vectors(std::mem::take(&mut self.arrow_vectors))
                .columns(std::mem::take(&mut self.arrow_counts))?,
        )?;
        if !self.label_at.is_empty() {
            rec.send_columns(
                self.entity.clone(),
                [TimeColumn::new_duration_secs(TIMELINE, self.label_at.drain(..))],
                Arrows3D::update_fields()
                    .with_labels(std::mem::take(&mut self.labels))
                    .columns(std::mem::take(&mut self.label_counts))?,
            )?;
        }
        for (entity, values, width) in [
            (&self.series[0], std::mem::take(&mut self.force_n), 2),
            (&self.series[1], std::mem::take(&mut self.overlap_mm), 1),
            (&self.series[2], std::mem::take(&mut self.closing_speed_m_s), 1),
            (&self.series[3], std::mem::take(&mut self.impulse), 1),
        ] {
            rec.send_columns(
                entity.clone(),
                [times()],
                Scalars::new(values).columns(std::iter::repeat_n(width, n))?,
            )?;
        }
        self.at.clear();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::ContactEpisodes;

    #[test]
    fn arrows_grow_by_decades_and_are_capped() {
        assert_eq!(ContactEpisodes::arrow_length_m(0.0), 0.0);
        let one_kn = ContactEpisodes::arrow_length_m(1000.0);
        assert!((one_kn - 0.15 * 11f64.log10()).abs() < 1e-12, "{one_kn}");
        let head_impact = ContactEpisodes::arrow_length_m(18_400.0);
        assert!(head_impact > one_kn && head_impact < 0.4, "{head_impact}");
        assert_eq!(ContactEpisodes::arrow_length_m(1e9), ContactEpisodes::ARROW_MAX_M);
    }
}
