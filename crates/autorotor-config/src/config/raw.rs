//! The configuration as the user writes it: every key optional, unknown keys
//! rejected (`deny_unknown_fields`), units in the key names (degrees, rpm).
//! Nothing is checked here beyond TOML types; [`super::resolve`] fills in
//! defaults and preset values and checks ranges.
//!
//! The model's choices (`rotation`, `surface`, `inflow`, …) are read
//! straight into the core's enums by their [`Named`] names ([`by_name`]).

use std::fmt;
use std::marker::PhantomData;

use autorotor_core::aero::Kinematics;
use autorotor_core::airfoil::Surface;
use autorotor_core::inflow::InflowKind;
use autorotor_core::model::rotor::{HubKind, Rotation};
use autorotor_core::rotor_system::{FlapEquation, RotorSpeedEquation};
use autorotor_core::schedule::Interpolation;
use autorotor_core::simulate::SettleKind;
use autorotor_core::Named;
use serde::de::{self, DeserializeSeed, EnumAccess, MapAccess, SeqAccess, VariantAccess, Visitor};
use serde::{Deserialize, Deserializer};

/// The whole file.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawConfig {
    pub preset: Option<String>,
    #[serde(default)]
    pub rotor: RawRotor,
    #[serde(default)]
    pub airfoil: RawAirfoil,
    #[serde(default)]
    pub atmosphere: RawAtmosphere,
    #[serde(default)]
    pub model: RawModel,
    #[serde(default)]
    pub numerics: RawNumerics,
    #[serde(default)]
    pub initial: RawInitial,
    #[serde(default)]
    pub maneuver: RawManeuver,
    #[serde(default)]
    pub equilibria: RawEquilibria,
    #[serde(default)]
    pub aircraft: RawAircraft,
    #[serde(default)]
    pub limits: RawLimits,
    #[serde(default)]
    pub safety: RawSafety,
    #[serde(default)]
    pub pilot: RawPilot,
}

/// `[limits]`: the rotor's and the aircraft's limits a run is judged against.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLimits {
    pub min_rotor_speed_rpm: Option<f64>,
    pub max_rotor_speed_rpm: Option<f64>,
    pub clearance_flap_deg: Option<f64>,
}

/// `[pilot]`: how the pilot flies `maneuver.load_factor`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPilot {
    pub gain_deg: Option<f64>,
    pub integral_deg_s: Option<f64>,
    pub response_hz: Option<f64>,
    pub damping_ratio: Option<f64>,
    pub feel_lag_s: Option<f64>,
    pub min_shaft_angle_deg: Option<f64>,
    pub max_shaft_angle_deg: Option<f64>,
    pub flight_path: Option<bool>,
}

/// `[safety]`: the thresholds of the verdict's rules.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSafety {
    pub marginal_rotor_speed_fraction: Option<f64>,
    pub marginal_flap_margin_deg: Option<f64>,
    pub recovery_fraction: Option<f64>,
}

/// `[aircraft]`: what the rotor carries (for `trim --load-factor`).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAircraft {
    pub mass_kg: Option<f64>,
}

/// `[rotor]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRotor {
    pub blades: Option<i64>,
    pub radius_m: Option<f64>,
    pub chord_m: Option<f64>,
    pub root_cutout_m: Option<f64>,
    pub hinge_offset_m: Option<f64>,
    pub twist_deg: Option<f64>,
    pub tip_loss: Option<f64>,
    pub flap_inertia_kg_m2: Option<f64>,
    pub blade_weight_moment_nm: Option<f64>,
    pub blade_mass_kg: Option<f64>,
    pub polar_inertia_kg_m2: Option<f64>,
    pub pivot_distance_m: Option<f64>,
    #[serde(default, deserialize_with = "by_name")]
    pub rotation: Option<Rotation>,
    pub flap_stops: Option<bool>,
    pub flap_stop_up_deg: Option<f64>,
    pub flap_stop_down_deg: Option<f64>,
    pub flap_stop_stiffness_nm_rad: Option<f64>,
    pub flap_stop_damping_nm_s_rad: Option<f64>,
    #[serde(default, deserialize_with = "by_name")]
    pub hub: Option<HubKind>,
    pub undersling_m: Option<f64>,
    pub precone_deg: Option<f64>,
    pub delta3_deg: Option<f64>,
    pub teeter_stop_deg: Option<f64>,
    pub teeter_stop_stiffness_nm_rad: Option<f64>,
    pub teeter_stop_damping_nm_s_rad: Option<f64>,
    pub teeter_spring_nm_rad: Option<f64>,
    pub teeter_damper_nm_s_rad: Option<f64>,
}

/// `[airfoil]`: one struct for the four kinds; keys that do not belong to
/// the chosen kind are rejected in [`super::resolve`].
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAirfoil {
    pub kind: Option<AirfoilKind>,
    pub name: Option<String>,
    #[serde(default, deserialize_with = "by_name")]
    pub surface: Option<Surface>,
    pub lift_slope_per_rad: Option<f64>,
    pub stall_deg: Option<f64>,
    pub cd0: Option<f64>,
    pub cd1_per_rad: Option<f64>,
    pub cd2_per_rad2: Option<f64>,
    pub cd90: Option<f64>,
    pub files: Option<Vec<RawAirfoilFile>>,
    pub mirror: Option<bool>,
    pub drag_offset: Option<f64>,
    pub reverse_flow_fix: Option<bool>,
}

/// Section model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AirfoilKind {
    Shipped,
    Parametric,
    Table,
    Linear,
}

/// One polar file of `airfoil.files`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAirfoilFile {
    pub path: Option<String>,
    pub re: Option<f64>,
}

/// `[atmosphere]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAtmosphere {
    pub altitude_m: Option<f64>,
    pub density_kg_m3: Option<f64>,
    pub kinematic_viscosity_m2_s: Option<f64>,
}

/// `[model]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawModel {
    #[serde(default, deserialize_with = "by_name")]
    pub flap_equation: Option<FlapEquation>,
    #[serde(default, deserialize_with = "by_name")]
    pub rotor_speed_equation: Option<RotorSpeedEquation>,
    #[serde(default, deserialize_with = "by_name")]
    pub inflow: Option<InflowKind>,
    pub induced_velocity_m_s: Option<f64>,
    #[serde(default, deserialize_with = "by_name")]
    pub kinematics: Option<Kinematics>,
    pub yawed_flow: Option<bool>,
    pub gravity: Option<bool>,
}

/// `[numerics]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNumerics {
    pub step_deg: Option<f64>,
    pub min_rotor_speed_rpm: Option<f64>,
    pub max_step_s: Option<f64>,
    pub lift_points: Option<i64>,
    pub tip_points: Option<i64>,
    pub output_every_steps: Option<i64>,
    #[serde(default, deserialize_with = "by_name")]
    pub settle: Option<SettleKind>,
    pub settle_revs: Option<i64>,
}

/// `[initial]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawInitial {
    pub rotor_speed_rpm: Option<f64>,
    pub rotor_speed_rad_s: Option<f64>,
    pub azimuth_deg: Option<f64>,
    pub flap_deg: Option<PerBlade>,
    pub flap_rate_deg_s: Option<PerBlade>,
    pub induced_velocity_m_s: Option<f64>,
}

/// A number for all blades, or one number per blade.
#[derive(Clone, Debug, PartialEq)]
pub enum PerBlade {
    All(f64),
    Each(Vec<f64>),
}

impl<'de> Deserialize<'de> for PerBlade {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = PerBlade;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number (all blades) or an array of numbers (one per blade)")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<PerBlade, E> {
                Ok(PerBlade::All(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<PerBlade, E> {
                Ok(PerBlade::All(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<PerBlade, E> {
                Ok(PerBlade::All(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<PerBlade, A::Error> {
                Vec::<f64>::deserialize(de::value::SeqAccessDeserializer::new(seq))
                    .map(PerBlade::Each)
            }
        }
        d.deserialize_any(V)
    }
}

/// `[equilibria]`: the rotor-speed range and release speed of the steady
/// analyses (`trim`, `torque-curve`, `hump`, `sweep`).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawEquilibria {
    pub min_rotor_speed_rpm: Option<f64>,
    pub max_rotor_speed_rpm: Option<f64>,
    pub points: Option<i64>,
    pub release_rotor_speed_rpm: Option<f64>,
}

/// `[maneuver]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawManeuver {
    pub duration_s: Option<f64>,
    pub shaft_angle_deg: Option<RawSchedule>,
    pub airspeed_m_s: Option<RawSchedule>,
    pub collective_deg: Option<RawSchedule>,
    pub external_torque_nm: Option<RawSchedule>,
    pub load_factor: Option<RawSchedule>,
}

/// A manoeuvre input: a number (constant) or a table (`t_s`/`values`, or `dip`).
#[derive(Clone, Debug, PartialEq)]
pub enum RawSchedule {
    Constant(f64),
    Shaped(RawShape),
}

/// The table form of a schedule; which keys may be combined is checked in
/// [`super::resolve`].
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShape {
    pub t_s: Option<Vec<f64>>,
    pub values: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "by_name")]
    pub interpolation: Option<Interpolation>,
    pub dip: Option<RawDip>,
}

/// `dip = { base, depth, start_s, down_s, hold_s, up_s }`.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDip {
    pub base: Option<f64>,
    pub depth: Option<f64>,
    pub start_s: Option<f64>,
    pub down_s: Option<f64>,
    pub hold_s: Option<f64>,
    pub up_s: Option<f64>,
}

impl<'de> Deserialize<'de> for RawSchedule {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawSchedule;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(
                    "a number (constant), a table { t_s = [...], values = [...], \
                     interpolation = \"linear\" | \"smooth\" } or { dip = { base, depth, \
                     start_s, down_s, hold_s, up_s } }",
                )
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<RawSchedule, E> {
                Ok(RawSchedule::Constant(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<RawSchedule, E> {
                Ok(RawSchedule::Constant(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<RawSchedule, E> {
                Ok(RawSchedule::Constant(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RawSchedule, A::Error> {
                RawShape::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(RawSchedule::Shaped)
            }
        }
        d.deserialize_any(V)
    }
}

/// `deserialize_with` of an optional [`Named`] choice. It is read the way
/// serde reads a derived enum of unit variants (`deserialize_enum`: a
/// string, or TOML's one-key table), so every mistake is reported as
/// before the choices were the core's enums; an unknown name is
/// [`de::Error::unknown_variant`] with the valid [`Named::NAMES`], which
/// the configuration's error handling turns into "unknown value …: must be
/// one of …" and "did you mean …?".
pub fn by_name<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Named,
{
    d.deserialize_enum(std::any::type_name::<T>(), T::NAMES, ByName(PhantomData))
        .map(Some)
}

/// The visitor of [`by_name`], and the seed of its variant's name.
struct ByName<T>(PhantomData<T>);

impl<'de, T: Named> Visitor<'de> for ByName<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let quoted: Vec<String> = T::NAMES.iter().map(|n| format!("\"{n}\"")).collect();
        write!(f, "one of {}", quoted.join(", "))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<T, E> {
        T::from_name(v).ok_or_else(|| E::unknown_variant(v, T::NAMES))
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<T, A::Error> {
        let (value, variant) = data.variant_seed(self)?;
        variant.unit_variant()?;
        Ok(value)
    }
}

impl<'de, T: Named> DeserializeSeed<'de> for ByName<T> {
    type Value = T;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
        d.deserialize_identifier(self)
    }
}
