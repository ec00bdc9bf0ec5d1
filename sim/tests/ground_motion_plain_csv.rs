//! Plain CSV reader: `t_s,ax_<unit>,ay_<unit>,az_<unit>`.

use std::path::{Path, PathBuf};

use quakesway_sim::ground_motion::{GroundMotionError, RecordFormat, detect_format, load_record};

fn scratch(name: &str, content: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ground_motion_plain_csv");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn units_axes_and_time_origin() {
    // Starts at t = 12.5 s, units differ per column, spaces and a comment are tolerated.
    let text = "# exported by hand\n t_s , ax_gal , ay_g, az_m_s2 \n12.50, 100, 0.5, 1.5\n12.52, -50, 0.0, -2.0\n\n12.54, 0, -1, 0.25\n";
    let path = scratch("units.csv", text);
    assert_eq!(detect_format(&path, text), Some(RecordFormat::Csv));
    let motion = load_record(&[&path], None).unwrap();
    assert!(close(motion.dt_secs, 0.02));
    let [x, y, z] = &motion.components_m_s2;
    assert_eq!((x.len(), y.len(), z.len()), (3, 3, 3));
    assert!(close(x[0], 1.0) && close(x[1], -0.5) && close(x[2], 0.0));
    assert!(close(y[0], 0.5 * 9.80665) && close(y[2], -9.80665));
    assert!(close(z[1], -2.0) && close(z[2], 0.25));
    // Re-origined: the first row is t = 0, the second t = dt.
    assert!(close(motion.acceleration_at(0.0).x, 1.0));
    assert!(close(motion.acceleration_at(0.02).z, -2.0));
    assert!(close(motion.acceleration_at(0.01).x, 0.25));
}

#[test]
fn round_trip_of_a_long_record() {
    let n = 20_000;
    let mut text = String::from("t_s,ax_m_s2,ay_m_s2,az_m_s2\n");
    for i in 0..n {
        let t = i as f64 * 0.005;
        text.push_str(&format!(
            "{t:.3},{},{},{}\n",
            (t * 3.0).sin(),
            (t * 5.0).cos(),
            0.1 * t.sin()
        ));
    }
    let motion = load_record(&[scratch("long.csv", &text)], None).unwrap();
    assert_eq!(motion.dt_secs, 0.005);
    assert_eq!(motion.components_m_s2[0].len(), n);
    assert!(close(motion.components_m_s2[1][1234], (1234.0 * 0.005 * 5.0f64).cos()));
}

#[test]
fn broken_plain_csv_files_are_errors_not_panics() {
    let header = "t_s,ax_gal,ay_gal,az_gal\n";
    let load = |name: &str, text: &str| load_record(&[scratch(name, text)], Some(RecordFormat::Csv)).unwrap_err();

    let err = load(
        "nonuniform.csv",
        &format!("{header}0,1,1,1\n0.01,1,1,1\n0.02,1,1,1\n0.035,1,1,1\n"),
    );
    assert!(
        matches!(err, GroundMotionError::NonUniformStep { line: 5, .. }),
        "{err}"
    );
    assert!(err.to_string().ends_with("nonuniform.csv"), "{err}");

    let err = load("backwards.csv", &format!("{header}0.01,1,1,1\n0.0,1,1,1\n"));
    assert!(matches!(err, GroundMotionError::BadHeader { line: 3, .. }), "{err}");

    let err = load("header_only.csv", header);
    assert!(
        matches!(err, GroundMotionError::NotEnoughSamples { found: 0, .. }),
        "{err}"
    );
    let err = load("one_row.csv", &format!("{header}0,1,1,1\n"));
    assert!(
        matches!(err, GroundMotionError::NotEnoughSamples { found: 1, .. }),
        "{err}"
    );

    let msg = load("non_numeric.csv", &format!("{header}0,1,1,1\n0.01,1,x1,1\n")).to_string();
    assert!(msg.starts_with("line 3: non-numeric sample \"x1\""), "{msg}");

    let err = load("short.csv", &format!("{header}0,1,1,1\n0.01,1,1\n"));
    assert!(
        matches!(
            err,
            GroundMotionError::TooFewValues {
                line: 3,
                expected: 4,
                found: 3,
                ..
            }
        ),
        "{err}"
    );

    let err = load("nan.csv", &format!("{header}0,1,1,1\n0.01,NaN,1,1\n"));
    assert!(matches!(err, GroundMotionError::NonFinite { line: 3, .. }), "{err}");
    let err = load("inf_time.csv", &format!("{header}0,1,1,1\ninf,1,1,1\n"));
    assert!(matches!(err, GroundMotionError::NonFinite { line: 3, .. }), "{err}");

    for bad in [
        "t,ax_gal,ay_gal,az_gal",
        "t_s,ax_furlong,ay_gal,az_gal",
        "t_s,ax_gal,ay_gal",
        "t_s,ay_gal,ax_gal,az_gal",
    ] {
        let err = load("bad_header.csv", &format!("{bad}\n0,1,1,1\n0.01,1,1,1\n"));
        assert!(
            matches!(err, GroundMotionError::BadHeader { line: 1, .. }),
            "{bad}: {err}"
        );
    }

    let err = load("empty.csv", "\n\n");
    assert!(matches!(err, GroundMotionError::Empty { .. }), "{err}");
    let err = load_record(&[Path::new("/nonexistent/x.csv")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::Io { .. }), "{err}");

    // A file nobody can recognize.
    let err = load_record(&[scratch("mystery.bin", "hello\n")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::UnknownFormat { .. }), "{err}");
}
