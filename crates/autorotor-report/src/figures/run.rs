//! The figure of a simulation run (`simulate --plot`): stacked panels
//! against time, drawn from what the run wrote.
//!
//! 1. Rotor speed: every `history.csv` row, the per-revolution means of
//!    `revolutions.csv`, and guide lines at the rotor's limits
//!    (`[limits] min_rotor_speed_rpm`, `max_rotor_speed_rpm`), the hump
//!    speed at the final inputs (when the run was judged with it, as
//!    `autorotor safety` does) and the recovery threshold (when the rotor
//!    fell below it).
//! 2. Shaft angle α_s (the schedule's, or the pilot's).
//! 3. With `[aircraft] mass_kg`: the load factor n = L/(m g₀), every row
//!    and per revolution, and the pilot's target n(t) when a pilot flies
//!    `maneuver.load_factor`.
//! 4. When the airspeed varies over the run (a pilot flying the flight
//!    path, `pilot.flight_path`, or a schedule `maneuver.airspeed_m_s`): the
//!    airspeed V of every row. It varies when its range over the history
//!    rows, max − min, exceeds [`AIRSPEED_VARIES_FRACTION`] of their mean;
//!    a constant-airspeed run has no such panel.
//! 5. and 6. Each blade's flap angle where it passes ψ = 180° (over the
//!    nose) and ψ = 0° (over the tail), from `azimuth.csv`, with the flap
//!    stops and `limits.clearance_flap_deg`.
//! 7. For a teetering hub, the teeter angle with its stops.
//!
//! Every stop contact of the safety metrics is a point at its start time and
//! its angle farthest beyond the stop (a flap contact in the ψ panel of the
//! half of the disc where it began). The title gives the configuration,
//! the rotor and the safety verdict.

use autorotor_core::model::units::{rad_s_to_rpm, rad_to_deg, G0_M_S2};
use autorotor_core::safety::StopKind;

use super::colour::{BLACK, BLUE, DARK, GREEN, GREY, ORANGE, PURPLE, SKY, VERMILLION};
use super::{fitted, guide_line, horizontal, line, marked, series};
use crate::config::Resolved;
use crate::format::{csv_num, significant as sig};
use crate::output::KeptHistory;
use crate::plot::{Axis, Figure, Guide, LineStyle, Marker, Panel, Series};
use autorotor_config::safety::Safety;

/// The file stem of the figure: `run.png` and `run.svg`.
pub const STEM: &str = "run";

/// The `history.csv` columns the figure reads (a run keeps them in memory,
/// [`crate::output::CsvRecorder::keep`]).
pub const COLUMNS: [&str; 6] = [
    "t_s",
    "rotor_speed_rpm",
    "shaft_angle_deg",
    "airspeed_m_s",
    "lift_n",
    "teeter_deg",
];

/// Legend labels, also searched for by the tests in the SVG.
pub const HISTORY_LABEL: &str = "every history row";
pub const REVOLUTION_LABEL: &str = "per-revolution mean";
pub const TARGET_LABEL: &str = "target n(t) (maneuver.load_factor)";
pub const CONTACT_LABEL: &str = "stop contact (start, deepest angle)";
pub const AIRSPEED_LABEL: &str = "airspeed V [m/s]";

/// The airspeed varies over a run, and is drawn, when max − min of its
/// history rows exceeds this fraction of their mean (1 %: 0.35 m/s at
/// 35 m/s; a constant airspeed, the same in every row, never does).
pub const AIRSPEED_VARIES_FRACTION: f64 = 0.01;

/// Samples of the pilot's target n(t) over the run.
const TARGET_SAMPLES: usize = 600;

/// What a run produced, for its figure.
pub struct RunData<'a> {
    /// The configuration's name for the title (its path as given).
    pub source: &'a str,
    pub resolved: &'a Resolved,
    /// The [`COLUMNS`] of every history row and the azimuth crossings.
    pub history: &'a KeptHistory,
    pub safety: &'a Safety,
}

/// Blade `n`'s (1-based) line style in the flap panels, of `blades`: the
/// blades at one azimuth nearly coincide, so each is drawn narrower than
/// the one before (and over it), and all stay in sight.
fn blade_style(n: usize, blades: usize) -> LineStyle {
    const BLADES: [(u8, u8, u8); 5] = [GREEN, PURPLE, SKY, ORANGE, BLUE];
    let i = n.saturating_sub(1);
    let wider = blades.min(4).saturating_sub(n) as u32;
    LineStyle {
        rgb: BLADES[i % BLADES.len()],
        width: 2 + 2 * wider,
        dashed: (i / BLADES.len()) % 2 == 1,
        marker: None,
    }
}

fn history_style() -> LineStyle {
    line(BLUE, 3)
}

/// Most revolutions drawn as points (about 18 px apart); more are a line.
const MAX_REVOLUTION_POINTS: usize = 70;

/// The per-revolution means: points over the history's line (which they
/// follow but for its ripple), a dashed line when there are too many.
fn revolution_style(points: usize) -> LineStyle {
    if points <= MAX_REVOLUTION_POINTS {
        LineStyle::points(ORANGE, Marker::Circle)
    } else {
        line(ORANGE, 2).dashed()
    }
}

fn contact_style() -> LineStyle {
    LineStyle::points(BLACK, Marker::Triangle)
}

/// "−1°" (as given, with a typographic minus).
fn degrees(v: f64) -> String {
    format!("{}°", csv_num(v)).replace('-', "−")
}

/// A duration to 6 significant digits, without trailing zeros ("10", "0.000167").
fn seconds(t: f64) -> String {
    let s = sig(t, 6);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The end of the run, s: of its metrics, or of its last row (a run stopped
/// within its first step).
fn end_time(d: &RunData) -> f64 {
    let last = d.history.column("t_s").and_then(|t| t.last().copied());
    [Some(d.safety.metrics.end_t_s), last]
        .into_iter()
        .flatten()
        .filter(|t| t.is_finite())
        .fold(0.0, f64::max)
}

/// The title: configuration, rotor, duration and the verdict with its rule.
fn title(d: &RunData) -> String {
    let v = &d.safety.verdict;
    let rule = v
        .findings
        .iter()
        .find(|f| f.level == v.level)
        .map(|f| format!(" ({})", f.rule.replace('_', " ")))
        .unwrap_or_default();
    format!(
        "{}: {}, {} s — safety verdict: {}{rule}",
        d.source,
        super::rotor_words(d.resolved),
        seconds(end_time(d)),
        v.level
    )
}

/// (t, column) of every history row.
fn history_points(h: &KeptHistory, name: &str, scale: f64) -> Vec<(f64, f64)> {
    match (h.column("t_s"), h.column(name)) {
        (Some(t), Some(v)) => t.into_iter().zip(v).map(|(t, v)| (t, v * scale)).collect(),
        _ => Vec::new(),
    }
}

fn rotor_speed_panel(d: &RunData) -> Panel {
    let m = &d.safety.metrics;
    let means: Vec<(f64, f64)> = m
        .revolutions
        .iter()
        .map(|r| {
            (
                0.5 * (r.start_t_s + r.end_t_s),
                rad_s_to_rpm(r.rotor_speed_rad_s),
            )
        })
        .collect();
    let n = means.len();
    let s = vec![
        series(
            HISTORY_LABEL,
            history_style(),
            history_points(d.history, "rotor_speed_rpm", 1.0),
        ),
        series(REVOLUTION_LABEL, revolution_style(n), means),
    ];
    let lim = &d.resolved.limits;
    let mut guides = Vec::new();
    if let Some(v) = lim.min_rotor_speed_rpm {
        guides.push(horizontal(
            v,
            format!("minimum rotor speed {} rpm", csv_num(v)),
            VERMILLION,
        ));
    }
    if let Some(v) = lim.max_rotor_speed_rpm {
        guides.push(horizontal(
            v,
            format!("maximum rotor speed {} rpm", csv_num(v)),
            VERMILLION,
        ));
    }
    if let Some(w) = d.safety.hump.as_ref().and_then(|h| h.hump_speed_rad_s) {
        guides.push(horizontal(
            rad_s_to_rpm(w),
            format!(
                "hump speed at the final inputs {} rpm",
                sig(rad_s_to_rpm(w), 4)
            ),
            PURPLE,
        ));
    }
    if m.recovery.fell_below_at_s.is_some() {
        let w = m.recovery.threshold_rad_s;
        guides.push(horizontal(
            rad_s_to_rpm(w),
            format!(
                "recovery threshold {} rpm ({} % of the initial speed)",
                sig(rad_s_to_rpm(w), 4),
                csv_num(100.0 * d.resolved.safety.recovery_fraction)
            ),
            GREY,
        ));
    }
    fitted("rotor speed Ω [rpm]", s, guides, false)
}

fn shaft_angle_panel(d: &RunData) -> Panel {
    let label = if d.resolved.maneuver.load_factor.is_some() {
        "shaft angle α_s (pilot) [deg]"
    } else {
        "shaft angle α_s [deg]"
    };
    let s = vec![series(
        HISTORY_LABEL,
        history_style(),
        history_points(d.history, "shaft_angle_deg", 1.0),
    )];
    fitted(label, s, Vec::new(), true)
}

/// The load factor, when the configuration gives the aircraft's mass.
fn load_factor_panel(d: &RunData) -> Option<Panel> {
    let mass = d.resolved.aircraft.as_ref()?.mass_kg;
    let m = &d.safety.metrics;
    let means: Vec<(f64, f64)> = m
        .revolutions
        .iter()
        .filter_map(|r| Some((0.5 * (r.start_t_s + r.end_t_s), r.load_factor?)))
        .collect();
    let n = means.len();
    let mut s = vec![
        series(
            HISTORY_LABEL,
            history_style(),
            history_points(d.history, "lift_n", 1.0 / (mass * G0_M_S2)),
        ),
        series(REVOLUTION_LABEL, revolution_style(n), means),
    ];
    if let Some(target) = &d.resolved.maneuver.load_factor {
        let end = m.end_t_s.max(0.0);
        let points = (0..=TARGET_SAMPLES)
            .map(|k| {
                let t = end * k as f64 / TARGET_SAMPLES as f64;
                (t, target.sample(t).value)
            })
            .collect();
        s.push(series(TARGET_LABEL, line(BLACK, 2).dashed(), points));
    }
    Some(fitted("load factor n [g]", s, Vec::new(), true))
}

/// Whether the airspeeds `v` of the history rows vary
/// ([`AIRSPEED_VARIES_FRACTION`]); rows without a number are left out.
pub fn airspeed_varies(v: &[f64]) -> bool {
    let finite: Vec<f64> = v.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.len() < 2 {
        return false;
    }
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = finite.iter().sum::<f64>() / finite.len() as f64;
    hi - lo > AIRSPEED_VARIES_FRACTION * mean.abs()
}

/// The airspeed of every history row, when it varies over the run.
fn airspeed_panel(d: &RunData) -> Option<Panel> {
    let points = history_points(d.history, "airspeed_m_s", 1.0);
    let v: Vec<f64> = points.iter().map(|p| p.1).collect();
    if !airspeed_varies(&v) {
        return None;
    }
    let s = vec![series(HISTORY_LABEL, history_style(), points)];
    Some(fitted(AIRSPEED_LABEL, s, Vec::new(), false))
}

/// The contacts with `stop` kinds for which `keep` holds, as points.
fn contact_points(d: &RunData, keep: impl Fn(StopKind, f64) -> bool) -> Vec<(f64, f64)> {
    d.safety
        .metrics
        .contacts
        .iter()
        .filter(|c| keep(c.stop, c.start_azimuth_rad))
        .map(|c| (c.start_t_s, rad_to_deg(c.peak_angle_rad)))
        .collect()
}

/// Each blade's flap angle at ψ = `azimuth_deg` (0 or 180), with the stops
/// (the one that side of the disc reaches sets the axis: the lower over the
/// tail, the upper over the nose) and, over the tail, the clearance.
fn flap_panel(d: &RunData, azimuth_deg: f64) -> Panel {
    let aft = azimuth_deg == 0.0;
    let mut s: Vec<Series> = (1..=d.resolved.rotor.blades)
        .map(|blade| {
            let points: Vec<(f64, f64)> = d
                .history
                .crossings
                .iter()
                .filter(|c| c.blade == blade && c.azimuth_deg == azimuth_deg)
                .map(|c| (c.t_s, c.beta_deg))
                .collect();
            let style = marked(
                blade_style(blade, d.resolved.rotor.blades),
                Marker::Circle,
                points.len(),
            );
            series(format!("blade {blade}"), style, points)
        })
        .collect();
    let contacts = contact_points(d, |stop, psi| {
        stop != StopKind::Teeter && (psi.cos() >= 0.0) == aft
    });
    if !contacts.is_empty() {
        s.push(series(CONTACT_LABEL, contact_style(), contacts));
    }
    // The guides that set the axis, and those drawn only when inside it.
    let mut fit = Vec::new();
    let mut inside = Vec::new();
    if let Some(stops) = &d.resolved.rotor.stops {
        let up = horizontal(
            stops.up_deg,
            format!("upper flap stop {}", degrees(stops.up_deg)),
            DARK,
        );
        let down = horizontal(
            stops.down_deg,
            format!("lower flap stop {}", degrees(stops.down_deg)),
            DARK,
        );
        if aft {
            fit.push(down);
            inside.push(up);
        } else {
            fit.push(up);
            inside.push(down);
        }
    }
    if let (true, Some(c)) = (aft, d.resolved.limits.clearance_flap_deg) {
        fit.push(horizontal(
            c,
            format!("tail clearance {}", degrees(c)),
            VERMILLION,
        ));
    }
    let label = if aft {
        "β at ψ = 0° (tail) [deg]"
    } else {
        "β at ψ = 180° (nose) [deg]"
    };
    let mut panel = fitted(label, s, fit, false);
    let (lo, hi) = panel.y.range;
    panel.guides.extend(inside.into_iter().filter(|g| match g {
        Guide::Horizontal { y, .. } => (lo..=hi).contains(y),
        _ => false,
    }));
    panel
}

/// The teeter angle of a teetering hub, with its stops.
fn teeter_panel(d: &RunData) -> Option<Panel> {
    let teeter = d.resolved.rotor.teeter.as_ref()?;
    let mut s = vec![series(
        HISTORY_LABEL,
        history_style(),
        history_points(d.history, "teeter_deg", 1.0),
    )];
    let contacts = contact_points(d, |stop, _| stop == StopKind::Teeter);
    if !contacts.is_empty() {
        s.push(series(CONTACT_LABEL, contact_style(), contacts));
    }
    let guides = teeter
        .stops
        .as_ref()
        .map(|st| {
            [st.stop_deg, -st.stop_deg]
                .into_iter()
                .map(|y| Guide::Horizontal {
                    y,
                    label: format!("teeter stop {}", degrees(y)),
                    style: guide_line(DARK),
                })
                .collect()
        })
        .unwrap_or_default();
    Some(fitted("teeter angle [deg]", s, guides, true))
}

/// Height of one panel, pixels.
const PANEL_PX: u32 = 380;

/// The figure of the run `d`.
pub fn figure(d: &RunData) -> Figure {
    let mut panels = vec![rotor_speed_panel(d), shaft_angle_panel(d)];
    panels.extend(load_factor_panel(d));
    panels.extend(airspeed_panel(d));
    panels.push(flap_panel(d, 180.0));
    panels.push(flap_panel(d, 0.0));
    panels.extend(teeter_panel(d));
    let end = end_time(d);
    let end = if end > 0.0 { end } else { 1.0 };
    let height = 200 + PANEL_PX * panels.len() as u32;
    Figure {
        title: title(d),
        x: Axis::exact("time t [s]", 0.0, end),
        panels,
        legend_title: None,
        size_px: Some((1400, height)),
    }
}

#[cfg(test)]
mod tests {
    use super::airspeed_varies;

    #[test]
    fn the_airspeed_varies_beyond_one_percent_of_its_mean() {
        // Constant (at any speed, hovering included), or one row: no panel.
        assert!(!airspeed_varies(&[36.48; 50]));
        assert!(!airspeed_varies(&[0.0; 3]));
        assert!(!airspeed_varies(&[35.0]));
        assert!(!airspeed_varies(&[]));
        // 35 → 29 m/s (the pull-up of examples/autogyro_parabola.toml).
        assert!(airspeed_varies(&[35.0, 33.0, 29.0, 31.0]));
        // Within 1 % of the mean (40 m/s: 0.4 m/s) it does not, beyond it does.
        assert!(!airspeed_varies(&[40.0, 40.39, 40.0]));
        assert!(airspeed_varies(&[40.0, 40.5, 40.0]));
        // Empty cells (NaN) are left out.
        assert!(!airspeed_varies(&[40.0, f64::NAN, 40.0]));
        assert!(airspeed_varies(&[0.0, f64::NAN, 1.0]));
    }
}
