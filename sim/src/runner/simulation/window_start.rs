use glam::DVec3;
use rayon::prelude::*;

use super::Simulation;
use crate::contact::{ContactBody, ContactSet, NeighbourLists, SearchStep};
use crate::runner::SimOperator;
use crate::runner::advanced::Advanced;
use crate::runner::operator_advance::OperatorAdvance;
use crate::runner::operator_step::OperatorStep;
use crate::runner::sim_operator::StepContext;
use crate::runner::window_choice::WindowChoice;

/// The contact search of a step and, at a window start, the choice of each
/// operator's step (docs/step-control.md).
impl Simulation {
    /// The contact search of this step, and at a window start the choice
    /// of each operator's step beside it (docs/step-control.md); `parallel`
    /// at a window start, `search_parallel` inside a window.
    pub(super) fn search(
        &mut self,
        choosing: bool,
        parallel: bool,
        search_parallel: bool,
        time_secs: f64,
        window_secs: f64,
    ) {
        let dt = self.scenario.scenario.dt_secs;
        let walk_trigger_secs = self.scenario.walk_trigger_secs;
        let apart = self.control.takes_apart();
        let finished = self.is_finished();
        let (contacts, forces, control) = (&mut self.contacts, &mut self.forces, &mut self.control);
        let (operators, bodies, obstacles) = (&self.operators, &self.bodies, &*self.obstacles);
        // The bodies all move after this search: what the last fused pass
        // knew of their moves no longer holds.
        if choosing {
            self.listed_moved = None;
        }
        let choice = choosing.then(|| {
            let fastest = self.advanced.iter().map(|a| a.fastest_m2_s2);
            let window = (time_secs, window_secs);
            WindowChoice::new(bodies, obstacles, fastest, window, walk_trigger_secs, apart)
        });
        let mut search = || {
            let step = |participants| SearchStep {
                bodies,
                participants,
                obstacles,
                time_secs,
                dt_secs: dt,
            };
            if let Some(choice) = &choice {
                // The steps are chosen beside the contact search, from lists
                // that cover every particle's reach through the window.
                let margin_m = choice.list_margin_m();
                contacts.step_with(&step(None), forces, margin_m, parallel, |lists| {
                    control.choose(operators, choice, lists, parallel);
                });
            } else {
                // Inside a window only the operators at the contact step can
                // touch, and bodies at rest; when there are none, nothing can.
                // A run that ends inside a window ends the windows of those
                // apart from everyone there: they are searched with everyone.
                let with_everyone = control.is_window_start(self.step) || (finished && !control.apart().is_empty());
                let participants = (!with_everyone).then(|| control.participants());
                if participants.is_some() && control.fine_count() == 0 && self.at_rest == 0 {
                    contacts.step_without_anyone(bodies.len(), (time_secs, dt), forces);
                } else {
                    contacts.step_with(&step(participants), forces, 0.0, search_parallel, |_| ());
                }
            }
        };
        match &self.pool {
            // `search_parallel` only ever narrows `parallel`.
            Some(pool) if parallel => pool.install(search),
            _ => search(),
        }
    }

    /// A window start's search and choice, with the operators that take the
    /// window in one go (coarse or alone) advanced in the same pass over the
    /// pool, block by block, as [`OperatorAdvance::new`] has it: into
    /// `next_bodies`, as the search reads `bodies`.
    pub(super) fn choose_and_advance(
        &mut self,
        fine_ctx: &StepContext,
        coarse_ctx: &StepContext,
        window_steps: u64,
        fine_keeps_fastest: bool,
        window_secs: f64,
    ) {
        const BLOCK: usize = ContactSet::BLOCK_OPERATORS;
        let time_secs = fine_ctx.time_secs;
        let advance = &OperatorAdvance::new(
            fine_ctx,
            coarse_ctx,
            &self.scenario.ground_motion,
            &self.head_start_m,
            self.step,
            window_steps,
            fine_keeps_fastest,
            None,
        );
        let step = SearchStep {
            bodies: &self.bodies,
            participants: None,
            obstacles: &self.obstacles,
            time_secs,
            dt_secs: self.scenario.scenario.dt_secs,
        };
        let (bodies, obstacles) = (&self.bodies, &*self.obstacles);
        let fastest = self.advanced.iter().map(|a| a.fastest_m2_s2);
        let walk_trigger_secs = self.scenario.walk_trigger_secs;
        let window = (time_secs, window_secs);
        let choice = WindowChoice::new(
            bodies,
            obstacles,
            fastest,
            window,
            walk_trigger_secs,
            self.control.takes_apart(),
        );
        let moved_m2 = self.listed_moved_m2();
        let (contacts, forces, control) = (&mut self.contacts, &mut self.forces, &mut self.control);
        self.block_moved_m2.resize(self.operators.len().div_ceil(BLOCK), 0.0);
        let work = self
            .operators
            .par_chunks_mut(BLOCK)
            .zip(self.advanced.par_chunks_mut(BLOCK))
            .zip(self.next_bodies.par_chunks_mut(BLOCK))
            .zip(control.choices_in_blocks(BLOCK))
            .zip(self.block_moved_m2.par_iter_mut());
        let zero = [DVec3::ZERO; 3];
        let per_block = |block: usize, (block_work, moved_m2): (FusedBlock<'_>, &mut f64), lists: &NeighbourLists| {
            let (((ops, advanced), next), ((fine, part), plan)) = block_work;
            *moved_m2 = 0.0;
            for (k, op) in ops.iter_mut().enumerate() {
                let i = block * BLOCK + k;
                (fine[k], part[k], plan[k]) = choice.of(lists, i, op);
                match plan[k] {
                    // Nothing is in reach: no contact force, no floor touch.
                    OperatorStep::Coarse | OperatorStep::Alone => {
                        advance.one(i, plan[k], op, &mut advanced[k], &mut next[k], &zero, None)
                    }
                    OperatorStep::Fine | OperatorStep::Apart | OperatorStep::Skip => {
                        advanced[k].clear();
                        next[k] = bodies[i];
                    }
                }
                // Those at the contact step move on after this pass, and are
                // measured at the next window start instead.
                if !matches!(plan[k], OperatorStep::Fine | OperatorStep::Apart) {
                    *moved_m2 = moved_m2.max(lists.moved_m2(i, &next[k]));
                }
            }
        };
        let margin_m = choice.list_margin_m();
        let run = || contacts.step_in_blocks(&step, forces, margin_m, moved_m2, work, per_block);
        match &self.pool {
            Some(pool) => pool.install(run),
            None => run(),
        }
        self.control.chosen();
        std::mem::swap(&mut self.bodies, &mut self.next_bodies);
        let moved_m2 = self.block_moved_m2.iter().copied().fold(0.0, f64::max);
        self.listed_moved = Some((self.contacts.lists().generation(), moved_m2));
    }
}

impl Simulation {
    /// The farthest any particle has moved since the neighbour lists were
    /// made, squared, m², when the last window start's fused pass left
    /// enough to know it without a pass over every particle: since then
    /// only those at the contact step have moved, apart from everyone or
    /// not (the pass left the others' bodies as they are now), and the
    /// lists have not been made again.
    fn listed_moved_m2(&self) -> Option<f64> {
        let (generation, moved_m2) = self.listed_moved?;
        let lists = self.contacts.lists();
        if generation != lists.generation() || !lists.are_of(&self.bodies) {
            return None;
        }
        let plan = self.control.plan();
        let fine = (0..self.bodies.len()).filter(|&i| plan[i] == OperatorStep::Fine);
        let moved = fine.chain(self.control.apart().iter().map(|&i| i as usize));
        Some(
            moved
                .map(|i| lists.moved_m2(i, &self.bodies[i]))
                .fold(moved_m2, f64::max),
        )
    }
}

/// One block of operators as [`Simulation::choose_and_advance`] hands it
/// out: their states, what they did, their next contact bodies and their
/// choices.
type FusedBlock<'a> = (
    ((&'a mut [SimOperator], &'a mut [Advanced]), &'a mut [ContactBody]),
    ((&'a mut [bool], &'a mut [bool]), &'a mut [OperatorStep]),
);

#[cfg(test)]
pub(super) mod tests {
    use std::path::Path;
    use std::sync::Arc;

    use super::Simulation;
    use crate::runner::NullSink;
    use crate::runner::step_control::StepControl;
    use crate::scenario::{ResolvedScenario, Scenario, bench_workloads};

    /// The bench crowd of 1000 for `steps` contact steps under step control,
    /// on `threads` threads, taking windows apart from everyone if `takes_apart`.
    fn crowd_of_1000(steps: u64, threads: usize, takes_apart: bool) -> Simulation {
        simulation_of(bench_workloads::crowd(1000, steps), threads, takes_apart)
    }

    /// `scenario` under step control on `threads` threads, taking windows
    /// apart from everyone if `takes_apart`, whatever its size.
    pub(in crate::runner::simulation) fn simulation_of(
        mut scenario: Scenario,
        threads: usize,
        takes_apart: bool,
    ) -> Simulation {
        scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
        let scenario = ResolvedScenario::resolve(scenario, Path::new("test.ron")).expect("the scenario resolves");
        let mut sim = Simulation::new(Arc::new(scenario)).expect("the controllers solve");
        let steps_per_coarse = sim.control.steps_per_coarse();
        sim.control = StepControl::new(sim.operators.len(), steps_per_coarse, takes_apart);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build();
        sim.set_thread_pool(Arc::new(pool.expect("a pool")));
        sim
    }

    /// Every body's particle positions and velocities, as bits.
    pub(in crate::runner::simulation) fn body_bits(sim: &Simulation) -> Vec<u64> {
        let body = |b: &crate::contact::ContactBody| [b.position_m, b.velocity_m_s];
        let values = sim.bodies.iter().flat_map(body).flatten().flat_map(|v| v.to_array());
        values.map(f64::to_bits).collect()
    }

    /// What a window start's fused pass is told of the particles' moves is
    /// what a pass over every particle finds, to the bit, whenever it is
    /// told at all: a hint too small would leave stale lists in use, and
    /// contacts missed on two threads that one thread finds.
    #[test]
    fn the_moves_known_from_the_last_pass_are_the_moves_measured() {
        let mut scenario = bench_workloads::crowd(144, 30_000);
        scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
        let scenario = ResolvedScenario::resolve(scenario, Path::new("crowd.ron")).expect("the crowd resolves");
        let mut sim = Simulation::new(Arc::new(scenario)).expect("the controllers solve");
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("a pool");
        sim.set_thread_pool(Arc::new(pool));
        let (mut known, mut window_starts) = (0, 0);
        while !sim.is_finished() {
            if sim.control.is_window_start(sim.step) {
                window_starts += 1;
                if let Some(hint_m2) = sim.listed_moved_m2() {
                    let lists = sim.contacts.lists();
                    let bodies = sim.bodies.iter().enumerate();
                    let measured_m2 = bodies.map(|(i, b)| lists.moved_m2(i, b)).fold(0.0, f64::max);
                    assert_eq!(hint_m2.to_bits(), measured_m2.to_bits(), "at step {}", sim.step);
                    known += 1;
                }
            }
            sim.step(&mut NullSink);
        }
        eprintln!("the moves were known at {known} of {window_starts} window starts");
        assert!(2 * known > window_starts, "the fused pass hardly ran");
    }

    /// Inside a window, the operators at the contact step are searched and
    /// advanced in blocks with as many of them each (`fine_blocks`): on two
    /// threads every body is as on one, to the bit, after every step. The
    /// crowd's operators by the desks take the contact step with the others
    /// here, not apart from everyone, as they would by default.
    #[test]
    fn steps_inside_a_window_in_blocks_are_those_of_one_thread() {
        let (mut one, mut two) = (crowd_of_1000(30_000, 1, false), crowd_of_1000(30_000, 2, false));
        let mut in_blocks = 0;
        while !one.is_finished() {
            if !two.control.is_window_start(two.step) && two.control.fine_blocks().starts().len() > 2 {
                in_blocks += 1;
            }
            one.step(&mut NullSink);
            two.step(&mut NullSink);
            assert_eq!(one.step, two.step);
            assert!(
                body_bits(&one) == body_bits(&two),
                "the bodies differ after step {}",
                one.step
            );
        }
        eprintln!("{in_blocks} steps inside windows in blocks");
        assert!(in_blocks > 0, "no step inside a window was taken in blocks");
    }

    /// In the bench crowd's last windows, some 150 operators lean on its
    /// desks and no other body can reach them: each takes its window apart
    /// from everyone, with its own contacts. Every body at every window
    /// start, and the summary of a run that ends inside a window, are those
    /// of the same crowd in which they take the contact step with the
    /// others, to the bit.
    #[test]
    fn operators_apart_give_the_numbers_of_the_contact_step_with_the_others() {
        // 3.0025 s: the run ends inside a window, half of it.
        let (mut apart, mut together) = (crowd_of_1000(30_025, 2, true), crowd_of_1000(30_025, 2, false));
        let to_next_window = |sim: &mut Simulation| {
            sim.step(&mut NullSink);
            while !sim.is_finished() && !sim.control.is_window_start(sim.step) {
                sim.step(&mut NullSink);
            }
        };
        let mut windows_apart = 0;
        while !apart.is_finished() {
            to_next_window(&mut apart);
            to_next_window(&mut together);
            assert_eq!(apart.step, together.step);
            assert!(together.control.apart().is_empty());
            windows_apart += usize::from(apart.control.apart().len() >= 100);
            assert!(
                body_bits(&apart) == body_bits(&together),
                "the bodies differ at step {}",
                apart.step
            );
        }
        // The run's end: its final state's contacts, and those still open.
        let json = |sim: &mut Simulation| {
            let summary = sim.run(&mut NullSink, u64::MAX, |_| true);
            let last = format!("{:?}", sim.contact_forces().active);
            serde_json::to_string(&summary).expect("a summary") + &last
        };
        assert!(
            json(&mut apart) == json(&mut together),
            "the summaries or the last contacts differ"
        );
        eprintln!("{windows_apart} windows with 100 or more operators apart");
        assert!(windows_apart > 0, "nobody took a window apart");
    }
}
