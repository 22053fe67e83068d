//! Running a simulation into an output directory.
//!
//! A run that runs away (tip speed beyond the resolver's limit), leaves the
//! model's domain (a blade folded to |β| ≥ 90°, docs/theory.md §3.5) or needs
//! too many steps is stopped by the core (`SimulationError::Runaway`,
//! `BladeFolded`, `StepLimit`); the files written so far are kept and
//! flushed (history.csv ends on the last state), `summary.json` says
//! `"complete": false` and why, and the failure is reported with exit code 1
//! and that state.

use std::path::{Path, PathBuf};

use autorotor_config::safety::{hump_at, revolutions_csv, Safety};
use autorotor_config::steady::SteadySetup;
use autorotor_core::pilot::PilotFeedback;
use autorotor_core::safety::SafetyMonitor;
use autorotor_core::simulate::{simulate, Both, SimulationError, Summary};

use crate::config::build::RunSetup;
use crate::config::Resolved;
use crate::error::AppError;
use crate::figures;
use crate::files::{self, Outputs, Staged};
use crate::output::{
    history_header_of, incomplete_summary_json, summary_json, AzimuthRow, CsvRecorder,
    DegreeInputs, Derived, MemoryRecorder, SummaryInput,
};

/// File names in the output directory.
pub const HISTORY_CSV: &str = "history.csv";
pub const AZIMUTH_CSV: &str = "azimuth.csv";
pub const SUMMARY_JSON: &str = "summary.json";
pub const RESOLVED_TOML: &str = "config.resolved.toml";
pub const REVOLUTIONS_CSV: &str = "revolutions.csv";

/// A finished run.
pub struct Outcome {
    pub summary: Summary,
    pub history_rows: usize,
    pub azimuth_crossings: usize,
    pub last: Option<Derived>,
    /// The safety metrics and verdict (docs/theory.md §18).
    pub safety: Safety,
    /// The files written, in order.
    pub files: Vec<PathBuf>,
}

/// How a run is judged: its limits and rules are in its setup; `hump`
/// (the steady setup of the same configuration) adds the hump speed at the
/// run's final inputs to the verdict (`autorotor safety`).
#[derive(Clone, Copy, Default)]
pub struct Judging<'a> {
    pub hump: Option<&'a SteadySetup>,
}

/// The safety of a run that ended with `result`, from its monitor.
fn judge(
    setup: &RunSetup,
    monitor: SafetyMonitor,
    result: &Result<Summary, SimulationError>,
    judging: Judging,
) -> Safety {
    let metrics = monitor.finish();
    let stopped = result.as_ref().err().map(|e| e.to_string());
    let hump = match (judging.hump, &metrics.final_inputs, &stopped) {
        (Some(steady), Some(inputs), None) => hump_at(steady, inputs),
        _ => None,
    };
    Safety::judge(metrics, &setup.rules, hump, stopped.as_deref())
}

/// Run `setup` and write the four output files into `out_dir` (created if
/// missing). `config.resolved.toml` is written first, so it is there even
/// when the run fails. `history.csv` and `azimuth.csv` are written under
/// temporary names and renamed when the run ends; `summary.json` comes last
/// and says `"complete": true`. A run stopped by a numerical failure keeps
/// what it wrote and its `summary.json` says `"complete": false` and why; an
/// interrupted run (SIGINT/SIGTERM) leaves none of the three.
///
/// With `plot` (the configuration's name for the title) the figure of the
/// run ([`crate::figures::run`]) is written too, as `run.png` and `run.svg`,
/// before `summary.json` (a stopped run's too).
pub fn run(
    setup: RunSetup,
    resolved: &Resolved,
    out_dir: &Path,
    judging: Judging,
    plot: Option<&str>,
) -> Result<Outcome, AppError> {
    run_judged(setup, resolved, out_dir, judging, plot)?.map_err(|s| AppError::Simulation(s.error))
}

/// A run stopped by a numerical failure, and how far it got.
pub struct Stopped {
    pub error: SimulationError,
    /// The safety of the run up to where it stopped (unsafe: it stopped).
    pub safety: Safety,
}

/// [`run`], keeping the safety of a stopped run: the outer error is an
/// I/O failure, the inner one a run the core stopped (its files written).
pub fn run_judged(
    setup: RunSetup,
    resolved: &Resolved,
    out_dir: &Path,
    judging: Judging,
    plot: Option<&str>,
) -> Result<Result<Outcome, Stopped>, AppError> {
    files::ensure_dir(out_dir)?;
    // Outputs left by an earlier run must not outlive a failed or interrupted
    // one (nor an earlier run's figure a run without one).
    let figure_names = figures::file_names(figures::run::STEM);
    for name in [SUMMARY_JSON, HISTORY_CSV, AZIMUTH_CSV, REVOLUTIONS_CSV]
        .into_iter()
        .chain(figure_names.iter().map(String::as_str))
    {
        files::remove_stale(out_dir, name)?;
    }
    let resolved_path = files::write(out_dir, RESOLVED_TOML, &resolved.to_toml())?;
    let history = Staged::new(out_dir, HISTORY_CSV, "")?;
    let azimuth = Staged::new(out_dir, AZIMUTH_CSV, "")?;
    let summary_path = out_dir.join(SUMMARY_JSON);
    files::check_target(&summary_path)?;
    let history_path = history.path().to_path_buf();

    let mut recorder = CsvRecorder::create(
        setup.model.clone(),
        Some(degree_inputs(resolved)),
        history.create()?,
        azimuth.create()?,
    )
    .map_err(|e| AppError::io(format!("cannot write {}", history_path.display()), e))?;
    if plot.is_some() {
        recorder.keep(&figures::run::COLUMNS);
    }
    let mut monitor = SafetyMonitor::new(&setup.model, setup.limits, &setup.rules);
    let result = simulate_into(&setup, &mut Both(&mut recorder, &mut monitor));
    let safety = judge(&setup, monitor, &result, judging);
    recorder
        .finish()
        .map_err(|e| AppError::io(format!("cannot write {}", history_path.display()), e))?;
    let mut outputs = Outputs::new();
    let history_path = outputs.commit(history)?;
    let azimuth_path = outputs.commit(azimuth)?;
    let revolutions_path =
        outputs.write(out_dir, REVOLUTIONS_CSV, &revolutions_csv(&safety.metrics))?;
    let figure_paths = match (plot, &recorder.kept) {
        (Some(source), Some(history)) => {
            let fig = figures::run::figure(&figures::run::RunData {
                source,
                resolved,
                history,
                safety: &safety,
            });
            figures::save_both_into(&mut outputs, &fig, out_dir, figures::run::STEM)?
        }
        _ => Vec::new(),
    };
    let input = SummaryInput {
        preset: resolved.preset.as_deref(),
        blades: resolved.rotor.blades,
        layout: setup.model.layout(),
        history_rows: recorder.rows,
        azimuth_crossings: recorder.crossings,
        last: recorder.last,
        safety: Some(safety.to_json(judging.hump.is_some())),
    };
    let summary = match result {
        Ok(s) => s,
        Err(e) => {
            // Keep what was written, marked as a stopped run.
            let json = incomplete_summary_json(&e.to_string(), &input);
            outputs.write(out_dir, SUMMARY_JSON, &json)?;
            outputs.finish();
            return Ok(Err(Stopped { error: e, safety }));
        }
    };

    let json = summary_json(&summary, &input);
    let summary_path = outputs.write(out_dir, SUMMARY_JSON, &json)?;
    outputs.finish();
    Ok(Ok(Outcome {
        summary,
        history_rows: recorder.rows,
        azimuth_crossings: recorder.crossings,
        last: recorder.last,
        safety,
        files: [history_path, azimuth_path, revolutions_path]
            .into_iter()
            .chain(figure_paths)
            .chain([summary_path, resolved_path])
            .collect(),
    }))
}

/// The simulation of `setup`, recorded by `recorder`; flown by its pilot
/// when it has one (docs/theory.md §20).
fn simulate_into(
    setup: &RunSetup,
    recorder: &mut dyn autorotor_core::simulate::Recorder,
) -> Result<Summary, SimulationError> {
    let Some(spec) = &setup.pilot else {
        return simulate(
            &setup.model,
            &setup.maneuver,
            &setup.init,
            &setup.spec,
            recorder,
        );
    };
    let pilot = spec.pilot(&setup.maneuver);
    let mut feedback = PilotFeedback(&pilot);
    simulate(
        &setup.model,
        &pilot,
        &setup.init,
        &setup.spec,
        &mut Both(&mut feedback, recorder),
    )
}

/// The angle schedules in the user's degrees, as the history reports them
/// (no shaft-angle schedule with a pilot: the shaft angle is the pilot's).
fn degree_inputs(resolved: &Resolved) -> DegreeInputs {
    let m = &resolved.maneuver;
    DegreeInputs {
        shaft_angle_deg: m.load_factor.is_none().then(|| m.shaft_angle_deg.clone()),
        collective_deg: m.collective_deg.clone(),
    }
}

/// Run `setup` keeping nothing but its safety (no history, no files): one
/// point of an envelope map. The error is the core's, when it stopped the run.
pub fn safety_only(setup: &RunSetup, judging: Judging) -> (Safety, Option<SimulationError>) {
    let mut monitor = SafetyMonitor::new(&setup.model, setup.limits, &setup.rules);
    let result = simulate_into(setup, &mut monitor);
    let safety = judge(setup, monitor, &result, judging);
    (safety, result.err())
}

/// A run kept in memory: what [`run`] writes, as values.
pub struct MemoryRun {
    /// The columns of `history.csv` ([`history_header_of`]).
    pub channels: Vec<String>,
    /// One row per recorded step, in the order of `channels` (NaN where the
    /// CSV cell is empty).
    pub rows: Vec<Vec<f64>>,
    /// The rows of `azimuth.csv`.
    pub crossings: Vec<AzimuthRow>,
    /// The text of `summary.json` (`"complete": false` and why when the run
    /// stopped).
    pub summary_json: String,
    /// Why the run stopped early (a numerical failure), if it did.
    pub stopped: Option<SimulationError>,
    /// The safety metrics and verdict.
    pub safety: Safety,
}

/// Run `setup` without writing files: the same numbers as [`run`]'s
/// history.csv, azimuth.csv and summary.json (the Python package's
/// `simulate`). A numerical failure is not an error here: the history up to
/// it is returned with `stopped` set.
pub fn run_in_memory(setup: &RunSetup, resolved: &Resolved, judging: Judging) -> MemoryRun {
    let mut recorder = MemoryRecorder::new(setup.model.clone(), Some(degree_inputs(resolved)));
    let mut monitor = SafetyMonitor::new(&setup.model, setup.limits, &setup.rules);
    let result = simulate_into(setup, &mut Both(&mut recorder, &mut monitor));
    let safety = judge(setup, monitor, &result, judging);
    let input = SummaryInput {
        preset: resolved.preset.as_deref(),
        blades: resolved.rotor.blades,
        layout: setup.model.layout(),
        history_rows: recorder.rows.len(),
        azimuth_crossings: recorder.crossings.len(),
        last: recorder.last,
        safety: Some(safety.to_json(judging.hump.is_some())),
    };
    let (summary_json, stopped) = match result {
        Ok(s) => (summary_json(&s, &input), None),
        Err(e) => (incomplete_summary_json(&e.to_string(), &input), Some(e)),
    };
    MemoryRun {
        channels: history_header_of(&setup.model),
        rows: recorder.rows,
        crossings: recorder.crossings,
        summary_json,
        stopped,
        safety,
    }
}
