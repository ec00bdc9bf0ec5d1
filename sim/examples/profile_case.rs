//! Runs one benchmark case once and prints its summary as JSON: a small,
//! repeatable workload for `valgrind --tool=callgrind` (whose instruction
//! counts hold on a loaded machine, where wall time does not) and for
//! checking that a change leaves the results bit for bit as they were.
//!
//! `cargo run --release -p quakesway-sim --example profile_case -- CASE [fixed|COARSE_SECS] [THREADS]`
//! with CASE one of `case-b`, `standing-record`, `crowd-N` (N operators,
//! 3 s, or `QS_SECS`) or a scenario file.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use quakesway_sim::runner::{NullSink, Simulation};
use quakesway_sim::scenario::bench_workloads::{crowd, standing_record};
use quakesway_sim::scenario::{ResolvedScenario, Scenario};

/// Prints one operator's mode, hip and CoP at every output frame (QS_TRACE).
struct Trace(usize);

impl quakesway_sim::runner::FrameSink for Trace {
    fn frame(&mut self, f: &quakesway_sim::runner::Frame) {
        if f.on_output_rate {
            let o = &f.operators[self.0];
            eprintln!(
                "{:.2} {:?} hip {:.6} {:.6} cop {:.6} {:.6} heading {:.6} ref {:.9} {:.9}",
                f.time_secs,
                o.mode,
                o.particle_m[1].x,
                o.particle_m[1].y,
                o.cop_m.x,
                o.cop_m.y,
                o.heading_rad,
                o.cop_reference_m.x,
                o.cop_reference_m.y
            );
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let case = args.first().map_or("standing-record", String::as_str);
    let stepping = args.get(1).map_or("default", String::as_str);
    let threads: usize = args.get(2).map_or(1, |t| t.parse().expect("threads"));
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let (mut scenario, path) = match case {
        "case-b" => {
            let path = here.join("scenarios/case-b.ron");
            (Scenario::from_path(&path).expect("case-b"), path)
        }
        "standing-record" => (standing_record(), PathBuf::from("bench.ron")),
        crowd_n if crowd_n.starts_with("crowd-") => {
            let n = crowd_n["crowd-".len()..].parse().expect("crowd-N");
            // QS_SECS shortens (or lengthens) the crowd's 3 s, e.g. for callgrind.
            let secs: f64 = std::env::var("QS_SECS").map_or(3.0, |s| s.parse().expect("QS_SECS, s"));
            let steps = (secs / Scenario::DEFAULT_DT_SECS).round() as u64;
            (crowd(n, steps), PathBuf::from("bench.ron"))
        }
        file => {
            let path = PathBuf::from(file);
            (Scenario::from_path(&path).expect("scenario file"), path)
        }
    };
    scenario.coarse_dt_secs = match stepping {
        "fixed" => None,
        "default" => Some(Scenario::RECOMMENDED_COARSE_DT_SECS),
        secs => Some(secs.parse().expect("coarse step, s")),
    };
    if let Ok(dt) = std::env::var("QS_DT") {
        scenario.dt_secs = dt.parse().expect("QS_DT, s");
    }
    let resolved = Arc::new(ResolvedScenario::resolve(scenario, &path).expect("scenario"));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("threads");
    let mut sim = Simulation::new(resolved).expect("controllers");
    sim.set_thread_pool(Arc::new(pool));
    let started = std::time::Instant::now();
    let summary = match std::env::var("QS_TRACE") {
        Ok(which) => {
            let op: usize = which.parse().expect("QS_TRACE=operator index");
            let mut trace = Trace(op);
            sim.run(&mut trace, u64::MAX, |_| true)
        }
        Err(_) => sim.run(&mut NullSink, u64::MAX, |_| true),
    };
    let wall = started.elapsed().as_secs_f64();
    eprintln!(
        "{case} {stepping}: {:.1} s simulated in {:.5} s wall, {} operator-steps",
        summary.duration_secs, wall, summary.operator_steps
    );
    println!("{}", serde_json::to_string_pretty(&summary).expect("json"));
}
