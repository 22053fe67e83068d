//! Command-line tests: run the real `autorotor` binary in temporary
//! directories and check its files, exit codes and messages.
//!
//! `SHOW_ERRORS=1 cargo test --test cli -- --nocapture` prints the error
//! message of every bad-input and extreme-value case, for review.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

use tempfile::TempDir;

mod common;
use common::*;

const OUTPUT_FILES: [&str; 4] = [
    "history.csv",
    "azimuth.csv",
    "summary.json",
    "config.resolved.toml",
];

/// A short run of the 30 ft rotor (debug binary: keep it fast).
const BASE: &str = r#"
preset = "prototype-30ft"

[rotor]

[numerics]
settle_revs = 0
output_every_steps = 5

[initial]
rotor_speed_rpm = 380.0
flap_deg = 3.0

[maneuver]
duration_s = 0.05
airspeed_m_s = 36.48
shaft_angle_deg = 4.0
"#;

fn assert_ok(o: &Output) {
    assert_eq!(
        o.status.code(),
        Some(0),
        "stdout:\n{}\nstderr:\n{}",
        stdout(o),
        stderr(o)
    );
}

/// Every column name carries a unit suffix or is a named dimensionless quantity.
fn assert_units_in_header(header: &str) {
    const SUFFIXES: [&str; 9] = [
        "_s", "_deg", "_rpm", "_rad_s", "_m_s", "_nm", "_n", "_deg_s", "_m_s2",
    ];
    const DIMENSIONLESS: [&str; 6] = ["c_t", "c_h", "c_q", "mu", "inflow_ratio", "blade"];
    for col in header.trim().split(',') {
        assert!(
            SUFFIXES.iter().any(|s| col.ends_with(s)) || DIMENSIONLESS.contains(&col),
            "column `{col}` has no unit suffix"
        );
    }
}

/// No value is NaN or infinite: no cell or JSON value reads as one (names
/// such as `inflow_ratio` may contain the letters).
fn assert_no_nan_or_inf(text: &str, what: &str) {
    for token in text.split(|c: char| c.is_whitespace() || ",:[]{}\"".contains(c)) {
        let t = token.trim_start_matches(['+', '-']).to_ascii_lowercase();
        assert!(t != "nan", "{what} contains NaN");
        assert!(t != "inf" && t != "infinity", "{what} contains inf");
    }
}

fn check_outputs(out: &Path, blades: usize) -> serde_json::Value {
    for f in OUTPUT_FILES {
        assert!(out.join(f).is_file(), "{f} missing in {}", out.display());
    }
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    let header = history.lines().next().unwrap();
    assert_units_in_header(header);
    assert!(header.contains(&format!("beta_{blades}_deg")));
    assert!(header.contains(&format!("beta_dot_{blades}_deg_s")));
    let columns = header.split(',').count();
    assert!(history.lines().count() > 2);
    for line in history.lines() {
        assert_eq!(line.split(',').count(), columns, "ragged row: {line}");
    }
    assert_no_nan_or_inf(&history, "history.csv");
    let azimuth = fs::read_to_string(out.join("azimuth.csv")).unwrap();
    assert_eq!(
        azimuth.lines().next(),
        Some("t_s,blade,azimuth_deg,beta_deg")
    );
    assert_units_in_header(azimuth.lines().next().unwrap());
    assert_no_nan_or_inf(&azimuth, "azimuth.csv");
    let summary = fs::read_to_string(out.join("summary.json")).unwrap();
    assert_no_nan_or_inf(&summary, "summary.json");
    let json: serde_json::Value = serde_json::from_str(&summary).expect("summary.json is JSON");
    assert_eq!(json["blades"], blades);
    assert_eq!(json["flap"].as_array().map(Vec::len), Some(blades));
    let resolved = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    let _: toml::Value = toml::from_str(&resolved).expect("config.resolved.toml is TOML");
    json
}

#[test]
fn shipped_examples_write_all_outputs() {
    let tmp = TempDir::new().unwrap();
    let mut checked = 0;
    for (name, blades) in [("fig11", 4), ("fig13", 3), ("fig14", 3)] {
        let config = Path::new(ROOT)
            .join("examples")
            .join(format!("{name}.toml"));
        let out = tmp.path().join(name);
        let o = simulate(&config, &out);
        assert_ok(&o);
        assert!(stdout(&o).contains("rpm"), "{}", stdout(&o));
        let json = check_outputs(&out, blades);
        let min_rpm = json["rotor_speed"]["min_rpm"].as_f64().unwrap();
        match name {
            // docs/theory.md §12: about 363 rpm (manoeuvre 1), about 330 rpm (manoeuvre 2).
            "fig13" => assert!((355.0..372.0).contains(&min_rpm), "{min_rpm}"),
            "fig14" => assert!((320.0..345.0).contains(&min_rpm), "{min_rpm}"),
            // §12: 76 rad/s decelerates to about 61 rad/s in 9 s.
            _ => assert!((520.0..620.0).contains(&min_rpm), "{min_rpm}"),
        }
        checked += 1;
    }
    assert_eq!(checked, 3);
}

/// A run exercising schedules, stops, per-blade arrays and a table airfoil.
fn feature_config(dir: &Path) -> PathBuf {
    let csv = Path::new(ROOT).join("tests/fixtures/symmetric_section_0_180.csv");
    fs::copy(&csv, dir.join("section.csv")).unwrap();
    write(
        dir,
        "features.toml",
        r#"
preset = "prototype-30ft"

[rotor]
flap_stop_up_deg = 25.0
flap_stop_down_deg = -3.0

[airfoil]
kind = "table"
files = [{ path = "section.csv", re = 2e6 }]
mirror = true

[numerics]
settle_revs = 1
output_every_steps = 3

[initial]
rotor_speed_rad_s = 39.8
flap_deg = [3.0, 3.5, 4.0]

[maneuver]
duration_s = 0.15
airspeed_m_s = { t_s = [0.0, 0.1], values = [36.48, 30.0], interpolation = "linear" }
shaft_angle_deg = { dip = { base = 4.0, depth = 4.0, start_s = 0.0, down_s = 0.05, up_s = 0.05 } }
collective_deg = { t_s = [0.0, 0.1], values = [6.0, 7.0], interpolation = "smooth" }
external_torque_nm = -20.0
"#,
    )
}

#[test]
fn runs_are_deterministic_and_resolved_config_reproduces_them() {
    let tmp = TempDir::new().unwrap();
    for config in [
        write(tmp.path(), "base.toml", BASE),
        feature_config(tmp.path()),
    ] {
        let stem = config.file_stem().unwrap().to_string_lossy().into_owned();
        let (a, b, c) = (
            tmp.path().join(format!("{stem}_a")),
            tmp.path().join(format!("{stem}_b")),
            tmp.path().join(format!("{stem}_c")),
        );
        assert_ok(&simulate(&config, &a));
        assert_ok(&simulate(&config, &b));
        check_outputs(&a, 3);
        // The resolved configuration, run from another directory, reproduces the run.
        let resolved = fs::read_to_string(a.join("config.resolved.toml")).unwrap();
        let elsewhere = tmp.path().join(format!("{stem}_moved"));
        fs::create_dir_all(&elsewhere).unwrap();
        let moved = write(&elsewhere, "again.toml", &resolved);
        assert_ok(&simulate(&moved, &c));
        for f in OUTPUT_FILES {
            let fa = fs::read(a.join(f)).unwrap();
            assert_eq!(
                fa,
                fs::read(b.join(f)).unwrap(),
                "{stem}: {f} differs between runs"
            );
            assert_eq!(
                fa,
                fs::read(c.join(f)).unwrap(),
                "{stem}: {f} differs when rerun from config.resolved.toml"
            );
        }
    }
}

#[test]
fn preset_values_can_be_overridden() {
    let tmp = TempDir::new().unwrap();
    let base = write(tmp.path(), "base.toml", BASE);
    let bigger = write(
        tmp.path(),
        "bigger.toml",
        &BASE.replace("[rotor]", "[rotor]\nradius_m = 5.0"),
    );
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    assert_ok(&simulate(&base, &a));
    assert_ok(&simulate(&bigger, &b));
    let ha = fs::read_to_string(a.join("history.csv")).unwrap();
    let hb = fs::read_to_string(b.join("history.csv")).unwrap();
    assert_ne!(ha, hb);
    let resolved = fs::read_to_string(b.join("config.resolved.toml")).unwrap();
    assert!(resolved.contains("radius_m = 5.0"), "{resolved}");
    assert!(resolved.contains("chord_m = 0.2286"), "{resolved}");
}

/// Bad configurations: (name, config, text stderr must contain).
fn bad_cases(dir: &Path) -> Vec<(&'static str, String, &'static str)> {
    write(
        dir,
        "bad.csv",
        "alpha_deg,cl,cd\n0,0,0.01\n90,x,1.0\n180,0,0.02\n",
    );
    let with = |section: &str, lines: &str| {
        BASE.replace(&format!("[{section}]"), &format!("[{section}]\n{lines}"))
    };
    // BASE has no [airfoil] table: one with these lines.
    let airfoil =
        |lines: &str| BASE.replace("[numerics]", &format!("[airfoil]\n{lines}\n\n[numerics]"));
    vec![
        ("wrong type", with("rotor", "radius_m = \"four\""), "rotor.radius_m"),
        ("negative radius", with("rotor", "radius_m = -4.0"), "rotor.radius_m"),
        ("unknown key", with("rotor", "radus_m = 4.0"), "rotor.radus_m"),
        ("unknown table", format!("{BASE}\n[manoeuvre]\nx = 1\n"), "manoeuvre"),
        (
            "missing key without preset",
            BASE.replace("preset = \"prototype-30ft\"", "")
                .replace("[rotor]", "[rotor]\nblades = 3\nradius_m = 4.5"),
            "rotor.chord_m",
        ),
        ("bad enum value", with("numerics", "").replace("[numerics]", "[model]\ninflow = \"pit-peters\"\n\n[numerics]"), "model.inflow"),
        (
            "unsorted schedule times",
            BASE.replace(
                "shaft_angle_deg = 4.0",
                "shaft_angle_deg = { t_s = [0.0, 2.0, 1.0], values = [4.0, 0.0, 4.0] }",
            ),
            "maneuver.shaft_angle_deg.t_s[2]",
        ),
        (
            "wrong flap array length",
            BASE.replace("flap_deg = 3.0", "flap_deg = [1.0, 2.0]"),
            "initial.flap_deg",
        ),
        ("drag offset out of range", airfoil("kind = \"shipped\"\ndrag_offset = 0.9"), "airfoil.drag_offset"),
        ("drag offset making drag negative", airfoil("kind = \"shipped\"\ndrag_offset = -0.04"), "airfoil.drag_offset"),
        ("drag offset on the parametric section", airfoil("kind = \"parametric\"\ndrag_offset = 0.01"), "airfoil.drag_offset"),

        (
            "missing airfoil file",
            BASE.replace(
                "[numerics]",
                "[airfoil]\nkind = \"table\"\nfiles = [{ path = \"nowhere.csv\", re = 1e6 }]\n\n[numerics]",
            ),
            "airfoil.files[0].path",
        ),
        (
            "bad airfoil file",
            BASE.replace(
                "[numerics]",
                "[airfoil]\nkind = \"table\"\nfiles = [{ path = \"bad.csv\", re = 1e6 }]\nmirror = true\n\n[numerics]",
            ),
            "airfoil.files[0].path",
        ),
        ("polar inertia too small", with("rotor", "polar_inertia_kg_m2 = 100.0"), "b·J(0)"),
        ("TOML syntax error", with("rotor", "radius_m = 4.5.7"), "rotor.radius_m"),
        (
            "nonexistent preset",
            BASE.replace("prototype-30ft", "prototype-40ft"),
            "preset",
        ),
        ("integer expected", with("rotor", "blades = 2.5"), "rotor.blades"),
        (
            "two rotor speeds",
            with("initial", "rotor_speed_rad_s = 40.0"),
            "initial.rotor_speed_rad_s",
        ),
        (
            "missing duration",
            BASE.replace("duration_s = 0.05", ""),
            "maneuver.duration_s",
        ),
        (
            "too many steps",
            BASE.replace("duration_s = 0.05", "duration_s = 1e5")
                .replace("[numerics]", "[numerics]\nstep_deg = 0.001"),
            "maneuver.duration_s",
        ),
        ("altitude out of range", format!("{BASE}\n[atmosphere]\naltitude_m = 30000.0\n"), "atmosphere.altitude_m"),
        (
            "key of another airfoil kind",
            BASE.replace("[numerics]", "[airfoil]\nkind = \"linear\"\nstall_deg = 12.0\n\n[numerics]"),
            "airfoil.stall_deg",
        ),
        (
            "incomplete dip",
            BASE.replace(
                "shaft_angle_deg = 4.0",
                "shaft_angle_deg = { dip = { base = 4.0, depth = 4.0, down_s = 1.0 } }",
            ),
            "maneuver.shaft_angle_deg.dip.up_s",
        ),
        ("flap stop on the wrong side", with("rotor", "flap_stop_up_deg = -5.0\nflap_stop_down_deg = -10.0"), "rotor.flap_stop_up_deg"),
        (
            "settling a stopped rotor",
            BASE.replace("rotor_speed_rpm = 380.0", "rotor_speed_rpm = 0.0")
                .replace("settle_revs = 0", "settle_revs = 5"),
            "numerics.settle_revs",
        ),
        ("NaN value", with("rotor", "chord_m = nan"), "rotor.chord_m"),
    ]
}

#[test]
fn bad_input_names_the_key_and_line() {
    let tmp = TempDir::new().unwrap();
    let cases = bad_cases(tmp.path());
    assert!(cases.len() >= 15);
    for (name, text, needle) in cases {
        let config = write(tmp.path(), "bad.toml", &text);
        let o = simulate(&config, &tmp.path().join("out"));
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: exit code\n{err}");
        assert!(
            err.contains(needle),
            "{name}: stderr lacks `{needle}`:\n{err}"
        );
        assert!(
            err.contains("line"),
            "{name}: stderr lacks a line number:\n{err}"
        );
        assert!(!err.contains("panicked"), "{name}: panic\n{err}");
        if std::env::var_os("SHOW_ERRORS").is_some() {
            eprintln!("=== {name}\n{err}");
        }
    }
}

#[test]
fn unknown_keys_get_a_suggestion() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "c.toml",
        &BASE.replace("[initial]", "[initial]\nrotor_speed_rmp = 1.0"),
    );
    let err = stderr(&simulate(&config, &tmp.path().join("out")));
    assert!(err.contains("did you mean `rotor_speed_rpm`"), "{err}");
    let config = write(tmp.path(), "d.toml", &format!("radius_m = 4.0\n{BASE}"));
    let o = simulate(&config, &tmp.path().join("out"));
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("rotor.radius_m"), "{err}");
}

#[test]
fn missing_config_file_is_an_input_error() {
    let tmp = TempDir::new().unwrap();
    let o = simulate(&tmp.path().join("absent.toml"), &tmp.path().join("out"));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("absent.toml"), "{}", stderr(&o));
}

#[test]
fn stopped_rotor_has_empty_coefficients() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "stopped.toml",
        &BASE.replace("rotor_speed_rpm = 380.0", "rotor_speed_rpm = 0.0"),
    );
    let out = tmp.path().join("out");
    assert_ok(&simulate(&config, &out));
    check_outputs(&out, 3);
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    let header: Vec<&str> = history.lines().next().unwrap().split(',').collect();
    let first: Vec<&str> = history.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(header.len(), first.len());
    let cell = |name: &str| first[header.iter().position(|c| *c == name).unwrap()];
    // The coefficients are undefined at Ω = 0; the hub loads are not.
    for name in ["c_t", "c_h", "c_q", "mu", "inflow_ratio"] {
        assert_eq!(cell(name), "", "{name} in {first:?}");
    }
    for name in ["hub_thrust_n", "hub_pitch_moment_nm"] {
        assert!(cell(name).parse::<f64>().is_ok(), "{name} in {first:?}");
    }
}

#[test]
fn runaway_rotor_is_a_numerical_failure() {
    let tmp = TempDir::new().unwrap();
    // The 3 ft model's tiny polar inertia with a huge prerotator torque.
    let config = write(tmp.path(), "runaway.toml", RUNAWAY_3FT);
    let out = tmp.path().join("out");
    let o = simulate(&config, &out);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("tip speed"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));
    assert!(out.join("config.resolved.toml").is_file());
}

/// Every number of a configuration replaced in turn by extreme values: the
/// binary must answer 0, 1 or 2 and never panic.
#[test]
fn extreme_numbers_never_panic() {
    let tmp = TempDir::new().unwrap();
    // Start from a resolved configuration (every key present) with schedules
    // and the parametric section (whose numbers are replaced too).
    let base = write(
        tmp.path(),
        "base.toml",
        &BASE
            .replace("[initial]", "[airfoil]\nkind = \"parametric\"\n\n[initial]")
            .replace("flap_deg = 3.0", "flap_deg = [3.0, 2.0, 1.0]\ninduced_velocity_m_s = 2.0")
            .replace(
                "shaft_angle_deg = 4.0",
                "shaft_angle_deg = { dip = { base = 4.0, depth = 4.0, start_s = 0.01, down_s = 0.01, up_s = 0.01 } }\n\
                 airspeed_m_s = { t_s = [0.0, 0.02], values = [36.48, 35.0] }",
            )
            .replace("airspeed_m_s = 36.48\n", "")
            .replace("[rotor]", "")
            .replace("[numerics]", "[rotor]\nflap_stop_up_deg = 20.0\nflap_stop_down_deg = -5.0\n\n[numerics]"),
    );
    let dry = autorotor(&["simulate", base.to_str().unwrap(), "--dry-run", "--quiet"]);
    assert_ok(&dry);
    let resolved = stdout(&dry);
    let doc: toml_edit::DocumentMut = resolved.parse().unwrap();

    // Paths to every number in the document.
    fn numbers(item: &toml_edit::Item, path: Vec<String>, out: &mut Vec<Vec<String>>) {
        match item {
            toml_edit::Item::Table(t) => {
                for (k, v) in t.iter() {
                    let mut p = path.clone();
                    p.push(k.to_string());
                    numbers(v, p, out);
                }
            }
            toml_edit::Item::Value(v) => value_numbers(v, path, out),
            _ => {}
        }
    }
    fn value_numbers(v: &toml_edit::Value, path: Vec<String>, out: &mut Vec<Vec<String>>) {
        match v {
            toml_edit::Value::Integer(_) | toml_edit::Value::Float(_) => out.push(path),
            toml_edit::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    let mut p = path.clone();
                    p.push(format!("#{i}"));
                    value_numbers(x, p, out);
                }
            }
            toml_edit::Value::InlineTable(t) => {
                for (k, x) in t.iter() {
                    let mut p = path.clone();
                    p.push(k.to_string());
                    value_numbers(x, p, out);
                }
            }
            _ => {}
        }
    }
    fn replace(item: &mut toml_edit::Item, path: &[String], new: &toml_edit::Value) {
        let Some((head, rest)) = path.split_first() else {
            *item = toml_edit::Item::Value(new.clone());
            return;
        };
        match item {
            toml_edit::Item::Table(t) => replace(&mut t[head.as_str()], rest, new),
            toml_edit::Item::Value(v) => replace_value(v, path, new),
            _ => {}
        }
    }
    fn replace_value(v: &mut toml_edit::Value, path: &[String], new: &toml_edit::Value) {
        let Some((head, rest)) = path.split_first() else {
            *v = new.clone();
            return;
        };
        match v {
            toml_edit::Value::Array(a) => {
                let i: usize = head.trim_start_matches('#').parse().unwrap();
                if let Some(x) = a.get_mut(i) {
                    replace_value(x, rest, new);
                }
            }
            toml_edit::Value::InlineTable(t) => {
                if let Some(x) = t.get_mut(head) {
                    replace_value(x, rest, new);
                }
            }
            _ => {}
        }
    }

    let mut paths = Vec::new();
    numbers(doc.as_item(), Vec::new(), &mut paths);
    assert!(paths.len() > 40, "only {} numbers", paths.len());
    let values: Vec<toml_edit::Value> = ["-1", "0", "1e300", "-1e300", "1e-300"]
        .iter()
        .map(|s| s.parse().unwrap())
        .collect();
    let mut jobs = Vec::new();
    for p in &paths {
        for v in &values {
            let mut d = doc.clone();
            replace(d.as_item_mut(), p, v);
            jobs.push((format!("{} = {v}", p.join(".")), d.to_string()));
        }
    }
    let chunks: Vec<Vec<(String, String)>> = {
        let n = jobs.len().div_ceil(4).max(1);
        jobs.chunks(n).map(|c| c.to_vec()).collect()
    };
    std::thread::scope(|s| {
        for (k, chunk) in chunks.iter().enumerate() {
            let dir = tmp.path().join(format!("worker{k}"));
            fs::create_dir_all(&dir).unwrap();
            s.spawn(move || {
                for (i, (what, text)) in chunk.iter().enumerate() {
                    let config = write(&dir, &format!("case{i}.toml"), text);
                    let o = simulate(&config, &dir.join(format!("out{i}")));
                    let code = o.status.code();
                    if std::env::var_os("SHOW_ERRORS").is_some() {
                        eprintln!(
                            "{what}: {code:?} {}",
                            stderr(&o).lines().find(|l| l.contains("×")).unwrap_or("")
                        );
                    }
                    assert!(
                        matches!(code, Some(0..=2)),
                        "{what}: exit code {code:?}\n{}",
                        stderr(&o)
                    );
                    assert!(!stderr(&o).contains("panicked"), "{what}: {}", stderr(&o));
                }
            });
        }
    });
}

#[test]
fn presets_are_listed_and_shown_as_toml() {
    let o = autorotor(&["presets"]);
    assert_ok(&o);
    let text = stdout(&o);
    for name in [
        "model-3ft",
        "lock-townend-6ft",
        "prototype-30ft",
        "pca2",
        "autogyro-8m4",
    ] {
        assert!(text.contains(name), "{text}");
    }
    assert!(text.contains("Lock number"));

    let tmp = TempDir::new().unwrap();
    for name in [
        "model-3ft",
        "lock-townend-6ft",
        "prototype-30ft",
        "pca2",
        "autogyro-8m4",
    ] {
        let o = autorotor(&["presets", "--show", name]);
        assert_ok(&o);
        let block = stdout(&o);
        let v: toml::Value = toml::from_str(&block).expect("--show prints TOML");
        assert!(v.get("rotor").is_some() && v.get("airfoil").is_some());
        let config = format!(
            "{block}\n[numerics]\nsettle_revs = 0\n\n[initial]\nrotor_speed_rpm = 400.0\n\n\
             [maneuver]\nduration_s = 0.02\nairspeed_m_s = 20.0\nshaft_angle_deg = 8.0\n\
             collective_deg = 2.0\n"
        );
        let path = write(tmp.path(), &format!("{name}.toml"), &config);
        assert_ok(&simulate(&path, &tmp.path().join(name)));
    }
    let o = autorotor(&["presets", "--show", "prototype-31ft"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("prototype-30ft"));
}

#[test]
fn help_documents_exit_codes() {
    for args in [
        &["--help"][..],
        &["simulate", "--help"],
        &["trim", "--help"],
        &["torque-curve", "--help"],
        &["hump", "--help"],
        &["sweep", "--help"],
        &["merge", "--help"],
        &["presets", "--help"],
    ] {
        let o = autorotor(args);
        assert_ok(&o);
        let text = stdout(&o);
        assert!(text.contains("Exit codes"), "{args:?}: {text}");
    }
    let text = stdout(&autorotor(&["simulate", "--help"]));
    assert!(text.contains("rotor.radius_m") && text.contains("maneuver.shaft_angle_deg"));
    let o = autorotor(&["simulate"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn dry_run_prints_the_resolved_config_and_warns_about_long_runs() {
    let tmp = TempDir::new().unwrap();
    let long = write(
        tmp.path(),
        "long.toml",
        // 1.1e7 steps of 4° at 380 rpm: above the warning's 1e7.
        &BASE.replace("duration_s = 0.05", "duration_s = 20000.0"),
    );
    let o = autorotor(&["simulate", long.to_str().unwrap(), "--dry-run"]);
    assert_ok(&o);
    assert!(stderr(&o).contains("warning"), "{}", stderr(&o));
    let resolved: toml::Value = toml::from_str(&stdout(&o)).expect("dry run prints TOML");
    assert_eq!(resolved["maneuver"]["duration_s"].as_float(), Some(20000.0));
    assert_eq!(resolved["rotor"]["blades"].as_integer(), Some(3));
    assert!(!tmp.path().join("out").exists());
}

/// docs/config.md carries the key reference of `autorotor simulate --help`
/// verbatim; regenerate its fenced block from the binary when keys change.
#[test]
fn config_reference_doc_matches_help() {
    let help = stdout(&autorotor(&["simulate", "--help"]));
    let keys = &help[help
        .find("Configuration keys")
        .expect("key reference in --help")..];
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/config.md"))
        .expect("docs/config.md");
    let start = doc.find("```text\n").expect("fenced block") + "```text\n".len();
    let end = doc[start..].find("```").expect("closing fence") + start;
    // clap wraps help to the terminal's width: compare the words.
    let words = |t: &str| t.split_whitespace().collect::<Vec<_>>().join(" ");
    assert_eq!(
        words(&doc[start..end]),
        words(keys),
        "docs/config.md is stale: regenerate its block with \
         `autorotor simulate --help | sed -n '/^Configuration keys/,$p'`"
    );
}

// ---- steady commands: trim, torque-curve, hump, sweep, merge --------------

/// The 6 ft rotor at the paper's Fig. 11/12 conditions (docs/theory.md §11).
const SIX_FT: &str = r#"
preset = "lock-townend-6ft"

[numerics]
step_deg = 2.0

[initial]
rotor_speed_rad_s = 76.0

[maneuver]
airspeed_m_s = 9.7536
shaft_angle_deg = 17.5
collective_deg = 3.0

[equilibria]
min_rotor_speed_rpm = 100.0
max_rotor_speed_rpm = 800.0
points = 8
"#;

fn json_file(path: &Path) -> serde_json::Value {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_no_nan_or_inf(&text, &path.display().to_string());
    serde_json::from_str(&text).expect("valid JSON")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// `trim CONFIG ARGS… --out DIR`, checked to succeed; returns trim.json.
fn trim_json(config: &Path, out: &Path, args: &[&str]) -> serde_json::Value {
    let mut all = vec!["trim", path_str(config), "--out", path_str(out)];
    all.extend_from_slice(args);
    let o = autorotor(&all);
    assert_ok(&o);
    json_file(&out.join("trim.json"))
}

/// `airfoil.drag_offset` raises the shipped polar's drag: the resolved
/// config keeps it, and at a fixed rotor speed the net torque falls by the
/// extra profile torque (a fixed-Ω trim differs only by the drag).
#[test]
fn drag_offset_raises_the_drag_of_a_shipped_polar() {
    let tmp = TempDir::new().unwrap();
    let shipped = STEADY.replace("kind = \"parametric\"", "kind = \"shipped\"");
    let plain = write(tmp.path(), "plain.toml", &shipped);
    let rough = write(
        tmp.path(),
        "rough.toml",
        &shipped.replace(
            "kind = \"shipped\"",
            "kind = \"shipped\"\ndrag_offset = 0.004",
        ),
    );
    let a = trim_json(&plain, &tmp.path().join("a"), &["--rpm", "380"]);
    let b = trim_json(&rough, &tmp.path().join("b"), &["--rpm", "380"]);
    let torque = |j: &serde_json::Value| num(&j["trim"]["net_torque_nm"]);
    assert!(
        torque(&b) < torque(&a) - 100.0,
        "{} vs {}",
        torque(&b),
        torque(&a)
    );
    let resolved = std::fs::read_to_string(tmp.path().join("b/config.resolved.toml")).unwrap();
    assert!(resolved.contains("drag_offset = 0.004"), "{resolved}");
}

#[test]
fn trim_at_fixed_rpm_and_free_trim_are_consistent() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);

    let fixed = trim_json(&config, &tmp.path().join("fixed"), &["--rpm", "380"]);
    assert_eq!(fixed["mode"], "fixed-rotor-speed");
    assert_eq!(num(&fixed["trim"]["rotor_speed_rpm"]), 380.0);
    let q380 = num(&fixed["trim"]["net_torque_nm"]);
    // Above the stable autorotation (about 375 rpm) the rotor is braked.
    assert!(q380 < -1.0, "{q380}");

    let free_dir = tmp.path().join("free");
    let o = autorotor(&["trim", path_str(&config), "--out", path_str(&free_dir)]);
    assert_ok(&o);
    let text = stdout(&o);
    for label in ["rotor speed", "C_T", "L/D", "a0", "psi = 0°", "Glauert"] {
        assert!(text.contains(label), "stdout lacks {label}:\n{text}");
    }
    let free = json_file(&free_dir.join("trim.json"));
    assert_eq!(free["mode"], "autorotation");
    assert_eq!(free["equilibrium"]["stability"], "stable");
    let rpm = num(&free["trim"]["rotor_speed_rpm"]);
    assert!((360.0..380.0).contains(&rpm), "{rpm}");
    let q = num(&free["trim"]["net_torque_nm"]);
    assert!(q.abs() < 1e-6 * q380.abs().max(1.0), "free trim ⟨Q⟩ = {q}");
    assert!(num(&free["equilibrium"]["torque_slope_nm_s_rad"]) < 0.0);
    for key in [
        "a0_deg",
        "b1_deg",
        "beta_psi0_deg",
        "beta_psi180_deg",
        "c_q",
        "inflow_ratio",
    ] {
        assert!(free["trim"][key].is_number(), "{key}");
    }

    // The fixed trim at the free trim's rotor speed is the same periodic state.
    let again = trim_json(
        &config,
        &tmp.path().join("again"),
        &["--rpm", &rpm.to_string()],
    );
    let (a, b) = (&again["trim"], &free["trim"]);
    assert!(
        num(&a["net_torque_nm"]).abs() < 1e-6,
        "{}",
        a["net_torque_nm"]
    );
    for key in ["c_t", "mu", "a0_deg", "a1_deg", "b1_deg"] {
        let (x, y) = (num(&a[key]), num(&b[key]));
        assert!((x - y).abs() <= 1e-7 * y.abs(), "{key}: {x} vs {y}");
    }

    // config.resolved.toml reproduces the trim byte for byte.
    let resolved = fs::read_to_string(tmp.path().join("fixed/config.resolved.toml")).unwrap();
    assert!(resolved.contains("[equilibria]") && !resolved.contains("duration_s"));
    let moved = tmp.path().join("moved");
    fs::create_dir_all(&moved).unwrap();
    let rerun = write(&moved, "again.toml", &resolved);
    trim_json(&rerun, &moved.join("out"), &["--rpm", "380"]);
    assert_eq!(
        fs::read(tmp.path().join("fixed/trim.json")).unwrap(),
        fs::read(moved.join("out/trim.json")).unwrap()
    );
}

/// Trim to a lift (issue 12): the lift of the free autorotation at α_s = 4°,
/// asked for with `--lift-n`, gives back α_s = 4° (to 1e-6°, the root
/// tolerance 1e-8 rad times the scan's slopes) at the same rotor speed; the
/// same lift as `--load-factor 1` of `[aircraft] mass_kg` = L/g0 gives the same
/// answer, and trim.json names the target, the mass and the solved key; by
/// airspeed, the lift of 36.48 m/s gives back 36.48 m/s.
#[test]
fn trim_to_lift_round_trips_the_free_autorotation() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let free = trim_json(&config, &tmp.path().join("free"), &[]);
    let lift = num(&free["trim"]["lift_n"]);
    let rpm = num(&free["trim"]["rotor_speed_rpm"]);
    let by_lift = trim_json(
        &config,
        &tmp.path().join("lift"),
        &["--lift-n", &lift.to_string(), "--range", "1:8"],
    );
    assert_eq!(by_lift["mode"], "lift");
    assert_eq!(by_lift["solved"]["key"], "maneuver.shaft_angle_deg");
    assert_eq!(num(&by_lift["solved"]["target_lift_n"]), lift);
    let alpha = num(&by_lift["solved"]["value"]);
    assert!((alpha - 4.0).abs() < 1e-6, "α_s = {alpha}");
    assert_eq!(num(&by_lift["inputs"]["shaft_angle_deg"]), alpha);
    assert!((num(&by_lift["trim"]["rotor_speed_rpm"]) - rpm).abs() < 1e-4 * rpm);
    assert!((num(&by_lift["trim"]["lift_n"]) - lift).abs() < 1e-6 * lift);

    let mass_kg = lift / 9.80665;
    let heavy = write(
        tmp.path(),
        "aircraft.toml",
        &format!("{STEADY}\n[aircraft]\nmass_kg = {mass_kg}\n"),
    );
    let by_weight = trim_json(
        &heavy,
        &tmp.path().join("weight"),
        &["--load-factor", "1", "--range", "1:8"],
    );
    assert_eq!(num(&by_weight["solved"]["aircraft_mass_kg"]), mass_kg);
    assert_eq!(num(&by_weight["solved"]["load_factor"]), 1.0);
    assert!((num(&by_weight["solved"]["value"]) - alpha).abs() < 1e-9);
    let resolved = fs::read_to_string(tmp.path().join("weight/config.resolved.toml")).unwrap();
    assert!(resolved.contains("[aircraft]\nmass_kg = "), "{resolved}");

    let by_speed = trim_json(
        &config,
        &tmp.path().join("speed"),
        &[
            "--lift-n",
            &lift.to_string(),
            "--solve-for",
            "airspeed",
            "--range",
            "25:50",
        ],
    );
    let v = num(&by_speed["solved"]["value"]);
    assert!((v - 36.48).abs() < 1e-5, "V = {v}");
}

/// Bad trim-to-lift inputs: exit code 2 naming what is wrong.
#[test]
fn trim_to_lift_rejects_bad_targets() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let c = path_str(&config);
    for (args, says) in [
        (vec!["--load-factor", "1"], "aircraft.mass_kg"),
        (vec!["--lift-n", "0"], "> 0 N"),
        (vec!["--lift-n", "nan"], "> 0 N"),
        (vec!["--load-factor", "11"], "≤ 10"),
        (vec!["--lift-n", "1000", "--rpm", "380"], "--rpm"),
        (vec!["--solve-for", "airspeed"], "--lift-n"),
        (vec!["--range", "1:5"], "--lift-n"),
    ] {
        let mut all = vec!["trim", c];
        all.extend_from_slice(&args);
        let o = autorotor(&all);
        let err = stderr_joined(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    let bad = write(
        tmp.path(),
        "bad.toml",
        &format!("{STEADY}\n[aircraft]\nmass_kg = -400\n"),
    );
    let o = autorotor(&["trim", path_str(&bad), "--load-factor", "1"]);
    let err = stderr_joined(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("aircraft.mass_kg") && err.contains("kg"),
        "{err}"
    );
    // A lift the range cannot give: exit 1 with the scanned lifts.
    let o = autorotor(&["trim", c, "--lift-n", "1000000", "--range", "1:8"]);
    let err = stderr_joined(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("no trim to the rotor lift"), "{err}");
}

#[test]
fn inverse_trim_fed_back_reproduces_the_rotor_speed() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    for (input, key) in [
        ("shaft-angle", "shaft_angle_deg"),
        ("airspeed", "airspeed_m_s"),
    ] {
        let json = trim_json(
            &config,
            &tmp.path().join(input),
            &["--target-rpm", "370", "--solve-for", input],
        );
        assert_eq!(json["mode"], "inverse");
        assert_eq!(json["solved"]["key"], format!("maneuver.{key}"));
        let value = num(&json["solved"]["value"]);
        assert_eq!(num(&json["inputs"][key]), value);
        assert!((num(&json["trim"]["rotor_speed_rpm"]) - 370.0).abs() < 1e-9);
        // The solved input as a fixed input: the free trim lands on 370 rpm.
        let old = match key {
            "shaft_angle_deg" => "shaft_angle_deg = 4.0",
            _ => "airspeed_m_s = 36.48",
        };
        let fed = write(
            tmp.path(),
            &format!("{input}.toml"),
            &STEADY.replace(old, &format!("{key} = {value:?}")),
        );
        let free = trim_json(&fed, &tmp.path().join(format!("{input}_free")), &[]);
        let rpm = num(&free["trim"]["rotor_speed_rpm"]);
        assert!((rpm - 370.0).abs() < 1e-6, "{input} = {value}: {rpm} rpm");
    }
}

#[test]
fn no_equilibrium_is_a_numerical_failure_with_the_torques() {
    let tmp = TempDir::new().unwrap();
    // Between 400 and 430 rpm the rotor is braked everywhere: no autorotation.
    let config = write(
        tmp.path(),
        "braked.toml",
        &STEADY.replace("min_rotor_speed_rpm = 330.0", "min_rotor_speed_rpm = 400.0"),
    );
    let o = autorotor(&["trim", path_str(&config)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("no stable autorotation") && err.contains("N·m"),
        "{err}"
    );
    assert!(!err.contains("panicked"));
    let o = autorotor(&[
        "trim",
        path_str(&config),
        "--target-rpm",
        "380",
        "--solve-for",
        "collective",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("N·m"), "{}", stderr(&o));
}

/// Column names carry a unit, or are dimensionless, flags or text.
fn assert_steady_header(header: &str) {
    const OTHER: [&str; 10] = [
        "converged",
        "error",
        "lift_to_drag",
        "iterations",
        "equilibria",
        "stable_equilibria",
        "release_outcome",
        "c_t",
        "c_h",
        "inflow_ratio",
    ];
    for col in header.trim().split(',') {
        let ok = OTHER.contains(&col)
            || ["c_q", "mu", "c_t"].contains(&col)
            || ["_rpm", "_rad_s", "_nm", "_n", "_deg", "_m_s"]
                .iter()
                .any(|s| col.ends_with(s));
        assert!(ok, "column `{col}` has no unit suffix");
    }
}

#[test]
fn torque_curve_writes_a_clean_csv_and_the_equilibria() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let out = tmp.path().join("curve");
    let o = autorotor(&["torque-curve", path_str(&config), "--out", path_str(&out)]);
    assert_ok(&o);
    assert!(stdout(&o).contains("stable"), "{}", stdout(&o));
    let csv = fs::read_to_string(out.join("torque_curve.csv")).unwrap();
    assert_no_nan_or_inf(&csv, "torque_curve.csv");
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("rotor_speed_rpm,rotor_speed_rad_s,net_torque_nm"));
    assert_steady_header(header);
    assert_eq!(csv.lines().count(), 1 + 5);
    let columns = header.split(',').count();
    let mut signs = Vec::new();
    for line in csv.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), columns, "{line}");
        assert_eq!(cells[columns - 2], "true", "{line}");
        signs.push(cells[2].parse::<f64>().unwrap() > 0.0);
    }
    assert_eq!(signs.first(), Some(&true));
    assert_eq!(signs.last(), Some(&false));

    let json = json_file(&out.join("equilibria.json"));
    let eqs = json["equilibria"].as_array().unwrap();
    let stable: Vec<_> = eqs.iter().filter(|e| e["stability"] == "stable").collect();
    assert_eq!(stable.len(), 1, "{eqs:?}");
    assert_eq!(stable[0]["crossing"], "root");
    assert!(num(&stable[0]["trim"]["net_torque_nm"]).abs() < 1e-3);
    assert_eq!(json["hump_speed_rpm"], serde_json::Value::Null);
    assert_eq!(json["release"]["outcome"], "settles");
    assert_eq!(
        num(&json["release"]["settles_at_rpm"]),
        num(&stable[0]["rotor_speed_rpm"])
    );
    assert_eq!(json["scan"]["converged_points"], 5);
    assert!(out.join("config.resolved.toml").is_file());
}

#[test]
fn hump_command_reports_the_hump_speed_of_the_6ft_rotor() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "six.toml", SIX_FT);
    let out = tmp.path().join("hump");
    let o = autorotor(&["hump", path_str(&config), "--out", path_str(&out)]);
    assert_ok(&o);
    let text = stdout(&o);
    assert!(text.contains("hump speed"), "{text}");
    let json = json_file(&out.join("hump.json"));
    let hump = num(&json["hump_speed_rpm"]);
    let stable = json["stable_equilibria"].as_array().unwrap();
    assert!(!stable.is_empty());
    let autorotation = num(&stable[stable.len() - 1]["rotor_speed_rpm"]);
    assert_eq!(json["hump_speed"]["stability"], "unstable");
    // Released at 76 rad/s (Fig. 11) the rotor slows to the stable autorotation.
    let release_rpm = 76.0 * 30.0 / std::f64::consts::PI;
    assert!(
        hump < autorotation && autorotation < release_rpm,
        "{hump} {autorotation}"
    );
    assert_eq!(json["release"]["outcome"], "settles");

    // The 30 ft rotor has no hump speed in 330–430 rpm: a normal answer.
    let steady = write(tmp.path(), "steady.toml", STEADY);
    let o = autorotor(&["hump", path_str(&steady)]);
    assert_ok(&o);
    assert!(stdout(&o).contains("no hump speed"), "{}", stdout(&o));
}

/// `sweep CONFIG ARGS…`, checked to succeed.
fn sweep(config: &Path, out: &Path, args: &[&str]) -> Output {
    let mut all = vec!["sweep", path_str(config), "--out", path_str(out)];
    all.extend_from_slice(args);
    let o = autorotor(&all);
    assert_ok(&o);
    o
}

const SWEEP_FILES: [&str; 3] = ["sweep.csv", "sweep.json", "sweep.config.toml"];

fn assert_same_files(a: &Path, b: &Path, what: &str) {
    for f in SWEEP_FILES {
        assert_eq!(
            fs::read(a.join(f)).unwrap(),
            fs::read(b.join(f)).unwrap(),
            "{what}: {f} differs"
        );
    }
}

/// `sweep --analysis level-flight` (issue 12): with [aircraft] mass_kg set to
/// the lift of the free autorotation at α_s = 4° over g0, the point at the
/// configured airspeed gives back α_s = 4° (1e-6°), and every point's lift is
/// the weight; a faster point needs less shaft angle. Without the mass, or
/// sweeping the shaft angle it solves for, the sweep is refused (exit 2).
#[test]
fn level_flight_sweep_solves_the_shaft_angle_for_the_weight() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let free = trim_json(&config, &tmp.path().join("free"), &[]);
    let lift = num(&free["trim"]["lift_n"]);
    let heavy = write(
        tmp.path(),
        "aircraft.toml",
        &format!("{STEADY}\n[aircraft]\nmass_kg = {}\n", lift / 9.80665),
    );
    let out = tmp.path().join("level");
    sweep(
        &heavy,
        &out,
        &[
            "--analysis",
            "level-flight",
            "--values",
            "maneuver.airspeed_m_s=36.48,40",
            "-q",
        ],
    );
    let json = json_file(&out.join("sweep.json"));
    assert_eq!(json["analysis"], "level-flight");
    let rows = json["rows"].as_array().unwrap();
    for row in rows {
        assert_eq!(row["converged"], true, "{row}");
        assert!((num(&row["lift_n"]) - lift).abs() < 1e-6 * lift, "{row}");
    }
    let alpha: Vec<f64> = rows.iter().map(|r| num(&r["shaft_angle_deg"])).collect();
    assert!((alpha[0] - 4.0).abs() < 1e-6, "{alpha:?}");
    assert!(alpha[1] < alpha[0], "{alpha:?}");
    let csv = fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",shaft_angle_deg,error"),
        "{csv}"
    );

    let c = path_str(&config);
    let o = tmp.path().join("refused");
    let o = path_str(&o);
    for (args, says) in [
        (
            vec![
                "sweep",
                c,
                "--analysis",
                "level-flight",
                "--values",
                "maneuver.airspeed_m_s=30",
                "--out",
                o,
            ],
            "aircraft.mass_kg",
        ),
        (
            vec![
                "sweep",
                path_str(&heavy),
                "--analysis",
                "level-flight",
                "--values",
                "maneuver.shaft_angle_deg=3",
                "--out",
                o,
            ],
            "solves for the shaft",
        ),
    ] {
        let r = autorotor(&args);
        let err = stderr_joined(&r);
        assert_eq!(r.status.code(), Some(2), "{err}");
        assert!(err.contains(says), "{err}");
    }
}

#[test]
fn sweeps_are_deterministic_and_shards_merge_byte_for_byte() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    // 3 × 2 grid: shaft angle slowest, airspeed fastest.
    let grid = [
        "--param",
        "maneuver.shaft_angle_deg=3:5:1",
        "--values",
        "maneuver.airspeed_m_s=34,38",
        "--analysis",
        "autorotation",
    ];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        grid.iter().chain(extra).copied().collect()
    };
    let one = tmp.path().join("jobs1");
    let two = tmp.path().join("jobs2");
    sweep(&config, &one, &with(&["--jobs", "1"]));
    sweep(&config, &two, &with(&["--jobs", "2"]));
    assert_same_files(&one, &two, "--jobs 1 vs 2");

    let csv = fs::read_to_string(one.join("sweep.csv")).unwrap();
    assert_no_nan_or_inf(&csv, "sweep.csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + 6);
    assert!(lines[0].starts_with("shaft_angle_deg,airspeed_m_s,converged,"));
    assert!(
        !lines[0].contains('.'),
        "no dots in column names: {}",
        lines[0]
    );
    assert!(lines[0].ends_with(",error"));
    assert!(lines[0].contains("lift_to_drag") && lines[0].contains("beta_psi180_deg"));
    assert_steady_header(lines[0]);
    let grid_cells: Vec<String> = lines[1..]
        .iter()
        .map(|l| l.split(',').take(2).collect::<Vec<_>>().join(","))
        .collect();
    assert_eq!(grid_cells, ["3,34", "3,38", "4,34", "4,38", "5,34", "5,38"]);
    let columns = lines[0].split(',').count();
    for l in &lines[1..] {
        let cells = l.split(',').count();
        // A failed point's error may hold quoted commas; a converged one has all columns.
        if l.split(',').nth(2) == Some("true") {
            assert_eq!(cells, columns, "{l}");
        } else {
            assert!(!l.ends_with(','), "a failed point needs its error: {l}");
        }
    }
    let json = json_file(&one.join("sweep.json"));
    assert_eq!(json["grid"]["points"], 6);
    assert_eq!(json["rows"].as_array().unwrap().len(), 6);
    assert_eq!(json["rows"][3]["airspeed_m_s"], 38.0);

    // Shards 1/2 and 2/2 (one in a directory of its own, one as a file) merge
    // into exactly the unsharded files.
    let (p1, p2) = (tmp.path().join("part1"), tmp.path().join("part2"));
    sweep(&config, &p1, &with(&["--shard", "1/2", "--jobs", "2"]));
    sweep(&config, &p2, &with(&["--shard", "2/2", "--jobs", "1"]));
    let part2 = p2.join("sweep-part-2-of-2.json");
    assert!(part2.is_file());
    let merged = tmp.path().join("merged");
    let o = autorotor(&[
        "merge",
        path_str(&p1),
        path_str(&part2),
        "--out",
        path_str(&merged),
    ]);
    assert_ok(&o);
    assert_same_files(&one, &merged, "merged vs unsharded");

    // The written configuration reproduces the sweep from elsewhere.
    let moved = tmp.path().join("moved");
    fs::create_dir_all(&moved).unwrap();
    let copy = moved.join("again.toml");
    fs::copy(one.join("sweep.config.toml"), &copy).unwrap();
    let rerun = moved.join("out");
    sweep(&copy, &rerun, &with(&[]));
    assert_same_files(&one, &rerun, "rerun from sweep.config.toml");

    // Merge refuses incomplete, overlapping and mismatched parts.
    let merge_err = |parts: &[&Path], needle: &str| {
        let mut args = vec!["merge"];
        args.extend(parts.iter().map(|p| path_str(p)));
        let bad = tmp.path().join("bad_merge");
        args.extend(["--out", path_str(&bad)]);
        let o = autorotor(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{parts:?}: {err}");
        assert!(
            err.contains(needle),
            "{parts:?}: stderr lacks `{needle}`:\n{err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    };
    merge_err(&[&p1], "incomplete");
    let dup = tmp.path().join("dup");
    fs::create_dir_all(&dup).unwrap();
    fs::copy(
        p1.join("sweep-part-1-of-2.json"),
        dup.join("sweep-part-1-of-2.json"),
    )
    .unwrap();
    merge_err(&[&p1, &dup, &part2], "overlap");
    // Shard 2/2 of another grid (a single point, so an empty part).
    let other = tmp.path().join("other");
    sweep(
        &config,
        &other,
        &[
            "--values",
            "maneuver.shaft_angle_deg=4",
            "--analysis",
            "autorotation",
            "--shard",
            "2/2",
        ],
    );
    merge_err(&[&p1, &other], "different sweeps");
    let junk = write(tmp.path(), "sweep-part-9-of-9.json", "{\"rows\": []}");
    merge_err(&[&junk], "not a sweep part file");
    let edited = tmp.path().join("edited");
    fs::create_dir_all(&edited).unwrap();
    let text = fs::read_to_string(&part2).unwrap().replace("36.48", "36.5");
    write(&edited, "sweep-part-2-of-2.json", &text);
    merge_err(&[&p1, &edited], "edited");
}

#[test]
fn equilibria_sweep_over_an_integer_key() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let out = tmp.path().join("eq");
    sweep(
        &config,
        &out,
        &[
            "--values",
            "numerics.lift_points=8,10",
            "--analysis",
            "equilibria",
            "--quiet",
        ],
    );
    let csv = fs::read_to_string(out.join("sweep.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for col in ["hump_speed_rpm", "stable_equilibria", "release_outcome"] {
        assert!(header.contains(col), "{header}");
    }
    for line in csv.lines().skip(1) {
        assert!(line.contains(",true,"), "{line}");
        assert!(line.contains(",settles,"), "{line}");
    }
    let json = json_file(&out.join("sweep.json"));
    assert_eq!(json["rows"][1]["numerics_lift_points"], 10.0);
    assert_eq!(json["rows"][0]["stable_equilibria"], 1);

    // Axes keep their command-line order, whichever flag gives them.
    let ordered = tmp.path().join("ordered");
    sweep(
        &config,
        &ordered,
        &[
            "--values",
            "maneuver.airspeed_m_s=36.48",
            "--param",
            "maneuver.shaft_angle_deg=4:4:1",
            "--analysis",
            "trim",
        ],
    );
    let csv = fs::read_to_string(ordered.join("sweep.csv")).unwrap();
    assert!(
        csv.starts_with("airspeed_m_s,shaft_angle_deg,converged,"),
        "{csv}"
    );
    assert!(
        csv.lines().nth(1).unwrap().starts_with("36.48,4,true,380,"),
        "{csv}"
    );
}

/// A grid value out of range (issue 11: set on the typed configuration, no
/// TOML written): the message names the grid point, the key and the value,
/// and the snippet shows the grid's `key = value` line; a file key it
/// crosses is shown at its line of the file. Exit code 2.
#[test]
fn grid_value_errors_point_at_the_grid_value() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let out = tmp.path().join("out");
    let sweep_err = |axis: &str| {
        let o = autorotor(&[
            "sweep",
            path_str(&config),
            "--values",
            axis,
            "--analysis",
            "trim",
            "--out",
            path_str(&out),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        (stderr_joined(&o), stderr(&o))
    };
    let (joined, raw) = sweep_err("rotor.radius_m=4,-1");
    assert!(
        joined.contains(
            "grid point 1 (rotor.radius_m = -1): rotor.radius_m (override): -1 m is out of range: \
             must be > 0 and < 100 m"
        ),
        "{raw}"
    );
    assert!(raw.contains("[--param/--values:1:18]"), "{raw}");
    assert!(raw.contains("rotor.radius_m = -1.0"), "{raw}");
    let (joined, raw) = sweep_err("equilibria.min_rotor_speed_rpm=500");
    assert!(
        joined.contains("equilibria.max_rotor_speed_rpm (line 24, column 23): 430 rpm"),
        "{raw}"
    );
    assert!(
        joined.contains("must be > equilibria.min_rotor_speed_rpm = 500 rpm"),
        "{raw}"
    );
    assert!(raw.contains("steady.toml:24:23]"), "{raw}");
    assert!(!out.exists());
}

#[test]
fn bad_flags_and_grid_values_are_input_errors() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let c = path_str(&config);
    let out = tmp.path().join("out");
    let o = path_str(&out);
    let absent = tmp.path().join("absent.toml");
    let sweep_with = |axis: &'static str, value: &'static str| -> Vec<&str> {
        vec!["sweep", c, axis, value, "--analysis", "trim", "--out", o]
    };
    let mut cases: Vec<(Vec<&str>, &str)> = vec![
        (
            sweep_with("--param", "maneuver.shaft_angle_deg=1:2:0"),
            "--param",
        ),
        (
            sweep_with("--param", "maneuver.shaft_angle_deg=3:1:1"),
            "--param",
        ),
        (
            sweep_with("--param", "maneuver.shaft_angle_deg=1:2"),
            "--param",
        ),
        (
            sweep_with("--param", "maneuver.shaft_angel_deg=1:2:1"),
            "maneuver.shaft_angle_deg",
        ),
        (sweep_with("--param", "model.inflow=1:2:1"), "--param"),
        (sweep_with("--values", "airfoil.cd0=0.01,x"), "--values"),
        (
            sweep_with("--values", "maneuver.shaft_angle_deg=4,95"),
            "grid point 1",
        ),
        (sweep_with("--values", "rotor.blades=2.5"), "rotor.blades"),
        (
            vec!["sweep", c, "--analysis", "trim", "--out", o],
            "--param",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--analysis",
                "nope",
                "--out",
                o,
            ],
            "--analysis",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--values",
                "airfoil.cd0=0.02",
                "--analysis",
                "trim",
                "--out",
                o,
            ],
            "airfoil.cd0",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--analysis",
                "trim",
                "--out",
                o,
                "--shard",
                "3/2",
            ],
            "--shard",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--analysis",
                "trim",
                "--out",
                o,
                "--shard",
                "0/2",
            ],
            "--shard",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--analysis",
                "trim",
                "--out",
                o,
                "--shard",
                "1",
            ],
            "--shard",
        ),
        (
            vec![
                "sweep",
                c,
                "--values",
                "airfoil.cd0=0.01",
                "--analysis",
                "trim",
                "--out",
                o,
                "--jobs",
                "0",
            ],
            "--jobs",
        ),
        (vec!["trim", c, "--rpm", "0"], "--rpm"),
        (vec!["trim", c, "--rpm", "fast"], "--rpm"),
        (vec!["trim", c, "--target-rpm", "370"], "--solve-for"),
        (vec!["trim", c, "--solve-for", "airspeed"], "--target-rpm"),
        (
            vec!["trim", c, "--target-rpm", "370", "--solve-for", "pitch"],
            "--solve-for",
        ),
        (
            vec![
                "trim",
                c,
                "--target-rpm",
                "370",
                "--solve-for",
                "airspeed",
                "--range",
                "9:1",
            ],
            "--range",
        ),
        (
            vec![
                "trim",
                c,
                "--target-rpm",
                "370",
                "--solve-for",
                "shaft-angle",
                "--range",
                "-100:10",
            ],
            "--range",
        ),
        (
            vec![
                "trim",
                c,
                "--rpm",
                "380",
                "--target-rpm",
                "370",
                "--solve-for",
                "airspeed",
            ],
            "--rpm",
        ),
        (vec!["hump", c, "--range", "0:10"], "--min-shaft-angle"),
        (vec!["torque-curve", c], "--out"),
        (vec!["merge", "--out", o], "PART"),
        (vec!["trim", path_str(&absent)], "absent.toml"),
    ];
    // Bad [equilibria] values, reported with key and line.
    let few = write(
        tmp.path(),
        "few.toml",
        &STEADY.replace("points = 5", "points = 2"),
    );
    let crossed = write(
        tmp.path(),
        "crossed.toml",
        &STEADY.replace("max_rotor_speed_rpm = 430.0", "max_rotor_speed_rpm = 300.0"),
    );
    cases.push((vec!["trim", path_str(&few)], "equilibria.points (line"));
    cases.push((
        vec!["torque-curve", path_str(&crossed), "--out", o],
        "equilibria.max_rotor_speed_rpm (line",
    ));
    for (args, needle) in cases {
        let out = autorotor(&args);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: exit code\n{err}");
        assert!(
            err.contains(needle),
            "{args:?}: stderr lacks `{needle}`:\n{err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: panic\n{err}");
        if std::env::var_os("SHOW_ERRORS").is_some() {
            eprintln!("=== {args:?}\n{err}");
        }
    }
    // simulate still needs the duration the steady commands do without.
    let o = simulate(&config, &out);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("maneuver.duration_s"), "{}", stderr(&o));
}

#[test]
fn minimum_shaft_angle_answers_the_table_3_question() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let mut angles = Vec::new();
    for criterion in ["release", "exists"] {
        let out = tmp.path().join(criterion);
        let o = autorotor(&[
            "hump",
            path_str(&config),
            "--min-shaft-angle",
            "--range",
            "2:6",
            "--criterion",
            criterion,
            "--out",
            path_str(&out),
        ]);
        assert_ok(&o);
        assert!(stdout(&o).contains("minimum shaft angle"), "{}", stdout(&o));
        let json = json_file(&out.join("hump.json"));
        assert_eq!(json["search"]["criterion"], criterion);
        let angle = num(&json["minimum_shaft_angle_deg"]);
        assert!(angle > 2.0 && angle < 6.0, "{criterion}: {angle}");
        let eq = &json["equilibrium"];
        assert_eq!(eq["stability"], "stable");
        let rpm = num(&eq["rotor_speed_rpm"]);
        assert!((330.0..=430.0).contains(&rpm), "{rpm}");
        assert!(num(&eq["trim"]["mu"]) > 0.1);
        angles.push(angle);
    }
    // Existence needs no release from above the hump: it is the weaker demand.
    assert!(angles[1] <= angles[0] + 0.01, "{angles:?}");
    // Nowhere in 0°–1° does a released rotor autorotate: exit code 1.
    let o = autorotor(&[
        "hump",
        path_str(&config),
        "--min-shaft-angle",
        "--range",
        "0:1",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("no shaft angle"), "{}", stderr(&o));
}

#[test]
fn shipped_steady_example_trims() {
    let config = Path::new(ROOT).join("examples/autorotation.toml");
    let tmp = TempDir::new().unwrap();
    let json = trim_json(&config, &tmp.path().join("t"), &["--rpm", "380"]);
    assert_eq!(json["preset"], "prototype-30ft");
    // docs/theory.md §12: C_T ≈ 0.0047, μ ≈ 0.20 near 380 rpm.
    let (ct, mu) = (num(&json["trim"]["c_t"]), num(&json["trim"]["mu"]));
    assert!(
        (0.0045..0.0050).contains(&ct) && (0.19..0.21).contains(&mu),
        "{ct} {mu}"
    );
    // Fig. 13's pitch dip starts at 4°: its steady inputs are those of the
    // steady example, so the trims are the same.
    let fig13 = Path::new(ROOT).join("examples/fig13.toml");
    let dip = trim_json(&fig13, &tmp.path().join("fig13"), &["--rpm", "380"]);
    assert_eq!(dip["inputs"], json["inputs"]);
    assert_eq!(dip["trim"], json["trim"]);
}

// ---- shipped polars: the presets' default section --------------------------

/// The `[airfoil]` table of a config.resolved.toml (or a --dry-run), as text.
fn airfoil_table(resolved: &str) -> &str {
    let start = resolved.find("\n[airfoil]\n").expect("an [airfoil] table") + 1;
    let end = resolved[start + 1..]
        .find("\n[")
        .map_or(resolved.len(), |i| start + 1 + i);
    &resolved[start..end]
}

/// `simulate CONFIG --dry-run`, checked to succeed; the resolved TOML.
fn dry_run(config: &Path) -> String {
    let o = autorotor(&["simulate", path_str(config), "--dry-run", "--quiet"]);
    assert_ok(&o);
    stdout(&o)
}

#[test]
fn preset_without_airfoil_table_uses_its_shipped_polar() {
    let tmp = TempDir::new().unwrap();
    // BASE has no [airfoil] table: the 30 ft preset's NACA 0015 polar.
    let config = write(tmp.path(), "base.toml", BASE);
    let out = tmp.path().join("shipped");
    assert_ok(&simulate(&config, &out));
    check_outputs(&out, 3);
    let resolved = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    assert_eq!(
        airfoil_table(&resolved),
        "[airfoil]\nkind = \"shipped\"\nname = \"naca0015\"\nsurface = \"rough\"\ndrag_offset = 0.0\n"
    );
    // The parametric section pinned: another run, written as such.
    let pinned = write(
        tmp.path(),
        "pinned.toml",
        &BASE.replace(
            "[numerics]",
            "[airfoil]\nkind = \"parametric\"\n\n[numerics]",
        ),
    );
    let par = tmp.path().join("parametric");
    assert_ok(&simulate(&pinned, &par));
    let resolved_par = fs::read_to_string(par.join("config.resolved.toml")).unwrap();
    assert!(
        airfoil_table(&resolved_par).contains("kind = \"parametric\"\nlift_slope_per_rad = 5.73\n"),
        "{resolved_par}"
    );
    assert_ne!(
        fs::read(out.join("history.csv")).unwrap(),
        fs::read(par.join("history.csv")).unwrap()
    );
    // Each preset names its own polar and surface state; without a preset the default
    // stays parametric.
    for (preset, polar, surface) in [
        ("model-3ft", "naca0012", "smooth"),
        ("lock-townend-6ft", "goe429", "rough"),
        ("prototype-30ft", "naca0015", "rough"),
    ] {
        let c = write(
            tmp.path(),
            &format!("{preset}.toml"),
            &BASE.replace("prototype-30ft", preset),
        );
        let table = dry_run(&c);
        assert_eq!(
            airfoil_table(&table),
            format!(
                "[airfoil]\nkind = \"shipped\"\nname = \"{polar}\"\nsurface = \"{surface}\"\n\
                 drag_offset = 0.0\n"
            ),
            "{preset}"
        );
    }
    let custom = resolved
        .replace("preset = \"prototype-30ft\"\n", "")
        .replace(
            "kind = \"shipped\"\nname = \"naca0015\"\nsurface = \"rough\"\ndrag_offset = 0.0\n",
            "",
        );
    assert!(!custom.contains("preset ="));
    let c = write(tmp.path(), "custom.toml", &custom);
    assert!(airfoil_table(&dry_run(&c)).starts_with("[airfoil]\nkind = \"parametric\"\n"));
    // The preset's shipped NACA 0015 (rough surface) autorotates a little faster than the
    // §12 section (about 383 against 375 rpm; the smooth surface, about 411 rpm): the §12
    // polar's c_d0 = 0.0087 lies between the smooth and rough c_d,min.
    let steady = write(
        tmp.path(),
        "steady.toml",
        &STEADY
            .replace("[airfoil]\nkind = \"parametric\"\n", "")
            .replace("min_rotor_speed_rpm = 330.0", "min_rotor_speed_rpm = 360.0")
            .replace("max_rotor_speed_rpm = 430.0", "max_rotor_speed_rpm = 440.0"),
    );
    let free = trim_json(&steady, &tmp.path().join("trim"), &[]);
    let rpm = num(&free["trim"]["rotor_speed_rpm"]);
    assert!((377.0..392.0).contains(&rpm), "{rpm}");
    let trimmed = fs::read_to_string(tmp.path().join("trim/config.resolved.toml")).unwrap();
    assert!(trimmed.contains("kind = \"shipped\"\nname = \"naca0015\"\n"));
}

/// `[airfoil] surface` picks the shipped polar's surface state; the preset's by default.
#[test]
fn shipped_surface_state_is_a_key() {
    let tmp = TempDir::new().unwrap();
    let with =
        |lines: &str| BASE.replace("[numerics]", &format!("[airfoil]\n{lines}\n\n[numerics]"));
    let smooth = write(tmp.path(), "smooth.toml", &with("surface = \"smooth\""));
    let rough = write(tmp.path(), "rough.toml", &with("kind = \"shipped\""));
    assert!(
        airfoil_table(&dry_run(&smooth)).contains("name = \"naca0015\"\nsurface = \"smooth\"\n")
    );
    assert!(airfoil_table(&dry_run(&rough)).contains("name = \"naca0015\"\nsurface = \"rough\"\n"));
    let (a, b) = (tmp.path().join("smooth"), tmp.path().join("rough"));
    assert_ok(&simulate(&smooth, &a));
    assert_ok(&simulate(&rough, &b));
    assert_ne!(
        fs::read(a.join("history.csv")).unwrap(),
        fs::read(b.join("history.csv")).unwrap()
    );
    // The rough section's drag slows the rotor (the 30 ft preset's default is rough).
    let last_rpm = |dir: &Path| -> f64 {
        let h = fs::read_to_string(dir.join("history.csv")).unwrap();
        let mut lines = h.lines();
        let col = lines
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == "rotor_speed_rpm")
            .unwrap();
        lines
            .last()
            .unwrap()
            .split(',')
            .nth(col)
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!(
        last_rpm(&b) < last_rpm(&a),
        "{} {}",
        last_rpm(&b),
        last_rpm(&a)
    );
}

#[test]
fn shipped_polars_are_named_in_any_spelling() {
    let tmp = TempDir::new().unwrap();
    let with = |name: &str| {
        BASE.replace(
            "[numerics]",
            &format!("[airfoil]\nkind = \"shipped\"\nname = \"{name}\"\n\n[numerics]"),
        )
    };
    let config = write(tmp.path(), "naca0012.toml", &with("NACA-0012"));
    let out = tmp.path().join("out");
    assert_ok(&simulate(&config, &out));
    check_outputs(&out, 3);
    let resolved = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    assert_eq!(
        airfoil_table(&resolved),
        "[airfoil]\nkind = \"shipped\"\nname = \"naca0012\"\nsurface = \"rough\"\ndrag_offset = 0.0\n"
    );
    // The written name reproduces the run byte for byte.
    let again = write(tmp.path(), "again.toml", &resolved);
    let out2 = tmp.path().join("again");
    assert_ok(&simulate(&again, &out2));
    for f in ["history.csv", "azimuth.csv", "summary.json"] {
        assert_eq!(
            fs::read(out.join(f)).unwrap(),
            fs::read(out2.join(f)).unwrap(),
            "{f}"
        );
    }
    for (given, canonical) in [("Göttingen 429", "goe429"), ("naca_0015", "naca0015")] {
        let c = write(tmp.path(), "alias.toml", &with(given));
        assert!(
            airfoil_table(&dry_run(&c)).contains(&format!("name = \"{canonical}\"")),
            "{given}"
        );
    }
}

#[test]
fn bad_shipped_airfoils_are_input_errors() {
    let tmp = TempDir::new().unwrap();
    let in_airfoil =
        |lines: &str| BASE.replace("[numerics]", &format!("[airfoil]\n{lines}\n\n[numerics]"));
    let line_of = |text: &str, needle: &str| {
        1 + text
            .lines()
            .position(|l| l.starts_with(needle))
            .unwrap_or_else(|| panic!("no `{needle}` in {text}"))
    };
    let resolved = dry_run(&write(tmp.path(), "base.toml", BASE));
    let no_preset = resolved.replace("preset = \"prototype-30ft\"\n", "");
    let cases: Vec<(&str, String, &str, Vec<&str>)> = vec![
        (
            "unknown name",
            in_airfoil("kind = \"shipped\"\nname = \"naca0018\""),
            "name = ",
            vec!["airfoil.name", "naca0012, naca0015, goe429"],
        ),
        (
            "name of another kind",
            in_airfoil("kind = \"parametric\"\nname = \"naca0012\""),
            "name = ",
            vec!["airfoil.name", "does not apply to kind = \"parametric\""],
        ),
        (
            "parametric key with the shipped default",
            in_airfoil("cd0 = 0.01"),
            "cd0 = ",
            vec![
                "airfoil.cd0",
                "kind = \"shipped\"",
                "set kind = \"parametric\"",
            ],
        ),
        (
            "unknown surface state",
            in_airfoil("kind = \"shipped\"\nsurface = \"eroded\""),
            "surface = ",
            vec!["airfoil.surface", "\"smooth\", \"rough\""],
        ),
        (
            "surface of another kind",
            in_airfoil("kind = \"parametric\"\nsurface = \"rough\""),
            "surface = ",
            vec!["airfoil.surface", "does not apply to kind = \"parametric\""],
        ),
        (
            "shipped without a name or preset",
            no_preset.replace("name = \"naca0015\"\n", ""),
            "[airfoil]",
            vec!["airfoil.name", "missing key"],
        ),
    ];
    for (what, text, at, needles) in cases {
        let config = write(tmp.path(), "bad.toml", &text);
        let o = simulate(&config, &tmp.path().join("out"));
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{what}: exit code\n{err}");
        let line = format!("(line {}", line_of(&text, at));
        // The report wraps long lines behind a `│` margin: compare the words.
        let words = err
            .replace('│', " ")
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        for needle in needles.iter().chain([&line.as_str()]) {
            assert!(
                words.contains(needle),
                "{what}: stderr lacks `{needle}`:\n{err}"
            );
        }
        assert!(!err.contains("panicked"), "{what}: panic\n{err}");
        if std::env::var_os("SHOW_ERRORS").is_some() {
            eprintln!("=== {what}\n{err}");
        }
    }
    // A shipped polar and extreme inputs: an answer, never a panic.
    for (old, new) in [
        ("rotor_speed_rpm = 380.0", "rotor_speed_rpm = 1e-300"),
        ("rotor_speed_rpm = 380.0", "rotor_speed_rpm = -380.0"),
        ("airspeed_m_s = 36.48", "airspeed_m_s = 1e300"),
        ("airspeed_m_s = 36.48", "airspeed_m_s = 0.0"),
        ("[rotor]", "[rotor]\nchord_m = 1e-300"),
        ("[rotor]", "[rotor]\nradius_m = 99.0"),
        ("[rotor]", "[atmosphere]\naltitude_m = 20000.0\n\n[rotor]"),
        (
            "[rotor]",
            "[atmosphere]\ndensity_kg_m3 = 1e-300\nkinematic_viscosity_m2_s = 1.0\n\n[rotor]",
        ),
    ] {
        let config = write(tmp.path(), "extreme.toml", &BASE.replace(old, new));
        let o = simulate(&config, &tmp.path().join("extreme"));
        assert!(
            matches!(o.status.code(), Some(0..=2)),
            "{new}: {}",
            stderr(&o)
        );
        assert!(!stderr(&o).contains("panicked"), "{new}: {}", stderr(&o));
    }
}

#[test]
fn presets_show_blocks_simulate_like_the_presets() {
    let tmp = TempDir::new().unwrap();
    let rest =
        "\n[numerics]\nsettle_revs = 1\nstep_deg = 2.0\n\n[initial]\nrotor_speed_rpm = 400.0\n\n\
                [maneuver]\nduration_s = 0.05\nairspeed_m_s = 20.0\nshaft_angle_deg = 8.0\n\
                collective_deg = 2.0\n";
    for (preset, polar) in [
        ("model-3ft", "naca0012"),
        ("lock-townend-6ft", "goe429"),
        ("prototype-30ft", "naca0015"),
    ] {
        let o = autorotor(&["presets", "--show", preset]);
        assert_ok(&o);
        let block = stdout(&o);
        assert_eq!(
            airfoil_table(&block).lines().take(3).collect::<Vec<_>>(),
            [
                "[airfoil]",
                "kind = \"shipped\"",
                &format!("name = \"{polar}\"")
            ],
            "{block}"
        );
        assert!(block.contains("# kind = \"parametric\""), "{block}");
        let shown = write(
            tmp.path(),
            &format!("{preset}-shown.toml"),
            &format!("{block}{rest}"),
        );
        let named = write(
            tmp.path(),
            &format!("{preset}-named.toml"),
            &format!("preset = \"{preset}\"\n{rest}"),
        );
        let (a, b) = (
            tmp.path().join(format!("{preset}-a")),
            tmp.path().join(format!("{preset}-b")),
        );
        assert_ok(&simulate(&shown, &a));
        assert_ok(&simulate(&named, &b));
        let resolved = fs::read_to_string(a.join("config.resolved.toml")).unwrap();
        assert!(resolved.contains(&format!("kind = \"shipped\"\nname = \"{polar}\"\n")));
        for f in ["history.csv", "azimuth.csv"] {
            assert_eq!(
                fs::read(a.join(f)).unwrap(),
                fs::read(b.join(f)).unwrap(),
                "{preset}: {f} of the --show block differs from the preset's"
            );
        }
        let o = autorotor(&["presets"]);
        assert!(
            stdout(&o).contains(&format!("kind = \"shipped\", name = \"{polar}\"")),
            "{}",
            stdout(&o)
        );
    }
}

// ---- airfoil commands: show, convert, extend, plot --------------------------

/// `autorotor airfoil ARGS…`.
fn airfoil(args: &[&str]) -> Output {
    autorotor(&[&["airfoil"][..], args].concat())
}

/// An input error: exit code 2, `needle` in the message, no panic.
fn assert_input_error(o: &Output, needle: &str, what: &str) {
    let err = stderr(o);
    // miette wraps long messages: compare the words, without its gutter.
    let words = err
        .replace('│', " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert_eq!(o.status.code(), Some(2), "{what}: exit code\n{err}");
    assert!(
        words.contains(needle),
        "{what}: stderr lacks `{needle}`:\n{err}"
    );
    assert!(!err.contains("panicked"), "{what}: panic\n{err}");
    if std::env::var_os("SHOW_ERRORS").is_some() {
        eprintln!("=== {what}\n{err}");
    }
}

/// The rows (α, cl, cd, cm) at Reynolds number `re` of a polar CSV with a `re` column.
fn polar_rows(text: &str, re: f64) -> Vec<[f64; 4]> {
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (i_re, i_a, i_cl, i_cd, i_cm) =
        (col("re"), col("alpha_deg"), col("cl"), col("cd"), col("cm"));
    lines
        .map(|l| {
            l.split(',')
                .map(|c| c.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
        .filter(|v| (v[i_re] - re).abs() <= 1e-9 * re)
        .map(|v| [v[i_a], v[i_cl], v[i_cd], v[i_cm]])
        .collect()
}

fn assert_rows_close(a: &[[f64; 4]], b: &[[f64; 4]], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: row count");
    assert!(!a.is_empty(), "{what}: no rows");
    for (x, y) in a.iter().zip(b) {
        assert!((x[0] - y[0]).abs() < 1e-9, "{what}: α {} vs {}", x[0], y[0]);
        for k in 1..4 {
            assert!(
                (x[k] - y[k]).abs() <= tol,
                "{what}: at α = {}: {x:?} vs {y:?}",
                x[0]
            );
        }
    }
}

const ATTACHED: &str = "tests/fixtures/attached_polar.csv";

#[test]
fn airfoil_show_summarises_sections_and_reports_bad_files() {
    let o = airfoil(&["show", "naca0015"]);
    assert_ok(&o);
    let text = stdout(&o);
    assert!(
        text.contains(
            "Reynolds numbers: 1e4, 2e4, 3e4, 4e4, 5e4, 1e5, 2e5, 3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7"
        ),
        "{text}"
    );
    assert!(
        text.contains("lift slope [1/rad]") && text.contains("360° table"),
        "{text}"
    );
    // The attached-flow row at Re = 10⁶: a lift slope near 2π, stall in the high teens.
    let row: Vec<&str> = text
        .lines()
        .find(|l| l.split_whitespace().next() == Some("1e6"))
        .expect("a row for Re 1e6")
        .split_whitespace()
        .collect();
    let slope: f64 = row[1].parse().unwrap();
    let stall: f64 = row[4].parse().unwrap();
    assert!((5.5..7.0).contains(&slope), "{slope}");
    assert!((14.0..20.0).contains(&stall), "{stall}");

    // One Re, interpolated between two of the table's.
    let o = airfoil(&["show", "naca0015", "--re", "3e6"]);
    assert_ok(&o);
    assert!(
        stdout(&o).contains("Reynolds numbers: 3e6 (1 polar of the 13"),
        "{}",
        stdout(&o)
    );

    // The rough surface state of a shipped section: NAME:rough.
    let o = airfoil(&["show", "naca0015:rough"]);
    assert_ok(&o);
    assert!(stdout(&o).contains("NACA 0015 (rough)"), "{}", stdout(&o));
    assert_ne!(stdout(&o), text);
    assert_eq!(airfoil(&["show", "naca0015:wet"]).status.code(), Some(2));

    // Other formats: XFOIL (attached only), C81 (Re given), AeroDyn.
    let fixtures = Path::new(ROOT).join("crates/autorotor-core/tests/fixtures/airfoils");
    let xfoil = fixtures.join("naca0012_re1e6.xfoil");
    let o = airfoil(&["show", path_str(&xfoil)]);
    assert_ok(&o);
    assert!(stdout(&o).contains("attached flow only"), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("Calculated polar for: NACA 0012"),
        "{}",
        stdout(&o)
    );
    let c81 = fixtures.join("two_mach.c81");
    let o = airfoil(&["show", path_str(&c81), "--re", "2e6", "--mach", "0.5"]);
    assert_ok(&o);
    assert!(stdout(&o).contains("Mach 0.5 column"), "{}", stdout(&o));
    assert_ok(&airfoil(&[
        "show",
        path_str(&fixtures.join("two_tables.aerodyn.dat")),
    ]));

    // Bad input: exit code 2, the line of a malformed file, the flag that is missing.
    let tmp = TempDir::new().unwrap();
    let bad = write(
        tmp.path(),
        "bad.csv",
        "alpha_deg,cl,cd\n0,0,0.01\n90,x,1.0\n180,0,0.02\n",
    );
    let o = airfoil(&["show", path_str(&bad), "--re", "1e6"]);
    assert_input_error(&o, "line 3", "malformed CSV");
    assert!(
        stderr(&o).contains("bad.csv") && stderr(&o).contains("'x'"),
        "{}",
        stderr(&o)
    );
    let bad_ad = write(
        tmp.path(),
        "bad.dat",
        "\"DEFAULT\" InterpOrd\n1 NumTabs\n1.0 Re\n3 NumAlf\n-180 0 0.02\n0 0 0.01\n",
    );
    assert_input_error(
        &airfoil(&["show", path_str(&bad_ad)]),
        "line 7",
        "short AeroDyn",
    );
    assert_input_error(
        &airfoil(&["show", path_str(&bad)]),
        "--re",
        "CSV without Re",
    );
    assert_input_error(
        &airfoil(&["show", path_str(&c81)]),
        "--re",
        "C81 without Re",
    );
    assert_input_error(&airfoil(&["show", "naca0018"]), "naca0012", "unknown name");
    assert_input_error(
        &airfoil(&["show", "naca0015", "--re", "2e7"]),
        "outside the table's range",
        "Re out of range",
    );
    assert_input_error(
        &airfoil(&["show", ATTACHED, "--re", "5e5", "--mach", "0.3"]),
        "--mach",
        "--mach on a CSV",
    );
    let txt = write(tmp.path(), "polar.txt", "some text\n");
    assert_input_error(
        &airfoil(&["show", path_str(&txt)]),
        "--format",
        "unknown format",
    );
    assert_input_error(
        &airfoil(&["show", "naca0015", "--re", "0"]),
        "--re",
        "bad --re",
    );
    for args in [&["airfoil", "--help"][..], &["airfoil", "plot", "--help"]] {
        let o = autorotor(args);
        assert_ok(&o);
        assert!(stdout(&o).contains("Exit codes"), "{args:?}");
    }
}

#[test]
fn airfoil_convert_round_trips() {
    let tmp = TempDir::new().unwrap();
    let p = |name: &str| tmp.path().join(name);
    // Shipped NACA 0012 → AeroDyn → CSV: the original polars, number for number.
    assert_ok(&airfoil(&[
        "convert",
        "naca0012",
        "--to",
        "aerodyn",
        "--out",
        path_str(&p("n12.dat")),
    ]));
    let o = airfoil(&[
        "convert",
        path_str(&p("n12.dat")),
        "--to",
        "csv",
        "--out",
        path_str(&p("n12.csv")),
    ]);
    assert_ok(&o);
    assert!(stdout(&o).contains("13 polars"), "{}", stdout(&o));
    let shipped = fs::read_to_string(
        Path::new(ROOT).join("crates/autorotor-core/data/airfoils/naca0012.csv"),
    )
    .unwrap();
    let back = fs::read_to_string(p("n12.csv")).unwrap();
    assert!(
        back.contains("the shipped section naca0012"),
        "provenance kept"
    );
    for re in [5e4, 1e6, 1e7] {
        assert_rows_close(
            &polar_rows(&back, re),
            &polar_rows(&shipped, re),
            1e-12,
            "via AeroDyn",
        );
    }

    // One Re as CSV → C81 → CSV: equal within C81's printed precision (4 decimals).
    assert_ok(&airfoil(&[
        "convert",
        "naca0012",
        "--re",
        "1e6",
        "--to",
        "csv",
        "--out",
        path_str(&p("one.csv")),
    ]));
    assert_ok(&airfoil(&[
        "convert",
        path_str(&p("one.csv")),
        "--to",
        "c81",
        "--out",
        path_str(&p("one.c81")),
    ]));
    let c81 = fs::read_to_string(p("one.c81")).unwrap();
    // The title: the input's name and the Reynolds number (C81 has no Re field).
    assert!(c81.starts_with("one RE=1e6 "), "{}", &c81[..80]);
    assert_ok(&airfoil(&[
        "convert",
        path_str(&p("one.c81")),
        "--re",
        "1e6",
        "--to",
        "csv",
        "--out",
        path_str(&p("c81.csv")),
    ]));
    let one = fs::read_to_string(p("one.csv")).unwrap();
    let via = fs::read_to_string(p("c81.csv")).unwrap();
    assert_rows_close(
        &polar_rows(&via, 1e6),
        &polar_rows(&one, 1e6),
        5e-5 + 1e-12,
        "via C81",
    );

    // C81 holds one Re; a partial polar needs --extend; the input is never overwritten.
    assert_input_error(
        &airfoil(&[
            "convert",
            "naca0012",
            "--to",
            "c81",
            "--out",
            path_str(&p("x.c81")),
        ]),
        "--re",
        "C81 from 9 Re",
    );
    let out = p("attached.dat");
    assert_input_error(
        &airfoil(&[
            "convert",
            ATTACHED,
            "--re",
            "5e5",
            "--to",
            "aerodyn",
            "--out",
            path_str(&out),
        ]),
        "--extend",
        "partial polar to AeroDyn",
    );
    assert!(!out.exists());
    assert_input_error(
        &airfoil(&[
            "convert",
            "naca0012",
            "--to",
            "csv",
            "--cd-max",
            "1.8",
            "--out",
            path_str(&out),
        ]),
        "--extend",
        "extension option without --extend",
    );
    assert_input_error(
        &airfoil(&[
            "convert",
            path_str(&p("one.csv")),
            "--to",
            "csv",
            "--out",
            path_str(&p("one.csv")),
        ]),
        "input file",
        "overwriting the input",
    );
    let o = airfoil(&[
        "convert",
        ATTACHED,
        "--re",
        "5e5",
        "--to",
        "aerodyn",
        "--extend",
        "--out",
        path_str(&out),
    ]);
    assert_ok(&o);
    assert!(
        stdout(&o).contains("stall -13°") && stdout(&o).contains("14°"),
        "{}",
        stdout(&o)
    );
    let o = airfoil(&["show", path_str(&out)]);
    assert_ok(&o);
    assert!(stdout(&o).contains("360° table"), "{}", stdout(&o));
}

#[test]
fn airfoil_extend_makes_a_full_table() {
    let tmp = TempDir::new().unwrap();
    let o = airfoil(&["show", ATTACHED, "--re", "5e5"]);
    assert_ok(&o);
    assert!(stdout(&o).contains("attached flow only"), "{}", stdout(&o));

    let ext = tmp.path().join("out/extended.csv");
    let o = airfoil(&["extend", ATTACHED, "--re", "5e5", "--out", path_str(&ext)]);
    assert_ok(&o);
    assert!(
        stdout(&o).contains("Re 5e5: stall -13° (cl -1.16) and 14° (cl 1.26)"),
        "{}",
        stdout(&o)
    );
    let text = fs::read_to_string(&ext).unwrap();
    assert!(text.starts_with("# "), "provenance header");
    assert!(text.contains("\nre,alpha_deg,cl,cd,cm\n"), "our CSV");
    // It loads as a full table: `show` says so, with the flat-plate values.
    let o = airfoil(&["show", path_str(&ext)]);
    assert_ok(&o);
    let summary = stdout(&o);
    assert!(
        summary.contains("-180° … 180°") && summary.contains("360° table"),
        "{summary}"
    );
    let deep = summary
        .lines()
        .rev()
        .find(|l| l.trim_start().starts_with("5e5"))
        .unwrap()
        .to_string();
    assert!(
        deep.split_whitespace().nth(1) == Some("2.000"),
        "cd(90°): {deep}"
    );
    // The attached data are kept: the same rows between the stall angles.
    let rows = polar_rows(&text, 5e5);
    let at = |a: f64| rows.iter().find(|r| (r[0] - a).abs() < 1e-9).unwrap();
    assert_eq!(at(4.0)[1], 0.42);
    assert_eq!(at(-12.5)[2], 0.01431);

    // Options, the XFOIL fixture, and refusals.
    let o = airfoil(&[
        "extend",
        ATTACHED,
        "--re",
        "5e5",
        "--cd-max",
        "1.8",
        "--flat-plate-deg",
        "90",
        "--stall-deg",
        "-12:12",
        "--out",
        path_str(&ext),
    ]);
    assert_ok(&o);
    let o = airfoil(&["show", path_str(&ext)]);
    assert!(stdout(&o).contains("1.800"), "{}", stdout(&o));
    let xfoil =
        Path::new(ROOT).join("crates/autorotor-core/tests/fixtures/airfoils/naca0012_re1e6.xfoil");
    assert_ok(&airfoil(&[
        "extend",
        path_str(&xfoil),
        "--out",
        path_str(&tmp.path().join("x.csv")),
    ]));
    assert_input_error(
        &airfoil(&[
            "extend",
            "naca0012",
            "--out",
            path_str(&tmp.path().join("n.csv")),
        ]),
        "--attached-range-deg",
        "extending a 360° table",
    );
    assert_ok(&airfoil(&[
        "extend",
        "naca0012",
        "--re",
        "1e6",
        "--attached-range-deg",
        "-15:15",
        "--out",
        path_str(&tmp.path().join("n.csv")),
    ]));
    assert_input_error(
        &airfoil(&[
            "extend",
            ATTACHED,
            "--re",
            "5e5",
            "--out",
            path_str(&tmp.path().join("e.dat")),
        ]),
        "*.csv",
        "extend to a non-CSV name",
    );
    assert_input_error(
        &airfoil(&[
            "extend",
            ATTACHED,
            "--re",
            "5e5",
            "--stall-deg",
            "-40:40",
            "--out",
            path_str(&ext),
        ]),
        "stall",
        "stall outside the data",
    );
}

#[test]
fn airfoil_plot_writes_png_svg_and_the_csv_behind_them() {
    let tmp = TempDir::new().unwrap();
    let p = |name: &str| tmp.path().join(name);
    for name in ["a.png", "b.png"] {
        let o = airfoil(&["plot", "naca0015", "--out", path_str(&p(name))]);
        assert_ok(&o);
        assert!(
            stdout(&o).contains("Re 1e4, 5e4, 7e5, 1e7"),
            "{}",
            stdout(&o)
        );
    }
    let png = fs::read(p("a.png")).unwrap();
    assert!(png.len() > 10_000);
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    assert_eq!(
        png,
        fs::read(p("b.png")).unwrap(),
        "PNG differs between runs"
    );
    let csv = fs::read_to_string(p("a.csv")).unwrap();
    assert_eq!(
        csv,
        fs::read_to_string(p("b.csv")).unwrap(),
        "CSV differs between runs"
    );
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[0], "alpha_deg");
    assert_eq!(header.len(), 1 + 2 * 4);
    assert!(
        header[1..]
            .iter()
            .all(|c| c.starts_with("cl_re_") || c.starts_with("cd_re_")),
        "{header:?}"
    );
    assert!(header.contains(&"cd_re_7e5"));
    assert_no_nan_or_inf(&csv, "plot CSV");
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[1].starts_with("-180,") && lines.last().unwrap().starts_with("180,"));
    assert!(lines.iter().all(|l| l.split(',').count() == header.len()));

    // SVG, chosen Reynolds numbers (one interpolated) and a range.
    for name in ["s.svg", "t.svg"] {
        assert_ok(&airfoil(&[
            "plot",
            "naca0015",
            "--re",
            "1e6,3e6",
            "--range",
            "-20:20",
            "--out",
            path_str(&p(name)),
        ]));
    }
    let svg = fs::read_to_string(p("s.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    for label in [
        "NACA 0015",
        "angle of attack α [deg]",
        "lift coefficient c_l",
        "drag coefficient c_d",
        "Re = 3 × 10⁶",
    ] {
        assert!(svg.contains(label), "SVG lacks `{label}`");
    }
    assert_eq!(
        svg,
        fs::read_to_string(p("t.svg")).unwrap(),
        "SVG differs between runs"
    );
    let csv = fs::read_to_string(p("s.csv")).unwrap();
    assert!(
        csv.starts_with("alpha_deg,cl_re_1e6,cd_re_1e6,cl_re_3e6,cd_re_3e6\n-20,"),
        "{csv}"
    );
    assert!(csv.trim_end().lines().last().unwrap().starts_with("20,"));

    // A file with one polar; refusals.
    assert_ok(&airfoil(&[
        "plot",
        ATTACHED,
        "--re",
        "5e5",
        "--out",
        path_str(&p("att.png")),
    ]));
    assert_input_error(
        &airfoil(&["plot", "naca0015", "--out", path_str(&p("x.jpg"))]),
        "PNG or SVG",
        "jpg",
    );
    assert_input_error(
        &airfoil(&[
            "plot",
            "naca0015",
            "--range",
            "30:10",
            "--out",
            path_str(&p("r.png")),
        ]),
        "--range",
        "reversed range",
    );
    assert_input_error(
        &airfoil(&[
            "plot",
            ATTACHED,
            "--re",
            "5e5,1e6",
            "--out",
            path_str(&p("two.png")),
        ]),
        "one --re",
        "two Re for a file without Re",
    );
    let copy = p("att2.csv");
    fs::copy(Path::new(ROOT).join(ATTACHED), &copy).unwrap();
    assert_input_error(
        &airfoil(&[
            "plot",
            path_str(&copy),
            "--re",
            "5e5",
            "--out",
            path_str(&p("att2.png")),
        ]),
        "input file",
        "CSV beside the plot over the input",
    );
    assert!(!p("att2.png").exists());
}

// ---- teetering hub ----------------------------------------------------------

/// A small two-blade teetering rotor in a pushover-like dip of the shaft
/// angle (uniform 10.4 kg blades, R 3.8 m).
const TEETER: &str = r#"
[rotor]
hub = "teetering"
blades = 2
radius_m = 3.8
chord_m = 0.2
root_cutout_m = 0.5
flap_inertia_kg_m2 = 50.0
blade_weight_moment_nm = 194.0
polar_inertia_kg_m2 = 110.0
undersling_m = 0.08
precone_deg = 2.0
teeter_stop_deg = 6.0

[airfoil]
kind = "parametric"

[numerics]
settle_revs = 2

[initial]
rotor_speed_rpm = 350.0
flap_deg = 2.0

[maneuver]
duration_s = 1.5
airspeed_m_s = 30.0
collective_deg = 2.5
shaft_angle_deg = { dip = { base = 6.0, depth = 6.0, start_s = 0.3, down_s = 0.3, hold_s = 0.2, up_s = 0.3 } }
"#;

/// The teetering hub's bad inputs: each names its key (and what it conflicts with).
#[test]
fn teetering_hub_bad_input_names_the_key() {
    let tmp = TempDir::new().unwrap();
    let rotor = |lines: &str| TEETER.replace("[rotor]\n", &format!("[rotor]\n{lines}\n"));
    let replace = |from: &str, to: &str| {
        assert!(TEETER.contains(from), "{from}");
        TEETER.replace(from, to)
    };
    let articulated = BASE.replace("[rotor]\n", "[rotor]\nprecone_deg = 2.0\n");
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "three blades",
            replace("blades = 2", "blades = 3"),
            vec!["rotor.blades", "rotor.hub", "2 blades"],
        ),
        (
            "hinge offset",
            rotor("hinge_offset_m = 0.1"),
            vec!["rotor.hinge_offset_m", "rotor.hub", "0 m"],
        ),
        (
            "undersling ≥ R",
            replace("undersling_m = 0.08", "undersling_m = -3.8"),
            vec!["rotor.undersling_m", "|u| < rotor.radius_m = 3.8 m"],
        ),
        (
            "stops inside ±0.5°",
            replace("teeter_stop_deg = 6.0", "teeter_stop_deg = 0.3"),
            vec!["rotor.teeter_stop_deg", "0.3°", "≥ 0.5° and ≤ 90°"],
        ),
        (
            "stops beyond 90°",
            replace("teeter_stop_deg = 6.0", "teeter_stop_deg = 95.0"),
            vec!["rotor.teeter_stop_deg", "≥ 0.5° and ≤ 90°"],
        ),
        (
            "precone beyond 60°",
            replace("precone_deg = 2.0", "precone_deg = 61.0"),
            vec!["rotor.precone_deg", "≤ 60°"],
        ),
        (
            "negative spring",
            rotor("teeter_spring_nm_rad = -1.0"),
            vec!["rotor.teeter_spring_nm_rad", "N·m/rad"],
        ),
        (
            "flap stop angle",
            rotor("flap_stop_up_deg = 20.0"),
            vec!["rotor.flap_stop_up_deg", "teeter_stop_deg"],
        ),
        (
            "flap stops on",
            rotor("flap_stops = true"),
            vec!["rotor.flap_stops", "teeter_stop_deg"],
        ),
        (
            "stop stiffness without stops",
            replace(
                "teeter_stop_deg = 6.0",
                "teeter_stop_stiffness_nm_rad = 1e6",
            ),
            vec![
                "rotor.teeter_stop_stiffness_nm_rad",
                "rotor.teeter_stop_deg",
            ],
        ),
        (
            "teeter key on an articulated hub",
            articulated,
            vec!["rotor.precone_deg", "hub = \"teetering\""],
        ),
        (
            "unknown hub",
            replace("hub = \"teetering\"", "hub = \"teeter\""),
            vec!["rotor.hub", "\"teetering\""],
        ),
    ];
    for (name, text, needles) in cases {
        let config = write(tmp.path(), "bad.toml", &text);
        let o = simulate(&config, &tmp.path().join("out"));
        let err = stderr_joined(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: exit code\n{err}");
        for needle in needles {
            assert!(
                err.contains(needle),
                "{name}: stderr lacks `{needle}`:\n{err}"
            );
        }
        assert!(err.contains("line"), "{name}: no line number:\n{err}");
        assert!(!err.contains("panicked"), "{name}: panic\n{err}");
        if std::env::var_os("SHOW_ERRORS").is_some() {
            eprintln!("=== {name}\n{}", stderr(&o));
        }
    }
    // flap_stops = false is what a teetering hub has: accepted.
    let config = write(tmp.path(), "ok.toml", &rotor("flap_stops = false"));
    assert_ok(&autorotor(&["simulate", "--dry-run", path_str(&config)]));
}

/// The steady commands trim a teetering hub (the pair's half-revolution
/// periodic trim): the example's free autorotation is a stable equilibrium
/// with a small periodicity residual, and the other steady commands run on
/// the small teetering rotor.
#[test]
fn steady_commands_trim_a_teetering_hub() {
    let tmp = TempDir::new().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/teetering_pushover.toml");
    let out = tmp.path().join("trim");
    let r = autorotor(&["trim", path_str(&example), "--out", path_str(&out)]);
    assert!(r.status.success(), "{}", stderr_joined(&r));
    let trim = json_file(&out.join("trim.json"));
    assert_eq!(trim["equilibrium"]["stability"], "stable", "{trim}");
    let rpm = num(&trim["equilibrium"]["rotor_speed_rpm"]);
    // The example's own autorotation at α_s = 3° (about 340 rpm in a 25 s run).
    assert!((320.0..350.0).contains(&rpm), "{rpm} rpm");
    assert!(
        num(&trim["trim"]["periodicity_residual_rad"]) < 1e-9,
        "{trim}"
    );
    assert!(num(&trim["trim"]["net_torque_nm"]).abs() < 1e-3, "{trim}");
    // The pair's blades are each other's half a revolution on: no even harmonics.
    assert!(num(&trim["trim"]["a2_deg"]).abs() < 1e-9, "{trim}");

    let config = write(tmp.path(), "teeter.toml", TEETER);
    let c = path_str(&config);
    let o = tmp.path().join("steady");
    let o = path_str(&o);
    for args in [vec!["torque-curve", c, "--out", o], vec!["hump", c]] {
        let r = autorotor(&args);
        let err = stderr_joined(&r);
        assert!(r.status.success(), "{args:?}\n{err}");
        assert!(!err.contains("panicked"), "{args:?}\n{err}");
    }

    // Trim to weight (issue 12): the lift of the example's autorotation at 3°,
    // asked for from a file that says 4°, gives back 3° (1e-6°).
    let lift = num(&trim["trim"]["lift_n"]);
    let text = fs::read_to_string(&example).unwrap();
    let at4 = write(
        tmp.path(),
        "at4.toml",
        &text.replace("base = 3.0,", "base = 4.0,"),
    );
    let by_lift = trim_json(
        &at4,
        &tmp.path().join("lift"),
        &["--lift-n", &lift.to_string(), "--range", "0:8"],
    );
    let alpha = num(&by_lift["solved"]["value"]);
    assert!((alpha - 3.0).abs() < 1e-6, "α_s = {alpha}");
    assert!((num(&by_lift["trim"]["lift_n"]) - lift).abs() < 1e-6 * lift);
}

/// The `autogyro-8m4` preset (a real two-blade teetering rotor, docs/theory.md
/// §17.8) in `examples/autogyro_level_flight.toml`: trimmed to the 450 kg MTOW
/// at 30 and 40 m/s, the free autorotation carries the weight (1e-6) at a
/// positive shaft angle that falls with speed, inside the research note's
/// estimate for cruise, 350–420 rpm (docs/research/teetering_rotors.md §1, an
/// estimate [E], not a measurement), with the coning the precone (2.4°) and the
/// teeter amplitude inside the ±7° stops. Measured: 401.6 rpm at 7.00°, 407.0 rpm
/// at 4.28°; teeter 1.85°, 2.26°.
#[test]
fn autogyro_preset_trims_to_weight_in_the_estimated_rpm_band() {
    let tmp = TempDir::new().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/autogyro_level_flight.toml");
    let text = fs::read_to_string(&example).unwrap();
    let weight_n = 450.0 * 9.80665;
    let mut last: Option<(f64, f64)> = None;
    for v in [30, 40] {
        let config = write(
            tmp.path(),
            &format!("v{v}.toml"),
            &text.replace("airspeed_m_s = 30.0", &format!("airspeed_m_s = {v}.0")),
        );
        let t = trim_json(
            &config,
            &tmp.path().join(format!("v{v}")),
            &["--load-factor", "1"],
        );
        assert_eq!(t["preset"], "autogyro-8m4", "{t}");
        assert_eq!(t["equilibrium"]["stability"], "stable", "{t}");
        let trim = &t["trim"];
        assert!(
            (num(&trim["lift_n"]) - weight_n).abs() < 1e-6 * weight_n,
            "{t}"
        );
        let rpm = num(&trim["rotor_speed_rpm"]);
        let alpha = num(&t["solved"]["value"]);
        assert!((350.0..=420.0).contains(&rpm), "{v} m/s: {rpm} rpm");
        assert!(alpha > 0.0 && alpha < 15.0, "{v} m/s: α_s = {alpha}°");
        assert!((num(&trim["a0_deg"]) - 2.4).abs() < 1e-9, "{t}");
        let teeter_deg = num(&trim["a1_deg"]).hypot(num(&trim["b1_deg"]));
        assert!(
            teeter_deg > 0.5 && teeter_deg < 7.0,
            "{v} m/s: teeter {teeter_deg}°"
        );
        assert!(num(&trim["periodicity_residual_rad"]) < 1e-9, "{t}");
        if let Some((rpm0, alpha0)) = last {
            assert!(alpha < alpha0 && rpm > rpm0, "{v} m/s: {alpha}° {rpm} rpm");
        }
        last = Some((rpm, alpha));
    }
}

/// A teetering hub's initial state from `initial.flap_deg` and
/// `initial.flap_rate_deg_s` (docs/theory.md §17.1): the teeter angle and rate
/// are half the blades' differences, (β_1 − β_2)/2; each blade then starts at
/// precone ± β_T, so the blades' mean is not a state and a number (all blades)
/// gives β_T = 0 whatever its value.
#[test]
fn teetering_initial_teeter_is_half_the_blades_difference() {
    let tmp = TempDir::new().unwrap();
    let first_row = |name: &str, flap: &str, rate: &str| {
        let text = TEETER
            .replace("settle_revs = 2", "settle_revs = 0")
            .replace(
                "flap_deg = 2.0",
                &format!("flap_deg = {flap}\nflap_rate_deg_s = {rate}"),
            );
        let config = write(tmp.path(), &format!("{name}.toml"), &text);
        let out = tmp.path().join(name);
        assert_ok(&simulate(&config, &out));
        let history = fs::read_to_string(out.join("history.csv")).unwrap();
        let mut lines = history.lines();
        let header = lines.next().unwrap().to_string();
        let v: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|c| c.parse().unwrap())
            .collect();
        let at = |col: &str| v[column(&header, col)];
        (
            at("t_s"),
            at("teeter_deg"),
            at("teeter_rate_deg_s"),
            at("beta_1_deg"),
            at("beta_2_deg"),
        )
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
    // Precone 2°: blades at 3.5° and 0.5° are the beam teetered by 1.5°.
    let (t, teeter, rate, b1, b2) = first_row("pair", "[3.5, 0.5]", "[20.0, -20.0]");
    assert_eq!(t, 0.0);
    assert!(close(teeter, 1.5) && close(rate, 20.0), "{teeter} {rate}");
    assert!(close(b1, 3.5) && close(b2, 0.5), "{b1} {b2}");
    // Mean 4° with the same difference: the same state (the mean is the precone).
    let (_, teeter, _, b1, b2) = first_row("mean", "[5.5, 2.5]", "20.0");
    assert!(
        close(teeter, 1.5) && close(b1, 3.5) && close(b2, 0.5),
        "{teeter} {b1} {b2}"
    );
    // A number: no teeter, both blades at the precone.
    let (_, teeter, rate, b1, b2) = first_row("all", "5.0", "10.0");
    assert!(close(teeter, 0.0) && close(rate, 0.0), "{teeter} {rate}");
    assert!(close(b1, 2.0) && close(b2, 2.0), "{b1} {b2}");
}

/// `model.flap_equation = "simple"` does not apply to a teetering hub (its
/// teeter equation is always the full one, docs/theory.md §17.3): accepted,
/// and the trim is the same bit for bit (the key text says so).
#[test]
fn teetering_hub_ignores_the_simple_flap_equation() {
    let tmp = TempDir::new().unwrap();
    let full = write(tmp.path(), "full.toml", TEETER);
    let simple = write(
        tmp.path(),
        "simple.toml",
        &format!("{TEETER}\n[model]\nflap_equation = \"simple\"\n"),
    );
    let a = trim_json(&full, &tmp.path().join("full"), &["--rpm", "350"]);
    let b = trim_json(&simple, &tmp.path().join("simple"), &["--rpm", "350"]);
    assert_eq!(a["trim"], b["trim"]);
}

/// Index of `name` in a CSV header line.
fn column(header: &str, name: &str) -> usize {
    header
        .trim()
        .split(',')
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {header}"))
}

/// A teetering run: the teeter columns, β_1 = β_p + β_T and β_2 = β_p − β_T,
/// the teeter summary, and a resolved file with the teeter keys that
/// reproduces the run byte for byte.
#[test]
fn teetering_run_writes_the_teeter_and_reproduces() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "teeter.toml", TEETER);
    let out = tmp.path().join("out");
    assert_ok(&simulate(&config, &out));
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    let mut lines = history.lines();
    let header = lines.next().unwrap();
    assert_units_in_header(header);
    let (b1, b2) = (column(header, "beta_1_deg"), column(header, "beta_2_deg"));
    let (t, tr) = (
        column(header, "teeter_deg"),
        column(header, "teeter_rate_deg_s"),
    );
    let (r1, r2) = (
        column(header, "beta_dot_1_deg_s"),
        column(header, "beta_dot_2_deg_s"),
    );
    assert!(!header.contains("beta_3_deg"));
    let mut max_teeter = 0.0f64;
    let mut rows = 0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
        assert!(
            close(v[b1], 2.0 + v[t]),
            "β_1 {} vs β_p + β_T {}",
            v[b1],
            2.0 + v[t]
        );
        assert!(
            close(v[b2], 2.0 - v[t]),
            "β_2 {} vs β_p − β_T {}",
            v[b2],
            2.0 - v[t]
        );
        assert!(close(v[r1], v[tr]) && close(v[r2], -v[tr]));
        max_teeter = max_teeter.max(v[t].abs());
        rows += 1;
    }
    assert!(rows > 100);
    assert!(max_teeter > 0.1, "the rotor does not teeter: {max_teeter}");

    let summary = json_file(&out.join("summary.json"));
    assert_eq!(summary["complete"], true);
    let teeter = &summary["teeter"];
    assert!(num(&teeter["max_deg"]) >= num(&teeter["min_deg"]));
    assert_eq!(teeter["stop_contact"], summary["stop_contact"]);

    let resolved_text = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    let resolved: toml::Table = resolved_text.parse().unwrap();
    let r = &resolved["rotor"];
    assert_eq!(r["hub"].as_str(), Some("teetering"));
    for key in [
        "undersling_m",
        "precone_deg",
        "delta3_deg",
        "teeter_stop_deg",
        "teeter_stop_stiffness_nm_rad",
        "teeter_stop_damping_nm_s_rad",
        "teeter_spring_nm_rad",
        "teeter_damper_nm_s_rad",
    ] {
        assert!(r.get(key).is_some(), "resolved [rotor] lacks {key}");
    }
    assert!(r.get("flap_stops").is_none());
    let again = tmp.path().join("again");
    assert_ok(&simulate(&out.join("config.resolved.toml"), &again));
    for f in OUTPUT_FILES {
        assert_eq!(
            fs::read(out.join(f)).unwrap(),
            fs::read(again.join(f)).unwrap(),
            "{f} differs when re-run from the resolved file"
        );
    }
}

/// An articulated rotor's outputs have no teeter keys or columns.
#[test]
fn articulated_outputs_have_no_teeter() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "base.toml", BASE);
    let out = tmp.path().join("out");
    assert_ok(&simulate(&config, &out));
    let resolved = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    for key in ["hub", "undersling", "precone", "delta3", "teeter"] {
        assert!(
            !resolved.contains(key),
            "articulated resolved TOML has `{key}`:\n{resolved}"
        );
    }
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(!history.lines().next().unwrap().contains("teeter"));
    let summary = fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(!summary.contains("teeter"), "{summary}");
}

/// examples/teetering_pushover.toml runs (4 s of simulated time).
#[test]
fn teetering_pushover_example_runs() {
    let tmp = TempDir::new().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/teetering_pushover.toml");
    let out = tmp.path().join("out");
    assert_ok(&simulate(&example, &out));
    let summary = json_file(&out.join("summary.json"));
    assert_eq!(summary["complete"], true);
    assert_eq!(summary["blades"], 2);
    assert!(summary["teeter"].is_object());
    let header = fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(header
        .lines()
        .next()
        .unwrap()
        .contains(",teeter_deg,teeter_rate_deg_s,"));
}
