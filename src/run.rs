//! Running a simulation into an output directory.
//!
//! A run that runs away (tip speed beyond the resolver's limit), leaves the
//! model's domain (a blade folded to |β| ≥ 90°, docs/theory.md §3.5) or needs
//! too many steps is stopped by the core (`SimulationError::Runaway`,
//! `BladeFolded`, `StepLimit`); the files written so far are kept and
//! flushed (history.csv ends on the last state), and the failure is reported
//! with exit code 1 and that state.

use std::fs::File;
use std::path::{Path, PathBuf};

use autorotor_core::simulate::{simulate, Summary};

use crate::config::build::RunSetup;
use crate::config::Resolved;
use crate::error::AppError;
use crate::output::{summary_json, CsvRecorder, DegreeInputs, Derived, SummaryInput};

/// File names in the output directory.
pub const HISTORY_CSV: &str = "history.csv";
pub const AZIMUTH_CSV: &str = "azimuth.csv";
pub const SUMMARY_JSON: &str = "summary.json";
pub const RESOLVED_TOML: &str = "config.resolved.toml";

/// A finished run.
pub struct Outcome {
    pub summary: Summary,
    pub history_rows: usize,
    pub azimuth_crossings: usize,
    pub last: Option<Derived>,
    /// The files written, in order.
    pub files: Vec<PathBuf>,
}

fn create(path: &Path) -> Result<File, AppError> {
    File::create(path).map_err(|e| AppError::io(format!("cannot create {}", path.display()), e))
}

fn write(path: &Path, text: &str) -> Result<(), AppError> {
    std::fs::write(path, text)
        .map_err(|e| AppError::io(format!("cannot write {}", path.display()), e))
}

/// Run `setup` and write the four output files into `out_dir` (created if
/// missing). `config.resolved.toml` is written first, so it is there even
/// when the run fails.
pub fn run(setup: RunSetup, resolved: &Resolved, out_dir: &Path) -> Result<Outcome, AppError> {
    std::fs::create_dir_all(out_dir).map_err(|e| {
        AppError::io(
            format!("cannot create the output directory {}", out_dir.display()),
            e,
        )
    })?;
    // A summary left by an earlier run must not outlive a failed one.
    let summary_path = out_dir.join(SUMMARY_JSON);
    match std::fs::remove_file(&summary_path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(AppError::io(
                format!("cannot replace {}", summary_path.display()),
                e,
            ))
        }
        _ => {}
    }
    let resolved_path = out_dir.join(RESOLVED_TOML);
    write(&resolved_path, &resolved.to_toml())?;
    let history_path = out_dir.join(HISTORY_CSV);
    let azimuth_path = out_dir.join(AZIMUTH_CSV);

    let degrees = DegreeInputs {
        shaft_angle_deg: resolved.maneuver.shaft_angle_deg.clone(),
        collective_deg: resolved.maneuver.collective_deg.clone(),
    };
    let mut recorder = CsvRecorder::create(
        setup.model.clone(),
        Some(degrees),
        create(&history_path)?,
        create(&azimuth_path)?,
    )
    .map_err(|e| AppError::io(format!("cannot write {}", history_path.display()), e))?;
    let result = simulate(
        &setup.model,
        &setup.maneuver,
        &setup.init,
        &setup.spec,
        &mut recorder,
    );
    let flushed = recorder
        .finish()
        .map_err(|e| AppError::io(format!("cannot write {}", history_path.display()), e));
    let summary = result.map_err(AppError::Simulation)?;
    flushed?;

    let json = summary_json(
        &summary,
        &SummaryInput {
            preset: resolved.preset.as_deref(),
            blades: resolved.rotor.blades,
            history_rows: recorder.rows,
            azimuth_crossings: recorder.crossings,
            last: recorder.last,
        },
    );
    write(&summary_path, &json)?;
    Ok(Outcome {
        summary,
        history_rows: recorder.rows,
        azimuth_crossings: recorder.crossings,
        last: recorder.last,
        files: vec![history_path, azimuth_path, summary_path, resolved_path],
    })
}
