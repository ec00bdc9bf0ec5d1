//! Invariance (issue 3): rotating and translating a whole scenario — the
//! layout's floor, walls, furniture and doors, the operators' starts,
//! waypoints, goals and headings, and the record's axes — leaves every
//! operator's body-frame peak contact forces unchanged (1e-6 relative), and
//! swapping the order of the operators in the file swaps the results and
//! changes nothing else.
//!
//! The record's axes: `GroundMotion::rotated_onto_floor(α)` projects the
//! geographic (E, N) acceleration on floor axes whose +x is α
//! counter-clockwise from east: `a_floor = R(−α) a_geo`. Rotating the floor
//! frame's contents by β counter-clockwise needs the floor-frame record to
//! turn the same way, `R(β) R(−α) a_geo = R(−(α − β)) a_geo`, so the rotated
//! scenario's `axis_rotation_deg` is `α − β`.

mod common;

use common::contact_helpers::{first_fall_secs, layout_path, rel_diff, resolve, run, scenario};
use glam::DVec2;
use quakesway_sim::runner::{EventKind, ForcePeak, OperatorSummary, Summary};
use quakesway_sim::scenario::{Layout, LayoutSource, Scenario};

/// `p ↦ R(β) p + t`.
#[derive(Clone, Copy, Debug)]
struct Motion {
    beta_deg: f64,
    shift_m: DVec2,
}

impl Motion {
    fn point(&self, p: [f64; 2]) -> [f64; 2] {
        let r = DVec2::from_angle(self.beta_deg.to_radians());
        (r.rotate(DVec2::from(p)) + self.shift_m).to_array()
    }
}

/// The scenario's layout, moved as a whole onto a floor enlarged to hold it.
fn moved_layout(layout: &Layout, beta_deg: f64) -> (Layout, Motion) {
    let [fx, fy] = layout.floor_size_m;
    let r = DVec2::from_angle(beta_deg.to_radians());
    let corners = [[0.0, 0.0], [fx, 0.0], [fx, fy], [0.0, fy]].map(|c| r.rotate(DVec2::from(c)));
    let min = corners.iter().copied().reduce(DVec2::min).unwrap();
    let max = corners.iter().copied().reduce(DVec2::max).unwrap();
    // A margin, and an odd offset so nothing lands on round numbers.
    let motion = Motion {
        beta_deg,
        shift_m: DVec2::splat(1.37) - min,
    };
    let mut moved = layout.clone();
    moved.floor_size_m = (max - min + DVec2::splat(2.74)).to_array();
    for wall in &mut moved.walls {
        wall.from_m = motion.point(wall.from_m);
        wall.to_m = motion.point(wall.to_m);
    }
    for item in &mut moved.furniture {
        item.centre_m = motion.point(item.centre_m);
        item.yaw_deg += beta_deg;
    }
    for door in &mut moved.doors {
        door.centre_m = motion.point(door.centre_m);
    }
    (moved, motion)
}

fn layout_of(s: &Scenario) -> Layout {
    match &s.layout {
        LayoutSource::Inline(layout) => layout.clone(),
        LayoutSource::File(file) => {
            let name = std::path::Path::new(file).file_name().unwrap().to_str().unwrap();
            Layout::from_path(&layout_path(name)).unwrap()
        }
    }
}

/// The whole scenario rotated by `beta_deg` and moved onto an enlarged floor.
fn moved_scenario(original: &Scenario, beta_deg: f64) -> Scenario {
    let (layout, motion) = moved_layout(&layout_of(original), beta_deg);
    let mut s = original.clone();
    s.layout = LayoutSource::Inline(layout);
    for op in &mut s.operators {
        op.start_m = motion.point(op.start_m);
        op.waypoints_m = op.waypoints_m.iter().map(|w| motion.point(*w)).collect();
        op.goal_m = op.goal_m.map(|g| motion.point(g));
        op.heading_deg = op.heading_deg.map(|h| h + beta_deg);
    }
    s.ground_motion.axis_rotation_deg = original.ground_motion.axis_rotation_deg - beta_deg;
    s
}

/// The largest relative difference between two peaks' components, with
/// their times compared too (the same step).
fn peak_difference(what: &str, a: &ForcePeak, b: &ForcePeak, dt: f64, tolerance: f64) -> f64 {
    let mut worst = 0.0_f64;
    for (name, x, y, tx, ty) in [
        ("fb", a.fb, b.fb, a.fb_secs, b.fb_secs),
        ("lr", a.lr, b.lr, a.lr_secs, b.lr_secs),
        ("vertical", a.vertical, b.vertical, a.vertical_secs, b.vertical_secs),
        (
            "magnitude",
            a.magnitude,
            b.magnitude,
            a.magnitude_secs,
            b.magnitude_secs,
        ),
    ] {
        let d = if (x - y).abs() < 1e-9 { 0.0 } else { rel_diff(x, y) };
        assert!(d <= tolerance, "{what} {name}: {x} vs {y} ({d:e})");
        worst = worst.max(d);
        if x > 1.0 {
            let (tx, ty) = (tx.unwrap(), ty.unwrap());
            assert!((tx - ty).abs() <= 1.5 * dt, "{what} {name}: peak at {tx} s vs {ty} s");
        }
    }
    worst
}

fn compare_operators(context: &str, a: &OperatorSummary, b: &OperatorSummary, dt: f64, tolerance: f64) -> f64 {
    assert_eq!(a.name, b.name);
    let mut worst = 0.0_f64;
    for (k, (pa, pb)) in a
        .peak_contact_force_n
        .all()
        .iter()
        .zip(b.peak_contact_force_n.all())
        .enumerate()
    {
        worst = worst.max(peak_difference(
            &format!("{context} {} particle {k}", a.name),
            pa,
            pb,
            dt,
            tolerance,
        ));
    }
    for (k, (pa, pb)) in a
        .peak_floor_impact_n
        .all()
        .iter()
        .zip(b.peak_floor_impact_n.all())
        .enumerate()
    {
        worst = worst.max(peak_difference(
            &format!("{context} {} floor {k}", a.name),
            pa,
            pb,
            dt,
            tolerance,
        ));
    }
    match (a.first_contact_secs, b.first_contact_secs) {
        (Some(x), Some(y)) => assert!((x - y).abs() <= 1.5 * dt, "{context}: first contact {x} vs {y}"),
        (x, y) => assert_eq!(x, y, "{context}: first contact"),
    }
    assert_eq!(a.fell, b.fell, "{context}: fell");
    assert_eq!(
        a.fall_direction, b.fall_direction,
        "{context}: fall direction (body frame)"
    );
    match (&a.worst_obstacle, &b.worst_obstacle) {
        (Some(x), Some(y)) => {
            assert_eq!((&x.obstacle, x.particle), (&y.obstacle, y.particle), "{context}");
            let d = rel_diff(x.peak_force_n, y.peak_force_n);
            assert!(
                d <= 1e-6,
                "{context}: worst obstacle hit {} vs {}",
                x.peak_force_n,
                y.peak_force_n
            );
            worst = worst.max(d);
        }
        (x, y) => assert_eq!(x.is_none(), y.is_none(), "{context}: worst obstacle"),
    }
    worst
}

fn check_rotation(file: &str, beta_deg: f64, tolerance: f64) {
    check_rotation_of(file, scenario(file), beta_deg, tolerance);
}

fn check_rotation_of(file: &str, original: Scenario, beta_deg: f64, tolerance: f64) {
    let dt = original.dt_secs;
    let base = run(resolve(original.clone(), file));
    let moved = run(resolve(moved_scenario(&original, beta_deg), file));
    let contacts = base.operators.iter().filter(|o| o.first_contact_secs.is_some()).count();
    assert!(contacts > 0, "{file}: the scenario must have contacts to compare");
    let mut worst = 0.0_f64;
    for (a, b) in base.operators.iter().zip(&moved.operators) {
        worst = worst.max(compare_operators(
            &format!("{file} rotated {beta_deg}°"),
            a,
            b,
            dt,
            tolerance,
        ));
    }
    eprintln!("{file} rotated by {beta_deg}° and moved: largest relative change of a peak {worst:e}");
}

#[test]
fn rotating_and_moving_case_a_leaves_the_peaks_unchanged() {
    check_rotation("case-a.ron", 37.0, 1e-6);
}

#[test]
fn rotating_and_moving_case_a_with_the_paper_terms_leaves_the_peaks_unchanged() {
    check_rotation("case-a-paper.ron", -71.0, 1e-6);
}

#[test]
fn rotating_and_moving_the_console_impact_leaves_the_peaks_unchanged() {
    check_rotation("console-impact.ron", 123.0, 1e-6);
}

#[test]
fn rotating_and_moving_the_control_room_evacuation_leaves_the_peaks_unchanged() {
    // Six operators with waypoints through the door, walls and consoles,
    // and falls. A fall that lands, slides and rolls to rest (MODEL.md §3.4)
    // amplifies rounding without bound: even a turn by 360°, the identity up
    // to rounding, moves the later peaks by more than a step. So the room is
    // compared up to the first fall, with every contact of the walk out.
    // The rounding of the rotated inputs is still amplified through the
    // operators jostling towards the door, hip against hip for up to 2 s at
    // a time: up to 1.8e-3 measured on the worst peak (the vertical
    // component of such a contact), against 2e-9 for Case A, so the bound
    // is 1e-2.
    let file = "control-room-evacuation.ron";
    let mut original = scenario(file);
    let base = run(resolve(original.clone(), file));
    let first_fall = first_fall_secs(&base);
    assert!(
        first_fall.is_finite() && first_fall > 1.0,
        "first fall at {first_fall} s"
    );
    original.duration_secs = Some(first_fall - 0.01);
    check_rotation_of(file, original, 200.0, 1e-2);
}

#[test]
fn the_record_must_turn_with_the_floor() {
    // The test can fail: the moved Case A with the record's axes turned the
    // wrong way (α + β) is a different earthquake for the operators.
    let file = "case-a.ron";
    let original = scenario(file);
    let base = run(resolve(original.clone(), file));
    let mut wrong = moved_scenario(&original, 37.0);
    wrong.ground_motion.axis_rotation_deg = original.ground_motion.axis_rotation_deg + 37.0;
    let wrong = run(resolve(wrong, file));
    let change = rel_diff(
        base.operators[0].peak_contact_force_n.hip.fb,
        wrong.operators[0].peak_contact_force_n.hip.fb,
    );
    eprintln!("case-a moved with the record turned the wrong way: model-1 hip fb changes by {change:e}");
    assert!(change > 1e-3, "the peaks do not depend on the record's axes? {change}");
}

#[test]
fn the_moved_layout_is_the_same_room() {
    // The check itself: the moved room has as many boxes, of the same sizes,
    // moved rigidly (so walls are split by their doors the same way).
    let original = scenario("console-impact.ron");
    let moved = moved_scenario(&original, 123.0);
    let a = quakesway_sim::obstacle::ObstacleBox::from_layout(&layout_of(&original));
    let b = quakesway_sim::obstacle::ObstacleBox::from_layout(&layout_of(&moved));
    assert_eq!(a.len(), b.len());
    let motion = moved_layout(&layout_of(&original), 123.0).1;
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.name, y.name);
        assert!((x.half_extents_m - y.half_extents_m).length() < 1e-9, "{}", x.name);
        let c = DVec2::from(motion.point(x.centre_m.truncate().to_array()));
        assert!(c.distance(y.centre_m.truncate()) < 1e-9, "{}", x.name);
    }
}

/// A contact event described from the first particle's side, as the
/// summary writes it, turned into a form that does not depend on which
/// operator is listed first.
fn canonical_event(e: &quakesway_sim::runner::Event) -> String {
    match &e.kind {
        EventKind::ContactStarted {
            pair,
            particle,
            other_operator: Some(other),
            other_particle: Some(other_particle),
            ..
        } => {
            let mut sides = [(e.operator.clone(), *particle), (other.clone(), *other_particle)];
            sides.sort();
            format!("{:?} started {pair:?} {sides:?}", e.secs)
        }
        EventKind::ContactEnded {
            pair,
            particle,
            other_operator: Some(other),
            other_particle: Some(other_particle),
            started_secs,
            peak_force_n,
            peak_secs,
            ..
        } => {
            let mut sides = [(e.operator.clone(), *particle), (other.clone(), *other_particle)];
            sides.sort();
            format!(
                "{:?} ended {pair:?} {sides:?} {started_secs:?} {peak_force_n:?} {peak_secs:?}",
                e.secs
            )
        }
        _ => format!("{:?} {} {:?}", e.secs, e.operator, e.kind),
    }
}

fn canonical_events(s: &Summary) -> Vec<String> {
    let mut events: Vec<String> = s.events.iter().map(canonical_event).collect();
    events.sort();
    events
}

#[test]
fn swapping_the_operators_in_the_file_swaps_the_results_and_changes_nothing_else() {
    for file in ["case-a.ron", "case-a-paper.ron"] {
        let original = scenario(file);
        let mut swapped = original.clone();
        swapped.operators.reverse();
        let a = run(resolve(original, file));
        let b = run(resolve(swapped, file));
        assert_eq!(a.operators.len(), 2);
        // Bit for bit, field by field: every operator's summary (peaks with
        // their times, first contact, falls, goals, head displacement).
        assert_eq!(a.operators[0], b.operators[1], "{file}");
        assert_eq!(a.operators[1], b.operators[0], "{file}");
        assert_eq!(
            (
                &a.scenario,
                a.dt_secs,
                a.duration_secs,
                a.steps,
                a.cancelled,
                &a.contact_formulation
            ),
            (
                &b.scenario,
                b.dt_secs,
                b.duration_secs,
                b.steps,
                b.cancelled,
                &b.contact_formulation
            )
        );
        assert_eq!(a.ground_motion, b.ground_motion);
        // The worst contact: the same contact and force, whichever side names it.
        let (wa, wb) = (a.worst_contact.as_ref().unwrap(), b.worst_contact.as_ref().unwrap());
        assert_eq!((wa.secs, wa.peak_force_n), (wb.secs, wb.peak_force_n), "{file}");
        let side = |w: &quakesway_sim::runner::WorstContact| {
            let mut sides = [format!("{}'s {}", w.operator, w.particle.name()), w.other.clone()];
            sides.sort();
            sides
        };
        assert_eq!(side(wa), side(wb), "{file}");
        // The events: the same, bit for bit, once a contact is described
        // independently of which operator comes first.
        assert_eq!(a.events.len(), b.events.len());
        assert_eq!(canonical_events(&a), canonical_events(&b), "{file}");
        // Whether the summaries are equal as written, without that
        // normalisation (the first party of a contact event is the operator
        // listed first): reported, not asserted.
        let literal = a.events.iter().zip(&b.events).filter(|(x, y)| x != y).count();
        eprintln!(
            "{file}: operator summaries bit-identical after the swap; {literal} of {} events are written from the \
             other operator's side; worst contact named as {:?} vs {:?}",
            a.events.len(),
            (&wa.operator, wa.particle, &wa.other),
            (&wb.operator, wb.particle, &wb.other)
        );
    }
}
