use std::sync::Arc;

use arrow_array::{Array, ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt32Array, UInt64Array};
use arrow_schema::{Field, Schema};
use quakesway_sim::runner::{ForcePeak, OperatorSummary};
use quakesway_sim::study::{LevelMeasure, OperatorCoordinates};

use super::CaseResult;

/// One row of `cases.parquet`: one operator of one case.
#[derive(Clone, Copy)]
pub struct CaseRow<'a> {
    /// The case.
    pub result: &'a CaseResult,
    /// The operator's index in the scenario.
    pub index: usize,
}

impl<'a> CaseRow<'a> {
    /// Every row of these results: cases in the given order, operators in scenario order.
    pub fn all(results: &'a [CaseResult]) -> Vec<Self> {
        results
            .iter()
            .flat_map(|result| (0..result.operators.len()).map(move |index| Self { result, index }))
            .collect()
    }

    /// How the case set the operator up.
    pub fn operator(&self) -> &'a OperatorCoordinates {
        &self.result.operators[self.index]
    }

    /// The operator's summary, for a finished case.
    pub fn summary(&self) -> Option<&'a OperatorSummary> {
        self.result.summaries.get(self.index)
    }

    /// Whether this operator is the one the case placed on a grid.
    pub fn moved(&self) -> bool {
        self.operator().cell.is_some()
    }
}

type Column = (Field, ArrayRef);

/// The row's summary: shorthand for the columns below.
fn s<'a>(r: &CaseRow<'a>) -> Option<&'a OperatorSummary> {
    r.summary()
}

/// A nullable column of `name`, its Arrow type that of the array `A`.
fn column<T, A>(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<T>) -> Column
where
    A: Array + FromIterator<Option<T>> + 'static,
{
    let array: A = rows.iter().map(f).collect();
    (Field::new(name, array.data_type().clone(), true), Arc::new(array))
}

fn f64_column(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<f64>) -> Column {
    column::<_, Float64Array>(name, rows, f)
}

fn u64_column(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<u64>) -> Column {
    column::<_, UInt64Array>(name, rows, f)
}

fn u32_column(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<u32>) -> Column {
    column::<_, UInt32Array>(name, rows, f)
}

fn bool_column(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<bool>) -> Column {
    column::<_, BooleanArray>(name, rows, f)
}

fn str_column(name: &str, rows: &[CaseRow], f: impl Fn(&CaseRow) -> Option<String>) -> Column {
    column::<_, StringArray>(name, rows, f)
}

/// The table of `cases.parquet`: the case's coordinates, the operator's
/// setup, the run's status, and everything the operator's summary holds
/// (MODEL.md §6 peaks in the body frame, §8 findings and severity). Null
/// where a case failed or a value does not exist.
pub fn case_table(rows: &[CaseRow], measure: LevelMeasure) -> anyhow::Result<RecordBatch> {
    let mut columns: Vec<Column> = vec![
        u64_column("case_id", rows, |r| Some(r.result.case.id)),
        str_column("record", rows, |r| Some(r.result.case.motion.clone())),
        str_column("level_measure", rows, |_| Some(measure.name().to_owned())),
        f64_column("level", rows, |r| Some(r.result.case.level)),
        f64_column("axis_rotation_deg", rows, |r| Some(r.result.case.axis_rotation_deg)),
        u32_column("position_grid", rows, |r| {
            r.result.case.position.as_ref().map(|p| p.grid as u32)
        }),
        str_column("heading_variation", rows, |r| r.result.case.heading.map(|h| h.label())),
        str_column("gait_variation", rows, |r| {
            r.result.case.gait.map(|g| g.name().to_owned())
        }),
        u32_column("draw", rows, |r| Some(r.result.case.draw)),
        str_column("status", rows, |r| Some(r.result.status().to_owned())),
        str_column("failure", rows, |r| r.result.failure.clone()),
        u32_column("operator_index", rows, |r| Some(r.index as u32)),
        str_column("operator", rows, |r| Some(r.operator().name.clone())),
        bool_column("varied", rows, |r| Some(r.operator().varied)),
        bool_column("moved", rows, |r| Some(r.moved())),
        u32_column("cell_x", rows, |r| r.operator().cell.map(|c| c[0])),
        u32_column("cell_y", rows, |r| r.operator().cell.map(|c| c[1])),
        f64_column("start_x_m", rows, |r| Some(r.operator().start_m[0])),
        f64_column("start_y_m", rows, |r| Some(r.operator().start_m[1])),
        f64_column("heading_deg", rows, |r| r.operator().heading_deg),
        str_column("gait", rows, |r| Some(r.operator().gait.name().to_owned())),
        f64_column("stature_height_m", rows, |r| r.operator().stature.map(|s| s.height_m)),
        f64_column("stature_mass_kg", rows, |r| r.operator().stature.map(|s| s.mass_kg)),
        f64_column("reaction_delay_secs", rows, |r| Some(r.operator().reaction_delay_secs)),
        f64_column("record_jma_intensity", rows, |r| {
            r.result.ground_motion.as_ref().map(|g| g.jma_intensity)
        }),
        f64_column("record_pga_x_gal", rows, |r| {
            r.result.ground_motion.as_ref().map(|g| g.pga_gal[0])
        }),
        f64_column("record_pga_y_gal", rows, |r| {
            r.result.ground_motion.as_ref().map(|g| g.pga_gal[1])
        }),
        f64_column("record_pga_z_gal", rows, |r| {
            r.result.ground_motion.as_ref().map(|g| g.pga_gal[2])
        }),
        f64_column("walking_started_secs", rows, |r| s(r)?.walking_started_secs),
        bool_column("fell", rows, |r| Some(s(r)?.fell)),
        f64_column("fall_secs", rows, |r| s(r)?.fall_secs),
        str_column("fall_direction", rows, |r| {
            s(r)?.fall_direction.map(|d| format!("{d:?}").to_lowercase())
        }),
        f64_column("floor_contact_secs", rows, |r| s(r)?.floor_contact_secs),
        f64_column("head_impact_speed_m_s", rows, |r| s(r)?.head_impact_speed_m_s),
        f64_column("hip_impact_speed_m_s", rows, |r| s(r)?.hip_impact_speed_m_s),
        f64_column("down_secs", rows, |r| s(r)?.down_secs),
        f64_column("reached_goal_secs", rows, |r| s(r)?.reached_goal_secs),
        f64_column("peak_head_displacement_m", rows, |r| {
            Some(s(r)?.peak_head_displacement_m)
        }),
        f64_column("first_contact_secs", rows, |r| s(r)?.first_contact_secs),
        str_column("worst_obstacle", rows, |r| {
            s(r)?.worst_obstacle.as_ref().map(|o| o.obstacle.clone())
        }),
        f64_column("worst_obstacle_force_n", rows, |r| {
            s(r)?.worst_obstacle.as_ref().map(|o| o.peak_force_n)
        }),
    ];
    type Peaks = fn(&OperatorSummary) -> [&ForcePeak; 3];
    let kinds: [(&str, Peaks); 2] = [
        ("contact", |s| s.peak_contact_force_n.all()),
        ("floor", |s| s.peak_floor_impact_n.all()),
    ];
    for (kind, peaks) in kinds {
        for (p, particle) in ["head", "hip", "foot"].iter().enumerate() {
            type Component = fn(&ForcePeak) -> f64;
            let components: [(&str, Component); 4] = [
                ("fb", |f| f.fb),
                ("lr", |f| f.lr),
                ("vertical", |f| f.vertical),
                ("magnitude", |f| f.magnitude),
            ];
            for (component, value) in components {
                let name = format!("peak_{kind}_{particle}_{component}_n");
                columns.push(f64_column(&name, rows, |r| Some(value(peaks(s(r)?)[p]))));
            }
        }
    }
    columns.extend([
        str_column("severity", rows, |r| Some(s(r)?.injury.severity.name().to_owned())),
        f64_column("head_hic15", rows, |r| s(r)?.injury.head.as_ref().map(|h| h.hic15)),
        f64_column("head_peak_acceleration_g", rows, |r| {
            s(r)?.injury.head.as_ref().map(|h| h.peak_acceleration_g)
        }),
        f64_column("head_p_ais2", rows, |r| s(r)?.injury.head.as_ref().map(|h| h.p_ais2)),
        f64_column("head_p_ais3", rows, |r| s(r)?.injury.head.as_ref().map(|h| h.p_ais3)),
        f64_column("head_peak_force_n", rows, |r| {
            s(r)?.injury.head.as_ref().map(|h| h.peak_force_n)
        }),
        str_column("head_hit", rows, |r| {
            s(r)?.injury.head.as_ref().map(|h| h.hit.to_string())
        }),
        bool_column("skull_fracture", rows, |r| {
            s(r)?.injury.head.as_ref().map(|h| h.skull_fracture)
        }),
        f64_column("hip_peak_force_n", rows, |r| {
            s(r)?.injury.hip.as_ref().map(|h| h.peak_force_n)
        }),
        str_column("hip_hit", rows, |r| {
            s(r)?.injury.hip.as_ref().map(|h| h.hit.to_string())
        }),
        bool_column("hip_fracture", rows, |r| {
            s(r)?.injury.hip.as_ref().map(|h| h.hip_fracture)
        }),
    ]);
    let (fields, arrays): (Vec<Field>, Vec<ArrayRef>) = columns.into_iter().unzip();
    Ok(RecordBatch::try_new(Arc::new(Schema::new(fields)), arrays)?)
}
