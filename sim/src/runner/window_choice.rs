use super::SimOperator;
use super::operator_step::OperatorStep;
use super::step_control::StepControl;
use crate::contact::{ContactBody, ContactSet, NeighbourLists};
use crate::obstacle::ObstacleSet;
use crate::operator::{OperatorMode, ParticleKind};

/// What step control weighs at the start of a window (docs/step-control.md):
/// the bodies and the obstacles as they are, and the window; with the
/// neighbour lists, each operator's choice reads these and its own state
/// only, so it is the same on any thread.
pub(crate) struct WindowChoice<'a> {
    bodies: &'a [ContactBody],
    obstacles: &'a ObstacleSet,
    time_secs: f64,
    window_secs: f64,
    /// [`StepControl::most_reach_m`].
    most_reach_m: f64,
    walk_trigger_secs: Option<f64>,
    /// Whether an operator no other body can reach takes its window apart
    /// from everyone ([`OperatorStep::Apart`]), or at the contact step
    /// with the others.
    apart: bool,
}

impl<'a> WindowChoice<'a> {
    /// The choice at `time_secs` of a window of `window_secs`, for bodies
    /// whose fastest particles' squared speeds are `fastest_m2_s2`
    /// ([`StepControl::most_reach_m`]), with walking set off at
    /// `walk_trigger_secs`; see the fields for `apart`.
    pub(crate) fn new(
        bodies: &'a [ContactBody],
        obstacles: &'a ObstacleSet,
        fastest_m2_s2: impl Iterator<Item = Option<f64>>,
        (time_secs, window_secs): (f64, f64),
        walk_trigger_secs: Option<f64>,
        apart: bool,
    ) -> Self {
        Self {
            bodies,
            obstacles,
            time_secs,
            window_secs,
            most_reach_m: StepControl::most_reach_m(fastest_m2_s2, window_secs),
            walk_trigger_secs,
            apart,
        }
    }

    /// How much fresher than `skin/2` the neighbour lists must be for the
    /// reaches through the window, m: none when the lists cannot cover them,
    /// and every operator counts as near instead ([`StepControl::lists_cover`]).
    pub(crate) fn list_margin_m(&self) -> f64 {
        if StepControl::lists_cover(self.most_reach_m, ContactSet::SKIN_M) {
            self.most_reach_m
        } else {
            0.0
        }
    }

    /// Whether operator `i` takes the contact step, whether its contacts
    /// are looked for inside the window, and how it advances, from `lists`
    /// made since no particle moved more than `skin/2 − most_reach_m`.
    #[inline]
    pub(crate) fn of(&self, lists: &NeighbourLists, i: usize, op: &SimOperator) -> (bool, bool, OperatorStep) {
        let (bodies, h) = (self.bodies, self.window_secs);
        let everyone_near = !StepControl::lists_cover(self.most_reach_m, lists.skin_m());
        let body = &bodies[i];
        let down = op.state.mode == OperatorMode::Down;
        let own = match op.state.mode {
            OperatorMode::Falling => true,
            OperatorMode::Down => false,
            OperatorMode::Standing | OperatorMode::Walking => op.near_event(self.time_secs, h, self.walk_trigger_secs),
        };
        let reach = [0, 1, 2].map(|k| StepControl::reach_m(body, k, h));
        // A body at rest takes no step, however near the others are.
        let near_another = !down
            && (everyone_near
                || lists.is_near_another(i, bodies, &reach, |j, k| StepControl::reach_m(&bodies[j], k, h)));
        let near = near_another || (!down && lists.is_near_an_obstacle(i, bodies, self.obstacles, &reach));
        // An operator at the contact step for an event of its own, that
        // nothing can touch through the window, takes all its contact
        // steps at once: no other body, obstacle or the floor is within
        // its reach, so each one's contact forces would be zero.
        let alone = own && !near && clear_of_the_floor(body, &reach);
        // A body at rest does not move: it only needs its contacts found.
        let fine = (own || near) && !down && !alone;
        // One that no other body can reach can only touch obstacles and the
        // floor, which stand still: it takes its window apart from the
        // others, with its own contacts, and is not searched with them.
        let apart = self.apart && fine && !near_another;
        let plan = if apart {
            OperatorStep::Apart
        } else if fine {
            OperatorStep::Fine
        } else if alone {
            OperatorStep::Alone
        } else {
            OperatorStep::Coarse
        };
        let fine = fine && !apart;
        (fine, fine || down, plan)
    }
}

/// Whether none of a body's head and hip can reach the floor within its
/// reaches (MODEL.md §3.4: only a falling body has floor contacts, and the
/// feet stand on it by construction).
fn clear_of_the_floor(body: &ContactBody, reach_m: &[f64; 3]) -> bool {
    [ParticleKind::Head, ParticleKind::Hip].iter().all(|kind| {
        let k = kind.index();
        body.position_m[k].z - body.radius_m[k] > reach_m[k]
    })
}
