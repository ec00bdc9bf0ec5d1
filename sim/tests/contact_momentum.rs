//! Momentum in a collision (issue 3, MODEL.md §2.3): two free-standing
//! operators (no balance control, no cart viscosity, a still floor) meet
//! head-on.
//!
//! Horizontal momentum of one plane, from MODEL.md §2.1's cart equation:
//! `p_ξ = d1 ξ̇ + d2 cosθ1 θ̇1 + d3 cosθ2 θ̇2`, and without floor motion
//! `dp_ξ/dt = −μc ξ̇ + wf fc + Qξ`. With `μc = 0` and `fc = 0` only `Qξ`
//! changes it. Each operator's floor-frame momentum is `p_f e_f + p_l e_l`.
//!
//! - Virtual work: `Qξ = e · ΣF` over the particles, so each operator's
//!   momentum changes by exactly the impulse it receives, and the total,
//!   by the third law, by nothing.
//! - `paper`: `Qξ = f_foot` only, so a hip or head contact changes neither
//!   operator's momentum: the impulse goes nowhere. The *total* stays put
//!   too (trivially: neither part changes), so what fails in `paper` is the
//!   momentum balance of each body, `Δp = J`. (The brief asked for the total
//!   to change by over 10 % of the impulse in `paper`; with `Qξ = f_foot`
//!   that cannot happen for any contact between operators: every contact
//!   force comes as an equal and opposite pair, and only the feet's reach the
//!   cart equations. See the report.)

mod common;

use std::sync::Arc;

use glam::{DVec2, DVec3};
use quakesway_sim::operator::{Body, ContactFormulation, OperatorMode, Plane, PlaneCoefficients, PlaneControl};
use quakesway_sim::runner::{NullSink, SimOperator, Simulation};
use quakesway_sim::scenario::{
    GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, ResolvedScenario, Scaling, Scenario,
};

/// Speeds of a and b towards each other: unequal, so the total momentum is
/// not zero by symmetry.
const SPEED_M_S: [f64; 2] = [0.6, 0.25];
const CENTRES_APART_M: f64 = 0.40;

fn free_body() -> Body {
    let mut body = Body::default();
    for plane in [&mut body.sagittal, &mut body.frontal] {
        plane.control = PlaneControl::Off;
        plane.cart_viscosity_n_s_per_m = 0.0;
    }
    body
}

fn head_on(formulation: ContactFormulation, dt_secs: f64, heading_a_deg: f64) -> Simulation {
    let centre = DVec2::new(5.0, 5.0);
    let u = DVec2::from_angle(heading_a_deg.to_radians());
    let spec = |name: &str, at: DVec2, heading_deg: f64| OperatorSpec {
        heading_deg: Some(heading_deg),
        body: free_body(),
        ..OperatorSpec::standing(name, at.to_array())
    };
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([10.0, 10.0])),
        vec![
            spec("a", centre - u * (0.5 * CENTRES_APART_M), heading_a_deg),
            spec("b", centre + u * (0.5 * CENTRES_APART_M), heading_a_deg + 180.0),
        ],
        GroundMotionSpec {
            source: GroundMotionSource::Still,
            scale: Scaling::None,
            axis_rotation_deg: 0.0,
            window_secs: None,
        },
    );
    scenario.dt_secs = dt_secs;
    scenario.duration_secs = Some(0.6);
    scenario.contact_formulation = formulation;
    let resolved = ResolvedScenario::resolve(scenario, std::path::Path::new("head-on.ron")).expect("scenario");
    let mut sim = Simulation::new(Arc::new(resolved)).unwrap();
    for (i, velocity) in [(0, SPEED_M_S[0]), (1, -SPEED_M_S[1])] {
        let op = sim.operator_mut(i).unwrap();
        let mut state = op.state.clone();
        // Upright and translating rigidly towards the other.
        state.cop_velocity_m_s = u * velocity;
        state.mode = OperatorMode::Standing;
        op.set_state(state);
    }
    sim
}

/// Horizontal momentum of one operator in the floor frame, kg·m/s.
fn momentum(op: &SimOperator) -> DVec2 {
    let s = &op.state;
    Plane::ALL.iter().fold(DVec2::ZERO, |acc, &plane| {
        let c = PlaneCoefficients::new(&op.body, op.body.plane(plane));
        let e = s.axis(plane);
        let p = s.plane(plane);
        let xi_dot = s.cop_velocity_m_s.dot(e);
        let p_xi = c.d1 * xi_dot
            + c.d2 * p.theta1_rad.cos() * p.theta1_rate_rad_s
            + c.d3 * p.theta2_rad.cos() * p.theta2_rate_rad_s;
        acc + e * p_xi
    })
}

#[derive(Debug)]
struct Collision {
    /// Total momentum before and after, kg·m/s.
    total_before: DVec2,
    total_after: DVec2,
    /// Momentum of operator a before and after.
    a_before: DVec2,
    a_after: DVec2,
    /// The horizontal impulse operator a received, N·s.
    impulse_a: DVec2,
    /// When the first contact began and the last one ended, s.
    start_secs: f64,
    end_secs: f64,
}

/// Runs until the operators have parted and stayed apart for 20 ms (or the
/// run ends), accumulating the impulse the equations of motion received.
fn collide(formulation: ContactFormulation, dt_secs: f64, heading_a_deg: f64) -> Collision {
    let mut sim = head_on(formulation, dt_secs, heading_a_deg);
    let total = |sim: &Simulation| sim.operators().iter().map(momentum).sum::<DVec2>();
    let total_before = total(&sim);
    let a_before = momentum(&sim.operators()[0]);
    let mut impulse_a = DVec2::ZERO;
    let mut start_secs = None;
    let mut end_secs = None;
    while !sim.is_finished() {
        sim.step(&mut NullSink);
        let f = sim.contact_forces();
        assert!(
            f.floor_n.iter().flatten().all(|v| *v == DVec3::ZERO),
            "a floor contact would add an external force"
        );
        if !f.active.is_empty() {
            start_secs.get_or_insert(sim.time_secs() - dt_secs);
            end_secs = None;
        } else if start_secs.is_some() && end_secs.is_none() {
            end_secs = Some(sim.time_secs() - dt_secs);
        }
        let on_a: DVec3 = f.applied_n[0].iter().copied().sum();
        impulse_a += on_a.truncate() * dt_secs;
        if let Some(end) = end_secs
            && sim.time_secs() > end + 0.02
        {
            break;
        }
    }
    Collision {
        total_before,
        total_after: total(&sim),
        a_before,
        a_after: momentum(&sim.operators()[0]),
        impulse_a,
        start_secs: start_secs.expect("the operators never met"),
        end_secs: end_secs.expect("the operators never parted"),
    }
}

#[test]
fn without_contact_a_free_standing_operator_keeps_its_momentum() {
    // The measure itself: before they meet nothing changes it (upright, no
    // control, no viscosity, a still floor).
    let mut sim = head_on(ContactFormulation::VirtualWork, 1e-4, 0.0);
    let before = momentum(&sim.operators()[0]);
    for _ in 0..500 {
        sim.step(&mut NullSink);
        assert!(sim.contact_forces().active.is_empty());
    }
    let after = momentum(&sim.operators()[0]);
    assert!(
        (after - before).length() < 1e-9 * before.length(),
        "{before} -> {after}"
    );
    assert!(
        (before.length() - 65.0 * SPEED_M_S[0]).abs() < 1e-9,
        "p = M v for a rigid translation: {before}"
    );
}

#[test]
fn a_head_on_collision_conserves_momentum_with_virtual_work_and_breaks_the_momentum_balance_with_the_paper_terms() {
    for heading in [0.0, 33.0] {
        let vw = collide(ContactFormulation::VirtualWork, 1e-4, heading);
        let paper = collide(ContactFormulation::Paper, 1e-4, heading);
        for (name, c) in [("virtual work", &vw), ("paper", &paper)] {
            let j = c.impulse_a.length();
            eprintln!(
                "heading {heading}°, {name}: contact {:.4}-{:.4} s, impulse on a {:.3} N·s; total momentum {:.6} -> {:.6} \
                 (change {:.3e} of the impulse); a's momentum change {:.4} vs impulse {:.4} (balance error {:.3e} of it)",
                c.start_secs,
                c.end_secs,
                j,
                c.total_before,
                c.total_after,
                (c.total_after - c.total_before).length() / j,
                c.a_after - c.a_before,
                c.impulse_a,
                ((c.a_after - c.a_before) - c.impulse_a).length() / j,
            );
            // A real collision: it pushes a back by a good part of its momentum.
            assert!(j > 0.1 * c.a_before.length(), "{name}: impulse {j}");
            assert!(c.total_before.length() > 10.0, "the total must not vanish by symmetry");
        }
        // Virtual work: the total is conserved through the collision, and
        // each operator's momentum changes by the impulse it received.
        let j = vw.impulse_a.length();
        assert!(
            (vw.total_after - vw.total_before).length() < 0.01 * j,
            "virtual work: total momentum changed by {} for an impulse of {j}",
            (vw.total_after - vw.total_before).length()
        );
        let balance = ((vw.a_after - vw.a_before) - vw.impulse_a).length();
        assert!(balance < 0.01 * j, "virtual work: Δp − J = {balance}");
        // The impulse is directed along the line of approach, pushing a back.
        let u = DVec2::from_angle(f64::to_radians(heading));
        assert!(vw.impulse_a.dot(u) < -0.99 * j);

        // Paper: the hip and head forces move no momentum — each operator
        // keeps (nearly) its own, the impulse it received notwithstanding.
        let j = paper.impulse_a.length();
        let balance = ((paper.a_after - paper.a_before) - paper.impulse_a).length();
        assert!(
            balance > 0.1 * j,
            "paper: a's momentum changed by its impulse after all ({balance} of {j})"
        );
        assert!(
            (paper.a_after - paper.a_before).length() < 0.01 * j,
            "paper: only the feet's forces reach the cart equation"
        );
    }
}
