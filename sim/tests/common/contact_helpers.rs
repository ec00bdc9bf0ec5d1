//! Shared helpers of the contact tests (MODEL.md §4, §6, §7): loading the
//! shipped scenarios, running them, free spheres for the analytical
//! benchmarks, a small deterministic random generator and comparisons.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec2, DVec3};
use quakesway_sim::contact::{ContactBody, Posture};
use quakesway_sim::operator::ContactFormulation;
use quakesway_sim::runner::{Event, Frame, FrameSink, NullSink, Simulation, Summary};
use quakesway_sim::scenario::{ResolvedScenario, Scenario};

/// A shipped scenario file, e.g. `case-a.ron`.
pub fn scenario_path(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios").join(file)
}

/// A shipped layout file, e.g. `main-control-room.ron`.
pub fn layout_path(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../layouts").join(file)
}

/// A shipped scenario, parsed but not resolved, so a test can change it.
pub fn scenario(file: &str) -> Scenario {
    Scenario::from_path(&scenario_path(file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// Resolves a (possibly changed) shipped scenario, relative paths as in the file.
pub fn resolve(scenario: Scenario, file: &str) -> Arc<ResolvedScenario> {
    Arc::new(ResolvedScenario::resolve(scenario, &scenario_path(file)).unwrap_or_else(|e| panic!("{file}: {e}")))
}

/// A shipped scenario, resolved.
pub fn resolved(file: &str) -> Arc<ResolvedScenario> {
    Arc::new(ResolvedScenario::from_path(&scenario_path(file)).unwrap_or_else(|e| panic!("{file}: {e}")))
}

/// A scenario with another step and formulation.
pub fn variant(file: &str, dt_secs: f64, formulation: ContactFormulation) -> Arc<ResolvedScenario> {
    let mut s = scenario(file);
    s.dt_secs = dt_secs;
    s.contact_formulation = formulation;
    resolve(s, file)
}

/// Runs a resolved scenario to the end and returns its summary.
pub fn run(resolved: Arc<ResolvedScenario>) -> Summary {
    let mut sim = Simulation::new(resolved).expect("controllers");
    sim.run(&mut NullSink, 1 << 20, |_| true)
}

/// When the run's first operator fell, s; infinite if nobody fell.
pub fn first_fall_secs(summary: &Summary) -> f64 {
    summary
        .operators
        .iter()
        .filter_map(|o| o.fall_secs)
        .fold(f64::INFINITY, f64::min)
}

/// Runs a resolved scenario with a sink that keeps every frame and event.
pub fn run_recorded(resolved: Arc<ResolvedScenario>) -> (Summary, Recorder) {
    let mut sim = Simulation::new(resolved).expect("controllers");
    let mut recorder = Recorder::default();
    let summary = sim.run(&mut recorder, 1 << 20, |_| true);
    (summary, recorder)
}

/// A sink that keeps the CoP of every operator at the output rate, and every event.
#[derive(Default, Debug)]
pub struct Recorder {
    /// `(time, CoP per operator)` at the output rate.
    pub cops: Vec<(f64, Vec<DVec2>)>,
    /// Every event as it came.
    pub events: Vec<Event>,
}

impl FrameSink for Recorder {
    fn frame(&mut self, frame: &Frame) {
        if frame.on_output_rate {
            self.cops
                .push((frame.time_secs, frame.operators.iter().map(|o| o.cop_m).collect()));
        }
    }

    fn event(&mut self, event: &Event) {
        self.events.push(event.clone());
    }
}

/// A free sphere for the analytical benchmarks: the head particle is the
/// sphere; the hip and foot sit far away (`far_m`, and twice as far up) so
/// they touch nothing.
pub fn free_sphere(centre_m: DVec3, velocity_m_s: DVec3, radius_m: f64, mass_kg: f64, far_m: DVec3) -> ContactBody {
    ContactBody {
        position_m: [centre_m, far_m, far_m * 2.0],
        velocity_m_s: [velocity_m_s, DVec3::ZERO, DVec3::ZERO],
        radius_m: [radius_m, 0.16, 0.10],
        apparent_mass_kg: [mass_kg, 26.6, 5.8],
        posture: Posture::Upright,
    }
}

/// The closed form of the spring-dashpot law with the no-pull rule
/// (MODEL.md §7) for a damping ratio `zeta < 1` and natural frequency
/// `omega`: the force-end time `t*` and the normal restitution `e`.
///
/// The force `k δ + c δ̇` of `δ = (v/ωd) e^{−ζωt} sin ωd t` is proportional to
/// `(1 − 2ζ²) sin ωd t + 2ζ√(1−ζ²) cos ωd t = R sin(ωd t + φ)`, with
/// `φ = atan2(2ζ√(1−ζ²), 1 − 2ζ²) ∈ (0, π)`, so it first vanishes at
/// `ωd t* = π − φ`. For `ζ < 1/√2` this is MODEL.md's `atan`; above it the
/// plain `atan` would take the wrong branch (φ > π/2).
pub fn no_pull_closed_form(zeta: f64, omega: f64) -> (f64, f64) {
    let s = (1.0 - zeta * zeta).sqrt();
    let omega_d = omega * s;
    let phi = (2.0 * zeta * s).atan2(1.0 - 2.0 * zeta * zeta);
    let t_star = (std::f64::consts::PI - phi) / omega_d;
    let x = omega_d * t_star;
    let e = (-zeta * omega * t_star).exp() * (x.cos() - zeta / s * x.sin()).abs();
    (t_star, e)
}

/// Relative difference of two values, against the larger magnitude (0 for two zeros).
pub fn rel_diff(a: f64, b: f64) -> f64 {
    let scale = a.abs().max(b.abs());
    if scale == 0.0 { 0.0 } else { (a - b).abs() / scale }
}

/// SplitMix64: a tiny deterministic generator, so the random configurations
/// of the tests are the same on every run.
#[derive(Clone, Debug)]
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A random unit vector.
    pub fn unit_vector(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return v / l;
            }
        }
    }

    /// A random vector with components in `[-scale, scale)`.
    pub fn vector(&mut self, scale: f64) -> DVec3 {
        DVec3::new(
            self.range(-scale, scale),
            self.range(-scale, scale),
            self.range(-scale, scale),
        )
    }
}
