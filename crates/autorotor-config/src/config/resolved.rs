//! The resolved configuration: every value explicit (defaults and preset
//! values filled in, ranges checked), still in the user's units.
//!
//! It is the single source of truth for a run: the core types are built
//! from it ([`super::build`]) and it is written to `config.resolved.toml` by
//! [`Resolved::to_toml`], which reads back to the same values bit for bit,
//! so running the written file reproduces the run byte for byte.

use std::path::PathBuf;

use autorotor_core::aero::Kinematics;
use autorotor_core::airfoil::Surface;
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::rotor::{FlapStops, Hub, HubKind, Rotation, Rotor, Teeter, TeeterStops};
use autorotor_core::model::units::{deg_to_rad, rad_to_deg};
use autorotor_core::rotor_system::{FlapEquation, RotorSpeedEquation};
use autorotor_core::schedule::Schedule;
use autorotor_core::simulate::SettleKind;
use autorotor_core::Named;

use super::raw::PerBlade;
use crate::format::{toml_float, toml_string, user_units};

/// A fully resolved configuration (user units).
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    pub preset: Option<String>,
    pub rotor: RotorCfg,
    pub airfoil: AirfoilCfg,
    pub atmosphere: AtmosphereCfg,
    pub model: ModelCfg,
    pub numerics: NumericsCfg,
    pub initial: InitialCfg,
    pub maneuver: ManeuverCfg,
    /// `None` only for a simulation whose defaults cannot be derived (a
    /// stopped initial rotor) and whose file has no `[equilibria]` keys.
    pub equilibria: Option<EquilibriaCfg>,
    /// `[aircraft]`, when the file gives it.
    pub aircraft: Option<AircraftCfg>,
    /// `[limits]`: each limit only when the file gives it.
    pub limits: LimitsCfg,
    /// `[safety]`: the verdict's thresholds, defaults filled in.
    pub safety: SafetyCfg,
}

/// `[limits]`: the limits a run is judged against (docs/theory.md §18).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LimitsCfg {
    /// Lowest allowed rotor speed, rpm.
    pub min_rotor_speed_rpm: Option<f64>,
    /// Highest allowed rotor speed, rpm.
    pub max_rotor_speed_rpm: Option<f64>,
    /// Lowest flap angle of a blade passing ψ = 0° (over the tail and the
    /// propeller) before it strikes them, deg.
    pub clearance_flap_deg: Option<f64>,
}

/// `[safety]`: the thresholds of the verdict's rules (docs/theory.md §18.2).
#[derive(Clone, Debug, PartialEq)]
pub struct SafetyCfg {
    /// A rotor speed within this fraction of a limit is marginal.
    pub marginal_rotor_speed_fraction: f64,
    /// A blade within this of a stop or of the clearance is marginal, deg.
    pub marginal_flap_margin_deg: f64,
    /// Recovered: back above this fraction of the initial rotor speed.
    pub recovery_fraction: f64,
}

impl Default for SafetyCfg {
    fn default() -> Self {
        SafetyCfg {
            marginal_rotor_speed_fraction: 0.05,
            marginal_flap_margin_deg: 2.0,
            recovery_fraction: 0.95,
        }
    }
}

/// `[aircraft]`: the aircraft the rotor carries.
#[derive(Clone, Debug, PartialEq)]
pub struct AircraftCfg {
    /// Mass of the whole aircraft, kg (its weight m·g0 is the rotor lift of
    /// level flight, load factor 1).
    pub mass_kg: f64,
}

/// `[rotor]`, SI lengths and inertias, degrees for angles.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorCfg {
    pub blades: usize,
    pub radius_m: f64,
    pub chord_m: f64,
    pub root_cutout_m: f64,
    pub hinge_offset_m: f64,
    pub twist_deg: f64,
    pub tip_loss: f64,
    pub flap_inertia_kg_m2: f64,
    pub blade_weight_moment_nm: f64,
    pub blade_mass_kg: f64,
    pub polar_inertia_kg_m2: f64,
    pub pivot_distance_m: f64,
    pub rotation: Rotation,
    pub stops: Option<StopsCfg>,
    /// `None`: articulated (`hub = "articulated"`); `Some`: a two-blade
    /// teetering hub (`hub = "teetering"` and its keys).
    pub teeter: Option<TeeterCfg>,
}

/// A teetering hub in user units (docs/theory.md §17).
#[derive(Clone, Debug, PartialEq)]
pub struct TeeterCfg {
    pub undersling_m: f64,
    pub precone_deg: f64,
    pub delta3_deg: f64,
    pub stops: Option<TeeterStopsCfg>,
    pub spring_nm_rad: f64,
    pub damper_nm_s_rad: f64,
}

/// Symmetric teeter stops at ±`stop_deg`.
#[derive(Clone, Debug, PartialEq)]
pub struct TeeterStopsCfg {
    pub stop_deg: f64,
    pub stiffness_nm_rad: f64,
    pub damping_nm_s_rad: f64,
}

impl TeeterCfg {
    /// The core's teetering hub (SI, radians).
    pub fn to_core(&self) -> Teeter {
        Teeter {
            undersling_m: self.undersling_m,
            precone_rad: deg_to_rad(self.precone_deg),
            delta3_rad: deg_to_rad(self.delta3_deg),
            stops: self.stops.as_ref().map(|s| TeeterStops {
                stop_rad: deg_to_rad(s.stop_deg),
                stiffness_nm_rad: s.stiffness_nm_rad,
                damping_nm_s_rad: s.damping_nm_s_rad,
            }),
            spring_nm_rad: self.spring_nm_rad,
            damper_nm_s_rad: self.damper_nm_s_rad,
        }
    }
}

impl RotorCfg {
    /// The `[rotor]` of a core rotor in user units (degrees, each the
    /// shortest decimal that converts back): the inverse of
    /// [`RotorCfg::to_core`].
    pub fn from_core(r: &Rotor) -> RotorCfg {
        let deg = |rad: f64| user_units(rad, rad_to_deg, deg_to_rad);
        RotorCfg {
            blades: r.blades,
            radius_m: r.radius_m,
            chord_m: r.chord_m,
            root_cutout_m: r.root_cutout_m,
            hinge_offset_m: r.hinge_offset_m,
            twist_deg: deg(r.twist_rad),
            tip_loss: r.tip_loss,
            flap_inertia_kg_m2: r.flap_inertia_kg_m2,
            blade_weight_moment_nm: r.blade_weight_moment_nm,
            blade_mass_kg: r.blade_mass_kg,
            polar_inertia_kg_m2: r.polar_inertia_kg_m2,
            pivot_distance_m: r.pivot_distance_m,
            rotation: r.rotation,
            stops: r.flap_stops.map(|s| StopsCfg {
                up_deg: deg(s.up_rad),
                down_deg: deg(s.down_rad),
                stiffness_nm_rad: s.stiffness_nm_rad,
                damping_nm_s_rad: s.damping_nm_s_rad,
            }),
            teeter: r.teeter().map(|t| TeeterCfg {
                undersling_m: t.undersling_m,
                precone_deg: deg(t.precone_rad),
                delta3_deg: deg(t.delta3_rad),
                stops: t.stops.map(|s| TeeterStopsCfg {
                    stop_deg: deg(s.stop_rad),
                    stiffness_nm_rad: s.stiffness_nm_rad,
                    damping_nm_s_rad: s.damping_nm_s_rad,
                }),
                spring_nm_rad: t.spring_nm_rad,
                damper_nm_s_rad: t.damper_nm_s_rad,
            }),
        }
    }

    /// The core's rotor (SI, radians): the one mapping from `[rotor]` to
    /// [`Rotor`].
    pub fn to_core(&self) -> Rotor {
        let r = self;
        Rotor {
            blades: r.blades,
            radius_m: r.radius_m,
            chord_m: r.chord_m,
            root_cutout_m: r.root_cutout_m,
            hinge_offset_m: r.hinge_offset_m,
            twist_rad: deg_to_rad(r.twist_deg),
            tip_loss: r.tip_loss,
            flap_inertia_kg_m2: r.flap_inertia_kg_m2,
            blade_weight_moment_nm: r.blade_weight_moment_nm,
            blade_mass_kg: r.blade_mass_kg,
            polar_inertia_kg_m2: r.polar_inertia_kg_m2,
            pivot_distance_m: r.pivot_distance_m,
            flap_stops: r.stops.as_ref().map(|s| FlapStops {
                up_rad: deg_to_rad(s.up_deg),
                down_rad: deg_to_rad(s.down_deg),
                stiffness_nm_rad: s.stiffness_nm_rad,
                damping_nm_s_rad: s.damping_nm_s_rad,
            }),
            rotation: r.rotation,
            hub: match &r.teeter {
                None => Hub::Articulated,
                Some(t) => Hub::Teetering(t.to_core()),
            },
        }
    }
}

/// Flap stops.
#[derive(Clone, Debug, PartialEq)]
pub struct StopsCfg {
    pub up_deg: f64,
    pub down_deg: f64,
    pub stiffness_nm_rad: f64,
    pub damping_nm_s_rad: f64,
}

/// `[airfoil]`.
#[derive(Clone, Debug, PartialEq)]
pub enum AirfoilCfg {
    /// A shipped polar (`autorotor_core::airfoil::shipped`), by canonical name and
    /// surface state.
    Shipped {
        name: String,
        surface: Surface,
        /// Added to c_d at every angle and Reynolds number.
        drag_offset: f64,
    },
    Parametric(ParametricCfg),
    Table {
        files: Vec<AirfoilFileCfg>,
        mirror: bool,
        /// Added to c_d at every angle and Reynolds number.
        drag_offset: f64,
    },
    Linear {
        lift_slope_per_rad: f64,
        cd0: f64,
        reverse_flow_fix: bool,
    },
}

/// The parametric section in user units.
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricCfg {
    pub lift_slope_per_rad: f64,
    pub stall_deg: f64,
    pub cd0: f64,
    pub cd1_per_rad: f64,
    pub cd2_per_rad2: f64,
    pub cd90: f64,
}

/// One polar file, its path made absolute.
#[derive(Clone, Debug, PartialEq)]
pub struct AirfoilFileCfg {
    pub path: PathBuf,
    pub re: Option<f64>,
}

/// `[atmosphere]`.
#[derive(Clone, Debug, PartialEq)]
pub enum AtmosphereCfg {
    Isa {
        altitude_m: f64,
    },
    Direct {
        density_kg_m3: f64,
        kinematic_viscosity_m2_s: f64,
    },
}

/// `[model]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelCfg {
    pub flap_equation: FlapEquation,
    pub rotor_speed_equation: RotorSpeedEquation,
    /// The inflow model, the prescribed one with its velocity
    /// (`model.induced_velocity_m_s`).
    pub inflow: InflowModel,
    pub kinematics: Kinematics,
    /// Profile drag on the whole wind, radial component included.
    pub yawed_flow: bool,
    pub gravity: bool,
}

/// `[numerics]`.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericsCfg {
    pub step_deg: f64,
    pub min_rotor_speed_rpm: f64,
    pub max_step_s: f64,
    pub lift_points: usize,
    pub tip_points: usize,
    pub output_every_steps: usize,
    pub settle: SettleKind,
    pub settle_revs: usize,
}

/// Initial rotor speed in the unit the user chose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotorSpeedCfg {
    Rpm(f64),
    RadS(f64),
}

impl RotorSpeedCfg {
    /// The speed in rad/s.
    pub fn rad_s(self) -> f64 {
        match self {
            RotorSpeedCfg::Rpm(v) => autorotor_core::model::units::rpm_to_rad_s(v),
            RotorSpeedCfg::RadS(v) => v,
        }
    }
}

/// `[initial]`.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialCfg {
    pub rotor_speed: RotorSpeedCfg,
    pub azimuth_deg: f64,
    pub flap_deg: PerBlade,
    pub flap_rate_deg_s: PerBlade,
    pub induced_velocity_m_s: Option<f64>,
}

/// `[maneuver]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ManeuverCfg {
    /// Required by `simulate` only.
    pub duration_s: Option<f64>,
    pub shaft_angle_deg: Schedule,
    pub airspeed_m_s: Schedule,
    pub collective_deg: Schedule,
    pub external_torque_nm: Schedule,
    /// The load factor a pilot flies (docs/theory.md §20); with it the
    /// shaft angle is the pilot's, starting from `shaft_angle_deg`.
    pub load_factor: Option<Schedule>,
    /// `[pilot]`, given when `load_factor` is.
    pub pilot: Option<PilotCfg>,
}

/// `[pilot]`: the pilot's loop (docs/theory.md §20), user units.
#[derive(Clone, Debug, PartialEq)]
pub struct PilotCfg {
    /// Shaft-angle command per unit load-factor error, deg.
    pub gain_deg: f64,
    /// Its integral gain, deg/s per unit error.
    pub integral_deg_s: f64,
    /// Natural frequency of the shaft's pitch response, Hz.
    pub response_hz: f64,
    pub damping_ratio: f64,
    /// Lag of the load factor the pilot feels, s.
    pub feel_lag_s: f64,
    /// The stick's range of shaft angle, deg.
    pub min_shaft_angle_deg: f64,
    pub max_shaft_angle_deg: f64,
    /// The airspeed and path angle from the point-mass equations.
    pub flight_path: bool,
}

impl Default for PilotCfg {
    fn default() -> Self {
        PilotCfg {
            gain_deg: 20.0,
            integral_deg_s: 80.0,
            response_hz: 2.0,
            damping_ratio: 0.7,
            feel_lag_s: 0.1,
            min_shaft_angle_deg: -30.0,
            max_shaft_angle_deg: 30.0,
            flight_path: false,
        }
    }
}

/// `[equilibria]`: rotor-speed range, scan points and release speed of the
/// steady analyses.
#[derive(Clone, Debug, PartialEq)]
pub struct EquilibriaCfg {
    pub min_rotor_speed_rpm: f64,
    pub max_rotor_speed_rpm: f64,
    pub points: usize,
    pub release_rotor_speed_rpm: f64,
}

/// Line-by-line TOML writer (fixed key order, exact floats).
#[derive(Default)]
struct TomlWriter {
    out: String,
}

impl TomlWriter {
    fn comment(&mut self, text: &str) {
        for line in text.lines() {
            if line.is_empty() {
                self.out.push_str("#\n");
            } else {
                self.out.push_str(&format!("# {line}\n"));
            }
        }
    }
    fn table(&mut self, name: &str) {
        if !self.out.is_empty() {
            self.out.push('\n');
        }
        self.out.push_str(&format!("[{name}]\n"));
    }
    fn raw(&mut self, key: &str, value: &str) {
        self.out.push_str(&format!("{key} = {value}\n"));
    }
    fn float(&mut self, key: &str, v: f64) {
        self.raw(key, &toml_float(v));
    }
    fn int(&mut self, key: &str, v: usize) {
        self.raw(key, &v.to_string());
    }
    fn string(&mut self, key: &str, v: &str) {
        self.raw(key, &toml_string(v));
    }
    fn boolean(&mut self, key: &str, v: bool) {
        self.raw(key, if v { "true" } else { "false" });
    }
}

fn float_array(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| toml_float(*v)).collect();
    format!("[{}]", items.join(", "))
}

fn per_blade(v: &PerBlade) -> String {
    match v {
        PerBlade::All(x) => toml_float(*x),
        PerBlade::Each(xs) => float_array(xs),
    }
}

fn schedule(s: &Schedule) -> String {
    match s {
        Schedule::Constant(v) => toml_float(*v),
        Schedule::Table {
            t_s,
            values,
            interpolation,
        } => format!(
            "{{ t_s = {}, values = {}, interpolation = {} }}",
            float_array(t_s),
            float_array(values),
            toml_string(interpolation.name())
        ),
        Schedule::Dip(dip) => {
            let fields: Vec<String> = dip
                .fields()
                .iter()
                .map(|(name, v, _)| format!("{name} = {}", toml_float(*v)))
                .collect();
            format!("{{ dip = {{ {} }} }}", fields.join(", "))
        }
    }
}

impl RotorCfg {
    fn write(&self, w: &mut TomlWriter) {
        w.table("rotor");
        w.int("blades", self.blades);
        w.float("radius_m", self.radius_m);
        w.float("chord_m", self.chord_m);
        w.float("root_cutout_m", self.root_cutout_m);
        w.float("hinge_offset_m", self.hinge_offset_m);
        w.float("twist_deg", self.twist_deg);
        w.float("tip_loss", self.tip_loss);
        w.float("flap_inertia_kg_m2", self.flap_inertia_kg_m2);
        w.float("blade_weight_moment_nm", self.blade_weight_moment_nm);
        w.float("blade_mass_kg", self.blade_mass_kg);
        w.float("polar_inertia_kg_m2", self.polar_inertia_kg_m2);
        w.float("pivot_distance_m", self.pivot_distance_m);
        w.string("rotation", self.rotation.name());
        match &self.stops {
            // A teetering hub has no flap stops (its teeter stops follow).
            None if self.teeter.is_some() => {}
            None => w.boolean("flap_stops", false),
            Some(s) => {
                w.boolean("flap_stops", true);
                w.float("flap_stop_up_deg", s.up_deg);
                w.float("flap_stop_down_deg", s.down_deg);
                w.float("flap_stop_stiffness_nm_rad", s.stiffness_nm_rad);
                w.float("flap_stop_damping_nm_s_rad", s.damping_nm_s_rad);
            }
        }
        // Only a teetering hub writes its keys: an articulated rotor's file
        // stays as it was before the hub could be chosen.
        if let Some(t) = &self.teeter {
            w.string("hub", HubKind::Teetering.name());
            w.float("undersling_m", t.undersling_m);
            w.float("precone_deg", t.precone_deg);
            w.float("delta3_deg", t.delta3_deg);
            if let Some(s) = &t.stops {
                w.float("teeter_stop_deg", s.stop_deg);
                w.float("teeter_stop_stiffness_nm_rad", s.stiffness_nm_rad);
                w.float("teeter_stop_damping_nm_s_rad", s.damping_nm_s_rad);
            }
            w.float("teeter_spring_nm_rad", t.spring_nm_rad);
            w.float("teeter_damper_nm_s_rad", t.damper_nm_s_rad);
        }
    }
}

impl AirfoilCfg {
    fn write(&self, w: &mut TomlWriter) {
        w.table("airfoil");
        match self {
            AirfoilCfg::Shipped {
                name,
                surface,
                drag_offset,
            } => {
                w.string("kind", "shipped");
                w.string("name", name);
                w.string("surface", surface.name());
                w.float("drag_offset", *drag_offset);
            }
            AirfoilCfg::Parametric(p) => {
                w.string("kind", "parametric");
                w.float("lift_slope_per_rad", p.lift_slope_per_rad);
                w.float("stall_deg", p.stall_deg);
                w.float("cd0", p.cd0);
                w.float("cd1_per_rad", p.cd1_per_rad);
                w.float("cd2_per_rad2", p.cd2_per_rad2);
                w.float("cd90", p.cd90);
            }
            AirfoilCfg::Table {
                files,
                mirror,
                drag_offset,
            } => {
                w.string("kind", "table");
                let items: Vec<String> = files
                    .iter()
                    .map(|f| {
                        let path = toml_string(&f.path.to_string_lossy());
                        match f.re {
                            Some(re) => format!("{{ path = {path}, re = {} }}", toml_float(re)),
                            None => format!("{{ path = {path} }}"),
                        }
                    })
                    .collect();
                w.raw("files", &format!("[\n    {},\n]", items.join(",\n    ")));
                w.boolean("mirror", *mirror);
                w.float("drag_offset", *drag_offset);
            }
            AirfoilCfg::Linear {
                lift_slope_per_rad,
                cd0,
                reverse_flow_fix,
            } => {
                w.string("kind", "linear");
                w.float("lift_slope_per_rad", *lift_slope_per_rad);
                w.float("cd0", *cd0);
                w.boolean("reverse_flow_fix", *reverse_flow_fix);
            }
        }
    }
}

/// A `[rotor]` + `[airfoil]` block (for `autorotor presets --show`).
pub fn rotor_and_airfoil_toml(header: &str, rotor: &RotorCfg, airfoil: &AirfoilCfg) -> String {
    let mut w = TomlWriter::default();
    w.comment(header);
    rotor.write(&mut w);
    airfoil.write(&mut w);
    w.out
}

/// An `[airfoil]` table alone.
pub fn airfoil_toml(airfoil: &AirfoilCfg) -> String {
    let mut w = TomlWriter::default();
    airfoil.write(&mut w);
    w.out
}

impl Resolved {
    /// The configuration as TOML, every value explicit; reads back to an
    /// identical [`Resolved`].
    pub fn to_toml(&self) -> String {
        let mut w = TomlWriter::default();
        w.comment(&format!(
            "Resolved configuration written by autorotor {}.\n\
             Every default and preset value is explicit; the command that wrote it\n\
             (`autorotor simulate`, `trim`, …) reproduces its outputs exactly from this file.",
            env!("CARGO_PKG_VERSION")
        ));
        if let Some(p) = &self.preset {
            w.comment("The preset below supplies nothing more: every value is set here.");
            w.string("preset", p);
        }
        self.rotor.write(&mut w);
        self.airfoil.write(&mut w);

        w.table("atmosphere");
        match &self.atmosphere {
            AtmosphereCfg::Isa { altitude_m } => w.float("altitude_m", *altitude_m),
            AtmosphereCfg::Direct {
                density_kg_m3,
                kinematic_viscosity_m2_s,
            } => {
                w.float("density_kg_m3", *density_kg_m3);
                w.float("kinematic_viscosity_m2_s", *kinematic_viscosity_m2_s);
            }
        }

        let m = &self.model;
        w.table("model");
        w.string("flap_equation", m.flap_equation.name());
        w.string("rotor_speed_equation", m.rotor_speed_equation.name());
        w.string("inflow", m.inflow.name());
        if let Some(v) = m.inflow.prescribed_velocity_m_s() {
            w.float("induced_velocity_m_s", v);
        }
        w.string("kinematics", m.kinematics.name());
        w.boolean("yawed_flow", m.yawed_flow);
        w.boolean("gravity", m.gravity);

        let n = &self.numerics;
        w.table("numerics");
        w.float("step_deg", n.step_deg);
        w.float("min_rotor_speed_rpm", n.min_rotor_speed_rpm);
        w.float("max_step_s", n.max_step_s);
        w.int("lift_points", n.lift_points);
        w.int("tip_points", n.tip_points);
        w.int("output_every_steps", n.output_every_steps);
        w.string("settle", n.settle.name());
        w.int("settle_revs", n.settle_revs);

        let i = &self.initial;
        w.table("initial");
        match i.rotor_speed {
            RotorSpeedCfg::Rpm(v) => w.float("rotor_speed_rpm", v),
            RotorSpeedCfg::RadS(v) => w.float("rotor_speed_rad_s", v),
        }
        w.float("azimuth_deg", i.azimuth_deg);
        w.raw("flap_deg", &per_blade(&i.flap_deg));
        w.raw("flap_rate_deg_s", &per_blade(&i.flap_rate_deg_s));
        if let Some(v) = i.induced_velocity_m_s {
            w.float("induced_velocity_m_s", v);
        }

        let mv = &self.maneuver;
        w.table("maneuver");
        if let Some(d) = mv.duration_s {
            w.float("duration_s", d);
        }
        w.raw("shaft_angle_deg", &schedule(&mv.shaft_angle_deg));
        w.raw("airspeed_m_s", &schedule(&mv.airspeed_m_s));
        w.raw("collective_deg", &schedule(&mv.collective_deg));
        w.raw("external_torque_nm", &schedule(&mv.external_torque_nm));
        if let Some(n) = &mv.load_factor {
            w.raw("load_factor", &schedule(n));
        }
        if let Some(p) = &mv.pilot {
            w.table("pilot");
            w.float("gain_deg", p.gain_deg);
            w.float("integral_deg_s", p.integral_deg_s);
            w.float("response_hz", p.response_hz);
            w.float("damping_ratio", p.damping_ratio);
            w.float("feel_lag_s", p.feel_lag_s);
            w.float("min_shaft_angle_deg", p.min_shaft_angle_deg);
            w.float("max_shaft_angle_deg", p.max_shaft_angle_deg);
            w.boolean("flight_path", p.flight_path);
        }

        if let Some(e) = &self.equilibria {
            w.table("equilibria");
            w.float("min_rotor_speed_rpm", e.min_rotor_speed_rpm);
            w.float("max_rotor_speed_rpm", e.max_rotor_speed_rpm);
            w.int("points", e.points);
            w.float("release_rotor_speed_rpm", e.release_rotor_speed_rpm);
        }
        if let Some(a) = &self.aircraft {
            w.table("aircraft");
            w.float("mass_kg", a.mass_kg);
        }
        let l = &self.limits;
        if *l != LimitsCfg::default() {
            w.table("limits");
            for (key, v) in [
                ("min_rotor_speed_rpm", l.min_rotor_speed_rpm),
                ("max_rotor_speed_rpm", l.max_rotor_speed_rpm),
                ("clearance_flap_deg", l.clearance_flap_deg),
            ] {
                if let Some(v) = v {
                    w.float(key, v);
                }
            }
        }
        let s = &self.safety;
        w.table("safety");
        w.float(
            "marginal_rotor_speed_fraction",
            s.marginal_rotor_speed_fraction,
        );
        w.float("marginal_flap_margin_deg", s.marginal_flap_margin_deg);
        w.float("recovery_fraction", s.recovery_fraction);
        w.out
    }
}
