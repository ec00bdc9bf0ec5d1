//! Reads an `.rrd` recording back into chunks with the SDK's decoder.

use std::collections::{BTreeMap, BTreeSet};

use re_log_encoding::DecoderApp;
use rerun::external::re_log_types::{LogMsg, StoreKind};
use rerun::log::Chunk;

/// The chunks of a recording, its blueprint, and what its footer said.
pub struct RecordingReader {
    /// Data chunks of the recording store.
    pub chunks: Vec<Chunk>,
    /// Chunks of the blueprint store.
    pub blueprint: Vec<Chunk>,
    /// Footer manifests read (one per store with data, when the stream was
    /// finished properly).
    pub manifests: usize,
    /// Application ids of the stores.
    pub application_ids: BTreeSet<String>,
    /// Blueprint activation commands seen.
    pub blueprint_activations: usize,
}

impl RecordingReader {
    /// Decodes a whole `.rrd` stream, which must be complete and sound.
    pub fn read(bytes: &[u8]) -> Self {
        Self::decode(bytes, true).expect("an .rrd stream")
    }

    /// Decodes what can be decoded of a stream that may still be being
    /// written: the messages up to the first that does not decode, and no
    /// footer. `None` if it is not an `.rrd` stream (yet).
    pub fn try_read(bytes: &[u8]) -> Option<Self> {
        Self::decode(bytes, false)
    }

    fn decode(bytes: &[u8], strict: bool) -> Option<Self> {
        let mut decoder = DecoderApp::decode_eager(std::io::BufReader::new(bytes)).ok()?;
        let mut chunks = Vec::new();
        let mut blueprint = Vec::new();
        let mut application_ids = BTreeSet::new();
        let mut blueprint_activations = 0;
        for msg in decoder.by_ref() {
            let msg = match msg {
                Ok(msg) => msg,
                Err(err) if strict => panic!("every message decodes: {err}"),
                Err(_) => break,
            };
            match msg {
                LogMsg::SetStoreInfo(info) => {
                    application_ids.insert(info.info.store_id.application_id().to_string());
                }
                LogMsg::ArrowMsg(store, arrow) => {
                    let chunk = Chunk::from_arrow_msg(&arrow).expect("every chunk decodes");
                    match store.kind() {
                        StoreKind::Recording => chunks.push(chunk),
                        StoreKind::Blueprint => blueprint.push(chunk),
                    }
                }
                LogMsg::BlueprintActivationCommand(_) => blueprint_activations += 1,
            }
        }
        let manifests = if strict {
            decoder.rrd_manifests().expect("the footer decodes").len()
        } else {
            decoder.rrd_manifests().map_or(0, |m| m.len())
        };
        Some(Self {
            chunks,
            blueprint,
            manifests,
            application_ids,
            blueprint_activations,
        })
    }

    /// Every entity path (as `/a/b`) of the recording.
    pub fn entity_paths(&self) -> BTreeSet<String> {
        self.chunks.iter().map(|c| c.entity_path().to_string()).collect()
    }

    fn of<'a>(&'a self, entity: &'a str) -> impl Iterator<Item = &'a Chunk> + 'a {
        self.chunks
            .iter()
            .filter(move |c| c.entity_path().to_string() == entity)
    }

    /// Whether `entity` has `component` (e.g. `Scalars:scalars`) anywhere.
    pub fn has(&self, entity: &str, component: &str) -> bool {
        self.of(entity)
            .any(|c| c.component_descriptors().any(|d| d.component.as_str() == component))
    }

    /// Rows of `entity` that hold `component`, by `sim_time` in nanoseconds,
    /// with their values (all instances of the row, flattened).
    pub fn rows_f64(&self, entity: &str, component: &str) -> Vec<(i64, Vec<f64>)> {
        self.rows(entity, component, |c, id| {
            c.iter_slices::<f64>(id).map(<[f64]>::to_vec).collect()
        })
    }

    /// Like [`Self::rows_f64`] for `f32` components (positions, vectors).
    pub fn rows_f32(&self, entity: &str, component: &str) -> Vec<(i64, Vec<f32>)> {
        self.rows(entity, component, |c, id| {
            c.iter_slices::<[f32; 3]>(id)
                .map(|s| s.iter().flatten().copied().collect())
                .collect()
        })
    }

    /// Like [`Self::rows_f64`] for components of single `f32`s (lengths,
    /// radii), widened to `f64`.
    pub fn rows_f64_of_f32(&self, entity: &str, component: &str) -> Vec<(i64, Vec<f64>)> {
        self.rows(entity, component, |c, id| {
            c.iter_slices::<f32>(id)
                .map(|s| s.iter().map(|v| f64::from(*v)).collect())
                .collect()
        })
    }

    /// Like [`Self::rows_f64`] for `u32` components (colours, `0xRRGGBBAA`).
    pub fn rows_u32(&self, entity: &str, component: &str) -> Vec<(i64, Vec<u32>)> {
        self.rows(entity, component, |c, id| {
            c.iter_slices::<u32>(id).map(<[u32]>::to_vec).collect()
        })
    }

    /// Whether any blueprint chunk holds `component`, e.g.
    /// `SeriesLines:aggregation_policy`, with its values as `u8`s.
    pub fn blueprint_u8(&self, component: &str) -> Vec<u8> {
        let mut out = Vec::new();
        for chunk in &self.blueprint {
            if let Some(d) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
            {
                for row in chunk.iter_slices::<u8>(d.component) {
                    out.extend_from_slice(row);
                }
            }
        }
        out
    }

    /// The values of field `field` of a struct-typed blueprint component of
    /// `i64`s, e.g. `min` of `TimePanelBlueprint:time_selection` (ns).
    pub fn blueprint_struct_i64(&self, component: &str, field: &str) -> Vec<i64> {
        let mut out = Vec::new();
        for chunk in &self.blueprint {
            if let Some(d) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
            {
                for row in chunk.iter_slices_from_struct_field::<i64>(d.component, field) {
                    out.extend_from_slice(row);
                }
            }
        }
        out
    }

    /// Like [`Self::blueprint_u8`] for `f64` components, e.g.
    /// `TimePanelBlueprint:playback_speed`.
    pub fn blueprint_f64(&self, component: &str) -> Vec<f64> {
        let mut out = Vec::new();
        for chunk in &self.blueprint {
            if let Some(d) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
            {
                for row in chunk.iter_slices::<f64>(d.component) {
                    out.extend_from_slice(row);
                }
            }
        }
        out
    }

    /// The `sim_time` of every row of every chunk that is not static, ns.
    pub fn data_times(&self) -> Vec<i64> {
        let timeline = rerun::TimelineName::from(quakesway_app::recording::TIMELINE);
        self.chunks
            .iter()
            .filter(|c| !c.is_static())
            .filter_map(|c| c.timelines().get(&timeline).map(|t| t.times_raw().to_vec()))
            .flatten()
            .collect()
    }

    /// How many rows of `entity` hold `component`.
    pub fn row_count(&self, entity: &str, component: &str) -> usize {
        let timeline = rerun::TimelineName::from(quakesway_app::recording::TIMELINE);
        self.rows(entity, component, |c, id| {
            let n = if c.is_static() {
                c.num_rows()
            } else {
                c.iter_component_indices(timeline, id).count()
            };
            vec![(); n]
        })
        .len()
    }

    /// Text rows of `entity`'s `component`.
    pub fn rows_text(&self, entity: &str, component: &str) -> Vec<(i64, Vec<String>)> {
        self.rows(entity, component, |c, id| {
            c.iter_slices::<String>(id)
                .map(|v| v.iter().map(|s| s.as_str().to_owned()).collect())
                .collect()
        })
    }

    fn rows<T>(
        &self,
        entity: &str,
        component: &str,
        values: impl Fn(&Chunk, rerun::ComponentIdentifier) -> Vec<T>,
    ) -> Vec<(i64, T)> {
        let timeline = rerun::TimelineName::from(quakesway_app::recording::TIMELINE);
        let mut rows = Vec::new();
        for chunk in self.of(entity) {
            let Some(id) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
                .map(|d| d.component)
            else {
                continue;
            };
            let times: Vec<i64> = if chunk.is_static() {
                vec![i64::MIN; chunk.num_rows()]
            } else {
                chunk
                    .iter_component_indices(timeline, id)
                    .map(|(t, _)| t.as_i64())
                    .collect()
            };
            let values = values(chunk, id);
            assert_eq!(times.len(), values.len(), "{entity} {component}: one time per row");
            rows.extend(times.into_iter().zip(values));
        }
        rows.sort_by_key(|(t, _)| *t);
        rows
    }

    /// Text values of a blueprint component, e.g. `ViewBlueprint:space_origin`.
    pub fn blueprint_texts(&self, component: &str) -> Vec<String> {
        let mut out = Vec::new();
        for chunk in &self.blueprint {
            if let Some(d) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
            {
                for row in chunk.iter_slices::<String>(d.component) {
                    out.extend(row.iter().map(|s| s.as_str().to_owned()));
                }
            }
        }
        out
    }

    /// Views of the blueprint: origin → class.
    pub fn blueprint_views(&self) -> BTreeMap<String, String> {
        let mut by_entity: BTreeMap<String, (Option<String>, Option<String>)> = BTreeMap::new();
        for chunk in &self.blueprint {
            for (component, slot) in [("ViewBlueprint:space_origin", 0), ("ViewBlueprint:class_identifier", 1)] {
                if let Some(d) = chunk
                    .component_descriptors()
                    .find(|d| d.component.as_str() == component)
                {
                    for row in chunk.iter_slices::<String>(d.component) {
                        if let Some(v) = row.first() {
                            let e = by_entity.entry(chunk.entity_path().to_string()).or_default();
                            let v = Some(v.as_str().to_owned());
                            if slot == 0 { e.0 = v } else { e.1 = v }
                        }
                    }
                }
            }
        }
        by_entity.into_values().filter_map(|(o, c)| Some((o?, c?))).collect()
    }

    /// Every value of a 3-vector `component` in the blueprint, with the
    /// entity path (as `/a/b`) it is at.
    pub fn blueprint_vec3(&self, component: &str) -> Vec<(String, [f32; 3])> {
        let mut out = Vec::new();
        for chunk in &self.blueprint {
            if let Some(d) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str() == component)
            {
                for row in chunk.iter_slices::<[f32; 3]>(d.component) {
                    out.extend(row.iter().map(|v| (chunk.entity_path().to_string(), *v)));
                }
            }
        }
        out
    }
}
