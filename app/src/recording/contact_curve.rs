use std::path::Path;

use quakesway_sim::injury::Hit;
use quakesway_sim::operator::ParticleKind;

use super::TIMELINE;
use super::recorded_contacts::{component, decode};

/// A series' rows as read: (time, ns; values).
type SeriesRows = Vec<(i64, Vec<f64>)>;

/// One contact episode's series read back from a recording (see
/// [`super::EntityPaths::contact_series`]), at the rows it was logged at:
/// every step around an impact and its 20 ms pre-roll, the output rate
/// while it rests, and a zero row at its end.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContactCurve {
    /// The episode's name, `<operator>.<particle>--<other>` (perhaps `_2`).
    pub episode: String,
    /// The rows' times, s, ascending.
    pub times_secs: Vec<f64>,
    /// Normal force, N.
    pub normal_n: Vec<f64>,
    /// Tangential (friction) force, N.
    pub tangential_n: Vec<f64>,
    /// Overlap of the parties, mm.
    pub overlap_mm: Vec<f64>,
    /// Closing speed along the normal, m/s (positive when approaching).
    pub closing_speed_m_s: Vec<f64>,
    /// Normal impulse since the start, N·s.
    pub impulse_n_s: Vec<f64>,
}

impl ContactCurve {
    /// The name the recording gives the episodes of these parties, before a
    /// repeat's `_2`: `<operator>.<particle>--<other>`, the other being
    /// `<operator>.<particle>`, an obstacle's name or `floor`.
    pub fn episode_base(operator: &str, particle: ParticleKind, other: &Hit) -> String {
        let other = match other {
            Hit::Operator { operator, particle } => format!("{operator}.{}", particle.name()),
            Hit::Obstacle { obstacle } => obstacle.clone(),
            Hit::Floor => "floor".to_owned(),
        };
        format!("{operator}.{}--{other}", particle.name())
    }

    /// The series of the episode named `base` (or a repeat of it) that
    /// began at `started_secs`, from the recording at `rrd`; `None` if the
    /// recording has no such episode.
    pub fn read(rrd: &Path, base: &str, started_secs: f64) -> anyhow::Result<Option<Self>> {
        let (_, chunks) = decode(rrd)?;
        let timeline = rerun::TimelineName::from(TIMELINE);
        let is_of_base = |name: &str| {
            name == base
                || name
                    .strip_prefix(base)
                    .and_then(|rest| rest.strip_prefix('_'))
                    .is_some_and(|k| k.parse::<u32>().is_ok())
        };
        // episode → leaf → rows (ns, values).
        let mut found: Vec<(String, [SeriesRows; 4])> = Vec::new();
        for chunk in &chunks {
            if chunk.is_static() {
                continue;
            }
            let parts: Vec<String> = chunk
                .entity_path()
                .iter()
                .map(|p| p.unescaped_str().to_owned())
                .collect();
            let [series, contacts, leaf, name] = parts.as_slice() else {
                continue;
            };
            if series != "series" || contacts != "contacts" || !is_of_base(name) {
                continue;
            }
            let Some(k) = ["force", "overlap", "closing_speed", "impulse"]
                .iter()
                .position(|l| l == leaf)
            else {
                continue;
            };
            let Some(id) = component(chunk, "Scalars:scalars") else {
                continue;
            };
            let i = match found.iter().position(|(n, _)| n == name) {
                Some(i) => i,
                None => {
                    found.push((name.clone(), Default::default()));
                    found.len() - 1
                }
            };
            let times = chunk.iter_component_indices(timeline, id).map(|(t, _)| t.as_i64());
            let values = chunk.iter_slices::<f64>(id).map(<[f64]>::to_vec);
            found[i].1[k].extend(times.zip(values));
        }
        let started_ns = (started_secs * 1e9).round() as i64;
        let Some((episode, mut rows)) =
            found
                .into_iter()
                .filter(|(_, rows)| !rows[0].is_empty())
                .min_by_key(|(_, rows)| {
                    rows[0]
                        .iter()
                        .map(|(t, _)| (t - started_ns).abs())
                        .min()
                        .unwrap_or(i64::MAX)
                })
        else {
            return Ok(None);
        };
        for r in &mut rows {
            r.sort_by_key(|(t, _)| *t);
        }
        let value = |rows: &[(i64, Vec<f64>)], t: i64, k: usize| {
            rows.binary_search_by_key(&t, |(at, _)| *at)
                .ok()
                .and_then(|i| rows[i].1.get(k).copied())
                .unwrap_or(f64::NAN)
        };
        let mut curve = Self {
            episode,
            ..Self::default()
        };
        for (t, force) in &rows[0] {
            curve.times_secs.push(*t as f64 * 1e-9);
            curve.normal_n.push(force.first().copied().unwrap_or(f64::NAN));
            curve.tangential_n.push(force.get(1).copied().unwrap_or(f64::NAN));
            curve.overlap_mm.push(value(&rows[1], *t, 0));
            curve.closing_speed_m_s.push(value(&rows[2], *t, 0));
            curve.impulse_n_s.push(value(&rows[3], *t, 0));
        }
        Ok(Some(curve))
    }

    /// The row in effect at `secs`: the last at or before it, if any.
    pub fn row_at(&self, secs: f64) -> Option<usize> {
        self.times_secs.partition_point(|t| *t <= secs + 1e-12).checked_sub(1)
    }

    /// The row after the one in effect at `secs` (or the first).
    pub fn next_row(&self, secs: f64) -> Option<usize> {
        let i = self.times_secs.partition_point(|t| *t <= secs + 1e-12);
        (i < self.times_secs.len()).then_some(i)
    }

    /// The row before the one in effect at `secs`.
    pub fn previous_row(&self, secs: f64) -> Option<usize> {
        self.times_secs.partition_point(|t| *t < secs - 1e-12).checked_sub(1)
    }
}
