//! Trim and equilibria (issue 3): the §10.2 autorotation oracle, trim
//! residuals, trim against long free simulations, and the hump speed of the
//! 6 ft rotor at the paper's Fig. 11/12 conditions.

use crate::support::*;
use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::presets;
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm, rpm_to_rad_s, M_PER_FT};
use autorotor_core::numerics::harmonics::flap_harmonics;
use autorotor_core::oracle;
use autorotor_core::rotor_system::*;
use autorotor_core::simulate::*;
use autorotor_core::steady::equilibria::*;
use autorotor_core::steady::trim::{TrimOptions, Trimmer};
use autorotor_core::steady::SpeedRange;
use std::f64::consts::PI;

const V_30FT: f64 = 36.48;

fn six_ft() -> (RotorModel, Maneuver) {
    let p = presets::find("lock-townend-6ft").unwrap();
    let model = RotorModel::new(
        p.rotor,
        AeroModel::Section(Section::Parametric(p.section)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    (
        model,
        Maneuver::steady(deg_to_rad(17.5), 32.0 * M_PER_FT, p.collective_rad),
    )
}

/// Typical torque scale ρA(ΩR)²R·σ·c_d0/8 with c_d0 = 0.01 (profile torque).
fn torque_scale(model: &RotorModel, omega: f64) -> f64 {
    let r = &model.rotor;
    model.atmosphere.density_kg_m3
        * r.disk_area_m2()
        * (omega * r.radius_m).powi(2)
        * r.radius_m
        * r.solidity()
        * 0.01
        / 8.0
}

/// §10.2 autorotation oracle, linear small-angle mode (ξ = x_c = 0, B = 0.97,
/// γ = 5.75, θ = 4°, a = 5.73, c_d0 = 0.01): at the shaft angle the closed form
/// predicts for μ = 0.25, the free autorotation trim (Ω and Glauert inflow
/// both found) must land on the closed-form (μ, λ) curve: λ(μ*) within 1 %
/// (the first-harmonic closed form's own accuracy, as in the oracle test of
/// the fixed-λ root) and μ* within 1 % of 0.25.
#[test]
fn autorotation_trim_matches_closed_form_oracle() {
    let rotor = OracleRotor {
        tip_loss: 0.97,
        ..OracleRotor::textbook(5.75)
    };
    let mut model = rotor.linear_model(0.0, false, 0.01);
    model.options.inflow = InflowModel::QuasiStatic;
    model.options.rotor_speed_equation = RotorSpeedEquation::Full;
    let (gamma, theta, mu, cd0) = (5.75, deg_to_rad(4.0), 0.25, 0.01);
    let sigma = model.rotor.solidity();
    let lambda = oracle::autorotation_inflow_roots(gamma, 5.73, cd0, theta, mu, 0.97)
        .into_iter()
        .find(|&l| l > 0.0)
        .unwrap();
    let ct = sigma * oracle::rotor_coefficients(gamma, 5.73, cd0, theta, lambda, mu, 0.97).0;
    let alpha = oracle::shaft_angle_from_inflow(lambda, mu, ct);
    let speed = mu * OMEGA * RADIUS / alpha.cos(); // μ = 0.25 at Ω = OMEGA if the oracle holds
    let man = Maneuver::steady(alpha, speed, theta);
    let eq = autorotation_trim(
        &model,
        &man,
        SpeedRange::new(0.8 * OMEGA, 1.25 * OMEGA, 6).unwrap(),
        EquilibriumOptions::default(),
    )
    .unwrap();
    let (mu_t, lambda_t) = (eq.trim.averages.mu, eq.trim.averages.lambda);
    let lambda_closed = oracle::autorotation_inflow_roots(gamma, 5.73, cd0, theta, mu_t, 0.97)
        .into_iter()
        .find(|&l| l > 0.0)
        .unwrap();
    eprintln!(
        "oracle α_s = {:.4}°: trim μ = {mu_t:.5}, λ = {lambda_t:.6}; closed form λ(μ) = {lambda_closed:.6}",
        alpha.to_degrees()
    );
    assert!(rel(mu_t, mu) < 0.01, "μ = {mu_t}");
    assert!(
        rel(lambda_t, lambda_closed) < 0.01,
        "λ = {lambda_t} vs {lambda_closed}"
    );
    assert_eq!(eq.stability, Stability::Stable);
}

/// Trim residuals (issue 3): Glauert ≤ 1e-8 whichever inflow option, and at
/// the free autorotation trim ⟨Q⟩ ≤ 1e-9 of the typical torque scale.
#[test]
fn trim_residuals_glauert_and_torque() {
    for inflow in [InflowModel::PittPeters, InflowModel::QuasiStatic] {
        let model = prototype_model(ModelOptions {
            inflow,
            ..ModelOptions::default()
        });
        let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
        let eq = autorotation_trim(
            &model,
            &man,
            SpeedRange::from_rpm(340.0, 420.0, 5).unwrap(),
            EquilibriumOptions::default(),
        )
        .unwrap();
        let q = eq.trim.averages.net_torque_nm;
        let scale = torque_scale(&model, eq.omega_rad_s);
        eprintln!(
            "{inflow:?}: autorotation at {:.4} rpm, Glauert residual {:.1e}, ⟨Q⟩ = {q:.1e} N·m ({:.1e} of {scale:.0} N·m)",
            rad_s_to_rpm(eq.omega_rad_s),
            eq.trim.glauert_residual,
            q / scale
        );
        assert!(eq.trim.glauert_residual.abs() <= 1e-8);
        assert!(q.abs() <= 1e-9 * scale);
        assert!(
            matches!(eq.crossing, Crossing::Root { torque_slope_nm_s_rad } if torque_slope_nm_s_rad < 0.0)
        );
    }
}

/// Records Ω and blade 1 at every step.
#[derive(Default)]
struct Track {
    omega: Vec<f64>,
    psi_beta: Vec<(f64, f64)>,
}
impl Recorder for Track {
    fn record(&mut self, r: &Record) {
        self.omega.push(r.state[StateLayout::OMEGA]);
        self.psi_beta
            .push((r.state[StateLayout::PSI], r.state[StateLayout::FLAP0]));
    }
}

/// Issue 3 cross-check: the free autorotation trim agrees with a long free
/// simulation — revolution-mean rpm within 0.1 %, flap harmonics within 0.05°
/// — for the 30 ft rotor at two shaft angles.
#[test]
fn trim_agrees_with_long_free_simulation() {
    let model = prototype_model(ModelOptions::default());
    for alpha_deg in [4.0, 6.0] {
        let man = Maneuver::steady(deg_to_rad(alpha_deg), V_30FT, deg_to_rad(6.0));
        let eq = autorotation_trim(
            &model,
            &man,
            SpeedRange::from_rpm(330.0, 480.0, 6).unwrap(),
            EquilibriumOptions::default(),
        )
        .unwrap();
        let mut spec = SimulationSpec::for_rotor_speed(45.0, eq.omega_rad_s * 1.02);
        spec.settle = Settle::Revolutions(5);
        let mut rec = Track::default();
        simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, eq.omega_rad_s * 1.02, 0.06),
            &spec,
            &mut rec,
        )
        .unwrap();
        // The last whole revolution of the free run.
        let n = rec.omega.len();
        let psi_end = rec.psi_beta[n - 1].0;
        let k0 = rec
            .psi_beta
            .iter()
            .position(|p| p.0 > psi_end - 2.0 * PI)
            .unwrap();
        let omega_mean = rec.omega[k0..n - 1].iter().sum::<f64>() / (n - 1 - k0) as f64;
        let h = flap_harmonics(&rec.psi_beta[k0..n - 1]);
        let t = &eq.trim.harmonics;
        eprintln!(
            "α_s = {alpha_deg}°: trim {:.4} rpm, free {:.4} rpm; a0 {:.4}/{:.4}°, a1 {:.4}/{:.4}°, b1 {:.4}/{:.4}°",
            rad_s_to_rpm(eq.omega_rad_s),
            rad_s_to_rpm(omega_mean),
            t.a0.to_degrees(),
            h.a0.to_degrees(),
            t.a1.to_degrees(),
            h.a1.to_degrees(),
            t.b1.to_degrees(),
            h.b1.to_degrees()
        );
        assert!(rel(omega_mean, eq.omega_rad_s) < 1e-3);
        for (a, b) in [
            (t.a0, h.a0),
            (t.a1, h.a1),
            (t.b1, h.b1),
            (t.a2, h.a2),
            (t.b2, h.b2),
        ] {
            assert!((a - b).abs().to_degrees() < 0.05);
        }
    }
}

/// Ω after `duration` s of a release at `omega0` (flapping settled first).
fn release(model: &RotorModel, man: &Maneuver, omega0: f64, duration: f64) -> f64 {
    let mut spec = SimulationSpec::for_rotor_speed(duration, omega0);
    spec.settle = Settle::Revolutions(20);
    let s = simulate(
        model,
        man,
        &InitialConditions::uniform(model.blades(), omega0, 0.05),
        &spec,
        &mut NullRecorder,
    )
    .unwrap();
    s.final_state[StateLayout::OMEGA]
}

/// Issue 3: the 6 ft rotor at the paper's Fig. 11/12 conditions (V = 32 ft/s,
/// α_s = 17.5°, θ0 = 3°, §12 polar) has a hump speed; released 5 % above it
/// the rotor accelerates, 5 % below it decelerates, and released at 76 rad/s
/// it decelerates (Fig. 11) towards the stable equilibrium.
#[test]
fn hump_speed_of_the_6ft_rotor() {
    let (model, man) = six_ft();
    let mut analysis = TorqueAnalysis::new(&model, &man, EquilibriumOptions::default());
    let omegas: Vec<f64> = (1..=25).map(|k| 4.0 * k as f64).collect();
    let curve = analysis.torque_curve(&omegas);
    let eq = analysis.equilibria(&curve).unwrap();
    let hump = hump_speed(&eq).expect("a hump speed").omega_rad_s;
    let stable = eq
        .iter()
        .find(|e| e.stability == Stability::Stable)
        .expect("a stable equilibrium")
        .omega_rad_s;
    eprintln!(
        "6 ft rotor: hump speed {hump:.3} rad/s ({:.1} rpm), stable autorotation {stable:.3} rad/s",
        rad_s_to_rpm(hump)
    );
    assert!(hump < stable && stable < 76.0);
    assert_eq!(
        release_outcome(&curve, &eq, 76.0),
        ReleaseOutcome::Settles {
            omega_rad_s: stable
        }
    );
    assert_eq!(
        release_outcome(&curve, &eq, 0.9 * hump),
        ReleaseOutcome::Stops
    );
    let above = release(&model, &man, 1.05 * hump, 2.0);
    let below = release(&model, &man, 0.95 * hump, 2.0);
    let from_76 = release(&model, &man, 76.0, 2.0);
    eprintln!("released at 1.05×hump → {above:.3}, 0.95×hump → {below:.3}, 76 → {from_76:.3} rad/s after 2 s");
    assert!(
        above > 1.05 * hump,
        "above the hump the rotor must accelerate"
    );
    assert!(
        below < 0.95 * hump,
        "below the hump the rotor must decelerate"
    );
    assert!(from_76 < 76.0 && from_76 > stable);
}

/// A trim warm-started from a neighbouring rotor speed converges to the same
/// periodic state as a cold one, and costs less: a warm start reuses the
/// neighbour's Jacobian (Broyden-updated), so it may iterate more, but a cold
/// one also marches its warm-up revolutions and forms a Jacobian (2b + 1
/// segments). With and without yawed flow.
#[test]
fn warm_and_cold_trims_agree() {
    for yawed_flow in [false, true] {
        let model = prototype_model(ModelOptions {
            yawed_flow,
            ..ModelOptions::default()
        });
        let man = Maneuver::steady(deg_to_rad(4.0), V_30FT, deg_to_rad(6.0));
        let mut trimmer = Trimmer::new(&model, &man, TrimOptions::default());
        let near = trimmer.trim(rpm_to_rad_s(370.0), None).unwrap();
        let warm = trimmer
            .trim(rpm_to_rad_s(380.0), Some(&near.state))
            .unwrap();
        let cold = trimmer.trim(rpm_to_rad_s(380.0), None).unwrap();
        for (a, b) in warm.state.iter().zip(&cold.state) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
        eprintln!(
            "iterations: warm {}, cold {}",
            warm.iterations, cold.iterations
        );
        let jacobian_segments = 2 * model.blades() + 1;
        assert!(warm.iterations < cold.iterations + jacobian_segments);
    }
}

/// The free autorotation trim scans from the top down and refines only the
/// first stable crossing (docs/theory.md §8.4): on the 6 ft rotor, whose
/// torque curve also has a hump, it finds the stable equilibrium that the
/// whole curve's refinement finds, to the root tolerance; with the range cut
/// below that equilibrium (so that only the hump's crossing is left, ⟨Q⟩ > 0
/// at the top), it reports that there is no stable one, as the whole curve
/// says.
#[test]
fn top_down_free_trim_is_the_whole_curves_fastest_stable_root() {
    let (model, man) = six_ft();
    let options = EquilibriumOptions::default();
    let whole = |speeds: SpeedRange| {
        let mut a = TorqueAnalysis::new(&model, &man, options);
        let curve = a.torque_curve(&speeds.speeds_rad_s());
        a.equilibria(&curve).unwrap()
    };
    let speeds = SpeedRange::new(8.0, 100.0, 24).unwrap();
    let all = whole(speeds);
    let stable = all
        .iter()
        .filter(|e| e.stability == Stability::Stable)
        .map(|e| e.omega_rad_s)
        .fold(f64::NAN, f64::max);
    assert!(hump_speed(&all).is_some(), "the 6 ft rotor has a hump");
    let fast = autorotation_trim(&model, &man, speeds, options).unwrap();
    eprintln!(
        "6 ft rotor: top-down {} rad/s, whole curve {stable} rad/s",
        fast.omega_rad_s
    );
    assert!((fast.omega_rad_s / stable - 1.0).abs() < 1e-9);
    assert_eq!(fast.stability, Stability::Stable);

    let below = SpeedRange::new(8.0, 0.9 * stable, 12).unwrap();
    assert!(whole(below)
        .iter()
        .all(|e| e.stability == Stability::Unstable));
    match autorotation_trim(&model, &man, below, options) {
        Err(EquilibriumError::NoStableEquilibrium { torque_hi_nm, .. }) => {
            assert!(
                torque_hi_nm > 0.0,
                "the rotor speeds up at the top: {torque_hi_nm}"
            )
        }
        other => panic!("expected no stable equilibrium, got {other:?}"),
    }
}
