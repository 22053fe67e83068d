//! Regression tests of issue 10's defects in sweeps, merges, configuration
//! errors, messages and output names: each case failed before its fix.

use std::fs;
use std::path::Path;
use std::process::Output;

use tempfile::TempDir;

mod common;
use common::*;

/// [`common::write`], as the text the command lines take.
fn write_str(dir: &Path, name: &str, text: &str) -> String {
    path_str(&write(dir, name, text)).to_string()
}

/// [`STEADY`] with the shaft angle a dip (the steady analyses see its base).
fn steady_with_dip() -> String {
    STEADY.replace("shaft_angle_deg = 4.0", DIP)
}

const DIP: &str = "shaft_angle_deg = { dip = { base = 4.0, depth = 4.0, start_s = 0.5, down_s = 1.0, up_s = 1.0 } }";

/// `sweep CONFIG --values maneuver.airspeed_m_s=36,37 --analysis trim` with
/// `extra` arguments, into `out`.
fn sweep_two_points(config: &str, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "sweep",
        config,
        "--values",
        "maneuver.airspeed_m_s=36,37",
        "--analysis",
        "trim",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    autorotor(&args)
}

/// Item 7: `--jobs 65535` was accepted (233 MB of threads for 2 points).
#[test]
fn sweep_jobs_are_bounded() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(tmp.path(), "s.toml", &steady_with_dip());
    let out = tmp.path().join("out");
    let o = sweep_two_points(&config, &out, &["--jobs", "65535"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--jobs"), "{}", stderr(&o));
    assert!(!out.exists(), "nothing is written on bad input");
    // The most it takes runs (on two points, two threads).
    let o = sweep_two_points(&config, &out, &["--jobs", "256"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Item 9: a steady sweep over a dip's depth gave identical rows.
#[test]
fn steady_sweep_refuses_keys_it_never_reads() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(tmp.path(), "s.toml", &steady_with_dip());
    for key in [
        "maneuver.shaft_angle_deg.dip.depth=5,10",
        "maneuver.duration_s=1,2",
        "numerics.settle_revs=1,2",
    ] {
        let out = tmp.path().join("out");
        let o = autorotor(&[
            "sweep",
            &config,
            "--values",
            key,
            "--analysis",
            "trim",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{key}: {}", stderr(&o));
        let err = stderr(&o);
        let name = key.split('=').next().unwrap();
        assert!(err.contains(name) && err.contains("same row"), "{err}");
        assert!(!out.exists());
    }
}

/// Item 9: tables given as arrays were read field by field by position.
#[test]
fn arrays_in_place_of_tables_are_refused() {
    let tmp = TempDir::new().unwrap();
    let cases = [
        ("numerics = [1.0, 95.0]\n", "numerics"),
        (
            "[maneuver]\nshaft_angle_deg = { dip = [4.0, 4.0, 0.5, 1.0, 0.0, 1.0] }\n",
            "maneuver.shaft_angle_deg.dip",
        ),
        ("initial = [380.0]\n", "initial"),
    ];
    for (extra, key) in cases {
        let text = format!(
            "preset = \"prototype-30ft\"\n{extra}{}",
            if extra.contains("[maneuver]") {
                "airspeed_m_s = 30.0\n[initial]\nrotor_speed_rpm = 380.0\n"
            } else if key == "initial" {
                "[maneuver]\nairspeed_m_s = 30.0\nshaft_angle_deg = 4.0\n"
            } else {
                "[initial]\nrotor_speed_rpm = 380.0\n[maneuver]\nairspeed_m_s = 30.0\nshaft_angle_deg = 4.0\n"
            }
        );
        let config = write_str(tmp.path(), "a.toml", &text);
        let o = autorotor(&["trim", &config, "--rpm", "380"]);
        assert_eq!(o.status.code(), Some(2), "{text}\n{}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(key) && err.contains("found an array"), "{err}");
        assert!(!err.contains("struct Raw"), "Rust type names: {err}");
    }
}

/// Item 12: `cd0 = 0` was blamed on the preset's cd1_per_rad.
#[test]
fn cross_key_errors_name_the_key_the_user_wrote() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(
        tmp.path(),
        "c.toml",
        "preset = \"prototype-30ft\"\n[airfoil]\nkind = \"parametric\"\ncd0 = 0.0\n\
         [initial]\nrotor_speed_rpm = 380.0\n[maneuver]\nairspeed_m_s = 30.0\nshaft_angle_deg = 4.0\n",
    );
    let o = autorotor(&["trim", &config, "--rpm", "380"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    let first = err.lines().find(|l| l.contains('×')).unwrap_or_default();
    assert!(first.contains("airfoil.cd0 (line 4"), "{err}");
    assert!(
        err.contains("cd1_per_rad"),
        "the related key is still named: {err}"
    );
}

/// Item 12: merge called identical-looking grids "different", and accepted
/// a part whose row had lost its `trim` field.
#[test]
fn merge_says_what_differs_and_refuses_edited_rows() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(tmp.path(), "s.toml", STEADY);
    let parts = tmp.path().join("parts");
    for shard in ["1/2", "2/2"] {
        let o = sweep_two_points(&config, &parts, &["--shard", shard]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let p2 = parts.join("sweep-part-2-of-2.json");
    let original = fs::read_to_string(&p2).unwrap();
    let merged = tmp.path().join("merged");
    let merge = || {
        autorotor(&[
            "merge",
            parts.to_str().unwrap(),
            "--out",
            merged.to_str().unwrap(),
        ])
    };

    // The same axis text, other values.
    let mut part: serde_json::Value = serde_json::from_str(&original).unwrap();
    part["axes"][0]["values"][1] = serde_json::json!(38.0);
    fs::write(&p2, serde_json::to_string_pretty(&part).unwrap()).unwrap();
    let o = merge();
    assert_eq!(o.status.code(), Some(2));
    // miette wraps long lines: compare the words.
    let err: String = stderr(&o)
        .replace('│', " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        err.contains("values of the grid axis maneuver.airspeed_m_s (36,37 vs 36,38)"),
        "{err}"
    );

    // A row without its `trim` field.
    let mut part: serde_json::Value = serde_json::from_str(&original).unwrap();
    part["rows"][0].as_object_mut().unwrap().remove("trim");
    fs::write(&p2, serde_json::to_string_pretty(&part).unwrap()).unwrap();
    let o = merge();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("missing field `trim`"),
        "{}",
        stderr(&o)
    );
    assert!(!merged.join("sweep.csv").exists());

    fs::write(&p2, &original).unwrap();
    assert_eq!(merge().status.code(), Some(0));
}

/// Item 12: float noise in printed and written values.
#[test]
fn printed_and_written_values_have_the_precision_they_have() {
    let o = autorotor(&["presets", "--show", "lock-townend-6ft"]);
    assert_eq!(o.status.code(), Some(0));
    let text = stdout(&o);
    assert!(text.contains("hinge_offset_m = 0.0508\n"), "{text}");
    for line in text.lines().filter(|l| l.contains("_m = ")) {
        assert!(
            !line.contains("0000000") && !line.contains("9999999"),
            "{line}"
        );
    }
    let tmp = TempDir::new().unwrap();
    let config = write_str(tmp.path(), "s.toml", STEADY);
    let o = autorotor(&[
        "trim",
        &config,
        "--target-rpm",
        "380",
        "--solve-for",
        "shaft-angle",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let line = text.lines().find(|l| l.contains("steady inputs")).unwrap();
    let alpha = line
        .split("α_s = ")
        .nth(1)
        .unwrap()
        .split('°')
        .next()
        .unwrap();
    let digits = alpha.chars().filter(char::is_ascii_digit).count();
    assert!(digits <= 7, "α_s printed as {alpha}");
}

/// Item 14: one name per quantity, no `lambda`, no dots in column names.
#[test]
fn column_names_are_plain_and_shared() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(
        tmp.path(),
        "r.toml",
        &STEADY
            .replace("[initial]", "[initial]\n")
            .replace("[maneuver]", "[maneuver]\nduration_s = 0.02"),
    );
    let out = tmp.path().join("run");
    let o = autorotor(&[
        "simulate",
        &config,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    let header: Vec<&str> = history.lines().next().unwrap().split(',').collect();
    for name in ["inflow_ratio", "lift_n", "drag_n", "shaft_angle_deg", "mu"] {
        assert!(header.contains(&name), "{name} in {header:?}");
    }
    assert!(!header.contains(&"lambda") && header.iter().all(|c| !c.contains('.')));

    let trim = tmp.path().join("trim");
    let o = autorotor(&[
        "trim",
        &config,
        "--rpm",
        "380",
        "--out",
        trim.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(trim.join("trim.json")).unwrap()).unwrap();
    for name in [
        "inflow_ratio",
        "lift_n",
        "drag_n",
        "beta_psi0_deg",
        "beta_psi180_deg",
    ] {
        assert!(json["trim"][name].is_number(), "trim.json: {name}");
    }
    assert!(json["trim"].get("lambda").is_none());
}

/// Item 12: a swept 1e300 was written into the point's configuration, and
/// its error snippet, as 301 digits.
#[test]
fn huge_grid_values_are_shown_as_written() {
    let tmp = TempDir::new().unwrap();
    let config = write_str(tmp.path(), "s.toml", &steady_with_dip());
    let out = tmp.path().join("out");
    let o = autorotor(&[
        "sweep",
        &config,
        "--values",
        "maneuver.airspeed_m_s=1e300",
        "--analysis",
        "trim",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("airspeed_m_s = 1e300"), "{err}");
    assert!(!err.contains("0000000000"), "{err}");
}
