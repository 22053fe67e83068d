//! The figures of a user's own runs, through the real binary: `simulate
//! --plot` (run.png, run.svg), `safety --plot`, `torque-curve --plot` and
//! `sweep --plot` / `merge --plot`. Each figure is a valid PNG and SVG,
//! byte for byte the same on a rerun, says what the run's own files say
//! (its axes cover the numbers of summary.json, sweep.csv, …; its guide
//! lines are the configuration's limits; one marker per stop contact), and
//! bad flags are refused with exit code 2 naming the flag.

use std::fs;
use std::path::Path;

use tempfile::TempDir;

mod common;
use common::*;

/// The 30 ft prototype through the Fig-14-like dip (4° → −4° → 4°) onto a
/// droop stop at −1°, with limits of 340–480 rpm, a tail clearance of
/// −0.5°, an aircraft mass (the load factor) and a coarse hump scan.
const DIP_WITH_LIMITS: &str = r#"
preset = "prototype-30ft"

[rotor]
flap_stop_up_deg = 25.0
flap_stop_down_deg = -1.0

[airfoil]
kind = "parametric"

[numerics]
settle_revs = 10
output_every_steps = 4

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
clearance_flap_deg = -0.5

[aircraft]
mass_kg = 1000.0

[equilibria]
min_rotor_speed_rpm = 200.0
max_rotor_speed_rpm = 500.0
points = 6
"#;

/// A pilot flying the load factor 1 → 0.2 → 1 (tests/scenarios/piloted_30ft.toml,
/// with a mass near the trim's weight).
fn piloted() -> String {
    format!("{PILOTED_30FT}\n[aircraft]\nmass_kg = 1269.2\n")
}

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).expect("valid JSON")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn read(dir: &Path, name: &str) -> Vec<u8> {
    fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The SVG of `dir/STEM.svg`, after checking that `STEM.png` and
/// `STEM.svg` are a PNG and an SVG.
fn figure(dir: &Path, stem: &str) -> String {
    let png = read(dir, &format!("{stem}.png"));
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{stem}.png is no PNG"
    );
    assert!(png.len() > 10_000, "{stem}.png is nearly empty");
    let svg = String::from_utf8(read(dir, &format!("{stem}.svg"))).expect("UTF-8 SVG");
    assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
    svg
}

/// `simulate CONFIG --out OUT --plot -q`, which must succeed: its run.svg.
fn simulate_plot(config: &Path, out: &Path) -> String {
    let o = autorotor(&[
        "simulate",
        path_str(config),
        "--out",
        path_str(out),
        "--plot",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    figure(out, "run")
}

/// The same figure files in both directories.
fn same_figure(a: &Path, b: &Path, stem: &str) {
    for ext in ["png", "svg"] {
        let name = format!("{stem}.{ext}");
        assert!(
            read(a, &name) == read(b, &name),
            "{name} differs on a rerun"
        );
    }
}

/// The texts of the SVG, in order, with their `text-anchor`.
fn texts(svg: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text ") {
        rest = &rest[i..];
        let tag_end = rest.find('>').unwrap();
        let tag = &rest[..tag_end];
        let anchor = tag
            .split("text-anchor=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .unwrap_or("")
            .to_string();
        let close = rest.find("</text>").unwrap();
        out.push((anchor, rest[tag_end + 1..close].trim().to_string()));
        rest = &rest[close..];
    }
    out
}

/// The y-tick labels of each panel, top to bottom: each panel's labels are
/// the right-aligned texts drawn one after the other.
fn y_ticks(svg: &str) -> Vec<Vec<f64>> {
    let mut panels: Vec<Vec<f64>> = Vec::new();
    let mut open = false;
    for (anchor, text) in texts(svg) {
        if anchor == "end" {
            let v: f64 = text.replace('−', "-").parse().unwrap_or_else(|_| {
                panic!("y tick label `{text}` is not a number");
            });
            if !open {
                panels.push(Vec::new());
                open = true;
            }
            panels.last_mut().unwrap().push(v);
        } else {
            open = false;
        }
    }
    panels
}

/// The axis of `ticks` (major ticks at a step, inside the axis' range)
/// covers every one of `values`, and does not run far beyond them.
fn covers(ticks: &[f64], values: &[f64], what: &str) {
    assert!(ticks.len() >= 2, "{what}: ticks {ticks:?}");
    let step = ticks[1] - ticks[0];
    let (lo, hi) = (ticks[0] - step, ticks[ticks.len() - 1] + step);
    let vlo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let vhi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        lo < vlo && vhi < hi,
        "{what}: ticks {ticks:?} do not cover {vlo} to {vhi}"
    );
    assert!(
        ticks[0] >= vlo - step && ticks[ticks.len() - 1] <= vhi + step,
        "{what}: ticks {ticks:?} run far beyond {vlo} to {vhi}"
    );
}

/// Black filled polygons: the stop-contact triangles (and the legend's one).
fn contact_markers(svg: &str) -> usize {
    svg.matches("<polygon opacity=\"1\" fill=\"#000000\"")
        .count()
}

#[test]
fn report_run_figure_draws_its_limits_its_stops_and_every_contact() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "dip.toml", DIP_WITH_LIMITS);
    let out = tmp.path().join("out");
    let o = autorotor(&[
        "simulate",
        path_str(&config),
        "--out",
        path_str(&out),
        "--plot",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains(
            "wrote history.csv, azimuth.csv, revolutions.csv, run.png, run.svg, summary.json, \
             config.resolved.toml in"
        ),
        "{}",
        stdout(&o)
    );
    let svg = figure(&out, "run");
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let s = &summary["safety"];

    // The title: the configuration, the rotor and the verdict with its rule.
    let title = &texts(&svg)[0].1;
    assert!(
        title.starts_with("dip.toml: prototype-30ft, 3 blades"),
        "{title}"
    );
    let verdict = s["verdict"].as_str().unwrap();
    let rule = s["findings"][0]["rule"].as_str().unwrap().replace('_', " ");
    assert!(
        title.ends_with(&format!("safety verdict: {verdict} ({rule})")),
        "{title}"
    );
    // The guide lines are the configuration's limits and stops.
    for label in [
        "minimum rotor speed 340 rpm",
        "maximum rotor speed 480 rpm",
        "lower flap stop −1°",
        "tail clearance −0.5°",
        "upper flap stop 25°",
        "every history row",
        "per-revolution mean",
        "blade 1",
        "blade 3",
        "stop contact (start, deepest angle)",
    ] {
        assert!(svg.contains(label), "no `{label}` in run.svg");
    }
    // One marker per stop contact (and the legend's).
    let contacts = s["contacts"].as_array().unwrap().len();
    assert!(contacts > 0);
    assert_eq!(contact_markers(&svg), contacts + 1);

    // Panels: rotor speed, shaft angle, load factor, β at 180°, β at 0°
    // (no airspeed: it is constant).
    assert!(!svg.contains(AIRSPEED_LABEL), "an airspeed panel");
    let ticks = y_ticks(&svg);
    assert_eq!(ticks.len(), 5, "{ticks:?}");
    let r = &s["rotor_speed"];
    covers(
        &ticks[0],
        &[num(&r["min_rpm"]), num(&r["max_rpm"]), 340.0, 480.0],
        "rotor speed",
    );
    let n = &s["load_factor"];
    covers(
        &ticks[2],
        &[num(&n["min"]), num(&n["max"]), 0.0],
        "load factor",
    );
    // Over the tail: every blade's lowest flap angle there, and the contacts' angles.
    let mut aft: Vec<f64> = s["flap_at_azimuth"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|b| [num(&b["aft_min_deg"]), num(&b["aft_max_deg"])])
        .collect();
    aft.push(-1.0);
    covers(&ticks[4], &aft, "β at ψ = 0°");

    // Deterministic: the same files on a rerun.
    let again = tmp.path().join("again");
    simulate_plot(&config, &again);
    same_figure(&out, &again, "run");

    // Without --plot no figure, and an earlier run's figure is removed.
    let o = simulate(&config, &again);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stdout(&o).contains("run.png"), "{}", stdout(&o));
    assert!(!again.join("run.png").exists() && !again.join("run.svg").exists());
}

#[test]
fn report_teetering_run_figure_draws_the_teeter_angle_between_the_stops() {
    let tmp = TempDir::new().unwrap();
    let example = Path::new(ROOT).join("examples/teetering_pushover.toml");
    let out = tmp.path().join("out");
    let svg = simulate_plot(&example, &out);
    assert!(svg.contains("teeter stop 7°") && svg.contains("teeter stop −7°"));
    assert!(svg.contains("teeter angle [deg]"));
    // No mass: no load factor. Rotor speed, shaft angle, β at 180° and 0°, teeter.
    let ticks = y_ticks(&svg);
    assert_eq!(ticks.len(), 5, "{ticks:?}");
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let t = &summary["teeter"];
    covers(
        &ticks[4],
        &[num(&t["min_deg"]), num(&t["max_deg"]), -7.0, 7.0],
        "teeter",
    );
    let rpm = &summary["rotor_speed"];
    covers(
        &ticks[0],
        &[num(&rpm["min_rpm"]), num(&rpm["max_rpm"])],
        "rpm",
    );
}

#[test]
fn report_piloted_run_figure_draws_the_load_factor_it_was_asked_for() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "pilot.toml", &piloted());
    let out = tmp.path().join("out");
    let svg = simulate_plot(&config, &out);
    for label in [
        "target n(t) (maneuver.load_factor)",
        "shaft angle α_s (pilot) [deg]",
        "load factor n [g]",
    ] {
        assert!(svg.contains(label), "no `{label}` in run.svg");
    }
    // The pilot does not fly the flight path: the airspeed is constant.
    assert!(!svg.contains(AIRSPEED_LABEL), "an airspeed panel");
    // The load-factor axis covers the target (1 → 0.2 → 1) and what was flown.
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let n = &summary["safety"]["load_factor"];
    let ticks = y_ticks(&svg);
    covers(
        &ticks[2],
        &[0.0, 0.2, 1.0, num(&n["min"]), num(&n["max"])],
        "load factor",
    );

    // Along the flight path the pushover dives and speeds up: the airspeed
    // panel follows the load factor, its axis covering history.csv's airspeeds.
    let config = write(
        tmp.path(),
        "path.toml",
        &format!("{}\n[pilot]\nflight_path = true\n", piloted()),
    );
    let out = tmp.path().join("path");
    let svg = simulate_plot(&config, &out);
    assert!(svg.contains(AIRSPEED_LABEL), "no airspeed panel");
    let v = history_column(&out, "airspeed_m_s");
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(v[0] == 36.48 && hi > 37.0, "{} to {hi}", v[0]);
    let ticks = y_ticks(&svg);
    assert_eq!(ticks.len(), 6, "{ticks:?}");
    covers(&ticks[3], &v, "airspeed");
}

/// The 30 ft rotor at θ0 = 6° and α_s = 4° for 2 s while a schedule takes
/// the airspeed from 36.48 m/s (until 0.5 s) to `end` m/s (at 1.5 s), with
/// an aircraft mass (the load factor).
fn airspeed_schedule(end: f64) -> String {
    format!(
        r#"
preset = "prototype-30ft"

[airfoil]
kind = "parametric"

[initial]
rotor_speed_rpm = 380.0

[maneuver]
duration_s = 2.0
airspeed_m_s = {{ t_s = [0.0, 0.5, 1.5], values = [36.48, 36.48, {end:?}], interpolation = "smooth" }}
collective_deg = 6.0
shaft_angle_deg = 4.0

[aircraft]
mass_kg = 1269.2
"#
    )
}

/// The values of column `name` of `dir/history.csv`.
fn history_column(dir: &Path, name: &str) -> Vec<f64> {
    let text = fs::read_to_string(dir.join("history.csv")).unwrap();
    let mut lines = text.lines();
    let i = lines
        .next()
        .unwrap()
        .split(',')
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in history.csv"));
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

const AIRSPEED_LABEL: &str = "airspeed V [m/s]";

#[test]
fn report_run_figure_draws_the_airspeed_when_it_varies() {
    let tmp = TempDir::new().unwrap();
    // The configuration `name`.toml run into `name`/ (or `again`/).
    let run = |name: &str, text: &str, again: bool| {
        let config = write(tmp.path(), &format!("{name}.toml"), text);
        let out = tmp.path().join(if again { "again" } else { name });
        simulate_plot(&config, &out);
        out
    };
    // 36.48 → 32 m/s: rotor speed, shaft angle, load factor, airspeed, β at 180° and 0°.
    let out = run("slowing", &airspeed_schedule(32.0), false);
    let svg = figure(&out, "run");
    assert!(svg.contains(AIRSPEED_LABEL), "no airspeed panel");
    let ticks = y_ticks(&svg);
    assert_eq!(ticks.len(), 6, "{ticks:?}");
    let v = history_column(&out, "airspeed_m_s");
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (lo - 32.0).abs() < 1e-9 && (hi - 36.48).abs() < 1e-9,
        "{lo} {hi}"
    );
    covers(&ticks[3], &v, "airspeed");
    // The panels around it are still the load factor and the flap at ψ = 180°.
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let n = &summary["safety"]["load_factor"];
    covers(
        &ticks[2],
        &[num(&n["min"]), num(&n["max"]), 0.0],
        "load factor",
    );
    let nose: Vec<f64> = summary["safety"]["flap_at_azimuth"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|b| [num(&b["fore_min_deg"]), num(&b["fore_max_deg"])])
        .collect();
    covers(&ticks[4], &nose, "β at ψ = 180°");
    // Deterministic: the same files on a rerun.
    let again = run("slowing", &airspeed_schedule(32.0), true);
    same_figure(&out, &again, "run");

    // 36.48 → 36.3 m/s, within 1 % of the mean: no airspeed panel, as at
    // a constant airspeed.
    let out = run("nearly_constant", &airspeed_schedule(36.3), false);
    let v = history_column(&out, "airspeed_m_s");
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(lo < 36.4, "the airspeed does change ({lo})");
    let svg = figure(&out, "run");
    assert!(!svg.contains(AIRSPEED_LABEL), "an airspeed panel");
    assert_eq!(y_ticks(&svg).len(), 5);
}

#[test]
fn safety_plot_draws_the_judged_run_and_needs_out() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "dip.toml", DIP_WITH_LIMITS);
    let out = tmp.path().join("out");
    let o = autorotor(&[
        "safety",
        path_str(&config),
        "--out",
        path_str(&out),
        "--plot",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = figure(&out, "run");
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    assert_eq!(summary["safety"]["hump_checked"], true);
    // The hump speed at the final inputs is a guide line when there is one.
    if let Some(h) = summary["safety"]["hump"]["hump_speed_rpm"].as_f64() {
        assert!(svg.contains("hump speed at the final inputs"), "{h}");
    }
    let o = autorotor(&["safety", path_str(&config), "--plot"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--out"), "{}", stderr(&o));
    let o = autorotor(&["simulate", path_str(&config), "--dry-run", "--plot"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--plot"), "{}", stderr(&o));
}

#[test]
fn report_torque_curve_figure_draws_its_equilibria() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    let out = tmp.path().join("out");
    let o = autorotor(&[
        "torque-curve",
        path_str(&config),
        "--out",
        path_str(&out),
        "--plot",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("torque_curve.png, torque_curve.svg"),
        "{}",
        stdout(&o)
    );
    let svg = figure(&out, "torque_curve");
    let eq = json(&fs::read_to_string(out.join("equilibria.json")).unwrap());
    let auto = num(&eq["autorotation_rpm"]);
    assert!(svg.contains("stable equilibrium"));
    assert!(
        svg.contains(&format!("autorotation {auto:.2} rpm")),
        "no autorotation {auto:.2} rpm in the SVG"
    );
    if let Some(h) = eq["hump_speed_rpm"].as_f64() {
        assert!(svg.contains(&format!("hump speed {h:.2} rpm")));
        assert!(svg.contains("unstable equilibrium"));
    }
    // The torque axis covers the scan's net torques and zero.
    let csv = fs::read_to_string(out.join("torque_curve.csv")).unwrap();
    let mut q: Vec<f64> = csv
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').nth(2)?.parse().ok())
        .collect();
    assert_eq!(q.len(), 5, "{csv}");
    q.push(0.0);
    covers(&y_ticks(&svg)[0], &q, "net torque");

    let again = tmp.path().join("again");
    let o = autorotor(&[
        "torque-curve",
        path_str(&config),
        "--out",
        path_str(&again),
        "--plot",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    same_figure(&out, &again, "torque_curve");
}

/// `sweep CONFIG ARGS --out DIR`.
fn sweep(config: &Path, out: &Path, args: &[&str]) -> std::process::Output {
    let mut all = vec!["sweep", path_str(config)];
    all.extend_from_slice(args);
    all.extend(["--out", path_str(out), "-q"]);
    autorotor(&all)
}

#[test]
fn report_sweep_figure_draws_its_keys_and_merges_to_the_same_figure() {
    let tmp = TempDir::new().unwrap();
    let config = write(tmp.path(), "steady.toml", STEADY);
    // 1-D: the trim's net torque against the shaft angle.
    let one = tmp.path().join("one");
    let axis = [
        "--values",
        "maneuver.shaft_angle_deg=3,4,5",
        "--analysis",
        "trim",
    ];
    let o = sweep(&config, &one, &[&axis[..], &["--plot"]].concat());
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = figure(&one, "sweep");
    assert!(svg.contains("maneuver.shaft_angle_deg [deg]"));
    assert!(svg.contains("net torque ⟨Q⟩ [N·m]"));
    let csv = fs::read_to_string(one.join("sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "net_torque_nm").unwrap();
    let mut q: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
        .collect();
    q.push(0.0);
    covers(&y_ticks(&svg)[0], &q, "net torque");

    // 2-D: one line per collective; sharded and merged, the same figure.
    let two = tmp.path().join("two");
    let grid = [
        "--values",
        "maneuver.shaft_angle_deg=3,4,5",
        "--values",
        "maneuver.collective_deg=5,6",
        "--analysis",
        "trim",
    ];
    let o = sweep(&config, &two, &[&grid[..], &["--plot"]].concat());
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = figure(&two, "sweep");
    assert!(
        !two.join("envelope.svg").exists(),
        "a steady sweep draws no map"
    );
    assert!(
        svg.contains("maneuver.collective_deg [deg]:"),
        "no legend heading"
    );
    assert!(svg.contains("maneuver.shaft_angle_deg [deg]"), "no x label");
    let parts = tmp.path().join("parts");
    for k in ["1/2", "2/2"] {
        let o = sweep(&config, &parts, &[&grid[..], &["--shard", k]].concat());
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let merged = tmp.path().join("merged");
    let o = autorotor(&[
        "merge",
        path_str(&parts),
        "--out",
        path_str(&merged),
        "--plot",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    same_figure(&two, &merged, "sweep");

    // --plot with a shard, or with three keys: refused before any point runs.
    let o = sweep(
        &config,
        &parts,
        &[&grid[..], &["--shard", "1/2", "--plot"]].concat(),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr_joined(&o).contains("--plot: a shard"),
        "{}",
        stderr(&o)
    );
    let three = [
        &grid[..],
        &["--values", "maneuver.airspeed_m_s=30,40", "--plot"],
    ]
    .concat();
    let o = sweep(&config, &tmp.path().join("three"), &three);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr_joined(&o).contains("--plot: the figure of a sweep draws 1-D and 2-D"));
    assert!(!tmp.path().join("three").exists());
}

#[test]
fn the_readme_pushover_runs_as_the_readme_says() {
    let tmp = TempDir::new().unwrap();
    let example = Path::new(ROOT).join("examples/pushover_plot.toml");
    let out = tmp.path().join("out");
    let svg = simulate_plot(&example, &out);
    let summary = json(&fs::read_to_string(out.join("summary.json")).unwrap());
    let s = &summary["safety"];
    assert_eq!(s["verdict"], "unsafe");
    assert_eq!(format!("{:.1}", num(&s["rotor_speed"]["min_rpm"])), "332.6");
    let contacts = s["contacts"].as_array().unwrap();
    assert_eq!(contacts.len(), 6);
    assert!(contacts.iter().all(|c| c["stop"] == "flap_down"));
    assert_eq!(contact_markers(&svg), 7);
    // The load factor starts at 1 g: the mass is the trim's lift over g0.
    let revs = fs::read_to_string(out.join("revolutions.csv")).unwrap();
    let n0: f64 = revs
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(5)
        .unwrap()
        .parse()
        .unwrap();
    assert!((n0 - 1.0).abs() < 0.01, "{n0}");
}

/// `envelope --plot`: the verdicts and the rotor speeds of the map, its
/// title counting the verdicts of sweep.csv, its rotor-speed axis covering
/// the rows; a rerun draws the same bytes.
#[test]
fn report_envelope_figure_draws_its_verdicts() {
    let tmp = TempDir::new().unwrap();
    let text = piloted().replace("duration_s = 3.0", "duration_s = 2.0");
    let config = write(tmp.path(), "pilot.toml", &text);
    let run = |out: &Path| {
        let o = autorotor(&[
            "envelope",
            path_str(&config),
            "--values",
            "maneuver.load_factor.dip.depth=0.2,0.8",
            "--out",
            path_str(out),
            "--plot",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    };
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run(&a);
    run(&b);
    same_figure(&a, &b, "sweep");
    assert!(
        !a.join("envelope.svg").exists(),
        "a 1-D envelope draws no map"
    );
    let svg = figure(&a, "sweep");
    let csv = fs::read_to_string(a.join("sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let count = |v: &str| rows.iter().filter(|r| r[col("verdict")] == v).count();
    let title = format!(
        "envelope over maneuver.load_factor.dip.depth (2 runs: {} safe, {} marginal, {} unsafe)",
        count("safe"),
        count("marginal"),
        count("unsafe")
    );
    assert!(
        texts(&svg).iter().any(|(_, t)| *t == title),
        "no title `{title}`"
    );
    let rpm: Vec<f64> = rows
        .iter()
        .map(|r| r[col("min_rotor_speed_rpm")].parse().unwrap())
        .collect();
    let ticks = y_ticks(&svg);
    covers(&ticks[1], &rpm, "min rotor speed");
}

/// An SVG rectangle: its corner, size and fill.
#[derive(Debug)]
struct Rect {
    x: i32,
    y: i32,
    w: i32,
    h: i32,
    fill: String,
}

/// The attribute `name` of an SVG tag.
fn attr<'a>(tag: &'a str, name: &str) -> &'a str {
    tag.split(&format!(" {name}=\""))
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or_else(|| panic!("no {name} in {tag}"))
}

/// The SVG's `<rect>`s, in order.
fn rects(svg: &str) -> Vec<Rect> {
    svg.split("<rect ")
        .skip(1)
        .map(|t| {
            let tag = &format!(" {}", &t[..t.find("/>").unwrap()]);
            let n = |a: &str| attr(tag, a).parse::<i32>().unwrap();
            Rect {
                x: n("x"),
                y: n("y"),
                w: n("width"),
                h: n("height"),
                fill: attr(tag, "fill").to_string(),
            }
        })
        .collect()
}

/// The SVG's `<polyline>`s: stroke width and points.
fn polylines(svg: &str) -> Vec<(u32, Vec<(i32, i32)>)> {
    svg.split("<polyline ")
        .skip(1)
        .map(|t| {
            let tag = &format!(" {}", &t[..t.find("/>").unwrap()]);
            let points = attr(tag, "points")
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            (attr(tag, "stroke-width").parse().unwrap(), points)
        })
        .collect()
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

/// `envelope --plot` over two keys: envelope.png/svg, one cell per grid
/// point in both maps, coloured by sweep.csv's margin (the diverging map at
/// margin / largest |margin|) and by its verdict, tiling the grid (the
/// first key across, the second up); a solid line along every cell edge
/// between an unsafe point and another, dashes along every edge between a
/// safe and a marginal one, and no other; each cell's margin written in
/// it; a rerun draws the same bytes.
#[test]
fn report_envelope_map_colours_its_cells_by_the_margins_and_bounds_the_verdicts() {
    let tmp = TempDir::new().unwrap();
    // Limits at 345 rpm: the six runs have margins either side of it and
    // all three verdicts.
    let text = format!(
        "{}\n[limits]\nmin_rotor_speed_rpm = 345.0\n",
        piloted().replace("duration_s = 3.0", "duration_s = 2.0")
    );
    let config = write(tmp.path(), "pilot.toml", &text);
    let run = |out: &Path| {
        let o = autorotor(&[
            "envelope",
            path_str(&config),
            "--values",
            "maneuver.load_factor.dip.depth=0.2,0.6,1.0",
            "--values",
            "maneuver.load_factor.dip.hold_s=0.3,1.0",
            "--out",
            path_str(out),
            "--plot",
            "-q",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    };
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run(&a);
    run(&b);
    same_figure(&a, &b, "envelope");
    same_figure(&a, &b, "sweep");
    let svg = figure(&a, "envelope");

    let csv = fs::read_to_string(a.join("sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 6);
    let verdict: Vec<&str> = rows.iter().map(|r| r[col("verdict")]).collect();
    let margin: Vec<f64> = rows
        .iter()
        .map(|r| r[col("min_rotor_speed_margin_rpm")].parse().unwrap())
        .collect();
    for v in ["safe", "marginal", "unsafe"] {
        assert!(verdict.contains(&v), "no {v} point: {verdict:?}");
    }
    assert!(margin.iter().any(|m| *m < 0.0) && margin.iter().any(|m| *m > 0.0));
    let scale = margin.iter().fold(0.0f64, |s, m| s.max(m.abs()));

    // The cells: the large filled rectangles (not the background), the
    // margin map's six, then the verdict map's, in grid order.
    let cells: Vec<Rect> = rects(&svg)
        .into_iter()
        .filter(|r| r.w >= 40 && r.h >= 40 && r.fill != "none" && (r.x, r.y) != (0, 0))
        .collect();
    assert_eq!(cells.len(), 12, "{cells:?}");
    let (m, v) = cells.split_at(6);
    let verdict_rgb = |v: &str| match v {
        "safe" => (0, 158, 115),
        "marginal" => (230, 159, 0),
        "unsafe" => (213, 94, 0),
        other => panic!("verdict {other}"),
    };
    for k in 0..6 {
        let expected = autorotor_report::plot::heat::diverging(margin[k] / scale);
        assert_eq!(m[k].fill, hex(expected), "cell {k}, margin {}", margin[k]);
        assert_eq!(v[k].fill, hex(verdict_rgb(verdict[k])), "cell {k}");
        let (i, j) = (k / 2, k % 2);
        if j == 1 {
            assert_eq!(m[k].y + m[k].h, m[k - 1].y, "hold_s runs up: {k}");
            assert_eq!(m[k].x, m[k - 1].x);
        }
        if i > 0 {
            assert_eq!(m[k - 2].x + m[k - 2].w, m[k].x, "depth runs across: {k}");
        }
    }
    let words: Vec<String> = texts(&svg).into_iter().map(|(_, t)| t).collect();
    for (k, mg) in margin.iter().enumerate() {
        let number = format!("{mg:+.1}").replace('-', "−");
        assert!(words.contains(&number), "cell {k}: no {number}");
    }
    for t in [
        "maneuver.load_factor.dip.depth [–]",
        "maneuver.load_factor.dip.hold_s [s]",
        "0.2",
        "0.6",
        "1.0",
        "0.3",
        "min rotor speed margin [rpm]",
        "margin of the minimum rotor speed to its 345 rpm limit",
        "unsafe region boundary",
        "safe | marginal boundary",
        "envelope map over maneuver.load_factor.dip.depth × maneuver.load_factor.dip.hold_s \
         (6 runs: 1 safe, 3 marginal, 2 unsafe)",
    ] {
        assert!(words.iter().any(|w| w == t), "no text `{t}`");
    }
    assert!(!svg.contains("failed (no result)"));

    // The boundaries: the shared edge of each pair of neighbours whose
    // verdicts differ, in pixels (as a set of its two end points).
    let mut solid = Vec::new();
    let mut dashed = Vec::new();
    let edge_of = |p: usize, q: usize| -> [(i32, i32); 2] {
        if q == p + 1 {
            // q above p.
            [(m[p].x, m[p].y), (m[p].x + m[p].w, m[p].y)]
        } else {
            // q right of p.
            [(m[q].x, m[q].y), (m[q].x, m[q].y + m[q].h)]
        }
    };
    for p in 0..6 {
        for q in [p + 1, p + 2] {
            if q >= 6 || (q == p + 1 && p % 2 == 1) || verdict[p] == verdict[q] {
                continue;
            }
            let edge = edge_of(p, q);
            if verdict[p] == "unsafe" || verdict[q] == "unsafe" {
                solid.push(edge);
            } else {
                dashed.push(edge);
            }
        }
    }
    assert!(!solid.is_empty() && !dashed.is_empty());
    let top = m.iter().map(|c| c.y).min().unwrap();
    let lines: Vec<(u32, Vec<(i32, i32)>)> = polylines(&svg)
        .into_iter()
        .filter(|(w, pts)| (*w == 4 || *w == 5) && pts.iter().all(|p| p.1 >= top))
        .collect();
    let solid_drawn: Vec<&Vec<(i32, i32)>> =
        lines.iter().filter(|l| l.0 == 5).map(|l| &l.1).collect();
    assert_eq!(
        solid_drawn.len(),
        solid.len(),
        "{solid_drawn:?} vs {solid:?}"
    );
    for e in &solid {
        assert!(
            solid_drawn
                .iter()
                .any(|l| l.len() == 2 && l.contains(&e[0]) && l.contains(&e[1])),
            "no solid line along {e:?}"
        );
    }
    // Each dash lies on a safe | marginal edge, and each such edge has some.
    let on = |p: (i32, i32), e: &[(i32, i32); 2]| {
        let (lo, hi) = (e[0].min(e[1]), e[0].max(e[1]));
        (lo.0..=hi.0).contains(&p.0) && (lo.1..=hi.1).contains(&p.1)
    };
    let dashes: Vec<&Vec<(i32, i32)>> = lines.iter().filter(|l| l.0 == 4).map(|l| &l.1).collect();
    for d in &dashes {
        assert!(
            dashed.iter().any(|e| d.iter().all(|&p| on(p, e))),
            "a dash off the safe | marginal edges: {d:?}"
        );
    }
    for e in &dashed {
        assert!(
            dashes.iter().any(|d| d.iter().all(|&p| on(p, e))),
            "no dashes along {e:?}"
        );
    }
}
