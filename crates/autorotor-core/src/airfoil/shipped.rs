//! The airfoil polars shipped with autorotor, compiled in (no files needed at run time).
//!
//! | name | section |
//! |---|---|
//! | `naca0012` | NACA 0012 |
//! | `naca0015` | NACA 0015 |
//! | `goe429` | Göttingen 429 (the 6 ft model rotor's and the PCA-2's section) |
//!
//! Each is a 360° table at Re = 5·10⁴, 10⁵, 2·10⁵, 3.6·10⁵, 7·10⁵, 10⁶, 2·10⁶, 5·10⁶,
//! 10⁷: NeuralFoil in attached flow (±25°, 0.5° steps), the
//! [`extend`](super::extend) model beyond (1° steps). The files are
//! `crates/autorotor-core/data/airfoils/<name>.csv`, written by
//! `tools/polars/generate.py`; their `#` header ([`provenance`]) records the generator,
//! package versions, settings and the stall angles found.
//!
//! Names are matched case-insensitively, ignoring blanks, `-`, `_` and `.`; `goe429`
//! also answers to `goettingen429`, `gottingen429` and `göttingen429`.

use std::sync::OnceLock;

use super::csv::parse_polars;
use super::table::{AirfoilTable, PolarAtRe};
use super::{AirfoilError, Section};

struct Shipped {
    name: &'static str,
    title: &'static str,
    aliases: &'static [&'static str],
    csv: &'static str,
}

const SHIPPED: [Shipped; 3] = [
    Shipped {
        name: "naca0012",
        title: "NACA 0012",
        aliases: &[],
        csv: include_str!("../../data/airfoils/naca0012.csv"),
    },
    Shipped {
        name: "naca0015",
        title: "NACA 0015",
        aliases: &[],
        csv: include_str!("../../data/airfoils/naca0015.csv"),
    },
    Shipped {
        name: "goe429",
        title: "Göttingen 429",
        aliases: &["goettingen429", "gottingen429", "göttingen429"],
        csv: include_str!("../../data/airfoils/goe429.csv"),
    },
];

const NAMES: [&str; 3] = [SHIPPED[0].name, SHIPPED[1].name, SHIPPED[2].name];

static TABLES: [OnceLock<Result<AirfoilTable, AirfoilError>>; 3] =
    [OnceLock::new(), OnceLock::new(), OnceLock::new()];

fn index(name: &str) -> Option<usize> {
    let key: String = name
        .chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_' | '.'))
        .flat_map(char::to_lowercase)
        .collect();
    SHIPPED
        .iter()
        .position(|s| s.name == key || s.aliases.contains(&key.as_str()))
}

/// The shipped sections' canonical names.
pub fn names() -> &'static [&'static str] {
    &NAMES
}

/// The canonical name for `name` (or an alias), if shipped.
pub fn canonical_name(name: &str) -> Option<&'static str> {
    index(name).map(|i| SHIPPED[i].name)
}

/// A human-readable section title, e.g. "Göttingen 429".
pub fn title(name: &str) -> Option<&'static str> {
    index(name).map(|i| SHIPPED[i].title)
}

/// The 360° multi-Re table of a shipped section (parsed once, then cloned); None when
/// `name` is not shipped.
pub fn table(name: &str) -> Option<Result<AirfoilTable, AirfoilError>> {
    let i = index(name)?;
    let cached = TABLES[i].get_or_init(|| {
        let s = &SHIPPED[i];
        let polars = parse_polars(s.csv, &source_name(s), None)?;
        AirfoilTable::new(s.name, polars, false)
    });
    Some(cached.clone())
}

/// [`table`] as an engine [`Section`].
pub fn section(name: &str) -> Option<Result<Section, AirfoilError>> {
    table(name).map(|t| t.map(Section::Table))
}

/// The polars of a shipped section (α in rad), one per Reynolds number, ascending.
pub fn polars(name: &str) -> Option<Result<Vec<PolarAtRe>, AirfoilError>> {
    table(name).map(|t| t.map(|t| t.polars().to_vec()))
}

/// The `#` header of the shipped CSV (generator, versions, settings, stall angles), as
/// written (with the `# ` prefixes).
pub fn provenance(name: &str) -> Option<&'static str> {
    let csv = index(name).map(|i| SHIPPED[i].csv)?;
    let mut end = 0;
    for line in csv.split_inclusive('\n') {
        if !line.starts_with('#') {
            break;
        }
        end += line.len();
    }
    Some(&csv[..end])
}

/// The shipped CSV text (the project's CSV format with a `re` column).
pub fn csv_text(name: &str) -> Option<&'static str> {
    index(name).map(|i| SHIPPED[i].csv)
}

fn source_name(s: &Shipped) -> String {
    format!("shipped airfoil {} (data/airfoils/{}.csv)", s.name, s.name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_aliases_and_provenance() {
        assert_eq!(names(), &["naca0012", "naca0015", "goe429"]);
        for (alias, name) in [
            ("NACA 0012", "naca0012"),
            ("naca-0015", "naca0015"),
            ("GOE429", "goe429"),
            ("Göttingen 429", "goe429"),
            ("goettingen_429", "goe429"),
        ] {
            assert_eq!(canonical_name(alias), Some(name), "{alias}");
        }
        assert!(canonical_name("naca0018").is_none());
        assert!(table("clark-y").is_none());
        assert_eq!(title("goe429"), Some("Göttingen 429"));
        for name in names() {
            let p = provenance(name).unwrap();
            assert!(p.lines().all(|l| l.starts_with('#')), "{name}");
            for needle in [
                "neuralfoil",
                "aerosandbox",
                "Viterna",
                "cd_max=2",
                "n_crit=9",
            ] {
                assert!(p.contains(needle), "{name}: {needle}");
            }
            assert!(csv_text(name).unwrap().starts_with(p));
        }
    }
}
