//! `autorotor._autorotor`: the compiled half of the Python package.
//!
//! Thin by design: each function takes a scenario as its configuration text
//! (with the directory its relative paths start from and the overrides to
//! apply), runs the library crates on it with the GIL released, and returns
//! plain values (strings, NumPy arrays, JSON texts). The Python half
//! (`python/autorotor/__init__.py`) wraps them in `Scenario` and `Run`.
//! Errors are the CLI's: [`AppError`] becomes `ConfigError` (a
//! `ValueError`: bad configuration or arguments, with the key, its unit and
//! range, and the help line), `SimulationError`, `UnsolvedError` (a steady
//! analysis without an answer) or `OSError`; where the CLI's message names
//! a flag, the Python one names the keyword argument ([`Arg`],
//! [`RangeArg`]: `rpm`, `lo_deg` and `hi_deg`, `grid`, `jobs`).

use std::path::{Path, PathBuf};

use autorotor_config::args::{Arg, RangeArg};
use autorotor_config::error::AppError;
use autorotor_config::format::json_pretty;
use autorotor_config::overrides::Override;
use autorotor_config::steady::analyses;
use autorotor_config::steady::curve::{CURVE_COLUMNS, TRIM_COLUMNS};
use autorotor_config::steady::trim::{SolvedInput, TrimFile};
use autorotor_config::steady::SteadyInputs;
use autorotor_config::{build, steady, Loaded, Parsed, Purpose};
use autorotor_core::steady::equilibria::TrimInput;
use autorotor_report::run::{run_in_memory, safety_only, Judging};
use autorotor_report::sweep::grid::{Axis, Shard};
use autorotor_report::sweep::part::Part;
use autorotor_report::sweep::{Analysis, ArgNames, Source as SweepSource, MAX_JOBS};
use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyString, PyTuple};

create_exception!(
    _autorotor,
    ConfigError,
    PyValueError,
    "A bad configuration value or argument: the message names the key, its unit and range."
);
create_exception!(
    _autorotor,
    SimulationError,
    PyRuntimeError,
    "A simulation stopped by a numerical failure or on leaving the model's domain."
);
create_exception!(
    _autorotor,
    UnsolvedError,
    PyRuntimeError,
    "A steady analysis found no answer (a trim did not converge, or no equilibrium)."
);

/// The Python exception of a library error: the CLI's message, then its
/// help line.
fn py_error(e: AppError) -> PyErr {
    let help = match &e {
        AppError::Config(c) => c.help.clone(),
        AppError::Unsolved { help, .. } => Some(help.clone()),
        _ => None,
    };
    let message = match help {
        Some(h) if !h.is_empty() => format!("{e}\nhelp: {h}"),
        _ => e.to_string(),
    };
    match e {
        AppError::Config(_) | AppError::Usage(_) => ConfigError::new_err(message),
        AppError::Io { .. } => PyOSError::new_err(message),
        AppError::Simulation(_) => SimulationError::new_err(message),
        AppError::Unsolved { .. } => UnsolvedError::new_err(message),
    }
}

/// A Python value as a TOML value: bool, int, float, str, or a list of them.
fn toml_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract::<bool>()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract::<i64>()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract::<f64>()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract::<String>()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut a = Vec::new();
        for item in v.try_iter()? {
            a.push(toml_value(key, &item?)?);
        }
        return Ok(toml::Value::Array(a));
    }
    Err(ConfigError::new_err(format!(
        "{key} (override): expected a bool, int, float, str or a list of them, found {}",
        v.get_type().name()?
    )))
}

/// A scenario as the library reads it: text, name, base directory and the
/// overrides, already converted.
struct Source {
    name: String,
    text: String,
    base_dir: PathBuf,
    overrides: Vec<Override>,
}

impl Source {
    fn new(
        name: String,
        text: String,
        base_dir: String,
        overrides: &Bound<'_, PyList>,
    ) -> PyResult<Source> {
        let mut list = Vec::new();
        for item in overrides.iter() {
            let (key, value): (String, Bound<'_, PyAny>) = item.extract()?;
            let v = toml_value(&key, &value)?;
            list.push(Override::new(key, v));
        }
        Ok(Source {
            name,
            text,
            base_dir: PathBuf::from(base_dir),
            overrides: list,
        })
    }

    /// Read, check and resolve for `purpose`, the overrides set on the
    /// typed configuration.
    fn load(&self, purpose: Purpose) -> Result<Loaded, AppError> {
        let parsed = Parsed::new(self.name.clone(), self.text.clone(), &self.base_dir)?;
        Ok(parsed.load_with(&self.overrides, Arg::Keyword("overrides"), purpose)?)
    }
}

fn purpose_of(name: &str) -> PyResult<Purpose> {
    match name {
        "simulate" => Ok(Purpose::Simulate),
        "steady" => Ok(Purpose::Steady),
        other => Err(PyValueError::new_err(format!(
            "purpose must be \"simulate\" or \"steady\", not {other:?}"
        ))),
    }
}

/// Check a scenario for `purpose` ("simulate" or "steady") and return its
/// resolved TOML (every default explicit).
/// One NumPy array per column (the columns are moved, not copied twice).
fn arrays<'py>(
    py: Python<'py>,
    columns: impl IntoIterator<Item = Vec<f64>>,
) -> Vec<Bound<'py, PyArray1<f64>>> {
    columns
        .into_iter()
        .map(|c| PyArray1::from_vec(py, c))
        .collect()
}

#[pyfunction]
fn resolve(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'_, PyList>,
    purpose: &str,
) -> PyResult<String> {
    let src = Source::new(name, text, base_dir, overrides)?;
    let purpose = purpose_of(purpose)?;
    py.detach(move || src.load(purpose).map(|l| l.resolved.to_toml()))
        .map_err(py_error)
}

/// The numbers of one simulation, computed without the GIL.
struct Simulated {
    channels: Vec<String>,
    columns: Vec<Vec<f64>>,
    azimuth: [Vec<f64>; 4],
    summary_json: String,
    stopped: Option<String>,
}

/// Run a time simulation and judge it as `autorotor safety --json` does
/// (with the hump speed at the final inputs when the configuration has an
/// `[equilibria]` range): (the safety JSON text, why the run stopped or None).
#[pyfunction]
fn safety(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'_, PyList>,
) -> PyResult<(String, Option<String>)> {
    let src = Source::new(name, text, base_dir, overrides)?;
    py.detach(move || -> Result<(String, Option<String>), AppError> {
        let loaded = src.load(Purpose::Simulate)?;
        let setup = build::build(&loaded.resolved, &loaded.src)?;
        let steady_setup = autorotor_config::steady::setup(&loaded).ok();
        let judging = Judging {
            hump: steady_setup.as_ref(),
        };
        let (safety, stopped) = safety_only(&setup, judging);
        Ok((
            autorotor_config::format::json_pretty(&safety.to_json(judging.hump.is_some())),
            stopped.map(|e| e.to_string()),
        ))
    })
    .map_err(py_error)
}

/// Run a time simulation: (channels, columns, azimuth columns, summary JSON
/// text, why it stopped or None). The columns are history.csv's, NaN where
/// the CSV cell is empty; azimuth holds t_s, blade, azimuth_deg, beta_deg.
#[pyfunction]
#[allow(clippy::type_complexity)]
fn simulate<'py>(
    py: Python<'py>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'py, PyList>,
) -> PyResult<(
    Vec<String>,
    Vec<Bound<'py, PyArray1<f64>>>,
    Vec<Bound<'py, PyArray1<f64>>>,
    String,
    Option<String>,
)> {
    let src = Source::new(name, text, base_dir, overrides)?;
    let out = py
        .detach(move || -> Result<Simulated, AppError> {
            let loaded = src.load(Purpose::Simulate)?;
            let setup = build::build(&loaded.resolved, &loaded.src)?;
            let run = run_in_memory(&setup, &loaded.resolved, Judging::default());
            let n = run.channels.len();
            let mut columns = vec![Vec::with_capacity(run.rows.len()); n];
            for row in &run.rows {
                for (c, v) in columns.iter_mut().zip(row) {
                    c.push(*v);
                }
            }
            let mut azimuth: [Vec<f64>; 4] = Default::default();
            for a in &run.crossings {
                azimuth[0].push(a.t_s);
                azimuth[1].push(a.blade as f64);
                azimuth[2].push(a.azimuth_deg);
                azimuth[3].push(a.beta_deg);
            }
            Ok(Simulated {
                channels: run.channels,
                columns,
                azimuth,
                summary_json: run.summary_json,
                stopped: run.stopped.map(|e| e.to_string()),
            })
        })
        .map_err(py_error)?;
    let columns = arrays(py, out.columns);
    let azimuth = arrays(py, out.azimuth);
    Ok((
        out.channels,
        columns,
        azimuth,
        out.summary_json,
        out.stopped,
    ))
}

/// A steady trim as trim.json's text (the CLI's `trim --out` file): at the
/// fixed rotor speed `rpm`, or (None) the free autorotation trim over the
/// `[equilibria]` range.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (name, text, base_dir, overrides, rpm=None, lift_n=None, load_factor=None, solve_for=None, lo=None, hi=None))]
fn trim(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'_, PyList>,
    rpm: Option<f64>,
    lift_n: Option<f64>,
    load_factor: Option<f64>,
    solve_for: Option<String>,
    lo: Option<f64>,
    hi: Option<f64>,
) -> PyResult<String> {
    let src = Source::new(name, text, base_dir, overrides)?;
    py.detach(move || -> Result<String, AppError> {
        let loaded = src.load(Purpose::Steady)?;
        let setup = steady::setup(&loaded)?;
        let mut inputs = SteadyInputs::of(&loaded.resolved);
        let target = steady::trim::lift_target(
            &loaded.resolved,
            lift_n,
            load_factor.map(|n| (n, Arg::Keyword("load_factor"))),
            Arg::Keyword("lift_n"),
        )?;
        let (found, solved) = match (rpm, target) {
            (Some(_), Some(_)) => {
                return Err(AppError::Usage(
                    "rpm goes with neither lift_n nor load_factor: a trim to a lift leaves the \
                     rotor speed free"
                        .into(),
                ))
            }
            (Some(rpm), None) => (steady::trim::fixed(&setup, rpm, Arg::Keyword("rpm"))?, None),
            (None, Some(target)) => {
                let name = solve_for.as_deref().unwrap_or("shaft-angle");
                let input = TrimInput::from_solve_for_name(name).ok_or_else(|| {
                    AppError::Usage(format!(
                        "solve_for = {name:?}: must be \"shaft-angle\", \"airspeed\" or \"collective\""
                    ))
                })?;
                let (dlo, dhi) = input.default_lift_range();
                let (lo, hi) = (lo.unwrap_or(dlo), hi.unwrap_or(dhi));
                steady::trim::check_input_range(input, lo, hi, RangeArg::Keywords("lo", "hi"))?;
                let (found, solved) =
                    steady::trim::lift_trim(&setup, input, target, lo, hi, &mut inputs)?;
                (found, Some(solved))
            }
            (None, None) => {
                if solve_for.is_some() || lo.is_some() || hi.is_some() {
                    return Err(AppError::Usage(
                        "solve_for, lo and hi go with lift_n or load_factor (a trim to a lift)"
                            .into(),
                    ));
                }
                (steady::trim::free(&setup)?, None)
            }
        };
        Ok(TrimFile::new(&loaded.resolved, inputs, found, solved).json())
    })
    .map_err(py_error)
}

/// The numbers of a torque curve, computed without the GIL.
struct Curve {
    columns: Vec<Vec<f64>>,
    converged: Vec<bool>,
    errors: Vec<String>,
    equilibria_json: String,
}

/// `autorotor torque-curve`: (column names, the numeric columns, converged,
/// error, equilibria.json's text). The names are torque_curve.csv's; the
/// numeric columns are its first 12, NaN where the CSV cell is empty (a
/// failed trim), then `converged` and `error` ("" where converged).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn torque_curve<'py>(
    py: Python<'py>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'py, PyList>,
) -> PyResult<(
    Vec<&'static str>,
    Vec<Bound<'py, PyArray1<f64>>>,
    Bound<'py, PyArray1<bool>>,
    Vec<String>,
    String,
)> {
    let src = Source::new(name, text, base_dir, overrides)?;
    let out = py
        .detach(move || -> Result<Curve, AppError> {
            let loaded = src.load(Purpose::Steady)?;
            let setup = steady::setup(&loaded)?;
            let tc = analyses::torque_curve(&loaded.resolved, &setup);
            let equilibria_json = json_pretty(&tc.equilibria?);
            let rows = tc.analysis.rows(&setup.model);
            let mut columns: Vec<Vec<f64>> = (0..2 + TRIM_COLUMNS)
                .map(|_| Vec::with_capacity(rows.len()))
                .collect();
            let mut converged = Vec::with_capacity(rows.len());
            let mut errors = Vec::with_capacity(rows.len());
            for row in &rows {
                columns[0].push(row.rotor_speed_rpm);
                columns[1].push(row.rotor_speed_rad_s);
                let numbers = row.trim_numbers();
                for (j, c) in columns[2..].iter_mut().enumerate() {
                    c.push(numbers.map_or(f64::NAN, |n| n[j]));
                }
                converged.push(row.trim.is_ok());
                errors.push(row.trim.as_ref().err().cloned().unwrap_or_default());
            }
            Ok(Curve {
                columns,
                converged,
                errors,
                equilibria_json,
            })
        })
        .map_err(py_error)?;
    let columns = arrays(py, out.columns);
    Ok((
        CURVE_COLUMNS.to_vec(),
        columns,
        PyArray1::from_vec(py, out.converged),
        out.errors,
        out.equilibria_json,
    ))
}

/// `autorotor hump`: hump.json's text (the hump speed, the stable equilibria
/// and the release outcome over the `[equilibria]` range).
#[pyfunction]
fn hump(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'_, PyList>,
) -> PyResult<String> {
    let src = Source::new(name, text, base_dir, overrides)?;
    py.detach(move || -> Result<String, AppError> {
        let loaded = src.load(Purpose::Steady)?;
        let setup = steady::setup(&loaded)?;
        Ok(json_pretty(&analyses::hump(&loaded.resolved, &setup)?.file))
    })
    .map_err(py_error)
}

/// `autorotor hump --min-shaft-angle --range LO:HI --criterion C`: hump.json's
/// text (the smallest shaft angle in LO to HI degrees at which the rotor
/// autorotates by the criterion "release" or "exists").
#[pyfunction]
#[pyo3(signature = (name, text, base_dir, overrides, lo_deg, hi_deg, criterion))]
#[allow(clippy::too_many_arguments)]
fn min_shaft_angle(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    overrides: &Bound<'_, PyList>,
    lo_deg: f64,
    hi_deg: f64,
    criterion: &str,
) -> PyResult<String> {
    let criterion = analyses::Criterion::from_name(criterion).ok_or_else(|| {
        ConfigError::new_err(format!(
            "criterion must be \"release\" or \"exists\", not {criterion:?}"
        ))
    })?;
    let src = Source::new(name, text, base_dir, overrides)?;
    py.detach(move || -> Result<String, AppError> {
        let loaded = src.load(Purpose::Steady)?;
        let setup = steady::setup(&loaded)?;
        let found = analyses::min_shaft_angle(
            &loaded.resolved,
            &setup,
            [lo_deg, hi_deg],
            RangeArg::Keywords("lo_deg", "hi_deg"),
            criterion,
        )?;
        Ok(json_pretty(&found.file))
    })
    .map_err(py_error)
}

/// The analysis called `name` ("autorotation", "trim" or "equilibria").
fn analysis_of(name: &str) -> PyResult<Analysis> {
    Analysis::from_name(name).ok_or_else(|| {
        ConfigError::new_err(format!(
            "analysis must be \"autorotation\", \"trim\" or \"equilibria\", not {name:?}"
        ))
    })
}

/// A steady analysis over a grid (`autorotor sweep`): `axes` is a list of
/// (dotted key, values); `shard` (k, n) computes shard k of n. Returns
/// {"csv", "json", "config"} (the files sweep.csv, sweep.json and
/// sweep.config.toml) for a whole sweep, or {"part", "file_name"} (the part
/// file's text and name) for a shard.
#[pyfunction]
#[pyo3(signature = (name, text, base_dir, analysis, axes, jobs=None, shard=None))]
#[allow(clippy::too_many_arguments)]
fn sweep(
    py: Python<'_>,
    name: String,
    text: String,
    base_dir: String,
    analysis: &str,
    axes: Vec<(String, Vec<f64>)>,
    jobs: Option<u16>,
    shard: Option<(usize, usize)>,
) -> PyResult<Vec<(String, String)>> {
    let analysis = analysis_of(analysis)?;
    let axes: Vec<Axis> = axes
        .into_iter()
        .map(|(key, values)| Axis {
            spec: values
                .iter()
                .map(|v| autorotor_config::format::csv_num(*v))
                .collect::<Vec<_>>()
                .join(","),
            key,
            values,
        })
        .collect();
    let shard = match shard {
        None => None,
        Some((k, n)) if n >= 1 && (1..=n).contains(&k) => Some(Shard { k, n }),
        Some((k, n)) => {
            return Err(ConfigError::new_err(format!(
                "shard ({k}, {n}): must be (k, n) with 1 <= k <= n"
            )))
        }
    };
    if jobs == Some(0) || jobs.is_some_and(|j| j > MAX_JOBS) {
        return Err(ConfigError::new_err(format!(
            "jobs: must be 1 to {MAX_JOBS} worker threads"
        )));
    }
    py.detach(move || -> Result<Vec<(String, String)>, AppError> {
        let source = SweepSource {
            name,
            text: &text,
            base_dir: Path::new(&base_dir),
        };
        let names = ArgNames {
            axes: Arg::Keyword("grid"),
            jobs: Arg::Keyword("jobs"),
        };
        let c =
            autorotor_report::sweep::compute(&source, analysis, axes, shard, jobs, true, names)?;
        Ok(match c.part() {
            Some(part) => vec![
                ("part".into(), part.text()),
                ("file_name".into(), Part::file_name(part.shard)),
            ],
            None => {
                let (csv, json) = c.tables();
                vec![
                    ("csv".into(), csv),
                    ("json".into(), json),
                    ("config".into(), c.config_text),
                ]
            }
        })
    })
    .map_err(py_error)
}

/// Join the part texts of a sharded sweep (`autorotor merge`): `parts` is a
/// list of (name, text). Returns {"csv", "json", "config"} as `sweep`.
#[pyfunction]
fn merge(py: Python<'_>, parts: Vec<(String, String)>) -> PyResult<Vec<(String, String)>> {
    py.detach(move || -> Result<Vec<(String, String)>, AppError> {
        let parsed = parts
            .iter()
            .map(|(name, text)| Part::parse(name, text).map(|p| (name.clone(), p)))
            .collect::<Result<Vec<_>, _>>()?;
        let c = autorotor_report::sweep::merge::join(&parsed)?;
        let (csv, json) = c.tables();
        Ok(vec![
            ("csv".into(), csv),
            ("json".into(), json),
            ("config".into(), c.config_text),
        ])
    })
    .map_err(py_error)
}

/// The names of the built-in rotors.
#[pyfunction]
fn presets() -> Vec<&'static str> {
    autorotor_core::model::presets::names()
}

/// A NumPy array of floats.
type Array<'py> = Bound<'py, PyArray1<f64>>;

/// The shipped 360° sections (`[airfoil] name = "…"`).
#[pyfunction]
fn airfoils() -> Vec<&'static str> {
    autorotor_core::airfoil::shipped::names().to_vec()
}

/// c_l and c_d of the shipped section `name` in the surface state `surface`
/// at each angle of attack `alpha_deg` (deg) and the Reynolds number
/// `reynolds`: the table the simulator interpolates.
#[pyfunction]
fn polar<'py>(
    py: Python<'py>,
    name: &str,
    surface: &str,
    alpha_deg: Vec<f64>,
    reynolds: f64,
) -> PyResult<(Array<'py>, Array<'py>)> {
    use autorotor_core::airfoil::{shipped, Surface};
    use autorotor_core::Named;
    let usage = |m: String| py_error(AppError::Usage(m));
    let canonical = shipped::canonical_name(name).ok_or_else(|| {
        usage(format!(
            "airfoil {name:?}: not a shipped section; one of {}",
            shipped::names().join(", ")
        ))
    })?;
    let surface = Surface::from_name(surface).ok_or_else(|| {
        usage(format!(
            "surface = {surface:?}: must be one of {}",
            Surface::NAMES.join(", ")
        ))
    })?;
    if !(reynolds.is_finite() && reynolds > 0.0) {
        return Err(usage(format!(
            "reynolds = {reynolds}: must be a finite number > 0"
        )));
    }
    if let Some(a) = alpha_deg.iter().find(|a| !a.is_finite()) {
        return Err(usage(format!(
            "alpha_deg holds {a}: every angle must be finite"
        )));
    }
    let section = shipped::section_with(canonical, surface)
        .expect("a canonical shipped name has a section")
        .map_err(|e| usage(e.to_string()))?;
    let (cl, cd): (Vec<f64>, Vec<f64>) = alpha_deg
        .iter()
        .map(|&a| {
            let c = section.coefficients(autorotor_core::model::units::deg_to_rad(a), reynolds);
            (c.cl, c.cd)
        })
        .unzip();
    Ok((PyArray1::from_vec(py, cl), PyArray1::from_vec(py, cd)))
}

/// The history channels (history.csv's columns) of a rotor with `blades`
/// blades (`teetering`: a two-blade teetering hub, with its teeter columns).
#[pyfunction]
#[pyo3(signature = (blades, teetering = false))]
fn channels(blades: usize, teetering: bool) -> Vec<String> {
    autorotor_config::output::history_header(blades, teetering)
}

/// The package version (the workspace's).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// Read a file the way the CLI reads a configuration (regular files only,
/// at most 4 MiB).
#[pyfunction]
fn read_config(py: Python<'_>, path: String) -> PyResult<String> {
    py.detach(move || autorotor_config::read(Path::new(&path)))
        .map_err(py_error)
}

#[pymodule]
fn _autorotor(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("UnsolvedError", py.get_type::<UnsolvedError>())?;
    m.add_function(wrap_pyfunction!(resolve, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(safety, m)?)?;
    m.add_function(wrap_pyfunction!(trim, m)?)?;
    m.add_function(wrap_pyfunction!(torque_curve, m)?)?;
    m.add_function(wrap_pyfunction!(hump, m)?)?;
    m.add_function(wrap_pyfunction!(min_shaft_angle, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(merge, m)?)?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(airfoils, m)?)?;
    m.add_function(wrap_pyfunction!(polar, m)?)?;
    m.add_function(wrap_pyfunction!(channels, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(read_config, m)?)?;
    Ok(())
}
