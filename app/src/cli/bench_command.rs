use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context as _;
use quakesway_sim::ground_motion::SyntheticPreset;
use quakesway_sim::runner::{EventKind, NullSink, Simulation};
use quakesway_sim::scenario::{
    Furniture, FurnitureKind, GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec,
    ResolvedScenario, Scaling, Scenario, Wall,
};

/// Arguments of `quakesway bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Operator counts to measure.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 10, 100, 1000])]
    pub operators: Vec<usize>,
    /// Operator-steps each case times at least: a case is run again until
    /// it has done that many (more is steadier).
    #[arg(long, default_value_t = 20_000_000)]
    pub operator_steps: u64,
    /// Simulated seconds per run, from 30 s into the tohoku-like record.
    #[arg(long, default_value_t = 3.0)]
    pub secs: f64,
    /// Which benchmark: standing operators, a dense crowd with contacts, or both.
    #[arg(long, value_enum, default_value_t = Case::All)]
    pub case: Case,
}

/// The benchmark cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Case {
    /// Standing operators 2 m apart on an open floor: no contacts.
    Standing,
    /// Operators packed at 1.5 per m² among furniture, walking: contacts.
    Crowd,
    /// Both.
    All,
}

/// `quakesway bench`: operator-steps per second on one thread, under the
/// tohoku-like record.
pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .thread_name(|i| format!("quakesway-bench-{i}"))
        .build()
        .context("cannot start the benchmark thread")?;
    let pool = Arc::new(pool);
    let cases: &[Case] = match args.case {
        Case::All => &[Case::Standing, Case::Crowd],
        Case::Standing => &[Case::Standing],
        Case::Crowd => &[Case::Crowd],
    };
    println!(
        "case      operators  runs    steps   wall_s   operator_steps_per_s   ns_per_operator_step   contacts   falls"
    );
    for &case in cases {
        for &n in &args.operators {
            let steps = (args.secs / Scenario::DEFAULT_DT_SECS).round().max(1.0) as u64;
            let scenario = Arc::new(match case {
                Case::Crowd => crowd(n, steps)?,
                _ => standing(n, steps)?,
            });
            // Every count simulates the same seconds of the same record;
            // small crowds are run again until the work is worth timing.
            let runs = args.operator_steps.div_ceil(n.max(1) as u64 * steps).max(1);
            let mut wall = 0.0;
            let mut summary = None;
            for _ in 0..runs {
                let mut sim = Simulation::new(scenario.clone())?;
                sim.set_thread_pool(pool.clone());
                let started = Instant::now();
                let s = sim.run(&mut NullSink, u64::MAX, |_| true);
                wall += started.elapsed().as_secs_f64();
                summary = Some(s);
            }
            let Some(summary) = summary else { continue };
            let op_steps = (runs * n as u64 * summary.steps) as f64;
            let name = if case == Case::Crowd { "crowd" } else { "standing" };
            let contacts = summary
                .events
                .iter()
                .filter(|e| matches!(e.kind, EventKind::ContactStarted { .. }))
                .count();
            let falls = summary.operators.iter().filter(|o| o.fell).count();
            println!(
                "{name:9} {n:9} {runs:5} {:8} {wall:8.3} {:22.0} {:22.1} {contacts:10} {falls:7}",
                summary.steps,
                op_steps / wall,
                1e9 * wall / op_steps
            );
        }
    }
    Ok(())
}

/// The strong part of the tohoku-like record's first packet, from 30 s.
fn shaking(steps: u64) -> GroundMotionSpec {
    GroundMotionSpec {
        source: GroundMotionSource::Synthetic {
            preset: SyntheticPreset::TohokuLike,
            seed: quakesway_sim::ground_motion::DEFAULT_SEED,
        },
        scale: Scaling::None,
        axis_rotation_deg: 0.0,
        window_secs: Some([30.0, 30.0 + steps as f64 * Scenario::DEFAULT_DT_SECS + 1.0]),
    }
}

fn resolve(scenario: Scenario) -> anyhow::Result<ResolvedScenario> {
    Ok(ResolvedScenario::resolve(scenario, Path::new("bench.ron"))?)
}

fn standing(n: usize, steps: u64) -> anyhow::Result<ResolvedScenario> {
    let side = (n as f64).sqrt().ceil() as usize;
    let spacing = 2.0;
    let floor = side as f64 * spacing + 2.0;
    let operators = (0..n)
        .map(|i| {
            let (row, col) = (i / side, i % side);
            OperatorSpec::standing(
                format!("op-{i}"),
                [1.0 + spacing * col as f64 + 0.5, 1.0 + spacing * row as f64 + 0.5],
            )
        })
        .collect();
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([floor, floor])),
        operators,
        shaking(steps),
    );
    scenario.duration_secs = Some(steps as f64 * scenario.dt_secs);
    resolve(scenario)
}

/// Operators packed at 1.5 per m² in a walled room with rows of desks,
/// alternate rows walking north and south into each other: a crowd in which
/// contacts happen within the first seconds.
fn crowd(n: usize, steps: u64) -> anyhow::Result<ResolvedScenario> {
    let spacing = (1.0_f64 / 1.5).sqrt();
    let per_row = ((n as f64).sqrt().ceil() as usize).max(1);
    let rows = n.div_ceil(per_row);
    // Aisles of desks every four rows of people.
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
                // Stagger alternate rows so neighbours are not lined up.
                let x = x0 + 0.5 + c as f64 * spacing + if row % 2 == 1 { 0.5 * spacing } else { 0.0 };
                // Rows walk in turn north and south, into each other's path.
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
    let mut scenario = Scenario::new(LayoutSource::Inline(layout), operators, shaking(steps));
    scenario.duration_secs = Some(steps as f64 * scenario.dt_secs);
    scenario.walk_threshold_gal = 1.0;
    resolve(scenario)
}
