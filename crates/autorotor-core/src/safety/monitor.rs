//! The safety metrics of a run, gathered step by step (docs/theory.md §18.1).

use std::f64::consts::PI;

use crate::model::units::G0_M_S2;
use crate::rotor_system::coefficients::{wind_axes, RotorCoefficients, RotorState};
use crate::rotor_system::{Inputs, RotorModel};
use crate::simulate::{AzimuthCrossing, Extreme, Record, Recorder};

use super::verdict::SafetyRules;

/// The rotor's and the aircraft's limits a run is measured against, SI.
/// Every limit is optional: a run is then judged on what the model itself
/// knows (its stops, the hump speed, the recovery of the rotor speed).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SafetyLimits {
    /// Lowest allowed rotor speed, rad/s (the paper's Table 1 "minimum rotor rpm").
    pub min_rotor_speed_rad_s: Option<f64>,
    /// Highest allowed rotor speed, rad/s (Table 1 "maximum rotor rpm").
    pub max_rotor_speed_rad_s: Option<f64>,
    /// The lowest flap angle a blade may have as it passes ψ = 0° (downwind,
    /// over the tail and the pusher propeller) before it strikes them, rad
    /// (negative: below the hub plane).
    pub clearance_flap_rad: Option<f64>,
    /// The aircraft's mass, kg: the load factor is the rotor lift over its
    /// weight, $n = L/(m g_0)$.
    pub aircraft_mass_kg: Option<f64>,
}

/// Which stop a blade (or the teeter beam) reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopKind {
    /// A blade's upper flap stop (articulated hub).
    FlapUp,
    /// A blade's lower (droop) flap stop (articulated hub).
    FlapDown,
    /// A teeter stop of the two-blade teetering hub.
    Teeter,
}

impl StopKind {
    /// The name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            StopKind::FlapUp => "flap_up",
            StopKind::FlapDown => "flap_down",
            StopKind::Teeter => "teeter",
        }
    }
}

/// One contact with a stop, from the step it began to the step it ended
/// (times interpolated linearly within the step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StopContact {
    /// Which stop.
    pub stop: StopKind,
    /// 1-based blade number: the blade on the stop; for a teeter stop, the
    /// blade of the pair that is flapped down (towards the tail and the
    /// propeller).
    pub blade: usize,
    /// When the contact began, s.
    pub start_t_s: f64,
    /// When it ended, s; `None`: still in contact at the end of the run.
    pub end_t_s: Option<f64>,
    /// Azimuth of that blade when the contact began, rad in [0, 2π).
    pub start_azimuth_rad: f64,
    /// The largest magnitude of the contact moment during the contact, N·m.
    pub peak_moment_nm: f64,
    /// The flap angle (teeter angle for a teeter stop) farthest beyond the
    /// stop during the contact, rad.
    pub peak_angle_rad: f64,
}

impl StopContact {
    /// How long the contact lasted, s (to `end_of_run_s` when it had not ended).
    pub fn duration_s(&self, end_of_run_s: f64) -> f64 {
        self.end_t_s.unwrap_or(end_of_run_s) - self.start_t_s
    }
}

/// Means over one revolution of blade 1 (azimuth travelled 2π), from time
/// integrals of the instantaneous values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Revolution {
    /// Start of the revolution, s.
    pub start_t_s: f64,
    /// End of the revolution, s.
    pub end_t_s: f64,
    /// Mean rotor speed, rad/s.
    pub rotor_speed_rad_s: f64,
    /// Mean rotor lift (perpendicular to the flight path), N.
    pub lift_n: f64,
    /// Mean load factor $L/(m g_0)$; `None` without an aircraft mass.
    pub load_factor: Option<f64>,
    /// Mean thrust coefficient C_T of the instantaneous values.
    pub c_t: f64,
    /// Mean advance ratio μ of the instantaneous values.
    pub mu: f64,
}

/// A blade's flap angle where it passes ψ = 0° and ψ = 180°: the lowest and
/// highest value seen at each.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AzimuthFlap {
    /// Lowest flap angle at ψ = 0° (over the tail), rad.
    pub aft_min: Option<Extreme>,
    /// Highest flap angle at ψ = 0°, rad.
    pub aft_max: Option<Extreme>,
    /// Lowest flap angle at ψ = 180° (over the nose), rad.
    pub fore_min: Option<Extreme>,
    /// Highest flap angle at ψ = 180°, rad.
    pub fore_max: Option<Extreme>,
}

/// When the rotor speed fell below a fraction of its initial value and when
/// it was back above it for good.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recovery {
    /// The threshold: [`SafetyRules::recovery_fraction`] of the initial |Ω|, rad/s.
    pub threshold_rad_s: f64,
    /// The first time |Ω| fell below the threshold, s; `None`: it never did.
    pub fell_below_at_s: Option<f64>,
    /// The time from which |Ω| stayed above the threshold to the end of the
    /// run, s; `None` when it fell below and was still below at the end.
    pub recovered_at_s: Option<f64>,
}

impl Recovery {
    /// The recovery time, s: from falling below the threshold to being back
    /// above it for good; 0 when it never fell below; `None`: not recovered.
    pub fn recovery_time_s(&self) -> Option<f64> {
        match (self.fell_below_at_s, self.recovered_at_s) {
            (None, _) => Some(0.0),
            (Some(a), Some(b)) => Some(b - a),
            (Some(_), None) => None,
        }
    }
}

/// What a run did, in the terms of [`SafetyLimits`] (SI throughout).
#[derive(Clone, Debug, PartialEq)]
pub struct SafetyMetrics {
    /// The limits measured against.
    pub limits: SafetyLimits,
    /// The model's flap stops (up, down), rad, if any.
    pub flap_stops_rad: Option<(f64, f64)>,
    /// The teeter stop angle, rad, if the hub teeters and has stops.
    pub teeter_stop_rad: Option<f64>,
    /// Time of the last step seen, s.
    pub end_t_s: f64,
    /// Rotor speed at t = 0, rad/s.
    pub initial_rotor_speed_rad_s: f64,
    /// Rotor speed at the last step, rad/s.
    pub final_rotor_speed_rad_s: f64,
    /// Inputs at the last step (the conditions the rotor recovers in).
    pub final_inputs: Option<Inputs>,
    /// Lowest instantaneous rotor speed, rad/s.
    pub rotor_speed_min: Extreme,
    /// Highest instantaneous rotor speed, rad/s.
    pub rotor_speed_max: Extreme,
    /// Lowest instantaneous load factor (with an aircraft mass).
    pub load_factor_min: Option<Extreme>,
    /// Highest instantaneous load factor (with an aircraft mass).
    pub load_factor_max: Option<Extreme>,
    /// The complete revolutions of blade 1, in order.
    pub revolutions: Vec<Revolution>,
    /// Time with |Ω| below [`SafetyLimits::min_rotor_speed_rad_s`], s.
    pub time_below_min_rotor_speed_s: Option<f64>,
    /// Time with |Ω| above [`SafetyLimits::max_rotor_speed_rad_s`], s.
    pub time_above_max_rotor_speed_s: Option<f64>,
    /// Lowest flap angle of each blade at any azimuth, rad.
    pub flap_min: Vec<Extreme>,
    /// Highest flap angle of each blade at any azimuth, rad.
    pub flap_max: Vec<Extreme>,
    /// Lowest teeter angle β_T (teetering hub), rad.
    pub teeter_min: Option<Extreme>,
    /// Highest teeter angle β_T (teetering hub), rad.
    pub teeter_max: Option<Extreme>,
    /// Each blade's flap angle at ψ = 0° and 180°.
    pub azimuth_flap: Vec<AzimuthFlap>,
    /// Every stop contact, in the order they began.
    pub contacts: Vec<StopContact>,
    /// The recovery of the rotor speed.
    pub recovery: Recovery,
}

/// Keep the smaller of `e` (none yet: `value`) and `value` at `t_s`.
fn lower(e: &mut Option<Extreme>, value: f64, t_s: f64) {
    e.get_or_insert(Extreme { value, t_s }).lower(value, t_s);
}

/// Keep the larger of `e` (none yet: `value`) and `value` at `t_s`.
fn raise(e: &mut Option<Extreme>, value: f64, t_s: f64) {
    e.get_or_insert(Extreme { value, t_s }).raise(value, t_s);
}

impl SafetyMetrics {
    /// The revolution with the lowest mean rotor speed.
    pub fn slowest_revolution(&self) -> Option<&Revolution> {
        self.revolutions
            .iter()
            .min_by(|a, b| a.rotor_speed_rad_s.total_cmp(&b.rotor_speed_rad_s))
    }

    /// The revolution with the highest mean rotor speed.
    pub fn fastest_revolution(&self) -> Option<&Revolution> {
        self.revolutions
            .iter()
            .max_by(|a, b| a.rotor_speed_rad_s.total_cmp(&b.rotor_speed_rad_s))
    }

    /// The lowest and highest per-revolution mean load factor.
    pub fn revolution_load_factor_range(&self) -> Option<(f64, f64)> {
        let n: Vec<f64> = self
            .revolutions
            .iter()
            .filter_map(|r| r.load_factor)
            .collect();
        let lo = n.iter().copied().reduce(f64::min)?;
        let hi = n.iter().copied().reduce(f64::max)?;
        Some((lo, hi))
    }

    /// Lowest instantaneous rotor speed minus the minimum limit, rad/s
    /// (negative: below the limit).
    pub fn min_rotor_speed_margin_rad_s(&self) -> Option<f64> {
        self.limits
            .min_rotor_speed_rad_s
            .map(|lim| self.rotor_speed_min.value - lim)
    }

    /// The maximum limit minus the highest instantaneous rotor speed, rad/s
    /// (negative: above the limit).
    pub fn max_rotor_speed_margin_rad_s(&self) -> Option<f64> {
        self.limits
            .max_rotor_speed_rad_s
            .map(|lim| lim - self.rotor_speed_max.value)
    }

    /// The lowest flap angle of any blade as it passed ψ = 0°, with its
    /// 1-based blade number.
    pub fn lowest_aft_flap(&self) -> Option<(usize, Extreme)> {
        self.azimuth_flap
            .iter()
            .enumerate()
            .filter_map(|(n, a)| a.aft_min.map(|e| (n + 1, e)))
            .min_by(|a, b| a.1.value.total_cmp(&b.1.value))
    }

    /// The lowest flap angle at ψ = 0° minus the clearance angle, rad
    /// (negative: a blade passed below it).
    pub fn clearance_margin_rad(&self) -> Option<f64> {
        let clearance = self.limits.clearance_flap_rad?;
        self.lowest_aft_flap().map(|(_, e)| e.value - clearance)
    }

    /// The smallest distance of any blade (or of the teeter beam) from its
    /// stops over the run, rad, with the stop it was closest to; negative:
    /// beyond it. `None` without stops.
    pub fn stop_margin_rad(&self) -> Option<(f64, StopKind)> {
        if let Some(stop) = self.teeter_stop_rad {
            let (lo, hi) = (self.teeter_min?, self.teeter_max?);
            return Some((stop - hi.value.max(-lo.value), StopKind::Teeter));
        }
        let (up, down) = self.flap_stops_rad?;
        let hi = self.flap_max.iter().map(|e| e.value).reduce(f64::max)?;
        let lo = self.flap_min.iter().map(|e| e.value).reduce(f64::min)?;
        let (m_up, m_down) = (up - hi, lo - down);
        Some(if m_up <= m_down {
            (m_up, StopKind::FlapUp)
        } else {
            (m_down, StopKind::FlapDown)
        })
    }
}

/// The quantities of one step the monitor integrates.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t_s: f64,
    azimuth_rad: f64,
    omega_rad_s: f64,
    lift_n: f64,
    c_t: f64,
    mu: f64,
}

impl Sample {
    fn lerp(&self, o: &Sample, s: f64) -> Sample {
        let l = |a: f64, b: f64| a + s * (b - a);
        Sample {
            t_s: l(self.t_s, o.t_s),
            azimuth_rad: l(self.azimuth_rad, o.azimuth_rad),
            omega_rad_s: l(self.omega_rad_s, o.omega_rad_s),
            lift_n: l(self.lift_n, o.lift_n),
            c_t: l(self.c_t, o.c_t),
            mu: l(self.mu, o.mu),
        }
    }
}

/// Time integrals over the current revolution (trapezoidal rule).
#[derive(Clone, Copy, Debug)]
struct RevolutionSums {
    start_t_s: f64,
    start_azimuth_rad: f64,
    omega: f64,
    lift: f64,
    c_t: f64,
    mu: f64,
}

impl RevolutionSums {
    fn start(s: &Sample, azimuth_rad: f64) -> Self {
        RevolutionSums {
            start_t_s: s.t_s,
            start_azimuth_rad: azimuth_rad,
            omega: 0.0,
            lift: 0.0,
            c_t: 0.0,
            mu: 0.0,
        }
    }

    fn add(&mut self, a: &Sample, b: &Sample) {
        let h = 0.5 * (b.t_s - a.t_s);
        self.omega += h * (a.omega_rad_s + b.omega_rad_s);
        self.lift += h * (a.lift_n + b.lift_n);
        self.c_t += h * (a.c_t + b.c_t);
        self.mu += h * (a.mu + b.mu);
    }

    fn close(&self, end_t_s: f64, weight_n: Option<f64>) -> Revolution {
        let d = end_t_s - self.start_t_s;
        let lift_n = self.lift / d;
        Revolution {
            start_t_s: self.start_t_s,
            end_t_s,
            rotor_speed_rad_s: self.omega / d,
            lift_n,
            load_factor: weight_n.map(|w| lift_n / w),
            c_t: self.c_t / d,
            mu: self.mu / d,
        }
    }
}

/// A contact that has begun and not yet ended.
#[derive(Clone, Copy, Debug)]
struct OpenContact {
    contact: StopContact,
    /// The stop angle it is beyond, rad.
    stop_rad: f64,
}

/// Where a blade or the beam stands relative to its stops.
#[derive(Clone, Copy, Debug)]
struct StopProbe {
    /// The angle beyond (or not) the stop: a blade's flap angle or the teeter angle, rad.
    angle_rad: f64,
    /// Its rate, rad/s.
    rate_rad_s: f64,
}

/// Gathers [`SafetyMetrics`] from every step of a simulation (use it
/// alone, or beside another recorder with
/// [`Both`](crate::simulate::Both)).
pub struct SafetyMonitor {
    model: RotorModel,
    recovery_fraction: f64,
    weight_n: Option<f64>,
    metrics: SafetyMetrics,
    previous: Option<(Sample, Vec<StopProbe>)>,
    /// The buffer the next step's probes are written into.
    spare_probes: Vec<StopProbe>,
    revolution: Option<RevolutionSums>,
    open: Vec<Option<OpenContact>>,
}

impl SafetyMonitor {
    /// A monitor of runs of `model` against `limits`, with the recovery
    /// threshold of `rules`.
    pub fn new(model: &RotorModel, limits: SafetyLimits, rules: &SafetyRules) -> Self {
        let b = model.blades();
        let teeter = model.rotor.teeter();
        let teeter_stop_rad = teeter.and_then(|t| t.stops).map(|s| s.stop_rad);
        let flap_stops_rad = if teeter.is_some() {
            None
        } else {
            model.rotor.flap_stops.map(|s| (s.up_rad, s.down_rad))
        };
        let zero = Extreme {
            value: 0.0,
            t_s: 0.0,
        };
        SafetyMonitor {
            model: model.clone(),
            recovery_fraction: rules.recovery_fraction,
            weight_n: limits.aircraft_mass_kg.map(|m| m * G0_M_S2),
            metrics: SafetyMetrics {
                limits,
                flap_stops_rad,
                teeter_stop_rad,
                end_t_s: 0.0,
                initial_rotor_speed_rad_s: 0.0,
                final_rotor_speed_rad_s: 0.0,
                final_inputs: None,
                rotor_speed_min: zero,
                rotor_speed_max: zero,
                load_factor_min: None,
                load_factor_max: None,
                revolutions: Vec::new(),
                time_below_min_rotor_speed_s: limits.min_rotor_speed_rad_s.map(|_| 0.0),
                time_above_max_rotor_speed_s: limits.max_rotor_speed_rad_s.map(|_| 0.0),
                flap_min: vec![zero; b],
                flap_max: vec![zero; b],
                teeter_min: None,
                teeter_max: None,
                azimuth_flap: vec![AzimuthFlap::default(); b],
                contacts: Vec::new(),
                recovery: Recovery {
                    threshold_rad_s: 0.0,
                    fell_below_at_s: None,
                    recovered_at_s: None,
                },
            },
            previous: None,
            spare_probes: Vec::new(),
            revolution: None,
            open: vec![None; if teeter.is_some() { 1 } else { b }],
        }
    }

    /// The metrics of the steps seen so far; contacts still open are
    /// reported with no end, a revolution not completed is left out.
    pub fn finish(mut self) -> SafetyMetrics {
        for open in self.open.iter_mut().filter_map(Option::take) {
            self.metrics.contacts.push(open.contact);
        }
        self.metrics
            .contacts
            .sort_by(|a, b| a.start_t_s.total_cmp(&b.start_t_s));
        self.metrics
    }

    /// The sample of a record: rotor speed, lift and coefficients.
    fn sample(&self, rec: &Record) -> Sample {
        let view = self.model.layout().view(rec.state);
        let u = &rec.inputs;
        let total = &rec.evaluation.total;
        let (lift_n, _) = wind_axes(
            total.thrust_n,
            total.h_force_n,
            u.sin_shaft_angle,
            u.cos_shaft_angle,
        );
        let omega = view.rotor_speed_rad_s();
        let c = RotorCoefficients::of(
            &self.model,
            &RotorState {
                omega_rad_s: omega,
                thrust_n: total.thrust_n,
                h_force_n: total.h_force_n,
                aero_torque_nm: total.torque_nm,
                airspeed_m_s: u.airspeed_m_s,
                sin_alpha: u.sin_shaft_angle,
                cos_alpha: u.cos_shaft_angle,
                induced_velocity_m_s: view.induced_velocity_m_s(),
            },
        );
        // A stopped rotor has no coefficients: its revolution means are
        // of the moving parts only (a stopped rotor completes no revolution).
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        Sample {
            t_s: rec.t_s,
            azimuth_rad: view.azimuth_rad(),
            omega_rad_s: omega,
            lift_n,
            c_t: finite(c.c_t),
            mu: finite(c.mu),
        }
    }

    /// The angles the stops act on, into `out`: each blade's flap angle, or
    /// the teeter angle.
    fn probes_into(&self, rec: &Record, out: &mut Vec<StopProbe>) {
        let view = self.model.layout().view(rec.state);
        out.clear();
        match view.teeter_rad() {
            Some((angle_rad, rate_rad_s)) => out.push(StopProbe {
                angle_rad,
                rate_rad_s,
            }),
            None => out.extend((0..self.model.blades()).map(|n| StopProbe {
                angle_rad: view.flap_rad(n),
                rate_rad_s: view.flap_rate_rad_s(n),
            })),
        }
    }

    /// Which stop, if any, `p` is beyond, with the stop angle and the contact moment.
    fn beyond(&self, p: &StopProbe) -> Option<(StopKind, f64, f64)> {
        if let Some(t) = self.model.rotor.teeter() {
            let s = t.stops?;
            return s.in_contact(p.angle_rad).then(|| {
                (
                    StopKind::Teeter,
                    s.stop_rad.copysign(p.angle_rad),
                    s.moment_nm(p.angle_rad, p.rate_rad_s),
                )
            });
        }
        let s = self.model.rotor.flap_stops?;
        let m = s.moment_nm(p.angle_rad, p.rate_rad_s);
        if p.angle_rad > s.up_rad {
            Some((StopKind::FlapUp, s.up_rad, m))
        } else if p.angle_rad < s.down_rad {
            Some((StopKind::FlapDown, s.down_rad, m))
        } else {
            None
        }
    }

    /// The blade of probe `i` that a contact is reported for (1-based).
    fn contact_blade(&self, i: usize, p: &StopProbe) -> usize {
        if self.model.rotor.teeter().is_some() {
            // β_1 = β_p + β_T, β_2 = β_p − β_T: the blade flapped down.
            if p.angle_rad > 0.0 {
                2
            } else {
                1
            }
        } else {
            i + 1
        }
    }

    fn blade_azimuth_rad(&self, azimuth_rad: f64, blade: usize) -> f64 {
        let spacing = 2.0 * PI / self.model.blades() as f64;
        (azimuth_rad + spacing * (blade - 1) as f64).rem_euclid(2.0 * PI)
    }

    fn track_contacts(
        &mut self,
        s0: Option<&Sample>,
        p0: Option<&[StopProbe]>,
        s1: &Sample,
        p1: &[StopProbe],
    ) {
        for (i, now) in p1.iter().enumerate() {
            let before = p0.map(|p| p[i]);
            let hit = self.beyond(now);
            // Where in the step the angle passed `stop` (0: at s0, 1: at s1).
            let fraction = |stop: f64| match before {
                Some(b) if s0.is_some() && b.angle_rad != now.angle_rad => {
                    ((stop - b.angle_rad) / (now.angle_rad - b.angle_rad)).clamp(0.0, 1.0)
                }
                _ => 1.0,
            };
            let at = |f: f64| s0.map_or(*s1, |s0| s0.lerp(s1, f));
            // A contact that ended (or turned into one on the other stop).
            if let Some(open) = self.open[i] {
                if !hit.is_some_and(|(k, stop, _)| k == open.contact.stop && stop == open.stop_rad)
                {
                    let mut c = open.contact;
                    c.end_t_s = Some(at(fraction(open.stop_rad)).t_s);
                    self.metrics.contacts.push(c);
                    self.open[i] = None;
                }
            }
            let Some((stop, stop_rad, moment_nm)) = hit else {
                continue;
            };
            if self.open[i].is_none() {
                let blade = self.contact_blade(i, now);
                let start = at(fraction(stop_rad));
                self.open[i] = Some(OpenContact {
                    contact: StopContact {
                        stop,
                        blade,
                        start_t_s: start.t_s,
                        end_t_s: None,
                        start_azimuth_rad: self.blade_azimuth_rad(start.azimuth_rad, blade),
                        peak_moment_nm: 0.0,
                        peak_angle_rad: stop_rad,
                    },
                    stop_rad,
                });
            }
            if let Some(open) = self.open[i].as_mut() {
                let c = &mut open.contact;
                c.peak_moment_nm = c.peak_moment_nm.max(moment_nm.abs());
                if (now.angle_rad - stop_rad).abs() > (c.peak_angle_rad - stop_rad).abs() {
                    c.peak_angle_rad = now.angle_rad;
                }
            }
        }
    }

    /// Time in [s0, s1] with |Ω| on the `below` side of `limit` (linear in the step).
    fn time_beyond(s0: &Sample, s1: &Sample, limit: f64, below: bool) -> f64 {
        let side = |w: f64| {
            if below {
                w.abs() < limit
            } else {
                w.abs() > limit
            }
        };
        let (w0, w1) = (s0.omega_rad_s.abs(), s1.omega_rad_s.abs());
        let h = s1.t_s - s0.t_s;
        match (side(w0), side(w1)) {
            (true, true) => h,
            (false, false) => 0.0,
            (in0, _) => {
                let f = (limit - w0) / (w1 - w0);
                if in0 {
                    f * h
                } else {
                    (1.0 - f) * h
                }
            }
        }
    }

    fn step_sample(&mut self, rec: &Record) {
        let s1 = self.sample(rec);
        // The probes alternate between two buffers: no allocation per step.
        let mut p1 = std::mem::take(&mut self.spare_probes);
        self.probes_into(rec, &mut p1);
        let view = self.model.layout().view(rec.state);
        let m = &mut self.metrics;
        let t = s1.t_s;
        let omega = s1.omega_rad_s;
        if self.previous.is_none() {
            m.initial_rotor_speed_rad_s = omega;
            m.rotor_speed_min = Extreme {
                value: omega,
                t_s: t,
            };
            m.rotor_speed_max = m.rotor_speed_min;
            for n in 0..view.blades() {
                m.flap_min[n] = Extreme {
                    value: view.flap_rad(n),
                    t_s: t,
                };
                m.flap_max[n] = m.flap_min[n];
            }
            m.recovery.threshold_rad_s = self.recovery_fraction * omega.abs();
        }
        m.end_t_s = t;
        m.final_rotor_speed_rad_s = omega;
        m.final_inputs = Some(rec.inputs);
        m.rotor_speed_min.lower(omega, t);
        m.rotor_speed_max.raise(omega, t);
        if let Some(w) = self.weight_n {
            let n = s1.lift_n / w;
            lower(&mut m.load_factor_min, n, t);
            raise(&mut m.load_factor_max, n, t);
        }
        for n in 0..view.blades() {
            let beta = view.flap_rad(n);
            m.flap_min[n].lower(beta, t);
            m.flap_max[n].raise(beta, t);
        }
        if let Some((teeter, _)) = view.teeter_rad() {
            lower(&mut m.teeter_min, teeter, t);
            raise(&mut m.teeter_max, teeter, t);
        }
        // Recovery: below the threshold, then back above it for good.
        let thr = m.recovery.threshold_rad_s;
        let prev_omega = self.previous.as_ref().map(|(s, _)| s.omega_rad_s.abs());
        let crossing = |s0: &Sample| {
            let (w0, w1) = (s0.omega_rad_s.abs(), omega.abs());
            s0.t_s + (thr - w0) / (w1 - w0) * (t - s0.t_s)
        };
        if omega.abs() < thr {
            if m.recovery.fell_below_at_s.is_none() {
                m.recovery.fell_below_at_s = Some(match &self.previous {
                    Some((s0, _)) => crossing(s0),
                    None => t,
                });
            }
            m.recovery.recovered_at_s = None;
        } else if let (Some(w0), Some((s0, _))) = (prev_omega, &self.previous) {
            if w0 < thr {
                m.recovery.recovered_at_s = Some(crossing(s0));
            }
        }
        let previous = self.previous.take();
        if let Some((s0, _)) = &previous {
            if let (Some(lim), Some(acc)) = (
                m.limits.min_rotor_speed_rad_s,
                m.time_below_min_rotor_speed_s.as_mut(),
            ) {
                *acc += Self::time_beyond(s0, &s1, lim, true);
            }
            if let (Some(lim), Some(acc)) = (
                m.limits.max_rotor_speed_rad_s,
                m.time_above_max_rotor_speed_s.as_mut(),
            ) {
                *acc += Self::time_beyond(s0, &s1, lim, false);
            }
            self.advance_revolutions(s0, &s1);
        } else {
            self.revolution = Some(RevolutionSums::start(&s1, s1.azimuth_rad));
        }
        self.track_contacts(
            previous.as_ref().map(|(s, _)| s),
            previous.as_ref().map(|(_, p)| p.as_slice()),
            &s1,
            &p1,
        );
        self.spare_probes = previous.map(|(_, p)| p).unwrap_or_default();
        self.previous = Some((s1, p1));
    }

    /// Add the step s0 → s1 to the revolution sums, closing each revolution
    /// where blade 1 has travelled 2π (the boundary interpolated in the step).
    fn advance_revolutions(&mut self, s0: &Sample, s1: &Sample) {
        let mut a = *s0;
        while let Some(rev) = self.revolution.as_mut() {
            let travelled = |s: &Sample| (s.azimuth_rad - rev.start_azimuth_rad).abs();
            let (ta, tb) = (travelled(&a), travelled(s1));
            if tb < 2.0 * PI || tb <= ta {
                rev.add(&a, s1);
                return;
            }
            let boundary = a.lerp(s1, (2.0 * PI - ta) / (tb - ta));
            rev.add(&a, &boundary);
            let closed = rev.close(boundary.t_s, self.weight_n);
            let next_start =
                rev.start_azimuth_rad + 2.0 * PI * (s1.azimuth_rad - a.azimuth_rad).signum();
            self.metrics.revolutions.push(closed);
            self.revolution = Some(RevolutionSums::start(&boundary, next_start));
            a = boundary;
        }
    }
}

impl Recorder for SafetyMonitor {
    fn record(&mut self, _record: &Record) {}

    fn wants_records(&self) -> bool {
        false
    }

    fn wants_steps(&self) -> bool {
        true
    }

    fn step(&mut self, record: &Record) {
        self.step_sample(record);
    }

    fn crossing(&mut self, c: &AzimuthCrossing) {
        let Some(a) = self.metrics.azimuth_flap.get_mut(c.blade) else {
            return;
        };
        if c.azimuth_rad == 0.0 {
            lower(&mut a.aft_min, c.flap_rad, c.t_s);
            raise(&mut a.aft_max, c.flap_rad, c.t_s);
        } else {
            lower(&mut a.fore_min, c.flap_rad, c.t_s);
            raise(&mut a.fore_max, c.flap_rad, c.t_s);
        }
    }
}
