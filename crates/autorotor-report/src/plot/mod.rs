//! Figures: one or more stacked panels of line charts that share an x axis,
//! with a common legend under the title, written as PNG or SVG.
//!
//! A [`Figure`] has a title, an x [`Axis`] and [`Panel`]s (each a y axis and
//! its [`Series`]); [`save`] renders it to `FILE.png` or `FILE.svg`. Series of
//! the same label in several panels (say cl and cd at one Reynolds number)
//! share one legend entry, so give them the same [`LineStyle`].
//!
//! Engineering-figure defaults: labelled axes, major and minor grid, ticks at
//! "nice" values ([`ticks`]), a typographic minus, line colours from the
//! colour-blind-safe Okabe–Ito palette ([`LineStyle::cycle`]). Text uses the
//! embedded DejaVu Sans ([`font`]), so rendering needs no system fonts.
//!
//! Output is deterministic: the same figure gives byte-identical files (the
//! PNG holds no time stamp, the SVG no ids). Files are written whole, to a
//! temporary name first.
//!
//! [`heat`] draws maps the same way ([`heat::HeatFigure`]: a filled cell per
//! point of a 2-D grid, lines along cell edges, a colour bar); [`save`] and
//! [`render_staged`] take either ([`Drawing`]).

pub mod font;
pub mod heat;
pub mod ticks;

use std::path::{Path, PathBuf};

use std::ops::Range;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::AppError;
pub use ticks::Ticks;

/// An axis: its label (with the unit) and range, and its ticks.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub label: String,
    pub range: (f64, f64),
    pub ticks: Ticks,
}

impl Axis {
    /// An axis with 1-2-5 ticks around `values` (padded; from 0 when
    /// `include_zero`).
    pub fn fit(
        label: impl Into<String>,
        values: impl IntoIterator<Item = f64>,
        include_zero: bool,
    ) -> Axis {
        let (range, ticks) = ticks::padded_range(values, include_zero, 8);
        Axis {
            label: label.into(),
            range,
            ticks,
        }
    }

    /// An axis over exactly [lo, hi] with 1-2-5 ticks (say time from 0 to the end).
    pub fn exact(label: impl Into<String>, lo: f64, hi: f64) -> Axis {
        Axis {
            label: label.into(),
            range: (lo, hi),
            ticks: Ticks::nice(lo, hi, 8),
        }
    }

    /// An angle axis over exactly [lo, hi] degrees (ticks from [`Ticks::degrees`]).
    pub fn degrees(label: impl Into<String>, lo_deg: f64, hi_deg: f64) -> Axis {
        Axis {
            label: label.into(),
            range: (lo_deg, hi_deg),
            ticks: Ticks::degrees(lo_deg, hi_deg),
        }
    }
}

/// How a line is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStyle {
    pub rgb: (u8, u8, u8),
    /// Stroke width in pixels (of the PNG; the SVG uses the same units);
    /// 0 draws no line (markers only).
    pub width: u32,
    pub dashed: bool,
    /// A marker at every data point.
    pub marker: Option<Marker>,
}

/// The shape of a point marker (filled, in the line's colour).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Square,
    Diamond,
    Triangle,
}

/// Okabe & Ito's colour-blind-safe palette (without its yellow, too pale on white).
const PALETTE: [(u8, u8, u8); 7] = [
    (0, 114, 178),   // blue
    (213, 94, 0),    // vermillion
    (0, 158, 115),   // bluish green
    (204, 121, 167), // reddish purple
    (230, 159, 0),   // orange
    (86, 180, 233),  // sky blue
    (0, 0, 0),       // black
];

impl LineStyle {
    /// The i-th style of the cycle: the palette's colours, solid, then dashed.
    pub fn cycle(i: usize) -> LineStyle {
        LineStyle {
            rgb: PALETTE[i % PALETTE.len()],
            width: 3,
            dashed: (i / PALETTE.len()) % 2 == 1,
            marker: None,
        }
    }

    /// Markers only, no line.
    pub fn points(rgb: (u8, u8, u8), marker: Marker) -> LineStyle {
        LineStyle {
            rgb,
            width: 0,
            dashed: false,
            marker: Some(marker),
        }
    }

    /// The same style with a marker at every point.
    pub fn with_marker(self, marker: Marker) -> LineStyle {
        LineStyle {
            marker: Some(marker),
            ..self
        }
    }

    /// The same style, dashed.
    pub fn dashed(self) -> LineStyle {
        LineStyle {
            dashed: true,
            ..self
        }
    }
}

/// A reference drawn behind a panel's series, with its label inside the
/// plotting area (not in the legend).
#[derive(Clone, Debug, PartialEq)]
pub enum Guide {
    /// A vertical line at `x`, labelled beside its top end.
    Vertical {
        x: f64,
        label: String,
        style: LineStyle,
    },
    /// A horizontal line at `y`, labelled above its left end.
    Horizontal {
        y: f64,
        label: String,
        style: LineStyle,
    },
    /// The interval `x0..x1` shaded over the panel's height (light, see
    /// [`BAND_OPACITY`]), labelled at its top.
    Band {
        x0: f64,
        x1: f64,
        label: String,
        rgb: (u8, u8, u8),
    },
}

/// Opacity of a [`Guide::Band`]'s fill.
pub const BAND_OPACITY: f64 = 0.15;

/// One line: `points` (x, y) in order; a non-finite y breaks the line.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Its legend entry; empty: none (a panel's only line, which its axis
    /// label names).
    pub label: String,
    pub style: LineStyle,
    pub points: Vec<(f64, f64)>,
}

/// One chart: a y axis and the series drawn against the figure's x axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub y: Axis,
    pub series: Vec<Series>,
    /// Draw a thin dark line at y = 0 (when inside the range).
    pub zero_line: bool,
    /// Reference lines and bands, drawn under the series.
    pub guides: Vec<Guide>,
}

/// A figure of stacked panels sharing the x axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    pub title: String,
    /// The shared x axis (its label is written under the lowest panel).
    pub x: Axis,
    pub panels: Vec<Panel>,
    /// A heading over the legend entries (e.g. "Reynolds number").
    pub legend_title: Option<String>,
    /// Width and height in pixels [default: 1400 × (130 + 420 per panel)].
    pub size_px: Option<(u32, u32)>,
}

/// The file types [`save`] writes, from the file's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Png,
    Svg,
}

impl ImageFormat {
    /// `.png` or `.svg` (any case); None otherwise.
    pub fn from_path(path: &Path) -> Option<ImageFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "png" => Some(ImageFormat::Png),
            "svg" => Some(ImageFormat::Svg),
            _ => None,
        }
    }
}

/// Text sizes and layout constants, in pixels of the final image.
const TITLE_PX: f64 = 34.0;
const DESC_PX: f64 = 27.0;
const TICK_PX: f64 = 23.0;
const LEGEND_PX: f64 = 24.0;
const TITLE_AREA_PX: f64 = 70.0;
const SAMPLE_LINE_PX: f64 = 44.0;
/// PNGs are drawn this many times larger and averaged down, for smooth
/// (anti-aliased) lines and text.
const SUPERSAMPLE: u32 = 2;

/// What [`save`] and [`render_staged`] draw: a [`Figure`] of stacked line
/// charts, or a [`heat::HeatFigure`] of maps.
pub trait Drawing {
    /// Width and height, pixels.
    fn size_px(&self) -> (u32, u32);
    /// Draw onto `root` at `scale` (1 for SVG, `SUPERSAMPLE` for PNG).
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        scale: f64,
    ) -> Result<(), String>;
}

impl Drawing for Figure {
    fn size_px(&self) -> (u32, u32) {
        self.size_px
            .unwrap_or((1400, 130 + 420 * self.panels.len().max(1) as u32))
    }

    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        scale: f64,
    ) -> Result<(), String> {
        draw(root, self, scale)
    }
}

/// Render `fig` into `path` (`.png` or `.svg`, from the extension), replacing
/// the file whole. Errors name the file.
pub fn save(fig: &impl Drawing, path: &Path) -> Result<PathBuf, AppError> {
    if ImageFormat::from_path(path).is_none() {
        return Err(not_an_image(path));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    crate::files::ensure_dir(&dir)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "figure".to_string());
    render_staged(fig, &dir, &name)?.commit()
}

fn not_an_image(path: &Path) -> AppError {
    AppError::Usage(format!(
        "{}: a figure is written as PNG or SVG; name the file *.png or *.svg",
        path.display()
    ))
}

/// Render `fig` into a temporary beside `dir/name` (`.png` or `.svg`, from
/// the extension of `name`), not yet renamed onto its name: the caller
/// commits it, alone ([`Staged::commit`](crate::files::Staged::commit)) or
/// as part of a set of outputs ([`Outputs`](crate::files::Outputs)). `dir`
/// must exist. Errors name the file.
pub fn render_staged(
    fig: &impl Drawing,
    dir: &Path,
    name: &str,
) -> Result<crate::files::Staged, AppError> {
    let path = dir.join(name);
    let format = ImageFormat::from_path(&path).ok_or_else(|| not_an_image(&path))?;
    font::ensure_registered().map_err(AppError::Usage)?;
    let (w, h) = fig.size_px();
    let fail = |what: String| {
        AppError::io(
            format!("cannot draw {}", path.display()),
            std::io::Error::other(what),
        )
    };
    match format {
        ImageFormat::Svg => {
            let mut text = String::new();
            {
                let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
                fig.draw_on(&root, 1.0).map_err(fail)?;
                root.present().map_err(|e| fail(e.to_string()))?;
            }
            text.push('\n');
            let staged = crate::files::Staged::new(dir, name, "")?;
            {
                use std::io::Write as _;
                staged
                    .create()?
                    .write_all(text.as_bytes())
                    .map_err(|e| AppError::io(format!("cannot write {}", path.display()), e))?;
            }
            Ok(staged)
        }
        ImageFormat::Png => {
            let s = SUPERSAMPLE;
            let mut big = vec![0u8; (w * s) as usize * (h * s) as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut big, (w * s, h * s)).into_drawing_area();
                fig.draw_on(&root, f64::from(s)).map_err(fail)?;
                root.present().map_err(|e| fail(e.to_string()))?;
            }
            let small = downsample(&big, (w, h), s);
            // The encoder picks the format from the extension: keep `.png` last.
            let staged = crate::files::Staged::new(dir, name, ".png")?;
            // Made new here (never a link planted at the name); the encoder
            // then writes into it.
            drop(staged.create()?);
            {
                let mut backend = BitMapBackend::new(staged.tmp_path(), (w, h));
                backend
                    .blit_bitmap((0, 0), (w, h), &small)
                    .and_then(|()| backend.present())
                    .map_err(|e| fail(e.to_string()))?;
            }
            Ok(staged)
        }
    }
}

/// Average each `s` × `s` block of an RGB image of (w·s) × (h·s) pixels.
fn downsample(big: &[u8], (w, h): (u32, u32), s: u32) -> Vec<u8> {
    let (w, h, s) = (w as usize, h as usize, s as usize);
    let row = w * s * 3;
    let mut out = vec![0u8; w * h * 3];
    let n = (s * s) as u32;
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let mut sum = 0u32;
                for dy in 0..s {
                    let base = (y * s + dy) * row + x * s * 3 + c;
                    for dx in 0..s {
                        sum += u32::from(big[base + dx * 3]);
                    }
                }
                out[(y * w + x) * 3 + c] = ((sum + n / 2) / n) as u8;
            }
        }
    }
    out
}

/// A linear f64 coordinate with our own ticks and tick labels (plotters' key-point
/// combinator cannot be formatted for f64).
#[derive(Clone)]
struct TickedAxis {
    lo: f64,
    hi: f64,
    ticks: Ticks,
}

impl TickedAxis {
    fn new(axis: &Axis) -> TickedAxis {
        TickedAxis {
            lo: axis.range.0,
            hi: axis.range.1,
            ticks: axis.ticks.clone(),
        }
    }
}

impl Ranged for TickedAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let span = self.hi - self.lo;
        if span.is_nan() || span <= 0.0 {
            return (limit.0 + limit.1) / 2;
        }
        let t = ((v - self.lo) / span).clamp(-10.0, 10.0);
        let pixels = f64::from(limit.1 - limit.0) * t;
        limit.0
            + if pixels >= 0.0 {
                (pixels + 1e-3).floor() as i32
            } else {
                (pixels - 1e-3).ceil() as i32
            }
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.ticks.minor.clone()
        } else {
            self.ticks.major.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for TickedAxis {
    fn format_ext(&self, value: &f64) -> String {
        ticks::label(*value, self.ticks.step)
    }
}

/// Pixel sizes at one drawing scale (1 for SVG, [`SUPERSAMPLE`] for PNG).
struct Scale(f64);

impl Scale {
    fn px(&self, v: f64) -> i32 {
        (v * self.0).round() as i32
    }

    fn upx(&self, v: f64) -> u32 {
        (v * self.0).round().max(0.0) as u32
    }

    fn text(&self, px: f64) -> TextStyle<'static> {
        (font::FAMILY, px * self.0).into_font().color(&BLACK)
    }

    fn line(&self, style: &LineStyle) -> ShapeStyle {
        let (r, g, b) = style.rgb;
        RGBColor(r, g, b).stroke_width(self.upx(f64::from(style.width)))
    }

    fn stroke(&self, rgb: RGBColor, width: f64) -> ShapeStyle {
        rgb.stroke_width(self.upx(width).max(1))
    }
}

/// The legend entries: each distinct label once, with its first style (none
/// for an empty label).
fn legend_entries(fig: &Figure) -> Vec<(&str, LineStyle)> {
    let mut entries: Vec<(&str, LineStyle)> = Vec::new();
    for s in fig.panels.iter().flat_map(|p| &p.series) {
        if !s.label.is_empty() && !entries.iter().any(|(l, _)| *l == s.label) {
            entries.push((&s.label, s.style));
        }
    }
    entries
}

/// The runs of consecutive finite points (a non-finite y breaks the line).
fn segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut run = Vec::new();
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            run.push((x, y));
        } else if !run.is_empty() {
            out.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        out.push(run);
    }
    out
}

/// The title across the top of `root`; returns the area under it.
fn draw_title<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    k: &Scale,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = root.dim_in_pixel();
    let title_h = k.upx(TITLE_AREA_PX);
    let (top, body) = root.split_vertically(title_h);
    // A title wider than the figure is set smaller until it fits.
    let mut title_px = TITLE_PX;
    let room = w.saturating_sub(k.upx(40.0));
    while title_px > TICK_PX {
        let (tw, _) = root.estimate_text_size(title, &k.text(title_px))?;
        if tw + tw / 20 <= room {
            break;
        }
        title_px -= 1.0;
    }
    top.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, (title_h / 2) as i32 + k.px(6.0)),
        k.text(title_px).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(body)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    scale: f64,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let k = Scale(scale);
    root.fill(&WHITE).map_err(e)?;
    let body = draw_title(root, &fig.title, &k).map_err(e)?;

    // The legend: a strip under the title, its entries flowing across the
    // figure's width (no column of white beside the panels).
    let entries = legend_entries(fig);
    let layout = legend_layout(root, fig, &entries, &k).map_err(e)?;
    let (legend, plots) = body.split_vertically(layout.height);
    let n = fig.panels.len();
    let areas = plots.split_evenly((n.max(1), 1));
    let (x0, x1) = fig.x.range;
    for (i, (area, panel)) in areas.iter().zip(&fig.panels).enumerate() {
        let last = i + 1 == n;
        let (y0, y1) = panel.y.range;
        let mut chart = ChartBuilder::on(area)
            .margin_top(k.px(12.0))
            .margin_left(k.px(8.0))
            .margin_right(k.px(36.0))
            .margin_bottom(k.px(if last { 10.0 } else { 4.0 }))
            .x_label_area_size(k.px(if last { 80.0 } else { 44.0 }))
            .y_label_area_size(k.px(110.0))
            .build_cartesian_2d(TickedAxis::new(&fig.x), TickedAxis::new(&panel.y))
            .map_err(e)?;
        let mut mesh = chart.configure_mesh();
        mesh.bold_line_style(k.stroke(RGBColor(185, 185, 185), 1.0))
            .light_line_style(k.stroke(RGBColor(232, 232, 232), 1.0))
            .axis_style(k.stroke(RGBColor(40, 40, 40), 1.5))
            .set_all_tick_mark_size(k.px(6.0))
            .x_label_style(k.text(TICK_PX))
            .y_label_style(k.text(TICK_PX))
            .axis_desc_style(k.text(DESC_PX))
            .y_desc(panel.y.label.as_str());
        if last {
            mesh.x_desc(fig.x.label.as_str());
        }
        mesh.draw().map_err(e)?;
        for g in &panel.guides {
            if let Guide::Band {
                x0: a, x1: b, rgb, ..
            } = g
            {
                let (a, b) = (a.max(x0), b.min(x1));
                if a < b {
                    let fill = RGBColor(rgb.0, rgb.1, rgb.2).mix(BAND_OPACITY).filled();
                    chart
                        .draw_series(std::iter::once(Rectangle::new([(a, y0), (b, y1)], fill)))
                        .map_err(e)?;
                }
            }
        }
        if panel.zero_line && y0 < 0.0 && 0.0 < y1 {
            chart
                .draw_series(LineSeries::new(
                    [(x0, 0.0), (x1, 0.0)],
                    k.stroke(RGBColor(70, 70, 70), 1.0),
                ))
                .map_err(e)?;
        }
        // A frame around the plotting area (the mesh draws the left and bottom axes).
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, y0), (x1, y1)],
                k.stroke(RGBColor(40, 40, 40), 1.5),
            )))
            .map_err(e)?;
        for g in &panel.guides {
            match g {
                Guide::Vertical { x, style, .. } if (x0..=x1).contains(x) => {
                    draw_line(&mut chart, vec![(*x, y0), (*x, y1)], style, &k).map_err(e)?;
                }
                Guide::Horizontal { y, style, .. } if (y0..=y1).contains(y) => {
                    draw_line(&mut chart, vec![(x0, *y), (x1, *y)], style, &k).map_err(e)?;
                }
                _ => {}
            }
        }
        for s in &panel.series {
            for run in segments(&s.points) {
                draw_line(&mut chart, run, &s.style, &k).map_err(e)?;
            }
        }
        // Labels at the top of the panel (vertical lines, bands) stack downwards.
        let mut row = 0;
        let mut taken = Vec::new();
        // Horizontal lines' labels first: they have three places to go, a
        // vertical line's label then finds a row clear of them.
        let horizontal_first = panel
            .guides
            .iter()
            .filter(|g| matches!(g, Guide::Horizontal { .. }))
            .chain(
                panel
                    .guides
                    .iter()
                    .filter(|g| !matches!(g, Guide::Horizontal { .. })),
            );
        for g in horizontal_first {
            let at_top = !matches!(g, Guide::Horizontal { .. });
            let drawn = draw_guide_label(
                chart.plotting_area(),
                g,
                (fig.x.range, panel.y.range),
                if at_top { row } else { 0 },
                &panel.series,
                &mut taken,
                &k,
            )
            .map_err(e)?;
            if drawn && at_top {
                row += 1;
            }
        }
    }

    draw_legend(&legend, fig, &entries, &layout, &k).map_err(e)?;
    Ok(())
}

/// Where the legend's items go: rows of (item, x offset, width), the
/// optional heading first, each row centred; and the strip's height.
struct LegendLayout {
    rows: Vec<Vec<(LegendItem, i32)>>,
    row_widths: Vec<i32>,
    height: u32,
}

#[derive(Clone, Copy)]
enum LegendItem {
    Heading,
    Entry(usize),
}

fn legend_layout<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    entries: &[(&str, LineStyle)],
    k: &Scale,
) -> Result<LegendLayout, DrawingAreaErrorKind<DB::ErrorType>> {
    if entries.is_empty() {
        return Ok(LegendLayout {
            rows: Vec::new(),
            row_widths: Vec::new(),
            height: 0,
        });
    }
    let font = k.text(LEGEND_PX);
    // The estimate runs a few per cent short of the rendered glyphs.
    let text_w = |t: &str| -> Result<i32, DrawingAreaErrorKind<DB::ErrorType>> {
        let (w, _) = root.estimate_text_size(t, &font)?;
        Ok((w + w / 20) as i32 + k.px(4.0))
    };
    let mut items = Vec::new();
    if let Some(title) = &fig.legend_title {
        items.push((LegendItem::Heading, text_w(&format!("{title}:"))?));
    }
    for (i, (label, _)) in entries.iter().enumerate() {
        items.push((
            LegendItem::Entry(i),
            k.px(SAMPLE_LINE_PX + 12.0) + text_w(label)?,
        ));
    }
    let (w, _) = root.dim_in_pixel();
    let available = w as i32 - 2 * k.px(40.0);
    let spacing = k.px(40.0);
    let mut rows: Vec<Vec<(LegendItem, i32)>> = vec![Vec::new()];
    let mut row_widths = vec![0];
    for (item, width) in items {
        let last = rows.len() - 1;
        let x = row_widths[last] + if rows[last].is_empty() { 0 } else { spacing };
        if !rows[last].is_empty() && x + width > available {
            rows.push(vec![(item, 0)]);
            row_widths.push(width);
        } else {
            rows[last].push((item, x));
            row_widths[last] = x + width;
        }
    }
    let height = k.upx(LEGEND_PX * 1.55) * rows.len() as u32 + k.upx(16.0);
    Ok(LegendLayout {
        rows,
        row_widths,
        height,
    })
}

/// Guide labels' text size, pixels.
const GUIDE_LABEL_PX: f64 = 21.0;
/// Marker half-size, pixels.
const MARKER_PX: f64 = 7.0;

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<TickedAxis, TickedAxis>>;

/// One run of points as a line (solid or dashed; none for width 0) and its markers.
fn draw_line<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    run: Vec<(f64, f64)>,
    style: &LineStyle,
    k: &Scale,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if style.width > 0 && run.len() > 1 {
        if style.dashed {
            chart.draw_series(DashedLineSeries::new(
                run.iter().copied(),
                k.px(14.0),
                k.px(8.0),
                k.line(style),
            ))?;
        } else {
            chart.draw_series(LineSeries::new(run.iter().copied(), k.line(style)))?;
        }
    }
    if let Some(marker) = style.marker {
        for p in run {
            draw_marker(chart.plotting_area(), p, marker, style.rgb, k)?;
        }
    }
    Ok(())
}

/// A filled marker centred at `at` (in the area's coordinates).
fn draw_marker<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    at: CT::From,
    marker: Marker,
    (r, g, b): (u8, u8, u8),
    k: &Scale,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let fill = RGBColor(r, g, b).filled();
    let h = k.px(MARKER_PX);
    let base = EmptyElement::at(at);
    match marker {
        Marker::Circle => area.draw(&(base + Circle::new((0, 0), h, fill))),
        Marker::Square => {
            let s = k.px(MARKER_PX * 0.85);
            area.draw(&(base + Rectangle::new([(-s, -s), (s, s)], fill)))
        }
        Marker::Diamond => {
            let d = k.px(MARKER_PX * 1.25);
            area.draw(&(base + Polygon::new(vec![(0, -d), (d, 0), (0, d), (-d, 0)], fill)))
        }
        Marker::Triangle => {
            let t = k.px(MARKER_PX * 1.2);
            area.draw(&(base + Polygon::new(vec![(0, -t), (t, t * 3 / 4), (-t, t * 3 / 4)], fill)))
        }
    }
}

/// A guide's label inside the plotting area (`ranges`: the x and y ranges);
/// a vertical line's or a band's goes `row` lines below the top. Of the
/// places beside its line (left, middle or right end of a horizontal line;
/// either side of a vertical one) it takes the one that covers the fewest
/// points of the panel's `series`. Returns whether it was drawn (it is not
/// when the guide lies outside the ranges).
fn draw_guide_label<DB: DrawingBackend>(
    area: &DrawingArea<DB, Cartesian2d<TickedAxis, TickedAxis>>,
    guide: &Guide,
    ((x0, x1), (y0, y1)): ((f64, f64), (f64, f64)),
    row: i32,
    series: &[Series],
    taken: &mut Vec<[i32; 4]>,
    k: &Scale,
) -> Result<bool, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = |rgb: (u8, u8, u8)| {
        (font::FAMILY, GUIDE_LABEL_PX * k.0)
            .into_font()
            .color(&RGBColor(rgb.0, rgb.1, rgb.2))
    };
    let (label, rgb) = match guide {
        Guide::Vertical { x, label, style } if (x0..=x1).contains(x) => (label, style.rgb),
        Guide::Horizontal { y, label, style } if (y0..=y1).contains(y) => (label, style.rgb),
        Guide::Band {
            x0: a,
            x1: b,
            label,
            ..
        } if a.max(x0) < b.min(x1) => (label, (40, 40, 40)),
        _ => return Ok(false),
    };
    if label.is_empty() {
        return Ok(false);
    }
    let style = font(rgb);
    let (w, h) = area.estimate_text_size(label, &style)?;
    let (w, h) = (w as i32, h as i32);
    let pad = k.px(7.0);
    let px = |x: f64, y: f64| area.map_coordinate(&(x, y));
    let (left, top) = px(x0, y1);
    let (right, bottom) = px(x1, y0);
    // Candidate top-left corners of the label box, in pixels.
    let candidates: Vec<(i32, i32)> = match guide {
        Guide::Horizontal { y, .. } => {
            let (_, line) = px(x0, *y);
            // Above the line, or below it near the top of the panel.
            let ty = if line - pad / 2 - h < top {
                line + pad / 2
            } else {
                line - pad / 2 - h
            };
            vec![
                (left + pad, ty),
                ((left + right - w) / 2, ty),
                (right - pad - w, ty),
            ]
        }
        Guide::Vertical { x, .. } | Guide::Band { x0: x, .. } => {
            let (lx, _) = px(x.max(x0), y1);
            // Either side of the line, in its row or the rows below.
            (row..row + 4)
                .flat_map(|r| {
                    let ty = top + pad + r * k.px(GUIDE_LABEL_PX * 1.3);
                    [(lx + pad, ty), (lx - pad - w, ty)]
                })
                .collect()
        }
    };
    // Inside the plotting area, and over as few data points as possible.
    let inside = |&(cx, _): &(i32, i32)| cx >= left && cx + w <= right;
    let covered = |&(cx, cy): &(i32, i32)| {
        let m = k.px(4.0);
        series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|&(x, y)| px(x, y))
            .filter(|&(sx, sy)| {
                sx >= cx - m && sx <= cx + w + m && sy >= cy - m && sy <= cy + h + m
            })
            .count()
    };
    // Another label over it weighs more than any number of points.
    let clash = |&(cx, cy): &(i32, i32)| {
        taken
            .iter()
            .filter(|[a, b, c, d]| cx < *c && cx + w > *a && cy < *d && cy + h > *b)
            .count()
    };
    let best = candidates
        .iter()
        .filter(|c| inside(c))
        .min_by_key(|c| (clash(c), covered(c)))
        .or(candidates.first())
        .copied()
        .unwrap_or((left + pad, top + pad));
    let (x, y) = (
        best.0.clamp(left, (right - w).max(left)),
        best.1.clamp(top, (bottom - h).max(top)),
    );
    // On a light backing, so that the label reads over grid lines and curves.
    let m = k.px(2.0);
    taken.push([x - m, y - m, x + w + m, y + h + m]);
    // Drawn relative to the panel's top-left corner (x0, y1).
    let (dx, dy) = (x - left, y - top);
    let backing = Rectangle::new(
        [(dx - m, dy - m), (dx + w + m, dy + h + m)],
        WHITE.mix(0.75).filled(),
    );
    area.draw(
        &(EmptyElement::at((x0, y1))
            + backing
            + Text::new(
                label.clone(),
                (dx, dy),
                style.pos(Pos::new(HPos::Left, VPos::Top)),
            )),
    )?;
    Ok(true)
}

/// The legend strip: each row of entries centred across the figure.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure,
    entries: &[(&str, LineStyle)],
    layout: &LegendLayout,
    k: &Scale,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let row = k.px(LEGEND_PX * 1.55);
    let sample = k.px(SAMPLE_LINE_PX);
    let gap = k.px(12.0);
    let (w, _) = area.dim_in_pixel();
    let font = k.text(LEGEND_PX);
    for (r, (items, row_w)) in layout.rows.iter().zip(&layout.row_widths).enumerate() {
        let y = k.px(4.0) + row * r as i32 + row / 2;
        let left = (w as i32 - row_w) / 2;
        for &(item, x) in items {
            let x = left + x;
            match item {
                LegendItem::Heading => {
                    let title = fig.legend_title.as_deref().unwrap_or_default();
                    area.draw(&Text::new(
                        format!("{title}:"),
                        (x, y),
                        font.pos(Pos::new(HPos::Left, VPos::Center)),
                    ))?;
                }
                LegendItem::Entry(i) => {
                    let (label, style) = entries[i];
                    let (x_a, x_b) = (x, x + sample);
                    let line = k.line(&style);
                    if style.width > 0 && style.dashed {
                        let dash = k.px(16.0);
                        area.draw(&PathElement::new([(x_a, y), (x_a + dash, y)], line))?;
                        area.draw(&PathElement::new([(x_b - dash, y), (x_b, y)], line))?;
                    } else if style.width > 0 {
                        area.draw(&PathElement::new([(x_a, y), (x_b, y)], line))?;
                    }
                    if let Some(marker) = style.marker {
                        draw_marker(area, ((x_a + x_b) / 2, y), marker, style.rgb, k)?;
                    }
                    area.draw(&Text::new(
                        label.to_string(),
                        (x_b + gap, y),
                        font.pos(Pos::new(HPos::Left, VPos::Center)),
                    ))?;
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figure() -> Figure {
        let points = |k: f64| -> Vec<(f64, f64)> {
            (0..=72)
                .map(|i| {
                    let x = -180.0 + 5.0 * i as f64;
                    (x, k * x.to_radians().sin())
                })
                .collect()
        };
        let series = |k: f64, i: usize| Series {
            label: format!("k = {k}"),
            style: LineStyle::cycle(i),
            points: points(k),
        };
        Figure {
            title: "test figure".into(),
            x: Axis::degrees("x [deg]", -180.0, 180.0),
            panels: vec![Panel {
                y: Axis::fit("y", [-2.0, 2.0], false),
                series: vec![
                    series(1.0, 0),
                    series(2.0, 8),
                    Series {
                        label: "points".into(),
                        style: LineStyle::points((0, 0, 0), Marker::Square),
                        points: vec![(-90.0, -1.5), (0.0, 0.5), (90.0, 1.5)],
                    },
                    Series {
                        label: "line + markers".into(),
                        style: LineStyle::cycle(2).with_marker(Marker::Diamond).dashed(),
                        points: vec![(-150.0, 1.0), (-120.0, 1.2), (150.0, -1.0)],
                    },
                ],
                zero_line: true,
                guides: vec![
                    Guide::Band {
                        x0: -200.0,
                        x1: -100.0,
                        label: "band".into(),
                        rgb: (120, 120, 120),
                    },
                    Guide::Vertical {
                        x: 45.0,
                        label: "vertical".into(),
                        style: LineStyle::cycle(1).dashed(),
                    },
                    Guide::Horizontal {
                        y: -1.0,
                        label: "horizontal".into(),
                        style: LineStyle::cycle(3),
                    },
                    // Outside the range: not drawn.
                    Guide::Vertical {
                        x: 500.0,
                        label: "outside".into(),
                        style: LineStyle::cycle(4),
                    },
                ],
            }],
            legend_title: Some("legend".into()),
            size_px: Some((600, 400)),
        }
    }

    #[test]
    fn png_and_svg_are_deterministic() {
        let dir = tempfile::TempDir::new().unwrap();
        for name in ["a.png", "b.png", "a.svg", "b.svg"] {
            save(&figure(), &dir.path().join(name)).unwrap();
        }
        let read = |n: &str| std::fs::read(dir.path().join(n)).unwrap();
        assert!(read("a.png").starts_with(b"\x89PNG\r\n\x1a\n"));
        assert_eq!(read("a.png"), read("b.png"));
        assert_eq!(read("a.svg"), read("b.svg"));
        let svg = String::from_utf8(read("a.svg")).unwrap();
        assert!(svg.contains("test figure") && svg.contains("k = 2"));
        // Guide labels are drawn inside the panel; one outside the range is not.
        for label in ["band", "vertical", "horizontal", "points", "line + markers"] {
            assert!(svg.contains(label), "{label}");
        }
        assert!(!svg.contains("outside"));
        // Markers: the square's rectangles and the diamond's polygons.
        assert!(svg.contains("<polygon"), "no marker polygons");
        // No temporary files are left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 4);
        let err = save(&figure(), &dir.path().join("c.jpg")).unwrap_err();
        assert!(err.to_string().contains("PNG or SVG"), "{err}");
    }

    #[test]
    fn breaks_lines_at_gaps() {
        let runs = segments(&[(0.0, 1.0), (1.0, f64::NAN), (2.0, 2.0), (3.0, 3.0)]);
        assert_eq!(runs, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
    }
}
