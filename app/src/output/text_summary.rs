use std::fmt::Write as _;

use quakesway_sim::injury::{FallFinding, HeadFinding, HipFinding, InjuryAssessment};
use quakesway_sim::runner::Summary;

/// The short text summary `quakesway run` prints.
pub fn text_summary(summary: &Summary) -> String {
    let mut s = String::new();
    let g = &summary.ground_motion;
    let stepping = match summary.coarse_dt_secs {
        // docs/step-control.md: the share of the fixed step's work done.
        Some(coarse) => {
            let fixed_work = summary.steps as f64 * summary.operators.len().max(1) as f64;
            format!(
                "steps of {coarse} s, and of {} s near contacts and falls ({:.0} % of the fixed step's operator-steps)",
                summary.dt_secs,
                100.0 * summary.operator_steps as f64 / fixed_work.max(1.0)
            )
        }
        None => format!("steps of {} s", summary.dt_secs),
    };
    let _ = writeln!(
        s,
        "{}: {:.2} s simulated in {stepping} ({} contact formulation)",
        summary.scenario, summary.duration_secs, summary.contact_formulation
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
        injury_lines(&mut s, &op.injury);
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

/// The injury findings of one operator (MODEL.md §8), one indented line each
/// after its severity, so that a reader sees at a glance who was hurt and by
/// what.
fn injury_lines(s: &mut String, injury: &InjuryAssessment) {
    if injury.is_empty() {
        let _ = writeln!(s, "    no injury findings");
        return;
    }
    let _ = writeln!(s, "    injury: {}", injury.severity.name());
    // Every head impact, the worst marked: a blow against a console can
    // come before a harder one on the floor.
    for head in &injury.head_impacts {
        let worst = injury.head.as_ref() == Some(head) && injury.head_impacts.len() > 1;
        let _ = writeln!(s, "    {}{}", head_line(head), if worst { " (the worst)" } else { "" });
    }
    if let Some(hip) = &injury.hip {
        let _ = writeln!(s, "    {}", hip_line(hip));
    }
    if let Some(fall) = &injury.fall {
        let _ = writeln!(s, "    {}", fall_line(fall));
    }
}

fn head_line(h: &HeadFinding) -> String {
    let [t1, t2] = h.hic15_window_secs;
    let mut line = format!(
        "head: hit {} at {:.3} s; HIC15 {} ({t1:.3}–{t2:.3} s), peak {:.0} g",
        h.hit,
        h.secs,
        hic_text(h.hic15),
        h.peak_acceleration_g
    );
    if let Some(clip) = h.clip_3ms_g {
        let _ = write!(line, ", 3 ms clip {clip:.0} g");
    }
    let _ = write!(
        line,
        ", P(AIS2+) {:.1} %, P(AIS3+) {:.1} %, peak force {:.2} kN",
        100.0 * h.p_ais2,
        100.0 * h.p_ais3,
        h.peak_force_n / 1000.0
    );
    if h.skull_fracture {
        line.push_str("; skull fracture threshold passed");
    }
    line
}

/// HIC15 to three significant figures or so: whole numbers for the hundreds
/// that matter, but a light touch still shows as more than zero.
pub(crate) fn hic_text(hic15: f64) -> String {
    if hic15 >= 10.0 {
        format!("{hic15:.0}")
    } else {
        format!("{hic15:.2}")
    }
}

fn hip_line(h: &HipFinding) -> String {
    let mut line = format!(
        "hip: hit {} at {:.3} s; peak force {:.2} kN",
        h.hit,
        h.secs,
        h.peak_force_n / 1000.0
    );
    if h.hip_fracture {
        line.push_str("; femoral fracture threshold passed");
    }
    line
}

fn fall_line(f: &FallFinding) -> String {
    let direction = format!("{:?}", f.direction).to_lowercase();
    let mut line = format!("fall: {direction} at {:.2} s", f.secs);
    if let Some(t) = f.floor_contact_secs {
        let _ = write!(line, "; floor contact at {t:.2} s");
    }
    if let Some(v) = f.head_impact_speed_m_s {
        let _ = write!(line, ", head at {v:.2} m/s");
    }
    if let Some(v) = f.hip_impact_speed_m_s {
        let _ = write!(line, ", hip at {v:.2} m/s");
    }
    match f.down_secs {
        Some(t) => {
            let _ = write!(line, "; at rest at {t:.2} s");
        }
        None => line.push_str("; not at rest by the end"),
    }
    line
}
