use std::fmt::Write as _;

use quakesway_sim::runner::Summary;

/// The short text summary `quakesway run` prints.
pub fn text_summary(summary: &Summary) -> String {
    let mut s = String::new();
    let g = &summary.ground_motion;
    let _ = writeln!(
        s,
        "{}: {:.2} s simulated in steps of {} s ({} contact formulation)",
        summary.scenario, summary.duration_secs, summary.dt_secs, summary.contact_formulation
    );
    let _ = writeln!(
        s,
        "ground motion: {}; PGA x {:.1}, y {:.1}, z {:.1} gal; JMA intensity {:.1} ({}); walking trigger {}",
        g.source,
        g.pga_gal[0],
        g.pga_gal[1],
        g.pga_gal[2],
        g.jma_intensity,
        g.jma_class.label(),
        g.walk_trigger_secs.map_or_else(
            || format!("never reached {} gal", g.walk_threshold_gal),
            |t| format!("at {t:.2} s")
        ),
    );
    for op in &summary.operators {
        let mut line = format!("  {}:", op.name);
        match op.walking_started_secs {
            Some(t) => {
                let _ = write!(line, " walked from {t:.2} s");
            }
            None => line.push_str(" stood"),
        }
        if let Some(t) = op.reached_goal_secs {
            let _ = write!(line, ", reached the goal at {t:.2} s");
        }
        if op.fell {
            let direction = op
                .fall_direction
                .map(|d| format!("{d:?}").to_lowercase())
                .unwrap_or_default();
            let _ = write!(line, ", FELL {direction} at {:.2} s", op.fall_secs.unwrap_or(f64::NAN));
        }
        if op.walking_started_secs.is_none() {
            let _ = write!(line, "; head moved up to {:.3} m", op.peak_head_displacement_m);
        }
        let p = &op.peak_contact_force_n;
        if op.first_contact_secs.is_some() {
            let _ = write!(
                line,
                "; peak contact force head {:.0} N, hip {:.0} N, foot {:.0} N",
                p.head.magnitude, p.hip.magnitude, p.foot.magnitude
            );
        }
        let floor = op
            .peak_floor_impact_n
            .head
            .magnitude
            .max(op.peak_floor_impact_n.hip.magnitude);
        if floor > 0.0 {
            let _ = write!(line, "; floor impact {floor:.0} N");
        }
        if let Some(hit) = &op.worst_obstacle {
            let _ = write!(
                line,
                "; hit \"{}\" with the {} at {:.0} N",
                hit.obstacle,
                hit.particle.name(),
                hit.peak_force_n
            );
        }
        let _ = writeln!(s, "{line}");
    }
    match &summary.worst_contact {
        Some(w) => {
            let _ = writeln!(
                s,
                "worst contact: {}'s {} against {}, {:.0} N at {:.3} s",
                w.operator,
                w.particle.name(),
                w.other,
                w.peak_force_n,
                w.secs
            );
        }
        None => {
            let _ = writeln!(s, "no contacts");
        }
    }
    s
}
