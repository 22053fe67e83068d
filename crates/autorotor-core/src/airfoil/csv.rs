//! CSV loader for airfoil polars.
//!
//! Format (UTF-8, comma-separated, one record per line):
//! - Lines whose first non-blank character is `#` (comments, provenance) and blank lines are
//!   ignored anywhere in the file. Inline comments after data are not supported. A leading
//!   byte-order mark and CRLF line ends are accepted.
//! - The first other line is the header row (required). Columns are identified by name, in
//!   any order, case-insensitive, surrounding whitespace ignored:
//!   `alpha_deg` (angle of attack, degrees), `cl`, `cd`, optional `cm`, optional `re`.
//!   Unknown or repeated column names are errors. A missing `cm` gives cm = 0.
//! - Every data row has exactly one number per header column (Rust `f64` syntax, e.g.
//!   `0.5`, `-1e-3`; finite only). α is converted to radians; it must increase strictly
//!   within one polar, and cd must be ≥ 0.
//! - Without a `re` column the file holds one polar whose Reynolds number the caller gives
//!   (config key `re`). With a `re` column, rows are grouped by Re into several polars; the
//!   rows of one Re must be contiguous (a Re that reappears after another is an error). The
//!   polars are returned in file order; [`AirfoilTable::new`](super::table::AirfoilTable::new)
//!   sorts them.
//!
//! Example (a symmetric section, 0..=180°, to be mirrored):
//! ```text
//! # NACA 0015, Re = 360000
//! alpha_deg,cl,cd
//! 0,0.0000,0.0091
//! 1,0.1100,0.0092
//! ```
//!
//! This is the layout of the Sandia SAND80-2114 files (copies in `tests/data/sandia-sand80-2114/`) and of the
//! shipped polars (with a `re` column); [`write_csv`] writes it.

use std::path::Path;

use super::table::PolarAtRe;
use super::AirfoilError;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Column {
    AlphaDeg,
    Cl,
    Cd,
    Cm,
    Re,
}

impl Column {
    fn from_header(name: &str) -> Option<Column> {
        match name.to_ascii_lowercase().as_str() {
            "alpha_deg" => Some(Column::AlphaDeg),
            "cl" => Some(Column::Cl),
            "cd" => Some(Column::Cd),
            "cm" => Some(Column::Cm),
            "re" => Some(Column::Re),
            _ => None,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Column::AlphaDeg => "alpha_deg",
            Column::Cl => "cl",
            Column::Cd => "cd",
            Column::Cm => "cm",
            Column::Re => "re",
        }
    }
}

/// One polar being collected, with the line where it started (for error messages).
struct Group {
    polar: PolarAtRe,
    first_line: usize,
    last_line: usize,
}

/// Parses CSV `text` (format in the module docs) into polars, α in radians.
///
/// `reynolds` must be given exactly when the file has no `re` column. `source_name` (e.g.
/// the path) prefixes error messages.
pub fn parse_polars(
    text: &str,
    source_name: &str,
    reynolds: Option<f64>,
) -> Result<Vec<PolarAtRe>, AirfoilError> {
    let parse_err = |line: usize, message: String| AirfoilError::Parse {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let invalid = |message: String| AirfoilError::Invalid {
        source_name: source_name.to_string(),
        message,
    };

    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut records = text
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));

    // Header.
    let Some((header_line, header)) = records.next() else {
        return Err(parse_err(
            text.lines().count().max(1),
            "expected a header row (alpha_deg, cl, cd[, cm][, re]), found none".to_string(),
        ));
    };
    let mut columns: Vec<Column> = Vec::new();
    for raw in header.split(',') {
        let name = raw.trim();
        let Some(column) = Column::from_header(name) else {
            return Err(parse_err(
                header_line,
                format!(
                    "unknown column '{name}' in header (expected alpha_deg, cl, cd, \
                     and optionally cm, re)"
                ),
            ));
        };
        if columns.contains(&column) {
            return Err(parse_err(
                header_line,
                format!("column '{}' appears twice in header", column.name()),
            ));
        }
        columns.push(column);
    }
    for required in [Column::AlphaDeg, Column::Cl, Column::Cd] {
        if !columns.contains(&required) {
            return Err(parse_err(
                header_line,
                format!("missing required column '{}' in header", required.name()),
            ));
        }
    }
    let has_re = columns.contains(&Column::Re);
    let fixed_re = match (has_re, reynolds) {
        (false, None) => {
            return Err(invalid(
                "the Reynolds number of this polar must be given (config key `re`), \
                 or a `re` column added to the file"
                    .to_string(),
            ))
        }
        (true, Some(re)) => {
            return Err(invalid(format!(
                "the file has a `re` column, so a Reynolds number ({re}) must not also be \
                 given (ambiguous)"
            )))
        }
        (false, Some(re)) if !(re.is_finite() && re > 0.0) => {
            return Err(invalid(format!(
                "the Reynolds number must be finite and > 0, found {re}"
            )))
        }
        (false, Some(re)) => re,
        (true, None) => f64::NAN, // taken from each row
    };
    let expected = format!(
        "expected {} comma-separated numbers ({})",
        columns.len(),
        columns
            .iter()
            .map(|c| c.name())
            .collect::<Vec<_>>()
            .join(", ")
    );

    // Data rows.
    let mut groups: Vec<Group> = Vec::new();
    let mut values = [0.0f64; 5];
    for (line_no, line) in records {
        let mut n_fields = 0usize;
        for field in line.split(',') {
            if n_fields < columns.len() {
                let column = columns[n_fields];
                let field = field.trim();
                let value: f64 = field.parse().map_err(|_| {
                    parse_err(
                        line_no,
                        format!("column '{}': '{field}' is not a number", column.name()),
                    )
                })?;
                if !value.is_finite() {
                    return Err(parse_err(
                        line_no,
                        format!(
                            "column '{}': '{field}' is not a finite number",
                            column.name()
                        ),
                    ));
                }
                values[column as usize] = value;
            }
            n_fields += 1;
        }
        if n_fields != columns.len() {
            return Err(parse_err(line_no, format!("{expected}, found {n_fields}")));
        }
        let get = |c: Column| values[c as usize];
        let re = if has_re { get(Column::Re) } else { fixed_re };
        if has_re && re <= 0.0 {
            return Err(parse_err(
                line_no,
                format!("column 're': Reynolds number must be > 0, found {re}"),
            ));
        }
        let cd = get(Column::Cd);
        if cd < 0.0 {
            return Err(parse_err(
                line_no,
                format!("column 'cd': drag coefficient must be ≥ 0, found {cd}"),
            ));
        }

        let continues = groups.last().is_some_and(|g| g.polar.reynolds == re);
        if !continues {
            if let Some(earlier) = groups.iter().find(|g| g.polar.reynolds == re) {
                return Err(parse_err(
                    line_no,
                    format!(
                        "rows for Re = {re} appear again after other Re values (first block: \
                         lines {}..={}); the rows of one Reynolds number must be contiguous",
                        earlier.first_line, earlier.last_line
                    ),
                ));
            }
            groups.push(Group {
                polar: PolarAtRe {
                    reynolds: re,
                    alpha_rad: Vec::new(),
                    cl: Vec::new(),
                    cd: Vec::new(),
                    cm: Vec::new(),
                },
                first_line: line_no,
                last_line: line_no,
            });
        }
        let Some(group) = groups.last_mut() else {
            continue; // unreachable: a group was just ensured
        };
        let alpha_deg = get(Column::AlphaDeg);
        if let Some(m) = super::alpha_out_of_range(alpha_deg) {
            return Err(parse_err(line_no, format!("column 'alpha_deg': {m}")));
        }
        let alpha_rad = alpha_deg.to_radians();
        if let Some(&prev_rad) = group.polar.alpha_rad.last() {
            if alpha_rad <= prev_rad {
                return Err(parse_err(
                    line_no,
                    format!(
                        "column 'alpha_deg': {alpha_deg} does not increase on the previous \
                         row ({}); angles must be strictly increasing within one polar",
                        prev_rad.to_degrees()
                    ),
                ));
            }
        }
        group.polar.alpha_rad.push(alpha_rad);
        group.polar.cl.push(get(Column::Cl));
        group.polar.cd.push(cd);
        group.polar.cm.push(if columns.contains(&Column::Cm) {
            get(Column::Cm)
        } else {
            0.0
        });
        group.last_line = line_no;
    }

    if groups.is_empty() {
        return Err(parse_err(
            header_line,
            "header row is not followed by any data rows".to_string(),
        ));
    }
    Ok(groups.into_iter().map(|g| g.polar).collect())
}

/// Reads and parses a polar CSV file (see [`parse_polars`]); errors name the path.
pub fn load_polars(path: &Path, reynolds: Option<f64>) -> Result<Vec<PolarAtRe>, AirfoilError> {
    let source_name = path.display().to_string();
    match super::read_text(path) {
        Ok(text) => parse_polars(&text, &source_name, reynolds),
        Err(e) => Err(AirfoilError::Invalid {
            source_name,
            message: format!("cannot read airfoil file: {e}"),
        }),
    }
}

/// Writes polars in this format, one row per point, with a `re` column (so the file
/// reads back with `reynolds = None`) and `comments` as `#` lines first (each line of
/// each comment prefixed by `# `).
///
/// Numbers use Rust's shortest round-trip formatting, so cl, cd, cm and Re read back
/// bit-exactly and α within one rounding of the degree/radian conversions.
pub fn write_csv(polars: &[PolarAtRe], comments: &[&str]) -> String {
    use std::fmt::Write as _;
    let mut out = String::new();
    for comment in comments {
        for line in comment.lines() {
            let _ = writeln!(out, "# {line}");
        }
    }
    out.push_str("re,alpha_deg,cl,cd,cm\n");
    for p in polars {
        for i in 0..p.alpha_rad.len() {
            let value = |v: &[f64]| v.get(i).copied().unwrap_or(0.0);
            let _ = writeln!(
                out,
                "{},{},{},{},{}",
                p.reynolds,
                p.alpha_rad[i].to_degrees(),
                value(&p.cl),
                value(&p.cd),
                value(&p.cm)
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::table::AirfoilTable;
    use super::*;

    fn parse_error(err: AirfoilError) -> (usize, String) {
        match err {
            AirfoilError::Parse { line, message, .. } => (line, message),
            other => panic!("expected Parse, got {other:?}"),
        }
    }

    fn invalid_message(err: AirfoilError) -> String {
        match err {
            AirfoilError::Invalid { message, .. } => message,
            other => panic!("expected Invalid, got {other:?}"),
        }
    }

    #[test]
    fn inline_round_trip() {
        let text = "\u{feff}# provenance: test data\r\n\
                    \r\n\
                    \x20 Cd , ALPHA_DEG,cl , cm \r\n\
                    0.01, -180, 0.0, 0.0\r\n\
                    # a comment between rows\r\n\
                    0.02, 0, 0.5, -0.05\r\n\
                    \r\n\
                    0.01, 180, 0.0, 0.0\r\n";
        let polars = parse_polars(text, "inline", Some(2.5e5)).unwrap();
        assert_eq!(polars.len(), 1);
        let p = &polars[0];
        assert_eq!(p.reynolds, 2.5e5);
        assert_eq!(
            p.alpha_rad,
            vec![-std::f64::consts::PI, 0.0, std::f64::consts::PI]
        );
        assert_eq!(p.cl, vec![0.0, 0.5, 0.0]);
        assert_eq!(p.cd, vec![0.01, 0.02, 0.01]);
        assert_eq!(p.cm, vec![0.0, -0.05, 0.0]);

        let table = AirfoilTable::new("inline", polars, false).unwrap();
        let c = table.coefficients(0.0, 1.0);
        assert_eq!((c.cl, c.cd, c.cm), (0.5, 0.02, -0.05));
    }

    #[test]
    fn cm_defaults_to_zero() {
        let text = "alpha_deg,cl,cd\n0,0,0.01\n90,0.1,1.2\n180,0,0.02\n";
        let p = &parse_polars(text, "s", Some(1e5)).unwrap()[0];
        assert_eq!(p.cm, vec![0.0; 3]);
        assert!((p.alpha_rad[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn groups_by_re_column() {
        let text = "re,alpha_deg,cl,cd\n\
                    1e6,0,0,0.01\n\
                    1e6,180,0,0.02\n\
                    # lower Re\n\
                    100000,0,0,0.03\n\
                    100000,90,0.2,1.1\n\
                    100000,180,0,0.04\n";
        let polars = parse_polars(text, "g", None).unwrap();
        assert_eq!(polars.len(), 2);
        assert_eq!(polars[0].reynolds, 1e6);
        assert_eq!(polars[0].alpha_rad.len(), 2);
        assert_eq!(polars[1].reynolds, 1e5);
        assert_eq!(polars[1].cd, vec![0.03, 1.1, 0.04]);
        let table = AirfoilTable::new("g", polars, true).unwrap();
        assert_eq!(table.reynolds_range(), (1e5, 1e6));
    }

    #[test]
    fn re_rows_must_be_contiguous() {
        let text = "alpha_deg,cl,cd,re\n0,0,0.01,1e5\n180,0,0.01,1e5\n0,0,0.01,2e5\n\
                    180,0,0.01,2e5\n90,0,0.01,1e5\n";
        let (line, msg) = parse_error(parse_polars(text, "c", None).unwrap_err());
        assert_eq!(line, 6);
        assert!(
            msg.contains("contiguous") && msg.contains("lines 2..=3"),
            "{msg}"
        );
    }

    #[test]
    fn reynolds_argument_rules() {
        let msg = invalid_message(parse_polars("alpha_deg,cl,cd\n0,0,0\n", "r", None).unwrap_err());
        assert!(msg.contains("`re`") && msg.contains("config key"), "{msg}");
        let msg = invalid_message(
            parse_polars("alpha_deg,cl,cd,re\n0,0,0,1e5\n", "r", Some(1e5)).unwrap_err(),
        );
        assert!(msg.contains("ambiguous"), "{msg}");
        let msg =
            invalid_message(parse_polars("alpha_deg,cl,cd\n0,0,0\n", "r", Some(-1.0)).unwrap_err());
        assert!(msg.contains("> 0"), "{msg}");
    }

    #[test]
    fn parse_errors_carry_line_numbers() {
        let cases: &[(&str, usize, &str)] = &[
            (
                "# c\nalpha_deg,cl\n0,0\n",
                2,
                "missing required column 'cd' in header",
            ),
            ("alpha_deg,cl,cd,alpha\n", 1, "unknown column 'alpha'"),
            ("alpha_deg,cl,cd,CL\n", 1, "column 'cl' appears twice"),
            (
                "alpha_deg,cl,cd,cm\n0,0,0.01,0\n\n5,0.5,0.01\n",
                4,
                "expected 4 comma-separated numbers (alpha_deg, cl, cd, cm), found 3",
            ),
            (
                "alpha_deg,cl,cd\n0,0,0.01,7\n",
                2,
                "expected 3 comma-separated numbers (alpha_deg, cl, cd), found 4",
            ),
            (
                "alpha_deg,cl,cd\n0,0,abc\n",
                2,
                "column 'cd': 'abc' is not a number",
            ),
            (
                "alpha_deg,cl,cd\n0,,0.1\n",
                2,
                "column 'cl': '' is not a number",
            ),
            ("alpha_deg,cl,cd\n0,inf,0.1\n", 2, "not a finite number"),
            (
                "alpha_deg,cl,cd\n-1e25,0,0.01\n0,0,0.01\n",
                2,
                "α = -1e25° is outside −180° … 180°",
            ),
            (
                "alpha_deg,cl,cd\n0,0,0.01\n180.5,0,0.01\n",
                3,
                "outside −180° … 180°",
            ),
            ("alpha_deg,cl,cd\n0,0,0.1\n3,0,-0.1\n", 3, "must be ≥ 0"),
            (
                "alpha_deg,cl,cd\n0,0,0.1\n3,0,0.1\n3,0,0.1\n",
                4,
                "strictly increasing",
            ),
            (
                "# only\n\nalpha_deg,cl,cd\n# none\n",
                3,
                "not followed by any data",
            ),
            ("# just a comment\n\n", 2, "expected a header row"),
            ("", 1, "expected a header row"),
        ];
        for &(text, line, needle) in cases {
            let err = parse_polars(text, "case", Some(1e5)).unwrap_err();
            assert!(err.to_string().starts_with("case: line "), "{err}");
            let (got_line, msg) = parse_error(err);
            assert_eq!(got_line, line, "{text:?}: {msg}");
            assert!(msg.contains(needle), "{text:?}: {msg}");
        }
        let (line, msg) =
            parse_error(parse_polars("re,alpha_deg,cl,cd\n0,0,0,0\n", "case", None).unwrap_err());
        assert_eq!(line, 2);
        assert!(msg.contains("column 're'"), "{msg}");
    }

    #[test]
    fn write_csv_round_trip() {
        let polars = vec![
            PolarAtRe {
                reynolds: 3.6e5,
                alpha_rad: vec![-std::f64::consts::PI, -0.1, 0.0, 0.2, std::f64::consts::PI],
                cl: vec![0.0, -0.61234567891, 0.0, 1.2e-3, 0.0],
                cd: vec![0.025, 0.011, 0.0081, 0.0123456789, 0.025],
                cm: vec![0.0, 0.01, 0.0, -0.02, 0.0],
            },
            PolarAtRe {
                reynolds: 1e7,
                alpha_rad: vec![-std::f64::consts::PI, 1.0, std::f64::consts::PI],
                cl: vec![0.0, 1.1, 0.0],
                cd: vec![0.02, 1.4, 0.02],
                cm: vec![0.0, -0.3, 0.0],
            },
        ];
        let text = write_csv(&polars, &["provenance: test\nsecond line"]);
        assert!(text.starts_with("# provenance: test\n# second line\nre,alpha_deg,cl,cd,cm\n"));
        let back = parse_polars(&text, "rt", None).unwrap();
        assert_eq!(back.len(), 2);
        for (a, b) in polars.iter().zip(&back) {
            assert_eq!(a.reynolds, b.reynolds);
            assert_eq!((&a.cl, &a.cd, &a.cm), (&b.cl, &b.cd, &b.cm));
            for (x, y) in a.alpha_rad.iter().zip(&b.alpha_rad) {
                assert!((x - y).abs() < 1e-15, "{x} vs {y}");
            }
        }
        AirfoilTable::new("rt", back, false).unwrap();
    }

    #[test]
    fn missing_file_is_invalid_with_path() {
        let path = Path::new("/nonexistent/dir/polar.csv");
        let err = load_polars(path, Some(1e5)).unwrap_err();
        let text = err.to_string();
        assert!(
            text.starts_with("/nonexistent/dir/polar.csv: cannot read"),
            "{text}"
        );
        assert!(matches!(err, AirfoilError::Invalid { .. }));
    }

    #[test]
    fn sandia_files_load() {
        // The copies in the repository (tests/data), so this always runs.
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/sandia-sand80-2114");
        let path = dir.join("naca0015_Re360000.csv");
        let polars = load_polars(&path, Some(3.6e5)).unwrap();
        let table = AirfoilTable::new("naca0015", polars, true).unwrap();
        let p = &table.polars()[0];
        assert_eq!(p.alpha_rad.len(), 2 * 59 - 1);
        let deg = std::f64::consts::PI / 180.0;
        let c = table.coefficients(deg, 3.6e5);
        assert_eq!((c.cl, c.cd), (0.11, 0.0092));
        let c = table.coefficients(-deg, 3.6e5);
        assert_eq!((c.cl, c.cd), (-0.11, 0.0092));
        // Every Sandia file loads and builds as a mirrored multi-Re table.
        for section in ["naca0012", "naca0015"] {
            let mut polars = Vec::new();
            for re in [
                10_000, 20_000, 40_000, 80_000, 160_000, 360_000, 700_000, 1_000_000, 2_000_000,
                5_000_000, 10_000_000,
            ] {
                let path = dir.join(format!("{section}_Re{re}.csv"));
                if path.is_file() {
                    polars.extend(load_polars(&path, Some(re as f64)).unwrap());
                }
            }
            let table = AirfoilTable::new(section, polars, true).unwrap();
            let c = table.coefficients(0.3, 5e5);
            assert!(c.cl > 0.0 && c.cd > 0.0);
        }
    }
}
