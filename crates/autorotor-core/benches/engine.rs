//! Hot-path benchmarks (divan): one right-hand-side evaluation, one rotor
//! revolution, and the 6 s Fig 14-like manoeuvre of the 30 ft rotor at
//! Δψ = 1°, and the analyses at the configuration defaults (docs/theory.md
//! §8.7). Run with `cargo bench -p autorotor-core`.

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::{AirfoilTable, ParametricAirfoil, PolarAtRe, Section};
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::presets;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
use autorotor_core::numerics::integrate::{OdeSystem, Rk4};
use autorotor_core::rotor_system::{Maneuver, ModelOptions, RotorModel, RotorSystem, StateLayout};
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::{simulate, InitialConditions, NullRecorder, SimulationSpec};
use autorotor_core::steady::SpeedRange;
use divan::black_box;

fn main() {
    divan::main();
}

fn model(section: Section) -> RotorModel {
    let p = presets::find("prototype-30ft").unwrap();
    RotorModel::new(
        p.rotor,
        AeroModel::Section(section),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    )
}

/// A 2-Re, 1°-spaced 360° table built from the parametric section.
fn table() -> Section {
    let par = ParametricAirfoil::default();
    let polars = [1e6, 3e6]
        .iter()
        .map(|&re| {
            let alpha_rad: Vec<f64> = (-180..=180).map(|d| deg_to_rad(d as f64)).collect();
            let c: Vec<_> = alpha_rad.iter().map(|&a| par.coefficients(a)).collect();
            let scale = if re > 2e6 { 0.95 } else { 1.0 };
            PolarAtRe {
                reynolds: re,
                cl: c.iter().map(|c| c.cl).collect(),
                cd: c.iter().map(|c| c.cd * scale).collect(),
                cm: vec![0.0; alpha_rad.len()],
                alpha_rad,
            }
        })
        .collect();
    Section::Table(AirfoilTable::new("bench", polars, false).unwrap())
}

fn fig14() -> Maneuver {
    Maneuver {
        shaft_angle_rad: Schedule::Dip(Dip {
            base: deg_to_rad(4.0),
            depth: deg_to_rad(8.0),
            start_s: 0.5,
            down_s: 2.0,
            hold_s: 0.0,
            up_s: 2.0,
        }),
        ..Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0))
    }
}

/// The 6 s Fig. 14-like manoeuvre from 380 rpm, timed.
fn bench_fig14(bencher: divan::Bencher, m: &RotorModel) {
    let man = fig14();
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let spec = SimulationSpec::for_rotor_speed(6.0, om0);
    bencher.bench_local(|| {
        simulate(m, &man, &init, &spec, &mut NullRecorder)
            .unwrap()
            .steps
    });
}

fn state(m: &RotorModel) -> Vec<f64> {
    let mut x = vec![0.0; m.state_len()];
    x[StateLayout::OMEGA] = rpm_to_rad_s(380.0);
    x[StateLayout::INFLOW] = 2.1;
    for n in 0..3 {
        x[StateLayout::FLAP0 + n] = 0.06 + 0.01 * n as f64;
        x[StateLayout::FLAP0 + 3 + n] = 0.3;
    }
    x
}

/// The model of a bench argument: "parametric" or "table" at the default
/// quadrature (24 + 6 stations, padded to 32), or either with " 16" appended
/// for 16 stations (12 + 4, two chunks of 8: the target size).
fn model_named(arg: &str) -> RotorModel {
    let (section, sixteen) = match arg.strip_suffix(" 16") {
        Some(s) => (s, true),
        None => (arg, false),
    };
    let m = model(if section == "table" {
        table()
    } else {
        Section::Parametric(ParametricAirfoil::default())
    });
    if sixteen {
        m.with_quadrature(12, 4)
    } else {
        m
    }
}

#[divan::bench(args = ["parametric", "table", "parametric 16", "table 16"])]
fn rhs_evaluation(bencher: divan::Bencher, section: &str) {
    let m = model_named(section);
    let man = fig14();
    let sys = RotorSystem::new(&m, &man);
    let x = state(&m);
    let mut dx = vec![0.0; x.len()];
    bencher.bench_local(|| sys.rhs(black_box(0.7), black_box(&x), &mut dx));
}

#[divan::bench(args = ["parametric", "table", "parametric 16", "table 16"])]
fn one_revolution(bencher: divan::Bencher, section: &str) {
    let m = model_named(section);
    let man = fig14();
    let sys = RotorSystem::new(&m, &man);
    let x0 = state(&m);
    let h = deg_to_rad(1.0) / x0[StateLayout::OMEGA];
    let mut rk = Rk4::new(sys.dim());
    bencher.bench_local(|| {
        let mut x = x0.clone();
        for k in 0..360 {
            rk.step(&sys, k as f64 * h, h, &mut x);
        }
        black_box(x)
    });
}

#[divan::bench(args = ["parametric", "table"], sample_count = 10)]
fn fig14_manoeuvre_6s(bencher: divan::Bencher, section: &str) {
    let m = model(if section == "table" {
        table()
    } else {
        Section::Parametric(ParametricAirfoil::default())
    });
    bench_fig14(bencher, &m);
}

/// One periodic trim at 376 rpm from a flat rotor (cold start).
#[divan::bench(sample_count = 20)]
fn periodic_trim_cold(bencher: divan::Bencher) {
    use autorotor_core::steady::trim::{TrimOptions, Trimmer};
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    bencher.bench_local(|| {
        let mut t = Trimmer::new(&m, &man, TrimOptions::default());
        t.trim(rpm_to_rad_s(376.0), None)
            .unwrap()
            .averages
            .net_torque_nm
    });
}

/// Free autorotation trim: a 10-point torque scan over 300–450 rpm and the
/// refinement of its stable root.
#[divan::bench(sample_count = 10)]
fn autorotation_trim_30ft(bencher: divan::Bencher) {
    use autorotor_core::steady::equilibria::{autorotation_trim, EquilibriumOptions};
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    bencher.bench_local(|| {
        autorotation_trim(
            &m,
            &man,
            SpeedRange::from_rpm(300.0, 450.0, 10).unwrap(),
            EquilibriumOptions::default(),
        )
        .unwrap()
        .omega_rad_s
    });
}

/// The paper's Table 3 map: the 3 ft model (shipped NACA 0012, c_d,min
/// raised to 0.016) at V = 60 ft/s, θ0 = 0°, 1°, 2° × 40 shaft angles from
/// 24° to 0°, each with all its equilibria in 150–3000 rpm
/// ([`autorotor_core::steady::map::shaft_angle_map`]). On two threads: each
/// collective's sweep is split at mid-range into two sweeps (each warm-started
/// along its own angles), three per thread.
#[divan::bench(sample_count = 10)]
fn table3_map_3x40(bencher: divan::Bencher) {
    use autorotor_core::steady::map::{shaft_angle_map, MapOptions};
    let p = presets::find("model-3ft").unwrap();
    let section = p.shipped_section().unwrap();
    let offset = match &section {
        Section::Table(t) => 0.016 - t.minimum_drag(1.5e5),
        Section::Parametric(_) | Section::Custom(_) => 0.0,
    };
    let m = RotorModel::new(
        p.rotor,
        AeroModel::Section(section.with_drag_offset(offset).unwrap()),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    let options = MapOptions::new(SpeedRange::from_rpm(150.0, 3000.0, 16).unwrap());
    let angles: Vec<f64> = (0..40)
        .map(|k| deg_to_rad(24.0 - 24.0 * k as f64 / 39.0))
        .collect();
    let (upper, lower) = angles.split_at(20);
    let map = |theta0_deg: f64, angles: &[f64]| {
        let man = Maneuver::steady(0.0, 60.0 * 0.3048, deg_to_rad(theta0_deg));
        shaft_angle_map(&m, &man, angles, &options).unwrap().len()
    };
    // The lower halves (the fold, slow rotors) cost more: each thread gets
    // upper and lower halves in turn.
    let a = || map(0.0, upper) + map(1.0, lower) + map(2.0, upper);
    let b = || map(0.0, lower) + map(1.0, upper) + map(2.0, lower);
    bencher.bench_local(|| {
        std::thread::scope(|s| {
            let other = s.spawn(b);
            a() + other.join().unwrap()
        })
    });
}

/// The model choices' cost (parametric section): "classic" (no yawed flow,
/// uniform inflow), "yawed" (yawed flow, uniform inflow), "default" (yawed
/// flow, three-state inflow).
fn options_named(name: &str) -> ModelOptions {
    use autorotor_core::inflow::InflowModel;
    let (yawed_flow, inflow) = match name {
        "classic" => (false, InflowModel::PittPeters),
        "yawed" => (true, InflowModel::PittPeters),
        _ => (true, InflowModel::PittPetersHarmonic),
    };
    ModelOptions {
        yawed_flow,
        inflow,
        ..ModelOptions::default()
    }
}

#[divan::bench(args = ["classic", "yawed", "default"])]
fn rhs_by_model(bencher: divan::Bencher, name: &str) {
    let mut m = model(Section::Parametric(ParametricAirfoil::default()));
    m.options = options_named(name);
    let man = fig14();
    let sys = RotorSystem::new(&m, &man);
    let x = state(&m);
    let mut dx = vec![0.0; x.len()];
    bencher.bench_local(|| sys.rhs(black_box(0.7), black_box(&x), &mut dx));
}

#[divan::bench(args = ["classic", "yawed", "default"], sample_count = 10)]
fn fig14_by_model(bencher: divan::Bencher, name: &str) {
    let mut m = model(Section::Parametric(ParametricAirfoil::default()));
    m.options = options_named(name);
    bench_fig14(bencher, &m);
}

/// The Fig. 14-like manoeuvre judged as every run is (the safety monitor
/// evaluating the loads at every step): one point of an envelope map.
#[divan::bench(sample_count = 10)]
fn fig14_with_safety_monitor(bencher: divan::Bencher) {
    use autorotor_core::safety::{SafetyLimits, SafetyMonitor, SafetyRules};
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = fig14();
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let spec = SimulationSpec::for_rotor_speed(6.0, om0);
    bencher.bench_local(|| {
        let mut monitor = SafetyMonitor::new(&m, SafetyLimits::default(), &SafetyRules::default());
        simulate(&m, &man, &init, &spec, &mut monitor).unwrap();
        monitor.finish().rotor_speed_min.value
    });
}

/// A 6 s pushover to 0.1 g flown by the load-factor pilot along its flight
/// path (docs/theory.md §20), with the safety monitor.
#[divan::bench(sample_count = 10)]
fn pilot_pushover_6s(bencher: divan::Bencher) {
    use autorotor_core::pilot::{LoadFactorPilot, PilotFeedback, PilotGains};
    use autorotor_core::safety::{SafetyLimits, SafetyMonitor, SafetyRules};
    use autorotor_core::simulate::Both;
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let spec = SimulationSpec::for_rotor_speed(6.0, om0);
    let gains = PilotGains {
        proportional_rad: deg_to_rad(20.0),
        integral_rad_s: deg_to_rad(80.0),
        response_rad_s: 2.0 * std::f64::consts::PI * 2.0,
        damping_ratio: 0.7,
        feel_lag_s: 0.1,
        shaft_angle_range_rad: (deg_to_rad(-30.0), deg_to_rad(30.0)),
    };
    let target = Schedule::Dip(Dip {
        base: 1.0,
        depth: 0.9,
        start_s: 0.5,
        down_s: 0.3,
        hold_s: 1.0,
        up_s: 0.3,
    });
    bencher.bench_local(|| {
        let pilot = LoadFactorPilot::new(man.clone(), target.clone(), 1270.0, gains, true);
        let limits = SafetyLimits {
            aircraft_mass_kg: Some(1270.0),
            ..SafetyLimits::default()
        };
        let mut monitor = SafetyMonitor::new(&m, limits, &SafetyRules::default());
        let mut feedback = PilotFeedback(&pilot);
        simulate(
            &m,
            &pilot,
            &init,
            &spec,
            &mut Both(&mut feedback, &mut monitor),
        )
        .unwrap();
        monitor.finish().rotor_speed_min.value
    });
}

/// The azimuth step of the configuration defaults for a prescribed run and
/// the steady analyses (docs/theory.md §8.7; the model's 22 + 2 stations are
/// the core's default already).
fn default_step_rad() -> f64 {
    deg_to_rad(4.0)
}

/// One point of an envelope map at the configuration defaults: the 6 s
/// Fig. 14-like pushover of the 30 ft rotor (Δψ = 4°, 22 + 2 stations),
/// settled to its periodic state, judged by the safety monitor. A 30 × 30
/// map is 900 of these.
#[divan::bench(sample_count = 20)]
fn envelope_point_6s_at_defaults(bencher: divan::Bencher) {
    use autorotor_core::safety::{SafetyLimits, SafetyMonitor, SafetyRules};
    use autorotor_core::simulate::Settle;
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = fig14();
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let mut spec = SimulationSpec::for_rotor_speed(6.0, om0).with_step(default_step_rad());
    spec.settle = Settle::Periodic { fallback_revs: 20 };
    bencher.bench_local(|| {
        let mut monitor = SafetyMonitor::new(&m, SafetyLimits::default(), &SafetyRules::default());
        simulate(&m, &man, &init, &spec, &mut monitor).unwrap();
        monitor.finish().rotor_speed_min.value
    });
}

/// The free autorotation trim of examples/autorotation.toml at the
/// configuration defaults: 21 scan speeds over 200–600 rpm, searched from the
/// top down (docs/theory.md §8.4).
#[divan::bench(sample_count = 20)]
fn free_trim_at_defaults(bencher: divan::Bencher) {
    use autorotor_core::steady::equilibria::{autorotation_trim, EquilibriumOptions};
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let mut options = EquilibriumOptions::default();
    options.trim.step_rad = default_step_rad();
    bencher.bench_local(|| {
        autorotation_trim(
            &m,
            &man,
            SpeedRange::from_rpm(200.0, 600.0, 21).unwrap(),
            options,
        )
        .unwrap()
        .omega_rad_s
    });
}

/// `autorotor hump examples/autorotation.toml` at the configuration
/// defaults: the torque curve over 21 speeds, every equilibrium refined and
/// the jump near stall located on cold trims (docs/theory.md §8.4).
#[divan::bench(sample_count = 10)]
fn hump_at_defaults(bencher: divan::Bencher) {
    use autorotor_core::steady::equilibria::{hump_speed, EquilibriumOptions, TorqueAnalysis};
    let m = model(Section::Parametric(ParametricAirfoil::default()));
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let mut options = EquilibriumOptions::default();
    options.trim.step_rad = default_step_rad();
    let speeds = SpeedRange::from_rpm(200.0, 600.0, 21)
        .unwrap()
        .speeds_rad_s();
    bencher.bench_local(|| {
        let mut a = TorqueAnalysis::new(&m, &man, options);
        let curve = a.torque_curve(&speeds);
        let eqs = a.equilibria(&curve).unwrap();
        hump_speed(&eqs).map(|e| e.omega_rad_s)
    });
}
