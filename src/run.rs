//! Running a simulation into an output directory.
//!
//! The simulation runs on a worker thread. The core has no cancellation
//! hook, so a run that runs away (tip speed beyond
//! [`TIP_SPEED_LIMIT_M_S`], time no longer advancing, or more than
//! [`MAX_STEPS`] steps) is stopped by its recorder's watchdog: it flushes the
//! files, reports to the main thread and parks; the main thread reports the
//! failure (exit code 1) and the process ends with the worker still parked.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Sender};

use autorotor_core::dynamics::idx;
use autorotor_core::simulate::{simulate, Record, SimulationError, Summary};

use crate::config::build::{RunSetup, MAX_STEPS};
use crate::config::resolve::TIP_SPEED_LIMIT_M_S;
use crate::config::Resolved;
use crate::error::AppError;
use crate::output::{summary_json, CsvRecorder, DegreeInputs, Derived, SummaryInput, Watchdog};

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

enum Message {
    Done(Result<Summary, SimulationError>, Box<CsvRecorder>),
    Stopped(String),
}

/// Stops a run that runs away (see the module docs).
struct RunawayGuard {
    radius_m: f64,
    output_every_steps: usize,
    records: usize,
    last_t_s: f64,
    tx: Sender<Message>,
}

impl Watchdog for RunawayGuard {
    fn check(&mut self, rec: &Record) -> Option<String> {
        self.records += 1;
        let omega = rec.state.get(idx::OMEGA).copied().unwrap_or(0.0);
        let tip = omega.abs() * self.radius_m;
        if tip > TIP_SPEED_LIMIT_M_S {
            return Some(format!(
                "at t = {} s the tip speed |Ω|·R reached {:.0} m/s, beyond the limit of {} m/s \
                 (the rotor ran away)",
                rec.t_s, tip, TIP_SPEED_LIMIT_M_S
            ));
        }
        let steps = (self.records.saturating_sub(1) as f64) * self.output_every_steps as f64;
        if steps > MAX_STEPS {
            return Some(format!(
                "more than {MAX_STEPS:.0e} steps by t = {} s (the time step became too small)",
                rec.t_s
            ));
        }
        if self.records > 1 && (rec.t_s <= self.last_t_s || rec.t_s.is_nan()) {
            return Some(format!(
                "time stopped advancing at t = {} s (the time step underflowed)",
                rec.t_s
            ));
        }
        self.last_t_s = rec.t_s;
        None
    }

    fn stop(&mut self, reason: String) -> ! {
        let _ = self.tx.send(Message::Stopped(reason));
        loop {
            std::thread::park();
        }
    }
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

    let (tx, rx) = mpsc::channel();
    let guard = RunawayGuard {
        radius_m: setup.model.rotor.radius_m,
        output_every_steps: setup.spec.output_every_steps.max(1),
        records: 0,
        last_t_s: f64::NEG_INFINITY,
        tx: tx.clone(),
    };
    let degrees = DegreeInputs {
        shaft_angle_deg: resolved.maneuver.shaft_angle_deg.to_schedule(),
        collective_deg: resolved.maneuver.collective_deg.to_schedule(),
    };
    let recorder = CsvRecorder::create(
        setup.model.clone(),
        Some(degrees),
        create(&history_path)?,
        create(&azimuth_path)?,
        Some(Box::new(guard)),
    )
    .map_err(|e| AppError::io(format!("cannot write {}", history_path.display()), e))?;

    let worker = std::thread::Builder::new()
        .name("simulation".into())
        .spawn(move || {
            let mut recorder = Box::new(recorder);
            let RunSetup {
                model,
                maneuver,
                init,
                spec,
                ..
            } = setup;
            let result = simulate(&model, &maneuver, &init, &spec, recorder.as_mut());
            let _ = tx.send(Message::Done(result, recorder));
        })
        .map_err(|e| AppError::io("cannot start the simulation thread", e))?;

    let (result, mut recorder) = match rx.recv() {
        Ok(Message::Done(result, recorder)) => {
            let _ = worker.join();
            (result, recorder)
        }
        Ok(Message::Stopped(reason)) => return Err(AppError::Runaway(reason)),
        Err(_) => {
            return Err(AppError::Internal(
                "the simulation thread ended without a result".into(),
            ))
        }
    };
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
