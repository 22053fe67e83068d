//! Three-state (harmonic) Pitt–Peters inflow and Drees' linear inflow
//! (docs/theory.md §14): limits where they reduce to the uniform model or to
//! closed forms, stability, and the model in trims and manoeuvres.

use crate::support::prototype_model;
use autorotor_core::inflow::{
    drees_coefficients, pitt_peters_harmonic_rates, pitt_peters_harmonic_static, pitt_peters_rate,
    solve_glauert, wake_skew_rad, DiskFlow, InflowForcing, InflowModel,
};
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm, rpm_to_rad_s};
use autorotor_core::rotor_system::{Maneuver, ModelOptions, RotorSpeedEquation};
use autorotor_core::simulate::{simulate, InitialConditions, NullRecorder, Settle, SimulationSpec};
use autorotor_core::steady::trim::{TrimOptions, Trimmer};
use std::f64::consts::PI;

const RHO: f64 = 1.225;
const RADIUS: f64 = 4.572;

fn area() -> f64 {
    PI * RADIUS * RADIUS
}

/// In hover (u = w = 0, χ = 0) with no thrust moments the uniform row is the
/// one-state Pitt–Peters model and the harmonics decay on their own.
#[test]
fn oracle_harmonic_inflow_in_hover_is_the_uniform_model() {
    let hover = DiskFlow {
        in_plane_m_s: 0.0,
        axial_up_m_s: 0.0,
    };
    let thrust = 8000.0;
    let forcing = InflowForcing {
        thrust_n: thrust,
        ..InflowForcing::default()
    };
    for v0 in [3.0, 5.0, 7.5] {
        let r = pitt_peters_harmonic_rates(&hover, [v0, 0.0, 0.0], &forcing, RHO, RADIUS);
        let uniform = pitt_peters_rate(&hover, v0, thrust / (2.0 * RHO * area()), RADIUS);
        assert!(
            (r[0] - uniform).abs() <= 1e-12 * uniform.abs().max(1.0),
            "{r:?} vs {uniform}"
        );
        assert_eq!((r[1], r[2]), (0.0, 0.0));
        let decay = pitt_peters_harmonic_rates(&hover, [v0, 0.4, -0.3], &forcing, RHO, RADIUS);
        assert!(decay[1] < 0.0 && decay[2] > 0.0, "{decay:?}");
    }
}

/// Steady state under thrust alone: v_0 is Glauert's and the cosine part is
/// Coleman's k_x = (15π/32) tan(χ/2) times v_0 (no sine part); the rates
/// vanish there to rounding.
#[test]
fn oracle_harmonic_static_thrust_gives_glauert_and_coleman() {
    let thrust = 13_000.0;
    for (u, w) in [(36.0, 2.5), (20.0, -1.0), (5.0, 0.0), (36.0, 8.0)] {
        let disk = DiskFlow {
            in_plane_m_s: u,
            axial_up_m_s: w,
        };
        let t_2rho_a = thrust / (2.0 * RHO * area());
        let v0 = solve_glauert(&disk, t_2rho_a, 1.0).unwrap();
        let forcing = InflowForcing {
            thrust_n: thrust,
            ..InflowForcing::default()
        };
        let (vs, vc) = pitt_peters_harmonic_static(&disk, v0, &forcing, RHO, RADIUS);
        let chi = wake_skew_rad(&disk, v0);
        let k_x = 15.0 * PI / 32.0 * (0.5 * chi).tan();
        assert!(vs == 0.0, "{vs}");
        assert!((vc / v0 - k_x).abs() < 1e-12, "{} vs {k_x}", vc / v0);
        let r = pitt_peters_harmonic_rates(&disk, [v0, vs, vc], &forcing, RHO, RADIUS);
        let scale = v0.abs() / RADIUS;
        for rate in r {
            assert!(rate.abs() < 1e-9 * scale.max(1.0), "{r:?}");
        }
    }
}

/// Hover response to a lateral thrust moment, by momentum theory on each
/// annulus (dT = 2ρ v V_m dA with the perturbation's mass flow): the
/// sine part v_s = 2M_s/(ρAR·V_m), V_m = 2v_0 in hover.
#[test]
fn oracle_harmonic_hover_moment_response() {
    let hover = DiskFlow {
        in_plane_m_s: 0.0,
        axial_up_m_s: 0.0,
    };
    let thrust = 8000.0;
    let v0 = (thrust / (2.0 * RHO * area())).sqrt();
    let m_s = 900.0;
    let forcing = InflowForcing {
        thrust_n: thrust,
        moment_sin_nm: m_s,
        moment_cos_nm: 0.0,
    };
    let (vs, vc) = pitt_peters_harmonic_static(&hover, v0, &forcing, RHO, RADIUS);
    let expect = 2.0 * m_s / (RHO * area() * RADIUS * 2.0 * v0);
    assert!((vs / expect - 1.0).abs() < 1e-12, "{vs} vs {expect}");
    assert_eq!(vc, 0.0);
}

/// The harmonic modes are stable at every wake skew (frozen forcing): the
/// Jacobian of the rates with respect to (v_0, v_s, v_c) has eigenvalues
/// with negative real parts (its (0, c) block: trace < 0, determinant > 0).
#[test]
fn harmonic_inflow_is_stable_at_every_wake_skew() {
    for k in 0..=18 {
        let chi = deg_to_rad(5.0 * k as f64);
        // A flow with that skew: |u| / |w − v0| = tan χ.
        let v0 = 2.0;
        let disk = DiskFlow {
            in_plane_m_s: 10.0 * chi.sin(),
            axial_up_m_s: v0 + 10.0 * chi.cos(),
        };
        let forcing = InflowForcing::default();
        let base = [v0, 0.1, 0.2];
        let h = 1e-6;
        let rate = |v: [f64; 3]| pitt_peters_harmonic_rates(&disk, v, &forcing, RHO, RADIUS);
        let mut jac = [[0.0; 3]; 3];
        for col in 0..3 {
            let (mut p, mut m) = (base, base);
            p[col] += h;
            m[col] -= h;
            let (rp, rm) = (rate(p), rate(m));
            for row in 0..3 {
                jac[row][col] = (rp[row] - rm[row]) / (2.0 * h);
            }
        }
        let (a, b, c, d) = (jac[0][0], jac[0][2], jac[2][0], jac[2][2]);
        assert!(a + d < 0.0 && a * d - b * c > 0.0, "χ {k}·5°: {jac:?}");
        assert!(jac[1][1] < 0.0, "χ {k}·5°: {jac:?}");
    }
}

/// Drees' coefficients: none in axial flow; k_y = −2μ; at edgewise flow
/// (χ = 90°) k_x = (4/3)(1 − 1.8μ²).
#[test]
fn drees_coefficients_limits() {
    let axial = DiskFlow {
        in_plane_m_s: 0.0,
        axial_up_m_s: 5.0,
    };
    assert_eq!(drees_coefficients(&axial, 1.0, 200.0), (0.0, 0.0));
    let edgewise = DiskFlow {
        in_plane_m_s: 60.0,
        axial_up_m_s: 2.0,
    };
    let (k_x, k_y) = drees_coefficients(&edgewise, 2.0, 200.0);
    let mu: f64 = 0.3;
    assert!((k_y + 2.0 * mu).abs() < 1e-12);
    assert!(
        (k_x - 4.0 / 3.0 * (1.0 - 1.8 * mu * mu)).abs() < 1e-12,
        "{k_x}"
    );
    // Ω → 0: finite (μ capped at 1).
    let (k_x, k_y) = drees_coefficients(&edgewise, 2.0, 0.0);
    assert!(k_x.is_finite() && k_y == -2.0);
}

/// The 30 ft rotor's periodic trim at 376 rpm (α_s = 4°, μ ≈ 0.2) with each
/// inflow model: all converge; the non-uniform models keep the coning and
/// longitudinal flapping near the uniform ones (within 0.5°) and, with more
/// downwash at the rear of the disk, raise the lateral flapping b1 (the
/// effect flight tests show and uniform inflow misses); the harmonic model's
/// cosine part is near Coleman's k_x v_0 (its moments feed back, within 30 %).
#[test]
fn trims_with_each_inflow_model() {
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let omega = rpm_to_rad_s(376.0);
    let trim = |inflow| {
        let model = prototype_model(ModelOptions {
            inflow,
            rotor_speed_equation: RotorSpeedEquation::Fixed,
            ..ModelOptions::default()
        });
        let mut t = Trimmer::new(&model, &man, TrimOptions::default());
        let r = t.trim(omega, None).unwrap();
        (r.harmonics, r.state.clone(), r.averages)
    };
    let (uniform, _, _) = trim(InflowModel::PittPeters);
    for inflow in [InflowModel::PittPetersHarmonic, InflowModel::Drees] {
        let (h, state, avg) = trim(inflow);
        eprintln!(
            "{inflow:?}: a0 {:.3}°, a1 {:.3}°, b1 {:.3}° (uniform {:.3}°, {:.3}°, {:.3}°), v_0 {:.3} m/s",
            h.a0.to_degrees(),
            h.a1.to_degrees(),
            h.b1.to_degrees(),
            uniform.a0.to_degrees(),
            uniform.a1.to_degrees(),
            uniform.b1.to_degrees(),
            avg.induced_velocity_m_s
        );
        assert!((h.a0 - uniform.a0).abs() < deg_to_rad(0.5));
        assert!((h.a1 - uniform.a1).abs() < deg_to_rad(0.5));
        assert!(
            h.b1.abs() > uniform.b1.abs() + deg_to_rad(0.1),
            "{h:?} vs {uniform:?}"
        );
        if inflow == InflowModel::PittPetersHarmonic {
            let n = state.len();
            let (v0, vc) = (state[2], state[n - 1]);
            let disk = DiskFlow {
                in_plane_m_s: 36.48 * deg_to_rad(4.0).cos(),
                axial_up_m_s: 36.48 * deg_to_rad(4.0).sin(),
            };
            let k_x = 15.0 * PI / 32.0 * (0.5 * wake_skew_rad(&disk, v0)).tan();
            assert!(
                (vc / (k_x * v0) - 1.0).abs() < 0.3,
                "v_c {vc}, k_x v_0 {}",
                k_x * v0
            );
        }
    }
}

/// The paper's Manoeuvre 1 (4° → 0° → 4° in 2 s) with harmonic inflow:
/// finite, and its rpm minimum within 5 rpm of the uniform model's (the
/// inflow distribution moves the torque balance little at μ ≈ 0.2).
#[test]
fn manoeuvre_with_harmonic_inflow() {
    use autorotor_core::schedule::{Dip, Schedule};
    let om0 = rpm_to_rad_s(380.0);
    let run = |inflow| {
        let model = prototype_model(ModelOptions {
            inflow,
            ..ModelOptions::default()
        });
        let man = Maneuver {
            shaft_angle_rad: Schedule::Dip(Dip {
                base: deg_to_rad(4.0),
                depth: deg_to_rad(4.0),
                start_s: 0.0,
                down_s: 1.0,
                hold_s: 0.0,
                up_s: 1.0,
            }),
            ..Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0))
        };
        let mut spec = SimulationSpec::for_rotor_speed(4.0, om0);
        spec.settle = Settle::Revolutions(10);
        let s = simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om0, 0.06),
            &spec,
            &mut NullRecorder,
        )
        .unwrap();
        assert!(s.final_state.iter().all(|v| v.is_finite()));
        rad_s_to_rpm(s.rotor_speed_min.value)
    };
    let (uniform, harmonic) = (
        run(InflowModel::PittPeters),
        run(InflowModel::PittPetersHarmonic),
    );
    eprintln!("manoeuvre 1 minimum: uniform {uniform:.2} rpm, harmonic {harmonic:.2} rpm");
    assert!((uniform - harmonic).abs() < 5.0);
}
