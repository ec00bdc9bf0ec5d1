use std::path::{Path, PathBuf};

use anyhow::Context as _;
use rerun::RecordingStreamBuilder;
use rerun::external::re_log_types::{LogMsg, StoreKind};
use rerun::log::{Chunk, ChunkError};

use super::blueprint::{Eye, Focus, send_blueprint};
use super::recorded_contacts::RecordedContacts;

/// Where a viewer opened on a recording starts: the time of a collision and
/// the operator involved (see [`open_viewer`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewFocus {
    /// The time to open at, s of `sim_time`.
    pub secs: f64,
    /// The operator to frame in the 3D view, if any.
    pub operator: Option<String>,
}

impl ViewFocus {
    /// The peak of the contact episode with the largest force in the
    /// recording at `rrd`, and its operator; `None` if it has no contact.
    pub fn worst_in(rrd: &Path) -> anyhow::Result<Option<Self>> {
        let recorded = RecordedContacts::read(rrd)?;
        Ok(recorded.worst().map(|e| Self {
            secs: e.peak_secs,
            operator: Some(e.operator.clone()),
        }))
    }
}

/// Opens a new Rerun viewer of its own (`rerun --new`) on the recording at
/// `rrd`; with `focus`, on the collision: from [`Focus::HALF_WINDOW_SECS`]
/// before the focus to [`Focus::AFTER_SECS`] after it, with a second 3D view
/// following the operator and the time panel looping slowly over the half
/// second around the focus. Returns the file the viewer was started on.
///
/// The viewer of 0.36 takes no start time: a blueprint can set the loop and
/// the speed, but the time cursor starts where the data starts. And a
/// recording holds its own default blueprint, which a viewer would make
/// active too. So the viewer gets a copy of the recording cut to the
/// collision (its static parts whole), without its blueprint and with the
/// focused one, in quakesway's cache folder; the recording itself is never
/// rewritten.
pub fn open_viewer(rrd: &Path, focus: Option<&ViewFocus>) -> anyhow::Result<PathBuf> {
    let shown = match focus {
        None => rrd.to_owned(),
        Some(focus) => focused_copy(rrd, focus)?,
    };
    // `--new`: a viewer of its own. Without it, `rerun FILE` hands the file
    // to whatever viewer already listens on port 9876 and exits.
    std::process::Command::new("rerun")
        .arg("--new")
        .arg(&shown)
        .spawn()
        .with_context(|| format!("could not start the Rerun viewer on {}", shown.display()))?;
    Ok(shown)
}

/// Writes the copy of `rrd` focused on `focus` (see [`open_viewer`]) to
/// quakesway's cache folder and returns its path.
pub fn focused_copy(rrd: &Path, focus: &ViewFocus) -> anyhow::Result<PathBuf> {
    let dir = directories::ProjectDirs::from("", "", "quakesway")
        .map_or_else(std::env::temp_dir, |d| d.cache_dir().to_owned())
        .join("views");
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let stem = rrd.file_stem().map_or("recording".into(), |s| s.to_string_lossy());
    let path = dir.join(format!("{stem}-at-{:.3}s.rrd", focus.secs));
    write_focused_copy(rrd, focus, &path)?;
    Ok(path)
}

/// Writes the copy of `rrd` focused on `focus` (see [`open_viewer`]) to
/// `out`, atomically.
pub fn write_focused_copy(rrd: &Path, focus: &ViewFocus, out: &Path) -> anyhow::Result<()> {
    if !focus.secs.is_finite() || focus.secs < 0.0 {
        anyhow::bail!("the time to open at must be 0 s or later, got {} s", focus.secs);
    }
    let recorded = RecordedContacts::read(rrd)?;
    if let Some(op) = &focus.operator
        && !recorded.operators.iter().any(|o| o == op)
    {
        anyhow::bail!(
            "{} has no operator named {op:?}; it has {}",
            rrd.display(),
            recorded.operators.join(", ")
        );
    }
    let point_m = recorded
        .nearest(focus.secs, focus.operator.as_deref())
        .filter(|e| (e.peak_secs - focus.secs).abs() <= Focus::HALF_WINDOW_SECS)
        .and_then(|e| e.point_m);
    let application_id = recorded
        .messages
        .iter()
        .find_map(|m| match m {
            LogMsg::SetStoreInfo(info) => Some(info.info.store_id.application_id().clone()),
            _ => None,
        })
        .context("the recording names no application")?;
    let (capture, captured) = RecordingStreamBuilder::new(application_id).memory()?;
    let eye = point_m.map_or(Eye::overlooking([0.0, 0.0], [10.0, 10.0]), Eye::close_to);
    send_blueprint(
        &capture,
        &recorded.operators,
        eye,
        Some(&Focus {
            secs: focus.secs,
            operator: focus.operator.clone(),
            point_m,
        }),
        false,
    )?;
    let blueprint: Vec<LogMsg> = captured
        .take()
        .into_iter()
        .filter(|m| m.store_id().kind() == StoreKind::Blueprint || matches!(m, LogMsg::BlueprintActivationCommand(_)))
        .collect();
    let ns = |secs: f64| (secs.max(0.0) * 1e9).round() as i64;
    let window = ns(focus.secs - Focus::HALF_WINDOW_SECS)..=ns(focus.secs + Focus::AFTER_SECS);
    let mut messages = Vec::with_capacity(recorded.messages.len() + blueprint.len());
    for msg in &recorded.messages {
        match msg {
            LogMsg::ArrowMsg(store, arrow) => {
                let chunk = Chunk::from_arrow_msg(arrow)?;
                if let Some(cut) = within(&chunk, &window) {
                    messages.push(LogMsg::ArrowMsg(store.clone(), cut.to_arrow_msg()?));
                }
            }
            other => messages.push(other.clone()),
        }
    }
    messages.extend(blueprint);
    let bytes = re_log_encoding::Encoder::encode(messages.iter().map(Ok::<_, ChunkError>))
        .context("cannot encode the focused recording")?;
    crate::output::write_atomically(out, &bytes)?;
    Ok(())
}

/// The rows of `chunk` within `window_ns` of `sim_time`: a static chunk
/// whole, a chunk without `sim_time` whole, `None` if no row is within.
fn within(chunk: &Chunk, window_ns: &std::ops::RangeInclusive<i64>) -> Option<Chunk> {
    if chunk.is_static() {
        return Some(chunk.clone());
    }
    let Some(times) = chunk.timelines().get(&rerun::TimelineName::from(super::TIMELINE)) else {
        return Some(chunk.clone());
    };
    let times = times.times_raw();
    if !times.is_sorted() {
        // Never from quakesway, whose rows come in time order.
        return Some(chunk.clone());
    }
    let start = times.partition_point(|t| t < window_ns.start());
    let end = times.partition_point(|t| t <= window_ns.end());
    (end > start).then(|| chunk.row_sliced_shallow(start, end - start))
}
