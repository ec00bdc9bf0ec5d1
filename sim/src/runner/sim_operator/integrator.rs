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

    /// One step of Heun's method (the explicit trapezoidal rule) over a
    /// coarse step without contact (docs/step-control.md). Its error is of
    /// second order in the step: at 1e-3 s well below the first-order error
    /// of semi-implicit Euler at the contact step, so the coarse steps do not
    /// carry an error into the contacts and falls that follow them.
    pub(super) fn integrate_coarse(&mut self, ctx: &StepContext, floor_end_m_s2: DVec3) {
        let h = ctx.dt_secs;
        let none = [[0.0; 3]; 2];
        let start = self.state.clone();
        let r0 = self.rates(ctx, &start, &self.trig, &self.reference, ctx.floor_m_s2, &none);
        // The predictor, explicit Euler: positions with the old velocities.
        let mut end = start.clone();
        drift(&mut end, h);
        kick(&mut end, &r0, h);
        // The reference moves on at its speed over the step.
        let reference = RouteReference {
            position_m: self.reference.position_m + self.reference.velocity_m_s * h,
            velocity_m_s: self.reference.velocity_m_s,
        };
        // The heading turns only between steps, so `end` keeps this one's axes.
        let mut end_trig = self.trig;
        end_trig.update(&end);
        let r1 = self.rates(ctx, &end, &end_trig, &reference, floor_end_m_s2, &none);
        self.control = r0.control;
        let half = 0.5 * h;
        self.state.cop_m = start.cop_m + (start.cop_velocity_m_s + end.cop_velocity_m_s) * half;
        self.state.cop_velocity_m_s = start.cop_velocity_m_s + (r0.cop_m_s2 + r1.cop_m_s2) * half;
        for plane in Plane::ALL {
            let i = plane.index();
            let (s, e) = (*start.plane(plane), *end.plane(plane));
            let p = self.state.plane_mut(plane);
            p.theta1_rad = s.theta1_rad + (s.theta1_rate_rad_s + e.theta1_rate_rad_s) * half;
            p.theta2_rad = s.theta2_rad + (s.theta2_rate_rad_s + e.theta2_rate_rad_s) * half;
            p.theta1_rate_rad_s = s.theta1_rate_rad_s + (r0.angular_rad_s2[i][0] + r1.angular_rad_s2[i][0]) * half;
            p.theta2_rate_rad_s = s.theta2_rate_rad_s + (r0.angular_rad_s2[i][1] + r1.angular_rad_s2[i][1]) * half;
        }
    }

    /// Moves the velocities by `secs` along their accelerations.
    ///
    /// Semi-implicit Euler is leapfrog in disguise: after a contact step the
    /// positions are at the step's end but the velocities half a step before
    /// it. Heun's method takes both at the same instant. So a coarse step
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
