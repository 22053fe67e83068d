//! The load-factor pilot (docs/theory.md §20): it holds a trimmed load
//! factor, follows a pushover's target, converges with the step, and its
//! flight path obeys the point-mass equations it claims.

use crate::support::{prototype_model, reference_options, rel};
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s, G0_M_S2};
use autorotor_core::pilot::{LoadFactorPilot, PilotFeedback, PilotGains};
use autorotor_core::rotor_system::coefficients::wind_axes;
use autorotor_core::rotor_system::{Maneuver, RotorModel, StateLayout};
use autorotor_core::safety::{SafetyLimits, SafetyMetrics, SafetyMonitor, SafetyRules};
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::{
    simulate, Both, InitialConditions, Record, Recorder, Settle, SimulationSpec,
};
use autorotor_core::steady::trim::{TrimOptions, Trimmer};
use std::f64::consts::PI;

const RPM0: f64 = 380.0;

/// The 30 ft rotor at V = 36.48 m/s, θ0 = 6°, α_s = 4°, and the mass its
/// periodic trim at 380 rpm carries at n = 1.
fn trimmed() -> (RotorModel, Maneuver, f64) {
    let model = prototype_model(reference_options());
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let trim = Trimmer::new(&model, &man, TrimOptions::default())
        .trim(rpm_to_rad_s(RPM0), None)
        .expect("trim");
    let mass_kg = trim.averages.lift_n / G0_M_S2;
    (model, man, mass_kg)
}

fn gains() -> PilotGains {
    PilotGains {
        proportional_rad: deg_to_rad(20.0),
        integral_rad_s: deg_to_rad(80.0),
        response_rad_s: 2.0 * PI * 2.0,
        damping_ratio: 0.7,
        feel_lag_s: 0.1,
        shaft_angle_range_rad: (deg_to_rad(-20.0), deg_to_rad(20.0)),
    }
}

/// A pushover: n from 1 down by `depth` (0.3 s down, 1 s held, 0.3 s up, from t = 0.5 s).
fn pushover(depth: f64) -> Schedule {
    Schedule::Dip(Dip {
        base: 1.0,
        depth,
        start_s: 0.5,
        down_s: 0.3,
        hold_s: 1.0,
        up_s: 0.3,
    })
}

/// Every step: time, Ω, shaft angle, lift, drag, airspeed.
#[derive(Default)]
struct Trace(Vec<[f64; 6]>);

impl Recorder for Trace {
    fn record(&mut self, _r: &Record) {}
    fn wants_records(&self) -> bool {
        false
    }
    fn wants_steps(&self) -> bool {
        true
    }
    fn step(&mut self, r: &Record) {
        let t = &r.evaluation.total;
        let (l, d) = wind_axes(
            t.thrust_n,
            t.h_force_n,
            r.inputs.sin_shaft_angle,
            r.inputs.cos_shaft_angle,
        );
        self.0.push([
            r.t_s,
            r.state[StateLayout::OMEGA],
            r.inputs.shaft_angle_rad,
            l,
            d,
            r.inputs.airspeed_m_s,
        ]);
    }
}

fn fly(
    model: &RotorModel,
    pilot: &LoadFactorPilot,
    mass_kg: f64,
    duration_s: f64,
    step_deg: f64,
) -> (SafetyMetrics, Vec<[f64; 6]>) {
    let om0 = rpm_to_rad_s(RPM0);
    let mut spec = SimulationSpec::for_rotor_speed(duration_s, om0).with_step(deg_to_rad(step_deg));
    spec.settle = Settle::Revolutions(10);
    let init = InitialConditions::uniform(model.blades(), om0, deg_to_rad(4.0));
    let limits = SafetyLimits {
        aircraft_mass_kg: Some(mass_kg),
        ..SafetyLimits::default()
    };
    let mut monitor = SafetyMonitor::new(model, limits, &SafetyRules::default());
    let mut trace = Trace::default();
    let mut feedback = PilotFeedback(pilot);
    let mut both = Both(&mut monitor, &mut trace);
    simulate(
        model,
        pilot,
        &init,
        &spec,
        &mut Both(&mut feedback, &mut both),
    )
    .expect("run");
    (monitor.finish(), trace.0)
}

/// Asked for n = 1 from its own trim, the pilot barely moves the stick:
/// every revolution's mean load factor within 0.5 % of 1 while the rotor
/// settles from 380 rpm towards its free autorotation.
#[test]
fn the_pilot_holds_the_trimmed_load_factor() {
    let (model, man, mass) = trimmed();
    let pilot = LoadFactorPilot::new(man, Schedule::Constant(1.0), mass, gains(), false);
    let (m, trace) = fly(&model, &pilot, mass, 3.0, 1.0);
    for r in &m.revolutions[3..] {
        let n = r.load_factor.unwrap();
        assert!((n - 1.0).abs() < 5e-3, "{r:?}");
    }
    let shaft: Vec<f64> = trace.iter().map(|s| s[2].to_degrees()).collect();
    let (lo, hi) = shaft
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    assert!(lo > 3.0 && hi < 5.0, "{lo} {hi}");
}

/// Asked for a pushover to n = 0.1, the pilot pushes the shaft forward (to
/// about −16°: the 6° collective keeps the rotor lifting); the
/// per-revolution mean load factor comes within 0.15 of the target during
/// the 1 s hold; the rotor slows. Halving the step changes the minimum
/// rotor speed by less than 0.01 rpm (the sampled loop converges).
#[test]
fn the_pilot_flies_a_pushover_and_converges_with_the_step() {
    let (model, man, mass) = trimmed();
    let run = |step_deg: f64| {
        let pilot = LoadFactorPilot::new(man.clone(), pushover(0.9), mass, gains(), false);
        fly(&model, &pilot, mass, 3.0, step_deg)
    };
    let (m, trace) = run(1.0);
    let (lo, _) = m.revolution_load_factor_range().unwrap();
    assert!(lo < 0.25 && lo > 0.0, "lowest revolution mean n = {lo}");
    let shaft_min = trace
        .iter()
        .map(|s| s[2])
        .fold(f64::INFINITY, f64::min)
        .to_degrees();
    assert!(shaft_min < 0.0, "the pilot pushed to {shaft_min}°");
    let rpm_min = m.rotor_speed_min.value * 30.0 / PI;
    assert!(rpm_min < RPM0 - 5.0, "{rpm_min}");
    let (fine, _) = run(0.5);
    let d = (fine.rotor_speed_min.value - m.rotor_speed_min.value).abs() * 30.0 / PI;
    assert!(
        d < 0.01,
        "minimum rotor speed moved by {d} rpm when the step halved"
    );
    let dn = (fine.revolution_load_factor_range().unwrap().0 - lo).abs();
    assert!(dn < 1e-3, "{dn}");
}

/// With the flight path computed, the airspeed and the path angle are the
/// point-mass equations integrated over the run's own lift and drag (an
/// independent trapezoidal integration of the recorded steps): the
/// aircraft dives and speeds up when unloaded.
#[test]
fn the_flight_path_obeys_the_point_mass_equations() {
    let (model, man, mass) = trimmed();
    let pilot = LoadFactorPilot::new(man, pushover(0.9), mass, gains(), true);
    let (_, trace) = fly(&model, &pilot, mass, 2.5, 1.0);
    let thrust = trace[0][4];
    let w = mass * G0_M_S2;
    let (mut v, mut gamma) = (trace[0][5], 0.0f64);
    let rates = |s: &[f64; 6], v: f64, gamma: f64| {
        (
            (thrust - s[4]) / mass - G0_M_S2 * gamma.sin(),
            (s[3] - w * gamma.cos()) / (mass * v),
        )
    };
    for k in 1..trace.len() {
        let h = trace[k][0] - trace[k - 1][0];
        let (a0, g0) = rates(&trace[k - 1], v, gamma);
        let (a1, g1) = rates(&trace[k], v + a0 * h, gamma + g0 * h);
        v += 0.5 * h * (a0 + a1);
        gamma += 0.5 * h * (g0 + g1);
    }
    let got = pilot.flight_path().unwrap();
    assert!(
        rel(got.airspeed_m_s, v) < 1e-3,
        "{} vs {v}",
        got.airspeed_m_s
    );
    assert!(
        (got.path_angle_rad - gamma).abs() < 1e-3,
        "{} vs {gamma}",
        got.path_angle_rad
    );
    assert!(
        got.path_angle_rad < deg_to_rad(-5.0),
        "a dive: γ = {}",
        got.path_angle_rad.to_degrees()
    );
    assert!(
        got.airspeed_m_s > trace[0][5] + 1.0,
        "speeding up: {}",
        got.airspeed_m_s
    );
}
