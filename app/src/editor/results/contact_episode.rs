use quakesway_sim::contact::PairKind;
use quakesway_sim::injury::Hit;
use quakesway_sim::operator::ParticleKind;
use quakesway_sim::runner::{EventKind, Summary};

/// One contact from its start to its end, put together from the run's
/// `ContactStarted` and `ContactEnded` events.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactEpisode {
    /// The first party's operator.
    pub operator: String,
    /// The first party's particle.
    pub particle: ParticleKind,
    /// Body-body, body-obstacle or body-floor.
    pub pair: PairKind,
    /// The second party: another operator's particle, an obstacle or the floor.
    pub other: Hit,
    /// When it began, s.
    pub started_secs: f64,
    /// When it ended, s; `None` for a contact still on when the run ended.
    pub ended_secs: Option<f64>,
    /// Largest force magnitude during it, N; known once it ended.
    pub peak_force_n: Option<f64>,
    /// When that peak came, s.
    pub peak_secs: Option<f64>,
    /// How fast the parties closed at its start, m/s. The summary keeps this
    /// only for the first floor impact of a head and of a hip.
    pub closing_speed_m_s: Option<f64>,
}

impl ContactEpisode {
    /// Every contact of a run, in the order they began.
    pub fn from_summary(summary: &Summary) -> Vec<Self> {
        let mut episodes: Vec<Self> = Vec::new();
        // Indices of the episodes begun and not yet ended.
        let mut open: Vec<usize> = Vec::new();
        for event in &summary.events {
            match &event.kind {
                EventKind::ContactStarted {
                    pair,
                    particle,
                    other_operator,
                    other_particle,
                    obstacle,
                } => {
                    open.push(episodes.len());
                    episodes.push(Self {
                        operator: event.operator.clone(),
                        particle: *particle,
                        pair: *pair,
                        other: other_party(other_operator, other_particle, obstacle),
                        started_secs: event.secs,
                        ended_secs: None,
                        peak_force_n: None,
                        peak_secs: None,
                        closing_speed_m_s: None,
                    });
                }
                EventKind::ContactEnded {
                    pair,
                    particle,
                    other_operator,
                    other_particle,
                    obstacle,
                    started_secs,
                    peak_force_n,
                    peak_secs,
                } => {
                    let other = other_party(other_operator, other_particle, obstacle);
                    let same = |e: &Self| {
                        e.operator == event.operator && e.particle == *particle && e.pair == *pair && e.other == other
                    };
                    // The same parties can touch again only after they parted,
                    // so at most one open episode is theirs.
                    let index = match open.iter().position(|&i| same(&episodes[i])) {
                        Some(k) => open.swap_remove(k),
                        None => {
                            // A start the summary lacks: the end says when it was.
                            episodes.push(Self {
                                operator: event.operator.clone(),
                                particle: *particle,
                                pair: *pair,
                                other,
                                started_secs: *started_secs,
                                ended_secs: None,
                                peak_force_n: None,
                                peak_secs: None,
                                closing_speed_m_s: None,
                            });
                            episodes.len() - 1
                        }
                    };
                    let e = &mut episodes[index];
                    e.ended_secs = Some(event.secs);
                    e.peak_force_n = Some(*peak_force_n);
                    e.peak_secs = Some(*peak_secs);
                }
                _ => {}
            }
        }
        episodes.sort_by(|a, b| a.started_secs.total_cmp(&b.started_secs));
        add_floor_impact_speeds(&mut episodes, summary);
        episodes
    }

    /// How long it lasted, s; `None` while it was still on at the end.
    pub fn duration_secs(&self) -> Option<f64> {
        self.ended_secs.map(|end| end - self.started_secs)
    }

    /// The time to look at it: its peak, or its start before the peak is known.
    pub fn focus_secs(&self) -> f64 {
        self.peak_secs.unwrap_or(self.started_secs)
    }

    /// Whether `operator` is one of the parties.
    pub fn involves(&self, operator: &str) -> bool {
        self.operator == operator || matches!(&self.other, Hit::Operator { operator: o, .. } if o == operator)
    }

    /// `model-1.hip`: the first party, short.
    pub fn party_label(&self) -> String {
        format!("{}.{}", self.operator, self.particle.name())
    }

    /// `model-2.head`, `console-3` or `floor`: the second party, short.
    pub fn other_label(&self) -> String {
        match &self.other {
            Hit::Operator { operator, particle } => format!("{operator}.{}", particle.name()),
            Hit::Obstacle { obstacle } => obstacle.clone(),
            Hit::Floor => "floor".to_owned(),
        }
    }

    /// Whether `needle` (lower case) is in either party's name or the kind.
    pub fn matches_text(&self, needle: &str) -> bool {
        needle.is_empty()
            || [self.party_label(), self.other_label(), pair_label(self.pair).to_owned()]
                .iter()
                .any(|s| s.to_lowercase().contains(needle))
    }
}

/// `body–body`, `body–obstacle` or `floor`: how the table names a pair kind.
pub fn pair_label(pair: PairKind) -> &'static str {
    match pair {
        PairKind::BodyBody => "body–body",
        PairKind::BodyObstacle => "body–obstacle",
        PairKind::BodyFloor => "floor",
    }
}

fn other_party(operator: &Option<String>, particle: &Option<ParticleKind>, obstacle: &Option<String>) -> Hit {
    match (operator, particle, obstacle) {
        (Some(operator), Some(particle), _) => Hit::Operator {
            operator: operator.clone(),
            particle: *particle,
        },
        (_, _, Some(obstacle)) => Hit::Obstacle {
            obstacle: obstacle.clone(),
        },
        _ => Hit::Floor,
    }
}

/// The summary's impact speeds belong to each operator's first head and
/// first hip landing (MODEL.md §3.4), the only closing speeds it keeps.
fn add_floor_impact_speeds(episodes: &mut [ContactEpisode], summary: &Summary) {
    for op in &summary.operators {
        for (particle, speed) in [
            (ParticleKind::Head, op.head_impact_speed_m_s),
            (ParticleKind::Hip, op.hip_impact_speed_m_s),
        ] {
            if let Some(first) = episodes
                .iter_mut()
                .find(|e| e.pair == PairKind::BodyFloor && e.operator == op.name && e.particle == particle)
            {
                first.closing_speed_m_s = speed;
            }
        }
    }
}
