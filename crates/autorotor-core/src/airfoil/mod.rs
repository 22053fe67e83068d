//! Airfoil section data: lift, drag and moment coefficients over the full
//! 360° range of angle of attack, as functions of α and the element Reynolds
//! number $Re = U c/\nu$ (docs/theory.md §5).
//!
//! Two section models:
//! - [`table::AirfoilTable`]: tabulated 360° polars at one or more Reynolds
//!   numbers, linear in α and in ln Re (loaded from CSV by [`csv`]).
//! - [`parametric::ParametricAirfoil`]: linear lift to a stall angle, a
//!   quadratic drag polar, flat-plate beyond stall (the fallback when no table
//!   is given, and the section of docs/theory.md §12).
//!
//! Data: [`shipped`] polars (NACA 0012, NACA 0015, Göttingen 429; Re 10⁴–10⁷, smooth
//! and rough [`Surface`], compiled in); readers for our [`csv`] (and [`csv::write_csv`]), [`c81`],
//! [`xfoil`] and OpenFAST [`aerodyn`] files, recognised and read through one
//! registry ([`io`]: the configuration and the CLI alike); [`extend`] turns an attached-flow
//! polar into the 360° one a table needs.
//!
//! Angle of attack convention: α in (−π, π], positive nose-up relative to the
//! local wind; |α| near π is reverse flow (trailing edge first).

pub mod aerodyn;
pub mod c81;
pub mod csv;
pub mod extend;
pub mod io;
pub mod parametric;
pub mod shipped;
pub mod table;
pub mod xfoil;

pub use extend::{extend_to_360, ExtensionOptions};

use crate::aero::CHUNK;
use crate::model::units::wrap_pi;
pub use parametric::ParametricAirfoil;
pub use shipped::Surface;
use std::f64::consts::PI;
use std::sync::Arc;
pub use table::{AirfoilTable, PolarAtRe};

/// The largest airfoil file read (16 MiB): a dense 360° table at 0.1° steps
/// and a dozen Reynolds numbers is under 1 MiB, so this leaves room for any
/// real polar while keeping a mistaken path (a log, an image, `/dev/zero`)
/// from taking unbounded memory and time.
pub const MAX_FILE_BYTES: u64 = 16 * crate::textfile::MIB;

/// The largest |α| (degrees) a polar file may give: the tables cover one
/// turn, −180° to 180°; anything beyond is a typo or a unit mix-up (radians
/// are not degrees, but 1e16° is neither).
pub const MAX_ALPHA_DEG: f64 = 180.0;

/// Read an airfoil file (capped at [`MAX_FILE_BYTES`], regular files only).
pub fn read_text(path: &std::path::Path) -> std::io::Result<String> {
    crate::textfile::read_capped(path, MAX_FILE_BYTES)
}

/// `None` when `alpha_deg` is within ±[`MAX_ALPHA_DEG`]; else the message
/// for the row that gives it.
pub fn alpha_out_of_range(alpha_deg: f64) -> Option<String> {
    (alpha_deg.abs() > MAX_ALPHA_DEG).then(|| {
        // A huge value as written in scientific notation, not its 26 digits.
        let shown = if alpha_deg.abs() < 1e6 {
            format!("{alpha_deg}")
        } else {
            format!("{alpha_deg:e}")
        };
        format!(
            "α = {shown}° is outside −180° … 180° (the angle of attack in degrees; \
             a polar covers at most one turn)"
        )
    })
}

/// Section coefficients at one angle of attack and Reynolds number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// Lift coefficient $c_l$ (normal to the local wind), –.
    pub cl: f64,
    /// Drag coefficient $c_d$ (along the local wind), –.
    pub cd: f64,
    /// Pitching-moment coefficient $c_m$ as tabulated (0 for the parametric
    /// section; not used by the blade-element loads), –.
    pub cm: f64,
}

/// Why airfoil data could not be used.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum AirfoilError {
    /// A file or text could not be parsed at a given line.
    #[error("{source_name}: line {line}: {message}")]
    Parse {
        /// The file or source named in the message.
        source_name: String,
        /// 1-based line number of the error.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The data were read but cannot form a valid section.
    #[error("{source_name}: {message}")]
    Invalid {
        /// The file or source named in the message.
        source_name: String,
        /// What is wrong.
        message: String,
    },
}

/// An angle of attack $\alpha = \theta + \phi$ at a blade element, with what
/// is needed to form $\sin\alpha$, $\cos\alpha$ without trigonometric calls
/// (parametric post-stall models need them; tables do not).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleOfAttack {
    /// α, rad, any finite angle (wrapped by the section).
    pub rad: f64,
    /// Sine of the blade pitch θ (collective plus twist).
    pub sin_pitch: f64,
    /// Cosine of the blade pitch θ (see [`AngleOfAttack::sin_pitch`]).
    pub cos_pitch: f64,
    /// Tangential velocity $U_T$ (meeting the leading edge), m/s; with
    /// [`AngleOfAttack::u_p`] it gives the inflow angle φ = atan2(U_P, U_T).
    pub u_t: f64,
    /// Perpendicular velocity $U_P$ (up through the blade), m/s.
    pub u_p: f64,
    /// Chordwise wind speed $U = \sqrt{U_T^2+U_P^2}$, m/s.
    pub u: f64,
}

impl AngleOfAttack {
    /// From the angle alone (pitch α, inflow angle 0).
    pub fn new(rad: f64) -> Self {
        let (sin_pitch, cos_pitch) = rad.sin_cos();
        AngleOfAttack {
            rad,
            sin_pitch,
            cos_pitch,
            u_t: 1.0,
            u_p: 0.0,
            u: 1.0,
        }
    }

    /// (sin α, cos α) by angle addition, sin φ = U_P/U, cos φ = U_T/U.
    #[inline]
    pub fn sin_cos(&self) -> (f64, f64) {
        let inv_u = 1.0 / self.u;
        let (s, c) = (self.u_p * inv_u, self.u_t * inv_u);
        (
            self.sin_pitch * c + self.cos_pitch * s,
            self.cos_pitch * c - self.sin_pitch * s,
        )
    }
}

/// The angles of attack of a chunk of [`CHUNK`] blade elements with their
/// sines and cosines: the blade-element loop's form of [`AngleOfAttack`],
/// one array per quantity.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ChunkAngles {
    /// α, rad, any finite angles (wrapped by the section).
    pub rad: [f64; CHUNK],
    /// sin α, as [`AngleOfAttack::sin_cos`] forms it (0 where U = 0).
    pub sin: [f64; CHUNK],
    /// cos α, as [`AngleOfAttack::sin_cos`] forms it (0 where U = 0).
    pub cos: [f64; CHUNK],
}

impl ChunkAngles {
    /// The angles wrapped into (−π, π] as [`wrap_pi`] does; one branch per
    /// chunk, as they are almost always inside already.
    #[inline(always)]
    pub fn wrapped_rad(&self) -> [f64; CHUNK] {
        let mut a = self.rad;
        if a.iter().any(|&x| !(x > -PI && x <= PI)) {
            a = a.map(wrap_pi);
        }
        a
    }
}

/// A blade section: tabulated, parametric, or the user's own. An enum, so
/// the hot loop dispatches the shipped kinds statically; [`Section::Custom`]
/// is the escape hatch for any other section model.
#[derive(Clone, Debug)]
pub enum Section {
    /// Linear lift to stall, quadratic drag, flat plate beyond ([`ParametricAirfoil`]).
    Parametric(ParametricAirfoil),
    /// Tabulated 360° polars, interpolated in α and ln Re ([`AirfoilTable`]).
    Table(AirfoilTable),
    /// A user-supplied section model ([`SectionModel`]): a fitted polar, a
    /// model of a damaged or iced blade, another code's airfoil.
    Custom(Arc<dyn SectionModel>),
}

/// A section model of the user's own, for [`Section::Custom`]: the lift,
/// drag and moment coefficients at any angle of attack in (−π, π] (the
/// blade sees every angle: reverse flow, stall, flat plate) and Reynolds
/// number. It must return finite coefficients for finite inputs.
pub trait SectionModel: Send + Sync + std::fmt::Debug {
    /// Coefficients at angle of attack `alpha_rad` (wrapped to (−π, π]) and
    /// Reynolds number `reynolds`.
    fn coefficients(&self, alpha_rad: f64, reynolds: f64) -> Coefficients;

    /// A short description for reports (default: "custom section").
    fn describe(&self) -> String {
        "custom section".into()
    }

    /// Whether the coefficients depend on the Reynolds number (default: yes).
    fn uses_reynolds(&self) -> bool {
        true
    }
}

/// A section with a constant added to its drag coefficient
/// ([`Section::with_drag_offset`] of a [`Section::Custom`]).
#[derive(Debug)]
struct DragOffset {
    inner: Arc<dyn SectionModel>,
    delta_cd: f64,
}

impl SectionModel for DragOffset {
    fn coefficients(&self, alpha_rad: f64, reynolds: f64) -> Coefficients {
        let c = self.inner.coefficients(alpha_rad, reynolds);
        Coefficients {
            cd: c.cd + self.delta_cd,
            ..c
        }
    }

    fn describe(&self) -> String {
        format!("{} + Δc_d {}", self.inner.describe(), self.delta_cd)
    }

    fn uses_reynolds(&self) -> bool {
        self.inner.uses_reynolds()
    }
}

impl Section {
    /// Coefficients at angle of attack `alpha_rad` (any finite angle; wrapped
    /// to (−π, π]) and Reynolds number `reynolds`.
    #[inline]
    pub fn coefficients(&self, alpha_rad: f64, reynolds: f64) -> Coefficients {
        self.coefficients_at(&AngleOfAttack::new(alpha_rad), reynolds)
    }

    /// As [`Section::coefficients`], with sin α and cos α supplied (hot path).
    #[inline]
    pub fn coefficients_at(&self, alpha: &AngleOfAttack, reynolds: f64) -> Coefficients {
        match self {
            Section::Parametric(p) => p.coefficients_at(alpha),
            Section::Table(t) => t.coefficients(alpha.rad, reynolds),
            Section::Custom(c) => c.coefficients(alpha.rad, reynolds),
        }
    }

    /// Lift and drag coefficients of a chunk of blade elements at angles
    /// `alpha` and Reynolds numbers `reynolds`: what
    /// [`Section::coefficients_at`] gives each (the hot loop's form).
    #[inline(always)]
    pub(crate) fn coefficients_chunk(
        &self,
        alpha: &ChunkAngles,
        reynolds: &[f64; CHUNK],
        cl: &mut [f64; CHUNK],
        cd: &mut [f64; CHUNK],
    ) {
        match self {
            Section::Parametric(p) => p.coefficients_chunk(alpha, cl, cd),
            Section::Table(t) => {
                for j in 0..CHUNK {
                    let c = t.lookup(alpha.rad[j], reynolds[j]);
                    (cl[j], cd[j]) = (c.cl, c.cd);
                }
            }
            Section::Custom(m) => {
                for j in 0..CHUNK {
                    let c = m.coefficients(alpha.rad[j], reynolds[j]);
                    (cl[j], cd[j]) = (c.cl, c.cd);
                }
            }
        }
    }

    /// The section with `delta_cd` added to its drag coefficient everywhere
    /// (for the parametric polar: to c_d0).
    pub fn with_drag_offset(&self, delta_cd: f64) -> Result<Section, AirfoilError> {
        Ok(match self {
            Section::Parametric(p) => {
                let mut p = *p;
                p.cd0 += delta_cd;
                Section::Parametric(p)
            }
            Section::Table(t) => Section::Table(t.with_drag_offset(delta_cd)?),
            Section::Custom(c) => {
                if !delta_cd.is_finite() {
                    return Err(AirfoilError::Invalid {
                        source_name: c.describe(),
                        message: format!("drag offset {delta_cd} is not finite"),
                    });
                }
                Section::Custom(Arc::new(DragOffset {
                    inner: Arc::clone(c),
                    delta_cd,
                }))
            }
        })
    }

    /// Whether the coefficients depend on the Reynolds number: false for the
    /// parametric section and for a table with a single polar.
    pub fn uses_reynolds(&self) -> bool {
        match self {
            Section::Parametric(_) => false,
            Section::Table(t) => t.polars().len() > 1,
            Section::Custom(c) => c.uses_reynolds(),
        }
    }

    /// A short human-readable description.
    pub fn describe(&self) -> String {
        match self {
            Section::Parametric(p) => format!(
                "parametric (a = {:.3}/rad, stall {:.1}°, cd0 = {:.4})",
                p.lift_slope_per_rad,
                p.stall_rad.to_degrees(),
                p.cd0
            ),
            Section::Table(t) => {
                let (lo, hi) = t.reynolds_range();
                format!(
                    "table '{}' ({} polars, Re {:.3e}–{:.3e})",
                    t.name(),
                    t.polars().len(),
                    lo,
                    hi
                )
            }
            Section::Custom(c) => c.describe(),
        }
    }
}
