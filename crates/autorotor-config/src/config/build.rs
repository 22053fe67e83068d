//! From a [`Resolved`] configuration (user units) to the core's SI types,
//! converting each degree and rpm value exactly once; loads airfoil tables
//! and sizes the run.

use std::f64::consts::PI;
use std::path::Path;

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::{
    io, shipped, AirfoilError, AirfoilTable, ParametricAirfoil, Section, Surface,
};
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::rotor::Rotor;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s, G0_M_S2};
use autorotor_core::pilot::{PilotGains, PilotSpec};
use autorotor_core::rotor_system::{Maneuver, ModelOptions, RotorModel};
use autorotor_core::safety::{SafetyLimits, SafetyRules};
use autorotor_core::schedule::Schedule;
use autorotor_core::simulate::{InitialConditions, Settle, SettleKind, SimulationSpec};
use miette::NamedSource;

use super::raw::PerBlade;
use super::resolved::{AirfoilCfg, AirfoilFileCfg, AtmosphereCfg, Resolved, RotorSpeedCfg};
use crate::error::ConfigError;
use crate::source::{ConfigSource, Spot};

/// Above this many steps a run is refused.
pub const MAX_STEPS: f64 = 2e8;
/// Above this many steps a warning is printed.
pub const WARN_STEPS: f64 = 1e7;

/// Everything the core needs for one run.
pub struct RunSetup {
    pub model: RotorModel,
    pub maneuver: Maneuver,
    pub init: InitialConditions,
    pub spec: SimulationSpec,
    pub estimate: StepEstimate,
    /// `[limits]` and `[aircraft]` in SI, for the run's safety metrics.
    pub limits: SafetyLimits,
    /// `[safety]`: the verdict's thresholds.
    pub rules: SafetyRules,
    /// The pilot flying `maneuver.load_factor`, if any (docs/theory.md §20):
    /// the run's shaft angle (and with a flight path its airspeed) are then
    /// the pilot's, from `maneuver`'s values at t = 0.
    pub pilot: Option<PilotSpec>,
}

/// Steps the run will take, estimated at the initial rotor speed.
#[derive(Clone, Copy, Debug)]
pub struct StepEstimate {
    /// Settling steps (exact: the rotor speed is held during settling).
    pub settle_steps: f64,
    /// Steps after t = 0 at the initial rotor speed.
    pub run_steps: f64,
}

impl StepEstimate {
    pub fn total(&self) -> f64 {
        self.settle_steps + self.run_steps
    }
}

/// Degrees to radians as the schedule scale factor (the same operation as
/// [`deg_to_rad`], so both give identical values).
const RAD_PER_DEG: f64 = PI / 180.0;

fn per_blade_rad(v: &PerBlade, blades: usize) -> Vec<f64> {
    match v {
        PerBlade::All(x) => vec![deg_to_rad(*x); blades],
        PerBlade::Each(xs) => xs.iter().map(|x| deg_to_rad(*x)).collect(),
    }
}

/// The core rotor of a resolved configuration.
pub fn core_rotor(res: &Resolved) -> Rotor {
    res.rotor.to_core()
}

/// The core model of a resolved configuration; `src` locates errors from
/// airfoil files.
pub fn model(res: &Resolved, src: &ConfigSource) -> Result<RotorModel, ConfigError> {
    let rotor = core_rotor(res);
    let aero = match &res.airfoil {
        AirfoilCfg::Shipped {
            name,
            surface,
            drag_offset,
        } => AeroModel::Section(with_drag_offset(
            shipped_section(name, *surface, src)?,
            *drag_offset,
            src,
        )?),
        AirfoilCfg::Parametric(p) => AeroModel::Section(Section::Parametric(ParametricAirfoil {
            lift_slope_per_rad: p.lift_slope_per_rad,
            stall_rad: deg_to_rad(p.stall_deg),
            cd0: p.cd0,
            cd1_per_rad: p.cd1_per_rad,
            cd2_per_rad2: p.cd2_per_rad2,
            cd90: p.cd90,
        })),
        AirfoilCfg::Table {
            files,
            mirror,
            drag_offset,
        } => AeroModel::Section(with_drag_offset(
            Section::Table(load_table(files, *mirror, src)?),
            *drag_offset,
            src,
        )?),
        AirfoilCfg::Linear {
            lift_slope_per_rad,
            cd0,
            reverse_flow_fix,
        } => AeroModel::Linear {
            lift_slope_per_rad: *lift_slope_per_rad,
            cd0: *cd0,
            reverse_flow_fix: *reverse_flow_fix,
        },
    };
    let atmosphere = match res.atmosphere {
        AtmosphereCfg::Isa { altitude_m } => Atmosphere::isa(altitude_m),
        AtmosphereCfg::Direct {
            density_kg_m3,
            kinematic_viscosity_m2_s,
        } => Atmosphere {
            density_kg_m3,
            kinematic_viscosity_m2_s,
        },
    };
    let m = &res.model;
    let options = ModelOptions {
        flap_equation: m.flap_equation,
        rotor_speed_equation: m.rotor_speed_equation,
        inflow: m.inflow,
        kinematics: m.kinematics,
        yawed_flow: m.yawed_flow,
        gravity_m_s2: if m.gravity { G0_M_S2 } else { 0.0 },
    };
    let n = &res.numerics;
    Ok(RotorModel::new(rotor, aero, atmosphere, options)
        .with_quadrature(n.lift_points, n.tip_points))
}

/// `section` with `airfoil.drag_offset` added to its drag.
fn with_drag_offset(
    section: Section,
    drag_offset: f64,
    src: &ConfigSource,
) -> Result<Section, ConfigError> {
    if drag_offset == 0.0 {
        return Ok(section);
    }
    section.with_drag_offset(drag_offset).map_err(|e| {
        let span = src.spot("airfoil.drag_offset").or(Some(Spot::START));
        ConfigError::at(
            src,
            span,
            "airfoil.drag_offset",
            format!("makes a drag coefficient negative: {e}"),
            "this offset",
        )
        .with_help("the offset must not exceed the polar's smallest drag coefficient in magnitude")
    })
}

/// The manoeuvre of a resolved configuration in SI units.
pub fn maneuver(res: &Resolved) -> Maneuver {
    let mv = &res.maneuver;
    Maneuver {
        shaft_angle_rad: mv.shaft_angle_deg.clone().scaled(RAD_PER_DEG),
        airspeed_m_s: mv.airspeed_m_s.clone(),
        collective_rad: mv.collective_deg.clone().scaled(RAD_PER_DEG),
        external_torque_nm: mv.external_torque_nm.clone(),
        fixed_pivot: false,
    }
}

/// The steady inputs of the trim and equilibrium commands: each manoeuvre
/// schedule's value at t = 0, held constant (no shaft rate).
pub fn steady_maneuver(res: &Resolved) -> Maneuver {
    let mv = &res.maneuver;
    let at_zero = |s: &Schedule| Schedule::Constant(s.initial());
    Maneuver {
        shaft_angle_rad: at_zero(&mv.shaft_angle_deg).scaled(RAD_PER_DEG),
        airspeed_m_s: at_zero(&mv.airspeed_m_s),
        collective_rad: at_zero(&mv.collective_deg).scaled(RAD_PER_DEG),
        external_torque_nm: at_zero(&mv.external_torque_nm),
        fixed_pivot: false,
    }
}

/// Build the core types of a simulation; `src` locates errors.
pub fn build(res: &Resolved, src: &ConfigSource) -> Result<RunSetup, ConfigError> {
    let model = model(res, src)?;
    let maneuver = maneuver(res);
    let n = &res.numerics;
    let mv = &res.maneuver;
    let Some(duration_s) = mv.duration_s else {
        return Err(ConfigError::at(
            src,
            src.header_span("maneuver")
                .map(Spot::File)
                .or(Some(Spot::START)),
            "maneuver.duration_s",
            "missing key: the simulated time must be given (`autorotor simulate` needs it)",
            "add `duration_s = …` here",
        )
        .with_help(crate::config::schema::describe("maneuver.duration_s")));
    };

    let i = &res.initial;
    let b = res.rotor.blades;
    let init = InitialConditions {
        rotor_speed_rad_s: i.rotor_speed.rad_s(),
        azimuth_rad: deg_to_rad(i.azimuth_deg),
        flap_rad: per_blade_rad(&i.flap_deg, b),
        flap_rate_rad_s: per_blade_rad(&i.flap_rate_deg_s, b),
        induced_velocity_m_s: i.induced_velocity_m_s,
    };
    let spec = SimulationSpec {
        duration_s,
        step_rad: deg_to_rad(n.step_deg),
        min_rotor_speed_rad_s: rpm_to_rad_s(n.min_rotor_speed_rpm),
        max_step_s: n.max_step_s,
        output_every_steps: n.output_every_steps,
        settle: match (n.settle_revs, n.settle) {
            (0, _) => Settle::None,
            (revs, SettleKind::Revolutions) => Settle::Revolutions(revs),
            (revs, SettleKind::Periodic) => Settle::Periodic {
                fallback_revs: revs,
            },
        },
        max_tip_speed_m_s: crate::config::resolve::TIP_SPEED_LIMIT_M_S,
        max_steps: MAX_STEPS as usize,
    };
    let estimate = estimate_steps(&spec, init.rotor_speed_rad_s);
    check_run_length(res, src, &estimate)?;
    Ok(RunSetup {
        model,
        maneuver,
        init,
        spec,
        estimate,
        limits: safety_limits(res),
        rules: safety_rules(res),
        pilot: pilot_spec(res),
    })
}

/// The pilot of `maneuver.load_factor` and `[pilot]`, SI.
pub fn pilot_spec(res: &Resolved) -> Option<PilotSpec> {
    let (target, p) = (
        res.maneuver.load_factor.as_ref()?,
        res.maneuver.pilot.as_ref()?,
    );
    let mass_kg = res.aircraft.as_ref()?.mass_kg;
    Some(PilotSpec {
        target: target.clone(),
        mass_kg,
        gains: PilotGains {
            proportional_rad: deg_to_rad(p.gain_deg),
            integral_rad_s: deg_to_rad(p.integral_deg_s),
            response_rad_s: 2.0 * PI * p.response_hz,
            damping_ratio: p.damping_ratio,
            feel_lag_s: p.feel_lag_s,
            shaft_angle_range_rad: (
                deg_to_rad(p.min_shaft_angle_deg),
                deg_to_rad(p.max_shaft_angle_deg),
            ),
        },
        flight_path: p.flight_path,
    })
}

/// `[limits]` and the aircraft's mass in SI (docs/theory.md §18).
pub fn safety_limits(res: &Resolved) -> SafetyLimits {
    let l = &res.limits;
    SafetyLimits {
        min_rotor_speed_rad_s: l.min_rotor_speed_rpm.map(rpm_to_rad_s),
        max_rotor_speed_rad_s: l.max_rotor_speed_rpm.map(rpm_to_rad_s),
        clearance_flap_rad: l.clearance_flap_deg.map(deg_to_rad),
        aircraft_mass_kg: res.aircraft.as_ref().map(|a| a.mass_kg),
    }
}

/// `[safety]` in SI.
pub fn safety_rules(res: &Resolved) -> SafetyRules {
    let s = &res.safety;
    SafetyRules {
        marginal_rotor_speed_fraction: s.marginal_rotor_speed_fraction,
        marginal_flap_margin_rad: deg_to_rad(s.marginal_flap_margin_deg),
        recovery_fraction: s.recovery_fraction,
    }
}

/// Steps of settling (as the core counts them) and of the run at Ω0.
pub fn estimate_steps(spec: &SimulationSpec, omega0_rad_s: f64) -> StepEstimate {
    let h = spec.time_step_s(omega0_rad_s);
    // A periodic settle is a trim (its revolutions run only where the trim
    // does not converge): the revolutions bound its cost.
    let settle_revs = match spec.settle {
        Settle::None => 0,
        Settle::Revolutions(n) | Settle::Periodic { fallback_revs: n } => n,
    };
    let settle_steps = if settle_revs > 0 {
        (settle_revs as f64 * 2.0 * PI / (omega0_rad_s.abs() * h).max(1e-300)).round()
    } else {
        0.0
    };
    let run_steps = if h > 0.0 {
        (spec.duration_s / h).ceil()
    } else {
        f64::INFINITY
    };
    StepEstimate {
        settle_steps,
        run_steps,
    }
}

fn check_run_length(
    res: &Resolved,
    src: &ConfigSource,
    est: &StepEstimate,
) -> Result<(), ConfigError> {
    let speed_key = match res.initial.rotor_speed {
        RotorSpeedCfg::Rpm(_) => "initial.rotor_speed_rpm",
        RotorSpeedCfg::RadS(_) => "initial.rotor_speed_rad_s",
    };
    let first_span = |keys: &[&str]| keys.iter().find_map(|k| src.spot(k)).or(Some(Spot::START));
    if est.settle_steps.is_nan() || est.settle_steps > MAX_STEPS {
        let key = "numerics.settle_revs";
        return Err(ConfigError::at(
            src,
            first_span(&[key, speed_key, "numerics.step_deg"]),
            key,
            format!(
                "settling would take {:.3e} steps, more than the limit of {:.0e}",
                est.settle_steps, MAX_STEPS
            ),
            "too many settling steps",
        )
        .with_help(
            "settling runs numerics.settle_revs revolutions at the initial rotor speed with \
             steps of numerics.step_deg: use fewer revolutions, a larger step, or a faster \
             initial rotor speed",
        ));
    }
    if est.total().is_nan() || est.total() > MAX_STEPS {
        let key = "maneuver.duration_s";
        return Err(ConfigError::at(
            src,
            first_span(&[key, "numerics.step_deg", "numerics.max_step_s"]),
            key,
            format!(
                "the run would take about {:.3e} steps (maneuver.duration_s / time step at the \
                 initial rotor speed, plus settling), more than the limit of {:.0e}",
                est.total(),
                MAX_STEPS
            ),
            "too many steps",
        )
        .with_help(
            "shorten maneuver.duration_s, or enlarge numerics.step_deg (the azimuth step), \
             numerics.max_step_s or lower numerics.min_rotor_speed_rpm",
        ));
    }
    Ok(())
}

/// The shipped polar `name` (checked when resolving) in the `surface` state as a section.
fn shipped_section(
    name: &str,
    surface: Surface,
    src: &ConfigSource,
) -> Result<Section, ConfigError> {
    let at = |what: String| {
        ConfigError::at(
            src,
            src.spot("airfoil.name")
                .or_else(|| src.spot("preset"))
                .or(Some(Spot::START)),
            "airfoil.name",
            what,
            "this airfoil",
        )
    };
    match shipped::section_with(name, surface) {
        Some(Ok(section)) => Ok(section),
        Some(Err(e)) => Err(at(format!("the shipped airfoil is not usable: {e}"))),
        None => Err(
            at(format!("no shipped airfoil \"{name}\"")).with_help(format!(
                "the shipped airfoils are: {}",
                shipped::names().join(", ")
            )),
        ),
    }
}

/// Load and combine the polar files into one table.
fn load_table(
    files: &[AirfoilFileCfg],
    mirror: bool,
    src: &ConfigSource,
) -> Result<AirfoilTable, ConfigError> {
    let mut polars = Vec::new();
    let mut names = Vec::new();
    for (i, f) in files.iter().enumerate() {
        let key = format!("airfoil.files[{i}].path");
        // Any format the `airfoil` commands read, by extension or content.
        match io::read_file(&f.path, f.re) {
            Ok(d) => polars.extend(d.polars),
            Err(e) => return Err(airfoil_error(&e, &key, &f.path, src)),
        }
        names.push(f.path.file_stem().map_or_else(
            || f.path.display().to_string(),
            |s| s.to_string_lossy().into(),
        ));
    }
    AirfoilTable::new(names.join("+"), polars, mirror).map_err(|e| {
        let span = src.spot("airfoil.files").or(Some(Spot::START));
        let mut err = ConfigError::at(
            src,
            span,
            "airfoil.files",
            format!("the airfoil table is not usable: {e}"),
            "these polars",
        );
        let text = e.to_string();
        err = if !mirror && (text.contains("180") || text.contains("span")) {
            err.with_help(
                "data given for 0° to 180° only (a symmetric section) needs airfoil.mirror = true",
            )
        } else {
            err.with_help(
                "each polar must cover −180° to 180° (or 0° to 180° with airfoil.mirror = true)",
            )
        };
        err
    })
}

/// An airfoil file error: at the file's line when it has one, else at the
/// config key that names the file.
fn airfoil_error(e: &AirfoilError, key: &str, path: &Path, src: &ConfigSource) -> ConfigError {
    let config_span = src.spot(key).or(Some(Spot::START));
    let text = crate::files::read_text(path, crate::files::MAX_AIRFOIL_BYTES, "").ok();
    let help = match text.as_deref().and_then(|t| io::Format::detect(path, t)) {
        Some(format) => format.help().to_string(),
        None => format!(
            "an airfoil file in one of the formats {} (by extension: {})",
            io::Format::NAMES.join(", "),
            io::Format::EXTENSIONS
        ),
    };
    if let AirfoilError::Parse { line, message, .. } = e {
        if let Some(text) = text {
            let span = crate::source::line_span(&text, *line);
            let name = path.display().to_string();
            return ConfigError {
                message: format!("{key}: {name}: line {line}: {message}"),
                label: message.clone(),
                span: Some(span),
                source: Some(Box::new(NamedSource::new(name, text))),
                help: Some(format!("{help} (the file is named by {key})")),
            };
        }
    }
    ConfigError::at(
        src,
        config_span,
        key,
        format!("cannot use the airfoil file: {e}"),
        "this file",
    )
    .with_help(help)
}
