use rayon::prelude::*;

use super::SimOperator;
use super::operator_step::OperatorStep;
use super::window_choice::WindowChoice;
use crate::contact::{ContactBody, NeighbourLists, Posture};
use crate::parallel::BalancedBlocks;

/// Step control (docs/step-control.md): time is cut into windows of one
/// coarse step. At the start of each window, an operator that could touch
/// anything before it ends, or that is near a fall, its walking start or its
/// goal, or falling, takes the contact step through the window; every other
/// operator takes the whole window in one step.
///
/// The choice is made from the state alone, operator by operator and in a
/// fixed order, so it is the same on any thread count.
#[derive(Clone, Debug)]
pub(crate) struct StepControl {
    steps_per_coarse: u64,
    fine: Vec<bool>,
    participants: Vec<bool>,
    plan: Vec<OperatorStep>,
    fine_count: usize,
    /// Whether an operator no other body can reach may take its window
    /// apart from everyone (docs/step-control.md).
    takes_apart: bool,
    /// The operators that take this window apart from everyone, in order.
    apart: Vec<u32>,
    /// The operators cut into blocks with as many at the contact step each.
    fine_blocks: BalancedBlocks,
    /// And with as many apart from everyone each.
    apart_blocks: BalancedBlocks,
}

impl StepControl {
    /// Operators apart from everyone per block, at least, at the window
    /// start that advances them: each takes a whole window of contact
    /// steps, some 20 µs in the bench crowd, so a few are worth a hand-over,
    /// and smaller blocks even out what their contacts cost.
    const LEAST_APART_PER_BLOCK: usize = 4;
    /// A particle's speed may grow by this factor within a coarse step.
    pub(crate) const SPEED_SAFETY: f64 = 2.0;
    /// Bound on a particle's acceleration over a coarse step without contact,
    /// m/s²: gravity on a falling trunk and 2 g of floor motion stay below it.
    pub(crate) const ACCELERATION_BOUND_M_S2: f64 = 100.0;
    /// Added to every reach, m, and to the distance from the goal.
    pub(crate) const DISTANCE_MARGIN_M: f64 = 1e-3;
    /// Added to every angle's reach towards the fall angle, rad.
    pub(crate) const ANGLE_MARGIN_RAD: f64 = 1e-3;
    /// A body leaning past this fraction of the fall angle (MODEL.md §3.4;
    /// 8.75° of the default 35°) takes the contact step: where a fall ends,
    /// and how hard, hangs on the state it starts from. Chosen with
    /// sim/tests/step_control_accuracy.rs while the coarse step was being
    /// built, when from a quarter of the fall angle on, a hip on El Centro at
    /// JMA 6.4 landed within 0.13 % of the fixed step, and from half of it on
    /// 17 % softer. In the final scheme the fraction matters less: 0.15, 0.25,
    /// 0.35 and 0.5 give that landing 1.1, 2.1, 2.1 and 2.0 % (one of the
    /// test's known exceptions).
    pub(crate) const FALL_WATCH_FRACTION: f64 = 0.25;
    /// A body whose balance control is past this fraction of its force or
    /// torque limit (MODEL.md §3.1) takes the contact step: a clamp is a kink
    /// that a coarse step steps over.
    pub(crate) const SATURATION_WATCH_FRACTION: f64 = 0.9;

    /// Step control for `operators` operators, with `steps_per_coarse`
    /// contact steps per coarse step (1: the fixed step), in which an
    /// operator no other body can reach takes its window apart from
    /// everyone if `takes_apart`.
    pub(crate) fn new(operators: usize, steps_per_coarse: u64, takes_apart: bool) -> Self {
        Self {
            steps_per_coarse: steps_per_coarse.max(1),
            fine: vec![true; operators],
            participants: vec![true; operators],
            plan: vec![OperatorStep::Fine; operators],
            fine_count: operators,
            takes_apart,
            apart: Vec::new(),
            fine_blocks: BalancedBlocks::of(std::iter::repeat_n(true, operators)),
            apart_blocks: BalancedBlocks::of(std::iter::repeat_n(true, operators)),
        }
    }

    /// Contact steps per coarse step.
    pub(crate) fn steps_per_coarse(&self) -> u64 {
        self.steps_per_coarse
    }

    /// Whether this is MODEL.md §6's fixed step: every operator, every step.
    pub(crate) fn is_fixed(&self) -> bool {
        self.steps_per_coarse == 1
    }

    /// Whether `step` starts a window.
    pub(crate) fn is_window_start(&self, step: u64) -> bool {
        step.is_multiple_of(self.steps_per_coarse)
    }

    /// The operators whose contacts are looked for inside a window: those at
    /// the contact step, and bodies at rest, which others may run into.
    pub(crate) fn participants(&self) -> &[bool] {
        &self.participants
    }

    /// How each operator advances in this call.
    pub(crate) fn plan(&self) -> &[OperatorStep] {
        &self.plan
    }

    /// How many operators take the contact step in this window with the
    /// others, step by step.
    pub(crate) fn fine_count(&self) -> usize {
        self.fine_count
    }

    /// How far particle `k` of `body` may move in a window of `window_secs`
    /// without contact, m: a body at rest does not move.
    pub(crate) fn reach_m(body: &ContactBody, k: usize, window_secs: f64) -> f64 {
        if body.posture == Posture::Down {
            return 0.0;
        }
        Self::reach_at_speed_m(body.velocity_m_s[k].length(), window_secs)
    }

    fn reach_at_speed_m(speed_m_s: f64, h: f64) -> f64 {
        Self::SPEED_SAFETY * speed_m_s * h + 0.5 * Self::ACCELERATION_BOUND_M_S2 * h * h + Self::DISTANCE_MARGIN_M
    }

    /// The square of the speed of `body`'s fastest particle, m²/s², if it
    /// moves at all: what [`Self::most_reach_m`] takes, worked out by each
    /// operator as it is advanced.
    pub(crate) fn fastest_m2_s2(body: &ContactBody) -> Option<f64> {
        if body.posture == Posture::Down {
            return None;
        }
        body.velocity_m_s.iter().map(|v| v.length_squared()).reduce(f64::max)
    }

    /// The largest [`Self::reach_m`] of any particle, m, from each body's
    /// [`Self::fastest_m2_s2`]: the same number as from every particle,
    /// without a square root per particle (`f64::max` leaves NaN aside, in
    /// any order).
    pub(crate) fn most_reach_m(fastest_m2_s2: impl Iterator<Item = Option<f64>>, window_secs: f64) -> f64 {
        fastest_m2_s2
            .flatten()
            .reduce(f64::max)
            .map_or(0.0, |s| Self::reach_at_speed_m(s.sqrt(), window_secs))
    }

    /// Whether reaches up to `most_reach_m` are within what the neighbour
    /// lists can answer: an unlisted pair is at least `skin − 2·moved` apart
    /// beyond touching and must be two reaches apart, so the lists must be
    /// made again once a particle has moved `skin/2 − reach`; past 0.4 skin
    /// that would be every time, and every operator counts as near instead.
    pub(crate) fn lists_cover(most_reach_m: f64, skin_m: f64) -> bool {
        most_reach_m < 0.4 * skin_m
    }

    /// Chooses, at the start of a window, which operators take the contact
    /// step through it, as `choice` has it with `lists`; `parallel` on the
    /// current rayon pool.
    pub(crate) fn choose(
        &mut self,
        operators: &[SimOperator],
        choice: &WindowChoice,
        lists: &NeighbourLists,
        parallel: bool,
    ) {
        if parallel {
            let outputs = self
                .fine
                .par_iter_mut()
                .zip(self.participants.par_iter_mut())
                .zip(self.plan.par_iter_mut());
            operators
                .par_iter()
                .zip(outputs)
                .enumerate()
                .for_each(|(i, (op, ((fine, participant), plan)))| {
                    (*fine, *participant, *plan) = choice.of(lists, i, op)
                });
        } else {
            let outputs = self
                .fine
                .iter_mut()
                .zip(self.participants.iter_mut())
                .zip(self.plan.iter_mut());
            operators
                .iter()
                .zip(outputs)
                .enumerate()
                .for_each(|(i, (op, ((fine, participant), plan)))| {
                    (*fine, *participant, *plan) = choice.of(lists, i, op)
                });
        }
        self.chosen();
    }

    /// The choices of [`Self::choose`] in blocks of `size` operators, for a
    /// caller that makes them itself, block by block on any thread, with
    /// [`WindowChoice::of`]: whether each takes the contact step, whether
    /// it takes part in the search, and its plan. [`Self::chosen`] then
    /// counts them.
    pub(crate) fn choices_in_blocks(
        &mut self,
        size: usize,
    ) -> impl IndexedParallelIterator<Item = ((&mut [bool], &mut [bool]), &mut [OperatorStep])> {
        self.fine
            .par_chunks_mut(size)
            .zip(self.participants.par_chunks_mut(size))
            .zip(self.plan.par_chunks_mut(size))
    }

    /// Counts the operators at the contact step once all are chosen.
    pub(crate) fn chosen(&mut self) {
        self.fine_count = self.fine.iter().filter(|f| **f).count();
        if !self.takes_apart {
            return;
        }
        self.apart.clear();
        let apart = self.plan.iter().enumerate().filter(|(_, p)| **p == OperatorStep::Apart);
        self.apart.extend(apart.map(|(i, _)| i as u32));
        if !self.apart.is_empty() {
            let apart = self.plan.iter().map(|p| *p == OperatorStep::Apart);
            self.apart_blocks = BalancedBlocks::of_at_least(apart, Self::LEAST_APART_PER_BLOCK);
        }
    }

    /// The operators cut into blocks with as many apart from everyone
    /// each, at the last choice with any: the window start advances those
    /// in these blocks (each takes its whole window then).
    pub(crate) fn apart_blocks(&self) -> &BalancedBlocks {
        &self.apart_blocks
    }

    /// Whether an operator no other body can reach may take its window
    /// apart from everyone.
    pub(crate) fn takes_apart(&self) -> bool {
        self.takes_apart
    }

    /// The operators that take the window apart from everyone
    /// (docs/step-control.md), in order, until the next choice.
    pub(crate) fn apart(&self) -> &[u32] {
        &self.apart
    }

    /// Cuts the operators into blocks with as many at the contact step
    /// each, once they are chosen, for a window whose steps are taken in
    /// parallel ([`Self::fine_blocks`]).
    pub(crate) fn cut_fine_blocks(&mut self) {
        self.fine_blocks = BalancedBlocks::of(self.fine.iter().copied());
    }

    /// Where each block of the last [`Self::cut_fine_blocks`] starts, and
    /// where the last ends. Inside a window only the operators at the
    /// contact step do anything, and the steps inside it search and
    /// advance in these blocks. Blocks cut for an earlier window would give
    /// the same numbers, as any blocks would, only not each thread its share.
    pub(crate) fn fine_blocks(&self) -> &BalancedBlocks {
        &self.fine_blocks
    }

    /// How many operators take every contact step of this window at once.
    pub(crate) fn alone_count(&self) -> usize {
        self.plan.iter().filter(|p| **p == OperatorStep::Alone).count()
    }

    /// Inside a window: only the operators at the contact step advance.
    pub(crate) fn plan_inside_window(&mut self) {
        for (plan, &fine) in self.plan.iter_mut().zip(&self.fine) {
            *plan = if fine { OperatorStep::Fine } else { OperatorStep::Skip };
        }
    }
}
