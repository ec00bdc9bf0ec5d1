//! End-to-end tests of the headless command line: `run`, `check`, `motion`
//! and `schema`, through the real binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn quakesway(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quakesway"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("the quakesway binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes `text` as `name` in a fresh directory and returns its path.
fn scratch_file(dir: &tempfile::TempDir, name: &str, text: &str) -> PathBuf {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A scenario on the repository's open floor, with `operators` and extra fields spliced in.
fn scenario_text(operators: &str, extra: &str) -> String {
    let layout = repo().join("layouts/open-floor.ron");
    format!(
        r#"Scenario(
    layout: File("{}"),
    operators: [{operators}],
    ground_motion: GroundMotionSpec(source: Still),
    duration_secs: Some(0.5),
    {extra}
)"#,
        layout.display()
    )
}

#[test]
fn run_writes_the_documented_summary_and_timeseries() {
    let out = tempfile::tempdir().unwrap();
    let o = quakesway(&["run", "scenarios/case-b.ron", "--out", out.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("worst contact: "),
        "the text summary names the worst contact:\n{stdout}"
    );

    let summary: Value = serde_json::from_slice(&std::fs::read(out.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["scenario"], "case-b");
    assert_eq!(summary["dt_secs"], 1e-4);
    assert!((summary["duration_secs"].as_f64().unwrap() - 62.0).abs() < 1e-9);
    let gm = &summary["ground_motion"];
    assert_eq!(gm["pga_gal"].as_array().unwrap().len(), 3);
    assert!(gm["jma_intensity"].is_number() && gm["jma_class"].is_string());
    let trigger = gm["walk_trigger_secs"].as_f64().unwrap();
    assert!((trigger - 29.7).abs() <= 0.3, "trigger {trigger}");
    let operators = summary["operators"].as_array().unwrap();
    assert_eq!(operators.len(), 2);
    for op in operators {
        // At the first step at or after the trigger.
        let started = op["walking_started_secs"].as_f64().unwrap();
        assert!(
            started >= trigger && started < trigger + 1e-4,
            "set off at {started}, trigger {trigger}"
        );
        assert_eq!(op["fell"], false);
        assert!(op["fall_secs"].is_null());
        assert!(op.get("reached_goal_secs").is_some());
        for particle in ["head", "hip", "foot"] {
            let p = &op["peak_contact_force_n"][particle];
            for field in ["fb", "lr", "vertical", "magnitude"] {
                assert!(p[field].as_f64().unwrap() >= 0.0, "{particle}.{field}");
            }
            assert!(p.get("fb_secs").is_some());
        }
        let hip = &op["peak_contact_force_n"]["hip"];
        assert!(hip["magnitude"].as_f64().unwrap() >= hip["fb"].as_f64().unwrap());
        let first = op["first_contact_secs"].as_f64().unwrap();
        assert!((35.0..46.0).contains(&first), "first contact {first}");
    }
    let events = summary["events"].as_array().unwrap();
    let kinds: Vec<&str> = events.iter().map(|e| e["kind"].as_str().unwrap()).collect();
    for kind in ["walking-started", "contact-started", "contact-ended"] {
        assert!(kinds.contains(&kind), "{kind} in {kinds:?}");
    }
    for e in events {
        assert!(e["secs"].is_number() && e["operator"].is_string());
    }
    let times: Vec<f64> = events.iter().map(|e| e["secs"].as_f64().unwrap()).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "events in time order");

    // The CSV: units in every column name, one row per output frame, and
    // contact forces no larger than the summary's peaks (the CSV is sampled).
    let csv = std::fs::read_to_string(out.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..4], ["t_s", "floor_ax_m_s2", "floor_ay_m_s2", "floor_az_m_s2"]);
    for column in &header[4..] {
        let (operator, name) = column.split_once('.').unwrap();
        assert!(operator == "model-1" || operator == "model-2");
        let has_unit = ["_m", "_n", "_rad", "_deg", "_g"].iter().any(|u| name.ends_with(u)) || name == "mode";
        assert!(has_unit, "column {column} names its unit");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 62 * 100 + 1, "one row per 1/100 s, both ends included");
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let hip_fb = column("model-1.hip_force_fb_n");
    let csv_peak = rows
        .iter()
        .map(|r| r[hip_fb].parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max);
    let summary_peak = operators[0]["peak_contact_force_n"]["hip"]["fb"].as_f64().unwrap();
    assert!(
        csv_peak > 0.0 && csv_peak <= summary_peak + 1e-9,
        "{csv_peak} vs {summary_peak}"
    );
    // The free-head acceleration closes each operator's columns; sampled, so
    // never above the head finding's peak.
    for (i, name) in ["model-1", "model-2"].into_iter().enumerate() {
        let head_g = column(&format!("{name}.head_acceleration_g"));
        assert_eq!(header[head_g - 1], format!("{name}.hip_floor_vertical_n"));
        let csv_peak_g = rows
            .iter()
            .map(|r| r[head_g].parse::<f64>().unwrap())
            .fold(0.0, f64::max);
        assert!(csv_peak_g.is_finite() && csv_peak_g >= 0.0, "{name}: {csv_peak_g}");
        let head = &operators[i]["injury"]["head"];
        let finding_peak_g = head["peak_acceleration_g"].as_f64().unwrap_or(0.0);
        assert!(
            csv_peak_g <= finding_peak_g + 1e-9,
            "{name}: CSV {csv_peak_g} g, finding {finding_peak_g} g"
        );
    }
    // Each operator's line in the text summary is followed by its injury
    // severity, or says it has no findings.
    for (op, name) in operators.iter().zip(["model-1", "model-2"]) {
        let mut lines = stdout.lines().skip_while(|l| !l.starts_with(&format!("  {name}:")));
        assert!(lines.next().is_some(), "{name} in the text summary:\n{stdout}");
        let next = lines.next().unwrap_or_default();
        let severity = op["injury"]["severity"].as_str().unwrap();
        if op["injury"]["head"].is_null() && op["injury"]["hip"].is_null() && op["injury"]["fall"].is_null() {
            assert_eq!(next, "    no injury findings", "{name}:\n{stdout}");
        } else {
            assert_eq!(next, format!("    injury: {severity}"), "{name}:\n{stdout}");
        }
    }
}

#[test]
fn the_console_impact_names_the_console_and_judges_the_head() {
    let out = tempfile::tempdir().unwrap();
    let o = quakesway(&[
        "run",
        "scenarios/console-impact.ron",
        "-q",
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: Value = serde_json::from_slice(&std::fs::read(out.path().join("summary.json")).unwrap()).unwrap();
    let operator = &summary["operators"][0];
    assert_eq!(operator["worst_obstacle"]["obstacle"], "console-3", "{operator:#}");
    let injury = &operator["injury"];
    // He falls, lands head first on the floor, and rolls into console-3:
    // two head impacts, each naming what the head hit, each judged.
    let impacts = injury["head_impacts"].as_array().unwrap();
    let head = impacts
        .iter()
        .find(|h| h["hit"]["kind"] == "obstacle" && h["hit"]["obstacle"] == "console-3")
        .unwrap_or_else(|| panic!("no head impact on console-3: {injury:#}"));
    let secs = head["secs"].as_f64().unwrap();
    let worst = &injury["head"];
    assert!(impacts.contains(worst), "the worst head impact is one of them");
    assert!(worst["hic15"].as_f64().unwrap() >= head["hic15"].as_f64().unwrap());
    let [start, end] = [0, 1].map(|k| head["impact_secs"][k].as_f64().unwrap());
    assert!(start <= secs && secs <= end, "{injury:#}");
    let hic15 = head["hic15"].as_f64().unwrap();
    assert!(hic15.is_finite() && hic15 > 0.0, "HIC15 {hic15}");
    let [t1, t2] = [0, 1].map(|k| head["hic15_window_secs"][k].as_f64().unwrap());
    assert!(t1 < t2 && t2 - t1 <= 0.015 + 1e-9, "window {t1}..{t2}");
    let mut previous = 1.0;
    for p in ["p_ais2", "p_ais3", "p_ais4"] {
        let v = head[p].as_f64().unwrap();
        assert!(v > 0.0 && v < 1.0, "{p} = {v}");
        assert!(v <= previous, "{p} = {v}: the risk of a worse injury is no larger");
        previous = v;
    }
    assert!(head["peak_acceleration_g"].as_f64().unwrap() > 0.0);
    assert!(head["peak_force_n"].as_f64().unwrap() > 0.0);
    // Severity follows MODEL.md §8 from the findings themselves.
    let serious = worst["p_ais3"].as_f64().unwrap() >= 0.1
        || worst["skull_fracture"] == true
        || injury["hip"]["hip_fracture"] == true;
    assert!(serious, "the fall on the floor passes a serious criterion: {injury:#}");
    assert_eq!(injury["severity"], "serious", "{injury:#}");
}

#[test]
fn same_scenario_gives_the_same_bytes_on_any_thread_count() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let c = tempfile::tempdir().unwrap();
    for (dir, threads) in [(&a, "1"), (&b, "1"), (&c, "2")] {
        let o = quakesway(&[
            "run",
            "scenarios/case-a.ron",
            "-q",
            "--threads",
            threads,
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    for file in ["summary.json", "timeseries.csv"] {
        let first = std::fs::read(a.path().join(file)).unwrap();
        assert_eq!(first, std::fs::read(b.path().join(file)).unwrap(), "{file} twice");
        assert_eq!(
            first,
            std::fs::read(c.path().join(file)).unwrap(),
            "{file} on two threads"
        );
    }
}

#[test]
fn a_killed_run_leaves_the_earlier_results_intact() {
    let out = tempfile::tempdir().unwrap();
    let out_arg = out.path().to_str().unwrap();
    let o = quakesway(&["run", "scenarios/case-a.ron", "-q", "--out", out_arg]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = std::fs::read(out.path().join("summary.json")).unwrap();
    let timeseries = std::fs::read(out.path().join("timeseries.csv")).unwrap();

    let mut child = Command::new(env!("CARGO_BIN_EXE_quakesway"))
        .args(["run", "scenarios/control-room-evacuation.ron", "-q", "--out", out_arg])
        .current_dir(repo())
        .spawn()
        .unwrap();
    // Mid-run: the 120 s scenario takes over a second to simulate.
    std::thread::sleep(std::time::Duration::from_millis(400));
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success(), "the run was interrupted");
    assert_eq!(std::fs::read(out.path().join("summary.json")).unwrap(), summary);
    assert_eq!(std::fs::read(out.path().join("timeseries.csv")).unwrap(), timeseries);
}

#[test]
fn invalid_input_exits_2_naming_the_file_the_field_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let standing = r#"OperatorSpec(name: "a", start_m: (5.0, 5.0))"#;
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "unknown-field.ron",
            scenario_text(standing, "walking_threshold: 60.0,"),
            vec!["walking_threshold", "line"],
        ),
        (
            "negative-mass.ron",
            scenario_text(
                r#"OperatorSpec(name: "a", start_m: (5.0, 5.0), body: (leg_mass_kg: -19.0))"#,
                "",
            ),
            vec!["operators[0].body.leg_mass_kg", "-19"],
        ),
        (
            "centimetres.ron",
            scenario_text(
                r#"OperatorSpec(name: "a", start_m: (5.0, 5.0), goal_m: Some((6.0, 6.0)), walking_speed_m_s: 130.0)"#,
                "",
            ),
            vec!["operators[0].walking_speed_m_s", "130"],
        ),
        (
            "big-step.ron",
            scenario_text(standing, "dt_secs: 0.01,"),
            vec!["dt_secs", "stiffest contact"],
        ),
        (
            "off-floor.ron",
            scenario_text(r#"OperatorSpec(name: "a", start_m: (50.0, 5.0))"#, ""),
            vec!["operators[0].start_m", "off the"],
        ),
        (
            "overlap.ron",
            scenario_text(
                r#"OperatorSpec(name: "a", start_m: (5.0, 5.0)), OperatorSpec(name: "b", start_m: (5.1, 5.0))"#,
                "",
            ),
            vec!["operators[1].start_m", "overlapping a"],
        ),
        (
            "bad-rate.ron",
            scenario_text(standing, "output_rate_hz: 300.0,"),
            vec!["output_rate_hz", "whole number"],
        ),
        (
            "coarse-not-a-multiple.ron",
            scenario_text(standing, "coarse_dt_secs: Some(0.00015),"),
            vec!["coarse_dt_secs", "whole multiple of dt_secs"],
        ),
        (
            "coarse-not-in-the-output-period.ron",
            scenario_text(standing, "coarse_dt_secs: Some(0.0003),"),
            vec!["coarse_dt_secs", "output period"],
        ),
        ("not-ron.ron", "Scenario(layout: ".to_owned(), vec!["line 1"]),
    ];
    for (name, text, expected) in cases {
        let path = scratch_file(&dir, name, &text);
        let o = quakesway(&["check", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        let message = stderr(&o);
        for needle in expected.iter().chain([&path.to_str().unwrap()]) {
            assert!(message.contains(needle), "{name}: expected {needle:?} in {message}");
        }
        // `run` refuses the same file the same way, and writes nothing.
        let out = dir.path().join(format!("out-{name}"));
        let o = quakesway(&["run", path.to_str().unwrap(), "-q", "--out", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(!out.exists(), "{name}: no output for invalid input");
    }
    let o = quakesway(&["run", "scenarios/does-not-exist.ron"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does-not-exist.ron"));
}

#[test]
fn an_operator_inside_furniture_is_named_with_the_furniture() {
    let dir = tempfile::tempdir().unwrap();
    let layout = repo().join("layouts/main-control-room.ron");
    // console-3's centre.
    let text = format!(
        r#"Scenario(layout: File("{}"), operators: [OperatorSpec(name: "a", start_m: (9.039, 8.771))],
            ground_motion: GroundMotionSpec(source: Still), duration_secs: Some(1.0))"#,
        layout.display()
    );
    let path = scratch_file(&dir, "inside.ron", &text);
    let o = quakesway(&["check", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let message = stderr(&o);
    assert!(
        message.contains("operators[0].start_m") && message.contains("\"console-3\""),
        "{message}"
    );
}

#[test]
fn a_broken_record_is_reported_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let source = repo().join("data/ground-motions/peer-elcentro-1940/RSN6_IMPVALL.I_I-ELC180-hor1.AT2");
    let mut text = std::fs::read_to_string(source).unwrap();
    text = text.replacen("   .1000268E-02", "   .10OO268E-02", 1);
    let record = scratch_file(&dir, "broken.AT2", &text);
    let scenario = scratch_file(
        &dir,
        "broken-record.ron",
        &format!(
            r#"Scenario(layout: Inline(Layout(floor_size_m: (10.0, 10.0))),
                operators: [OperatorSpec(name: "a", start_m: (5.0, 5.0))],
                ground_motion: GroundMotionSpec(source: Record(files: ["{}"])))"#,
            record.display()
        ),
    );
    let o = quakesway(&["run", scenario.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(
        message.contains("line 5") && message.contains("broken.AT2"),
        "{message}"
    );
}

#[test]
fn json_scenarios_run_like_ron_ones() {
    let dir = tempfile::tempdir().unwrap();
    let ron_path = repo().join("scenarios/standing-el-centro.ron");
    let scenario: quakesway_sim::scenario::Scenario = quakesway_sim::scenario::parse_document(
        &std::fs::read_to_string(&ron_path).unwrap(),
        quakesway_sim::scenario::DocumentFormat::Ron,
        &ron_path,
    )
    .unwrap();
    let mut json: Value = serde_json::to_value(&scenario).unwrap();
    // Relative paths resolve against the scenario file: point them back at the repository.
    let fix = |s: &str| repo().join("scenarios").join(s).display().to_string();
    json["layout"]["File"] = Value::String(fix("../layouts/open-floor.ron"));
    for f in json["ground_motion"]["source"]["Record"]["files"]
        .as_array_mut()
        .unwrap()
    {
        *f = Value::String(fix(f.as_str().unwrap()));
    }
    let path = scratch_file(&dir, "standing.json", &serde_json::to_string_pretty(&json).unwrap());
    let a = dir.path().join("json");
    let b = dir.path().join("ron");
    assert!(
        quakesway(&["run", path.to_str().unwrap(), "-q", "--out", a.to_str().unwrap()])
            .status
            .success()
    );
    assert!(
        quakesway(&[
            "run",
            "scenarios/standing-el-centro.ron",
            "-q",
            "--out",
            b.to_str().unwrap()
        ])
        .status
        .success()
    );
    let read = |d: &Path| -> Value { serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap() };
    let (sa, sb) = (read(&a), read(&b));
    assert_eq!(sa["operators"], sb["operators"]);
    assert_eq!(
        sa["ground_motion"]["jma_intensity"],
        sb["ground_motion"]["jma_intensity"]
    );
}

#[test]
fn motion_describes_the_real_records() {
    let o = quakesway(&[
        "motion",
        "--json",
        "data/ground-motions/knet-aom003-2018/AOM0031801241951.NS",
        "data/ground-motions/knet-aom003-2018/AOM0031801241951.EW",
        "data/ground-motions/knet-aom003-2018/AOM0031801241951.UD",
        "data/ground-motions/peer-elcentro-1940/RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
        "data/ground-motions/peer-elcentro-1940/RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
        "data/ground-motions/peer-elcentro-1940/RSN6_IMPVALL.I_I-ELC-UP.AT2",
        "--preset",
        "tohoku-like",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let reports: Value = serde_json::from_slice(&o.stdout).unwrap();
    let reports = reports.as_array().unwrap();
    assert_eq!(reports.len(), 3, "K-NET, El Centro and the synthetic record");
    let (knet, elcentro, synthetic) = (&reports[0], &reports[1], &reports[2]);
    // K-NET headers: Max. Acc. 22.485 (E-W), 17.338 (N-S), 9.661 (U-D) gal.
    for (axis, header) in [22.485, 17.338, 9.661].into_iter().enumerate() {
        let pga = knet["pga_gal"][axis].as_f64().unwrap();
        assert!((pga - header).abs() / header < 0.01, "K-NET axis {axis}: {pga}");
    }
    assert_eq!(knet["sample_rate_hz"], 100.0);
    assert!((knet["duration_secs"].as_f64().unwrap() - 128.0).abs() < 0.1);
    assert!(knet["threshold_reached_secs"].is_null(), "22 gal never reaches 60 gal");
    assert_eq!(knet["jma_class"], "3");
    // El Centro: 0.281 g (180°, south) and 0.211 g (270°, west).
    let g = 980.665;
    assert!((elcentro["pga_gal"][1].as_f64().unwrap() - 0.281 * g).abs() < 0.01 * 0.281 * g);
    assert!((elcentro["pga_gal"][0].as_f64().unwrap() - 0.211 * g).abs() < 0.01 * 0.211 * g);
    assert_eq!(elcentro["jma_class"], "5強");
    let trigger = synthetic["threshold_reached_secs"].as_f64().unwrap();
    assert!((trigger - 29.7).abs() <= 0.3);
    assert_eq!(synthetic["jma_class"], "6強");
}

#[test]
fn schema_describes_both_documents() {
    let o = quakesway(&["schema"]);
    assert!(o.status.success());
    let schema: Value = serde_json::from_slice(&o.stdout).unwrap();
    let defs = &schema["$defs"];
    let scenario = &defs["Scenario"];
    let layout = &defs["Layout"];
    for field in [
        "layout",
        "operators",
        "ground_motion",
        "dt_secs",
        "walk_threshold_gal",
        "contact_formulation",
    ] {
        assert!(scenario["properties"].get(field).is_some(), "scenario.{field}");
    }
    for field in ["floor_size_m", "walls", "furniture", "doors"] {
        assert!(layout["properties"].get(field).is_some(), "layout.{field}");
    }
    // deny_unknown_fields shows as additionalProperties: false.
    assert_eq!(scenario["additionalProperties"], false);
    assert_eq!(schema["oneOf"].as_array().unwrap().len(), 2);
    for which in ["scenario", "layout"] {
        let o = quakesway(&["schema", which]);
        assert!(o.status.success());
        let _: Value = serde_json::from_slice(&o.stdout).unwrap();
    }
}

#[test]
fn shipped_scenarios_and_layouts_check() {
    let mut files: Vec<String> = Vec::new();
    for dir in ["scenarios", "layouts"] {
        for entry in std::fs::read_dir(repo().join(dir)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "ron") {
                files.push(path.display().to_string());
            }
        }
    }
    assert!(files.len() >= 8, "{files:?}");
    let args: Vec<&str> = std::iter::once("check")
        .chain(files.iter().map(String::as_str))
        .collect();
    let o = quakesway(&args);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn the_format_documentation_examples_parse() {
    use quakesway_sim::scenario::{DocumentFormat, Layout, Scenario, parse_document};
    let doc_path = repo().join("docs/scenario-format.md");
    let doc = std::fs::read_to_string(&doc_path).unwrap();
    let blocks: Vec<&str> = doc
        .split("```ron\n")
        .skip(1)
        .map(|b| b.split("```").next().unwrap())
        .collect();
    assert_eq!(blocks.len(), 4, "layout, scenario, contact and injury examples");
    let layout: Layout = parse_document(blocks[0], DocumentFormat::Ron, &doc_path).unwrap();
    assert_eq!(layout.furniture[0].name, "console-3");
    let scenario: Scenario = parse_document(blocks[1], DocumentFormat::Ron, &doc_path).unwrap();
    assert_eq!(scenario.operators[0].body.head_radius_m, 0.10);
    let wrapped = format!(
        "Scenario(layout: File(\"x.ron\"), operators: [], ground_motion: GroundMotionSpec(source: Still), {})",
        blocks[2]
    );
    let with_contact: Scenario = parse_document(&wrapped, DocumentFormat::Ron, &doc_path).unwrap();
    assert_eq!(with_contact.contact, quakesway_sim::contact::ContactParams::default());
    let wrapped = format!(
        "Scenario(layout: File(\"x.ron\"), operators: [], ground_motion: GroundMotionSpec(source: Still), {})",
        blocks[3]
    );
    let with_injury: Scenario = parse_document(&wrapped, DocumentFormat::Ron, &doc_path).unwrap();
    assert_eq!(with_injury.injury, quakesway_sim::injury::InjuryParams::default());
}
