//! What a recording holds for inspecting collisions (issue 11): every contact
//! episode its own entity with its series, each episode's peak at step
//! resolution with a pre-roll before it starts, capped and labelled arrows,
//! min/max plots and no all-zero series; the size of the console impact; and
//! `quakesway view`, which opens a copy of a recording focused on a collision.

use std::path::Path;

use quakesway_app::recording::EntityPaths;
use serde_json::Value;

use crate::read;
use crate::support::recording_reader::RecordingReader;
use crate::support::{quakesway, stderr};

/// A contact as the run's summary reports it when it ends.
#[derive(Debug)]
struct Ended {
    operator: String,
    /// Its other party as an episode names it: `<operator>.<particle>`, an
    /// obstacle's name, or `floor`.
    other: Option<String>,
    /// `<operator>.<particle>--<other>`.
    base: String,
    started_ns: i64,
    ended_ns: i64,
    peak_ns: i64,
    peak_force_n: f64,
}

fn ns(secs: f64) -> i64 {
    (secs * 1e9).round() as i64
}

fn contacts_ended(summary: &Value) -> Vec<Ended> {
    let text = |v: &Value| v.as_str().unwrap().to_owned();
    summary["events"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["kind"] == "contact-ended")
        .map(|e| {
            let (other, other_operator) = match (e["other_operator"].as_str(), e["obstacle"].as_str()) {
                (Some(op), _) => (format!("{op}.{}", text(&e["other_particle"])), Some(op.to_owned())),
                (None, Some(obstacle)) => (obstacle.to_owned(), None),
                (None, None) => ("floor".to_owned(), None),
            };
            Ended {
                operator: text(&e["operator"]),
                base: format!("{}.{}--{other}", text(&e["operator"]), text(&e["particle"])),
                other: other_operator,
                started_ns: ns(e["started_secs"].as_f64().unwrap()),
                ended_ns: ns(e["secs"].as_f64().unwrap()),
                peak_ns: ns(e["peak_secs"].as_f64().unwrap()),
                peak_force_n: e["peak_force_n"].as_f64().unwrap(),
            }
        })
        .collect()
}

/// An episode's name and its force rows (time, ns; normal and tangential, N).
type Episode = (String, Vec<(i64, Vec<f64>)>);

/// The episodes of the recording: name → its force rows (normal,
/// tangential), in time order.
fn episodes(rec: &RecordingReader) -> Vec<Episode> {
    let prefix = format!("/{}/", EntityPaths::CONTACTS);
    rec.entity_paths()
        .into_iter()
        .filter_map(|p| p.strip_prefix(&prefix).map(unescaped))
        .map(|name| {
            let force = EntityPaths::contact_series("force", &name).to_string();
            let rows = rec.rows_f64(&force, "Scalars:scalars");
            (name, rows)
        })
        .collect()
}

/// An entity path part as written, without the backslashes Rerun puts
/// before characters such as the space in "reactor operator".
fn unescaped(part: &str) -> String {
    let mut out = String::with_capacity(part.len());
    let mut chars = part.chars();
    while let Some(c) = chars.next() {
        out.push(if c == '\\' { chars.next().unwrap_or(c) } else { c });
    }
    out
}

/// The episode of `ended`: its name is the parties', perhaps with `_2`,
/// `_3`, and its first row is when the contact began.
fn episode_of<'a>(ended: &Ended, episodes: &'a [Episode]) -> &'a Episode {
    episodes
        .iter()
        .filter(|(name, _)| {
            name == &ended.base
                || name
                    .strip_prefix(&format!("{}_", ended.base))
                    .is_some_and(|k| k.parse::<u32>().is_ok())
        })
        .find(|(_, rows)| rows.first().is_some_and(|(t, _)| (t - ended.started_ns).abs() <= 1))
        .unwrap_or_else(|| {
            let names: Vec<&String> = episodes.iter().map(|(n, _)| n).collect();
            panic!("no episode of {ended:?} among {names:?}")
        })
}

fn magnitude(v: &[f64]) -> f64 {
    v.iter().map(|f| f * f).sum::<f64>().sqrt()
}

/// Runs `scenario` with a recording into `dir`; returns the recording's path
/// and the summary.
fn run_recorded(scenario: &str, dir: &Path) -> (std::path::PathBuf, Value) {
    let rrd = dir.join("run.rrd");
    let o = quakesway(&[
        "run",
        scenario,
        "--out",
        dir.to_str().unwrap(),
        "--rrd",
        rrd.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    (rrd, summary)
}

#[test]
fn every_contact_of_case_a_is_an_entity_with_its_peak_at_step_resolution_and_a_pre_roll() {
    let dir = tempfile::tempdir().unwrap();
    let (rrd, summary) = run_recorded("scenarios/case-a.ron", dir.path());
    let rec = read(&rrd);
    let dt_ns = ns(summary["dt_secs"].as_f64().unwrap());
    let coarse_ns = summary["coarse_dt_secs"].as_f64().map_or(dt_ns, ns);
    let ended = contacts_ended(&summary);
    let episodes = episodes(&rec);
    assert!(ended.len() >= 2, "Case A has contacts: {ended:?}");
    assert!(
        ended.iter().any(|e| e.base == "model-1.hip--model-2.hip"),
        "the hip contact of the paper: {ended:?}"
    );

    for e in &ended {
        let (name, rows) = episode_of(e, &episodes);
        // Its peak is the run's, at the run's time, and the steps around it
        // are all there.
        let (peak_ns, peak_n) = rows
            .iter()
            .map(|(t, v)| (*t, magnitude(v)))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            (peak_n - e.peak_force_n).abs() <= 1e-9 * e.peak_force_n,
            "{name}: recorded peak {peak_n} N, the run's {} N",
            e.peak_force_n
        );
        assert!(
            (peak_ns - e.peak_ns).abs() <= 1,
            "{name}: peak at {peak_ns} ns, the run's at {} ns",
            e.peak_ns
        );
        let around: Vec<i64> = rows
            .iter()
            .map(|(t, _)| *t)
            .filter(|t| (t - e.peak_ns).abs() <= 1_000_000)
            .collect();
        for w in around.windows(2) {
            assert!(
                (w[1] - w[0] - dt_ns).abs() <= 1,
                "{name}: rows at {} and {} ns around its peak, a step is {dt_ns} ns",
                w[0],
                w[1]
            );
        }
        // A zero row where it ended.
        let (last_ns, last) = rows.last().unwrap();
        assert_eq!(last, &vec![0.0, 0.0], "{name} ends at zero");
        assert!(
            (last_ns - e.ended_ns).abs() <= 1,
            "{name} ended at {} ns, its last row is at {last_ns} ns",
            e.ended_ns
        );
        // The other series of the episode, at the same rows.
        for leaf in ["overlap", "closing_speed", "impulse"] {
            let series = EntityPaths::contact_series(leaf, name).to_string();
            let times: Vec<i64> = rec
                .rows_f64(&series, "Scalars:scalars")
                .iter()
                .map(|(t, _)| *t)
                .collect();
            assert_eq!(times, rows.iter().map(|(t, _)| *t).collect::<Vec<_>>(), "{series}");
        }
        let impulse = rec.rows_f64(
            &EntityPaths::contact_series("impulse", name).to_string(),
            "Scalars:scalars",
        );
        assert!(
            impulse.windows(2).all(|w| w[1].1[0] >= w[0].1[0]),
            "{name}: the impulse only grows"
        );

        // The pre-roll: the 20 ms before it began, at step resolution, for
        // each operator in it.
        if e.started_ns >= 30_000_000 {
            for op in std::iter::once(&e.operator).chain(e.other.as_ref()) {
                let body = EntityPaths::operator(op, "body").to_string();
                let before: Vec<i64> = rec
                    .rows_f32(&body, "Capsules3D:translations")
                    .iter()
                    .map(|(t, _)| *t)
                    .filter(|t| (e.started_ns - 20_000_000..=e.started_ns).contains(t))
                    .collect();
                assert!(
                    before
                        .first()
                        .is_some_and(|t| *t <= e.started_ns - 20_000_000 + coarse_ns),
                    "{name}: {op}'s pre-roll starts 20 ms before: {before:?}"
                );
                for w in before.windows(2) {
                    assert!(
                        w[1] - w[0] <= coarse_ns + 1,
                        "{name}: {op}'s pre-roll has a gap: {before:?}"
                    );
                }
            }
        }
    }
    let started = summary["events"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["kind"] == "contact-started")
        .count();
    assert_eq!(episodes.len(), started, "one episode per contact started");

    // Arrows: capped, labelled with the pair and the force; a pair of
    // bodies gets one on each, opposite (Newton's third law).
    for (name, _) in &episodes {
        let entity = EntityPaths::contact(name).to_string();
        let vectors = rec.rows_f32(&entity, "Arrows3D:vectors");
        assert!(!vectors.is_empty(), "{entity} has arrows");
        for (_, v) in &vectors {
            for arrow in v.chunks(3) {
                let length = arrow.iter().map(|c| c * c).sum::<f32>().sqrt();
                assert!(length <= 0.6 + 1e-6, "{entity}: an arrow of {length} m");
            }
            if name.contains("--model-") && !v.is_empty() {
                assert_eq!(v.len(), 6, "{entity}: an arrow on each body");
                assert_eq!([-v[0], -v[1], -v[2]], v[3..6], "{entity}: opposite");
            }
        }
        let labels = rec.rows_text(&entity, "Arrows3D:labels");
        assert!(
            labels
                .iter()
                .any(|(_, l)| l.first().is_some_and(|l| l.contains(" ↔ ") && l.ends_with(" kN"))),
            "{entity}: {labels:?}"
        );
    }

    // Peaks at any zoom: every plot aggregates by min/max (5).
    let policies = rec.blueprint_u8("SeriesLines:aggregation_policy");
    assert!(!policies.is_empty() && policies.iter().all(|p| *p == 5), "{policies:?}");

    // Nothing that stays zero: every series with rows has a value that is not.
    for path in rec.entity_paths().into_iter().filter(|p| p.starts_with("/series/")) {
        let rows = rec.rows_f64(&path, "Scalars:scalars");
        assert!(
            rows.is_empty() || rows.iter().any(|(_, v)| v.iter().any(|x| *x != 0.0)),
            "{path} is all zero"
        );
    }
    assert!(
        rec.rows_f64("/series/model-1/floor_impact/head", "Scalars:scalars")
            .is_empty(),
        "nobody falls in Case A: no floor impact rows"
    );
}

#[test]
fn the_console_impact_is_small_and_view_worst_opens_it_at_its_peak() {
    let dir = tempfile::tempdir().unwrap();
    let (rrd, summary) = run_recorded("scenarios/console-impact.ron", dir.path());
    let bytes = std::fs::metadata(&rrd).unwrap().len();
    assert!(bytes <= 15_000_000, "console-impact.rrd is {bytes} bytes");

    // Every impact still at step resolution: the worst contact's peak is the
    // run's, with the steps around it.
    let ended = contacts_ended(&summary);
    let worst = ended
        .iter()
        .max_by(|a, b| a.peak_force_n.total_cmp(&b.peak_force_n))
        .expect("the console impact has contacts");
    let rec = read(&rrd);
    let episodes = episodes(&rec);
    let (name, rows) = episode_of(worst, &episodes);
    let recorded = rows.iter().map(|(_, v)| magnitude(v)).fold(0.0, f64::max);
    assert!(
        (recorded - worst.peak_force_n).abs() <= 1e-9 * worst.peak_force_n,
        "{name}: {recorded} N recorded, {} N in the run",
        worst.peak_force_n
    );

    // `view --worst --save`: the copy a viewer would get.
    let copy = dir.path().join("worst.rrd");
    let o = quakesway(&[
        "view",
        rrd.to_str().unwrap(),
        "--worst",
        "--save",
        copy.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = stderr(&o);
    let secs: f64 = said
        .split("opening at ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("says when it opens: {said}"));
    assert!(
        (ns(secs) - worst.peak_ns).abs() <= 100_000,
        "opens at {secs} s, the worst peak is at {} ns",
        worst.peak_ns
    );
    assert!(said.contains(&format!("following {}", worst.operator)), "{said}");
    let focused = read(&copy);
    // Cut to the collision: from 0.25 s before its peak to 1.5 s after.
    let times = focused.data_times();
    assert!(!times.is_empty());
    let (first, last) = (times.iter().min().unwrap(), times.iter().max().unwrap());
    assert!(
        *first >= worst.peak_ns - 250_000_000 - 1_000_000,
        "the copy starts at {first} ns"
    );
    assert!(
        *last <= worst.peak_ns + 1_500_000_000 + 1_000_000,
        "the copy ends at {last} ns"
    );
    // A blueprint of its own: the time panel loops slowly over the half
    // second around the peak, and a second 3D view follows the operator.
    assert_eq!(focused.blueprint_activations, 1);
    let [min, max] = ["min", "max"].map(|f| focused.blueprint_struct_i64("TimePanelBlueprint:time_selection", f));
    assert_eq!((min.len(), max.len()), (1, 1), "one time selection");
    assert!(
        min[0] <= worst.peak_ns && worst.peak_ns <= max[0] && max[0] - min[0] <= 500_000_000 + 1_000_000,
        "selection {}..{} ns around {} ns",
        min[0],
        max[0],
        worst.peak_ns
    );
    let speed = focused.blueprint_f64("TimePanelBlueprint:playback_speed");
    assert!(
        speed.iter().all(|s| (0.01..=1.0).contains(s)) && !speed.is_empty(),
        "{speed:?}"
    );
    let tracked = focused.blueprint_texts("EyeControls3D:tracking_entity");
    let body = EntityPaths::operator(&worst.operator, "body").to_string();
    assert!(
        tracked
            .iter()
            .any(|t| t.trim_start_matches('/') == body.trim_start_matches('/')),
        "follows {body}: {tracked:?}"
    );
    // The recording itself is as it was.
    assert_eq!(std::fs::metadata(&rrd).unwrap().len(), bytes);
}

#[test]
fn view_names_what_is_wrong_with_its_input() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.rrd");
    let o = quakesway(&["view", missing.to_str().unwrap(), "--worst"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("missing.rrd: no such recording"), "{}", stderr(&o));

    let not_rrd = dir.path().join("notes.rrd");
    std::fs::write(&not_rrd, "not a recording").unwrap();
    let o = quakesway(&["view", not_rrd.to_str().unwrap(), "--worst"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("notes.rrd"), "{}", stderr(&o));

    // A run where nobody touches anything has no contact to open at.
    let scenario = crate::support::short_scenario(dir.path(), 0.5);
    let rrd = dir.path().join("quiet.rrd");
    let o = quakesway(&["run", scenario.to_str().unwrap(), "--rrd", rrd.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let x = dir.path().join("x.rrd");
    let o = quakesway(&["view", rrd.to_str().unwrap(), "--worst", "--save", x.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("holds no contact"), "{}", stderr(&o));

    let copy = dir.path().join("copy.rrd");
    for (args, says) in [
        (vec!["--at=-1"], "--at must be a time of 0 s or later"),
        (
            vec!["--at", "0.2", "--operator", "nobody"],
            "no operator named \"nobody\"; it has solo",
        ),
        (vec![], "--save writes a focused copy"),
    ] {
        let mut all = vec!["view", rrd.to_str().unwrap()];
        all.extend(args.iter().copied());
        all.extend(["--save", copy.to_str().unwrap()]);
        let o = quakesway(&all);
        assert!(!o.status.success(), "{all:?}");
        assert!(stderr(&o).contains(says), "{all:?}: {}", stderr(&o));
        assert!(!copy.exists(), "{all:?} wrote nothing");
    }
    let o = quakesway(&[
        "view",
        rrd.to_str().unwrap(),
        "--at",
        "0.2",
        "--save",
        rrd.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("that is the recording itself"), "{}", stderr(&o));
}
