//! The figure of a torque curve (`torque-curve --plot`): the net torque
//! ⟨Q⟩ against rotor speed from the scan (`torque_curve.csv`), each
//! equilibrium of `equilibria.json` on the zero line (stable: a circle,
//! unstable: a diamond), and vertical guides at the hump speed, the free
//! autorotation and the release speed (with what a rotor released there
//! does). Scan speeds whose trim failed are marked on the zero line.

use super::colour::{BLACK, BLUE, GREEN, GREY, VERMILLION};
use super::{fitted, guide_line, line, marked, series};
use crate::config::Resolved;
use crate::format::{csv_num, significant as sig};
use crate::plot::{Axis, Figure, Guide, LineStyle, Marker};
use crate::steady::analyses::EquilibriaFile;
use crate::steady::curve::CurveRow;
use crate::steady::{SteadyInputs, SteadySetup};

/// The file stem of the figure: `torque_curve.png` and `torque_curve.svg`.
pub const STEM: &str = "torque_curve";

/// Legend labels, also searched for by the tests in the SVG.
pub const CURVE_LABEL: &str = "net torque ⟨Q⟩ (scan)";
pub const STABLE_LABEL: &str = "stable equilibrium";
pub const UNSTABLE_LABEL: &str = "unstable equilibrium";
pub const FAILED_LABEL: &str = "no periodic trim at this speed";

/// What a torque-curve run produced, for its figure.
pub struct CurveData<'a> {
    /// The configuration's name for the title.
    pub source: &'a str,
    /// The rotor for the title (the preset's name, or "custom rotor").
    pub rotor: &'a str,
    /// The steady inputs for the title ("V = 36.48 m/s, α_s = 4°, θ0 = 6°").
    pub inputs: String,
    /// The scan's rotor-speed range, rpm.
    pub range_rpm: (f64, f64),
    /// The rows of `torque_curve.csv`.
    pub rows: &'a [CurveRow],
    /// `equilibria.json`; `None` where refining an equilibrium failed.
    pub equilibria: Option<&'a EquilibriaFile>,
}

impl<'a> CurveData<'a> {
    /// The figure's data from the configuration `res`, its steady `setup`
    /// and what the analysis wrote.
    pub fn new(
        source: &'a str,
        res: &'a Resolved,
        setup: &SteadySetup,
        rows: &'a [CurveRow],
        equilibria: Option<&'a EquilibriaFile>,
    ) -> CurveData<'a> {
        let i = SteadyInputs::of(res);
        let minus = |v: f64| csv_num(v).replace('-', "−");
        let mut inputs = format!(
            "V = {} m/s, α_s = {}°, θ0 = {}°",
            minus(i.airspeed_m_s),
            minus(i.shaft_angle_deg),
            minus(i.collective_deg)
        );
        if i.external_torque_nm != 0.0 {
            inputs.push_str(&format!(", Q_ext = {} N·m", minus(i.external_torque_nm)));
        }
        CurveData {
            source,
            rotor: res.preset.as_deref().unwrap_or("custom rotor"),
            inputs,
            range_rpm: (setup.scan.min_rpm, setup.scan.max_rpm),
            rows,
            equilibria,
        }
    }
}

/// The figure of the torque curve `d`.
pub fn figure(d: &CurveData) -> Figure {
    let curve: Vec<(f64, f64)> = d
        .rows
        .iter()
        .map(|r| {
            (
                r.rotor_speed_rpm,
                r.trim.as_ref().map_or(f64::NAN, |t| t.net_torque_nm),
            )
        })
        .collect();
    let mut s = vec![series(
        CURVE_LABEL,
        marked(line(BLUE, 3), Marker::Circle, curve.len()),
        curve,
    )];
    let failed: Vec<(f64, f64)> = d
        .rows
        .iter()
        .filter(|r| r.trim.is_err())
        .map(|r| (r.rotor_speed_rpm, 0.0))
        .collect();
    if !failed.is_empty() {
        s.push(series(
            FAILED_LABEL,
            LineStyle::points(BLACK, Marker::Square),
            failed,
        ));
    }
    let mut guides = Vec::new();
    if let Some(file) = d.equilibria {
        let at = |stable: bool| -> Vec<(f64, f64)> {
            file.equilibria
                .iter()
                .filter(|e| (e.classification.stability == "stable") == stable)
                .map(|e| (e.classification.rotor_speed_rpm, 0.0))
                .collect()
        };
        let (stable, unstable) = (at(true), at(false));
        if !stable.is_empty() {
            s.push(series(
                STABLE_LABEL,
                LineStyle::points(GREEN, Marker::Circle),
                stable,
            ));
        }
        if !unstable.is_empty() {
            s.push(series(
                UNSTABLE_LABEL,
                LineStyle::points(VERMILLION, Marker::Diamond),
                unstable,
            ));
        }
        if let Some(h) = file.hump_speed_rpm {
            guides.push(Guide::Vertical {
                x: h,
                label: format!("hump speed {} rpm", sig(h, 5)),
                style: guide_line(VERMILLION),
            });
        }
        if let Some(a) = file.autorotation_rpm {
            guides.push(Guide::Vertical {
                x: a,
                label: format!("autorotation {} rpm", sig(a, 5)),
                style: guide_line(GREEN),
            });
        }
        let r = &file.release;
        let what = match r.settles_at_rpm {
            Some(v) => format!("settles at {} rpm", sig(v, 5)),
            None => r.outcome.to_string(),
        };
        guides.push(Guide::Vertical {
            x: r.release_rotor_speed_rpm,
            label: format!(
                "released at {} rpm: {what}",
                csv_num(r.release_rotor_speed_rpm)
            ),
            style: guide_line(GREY),
        });
    }
    let (lo, hi) = d.range_rpm;
    Figure {
        title: format!(
            "{}: net torque vs rotor speed, {}, {}",
            d.source, d.rotor, d.inputs
        ),
        x: Axis::exact("rotor speed Ω [rpm]", lo, hi),
        panels: vec![fitted("net torque ⟨Q⟩ [N·m]", s, guides, true)],
        legend_title: None,
        size_px: Some((1400, 760)),
    }
}
