//! Newton's third law (issue 3): at every step of Case A (an open floor, so
//! no obstacles and, nobody falling, no floor), the contact forces between
//! the two operators sum to zero — the reported ones and those the
//! equations of motion receive.

mod common;

use common::contact_helpers::resolved;
use glam::DVec3;
use quakesway_sim::contact::ContactKey;
use quakesway_sim::runner::{NullSink, Simulation};

#[test]
fn contact_forces_between_the_two_operators_of_case_a_sum_to_zero_at_every_step() {
    for file in ["case-a.ron", "case-a-paper.ron"] {
        let scenario = resolved(file);
        assert!(scenario.obstacles.is_empty(), "Case A is on an open floor");
        let mut sim = Simulation::new(scenario).unwrap();
        let mut steps_in_contact = 0;
        let mut worst = 0.0_f64;
        let mut largest = 0.0_f64;
        while !sim.is_finished() {
            sim.step(&mut NullSink);
            let f = sim.contact_forces();
            assert_eq!(f.body_n.len(), 2);
            if f.active.is_empty() {
                assert!(f.body_n.iter().flatten().all(|v| *v == DVec3::ZERO));
                assert!(f.applied_n.iter().flatten().all(|v| *v == DVec3::ZERO));
                continue;
            }
            steps_in_contact += 1;
            for c in &f.active {
                assert!(matches!(c.key, ContactKey::Pair(a, b) if a.operator == 0 && b.operator == 1));
            }
            assert!(f.floor_n.iter().flatten().all(|v| *v == DVec3::ZERO));
            for forces in [&f.body_n, &f.applied_n] {
                let sum: DVec3 = forces.iter().flatten().copied().sum();
                let scale: f64 = forces.iter().flatten().map(|v| v.length()).sum();
                largest = largest.max(scale);
                // A contact past the end of its force (overlapping, separating) pushes with zero.
                let relative = if scale == 0.0 {
                    sum.length()
                } else {
                    sum.length() / scale
                };
                worst = worst.max(relative);
                assert!(
                    relative <= 1e-12,
                    "{file} at {} s: forces sum to {sum:?} ({relative})",
                    sim.time_secs()
                );
            }
            // Per operator: what one receives the other gives back.
            let one: DVec3 = f.body_n[0].iter().copied().sum();
            let other: DVec3 = f.body_n[1].iter().copied().sum();
            assert!((one + other).length() <= 1e-12 * one.length().max(other.length()));
        }
        eprintln!(
            "{file}: {steps_in_contact} steps in contact, largest total {largest:.0} N, worst relative imbalance {worst:e}"
        );
        assert!(steps_in_contact > 1000, "{file}: the operators must actually collide");
    }
}
