//! End-to-end tests of `quakesway study`: plan, run (threads, shards,
//! resume after a kill), collect into `cases.parquet`, `fragility.json`
//! and the plots, compare two layouts, and submit to a cluster, through the
//! real binary on the shipped smoke study.

#[path = "study/compare.rs"]
mod compare;
#[path = "study/slurm_cluster.rs"]
mod slurm_cluster;
mod support;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use serde_json::Value;
use support::{quakesway, quakesway_command, repo, stderr};

const SMOKE: &str = "studies/smoke.ron";

/// The smoke study, changed by `edit`, written into `dir` as `name`, with
/// its relative paths (relative to the study's file) made absolute.
fn smoke_study_in(dir: &Path, name: &str, edit: impl FnOnce(String) -> String) -> PathBuf {
    let text = edit(std::fs::read_to_string(repo().join(SMOKE)).unwrap())
        .replace("\"../", &format!("\"{}/", repo().display()));
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn run_ok(args: &[&str]) -> std::process::Output {
    let o = quakesway(args);
    assert!(o.status.success(), "{args:?}: {}\n{}", stderr(&o), stdout(&o));
    o
}

fn read_json(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// Every case file of a result directory.
fn case_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(groups) = std::fs::read_dir(dir.join("cases")) else {
        return out;
    };
    for g in groups.flatten() {
        for f in std::fs::read_dir(g.path()).unwrap().flatten() {
            let name = f.file_name().to_string_lossy().into_owned();
            if name.ends_with(".json") && !name.starts_with('.') {
                out.push(f.path());
            }
        }
    }
    out.sort();
    out
}

#[test]
fn plan_counts_the_cases_estimates_the_cost_and_lists_the_first() {
    let o = run_ok(&["study", "plan", SMOKE, "--calibrate", "1", "--show", "3"]);
    let text = stdout(&o);
    assert!(text.contains("study smoke: 72 cases"), "{text}");
    assert!(
        text.contains("2 records × 3 levels (jma_intensity) × 2 rotations × 6 positions"),
        "{text}"
    );
    assert!(text.contains("core-hours"), "{text}");
    assert!(text.contains("../data/ground-motions/knet-aom003-2018"), "{text}");
    assert_eq!(text.lines().filter(|l| l.contains("operator (1")).count(), 3, "{text}");
}

#[test]
fn a_bad_study_is_refused_before_any_case_runs_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let study = smoke_study_in(dir.path(), "bad.ron", |t| {
        t.replace("spacing_m: 1.0", "spacing_m: -1.0")
    });
    let out = dir.path().join("out");
    let o = quakesway(&["study", "run", study.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("variations.positions[0].spacing_m: must be positive"), "{e}");
    assert!(e.contains("bad.ron"), "{e}");
    assert!(!out.exists(), "nothing is written for a study that cannot run");
}

#[test]
fn results_are_bit_identical_for_any_threads_and_shards_and_collect_reports_gaps() {
    let tmp = tempfile::tempdir().unwrap();
    let one = tmp.path().join("one");
    let sharded = tmp.path().join("sharded");
    run_ok(&[
        "study",
        "run",
        SMOKE,
        "--out",
        one.to_str().unwrap(),
        "--threads",
        "1",
        "-q",
    ]);
    for shard in ["0/3", "1/3", "2/3"] {
        run_ok(&[
            "study",
            "run",
            SMOKE,
            "--out",
            sharded.to_str().unwrap(),
            "--threads",
            "2",
            "--shard",
            shard,
            "-q",
        ]);
    }
    // The Slurm variables pick the shard too: everything is done, nothing runs.
    let o = quakesway_command(&["study", "run", SMOKE, "--out", sharded.to_str().unwrap()])
        .env("SLURM_ARRAY_TASK_ID", "1")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("shard 1/3 has 24: 24 already done, 0 to run"),
        "{}",
        stderr(&o)
    );

    let c1 = run_ok(&["study", "collect", one.to_str().unwrap()]);
    run_ok(&["study", "collect", sharded.to_str().unwrap()]);
    assert!(
        stdout(&c1).contains("72 cases: 72 finished, 0 failed, 0 missing; 72 rows"),
        "{}",
        stdout(&c1)
    );
    let a = std::fs::read(one.join("cases.parquet")).unwrap();
    let b = std::fs::read(sharded.join("cases.parquet")).unwrap();
    assert!(
        a == b,
        "cases.parquet differs between 1 thread and 3 shards on 2 threads"
    );
    assert_eq!(
        std::fs::read(one.join("fragility.json")).unwrap(),
        std::fs::read(sharded.join("fragility.json")).unwrap()
    );

    // Curves over all operators, per operator and per grid cell, each fitted
    // to every finished operator at each level, or saying why not.
    let fragility = read_json(&one.join("fragility.json"));
    let curves = fragility["curves"].as_array().unwrap();
    let groups = |g: &str| curves.iter().filter(|c| c["group"] == g).count();
    assert_eq!((groups("overall"), groups("operator"), groups("cell")), (3, 3, 18));
    for c in curves {
        let trials: u64 = c["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l["trials"].as_u64().unwrap())
            .sum();
        let expected = if c["group"] == "cell" { 12 } else { 72 };
        assert_eq!(trials, expected, "{c}");
        assert!(c["fit"].is_null() != c["problem"].is_null(), "a fit or a reason: {c}");
        if let Some(beta) = c["fit"]["beta"].as_f64() {
            assert!(beta > 0.0 && c["fit"]["median"].as_f64().unwrap() > 0.0, "{c}");
        }
    }
    let map = read_json(&one.join("risk-map.json"));
    assert_eq!(map["levels"], serde_json::json!([5.0, 6.0, 7.0]));
    let cells = map["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 6);
    for cell in cells {
        for at in cell["by_level"].as_array().unwrap() {
            assert_eq!(at["cases"], 4, "2 records × 2 rotations per cell and level: {cell}");
            let p = at["p_fall"].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&p));
        }
    }
    // The plots: the same bytes from one thread and three shards, and in the
    // risk map every cell's P(fall) at every level is painted in its colour.
    for png in ["fragility.png", "risk-map.png"] {
        assert!(
            std::fs::read(one.join(png)).unwrap() == std::fs::read(sharded.join(png)).unwrap(),
            "{png}"
        );
    }
    let fragility_png = image::open(one.join("fragility.png")).unwrap().to_rgb8();
    assert_eq!(fragility_png.dimensions(), (1600, 700));
    let risk_png = image::open(one.join("risk-map.png")).unwrap().to_rgb8();
    let colours: std::collections::HashSet<[u8; 3]> = risk_png.pixels().map(|p| p.0).collect();
    for cell in cells {
        for at in cell["by_level"].as_array().unwrap() {
            let colour = quakesway_app::cli::study::risk_colour(at["p_fall"].as_f64().unwrap());
            assert!(colours.contains(&colour), "{colour:?} for {at} of {cell}");
        }
    }

    // The table: one row per case and operator, with coordinates and summary.
    let file = std::fs::File::open(one.join("cases.parquet")).unwrap();
    let reader = ParquetRecordBatchReaderBuilder::try_new(file).unwrap().build().unwrap();
    let batches: Vec<_> = reader.map(Result::unwrap).collect();
    let rows: usize = batches.iter().map(|b| b.num_rows()).sum();
    assert_eq!(rows, 72);
    let schema = batches[0].schema();
    for column in [
        "case_id",
        "record",
        "level",
        "axis_rotation_deg",
        "start_x_m",
        "start_y_m",
        "heading_deg",
        "stature_height_m",
        "reaction_delay_secs",
        "status",
        "fell",
        "fall_secs",
        "peak_contact_hip_fb_n",
        "severity",
        "head_hic15",
    ] {
        assert!(schema.field_with_name(column).is_ok(), "no column {column}");
    }
    let ids = batches[0]
        .column_by_name("case_id")
        .unwrap()
        .as_any()
        .downcast_ref::<arrow_array::UInt64Array>()
        .unwrap()
        .clone();
    assert_eq!(ids.values().iter().copied().take(3).collect::<Vec<_>>(), [0, 1, 2]);

    // A case file made a failure, and one removed: collect names both.
    let files = case_files(&one);
    assert_eq!(files.len(), 72);
    let mut failed = read_json(&files[5]);
    failed["failure"] = Value::from("diverged: test");
    failed["summaries"] = Value::Array(Vec::new());
    failed["ground_motion"] = Value::Null;
    std::fs::write(&files[5], serde_json::to_vec(&failed).unwrap()).unwrap();
    std::fs::remove_file(&files[9]).unwrap();
    let c = run_ok(&["study", "collect", one.to_str().unwrap()]);
    let text = stdout(&c);
    assert!(text.contains("72 cases: 70 finished, 1 failed, 1 missing"), "{text}");
    assert!(text.contains("case 5 failed: diverged: test"), "{text}");
    assert!(text.contains("missing cases: 9"), "{text}");
    let report = read_json(&one.join("collect.json"));
    assert_eq!(report["missing"], serde_json::json!([9]));
    assert_eq!(report["failed"][0]["id"], 5);

    // Running again does the missing case only; the failed one is finished business.
    let o = run_ok(&["study", "run", SMOKE, "--out", one.to_str().unwrap()]);
    assert!(stderr(&o).contains("71 already done, 1 to run"), "{}", stderr(&o));
    // Unless it is asked for again: then it runs, and finishes as it did
    // before it was made a failure, and the table is whole again.
    let o = run_ok(&["study", "run", SMOKE, "--out", one.to_str().unwrap(), "--retry-failed"]);
    assert!(stderr(&o).contains("71 already done, 1 to run"), "{}", stderr(&o));
    run_ok(&["study", "collect", one.to_str().unwrap()]);
    assert!(
        read_json(&one.join("collect.json"))["failed"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    assert!(std::fs::read(one.join("cases.parquet")).unwrap() == std::fs::read(sharded.join("cases.parquet")).unwrap());
}

#[test]
fn a_killed_study_resumes_and_loses_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let whole = tmp.path().join("whole");
    let killed = tmp.path().join("killed");
    run_ok(&["study", "run", SMOKE, "--out", whole.to_str().unwrap(), "-q"]);
    run_ok(&["study", "collect", whole.to_str().unwrap()]);

    let mut child = quakesway_command(&[
        "study",
        "run",
        SMOKE,
        "--out",
        killed.to_str().unwrap(),
        "--threads",
        "1",
        "-q",
    ])
    .spawn()
    .unwrap();
    let started = Instant::now();
    while case_files(&killed).len() < 10 && started.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done = case_files(&killed).len();
    assert!((10..72).contains(&done), "killed after {done} of 72 cases");
    // Only whole results: every case file there parses.
    for f in case_files(&killed) {
        let v = read_json(&f);
        assert!(v["failure"].is_null(), "{}", f.display());
    }
    let o = run_ok(&["study", "run", SMOKE, "--out", killed.to_str().unwrap()]);
    let e = stderr(&o);
    assert!(e.contains(&format!("{done} already done, {} to run", 72 - done)), "{e}");
    run_ok(&["study", "collect", killed.to_str().unwrap()]);
    assert!(
        std::fs::read(whole.join("cases.parquet")).unwrap() == std::fs::read(killed.join("cases.parquet")).unwrap(),
        "the resumed study's table differs from the uninterrupted one"
    );
}

#[test]
fn collect_refuses_to_fit_without_finished_cases() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("none");
    run_ok(&["study", "run", SMOKE, "--out", out.to_str().unwrap(), "--limit", "0"]);
    let o = quakesway(&["study", "collect", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("no finished case"), "{}", stderr(&o));
    assert!(stdout(&o).contains("72 missing"), "{}", stdout(&o));
    assert!(!out.join("fragility.json").exists());

    // A directory of another study is refused rather than mixed.
    let o = quakesway(&[
        "study",
        "run",
        "studies/control-room-fragility.ron",
        "--out",
        out.to_str().unwrap(),
        "--limit",
        "0",
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("holds the results of another study"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_study_schema_describes_study_files() {
    let o = run_ok(&["schema", "study"]);
    let schema: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(schema["title"], "Study");
    let text = stdout(&o);
    for name in [
        "PositionGrid",
        "Levels",
        "StudyMotion",
        "Distribution",
        "furniture_clearance_m",
    ] {
        assert!(text.contains(name), "the schema names {name}");
    }
}

#[test]
fn submit_dry_run_writes_a_slurm_array_and_a_dependent_collect_job() {
    // The real submission, to a real cluster, is in study/slurm_cluster.rs.
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = run_ok(&[
        "study",
        "submit",
        SMOKE,
        "--out",
        out.to_str().unwrap(),
        "--slurm",
        "--array-size",
        "4",
        "--dry-run",
    ]);
    let text = stdout(&o);
    assert!(text.contains("would run: sbatch --parsable"), "{text}");
    assert!(text.contains("--dependency=afterany:<array job id>"), "{text}");
    let script = std::fs::read_to_string(out.join("submit/run.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=0-3"), "{script}");
    assert!(script.contains("study run") && script.contains("smoke.ron"), "{script}");
    let collect = std::fs::read_to_string(out.join("submit/collect.sbatch")).unwrap();
    assert!(collect.contains("study collect"), "{collect}");
    // A size the cases cannot fill is refused before anything is written.
    let o = quakesway(&[
        "study",
        "submit",
        SMOKE,
        "--out",
        tmp.path().join("too-many").to_str().unwrap(),
        "--slurm",
        "--array-size",
        "73",
        "--dry-run",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--array-size 73"), "{}", stderr(&o));
    assert!(!tmp.path().join("too-many").exists());
}

#[test]
fn submit_k8s_writes_an_indexed_job() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    // An output that shares only / with the study (the checkout) has no
    // volume to mount: it asks for --mount-path. The temporary folder may be
    // beside the checkout (a clone in /tmp), so the output goes where it
    // shares only / with it.
    let apart = ["/dev/shm", "/tmp", "/var/tmp"]
        .iter()
        .map(Path::new)
        .find(|d| d.is_dir() && !repo().starts_with(d));
    if let Some(apart) = apart {
        let elsewhere = tempfile::tempdir_in(apart).unwrap();
        let o = quakesway(&[
            "study",
            "submit",
            SMOKE,
            "--out",
            elsewhere.path().join("out").to_str().unwrap(),
            "--k8s",
        ]);
        assert!(
            !o.status.success(),
            "{} and {} share only /",
            repo().display(),
            apart.display()
        );
        assert!(stderr(&o).contains("--mount-path"), "{}", stderr(&o));
    }
    // The study and its output on one volume.
    let study = smoke_study_in(tmp.path(), "smoke.ron", |t| t);
    let o = run_ok(&[
        "study",
        "submit",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--k8s",
        "--array-size",
        "3",
    ]);
    assert!(stdout(&o).contains("kubectl apply -f"), "{}", stdout(&o));
    let job = std::fs::read_to_string(out.join("submit/job.yaml")).unwrap();
    for line in [
        "apiVersion: batch/v1",
        "kind: Job",
        "  completionMode: Indexed",
        "  completions: 3",
        "\"--completions\", \"3\"",
        "persistentVolumeClaim:",
        &format!("mountPath: \"{}\"", tmp.path().display()),
    ] {
        assert!(job.contains(line), "{line} in\n{job}");
    }
    // The manifest against the Kubernetes API's own schema of batch/v1 Job
    // (kubernetes-validate carries it; --strict refuses a field it lacks).
    match std::process::Command::new("kubernetes-validate")
        .args(["--strict", "--kubernetes-version", "1.33.0"])
        .arg(out.join("submit/job.yaml"))
        .output()
    {
        Ok(o) => assert!(
            o.status.success() && stdout(&o).contains("passed for resource job/"),
            "kubernetes-validate: {}{}\n{job}",
            stdout(&o),
            stderr(&o)
        ),
        Err(e) => {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI installs kubernetes-validate (.ci/run), but it does not run: {e}"
            );
            eprintln!(
                "the manifest was not validated: no kubernetes-validate here ({e}); pip install kubernetes-validate"
            );
        }
    }
}
