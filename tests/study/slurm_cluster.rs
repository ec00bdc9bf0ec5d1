//! The shipped cluster check on a real Slurm cluster: `study submit --slurm`
//! gives the same `cases.parquet`, byte for byte, as one local process.
//! CI starts a one-node cluster first (`.ci/slurm-cluster`); elsewhere, with
//! no cluster answering, the test says so and passes.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use crate::support::{quakesway, stderr};

const CLUSTER_CHECK: &str = "studies/cluster-check.ron";
const ARRAY_TASKS: u64 = 6;

/// Whether a Slurm controller answers with a node that can run jobs.
fn slurm_is_up() -> bool {
    Command::new("sinfo").args(["-h", "-o", "%T"]).output().is_ok_and(|o| {
        o.status.success()
            && String::from_utf8_lossy(&o.stdout)
                .lines()
                .any(|s| ["idle", "mixed", "allocated"].contains(&s.trim_end_matches('*')))
    })
}

/// `scontrol show job -o ID`: one line per job (per array task), while Slurm
/// still holds them (`MinJobAge`, 300 s by default, after they end).
fn job_lines(id: &str) -> Vec<String> {
    let o = Command::new("scontrol")
        .args(["show", "job", "-o", id])
        .output()
        .expect("scontrol runs");
    String::from_utf8_lossy(&o.stdout).lines().map(str::to_owned).collect()
}

fn field<'a>(line: &'a str, name: &str) -> &'a str {
    line.split_whitespace()
        .find_map(|w| w.strip_prefix(name).and_then(|w| w.strip_prefix('=')))
        .unwrap_or("")
}

/// Waits until every job of `id` has ended, and returns their final states.
fn wait_for(id: &str, timeout: Duration) -> Vec<String> {
    let started = Instant::now();
    loop {
        let lines = job_lines(id);
        let states: Vec<String> = lines.iter().map(|l| field(l, "JobState").to_owned()).collect();
        let pending = ["PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED"];
        if !states.is_empty() && states.iter().all(|s| !pending.contains(&s.as_str())) {
            return states;
        }
        assert!(
            started.elapsed() < timeout,
            "job {id} has not ended after {timeout:?}: {lines:#?}"
        );
        std::thread::sleep(Duration::from_secs(2));
    }
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_slurm_job_array_gives_the_same_cases_parquet_as_one_local_process() {
    if !slurm_is_up() {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI starts a Slurm cluster (.ci/slurm-cluster), but sinfo shows no node up"
        );
        eprintln!("skipped: no Slurm cluster answers here (.ci/slurm-cluster starts one)");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let on_cluster = tmp.path().join("slurm");
    let tasks = ARRAY_TASKS.to_string();
    let o = quakesway(&[
        "study",
        "submit",
        CLUSTER_CHECK,
        "--out",
        on_cluster.to_str().unwrap(),
        "--slurm",
        "--array-size",
        &tasks,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    // "submitted the array as job A and the collect job as C; …"
    let id_after = |marker: &str| -> String {
        text.split(marker)
            .nth(1)
            .and_then(|rest| rest.split(|c: char| !c.is_ascii_digit()).next())
            .filter(|id| !id.is_empty())
            .unwrap_or_else(|| panic!("no job id after {marker:?} in {text}"))
            .to_owned()
    };
    let (array, collect) = (id_after("the array as job "), id_after("the collect job as "));

    let array_states = wait_for(&array, Duration::from_secs(1500));
    assert_eq!(
        array_states.len() as u64,
        ARRAY_TASKS,
        "one job per array task: {array_states:?}"
    );
    let collect_states = wait_for(&collect, Duration::from_secs(300));
    let logs = on_cluster.join("submit/logs");
    let log_text = || {
        std::fs::read_dir(&logs)
            .into_iter()
            .flatten()
            .flatten()
            .map(|f| format!("{}:\n{}", f.path().display(), String::from_utf8_lossy(&read(&f.path()))))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert!(
        array_states.iter().chain(&collect_states).all(|s| s == "COMPLETED"),
        "array {array_states:?}, collect {collect_states:?}\n{}",
        log_text()
    );

    // The same study in one local process.
    let local = tmp.path().join("local");
    for args in [
        vec!["study", "run", CLUSTER_CHECK, "--out", local.to_str().unwrap(), "-q"],
        vec!["study", "collect", local.to_str().unwrap()],
    ] {
        let o = quakesway(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
    let (cluster_table, local_table) = (
        read(&on_cluster.join("cases.parquet")),
        read(&local.join("cases.parquet")),
    );
    assert!(
        cluster_table == local_table,
        "cases.parquet differs: {} bytes from the cluster, {} from one process\n{}",
        cluster_table.len(),
        local_table.len(),
        log_text()
    );
    // Each task ran its own shard: index I of the array ran shard I/N, all
    // of its share, none twice (216 cases over 6 tasks: 36 each).
    let logs_text = log_text();
    for task in 0..ARRAY_TASKS {
        let line = format!("shard {task}/{ARRAY_TASKS} has 36: 0 already done, 36 to run");
        assert_eq!(logs_text.matches(&line).count(), 1, "{line:?} in\n{logs_text}");
    }
}
