//! `autorotor`: command-line simulator of autorotating gyroplane rotors.
//!
//! `autorotor simulate CONFIG.toml --out DIR` runs a time simulation;
//! `autorotor presets [--show NAME]` lists the built-in rotors. The physics
//! lives in `autorotor-core`; this binary reads and checks the configuration
//! ([`config`]), runs it ([`run`]) and writes the outputs ([`output`]).
//! Exit codes: 0 ok, 1 numerical failure, 2 bad input or I/O error.

mod cli;
mod config;
mod error;
mod format;
mod output;
mod presets;
mod run;
mod source;

fn main() -> std::process::ExitCode {
    cli::main()
}
