//! Time-domain simulation driver (docs/theory.md §7–§8).
//!
//! Dimensional time, fixed-step RK4 with $\Delta t = \Delta\psi/\max(|\Omega|,\Omega_{min})$,
//! capped at `max_step_s`, so the rotor may slow down, stop and reverse
//! (no singularity at Ω = 0). The last step is shortened to end exactly at the
//! requested duration.
//!
//! Optional **settling** ([`Settle`]): before t = 0 the flapping and the
//! inflow are brought to their periodic state at the initial rotor speed held
//! fixed and the inputs frozen at their t = 0 values, either by running
//! revolutions or directly, as the periodic trim of docs/theory.md §8.3.

use crate::inflow::{pitt_peters_harmonic_static, solve_glauert};
use crate::model::units::wrap_two_pi;
use crate::numerics::integrate::{OdeSystem, Rk4};
use crate::numerics::roots::{brent, RootError};
use crate::rotor_system::{Evaluation, InputSource, Inputs, RotorModel, RotorSystem, StateLayout};
use crate::steady::trim::{TrimOptions, Trimmer};
use std::f64::consts::PI;

/// Step control and output options.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationSpec {
    /// Simulated time after settling, s.
    pub duration_s: f64,
    /// Azimuth step Δψ, rad (default 1°).
    pub step_rad: f64,
    /// Ω_min in Δt = Δψ/max(|Ω|, Ω_min), rad/s.
    pub min_rotor_speed_rad_s: f64,
    /// Upper bound on Δt, s.
    pub max_step_s: f64,
    /// Record every n-th step (the first and last are always recorded).
    pub output_every_steps: usize,
    /// How the run is settled before t = 0.
    pub settle: Settle,
    /// A run whose blade-tip speed |Ω|R exceeds this stops with
    /// [`SimulationError::Runaway`], m/s.
    pub max_tip_speed_m_s: f64,
    /// A run needing more steps stops with [`SimulationError::StepLimit`].
    pub max_steps: usize,
}

impl SimulationSpec {
    /// Defaults for a rotor starting at `omega0_rad_s`: Δψ = 1°, Ω_min = a quarter
    /// of the initial speed (at least 1 rad/s), Δt ≤ Δψ/Ω_min.
    pub fn for_rotor_speed(duration_s: f64, omega0_rad_s: f64) -> SimulationSpec {
        let step_rad = PI / 180.0;
        let min_rotor_speed_rad_s = (0.25 * omega0_rad_s.abs()).max(1.0);
        SimulationSpec {
            duration_s,
            step_rad,
            min_rotor_speed_rad_s,
            max_step_s: step_rad / min_rotor_speed_rad_s,
            output_every_steps: 1,
            settle: Settle::None,
            max_tip_speed_m_s: 1500.0,
            max_steps: 200_000_000,
        }
    }

    /// The same spec with azimuth step `step_rad`, the Δt cap scaled with it.
    pub fn with_step(mut self, step_rad: f64) -> SimulationSpec {
        self.max_step_s *= step_rad / self.step_rad;
        self.step_rad = step_rad;
        self
    }

    /// Time step at rotor speed Ω.
    #[inline]
    pub fn time_step_s(&self, omega_rad_s: f64) -> f64 {
        (self.step_rad / omega_rad_s.abs().max(self.min_rotor_speed_rad_s)).min(self.max_step_s)
    }
}

/// How a run is settled before t = 0, at the initial rotor speed held fixed
/// and the inputs frozen at their t = 0 values (docs/theory.md §8.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Settle {
    /// Start from the initial state as given.
    None,
    /// Run this many revolutions (the flapping and the inflow decay towards
    /// their periodic state).
    Revolutions(usize),
    /// Start from the periodic state itself: the periodic trim at the initial
    /// rotor speed (§8.3), warm-started from the initial state, which is what
    /// running revolutions converges to. Where that trim does not converge,
    /// run `fallback_revs` revolutions instead.
    Periodic {
        /// Revolutions run where the periodic trim does not converge.
        fallback_revs: usize,
    },
}

/// The name-only side of [`Settle`], as a configuration writes it
/// (`numerics.settle`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SettleKind {
    /// [`Settle::Periodic`].
    Periodic,
    /// [`Settle::Revolutions`].
    Revolutions,
}

crate::names::impl_named!(SettleKind {
    Periodic => "periodic",
    Revolutions => "revolutions",
});

/// Initial state.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialConditions {
    /// Initial rotor speed Ω, rad/s.
    pub rotor_speed_rad_s: f64,
    /// Azimuth of blade 1, rad.
    pub azimuth_rad: f64,
    /// Flap angle per blade, rad.
    pub flap_rad: Vec<f64>,
    /// Flap rate per blade, rad/s.
    pub flap_rate_rad_s: Vec<f64>,
    /// Induced velocity, m/s; `None` = solve Glauert at the initial state.
    pub induced_velocity_m_s: Option<f64>,
}

impl InitialConditions {
    /// All blades at the same flap angle, at rest in flap.
    pub fn uniform(blades: usize, rotor_speed_rad_s: f64, flap_rad: f64) -> Self {
        InitialConditions {
            rotor_speed_rad_s,
            azimuth_rad: 0.0,
            flap_rad: vec![flap_rad; blades],
            flap_rate_rad_s: vec![0.0; blades],
            induced_velocity_m_s: None,
        }
    }
}

/// One recorded instant.
pub struct Record<'a> {
    /// Time, s (0 at the end of settling).
    pub t_s: f64,
    /// The state vector ([`crate::rotor_system::StateLayout`]).
    pub state: &'a [f64],
    /// The inputs at this instant.
    pub inputs: Inputs,
    /// Blade loads and the Glauert residual at this state.
    pub evaluation: &'a Evaluation,
}

/// A blade passing a reference azimuth (0° downwind, 180° upwind).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AzimuthCrossing {
    /// Time of the crossing, s (interpolated within the step).
    pub t_s: f64,
    /// 0-based blade index.
    pub blade: usize,
    /// 0 or π, rad.
    pub azimuth_rad: f64,
    /// Flap angle there (cubic Hermite interpolation within the step), rad.
    pub flap_rad: f64,
}

/// Give the step that reached `x` at `t_s` to a recorder that wants every
/// step (`stepping`, [`Recorder::wants_steps`]), and record it when it is an
/// output step (`output`); the loads are evaluated once for both, or come
/// already evaluated (`evaluation`, from the step's end derivative).
fn step_state(
    recorder: &mut dyn Recorder,
    sys: &RotorSystem<'_>,
    t_s: f64,
    x: &[f64],
    stepping: bool,
    output: bool,
    evaluation: Option<Evaluation>,
) {
    if !(stepping || output) {
        return;
    }
    let evaluation = evaluation.unwrap_or_else(|| sys.evaluate(t_s, x));
    let record = Record {
        t_s,
        state: x,
        inputs: sys.inputs(t_s),
        evaluation: &evaluation,
    };
    if stepping {
        recorder.step(&record);
    }
    if output {
        recorder.record(&record);
    }
}

/// Receives the simulation output as it is produced.
pub trait Recorder {
    /// Receive one recorded instant (t = 0, then as
    /// [`SimulationSpec::output_every_steps`] says, and the last).
    fn record(&mut self, record: &Record);
    /// Receive a blade passing ψ = 0 or π (default: ignored).
    fn crossing(&mut self, _crossing: &AzimuthCrossing) {}
    /// Whether records are wanted at all (if not, the driver skips the
    /// output evaluations).
    fn wants_records(&self) -> bool {
        true
    }
    /// Whether [`Recorder::step`] is wanted (default: no).
    fn wants_steps(&self) -> bool {
        false
    }
    /// Receive every step after settling, t = 0 included, whatever
    /// [`SimulationSpec::output_every_steps`] says (default: ignored).
    fn step(&mut self, _record: &Record) {}
}

/// Two recorders fed the same run (e.g. the history files and a
/// [`SafetyMonitor`](crate::safety::SafetyMonitor)).
pub struct Both<'a>(pub &'a mut dyn Recorder, pub &'a mut dyn Recorder);

impl Recorder for Both<'_> {
    fn record(&mut self, record: &Record) {
        for r in [&mut *self.0, &mut *self.1] {
            if r.wants_records() {
                r.record(record);
            }
        }
    }
    fn crossing(&mut self, crossing: &AzimuthCrossing) {
        self.0.crossing(crossing);
        self.1.crossing(crossing);
    }
    fn wants_records(&self) -> bool {
        self.0.wants_records() || self.1.wants_records()
    }
    fn wants_steps(&self) -> bool {
        self.0.wants_steps() || self.1.wants_steps()
    }
    fn step(&mut self, record: &Record) {
        for r in [&mut *self.0, &mut *self.1] {
            if r.wants_steps() {
                r.step(record);
            }
        }
    }
}

/// A recorder that keeps nothing.
pub struct NullRecorder;
impl Recorder for NullRecorder {
    fn record(&mut self, _record: &Record) {}
    fn wants_records(&self) -> bool {
        false
    }
}

/// An extreme value and when it happened.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extreme {
    /// The extreme value (the quantity's SI unit: rad/s for rotor speed, rad for flap).
    pub value: f64,
    /// When it occurred, s.
    pub t_s: f64,
}

impl Extreme {
    /// Keep the smaller of this and `value` at `t_s`.
    #[inline]
    pub fn lower(&mut self, value: f64, t_s: f64) {
        if value < self.value {
            *self = Extreme { value, t_s };
        }
    }

    /// Keep the larger of this and `value` at `t_s`.
    #[inline]
    pub fn raise(&mut self, value: f64, t_s: f64) {
        if value > self.value {
            *self = Extreme { value, t_s };
        }
    }
}

/// What a run produced, apart from the recorded history.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Time steps taken after settling.
    pub steps: usize,
    /// Time reached, s (the requested duration on success).
    pub final_time_s: f64,
    /// Lowest rotor speed Ω from t = 0 on, rad/s.
    pub rotor_speed_min: Extreme,
    /// Highest rotor speed Ω from t = 0 on, rad/s.
    pub rotor_speed_max: Extreme,
    /// Smallest flap angle of each blade from t = 0 on, rad.
    pub flap_min: Vec<Extreme>,
    /// Largest flap angle of each blade from t = 0 on, rad.
    pub flap_max: Vec<Extreme>,
    /// Whether any blade went beyond a flap stop.
    pub stop_contact: bool,
    /// State vector at the end of the run.
    pub final_state: Vec<f64>,
    /// State vector at t = 0, after settling.
    pub initial_state: Vec<f64>,
    /// How the run was settled: [`Settle::None`], [`Settle::Revolutions`]
    /// with the revolutions run (also where a periodic settle fell back to
    /// them), or [`Settle::Periodic`] where the periodic trim gave the state.
    pub settled: Settle,
}

/// Why a run failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulationError {
    /// A state component became NaN or infinite.
    #[error("the state became non-finite at t = {t_s} s ({what}); the last finite rotor speed was {last_omega_rad_s} rad/s")]
    NonFinite {
        /// Time of the step that produced it, s.
        t_s: f64,
        /// Which state component ([`state_name`]).
        what: String,
        /// Rotor speed Ω before that step, rad/s.
        last_omega_rad_s: f64,
    },
    /// A Glauert solve for the induced velocity failed (a quasi-static update,
    /// or the consistent initial inflow).
    #[error("the induced-velocity (Glauert) solve failed at t = {t_s} s: {source}")]
    Inflow {
        /// Time of the solve, s.
        t_s: f64,
        /// Why the root was not found.
        #[source]
        source: RootError,
    },
    /// The initial conditions are inconsistent or have no consistent inflow (the
    /// message says why).
    #[error("initial conditions: {0}")]
    Initial(String),
    /// The tip speed |Ω|R exceeded [`SimulationSpec::max_tip_speed_m_s`].
    #[error("the rotor ran away: at t = {t_s:.6} s the tip speed |Ω|R = {} m/s was above the limit of {limit_m_s} m/s", above(.tip_speed_m_s, .limit_m_s))]
    Runaway {
        /// Time of the step, s.
        t_s: f64,
        /// Tip speed |Ω|R reached, m/s.
        tip_speed_m_s: f64,
        /// The limit, m/s.
        limit_m_s: f64,
    },
    /// The run left the domain of the model (docs/theory.md §3.5): a blade
    /// reached |β| = 90°, folded against the hub (the flap equation knows no
    /// hub; beyond 90° the blade element's geometry is meaningless).
    #[error("the run left the model's domain at t = {t_s:.6} s: blade {blade} folded, flap angle {flap_deg:.2}° (|β| reached 90°); rotor speed {rotor_speed_rad_s:.4} rad/s ({rotor_speed_rpm:.2} rpm), azimuth {azimuth_deg:.1}°", rotor_speed_rpm = rotor_speed_rad_s * 30.0 / PI)]
    BladeFolded {
        /// Time of the step, s.
        t_s: f64,
        /// 1-based blade number.
        blade: usize,
        /// Its flap angle, degrees.
        flap_deg: f64,
        /// Rotor speed Ω then, rad/s.
        rotor_speed_rad_s: f64,
        /// Azimuth ψ of blade 1 then, in [0°, 360°).
        azimuth_deg: f64,
    },
    /// The run, or its settling alone, needed more steps than [`SimulationSpec::max_steps`].
    #[error(
        "the run needed more than {max_steps} steps (stopped at t = {t_s} s of {duration_s} s)"
    )]
    StepLimit {
        /// The step limit.
        max_steps: usize,
        /// Time reached, s.
        t_s: f64,
        /// Requested duration, s.
        duration_s: f64,
    },
}

/// `v` (> `limit`) with the fewest decimals (at least one) that still read
/// as above `limit`, for messages.
fn above(v: &f64, limit: &f64) -> String {
    let (v, limit) = (*v, *limit);
    (1..=17)
        .map(|d| format!("{v:.d$}"))
        .find(|s| s.parse::<f64>().is_ok_and(|x| x > limit))
        .unwrap_or_else(|| format!("{v}"))
}

/// Quasi-static inflow: thrust averaged over the last 1/b revolution.
struct ThrustWindow {
    values: Vec<f64>,
    next: usize,
    filled: usize,
}

impl ThrustWindow {
    fn new(len: usize, initial: f64) -> Self {
        ThrustWindow {
            values: vec![initial; len.max(1)],
            next: 0,
            filled: len.max(1),
        }
    }
    fn push(&mut self, v: f64) {
        self.values[self.next] = v;
        self.next = (self.next + 1) % self.values.len();
        self.filled = (self.filled + 1).min(self.values.len());
    }
    fn mean(&self) -> f64 {
        self.values.iter().sum::<f64>() / self.filled as f64
    }
}

/// Name of state component i of a state laid out as `layout`, for messages.
pub fn state_name_in(layout: &StateLayout, i: usize) -> String {
    match (layout.teeter(), i) {
        (Some((a, _)), _) if i == a => "teeter angle".into(),
        (Some((_, r)), _) if i == r => "teeter rate".into(),
        (Some(_), _) if i > StateLayout::FLAP0 + 1 => {
            if i == StateLayout::FLAP0 + 2 {
                "induced velocity, sine harmonic".into()
            } else {
                "induced velocity, cosine harmonic".into()
            }
        }
        _ => state_name(layout.blades, i),
    }
}

/// Name of state component i (articulated hub), for messages and CSV headers.
pub fn state_name(blades: usize, i: usize) -> String {
    match i {
        StateLayout::PSI => "azimuth".into(),
        StateLayout::OMEGA => "rotor speed".into(),
        StateLayout::INFLOW => "induced velocity".into(),
        _ if i < StateLayout::FLAP0 + blades => {
            format!("flap angle of blade {}", i - StateLayout::FLAP0 + 1)
        }
        _ if i < StateLayout::FLAP0 + 2 * blades => {
            format!("flap rate of blade {}", i - StateLayout::FLAP0 - blades + 1)
        }
        _ if i == StateLayout::FLAP0 + 2 * blades => "induced velocity, sine harmonic".into(),
        _ => "induced velocity, cosine harmonic".into(),
    }
}

/// Build the initial state vector, solving for a consistent induced velocity
/// when none is given (Glauert with the instantaneous thrust, a 1-D root).
pub fn initial_state(
    model: &RotorModel,
    source: &dyn InputSource,
    init: &InitialConditions,
) -> Result<Vec<f64>, SimulationError> {
    let b = model.blades();
    model.rotor.validate().map_err(SimulationError::Initial)?;
    if init.flap_rad.len() != b || init.flap_rate_rad_s.len() != b {
        return Err(SimulationError::Initial(format!(
            "{} flap angles and {} flap rates given for {} blades",
            init.flap_rad.len(),
            init.flap_rate_rad_s.len(),
            b
        )));
    }
    let mut x = vec![0.0; model.state_len()];
    x[StateLayout::PSI] = init.azimuth_rad;
    x[StateLayout::OMEGA] = init.rotor_speed_rad_s;
    if model.rotor.teeter().is_some() {
        // The pair's teeter angle and rate from its blades' (β_1 − β_2)/2.
        x[StateLayout::FLAP0] = 0.5 * (init.flap_rad[0] - init.flap_rad[1]);
        x[StateLayout::FLAP0 + 1] = 0.5 * (init.flap_rate_rad_s[0] - init.flap_rate_rad_s[1]);
    } else {
        x[StateLayout::FLAP0..StateLayout::FLAP0 + b].copy_from_slice(&init.flap_rad);
        x[StateLayout::FLAP0 + b..StateLayout::FLAP0 + 2 * b]
            .copy_from_slice(&init.flap_rate_rad_s);
    }
    // A prescribed velocity overrides the initial one.
    x[StateLayout::INFLOW] = match model
        .options
        .inflow
        .prescribed_velocity_m_s()
        .or(init.induced_velocity_m_s)
    {
        Some(v) => v,
        None => consistent_induced_velocity(model, source, &x, 0.0)?,
    };
    // Harmonic inflow starts at its steady response to the initial loads.
    if let Some((s, c)) = model.layout().inflow_harmonics() {
        if model.atmosphere.density_kg_m3 > 0.0 {
            let sys = RotorSystem::new(model, source);
            let forcing = sys.inflow_forcing(0.0, &x);
            let disk = sys.disk_flow(&sys.inputs(0.0));
            let (vs, vc) = pitt_peters_harmonic_static(
                &disk,
                x[StateLayout::INFLOW],
                &forcing,
                model.atmosphere.density_kg_m3,
                model.rotor.radius_m,
            );
            x[s] = vs;
            x[c] = vc;
        }
    }
    Ok(x)
}

/// The $v_i$ that satisfies Glauert with the blade-element thrust it produces
/// at state x (blade flap state as given).
fn consistent_induced_velocity(
    model: &RotorModel,
    source: &dyn InputSource,
    x: &[f64],
    t_s: f64,
) -> Result<f64, SimulationError> {
    if model.atmosphere.density_kg_m3 <= 0.0 {
        return Ok(0.0);
    }
    let sys = RotorSystem::new(model, source);
    let mut trial = x.to_vec();
    let mut residual = |v: f64| {
        trial[StateLayout::INFLOW] = v;
        sys.evaluate(t_s, &trial).glauert_residual_m2_s2
    };
    let u = sys.inputs(t_s);
    let scale = u.airspeed_m_s.abs() + (x[StateLayout::OMEGA] * model.rotor.radius_m).abs() + 1.0;
    let (mut lo, mut hi) = (-0.05 * scale, 0.05 * scale);
    let mut expansions = 0;
    while residual(lo) > 0.0 || residual(hi) < 0.0 {
        lo *= 2.0;
        hi *= 2.0;
        expansions += 1;
        if expansions > 20 {
            return Err(SimulationError::Initial(
                "no induced velocity satisfies Glauert at the initial state; give initial.induced_velocity_m_s"
                    .into(),
            ));
        }
    }
    brent(residual, lo, hi, 1e-12 * scale, 200)
        .map(|r| r.x)
        .map_err(|source| SimulationError::Inflow { t_s, source })
}

/// The periodic state at the initial rotor speed of `x` with the inputs of
/// `source` frozen at t = 0 (docs/theory.md §8.3), at the run's azimuth step,
/// warm-started from `x` (cold if that fails); `None` where no periodic trim
/// converges (or the rotor is not turning).
fn periodic_state(
    model: &RotorModel,
    source: &dyn InputSource,
    spec: &SimulationSpec,
    x: &[f64],
) -> Option<Vec<f64>> {
    let omega = x[StateLayout::OMEGA];
    if !(omega.is_finite() && omega > 0.0) {
        return None;
    }
    let options = TrimOptions {
        step_rad: spec.step_rad,
        ..TrimOptions::default()
    };
    let trim = Trimmer::driven_by(model, source, options)
        .trim_from(omega, Some(x))
        .ok()?;
    Some(trim.state)
}

/// Run a simulation of `model` driven by `source` (a [`crate::rotor_system::Maneuver`],
/// or any other [`InputSource`]), streaming records to `recorder`.
pub fn simulate(
    model: &RotorModel,
    source: &dyn InputSource,
    init: &InitialConditions,
    spec: &SimulationSpec,
    recorder: &mut dyn Recorder,
) -> Result<Summary, SimulationError> {
    let b = model.blades();
    let layout = model.layout();
    let mut x = initial_state(model, source, init)?;
    let mut sys = RotorSystem::new(model, source);
    let mut rk = Rk4::new(sys.dim());
    let window_len = if model.options.inflow.is_quasi_static() {
        (2.0 * PI / (b as f64 * spec.step_rad)).round() as usize
    } else {
        1
    };

    // Quasi-static inflow: thrust over the last 1/b rev (continues across settling).
    let mut window = ThrustWindow::new(window_len, sys.total_loads(0.0, &x).thrust_n);
    // Settling at fixed Ω with the inputs frozen at t = 0.
    // The azimuth to turn through at fixed Ω: whole revolutions, or, from
    // the periodic state at ψ = 0, on to the initial azimuth.
    let revolutions = |n: usize| n as f64 * 2.0 * PI;
    let (settle_turn_rad, settled) = match spec.settle {
        Settle::None => (0.0, Settle::None),
        Settle::Revolutions(n) => (revolutions(n), Settle::Revolutions(n)),
        Settle::Periodic { fallback_revs } => match periodic_state(model, source, spec, &x) {
            Some(periodic) => {
                let azimuth_rad = wrap_two_pi(x[StateLayout::PSI]);
                x = periodic;
                window = ThrustWindow::new(window_len, sys.total_loads(0.0, &x).thrust_n);
                (azimuth_rad, spec.settle)
            }
            None => (
                revolutions(fallback_revs),
                Settle::Revolutions(fallback_revs),
            ),
        },
    };
    if settle_turn_rad > 0.0 {
        sys.hold_rotor_speed = true;
        sys.freeze_inputs_at_s = Some(0.0);
        let h = spec.time_step_s(x[StateLayout::OMEGA]);
        let n = (settle_turn_rad / (x[StateLayout::OMEGA].abs() * h).max(1e-300)).round() as usize;
        if n > spec.max_steps {
            return Err(SimulationError::StepLimit {
                max_steps: spec.max_steps,
                t_s: 0.0,
                duration_s: spec.duration_s,
            });
        }
        for k in 0..n {
            let last_omega = x[StateLayout::OMEGA];
            rk.step(&sys, k as f64 * h, h, &mut x);
            update_quasi_static(&sys, 0.0, &mut x, &mut window)?;
            check_finite(&x, 0.0, &layout, last_omega)?;
            check_domain(&x, 0.0, &layout)?;
        }
        x[StateLayout::PSI] = wrap_two_pi(x[StateLayout::PSI]);
        sys.hold_rotor_speed = false;
        sys.freeze_inputs_at_s = None;
    }

    let initial_state = x.clone();
    let mut t = 0.0;
    let recording = recorder.wants_records();
    let stepping = recorder.wants_steps();
    let closed_loop = source.closed_loop();
    step_state(recorder, &sys, t, &x, stepping, recording, None);
    let mut summary = Summary {
        steps: 0,
        final_time_s: 0.0,
        rotor_speed_min: Extreme {
            value: x[StateLayout::OMEGA],
            t_s: 0.0,
        },
        rotor_speed_max: Extreme {
            value: x[StateLayout::OMEGA],
            t_s: 0.0,
        },
        flap_min: (0..b)
            .map(|n| Extreme {
                value: layout.view(&x).flap_rad(n),
                t_s: 0.0,
            })
            .collect(),
        flap_max: (0..b)
            .map(|n| Extreme {
                value: layout.view(&x).flap_rad(n),
                t_s: 0.0,
            })
            .collect(),
        stop_contact: false,
        final_state: vec![],
        initial_state,
        settled,
    };
    let mut prev = x.clone();
    let mut prev_dx = vec![0.0; x.len()];
    let mut dx = vec![0.0; x.len()];
    sys.rhs(t, &x, &mut dx);
    let end = spec.duration_s;
    let mut step = 0usize;
    while t < end * (1.0 - 1e-14) {
        let mut h = spec.time_step_s(x[StateLayout::OMEGA]);
        if t + h > end * (1.0 - 1e-12) {
            h = end - t;
        }
        prev.copy_from_slice(&x);
        prev_dx.copy_from_slice(&dx);
        // dx = f(t, x) on entry; f(t + h, x_new) after the step (reused next
        // step). A step that is recorded or seen takes its end derivative and
        // its record from one evaluation of the loads.
        rk.step_stages(&sys, t, h, &mut x, &dx);
        let t_new = if t + h >= end * (1.0 - 1e-12) {
            end
        } else {
            t + h
        };
        let output =
            recording && ((step + 1) % spec.output_every_steps.max(1) == 0 || t_new >= end);
        let mut evaluation = if (stepping || output) && t_new == t + h {
            Some(sys.evaluate_with_rates(t_new, &x, &mut dx))
        } else {
            sys.rhs(t + h, &x, &mut dx);
            None
        };
        if update_quasi_static(&sys, t_new, &mut x, &mut window)? {
            sys.rhs(t_new, &x, &mut dx); // v_i changed between steps
            evaluation = None;
        }
        check_finite(&x, t_new, &layout, prev[StateLayout::OMEGA])?;
        step += 1;
        if let Err(e) = check_domain(&x, t_new, &layout) {
            // The state that left the domain is the last record.
            step_state(recorder, &sys, t_new, &x, stepping, recording, None);
            return Err(e);
        }
        let tip_speed_m_s = x[StateLayout::OMEGA].abs() * model.rotor.radius_m;
        if tip_speed_m_s > spec.max_tip_speed_m_s {
            return Err(SimulationError::Runaway {
                t_s: t_new,
                tip_speed_m_s,
                limit_m_s: spec.max_tip_speed_m_s,
            });
        }
        if step >= spec.max_steps && t_new < end {
            return Err(SimulationError::StepLimit {
                max_steps: spec.max_steps,
                t_s: t_new,
                duration_s: end,
            });
        }
        report_crossings(&sys, t, h, &prev, &prev_dx, &x, &dx, recorder);
        t = t_new;
        track_extremes(&mut summary, model, t, &x);
        step_state(recorder, &sys, t, &x, stepping, output, evaluation);
        if closed_loop {
            // The recorders fed the step back into the inputs.
            sys.rhs(t, &x, &mut dx);
        }
    }
    summary.steps = step;
    summary.final_time_s = t;
    summary.final_state = x;
    Ok(summary)
}

/// Quasi-static inflow update after a step; returns whether v_i was updated.
fn update_quasi_static(
    sys: &RotorSystem,
    t_s: f64,
    x: &mut [f64],
    window: &mut ThrustWindow,
) -> Result<bool, SimulationError> {
    if !sys.model.options.inflow.is_quasi_static() || sys.model.atmosphere.density_kg_m3 <= 0.0 {
        return Ok(false);
    }
    window.push(sys.total_loads(t_s, x).thrust_n);
    let u = sys.inputs(t_s);
    let v = solve_glauert(
        &sys.disk_flow(&u),
        sys.thrust_per_2rho_a(window.mean()),
        x[StateLayout::INFLOW],
    )
    .map_err(|source| SimulationError::Inflow { t_s, source })?;
    x[StateLayout::INFLOW] = v;
    Ok(true)
}

fn check_finite(
    x: &[f64],
    t_s: f64,
    layout: &StateLayout,
    last_omega_rad_s: f64,
) -> Result<(), SimulationError> {
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(SimulationError::NonFinite {
            t_s,
            what: state_name_in(layout, i),
            last_omega_rad_s,
        });
    }
    Ok(())
}

/// Largest flap angle the model describes, rad: at |β| = 90° the blade lies
/// along the shaft (folded against the hub), docs/theory.md §3.5.
pub const MAX_FLAP_RAD: f64 = 0.5 * PI;

/// Stop a run whose blade reached |β| ≥ 90° ([`SimulationError::BladeFolded`]).
fn check_domain(x: &[f64], t_s: f64, layout: &StateLayout) -> Result<(), SimulationError> {
    let view = layout.view(x);
    if let Some(n) = (0..layout.blades).position(|n| view.flap_rad(n).abs() >= MAX_FLAP_RAD) {
        return Err(SimulationError::BladeFolded {
            t_s,
            blade: n + 1,
            flap_deg: view.flap_rad(n).to_degrees(),
            rotor_speed_rad_s: x[StateLayout::OMEGA],
            azimuth_deg: wrap_two_pi(x[StateLayout::PSI]).to_degrees(),
        });
    }
    Ok(())
}

fn track_extremes(s: &mut Summary, model: &RotorModel, t: f64, x: &[f64]) {
    let om = x[StateLayout::OMEGA];
    s.rotor_speed_min.lower(om, t);
    s.rotor_speed_max.raise(om, t);
    let b = model.blades();
    let layout = model.layout();
    if let Some(t) = model.rotor.teeter() {
        if t.stops.is_some_and(|s| s.in_contact(x[StateLayout::FLAP0])) {
            s.stop_contact = true;
        }
    }
    for n in 0..b {
        let beta = layout.view(x).flap_rad(n);
        s.flap_min[n].lower(beta, t);
        s.flap_max[n].raise(beta, t);
        if let Some(stops) = model.rotor.flap_stops {
            if beta > stops.up_rad || beta < stops.down_rad {
                s.stop_contact = true;
            }
        }
    }
}

/// Detect each blade passing ψ = 0 and ψ = π during the step [t, t+h] and
/// interpolate its flap angle with a cubic Hermite polynomial.
#[allow(clippy::too_many_arguments)]
fn report_crossings(
    sys: &RotorSystem,
    t: f64,
    h: f64,
    x0: &[f64],
    dx0: &[f64],
    x1: &[f64],
    dx1: &[f64],
    recorder: &mut dyn Recorder,
) {
    let b = sys.model.blades();
    let layout = sys.model.layout();
    let dpsi = x1[StateLayout::PSI] - x0[StateLayout::PSI];
    if dpsi == 0.0 || h == 0.0 {
        return;
    }
    for n in 0..b {
        let p0 = sys.blade_azimuth_rad(x0[StateLayout::PSI], n);
        let p1 = p0 + dpsi;
        for target in [0.0, PI] {
            // Crossing of target + 2πk within (p0, p1] (either direction of rotation).
            let k = ((p1.max(p0) - target) / (2.0 * PI)).floor();
            let level = target + 2.0 * PI * k;
            let crossed = (p0 < level && level <= p1) || (p1 <= level && level < p0);
            if !crossed {
                continue;
            }
            let s = (level - p0) / dpsi;
            let i = layout.flap_source(n);
            let flap =
                layout.blade_flap(n, hermite(x0[i], dx0[i] * h, x1[i], dx1[i] * h, s), false);
            recorder.crossing(&AzimuthCrossing {
                t_s: t + s * h,
                blade: n,
                azimuth_rad: target,
                flap_rad: flap,
            });
        }
    }
}

/// Cubic Hermite interpolation on [0, 1] with end values and scaled slopes.
fn hermite(y0: f64, m0: f64, y1: f64, m1: f64, s: f64) -> f64 {
    let s2 = s * s;
    let s3 = s2 * s;
    (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * m1
}
