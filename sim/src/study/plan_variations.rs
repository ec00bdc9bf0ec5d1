use glam::DVec2;

use super::{Gait, GridPoint, HeadingVariation, Study};
use crate::scenario::{Issues, ResolvedScenario};

/// A study's variations, checked and expanded into each dimension's values.
pub(super) struct PlannedVariations {
    pub positions: Vec<Option<GridPoint>>,
    pub dropped_points: usize,
    pub headings: Vec<Option<HeadingVariation>>,
    pub gaits: Vec<Option<Gait>>,
    pub varied: Vec<bool>,
}

/// Checks `variations` against the base scenario and expands them.
pub(super) fn check(study: &Study, base: &ResolvedScenario, issues: &mut Issues) -> PlannedVariations {
    let v = &study.variations;
    let names: Vec<&str> = base.operators.iter().map(|o| o.name.as_str()).collect();
    for (k, name) in v.operators.iter().enumerate() {
        if !names.contains(&name.as_str()) {
            issues.error(
                format!("variations.operators[{k}]"),
                format!("the scenario has no operator \"{name}\" (it has {})", names.join(", ")),
            );
        }
    }
    let varied: Vec<bool> = names
        .iter()
        .map(|n| v.operators.is_empty() || v.operators.iter().any(|o| o == n))
        .collect();

    // The largest body a draw can make, for keeping grid points off other operators.
    let tallest = v.stature.as_ref().map_or(1.0, |s| {
        let h = |u: f64| s.height_m.at(u);
        h(1e-12).max(h(1.0 - 1e-12)).max(h(0.5)) / crate::operator::Stature::DEFAULT.height_m
    });
    let mut positions = Vec::new();
    let mut dropped_points = 0;
    for (g, grid) in v.positions.iter().enumerate() {
        let field = format!("variations.positions[{g}]");
        let before = issues.errors.len();
        let Some(index) = names.iter().position(|n| *n == grid.operator) else {
            issues.error(
                format!("{field}.operator"),
                format!("the scenario has no operator \"{}\"", grid.operator),
            );
            continue;
        };
        grid.check(&field, base.layout.floor_size_m, issues);
        if issues.errors.len() > before {
            continue;
        }
        let (points, dropped) = grid.points(g, &base.obstacles);
        let me = &base.operators[index];
        let before_overlap = points.len();
        let points: Vec<GridPoint> = points
            .into_iter()
            .filter(|p| {
                base.operators.iter().enumerate().all(|(j, other)| {
                    let reach = tallest * (me.body.hip_radius_m + other.body.hip_radius_m);
                    j == index || other.start_m.distance(DVec2::from(p.point_m)) >= reach
                })
            })
            .collect();
        dropped_points += dropped + (before_overlap - points.len());
        if points.is_empty() {
            issues.error(
                format!("{field}.region_m"),
                "every point of the grid is too near a wall, furniture or another operator",
            );
        }
        positions.extend(points.into_iter().map(Some));
    }
    if positions.is_empty() {
        positions.push(None);
    }

    for (k, h) in v.headings.iter().enumerate() {
        let (HeadingVariation::Turn(d) | HeadingVariation::Face(d)) = *h;
        issues.finite(&format!("variations.headings[{k}]"), d);
    }
    for (k, g) in v.gaits.iter().enumerate() {
        if v.gaits[..k].contains(g) {
            issues.error(
                format!("variations.gaits[{k}]"),
                format!("{} is listed twice", g.name()),
            );
        }
        if *g == Gait::Walking {
            for (op, _) in base.operators.iter().zip(&varied).filter(|(_, is_varied)| **is_varied) {
                if op.route_m.is_empty() {
                    issues.error(
                        format!("variations.gaits[{k}]"),
                        format!("{} has no goal in the scenario to walk to", op.name),
                    );
                }
            }
        }
    }
    if let Some(s) = &v.stature {
        s.height_m
            .check("variations.stature.height_m", 0.5, 2.5, "m, not cm", issues);
        s.mass_kg.check("variations.stature.mass_kg", 10.0, 300.0, "kg", issues);
    }
    if let Some(d) = &v.reaction_delay_secs {
        d.check("variations.reaction_delay_secs", 0.0, 3600.0, "s", issues);
    }
    if v.draws == 0 {
        issues.error("variations.draws", "must be at least 1");
    } else if v.draws > 1 && v.stature.is_none() && v.reaction_delay_secs.is_none() {
        issues.error(
            "variations.draws",
            format!(
                "{} draws of nothing: give a stature or reaction_delay_secs distribution",
                v.draws
            ),
        );
    }

    let or_none = |n: usize| n == 0;
    PlannedVariations {
        positions,
        dropped_points,
        headings: if or_none(v.headings.len()) {
            vec![None]
        } else {
            v.headings.iter().copied().map(Some).collect()
        },
        gaits: if or_none(v.gaits.len()) {
            vec![None]
        } else {
            v.gaits.iter().copied().map(Some).collect()
        },
        varied,
    }
}
