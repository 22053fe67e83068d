//! Figures of a user's own outputs, drawn with [`crate::plot`] from the
//! numbers the command wrote (never from a second computation):
//!
//! - [`run`]: a simulation run (`simulate --plot`, `safety --plot`): rotor
//!   speed, shaft angle, load factor, flapping at ψ = 0° and 180° and the
//!   teeter angle against time, with the limits, stops and contacts.
//! - [`torque_curve`]: the net torque against rotor speed with its
//!   equilibria (`torque-curve --plot`).
//! - [`sweep`]: the results of a 1-D or 2-D sweep against the swept keys
//!   (`sweep --plot`, `merge --plot`).
//! - [`envelope`]: the map of a 2-D envelope, the minimum rotor speed's
//!   margin and the verdicts over the grid (`envelope --plot`, beside the
//!   sweep figure).
//!
//! Each is saved as PNG and SVG ([`save_both`]), byte for byte the same for
//! the same input.

pub mod envelope;
pub mod run;
pub mod sweep;
pub mod torque_curve;

use std::path::{Path, PathBuf};

use crate::config::Resolved;
use crate::error::AppError;
use crate::files::{self, Outputs};
use crate::format::significant;
use crate::plot::{self, Axis, Guide, LineStyle, Marker, Panel, Series};

/// Most points of a series drawn with a marker at each (about 1400 px
/// wide: 30 px apart); a longer series is a plain line.
pub const MAX_MARKED_POINTS: usize = 40;

/// The colours of the figures (from the plot's Okabe–Ito palette).
pub(crate) mod colour {
    pub const BLUE: (u8, u8, u8) = (0, 114, 178);
    pub const VERMILLION: (u8, u8, u8) = (213, 94, 0);
    pub const GREEN: (u8, u8, u8) = (0, 158, 115);
    pub const PURPLE: (u8, u8, u8) = (204, 121, 167);
    pub const ORANGE: (u8, u8, u8) = (230, 159, 0);
    pub const SKY: (u8, u8, u8) = (86, 180, 233);
    pub const BLACK: (u8, u8, u8) = (0, 0, 0);
    pub const DARK: (u8, u8, u8) = (40, 40, 40);
    pub const GREY: (u8, u8, u8) = (120, 120, 120);
}

pub(crate) fn series(
    label: impl Into<String>,
    style: LineStyle,
    points: Vec<(f64, f64)>,
) -> Series {
    Series {
        label: label.into(),
        style,
        points,
    }
}

/// A solid line of `width` pixels.
pub(crate) fn line(rgb: (u8, u8, u8), width: u32) -> LineStyle {
    LineStyle {
        rgb,
        width,
        dashed: false,
        marker: None,
    }
}

/// A thin dashed line for a guide.
pub(crate) fn guide_line(rgb: (u8, u8, u8)) -> LineStyle {
    LineStyle {
        rgb,
        width: 2,
        dashed: true,
        marker: None,
    }
}

pub(crate) fn horizontal(y: f64, label: String, rgb: (u8, u8, u8)) -> Guide {
    Guide::Horizontal {
        y,
        label,
        style: guide_line(rgb),
    }
}

/// `style` with `marker` when the series is short enough for the marks to
/// stay apart.
pub(crate) fn marked(style: LineStyle, marker: Marker, points: usize) -> LineStyle {
    if points <= MAX_MARKED_POINTS {
        style.with_marker(marker)
    } else {
        style
    }
}

/// The finite y values of `series` and of the horizontal `guides`.
pub(crate) fn ys<'a>(series: &'a [Series], guides: &'a [Guide]) -> Vec<f64> {
    series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(guides.iter().filter_map(|g| match g {
            Guide::Horizontal { y, .. } => Some(*y),
            _ => None,
        }))
        .filter(|y| y.is_finite())
        .collect()
}

/// A panel whose y axis covers its series and horizontal guides (and 0
/// when `zero`).
pub(crate) fn fitted(label: &str, series: Vec<Series>, guides: Vec<Guide>, zero: bool) -> Panel {
    Panel {
        y: Axis::fit(label, ys(&series, &guides), zero),
        series,
        zero_line: true,
        guides,
    }
}

/// "prototype-30ft, 3 blades, R = 4.572 m" (for titles).
pub fn rotor_words(res: &Resolved) -> String {
    format!(
        "{}, {} blades, R = {} m",
        res.preset.as_deref().unwrap_or("custom rotor"),
        res.rotor.blades,
        significant(res.rotor.radius_m, 4)
    )
}

/// A configuration's name in a figure's title: its file name (the whole
/// path would crowd the title out).
pub fn source_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// The file names of a figure saved by [`save_both`]: `STEM.png`, `STEM.svg`.
pub fn file_names(stem: &str) -> [String; 2] {
    [format!("{stem}.png"), format!("{stem}.svg")]
}

/// Save `fig` as `dir/STEM.png` and `dir/STEM.svg` (each written whole);
/// returns their paths.
pub fn save_both(
    fig: &impl plot::Drawing,
    dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>, AppError> {
    files::ensure_dir(dir)?;
    file_names(stem)
        .iter()
        .map(|name| plot::render_staged(fig, dir, name)?.commit())
        .collect()
}

/// [`save_both`] as part of a set of outputs that only makes sense whole
/// (a simulation run's files, [`Outputs`]).
pub fn save_both_into(
    outputs: &mut Outputs,
    fig: &impl plot::Drawing,
    dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>, AppError> {
    file_names(stem)
        .iter()
        .map(|name| outputs.commit(plot::render_staged(fig, dir, name)?))
        .collect()
}
