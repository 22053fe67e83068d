//! The two-blade teetering hub (docs/theory.md §17): the blade pair's
//! kinematics, its air loads, the teeter equation and the rotor-speed
//! equation of the pair, and what the pair puts on the hub.
//!
//! Blade n (0-based, $s_1 = +1$, $s_2 = -1$, $\psi_2 = \psi_1 + \pi$) is a
//! blade with the flap angle $\beta_n = \beta_p + s_n\beta_T$ whose root
//! sits at $\mathbf U = -u\\,\hat n_T$ from the hub centre, $\hat n_T$ the
//! normal of the teeter beam. With d'Alembert's principle on the virtual
//! displacements $\partial\mathbf r/\partial\beta_T = u\\,\hat b_T + \varrho
//! s_n\hat n_n$ and $\partial\mathbf r/\partial\psi = (E_n +
//! \varrho\cos\beta_n)\\,e_{\psi n}$ ($E_n = s_nu\sin\beta_T$):
//! $$M_{TT}\ddot\beta_T = \sum_n\big[s_nM_{A,n} + \mathbf F_{A,n}\cdot u\hat b_T\big] + M_T
//!   \\;-\\; \sum_n\big[M_b\mathbf A\cdot u\hat b_T + S_\beta(s_n\mathbf A\cdot\hat n_n + \ddot{\hat b}_n\cdot u\hat b_T)
//!   \\;+\\; I_hs_n\ddot{\hat b}_n\cdot\hat n_n\big]$$
//! $$\Big[I_p - 2I_h\cos^2\beta_p + \sum_nJ_n\Big]\dot\Omega = \sum_nQ_n + Q_{ext}
//!   \\;-\\; \sum_n\big[(M_bE_n + S_\beta\cos\beta_n)\mathbf A\cdot e_{\psi n}
//!   \\;+\\; (S_\beta E_n + I_h\cos\beta_n)\ddot{\hat b}_n\cdot e_{\psi n}\big]$$
//!
//! with $M_{TT} = 2(I_h + M_bu^2) - 4S_\beta u\sin\beta_p$,
//! $J_n = M_bE_n^2 + 2S_\beta E_n\cos\beta_n + I_h\cos^2\beta_n$,
//! $\mathbf A = l\ddot{\mathbf z}_S + \ddot{\mathbf U} - \mathbf f$, and the
//! accelerations $\ddot{\mathbf U}$, $\ddot{\hat b}_n$ taken in the pivot's
//! frame with $\ddot\beta_T = \dot\Omega = 0$ (the mass matrix is diagonal).

use super::hub::V3;
use super::{HingeLoads, Inputs, RotorSpeedEquation, RotorSystem, StateLayout};
use crate::aero::{blade_loads_of, BladeAttitude, BladeFlow, BladeLoads, BladeRoot};
use crate::inflow::{InflowForcing, InflowModel};
use crate::model::rotor::Teeter;

/// One blade of the pair at an instant.
#[derive(Clone, Copy, Debug)]
pub(super) struct PairBlade {
    /// Azimuth ψ_n, flap angle $\beta_p + s_n\beta_T$ and flap rate
    /// $s_n\dot\beta_T$, with their sines and cosines.
    pub attitude: BladeAttitude,
    /// Where the root is and how it moves.
    pub root: BladeRoot,
    /// Pitch change from δ3, rad.
    pub pitch_offset_rad: f64,
}

/// The inertial and body-force parts of the pair's two equations, and the
/// vectors the generalized air forces need.
pub(super) struct PairTerms {
    /// $M_{TT}$, kg·m².
    pub teeter_inertia: f64,
    /// $-\sum_n[\dots]$ of the teeter equation (everything but the air and
    /// the stops, spring and damper), N·m.
    pub teeter_moment: f64,
    /// $\sum_nJ_n$, kg·m².
    pub blade_polar_inertia: f64,
    /// $-\sum_n[\dots]$ of the rotor-speed equation, N·m.
    pub torque: f64,
    /// $u\hat b_T$ in shaft components, m: the air force's arm on $\beta_T$.
    pub beam_arm: V3,
}

/// The second derivative in the pivot's non-rotating frame of a vector
/// with shaft components a, a', a'' (the shaft frame turns at q y_S).
#[inline]
pub(super) fn inertial(u: &Inputs, a: V3, a1: V3, a2: V3) -> V3 {
    let w = V3(0.0, u.shaft_rate_rad_s, 0.0);
    let wd = V3(0.0, u.shaft_accel_rad_s2, 0.0);
    a2 + w.cross(a1) * 2.0 + wd.cross(a) + w.cross(w.cross(a))
}

/// Body force per unit mass $\mathbf f = -gZ_I - \dot VX_I$ in shaft components.
#[inline]
pub(super) fn body_force(g: f64, u: &Inputs) -> V3 {
    let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
    let vd = u.airspeed_rate_m_s2;
    V3(g * sa + vd * ca, 0.0, -g * ca + vd * sa)
}

/// The teeter beam at an instant, in shaft components: blade 1's radial
/// and tangential directions, the root $\mathbf U = -u\hat n_T$ and its
/// first and second rates in the shaft frame.
struct Beam {
    er1: V3,
    ep1: V3,
    /// $u\hat b_T$, m.
    arm: V3,
    root: V3,
    root_rate: V3,
    root_accel: V3,
}

/// One blade's span direction $\hat b_n$, normal $\hat n_n$ and the span's
/// first and second rates in the shaft frame.
struct Span {
    ep: V3,
    cos_beta: f64,
    along: V3,
    normal: V3,
    rate: V3,
    accel: V3,
}

/// The rates of the state x that the kinematics need, with the two
/// accelerations $\ddot\beta_T$ and $\dot\Omega$ given (zero for the
/// equations' right-hand sides, whose mass matrix is diagonal; the actual
/// ones for the hub loads).
#[derive(Clone, Copy)]
struct Motion {
    teeter_rad: f64,
    teeter_rate_rad_s: f64,
    teeter_accel_rad_s2: f64,
    omega_rad_s: f64,
    omega_dot_rad_s2: f64,
    psi_rad: f64,
}

impl Motion {
    fn of(x: &[f64], teeter_accel_rad_s2: f64, omega_dot_rad_s2: f64) -> Motion {
        Motion {
            teeter_rad: x[StateLayout::FLAP0],
            teeter_rate_rad_s: x[StateLayout::FLAP0 + 1],
            teeter_accel_rad_s2,
            omega_rad_s: x[StateLayout::OMEGA],
            omega_dot_rad_s2,
            psi_rad: x[StateLayout::PSI],
        }
    }
}

const Z: V3 = V3(0.0, 0.0, 1.0);

fn beam(undersling_m: f64, m: Motion) -> Beam {
    let uu = undersling_m;
    let (btd, btdd, omega) = (m.teeter_rate_rad_s, m.teeter_accel_rad_s2, m.omega_rad_s);
    let (sp, cp) = m.psi_rad.sin_cos();
    let (st, ct) = m.teeter_rad.sin_cos();
    let er1 = V3(cp, sp, 0.0);
    let ep1 = V3(-sp, cp, 0.0);
    let along = er1 * ct + Z * st;
    let normal = er1 * (-st) + Z * ct;
    Beam {
        er1,
        ep1,
        arm: along * uu,
        root: normal * (-uu),
        root_rate: along * (uu * btd) + ep1 * (uu * st * omega),
        root_accel: normal * (uu * btd * btd)
            + along * (uu * btdd)
            + ep1 * (2.0 * uu * ct * btd * omega + uu * st * m.omega_dot_rad_s2)
            - er1 * (uu * st * omega * omega),
    }
}

fn span(t: &Teeter, beam: &Beam, n: usize, m: Motion) -> Span {
    let sn = Teeter::sign(n);
    let (er, ep) = (beam.er1 * sn, beam.ep1 * sn);
    let (bd, bdd) = (sn * m.teeter_rate_rad_s, sn * m.teeter_accel_rad_s2);
    let omega = m.omega_rad_s;
    let (sb, cb) = t.flap_rad(n, m.teeter_rad).sin_cos();
    let along = er * cb + Z * sb;
    let normal = er * (-sb) + Z * cb;
    Span {
        ep,
        cos_beta: cb,
        along,
        normal,
        rate: normal * bd + ep * (omega * cb),
        accel: normal * bdd - along * (bd * bd)
            + ep * (m.omega_dot_rad_s2 * cb - 2.0 * omega * bd * sb)
            - er * (omega * omega * cb),
    }
}

impl RotorSystem<'_> {
    /// Blade n (0-based) of the teetering pair at state x, with
    /// $(\sin\psi, \cos\psi)$ of the reference azimuth given.
    #[inline]
    pub(super) fn pair_blade(
        &self,
        t: &Teeter,
        psi_sin_cos: (f64, f64),
        x: &[f64],
        n: usize,
    ) -> PairBlade {
        let s = Teeter::sign(n);
        let (bt, btd) = (x[StateLayout::FLAP0], x[StateLayout::FLAP0 + 1]);
        let uu = t.undersling_m;
        let (st, ct) = bt.sin_cos();
        let (sp, cp) = t.precone_rad.sin_cos();
        let (sin_psi, cos_psi) = self.blade_azimuth_sin_cos(psi_sin_cos, n);
        PairBlade {
            attitude: BladeAttitude::new(sin_psi, cos_psi, t.flap_rad(n, bt), s * btd),
            root: BladeRoot {
                offset_m: s * uu * st,
                height_m: self.model.rotor.pivot_distance_m - uu * ct,
                // The root moves at u β̇_T b̂_T (apart from Ω E_n e_ψ):
                // b̂_T·n̂_n = −s_n sin β_p, b̂_T·b̂_n = s_n cos β_p.
                normal_velocity_m_s: -s * uu * btd * sp,
                span_velocity_m_s: s * uu * btd * cp,
            },
            pitch_offset_rad: t.pitch_offset_rad(n, bt),
        }
    }

    /// Air loads on blade n of the teetering pair.
    #[inline]
    pub(super) fn pair_blade_loads(&self, flow: &BladeFlow, pb: &PairBlade) -> BladeLoads {
        let m = self.model;
        let mut flow = *flow;
        flow.collective_rad += pb.pitch_offset_rad;
        blade_loads_of(
            &m.rotor,
            &m.stations,
            &m.aero,
            m.options.kinematics,
            m.options.yawed_flow,
            &flow,
            &pb.root,
            &pb.attitude,
        )
    }

    /// The inertial and body-force terms of the pair's equations at (u, x).
    pub(super) fn pair_terms(&self, u: &Inputs, x: &[f64], t: &Teeter) -> PairTerms {
        let r = &self.model.rotor;
        let (ih, s, mb, l) = (
            r.flap_inertia_kg_m2,
            self.s_beta_kg_m,
            r.blade_mass_kg,
            r.pivot_distance_m,
        );
        let uu = t.undersling_m;
        let motion = Motion::of(x, 0.0, 0.0);
        let bm = beam(uu, motion);
        let zero = V3(0.0, 0.0, 0.0);
        let f = body_force(self.model.options.gravity_m_s2, u);
        let a =
            inertial(u, Z, zero, zero) * l + inertial(u, bm.root, bm.root_rate, bm.root_accel) - f;
        let mut teeter_moment = -2.0 * mb * a.dot(bm.arm);
        let mut torque = 0.0;
        let mut polar = 0.0;
        for n in 0..2 {
            let sn = Teeter::sign(n);
            let sp = span(t, &bm, n, motion);
            let cb = sp.cos_beta;
            let b0 = inertial(u, sp.along, sp.rate, sp.accel);
            teeter_moment -=
                s * (sn * a.dot(sp.normal) + b0.dot(bm.arm)) + ih * sn * b0.dot(sp.normal);
            let e_n = sn * uu * motion.teeter_rad.sin();
            let (a_p, b_p) = (a.dot(sp.ep), b0.dot(sp.ep));
            torque -= (mb * e_n + s * cb) * a_p + (s * e_n + ih * cb) * b_p;
            polar += mb * e_n * e_n + 2.0 * s * e_n * cb + ih * cb * cb;
        }
        let beam_arm = bm.arm;
        PairTerms {
            teeter_inertia: 2.0 * (ih + mb * uu * uu) - 4.0 * s * uu * t.precone_rad.sin(),
            teeter_moment,
            blade_polar_inertia: polar,
            torque,
            beam_arm,
        }
    }

    /// Teeter acceleration $\ddot\beta_T$, rad/s², from the pair's air loads.
    #[inline]
    pub(super) fn teeter_acceleration(
        &self,
        u: &Inputs,
        x: &[f64],
        t: &Teeter,
        loads: &[BladeLoads; 2],
    ) -> f64 {
        let terms = self.pair_terms(u, x, t);
        self.teeter_acceleration_with(&terms, x, t, loads)
    }

    #[inline]
    fn teeter_acceleration_with(
        &self,
        terms: &PairTerms,
        x: &[f64],
        t: &Teeter,
        loads: &[BladeLoads; 2],
    ) -> f64 {
        let mut moment =
            terms.teeter_moment + t.moment_nm(x[StateLayout::FLAP0], x[StateLayout::FLAP0 + 1]);
        for (n, l) in loads.iter().enumerate() {
            let force = V3(l.h_force_n, l.side_force_n, l.thrust_n);
            moment += Teeter::sign(n) * l.flap_moment_nm + force.dot(terms.beam_arm);
        }
        moment / terms.teeter_inertia
    }

    /// Both sides of the pair's rotor-speed equation (net torque N·m,
    /// effective inertia kg·m²), as [`RotorSystem::rotor_torque_balance`].
    pub(super) fn pair_torque_balance(
        &self,
        u: &Inputs,
        x: &[f64],
        t: &Teeter,
        aero_torque_nm: f64,
    ) -> (f64, f64) {
        self.pair_torque_balance_with(&self.pair_terms(u, x, t), u, aero_torque_nm)
    }

    /// [`RotorSystem::pair_torque_balance`] with the pair's terms given.
    #[inline]
    fn pair_torque_balance_with(
        &self,
        terms: &PairTerms,
        u: &Inputs,
        aero_torque_nm: f64,
    ) -> (f64, f64) {
        let r = &self.model.rotor;
        let inertia = r.hub_polar_inertia_kg_m2() + terms.blade_polar_inertia;
        (
            aero_torque_nm + u.external_torque_nm + terms.torque,
            inertia,
        )
    }

    /// The pair's rates: fills the teeter and rotor-speed entries of dx and
    /// returns the aerodynamic torque and the inflow forcing.
    #[inline]
    pub(super) fn pair_rates(
        &self,
        u: &Inputs,
        x: &[f64],
        dx: &mut [f64],
        flow: &BladeFlow,
        t: &Teeter,
        seen: &mut impl FnMut(usize, &BladeLoads),
    ) -> (f64, InflowForcing) {
        let psi = x[StateLayout::PSI].sin_cos();
        let pb = [self.pair_blade(t, psi, x, 0), self.pair_blade(t, psi, x, 1)];
        let loads = [
            self.pair_blade_loads(flow, &pb[0]),
            self.pair_blade_loads(flow, &pb[1]),
        ];
        seen(0, &loads[0]);
        seen(1, &loads[1]);
        let mut torque = 0.0;
        let mut forcing = InflowForcing::default();
        for (b, l) in pb.iter().zip(&loads) {
            torque += l.torque_nm;
            forcing.thrust_n += l.thrust_n;
            if self.model.options.inflow == InflowModel::PittPetersHarmonic {
                forcing.moment_sin_nm += l.thrust_moment_nm * b.attitude.sin_psi;
                forcing.moment_cos_nm += l.thrust_moment_nm * b.attitude.cos_psi;
            }
        }
        // The pair's inertial terms serve both equations: formed once.
        let terms = self.pair_terms(u, x, t);
        dx[StateLayout::FLAP0] = x[StateLayout::FLAP0 + 1];
        dx[StateLayout::FLAP0 + 1] = self.teeter_acceleration_with(&terms, x, t, &loads);
        let full_speed = self.rotor_speed_free()
            && self.model.options.rotor_speed_equation == RotorSpeedEquation::Full;
        dx[StateLayout::OMEGA] = if full_speed {
            let (net, inertia) = self.pair_torque_balance_with(&terms, u, torque);
            net / inertia
        } else {
            self.rotor_acceleration(u, x, torque)
        };
        (torque, forcing)
    }

    /// What the pair puts on the hub (docs/theory.md §17.6), one entry per
    /// blade: the force at the root and the moment about the hub centre;
    /// the beam's stop, spring and damper moment is reported on blade 1.
    pub(super) fn pair_hinge_loads(
        &self,
        u: &Inputs,
        x: &[f64],
        t: &Teeter,
        blades: &[BladeLoads],
        aero_torque_nm: f64,
    ) -> Vec<HingeLoads> {
        let r = &self.model.rotor;
        let (ih, s, mb, l) = (
            r.flap_inertia_kg_m2,
            self.s_beta_kg_m,
            r.blade_mass_kg,
            r.pivot_distance_m,
        );
        let loads = [blades[0], blades[1]];
        let omega_dot = self.rotor_acceleration(u, x, aero_torque_nm);
        let btdd = self.teeter_acceleration(u, x, t, &loads);
        let motion = Motion::of(x, btdd, omega_dot);
        let bm = beam(t.undersling_m, motion);
        let zero = V3(0.0, 0.0, 0.0);
        let f = body_force(self.model.options.gravity_m_s2, u);
        let root_accel =
            inertial(u, Z, zero, zero) * l + inertial(u, bm.root, bm.root_rate, bm.root_accel);
        let beam_moment = t.moment_nm(motion.teeter_rad, motion.teeter_rate_rad_s);
        (0..2)
            .map(|n| {
                let sp = span(t, &bm, n, motion);
                let (ep, normal, along) = (sp.ep, sp.normal, sp.along);
                let span_acc = inertial(u, along, sp.rate, sp.accel);
                let ld = &loads[n];
                let air = V3(ld.h_force_n, ld.side_force_n, ld.thrust_n);
                let force = air + f * mb - root_accel * mb - span_acc * s;
                // ∫ϱ b̂×(F + m f − m a) dϱ = −M_A e_ψ + L_n n̂ + b̂×(S f − S a_root − I_h b̂̈).
                let inner = root_accel * s + span_acc * ih;
                let lag = ld.lag_moment_nm + s * f.dot(ep) - inner.dot(ep);
                let about_root = ep * (-ld.flap_moment_nm)
                    + normal * ld.lag_moment_nm
                    + along.cross(f * s - inner);
                let moment = bm.root.cross(force) + about_root;
                HingeLoads {
                    force_n: [force.0, force.1, force.2],
                    moment_nm: [moment.0, moment.1, moment.2],
                    stop_moment_nm: if n == 0 { beam_moment } else { 0.0 },
                    lag_couple_nm: lag,
                }
            })
            .collect()
    }
}
