//! Equations of motion: per-blade flapping (docs/theory.md §3) coupled to the
//! rotor speed (§4) and the inflow state (§6), integrated in dimensional time.
//!
//! State vector (one entry per blade, each blade integrated individually):
//! $x = (\psi,\ \Omega,\ v_0,\ \beta_1..\beta_b,\ \dot\beta_1..\dot\beta_b,\ [v_s,\ v_c])$,
//! with blade $n$ at $\psi_n = \psi + 2\pi(n-1)/b$ and the harmonic inflow
//! states last, present only with the three-state inflow model
//! ([`StateLayout`] says where each state lives).
//!
//! **F-full** (default), solved for $\ddot\beta$:
//! $$I_h\ddot\beta = M_A - K(\beta)[\Omega^2\sin\beta + 2\Omega q\sin\psi\cos\beta]
//!   \\;+\\; \dot q\cos\psi\\,(I_h + eS_\beta\cos\beta)
//!   \\;-\\; q^2\sin\beta\\,(eS_\beta\cos^2\psi - I_h\cos\beta\sin^2\psi)
//!   \\;-\\; S_\beta(-\mathbf f\cdot\hat n) + S_\beta l\\,(q^2\cos\beta + \dot q\sin\beta\cos\psi)$$
//! where the specific-force term generalises the paper's gravity term
//! (§3, "Generalization"): with the pivot accelerating along the flight path at
//! $\dot V$, $-\mathbf f\cdot\hat n = g(\cos\alpha_s\cos\beta + \sin\alpha_s\sin\beta\cos\psi)
//! \\;+\\; \dot V(\cos\alpha_s\sin\beta\cos\psi - \sin\alpha_s\cos\beta)$; for constant V
//! (the paper) it is exactly the gravity term of F-full.
//!
//! **F-simple** (the paper's Eq. 3): $I_h\ddot\beta = M_A - W d_{CM}
//! \\;-\\; (I_h + eS_\beta)[\Omega^2\beta + 2\Omega q\sin\psi - \dot q\cos\psi]$.
//!
//! **R-full** (default):
//! $$\Big[I_p - \sum_n (J(0)-J(\beta_n))\Big]\dot\Omega = \sum_n Q_n
//!     + \sum_n 2\dot\beta_nK(\beta_n)[\Omega\sin\beta_n + q\sin\psi_n\cos\beta_n]
//!     - q^2\sum_n J(\beta_n)\sin\psi_n\cos\psi_n
//!     + \dot q\sum_n\sin\psi_n[I_h\sin\beta_n\cos\beta_n + eS_\beta\sin\beta_n + l(S_\beta\cos\beta_n + M_be)]
//!     - (g\sin\alpha_s + \dot V\cos\alpha_s)\sum_n\sin\psi_n(M_be + S_\beta\cos\beta_n) + Q_{ext}$$
//!
//! **R-simple** (the paper's Eq. 4): $I_p\dot\Omega = \sum_n Q_n +
//! 2\Omega(I_h + eS_\beta)\sum_n\beta_n\dot\beta_n + Q_{ext}$.
//!
//! **Fixed**: $\dot\Omega = 0$ (trim and oracle tests at constant rotor speed).
//!
//! Flap stops add their contact moment to $M_A$ ([`crate::model::rotor::FlapStops`]).
//!
//! **Hub loads** (§5.7, [`HubLoads`], [`HingeLoads`]): what the blades put on
//! the hub through their hinges — air loads, weight and inertia (with the
//! flap and rotor accelerations of the equations above), the stop contact
//! moment and the lag couples — computed by [`RotorSystem::evaluate`] for
//! output only, never in the right-hand side.

pub mod coefficients;
mod hub;
mod inputs;
mod options;
mod state;
mod teeter;

pub use hub::{HingeLoads, HubLoads};
pub use inputs::{InputSource, Inputs, Maneuver};
pub use options::{FlapEquation, ModelOptions, RotorModel, RotorSpeedEquation};
pub use state::{FlapStates, StateLayout, StateView};

use crate::aero::{blade_loads_of, BladeAttitude, BladeFlow, BladeLoads, BladeRoot};
use crate::inflow::{
    drees_coefficients, pitt_peters_harmonic_rates, pitt_peters_rate, DiskFlow, InflowForcing,
    InflowModel,
};
use crate::model::rotor::Hub;
use crate::numerics::integrate::OdeSystem;
use std::f64::consts::PI;

/// The hub-relative free stream of the momentum theory (§6): in-plane
/// $u = V\cos\alpha_s - lq$, axial $w = V\sin\alpha_s$.
#[inline]
pub fn disk_flow(model: &RotorModel, u: &Inputs) -> DiskFlow {
    DiskFlow {
        in_plane_m_s: u.airspeed_m_s * u.cos_shaft_angle
            - model.rotor.pivot_distance_m * u.shaft_rate_rad_s,
        axial_up_m_s: u.airspeed_m_s * u.sin_shaft_angle,
    }
}

/// First-harmonic induced velocity at the tip $(v_s, v_c)$, m/s, of state
/// `x` at inputs `u` (ψ in the direction of rotation from downwind): the
/// states of the three-state model, Drees' distribution of $v_0$, or 0 for
/// uniform inflow.
#[inline]
pub fn induced_harmonics(model: &RotorModel, u: &Inputs, x: &[f64]) -> (f64, f64) {
    match model.options.inflow {
        InflowModel::PittPetersHarmonic => match model.layout().inflow_harmonics() {
            Some((s, c)) => (x[s], x[c]),
            None => (0.0, 0.0),
        },
        InflowModel::Drees => {
            let v0 = x[StateLayout::INFLOW];
            let tip = x[StateLayout::OMEGA] * model.rotor.radius_m;
            let (k_x, k_y) = drees_coefficients(&disk_flow(model, u), v0, tip);
            (k_y * v0, k_x * v0)
        }
        _ => (0.0, 0.0),
    }
}

/// Rotor loads and derived quantities at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Sum over blades (flap moments summed are not meaningful; see `blades`).
    pub total: BladeLoads,
    /// Per-blade loads.
    pub blades: Vec<BladeLoads>,
    /// Per blade, what it puts on the hub through its hinge (docs/theory.md §5.7).
    pub hinges: Vec<HingeLoads>,
    /// What all the blades put on the hub: forces and moments (§5.7).
    pub hub: HubLoads,
    /// Glauert residual $v_iV\' - T/(2\rho A)$, m²/s².
    pub glauert_residual_m2_s2: f64,
    /// The hub-relative free stream of the momentum theory ([`disk_flow`]).
    pub disk_flow: DiskFlow,
}

/// The coupled ODE system for one run.
pub struct RotorSystem<'a> {
    /// The fixed model: rotor, aerodynamics, air, options, stations.
    pub model: &'a RotorModel,
    /// What drives the rotor (a prescribed manoeuvre, a pilot model, …).
    pub source: &'a dyn InputSource,
    /// Hold Ω constant regardless of the chosen rotor-speed equation.
    pub hold_rotor_speed: bool,
    /// Evaluate the manoeuvre at this time instead of t (settling phase).
    pub freeze_inputs_at_s: Option<f64>,
    /// Precomputed constants.
    s_beta_kg_m: f64,
    blade_spacing_rad: f64,
    /// $(\sin, \cos)$ of each blade's azimuth offset $2\pi n/b$, so that
    /// one sincos of ψ gives every $\psi_n$ by angle addition.
    blade_offsets: Vec<(f64, f64)>,
    /// A blade's polar inertia about the shaft at β = 0, $J(0)$, kg·m².
    blade_polar_inertia_kg_m2: f64,
}

impl<'a> RotorSystem<'a> {
    /// The system of `model` driven by `source`, with Ω free and inputs not frozen.
    pub fn new(model: &'a RotorModel, source: &'a dyn InputSource) -> Self {
        RotorSystem {
            model,
            source,
            hold_rotor_speed: false,
            freeze_inputs_at_s: None,
            s_beta_kg_m: model.rotor.first_moment_kg_m(),
            blade_spacing_rad: 2.0 * PI / model.rotor.blades as f64,
            blade_offsets: (0..model.rotor.blades)
                .map(|n| (2.0 * PI / model.rotor.blades as f64 * n as f64).sin_cos())
                .collect(),
            blade_polar_inertia_kg_m2: model.rotor.blade_polar_inertia_kg_m2(0.0),
        }
    }

    /// Inputs the system sees at time t.
    #[inline]
    pub fn inputs(&self, t_s: f64) -> Inputs {
        self.source.inputs(self.freeze_inputs_at_s.unwrap_or(t_s))
    }

    /// Azimuth of blade n (0-based).
    #[inline]
    pub fn blade_azimuth_rad(&self, psi_rad: f64, n: usize) -> f64 {
        psi_rad + self.blade_spacing_rad * n as f64
    }

    /// $(\sin\psi_n, \cos\psi_n)$ of blade n from $(\sin\psi, \cos\psi)$ of
    /// the reference azimuth, by angle addition with the offset $2\pi n/b$.
    #[inline]
    pub(crate) fn blade_azimuth_sin_cos(
        &self,
        (sin_psi, cos_psi): (f64, f64),
        n: usize,
    ) -> (f64, f64) {
        let (s, c) = self.blade_offsets[n];
        (sin_psi * c + cos_psi * s, cos_psi * c - sin_psi * s)
    }

    /// Articulated blade n's attitude at state x, with $(\sin\psi, \cos\psi)$
    /// of the reference azimuth given.
    #[inline]
    fn articulated_attitude(&self, psi_sin_cos: (f64, f64), x: &[f64], n: usize) -> BladeAttitude {
        let b = self.model.rotor.blades;
        let (sin_psi, cos_psi) = self.blade_azimuth_sin_cos(psi_sin_cos, n);
        BladeAttitude::new(
            sin_psi,
            cos_psi,
            x[StateLayout::FLAP0 + n],
            x[StateLayout::FLAP0 + b + n],
        )
    }

    /// Disk flow for the momentum theory (§6).
    #[inline]
    pub fn disk_flow(&self, u: &Inputs) -> DiskFlow {
        disk_flow(self.model, u)
    }

    #[inline]
    fn blade_flow(&self, u: &Inputs, x: &[f64]) -> BladeFlow {
        let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
        let omega = x[StateLayout::OMEGA];
        let v_i = self.induced_velocity(x);
        let (induced_sin_m_s, induced_cos_m_s) = self.induced_harmonics(u, x);
        BladeFlow {
            omega_rad_s: omega,
            in_plane_m_s: u.airspeed_m_s * ca,
            upflow_m_s: u.airspeed_m_s * sa - v_i,
            induced_sin_m_s,
            induced_cos_m_s,
            shaft_rate_rad_s: u.shaft_rate_rad_s,
            collective_rad: u.collective_rad,
            density_kg_m3: self.model.atmosphere.density_kg_m3,
            kinematic_viscosity_m2_s: self.model.atmosphere.kinematic_viscosity_m2_s,
        }
    }

    /// Induced velocity the aerodynamics uses for a state.
    #[inline]
    fn induced_velocity(&self, x: &[f64]) -> f64 {
        match self.model.options.inflow.prescribed_velocity_m_s() {
            Some(v) => v,
            None => x[StateLayout::INFLOW],
        }
    }

    /// First-harmonic induced velocity at the tip $(v_s, v_c)$, m/s
    /// ([`induced_harmonics`]).
    #[inline]
    pub fn induced_harmonics(&self, u: &Inputs, x: &[f64]) -> (f64, f64) {
        induced_harmonics(self.model, u, x)
    }

    /// Air loads on an articulated blade of attitude `a`.
    #[inline]
    fn articulated_blade_loads(&self, flow: &BladeFlow, a: &BladeAttitude) -> BladeLoads {
        let m = self.model;
        blade_loads_of(
            &m.rotor,
            &m.stations,
            &m.aero,
            m.options.kinematics,
            m.options.yawed_flow,
            flow,
            &BladeRoot::hinge(&m.rotor),
            a,
        )
    }

    /// Loads on blade n (0-based) at (t, x), with its $(\sin\psi_n, \cos\psi_n)$.
    #[inline]
    fn blade(
        &self,
        flow: &BladeFlow,
        psi_sin_cos: (f64, f64),
        x: &[f64],
        n: usize,
    ) -> (BladeLoads, (f64, f64)) {
        let m = self.model;
        if let Hub::Teetering(t) = &m.rotor.hub {
            let pb = self.pair_blade(t, psi_sin_cos, x, n);
            let a = &pb.attitude;
            return (self.pair_blade_loads(flow, &pb), (a.sin_psi, a.cos_psi));
        }
        let a = self.articulated_attitude(psi_sin_cos, x, n);
        (
            self.articulated_blade_loads(flow, &a),
            (a.sin_psi, a.cos_psi),
        )
    }

    /// Rotor loads summed over the blades at (t, x), without allocating.
    pub fn total_loads(&self, t_s: f64, x: &[f64]) -> BladeLoads {
        let u = self.inputs(t_s);
        let flow = self.blade_flow(&u, x);
        let psi = x[StateLayout::PSI].sin_cos();
        let mut total = BladeLoads::default();
        for n in 0..self.model.rotor.blades {
            total.add(&self.blade(&flow, psi, x, n).0);
        }
        total
    }

    /// The thrust and its first moments at (t, x): the forcing of the
    /// harmonic inflow model.
    pub fn inflow_forcing(&self, t_s: f64, x: &[f64]) -> InflowForcing {
        let u = self.inputs(t_s);
        let flow = self.blade_flow(&u, x);
        let psi = x[StateLayout::PSI].sin_cos();
        let mut f = InflowForcing::default();
        for n in 0..self.model.rotor.blades {
            let (loads, (sp, cp)) = self.blade(&flow, psi, x, n);
            f.thrust_n += loads.thrust_n;
            f.moment_sin_nm += loads.thrust_moment_nm * sp;
            f.moment_cos_nm += loads.thrust_moment_nm * cp;
        }
        f
    }

    /// Loads on every blade, what they put on the hub (docs/theory.md
    /// §5.7) and the Glauert residual at (t, x). The hub loads are computed
    /// here only, for output: the equations of motion do not need them.
    pub fn evaluate(&self, t_s: f64, x: &[f64]) -> Evaluation {
        let u = self.inputs(t_s);
        let flow = self.blade_flow(&u, x);
        let psi = x[StateLayout::PSI].sin_cos();
        let blades: Vec<BladeLoads> = (0..self.model.rotor.blades)
            .map(|n| self.blade(&flow, psi, x, n).0)
            .collect();
        self.evaluation_of(&u, x, blades)
    }

    /// [`RotorSystem::evaluate`] and the right-hand side ([`OdeSystem::rhs`],
    /// into `dx`) at (t, x) from one evaluation of the blade loads: a
    /// recorded step's end derivative and its record. Both are exactly what
    /// the two would give apart.
    pub fn evaluate_with_rates(&self, t_s: f64, x: &[f64], dx: &mut [f64]) -> Evaluation {
        let u = self.inputs(t_s);
        let mut blades = vec![BladeLoads::default(); self.model.rotor.blades];
        self.derivatives_seen(&u, x, dx, &mut |n, loads| blades[n] = *loads);
        self.evaluation_of(&u, x, blades)
    }

    /// The evaluation at (u, x) of the blades' loads `blades`: their
    /// total, what they put on the hub and the Glauert residual.
    fn evaluation_of(&self, u: &Inputs, x: &[f64], blades: Vec<BladeLoads>) -> Evaluation {
        let v_i = self.induced_velocity(x);
        let mut total = BladeLoads::default();
        for loads in &blades {
            total.add(loads);
        }
        let disk = self.disk_flow(u);
        let glauert = disk.glauert_residual(v_i, self.thrust_per_2rho_a(total.thrust_n));
        let hinges = self.hinge_loads(u, x, &blades, total.torque_nm);
        Evaluation {
            total,
            hub: HubLoads::of(&hinges),
            hinges,
            blades,
            glauert_residual_m2_s2: glauert,
            disk_flow: disk,
        }
    }

    /// $T/(2\rho A)$, m²/s²; zero in vacuum.
    #[inline]
    pub fn thrust_per_2rho_a(&self, thrust_n: f64) -> f64 {
        let rho = self.model.atmosphere.density_kg_m3;
        if rho > 0.0 {
            thrust_n / (2.0 * rho * self.model.rotor.disk_area_m2())
        } else {
            0.0
        }
    }

    /// Flap acceleration of a blade of attitude `a` from (F-full) or (F-simple).
    #[inline]
    fn flap_acceleration(
        &self,
        u: &Inputs,
        omega: f64,
        a: &BladeAttitude,
        aero_moment_nm: f64,
    ) -> f64 {
        let r = &self.model.rotor;
        let ih = r.flap_inertia_kg_m2;
        let es = r.hinge_offset_m * self.s_beta_kg_m;
        let g = self.model.options.gravity_m_s2;
        let (q, qd) = (u.shaft_rate_rad_s, u.shaft_accel_rad_s2);
        let beta = a.beta_rad;
        let stop = r
            .flap_stops
            .map_or(0.0, |s| s.moment_nm(beta, a.beta_dot_rad_s));
        let (sp, cp) = (a.sin_psi, a.cos_psi);
        let m_total = aero_moment_nm + stop;
        match self.model.options.flap_equation {
            FlapEquation::Full => {
                let (sb, cb) = (a.sin_beta, a.cos_beta);
                let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
                let k = ih * cb + es;
                let specific_force =
                    g * (ca * cb + sa * sb * cp) + u.airspeed_rate_m_s2 * (ca * sb * cp - sa * cb);
                let rhs = m_total - k * (omega * omega * sb + 2.0 * omega * q * sp * cb)
                    + qd * cp * (ih + es * cb)
                    - q * q * sb * (es * cp * cp - ih * cb * sp * sp)
                    - self.s_beta_kg_m * specific_force
                    + self.s_beta_kg_m * r.pivot_distance_m * (q * q * cb + qd * sb * cp);
                rhs / ih
            }
            FlapEquation::Simple => {
                let rhs = m_total
                    - self.s_beta_kg_m * g
                    - (ih + es) * (omega * omega * beta + 2.0 * omega * q * sp - qd * cp);
                rhs / ih
            }
        }
    }

    /// Whether Ω is a free state: not held, and not fixed by the option.
    #[inline]
    fn rotor_speed_free(&self) -> bool {
        !self.hold_rotor_speed
            && self.model.options.rotor_speed_equation != RotorSpeedEquation::Fixed
    }

    /// Rotor acceleration from (R-full) or (R-simple); 0 when Ω is held.
    #[inline]
    fn rotor_acceleration(&self, u: &Inputs, x: &[f64], aero_torque_nm: f64) -> f64 {
        if !self.rotor_speed_free() {
            return 0.0;
        }
        let (torque, inertia) = self.rotor_torque_balance(u, x, aero_torque_nm);
        torque / inertia
    }

    /// Both sides of the rotor-speed equation: (net torque N·m, effective
    /// inertia kg·m²) with net torque = inertia · Ω̇ — the aerodynamic torque,
    /// Q_ext, and the inertial (Coriolis, shaft-motion) and gravity terms of
    /// (R-full), or of (R-simple) when chosen. With Ω held fixed (or the
    /// `Fixed` option) this is the torque that *would* accelerate the rotor,
    /// by (R-full).
    #[inline]
    pub fn rotor_torque_balance(&self, u: &Inputs, x: &[f64], aero_torque_nm: f64) -> (f64, f64) {
        let r = &self.model.rotor;
        let b = r.blades;
        let omega = x[StateLayout::OMEGA];
        let ih = r.flap_inertia_kg_m2;
        let s = self.s_beta_kg_m;
        let e = r.hinge_offset_m;
        let es = e * s;
        if let Hub::Teetering(t) = &r.hub {
            if self.model.options.rotor_speed_equation == RotorSpeedEquation::Simple {
                // Σβ_nβ̇_n = 2β_Tβ̇_T for the pair (e = 0).
                let coriolis = 2.0 * x[StateLayout::FLAP0] * x[StateLayout::FLAP0 + 1];
                let torque = aero_torque_nm + 2.0 * omega * ih * coriolis + u.external_torque_nm;
                return (torque, r.polar_inertia_kg_m2);
            }
            return self.pair_torque_balance(u, x, t, aero_torque_nm);
        }
        if self.model.options.rotor_speed_equation == RotorSpeedEquation::Simple {
            let mut coriolis = 0.0;
            for n in 0..b {
                coriolis += x[StateLayout::FLAP0 + n] * x[StateLayout::FLAP0 + b + n];
            }
            let torque = aero_torque_nm + 2.0 * omega * (ih + es) * coriolis + u.external_torque_nm;
            return (torque, r.polar_inertia_kg_m2);
        }
        let psi = x[StateLayout::PSI].sin_cos();
        let mut blades = BladeSpeedTerms::default();
        for n in 0..b {
            let a = self.articulated_attitude(psi, x, n);
            blades.add(&self.blade_speed_terms(u, omega, &a));
        }
        self.full_torque_balance(u, aero_torque_nm, &blades)
    }

    /// One articulated blade's part of (R-full): its inertial and body-force
    /// torque and its loss of polar inertia $J(0) - J(\beta_n)$.
    #[inline]
    fn blade_speed_terms(&self, u: &Inputs, omega: f64, a: &BladeAttitude) -> BladeSpeedTerms {
        let r = &self.model.rotor;
        let ih = r.flap_inertia_kg_m2;
        let s = self.s_beta_kg_m;
        let e = r.hinge_offset_m;
        let es = e * s;
        let mb_e = r.blade_mass_kg * e;
        let (q, qd) = (u.shaft_rate_rad_s, u.shaft_accel_rad_s2);
        let g = self.model.options.gravity_m_s2;
        let along_disk = g * u.sin_shaft_angle + u.airspeed_rate_m_s2 * u.cos_shaft_angle;
        let (sp, cp) = (a.sin_psi, a.cos_psi);
        let (sb, cb) = (a.sin_beta, a.cos_beta);
        let j = r.blade_mass_kg * e * e + 2.0 * es * cb + ih * cb * cb;
        let k = ih * cb + es;
        BladeSpeedTerms {
            torque_nm: 2.0 * a.beta_dot_rad_s * k * (omega * sb + q * sp * cb)
                - q * q * j * sp * cp
                + qd * sp * (ih * sb * cb + es * sb + r.pivot_distance_m * (s * cb + mb_e))
                - along_disk * sp * (mb_e + s * cb),
            inertia_loss_kg_m2: self.blade_polar_inertia_kg_m2 - j,
        }
    }

    /// (R-full) of the articulated rotor from the blades' summed terms:
    /// (net torque N·m, effective inertia kg·m²).
    #[inline]
    fn full_torque_balance(
        &self,
        u: &Inputs,
        aero_torque_nm: f64,
        blades: &BladeSpeedTerms,
    ) -> (f64, f64) {
        (
            aero_torque_nm + u.external_torque_nm + blades.torque_nm,
            self.model.rotor.polar_inertia_kg_m2 - blades.inertia_loss_kg_m2,
        )
    }
}

/// The blades' parts of (R-full), summed over the blades.
#[derive(Clone, Copy, Debug, Default)]
struct BladeSpeedTerms {
    /// Inertial and body-force torque, N·m.
    torque_nm: f64,
    /// Loss of polar inertia $J(0) - J(\beta_n)$, kg·m².
    inertia_loss_kg_m2: f64,
}

impl BladeSpeedTerms {
    #[inline]
    fn add(&mut self, o: &BladeSpeedTerms) {
        self.torque_nm += o.torque_nm;
        self.inertia_loss_kg_m2 += o.inertia_loss_kg_m2;
    }
}

impl OdeSystem for RotorSystem<'_> {
    fn dim(&self) -> usize {
        self.model.state_len()
    }

    /// $\dot x = f(t, x)$: ψ̇ = Ω, Ω̇ from (R-*), v̇_i from the inflow model,
    /// β̇_n, β̈_n from (F-*).
    fn rhs(&self, t_s: f64, x: &[f64], dx: &mut [f64]) {
        self.derivatives(&self.inputs(t_s), x, dx);
    }
}

impl RotorSystem<'_> {
    /// The right-hand side, as [`OdeSystem::rhs`], and the net torque of
    /// the rotor-speed equation (docs/theory.md §4, R-full) at (t, x)
    /// ([`RotorSystem::rotor_torque_balance`]), N·m, from the same blade
    /// loads: the integrand of a trim's ⟨Q⟩.
    pub fn rhs_with_net_torque(&self, t_s: f64, x: &[f64], dx: &mut [f64]) -> f64 {
        let u = self.inputs(t_s);
        let aero_torque_nm = self.derivatives(&u, x, dx);
        self.rotor_torque_balance(&u, x, aero_torque_nm).0
    }

    /// Fills dx and returns the aerodynamic torque, N·m.
    #[inline]
    fn derivatives(&self, u: &Inputs, x: &[f64], dx: &mut [f64]) -> f64 {
        self.derivatives_seen(u, x, dx, &mut |_, _| {})
    }

    /// [`RotorSystem::derivatives`], showing `seen` each blade's loads
    /// (blade index, loads) as they are formed.
    #[inline]
    fn derivatives_seen(
        &self,
        u: &Inputs,
        x: &[f64],
        dx: &mut [f64],
        seen: &mut impl FnMut(usize, &BladeLoads),
    ) -> f64 {
        let m = self.model;
        let v_i = self.induced_velocity(x);
        let flow = self.blade_flow(u, x);
        let (torque, forcing) = match &m.rotor.hub {
            Hub::Articulated => self.articulated_rates(u, x, dx, &flow, seen),
            Hub::Teetering(t) => self.pair_rates(u, x, dx, &flow, t, seen),
        };
        dx[StateLayout::PSI] = x[StateLayout::OMEGA];
        let in_air = m.atmosphere.density_kg_m3 > 0.0;
        dx[StateLayout::INFLOW] = match m.options.inflow {
            InflowModel::PittPeters if in_air => pitt_peters_rate(
                &self.disk_flow(u),
                v_i,
                self.thrust_per_2rho_a(forcing.thrust_n),
                m.rotor.radius_m,
            ),
            _ => 0.0,
        };
        if let Some((s, c)) = m.layout().inflow_harmonics() {
            let rates = if in_air {
                pitt_peters_harmonic_rates(
                    &self.disk_flow(u),
                    [v_i, x[s], x[c]],
                    &forcing,
                    m.atmosphere.density_kg_m3,
                    m.rotor.radius_m,
                )
            } else {
                [0.0; 3]
            };
            dx[StateLayout::INFLOW] = rates[0];
            dx[s] = rates[1];
            dx[c] = rates[2];
        }
        torque
    }

    /// The articulated blades' rates: fills the flap and rotor-speed entries
    /// of dx and returns the aerodynamic torque and the inflow forcing.
    #[inline]
    fn articulated_rates(
        &self,
        u: &Inputs,
        x: &[f64],
        dx: &mut [f64],
        flow: &BladeFlow,
        seen: &mut impl FnMut(usize, &BladeLoads),
    ) -> (f64, InflowForcing) {
        let m = self.model;
        let b = m.rotor.blades;
        let omega = x[StateLayout::OMEGA];
        let psi = x[StateLayout::PSI].sin_cos();
        let harmonic = m.options.inflow == InflowModel::PittPetersHarmonic;
        // (R-full) sums over the blades: formed in this loop, from the same
        // attitudes, when Ω is free.
        let full_speed =
            self.rotor_speed_free() && m.options.rotor_speed_equation == RotorSpeedEquation::Full;
        let mut speed_terms = BladeSpeedTerms::default();
        let mut torque = 0.0;
        let mut forcing = InflowForcing::default();
        for n in 0..b {
            let a = self.articulated_attitude(psi, x, n);
            let loads = self.articulated_blade_loads(flow, &a);
            seen(n, &loads);
            torque += loads.torque_nm;
            forcing.thrust_n += loads.thrust_n;
            if harmonic {
                forcing.moment_sin_nm += loads.thrust_moment_nm * a.sin_psi;
                forcing.moment_cos_nm += loads.thrust_moment_nm * a.cos_psi;
            }
            if full_speed {
                speed_terms.add(&self.blade_speed_terms(u, omega, &a));
            }
            dx[StateLayout::FLAP0 + n] = a.beta_dot_rad_s;
            dx[StateLayout::FLAP0 + b + n] =
                self.flap_acceleration(u, omega, &a, loads.flap_moment_nm);
        }
        dx[StateLayout::OMEGA] = if full_speed {
            let (net, inertia) = self.full_torque_balance(u, torque, &speed_terms);
            net / inertia
        } else {
            self.rotor_acceleration(u, x, torque)
        };
        (torque, forcing)
    }
}
