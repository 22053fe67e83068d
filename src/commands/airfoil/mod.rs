//! `autorotor airfoil …`: look at, convert, extend and plot airfoil section
//! data, shipped ([`autorotor_core::airfoil::shipped`]) or from files.
//!
//! - `show` ([`show`]): a readable summary of a section.
//! - `convert` ([`convert`]): any supported format into our CSV, C81 or AeroDyn.
//! - `extend` ([`extend`]): attached-flow polars to 360°, written as our CSV.
//! - `plot` ([`plot`]): cl and cd against α as PNG or SVG, with the CSV behind it.
//!
//! Every command reads its INPUT through [`input`]: a shipped name or a file
//! whose format comes from the extension or `--format`. Errors are input
//! errors (exit code 2); a malformed file's error points at its line.

pub mod convert;
pub mod extend;
pub mod input;
pub mod plot;
pub mod show;

use std::path::{Path, PathBuf};

use autorotor_core::airfoil::ExtensionOptions;
use clap::{Args, Subcommand, ValueEnum};

use crate::error::AppError;
pub use input::Format;

/// The exit codes of the airfoil commands (for `--help`).
pub const EXIT_CODES: &str = "\
Exit codes:
  0  success
  2  bad input (airfoil file, command line) or an I/O error";

const SHOW_ABOUT: &str = "\
Print a summary of a section: its name and provenance (the file's first header
lines), Reynolds numbers, α range and, per Reynolds number, the lift slope
(least-squares fit over -4°…4°), the zero-lift angle and drag, the stall angles
with cl_max and cl_min (the first cl extremum on each side of 0°), cd at 90° and
cl at ±45° and ±135°.";

const CONVERT_ABOUT: &str = "\
Read any supported airfoil format and write another:
  csv      autorotor's CSV (`re,alpha_deg,cl,cd,cm`), all Reynolds numbers
  c81      a C81 table: one Reynolds number (--re picks it from several) as one
           Mach column (the input's Mach number, else 0)
  aerodyn  an OpenFAST AeroDyn v15 airfoil file, one table per Reynolds number
Each needs polars over -180°…180°: an attached-flow polar (e.g. XFOIL's) is refused
unless --extend extends it first (as `autorotor airfoil extend`, same options); a
symmetric section's 0°…180° table needs --mirror.";

const EXTEND_ABOUT: &str = "\
Extend attached-flow polars (e.g. an XFOIL polar over ±20°) to -180°…180° and write
them as autorotor's CSV, ready for `[airfoil] kind = \"table\"`. Beyond stall:
Viterna–Corrigan from the stall angle (the first cl extremum each side of 0°, or
--stall-deg), fading to a flat plate (cd_max sin²α, cd_max/2 sin 2α) by
--flat-plate-deg; reverse flow as a trailing-edge-first section; the data between
the stall angles are kept as they are. The same model made the shipped polars.";

const PLOT_ABOUT: &str = "\
Plot cl and cd against the angle of attack (two panels sharing the α axis) at the
chosen Reynolds numbers, as PNG or SVG (from the extension of --out), and write
the numbers behind the plot next to it (same name, .csv): alpha_deg, then
cl_re_<Re> and cd_re_<Re> per Reynolds number. Without --re: up to four
Reynolds numbers spanning the table; a --re between two of the table's is
interpolated in ln Re (as the simulator does).";

/// `autorotor airfoil`: its subcommands.
#[derive(Debug, Args)]
pub struct AirfoilArgs {
    #[command(subcommand)]
    pub command: AirfoilCommand,
}

#[derive(Debug, Subcommand)]
pub enum AirfoilCommand {
    /// Summarise a section: Reynolds numbers, α range, lift slope, stall, deep-stall values.
    #[command(long_about = SHOW_ABOUT, after_help = EXIT_CODES)]
    Show(ShowArgs),
    /// Convert airfoil data to autorotor's CSV, C81 or AeroDyn.
    #[command(long_about = CONVERT_ABOUT, after_help = EXIT_CODES)]
    Convert(ConvertArgs),
    /// Extend attached-flow polars to 360° and write autorotor's CSV.
    #[command(long_about = EXTEND_ABOUT, after_help = EXIT_CODES)]
    Extend(ExtendArgs),
    /// Plot cl and cd against α (PNG or SVG) and write the CSV behind the plot.
    #[command(long_about = PLOT_ABOUT, after_help = EXIT_CODES)]
    Plot(PlotArgs),
}

/// The section to read, and how.
/// `--format`: the core registry's names ([`Format::NAMES`]).
fn format_parser() -> impl clap::builder::TypedValueParser<Value = Format> {
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(Format::NAMES).try_map(|name| {
        Format::from_name(&name).ok_or_else(|| format!("`{name}` is not an airfoil format"))
    })
}

#[derive(Debug, Args)]
pub struct InputArgs {
    /// A shipped section (naca0012, naca0015, goe429, naca8h12; NAME:rough for its rough-surface
    /// polars, e.g. naca0012:rough) or an airfoil file.
    #[arg(value_name = "NAME|FILE")]
    pub input: String,
    /// The file's format [default: from the extension: .csv; .c81; .pol, .polar,
    /// .xfoil (XFOIL); .dat, .aerodyn (AeroDyn)].
    #[arg(long, value_name = "FORMAT", value_parser = format_parser())]
    pub format: Option<Format>,
    /// C81 input: the Mach column to read [default: the lowest].
    #[arg(long, value_name = "M", value_parser = parse_mach)]
    pub mach: Option<f64>,
    /// The file is a symmetric section's 0°…180° table: mirror it onto -180°…0°
    /// (cl and cm odd, cd even).
    #[arg(long)]
    pub mirror: bool,
}

#[derive(Debug, Args)]
pub struct ShowArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// For a CSV without a `re` column or a C81 table: the Reynolds number of its
    /// polar. Otherwise: show only the polar at this Re (between two of the
    /// table's: interpolated in ln Re).
    #[arg(long, value_name = "RE", value_parser = parse_re)]
    pub re: Option<f64>,
}

/// The format `convert` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum OutFormat {
    /// autorotor's CSV (`re,alpha_deg,cl,cd,cm`).
    Csv,
    /// C81 table: one Reynolds number, one Mach column.
    C81,
    /// OpenFAST AeroDyn v15 airfoil file.
    Aerodyn,
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The format to write.
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub to: OutFormat,
    /// The file to write (replaced if it exists; its folder is created).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// For a CSV without a `re` column or a C81 table: the Reynolds number of its
    /// polar. Otherwise: convert only the polar at this Re (needed for C81 output
    /// from several Reynolds numbers).
    #[arg(long, value_name = "RE", value_parser = parse_re)]
    pub re: Option<f64>,
    /// Extend polars that do not cover -180°…180° first (options as for `extend`).
    #[arg(long)]
    pub extend: bool,
    #[command(flatten)]
    pub extension: ExtensionArgs,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct ExtendArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The CSV file to write (replaced if it exists; its folder is created).
    #[arg(long, short, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// For a CSV without a `re` column or a C81 table: the Reynolds number of its
    /// polar. Otherwise: extend only the polar at this Re.
    #[arg(long, value_name = "RE", value_parser = parse_re)]
    pub re: Option<f64>,
    #[command(flatten)]
    pub extension: ExtensionArgs,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The options of the 360° extension ([`ExtensionOptions`]), in degrees.
#[derive(Debug, Args)]
pub struct ExtensionArgs {
    /// Broadside drag coefficient at 90°, 0.5…3 [default: 2.0, the 2-D flat plate].
    #[arg(long, value_name = "CD", value_parser = parse_cd_max)]
    pub cd_max: Option<f64>,
    /// The data cover 0°…α_max of a symmetric section: mirror them first.
    #[arg(long)]
    pub symmetric: bool,
    /// Stall angles NEG:POS in degrees, -90 ≤ NEG < 0 < POS ≤ 90 [default: the first
    /// cl minimum below 0° and maximum above].
    #[arg(long, value_name = "NEG:POS", value_parser = parse_stall_pair, allow_hyphen_values = true)]
    pub stall_deg: Option<(f64, f64)>,
    /// Use only the data with α in LO:HI degrees (e.g. to drop unconverged XFOIL
    /// points, or to re-extend a 360° table from its attached range).
    #[arg(long, value_name = "LO:HI", value_parser = parse_deg_pair, allow_hyphen_values = true)]
    pub attached_range_deg: Option<(f64, f64)>,
    /// Angle by which the stall terms have faded to the flat plate, degrees
    /// (0…90] [default: 45; 90 gives classic Viterna–Corrigan].
    #[arg(long, value_name = "DEG", value_parser = parse_flat_plate_deg)]
    pub flat_plate_deg: Option<f64>,
    /// Width of the smooth blend from the data into the model after stall, degrees,
    /// 0…30 [default: 5].
    #[arg(long, value_name = "DEG", value_parser = parse_blend_deg)]
    pub blend_deg: Option<f64>,
    /// Angle step of the model outside the data, degrees [default: 1; 0.06…10].
    #[arg(long, value_name = "DEG", value_parser = parse_step_deg)]
    pub step_deg: Option<f64>,
}

impl ExtensionArgs {
    /// Whether any option was given.
    pub fn any(&self) -> bool {
        self.cd_max.is_some()
            || self.symmetric
            || self.stall_deg.is_some()
            || self.attached_range_deg.is_some()
            || self.flat_plate_deg.is_some()
            || self.blend_deg.is_some()
            || self.step_deg.is_some()
    }

    /// The core's options (radians), defaults where not given.
    pub fn options(&self) -> ExtensionOptions {
        let d = ExtensionOptions::default();
        let rad = |v: Option<f64>, default: f64| v.map_or(default, f64::to_radians);
        let pair = |p: Option<(f64, f64)>| p.map(|(a, b)| (a.to_radians(), b.to_radians()));
        ExtensionOptions {
            cd_max: self.cd_max.unwrap_or(d.cd_max),
            blend_rad: rad(self.blend_deg, d.blend_rad),
            flat_plate_rad: rad(self.flat_plate_deg, d.flat_plate_rad),
            attached_range_rad: pair(self.attached_range_deg),
            stall_rad: pair(self.stall_deg),
            step_rad: rad(self.step_deg, d.step_rad),
            symmetric: self.symmetric,
            ..d
        }
    }
}

#[derive(Debug, Args)]
pub struct PlotArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The figure to write: FILE.png or FILE.svg (FILE.csv is written beside it).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// Reynolds numbers to plot, comma-separated or repeated [default: up to four
    /// spanning the table]. For a CSV without a `re` column or a C81 table: the one
    /// Reynolds number of its polar.
    #[arg(long, value_name = "RE[,RE...]", value_delimiter = ',', value_parser = parse_re)]
    pub re: Vec<f64>,
    /// The α range LO:HI in degrees, e.g. -180:180 or -20:20 [default: the data's,
    /// -180:180 for a 360° table].
    #[arg(long, value_name = "LO:HI", value_parser = parse_range, allow_hyphen_values = true)]
    pub range: Option<(f64, f64)>,
    /// Print nothing on success.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Run `autorotor airfoil SUBCOMMAND`.
pub fn run(args: &AirfoilArgs) -> Result<(), AppError> {
    match &args.command {
        AirfoilCommand::Show(a) => show::run(a),
        AirfoilCommand::Convert(a) => convert::run(a),
        AirfoilCommand::Extend(a) => extend::run(a),
        AirfoilCommand::Plot(a) => plot::run(a),
    }
}

/// A Reynolds number compactly: `5e4`, `3.6e5`, `1e6` (exact: it reads back).
pub fn fmt_re(re: f64) -> String {
    format!("{re:e}")
}

/// A Reynolds number for a legend: `Re = 3.6 × 10⁵`, `Re = 10⁶`.
pub fn pretty_re(re: f64) -> String {
    let text = fmt_re(re);
    let Some((mantissa, exponent)) = text.split_once('e') else {
        return format!("Re = {text}");
    };
    const SUPERSCRIPT: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let power: String = exponent
        .chars()
        .map(|c| match c.to_digit(10) {
            Some(d) => SUPERSCRIPT[d as usize],
            None => '⁻',
        })
        .collect();
    match mantissa {
        "1" => format!("Re = 10{power}"),
        m => format!("Re = {m} × 10{power}"),
    }
}

/// Degrees with the precision they have (`-180`, `12.5`, `1e-300`; float noise cut).
pub fn fmt_deg(deg: f64) -> String {
    crate::format::terse(deg)
}

/// Write `text` to FILE (its folder created), whole; returns the path.
pub fn write_out(out: &Path, text: &str) -> Result<PathBuf, AppError> {
    let (dir, name) = split_out(out)?;
    crate::files::ensure_dir(&dir)?;
    crate::files::write(&dir, &name, text)
}

/// Refuse to write `out` when it is the input file (`what` names the output,
/// e.g. "--out" or "the CSV beside the plot").
pub fn refuse_overwrite(input: &InputArgs, out: &Path, what: &str) -> Result<(), AppError> {
    // A symbolic link, device, FIFO or directory at `out` is never replaced.
    crate::files::check_target(out).map_err(|e| match e {
        AppError::Usage(m) => AppError::Usage(format!("{what}: {m}")),
        other => other,
    })?;
    let same = match (
        std::fs::canonicalize(&input.input),
        std::fs::canonicalize(out),
    ) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if same {
        return Err(AppError::Usage(format!(
            "{what} ({}) would replace the input file; choose another --out name",
            out.display()
        )));
    }
    Ok(())
}

/// The folder and file name of `--out FILE`.
pub fn split_out(out: &Path) -> Result<(PathBuf, String), AppError> {
    let name = out
        .file_name()
        .and_then(|n| n.to_str())
        .filter(|n| !n.is_empty())
        .ok_or_else(|| {
            AppError::Usage(format!(
                "--out {}: expected a file name (UTF-8), not a folder",
                out.display()
            ))
        })?;
    let dir = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((dir, name.to_string()))
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{s}` is not a finite number"))
}

/// A Reynolds number: finite and > 0.
fn parse_re(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("the Reynolds number must be > 0 (got {s})"))
    }
}

/// A Mach number: finite and ≥ 0.
fn parse_mach(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("the Mach number must be ≥ 0 (got {s})"))
    }
}

/// A number within `lo..=hi` (`lo` excluded when `open_lo`), or the message
/// naming what it is, its unit and the range.
fn in_range(s: &str, what: &str, lo: f64, open_lo: bool, hi: f64) -> Result<f64, String> {
    let v = number(s)?;
    let above = if open_lo { v > lo } else { v >= lo };
    if above && v <= hi {
        Ok(v)
    } else if open_lo {
        Err(format!("{what} must be > {lo} and ≤ {hi} (got {s})"))
    } else {
        Err(format!("{what} must be {lo} to {hi} (got {s})"))
    }
}

/// `--cd-max`: the broadside drag coefficient at 90°.
fn parse_cd_max(s: &str) -> Result<f64, String> {
    in_range(
        s,
        "the broadside drag coefficient cd_max (dimensionless; a 2-D flat plate has 2.0, \
         finite plates about 1.2)",
        0.5,
        false,
        3.0,
    )
}

/// `--blend-deg`: the width of the blend after stall.
fn parse_blend_deg(s: &str) -> Result<f64, String> {
    in_range(
        s,
        "the blend width after stall, in degrees,",
        0.0,
        false,
        30.0,
    )
}

/// `--flat-plate-deg`: where the stall terms have faded to the flat plate.
fn parse_flat_plate_deg(s: &str) -> Result<f64, String> {
    in_range(
        s,
        "the angle by which the stall terms fade to the flat plate, in degrees,",
        0.0,
        true,
        90.0,
    )
}

/// `--step-deg`: the model's angle step outside the data.
fn parse_step_deg(s: &str) -> Result<f64, String> {
    in_range(
        s,
        "the angle step outside the data, in degrees,",
        0.06,
        false,
        10.0,
    )
}

/// `--stall-deg NEG:POS`: a negative and a positive stall angle within ±90°.
fn parse_stall_pair(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = parse_deg_pair(s)?;
    if a >= 0.0 || b <= 0.0 || a < -90.0 || b > 90.0 {
        return Err(format!(
            "the stall angles NEG:POS, in degrees, must be -90 ≤ NEG < 0 < POS ≤ 90 (got {s})"
        ));
    }
    Ok((a, b))
}

/// `A:B` in degrees with A < B, both within -180…180.
fn parse_deg_pair(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("`{s}` is not LO:HI in degrees (e.g. -16:16)"))?;
    let (a, b) = (number(a)?, number(b)?);
    if a >= b {
        return Err(format!("LO must be below HI (got {s})"));
    }
    if a < -180.0 || b > 180.0 {
        return Err(format!("angles must lie within -180…180° (got {s})"));
    }
    Ok((a, b))
}

/// `--range LO:HI`: as [`parse_deg_pair`].
fn parse_range(s: &str) -> Result<(f64, f64), String> {
    parse_deg_pair(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reynolds_text() {
        assert_eq!(fmt_re(360000.0), "3.6e5");
        assert_eq!(fmt_re(1e6), "1e6");
        assert_eq!(pretty_re(1e6), "Re = 10⁶");
        assert_eq!(pretty_re(3.6e5), "Re = 3.6 × 10⁵");
        assert_eq!(pretty_re(1.5e10), "Re = 1.5 × 10¹⁰");
        assert_eq!(fmt_deg(-180.0), "-180");
        assert_eq!(fmt_deg(12.5), "12.5");
        assert_eq!(fmt_deg(-0.001), "-0.001");
        assert_eq!(fmt_deg(1e-300), "1e-300");
        assert_eq!(fmt_deg(90.00000000000001), "90");
    }

    #[test]
    fn flag_values() {
        assert_eq!(parse_deg_pair("-20:20"), Ok((-20.0, 20.0)));
        assert!(parse_deg_pair("20:-20").is_err());
        assert!(parse_deg_pair("-200:20").is_err());
        assert!(parse_deg_pair("x").is_err());
        assert!(parse_re("0").is_err());
        assert!(parse_re("nan").is_err());
        assert_eq!(parse_re("1e6"), Ok(1e6));
        // Each extension option within its physical range, with the unit.
        assert_eq!(parse_cd_max("1.8"), Ok(1.8));
        let e = parse_cd_max("5000").unwrap_err();
        assert!(e.contains("dimensionless") && e.contains("0.5 to 3"), "{e}");
        let e = parse_blend_deg("1e308").unwrap_err();
        assert!(e.contains("degrees") && e.contains("0 to 30"), "{e}");
        assert_eq!(parse_blend_deg("0"), Ok(0.0));
        assert!(parse_flat_plate_deg("0").is_err());
        assert_eq!(parse_flat_plate_deg("90"), Ok(90.0));
        assert!(parse_flat_plate_deg("91").is_err());
        assert!(parse_step_deg("0.01").is_err());
        assert!(parse_step_deg("11").is_err());
        assert_eq!(parse_stall_pair("-12:12"), Ok((-12.0, 12.0)));
        assert!(parse_stall_pair("5:12").is_err());
        assert!(parse_stall_pair("-120:12").is_err());
        let o = ExtensionArgs {
            cd_max: Some(1.8),
            symmetric: true,
            stall_deg: Some((-15.0, 15.0)),
            attached_range_deg: None,
            flat_plate_deg: None,
            blend_deg: Some(0.0),
            step_deg: None,
        }
        .options();
        assert_eq!(o.cd_max, 1.8);
        assert!(o.symmetric && o.blend_rad == 0.0);
        assert_eq!(o.stall_rad, Some((-15f64.to_radians(), 15f64.to_radians())));
        assert_eq!(o.flat_plate_rad, ExtensionOptions::default().flat_plate_rad);
    }
}
