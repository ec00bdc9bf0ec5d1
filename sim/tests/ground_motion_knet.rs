//! K-NET / KiK-net ASCII reader, on the real AOM003 record and on files the tests write.

use std::path::{Path, PathBuf};

use quakesway_sim::ground_motion::{GroundMotionError, RecordFormat, detect_format, load_record};

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/ground-motions/knet-aom003-2018")
}

fn aom003(ext: &str) -> PathBuf {
    data_dir().join(format!("AOM0031801241951.{ext}"))
}

fn scratch(name: &str, content: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ground_motion_knet");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

/// The `Max. Acc. (gal)` the header states, read here independently of the reader.
fn header_max_acc_gal(path: &Path) -> f64 {
    let text = std::fs::read_to_string(path).unwrap();
    let line = text.lines().find(|l| l.starts_with("Max. Acc. (gal)")).unwrap();
    line["Max. Acc. (gal)".len()..].trim().parse().unwrap()
}

/// A K-NET file with the given header values and counts (8 per line).
fn knet_text(rate: &str, dir: &str, duration: &str, counts: &[i64]) -> String {
    let mut s = String::new();
    for (name, value) in [
        ("Origin Time", "2018/01/24 19:51:00"),
        ("Lat.", "41.0"),
        ("Long.", "142.5"),
        ("Depth. (km)", "30"),
        ("Mag.", "6.2"),
        ("Station Code", "TST001"),
        ("Station Lat.", "41.4"),
        ("Station Long.", "141.2"),
        ("Station Height(m)", "4"),
        ("Record Time", "2018/01/24 19:51:38"),
        ("Sampling Freq(Hz)", rate),
        ("Duration Time(s)", duration),
        ("Dir.", dir),
        ("Scale Factor", "3920(gal)/6182761"),
        ("Max. Acc. (gal)", "1.0"),
        ("Last Correction", "2018/01/24 19:51:38"),
        ("Memo.", ""),
    ] {
        s.push_str(&format!("{name:<18}{value}\n"));
    }
    for chunk in counts.chunks(8) {
        for c in chunk {
            s.push_str(&format!("{c:>9}"));
        }
        s.push('\n');
    }
    s
}

fn sine_counts(n: usize, amplitude: f64, offset: i64) -> Vec<i64> {
    (0..n)
        .map(|i| offset + (amplitude * (i as f64 * 0.37).sin()).round() as i64)
        .collect()
}

#[test]
fn aom003_peaks_match_header_max_acc_after_mean_removal() {
    let paths = [aom003("NS"), aom003("EW"), aom003("UD")];
    let motion = load_record(&paths, None).unwrap();
    assert_eq!(motion.dt_secs, 0.01);
    assert_eq!(motion.sample_rate_hz(), 100.0);
    assert_eq!(motion.components_m_s2.each_ref().map(Vec::len), [12800; 3]);
    assert!((motion.duration_secs() - 128.0).abs() < 1e-9);
    let pga = motion.pga_m_s2();
    // Axes: x = east (the .EW file), y = north (.NS), z = up (.UD).
    for (axis, ext) in [(0, "EW"), (1, "NS"), (2, "UD")] {
        let expected_gal = header_max_acc_gal(&aom003(ext));
        let got_gal = pga[axis] * 100.0;
        println!("AOM003 {ext}: header Max. Acc. {expected_gal} gal, computed {got_gal:.4} gal");
        assert!(
            (got_gal - expected_gal).abs() <= 0.01 * expected_gal,
            "{ext}: {got_gal} vs {expected_gal}"
        );
    }
    // Mean removal: each component averages to zero.
    for c in &motion.components_m_s2 {
        let mean = c.iter().sum::<f64>() / c.len() as f64;
        assert!(mean.abs() < 1e-12, "mean {mean}");
    }
    assert!(motion.source.contains("AOM0031801241951.EW"));
}

#[test]
fn aom003_single_component_loads_onto_its_axis_others_still() {
    let motion = load_record(&[aom003("EW")], Some(RecordFormat::Knet)).unwrap();
    assert_eq!(motion.components_m_s2[0].len(), 12800);
    assert!(motion.components_m_s2[1].is_empty());
    assert!(motion.components_m_s2[2].is_empty());
    assert_eq!(motion.acceleration_at(10.0).y, 0.0);
}

#[test]
fn knet_detected_by_content_even_with_a_wrong_extension() {
    let text = std::fs::read_to_string(aom003("NS")).unwrap();
    assert_eq!(detect_format(Path::new("record.txt"), &text), Some(RecordFormat::Knet));
    assert_eq!(detect_format(Path::new("x.EW2"), "garbage"), Some(RecordFormat::Knet));
    let path = scratch("renamed.dat", text.as_bytes());
    assert_eq!(load_record(&[path], None).unwrap().components_m_s2[1].len(), 12800);
}

#[test]
fn knet_200_hz_and_scale_factor() {
    let counts = sine_counts(4000, 100_000.0, 5000);
    let path = scratch("rate200.NS", knet_text("200Hz", "N-S", "20", &counts).as_bytes());
    let motion = load_record(&[&path], None).unwrap();
    assert_eq!(motion.dt_secs, 1.0 / 200.0);
    assert_eq!(motion.sample_rate_hz(), 200.0);
    let north = &motion.components_m_s2[1];
    assert_eq!(north.len(), 4000);
    let gal_per_count = 3920.0 / 6182761.0;
    let mean = counts.iter().sum::<i64>() as f64 / counts.len() as f64;
    for i in [0, 1, 1234, 3999] {
        let expected = (counts[i] as f64 - mean) * gal_per_count * 0.01;
        assert!((north[i] - expected).abs() < 1e-12, "{i}: {} vs {expected}", north[i]);
    }
    assert!((motion.duration_secs() - 20.0).abs() < 1e-9);
}

#[test]
fn kiknet_numbered_directions_surface_and_borehole() {
    let counts = sine_counts(800, 5000.0, 0);
    let ns2 = scratch("kik.NS2", knet_text("100Hz", "4", "8", &counts).as_bytes());
    let ew2 = scratch("kik.EW2", knet_text("100Hz", "5", "8", &counts).as_bytes());
    let ud2 = scratch("kik.UD2", knet_text("100Hz", "6", "8", &counts).as_bytes());
    let motion = load_record(&[&ns2, &ew2, &ud2], None).unwrap();
    assert_eq!(motion.components_m_s2.each_ref().map(Vec::len), [800; 3]);
    assert_eq!(motion.components_m_s2[0], motion.components_m_s2[1]);
    assert!(motion.source.contains("surface N-S"));

    let ns1 = scratch("kik.NS1", knet_text("100Hz", "1", "8", &counts).as_bytes());
    let borehole = load_record(&[&ns1], None).unwrap();
    assert_eq!(borehole.components_m_s2[1].len(), 800);
    assert!(borehole.source.contains("borehole"));

    // Surface and borehole N-S both claim north.
    let err = load_record(&[&ns2, &ns1], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::DuplicateAxis { .. }), "{err}");
}

#[test]
fn two_files_on_one_axis_is_an_error_naming_both() {
    let err = load_record(&[aom003("NS"), aom003("NS")], None).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("north-south"), "{msg}");
    assert_eq!(msg.matches("AOM0031801241951.NS").count(), 2, "{msg}");
}

#[test]
fn different_rates_are_an_error_naming_both_files() {
    let a = scratch(
        "rate100.EW",
        knet_text("100Hz", "E-W", "8", &sine_counts(800, 10.0, 0)).as_bytes(),
    );
    let b = scratch(
        "rate200.UD",
        knet_text("200Hz", "U-D", "4", &sine_counts(800, 10.0, 0)).as_bytes(),
    );
    let err = load_record(&[&a, &b], None).unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, GroundMotionError::MismatchedDt { .. }), "{msg}");
    assert!(msg.contains("rate100.EW") && msg.ends_with("rate200.UD"), "{msg}");
}

#[test]
fn broken_knet_files_are_errors_not_panics() {
    let good = knet_text("100Hz", "N-S", "8", &sine_counts(800, 1000.0, 0));
    let lines: Vec<&str> = good.lines().collect();

    // Header only.
    let header_only = lines[..17].join("\n");
    let err = load_record(&[scratch("header_only.NS", header_only.as_bytes())], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::NoSamples { .. }), "{err}");

    // Truncated: half of the data lines gone, the duration says otherwise.
    let truncated = lines[..67].join("\n");
    let err = load_record(&[scratch("truncated.NS", truncated.as_bytes())], None).unwrap_err();
    assert!(
        matches!(
            err,
            GroundMotionError::CountMismatch {
                expected: 800,
                found: 400,
                ..
            }
        ),
        "{err}"
    );

    // Non-numeric sample on line 20.
    let first = lines[19].split_whitespace().next().unwrap();
    let text = good.replacen(lines[19], &lines[19].replacen(first, "1.2.3", 1), 1);
    let path = scratch("non_numeric.NS", text.as_bytes());
    let msg = load_record(&[&path], None).unwrap_err().to_string();
    assert!(msg.starts_with("line 20: non-numeric sample \"1.2.3\""), "{msg}");
    assert!(msg.ends_with("non_numeric.NS"), "{msg}");

    // A missing header line, named.
    let text: String = good
        .lines()
        .filter(|l| !l.starts_with("Scale Factor"))
        .map(|l| format!("{l}\n"))
        .collect();
    let msg = load_record(&[scratch("no_scale.NS", text.as_bytes())], None)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("missing header line \"Scale Factor\""), "{msg}");

    // A short row inside the data.
    let short = lines[25].split_whitespace().take(5).collect::<Vec<_>>().join(" ");
    let text = good.replacen(lines[25], &short, 1);
    let err = load_record(&[scratch("short_row.NS", text.as_bytes())], None).unwrap_err();
    assert!(
        matches!(
            err,
            GroundMotionError::TooFewValues {
                line: 26,
                expected: 8,
                found: 5,
                ..
            }
        ),
        "{err}"
    );

    // NaN and infinite values.
    for (name, token) in [("nan.NS", "NaN"), ("inf.NS", "inf"), ("overflow.NS", "1e999")] {
        let first = lines[17].split_whitespace().next().unwrap();
        let text = good.replacen(lines[17], &lines[17].replacen(first, token, 1), 1);
        let err = load_record(&[scratch(name, text.as_bytes())], None).unwrap_err();
        assert!(matches!(err, GroundMotionError::NonFinite { line: 18, .. }), "{err}");
    }

    // Bad header values.
    for (name, text) in [
        ("bad_scale.NS", good.replace("3920(gal)/6182761", "3920(gal)/0")),
        ("bad_rate.NS", good.replace("100Hz", "fastHz")),
        ("bad_dir.NS", good.replace("N-S", "X-Y")),
    ] {
        let err = load_record(&[scratch(name, text.as_bytes())], None).unwrap_err();
        assert!(matches!(err, GroundMotionError::BadHeader { .. }), "{name}: {err}");
    }

    // Empty file and non-existent path.
    let err = load_record(&[scratch("empty.NS", b"")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::Empty { .. }), "{err}");
    let err = load_record(&[data_dir().join("missing.NS")], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::Io { .. }), "{err}");
    assert!(err.to_string().ends_with("missing.NS"), "{err}");
}

#[test]
fn large_record_reads_completely() {
    // 1.2 million samples (100 min at 200 Hz).
    let counts = sine_counts(1_200_000, 300_000.0, -4000);
    let path = scratch("large.UD", knet_text("200Hz", "U-D", "6000", &counts).as_bytes());
    let motion = load_record(&[&path], None).unwrap();
    assert_eq!(motion.components_m_s2[2].len(), 1_200_000);
    assert_eq!(motion.sample_rate_hz(), 200.0);
}
