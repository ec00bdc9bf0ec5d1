use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::advanced::Advanced;
use super::operator_advance::OperatorAdvance;
use super::operator_step::OperatorStep;
use super::sim_operator::{CoarseStep, StepContext};
use super::step_control::StepControl;
use super::{
    Frame, FrameSink, InjuryObserver, MetricObserver, ObservedStep, OperatorFrame, RunTracker, SimOperator, Summary,
};
use crate::contact::{ContactBody, ContactForces, ContactKey, ContactSet};
use crate::control::ControlError;
use crate::obstacle::ObstacleSet;
use crate::operator::ParticleKind;
use crate::scenario::ResolvedScenario;

#[cfg(test)]
mod apart_tests;
mod own_windows;
mod window_start;

/// A running scenario: every operator, the contacts between them and the
/// floor's motion, advanced by semi-implicit Euler (MODEL.md §6).
///
/// Each step evaluates the contacts with the state they act on, then
/// advances the operators. With the fixed step every operator takes
/// `dt_secs` every step. With step control (`coarse_dt_secs`,
/// docs/step-control.md) the operators that nothing can touch take one
/// coarse step per window and the rest take `dt_secs` through it.
///
/// Operators are advanced in parallel when there are many; each one's
/// arithmetic is independent of the others and of the thread count, so
/// results are identical bit for bit.
pub struct Simulation {
    scenario: Arc<ResolvedScenario>,
    operators: Vec<SimOperator>,
    bodies: Vec<ContactBody>,
    /// The bodies as they will be after the operators taking the window in
    /// one go are advanced, at a window start searched with them in one
    /// pass ([`Self::choose_and_advance`]): the search reads `bodies` meanwhile.
    next_bodies: Vec<ContactBody>,
    /// Where each operator's head started, m.
    head_start_m: Vec<DVec2>,
    contacts: ContactSet,
    obstacles: Arc<ObstacleSet>,
    forces: ContactForces,
    step: u64,
    steps_total: u64,
    steps_per_frame: u64,
    tracker: RunTracker,
    observers: Vec<Box<dyn MetricObserver>>,
    frame: Frame,
    advanced: Vec<Advanced>,
    floor_touches: Vec<Option<ParticleKind>>,
    floor_touched: Vec<usize>,
    control: StepControl,
    bodies_stale: bool,
    /// After a window start's fused pass ([`Self::choose_and_advance`]):
    /// the neighbour lists' generation then, and the farthest a particle of
    /// an operator not at the contact step had moved from where the lists
    /// found it, squared, m². With the moves of those at the contact step,
    /// the next window start knows whether the lists are stale without a
    /// pass over every particle on one thread (BENCHMARKS.md).
    listed_moved: Option<(u64, f64)>,
    /// Each block's share of `listed_moved`.
    block_moved_m2: Vec<f64>,
    /// Inside a window, the forward axis of each operator apart from
    /// everyone at this step, if it has contacts at it: its state has moved
    /// on to the window's end, where its heading may differ, and the
    /// tracker takes the body frame of its forces from here.
    apart_forward: Vec<Option<DVec2>>,
    operator_steps: u64,
    at_rest: usize,
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl Simulation {
    /// Operators advanced in parallel from this many on; below it the
    /// threads cost more than they save.
    pub const PARALLEL_MIN_OPERATORS: usize = 64;

    /// A simulation of a resolved scenario at time 0.
    pub fn new(scenario: Arc<ResolvedScenario>) -> Result<Self, ControlError> {
        // Like bodies share their controllers: a crowd of default bodies
        // solves the Riccati equation once, not once per operator.
        let mut solved: Vec<(&crate::operator::Body, [crate::control::PlaneController; 2])> = Vec::new();
        let mut operators = Vec::with_capacity(scenario.operators.len());
        for spec in &scenario.operators {
            let controllers = match solved.iter().find(|(body, _)| **body == spec.body) {
                Some((_, c)) => c.clone(),
                None => {
                    let c = SimOperator::controllers(&spec.body)?;
                    solved.push((&spec.body, c.clone()));
                    c
                }
            };
            operators.push(SimOperator::with_controllers(spec, controllers));
        }
        let dt = scenario.scenario.dt_secs;
        let steps_total = (scenario.duration_secs / dt).round() as u64;
        let steps_per_frame = ((1.0 / (scenario.scenario.output_rate_hz * dt)).round() as u64).max(1);
        // The scenario check makes both whole numbers; a window never spans
        // an output frame.
        let steps_per_coarse = scenario
            .scenario
            .coarse_dt_secs
            .map_or(1, |c| ((c / dt).round() as u64).max(1));
        let steps_per_coarse = if steps_per_frame.is_multiple_of(steps_per_coarse) {
            steps_per_coarse
        } else {
            1
        };
        let bodies: Vec<ContactBody> = operators.iter().map(SimOperator::contact_body).collect();
        let advanced = bodies
            .iter()
            .map(|body| Advanced::starting(StepControl::fastest_m2_s2(body)))
            .collect();
        let tracker = RunTracker::new(&scenario, &operators);
        let injury = InjuryObserver::new(scenario.scenario.injury.clone(), &operators, &scenario.obstacles);
        Ok(Self {
            observers: vec![Box::new(injury)],
            contacts: ContactSet::new(scenario.scenario.contact.clone()),
            obstacles: scenario.obstacles.clone(),
            advanced,
            floor_touches: Vec::new(),
            floor_touched: Vec::new(),
            // Apart from everyone in a crowd, where each operator apart is
            // then advanced through its window on its own thread; with a
            // few, the steps inside a window cost as much either way and
            // apart adds its bookkeeping. The numbers are the same either way.
            control: StepControl::new(
                operators.len(),
                steps_per_coarse,
                operators.len() >= Self::PARALLEL_MIN_OPERATORS,
            ),
            bodies_stale: false,
            listed_moved: None,
            block_moved_m2: Vec::new(),
            apart_forward: Vec::new(),
            operator_steps: 0,
            at_rest: 0,
            pool: None,
            scenario,
            head_start_m: operators
                .iter()
                .map(|op| op.geometry.position(ParticleKind::Head).truncate())
                .collect(),
            operators,
            next_bodies: bodies.clone(),
            bodies,
            forces: ContactForces::default(),
            step: 0,
            steps_total,
            steps_per_frame,
            tracker,
            frame: Frame::default(),
        })
    }

    /// Advances large crowds on `pool` instead of rayon's global pool; the
    /// results are the same on any pool.
    pub fn set_thread_pool(&mut self, pool: Arc<rayon::ThreadPool>) {
        self.pool = Some(pool);
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Arc<ResolvedScenario> {
        &self.scenario
    }

    /// Simulated time, s.
    pub fn time_secs(&self) -> f64 {
        self.step as f64 * self.scenario.scenario.dt_secs
    }

    /// Steps taken so far.
    pub fn steps_done(&self) -> u64 {
        self.step
    }

    /// Steps the whole run takes.
    pub fn steps_total(&self) -> u64 {
        self.steps_total
    }

    /// Whether the run has reached its duration.
    pub fn is_finished(&self) -> bool {
        self.step >= self.steps_total
    }

    /// The operators, in scenario order.
    pub fn operators(&self) -> &[SimOperator] {
        &self.operators
    }

    /// One operator, mutably: for tests that start from a given state.
    pub fn operator_mut(&mut self, index: usize) -> Option<&mut SimOperator> {
        let op = self.operators.get_mut(index)?;
        // The caller changes the state after this returns.
        self.bodies_stale = true;
        self.listed_moved = None;
        Some(op)
    }

    /// The contact forces of the last step.
    pub fn contact_forces(&self) -> &ContactForces {
        &self.forces
    }

    /// Advances by one contact step, or by a whole coarse step when every
    /// operator takes it (docs/step-control.md), feeding `sink`.
    pub fn step(&mut self, sink: &mut dyn FrameSink) {
        if self.step == 0 {
            sink.begin(&self.scenario);
        }
        let dt = self.scenario.scenario.dt_secs;
        let time_secs = self.time_secs();
        let fixed = self.control.is_fixed();
        let window_start = self.control.is_window_start(self.step);
        if std::mem::take(&mut self.bodies_stale) {
            for ((body, advanced), op) in self.bodies.iter_mut().zip(&mut self.advanced).zip(&self.operators) {
                *body = op.contact_body();
                advanced.fastest_m2_s2 = StepControl::fastest_m2_s2(body);
            }
        }
        // Under step control, the start of a window is where the steps are chosen.
        let choosing = !fixed && window_start && !self.is_finished();
        let window_steps = if choosing && self.at_rest == self.operators.len() {
            // Every body has come to rest and is frozen (MODEL.md §3.4):
            // nothing changes any more, so one step reaches the next frame.
            // Frames are whole windows apart, so that is a window start too.
            self.steps_per_frame - self.step % self.steps_per_frame
        } else {
            self.control.steps_per_coarse()
        }
        .min(self.steps_total - self.step);
        let window_secs = window_steps as f64 * dt;
        let parallel = self.parallel_with(self.threads(), self.operators.len() - self.at_rest);
        let walk_trigger_secs = self.scenario.walk_trigger_secs;
        // Inside a window, a search among few operators costs less than handing it out.
        let search_parallel =
            parallel && (window_start || self.parallel_with(self.threads(), self.control.fine_count()));
        let fine_ctx = StepContext {
            time_secs,
            dt_secs: dt,
            floor_m_s2: self.scenario.ground_motion.acceleration_at(time_secs),
            vertical_motion: self.scenario.scenario.vertical_motion,
            walk_trigger_secs,
            formulation: self.scenario.scenario.contact_formulation,
            kinetic_energy: self.scenario.scenario.kinetic_energy,
            coarse: None,
        };
        let coarse_end_secs = (self.step + window_steps) as f64 * dt;
        let coarse_ctx = StepContext {
            dt_secs: window_secs,
            coarse: choosing.then(|| CoarseStep {
                floor_mid_m_s2: self
                    .scenario
                    .ground_motion
                    .acceleration_at((self.step as f64 + 0.5 * window_steps as f64) * dt),
                floor_end_m_s2: self.scenario.ground_motion.acceleration_at(coarse_end_secs),
                contact_steps: window_steps as u32,
            }),
            ..fine_ctx
        };
        let on_output_rate = self.step.is_multiple_of(self.steps_per_frame);
        // The operators that take the window in one go are advanced in the
        // search's own pass when nobody needs this step's state after it:
        // no frame is due, contact or not. Their contact forces are zero
        // (nothing is in reach) and the rest wait for theirs, so the numbers
        // are those of the search, then the advance.
        let fused = choosing && parallel && !Frame::is_due(sink, on_output_rate, true);
        // The fastest speeds are read at window starts only: a body that
        // takes the contact step leaves its own before the next one, a body
        // that takes the window at once as it does.
        let fine_keeps_fastest = !fixed && self.control.is_window_start(self.step + 1);
        // Those apart from everyone are back in step with the others at the
        // end of their window: at the next window start, or at the end of a
        // run that ends inside it (their window ends there).
        if window_start || self.is_finished() {
            self.take_back_own_contacts();
        }
        if fused {
            self.choose_and_advance(&fine_ctx, &coarse_ctx, window_steps, fine_keeps_fastest, window_secs);
        } else {
            self.search(choosing, parallel, search_parallel, time_secs, window_secs);
        }
        if choosing {
            self.lend_own_contacts();
        } else if !window_start {
            self.splice_own_contacts();
        }
        let (operators, apart_forward) = (&self.operators, &self.apart_forward);
        let forward_of = |i: usize| {
            apart_forward
                .get(i)
                .copied()
                .flatten()
                .unwrap_or_else(|| operators[i].forward())
        };
        self.tracker
            .contacts((operators, forward_of), &self.forces, &self.obstacles, time_secs, sink);
        if Frame::is_due(sink, on_output_rate, !self.forces.active.is_empty()) {
            self.fill_frame(on_output_rate);
            sink.frame(&self.frame);
        }
        if self.is_finished() {
            return;
        }

        // A window nobody needs the contact step in is one step for all.
        let jump = choosing && self.control.fine_count() == 0 && self.control.apart().is_empty();
        let observed = ObservedStep {
            time_secs,
            dt_secs: if jump { coarse_ctx.dt_secs } else { dt },
            forces: &self.forces,
        };
        for observer in &mut self.observers {
            observer.observe(&observed);
        }
        // Only the entries the last step set can be set: resetting those,
        // not all of them, keeps a window's inner steps in a crowd to the
        // few operators that take them.
        self.floor_touches.resize(self.operators.len(), None);
        for i in self.floor_touched.drain(..) {
            self.floor_touches[i] = None;
        }
        for contact in &self.forces.active {
            if let ContactKey::Floor(p) = contact.key {
                self.floor_touches[p.operator as usize].get_or_insert(p.kind);
                self.floor_touched.push(p.operator as usize);
            }
        }
        let advancing = if window_start {
            self.operators.len() - self.at_rest
        } else {
            self.control.fine_count()
        };
        // An operator alone, or apart, takes every contact step of the window now.
        let alone = if choosing {
            self.control.alone_count() + self.control.apart().len()
        } else {
            0
        };
        self.operator_steps += (advancing + alone * (window_steps as usize - 1)) as u64;
        if !window_start && advancing == 0 {
            // Inside a window that only those apart from everyone take
            // the contact step in: they took it at the window start.
            self.step += 1;
            return;
        }
        let start = self.step;
        let advance = OperatorAdvance::new(
            &fine_ctx,
            &coarse_ctx,
            &self.scenario.ground_motion,
            &self.head_start_m,
            start,
            window_steps,
            fine_keeps_fastest,
            (choosing && !self.control.apart().is_empty()).then(|| self.contacts.own_search(&self.obstacles)),
        );
        // After a fused search only those at the contact step are left.
        let (advancing, fine_only) = if fused {
            (self.control.fine_count() + self.control.apart().len(), true)
        } else {
            (advancing, false)
        };
        let parallel = self.parallel_with(self.threads(), advancing);
        let operators = (&mut self.operators[..], &mut self.advanced[..], &mut self.bodies[..]);
        let orders = (self.control.plan(), &self.forces.applied_n[..], &self.floor_touches[..]);
        match &self.pool {
            // After a fused search with nobody at the contact step, all are done.
            _ if fine_only && advancing == 0 => {}
            // Inside a window, in blocks with as many at the contact step each.
            Some(pool) if parallel && !window_start => {
                let blocks = self.control.fine_blocks().starts();
                pool.install(|| advance.all_in_blocks(operators, orders, fine_only, blocks))
            }
            // After a fused search, in blocks with as many apart from
            // everyone each: each of those takes the whole window now.
            Some(pool) if parallel && fine_only && !self.control.apart().is_empty() => {
                let blocks = self.control.apart_blocks().starts();
                pool.install(|| advance.all_in_blocks(operators, orders, fine_only, blocks))
            }
            Some(pool) if parallel => pool.install(|| advance.all(operators, orders, parallel, fine_only)),
            _ => advance.all(operators, orders, parallel, fine_only),
        }
        self.step += if jump { window_steps } else { 1 };
        let after = self.time_secs();
        let after_coarse = (start + window_steps) as f64 * dt;
        let plan = self.control.plan();
        for (i, advanced) in self.advanced.iter().enumerate() {
            if plan[i] != OperatorStep::Skip {
                self.tracker.note_head_displacement(i, advanced.head_peak_m);
            }
            for &(k, events) in advanced.events() {
                // Walking starts and floor touches happen at the start of the
                // step, the rest at its end.
                let (from, to) = match plan[i] {
                    OperatorStep::Coarse => (time_secs, after_coarse),
                    OperatorStep::Fine | OperatorStep::Skip => (time_secs, after),
                    OperatorStep::Alone | OperatorStep::Apart => ((start + k) as f64 * dt, (start + k + 1) as f64 * dt),
                };
                self.at_rest += usize::from(events.down.is_some());
                self.tracker.operator_events(i, &events, from, to, sink);
            }
        }
        if choosing {
            self.control.plan_inside_window();
            // The steps inside the window go in parallel, in blocks with as
            // many at the contact step each, only when these many are.
            if self.parallel_with(self.threads(), self.control.fine_count()) {
                self.control.cut_fine_blocks();
                self.contacts.search_participants_in(*self.control.fine_blocks());
            }
        }
    }

    /// Runs to the end (or until `keep_going` returns false, checked every
    /// `check_every` steps), and returns the summary.
    pub fn run(
        &mut self,
        sink: &mut dyn FrameSink,
        check_every: u64,
        keep_going: impl FnMut(&Self) -> bool + Send,
    ) -> Summary {
        // A crowd advanced in parallel runs its whole loop on a worker of its
        // pool: each step's parallel part then starts from a worker, whose
        // partner steals half of it, instead of this thread handing every step
        // to the pool and sleeping until it is done. On 2 cores of a VM that
        // took a fifth off a 1000-operator crowd's time (BENCHMARKS.md).
        match self.pool.clone() {
            Some(pool) if self.parallel_with(pool.current_num_threads(), self.operators.len()) => {
                pool.install(|| self.run_here(sink, check_every, keep_going))
            }
            _ => self.run_here(sink, check_every, keep_going),
        }
    }

    /// The threads operators are advanced on.
    fn threads(&self) -> usize {
        self.pool
            .as_ref()
            .map_or_else(rayon::current_num_threads, |p| p.current_num_threads())
    }

    /// Whether `advancing` operators are advanced in parallel on `threads`
    /// threads: a one-thread pool would only add a hand-over per step.
    fn parallel_with(&self, threads: usize, advancing: usize) -> bool {
        advancing >= Self::PARALLEL_MIN_OPERATORS && threads > 1
    }

    fn run_here(
        &mut self,
        sink: &mut dyn FrameSink,
        check_every: u64,
        mut keep_going: impl FnMut(&Self) -> bool,
    ) -> Summary {
        let check_every = check_every.max(1);
        let mut next_check = (self.step / check_every + 1).saturating_mul(check_every);
        let mut cancelled = false;
        while !self.is_finished() {
            self.step(sink);
            // A coarse step may pass over a multiple of `check_every`.
            if self.step >= next_check {
                next_check = (self.step / check_every + 1).saturating_mul(check_every);
                if !keep_going(self) {
                    cancelled = true;
                    break;
                }
            }
        }
        if !cancelled {
            // The final state: its contacts and its frame.
            self.step(sink);
        }
        let time_secs = self.time_secs();
        self.take_back_own_contacts();
        let still_open = self.contacts.finish(time_secs);
        self.tracker
            .contact_events(&self.operators, &still_open, &self.obstacles, sink);
        let summary = self.summary(cancelled);
        sink.end(&summary);
        summary
    }

    /// The summary of the run so far.
    pub fn summary(&self, cancelled: bool) -> Summary {
        let mut summary = self.tracker.summary(
            &self.scenario,
            self.step,
            self.operator_steps,
            self.time_secs(),
            cancelled,
        );
        for observer in &self.observers {
            observer.report(&mut summary);
        }
        summary
    }

    /// Adds a metric observer: it sees every step from now on and writes
    /// into the summary.
    pub fn add_observer(&mut self, observer: Box<dyn MetricObserver>) {
        self.observers.push(observer);
    }

    fn fill_frame(&mut self, on_output_rate: bool) {
        let time_secs = self.time_secs();
        self.frame.step = self.step;
        self.frame.time_secs = time_secs;
        self.frame.on_output_rate = on_output_rate;
        self.frame.floor_acceleration_m_s2 = self.scenario.ground_motion.acceleration_at(time_secs);
        self.frame.operators.clear();
        for (i, op) in self.operators.iter().enumerate() {
            let to_body = |f: &[DVec3; 3]| f.map(|v| op.to_body_frame(v));
            self.frame.operators.push(OperatorFrame {
                mode: op.state.mode,
                cop_m: op.state.cop_m,
                cop_reference_m: op.reference.position_m,
                heading_rad: op.state.heading_rad,
                sagittal: op.state.sagittal,
                frontal: op.state.frontal,
                particle_m: op.geometry.position_m,
                contact_force_body_n: to_body(&self.forces.body_n[i]),
                floor_force_body_n: to_body(&self.forces.floor_n[i]),
                head_acceleration_g: InjuryObserver::head_acceleration_g(
                    self.forces.body_n[i][0] + self.forces.floor_n[i][0],
                    op.body.head_mass_kg,
                ),
            });
        }
        self.frame.contacts.clear();
        self.frame.contacts.extend_from_slice(&self.forces.active);
    }
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("step", &self.step)
            .field("steps_total", &self.steps_total)
            .finish_non_exhaustive()
    }
}

const _: () = {
    const fn assert_send<T: Send>() {}
    assert_send::<Simulation>();
};
