//! LQR gains (MODEL.md §3.1): the Riccati solution is checked, not trusted.

use quakesway_sim::control::{LinearPlane, Lqr};
use quakesway_sim::operator::{Body, PlaneCoefficients, PlaneControl};

fn default_weights() -> ([f64; 6], [f64; 2]) {
    match PlaneControl::DEFAULT_LQR {
        PlaneControl::Lqr { q_diag, r_diag } => (q_diag, r_diag),
        _ => unreachable!(),
    }
}

#[test]
fn default_lqr_solves_the_riccati_equation_and_stabilises_both_planes() {
    let body = Body::default();
    let (q, r) = default_weights();
    for params in [&body.sagittal, &body.frontal] {
        let c = PlaneCoefficients::new(&body, params);
        let plane = LinearPlane::new(&c, body.gravity_m_s2);
        let lqr = Lqr::solve(&plane, &q, &r).expect("LQR");
        assert!(lqr.relative_residual < 1e-9, "residual {}", lqr.relative_residual);
        for e in &lqr.closed_loop_eigenvalues {
            assert!(e.re < 0.0, "unstable closed-loop eigenvalue {e}");
        }
        // Symmetric positive definite P.
        assert!((lqr.p - lqr.p.transpose()).norm() < 1e-9 * lqr.p.norm());
        assert!(lqr.p.symmetric_eigenvalues().iter().all(|v| *v > 0.0));
        let mut eig: Vec<_> = lqr.closed_loop_eigenvalues.clone();
        eig.sort_by(|a, b| b.re.total_cmp(&a.re));
        eprintln!("closed-loop eigenvalues: {eig:?}");
    }
}
