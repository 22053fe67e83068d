//! Issue 10, items 5, 6, 10, 11 and part of 12: runs that leave the model's
//! domain stop with exit 1 and their state; the inputs that make it
//! inevitable are bad input (exit 2) with the range in the message; the
//! command-line rotor speeds obey the configuration's limits; the release
//! message and the hump speed do not depend on the scan grid; messages speak
//! the user's units. The real binary, run with `--release`.

use std::fs;
use std::path::Path;
use std::process::Output;

use serde_json::Value;
use tempfile::TempDir;

mod common;
use common::{
    autorotor, path_str, simulate, stderr_joined as stderr, stdout, write, ROOT, RUNAWAY_3FT,
};

/// The 30 ft rotor of `examples/fig13.toml` at its steady inputs, a short run.
const BASE: &str = r#"
preset = "prototype-30ft"

[airfoil]
kind = "parametric"

[numerics]
settle_revs = 0

[initial]
rotor_speed_rpm = 380.0

[maneuver]
duration_s = 0.05
airspeed_m_s = 36.48
shaft_angle_deg = 4.0
collective_deg = 6.0
"#;

fn code(o: &Output) -> Option<i32> {
    o.status.code()
}

/// The blade folds (|β| reaches 90°): exit 1, the message names the blade,
/// the flap angle and the rotor speed, and history.csv is kept, ending on the
/// state that left the domain (docs/theory.md §3.5).
#[test]
fn blade_fold_stops_the_run_with_exit_1_and_its_state() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "fold.toml",
        &BASE.replace(
            "rotor_speed_rpm = 380.0",
            "rotor_speed_rpm = 380.0\nflap_deg = 85.0\nflap_rate_deg_s = 2200.0",
        ),
    );
    let out = tmp.path().join("out");
    let o = simulate(&config, &out);
    let err = stderr(&o);
    assert_eq!(code(&o), Some(1), "{err}");
    assert!(
        err.contains("left the model's domain") && err.contains("folded"),
        "{err}"
    );
    assert!(err.contains("rpm") && err.contains("rad/s"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let history = fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(!history.to_ascii_lowercase().contains("nan"));
    let header: Vec<&str> = history.lines().next().unwrap().split(',').collect();
    let last: Vec<f64> = history
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap_or(f64::NAN))
        .collect();
    let flap_max = header
        .iter()
        .zip(&last)
        .filter(|(h, _)| h.starts_with("beta_") && h.ends_with("_deg") && !h.contains("dot"))
        .map(|(_, v)| v.abs())
        .fold(0.0, f64::max);
    assert!(
        (90.0..95.0).contains(&flap_max),
        "the last row is the fold: {flap_max}°"
    );
}

/// `initial.flap_rate_deg_s = 1e6` folded the blade at once ("flapping 1440°
/// to 1448°"): now out of range, with the limit for this rotor speed.
#[test]
fn initial_flap_rate_beyond_one_rad_per_rad_is_bad_input() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "rate.toml",
        &BASE.replace(
            "rotor_speed_rpm = 380.0",
            "rotor_speed_rpm = 380.0\nflap_rate_deg_s = 1e6",
        ),
    );
    let o = simulate(&config, &tmp.path().join("out"));
    let err = stderr(&o);
    assert_eq!(code(&o), Some(2), "{err}");
    assert!(err.contains("initial.flap_rate_deg_s"), "{err}");
    // 380 rpm = 39.79 rad/s: one radian of flap per radian of azimuth.
    assert!(err.contains("2280") && err.contains("deg/s"), "{err}");
}

/// `airspeed_m_s = 1000` drove the rotor to −53 rpm and 223° of flap: the
/// advance ratio at the initial rotor speed is limited (V ≤ 2·|Ω0|·R).
#[test]
fn airspeed_beyond_the_advance_ratio_limit_is_bad_input() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "fast.toml",
        &BASE.replace("airspeed_m_s = 36.48", "airspeed_m_s = 1000.0"),
    );
    let o = simulate(&config, &tmp.path().join("out"));
    let err = stderr(&o);
    assert_eq!(code(&o), Some(2), "{err}");
    assert!(
        err.contains("maneuver.airspeed_m_s") && err.contains("advance ratio"),
        "{err}"
    );
    // 2·|Ω0|·R = 2 × 39.79 rad/s × 4.572 m.
    assert!(err.contains("363.87"), "{err}");
}

/// A ±89° shaft-angle schedule gave 397° of flap: each value of a schedule
/// must lie within ±45°.
#[test]
fn shaft_angle_schedule_beyond_45_deg_is_bad_input() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "tilt.toml",
        &BASE.replace(
            "shaft_angle_deg = 4.0",
            "shaft_angle_deg = { t_s = [0.0, 0.01, 0.02], values = [4.0, 89.0, -89.0] }",
        ),
    );
    let o = simulate(&config, &tmp.path().join("out"));
    let err = stderr(&o);
    assert_eq!(code(&o), Some(2), "{err}");
    assert!(
        err.contains("maneuver.shaft_angle_deg.values[1]") && err.contains("45°"),
        "{err}"
    );
}

/// `trim --rpm 5000` ran at 2,394 m/s tip speed and `--rpm 1e308` failed as
/// a numerical error: both are bad input against the configuration's
/// tip-speed limit, as is `--target-rpm`.
#[test]
fn trim_rotor_speeds_beyond_the_tip_speed_limit_are_bad_input() {
    let example = Path::new(ROOT).join("examples/autorotation.toml");
    for args in [
        vec!["--rpm", "5000"],
        vec!["--rpm", "1e308"],
        vec!["--target-rpm", "5000", "--solve-for", "shaft-angle"],
    ] {
        let mut all = vec!["trim", path_str(&example)];
        all.extend(&args);
        let o = autorotor(&all);
        let err = stderr(&o);
        assert_eq!(code(&o), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(args[0]) && err.contains("tip speed ≤ 1500 m/s") && err.contains("rpm"),
            "{args:?}: {err}"
        );
    }
    // An airspeed --range beyond the advance-ratio limit at the target speed.
    let o = autorotor(&[
        "trim",
        path_str(&example),
        "--target-rpm",
        "380",
        "--solve-for",
        "airspeed",
        "--range",
        "1:500",
    ]);
    let err = stderr(&o);
    assert_eq!(code(&o), Some(2), "{err}");
    assert!(err.contains("advance ratio"), "{err}");
}

/// `examples/autorotation.toml` with its `[equilibria]` scan replaced.
fn autorotation_scan(min_rpm: f64, max_rpm: f64, points: usize) -> String {
    let text = fs::read_to_string(Path::new(ROOT).join("examples/autorotation.toml")).unwrap();
    let text = text
        .replace(
            "min_rotor_speed_rpm = 200.0",
            &format!("min_rotor_speed_rpm = {min_rpm:?}"),
        )
        .replace(
            "max_rotor_speed_rpm = 600.0",
            &format!("max_rotor_speed_rpm = {max_rpm:?}"),
        )
        .replace("points = 21", &format!("points = {points}"));
    assert!(text.contains(&format!("points = {points}")));
    text
}

/// The release direction follows from the release speed and the equilibrium
/// it reaches. With this scan the point nearest 380 rpm is 370 rpm, below the
/// stable autorotation (≈ 373 rpm), where ⟨Q⟩ > 0: the old message said
/// "speeds up" for a rotor going from 380 down to 373 rpm.
#[test]
fn release_direction_follows_the_two_speeds() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "scan.toml", &autorotation_scan(327.5, 412.5, 5));
    let o = autorotor(&[
        "torque-curve",
        path_str(&config),
        "--out",
        path_str(&tmp.path().join("out")),
    ]);
    assert_eq!(code(&o), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let line = text
        .lines()
        .find(|l| l.contains("released at 380"))
        .unwrap_or_else(|| panic!("{text}"));
    let eq = fs::read_to_string(tmp.path().join("out/equilibria.json")).unwrap();
    let eq: Value = serde_json::from_str(&eq).unwrap();
    let settles = eq["release"]["settles_at_rpm"].as_f64().expect("settles");
    assert!(settles < 380.0, "{settles}");
    assert!(line.contains("slows down to"), "{line}");
}

fn hump_rpm(config: &Path, out: &Path) -> (f64, String) {
    let o = autorotor(&["hump", path_str(config), "--out", path_str(out)]);
    assert_eq!(code(&o), Some(0), "{}", stderr(&o));
    let json: Value =
        serde_json::from_str(&fs::read_to_string(out.join("hump.json")).unwrap()).unwrap();
    let rpm = json["hump_speed_rpm"].as_f64().expect("a hump speed");
    (rpm, stdout(&o))
}

/// docs/theory.md §8.4: the hump speed of `examples/autorotation.toml` is a
/// jump of ⟨Q⟩ (a change of flapping branch). It used to sit where the
/// warm-started refinement happened to switch branch: exactly on the 300 rpm
/// scan point, 301.6 rpm with another grid. Located on cold-started trims it
/// agrees for two grids within the stated tolerance (1e-6 in Ω), and the
/// output states the tolerance.
#[test]
fn hump_speed_is_independent_of_the_scan_grid() {
    let tmp = TempDir::new().unwrap();
    let a = write(tmp.path(), "a.toml", &autorotation_scan(250.0, 350.0, 5));
    let b = write(tmp.path(), "b.toml", &autorotation_scan(262.0, 342.0, 5));
    let (rpm_a, text) = hump_rpm(&a, &tmp.path().join("a"));
    let (rpm_b, _) = hump_rpm(&b, &tmp.path().join("b"));
    assert!(
        (rpm_a - rpm_b).abs() <= 1e-6 * rpm_a.max(rpm_b),
        "{rpm_a} vs {rpm_b} rpm"
    );
    // Neither grid's scan points.
    for p in [250.0, 275.0, 300.0, 282.0, 302.0] {
        assert!((rpm_a - p).abs() > 0.01, "{rpm_a} is a scan point");
    }
    assert!(text.contains("jumps of ⟨Q⟩ to 1e-6"), "{text}");
}

/// Failed scan trims are listed with their speeds and the error, not only
/// counted (the 6 ft rotor has no periodic flapping at the lowest speed).
#[test]
fn failed_scan_trims_are_reported() {
    let config = Path::new(ROOT).join("examples/fig12.toml");
    let o = autorotor(&["hump", path_str(&config)]);
    assert_eq!(code(&o), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let scan = text
        .lines()
        .find(|l| l.contains("scan:"))
        .unwrap_or_else(|| panic!("{text}"));
    assert!(
        scan.contains("of 40 trimmed; no periodic trim at") && scan.contains("rpm:"),
        "{scan}"
    );
}

/// "no stable autorotation between 10.472 and 73.304 rad/s" for a range
/// given in rpm: the message speaks rpm and says how to widen the range.
#[test]
fn no_stable_autorotation_speaks_rpm_and_hints_at_equilibria() {
    let tmp = TempDir::new().unwrap();
    let config = write(
        tmp.path(),
        "braked.toml",
        &(BASE.replace("[numerics]", "[numerics]\nstep_deg = 5.0\nlift_points = 8\ntip_points = 2")
            + "\n[equilibria]\nmin_rotor_speed_rpm = 400.0\nmax_rotor_speed_rpm = 430.0\npoints = 3\n"),
    );
    let o = autorotor(&["trim", path_str(&config)]);
    let err = stderr(&o);
    assert_eq!(code(&o), Some(1), "{err}");
    assert!(
        err.contains("no stable autorotation between 400 rpm and 430 rpm"),
        "{err}"
    );
    assert!(
        err.contains("widen [equilibria]") && err.contains("equilibria.min_rotor_speed_rpm"),
        "{err}"
    );
    assert!(!err.contains("rad/s:"), "{err}");
}

/// A run-away rotor's message: the tip speed printed is above the limit, not
/// "reached 1500 m/s, beyond the limit of 1500 m/s".
#[test]
fn runaway_message_numbers_read_as_beyond_the_limit() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "runaway.toml", RUNAWAY_3FT);
    let o = simulate(&config, &tmp.path().join("out"));
    let err = stderr(&o);
    assert_eq!(code(&o), Some(1), "{err}");
    let tip: f64 = err
        .split("|Ω|R = ")
        .nth(1)
        .and_then(|s| s.split(" m/s").next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    assert!(tip > 1500.0, "{err}");
    assert!(err.contains("above the limit of 1500 m/s"), "{err}");
}
