//! Periodic trim at a fixed rotor speed (docs/theory.md §8, §10.3).
//!
//! With steady inputs (V, α_s, θ0, Q_ext at t = 0) and Ω held, the flapping of
//! evenly spaced identical blades settles to a **phase-locked periodic
//! solution**: blade n at azimuth ψ + 2π/b repeats blade n+1 at ψ. So the
//! periodic state is the fixed point of the map over **1/b revolution** with
//! the blades relabelled,
//! $$z = (\beta_n, \dot\beta_n, v_i)\big|\_{\psi=0}:\quad
//!   \beta_n(2\pi/b) = \beta_{n+1}(0),\ \dot\beta_n(2\pi/b) = \dot\beta_{n+1}(0),\ v_i(2\pi/b) = v_i(0),$$
//! integrated with the simulator's own RK4 and right-hand side (so a trim is a
//! periodic orbit of exactly the discrete system a simulation runs). The fixed
//! point is found by Newton's method with a finite-difference Jacobian (the
//! shooting/monodromy method), kept while it converges fast (chord method)
//! and reused by warm starts at nearby rotor speeds.
//!
//! A teetering pair (docs/theory.md §17) has one teeter angle $\beta_T$ for
//! both blades; its symmetry is over **half a revolution**, where blade 1
//! takes blade 2's place: $\beta_T(\pi) = -\beta_T(0)$, $\dot\beta_T(\pi) =
//! -\dot\beta_T(0)$, the inflow states (non-rotating) unchanged.
//!
//! Inflow: Pitt–Peters carries $v_i$ as a periodic state; quasi-static solves
//! Glauert with the 1/b-revolution mean thrust (a residual of the same Newton
//! system); prescribed keeps it fixed.
//!
//! From the periodic state one revolution is recorded for the outputs:
//! revolution-averaged loads and coefficients, flap harmonics of blade 1
//! (the paper's Eq. 1), and β at ψ = 0° and 180°.

use crate::inflow::UniformInflow;
use crate::numerics::harmonics::{flap_harmonics, FlapHarmonics};
use crate::numerics::integrate::{OdeSystem, Rk4};
use crate::rotor_system::coefficients::{wind_axes, RotorCoefficients, RotorState};
use crate::rotor_system::{InputSource, Maneuver, RotorModel, RotorSystem, StateLayout};
use crate::simulate::initial_state;
use crate::simulate::InitialConditions;
use std::f64::consts::PI;

/// Options of the periodic trim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimOptions {
    /// Azimuth step, rad (as the simulation's Δψ; default 1°).
    pub step_rad: f64,
    /// Convergence: largest periodicity residual, in rad (flap angle, flap
    /// rate/Ω, induced velocity/ΩR).
    pub tolerance: f64,
    /// If `tolerance` cannot be reached (non-smooth section data can stall
    /// Newton near round-off), a residual below this is still accepted.
    pub accept_tolerance: f64,
    /// Most Newton iterations before the trim fails (or settles for `accept_tolerance`).
    pub max_iterations: usize,
    /// Revolutions of plain time-marching before Newton (a robust start).
    pub warmup_revs: usize,
    /// Revolutions of time-marching allowed when Newton steps fail.
    pub max_march_revs: usize,
}

impl Default for TrimOptions {
    fn default() -> Self {
        TrimOptions {
            step_rad: PI / 180.0,
            tolerance: 1e-11,
            accept_tolerance: 1e-9,
            max_iterations: 40,
            warmup_revs: 2,
            max_march_revs: 40,
        }
    }
}

/// Why a trim failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TrimError {
    /// The periodicity residual did not reach the tolerance (nor
    /// `accept_tolerance`) within the Newton iterations or the time-marching
    /// allowed.
    #[error("periodic trim at {omega_rad_s} rad/s not converged after {iterations} iterations: periodicity residual {residual:e} rad (tolerance {tolerance:e})")]
    NotConverged {
        /// Rotor speed of the trim, rad/s.
        omega_rad_s: f64,
        /// Newton iterations made.
        iterations: usize,
        /// Largest scaled periodicity residual at the end, rad.
        residual: f64,
        /// The tolerance asked for ([`TrimOptions::tolerance`]), rad.
        tolerance: f64,
    },
    /// The rotor speed (rad/s) is not finite and positive.
    #[error("periodic trim needs a rotor speed > 0 (got {0} rad/s)")]
    BadRotorSpeed(f64),
    /// The integrated state became NaN or infinite (e.g. diverging flapping).
    #[error("the state became non-finite while trimming at {omega_rad_s} rad/s")]
    NonFinite {
        /// Rotor speed of the trim, rad/s.
        omega_rad_s: f64,
    },
    /// The initial state could not be formed, or the trim's inputs are missing
    /// (the message says why).
    #[error("{0}")]
    Initial(String),
}

/// Revolution averages at the periodic state (shaft axes; wind axes for lift and drag).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RevolutionAverages {
    /// Thrust along $+z_S$ (up the shaft), N.
    pub thrust_n: f64,
    /// H-force along $x_S$ (downwind, in the hub plane), N.
    pub h_force_n: f64,
    /// Side force along $y_S$, N: to starboard for a counter-clockwise rotor; for a
    /// clockwise one multiply by [`crate::model::rotor::Rotation::lateral_sign`].
    pub side_force_n: f64,
    /// Aerodynamic torque ΣQ_n, N·m (positive accelerating).
    pub aero_torque_nm: f64,
    /// Net torque of the rotor-speed equation (aerodynamic + Q_ext + inertial
    /// and gravity terms), N·m: > 0 means the released rotor speeds up.
    pub net_torque_nm: f64,
    /// Profile power $\int D\'U_{tot}\\,d\varrho$ summed over the blades, W.
    pub profile_power_w: f64,
    /// Rotor lift T cosα_s − H sinα_s, N.
    pub lift_n: f64,
    /// Rotor drag T sinα_s + H cosα_s, N.
    pub drag_n: f64,
    /// Mean uniform induced velocity $v_0$, positive down the shaft, m/s.
    pub induced_velocity_m_s: f64,
    /// Thrust coefficient T/(ρA(ΩR)²), not divided by solidity (0 if not finite).
    pub c_t: f64,
    /// H-force coefficient H/(ρA(ΩR)²) (0 if not finite).
    pub c_h: f64,
    /// Torque coefficient (required), −ΣQ/(ρA(ΩR)²R).
    pub c_q: f64,
    /// Advance ratio μ = V cos α_s/(ΩR), –.
    pub mu: f64,
    /// Inflow ratio λ = (V sin α_s − v_0)/(ΩR), positive up through the disk, –.
    pub lambda: f64,
}

impl RevolutionAverages {
    /// Lift-to-drag ratio, if the drag is not zero.
    pub fn lift_to_drag(&self) -> Option<f64> {
        (self.drag_n != 0.0).then(|| self.lift_n / self.drag_n)
    }
}

/// A periodic trim at fixed Ω.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicTrim {
    /// Rotor speed Ω of the trim (held fixed), rad/s.
    pub omega_rad_s: f64,
    /// Full state vector at ψ = 0 (blade 1 downwind), periodic.
    pub state: Vec<f64>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final periodicity residual, rad.
    pub residual: f64,
    /// Revolution-averaged loads and coefficients.
    pub averages: RevolutionAverages,
    /// Harmonics of blade 1 (all blades share them, shifted).
    pub harmonics: FlapHarmonics,
    /// Flap angle of blade 1 at ψ = 0° (downwind), rad, up positive.
    pub flap_at_0_rad: f64,
    /// Flap angle of blade 1 at ψ = 180° (upwind), rad, up positive.
    pub flap_at_180_rad: f64,
    /// Revolution integral of the Glauert residual relative to T/(2ρA):
    /// ⟨v_iV' − T/(2ρA)⟩ / (⟨T⟩/(2ρA)); 0 for prescribed inflow.
    pub glauert_residual: f64,
}

/// The symmetry the periodic state is shifted by over one segment.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shift {
    /// Articulated hub, b blades: over 1/b revolution blade n takes blade
    /// n+1's place, $\beta_n(2\pi/b) = \beta_{n+1}(0)$.
    Blades(usize),
    /// Teetering pair: over half a revolution blade 1 takes blade 2's
    /// place, $\beta_T(\psi+\pi) = -\beta_T(\psi)$ and the same for the rate.
    Teeter,
}

impl Shift {
    /// Number of flap angles in the unknowns (b, or the one teeter angle).
    fn flap_states(self) -> usize {
        match self {
            Shift::Blades(b) => b,
            Shift::Teeter => 1,
        }
    }
}

/// Reusable workspace for periodic trims of one model and manoeuvre.
pub struct Trimmer<'a> {
    sys: RotorSystem<'a>,
    options: TrimOptions,
    /// How a segment's end state maps onto its start (a hub match here, not in the loops).
    shift: Shift,
    rk: Rk4,
    x: Vec<f64>,
    /// Steps per 1/b revolution.
    n_sub: usize,
    /// The last Jacobian computed and its rotor speed (a warm start's chord).
    last_jacobian: Option<Chord>,
    /// ⟨Q⟩ over the last integrated segment, N·m.
    segment_net_torque_nm: f64,
}

/// The rotor system with one more state, ∫ Q_net dt: integrated by the same
/// RK4 steps from the same blade loads as the motion, it gives a segment's
/// mean net torque to the integrator's order.
struct WithTorqueIntegral<'s, 'a> {
    sys: &'s RotorSystem<'a>,
}

impl OdeSystem for WithTorqueIntegral<'_, '_> {
    fn dim(&self) -> usize {
        self.sys.dim() + 1
    }

    fn rhs(&self, t_s: f64, x: &[f64], dx: &mut [f64]) {
        let n = x.len() - 1;
        dx[n] = self.sys.rhs_with_net_torque(t_s, &x[..n], &mut dx[..n]);
    }
}

/// A converged periodic state (the unknowns at ψ = 0) and its ⟨Q⟩.
struct Solution {
    z: Vec<f64>,
    net_torque_nm: f64,
    iterations: usize,
    residual: f64,
}

/// A Jacobian of the periodicity residual and the rotor speed it was formed
/// at: the chord a warm-started trim reuses (also across nearby inputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Chord {
    omega_rad_s: f64,
    matrix: Vec<Vec<f64>>,
}

impl<'a> Trimmer<'a> {
    /// A trimmer for `maneuver`'s inputs at t = 0 (held constant).
    pub fn new(model: &'a RotorModel, maneuver: &'a Maneuver, options: TrimOptions) -> Self {
        Trimmer::driven_by(model, maneuver, options)
    }

    /// A trimmer for the inputs of any source at t = 0 (held constant): a
    /// simulation settles to the periodic state of its own source this way
    /// ([`crate::simulate::Settle::Periodic`]).
    pub fn driven_by(
        model: &'a RotorModel,
        source: &'a dyn InputSource,
        options: TrimOptions,
    ) -> Self {
        let mut sys = RotorSystem::new(model, source);
        sys.hold_rotor_speed = true;
        sys.freeze_inputs_at_s = Some(0.0);
        let b = model.blades();
        let mut n_sub = ((2.0 * PI / (b as f64 * options.step_rad)).round() as usize).max(2);
        if (b * n_sub) % 2 == 1 {
            n_sub += 1; // so that ψ = 180° falls on a step of the recorded revolution
        }
        let shift = match model.rotor.teeter() {
            Some(_) => Shift::Teeter,
            None => Shift::Blades(b),
        };
        Trimmer {
            rk: Rk4::new(model.state_len() + 1),
            shift,
            x: vec![0.0; model.state_len() + 1],
            sys,
            options,
            n_sub,
            last_jacobian: None,
            segment_net_torque_nm: f64::NAN,
        }
    }

    fn model(&self) -> &RotorModel {
        self.sys.model
    }

    /// The trim options in use.
    pub fn options(&self) -> TrimOptions {
        self.options
    }

    /// Use `options` for the trims from now on (the same azimuth step:
    /// a different step is a different discrete system, and the chord and
    /// states carried over would not fit it).
    pub fn set_options(&mut self, options: TrimOptions) {
        debug_assert_eq!(options.step_rad, self.options.step_rad);
        self.options = options;
    }

    /// The last Jacobian formed (for a trim at nearby inputs).
    pub fn chord(&self) -> Option<&Chord> {
        self.last_jacobian.as_ref()
    }

    /// Reuse `chord` (from a trim at nearby inputs) in the next warm start.
    pub fn set_chord(&mut self, chord: Chord) {
        self.last_jacobian = Some(chord);
    }

    /// Number of unknowns: 2b flap states (a teetering hub: β_T and its
    /// rate), plus v_0 unless prescribed, plus the harmonic inflow states.
    fn unknowns(&self) -> usize {
        2 * self.shift.flap_states() + self.model().options.inflow.unknown_states()
    }

    /// Residual scale factors (to rad) for (flap angle, flap rate, inflow).
    fn scales(&self, omega: f64) -> (f64, f64) {
        let r = self.model().rotor.radius_m;
        (1.0 / omega, 1.0 / (omega * r))
    }

    /// Integrate 1/b revolution from z at Ω and return the scaled residual.
    fn segment_residual(
        &mut self,
        omega: f64,
        z: &[f64],
        out: &mut [f64],
    ) -> Result<(), TrimError> {
        let b = self.model().blades();
        let f = self.shift.flap_states();
        let inflow = self.model().options.inflow;
        self.load(omega, z);
        let h = 2.0 * PI / (b as f64 * self.n_sub as f64 * omega);
        let mut thrust_sum = 0.0;
        let n_state = self.x.len() - 1;
        let system = WithTorqueIntegral { sys: &self.sys };
        for k in 0..self.n_sub {
            if inflow.is_quasi_static() {
                thrust_sum += self.sys.total_loads(0.0, &self.x[..n_state]).thrust_n;
            }
            self.rk.step(&system, k as f64 * h, h, &mut self.x);
        }
        if self.x.iter().any(|v| !v.is_finite()) {
            return Err(TrimError::NonFinite { omega_rad_s: omega });
        }
        self.segment_net_torque_nm = self.x[n_state] / (self.n_sub as f64 * h);
        let (rate_scale, inflow_scale) = self.scales(omega);
        match self.shift {
            Shift::Blades(b) => {
                for n in 0..b {
                    let next = (n + 1) % b;
                    out[n] = self.x[StateLayout::FLAP0 + n] - z[next];
                    out[b + n] = (self.x[StateLayout::FLAP0 + b + n] - z[b + next]) * rate_scale;
                }
            }
            // Blade 1 at ψ + π is blade 2 at ψ: β_T(π) = −β_T(0).
            Shift::Teeter => {
                out[0] = self.x[StateLayout::FLAP0] + z[0];
                out[1] = (self.x[StateLayout::FLAP0 + 1] + z[1]) * rate_scale;
            }
        }
        // The uniform and harmonic inflow (non-rotating) repeat unshifted.
        if let Some((s, c)) = self.model().layout().inflow_harmonics() {
            out[2 * f + 1] = (self.x[s] - z[2 * f + 1]) * inflow_scale;
            out[2 * f + 2] = (self.x[c] - z[2 * f + 2]) * inflow_scale;
        }
        match inflow.uniform() {
            UniformInflow::Lag => {
                out[2 * f] = (self.x[StateLayout::INFLOW] - z[2 * f]) * inflow_scale
            }
            UniformInflow::QuasiStatic => {
                let u = self.sys.inputs(0.0);
                let t_mean = thrust_sum / self.n_sub as f64;
                let g = self
                    .sys
                    .disk_flow(&u)
                    .glauert_residual(z[2 * f], self.sys.thrust_per_2rho_a(t_mean));
                out[2 * f] = g * inflow_scale * inflow_scale;
            }
            UniformInflow::Prescribed { .. } => {}
        }
        Ok(())
    }

    /// Set the work state from unknowns z at ψ = 0.
    fn load(&mut self, omega: f64, z: &[f64]) {
        let f = self.shift.flap_states();
        self.x.fill(0.0);
        self.x[StateLayout::PSI] = 0.0;
        self.x[StateLayout::OMEGA] = omega;
        self.x[StateLayout::FLAP0..StateLayout::FLAP0 + 2 * f].copy_from_slice(&z[..2 * f]);
        self.x[StateLayout::INFLOW] = match self.model().options.inflow.prescribed_velocity_m_s() {
            Some(v) => v,
            None => z[2 * f],
        };
        if let Some((s, c)) = self.model().layout().inflow_harmonics() {
            self.x[s] = z[2 * f + 1];
            self.x[c] = z[2 * f + 2];
        }
    }

    /// Unknowns from a full state vector.
    fn unknowns_of(&self, state: &[f64]) -> Vec<f64> {
        let f = self.shift.flap_states();
        let mut z = state[StateLayout::FLAP0..StateLayout::FLAP0 + 2 * f].to_vec();
        if self.unknowns() > 2 * f {
            z.push(state[StateLayout::INFLOW]);
        }
        if let Some((s, c)) = self.model().layout().inflow_harmonics() {
            z.push(state[s]);
            z.push(state[c]);
        }
        z
    }

    /// Periodic trim at Ω, starting from `guess` (a full state vector, e.g. a
    /// neighbouring trim's) or from a flat rotor with consistent inflow.
    pub fn trim(
        &mut self,
        omega_rad_s: f64,
        guess: Option<&[f64]>,
    ) -> Result<PeriodicTrim, TrimError> {
        let s = self.solve(omega_rad_s, guess)?;
        Ok(self.record_revolution(omega_rad_s, &s.z, s.iterations, s.residual))
    }

    /// [`Trimmer::trim`] warm-started from `guess` when there is one, and
    /// cold when there is none or the warm start fails (the flapping may
    /// have left the branch the guess is on).
    pub fn trim_from(
        &mut self,
        omega_rad_s: f64,
        guess: Option<&[f64]>,
    ) -> Result<PeriodicTrim, TrimError> {
        match guess.map(|g| self.trim(omega_rad_s, Some(g))) {
            Some(Ok(t)) => Ok(t),
            _ => self.trim(omega_rad_s, None),
        }
    }

    /// [`Trimmer::net_torque`], warm or cold as [`Trimmer::trim_from`].
    pub fn net_torque_from(
        &mut self,
        omega_rad_s: f64,
        guess: Option<&[f64]>,
    ) -> Result<(f64, Vec<f64>), TrimError> {
        match guess.map(|g| self.net_torque(omega_rad_s, Some(g))) {
            Some(Ok(t)) => Ok(t),
            _ => self.net_torque(omega_rad_s, None),
        }
    }

    /// The revolution-mean net torque ⟨Q⟩ (N·m) of the periodic trim at Ω
    /// and its periodic state vector, without the other outputs of
    /// [`Trimmer::trim`] (one integration fewer).
    pub fn net_torque(
        &mut self,
        omega_rad_s: f64,
        guess: Option<&[f64]>,
    ) -> Result<(f64, Vec<f64>), TrimError> {
        let s = self.solve(omega_rad_s, guess)?;
        self.load(omega_rad_s, &s.z);
        let n_state = self.x.len() - 1;
        Ok((s.net_torque_nm, self.x[..n_state].to_vec()))
    }

    fn solve(&mut self, omega_rad_s: f64, guess: Option<&[f64]>) -> Result<Solution, TrimError> {
        let omega = omega_rad_s;
        if !(omega.is_finite() && omega > 0.0) {
            return Err(TrimError::BadRotorSpeed(omega));
        }
        let b = self.model().blades();
        let m = self.unknowns();
        let mut z = match guess {
            Some(g) => self.unknowns_of(g),
            None => {
                let init = InitialConditions::uniform(b, omega, 0.05);
                let x0 = initial_state(self.sys.model, self.sys.source, &init)
                    .map_err(|e| TrimError::Initial(e.to_string()))?;
                self.unknowns_of(&x0)
            }
        };
        // Warm-up: march whole revolutions (kills the fast transients).
        if guess.is_none() {
            self.march(omega, &mut z, self.options.warmup_revs * b)?;
        }

        let mut r = vec![0.0; m];
        let mut r_trial = vec![0.0; m];
        // A warm start also reuses the last Jacobian if it is from a nearby Ω.
        let mut jac: Option<Vec<Vec<f64>>> = match (guess, &self.last_jacobian) {
            (Some(_), Some(c)) if (c.omega_rad_s / omega - 1.0).abs() < 0.2 => {
                Some(c.matrix.clone())
            }
            _ => None,
        };
        self.segment_residual(omega, &z, &mut r)?;
        let mut net_torque_nm = self.segment_net_torque_nm;
        let mut norm = max_abs(&r);
        let mut iterations = 0;
        let mut marched = 0;
        let tolerance = self.options.tolerance;
        let not_converged = |iterations, residual| TrimError::NotConverged {
            omega_rad_s: omega,
            iterations,
            residual,
            tolerance,
        };
        while norm > self.options.tolerance {
            if iterations >= self.options.max_iterations {
                if norm <= self.options.accept_tolerance {
                    break;
                }
                return Err(not_converged(iterations, norm));
            }
            iterations += 1;
            let (j, fresh) = match jac.take() {
                Some(j) => (j, false),
                None => {
                    let j = self.jacobian(omega, &z, &r)?;
                    self.last_jacobian = Some(Chord {
                        omega_rad_s: omega,
                        matrix: j.clone(),
                    });
                    (j, true)
                }
            };
            // Newton step with backtracking: halve it until the residual drops.
            let mut accepted = None;
            if let Some(step) = solve(&j, &r) {
                let mut lambda = 1.0;
                for _ in 0..8 {
                    let trial: Vec<f64> = z
                        .iter()
                        .zip(&step)
                        .map(|(zi, si)| zi - lambda * si)
                        .collect();
                    if self.segment_residual(omega, &trial, &mut r_trial).is_ok()
                        && max_abs(&r_trial) < norm
                    {
                        accepted = Some((trial, self.segment_net_torque_nm));
                        break;
                    }
                    lambda *= 0.5;
                }
            }
            match accepted {
                Some((trial, q)) => {
                    net_torque_nm = q;
                    let n_new = max_abs(&r_trial);
                    // Keep the Jacobian, with Broyden's rank-one update, while
                    // it converges fast; otherwise form a fresh one.
                    if n_new < 0.3 * norm {
                        jac = Some(broyden_update(j, &z, &trial, &r, &r_trial));
                    }
                    z = trial;
                    r.copy_from_slice(&r_trial);
                    norm = n_new;
                }
                // A reused Jacobian went stale: the next iteration makes a fresh one.
                None if !fresh => {}
                // Even a fresh Newton step fails (a non-smooth stall break, or a
                // slow mode making the Jacobian nearly singular): time-march,
                // which contracts towards the attracting orbit, then retry.
                None => {
                    if norm <= self.options.accept_tolerance {
                        break;
                    }
                    if marched >= self.options.max_march_revs {
                        return Err(not_converged(iterations, norm));
                    }
                    self.march(omega, &mut z, 5 * b)?;
                    marched += 5;
                    self.segment_residual(omega, &z, &mut r)?;
                    net_torque_nm = self.segment_net_torque_nm;
                    norm = max_abs(&r);
                }
            }
        }
        Ok(Solution {
            z,
            net_torque_nm,
            iterations,
            residual: norm,
        })
    }

    /// Time-march `segments` × 1/b revolution from z (relabelling the blades).
    fn march(&mut self, omega: f64, z: &mut [f64], segments: usize) -> Result<(), TrimError> {
        let f = self.shift.flap_states();
        let mut r = vec![0.0; z.len()];
        for _ in 0..segments {
            self.segment_residual(omega, z, &mut r)?;
            match self.shift {
                Shift::Blades(b) => {
                    for n in 0..b {
                        let next = (n + 1) % b;
                        z[next] = self.x[StateLayout::FLAP0 + n];
                        z[b + next] = self.x[StateLayout::FLAP0 + b + n];
                    }
                }
                Shift::Teeter => {
                    z[0] = -self.x[StateLayout::FLAP0];
                    z[1] = -self.x[StateLayout::FLAP0 + 1];
                }
            }
            if self.model().options.inflow.is_dynamic() {
                z[2 * f] = self.x[StateLayout::INFLOW];
            }
            if let Some((s, c)) = self.model().layout().inflow_harmonics() {
                z[2 * f + 1] = self.x[s];
                z[2 * f + 2] = self.x[c];
            }
        }
        Ok(())
    }

    /// Forward-difference Jacobian of the scaled segment residual.
    fn jacobian(&mut self, omega: f64, z: &[f64], r0: &[f64]) -> Result<Vec<Vec<f64>>, TrimError> {
        let m = z.len();
        let b = self.shift.flap_states();
        let (rate_scale, inflow_scale) = self.scales(omega);
        let mut jac = vec![vec![0.0; m]; m];
        let mut zp = z.to_vec();
        let mut rp = vec![0.0; m];
        for col in 0..m {
            // Perturbations of 1e-7 rad in the scaled variables.
            let delta = 1e-7
                * if col < b {
                    1.0
                } else if col < 2 * b {
                    1.0 / rate_scale
                } else {
                    1.0 / inflow_scale
                };
            zp[col] = z[col] + delta;
            self.segment_residual(omega, &zp, &mut rp)?;
            zp[col] = z[col];
            for row in 0..m {
                jac[row][col] = (rp[row] - r0[row]) / delta;
            }
        }
        Ok(jac)
    }

    /// Record one revolution from the periodic state z.
    fn record_revolution(
        &mut self,
        omega: f64,
        z: &[f64],
        iterations: usize,
        residual: f64,
    ) -> PeriodicTrim {
        let model = self.sys.model;
        let b = model.blades();
        let layout = model.layout();
        self.load(omega, z);
        let n_state = self.x.len() - 1;
        let state = self.x[..n_state].to_vec();
        // Rotor totals are 1/b-periodic and blade n over this segment is
        // blade 1 at ψ + 2π(n−1)/b: one segment gives the whole revolution.
        let n_sub = self.n_sub;
        let n_rev = b * n_sub;
        let h = 2.0 * PI / (n_rev as f64 * omega);
        let u = self.sys.inputs(0.0);
        let disk = self.sys.disk_flow(&u);
        let mut avg = RevolutionAverages::default();
        let mut samples = vec![(0.0, 0.0); n_rev];
        let system = WithTorqueIntegral { sys: &self.sys };
        for k in 0..n_sub {
            let loads = self.sys.total_loads(0.0, &self.x[..n_state]);
            avg.thrust_n += loads.thrust_n;
            avg.h_force_n += loads.h_force_n;
            avg.side_force_n += loads.side_force_n;
            avg.aero_torque_nm += loads.torque_nm;
            avg.profile_power_w += loads.profile_power_w;
            avg.induced_velocity_m_s += self.x[StateLayout::INFLOW];
            for n in 0..b {
                let j = n * n_sub + k;
                samples[j] = (
                    2.0 * PI * j as f64 / n_rev as f64,
                    layout.blade_flap(n, self.x[layout.flap_source(n)], false),
                );
            }
            self.rk.step(&system, k as f64 * h, h, &mut self.x);
        }
        // ⟨Q⟩ as the solution's: by RK4 along the segment (the sums above
        // are rectangle rules at the step starts).
        avg.net_torque_nm = self.x[n_state] / (n_sub as f64 * h);
        let flap_at_180 = samples[n_rev / 2].1;
        let v_end = self.x[StateLayout::INFLOW];
        let n = n_sub as f64;
        for v in [
            &mut avg.thrust_n,
            &mut avg.h_force_n,
            &mut avg.side_force_n,
            &mut avg.aero_torque_nm,
            &mut avg.profile_power_w,
            &mut avg.induced_velocity_m_s,
        ] {
            *v /= n;
        }
        let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
        (avg.lift_n, avg.drag_n) = wind_axes(avg.thrust_n, avg.h_force_n, sa, ca);
        let c = RotorCoefficients::of(
            model,
            &RotorState {
                omega_rad_s: omega,
                thrust_n: avg.thrust_n,
                h_force_n: avg.h_force_n,
                aero_torque_nm: avg.aero_torque_nm,
                airspeed_m_s: u.airspeed_m_s,
                sin_alpha: sa,
                cos_alpha: ca,
                induced_velocity_m_s: avg.induced_velocity_m_s,
            },
        );
        if c.c_t.is_finite() {
            (avg.c_t, avg.c_h, avg.c_q) = (c.c_t, c.c_h, c.c_q);
        }
        (avg.mu, avg.lambda) = (c.mu, c.inflow_ratio);
        let r = model.rotor.radius_m;
        let t_scale = self.sys.thrust_per_2rho_a(avg.thrust_n);
        let glauert_residual = match model.options.inflow.uniform() {
            UniformInflow::Prescribed { .. } => 0.0,
            // Exact integral of the residual over the (1/b-periodic) segment:
            // RK4 integrates v̇ = −(3π/4R)·residual, so
            // ∫residual = −(4R/3π)(v_end − v_start).
            UniformInflow::Lag => {
                -(4.0 * r / (3.0 * PI)) * (v_end - state[StateLayout::INFLOW])
                    / (n * h)
                    / t_scale.abs().max(f64::MIN_POSITIVE)
            }
            UniformInflow::QuasiStatic => {
                disk.glauert_residual(state[StateLayout::INFLOW], t_scale)
                    / t_scale.abs().max(f64::MIN_POSITIVE)
            }
        };
        PeriodicTrim {
            omega_rad_s: omega,
            flap_at_0_rad: layout.blade_flap(0, state[layout.flap_source(0)], false),
            state,
            iterations,
            residual,
            averages: avg,
            harmonics: flap_harmonics(&samples),
            flap_at_180_rad: flap_at_180,
            glauert_residual,
        }
    }
}

/// Broyden's ("good") update of J for the step z0 → z1 with residuals
/// r0 → r1: J + (Δr − J·Δz) Δzᵀ / (Δzᵀ Δz), the least change of J that maps
/// Δz to Δr.
fn broyden_update(
    mut j: Vec<Vec<f64>>,
    z0: &[f64],
    z1: &[f64],
    r0: &[f64],
    r1: &[f64],
) -> Vec<Vec<f64>> {
    let dz: Vec<f64> = z1.iter().zip(z0).map(|(a, b)| a - b).collect();
    let dz2: f64 = dz.iter().map(|x| x * x).sum();
    if !(dz2 > 0.0 && dz2.is_finite()) {
        return j;
    }
    for (row, (a, b)) in j.iter_mut().zip(r1.iter().zip(r0)) {
        let predicted: f64 = row.iter().zip(&dz).map(|(jk, dk)| jk * dk).sum();
        let f = ((a - b) - predicted) / dz2;
        for (jk, dk) in row.iter_mut().zip(&dz) {
            *jk += f * dk;
        }
    }
    j
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Solve J·s = r by Gaussian elimination with partial pivoting; None if singular.
fn solve(j: &[Vec<f64>], r: &[f64]) -> Option<Vec<f64>> {
    let n = r.len();
    let mut a: Vec<Vec<f64>> = j
        .iter()
        .zip(r)
        .map(|(row, ri)| row.iter().copied().chain([*ri]).collect())
        .collect();
    for c in 0..n {
        let p = (c..n).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        let (upper, lower) = a.split_at_mut(c + 1);
        let pivot = &upper[c];
        for row in lower.iter_mut() {
            let f = row[c] / pivot[c];
            if f != 0.0 {
                for (rk, pk) in row[c..].iter_mut().zip(&pivot[c..]) {
                    *rk -= f * pk;
                }
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (a[row][n] - s) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
