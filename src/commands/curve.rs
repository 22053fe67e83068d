//! `autorotor torque-curve` (the net torque over the `[equilibria]` range and
//! its equilibria) and `autorotor hump` (the hump speed and what a released
//! rotor does; or, with `--min-shaft-angle`, the paper's Table 3 question:
//! the smallest shaft angle at which a rotor released at the release speed
//! autorotates).

use autorotor_core::equilibria::JUMP_TOLERANCE;
use autorotor_core::map::{minimum_shaft_angle_map, Criterion as MapCriterion, MapOptions};
use autorotor_core::units::{deg_to_rad, rad_to_deg};
use serde::Serialize;

use super::{inputs_line, open_out, unsolved, wrote, Header, ScanJson};
use crate::cli::{Criterion, HumpArgs, Interval, TorqueCurveArgs};
use crate::config::resolve::SHAFT_ANGLE_LIMIT_DEG;
use crate::config::{self, Purpose, Resolved};
use crate::error::AppError;
use crate::files;
use crate::format::{csv_num, json_pretty, significant as sig, user_units};
use crate::steady::curve::CurveAnalysis;
use crate::steady::summary::{rpm_of, EquilibriumJson, ReleaseJson};
use crate::steady::{self, SteadyInputs, SteadySetup};

/// File names in the output directory.
pub const TORQUE_CURVE_CSV: &str = "torque_curve.csv";
pub const EQUILIBRIA_JSON: &str = "equilibria.json";
pub const HUMP_JSON: &str = "hump.json";

/// Default `--range` of `hump --min-shaft-angle`, degrees.
const MIN_SHAFT_ANGLE_RANGE_DEG: Interval = Interval { lo: 0.0, hi: 45.0 };

const CURVE_HELP: &str = "a smaller numerics.step_deg, or another [equilibria] range, may help; \
                          torque_curve.csv (torque-curve) shows the scan (exit code 1)";

/// The equilibria of an analysis as JSON, sorted by rotor speed.
fn equilibria_json(
    a: &CurveAnalysis,
    setup: &SteadySetup,
) -> Result<Vec<EquilibriumJson>, AppError> {
    let eqs = a.equilibria.as_ref().map_err(|e| {
        unsolved(
            format!("refining an equilibrium of the torque curve failed: {e}"),
            CURVE_HELP,
        )
    })?;
    eqs.iter()
        .map(|e| EquilibriumJson::new(e, &setup.model).map_err(|m| unsolved(m, CURVE_HELP)))
        .collect()
}

/// "  scan: 40 rotor speeds from 38 to 760 rpm (40 trimmed)".
/// Failed scan trims are listed with their speeds and the first error, and
/// the refinement tolerances are stated (docs/theory.md §8.4).
fn scan_line(setup: &SteadySetup, a: &CurveAnalysis) -> String {
    let failed = a.failed_points();
    let trimmed = if failed.is_empty() {
        format!("{} trimmed", a.converged_points())
    } else {
        let speeds: Vec<String> = failed.iter().map(|(rpm, _)| sig(*rpm, 6)).collect();
        format!(
            "{} of {} trimmed; no periodic trim at {} rpm: {}",
            a.converged_points(),
            a.curve.len(),
            speeds.join(", "),
            failed[0].1
        )
    };
    format!(
        "  scan: {} ({trimmed})\n  refined: roots to {:e} and jumps of ⟨Q⟩ to {:e} relative in rotor speed\n",
        setup.scan.describe(),
        setup.options.omega_tolerance,
        JUMP_TOLERANCE
    )
}

fn release_line(setup: &SteadySetup, a: &CurveAnalysis) -> (ReleaseJson, String) {
    let omega = setup.scan.release_rad_s();
    let r = ReleaseJson::new(setup.scan.release_rpm, &a.release(omega));
    let line = format!("  {}\n", r.describe());
    (r, line)
}

#[derive(Serialize)]
struct EquilibriaFile {
    #[serde(flatten)]
    header: Header,
    scan: ScanJson,
    /// Every equilibrium found, sorted by rotor speed.
    equilibria: Vec<EquilibriumJson>,
    /// The lowest unstable equilibrium.
    hump_speed_rpm: Option<f64>,
    /// The fastest stable equilibrium (the free autorotation trim).
    autorotation_rpm: Option<f64>,
    release: ReleaseJson,
}

fn load(path: &std::path::Path) -> Result<(config::Loaded, SteadySetup), AppError> {
    let loaded = config::load(path, Purpose::Steady)?;
    let setup = steady::setup(&loaded)?;
    Ok((loaded, setup))
}

/// Run `autorotor torque-curve`.
pub fn torque_curve(args: &TorqueCurveArgs) -> Result<(), AppError> {
    let (loaded, setup) = load(&args.config)?;
    let res = &loaded.resolved;
    let out = &args.out;
    let resolved = open_out(out, res, &[TORQUE_CURVE_CSV, EQUILIBRIA_JSON])?;
    let a = CurveAnalysis::run(&setup);
    let csv = files::write(out, TORQUE_CURVE_CSV, &a.csv(&setup.model))?;
    let eqs = equilibria_json(&a, &setup)?;
    let (release, release_text) = release_line(&setup, &a);
    let file = EquilibriaFile {
        header: Header::new(res, SteadyInputs::of(res)),
        scan: ScanJson::new(&setup.scan, a.converged_points()),
        hump_speed_rpm: a.hump().map(|e| rpm_of(e.omega_rad_s)),
        autorotation_rpm: a.fastest_stable().map(|e| rpm_of(e.omega_rad_s)),
        equilibria: eqs,
        release,
    };
    let json = files::write(out, EQUILIBRIA_JSON, &json_pretty(&file))?;
    if !args.quiet {
        let mut text = steady::heading("torque-curve", res);
        text.push_str(&inputs_line(&file.header.inputs));
        text.push_str(&scan_line(&setup, &a));
        if file.equilibria.is_empty() {
            text.push_str("  no equilibrium in the scanned range: ⟨Q⟩ keeps its sign\n");
        } else {
            text.push_str("  equilibria (⟨Q⟩ = 0):\n");
            for e in &file.equilibria {
                let hump = if Some(e.classification.rotor_speed_rpm) == file.hump_speed_rpm {
                    " (hump speed)"
                } else {
                    ""
                };
                text.push_str(&format!("    {}{hump}\n", e.describe()));
            }
        }
        text.push_str(&release_text);
        text.push_str(&wrote(&[csv, json, resolved], out));
        print!("{text}");
    }
    Ok(())
}

#[derive(Serialize)]
struct HumpFile {
    #[serde(flatten)]
    header: Header,
    scan: ScanJson,
    /// The lowest unstable equilibrium's rotor speed; null: none in the range.
    hump_speed_rpm: Option<f64>,
    hump_speed: Option<EquilibriumJson>,
    stable_equilibria: Vec<EquilibriumJson>,
    release: ReleaseJson,
}

#[derive(Serialize)]
struct MinShaftAngleSearch {
    /// "release" or "exists" (`--criterion`).
    criterion: &'static str,
    /// The release speed of the "release" criterion.
    release_rotor_speed_rpm: Option<f64>,
    shaft_angle_range_deg: [f64; 2],
    min_rotor_speed_rpm: f64,
    max_rotor_speed_rpm: f64,
}

#[derive(Serialize)]
struct MinShaftAngleFile {
    #[serde(flatten)]
    header: Header,
    search: MinShaftAngleSearch,
    /// The smallest shaft angle at which the released rotor autorotates.
    minimum_shaft_angle_deg: f64,
    /// The stable autorotation it reaches there.
    equilibrium: EquilibriumJson,
}

/// Run `autorotor hump`.
pub fn hump(args: &HumpArgs) -> Result<(), AppError> {
    let (loaded, setup) = load(&args.config)?;
    let res = &loaded.resolved;
    let resolved = match &args.out {
        Some(out) => Some(open_out(out, res, &[HUMP_JSON])?),
        None => None,
    };
    let (json, mut text) = if args.min_shaft_angle {
        let range = args.range.unwrap_or(MIN_SHAFT_ANGLE_RANGE_DEG);
        min_shaft_angle(res, &setup, range, args.criterion)?
    } else {
        hump_speed(res, &setup)?
    };
    if let (Some(out), Some(resolved)) = (&args.out, resolved) {
        let path = files::write(out, HUMP_JSON, &json)?;
        text.push_str(&wrote(&[path, resolved], out));
    }
    if !args.quiet {
        print!("{text}");
    }
    Ok(())
}

/// The hump speed, the stable equilibria and the release outcome.
fn hump_speed(res: &Resolved, setup: &SteadySetup) -> Result<(String, String), AppError> {
    let a = CurveAnalysis::run(setup);
    let eqs = equilibria_json(&a, setup)?;
    let hump_rpm = a.hump().map(|e| rpm_of(e.omega_rad_s));
    let hump = eqs
        .iter()
        .find(|e| Some(e.classification.rotor_speed_rpm) == hump_rpm)
        .cloned();
    let stable: Vec<EquilibriumJson> = eqs
        .into_iter()
        .filter(|e| e.classification.stability == "stable")
        .collect();
    let (release, release_text) = release_line(setup, &a);
    let inputs = SteadyInputs::of(res);
    let mut text = steady::heading("hump", res);
    text.push_str(&inputs_line(&inputs));
    text.push_str(&scan_line(setup, &a));
    match &hump {
        Some(h) => text.push_str(&format!(
            "  hump speed (lowest unstable equilibrium): {}\n",
            h.describe()
        )),
        None => text.push_str(&format!(
            "  no hump speed in the range: no unstable equilibrium between {} and {} rpm\n",
            sig(setup.scan.min_rpm, 5),
            sig(setup.scan.max_rpm, 5)
        )),
    }
    if stable.is_empty() {
        text.push_str("  no stable equilibrium in the range\n");
    } else {
        text.push_str("  stable equilibria:\n");
        for e in &stable {
            text.push_str(&format!("    {}\n", e.describe()));
        }
    }
    text.push_str(&release_text);
    let file = HumpFile {
        header: Header::new(res, inputs),
        scan: ScanJson::new(&setup.scan, a.converged_points()),
        hump_speed_rpm: hump_rpm,
        hump_speed: hump,
        stable_equilibria: stable,
        release,
    };
    Ok((json_pretty(&file), text))
}

/// `hump --min-shaft-angle`.
fn min_shaft_angle(
    res: &Resolved,
    setup: &SteadySetup,
    range: Interval,
    criterion: Criterion,
) -> Result<(String, String), AppError> {
    // The same limit as maneuver.shaft_angle_deg (docs/theory.md §3.5).
    let limit = SHAFT_ANGLE_LIMIT_DEG;
    if !(range.lo >= -limit && range.hi <= limit) {
        return Err(AppError::Usage(format!(
            "--range {}:{}: the shaft-angle range must lie within −{limit}° to {limit}° \
             (the limit of maneuver.shaft_angle_deg)",
            csv_num(range.lo),
            csv_num(range.hi)
        )));
    }
    let scan = &setup.scan;
    let core_criterion = match criterion {
        Criterion::Release => MapCriterion::Release {
            omega0_rad_s: scan.release_rad_s(),
        },
        Criterion::Exists => MapCriterion::Exists,
    };
    let options = MapOptions {
        scan_points: scan.points,
        equilibrium: setup.options,
        ..MapOptions::new(scan.min_rad_s(), scan.max_rad_s())
    };
    // 1° steps from the top of the range down (the map's columns follow the
    // flapping branches from the well-damped high angles), then bisected.
    let steps = ((range.hi - range.lo) / 1.0).ceil().max(1.0) as usize;
    let angles: Vec<f64> = (0..=steps)
        .map(|k| deg_to_rad(range.hi - (range.hi - range.lo) * k as f64 / steps as f64))
        .collect();
    let found = minimum_shaft_angle_map(
        &setup.model,
        &setup.maneuver,
        &angles,
        core_criterion,
        &options,
        deg_to_rad(0.005),
    )
    .map(|(_, minimum)| minimum)
    .map_err(|e| {
        unsolved(
            format!("the minimum-shaft-angle search failed: {e}"),
            CURVE_HELP,
        )
    })?;
    let who = match criterion {
        Criterion::Release => format!("a rotor released at {} rpm", sig(scan.release_rpm, 6)),
        Criterion::Exists => "the rotor".to_string(),
    };
    let Some(found) = found else {
        return Err(unsolved(
            format!(
                "{who} autorotates at no shaft angle from {}° to {}° (rotor speeds {} to {} rpm)",
                csv_num(range.lo),
                csv_num(range.hi),
                sig(scan.min_rpm, 5),
                sig(scan.max_rpm, 5)
            ),
            "widen --range, or change equilibria.release_rotor_speed_rpm or the rotor-speed \
             range (exit code 1)",
        ));
    };
    // In degrees as the search's grid has it (3.0625, not 3.0625000000000004).
    let angle_deg = user_units(found.shaft_angle_rad, rad_to_deg, deg_to_rad);
    let eq = EquilibriumJson::new(&found.equilibrium, &setup.model)
        .map_err(|m| unsolved(m, CURVE_HELP))?;
    let inputs = SteadyInputs::of(res);
    let mut text = steady::heading("hump --min-shaft-angle", res);
    text.push_str(&format!(
        "  steady inputs (the manoeuvre at t = 0, shaft angle searched): V = {} m/s, θ0 = {}°, \
         Q_ext = {} N·m\n",
        csv_num(inputs.airspeed_m_s),
        csv_num(inputs.collective_deg),
        csv_num(inputs.external_torque_nm)
    ));
    let at_bottom = if found.shaft_angle_rad <= deg_to_rad(range.lo) {
        "; the bottom of the range: it may autorotate below it too"
    } else {
        ""
    };
    let how = match criterion {
        Criterion::Release => format!("after a release at {} rpm", sig(scan.release_rpm, 6)),
        Criterion::Exists => "(a stable root of the net torque at μ < 0.9, not a jump)".to_string(),
    };
    text.push_str(&format!(
        "  minimum shaft angle for autorotation {how}: {}° (searched {}° to {}°{at_bottom})\n  \
         it settles at {}\n",
        sig(angle_deg, 5),
        csv_num(range.lo),
        csv_num(range.hi),
        eq.describe()
    ));
    let file = MinShaftAngleFile {
        header: Header::new(res, inputs),
        search: MinShaftAngleSearch {
            criterion: match criterion {
                Criterion::Release => "release",
                Criterion::Exists => "exists",
            },
            release_rotor_speed_rpm: (criterion == Criterion::Release).then_some(scan.release_rpm),
            shaft_angle_range_deg: [range.lo, range.hi],
            min_rotor_speed_rpm: scan.min_rpm,
            max_rotor_speed_rpm: scan.max_rpm,
        },
        minimum_shaft_angle_deg: angle_deg,
        equilibrium: eq,
    };
    Ok((json_pretty(&file), text))
}
