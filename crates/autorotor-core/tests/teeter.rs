//! The two-blade teetering hub (docs/theory.md §17): an independent
//! numerical Lagrangian check of the teeter and rotor-speed equations with
//! undersling and precone, the 1/rev teeter frequency, the precession of a
//! hovering rotor in a steady pitch rate, the vacuum invariants, the
//! reduction to the articulated pair at zero undersling, and the stops.

// Index loops read best in the small dense linear algebra below.
#![allow(clippy::needless_range_loop)]

use autorotor_core::aero::{AeroModel, Kinematics};
use autorotor_core::airfoil::{ParametricAirfoil, Section};
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::rotor::{Hub, Rotation, Rotor, Teeter, TeeterStops};
use autorotor_core::model::units::G0_M_S2;
use autorotor_core::numerics::integrate::{OdeSystem, Rk4};
use autorotor_core::rotor_system::*;
use autorotor_core::schedule::{Interpolation, Schedule};
use autorotor_core::simulate::{simulate, InitialConditions, NullRecorder, SimulationSpec};
use std::f64::consts::PI;

const G: f64 = 9.81;
const V_DOT: f64 = 1.3;
const RADIUS: f64 = 4.0;
const MASS: f64 = 20.0;

fn uniform_pair(undersling: f64, precone: f64, spring: f64, damper: f64) -> Rotor {
    let i_h = MASS * RADIUS * RADIUS / 3.0;
    let s_beta = MASS * RADIUS / 2.0;
    Rotor {
        blades: 2,
        radius_m: RADIUS,
        chord_m: 0.2,
        root_cutout_m: 0.4,
        hinge_offset_m: 0.0,
        twist_rad: 0.0,
        tip_loss: 0.97,
        flap_inertia_kg_m2: i_h,
        blade_weight_moment_nm: s_beta * G0_M_S2,
        blade_mass_kg: MASS,
        polar_inertia_kg_m2: 35.0 + 2.0 * i_h * precone.cos().powi(2),
        pivot_distance_m: 0.8,
        flap_stops: None,
        rotation: Rotation::CounterClockwise,
        hub: Hub::Teetering(Teeter {
            undersling_m: undersling,
            precone_rad: precone,
            delta3_rad: 0.0,
            stops: None,
            spring_nm_rad: spring,
            damper_nm_s_rad: damper,
        }),
    }
}

fn vacuum_model(rotor: Rotor, g: f64) -> RotorModel {
    RotorModel::new(
        rotor,
        AeroModel::Section(Section::Parametric(ParametricAirfoil::default())),
        Atmosphere {
            density_kg_m3: 0.0,
            kinematic_viscosity_m2_s: 1.5e-5,
        },
        ModelOptions {
            inflow: InflowModel::Prescribed {
                induced_velocity_m_s: 0.0,
            },
            gravity_m_s2: g,
            ..ModelOptions::default()
        },
    )
}

/// The independent model of the pair: geometry from the beam, not from β_n.
struct Pair {
    undersling: f64,
    precone: f64,
    pivot: f64,
    hub_inertia: f64,
    spring: f64,
    damper: f64,
}

fn alpha_s(t: f64) -> f64 {
    0.15 + 0.3 * (1.7 * t).sin()
}

fn add(a: [f64; 3], b: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]
}

/// Element ϱ of blade n (0 or 1) relative to the pivot, air-path axes, with
/// ψ blade 1's azimuth: the beam through the hub centre along
/// (cos β_T e_r1 + sin β_T z_S), the
/// root line u below it along the beam's normal, blade 1 coned up by β_p from
/// the beam, blade 2 from the beam's other half.
fn position(p: &Pair, teeter: f64, psi: f64, t: f64, rho: f64, n: usize) -> [f64; 3] {
    let a = alpha_s(t);
    let xs = [-a.cos(), 0.0, -a.sin()];
    let ys = [0.0, -1.0, 0.0];
    let zs = [-a.sin(), 0.0, a.cos()];
    let er = add(add([0.0; 3], xs, psi.cos()), ys, psi.sin());
    let beam = add(add([0.0; 3], er, teeter.cos()), zs, teeter.sin());
    let normal = add(add([0.0; 3], er, -teeter.sin()), zs, teeter.cos());
    let half = if n == 0 { 1.0 } else { -1.0 };
    let along = add(
        add([0.0; 3], beam, half * p.precone.cos()),
        normal,
        p.precone.sin(),
    );
    let root = add(add([0.0; 3], zs, p.pivot), normal, -p.undersling);
    add(root, along, rho)
}

/// L(Q, Q̇, t) with Q = (ψ, β_T): exact 3-point Gauss over uniform blades.
fn lagrangian(p: &Pair, q: &[f64], qd: &[f64], t: f64) -> f64 {
    let gauss = [
        (-0.774_596_669_241_483_4, 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        (0.774_596_669_241_483_4, 5.0 / 9.0),
    ];
    let h = 1e-5;
    let mut kinetic = 0.5 * p.hub_inertia * qd[0] * qd[0];
    let mut potential = 0.5 * p.spring * q[1] * q[1];
    // Both halves of the one beam: ψ is blade 1's azimuth for either.
    let psi = q[0];
    for n in 0..2 {
        for &(xg, wg) in &gauss {
            let rho = 0.5 * RADIUS * (1.0 + xg);
            let dm = MASS / RADIUS * 0.5 * RADIUS * wg;
            // ṙ along the motion, fourth-order central differences.
            let at = |k: f64| {
                position(
                    p,
                    q[1] + k * h * qd[1],
                    psi + k * h * qd[0],
                    t + k * h,
                    rho,
                    n,
                )
            };
            let (f1, b1, f2, b2) = (at(1.0), at(-1.0), at(2.0), at(-2.0));
            let v: Vec<f64> = (0..3)
                .map(|i| (8.0 * (f1[i] - b1[i]) - (f2[i] - b2[i])) / (12.0 * h))
                .collect();
            kinetic += 0.5 * dm * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            let r = position(p, q[1], psi, t, rho, n);
            potential += dm * (G * r[2] + V_DOT * r[0]);
        }
    }
    kinetic - potential
}

/// Q̈ from M Q̈ = ∂L/∂Q − (∂²L/∂Q̇∂Q·Q̇ + ∂²L/∂Q̇∂t) + Q_damper.
fn lagrange_accelerations(p: &Pair, q: &[f64], qd: &[f64], t: f64) -> [f64; 2] {
    let with = |v: &[f64], i: usize, d: f64| {
        let mut w = v.to_vec();
        w[i] += d;
        w
    };
    let momentum = |q: &[f64], qd: &[f64], t: f64, i: usize| {
        (lagrangian(p, q, &with(qd, i, 1.0), t) - lagrangian(p, q, &with(qd, i, -1.0), t)) / 2.0
    };
    let mut m = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            let f = |a: f64, b: f64| lagrangian(p, q, &with(&with(qd, i, a), j, b), t);
            m[i][j] = (f(1.0, 1.0) - f(1.0, -1.0) - f(-1.0, 1.0) + f(-1.0, -1.0)) / 4.0;
        }
    }
    // Fourth-order central differences in Q and along the motion in t.
    let hq = 1e-3;
    let d4 = |f: &dyn Fn(f64) -> f64| {
        (8.0 * (f(hq) - f(-hq)) - (f(2.0 * hq) - f(-2.0 * hq))) / (12.0 * hq)
    };
    let mut rhs = [0.0; 2];
    for i in 0..2 {
        let dl_dq = d4(&|d| lagrangian(p, &with(q, i, d), qd, t));
        let dp_dt = d4(&|d| {
            let qm: Vec<f64> = q.iter().zip(qd).map(|(a, b)| a + d * b).collect();
            momentum(&qm, qd, t + d, i)
        });
        rhs[i] = dl_dq - dp_dt;
    }
    rhs[1] -= p.damper * qd[1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    [
        (rhs[0] * m[1][1] - m[0][1] * rhs[1]) / det,
        (m[0][0] * rhs[1] - m[1][0] * rhs[0]) / det,
    ]
}

/// A cosine segment through (α, q, q̇) at t0 (as tests/lagrangian.rs).
fn matched_cosine(t0: f64, a: f64, q: f64, qd: f64) -> Schedule {
    let w: f64 = 1.7;
    let (ac, as_) = (qd / (w * w), q / w);
    let amp = ac.hypot(as_);
    let phi = as_.atan2(ac);
    assert!(phi > 0.0 && phi < PI);
    let c = a + ac;
    let down_s = PI / w;
    Schedule::Dip(autorotor_core::schedule::Dip {
        base: c - amp,
        depth: -2.0 * amp,
        start_s: t0 - phi / w,
        down_s,
        hold_s: 0.0,
        up_s: down_s,
    })
}

fn teeter_state(model: &RotorModel, psi: f64, omega: f64, bt: f64, btd: f64) -> Vec<f64> {
    let mut x = vec![0.0; model.state_len()];
    let (a, r) = model.layout().teeter().expect("teetering layout");
    x[StateLayout::PSI] = psi;
    x[StateLayout::OMEGA] = omega;
    x[a] = bt;
    x[r] = btd;
    x
}

#[test]
fn teeter_equations_match_numerical_lagrangian() {
    let (u, bp, k, c) = (0.12, 0.05, 900.0, 40.0);
    let model = vacuum_model(uniform_pair(u, bp, k, c), G);
    assert_eq!(model.state_len(), 5, "ψ, Ω, v0, β_T, β̇_T");
    let pair = Pair {
        undersling: u,
        precone: bp,
        pivot: model.rotor.pivot_distance_m,
        hub_inertia: model.rotor.hub_polar_inertia_kg_m2(),
        spring: k,
        damper: c,
    };
    assert!((pair.hub_inertia - 35.0).abs() < 1e-12);
    let t0 = 0.37;
    let (a0, q0, qd0) = (
        alpha_s(t0),
        0.3 * 1.7 * (1.7 * t0).cos(),
        -0.3 * 1.7 * 1.7 * (1.7 * t0).sin(),
    );
    let man = Maneuver {
        shaft_angle_rad: matched_cosine(t0, a0, q0, qd0),
        airspeed_m_s: Schedule::Table {
            t_s: vec![0.0, 10.0],
            values: vec![30.0, 30.0 + 10.0 * V_DOT],
            interpolation: Interpolation::Linear,
        },
        collective_rad: Schedule::Constant(0.1),
        external_torque_nm: Schedule::Constant(0.0),
        fixed_pivot: false,
    };
    let inp = man.inputs(t0);
    assert!((inp.shaft_rate_rad_s - q0).abs() < 1e-12);
    assert!((inp.shaft_accel_rad_s2 - qd0).abs() < 1e-9);
    let sys = RotorSystem::new(&model, &man);
    let mut worst: f64 = 0.0;
    for (psi, bt, btd, omega) in [
        (0.4, 0.12, 0.8, 35.0),
        (2.1, -0.3, -3.0, 12.0),
        (5.0, 0.05, 2.5, -8.0),
        (3.3, 0.0, 0.0, 40.0),
    ] {
        let x = teeter_state(&model, psi, omega, bt, btd);
        let mut dx = vec![0.0; x.len()];
        sys.rhs(t0, &x, &mut dx);
        let acc = lagrange_accelerations(&pair, &[psi, bt], &[omega, btd], t0);
        let (omega_dot, teeter_ddot) = (dx[StateLayout::OMEGA], dx[StateLayout::FLAP0 + 1]);
        let e_om = (omega_dot - acc[0]).abs() / (1.0 + acc[0].abs());
        let e_bt = (teeter_ddot - acc[1]).abs() / (1.0 + acc[1].abs());
        worst = worst.max(e_om).max(e_bt);
        assert!(e_om < 1e-6, "Ω̇ {omega_dot} vs Lagrange {}", acc[0]);
        assert!(e_bt < 1e-6, "β̈_T {teeter_ddot} vs Lagrange {}", acc[1]);
        assert_eq!(dx[StateLayout::FLAP0], btd);
    }
    eprintln!("teeter Lagrangian: worst relative difference {worst:.2e}");
}

/// With u = 0 the teeter equation is the average of the two articulated
/// blades' free flap equations (e = 0) at β_n = β_p + s_nβ_T, with air.
#[test]
fn teeter_without_undersling_averages_the_articulated_pair() {
    let bp = 0.04;
    let mut teeter = uniform_pair(0.0, bp, 0.0, 0.0);
    let mut art = teeter.clone();
    art.hub = Hub::Articulated;
    // Same hub inertia: I_p − 2I_h cos²β_p (teeter) = I_p' − 2I_h (articulated).
    art.polar_inertia_kg_m2 = teeter.hub_polar_inertia_kg_m2() + 2.0 * art.flap_inertia_kg_m2;
    teeter.root_cutout_m = art.root_cutout_m;
    let air = |r: Rotor| {
        RotorModel::new(
            r,
            AeroModel::Section(Section::Parametric(ParametricAirfoil::default())),
            Atmosphere::sea_level(),
            ModelOptions {
                inflow: InflowModel::Prescribed {
                    induced_velocity_m_s: 2.0,
                },
                gravity_m_s2: G,
                ..ModelOptions::default()
            },
        )
    };
    let (mt, ma) = (air(teeter), air(art));
    let man = Maneuver {
        shaft_angle_rad: Schedule::Table {
            t_s: vec![0.0, 10.0],
            values: vec![0.1, 0.6],
            interpolation: Interpolation::Linear,
        },
        ..Maneuver::steady(0.1, 25.0, 0.08)
    };
    let (st, sa) = (RotorSystem::new(&mt, &man), RotorSystem::new(&ma, &man));
    let mut worst: f64 = 0.0;
    for (psi, bt, btd) in [(0.3, 0.05, 1.0), (2.0, -0.1, -2.0), (4.4, 0.2, 0.3)] {
        let xt = teeter_state(&mt, psi, 38.0, bt, btd);
        let mut xa = vec![0.0; ma.state_len()];
        xa[StateLayout::PSI] = psi;
        xa[StateLayout::OMEGA] = 38.0;
        let l = ma.layout();
        for n in 0..2 {
            let s = Teeter::sign(n);
            xa[l.beta(n)] = bp + s * bt;
            xa[l.beta_dot(n)] = s * btd;
            assert_eq!(mt.layout().view(&xt).flap_rad(n), xa[l.beta(n)]);
            assert_eq!(mt.layout().view(&xt).flap_rate_rad_s(n), xa[l.beta_dot(n)]);
        }
        let (mut dt, mut da) = (vec![0.0; xt.len()], vec![0.0; xa.len()]);
        st.rhs(0.5, &xt, &mut dt);
        sa.rhs(0.5, &xa, &mut da);
        let avg = 0.5 * (da[l.beta_dot(0)] - da[l.beta_dot(1)]);
        let e = (dt[StateLayout::FLAP0 + 1] - avg).abs() / avg.abs();
        let e_om =
            (dt[StateLayout::OMEGA] - da[StateLayout::OMEGA]).abs() / da[StateLayout::OMEGA].abs();
        worst = worst.max(e).max(e_om);
        assert!(
            e < 1e-12,
            "β̈_T {} vs average {avg}",
            dt[StateLayout::FLAP0 + 1]
        );
        assert!(
            e_om < 1e-12,
            "Ω̇ {} vs {}",
            dt[StateLayout::OMEGA],
            da[StateLayout::OMEGA]
        );
    }
    eprintln!("teeter reduction: worst relative difference {worst:.2e}");
}

/// Zero crossings (downward) of the teeter angle, interpolated linearly.
fn downward_crossings(sys: &RotorSystem, mut x: Vec<f64>, h: f64, steps: usize) -> Vec<f64> {
    let mut rk = Rk4::new(sys.dim());
    let mut out = Vec::new();
    let mut t = 0.0;
    for _ in 0..steps {
        let b0 = x[StateLayout::FLAP0];
        rk.step(sys, t, h, &mut x);
        let b1 = x[StateLayout::FLAP0];
        if b0 > 0.0 && b1 <= 0.0 {
            out.push(t + h * b0 / (b0 - b1));
        }
        t += h;
    }
    out
}

#[test]
fn teeter_frequency_is_one_per_rev_in_vacuum() {
    let model = vacuum_model(uniform_pair(0.0, 0.0, 0.0, 0.0), 0.0);
    let man = Maneuver::steady(0.0, 0.0, 0.0);
    let mut sys = RotorSystem::new(&model, &man);
    sys.hold_rotor_speed = true;
    let omega = 30.0;
    let x = teeter_state(&model, 0.0, omega, 1e-3, 0.0);
    let h = (0.25f64).to_radians() / omega;
    let crossings = downward_crossings(&sys, x, h, 10 * 1440);
    assert!(crossings.len() >= 9);
    let n = crossings.len() - 1;
    let period = (crossings[n] - crossings[0]) / n as f64;
    let rev = 2.0 * PI / omega;
    let err = (period - rev).abs() / rev;
    eprintln!("teeter period {period} s, one revolution {rev} s, relative error {err:.2e}");
    assert!(err < 1e-6, "period {period} vs {rev}");
}

#[test]
fn hovering_teeter_precesses_with_the_shaft() {
    // Linear aero, small angles, no root cutout or tip loss: Lock number γ.
    let (gamma, a, rho, omega, q) = (6.0, 5.73, 1.225, 30.0, 0.02);
    let mut r = uniform_pair(0.0, 0.0, 0.0, 0.0);
    r.root_cutout_m = 0.0;
    r.tip_loss = 1.0;
    r.pivot_distance_m = 0.0;
    r.chord_m = gamma * r.flap_inertia_kg_m2 / (rho * a * RADIUS.powi(4));
    let model = RotorModel::new(
        r,
        AeroModel::Linear {
            lift_slope_per_rad: a,
            cd0: 0.0,
            reverse_flow_fix: false,
        },
        Atmosphere {
            density_kg_m3: rho,
            kinematic_viscosity_m2_s: 1.5e-5,
        },
        ModelOptions {
            rotor_speed_equation: RotorSpeedEquation::Fixed,
            inflow: InflowModel::Prescribed {
                induced_velocity_m_s: 0.0,
            },
            kinematics: Kinematics::SmallAngle,
            yawed_flow: false,
            gravity_m_s2: 0.0,
            ..ModelOptions::default()
        },
    );
    assert!((model.rotor.lock_number(rho, a) - gamma).abs() < 1e-12);
    let man = Maneuver {
        shaft_angle_rad: Schedule::Table {
            t_s: vec![0.0, 100.0],
            values: vec![0.0, 100.0 * q],
            interpolation: Interpolation::Linear,
        },
        ..Maneuver::steady(0.0, 0.0, 0.0)
    };
    assert!((man.inputs(1.0).shaft_rate_rad_s - q).abs() < 1e-15);
    let sys = RotorSystem::new(&model, &man);
    let mut x = teeter_state(&model, 0.0, omega, 0.0, 0.0);
    let n_rev = 720;
    let h = 2.0 * PI / (n_rev as f64 * omega);
    let mut rk = Rk4::new(sys.dim());
    let mut t = 0.0;
    for _ in 0..20 * n_rev {
        rk.step(&sys, t, h, &mut x);
        t += h;
    }
    // First harmonics of β_T(ψ) over one more revolution (trapezoid on a
    // periodic signal: exact for the harmonics).
    let (mut c1, mut s1) = (0.0, 0.0);
    for _ in 0..n_rev {
        let (psi, bt) = (x[StateLayout::PSI], x[StateLayout::FLAP0]);
        c1 += 2.0 * bt * psi.cos() / n_rev as f64;
        s1 += 2.0 * bt * psi.sin() / n_rev as f64;
        rk.step(&sys, t, h, &mut x);
        t += h;
    }
    // Closed form (docs/theory.md §17.5): β_T = (16/γ)(q/Ω) cos ψ + (q/Ω) sin ψ.
    let (c_exact, s_exact) = (16.0 / gamma * q / omega, q / omega);
    let (ec, es) = (
        (c1 - c_exact).abs() / c_exact,
        (s1 - s_exact).abs() / s_exact,
    );
    eprintln!("precession: cos {c1:.6e} vs {c_exact:.6e} ({ec:.1e}), sin {s1:.6e} vs {s_exact:.6e} ({es:.1e})");
    assert!(ec < 1e-3 && es < 1e-3);
}

#[test]
fn teeter_vacuum_invariants() {
    let (u, bp) = (0.12, 0.05);
    let model = vacuum_model(uniform_pair(u, bp, 0.0, 0.0), 0.0);
    let man = Maneuver::steady(0.2, 0.0, 0.0);
    let sys = RotorSystem::new(&model, &man);
    let r = &model.rotor;
    let (ih, s) = (r.flap_inertia_kg_m2, r.first_moment_kg_m());
    let hub = r.hub_polar_inertia_kg_m2();
    let invariants = |x: &[f64]| {
        let (bt, btd, om) = (
            x[StateLayout::FLAP0],
            x[StateLayout::FLAP0 + 1],
            x[StateLayout::OMEGA],
        );
        let mut polar = hub;
        for n in 0..2 {
            let sn = Teeter::sign(n);
            let e_n = sn * u * bt.sin();
            let cb = (bp + sn * bt).cos();
            polar += MASS * e_n * e_n + 2.0 * s * e_n * cb + ih * cb * cb;
        }
        let m_tt = 2.0 * (ih + MASS * u * u) - 4.0 * s * u * bp.sin();
        (polar * om, 0.5 * polar * om * om + 0.5 * m_tt * btd * btd)
    };
    let omega = 30.0;
    let mut x = teeter_state(&model, 0.0, omega, 0.1, 3.0);
    let (h0, e0) = invariants(&x);
    let n_rev = 360;
    let h = 2.0 * PI / (n_rev as f64 * omega);
    let mut rk = Rk4::new(sys.dim());
    let (mut dh, mut de, mut t, mut swing) = (0.0f64, 0.0f64, 0.0, 0.0f64);
    for _ in 0..10 * n_rev {
        rk.step(&sys, t, h, &mut x);
        t += h;
        let (hz, e) = invariants(&x);
        dh = dh.max((hz - h0).abs() / h0.abs());
        de = de.max((e - e0).abs() / e0.abs());
        swing = swing.max(x[StateLayout::FLAP0].abs());
    }
    eprintln!(
        "teeter vacuum invariants: H_z drift {dh:.1e}, E drift {de:.1e}, |β_T| up to {swing:.3}"
    );
    assert!(swing > 0.1, "the beam teeters");
    assert!(dh < 1e-10 && de < 1e-10, "H_z {dh:e}, E {de:e}");
}

#[test]
fn teeter_stops_push_out_only_and_report_contact() {
    let stops = TeeterStops {
        stop_rad: 0.05,
        stiffness_nm_rad: 1e5,
        damping_nm_s_rad: 300.0,
    };
    for bt in [0.051, 0.06, 0.2] {
        for rate in [-50.0, -1.0, 0.0, 1.0, 50.0] {
            assert!(stops.moment_nm(bt, rate) <= 0.0);
            assert!(stops.moment_nm(-bt, rate) >= 0.0);
        }
    }
    assert_eq!(
        stops.moment_nm(0.0501, -100.0),
        0.0,
        "no pull into the stop"
    );
    assert!(stops.moment_nm(0.06, 0.0) < 0.0);
    for bt in [-0.05, 0.0, 0.03, 0.05] {
        assert_eq!(stops.moment_nm(bt, 7.0), 0.0);
    }
    // A beam started swinging fast in vacuum hits the stops; a slow one not.
    let run = |rate: f64| {
        let mut r = uniform_pair(0.05, 0.03, 0.0, 0.0);
        if let Hub::Teetering(t) = &mut r.hub {
            t.stops = Some(stops);
        }
        let model = vacuum_model(r, 0.0);
        let man = Maneuver::steady(0.0, 0.0, 0.0);
        let init = InitialConditions {
            rotor_speed_rad_s: 30.0,
            azimuth_rad: 0.0,
            flap_rad: vec![0.03, 0.03],
            flap_rate_rad_s: vec![rate, -rate],
            induced_velocity_m_s: Some(0.0),
        };
        let spec = SimulationSpec::for_rotor_speed(0.5, 30.0);
        simulate(&model, &man, &init, &spec, &mut NullRecorder).expect("run")
    };
    assert!(run(3.0).stop_contact, "driven onto the stop");
    assert!(!run(0.3).stop_contact, "a small swing stays off the stops");
}

#[test]
fn teetering_hub_needs_two_blades_and_no_offset() {
    let mut r = uniform_pair(0.1, 0.03, 0.0, 0.0);
    assert!(r.validate().is_ok());
    r.blades = 3;
    assert!(r.validate().unwrap_err().contains("2 blades"));
    r.blades = 2;
    r.hinge_offset_m = 0.1;
    assert!(r.validate().is_err());
    r.hinge_offset_m = 0.0;
    if let Hub::Teetering(t) = &mut r.hub {
        t.undersling_m = 5.0;
    }
    assert!(r.validate().unwrap_err().contains("undersling"));
}

/// The pair's hub loads: about the teeter axis the hub receives only the
/// beam's stop, spring and damper moment (its opposite).
#[test]
fn teeter_axis_carries_only_the_spring_moment() {
    let (k, c) = (900.0, 40.0);
    let mut r = uniform_pair(0.1, 0.04, k, c);
    r.root_cutout_m = 0.4;
    let model = RotorModel::new(
        r,
        AeroModel::Section(Section::Parametric(ParametricAirfoil::default())),
        Atmosphere::sea_level(),
        ModelOptions {
            inflow: InflowModel::Prescribed {
                induced_velocity_m_s: 2.0,
            },
            ..ModelOptions::default()
        },
    );
    let man = Maneuver::steady(0.1, 25.0, 0.08);
    let sys = RotorSystem::new(&model, &man);
    for (psi, bt, btd) in [(0.3f64, 0.05, 1.0), (2.0, -0.1, -2.0)] {
        let x = teeter_state(&model, psi, 38.0, bt, btd);
        let ev = sys.evaluate(0.0, &x);
        // One evaluation of the loads for the record and the rates: the same.
        let (mut dx, mut dx_both) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        sys.rhs(0.0, &x, &mut dx);
        assert_eq!(sys.evaluate_with_rates(0.0, &x, &mut dx_both), ev);
        assert_eq!(dx_both, dx);
        let m = ev.hinges.iter().fold([0.0; 3], |a, h| {
            [
                a[0] + h.moment_nm[0],
                a[1] + h.moment_nm[1],
                a[2] + h.moment_nm[2],
            ]
        });
        // Teeter axis −e_ψ1 = (sin ψ, −cos ψ, 0).
        let about_axis = m[0] * psi.sin() - m[1] * psi.cos();
        let beam = -k * bt - c * btd;
        let err = (about_axis + beam).abs() / beam.abs();
        eprintln!(
            "teeter axis: hub moment {about_axis} N·m vs {} ({err:.1e})",
            -beam
        );
        assert!(err < 1e-9, "{about_axis} vs {}", -beam);
    }
}

/// A teetering pair in air (Pitt–Peters with harmonics, the default) for the
/// periodic trim: undersling, precone, forward flight at a fixed Ω.
fn trim_model() -> RotorModel {
    RotorModel::new(
        uniform_pair(0.1, 0.03, 0.0, 0.0),
        AeroModel::Section(Section::Parametric(ParametricAirfoil::default())),
        Atmosphere::sea_level(),
        ModelOptions {
            gravity_m_s2: G,
            ..ModelOptions::default()
        },
    )
}

const TRIM_OMEGA: f64 = 38.0;

/// `revs` revolutions of the fixed-Ω rotor from x with the trim's step
/// (1°): the states at each whole revolution and at each half revolution
/// after, and the thrust summed over the last revolution's step starts.
fn march_fixed_omega(
    model: &RotorModel,
    man: &Maneuver,
    mut x: Vec<f64>,
    revs: usize,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, f64) {
    let mut sys = RotorSystem::new(model, man);
    sys.hold_rotor_speed = true;
    sys.freeze_inputs_at_s = Some(0.0);
    let n = 360;
    let h = 2.0 * PI / (n as f64 * TRIM_OMEGA);
    let mut rk = Rk4::new(x.len());
    let (mut whole, mut half) = (vec![x.clone()], vec![]);
    let mut thrust = 0.0;
    for rev in 0..revs {
        thrust = 0.0;
        for k in 0..n {
            if rev + 1 == revs {
                thrust += sys.total_loads(0.0, &x).thrust_n;
            }
            rk.step(&sys, (rev * n + k) as f64 * h, h, &mut x);
            if k + 1 == n / 2 {
                half.push(x.clone());
            }
        }
        whole.push(x.clone());
    }
    (whole, half, thrust / n as f64)
}

/// The largest scaled difference of two states (β_T in rad, β̇_T/Ω, the
/// inflow states/ΩR), ψ left out.
fn state_gap(model: &RotorModel, a: &[f64], b: &[f64], sign: f64) -> f64 {
    let (t, tr) = model.layout().teeter().unwrap();
    let mut gap = (a[t] - sign * b[t])
        .abs()
        .max((a[tr] - sign * b[tr]).abs() / TRIM_OMEGA);
    let mut inflow = vec![StateLayout::INFLOW];
    if let Some((s, c)) = model.layout().inflow_harmonics() {
        inflow.extend([s, c]);
    }
    for i in inflow {
        gap = gap.max((a[i] - b[i]).abs() / (TRIM_OMEGA * RADIUS));
    }
    gap.max((a[StateLayout::OMEGA] - b[StateLayout::OMEGA]).abs() / TRIM_OMEGA)
}

/// The periodic trim of a teetering pair: half-revolution symmetry
/// β_T(ψ+π) = −β_T(ψ) with the inflow unchanged, and the trimmed state
/// returns to itself over a further whole revolution.
#[test]
fn teetering_trim_is_periodic() {
    use autorotor_core::steady::trim::{TrimOptions, Trimmer};
    let model = trim_model();
    let man = Maneuver::steady(0.12, 30.0, 0.06);
    let mut trimmer = Trimmer::new(&model, &man, TrimOptions::default());
    let trim = trimmer.trim(TRIM_OMEGA, None).unwrap();
    let (t, _) = model.layout().teeter().unwrap();
    eprintln!(
        "teetering trim: {} iterations, residual {:.2e}; β_T(0) = {:.4}°, T = {:.1} N, ⟨Q⟩ = {:.2} N·m",
        trim.iterations,
        trim.residual,
        trim.state[t].to_degrees(),
        trim.averages.thrust_n,
        trim.averages.net_torque_nm
    );
    assert!(trim.residual < 1e-9, "residual {:e}", trim.residual);
    // Forward flight flaps the pair: a teeter angle worth checking.
    assert!(trim.state[t].abs() > 1e-3 || trim.harmonics.a1.abs() > 1e-3);
    assert!(trim.averages.thrust_n > 0.0);
    // Blade 1's flap at ψ = 0 is β_p + β_T.
    assert!((trim.flap_at_0_rad - (0.03 + trim.state[t])).abs() < 1e-15);
    let (whole, half, _) = march_fixed_omega(&model, &man, trim.state.clone(), 1);
    let g_half = state_gap(&model, &half[0], &trim.state, -1.0);
    let g_whole = state_gap(&model, &whole[1], &trim.state, 1.0);
    eprintln!(
        "teetering trim: half-revolution gap {g_half:.2e}, whole-revolution gap {g_whole:.2e}"
    );
    assert!(g_half < 1e-8, "half revolution {g_half:e}");
    assert!(g_whole < 1e-8, "whole revolution {g_whole:e}");
}

/// The teetering trim is the orbit a long fixed-Ω run settles on: from a
/// disturbed start (β_T + 2°, v_0 + 10 %) 60 revolutions later the run is
/// back on the trim's state to 1e-9 and its last revolution's mean thrust
/// matches the trim's to 1e-9 relative (measured: 5e-12 and 4e-14).
#[test]
fn teetering_trim_agrees_with_long_fixed_speed_simulation() {
    use autorotor_core::steady::trim::{TrimOptions, Trimmer};
    let model = trim_model();
    let man = Maneuver::steady(0.12, 30.0, 0.06);
    let trim = Trimmer::new(&model, &man, TrimOptions::default())
        .trim(TRIM_OMEGA, None)
        .unwrap();
    let (t, tr) = model.layout().teeter().unwrap();
    let mut x0 = trim.state.clone();
    x0[t] += 2f64.to_radians();
    x0[tr] -= 0.5;
    x0[StateLayout::INFLOW] *= 1.1;
    let (whole, _, thrust) = march_fixed_omega(&model, &man, x0, 60);
    let gaps: Vec<f64> = [0, 10, 30, 60]
        .iter()
        .map(|&k| state_gap(&model, &whole[k], &trim.state, 1.0))
        .collect();
    let dt = (thrust / trim.averages.thrust_n - 1.0).abs();
    eprintln!(
        "teetering trim vs 60-rev run: gaps at 0/10/30/60 revs {}; thrust {thrust:.3} vs {:.3} N ({dt:.1e})",
        gaps.iter()
            .map(|g| format!("{g:.1e}"))
            .collect::<Vec<_>>()
            .join(", "),
        trim.averages.thrust_n
    );
    assert!(gaps[3] < 1e-9, "{gaps:?}");
    assert!(dt < 1e-9, "thrust {thrust} vs {}", trim.averages.thrust_n);
}

/// In hover (axisymmetric flow) with no undersling, no δ3, no stops and
/// the precone set to the coning an articulated two-blade rotor (e = 0)
/// trims to, the teetering trim has β_T = 0 and the blades of the
/// articulated one: its mean thrust and torque match the articulated
/// trim's to 1e-9 relative.
#[test]
fn teetering_trim_in_hover_matches_the_articulated_pair_at_its_coning() {
    use autorotor_core::steady::trim::{TrimOptions, Trimmer};
    let air = |r: Rotor| {
        RotorModel::new(
            r,
            AeroModel::Section(Section::Parametric(ParametricAirfoil::default())),
            Atmosphere::sea_level(),
            ModelOptions {
                gravity_m_s2: G,
                ..ModelOptions::default()
            },
        )
    };
    let man = Maneuver::steady(0.0, 0.0, 0.1);
    let mut art = uniform_pair(0.0, 0.0, 0.0, 0.0);
    art.hub = Hub::Articulated;
    let ma = air(art.clone());
    let ta = Trimmer::new(&ma, &man, TrimOptions::default())
        .trim(TRIM_OMEGA, None)
        .unwrap();
    let coning = ta.harmonics.a0;
    let mut teeter = uniform_pair(0.0, coning, 0.0, 0.0);
    teeter.polar_inertia_kg_m2 = art.polar_inertia_kg_m2;
    let mt = air(teeter);
    let tt = Trimmer::new(&mt, &man, TrimOptions::default())
        .trim(TRIM_OMEGA, None)
        .unwrap();
    let (t, _) = mt.layout().teeter().unwrap();
    let dt = (tt.averages.thrust_n / ta.averages.thrust_n - 1.0).abs();
    let dq = (tt.averages.aero_torque_nm / ta.averages.aero_torque_nm - 1.0).abs();
    eprintln!(
        "hover: coning {:.4}°, T {:.3} vs {:.3} N ({dt:.1e}), Q {:.3} vs {:.3} N·m ({dq:.1e}), β_T {:.1e}, residuals {:.1e}/{:.1e}",
        coning.to_degrees(),
        tt.averages.thrust_n,
        ta.averages.thrust_n,
        tt.averages.aero_torque_nm,
        ta.averages.aero_torque_nm,
        tt.state[t],
        tt.residual,
        ta.residual
    );
    assert!(coning > 0.0 && ta.harmonics.a1.abs() < 1e-9);
    assert!(tt.state[t].abs() < 1e-9);
    assert!(dt < 1e-9 && dq < 1e-9, "{dt:e} {dq:e}");
}
