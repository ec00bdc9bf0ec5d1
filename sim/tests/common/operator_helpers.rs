//! Helpers for the operator, control, walking, runner and standing tests:
//! a seeded RNG, the paper's equations (1)-(3) coded independently of
//! `PlaneCoefficients`, scenario builders and per-step recording.
//!
//! Nothing here calls the simulator's own coefficient methods: the point of
//! these helpers is to be a second, independent reading of MODEL.md §2.1.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec2, DVec3};
use nalgebra::{Matrix3, SMatrix, Vector3};
use quakesway_sim::operator::{Body, OperatorState, Plane, PlaneControl, PlaneParams, PlaneState};
use quakesway_sim::runner::{EventKind, FallDirection, NullSink, Simulation, Summary};
use quakesway_sim::scenario::{
    GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, ResolvedScenario, Scaling, Scenario,
};

/// A tiny xorshift64* generator: seeded, deterministic, no crates.
#[derive(Clone, Debug)]
pub struct XorShift(u64);

impl XorShift {
    /// A generator from a non-zero seed.
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `[-a, a)`.
    pub fn sym(&mut self, a: f64) -> f64 {
        self.uniform(-a, a)
    }
}

/// `d1 … d11` and the passive parameters of one plane, recomputed from the
/// body's fields exactly as MODEL.md §2.1 writes them.
#[derive(Clone, Copy, Debug)]
pub struct Paper {
    pub d1: f64,
    pub d2: f64,
    pub d3: f64,
    pub d5: f64,
    pub d6: f64,
    /// `d7 / g`.
    pub d7g: f64,
    pub d9: f64,
    /// `d10 / g`.
    pub d10g: f64,
    pub d11: f64,
    pub j1: f64,
    pub j2: f64,
    pub mu_c: f64,
    pub mu_p: f64,
    pub k_p: f64,
}

impl Paper {
    pub fn new(b: &Body, plane: &PlaneParams) -> Self {
        let (mc, m1, mhip, m2, mhead) = (
            b.cart_mass_kg,
            b.leg_mass_kg,
            b.hip_mass_kg,
            b.trunk_mass_kg,
            b.head_mass_kg,
        );
        let (l1, cl1, l2, cl2) = (b.leg_com_m, b.leg_length_m, b.trunk_com_m, b.trunk_length_m);
        Self {
            d1: mc + m1 + mhip + m2 + mhead,
            d2: m1 * l1 + (mhip + m2 + mhead) * cl1,
            d3: m2 * l2 + mhead * cl2,
            d5: (m2 * l2 + mhead * cl2) * cl1,
            d6: m1 * l1 * l1 + cl1 * cl1 * (mhip + m2 + mhead),
            d7g: m1 * l1 + cl1 * (mhip + m2 + mhead),
            d9: m2 * l2 * l2 + mhead * cl2 * cl2,
            d10g: m2 * l2 + mhead * cl2,
            d11: mhip + m2 + mhead,
            j1: b.leg_inertia_kg_m2,
            j2: b.trunk_inertia_kg_m2,
            mu_c: plane.cart_viscosity_n_s_per_m,
            mu_p: plane.hip_viscosity_n_m_s_per_rad,
            k_p: plane.hip_spring_n_m_per_rad,
        }
    }

    /// `τp` of paper eq. 6.
    pub fn tau_p(&self, theta1: f64, theta2: f64) -> f64 {
        if theta2 - theta1 < 0.0 {
            self.k_p * (theta2 - theta1)
        } else {
            0.0
        }
    }
}

/// Everything one plane's equations take besides the state.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    /// `ξ̇`, m/s.
    pub xi_dot: f64,
    /// `ξ̈0`, m/s².
    pub floor: f64,
    /// Effective gravity, m/s².
    pub g: f64,
    /// `wf fc`, N.
    pub fc: f64,
    /// `τ`, N·m.
    pub tau: f64,
    /// `(Qξ, Qθ1, Qθ2)`.
    pub q: [f64; 3],
}

/// The terms of paper eqs. (1)-(3), each moved to the left-hand side
/// (`Σ terms = 0` when the accelerations are right). `acc` is
/// `(ξ̈, θ̈1, θ̈2)` with `ξ̈` relative to the floor.
pub fn equation_terms(c: &Paper, s: &PlaneState, u: &Inputs, acc: [f64; 3]) -> [Vec<f64>; 3] {
    let (t1, t2, w1, w2) = (s.theta1_rad, s.theta2_rad, s.theta1_rate_rad_s, s.theta2_rate_rad_s);
    let (s1, c1, s2, c2) = (t1.sin(), t1.cos(), t2.sin(), t2.cos());
    let a = u.floor + acc[0];
    let (th1dd, th2dd) = (acc[1], acc[2]);
    let d4 = c.d6 * c1 * c1 + c.j1;
    let d8 = c.d9 * c2 * c2 + c.j2;
    let d7 = c.d7g * u.g;
    let d10 = c.d10g * u.g;
    let tp = c.tau_p(t1, t2);
    let eq1 = vec![
        c.d1 * a,
        c.d2 * th1dd * c1,
        c.d3 * th2dd * c2,
        c.mu_c * u.xi_dot,
        -(c.d2 * w1 * w1 * s1),
        -(c.d3 * w2 * w2 * s2),
        -u.fc,
        -u.q[0],
    ];
    let eq2 = vec![
        c.d2 * c1 * a,
        d4 * th1dd,
        c.d5 * th2dd * c1 * c2,
        -tp,
        -(c.mu_p * (w2 - w1)),
        -(d7 * s1),
        -(c.d5 * w2 * w2 * c1 * s2),
        -(c.d6 * w1 * w1 * s1 * c1),
        u.tau,
        -u.q[1],
    ];
    let eq3 = vec![
        c.d3 * c2 * a,
        c.d5 * th1dd * c1 * c2,
        d8 * th2dd,
        tp,
        c.mu_p * (w2 - w1),
        -(c.d9 * w2 * w2 * s2 * c2),
        -(d10 * s2),
        -(c.d5 * w1 * w1 * s1 * c2),
        -u.tau,
        -u.q[2],
    ];
    [eq1, eq2, eq3]
}

/// `|Σ terms| / max |term|` of each equation.
pub fn relative_residuals(c: &Paper, s: &PlaneState, u: &Inputs, acc: [f64; 3]) -> [f64; 3] {
    equation_terms(c, s, u, acc).map(|terms| {
        let sum: f64 = terms.iter().sum();
        let big = terms.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
        if big == 0.0 { 0.0 } else { sum.abs() / big }
    })
}

/// `(ξ̈, θ̈1, θ̈2)` from eqs. (1)-(3), solved here with nalgebra's LU: a
/// second implementation to compare the simulator against.
pub fn paper_accelerations(c: &Paper, s: &PlaneState, u: &Inputs) -> [f64; 3] {
    // The equations are linear in the accelerations: M x + r(0) = 0 where the
    // columns of M are the terms' responses to unit accelerations.
    let r0 = sums(equation_terms(c, s, u, [-u.floor, 0.0, 0.0]));
    let mut m = Matrix3::zeros();
    for j in 0..3 {
        let mut unit = [-u.floor, 0.0, 0.0];
        unit[j] += 1.0;
        let rj = sums(equation_terms(c, s, u, unit));
        for i in 0..3 {
            m[(i, j)] = rj[i] - r0[i];
        }
    }
    let x = m.lu().solve(&(-Vector3::from(r0))).expect("mass matrix is regular");
    // x holds the absolute cart acceleration ξ̈0 + ξ̈ first.
    [x[0] - u.floor, x[1], x[2]]
}

fn sums(terms: [Vec<f64>; 3]) -> [f64; 3] {
    terms.map(|t| t.iter().sum())
}

/// The linearisation about upright of eqs. (1)-(3), `ẋ = A x + B u` with
/// `x = (ξ, θ1, θ2, ξ̇, θ̇1, θ̇2)`, built here from the `d`s; with
/// `hip_spring` the spring `τp = kp (θ2 − θ1)` counts as always on (the
/// arched-back side of the piecewise-linear model).
pub fn linearisation(c: &Paper, g: f64, hip_spring: bool) -> (SMatrix<f64, 6, 6>, SMatrix<f64, 6, 2>) {
    let m = Matrix3::new(c.d1, c.d2, c.d3, c.d2, c.d6 + c.j1, c.d5, c.d3, c.d5, c.d9 + c.j2);
    let kp = if hip_spring { c.k_p } else { 0.0 };
    // Generalised forces on the right-hand side, linear in (θ1, θ2).
    let stiffness = Matrix3::new(0.0, 0.0, 0.0, 0.0, c.d7g * g - kp, kp, 0.0, kp, c.d10g * g - kp);
    let damping = Matrix3::new(-c.mu_c, 0.0, 0.0, 0.0, -c.mu_p, c.mu_p, 0.0, c.mu_p, -c.mu_p);
    let input = SMatrix::<f64, 3, 2>::new(1.0, 0.0, 0.0, -1.0, 0.0, 1.0);
    let inv = m.try_inverse().unwrap();
    let mut a = SMatrix::<f64, 6, 6>::zeros();
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
    a.fixed_view_mut::<3, 3>(3, 0).copy_from(&(inv * stiffness));
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&(inv * damping));
    let mut b = SMatrix::<f64, 6, 2>::zeros();
    b.fixed_view_mut::<3, 2>(3, 0).copy_from(&(inv * input));
    (a, b)
}

/// The largest real part among the eigenvalues of `a`.
pub fn largest_real_eigenvalue(a: &SMatrix<f64, 6, 6>) -> f64 {
    a.complex_eigenvalues()
        .iter()
        .map(|e| e.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// One semi-implicit Euler step of an operator's state under paper eqs.
/// (1)-(3) with no control, floor acceleration `floor`, effective gravity `g`
/// and generalised forces `q` per plane (MODEL.md §2.2: `p̈ = ξ̈f e_f + ξ̈l e_l`,
/// velocities first, then positions; the heading does not change).
pub fn paper_step(body: &Body, s: &OperatorState, floor: DVec3, g: f64, q: [[f64; 3]; 2], dt: f64) -> OperatorState {
    let mut next = s.clone();
    let mut cop_acc = DVec2::ZERO;
    for plane in Plane::ALL {
        let e = s.axis(plane);
        let paper = Paper::new(body, body.plane(plane));
        let u = Inputs {
            xi_dot: s.cop_velocity_m_s.dot(e),
            floor: floor.x * e.x + floor.y * e.y,
            g,
            fc: 0.0,
            tau: 0.0,
            q: q[plane.index()],
        };
        let [xi_dd, a1, a2] = paper_accelerations(&paper, s.plane(plane), &u);
        cop_acc += e * xi_dd;
        let p = next.plane_mut(plane);
        p.theta1_rate_rad_s += a1 * dt;
        p.theta2_rate_rad_s += a2 * dt;
        p.theta1_rad += p.theta1_rate_rad_s * dt;
        p.theta2_rad += p.theta2_rate_rad_s * dt;
    }
    next.cop_velocity_m_s += cop_acc * dt;
    next.cop_m += next.cop_velocity_m_s * dt;
    next
}

/// The largest relative error of the velocity changes of `got` against
/// `want`, both one step on from `before` (the changes are `a dt`, so
/// comparing them checks the accelerations), and the largest absolute
/// difference of positions and angles.
pub fn step_mismatch(before: &OperatorState, got: &OperatorState, want: &OperatorState, dt: f64) -> (f64, f64) {
    let mut rel: f64 = 0.0;
    let mut change = |a: f64, b: f64, from: f64| {
        let (da, db) = (a - from, b - from);
        rel = rel.max((da - db).abs() / db.abs().max(1e-3 * dt));
    };
    for plane in Plane::ALL {
        let (g, w, b) = (got.plane(plane), want.plane(plane), before.plane(plane));
        change(g.theta1_rate_rad_s, w.theta1_rate_rad_s, b.theta1_rate_rad_s);
        change(g.theta2_rate_rad_s, w.theta2_rate_rad_s, b.theta2_rate_rad_s);
    }
    for axis in 0..2 {
        change(
            got.cop_velocity_m_s[axis],
            want.cop_velocity_m_s[axis],
            before.cop_velocity_m_s[axis],
        );
    }
    let mut abs: f64 = 0.0;
    for plane in Plane::ALL {
        let (g, w) = (got.plane(plane), want.plane(plane));
        abs = abs
            .max((g.theta1_rad - w.theta1_rad).abs())
            .max((g.theta2_rad - w.theta2_rad).abs());
    }
    abs = abs.max((got.cop_m - want.cop_m).length());
    (rel, abs)
}

/// A body with balance control off in both planes.
pub fn passive_body() -> Body {
    let mut body = Body::default();
    body.sagittal.control = PlaneControl::Off;
    body.frontal.control = PlaneControl::Off;
    body
}

/// The default LQR weights of MODEL.md §3.1.
pub fn default_weights() -> ([f64; 6], [f64; 2]) {
    match PlaneControl::DEFAULT_LQR {
        PlaneControl::Lqr { q_diag, r_diag } => (q_diag, r_diag),
        _ => unreachable!(),
    }
}

/// The repository's `data/ground-motions`.
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/ground-motions")
}

/// The repository's `scenarios`.
pub fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios")
}

/// The three K-NET AOM003 files, absolute.
pub fn knet_files() -> Vec<String> {
    ["NS", "EW", "UD"]
        .iter()
        .map(|c| {
            data_dir()
                .join(format!("knet-aom003-2018/AOM0031801241951.{c}"))
                .display()
                .to_string()
        })
        .collect()
}

/// The three El Centro 1940 AT2 files, absolute.
pub fn el_centro_files() -> Vec<String> {
    [
        "RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
        "RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
        "RSN6_IMPVALL.I_I-ELC-UP.AT2",
    ]
    .iter()
    .map(|f| data_dir().join("peer-elcentro-1940").join(f).display().to_string())
    .collect()
}

/// A record ground motion from absolute files.
pub fn record(files: Vec<String>, scale: Scaling) -> GroundMotionSpec {
    GroundMotionSpec {
        source: GroundMotionSource::Record { files, format: None },
        scale,
        axis_rotation_deg: 0.0,
        window_secs: None,
    }
}

/// A floor that does not move.
pub fn still() -> GroundMotionSpec {
    GroundMotionSpec {
        source: GroundMotionSource::Still,
        scale: Scaling::None,
        axis_rotation_deg: 0.0,
        window_secs: None,
    }
}

/// A fresh scratch directory for one test.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("operator_helpers")
        .join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes a plain CSV record (MODEL.md §5) of rows `[ax, ay, az]` in gal at
/// step `dt_secs`, and returns its absolute path.
pub fn write_csv(dir: &Path, name: &str, dt_secs: f64, rows_gal: &[[f64; 3]]) -> String {
    let mut text = String::from("# written by a quakesway test\nt_s,ax_gal,ay_gal,az_gal\n");
    for (i, [x, y, z]) in rows_gal.iter().enumerate() {
        text.push_str(&format!("{:.6},{x},{y},{z}\n", i as f64 * dt_secs));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// A scenario on an open floor.
pub fn open_floor_scenario(size_m: [f64; 2], operators: Vec<OperatorSpec>, motion: GroundMotionSpec) -> Scenario {
    Scenario::new(LayoutSource::Inline(Layout::open_floor(size_m)), operators, motion)
}

/// Resolves a scenario as if it were a file in a scratch directory.
pub fn resolve(scenario: Scenario) -> ResolvedScenario {
    let dir = scratch_dir("resolve");
    ResolvedScenario::resolve(scenario, &dir.join("x.ron")).unwrap_or_else(|e| panic!("scenario: {e}"))
}

/// A simulation of a scenario.
pub fn simulation(scenario: Scenario) -> Simulation {
    Simulation::new(Arc::new(resolve(scenario))).expect("controllers")
}

/// Two standing operators, facing 0° and 90°, 6 m apart on an open floor
/// (never touching), under a record scaled to a JMA intensity; the whole
/// record, run to its end.
pub fn standing_pair_at_intensity(files: Vec<String>, intensity: f64) -> Summary {
    standing_pair_at_intensity_with(files, intensity, Scenario::DEFAULT_DT_SECS, None)
}

/// [`standing_pair_at_intensity`] with a coarse step (docs/step-control.md).
pub fn standing_pair_at_intensity_with(
    files: Vec<String>,
    intensity: f64,
    dt_secs: f64,
    coarse_dt_secs: Option<f64>,
) -> Summary {
    let operators = [0.0, 90.0]
        .iter()
        .enumerate()
        .map(|(i, h)| standing(&format!("facing-{h}"), [3.0 + 6.0 * i as f64, 5.0], *h, Body::default()))
        .collect();
    let mut scenario = open_floor_scenario([20.0, 10.0], operators, record(files, Scaling::JmaIntensity(intensity)));
    scenario.dt_secs = dt_secs;
    scenario.coarse_dt_secs = coarse_dt_secs;
    let mut sim = simulation(scenario);
    sim.run(&mut NullSink, u64::MAX, |_| true)
}

/// A standing operator facing `heading_deg`.
pub fn standing(name: &str, start_m: [f64; 2], heading_deg: f64, body: Body) -> OperatorSpec {
    let mut op = OperatorSpec::standing(name, start_m);
    op.heading_deg = Some(heading_deg);
    op.body = body;
    op
}

/// A walking operator.
pub fn walker(name: &str, start_m: [f64; 2], goal_m: [f64; 2], speed_m_s: f64) -> OperatorSpec {
    let mut op = OperatorSpec::standing(name, start_m);
    op.goal_m = Some(goal_m);
    op.walking_speed_m_s = speed_m_s;
    op
}

/// Steps `sim` to its end, calling `each` with the simulation after every step.
pub fn step_to_end(sim: &mut Simulation, mut each: impl FnMut(&Simulation)) {
    while !sim.is_finished() {
        sim.step(&mut NullSink);
        each(sim);
    }
}

/// Every bit of an operator's state, for bit-for-bit comparisons.
pub fn state_bits(s: &OperatorState) -> Vec<u64> {
    let plane =
        |p: &PlaneState| [p.theta1_rad, p.theta2_rad, p.theta1_rate_rad_s, p.theta2_rate_rad_s].map(f64::to_bits);
    let mut v = vec![
        s.cop_m.x.to_bits(),
        s.cop_m.y.to_bits(),
        s.cop_velocity_m_s.x.to_bits(),
        s.cop_velocity_m_s.y.to_bits(),
        s.heading_rad.to_bits(),
        s.mode as u64,
    ];
    v.extend(plane(&s.sagittal));
    v.extend(plane(&s.frontal));
    v
}

/// A cheap digest of a sequence of words (a multiply-rotate hash, one round
/// per word): a per-step fingerprint of many states.
pub fn digest(words: impl IntoIterator<Item = u64>) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for w in words {
        h = (h ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15).rotate_left(29);
    }
    h
}

/// Particle centres of MODEL.md §2.2, coded here from the formula (head, hip, foot).
pub fn paper_particles(body: &Body, s: &OperatorState) -> [DVec3; 3] {
    let f = DVec2::from_angle(s.heading_rad);
    let ef = DVec3::new(f.x, f.y, 0.0);
    let el = DVec3::new(-f.y, f.x, 0.0);
    let (a, b) = (&s.sagittal, &s.frontal);
    let p = DVec3::new(s.cop_m.x, s.cop_m.y, 0.0);
    let (l1, l2) = (body.leg_length_m, body.trunk_length_m);
    let foot = p + DVec3::Z * body.foot_radius_m;
    let hip = p
        + l1 * (a.theta1_rad.sin() * ef + b.theta1_rad.sin() * el)
        + DVec3::Z * (l1 * a.theta1_rad.cos() * b.theta1_rad.cos());
    let head = hip
        + l2 * (a.theta2_rad.sin() * ef + b.theta2_rad.sin() * el)
        + DVec3::Z * (l2 * a.theta2_rad.cos() * b.theta2_rad.cos());
    [head, hip, foot]
}

/// The first time `|x(t)|` reaches `level`, from samples `(t, x)`,
/// interpolating `ln|x|` linearly between samples.
pub fn first_time_reaching(samples: &[(f64, f64)], level: f64) -> f64 {
    let target = level.ln();
    for w in samples.windows(2) {
        let (ta, xa) = w[0];
        let (tb, xb) = w[1];
        let (la, lb) = (xa.abs().ln(), xb.abs().ln());
        if la < target && lb >= target {
            return ta + (tb - ta) * (target - la) / (lb - la);
        }
    }
    panic!("|x| never reached {level}");
}

/// `ln|x|` at time `t`, interpolated linearly between samples.
pub fn ln_abs_at(samples: &[(f64, f64)], t: f64) -> f64 {
    let i = samples.partition_point(|(ts, _)| *ts < t).clamp(1, samples.len() - 1);
    let ((ta, xa), (tb, xb)) = (samples[i - 1], samples[i]);
    let (la, lb) = (xa.abs().ln(), xb.abs().ln());
    la + (lb - la) * (t - ta) / (tb - ta)
}

/// The growth rate of `|x(t)|` between the first times it reaches `lo` and `hi`.
pub fn growth_rate(samples: &[(f64, f64)], lo: f64, hi: f64) -> f64 {
    let (ta, tb) = (first_time_reaching(samples, lo), first_time_reaching(samples, hi));
    (hi / lo).ln() / (tb - ta)
}

/// The mean growth rate of `|x(t)|` over `[ta, tb]`.
pub fn growth_between(samples: &[(f64, f64)], ta: f64, tb: f64) -> f64 {
    (ln_abs_at(samples, tb) - ln_abs_at(samples, ta)) / (tb - ta)
}

/// The `fell` events of operator `name`: time (s), direction, and direction
/// in degrees.
pub fn fell_events(summary: &Summary, name: &str) -> Vec<(f64, FallDirection, f64)> {
    summary
        .events
        .iter()
        .filter(|e| e.operator == name)
        .filter_map(|e| match e.kind {
            EventKind::Fell {
                direction,
                direction_deg,
            } => Some((e.secs, direction, direction_deg)),
            _ => None,
        })
        .collect()
}
