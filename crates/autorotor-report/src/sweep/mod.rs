//! `autorotor sweep`: a steady analysis at every point of a grid of
//! configuration values, in parallel, optionally sharded.
//!
//! The configuration is parsed once ([`Parsed`]); each grid point sets its
//! values on the typed raw configuration ([`autorotor_config::overrides`])
//! and resolves it, so a bad value is reported like a bad key in a file,
//! naming the key, the value and the grid point. All points of the run (the
//! shard's, with `--shard`) are checked before any is computed.
//! Points then run on a rayon pool of `--jobs` threads; every point is
//! computed alone (no state shared between points), and the rows are
//! collected in grid order, so the files do not depend on the number of
//! jobs or on thread timing.
//!
//! Sharding ([`part`]): `--shard K/N` computes the points i with
//! i mod N = K − 1 (strided, so the expensive corners of a grid spread over
//! the shards) and writes `sweep-part-K-of-N.json`, with the grid, the
//! configuration text and its hash; [`merge`] checks and joins the parts.

pub mod grid;
pub mod merge;
pub mod part;
pub mod rows;

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use autorotor_config::overrides::Override;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use toml_edit::{DocumentMut, Item, Value};

use crate::args::Arg;
use crate::config::{self, schema, Loaded, OverrideError, Parsed, Purpose};
use crate::error::AppError;
use crate::figures;
use crate::files;

use grid::{Grid, Shard};
use rows::{Row, SweepInfo};

/// What `sweep` computes at each grid point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Analysis {
    /// Free autorotation trim over the [equilibria] range.
    ///
    /// [equilibria]: autorotor_config::config::raw::RawEquilibria
    Autorotation,
    /// Periodic trim at the initial rotor speed.
    Trim,
    /// Torque curve, equilibria, hump speed and release outcome.
    Equilibria,
    /// Level flight: the shaft angle (0° to 45°) at which the free autorotation
    /// carries the weight of [aircraft] mass_kg (load factor 1).
    ///
    /// [aircraft]: autorotor_config::config::raw::RawAircraft
    LevelFlight,
    /// A time simulation of the manoeuvre and its safety verdict
    /// (docs/theory.md §18): the analysis of `autorotor envelope`.
    Safety,
}

impl Analysis {
    /// Whether it runs a time simulation (else it is steady: it holds the
    /// manoeuvre at t = 0).
    pub fn is_time_simulation(self) -> bool {
        self == Analysis::Safety
    }

    /// The purpose its configurations are read for.
    pub fn purpose(self) -> Purpose {
        if self.is_time_simulation() {
            Purpose::Simulate
        } else {
            Purpose::Steady
        }
    }

    /// The analysis called `name` (its command-line spelling).
    pub fn from_name(name: &str) -> Option<Analysis> {
        [
            Analysis::Autorotation,
            Analysis::Trim,
            Analysis::Equilibria,
            Analysis::LevelFlight,
            Analysis::Safety,
        ]
        .into_iter()
        .find(|a| rows::analysis_name(*a) == name)
    }
}

/// The grid, the output and the workers of a sweep (`sweep`, `envelope`).
#[derive(Clone, Debug)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct GridArgs {
    /// Configuration file (TOML), as for `simulate`.
    pub config: PathBuf,
    /// A grid axis: KEY=START:STOP:STEP (repeatable).
    #[cfg_attr(feature = "cli", arg(long = "param", value_name = "KEY=START:STOP:STEP", value_parser = crate::sweep::grid::parse_range_axis))]
    pub params: Vec<crate::sweep::grid::Axis>,
    /// A grid axis of listed values: KEY=V1,V2,… (repeatable).
    #[cfg_attr(feature = "cli", arg(long = "values", value_name = "KEY=V1,V2,...", value_parser = crate::sweep::grid::parse_values_axis))]
    pub values: Vec<crate::sweep::grid::Axis>,
    /// Output directory (created if missing; existing output files are replaced).
    #[cfg_attr(feature = "cli", arg(long, short, value_name = "DIR"))]
    pub out: PathBuf,
    /// Compute only shard K of N (1-based): the points i with i mod N = K − 1.
    #[cfg_attr(feature = "cli", arg(long, value_name = "K/N", value_parser = crate::sweep::grid::parse_shard))]
    pub shard: Option<crate::sweep::grid::Shard>,
    /// Worker threads, 1 to 256 [default: the number of CPUs]; never more than the points.
    #[cfg_attr(feature = "cli", arg(long, short, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=crate::sweep::MAX_JOBS as i64)))]
    pub jobs: Option<u16>,
    /// Also draw the results against the swept keys: sweep.png and sweep.svg (a grid
    /// of one or two keys; not with --shard: `merge --plot` draws the merged sweep);
    /// an envelope of two keys also envelope.png and envelope.svg, the map of its
    /// rotor-speed margin and verdicts.
    #[cfg_attr(feature = "cli", arg(long))]
    pub plot: bool,
    /// Print nothing on success (no progress bar, no summary line).
    #[cfg_attr(feature = "cli", arg(long, short))]
    pub quiet: bool,
    /// The axes in command-line order (filled in after parsing).
    #[cfg_attr(feature = "cli", arg(skip))]
    pub axes: Vec<crate::sweep::grid::Axis>,
}

#[derive(Clone, Debug)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct SweepArgs {
    #[cfg_attr(feature = "cli", command(flatten))]
    pub grid: GridArgs,
    /// What to compute at each grid point.
    #[cfg_attr(feature = "cli", arg(long, value_enum))]
    pub analysis: Analysis,
}

/// File names in the output directory.
pub const SWEEP_CSV: &str = "sweep.csv";
pub const SWEEP_JSON: &str = "sweep.json";
pub const SWEEP_CONFIG: &str = "sweep.config.toml";

/// FNV-1a (64 bit) of a text, as `fnv1a64:` and 16 hex digits.
pub fn text_hash(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("fnv1a64:{h:016x}")
}

/// How the caller of [`compute`] names its arguments in messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArgNames {
    /// The axes: the CLI's `--param/--values`, the Python package's `grid`.
    pub axes: Arg,
    /// The number of worker threads: `--jobs`, `jobs`.
    pub jobs: Arg,
}

impl ArgNames {
    /// The command line's flags.
    pub const CLI: ArgNames = ArgNames {
        axes: Arg::Flag("--param/--values"),
        jobs: Arg::Flag("--jobs"),
    };
}

/// Everything a grid point needs.
struct Context<'a> {
    analysis: Analysis,
    grid: &'a Grid,
    /// The name of the axes in messages.
    axes_arg: Arg,
    /// The base configuration, parsed once.
    base: &'a Parsed,
}

impl Context<'_> {
    /// The configuration of grid point `index`, resolved and checked.
    fn point(&self, index: usize) -> Result<Loaded, AppError> {
        let overrides: Vec<Override> = (self.grid.axes.iter())
            .zip(self.grid.point(index))
            .map(|(axis, v)| Override::number(&axis.key, v))
            .collect();
        self.base
            .load_with(&overrides, self.axes_arg, self.analysis.purpose())
            .map_err(|e| match e {
                OverrideError::Key { key, message } => {
                    AppError::Usage(format!("{} {key}: {message}", self.axes_arg.name()))
                }
                OverrideError::Config(mut e) => {
                    e.message = format!("{}: {}", self.grid.label(index), e.message);
                    e.into()
                }
            })
    }
}

/// The first error of `results`, in grid order.
fn first_error<T>(results: Vec<Result<T, AppError>>) -> Result<Vec<T>, AppError> {
    results.into_iter().collect()
}

fn progress_bar(len: usize, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:40} {pos}/{len} grid points, {elapsed} elapsed, about {eta} left",
    ) {
        bar.set_style(style);
    }
    bar
}

/// The base configuration of a sweep, parsed, and the text written as
/// `sweep.config.toml` (and hashed): the configuration as given, with every
/// relative `airfoil.files` path made absolute (from `base_dir`), so that the
/// copy works from any directory.
pub fn base(name: &str, text: &str, base_dir: &Path) -> Result<(Parsed, String), AppError> {
    let mut doc: DocumentMut =
        text.parse()
            .map_err(|_| match config::syntax_error_of(name, text) {
                Some(e) => AppError::from(e),
                None => AppError::Usage(format!("{name}: not a valid TOML document")),
            })?;
    absolute_airfoil_paths(&mut doc, base_dir);
    let normalized = doc.to_string();
    let parsed = Parsed::new(name, normalized.clone(), base_dir)?;
    Ok((parsed, normalized))
}

/// `path`, a relative path string, made absolute from `base_dir` (its
/// comments and layout kept).
fn absolute_path(path: &mut Value, base_dir: &Path) {
    let Some(p) = path.as_str() else {
        return;
    };
    let p = Path::new(p);
    if p.is_absolute() {
        return;
    }
    let joined = base_dir.join(p);
    let abs = std::path::absolute(&joined).unwrap_or(joined);
    let decor = path.decor().clone();
    *path = Value::from(abs.to_string_lossy().as_ref());
    *path.decor_mut() = decor;
}

/// Every `airfoil.files` path of `doc` made absolute from `base_dir`.
fn absolute_airfoil_paths(doc: &mut DocumentMut, base_dir: &Path) {
    let Some(files) = doc
        .get_mut("airfoil")
        .and_then(|a| a.as_table_like_mut())
        .and_then(|a| a.get_mut("files"))
    else {
        return;
    };
    match files {
        Item::Value(Value::Array(items)) => {
            for item in items.iter_mut() {
                if let Some(path) = item.as_inline_table_mut().and_then(|t| t.get_mut("path")) {
                    absolute_path(path, base_dir);
                }
            }
        }
        Item::ArrayOfTables(tables) => {
            for t in tables.iter_mut() {
                if let Some(path) = t.get_mut("path").and_then(Item::as_value_mut) {
                    absolute_path(path, base_dir);
                }
            }
        }
        _ => {}
    }
}

/// The texts of `sweep.csv` and `sweep.json` of a whole sweep.
pub fn tables(
    analysis: Analysis,
    grid: &Grid,
    config_text: &str,
    rows: &[Row],
) -> (String, String) {
    let hash = text_hash(config_text);
    let info = SweepInfo {
        analysis,
        config_name: SWEEP_CONFIG,
        config_hash: &hash,
        grid,
    };
    rows::tables(&info, rows)
}

/// Write the files of a whole sweep; returns their paths. With `plot` also
/// its figure, `sweep.png` and `sweep.svg` ([`crate::figures::sweep`]),
/// and for a 2-D envelope its map, `envelope.png` and `envelope.svg`
/// ([`crate::figures::envelope`]); without, figures left by an earlier
/// sweep are removed.
pub fn write_outputs(
    out: &Path,
    analysis: Analysis,
    grid: &Grid,
    config_text: &str,
    rows: &[Row],
    plot: bool,
) -> Result<Vec<PathBuf>, AppError> {
    files::ensure_dir(out)?;
    let (csv, json) = tables(analysis, grid, config_text, rows);
    let mut written = vec![
        files::write(out, SWEEP_CSV, &csv)?,
        files::write(out, SWEEP_JSON, &json)?,
        files::write(out, SWEEP_CONFIG, config_text)?,
    ];
    let data = figures::sweep::SweepData {
        analysis,
        grid,
        rows,
    };
    let map = plot && figures::envelope::applies(&data);
    if plot {
        let fig = figures::sweep::figure(&data);
        written.extend(figures::save_both(&fig, out, figures::sweep::STEM)?);
    } else {
        for name in figures::file_names(figures::sweep::STEM) {
            files::remove_stale(out, &name)?;
        }
    }
    if map {
        let fig = figures::envelope::figure(&data);
        written.extend(figures::save_both(&fig, out, figures::envelope::STEM)?);
    } else {
        for name in figures::file_names(figures::envelope::STEM) {
            files::remove_stale(out, &name)?;
        }
    }
    Ok(written)
}

/// Refuse `--plot` (bad input, before any point is computed) for a shard
/// or a grid of more than two keys.
pub fn check_plot(axes: usize, shard: Option<Shard>) -> Result<(), AppError> {
    if shard.is_some() {
        return Err(AppError::Usage(
            "--plot: a shard holds only part of the grid; draw the whole sweep with              `autorotor merge PARTS --out DIR --plot`"
                .into(),
        ));
    }
    figures::sweep::check(axes).map_err(|m| AppError::Usage(format!("--plot: {m}")))
}

/// The most worker threads `--jobs` accepts: far above any machine this
/// runs on, low enough that a typo cannot exhaust memory.
pub const MAX_JOBS: u16 = 256;

/// Threads for `points` points: `--jobs` (default: the CPUs), never more
/// than the points (an idle thread only costs memory), at least one.
fn worker_threads(jobs: Option<u16>, points: usize) -> usize {
    let wanted = jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, usize::from),
        usize::from,
    );
    wanted.min(usize::from(MAX_JOBS)).min(points).max(1)
}

/// A configuration to sweep: its name in messages, its text and the
/// directory its relative paths start from.
pub struct Source<'a> {
    pub name: String,
    pub text: &'a str,
    pub base_dir: &'a Path,
}

/// The computed points of a sweep (or of one shard of it).
pub struct Computed {
    pub analysis: Analysis,
    pub grid: Grid,
    /// The base configuration as written into `sweep.config.toml` (and hashed).
    pub config_text: String,
    pub shard: Option<Shard>,
    /// The rows of the points computed, in grid order.
    pub rows: Vec<Row>,
}

impl Computed {
    /// `sweep.csv` and `sweep.json` (of a whole sweep).
    pub fn tables(&self) -> (String, String) {
        tables(self.analysis, &self.grid, &self.config_text, &self.rows)
    }

    /// The part file of a shard (None for a whole sweep).
    pub fn part(&self) -> Option<part::Part> {
        self.shard.map(|shard| {
            part::Part::new(
                self.analysis,
                &self.grid,
                &self.config_text,
                shard,
                self.rows.clone(),
            )
        })
    }
}

/// Compute a sweep: `analysis` at every point of the grid of `axes` (only
/// shard's points with `shard`), on `jobs` threads (default: the CPUs),
/// with a progress bar on a terminal unless `quiet`. Every point is checked
/// before any is computed; rows come in grid order whatever the threads.
/// Messages name the axes and the jobs as the caller does (`names`).
pub fn compute(
    source: &Source,
    analysis: Analysis,
    axes: Vec<grid::Axis>,
    shard: Option<Shard>,
    jobs: Option<u16>,
    quiet: bool,
    names: ArgNames,
) -> Result<Computed, AppError> {
    let grid = Grid::new(axes, names.axes)?;
    for axis in grid.axes.iter().filter(|_| !analysis.is_time_simulation()) {
        if let Some(why) = schema::unseen_by_steady(&axis.key) {
            return Err(AppError::Usage(format!(
                "`{}` cannot be swept by a steady analysis: {why}, so every point would give \
                 the same row. Sweep a key the analysis reads (a constant \
                 `maneuver.shaft_angle_deg`, `maneuver.airspeed_m_s`, a rotor key, …), or run \
                 a time simulation at each value with `autorotor envelope`",
                axis.key
            )));
        }
    }
    if analysis == Analysis::LevelFlight {
        if let Some(axis) = grid
            .axes
            .iter()
            .find(|a| a.key == "maneuver.shaft_angle_deg")
        {
            return Err(AppError::Usage(format!(
                "`{}` cannot be swept by the level-flight analysis: it solves for the shaft \
                 angle at each point (the sweep.csv column shaft_angle_deg). Sweep the airspeed, \
                 the collective, aircraft.mass_kg or a rotor key instead",
                axis.key
            )));
        }
    }
    let (parsed, config_text) = base(&source.name, source.text, source.base_dir)?;
    let ctx = Context {
        analysis,
        grid: &grid,
        axes_arg: names.axes,
        base: &parsed,
    };
    let indices: Vec<usize> = (0..grid.len())
        .filter(|&i| shard.map_or(true, |s| s.contains(i)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(worker_threads(jobs, indices.len()))
        .build()
        .map_err(|e| {
            AppError::Usage(format!(
                "{}: cannot start the worker threads: {e}",
                names.jobs.name()
            ))
        })?;

    // Check every point first: bad input stops the sweep before any work.
    let checked: Vec<Result<(), AppError>> = pool.install(|| {
        indices
            .par_iter()
            .map(|&i| ctx.point(i).and_then(|l| rows::check(ctx.analysis, &l)))
            .collect()
    });
    first_error(checked)?;

    let bar = progress_bar(indices.len(), quiet);
    let results: Vec<Result<Row, AppError>> = pool.install(|| {
        indices
            .par_iter()
            .map(|&i| {
                let row = ctx
                    .point(i)
                    .and_then(|loaded| rows::compute(ctx.analysis, i, &loaded));
                bar.inc(1);
                row
            })
            .collect()
    });
    bar.finish_and_clear();
    let rows = first_error(results)?;
    Ok(Computed {
        analysis,
        grid,
        config_text,
        shard,
        rows,
    })
}

/// Run `autorotor sweep`.
pub fn run(args: &SweepArgs) -> Result<(), AppError> {
    run_grid(&args.grid, args.analysis).map(|_| ())
}

/// Compute `analysis` over the grid of `args` and write the whole sweep's
/// files, or the shard's part file; prints the summary line unless quiet.
pub fn run_grid(args: &GridArgs, analysis: Analysis) -> Result<Computed, AppError> {
    if args.plot {
        check_plot(args.axes.len(), args.shard)?;
    }
    let text = config::read(&args.config)?;
    let source = Source {
        name: args.config.display().to_string(),
        text: &text,
        base_dir: config::base_dir(&args.config),
    };
    let c = compute(
        &source,
        analysis,
        args.axes.clone(),
        args.shard,
        args.jobs,
        args.quiet,
        ArgNames::CLI,
    )?;
    let converged = c.rows.iter().filter(|r| r.converged).count();
    let (written, what) = match c.part() {
        None => (
            write_outputs(
                &args.out,
                c.analysis,
                &c.grid,
                &c.config_text,
                &c.rows,
                args.plot,
            )?,
            format!("sweep: {} points", c.grid.len()),
        ),
        Some(part) => {
            files::ensure_dir(&args.out)?;
            (
                vec![part.write(&args.out)?],
                format!(
                    "sweep shard {}/{}: {} of {} points",
                    part.shard.k,
                    part.shard.n,
                    c.rows.len(),
                    c.grid.len()
                ),
            )
        }
    };
    if !args.quiet {
        println!(
            "{what}, {converged} {} ({} analysis){}; wrote {} in {}",
            if analysis.is_time_simulation() {
                "ran to the end"
            } else {
                "converged"
            },
            rows::analysis_name(analysis),
            verdict_counts(&c.rows),
            files::names(&written),
            args.out.display()
        );
    }
    Ok(c)
}

/// "; 12 safe, 3 marginal, 5 unsafe" for rows of the safety analysis.
fn verdict_counts(rows: &[Row]) -> String {
    let verdicts: Vec<&str> = rows
        .iter()
        .filter_map(|r| r.safety.as_ref().map(|s| s.verdict.as_str()))
        .collect();
    if verdicts.is_empty() {
        return String::new();
    }
    let count = |v: &str| verdicts.iter().filter(|x| **x == v).count();
    format!(
        "; {} safe, {} marginal, {} unsafe",
        count("safe"),
        count("marginal"),
        count("unsafe")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_airfoil_paths_become_absolute() {
        let text = "[airfoil]\nkind = \"table\"\nfiles = [{ path = \"a.csv\", re = 1e6 }]\n";
        let (_, copy) = base("t.toml", text, Path::new("/data/cfg")).unwrap();
        assert!(copy.contains("\"/data/cfg/a.csv\""), "{copy}");
        let text = "[[airfoil.files]]\npath = \"/abs/b.csv\"\n";
        let (_, copy) = base("t.toml", text, Path::new("/data")).unwrap();
        assert!(copy.contains("\"/abs/b.csv\""), "{copy}");
    }

    #[test]
    fn worker_threads_never_exceed_the_points() {
        assert_eq!(worker_threads(Some(200), 2), 2);
        assert_eq!(worker_threads(Some(3), 10), 3);
        assert_eq!(worker_threads(Some(1), 0), 1);
        assert!(worker_threads(None, 1000) >= 1);
        assert!(worker_threads(None, 1) == 1);
    }
}
