use anyhow::Context as _;
use quakesway_sim::operator::ParticleKind;
use rerun::blueprint::components::{LoopMode, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintActivation, ContainerLike, Horizontal, Spatial3DView, Tabs, TextDocumentView, TextLogView,
    TimePanel, TimeSeriesView, Vertical,
};
use rerun::components::AggregationPolicy;
use rerun::external::re_log_types::TimeInt;
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, StoreKind};
use rerun::external::re_sdk_types::blueprint::archetypes::{EyeControls3D, TimeAxis};
use rerun::external::re_sdk_types::blueprint::components::TimeRange;
use rerun::{EntityPath, RecordingStream, RecordingStreamBuilder, SeriesLines};

use super::{EntityPaths, TIMELINE};

/// Where the 3D view's eye starts: at `position_m`, looking at
/// `look_target_m` (floor frame, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Eye {
    /// The eye, m.
    pub position_m: [f32; 3],
    /// What it looks at and orbits around, m.
    pub look_target_m: [f32; 3],
}

impl Eye {
    /// An eye 3.5 m south-west of and above `point_m`, looking at it.
    pub fn close_to(point_m: [f64; 3]) -> Self {
        let [x, y, z] = point_m;
        Self {
            position_m: [x - 2.2, y - 2.2, z + 1.6].map(|c| c as f32),
            look_target_m: [x, y, z].map(|c| c as f32),
        }
    }

    /// An eye south of and above the box `min_m`..`max_m` on the floor
    /// (where the operators are and go), looking down at its centre at
    /// 35°, far enough back to see all of it.
    pub fn overlooking(min_m: [f64; 2], max_m: [f64; 2]) -> Self {
        let centre = [0.5 * (min_m[0] + max_m[0]), 0.5 * (min_m[1] + max_m[1])];
        let extent = (max_m[0] - min_m[0]).max(max_m[1] - min_m[1]).max(2.0);
        let distance = 1.6 * extent + 2.5;
        let (down, back) = 35f64.to_radians().sin_cos();
        Self {
            position_m: [centre[0], centre[1] - distance * back, 0.8 + distance * down].map(|c| c as f32),
            look_target_m: [centre[0], centre[1], 0.8].map(|c| c as f32),
        }
    }
}

/// The layout a recording opens with, for operators named `operators`:
///
/// - left: the 3D scene (`world`), and below it the event log, the legend,
///   the run's summary and the injury findings as tabs;
/// - right, top: the contact force on head, hip and foot of each operator,
///   and its free-head acceleration (one tab per operator, the first open): the first operator's tab is the
///   paper's Fig. 9 (Case A) and Fig. 11 (Case B);
/// - right, middle: each operator's angles and CoP displacement;
/// - right, bottom: the floor acceleration with the walking threshold, and
///   the floor displacement.
///
/// The time panel is on the `sim_time` timeline. (What the Rust blueprint
/// API cannot say, that every plot shows the whole run and where the 3D
/// view's eye starts, is added by the recording itself.)
pub fn default_blueprint(operators: &[String]) -> Blueprint {
    layout(operators, None).0
}

/// Where a blueprint opens the viewer: at a time, following an operator
/// (a collision, for `quakesway view --at` and `--worst`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Focus {
    /// The time to open at, s.
    pub secs: f64,
    /// The operator the second 3D view follows.
    pub operator: Option<String>,
    /// Where the collision is, m (floor frame), to aim the eyes at.
    pub point_m: Option<[f64; 3]>,
}

impl Focus {
    /// Half the time selection around the focus, s: the approach, the
    /// impact and the rebound of a collision.
    pub const HALF_WINDOW_SECS: f64 = 0.25;
    /// How much of the run after the focus a focused viewer gets, s.
    pub const AFTER_SECS: f64 = 1.5;
    /// Playback speed in the selection: 0.5 s of simulated time plays over
    /// 10 s, slow enough to follow an impact.
    pub const PLAYBACK_SPEED: f64 = 0.05;
}

/// Sends the default blueprint to `rec` and makes it active, with every plot
/// showing the whole run rather than a window around the time cursor: the
/// time axis of each time series view is a view property, which the Rust
/// blueprint API of 0.36 does not set, so it is logged into the blueprint
/// store beside the layout; so is where the 3D view's eye starts.
pub(crate) fn send_default_blueprint(rec: &RecordingStream, operators: &[String], eye: Eye) -> anyhow::Result<()> {
    send_blueprint(rec, operators, eye, None, true)
}

/// Sends the default blueprint, or with `focus` the one that opens at a
/// collision, and makes it active (and the default, if `make_default`).
pub(crate) fn send_blueprint(
    rec: &RecordingStream,
    operators: &[String],
    eye: Eye,
    focus: Option<&Focus>,
    make_default: bool,
) -> anyhow::Result<()> {
    let (blueprint, plots, scenes) = layout(operators, focus);
    let application_id = rec
        .store_info()
        .map(|info| info.application_id().clone())
        .context("the recording has no application id")?;
    // The layout's messages, captured rather than sent, to extend them.
    let (capture, captured) = RecordingStreamBuilder::new(application_id.clone()).memory()?;
    blueprint.send(
        &capture,
        BlueprintActivation {
            make_active: true,
            make_default,
        },
    )?;
    let mut messages = Vec::new();
    let mut activation: Option<BlueprintActivationCommand> = None;
    for msg in captured.take() {
        match msg {
            LogMsg::BlueprintActivationCommand(cmd) => activation = Some(cmd),
            msg if msg.store_id().kind() == StoreKind::Blueprint => messages.push(msg),
            _ => {}
        }
    }
    let activation = activation.context("the blueprint has no activation command")?;
    let (axes, axes_captured) = RecordingStreamBuilder::from_store_id(&activation.blueprint_id).memory()?;
    axes.set_time_sequence("blueprint", 0);
    for plot in &plots {
        axes.log(
            plot.join(&EntityPath::from("TimeAxis")),
            &TimeAxis::update_fields().with_view_range(TimeRange(rerun::datatypes::TimeRange::EVERYTHING)),
        )?;
    }
    for (k, scene) in scenes.iter().enumerate() {
        let mut controls = EyeControls3D::update_fields()
            .with_position(eye.position_m)
            .with_look_target(eye.look_target_m)
            .with_eye_up([0.0, 0.0, 1.0]);
        // The second view of a focus follows the operator in the collision.
        if k == 1
            && let Some(op) = focus.and_then(|f| f.operator.as_deref())
        {
            let body = EntityPaths::operator(op, "body");
            let close = focus.and_then(|f| f.point_m).map(|p| Eye::close_to(p).position_m);
            controls = controls.with_tracking_entity(body.to_string());
            if let Some(position) = close {
                controls = controls.with_position(position);
            }
        }
        axes.log(scene.join(&EntityPath::from("EyeControls3D")), &controls)?;
    }
    messages.extend(
        axes_captured
            .take()
            .into_iter()
            .filter(|m| matches!(m, LogMsg::ArrowMsg(..))),
    );
    rec.send_blueprint(messages, activation);
    Ok(())
}

/// The layout, the blueprint paths of its time series views, and those of
/// its 3D views (the room, and with a focus the view following an operator).
fn layout(operators: &[String], focus: Option<&Focus>) -> (Blueprint, Vec<EntityPath>, Vec<EntityPath>) {
    let mut plots = Vec::new();
    let mut plot = |view: TimeSeriesView| -> ContainerLike {
        // The minimum and maximum within each pixel: a force spike of a
        // few steps shows at its height however far the plot is zoomed out
        // (the viewer's default averages it away).
        let view = view.with_defaults(&SeriesLines::update_fields().with_aggregation_policy(AggregationPolicy::MinMax));
        let view = ContainerLike::from(view);
        if let ContainerLike::View(v) = &view {
            plots.push(v.blueprint_path());
        }
        view
    };
    let mut scene_paths = Vec::new();
    let mut scene_view = |view: Spatial3DView| -> ContainerLike {
        let view = ContainerLike::from(view);
        if let ContainerLike::View(v) = &view {
            scene_paths.push(v.blueprint_path());
        }
        view
    };
    let room = scene_view(Spatial3DView::new("Room").with_origin(EntityPaths::WORLD));
    let scene: ContainerLike = match focus.and_then(|f| f.operator.as_deref()) {
        Some(op) => Horizontal::new([
            room,
            scene_view(Spatial3DView::new(format!("Following {op}")).with_origin(EntityPaths::WORLD)),
        ])
        .into(),
        None => room,
    };
    let notes: ContainerLike = Tabs::new([
        TextLogView::new("Events").with_origin(EntityPaths::EVENTS).into(),
        TextDocumentView::new("Legend").with_origin(EntityPaths::LEGEND).into(),
        TextDocumentView::new("Summary")
            .with_origin(EntityPaths::SUMMARY)
            .into(),
        TextLogView::new("Injury findings")
            .with_origin(EntityPaths::FINDINGS)
            .into(),
    ])
    .into();
    let left: ContainerLike = Vertical::new([scene, notes]).with_row_shares([3.0, 1.0]).into();

    let forces = Tabs::new(operators.iter().map(|name| {
        ContainerLike::from(
            Vertical::new(
                ParticleKind::ALL
                    .map(|k| {
                        plot(
                            TimeSeriesView::new(format!("{name}: {} contact force, body frame (N)", k.name()))
                                .with_origin(EntityPaths::contact_force(name, k)),
                        )
                    })
                    .into_iter()
                    .chain(std::iter::once(plot(
                        TimeSeriesView::new(format!("{name}: free-head acceleration (g)"))
                            .with_origin(EntityPaths::head_acceleration(name)),
                    ))),
            )
            .with_name(format!("{name} contact force")),
        )
    }))
    .with_name("Contact force");
    let contacts = Tabs::new(
        [
            ("force", "Contacts: normal and tangential force (N)"),
            ("overlap", "Contacts: overlap (mm)"),
            ("closing_speed", "Contacts: closing speed (m/s)"),
            ("impulse", "Contacts: normal impulse (N·s)"),
        ]
        .map(|(leaf, title)| plot(TimeSeriesView::new(title).with_origin(EntityPaths::contact_series_of_all(leaf)))),
    )
    .with_name("Contacts");
    let forces = Tabs::new([ContainerLike::from(forces), ContainerLike::from(contacts)]).with_name("Forces");
    let posture = Tabs::new(operators.iter().map(|name| {
        ContainerLike::from(
            Horizontal::new([
                plot(TimeSeriesView::new(format!("{name}: angles (deg)")).with_origin(EntityPaths::angles(name))),
                plot(
                    TimeSeriesView::new(format!("{name}: CoP from its reference (m)"))
                        .with_origin(EntityPaths::cop_displacement(name)),
                ),
            ])
            .with_name(format!("{name} posture")),
        )
    }))
    .with_name("Posture");
    let floor = Tabs::new([
        plot(
            TimeSeriesView::new("Floor acceleration (gal)")
                .with_origin(EntityPaths::FLOOR_SERIES)
                .with_contents(["$origin/acceleration", "$origin/walk_threshold"]),
        ),
        plot(TimeSeriesView::new("Floor displacement (cm)").with_origin(EntityPaths::FLOOR_DISPLACEMENT)),
    ])
    .with_name("Floor motion");
    let right: ContainerLike = Vertical::new([forces.into(), posture.into(), floor.into()])
        .with_row_shares([3.0, 1.5, 1.5])
        .into();

    let mut time_panel = TimePanel::new().with_timeline(TIMELINE);
    if let Some(f) = focus {
        // Loop slowly over the collision: the time cursor is there when
        // the viewer opens, and the impact plays out again and again.
        let ns = |secs: f64| TimeInt::new_temporal((secs.max(0.0) * 1e9).round() as i64);
        time_panel = time_panel
            .with_time_selection(ns(f.secs - Focus::HALF_WINDOW_SECS)..=ns(f.secs + Focus::HALF_WINDOW_SECS))
            .with_loop_mode(LoopMode::Selection)
            .with_play_state(PlayState::Playing)
            .with_playback_speed(Focus::PLAYBACK_SPEED);
    }
    let blueprint = Blueprint::new(Horizontal::new([left, right]).with_column_shares([1.0, 1.0]))
        .with_auto_views(false)
        .with_time_panel(time_panel);
    (blueprint, plots, scene_paths)
}
