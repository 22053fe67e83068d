//! One grid point's result, and `sweep.csv` / `sweep.json` from the rows.
//!
//! A [`Row`] holds the numbers as computed (it is also what a shard's part
//! file stores), and [`tables`] turns rows into both files, so a merged
//! sweep is written by the same code as an unsharded one.

use autorotor_core::model::units::{deg_to_rad, rad_to_deg};
use autorotor_core::steady::equilibria::{Equilibrium, TrimInput};
use autorotor_core::steady::trim::Trimmer;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::config::Loaded;
use crate::error::AppError;
use crate::format::required;
use crate::format::{csv_num, csv_text, json_pretty, user_units};
use crate::steady::curve::CurveAnalysis;
use crate::steady::summary::{rpm_of, ReleaseJson, TrimSummary};
use crate::steady::trim::{to_lift, LiftTarget, LEVEL_FLIGHT_SHAFT_ANGLE_DEG};
use crate::steady::{self, SteadySetup};
use crate::sweep::Analysis;

use super::grid::Grid;

/// The equilibria-analysis cells of a row.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EquilibriaCells {
    /// Equilibria found in the range.
    pub count: usize,
    pub stable: usize,
    #[serde(deserialize_with = "required")]
    pub hump_speed_rpm: Option<f64>,
    /// "settles", "stops", "overspeeds" or "unknown".
    pub release_outcome: String,
    #[serde(deserialize_with = "required")]
    pub release_settles_rpm: Option<f64>,
}

/// The result at one grid point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub index: usize,
    pub converged: bool,
    /// The trim (trim analysis), or the fastest stable equilibrium's trim.
    #[serde(deserialize_with = "required")]
    pub trim: Option<TrimSummary>,
    #[serde(deserialize_with = "required")]
    pub equilibria: Option<EquilibriaCells>,
    /// The shaft angle the level-flight analysis solved for, deg.
    #[serde(deserialize_with = "required")]
    pub shaft_angle_deg: Option<f64>,
    #[serde(deserialize_with = "required")]
    pub error: Option<String>,
}

impl Row {
    fn failed(index: usize, error: String) -> Row {
        Row {
            index,
            converged: false,
            trim: None,
            equilibria: None,
            shaft_angle_deg: None,
            error: Some(error),
        }
    }

    fn from_summary(index: usize, s: Result<TrimSummary, String>) -> Row {
        match s {
            Ok(t) => Row {
                index,
                converged: true,
                trim: Some(t),
                equilibria: None,
                shaft_angle_deg: None,
                error: None,
            },
            Err(e) => Row::failed(index, e),
        }
    }
}

/// Bad input an analysis finds in a point's configuration before any point
/// is computed: level flight needs the aircraft's mass.
pub fn check(analysis: Analysis, loaded: &Loaded) -> Result<(), AppError> {
    level_flight_mass_kg(analysis, loaded).map(|_| ())
}

fn level_flight_mass_kg(analysis: Analysis, loaded: &Loaded) -> Result<Option<f64>, AppError> {
    if analysis != Analysis::LevelFlight {
        return Ok(None);
    }
    match &loaded.resolved.aircraft {
        Some(a) => Ok(Some(a.mass_kg)),
        None => Err(AppError::Usage(
            "the level-flight analysis needs aircraft.mass_kg (the aircraft's mass in kg, whose \
             weight the rotor lift carries): add [aircraft] mass_kg = … to the configuration"
                .into(),
        )),
    }
}

/// Run `analysis` at grid point `index`, whose configuration is `loaded`.
/// A numerical failure is a row with its error; an `Err` is bad input.
pub fn compute(analysis: Analysis, index: usize, loaded: &Loaded) -> Result<Row, AppError> {
    let setup = steady::setup(loaded)?;
    let summary = |e: &Equilibrium, setup: &SteadySetup| TrimSummary::new(&e.trim, &setup.model);
    Ok(match analysis {
        Analysis::LevelFlight => {
            let mass_kg = level_flight_mass_kg(analysis, loaded)?.unwrap_or_default();
            let target = LiftTarget::LoadFactor {
                load_factor: 1.0,
                mass_kg,
            };
            let (lo, hi) = LEVEL_FLIGHT_SHAFT_ANGLE_DEG;
            match to_lift(
                &setup,
                TrimInput::ShaftAngle,
                target,
                deg_to_rad(lo),
                deg_to_rad(hi),
            ) {
                Ok((found, value)) => Row {
                    shaft_angle_deg: Some(user_units(value, rad_to_deg, deg_to_rad)),
                    ..Row::from_summary(index, Ok(found.summary))
                },
                Err(AppError::Unsolved { message, .. }) => Row::failed(index, message),
                Err(e) => return Err(e),
            }
        }
        Analysis::Trim => {
            let omega = loaded.resolved.initial.rotor_speed.rad_s();
            let mut trimmer = Trimmer::new(&setup.model, &setup.maneuver, setup.options.trim);
            let s = trimmer
                .trim(omega, None)
                .map_err(|e| e.to_string())
                .and_then(|t| TrimSummary::new(&t, &setup.model));
            Row::from_summary(index, s)
        }
        Analysis::Autorotation => {
            let s = setup
                .autorotation()
                .map_err(|e| crate::steady::equilibrium_error_text(&e))
                .and_then(|e| summary(&e, &setup));
            Row::from_summary(index, s)
        }
        Analysis::Equilibria => {
            let a = CurveAnalysis::run(&setup);
            match &a.equilibria {
                Err(e) => Row::failed(index, e.to_string()),
                Ok(eqs) => {
                    let trim = match a.fastest_stable() {
                        Some(e) => match summary(e, &setup) {
                            Ok(t) => Some(t),
                            Err(m) => return Ok(Row::failed(index, m)),
                        },
                        None => None,
                    };
                    let release = ReleaseJson::new(
                        setup.scan.release_rpm,
                        &a.release(setup.scan.release_rad_s()),
                    );
                    Row {
                        index,
                        converged: true,
                        trim,
                        equilibria: Some(EquilibriaCells {
                            count: eqs.len(),
                            stable: eqs
                                .iter()
                                .filter(|e| {
                                    e.stability
                                        == autorotor_core::steady::equilibria::Stability::Stable
                                })
                                .count(),
                            hump_speed_rpm: a.hump().map(|e| rpm_of(e.omega_rad_s)),
                            release_outcome: release.outcome.to_string(),
                            release_settles_rpm: release.settles_at_rpm,
                        }),
                        shaft_angle_deg: None,
                        error: None,
                    }
                }
            }
        }
    })
}

/// The result columns of every analysis, after the grid keys and `converged`.
const TRIM_COLUMNS: [&str; 21] = [
    "rotor_speed_rpm",
    "net_torque_nm",
    "aero_torque_nm",
    "thrust_n",
    "c_t",
    "c_h",
    "c_q",
    "mu",
    "inflow_ratio",
    "lift_n",
    "drag_n",
    "lift_to_drag",
    "induced_velocity_m_s",
    "a0_deg",
    "a1_deg",
    "b1_deg",
    "a2_deg",
    "b2_deg",
    "beta_psi0_deg",
    "beta_psi180_deg",
    "iterations",
];

/// The further columns of the equilibria analysis.
const EQUILIBRIA_COLUMNS: [&str; 5] = [
    "equilibria",
    "stable_equilibria",
    "hump_speed_rpm",
    "release_outcome",
    "release_settles_rpm",
];

/// One cell, written the same way into both files.
enum Cell {
    Num(Option<f64>),
    Int(Option<usize>),
    Bool(bool),
    Text(Option<String>),
}

impl Cell {
    fn csv(&self) -> String {
        match self {
            Cell::Num(v) => v.map_or_else(String::new, csv_num),
            Cell::Int(v) => v.map_or_else(String::new, |n| n.to_string()),
            Cell::Bool(b) => b.to_string(),
            Cell::Text(t) => t.as_deref().map_or_else(String::new, csv_text),
        }
    }

    fn json(&self) -> Value {
        match self {
            Cell::Num(v) => v.filter(|x| x.is_finite()).map_or(Value::Null, Value::from),
            Cell::Int(v) => v.map_or(Value::Null, Value::from),
            Cell::Bool(b) => Value::Bool(*b),
            Cell::Text(t) => t.as_ref().map_or(Value::Null, |s| Value::from(s.as_str())),
        }
    }
}

fn trim_cells(t: Option<&TrimSummary>) -> Vec<Cell> {
    let num = |f: fn(&TrimSummary) -> f64| Cell::Num(t.map(f));
    vec![
        num(|t| t.rotor_speed_rpm),
        num(|t| t.net_torque_nm),
        num(|t| t.aero_torque_nm),
        num(|t| t.thrust_n),
        num(|t| t.c_t),
        num(|t| t.c_h),
        num(|t| t.c_q),
        num(|t| t.mu),
        num(|t| t.inflow_ratio),
        num(|t| t.lift_n),
        num(|t| t.drag_n),
        Cell::Num(t.and_then(|t| t.lift_to_drag)),
        num(|t| t.induced_velocity_m_s),
        num(|t| t.a0_deg),
        num(|t| t.a1_deg),
        num(|t| t.b1_deg),
        num(|t| t.a2_deg),
        num(|t| t.b2_deg),
        num(|t| t.beta_psi0_deg),
        num(|t| t.beta_psi180_deg),
        Cell::Int(t.map(|t| t.iterations)),
    ]
}

fn equilibria_cells(e: Option<&EquilibriaCells>) -> Vec<Cell> {
    vec![
        Cell::Int(e.map(|e| e.count)),
        Cell::Int(e.map(|e| e.stable)),
        Cell::Num(e.and_then(|e| e.hump_speed_rpm)),
        Cell::Text(e.map(|e| e.release_outcome.clone())),
        Cell::Num(e.and_then(|e| e.release_settles_rpm)),
    ]
}

/// What `sweep.json` records besides the rows.
pub struct SweepInfo<'a> {
    pub analysis: Analysis,
    pub config_name: &'a str,
    pub config_hash: &'a str,
    pub grid: &'a Grid,
}

/// The grid order, in words (for `sweep.json`).
pub const ORDER: &str = "row-major cartesian product of the axes in command-line order: the \
                         first axis varies slowest, the last fastest";

#[derive(Serialize)]
struct GridJson<'a> {
    order: &'static str,
    points: usize,
    axes: &'a [super::grid::Axis],
}

#[derive(Serialize)]
struct SweepJson<'a> {
    autorotor_version: &'static str,
    analysis: &'static str,
    /// The configuration the grid values were set in.
    config: &'a str,
    config_hash: &'a str,
    grid: GridJson<'a>,
    columns: Vec<String>,
    rows: Vec<Value>,
}

/// The name of an analysis, as on the command line.
pub fn analysis_name(a: Analysis) -> &'static str {
    match a {
        Analysis::Autorotation => "autorotation",
        Analysis::Trim => "trim",
        Analysis::Equilibria => "equilibria",
        Analysis::LevelFlight => "level-flight",
    }
}

/// The column of a grid key: a constant manoeuvre input takes the name it
/// has in history.csv (`maneuver.shaft_angle_deg` → `shaft_angle_deg`), any
/// other key its path with `_` for `.` (`rotor.radius_m` → `rotor_radius_m`),
/// so no column name has a dot.
pub fn grid_column(key: &str) -> String {
    match key.strip_prefix("maneuver.") {
        Some(input) if !input.contains('.') => input.to_string(),
        _ => key.replace('.', "_"),
    }
}

/// `sweep.csv` and `sweep.json` of `rows` (in grid order).
pub fn tables(info: &SweepInfo, rows: &[Row]) -> (String, String) {
    let mut columns: Vec<String> = info.grid.axes.iter().map(|a| grid_column(&a.key)).collect();
    columns.push("converged".into());
    columns.extend(TRIM_COLUMNS.iter().map(|c| c.to_string()));
    let equilibria = info.analysis == Analysis::Equilibria;
    if equilibria {
        columns.extend(EQUILIBRIA_COLUMNS.iter().map(|c| c.to_string()));
    }
    let level_flight = info.analysis == Analysis::LevelFlight;
    if level_flight {
        columns.push("shaft_angle_deg".into());
    }
    columns.push("error".into());

    let mut csv = columns.join(",");
    csv.push('\n');
    let mut json_rows = Vec::with_capacity(rows.len());
    for row in rows {
        let mut cells: Vec<Cell> = info
            .grid
            .point(row.index)
            .into_iter()
            .map(|v| Cell::Num(Some(v)))
            .collect();
        cells.push(Cell::Bool(row.converged));
        cells.extend(trim_cells(row.trim.as_ref()));
        if equilibria {
            cells.extend(equilibria_cells(row.equilibria.as_ref()));
        }
        if level_flight {
            cells.push(Cell::Num(row.shaft_angle_deg));
        }
        cells.push(Cell::Text(row.error.clone()));
        let line: Vec<String> = cells.iter().map(Cell::csv).collect();
        csv.push_str(&line.join(","));
        csv.push('\n');
        let mut object = Map::new();
        object.insert("index".into(), Value::from(row.index));
        for (name, cell) in columns.iter().zip(&cells) {
            object.insert(name.clone(), cell.json());
        }
        json_rows.push(Value::Object(object));
    }
    let json = SweepJson {
        autorotor_version: env!("CARGO_PKG_VERSION"),
        analysis: analysis_name(info.analysis),
        config: info.config_name,
        config_hash: info.config_hash,
        grid: GridJson {
            order: ORDER,
            points: info.grid.len(),
            axes: &info.grid.axes,
        },
        columns,
        rows: json_rows,
    };
    (csv, json_pretty(&json))
}
