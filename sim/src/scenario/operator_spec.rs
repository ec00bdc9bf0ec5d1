use serde::{Deserialize, Serialize};

use crate::operator::{Body, Stature};

/// One operator as a scenario describes it (MODEL.md §2, §3.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OperatorSpec {
    /// Unique name, used in every report, e.g. `model-1` or `reactor operator`.
    pub name: String,
    /// Where the CoP starts, m.
    pub start_m: [f64; 2],
    /// Initial heading, degrees counter-clockwise from +x. Without it the
    /// operator faces the first point of the route (or +x with no route).
    #[serde(default)]
    pub heading_deg: Option<f64>,
    /// Points to walk through before the goal, m.
    #[serde(default)]
    pub waypoints_m: Vec<[f64; 2]>,
    /// Where to walk to once the floor shakes, m. Without it the operator stands.
    #[serde(default)]
    pub goal_m: Option<[f64; 2]>,
    /// Walking speed of the CoP reference, m/s.
    #[serde(default = "OperatorSpec::default_walking_speed_m_s")]
    pub walking_speed_m_s: f64,
    /// Delay between the walking trigger and this operator setting off, s.
    #[serde(default)]
    pub reaction_delay_secs: f64,
    /// Scale the body from the default 1.70 m, 65 kg to this person (MODEL.md §2.4).
    #[serde(default)]
    pub stature: Option<Stature>,
    /// Body parameters; any field left out keeps the default of MODEL.md §2.4.
    /// A default body is not written out, so saved files stay as short as
    /// hand-written ones.
    #[serde(default, skip_serializing_if = "OperatorSpec::body_is_default")]
    pub body: Body,
}

impl OperatorSpec {
    /// A cautious walk on a shaking floor; the paper's cases use 0.3-0.5 m/s (MODEL.md §4).
    pub const DEFAULT_WALKING_SPEED_M_S: f64 = 0.5;

    fn default_walking_speed_m_s() -> f64 {
        Self::DEFAULT_WALKING_SPEED_M_S
    }

    fn body_is_default(body: &Body) -> bool {
        *body == Body::default()
    }

    /// A standing operator with the default body.
    pub fn standing(name: impl Into<String>, start_m: [f64; 2]) -> Self {
        Self {
            name: name.into(),
            start_m,
            heading_deg: None,
            waypoints_m: Vec::new(),
            goal_m: None,
            walking_speed_m_s: Self::DEFAULT_WALKING_SPEED_M_S,
            reaction_delay_secs: 0.0,
            stature: None,
            body: Body::default(),
        }
    }

    /// The route after the start: waypoints, then the goal.
    pub fn route_m(&self) -> Vec<[f64; 2]> {
        let mut route = self.waypoints_m.clone();
        route.extend(self.goal_m);
        route
    }

    /// The body after scaling to the stature, if one is given.
    pub fn effective_body(&self) -> Body {
        match self.stature {
            Some(stature) => self.body.scaled_to(Stature::DEFAULT, stature),
            None => self.body.clone(),
        }
    }
}
