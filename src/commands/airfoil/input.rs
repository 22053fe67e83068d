//! Reading a section for the `airfoil` commands: a shipped name or a file in
//! one of the supported formats, with the command-line options that complete
//! it (`--re` for a file without a Reynolds number, `--mach` for a C81 column,
//! `--mirror` for a symmetric 0°…180° table), and the choice of Reynolds
//! numbers within it.

use std::path::Path;

use autorotor_core::airfoil::{
    aerodyn, c81, csv, extend::covers_360, shipped, xfoil, AirfoilError, AirfoilTable, PolarAtRe,
    Surface,
};
use clap::ValueEnum;
use miette::NamedSource;

use super::{fmt_re, InputArgs};
use crate::error::{AppError, ConfigError};

/// The airfoil file formats read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// autorotor's CSV: `alpha_deg, cl, cd[, cm][, re]`, `#` comment lines.
    Csv,
    /// C81 fixed-width tables (CL, CD, CM blocks over Mach numbers).
    C81,
    /// XFOIL (or XFLR5) polar save file: one attached-flow polar.
    Xfoil,
    /// OpenFAST AeroDyn v15 airfoil file: one table per Reynolds number.
    Aerodyn,
}

impl Format {
    pub fn name(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::C81 => "c81",
            Format::Xfoil => "xfoil",
            Format::Aerodyn => "aerodyn",
        }
    }

    /// From a file extension (case-insensitive).
    fn from_extension(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" => Some(Format::Csv),
            "c81" => Some(Format::C81),
            "pol" | "polar" | "xfoil" => Some(Format::Xfoil),
            "dat" | "aerodyn" => Some(Format::Aerodyn),
            _ => None,
        }
    }

    /// A guess from the text, for files with another extension (e.g. XFLR5's `.txt`).
    fn sniff(text: &str) -> Option<Format> {
        let first = text
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))?;
        if first.to_ascii_lowercase().contains("alpha_deg") {
            Some(Format::Csv)
        } else if text.contains("NumTabs") {
            Some(Format::Aerodyn)
        } else if text.contains("polar for:") || text.contains("Reynolds number") {
            Some(Format::Xfoil)
        } else {
            None
        }
    }

    /// What the format looks like, for the help line of a parse error.
    fn help(self) -> &'static str {
        match self {
            Format::Csv => {
                "autorotor CSV: a header row alpha_deg, cl, cd[, cm][, re], then one row of \
                 numbers per angle, α strictly increasing within one Re; `#` starts a comment \
                 line"
            }
            Format::C81 => {
                "C81: a 30-character title with six counts (A30,6I2), then the CL, CD and CM \
                 blocks, each a Mach row and one row per angle, in 7-column fields"
            }
            Format::Xfoil => {
                "XFOIL polar save file: a `Mach = … Re = … Ncrit = …` line, the column header \
                 `alpha CL CD …`, then one row per angle"
            }
            Format::Aerodyn => {
                "AeroDyn v15 airfoil file: `value Key` lines up to NumTabs, then per table Re \
                 (millions), …, NumAlf and NumAlf rows `alpha Cl Cd [Cm]`"
            }
        }
    }
}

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

/// Whether the CSV header row has a `re` column.
fn csv_has_re_column(text: &str) -> bool {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .is_some_and(|h| h.split(',').any(|c| c.trim().eq_ignore_ascii_case("re")))
}

/// The leading comment lines (starting with `marker`), without the marker.
fn leading_comments(text: &str, marker: char) -> Vec<String> {
    text.strip_prefix('\u{feff}')
        .unwrap_or(text)
        .lines()
        .map(str::trim)
        .take_while(|l| l.is_empty() || l.starts_with(marker))
        .filter(|l| !l.is_empty())
        .map(|l| {
            let l = l.trim_start_matches(marker).trim();
            // Banner rules such as "---- AirfoilInfo … ----" keep their words only.
            l.trim_matches(|c| c == '-' || c == '=').trim().to_string()
        })
        .filter(|l| !l.is_empty())
        .collect()
}

/// The XFOIL header lines before the column header.
fn xfoil_header(text: &str) -> Vec<String> {
    text.lines()
        .map(str::trim)
        .take_while(|l| {
            !l.split_whitespace()
                .next()
                .is_some_and(|w| w.eq_ignore_ascii_case("alpha"))
        })
        .filter(|l| !l.is_empty())
        .map(str::to_string)
        .collect()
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
        .map(|p| leading_comments(p, '#'))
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
        None => Format::from_extension(path)
            .or_else(|| Format::sniff(&text))
            .ok_or_else(|| {
                input_error(
                    format!("{source}: cannot tell the airfoil format from the file name"),
                    "give --format csv|c81|xfoil|aerodyn (by extension: .csv; .c81; .pol, \
                     .polar, .xfoil; .dat, .aerodyn)",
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
    let needs_re = match format {
        Format::Csv => !csv_has_re_column(&text),
        Format::C81 => true,
        Format::Xfoil | Format::Aerodyn => false,
    };
    let label = if needs_re {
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
    } else {
        None
    };
    let err = |e: AirfoilError| airfoil_error(e, &source, &text, format);
    let origin = format!("{source}, read as {}", format.name());
    let mut notes = Vec::new();
    let (title, provenance, polars, mach) = match format {
        Format::Csv => {
            let polars = csv::parse_polars(&text, &source, label).map_err(err)?;
            (stem.clone(), leading_comments(&text, '#'), polars, None)
        }
        Format::C81 => {
            let table = c81::parse_c81(&text, &source).map_err(err)?;
            let machs = table.mach_numbers().to_vec();
            let polar = table
                .polar(args.mach, label.unwrap_or(f64::NAN))
                .map_err(|e| input_error(format!("--mach: {e}"), Format::C81.help()))?;
            let mach = match args.mach {
                Some(m) => machs
                    .iter()
                    .copied()
                    .find(|x| (x - m).abs() <= 5e-4)
                    .unwrap_or(m),
                None => machs.iter().copied().fold(f64::INFINITY, f64::min),
            };
            notes.push(format!(
                "Mach {} column (the file has Mach {}){}",
                crate::format::csv_num(mach),
                machs
                    .iter()
                    .map(|m| crate::format::csv_num(*m))
                    .collect::<Vec<_>>()
                    .join(", "),
                if machs.len() > 1 && args.mach.is_none() {
                    "; pick another with --mach"
                } else {
                    ""
                }
            ));
            let title = if table.title.is_empty() {
                stem.clone()
            } else {
                table.title.clone()
            };
            (title.clone(), vec![title], vec![polar], Some(mach))
        }
        Format::Xfoil => {
            let x = xfoil::parse_xfoil(&text, &source).map_err(err)?;
            let mut note = format!("Mach {}", crate::format::csv_num(x.mach));
            if let Some(n) = x.ncrit {
                note.push_str(&format!(", Ncrit {}", crate::format::csv_num(n)));
            }
            notes.push(note);
            let title = if x.airfoil.is_empty() {
                stem.clone()
            } else {
                x.airfoil.clone()
            };
            (title, xfoil_header(&text), vec![x.polar], Some(x.mach))
        }
        Format::Aerodyn => {
            let a = aerodyn::parse_aerodyn(&text, &source).map_err(err)?;
            let polars = a.polars().map_err(err)?;
            (stem.clone(), leading_comments(&text, '!'), polars, None)
        }
    };
    let file_name = path
        .file_name()
        .map_or_else(|| source.clone(), |n| n.to_string_lossy().into_owned());
    Ok(Parsed {
        name: stem,
        title,
        origin,
        source_label: format!("{file_name} ({})", format.name()),
        provenance,
        notes,
        polars,
        mach,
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
    use super::*;

    #[test]
    fn formats_from_names_and_text() {
        let f = |p: &str| Format::from_extension(Path::new(p));
        assert_eq!(f("a.CSV"), Some(Format::Csv));
        assert_eq!(f("a.c81"), Some(Format::C81));
        assert_eq!(f("a.pol"), Some(Format::Xfoil));
        assert_eq!(f("x.aerodyn.dat"), Some(Format::Aerodyn));
        assert_eq!(f("a.txt"), None);
        assert_eq!(Format::sniff("# x\nalpha_deg,cl,cd\n"), Some(Format::Csv));
        assert_eq!(
            Format::sniff(" Calculated polar for: NACA 0012\n"),
            Some(Format::Xfoil)
        );
        assert_eq!(Format::sniff("2 NumTabs\n"), Some(Format::Aerodyn));
        assert_eq!(Format::sniff("hello\n"), None);
    }

    #[test]
    fn csv_header_and_comments() {
        assert!(csv_has_re_column("# c\n\n Re , alpha_deg,cl,cd\n"));
        assert!(!csv_has_re_column("alpha_deg,cl,cd\n1,2,3\n"));
        assert_eq!(
            leading_comments("# one\n#\n# ----\n#two\nalpha_deg\n# late\n", '#'),
            vec!["one", "two"]
        );
        assert_eq!(crate::source::line_span("a\nbc\r\nd", 2), 2..4);
        assert_eq!(crate::source::line_span("a\n", 5), 2..2);
    }
}
