use std::path::PathBuf;
use std::time::Instant;

use quakesway_sim::study::{CasePlan, StudyCase};

use super::case_runner::run_case;

/// Arguments of `quakesway study plan`.
#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// The study file (RON, or JSON for .json).
    pub study: PathBuf,
    /// Cases to run for the cost estimate, spread over the study; 0 skips it.
    #[arg(long, value_name = "N", default_value_t = 2)]
    pub calibrate: u64,
    /// How many of the first cases to list.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub show: u64,
}

/// `quakesway study plan`: checks the study, counts its cases, estimates the
/// cost from a short calibration run and lists the first cases.
pub fn run(args: &PlanArgs) -> anyhow::Result<()> {
    let plan = CasePlan::new(&args.study)?;
    let [m, l, r, p, h, g, d] = plan.dimensions();
    println!("study {}: {} cases", plan.name, plan.len());
    let dropped = if plan.dropped_points > 0 {
        format!(
            " ({} grid points too near an obstacle or operator left out)",
            plan.dropped_points
        )
    } else {
        String::new()
    };
    println!(
        "  {m} records × {l} levels ({}) × {r} rotations × {p} positions{dropped} × {h} headings × {g} gaits × {d} draws",
        plan.measure().name()
    );
    let operators = plan.base.operators.len();
    let simulated = plan.simulated_secs_total();
    println!(
        "  {operators} operators per case; {:.1} h of simulated time in all",
        simulated / 3600.0
    );

    if args.calibrate > 0 && !plan.is_empty() {
        let n = args.calibrate.min(plan.len());
        let ids: Vec<u64> = (0..n).map(|k| k * plan.len() / n).collect();
        let mut wall = 0.0;
        let mut sim = 0.0;
        for id in &ids {
            let started = Instant::now();
            let result = run_case(&plan, *id)?;
            wall += started.elapsed().as_secs_f64();
            sim += plan.motion_durations_secs[motion_index(&plan, &result.case)];
            if let Some(reason) = &result.failure {
                println!("  calibration case {id} failed: {reason}");
            }
        }
        let per_sim_sec = wall / sim.max(1e-9);
        let core_hours = per_sim_sec * simulated / 3600.0;
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        println!(
            "calibration: cases {} took {wall:.2} s on one core for {sim:.0} s simulated ({:.0}× real time)",
            ids.iter().map(u64::to_string).collect::<Vec<_>>().join(", "),
            sim / wall.max(1e-9)
        );
        let wall_hours = core_hours / cores as f64;
        println!(
            "estimate: {} core-hours ({:.0} core-seconds), about {} h on the {cores} cores here",
            significant(core_hours),
            core_hours * 3600.0,
            significant(wall_hours)
        );
    }

    let shown = args.show.min(plan.len());
    if shown > 0 {
        println!("first cases:");
        println!(
            "  {:>8}  {:<40} {:>7} {:>8}  {:<30} {:<9} {:<8} {:>4}",
            "id", "record", "level", "rotation", "position", "heading", "gait", "draw"
        );
        for id in 0..shown {
            if let Some(case) = plan.case(id) {
                println!("  {}", row(&case));
            }
        }
    }
    Ok(())
}

fn motion_index(plan: &CasePlan, case: &StudyCase) -> usize {
    plan.motions.iter().position(|m| m.label == case.motion).unwrap_or(0)
}

fn row(case: &StudyCase) -> String {
    let position = case.position.as_ref().map_or("as in the scenario".to_owned(), |p| {
        format!("{} ({:.2}, {:.2})", p.operator, p.point_m[0], p.point_m[1])
    });
    format!(
        "{:>8}  {:<40} {:>7} {:>8}  {:<30} {:<9} {:<8} {:>4}",
        case.id,
        case.motion,
        case.level,
        case.axis_rotation_deg,
        position,
        case.heading.map_or("-".to_owned(), |h| h.label()),
        case.gait.map_or("-", |g| g.name()),
        case.draw
    )
}

/// Three significant figures, without exponents, for estimates from seconds to years.
fn significant(x: f64) -> String {
    if !(x > 0.0 && x.is_finite()) {
        return format!("{x}");
    }
    let decimals = (2 - x.log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}
