//! Study files: the cases are the Cartesian product in a stable order with
//! stable ids, each case's scenario is built from its id alone, and every
//! mistake is found before a case runs, named by the file and the field.

use std::path::{Path, PathBuf};

use quakesway_sim::scenario::{GroundMotionSource, Scaling};
use quakesway_sim::study::{CasePlan, Gait, StudyError};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A study written into a fresh temporary directory, which goes with it.
struct StudyFile {
    _dir: tempfile::TempDir,
    path: PathBuf,
}

impl std::ops::Deref for StudyFile {
    type Target = Path;

    fn deref(&self) -> &Path {
        &self.path
    }
}

/// Writes a study into a fresh temporary directory, removed when the file
/// is dropped; its base scenario and records are given by absolute paths.
fn study_file(name: &str, text: &str) -> StudyFile {
    let dir = tempfile::Builder::new()
        .prefix("quakesway-study-plan-")
        .tempdir()
        .unwrap();
    let path = dir.path().join(format!("{name}.ron"));
    std::fs::write(&path, text).unwrap();
    StudyFile { _dir: dir, path }
}

/// A study on the open floor with El Centro, `extra` spliced into it.
fn study_text(levels: &str, variations: &str) -> String {
    let repo = repo();
    format!(
        r#"Study(
    scenario: "{}",
    ground_motions: [
        Record(files: [
            "{elc}/RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
            "{elc}/RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
            "{elc}/RSN6_IMPVALL.I_I-ELC-UP.AT2",
        ], window_secs: Some((0.0, 10.0))),
    ],
    levels: {levels},
    axis_rotations_deg: [0.0, 45.0],
    variations: Variations({variations}),
)"#,
        repo.join("scenarios/case-b.ron").display(),
        elc = repo.join("data/ground-motions/peer-elcentro-1940").display(),
    )
}

fn errors(err: StudyError) -> String {
    match &err {
        StudyError::Invalid { .. } => err.to_string(),
        other => panic!("expected the study to be invalid, got {other}"),
    }
}

#[test]
fn the_shipped_smoke_study_expands_in_a_stable_order() {
    let plan = CasePlan::new(&repo().join("studies/smoke.ron")).unwrap();
    // Two records (the two folders of data/ground-motions), three levels,
    // two rotations, a 3 × 2 grid.
    assert_eq!(plan.dimensions(), [2, 3, 2, 6, 1, 1, 1]);
    assert_eq!(plan.len(), 72);
    let labels: Vec<&str> = plan.motions.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "../data/ground-motions/knet-aom003-2018",
            "../data/ground-motions/peer-elcentro-1940"
        ]
    );
    let first = plan.case(0).unwrap();
    let p = first.position.as_ref().unwrap();
    assert_eq!(
        (first.level, first.axis_rotation_deg, p.point_m),
        (5.0, 0.0, [11.0, 11.0])
    );
    // Positions run fastest here, then rotations, levels and records.
    assert_eq!(plan.case(1).unwrap().position.unwrap().point_m, [12.0, 11.0]);
    assert_eq!(plan.case(3).unwrap().position.unwrap().point_m, [11.0, 12.0]);
    assert_eq!(plan.case(6).unwrap().axis_rotation_deg, 90.0);
    assert_eq!(plan.case(12).unwrap().level, 6.0);
    let last = plan.case(71).unwrap();
    assert_eq!(last.motion, labels[1]);
    assert_eq!((last.level, last.axis_rotation_deg), (7.0, 90.0));
    assert!(plan.case(72).is_none());

    // A case is its id: built twice, or from a second plan, it is the same.
    let again = CasePlan::new(&repo().join("studies/smoke.ron")).unwrap();
    for id in [0, 17, 71] {
        let (case, scenario, operators) = plan.scenario(id).unwrap();
        assert_eq!(
            again.scenario(id).unwrap(),
            (case.clone(), scenario.clone(), operators.clone())
        );
        assert_eq!(operators[0].start_m, case.position.unwrap().point_m);
        assert_eq!(scenario.ground_motion.scale, Scaling::JmaIntensity(case.level));
        assert_eq!(scenario.ground_motion.axis_rotation_deg, case.axis_rotation_deg);
        assert_eq!(scenario.duration_secs, Some(20.0));
        let GroundMotionSource::Record { files, .. } = &scenario.ground_motion.source else {
            panic!("a record");
        };
        assert!(
            files
                .iter()
                .all(|f| Path::new(f).is_absolute() && Path::new(f).is_file()),
            "{files:?}"
        );
    }
}

#[test]
fn draws_gaits_and_headings_vary_only_the_varied_operators() {
    let text = study_text(
        "PgaGal([200.0, 400.0])",
        r#"operators: ["model-2"], gaits: [standing, walking], headings: [Turn(0.0), Face(90.0)],
        stature: Some(StatureDistribution(height_m: Normal(mean: 1.7, sd: 0.07, min: Some(1.5), max: Some(1.9)), mass_kg: Uniform(min: 55.0, max: 85.0))),
        reaction_delay_secs: Some(Uniform(min: 0.0, max: 3.0)), draws: 3, seed: 7"#,
    );
    let plan = CasePlan::new(&study_file("draws", &text)).unwrap();
    assert_eq!(plan.dimensions(), [1, 2, 2, 1, 2, 2, 3]);
    let mut drawn = Vec::new();
    for id in 0..plan.len() {
        let (case, scenario, ops) = plan.scenario(id).unwrap();
        let [one, two] = [&scenario.operators[0], &scenario.operators[1]];
        assert!(!ops[0].varied && ops[1].varied);
        assert!(
            one.stature.is_none() && one.goal_m.is_some(),
            "model-1 is left as it is"
        );
        let s = two.stature.unwrap();
        assert!(
            (1.5..=1.9).contains(&s.height_m) && (55.0..=85.0).contains(&s.mass_kg),
            "{s:?}"
        );
        assert!((0.0..=3.0).contains(&two.reaction_delay_secs));
        assert_eq!(two.goal_m.is_some(), case.gait == Some(Gait::Walking));
        if case.heading == Some(quakesway_sim::study::HeadingVariation::Face(90.0)) {
            assert_eq!(two.heading_deg, Some(90.0));
        }
        drawn.push((case.draw, s, two.reaction_delay_secs));
    }
    // Draw k is the same person in every case; different draws differ.
    for (draw, s, delay) in &drawn {
        let first = drawn.iter().find(|(d, _, _)| d == draw).unwrap();
        assert_eq!((first.1, first.2), (*s, *delay));
    }
    assert_ne!(drawn[0].1, drawn[1].1);
}

#[test]
fn every_mistake_is_named_by_its_field_before_any_case_runs() {
    let bad_levels =
        errors(CasePlan::new(&study_file("levels", &study_text("JmaIntensity([5.0, 9.0, 5.0])", ""))).unwrap_err());
    assert!(bad_levels.contains("levels[1]: must be between"), "{bad_levels}");
    assert!(bad_levels.contains("levels[2]: 5 is listed twice"), "{bad_levels}");
    assert!(
        bad_levels.contains("levels.ron"),
        "the message names the file: {bad_levels}"
    );

    let grid = r#"positions: [PositionGrid(operator: "nobody", region_m: ((1.0, 1.0), (2.0, 2.0)), spacing_m: 0.5)]"#;
    let e = errors(CasePlan::new(&study_file("grid", &study_text("Factor([1.0])", grid))).unwrap_err());
    assert!(e.contains("variations.positions[0].operator"), "{e}");

    let off = r#"positions: [PositionGrid(operator: "model-1", region_m: ((1.0, 1.0), (99.0, 2.0)), spacing_m: 0.5)]"#;
    let e = errors(CasePlan::new(&study_file("off", &study_text("Factor([1.0])", off))).unwrap_err());
    assert!(e.contains("variations.positions[0].region_m[1][0]"), "{e}");

    let normal = r#"stature: Some(StatureDistribution(height_m: Normal(mean: 170.0, sd: 7.0), mass_kg: Fixed(70.0)))"#;
    let e = errors(CasePlan::new(&study_file("normal", &study_text("Factor([1.0])", normal))).unwrap_err());
    assert!(e.contains("variations.stature.height_m"), "{e}");

    let draws = "draws: 4";
    let e = errors(CasePlan::new(&study_file("draws0", &study_text("Factor([1.0])", draws))).unwrap_err());
    assert!(e.contains("variations.draws"), "{e}");

    let missing = study_text("Factor([1.0])", "").replace("ELC-UP.AT2", "ELC-XX.AT2");
    let e = errors(CasePlan::new(&study_file("missing", &missing)).unwrap_err());
    assert!(e.contains("ground_motions[0].files[2]: no file"), "{e}");

    // A window past the record's end is found at planning, not in a case.
    let late = study_text("Factor([1.0])", "").replace("(0.0, 10.0)", "(100.0, 110.0)");
    let e = errors(CasePlan::new(&study_file("late", &late)).unwrap_err());
    assert!(
        e.contains("ground_motions[0]") && e.contains("the window starts at 100 s"),
        "{e}"
    );

    // A syntax error names the line and the field.
    let typo = study_text("Factor([1.0])", "").replace("axis_rotations_deg", "axis_rotation_deg");
    let e = CasePlan::new(&study_file("typo", &typo)).unwrap_err().to_string();
    assert!(e.contains("axis_rotation_deg") && e.contains("typo.ron"), "{e}");
}

#[test]
fn grid_points_near_furniture_or_operators_are_left_out() {
    let repo = repo();
    let text = format!(
        r#"Study(
    scenario: "{}",
    ground_motions: [Synthetic(preset: tohoku_like, seeds: [1], window_secs: Some((0.0, 5.0)))],
    levels: JmaIntensity([5.0]),
    variations: Variations(gaits: [standing], positions: [
        PositionGrid(operator: "reactor operator", region_m: ((4.0, 6.5), (16.0, 12.5)), spacing_m: 0.5, furniture_clearance_m: 0.3),
    ]),
)"#,
        repo.join("scenarios/control-room-evacuation.ron").display()
    );
    let plan = CasePlan::new(&study_file("clearance", &text)).unwrap();
    assert_eq!(plan.positions.len() + plan.dropped_points, 25 * 13);
    assert!(plan.dropped_points > 0, "the consoles are in the region");
    // No kept point is on a console: each runs as a scenario would.
    for id in 0..plan.len() {
        let (_, scenario, _) = plan.scenario(id).unwrap();
        let mut issues = quakesway_sim::scenario::Issues::default();
        let layout = quakesway_sim::scenario::Layout::from_path(&repo.join("layouts/main-control-room.ron")).unwrap();
        let obstacles =
            quakesway_sim::obstacle::ObstacleSet::new(quakesway_sim::obstacle::ObstacleBox::from_layout(&layout));
        quakesway_sim::scenario::check_scenario(&scenario, &layout, &obstacles, &mut issues);
        assert!(issues.is_ok(), "{:?}", issues.errors);
        if id > 20 {
            break;
        }
    }
}
