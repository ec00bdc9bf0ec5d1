use std::path::Path;

use anyhow::Context as _;
use re_log_encoding::DecoderApp;
use rerun::external::re_log_types::{LogMsg, StoreKind};
use rerun::log::Chunk;

use super::TIMELINE;

/// A point's rows as read: (time, ns; position, m).
type PointRows = Vec<(i64, [f32; 3])>;

/// What `quakesway view` needs of a recording: its messages, its operators
/// and its contact episodes with their peaks, read back from an `.rrd`.
pub(crate) struct RecordedContacts {
    /// Every message of the recording store, in file order (its own
    /// blueprint left out).
    pub messages: Vec<LogMsg>,
    /// The operators, in recording order.
    pub operators: Vec<String>,
    /// The contact episodes.
    pub episodes: Vec<RecordedEpisode>,
}

/// One contact episode of a recording (see [`super::EntityPaths::contact`]).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RecordedEpisode {
    /// Its name, `<operator>.<particle>--<other>`.
    pub name: String,
    /// The operator whose particle it is.
    pub operator: String,
    /// Largest force, N: the magnitude of the normal and tangential force,
    /// as the run's summary gives a contact's peak.
    pub peak_force_n: f64,
    /// When it came, s.
    pub peak_secs: f64,
    /// Where the contact was then, m.
    pub point_m: Option<[f64; 3]>,
}

impl RecordedContacts {
    /// Reads the recording at `path`.
    pub fn read(path: &Path) -> anyhow::Result<Self> {
        let (messages, chunks) = decode(path)?;
        let mut operators = Vec::new();
        let mut force: Vec<(String, Vec<(i64, f64)>)> = Vec::new();
        let mut origins: Vec<(String, PointRows)> = Vec::new();
        let timeline = rerun::TimelineName::from(TIMELINE);
        for chunk in &chunks {
            let parts: Vec<String> = chunk
                .entity_path()
                .iter()
                .map(|p| p.unescaped_str().to_owned())
                .collect();
            let parts: Vec<&str> = parts.iter().map(String::as_str).collect();
            match parts.as_slice() {
                ["world", "room", "operators", name, "body"] if !operators.iter().any(|o| o == name) => {
                    operators.push((*name).to_owned());
                }
                ["series", "contacts", "force", episode] if !chunk.is_static() => {
                    let Some(id) = component(chunk, "Scalars:scalars") else {
                        continue;
                    };
                    let times = chunk.iter_component_indices(timeline, id).map(|(t, _)| t.as_i64());
                    let magnitude = chunk
                        .iter_slices::<f64>(id)
                        .map(|v| v.iter().map(|f| f * f).sum::<f64>().sqrt());
                    entry(&mut force, episode).extend(times.zip(magnitude));
                }
                ["world", "room", "contacts", episode] if !chunk.is_static() => {
                    let Some(id) = component(chunk, "Arrows3D:origins") else {
                        continue;
                    };
                    let times = chunk.iter_component_indices(timeline, id).map(|(t, _)| t.as_i64());
                    let first = chunk.iter_slices::<[f32; 3]>(id).map(|v| v.first().copied());
                    entry(&mut origins, episode).extend(times.zip(first).filter_map(|(t, p)| Some((t, p?))));
                }
                _ => {}
            }
        }
        let episodes = force
            .into_iter()
            .filter_map(|(name, rows)| {
                let (peak_ns, peak_force_n) = rows.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1))?;
                let point_m = origins
                    .iter()
                    .find(|(n, _)| *n == name)
                    .and_then(|(_, rows)| rows.iter().min_by_key(|(t, _)| (t - peak_ns).abs()))
                    .map(|(_, p)| p.map(f64::from));
                let operator = name.split_once("--")?.0.rsplit_once('.')?.0.to_owned();
                Some(RecordedEpisode {
                    operator,
                    peak_force_n,
                    peak_secs: peak_ns as f64 * 1e-9,
                    point_m,
                    name,
                })
            })
            .collect();
        Ok(Self {
            messages,
            operators,
            episodes,
        })
    }

    /// The episode with the largest peak force, if any.
    pub fn worst(&self) -> Option<&RecordedEpisode> {
        self.episodes
            .iter()
            .max_by(|a, b| a.peak_force_n.total_cmp(&b.peak_force_n))
    }

    /// The episode of `operator` (any, without one) nearest in time to `secs`.
    pub fn nearest(&self, secs: f64, operator: Option<&str>) -> Option<&RecordedEpisode> {
        self.episodes
            .iter()
            .filter(|e| operator.is_none_or(|o| e.operator == o))
            .min_by(|a, b| (a.peak_secs - secs).abs().total_cmp(&(b.peak_secs - secs).abs()))
    }
}

/// The messages of the recording store of the `.rrd` at `path` (its
/// blueprint left out), in file order, and their data chunks.
pub(crate) fn decode(path: &Path) -> anyhow::Result<(Vec<LogMsg>, Vec<Chunk>)> {
    let file = std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let decoder = DecoderApp::decode_eager(std::io::BufReader::new(file))
        .with_context(|| format!("{} is not a Rerun recording", path.display()))?;
    let mut messages = Vec::new();
    let mut chunks = Vec::new();
    for msg in decoder {
        let msg = msg.with_context(|| format!("{} is damaged", path.display()))?;
        if msg.store_id().kind() == StoreKind::Blueprint || matches!(msg, LogMsg::BlueprintActivationCommand(_)) {
            continue;
        }
        if let LogMsg::ArrowMsg(_, arrow) = &msg {
            chunks.push(
                Chunk::from_arrow_msg(arrow).with_context(|| format!("{} holds a damaged chunk", path.display()))?,
            );
        }
        messages.push(msg);
    }
    Ok((messages, chunks))
}

pub(crate) fn component(chunk: &Chunk, name: &str) -> Option<rerun::ComponentIdentifier> {
    chunk
        .component_descriptors()
        .find(|d| d.component.as_str() == name)
        .map(|d| d.component)
}

fn entry<'a, T>(list: &'a mut Vec<(String, Vec<T>)>, name: &str) -> &'a mut Vec<T> {
    let i = match list.iter().position(|(n, _)| n == name) {
        Some(i) => i,
        None => {
            list.push((name.to_owned(), Vec::new()));
            list.len() - 1
        }
    };
    &mut list[i].1
}
