//! Runs one benchmark case once and prints its summary as JSON: a small,
//! repeatable workload for `valgrind --tool=callgrind` (whose instruction
//! counts hold on a loaded machine, where wall time does not) and for
//! checking that a change leaves the results bit for bit as they were.
//!
//! `cargo run --release -p quakesway-sim --example profile_case -- CASE [fixed|COARSE_SECS] [THREADS]`
//! with CASE one of `case-b`, `standing-record`, `crowd-N` (N operators,
//! 3 s) or a scenario file.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use quakesway_sim::ground_motion::{DEFAULT_SEED, SyntheticPreset};
use quakesway_sim::runner::{NullSink, Simulation};
use quakesway_sim::scenario::{
    Furniture, FurnitureKind, GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec,
    ResolvedScenario, Scaling, Scenario, Wall,
};

fn tohoku(window_secs: Option<[f64; 2]>) -> GroundMotionSpec {
    GroundMotionSpec {
        source: GroundMotionSource::Synthetic {
            preset: SyntheticPreset::TohokuLike,
            seed: DEFAULT_SEED,
        },
        scale: Scaling::None,
        axis_rotation_deg: 0.0,
        window_secs,
    }
}

/// `quakesway bench --case crowd`'s scenario (app/src/cli/bench/bench_case.rs).
fn crowd(n: usize, secs: f64) -> Scenario {
    let spacing = (1.0_f64 / 1.5).sqrt();
    let per_row = ((n as f64).sqrt().ceil() as usize).max(1);
    let rows = n.div_ceil(per_row);
    let desk_depth = 0.6;
    let band = 4;
    let bands = rows.div_ceil(band);
    let width = per_row as f64 * spacing + 1.0;
    let depth = rows as f64 * spacing + bands as f64 * (desk_depth + 0.4) + 1.0;
    let mut layout = Layout::open_floor([width + 0.4, depth + 0.4]);
    layout.name = "dense crowd".to_owned();
    let (x0, y0, x1, y1) = (0.1, 0.1, width + 0.3, depth + 0.3);
    for (name, a, b) in [
        ("south", [x0, y0], [x1, y0]),
        ("east", [x1, y0], [x1, y1]),
        ("north", [x1, y1], [x0, y1]),
        ("west", [x0, y1], [x0, y0]),
    ] {
        layout.walls.push(Wall::new(name, a, b));
    }
    let mut operators = Vec::with_capacity(n);
    let mut y = y0 + 0.6;
    for b in 0..bands {
        for r in 0..band {
            let row = b * band + r;
            for c in 0..per_row {
                if operators.len() == n || row >= rows {
                    break;
                }
                let i = operators.len();
                let x = x0 + 0.5 + c as f64 * spacing + if row % 2 == 1 { 0.5 * spacing } else { 0.0 };
                let x = x.min(x1 - 0.4);
                let north = row % 2 == 0;
                let mut op = OperatorSpec::standing(format!("op-{i}"), [x, y]);
                let goal_y = if north { y + 2.0 * spacing } else { y - 2.0 * spacing };
                op.goal_m = Some([x, goal_y.clamp(y0 + 0.4, y1 - 0.4)]);
                op.walking_speed_m_s = 0.4;
                op.heading_deg = Some(if north { 90.0 } else { 270.0 });
                operators.push(op);
            }
            y += spacing;
        }
        let mut x = x0 + 0.8;
        let mut k = 0;
        while x + 1.2 < x1 - 0.2 {
            layout.furniture.push(Furniture {
                name: format!("desk-{b}-{k}"),
                kind: FurnitureKind::Desk,
                centre_m: [x + 0.6, y + 0.1 + 0.5 * desk_depth],
                size_m: [1.2, desk_depth, 0.72],
                yaw_deg: 0.0,
            });
            x += 2.0;
            k += 1;
        }
        y += desk_depth + 0.4;
    }
    let mut scenario = Scenario::new(
        LayoutSource::Inline(layout),
        operators,
        tohoku(Some([30.0, 31.0 + secs])),
    );
    scenario.duration_secs = Some(secs);
    scenario.walk_threshold_gal = 1.0;
    scenario
}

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
        "standing-record" => (
            Scenario::new(
                LayoutSource::Inline(Layout::open_floor([4.0, 4.0])),
                vec![OperatorSpec::standing("op-0", [2.0, 2.0])],
                tohoku(None),
            ),
            PathBuf::from("bench.ron"),
        ),
        crowd_n if crowd_n.starts_with("crowd-") => {
            let n = crowd_n["crowd-".len()..].parse().expect("crowd-N");
            (crowd(n, 3.0), PathBuf::from("bench.ron"))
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
        "{case} {stepping}: {:.1} s simulated in {:.3} s wall, {} operator-steps",
        summary.duration_secs, wall, summary.operator_steps
    );
    println!("{}", serde_json::to_string_pretty(&summary).expect("json"));
}
