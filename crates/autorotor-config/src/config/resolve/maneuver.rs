//! `[maneuver]`: duration and the four input schedules.

use autorotor_core::model::units::{deg_to_rad, rad_to_deg};
use autorotor_core::schedule::{Dip, Interpolation, Schedule, ScheduleError};

use crate::config::raw::{RawSchedule, RawShape};
use crate::config::resolved::{ManeuverCfg, PilotCfg};
use crate::config::schema;
use crate::config::Purpose;
use crate::error::ConfigError;
use crate::format::user_units;

use super::{unit_of, with_unit, Res, Resolver, AIRSPEED_LIMIT_M_S, SHAFT_ANGLE_LIMIT_DEG};

/// Largest |load factor| a pilot may be asked for (a gyroplane's structure
/// is designed for about +3.5/−1 g).
pub const LOAD_FACTOR_LIMIT: f64 = 5.0;

impl Resolver<'_> {
    pub(super) fn maneuver(&self) -> Res<ManeuverCfg> {
        let m = &self.raw.maneuver;
        let duration_s = match (m.duration_s, self.purpose) {
            (None, Purpose::Simulate) => {
                return Err(self.missing(
                    "maneuver.duration_s",
                    "the simulated time must be given (`autorotor simulate` needs it)",
                ))
            }
            (d, _) => d,
        };
        if let Some(d) = duration_s {
            self.check(
                "maneuver.duration_s",
                d,
                d > 0.0 && d <= 1e5,
                "> 0 and ≤ 100000 s",
            )?;
        }
        let angle_ok = |v: f64| v > -90.0 && v < 90.0;
        let shaft = m.shaft_angle_deg.as_ref().ok_or_else(|| {
            self.missing("maneuver.shaft_angle_deg", "the shaft angle must be given")
        })?;
        // |α_s| ≤ 45°: beyond it the flow through the disk is mostly axial
        // (docs/theory.md §3.5).
        let shaft_angle_deg = self.schedule(
            "maneuver.shaft_angle_deg",
            shaft,
            &|v| v.abs() <= SHAFT_ANGLE_LIMIT_DEG,
            &format!("≥ −{SHAFT_ANGLE_LIMIT_DEG}° and ≤ {SHAFT_ANGLE_LIMIT_DEG}°"),
        )?;
        let airspeed = m
            .airspeed_m_s
            .as_ref()
            .ok_or_else(|| self.missing("maneuver.airspeed_m_s", "the airspeed must be given"))?;
        let airspeed_m_s = self.schedule(
            "maneuver.airspeed_m_s",
            airspeed,
            &|v| (0.0..=AIRSPEED_LIMIT_M_S).contains(&v),
            &format!("≥ 0 and ≤ {AIRSPEED_LIMIT_M_S} m/s"),
        )?;
        let collective_deg = match (&m.collective_deg, &self.preset) {
            (Some(s), _) => {
                self.schedule("maneuver.collective_deg", s, &angle_ok, "> −90° and < 90°")?
            }
            (None, Some(p)) => {
                Schedule::Constant(user_units(p.collective_rad, rad_to_deg, deg_to_rad))
            }
            (None, None) => {
                return Err(self.missing(
                    "maneuver.collective_deg",
                    "required when no preset is given",
                ))
            }
        };
        let external_torque_nm = match &m.external_torque_nm {
            Some(s) => self.schedule(
                "maneuver.external_torque_nm",
                s,
                &|v| v.abs() <= 1e9,
                "finite with |Q_ext| ≤ 1e9 N·m",
            )?,
            None => Schedule::Constant(0.0),
        };
        let (load_factor, pilot) = self.pilot(&shaft_angle_deg, &airspeed_m_s)?;
        Ok(ManeuverCfg {
            duration_s,
            shaft_angle_deg,
            airspeed_m_s,
            collective_deg,
            external_torque_nm,
            load_factor,
            pilot,
        })
    }

    /// `maneuver.load_factor` and `[pilot]` (docs/theory.md §20): a pilot
    /// flies the shaft angle from its value at t = 0 (a number), and with
    /// `pilot.flight_path` the airspeed from its value at t = 0 (a number).
    fn pilot(
        &self,
        shaft_angle_deg: &Schedule,
        airspeed_m_s: &Schedule,
    ) -> Res<(Option<Schedule>, Option<PilotCfg>)> {
        let raw = &self.raw.pilot;
        let Some(n) = &self.raw.maneuver.load_factor else {
            // Any [pilot] key the file gives, found by the key registry.
            if let Some(path) = schema::KEYS
                .iter()
                .map(|k| k.path)
                .find(|p| p.starts_with("pilot.") && schema::given(self.raw, p))
            {
                return Err(self.invalid(
                    path,
                    &[],
                    format!("`{path}` is given but there is no pilot: `[pilot]` flies `maneuver.load_factor`, which is not given"),
                    "give maneuver.load_factor, or remove [pilot]".into(),
                ));
            }
            return Ok((None, None));
        };
        let load_factor = self.schedule(
            "maneuver.load_factor",
            n,
            &|v| (-LOAD_FACTOR_LIMIT..=LOAD_FACTOR_LIMIT).contains(&v),
            &format!("≥ −{LOAD_FACTOR_LIMIT} and ≤ {LOAD_FACTOR_LIMIT}"),
        )?;
        if self.raw.aircraft.mass_kg.is_none() {
            return Err(self.missing(
                "aircraft.mass_kg",
                "a pilot flying maneuver.load_factor needs the aircraft's mass (the load factor is the rotor lift over its weight)",
            ));
        }
        if !matches!(shaft_angle_deg, Schedule::Constant(_)) {
            return Err(self.invalid(
                "maneuver.shaft_angle_deg",
                &["maneuver.load_factor"],
                "with maneuver.load_factor the pilot flies the shaft angle: give only its value at t = 0, a number".into(),
                "a number: the shaft angle the pilot starts from".into(),
            ));
        }
        let d = PilotCfg::default();
        let flight_path = raw.flight_path.unwrap_or(d.flight_path);
        if flight_path && !matches!(airspeed_m_s, Schedule::Constant(_)) {
            return Err(self.invalid(
                "maneuver.airspeed_m_s",
                &["pilot.flight_path"],
                "with pilot.flight_path = true the airspeed follows the flight path: give only its value at t = 0, a number".into(),
                "a number: the airspeed at t = 0".into(),
            ));
        }
        let value =
            |key: &str, v: Option<f64>, default: f64, ok: &dyn Fn(f64) -> bool, range: &str| {
                let v = v.unwrap_or(default);
                self.check(&format!("pilot.{key}"), v, ok(v), range)
                    .map(|()| v)
            };
        let gain_deg = value(
            "gain_deg",
            raw.gain_deg,
            d.gain_deg,
            &|v| (0.0..=1000.0).contains(&v),
            "≥ 0° and ≤ 1000° per unit load factor",
        )?;
        let integral_deg_s = value(
            "integral_deg_s",
            raw.integral_deg_s,
            d.integral_deg_s,
            &|v| (0.0..=1e4).contains(&v),
            "≥ 0 and ≤ 10000 °/s per unit load factor",
        )?;
        let response_hz = value(
            "response_hz",
            raw.response_hz,
            d.response_hz,
            &|v| v > 0.0 && v <= 20.0,
            "> 0 and ≤ 20 Hz",
        )?;
        let damping_ratio = value(
            "damping_ratio",
            raw.damping_ratio,
            d.damping_ratio,
            &|v| v > 0.0 && v <= 5.0,
            "> 0 and ≤ 5",
        )?;
        let feel_lag_s = value(
            "feel_lag_s",
            raw.feel_lag_s,
            d.feel_lag_s,
            &|v| v > 0.0 && v <= 10.0,
            "> 0 and ≤ 10 s",
        )?;
        let lim = SHAFT_ANGLE_LIMIT_DEG;
        let min_shaft_angle_deg = value(
            "min_shaft_angle_deg",
            raw.min_shaft_angle_deg,
            d.min_shaft_angle_deg,
            &|v| v.abs() <= lim,
            &format!("≥ −{lim}° and ≤ {lim}°"),
        )?;
        let max_shaft_angle_deg = value(
            "max_shaft_angle_deg",
            raw.max_shaft_angle_deg,
            d.max_shaft_angle_deg,
            &|v| v.abs() <= lim,
            &format!("≥ −{lim}° and ≤ {lim}°"),
        )?;
        let start = shaft_angle_deg.sample(0.0).value;
        self.check_rel(
            "pilot.min_shaft_angle_deg",
            &["pilot.max_shaft_angle_deg", "maneuver.shaft_angle_deg"],
            min_shaft_angle_deg,
            min_shaft_angle_deg <= start && start <= max_shaft_angle_deg,
            &format!("≤ maneuver.shaft_angle_deg = {start}° ≤ pilot.max_shaft_angle_deg = {max_shaft_angle_deg}°"),
        )?;
        Ok((
            Some(load_factor),
            Some(PilotCfg {
                gain_deg,
                integral_deg_s,
                response_hz,
                damping_ratio,
                feel_lag_s,
                min_shaft_angle_deg,
                max_shaft_angle_deg,
                flight_path,
            }),
        ))
    }

    /// A schedule, validated by [`autorotor_core::schedule::Schedule::validate`]
    /// and value-checked with `ok` (`range` describes it, with the unit).
    fn schedule(
        &self,
        path: &str,
        raw: &RawSchedule,
        ok: &dyn Fn(f64) -> bool,
        range: &str,
    ) -> Res<Schedule> {
        let cfg = match raw {
            RawSchedule::Constant(v) => {
                self.check(path, *v, ok(*v), range)?;
                return Ok(Schedule::Constant(*v));
            }
            RawSchedule::Shaped(shape) => self.shape(path, shape)?,
        };
        if let Err(e) = cfg.validate() {
            return Err(self.schedule_error(path, &cfg, &e));
        }
        match &cfg {
            Schedule::Table { values, .. } => {
                for (i, v) in values.iter().enumerate() {
                    self.check(&format!("{path}.values[{i}]"), *v, ok(*v), range)?;
                }
            }
            Schedule::Dip(Dip { base, depth, .. }) => {
                self.check(&format!("{path}.dip.base"), *base, ok(*base), range)?;
                let bottom = base - depth;
                if !(ok(bottom) && bottom.is_finite()) {
                    let key = format!("{path}.dip.depth");
                    return Err(self.invalid(
                        &key,
                        &[],
                        format!(
                            "the bottom of the dip, base − depth = {}, is out of range: must be {range}",
                            with_unit(bottom, unit_of(path))
                        ),
                        format!("base − depth must be {range}"),
                    ));
                }
            }
            Schedule::Constant(_) => {}
        }
        Ok(cfg)
    }

    fn shape(&self, path: &str, s: &RawShape) -> Res<Schedule> {
        if let Some(dip) = &s.dip {
            for (key, given) in [
                ("t_s", s.t_s.is_some()),
                ("values", s.values.is_some()),
                ("interpolation", s.interpolation.is_some()),
            ] {
                if given {
                    return Err(self.invalid(
                        &format!("{path}.{key}"),
                        &[],
                        "cannot be combined with dip: a schedule is either a table \
                         (t_s, values, interpolation) or a dip"
                            .into(),
                        "remove this, or the dip".into(),
                    ));
                }
            }
            let need = |key: &str, v: Option<f64>| {
                v.ok_or_else(|| self.missing(&format!("{path}.dip.{key}"), "required in a dip"))
            };
            return Ok(Schedule::Dip(Dip {
                base: need("base", dip.base)?,
                depth: need("depth", dip.depth)?,
                start_s: dip.start_s.unwrap_or(0.0),
                down_s: need("down_s", dip.down_s)?,
                hold_s: dip.hold_s.unwrap_or(0.0),
                up_s: need("up_s", dip.up_s)?,
            }));
        }
        let why = "a schedule table needs t_s and values (or a dip)";
        let t_s = s
            .t_s
            .clone()
            .ok_or_else(|| self.missing(&format!("{path}.t_s"), why))?;
        let values = s
            .values
            .clone()
            .ok_or_else(|| self.missing(&format!("{path}.values"), why))?;
        Ok(Schedule::Table {
            t_s,
            values,
            interpolation: s.interpolation.unwrap_or(Interpolation::Linear),
        })
    }

    fn schedule_error(&self, path: &str, cfg: &Schedule, e: &ScheduleError) -> ConfigError {
        let first_bad = |xs: &[f64], name: &str| {
            xs.iter()
                .position(|v| !v.is_finite())
                .map(|i| format!("{path}.{name}[{i}]"))
        };
        let key = match (e, cfg) {
            (ScheduleError::Empty, _) => format!("{path}.t_s"),
            (ScheduleError::LengthMismatch(..), _) => format!("{path}.values"),
            (ScheduleError::NotIncreasing { index, .. }, _) => format!("{path}.t_s[{index}]"),
            (ScheduleError::NotFinite, Schedule::Table { t_s, values, .. }) => {
                first_bad(t_s, "t_s")
                    .or_else(|| first_bad(values, "values"))
                    .unwrap_or_else(|| path.to_string())
            }
            (ScheduleError::NotFinite | ScheduleError::BadDuration, Schedule::Dip(dip)) => {
                let fields = dip.fields();
                fields
                    .iter()
                    .find(|(_, v, dur)| !v.is_finite() || (*dur && *v < 0.0))
                    .map_or_else(
                        || format!("{path}.dip.down_s"),
                        |(n, _, _)| format!("{path}.dip.{n}"),
                    )
            }
            _ => path.to_string(),
        };
        self.invalid(
            &key,
            &[path],
            format!("invalid schedule: {e}"),
            e.to_string(),
        )
    }
}
