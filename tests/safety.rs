//! `autorotor safety` and the `safety` section of `summary.json`, run
//! through the real binary (docs/theory.md §18): stop contacts against the
//! run's own history, rotor-speed margins against hand computations from
//! history.csv, the hump rule against `autorotor hump`, and bad limits.

use std::fs;
use std::path::Path;

use tempfile::TempDir;

mod common;
use common::*;

/// The 30 ft prototype through the Fig-14-like dip (4° → −4° → 4°), with a
/// droop stop at −1° that the deepest part of the dip reaches, limits of
/// 340–480 rpm, every step in history.csv, and a coarse hump scan.
const DIP_WITH_STOPS: &str = r#"
preset = "prototype-30ft"

[rotor]
flap_stop_up_deg = 25.0
flap_stop_down_deg = -1.0

[airfoil]
kind = "parametric"

[numerics]
settle_revs = 10
output_every_steps = 1

[initial]
rotor_speed_rpm = 380.0

[maneuver]
duration_s = 6.0
airspeed_m_s = 36.48
collective_deg = 6.0
shaft_angle_deg = { dip = { base = 4.0, depth = 8.0, start_s = 0.5, down_s = 2.0, hold_s = 0.0, up_s = 2.0 } }

[limits]
min_rotor_speed_rpm = 340.0
max_rotor_speed_rpm = 480.0

[aircraft]
mass_kg = 1000.0

[equilibria]
min_rotor_speed_rpm = 200.0
max_rotor_speed_rpm = 500.0
points = 10
"#;

/// The 6 ft rotor at the Fig. 11/12 conditions, started at 150 rpm: below
/// its hump speed (about 253 rpm), at constant inputs.
const SIX_FT_BELOW_HUMP: &str = r#"
preset = "lock-townend-6ft"

[numerics]
step_deg = 2.0

[initial]
rotor_speed_rpm = 150.0

[maneuver]
duration_s = 3.0
airspeed_m_s = 9.7536
shaft_angle_deg = 17.5
collective_deg = 3.0

[equilibria]
min_rotor_speed_rpm = 100.0
max_rotor_speed_rpm = 800.0
points = 8
"#;

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// history.csv as columns by name.
fn history(out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = fs::read_to_string(out.join("history.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("{name}"));
    rows.iter().map(|r| r[i]).collect()
}

#[test]
fn a_run_onto_a_stop_is_unsafe_and_names_the_blade_and_the_time() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "dip.toml", DIP_WITH_STOPS);
    let out = tmp.path().join("out");
    let o = simulate(&config, &out);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("safety (hump speed not checked"),
        "{}",
        stdout(&o)
    );
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let s = &summary["safety"];
    assert_eq!(s["verdict"], "unsafe", "{s}");
    assert_eq!(s["findings"][0]["rule"], "stop_contact");
    assert_eq!(s["hump_checked"], false);
    let contacts = s["contacts"].as_array().unwrap();
    assert!(!contacts.is_empty());

    // Each contact against the history (every step is a row): the blade's
    // flap angle is beyond −1° from the first row after the start to the
    // last row before the end, and not at the rows around them.
    let (header, rows) = history(&out);
    let t = column(&header, &rows, "t_s");
    for c in contacts {
        assert_eq!(c["stop"], "flap_down", "{c}");
        let blade = c["blade"].as_u64().unwrap();
        let beta = column(&header, &rows, &format!("beta_{blade}_deg"));
        let (start, end) = (num(&c["start_t_s"]), num(&c["end_t_s"]));
        let first = t.iter().position(|&x| x >= start).unwrap();
        let last = t.iter().rposition(|&x| x < end).unwrap();
        assert!(first <= last, "{c}");
        assert!(
            beta[first - 1] >= -1.0,
            "blade {blade} was already on the stop: {c}"
        );
        assert!(beta[first..=last].iter().all(|&b| b < -1.0), "{c}");
        assert!(
            beta[last + 1] >= -1.0,
            "blade {blade} still on the stop: {c}"
        );
        assert!((num(&c["duration_s"]) - (end - start)).abs() < 1e-12);
        assert!(num(&c["peak_moment_nm"]) > 0.0);
        let peak = beta[first..=last]
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        assert!(
            (num(&c["peak_angle_deg"]) - peak).abs() < 1e-9,
            "{c} {peak}"
        );
    }
    // Every excursion of every blade beyond the stop is one contact.
    let excursions: usize = (1..=3)
        .map(|n| {
            let beta = column(&header, &rows, &format!("beta_{n}_deg"));
            beta.windows(2)
                .filter(|w| w[0] >= -1.0 && w[1] < -1.0)
                .count()
        })
        .sum();
    assert_eq!(contacts.len(), excursions);

    // Rotor-speed margins by hand from the same history.
    let rpm = column(&header, &rows, "rotor_speed_rpm");
    let min = rpm.iter().copied().fold(f64::INFINITY, f64::min);
    let max = rpm.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let r = &s["rotor_speed"];
    assert!((num(&r["min_rpm"]) - min).abs() < 1e-9, "{r}");
    assert!(
        (num(&r["min_margin_rpm"]) - (min - 340.0)).abs() < 1e-9,
        "{r}"
    );
    assert!(
        (num(&r["max_margin_rpm"]) - (480.0 - max)).abs() < 1e-9,
        "{r}"
    );
    assert_eq!(s["findings"][1]["rule"], "below_min_rotor_speed", "{s}");
    // The load factor from the lift column and the aircraft's weight.
    let lift = column(&header, &rows, "lift_n");
    let n_min = lift.iter().copied().fold(f64::INFINITY, f64::min) / (1000.0 * 9.80665);
    assert!(
        (num(&s["load_factor"]["min"]) - n_min).abs() < 1e-9,
        "{}",
        s["load_factor"]
    );

    // revolutions.csv: complete revolutions of blade 1, each about 2π/Ω long.
    let revs = fs::read_to_string(out.join("revolutions.csv")).unwrap();
    let lines: Vec<&str> = revs.lines().collect();
    assert!(lines[0].starts_with("revolution,start_t_s,end_t_s,rotor_speed_rpm"));
    assert_eq!(lines.len() - 1, s["revolutions"].as_u64().unwrap() as usize);
    for l in &lines[1..] {
        let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        let period = 60.0 / c[3];
        assert!(((c[2] - c[1]) / period - 1.0).abs() < 0.01, "{l}");
    }

    // `autorotor safety --json` judges the same run (and checks the hump).
    let o = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j = json(&stdout(&o));
    assert_eq!(j["hump_checked"], true);
    assert_eq!(j["contacts"], s["contacts"]);
    assert_eq!(j["rotor_speed"], s["rotor_speed"]);
    assert_eq!(j["verdict"], "unsafe");
    // Deterministic.
    let again = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(stdout(&again), stdout(&o));
}

#[test]
fn a_rotor_below_its_hump_speed_at_constant_inputs_does_not_recover() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "six.toml", SIX_FT_BELOW_HUMP);
    let o = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j = json(&stdout(&o));
    assert_eq!(j["verdict"], "unsafe", "{j}");
    assert_eq!(j["findings"][0]["rule"], "no_recovery", "{j}");
    // The hump speed is `autorotor hump`'s at the same (constant) inputs.
    let out = tmp.path().join("hump");
    let h = autorotor(&["hump", path_str(&config), "--out", path_str(&out)]);
    assert_eq!(h.status.code(), Some(0), "{}", stderr(&h));
    let hump = json(&fs::read_to_string(out.join("hump.json")).unwrap());
    let expected = num(&hump["hump_speed_rpm"]);
    assert!(
        (num(&j["hump"]["hump_speed_rpm"]) - expected).abs() < 1e-9,
        "{j}"
    );
    assert!(num(&j["rotor_speed"]["final_rpm"]) < 150.0);
    assert!(num(&j["rotor_speed"]["final_rpm"]) < expected);
    assert_eq!(j["recovery"]["recovery_time_s"], serde_json::Value::Null);
    // The printed report leads with the verdict.
    let o = autorotor(&["safety", path_str(&config)]);
    let text = stdout(&o);
    assert!(
        text.starts_with("verdict: UNSAFE — the rotor ended at"),
        "{text}"
    );
    assert!(
        text.contains(&format!(
            "hump speed at the final inputs: {expected:.1} rpm"
        )),
        "{text}"
    );
}

#[test]
fn bad_limits_are_refused_naming_the_key() {
    let tmp = TempDir::new().unwrap();
    for (extra, key, words) in [
        (
            "[limits]\nmin_rotor_speed_rpm = 400.0\nmax_rotor_speed_rpm = 300.0\n",
            "limits.min_rotor_speed_rpm",
            "< limits.max_rotor_speed_rpm",
        ),
        (
            "[limits]\nmax_rotor_speed_rpm = -5.0\n",
            "limits.max_rotor_speed_rpm",
            "> 0 rpm",
        ),
        (
            "[limits]\nclearance_flap_deg = 95.0\n",
            "limits.clearance_flap_deg",
            "< 90°",
        ),
        (
            "[safety]\nrecovery_fraction = 1.5\n",
            "safety.recovery_fraction",
            "≤ 1",
        ),
        (
            "[limits]\nmin_rotor_rpm = 300.0\n",
            "min_rotor_rpm",
            "unknown",
        ),
    ] {
        let config = write(
            tmp.path(),
            "bad.toml",
            &format!("{SIX_FT_BELOW_HUMP}\n{extra}"),
        );
        let o = autorotor(&["safety", path_str(&config)]);
        assert_eq!(o.status.code(), Some(2), "{extra}: {}", stderr(&o));
        let e = stderr_joined(&o);
        assert!(e.contains(key), "{extra}: {e}");
        assert!(e.contains(words), "{extra}: {e}");
    }
}

// ---- the load-factor pilot (docs/theory.md §20) ----------------------------

/// The 30 ft rotor and a pilot asked for a pushover 1 → 0.2 → 1 g
/// (tests/scenarios/piloted_30ft.toml); `mass_kg` is filled in from
/// `trim --rpm 380` (n = 1 at the start).
const PILOTED: &str = PILOTED_30FT;

#[test]
fn a_pilot_flies_the_load_factor_it_is_asked_for() {
    let tmp = TempDir::new().unwrap();
    // The trim holds the shaft angle at its t = 0 value: its lift does not
    // depend on the (required) mass.
    let base = write(
        tmp.path(),
        "base.toml",
        &format!("{PILOTED}\n[aircraft]\nmass_kg = 1000.0\n"),
    );
    let o = autorotor(&[
        "trim",
        path_str(&base),
        "--rpm",
        "380",
        "--out",
        path_str(&tmp.path().join("trim")),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let trim = json(&fs::read_to_string(tmp.path().join("trim/trim.json")).unwrap());
    let lift = num(&trim["trim"]["lift_n"]);
    let mass = lift / 9.80665;
    let config = write(
        tmp.path(),
        "pilot.toml",
        &format!("{PILOTED}\n[aircraft]\nmass_kg = {mass}\n"),
    );
    let out = tmp.path().join("out");
    let o = simulate(&config, &out);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let revs = fs::read_to_string(out.join("revolutions.csv")).unwrap();
    let n: Vec<f64> = revs
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(5).unwrap().parse().unwrap())
        .collect();
    // Trimmed at the start, unloaded towards 0.2 in the hold, back up after.
    assert!((n[0] - 1.0).abs() < 0.01, "{n:?}");
    let lowest = n.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(lowest < 0.35 && lowest > 0.0, "{n:?}");
    assert!(*n.last().unwrap() > 0.8, "{n:?}");
    // The pilot pushed the shaft forward: the history's shaft angle is the pilot's.
    let (header, rows) = history(&out);
    let shaft = column(&header, &rows, "shaft_angle_deg");
    assert_eq!(shaft[0], 4.0);
    assert!(shaft.iter().copied().fold(f64::INFINITY, f64::min) < -5.0);
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let lf = &summary["safety"]["load_factor"];
    assert!(
        (num(&lf["revolution_mean_min"]) - lowest).abs() < 1e-12,
        "{lf}"
    );
    // config.resolved.toml writes the pilot and reproduces the run.
    let resolved = fs::read_to_string(out.join("config.resolved.toml")).unwrap();
    assert!(resolved.contains("[pilot]\ngain_deg = 20.0"), "{resolved}");
    let again = tmp.path().join("again");
    let o = simulate(&write(tmp.path(), "resolved.toml", &resolved), &again);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for f in ["history.csv", "revolutions.csv", "summary.json"] {
        assert_eq!(
            fs::read(out.join(f)).unwrap(),
            fs::read(again.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn pilot_inputs_that_cannot_fly_are_refused_naming_the_key() {
    let tmp = TempDir::new().unwrap();
    let mass = "\n[aircraft]\nmass_kg = 1200.0\n";
    for (text, key, words) in [
        (
            PILOTED.to_string(),
            "aircraft.mass_kg",
            "needs the aircraft's mass",
        ),
        (
            PILOTED.replace(
                "shaft_angle_deg = 4.0",
                "shaft_angle_deg = { t_s = [0, 1], values = [4, 5] }",
            ) + mass,
            "maneuver.shaft_angle_deg",
            "the pilot flies the shaft angle",
        ),
        (
            PILOTED.replace("load_factor = {", "#load_factor = {")
                + mass
                + "\n[pilot]\ngain_deg = 5.0\n",
            "pilot.gain_deg",
            "there is no pilot",
        ),
        (
            PILOTED.replace(
                "airspeed_m_s = 36.48",
                "airspeed_m_s = { t_s = [0, 1], values = [36, 40] }",
            ) + mass
                + "\n[pilot]\nflight_path = true\n",
            "maneuver.airspeed_m_s",
            "the airspeed follows the flight path",
        ),
        (
            PILOTED.to_string() + mass + "\n[pilot]\nmin_shaft_angle_deg = 5.0\n",
            "pilot.min_shaft_angle_deg",
            "≤ maneuver.shaft_angle_deg",
        ),
        (
            PILOTED.replace("depth = 0.8", "depth = 7.0") + mass,
            "maneuver.load_factor.dip.depth",
            "",
        ),
    ] {
        let config = write(tmp.path(), "bad.toml", &text);
        let o = autorotor(&["simulate", path_str(&config), "--dry-run"]);
        assert_eq!(o.status.code(), Some(2), "{key}: {}", stderr(&o));
        let e = stderr_joined(&o);
        assert!(e.contains(key) && e.contains(words), "{key}: {e}");
    }
    // A sweep cannot see the pilot: it refuses its keys, saying why.
    let config = write(tmp.path(), "ok.toml", &(PILOTED.to_string() + mass));
    let o = autorotor(&[
        "sweep",
        path_str(&config),
        "--param",
        "pilot.gain_deg=10:20:10",
        "--analysis",
        "trim",
        "--out",
        path_str(&tmp.path().join("sweep")),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr_joined(&o).contains("the pilot flies only in a time simulation"),
        "{}",
        stderr(&o)
    );
}

// ---- envelope maps ----------------------------------------------------------

fn assert_same(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        assert_eq!(
            fs::read(a.join(f)).unwrap_or_else(|e| panic!("{f}: {e}")),
            fs::read(b.join(f)).unwrap(),
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// An envelope of dip depth × duration: every row is the verdict that
/// `simulate` gives the same configuration; jobs and shards + merge give the
/// same files byte for byte.
#[test]
fn envelope_rows_are_the_runs_verdicts_and_shards_merge_identically() {
    let tmp = TempDir::new().unwrap();
    let text = DIP_WITH_STOPS
        .replace("duration_s = 6.0", "duration_s = 3.0")
        .replace("output_every_steps = 1", "output_every_steps = 10");
    let config = write(tmp.path(), "dip.toml", &text);
    let grid = [
        "--param",
        "maneuver.shaft_angle_deg.dip.depth=2:6:4",
        "--values",
        "maneuver.shaft_angle_deg.dip.down_s=0.5,1",
    ];
    let run = |out: &Path, extra: &[&str]| {
        let mut args = vec!["envelope", path_str(&config), "--out", path_str(out)];
        args.extend(grid);
        args.extend(extra);
        let o = autorotor(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        o
    };
    let one = tmp.path().join("one");
    let o = run(&one, &["--jobs", "1"]);
    assert!(
        stdout(&o).contains("4 points, 4 ran to the end (safety analysis)"),
        "{}",
        stdout(&o)
    );
    let two = tmp.path().join("two");
    run(&two, &["--jobs", "2"]);
    let files = ["sweep.csv", "sweep.json", "sweep.config.toml"];
    assert_same(&one, &two, &files);

    let (p1, p2) = (tmp.path().join("p1"), tmp.path().join("p2"));
    run(&p1, &["--shard", "1/2"]);
    run(&p2, &["--shard", "2/2"]);
    let merged = tmp.path().join("merged");
    let o = autorotor(&[
        "merge",
        path_str(&p1),
        path_str(&p2),
        "--out",
        path_str(&merged),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_same(&one, &merged, &files);

    // Each row against `simulate` of the configuration at that point.
    let table = json(&fs::read_to_string(one.join("sweep.json")).unwrap());
    assert_eq!(table["analysis"], "safety");
    for row in table["rows"].as_array().unwrap() {
        let depth = num(&row["maneuver_shaft_angle_deg_dip_depth"]);
        let down = num(&row["maneuver_shaft_angle_deg_dip_down_s"]);
        let point = text.replace(
            "depth = 8.0, start_s = 0.5, down_s = 2.0, hold_s = 0.0, up_s = 2.0",
            &format!("depth = {depth}, start_s = 0.5, down_s = {down}, hold_s = 0.0, up_s = 2.0"),
        );
        assert_ne!(point, text);
        let out = tmp.path().join(format!("sim-{depth}-{down}"));
        let o = simulate(&write(tmp.path(), "point.toml", &point), &out);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let s = json(&fs::read_to_string(out.join("summary.json")).unwrap())["safety"].clone();
        assert_eq!(row["verdict"], s["verdict"], "{row} vs {s}");
        assert_eq!(
            row["min_rotor_speed_rpm"], s["rotor_speed"]["min_rpm"],
            "{row}"
        );
        assert_eq!(
            row["stop_contacts"].as_u64().unwrap() as usize,
            s["contacts"].as_array().unwrap().len()
        );
        assert_eq!(row["recovery_time_s"], s["recovery"]["recovery_time_s"]);
    }
    // The deeper and longer the unloading, the lower the rotor speed.
    let min = |i: usize| num(&table["rows"][i]["min_rotor_speed_rpm"]);
    assert!(
        min(2) < min(0) && min(3) < min(1) && min(1) < min(0),
        "{table}"
    );
}

/// examples/pushover_pilot.toml as the README shows it (our own result,
/// pinned): the pilot unloads the aircraft to about 0 g, the blades pass
/// the tail below the illustrative −8° clearance as the shaft pitches down,
/// and the rotor loses about 56 rpm.
#[test]
fn regress_pushover_pilot_example() {
    let config = Path::new(ROOT).join("examples/pushover_pilot.toml");
    let o = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j = json(&stdout(&o));
    assert_eq!(j["verdict"], "unsafe");
    assert_eq!(j["findings"][0]["rule"], "below_clearance", "{j}");
    let r = &j["rotor_speed"];
    for (key, pinned, tol) in [
        ("min_rpm", 329.6, 0.05),
        ("min_t_s", 3.517, 0.005),
        ("final_rpm", 406.3, 0.05),
    ] {
        assert!((num(&r[key]) - pinned).abs() < tol, "{key}: {}", r[key]);
    }
    let lf = &j["load_factor"];
    assert!(
        (num(&lf["revolution_mean_min"]) + 0.020).abs() < 0.001,
        "{lf}"
    );
    assert!(
        (num(&j["hump"]["hump_speed_rpm"]) - 238.5).abs() < 0.05,
        "{}",
        j["hump"]
    );
}

/// examples/autogyro_pushover.toml (our own result, pinned): the teetering
/// rotor of a 450 kg gyroplane pushed to 0 g comes within 0.2° of its teeter
/// stops; pushed to −0.2 g it hits them, blade 1 over the tail.
#[test]
fn regress_autogyro_pushover_example() {
    let tmp = TempDir::new().unwrap();
    let config = Path::new(ROOT).join("examples/autogyro_pushover.toml");
    let o = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j = json(&stdout(&o));
    assert_eq!(j["verdict"], "marginal", "{j}");
    assert_eq!(j["findings"][0]["rule"], "near_stop", "{j}");
    assert_eq!(j["stop_margin_stop"], "teeter");
    assert!(
        (num(&j["stop_margin_deg"]) - 0.18).abs() < 0.01,
        "{}",
        j["stop_margin_deg"]
    );
    assert!(
        (num(&j["rotor_speed"]["min_rpm"]) - 357.9).abs() < 0.05,
        "{}",
        j["rotor_speed"]
    );
    let harder = fs::read_to_string(&config)
        .unwrap()
        .replace("depth = 1.0, start_s", "depth = 1.2, start_s");
    let o = autorotor(&[
        "safety",
        path_str(&write(tmp.path(), "harder.toml", &harder)),
        "--json",
    ]);
    let j = json(&stdout(&o));
    assert_eq!(j["verdict"], "unsafe");
    let c = &j["contacts"][0];
    assert_eq!(
        (c["stop"].as_str(), c["blade"].as_u64()),
        (Some("teeter"), Some(1)),
        "{c}"
    );
    assert!((num(&c["start_t_s"]) - 1.340).abs() < 0.002, "{c}");
}

/// examples/autogyro_parabola.toml (our own result, pinned): a pull-up to
/// 1.6 g slows the aircraft and speeds the rotor up; the sharp pushover to
/// 0 g that follows puts blade 1 on the teeter stop.
#[test]
fn regress_autogyro_parabola_example() {
    let config = Path::new(ROOT).join("examples/autogyro_parabola.toml");
    let o = autorotor(&["safety", path_str(&config), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let j = json(&stdout(&o));
    assert_eq!(j["verdict"], "unsafe", "{j}");
    let c = &j["contacts"][0];
    assert_eq!(
        (c["stop"].as_str(), c["blade"].as_u64()),
        (Some("teeter"), Some(1)),
        "{c}"
    );
    assert!((num(&c["start_t_s"]) - 2.853).abs() < 0.002, "{c}");
    let r = &j["rotor_speed"];
    assert!((num(&r["max_rpm"]) - 458.5).abs() < 0.05, "{r}");
    assert_eq!(j["recovery"]["fell_below_at_s"], serde_json::Value::Null);
    let lf = &j["load_factor"];
    assert!(
        (num(&lf["revolution_mean_max"]) - 1.602).abs() < 0.001,
        "{lf}"
    );
}
