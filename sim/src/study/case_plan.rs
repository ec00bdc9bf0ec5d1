use std::path::{Path, PathBuf};

use super::{
    DrawStream, Gait, GridPoint, HeadingVariation, LevelMeasure, MotionCase, OperatorCoordinates, Study, StudyCase,
};
use crate::operator::Stature;
use crate::scenario::{GroundMotionSpec, Scenario};

/// A checked study, expanded: every dimension's values, and the cases as
/// their Cartesian product in a fixed order, record slowest, then level,
/// rotation, position, heading, gait and draw fastest. A case is built from
/// its id alone, so shards and threads need no list of cases.
#[derive(Clone, Debug)]
pub struct CasePlan {
    /// The study file, absolute.
    pub study_path: PathBuf,
    /// The study as written.
    pub study: Study,
    /// Display name: the study's own, or its file stem.
    pub name: String,
    /// The base scenario file, absolute; cases resolve relative to it.
    pub base_path: PathBuf,
    /// The base scenario as written.
    pub base: Scenario,
    /// The records.
    pub motions: Vec<MotionCase>,
    /// Simulated time of each record's cases, s, by motion.
    pub motion_durations_secs: Vec<f64>,
    /// The levels.
    pub levels: Vec<f64>,
    /// The building orientations, degrees.
    pub rotations_deg: Vec<f64>,
    /// The grid points; `[None]` when positions do not vary.
    pub positions: Vec<Option<GridPoint>>,
    /// Grid points left out for being too near an obstacle or an operator.
    pub dropped_points: usize,
    /// The headings; `[None]` when headings do not vary.
    pub headings: Vec<Option<HeadingVariation>>,
    /// The gaits; `[None]` when gaits do not vary.
    pub gaits: Vec<Option<Gait>>,
    /// Whether each base operator takes the variations.
    pub varied: Vec<bool>,
    /// Each base operator's heading after resolution, degrees (what `Turn` turns from).
    pub base_headings_deg: Vec<f64>,
}

impl CasePlan {
    /// The dimensions' sizes: records, levels, rotations, positions, headings, gaits, draws.
    pub fn dimensions(&self) -> [u64; 7] {
        [
            self.motions.len() as u64,
            self.levels.len() as u64,
            self.rotations_deg.len() as u64,
            self.positions.len() as u64,
            self.headings.len() as u64,
            self.gaits.len() as u64,
            u64::from(self.study.variations.draws),
        ]
    }

    /// How many cases.
    pub fn len(&self) -> u64 {
        self.dimensions().iter().product()
    }

    /// Whether there are no cases.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// What the levels measure.
    pub fn measure(&self) -> LevelMeasure {
        self.study.levels.measure()
    }

    /// Simulated seconds of all cases together: for cost estimates.
    pub fn simulated_secs_total(&self) -> f64 {
        let per_motion = self.len() / self.motions.len().max(1) as u64;
        self.motion_durations_secs.iter().sum::<f64>() * per_motion as f64
    }

    /// Case `id`'s index in each dimension, in [`Self::dimensions`] order.
    fn digits(&self, id: u64) -> Option<[usize; 7]> {
        if id >= self.len() {
            return None;
        }
        let dims = self.dimensions();
        let mut out = [0; 7];
        let mut rest = id;
        for k in (0..7).rev() {
            out[k] = (rest % dims[k]) as usize;
            rest /= dims[k];
        }
        Some(out)
    }

    /// Case `id`'s coordinates; `None` past the end.
    pub fn case(&self, id: u64) -> Option<StudyCase> {
        let [m, l, r, p, h, g, d] = self.digits(id)?;
        Some(StudyCase {
            id,
            motion: self.motions[m].label.clone(),
            level: self.levels[l],
            axis_rotation_deg: self.rotations_deg[r],
            position: self.positions[p].clone(),
            heading: self.headings[h],
            gait: self.gaits[g],
            draw: d as u32,
        })
    }

    /// The scenario of case `id`, and how it set up each operator; `None`
    /// past the end. Resolve it with [`crate::scenario::ResolvedScenario::resolve`]
    /// against [`Self::base_path`].
    pub fn scenario(&self, id: u64) -> Option<(StudyCase, Scenario, Vec<OperatorCoordinates>)> {
        let case = self.case(id)?;
        let motion = &self.motions[self.digits(id)?[0]];
        let mut scenario = self.base.clone();
        scenario.ground_motion = GroundMotionSpec {
            source: motion.source.clone(),
            scale: self.study.levels.scaling(case.level),
            axis_rotation_deg: case.axis_rotation_deg,
            window_secs: motion.window_secs,
        };
        scenario.duration_secs = self.study.duration_secs;
        let v = &self.study.variations;
        // Every operator takes three numbers from the draw's stream, varied or
        // not, so that what one operator draws never depends on another.
        let mut stream = DrawStream::new(v.seed, case.draw);
        let mut coordinates = Vec::with_capacity(scenario.operators.len());
        for (i, op) in scenario.operators.iter_mut().enumerate() {
            let u = [stream.next_uniform(), stream.next_uniform(), stream.next_uniform()];
            let mut cell = None;
            if let Some(point) = &case.position
                && point.operator == op.name
            {
                op.start_m = point.point_m;
                cell = Some(point.cell);
            }
            if self.varied[i] {
                if let Some(h) = case.heading {
                    op.heading_deg = Some(h.heading_deg(self.base_headings_deg[i]));
                }
                if case.gait == Some(Gait::Standing) {
                    op.waypoints_m.clear();
                    op.goal_m = None;
                }
                if let Some(s) = &v.stature {
                    op.stature = Some(Stature {
                        height_m: s.height_m.at(u[0]),
                        mass_kg: s.mass_kg.at(u[1]),
                    });
                }
                if let Some(d) = &v.reaction_delay_secs {
                    op.reaction_delay_secs = d.at(u[2]);
                }
            }
            coordinates.push(OperatorCoordinates {
                name: op.name.clone(),
                varied: self.varied[i],
                start_m: op.start_m,
                cell,
                heading_deg: op.heading_deg,
                gait: if op.goal_m.is_some() {
                    Gait::Walking
                } else {
                    Gait::Standing
                },
                stature: op.stature,
                reaction_delay_secs: op.reaction_delay_secs,
            });
        }
        Some((case, scenario, coordinates))
    }

    /// The base scenario's directory.
    pub fn base_dir(&self) -> &Path {
        self.base_path.parent().unwrap_or(Path::new(""))
    }
}
