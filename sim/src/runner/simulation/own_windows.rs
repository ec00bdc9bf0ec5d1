use super::Simulation;
use crate::runner::operator_step::OperatorStep;

/// The contacts of the operators that take their windows apart from
/// everyone (docs/step-control.md): lent to them at a window start, joined
/// to everyone else's at each step inside the window, and given back.
impl Simulation {
    /// At a window start, after its search: those apart from everyone
    /// resolve their own contacts through the window, from the histories as
    /// the search left them.
    pub(super) fn lend_own_contacts(&mut self) {
        if self.control.apart().is_empty() {
            return;
        }
        let plan = self.control.plan();
        let apart = |i: usize| plan[i] == OperatorStep::Apart;
        self.contacts
            .lend_records(&mut self.advanced, apart, |a| a.own.get_or_insert_default());
    }

    /// Inside a window, after its search: the contacts of those apart at
    /// this step, found as they took the window, join everyone else's for
    /// the sinks and the observers, in key order.
    pub(super) fn splice_own_contacts(&mut self) {
        if self.control.apart().is_empty() {
            return;
        }
        self.apart_forward.resize(self.operators.len(), None);
        for &i in self.control.apart() {
            if let Some(own) = &mut self.advanced[i as usize].own {
                self.apart_forward[i as usize] = own.splice_into(i as usize, self.step, &mut self.forces);
            }
        }
        self.forces.sort();
    }

    /// At a window start, before its search, and at the end of a run: the
    /// last window's operators apart are back in step with everyone, and
    /// their contacts' histories go back to the set.
    pub(super) fn take_back_own_contacts(&mut self) {
        for &i in self.control.apart() {
            if let Some(own) = &mut self.advanced[i as usize].own {
                self.contacts.take_back(own);
            }
            // In step with everyone again: its state is the step's.
            if let Some(forward) = self.apart_forward.get_mut(i as usize) {
                *forward = None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Simulation;
    use crate::operator::{OperatorMode, PlaneState};
    use crate::runner::NullSink;
    use crate::runner::simulation::window_start::tests::{body_bits, simulation_of};
    use crate::scenario::{Furniture, FurnitureKind, LayoutSource, bench_workloads};

    /// 64 operators 2 m apart, each facing a cabinet 2 mm ahead of its hip
    /// and set off at once towards a goal ahead and to the left: each turns
    /// left at 20°/s (its 76° turn takes longer than the run) as its hip
    /// brushes the cabinet. Taking windows apart from everyone if `takes_apart`.
    fn turning_beside_cabinets(takes_apart: bool) -> Simulation {
        let mut scenario = bench_workloads::standing(64, 20_000);
        scenario.walk_threshold_gal = 1.0;
        let LayoutSource::Inline(layout) = &mut scenario.layout else {
            unreachable!("the bench's layouts are inline");
        };
        for (k, op) in scenario.operators.iter_mut().enumerate() {
            let [x, y] = op.start_m;
            let hip_radius_m = op.body.hip_radius_m;
            layout.furniture.push(Furniture {
                name: format!("cabinet-{k}"),
                kind: FurnitureKind::Cabinet,
                centre_m: [x + hip_radius_m + 0.002 + 0.2, y],
                size_m: [0.4, 1.0, 2.0],
                yaw_deg: 0.0,
            });
            op.heading_deg = Some(0.0);
            op.goal_m = Some([x + 0.2, y + 0.8]);
            op.walking_speed_m_s = 0.4;
            op.body.max_turn_rate_deg_per_s = 20.0;
        }
        simulation_of(scenario, 2, takes_apart)
    }

    /// An operator apart from everyone that turns through its window has
    /// moved on to the window's end, heading and all, by the steps its
    /// contacts are spliced into: the peaks in its body frame are those of
    /// its heading at each step, as when it takes the contact step with
    /// the others, to the bit.
    #[test]
    fn operators_apart_who_turn_give_the_peaks_of_the_contact_step_with_the_others() {
        let (mut apart, mut together) = (turning_beside_cabinets(true), turning_beside_cabinets(false));
        let mut turning_apart = 0;
        while !apart.is_finished() {
            let window_start = apart.control.is_window_start(apart.step);
            let headings: Vec<u64> = apart.operators.iter().map(|o| o.state.heading_rad.to_bits()).collect();
            apart.step(&mut NullSink);
            together.step(&mut NullSink);
            if window_start {
                let turned = |&i: &u32| apart.operators[i as usize].state.heading_rad.to_bits() != headings[i as usize];
                turning_apart += apart.control.apart().iter().filter(|i| turned(i)).count();
            }
        }
        let (apart, together) = (
            apart.run(&mut NullSink, u64::MAX, |_| true),
            together.run(&mut NullSink, u64::MAX, |_| true),
        );
        let touched = apart
            .operators
            .iter()
            .filter(|op| op.peak_contact_force_n.hip.magnitude > 0.0);
        eprintln!(
            "{turning_apart} windows apart with a turn; {} of 64 touched their cabinet",
            touched.count()
        );
        assert!(turning_apart > 0, "nobody turned in a window apart");
        assert!(
            apart
                .operators
                .iter()
                .all(|op| op.peak_contact_force_n.hip.magnitude > 0.0),
            "someone never touched its cabinet"
        );
        let json = |summary| serde_json::to_string(&summary).expect("a summary");
        assert!(json(apart) == json(together), "the summaries differ");
    }

    /// 64 operators 2 m apart through the strong shaking, each pushed at
    /// the start to fall its own way, every other one beside a cabinet to
    /// fall against. Taking windows apart from everyone if `takes_apart`.
    fn pushed_to_fall(takes_apart: bool) -> Simulation {
        let mut scenario = bench_workloads::standing(64, 40_000);
        let LayoutSource::Inline(layout) = &mut scenario.layout else {
            unreachable!("the bench's layouts are inline");
        };
        for (k, op) in scenario.operators.iter().enumerate().filter(|(k, _)| k % 2 == 0) {
            let [x, y] = op.start_m;
            layout.furniture.push(Furniture {
                name: format!("cabinet-{k}"),
                kind: FurnitureKind::Cabinet,
                centre_m: [x + 0.5 + 0.2, y],
                size_m: [0.4, 1.0, 2.0],
                yaw_deg: 0.0,
            });
        }
        let mut sim = simulation_of(scenario, 2, takes_apart);
        for i in 0..64 {
            let op = sim.operator_mut(i).expect("an operator");
            let mut state = op.state.clone();
            let angle = i as f64 * 0.7;
            let push = |rate_rad_s: f64| PlaneState {
                theta1_rate_rad_s: rate_rad_s,
                theta2_rate_rad_s: rate_rad_s,
                ..PlaneState::default()
            };
            let strength_rad_s = 1.0 + 0.4 * (i % 3) as f64;
            state.sagittal = push(strength_rad_s * angle.cos());
            state.frontal = push(strength_rad_s * angle.sin());
            op.set_state(state);
        }
        sim
    }

    /// Operators that fall apart from everyone, land on the floor or
    /// against a cabinet and come to rest in their windows give the
    /// numbers of the same falls at the contact step with the others: every
    /// body at every window start, and the summary, to the bit.
    #[test]
    fn operators_apart_who_fall_give_the_numbers_of_the_contact_step_with_the_others() {
        let (mut apart, mut together) = (pushed_to_fall(true), pushed_to_fall(false));
        let mut falling_apart = 0;
        while !apart.is_finished() {
            // A window: its start, then the steps inside it.
            for sim in [&mut apart, &mut together] {
                sim.step(&mut NullSink);
                while !sim.is_finished() && !sim.control.is_window_start(sim.step) {
                    sim.step(&mut NullSink);
                }
            }
            let falling = |&i: &u32| apart.operators[i as usize].state.mode != OperatorMode::Standing;
            falling_apart += apart.control.apart().iter().filter(|i| falling(i)).count();
            assert_eq!(apart.step, together.step);
            assert!(
                body_bits(&apart) == body_bits(&together),
                "the bodies differ at step {}",
                apart.step
            );
        }
        let (apart, together) = (
            apart.run(&mut NullSink, u64::MAX, |_| true),
            together.run(&mut NullSink, u64::MAX, |_| true),
        );
        let fell = apart.operators.iter().filter(|op| op.fell).count();
        let against = apart.operators.iter().filter(|op| op.worst_obstacle.is_some()).count();
        eprintln!("{falling_apart} windows apart falling or down; {fell} of 64 fell, {against} against a cabinet");
        let json = |summary| serde_json::to_string(&summary).expect("a summary");
        assert!(json(apart) == json(together), "the summaries differ");
    }
}
