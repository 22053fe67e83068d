//! Command-line interface: argument parsing (clap derive), dispatch, and the
//! mapping of errors to exit codes (see [`crate::error`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use autorotor_core::units::rad_s_to_rpm;
use clap::{Args, Parser, Subcommand};

use crate::config::build::{build, WARN_STEPS};
use crate::config::{self, schema};
use crate::error::AppError;
use crate::format::csv_num;
use crate::format::significant as sig;
use crate::run;

const EXIT_CODES: &str = "\
Exit codes:
  0  success
  1  numerical failure: the simulation stopped (non-finite state, inflow solve failed,
     run-away rotor); the files written so far are kept
  2  bad input (configuration, command line, airfoil file) or an I/O error";

const SIMULATE_ABOUT: &str = "\
Run a time simulation of the rotor described by CONFIG (TOML) and write into DIR:
  history.csv           one row per recorded step, each column's unit in its name
  azimuth.csv           each blade passing azimuth 0° and 180° (t_s, blade, azimuth_deg, beta_deg)
  summary.json          rotor-speed and flap extremes, initial and final state
  config.resolved.toml  the configuration with every default and preset value explicit;
                        simulating it reproduces the run byte for byte";

/// Simulator of autorotating (gyroplane) rotors: per-blade flapping and rotor-speed dynamics.
#[derive(Debug, Parser)]
#[command(name = "autorotor", version, after_help = EXIT_CODES)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a time simulation and write its outputs into a directory.
    #[command(long_about = SIMULATE_ABOUT, after_help = EXIT_CODES, after_long_help = simulate_long_help())]
    Simulate(SimulateArgs),
    /// List the built-in rotor presets, or print one as TOML.
    #[command(after_help = EXIT_CODES)]
    Presets(PresetsArgs),
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Configuration file (TOML); `autorotor simulate --help` lists its keys.
    pub config: PathBuf,
    /// Output directory (created if missing; existing output files are replaced).
    #[arg(long, short, value_name = "DIR", required_unless_present = "dry_run")]
    pub out: Option<PathBuf>,
    /// Check the configuration and print it resolved (every value explicit); run nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct PresetsArgs {
    /// Print preset NAME as a `[rotor]` + `[airfoil]` TOML block to paste into a config.
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
}

/// The key reference of `simulate --help`, from [`schema::KEYS`].
fn simulate_long_help() -> String {
    let mut s = String::from(
        "Configuration keys (units in the key names; degrees and rpm only at this edge).\n\
         With `preset = \"NAME\"` every [rotor] key and the section are optional; a\n\
         manoeuvre input is a number (constant), a table { t_s = [...], values = [...],\n\
         interpolation = \"linear\" | \"smooth\" } or { dip = { base, depth, start_s, down_s,\n\
         hold_s, up_s } }. Relative airfoil paths are taken from the config's directory.\n",
    );
    let mut section = "";
    for k in schema::KEYS {
        let table = k.path.split_once('.').map_or("", |(t, _)| t);
        if table != section {
            section = table;
            s.push_str(&format!("\n[{table}]\n"));
        }
        let unit = if k.unit.is_empty() {
            String::new()
        } else {
            format!(" [{}]", k.unit)
        };
        s.push_str(&format!(
            "  {}{unit}: {}\n      valid: {}\n      default: {}\n",
            k.path, k.what, k.range, k.default
        ));
    }
    s.push('\n');
    s.push_str(EXIT_CODES);
    s
}

/// Parse the arguments, run the command, print any error, return the exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match dispatch(&cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            let code = err.exit_code();
            report(err);
            code
        }
    }
}

fn report(err: AppError) {
    let _ = miette::set_hook(Box::new(|_| {
        Box::new(
            miette::MietteHandlerOpts::new()
                .width(100)
                .terminal_links(false)
                .build(),
        )
    }));
    eprintln!("{:?}", miette::Report::new(err));
}

fn dispatch(cmd: &Command) -> Result<(), AppError> {
    match cmd {
        Command::Simulate(args) => simulate(args),
        Command::Presets(args) => {
            match &args.show {
                Some(name) => print!("{}", crate::presets::show(name)?),
                None => print!("{}", crate::presets::list()),
            }
            Ok(())
        }
    }
}

fn simulate(args: &SimulateArgs) -> Result<(), AppError> {
    let loaded = config::load(&args.config)?;
    let res = &loaded.resolved;
    let setup = build(res, &loaded.src)?;
    let steps = setup.estimate.total();
    if steps > WARN_STEPS {
        eprintln!(
            "warning: this run will take about {steps:.3e} steps (maneuver.duration_s with \
             numerics.step_deg at the initial rotor speed, plus settling); it may be slow"
        );
    }
    if args.dry_run {
        print!("{}", res.to_toml());
        if !args.quiet {
            eprintln!(
                "configuration OK: about {} settling steps and {} run steps",
                csv_num(setup.estimate.settle_steps),
                csv_num(setup.estimate.run_steps)
            );
        }
        return Ok(());
    }
    let Some(out) = &args.out else {
        return Err(AppError::Usage("--out DIR is required".into()));
    };
    let outcome = run::run(setup, res, out)?;
    if !args.quiet {
        print!("{}", human_summary(res, &outcome, out));
    }
    Ok(())
}

fn rpm(rad_s: f64) -> String {
    sig(rad_s_to_rpm(rad_s), 5)
}

fn human_summary(res: &config::Resolved, o: &run::Outcome, out: &Path) -> String {
    let s = &o.summary;
    let name = res.preset.as_deref().unwrap_or("custom rotor");
    let omega_at = |x: &[f64]| x.get(autorotor_core::dynamics::idx::OMEGA).copied();
    let start = omega_at(&s.initial_state).map_or("?".into(), rpm);
    let end = omega_at(&s.final_state).map_or("?".into(), rpm);
    let flap_lo = s
        .flap_min
        .iter()
        .map(|e| e.value)
        .fold(f64::INFINITY, f64::min);
    let flap_hi = s
        .flap_max
        .iter()
        .map(|e| e.value)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut text = format!(
        "autorotor {}: {name}, {} blades, R = {} m; {} s after {} settling revolutions\n\
         \x20 rotor speed: {start} rpm at t = 0, min {} rpm at t = {} s, max {} rpm at t = {} s, \
         final {end} rpm\n\
         \x20 flapping: {}° to {}° (all blades){}\n",
        env!("CARGO_PKG_VERSION"),
        res.rotor.blades,
        sig(res.rotor.radius_m, 4),
        csv_num(s.final_time_s),
        res.numerics.settle_revs,
        rpm(s.rotor_speed_min.value),
        sig(s.rotor_speed_min.t_s, 4),
        rpm(s.rotor_speed_max.value),
        sig(s.rotor_speed_max.t_s, 4),
        sig(flap_lo.to_degrees(), 3),
        sig(flap_hi.to_degrees(), 3),
        if s.stop_contact {
            "; the blades hit the flap stops"
        } else {
            ""
        },
    );
    if let Some(d) = o.last {
        if let (Some(ct), Some(mu), Some(l)) = (d.c_t, d.mu, d.lambda) {
            text.push_str(&format!(
                "  final: C_T = {}, mu = {}, lambda = {}\n",
                sig(ct, 4),
                sig(mu, 4),
                sig(l, 4)
            ));
        }
    }
    text.push_str(&format!(
        "  {} steps; {} history rows, {} azimuth crossings\n",
        s.steps, o.history_rows, o.azimuth_crossings
    ));
    let names: Vec<String> = o
        .files
        .iter()
        .filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    text.push_str(&format!(
        "wrote {} in {}\n",
        names.join(", "),
        out.display()
    ));
    text
}
