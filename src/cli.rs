//! Command-line interface: argument parsing (clap derive), dispatch, and the
//! mapping of errors to exit codes (see [`crate::error`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use autorotor_core::model::units::rad_s_to_rpm;
use autorotor_core::simulate::Settle;
use clap::{ArgMatches, Args, CommandFactory, FromArgMatches, Parser, Subcommand, ValueEnum};

use crate::config::build::{build, WARN_STEPS};
use crate::config::{self, schema, Purpose};
use crate::error::AppError;
use crate::format::csv_num;
use crate::format::significant as sig;
use crate::run;
use crate::sweep::merge::MergeArgs;
use crate::sweep::{GridArgs, SweepArgs};
use autorotor_report::envelope::EnvelopeArgs;

const EXIT_CODES: &str = "\
Exit codes:
  0  success
  1  numerical failure: the simulation stopped (non-finite state, inflow solve failed,
     run-away rotor, or a blade folded to |β| ≥ 90°, out of the model's domain), a
     trim did not converge, or no equilibrium was found where one was required; the
     files written so far are kept
  2  bad input (configuration, command line, airfoil file) or an I/O error
130  interrupted by SIGINT (Ctrl-C), 143 by SIGTERM: the files being written are
     removed, so no output that looks complete is left (the shell's 128 + signal)";

const STEADY_NOTE: &str = "\
CONFIG is the TOML file of `autorotor simulate` (its --help lists the keys); the
steady inputs are the manoeuvre schedules' values at t = 0, held constant, and
maneuver.duration_s is not needed. The rotor-speed range, scan points and release
speed are the [equilibria] keys.";

const TRIM_ABOUT: &str = "\
Periodic trim of the rotor described by CONFIG at its steady inputs:
  --rpm R                     at the fixed rotor speed R
  (no flag)                   the free autorotation trim: the fastest stable
                              equilibrium (net torque 0) in the [equilibria] range
  --target-rpm R --solve-for INPUT [--range LO:HI]
                              inverse trim: the value of INPUT (shaft-angle, airspeed
                              or collective) at which the rotor autorotates stably at R
Prints rotor speed, forces, torques, coefficients, μ, λ, v_i, flap harmonics,
β at ψ = 0° and 180°, and the solver's residuals; with --out DIR writes
  trim.json             the same numbers, each unit in its name
  config.resolved.toml  the configuration with every value explicit";

const TORQUE_CURVE_ABOUT: &str = "\
Trim the rotor at `equilibria.points` rotor speeds evenly spaced over the
[equilibria] range, find where the net torque crosses zero, and write into DIR:
  torque_curve.csv      one row per rotor speed (a failed trim: converged = false,
                        empty numbers, its error)
  equilibria.json       each equilibrium (rotor speed, stability, root with slope or
                        jump, trim), the hump speed, and what a rotor released at
                        equilibria.release_rotor_speed_rpm does
  config.resolved.toml  the configuration with every value explicit
  torque_curve.png/.svg with --plot: ⟨Q⟩ against rotor speed, the equilibria (stable:
                        circles, unstable: diamonds), the hump speed, the autorotation
                        and the release speed";

const HUMP_ABOUT: &str = "\
The hump speed (the lowest unstable equilibrium: released below it the rotor slows
down) and the stable equilibria over the [equilibria] range, and what a rotor
released at equilibria.release_rotor_speed_rpm does. No hump speed in the range is
a normal answer (exit code 0).
With --min-shaft-angle: the smallest shaft angle in --range (default 0:45°) at which
a rotor released at the release speed reaches a stable autorotation, with the rotor
speed and advance ratio there (the paper's Table 3); with --criterion exists, the
smallest at which a stable autorotation (a root, not a jump, at μ < 0.9) exists in
the [equilibria] range.
With --out DIR writes hump.json and config.resolved.toml.";

const SWEEP_ABOUT: &str = "\
Run a steady analysis at every point of a grid of configuration values.
Each axis is `--param KEY=START:STOP:STEP` (START, START+STEP, … up to STOP) or
`--values KEY=V1,V2,…`, KEY any dotted key with a number (`maneuver.shaft_angle_deg`,
`atmosphere.density_kg_m3`, `rotor.hinge_offset_m`, `airfoil.cd0`, …). Each value
is set in the configuration as if it were in the file, and every point is
resolved and checked like a configuration of its own. The analyses are steady: they
hold every schedule at its value at t = 0, so keys they never read (a dip's depth
or timing, a table's knot times, maneuver.duration_s, numerics.settle_revs and
output_every_steps) are refused rather than swept into identical rows.
Grid order: the cartesian product of the axes in command-line order, row-major:
the first axis varies slowest, the last fastest (with axis indices i1, i2, i3, …
counted from 0 and axis lengths n2, n3, …, the point is i = (i1·n2 + i2)·n3 + i3 …).
Analyses, at each point:
  trim          periodic trim at the initial rotor speed (initial.rotor_speed_rpm)
  autorotation  free autorotation trim over the [equilibria] range
  equilibria    torque curve, equilibria, hump speed and release outcome
Writes into DIR:
  sweep.csv           the grid keys (a manoeuvre input by its history.csv name,
                      shaft_angle_deg; any other key with `_` for `.`,
                      rotor_radius_m), then converged, rotor_speed_rpm, torques,
                      coefficients, μ, λ, lift, drag, L/D, flap harmonics, β at 0° and
                      180° (…, hump_speed_rpm for equilibria) and error; a failed point
                      has empty numbers and its error
  sweep.json          the grid definition and the same rows
  sweep.config.toml   the configuration the values were set in (the input,
                      airfoil paths made absolute): the same sweep of it reproduces
                      the files byte for byte
With --plot also sweep.png and sweep.svg: the results against the key (1-D), or one
line per value of one key against the other (2-D; the key with more values on the x
axis, at most 10 lines).
Points run in parallel (--jobs); the files are the same whatever the number of
jobs. With --shard K/N only the points i with i mod N = K − 1 run, and DIR gets
sweep-part-K-of-N.json; `autorotor merge` joins the N parts into the files above,
byte for byte those of an unsharded run (for Slurm job arrays or a Dask/Ray
cluster driving the CLI).";

const MERGE_ABOUT: &str = "\
Join the part files of a sharded sweep (`autorotor sweep --shard K/N`) into
sweep.csv, sweep.json and sweep.config.toml in DIR, byte for byte those of the
same sweep unsharded. PART is a part file or a directory holding part files. The
parts must be of one sweep (same configuration, analysis, grid, shard count and
autorotor version), all N present, none twice.";

const SIMULATE_ABOUT: &str = "\
Run a time simulation of the rotor described by CONFIG (TOML) and write into DIR:
  history.csv           one row per recorded step, each column's unit in its name
  azimuth.csv           each blade passing azimuth 0° and 180° (t_s, blade, azimuth_deg, beta_deg)
  summary.json          rotor-speed and flap extremes, initial and final state
  config.resolved.toml  the configuration with every default and preset value explicit;
                        simulating it reproduces the run byte for byte
  revolutions.csv       per-revolution means (rotor speed, lift, load factor, C_T, μ)
  run.png, run.svg      with --plot: rotor speed (every row and per revolution, with the
                        [limits]), shaft angle, load factor (with [aircraft] mass_kg, and
                        the pilot's target), the airspeed when it varies (by over 1 % of
                        its mean), each blade's flap angle at ψ = 180° and 0° (with the
                        stops and limits.clearance_flap_deg), the teeter angle of a
                        teetering hub, and the stop contacts, against time";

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
    #[command(
        long_about = SIMULATE_ABOUT,
        after_help = EXIT_CODES,
        after_long_help = simulate_long_help(),
        override_usage = "autorotor simulate [OPTIONS] --out <DIR> <CONFIG>\n       autorotor simulate --dry-run <CONFIG>"
    )]
    Simulate(SimulateArgs),
    /// Periodic trim: at a fixed rotor speed, the free autorotation, or an inverse trim.
    #[command(long_about = TRIM_ABOUT, after_help = EXIT_CODES, after_long_help = steady_long_help())]
    Trim(TrimArgs),
    /// Net torque against rotor speed, and its equilibria.
    #[command(long_about = TORQUE_CURVE_ABOUT, after_help = EXIT_CODES, after_long_help = steady_long_help())]
    TorqueCurve(TorqueCurveArgs),
    /// The hump speed and what a released rotor does; or the minimum shaft angle.
    #[command(long_about = HUMP_ABOUT, after_help = EXIT_CODES, after_long_help = steady_long_help())]
    Hump(HumpArgs),
    /// Run a simulation and judge it: safe, marginal or unsafe, with the numbers behind it.
    #[command(long_about = SAFETY_ABOUT, after_help = EXIT_CODES)]
    Safety(SafetyArgs),
    /// Run a steady analysis over a grid of configuration values (parallel, shardable).
    #[command(long_about = SWEEP_ABOUT, after_help = EXIT_CODES, after_long_help = steady_long_help())]
    Sweep(SweepArgs),
    /// Time simulations over a grid of configuration values, with their safety verdicts.
    #[command(long_about = autorotor_report::envelope::ABOUT, after_help = EXIT_CODES)]
    Envelope(EnvelopeArgs),
    /// Merge the part files of a sharded sweep.
    #[command(long_about = MERGE_ABOUT, after_help = EXIT_CODES)]
    Merge(MergeArgs),
    /// List the built-in rotor presets, or print one as TOML.
    #[command(after_help = EXIT_CODES)]
    Presets(PresetsArgs),
    /// Airfoil sections: show, convert, extend to 360° and plot polars.
    #[command(after_help = crate::commands::airfoil::EXIT_CODES)]
    Airfoil(crate::commands::airfoil::AirfoilArgs),
    /// Rebuild every analysis of the paper into a report with plots and a summary table.
    #[command(long_about = crate::reproduce::ABOUT, after_help = EXIT_CODES)]
    Reproduce(crate::reproduce::ReproduceArgs),
}

fn steady_long_help() -> String {
    format!("{STEADY_NOTE}\n\n{EXIT_CODES}")
}

/// A closed interval LO:HI of `--range`, in the input's user unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

/// `LO:HI` with finite LO < HI.
fn parse_interval(s: &str) -> Result<Interval, String> {
    let (lo, hi) = s
        .split_once(':')
        .ok_or_else(|| format!("`{s}` is not LO:HI (e.g. 0:45)"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{t}` is not a finite number"))
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    if lo < hi {
        Ok(Interval { lo, hi })
    } else {
        Err(format!("LO must be below HI (got {s})"))
    }
}

/// A rotor speed in rpm: finite and > 0.
fn parse_rpm(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        Ok(_) => Err(format!(
            "the rotor speed must be a finite number > 0 rpm (got {s})"
        )),
        Err(_) => Err(format!("`{s}` is not a number")),
    }
}

/// Largest `--lift-n`, N (50 t at 10 g; anything above is a typing error).
pub const LIFT_LIMIT_N: f64 = 5e6;

/// Largest `--load-factor` (well past any gyroplane's structural limit).
pub const LOAD_FACTOR_LIMIT: f64 = 10.0;

fn parse_lift(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= LIFT_LIMIT_N => Ok(v),
        Ok(_) => Err(format!(
            "the rotor lift must be > 0 N and ≤ {LIFT_LIMIT_N} N (got {s})"
        )),
        Err(_) => Err(format!("`{s}` is not a number")),
    }
}

fn parse_load_factor(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= LOAD_FACTOR_LIMIT => Ok(v),
        Ok(_) => Err(format!(
            "the load factor must be > 0 and ≤ {LOAD_FACTOR_LIMIT} (got {s}; a pushover's \
             zero-g is a simulation, not a steady trim)"
        )),
        Err(_) => Err(format!("`{s}` is not a number")),
    }
}

/// The input an inverse trim solves for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SolveFor {
    /// maneuver.shaft_angle_deg (--range in degrees, default 0:45).
    ShaftAngle,
    /// maneuver.airspeed_m_s (--range in m/s, default 1:100).
    Airspeed,
    /// maneuver.collective_deg (--range in degrees, default -5:15).
    Collective,
}

#[derive(Debug, Args)]
pub struct TrimArgs {
    /// Configuration file (TOML), as for `simulate`.
    pub config: PathBuf,
    /// Trim at this fixed rotor speed, rpm (instead of the free autorotation).
    #[arg(long, value_name = "R", value_parser = parse_rpm, conflicts_with_all = ["target_rpm", "solve_for", "range", "lift_n", "load_factor"])]
    pub rpm: Option<f64>,
    /// Inverse trim: the rotor speed to autorotate at, rpm (with --solve-for).
    #[arg(long, value_name = "R", value_parser = parse_rpm, requires = "solve_for", conflicts_with_all = ["lift_n", "load_factor"])]
    pub target_rpm: Option<f64>,
    /// Trim to a lift: the rotor lift of the free autorotation, N (solving for
    /// --solve-for, default shaft-angle).
    #[arg(long, value_name = "W", value_parser = parse_lift, conflicts_with = "load_factor")]
    pub lift_n: Option<f64>,
    /// Trim to weight: the rotor lift is N times the weight of aircraft.mass_kg
    /// (1 for level flight; solving for --solve-for, default shaft-angle).
    #[arg(long, value_name = "N", value_parser = parse_load_factor)]
    pub load_factor: Option<f64>,
    /// The input to solve for (with --target-rpm, --lift-n or --load-factor).
    #[arg(long, value_name = "INPUT", value_enum)]
    pub solve_for: Option<SolveFor>,
    /// Search range of the solved input, degrees or m/s [default: shaft-angle 0:45
    /// (-10:45 for a trim to a lift), airspeed 1:100, collective -5:15].
    #[arg(long, value_name = "LO:HI", value_parser = parse_interval, allow_hyphen_values = true)]
    pub range: Option<Interval>,
    /// Output directory for trim.json and config.resolved.toml (created if missing).
    #[arg(long, short, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct TorqueCurveArgs {
    /// Configuration file (TOML), as for `simulate`.
    pub config: PathBuf,
    /// Output directory (created if missing; existing output files are replaced).
    #[arg(long, short, value_name = "DIR")]
    pub out: PathBuf,
    /// Also draw the curve: torque_curve.png and torque_curve.svg (⟨Q⟩ against rotor
    /// speed, stable and unstable equilibria, the hump speed and the release).
    #[arg(long)]
    pub plot: bool,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct HumpArgs {
    /// Configuration file (TOML), as for `simulate`.
    pub config: PathBuf,
    /// Output directory for hump.json and config.resolved.toml (created if missing).
    #[arg(long, short, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Find the smallest shaft angle at which a rotor released at
    /// equilibria.release_rotor_speed_rpm autorotates (the paper's Table 3).
    #[arg(long)]
    pub min_shaft_angle: bool,
    /// Shaft-angle range of --min-shaft-angle, degrees [default: 0:45].
    #[arg(long, value_name = "LO:HI", value_parser = parse_interval, requires = "min_shaft_angle", allow_hyphen_values = true)]
    pub range: Option<Interval>,
    /// When a shaft angle counts as autorotating, for --min-shaft-angle.
    #[arg(long, value_enum, default_value_t = Criterion::Release, requires = "min_shaft_angle")]
    pub criterion: Criterion,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

/// When `hump --min-shaft-angle` counts a shaft angle as autorotating.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Criterion {
    /// A rotor released at equilibria.release_rotor_speed_rpm reaches a stable autorotation.
    Release,
    /// A stable autorotation (a root of the net torque, not a jump between flapping
    /// branches, at μ < 0.9) exists in the [equilibria] range.
    ///
    /// [equilibria]: autorotor_config::config::raw::RawEquilibria
    Exists,
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Configuration file (TOML); `autorotor simulate --help` lists its keys.
    pub config: PathBuf,
    /// Output directory, required (except with --dry-run); created if missing,
    /// existing output files are replaced.
    #[arg(long, short, value_name = "DIR", required_unless_present = "dry_run")]
    pub out: Option<PathBuf>,
    /// Check the configuration and print it resolved (every value explicit); run nothing.
    #[arg(long, conflicts_with = "plot")]
    pub dry_run: bool,
    /// Also draw the run: run.png and run.svg (rotor speed with its limits, shaft
    /// angle, load factor, airspeed when it varies, flapping at ψ = 0° and 180°,
    /// teeter, stop contacts).
    #[arg(long)]
    pub plot: bool,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct SafetyArgs {
    /// Configuration file (TOML) of `autorotor simulate`, with `[limits]` (and `[aircraft]`
    /// for the load factor).
    pub config: PathBuf,
    /// Also write the run's files (as `simulate --out` does) into DIR.
    #[arg(long, short, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the safety record as JSON (the `safety` section of summary.json).
    #[arg(long)]
    pub json: bool,
    /// Also draw the run into DIR (run.png, run.svg, as `simulate --plot`), with the
    /// hump speed at the final inputs; needs --out.
    #[arg(long, requires = "out")]
    pub plot: bool,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

const SAFETY_ABOUT: &str = "\
Run the simulation of CONFIG (as `simulate` does) and judge it (docs/theory.md §18):
per-revolution means of rotor speed and load factor, the margins to the rotor-speed
limits and the time beyond them, each blade's flap angle over the tail (ψ = 0°) and the
nose (ψ = 180°) against the stops and `limits.clearance_flap_deg`, every stop contact
(blade, time, duration, peak moment), the recovery to `safety.recovery_fraction` of the
initial rotor speed, and the hump speed at the run's final inputs (the torque curve
over `[equilibria]` at those inputs held constant; a rotor that ends below it cannot
recover without a change of inputs).

The verdict is the worst rule that fired: unsafe (stopped run, stop contact, below the
tail clearance, beyond a rotor-speed limit, below the hump speed at the end, no
autorotation at the final inputs), marginal (within `safety.marginal_rotor_speed_fraction`
of a rotor-speed limit, within `safety.marginal_flap_margin_deg` of a stop or the
clearance, not recovered by the end, below the hump speed during the run), else safe.
The exit code does not depend on the verdict.";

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

/// `--param` and `--values` axes in command-line order.
fn order_axes(args: &mut GridArgs, matches: &ArgMatches, command: &str) {
    let Some(m) = matches.subcommand_matches(command) else {
        return;
    };
    let index = |id: &str| -> Vec<usize> {
        m.indices_of(id)
            .map_or_else(Vec::new, |i| i.collect::<Vec<_>>())
    };
    let mut axes: Vec<(usize, crate::sweep::grid::Axis)> = index("params")
        .into_iter()
        .zip(args.params.drain(..))
        .chain(index("values").into_iter().zip(args.values.drain(..)))
        .collect();
    axes.sort_by_key(|(i, _)| *i);
    args.axes = axes.into_iter().map(|(_, a)| a).collect();
}

fn parse() -> Result<Cli, clap::Error> {
    let matches = Cli::command().try_get_matches()?;
    let mut cli = Cli::from_arg_matches(&matches)?;
    match &mut cli.command {
        Command::Sweep(args) => order_axes(&mut args.grid, &matches, "sweep"),
        Command::Envelope(args) => order_axes(&mut args.grid, &matches, "envelope"),
        _ => {}
    }
    Ok(cli)
}

/// Parse the arguments, run the command, print any error, return the exit code.
pub fn main() -> ExitCode {
    let cli = match parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    crate::files::install_signal_handlers();
    match dispatch(&cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            let code = err.exit_code();
            report(err);
            code
        }
    }
}

fn report(mut err: AppError) {
    if let AppError::Config(c) = &mut err {
        c.shorten_snippet();
    }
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
        Command::Trim(args) => crate::commands::trim::run(args),
        Command::TorqueCurve(args) => crate::commands::curve::torque_curve(args),
        Command::Hump(args) => crate::commands::curve::hump(args),
        Command::Safety(args) => crate::commands::safety::run(args),
        Command::Sweep(args) => crate::sweep::run(args),
        Command::Envelope(args) => autorotor_report::envelope::run(args),
        Command::Merge(args) => crate::sweep::merge::run(args),
        Command::Airfoil(args) => crate::commands::airfoil::run(args),
        Command::Reproduce(args) => crate::reproduce::run(args),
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
    let loaded = config::load(&args.config, Purpose::Simulate)?;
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
    let source = crate::figures::source_name(&args.config);
    let plot = args.plot.then_some(source.as_str());
    let outcome = run::run(setup, res, out, run::Judging::default(), plot)?;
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
    let omega_at = |x: &[f64]| {
        x.get(autorotor_core::rotor_system::StateLayout::OMEGA)
            .copied()
    };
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
    let settled = match s.settled {
        Settle::None => "from the initial state as given".to_string(),
        Settle::Revolutions(n) => format!("after {n} settling revolutions"),
        Settle::Periodic { .. } => "from the periodic state at the initial rotor speed".to_string(),
    };
    let mut text = format!(
        "autorotor {}: {name}, {} blades, R = {} m; {} s {settled}\n\
         \x20 rotor speed: {start} rpm at t = 0, min {} rpm at t = {} s, max {} rpm at t = {} s, \
         final {end} rpm\n\
         \x20 flapping: {}° to {}° (all blades){}\n",
        env!("CARGO_PKG_VERSION"),
        res.rotor.blades,
        sig(res.rotor.radius_m, 4),
        csv_num(s.final_time_s),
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
        if let (Some(ct), Some(mu), Some(l)) = (d.c_t, d.mu, d.inflow_ratio) {
            text.push_str(&format!(
                "  final: C_T = {}, mu = {}, inflow ratio λ = {}\n",
                sig(ct, 4),
                sig(mu, 4),
                sig(l, 4)
            ));
        }
    }
    let v = &o.safety.verdict;
    text.push_str(&format!(
        "  safety ({}): {} — {}\n",
        "hump speed not checked; `autorotor safety` checks it", v.level, v.reason
    ));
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
