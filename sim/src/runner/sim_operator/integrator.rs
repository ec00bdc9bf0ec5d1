use glam::{DVec2, DVec3};

use super::{SimOperator, StepContext};
use crate::control::ControlOutput;
use crate::operator::{
    OperatorState, OperatorTrig, ParticleGeometry, Plane, PlaneForces, plane_accelerations_with_trig,
};
use crate::walking::RouteReference;

/// The accelerations of an operator's state, and the control behind them.
struct Rates {
    cop_m_s2: DVec2,
    /// `[θ̈1, θ̈2]` of each plane, sagittal first, rad/s².
    angular_rad_s2: [[f64; 2]; 2],
    control: [ControlOutput; 2],
}

impl SimOperator {
    /// One semi-implicit Euler step of both planes (MODEL.md §2.1-2.3, §6):
    /// the contact step.
    pub(super) fn integrate(&mut self, ctx: &StepContext, forces_n: &[DVec3; 3]) {
        // Most steps have no contact, and then no need of the Jacobian.
        let generalised = if forces_n.iter().all(|f| *f == DVec3::ZERO) {
            [[0.0; 3]; 2]
        } else {
            let geometry = ParticleGeometry::with_trig(&self.body, &self.state, &self.trig);
            ctx.formulation
                .generalised_forces(&self.body, &self.state, &geometry, forces_n)
        };
        let rates = self.rates(
            ctx,
            &self.state,
            &self.trig,
            &self.reference,
            ctx.floor_m_s2,
            &generalised,
        );
        self.control = rates.control;
        // Velocities first, then positions with the new velocities.
        kick(&mut self.state, &rates, ctx.dt_secs);
        drift(&mut self.state, ctx.dt_secs);
    }

    /// One step of the classical fourth-order Runge-Kutta method over a
    /// coarse step without contact (docs/step-control.md): four evaluations
    /// of the equations, at the start, twice at the middle and at the end,
    /// with the floor's acceleration at each (records are linear between
    /// samples, MODEL.md §5) and the reference moved on at its speed.
    ///
    /// Its error is of fourth order in the step: at 5e-3 s, where the
    /// fastest closed-loop pole (about 33 s⁻¹, MODEL.md §3.1) gives
    /// `h·λ ≈ 0.17`, far below the first-order error of semi-implicit Euler
    /// at the contact step, and below Heun's method at 1e-3 s, which it
    /// replaced: two evaluations per millisecond became 0.8, and a fifth as
    /// many windows.
    pub(super) fn integrate_coarse(&mut self, ctx: &StepContext, floor_mid_m_s2: DVec3, floor_end_m_s2: DVec3) {
        let h = ctx.dt_secs;
        let none = [[0.0; 3]; 2];
        let start = self.state.clone();
        let reference_at = |t: f64| RouteReference {
            position_m: self.reference.position_m + self.reference.velocity_m_s * t,
            velocity_m_s: self.reference.velocity_m_s,
        };
        let mid_reference = reference_at(0.5 * h);
        let r1 = self.rates(ctx, &start, &self.trig, &self.reference, ctx.floor_m_s2, &none);
        // The heading turns only between steps, so every stage keeps its axes.
        let mut trig = self.trig;
        let y2 = stage(&start, &start, &r1, 0.5 * h);
        trig.update(&y2);
        let r2 = self.rates(ctx, &y2, &trig, &mid_reference, floor_mid_m_s2, &none);
        let y3 = stage(&start, &y2, &r2, 0.5 * h);
        trig.update(&y3);
        let r3 = self.rates(ctx, &y3, &trig, &mid_reference, floor_mid_m_s2, &none);
        let y4 = stage(&start, &y3, &r3, h);
        trig.update(&y4);
        let r4 = self.rates(ctx, &y4, &trig, &reference_at(h), floor_end_m_s2, &none);
        self.control = r1.control;
        let w = h / 6.0;
        let sum = |a: f64, b: f64, c: f64, d: f64| (a + 2.0 * (b + c) + d) * w;
        let v = |y: &OperatorState| y.cop_velocity_m_s;
        let st = &mut self.state;
        st.cop_m = start.cop_m + (v(&start) + 2.0 * (v(&y2) + v(&y3)) + v(&y4)) * w;
        st.cop_velocity_m_s =
            start.cop_velocity_m_s + (r1.cop_m_s2 + 2.0 * (r2.cop_m_s2 + r3.cop_m_s2) + r4.cop_m_s2) * w;
        for plane in Plane::ALL {
            let i = plane.index();
            let [s, a, b, c] = [&start, &y2, &y3, &y4].map(|y| *y.plane(plane));
            let p = st.plane_mut(plane);
            p.theta1_rad = s.theta1_rad
                + sum(
                    s.theta1_rate_rad_s,
                    a.theta1_rate_rad_s,
                    b.theta1_rate_rad_s,
                    c.theta1_rate_rad_s,
                );
            p.theta2_rad = s.theta2_rad
                + sum(
                    s.theta2_rate_rad_s,
                    a.theta2_rate_rad_s,
                    b.theta2_rate_rad_s,
                    c.theta2_rate_rad_s,
                );
            let acc = |k: usize| {
                sum(
                    r1.angular_rad_s2[i][k],
                    r2.angular_rad_s2[i][k],
                    r3.angular_rad_s2[i][k],
                    r4.angular_rad_s2[i][k],
                )
            };
            p.theta1_rate_rad_s = s.theta1_rate_rad_s + acc(0);
            p.theta2_rate_rad_s = s.theta2_rate_rad_s + acc(1);
        }
    }

    /// Moves the velocities by `secs` along their accelerations.
    ///
    /// Semi-implicit Euler is leapfrog in disguise: after a contact step the
    /// positions are at the step's end but the velocities half a step before
    /// it. Runge-Kutta takes both at the same instant. So a coarse step
    /// after contact steps first moves the velocities on by half a contact
    /// step, and a contact step after a coarse one moves them back; left out,
    /// each switch would be an error of the order of the contact step.
    pub(super) fn shift_velocities(&mut self, ctx: &StepContext, secs: f64) {
        let none = [[0.0; 3]; 2];
        let r = self.rates(ctx, &self.state, &self.trig, &self.reference, ctx.floor_m_s2, &none);
        kick(&mut self.state, &r, secs);
    }

    /// MODEL.md §2.1-2.3 and §3.1: the accelerations of `state` under the
    /// balance control, the floor's motion and generalised contact forces.
    fn rates(
        &self,
        ctx: &StepContext,
        state: &OperatorState,
        trig: &OperatorTrig,
        reference: &RouteReference,
        floor_m_s2: DVec3,
        generalised: &[[f64; 3]; 2],
    ) -> Rates {
        let gravity = if ctx.vertical_motion {
            self.body.gravity_m_s2 + floor_m_s2.z
        } else {
            self.body.gravity_m_s2
        };
        let controlled = state.mode.is_controlled();
        let mut rates = Rates {
            cop_m_s2: DVec2::ZERO,
            angular_rad_s2: [[0.0; 2]; 2],
            control: [ControlOutput::default(); 2],
        };
        for plane in Plane::ALL {
            let i = plane.index();
            let e = match plane {
                Plane::Sagittal => trig.forward,
                Plane::Frontal => trig.left(),
            };
            let xi = state.cop_m.dot(e);
            let xi_dot = state.cop_velocity_m_s.dot(e);
            let ps = *state.plane(plane);
            let control = if controlled {
                let x = [
                    xi,
                    ps.theta1_rad,
                    ps.theta2_rad,
                    xi_dot,
                    ps.theta1_rate_rad_s,
                    ps.theta2_rate_rad_s,
                ];
                let r = [
                    reference.position_m.dot(e),
                    0.0,
                    0.0,
                    reference.velocity_m_s.dot(e),
                    0.0,
                    0.0,
                ];
                self.controllers[i].control(&x, &r)
            } else {
                ControlOutput::default()
            };
            rates.control[i] = control;
            let plane_forces = PlaneForces {
                cart_force_n: control.cart_force_n,
                hip_torque_n_m: control.hip_torque_n_m,
                generalised: generalised[i],
            };
            let floor = floor_m_s2.x * e.x + floor_m_s2.y * e.y;
            let a = plane_accelerations_with_trig(
                &self.coefficients[i],
                ctx.kinetic_energy,
                &ps,
                &trig.planes[i],
                xi_dot,
                floor,
                gravity,
                &plane_forces,
            );
            rates.cop_m_s2 += e * a.xi_m_s2;
            rates.angular_rad_s2[i] = [a.theta1_rad_s2, a.theta2_rad_s2];
        }
        rates
    }
}

/// A Runge-Kutta stage: `start` moved on by `secs` at the velocities of
/// `slope` and the accelerations `rates`.
fn stage(start: &OperatorState, slope: &OperatorState, rates: &Rates, secs: f64) -> OperatorState {
    let mut y = start.clone();
    y.cop_m += slope.cop_velocity_m_s * secs;
    y.cop_velocity_m_s += rates.cop_m_s2 * secs;
    for plane in Plane::ALL {
        let (v, [a1, a2]) = (*slope.plane(plane), rates.angular_rad_s2[plane.index()]);
        let p = y.plane_mut(plane);
        p.theta1_rad += v.theta1_rate_rad_s * secs;
        p.theta2_rad += v.theta2_rate_rad_s * secs;
        p.theta1_rate_rad_s += a1 * secs;
        p.theta2_rate_rad_s += a2 * secs;
    }
    y
}

/// Moves every velocity on by `secs` at the accelerations `rates`.
fn kick(state: &mut OperatorState, rates: &Rates, secs: f64) {
    state.cop_velocity_m_s += rates.cop_m_s2 * secs;
    for plane in Plane::ALL {
        let [a1, a2] = rates.angular_rad_s2[plane.index()];
        let p = state.plane_mut(plane);
        p.theta1_rate_rad_s += a1 * secs;
        p.theta2_rate_rad_s += a2 * secs;
    }
}

/// Moves every position on by `secs` at the velocities of `state`.
fn drift(state: &mut OperatorState, secs: f64) {
    state.cop_m += state.cop_velocity_m_s * secs;
    for plane in Plane::ALL {
        let p = state.plane_mut(plane);
        p.theta1_rad += p.theta1_rate_rad_s * secs;
        p.theta2_rad += p.theta2_rate_rad_s * secs;
    }
}
