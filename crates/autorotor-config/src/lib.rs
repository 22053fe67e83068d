//! # autorotor-config
//!
//! The configuration of an autorotor run, as a library: a TOML scenario is
//! read with line-accurate errors ([`source`], [`error`]), checked against
//! the one key registry ([`schema`]), resolved with its defaults and preset
//! values ([`Resolved`]) and built into the core's SI types
//! ([`build::RunSetup`]). Around it: dotted-key overrides of a scenario,
//! set on its typed raw values before resolution ([`overrides`],
//! [`Parsed::load_with`]: sweeps, the Python package and the paper
//! reproduction), the recipes of
//! the steady analyses ([`steady`]: trim, torque curve, hump), the preset
//! listing ([`presets`]), the simulation's output files ([`output`]) and the
//! deterministic number formatting ([`format`](mod@format)) and whole-file writers
//! ([`files`]) every output goes through. Messages name a caller's arguments
//! as the caller does ([`args`]: the CLI's flags, the Python package's keywords).
//!
//! Dependency stack: `autorotor-core` ← `autorotor-config` ←
//! `autorotor-report` ← the `autorotor` binary.
//!
//! ```no_run
//! use autorotor_config::{load, Purpose};
//! let loaded = load(std::path::Path::new("examples/fig13.toml"), Purpose::Simulate)?;
//! let setup = autorotor_config::build::build(&loaded.resolved, &loaded.src)?;
//! println!("{} blades", setup.model.rotor.blades);
//! # Ok::<(), autorotor_config::error::AppError>(())
//! ```

pub mod args;
pub mod config;
pub mod error;
pub mod files;
pub mod format;
pub mod output;
pub mod overrides;
pub mod presets;
pub mod safety;
pub mod source;
pub mod steady;

pub use config::*;
