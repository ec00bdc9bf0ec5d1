//! `study compare`: the same smoke study on the open floor (A) and on a
//! floor with desks beside the start grid (B), paired case by case.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::support::{quakesway, repo, stderr};

/// The smoke study with its scenario swapped for `scenario`, written into `dir`.
fn smoke_on(dir: &Path, scenario: &Path, levels: &str) -> PathBuf {
    crate::smoke_study_in(dir, "smoke.ron", |text| {
        text.replace(
            "\"../scenarios/standing-el-centro.ron\"",
            &format!("\"{}\"", scenario.display()),
        )
        .replace("JmaIntensity([5.0, 6.0, 7.0])", levels)
    })
}

fn run_and_collect(study: &Path, out: &Path) {
    for args in [
        vec![
            "study",
            "run",
            study.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "-q",
        ],
        vec!["study", "collect", out.to_str().unwrap()],
    ] {
        let o = quakesway(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
}

fn compare(a: &Path, b: &Path, json: &Path) -> Value {
    let o = quakesway(&[
        "study",
        "compare",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--resamples",
        "400",
        "--out",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&std::fs::read(json).unwrap()).unwrap()
}

fn overall(c: &Value) -> Vec<&Value> {
    c["changes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|x| x["cell"].is_null())
        .collect()
}

#[test]
fn compare_pairs_the_cases_of_two_layouts_and_says_where_one_is_safer() {
    let tmp = tempfile::tempdir().unwrap();
    let a_dir = tmp.path().join("a");
    std::fs::create_dir_all(&a_dir).unwrap();
    let open_floor = repo().join("scenarios/standing-el-centro.ron");
    run_and_collect(
        &smoke_on(&a_dir, &open_floor, "JmaIntensity([5.0, 6.0, 7.0])"),
        &a_dir.join("out"),
    );

    // B: desks just north and south of the grid's rows.
    let b_dir = tmp.path().join("b");
    std::fs::create_dir_all(&b_dir).unwrap();
    let desks = std::fs::read_to_string(&open_floor)
        .unwrap()
        .replace("\"../data/", &format!("\"{}/data/", repo().display()))
        .replace(
            "layout: File(\"../layouts/open-floor.ron\")",
            "layout: Inline(Layout(floor_size_m: (24.0, 24.0), furniture: [
                Furniture(kind: desk, centre_m: (12.0, 12.75), size_m: (3.0, 0.6, 0.75)),
                Furniture(kind: desk, centre_m: (12.0, 10.25), size_m: (3.0, 0.6, 0.75)),
            ]))",
        );
    let desks_path = b_dir.join("desks.ron");
    std::fs::write(&desks_path, desks).unwrap();
    run_and_collect(
        &smoke_on(&b_dir, &desks_path, "JmaIntensity([5.0, 6.0, 7.0])"),
        &b_dir.join("out"),
    );

    let ab = compare(&a_dir.join("out"), &b_dir.join("out"), &tmp.path().join("ab.json"));
    assert_eq!(ab["paired_cases"], 72);
    assert_eq!((ab["only_in_a"].as_u64(), ab["only_in_b"].as_u64()), (Some(0), Some(0)));
    // P(A) and P(B) are the fractions the fragility fits were given.
    let fractions = |dir: &Path, outcome: &str| -> Vec<f64> {
        let f: Value = serde_json::from_slice(&std::fs::read(dir.join("out/fragility.json")).unwrap()).unwrap();
        let curve = f["curves"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["group"] == "overall" && c["outcome"] == outcome)
            .unwrap()
            .clone();
        curve["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n["events"].as_f64().unwrap() / n["trials"].as_f64().unwrap())
            .collect()
    };
    for outcome in ["fell", "minor_or_worse", "serious"] {
        let rows: Vec<&Value> = overall(&ab).into_iter().filter(|c| c["outcome"] == outcome).collect();
        assert_eq!(rows.len(), 3, "{outcome}: one row per level");
        let p = |key: &str| rows.iter().map(|r| r[key].as_f64().unwrap()).collect::<Vec<_>>();
        assert_eq!(p("p_a"), fractions(&a_dir, outcome), "{outcome}");
        assert_eq!(p("p_b"), fractions(&b_dir, outcome), "{outcome}");
        for r in &rows {
            let (lo, ch, hi) = (
                r["ci_low"].as_f64().unwrap(),
                r["change"].as_f64().unwrap(),
                r["ci_high"].as_f64().unwrap(),
            );
            assert!(lo <= ch && ch <= hi, "{r}");
            let safer = if hi < 0.0 {
                "B"
            } else if lo > 0.0 {
                "A"
            } else {
                "neither"
            };
            assert_eq!(r["safer"], safer, "{r}");
        }
    }

    // B against A: every change and interval mirrored.
    let ba = compare(&b_dir.join("out"), &a_dir.join("out"), &tmp.path().join("ba.json"));
    for (x, y) in ab["changes"]
        .as_array()
        .unwrap()
        .iter()
        .zip(ba["changes"].as_array().unwrap())
    {
        assert_eq!(
            (&x["level"], &x["outcome"], &x["cell"]),
            (&y["level"], &y["outcome"], &y["cell"])
        );
        assert_eq!(x["change"].as_f64().unwrap(), -y["change"].as_f64().unwrap());
        assert_eq!(x["ci_low"].as_f64().unwrap(), -y["ci_high"].as_f64().unwrap());
    }

    // A against itself, run again: no change, with certainty.
    let again = tmp.path().join("a-again");
    run_and_collect(&a_dir.join("smoke.ron"), &again);
    let aa = compare(&a_dir.join("out"), &again, &tmp.path().join("aa.json"));
    for c in aa["changes"].as_array().unwrap() {
        assert_eq!(
            (c["change"].as_f64(), c["ci_low"].as_f64(), c["ci_high"].as_f64()),
            (Some(0.0), Some(0.0), Some(0.0)),
            "{c}"
        );
        assert_eq!(c["safer"], "neither");
    }

    // Other levels are not the same study.
    let other_dir = tmp.path().join("other");
    std::fs::create_dir_all(&other_dir).unwrap();
    run_and_collect(
        &smoke_on(&other_dir, &open_floor, "JmaIntensity([5.5])"),
        &other_dir.join("out"),
    );
    let o = quakesway(&[
        "study",
        "compare",
        a_dir.join("out").to_str().unwrap(),
        other_dir.join("out").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("compare studies of the same levels"),
        "{}",
        stderr(&o)
    );
}
