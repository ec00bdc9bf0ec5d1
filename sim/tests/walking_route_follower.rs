//! The CoP reference along a route (MODEL.md §3.2), as a unit:
//! ramp-up over 1 s, constant speed across corners, an exact stop at the
//! goal, and waiting while it leads the CoP by more than `s_max`.

use glam::DVec2;
use quakesway_sim::walking::RouteFollower;

const DT: f64 = 1e-3;
const FAR: f64 = 1e9;

/// The point at arc length `s` along a polyline.
fn point_at(points: &[DVec2], mut s: f64) -> DVec2 {
    for w in points.windows(2) {
        let len = w[0].distance(w[1]);
        if s <= len {
            return w[0] + (w[1] - w[0]) * (s / len);
        }
        s -= len;
    }
    *points.last().unwrap()
}

#[test]
fn nothing_moves_before_walking_starts() {
    let start = DVec2::new(1.0, 2.0);
    let mut f = RouteFollower::new(start, &[DVec2::new(4.0, 2.0)], 0.5);
    assert!(f.has_route());
    for _ in 0..100 {
        let r = f.advance(DT, start, FAR);
        assert_eq!(r.position_m, start);
        assert_eq!(r.velocity_m_s, DVec2::ZERO);
    }
    assert_eq!(f.heading_target_rad(), Some(0.0));
    // No route: nothing to walk.
    let mut none = RouteFollower::new(start, &[start], 0.5);
    assert!(!none.has_route());
    none.start();
    assert_eq!(none.advance(DT, start, FAR).position_m, start);
    assert_eq!(none.goal_m(), start);
}

#[test]
fn speed_ramps_up_over_one_second() {
    let start = DVec2::new(0.0, 0.0);
    let v = 0.8;
    let mut f = RouteFollower::new(start, &[DVec2::new(100.0, 0.0)], v);
    assert_eq!(RouteFollower::RAMP_SECS, 1.0);
    f.start();
    let mut travelled = 0.0;
    for n in 0..3000 {
        let walked = n as f64 * DT;
        let before = f.position_m();
        let r = f.advance(DT, f.position_m(), FAR);
        let expected_speed = v * (walked / 1.0).min(1.0);
        assert!(
            (r.velocity_m_s.length() - expected_speed).abs() < 1e-12,
            "at {walked} s: speed {} vs {expected_speed}",
            r.velocity_m_s.length()
        );
        assert!((r.position_m.distance(before) - expected_speed * DT).abs() < 1e-12);
        travelled += expected_speed * DT;
        assert!((r.position_m.x - travelled).abs() < 1e-9);
        if n == 500 {
            assert!((r.velocity_m_s.length() - 0.4).abs() < 1e-12, "half speed at 0.5 s");
        }
    }
    // Ramp: v/2 over the first second, then full speed for two.
    assert!(
        (travelled - (0.5 * v * 1.0 + v * 2.0)).abs() < 1e-3,
        "travelled {travelled}"
    );
}

#[test]
fn multi_segment_routes_keep_constant_speed_across_corners_and_stop_exactly_at_the_goal() {
    let start = DVec2::new(1.0, 1.0);
    let route = [
        DVec2::new(2.0, 1.0),
        DVec2::new(2.0, 1.0), // a repeated point: no zero-length segment
        DVec2::new(2.0, 2.5),
        DVec2::new(0.5, 3.0),
        DVec2::new(0.5, 1.7),
    ];
    let points = [start, route[0], route[2], route[3], route[4]];
    let total: f64 = points.windows(2).map(|w| w[0].distance(w[1])).sum();
    let v = 0.5;
    let mut f = RouteFollower::new(start, &route, v);
    assert_eq!(f.goal_m(), DVec2::new(0.5, 1.7));
    f.start();
    let mut arc = 0.0;
    let mut corners_crossed = 0;
    let mut n = 0;
    while !f.arrived() {
        let walked = n as f64 * DT;
        // Ramped up over 1 s, and down at the same deceleration to stop at the goal.
        let speed = (v * walked.min(1.0)).min((2.0 * v * (total - arc).max(0.0)).sqrt());
        let before_dir = f.direction();
        let r = f.advance(DT, f.position_m(), FAR);
        arc = (arc + speed * DT).min(total);
        // On the polyline at the arc length walked: constant speed along the
        // route, corners included.
        let want = point_at(&points, arc);
        assert!(
            r.position_m.distance(want) < 1e-9,
            "step {n}: {} vs {want}",
            r.position_m
        );
        if !f.arrived() {
            assert!((r.velocity_m_s.length() - speed).abs() < 1e-9);
            let dir = f.direction().unwrap();
            assert!(
                (r.velocity_m_s - dir * speed).length() < 1e-9,
                "velocity along the segment"
            );
            if before_dir != Some(dir) {
                corners_crossed += 1;
            }
        }
        n += 1;
        assert!(n < 100_000, "never arrived");
    }
    assert_eq!(corners_crossed, 3, "three corners");
    // The walk took the ramp up, the rest at full speed, and the ramp down.
    let expected_secs = 2.0 + (total - v) / v;
    assert!(
        (n as f64 * DT - expected_secs).abs() < 5.0 * DT,
        "{} s vs {expected_secs} s",
        n as f64 * DT
    );
    // Exactly at the goal, still, and staying there.
    for _ in 0..1000 {
        let r = f.advance(DT, f.position_m(), FAR);
        assert_eq!(r.position_m, DVec2::new(0.5, 1.7));
        assert_eq!(r.velocity_m_s, DVec2::ZERO);
    }
    assert!(f.arrived());
    assert_eq!(f.direction(), None);
    assert_eq!(f.heading_target_rad(), None);
}

#[test]
fn the_reference_waits_while_it_leads_the_cop_by_more_than_s_max() {
    let start = DVec2::new(0.0, 0.0);
    let s_max = 0.6;
    let mut f = RouteFollower::new(start, &[DVec2::new(10.0, 0.0)], 1.0);
    f.start();
    // The CoP is stuck at the start: the reference goes just past s_max ahead
    // of it and stops there.
    let mut last = 0.0;
    for _ in 0..5000 {
        let r = f.advance(DT, start, s_max);
        assert!(
            r.position_m.x <= s_max + 1.0 * DT + 1e-12,
            "reference ran away to {}",
            r.position_m.x
        );
        if r.position_m.x == last {
            assert_eq!(r.velocity_m_s, DVec2::ZERO, "a waiting reference has no velocity");
        }
        last = r.position_m.x;
    }
    assert!(
        last > s_max,
        "the reference should lead by s_max before waiting, got {last}"
    );
    // The lead is along the route: a CoP beside the route does not release it…
    let beside = DVec2::new(0.0, 3.0);
    assert_eq!(f.advance(DT, beside, s_max).position_m.x, last);
    // …but the CoP catching up does.
    let r = f.advance(DT, DVec2::new(last - 0.1, 0.0), s_max);
    assert!(r.position_m.x > last);
}
