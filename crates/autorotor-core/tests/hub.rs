//! Hub loads (docs/theory.md §5.7): the forces and moments the blades put on
//! the hub through their flapping hinges, against physics computed another
//! way — Newton's and Euler's laws with momenta formed from the velocities
//! of §3.1 (not from the accelerations the code uses), the closed-form mean
//! moment of a hinge offset, the mean force of a periodic state, and the
//! moment a flap stop passes.

use crate::support::*;
use autorotor_core::aero::AeroModel;
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::rotor::FlapStops;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
use autorotor_core::numerics::harmonics::flap_harmonics;
use autorotor_core::numerics::integrate::{OdeSystem, Rk4};
use autorotor_core::rotor_system::*;
use autorotor_core::schedule::{Dip, Interpolation, Schedule};
use autorotor_core::simulate::{
    simulate, InitialConditions, Record, Recorder, Settle, SimulationSpec,
};
use autorotor_core::steady::trim::{TrimOptions, Trimmer};
use proptest::prelude::*;
use std::f64::consts::PI;

type V = [f64; 3];

fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn mul(a: V, k: f64) -> V {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: V) -> f64 {
    dot(a, a).sqrt()
}

/// Shaft components to air-path components at shaft angle α (§2):
/// $x_S = -\cos\alpha X_I - \sin\alpha Z_I$, $y_S = -Y_I$,
/// $z_S = -\sin\alpha X_I + \cos\alpha Z_I$.
fn air_path(v: V, alpha: f64) -> V {
    let (s, c) = alpha.sin_cos();
    [-v[0] * c - v[2] * s, -v[1], -v[0] * s + v[2] * c]
}

/// A shaft pitching with constant acceleration and an airspeed changing at
/// a constant rate: every input and its rates consistent in time.
struct Pitching {
    alpha0: f64,
    q0: f64,
    q_dot: f64,
    v0: f64,
    v_dot: f64,
    collective: f64,
    torque: f64,
}

impl InputSource for Pitching {
    fn inputs(&self, t_s: f64) -> Inputs {
        let a = self.alpha0 + self.q0 * t_s + 0.5 * self.q_dot * t_s * t_s;
        let (sin_shaft_angle, cos_shaft_angle) = a.sin_cos();
        Inputs {
            shaft_angle_rad: a,
            sin_shaft_angle,
            cos_shaft_angle,
            shaft_rate_rad_s: self.q0 + self.q_dot * t_s,
            shaft_accel_rad_s2: self.q_dot,
            airspeed_m_s: self.v0 + self.v_dot * t_s,
            airspeed_rate_m_s2: self.v_dot,
            collective_rad: self.collective,
            external_torque_nm: self.torque,
        }
    }
}

/// One blade's axes in shaft components: ê_r, ê_ψ, b̂ (span), n̂ (normal).
fn axes(psi: f64, beta: f64) -> (V, V, V, V) {
    let (sp, cp) = psi.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let er = [cp, sp, 0.0];
    let ep = [-sp, cp, 0.0];
    let z = [0.0, 0.0, 1.0];
    (
        er,
        ep,
        add(mul(er, cb), mul(z, sb)),
        add(mul(er, -sb), mul(z, cb)),
    )
}

/// Linear momentum of the blades relative to the pivot, and their angular
/// momentum about the hub centre, in air-path components, at (t, x): from
/// the element velocities of docs/theory.md §3.1, which are affine in ϱ, and
/// the blade's mass integrals M_b, S_β, I_h.
fn momenta(model: &RotorModel, source: &dyn InputSource, t: f64, x: &[f64]) -> (V, V) {
    let r = &model.rotor;
    let u = source.inputs(t);
    let (e, l, q) = (r.hinge_offset_m, r.pivot_distance_m, u.shaft_rate_rad_s);
    let (mb, s, ih) = (r.blade_mass_kg, r.first_moment_kg_m(), r.flap_inertia_kg_m2);
    let b = model.blades();
    let om = x[StateLayout::OMEGA];
    let (mut p, mut h) = ([0.0; 3], [0.0; 3]);
    for n in 0..b {
        let psi = x[StateLayout::PSI] + 2.0 * PI * n as f64 / b as f64;
        let (beta, bd) = (x[StateLayout::FLAP0 + n], x[StateLayout::FLAP0 + b + n]);
        let (sp, cp) = psi.sin_cos();
        let (sb, cb) = beta.sin_cos();
        let (er, ep, span, _) = axes(psi, beta);
        let z = [0.0, 0.0, 1.0];
        let local = |vr: f64, vp: f64, vz: f64| add(add(mul(er, vr), mul(ep, vp)), mul(z, vz));
        // v = v0 + ϱ v1 (§3.1).
        let v0 = local(q * l * cp, om * e - q * l * sp, -q * e * cp);
        let v1 = local(
            -bd * sb + q * sb * cp,
            om * cb - q * sb * sp,
            bd * cb - q * cb * cp,
        );
        p = add(p, add(mul(v0, mb), mul(v1, s)));
        let root = mul(er, e);
        let hn = add(
            add(
                mul(cross(root, v0), mb),
                mul(add(cross(root, v1), cross(span, v0)), s),
            ),
            mul(cross(span, v1), ih),
        );
        h = add(h, hn);
    }
    let a = u.shaft_angle_rad;
    (air_path(p, a), air_path(h, a))
}

/// The hub force and moment (air-path components) that Newton's and
/// Euler's laws require at (t, x): the air loads and the body force on the
/// blades less the rates of their momenta, taken along the state's own
/// derivative by central differences.
fn newton_euler(sys: &RotorSystem, t: f64, x: &[f64]) -> (V, V) {
    let model = sys.model;
    let r = &model.rotor;
    let ev = sys.evaluate(t, x);
    let mut dx = vec![0.0; x.len()];
    sys.rhs(t, x, &mut dx);
    // Along the line (t + kε, x + kεẋ): the fourth-order central difference
    // of the momenta in k at k = 0 is their rate dp/dt, dh/dt.
    let eps = 5e-4 / x[StateLayout::OMEGA].abs().max(1.0);
    let at = |k: f64| {
        let xs: Vec<f64> = x.iter().zip(&dx).map(|(a, d)| a + k * eps * d).collect();
        momenta(model, sys.source, t + k * eps, &xs)
    };
    let rate = |f: fn(&(V, V)) -> V| {
        let (m2, m1, p1, p2) = (at(-2.0), at(-1.0), at(1.0), at(2.0));
        let d = add(mul(sub(f(&p1), f(&m1)), 8.0), sub(f(&m2), f(&p2)));
        mul(d, 1.0 / (12.0 * eps))
    };
    let p_dot = rate(|m| m.0);
    let h_dot = rate(|m| m.1);
    let (p, _) = momenta(model, sys.source, t, x);

    let u = sys.inputs(t);
    let a = u.shaft_angle_rad;
    let g = model.options.gravity_m_s2;
    // Body force per unit mass −gZ_I − V̇X_I (air-path components).
    let f = [-u.airspeed_rate_m_s2, 0.0, -g];
    let f_s = [
        g * u.sin_shaft_angle + u.airspeed_rate_m_s2 * u.cos_shaft_angle,
        0.0,
        -g * u.cos_shaft_angle + u.airspeed_rate_m_s2 * u.sin_shaft_angle,
    ];
    let e = r.hinge_offset_m;
    let b = model.blades();
    let (mut air_force, mut air_moment) = ([0.0; 3], [0.0; 3]);
    for (n, loads) in ev.blades.iter().enumerate() {
        let psi = x[StateLayout::PSI] + 2.0 * PI * n as f64 / b as f64;
        let (er, ep, span, normal) = axes(psi, x[StateLayout::FLAP0 + n]);
        let fa = [loads.h_force_n, loads.side_force_n, loads.thrust_n];
        air_force = add(air_force, fa);
        // About the hub centre: the resultant at the hinge, the flap moment
        // about the hinge axis −ê_ψ and the lag moment about n̂.
        let m = add(
            add(cross(mul(er, e), fa), mul(ep, -loads.flap_moment_nm)),
            mul(normal, loads.lag_moment_nm),
        );
        // The body force's moment: (M_b e ê_r + S_β b̂) × f.
        let mf = cross(
            add(
                mul(er, r.blade_mass_kg * e),
                mul(span, r.first_moment_kg_m()),
            ),
            f_s,
        );
        air_moment = add(air_moment, add(m, mf));
    }
    let hub_velocity = air_path([r.pivot_distance_m * u.shaft_rate_rad_s, 0.0, 0.0], a);
    let force = sub(
        add(air_path(air_force, a), mul(f, b as f64 * r.blade_mass_kg)),
        p_dot,
    );
    let moment = sub(sub(air_path(air_moment, a), h_dot), cross(hub_velocity, p));
    (force, moment)
}

/// The code's hub loads at (t, x) in air-path components.
fn hub_air_path(sys: &RotorSystem, t: f64, x: &[f64]) -> (V, V, HubLoads) {
    let hub = sys.evaluate(t, x).hub;
    let a = sys.inputs(t).shaft_angle_rad;
    (
        air_path([hub.h_force_n, hub.side_force_n, hub.thrust_n], a),
        air_path(
            [-hub.roll_moment_nm, hub.pitch_moment_nm, hub.yaw_moment_nm],
            a,
        ),
        hub,
    )
}

/// A 30 ft rotor on a pivot 1.2 m below the hub, with flap stops at
/// −2°/+8° (contact for many of the random states) and hinge offset `e`.
fn pitching_model(hinge_offset_m: f64, stops: bool) -> RotorModel {
    let mut model = prototype_model(ModelOptions::default());
    model.rotor.pivot_distance_m = 1.2;
    model.rotor.hinge_offset_m = hinge_offset_m;
    model.rotor.polar_inertia_kg_m2 = 1.1 * 3.0 * model.rotor.blade_polar_inertia_kg_m2(0.0);
    let i_h = model.rotor.flap_inertia_kg_m2;
    model.rotor.flap_stops = stops.then_some(FlapStops {
        up_rad: deg_to_rad(8.0),
        down_rad: deg_to_rad(-2.0),
        stiffness_nm_rad: i_h * 300.0f64.powi(2),
        damping_nm_s_rad: 2.0 * 0.3 * i_h * 300.0,
    });
    model
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    /// Newton and Euler, any state: the code's hub force and moment (from the
    /// accelerations and the hinge's free axis, §5.7) equal the air loads and
    /// body force on the blades less the rates of the blades' linear and
    /// angular momenta, formed independently from the velocities of §3.1 —
    /// with shaft pitch rate and acceleration, a pivot below the hub, an
    /// accelerating flight path, gravity, free rotor speed, flap stops in
    /// and out of contact, and hinge offsets from 0 to 0.5 m. The yaw moment
    /// is the hub's own rotor-speed equation, I_hub Ω̇ − Q_ext.
    #[test]
    fn hub_loads_obey_newton_and_euler(
        omega in 15.0f64..55.0,
        psi in 0.0f64..6.3,
        betas in prop::array::uniform3(-0.1f64..0.25),
        rates in prop::array::uniform3(-3.0f64..3.0),
        v_i in -3.0f64..6.0,
        speed in 0.0f64..50.0,
        alpha in -0.3f64..0.4,
        q in -0.8f64..0.8,
        q_dot in -3.0f64..3.0,
        v_dot in -3.0f64..3.0,
        hinge in 0.0f64..0.5,
        stops in any::<bool>(),
    ) {
        let model = pitching_model(hinge, stops);
        let source = Pitching {
            alpha0: alpha, q0: q, q_dot, v0: speed, v_dot,
            collective: deg_to_rad(6.0), torque: 120.0,
        };
        let sys = RotorSystem::new(&model, &source);
        let mut x = vec![0.0; model.state_len()];
        x[StateLayout::PSI] = psi;
        x[StateLayout::OMEGA] = omega;
        x[StateLayout::INFLOW] = v_i;
        let layout = model.layout();
        for n in 0..3 {
            x[layout.beta(n)] = betas[n];
            x[layout.beta_dot(n)] = rates[n];
        }
        let t = 0.37;
        let (force, moment, hub) = hub_air_path(&sys, t, &x);
        let (force_ne, moment_ne) = newton_euler(&sys, t, &x);
        let r = &model.rotor;
        // Scales: the blades' centrifugal force and moment.
        let force_scale = 3.0 * r.first_moment_kg_m() * omega * omega;
        let moment_scale = 3.0 * r.flap_inertia_kg_m2 * omega * omega;
        let df = norm(sub(force, force_ne)) / force_scale;
        let dm = norm(sub(moment, moment_ne)) / moment_scale;
        prop_assert!(df < 1e-10, "force {force:?} vs {force_ne:?}: {df:e}");
        prop_assert!(dm < 1e-10, "moment {moment:?} vs {moment_ne:?}: {dm:e}");
        // The hub's yaw equation: I_hub Ω̇ = (blades' moment) + Q_ext.
        let mut dx = vec![0.0; x.len()];
        sys.rhs(t, &x, &mut dx);
        // A recorded step's end derivative and record come from one
        // evaluation of the loads: exactly what the two give apart.
        let mut dx_both = vec![0.0; x.len()];
        prop_assert_eq!(sys.evaluate_with_rates(t, &x, &mut dx_both), sys.evaluate(t, &x));
        prop_assert_eq!(&dx_both, &dx);
        let yaw = r.hub_polar_inertia_kg_m2() * dx[StateLayout::OMEGA] - 120.0;
        prop_assert!((hub.yaw_moment_nm - yaw).abs() < 1e-9 * moment_scale,
            "yaw {} vs I_hub Ω̇ − Q_ext = {yaw}", hub.yaw_moment_nm);
        // The scalar forms of docs/theory.md §5.7: each hinge's vertical
        // force and lag couple, term by term.
        let ev = sys.evaluate(t, &x);
        let u = source.inputs(t);
        for n in 0..3 {
            let (fz, c) = scalar_hinge(&model, &u, &x, &dx, n, &ev.blades[n]);
            let h = &ev.hinges[n];
            prop_assert!((h.force_n[2] - fz).abs() < 1e-11 * force_scale,
                "blade {n}: vertical force {} vs {fz}", h.force_n[2]);
            prop_assert!((h.lag_couple_nm - c).abs() < 1e-11 * moment_scale,
                "blade {n}: lag couple {} vs {c}", h.lag_couple_nm);
        }
    }
}

/// Blade n's vertical hinge force F_z and lag couple C as docs/theory.md
/// §5.7 writes them out, from the state x and its derivative dx.
fn scalar_hinge(
    model: &RotorModel,
    u: &Inputs,
    x: &[f64],
    dx: &[f64],
    n: usize,
    air: &autorotor_core::aero::BladeLoads,
) -> (f64, f64) {
    let r = &model.rotor;
    let b = model.blades();
    let (e, l) = (r.hinge_offset_m, r.pivot_distance_m);
    let (mb, s, ih) = (r.blade_mass_kg, r.first_moment_kg_m(), r.flap_inertia_kg_m2);
    let g = model.options.gravity_m_s2;
    let (q, qd, vd) = (
        u.shaft_rate_rad_s,
        u.shaft_accel_rad_s2,
        u.airspeed_rate_m_s2,
    );
    let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
    let (om, omd) = (x[StateLayout::OMEGA], dx[StateLayout::OMEGA]);
    let psi = x[StateLayout::PSI] + 2.0 * PI * n as f64 / b as f64;
    let (beta, bd, bdd) = (
        x[StateLayout::FLAP0 + n],
        x[StateLayout::FLAP0 + b + n],
        dx[StateLayout::FLAP0 + b + n],
    );
    let (sp, cp) = psi.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let fz = air.thrust_n - mb * (g * ca - vd * sa) + mb * l * q * q
        - mb * e * (2.0 * q * om * sp - qd * cp)
        - s * (bdd * cb - bd * bd * sb + 2.0 * q * (bd * sb * cp + om * cb * sp)
            - qd * cb * cp
            - q * q * sb);
    let c = air.lag_moment_nm - s * (g * sa + vd * ca) * sp + s * l * qd * sp
        - e * s * (omd + q * q * sp * cp)
        - ih * (omd * cb - 2.0 * om * bd * sb - 2.0 * q * bd * cb * sp - qd * sb * sp
            + q * q * cb * sp * cp);
    (fz, c)
}

/// One revolution of the periodic state at fixed Ω (the trim's periodic
/// orbit, 360 steps of 1°): per step the state and its evaluation.
fn periodic_revolution(
    model: &RotorModel,
    man: &Maneuver,
    omega: f64,
) -> Vec<(Vec<f64>, Evaluation)> {
    let trim = Trimmer::new(model, man, TrimOptions::default())
        .trim(omega, None)
        .expect("periodic trim");
    let mut sys = RotorSystem::new(model, man);
    sys.hold_rotor_speed = true;
    let n = 360;
    let h = 2.0 * PI / (n as f64 * omega);
    let mut rk = Rk4::new(sys.dim());
    let mut x = trim.state;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * h;
        out.push((x.clone(), sys.evaluate(t, &x)));
        rk.step(&sys, t, h, &mut x);
    }
    out
}

/// One record of a run: time, state, inputs and evaluation.
type Kept = (f64, Vec<f64>, Inputs, Evaluation);

/// Keeps every record of a run.
#[derive(Default)]
struct Keep(Vec<Kept>);

impl Recorder for Keep {
    fn record(&mut self, r: &Record) {
        self.0
            .push((r.t_s, r.state.to_vec(), r.inputs, r.evaluation.clone()));
    }
}

/// The 30 ft rotor's steady flight case, 380 rpm.
fn steady_30ft() -> (Maneuver, f64) {
    (
        Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0)),
        rpm_to_rad_s(380.0),
    )
}

/// A forward-flight run with the shaft pitching (a 4° dip and back).
fn dip_run(model: &RotorModel) -> (Maneuver, Vec<Kept>) {
    let mut man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    man.shaft_angle_rad = Schedule::Dip(Dip {
        base: deg_to_rad(4.0),
        depth: deg_to_rad(4.0),
        start_s: 0.1,
        down_s: 0.4,
        hold_s: 0.0,
        up_s: 0.4,
    });
    let om0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(1.2, om0);
    spec.settle = Settle::Revolutions(10);
    let init = InitialConditions::uniform(model.blades(), om0, deg_to_rad(4.0));
    let mut keep = Keep::default();
    simulate(model, &man, &init, &spec, &mut keep).expect("run");
    (man, keep.0)
}

/// The lag couple of docs/theory.md §5.7 for a blade on a central hinge
/// (e = 0) as a scalar, term by term: the air's lag moment, the body
/// force's, the pivot's, and the blade's in-plane inertia (acceleration of
/// the rotor, Coriolis of flapping, the shaft's pitch).
#[allow(clippy::too_many_arguments)]
fn central_lag_couple(
    r: &autorotor_core::model::rotor::Rotor,
    u: &Inputs,
    g: f64,
    omega: f64,
    omega_dot: f64,
    psi: f64,
    beta: f64,
    beta_dot: f64,
    air_lag_nm: f64,
) -> f64 {
    let (s, ih, l) = (
        r.first_moment_kg_m(),
        r.flap_inertia_kg_m2,
        r.pivot_distance_m,
    );
    let (q, qd) = (u.shaft_rate_rad_s, u.shaft_accel_rad_s2);
    let (sp, cp) = psi.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let along_disk = g * u.sin_shaft_angle + u.airspeed_rate_m_s2 * u.cos_shaft_angle;
    air_lag_nm - s * along_disk * sp + s * l * qd * sp
        - ih * (omega_dot * cb
            - 2.0 * omega * beta_dot * sb
            - 2.0 * q * beta_dot * cb * sp
            - qd * sb * sp
            + q * q * cb * sp * cp)
}

/// (a) With the hinges on the shaft axis (e = 0) and no stops, the hinges
/// pass no flap moment: at every instant of a forward-flight run with the
/// shaft pitching, each blade's moment on the hub has no component about
/// its hinge axis nor about its span, and the hub's roll and pitch moments
/// are exactly the blades' lag couples tilted by their flap angles,
/// −Σ sinβ_n C_n ê_r,n, with C_n formed here term by term (§5.7). They are
/// not zero: a blade without a lag hinge passes its lag moment, and on a
/// coned blade that moment has a component in the hub plane.
#[test]
fn central_hinges_pass_only_the_tilted_lag_couples() {
    let mut model = prototype_model(ModelOptions::default());
    model.rotor.hinge_offset_m = 0.0;
    model.rotor.pivot_distance_m = 1.2;
    let (man, records) = dip_run(&model);
    let sys = RotorSystem::new(&model, &man);
    let r = &model.rotor;
    let b = model.blades();
    let g = model.options.gravity_m_s2;
    let mut dx = vec![0.0; model.state_len()];
    let (mut largest, mut worst) = (0.0f64, 0.0f64);
    for (t, x, u, ev) in &records {
        let omega = x[StateLayout::OMEGA];
        let scale = b as f64 * r.flap_inertia_kg_m2 * omega * omega;
        sys.rhs(*t, x, &mut dx);
        let (mut roll, mut pitch) = (0.0, 0.0);
        for n in 0..b {
            let psi = sys.blade_azimuth_rad(x[StateLayout::PSI], n);
            let (beta, beta_dot) = (x[StateLayout::FLAP0 + n], x[StateLayout::FLAP0 + b + n]);
            let (_, ep, span, _) = axes(psi, beta);
            let m = ev.hinges[n].moment_nm;
            assert!(
                dot(m, ep).abs() < 1e-12 * scale,
                "t = {t}: about the hinge {m:?}"
            );
            assert!(
                dot(m, span).abs() < 1e-12 * scale,
                "t = {t}: about the span {m:?}"
            );
            let c = central_lag_couple(
                r,
                u,
                g,
                omega,
                dx[StateLayout::OMEGA],
                psi,
                beta,
                beta_dot,
                ev.blades[n].lag_moment_nm,
            );
            roll += beta.sin() * c * psi.cos();
            pitch -= beta.sin() * c * psi.sin();
        }
        let d = (ev.hub.roll_moment_nm - roll).abs() + (ev.hub.pitch_moment_nm - pitch).abs();
        worst = worst.max(d / scale);
        largest = largest.max(ev.hub.roll_moment_nm.hypot(ev.hub.pitch_moment_nm));
    }
    assert!(worst < 1e-11, "tilted lag couples: {worst:e} of the scale");
    // Not zero, and far above rounding: tens of N·m.
    assert!(largest > 10.0, "{largest}");
}

/// (b) The mean hub moment of a hinge offset in steady periodic flight
/// against its closed form (docs/theory.md §5.7), from the run's own flap
/// harmonics (numerics/harmonics.rs), the first harmonic of the blade's air
/// thrust and the tilted lag couples:
/// (pitch, roll) = (b/2)e[S_βΩ²(1 − a0²/2 − |β_1|²/8)(a1, b1) − (T_1c, T_1s)]
///               + b⟨sinβ C (−sinψ, cosψ)⟩,
/// to the small-angle terms it leaves out (4.5 a0|β_2| + β_max⁴ of the
/// offset's moment (b/2)eS_βΩ²|β_1|). The classic (b/2)eS_βΩ²(a1, b1) is its
/// first term; each other term is larger than the tolerance.
#[test]
fn mean_hub_moment_of_a_hinge_offset_has_its_closed_form() {
    for hinge in [None, Some(0.5)] {
        let mut model = prototype_model(ModelOptions::default());
        if let Some(e) = hinge {
            model.rotor.hinge_offset_m = e;
        }
        let (man, omega) = steady_30ft();
        let rev = periodic_revolution(&model, &man, omega);
        let r = &model.rotor;
        let (b, n) = (model.blades(), rev.len() as f64);
        let (e, s, ih) = (
            r.hinge_offset_m,
            r.first_moment_kg_m(),
            r.flap_inertia_kg_m2,
        );
        let g = model.options.gravity_m_s2;
        let u = man.inputs(0.0);
        let samples: Vec<(f64, f64)> = rev
            .iter()
            .map(|(x, _)| (x[StateLayout::PSI], x[StateLayout::FLAP0]))
            .collect();
        let hm = flap_harmonics(&samples);
        let (mut pitch, mut roll, mut t1c, mut t1s, mut lag_p, mut lag_r) =
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for (x, ev) in &rev {
            pitch += ev.hub.pitch_moment_nm / n;
            roll += ev.hub.roll_moment_nm / n;
            let psi = x[StateLayout::PSI];
            t1c += 2.0 * ev.blades[0].thrust_n * psi.cos() / n;
            t1s += 2.0 * ev.blades[0].thrust_n * psi.sin() / n;
            for k in 0..b {
                let p = sys_azimuth(psi, k, b);
                let (beta, bd) = (x[StateLayout::FLAP0 + k], x[StateLayout::FLAP0 + b + k]);
                // Ω constant, q = 0: C = L + 2ΩI_h β̇ sinβ − S_β g sinα_s sinψ.
                let c = ev.blades[k].lag_moment_nm + 2.0 * omega * ih * bd * beta.sin()
                    - s * g * u.sin_shaft_angle * p.sin();
                lag_p -= beta.sin() * c * p.sin() / n;
                lag_r += beta.sin() * c * p.cos() / n;
            }
        }
        let k = 0.5 * b as f64 * e * s * omega * omega;
        let amp = hm.a1.hypot(hm.b1);
        let second = hm.a2.hypot(hm.b2);
        let third_order = hm.a0 * hm.a0 / 2.0 + amp * amp / 8.0;
        let shear = [0.5 * b as f64 * e * t1c, 0.5 * b as f64 * e * t1s];
        let closed = [
            k * (1.0 - third_order) * hm.a1 - shear[0] + lag_p,
            k * (1.0 - third_order) * hm.b1 - shear[1] + lag_r,
        ];
        let scale = k * amp;
        let beta_max = hm.a0.abs() + amp + second;
        let tol = scale * (4.5 * hm.a0.abs() * second + beta_max.powi(4));
        println!(
            "e = {e} m: simulated (pitch, roll) = ({pitch:.3}, {roll:.3}) N·m; closed form \
             ({:.3}, {:.3}); differences {:.2e}, {:.2e} of (b/2)eS_βΩ²|β_1| = {scale:.1} N·m \
             (tolerance {:.2e}); classic (b/2)eS_βΩ²(a1, b1) = ({:.3}, {:.3}), off by \
             {:.1} %, {:.1} %; (b/2)e T_1 = ({:.2}, {:.2}), lag couples ({lag_p:.2}, {lag_r:.2})",
            closed[0],
            closed[1],
            (pitch - closed[0]) / scale,
            (roll - closed[1]) / scale,
            tol / scale,
            k * hm.a1,
            k * hm.b1,
            100.0 * (k * hm.a1 / pitch - 1.0),
            100.0 * (k * hm.b1 / roll - 1.0),
            shear[0],
            shear[1],
        );
        println!(
            "  without the third-order factor: {:.2e}, {:.2e}",
            (pitch - closed[0] - k * third_order * hm.a1) / scale,
            (roll - closed[1] - k * third_order * hm.b1) / scale
        );
        assert!(
            (pitch - closed[0]).abs() < tol,
            "pitch {pitch} vs {}",
            closed[0]
        );
        assert!(
            (roll - closed[1]).abs() < tol,
            "roll {roll} vs {}",
            closed[1]
        );
        // Each term matters: leaving any out would fail.
        assert!(scale * third_order > 2.0 * tol);
        assert!(shear[0].hypot(shear[1]) > 10.0 * tol);
        assert!(lag_p.hypot(lag_r) > 10.0 * tol);
    }
}

fn sys_azimuth(psi: f64, n: usize, b: usize) -> f64 {
    psi + 2.0 * PI * n as f64 / b as f64
}

/// (c) The mean force of each hinge in steady periodic flight (q = 0, Ω
/// held): the blade's inertial force is the second derivative of a periodic
/// motion, so over a revolution each blade puts on the hub its mean air
/// load plus its weight — vertically ⟨T_n⟩ − M_b g cosα_s, downwind
/// ⟨H_n⟩ + M_b g sinα_s, sideways ⟨Y_n⟩ — although at each instant it pulls
/// on the hinge with its centrifugal force (here about 200 kN). Smooth
/// linear aerodynamics (the reverse-flow fix off: a polynomial right-hand
/// side), so the revolution's sampled mean is spectrally accurate.
#[test]
fn mean_hinge_force_is_the_air_load_and_the_weight() {
    let mut model = prototype_model(ModelOptions {
        yawed_flow: false,
        ..ModelOptions::default()
    });
    model.aero = AeroModel::Linear {
        lift_slope_per_rad: 5.73,
        cd0: 0.01,
        reverse_flow_fix: false,
    };
    let (man, omega) = steady_30ft();
    let rev = periodic_revolution(&model, &man, omega);
    let r = &model.rotor;
    let (b, n) = (model.blades(), rev.len() as f64);
    let g = model.options.gravity_m_s2;
    let alpha = man.inputs(0.0).shaft_angle_rad;
    let weight = [
        r.blade_mass_kg * g * alpha.sin(),
        0.0,
        -r.blade_mass_kg * g * alpha.cos(),
    ];
    let centrifugal = omega * omega * (r.blade_mass_kg * r.hinge_offset_m + r.first_moment_kg_m());
    let mut hub = [0.0; 3];
    let mut air = [0.0; 3];
    for blade in 0..b {
        let (mut f, mut a) = ([0.0; 3], [0.0; 3]);
        for (_, ev) in &rev {
            f = add(f, mul(ev.hinges[blade].force_n, 1.0 / n));
            let l = &ev.blades[blade];
            a = add(a, mul([l.h_force_n, l.side_force_n, l.thrust_n], 1.0 / n));
        }
        let expected = add(a, weight);
        let d = norm(sub(f, expected));
        assert!(
            d < 1e-10 * centrifugal,
            "blade {blade}: {f:?} vs {expected:?} ({:e} of the centrifugal force)",
            d / centrifugal
        );
        hub = add(hub, f);
        air = add(air, a);
    }
    // The rotor's hub force: ⟨hub thrust⟩ = ⟨T⟩ − b M_b g cosα_s, and the same
    // in HubLoads as in the hinges.
    let mean = |f: fn(&HubLoads) -> f64| rev.iter().map(|(_, ev)| f(&ev.hub)).sum::<f64>() / n;
    let thrust = mean(|h| h.thrust_n);
    let expected = air[2] - b as f64 * r.blade_mass_kg * g * alpha.cos();
    println!(
        "mean hub thrust {thrust} N, mean air thrust {} N, expected {expected} N",
        air[2]
    );
    assert!((thrust - expected).abs() < 1e-10 * centrifugal);
    assert!((mean(|h| h.h_force_n) - hub[0]).abs() < 1e-9);
    assert!((mean(|h| h.side_force_n) - hub[1]).abs() < 1e-9);
}

/// (d) Stop contact passes its moment to the hub. A two-bladed rotor on
/// central hinges has one hinge line: the hub can take a moment about it
/// only from the stops, so at every instant its moment about the line is
/// M_stop,1 − M_stop,2 with the stop law evaluated here, and 0 off the
/// stops. And for the three-bladed rotor with its hinge offset, each
/// blade's moment on the hub about its hinge axis is its stop moment less
/// e times its vertical hinge force.
#[test]
fn stop_contact_moment_reaches_the_hub() {
    let stops = |i_h: f64| FlapStops {
        up_rad: deg_to_rad(6.0),
        down_rad: deg_to_rad(-2.0),
        stiffness_nm_rad: i_h * 400.0f64.powi(2),
        damping_nm_s_rad: 2.0 * 0.4 * i_h * 400.0,
    };
    // Two blades, e = 0.
    let mut model = prototype_model(ModelOptions::default());
    model.rotor.blades = 2;
    model.rotor.hinge_offset_m = 0.0;
    model.rotor.flap_stops = Some(stops(model.rotor.flap_inertia_kg_m2));
    let model = RotorModel::new(
        model.rotor.clone(),
        model.aero.clone(),
        model.atmosphere,
        model.options,
    );
    let law = model.rotor.flap_stops.unwrap();
    let (_, records) = dip_run(&model);
    let (mut in_contact, mut largest, mut worst) = (0, 0.0f64, 0.0f64);
    for (_, x, _, ev) in &records {
        let psi = x[StateLayout::PSI];
        let ep = [-psi.sin(), psi.cos(), 0.0];
        let m = [
            -ev.hub.roll_moment_nm,
            ev.hub.pitch_moment_nm,
            ev.hub.yaw_moment_nm,
        ];
        let about_line = dot(m, ep);
        let m_stop: Vec<f64> = (0..2)
            .map(|k| law.moment_nm(x[StateLayout::FLAP0 + k], x[StateLayout::FLAP0 + 2 + k]))
            .collect();
        let expected = m_stop[0] - m_stop[1];
        if expected != 0.0 {
            in_contact += 1;
        }
        largest = largest.max(expected.abs());
        worst = worst.max((about_line - expected).abs());
    }
    println!(
        "two blades, e = 0: {in_contact} of {} records in contact, largest stop moment {largest:.0} N·m, \
         hub moment about the hinge line off by at most {worst:.2e} N·m",
        records.len()
    );
    assert!(in_contact > 10 && largest > 100.0, "{in_contact} {largest}");
    assert!(worst < 1e-9 * largest, "{worst}");

    // Three blades, the preset's offset.
    let mut model = prototype_model(ModelOptions::default());
    model.rotor.flap_stops = Some(stops(model.rotor.flap_inertia_kg_m2));
    let law = model.rotor.flap_stops.unwrap();
    let e = model.rotor.hinge_offset_m;
    let (_, records) = dip_run(&model);
    let mut in_contact = 0;
    for (_, x, _, ev) in &records {
        for k in 0..3 {
            let psi = sys_azimuth(x[StateLayout::PSI], k, 3);
            let ep = [-psi.sin(), psi.cos(), 0.0];
            let h = &ev.hinges[k];
            let m_stop = law.moment_nm(x[StateLayout::FLAP0 + k], x[StateLayout::FLAP0 + 3 + k]);
            assert_eq!(h.stop_moment_nm, m_stop);
            let about_hinge = dot(h.moment_nm, ep);
            let scale = m_stop.abs() + e * h.force_n[2].abs() + 1.0;
            assert!(
                (about_hinge - (m_stop - e * h.force_n[2])).abs() < 1e-12 * scale,
                "{about_hinge} vs {m_stop} − e·{}",
                h.force_n[2]
            );
            in_contact += usize::from(m_stop != 0.0);
        }
    }
    assert!(in_contact > 10, "{in_contact}");
}

/// A rotor precessing in vacuum (ρ = 0, g = 0, the shaft pitching at a
/// constant q): the hub must supply the gyroscopic moment ω_S × h, so on the
/// hub the blades' mean moment is roll q⟨h_z⟩ ≈ q b J(0) Ω (q > 0 nose up:
/// starboard down for a counter-clockwise rotor), no pitch — carried by the
/// offset hinges' forces and the lag couples alone. With q/Ω = 1/800 the
/// disk lags the shaft by about 5° (b1 ≈ 2q(1+κ)/(κΩ)), and ⟨h_z⟩ = bJ(0)Ω
/// to O(β²).
#[test]
fn precessing_rotor_in_vacuum_needs_the_gyroscopic_moment() {
    let mut model = prototype_model(ModelOptions {
        inflow: InflowModel::Prescribed {
            induced_velocity_m_s: 0.0,
        },
        gravity_m_s2: 0.0,
        ..ModelOptions::default()
    });
    model.atmosphere = Atmosphere {
        density_kg_m3: 0.0,
        kinematic_viscosity_m2_s: 1.5e-5,
    };
    let omega = rpm_to_rad_s(380.0);
    let q = omega / 800.0;
    let mut man = Maneuver::steady(0.0, 0.0, 0.0);
    man.shaft_angle_rad = Schedule::Table {
        t_s: vec![-1.0, 1.0],
        values: vec![-q, q],
        interpolation: Interpolation::Linear,
    };
    let rev = periodic_revolution(&model, &man, omega);
    let n = rev.len() as f64;
    let r = &model.rotor;
    let (mut roll, mut pitch, mut h_z, mut amp) = (0.0, 0.0, 0.0, 0.0f64);
    for (x, ev) in &rev {
        roll += ev.hub.roll_moment_nm / n;
        pitch += ev.hub.pitch_moment_nm / n;
        // h in shaft components: at α_s = 0 the air-path z is the shaft's.
        let (_, h) = momenta(&model, &man, 0.0, x);
        h_z += h[2] / n;
        amp = amp.max(x[StateLayout::FLAP0].abs());
    }
    let gyro = q * r.blades as f64 * r.blade_polar_inertia_kg_m2(0.0) * omega;
    println!(
        "precession: mean roll {roll:.4} N·m, q⟨h_z⟩ = {:.4}, q b J(0) Ω = {gyro:.4}, pitch {pitch:.2e}, |β| ≤ {:.2}°",
        q * h_z,
        amp.to_degrees()
    );
    assert!(
        (roll - q * h_z).abs() < 1e-7 * gyro,
        "{roll} vs {}",
        q * h_z
    );
    assert!(pitch.abs() < 1e-7 * gyro, "{pitch}");
    assert!(
        (roll - gyro).abs() < 2.0 * amp * amp * gyro,
        "{roll} vs {gyro}"
    );
}
