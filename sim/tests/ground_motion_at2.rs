//! PEER NGA AT2 reader, on the real El Centro 1940 record and on files the tests write.

use std::path::{Path, PathBuf};

use quakesway_sim::ground_motion::{GroundMotionError, RecordFormat, detect_format, load_record};

const G: f64 = 9.80665;

fn elcentro(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../data/ground-motions/peer-elcentro-1940")
        .join(format!("RSN6_IMPVALL.I_I-ELC{name}.AT2"))
}

fn elcentro_paths() -> [PathBuf; 3] {
    [elcentro("180-hor1"), elcentro("270-hor2"), elcentro("-UP")]
}

fn scratch(name: &str, content: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ground_motion_at2");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

/// The samples of an AT2 file in g, read here independently of the reader.
fn raw_samples_g(path: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(4)
        .flat_map(|l| {
            l.split_whitespace()
                .map(|t| t.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
        .collect()
}

fn at2_text(orientation: &str, npts_line: &str, values: &[f64]) -> String {
    let mut s = format!(
        "PEER NGA STRONG MOTION DATABASE RECORD\nTest event, 1/1/2000, Test station, {orientation}\nACCELERATION TIME SERIES IN UNITS OF G\n{npts_line}\n"
    );
    for chunk in values.chunks(5) {
        for v in chunk {
            s.push_str(&format!("{v:>15.7E}"));
        }
        s.push('\n');
    }
    s
}

/// `text` with the first whitespace-separated token of 1-based line `line` replaced.
fn with_first_token_of_line(text: &str, line: usize, token: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                let first = l.split_whitespace().next().unwrap();
                format!("{}\n", l.replacen(first, token, 1))
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

fn wave(n: usize, phase: f64) -> Vec<f64> {
    (0..n).map(|i| 0.1 * (i as f64 * 0.21 + phase).sin()).collect()
}

#[test]
fn elcentro_peaks_lengths_and_orientation() {
    let motion = load_record(&elcentro_paths(), None).unwrap();
    assert_eq!(motion.dt_secs, 0.01);
    // x = east from the 270° file, y = north from the 180° file, z = up.
    let lengths = motion.components_m_s2.each_ref().map(Vec::len);
    assert_eq!(lengths, [5346, 5372, 5378], "lengths kept unequal, nothing padded");
    assert!((motion.duration_secs() - 53.78).abs() < 1e-9);

    let pga_g = motion.pga_m_s2().map(|a| a / G);
    println!(
        "El Centro peaks: 270° (east) {:.4} g, 180° (north) {:.4} g, up {:.4} g",
        pga_g[0], pga_g[1], pga_g[2]
    );
    for (got, expected) in pga_g.iter().zip([0.211, 0.281, 0.178]) {
        assert!((got - expected).abs() <= 0.01 * expected, "{got} vs {expected}");
    }

    // 180° points south: the file's positive values are −north. 270°: −east.
    let south = raw_samples_g(&elcentro("180-hor1"));
    let west = raw_samples_g(&elcentro("270-hor2"));
    let up = raw_samples_g(&elcentro("-UP"));
    for i in [0, 100, 2000, 5345] {
        assert_eq!(motion.components_m_s2[1][i], -south[i] * G);
        assert_eq!(motion.components_m_s2[0][i], -west[i] * G);
        assert_eq!(motion.components_m_s2[2][i], up[i] * G);
    }
}

#[test]
fn elcentro_axis_is_still_after_its_component_ends() {
    let motion = load_record(&elcentro_paths(), None).unwrap();
    // East (5346 samples) ends at 53.46 s, north at 53.72 s, up at 53.78 s.
    let a = motion.acceleration_at(53.50);
    assert_eq!(a.x, 0.0);
    assert!(a.y != 0.0 && a.z != 0.0);
    let a = motion.acceleration_at(53.75);
    assert_eq!((a.x, a.y), (0.0, 0.0));
    assert!(a.z != 0.0);
    let a = motion.acceleration_at(53.80);
    assert_eq!(a, glam::DVec3::ZERO);
    // Composite uses zero for ended components and does not panic past the shorter ones.
    assert!(motion.composite_at_sample(5350) > 0.0);
}

#[test]
fn at2_detected_by_first_line() {
    let text = std::fs::read_to_string(elcentro("-UP")).unwrap();
    assert_eq!(detect_format(Path::new("up.txt"), &text), Some(RecordFormat::At2));
    assert_eq!(detect_format(Path::new("x.at2"), "1 2 3"), Some(RecordFormat::At2));
}

#[test]
fn general_azimuths_project_onto_east_and_north() {
    let a = wave(400, 0.0);
    let b = wave(400, 1.0);
    let npts = "NPTS=    400, DT=   .0050 SEC,";
    let p30 = scratch("az30.AT2", &at2_text("30", npts, &a));
    let p120 = scratch("az120.AT2", &at2_text("120", npts, &b));
    let motion = load_record(&[&p30, &p120], None).unwrap();
    assert_eq!(motion.dt_secs, 0.005);
    let (s30, c30) = 30f64.to_radians().sin_cos();
    let (s120, c120) = 120f64.to_radians().sin_cos();
    for i in [0, 17, 399] {
        // Values round-trip through 7 significant digits.
        let (a, b) = (a[i], b[i]);
        let east = (a * s30 + b * s120) * G;
        let north = (a * c30 + b * c120) * G;
        assert!((motion.components_m_s2[0][i] - east).abs() < 1e-6, "{i}");
        assert!((motion.components_m_s2[1][i] - north).abs() < 1e-6, "{i}");
    }
    // Rotating back by the 30° azimuth (60° counter-clockwise from east)
    // recovers the original components.
    let floor = motion.rotated_onto_floor(60f64.to_radians());
    assert!((floor.components_m_s2[0][17] - a[17] * G).abs() < 1e-6);

    // Non-orthogonal horizontals, and the old NPTS line format.
    let p45 = scratch("az45.AT2", &at2_text("45", "  400    0.0050    NPTS, DT", &b));
    let err = load_record(&[&p30, &p45], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::DuplicateAxis { .. }), "{err}");
    assert_eq!(load_record(&[&p45], None).unwrap().components_m_s2[0].len(), 400);
}

#[test]
fn vertical_keywords_and_down() {
    let v = wave(50, 0.3);
    let npts = "NPTS=     50, DT=   .0100 SEC,";
    let down = load_record(&[scratch("dwn.AT2", &at2_text("DWN", npts, &v))], None).unwrap();
    let up = load_record(&[scratch("ud.AT2", &at2_text("UD", npts, &v))], None).unwrap();
    assert_eq!(down.components_m_s2[2][7], -up.components_m_s2[2][7]);
    let err = load_record(&[scratch("what.AT2", &at2_text("SIDEWAYS", npts, &v))], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::BadHeader { line: 2, .. }), "{err}");
}

#[test]
fn broken_at2_files_are_errors_not_panics() {
    let v = wave(23, 0.0);
    let npts = "NPTS=     23, DT=   .0100 SEC,";
    let good = at2_text("180", npts, &v);

    // NPTS larger than the data (truncated), and smaller: both counts named.
    let err = load_record(
        &[scratch(
            "fewer.AT2",
            &at2_text("180", "NPTS=     30, DT=   .0100 SEC,", &v),
        )],
        None,
    )
    .unwrap_err();
    let msg = err.to_string();
    assert!(
        matches!(
            err,
            GroundMotionError::CountMismatch {
                expected: 30,
                found: 23,
                ..
            }
        ),
        "{msg}"
    );
    assert!(
        msg.contains("30") && msg.contains("23") && msg.ends_with("fewer.AT2"),
        "{msg}"
    );
    let err = load_record(
        &[scratch(
            "more.AT2",
            &at2_text("180", "NPTS=     20, DT=   .0100 SEC,", &v),
        )],
        None,
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            GroundMotionError::CountMismatch {
                expected: 20,
                found: 23,
                ..
            }
        ),
        "{err}"
    );

    // Header only.
    let header: String = good.lines().take(4).map(|l| format!("{l}\n")).collect();
    let err = load_record(&[scratch("header_only.AT2", &header)], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::NoSamples { .. }), "{err}");

    // Non-numeric sample, with its line.
    let text = with_first_token_of_line(&good, 5, "1.2.3");
    let msg = load_record(&[scratch("bad.AT2", &text)], None).unwrap_err().to_string();
    assert!(msg.starts_with("line 5: non-numeric sample \"1.2.3\""), "{msg}");
    assert!(msg.ends_with("bad.AT2"), "{msg}");

    // NaN and infinity.
    for (name, token) in [("nan.AT2", "NaN"), ("inf.AT2", "-inf")] {
        let text = with_first_token_of_line(&good, 6, token);
        let err = load_record(&[scratch(name, &text)], None).unwrap_err();
        assert!(
            matches!(err, GroundMotionError::NonFinite { line: 6, .. }),
            "{name}: {err}"
        );
    }

    // Missing NPTS line, and a file cut inside the header.
    let text = good.replace(npts, "SOMETHING ELSE");
    let msg = load_record(&[scratch("no_npts.AT2", &text)], None)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("missing header line \"NPTS=, DT=\""), "{msg}");
    let text: String = good.lines().take(2).map(|l| format!("{l}\n")).collect();
    let msg = load_record(&[scratch("cut.AT2", &text)], None).unwrap_err().to_string();
    assert!(msg.contains("missing header line"), "{msg}");

    // Wrong units.
    let text = good.replace("UNITS OF G", "UNITS OF CM/S/S");
    let err = load_record(&[scratch("units.AT2", &text)], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::BadHeader { line: 3, .. }), "{err}");

    // Empty, non-existent.
    let err = load_record(&[scratch("empty.AT2", "  \n")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::Empty { .. }), "{err}");
    let err = load_record(&[Path::new("/nonexistent/x.AT2")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::Io { .. }), "{err}");

    // Different dt from the other component: named.
    let other = scratch("dt02.AT2", &at2_text("270", "NPTS=     23, DT=   .0200 SEC,", &v));
    let err = load_record(&[scratch("dt01.AT2", &good), other], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::MismatchedDt { .. }), "{err}");
}
