use std::path::Path;
use std::sync::{Arc, OnceLock};

use glam::DVec2;

use super::validate::{point, validate_body, validate_contact, validate_layout};
use super::{
    DocumentFormat, GroundMotionSource, Issue, Issues, Layout, LayoutSource, OperatorSpec, Scaling, Scenario,
    ScenarioError, parse_document, read_text,
};
use crate::control::PlaneController;
use crate::ground_motion::{GroundMotion, JmaIntensity};
use crate::obstacle::{ObstacleBox, ObstacleKind, ObstacleSet};
use crate::operator::{Body, OperatorState, ParticleGeometry, ParticleKind, Plane, PlaneCoefficients};

/// One operator, ready to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedOperator {
    /// Unique name.
    pub name: String,
    /// The body, after stature scaling.
    pub body: Body,
    /// Starting CoP, m.
    pub start_m: DVec2,
    /// Starting heading, rad.
    pub heading_rad: f64,
    /// Waypoints then the goal, m (empty for an operator who stands).
    pub route_m: Vec<DVec2>,
    /// m/s.
    pub walking_speed_m_s: f64,
    /// s.
    pub reaction_delay_secs: f64,
}

/// A scenario with its layout and ground motion loaded and every check
/// passed: what the runner needs, and nothing it has to look up again.
#[derive(Clone, Debug)]
pub struct ResolvedScenario {
    /// The document as written.
    pub scenario: Scenario,
    /// Display name: the scenario's own, or its file stem.
    pub name: String,
    /// The room.
    pub layout: Layout,
    /// Walls and furniture as rapier colliders.
    pub obstacles: Arc<ObstacleSet>,
    /// The floor's motion in floor axes (scaled, rotated, windowed), m/s².
    pub ground_motion: GroundMotion,
    /// The operators.
    pub operators: Vec<ResolvedOperator>,
    /// Simulated time, s.
    pub duration_secs: f64,
    /// When the composite floor acceleration first reaches the walking threshold, s.
    pub walk_trigger_secs: Option<f64>,
    /// Problems worth a look that do not stop a run.
    pub warnings: Vec<Issue>,
    /// [`GroundMotion::jma_intensity`] of `ground_motion`, made on first
    /// use: every run's summary reports it, and filtering a 190 s record
    /// for it took a thirteenth of the instructions of a run of one
    /// standing operator (BENCHMARKS.md).
    jma_intensity: OnceLock<JmaIntensity>,
}

/// Steps a contact must span at least, for the stiffest pair, so that the
/// spring-dashpot law is resolved in time (MODEL.md §6).
pub const MIN_STEPS_PER_CONTACT: f64 = 10.0;

impl ResolvedScenario {
    /// Loads, resolves and checks a scenario file.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = read_text(path)?;
        let scenario: Scenario = parse_document(&text, DocumentFormat::of_path(path), path)?;
        Self::resolve(scenario, path)
    }

    /// Resolves a parsed scenario; relative paths in it are relative to
    /// `path`'s directory, and errors name `path`.
    pub fn resolve(scenario: Scenario, path: &Path) -> Result<Self, ScenarioError> {
        let base = path.parent().map(Path::to_owned).unwrap_or_default();
        let layout = match &scenario.layout {
            LayoutSource::Inline(layout) => layout.clone(),
            LayoutSource::File(file) => {
                let layout_path = base.join(file);
                let layout = Layout::from_path(&layout_path)?;
                let mut issues = Issues::default();
                validate_layout(&layout, "", &mut issues);
                if !issues.is_ok() {
                    return Err(ScenarioError::Invalid {
                        path: layout_path,
                        issues: issues.errors,
                    });
                }
                layout
            }
        };
        let obstacles = Arc::new(ObstacleSet::new(ObstacleBox::from_layout(&layout)));
        let mut issues = Issues::default();
        let layout_prefix = match scenario.layout {
            LayoutSource::Inline(_) => "layout.",
            LayoutSource::File(_) => "",
        };
        if !layout_prefix.is_empty() {
            validate_layout(&layout, layout_prefix, &mut issues);
        }
        let operators = check_scenario(&scenario, &layout, &obstacles, &mut issues);
        let invalid = |issues: Vec<Issue>| ScenarioError::Invalid {
            path: path.to_owned(),
            issues,
        };
        if !issues.is_ok() {
            return Err(invalid(issues.errors));
        }
        let ground_motion = load_ground_motion(&scenario, &base, &mut issues)?;
        if !issues.is_ok() {
            return Err(invalid(issues.errors));
        }
        // A window says how long the scenario is meant to run, even where the
        // record's last sample falls a little past its end.
        let default_duration = match scenario.ground_motion.window_secs {
            Some([start, end]) => (end - start).min(ground_motion.duration_secs()),
            None => ground_motion.duration_secs(),
        };
        let duration_secs = scenario.duration_secs.unwrap_or(default_duration);
        if duration_secs > ground_motion.duration_secs() + 1e-9 {
            issues.warning(
                "duration_secs",
                format!(
                    "runs {duration_secs} s but the ground motion lasts {:.2} s; the floor is still after that",
                    ground_motion.duration_secs()
                ),
                None,
            );
        }
        if !(duration_secs > 0.0) {
            issues.error("duration_secs", format!("must be positive, got {duration_secs}"));
            return Err(invalid(issues.errors));
        }
        let walk_trigger_secs = ground_motion.first_time_composite_reaches(scenario.walk_threshold_gal * 0.01);
        let name = if scenario.name.is_empty() {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        } else {
            scenario.name.clone()
        };
        Ok(Self {
            scenario,
            name,
            layout,
            obstacles,
            ground_motion,
            operators,
            duration_secs,
            walk_trigger_secs,
            warnings: issues.warnings,
            jma_intensity: OnceLock::new(),
        })
    }

    /// The JMA instrumental intensity of the ground motion as resolved
    /// (MODEL.md §5), computed once per resolved scenario.
    pub fn jma_intensity(&self) -> JmaIntensity {
        *self.jma_intensity.get_or_init(|| self.ground_motion.jma_intensity())
    }
}

/// Every check of a scenario that needs no file besides its layout: numbers,
/// bodies, controllers, placements and routes. The editor runs this live.
pub fn check_scenario(
    scenario: &Scenario,
    layout: &Layout,
    obstacles: &ObstacleSet,
    issues: &mut Issues,
) -> Vec<ResolvedOperator> {
    issues.positive("dt_secs", scenario.dt_secs);
    if let Some(d) = scenario.duration_secs {
        issues.positive("duration_secs", d);
    }
    issues.within("walk_threshold_gal", scenario.walk_threshold_gal, 0.1, 2000.0, "cm/s²");
    if issues.finite("output_rate_hz", scenario.output_rate_hz) {
        let steps = 1.0 / (scenario.output_rate_hz * scenario.dt_secs);
        if !(scenario.output_rate_hz > 0.0) || !(steps >= 1.0 - 1e-9) || (steps - steps.round()).abs() > 1e-6 * steps {
            issues.error(
                "output_rate_hz",
                format!(
                    "1 / (output_rate_hz × dt_secs) must be a whole number of steps, got {steps} for {} Hz and {} s",
                    scenario.output_rate_hz, scenario.dt_secs
                ),
            );
        }
    }
    check_coarse_dt(scenario, issues);
    validate_contact(&scenario.contact, "contact.", issues);
    scenario.injury.issues("injury.", issues);
    check_ground_motion_spec(scenario, issues);
    if scenario.operators.is_empty() {
        issues.error("operators", "a scenario needs at least one operator");
    }
    let mut operators = Vec::new();
    let mut solved = Vec::new();
    for (i, spec) in scenario.operators.iter().enumerate() {
        if let Some(op) = check_operator(spec, i, layout, obstacles, &mut solved, issues) {
            operators.push(op);
        }
    }
    check_names_and_overlaps(&operators, issues);
    if issues.is_ok() {
        check_dt(scenario, &operators, issues);
    }
    operators
}

/// Step control (docs/step-control.md): the coarse step is a whole number of
/// contact steps, and the output period a whole number of coarse steps, so
/// that every operator is in step at each output frame.
fn check_coarse_dt(scenario: &Scenario, issues: &mut Issues) {
    let Some(coarse) = scenario.coarse_dt_secs else {
        return;
    };
    let whole = |x: f64| x >= 1.0 - 1e-9 && (x - x.round()).abs() <= 1e-6 * x;
    issues.positive("coarse_dt_secs", coarse);
    if !(coarse > 0.0 && coarse.is_finite() && scenario.dt_secs > 0.0) {
        return;
    }
    let ratio = coarse / scenario.dt_secs;
    if !whole(ratio) {
        issues.error(
            "coarse_dt_secs",
            format!(
                "must be a whole multiple of dt_secs ({} s), got {coarse} s ({ratio:.3} steps)",
                scenario.dt_secs
            ),
        );
        return;
    }
    if scenario.output_rate_hz > 0.0 {
        let per_frame = 1.0 / (scenario.output_rate_hz * coarse);
        if !whole(per_frame) {
            issues.error(
                "coarse_dt_secs",
                format!(
                    "the output period (1 / {} Hz) must be a whole number of coarse steps, got {per_frame:.3} of {coarse} s",
                    scenario.output_rate_hz
                ),
            );
        }
    }
}

fn check_ground_motion_spec(scenario: &Scenario, issues: &mut Issues) {
    let gm = &scenario.ground_motion;
    issues.finite("ground_motion.axis_rotation_deg", gm.axis_rotation_deg);
    match gm.scale {
        Scaling::None => {}
        Scaling::Factor(f) => issues.positive("ground_motion.scale", f),
        Scaling::PgaGal(g) => issues.within("ground_motion.scale", g, 0.01, 10_000.0, "gal (cm/s²)"),
        Scaling::JmaIntensity(i) => issues.within("ground_motion.scale", i, 0.0, 7.5, "JMA intensity"),
    }
    if let Some([start, end]) = gm.window_secs {
        issues.non_negative("ground_motion.window_secs[0]", start);
        if issues.finite("ground_motion.window_secs[1]", end) && end <= start {
            issues.error(
                "ground_motion.window_secs",
                format!("the end must be after the start, got [{start}, {end}]"),
            );
        }
    }
    if let GroundMotionSource::Record { files, .. } = &gm.source
        && files.is_empty()
    {
        issues.error("ground_motion.source.files", "name at least one record file");
    }
}

fn check_operator(
    spec: &OperatorSpec,
    i: usize,
    layout: &Layout,
    obstacles: &ObstacleSet,
    solved: &mut Vec<(Body, [Option<String>; 2])>,
    issues: &mut Issues,
) -> Option<ResolvedOperator> {
    let p = format!("operators[{i}]");
    let before = issues.errors.len();
    if spec.name.trim().is_empty() {
        issues.error(format!("{p}.name"), "an operator needs a name");
    }
    let [fx, fy] = layout.floor_size_m;
    let inside = |q: [f64; 2]| q[0] >= 0.0 && q[1] >= 0.0 && q[0] <= fx && q[1] <= fy;
    let mut route_fields = vec![(format!("{p}.start_m"), spec.start_m)];
    route_fields.extend(
        spec.waypoints_m
            .iter()
            .enumerate()
            .map(|(k, w)| (format!("{p}.waypoints_m[{k}]"), *w)),
    );
    route_fields.extend(spec.goal_m.map(|g| (format!("{p}.goal_m"), g)));
    for (field, q) in &route_fields {
        if point(issues, field, *q) && !inside(*q) {
            issues.error_at(
                field.clone(),
                format!("({}, {}) is off the {fx} × {fy} m floor", q[0], q[1]),
                *q,
            );
        }
    }
    if let Some(h) = spec.heading_deg {
        issues.finite(&format!("{p}.heading_deg"), h);
    }
    issues.within(
        &format!("{p}.walking_speed_m_s"),
        spec.walking_speed_m_s,
        0.0,
        3.0,
        "m/s; a person walks at about 1.3 m/s",
    );
    issues.within(
        &format!("{p}.reaction_delay_secs"),
        spec.reaction_delay_secs,
        0.0,
        3600.0,
        "s",
    );
    if let Some(s) = spec.stature {
        issues.within(&format!("{p}.stature.height_m"), s.height_m, 0.5, 2.5, "m, not cm");
        issues.within(&format!("{p}.stature.mass_kg"), s.mass_kg, 10.0, 300.0, "kg");
    }
    let body = spec.effective_body();
    validate_body(&body, &format!("{p}.body."), issues);
    if issues.errors.len() > before {
        return None;
    }
    // A crowd of like bodies needs one Riccati solution, not one each.
    let verdicts = match solved.iter().find(|(b, _)| *b == body) {
        Some((_, verdicts)) => verdicts.clone(),
        None => {
            let verdicts = Plane::ALL.map(|plane| {
                let params = body.plane(plane);
                let coefficients = PlaneCoefficients::new(&body, params);
                PlaneController::new(&coefficients, params, body.gravity_m_s2)
                    .err()
                    .map(|e| e.to_string())
            });
            solved.push((body.clone(), verdicts.clone()));
            verdicts
        }
    };
    for (plane, verdict) in Plane::ALL.into_iter().zip(verdicts) {
        if let Some(e) = verdict {
            let name = match plane {
                Plane::Sagittal => "sagittal",
                Plane::Frontal => "frontal",
            };
            issues.error(format!("{p}.body.{name}.control"), e);
        }
    }
    let start_m = DVec2::from(spec.start_m);
    let route_m: Vec<DVec2> = spec.route_m().into_iter().map(DVec2::from).collect();
    let heading_rad = match spec.heading_deg {
        Some(h) => h.to_radians(),
        None => route_m
            .iter()
            .find_map(|q| (*q - start_m).try_normalize())
            .map_or(0.0, DVec2::to_angle),
    };
    // Particles overlapping an obstacle at the start would be thrown out by
    // a huge contact force in the first step.
    let state = OperatorState::upright(start_m, heading_rad);
    let geometry = ParticleGeometry::new(&body, &state);
    for kind in ParticleKind::ALL {
        let centre = geometry.position(kind);
        for contact in obstacles.sphere_contacts(centre, body.particle_radius_m(kind)) {
            let obstacle = &obstacles.boxes()[contact.obstacle];
            let what = match obstacle.kind {
                ObstacleKind::Wall => "wall",
                ObstacleKind::Furniture(_) => "furniture",
            };
            issues.error_at(
                format!("{p}.start_m"),
                format!(
                    "{} starts inside {what} \"{}\": the {} overlaps it by {:.3} m",
                    spec.name,
                    obstacle.name,
                    kind.name(),
                    contact.overlap_m
                ),
                spec.start_m,
            );
        }
    }
    let mut from = start_m;
    for (k, to) in route_m.iter().enumerate() {
        for obstacle in obstacles.boxes() {
            if !obstacle.footprint_crosses_segment(from, *to) {
                continue;
            }
            let field = if k + 1 == route_m.len() && spec.goal_m.is_some() {
                format!("{p}.goal_m")
            } else {
                format!("{p}.waypoints_m[{k}]")
            };
            let mid = 0.5 * (from + *to);
            match obstacle.kind {
                ObstacleKind::Wall => issues.error_at(
                    field,
                    format!("the route of {} passes through wall \"{}\"", spec.name, obstacle.name),
                    mid.to_array(),
                ),
                ObstacleKind::Furniture(_) => issues.warning(
                    field,
                    format!(
                        "the route of {} passes through furniture \"{}\"",
                        spec.name, obstacle.name
                    ),
                    Some(mid.to_array()),
                ),
            }
        }
        from = *to;
    }
    Some(ResolvedOperator {
        name: spec.name.clone(),
        body,
        start_m,
        heading_rad,
        route_m,
        walking_speed_m_s: spec.walking_speed_m_s,
        reaction_delay_secs: spec.reaction_delay_secs,
    })
}

fn check_names_and_overlaps(operators: &[ResolvedOperator], issues: &mut Issues) {
    for (j, b) in operators.iter().enumerate() {
        for (i, a) in operators[..j].iter().enumerate() {
            if a.name == b.name {
                issues.error(
                    format!("operators[{j}].name"),
                    format!("\"{}\" is already the name of operators[{i}]", b.name),
                );
            }
            let gap = a.start_m.distance(b.start_m) - (a.body.hip_radius_m + b.body.hip_radius_m);
            if gap < 0.0 {
                issues.error_at(
                    format!("operators[{j}].start_m"),
                    format!("{} starts overlapping {} by {:.3} m", b.name, a.name, -gap),
                    b.start_m.to_array(),
                );
            }
        }
    }
}

/// Rejects a step too coarse for the stiffest contact the scenario can
/// produce: the pair with the highest `√(K / m)` (MODEL.md §4, §6).
fn check_dt(scenario: &Scenario, operators: &[ResolvedOperator], issues: &mut Issues) {
    let mut fastest: Option<(f64, String)> = None;
    let mut consider = |omega: f64, what: String| {
        if fastest.as_ref().is_none_or(|(w, _)| omega > *w) {
            fastest = Some((omega, what));
        }
    };
    for op in operators {
        let c = PlaneCoefficients::new(&op.body, &op.body.sagittal);
        for kind in ParticleKind::ALL {
            let k = scenario.contact.stiffness(kind).normal_n_per_m;
            let m = c.apparent_mass_kg(kind);
            consider(
                (k / m).sqrt(),
                format!("{} {} against an obstacle", op.name, kind.name()),
            );
            if operators.len() > 1 {
                // Two like particles of like bodies: half the mass.
                consider(
                    (2.0 * k / m).sqrt(),
                    format!("{} {} against another {}", op.name, kind.name(), kind.name()),
                );
            }
        }
    }
    if let Some((omega, what)) = fastest {
        let contact_secs = std::f64::consts::PI / omega;
        let max_dt = contact_secs / MIN_STEPS_PER_CONTACT;
        if scenario.dt_secs > max_dt {
            issues.error(
                "dt_secs",
                format!(
                    "{} s is too large for the stiffest contact ({what}, which lasts about {:.2} ms): use at most {:.1e} s, {} steps per contact",
                    scenario.dt_secs,
                    contact_secs * 1e3,
                    max_dt,
                    MIN_STEPS_PER_CONTACT
                ),
            );
        }
    }
}

fn load_ground_motion(scenario: &Scenario, base: &Path, issues: &mut Issues) -> Result<GroundMotion, ScenarioError> {
    let spec = &scenario.ground_motion;
    let mut motion = spec.load_unwindowed(base)?;
    if let Some([start, end]) = spec.window_secs {
        if start >= motion.duration_secs() {
            issues.error(
                "ground_motion.window_secs[0]",
                format!(
                    "starts at {start} s but the record lasts {:.2} s",
                    motion.duration_secs()
                ),
            );
            return Ok(motion);
        }
        if end > motion.duration_secs() + 1e-9 {
            issues.warning(
                "ground_motion.window_secs[1]",
                format!("ends at {end} s but the record lasts {:.2} s", motion.duration_secs()),
                None,
            );
        }
        motion = motion.windowed(start, end);
    }
    Ok(motion)
}
