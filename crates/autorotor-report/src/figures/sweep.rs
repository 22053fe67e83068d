//! The figure of a sweep (`sweep --plot`, `merge --plot`): its results
//! against the swept key, one panel per quantity, from the rows written to
//! `sweep.csv`.
//!
//! The panels: the level-flight shaft angle (that analysis only), the rotor
//! speed (the autorotation; with the hump speed for the equilibria
//! analysis; the net torque instead for the trim analysis, whose rotor speed
//! is fixed), the rotor lift and drag, C_T, μ, and blade 1's flap angle at
//! ψ = 0° and 180° with the coning a0.
//!
//! A 1-D grid puts its key on the x axis. A 2-D grid draws one line per
//! value of one key against the other (the key with more values on the x
//! axis; the first key when they have as many), at most [`MAX_FAMILY`]
//! lines (evenly chosen values, first and last included, the legend's
//! heading says how many of how many), and only one quantity per panel
//! (lift, not drag; β at ψ = 0°, over the tail): lines against a shared
//! axis keep every number readable and put all quantities of the grid in
//! one figure, where a heat map shows one quantity and reads only
//! roughly. A failed point is a gap in its line. More than two keys
//! cannot be drawn ([`check`]). A 2-D envelope also gets its map
//! ([`super::envelope`]): there one quantity, the rotor-speed margin, and
//! the verdict's regions are what the grid is for.

use super::colour::{BLACK, BLUE, GREEN, ORANGE, PURPLE, SKY, VERMILLION};
use super::{fitted, line, marked, series};
use crate::config::schema;
use crate::format::csv_num;
use crate::plot::{Axis, Figure, LineStyle, Marker, Panel, Series};
use crate::sweep::grid::Grid;
use crate::sweep::rows::{analysis_name, Row};
use crate::sweep::Analysis;

/// The file stem of the figure: `sweep.png` and `sweep.svg`.
pub const STEM: &str = "sweep";

/// Most lines of a 2-D grid's family in one panel.
pub const MAX_FAMILY: usize = 10;

/// Why a grid of `axes` keys cannot be drawn, if it cannot.
pub fn check(axes: usize) -> Result<(), String> {
    if axes <= 2 {
        Ok(())
    } else {
        Err(format!(
            "the figure of a sweep draws 1-D and 2-D grids; this grid has {axes} keys (plot \
             sweep.csv yourself, or sweep two keys at a time)"
        ))
    }
}

/// What a sweep produced, for its figure (the same for a sweep and for its
/// shards merged: the title names no file).
pub struct SweepData<'a> {
    pub analysis: Analysis,
    pub grid: &'a Grid,
    /// The rows of `sweep.csv`, in grid order.
    pub rows: &'a [Row],
}

/// One plotted quantity of a row, and its colour in a 1-D grid's figure
/// (each quantity of a panel with several its own, across the figure).
struct Quantity {
    label: &'static str,
    value: fn(&Row) -> Option<f64>,
    rgb: (u8, u8, u8),
}

/// A panel: its axis label and its quantities (the first is the one a 2-D
/// grid draws).
struct PanelSpec {
    axis: &'static str,
    quantities: Vec<Quantity>,
    zero: bool,
}

fn q(label: &'static str, value: fn(&Row) -> Option<f64>, rgb: (u8, u8, u8)) -> Quantity {
    Quantity { label, value, rgb }
}

/// The verdict as a number for its panel: 0 safe, 1 marginal, 2 unsafe.
fn verdict_level(r: &Row) -> Option<f64> {
    match r.safety.as_ref()?.verdict.as_str() {
        "safe" => Some(0.0),
        "marginal" => Some(1.0),
        "unsafe" => Some(2.0),
        _ => None,
    }
}

/// The panels of the safety analysis (`autorotor envelope`): the verdict,
/// the rotor speed, and, where some point has them, the load factor, the
/// flap over the tail and the closest approach to a stop.
fn safety_panels(rows: &[Row]) -> Vec<PanelSpec> {
    fn cell(r: &Row) -> Option<&crate::sweep::rows::SafetyCells> {
        r.safety.as_ref()
    }
    let any = |f: fn(&Row) -> Option<f64>| rows.iter().any(|r| f(r).is_some());
    let mut p = vec![
        PanelSpec {
            axis: "verdict: 0 safe, 1 marginal, 2 unsafe",
            quantities: vec![q("verdict", verdict_level, VERMILLION)],
            zero: true,
        },
        PanelSpec {
            axis: "min rotor speed [rpm]",
            quantities: vec![
                q(
                    "instantaneous",
                    |r| cell(r).map(|s| s.min_rotor_speed_rpm),
                    BLUE,
                ),
                q(
                    "per-revolution mean",
                    |r| cell(r).and_then(|s| s.revolution_min_rpm),
                    SKY,
                ),
            ],
            zero: false,
        },
    ];
    let load: fn(&Row) -> Option<f64> = |r| cell(r).and_then(|s| s.load_factor_min);
    if any(load) {
        p.push(PanelSpec {
            axis: "load factor, rev. min [–]",
            quantities: vec![q("lowest per-revolution mean", load, GREEN)],
            zero: true,
        });
    }
    let aft: fn(&Row) -> Option<f64> = |r| cell(r).and_then(|s| s.lowest_aft_flap_deg);
    if any(aft) {
        p.push(PanelSpec {
            axis: "lowest β at ψ = 0° [deg]",
            quantities: vec![q("β over the tail", aft, ORANGE)],
            zero: true,
        });
    }
    let stop: fn(&Row) -> Option<f64> = |r| cell(r).and_then(|s| s.stop_margin_deg);
    if any(stop) {
        p.push(PanelSpec {
            axis: "stop margin [deg]",
            quantities: vec![q("closest approach to a stop", stop, BLACK)],
            zero: true,
        });
    }
    p
}

fn panels(analysis: Analysis, rows: &[Row]) -> Vec<PanelSpec> {
    if analysis == Analysis::Safety {
        return safety_panels(rows);
    }
    let mut p = Vec::new();
    if analysis == Analysis::LevelFlight {
        p.push(PanelSpec {
            axis: "level-flight shaft angle α_s [deg]",
            quantities: vec![q("shaft angle α_s", |r| r.shaft_angle_deg, BLUE)],
            zero: false,
        });
    }
    p.push(match analysis {
        Analysis::Trim => PanelSpec {
            axis: "net torque ⟨Q⟩ [N·m]",
            quantities: vec![q(
                "net torque ⟨Q⟩",
                |r| r.trim.as_ref().map(|t| t.net_torque_nm),
                BLUE,
            )],
            zero: true,
        },
        Analysis::Equilibria => PanelSpec {
            axis: "rotor speed Ω [rpm]",
            quantities: vec![
                q(
                    "autorotation",
                    |r| r.trim.as_ref().map(|t| t.rotor_speed_rpm),
                    BLUE,
                ),
                q(
                    "hump speed",
                    |r| r.equilibria.as_ref().and_then(|e| e.hump_speed_rpm),
                    VERMILLION,
                ),
            ],
            zero: false,
        },
        Analysis::Autorotation | Analysis::LevelFlight | Analysis::Safety => PanelSpec {
            axis: "rotor speed Ω [rpm]",
            quantities: vec![q(
                "autorotation",
                |r| r.trim.as_ref().map(|t| t.rotor_speed_rpm),
                BLUE,
            )],
            zero: false,
        },
    });
    p.push(PanelSpec {
        axis: "rotor force [N]",
        quantities: vec![
            q("lift L", |r| r.trim.as_ref().map(|t| t.lift_n), GREEN),
            q("drag D", |r| r.trim.as_ref().map(|t| t.drag_n), PURPLE),
        ],
        zero: true,
    });
    p.push(PanelSpec {
        axis: "thrust coefficient C_T [–]",
        quantities: vec![q("C_T", |r| r.trim.as_ref().map(|t| t.c_t), BLUE)],
        zero: false,
    });
    p.push(PanelSpec {
        axis: "advance ratio μ [–]",
        quantities: vec![q("μ", |r| r.trim.as_ref().map(|t| t.mu), BLUE)],
        zero: false,
    });
    p.push(PanelSpec {
        axis: "blade 1 flapping [deg]",
        quantities: vec![
            q(
                "β at ψ = 0° (tail)",
                |r| r.trim.as_ref().map(|t| t.beta_psi0_deg),
                ORANGE,
            ),
            q(
                "β at ψ = 180° (nose)",
                |r| r.trim.as_ref().map(|t| t.beta_psi180_deg),
                SKY,
            ),
            q("coning a0", |r| r.trim.as_ref().map(|t| t.a0_deg), BLACK),
        ],
        zero: true,
    });
    p
}

/// `maneuver.shaft_angle_deg [deg]` (a key's unit from the schema; `[–]`
/// without one).
pub fn key_label(key: &str) -> String {
    let unit = schema::info(key).map_or("", |i| i.unit);
    format!("{key} [{}]", if unit.is_empty() { "–" } else { unit })
}

/// The styles of a 2-D grid's lines.
const FAMILY_RGB: [(u8, u8, u8); 7] = [BLUE, VERMILLION, GREEN, PURPLE, ORANGE, SKY, BLACK];

fn family_style(i: usize) -> LineStyle {
    LineStyle {
        rgb: FAMILY_RGB[i % FAMILY_RGB.len()],
        width: 3,
        dashed: (i / FAMILY_RGB.len()) % 2 == 1,
        marker: None,
    }
}

/// Up to [`MAX_FAMILY`] of `n` indices, evenly spread, first and last included.
fn family_indices(n: usize) -> Vec<usize> {
    if n <= MAX_FAMILY {
        return (0..n).collect();
    }
    let mut picked: Vec<usize> = (0..MAX_FAMILY)
        .map(|k| ((k * (n - 1)) as f64 / (MAX_FAMILY - 1) as f64).round() as usize)
        .collect();
    picked.dedup();
    picked
}

/// The row of each grid point (by index); `None` for a point without one.
fn by_index<'a>(grid: &Grid, rows: &'a [Row]) -> Vec<Option<&'a Row>> {
    let mut out = vec![None; grid.len()];
    for r in rows {
        if let Some(slot) = out.get_mut(r.index) {
            *slot = Some(r);
        }
    }
    out
}

fn one_d(d: &SweepData) -> (Axis, Vec<Panel>, Option<String>) {
    let axis = &d.grid.axes[0];
    let rows = by_index(d.grid, d.rows);
    let xs = &axis.values;
    let panels = panels(d.analysis, d.rows)
        .into_iter()
        .map(|spec| {
            let s: Vec<Series> = spec
                .quantities
                .iter()
                .map(|qty| {
                    let points: Vec<(f64, f64)> = xs
                        .iter()
                        .zip(&rows)
                        .map(|(&x, r)| (x, r.and_then(qty.value).unwrap_or(f64::NAN)))
                        .collect();
                    let style = marked(line(qty.rgb, 3), Marker::Circle, points.len());
                    // A panel's only line is named by its axis.
                    let label = if spec.quantities.len() > 1 {
                        qty.label
                    } else {
                        ""
                    };
                    series(label, style, points)
                })
                .collect();
            fitted_from(spec.axis, s, spec.zero)
        })
        .collect();
    (x_axis(&axis.key, xs), panels, None)
}

fn two_d(d: &SweepData) -> (Axis, Vec<Panel>, Option<String>) {
    let (a, b) = (&d.grid.axes[0], &d.grid.axes[1]);
    // The key with more values on the x axis.
    let x_first = a.values.len() >= b.values.len();
    let (x_axis_def, family) = if x_first { (a, b) } else { (b, a) };
    let rows = by_index(d.grid, d.rows);
    let nb = b.values.len();
    let row_at = |ix: usize, jf: usize| -> Option<&Row> {
        let (i, j) = if x_first { (ix, jf) } else { (jf, ix) };
        rows.get(i * nb + j).copied().flatten()
    };
    let picked = family_indices(family.values.len());
    let specs = panels(d.analysis, d.rows);
    let mut panels_out = Vec::new();
    for spec in &specs {
        let mut s = Vec::new();
        // The equilibria's rotor-speed panel: autorotation solid, hump dashed.
        let both = spec.quantities.len() == 2 && spec.quantities[1].label == "hump speed";
        let quantities: &[Quantity] = if both {
            &spec.quantities
        } else {
            &spec.quantities[..1]
        };
        for (k, &jf) in picked.iter().enumerate() {
            for (qi, qty) in quantities.iter().enumerate() {
                let points: Vec<(f64, f64)> = x_axis_def
                    .values
                    .iter()
                    .enumerate()
                    .map(|(ix, &x)| (x, row_at(ix, jf).and_then(qty.value).unwrap_or(f64::NAN)))
                    .collect();
                let mut style = marked(family_style(k), Marker::Circle, points.len());
                if qi == 1 {
                    style = style.dashed();
                }
                let label = if qi == 0 {
                    csv_num(family.values[jf]).replace('-', "−")
                } else {
                    format!(
                        "{} (hump speed)",
                        csv_num(family.values[jf]).replace('-', "−")
                    )
                };
                s.push(series(label, style, points));
            }
        }
        let axis = if both {
            "autorotation (solid), hump speed (dashed) [rpm]"
        } else if spec.quantities.len() > 1 {
            // The panel's first quantity alone.
            match spec.quantities[0].label {
                "lift L" => "rotor lift L [N]",
                "β at ψ = 0° (tail)" => "β₁ at ψ = 0° (tail) [deg]",
                _ => spec.axis,
            }
        } else {
            spec.axis
        };
        panels_out.push(fitted_from(axis, s, spec.zero));
    }
    let n = family.values.len();
    let heading = if picked.len() < n {
        format!(
            "{} ({} of {n} values)",
            key_label(&family.key),
            picked.len()
        )
    } else {
        key_label(&family.key)
    };
    (
        x_axis(&x_axis_def.key, &x_axis_def.values),
        panels_out,
        Some(heading),
    )
}

/// A panel over its series, from zero when asked or when the values vary
/// by less than [`FLAT_FRACTION`] of their size (a steady C_T to four
/// digits: tick labels of six digits say nothing a flat line does not).
fn fitted_from(label: &str, s: Vec<Series>, zero: bool) -> Panel {
    let values = super::ys(&s, &[]);
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let size = lo.abs().max(hi.abs());
    let flat = lo <= hi && hi - lo < FLAT_FRACTION * size;
    fitted(label, s, Vec::new(), zero || flat)
}

/// Values that vary by less than this fraction of their size are drawn from zero.
pub const FLAT_FRACTION: f64 = 0.01;

fn x_axis(key: &str, values: &[f64]) -> Axis {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if lo < hi {
        // Padded so that the end points' markers are not cut by the frame.
        let pad = 0.03 * (hi - lo);
        Axis {
            label: key_label(key),
            range: (lo - pad, hi + pad),
            ticks: crate::plot::Ticks::nice(lo - pad, hi + pad, 8),
        }
    } else {
        Axis::fit(key_label(key), values.iter().copied(), false)
    }
}

/// Height of one panel, pixels.
const PANEL_PX: u32 = 360;

/// The figure of the sweep `d` (a grid of one or two keys, [`check`]).
pub fn figure(d: &SweepData) -> Figure {
    let (x, panels, legend_title) = if d.grid.axes.len() >= 2 {
        two_d(d)
    } else {
        one_d(d)
    };
    let converged = d.rows.iter().filter(|r| r.converged).count();
    let keys: Vec<&str> = d.grid.axes.iter().map(|a| a.key.as_str()).collect();
    let height = 220 + PANEL_PX * panels.len() as u32;
    let title = if d.analysis.is_time_simulation() {
        let count = |v: &str| {
            d.rows
                .iter()
                .filter(|r| r.safety.as_ref().is_some_and(|s| s.verdict == v))
                .count()
        };
        format!(
            "envelope over {} ({} runs: {} safe, {} marginal, {} unsafe)",
            keys.join(" × "),
            d.grid.len(),
            count("safe"),
            count("marginal"),
            count("unsafe")
        )
    } else {
        format!(
            "sweep: {} analysis over {} ({} points, {converged} converged)",
            analysis_name(d.analysis),
            keys.join(" × "),
            d.grid.len()
        )
    };
    Figure {
        title,
        x,
        panels,
        legend_title,
        size_px: Some((1400, height)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_family_keeps_its_ends_and_at_most_max_family_lines() {
        assert_eq!(family_indices(4), vec![0, 1, 2, 3]);
        let picked = family_indices(25);
        assert_eq!(picked.len(), MAX_FAMILY);
        assert_eq!((picked[0], picked[MAX_FAMILY - 1]), (0, 24));
        assert!(picked.windows(2).all(|w| w[0] < w[1]));
        assert!(check(2).is_ok() && check(3).is_err());
    }

    #[test]
    fn keys_are_labelled_with_their_units() {
        assert_eq!(
            key_label("maneuver.shaft_angle_deg"),
            "maneuver.shaft_angle_deg [deg]"
        );
        assert_eq!(key_label("airfoil.cd0"), "airfoil.cd0 [–]");
    }
}
