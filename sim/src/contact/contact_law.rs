use glam::DVec3;

use super::{Damping, PairParams};

/// The spring-dashpot law of one contact, with its constants resolved for the
/// pair (MODEL.md §4, paper eqs. 9-10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLaw {
    /// `Kn`, N/m.
    pub kn: f64,
    /// `Kt`, N/m.
    pub kt: f64,
    /// `Cn`, N·s/m.
    pub cn: f64,
    /// `Ct`, N·s/m.
    pub ct: f64,
    /// `μ`.
    pub friction: f64,
    /// The pair's effective mass, kg (infinite for two obstacles, which never meet).
    pub mass_kg: f64,
}

/// The force of one contact in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactForce {
    /// Normal force on the first particle, N (never pulling: `f_n · n ≥ 0`).
    pub normal_n: DVec3,
    /// Tangential force on the first particle, N.
    pub tangential_n: DVec3,
    /// Whether the Coulomb cap acted.
    pub sliding: bool,
    /// In the first step of a contact, how long before the step the
    /// particles began to overlap, s (zero afterwards).
    pub onset_secs: f64,
}

impl ContactForce {
    /// The total force on the first particle, N.
    pub fn total_n(&self) -> DVec3 {
        self.normal_n + self.tangential_n
    }

    /// The force to apply over a step of `dt_secs`: the total force, and in
    /// a contact's first step also the impulse of the `τ` before the step in
    /// which the particles already overlapped, so that the contact's
    /// impulse does not depend on where its onset falls within a step.
    pub fn applied_n(&self, dt_secs: f64) -> DVec3 {
        self.total_n() * (1.0 + self.onset_secs / dt_secs)
    }
}

impl ContactLaw {
    /// The law for a pair with stiffnesses `(kn_a, kt_a)`, `(kn_b, kt_b)` and
    /// effective mass `mass_kg`. Unlike stiffnesses combine by harmonic mean,
    /// so a like pair gets the table's value.
    pub fn for_pair(kn_a: f64, kt_a: f64, kn_b: f64, kt_b: f64, mass_kg: f64, pair: &PairParams) -> Self {
        let kn = harmonic(kn_a, kn_b);
        let kt = harmonic(kt_a, kt_b);
        Self::new(kn, kt, mass_kg, pair)
    }

    /// The law for a particle with stiffnesses `kn`, `kt` against something
    /// infinitely heavy (an obstacle, the floor, a body lying on the floor).
    pub fn new(kn: f64, kt: f64, mass_kg: f64, pair: &PairParams) -> Self {
        let (cn, ct) = match pair.damping {
            Damping::Ratio(zeta) => (2.0 * zeta * (kn * mass_kg).sqrt(), 2.0 * zeta * (kt * mass_kg).sqrt()),
            Damping::Coefficients {
                normal_n_s_per_m,
                tangential_n_s_per_m,
            } => (normal_n_s_per_m, tangential_n_s_per_m),
        };
        Self {
            kn,
            kt,
            cn,
            ct,
            friction: pair.friction,
            mass_kg,
        }
    }

    /// The force on the first particle of a contact with overlap `overlap_m`
    /// along the unit normal `n` (pointing from the second party to the
    /// first), where the second moves at `v_rel` relative to the first.
    ///
    /// `spring_m` is the tangential spring `δt`: carried over from the last
    /// step, rotated into the current tangent plane, extended by `v_t dt` and,
    /// while sliding, rescaled so that `Kt δt + Ct v_t` equals the Coulomb cap.
    ///
    /// `onset` marks the first step of a contact. The particles began to
    /// overlap `τ = δn / v_n` before the step, time in which the contact
    /// would already have slowed them by `Cn v_n τ / m`; the force of that
    /// first step is taken at that slowed velocity, and the tangential spring
    /// grows over `τ` rather than a whole step. `τ` is returned so the caller
    /// can also apply the impulse the contact missed before the step (see
    /// [`ContactForce::applied_n`]). Without this, the peak (which comes in
    /// the first steps) depends on where the onset falls within a step by up
    /// to `Kn v_n dt` (MODEL.md §6: peaks must not move by 2 % when the step
    /// is halved).
    pub fn force(
        &self,
        overlap_m: f64,
        n: DVec3,
        v_rel_m_s: DVec3,
        dt_secs: f64,
        onset: bool,
        spring_m: &mut DVec3,
    ) -> ContactForce {
        let mut v_n = v_rel_m_s.dot(n);
        let v_t = v_rel_m_s - n * v_n;
        let mut spring_secs = dt_secs;
        let mut onset_secs = 0.0;
        if onset && v_n > 0.0 {
            let tau = (overlap_m / v_n).min(dt_secs);
            spring_secs = tau;
            onset_secs = tau;
            if self.mass_kg.is_finite() && self.mass_kg > 0.0 {
                v_n -= self.cn * v_n * tau / self.mass_kg;
            }
        }
        let normal_magnitude = (self.kn * overlap_m + self.cn * v_n).max(0.0);
        let normal_n = n * normal_magnitude;

        let previous = *spring_m;
        let in_plane = previous - n * previous.dot(n);
        let in_plane_len = in_plane.length();
        // Rotating keeps the spring's length, so the stored energy survives a
        // turning normal.
        let rotated = if in_plane_len > 0.0 {
            in_plane * (previous.length() / in_plane_len)
        } else {
            DVec3::ZERO
        };
        let mut spring = rotated + v_t * spring_secs;
        let mut tangential_n = spring * self.kt + v_t * self.ct;
        let cap = self.friction * normal_magnitude;
        let magnitude = tangential_n.length();
        let sliding = magnitude > cap;
        if sliding {
            tangential_n = if magnitude > 0.0 {
                tangential_n * (cap / magnitude)
            } else {
                DVec3::ZERO
            };
            spring = if self.kt > 0.0 {
                (tangential_n - v_t * self.ct) / self.kt
            } else {
                DVec3::ZERO
            };
        }
        *spring_m = spring;
        ContactForce {
            normal_n,
            tangential_n,
            sliding,
            onset_secs,
        }
    }
}

fn harmonic(a: f64, b: f64) -> f64 {
    if a + b > 0.0 { 2.0 * a * b / (a + b) } else { 0.0 }
}
