//! # autorotor-core
#![warn(missing_docs)]
//!
//! Physics and numerics of an autorotating (gyroplane) rotor after Niemi &
//! Gowda, *Gyroplane Rotor Aerodynamics Revisited*, AIAA 2011-1191, with the
//! equations rebuilt in the theory manual `docs/theory.md`: rigid blades on
//! offset flapping hinges, each blade's flapping coupled to the rotor speed,
//! blade-element aerodynamics from 360° section data with tip loss and
//! yawed (radial) flow, uniform or harmonic (three-state Pitt–Peters, Drees)
//! inflow, and a shaft pitched in time.
//!
//! SI units inside; names carry their unit (`radius_m`, `omega_rad_s`).
//!
//! Modules, one concept each:
//! - [`model`]: the rotor's geometry and mass properties
//!   ([`model::rotor`]), the paper's rotors ([`model::presets`]), the ISA
//!   ([`model::atmosphere`]) and unit conversions ([`model::units`]).
//! - [`airfoil`]: section data (tables, parametric, a user's own model), the
//!   polar-file formats, extension to 360°, the shipped polars.
//! - [`aero`]: blade-element loads (§5); [`inflow`]: Glauert, Pitt–Peters
//!   one- and three-state, Drees (§6, §14).
//! - [`rotor_system`]: flapping (§3) + rotor speed (§4) + inflow as an ODE
//!   system: its options, typed state layout, input sources, and the
//!   wind-axis forces and coefficients ([`rotor_system::coefficients`]).
//! - [`schedule`]: manoeuvre inputs in time; [`simulate`]: the time-domain
//!   driver and its recorders.
//! - [`numerics`]: RK4, Brent, Gauss–Legendre, flap harmonics, fast atan2.
//! - [`steady`]: periodic trim at fixed Ω (shooting, [`steady::trim`]);
//!   torque curves, equilibria and their stability, hump speed,
//!   autorotation trim ([`steady::equilibria`]); equilibria over the shaft
//!   angle ([`steady::map`]: Fig. 9, Table 3; Table 3 as run, with the
//!   tunnel ramp, §19).
//! - [`oracle`]: closed-form reference results (§10) for tests and users.
//! - [`validation`]: comparisons with measured data — [`validation::pca2`],
//!   the PCA-2 autogiro's glides of NACA TR 475 (rotor rpm, lift, flapping),
//!   for any rotor, section and [`rotor_system::ModelOptions`].
//! - [`textfile`]: reading bounded text files.
//! - [`names`]: the names users write for the model's choices ([`Named`]).

pub mod aero;
pub mod airfoil;
pub mod inflow;
pub mod model;
pub mod names;
pub mod numerics;
pub mod oracle;
pub mod pilot;
pub mod rotor_system;
pub mod safety;
pub mod schedule;
pub mod simulate;
pub mod steady;
pub mod textfile;
pub mod validation;

pub use names::Named;
