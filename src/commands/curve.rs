//! `autorotor torque-curve` (the net torque over the `[equilibria]` range and
//! its equilibria) and `autorotor hump` (the hump speed and what a released
//! rotor does; or, with `--min-shaft-angle`, the paper's Table 3 question:
//! the smallest shaft angle at which a rotor released at the release speed
//! autorotates). The analyses and their JSON files are
//! [`crate::steady::analyses`]' (shared with the Python package); this module
//! prints them and writes the files.

use std::path::PathBuf;

use autorotor_core::steady::equilibria::JUMP_TOLERANCE;

use super::{inputs_line, open_out, wrote};
use crate::args::RangeArg;
use crate::cli::{Criterion, HumpArgs, TorqueCurveArgs};
use crate::config::{self, Purpose, Resolved};
use crate::error::AppError;
use crate::figures;
use crate::files;
use crate::format::{csv_num, json_pretty, significant as sig};
use crate::steady::analyses::{self, MIN_SHAFT_ANGLE_RANGE_DEG};
use crate::steady::curve::CurveAnalysis;
use crate::steady::summary::ReleaseJson;
use crate::steady::{self, SteadySetup};

/// File names in the output directory.
pub const TORQUE_CURVE_CSV: &str = "torque_curve.csv";
pub const EQUILIBRIA_JSON: &str = "equilibria.json";
pub const HUMP_JSON: &str = "hump.json";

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

fn release_line(r: &ReleaseJson) -> String {
    format!("  {}\n", r.describe())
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
    let figure_names = figures::file_names(figures::torque_curve::STEM);
    let mut stale = vec![TORQUE_CURVE_CSV, EQUILIBRIA_JSON];
    stale.extend(figure_names.iter().map(String::as_str));
    let resolved = open_out(out, res, &stale)?;
    let tc = analyses::torque_curve(res, &setup);
    let a = &tc.analysis;
    // The scan first: it is written even when its equilibria are not found
    // (and so is its figure).
    let csv = files::write(out, TORQUE_CURVE_CSV, &a.csv(&setup.model))?;
    let plot = |file: Option<&analyses::EquilibriaFile>| -> Result<Vec<PathBuf>, AppError> {
        if !args.plot {
            return Ok(Vec::new());
        }
        let rows = a.rows(&setup.model);
        let source = figures::source_name(&args.config);
        let fig = figures::torque_curve::figure(&figures::torque_curve::CurveData::new(
            &source, res, &setup, &rows, file,
        ));
        figures::save_both(&fig, out, figures::torque_curve::STEM)
    };
    let file = match tc.equilibria {
        Ok(file) => file,
        Err(e) => {
            plot(None)?;
            return Err(e);
        }
    };
    let json = files::write(out, EQUILIBRIA_JSON, &json_pretty(&file))?;
    let pictures = plot(Some(&file))?;
    if !args.quiet {
        let mut text = steady::heading("torque-curve", res);
        text.push_str(&inputs_line(&file.header.inputs));
        text.push_str(&scan_line(&setup, a));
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
        text.push_str(&release_line(&file.release));
        let mut paths = vec![csv, json];
        paths.extend(pictures);
        paths.push(resolved);
        text.push_str(&wrote(&paths, out));
        print!("{text}");
    }
    Ok(())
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
        let range = args
            .range
            .map_or(MIN_SHAFT_ANGLE_RANGE_DEG, |r| [r.lo, r.hi]);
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

/// The hump speed, the stable equilibria and the release outcome: hump.json
/// and the report.
fn hump_speed(res: &Resolved, setup: &SteadySetup) -> Result<(String, String), AppError> {
    let analyses::Hump { analysis, file } = analyses::hump(res, setup)?;
    let mut text = steady::heading("hump", res);
    text.push_str(&inputs_line(&file.header.inputs));
    text.push_str(&scan_line(setup, &analysis));
    match &file.hump_speed {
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
    if file.stable_equilibria.is_empty() {
        text.push_str("  no stable equilibrium in the range\n");
    } else {
        text.push_str("  stable equilibria:\n");
        for e in &file.stable_equilibria {
            text.push_str(&format!("    {}\n", e.describe()));
        }
    }
    text.push_str(&release_line(&file.release));
    Ok((json_pretty(&file), text))
}

/// `hump --min-shaft-angle`: hump.json and the report.
fn min_shaft_angle(
    res: &Resolved,
    setup: &SteadySetup,
    range: [f64; 2],
    criterion: Criterion,
) -> Result<(String, String), AppError> {
    let criterion = match criterion {
        Criterion::Release => analyses::Criterion::Release,
        Criterion::Exists => analyses::Criterion::Exists,
    };
    let found = analyses::min_shaft_angle(res, setup, range, RangeArg::Flag("--range"), criterion)?;
    let file = &found.file;
    let inputs = &file.header.inputs;
    let release_rpm = setup.scan.release_rpm;
    let mut text = steady::heading("hump --min-shaft-angle", res);
    text.push_str(&format!(
        "  steady inputs (the manoeuvre at t = 0, shaft angle searched): V = {} m/s, θ0 = {}°, \
         Q_ext = {} N·m\n",
        csv_num(inputs.airspeed_m_s),
        csv_num(inputs.collective_deg),
        csv_num(inputs.external_torque_nm)
    ));
    let at_bottom = if found.at_bottom {
        "; the bottom of the range: it may autorotate below it too"
    } else {
        ""
    };
    let how = match criterion {
        analyses::Criterion::Release => {
            format!("after a release at {} rpm", sig(release_rpm, 6))
        }
        analyses::Criterion::Exists => {
            "(a stable root of the net torque at μ < 0.9, not a jump)".to_string()
        }
    };
    text.push_str(&format!(
        "  minimum shaft angle for autorotation {how}: {}° (searched {}° to {}°{at_bottom})\n  \
         it settles at {}\n",
        sig(file.minimum_shaft_angle_deg, 5),
        csv_num(range[0]),
        csv_num(range[1]),
        file.equilibrium.describe()
    ));
    Ok((json_pretty(file), text))
}
