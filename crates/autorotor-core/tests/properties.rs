//! Property tests: identities that hold for any state, convergence of the
//! integrator, symmetry, phase lock, and the Ω → 0 regime.

use crate::support::*;
use autorotor_core::aero::AeroModel;
use autorotor_core::model::presets;
use autorotor_core::model::rotor::Rotation;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
use autorotor_core::numerics::integrate::{OdeSystem, Rk4};
use autorotor_core::rotor_system::*;
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::*;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// §5 exact aerodynamic power identity, instantaneous, any state (q = 0):
    /// ΩΣQ_n + ΣM_A,n β̇_n = V·D_rot − ∫v_i dF_z − P_prof, to round-off
    /// (with yawed flow and harmonic inflow, the defaults: the radial force
    /// and the thrust moments that drive the harmonic inflow are conjugate to
    /// the induced velocity field),
    /// (1e-11 of the largest term), including reverse flow and Ω < 0.
    #[test]
    fn power_identity_holds_for_any_state(
        omega in -60.0f64..60.0,
        psi in 0.0f64..6.3,
        betas in prop::array::uniform3(-0.6f64..0.6),
        rates in prop::array::uniform3(-4.0f64..4.0),
        v_i in -8.0f64..8.0,
        harmonics in prop::array::uniform2(-3.0f64..3.0),
        speed in 0.0f64..70.0,
        alpha in -0.6f64..0.6,
        theta in -0.1f64..0.25,
    ) {
        let model = prototype_model(ModelOptions::default());
        let man = Maneuver::steady(alpha, speed, theta);
        let sys = RotorSystem::new(&model, &man);
        let mut x = vec![0.0; model.state_len()];
        x[StateLayout::PSI] = psi;
        x[StateLayout::OMEGA] = omega;
        x[StateLayout::INFLOW] = v_i;
        let layout = model.layout();
        for n in 0..3 {
            x[layout.beta(n)] = betas[n];
            x[layout.beta_dot(n)] = rates[n];
        }
        let (s_idx, c_idx) = layout.inflow_harmonics().expect("harmonic inflow is the default");
        x[s_idx] = harmonics[0];
        x[c_idx] = harmonics[1];
        let ev = sys.evaluate(0.0, &x);
        let t = &ev.total;
        // Induced power ∫v_i dF_z with v_i = v_0 + (r/R)(v_s sinψ + v_c cosψ).
        let induced_power: f64 = ev
            .blades
            .iter()
            .enumerate()
            .map(|(n, b)| {
                let (sp, cp) = sys.blade_azimuth_rad(psi, n).sin_cos();
                v_i * b.thrust_n
                    + (harmonics[0] * sp + harmonics[1] * cp) * b.thrust_moment_nm
                        / model.rotor.radius_m
            })
            .sum();
        let flap_power: f64 = ev.blades.iter().zip(rates).map(|(b, r)| b.flap_moment_nm * r).sum();
        let lhs = omega * t.torque_nm + flap_power;
        let drag = t.thrust_n * alpha.sin() + t.h_force_n * alpha.cos();
        let rhs = speed * drag - induced_power - t.profile_power_w;
        let scale = (omega * t.torque_nm).abs() + flap_power.abs() + (speed * drag).abs()
            + induced_power.abs() + (v_i * t.thrust_n).abs() + t.profile_power_w.abs();
        prop_assert!((lhs - rhs).abs() <= 1e-11 * scale, "lhs {lhs} rhs {rhs} scale {scale}");
    }
}

/// Final (Ω, β_1, β̇_1) of a free-Ω run at step Δψ, with a shaft dip or
/// (`dip = false`) the transient from an unsettled initial state.
fn dip_run(model: &RotorModel, step_deg: f64, dip: bool) -> [f64; 3] {
    let mut man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    if dip {
        man.shaft_angle_rad = Schedule::Dip(Dip {
            base: deg_to_rad(4.0),
            depth: deg_to_rad(4.0),
            start_s: 0.1,
            down_s: 0.5,
            hold_s: 0.0,
            up_s: 0.5,
        });
    }
    let om0 = rpm_to_rad_s(380.0);
    let spec = SimulationSpec::for_rotor_speed(1.5, om0).with_step(deg_to_rad(step_deg));
    let s = simulate(
        model,
        &man,
        &InitialConditions::uniform(3, om0, 0.06),
        &spec,
        &mut NullRecorder,
    )
    .unwrap();
    [
        s.final_state[StateLayout::OMEGA],
        s.final_state[StateLayout::FLAP0],
        s.final_state[StateLayout::FLAP0 + 3],
    ]
}

/// RK4 order (docs/theory.md §8): with a smooth right-hand side (linear
/// aerodynamics without the |U_T| kink, constant inputs), halving Δψ shrinks
/// the change 16× (accept 12–20×) in the rotor speed after a free-Ω
/// transient and in the periodic flap harmonics a0, a1, b1. (A stall break
/// in the section or a jump in q̇ lowers the observed order.)
#[test]
fn rk4_order_under_step_halving() {
    // Uniform inflow: the three-state model's wake skew χ has a kink where
    // the net axial flow through the disk changes sign (the wake passes
    // through the disk plane), which the dip crosses.
    let mut model = prototype_model(ModelOptions {
        inflow: autorotor_core::inflow::InflowModel::PittPeters,
        ..ModelOptions::default()
    });
    model.aero = AeroModel::Linear {
        lift_slope_per_rad: 5.73,
        cd0: 0.01,
        reverse_flow_fix: false,
    };
    let omega: Vec<f64> = [2.0, 1.0, 0.5]
        .iter()
        .map(|&d| dip_run(&model, d, false)[0])
        .collect();
    let ratio = (omega[0] - omega[1]) / (omega[1] - omega[2]);
    assert!(
        (12.0..20.0).contains(&ratio),
        "rotor speed: ratio {ratio} ({omega:?})"
    );

    model.options.rotor_speed_equation = RotorSpeedEquation::Fixed;
    let man = Maneuver::steady(deg_to_rad(4.0), 0.3 * OMEGA * 4.572, deg_to_rad(6.0));
    let h: Vec<_> = [4.0, 2.0, 1.0]
        .iter()
        .map(|&d| periodic_harmonics(&model, &man, 20, d).0)
        .collect();
    let pick = |k: usize| h.iter().map(|x| [x.a0, x.a1, x.b1][k]).collect::<Vec<_>>();
    for (k, name) in ["a0", "a1", "b1"].iter().enumerate() {
        let v = pick(k);
        let ratio = (v[0] - v[1]) / (v[1] - v[2]);
        assert!((12.0..20.0).contains(&ratio), "{name}: ratio {ratio}");
    }
}

/// Δψ = 1° is converged to 0.1 %: with the real (stalling) section, rpm after
/// a manoeuvre and the periodic flap harmonics at 1° agree with 0.25°.
#[test]
fn one_degree_step_is_converged() {
    let model = prototype_model(ModelOptions::default());
    let (coarse, fine) = (dip_run(&model, 1.0, true), dip_run(&model, 0.25, true));
    assert!(
        rel(coarse[0], fine[0]) < 1e-3,
        "Ω {} vs {}",
        coarse[0],
        fine[0]
    );
    let fixed = prototype_model(ModelOptions {
        rotor_speed_equation: RotorSpeedEquation::Fixed,
        ..ModelOptions::default()
    });
    let man = Maneuver::steady(deg_to_rad(4.0), 0.2 * OMEGA * 4.572, deg_to_rad(6.0));
    let run = |step: f64| {
        let mut spec = SimulationSpec::for_rotor_speed(2.0 * std::f64::consts::PI / OMEGA, OMEGA)
            .with_step(deg_to_rad(step));
        spec.settle = Settle::Revolutions(25);
        let mut rec = BladeOne::default();
        simulate(
            &fixed,
            &man,
            &InitialConditions::uniform(3, OMEGA, 0.06),
            &spec,
            &mut rec,
        )
        .unwrap();
        rec.samples.pop(); // the endpoint closes the revolution
        autorotor_core::numerics::harmonics::flap_harmonics(&rec.samples)
    };
    let (h1, h4) = (run(1.0), run(0.25));
    for (a, b) in [(h1.a0, h4.a0), (h1.a1, h4.a1), (h1.b1, h4.b1)] {
        assert!(rel(a, b) < 1e-3, "{h1:?} vs {h4:?}");
    }
}

/// Records (ψ_1, β_1) at every step.
#[derive(Default)]
struct BladeOne {
    samples: Vec<(f64, f64)>,
    history: Vec<Vec<f64>>,
}
impl Recorder for BladeOne {
    fn record(&mut self, r: &Record) {
        self.samples
            .push((r.state[StateLayout::PSI], r.state[StateLayout::FLAP0]));
        self.history.push(r.state.to_vec());
    }
}

/// §10.5 mirror symmetry: with ψ measured in the direction of rotation a
/// clockwise rotor has identical β_n(t) and Ω(t); only lateral body-axis
/// outputs change sign.
#[test]
fn mirror_symmetry_clockwise_rotor() {
    let ccw = prototype_model(ModelOptions::default());
    let mut cw = ccw.clone();
    cw.rotor.rotation = Rotation::Clockwise;
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let spec = SimulationSpec::for_rotor_speed(0.5, om0);
    let init = InitialConditions::uniform(3, om0, 0.06);
    let (mut a, mut b) = (BladeOne::default(), BladeOne::default());
    simulate(&ccw, &man, &init, &spec, &mut a).unwrap();
    simulate(&cw, &man, &init, &spec, &mut b).unwrap();
    assert_eq!(a.history, b.history);
    assert_eq!(
        Rotation::Clockwise.lateral_sign(),
        -Rotation::CounterClockwise.lateral_sign()
    );
}

/// §10.5 phase lock: evenly spaced blades with identical initial conditions
/// end up phase-locked in steady flight: β_n(t) = β_1(t + 2π(n−1)/(bΩ)) with
/// the §2 numbering ψ_n = ψ + 2π(n−1)/b (docs/theory.md §10.5 writes t − …,
/// which holds for blades numbered against the rotation). Fixed Ω so the
/// shift is a whole number of steps.
#[test]
fn blades_phase_lock_in_steady_flight() {
    let model = prototype_model(ModelOptions {
        rotor_speed_equation: RotorSpeedEquation::Fixed,
        ..ModelOptions::default()
    });
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let sys = RotorSystem::new(&model, &man);
    let mut x = state(&model, OMEGA, 0.06, 2.0);
    let h = deg_to_rad(1.0) / OMEGA;
    let mut rk = Rk4::new(sys.dim());
    let mut hist = Vec::new();
    for k in 0..(25 * 360) {
        rk.step(&sys, k as f64 * h, h, &mut x);
        hist.push([
            x[StateLayout::FLAP0],
            x[StateLayout::FLAP0 + 1],
            x[StateLayout::FLAP0 + 2],
        ]);
    }
    let last = hist.len() - 1;
    for k in (last - 360)..=last {
        for n in 1..3 {
            // Blade n+1 leads blade 1 by 120n° (ψ_n = ψ + 2π(n−1)/b), so it
            // repeats what blade 1 does 120n steps later, i.e. (360 − 120n)
            // steps earlier in the periodic state.
            let lagged = hist[k - (360 - 120 * n)][0];
            assert!(
                (hist[k][n] - lagged).abs() < 1e-9,
                "blade {} step {k}: {} vs {lagged}",
                n + 1,
                hist[k][n]
            );
        }
    }
}

/// §10.5: a rotor that cannot autorotate (3 ft model, θ0 = 10°, α_s = 5°,
/// released at 800 rpm) slows through Ω = 0 and turns backwards (as the
/// paper's tunnel model did); the run stays finite and the blades stay
/// within their ±30° stops up to the contact spring's deflection, which is
/// bounded by the impact energy: ½I_hβ̇² = ½kδ² gives δ ≤ |β̇|·√(I_h/k) with
/// β̇ the fastest arrival (any blade within 1° of a stop, moving towards it).
/// With uniform and with three-state inflow (whose harmonics must stay
/// bounded as Ω → 0).
#[test]
fn rotor_speed_through_zero_stays_finite() {
    for inflow in [
        autorotor_core::inflow::InflowModel::PittPeters,
        autorotor_core::inflow::InflowModel::PittPetersHarmonic,
    ] {
        rotor_speed_through_zero(inflow);
    }
}

fn rotor_speed_through_zero(inflow: autorotor_core::inflow::InflowModel) {
    let p = presets::find("model-3ft").unwrap();
    let model = RotorModel::new(
        p.rotor,
        AeroModel::Section(autorotor_core::airfoil::Section::Parametric(p.section)),
        autorotor_core::model::atmosphere::Atmosphere::sea_level(),
        ModelOptions {
            inflow,
            ..ModelOptions::default()
        },
    );
    let man = Maneuver::steady(deg_to_rad(5.0), 18.3, deg_to_rad(10.0));
    let om0 = rpm_to_rad_s(800.0);
    let spec = SimulationSpec::for_rotor_speed(8.0, om0);
    let mut rec = BladeOne::default();
    let s = simulate(
        &model,
        &man,
        &InitialConditions::uniform(3, om0, 0.0),
        &spec,
        &mut rec,
    )
    .unwrap();
    assert!(
        s.rotor_speed_min.value < -1.0,
        "rotor did not reverse: min Ω = {}",
        s.rotor_speed_min.value
    );
    assert!(rec.history.iter().flatten().all(|v| v.is_finite()));
    assert!(
        s.stop_contact,
        "the blades should reach the stops while the rotor stops"
    );
    let stops = model.rotor.flap_stops.unwrap();
    let layout = model.layout();
    let near = deg_to_rad(1.0);
    let mut rate_max: f64 = 0.0;
    for x in &rec.history {
        for n in 0..3 {
            let (beta, rate) = (x[layout.beta(n)], x[layout.beta_dot(n)]);
            let arriving = (beta > stops.up_rad - near && beta <= stops.up_rad && rate > 0.0)
                || (beta < stops.down_rad + near && beta >= stops.down_rad && rate < 0.0);
            if arriving {
                rate_max = rate_max.max(rate.abs());
            }
        }
    }
    let deflection = rate_max * (model.rotor.flap_inertia_kg_m2 / stops.stiffness_nm_rad).sqrt();
    eprintln!(
        "{inflow:?}: peak flap rate {rate_max:.2} rad/s, contact deflection bound {:.3}°",
        deflection.to_degrees()
    );
    for n in 0..3 {
        assert!(
            s.flap_max[n].value < stops.up_rad + deflection
                && s.flap_min[n].value > stops.down_rad - deflection,
            "{s:?}"
        );
    }
}
