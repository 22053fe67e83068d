//! Reading a section for the `airfoil` commands: a shipped name or a file in
//! one of the supported formats, with the command-line options that complete
//! it (`--re` for a file without a Reynolds number, `--mach` for a C81 column,
//! `--mirror` for a symmetric 0°…180° table), and the choice of Reynolds
//! numbers within it.

use std::path::Path;

pub use autorotor_core::airfoil::io::Format;
use autorotor_core::airfoil::{
    extend::covers_360, io, shipped, AirfoilError, AirfoilTable, PolarAtRe, Surface,
};
use miette::NamedSource;

use super::{fmt_re, InputArgs};
use crate::error::{AppError, ConfigError};

/// A section as read, with what is known about where it came from.
pub struct Loaded {
    /// Short name: the shipped name or the file's stem.
    pub name: String,
    /// A human title (e.g. "NACA 0015"), for summaries and plot titles.
    pub title: String,
    /// Where the data came from: "shipped with autorotor (compiled in)" or the
    /// file and its format.
    pub origin: String,
    /// For file headers: "the shipped section NAME" or the file's name and format
    /// (no folders, so that the output does not depend on where the input lies).
    pub source_label: String,
    /// The first lines of the file's header (comments, title, XFOIL settings).
    pub provenance: Vec<String>,
    /// Other facts worth a line in a summary (Mach column, Ncrit, …).
    pub notes: Vec<String>,
    /// The polars, ascending in Re (mirrored onto −180°…0° with `--mirror`).
    pub polars: Vec<PolarAtRe>,
    /// The Mach number of the data (C81 column, XFOIL header), when known.
    pub mach: Option<f64>,
    /// Whether `--re` was used as the Reynolds number of a file that has none
    /// (then it selects nothing).
    pub re_labelled: bool,
    /// The polars as a 360° table, or why they are not one.
    pub table: Result<AirfoilTable, AirfoilError>,
}

/// What a reader found, before the table is built.
struct Parsed {
    name: String,
    title: String,
    origin: String,
    source_label: String,
    provenance: Vec<String>,
    notes: Vec<String>,
    polars: Vec<PolarAtRe>,
    mach: Option<f64>,
    re_labelled: bool,
}

/// A bad-input error (exit code 2) without a location.
pub fn input_error(message: impl Into<String>, help: impl Into<String>) -> AppError {
    AppError::Config(Box::new(ConfigError {
        message: message.into(),
        label: String::new(),
        span: None,
        source: None,
        help: Some(help.into()),
    }))
}

/// An airfoil-data error: a parse error points at its line of `text`.
fn airfoil_error(e: AirfoilError, source: &str, text: &str, format: Format) -> AppError {
    match &e {
        AirfoilError::Parse { line, message, .. } => {
            let span = crate::source::line_span(text, *line);
            AppError::Config(Box::new(ConfigError {
                message: e.to_string(),
                label: message.clone(),
                span: Some(span),
                source: Some(Box::new(NamedSource::new(source, text.to_string()))),
                help: Some(format.help().to_string()),
            }))
        }
        _ => input_error(e.to_string(), format.help()),
    }
}

/// The shipped names, for messages.
pub fn shipped_names() -> String {
    shipped::names().join(", ")
}

/// Read INPUT with its options. `re` is the command's `--re` list: for a
/// file that carries no Reynolds number (a CSV without a `re` column, a C81
/// table) it must be one value, the Re of the polar; otherwise it is left to
/// [`Loaded::select`].
pub fn load(args: &InputArgs, re: &[f64]) -> Result<Loaded, AppError> {
    let path = Path::new(&args.input);
    // A file of that name wins; a shipped name otherwise (even if a folder has it).
    // `name` or `name:rough` / `name:smooth` (the surface state; smooth by default).
    let shipped_name = shipped::parse_spec(&args.input).filter(|_| !path.is_file());
    let mut p = if !path.exists() || shipped_name.is_some() {
        let Some((name, surface)) = shipped_name else {
            return Err(input_error(
                format!(
                    "{}: no such file, and not a shipped section ({})",
                    args.input,
                    shipped_names()
                ),
                "give a shipped section's name (NAME or NAME:rough for the rough surface) or \
                 the path of an airfoil file (csv, c81, xfoil or aerodyn)",
            ));
        };
        load_shipped(args, name, surface)?
    } else {
        load_file(args, path, re)?
    };
    p.polars.sort_by(|a, b| a.reynolds.total_cmp(&b.reynolds));
    if let Some(pair) = p.polars.windows(2).find(|w| w[0].reynolds == w[1].reynolds) {
        return Err(input_error(
            format!(
                "{}: two polars have Re = {}",
                args.input,
                fmt_re(pair[0].reynolds)
            ),
            "each polar needs its own Reynolds number",
        ));
    }
    let table = if args.mirror {
        let table = AirfoilTable::new(&p.name, p.polars.clone(), true).map_err(|e| {
            input_error(
                format!("--mirror: {e}"),
                "--mirror completes a symmetric section's 0°…180° table; for attached-flow \
                 data on 0°…α_max use `autorotor airfoil extend --symmetric`",
            )
        })?;
        p.polars = table.polars().to_vec();
        p.notes
            .push("mirrored onto -180°…0° from the 0°…180° data (--mirror)".to_string());
        Ok(table)
    } else {
        AirfoilTable::new(&p.name, p.polars.clone(), false)
    };
    Ok(Loaded {
        name: p.name,
        title: p.title,
        origin: p.origin,
        source_label: p.source_label,
        provenance: p.provenance,
        notes: p.notes,
        polars: p.polars,
        mach: p.mach,
        re_labelled: p.re_labelled,
        table,
    })
}

fn load_shipped(
    args: &InputArgs,
    name: &'static str,
    surface: Surface,
) -> Result<Parsed, AppError> {
    for (given, flag) in [
        (args.format.is_some(), "--format"),
        (args.mach.is_some(), "--mach"),
        (args.mirror, "--mirror"),
    ] {
        if given {
            return Err(input_error(
                format!("{flag} does not apply to the shipped section {name}"),
                "the shipped sections are 360° tables at Mach 0; the flag is for files",
            ));
        }
    }
    let polars = match shipped::polars_with(name, surface) {
        Some(Ok(p)) => p,
        Some(Err(e)) => return Err(input_error(e.to_string(), "a shipped table is broken")),
        None => {
            return Err(input_error(
                format!("{name} is not a shipped section"),
                format!("shipped: {}", shipped_names()),
            ))
        }
    };
    let provenance = shipped::provenance_with(name, surface)
        .map(|p| io::leading_comments(p, '#'))
        .unwrap_or_default();
    let title = shipped::title(name).unwrap_or(name);
    let (label, title) = match surface {
        Surface::Smooth => (name.to_string(), title.to_string()),
        Surface::Rough => (format!("{name}:rough"), format!("{title} (rough)")),
    };
    Ok(Parsed {
        name: label.clone(),
        title,
        origin: "shipped with autorotor (compiled in)".to_string(),
        source_label: format!("the shipped section {label}"),
        provenance,
        notes: vec!["incompressible (Mach 0)".to_string()],
        polars,
        mach: Some(0.0),
        re_labelled: false,
    })
}

fn load_file(args: &InputArgs, path: &Path, re: &[f64]) -> Result<Parsed, AppError> {
    let source = path.display().to_string();
    let text = crate::files::read_text(path, crate::files::MAX_AIRFOIL_BYTES, "the airfoil file")?;
    let format = match args.format {
        Some(f) => f,
        None => Format::detect(path, &text).ok_or_else(|| {
            input_error(
                format!("{source}: cannot tell the airfoil format from the file name"),
                format!(
                    "give --format {} (by extension: {})",
                    Format::NAMES.join("|"),
                    Format::EXTENSIONS
                ),
            )
        })?,
    };
    if args.mach.is_some() && format != Format::C81 {
        return Err(input_error(
            format!(
                "--mach picks a Mach column of a C81 table, but {source} is read as {}",
                format.name()
            ),
            "leave out --mach, or give --format c81 for a C81 file",
        ));
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| source.clone());
    let label = if format.carries_reynolds(&text) {
        None
    } else {
        match re {
            [one] => Some(*one),
            [] => {
                return Err(input_error(
                    format!(
                        "{source}: {} carries no Reynolds number; give it with --re RE",
                        match format {
                            Format::C81 => "a C81 table",
                            _ => "this CSV has no `re` column, so it",
                        }
                    ),
                    "e.g. --re 1e6; the polar is then labelled with that Re",
                ))
            }
            _ => {
                return Err(input_error(
                    format!(
                        "{source} holds one polar without a Reynolds number, but --re gives {}",
                        re.len()
                    ),
                    "give one --re, the Reynolds number of the file's polar",
                ))
            }
        }
    };
    let data = io::parse(&text, &source, format, label, args.mach).map_err(|e| match e {
        // A Mach column the C81 file does not have is the flag's fault.
        AirfoilError::Invalid { .. } if args.mach.is_some() => {
            input_error(format!("--mach: {e}"), Format::C81.help())
        }
        e => airfoil_error(e, &source, &text, format),
    })?;
    let mut notes = Vec::new();
    match format {
        Format::C81 => {
            let mach = data.mach.unwrap_or(f64::NAN);
            let columns = &data.mach_columns;
            notes.push(format!(
                "Mach {} column (the file has Mach {}){}",
                crate::format::csv_num(mach),
                columns
                    .iter()
                    .map(|m| crate::format::csv_num(*m))
                    .collect::<Vec<_>>()
                    .join(", "),
                if columns.len() > 1 && args.mach.is_none() {
                    "; pick another with --mach"
                } else {
                    ""
                }
            ));
        }
        Format::Xfoil => {
            let mut note = format!("Mach {}", crate::format::csv_num(data.mach.unwrap_or(0.0)));
            if let Some(n) = data.ncrit {
                note.push_str(&format!(", Ncrit {}", crate::format::csv_num(n)));
            }
            notes.push(note);
        }
        Format::Csv | Format::Aerodyn => {}
    }
    let file_name = path
        .file_name()
        .map_or_else(|| source.clone(), |n| n.to_string_lossy().into_owned());
    Ok(Parsed {
        name: stem.clone(),
        title: data.title.unwrap_or(stem),
        origin: format!("{source}, read as {}", format.name()),
        source_label: format!("{file_name} ({})", format.name()),
        provenance: data.provenance,
        notes,
        polars: data.polars,
        mach: data.mach,
        re_labelled: label.is_some(),
    })
}

/// Relative tolerance for "the same Reynolds number".
const RE_REL_TOL: f64 = 1e-9;

impl Loaded {
    /// The polars for the command's `--re` values: all of them without one (or
    /// when `--re` labelled the file's polar), else per value the polar at that
    /// Re, or one interpolated in ln Re between the two that bracket it (as the
    /// simulator does, sampled on the union of their α grids).
    pub fn select(&self, re: &[f64]) -> Result<Vec<PolarAtRe>, AppError> {
        if self.re_labelled || re.is_empty() {
            return Ok(self.polars.clone());
        }
        let mut wanted = re.to_vec();
        wanted.sort_by(f64::total_cmp);
        wanted.dedup();
        wanted.iter().map(|&r| self.polar_at(r)).collect()
    }

    /// The Reynolds numbers, for messages ("5e4, 1e5, …").
    pub fn re_list(&self) -> String {
        self.polars
            .iter()
            .map(|p| fmt_re(p.reynolds))
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn polar_at(&self, re: f64) -> Result<PolarAtRe, AppError> {
        if let Some(p) = self
            .polars
            .iter()
            .find(|p| (p.reynolds - re).abs() <= RE_REL_TOL * re)
        {
            return Ok(p.clone());
        }
        let (lo, hi) = match (self.polars.first(), self.polars.last()) {
            (Some(a), Some(b)) => (a.reynolds, b.reynolds),
            _ => (f64::NAN, f64::NAN),
        };
        let table = match &self.table {
            Ok(t) if re > lo && re < hi => t,
            _ => {
                let why = if self.polars.len() > 1 && self.table.is_ok() {
                    format!("outside the table's range {}…{}", fmt_re(lo), fmt_re(hi))
                } else if self.polars.len() > 1 {
                    "not one of its Reynolds numbers (interpolating between them needs 360° \
                     polars)"
                        .to_string()
                } else {
                    "not its Reynolds number".to_string()
                };
                return Err(input_error(
                    format!(
                        "--re {}: {} has Re = {}; {} is {why}",
                        fmt_re(re),
                        self.name,
                        self.re_list(),
                        fmt_re(re)
                    ),
                    "give one of the listed Reynolds numbers, or one between two of them \
                     (interpolated in ln Re)",
                ));
            }
        };
        let mut grid: Vec<f64> = self
            .polars
            .iter()
            .flat_map(|p| p.alpha_rad.iter().copied())
            .collect();
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        let mut out = PolarAtRe {
            reynolds: re,
            alpha_rad: Vec::with_capacity(grid.len()),
            cl: Vec::with_capacity(grid.len()),
            cd: Vec::with_capacity(grid.len()),
            cm: Vec::with_capacity(grid.len()),
        };
        for (i, &a) in grid.iter().enumerate() {
            // The table wraps −180° to +180°: take the seam's values at both ends.
            let at = if i == 0 { grid[grid.len() - 1] } else { a };
            let c = table.coefficients(at, re);
            out.alpha_rad.push(a);
            out.cl.push(c.cl);
            out.cd.push(c.cd);
            out.cm.push(c.cm);
        }
        Ok(out)
    }
}

/// Whether every polar spans −180°…180°.
pub fn all_cover_360(polars: &[PolarAtRe]) -> bool {
    polars.iter().all(covers_360)
}

#[cfg(test)]
mod tests {
    #[test]
    fn line_spans() {
        assert_eq!(crate::source::line_span("a\nbc\r\nd", 2), 2..4);
        assert_eq!(crate::source::line_span("a\n", 5), 2..2);
    }
}
