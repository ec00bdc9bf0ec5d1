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
}

impl ContactForce {
    /// The total force on the first particle, N.
    pub fn total_n(&self) -> DVec3 {
        self.normal_n + self.tangential_n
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
        }
    }

    /// The force on the first particle of a contact with overlap `overlap_m`
    /// along the unit normal `n` (pointing from the second party to the
    /// first), where the second moves at `v_rel` relative to the first.
    ///
    /// `spring_m` is the tangential spring `δt`: carried over from the last
    /// step, rotated into the current tangent plane, extended by `v_t dt` and,
    /// while sliding, rescaled so that `Kt δt + Ct v_t` equals the Coulomb cap.
    pub fn force(
        &self,
        overlap_m: f64,
        n: DVec3,
        v_rel_m_s: DVec3,
        dt_secs: f64,
        spring_m: &mut DVec3,
    ) -> ContactForce {
        let v_n = v_rel_m_s.dot(n);
        let v_t = v_rel_m_s - n * v_n;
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
        let mut spring = rotated + v_t * dt_secs;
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
        }
    }
}

fn harmonic(a: f64, b: f64) -> f64 {
    if a + b > 0.0 { 2.0 * a * b / (a + b) } else { 0.0 }
}
