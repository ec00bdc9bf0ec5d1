//! Step control against the fixed step (docs/step-control.md, issue 12).
//!
//! Every shipped contact scenario, the paper cases in both contact
//! formulations, and a standing pair on every shipped record scaled to JMA
//! 4.0, 4.8, 6.4 and 6.9, run at the fixed step (`coarse_dt_secs: None`) and
//! with step control at 1e-3 s. Between the two:
//!
//! - the same operators fall, with fall times within 0.05 s;
//! - first-contact times are within 1 ms;
//! - peak contact forces, floor impacts and the injury figures are within 1 %
//!   (HIC15, which grows as the acceleration to the power 2.5, within 2.5 %);
//! - walking start and goal times are within one coarse step;
//!
//! or, for a figure the fixed step itself has not converged to that
//! tolerance, within what halving the fixed step changes it by: a glancing
//! head contact's HIC15 of 0.07 moves by 1.7 % when the step is halved, so
//! 1 % cannot be asked of any other arithmetic. Each case also runs with the
//! step halved, and the figures that needed this are printed.
//!
//! The control-room evacuation is compared at the tolerances up to
//! its first fall. After it, bodies pile into each other, and halving the
//! fixed step moves later falls by 0.3 s and HIC15 by a factor of three; there
//! only the same operators must fall.
//!
//! Step control must also take far fewer operator-steps, or the comparison
//! would show nothing. And before a fall, its trajectory must stay within the
//! fixed step's own error of the fixed step's: twice what halving moves it.

mod common;

use common::contact_helpers::{first_fall_secs, resolve, scenario};
use common::operator_helpers::{el_centro_files, knet_files, standing_pair_at_intensity_with};
use quakesway_sim::operator::ContactFormulation;
use quakesway_sim::runner::{ForcePeak, NullSink, OperatorSummary, Simulation, Summary};
use quakesway_sim::scenario::Scenario;

const COARSE_SECS: f64 = Scenario::RECOMMENDED_COARSE_DT_SECS;

/// A shipped record by name, and the files it is read from.
type Record = (&'static str, fn() -> Vec<String>);
const RECORDS: [Record; 2] = [("El Centro", el_centro_files), ("K-NET AOM003", knet_files)];
const FALL_SECS: f64 = 0.05;
const CONTACT_SECS: f64 = 1e-3;
const RELATIVE: f64 = 0.01;
/// HIC15 grows as the 2.5th power of the head's acceleration (MODEL.md §8),
/// so 1 % in acceleration is 2.5 % in HIC15.
const HIC_RELATIVE: f64 = 2.5 * RELATIVE;

/// How a case is run.
#[derive(Clone, Copy, Debug)]
enum Stepping {
    Fixed,
    Halved,
    Controlled,
}

fn run(file: &str, stepping: Stepping, formulation: Option<ContactFormulation>, duration_secs: Option<f64>) -> Summary {
    let mut s = scenario(file);
    match stepping {
        Stepping::Fixed => s.coarse_dt_secs = None,
        Stepping::Halved => {
            s.coarse_dt_secs = None;
            s.dt_secs *= 0.5;
        }
        Stepping::Controlled => s.coarse_dt_secs = Some(COARSE_SECS),
    }
    if let Some(f) = formulation {
        s.contact_formulation = f;
    }
    if duration_secs.is_some() {
        s.duration_secs = duration_secs;
    }
    let mut sim = Simulation::new(resolve(s, file)).expect("controllers");
    sim.run(&mut NullSink, u64::MAX, |_| true)
}

/// A case run three ways.
struct Runs {
    name: String,
    fixed: Summary,
    /// The fixed step halved, whose changes widen the tolerances; `None`
    /// holds the tolerances as they are.
    halved: Option<Summary>,
    controlled: Summary,
}

impl Runs {
    fn of_file(file: &str, formulation: Option<ContactFormulation>) -> Self {
        Self {
            name: format!("{file} ({formulation:?})"),
            fixed: run(file, Stepping::Fixed, formulation, None),
            halved: Some(run(file, Stepping::Halved, formulation, None)),
            controlled: run(file, Stepping::Controlled, formulation, None),
        }
    }
}

/// One figure of an operator's summary, as compared.
#[derive(Clone, Debug, PartialEq)]
enum Figure {
    /// Must be the same.
    Exact(String),
    /// A time, s, with its tolerance.
    Secs(Option<f64>, f64),
    /// A force or injury figure, within [`RELATIVE`].
    Value(f64),
    /// HIC15, within [`HIC_RELATIVE`].
    Hic(f64),
}

fn figures(o: &OperatorSummary) -> Vec<(String, Figure)> {
    let n = &o.name;
    let mut f = vec![
        (format!("{n} fell"), Figure::Exact(o.fell.to_string())),
        (format!("{n} fall"), Figure::Secs(o.fall_secs, FALL_SECS)),
        (
            format!("{n} first contact"),
            Figure::Secs(o.first_contact_secs, CONTACT_SECS),
        ),
        (
            format!("{n} walking start"),
            Figure::Secs(o.walking_started_secs, COARSE_SECS + 1e-9),
        ),
        (
            format!("{n} goal"),
            Figure::Secs(o.reached_goal_secs, COARSE_SECS + 1e-9),
        ),
        (
            format!("{n} severity"),
            Figure::Exact(format!("{:?}", o.injury.severity)),
        ),
    ];
    let mut peaks = |what: &str, p: &ForcePeak| {
        f.push((format!("{n} {what} magnitude"), Figure::Value(p.magnitude)));
        f.push((format!("{n} {what} forward-backward"), Figure::Value(p.fb)));
        f.push((format!("{n} {what} left-right"), Figure::Value(p.lr)));
    };
    for (k, p) in ["head", "hip", "foot"].iter().zip(o.peak_contact_force_n.all()) {
        peaks(&format!("{k} contact peak"), p);
    }
    for (k, p) in ["head", "hip", "foot"].iter().zip(o.peak_floor_impact_n.all()) {
        peaks(&format!("{k} floor impact"), p);
    }
    let head = o.injury.head.as_ref();
    f.push((format!("{n} head finding"), Figure::Exact(head.is_some().to_string())));
    if let Some(h) = head {
        f.push((format!("{n} HIC15"), Figure::Hic(h.hic15)));
        f.push((
            format!("{n} head peak acceleration"),
            Figure::Value(h.peak_acceleration_g),
        ));
        f.push((format!("{n} head finding force"), Figure::Value(h.peak_force_n)));
    }
    let hip = o.injury.hip.as_ref();
    f.push((format!("{n} hip finding"), Figure::Exact(hip.is_some().to_string())));
    if let Some(h) = hip {
        f.push((format!("{n} hip finding force"), Figure::Value(h.peak_force_n)));
    }
    f
}

/// How far apart two values of a figure are: seconds, or a fraction of the
/// larger; infinite if one is missing.
fn distance(a: &Figure, b: &Figure) -> f64 {
    match (a, b) {
        (Figure::Secs(Some(x), _), Figure::Secs(Some(y), _)) => (x - y).abs(),
        (Figure::Secs(None, _), Figure::Secs(None, _)) => 0.0,
        (Figure::Value(x), Figure::Value(y)) | (Figure::Hic(x), Figure::Hic(y)) => {
            if *x == 0.0 && *y == 0.0 {
                0.0
            } else {
                (x - y).abs() / x.abs().max(y.abs())
            }
        }
        (x, y) if x == y => 0.0,
        _ => f64::INFINITY,
    }
}

fn tolerance(a: &Figure) -> f64 {
    match a {
        Figure::Exact(_) => 0.0,
        Figure::Secs(_, t) => *t,
        Figure::Value(_) => RELATIVE,
        Figure::Hic(_) => HIC_RELATIVE,
    }
}

/// Figures that step control moves by more than the tolerance and
/// more than halving the fixed step does, with what they are held to: the
/// measured difference and a little more, so that any growth fails. With
/// Heun's method at 1e-3 s there were six, from 2.1 to 5.9 % (a hip landing
/// on El Centro at JMA 6.4, two heads brushing in the evacuation); with
/// fourth-order Runge-Kutta at 5e-3 s and the contact step at the route's
/// corners and turns (docs/step-control.md) there are none.
const KNOWN_EXCEPTIONS: [(&str, &str, f64); 0] = [];

fn known_exception(case: &str, what: &str) -> Option<f64> {
    KNOWN_EXCEPTIONS
        .iter()
        .find(|(c, w, _)| case.starts_with(c) && what == *w)
        .map(|e| e.2)
}

/// Compares the runs of a case, operator by operator and figure by figure,
/// prints the largest differences, and returns what is out of tolerance.
#[must_use]
fn check(runs: &Runs) -> Vec<String> {
    let name = &runs.name;
    let (fixed, controlled) = (&runs.fixed, &runs.controlled);
    assert_eq!(fixed.coarse_dt_secs, None);
    assert_eq!(controlled.coarse_dt_secs, Some(COARSE_SECS));
    assert_eq!(fixed.steps, controlled.steps, "{name}: the same simulated time");
    assert_eq!(fixed.operators.len(), controlled.operators.len());
    let mut failures = Vec::new();
    let mut widened = Vec::new();
    let (mut worst_value, mut worst_contact_secs, mut worst_fall_secs) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (i, (a, b)) in fixed.operators.iter().zip(&controlled.operators).enumerate() {
        let halved = runs.halved.as_ref().map(|h| figures(&h.operators[i]));
        for (j, ((what, fa), (_, fb))) in figures(a).iter().zip(figures(b)).enumerate() {
            let d = distance(fa, &fb);
            let halving = halved.as_ref().map_or(0.0, |h| distance(fa, &h[j].1));
            let allowed = tolerance(fa).max(halving);
            match fa {
                Figure::Value(_) | Figure::Hic(_) => worst_value = worst_value.max(d),
                Figure::Secs(..) if what.ends_with("first contact") => worst_contact_secs = worst_contact_secs.max(d),
                Figure::Secs(..) if what.ends_with("fall") => worst_fall_secs = worst_fall_secs.max(d),
                _ => {}
            }
            let line =
                format!("{what}: {fa:?} fixed, {fb:?} controlled, {d:.3e} apart; halving moves it {halving:.3e}");
            if !(d <= allowed) {
                match known_exception(name, what) {
                    Some(bound) if d <= bound => widened.push(format!("{line} (a known exception, held to {bound})")),
                    _ => failures.push(format!("{name}: {line}")),
                }
            } else if d > tolerance(fa) {
                widened.push(format!("{line} (within halving's change)"));
            }
        }
    }
    let work = controlled.operator_steps as f64 / fixed.operator_steps as f64;
    eprintln!(
        "{name}: {} of {} operators fell; worst differences: {:.3} % in forces and injury figures, \
         {:.1e} s in first contacts, {:.1e} s in falls; {work:.3} of the fixed step's operator-steps",
        controlled.operators.iter().filter(|o| o.fell).count(),
        controlled.operators.len(),
        100.0 * worst_value,
        worst_contact_secs,
        worst_fall_secs,
    );
    for line in &widened {
        eprintln!("  past the tolerance: {line}");
    }
    // Without contacts step control is ten times less work; with them less.
    if !(work < 0.8) {
        failures.push(format!("{name}: step control did {work:.3} of the fixed step's work"));
    }
    failures
}

fn assert_none(failures: &[String]) {
    assert!(
        failures.is_empty(),
        "step control differs from the fixed step:\n  {}",
        failures.join("\n  ")
    );
}

fn compare_file(file: &str, formulation: Option<ContactFormulation>) {
    assert_none(&check(&Runs::of_file(file, formulation)));
}

#[test]
fn case_a_in_both_formulations() {
    compare_file("case-a.ron", Some(ContactFormulation::VirtualWork));
    compare_file("case-a.ron", Some(ContactFormulation::Paper));
}

#[test]
fn case_b_in_both_formulations() {
    compare_file("case-b.ron", Some(ContactFormulation::VirtualWork));
    compare_file("case-b.ron", Some(ContactFormulation::Paper));
}

#[test]
fn the_paper_formulation_files() {
    compare_file("case-a-paper.ron", None);
    compare_file("case-b-paper.ron", None);
}

#[test]
fn the_control_room_evacuation_up_to_its_first_fall_and_who_falls() {
    let file = "control-room-evacuation.ron";
    let whole = Runs {
        name: file.to_owned(),
        fixed: run(file, Stepping::Fixed, None, None),
        halved: None,
        controlled: run(file, Stepping::Controlled, None, None),
    };
    let fallers =
        |s: &Summary| -> Vec<String> { s.operators.iter().filter(|o| o.fell).map(|o| o.name.clone()).collect() };
    assert_eq!(fallers(&whole.fixed), fallers(&whole.controlled), "who falls");
    let first_fall = first_fall_secs(&whole.fixed);
    assert!(
        first_fall.is_finite() && first_fall > 40.0,
        "first fall at {first_fall} s"
    );
    // Up to a whole output frame before it.
    let halved_until = |until| Some(run(file, Stepping::Halved, None, Some(until)));
    let until = ((first_fall - 0.05) * 100.0).floor() / 100.0;
    eprintln!("{file}: compared up to {until} s, before the first fall at {first_fall} s");
    assert_none(&check(&Runs {
        name: format!("{file} up to {until} s"),
        fixed: run(file, Stepping::Fixed, None, Some(until)),
        halved: halved_until(until),
        controlled: run(file, Stepping::Controlled, None, Some(until)),
    }));
}

#[test]
fn the_console_impact() {
    compare_file("console-impact.ron", None);
}

#[test]
fn standing_operators_on_every_shipped_record_at_four_intensities() {
    let jobs: Vec<_> = RECORDS
        .iter()
        .flat_map(|&(name, files)| [4.0, 4.8, 6.4, 6.9].map(|jma| (name, files, jma)))
        .collect();
    // The suite is long: two at a time.
    let results: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = jobs
            .chunks(jobs.len().div_ceil(2))
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|&(name, files, jma)| {
                            let pair = |dt, coarse| standing_pair_at_intensity_with(files(), jma, dt, coarse);
                            Runs {
                                name: format!("{name} at JMA {jma}"),
                                fixed: pair(Scenario::DEFAULT_DT_SECS, None),
                                halved: Some(pair(0.5 * Scenario::DEFAULT_DT_SECS, None)),
                                controlled: pair(Scenario::DEFAULT_DT_SECS, Some(COARSE_SECS)),
                            }
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let failures: Vec<String> = results.iter().flat_map(check).collect();
    assert_none(&failures);
    // What the coarse step costs a standing operator who stays up.
    for runs in results.iter().filter(|r| r.fixed.operators.iter().all(|o| !o.fell)) {
        for (a, b) in runs.fixed.operators.iter().zip(&runs.controlled.operators) {
            let (x, y) = (a.peak_head_displacement_m, b.peak_head_displacement_m);
            let change = (y - x).abs() / x;
            eprintln!(
                "{}, {}: peak head displacement {x:.6} m fixed, {y:.6} m controlled ({:.4} %)",
                runs.name,
                a.name,
                100.0 * change
            );
            assert!(
                change < RELATIVE,
                "{}: the peak head displacement moved {change}",
                runs.name
            );
        }
    }
}

/// `coarse_dt_secs` equal to `dt_secs` is the fixed step: one window per
/// step, so the same arithmetic, bit for bit.
#[test]
fn a_coarse_step_of_one_contact_step_is_the_fixed_step() {
    let fixed = run("case-a.ron", Stepping::Fixed, None, None);
    let mut s = scenario("case-a.ron");
    s.coarse_dt_secs = Some(s.dt_secs);
    let mut sim = Simulation::new(resolve(s, "case-a.ron")).expect("controllers");
    let one = sim.run(&mut NullSink, u64::MAX, |_| true);
    let mut one_as_fixed = one.clone();
    one_as_fixed.coarse_dt_secs = None;
    assert_eq!(
        serde_json::to_string(&fixed).unwrap(),
        serde_json::to_string(&one_as_fixed).unwrap()
    );
    assert_eq!(fixed.operator_steps, one.operator_steps);
}

#[test]
fn shipped_scenarios_use_step_control() {
    for entry in std::fs::read_dir(common::contact_helpers::scenario_path("")).unwrap() {
        let path = entry.unwrap().path();
        let s = Scenario::from_path(&path).unwrap();
        assert_eq!(s.coarse_dt_secs, Some(COARSE_SECS), "{}", path.display());
    }
}

/// The pendulum angles at every output frame up to a fall, on El Centro and
/// on K-NET AOM003 at JMA 6.9, facing 0° and 90°, at the fixed step, the
/// fixed step halved and with step control. The fixed step is of first
/// order, so its own error is about twice what halving changes; step control
/// must stay within that of the fixed step.
#[test]
fn before_a_fall_step_control_stays_within_the_fixed_steps_own_error() {
    use common::operator_helpers::{open_floor_scenario, record, simulation, standing};
    use quakesway_sim::operator::Body;
    use quakesway_sim::runner::{Frame, FrameSink};
    use quakesway_sim::scenario::Scaling;

    #[derive(Default)]
    struct Angles(Vec<(f64, [f64; 4])>);
    impl FrameSink for Angles {
        fn frame(&mut self, f: &Frame) {
            if f.on_output_rate {
                let o = &f.operators[0];
                let (s, l) = (o.sagittal, o.frontal);
                self.0
                    .push((f.time_secs, [s.theta1_rad, s.theta2_rad, l.theta1_rad, l.theta2_rad]));
            }
        }
    }
    for (name, files) in RECORDS {
        for heading_deg in [0.0, 90.0] {
            let go = |dt_secs, coarse_dt_secs| {
                let operators = vec![standing("op", [3.0, 5.0], heading_deg, Body::default())];
                let motion = record(files(), Scaling::JmaIntensity(6.9));
                let mut s = open_floor_scenario([10.0, 10.0], operators, motion);
                (s.dt_secs, s.coarse_dt_secs) = (dt_secs, coarse_dt_secs);
                let mut angles = Angles::default();
                let summary = simulation(s).run(&mut angles, u64::MAX, |_| true);
                (angles.0, summary.operators[0].fall_secs.expect("falls at JMA 6.9"))
            };
            let (fixed, fall) = go(Scenario::DEFAULT_DT_SECS, None);
            let (halved, _) = go(0.5 * Scenario::DEFAULT_DT_SECS, None);
            let (controlled, _) = go(Scenario::DEFAULT_DT_SECS, Some(COARSE_SECS));
            let apart = |other: &[(f64, [f64; 4])]| {
                fixed
                    .iter()
                    .zip(other)
                    .take_while(|(a, _)| a.0 < fall)
                    .flat_map(|(a, b)| (0..4).map(move |k| (a.1[k] - b.1[k]).abs()))
                    .fold(0.0_f64, f64::max)
            };
            let (by_halving, by_control) = (apart(&halved), apart(&controlled));
            eprintln!(
                "{name}, facing {heading_deg}°: up to the fall at {fall} s the angles differ from the fixed \
                 step's by at most {by_halving:.2e} rad halved and {by_control:.2e} rad with step control"
            );
            assert!(by_halving > 0.0);
            assert!(
                by_control <= 2.0 * by_halving,
                "{name}, facing {heading_deg}°: step control is {by_control:.2e} rad from the fixed step, \
                 {:.1} times what halving moves it",
                by_control / by_halving
            );
        }
    }
}
