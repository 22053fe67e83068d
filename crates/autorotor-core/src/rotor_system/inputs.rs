//! What drives the rotor: the inputs at an instant and their sources (a
//! prescribed manoeuvre, later a pilot or an airframe).

use crate::schedule::Schedule;

/// Time-varying inputs (the manoeuvre), in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Maneuver {
    /// Shaft angle of attack α_s(t), rad (positive aft tilt).
    pub shaft_angle_rad: Schedule,
    /// Airspeed V(t), m/s.
    pub airspeed_m_s: Schedule,
    /// Collective θ0(t), rad.
    pub collective_rad: Schedule,
    /// External shaft torque Q_ext(t), N·m (prerotator > 0, friction < 0).
    pub external_torque_nm: Schedule,
    /// The pivot is fixed and the air moves (a wind tunnel): V(t) is the
    /// air's speed past the rotor and its rate enters no inertial term.
    /// False (flight): V̇ is the pivot's acceleration along the flight path.
    pub fixed_pivot: bool,
}

impl Maneuver {
    /// Constant inputs.
    pub fn steady(shaft_angle_rad: f64, airspeed_m_s: f64, collective_rad: f64) -> Maneuver {
        Maneuver {
            shaft_angle_rad: Schedule::Constant(shaft_angle_rad),
            airspeed_m_s: Schedule::Constant(airspeed_m_s),
            collective_rad: Schedule::Constant(collective_rad),
            external_torque_nm: Schedule::Constant(0.0),
            fixed_pivot: false,
        }
    }

    /// Inputs at time t.
    pub fn inputs(&self, t_s: f64) -> Inputs {
        let a = self.shaft_angle_rad.sample(t_s);
        let v = self.airspeed_m_s.sample(t_s);
        let (sin_shaft_angle, cos_shaft_angle) = a.value.sin_cos();
        Inputs {
            shaft_angle_rad: a.value,
            sin_shaft_angle,
            cos_shaft_angle,
            shaft_rate_rad_s: a.rate,
            shaft_accel_rad_s2: a.accel,
            airspeed_m_s: v.value,
            airspeed_rate_m_s2: if self.fixed_pivot { 0.0 } else { v.rate },
            collective_rad: self.collective_rad.sample(t_s).value,
            external_torque_nm: self.external_torque_nm.sample(t_s).value,
        }
    }
}

/// What drives the rotor: its inputs (shaft angle and its rates, airspeed,
/// collective, external torque) at each instant. A prescribed manoeuvre
/// ([`Maneuver`]) is one source; a pilot model or an airframe that flies the
/// rotor is another: [`RotorSystem`](super::RotorSystem) and [`crate::simulate::simulate`] take
/// any. The steady analyses (trim, equilibria) take a [`Maneuver`], whose
/// value at t = 0 they hold.
pub trait InputSource: Sync {
    /// The inputs at time `t_s`, s.
    fn inputs(&self, t_s: f64) -> Inputs;
    /// Whether the inputs depend on the run itself (a pilot fed back each
    /// step's loads, [`crate::pilot`]): the driver then evaluates the start
    /// of each step afresh after the recorders have seen the last one.
    fn closed_loop(&self) -> bool {
        false
    }
}

impl InputSource for Maneuver {
    #[inline]
    fn inputs(&self, t_s: f64) -> Inputs {
        Maneuver::inputs(self, t_s)
    }
}

/// Inputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Shaft angle of attack α_s, rad (positive aft tilt).
    pub shaft_angle_rad: f64,
    /// sin α_s (with [`Inputs::cos_shaft_angle`], computed once per
    /// evaluation of the inputs).
    pub sin_shaft_angle: f64,
    /// cos α_s (see [`Inputs::sin_shaft_angle`]).
    pub cos_shaft_angle: f64,
    /// q = dα_s/dt, rad/s.
    pub shaft_rate_rad_s: f64,
    /// q̇, rad/s².
    pub shaft_accel_rad_s2: f64,
    /// Airspeed V of the pivot along the flight path (or of the tunnel air), m/s.
    pub airspeed_m_s: f64,
    /// V̇ of the pivot along the flight path, m/s² (0 with a fixed pivot).
    pub airspeed_rate_m_s2: f64,
    /// Collective pitch θ0 at the blade root, rad.
    pub collective_rad: f64,
    /// External shaft torque $Q_{ext}$, N·m (prerotator > 0, friction < 0).
    pub external_torque_nm: f64,
}
