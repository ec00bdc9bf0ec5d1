use quakesway_sim::scenario::{Layout, Scenario};
use quakesway_sim::study::Study;

/// Which JSON Schema to print.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Which {
    /// Scenario files.
    Scenario,
    /// Layout files.
    Layout,
    /// One schema accepting either.
    Both,
    /// Study files (`quakesway study`).
    Study,
}

/// `quakesway schema`.
pub fn run(which: Which) -> anyhow::Result<()> {
    let schema = match which {
        Which::Scenario => serde_json::to_value(schemars::schema_for!(Scenario))?,
        Which::Layout => serde_json::to_value(schemars::schema_for!(Layout))?,
        Which::Both => both()?,
        Which::Study => serde_json::to_value(schemars::schema_for!(Study))?,
    };
    println!("{}", serde_json::to_string_pretty(&schema)?);
    Ok(())
}

/// A schema whose `oneOf` is the scenario and the layout schemas, with the
/// definitions of both merged.
fn both() -> anyhow::Result<serde_json::Value> {
    let mut scenario = serde_json::to_value(schemars::schema_for!(Scenario))?;
    let mut layout = serde_json::to_value(schemars::schema_for!(Layout))?;
    let mut defs = serde_json::Map::new();
    for schema in [&mut scenario, &mut layout] {
        if let Some(serde_json::Value::Object(d)) = schema.as_object_mut().and_then(|o| o.remove("$defs")) {
            defs.extend(d);
        }
        if let Some(o) = schema.as_object_mut() {
            o.remove("$schema");
        }
    }
    defs.insert("Scenario".to_owned(), scenario);
    defs.insert("Layout".to_owned(), layout);
    Ok(serde_json::json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "quakesway scenario or layout",
        "oneOf": [ { "$ref": "#/$defs/Scenario" }, { "$ref": "#/$defs/Layout" } ],
        "$defs": defs,
    }))
}
