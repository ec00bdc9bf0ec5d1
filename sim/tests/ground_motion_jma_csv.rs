//! JMA strong-motion CSV reader, on a Shift_JIS file written from the AOM003 K-NET record.

use std::path::{Path, PathBuf};

use quakesway_sim::ground_motion::{GroundMotion, GroundMotionError, RecordFormat, detect_format, load_record};

/// "涌谷町新町" in Shift_JIS: not UTF-8, and some trail bytes are ASCII letters.
const SHIFT_JIS_NAME: &[u8] = &[0x97, 0x4f, 0x92, 0x4a, 0x92, 0xac, 0x90, 0x56, 0x92, 0xac];
/// "地点名" in Shift_JIS (trail bytes 0x6e 'n' and 0x5f '_').
const SHIFT_JIS_LABEL: &[u8] = &[0x92, 0x6e, 0x93, 0x5f, 0x96, 0xbc];

fn knet_aom003() -> GroundMotion {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/ground-motions/knet-aom003-2018");
    let paths = ["NS", "EW", "UD"].map(|ext| dir.join(format!("AOM0031801241951.{ext}")));
    load_record(&paths, None).unwrap()
}

fn scratch(name: &str, content: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ground_motion_jma_csv");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

/// A JMA CSV file (Shift_JIS header bytes included) with the record's samples in gal.
fn jma_csv_bytes(motion: &GroundMotion, newline: &str) -> Vec<u8> {
    let mut bytes = Vec::new();
    let mut line = |parts: &[&[u8]]| {
        for p in parts {
            bytes.extend_from_slice(p);
        }
        bytes.extend_from_slice(newline.as_bytes());
    };
    line(&[b"SITE CODE= AOM003"]);
    line(&[b"SITE NAME= ", SHIFT_JIS_NAME]);
    line(&[b"LAT.= 41.4053"]);
    line(&[b"LON.= 141.1691"]);
    line(&[b"SAMPLING RATE= 100Hz"]);
    line(&[b"UNIT  = gal"]);
    line(&[b"INITIAL TIME = 2018 01 24 19 51 38"]);
    line(&[SHIFT_JIS_LABEL, b" (station label, not a header)"]);
    line(&[b" NS, EW, UD"]);
    let [east, north, up] = &motion.components_m_s2;
    for i in 0..north.len() {
        let row = format!("{:.5},{:.5},{:.5}", north[i] * 100.0, east[i] * 100.0, up[i] * 100.0);
        line(&[row.as_bytes()]);
    }
    bytes
}

#[test]
fn shift_jis_jma_csv_round_trips_the_knet_record() {
    let knet = knet_aom003();
    for (name, newline) in [("aom003_jma.csv", "\n"), ("aom003_jma_crlf.csv", "\r\n")] {
        let bytes = jma_csv_bytes(&knet, newline);
        assert!(
            std::str::from_utf8(&bytes).is_err(),
            "the test file must not be valid UTF-8"
        );
        let path = scratch(name, &bytes);
        let text = String::from_utf8_lossy(&bytes);
        assert_eq!(detect_format(&path, &text), Some(RecordFormat::JmaCsv));

        let jma = load_record(&[&path], None).unwrap();
        assert_eq!(jma.dt_secs, 0.01);
        assert!(jma.source.contains(name));
        for axis in 0..3 {
            assert_eq!(jma.components_m_s2[axis].len(), knet.components_m_s2[axis].len());
            let worst = jma.components_m_s2[axis]
                .iter()
                .zip(&knet.components_m_s2[axis])
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // Five decimals of gal: at most 0.5e-5 gal = 5e-8 m/s² apart.
            assert!(worst <= 5.1e-8, "axis {axis}: worst difference {worst} m/s²");
        }
        let (a, b) = (jma.jma_intensity(), knet.jma_intensity());
        assert!((a.raw - b.raw).abs() < 1e-4, "{} vs {}", a.raw, b.raw);
    }
}

#[test]
fn column_order_follows_the_column_line() {
    let text = "SITE CODE= X\nLAT.= 1\nLON.= 2\nSAMPLING RATE= 200Hz\nUNIT = gal\nINITIAL TIME = 2011 03 11 14 46 20\nUD,NS,EW\n1,2,3\n4,5,6,\n";
    let motion = load_record(&[scratch("order.csv", text.as_bytes())], Some(RecordFormat::JmaCsv)).unwrap();
    assert_eq!(motion.dt_secs, 0.005);
    for (axis, expected) in [[0.03, 0.06], [0.02, 0.05], [0.01, 0.04]].iter().enumerate() {
        let got = &motion.components_m_s2[axis];
        assert_eq!(got.len(), 2);
        assert!(
            got.iter().zip(expected).all(|(g, e)| (g - e).abs() < 1e-15),
            "axis {axis}: {got:?}"
        );
    }
}

#[test]
fn broken_jma_csv_files_are_errors_not_panics() {
    let header = "SITE CODE= X\nLAT.= 1\nLON.= 2\nSAMPLING RATE= 100Hz\nUNIT = gal\nINITIAL TIME = 2011 03 11 14 46 20\nNS,EW,UD\n";
    let load = |name: &str, text: &str| load_record(&[scratch(name, text.as_bytes())], None).unwrap_err();

    let err = load("header_only.csv", header);
    assert!(matches!(err, GroundMotionError::NoSamples { .. }), "{err}");

    let msg = load("non_numeric.csv", &format!("{header}1,2,3\n1,abc,3\n")).to_string();
    assert!(
        msg.starts_with("line 9: non-numeric sample \"abc\"") && msg.ends_with("non_numeric.csv"),
        "{msg}"
    );

    let err = load("short.csv", &format!("{header}1,2,3\n1,2\n4,5,6\n"));
    assert!(
        matches!(
            err,
            GroundMotionError::TooFewValues {
                line: 9,
                expected: 3,
                found: 2,
                ..
            }
        ),
        "{err}"
    );

    for (name, token) in [("nan.csv", "nan"), ("inf.csv", "inf")] {
        let err = load(name, &format!("{header}1,{token},3\n"));
        assert!(
            matches!(err, GroundMotionError::NonFinite { line: 8, .. }),
            "{name}: {err}"
        );
    }

    let msg = load("no_rate.csv", &header.replace("SAMPLING RATE= 100Hz\n", "")).to_string();
    assert!(msg.contains("missing header line \"SAMPLING RATE=\""), "{msg}");
    let msg = load("no_columns.csv", &header.replace("NS,EW,UD\n", "")).to_string();
    assert!(msg.contains("missing header line \"NS,EW,UD\""), "{msg}");

    let err = load("unit.csv", &format!("{}1,2,3\n", header.replace("gal", "furlong")));
    assert!(matches!(err, GroundMotionError::BadHeader { line: 5, .. }), "{err}");

    let err = load("empty.csv", "");
    assert!(matches!(err, GroundMotionError::Empty { .. }), "{err}");
    let err = load_record(&[Path::new("/nonexistent/jma.csv")], Some(RecordFormat::JmaCsv)).unwrap_err();
    assert!(matches!(err, GroundMotionError::Io { .. }), "{err}");

    // A three-component file must come alone.
    let path = scratch("alone.csv", format!("{header}1,2,3\n").as_bytes());
    let err = load_record(&[&path, &path], None).unwrap_err();
    assert!(matches!(err, GroundMotionError::WrongFileCount { .. }), "{err}");
}
