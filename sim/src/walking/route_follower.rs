use glam::DVec2;

/// Where the CoP reference is and how fast it moves (MODEL.md §3.2).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RouteReference {
    /// `p_ref`, m.
    pub position_m: DVec2,
    /// `v_ref`, m/s.
    pub velocity_m_s: DVec2,
}

/// Moves the CoP reference along a route (start → waypoints → goal) at the
/// operator's walking speed, ramped up over [`Self::RAMP_SECS`], waits while
/// it leads the CoP by more than the step-out limit, and stops at the goal
/// (MODEL.md §3.2).
///
/// The reference slows down over the last stretch as it sped up, at the
/// same constant deceleration, so that it comes to rest at the goal: a
/// reference stopping dead from walking speed made the CoP overshoot the
/// goal by about a quarter of a metre.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteFollower {
    points_m: Vec<DVec2>,
    /// Length of the route from each point to the goal, m.
    to_goal_m: Vec<f64>,
    /// Each segment's unit direction and its angle, made once: a walking
    /// operator asks for both at every contact step, and a normalisation and
    /// an `atan2` per step showed in the profile (BENCHMARKS.md). The same
    /// arithmetic as at the step, so the same bits.
    segments: Vec<Option<(DVec2, f64)>>,
    segment: usize,
    position_m: DVec2,
    walking_speed_m_s: f64,
    walking_secs: Option<f64>,
}

impl RouteFollower {
    /// Time over which the walking speed ramps up from rest, s.
    pub const RAMP_SECS: f64 = 1.0;

    /// A follower at `start_m` that will walk through `route_m` (waypoints, then the goal).
    pub fn new(start_m: DVec2, route_m: &[DVec2], walking_speed_m_s: f64) -> Self {
        let mut points_m = vec![start_m];
        // Repeated points would give zero-length segments without a direction.
        for p in route_m {
            if points_m.last().is_none_or(|last| last.distance(*p) > 1e-9) {
                points_m.push(*p);
            }
        }
        let mut to_goal_m = vec![0.0; points_m.len()];
        for i in (0..points_m.len().saturating_sub(1)).rev() {
            to_goal_m[i] = to_goal_m[i + 1] + points_m[i].distance(points_m[i + 1]);
        }
        let segments = points_m
            .windows(2)
            .map(|w| (w[1] - w[0]).try_normalize().map(|d| (d, d.to_angle())))
            .collect();
        Self {
            to_goal_m,
            segments,
            points_m,
            segment: 0,
            position_m: start_m,
            walking_speed_m_s,
            walking_secs: None,
        }
    }

    /// Whether the route leads anywhere.
    pub fn has_route(&self) -> bool {
        self.points_m.len() > 1
    }

    /// The goal, or the start for an operator without a route.
    pub fn goal_m(&self) -> DVec2 {
        self.points_m.last().copied().unwrap_or(self.position_m)
    }

    /// Whether the reference has reached the goal.
    pub fn arrived(&self) -> bool {
        self.segment + 1 >= self.points_m.len()
    }

    /// The current reference point, m.
    pub fn position_m(&self) -> DVec2 {
        self.position_m
    }

    /// Direction of the segment the reference is on, if it is still moving.
    pub fn direction(&self) -> Option<DVec2> {
        if self.arrived() {
            return None;
        }
        self.segments[self.segment].map(|(d, _)| d)
    }

    /// The heading an operator should turn towards: along the current segment,
    /// or for one still at the start, towards the first route point.
    pub fn heading_target_rad(&self) -> Option<f64> {
        if self.arrived() {
            return None;
        }
        self.segments[self.segment].map(|(_, angle)| angle)
    }

    /// Starts walking (the reference begins to move).
    pub fn start(&mut self) {
        if self.walking_secs.is_none() {
            self.walking_secs = Some(0.0);
        }
    }

    /// Whether the reference moves at the walking speed for the next
    /// `horizon_secs`: past its ramp, not yet slowing for the goal, and not
    /// about to turn a corner. Then one step of `horizon_secs` puts it where
    /// many short ones would (step control, docs/step-control.md).
    pub fn is_cruising(&self, horizon_secs: f64) -> bool {
        let Some(walked_secs) = self.walking_secs else {
            return false;
        };
        if walked_secs < Self::RAMP_SECS || self.arrived() {
            return false;
        }
        let reach_m = self.walking_speed_m_s * horizon_secs;
        let to_corner_m = self.position_m.distance(self.points_m[self.segment + 1]);
        let left_m = to_corner_m + self.to_goal_m[self.segment + 1] - reach_m;
        let deceleration = self.walking_speed_m_s / Self::RAMP_SECS;
        to_corner_m > reach_m && (2.0 * deceleration * left_m).sqrt() > self.walking_speed_m_s
    }

    /// The walking speed, m/s.
    pub fn walking_speed_m_s(&self) -> f64 {
        self.walking_speed_m_s
    }

    /// Whether the reference reaches a waypoint, where its direction
    /// changes at once, within `reach_m` along the route (step control,
    /// docs/step-control.md). The goal is not one: there it has slowed to
    /// rest.
    pub fn corner_within(&self, reach_m: f64) -> bool {
        let next = self.segment + 1;
        next + 1 < self.points_m.len() && self.position_m.distance(self.points_m[next]) <= reach_m
    }

    /// Advances the reference by one step of `dt_secs` and returns it.
    ///
    /// `cop_m` is the operator's current CoP: the reference does not move while
    /// it leads the CoP along the route by more than `step_out_m`, so a blocked
    /// operator does not push without end.
    pub fn advance(&mut self, dt_secs: f64, cop_m: DVec2, step_out_m: f64) -> RouteReference {
        let Some(walked_secs) = self.walking_secs else {
            return self.still();
        };
        let Some(direction) = self.direction() else {
            return self.still();
        };
        self.walking_secs = Some(walked_secs + dt_secs);
        if (self.position_m - cop_m).dot(direction) > step_out_m {
            return self.still();
        }
        let ramp = (walked_secs / Self::RAMP_SECS).clamp(0.0, 1.0);
        let deceleration = self.walking_speed_m_s / Self::RAMP_SECS;
        let to_corner_m = self.position_m.distance(self.points_m[self.segment + 1]);
        let left_m = to_corner_m + self.to_goal_m[self.segment + 1];
        let stopping = (2.0 * deceleration * left_m).sqrt();
        let speed = (self.walking_speed_m_s * ramp).min(stopping);
        let mut remaining = speed * dt_secs;
        // The first distance to the corner is the one just taken: a square
        // root less at every contact step of a walker.
        let mut first = Some(to_corner_m);
        while remaining > 0.0 && !self.arrived() {
            let end = self.points_m[self.segment + 1];
            let left = first.take().unwrap_or_else(|| self.position_m.distance(end));
            if remaining < left {
                self.position_m += (end - self.position_m) * (remaining / left);
                remaining = 0.0;
            } else {
                self.position_m = end;
                remaining -= left;
                self.segment += 1;
            }
        }
        match self.direction() {
            Some(d) => RouteReference {
                position_m: self.position_m,
                velocity_m_s: d * speed,
            },
            None => self.still(),
        }
    }

    fn still(&self) -> RouteReference {
        RouteReference {
            position_m: self.position_m,
            velocity_m_s: DVec2::ZERO,
        }
    }
}
