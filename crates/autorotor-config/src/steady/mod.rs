//! The steady analyses (`trim`, `torque-curve`, `hump`, and `sweep`'s
//! points): periodic trims at fixed rotor speed, torque curves, equilibria
//! and the hump speed (`autorotor_core::{trim, equilibria}`).
//!
//! Their inputs are steady: each manoeuvre schedule's value at t = 0, held
//! constant ([`crate::config::build::steady_maneuver`]). The trims step in
//! azimuth by `numerics.step_deg` (so a trim is a periodic orbit of the same
//! discrete system a simulation integrates), and the rotor-speed range, scan
//! points and release speed come from `[equilibria]`.
//!
//! Submodules: [`summary`] (the trim numbers every output reports, and their
//! JSON), [`curve`] (torque curve → equilibria → hump speed and release),
//! [`trim`] (the fixed and free trims), [`analyses`] (`torque-curve`, `hump`
//! and `hump --min-shaft-angle`, for the CLI and the Python package).

pub mod analyses;
pub mod curve;
pub mod summary;
pub mod trim;

use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
use autorotor_core::rotor_system::{Maneuver, RotorModel};
use autorotor_core::steady::equilibria::EquilibriumOptions;
use autorotor_core::steady::trim::TrimOptions;
use autorotor_core::steady::SpeedRange;

use crate::config::build::{model, steady_maneuver};
use crate::config::resolved::EquilibriaCfg;
use crate::config::{Loaded, Resolved};
use crate::error::AppError;
use crate::format::{significant as sig, terse};

/// The rotor-speed scan of `[equilibria]`: the range in the file's rpm and
/// as the core's [`SpeedRange`], and the release speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Scan {
    pub min_rpm: f64,
    pub max_rpm: f64,
    pub release_rpm: f64,
    /// The range, rad/s, and its number of speeds, for the core's searches.
    pub speeds: SpeedRange,
}

impl Scan {
    fn new(e: &EquilibriaCfg) -> Result<Scan, AppError> {
        let (min_rpm, max_rpm, points) = (e.min_rotor_speed_rpm, e.max_rotor_speed_rpm, e.points);
        // The resolver checked the range (equilibria.*), so this holds.
        let speeds = SpeedRange::from_rpm(min_rpm, max_rpm, points)
            .map_err(|err| AppError::Usage(format!("[equilibria]: {err}")))?;
        Ok(Scan {
            min_rpm,
            max_rpm,
            release_rpm: e.release_rotor_speed_rpm,
            speeds,
        })
    }

    /// The scanned speeds, rpm, evenly spaced from min to max (both included).
    pub fn speeds_rpm(&self) -> Vec<f64> {
        let n = self.speeds.points();
        (0..n)
            .map(|k| {
                if k + 1 == n {
                    self.max_rpm
                } else {
                    self.min_rpm + (self.max_rpm - self.min_rpm) * k as f64 / (n - 1) as f64
                }
            })
            .collect()
    }

    pub fn release_rad_s(&self) -> f64 {
        rpm_to_rad_s(self.release_rpm)
    }

    /// "40 rotor speeds from 38 to 760 rpm".
    pub fn describe(&self) -> String {
        format!(
            "{} rotor speeds from {} to {} rpm",
            self.speeds.points(),
            sig(self.min_rpm, 5),
            sig(self.max_rpm, 5)
        )
    }
}

/// Everything a steady analysis needs, in SI core types.
pub struct SteadySetup {
    pub model: RotorModel,
    /// The manoeuvre's inputs at t = 0, held constant.
    pub maneuver: Maneuver,
    pub options: EquilibriumOptions,
    pub scan: Scan,
}

impl SteadySetup {
    /// The free autorotation: the fastest stable equilibrium of the scan.
    pub fn autorotation(
        &self,
    ) -> Result<
        autorotor_core::steady::equilibria::Equilibrium,
        autorotor_core::steady::equilibria::EquilibriumError,
    > {
        autorotor_core::steady::equilibria::autorotation_trim(
            &self.model,
            &self.maneuver,
            self.scan.speeds,
            self.options,
        )
    }
}

/// The solver options of a resolved configuration: trims step by
/// `numerics.step_deg`.
pub fn options(res: &Resolved) -> EquilibriumOptions {
    EquilibriumOptions {
        trim: TrimOptions {
            step_rad: deg_to_rad(res.numerics.step_deg),
            ..TrimOptions::default()
        },
        ..EquilibriumOptions::default()
    }
}

/// Build the steady setup of a configuration loaded with
/// [`crate::config::Purpose::Steady`].
pub fn setup(loaded: &Loaded) -> Result<SteadySetup, AppError> {
    let res = &loaded.resolved;
    let Some(eq) = &res.equilibria else {
        // The resolver always gives [equilibria] for the steady purpose.
        return Err(AppError::Usage(
            "the configuration has no [equilibria] range (give equilibria.min_rotor_speed_rpm \
             and equilibria.max_rotor_speed_rpm)"
                .into(),
        ));
    };
    Ok(SteadySetup {
        model: model(res, &loaded.src)?,
        maneuver: steady_maneuver(res),
        options: options(res),
        scan: Scan::new(eq)?,
    })
}

/// The steady inputs in user units (the schedules at t = 0).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SteadyInputs {
    pub shaft_angle_deg: f64,
    pub airspeed_m_s: f64,
    pub collective_deg: f64,
    pub external_torque_nm: f64,
}

impl SteadyInputs {
    pub fn of(res: &Resolved) -> SteadyInputs {
        let m = &res.maneuver;
        SteadyInputs {
            shaft_angle_deg: m.shaft_angle_deg.initial(),
            airspeed_m_s: m.airspeed_m_s.initial(),
            collective_deg: m.collective_deg.initial(),
            external_torque_nm: m.external_torque_nm.initial(),
        }
    }

    /// "V = 36.48 m/s, α_s = 4°, θ0 = 6°, Q_ext = 0 N·m".
    pub fn describe(&self) -> String {
        format!(
            "V = {} m/s, α_s = {}°, θ0 = {}°, Q_ext = {} N·m",
            terse(self.airspeed_m_s),
            terse(self.shaft_angle_deg),
            terse(self.collective_deg),
            terse(self.external_torque_nm)
        )
    }
}

/// First line of a steady command's report: "autorotor 0.1.0 trim:
/// prototype-30ft, 3 blades, R = 4.572 m".
pub fn heading(command: &str, res: &Resolved) -> String {
    format!(
        "autorotor {} {command}: {}, {} blades, R = {} m\n",
        env!("CARGO_PKG_VERSION"),
        res.preset.as_deref().unwrap_or("custom rotor"),
        res.rotor.blades,
        sig(res.rotor.radius_m, 4)
    )
}

/// An equilibrium search's error for the user: rotor speeds in rpm (the unit
/// of `[equilibria]`), numbers to the precision they have, and, where no
/// stable autorotation was found, the hint to widen the range.
pub fn equilibrium_error_text(e: &autorotor_core::steady::equilibria::EquilibriumError) -> String {
    use autorotor_core::model::units::rad_s_to_rpm;
    use autorotor_core::steady::equilibria::EquilibriumError;
    match e {
        EquilibriumError::NoStableEquilibrium {
            omega_lo_rad_s,
            omega_hi_rad_s,
            torque_lo_nm,
            torque_hi_nm,
            detail,
        } => {
            let torque = |q: f64| {
                if q.is_finite() {
                    format!("{} N·m", sig(q, 4))
                } else {
                    "no periodic trim".to_string()
                }
            };
            let rpm = |w: f64| {
                crate::config::resolve::with_unit(
                    crate::format::user_units(
                        w,
                        rad_s_to_rpm,
                        autorotor_core::model::units::rpm_to_rad_s,
                    ),
                    "rpm",
                )
            };
            format!(
                "no stable autorotation between {} and {}: net torque {} at the low end and \
                 {} at the high end{detail}; widen [equilibria] (equilibria.min_rotor_speed_rpm, \
                 equilibria.max_rotor_speed_rpm) or add equilibria.points",
                rpm(*omega_lo_rad_s),
                rpm(*omega_hi_rad_s),
                torque(*torque_lo_nm),
                torque(*torque_hi_nm),
            )
        }
        other => other.to_string(),
    }
}
