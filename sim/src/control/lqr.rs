use nalgebra::{Complex, DMatrix, SMatrix, SVector};

use super::{ControlError, LinearPlane};

/// A solved continuous-time LQR problem for one plane (MODEL.md §3.1).
#[derive(Clone, Debug, PartialEq)]
pub struct Lqr {
    /// The stabilising solution `P` of `AᵀP + PA − PBR⁻¹BᵀP + Q = 0`.
    pub p: SMatrix<f64, 6, 6>,
    /// The gains `K = R⁻¹BᵀP`, so that `u = −K x`.
    pub k: SMatrix<f64, 2, 6>,
    /// The Riccati residual relative to the size of its terms:
    /// `‖AᵀP + PA − PSP + Q‖_F / (‖AᵀP‖_F + ‖PA‖_F + ‖PSP‖_F + ‖Q‖_F)`.
    /// Relative to `‖Q‖` alone it would be rounding noise for weights far
    /// from the defaults, where the terms are many times `‖Q‖`.
    pub relative_residual: f64,
    /// Eigenvalues of `A − BK`, s⁻¹.
    pub closed_loop_eigenvalues: Vec<Complex<f64>>,
}

impl Lqr {
    /// Solves the LQR problem of `plane` with diagonal weights, and checks the
    /// answer: a small Riccati residual and a stable closed loop.
    pub fn solve(plane: &LinearPlane, q_diag: &[f64; 6], r_diag: &[f64; 2]) -> Result<Self, ControlError> {
        let bad =
            q_diag.iter().any(|w| !w.is_finite() || *w < 0.0) || r_diag.iter().any(|w| !w.is_finite() || *w <= 0.0);
        if bad {
            return Err(ControlError::BadWeights {
                q: q_diag.to_vec(),
                r: r_diag.to_vec(),
            });
        }
        let q = SMatrix::<f64, 6, 6>::from_diagonal(&SVector::from(*q_diag));
        let r_inv = SMatrix::<f64, 2, 2>::from_diagonal(&SVector::from(r_diag.map(|w| 1.0 / w)));
        let s = plane.b * r_inv * plane.b.transpose();
        let p = solve_care(&plane.a, &s, &q)?;
        let relative_residual = care_residual(&plane.a, &s, &q, &p);
        if !(relative_residual < 1e-9) {
            return Err(ControlError::NoSolution {
                residual: relative_residual,
            });
        }
        let k = r_inv * plane.b.transpose() * p;
        let closed_loop_eigenvalues = closed_loop_eigenvalues(plane, &k);
        let real_part = closed_loop_eigenvalues
            .iter()
            .map(|e| e.re)
            .fold(f64::NEG_INFINITY, f64::max);
        if !(real_part < 0.0) {
            return Err(ControlError::Unstable { real_part });
        }
        Ok(Self {
            p,
            k,
            relative_residual,
            closed_loop_eigenvalues,
        })
    }
}

/// Eigenvalues of `A − BK`, s⁻¹.
pub fn closed_loop_eigenvalues(plane: &LinearPlane, k: &SMatrix<f64, 2, 6>) -> Vec<Complex<f64>> {
    let closed = plane.a - plane.b * k;
    closed.complex_eigenvalues().iter().copied().collect()
}

/// The residual of `AᵀP + PA − PSP + Q = 0` relative to the size of its
/// terms, with `S = BR⁻¹Bᵀ`.
fn care_residual(
    a: &SMatrix<f64, 6, 6>,
    s: &SMatrix<f64, 6, 6>,
    q: &SMatrix<f64, 6, 6>,
    p: &SMatrix<f64, 6, 6>,
) -> f64 {
    let (atp, pa, psp) = (a.transpose() * p, p * a, p * s * p);
    let scale = atp.norm() + pa.norm() + psp.norm() + q.norm();
    (atp + pa - psp + q).norm() / scale.max(f64::MIN_POSITIVE)
}

/// The stabilising solution of the continuous algebraic Riccati equation
/// `AᵀP + PA − PSP + Q = 0`.
///
/// The matrix sign function of the Hamiltonian gives its stable invariant
/// subspace, and so a first `P`; Newton-Kleinman steps (one Lyapunov solve
/// each) then polish it to machine precision, because the sign iteration
/// alone loses digits when `Q` and `S` differ by many orders of magnitude, as
/// they do here.
pub fn solve_care(
    a: &SMatrix<f64, 6, 6>,
    s: &SMatrix<f64, 6, 6>,
    q: &SMatrix<f64, 6, 6>,
) -> Result<SMatrix<f64, 6, 6>, ControlError> {
    const N: usize = 6;
    let fail = |residual: f64| ControlError::NoSolution { residual };
    let mut h = DMatrix::<f64>::zeros(2 * N, 2 * N);
    h.view_mut((0, 0), (N, N)).copy_from(a);
    h.view_mut((0, N), (N, N)).copy_from(&(-s));
    h.view_mut((N, 0), (N, N)).copy_from(&(-q));
    h.view_mut((N, N), (N, N)).copy_from(&(-a.transpose()));

    let mut z = h;
    let mut last_change = f64::INFINITY;
    for _ in 0..100 {
        let inv = z.clone().try_inverse().ok_or_else(|| fail(f64::INFINITY))?;
        // Determinant scaling makes the iteration converge in a few dozen steps.
        let det = z.determinant().abs();
        let c = if det.is_finite() && det > 0.0 {
            det.powf(1.0 / (2 * N) as f64)
        } else {
            1.0
        };
        let next = (&z / c + &inv * c) * 0.5;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        last_change = change;
        // The iteration stalls at rounding level, which varies with the
        // conditioning; the Newton steps below polish what it leaves.
        if change < 1e-12 {
            break;
        }
    }
    if !(last_change < 1e-6) {
        return Err(fail(f64::INFINITY));
    }
    // W [I; P] = −[I; P]  ⇒  [W12; W22 + I] P = −[W11 + I; W21].
    let identity = DMatrix::<f64>::identity(N, N);
    let mut lhs = DMatrix::<f64>::zeros(2 * N, N);
    lhs.view_mut((0, 0), (N, N)).copy_from(&z.view((0, N), (N, N)));
    lhs.view_mut((N, 0), (N, N))
        .copy_from(&(z.view((N, N), (N, N)) + &identity));
    let mut rhs = DMatrix::<f64>::zeros(2 * N, N);
    rhs.view_mut((0, 0), (N, N))
        .copy_from(&(z.view((0, 0), (N, N)) + &identity));
    rhs.view_mut((N, 0), (N, N)).copy_from(&z.view((N, 0), (N, N)));
    let solution = lhs
        .svd(true, true)
        .solve(&(-rhs), 1e-14)
        .map_err(|_| fail(f64::INFINITY))?;
    let mut p = SMatrix::<f64, 6, 6>::from_fn(|i, j| solution[(i, j)]);
    p = (p + p.transpose()) * 0.5;

    for _ in 0..8 {
        let closed = a - s * p;
        // Newton step: (A − SP)ᵀ P' + P' (A − SP) = −(Q + PSP).
        let next = solve_lyapunov(&closed, &(-(q + p * s * p))).ok_or_else(|| fail(f64::INFINITY))?;
        let change = (next - p).norm() / next.norm().max(f64::MIN_POSITIVE);
        p = (next + next.transpose()) * 0.5;
        if change < 1e-15 {
            break;
        }
    }
    if !p.iter().all(|v| v.is_finite()) {
        return Err(fail(f64::INFINITY));
    }
    Ok(p)
}

/// Solves `Fᵀ X + X F = C` through its Kronecker form, which at 36 unknowns
/// is cheaper to write and verify than Bartels-Stewart.
fn solve_lyapunov(f: &SMatrix<f64, 6, 6>, c: &SMatrix<f64, 6, 6>) -> Option<SMatrix<f64, 6, 6>> {
    const N: usize = 6;
    // vec(FᵀX + XF) = (I ⊗ Fᵀ + Fᵀ ⊗ I) vec(X), column-major vec.
    let mut big = DMatrix::<f64>::zeros(N * N, N * N);
    for i in 0..N {
        for j in 0..N {
            for k in 0..N {
                // (I ⊗ Fᵀ): block (j, j) is Fᵀ; entry row (j*N + i), col (j*N + k) = F[k][i].
                big[(j * N + i, j * N + k)] += f[(k, i)];
                // (Fᵀ ⊗ I): block (j, k) is F[k][j] I; entry row (j*N + i), col (k*N + i).
                big[(j * N + i, k * N + i)] += f[(k, j)];
            }
        }
    }
    let rhs = DMatrix::<f64>::from_column_slice(N * N, 1, c.as_slice());
    let x = big.lu().solve(&rhs)?;
    Some(SMatrix::<f64, 6, 6>::from_column_slice(x.as_slice()))
}
