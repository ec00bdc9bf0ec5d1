use std::fmt;

use quakesway_sim::runner::Summary;

/// How far a step-controlled run's results are from the fixed step's: the
/// largest differences over its operators (docs/step-control.md).
pub(super) struct Comparison {
    same_falls: bool,
    fall_secs: f64,
    first_contact_secs: f64,
    peak_force: f64,
    head_displacement: f64,
    hic15: f64,
}

impl Comparison {
    pub(super) fn of(fixed: &Summary, controlled: &Summary) -> Self {
        let mut c = Self {
            same_falls: fixed.operators.len() == controlled.operators.len(),
            fall_secs: 0.0,
            first_contact_secs: 0.0,
            peak_force: 0.0,
            head_displacement: 0.0,
            hic15: 0.0,
        };
        for (a, b) in fixed.operators.iter().zip(&controlled.operators) {
            c.same_falls &= a.fell == b.fell;
            c.fall_secs = c.fall_secs.max(secs_apart(a.fall_secs, b.fall_secs));
            c.first_contact_secs = c
                .first_contact_secs
                .max(secs_apart(a.first_contact_secs, b.first_contact_secs));
            let peaks = a
                .peak_contact_force_n
                .all()
                .into_iter()
                .zip(b.peak_contact_force_n.all())
                .chain(a.peak_floor_impact_n.all().into_iter().zip(b.peak_floor_impact_n.all()));
            for (pa, pb) in peaks {
                c.peak_force = c.peak_force.max(relative(pa.magnitude, pb.magnitude));
            }
            c.head_displacement = c
                .head_displacement
                .max(relative(a.peak_head_displacement_m, b.peak_head_displacement_m));
            let hic = |s: &quakesway_sim::runner::OperatorSummary| s.injury.head.as_ref().map_or(0.0, |h| h.hic15);
            c.hic15 = c.hic15.max(relative(hic(a), hic(b)));
        }
        c
    }
}

fn secs_apart(a: Option<f64>, b: Option<f64>) -> f64 {
    match (a, b) {
        (Some(a), Some(b)) => (a - b).abs(),
        (None, None) => 0.0,
        _ => f64::INFINITY,
    }
}

fn relative(a: f64, b: f64) -> f64 {
    if a == 0.0 && b == 0.0 {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} falls; largest differences: fall time {:.4} s, first contact {:.4} s, \
             peak force {:.3} %, peak head displacement {:.3} %, HIC15 {:.3} %",
            if self.same_falls { "the same" } else { "different" },
            self.fall_secs,
            self.first_contact_secs,
            100.0 * self.peak_force,
            100.0 * self.head_displacement,
            100.0 * self.hic15,
        )
    }
}
