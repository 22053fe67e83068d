//! Table 3, Fig. 9 and Fig. 10: equilibrium maps of the 3 ft model over the
//! shaft angle (`autorotor_core::steady::map`), one per collective and drag level.
//!
//! At V = 60 ft/s every shaft angle of the grid gets its equilibria; the
//! smallest angle at which a rotor released at 800 rpm reaches a stable
//! autorotation (μ < 0.9) is bisected against the grid angle below it: the
//! minimum shaft angle for autorotation by the paper's procedure (Table 3). The
//! θ0 = 2° maps are Fig. 9 (the stable branch and the unstable hump branch)
//! and Fig. 10 (the flapping at ψ = 0° and 180° of the stable autorotation).

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm};
use autorotor_core::steady::equilibria::Equilibrium;
use autorotor_core::steady::map::{minimum_shaft_angle_map, Criterion, MapColumn, MinimumAngle};
use rayon::prelude::*;

use super::inputs::{map_options, toml_num, Input};
use super::{degrees, Settings};
use crate::error::AppError;

/// The collectives of Table 3, deg.
pub const COLLECTIVES_DEG: [f64; 4] = [0.0, 1.0, 2.0, 3.0];
/// Niemi & Gowda, Table 3: the minimum shaft angle for autorotation of the
/// 3 ft model at θ0 = 0°, 1°, 2° (deg); at θ0 = 3° none up to 24°.
pub const PAPER_MIN_ANGLE_DEG: [Option<f64>; 4] = [Some(6.8), Some(9.0), Some(10.8), None];
/// Niemi & Gowda, Table 3: the advance ratio there.
pub const PAPER_MU: [Option<f64>; 4] = [Some(0.37), Some(0.31), Some(0.22), None];
/// The largest shaft angle of Table 3's search (θ0 = 3°: none up to 24°), deg.
pub const MAX_SHAFT_ANGLE_DEG: f64 = 24.0;
/// The collective of Figs 9 and 10, deg.
pub const FIG9_COLLECTIVE_DEG: f64 = 2.0;
/// The paper's theory for the 3 ft model used c_d0,min = 0.016 (Fig. 9 legend).
pub const PAPER_CD_MIN: f64 = 0.016;
/// The Reynolds number at which the shipped polar's minimum drag is raised to
/// [`PAPER_CD_MIN`] (the nearest tabulated polar is used).
pub const DRAG_REYNOLDS: f64 = 1.5e5;

/// The 3 ft model in the open-jet tunnel (Table 3); the collective is set per map.
pub const TEMPLATE: &str = "\
# Niemi & Gowda (AIAA 2011-1191), Table 3: the 3 ft model (Table 2) at the
# tunnel speed of 60 ft/s; the shaft angle is set per map column, the
# collective per map.
preset = \"model-3ft\"

[initial]
rotor_speed_rpm = 800.0

[maneuver]
airspeed_m_s = 18.288
shaft_angle_deg = 0.0
collective_deg = 0.0

[equilibria]
min_rotor_speed_rpm = 150.0
max_rotor_speed_rpm = 3000.0
release_rotor_speed_rpm = 800.0
";

/// The section drag of a map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DragLevel {
    /// The preset's shipped NeuralFoil NACA 0012 polar as it is.
    Shipped,
    /// The same polar with its drag raised everywhere so that its minimum at
    /// [`DRAG_REYNOLDS`] is [`PAPER_CD_MIN`].
    Paper,
}

impl DragLevel {
    pub const ALL: [DragLevel; 2] = [DragLevel::Shipped, DragLevel::Paper];

    /// Suffix of CSV columns and ids.
    pub fn key(self) -> &'static str {
        match self {
            DragLevel::Shipped => "shipped",
            DragLevel::Paper => "cd016",
        }
    }

    /// Short legend text.
    pub fn short_label(self) -> &'static str {
        match self {
            DragLevel::Shipped => "shipped polar",
            DragLevel::Paper => "c_d,min 0.016",
        }
    }

    /// Legend text.
    pub fn label(self) -> &'static str {
        match self {
            DragLevel::Shipped => "shipped NACA 0012 polar",
            DragLevel::Paper => "c_d,min raised to 0.016",
        }
    }
}

/// One collective at one drag level.
pub struct Map {
    pub collective_deg: f64,
    pub level: DragLevel,
    /// The grid's columns, ascending in shaft angle.
    pub columns: Vec<MapColumn>,
    pub minimum: Option<MinimumAngle>,
}

impl Map {
    /// The minimum shaft angle, deg (None: no autorotation up to the grid's end).
    pub fn minimum_deg(&self) -> Option<f64> {
        self.minimum.as_ref().map(|m| degrees(m.shaft_angle_rad))
    }

    /// (α_s deg, equilibrium) of the stable autorotation at each grid angle,
    /// with the bisected minimum angle's.
    pub fn stable_branch(&self, max_mu: f64) -> Vec<(f64, &Equilibrium)> {
        let mut v: Vec<(f64, &Equilibrium)> = self
            .columns
            .iter()
            .filter_map(|c| {
                c.autorotation(max_mu)
                    .map(|e| (degrees(c.shaft_angle_rad), e))
            })
            .chain(
                self.minimum
                    .iter()
                    .map(|m| (degrees(m.shaft_angle_rad), &m.equilibrium)),
            )
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v.dedup_by(|a, b| a.0 == b.0);
        v
    }

    /// The smallest grid angle, deg, at which a stable autorotation exists
    /// somewhere in the rotor-speed range, whatever the release speed.
    pub fn exists_angle_deg(&self, max_mu: f64) -> Option<f64> {
        self.columns
            .iter()
            .find(|c| c.autorotates(Criterion::Exists, max_mu).is_some())
            .map(|c| degrees(c.shaft_angle_rad))
    }

    /// The hump speed at the largest grid angle, rpm.
    pub fn hump_at_end_rpm(&self) -> Option<f64> {
        self.columns
            .last()
            .and_then(|c| c.hump())
            .map(|h| rad_s_to_rpm(h.omega_rad_s))
    }

    /// (α_s deg, rpm) of the hump speed (the lowest unstable equilibrium)
    /// at each grid angle that has one.
    pub fn hump_branch(&self) -> Vec<(f64, f64)> {
        self.columns
            .iter()
            .filter_map(|c| {
                c.hump()
                    .map(|e| (degrees(c.shaft_angle_rad), rad_s_to_rpm(e.omega_rad_s)))
            })
            .collect()
    }
}

/// The drag raise of [`DragLevel::Paper`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragRaise {
    /// The shipped polar's minimum c_d at [`DRAG_REYNOLDS`].
    pub shipped_cd_min: f64,
    /// The Reynolds number of the polar it is read from.
    pub polar_reynolds: f64,
    /// Added to c_d everywhere.
    pub offset: f64,
}

/// Every map of Table 3 (collectives in order, each at both drag levels).
pub struct Maps {
    pub maps: Vec<Map>,
    pub drag: DragRaise,
    /// The stable autorotations counted: μ below this.
    pub max_mu: f64,
    /// The paper's release speed (about 800 rpm), rad/s.
    pub release_rad_s: f64,
    /// The top of the rotor-speed scan, rpm: no equilibrium above it is found.
    pub scan_max_rpm: f64,
}

impl Maps {
    pub fn get(&self, collective_deg: f64, level: DragLevel) -> &Map {
        self.maps
            .iter()
            .find(|m| m.collective_deg == collective_deg && m.level == level)
            .expect("every collective and level is mapped")
    }
}

fn unsolved(what: String) -> AppError {
    crate::error::unsolved(
        what,
        "the equilibrium map of the 3 ft model failed; `autorotor hump CONFIG \
         --min-shaft-angle` on the Table 3 template of report.md shows the scan (exit code 1)",
    )
}

/// The Table 3 configuration at collective `theta0_deg` and drag level `level`.
pub fn input(theta0_deg: f64, level: DragLevel, drag: &DragRaise) -> Input {
    let input = Input::parse("the Table 3 template", TEMPLATE)
        .with("maneuver.collective_deg", &toml_num(theta0_deg));
    match level {
        DragLevel::Shipped => input,
        DragLevel::Paper => input.with("airfoil.drag_offset", &toml_num(drag.offset)),
    }
}

/// The drag raise of [`DragLevel::Paper`], from the template's shipped polar.
fn drag_raise() -> Result<DragRaise, AppError> {
    let base = Input::parse("the Table 3 template", TEMPLATE).steady_setup()?;
    let AeroModel::Section(Section::Table(table)) = &base.model.aero else {
        return Err(unsolved(
            "the 3 ft model's section is not the shipped table".into(),
        ));
    };
    let shipped_cd_min = table.minimum_drag(DRAG_REYNOLDS);
    // The polar `minimum_drag` reads: the nearest in ln Re.
    let distance = |re: f64| (re / DRAG_REYNOLDS).ln().abs();
    let polar_reynolds = table
        .polars()
        .iter()
        .map(|p| p.reynolds)
        .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
        .unwrap_or(f64::NAN);
    Ok(DragRaise {
        shipped_cd_min,
        polar_reynolds,
        offset: PAPER_CD_MIN - shipped_cd_min,
    })
}

/// Map every collective at both drag levels, in parallel.
pub fn run(settings: &Settings) -> Result<Maps, AppError> {
    let drag = drag_raise()?;
    // Swept from the top: the columns follow the flapping branches from the
    // well-damped high angles down.
    let angles: Vec<f64> = settings
        .shaft_angles_deg
        .iter()
        .rev()
        .map(|&a| deg_to_rad(a))
        .collect();
    let jobs: Vec<(f64, DragLevel)> = COLLECTIVES_DEG
        .iter()
        .flat_map(|&c| DragLevel::ALL.map(|l| (c, l)))
        .collect();
    let maps = jobs
        .par_iter()
        .map(|&(collective_deg, level)| {
            let setup = input(collective_deg, level, &drag).steady_setup()?;
            let options = map_options(&setup, settings.scan_points)?;
            let release = Criterion::Release {
                omega0_rad_s: setup.scan.release_rad_s(),
            };
            let (mut columns, minimum) = minimum_shaft_angle_map(
                &setup.model,
                &setup.maneuver,
                &angles,
                release,
                &options,
                deg_to_rad(settings.angle_tolerance_deg),
            )
            .map_err(|e| unsolved(format!("θ0 = {collective_deg}°, {}: {e}", level.label())))?;
            columns.reverse();
            Ok(Map {
                collective_deg,
                level,
                columns,
                minimum,
            })
        })
        .collect::<Result<Vec<Map>, AppError>>()?;
    let base = input(0.0, DragLevel::Shipped, &drag).steady_setup()?;
    Ok(Maps {
        maps,
        drag,
        max_mu: base.options.max_autorotation_advance_ratio,
        release_rad_s: base.scan.release_rad_s(),
        scan_max_rpm: base.scan.max_rpm,
    })
}
