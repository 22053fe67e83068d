//! The airfoil polars shipped with autorotor, compiled in (no files needed at run time);
//! surface states and low Reynolds numbers: docs/theory.md §15.
//!
//! | name | section |
//! |---|---|
//! | `naca0012` | NACA 0012 |
//! | `naca0015` | NACA 0015 |
//! | `goe429` | Göttingen 429 (the 6 ft model rotor's and the PCA-2's section) |
//! | `naca8h12` | NACA 8-H-12 (cambered ≈ 3.5 %, the usual section of two-blade gyroplane rotors; the `autogyro-8m4` preset's) |
//!
//! Each in two surface states ([`Surface`]):
//!
//! - **smooth** (`<name>.csv`): free transition (e⁹, n_crit = 9), the state of a polished
//!   wind-tunnel section; c_d,min ≈ 0.005–0.006 at Re 2·10⁶.
//! - **rough** (`<name>_rough.csv`): transition fixed at 5 % chord on both surfaces,
//!   standing for NACA "standard roughness" and for eroded, painted or fabric-and-wood
//!   blades; c_d,min ≈ 0.0095–0.0104 at Re 2·10⁶. A trip only: it raises the drag toward
//!   the standard-roughness values (10–25 % short of them at Re 3–6·10⁶) but does not
//!   lower c_l,max as grit does (see `tools/polars/README.md`).
//!
//! Each is a 360° table at Re = 10⁴, 2·10⁴, 3·10⁴, 4·10⁴, 5·10⁴, 10⁵, 2·10⁵, 3.6·10⁵, 7·10⁵,
//! 10⁶, 2·10⁶, 5·10⁶, 10⁷: NeuralFoil in attached flow (±25°, 0.5° steps), the
//! [`extend`](super::extend) model beyond (1° steps). The files are
//! `crates/autorotor-core/data/airfoils/<name>[_rough].csv`, written by
//! `tools/polars/generate.py`; their `#` header ([`provenance_with`]) records the
//! generator, package versions, settings (surface state, trip location), the stall angles
//! found and NeuralFoil's analysis confidence.
//!
//! The name-only functions ([`table`], [`section`], [`polars`], [`provenance`],
//! [`csv_text`]) mean the smooth surface; the `_with` variants take a [`Surface`].
//! Names are matched case-insensitively, ignoring blanks, `-`, `_` and `.`; `goe429`
//! also answers to `goettingen429`, `gottingen429` and `göttingen429`, `naca8h12` to
//! `n8h12` (the UIUC file name) and `8h12`. [`parse_spec`]
//! reads `name` or `name:surface` (e.g. `naca0012:rough`).

use std::fmt;
use std::sync::OnceLock;

use super::csv::parse_polars;
use super::table::{AirfoilTable, PolarAtRe};
use super::{AirfoilError, Section};
use crate::names::Named;

/// The surface state of a shipped section's polars.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Surface {
    /// Smooth surface, free transition (e⁹ criterion, n_crit = 9).
    #[default]
    Smooth,
    /// Transition fixed at 5 % chord on both surfaces: the NACA "standard roughness"
    /// state, and that of eroded, painted or fabric-and-wood blades.
    Rough,
}

// The names used in configuration files and on the command line.
crate::names::impl_named!(Surface {
    Smooth => "smooth",
    Rough => "rough",
});

impl Surface {
    /// Both states, smooth first.
    pub const ALL: [Surface; 2] = [Surface::Smooth, Surface::Rough];

    /// The state named `name` as a command line may write it (`"smooth"` or
    /// `"rough"`, case-insensitive, blanks around ignored); configuration
    /// files take the exact [`Named::from_name`].
    pub fn parse(name: &str) -> Option<Surface> {
        Surface::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name.trim()))
    }

    fn index(self) -> usize {
        match self {
            Surface::Smooth => 0,
            Surface::Rough => 1,
        }
    }
}

impl fmt::Display for Surface {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

struct Shipped {
    name: &'static str,
    title: &'static str,
    aliases: &'static [&'static str],
    /// The CSV text by [`Surface`]: smooth, rough.
    csv: [&'static str; 2],
}

const SHIPPED: [Shipped; 4] = [
    Shipped {
        name: "naca0012",
        title: "NACA 0012",
        aliases: &[],
        csv: [
            include_str!("../../data/airfoils/naca0012.csv"),
            include_str!("../../data/airfoils/naca0012_rough.csv"),
        ],
    },
    Shipped {
        name: "naca0015",
        title: "NACA 0015",
        aliases: &[],
        csv: [
            include_str!("../../data/airfoils/naca0015.csv"),
            include_str!("../../data/airfoils/naca0015_rough.csv"),
        ],
    },
    Shipped {
        name: "goe429",
        title: "Göttingen 429",
        aliases: &["goettingen429", "gottingen429", "göttingen429"],
        csv: [
            include_str!("../../data/airfoils/goe429.csv"),
            include_str!("../../data/airfoils/goe429_rough.csv"),
        ],
    },
    Shipped {
        name: "naca8h12",
        title: "NACA 8-H-12",
        aliases: &["n8h12", "8h12"],
        csv: [
            include_str!("../../data/airfoils/naca8h12.csv"),
            include_str!("../../data/airfoils/naca8h12_rough.csv"),
        ],
    },
];

const NAMES: [&str; 4] = [
    SHIPPED[0].name,
    SHIPPED[1].name,
    SHIPPED[2].name,
    SHIPPED[3].name,
];

type Cache = OnceLock<Result<AirfoilTable, AirfoilError>>;

#[allow(clippy::declare_interior_mutable_const)]
const EMPTY: Cache = OnceLock::new();
#[allow(clippy::declare_interior_mutable_const)]
const UNPARSED: [Cache; 2] = [EMPTY; 2];

/// Parsed tables by section and [`Surface`].
static TABLES: [[Cache; 2]; 4] = [UNPARSED; 4];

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

/// A section and surface written `name` or `name:surface` (e.g. `naca0012:rough`;
/// without a surface, smooth): the canonical name and the surface, if shipped.
pub fn parse_spec(spec: &str) -> Option<(&'static str, Surface)> {
    let (name, surface) = match spec.rsplit_once(':') {
        Some((n, s)) => (n, Surface::parse(s)?),
        None => (spec, Surface::Smooth),
    };
    canonical_name(name).map(|n| (n, surface))
}

/// A human-readable section title, e.g. "Göttingen 429".
pub fn title(name: &str) -> Option<&'static str> {
    index(name).map(|i| SHIPPED[i].title)
}

/// The 360° multi-Re table of a shipped section, smooth surface (parsed once, then
/// cloned); None when `name` is not shipped.
pub fn table(name: &str) -> Option<Result<AirfoilTable, AirfoilError>> {
    table_with(name, Surface::Smooth)
}

/// The 360° multi-Re table of a shipped section in the given surface state (parsed
/// once, then cloned); None when `name` is not shipped.
pub fn table_with(name: &str, surface: Surface) -> Option<Result<AirfoilTable, AirfoilError>> {
    let i = index(name)?;
    let cached = TABLES[i][surface.index()].get_or_init(|| {
        let s = &SHIPPED[i];
        let polars = parse_polars(s.csv[surface.index()], &source_name(s, surface), None)?;
        match surface {
            Surface::Smooth => AirfoilTable::new(s.name, polars, false),
            Surface::Rough => AirfoilTable::new(format!("{}:rough", s.name), polars, false),
        }
    });
    Some(cached.clone())
}

/// [`table`] as an engine [`Section`] (smooth surface).
pub fn section(name: &str) -> Option<Result<Section, AirfoilError>> {
    section_with(name, Surface::Smooth)
}

/// [`table_with`] as an engine [`Section`].
pub fn section_with(name: &str, surface: Surface) -> Option<Result<Section, AirfoilError>> {
    table_with(name, surface).map(|t| t.map(Section::Table))
}

/// The polars of a shipped section, smooth surface (α in rad), one per Reynolds number,
/// ascending.
pub fn polars(name: &str) -> Option<Result<Vec<PolarAtRe>, AirfoilError>> {
    polars_with(name, Surface::Smooth)
}

/// The polars of a shipped section in the given surface state (α in rad), one per
/// Reynolds number, ascending.
pub fn polars_with(name: &str, surface: Surface) -> Option<Result<Vec<PolarAtRe>, AirfoilError>> {
    table_with(name, surface).map(|t| t.map(|t| t.polars().to_vec()))
}

/// The `#` header of the shipped smooth-surface CSV (generator, versions, settings,
/// stall angles), as written (with the `# ` prefixes).
pub fn provenance(name: &str) -> Option<&'static str> {
    provenance_with(name, Surface::Smooth)
}

/// The `#` header of the shipped CSV in the given surface state.
pub fn provenance_with(name: &str, surface: Surface) -> Option<&'static str> {
    let csv = csv_text_with(name, surface)?;
    let mut end = 0;
    for line in csv.split_inclusive('\n') {
        if !line.starts_with('#') {
            break;
        }
        end += line.len();
    }
    Some(&csv[..end])
}

/// The shipped smooth-surface CSV text (the project's CSV format with a `re` column).
pub fn csv_text(name: &str) -> Option<&'static str> {
    csv_text_with(name, Surface::Smooth)
}

/// The shipped CSV text in the given surface state.
pub fn csv_text_with(name: &str, surface: Surface) -> Option<&'static str> {
    index(name).map(|i| SHIPPED[i].csv[surface.index()])
}

/// The data file's name, e.g. `naca0012.csv`, `naca0012_rough.csv`.
pub fn file_name(name: &str, surface: Surface) -> Option<String> {
    index(name).map(|i| file_of(&SHIPPED[i], surface))
}

fn file_of(s: &Shipped, surface: Surface) -> String {
    match surface {
        Surface::Smooth => format!("{}.csv", s.name),
        Surface::Rough => format!("{}_rough.csv", s.name),
    }
}

fn source_name(s: &Shipped, surface: Surface) -> String {
    format!(
        "shipped airfoil {} ({surface}; data/airfoils/{})",
        s.name,
        file_of(s, surface)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_aliases_and_provenance() {
        assert_eq!(names(), &["naca0012", "naca0015", "goe429", "naca8h12"]);
        for (alias, name) in [
            ("NACA 0012", "naca0012"),
            ("naca-0015", "naca0015"),
            ("GOE429", "goe429"),
            ("Göttingen 429", "goe429"),
            ("goettingen_429", "goe429"),
            ("NACA 8-H-12", "naca8h12"),
            ("n8h12", "naca8h12"),
            ("8H12", "naca8h12"),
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
            assert!(p.contains("(free transition)") && p.contains("smooth surface"));
            let r = provenance_with(name, Surface::Rough).unwrap();
            assert!(r.contains("xtr_upper=xtr_lower=0.05") && r.contains("rough surface"));
            assert!(csv_text_with(name, Surface::Rough).unwrap().starts_with(r));
            assert_ne!(p, r);
        }
    }

    #[test]
    fn surfaces_and_specs() {
        assert_eq!(Surface::default(), Surface::Smooth);
        for s in Surface::ALL {
            assert_eq!(Surface::parse(s.name()), Some(s));
            assert_eq!(Surface::parse(&s.name().to_uppercase()), Some(s));
        }
        assert_eq!(Surface::parse("tripped"), None);
        assert_eq!(parse_spec("NACA 0012"), Some(("naca0012", Surface::Smooth)));
        assert_eq!(parse_spec("goe429:rough"), Some(("goe429", Surface::Rough)));
        assert_eq!(
            parse_spec("naca0015:smooth"),
            Some(("naca0015", Surface::Smooth))
        );
        assert_eq!(parse_spec("naca0015:wet"), None);
        assert_eq!(parse_spec("clarky:rough"), None);
        assert_eq!(
            file_name("naca0012", Surface::Rough).unwrap(),
            "naca0012_rough.csv"
        );
        let (s, r) = (
            table("naca0012").unwrap().unwrap(),
            table_with("naca0012", Surface::Rough).unwrap().unwrap(),
        );
        assert_eq!(s.name(), "naca0012");
        assert_eq!(r.name(), "naca0012:rough");
        // Rough: more drag at zero lift in the turbulent range.
        assert!(r.coefficients(0.0, 2e6).cd > 1.5 * s.coefficients(0.0, 2e6).cd);
    }
}
