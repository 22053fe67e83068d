//! `autorotor`: command-line simulator of autorotating gyroplane rotors.
//!
//! `autorotor simulate CONFIG.toml --out DIR` runs a time simulation;
//! `trim`, `torque-curve` and `hump` analyse the steady rotor (periodic
//! trims, equilibria, hump speed); `sweep` runs one of those over a grid of
//! configuration values (in parallel, or sharded and joined by `merge`);
//! `autorotor presets [--show NAME]` lists the built-in rotors;
//! `autorotor airfoil show|convert|extend|plot` works with section data
//! (plots through [`plot`]). The physics
//! lives in `autorotor-core`; this binary reads and checks the configuration
//! ([`config`]), runs it ([`run`], [`steady`], [`commands`], [`sweep`]) and
//! writes the outputs ([`output`], [`files`]).
//! Exit codes: 0 ok, 1 numerical failure, 2 bad input or I/O error.

mod cli;
mod commands;
mod config;
mod error;
mod files;
mod format;
mod output;
mod plot;
mod presets;
mod run;
mod source;
mod steady;
mod sweep;

fn main() -> std::process::ExitCode {
    cli::main()
}
