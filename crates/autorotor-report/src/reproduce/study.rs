//! The model choices as a study (docs/theory.md §13–§16, §19): what yawed flow,
//! the inflow model and the sections' surface state each do to Table 3, the
//! PCA-2 glides of NACA TR 475 and the 30 ft rotor's pushovers (Figs 13–14);
//! and Table 3 as the experiment was run, the tunnel speed ramped up after
//! the release, with its sensitivity to the (unreported) ramp time.

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::shipped::{self, Surface};
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm};
use autorotor_core::rotor_system::ModelOptions;
use autorotor_core::steady::map::{minimum_shaft_angle_map, minimum_shaft_angle_ramped, Criterion};
use autorotor_core::validation::pca2::{self, Collective, Comparison, Row, Setup};
use rayon::prelude::*;

use super::artifacts::{csv_table, Plot};
use super::inputs::{map_options, Input, FIG13, FIG14};
use super::maps::{self, DragLevel, DragRaise, Maps, PAPER_MIN_ANGLE_DEG};
use super::report::Block;
use super::transients::run_input;
use super::{degrees, Settings};
use crate::error::AppError;
use crate::format::csv_num;
use crate::plot::{Axis, Figure, Guide, LineStyle, Marker, Panel, Series};

/// The CSV tables of the section.
pub const MODELS_CSV: &str = "study_models.csv";
pub const RAMP_CSV: &str = "table3_ramp.csv";
/// The ramp plot's file stem.
pub const RAMP_STEM: &str = "table3_ramp";

/// The PCA-2 glide whose rotor speed sets the collective (as in the flight
/// section).
const CALIBRATION_RUN: u32 = 4;

/// A set of model choices.
#[derive(Clone, Copy, Debug)]
pub struct Variant {
    pub name: &'static str,
    pub yawed_flow: bool,
    pub inflow: InflowModel,
    /// Each preset's own surface state (false: the other one).
    pub preset_surface: bool,
}

impl Variant {
    fn options(&self) -> ModelOptions {
        ModelOptions {
            yawed_flow: self.yawed_flow,
            inflow: self.inflow,
            ..ModelOptions::default()
        }
    }

    /// The surface of a preset whose blades are `preset`.
    fn surface(&self, preset: Surface) -> Surface {
        match (self.preset_surface, preset) {
            (true, s) => s,
            (false, Surface::Smooth) => Surface::Rough,
            (false, Surface::Rough) => Surface::Smooth,
        }
    }
}

const DEFAULT: Variant = Variant {
    name: "default: yawed flow, three-state inflow, each preset's surface",
    yawed_flow: true,
    inflow: InflowModel::PittPetersHarmonic,
    preset_surface: true,
};

/// The variants of the full study: the default, then one choice changed at
/// a time, then all of them (the model before these choices existed).
const VARIANTS: [Variant; 6] = [
    DEFAULT,
    Variant {
        name: "no yawed flow (drag on the chordwise wind only)",
        yawed_flow: false,
        ..DEFAULT
    },
    Variant {
        name: "uniform inflow (one-state Pitt–Peters)",
        inflow: InflowModel::PittPeters,
        ..DEFAULT
    },
    Variant {
        name: "Drees linear inflow (quasi-static)",
        inflow: InflowModel::Drees,
        ..DEFAULT
    },
    Variant {
        name: "the other surface state (3 ft rough, PCA-2 smooth)",
        preset_surface: false,
        ..DEFAULT
    },
    Variant {
        name: "classic: no yawed flow, uniform inflow, smooth sections",
        yawed_flow: false,
        inflow: InflowModel::PittPeters,
        preset_surface: true,
    },
];

/// What one variant gives.
pub struct Outcome {
    pub variant: Variant,
    /// Table 3, θ0 = 0°, shipped polar, release at 800 rpm: (α_s,min deg, μ).
    pub table3: Option<(f64, f64)>,
    /// The TR 475 comparison (θ0 calibrated on run 4).
    pub flight: Result<Comparison, String>,
    /// Fig. 13 and Fig. 14 minimum rotor speed, rpm (the examples' §12 section).
    pub fig13_min_rpm: f64,
    pub fig14_min_rpm: f64,
}

/// One search of the ramp study.
pub struct RampCase {
    pub level: DragLevel,
    pub collective_deg: f64,
    pub ramp_s: f64,
    /// (α_s,min deg, μ), None: no autorotation up to 24°.
    pub minimum: Option<(f64, f64)>,
}

pub struct Study {
    pub outcomes: Vec<Outcome>,
    pub ramps: Vec<RampCase>,
    /// Grid step and bisection tolerance of the study's maps, deg.
    pub angle_step_deg: f64,
    pub angle_tolerance_deg: f64,
}

/// The ramp times of the study, s (0: the release criterion).
fn ramp_times(settings: &Settings) -> Vec<f64> {
    if settings.quick {
        vec![0.0, 5.0]
    } else {
        vec![0.0, 5.0, 10.0, 20.0]
    }
}

/// The 3 ft model's Table 3 setup at θ0 with `variant`'s choices.
fn table3_input(theta0_deg: f64, level: DragLevel, drag: &DragRaise, v: &Variant) -> Input {
    let surface = v.surface(Surface::Smooth);
    maps::input(theta0_deg, level, drag)
        .with(
            "model.yawed_flow",
            if v.yawed_flow { "true" } else { "false" },
        )
        .with("model.inflow", &format!("\"{}\"", v.inflow.name()))
        .with("airfoil.surface", &format!("\"{surface}\""))
}

/// The study's shaft angles from 24° down, rad.
fn angles(step_deg: f64) -> Vec<f64> {
    let n = (maps::MAX_SHAFT_ANGLE_DEG / step_deg).round() as usize;
    (0..=n)
        .rev()
        .map(|k| deg_to_rad(k as f64 * step_deg))
        .collect()
}

fn unsolved(what: String) -> AppError {
    crate::error::unsolved(
        what,
        "a case of the model-choice study failed; run its configuration with `autorotor hump` \
         or `autorotor simulate` to see where",
    )
}

/// Run the study (cases in parallel, collected in a fixed order).
pub fn run(settings: &Settings, m: &Maps) -> Result<Study, AppError> {
    let (angle_step_deg, angle_tolerance_deg) = if settings.quick {
        (4.0, 0.25)
    } else {
        (2.0, 0.1)
    };
    let grid = angles(angle_step_deg);
    let tolerance = deg_to_rad(angle_tolerance_deg);
    let variants: &[Variant] = if settings.quick {
        &VARIANTS[..2]
    } else {
        &VARIANTS
    };
    let outcomes = variants
        .par_iter()
        .map(|v| outcome(v, m, &grid, tolerance, settings))
        .collect::<Result<Vec<_>, AppError>>()?;
    let mut jobs = Vec::new();
    let levels: &[DragLevel] = if settings.quick {
        &[DragLevel::Paper]
    } else {
        &DragLevel::ALL
    };
    let collectives: &[f64] = if settings.quick { &[0.0] } else { &[0.0, 1.0] };
    for &level in levels {
        for &theta0 in collectives {
            for ramp_s in ramp_times(settings) {
                jobs.push((level, theta0, ramp_s));
            }
        }
    }
    let ramps = jobs
        .par_iter()
        .map(|&(level, theta0, ramp_s)| {
            let input = table3_input(theta0, level, &m.drag, &DEFAULT);
            let setup = input.steady_setup()?;
            let options = map_options(&setup, settings.scan_points)?;
            let (_, min) = minimum_shaft_angle_ramped(
                &setup.model,
                &setup.maneuver,
                &grid,
                m.release_rad_s,
                ramp_s,
                &options,
                tolerance,
            )
            .map_err(|e| unsolved(format!("Table 3 ramp {ramp_s} s, θ0 = {theta0}°: {e}")))?;
            Ok(RampCase {
                level,
                collective_deg: theta0,
                ramp_s,
                minimum: min.map(|m| (degrees(m.shaft_angle_rad), m.equilibrium.trim.averages.mu)),
            })
        })
        .collect::<Result<Vec<_>, AppError>>()?;
    Ok(Study {
        outcomes,
        ramps,
        angle_step_deg,
        angle_tolerance_deg,
    })
}

fn outcome(
    v: &Variant,
    m: &Maps,
    grid: &[f64],
    tolerance: f64,
    settings: &Settings,
) -> Result<Outcome, AppError> {
    // Table 3, θ0 = 0°, the shipped polar, release at 800 rpm.
    let setup = table3_input(0.0, DragLevel::Shipped, &m.drag, v).steady_setup()?;
    let options = map_options(&setup, settings.scan_points)?;
    let (_, min) = minimum_shaft_angle_map(
        &setup.model,
        &setup.maneuver,
        grid,
        Criterion::Release {
            omega0_rad_s: m.release_rad_s,
        },
        &options,
        tolerance,
    )
    .map_err(|e| unsolved(format!("Table 3 ({}): {e}", v.name)))?;
    let table3 = min.map(|m| (degrees(m.shaft_angle_rad), m.equilibrium.trim.averages.mu));
    // The PCA-2 glides.
    let flight = (|| {
        let mut setup = Setup::pca2(v.options()).map_err(|e| e.to_string())?;
        let surface = v.surface(Surface::Rough);
        let section = shipped::section_with("goe429", surface)
            .expect("goe429 is shipped")
            .map_err(|e| e.to_string())?;
        setup.aero = AeroModel::Section(section);
        pca2::compare_tr475(
            &setup,
            Collective::Calibrated {
                run: CALIBRATION_RUN,
            },
            1,
        )
        .map_err(|e| e.to_string())
    })();
    // Figs 13–14 (the examples pin the §12 parametric section: no surface).
    let pushover = |e| {
        let input = Input::example(e)
            .with(
                "model.yawed_flow",
                if v.yawed_flow { "true" } else { "false" },
            )
            .with("model.inflow", &format!("\"{}\"", v.inflow.name()));
        run_input(input).map(|r| rad_s_to_rpm(r.summary.rotor_speed_min.value))
    };
    Ok(Outcome {
        variant: *v,
        table3,
        flight,
        fig13_min_rpm: pushover(&FIG13)?,
        fig14_min_rpm: pushover(&FIG14)?,
    })
}

/// Mean and largest |x| of `f` over the validation glides.
fn spread(c: &Comparison, f: impl Fn(&Row) -> Option<f64>) -> Option<(f64, f64)> {
    let v: Vec<f64> = c.validation_rows().filter_map(&f).map(f64::abs).collect();
    if v.is_empty() {
        return None;
    }
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    Some((mean, v.iter().copied().fold(0.0, f64::max)))
}

fn fx(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}")
}

fn pair(v: Option<(f64, f64)>, decimals: usize) -> String {
    v.map_or_else(
        || "–".into(),
        |(mean, max)| format!("{} / {}", fx(mean, decimals), fx(max, decimals)),
    )
}

fn angle_text(v: Option<(f64, f64)>) -> String {
    v.map_or_else(
        || "none ≤ 24°".into(),
        |(a, mu)| format!("{} (μ {})", fx(a, 2), fx(mu, 3)),
    )
}

/// The ramp plot: minimum shaft angle against ramp time, per drag level and
/// collective, the paper's values as guides.
pub fn plot(s: &Study) -> Plot {
    let mut series = Vec::new();
    let mut columns = Vec::new();
    let mut k = 0;
    for level in DragLevel::ALL {
        for theta0 in [0.0, 1.0] {
            let points: Vec<(f64, f64)> = s
                .ramps
                .iter()
                .filter(|r| r.level == level && r.collective_deg == theta0)
                .filter_map(|r| r.minimum.map(|(a, _)| (r.ramp_s, a)))
                .collect();
            if s.ramps
                .iter()
                .all(|r| r.level != level || r.collective_deg != theta0)
            {
                continue;
            }
            series.push(Series {
                label: format!("θ0 = {}°, {}", csv_num(theta0), level.label()),
                style: LineStyle::cycle(k).with_marker(Marker::Circle),
                points,
            });
            columns.push(format!(
                "min_shaft_angle_deg_theta0_{}_{}",
                csv_num(theta0),
                level.key()
            ));
            k += 1;
        }
    }
    let guides = [0usize, 1]
        .iter()
        .filter_map(|&i| {
            PAPER_MIN_ANGLE_DEG[i].map(|a| Guide::Horizontal {
                y: a,
                label: format!("paper, θ0 = {i}°: {a}°"),
                style: LineStyle {
                    rgb: (90, 90, 90),
                    width: 2,
                    dashed: true,
                    marker: None,
                },
            })
        })
        .collect();
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain([6.8, 9.0])
        .collect();
    let xs: Vec<f64> = s.ramps.iter().map(|r| r.ramp_s).collect();
    Plot {
        stem: RAMP_STEM,
        figure: Figure {
            title: "Table 3 as run: minimum shaft angle against ramp time (3 ft model)".into(),
            x: Axis::fit("ramp time of the tunnel speed, 0 → 60 ft/s [s]", xs, true),
            panels: vec![Panel {
                y: Axis::fit("minimum shaft angle [deg]", ys, true),
                series,
                zero_line: false,
                guides,
            }],
            legend_title: None,
            size_px: None,
        },
        x_column: "ramp_s",
        columns,
    }
}

/// The report section and its two CSV tables.
pub fn section(s: &Study, plot: &Plot) -> (Vec<Block>, String, String) {
    let mut model_rows = Vec::new();
    let mut model_csv = Vec::new();
    for o in &s.outcomes {
        let (theta0, rpm, cl, a0, a1, b1) = match &o.flight {
            Ok(c) => (
                fx(c.collective_rad.to_degrees(), 2),
                pair(spread(c, Row::rotor_speed_error_percent), 1),
                pair(spread(c, Row::c_l_error_percent), 1),
                pair(spread(c, |r| r.flapping_error_deg().map(|e| e[0])), 2),
                pair(spread(c, |r| r.flapping_error_deg().map(|e| e[1])), 2),
                pair(spread(c, |r| r.flapping_error_deg().map(|e| e[2])), 2),
            ),
            Err(e) => {
                let text = format!("failed: {e}");
                (
                    text,
                    "–".into(),
                    "–".into(),
                    "–".into(),
                    "–".into(),
                    "–".into(),
                )
            }
        };
        model_rows.push(vec![
            o.variant.name.to_string(),
            angle_text(o.table3),
            theta0.clone(),
            rpm.clone(),
            cl.clone(),
            a0.clone(),
            a1.clone(),
            b1.clone(),
            fx(o.fig13_min_rpm, 1),
            fx(o.fig14_min_rpm, 1),
        ]);
        let num = |v: Option<f64>, d: usize| v.map_or(String::new(), |x| fx(x, d));
        let mean = |f: &dyn Fn(&Row) -> Option<f64>| {
            o.flight
                .as_ref()
                .ok()
                .and_then(|c| spread(c, f))
                .map(|(m, _)| m)
        };
        model_csv.push(vec![
            crate::format::csv_text(o.variant.name),
            num(o.table3.map(|t| t.0), 3),
            num(o.table3.map(|t| t.1), 4),
            num(
                o.flight
                    .as_ref()
                    .ok()
                    .map(|c| c.collective_rad.to_degrees()),
                4,
            ),
            num(mean(&Row::rotor_speed_error_percent), 2),
            num(mean(&Row::c_l_error_percent), 2),
            num(mean(&|r: &Row| r.flapping_error_deg().map(|e| e[0])), 3),
            num(mean(&|r: &Row| r.flapping_error_deg().map(|e| e[1])), 3),
            num(mean(&|r: &Row| r.flapping_error_deg().map(|e| e[2])), 3),
            fx(o.fig13_min_rpm, 3),
            fx(o.fig14_min_rpm, 3),
        ]);
    }
    let models_csv = csv_table(
        &[
            "variant",
            "table3_min_shaft_angle_deg_theta0_0",
            "table3_mu_theta0_0",
            "pca2_collective_deg",
            "pca2_rotor_speed_error_percent_mean_abs",
            "pca2_c_l_error_percent_mean_abs",
            "pca2_a0_error_deg_mean_abs",
            "pca2_a1_error_deg_mean_abs",
            "pca2_b1_error_deg_mean_abs",
            "fig13_min_rotor_speed_rpm",
            "fig14_min_rotor_speed_rpm",
        ],
        &model_csv,
    );
    let ramp_rows: Vec<Vec<String>> = s
        .ramps
        .iter()
        .map(|r| {
            vec![
                csv_num(r.collective_deg),
                r.level.label().to_string(),
                csv_num(r.ramp_s),
                angle_text(r.minimum),
                PAPER_MIN_ANGLE_DEG[r.collective_deg as usize]
                    .map_or("none".into(), |a| format!("{a}")),
            ]
        })
        .collect();
    let ramp_csv_rows: Vec<Vec<String>> = s
        .ramps
        .iter()
        .map(|r| {
            vec![
                csv_num(r.collective_deg),
                r.level.key().to_string(),
                csv_num(r.ramp_s),
                r.minimum.map_or(String::new(), |m| fx(m.0, 3)),
                r.minimum.map_or(String::new(), |m| fx(m.1, 4)),
            ]
        })
        .collect();
    let ramp_csv = csv_table(
        &[
            "collective_deg",
            "drag_level",
            "ramp_s",
            "min_shaft_angle_deg",
            "mu_at_minimum",
        ],
        &ramp_csv_rows,
    );
    let blocks = vec![
        Block::Heading(2, "The model choices as a study".into()),
        Block::Paragraph(format!(
            "What each modelling choice does, one at a time from the default (docs/theory.md \
             §13–§15). Table 3: the 3 ft model at θ0 = 0° with its shipped NACA 0012 polar, \
             released at 800 rpm (grid {}° from 24° down, bisected to {}°; the paper: 6.8° at \
             μ 0.37). PCA-2 (TR 475): the collective calibrated on run {CALIBRATION_RUN}'s rotor \
             speed for each variant, then the mean and the largest |error| over the validation \
             glides (μ ≤ 0.45; goals ±5 % rpm, ±10 % C_L, ±1° flapping). Figs 13–14: the \
             minimum rotor speed of the examples (the §12 parametric section, so the surface \
             state does not apply; the paper ≈ 365 and ≈ 335 rpm). Every number is in `{MODELS_CSV}`.",
            csv_num(s.angle_step_deg),
            csv_num(s.angle_tolerance_deg),
        )),
        Block::Table {
            header: [
                "variant",
                "Table 3 θ0 = 0°: α_s,min [deg]",
                "PCA-2 θ0 [deg]",
                "PCA-2 |Δ rpm| mean / max [%]",
                "|Δ C_L| mean / max [%]",
                "|Δ a0| [deg]",
                "|Δ a1| [deg]",
                "|Δ b1| [deg]",
                "Fig. 13 min [rpm]",
                "Fig. 14 min [rpm]",
            ]
            .iter()
            .map(|h| h.to_string())
            .collect(),
            rows: model_rows,
        },
        Block::Heading(3, "Table 3 as the experiment was run".into()),
        Block::Paragraph(format!(
            "The paper's procedure: the model spun to about 800 rpm, the tunnel started, the \
             drive removed, the tunnel speed then raised to about 60 ft/s. Here the rotor, \
             settled at 800 rpm in still air, is released as the air speed past the fixed \
             model rises linearly from 0 to 60 ft/s over the ramp time \
             (`autorotor_core::steady::map::minimum_shaft_angle_ramped`; the air's acceleration is no \
             inertial load on a fixed model); the rotor speed at the end of the ramp then goes \
             to the stable equilibrium of the full-speed map whose basin it lies in. The ramp \
             time was not reported, hence the sensitivity; 0 s is the release criterion of \
             Table 3 above (on this study's coarser grid). Default model; every number is in \
             `{RAMP_CSV}`."
        )),
        Block::Table {
            header: ["θ0 [deg]", "section drag", "ramp [s]", "α_s,min [deg]", "paper [deg]"]
                .iter()
                .map(|h| h.to_string())
                .collect(),
            rows: ramp_rows,
        },
        Block::Figure {
            stem: plot.stem.into(),
            caption: "Table 3 as run: the minimum shaft angle for autorotation against the \
                      tunnel's ramp time; dashed, the paper's"
                .into(),
        },
    ];
    (blocks, models_csv, ramp_csv)
}
