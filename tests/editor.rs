//! The scenario editor driven as a user would, through `egui_kittest`:
//! clicks, drags and keys on the real UI, with assertions on the document
//! and the run state.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use quakesway_app::editor::run::RunStatus;
use quakesway_app::editor::{EditorApp, EditorOptions};
use quakesway_sim::scenario::{DocumentFormat, FurnitureKind, LayoutSource, Scenario, parse_document, write_document};

#[path = "editor/studies_tab.rs"]
mod studies_tab;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn harness(open: Option<PathBuf>) -> Harness<'static, EditorApp> {
    harness_with(open, None)
}

/// An editor autosaving to `recovery_dir`, if given.
fn harness_with(open: Option<PathBuf>, recovery_dir: Option<PathBuf>) -> Harness<'static, EditorApp> {
    let app = EditorApp::new(EditorOptions {
        open,
        settings_path: None,
        screenshot: None,
        recovery_dir,
        study: None,
    });
    let mut h = Harness::builder()
        .with_size(Vec2::new(1500.0, 950.0))
        // The JMA classes (5弱, 6強) need a CJK font the test fonts lack.
        .allow_missing_glyphs()
        // A run or a loading record repaints on purpose; `run` waits that long at most.
        .with_max_steps(40)
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), app);
    // The ground motion loads in the background; let it finish so that the
    // UI settles between user actions.
    let start = Instant::now();
    while h.query_by_label_contains("loading the ground motion").is_some() && start.elapsed() < Duration::from_secs(60)
    {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    h.run();
    h
}

/// A click of the primary button at a screen position, one event per frame.
fn click_at(h: &mut Harness<'_, EditorApp>, p: Pos2) {
    h.event(Event::PointerMoved(p));
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos: p,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.run();
}

/// A drag with the primary button from `a` to `b`, through a midpoint.
fn drag(h: &mut Harness<'_, EditorApp>, a: Pos2, b: Pos2) {
    h.event(Event::PointerMoved(a));
    h.event(Event::PointerButton {
        pos: a,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.event(Event::PointerMoved(a + (b - a) * 0.5));
    h.event(Event::PointerMoved(b));
    h.event(Event::PointerButton {
        pos: b,
        button: PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    h.run();
}

fn floor(h: &Harness<'_, EditorApp>, x: f64, y: f64) -> Pos2 {
    h.state().floor_to_screen([x, y])
}

fn click_button(h: &mut Harness<'_, EditorApp>, label: &'static str) {
    h.get_by_label(label).click();
    // While a run goes, the UI repaints on purpose and never settles.
    h.run_ok();
}

/// Scrolls the button labelled `label` into view, then clicks it: a click
/// is a pointer event at its place, and the panel scrolls.
fn click_in_view(h: &mut Harness<'_, EditorApp>, label: &'static str) {
    h.get_by_label(label).scroll_to_me();
    h.run_ok();
    click_button(h, label);
}

/// Replaces the text of the field labelled `label`.
fn type_into(h: &mut Harness<'_, EditorApp>, label: &'static str, text: &str) {
    h.get_by_label(label).click();
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.run();
    h.get_by_label(label).type_text(text);
    h.run();
}

#[test]
fn place_a_console_and_an_operator_move_them_undo_and_redo() {
    let mut h = harness(None);
    h.run();
    let doc = h.state().document();
    assert!(doc.layout.furniture.is_empty() && doc.scenario.operators.is_empty());

    click_button(&mut h, "Console");
    let p = floor(&h, 5.03, 4.98);
    click_at(&mut h, p);
    let f = &h.state().document().layout.furniture;
    assert_eq!(f.len(), 1, "a click with the console tool places one console");
    assert_eq!((f[0].kind, f[0].name.as_str()), (FurnitureKind::Console, "console-1"));
    assert_eq!(f[0].centre_m, [5.0, 5.0], "placed on the 0.1 m grid");
    assert_eq!(f[0].size_m, [1.8, 0.9, 0.95]);

    click_button(&mut h, "Operator");
    let p = floor(&h, 5.0, 3.0);
    click_at(&mut h, p);
    let ops = &h.state().document().scenario.operators;
    assert_eq!(ops.len(), 1);
    assert_eq!(ops[0].start_m, [5.0, 3.0]);
    assert!(
        h.state().live_check().issues.is_ok(),
        "{:?}",
        h.state().live_check().issues
    );

    // Move the console, then the operator, by dragging them.
    let (a, b) = (floor(&h, 5.0, 5.0), floor(&h, 6.52, 5.49));
    drag(&mut h, a, b);
    assert_eq!(h.state().document().layout.furniture[0].centre_m, [6.5, 5.5]);
    let (a, b) = (floor(&h, 5.0, 3.0), floor(&h, 3.0, 3.2));
    drag(&mut h, a, b);
    assert_eq!(h.state().document().scenario.operators[0].start_m, [3.0, 3.2]);
    let labels: Vec<String> = h.state().history().undo_labels().map(str::to_owned).collect();
    assert_eq!(
        labels,
        ["Place console", "Place operator", "Move console-1", "Move operator-1"]
    );

    // Undo with the button and the keyboard, redo with the keyboard.
    click_button(&mut h, "Undo");
    assert_eq!(h.state().document().scenario.operators[0].start_m, [5.0, 3.0]);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().document().layout.furniture[0].centre_m, [5.0, 5.0]);
    assert_eq!(h.state().history().redo_label(), Some("Move console-1"));
    h.key_press_modifiers(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
    h.run();
    assert_eq!(h.state().document().layout.furniture[0].centre_m, [6.5, 5.5]);
    click_button(&mut h, "Redo");
    assert_eq!(h.state().document().scenario.operators[0].start_m, [3.0, 3.2]);

    // Rotate with R (15° snaps), copy and paste, delete.
    let p = floor(&h, 6.5, 5.5);
    click_at(&mut h, p);
    h.key_press(Key::R);
    h.run();
    assert_eq!(h.state().document().layout.furniture[0].yaw_deg, 15.0);
    h.key_press_modifiers(Modifiers::COMMAND, Key::C);
    h.key_press_modifiers(Modifiers::COMMAND, Key::V);
    h.run();
    let f = &h.state().document().layout.furniture;
    assert_eq!(f.len(), 2);
    assert_eq!((f[1].name.as_str(), f[1].centre_m), ("console-2", [7.0, 5.0]));
    h.key_press(Key::Delete);
    h.run();
    assert_eq!(h.state().document().layout.furniture.len(), 1);

    // An operator placed inside the console is flagged, with the same check
    // as `quakesway check`, and shown in the Issues tab.
    click_button(&mut h, "Operator");
    let p = floor(&h, 6.5, 5.5);
    click_at(&mut h, p);
    let issues = &h.state().live_check().issues;
    assert!(
        issues.errors.iter().any(|e| e.field == "operators[1].start_m"
            && e.message.contains("inside furniture \"console-1\"")
            && e.at_m == Some([6.5, 5.5])),
        "{issues:?}"
    );
    h.get_by_label_contains("Issues (").click();
    h.run();
    assert!(h.query_all_by_label_contains("starts inside furniture").count() > 0);
    assert!(h.state().is_dirty());
    assert!(h.state().window_title().contains('*'));
}

/// Copies the shipped control room (scenario and layout file) into a temporary folder.
fn copy_control_room(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir.join("scenarios")).unwrap();
    std::fs::create_dir_all(dir.join("layouts")).unwrap();
    let scenario = dir.join("scenarios/control-room-evacuation.ron");
    std::fs::copy(repo().join("scenarios/control-room-evacuation.ron"), &scenario).unwrap();
    std::fs::copy(
        repo().join("layouts/main-control-room.ron"),
        dir.join("layouts/main-control-room.ron"),
    )
    .unwrap();
    scenario
}

#[test]
fn save_and_reload_give_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let scenario_path = copy_control_room(dir.path());
    let original_scenario = std::fs::read(&scenario_path).unwrap();
    let mut h = harness(Some(scenario_path.clone()));
    h.run();
    assert_eq!(h.state().document().layout.furniture.len(), 19);
    assert!(!h.state().is_dirty());

    // Edit the room: a desk from the palette.
    click_button(&mut h, "Desk");
    let p = floor(&h, 15.0, 6.0);
    click_at(&mut h, p);
    assert!(h.state().is_dirty());
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    // The room is a layout file of its own: the save asks before writing it.
    click_button(&mut h, "Update shared layout");
    assert!(!h.state().is_dirty(), "{:?}", h.state().error());
    assert!(!h.state().window_title().contains('*'));
    // Only the room changed: the scenario file keeps its bytes and comments.
    assert_eq!(std::fs::read(&scenario_path).unwrap(), original_scenario);
    let layout_path = dir.path().join("layouts/main-control-room.ron");
    let layout_text = std::fs::read_to_string(&layout_path).unwrap();
    assert!(layout_text.contains("name: \"desk-1\""));

    // Save the scenario under a new name through the dialog.
    h.get_by_label("File").click();
    h.run();
    click_button(&mut h, "Save as…");
    type_into(&mut h, "File name", "copy.ron");
    click_button(&mut h, "Save");
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    let copy = dir.path().join("scenarios/copy.ron");
    let first = std::fs::read(&copy).unwrap();
    assert_eq!(
        first, original_scenario,
        "an unchanged scenario is written as it was read"
    );

    // Change the scenario itself, save, reload in a fresh editor, save again: same bytes.
    click_button(&mut h, "Operator");
    let p = floor(&h, 14.0, 3.0);
    click_at(&mut h, p);
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    let saved = std::fs::read(&copy).unwrap();
    let text = String::from_utf8(saved.clone()).unwrap();
    let parsed: Scenario = parse_document(&text, DocumentFormat::Ron, &copy).unwrap();
    assert_eq!(parsed.operators.len(), 7);
    assert_eq!(
        parsed.layout,
        LayoutSource::File("../layouts/main-control-room.ron".to_owned())
    );
    assert_eq!(
        write_document(&parsed, DocumentFormat::Ron).as_bytes(),
        saved.as_slice()
    );

    let mut again = harness(Some(copy.clone()));
    again.run();
    assert!(!again.state().is_dirty());
    assert_eq!(again.state().document(), h.state().document());
    let copy2 = dir.path().join("scenarios/copy2.ron");
    assert!(again.state_mut().save_to(&copy2));
    assert_eq!(
        std::fs::read(&copy2).unwrap(),
        saved,
        "save → reload → save gives the same bytes"
    );

    // The room saved on its own is a layout file another scenario can use.
    let room = dir.path().join("layouts/room-copy.ron");
    assert!(again.state_mut().save_layout_to(&room));
    assert_eq!(
        again.state().document().scenario.layout,
        LayoutSource::File("../layouts/room-copy.ron".to_owned())
    );
    assert_eq!(std::fs::read(&room).unwrap(), std::fs::read(&layout_path).unwrap());
}

#[test]
fn a_changed_shared_layout_is_written_only_when_the_user_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let scenario_path = copy_control_room(dir.path());
    // A second scenario on the same room, as shipped.
    let other = dir.path().join("scenarios/console-impact.ron");
    std::fs::copy(repo().join("scenarios/console-impact.ron"), &other).unwrap();
    let layout_path = dir.path().join("layouts/main-control-room.ron");
    let shared = std::fs::read(&layout_path).unwrap();
    let original_scenario = std::fs::read(&scenario_path).unwrap();
    let mut h = harness(Some(scenario_path.clone()));
    h.run();

    click_button(&mut h, "Desk");
    let p = floor(&h, 15.0, 6.0);
    click_at(&mut h, p);
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    assert!(
        h.query_by_label_contains("These scenarios use it too: console-impact.ron")
            .is_some(),
        "the question names the other scenario"
    );
    assert_eq!(
        std::fs::read(&layout_path).unwrap(),
        shared,
        "nothing written while asking"
    );
    click_button(&mut h, "Cancel");
    assert!(h.state().is_dirty(), "Cancel saves nothing");
    assert_eq!(std::fs::read(&layout_path).unwrap(), shared);
    assert_eq!(std::fs::read(&scenario_path).unwrap(), original_scenario);

    // Save the room as a new file: the shared one keeps every byte.
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    click_button(&mut h, "Save layout as…");
    assert!(
        h.query_all_by_value("control-room-evacuation-room.ron")
            .next()
            .is_some(),
        "a new file is proposed, not the shared one"
    );
    // Typing the shared file's name asks before replacing it; Keep it keeps it.
    type_into(&mut h, "File name", "main-control-room.ron");
    click_button(&mut h, "Save");
    assert!(
        h.query_by_label_contains("main-control-room.ron already exists")
            .is_some()
    );
    click_button(&mut h, "Keep it");
    assert_eq!(std::fs::read(&layout_path).unwrap(), shared);
    type_into(&mut h, "File name", "room-b.ron");
    click_button(&mut h, "Save");
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    assert!(!h.state().is_dirty());
    assert_eq!(
        std::fs::read(&layout_path).unwrap(),
        shared,
        "the shared layout is untouched"
    );
    let room_b = std::fs::read_to_string(dir.path().join("layouts/room-b.ron")).unwrap();
    assert!(room_b.contains("name: \"desk-1\""), "{room_b}");
    let text = std::fs::read_to_string(&scenario_path).unwrap();
    let saved: Scenario = parse_document(&text, DocumentFormat::Ron, &scenario_path).unwrap();
    assert_eq!(saved.layout, LayoutSource::File("../layouts/room-b.ron".to_owned()));
    let other_text = std::fs::read_to_string(&other).unwrap();
    assert!(
        other_text.contains("main-control-room.ron"),
        "the other scenario is not touched"
    );
}

#[test]
fn edits_autosaved_before_a_crash_are_recovered_at_the_next_start() {
    let dir = tempfile::tempdir().unwrap();
    let scenario_path = copy_control_room(dir.path());
    let original = std::fs::read(&scenario_path).unwrap();
    let recovery_dir = dir.path().join("recovery");
    let mut h = harness_with(Some(scenario_path.clone()), Some(recovery_dir.clone()));
    click_button(&mut h, "Operator");
    let p = floor(&h, 14.0, 3.0);
    click_at(&mut h, p);
    assert_eq!(h.state().document().scenario.operators.len(), 7);
    // What the 30 s timer does.
    h.state_mut().autosave_now();
    // The crash: the editor goes without saving or cleaning up, and its
    // autosave is that of a process that is no longer running.
    drop(h);
    let own = recovery_dir.join(format!("recovery-{}.ron", std::process::id()));
    let text = std::fs::read_to_string(&own).unwrap();
    let mut gone = std::process::Command::new("true").spawn().unwrap();
    let dead_pid = gone.id();
    gone.wait().unwrap();
    let text = text.replacen(&format!("pid: {}", std::process::id()), &format!("pid: {dead_pid}"), 1);
    let orphan = recovery_dir.join(format!("recovery-{dead_pid}.ron"));
    std::fs::write(&orphan, text).unwrap();
    std::fs::remove_file(&own).unwrap();
    assert_eq!(std::fs::read(&scenario_path).unwrap(), original, "nothing was saved");
    // The crashed editor's run scratch folder, and a live one's (this process).
    let stale = std::env::temp_dir().join(format!("quakesway-run-{dead_pid}-crashed"));
    let live = std::env::temp_dir().join(format!("quakesway-run-{}-running", std::process::id()));
    for folder in [&stale, &live] {
        std::fs::create_dir_all(folder).unwrap();
        std::fs::write(folder.join("timeseries.csv"), "t_s\n").unwrap();
    }

    let mut h = harness_with(Some(scenario_path.clone()), Some(recovery_dir.clone()));
    assert!(
        !stale.exists(),
        "a killed editor's temporary files are removed at the next start"
    );
    assert!(live.exists(), "a running editor's are kept");
    std::fs::remove_dir_all(&live).unwrap();
    assert!(
        h.query_by_label("Recover unsaved edits?").is_some(),
        "the next start offers them"
    );
    assert_eq!(h.state().document().scenario.operators.len(), 6);
    click_button(&mut h, "Recover");
    assert_eq!(h.state().document().scenario.operators.len(), 7, "the edit is back");
    assert!(h.state().is_dirty(), "recovered edits are not saved yet");
    assert!(!orphan.exists(), "the crashed editor's autosave is taken over");
    // Saving writes them to the file they belong to, with its shared room.
    assert!(h.state_mut().save_to(&scenario_path), "{:?}", h.state().error());
    let text = std::fs::read_to_string(&scenario_path).unwrap();
    let saved: Scenario = parse_document(&text, DocumentFormat::Ron, &scenario_path).unwrap();
    assert_eq!(saved.operators.len(), 7);
    assert_eq!(
        saved.layout,
        LayoutSource::File("../layouts/main-control-room.ron".to_owned())
    );
    h.run();
    assert!(
        std::fs::read_dir(&recovery_dir).unwrap().next().is_none(),
        "a saved document leaves no autosave behind"
    );
}

/// A scenario of `duration` simulated seconds on a still floor, in `dir`.
fn still_scenario(dir: &Path, duration_secs: f64) -> PathBuf {
    let path = dir.join("still.ron");
    let text = format!(
        r#"Scenario(
    name: "still",
    layout: Inline(Layout(name: "room", floor_size_m: (6.0, 6.0))),
    operators: [
        OperatorSpec(name: "a", start_m: (2.0, 2.0)),
        OperatorSpec(name: "b", start_m: (4.0, 4.0), goal_m: Some((4.0, 5.0))),
    ],
    ground_motion: GroundMotionSpec(source: Still),
    duration_secs: Some({duration_secs}),
)
"#
    );
    std::fs::write(&path, text).unwrap();
    path
}

fn wait_until(h: &mut Harness<'_, EditorApp>, timeout: Duration, done: impl Fn(&EditorApp) -> bool) -> bool {
    let start = Instant::now();
    while start.elapsed() < timeout {
        h.step();
        if done(h.state()) {
            return true;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    false
}

fn dir_is_empty(dir: &Path) -> bool {
    std::fs::read_dir(dir).map_or(true, |mut d| d.next().is_none())
}

#[test]
fn start_a_run_see_progress_and_cancel_it() {
    let dir = tempfile::tempdir().unwrap();
    // Long enough that it cannot finish during the test.
    let scenario = still_scenario(dir.path(), 100_000.0);
    let out = dir.path().join("out");
    let mut h = harness(Some(scenario));
    h.state_mut().set_output_folder(Some(out.clone()));
    h.run();
    click_button(&mut h, "Runs");
    click_button(&mut h, "▶ Run");
    assert!(
        wait_until(&mut h, Duration::from_secs(60), |app| app
            .run_view()
            .progress
            .is_some_and(|p| p.sim_secs > 0.05)),
        "no progress: {:?}",
        h.state().run_view().status
    );
    assert_eq!(h.state().run_view().status, RunStatus::Running);
    let progress = h.state().run_view().progress.unwrap();
    assert_eq!(progress.duration_secs, 100_000.0);
    assert!(progress.speed > 0.0 && progress.eta_secs.is_finite());
    // The progress line, and live snapshots for the plan view.
    assert!(h.query_all_by_label_contains("s simulated").count() > 0);
    assert!(wait_until(&mut h, Duration::from_secs(10), |app| app
        .run_view()
        .live_frame
        .is_some()));
    let scratch = h
        .state()
        .run_view()
        .scratch_dir
        .clone()
        .expect("the run has a scratch folder");
    assert!(scratch.exists());

    // Pause: simulated time stops.
    h.get_all_by_label("Pause").next().unwrap().click();
    h.step();
    std::thread::sleep(Duration::from_millis(300));
    h.step();
    let paused_at = h.state().run_view().progress.unwrap().sim_secs;
    std::thread::sleep(Duration::from_millis(300));
    h.step();
    assert_eq!(h.state().run_view().status, RunStatus::Paused);
    assert_eq!(h.state().run_view().progress.unwrap().sim_secs, paused_at);
    h.get_all_by_label("Resume").next().unwrap().click();
    h.step();

    h.get_all_by_label("Cancel").next().unwrap().click();
    let clicked = Instant::now();
    assert!(wait_until(&mut h, Duration::from_secs(5), |app| app.run_view().status
        == RunStatus::Cancelled));
    let took = clicked.elapsed();
    assert!(took < Duration::from_millis(500), "cancel took {took:?}");
    assert!(h.state().run_view().result.is_none());
    assert!(
        h.state().run_view().progress.is_none(),
        "no stale speed or ETA after a cancel"
    );
    assert!(h.query_by_label_contains("ETA").is_none());
    assert!(dir_is_empty(&out), "a cancelled run writes nothing");
    assert!(!scratch.exists(), "the scratch folder and its partial files are gone");
}

#[test]
fn a_completed_run_writes_its_results_and_can_be_scrubbed() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = still_scenario(dir.path(), 0.3);
    let out = dir.path().join("out");
    let mut h = harness(Some(scenario));
    h.state_mut().set_output_folder(Some(out.clone()));
    run_to_the_end(&mut h, Duration::from_secs(120));
    let progress = h.state().run_view().progress.unwrap();
    assert_eq!(progress.fraction(), 1.0, "a finished run shows all of it done");
    assert_eq!(progress.eta_secs, 0.0);
    let result = h.state().run_view().result.as_ref().unwrap();
    assert_eq!(result.summary.operators.len(), 2);
    assert_eq!(result.frames.frames().len(), 31, "0 to 0.3 s at 100 Hz");
    for name in ["summary.json", "timeseries.csv"] {
        assert!(out.join(name).is_file(), "{name} written on completion");
    }
    assert!(result.has_rrd, "the run was recorded for Rerun: {:?}", result.notes);
    h.run();

    // Save the recording and export the results through the dialogs.
    click_button(&mut h, "Save .rrd…");
    type_into(&mut h, "File name", dir.path().join("saved.rrd").to_str().unwrap());
    click_button(&mut h, "Save");
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    assert!(std::fs::metadata(dir.path().join("saved.rrd")).unwrap().len() > 0);
    let export = dir.path().join("export");
    std::fs::create_dir(&export).unwrap();
    click_button(&mut h, "Export results…");
    type_into(&mut h, "Folder", export.to_str().unwrap());
    h.key_press(Key::Enter);
    h.run();
    click_button(&mut h, "Choose this folder");
    for name in ["summary.json", "timeseries.csv", "run.rrd"] {
        assert!(export.join(name).is_file(), "{name} exported");
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(export.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["operators"][1]["name"], "b");

    // A folder typed without Enter is the one exported to.
    let typed = dir.path().join("typed");
    click_button(&mut h, "Export results…");
    type_into(&mut h, "Folder", typed.to_str().unwrap());
    click_button(&mut h, "Choose this folder");
    assert!(typed.join("summary.json").is_file(), "exported to the typed folder");
    // Results already there are replaced only when the user says so.
    std::fs::write(export.join("summary.json"), "earlier results").unwrap();
    click_button(&mut h, "Export results…");
    type_into(&mut h, "Folder", export.to_str().unwrap());
    click_button(&mut h, "Choose this folder");
    assert!(h.query_by_label_contains("holds results already").is_some());
    click_button(&mut h, "Keep them");
    assert_eq!(
        std::fs::read_to_string(export.join("summary.json")).unwrap(),
        "earlier results"
    );
    click_button(&mut h, "Choose this folder");
    click_button(&mut h, "Replace");
    assert_ne!(
        std::fs::read_to_string(export.join("summary.json")).unwrap(),
        "earlier results"
    );

    click_button(&mut h, "Results");
    assert_eq!(h.query_all_by_label("stood").count(), 2, "both operators stood");
    // Scrub back to the start with the frame buttons.
    for _ in 0..40 {
        h.get_by_label("◀").click();
        h.step();
    }
    h.run();
    assert_eq!(h.state().run_view().cursor_secs, 0.0);
    assert_eq!(h.state().run_view().frame_to_show().map(|f| f.step), Some(0));
}

#[test]
fn the_injury_findings_of_a_run_are_listed_and_a_click_scrubs_to_one() {
    // Case A: the two operators walk into each other, so there are head or
    // hip findings to list.
    let mut h = harness(Some(repo().join("scenarios/case-a.ron")));
    let out = tempfile::tempdir().unwrap();
    h.state_mut().set_output_folder(Some(out.path().to_owned()));
    run_to_the_end(&mut h, Duration::from_secs(600));
    let summary = h.state().run_view().result.as_ref().unwrap().summary.clone();
    let (finding_secs, label) = summary
        .operators
        .iter()
        .flat_map(|o| o.injury.timeline())
        .find(|(_, label)| label.starts_with("hip hits") || label.starts_with("head hits"))
        .expect("Case A has a head or hip finding");
    assert!(
        h.state().run_view().cursor_secs > finding_secs + 1.0,
        "the cursor starts at the end"
    );
    h.run();

    click_button(&mut h, "Results");
    assert!(h.query_by_label("Injury findings").is_some());
    for op in &summary.operators {
        assert!(
            h.query_all_by_label(op.injury.severity.name()).count() >= 1,
            "{}'s severity is shown",
            op.name
        );
    }
    h.get_by_label(&format!("{finding_secs:.3} s: {label}")).click();
    h.run();
    let view = h.state().run_view();
    // The time slider keeps to the stored frames (100 Hz): the nearest one.
    assert!(
        (view.cursor_secs - finding_secs).abs() <= 0.005 + 1e-9,
        "the click moved the time to the finding at {finding_secs} s: {} s",
        view.cursor_secs
    );
    let shown = view.frame_to_show().expect("the run's frame is shown").time_secs;
    assert!((shown - finding_secs).abs() <= 0.005 + 1e-9, "frame at {shown} s");
    assert!(view.show_run && !view.playing);
    assert!(
        view.severities_to_show().is_some(),
        "the plan view rings the operators by severity"
    );
}

#[test]
fn opening_a_broken_file_shows_the_error_with_file_field_and_position() {
    let dir = tempfile::tempdir().unwrap();
    let broken = dir.path().join("broken.ron");
    std::fs::write(
        &broken,
        "Scenario(\n    layout: Inline(Layout(floor_size_m: (5.0, 5.0))),\n    operators: [\n        OperatorSpec(name: \"a\", start_m: \"here\"),\n    ],\n    ground_motion: GroundMotionSpec(source: Still),\n)\n",
    )
    .unwrap();
    let mut h = harness(None);
    h.run();
    let before = h.state().document().clone();
    h.get_by_label("File").click();
    h.run();
    click_button(&mut h, "Open…");
    type_into(&mut h, "File name", broken.to_str().unwrap());
    click_button(&mut h, "Open");
    let error = h.state().error().expect("an error is shown").to_owned();
    assert!(error.contains("broken.ron"), "{error}");
    assert!(error.contains("operators[0].start_m"), "{error}");
    assert!(error.contains("line 4"), "{error}");
    assert!(h.query_by_label_contains("operators[0].start_m").is_some());
    assert_eq!(h.state().document(), &before, "the document is untouched");
    click_button(&mut h, "Dismiss");
    assert!(h.state().error().is_none());
}

#[test]
fn unsaved_changes_are_asked_about_before_they_are_lost() {
    let mut h = harness(None);
    click_button(&mut h, "Operator");
    let p = floor(&h, 5.0, 4.0);
    click_at(&mut h, p);
    assert!(h.state().is_dirty());
    h.get_by_label("File").click();
    h.run();
    click_button(&mut h, "New");
    assert!(h.query_by_label("Unsaved changes").is_some(), "a prompt appears");
    click_button(&mut h, "Cancel");
    assert_eq!(
        h.state().document().scenario.operators.len(),
        1,
        "Cancel keeps the edits"
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::N);
    h.run();
    click_button(&mut h, "Discard changes");
    assert!(h.state().document().scenario.operators.is_empty());
    assert!(!h.state().is_dirty());
    assert!(h.state().history().undo_label().is_none());
}

// --- Results tab: contacts table and inspector ---

/// Runs the editor's scenario from the Runs tab and waits, up to `within`,
/// for the run to finish.
fn run_to_the_end(h: &mut Harness<'_, EditorApp>, within: Duration) {
    h.run();
    click_button(h, "Runs");
    click_button(h, "▶ Run");
    assert!(
        wait_until(h, within, |app| !app.run_view().status.is_active()),
        "the run did not end"
    );
    assert_eq!(h.state().run_view().status, RunStatus::Finished);
}

/// An editor that ran `scenario` (a shipped one) to the end and shows the
/// Results tab.
fn results_of(scenario: &str) -> Harness<'static, EditorApp> {
    let mut h = harness(Some(repo().join("scenarios").join(scenario)));
    h.state_mut().set_output_folder(None);
    run_to_the_end(&mut h, Duration::from_secs(600));
    h.run();
    click_button(&mut h, "Results");
    h
}

/// The contacts table's rows, top to bottom, as their accessible labels:
/// `Contact model-1.hip with model-2.hip, peak 1.60 kN, from 38.195 s`.
fn contact_rows(h: &Harness<'_, EditorApp>) -> Vec<(String, egui::Rect)> {
    let mut rows: Vec<(String, egui::Rect)> = h
        .query_all_by_label_contains("Contact ")
        .filter_map(|n| Some((n.accesskit_node().label()?, n.rect())))
        .filter(|(label, _)| label.starts_with("Contact "))
        .collect();
    rows.sort_by(|a, b| a.1.min.y.total_cmp(&b.1.min.y));
    rows
}

/// The ended contacts of a run straight from its events: operator.particle,
/// started, peak force, peak time.
fn ended_contacts(summary: &quakesway_sim::runner::Summary) -> Vec<(String, f64, f64, f64)> {
    summary
        .events
        .iter()
        .filter_map(|e| match &e.kind {
            quakesway_sim::runner::EventKind::ContactEnded {
                particle,
                started_secs,
                peak_force_n,
                peak_secs,
                ..
            } => Some((
                format!("{}.{}", e.operator, particle.name()),
                *started_secs,
                *peak_force_n,
                *peak_secs,
            )),
            _ => None,
        })
        .collect()
}

#[test]
fn the_worst_contact_of_a_run_is_the_first_row_of_the_contacts_table() {
    let h = results_of("console-impact.ron");
    let summary = h.state().run_view().result.as_ref().unwrap().summary.clone();
    let ended = ended_contacts(&summary);
    let worst = ended
        .iter()
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .expect("console-impact has contacts")
        .clone();
    let first_started = ended.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert!(
        first_started.2 < worst.2,
        "the earliest contact is not the worst, so start order would fail this test"
    );
    let rows = contact_rows(&h);
    assert!(rows.len() >= ended.len(), "one row per contact: {rows:?}");
    let (top, _) = &rows[0];
    for part in [
        format!("Contact {} with", worst.0),
        format!("peak {:.2} kN", worst.2 / 1000.0),
        format!("from {:.3} s", worst.1),
    ] {
        assert!(top.contains(&part), "the top row {top:?} is the worst contact: {part}");
    }
}

#[test]
fn filtering_the_contacts_by_an_operator_shows_only_theirs() {
    let mut h = results_of("control-room-evacuation.ron");
    let name = "electrical operator";
    let summary = h.state().run_view().result.as_ref().unwrap().summary.clone();
    let theirs = summary
        .events
        .iter()
        .filter(|e| match &e.kind {
            quakesway_sim::runner::EventKind::ContactStarted { other_operator, .. } => {
                e.operator == name || other_operator.as_deref() == Some(name)
            }
            _ => false,
        })
        .count();
    let all = contact_rows(&h).len();
    assert!(theirs > 0 && theirs < all, "{theirs} of {all} contacts are {name}'s");

    h.get_by_label("Party").click();
    h.run();
    h.get_by_role_and_label(egui::Role::Button, name).click();
    h.run();
    assert_eq!(h.state().contact_table().operator.as_deref(), Some(name));
    let rows = contact_rows(&h);
    assert_eq!(rows.len(), theirs, "only {name}'s contacts: {rows:?}");
    for (label, _) in &rows {
        assert!(label.contains(name), "{label:?} is not {name}'s");
    }
    assert!(h.query_by_label(&format!("{theirs} of {all} contacts")).is_some());
}

#[test]
fn selecting_a_contact_shows_the_inspector_and_moves_the_cursor_to_its_peak() {
    let mut h = results_of("console-impact.ron");
    let summary = h.state().run_view().result.as_ref().unwrap().summary.clone();
    let worst = ended_contacts(&summary)
        .into_iter()
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .unwrap();
    assert!(
        h.query_by_label("Open in Rerun at this contact").is_none(),
        "no inspector before a choice"
    );
    assert!(
        h.state().run_view().cursor_secs > worst.3 + 1.0,
        "the cursor starts at the end"
    );

    let (top, _) = contact_rows(&h).remove(0);
    h.get_by_label(&top).click();
    // The contact's curve loads in the background, with a spinner: the UI
    // need not settle before it is there.
    h.run_ok();
    let view = h.state().run_view();
    // The time slider keeps to the stored frames (100 Hz): the nearest one.
    assert!(
        (view.cursor_secs - worst.3).abs() <= 0.005 + 1e-9,
        "the cursor moved to the peak at {} s: {} s",
        worst.3,
        view.cursor_secs
    );
    assert!(view.show_run && !view.playing);
    assert!(h.query_by_label("Contact").is_some(), "the inspector is shown");
    assert!(
        h.query_by_label_contains(&format!("at {:.3} s", worst.3)).is_some(),
        "it gives the peak time"
    );
    // The worst contact is the head on the floor; the run judged that blow
    // at its peak.
    assert!(worst.0.ends_with(".head"), "{worst:?}");
    let head = summary.operators[0]
        .injury
        .head_impacts
        .iter()
        .find(|f| f.hit == quakesway_sim::injury::Hit::Floor && f.secs == worst.3)
        .expect("a head finding for the worst contact");
    assert!(
        h.query_by_label_contains(&format!("head: HIC15 {:.0}", head.hic15))
            .is_some(),
        "the inspector names the injury the contact caused"
    );
    assert!(h.state().run_view().result.as_ref().unwrap().has_rrd);
    let rerun = h.get_by_label("Open in Rerun at this contact");
    assert!(!rerun.accesskit_node().is_disabled(), "the run has a recording");
}

#[test]
fn the_inspector_shows_the_contact_curve_at_step_resolution_and_steps_the_cursor() {
    let mut h = results_of("console-impact.ron");
    let result = h.state().run_view().result.as_ref().unwrap();
    let dt = result.scenario.scenario.dt_secs;
    let frame = 1.0 / result.scenario.scenario.output_rate_hz;
    let worst = ended_contacts(&result.summary)
        .into_iter()
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .unwrap();
    let (top, _) = contact_rows(&h).remove(0);
    h.get_by_label(&top).click();
    // The curve loads on a thread of its own, with a spinner that repaints.
    h.step();
    use quakesway_app::editor::results::CurveState;
    let start = Instant::now();
    let curve = loop {
        h.step();
        match h.state_mut().contact_curve() {
            CurveState::Ready(c) => break c.clone(),
            CurveState::Loading(_) if start.elapsed() < Duration::from_secs(60) => {
                std::thread::sleep(Duration::from_millis(10));
            }
            other => panic!("no curve: {other:?}"),
        }
    };
    // The curve is the run's: its peak is the contact's, at its time, and
    // the rows around it are one step apart.
    let (peak_at, peak_n) = curve
        .times_secs
        .iter()
        .zip(curve.normal_n.iter().zip(&curve.tangential_n))
        .map(|(t, (n, f))| (*t, n.hypot(*f)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(
        (peak_n - worst.2).abs() <= 1e-9 * worst.2,
        "{peak_n} N vs {} N",
        worst.2
    );
    assert!((peak_at - worst.3).abs() <= 1e-9, "{peak_at} s vs {} s", worst.3);
    let near: Vec<f64> = curve
        .times_secs
        .iter()
        .copied()
        .filter(|t| (t - peak_at).abs() <= 1e-3)
        .collect();
    assert!(near.len() >= 15, "step resolution around the peak: {near:?}");
    assert!(near.windows(2).all(|w| (w[1] - w[0] - dt).abs() < 1e-9), "{near:?}");

    // One step, then one frame, then back: the cursor moves by exactly that.
    click_in_view(&mut h, "Show the peak");
    assert!(h.query_by_label("Overlap").is_some() && h.query_by_label("Impulse").is_some());
    let at = h.state().run_view().cursor_secs;
    click_in_view(&mut h, "step ▶");
    let now = h.state().run_view().cursor_secs;
    assert!((now - (at + dt)).abs() < 1e-12, "one step on from {at} s is {now} s");
    click_in_view(&mut h, "◀ step");
    assert!((h.state().run_view().cursor_secs - at).abs() < 1e-12);
    click_in_view(&mut h, "frame ▶");
    assert!((h.state().run_view().cursor_secs - (at + frame)).abs() < 1e-12);
    click_in_view(&mut h, "◀ frame");
    assert!((h.state().run_view().cursor_secs - at).abs() < 1e-12);
    // The normal force at the peak row is shown.
    let i = curve.row_at(at).unwrap();
    assert!(
        h.query_by_label(&format!("{:.0} N", curve.normal_n[i])).is_some(),
        "the normal force at the cursor, {:.0} N",
        curve.normal_n[i]
    );

    // Playback from 1× down to 0.01×.
    assert_eq!(h.state().run_view().playback_speed, 1.0);
    h.get_by_label("speed").click();
    h.run();
    h.get_by_label("0.01×").click();
    h.run();
    assert_eq!(h.state().run_view().playback_speed, 0.01);
}

// --- Plan, plot, slider, history and preview ---

/// Which of the history list's `entries` is shown as the current one.
fn current_history_entry(h: &Harness<'_, EditorApp>, entries: &[&'static str]) -> Vec<&'static str> {
    use egui_kittest::kittest::NodeT as _;
    entries
        .iter()
        .copied()
        .filter(|e| h.get_by_label(e).accesskit_node().toggled() == Some(egui::accesskit::Toggled::True))
        .collect()
}

#[test]
fn clicking_a_history_entry_brings_the_document_to_the_state_after_it() {
    let mut h = harness(None);
    let opened = h.state().document().clone();
    click_button(&mut h, "Console");
    let p = floor(&h, 5.0, 5.0);
    click_at(&mut h, p);
    let after_console = h.state().document().clone();
    click_button(&mut h, "Operator");
    let p = floor(&h, 5.0, 3.0);
    click_at(&mut h, p);
    let after_operator = h.state().document().clone();
    let (a, b) = (floor(&h, 5.0, 5.0), floor(&h, 6.5, 5.5));
    drag(&mut h, a, b);
    let after_move = h.state().document().clone();
    let entries = ["As opened", "Place console", "Place operator", "Move console-1"];
    assert_eq!(current_history_entry(&h, &entries), ["Move console-1"]);

    // Two entries back: the console where it was placed, no operator yet.
    h.get_by_label("Place console").click();
    h.run();
    let doc = h.state().document();
    assert_eq!(doc.layout.furniture, after_console.layout.furniture);
    assert_eq!(doc.scenario.operators, after_console.scenario.operators);
    assert!(doc.scenario.operators.is_empty());
    assert_eq!(doc.layout.furniture[0].centre_m, [5.0, 5.0]);
    assert_eq!(*doc, after_console);
    assert_eq!(current_history_entry(&h, &entries), ["Place console"]);
    assert_eq!(h.state().history().redo_label(), Some("Place operator"));

    // Forward past both undone entries, back to the start, and to the middle.
    h.get_by_label("Move console-1").click();
    h.run();
    assert_eq!(*h.state().document(), after_move);
    assert_eq!(current_history_entry(&h, &entries), ["Move console-1"]);
    h.get_by_label("As opened").click();
    h.run();
    assert_eq!(*h.state().document(), opened);
    assert_eq!(current_history_entry(&h, &entries), ["As opened"]);
    h.get_by_label("Place operator").click();
    h.run();
    assert_eq!(*h.state().document(), after_operator);
    assert_eq!(current_history_entry(&h, &entries), ["Place operator"]);
    // The entries themselves are all kept.
    assert_eq!(h.state().history().len(), 3);
}

#[test]
fn a_furniture_or_operator_tool_outlines_what_a_click_would_place() {
    use quakesway_app::editor::plan::PlacementPreview;
    let mut h = harness(None);
    assert!(h.state().placement_preview().is_none());
    click_button(&mut h, "Cabinet");
    let p = floor(&h, 3.04, 2.97);
    h.event(Event::PointerMoved(p));
    h.run();
    let Some(PlacementPreview::Furniture(preview)) = h.state().placement_preview().cloned() else {
        panic!("no cabinet outline: {:?}", h.state().placement_preview());
    };
    assert_eq!(preview.centre_m, [3.0, 3.0], "snapped to the grid as a click is");
    assert_eq!(
        (preview.kind, preview.size_m),
        (FurnitureKind::Cabinet, [1.2, 0.6, 2.0])
    );
    click_at(&mut h, p);
    let placed = &h.state().document().layout.furniture[0];
    assert_eq!(
        (placed.kind, placed.centre_m, placed.size_m, placed.yaw_deg),
        (preview.kind, preview.centre_m, preview.size_m, preview.yaw_deg),
        "the piece lands where it was outlined"
    );
    assert!(
        h.state().placement_preview().is_none(),
        "placed: back to Select, no outline"
    );

    click_button(&mut h, "Operator");
    let p = floor(&h, 1.52, 4.46);
    h.event(Event::PointerMoved(p));
    h.run();
    let Some(PlacementPreview::Operator(preview)) = h.state().placement_preview().cloned() else {
        panic!("no operator outline: {:?}", h.state().placement_preview());
    };
    assert_eq!(preview.start_m, [1.5, 4.5]);
    click_at(&mut h, p);
    let placed = &h.state().document().scenario.operators[0];
    assert_eq!(
        (placed.start_m, placed.heading_deg),
        (preview.start_m, preview.heading_deg)
    );

    // Off the plan (over the tools), nothing is outlined.
    click_button(&mut h, "Desk");
    assert!(h.state().placement_preview().is_none());
}

#[test]
fn plan_labels_never_overlap_and_small_furniture_goes_unnamed_when_zoomed_out() {
    let mut h = harness(Some(repo().join("scenarios/control-room-evacuation.ron")));
    let overlaps = |labels: &[(String, egui::Rect)]| -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (k, (a, ra)) in labels.iter().enumerate() {
            for (b, rb) in &labels[k + 1..] {
                if ra.intersects(*rb) {
                    out.push((a.clone(), b.clone()));
                }
            }
        }
        out
    };
    let fitted = h.state().plan_labels().to_vec();
    let names: Vec<&str> = fitted.iter().map(|(n, _)| n.as_str()).collect();
    for name in [
        "reactor operator",
        "console-3",
        "cabinet-w1",
        "large display panel",
        "main door",
    ] {
        assert!(names.contains(&name), "{name} shown at the fitted zoom: {names:?}");
    }
    assert_eq!(overlaps(&fitted), []);

    // Select a cabinet, then zoom far out about the middle of the room.
    let p = floor(&h, 0.67, 6.0);
    click_at(&mut h, p);
    assert_eq!(h.state().selection().items().count(), 1);
    let centre = floor(&h, 10.0, 8.0);
    h.event(Event::PointerMoved(centre));
    h.event(Event::Zoom(0.25));
    h.run();
    let zoomed = h.state().plan_labels().to_vec();
    let names: Vec<&str> = zoomed.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(overlaps(&zoomed), [], "{zoomed:?}");
    assert!(
        names.contains(&"cabinet-w1"),
        "the selected cabinet keeps its name: {names:?}"
    );
    assert!(
        !names.contains(&"cabinet-w2"),
        "other cabinets are too small to name: {names:?}"
    );
    assert!(zoomed.len() < fitted.len());
    assert!(
        names.iter().any(|n| n.ends_with("operator")),
        "operators keep names first: {names:?}"
    );
}

#[test]
fn the_time_slider_takes_the_width_of_the_status_bar() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = still_scenario(dir.path(), 0.3);
    let mut h = harness(Some(scenario));
    h.state_mut().set_output_folder(None);
    click_button(&mut h, "Runs");
    click_button(&mut h, "▶ Run");
    assert!(
        wait_until(&mut h, Duration::from_secs(120), |app| app.run_view().result.is_some()),
        "the run did not end: {:?}",
        h.state().run_view().status
    );
    h.run();
    let slider = h.get_by_role_and_label(egui::accesskit::Role::Slider, "Time");
    let width = slider.rect().width();
    // The window is 1500 points wide; the controls after the slider need
    // about 600 of them.
    assert!(width > 700.0, "the time slider is only {width} points wide");
}

#[test]
fn the_ground_motion_key_is_below_the_plot_where_it_covers_nothing() {
    let mut h = harness(Some(repo().join("scenarios/control-room-evacuation.ron")));
    click_button(&mut h, "Ground motion");
    // The tab shows the record once it has loaded in the background.
    let start = Instant::now();
    while h.query_by_label("Ground-motion plot").is_none() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    h.run();
    let plot = h.get_by_label("Ground-motion plot").rect();
    for key in ["━ composite", "━ walking threshold 60 gal", "━ walking trigger"] {
        let entry = h.get_by_label_contains(key).rect();
        assert!(
            entry.top() >= plot.bottom(),
            "{key} at {entry:?} is not below the plot at {plot:?}"
        );
    }
}
