//! `autorotor`: command-line simulator of autorotating gyroplane rotors.
//!
//! `autorotor simulate CONFIG.toml --out DIR` runs a time simulation;
//! `trim`, `torque-curve` and `hump` analyse the steady rotor (periodic
//! trims, equilibria, hump speed); `sweep` runs one of those over a grid of
//! configuration values (in parallel, or sharded and joined by `merge`);
//! `safety` runs a simulation and judges it against the rotor's limits;
//! `autorotor presets [--show NAME]` lists the built-in rotors;
//! `autorotor airfoil show|convert|extend|plot` works with section data
//! (plots through [`plot`]). The physics
//! lives in `autorotor-core`, the configuration and the steady recipes in
//! `autorotor-config` ([`config`], [`steady`]), the files, sweeps, plots and
//! the paper reproduction in `autorotor-report` ([`run`], [`sweep`],
//! [`reproduce`]); this binary parses the command line ([`cli`]) and prints
//! what the commands found ([`commands`]).
//! Exit codes: 0 ok, 1 numerical failure, 2 bad input or I/O error.

mod cli;
mod commands;

// The library crates' modules, under the names the commands use for them.
use autorotor_config::{args, config, error, files, format, presets, source, steady};
use autorotor_report::{figures, plot, reproduce, run, sweep};

fn main() -> std::process::ExitCode {
    cli::main()
}
