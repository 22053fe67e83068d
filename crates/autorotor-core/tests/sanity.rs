//! Physics sanity against the paper's numbers (`val_*`), the Glauert
//! residual at steady state, and regression values of our own (`regress_*`).

use crate::support::*;
use autorotor_core::aero::AeroModel;
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm, rpm_to_rad_s};
use autorotor_core::rotor_system::*;
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::*;

/// Keeps the last record's thrust and the rotor speed history.
#[derive(Default)]
struct Tail {
    t_s: Vec<f64>,
    omega: Vec<f64>,
    thrust_n: Vec<f64>,
    induced: Vec<f64>,
    glauert: Vec<f64>,
}
impl Recorder for Tail {
    fn record(&mut self, r: &Record) {
        self.t_s.push(r.t_s);
        self.omega.push(r.state[StateLayout::OMEGA]);
        self.thrust_n.push(r.evaluation.total.thrust_n);
        self.induced.push(r.state[StateLayout::INFLOW]);
        self.glauert.push(r.evaluation.glauert_residual_m2_s2);
    }
}

const V_30FT: f64 = 36.48; // μ = 0.2 at 380 rpm and α_s = 4° (docs/theory.md §11)

/// Niemi & Gowda 2011, Figs 13–14 initial condition: the 30 ft rotor at
/// α_s = 4°, θ0 = 6°, μ = 0.2 autorotates at 380 rpm with C_T = 0.005.
/// With the §12 NACA 0015-like section the free rotor released at 380 rpm
/// must settle within ±5 % in rpm and ±15 % in C_T (the tolerances of the
/// paper-reproduction report, issue 5); docs/theory.md §12 found ≈376 rpm and
/// C_T ≈ 0.0047. Settled: the revolution-mean rpm changes < 0.02 rpm in the last 5 s.
#[test]
fn val_paper_30ft_steady_autorotation() {
    let model = prototype_model(ModelOptions::default());
    let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(40.0, om0);
    spec.settle = Settle::Revolutions(10);
    let mut rec = Tail::default();
    let s = simulate(
        &model,
        &man,
        &InitialConditions::uniform(3, om0, 0.06),
        &spec,
        &mut rec,
    )
    .unwrap();
    // Revolution averages (Ω carries a 3/rev ripple of 0.16 rpm).
    let om = s.final_state[StateLayout::OMEGA];
    let rev_s = 2.0 * std::f64::consts::PI / om;
    let mean_over = |v: &[f64], t_end: f64| {
        let k: Vec<usize> = (0..rec.t_s.len())
            .filter(|&k| rec.t_s[k] >= t_end - rev_s && rec.t_s[k] < t_end)
            .collect();
        k.iter().map(|&k| v[k]).sum::<f64>() / k.len() as f64
    };
    let om_mean = mean_over(&rec.omega, 40.0);
    let rpm = rad_s_to_rpm(om_mean);
    let drift = rad_s_to_rpm((om_mean - mean_over(&rec.omega, 35.0)).abs());
    let t_mean = mean_over(&rec.thrust_n, 40.0);
    let r = model.rotor.radius_m;
    let ct = t_mean
        / (model.atmosphere.density_kg_m3 * model.rotor.disk_area_m2() * (om_mean * r).powi(2));
    let mu = V_30FT * deg_to_rad(4.0).cos() / (om_mean * r);
    eprintln!("30 ft rotor settles at {rpm:.2} rpm, C_T = {ct:.5}, μ = {mu:.4} (paper: 380 rpm, 0.005, 0.2)");
    assert!(
        drift < 0.02,
        "not settled: {drift} rpm change in the last 5 s"
    );
    assert!(rel(rpm, 380.0) < 0.05, "rpm {rpm}");
    assert!(rel(ct, 0.005) < 0.15, "C_T {ct}");
}

/// docs/theory.md §6: a converged steady state satisfies Glauert to 1e-8
/// (relative to T/(2ρA)) whichever inflow option is used. Pitt–Peters carries
/// the b/rev thrust ripple, so its residual is the revolution average
/// (smooth linear aerodynamics: the sampled average is spectrally exact);
/// quasi-static solves Glauert with the thrust averaged over 1/b rev.
#[test]
fn glauert_residual_at_steady_state() {
    let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
    let om = rpm_to_rad_s(376.0);
    for (inflow, linear) in [
        (InflowModel::PittPeters, true),
        (InflowModel::QuasiStatic, false),
    ] {
        let mut model = prototype_model(ModelOptions {
            rotor_speed_equation: RotorSpeedEquation::Fixed,
            inflow,
            ..ModelOptions::default()
        });
        if linear {
            model.aero = AeroModel::Linear {
                lift_slope_per_rad: 5.73,
                cd0: 0.01,
                reverse_flow_fix: false,
            };
        }
        let sys = RotorSystem::new(&model, &man);
        let mut spec = SimulationSpec::for_rotor_speed(2.0 * std::f64::consts::PI / om, om);
        spec.settle = Settle::Revolutions(40);
        let mut rec = Tail::default();
        simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om, 0.06),
            &spec,
            &mut rec,
        )
        .unwrap();
        let n = rec.t_s.len() - 1; // one revolution, endpoint excluded
        let t_mean = rec.thrust_n[..n].iter().sum::<f64>() / n as f64;
        let scale = sys.thrust_per_2rho_a(t_mean);
        let residual = match inflow {
            InflowModel::PittPeters => rec.glauert[..n].iter().sum::<f64>() / n as f64,
            _ => {
                // Glauert at the revolution-mean thrust and the (constant) v_i.
                let u = sys.inputs(0.0);
                sys.disk_flow(&u).glauert_residual(rec.induced[n], scale)
            }
        };
        eprintln!(
            "{inflow:?}: Glauert residual {:.2e} of T/(2ρA) = {scale:.3} m²/s²",
            residual / scale
        );
        assert!(
            (residual / scale).abs() <= 1e-8,
            "{inflow:?}: residual {residual:e} vs {scale}"
        );
    }
}

fn dip(depth_deg: f64, half_s: f64) -> Maneuver {
    Maneuver {
        shaft_angle_rad: Schedule::Dip(Dip {
            base: deg_to_rad(4.0),
            depth: deg_to_rad(depth_deg),
            start_s: 0.0,
            down_s: half_s,
            hold_s: 0.0,
            up_s: half_s,
        }),
        ..Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0))
    }
}

/// Our own results for the paper's two manoeuvres (docs/theory.md §12 shapes:
/// α_s = 4° − (d/2)(1 − cos 2πt/T)), starting at 380 rpm with the flapping
/// settled. Regression values from this implementation (2026-12-13), to
/// 0.05 rpm; docs/theory.md §12's reference implementation found 362.9 rpm
/// (Manoeuvre 1) and 330 rpm (Manoeuvre 2); the paper ≈365 and ≈335.
#[test]
fn regress_paper_manoeuvres_rpm_minima() {
    // The classic element with uniform inflow, as first pinned; then the
    // default (yawed flow, three-state inflow).
    for (options, want) in [
        (reference_options(), [363.970, 369.684, 331.183, 353.735]),
        (ModelOptions::default(), DEFAULT_MANOEUVRES),
    ] {
        paper_manoeuvres_rpm(options, want);
    }
}

const DEFAULT_MANOEUVRES: [f64; 4] = [363.455, 368.179, 330.328, 351.441];

fn paper_manoeuvres_rpm(options: ModelOptions, want: [f64; 4]) {
    let model = prototype_model(options);
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let run = |man: &Maneuver, duration: f64| {
        let mut spec = SimulationSpec::for_rotor_speed(duration, om0);
        spec.settle = Settle::Revolutions(20);
        simulate(&model, man, &init, &spec, &mut NullRecorder).unwrap()
    };
    let m1 = run(&dip(4.0, 1.0), 6.0);
    let m2 = run(&dip(8.0, 2.0), 8.0);
    let (min1, min2) = (
        rad_s_to_rpm(m1.rotor_speed_min.value),
        rad_s_to_rpm(m2.rotor_speed_min.value),
    );
    let (end1, end2) = (
        rad_s_to_rpm(m1.final_state[StateLayout::OMEGA]),
        rad_s_to_rpm(m2.final_state[StateLayout::OMEGA]),
    );
    eprintln!(
        "manoeuvre 1: min {min1:.4} rpm at {:.2} s, {end1:.4} rpm at 6 s; manoeuvre 2: min {min2:.4} rpm at {:.2} s, {end2:.4} rpm at 8 s",
        m1.rotor_speed_min.t_s, m2.rotor_speed_min.t_s
    );
    for (got, want, what) in [
        (min1, want[0], "manoeuvre 1 minimum"),
        (end1, want[1], "manoeuvre 1 at 6 s"),
        (min2, want[2], "manoeuvre 2 minimum"),
        (end2, want[3], "manoeuvre 2 at 8 s"),
    ] {
        assert!(
            (got - want).abs() < 0.05,
            "{what}: {got:.4} rpm, regression value {want}"
        );
    }
    // Shape: both recover towards the start after the dip; manoeuvre 2
    // stays well below it.
    assert!(end1 > min1 && end2 > min2 && end2 < 360.0);
}

/// docs/theory.md §12 reference implementation: the settled 30 ft rotor flaps
/// with (a0, a1, b1) ≈ (3.76°, 3.60°, 0.89°). Periodic state at 376 rpm (its
/// settled speed), to the quoted precision (±0.01°, +0.005° for rounding).
#[test]
fn reference_implementation_section_12_flap_harmonics() {
    let model = prototype_model(ModelOptions {
        rotor_speed_equation: RotorSpeedEquation::Fixed,
        ..reference_options()
    });
    let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
    let om = rpm_to_rad_s(376.0);
    let mut spec = SimulationSpec::for_rotor_speed(2.0 * std::f64::consts::PI / om, om);
    spec.settle = Settle::Revolutions(30);
    #[derive(Default)]
    struct Blade1(Vec<(f64, f64)>);
    impl Recorder for Blade1 {
        fn record(&mut self, r: &Record) {
            self.0
                .push((r.state[StateLayout::PSI], r.state[StateLayout::FLAP0]));
        }
    }
    let mut rec = Blade1::default();
    simulate(
        &model,
        &man,
        &InitialConditions::uniform(3, om, 0.06),
        &spec,
        &mut rec,
    )
    .unwrap();
    rec.0.pop();
    let h = autorotor_core::numerics::harmonics::flap_harmonics(&rec.0);
    let deg = |r: f64| r.to_degrees();
    eprintln!(
        "376 rpm: a0 {:.4}°, a1 {:.4}°, b1 {:.4}°",
        deg(h.a0),
        deg(h.a1),
        deg(h.b1)
    );
    for (got, want) in [(deg(h.a0), 3.76), (deg(h.a1), 3.60), (deg(h.b1), 0.89)] {
        assert!((got - want).abs() <= 0.015, "{got} vs {want}");
    }
}

/// docs/theory.md §12: the paper's simplified equations (F-simple + R-simple)
/// give nearly the same rpm history in Manoeuvre 1 (363.3 vs 362.9 rpm there):
/// the minima must agree within 1 rpm.
#[test]
fn simplified_equations_agree_in_manoeuvre_1() {
    let om0 = rpm_to_rad_s(380.0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let run = |flap_equation, rotor_speed_equation| {
        let model = prototype_model(ModelOptions {
            flap_equation,
            rotor_speed_equation,
            ..ModelOptions::default()
        });
        let mut spec = SimulationSpec::for_rotor_speed(4.0, om0);
        spec.settle = Settle::Revolutions(20);
        rad_s_to_rpm(
            simulate(&model, &dip(4.0, 1.0), &init, &spec, &mut NullRecorder)
                .unwrap()
                .rotor_speed_min
                .value,
        )
    };
    let full = run(FlapEquation::Full, RotorSpeedEquation::Full);
    let simple = run(FlapEquation::Simple, RotorSpeedEquation::Simple);
    eprintln!("manoeuvre 1 minimum: full {full:.3} rpm, simplified {simple:.3} rpm");
    assert!((full - simple).abs() < 1.0);
}

/// The 30 ft rotor with the Sandia SAND80-2114 NACA 0015 tables (Re 3.6e5–5e6,
/// mirrored from 0–180°) instead of the §12 polar: the whole table pipeline
/// (CSV → mirror → α and ln Re interpolation → simulation). Regression value
/// of ours (2026-12-13), ±0.1 rpm: 403.7 rpm with the classic element, 6 %
/// above the paper's 380 — the Sandia section's lower drag (cd0 0.0070 vs
/// ≈0.0085) spins the rotor faster (classic element, uniform inflow); with the
/// default model (yawed flow, three-state inflow) the value in the test.
#[test]
fn regress_30ft_with_sandia_naca0015_tables() {
    use autorotor_core::airfoil::{csv, AirfoilTable, Section};
    let dir = sandia_dir();
    let mut polars = vec![];
    for re in [360_000.0, 700_000.0, 1_000_000.0, 2_000_000.0, 5_000_000.0] {
        polars.extend(
            csv::load_polars(&dir.join(format!("naca0015_Re{}.csv", re as u64)), Some(re)).unwrap(),
        );
    }
    let table = AirfoilTable::new("naca0015", polars, true).unwrap();
    for (options, want) in [
        (reference_options(), 403.70),
        (ModelOptions::default(), 402.75),
    ] {
        let mut model = prototype_model(options);
        model.aero = AeroModel::Section(Section::Table(table.clone()));
        let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
        let om0 = rpm_to_rad_s(380.0);
        let mut spec = SimulationSpec::for_rotor_speed(40.0, om0);
        spec.settle = Settle::Revolutions(10);
        let s = simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om0, 0.06),
            &spec,
            &mut NullRecorder,
        )
        .unwrap();
        let rpm = rad_s_to_rpm(s.final_state[StateLayout::OMEGA]);
        eprintln!(
            "30 ft rotor with Sandia NACA 0015 (yawed flow {}, {:?}): {rpm:.2} rpm",
            options.yawed_flow, options.inflow
        );
        assert!((rpm - want).abs() < 0.1, "{rpm} vs {want}");
    }
}

/// docs/theory.md §12 reference implementation: the 6 ft rotor (V = 32 ft/s,
/// α_s = 17.5°, θ0 = 3°) decelerates from 76 rad/s to 61 rad/s in 9 s with the
/// c_d0 = 0.012 polar — qualitatively the paper's Fig. 11. Quoted to 2
/// figures, so ±0.6 rad/s.
#[test]
fn reference_implementation_section_12_6ft_deceleration() {
    let p = autorotor_core::model::presets::find("lock-townend-6ft").unwrap();
    let model = RotorModel::new(
        p.rotor,
        AeroModel::Section(autorotor_core::airfoil::Section::Parametric(p.section)),
        autorotor_core::model::atmosphere::Atmosphere::sea_level(),
        reference_options(),
    );
    let man = Maneuver::steady(
        deg_to_rad(17.5),
        32.0 * autorotor_core::model::units::M_PER_FT,
        p.collective_rad,
    );
    let mut spec = SimulationSpec::for_rotor_speed(9.0, 76.0);
    spec.settle = Settle::Revolutions(10);
    let s = simulate(
        &model,
        &man,
        &InitialConditions::uniform(4, 76.0, 0.05),
        &spec,
        &mut NullRecorder,
    )
    .unwrap();
    let end = s.final_state[StateLayout::OMEGA];
    eprintln!("6 ft rotor: 76 → {end:.2} rad/s in 9 s");
    assert!((end - 61.0).abs() < 0.6, "{end}");
    assert!(
        s.rotor_speed_max.value <= 76.0 + 1e-9,
        "decelerates throughout"
    );
}

/// docs/theory.md §3.5: a blade thrown past |β| = 90° has left the model's
/// domain (it folds against the hub). The run stops with the typed domain
/// event, giving the blade, its flap angle and the state; the offending state
/// is the last record. Released at 85° flap with 2200 °/s upward, the 30 ft
/// blade passes 90° within a few steps.
#[test]
fn blade_fold_stops_the_run_with_a_domain_event() {
    let model = prototype_model(ModelOptions::default());
    let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let spec = SimulationSpec::for_rotor_speed(0.05, om0);
    let mut init = InitialConditions::uniform(3, om0, deg_to_rad(85.0));
    init.flap_rate_rad_s = vec![deg_to_rad(2200.0); 3];
    let mut rec = Tail::default();
    let err = simulate(&model, &man, &init, &spec, &mut rec).unwrap_err();
    let SimulationError::BladeFolded {
        t_s,
        blade,
        flap_deg,
        rotor_speed_rad_s,
        ..
    } = err
    else {
        panic!("expected BladeFolded, got {err:?}");
    };
    assert!((1..=3).contains(&blade), "{blade}");
    assert!(
        flap_deg.abs() >= 90.0 && flap_deg.abs() < 95.0,
        "{flap_deg}"
    );
    assert!(t_s > 0.0 && t_s < 0.05, "{t_s}");
    assert!(rotor_speed_rad_s.is_finite());
    assert_eq!(
        rec.t_s.last().copied(),
        Some(t_s),
        "the last record is the fold"
    );
    assert!(err.to_string().contains("folded"), "{err}");
}
