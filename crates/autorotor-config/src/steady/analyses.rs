//! The analyses of `autorotor torque-curve` and `autorotor hump`, shared
//! with the Python package (`autorotor.torque_curve`, `hump`,
//! `min_shaft_angle`): each returns the serde structure of its JSON file
//! (`equilibria.json`, `hump.json`; [`json_pretty`](crate::format::json_pretty)
//! gives the file's text) with what the CLI's report prints from.
//!
//! - [`torque_curve`]: the net torque over the `[equilibria]` scan
//!   (`torque_curve.csv`, [`CurveAnalysis::csv`] and [`CurveAnalysis::rows`])
//!   and its equilibria, hump speed, autorotation and release outcome
//!   ([`EquilibriaFile`]).
//! - [`hump`]: the hump speed, the stable equilibria and the release outcome
//!   ([`HumpFile`]).
//! - [`min_shaft_angle`]: the paper's Table 3 question, the smallest shaft
//!   angle at which a rotor released at the release speed autorotates (or,
//!   [`Criterion::Exists`], at which a stable autorotation exists)
//!   ([`MinShaftAngleFile`]).

use autorotor_core::model::units::{deg_to_rad, rad_to_deg};
use autorotor_core::steady::map::{minimum_shaft_angle_map, Criterion as MapCriterion, MapOptions};
use serde::Serialize;

use super::curve::CurveAnalysis;
use super::summary::{rpm_of, EquilibriumJson, Header, ReleaseJson, ScanJson};
use super::{SteadyInputs, SteadySetup};
use crate::args::RangeArg;
use crate::config::resolve::SHAFT_ANGLE_LIMIT_DEG;
use crate::config::Resolved;
use crate::error::{unsolved, AppError};
use crate::format::{csv_num, significant as sig, user_units};

/// The help of a torque curve whose equilibria could not be refined.
pub const CURVE_HELP: &str = "a smaller numerics.step_deg, or another [equilibria] range, may \
                              help; torque_curve.csv (torque-curve) shows the scan (exit code 1)";

/// The default shaft-angle range of `hump --min-shaft-angle` (`--range`),
/// degrees.
pub const MIN_SHAFT_ANGLE_RANGE_DEG: [f64; 2] = [0.0, 45.0];

/// The equilibria of an analysis as JSON, sorted by rotor speed.
pub fn equilibria_json(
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

/// What a rotor released at `equilibria.release_rotor_speed_rpm` does.
pub fn release(setup: &SteadySetup, a: &CurveAnalysis) -> ReleaseJson {
    let omega = setup.scan.release_rad_s();
    ReleaseJson::new(setup.scan.release_rpm, &a.release(omega))
}

/// `equilibria.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EquilibriaFile {
    #[serde(flatten)]
    pub header: Header,
    pub scan: ScanJson,
    /// Every equilibrium found, sorted by rotor speed.
    pub equilibria: Vec<EquilibriumJson>,
    /// The lowest unstable equilibrium.
    pub hump_speed_rpm: Option<f64>,
    /// The fastest stable equilibrium (the free autorotation trim).
    pub autorotation_rpm: Option<f64>,
    pub release: ReleaseJson,
}

/// A scanned torque curve and its equilibria (`autorotor torque-curve`).
pub struct TorqueCurve {
    /// The scan (`torque_curve.csv`: [`CurveAnalysis::csv`]).
    pub analysis: CurveAnalysis,
    /// `equilibria.json`; an error where refining an equilibrium failed (the
    /// scan is there all the same, and the CLI writes it first).
    pub equilibria: Result<EquilibriaFile, AppError>,
}

/// Scan the torque curve of `setup` and find its equilibria, the hump speed,
/// the free autorotation and what a released rotor does.
pub fn torque_curve(res: &Resolved, setup: &SteadySetup) -> TorqueCurve {
    let a = CurveAnalysis::run(setup);
    let equilibria = equilibria_json(&a, setup).map(|eqs| EquilibriaFile {
        header: Header::new(res, SteadyInputs::of(res)),
        scan: ScanJson::new(&setup.scan, a.converged_points()),
        hump_speed_rpm: a.hump().map(|e| rpm_of(e.omega_rad_s)),
        autorotation_rpm: a.fastest_stable().map(|e| rpm_of(e.omega_rad_s)),
        equilibria: eqs,
        release: release(setup, &a),
    });
    TorqueCurve {
        analysis: a,
        equilibria,
    }
}

/// `hump.json` of `autorotor hump`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HumpFile {
    #[serde(flatten)]
    pub header: Header,
    pub scan: ScanJson,
    /// The lowest unstable equilibrium's rotor speed; null: none in the range.
    pub hump_speed_rpm: Option<f64>,
    pub hump_speed: Option<EquilibriumJson>,
    pub stable_equilibria: Vec<EquilibriumJson>,
    pub release: ReleaseJson,
}

/// The hump speed of a torque curve (`autorotor hump`).
pub struct Hump {
    /// The scan it was found on.
    pub analysis: CurveAnalysis,
    pub file: HumpFile,
}

/// The hump speed (the lowest unstable equilibrium), the stable equilibria
/// and the release outcome over the `[equilibria]` range. No hump speed in
/// the range is a normal answer (`hump_speed_rpm` null).
pub fn hump(res: &Resolved, setup: &SteadySetup) -> Result<Hump, AppError> {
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
    let file = HumpFile {
        header: Header::new(res, SteadyInputs::of(res)),
        scan: ScanJson::new(&setup.scan, a.converged_points()),
        hump_speed_rpm: hump_rpm,
        hump_speed: hump,
        stable_equilibria: stable,
        release: release(setup, &a),
    };
    Ok(Hump { analysis: a, file })
}

/// When `hump --min-shaft-angle` counts a shaft angle as autorotating
/// (`--criterion`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Criterion {
    /// A rotor released at `equilibria.release_rotor_speed_rpm` reaches a
    /// stable autorotation (the paper's Table 3).
    Release,
    /// A stable autorotation (a root of the net torque, not a jump between
    /// flapping branches, at μ < 0.9) exists in the `[equilibria]` range.
    Exists,
}

impl Criterion {
    /// "release" or "exists", as `--criterion` and `hump.json` write it.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Release => "release",
            Criterion::Exists => "exists",
        }
    }

    /// The criterion called `name` ("release" or "exists").
    pub fn from_name(name: &str) -> Option<Criterion> {
        match name {
            "release" => Some(Criterion::Release),
            "exists" => Some(Criterion::Exists),
            _ => None,
        }
    }
}

/// The search of `hump --min-shaft-angle`, in `hump.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MinShaftAngleSearch {
    /// "release" or "exists" (`--criterion`).
    pub criterion: &'static str,
    /// The release speed of the "release" criterion.
    pub release_rotor_speed_rpm: Option<f64>,
    pub shaft_angle_range_deg: [f64; 2],
    pub min_rotor_speed_rpm: f64,
    pub max_rotor_speed_rpm: f64,
}

/// `hump.json` of `autorotor hump --min-shaft-angle`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MinShaftAngleFile {
    #[serde(flatten)]
    pub header: Header,
    pub search: MinShaftAngleSearch,
    /// The smallest shaft angle at which the released rotor autorotates.
    pub minimum_shaft_angle_deg: f64,
    /// The stable autorotation it reaches there.
    pub equilibrium: EquilibriumJson,
}

/// The answer of [`min_shaft_angle`].
pub struct MinShaftAngle {
    pub file: MinShaftAngleFile,
    /// The angle found is the bottom of the range searched: the rotor may
    /// autorotate below it too.
    pub at_bottom: bool,
}

/// The smallest shaft angle in `range_deg` (degrees, within the limit of
/// `maneuver.shaft_angle_deg`) at which the rotor autorotates by
/// `criterion`, with the stable autorotation there (`hump --min-shaft-angle`;
/// the other steady inputs are the manoeuvre's at t = 0). No such angle in
/// the range is an [`AppError::Unsolved`]; a bad range an
/// [`AppError::Usage`]. Messages name the range as the caller does,
/// `range_arg` (the CLI's `--range`, the Python package's `lo_deg` and
/// `hi_deg`).
pub fn min_shaft_angle(
    res: &Resolved,
    setup: &SteadySetup,
    range_deg: [f64; 2],
    range_arg: RangeArg,
    criterion: Criterion,
) -> Result<MinShaftAngle, AppError> {
    let [lo, hi] = range_deg;
    // The command line checks this when it parses `--range`.
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(AppError::Usage(format!(
            "{}: the shaft-angle range must be finite numbers {}",
            range_arg.with_values(&lo.to_string(), &hi.to_string()),
            range_arg.ordered()
        )));
    }
    // The same limit as maneuver.shaft_angle_deg (docs/theory.md §3.5).
    let limit = SHAFT_ANGLE_LIMIT_DEG;
    if !(lo >= -limit && hi <= limit) {
        return Err(AppError::Usage(format!(
            "{}: the shaft-angle range must lie within −{limit}° to {limit}° \
             (the limit of maneuver.shaft_angle_deg)",
            range_arg.with_values(&csv_num(lo), &csv_num(hi))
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
        equilibrium: setup.options,
        ..MapOptions::new(scan.speeds)
    };
    // 1° steps from the top of the range down (the map's columns follow the
    // flapping branches from the well-damped high angles), then bisected.
    let steps = ((hi - lo) / 1.0).ceil().max(1.0) as usize;
    let angles: Vec<f64> = (0..=steps)
        .map(|k| deg_to_rad(hi - (hi - lo) * k as f64 / steps as f64))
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
    let Some(found) = found else {
        let who = match criterion {
            Criterion::Release => format!("a rotor released at {} rpm", sig(scan.release_rpm, 6)),
            Criterion::Exists => "the rotor".to_string(),
        };
        return Err(unsolved(
            format!(
                "{who} autorotates at no shaft angle from {}° to {}° (rotor speeds {} to {} rpm)",
                csv_num(lo),
                csv_num(hi),
                sig(scan.min_rpm, 5),
                sig(scan.max_rpm, 5)
            ),
            format!(
                "widen {}, or change equilibria.release_rotor_speed_rpm or the rotor-speed \
                 range (exit code 1)",
                range_arg.name()
            ),
        ));
    };
    // In degrees as the search's grid has it (3.0625, not 3.0625000000000004).
    let angle_deg = user_units(found.shaft_angle_rad, rad_to_deg, deg_to_rad);
    let equilibrium = EquilibriumJson::new(&found.equilibrium, &setup.model)
        .map_err(|m| unsolved(m, CURVE_HELP))?;
    let file = MinShaftAngleFile {
        header: Header::new(res, SteadyInputs::of(res)),
        search: MinShaftAngleSearch {
            criterion: criterion.name(),
            release_rotor_speed_rpm: (criterion == Criterion::Release).then_some(scan.release_rpm),
            shaft_angle_range_deg: [lo, hi],
            min_rotor_speed_rpm: scan.min_rpm,
            max_rotor_speed_rpm: scan.max_rpm,
        },
        minimum_shaft_angle_deg: angle_deg,
        equilibrium,
    };
    Ok(MinShaftAngle {
        file,
        at_bottom: found.shaft_angle_rad <= deg_to_rad(lo),
    })
}
