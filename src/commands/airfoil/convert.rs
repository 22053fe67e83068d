//! `airfoil convert`: read any supported format, write autorotor's CSV, C81 or
//! AeroDyn. Every output format is read by codes that look coefficients up
//! over −180°…180° (autorotor's table, AeroDyn, rotorcraft C81 users), so a
//! polar that does not cover the circle is refused unless `--extend`.

use autorotor_core::airfoil::extend::covers_360;
use autorotor_core::airfoil::{aerodyn, c81, csv, AirfoilTable, PolarAtRe};

use super::extend::{describe_options, extend_polars};
use super::input::{input_error, load, Loaded};
use super::{fmt_deg, fmt_re, refuse_overwrite, write_out, ConvertArgs, OutFormat};
use crate::error::AppError;

impl OutFormat {
    fn name(self) -> &'static str {
        match self {
            OutFormat::Csv => "csv",
            OutFormat::C81 => "c81",
            OutFormat::Aerodyn => "aerodyn",
        }
    }

    /// Who needs the full circle, for the refusal message.
    fn needs(self) -> &'static str {
        match self {
            OutFormat::Csv => "autorotor's table (`[airfoil] kind = \"table\"`)",
            OutFormat::C81 => "C81 users (rotor codes look up the whole circle)",
            OutFormat::Aerodyn => "AeroDyn",
        }
    }
}

/// The α range of a polar, e.g. "-18°…18°".
fn range_text(p: &PolarAtRe) -> String {
    match (p.alpha_rad.first(), p.alpha_rad.last()) {
        (Some(a), Some(b)) => format!("{}°…{}°", fmt_deg(a.to_degrees()), fmt_deg(b.to_degrees())),
        _ => "nothing".to_string(),
    }
}

/// The header lines of the written file.
fn header(loaded: &Loaded, to: OutFormat, extension: Option<(&str, &[String])>) -> Vec<String> {
    let mut lines = vec![format!(
        "{}: converted by autorotor {} (`airfoil convert --to {}`) from {}",
        loaded.title,
        env!("CARGO_PKG_VERSION"),
        to.name(),
        loaded.source_label
    )];
    lines.extend(loaded.notes.iter().cloned());
    if let Some((options, report)) = extension {
        lines.push(format!("extended to 360°: {options}"));
        lines.extend(report.iter().cloned());
    }
    if !loaded.provenance.is_empty() {
        lines.push("input header:".to_string());
        lines.extend(loaded.provenance.iter().map(|l| format!("  {l}")));
    }
    lines
}

/// A C81 title (30 ASCII characters at most): the name and the Reynolds number.
fn c81_title(loaded: &Loaded, re: f64) -> String {
    let name: String = loaded
        .name
        .chars()
        .map(|c| if c.is_ascii_graphic() { c } else { '_' })
        .collect();
    let suffix = format!(" RE={}", fmt_re(re));
    let keep = 30usize.saturating_sub(suffix.len());
    format!("{}{suffix}", name.chars().take(keep).collect::<String>())
}

/// `autorotor airfoil convert`.
pub fn run(args: &ConvertArgs) -> Result<(), AppError> {
    if !args.extend && args.extension.any() {
        return Err(AppError::Usage(
            "the extension options (--cd-max, --symmetric, --stall-deg, …) apply with --extend"
                .to_string(),
        ));
    }
    refuse_overwrite(&args.input, &args.out, "--out")?;
    let re: Vec<f64> = args.re.into_iter().collect();
    let loaded = load(&args.input, &re)?;
    let mut polars = loaded.select(&re)?;
    let options = args.extension.options();
    let mut report = Vec::new();
    if args.extend {
        let ext = extend_polars(&loaded, &polars, &options, true)?;
        polars = ext.polars;
        report = ext.lines;
    }
    if let Some(p) = polars.iter().find(|p| !covers_360(p)) {
        let half = p.alpha_rad.first().is_some_and(|a| a.abs() < 1e-9);
        return Err(input_error(
            format!(
                "{}: the Re = {} polar covers {}, but {} needs -180°…180°",
                loaded.name,
                fmt_re(p.reynolds),
                range_text(p),
                args.to.needs()
            ),
            if half {
                "add --mirror for a symmetric section's 0°…180° table, or --extend (with \
                 --symmetric for attached data on 0°…α_max) to extend it to 360°"
            } else {
                "add --extend to extend it to 360° (Viterna–Corrigan fading to a flat plate, as \
                 `autorotor airfoil extend`)"
            },
        ));
    }
    // What is written must read back as a table (seam, ordering, drag ≥ 0).
    AirfoilTable::new(&loaded.name, polars.clone(), false).map_err(|e| {
        input_error(
            format!("{}: {e}", loaded.name),
            "the output would not load as an airfoil table",
        )
    })?;
    let described = describe_options(&options);
    let lines = header(
        &loaded,
        args.to,
        args.extend
            .then_some((described.as_str(), report.as_slice())),
    );
    let text = match args.to {
        OutFormat::Csv => {
            let refs: Vec<&str> = lines.iter().map(String::as_str).collect();
            csv::write_csv(&polars, &refs)
        }
        OutFormat::Aerodyn => aerodyn::write_aerodyn(&polars, &lines.join("\n")),
        OutFormat::C81 => {
            let [p] = polars.as_slice() else {
                return Err(input_error(
                    format!(
                        "C81 holds one Reynolds number (its columns are Mach numbers), but {} \
                         has {}: {}",
                        loaded.name,
                        polars.len(),
                        loaded.re_list()
                    ),
                    "pick one with --re RE (one of those, or between two of them: interpolated \
                     in ln Re)",
                ));
            };
            let mach = loaded.mach.unwrap_or(0.0);
            c81::write_c81(&c81_title(&loaded, p.reynolds), &[(mach, p)])
                .map_err(|e| input_error(e.to_string(), "C81 fields are 7 columns wide"))?
        }
    };
    write_out(&args.out, &text)?;
    if !args.quiet {
        for line in &report {
            println!("{line}");
        }
        let res: Vec<String> = polars.iter().map(|p| fmt_re(p.reynolds)).collect();
        println!(
            "wrote {} ({}: {} polar{} at Re {}{})",
            args.out.display(),
            args.to.name(),
            polars.len(),
            if polars.len() == 1 { "" } else { "s" },
            res.join(", "),
            match args.to {
                OutFormat::C81 => format!(", Mach {}", loaded.mach.unwrap_or(0.0)),
                _ => String::new(),
            }
        );
    }
    Ok(())
}
