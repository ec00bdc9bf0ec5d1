use glam::{DVec2, DVec3};

use crate::contact::{ContactBody, Posture};
use crate::control::{ControlError, ControlOutput, PlaneController};
use crate::operator::{
    Body, ContactFormulation, KineticEnergy, OperatorMode, OperatorState, OperatorTrig, ParticleGeometry, ParticleKind,
    ParticleKinematics, Plane, PlaneCoefficients,
};
use crate::runner::FallDirection;
use crate::runner::step_control::StepControl;
use crate::scenario::ResolvedOperator;
use crate::walking::{RouteFollower, RouteReference};

mod integrator;

/// What the floor and the scenario impose on every operator in one step.
#[derive(Clone, Copy, Debug)]
pub struct StepContext {
    /// Time at the start of the step, s.
    pub time_secs: f64,
    /// Step, s.
    pub dt_secs: f64,
    /// Floor acceleration, m/s², floor frame.
    pub floor_m_s2: DVec3,
    /// Whether vertical floor motion changes gravity (MODEL.md §2.1).
    pub vertical_motion: bool,
    /// When operators set off, s (trigger plus nothing: each adds its own delay).
    pub walk_trigger_secs: Option<f64>,
    /// How contact forces enter the equations (MODEL.md §2.3).
    pub formulation: ContactFormulation,
    /// Which kinetic energy the equations come from (MODEL.md §2.1).
    pub kinetic_energy: KineticEnergy,
    /// A coarse step of step control (docs/step-control.md), taken by the
    /// fourth-order Runge-Kutta method; `None` for a contact step, by
    /// semi-implicit Euler.
    pub coarse: Option<CoarseStep>,
}

/// What a coarse step of step control needs beyond a contact step's context.
#[derive(Clone, Copy, Debug)]
pub struct CoarseStep {
    /// Floor acceleration at the middle of the step, m/s², floor frame.
    pub floor_mid_m_s2: DVec3,
    /// Floor acceleration at the end of the step, m/s², floor frame.
    pub floor_end_m_s2: DVec3,
    /// How many contact steps it stands for: the route is followed at the
    /// contact step, so the reference is where the fixed step puts it.
    pub contact_steps: u32,
}

/// What happened to one operator in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepEvents {
    /// Set off along the route.
    pub walking_started: bool,
    /// Reached the goal.
    pub reached_goal: bool,
    /// Fell: direction and angle (degrees from forward towards left).
    pub fell: Option<(FallDirection, f64)>,
    /// Came to rest on the floor and froze, with the particle that touched
    /// the floor first (MODEL.md §3.4).
    pub down: Option<ParticleKind>,
}

/// A fallen body on its way to rest on the floor (MODEL.md §3.4).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Landing {
    /// When the head or hip first touched the floor, s.
    first_touch_secs: f64,
    /// Which of them it was.
    first_particle: ParticleKind,
    /// How long the head and hip have both been slower than the rest speed, s.
    still_secs: f64,
}

/// One operator in a running simulation: the model of MODEL.md §2-3 with its
/// controllers, route and state.
#[derive(Clone, Debug)]
pub struct SimOperator {
    /// Unique name.
    pub name: String,
    /// The body.
    pub body: Body,
    /// The current state.
    pub state: OperatorState,
    /// The current CoP reference.
    pub reference: RouteReference,
    /// Particle centres and velocities of the current state.
    pub geometry: ParticleKinematics,
    /// The last control of each plane, sagittal first.
    pub control: [ControlOutput; 2],
    trig: OperatorTrig,
    coefficients: [PlaneCoefficients; 2],
    controllers: [PlaneController; 2],
    apparent_mass_kg: [f64; 3],
    route: RouteFollower,
    reaction_delay_secs: f64,
    landing: Option<Landing>,
    /// Whether the last step was a coarse one: its velocities are then at
    /// the step's end, not half a contact step before it (docs/step-control.md).
    after_coarse_step: bool,
}

impl SimOperator {
    /// How close the CoP must come to the goal to have reached it, m.
    pub const GOAL_TOLERANCE_M: f64 = 0.1;
    /// A heading this close to its target has finished turning, rad: the
    /// last turn step lands on the target only to rounding.
    pub const TURN_EPSILON_RAD: f64 = 1e-9;
    /// MODEL.md §3.4: a fallen body is at rest once its head and hip have
    /// both been slower than this, m/s, for [`Self::REST_HOLD_SECS`] ...
    pub const REST_SPEED_M_S: f64 = 0.05;
    /// ... this long, s ...
    pub const REST_HOLD_SECS: f64 = 0.2;
    /// ... or at the latest this long after its first floor contact, s.
    pub const REST_TIMEOUT_SECS: f64 = 3.0;

    /// An operator standing upright at its start.
    pub fn new(spec: &ResolvedOperator) -> Result<Self, ControlError> {
        let controllers = Self::controllers(&spec.body)?;
        Ok(Self::with_controllers(spec, controllers))
    }

    /// The balance controllers of a body, sagittal then frontal (MODEL.md §3.1).
    pub fn controllers(body: &Body) -> Result<[PlaneController; 2], ControlError> {
        let [sagittal, frontal] = Plane::ALL.map(|plane| PlaneCoefficients::new(body, body.plane(plane)));
        Ok([
            PlaneController::new(&sagittal, &body.sagittal, body.gravity_m_s2)?,
            PlaneController::new(&frontal, &body.frontal, body.gravity_m_s2)?,
        ])
    }

    /// An operator standing upright at its start, with controllers already
    /// made for its body (a crowd of like bodies shares one LQR solution).
    pub fn with_controllers(spec: &ResolvedOperator, controllers: [PlaneController; 2]) -> Self {
        let body = spec.body.clone();
        let coefficients = Plane::ALL.map(|plane| PlaneCoefficients::new(&body, body.plane(plane)));
        let apparent_mass_kg = ParticleKind::ALL.map(|kind| coefficients[0].apparent_mass_kg(kind));
        let state = OperatorState::upright(spec.start_m, spec.heading_rad);
        let trig = OperatorTrig::of(&state);
        let geometry = ParticleKinematics::of(&ParticleGeometry::with_trig(&body, &state, &trig));
        let route = RouteFollower::new(spec.start_m, &spec.route_m, spec.walking_speed_m_s);
        Self {
            name: spec.name.clone(),
            reference: RouteReference {
                position_m: spec.start_m,
                velocity_m_s: DVec2::ZERO,
            },
            body,
            state,
            geometry,
            control: [ControlOutput::default(); 2],
            trig,
            coefficients,
            controllers,
            apparent_mass_kg,
            route,
            reaction_delay_secs: spec.reaction_delay_secs,
            landing: None,
            after_coarse_step: false,
        }
    }

    /// The goal, or the start for an operator who stands.
    pub fn goal_m(&self) -> DVec2 {
        self.route.goal_m()
    }

    /// The apparent mass at each particle, kg (MODEL.md §4).
    pub fn apparent_mass_kg(&self) -> [f64; 3] {
        self.apparent_mass_kg
    }

    /// Replaces the state, e.g. to start a test from a lean or a velocity.
    pub fn set_state(&mut self, state: OperatorState) {
        self.state = state;
        self.update_geometry();
    }

    /// Recomputes what depends on the state: its trigonometry and the particles.
    fn update_geometry(&mut self) {
        self.trig.update(&self.state);
        self.geometry = ParticleKinematics::of(&ParticleGeometry::with_trig(&self.body, &self.state, &self.trig));
    }

    /// A floor-frame vector in this operator's body frame (forward, left,
    /// up), from the heading's sine and cosine kept since it last changed:
    /// contact peaks and frames ask for it per contact and per step.
    pub fn to_body_frame(&self, v: DVec3) -> DVec3 {
        self.trig.to_body_frame(&self.state, v)
    }

    /// Its forward axis `e_f`, the body frame's first: what
    /// [`Self::to_body_frame`] turns vectors by.
    pub fn forward(&self) -> DVec2 {
        self.trig.forward_of(&self.state)
    }

    /// What the contact search needs to know about this operator.
    pub fn contact_body(&self) -> ContactBody {
        let mut body = ContactBody {
            position_m: [DVec3::ZERO; 3],
            velocity_m_s: [DVec3::ZERO; 3],
            radius_m: [0.0; 3],
            apparent_mass_kg: [0.0; 3],
            posture: Posture::Upright,
        };
        self.write_contact_body(&mut body);
        body
    }

    /// [`Self::contact_body`] written over `body` field by field. Built
    /// whole and then moved, its 200 bytes went through `memcpy` after every
    /// step of every operator (1 % of Case B's instructions, BENCHMARKS.md).
    #[inline]
    pub(crate) fn write_contact_body(&self, body: &mut ContactBody) {
        let b = &self.body;
        body.position_m = self.geometry.position_m;
        body.velocity_m_s = self.geometry.velocity_m_s;
        body.radius_m = [b.head_radius_m, b.hip_radius_m, b.foot_radius_m];
        body.apparent_mass_kg = self.apparent_mass_kg;
        body.posture = match self.state.mode {
            OperatorMode::Standing | OperatorMode::Walking => Posture::Upright,
            OperatorMode::Falling => Posture::Falling,
            OperatorMode::Down => Posture::Down,
        };
    }

    /// Advances this operator by one step under the contact forces on its
    /// particles (floor frame), and reports what happened.
    ///
    /// `floor_touch` is a particle touching the floor in this step, if any.
    /// A fallen body goes on moving under its floor contacts until it comes
    /// to rest, and only then freezes where it lies (MODEL.md §3.4).
    pub fn advance(
        &mut self,
        ctx: &StepContext,
        forces_n: &[DVec3; 3],
        floor_touch: Option<ParticleKind>,
    ) -> StepEvents {
        let mut events = StepEvents::default();
        match self.state.mode {
            OperatorMode::Down => return events,
            OperatorMode::Falling => {
                if let (None, Some(particle)) = (self.landing, floor_touch) {
                    self.landing = Some(Landing {
                        first_touch_secs: ctx.time_secs,
                        first_particle: particle,
                        still_secs: 0.0,
                    });
                }
            }
            OperatorMode::Standing => {
                let due = ctx.walk_trigger_secs.map(|t| t + self.reaction_delay_secs);
                if self.route.has_route() && !self.route.arrived() && due.is_some_and(|due| ctx.time_secs >= due) {
                    self.state.mode = OperatorMode::Walking;
                    self.route.start();
                    events.walking_started = true;
                }
            }
            OperatorMode::Walking => {}
        }
        let (route_steps, dt) = match ctx.coarse {
            Some(coarse) => {
                let steps = coarse.contact_steps.max(1);
                let contact_dt = ctx.dt_secs / f64::from(steps);
                if !self.after_coarse_step {
                    self.shift_velocities(ctx, 0.5 * contact_dt);
                }
                self.integrate_coarse(ctx, coarse.floor_mid_m_s2, coarse.floor_end_m_s2);
                self.after_coarse_step = true;
                // A reference moving at a steady speed along a straight line
                // needs no contact steps; one speeding up or slowing down or
                // turning is followed at them, as at the fixed step.
                if self.route.is_cruising(ctx.dt_secs) {
                    (1, ctx.dt_secs)
                } else {
                    (steps, contact_dt)
                }
            }
            None => {
                if self.after_coarse_step {
                    self.shift_velocities(ctx, -0.5 * ctx.dt_secs);
                    self.after_coarse_step = false;
                }
                self.integrate(ctx, forces_n);
                (1, ctx.dt_secs)
            }
        };
        if self.state.mode == OperatorMode::Walking {
            for _ in 0..route_steps {
                self.reference = self.route.advance(dt, self.state.cop_m, self.body.sagittal.step_out_m);
                // Already facing the target: the turn below would add exactly
                // zero (-0.0 aside, which `+ 0.0` would make +0.0), so it is
                // skipped. A walker in the crowd asks this at every contact
                // step of its route, and the remainder in the turn was a
                // twentieth of the crowd's instructions (BENCHMARKS.md).
                let facing = |target: f64| {
                    target.to_bits() == self.state.heading_rad.to_bits()
                        && self.state.heading_rad.to_bits() != (-0.0_f64).to_bits()
                };
                if let Some(target) = self.route.heading_target_rad()
                    && !facing(target)
                {
                    let max_turn = self.body.max_turn_rate_deg_per_s.to_radians() * dt;
                    let error = heading_error_rad(target, self.state.heading_rad);
                    self.state.heading_rad += error.clamp(-max_turn, max_turn);
                }
            }
            if self.route.arrived() && self.state.cop_m.distance(self.route.goal_m()) < Self::GOAL_TOLERANCE_M {
                self.state.mode = OperatorMode::Standing;
                events.reached_goal = true;
            }
        }
        self.update_geometry();
        if let Some(particle) = self.come_to_rest(ctx) {
            self.state.mode = OperatorMode::Down;
            self.state.cop_velocity_m_s = DVec2::ZERO;
            self.geometry = ParticleKinematics::frozen(self.geometry.position_m);
            events.down = Some(particle);
        }
        if self.state.mode.is_controlled() && self.has_fallen() {
            self.state.mode = OperatorMode::Falling;
            self.control = [ControlOutput::default(); 2];
            let lean = self.geometry.position(ParticleKind::Head) - self.geometry.position(ParticleKind::Foot);
            let body = self.to_body_frame(lean);
            let deg = body.y.atan2(body.x).to_degrees();
            events.fell = Some((FallDirection::from_deg(deg), deg));
        }
        events
    }

    /// MODEL.md §3.4: whether a landing body has come to rest at the end of
    /// this step, and if so which particle touched the floor first.
    fn come_to_rest(&mut self, ctx: &StepContext) -> Option<ParticleKind> {
        let landing = self.landing.as_mut()?;
        let v = &self.geometry.velocity_m_s;
        let slow = |k: ParticleKind| v[k.index()].length() < Self::REST_SPEED_M_S;
        if slow(ParticleKind::Head) && slow(ParticleKind::Hip) {
            landing.still_secs += ctx.dt_secs;
        } else {
            landing.still_secs = 0.0;
        }
        // Half a step of slack: a sum of steps never lands exactly on the hold.
        let half_step = 0.5 * ctx.dt_secs;
        let held = landing.still_secs >= Self::REST_HOLD_SECS - half_step;
        let timed_out = ctx.time_secs + ctx.dt_secs - landing.first_touch_secs >= Self::REST_TIMEOUT_SECS - half_step;
        (held || timed_out).then_some(landing.first_particle)
    }

    /// Step control (docs/step-control.md): whether, within `horizon_secs`
    /// of `time_secs`, this operator could set off or reach its goal, or
    /// lean into the part of a fall whose outcome hangs on the state, so that
    /// it must take the contact step to keep the event's time and outcome.
    /// Rates are taken as growing by [`StepControl::SPEED_SAFETY`] at most.
    pub(crate) fn near_event(&self, time_secs: f64, horizon_secs: f64, walk_trigger_secs: Option<f64>) -> bool {
        let h = horizon_secs;
        let grow = StepControl::SPEED_SAFETY * h;
        let sets_off = self.state.mode == OperatorMode::Standing
            && self.route.has_route()
            && !self.route.arrived()
            && walk_trigger_secs
                .map(|t| t + self.reaction_delay_secs)
                .is_some_and(|due| due > time_secs && due < time_secs + h);
        let arrives = self.state.mode == OperatorMode::Walking
            && self.state.cop_m.distance(self.route.goal_m())
                < Self::GOAL_TOLERANCE_M + grow * self.state.cop_velocity_m_s.length() + StepControl::DISTANCE_MARGIN_M;
        // MODEL.md §3.4's fall angle, watched from a fraction of it on, and
        // its head height, reached within the horizon.
        let limit =
            StepControl::FALL_WATCH_FRACTION * self.body.fall_angle_deg.to_radians() - StepControl::ANGLE_MARGIN_RAD;
        let tilts = [self.state.sagittal, self.state.frontal].iter().any(|p| {
            p.theta1_rad.abs() + grow * p.theta1_rate_rad_s.abs() > limit
                || p.theta2_rad.abs() + grow * p.theta2_rate_rad_s.abs() > limit
        });
        // MODEL.md §3.3: the cart force is cut off the moment the CoP leads
        // its reference by the step-out limit. A coarse step would smear that
        // switch over its whole length.
        let steps_out = [
            (self.trig.forward, &self.body.sagittal),
            (self.trig.left(), &self.body.frontal),
        ]
        .iter()
        .any(|(e, params)| {
            let lead = (self.state.cop_m - self.reference.position_m).dot(*e);
            let lead_rate = (self.state.cop_velocity_m_s - self.reference.velocity_m_s).dot(*e);
            lead.abs() + grow * lead_rate.abs() + StepControl::DISTANCE_MARGIN_M > params.step_out_m
        });
        let saturates = [&self.body.sagittal, &self.body.frontal]
            .iter()
            .zip(&self.control)
            .any(|(p, c)| {
                c.cart_force_n.abs() > StepControl::SATURATION_WATCH_FRACTION * p.max_cart_force_n
                    || c.hip_torque_n_m.abs() > StepControl::SATURATION_WATCH_FRACTION * p.max_hip_torque_n_m
                    || c.wf == 0.0
            });
        let head_z = self.geometry.position(ParticleKind::Head).z;
        let head_vz = self.geometry.velocity_m_s[ParticleKind::Head.index()].z;
        let lowest = head_z - grow * head_vz.abs() - StepControl::DISTANCE_MARGIN_M;
        let sinks = !(lowest >= self.fall_head_height_m());
        // MODEL.md §3.2: at a waypoint the reference turns at once, and the
        // heading then turns towards it at its rate. A coarse step holds the
        // reference's direction and the planes' axes through the window, an
        // error of the order of the step (on the evacuation's corners, a hip
        // 1.5 mm off at 5 ms and 0.3 mm at 1 ms: a contact 1.8 ms late).
        let turns = self.state.mode == OperatorMode::Walking
            && (self
                .route
                .corner_within(grow * self.route.walking_speed_m_s() + StepControl::DISTANCE_MARGIN_M)
                || self.route.heading_target_rad().is_some_and(|target| {
                    heading_error_rad(target, self.state.heading_rad).abs() > Self::TURN_EPSILON_RAD
                }));
        sets_off || arrives || tilts || steps_out || saturates || sinks || turns
    }

    /// MODEL.md §3.4: the head height below which the body has fallen, m.
    fn fall_head_height_m(&self) -> f64 {
        self.body.fall_head_height_fraction * self.body.standing_head_height_m()
    }

    /// MODEL.md §3.4: past the fall angle in either plane, or the head below
    /// its fraction of standing height.
    fn has_fallen(&self) -> bool {
        let limit = self.body.fall_angle_deg.to_radians();
        let tilted = [self.state.sagittal, self.state.frontal]
            .iter()
            .any(|p| p.theta1_rad.abs() > limit || p.theta2_rad.abs() > limit);
        let head_z = self.geometry.position(ParticleKind::Head).z;
        // NaN must count as fallen rather than upright.
        let low = !(head_z >= self.fall_head_height_m());
        tilted || low
    }
}

/// How far the heading must turn to face `target_rad`, rad, in [−π, π).
fn heading_error_rad(target_rad: f64, heading_rad: f64) -> f64 {
    (target_rad - heading_rad + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}
