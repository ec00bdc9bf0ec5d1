use glam::{DVec2, DVec3};
use rayon::prelude::*;

use super::advanced::Advanced;
use super::operator_step::OperatorStep;
use super::step_control::StepControl;
use super::{SimOperator, StepContext};
use crate::contact::{ContactBody, OwnSearch};
use crate::ground_motion::GroundMotion;
use crate::operator::ParticleKind;

/// How every operator is advanced in one call of [`super::Simulation::step`]
/// (MODEL.md §6, docs/step-control.md): what is common to all of them, and
/// the advance of one, which reads and writes that operator's own state
/// only, so operators can be advanced on any thread.
pub(super) struct OperatorAdvance<'a> {
    /// A contact step from the step's start.
    fine_ctx: &'a StepContext,
    /// A coarse step through the window, at a window start.
    coarse_ctx: &'a StepContext,
    ground: &'a GroundMotion,
    /// Where each operator's head started, m.
    head_start_m: &'a [DVec2],
    /// The step the window started at, and its contact steps.
    start: u64,
    window_steps: u64,
    /// Whether a body at the contact step keeps its fastest speed: only
    /// the last step of a window, whose end the next window start reads.
    fine_keeps_fastest: bool,
    /// What an operator apart from everyone reads for its own contacts,
    /// after the window start's search.
    own_search: Option<OwnSearch<'a>>,
}

impl<'a> OperatorAdvance<'a> {
    /// The advance from step `start` of a window of `window_steps` contact
    /// steps, by `fine_ctx` at the contact step and `coarse_ctx` through
    /// the window; see the fields for the rest.
    pub(super) fn new(
        fine_ctx: &'a StepContext,
        coarse_ctx: &'a StepContext,
        ground: &'a GroundMotion,
        head_start_m: &'a [DVec2],
        start: u64,
        window_steps: u64,
        fine_keeps_fastest: bool,
        own_search: Option<OwnSearch<'a>>,
    ) -> Self {
        Self {
            fine_ctx,
            coarse_ctx,
            ground,
            head_start_m,
            start,
            window_steps,
            fine_keeps_fastest,
            own_search,
        }
    }

    /// Advances operator `i` as `plan` says, with contact forces `forces_n`
    /// and floor touch `floor_touch`, noting what it did in `advanced` and
    /// writing its contact body into `body`.
    #[expect(clippy::too_many_arguments, reason = "one operator's own state, split by owner")]
    #[inline(always)]
    pub(super) fn one(
        &self,
        i: usize,
        plan: OperatorStep,
        op: &mut SimOperator,
        advanced: &mut Advanced,
        body: &mut ContactBody,
        forces_n: &[DVec3; 3],
        floor_touch: Option<ParticleKind>,
    ) {
        advanced.clear();
        let ctx = match plan {
            OperatorStep::Skip => return,
            OperatorStep::Fine => self.fine_ctx,
            OperatorStep::Coarse => self.coarse_ctx,
            OperatorStep::Alone => {
                // Without contact forces (nothing is in reach) and without
                // floor touches.
                let none = ([DVec3::ZERO; 3], None);
                return self.whole_window(i, op, advanced, body, |_, _, _| none);
            }
            OperatorStep::Apart => return self.apart(i, op, advanced, body, (forces_n, floor_touch)),
        };
        advanced.push(0, op.advance(ctx, forces_n, floor_touch));
        op.write_contact_body(body);
        if plan == OperatorStep::Coarse || self.fine_keeps_fastest {
            advanced.fastest_m2_s2 = StepControl::fastest_m2_s2(body);
        }
        let head = op.geometry.position(ParticleKind::Head).truncate();
        advanced.head_peak_m = head.distance(self.head_start_m[i]);
    }
}

impl OperatorAdvance<'_> {
    /// Every contact step of the window of operator `i` at once, as the
    /// steps of the whole scenario would take them, with the contact forces
    /// and floor touch `contacts(k, op, body)` gives at the window's `k`-th.
    #[inline(always)]
    fn whole_window(
        &self,
        i: usize,
        op: &mut SimOperator,
        advanced: &mut Advanced,
        body: &mut ContactBody,
        mut contacts: impl FnMut(u64, &SimOperator, &mut ContactBody) -> ([DVec3; 3], Option<ParticleKind>),
    ) {
        let dt = self.fine_ctx.dt_secs;
        for k in 0..self.window_steps {
            let time_secs = (self.start + k) as f64 * dt;
            let (forces_n, floor_touch) = contacts(k, op, body);
            let ctx = StepContext {
                time_secs,
                floor_m_s2: self.ground.acceleration_at(time_secs),
                ..*self.fine_ctx
            };
            advanced.push(k, op.advance(&ctx, &forces_n, floor_touch));
            let head = op.geometry.position(ParticleKind::Head).truncate();
            advanced.head_peak_m = advanced.head_peak_m.max(head.distance(self.head_start_m[i]));
        }
        op.write_contact_body(body);
        advanced.fastest_m2_s2 = StepControl::fastest_m2_s2(body);
    }

    /// The window of operator `i` apart from everyone (docs/step-control.md):
    /// its first step with the window start's contact forces and floor
    /// touch, `first`, the others with the contacts it finds itself.
    // Kept out of `one`, which every operator takes at every window start.
    #[inline(never)]
    fn apart(
        &self,
        i: usize,
        op: &mut SimOperator,
        advanced: &mut Advanced,
        body: &mut ContactBody,
        first: (&[DVec3; 3], Option<ParticleKind>),
    ) {
        let Some(search) = &self.own_search else {
            unreachable!("an operator apart is advanced only after the window start's search");
        };
        let mut own = advanced.own.take().unwrap_or_default();
        own.begin_window();
        let (start, dt) = (self.start, self.fine_ctx.dt_secs);
        self.whole_window(i, op, advanced, body, |k, op, body| {
            if k == 0 {
                return (*first.0, first.1);
            }
            op.write_contact_body(body);
            let step = start + k;
            own.step(search, (i, body, op.forward()), step, (step as f64 * dt, dt))
        });
        advanced.own = Some(own);
    }

    /// Advances every operator as `plan` says, with this step's contact
    /// forces and floor touches (`orders`), `parallel` on the current rayon
    /// pool; with `fine_only`, only those at the contact step (the others
    /// took the window in the search's pass). Each operator's arithmetic is
    /// its own, so the results are the same on any thread count.
    pub(super) fn all(&self, operators: OperatorsMut<'_>, orders: StepOrders<'_>, parallel: bool, fine_only: bool) {
        let (operators, advanced, bodies) = operators;
        let one = |item| self.planned(item, orders, fine_only);
        if parallel {
            operators
                .par_iter_mut()
                .zip(advanced.par_iter_mut())
                .zip(bodies.par_iter_mut())
                .enumerate()
                .for_each(one);
        } else {
            operators
                .iter_mut()
                .zip(advanced.iter_mut())
                .zip(bodies.iter_mut())
                .enumerate()
                .for_each(one);
        }
    }

    /// [`Self::all`] in parallel, inside a window: in `blocks` (where each
    /// starts, and where the last ends), halves of them at a time, on the
    /// current rayon pool.
    pub(super) fn all_in_blocks(
        &self,
        (operators, advanced, bodies): OperatorsMut<'_>,
        orders: StepOrders<'_>,
        fine_only: bool,
        blocks: &[usize],
    ) {
        let one = |item: OperatorItem<'_>| self.planned(item, orders, fine_only);
        in_blocks(blocks, 0, operators, advanced, bodies, &one);
    }

    /// One operator's advance as [`Self::all`] takes it: `item` is its
    /// index and its state.
    #[inline(always)]
    fn planned(
        &self,
        (i, ((op, advanced), body)): OperatorItem<'_>,
        (plan, forces_n, floor_touches): StepOrders<'_>,
        fine_only: bool,
    ) {
        if !fine_only || matches!(plan[i], OperatorStep::Fine | OperatorStep::Apart) {
            self.one(i, plan[i], op, advanced, body, &forces_n[i], floor_touches[i]);
        }
    }
}

/// Every operator's own state, split by owner.
pub(super) type OperatorsMut<'a> = (&'a mut [SimOperator], &'a mut [Advanced], &'a mut [ContactBody]);

/// What every operator is to do in a step: its plan, its contact forces
/// and its floor touch.
pub(super) type StepOrders<'a> = (&'a [OperatorStep], &'a [[DVec3; 3]], &'a [Option<ParticleKind>]);

/// An operator's index and state, as the advance goes through them.
type OperatorItem<'a> = (usize, ((&'a mut SimOperator, &'a mut Advanced), &'a mut ContactBody));

/// `one` on every operator, block by block of `blocks` (the first starting
/// at operator `first`), halves of the blocks in parallel on the current
/// rayon pool.
fn in_blocks<F>(
    blocks: &[usize],
    first: usize,
    operators: &mut [SimOperator],
    advanced: &mut [Advanced],
    bodies: &mut [ContactBody],
    one: &F,
) where
    F: Fn(OperatorItem<'_>) + Sync,
{
    match *blocks {
        [] | [_] => {}
        [start, end] => {
            let ops = operators.iter_mut().zip(advanced.iter_mut()).zip(bodies.iter_mut());
            (start..end).zip(ops).for_each(one);
        }
        _ => {
            // Blocks up to `blocks[half]`, and from it: where the second
            // half's operators start.
            let half = blocks.len() / 2;
            let split = blocks[half] - first;
            let (ops_a, ops_b) = operators.split_at_mut(split);
            let (adv_a, adv_b) = advanced.split_at_mut(split);
            let (bodies_a, bodies_b) = bodies.split_at_mut(split);
            rayon::join(
                || in_blocks(&blocks[..=half], first, ops_a, adv_a, bodies_a, one),
                || in_blocks(&blocks[half..], blocks[half], ops_b, adv_b, bodies_b, one),
            );
        }
    }
}
