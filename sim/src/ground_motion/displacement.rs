//! Floor displacement from the acceleration record, by baseline-corrected double integration.

use glam::DVec3;

use super::GroundMotion;

/// The floor's displacement relative to where it stood before the shaking,
/// on the record's time grid (MODEL.md §1, §5), m.
///
/// Obtained from the acceleration by double integration with baseline
/// correction, the standard way to recover displacement from strong-motion
/// records, whose small baseline offsets would otherwise integrate into
/// metres of drift:
///
/// 1. velocity by integrating the piecewise-linear acceleration that
///    [`GroundMotion::acceleration_at`] samples (trapezoidal rule, exact for
///    it), starting at rest;
/// 2. the least-squares polynomial `b1 t + b2 t²` (no constant term, so the
///    floor still starts at rest) is removed from the velocity;
/// 3. displacement by integrating that velocity (trapezoidal rule), starting
///    at zero;
/// 4. the least-squares polynomial `c1 t + c2 t² + c3 t³` is removed from the
///    displacement, and then the straight line `d(T) t / T` so that the floor
///    ends exactly where it started.
///
/// After the record the floor is still: the displacement stays at zero. It is
/// for showing the motion (the recording's absolute view), not for physics:
/// the simulation only ever uses the acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundDisplacement {
    /// Sampling interval, s: the record's.
    pub dt_secs: f64,
    /// m, axes [x, y, z] as the record's components; sample `i` is at
    /// `t = i · dt_secs`. One sample longer than the longest component: the
    /// record ramps to zero acceleration over one interval after its last
    /// sample, so the last displacement is where that ramp ends.
    pub components_m: [Vec<f64>; 3],
}

impl GroundDisplacement {
    /// The baseline-corrected displacement of a record (see the type's docs).
    ///
    /// An empty record, or one with an invalid interval, gives a floor that
    /// never moves.
    pub fn of(motion: &GroundMotion) -> Self {
        let dt = motion.dt_secs;
        if !(dt > 0.0 && dt.is_finite()) || motion.len_samples() == 0 {
            return Self {
                dt_secs: if dt > 0.0 && dt.is_finite() { dt } else { 1.0 },
                components_m: [vec![0.0], vec![0.0], vec![0.0]],
            };
        }
        // One sample past the end: the ramp to zero of `acceleration_at`.
        let n = motion.len_samples() + 1;
        let components_m = motion.components_m_s2.each_ref().map(|c| {
            let a: Vec<f64> = (0..n).map(|i| c.get(i).copied().unwrap_or(0.0)).collect();
            corrected_displacement(&a, dt)
        });
        Self {
            dt_secs: dt,
            components_m,
        }
    }

    /// Displacement at time `t_secs`, m, by linear interpolation; zero before
    /// the record and after it. Never panics; NaN gives zero.
    pub fn at(&self, t_secs: f64) -> DVec3 {
        if !(t_secs >= 0.0) {
            return DVec3::ZERO;
        }
        let pos = t_secs / self.dt_secs;
        if !pos.is_finite() {
            return DVec3::ZERO;
        }
        let i = pos.floor() as usize;
        let frac = pos - pos.floor();
        let at = |c: &Vec<f64>| match (c.get(i), c.get(i.wrapping_add(1))) {
            (Some(&d0), Some(&d1)) => d0 + frac * (d1 - d0),
            (Some(&d0), None) => d0,
            _ => c.last().copied().unwrap_or(0.0),
        };
        let [x, y, z] = &self.components_m;
        DVec3::new(at(x), at(y), at(z))
    }

    /// Length in samples.
    pub fn len_samples(&self) -> usize {
        self.components_m.iter().map(Vec::len).max().unwrap_or(0)
    }

    /// Largest horizontal distance from the starting point, m.
    pub fn peak_horizontal_m(&self) -> f64 {
        let [x, y, _] = &self.components_m;
        x.iter().zip(y).map(|(x, y)| x.hypot(*y)).fold(0.0, f64::max)
    }
}

/// Steps 1-4 of [`GroundDisplacement`] for one component.
fn corrected_displacement(a: &[f64], dt: f64) -> Vec<f64> {
    let n = a.len();
    let duration = (n - 1) as f64 * dt;
    // Normalised time keeps the normal equations well conditioned.
    let tau: Vec<f64> = (0..n).map(|i| i as f64 * dt / duration.max(dt)).collect();

    let mut v = vec![0.0; n];
    for i in 1..n {
        v[i] = v[i - 1] + 0.5 * (a[i - 1] + a[i]) * dt;
    }
    remove_polynomial(&mut v, &tau, 2);

    let mut d = vec![0.0; n];
    for i in 1..n {
        d[i] = d[i - 1] + 0.5 * (v[i - 1] + v[i]) * dt;
    }
    remove_polynomial(&mut d, &tau, 3);
    let end = d[n - 1];
    for (d, t) in d.iter_mut().zip(&tau) {
        *d -= end * t;
    }
    d
}

/// Subtracts from `y` its least-squares fit by `c1 τ + … + c_order τ^order`
/// (no constant term, so `y(0)` is kept).
fn remove_polynomial(y: &mut [f64], tau: &[f64], order: usize) {
    const MAX: usize = 3;
    let order = order.min(MAX);
    let mut normal = [[0.0; MAX]; MAX];
    let mut rhs = [0.0; MAX];
    for (&t, &y) in tau.iter().zip(y.iter()) {
        let mut basis = [0.0; MAX];
        let mut p = t;
        for b in basis.iter_mut().take(order) {
            *b = p;
            p *= t;
        }
        for r in 0..order {
            rhs[r] += basis[r] * y;
            for c in 0..order {
                normal[r][c] += basis[r] * basis[c];
            }
        }
    }
    let Some(coefficients) = solve(normal, rhs, order) else {
        return;
    };
    for (y, &t) in y.iter_mut().zip(tau) {
        let mut p = t;
        for c in coefficients.iter().take(order) {
            *y -= c * p;
            p *= t;
        }
    }
}

/// Gaussian elimination with partial pivoting on the leading `n × n` block;
/// `None` when singular (too few samples for the fit).
fn solve<const M: usize>(mut m: [[f64; M]; M], mut b: [f64; M], n: usize) -> Option<[f64; M]> {
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if !(m[pivot][col].abs() > 1e-12) {
            return None;
        }
        m.swap(col, pivot);
        b.swap(col, pivot);
        for row in col + 1..n {
            let f = m[row][col] / m[col][col];
            for k in col..n {
                m[row][k] -= f * m[col][k];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; M];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| m[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / m[row][row];
    }
    Some(x)
}
