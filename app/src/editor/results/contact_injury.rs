use quakesway_sim::contact::PairKind;
use quakesway_sim::injury::Hit;
use quakesway_sim::operator::ParticleKind;
use quakesway_sim::runner::{OperatorSummary, Summary};

use super::ContactEpisode;

/// The injury findings (MODEL.md §8) a contact caused, one line each: a
/// head or hip finding of either party whose peak came during the contact,
/// against the other party. A body-body contact can injure both.
pub fn contact_injuries(episode: &ContactEpisode, summary: &Summary) -> Vec<String> {
    let end = episode.ended_secs.unwrap_or(f64::INFINITY);
    let during = |secs: f64| (episode.started_secs..=end).contains(&secs);
    let mut parties = vec![(episode.operator.as_str(), episode.particle, episode.other.clone())];
    if let Hit::Operator { operator, particle } = &episode.other
        && episode.pair == PairKind::BodyBody
    {
        parties.push((
            operator.as_str(),
            *particle,
            Hit::Operator {
                operator: episode.operator.clone(),
                particle: episode.particle,
            },
        ));
    }
    let mut out = Vec::new();
    for (name, particle, hit) in parties {
        let Some(op) = summary.operators.iter().find(|o| o.name == name) else {
            continue;
        };
        out.extend(findings_of(op, particle, &hit, &during));
    }
    out
}

fn findings_of(op: &OperatorSummary, particle: ParticleKind, hit: &Hit, during: &dyn Fn(f64) -> bool) -> Vec<String> {
    let injury = &op.injury;
    match particle {
        ParticleKind::Head => injury
            .head_impacts
            .iter()
            .filter(|h| &h.hit == hit && during(h.secs))
            .map(|h| {
                format!(
                    "{}'s head: HIC15 {:.0}, {:.0} g, P(AIS3+) {:.0} %{}",
                    op.name,
                    h.hic15,
                    h.peak_acceleration_g,
                    100.0 * h.p_ais3,
                    if h.skull_fracture { ", skull fracture force" } else { "" }
                )
            })
            .collect(),
        ParticleKind::Hip => injury
            .hip
            .iter()
            .filter(|h| &h.hit == hit && during(h.secs))
            .map(|h| {
                format!(
                    "{}'s hip: {:.1} kN{}",
                    op.name,
                    h.peak_force_n / 1000.0,
                    if h.hip_fracture { ", femoral fracture force" } else { "" }
                )
            })
            .collect(),
        ParticleKind::Foot => Vec::new(),
    }
}
