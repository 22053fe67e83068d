//! `[initial]` state and `[numerics]`.

use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm, rpm_to_rad_s};
use autorotor_core::rotor_system::RotorModel;
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::{SettleKind, SimulationSpec};

use crate::config::raw::PerBlade;
use crate::config::resolved::{InitialCfg, ManeuverCfg, NumericsCfg, RotorCfg, RotorSpeedCfg};
use crate::config::schema::describe;
use crate::format::{csv_num, significant, user_units};

use super::{
    with_unit, Res, Resolver, ADVANCE_RATIO_LIMIT, DEFAULT_OUTPUT_SPACING_DEG,
    DEFAULT_PILOT_STEP_DEG, DEFAULT_SETTLE_REVS, DEFAULT_STEP_DEG, FLAP_RATE_LIMIT_PER_RAD,
    TIP_SPEED_LIMIT_M_S,
};

/// The highest value a schedule takes (tables interpolate monotonically
/// between their knots).
fn schedule_max(s: &Schedule) -> f64 {
    match s {
        Schedule::Constant(v) => *v,
        Schedule::Table { values, .. } => values.iter().copied().fold(f64::MIN, f64::max),
        Schedule::Dip(Dip { base, depth, .. }) => base.max(base - depth),
    }
}

impl Resolver<'_> {
    pub(super) fn initial(&self, rotor: &RotorCfg) -> Res<InitialCfg> {
        let i = &self.raw.initial;
        let rotor_speed = match (i.rotor_speed_rpm, i.rotor_speed_rad_s) {
            (Some(v), None) => RotorSpeedCfg::Rpm(v),
            (None, Some(v)) => RotorSpeedCfg::RadS(v),
            (None, None) => {
                return Err(self
                    .missing(
                        "initial.rotor_speed_rpm",
                        "the initial rotor speed must be given (initial.rotor_speed_rpm or \
                         initial.rotor_speed_rad_s)",
                    )
                    .add_help(describe("initial.rotor_speed_rad_s")))
            }
            (Some(_), Some(_)) => {
                return Err(self.invalid(
                    "initial.rotor_speed_rad_s",
                    &[],
                    "give exactly one of initial.rotor_speed_rpm and initial.rotor_speed_rad_s"
                        .into(),
                    "the rotor speed is already given in rpm".into(),
                ))
            }
        };
        let (speed_key, speed, unit) = match rotor_speed {
            RotorSpeedCfg::Rpm(v) => ("initial.rotor_speed_rpm", v, "rpm"),
            RotorSpeedCfg::RadS(v) => ("initial.rotor_speed_rad_s", v, "rad/s"),
        };
        let omega = rotor_speed.rad_s();
        let limit = TIP_SPEED_LIMIT_M_S / rotor.radius_m;
        let limit_user = match rotor_speed {
            RotorSpeedCfg::Rpm(_) => rad_s_to_rpm(limit),
            RotorSpeedCfg::RadS(_) => limit,
        };
        self.check_rel(
            speed_key,
            &["rotor.radius_m"],
            speed,
            omega.abs() * rotor.radius_m <= TIP_SPEED_LIMIT_M_S,
            &format!(
                "finite with tip speed |Ω0|·R ≤ {} m/s, i.e. |Ω0| ≤ {} {unit} for R = {}",
                TIP_SPEED_LIMIT_M_S,
                csv_num((limit_user * 1000.0).floor() / 1000.0),
                with_unit(rotor.radius_m, "m")
            ),
        )?;
        let azimuth_deg = i.azimuth_deg.unwrap_or(0.0);
        self.check(
            "initial.azimuth_deg",
            azimuth_deg,
            (-360.0..=360.0).contains(&azimuth_deg),
            "from −360° to 360°",
        )?;
        let flap_deg = i.flap_deg.clone().unwrap_or(PerBlade::All(0.0));
        self.per_blade(
            "initial.flap_deg",
            &flap_deg,
            rotor.blades,
            &|v| v > -90.0 && v < 90.0,
            "> −90° and < 90°",
        )?;
        let flap_rate_deg_s = i.flap_rate_deg_s.clone().unwrap_or(PerBlade::All(0.0));
        // At most one radian of flap per radian of azimuth (docs/theory.md
        // §3.5): from β = 0 at that rate a blade in vacuum just reaches 90°.
        let max_rate_deg_s = (FLAP_RATE_LIMIT_PER_RAD * omega.abs().max(1.0)).to_degrees();
        self.per_blade(
            "initial.flap_rate_deg_s",
            &flap_rate_deg_s,
            rotor.blades,
            &|v| v.abs() <= max_rate_deg_s,
            &format!(
                "finite with |β̇0| ≤ {} rad of flap per rad of azimuth × max(|Ω0|, 1 rad/s), \
                 i.e. |β̇0| ≤ {} deg/s for {speed_key} = {}",
                FLAP_RATE_LIMIT_PER_RAD,
                significant(max_rate_deg_s, 5),
                with_unit(speed, unit)
            ),
        )?;
        if let Some(v) = i.induced_velocity_m_s {
            self.check(
                "initial.induced_velocity_m_s",
                v,
                v.abs() <= 1000.0,
                "finite with |v_i| ≤ 1000 m/s",
            )?;
        }
        Ok(InitialCfg {
            rotor_speed,
            azimuth_deg,
            flap_deg,
            flap_rate_deg_s,
            induced_velocity_m_s: i.induced_velocity_m_s,
        })
    }

    /// The advance ratio V/(|Ω0|R) at the initial rotor speed, with the
    /// highest airspeed of the schedule, must be ≤ [`ADVANCE_RATIO_LIMIT`]
    /// (docs/theory.md §3.5). A stopped start (Ω0 = 0) is exempt: its run
    /// leaves the domain, if it does, by the blade-fold stop.
    pub(super) fn initial_advance_ratio(
        &self,
        rotor: &RotorCfg,
        maneuver: &ManeuverCfg,
        initial: &InitialCfg,
    ) -> Res<()> {
        let omega = initial.rotor_speed.rad_s().abs();
        if omega == 0.0 {
            return Ok(());
        }
        let v_max = schedule_max(&maneuver.airspeed_m_s);
        let limit_m_s = ADVANCE_RATIO_LIMIT * omega * rotor.radius_m;
        let (speed_key, speed, unit) = match initial.rotor_speed {
            RotorSpeedCfg::Rpm(v) => ("initial.rotor_speed_rpm", v, "rpm"),
            RotorSpeedCfg::RadS(v) => ("initial.rotor_speed_rad_s", v, "rad/s"),
        };
        self.check_rel(
            "maneuver.airspeed_m_s",
            &[speed_key, "rotor.radius_m"],
            v_max,
            v_max <= limit_m_s,
            &format!(
                "≤ {} (advance ratio V/(|Ω0|·R) ≤ {} at {speed_key} = {}, R = {}; \
                 the highest airspeed of the schedule counts)",
                with_unit(limit_m_s, "m/s"),
                ADVANCE_RATIO_LIMIT,
                with_unit(speed, unit),
                with_unit(rotor.radius_m, "m")
            ),
        )
    }

    fn per_blade(
        &self,
        path: &str,
        v: &PerBlade,
        blades: usize,
        ok: &dyn Fn(f64) -> bool,
        range: &str,
    ) -> Res<()> {
        match v {
            PerBlade::All(x) => self.check(path, *x, ok(*x), range),
            PerBlade::Each(xs) => {
                if xs.len() != blades {
                    return Err(self.invalid(
                        path,
                        &[],
                        format!(
                            "has {} values for {blades} blades: give one number for all blades \
                             or exactly one per blade (rotor.blades = {blades})",
                            xs.len()
                        ),
                        format!("needs {blades} values"),
                    ));
                }
                for (i, x) in xs.iter().enumerate() {
                    self.check(&format!("{path}[{i}]"), *x, ok(*x), range)?;
                }
                Ok(())
            }
        }
    }

    pub(super) fn numerics(
        &self,
        maneuver: &ManeuverCfg,
        initial: &InitialCfg,
    ) -> Res<NumericsCfg> {
        let n = &self.raw.numerics;
        let default_step_deg = match maneuver.pilot {
            Some(_) => DEFAULT_PILOT_STEP_DEG,
            None => DEFAULT_STEP_DEG,
        };
        let step_deg = n.step_deg.unwrap_or(default_step_deg);
        self.check(
            "numerics.step_deg",
            step_deg,
            (0.001..=10.0).contains(&step_deg),
            "≥ 0.001° and ≤ 10°",
        )?;
        let omega0 = initial.rotor_speed.rad_s();
        let spec = SimulationSpec::for_rotor_speed(maneuver.duration_s.unwrap_or(0.0), omega0);
        let min_rotor_speed_rpm = n
            .min_rotor_speed_rpm
            .unwrap_or_else(|| user_units(spec.min_rotor_speed_rad_s, rad_s_to_rpm, rpm_to_rad_s));
        self.check(
            "numerics.min_rotor_speed_rpm",
            min_rotor_speed_rpm,
            min_rotor_speed_rpm > 0.0,
            "> 0 rpm",
        )?;
        let max_step_s = n
            .max_step_s
            .unwrap_or_else(|| deg_to_rad(step_deg) / rpm_to_rad_s(min_rotor_speed_rpm));
        self.check("numerics.max_step_s", max_step_s, max_step_s > 0.0, "> 0 s")?;
        let lift_points = match n.lift_points {
            Some(v) => self.integer("numerics.lift_points", v, 2, 200)?,
            None => RotorModel::DEFAULT_LIFT_POINTS,
        };
        let tip_points = match n.tip_points {
            Some(v) => self.integer("numerics.tip_points", v, 0, 50)?,
            None => RotorModel::DEFAULT_TIP_POINTS,
        };
        let output_every_steps = match n.output_every_steps {
            Some(v) => self.integer("numerics.output_every_steps", v, 1, 1_000_000)?,
            // Rows every DEFAULT_OUTPUT_SPACING_DEG of azimuth, whatever the step.
            None => ((DEFAULT_OUTPUT_SPACING_DEG / step_deg).round() as usize).max(1),
        };
        let settle_revs = match n.settle_revs {
            Some(v) => self.integer("numerics.settle_revs", v, 0, 10_000)?,
            None => DEFAULT_SETTLE_REVS,
        };
        // Revolutions where the file counts them, else the periodic state.
        let settle = n.settle.unwrap_or(if n.settle_revs.is_some() {
            SettleKind::Revolutions
        } else {
            SettleKind::Periodic
        });
        if settle_revs > 0 && omega0 == 0.0 {
            return Err(self
                .invalid(
                    "numerics.settle_revs",
                    &["initial.rotor_speed_rpm", "initial.rotor_speed_rad_s"],
                    format!(
                        "settling turns the rotor {settle_revs} revolutions at the initial rotor \
                         speed, which is 0"
                    ),
                    "needs a turning rotor".into(),
                )
                .add_help("set numerics.settle_revs = 0 to start a stopped rotor"));
        }
        Ok(NumericsCfg {
            step_deg,
            min_rotor_speed_rpm,
            max_step_s,
            lift_points,
            tip_points,
            output_every_steps,
            settle,
            settle_revs,
        })
    }
}
