//! The safety monitor (docs/theory.md §18) against what the history of the
//! same run says, step by step, and against the periodic trim.

use crate::support::{prototype_model, reference_options, rel};
use autorotor_core::model::rotor::FlapStops;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s, G0_M_S2};
use autorotor_core::rotor_system::{
    Evaluation, Inputs, Maneuver, ModelOptions, RotorModel, RotorSpeedEquation, StateLayout,
};
use autorotor_core::safety::{SafetyLimits, SafetyMetrics, SafetyMonitor, SafetyRules, StopKind};
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::{
    simulate, Both, InitialConditions, Record, Recorder, Settle, SimulationSpec,
};
use autorotor_core::steady::trim::{TrimOptions, Trimmer};
use std::f64::consts::PI;

/// One step of a run: time, state, inputs, evaluation.
type Step = (f64, Vec<f64>, Inputs, Evaluation);

/// Every step of a run.
#[derive(Default)]
struct Steps(Vec<Step>);

impl Recorder for Steps {
    fn record(&mut self, r: &Record) {
        self.0
            .push((r.t_s, r.state.to_vec(), r.inputs, r.evaluation.clone()));
    }
}

/// The Fig-14-like manoeuvre: 380 rpm, V = 36.48 m/s, θ0 = 6°, a cosine
/// dip of the shaft from 4° by `depth_deg` (down 2 s, up 2 s from t = 0.5 s).
fn dip(depth_deg: f64) -> Maneuver {
    let mut man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    man.shaft_angle_rad = Schedule::Dip(Dip {
        base: deg_to_rad(4.0),
        depth: deg_to_rad(depth_deg),
        start_s: 0.5,
        down_s: 2.0,
        hold_s: 0.0,
        up_s: 2.0,
    });
    man
}

/// Run `model` through `man` for `duration_s` with the monitor and a full
/// history side by side.
fn run(
    model: &RotorModel,
    man: &Maneuver,
    duration_s: f64,
    limits: SafetyLimits,
) -> (SafetyMetrics, Vec<Step>) {
    let om0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(duration_s, om0);
    spec.settle = Settle::Revolutions(10);
    let init = InitialConditions::uniform(model.blades(), om0, deg_to_rad(4.0));
    let mut steps = Steps::default();
    let mut monitor = SafetyMonitor::new(model, limits, &SafetyRules::default());
    simulate(
        model,
        man,
        &init,
        &spec,
        &mut Both(&mut steps, &mut monitor),
    )
    .expect("run");
    (monitor.finish(), steps.0)
}

/// Per-revolution means of a periodic state at fixed Ω are the trim's
/// revolution averages: the rotor speed exactly, lift, C_T and μ to the
/// difference between the two quadratures (1e-4).
#[test]
fn revolution_means_of_the_periodic_state_are_the_trims_averages() {
    let model = prototype_model(ModelOptions {
        rotor_speed_equation: RotorSpeedEquation::Fixed,
        ..reference_options()
    });
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let omega = rpm_to_rad_s(380.0);
    let trim = Trimmer::new(&model, &man, TrimOptions::default())
        .trim(omega, None)
        .expect("trim");
    let mass_kg = 700.0;
    let limits = SafetyLimits {
        aircraft_mass_kg: Some(mass_kg),
        ..SafetyLimits::default()
    };
    let mut init = InitialConditions::uniform(model.blades(), omega, 0.0);
    let layout = model.layout();
    let view = layout.view(&trim.state);
    for n in 0..model.blades() {
        init.flap_rad[n] = view.flap_rad(n);
        init.flap_rate_rad_s[n] = view.flap_rate_rad_s(n);
    }
    init.induced_velocity_m_s = Some(view.induced_velocity_m_s());
    let spec = SimulationSpec::for_rotor_speed(5.0 * 2.0 * PI / omega + 1e-3, omega);
    let mut monitor = SafetyMonitor::new(&model, limits, &SafetyRules::default());
    simulate(&model, &man, &init, &spec, &mut monitor).expect("run");
    let m = monitor.finish();
    assert_eq!(m.revolutions.len(), 5, "{:?}", m.revolutions);
    let a = &trim.averages;
    for (k, r) in m.revolutions.iter().enumerate() {
        assert!(rel(r.rotor_speed_rad_s, omega) < 1e-12, "{r:?}");
        assert!(
            rel(r.end_t_s - r.start_t_s, 2.0 * PI / omega) < 1e-9,
            "revolution {k}: {r:?}"
        );
        assert!(
            rel(r.lift_n, a.lift_n) < 1e-4,
            "revolution {k}: {} vs {}",
            r.lift_n,
            a.lift_n
        );
        assert!(
            rel(r.c_t, a.c_t) < 1e-4,
            "revolution {k}: {} vs {}",
            r.c_t,
            a.c_t
        );
        assert!(
            rel(r.mu, a.mu) < 1e-9,
            "revolution {k}: {} vs {}",
            r.mu,
            a.mu
        );
        let n = r.load_factor.expect("with a mass");
        assert!(rel(n, a.lift_n / (mass_kg * G0_M_S2)) < 1e-4, "{n}");
    }
    // The instantaneous load factor ripples about the mean (3/rev).
    let (lo, hi) = (
        m.load_factor_min.unwrap().value,
        m.load_factor_max.unwrap().value,
    );
    let mean = a.lift_n / (mass_kg * G0_M_S2);
    assert!(lo < mean && mean < hi, "{lo} {mean} {hi}");
    assert!(m.contacts.is_empty());
    assert_eq!(m.recovery.recovery_time_s(), Some(0.0));
}

/// Rotor-speed extremes, the time below a limit and the recovery, each
/// against a plain pass over the history of the same run.
#[test]
fn rotor_speed_margins_and_recovery_agree_with_the_history() {
    let model = prototype_model(reference_options());
    let limits = SafetyLimits {
        min_rotor_speed_rad_s: Some(rpm_to_rad_s(360.0)),
        max_rotor_speed_rad_s: Some(rpm_to_rad_s(385.0)),
        ..SafetyLimits::default()
    };
    let (m, steps) = run(&model, &dip(5.0), 12.0, limits);
    let omega: Vec<(f64, f64)> = steps
        .iter()
        .map(|(t, x, _, _)| (*t, x[StateLayout::OMEGA]))
        .collect();
    let (t_min, w_min) = omega
        .iter()
        .copied()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert_eq!(
        (m.rotor_speed_min.t_s, m.rotor_speed_min.value),
        (t_min, w_min)
    );
    let lim = rpm_to_rad_s(360.0);
    assert_eq!(m.min_rotor_speed_margin_rad_s(), Some(w_min - lim));
    // Where the rotor speed passed `level` in step i (linear in the step).
    let cross = |i: usize, level: f64| {
        let ((t0, w0), (t1, w1)) = (omega[i - 1], omega[i]);
        t0 + (level - w0) / (w1 - w0) * (t1 - t0)
    };
    // Time below the limit: from each downward to the next upward passage
    // (the 3/rev ripple makes several near the limit).
    let mut below = 0.0;
    let mut since = None;
    for i in 1..omega.len() {
        match (omega[i - 1].1 < lim, omega[i].1 < lim, since) {
            (false, true, None) => since = Some(cross(i, lim)),
            (true, false, Some(t0)) => {
                below += cross(i, lim) - t0;
                since = None;
            }
            _ => {}
        }
    }
    assert!(since.is_none(), "back above the limit at the end");
    let got = m.time_below_min_rotor_speed_s.unwrap();
    assert!((got - below).abs() < 1e-9, "{got} vs {below}");
    assert!(below > 4.0, "{below}");
    // Recovery to 95 % of the initial speed: the first passage down, the
    // last passage up.
    let thr = 0.95 * omega[0].1;
    assert_eq!(m.recovery.threshold_rad_s, thr);
    let first = (1..omega.len())
        .find(|&i| omega[i].1 < thr)
        .expect("falls below 95 %");
    let back = (1..omega.len())
        .rev()
        .find(|&i| omega[i - 1].1 < thr && omega[i].1 >= thr)
        .expect("recovers");
    let fell = m.recovery.fell_below_at_s.unwrap();
    let rec = m.recovery.recovered_at_s.unwrap();
    assert!((fell - cross(first, thr)).abs() < 1e-12, "{fell}");
    assert!((rec - cross(back, thr)).abs() < 1e-12, "{rec}");
    assert!(
        fell > 0.5 && rec > t_min && rec < 12.0,
        "{fell} {t_min} {rec}"
    );
    assert_eq!(m.recovery.recovery_time_s(), Some(rec - fell));
    // The rotor never exceeded 385 rpm: no time above, positive margin.
    assert_eq!(m.time_above_max_rotor_speed_s, Some(0.0));
    assert!(m.max_rotor_speed_margin_rad_s().unwrap() > 0.0);
    // The slowest revolution's mean lies between the extremes.
    let slow = m.slowest_revolution().unwrap();
    assert!(slow.rotor_speed_rad_s > w_min && slow.rotor_speed_rad_s < omega[0].1);
    assert!(
        slow.start_t_s <= t_min + 0.5 && slow.end_t_s >= t_min - 0.5,
        "{slow:?} {t_min}"
    );
}

/// A run that reaches a flap stop: each contact's blade, start and end
/// against the first and last steps of the history beyond the stop, and
/// its peak moment against the stop law at those steps.
#[test]
fn stop_contacts_name_the_blade_and_the_time() {
    let mut model = prototype_model(reference_options());
    model.rotor.flap_stops = None;
    // Where the blades go without stops, then a droop stop 0.3° above the
    // lowest flap angle, which only the deepest part of the dip reaches.
    let (free, _) = run(&model, &dip(8.0), 6.0, SafetyLimits::default());
    let lowest = free
        .flap_min
        .iter()
        .map(|e| e.value)
        .fold(f64::INFINITY, f64::min);
    let stops = FlapStops {
        up_rad: deg_to_rad(25.0),
        down_rad: lowest + deg_to_rad(0.3),
        stiffness_nm_rad: 2.0e5,
        damping_nm_s_rad: 500.0,
    };
    model.rotor.flap_stops = Some(stops);
    let (m, steps) = run(&model, &dip(8.0), 6.0, SafetyLimits::default());
    assert!(!m.contacts.is_empty());
    let layout = model.layout();
    // The contact intervals of each blade in the history.
    let mut expected = Vec::new();
    for n in 0..model.blades() {
        let beyond: Vec<bool> = steps
            .iter()
            .map(|(_, x, _, _)| layout.view(x).flap_rad(n) < stops.down_rad)
            .collect();
        let mut k = 0;
        while k < steps.len() {
            if !beyond[k] {
                k += 1;
                continue;
            }
            let start = k;
            while k < steps.len() && beyond[k] {
                k += 1;
            }
            let peak = (start..k)
                .map(|j| {
                    let v = layout.view(&steps[j].1);
                    stops.moment_nm(v.flap_rad(n), v.flap_rate_rad_s(n)).abs()
                })
                .fold(0.0, f64::max);
            expected.push((n + 1, start, k, peak));
        }
    }
    expected.sort_by(|a, b| steps[a.1].0.total_cmp(&steps[b.1].0));
    assert_eq!(m.contacts.len(), expected.len(), "{:?}", m.contacts);
    for (c, (blade, start, end, peak)) in m.contacts.iter().zip(&expected) {
        assert_eq!(c.stop, StopKind::FlapDown);
        assert_eq!(c.blade, *blade, "{c:?}");
        // The contact began within the step that went beyond the stop…
        assert!(
            c.start_t_s > steps[start - 1].0 && c.start_t_s <= steps[*start].0,
            "{c:?} vs step {start}"
        );
        // … and ended within the step that came back.
        let end_t = c.end_t_s.expect("ended");
        assert!(end_t > steps[end - 1].0 && end_t <= steps[*end].0, "{c:?}");
        assert!(rel(c.peak_moment_nm, *peak) < 1e-12, "{c:?} {peak}");
        assert!(c.peak_angle_rad < stops.down_rad);
        // The blade's azimuth when the contact began, in [0, 2π).
        let psi = c.start_azimuth_rad;
        assert!((0.0..2.0 * PI).contains(&psi), "{psi}");
    }
    let (margin, kind) = m.stop_margin_rad().unwrap();
    assert!(
        margin < 0.0 && kind == StopKind::FlapDown,
        "{margin} {kind:?}"
    );
}
