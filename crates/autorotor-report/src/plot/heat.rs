//! Maps: one filled cell per point of a 2-D grid over two axes, with text
//! in each cell that has room for it, lines along cell edges (say the
//! boundaries between regions) and a colour bar; several maps side by side
//! under one title and one legend ([`HeatFigure`], drawn by
//! [`save`](super::save) and [`render_staged`](super::render_staged) like
//! a [`Figure`](super::Figure)).
//!
//! The same conventions as the line charts: labelled axes with their units,
//! the embedded font, a typographic minus, deterministic output. The colour
//! maps ([`diverging`], [`sequential`]) are interpolated between sampled
//! stops of ColorBrewer's RdBu and of viridis: lightness changes evenly
//! along them, and the diverging one is lightest at its centre.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use super::{
    draw_title, ticks, Axis, Drawing, LineStyle, Scale, TickedAxis, Ticks, DESC_PX, LEGEND_PX,
    TICK_PX,
};

/// An sRGB colour.
pub type Rgb = (u8, u8, u8);

/// How a cell is filled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fill {
    Colour(Rgb),
    /// No value: [`HATCH_BACKGROUND`] crossed by diagonal [`HATCH_LINE`]s.
    Hatched,
}

/// The ground of a hatched cell.
pub const HATCH_BACKGROUND: Rgb = (222, 222, 222);
/// The lines of a hatched cell.
pub const HATCH_LINE: Rgb = (95, 95, 95);

/// One cell: the rectangle `x.0..x.1` × `y.0..y.1` (in the axes' units),
/// its fill, and lines of text centred in it (all cells of a map set
/// alike: every line where they fit in every cell, else the first line
/// alone, smaller if need be, else none).
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub fill: Fill,
    pub text: Vec<String>,
}

/// A straight line over the cells (in the axes' units), say a cell edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Edge {
    pub from: (f64, f64),
    pub to: (f64, f64),
    pub style: LineStyle,
}

/// A vertical colour bar beside a map: `strips` (from, to, colour) of its
/// value range, with its ticks and label.
#[derive(Clone, Debug, PartialEq)]
pub struct ColourBar {
    pub label: String,
    pub range: (f64, f64),
    pub ticks: Ticks,
    pub strips: Vec<(f64, f64, Rgb)>,
}

/// One map: a heading over it, its cells, the lines over them, and
/// optionally a colour bar on its right.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub heading: String,
    pub cells: Vec<Cell>,
    pub edges: Vec<Edge>,
    pub colour_bar: Option<ColourBar>,
}

/// What a legend entry shows beside its label.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swatch {
    Fill(Fill),
    Line(LineStyle),
}

/// One entry of the legend under the title.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    pub label: String,
    pub swatch: Swatch,
}

/// Maps side by side over the same axes.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatFigure {
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    pub maps: Vec<Map>,
    pub legend: Vec<LegendEntry>,
    pub size_px: (u32, u32),
}

/// Width of the strip right of a map that holds its colour bar, pixels.
const BAR_AREA_PX: f64 = 170.0;
/// Height of the strip over a map that holds its heading, pixels.
const HEADING_AREA_PX: f64 = 44.0;
/// Width of the colour bar itself, pixels.
const BAR_PX: f64 = 34.0;
/// Cell text size, pixels.
const CELL_TEXT_PX: f64 = 21.0;
/// Spacing of a hatched cell's lines, pixels.
const HATCH_SPACING_PX: f64 = 11.0;

/// The colour at `t` of a map interpolated linearly between evenly spaced
/// `stops` (`t` from 0 to 1, clamped; NaN gives the middle).
fn interpolate(stops: &[Rgb], t: f64) -> Rgb {
    let t = if t.is_nan() { 0.5 } else { t.clamp(0.0, 1.0) };
    let n = stops.len() - 1;
    let at = t * n as f64;
    let i = (at.floor() as usize).min(n - 1);
    let f = at - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (stops[i], stops[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// ColorBrewer's 11-class RdBu, red to blue.
const RDBU: [Rgb; 11] = [
    (103, 0, 31),
    (178, 24, 43),
    (214, 96, 77),
    (244, 165, 130),
    (253, 219, 199),
    (247, 247, 247),
    (209, 229, 240),
    (146, 197, 222),
    (67, 147, 195),
    (33, 102, 172),
    (5, 48, 97),
];

/// viridis at ten evenly spaced points, dark purple to yellow.
const VIRIDIS: [Rgb; 10] = [
    (68, 1, 84),
    (72, 40, 120),
    (62, 74, 137),
    (49, 104, 142),
    (38, 130, 142),
    (31, 158, 137),
    (53, 183, 121),
    (110, 206, 88),
    (181, 222, 43),
    (253, 231, 37),
];

/// The diverging colour map at `t` in −1 … 1: dark red at −1, near white
/// at 0, dark blue at 1 (clamped).
pub fn diverging(t: f64) -> Rgb {
    interpolate(&RDBU, (t + 1.0) / 2.0)
}

/// The sequential colour map at `t` in 0 … 1: dark purple to yellow (clamped).
pub fn sequential(t: f64) -> Rgb {
    interpolate(&VIRIDIS, t)
}

/// The relative luminance of an sRGB colour, 0 (black) to 1 (white).
pub fn luminance((r, g, b): Rgb) -> f64 {
    let lin = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
}

/// Text that reads on `fill`: black or white, whichever contrasts more
/// (WCAG's contrast ratio: white wins below a luminance of about 0.18).
pub fn text_colour(fill: Fill) -> Rgb {
    match fill {
        Fill::Colour(c) if 1.05 / (luminance(c) + 0.05) > (luminance(c) + 0.05) / 0.05 => {
            (255, 255, 255)
        }
        _ => (0, 0, 0),
    }
}

/// `n` strips of a colour bar over `range`, each coloured at its middle.
pub fn strips(range: (f64, f64), n: usize, colour: impl Fn(f64) -> Rgb) -> Vec<(f64, f64, Rgb)> {
    let (lo, hi) = range;
    (0..n)
        .map(|i| {
            let a = lo + (hi - lo) * i as f64 / n as f64;
            let b = lo + (hi - lo) * (i + 1) as f64 / n as f64;
            (a, b, colour(0.5 * (a + b)))
        })
        .collect()
}

/// The edges of the cells centred on `values` (in any order): halfway
/// between neighbours, the outer ones as far out as the nearest inner one
/// (a single value gets a cell of ±5 % of itself, ±0.5 at zero). Returns
/// (lower, upper) edge for each value, in the order given.
pub fn cell_edges(values: &[f64]) -> Vec<(f64, f64)> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let sorted: Vec<f64> = order.iter().map(|&i| values[i]).collect();
    let n = sorted.len();
    let mut out = vec![(0.0, 0.0); n];
    for (k, &i) in order.iter().enumerate() {
        let v = sorted[k];
        let lo = if k > 0 {
            0.5 * (sorted[k - 1] + v)
        } else if n > 1 {
            v - 0.5 * (sorted[1] - v)
        } else {
            v - if v == 0.0 { 0.5 } else { 0.05 * v.abs() }
        };
        let hi = if k + 1 < n {
            0.5 * (v + sorted[k + 1])
        } else if n > 1 {
            v + 0.5 * (v - sorted[k - 1])
        } else {
            v + if v == 0.0 { 0.5 } else { 0.05 * v.abs() }
        };
        out[i] = (lo, hi);
    }
    out
}

/// An axis over the cells of `values`, ticked at the values themselves when
/// there are at most `max_labelled` (each cell's value under its centre),
/// else at 1-2-5 steps.
pub fn cell_axis(label: impl Into<String>, values: &[f64], max_labelled: usize) -> Axis {
    let edges = cell_edges(values);
    let lo = edges.iter().map(|e| e.0).fold(f64::INFINITY, f64::min);
    let hi = edges.iter().map(|e| e.1).fold(f64::NEG_INFINITY, f64::max);
    let ticks = if values.len() <= max_labelled {
        let mut major = values.to_vec();
        major.sort_by(f64::total_cmp);
        major.dedup();
        // The labels' decimals: those of the closest two values.
        let step = major
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let step = if step.is_finite() { step } else { 1.0 };
        Ticks {
            step: label_step(&major, step),
            major,
            minor: Vec::new(),
        }
    } else {
        Ticks::nice(lo, hi, 8)
    };
    Axis {
        label: label.into(),
        range: (lo, hi),
        ticks,
    }
}

/// The largest 1-2-5 step at most `step` whose decimals print every one
/// of `values` as it is (so 0.2, 0.6, 1 print as 0.2, 0.6, 1.0).
fn label_step(values: &[f64], step: f64) -> f64 {
    let mut s = 10f64.powf(step.log10().floor());
    for _ in 0..6 {
        let exact = values.iter().all(|v| {
            let text = ticks::label(*v, s).replace('\u{2212}', "-");
            text.parse::<f64>()
                .is_ok_and(|p| (p - v).abs() <= 1e-9 * v.abs().max(1.0))
        });
        if exact {
            return s;
        }
        s /= 10.0;
    }
    s
}

impl Drawing for HeatFigure {
    fn size_px(&self) -> (u32, u32) {
        self.size_px
    }

    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        scale: f64,
    ) -> Result<(), String> {
        draw(root, self, &Scale(scale)).map_err(|e| e.to_string())
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn rgb((r, g, b): Rgb) -> RGBColor {
    RGBColor(r, g, b)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &HeatFigure,
    k: &Scale,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    let body = draw_title(root, &fig.title, k)?;
    let legend_rows = legend_rows(root, &fig.legend, k)?;
    let legend_h = if legend_rows.is_empty() {
        0
    } else {
        k.upx(LEGEND_PX * 1.7) * legend_rows.len() as u32 + k.upx(14.0)
    };
    let (legend, plots) = body.split_vertically(legend_h);
    draw_legend(&legend, &fig.legend, &legend_rows, k)?;

    // The maps share the width; one with a colour bar takes its strip more.
    let bars = fig.maps.iter().filter(|m| m.colour_bar.is_some()).count() as i32;
    let n = fig.maps.len().max(1) as i32;
    let base = (w as i32 - bars * k.px(BAR_AREA_PX)) / n;
    let mut rest = plots;
    for map in &fig.maps {
        let width = base
            + if map.colour_bar.is_some() {
                k.px(BAR_AREA_PX)
            } else {
                0
            };
        let (area, next) = rest.split_horizontally(width);
        rest = next;
        draw_map(&area, fig, map, k)?;
    }
    Ok(())
}

fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &HeatFigure,
    map: &Map,
    k: &Scale,
) -> DrawResult<DB> {
    let (chart_area, bar_area) = if map.colour_bar.is_some() {
        let (w, _) = area.dim_in_pixel();
        let (a, b) = area.split_horizontally(w as i32 - k.px(BAR_AREA_PX));
        (a, Some(b))
    } else {
        (area.clone(), None)
    };
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_top(k.px(HEADING_AREA_PX))
        .margin_left(k.px(8.0))
        .margin_right(k.px(24.0))
        .margin_bottom(k.px(10.0))
        .x_label_area_size(k.px(80.0))
        .y_label_area_size(k.px(110.0))
        .build_cartesian_2d(TickedAxis::new(&fig.x), TickedAxis::new(&fig.y))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .axis_style(k.stroke(RGBColor(40, 40, 40), 1.5))
        .set_all_tick_mark_size(k.px(6.0))
        .x_label_style(k.text(TICK_PX))
        .y_label_style(k.text(TICK_PX))
        .axis_desc_style(k.text(DESC_PX))
        .x_desc(fig.x.label.as_str())
        .y_desc(fig.y.label.as_str())
        .draw()?;
    let plot = chart.plotting_area();
    // The heading, centred over the plotting area.
    let (xs, _) = plot.get_pixel_range();
    let base = chart_area.get_base_pixel().0;
    chart_area.draw(&Text::new(
        map.heading.clone(),
        ((xs.start + xs.end) / 2 - base, k.px(HEADING_AREA_PX / 2.0)),
        k.text(DESC_PX).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    for cell in &map.cells {
        draw_cell(plot, cell, k)?;
    }
    if let Some(layout) = cell_text_layout(plot, &map.cells, k)? {
        for cell in &map.cells {
            draw_cell_text(plot, cell, layout, k)?;
        }
    }
    for edge in &map.edges {
        draw_edge(plot, edge, k)?;
    }
    let ((x0, x1), (y0, y1)) = (fig.x.range, fig.y.range);
    plot.draw(&Rectangle::new(
        [(x0, y1), (x1, y0)],
        k.stroke(RGBColor(40, 40, 40), 1.5),
    ))?;
    if let (Some(bar), Some(bar_area)) = (&map.colour_bar, bar_area) {
        let (_, ys) = plot.get_pixel_range();
        let base = bar_area.get_base_pixel().1;
        draw_colour_bar(&bar_area, bar, (ys.start - base, ys.end - base), k)?;
    }
    Ok(())
}

type Plot<DB> = DrawingArea<DB, plotters::coord::cartesian::Cartesian2d<TickedAxis, TickedAxis>>;

fn draw_cell<DB: DrawingBackend>(plot: &Plot<DB>, cell: &Cell, k: &Scale) -> DrawResult<DB> {
    let corners = [(cell.x.0, cell.y.1), (cell.x.1, cell.y.0)];
    match cell.fill {
        Fill::Colour(c) => plot.draw(&Rectangle::new(corners, rgb(c).filled()))?,
        Fill::Hatched => {
            plot.draw(&Rectangle::new(corners, rgb(HATCH_BACKGROUND).filled()))?;
            let (a, b) = (
                plot.map_coordinate(&corners[0]),
                plot.map_coordinate(&corners[1]),
            );
            let (w, h) = (b.0 - a.0, b.1 - a.1);
            let style = k.stroke(rgb(HATCH_LINE), 1.5);
            for (p, q) in hatch_lines(w, h, k.px(HATCH_SPACING_PX)) {
                plot.draw(&(EmptyElement::at(corners[0]) + PathElement::new(vec![p, q], style)))?;
            }
        }
    }
    Ok(())
}

/// The text sizes tried in the cells, as fractions of [`CELL_TEXT_PX`].
const CELL_TEXT_SCALES: [f64; 3] = [1.0, 0.85, 0.72];

/// How the cells' texts are set: every line or the first alone, at a size
/// (pixels); the first of (all lines, first line) × [`CELL_TEXT_SCALES`]
/// that fits in every cell, so that all cells of a map read alike. None:
/// no text fits.
fn cell_text_layout<DB: DrawingBackend>(
    plot: &Plot<DB>,
    cells: &[Cell],
    k: &Scale,
) -> Result<Option<(bool, f64)>, DrawingAreaErrorKind<DB::ErrorType>> {
    let pad = k.px(4.0);
    for all in [true, false] {
        for f in CELL_TEXT_SCALES {
            let size = CELL_TEXT_PX * f;
            let style = k.text(size);
            let line_h = k.px(size * 1.25);
            let mut fits = true;
            for cell in cells.iter().filter(|c| !c.text.is_empty()) {
                let lines = if all { &cell.text[..] } else { &cell.text[..1] };
                let (a, b) = (
                    plot.map_coordinate(&(cell.x.0, cell.y.1)),
                    plot.map_coordinate(&(cell.x.1, cell.y.0)),
                );
                let (w, h) = (b.0 - a.0, b.1 - a.1);
                let mut widest = 0;
                for l in lines {
                    let (tw, _) = plot.estimate_text_size(l, &style)?;
                    widest = widest.max(tw as i32 + tw as i32 / 20);
                }
                if widest + 2 * pad > w || line_h * lines.len() as i32 + 2 * pad > h {
                    fits = false;
                    break;
                }
            }
            if fits {
                return Ok(Some((all, size)));
            }
        }
    }
    Ok(None)
}

/// A cell's text, centred in it (`all`: every line, else the first).
fn draw_cell_text<DB: DrawingBackend>(
    plot: &Plot<DB>,
    cell: &Cell,
    (all, size): (bool, f64),
    k: &Scale,
) -> DrawResult<DB> {
    if cell.text.is_empty() {
        return Ok(());
    }
    let lines = if all { &cell.text[..] } else { &cell.text[..1] };
    let colour = rgb(text_colour(cell.fill));
    let style = k.text(size).color(&colour);
    let line_h = k.px(size * 1.25);
    let centre = (0.5 * (cell.x.0 + cell.x.1), 0.5 * (cell.y.0 + cell.y.1));
    let top = -(line_h * (lines.len() as i32 - 1)) / 2;
    for (i, l) in lines.iter().enumerate() {
        plot.draw(
            &(EmptyElement::at(centre)
                + Text::new(
                    l.clone(),
                    (0, top + line_h * i as i32),
                    style.pos(Pos::new(HPos::Center, VPos::Center)),
                )),
        )?;
    }
    Ok(())
}

/// The 45° lines of a hatched `w` × `h` pixel box, `spacing` apart, as
/// (from, to) offsets from its top-left corner.
fn hatch_lines(w: i32, h: i32, spacing: i32) -> Vec<((i32, i32), (i32, i32))> {
    let spacing = spacing.max(1);
    let mut out = Vec::new();
    // The line x − y = c, from the bottom-left to the top-right.
    let mut c = -h + spacing / 2;
    while c < w {
        // Points (c + y', h − y') for y' in the box.
        let lo = (-c).max(0);
        let hi = h.min(w - c);
        if lo < hi {
            out.push(((c + lo, h - lo), (c + hi, h - hi)));
        }
        c += spacing;
    }
    out
}

fn draw_edge<DB: DrawingBackend>(plot: &Plot<DB>, edge: &Edge, k: &Scale) -> DrawResult<DB> {
    let style = k.line(&edge.style);
    if edge.style.dashed {
        let (a, b) = (
            plot.map_coordinate(&edge.from),
            plot.map_coordinate(&edge.to),
        );
        let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
        let len = dx.hypot(dy);
        if len < 1.0 {
            return Ok(());
        }
        // Dashes centred on the edge, so that both its ends look alike.
        let (dash, gap) = (f64::from(k.px(14.0)), f64::from(k.px(9.0)));
        let count = ((len + gap) / (dash + gap)).floor().max(1.0);
        let start = 0.5 * (len - (count * (dash + gap) - gap)).max(0.0);
        for i in 0..count as i32 {
            let s = start + f64::from(i) * (dash + gap);
            let e = (s + dash).min(len);
            let at = |d: f64| ((dx * d / len).round() as i32, (dy * d / len).round() as i32);
            plot.draw(
                &(EmptyElement::at(edge.from) + PathElement::new(vec![at(s), at(e)], style)),
            )?;
        }
    } else {
        // With square ends half the width beyond each end: edges meeting
        // at a corner join without a notch.
        let half = k.px(f64::from(edge.style.width) / 2.0);
        plot.draw(&PathElement::new(vec![edge.from, edge.to], style))?;
        for p in [edge.from, edge.to] {
            plot.draw(
                &(EmptyElement::at(p)
                    + Rectangle::new([(-half, -half), (half, half)], rgb(edge.style.rgb).filled())),
            )?;
        }
    }
    Ok(())
}

/// The colour bar in its strip (`area`), over the rows `ys` of the map's
/// plotting area (in the strip's pixels).
fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    bar: &ColourBar,
    (top, bottom): (i32, i32),
    k: &Scale,
) -> DrawResult<DB> {
    let (lo, hi) = bar.range;
    if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
        return Ok(());
    }
    let x0 = k.px(18.0);
    let x1 = x0 + k.px(BAR_PX);
    let y_of = |v: f64| bottom - ((v - lo) / (hi - lo) * f64::from(bottom - top)).round() as i32;
    for &(a, b, c) in &bar.strips {
        let (ya, yb) = (y_of(a.max(lo)), y_of(b.min(hi)));
        area.draw(&Rectangle::new(
            [(x0, yb.min(ya)), (x1, ya.max(yb))],
            rgb(c).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        k.stroke(RGBColor(40, 40, 40), 1.5),
    ))?;
    let font = k.text(TICK_PX);
    let mut widest = 0;
    for &v in &bar.ticks.major {
        if v < lo - 1e-9 * (hi - lo) || v > hi + 1e-9 * (hi - lo) {
            continue;
        }
        let y = y_of(v);
        area.draw(&PathElement::new(
            vec![(x1, y), (x1 + k.px(6.0), y)],
            k.stroke(RGBColor(40, 40, 40), 1.5),
        ))?;
        let text = ticks::label(v, bar.ticks.step);
        let (tw, _) = area.estimate_text_size(&text, &font)?;
        widest = widest.max(tw as i32);
        area.draw(&Text::new(
            text,
            (x1 + k.px(10.0), y),
            font.pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    // The label, reading upwards, right of the tick labels.
    area.draw(&Text::new(
        bar.label.clone(),
        (x1 + k.px(22.0) + widest, (top + bottom) / 2),
        k.text(DESC_PX)
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    Ok(())
}

/// The legend's rows: (entry index, x offset) for each, and each row's width.
type LegendRows = Vec<(Vec<(usize, i32)>, i32)>;

const SWATCH_PX: f64 = 44.0;

fn legend_rows<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    k: &Scale,
) -> Result<LegendRows, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = k.text(LEGEND_PX);
    let (w, _) = root.dim_in_pixel();
    let available = w as i32 - 2 * k.px(40.0);
    let spacing = k.px(36.0);
    let mut rows: LegendRows = Vec::new();
    for (i, e) in entries.iter().enumerate() {
        let (tw, _) = root.estimate_text_size(&e.label, &font)?;
        let width = k.px(SWATCH_PX + 12.0) + tw as i32 + tw as i32 / 20;
        match rows.last_mut() {
            Some((items, row_w)) if *row_w + spacing + width <= available => {
                items.push((i, *row_w + spacing));
                *row_w += spacing + width;
            }
            _ => rows.push((vec![(i, 0)], width)),
        }
    }
    Ok(rows)
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    rows: &LegendRows,
    k: &Scale,
) -> DrawResult<DB> {
    let (w, _) = area.dim_in_pixel();
    let row_h = k.px(LEGEND_PX * 1.7);
    let font = k.text(LEGEND_PX);
    let sample = k.px(SWATCH_PX);
    for (r, (items, row_w)) in rows.iter().enumerate() {
        let y = k.px(4.0) + row_h * r as i32 + row_h / 2;
        let left = (w as i32 - row_w) / 2;
        for &(i, x) in items {
            let x = left + x;
            let entry = &entries[i];
            match entry.swatch {
                Swatch::Fill(fill) => {
                    let (a, b) = ((x, y - k.px(13.0)), (x + sample, y + k.px(13.0)));
                    match fill {
                        Fill::Colour(c) => area.draw(&Rectangle::new([a, b], rgb(c).filled()))?,
                        Fill::Hatched => {
                            area.draw(&Rectangle::new([a, b], rgb(HATCH_BACKGROUND).filled()))?;
                            let style = k.stroke(rgb(HATCH_LINE), 1.5);
                            for (p, q) in hatch_lines(b.0 - a.0, b.1 - a.1, k.px(HATCH_SPACING_PX))
                            {
                                area.draw(
                                    &(EmptyElement::at(a) + PathElement::new(vec![p, q], style)),
                                )?;
                            }
                        }
                    }
                    area.draw(&Rectangle::new([a, b], k.stroke(RGBColor(40, 40, 40), 1.0)))?;
                }
                Swatch::Line(style) => {
                    let line = k.line(&style);
                    if style.dashed {
                        let dash = k.px(14.0);
                        area.draw(&PathElement::new([(x, y), (x + dash, y)], line))?;
                        area.draw(&PathElement::new(
                            [(x + sample - dash, y), (x + sample, y)],
                            line,
                        ))?;
                    } else {
                        area.draw(&PathElement::new([(x, y), (x + sample, y)], line))?;
                    }
                }
            }
            area.draw(&Text::new(
                entry.label.clone(),
                (x + sample + k.px(12.0), y),
                font.pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_edges_lie_halfway_between_uneven_values_in_any_order() {
        let e = cell_edges(&[3.0, 0.0, 1.0]);
        assert_eq!(e, vec![(2.0, 4.0), (-0.5, 0.5), (0.5, 2.0)]);
        assert_eq!(cell_edges(&[2.0]), vec![(1.9, 2.1)]);
        assert_eq!(cell_edges(&[0.0]), vec![(-0.5, 0.5)]);
        let a = cell_axis("k", &[0.2, 0.6, 1.0], 12);
        assert_eq!(a.ticks.major, vec![0.2, 0.6, 1.0]);
        assert_eq!(ticks::label(1.0, a.ticks.step), "1.0");
        assert_eq!(
            ticks::label(0.25, cell_axis("k", &[0.25, 0.5], 12).ticks.step),
            "0.25"
        );
        assert!(a.range.0.abs() < 1e-12 && (a.range.1 - 1.2).abs() < 1e-12);
    }

    #[test]
    fn the_colour_maps_run_evenly_in_lightness() {
        // Diverging: lightest at 0, darker towards both ends; red below, blue above.
        let l = |t: f64| luminance(diverging(t));
        assert_eq!(diverging(0.0), (247, 247, 247));
        for i in 0..10 {
            let t = i as f64 / 10.0;
            assert!(l(t + 0.1) < l(t) && l(-t - 0.1) < l(-t), "{t}");
        }
        assert!(diverging(-0.5).0 > diverging(-0.5).2 && diverging(0.5).2 > diverging(0.5).0);
        assert_eq!((diverging(-3.0), diverging(3.0)), (RDBU[0], RDBU[10]));
        // Sequential: lighter all the way.
        for i in 0..20 {
            let t = i as f64 / 20.0;
            assert!(
                luminance(sequential(t + 0.05)) > luminance(sequential(t)),
                "{t}"
            );
        }
        assert_eq!(text_colour(Fill::Colour(RDBU[0])), (255, 255, 255));
        assert_eq!(text_colour(Fill::Colour(RDBU[5])), (0, 0, 0));
    }

    #[test]
    fn hatch_lines_stay_inside_their_box() {
        let lines = hatch_lines(50, 30, 10);
        assert!(lines.len() >= 6);
        for ((a, b), (c, d)) in lines {
            for (x, y) in [(a, b), (c, d)] {
                assert!((0..=50).contains(&x) && (0..=30).contains(&y));
            }
            assert_eq!(c - a, b - d, "45°");
        }
    }
}
