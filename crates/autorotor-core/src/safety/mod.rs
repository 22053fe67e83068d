//! Safety of a run (docs/theory.md §18): what a manoeuvre did to the rotor,
//! measured against the rotor's limits, and a verdict.
//!
//! - [`SafetyMonitor`] is a [`Recorder`](crate::simulate::Recorder) that sees
//!   every step of a simulation and keeps, without storing the history:
//!   per-revolution means of the rotor speed, lift, load factor, C_T and μ;
//!   the instantaneous extremes; the time spent beyond the rotor-speed
//!   limits; each blade's flap angle as it passes ψ = 0° (over the tail) and
//!   ψ = 180° (over the nose); every stop contact (which stop, which blade,
//!   when, for how long, the peak contact moment); and the recovery of the
//!   rotor speed to a fraction of its initial value.
//! - [`assess`] turns the [`SafetyMetrics`] (and, when it was computed, the
//!   hump speed at the run's final inputs, [`HumpCheck`]) into a [`Verdict`]:
//!   safe, marginal or unsafe, with the rule that decided it.

mod monitor;
mod verdict;

pub use monitor::{
    AzimuthFlap, Recovery, Revolution, SafetyLimits, SafetyMetrics, SafetyMonitor, StopContact,
    StopKind,
};
pub use verdict::{assess, Finding, HumpCheck, SafetyRules, Verdict, VerdictLevel};
