use std::sync::mpsc::{Receiver, SyncSender};

use anyhow::Context as _;
use glam::{DVec2, DVec3};
use quakesway_sim::ground_motion::GroundDisplacement;
use quakesway_sim::injury::Severity;
use quakesway_sim::operator::ParticleKind;
use quakesway_sim::runner::{Event, EventKind, OperatorFrame, OperatorSummary, Summary};
use rerun::{
    Capsules3D, Ellipsoids3D, EntityPath, Points3D, Quaternion, RecordingStream, Scalars, SerializedComponentColumn,
    TextDocument, TextLog, TextLogLevel, TimeColumn, Transform3D,
};

use super::arrow_columns::ArrowColumns;
use super::blueprint::send_default_blueprint;
use super::contact_episodes::ContactEpisodes;
use super::frame_block::FrameBlock;
use super::operator_track::OperatorTrack;
use super::palette::{Palette, color};
use super::static_scene::{StaticScene, f32x3};
use super::worker_message::WorkerMessage;
use super::{EntityPaths, RecordingOptions, TIMELINE};
use crate::output::{hic_text, text_summary};

/// The recording thread: turns frame blocks into columns for the Rerun SDK.
///
/// What changes rarely is logged only when it changes (the viewer shows the
/// latest value at any time): an operator's colour, a contact's arrows. The
/// series that are mostly zero (contact forces, floor impacts, the free-head
/// acceleration) have only their non-zero rows and the zeros around them
/// ([`SparseSeries`](super::sparse_series::SparseSeries)), so that a plot is
/// the same as with every row; every contact episode is its own entity
/// ([`ContactEpisodes`]).
pub(crate) struct RecordingWorker {
    rec: RecordingStream,
    options: RecordingOptions,
    operators: Vec<OperatorTrack>,
    displacement: Option<GroundDisplacement>,
    episodes: ContactEpisodes,
    frames: u64,
}

/// One operator's rows in a block: frame index and state.
type Rows<'a> = Vec<(usize, &'a OperatorFrame)>;

impl RecordingWorker {
    /// A worker logging to `rec`.
    pub fn new(rec: RecordingStream, options: RecordingOptions) -> Self {
        Self {
            rec,
            options,
            operators: Vec::new(),
            displacement: None,
            episodes: ContactEpisodes::new(Vec::new(), Vec::new()),
            frames: 0,
        }
    }

    /// Logs every message until the channel closes, handing emptied blocks
    /// back on `recycle`; then closes the recording stream (which hands every
    /// message to its sink). Returns the number of frames logged.
    pub fn run(mut self, rx: Receiver<WorkerMessage>, recycle: SyncSender<FrameBlock>) -> anyhow::Result<u64> {
        while let Ok(msg) = rx.recv() {
            match msg {
                WorkerMessage::Begin(scene) => self.begin(&scene)?,
                WorkerMessage::Block(mut block) => {
                    self.block(&block)?;
                    block.clear();
                    // A full return queue just lets the block go.
                    let _ = recycle.try_send(block);
                }
                WorkerMessage::End(summary) => self.end(&summary)?,
            }
        }
        let frames = self.frames;
        drop(self.rec);
        Ok(frames)
    }

    fn begin(&mut self, scene: &StaticScene) -> anyhow::Result<()> {
        let names = scene.operator_names();
        self.rec.send_recording_name(
            self.options
                .recording_name
                .clone()
                .unwrap_or_else(|| scene.name.clone()),
        )?;
        if self.options.blueprint {
            send_default_blueprint(&self.rec, &names, scene.eye()).context("cannot send the blueprint")?;
        }
        let displacement = GroundDisplacement::of(&scene.ground_motion);
        scene
            .log(&self.rec, &self.options, &displacement)
            .context("cannot log the room")?;
        self.displacement = self.options.absolute_view.then_some(displacement);
        self.operators = scene.operators.iter().map(OperatorTrack::new).collect();
        self.episodes = ContactEpisodes::new(names, scene.boxes.iter().map(|b| b.name.clone()).collect());
        Ok(())
    }

    fn end(&mut self, summary: &Summary) -> anyhow::Result<()> {
        self.episodes.finish(&self.rec, summary.duration_secs)?;
        self.rec
            .log_static(EntityPaths::SUMMARY, &TextDocument::new(text_summary(summary)))?;
        for op in &summary.operators {
            self.findings(op)
                .with_context(|| format!("cannot log the injury findings of {}", op.name))?;
        }
        Ok(())
    }

    /// An operator's injury findings (MODEL.md §8): a line in the findings
    /// log at each finding's time, and a marker where the head or hip hit.
    /// Known only once the run is over, so logged at its end, back in time.
    fn findings(&self, op: &OperatorSummary) -> anyhow::Result<()> {
        let injury = &op.injury;
        let timeline = injury.timeline();
        if !timeline.is_empty() {
            let level = TextLogLevel::from(severity_level(injury.severity));
            self.rec.send_columns(
                EntityPath::from(EntityPaths::FINDINGS),
                [time_column(timeline.iter().map(|(t, _)| *t))],
                TextLog::update_fields()
                    .with_many_text(timeline.iter().map(|(_, label)| format!("{}: {label}", op.name)))
                    .with_many_level(std::iter::repeat_n(level, timeline.len()))
                    .columns_of_unit_batches()?,
            )?;
        }
        let colour = color(Palette::severity(injury.severity));
        let mut markers = Vec::new();
        if let Some(h) = &injury.head {
            let label = format!("{}: head ↔ {} HIC15 {}", op.name, h.hit, hic_text(h.hic15));
            markers.push((ParticleKind::Head, h.secs, h.point_m, label));
        }
        if let Some(h) = &injury.hip {
            let label = format!("{}: hip ↔ {} {:.1} kN", op.name, h.hit, h.peak_force_n / 1000.0);
            markers.push((ParticleKind::Hip, h.secs, h.point_m, label));
        }
        for (particle, secs, point_m, label) in markers {
            self.rec.send_columns(
                EntityPaths::finding(&op.name, particle),
                [time_column([secs])],
                Points3D::update_fields()
                    .with_positions([f32x3(point_m)])
                    .with_radii([FINDING_RADIUS_M])
                    .with_colors([colour])
                    .with_labels([label])
                    .columns_of_unit_batches()?,
            )?;
        }
        Ok(())
    }

    fn block(&mut self, block: &FrameBlock) -> anyhow::Result<()> {
        if !block.events.is_empty() {
            self.events(&block.events)?;
        }
        let n = block.len();
        if n == 0 || self.operators.len() != block.operator_count {
            return Ok(());
        }
        let mut rows: Vec<Rows<'_>> = vec![Vec::new(); self.operators.len()];
        for f in 0..n {
            for (i, o) in block.entries_of(f) {
                rows[*i].push((f, o));
            }
        }
        for (op, rows) in rows.iter().enumerate() {
            if !rows.is_empty() {
                self.operator(block, op, rows)
                    .with_context(|| format!("cannot log operator {op}"))?;
            }
        }
        self.episodes.log_block(&self.rec, block)?;
        if let Some(d) = &self.displacement {
            let translations = block.times_secs.iter().map(|&t| f32x3(d.at(t).to_array()));
            self.rec.send_columns(
                EntityPaths::ROOM,
                [time_column(block.times_secs.iter().copied())],
                Transform3D::update_fields()
                    .with_many_translation(translations)
                    .columns_of_unit_batches()?,
            )?;
        }
        self.frames += n as u64;
        // Wait until the SDK's threads have encoded the block, so that the
        // recording keeps to one core and leaves the other to the
        // simulation. A failure here is the sink's, which reports it itself
        // at the end (a file that cannot be written, a viewer that is gone).
        let _ = self.rec.flush_blocking();
        Ok(())
    }

    fn operator(&mut self, block: &FrameBlock, op: usize, rows: &Rows<'_>) -> anyhow::Result<()> {
        let times = time_column(rows.iter().map(|(f, _)| block.times_secs[*f]));
        let state = &mut self.operators[op];
        let rec = &self.rec;
        let frames = || rows.iter().map(|(_, o)| *o);

        // The body: legs (foot to hip) and trunk (hip to neck) as capsules
        // and the head as a sphere; and, translucent, the contact spheres.
        let n = rows.len();
        let mut lengths = Vec::with_capacity(2 * n);
        let mut translations = Vec::with_capacity(2 * n);
        let mut quaternions = Vec::with_capacity(2 * n);
        let mut heads = Vec::with_capacity(n);
        for o in frames() {
            let [head, hip, foot] = o.particle_m;
            let up = (head - hip).try_normalize().unwrap_or(DVec3::Z);
            let neck = head - state.head_radius_m * up;
            for (start, end) in [(foot, hip), (hip, neck)] {
                let (length, translation, quaternion) = capsule(start, end);
                lengths.push(length);
                translations.push(translation);
                quaternions.push(quaternion);
            }
            heads.push(f32x3(head.to_array()));
        }
        let columns: Vec<SerializedComponentColumn> = Capsules3D::update_fields()
            .with_lengths(lengths)
            .with_translations(translations)
            .with_quaternions(quaternions)
            .columns(std::iter::repeat_n(2, n))?
            .chain(
                Ellipsoids3D::update_fields()
                    .with_centers(heads)
                    .columns_of_unit_batches()?,
            )
            .collect();
        rec.send_columns(state.body.clone(), [times.clone()], columns)?;
        let points: Vec<f32> = frames()
            .flat_map(|o| o.particle_m.map(|p| f32x3(p.to_array())))
            .flatten()
            .collect();
        rec.send_columns(
            state.contact_spheres.clone(),
            [times],
            [ArrowColumns::vec3(points, 3, Ellipsoids3D::descriptor_centers())?],
        )?;

        // The free-head acceleration and the contact forces: the rows that
        // are not zero and the zeros around them (see `SparseSeries`); in
        // contact, every step the operator is logged, so the peaks that
        // HIC15 and the 3 ms clip are judged on are all there.
        let mut at = Vec::new();
        let mut values = Vec::new();
        for (f, o) in rows {
            state
                .head_acceleration_rows
                .offer(block.times_secs[*f], [o.head_acceleration_g], &mut at, &mut values);
        }
        if !at.is_empty() {
            rec.send_columns(
                state.head_acceleration.clone(),
                [time_column(at)],
                [ArrowColumns::scalars(values, 1)?],
            )?;
        }
        for k in 0..3 {
            let mut at = Vec::new();
            let mut values = Vec::new();
            for (f, o) in rows {
                state.contact_force_rows[k].offer(
                    block.times_secs[*f],
                    o.contact_force_body_n[k].to_array(),
                    &mut at,
                    &mut values,
                );
            }
            if !at.is_empty() {
                rec.send_columns(
                    state.contact_force[k].clone(),
                    [time_column(at)],
                    [ArrowColumns::scalars(values, 3)?],
                )?;
            }
        }
        // The CoP and the posture series at the output rate: they move
        // smoothly on that scale and gain nothing from the extra frames of a
        // contact (the spheres and links, and the contact forces, have every
        // step; the CoP is also the foot sphere's centre).
        let sampled: Vec<(f64, &OperatorFrame)> = rows
            .iter()
            .filter(|(f, _)| block.on_output_rate[*f])
            .map(|(f, o)| (block.times_secs[*f], *o))
            .collect();
        if !sampled.is_empty() {
            let sampled_times = time_column(sampled.iter().map(|(t, _)| *t));
            let cops = sampled.iter().map(|(_, o)| [o.cop_m.x as f32, o.cop_m.y as f32, 0.0]);
            rec.send_columns(
                state.body.clone(),
                [sampled_times.clone()],
                Points3D::update_fields()
                    .with_positions(cops)
                    .columns_of_unit_batches()?,
            )?;
            let angles: Vec<f64> = sampled
                .iter()
                .flat_map(|(_, o)| {
                    [
                        o.sagittal.theta1_rad,
                        o.sagittal.theta2_rad,
                        o.frontal.theta1_rad,
                        o.frontal.theta2_rad,
                    ]
                    .map(f64::to_degrees)
                })
                .collect();
            rec.send_columns(
                state.angles.clone(),
                [sampled_times.clone()],
                [ArrowColumns::scalars(angles, 4)?],
            )?;
            let cop: Vec<f64> = sampled.iter().flat_map(|(_, o)| cop_displacement_body(o)).collect();
            rec.send_columns(
                state.cop_displacement.clone(),
                [sampled_times],
                [ArrowColumns::scalars(cop, 2)?],
            )?;
        }

        self.mode_colours(block, op, rows)?;
        self.floor_impacts(block, op, rows)?;
        Ok(())
    }

    /// The colour of the body, logged when the state changes: the
    /// operator's own colour, its brightness by state.
    fn mode_colours(&mut self, block: &FrameBlock, op: usize, rows: &Rows<'_>) -> anyhow::Result<()> {
        let state = &mut self.operators[op];
        let mut at = Vec::new();
        let mut colours = Vec::new();
        for (f, o) in rows {
            if state.mode != Some(o.mode) {
                state.mode = Some(o.mode);
                at.push(block.times_secs[*f]);
                colours.push(color(Palette::operator_in(op, o.mode)));
            }
        }
        if at.is_empty() {
            return Ok(());
        }
        let columns: Vec<SerializedComponentColumn> = Capsules3D::update_fields()
            .with_colors(colours.clone())
            .columns_of_unit_batches()?
            .chain(
                Ellipsoids3D::update_fields()
                    .with_colors(colours)
                    .columns_of_unit_batches()?,
            )
            .collect();
        self.rec.send_columns(state.body.clone(), [time_column(at)], columns)?;
        Ok(())
    }

    /// Floor impact forces of head and hip: the rows that are not zero and
    /// the zeros around them.
    fn floor_impacts(&mut self, block: &FrameBlock, op: usize, rows: &Rows<'_>) -> anyhow::Result<()> {
        let state = &mut self.operators[op];
        for k in 0..2 {
            let mut at = Vec::new();
            let mut values = Vec::new();
            for (f, o) in rows {
                state.floor_impact_rows[k].offer(
                    block.times_secs[*f],
                    o.floor_force_body_n[k].to_array(),
                    &mut at,
                    &mut values,
                );
            }
            if at.is_empty() {
                continue;
            }
            let m = at.len();
            self.rec.send_columns(
                state.floor_impact[k].clone(),
                [time_column(at)],
                Scalars::new(values).columns(std::iter::repeat_n(3, m))?,
            )?;
        }
        Ok(())
    }

    /// The events, each under its operator's entity, so that the viewer's
    /// log can be narrowed to one operator and the time panel marks each
    /// operator's events on its own row.
    fn events(&mut self, events: &[Event]) -> anyhow::Result<()> {
        let mut operators: Vec<&str> = events.iter().map(|e| e.operator.as_str()).collect();
        operators.sort_unstable();
        operators.dedup();
        for op in operators {
            let of = || events.iter().filter(move |e| e.operator == op);
            let texts = of().map(|e| e.to_string().trim_start().to_owned());
            let levels = of().map(|e| TextLogLevel::from(event_level(&e.kind)));
            self.rec.send_columns(
                EntityPaths::events_of(op),
                [time_column(of().map(|e| e.secs))],
                TextLog::update_fields()
                    .with_many_text(texts)
                    .with_many_level(levels)
                    .columns_of_unit_batches()?,
            )?;
        }
        Ok(())
    }
}

/// Radius of an injury finding's marker, m: larger than a head, so that it
/// shows around the body that hit.
const FINDING_RADIUS_M: f32 = 0.08;

/// A `sim_time` column, s.
fn time_column(secs: impl IntoIterator<Item = f64>) -> TimeColumn {
    TimeColumn::new_duration_secs(TIMELINE, secs)
}

/// CoP minus its reference, in the body frame (forward-backward, left-right), m.
fn cop_displacement_body(o: &OperatorFrame) -> [f64; 2] {
    let e = o.cop_m - o.cop_reference_m;
    let forward = DVec2::from_angle(o.heading_rad);
    [e.dot(forward), e.dot(forward.perp())]
}

/// The findings' log level by the operator's severity.
fn severity_level(severity: Severity) -> &'static str {
    match severity {
        Severity::None => TextLogLevel::INFO,
        Severity::Minor => TextLogLevel::WARN,
        Severity::Serious => TextLogLevel::ERROR,
    }
}

fn event_level(kind: &EventKind) -> &'static str {
    match kind {
        EventKind::WalkingStarted | EventKind::ReachedGoal => TextLogLevel::INFO,
        EventKind::ContactStarted { .. } | EventKind::ContactEnded { .. } => TextLogLevel::WARN,
        EventKind::Fell { .. } | EventKind::Down { .. } => TextLogLevel::ERROR,
    }
}

/// The capsule from `start` to `end`: its length, its first end, and the
/// rotation taking +z (a capsule's axis in Rerun) to the direction.
fn capsule(start: DVec3, end: DVec3) -> (f32, [f32; 3], Quaternion) {
    let axis = end - start;
    let rotation = axis
        .try_normalize()
        .map_or(glam::DQuat::IDENTITY, |d| glam::DQuat::from_rotation_arc(DVec3::Z, d));
    let q = rotation.to_array().map(|c| c as f32);
    (axis.length() as f32, f32x3(start.to_array()), Quaternion::from_xyzw(q))
}
