use glam::DVec3;
use rayon::prelude::*;

use super::Simulation;
use crate::contact::{ContactBody, ContactSet, SearchStep};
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
        let (contacts, forces, control) = (&mut self.contacts, &mut self.forces, &mut self.control);
        let (operators, bodies, obstacles) = (&self.operators, &self.bodies, &*self.obstacles);
        let choice = choosing.then(|| {
            let fastest = self.advanced.iter().map(|a| a.fastest_m2_s2);
            WindowChoice::new(bodies, obstacles, fastest, (time_secs, window_secs), walk_trigger_secs)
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
                // Inside a window only the operators at the contact step can touch.
                let participants = (!control.is_window_start(self.step)).then(|| control.participants());
                contacts.step_with(&step(participants), forces, 0.0, search_parallel, |_| ());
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
        let choice = WindowChoice::new(bodies, obstacles, fastest, (time_secs, window_secs), walk_trigger_secs);
        let (contacts, forces, control) = (&mut self.contacts, &mut self.forces, &mut self.control);
        let work = self
            .operators
            .par_chunks_mut(BLOCK)
            .zip(self.advanced.par_chunks_mut(BLOCK))
            .zip(self.next_bodies.par_chunks_mut(BLOCK))
            .zip(control.choices_in_blocks(BLOCK));
        let zero = [DVec3::ZERO; 3];
        let per_block = |block: usize, (((ops, advanced), next), ((fine, part), plan)): FusedBlock<'_>, lists: &_| {
            for (k, op) in ops.iter_mut().enumerate() {
                let i = block * BLOCK + k;
                (fine[k], part[k], plan[k]) = choice.of(lists, i, op);
                match plan[k] {
                    // Nothing is in reach: no contact force, no floor touch.
                    OperatorStep::Coarse | OperatorStep::Alone => {
                        advance.one(i, plan[k], op, &mut advanced[k], &mut next[k], &zero, None)
                    }
                    OperatorStep::Fine | OperatorStep::Skip => {
                        advanced[k].clear();
                        next[k] = bodies[i];
                    }
                }
            }
        };
        let margin_m = choice.list_margin_m();
        let run = || contacts.step_in_blocks(&step, forces, margin_m, work, per_block);
        match &self.pool {
            Some(pool) => pool.install(run),
            None => run(),
        }
        self.control.chosen();
        std::mem::swap(&mut self.bodies, &mut self.next_bodies);
    }
}

/// One block of operators as [`Simulation::choose_and_advance`] hands it
/// out: their states, what they did, their next contact bodies and their
/// choices.
type FusedBlock<'a> = (
    ((&'a mut [SimOperator], &'a mut [Advanced]), &'a mut [ContactBody]),
    ((&'a mut [bool], &'a mut [bool]), &'a mut [OperatorStep]),
);
