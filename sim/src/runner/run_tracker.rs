use glam::DVec2;

use super::sim_operator::StepEvents;
use super::{
    Event, EventKind, FrameSink, GroundMotionSummary, ObstacleHit, OperatorSummary, SimOperator, Summary, WorstContact,
};
use crate::contact::{ContactEvent, ContactEventKind, ContactForces, ContactKey, PairKind, ParticleId};
use crate::obstacle::ObstacleSet;
use crate::operator::{OperatorState, ParticleKind};
use crate::scenario::ResolvedScenario;

/// Keeps what the summary needs as the run goes: events, peaks, firsts.
#[derive(Clone, Debug)]
pub(crate) struct RunTracker {
    operators: Vec<OperatorSummary>,
    events: Vec<Event>,
    worst: Option<WorstContact>,
}

impl RunTracker {
    pub(crate) fn new(_scenario: &ResolvedScenario, operators: &[SimOperator]) -> Self {
        Self {
            operators: operators
                .iter()
                .map(|op| OperatorSummary {
                    name: op.name.clone(),
                    ..OperatorSummary::default()
                })
                .collect(),
            events: Vec::new(),
            worst: None,
        }
    }

    /// Peaks and events of this step's contacts, the peaks in each
    /// operator's body frame at the step: `forward_of(i)` is operator `i`'s
    /// forward axis then.
    pub(crate) fn contacts(
        &mut self,
        (operators, forward_of): (&[SimOperator], impl Fn(usize) -> DVec2),
        forces: &ContactForces,
        obstacles: &ObstacleSet,
        time_secs: f64,
        sink: &mut dyn FrameSink,
    ) {
        for contact in &forces.active {
            let mut observe = |p: ParticleId| {
                let i = p.operator as usize;
                let k = p.kind.index();
                let forward = forward_of(i);
                let summary = &mut self.operators[i];
                match contact.key.pair_kind() {
                    PairKind::BodyFloor => summary.peak_floor_impact_n.get_mut(k).observe(
                        OperatorState::to_body_frame_along(forward, forces.floor_n[i][k]),
                        time_secs,
                    ),
                    _ => summary.peak_contact_force_n.get_mut(k).observe(
                        OperatorState::to_body_frame_along(forward, forces.body_n[i][k]),
                        time_secs,
                    ),
                }
            };
            observe(contact.key.first());
            if let ContactKey::Pair(_, b) = contact.key {
                observe(b);
            }
        }
        if !forces.events.is_empty() {
            self.contact_events(operators, &forces.events, obstacles, sink);
        }
    }

    /// Turns contact starts and ends into run events.
    pub(crate) fn contact_events(
        &mut self,
        operators: &[SimOperator],
        events: &[ContactEvent],
        obstacles: &ObstacleSet,
        sink: &mut dyn FrameSink,
    ) {
        for e in events {
            let a = e.key.first();
            let pair = e.key.pair_kind();
            let (other_operator, other_particle, obstacle) = match e.key {
                ContactKey::Pair(_, b) => (Some(operators[b.operator as usize].name.clone()), Some(b.kind), None),
                ContactKey::Obstacle(_, o) => (None, None, obstacles.boxes().get(o as usize).map(|b| b.name.clone())),
                ContactKey::Floor(_) => (None, None, None),
            };
            let kind = match e.kind {
                ContactEventKind::Started => {
                    if let ContactKey::Floor(p) = e.key {
                        let summary = &mut self.operators[p.operator as usize];
                        summary.floor_contact_secs.get_or_insert(e.secs);
                        // The foot stands on the floor and never lands on it.
                        let speed = match p.kind {
                            ParticleKind::Head => Some(&mut summary.head_impact_speed_m_s),
                            ParticleKind::Hip => Some(&mut summary.hip_impact_speed_m_s),
                            ParticleKind::Foot => None,
                        };
                        if let Some(speed) = speed {
                            speed.get_or_insert(e.normal_speed_m_s);
                        }
                    } else {
                        self.operators[a.operator as usize]
                            .first_contact_secs
                            .get_or_insert(e.secs);
                        if let ContactKey::Pair(_, b) = e.key {
                            self.operators[b.operator as usize]
                                .first_contact_secs
                                .get_or_insert(e.secs);
                        }
                    }
                    EventKind::ContactStarted {
                        pair,
                        particle: a.kind,
                        other_operator,
                        other_particle,
                        obstacle,
                    }
                }
                ContactEventKind::Ended {
                    started_secs,
                    peak_force_n,
                    peak_secs,
                } => {
                    if pair != PairKind::BodyFloor {
                        self.note_worst(operators, &e.key, obstacle.as_deref(), peak_force_n, peak_secs);
                    }
                    EventKind::ContactEnded {
                        pair,
                        particle: a.kind,
                        other_operator,
                        other_particle,
                        obstacle,
                        started_secs,
                        peak_force_n,
                        peak_secs,
                    }
                }
            };
            self.push(
                Event {
                    secs: e.secs,
                    operator: operators[a.operator as usize].name.clone(),
                    kind,
                },
                sink,
            );
        }
    }

    fn note_worst(
        &mut self,
        operators: &[SimOperator],
        key: &ContactKey,
        obstacle: Option<&str>,
        peak: f64,
        secs: f64,
    ) {
        let a = key.first();
        let other = match key {
            ContactKey::Pair(_, b) => format!("{}'s {}", operators[b.operator as usize].name, b.kind.name()),
            _ => format!("\"{}\"", obstacle.unwrap_or("?")),
        };
        if self.worst.as_ref().is_none_or(|w| peak > w.peak_force_n) {
            self.worst = Some(WorstContact {
                secs,
                operator: operators[a.operator as usize].name.clone(),
                particle: a.kind,
                other,
                peak_force_n: peak,
            });
        }
        if let (ContactKey::Obstacle(..), Some(name)) = (key, obstacle) {
            let summary = &mut self.operators[a.operator as usize];
            if summary.worst_obstacle.as_ref().is_none_or(|w| peak > w.peak_force_n) {
                summary.worst_obstacle = Some(ObstacleHit {
                    obstacle: name.to_owned(),
                    particle: a.kind,
                    peak_force_n: peak,
                    secs,
                });
            }
        }
    }

    /// Walking starts, falls, goals and landings of one operator in one step.
    pub(crate) fn operator_events(
        &mut self,
        i: usize,
        events: &StepEvents,
        start_secs: f64,
        end_secs: f64,
        sink: &mut dyn FrameSink,
    ) {
        let name = self.operators[i].name.clone();
        let mut push = |tracker: &mut Self, secs: f64, kind: EventKind| {
            tracker.push(
                Event {
                    secs,
                    operator: name.clone(),
                    kind,
                },
                sink,
            );
        };
        if events.walking_started {
            self.operators[i].walking_started_secs = Some(start_secs);
            push(self, start_secs, EventKind::WalkingStarted);
        }
        if let Some(particle) = events.down {
            self.operators[i].down_secs = Some(end_secs);
            push(self, end_secs, EventKind::Down { particle });
        }
        if events.reached_goal {
            self.operators[i].reached_goal_secs = Some(end_secs);
            push(self, end_secs, EventKind::ReachedGoal);
        }
        if let Some((direction, direction_deg)) = events.fell {
            let summary = &mut self.operators[i];
            summary.fell = true;
            summary.fall_secs = Some(end_secs);
            summary.fall_direction = Some(direction);
            push(
                self,
                end_secs,
                EventKind::Fell {
                    direction,
                    direction_deg,
                },
            );
        }
    }

    /// A head displacement of operator `i` within a step, m.
    pub(crate) fn note_head_displacement(&mut self, i: usize, displacement_m: f64) {
        let summary = &mut self.operators[i];
        if displacement_m > summary.peak_head_displacement_m {
            summary.peak_head_displacement_m = displacement_m;
        }
    }

    fn push(&mut self, event: Event, sink: &mut dyn FrameSink) {
        sink.event(&event);
        self.events.push(event);
    }

    pub(crate) fn summary(
        &self,
        scenario: &ResolvedScenario,
        steps: u64,
        operator_steps: u64,
        time_secs: f64,
        cancelled: bool,
    ) -> Summary {
        let motion = &scenario.ground_motion;
        let intensity = scenario.jma_intensity();
        let mut events = self.events.clone();
        // Stable: events of one instant keep the order they happened in.
        events.sort_by(|a, b| a.secs.total_cmp(&b.secs));
        Summary {
            scenario: scenario.name.clone(),
            dt_secs: scenario.scenario.dt_secs,
            coarse_dt_secs: scenario.scenario.coarse_dt_secs,
            duration_secs: time_secs,
            steps,
            operator_steps,
            cancelled,
            contact_formulation: match scenario.scenario.contact_formulation {
                crate::operator::ContactFormulation::VirtualWork => "virtual-work".to_owned(),
                crate::operator::ContactFormulation::Paper => "paper".to_owned(),
            },
            ground_motion: GroundMotionSummary {
                source: motion.source.clone(),
                pga_gal: motion.pga_m_s2().map(|a| a * 100.0),
                composite_peak_gal: motion.composite_peak_m_s2() * 100.0,
                jma_intensity: intensity.value,
                jma_class: intensity.class,
                walk_threshold_gal: scenario.scenario.walk_threshold_gal,
                walk_trigger_secs: scenario.walk_trigger_secs,
            },
            operators: self.operators.clone(),
            worst_contact: self.worst.clone(),
            events,
        }
    }
}
