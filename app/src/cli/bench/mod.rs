//! `quakesway bench`: simulation speed, with step control and at the fixed step.

mod at_once;
mod bench_case;
mod comparison;
mod speed_up;

use std::sync::Arc;

use anyhow::Context as _;
use quakesway_sim::runner::{EventKind, Summary};
use quakesway_sim::scenario::{ResolvedScenario, Scenario};

use bench_case::BenchCase;
use comparison::Comparison;
use speed_up::SpeedUp;

/// Arguments of `quakesway bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Operator counts to measure (standing and crowd).
    #[arg(long, value_delimiter = ',', default_values_t = [1, 10, 100, 1000])]
    pub operators: Vec<usize>,
    /// Operator-steps each case times at least, counted at the fixed step's
    /// rate (simulated seconds × operators / dt_secs): a case is run again
    /// until it has done that much (more is steadier).
    #[arg(long, default_value_t = 20_000_000)]
    pub operator_steps: u64,
    /// Simulated seconds per run of standing and crowd, from 30 s into the
    /// tohoku-like record.
    #[arg(long, default_value_t = 3.0)]
    pub secs: f64,
    /// Which benchmark.
    #[arg(long, value_enum, default_value_t = Case::All)]
    pub case: Case,
    /// Threads to advance operators on (in parallel from 64 operators on).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Time the fixed step only (`coarse_dt_secs: None`), not step control.
    #[arg(long, conflicts_with = "compare_fixed")]
    pub fixed: bool,
    /// Also time the same work at the fixed step, in the same process, run
    /// for run in turn with step control, and print the speed ratio and how
    /// far the results differ.
    #[arg(long)]
    pub compare_fixed: bool,
    /// Also time the same work on one thread, run for run in turn with
    /// `--threads`, and print the speed-up: both then meet the same
    /// minutes of a shared machine. Each turn also times as many one-thread
    /// runs at once as `--threads`, for what the machine gives that many
    /// threads of independent work: on a shared VM that can be well short
    /// of the thread count, and a program whose threads share their work
    /// can hardly do better.
    #[arg(long, conflicts_with = "compare_fixed")]
    pub compare_one_thread: bool,
}

/// The benchmark cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Case {
    /// Standing operators 2 m apart on an open floor: no contacts.
    Standing,
    /// Operators packed at 1.5 per m² among furniture, walking: contacts.
    Crowd,
    /// The shipped `scenarios/case-b.ron`: 62 s, 2 operators walking, one overtaking.
    CaseB,
    /// One operator standing through the whole tohoku-like record (190 s).
    StandingRecord,
    /// All of the above.
    All,
}

/// What one timing found.
struct Timing {
    runs: u64,
    wall_secs: f64,
    /// Each run's wall time, s, sorted: on a shared machine a stalled run
    /// drags the total, and the median shows what a run takes.
    run_secs: Vec<f64>,
    summary: Summary,
}

impl Timing {
    /// The middle run's wall time, s (the mean of the two middle ones for
    /// an even count).
    fn median_secs(&self) -> f64 {
        median(&self.run_secs)
    }
}

/// The middle of `sorted` (the mean of the two middle ones for an even
/// count), NaN for none.
fn median(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => sorted[n / 2],
        _ => 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]),
    }
}

/// `quakesway bench`.
pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let threads = args.threads.max(1);
    if args.compare_one_thread && threads == 1 {
        anyhow::bail!("--compare-one-thread compares --threads with one thread: give --threads 2 or more");
    }
    let pool = [bench_pool(threads)?];
    let coarse = (!args.fixed).then_some(Scenario::RECOMMENDED_COARSE_DT_SECS);
    println!(
        "{:16} {:>9} {:>7} {:>10} {:>4} {:>8} {:>8} {:>10} {:>10} {:>12} {:>9} {:>8} {:>5}",
        "case",
        "operators",
        "threads",
        "stepping",
        "runs",
        "sim_s",
        "wall_s",
        "x_realtime",
        "median_x",
        "Mop_steps/s",
        "ns/step",
        "contacts",
        "falls"
    );
    for bench in BenchCase::all(args.case, &args.operators, args.secs)? {
        let scenario = Arc::new(bench.resolve(coarse)?);
        if args.compare_one_thread {
            let one = [bench_pool(1)?];
            let at_once = (0..threads)
                .map(|_| bench_pool(1))
                .collect::<anyhow::Result<Vec<_>>>()?;
            let work = [(&scenario, &one[..]), (&scenario, &pool[..]), (&scenario, &at_once[..])];
            let ([alone, timed, together], ratios) = time_in_turn(work, args.operator_steps)?;
            report(&bench, 1, coarse, &alone);
            report(&bench, threads, coarse, &timed);
            let speed_up = |k| ratios.iter().map(|r: &[f64; 3]| [r[0], r[k]]).collect();
            println!("  {threads} threads vs 1: {}", SpeedUp::of(&alone, &timed, speed_up(1)));
            let machine = SpeedUp::of(&alone, &together, speed_up(2)).times(threads as f64);
            println!("  {threads} one-thread runs at once vs 1 (what the machine gives {threads} threads): {machine}");
        } else if args.compare_fixed {
            // Run for run in turn, as `--compare-one-thread`: a noisy minute
            // then slows both alike instead of whichever ran in it.
            let fixed_scenario = Arc::new(bench.resolve(None)?);
            let work = [(&fixed_scenario, &pool[..]), (&scenario, &pool[..])];
            let ([fixed, timed], ratios) = time_in_turn(work, args.operator_steps)?;
            report(&bench, threads, coarse, &timed);
            report(&bench, threads, None, &fixed);
            let c = Comparison::of(&fixed.summary, &timed.summary);
            println!("  step control vs fixed: {}; {c}", SpeedUp::of(&fixed, &timed, ratios));
        } else {
            let ([timed], _) = time_in_turn([(&scenario, &pool[..])], args.operator_steps)?;
            report(&bench, threads, coarse, &timed);
        }
    }
    Ok(())
}

/// A pool of `threads` named threads for the runs.
fn bench_pool(threads: usize) -> anyhow::Result<Arc<rayon::ThreadPool>> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("quakesway-bench-{i}"))
        .build()
        .context("cannot start the benchmark threads")?;
    Ok(Arc::new(pool))
}

/// Runs each of `work`'s scenarios on its pools, one go of each in turn, so
/// that all of them meet the same minutes of the machine, until each has
/// done `operator_steps` of work counted at the fixed step's rate, and
/// times them; with each turn's wall time of the first over that of each of
/// the others. A go is one run on each of the pools given, all at once
/// ([`at_once::run`]), and takes as long as the slowest. The scenarios must
/// be one scenario's work (the same operators, duration and contact step),
/// as `--compare-*` compare.
fn time_in_turn<const N: usize>(
    work: [(&Arc<ResolvedScenario>, &[Arc<rayon::ThreadPool>]); N],
    operator_steps: u64,
) -> anyhow::Result<([Timing; N], Vec<[f64; N]>)> {
    let Some((scenario, _)) = work.first() else {
        anyhow::bail!("nothing to time");
    };
    let same_work = |(other, _): &(&Arc<ResolvedScenario>, _)| {
        other.operators.len() == scenario.operators.len()
            && other.duration_secs == scenario.duration_secs
            && other.scenario.dt_secs == scenario.scenario.dt_secs
    };
    anyhow::ensure!(
        work.iter().all(same_work),
        "the runs taken in turn must be of one scenario's work: the same operators, duration and dt_secs"
    );
    let n = scenario.operators.len().max(1) as u64;
    let steps = (scenario.duration_secs / scenario.scenario.dt_secs).round().max(1.0) as u64;
    let runs = operator_steps.div_ceil(n * steps).max(1);
    // The summary's JMA intensity of the record (MODEL.md §5) is a property
    // of the input, computed once per resolved scenario: at the first run's
    // end it would be timed as the simulation's (an eighth of the
    // instructions of a standing operator's single run), so it is computed
    // before the clock starts.
    for (scenario, _) in &work {
        scenario.jma_intensity();
    }
    let mut run_secs: [Vec<f64>; N] = std::array::from_fn(|_| Vec::with_capacity(runs as usize));
    let mut summaries = [const { None }; N];
    let mut ratios = Vec::with_capacity(runs as usize);
    for _ in 0..runs {
        let mut turn = [0.0; N];
        for (k, (scenario, pools)) in work.iter().enumerate() {
            let (secs, s) = at_once::run(scenario, pools)?;
            turn[k] = secs;
            run_secs[k].push(turn[k]);
            summaries[k] = s.into_iter().next();
        }
        ratios.push(turn.map(|t| turn[0] / t));
    }
    let mut timings = Vec::with_capacity(N);
    for (mut run_secs, summary) in run_secs.into_iter().zip(summaries) {
        let wall_secs = run_secs.iter().sum();
        run_secs.sort_by(f64::total_cmp);
        timings.push(Timing {
            runs,
            wall_secs,
            run_secs,
            summary: summary.context("no run was timed")?,
        });
    }
    let timings = timings.try_into().ok().context("a timing per scenario")?;
    Ok((timings, ratios))
}

fn report(bench: &BenchCase, threads: usize, coarse: Option<f64>, t: &Timing) {
    let s = &t.summary;
    let runs = t.runs as f64;
    let fixed_rate_steps = runs * s.steps as f64 * bench.operators as f64;
    let contacts = s
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::ContactStarted { .. }))
        .count();
    let falls = s.operators.iter().filter(|o| o.fell).count();
    let stepping = coarse.map_or_else(|| "fixed".to_owned(), |c| format!("{c:.0e}"));
    println!(
        "{:16} {:>9} {threads:>7} {stepping:>10} {:>4} {:>8.1} {:>8.3} {:>10.0} {:>10.0} {:>12.2} {:>9.1} {contacts:>8} {falls:>5}",
        bench.name,
        bench.operators,
        t.runs,
        s.duration_secs,
        t.wall_secs,
        runs * s.duration_secs / t.wall_secs,
        s.duration_secs / t.median_secs(),
        fixed_rate_steps / t.wall_secs / 1e6,
        1e9 * t.wall_secs / (runs * s.operator_steps.max(1) as f64),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use quakesway_sim::runner::Simulation;
    use quakesway_sim::scenario::bench_workloads::crowd;

    /// Runs taken in turn on a 1- and a 2-thread pool do the same work and
    /// get the same results: the speed-up compares like with like.
    #[test]
    fn runs_in_turn_on_one_and_two_threads_give_the_same_summaries() {
        let mut scenario = crowd(Simulation::PARALLEL_MIN_OPERATORS, 2_000);
        scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
        let scenario = Arc::new(ResolvedScenario::resolve(scenario, std::path::Path::new("bench.ron")).unwrap());
        let (one, two) = ([bench_pool(1).unwrap()], [bench_pool(2).unwrap()]);
        let work = 2 * 2_000 * Simulation::PARALLEL_MIN_OPERATORS as u64;
        let ([a, b], turns) = time_in_turn([(&scenario, &one[..]), (&scenario, &two[..])], work).unwrap();
        assert_eq!((a.runs, b.runs, turns.len()), (2, 2, 2));
        assert!(turns.iter().all(|[first, r]| *first == 1.0 && *r > 0.0));
        let json = |t: &Timing| serde_json::to_string(&t.summary).unwrap();
        assert_eq!(json(&a), json(&b));
    }

    /// `--compare-fixed` takes the fixed step and step control in turn: each
    /// keeps its own results, each turn gives a ratio, and a timing's median
    /// lies within its runs.
    #[test]
    fn the_fixed_step_and_step_control_taken_in_turn_keep_their_own_results() {
        let mut controlled = crowd(4, 2_000);
        controlled.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
        let mut fixed = controlled.clone();
        fixed.coarse_dt_secs = None;
        let resolve = |s| Arc::new(ResolvedScenario::resolve(s, std::path::Path::new("bench.ron")).unwrap());
        let (fixed, controlled) = (resolve(fixed), resolve(controlled));
        let pool = [bench_pool(1).unwrap()];
        let work = 3 * 4 * 2_000;
        let ([f, c], turns) = time_in_turn([(&fixed, &pool[..]), (&controlled, &pool[..])], work).unwrap();
        assert_eq!((f.runs, c.runs, turns.len(), f.run_secs.len()), (3, 3, 3, 3));
        assert!(turns.iter().all(|[first, r]| *first == 1.0 && *r > 0.0));
        for t in [&f, &c] {
            assert!(t.run_secs.is_sorted() && t.run_secs[0] <= t.median_secs() && t.median_secs() <= t.run_secs[2]);
            assert!((t.run_secs.iter().sum::<f64>() - t.wall_secs).abs() < 1e-12);
        }
        assert_eq!(f.summary.coarse_dt_secs, None);
        assert_eq!(c.summary.coarse_dt_secs, Some(Scenario::RECOMMENDED_COARSE_DT_SECS));
        assert!(f.summary.operator_steps > c.summary.operator_steps);
        let mut other = crowd(5, 2_000);
        other.coarse_dt_secs = None;
        let other = resolve(other);
        assert!(time_in_turn([(&fixed, &pool[..]), (&other, &pool[..])], work).is_err());
    }

    /// Runs at once, each on its own one-thread pool, are the same work as
    /// one alone and get its results: what they did together compares like
    /// with like.
    #[test]
    fn runs_at_once_give_the_summary_of_one_alone() {
        let mut scenario = crowd(Simulation::PARALLEL_MIN_OPERATORS, 2_000);
        scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
        let scenario = Arc::new(ResolvedScenario::resolve(scenario, std::path::Path::new("bench.ron")).unwrap());
        let alone = [bench_pool(1).unwrap()];
        let (alone_secs, alone) = at_once::run(&scenario, &alone).unwrap();
        let pools: Vec<_> = (0..3).map(|_| bench_pool(1).unwrap()).collect();
        let (together_secs, together) = at_once::run(&scenario, &pools).unwrap();
        assert!(alone_secs > 0.0 && together_secs > 0.0);
        assert_eq!((alone.len(), together.len()), (1, 3));
        let json = |s: &Summary| serde_json::to_string(s).unwrap();
        for s in &together {
            assert_eq!(json(s), json(&alone[0]));
        }
        assert!(at_once::run(&scenario, &[]).is_err());
    }

    #[test]
    fn the_median_of_odd_and_even_counts() {
        assert_eq!(median(&[1.0, 2.0, 7.0]), 2.0);
        assert_eq!(median(&[1.0, 2.0, 4.0, 7.0]), 3.0);
        assert!(median(&[]).is_nan());
    }
}
