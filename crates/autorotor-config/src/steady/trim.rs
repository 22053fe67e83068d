//! The trims of `autorotor trim` and the Python package's `trim`: a
//! periodic trim at a fixed rotor speed ([`fixed`]) and the free
//! autorotation trim, the fastest stable equilibrium of the `[equilibria]`
//! scan ([`free`]); the trim to a lift ([`to_lift`]: the shaft angle,
//! airspeed or collective at which the free autorotation carries a lift, or
//! the aircraft's weight at a load factor); and the file all report them in
//! ([`TrimFile`], `trim.json`).

use autorotor_core::model::units::{deg_to_rad, rad_to_deg, rpm_to_rad_s, G0_M_S2};
use autorotor_core::steady::equilibria::{Equilibrium, TrimInput};
use autorotor_core::steady::lift::{trim_to_lift, LiftTrimError};
use autorotor_core::steady::trim::Trimmer;
use serde::Serialize;

use super::summary::{Classification, EquilibriumJson, Header, TrimSummary};
use super::{SteadyInputs, SteadySetup};
use crate::args::{Arg, RangeArg};
use crate::config::resolve::{limits, with_unit, AIRSPEED_LIMIT_M_S, SHAFT_ANGLE_LIMIT_DEG};
use crate::config::Resolved;
use crate::error::{unsolved, AppError};
use crate::format::{csv_num, json_pretty, significant as sig, user_units};

/// What the trim found.
pub struct Found {
    pub mode: &'static str,
    /// One line describing it.
    pub line: String,
    pub equilibrium: Option<Classification>,
    pub summary: TrimSummary,
}

pub fn equilibrium_json(e: &Equilibrium, setup: &SteadySetup) -> Result<EquilibriumJson, AppError> {
    EquilibriumJson::new(e, &setup.model).map_err(|m| unsolved(m, NUMERICS_HELP))
}

pub const NUMERICS_HELP: &str =
    "a smaller numerics.step_deg, or other inputs, may help (exit code 1)";

/// A rotor speed argument `arg` (the CLI's `--rpm`, `--target-rpm`) must
/// keep the tip speed within the limit the configuration enforces (exit 2).
pub fn check_rotor_speed(arg: Arg, rpm: f64, setup: &SteadySetup) -> Result<(), AppError> {
    let radius_m = setup.model.rotor.radius_m;
    if limits::rotor_speed_ok(rpm, radius_m) {
        Ok(())
    } else {
        Err(AppError::Usage(format!(
            "{}: out of range: must be > 0 rpm with {}",
            arg.with_value(&with_unit(rpm, "rpm")),
            limits::tip_speed_range(radius_m)
        )))
    }
}

/// The periodic trim at the fixed rotor speed `rpm`, the argument `arg`
/// (the CLI's `--rpm`, the Python package's `rpm`).
pub fn fixed(setup: &SteadySetup, rpm: f64, arg: Arg) -> Result<Found, AppError> {
    check_rotor_speed(arg, rpm, setup)?;
    let mut trimmer = Trimmer::new(&setup.model, &setup.maneuver, setup.options.trim);
    let t = trimmer.trim(rpm_to_rad_s(rpm), None).map_err(|e| {
        unsolved(
            format!("the periodic trim at {} rpm failed: {e}", csv_num(rpm)),
            format!("{NUMERICS_HELP}; so may another {}", arg.name()),
        )
    })?;
    let summary = TrimSummary::new(&t, &setup.model).map_err(|m| unsolved(m, NUMERICS_HELP))?;
    let q = summary.net_torque_nm;
    let line = format!(
        "  periodic trim at the fixed rotor speed {} rpm: net torque {} N·m ({})\n",
        csv_num(rpm),
        sig(q, 5),
        if q > 0.0 {
            "a released rotor would speed up"
        } else if q < 0.0 {
            "a released rotor would slow down"
        } else {
            "in equilibrium"
        }
    );
    Ok(Found {
        mode: "fixed-rotor-speed",
        line,
        equilibrium: None,
        summary,
    })
}

/// The free autorotation trim (the fastest stable equilibrium of the scan).
pub fn free(setup: &SteadySetup) -> Result<Found, AppError> {
    let s = &setup.scan;
    let e = setup.autorotation().map_err(|e| {
        unsolved(
            format!(
                "no free autorotation trim: {}",
                super::equilibrium_error_text(&e)
            ),
            "widen the rotor-speed range (equilibria.min_rotor_speed_rpm, \
             equilibria.max_rotor_speed_rpm) or add equilibria.points; `autorotor torque-curve` \
             shows the net torque over the range (exit code 1)",
        )
    })?;
    let json = equilibrium_json(&e, setup)?;
    let line = format!(
        "  free autorotation trim (the fastest stable equilibrium; scan of {}): {}\n",
        s.describe(),
        json.classification.describe()
    );
    Ok(Found {
        mode: "autorotation",
        line,
        equilibrium: Some(json.classification),
        summary: json.trim,
    })
}

/// The lift a trim to weight solves for, and where it comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LiftTarget {
    /// A lift given directly, N.
    Newtons(f64),
    /// A load factor n of the aircraft's weight: L = n·m·g0.
    LoadFactor {
        /// Load factor n, –.
        load_factor: f64,
        /// Aircraft mass m, kg (`aircraft.mass_kg`).
        mass_kg: f64,
    },
}

impl LiftTarget {
    /// The lift, N.
    pub fn lift_n(self) -> f64 {
        match self {
            LiftTarget::Newtons(l) => l,
            LiftTarget::LoadFactor {
                load_factor,
                mass_kg,
            } => load_factor * mass_kg * G0_M_S2,
        }
    }

    /// "14000 N" or "n = 1 × 400 kg · g0 = 3922.7 N".
    pub fn describe(self) -> String {
        match self {
            LiftTarget::Newtons(l) => format!("{} N", sig(l, 6)),
            LiftTarget::LoadFactor {
                load_factor,
                mass_kg,
            } => format!(
                "n = {} × {} kg · g0 = {} N",
                csv_num(load_factor),
                csv_num(mass_kg),
                sig(self.lift_n(), 6)
            ),
        }
    }
}

/// The shaft-angle range of a level-flight trim, deg: from a nose-down
/// −10° (fast flight needs a little negative α_s) to the configuration's
/// limit of 45°.
pub const LEVEL_FLIGHT_SHAFT_ANGLE_DEG: (f64, f64) = (-10.0, 45.0);

/// Steps of the trim to a lift's bracketing, per range (each a free
/// autorotation, followed from the last): 2.5° over the level-flight range.
pub const LIFT_SCAN_INTERVALS: usize = 22;

/// Root tolerance of the trim to a lift in the input, SI: 1e-8 rad for
/// angles, 1e-7 m/s for the airspeed (far below any input's meaning, and
/// well above Brent's floor at these magnitudes).
pub fn lift_value_tolerance(input: TrimInput) -> f64 {
    match input {
        TrimInput::Airspeed => 1e-7,
        TrimInput::ShaftAngle | TrimInput::Collective => 1e-8,
    }
}

/// An input value in the user's units: "4.5°" or "36.48 m/s".
fn user_value(input: TrimInput, si: f64) -> String {
    match input {
        TrimInput::Airspeed => format!("{} m/s", csv_num(si)),
        TrimInput::ShaftAngle | TrimInput::Collective => {
            format!("{}°", csv_num(user_units(si, rad_to_deg, deg_to_rad)))
        }
    }
}

/// A failed trim to a lift in the user's units: the largest lift found when
/// none reaches the target, the two sides of a jump.
fn lift_error_text(input: TrimInput, e: &LiftTrimError) -> String {
    match e {
        LiftTrimError::NoSolution {
            lo, hi, scanned, ..
        } => {
            let range = format!(
                "no {} from {} to {}",
                input.name(),
                user_value(input, *lo),
                user_value(input, *hi)
            );
            let found: Vec<(f64, f64)> = scanned
                .iter()
                .filter_map(|&(v, l)| l.map(|l| (v, l)))
                .collect();
            let max = found.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1));
            let min = found.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1));
            match (min, max) {
                (Some((v_min, l_min)), Some((v_max, l_max))) => format!(
                    "{range} gives it: the free autorotation's lift ranges from {} N (at {}) to \
                     {} N (at {}) over the {} values tried",
                    sig(l_min, 6),
                    user_value(input, v_min),
                    sig(l_max, 6),
                    user_value(input, v_max),
                    scanned.len()
                ),
                _ => format!(
                    "{range} gives it: no stable autorotation at any of the {} values tried",
                    scanned.len()
                ),
            }
        }
        LiftTrimError::Jump {
            value,
            lift_lo_n,
            lift_hi_n,
            ..
        } => format!(
            "at {} = {} the free autorotation's lift jumps from {} N to {} N (it changes \
             branch: `autorotor torque-curve` there shows the equilibria), not through the target",
            input.name(),
            user_value(input, *value),
            sig(*lift_lo_n, 6),
            sig(*lift_hi_n, 6)
        ),
        other => other.to_string(),
    }
}

/// The trim to a lift: the value of `input` in [lo, hi] (SI) at which the
/// free autorotation (over the `[equilibria]` range) carries `target`, and
/// that autorotation. The solved value, SI, comes with it.
pub fn to_lift(
    setup: &SteadySetup,
    input: TrimInput,
    target: LiftTarget,
    lo: f64,
    hi: f64,
) -> Result<(Found, f64), AppError> {
    let found = trim_to_lift(
        &setup.model,
        &setup.maneuver,
        input,
        target.lift_n(),
        lo,
        hi,
        LIFT_SCAN_INTERVALS,
        lift_value_tolerance(input),
        Some(input.value(&setup.maneuver)),
        setup.scan.speeds,
        setup.options,
    )
    .map_err(|e| {
        unsolved(
            format!(
                "no trim to the rotor lift {}: {}",
                target.describe(),
                lift_error_text(input, &e)
            ),
            "widen the range of the solved input, or the rotor-speed range \
             ([equilibria]); `autorotor trim` without a lift shows the free \
             autorotation at the configured inputs (exit code 1)",
        )
    })?;
    let json = equilibrium_json(&found.equilibrium, setup)?;
    let line = format!(
        "  trim to the rotor lift {} (free autorotation, scan of {}): {}\n",
        target.describe(),
        setup.scan.describe(),
        json.classification.describe()
    );
    Ok((
        Found {
            mode: "lift",
            line,
            equilibrium: Some(json.classification),
            summary: json.trim,
        },
        found.value,
    ))
}

/// The solved input of an inverse trim or a trim to a lift, in `trim.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Solved {
    /// The input solved for, as `--solve-for` names it.
    pub input: &'static str,
    /// The configuration key the value belongs to.
    pub key: String,
    /// The solved value, in the key's unit.
    pub value: f64,
    /// The rotor speed of an inverse trim, rpm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target_rotor_speed_rpm: Option<f64>,
    /// The rotor lift of a trim to a lift, N.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target_lift_n: Option<f64>,
    /// The load factor of a trim to weight (with the aircraft's mass).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub load_factor: Option<f64>,
    /// The aircraft's mass of a trim to weight, kg.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub aircraft_mass_kg: Option<f64>,
    /// The search range, in the key's unit.
    pub range: [f64; 2],
}

/// `trim.json`: what `autorotor trim --out` writes and the Python
/// package's `trim` returns, from the same [`TrimFile::json`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrimFile {
    #[serde(flatten)]
    pub header: Header,
    /// "fixed-rotor-speed", "autorotation", "inverse" or "lift".
    pub mode: &'static str,
    /// The solved input (inverse trims and trims to a lift).
    pub solved: Option<Solved>,
    /// How the equilibrium was found (autorotation and inverse trims).
    pub equilibrium: Option<Classification>,
    pub trim: TrimSummary,
}

impl TrimFile {
    /// The file of the trim `found` of the configuration `res` at the steady
    /// `inputs` (an inverse trim's with the solved value), `solved` the
    /// inverse trim's answer.
    pub fn new(
        res: &Resolved,
        inputs: SteadyInputs,
        found: Found,
        solved: Option<Solved>,
    ) -> TrimFile {
        TrimFile {
            header: Header::new(res, inputs),
            mode: found.mode,
            solved,
            equilibrium: found.equilibrium,
            trim: found.summary,
        }
    }

    /// The file's text.
    pub fn json(&self) -> String {
        json_pretty(self)
    }
}

/// How a solved input is named, keyed and converted at the edges: its
/// name as `--solve-for` and Python's `solve_for` write it, its
/// configuration key (the unit in its name), its unit, and its value in user
/// units (degrees, m/s).
pub trait SolvedInput: Copy {
    /// `"shaft-angle"`, `"airspeed"`, `"collective"`.
    fn solve_for_name(self) -> &'static str;
    /// The key under `[maneuver]`: `"shaft_angle_deg"`, ….
    fn key(self) -> &'static str;
    /// `"°"` or `" m/s"`, as appended to a value.
    fn unit(self) -> &'static str;
    /// A user value (degrees or m/s) in SI.
    fn to_si(self, user: f64) -> f64;
    /// An SI value in user units.
    fn to_user(self, si: f64) -> f64;
    /// The input named `name` (a [`SolvedInput::solve_for_name`]).
    fn from_solve_for_name(name: &str) -> Option<TrimInput>;
    /// Hold the solved value (user units) in the steady inputs.
    fn set(self, inputs: &mut SteadyInputs, user: f64);
    /// The search range of a trim to a lift when none is given, user units.
    fn default_lift_range(self) -> (f64, f64);
}

/// Check the search range [lo, hi] (user units) of a solved input against
/// its configuration key's limits (docs/config.md), naming the range as the
/// caller does.
pub fn check_input_range(
    input: TrimInput,
    lo: f64,
    hi: f64,
    arg: RangeArg,
) -> Result<(), AppError> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(AppError::Usage(format!(
            "{}: the {} range must be finite numbers {}",
            arg.with_values(&lo.to_string(), &hi.to_string()),
            input.solve_for_name(),
            arg.ordered()
        )));
    }
    let (ok, valid) = match input {
        TrimInput::ShaftAngle => (
            lo >= -SHAFT_ANGLE_LIMIT_DEG && hi <= SHAFT_ANGLE_LIMIT_DEG,
            format!(
                "within −{SHAFT_ANGLE_LIMIT_DEG}° to {SHAFT_ANGLE_LIMIT_DEG}° (the limit of \
                 maneuver.shaft_angle_deg)"
            ),
        ),
        TrimInput::Airspeed => (
            lo >= 0.0 && hi <= AIRSPEED_LIMIT_M_S,
            format!("within 0 to {AIRSPEED_LIMIT_M_S} m/s (the limit of maneuver.airspeed_m_s)"),
        ),
        TrimInput::Collective => (
            lo > -90.0 && hi < 90.0,
            "within −90° to 90° (exclusive)".to_string(),
        ),
    };
    if ok {
        Ok(())
    } else {
        Err(AppError::Usage(format!(
            "{}: the {} range must lie {valid}",
            arg.with_values(&csv_num(lo), &csv_num(hi)),
            input.solve_for_name()
        )))
    }
}

impl SolvedInput for TrimInput {
    fn solve_for_name(self) -> &'static str {
        match self {
            TrimInput::ShaftAngle => "shaft-angle",
            TrimInput::Airspeed => "airspeed",
            TrimInput::Collective => "collective",
        }
    }

    fn key(self) -> &'static str {
        match self {
            TrimInput::ShaftAngle => "shaft_angle_deg",
            TrimInput::Airspeed => "airspeed_m_s",
            TrimInput::Collective => "collective_deg",
        }
    }

    fn unit(self) -> &'static str {
        match self {
            TrimInput::Airspeed => " m/s",
            TrimInput::ShaftAngle | TrimInput::Collective => "°",
        }
    }

    fn to_si(self, user: f64) -> f64 {
        match self {
            TrimInput::Airspeed => user,
            TrimInput::ShaftAngle | TrimInput::Collective => deg_to_rad(user),
        }
    }

    fn to_user(self, si: f64) -> f64 {
        match self {
            TrimInput::Airspeed => si,
            TrimInput::ShaftAngle | TrimInput::Collective => rad_to_deg(si),
        }
    }

    fn from_solve_for_name(name: &str) -> Option<TrimInput> {
        [
            TrimInput::ShaftAngle,
            TrimInput::Airspeed,
            TrimInput::Collective,
        ]
        .into_iter()
        .find(|i| i.solve_for_name() == name)
    }

    fn set(self, inputs: &mut SteadyInputs, user: f64) {
        match self {
            TrimInput::ShaftAngle => inputs.shaft_angle_deg = user,
            TrimInput::Airspeed => inputs.airspeed_m_s = user,
            TrimInput::Collective => inputs.collective_deg = user,
        }
    }

    fn default_lift_range(self) -> (f64, f64) {
        match self {
            TrimInput::ShaftAngle => LEVEL_FLIGHT_SHAFT_ANGLE_DEG,
            TrimInput::Airspeed => (1.0, 100.0),
            TrimInput::Collective => (-5.0, 15.0),
        }
    }
}

/// The trim to a lift as `trim.json` reports it: `input` searched over
/// [lo, hi] (user units, already checked) for `target`; `inputs` get the
/// solved value. The CLI's `trim --lift-n/--load-factor` and Python's
/// `trim(lift_n=…/load_factor=…)`.
pub fn lift_trim(
    setup: &SteadySetup,
    input: TrimInput,
    target: LiftTarget,
    lo: f64,
    hi: f64,
    inputs: &mut SteadyInputs,
) -> Result<(Found, Solved), AppError> {
    let (mut found, value_si) = to_lift(setup, input, target, input.to_si(lo), input.to_si(hi))?;
    let value = input.to_user(value_si);
    input.set(inputs, value);
    found.line = format!(
        "  trim to lift: maneuver.{} = {}{u} (searched {}{u} to {}{u})\n{}",
        input.key(),
        sig(value, 7),
        csv_num(lo),
        csv_num(hi),
        found.line,
        u = input.unit()
    );
    let (load_factor, aircraft_mass_kg) = match target {
        LiftTarget::Newtons(_) => (None, None),
        LiftTarget::LoadFactor {
            load_factor,
            mass_kg,
        } => (Some(load_factor), Some(mass_kg)),
    };
    let solved = Solved {
        input: input.solve_for_name(),
        key: format!("maneuver.{}", input.key()),
        value,
        target_rotor_speed_rpm: None,
        target_lift_n: Some(target.lift_n()),
        load_factor,
        aircraft_mass_kg,
        range: [lo, hi],
    };
    Ok((found, solved))
}

/// The lift target of a lift (N) or a load factor (with `aircraft.mass_kg`
/// of `res`); `load_factor` named as the caller names it.
pub fn lift_target(
    res: &Resolved,
    lift_n: Option<f64>,
    load_factor: Option<(f64, Arg)>,
    lift_arg: Arg,
) -> Result<Option<LiftTarget>, AppError> {
    Ok(match (lift_n, load_factor) {
        (Some(l), _) => Some(LiftTarget::Newtons(l)),
        (None, Some((n, arg))) => {
            let Some(a) = &res.aircraft else {
                return Err(AppError::Usage(format!(
                    "{}: the configuration has no aircraft.mass_kg (the aircraft's mass in kg, \
                     whose weight the rotor lift carries); add [aircraft] mass_kg = … or give \
                     the lift itself with {}",
                    arg.with_value(&csv_num(n)),
                    lift_arg.name()
                )));
            };
            Some(LiftTarget::LoadFactor {
                load_factor: n,
                mass_kg: a.mass_kg,
            })
        }
        (None, None) => None,
    })
}
