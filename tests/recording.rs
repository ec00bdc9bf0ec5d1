//! End-to-end tests of Rerun recordings (`quakesway run --rrd/--spawn/--connect`):
//! a recording read back with the SDK's own decoder is true to the
//! simulation, files are atomic, and a missing viewer never stops a run.

#[path = "recording/collisions.rs"]
mod collisions;
mod support;

use std::net::TcpListener;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use quakesway_app::recording::{
    EntityPaths, RecordingOptions, RecordingTarget, RerunSink, SDK_VERSION, TIMELINE, viewer_install_hint,
};
use quakesway_sim::ground_motion::GroundDisplacement;
use quakesway_sim::operator::ParticleKind;
use quakesway_sim::runner::{Frame, FrameSink, Simulation, Summary};
use quakesway_sim::scenario::ResolvedScenario;
use serde_json::Value;
use support::recording_reader::RecordingReader;
use support::{quakesway, quakesway_command, repo, short_scenario, stderr};

/// Counts what a recording of a run must hold, from the run itself.
#[derive(Default)]
struct Expected {
    /// Frames on the output rate.
    output_frames: u64,
    /// Largest free-head acceleration of operator 0 in any frame, g.
    peak_head_g_of_first: f64,
    /// The run's summary.
    summary: Option<Summary>,
}

impl FrameSink for Expected {
    fn frame(&mut self, frame: &Frame) {
        if frame.on_output_rate {
            self.output_frames += 1;
        }
        if let Some(o) = frame.operators.first() {
            self.peak_head_g_of_first = self.peak_head_g_of_first.max(o.head_acceleration_g);
        }
    }
    fn every_step_during_contact(&self) -> bool {
        true
    }
    fn end(&mut self, summary: &Summary) {
        self.summary = Some(summary.clone());
    }
}

fn expected_of(scenario: &Path) -> Expected {
    let scenario = Arc::new(ResolvedScenario::from_path(scenario).unwrap());
    let mut sim = Simulation::new(scenario).unwrap();
    let mut expected = Expected::default();
    sim.run(&mut expected, 1 << 20, |_| true);
    expected
}

fn read(path: &Path) -> RecordingReader {
    RecordingReader::read(&std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())))
}

/// Largest absolute value of each of the three body-frame components.
fn peaks(rows: &[(i64, Vec<f64>)]) -> [f64; 3] {
    let mut p = [0.0_f64; 3];
    for (_, v) in rows {
        for k in 0..3 {
            p[k] = p[k].max(v[k].abs());
        }
    }
    p
}

#[test]
fn a_recording_of_case_a_is_true_to_the_simulation() {
    let out = tempfile::tempdir().unwrap();
    let rrd = out.path().join("case-a.rrd");
    let o = quakesway(&[
        "run",
        "scenarios/case-a.ron",
        "--out",
        out.path().to_str().unwrap(),
        "--rrd",
        rrd.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: Value = serde_json::from_slice(&std::fs::read(out.path().join("summary.json")).unwrap()).unwrap();
    let rec = read(&rrd);

    // Complete: the footer is there (one manifest per store with data).
    assert!(rec.manifests >= 1, "the recording has its footer");
    assert!(rec.application_ids.contains("quakesway"), "{:?}", rec.application_ids);

    // The entities of the issue.
    let paths = rec.entity_paths();
    for op in ["model-1", "model-2"] {
        for leaf in ["body", "route", "goal"] {
            assert!(
                paths.contains(&format!("/world/room/operators/{op}/{leaf}")),
                "{op} {leaf} in {paths:?}"
            );
        }
        for series in [
            "contact_force/head",
            "contact_force/hip",
            "contact_force/foot",
            "head_acceleration",
            "angles",
            "cop",
        ] {
            assert!(
                paths.contains(&format!("/series/{op}/{series}")),
                "{op} {series} in {paths:?}"
            );
        }
    }
    for p in [
        EntityPaths::WORLD,
        EntityPaths::FLOOR,
        EntityPaths::FLOOR_ACCELERATION,
        EntityPaths::WALK_THRESHOLD,
        EntityPaths::FLOOR_DISPLACEMENT,
        EntityPaths::LEGEND,
        EntityPaths::SUMMARY,
    ] {
        assert!(paths.contains(&format!("/{p}")), "{p} in {paths:?}");
    }
    assert!(rec.has(&format!("/{}", EntityPaths::WORLD), "ViewCoordinates:xyz"));
    let expected = expected_of(&repo().join("scenarios/case-a.ron"));
    let dt = summary["dt_secs"].as_f64().unwrap();
    let coarse_dt = summary["coarse_dt_secs"].as_f64().unwrap_or(dt);
    let duration = summary["duration_secs"].as_f64().unwrap();
    assert_eq!(
        expected.output_frames,
        (duration / 0.01).round() as u64 + 1,
        "100 Hz output frames"
    );

    // People drawn as people: legs and trunk as capsules, the head, and the
    // contact spheres as their own translucent layer.
    let body = "/world/room/operators/model-1/body";
    let spheres = "/world/room/operators/model-1/contact_spheres";
    for component in [
        "Capsules3D:lengths",
        "Capsules3D:translations",
        "Capsules3D:quaternions",
        "Capsules3D:radii",
        "Ellipsoids3D:centers",
        "Ellipsoids3D:half_sizes",
        "Points3D:positions",
    ] {
        assert!(rec.has(body, component), "{body} has {component}");
    }
    let radii = rec.rows_f64_of_f32(body, "Capsules3D:radii");
    assert_eq!(radii.len(), 1);
    let [leg_r, trunk_r] = [radii[0].1[0], radii[0].1[1]];
    assert!(
        (0.05..0.12).contains(&leg_r) && (0.09..0.18).contains(&trunk_r) && trunk_r > leg_r,
        "capsules of a 1.7 m, 64 kg body: legs {leg_r} m, trunk {trunk_r} m"
    );
    let sphere_radii = rec.rows_f32(spheres, "Ellipsoids3D:half_sizes");
    assert_eq!(
        sphere_radii[0].1,
        [0.09, 0.09, 0.09, 0.16, 0.16, 0.16, 0.10, 0.10, 0.10].map(|r: f64| r as f32)
    );
    let colours = rec.rows_u32(spheres, "Ellipsoids3D:colors");
    assert!(colours[0].1.iter().all(|c| c & 0xff < 0xff), "translucent: {colours:?}");
    // Each operator has its own colour.
    let own = |op: &str| rec.rows_u32(&format!("/world/room/operators/{op}/body"), "Capsules3D:colors")[0].1[0];
    assert_ne!(own("model-1"), own("model-2"));

    // The capsules join the contact spheres' centres in every frame: legs
    // from the foot to the hip, the trunk from the hip up to the head.
    let centres = rec.rows_f32(spheres, "Ellipsoids3D:centers");
    let starts = rec.rows_f32(body, "Capsules3D:translations");
    let lengths = rec.rows_f64_of_f32(body, "Capsules3D:lengths");
    assert_eq!(centres.len(), starts.len());
    assert_eq!(centres.len(), lengths.len());
    for ((c, s), l) in centres.iter().zip(&starts).zip(&lengths).step_by(53) {
        let [head, hip, foot] = [&c.1[0..3], &c.1[3..6], &c.1[6..9]];
        assert_eq!(c.0, s.0);
        assert_eq!(&s.1[0..3], foot, "legs start at the foot");
        assert_eq!(&s.1[3..6], hip, "the trunk starts at the hip");
        let dist = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f32>().sqrt();
        assert!((l.1[0] as f32 - dist(foot, hip)).abs() < 1e-5, "leg length");
        assert!(
            (l.1[1] as f32 - (dist(hip, head) - 0.09)).abs() < 1e-4,
            "trunk to the neck"
        );
    }
    let mut times: Vec<i64> = centres.iter().map(|(t, _)| *t).collect();
    times.dedup();
    assert_eq!(times.len(), centres.len(), "one frame per simulated instant");
    assert!(
        centres.len() as u64 > expected.output_frames + 1000,
        "the output rate and the contact windows: {} frames",
        centres.len()
    );
    // The CoP and the posture series at the output rate.
    assert_eq!(rec.row_count(body, "Points3D:positions") as u64, expected.output_frames);
    for series in ["angles", "cop"] {
        assert_eq!(
            rec.row_count(&format!("/series/model-1/{series}"), "Scalars:scalars") as u64,
            expected.output_frames,
            "{series}"
        );
    }
    let step_ns = (dt * 1e9).round() as i64;
    let at_full_rate = times.windows(2).filter(|w| w[1] - w[0] == step_ns).count();
    assert!(at_full_rate > 1000, "contact windows at every step: {at_full_rate}");

    // The logged contact force peaks are summary.json's: bit for bit those
    // of the same run in process, and summary.json's as far as its decimal
    // text can be parsed (serde_json's default parser may be 1 ulp off).
    for (k, particle) in ParticleKind::ALL.into_iter().enumerate() {
        let name = particle.name();
        let rows = rec.rows_f64(&format!("/series/model-1/contact_force/{name}"), "Scalars:scalars");
        // The rows that are not zero, and a zero row just before each run of
        // them, one step before (the pre-roll logs the approach at every
        // step), so that a line plot of it is that of every step and draws
        // no ramp from a zero long before.
        let mut row_times: Vec<i64> = rows.iter().map(|(t, _)| *t).collect();
        row_times.dedup();
        assert_eq!(row_times.len(), rows.len(), "model-1 {name}: one row per instant");
        let nonzero = |v: &[f64]| v.iter().any(|x| *x != 0.0);
        if let Some(first) = rows.first() {
            assert!(
                !nonzero(&first.1),
                "model-1 {name}: starts with the zero before its first contact"
            );
        }
        for w in rows.windows(2) {
            let (before, after) = (&w[0], &w[1]);
            if nonzero(&after.1) && !nonzero(&before.1) {
                assert!(
                    after.0 - before.0 <= (coarse_dt * 1e9) as i64 + 1,
                    "model-1 {name}: zero at {} ns, then {:?} at {} ns",
                    before.0,
                    after.1,
                    after.0
                );
            }
        }
        let logged = peaks(&rows);
        let exact = expected.summary.as_ref().unwrap().operators[0]
            .peak_contact_force_n
            .all()[k];
        assert_eq!(
            logged,
            [exact.fb, exact.lr, exact.vertical],
            "model-1 {name} peak (fb, lr, vertical)"
        );
        let peak = &summary["operators"][0]["peak_contact_force_n"][name];
        let reported = ["fb", "lr", "vertical"].map(|c| peak[c].as_f64().unwrap());
        for (l, r) in logged.iter().zip(reported) {
            assert!(
                (l - r).abs() <= 2.0 * f64::EPSILON * r.abs(),
                "model-1 {name}: logged {l}, summary.json {r}"
            );
        }
        if particle != ParticleKind::Foot {
            assert!(reported[0] > 100.0, "Case A's {name} contact is real: {reported:?}");
        }
    }

    // The free-head acceleration of model-1, its peak that of the run; and the injury findings at their own times, with a marker
    // where the head or hip hit.
    let head_g = rec.rows_f64("/series/model-1/head_acceleration", "Scalars:scalars");
    let logged_peak_g = head_g.iter().flat_map(|(_, v)| v.iter().copied()).fold(0.0, f64::max);
    assert_eq!(logged_peak_g, expected.peak_head_g_of_first);
    let exact = expected.summary.as_ref().unwrap();
    let findings = rec.rows_text(&format!("/{}", EntityPaths::FINDINGS), "TextLog:text");
    let timelines: Vec<(f64, String)> = exact
        .operators
        .iter()
        .flat_map(|o| {
            o.injury
                .timeline()
                .into_iter()
                .map(|(t, l)| (t, format!("{}: {l}", o.name)))
        })
        .collect();
    assert!(!timelines.is_empty(), "Case A has injury findings");
    assert_eq!(findings.len(), timelines.len(), "{findings:?}");
    for (secs, text) in &timelines {
        let ns = (secs * 1e9).round() as i64;
        assert!(
            findings.iter().any(|(t, v)| (t - ns).abs() <= 1 && v[0] == *text),
            "{text} at {secs} s in {findings:?}"
        );
    }
    for op in &exact.operators {
        for (particle, finding) in [
            ("head", op.injury.head.as_ref().map(|h| (h.secs, h.point_m))),
            ("hip", op.injury.hip.as_ref().map(|h| (h.secs, h.point_m))),
        ] {
            let entity = format!("/world/room/findings/{}/{particle}", op.name);
            let rows = rec.rows_f32(&entity, "Points3D:positions");
            match finding {
                Some((secs, point_m)) => {
                    assert_eq!(rows.len(), 1, "{entity}");
                    assert!(
                        (rows[0].0 - (secs * 1e9).round() as i64).abs() <= 1,
                        "{entity} at {secs} s"
                    );
                    assert_eq!(rows[0].1, point_m.map(|c| c as f32), "{entity}");
                    assert!(rec.has(&entity, "Points3D:labels") && rec.has(&entity, "Points3D:colors"));
                }
                None => assert!(rows.is_empty(), "{entity}"),
            }
        }
    }

    // Floor acceleration: the whole record at once, with the threshold.
    let accel = rec.rows_f64(&format!("/{}", EntityPaths::FLOOR_ACCELERATION), "Scalars:scalars");
    assert!(accel.len() >= 4700, "{} samples", accel.len());
    assert!(accel.iter().all(|(_, v)| v.len() == 4));
    let peak_composite = accel.iter().map(|(_, v)| v[3]).fold(0.0, f64::max);
    let reported = summary["ground_motion"]["composite_peak_gal"].as_f64().unwrap();
    assert!(
        (peak_composite - reported).abs() < 1e-6 * reported,
        "{peak_composite} vs {reported}"
    );
    let threshold = rec.rows_f64(&format!("/{}", EntityPaths::WALK_THRESHOLD), "Scalars:scalars");
    assert_eq!(threshold.len(), 2);
    assert!(threshold.iter().all(|(_, v)| v == &[60.0]));

    // Every event, with both parties of a contact, in the log of its
    // operator (a contact's first party), so that the log filters by operator.
    let reported = summary["events"].as_array().unwrap();
    let mut events = Vec::new();
    for op in ["model-1", "model-2"] {
        let own = rec.rows_text(&EntityPaths::events_of(op).to_string(), "TextLog:text");
        let of_op = reported.iter().filter(|e| e["operator"] == op).count();
        assert_eq!(own.len(), of_op, "{op}'s events");
        assert!(own.iter().all(|(_, t)| t[0].contains(&format!("{op}:"))), "{own:?}");
        events.extend(own);
    }
    assert_eq!(events.len(), reported.len());
    assert!(
        events
            .iter()
            .any(|(_, t)| t[0].contains("model-1: hip touches model-2's hip")),
        "{events:?}"
    );
    assert!(events.iter().any(|(_, t)| t[0].contains("starts walking")));

    // The blueprint shows the room, model-1's contact forces and the floor motion.
    assert_eq!(rec.blueprint_activations, 1);
    let views = rec.blueprint_views();
    assert_eq!(views.get("/world").map(String::as_str), Some("3D"), "{views:?}");
    for p in ["head", "hip", "foot"] {
        assert_eq!(
            views
                .get(&format!("/series/model-1/contact_force/{p}"))
                .map(String::as_str),
            Some("TimeSeries"),
            "{views:?}"
        );
    }
    assert_eq!(views.get("/series/floor").map(String::as_str), Some("TimeSeries"));
    assert_eq!(views.get("/events").map(String::as_str), Some("TextLog"));
    assert!(
        rec.blueprint_texts("TimePanelBlueprint:timeline")
            .contains(&TIMELINE.to_owned())
    );
    // The 3D view opens looking at where the operators walk: Case A's routes
    // span (1, 1) to (5, 5).
    let targets = rec.blueprint_vec3("EyeControls3D:look_target");
    assert_eq!(targets.len(), 1, "{targets:?}");
    assert!(targets[0].0.ends_with("/EyeControls3D"), "{targets:?}");
    assert_eq!(targets[0].1, [3.0, 3.0, 0.8]);
    let eyes = rec.blueprint_vec3("EyeControls3D:position");
    assert!(
        eyes[0].1[1] < 0.0 && eyes[0].1[2] > 3.0,
        "south of and above the routes: {eyes:?}"
    );
}

#[test]
fn without_every_step_only_the_output_rate_is_recorded_and_the_absolute_view_moves_the_room() {
    let out = tempfile::tempdir().unwrap();
    let rrd = out.path().join("b.rrd");
    let o = quakesway(&[
        "run",
        "scenarios/case-a.ron",
        "--out",
        out.path().to_str().unwrap(),
        "--rrd",
        rrd.to_str().unwrap(),
        "--every-step-during-contact",
        "false",
        "--absolute",
        "--no-timeseries",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rec = read(&rrd);
    let expected = expected_of(&repo().join("scenarios/case-a.ron"));
    let body = rec.rows_f32("/world/room/operators/model-1/body", "Ellipsoids3D:centers");
    assert_eq!(body.len() as u64, expected.output_frames);
    // The room follows the floor's displacement in every frame.
    let moves = rec.rows_f32(&format!("/{}", EntityPaths::ROOM), "Transform3D:translation");
    assert_eq!(moves.len() as u64, expected.output_frames);
    let scenario = ResolvedScenario::from_path(&repo().join("scenarios/case-a.ron")).unwrap();
    let d = GroundDisplacement::of(&scenario.ground_motion);
    for (t, v) in moves.iter().step_by(97) {
        let want = d.at(*t as f64 * 1e-9).to_array().map(|c| c as f32);
        assert_eq!(v.as_slice(), want.as_slice(), "displacement at {t} ns");
    }
    assert!(moves.iter().any(|(_, v)| v[0].abs() > 1e-3), "the floor moves");
    assert!(rec.entity_paths().contains(&format!("/{}", EntityPaths::REST_OUTLINE)));
}

#[test]
fn rrd_dash_writes_the_recording_to_stdout_and_the_text_to_stderr() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = short_scenario(dir.path(), 1.0);
    let o = quakesway(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--rrd",
        "-",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(&o.stdout[..4], b"RRF2", "an .rrd stream on stdout");
    let rec = RecordingReader::read(&o.stdout);
    assert!(rec.manifests >= 1, "with its footer");
    let frames = rec.rows_f32("/world/room/operators/solo/body", "Ellipsoids3D:centers");
    assert_eq!(frames.len(), 101, "1 s at 100 Hz");
    assert!(
        stderr(&o).contains("solo"),
        "the text summary goes to stderr: {}",
        stderr(&o)
    );
}

/// A process killed during its run leaves an earlier recording as it was
/// and no temporary file: the recording is spooled into a file with no name.
#[test]
fn a_killed_run_keeps_the_earlier_recording_and_leaves_no_temporary_file() {
    for signal in ["-TERM", "-KILL"] {
        let dir = tempfile::tempdir().unwrap();
        let rrd = dir.path().join("run.rrd");
        std::fs::write(&rrd, b"an earlier recording").unwrap();
        let out = dir.path().join("out");
        // Far longer than the test waits: the run must still be going when killed.
        let scenario_dir = tempfile::tempdir().unwrap();
        let scenario = short_scenario(scenario_dir.path(), 100_000.0);
        let mut child = quakesway_command(&[
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--rrd",
            rrd.to_str().unwrap(),
            "--no-timeseries",
            "-q",
        ])
        .spawn()
        .unwrap();
        // Kill it well into the run: once it has made its output directory,
        // it is recording.
        let started = Instant::now();
        while !out.exists() && started.elapsed() < Duration::from_secs(120) {
            std::thread::sleep(Duration::from_millis(50));
        }
        std::thread::sleep(Duration::from_millis(500));
        assert!(child.try_wait().unwrap().is_none(), "still running when killed");
        let names = |dir: &Path| -> Vec<String> {
            let mut v: Vec<String> = std::fs::read_dir(dir)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        };
        assert_eq!(names(dir.path()), ["out", "run.rrd"], "nothing named while recording");
        let status = std::process::Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let exit = child.wait().unwrap();
        assert!(!exit.success(), "killed by {signal}");
        assert_eq!(std::fs::read(&rrd).unwrap(), b"an earlier recording", "{signal}");
        assert_eq!(
            names(dir.path()),
            ["out", "run.rrd"],
            "no temporary file after {signal}"
        );
    }
}

fn assert_default_viewer_port_is_free() {
    // `--spawn` reuses a viewer already listening on the default port.
    assert!(
        std::net::TcpStream::connect_timeout(&"127.0.0.1:9876".parse().unwrap(), Duration::from_millis(500)).is_err(),
        "something listens on 127.0.0.1:9876; these tests need the default viewer port free"
    );
}

#[test]
fn spawn_without_a_viewer_completes_with_the_install_hint() {
    assert_default_viewer_port_is_free();
    let dir = tempfile::tempdir().unwrap();
    let scenario = short_scenario(dir.path(), 0.5);
    let empty_path = tempfile::tempdir().unwrap();
    let o = quakesway_command(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--spawn",
    ])
    .env("PATH", empty_path.path())
    .output()
    .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("`rerun` is not on PATH"), "{err}");
    assert!(err.contains(&format!("pip install rerun-sdk=={SDK_VERSION}")), "{err}");
    assert!(dir.path().join("summary.json").exists(), "the run completed");
}

#[test]
fn spawn_with_a_viewer_of_another_minor_version_warns() {
    assert_default_viewer_port_is_free();
    let dir = tempfile::tempdir().unwrap();
    let scenario = short_scenario(dir.path(), 0.5);
    // A `rerun` that reports another version, and is no viewer at all.
    let bin = tempfile::tempdir().unwrap();
    let fake = bin.path().join("rerun");
    std::fs::write(
        &fake,
        "#!/bin/sh\nif [ \"$1\" = \"--version\" ]; then echo 'rerun-cli 0.35.1 [fake]'; fi\nexit 0\n",
    )
    .unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let path = format!("{}:/usr/bin:/bin", bin.path().display());
    let started = Instant::now();
    let o = quakesway_command(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--spawn",
    ])
    .env("PATH", path)
    .output()
    .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("does not match the version of your Rerun SDK"), "{err}");
    assert!(err.contains("0.35.1") && err.contains(SDK_VERSION), "{err}");
    assert!(err.contains("does not answer"), "the fake viewer never listens: {err}");
    assert!(dir.path().join("summary.json").exists());
    assert!(started.elapsed() < Duration::from_secs(60));
}

#[test]
fn connect_to_a_closed_port_completes_with_a_message() {
    let port = {
        let l = TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap().port()
    };
    let dir = tempfile::tempdir().unwrap();
    let scenario = short_scenario(dir.path(), 0.5);
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let o = quakesway(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--connect",
        &url,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains(&format!("no Rerun viewer answers at {url}")), "{err}");
    assert!(err.contains("pip install rerun-sdk==0.36.3"), "{err}");
    assert!(dir.path().join("summary.json").exists());
}

/// A port that accepts connections but never speaks gRPC: the run still
/// completes, in bounded time, and says that no viewer answers.
#[test]
fn connect_to_something_that_is_not_a_viewer_completes_with_a_message() {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let hold = std::thread::spawn(move || {
        let mut held = Vec::new();
        listener.set_nonblocking(true).unwrap();
        let until = Instant::now() + Duration::from_secs(40);
        while Instant::now() < until {
            if let Ok((s, _)) = listener.accept() {
                held.push(s);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    });
    let dir = tempfile::tempdir().unwrap();
    let scenario = short_scenario(dir.path(), 0.5);
    let started = Instant::now();
    let o = quakesway(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--connect",
        &format!("127.0.0.1:{port}"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        started.elapsed() < Duration::from_secs(30),
        "took {:?}",
        started.elapsed()
    );
    let err = stderr(&o);
    assert!(err.contains("no Rerun viewer answers"), "{err}");
    assert!(err.contains("does not answer as a gRPC server"), "{err}");
    assert!(dir.path().join("summary.json").exists());
    drop(hold);
}

/// The library API the editor uses: a sink dropped without `finish` leaves
/// no file; one finished puts a complete recording in place.
#[test]
fn the_sink_api_records_atomically() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = Arc::new(ResolvedScenario::from_path(&short_scenario(dir.path(), 0.3)).unwrap());
    let path = dir.path().join("api.rrd");

    let mut abandoned = RerunSink::new(RecordingTarget::File(path.clone()), RecordingOptions::default()).unwrap();
    Simulation::new(scenario.clone())
        .unwrap()
        .run(&mut abandoned, 1000, |_| true);
    drop(abandoned);
    assert!(!path.exists(), "an abandoned recording leaves no file");

    let mut sink = RerunSink::new(RecordingTarget::File(path.clone()), RecordingOptions::default()).unwrap();
    assert!(sink.every_step_during_contact());
    Simulation::new(scenario).unwrap().run(&mut sink, 1000, |_| true);
    assert_eq!(sink.frames(), 31);
    sink.finish().unwrap();
    let rec = read(&path);
    assert!(rec.manifests >= 1);
    assert_eq!(
        rec.rows_f32("/world/room/operators/solo/body", "Ellipsoids3D:centers")
            .len(),
        31
    );
    assert!(viewer_install_hint().contains("pip install rerun-sdk==0.36.3"));

    // A directory that does not exist is an error of the request.
    let missing = dir.path().join("no/such/dir/x.rrd");
    let err = RerunSink::new(RecordingTarget::File(missing), RecordingOptions::default())
        .err()
        .expect("cannot record into a missing directory");
    assert!(format!("{err:#}").contains("no/such/dir"), "{err:#}");
}

/// The `rerun` CLI for the tests that need a real viewer-side server: from
/// `QUAKESWAY_RERUN`, or `rerun` on PATH. CI installs it
/// (`pip install rerun-sdk==0.36.3`) and sets `CI`, so there it must be
/// found; elsewhere a test without it says so and passes.
fn rerun_cli() -> Option<std::path::PathBuf> {
    let candidate = std::env::var_os("QUAKESWAY_RERUN").unwrap_or_else(|| "rerun".into());
    let works = std::process::Command::new(&candidate)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success() && String::from_utf8_lossy(&o.stdout).contains(SDK_VERSION));
    if works {
        return Some(candidate.into());
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "CI must provide the rerun CLI {SDK_VERSION} (pip install rerun-sdk=={SDK_VERSION})"
    );
    eprintln!("skipped: no rerun CLI {SDK_VERSION} (pip install rerun-sdk=={SDK_VERSION})");
    None
}

/// `--connect` to a real Rerun gRPC server (the viewer's, without a
/// window): everything the file recording holds arrives.
#[test]
fn connect_streams_the_whole_run_to_a_real_rerun_server() {
    let Some(rerun) = rerun_cli() else { return };
    let port = {
        let l = TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap().port()
    };
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("saved-by-server.rrd");
    let mut command = std::process::Command::new(rerun);
    command
        .args(["--serve-grpc", "--port", &port.to_string(), "--save"])
        .arg(&saved)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null());
    // pip's `rerun` is a Python script that starts the real binary: stop
    // them both, even when an assertion fails.
    let server = ServerProcess(command.spawn().unwrap());
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let started = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "the rerun server never listened"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    let file = dir.path().join("file.rrd");
    let o = quakesway(&[
        "run",
        "scenarios/case-a.ron",
        "--out",
        dir.path().join("out").to_str().unwrap(),
        "--connect",
        &url,
        "--rrd",
        file.to_str().unwrap(),
        "-q",
    ]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(!err.contains("Rerun viewer"), "no complaint about the viewer: {err}");
    // The server writes what it receives as it comes; give it a moment to
    // write the last of it, then stop it.
    let body = "/world/room/operators/model-1/body";
    let want = read(&file).rows_f32(body, "Ellipsoids3D:centers").len();
    let mut got = 0;
    let started = Instant::now();
    while started.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(500));
        if let Ok(bytes) = std::fs::read(&saved)
            && let Some(rec) = RecordingReader::try_read(&bytes)
        {
            got = rec.rows_f32(body, "Ellipsoids3D:centers").len();
            if got == want {
                break;
            }
        }
    }
    drop(server);
    assert!(want > 6000, "{want} frames of model-1");
    assert_eq!(got, want, "every frame of model-1 reached the server");
}

/// A child process and its own children, stopped when dropped.
struct ServerProcess(std::process::Child);

impl Drop for ServerProcess {
    fn drop(&mut self) {
        #[cfg(unix)]
        let _ = std::process::Command::new("pkill")
            .args(["-TERM", "-P", &self.0.id().to_string()])
            .status();
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}
