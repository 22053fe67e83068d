//! The map of a 2-D envelope (`envelope --plot` over two keys, or `merge
//! --plot` of one): `envelope.png` and `envelope.svg`, beside the sweep's
//! line figure ([`super::sweep`]), drawn from the rows of `sweep.csv`.
//!
//! Two maps over the grid, the first key across, the second up, one cell
//! per grid point (centred on its values, its edges halfway to the
//! neighbours', so an uneven grid draws as it is):
//!
//! - the margin of the minimum rotor speed to `limits.min_rotor_speed_rpm`
//!   (`min_rotor_speed_margin_rpm`) on a diverging colour map, white at 0,
//!   red below the limit, blue above it, with a colour bar; without a limit,
//!   the minimum rotor speed itself on a sequential map. Each cell that has
//!   room says its number and its verdict, and thick lines along the cell
//!   edges bound the verdicts' regions: solid around the unsafe points,
//!   dashed between safe and marginal ones;
//! - the verdict in its colours (safe green, marginal orange, unsafe
//!   vermillion), each cell naming the rule behind it.
//!
//! A point without a result is a hatched grey cell in both, listed in the
//! legend.

use super::colour::{BLACK, GREEN, ORANGE, VERMILLION};
use super::sweep::{key_label, SweepData};
use crate::plot::heat::{
    cell_axis, cell_edges, diverging, sequential, strips, Cell, ColourBar, Edge, Fill, HeatFigure,
    LegendEntry, Map, Rgb, Swatch,
};
use crate::plot::{LineStyle, Ticks};
use crate::sweep::rows::{Row, SafetyCells};
use crate::sweep::Analysis;

/// The file stem of the figure: `envelope.png` and `envelope.svg`.
pub const STEM: &str = "envelope";

/// Whether `d` gets a map: the safety analysis over two keys.
pub fn applies(d: &SweepData) -> bool {
    d.analysis == Analysis::Safety && d.grid.axes.len() == 2
}

/// Most values of a key whose every value is an axis tick.
const MAX_LABELLED: usize = 12;

/// Strips of the colour bar.
const BAR_STRIPS: usize = 128;

/// The verdicts, in order, with their colours.
pub const VERDICTS: [(&str, Rgb); 3] = [
    ("safe", GREEN),
    ("marginal", ORANGE),
    ("unsafe", VERMILLION),
];

/// The colour of a verdict.
pub fn verdict_colour(verdict: &str) -> Option<Rgb> {
    VERDICTS.iter().find(|v| v.0 == verdict).map(|v| v.1)
}

/// A boundary around the unsafe points: solid.
pub const UNSAFE_BOUNDARY: LineStyle = LineStyle {
    rgb: BLACK,
    width: 5,
    dashed: false,
    marker: None,
};

/// A boundary between safe and marginal points: dashed.
pub const MARGINAL_BOUNDARY: LineStyle = LineStyle {
    rgb: BLACK,
    width: 4,
    dashed: true,
    marker: None,
};

/// The rule behind a verdict in a few words (`below_clearance`: "tail
/// clearance").
pub fn rule_words(rule: &str) -> String {
    match rule {
        "below_clearance" => "tail clearance".into(),
        "near_clearance" => "near clearance".into(),
        "below_min_rotor_speed" => "below min rpm".into(),
        "near_min_rotor_speed" => "near min rpm".into(),
        "above_max_rotor_speed" => "above max rpm".into(),
        "near_max_rotor_speed" => "near max rpm".into(),
        other => other.replace('_', " "),
    }
}

/// The quantity the first map is coloured by, and how.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shade {
    /// `min_rotor_speed_margin_rpm` on [`diverging`], ±`scale` at its ends.
    Margin { scale: f64 },
    /// `min_rotor_speed_rpm` on [`sequential`] from `lo` to `hi`.
    MinRpm { lo: f64, hi: f64 },
}

impl Shade {
    /// How the rows are coloured: by the margin when any row has one (a
    /// limit is set), ±the largest margin at the map's ends; else by the
    /// minimum rotor speed over its range.
    pub fn of<'a>(cells: impl Iterator<Item = &'a SafetyCells> + Clone) -> Shade {
        let margins: Vec<f64> = cells
            .clone()
            .filter_map(|s| s.min_rotor_speed_margin_rpm)
            .filter(|v| v.is_finite())
            .collect();
        if !margins.is_empty() {
            let scale = margins.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            return Shade::Margin {
                scale: if scale > 0.0 { scale } else { 1.0 },
            };
        }
        let rpm: Vec<f64> = cells
            .map(|s| s.min_rotor_speed_rpm)
            .filter(|v| v.is_finite())
            .collect();
        let lo = rpm.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = rpm.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() && lo < hi {
            Shade::MinRpm { lo, hi }
        } else if lo.is_finite() {
            Shade::MinRpm {
                lo: lo - 0.5,
                hi: lo + 0.5,
            }
        } else {
            Shade::MinRpm { lo: 0.0, hi: 1.0 }
        }
    }

    /// The value of a row this shade colours by.
    pub fn value(&self, s: &SafetyCells) -> Option<f64> {
        match self {
            Shade::Margin { .. } => s.min_rotor_speed_margin_rpm,
            Shade::MinRpm { .. } => Some(s.min_rotor_speed_rpm),
        }
        .filter(|v| v.is_finite())
    }

    /// The colour of the value `v`.
    pub fn colour(&self, v: f64) -> Rgb {
        match *self {
            Shade::Margin { scale } => diverging(v / scale),
            Shade::MinRpm { lo, hi } => sequential((v - lo) / (hi - lo)),
        }
    }

    /// The colour bar's range: the values, and 0 for a margin.
    fn range(&self, values: &[f64]) -> (f64, f64) {
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        match *self {
            Shade::Margin { scale } => {
                let (lo, hi) = (lo.min(0.0), hi.max(0.0));
                if lo < hi {
                    (lo, hi)
                } else {
                    (-scale, scale)
                }
            }
            Shade::MinRpm { lo: a, hi: b } => {
                if lo < hi {
                    (lo, hi)
                } else {
                    (a, b)
                }
            }
        }
    }
}

/// A number as the cells print it: one decimal, a typographic minus, and a
/// plus sign on a margin.
fn cell_number(v: f64, signed: bool) -> String {
    let text = if signed {
        format!("{v:+.1}")
    } else {
        format!("{v:.1}")
    };
    text.replace('-', "\u{2212}")
}

/// The limit the margins are measured from, when every row has the same.
fn common_limit<'a>(cells: impl Iterator<Item = &'a SafetyCells>) -> Option<f64> {
    let limits: Vec<f64> = cells
        .filter_map(|s| {
            s.min_rotor_speed_margin_rpm
                .map(|m| s.min_rotor_speed_rpm - m)
        })
        .collect();
    let first = *limits.first()?;
    limits
        .iter()
        .all(|l| (l - first).abs() <= 1e-6 * first.abs().max(1.0))
        .then_some(first)
}

/// The map figure of the 2-D envelope `d` ([`applies`]).
pub fn figure(d: &SweepData) -> HeatFigure {
    let (a, b) = (&d.grid.axes[0], &d.grid.axes[1]);
    let mut rows: Vec<Option<&Row>> = vec![None; d.grid.len()];
    for r in d.rows {
        if let Some(slot) = rows.get_mut(r.index) {
            *slot = Some(r);
        }
    }
    let nb = b.values.len();
    // The result at (i, j): a's i-th value, b's j-th (grid order: b fastest).
    let at = |i: usize, j: usize| -> Option<&SafetyCells> {
        rows.get(i * nb + j)
            .copied()
            .flatten()
            .and_then(|r| r.safety.as_ref())
    };
    let results = || rows.iter().flatten().filter_map(|r| r.safety.as_ref());
    let shade = Shade::of(results());
    let signed = matches!(shade, Shade::Margin { .. });
    let (xe, ye) = (cell_edges(&a.values), cell_edges(&b.values));

    let mut margin_cells = Vec::new();
    let mut verdict_cells = Vec::new();
    let mut values = Vec::new();
    let mut failed = 0;
    for (i, &x) in xe.iter().enumerate() {
        for (j, &y) in ye.iter().enumerate() {
            let s = at(i, j);
            let value = s.and_then(|s| shade.value(s));
            let colour = s.and_then(|s| verdict_colour(&s.verdict));
            let (fill, text) = match (s, value) {
                (Some(s), Some(v)) => {
                    values.push(v);
                    (
                        Fill::Colour(shade.colour(v)),
                        vec![cell_number(v, signed), s.verdict.clone()],
                    )
                }
                _ => (Fill::Hatched, Vec::new()),
            };
            margin_cells.push(Cell { x, y, fill, text });
            let (fill, text) = match (s, colour) {
                (Some(s), Some(c)) => {
                    let mut text = vec![s.verdict.clone()];
                    if !s.rule.is_empty() {
                        text.push(rule_words(&s.rule));
                    }
                    (Fill::Colour(c), text)
                }
                _ => {
                    failed += 1;
                    (Fill::Hatched, Vec::new())
                }
            };
            verdict_cells.push(Cell { x, y, fill, text });
        }
    }

    // The boundaries: every edge between two cells of different verdicts.
    let verdict = |i: usize, j: usize| at(i, j).map(|s| s.verdict.as_str());
    let style = |p: &str, q: &str| {
        if p == "unsafe" || q == "unsafe" {
            UNSAFE_BOUNDARY
        } else {
            MARGINAL_BOUNDARY
        }
    };
    let order = |values: &[f64]| {
        let mut o: Vec<usize> = (0..values.len()).collect();
        o.sort_by(|&p, &q| values[p].total_cmp(&values[q]));
        o
    };
    let (xo, yo) = (order(&a.values), order(&b.values));
    let mut edges = Vec::new();
    for &j in &yo {
        for w in xo.windows(2) {
            if let (Some(p), Some(q)) = (verdict(w[0], j), verdict(w[1], j)) {
                if p != q {
                    let x = xe[w[0]].1;
                    edges.push(Edge {
                        from: (x, ye[j].0),
                        to: (x, ye[j].1),
                        style: style(p, q),
                    });
                }
            }
        }
    }
    for &i in &xo {
        for w in yo.windows(2) {
            if let (Some(p), Some(q)) = (verdict(i, w[0]), verdict(i, w[1])) {
                if p != q {
                    let y = ye[w[0]].1;
                    edges.push(Edge {
                        from: (xe[i].0, y),
                        to: (xe[i].1, y),
                        style: style(p, q),
                    });
                }
            }
        }
    }

    let limit = common_limit(results());
    let (heading, bar_label) = match shade {
        Shade::Margin { .. } => (
            match limit {
                Some(l) => format!(
                    "margin of the minimum rotor speed to its {} rpm limit",
                    cell_number(l, false).trim_end_matches(".0")
                ),
                None => "minimum rotor speed − limits.min_rotor_speed_rpm".into(),
            },
            "min rotor speed margin [rpm]".to_string(),
        ),
        Shade::MinRpm { .. } => (
            "minimum rotor speed (no limit set)".into(),
            "min rotor speed [rpm]".to_string(),
        ),
    };
    let range = shade.range(&values);
    let colour_bar = ColourBar {
        label: bar_label,
        range,
        ticks: Ticks::nice(range.0, range.1, 6),
        strips: strips(range, BAR_STRIPS, |v| shade.colour(v)),
    };

    let mut legend: Vec<LegendEntry> = VERDICTS
        .iter()
        .map(|&(v, c)| LegendEntry {
            label: v.to_string(),
            swatch: Swatch::Fill(Fill::Colour(c)),
        })
        .collect();
    if failed > 0 {
        legend.push(LegendEntry {
            label: "failed (no result)".into(),
            swatch: Swatch::Fill(Fill::Hatched),
        });
    }
    for (style, label) in [
        (UNSAFE_BOUNDARY, "unsafe region boundary"),
        (MARGINAL_BOUNDARY, "safe | marginal boundary"),
    ] {
        if edges.iter().any(|e| e.style == style) {
            legend.push(LegendEntry {
                label: label.into(),
                swatch: Swatch::Line(style),
            });
        }
    }

    let count = |v: &str| results().filter(|s| s.verdict == v).count();
    let failed_words = if failed > 0 {
        format!(", {failed} failed")
    } else {
        String::new()
    };
    let title = format!(
        "envelope map over {} × {} ({} runs: {} safe, {} marginal, {} unsafe{failed_words})",
        a.key,
        b.key,
        d.grid.len(),
        count("safe"),
        count("marginal"),
        count("unsafe"),
    );
    HeatFigure {
        title,
        x: cell_axis(key_label(&a.key), &a.values, MAX_LABELLED),
        y: cell_axis(key_label(&b.key), &b.values, MAX_LABELLED),
        maps: vec![
            Map {
                heading,
                cells: margin_cells,
                edges,
                colour_bar: Some(colour_bar),
            },
            Map {
                heading: "verdict and the rule behind it".into(),
                cells: verdict_cells,
                edges: Vec::new(),
                colour_bar: None,
            },
        ],
        legend,
        size_px: (1400, 880),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::args::Arg;
    use crate::plot::heat::HATCH_BACKGROUND;
    use crate::sweep::grid::{parse_values_axis, Grid};

    fn safety(verdict: &str, rule: &str, min_rpm: f64, limit: Option<f64>) -> SafetyCells {
        SafetyCells {
            verdict: verdict.into(),
            rule: rule.into(),
            min_rotor_speed_rpm: min_rpm,
            min_rotor_speed_t_s: 1.0,
            min_rotor_speed_margin_rpm: limit.map(|l| min_rpm - l),
            max_rotor_speed_rpm: 400.0,
            final_rotor_speed_rpm: 390.0,
            revolution_min_rpm: Some(min_rpm + 1.0),
            load_factor_min: None,
            load_factor_max: None,
            lowest_aft_flap_deg: None,
            stop_margin_deg: None,
            stop_contacts: 0,
            first_contact_t_s: None,
            first_contact_blade: None,
            recovery_time_s: Some(0.0),
        }
    }

    fn row(index: usize, s: Option<SafetyCells>) -> Row {
        Row {
            index,
            converged: s.is_some(),
            trim: None,
            equilibria: None,
            shaft_angle_deg: None,
            safety: s,
            error: None,
        }
    }

    /// a = 0.2, 0.6 across, b = 0, 1, 3 up (uneven).
    fn grid() -> Grid {
        Grid::new(
            vec![
                parse_values_axis("maneuver.load_factor.dip.depth=0.2,0.6").unwrap(),
                parse_values_axis("maneuver.load_factor.dip.hold_s=0,1,3").unwrap(),
            ],
            Arg::Flag("--values"),
        )
        .unwrap()
    }

    fn data<'a>(grid: &'a Grid, rows: &'a [Row]) -> SweepData<'a> {
        SweepData {
            analysis: Analysis::Safety,
            grid,
            rows,
        }
    }

    #[test]
    fn cells_follow_the_grid_and_failed_points_are_hatched() {
        let g = grid();
        let l = Some(300.0);
        // Point 2 has no row at all, point 4 no result.
        let rows = vec![
            row(0, Some(safety("safe", "", 360.0, l))),
            row(
                1,
                Some(safety("marginal", "near_min_rotor_speed", 305.0, l)),
            ),
            row(3, Some(safety("unsafe", "below_clearance", 280.0, l))),
            row(4, None),
            row(5, Some(safety("safe", "", 340.0, l))),
        ];
        let d = data(&g, &rows);
        assert!(applies(&d));
        let fig = figure(&d);
        assert_eq!(fig.maps.len(), 2);
        let (m, v) = (&fig.maps[0], &fig.maps[1]);
        assert_eq!((m.cells.len(), v.cells.len()), (6, 6));
        // Uneven spacing: edges halfway between the values.
        let ys: Vec<(f64, f64)> = m.cells[..3].iter().map(|c| c.y).collect();
        assert_eq!(ys, vec![(-0.5, 0.5), (0.5, 2.0), (2.0, 4.0)]);
        let close = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-12;
        assert!(close(m.cells[0].x, (0.0, 0.4)) && close(m.cells[3].x, (0.4, 0.8)));
        // The margin on the diverging map, ±the largest margin (60 rpm).
        let scale = 60.0;
        assert_eq!(m.cells[0].fill, Fill::Colour(diverging(1.0)));
        assert_eq!(m.cells[1].fill, Fill::Colour(diverging(5.0 / scale)));
        assert_eq!(m.cells[3].fill, Fill::Colour(diverging(-20.0 / scale)));
        assert_eq!(m.cells[0].text, vec!["+60.0", "safe"]);
        assert_eq!(m.cells[3].text, vec!["\u{2212}20.0", "unsafe"]);
        assert_eq!(v.cells[1].text, vec!["marginal", "near min rpm"]);
        assert_eq!(v.cells[3].fill, Fill::Colour(VERMILLION));
        for i in [2, 4] {
            assert_eq!(m.cells[i].fill, Fill::Hatched, "{i}");
            assert_eq!(v.cells[i].fill, Fill::Hatched, "{i}");
        }
        // Boundaries: safe | marginal at b = 0.5 (a = 0.2, dashed), safe |
        // unsafe at a = 0.4 (b = 0, solid); none beside a failed point.
        type Point = (f64, f64);
        let edges: Vec<(Point, Point, bool)> = m
            .edges
            .iter()
            .map(|e| (e.from, e.to, e.style.dashed))
            .collect();
        assert_eq!(edges.len(), 2, "{edges:?}");
        let has = |from, to, dashed| {
            edges
                .iter()
                .any(|e| close(e.0, from) && close(e.1, to) && e.2 == dashed)
        };
        assert!(has((0.4, -0.5), (0.4, 0.5), false), "{edges:?}");
        assert!(has((0.0, 0.5), (0.4, 0.5), true), "{edges:?}");
        let labels: Vec<&str> = fig.legend.iter().map(|e| e.label.as_str()).collect();
        assert!(labels.contains(&"failed (no result)"), "{labels:?}");
        assert!(labels.contains(&"safe | marginal boundary"));
        assert!(fig
            .title
            .ends_with("(6 runs: 2 safe, 1 marginal, 1 unsafe, 2 failed)"));
        assert!(m.heading.contains("300 rpm limit"), "{}", m.heading);
        let bar = m.colour_bar.as_ref().unwrap();
        assert_eq!(bar.range, (-20.0, 60.0));

        // Drawn: one hatched cell per failed point and map, and the legend's.
        let dir = tempfile::TempDir::new().unwrap();
        crate::plot::save(&fig, &dir.path().join("a.svg")).unwrap();
        crate::plot::save(&fig, &dir.path().join("b.svg")).unwrap();
        let svg = std::fs::read_to_string(dir.path().join("a.svg")).unwrap();
        assert_eq!(
            svg,
            std::fs::read_to_string(dir.path().join("b.svg")).unwrap()
        );
        let (r, gr, b) = HATCH_BACKGROUND;
        let hatched = format!("fill=\"#{r:02X}{gr:02X}{b:02X}\"");
        assert_eq!(svg.matches(&hatched).count(), 2 * 2 + 1);
        assert!(svg.contains("failed (no result)"));
    }

    #[test]
    fn without_a_limit_the_map_shows_the_minimum_rotor_speed() {
        let g = grid();
        let rpm = [360.0, 350.0, 340.0, 330.0, 320.0, 310.0];
        let rows: Vec<Row> = rpm
            .iter()
            .enumerate()
            .map(|(i, &r)| row(i, Some(safety("safe", "", r, None))))
            .collect();
        let fig = figure(&data(&g, &rows));
        let m = &fig.maps[0];
        assert_eq!(
            Shade::of(rows.iter().filter_map(|r| r.safety.as_ref())),
            Shade::MinRpm {
                lo: 310.0,
                hi: 360.0
            }
        );
        assert_eq!(m.cells[0].fill, Fill::Colour(sequential(1.0)));
        assert_eq!(m.cells[5].fill, Fill::Colour(sequential(0.0)));
        assert_eq!(m.cells[1].text, vec!["350.0", "safe"]);
        assert!(m.heading.contains("no limit"), "{}", m.heading);
        assert!(m.edges.is_empty());
        let labels: Vec<&str> = fig.legend.iter().map(|e| e.label.as_str()).collect();
        assert_eq!(labels, vec!["safe", "marginal", "unsafe"]);
        // A 1-D envelope or a steady sweep gets no map.
        let one = Grid::new(
            vec![parse_values_axis("maneuver.load_factor.dip.depth=0.2,0.6").unwrap()],
            Arg::Flag("--values"),
        )
        .unwrap();
        assert!(!applies(&data(&one, &rows[..2])));
        let steady = SweepData {
            analysis: Analysis::Trim,
            grid: &g,
            rows: &rows,
        };
        assert!(!applies(&steady));
    }
}
