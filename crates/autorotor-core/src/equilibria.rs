//! Autorotation equilibria: the net torque curve ⟨Q⟩(Ω), its roots, their
//! stability, the hump speed, and what a rotor released at a given speed does.
//!
//! At fixed V, α_s and θ0 each rotor speed has a periodic trim
//! ([`crate::trim`]) and a revolution-mean net torque ⟨Q⟩(Ω) (the right-hand
//! side of the rotor-speed equation, equations.md §4). An equilibrium is a root
//! ⟨Q⟩(Ω*) = 0; it is **stable** when d⟨Q⟩/dΩ < 0 (a faster rotor is braked)
//! and **unstable** otherwise. The lowest unstable root is the **hump
//! speed**: released below it the rotor slows down and stops (or reverses),
//! above it the rotor spins up towards the stable equilibrium above.

use crate::dynamics::{Maneuver, RotorModel};
use crate::roots::brent;
use crate::trim::{PeriodicTrim, TrimError, TrimOptions, Trimmer};

/// One point of a torque curve.
#[derive(Clone, Debug, PartialEq)]
pub struct TorquePoint {
    pub omega_rad_s: f64,
    pub trim: Result<PeriodicTrim, TrimError>,
}

impl TorquePoint {
    /// Net torque, N·m, when the trim converged.
    pub fn net_torque_nm(&self) -> Option<f64> {
        self.trim.as_ref().ok().map(|t| t.averages.net_torque_nm)
    }
}

/// Stability of an equilibrium.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stability {
    /// d⟨Q⟩/dΩ < 0.
    Stable,
    /// d⟨Q⟩/dΩ ≥ 0 (the hump speed is the lowest one).
    Unstable,
}

/// How ⟨Q⟩ changes sign at an equilibrium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Crossing {
    /// A root: ⟨Q⟩ passes through zero with slope d⟨Q⟩/dΩ (N·m·s/rad).
    Root { torque_slope_nm_s_rad: f64 },
    /// ⟨Q⟩ jumps across zero: the periodic flapping changes branch there
    /// (stall hysteresis); `jump_nm` is ⟨Q⟩ above minus below.
    Jump { jump_nm: f64 },
}

/// An equilibrium rotor speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    pub omega_rad_s: f64,
    /// From the direction of the sign change: stable if ⟨Q⟩ goes from + to −
    /// with increasing Ω.
    pub stability: Stability,
    pub crossing: Crossing,
    /// The trim at the equilibrium (⟨Q⟩ ≈ 0 for a root).
    pub trim: PeriodicTrim,
}

/// What a rotor released at some speed does (from the torque curve).
#[derive(Clone, Debug, PartialEq)]
pub enum ReleaseOutcome {
    /// Settles at this stable equilibrium, rad/s.
    Settles { omega_rad_s: f64 },
    /// Slows down with no equilibrium below: stops (and may reverse).
    Stops,
    /// Speeds up beyond the top of the scanned range.
    Overspeeds,
    /// The torque at the release speed is unknown (trim failed there).
    Unknown,
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EquilibriumError {
    #[error("no stable autorotation between {omega_lo_rad_s:.3} and {omega_hi_rad_s:.3} rad/s: net torque {torque_lo_nm:.4e} N·m at the low end and {torque_hi_nm:.4e} N·m at the high end{detail}")]
    NoStableEquilibrium {
        omega_lo_rad_s: f64,
        omega_hi_rad_s: f64,
        torque_lo_nm: f64,
        torque_hi_nm: f64,
        detail: String,
    },
    #[error(transparent)]
    Trim(#[from] TrimError),
}

/// Options of equilibrium searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumOptions {
    pub trim: TrimOptions,
    /// Root tolerance in Ω, relative.
    pub omega_tolerance: f64,
    /// Relative step of the central difference for d⟨Q⟩/dΩ.
    pub slope_step: f64,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        EquilibriumOptions {
            trim: TrimOptions::default(),
            omega_tolerance: 1e-11,
            slope_step: 1e-4,
        }
    }
}

/// Net torque curve and equilibria of one operating condition.
pub struct TorqueAnalysis<'a> {
    trimmer: Trimmer<'a>,
    options: EquilibriumOptions,
    /// Converged trims so far, for warm starts (sorted by Ω).
    cache: Vec<(f64, Vec<f64>)>,
}

impl<'a> TorqueAnalysis<'a> {
    pub fn new(model: &'a RotorModel, maneuver: &'a Maneuver, options: EquilibriumOptions) -> Self {
        TorqueAnalysis {
            trimmer: Trimmer::new(model, maneuver, options.trim),
            options,
            cache: Vec::new(),
        }
    }

    /// Periodic trim at Ω, warm-started from the nearest converged trim.
    pub fn trim(&mut self, omega_rad_s: f64) -> Result<PeriodicTrim, TrimError> {
        let guess = self
            .cache
            .iter()
            .min_by(|a, b| {
                (a.0 - omega_rad_s)
                    .abs()
                    .total_cmp(&(b.0 - omega_rad_s).abs())
            })
            .filter(|(w, _)| (w / omega_rad_s - 1.0).abs() < 0.25)
            .map(|(_, s)| s.clone());
        let result = match guess {
            Some(g) => self
                .trimmer
                .trim(omega_rad_s, Some(&g))
                .or_else(|_| self.trimmer.trim(omega_rad_s, None)),
            None => self.trimmer.trim(omega_rad_s, None),
        };
        if let Ok(t) = &result {
            self.cache.push((omega_rad_s, t.state.clone()));
        }
        result
    }

    fn net_torque(&mut self, omega_rad_s: f64) -> Result<f64, TrimError> {
        self.trim(omega_rad_s).map(|t| t.averages.net_torque_nm)
    }

    /// ⟨Q⟩ at each rotor speed (in the order given).
    pub fn torque_curve(&mut self, omegas_rad_s: &[f64]) -> Vec<TorquePoint> {
        omegas_rad_s
            .iter()
            .map(|&w| TorquePoint {
                omega_rad_s: w,
                trim: self.trim(w),
            })
            .collect()
    }

    /// All equilibria bracketed by sign changes of a torque curve (sorted by
    /// Ω), each refined by Brent's method and classified by its slope.
    pub fn equilibria(&mut self, curve: &[TorquePoint]) -> Result<Vec<Equilibrium>, TrimError> {
        let mut sorted: Vec<(f64, f64)> = curve
            .iter()
            .filter_map(|p| p.net_torque_nm().map(|q| (p.omega_rad_s, q)))
            .collect();
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut found = Vec::new();
        for pair in sorted.windows(2) {
            let ((w0, q0), (w1, q1)) = (pair[0], pair[1]);
            if q0 == 0.0 || q0.signum() != q1.signum() {
                found.push(self.refine(w0, w1)?);
            }
        }
        Ok(found)
    }

    /// Refine a sign change of ⟨Q⟩ in [lo, hi] and classify it.
    pub fn refine(&mut self, lo: f64, hi: f64) -> Result<Equilibrium, TrimError> {
        let (q_lo, q_hi) = (self.net_torque(lo)?, self.net_torque(hi)?);
        let mut failure = None;
        let tol = self.options.omega_tolerance * hi.abs();
        let root = {
            let mut f = |w: f64| match self.net_torque(w) {
                Ok(q) => q,
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            };
            brent(&mut f, lo, hi, tol, 200)
        };
        if let Some(e) = failure {
            return Err(e);
        }
        let omega = root.map_or(0.5 * (lo + hi), |r| r.x);
        let trim = self.trim(omega)?;
        let stability = if q_lo > 0.0 && q_hi < 0.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        };
        // A root has ⟨Q⟩ ≈ 0 there; otherwise Brent closed in on a jump.
        let scale = q_lo.abs().max(q_hi.abs());
        let crossing = if trim.averages.net_torque_nm.abs() <= 1e-6 * scale {
            let d = self.options.slope_step * omega;
            let slope = (self.net_torque(omega + d)? - self.net_torque(omega - d)?) / (2.0 * d);
            Crossing::Root {
                torque_slope_nm_s_rad: slope,
            }
        } else {
            let d = 2.0 * tol.max(1e-9 * omega);
            Crossing::Jump {
                jump_nm: self.net_torque(omega + d)? - self.net_torque(omega - d)?,
            }
        };
        Ok(Equilibrium {
            omega_rad_s: omega,
            stability,
            crossing,
            trim,
        })
    }
}

/// The hump speed: the lowest unstable equilibrium.
pub fn hump_speed(equilibria: &[Equilibrium]) -> Option<&Equilibrium> {
    equilibria
        .iter()
        .filter(|e| e.stability == Stability::Unstable)
        .min_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
}

/// What a rotor released at `omega0_rad_s` does, given the torque curve and
/// its equilibria: with ⟨Q⟩ > 0 it speeds up to the next stable equilibrium
/// above, with ⟨Q⟩ < 0 it slows to the next one below (or stops).
pub fn release_outcome(
    curve: &[TorquePoint],
    equilibria: &[Equilibrium],
    omega0_rad_s: f64,
) -> ReleaseOutcome {
    // Torque at the release speed: the nearest converged curve point's sign
    // is not enough near a root, so interpolate between its neighbours.
    let mut pts: Vec<(f64, f64)> = curve
        .iter()
        .filter_map(|p| p.net_torque_nm().map(|q| (p.omega_rad_s, q)))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let Some(q0) = interpolate(&pts, omega0_rad_s) else {
        return ReleaseOutcome::Unknown;
    };
    let stable = equilibria
        .iter()
        .filter(|e| e.stability == Stability::Stable);
    if q0 > 0.0 {
        stable
            .filter(|e| e.omega_rad_s > omega0_rad_s)
            .min_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
            .map_or(ReleaseOutcome::Overspeeds, |e| ReleaseOutcome::Settles {
                omega_rad_s: e.omega_rad_s,
            })
    } else {
        stable
            .filter(|e| e.omega_rad_s < omega0_rad_s)
            .max_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
            .map_or(ReleaseOutcome::Stops, |e| ReleaseOutcome::Settles {
                omega_rad_s: e.omega_rad_s,
            })
    }
}

/// Linear interpolation in sorted (x, y) points; None outside them.
fn interpolate(pts: &[(f64, f64)], x: f64) -> Option<f64> {
    let i = pts.partition_point(|p| p.0 <= x);
    if i == 0 || i > pts.len() {
        return None;
    }
    if i == pts.len() {
        return (pts[i - 1].0 == x).then_some(pts[i - 1].1);
    }
    let ((x0, y0), (x1, y1)) = (pts[i - 1], pts[i]);
    Some(y0 + (y1 - y0) * (x - x0) / (x1 - x0))
}

/// Free autorotation trim: the stable equilibrium between `omega_lo_rad_s`
/// and `omega_hi_rad_s` (scanned with `scan_points` trims, then refined).
/// When several exist the fastest is returned (the one a spun-up rotor reaches).
pub fn autorotation_trim(
    model: &RotorModel,
    maneuver: &Maneuver,
    omega_lo_rad_s: f64,
    omega_hi_rad_s: f64,
    scan_points: usize,
    options: EquilibriumOptions,
) -> Result<Equilibrium, EquilibriumError> {
    let mut analysis = TorqueAnalysis::new(model, maneuver, options);
    let n = scan_points.max(2);
    let omegas: Vec<f64> = (0..n)
        .map(|k| omega_lo_rad_s + (omega_hi_rad_s - omega_lo_rad_s) * k as f64 / (n - 1) as f64)
        .collect();
    let curve = analysis.torque_curve(&omegas);
    let equilibria = analysis.equilibria(&curve)?;
    if let Some(e) = equilibria
        .into_iter()
        .filter(|e| e.stability == Stability::Stable)
        .max_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
    {
        return Ok(e);
    }
    let ends = |p: Option<&TorquePoint>| p.and_then(|p| p.net_torque_nm()).unwrap_or(f64::NAN);
    let failed = curve.iter().filter(|p| p.trim.is_err()).count();
    Err(EquilibriumError::NoStableEquilibrium {
        omega_lo_rad_s,
        omega_hi_rad_s,
        torque_lo_nm: ends(curve.first()),
        torque_hi_nm: ends(curve.last()),
        detail: if failed > 0 {
            format!(" ({failed} of {n} scan points did not trim)")
        } else {
            String::new()
        },
    })
}
