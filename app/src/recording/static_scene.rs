use anyhow::Context as _;
use glam::{DVec2, DVec3};
use quakesway_sim::ground_motion::{GroundDisplacement, GroundMotion};
use quakesway_sim::obstacle::{ObstacleBox, ObstacleKind};
use quakesway_sim::operator::ParticleKind;
use quakesway_sim::scenario::{ResolvedOperator, ResolvedScenario};
use rerun::{
    Boxes3D, Capsules3D, Ellipsoids3D, FillMode, LineStrips3D, Points3D, Quaternion, RecordingStream, Scalars,
    SeriesLines, TextDocument, TimeColumn, ViewCoordinates,
};

use super::blueprint::Eye;
use super::contact_episodes::ContactEpisodes;
use super::palette::{Palette, color};
use super::{EntityPaths, RecordingOptions, TIMELINE};

/// Everything about a run that does not change, as the recording needs it:
/// the room, the operators' bodies and routes, the floor's motion. Taken
/// from the scenario on the simulation thread, logged by the worker.
#[derive(Clone, Debug)]
pub(crate) struct StaticScene {
    /// Scenario name.
    pub name: String,
    /// Floor extent, m.
    pub floor_size_m: [f64; 2],
    /// Walls (split at doors) and furniture.
    pub boxes: Vec<ObstacleBox>,
    /// The operators, in scenario order.
    pub operators: Vec<ResolvedOperator>,
    /// The floor's acceleration as the run uses it.
    pub ground_motion: GroundMotion,
    /// Walking threshold, gal.
    pub walk_threshold_gal: f64,
    /// Simulated time, s.
    pub duration_secs: f64,
}

/// Density of the body, kg/m³: about that of water (Dempster 1955), which
/// sizes the legs' and the trunk's capsules from their masses and lengths.
const BODY_DENSITY_KG_M3: f64 = 1000.0;
/// Radius of the CoP marker, m.
const COP_RADIUS_M: f32 = 0.04;
/// Floor slab thickness, m (below z = 0).
const FLOOR_THICKNESS_M: f64 = 0.02;

impl StaticScene {
    /// The static parts of `scenario`.
    pub fn of(scenario: &ResolvedScenario) -> Self {
        Self {
            name: scenario.name.clone(),
            floor_size_m: scenario.layout.floor_size_m,
            boxes: scenario.obstacles.boxes().to_vec(),
            operators: scenario.operators.clone(),
            ground_motion: scenario.ground_motion.clone(),
            walk_threshold_gal: scenario.scenario.walk_threshold_gal,
            duration_secs: scenario.duration_secs,
        }
    }

    /// Where the 3D view's eye starts: overlooking where the operators are
    /// and go, or the whole floor when there are none.
    pub fn eye(&self) -> Eye {
        let mut points = self
            .operators
            .iter()
            .flat_map(|o| std::iter::once(o.start_m).chain(o.route_m.iter().copied()));
        let Some(first) = points.next() else {
            return Eye::overlooking([0.0, 0.0], self.floor_size_m);
        };
        let (min, max) = points.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p)));
        Eye::overlooking(min.to_array(), max.to_array())
    }

    /// The operators' names.
    pub fn operator_names(&self) -> Vec<String> {
        self.operators.iter().map(|o| o.name.clone()).collect()
    }

    /// Logs the room, the operators' static parts, the series styles, the
    /// whole-run floor series and the legend.
    pub fn log(
        &self,
        rec: &RecordingStream,
        options: &RecordingOptions,
        displacement: &GroundDisplacement,
    ) -> anyhow::Result<()> {
        self.log_room(rec, options)?;
        for (i, op) in self.operators.iter().enumerate() {
            self.log_operator(rec, i, op)?;
        }
        self.log_floor_series(rec, displacement)?;
        rec.log_static(EntityPaths::LEGEND, &TextDocument::from_markdown(self.legend(options)))?;
        Ok(())
    }

    fn log_room(&self, rec: &RecordingStream, options: &RecordingOptions) -> anyhow::Result<()> {
        rec.log_static(EntityPaths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())?;
        let [fx, fy] = self.floor_size_m;
        let half = [0.5 * fx, 0.5 * fy, 0.5 * FLOOR_THICKNESS_M];
        rec.log_static(
            EntityPaths::FLOOR,
            &Boxes3D::from_centers_and_half_sizes([f32x3([half[0], half[1], -half[2]])], [f32x3(half)])
                .with_fill_mode(FillMode::Solid)
                .with_colors([color(Palette::FLOOR)])
                .with_labels([format!("floor {fx} × {fy} m")]),
        )?;
        let walls: Vec<&ObstacleBox> = self.boxes.iter().filter(|b| b.kind == ObstacleKind::Wall).collect();
        let furniture: Vec<&ObstacleBox> = self.boxes.iter().filter(|b| b.kind != ObstacleKind::Wall).collect();
        for (path, boxes) in [(EntityPaths::WALLS, walls), (EntityPaths::FURNITURE, furniture)] {
            if boxes.is_empty() {
                continue;
            }
            rec.log_static(
                path,
                &Boxes3D::from_centers_and_half_sizes(
                    boxes.iter().map(|b| f32x3(b.centre_m.to_array())),
                    boxes.iter().map(|b| f32x3(b.half_extents_m.to_array())),
                )
                .with_quaternions(boxes.iter().map(|b| yaw_quaternion(b.yaw_rad)))
                .with_fill_mode(FillMode::Solid)
                .with_colors(boxes.iter().map(|b| color(Palette::obstacle(b.kind))))
                .with_labels(boxes.iter().map(|b| b.name.clone())),
            )?;
        }
        if options.absolute_view {
            let corners = [[0.0, 0.0], [fx, 0.0], [fx, fy], [0.0, fy], [0.0, 0.0]];
            rec.log_static(
                EntityPaths::REST_OUTLINE,
                &LineStrips3D::new([corners.map(|[x, y]| f32x3([x, y, 0.0]))])
                    .with_colors([color(Palette::REST_OUTLINE)])
                    .with_radii([0.01])
                    .with_labels(["floor at rest"]),
            )?;
        }
        Ok(())
    }

    fn log_operator(&self, rec: &RecordingStream, index: usize, op: &ResolvedOperator) -> anyhow::Result<()> {
        let name = &op.name;
        let own = color(Palette::operator(index));
        let route: Vec<[f32; 3]> = std::iter::once(op.start_m)
            .chain(op.route_m.iter().copied())
            .map(|p| on_floor(p, 0.005))
            .collect();
        if route.len() > 1 {
            rec.log_static(
                EntityPaths::operator(name, "route"),
                &LineStrips3D::new([route]).with_colors([own]).with_radii([0.01]),
            )?;
        }
        if let Some(goal) = op.route_m.last() {
            rec.log_static(
                EntityPaths::operator(name, "goal"),
                &Points3D::new([on_floor(*goal, 0.01)])
                    .with_colors([own])
                    .with_radii([0.06])
                    .with_labels([format!("{name}'s goal")]),
            )?;
        }
        // Legs and trunk as cylinders of their mass and length at the
        // body's density (the legs as one capsule for both), and the head.
        let radius = |mass_kg: f64, length_m: f64| {
            (mass_kg / (BODY_DENSITY_KG_M3 * std::f64::consts::PI * length_m)).sqrt() as f32
        };
        let b = &op.body;
        let body = EntityPaths::operator(name, "body");
        rec.log_static(
            body.clone(),
            &Capsules3D::update_fields()
                .with_radii([
                    radius(b.leg_mass_kg, b.leg_length_m),
                    radius(b.trunk_mass_kg, b.trunk_length_m),
                ])
                .with_fill_mode(FillMode::Solid),
        )?;
        let head = b.head_radius_m as f32;
        rec.log_static(
            body.clone(),
            &Ellipsoids3D::update_fields()
                .with_half_sizes([[head; 3]])
                .with_fill_mode(FillMode::Solid)
                .with_labels([name.clone()]),
        )?;
        rec.log_static(
            body,
            &Points3D::update_fields().with_radii([COP_RADIUS_M]).with_colors([own]),
        )?;
        let radii = ParticleKind::ALL.map(|k| {
            let r = b.particle_radius_m(k) as f32;
            [r, r, r]
        });
        rec.log_static(
            EntityPaths::contact_spheres(name),
            &Ellipsoids3D::update_fields()
                .with_half_sizes(radii)
                .with_fill_mode(FillMode::Solid)
                .with_colors([color(Palette::contact_spheres(index))]),
        )?;
        let body_axes = ["forward-backward", "left-right", "vertical"];
        for k in ParticleKind::ALL {
            let names = body_axes.map(|a| format!("{} {a} (N)", k.name()));
            rec.log_static(
                EntityPaths::contact_force(name, k),
                &SeriesLines::new()
                    .with_names(names.clone())
                    .with_colors(Palette::AXES3.map(color)),
            )?;
            if k != ParticleKind::Foot {
                rec.log_static(
                    EntityPaths::floor_impact(name, k),
                    &SeriesLines::new()
                        .with_names(body_axes.map(|a| format!("{} floor impact {a} (N)", k.name())))
                        .with_colors(Palette::AXES3.map(color)),
                )?;
            }
        }
        rec.log_static(
            EntityPaths::head_acceleration(name),
            &SeriesLines::new()
                .with_names(["free-head acceleration (g)"])
                .with_colors([color(Palette::HEAD_ACCELERATION)]),
        )?;
        rec.log_static(
            EntityPaths::angles(name),
            &SeriesLines::new()
                .with_names([
                    "θ1 legs, forward-backward (deg)",
                    "θ2 trunk, forward-backward (deg)",
                    "θ1 legs, left-right (deg)",
                    "θ2 trunk, left-right (deg)",
                ])
                .with_colors(Palette::ANGLES.map(color)),
        )?;
        rec.log_static(
            EntityPaths::cop_displacement(name),
            &SeriesLines::new()
                .with_names([
                    "CoP from its reference, forward-backward (m)",
                    "CoP from its reference, left-right (m)",
                ])
                .with_colors([Palette::AXES3[0], Palette::AXES3[1]].map(color)),
        )?;
        Ok(())
    }

    fn log_floor_series(&self, rec: &RecordingStream, displacement: &GroundDisplacement) -> anyhow::Result<()> {
        let motion = &self.ground_motion;
        let dt = motion.dt_secs;
        let end = self.duration_secs + 1e-9;
        let n = (0..motion.len_samples()).take_while(|&i| i as f64 * dt <= end).count();
        rec.log_static(
            EntityPaths::FLOOR_ACCELERATION,
            &SeriesLines::new()
                .with_names(["x (gal)", "y (gal)", "z (gal)", "triaxial composite (gal)"])
                .with_colors(Palette::FLOOR_SERIES.map(color)),
        )?;
        if n > 0 {
            let times = TimeColumn::new_duration_secs(TIMELINE, (0..n).map(|i| i as f64 * dt));
            let values: Vec<f64> = (0..n)
                .flat_map(|i| {
                    let a = DVec3::from(
                        motion
                            .components_m_s2
                            .each_ref()
                            .map(|c| c.get(i).copied().unwrap_or(0.0)),
                    );
                    [a.x, a.y, a.z, a.length()].map(|v| v * 100.0)
                })
                .collect();
            rec.send_columns(
                EntityPaths::FLOOR_ACCELERATION,
                [times.clone()],
                Scalars::new(values).columns(std::iter::repeat_n(4, n))?,
            )
            .context("cannot log the floor acceleration")?;
            let shown: Vec<f64> = (0..n)
                .flat_map(|i| displacement.at(i as f64 * dt).to_array().map(|d| d * 100.0))
                .collect();
            rec.send_columns(
                EntityPaths::FLOOR_DISPLACEMENT,
                [times],
                Scalars::new(shown).columns(std::iter::repeat_n(3, n))?,
            )
            .context("cannot log the floor displacement")?;
        }
        rec.log_static(
            EntityPaths::FLOOR_DISPLACEMENT,
            &SeriesLines::new()
                .with_names(["x (cm)", "y (cm)", "z (cm)"])
                .with_colors(Palette::AXES3.map(color)),
        )?;
        rec.log_static(
            EntityPaths::WALK_THRESHOLD,
            &SeriesLines::new()
                .with_names([format!("walking threshold ({} gal)", self.walk_threshold_gal)])
                .with_colors([color(Palette::THRESHOLD)]),
        )?;
        rec.send_columns(
            EntityPaths::WALK_THRESHOLD,
            [TimeColumn::new_duration_secs(TIMELINE, [0.0, self.duration_secs])],
            Scalars::new([self.walk_threshold_gal; 2]).columns_of_unit_batches()?,
        )
        .context("cannot log the walking threshold")?;
        Ok(())
    }

    fn legend(&self, options: &RecordingOptions) -> String {
        let frame = if options.absolute_view {
            "**Absolute view**: the room moves with the floor's displacement (baseline-corrected double \
             integration of the record); the grey outline is the floor at rest."
        } else {
            "Floor frame: the room stands still, the floor's motion is the acceleration series."
        };
        let arrow = |n: f64| ContactEpisodes::arrow_length_m(n);
        format!(
            "# {name}\n\n\
             Axes: x east, y north, z up, metres (MODEL.md §1). {frame}\n\n\
             **Bodies**: legs and trunk as capsules sized from their mass and length, and the head, in \
             each operator's own colour: darker while standing, full while walking, paler while \
             falling, dark once down. The head, hip and foot contact spheres are a translucent layer \
             (`contact_spheres`, hide it with its eye icon).\n\n\
             **Contacts**: every contact episode is its own entity under `world/room/contacts`, \
             named `<operator>.<particle>--<other>`, with a labelled arrow on each body at the contact \
             point along the force it feels, and its series: normal and tangential force (N), \
             overlap (mm), closing speed (m/s), normal impulse (N·s). **Arrow length grows with the \
             logarithm of the force**, {per_decade} m per factor of ten above {reference} N (100 N: \
             {a100:.2} m, 1 kN: {a1k:.2} m, 10 kN: {a10k:.2} m, at most {max} m); the label gives the \
             magnitude. Colours: body-body magenta, body-obstacle cyan, body-floor brown.\n\n\
             **Series** (timeline `sim_time`, s): contact forces in the body frame \
             (forward-backward, left-right, vertical, N); the free-head acceleration, g; angles from \
             the vertical, degrees; CoP from its reference in the body frame, m; floor acceleration \
             and the walking threshold, gal; floor displacement, cm. Force plots draw the minimum \
             and maximum within each pixel, so peaks show at any zoom.\n\n\
             Frames at the output rate{every_step}; the angle, CoP and CoP-displacement series stay at \
             the output rate.\n\n\
             **Injury findings** (at the end of the run, each at its time): the `findings` log, and a \
             marker where a head or hip hit, coloured by the operator's severity: none grey-green, \
             minor amber, serious red.",
            name = self.name,
            per_decade = ContactEpisodes::ARROW_M_PER_DECADE,
            reference = ContactEpisodes::ARROW_REFERENCE_N,
            a100 = arrow(100.0),
            a1k = arrow(1000.0),
            a10k = arrow(10_000.0),
            max = ContactEpisodes::ARROW_MAX_M,
            every_step = if options.every_step_during_contact {
                format!(
                    ", and every simulation step of the bodies in an impact, from {:.0} ms before it \
                     starts (a body resting on something stays at the output rate)",
                    options.pre_roll_secs * 1e3
                )
            } else {
                " only".to_owned()
            },
        )
    }
}

/// A point on the floor at height `z`.
fn on_floor(p: DVec2, z: f64) -> [f32; 3] {
    [p.x as f32, p.y as f32, z as f32]
}

/// Metres in single precision, as Rerun stores positions.
pub(crate) fn f32x3(v: [f64; 3]) -> [f32; 3] {
    v.map(|c| c as f32)
}

/// A rotation about +z.
fn yaw_quaternion(yaw_rad: f64) -> Quaternion {
    let (s, c) = (0.5 * yaw_rad).sin_cos();
    Quaternion::from_xyzw([0.0, 0.0, s as f32, c as f32])
}
