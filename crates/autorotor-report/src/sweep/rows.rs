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

use crate::config::build::build;
use crate::config::Loaded;
use crate::error::AppError;
use crate::format::required;
use crate::format::{csv_num, csv_text, json_pretty, user_units};
use crate::run::{safety_only, Judging};
use crate::steady::curve::CurveAnalysis;
use crate::steady::summary::{rpm_of, ReleaseJson, TrimSummary};
use crate::steady::trim::{to_lift, LiftTarget, LEVEL_FLIGHT_SHAFT_ANGLE_DEG};
use crate::steady::{self, SteadySetup};
use crate::sweep::Analysis;
use autorotor_config::safety::Safety;
use autorotor_core::model::units::rad_s_to_rpm;
use autorotor_core::safety::VerdictLevel;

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

/// The safety-analysis cells of a row (a time simulation's verdict and
/// metrics, docs/theory.md §18), in user units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SafetyCells {
    /// "safe", "marginal" or "unsafe".
    pub verdict: String,
    /// The rule behind the verdict ("" for a safe run).
    pub rule: String,
    pub min_rotor_speed_rpm: f64,
    pub min_rotor_speed_t_s: f64,
    #[serde(deserialize_with = "required")]
    pub min_rotor_speed_margin_rpm: Option<f64>,
    pub max_rotor_speed_rpm: f64,
    pub final_rotor_speed_rpm: f64,
    /// The lowest per-revolution mean rotor speed.
    #[serde(deserialize_with = "required")]
    pub revolution_min_rpm: Option<f64>,
    /// The lowest and highest per-revolution mean load factor (with a mass).
    #[serde(deserialize_with = "required")]
    pub load_factor_min: Option<f64>,
    #[serde(deserialize_with = "required")]
    pub load_factor_max: Option<f64>,
    /// The lowest flap angle of any blade over the tail (ψ = 0°).
    #[serde(deserialize_with = "required")]
    pub lowest_aft_flap_deg: Option<f64>,
    /// Closest approach to a stop (negative: beyond it).
    #[serde(deserialize_with = "required")]
    pub stop_margin_deg: Option<f64>,
    pub stop_contacts: usize,
    #[serde(deserialize_with = "required")]
    pub first_contact_t_s: Option<f64>,
    #[serde(deserialize_with = "required")]
    pub first_contact_blade: Option<usize>,
    /// 0: never below the recovery threshold; null: not recovered.
    #[serde(deserialize_with = "required")]
    pub recovery_time_s: Option<f64>,
}

impl SafetyCells {
    fn of(s: &Safety) -> SafetyCells {
        let m = &s.metrics;
        let rpm = rad_s_to_rpm;
        let first = m.contacts.first();
        let rule = match s.verdict.level {
            VerdictLevel::Safe => String::new(),
            level => s
                .verdict
                .findings
                .iter()
                .find(|f| f.level == level)
                .map_or_else(String::new, |f| f.rule.to_string()),
        };
        SafetyCells {
            verdict: s.verdict.level.name().to_string(),
            rule,
            min_rotor_speed_rpm: rpm(m.rotor_speed_min.value),
            min_rotor_speed_t_s: m.rotor_speed_min.t_s,
            min_rotor_speed_margin_rpm: m.min_rotor_speed_margin_rad_s().map(rpm),
            max_rotor_speed_rpm: rpm(m.rotor_speed_max.value),
            final_rotor_speed_rpm: rpm(m.final_rotor_speed_rad_s),
            revolution_min_rpm: m.slowest_revolution().map(|r| rpm(r.rotor_speed_rad_s)),
            load_factor_min: m.revolution_load_factor_range().map(|r| r.0),
            load_factor_max: m.revolution_load_factor_range().map(|r| r.1),
            lowest_aft_flap_deg: m.lowest_aft_flap().map(|(_, e)| rad_to_deg(e.value)),
            stop_margin_deg: m.stop_margin_rad().map(|(v, _)| rad_to_deg(v)),
            stop_contacts: m.contacts.len(),
            first_contact_t_s: first.map(|c| c.start_t_s),
            first_contact_blade: first.map(|c| c.blade),
            recovery_time_s: m.recovery.recovery_time_s(),
        }
    }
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
    /// The safety analysis's verdict and metrics.
    #[serde(default)]
    pub safety: Option<SafetyCells>,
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
            safety: None,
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
                safety: None,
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
    if analysis == Analysis::Safety {
        // A time simulation: a run the core stopped is a row with its
        // error (and its verdict, unsafe: it stopped).
        let setup = build(&loaded.resolved, &loaded.src)?;
        let (safety, stopped) = safety_only(&setup, Judging::default());
        return Ok(Row {
            index,
            converged: stopped.is_none(),
            trim: None,
            equilibria: None,
            shaft_angle_deg: None,
            safety: Some(SafetyCells::of(&safety)),
            error: stopped.map(|e| e.to_string()),
        });
    }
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
        Analysis::Safety => unreachable!("handled above"),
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
                        safety: None,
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

/// The columns of the safety analysis (instead of the trim's).
const SAFETY_COLUMNS: [&str; 16] = [
    "verdict",
    "rule",
    "min_rotor_speed_rpm",
    "min_rotor_speed_t_s",
    "min_rotor_speed_margin_rpm",
    "max_rotor_speed_rpm",
    "final_rotor_speed_rpm",
    "revolution_min_rpm",
    "load_factor_min",
    "load_factor_max",
    "lowest_aft_flap_deg",
    "stop_margin_deg",
    "stop_contacts",
    "first_contact_t_s",
    "first_contact_blade",
    "recovery_time_s",
];

fn safety_cells(s: Option<&SafetyCells>) -> Vec<Cell> {
    let num = |f: fn(&SafetyCells) -> Option<f64>| Cell::Num(s.and_then(f));
    vec![
        Cell::Text(s.map(|s| s.verdict.clone())),
        Cell::Text(s.map(|s| s.rule.clone())),
        num(|s| Some(s.min_rotor_speed_rpm)),
        num(|s| Some(s.min_rotor_speed_t_s)),
        num(|s| s.min_rotor_speed_margin_rpm),
        num(|s| Some(s.max_rotor_speed_rpm)),
        num(|s| Some(s.final_rotor_speed_rpm)),
        num(|s| s.revolution_min_rpm),
        num(|s| s.load_factor_min),
        num(|s| s.load_factor_max),
        num(|s| s.lowest_aft_flap_deg),
        num(|s| s.stop_margin_deg),
        Cell::Int(s.map(|s| s.stop_contacts)),
        num(|s| s.first_contact_t_s),
        Cell::Int(s.and_then(|s| s.first_contact_blade)),
        num(|s| s.recovery_time_s),
    ]
}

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
        Analysis::Safety => "safety",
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
    let safety = info.analysis == Analysis::Safety;
    if safety {
        columns.extend(SAFETY_COLUMNS.iter().map(|c| c.to_string()));
    } else {
        columns.extend(TRIM_COLUMNS.iter().map(|c| c.to_string()));
    }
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
        if safety {
            cells.extend(safety_cells(row.safety.as_ref()));
        } else {
            cells.extend(trim_cells(row.trim.as_ref()));
        }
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
