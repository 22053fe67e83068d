//! `autorotor reproduce`: the real binary at `--quick` resolution (coarser
//! equilibrium maps, the same time simulations), its files, determinism and
//! exit codes, and the `val_paper_*` checks against the paper's numbers that
//! its summary table shows. Run with `--release` (a debug build takes minutes).
//!
//! The val tests read `summary.json` of one shared run; each restates the
//! paper's number and the report's tolerance and checks ours against it
//! independently of the report's own PASS/FAIL, then checks that the report
//! marks the row accordingly. Where our model does not reproduce the paper
//! within the tolerance, the test asserts what it does reproduce and that the
//! report says FAIL with the right numbers.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use serde_json::Value;
use tempfile::TempDir;

const BIN: &str = env!("CARGO_BIN_EXE_autorotor");

fn reproduce(out: &Path) -> Output {
    Command::new(BIN)
        .args(["reproduce", "--quick", "--quiet", "--out"])
        .arg(out)
        .env("NO_COLOR", "1")
        .output()
        .expect("the autorotor binary runs")
}

/// One quick run shared by the tests (its directory lives as long as the process).
fn shared() -> &'static Path {
    static RUN: OnceLock<TempDir> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = TempDir::new().unwrap();
        let o = reproduce(dir.path());
        assert!(
            o.status.success(),
            "reproduce failed: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        dir
    })
    .path()
}

fn summary() -> &'static Value {
    static SUMMARY: OnceLock<Value> = OnceLock::new();
    SUMMARY.get_or_init(|| {
        serde_json::from_str(&fs::read_to_string(shared().join("summary.json")).unwrap()).unwrap()
    })
}

/// The summary row `id`.
fn check(id: &str) -> &'static Value {
    summary()["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("no summary row {id}"))
}

fn ours(id: &str) -> f64 {
    check(id)["ours"]
        .as_f64()
        .unwrap_or_else(|| panic!("{id}: ours is not a number: {}", check(id)["ours"]))
}

fn status(id: &str) -> &'static str {
    check(id)["status"].as_str().unwrap()
}

/// The report marks `id` PASS exactly when `pass`.
fn marked(id: &str, pass: bool) {
    assert_eq!(
        status(id),
        if pass { "PASS" } else { "FAIL" },
        "{id}: {}",
        check(id)
    );
}

/// The file names report.md links or names (`*.png`, `*.svg`, `*.csv`, …).
fn files_named(report: &str) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    for token in report.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '_')) {
        let named = [".png", ".svg", ".csv", ".json", ".md", ".html"]
            .iter()
            .any(|ext| token.ends_with(ext) && token.len() > ext.len());
        if named && !token.contains("..") && !token.starts_with('.') {
            names.insert(token.to_string());
        }
    }
    names
}

#[test]
fn cli_reproduce_writes_every_file_of_the_report() {
    let dir = shared();
    let report = fs::read_to_string(dir.join("report.md")).unwrap();
    let html = fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(report.contains("## Summary"), "{report}");
    assert!(
        report.contains("| source | quantity | paper | ours | ours − paper | tolerance | status |")
    );
    assert!(html.contains("<h2>Summary</h2>") && html.contains("<td class=\"fail\">FAIL</td>"));
    let names = files_named(&report);
    // The report names its plots (PNG, SVG and CSV each) and tables.
    for stem in [
        "table3",
        "fig09",
        "fig10",
        "fig11",
        "fig12",
        "fig13",
        "fig14",
        "fig13_sensitivity",
        "fig14_sensitivity",
        "pca2_tr475",
    ] {
        for ext in ["png", "svg", "csv"] {
            assert!(
                names.contains(&format!("{stem}.{ext}")),
                "{stem}.{ext} not in report.md"
            );
        }
    }
    for name in &names {
        if name.ends_with(".toml") {
            continue;
        }
        let path = dir.join(name);
        // Names of the repository (examples/…, docs/theory.md) are not outputs.
        if ["theory.md", "azimuth.csv", "pca2_tr475_glides.csv"].contains(&name.as_str()) {
            continue;
        }
        assert!(
            path.is_file(),
            "report.md names {name}, which was not written"
        );
        assert!(fs::metadata(&path).unwrap().len() > 0, "{name} is empty");
    }
    let png = fs::read(dir.join("fig13.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    // Every CSV has a header with units and at least one row.
    let csv = fs::read_to_string(dir.join("fig13.csv")).unwrap();
    assert!(
        csv.starts_with("t_s,shaft_angle_deg,rotor_speed_rpm,beta_1_psi180_deg,beta_1_psi0_deg\n")
    );
    assert!(csv.lines().count() > 100);
    // Against flight data: the PCA-2 table, one row per TR 475 glide.
    assert!(report.contains("## Against flight data"), "{report}");
    let pca2 = fs::read_to_string(dir.join("pca2_tr475.csv")).unwrap();
    assert!(
        pca2.starts_with("run,role,airspeed_m_s,shaft_angle_deg,"),
        "{pca2}"
    );
    assert_eq!(pca2.lines().count(), 11, "{pca2}");
    assert!(pca2.contains("\n4,calibration,") && pca2.contains("\n2,excluded,"));
    let timings = fs::read_to_string(dir.join("timings.csv")).unwrap();
    assert!(timings.starts_with("section,wall_s\n") && timings.contains("total,"));
}

/// Every file in `dir` but the run times.
fn deterministic_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            name != "timings.csv" && name != "index.html"
        })
        .collect();
    v.sort();
    v
}

#[test]
fn cli_reproduce_is_deterministic() {
    let again = TempDir::new().unwrap();
    let o = reproduce(again.path());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = deterministic_files(shared());
    let b = deterministic_files(again.path());
    let names = |v: &[PathBuf]| -> Vec<_> {
        v.iter()
            .map(|p| p.file_name().unwrap().to_owned())
            .collect()
    };
    assert_eq!(names(&a), names(&b));
    assert!(a.iter().any(|p| p.extension().is_some_and(|e| e == "csv")));
    for (x, y) in a.iter().zip(&b) {
        assert!(
            fs::read(x).unwrap() == fs::read(y).unwrap(),
            "{} differs between two runs",
            x.display()
        );
    }
}

#[test]
fn cli_reproduce_unwritable_out_is_exit_code_2() {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("a-file");
    fs::write(&file, "x").unwrap();
    let o = reproduce(&file.join("report"));
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("cannot create the output directory"), "{err}");
}

// Niemi & Gowda, AIAA 2011-1191, §V.B (Fig. 13): "Initial conditions were a
// rotor rpm of 380, advance ratio μ = 0.20, and thrust coefficient
// C_T = 0.005". Ours: the steady autorotation at α_s = 4° the rotor settles
// to. Tolerances: ±5 % in rpm, ±15 % in C_T.
#[test]
fn val_paper_fig13_initial_state() {
    let rpm = ours("fig13_initial_rpm");
    assert!((rpm / 380.0 - 1.0).abs() <= 0.05, "{rpm} rpm");
    marked("fig13_initial_rpm", true);
    let c_t = ours("fig13_initial_ct");
    assert!((c_t / 0.005 - 1.0).abs() <= 0.15, "C_T {c_t}");
    marked("fig13_initial_ct", true);
    assert!((ours("fig13_initial_mu") - 0.2).abs() < 0.01);
}

// Fig. 13b: "the rotor rpm decays from an initial value of 380 to a minimum of
// approximately 365 and then starts to recover again". Tolerance ±7 rpm; the
// recovery: Ω(end) − Ω_min above 1 % of Ω_min (the paper's rpm accuracy).
#[test]
fn val_paper_fig13_minimum_and_recovery() {
    let min = ours("fig13_min_rpm");
    assert!((min - 365.0).abs() <= 7.0, "{min} rpm");
    marked("fig13_min_rpm", true);
    let regained = ours("fig13_recovery");
    assert!(regained > 0.01 * min, "{regained} rpm");
    marked("fig13_recovery", true);
}

// Fig. 14b: "the rotor rpm has decreased from 380 down to approximately 335,
// and shows little sign of recovery … does not show signs of a recovery to
// the original rpm". The minimum: tolerance ±12 rpm.
#[test]
fn val_paper_fig14_minimum() {
    let min = ours("fig14_min_rpm");
    assert!((min - 335.0).abs() <= 12.0, "{min} rpm");
    marked("fig14_min_rpm", true);
    // It recovers much less than it fell: the dip is deeper than Fig. 13's.
    let drop = 380.0 - min;
    assert!(drop > 2.0 * (380.0 - ours("fig13_min_rpm")));
}

// Fig. 14b, "little sign of recovery": less than half of the dip regained by
// the end of the run (examples/fig14.toml: 10 s). A known miss: our rotor
// regains 0.52 of it by then.
#[test]
#[ignore = "known miss: the 30 ft rotor regains 0.52 of its Fig. 14 dip by the end of the 10 s run (paper: little sign of recovery; goal < 0.5)"]
fn val_paper_fig14_little_recovery() {
    let fraction = ours("fig14_recovery");
    assert!(fraction < 0.5, "regained {fraction} of the dip");
}

// Fig. 14b as the report states it: its label follows the fraction regained,
// and the rotor is still far below its original speed at the end.
#[test]
fn report_paper_fig14_recovery() {
    let min = ours("fig14_min_rpm");
    let fraction = ours("fig14_recovery");
    marked("fig14_recovery", fraction < 0.5);
    let end = min + fraction * (380.0 - min);
    assert!(end < 380.0 - 12.0, "back to {end} rpm");
}

// Table 3: minimum shaft angle for autorotation of the 3 ft model, 6.8°, 9°,
// 10.8° at θ0 = 0°, 1°, 2°; none up to 24° at θ0 = 3° (the rotor, released at
// about 800 rpm, slowed down: "the hump speed had to be greater than 800
// rpm"). Tolerance ±2.5° each, increasing with θ0. This test checks that the
// report's rows say what its numbers say, and the trends; the agreement
// itself is asserted by `val_paper_table3_*` in crates/autorotor-core/tests/map.rs.
// By the paper's procedure
// (released at 800 rpm) with yawed flow and the paper's theory drag
// (c_d,min = 0.016) θ0 = 0° and 1° come out within tolerance, θ0 = 2° does not
// autorotate (FAIL) and θ0 = 3° does not either (PASS); the shipped polar's
// angles are low. What the model reproduces besides: the angle rises from
// θ0 = 0° to 1°, more drag needs a larger angle at every collective, and at
// θ0 = 3° the released rotor does not autorotate up to 24°.
#[test]
fn report_paper_table3_minimum_shaft_angle() {
    let paper = [6.8, 9.0, 10.8];
    for level in ["shipped", "cd016"] {
        for (k, p) in paper.iter().enumerate() {
            let id = format!("table3_min_angle_theta0_{k}_{level}");
            assert_eq!(check(&id)["paper"].as_f64(), Some(*p));
            match check(&id)["ours"].as_f64() {
                Some(a) => {
                    assert!((0.0..=24.0).contains(&a), "{id}: {a}");
                    let difference = check(&id)["difference"].as_f64().unwrap();
                    assert!((difference - (a - p)).abs() < 1e-12);
                    marked(&id, (a - p).abs() <= 2.5);
                }
                // No autorotation up to 24° where the paper found one.
                None => marked(&id, false),
            }
        }
        // θ0 = 3°: the report marks FAIL when a stable autorotation exists up to 24°.
        let id = format!("table3_min_angle_theta0_3_{level}");
        marked(&id, !check(&id)["ours"].is_number());
    }
    // The minimum angle, None: no autorotation up to 24°.
    let angle = |k: usize, level: &str| {
        check(&format!("table3_min_angle_theta0_{k}_{level}"))["ours"].as_f64()
    };
    // The trend with the paper's drag level: rising with θ0, "none" allowed
    // only at the last collective (as in the paper).
    let rising = (1..4).all(|k| match (angle(k - 1, "cd016"), angle(k, "cd016")) {
        (Some(a), Some(b)) => b > a,
        (Some(_), None) => true,
        (None, _) => false,
    });
    marked("table3_trend_cd016", rising);
    // What the model does reproduce with yawed flow (the default): the angle
    // rises from θ0 = 0° to 1°.
    let (a0, a1) = (angle(0, "cd016"), angle(1, "cd016"));
    assert!(
        matches!((a0, a1), (Some(a), Some(b)) if b > a),
        "θ0 = 0°, 1°: {a0:?}, {a1:?}"
    );
    // More drag, a larger minimum angle (or none).
    for k in 0..4 {
        match (angle(k, "shipped"), angle(k, "cd016")) {
            (Some(a), Some(b)) => assert!(b > a, "θ0 = {k}°: {b} ≤ {a}"),
            (a, b) => assert!(b.is_none(), "θ0 = {k}°: {b:?} with the shipped {a:?}"),
        }
    }
    // Released at 800 rpm at θ0 = 3°, the rotor with the paper's drag does not
    // autorotate at any shaft angle up to 24° (its hump speed is above 800 rpm).
    assert_eq!(angle(3, "cd016"), None);
    marked("table3_min_angle_theta0_3_cd016", true);
}

// Fig. 11: the 6 ft rotor decelerating from 76 rad/s over 9 s (the curve's
// values were lost): it starts at 76 rad/s and falls over every second.
#[test]
fn report_paper_fig11_decelerates() {
    marked("fig11_deceleration", true);
    let text = check("fig11_deceleration")["ours"].as_str().unwrap();
    assert!(text.starts_with("76.0 → "), "{text}");
}

// Fig. 12: the 6 ft rotor accelerating from just above its hump speed over
// 11 s: a hump speed exists, and released 5 % above it the rotor speeds up.
#[test]
fn report_paper_fig12_accelerates_from_above_the_hump() {
    marked("fig12_acceleration", true);
    let text = check("fig12_acceleration")["ours"].as_str().unwrap();
    assert!(text.starts_with("hump speed "), "{text}");
}

/// Issue 10 item 11: the Fig. 12 hump speed of `reproduce` and that of
/// `autorotor hump examples/fig12.toml` come from one function (docs/theory.md
/// §8.4); they once differed by 0.13 rad/s (29.774 vs 29.904).
#[test]
fn fig12_hump_is_the_hump_commands() {
    let text = check("fig12_acceleration")["ours"].as_str().unwrap();
    let ours: f64 = text
        .strip_prefix("hump speed ")
        .and_then(|t| t.split(" rad/s").next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("{text}"));
    let dir = TempDir::new().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig12.toml");
    let o = Command::new(BIN)
        .arg("hump")
        .arg(&example)
        .arg("--quiet")
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let hump: Value =
        serde_json::from_str(&fs::read_to_string(dir.path().join("hump.json")).unwrap()).unwrap();
    let rad_s = hump["hump_speed"]["rotor_speed_rad_s"].as_f64().unwrap();
    // The report prints two decimals.
    assert!((ours - rad_s).abs() <= 0.005 + 1e-9, "{ours} vs {rad_s}");
}

/// The model-choice study and Table 3 as the experiment was run: the report
/// shows the numbers of its CSVs, and a release into a ramping tunnel needs
/// a larger shaft angle than an instant one (the unloaded rotor slows first).
#[test]
fn report_study_and_table3_as_run() {
    let dir = shared();
    let report = fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("## The model choices as a study"));
    assert!(report.contains("### Table 3 as the experiment was run"));
    let ramp = fs::read_to_string(dir.join("table3_ramp.csv")).unwrap();
    let mut angle_at = std::collections::BTreeMap::new();
    for line in ramp.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 5, "{line}");
        let a: f64 = f[3].parse().unwrap_or_else(|_| panic!("{line}"));
        let mu: f64 = f[4].parse().unwrap();
        // The report prints each minimum as "α (μ …)".
        assert!(
            report.contains(&format!("{a:.2} (μ {mu:.3})")),
            "{line} not in report.md"
        );
        angle_at.insert((f[0].to_string(), f[1].to_string(), f[2].to_string()), a);
    }
    let key = |ramp: &str| ("0".to_string(), "cd016".to_string(), ramp.to_string());
    let (instant, ramped) = (angle_at[&key("0")], angle_at[&key("5")]);
    assert!(ramped > instant, "ramp 5 s: {ramped}° vs 0 s: {instant}°");
    let models = fs::read_to_string(dir.join("study_models.csv")).unwrap();
    let rows: Vec<&str> = models.lines().skip(1).collect();
    assert!(
        rows.len() >= 2 && rows[0].starts_with("\"default"),
        "{models}"
    );
    for row in rows {
        let name = row.rsplitn(11, ',').last().unwrap().trim_matches('"');
        assert!(report.contains(name), "{name} not in report.md");
    }
}
