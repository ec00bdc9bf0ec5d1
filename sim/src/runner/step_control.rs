use rayon::prelude::*;

use super::SimOperator;
use super::operator_step::OperatorStep;
use crate::contact::{ContactBody, ContactSet};
use crate::obstacle::ObstacleSet;
use crate::operator::{OperatorMode, ParticleKind};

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
    near: Vec<bool>,
    participants: Vec<bool>,
    reach_m: Vec<[f64; 3]>,
    plan: Vec<OperatorStep>,
    fine_count: usize,
}

impl StepControl {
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
    /// contact steps per coarse step (1: the fixed step).
    pub(crate) fn new(operators: usize, steps_per_coarse: u64) -> Self {
        Self {
            steps_per_coarse: steps_per_coarse.max(1),
            fine: vec![true; operators],
            near: vec![false; operators],
            participants: vec![true; operators],
            reach_m: vec![[0.0; 3]; operators],
            plan: vec![OperatorStep::Fine; operators],
            fine_count: operators,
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

    /// Chooses, at the start of a window of `window_secs`, which operators
    /// take the contact step through it, from the state at `time_secs`;
    /// `parallel` on the current rayon pool.
    pub(crate) fn choose(
        &mut self,
        operators: &[SimOperator],
        bodies: &[ContactBody],
        contacts: &mut ContactSet,
        obstacles: &ObstacleSet,
        time_secs: f64,
        window_secs: f64,
        walk_trigger_secs: Option<f64>,
        parallel: bool,
    ) {
        let h = window_secs;
        let own = |(op, (fine, reach)): (&SimOperator, (&mut bool, &mut [f64; 3]))| {
            *fine = match op.state.mode {
                OperatorMode::Falling => true,
                OperatorMode::Down => false,
                OperatorMode::Standing | OperatorMode::Walking => op.near_event(time_secs, h, walk_trigger_secs),
            };
            *reach = match op.state.mode {
                OperatorMode::Down => [0.0; 3],
                _ => op.geometry.velocity_m_s.map(|v| {
                    Self::SPEED_SAFETY * v.length() * h
                        + 0.5 * Self::ACCELERATION_BOUND_M_S2 * h * h
                        + Self::DISTANCE_MARGIN_M
                }),
            };
        };
        // Each operator's own part of the choice reads only its own state, so
        // it is the same on any thread; in a crowd it is a serial pass over
        // every operator at every window start otherwise.
        if parallel {
            operators
                .par_iter()
                .zip(self.fine.par_iter_mut().zip(self.reach_m.par_iter_mut()))
                .for_each(own);
        } else {
            operators
                .iter()
                .zip(self.fine.iter_mut().zip(self.reach_m.iter_mut()))
                .for_each(own);
        }
        self.near.iter_mut().for_each(|n| *n = false);
        contacts.mark_near(bodies, obstacles, &self.reach_m, &mut self.near);
        self.fine_count = 0;
        for (i, op) in operators.iter().enumerate() {
            let down = op.state.mode == OperatorMode::Down;
            // An operator at the contact step for an event of its own, that
            // nothing can touch through the window, takes all its contact
            // steps at once: no other body, obstacle or the floor is within
            // its reach, so each one's contact forces would be zero.
            let alone = self.fine[i] && !self.near[i] && clear_of_the_floor(&bodies[i], &self.reach_m[i]);
            // A body at rest does not move: it only needs its contacts found.
            self.fine[i] = (self.fine[i] || self.near[i]) && !down && !alone;
            self.participants[i] = self.fine[i] || down;
            self.plan[i] = if self.fine[i] {
                OperatorStep::Fine
            } else if alone {
                OperatorStep::Alone
            } else {
                OperatorStep::Coarse
            };
            self.fine_count += usize::from(self.fine[i]);
        }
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

/// Whether none of a body's head and hip can reach the floor within its
/// reaches (MODEL.md §3.4: only a falling body has floor contacts, and the
/// feet stand on it by construction).
fn clear_of_the_floor(body: &ContactBody, reach_m: &[f64; 3]) -> bool {
    [ParticleKind::Head, ParticleKind::Hip].iter().all(|kind| {
        let k = kind.index();
        body.position_m[k].z - body.radius_m[k] > reach_m[k]
    })
}
