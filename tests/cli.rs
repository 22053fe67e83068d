//! Command-line tests: run the real `autorotor` binary in temporary
//! directories and check its files, exit codes and messages.
//!
//! `SHOW_ERRORS=1 cargo test --test cli -- --nocapture` prints the error
//! message of every bad-input and extreme-value case, for review.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use tempfile::TempDir;

const BIN: &str = env!("CARGO_BIN_EXE_autorotor");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");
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

fn autorotor(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("the autorotor binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).expect("write test file");
    path
}

/// `simulate CONFIG --out DIR`.
fn simulate(config: &Path, out: &Path) -> Output {
    autorotor(&[
        "simulate",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
}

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
    const DIMENSIONLESS: [&str; 6] = ["c_t", "c_h", "c_q", "mu", "lambda", "blade"];
    for col in header.trim().split(',') {
        assert!(
            SUFFIXES.iter().any(|s| col.ends_with(s)) || DIMENSIONLESS.contains(&col),
            "column `{col}` has no unit suffix"
        );
    }
}

fn assert_no_nan_or_inf(text: &str, what: &str) {
    let lower = text.to_ascii_lowercase();
    assert!(!lower.contains("nan"), "{what} contains NaN");
    assert!(!lower.contains("inf"), "{what} contains inf");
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
            // equations.md §12: about 363 rpm (manoeuvre 1), about 330 rpm (manoeuvre 2).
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
    let first = history.lines().nth(1).unwrap();
    assert!(first.ends_with(",,,,,"), "{first}");
}

#[test]
fn runaway_rotor_is_a_numerical_failure() {
    let tmp = TempDir::new().unwrap();
    // The 3 ft model's tiny polar inertia with a huge prerotator torque.
    let config = write(
        tmp.path(),
        "runaway.toml",
        r#"
preset = "model-3ft"
[numerics]
settle_revs = 0
[initial]
rotor_speed_rpm = 1000.0
[maneuver]
duration_s = 1.0
airspeed_m_s = 18.3
shaft_angle_deg = 10.0
external_torque_nm = 1e6
"#,
    );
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
    // Start from a resolved configuration (every key present) with schedules.
    let base = write(
        tmp.path(),
        "base.toml",
        &BASE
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
    for name in ["model-3ft", "lock-townend-6ft", "prototype-30ft"] {
        assert!(text.contains(name), "{text}");
    }
    assert!(text.contains("Lock number"));

    let tmp = TempDir::new().unwrap();
    for name in ["model-3ft", "lock-townend-6ft", "prototype-30ft"] {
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
        &BASE.replace("duration_s = 0.05", "duration_s = 5000.0"),
    );
    let o = autorotor(&["simulate", long.to_str().unwrap(), "--dry-run"]);
    assert_ok(&o);
    assert!(stderr(&o).contains("warning"), "{}", stderr(&o));
    let resolved: toml::Value = toml::from_str(&stdout(&o)).expect("dry run prints TOML");
    assert_eq!(resolved["maneuver"]["duration_s"].as_float(), Some(5000.0));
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
