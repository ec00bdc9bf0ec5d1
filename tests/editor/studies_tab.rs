//! The Studies tab: a collected study's folder opened by typing it, its
//! fragility and risk map shown, the level changed, and a folder that holds
//! no study refused with the file named.

use std::path::Path;

use egui_kittest::kittest::Queryable as _;

use super::{click_button, click_in_view, harness, repo, type_into};

/// The smoke study run and collected into `dir` by the real binary.
fn collected_smoke_study(dir: &Path) {
    for args in [
        vec![
            "study",
            "run",
            "studies/smoke.ron",
            "--out",
            dir.to_str().unwrap(),
            "-q",
        ],
        vec!["study", "collect", dir.to_str().unwrap()],
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_quakesway"))
            .args(&args)
            .current_dir(repo())
            .output()
            .unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
}

/// Whether some widget's label contains `text`.
fn shows(h: &egui_kittest::Harness<'_, quakesway_app::editor::EditorApp>, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

/// Chooses level `level` (the `index`-th of `risk-map.json`), checks that
/// the tab lists its worst cell and that the plan's overlay is of it, and
/// returns that cell's text.
fn choose_level(
    h: &mut egui_kittest::Harness<'_, quakesway_app::editor::EditorApp>,
    map: &serde_json::Value,
    level: &'static str,
    index: usize,
) -> String {
    click_in_view(h, level);
    let worst = worst_cell_text(map, index);
    assert!(shows(h, &worst), "{worst}");
    let title = h.state().study_overlay_title();
    assert!(
        title.is_some_and(|t| t.ends_with(&format!("intensity {level}"))),
        "{title:?}"
    );
    worst
}

/// The largest P(fall) of any cell at level `l` of `risk-map.json`, as the tab prints it.
fn worst_cell_text(map: &serde_json::Value, l: usize) -> String {
    let worst = map["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["by_level"][l]["p_fall"].as_f64().unwrap())
        .fold(0.0, f64::max);
    format!("{:>4.0} %  operator at", 100.0 * worst)
}

#[test]
fn the_studies_tab_opens_a_collected_study_and_shows_its_risk_map_at_the_chosen_level() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("smoke");
    collected_smoke_study(&dir);
    let map: serde_json::Value = serde_json::from_slice(&std::fs::read(dir.join("risk-map.json")).unwrap()).unwrap();
    assert_eq!(map["levels"], serde_json::json!([5.0, 6.0, 7.0]));

    let mut h = harness(Some(repo().join("scenarios/standing-el-centro.ron")));
    click_button(&mut h, "Studies");
    type_into(&mut h, "Results folder", dir.to_str().unwrap());
    click_button(&mut h, "Open");
    assert!(shows(&h, "72 cases, 72 finished"));
    // The study's own scenario is open: no warning about another room.
    assert!(h.query_by_label("Open the study's scenario").is_none());
    // It lists the worst cells at the level chosen.
    let at_7 = choose_level(&mut h, &map, "7", 2);
    assert!(h.query_by_label("The most dangerous of 6 cells:").is_some());
    let at_5 = choose_level(&mut h, &map, "5", 0);
    assert_ne!(at_5, at_7, "the smoke study's worst cell differs between JMA 5 and 7");

    // Turning the overlay off leaves the plan without it.
    click_in_view(&mut h, "Show on the plan");
    assert!(h.state().study_overlay_title().is_none());

    // A folder with no study in it: the error names study.json, and the
    // study open before stays open.
    type_into(&mut h, "Results folder", tmp.path().to_str().unwrap());
    click_button(&mut h, "Open");
    assert!(shows(&h, "study.json"));
    assert!(shows(&h, "72 cases, 72 finished"));
}

#[test]
fn a_study_of_another_room_offers_to_open_its_scenario() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("smoke");
    collected_smoke_study(&dir);
    let mut h = harness(Some(repo().join("scenarios/control-room-evacuation.ron")));
    click_button(&mut h, "Studies");
    type_into(&mut h, "Results folder", dir.to_str().unwrap());
    click_button(&mut h, "Open");
    assert!(shows(&h, "The study's room is that of"));
    click_in_view(&mut h, "Open the study's scenario");
    assert!(h.query_by_label("Open the study's scenario").is_none());
    assert!(
        h.state()
            .files()
            .scenario_path
            .as_ref()
            .is_some_and(|p| p.ends_with("scenarios/standing-el-centro.ron"))
    );
}
