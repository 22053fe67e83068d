//! A pilot who flies a load factor (docs/theory.md §20): the shaft angle
//! is not prescribed but moved by a PI loop on the load factor the pilot
//! feels, through the airframe's pitch response; optionally the airspeed
//! and the flight path follow from the point-mass equations of the
//! aircraft, so that a pushover speeds the aircraft up in the dive and a
//! pull-up slows it.
//!
//! The pilot acts once per time step, between steps (a sampled
//! controller): within a step the shaft angle is the quadratic
//! $\alpha_s(t) = \alpha_k + q_k\tau + \tfrac12\dot q_k\tau^2$, so the rotor
//! sees a shaft angle and a pitch rate continuous across steps and a pitch
//! acceleration constant within each. [`LoadFactorPilot`] is the
//! [`InputSource`]; [`PilotFeedback`] is the [`Recorder`] that gives it each
//! step's loads.

use std::sync::{Mutex, MutexGuard};

use crate::model::units::G0_M_S2;
use crate::rotor_system::coefficients::wind_axes;
use crate::rotor_system::{InputSource, Inputs, Maneuver};
use crate::schedule::Schedule;
use crate::simulate::{Record, Recorder};

/// How the pilot flies (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PilotGains {
    /// Shaft-angle command per unit load-factor error, rad.
    pub proportional_rad: f64,
    /// Shaft-angle command rate per unit load-factor error, rad/s.
    pub integral_rad_s: f64,
    /// Natural frequency of the shaft's (airframe's) pitch response to the
    /// command, rad/s.
    pub response_rad_s: f64,
    /// Damping ratio of that response.
    pub damping_ratio: f64,
    /// Time constant of the load factor the pilot feels (a first-order lag
    /// that filters the b/rev ripple of the rotor's lift), s.
    pub feel_lag_s: f64,
    /// The stick's range: the shaft-angle command is kept within it, rad.
    pub shaft_angle_range_rad: (f64, f64),
}

/// The aircraft's flight path from the point-mass equations (docs/theory.md
/// §20.2): the path angle γ and the airspeed V driven by the rotor's lift
/// and drag and a propeller thrust held at its value of the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightPathState {
    /// Airspeed V, m/s.
    pub airspeed_m_s: f64,
    /// Flight-path angle γ (climb positive), rad.
    pub path_angle_rad: f64,
}

/// What a pilot is asked to fly, from which a fresh [`LoadFactorPilot`] is
/// made for each run (the pilot's state belongs to one run).
#[derive(Clone, Debug, PartialEq)]
pub struct PilotSpec {
    /// The load factor to fly, n(t).
    pub target: Schedule,
    /// The aircraft's mass, kg.
    pub mass_kg: f64,
    /// How the pilot flies.
    pub gains: PilotGains,
    /// Whether the airspeed follows the point-mass flight path.
    pub flight_path: bool,
}

impl PilotSpec {
    /// A pilot at the start of a run of `maneuver`.
    pub fn pilot(&self, maneuver: &Maneuver) -> LoadFactorPilot {
        LoadFactorPilot::new(
            maneuver.clone(),
            self.target.clone(),
            self.mass_kg,
            self.gains,
            self.flight_path,
        )
    }
}

/// The pilot's state between steps.
#[derive(Clone, Copy, Debug)]
struct PilotState {
    /// Start of the current step, s.
    t0_s: f64,
    /// Shaft angle α_s at `t0_s`, rad.
    shaft_angle_rad: f64,
    /// Its rate relative to the flight path, rad/s.
    shaft_rate_rad_s: f64,
    /// Its acceleration over the step, rad/s².
    shaft_accel_rad_s2: f64,
    /// The load factor the pilot feels; `None` before the first step.
    felt_load_factor: Option<f64>,
    /// ∫ (n_target − n_felt) dt, s.
    error_integral_s: f64,
    /// The shaft-angle command of the step, rad.
    command_rad: f64,
    /// The flight path at `t0_s` and its rates over the step.
    path: Option<FlightPathState>,
    airspeed_rate_m_s2: f64,
    path_rate_rad_s: f64,
    /// The propeller thrust along the path (held), N.
    propeller_thrust_n: Option<f64>,
}

/// A pilot flying the load factor `target` by moving the shaft angle; the
/// other inputs from `maneuver` (its shaft angle's value at t = 0 is the
/// trim the pilot starts from and adds the loop's command to).
pub struct LoadFactorPilot {
    maneuver: Maneuver,
    target: Schedule,
    weight_n: f64,
    mass_kg: f64,
    gains: PilotGains,
    trim_shaft_angle_rad: f64,
    state: Mutex<PilotState>,
}

impl LoadFactorPilot {
    /// A pilot of an aircraft of `mass_kg` asked to fly the load factor
    /// `target`(t). With `flight_path`, the airspeed is not `maneuver`'s
    /// schedule but follows the point-mass equations from its value at
    /// t = 0, level (γ = 0).
    pub fn new(
        maneuver: Maneuver,
        target: Schedule,
        mass_kg: f64,
        gains: PilotGains,
        flight_path: bool,
    ) -> LoadFactorPilot {
        let trim = maneuver.shaft_angle_rad.sample(0.0).value;
        let path = flight_path.then(|| FlightPathState {
            airspeed_m_s: maneuver.airspeed_m_s.sample(0.0).value,
            path_angle_rad: 0.0,
        });
        LoadFactorPilot {
            target,
            weight_n: mass_kg * G0_M_S2,
            mass_kg,
            gains,
            trim_shaft_angle_rad: trim,
            state: Mutex::new(PilotState {
                t0_s: 0.0,
                shaft_angle_rad: trim,
                shaft_rate_rad_s: 0.0,
                shaft_accel_rad_s2: 0.0,
                felt_load_factor: None,
                error_integral_s: 0.0,
                command_rad: trim,
                path,
                airspeed_rate_m_s2: 0.0,
                path_rate_rad_s: 0.0,
                propeller_thrust_n: None,
            }),
            maneuver,
        }
    }

    fn lock(&self) -> MutexGuard<'_, PilotState> {
        // The state is plain numbers: a panic elsewhere cannot leave it torn.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The load factor target at `t_s`.
    pub fn target_load_factor(&self, t_s: f64) -> f64 {
        self.target.sample(t_s).value
    }

    /// The load factor the pilot feels now (after the last step seen).
    pub fn felt_load_factor(&self) -> Option<f64> {
        self.lock().felt_load_factor
    }

    /// The flight path now, if it is computed.
    pub fn flight_path(&self) -> Option<FlightPathState> {
        self.lock().path
    }

    /// The pilot sees the step that ended at `rec`: it moves its state to
    /// the end of the step, feels the load factor, and sets the shaft's
    /// acceleration (and the flight path's rates) for the next step.
    pub fn observe(&self, rec: &Record) {
        let mut s = self.lock();
        let g = &self.gains;
        let h = rec.t_s - s.t0_s;
        // To the end of the step, as the rotor saw it.
        s.shaft_angle_rad += s.shaft_rate_rad_s * h + 0.5 * s.shaft_accel_rad_s2 * h * h;
        s.shaft_rate_rad_s += s.shaft_accel_rad_s2 * h;
        let total = &rec.evaluation.total;
        let u = &rec.inputs;
        let (lift_n, drag_n) = wind_axes(
            total.thrust_n,
            total.h_force_n,
            u.sin_shaft_angle,
            u.cos_shaft_angle,
        );
        let n = lift_n / self.weight_n;
        let felt = match s.felt_load_factor {
            None => n,
            Some(f) => f + (1.0 - (-h / g.feel_lag_s).exp()) * (n - f),
        };
        s.felt_load_factor = Some(felt);
        // The PI loop, its integral held while the command is at a stop and
        // the error would push it further (no wind-up).
        let error = self.target_load_factor(rec.t_s) - felt;
        let (lo, hi) = g.shaft_angle_range_rad;
        let pushing_out =
            (s.command_rad >= hi && error > 0.0) || (s.command_rad <= lo && error < 0.0);
        if !pushing_out {
            s.error_integral_s += error * h;
        }
        s.command_rad = (self.trim_shaft_angle_rad
            + g.proportional_rad * error
            + g.integral_rad_s * s.error_integral_s)
            .clamp(lo, hi);
        let w = g.response_rad_s;
        s.shaft_accel_rad_s2 = w * w * (s.command_rad - s.shaft_angle_rad)
            - 2.0 * g.damping_ratio * w * s.shaft_rate_rad_s;
        // The flight path: V̇ = (T_p − D)/m − g sin γ, γ̇ = (L − m g cos γ)/(m V).
        if let Some(mut p) = s.path {
            p.airspeed_m_s += s.airspeed_rate_m_s2 * h;
            p.path_angle_rad += s.path_rate_rad_s * h;
            s.path = Some(p);
            let thrust = *s.propeller_thrust_n.get_or_insert(drag_n);
            let (sin_g, cos_g) = p.path_angle_rad.sin_cos();
            s.airspeed_rate_m_s2 = (thrust - drag_n) / self.mass_kg - G0_M_S2 * sin_g;
            s.path_rate_rad_s = if p.airspeed_m_s > 0.0 {
                (lift_n - self.weight_n * cos_g) / (self.mass_kg * p.airspeed_m_s)
            } else {
                0.0
            };
        }
        s.t0_s = rec.t_s;
    }
}

impl InputSource for LoadFactorPilot {
    fn inputs(&self, t_s: f64) -> Inputs {
        let s = *self.lock();
        let tau = (t_s - s.t0_s).max(0.0);
        let shaft_angle_rad =
            s.shaft_angle_rad + s.shaft_rate_rad_s * tau + 0.5 * s.shaft_accel_rad_s2 * tau * tau;
        let relative_rate = s.shaft_rate_rad_s + s.shaft_accel_rad_s2 * tau;
        let (sin_shaft_angle, cos_shaft_angle) = shaft_angle_rad.sin_cos();
        let m = &self.maneuver;
        // The shaft's rate in space is its rate relative to the flight path
        // plus the path's own rotation γ̇ (docs/theory.md §20.2).
        let (airspeed_m_s, airspeed_rate_m_s2, path_rate) = match s.path {
            Some(p) => (
                p.airspeed_m_s + s.airspeed_rate_m_s2 * tau,
                s.airspeed_rate_m_s2,
                s.path_rate_rad_s,
            ),
            None => {
                let v = m.airspeed_m_s.sample(t_s);
                (v.value, if m.fixed_pivot { 0.0 } else { v.rate }, 0.0)
            }
        };
        Inputs {
            shaft_angle_rad,
            sin_shaft_angle,
            cos_shaft_angle,
            shaft_rate_rad_s: relative_rate + path_rate,
            shaft_accel_rad_s2: s.shaft_accel_rad_s2,
            airspeed_m_s,
            airspeed_rate_m_s2,
            collective_rad: m.collective_rad.sample(t_s).value,
            external_torque_nm: m.external_torque_nm.sample(t_s).value,
        }
    }

    fn closed_loop(&self) -> bool {
        true
    }
}

/// The recorder that gives a [`LoadFactorPilot`] every step of the run
/// (pair it with the run's other recorders by
/// [`Both`](crate::simulate::Both)).
pub struct PilotFeedback<'a>(pub &'a LoadFactorPilot);

impl Recorder for PilotFeedback<'_> {
    fn record(&mut self, _record: &Record) {}

    fn wants_records(&self) -> bool {
        false
    }

    fn wants_steps(&self) -> bool {
        true
    }

    fn step(&mut self, record: &Record) {
        self.0.observe(record);
    }
}
