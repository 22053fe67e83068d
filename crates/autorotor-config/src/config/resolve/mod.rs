//! From the file as written ([`RawConfig`]) to a [`Resolved`] configuration:
//! preset values and defaults filled in, every value range-checked, every
//! error naming its key, unit and valid range and pointing at its line.
//!
//! Precedence for each key: the file, then the preset, then the default.
//! One (private) submodule per part of the file: `rotor` (geometry, mass,
//! stops), `airfoil`, `environment` (atmosphere and model options),
//! `maneuver` (duration and schedules), `initial` (initial state and
//! numerics), `equilibria` (the steady analyses' rotor-speed range).
//!
//! The [`Purpose`] decides what is required: `maneuver.duration_s` only for a
//! simulation, the `[equilibria]` defaults (from the initial rotor speed)
//! only for the steady commands.

mod airfoil;
mod environment;
mod equilibria;
mod initial;
mod maneuver;
mod rotor;

use std::path::Path;

use autorotor_core::airfoil::ParametricAirfoil;
use autorotor_core::model::presets::{self, Preset};
use autorotor_core::model::units::{deg_to_rad, rad_to_deg};

use super::raw::RawConfig;
use super::resolved::{AircraftCfg, LimitsCfg, ParametricCfg, Resolved, RotorCfg, SafetyCfg};
use super::schema::{self, describe};
use super::Purpose;
use crate::error::ConfigError;
use crate::format::user_units;
use crate::source::{ConfigSource, Spot};

/// Highest tip speed |Ω|·R accepted at the start and tolerated during a run, m/s.
pub const TIP_SPEED_LIMIT_M_S: f64 = 1500.0;

/// Largest shaft-angle magnitude |α_s| accepted, degrees (docs/theory.md §3.5):
/// beyond it the flow through the disk is mostly axial, where the
/// forward-flight momentum relation of §6 does not hold.
pub const SHAFT_ANGLE_LIMIT_DEG: f64 = 45.0;

/// Highest airspeed accepted, m/s.
pub const AIRSPEED_LIMIT_M_S: f64 = 1000.0;

/// Largest advance ratio V/(|Ω|R) accepted at the initial (or an inverse
/// trim's target) rotor speed (docs/theory.md §3.5): hinged-blade flapping
/// loses its stability near μ ≈ 2.2, beyond which the blades diverge.
pub const ADVANCE_RATIO_LIMIT: f64 = 2.0;

/// Largest initial flap rate, in radians of flap per radian of azimuth:
/// |β̇0| ≤ this × max(|Ω0|, 1 rad/s) (docs/theory.md §3.5).
pub const FLAP_RATE_LIMIT_PER_RAD: f64 = 1.0;

/// The rotor-speed limits shared by the configuration and the command-line
/// options of the steady commands (one home for both).
pub mod limits {
    use super::{with_unit, TIP_SPEED_LIMIT_M_S};
    use crate::format::csv_num;
    use autorotor_core::model::units::rad_s_to_rpm;

    /// Highest rotor speed within the tip-speed limit, rpm.
    pub fn max_rotor_speed_rpm(radius_m: f64) -> f64 {
        rad_s_to_rpm(TIP_SPEED_LIMIT_M_S / radius_m)
    }

    /// Whether a rotor speed (rpm, any sign) is within the tip-speed limit.
    pub fn rotor_speed_ok(rpm: f64, radius_m: f64) -> bool {
        rpm.is_finite() && rpm.abs() <= max_rotor_speed_rpm(radius_m)
    }

    /// "tip speed ≤ 1500 m/s, i.e. ≤ 3133.043 rpm for R = 4.572 m".
    pub fn tip_speed_range(radius_m: f64) -> String {
        format!(
            "tip speed ≤ {} m/s, i.e. ≤ {} rpm for R = {}",
            TIP_SPEED_LIMIT_M_S,
            csv_num((max_rotor_speed_rpm(radius_m) * 1000.0).floor() / 1000.0),
            with_unit(radius_m, "m")
        )
    }
}

/// Default azimuth step, degrees, of a run whose inputs are prescribed (and
/// of the steady analyses): the cheapest step that keeps a manoeuvre's
/// minimum rpm within 0.01 rpm and its flap angles within 0.01° of the
/// converged reference (docs/theory.md §8.7).
const DEFAULT_STEP_DEG: f64 = 4.0;
/// Default azimuth step, degrees, when a pilot flies the load factor: the
/// sampled pilot acts once per step and converges only to first order in
/// Δψ, so it needs the finer step for the same accuracy (§8.7).
const DEFAULT_PILOT_STEP_DEG: f64 = 1.0;
/// Default azimuth spacing of the rows of history.csv, degrees: the default
/// `numerics.output_every_steps` is the whole number of steps nearest to
/// it (at least 1).
const DEFAULT_OUTPUT_SPACING_DEG: f64 = 5.0;
/// Default settling revolutions.
const DEFAULT_SETTLE_REVS: usize = 20;
/// Default tip-loss factor (the paper's B for all rotors).
const DEFAULT_TIP_LOSS: f64 = 0.97;

type Res<T> = Result<T, ConfigError>;

/// A preset's rotor in user units.
pub fn rotor_cfg_from_preset(p: &Preset) -> RotorCfg {
    RotorCfg::from_core(&p.rotor)
}

/// A parametric section in user units.
pub fn parametric_cfg(p: &ParametricAirfoil) -> ParametricCfg {
    ParametricCfg {
        lift_slope_per_rad: p.lift_slope_per_rad,
        stall_deg: user_units(p.stall_rad, rad_to_deg, deg_to_rad),
        cd0: p.cd0,
        cd1_per_rad: p.cd1_per_rad,
        cd2_per_rad2: p.cd2_per_rad2,
        cd90: p.cd90,
    }
}

/// A number with its unit, for messages.
pub fn with_unit(v: f64, unit: &str) -> String {
    let s = crate::format::terse(v);
    match unit {
        "" => s,
        "deg" => format!("{s}°"),
        u => format!("{s} {u}"),
    }
}

fn unit_of(path: &str) -> &'static str {
    schema::info(path).map_or("", |i| i.unit)
}

/// Resolution context.
struct Resolver<'a> {
    src: &'a ConfigSource,
    raw: &'a RawConfig,
    preset: Option<Preset>,
    preset_rotor: Option<RotorCfg>,
    base_dir: &'a Path,
    purpose: Purpose,
}

/// Resolve a parsed configuration for `purpose`. Relative airfoil paths are
/// taken from `base_dir` (the config file's directory).
pub fn resolve(
    src: &ConfigSource,
    raw: &RawConfig,
    base_dir: &Path,
    purpose: Purpose,
) -> Res<Resolved> {
    let mut r = Resolver {
        src,
        raw,
        preset: None,
        preset_rotor: None,
        base_dir,
        purpose,
    };
    r.preset = r.preset()?;
    r.preset_rotor = r.preset.as_ref().map(rotor_cfg_from_preset);
    let mut rotor = r.rotor()?;
    let airfoil = r.airfoil()?;
    let atmosphere = r.atmosphere()?;
    let model = r.model()?;
    let maneuver = r.maneuver()?;
    let initial = r.initial(&rotor)?;
    r.initial_advance_ratio(&rotor, &maneuver, &initial)?;
    let numerics = r.numerics(&maneuver, &initial)?;
    rotor.stops = r.stops(&rotor, &initial, &numerics)?;
    rotor.teeter = r.teeter(&rotor, &initial, &numerics)?;
    let equilibria = r.equilibria(&rotor, &initial)?;
    let aircraft = r.aircraft()?;
    let limits = r.limits(&rotor)?;
    let safety = r.safety()?;
    Ok(Resolved {
        preset: r.preset.as_ref().map(|p| p.name.to_string()),
        rotor,
        airfoil,
        atmosphere,
        model,
        numerics,
        initial,
        maneuver,
        equilibria,
        aircraft,
        limits,
        safety,
    })
}

/// Largest aircraft mass accepted, kg (a heavy transport helicopter is
/// about 5·10⁴ kg; anything above is a typing error).
pub const AIRCRAFT_MASS_LIMIT_KG: f64 = 1e5;

impl Resolver<'_> {
    /// `[aircraft]`: present only when the file gives a key of it.
    fn aircraft(&self) -> Res<Option<AircraftCfg>> {
        let Some(mass_kg) = self.raw.aircraft.mass_kg else {
            return Ok(None);
        };
        self.check(
            "aircraft.mass_kg",
            mass_kg,
            mass_kg > 0.0 && mass_kg <= AIRCRAFT_MASS_LIMIT_KG,
            &format!("> 0 kg and ≤ {AIRCRAFT_MASS_LIMIT_KG} kg"),
        )?;
        Ok(Some(AircraftCfg { mass_kg }))
    }

    /// `[limits]`: each given limit checked; the minimum below the maximum.
    fn limits(&self, rotor: &RotorCfg) -> Res<LimitsCfg> {
        let l = &self.raw.limits;
        for (key, v) in [
            ("limits.min_rotor_speed_rpm", l.min_rotor_speed_rpm),
            ("limits.max_rotor_speed_rpm", l.max_rotor_speed_rpm),
        ] {
            if let Some(v) = v {
                self.check(
                    key,
                    v,
                    v > 0.0 && limits::rotor_speed_ok(v, rotor.radius_m),
                    &format!("> 0 rpm, with {}", limits::tip_speed_range(rotor.radius_m)),
                )?;
            }
        }
        if let (Some(lo), Some(hi)) = (l.min_rotor_speed_rpm, l.max_rotor_speed_rpm) {
            self.check_rel(
                "limits.min_rotor_speed_rpm",
                &["limits.max_rotor_speed_rpm"],
                lo,
                lo < hi,
                &format!("< limits.max_rotor_speed_rpm = {hi} rpm"),
            )?;
        }
        if let Some(c) = l.clearance_flap_deg {
            self.check(
                "limits.clearance_flap_deg",
                c,
                c > -90.0 && c < 90.0,
                "> −90° and < 90°",
            )?;
        }
        Ok(LimitsCfg {
            min_rotor_speed_rpm: l.min_rotor_speed_rpm,
            max_rotor_speed_rpm: l.max_rotor_speed_rpm,
            clearance_flap_deg: l.clearance_flap_deg,
        })
    }

    /// `[safety]`: the verdict's thresholds, defaults where absent.
    fn safety(&self) -> Res<SafetyCfg> {
        let s = &self.raw.safety;
        let d = SafetyCfg::default();
        let fraction = s
            .marginal_rotor_speed_fraction
            .unwrap_or(d.marginal_rotor_speed_fraction);
        self.check(
            "safety.marginal_rotor_speed_fraction",
            fraction,
            (0.0..=0.5).contains(&fraction),
            "≥ 0 and ≤ 0.5",
        )?;
        let flap = s
            .marginal_flap_margin_deg
            .unwrap_or(d.marginal_flap_margin_deg);
        self.check(
            "safety.marginal_flap_margin_deg",
            flap,
            (0.0..=30.0).contains(&flap),
            "≥ 0° and ≤ 30°",
        )?;
        let recovery = s.recovery_fraction.unwrap_or(d.recovery_fraction);
        self.check(
            "safety.recovery_fraction",
            recovery,
            recovery > 0.0 && recovery <= 1.0,
            "> 0 and ≤ 1",
        )?;
        Ok(SafetyCfg {
            marginal_rotor_speed_fraction: fraction,
            marginal_flap_margin_deg: flap,
            recovery_fraction: recovery,
        })
    }
}

impl Resolver<'_> {
    // ---- locating and reporting ----------------------------------------

    /// Where to point for `path`: its value (or its override); else the
    /// first `related` key the file or an override sets; else the `preset`
    /// line; else the enclosing table header; else the start of the file.
    fn locate(&self, path: &str, related: &[&str]) -> Option<Spot> {
        if let Some(s) = self.src.spot(path) {
            return Some(s);
        }
        for p in related {
            if let Some(s) = self.src.spot(p) {
                return Some(s);
            }
        }
        if self.preset.is_some() {
            if let Some(s) = self.src.spot("preset") {
                return Some(s);
            }
        }
        let mut parent = path;
        while let Some((head, _)) = parent.rsplit_once('.') {
            if let Some(s) = self.src.header_span(head) {
                return Some(Spot::File(s));
            }
            parent = head;
        }
        Some(Spot::START)
    }

    /// Where the value of `path` came from, for messages.
    fn origin(&self, path: &str) -> &'static str {
        if self.src.has(path) {
            ""
        } else if self.preset.is_some() {
            " (the preset's or default value)"
        } else {
            " (the default value)"
        }
    }

    /// A cross-key error names the key the user wrote: `path` if the file
    /// sets it, else the first of `related` that it sets (so `cd0 = 0` is
    /// blamed on cd0, not on the preset's cd1_per_rad).
    fn invalid(&self, path: &str, related: &[&str], what: String, label: String) -> ConfigError {
        let named = if self.src.spot(path).is_some() {
            path
        } else {
            related
                .iter()
                .copied()
                .find(|p| self.src.spot(p).is_some())
                .unwrap_or(path)
        };
        let mut err = ConfigError::at(self.src, self.locate(path, related), named, what, label)
            .with_help(describe(named));
        if named != path {
            err = err.add_help(format!("together with {}", describe(path)));
        }
        err
    }

    /// `path = value` is outside `range` (which includes the unit).
    fn out_of_range(&self, path: &str, related: &[&str], v: f64, range: &str) -> ConfigError {
        // A value the file does not set is named: the message may be
        // located at (and named after) a related key the user did write.
        let named = if self.src.has(path) {
            String::new()
        } else {
            format!("{path} = ")
        };
        let what = format!(
            "{named}{}{} is out of range: must be {range}",
            with_unit(v, unit_of(path)),
            self.origin(path)
        );
        self.invalid(path, related, what, format!("must be {range}"))
    }

    fn check(&self, path: &str, v: f64, ok: bool, range: &str) -> Res<()> {
        self.check_rel(path, &[], v, ok, range)
    }

    fn check_rel(&self, path: &str, related: &[&str], v: f64, ok: bool, range: &str) -> Res<()> {
        if ok && v.is_finite() {
            Ok(())
        } else {
            Err(self.out_of_range(path, related, v, range))
        }
    }

    /// A required key is absent.
    fn missing(&self, path: &str, why: &str) -> ConfigError {
        let (table, key) = path.rsplit_once('.').unwrap_or(("", path));
        let spot = self.locate_table(table);
        let label = match self.src.table_spot(table) {
            Some(Spot::File(_)) => format!("add `{key} = …` to this table"),
            Some(Spot::Override(_)) => format!("add `{path} = …`"),
            None if table.is_empty() => format!("add `{key} = …`"),
            None => format!("add a [{table}] table with `{key} = …`"),
        };
        ConfigError::at(self.src, spot, path, format!("missing key: {why}"), label)
            .with_help(describe(path))
    }

    /// The table `table` (its header, or the override that sets a key in
    /// it), else the nearest table above it, else the start of the file.
    fn locate_table(&self, table: &str) -> Option<Spot> {
        let mut t = table;
        loop {
            if t.is_empty() {
                return Some(Spot::START);
            }
            if let Some(s) = self.src.table_spot(t) {
                return Some(s);
            }
            t = t.rsplit_once('.').map_or("", |(h, _)| h);
        }
    }

    fn integer(&self, path: &str, v: i64, lo: i64, hi: i64) -> Res<usize> {
        if (lo..=hi).contains(&v) {
            Ok(usize::try_from(v).unwrap_or(0))
        } else {
            let range = format!("an integer {lo} to {hi}");
            Err(self.invalid(
                path,
                &[],
                format!("{v}{} is out of range: must be {range}", self.origin(path)),
                format!("must be {range}"),
            ))
        }
    }

    fn preset(&self) -> Res<Option<Preset>> {
        let Some(name) = &self.raw.preset else {
            return Ok(None);
        };
        if let Some(p) = presets::find(name) {
            return Ok(Some(p));
        }
        let names = presets::names();
        let mut err = self.invalid(
            "preset",
            &[],
            format!("unknown preset \"{name}\""),
            "no such preset".into(),
        );
        err = err.with_help(format!(
            "the presets are: {} (`autorotor presets` lists them)",
            names.join(", ")
        ));
        if let Some(s) = schema::closest(name, names.iter().copied()) {
            err = err.add_help(format!("did you mean \"{s}\"?"));
        }
        Err(err)
    }
}
