//! Autorotation equilibria: the net torque curve ⟨Q⟩(Ω), its roots, their
//! stability, the hump speed, and what a rotor released at a given speed does.
//!
//! At fixed V, α_s and θ0 each rotor speed has a periodic trim
//! ([`crate::steady::trim`]) and a revolution-mean net torque ⟨Q⟩(Ω) (the right-hand
//! side of the rotor-speed equation, docs/theory.md §4). An equilibrium is a root
//! ⟨Q⟩(Ω*) = 0; it is **stable** when d⟨Q⟩/dΩ < 0 (a faster rotor is braked)
//! and **unstable** otherwise. The lowest unstable root is the **hump
//! speed**: released below it the rotor slows down and stops (or reverses),
//! above it the rotor spins up towards the stable equilibrium above.

use crate::numerics::roots::{brent, RootError};
use crate::rotor_system::{Maneuver, RotorModel};
use crate::schedule::Schedule;
use crate::steady::trim::{Chord, PeriodicTrim, TrimError, TrimOptions, Trimmer};
use crate::steady::SpeedRange;

/// One point of a torque curve.
#[derive(Clone, Debug, PartialEq)]
pub struct TorquePoint {
    /// Rotor speed Ω of the point, rad/s.
    pub omega_rad_s: f64,
    /// The periodic trim at Ω, or why it failed.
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
    Root {
        /// Slope d⟨Q⟩/dΩ at the root, N·m·s/rad (< 0: stable).
        torque_slope_nm_s_rad: f64,
    },
    /// ⟨Q⟩ jumps across zero: the periodic flapping changes branch there
    /// (stall hysteresis); `jump_nm` is ⟨Q⟩ above minus below.
    Jump {
        /// ⟨Q⟩ just above the jump minus ⟨Q⟩ just below, N·m.
        jump_nm: f64,
    },
}

/// An equilibrium rotor speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    /// Equilibrium rotor speed Ω*, rad/s.
    pub omega_rad_s: f64,
    /// From the direction of the sign change: stable if ⟨Q⟩ goes from + to −
    /// with increasing Ω.
    pub stability: Stability,
    /// How ⟨Q⟩ crosses zero there: a smooth root (with its slope) or a jump.
    pub crossing: Crossing,
    /// The trim at the equilibrium (⟨Q⟩ ≈ 0 for a root).
    pub trim: PeriodicTrim,
}

/// What a rotor released at some speed does (from the torque curve).
#[derive(Clone, Debug, PartialEq)]
pub enum ReleaseOutcome {
    /// Settles at this stable equilibrium, rad/s.
    Settles {
        /// Rotor speed of the stable equilibrium reached, rad/s.
        omega_rad_s: f64,
    },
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
    /// A torque-curve scan between two rotor speeds found no stable equilibrium.
    #[error("no stable autorotation between {omega_lo_rad_s:.3} and {omega_hi_rad_s:.3} rad/s: net torque {torque_lo_nm:.4e} N·m at the low end and {torque_hi_nm:.4e} N·m at the high end{detail}")]
    NoStableEquilibrium {
        /// Lowest rotor speed scanned, rad/s.
        omega_lo_rad_s: f64,
        /// Highest rotor speed scanned, rad/s.
        omega_hi_rad_s: f64,
        /// Net torque ⟨Q⟩ at the lowest speed (NaN when that trim failed), N·m.
        torque_lo_nm: f64,
        /// Net torque ⟨Q⟩ at the highest speed (NaN when that trim failed), N·m.
        torque_hi_nm: f64,
        /// Extra text for the message: how many scan points did not trim, or empty.
        detail: String,
    },
    /// An inverse trim's input range does not bracket a root: ⟨Q⟩ at the
    /// target speed has the same sign at both ends.
    #[error("no {input} in [{lo}, {hi}] (SI) gives autorotation at {target_omega_rad_s:.4} rad/s: net torque {torque_lo_nm:.4e} N·m at the low end and {torque_hi_nm:.4e} N·m at the high end (same sign)")]
    NoInputSolution {
        /// Name of the input adjusted ([`TrimInput::name`]).
        input: &'static str,
        /// Rotor speed at which autorotation was sought, rad/s.
        target_omega_rad_s: f64,
        /// Low end of the input range, SI (rad or m/s).
        lo: f64,
        /// High end of the input range, SI (rad or m/s).
        hi: f64,
        /// Net torque ⟨Q⟩ at the target speed with the input at `lo`, N·m.
        torque_lo_nm: f64,
        /// Net torque ⟨Q⟩ at the target speed with the input at `hi`, N·m.
        torque_hi_nm: f64,
    },
    /// A scan of the input range found no sign change of ⟨Q⟩ at the target
    /// speed ([`solve_input_in_range`]).
    #[error("the net torque at {target_omega_rad_s:.4} rad/s changes sign nowhere in the {input} range (SI values: net torque) {}", scanned_text(.scanned))]
    NoSignChange {
        /// Name of the input adjusted ([`TrimInput::name`]).
        input: &'static str,
        /// Rotor speed at which autorotation was sought, rad/s.
        target_omega_rad_s: f64,
        /// The scanned input values and the net torque there (`None`: no
        /// periodic trim).
        scanned: Vec<(f64, Option<f64>)>,
    },
    /// The input value found balances the torque at the target speed, but
    /// unstably (d⟨Q⟩/dΩ ≥ 0): a hump speed, not an autorotation.
    #[error("with {input} = {value} (SI) the rotor balances at {target_omega_rad_s:.4} rad/s only unstably (d⟨Q⟩/dΩ = {torque_slope_nm_s_rad:.4e} N·m·s/rad ≥ 0: a hump speed, not an autorotation)")]
    UnstableOnly {
        /// Name of the input adjusted ([`TrimInput::name`]).
        input: &'static str,
        /// The input value found, SI (rad or m/s).
        value: f64,
        /// Rotor speed at which the torque balances, rad/s.
        target_omega_rad_s: f64,
        /// Slope d⟨Q⟩/dΩ there (≥ 0), N·m·s/rad.
        torque_slope_nm_s_rad: f64,
    },
    /// Brent's method did not converge on a bracketed sign change (of ⟨Q⟩,
    /// or of a lift error); it always should within its iteration limit, so
    /// this is reported, not replaced by the bracket's midpoint.
    #[error("Brent's method found no root in {what} [{lo}, {hi}] (SI): {reason}")]
    RootNotFound {
        /// What was solved for ("rotor speed" or an input's name).
        what: &'static str,
        /// Low end of the bracket, SI.
        lo: f64,
        /// High end of the bracket, SI.
        hi: f64,
        /// Why Brent's method stopped.
        reason: RootError,
    },
    /// A periodic trim failed.
    #[error(transparent)]
    Trim(#[from] TrimError),
}

/// Options of equilibrium searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumOptions {
    /// Options of each periodic trim.
    pub trim: TrimOptions,
    /// Root tolerance in Ω, relative.
    pub omega_tolerance: f64,
    /// Relative step of the central difference for d⟨Q⟩/dΩ.
    pub slope_step: f64,
    /// A stable equilibrium counts as an autorotation only below this advance
    /// ratio (near μ = 1 the reverse-flow region reaches the blade tip and a
    /// low-rpm, low-lift windmilling equilibrium appears; 0.9 excludes it).
    pub max_autorotation_advance_ratio: f64,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        EquilibriumOptions {
            trim: TrimOptions::default(),
            omega_tolerance: ROOT_TOLERANCE,
            slope_step: 1e-4,
            max_autorotation_advance_ratio: 0.9,
        }
    }
}

/// Net torque curve and equilibria of one operating condition.
pub struct TorqueAnalysis<'a> {
    model: &'a RotorModel,
    maneuver: &'a Maneuver,
    trimmer: Trimmer<'a>,
    options: EquilibriumOptions,
    /// Converged trims so far, for warm starts.
    cache: Vec<(f64, Vec<f64>)>,
    /// Converged trims by exact rotor speed (Brent re-evaluates its
    /// bracket's ends; its last evaluation is usually the root).
    trims: Vec<PeriodicTrim>,
    /// ⟨Q⟩ of net-torque-only trims by exact rotor speed.
    torques: Vec<(f64, f64)>,
    /// Inside a bracket being refined every trim warm-starts from the
    /// nearest converged one, however far (the bracket's ends are on the
    /// branch being followed).
    warm_from_any: bool,
}

impl<'a> TorqueAnalysis<'a> {
    /// An analysis of the operating condition `maneuver` (its inputs at t = 0 held
    /// constant by the trims), with no trims made yet.
    pub fn new(model: &'a RotorModel, maneuver: &'a Maneuver, options: EquilibriumOptions) -> Self {
        TorqueAnalysis {
            model,
            maneuver,
            trimmer: Trimmer::new(model, maneuver, options.trim),
            options,
            cache: Vec::new(),
            trims: Vec::new(),
            torques: Vec::new(),
            warm_from_any: false,
        }
    }

    /// Remember a periodic state at Ω (e.g. from a coarser scan) as a warm
    /// start for later trims.
    pub fn remember_state(&mut self, omega_rad_s: f64, state: Vec<f64>) {
        self.cache.push((omega_rad_s, state));
    }

    /// Remember a trim made with this analysis's options elsewhere: it is
    /// reused at its rotor speed and warm-starts its neighbours.
    pub fn remember(&mut self, trim: PeriodicTrim) {
        self.cache.push((trim.omega_rad_s, trim.state.clone()));
        self.trims.push(trim);
    }

    /// Reuse a Jacobian from a nearby trim in the next warm start.
    pub fn set_chord(&mut self, chord: Chord) {
        self.trimmer.set_chord(chord);
    }

    /// The last Jacobian formed or updated by this analysis's trims.
    pub fn chord(&self) -> Option<&Chord> {
        self.trimmer.chord()
    }

    /// Periodic trim at Ω, warm-started from the nearest converged trim if
    /// one lies within 2 % (root refinement). Farther apart, trims start cold
    /// (flat rotor, time-marched): near stall the flapping can have two
    /// periodic branches, and a scan warm-started from one rotor speed to the
    /// next would follow one branch past its end (hysteresis); cold starts
    /// make every scan point independent of the scan's history.
    pub fn trim(&mut self, omega_rad_s: f64) -> Result<PeriodicTrim, TrimError> {
        if let Some(t) = self.trims.iter().find(|t| t.omega_rad_s == omega_rad_s) {
            return Ok(t.clone());
        }
        let guess = self.warm_start(omega_rad_s);
        let result = self.trimmer.trim_from(omega_rad_s, guess.as_deref());
        if let Ok(t) = &result {
            self.remember(t.clone());
        }
        result
    }

    /// The state to warm-start a trim at Ω from (see [`TorqueAnalysis::trim`]):
    /// interpolated linearly in Ω between the nearest converged states below
    /// and above, or the nearest one.
    fn warm_start(&self, omega_rad_s: f64) -> Option<Vec<f64>> {
        let usable = |w: f64| self.warm_from_any || (w / omega_rad_s - 1.0).abs() < 0.02;
        let nearest = |side: fn(f64, f64) -> bool| {
            self.cache
                .iter()
                .filter(|(w, _)| side(*w, omega_rad_s) && usable(*w))
                .min_by(|a, b| {
                    (a.0 - omega_rad_s)
                        .abs()
                        .total_cmp(&(b.0 - omega_rad_s).abs())
                })
        };
        match (nearest(|w, x| w <= x), nearest(|w, x| w > x)) {
            (Some((w0, s0)), Some((w1, s1))) => {
                let f = (omega_rad_s - w0) / (w1 - w0);
                Some(s0.iter().zip(s1).map(|(a, b)| a + f * (b - a)).collect())
            }
            (Some((_, s)), None) | (None, Some((_, s))) => Some(s.clone()),
            (None, None) => None,
        }
    }

    /// ⟨Q⟩ at Ω, N·m: a warm-started trim without its other outputs (the
    /// same value as [`TorqueAnalysis::trim`]'s `averages.net_torque_nm`).
    pub fn net_torque(&mut self, omega_rad_s: f64) -> Result<f64, TrimError> {
        if let Some(t) = self.trims.iter().find(|t| t.omega_rad_s == omega_rad_s) {
            return Ok(t.averages.net_torque_nm);
        }
        if let Some(&(_, q)) = self.torques.iter().find(|(w, _)| *w == omega_rad_s) {
            return Ok(q);
        }
        let guess = self.warm_start(omega_rad_s);
        let (q, state) = self
            .trimmer
            .net_torque_from(omega_rad_s, guess.as_deref())?;
        self.cache.push((omega_rad_s, state));
        self.torques.push((omega_rad_s, q));
        Ok(q)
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
    /// Ω), each refined by Brent's method and classified. A sign change whose
    /// refinement meets a speed without a periodic trim is skipped (the
    /// curve's own points say where trims failed).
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
                match self.refine(w0, w1) {
                    Ok(Some(e)) if matches!(e.crossing, Crossing::Jump { .. }) => {
                        // Where warm-started trims switch branch depends on
                        // which trims came before; locate the jump on
                        // cold-started trims instead (independent of the scan).
                        found.push(self.locate_jump(w0, w1).unwrap_or(e));
                    }
                    Ok(Some(e)) => found.push(e),
                    _ => {}
                }
            }
        }
        Ok(found)
    }

    /// A cold-started periodic trim at Ω, from a fresh trimmer: a function of
    /// Ω alone (no warm start, no reused Jacobian), so the flapping branch it
    /// lands on does not depend on the trims made before.
    fn cold_trim(&self, omega_rad_s: f64) -> Result<PeriodicTrim, TrimError> {
        Trimmer::new(self.model, self.maneuver, self.options.trim).trim(omega_rad_s, None)
    }

    /// Locate a jump of ⟨Q⟩ across zero in [lo, hi] by bisection on the sign
    /// of ⟨Q⟩ of cold-started trims, down to [`JUMP_TOLERANCE`] (relative in
    /// Ω; docs/theory.md §8.4). `None` when the cold trims at the ends do not
    /// bracket a sign change, or one fails.
    pub fn locate_jump(&mut self, lo: f64, hi: f64) -> Option<Equilibrium> {
        let (mut lo, mut hi) = (lo, hi);
        let mut t_lo = self.cold_trim(lo).ok()?;
        let mut t_hi = self.cold_trim(hi).ok()?;
        let sign = |t: &PeriodicTrim| t.averages.net_torque_nm > 0.0;
        let rising = !sign(&t_lo);
        if sign(&t_lo) == sign(&t_hi) {
            return None;
        }
        while hi - lo > JUMP_TOLERANCE * hi {
            let mid = 0.5 * (lo + hi);
            let t = self.cold_trim(mid).ok()?;
            if sign(&t) == sign(&t_lo) {
                lo = mid;
                t_lo = t;
            } else {
                hi = mid;
                t_hi = t;
            }
        }
        let (q_lo, q_hi) = (t_lo.averages.net_torque_nm, t_hi.averages.net_torque_nm);
        // Cold trims that do not change branch across the sign change found
        // a root after all: Brent's refinement stands.
        if flapping_change_rad(&t_lo, &t_hi) <= BRANCH_CHANGE_RAD {
            return None;
        }
        let crossing = Crossing::Jump {
            jump_nm: q_hi - q_lo,
        };
        Some(Equilibrium {
            omega_rad_s: 0.5 * (lo + hi),
            stability: if rising {
                Stability::Unstable
            } else {
                Stability::Stable
            },
            crossing,
            // The trim on the low-speed side of the jump.
            trim: t_lo,
        })
    }

    /// Refine a sign change of ⟨Q⟩ in [lo, hi] and classify it; `None` when
    /// ⟨Q⟩ at these trim options has the same sign at both ends.
    pub fn refine(&mut self, lo: f64, hi: f64) -> Result<Option<Equilibrium>, EquilibriumError> {
        self.warm_from_any = true;
        let result = self.refine_bracket(lo, hi);
        self.warm_from_any = false;
        result
    }

    fn refine_bracket(
        &mut self,
        lo: f64,
        hi: f64,
    ) -> Result<Option<Equilibrium>, EquilibriumError> {
        let (q_lo, q_hi) = (self.net_torque(lo)?, self.net_torque(hi)?);
        if q_lo * q_hi > 0.0 {
            return Ok(None);
        }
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
            return Err(e.into());
        }
        let omega = root
            .map_err(|reason| EquilibriumError::RootNotFound {
                what: "rotor speed",
                lo,
                hi,
                reason,
            })?
            .x;
        let trim = self.trim(omega)?;
        let stability = if q_lo > 0.0 && q_hi < 0.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        };
        // A root has ⟨Q⟩ ≈ 0 there, within what the secant slope allows at
        // Brent's tolerance. Otherwise Brent closed in on a jump of ⟨Q⟩: a
        // change of flapping branch (the flapping differs across it), or,
        // with a section whose lift jumps at stall, the step of one
        // quadrature sample crossing the stall angle (the flapping is then
        // continuous; the root is real, with the slope of the smooth curve).
        let secant = (q_hi - q_lo) / (hi - lo);
        let scale = q_lo.abs().max(q_hi.abs());
        // In a narrow bracket around the root the secant of its ends is a
        // central difference; in a wide one the slope is formed at the root.
        let narrow = hi - lo <= 0.01 * omega;
        let crossing =
            if trim.averages.net_torque_nm.abs() <= 4.0 * secant.abs() * tol + 1e-9 * scale {
                Crossing::Root {
                    torque_slope_nm_s_rad: if narrow { secant } else { self.slope(omega)? },
                }
            } else {
                let d = 2.0 * tol.max(1e-9 * omega);
                let (below, above) = (self.trim(omega - d)?, self.trim(omega + d)?);
                if flapping_change_rad(&below, &above) <= BRANCH_CHANGE_RAD {
                    Crossing::Root {
                        torque_slope_nm_s_rad: self.slope(omega)?,
                    }
                } else {
                    Crossing::Jump {
                        jump_nm: above.averages.net_torque_nm - below.averages.net_torque_nm,
                    }
                }
            };
        Ok(Some(Equilibrium {
            omega_rad_s: omega,
            stability,
            crossing,
            trim,
        }))
    }

    /// The fastest stable root of ⟨Q⟩ among `speeds` (docs/theory.md §8.4):
    /// trims from the top speed down, each warm-started from the one above
    /// (the branch a spun-up rotor follows as it slows), until ⟨Q⟩ turns
    /// from negative above to positive below; that bracket is refined as
    /// [`TorqueAnalysis::equilibria`] refines it, so the root is the one the
    /// whole scan finds. A crossing the other way (⟨Q⟩ rising through zero
    /// as Ω rises) is unstable whatever its refinement finds, and is passed
    /// by. [`TopDown::Undecided`] when a trim fails or the stable crossing is
    /// a jump of ⟨Q⟩ (located only on cold-started trims).
    pub fn fastest_stable_root(&mut self, speeds: SpeedRange) -> TopDown {
        let full = self.trimmer.options();
        let mut above: Option<(f64, f64)> = None;
        let mut torque_hi_nm = f64::NAN;
        // The scan's own states, for its predictions (a refinement adds
        // states close together to the cache).
        let mut path: Vec<(f64, Vec<f64>)> = Vec::new();
        for w in speeds.speeds_rad_s().into_iter().rev() {
            // The scan needs only the sign of ⟨Q⟩: its trims stop at
            // SCAN_TOLERANCE and are kept only as warm starts (a bracket's
            // ends are trimmed again, warm, to the full tolerance). Each
            // starts from the line through the two states above it.
            let guess = match path.as_slice() {
                [.., (w2, s2), (w1, s1)] => {
                    let f = (w - w1) / (w1 - w2);
                    Some(s1.iter().zip(s2).map(|(a, b)| a + f * (a - b)).collect())
                }
                [(_, s1)] => Some(s1.clone()),
                [] => None,
            };
            self.trimmer.set_options(TrimOptions {
                tolerance: full.tolerance.max(SCAN_TOLERANCE),
                ..full
            });
            let scanned = self.trimmer.trim_from(w, guess.as_deref());
            self.trimmer.set_options(full);
            let Ok(trim) = scanned else {
                return TopDown::Undecided;
            };
            let q = trim.averages.net_torque_nm;
            self.cache.push((w, trim.state.clone()));
            path.push((w, trim.state));
            match above {
                // A stable crossing, as the whole scan classifies one (positive
                // below, negative above): refined.
                Some((w_hi, q_hi)) if q > 0.0 && q_hi < 0.0 => match self.refine(w, w_hi) {
                    Ok(Some(e)) if matches!(e.crossing, Crossing::Jump { .. }) => {
                        return TopDown::Undecided
                    }
                    Ok(Some(e)) if e.stability == Stability::Stable => {
                        return TopDown::Found(Box::new(e))
                    }
                    Ok(_) => {}
                    Err(_) => return TopDown::Undecided,
                },
                Some(_) => {}
                None => torque_hi_nm = q,
            }
            above = Some((w, q));
        }
        TopDown::NoneStable {
            torque_lo_nm: above.map_or(f64::NAN, |(_, q)| q),
            torque_hi_nm,
        }
    }

    /// d⟨Q⟩/dΩ at Ω by a central difference.
    fn slope(&mut self, omega: f64) -> Result<f64, TrimError> {
        let d = self.options.slope_step * omega;
        Ok((self.net_torque(omega + d)? - self.net_torque(omega - d)?) / (2.0 * d))
    }
}

/// What a top-down scan for the fastest stable root found
/// ([`TorqueAnalysis::fastest_stable_root`]).
#[derive(Clone, Debug, PartialEq)]
pub enum TopDown {
    /// The fastest stable equilibrium (boxed: it carries a whole trim).
    Found(Box<Equilibrium>),
    /// Every scan speed trimmed and no stable crossing among them: ⟨Q⟩
    /// (from the scan's trims, N·m) at the lowest and the highest speed.
    NoneStable {
        /// ⟨Q⟩ at the lowest scan speed, N·m.
        torque_lo_nm: f64,
        /// ⟨Q⟩ at the highest scan speed, N·m.
        torque_hi_nm: f64,
    },
    /// The scan cannot decide (a trim failed, or the stable crossing is a
    /// jump): the whole torque curve is needed.
    Undecided,
}

/// Largest change of the mean and first-harmonic flapping between two trims.
fn flapping_change_rad(a: &PeriodicTrim, b: &PeriodicTrim) -> f64 {
    let (ha, hb) = (&a.harmonics, &b.harmonics);
    [ha.a0 - hb.a0, ha.a1 - hb.a1, ha.b1 - hb.b1]
        .iter()
        .fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// A jump of ⟨Q⟩ with a flapping change above this (rad) over a vanishing
/// change of Ω is a change of flapping branch.
const BRANCH_CHANGE_RAD: f64 = 1e-4;

/// Tolerance, relative in Ω, to which a jump of ⟨Q⟩ across zero is located
/// (bisection on cold-started trims, docs/theory.md §8.4).
pub const JUMP_TOLERANCE: f64 = 1e-6;

/// Periodicity tolerance (rad) of the trims of a top-down scan
/// ([`TorqueAnalysis::fastest_stable_root`]), which need only the sign of
/// ⟨Q⟩.
const SCAN_TOLERANCE: f64 = 1e-7;

/// Tolerance, relative in Ω, of a root refined by Brent's method (the
/// default [`EquilibriumOptions::omega_tolerance`]).
pub const ROOT_TOLERANCE: f64 = 1e-11;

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
    release_outcome_at(equilibria, omega0_rad_s, interpolate(&pts, omega0_rad_s))
}

/// What a rotor released at `omega0_rad_s` with net torque `q0_nm` there
/// (`None`: unknown, e.g. no periodic trim) does: with ⟨Q⟩ > 0 it speeds up
/// to the next stable equilibrium above, otherwise it slows to the next one
/// below (or stops).
pub fn release_outcome_at(
    equilibria: &[Equilibrium],
    omega0_rad_s: f64,
    q0_nm: Option<f64>,
) -> ReleaseOutcome {
    let Some(q0) = q0_nm.filter(|q| q.is_finite()) else {
        return ReleaseOutcome::Unknown;
    };
    match released_to(equilibria, omega0_rad_s, q0 > 0.0) {
        Some(e) => ReleaseOutcome::Settles {
            omega_rad_s: e.omega_rad_s,
        },
        None if q0 > 0.0 => ReleaseOutcome::Overspeeds,
        None => ReleaseOutcome::Stops,
    }
}

/// The stable equilibrium a rotor released at `omega0_rad_s` comes to rest
/// at: the nearest stable one above when it speeds up, the nearest one at or
/// below otherwise; `None` when there is none that way (it overspeeds or
/// stops). The one rule behind [`release_outcome_at`] and
/// [`crate::steady::map::MapColumn::release`].
pub fn released_to(
    equilibria: &[Equilibrium],
    omega0_rad_s: f64,
    speeds_up: bool,
) -> Option<&Equilibrium> {
    let stable = equilibria
        .iter()
        .filter(|e| e.stability == Stability::Stable);
    if speeds_up {
        stable
            .filter(|e| e.omega_rad_s > omega0_rad_s)
            .min_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
    } else {
        stable
            .filter(|e| e.omega_rad_s <= omega0_rad_s)
            .max_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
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

/// Free autorotation trim: the stable equilibrium in `speeds` (a trim at
/// each of its speeds, then refined). When several exist the fastest is
/// returned (the one a spun-up rotor reaches).
///
/// The fast path ([`TorqueAnalysis::fastest_stable_root`], docs/theory.md
/// §8.4) scans from the top speed down and refines only the first stable
/// root it meets, and finds none where it meets no stable crossing; where
/// it cannot decide (a trim fails, or the crossing is a jump of ⟨Q⟩) the
/// whole torque curve and all its equilibria are formed, as
/// [`TorqueAnalysis::equilibria`] does, and the fastest stable one kept.
pub fn autorotation_trim(
    model: &RotorModel,
    maneuver: &Maneuver,
    speeds: SpeedRange,
    options: EquilibriumOptions,
) -> Result<Equilibrium, EquilibriumError> {
    match TorqueAnalysis::new(model, maneuver, options).fastest_stable_root(speeds) {
        TopDown::Found(e) => return Ok(*e),
        TopDown::NoneStable {
            torque_lo_nm,
            torque_hi_nm,
        } => {
            return Err(EquilibriumError::NoStableEquilibrium {
                omega_lo_rad_s: speeds.lo_rad_s(),
                omega_hi_rad_s: speeds.hi_rad_s(),
                torque_lo_nm,
                torque_hi_nm,
                detail: String::new(),
            })
        }
        TopDown::Undecided => {}
    }
    let mut analysis = TorqueAnalysis::new(model, maneuver, options);
    let curve = analysis.torque_curve(&speeds.speeds_rad_s());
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
        omega_lo_rad_s: speeds.lo_rad_s(),
        omega_hi_rad_s: speeds.hi_rad_s(),
        torque_lo_nm: ends(curve.first()),
        torque_hi_nm: ends(curve.last()),
        detail: if failed > 0 {
            format!(
                " ({failed} of {} scan points did not trim)",
                speeds.points()
            )
        } else {
            String::new()
        },
    })
}

/// Which steady input an inverse trim adjusts (values in SI: rad, m/s, rad).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrimInput {
    /// The shaft angle of attack α_s, rad.
    ShaftAngle,
    /// The airspeed V, m/s.
    Airspeed,
    /// The collective pitch θ0, rad.
    Collective,
}

impl TrimInput {
    /// The manoeuvre with this input held at `value` (SI).
    pub fn apply(self, maneuver: &Maneuver, value: f64) -> Maneuver {
        let mut m = maneuver.clone();
        let s = Schedule::Constant(value);
        match self {
            TrimInput::ShaftAngle => m.shaft_angle_rad = s,
            TrimInput::Airspeed => m.airspeed_m_s = s,
            TrimInput::Collective => m.collective_rad = s,
        }
        m
    }

    /// The input's value in `maneuver` at t = 0 (SI).
    pub fn value(self, maneuver: &Maneuver) -> f64 {
        match self {
            TrimInput::ShaftAngle => maneuver.shaft_angle_rad.initial(),
            TrimInput::Airspeed => maneuver.airspeed_m_s.initial(),
            TrimInput::Collective => maneuver.collective_rad.initial(),
        }
    }

    /// The input's name in messages (`"shaft angle"`, `"airspeed"`, `"collective"`).
    pub fn name(self) -> &'static str {
        match self {
            TrimInput::ShaftAngle => "shaft angle",
            TrimInput::Airspeed => "airspeed",
            TrimInput::Collective => "collective",
        }
    }
}

/// The input value found by an inverse trim, and the equilibrium there.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseTrim {
    /// SI (rad or m/s).
    pub value: f64,
    /// The stable equilibrium at the target rotor speed with the input at `value`.
    pub equilibrium: Equilibrium,
}

/// The value of `input` in [lo, hi] (SI) at which the rotor autorotates
/// stably at `target_omega_rad_s`: a root of ⟨Q⟩(Ω_target; value) by Brent's
/// method, each evaluation a periodic trim (warm-started), then checked for
/// stability (d⟨Q⟩/dΩ < 0 there).
pub fn solve_input_for_rotor_speed(
    model: &RotorModel,
    maneuver: &Maneuver,
    input: TrimInput,
    target_omega_rad_s: f64,
    lo: f64,
    hi: f64,
    options: EquilibriumOptions,
) -> Result<InverseTrim, EquilibriumError> {
    let mut guess: Option<Vec<f64>> = None;
    let trim_at =
        |value: f64, omega: f64, guess: &mut Option<Vec<f64>>| -> Result<PeriodicTrim, TrimError> {
            let m = input.apply(maneuver, value);
            let mut trimmer = Trimmer::new(model, &m, options.trim);
            let t = match guess.as_deref() {
                Some(g) => trimmer
                    .trim(omega, Some(g))
                    .or_else(|_| trimmer.trim(omega, None)),
                None => trimmer.trim(omega, None),
            }?;
            *guess = Some(t.state.clone());
            Ok(t)
        };
    let q_lo = trim_at(lo, target_omega_rad_s, &mut guess)?
        .averages
        .net_torque_nm;
    let q_hi = trim_at(hi, target_omega_rad_s, &mut guess)?
        .averages
        .net_torque_nm;
    if q_lo * q_hi > 0.0 {
        return Err(EquilibriumError::NoInputSolution {
            input: input.name(),
            target_omega_rad_s,
            lo,
            hi,
            torque_lo_nm: q_lo,
            torque_hi_nm: q_hi,
        });
    }
    let mut failure = None;
    let root = brent(
        |v| match trim_at(v, target_omega_rad_s, &mut guess) {
            Ok(t) => t.averages.net_torque_nm,
            Err(e) => {
                failure = Some(e);
                f64::NAN
            }
        },
        lo,
        hi,
        1e-12 * (lo.abs() + hi.abs()).max(1e-9),
        200,
    );
    if let Some(e) = failure {
        return Err(e.into());
    }
    let value = root
        .map_err(|reason| EquilibriumError::RootNotFound {
            what: input.name(),
            lo,
            hi,
            reason,
        })?
        .x;
    let m = input.apply(maneuver, value);
    let mut analysis = TorqueAnalysis::new(model, &m, options);
    let trim = analysis.trim(target_omega_rad_s)?;
    let d = options.slope_step * target_omega_rad_s;
    let slope = (analysis.net_torque(target_omega_rad_s + d)?
        - analysis.net_torque(target_omega_rad_s - d)?)
        / (2.0 * d);
    if slope >= 0.0 {
        return Err(EquilibriumError::UnstableOnly {
            input: input.name(),
            value,
            target_omega_rad_s,
            torque_slope_nm_s_rad: slope,
        });
    }
    Ok(InverseTrim {
        value,
        equilibrium: Equilibrium {
            omega_rad_s: target_omega_rad_s,
            stability: Stability::Stable,
            crossing: Crossing::Root {
                torque_slope_nm_s_rad: slope,
            },
            trim,
        },
    })
}

fn scanned_text(scanned: &[(f64, Option<f64>)]) -> String {
    let items: Vec<String> = scanned
        .iter()
        .map(|(v, q)| match q {
            Some(q) => format!("{v:.5}: {q:.3e} N·m"),
            None => format!("{v:.5}: no trim"),
        })
        .collect();
    items.join(", ")
}

/// [`solve_input_for_rotor_speed`] over a range in which ⟨Q⟩ at the target
/// speed need not be monotonic (raising the shaft angle first speeds the
/// rotor up, then stalls it): ⟨Q⟩ is scanned at `intervals` + 1 values
/// (cold trims), and each subinterval with a sign change, from `lo` up, is
/// solved until one gives a stable autorotation.
#[allow(clippy::too_many_arguments)]
pub fn solve_input_in_range(
    model: &RotorModel,
    maneuver: &Maneuver,
    input: TrimInput,
    target_omega_rad_s: f64,
    lo: f64,
    hi: f64,
    intervals: usize,
    options: EquilibriumOptions,
) -> Result<InverseTrim, EquilibriumError> {
    let n = intervals.max(1);
    let values: Vec<f64> = (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect();
    let scanned: Vec<(f64, Option<f64>)> = values
        .iter()
        .map(|&v| {
            let m = input.apply(maneuver, v);
            let q = Trimmer::new(model, &m, options.trim)
                .trim(target_omega_rad_s, None)
                .ok()
                .map(|t| t.averages.net_torque_nm);
            (v, q)
        })
        .collect();
    let mut last_error = None;
    for pair in scanned.windows(2) {
        let [(v0, Some(q0)), (v1, Some(q1))] = *pair else {
            continue;
        };
        if q0 != 0.0 && q0.signum() == q1.signum() {
            continue;
        }
        match solve_input_for_rotor_speed(
            model,
            maneuver,
            input,
            target_omega_rad_s,
            v0,
            v1,
            options,
        ) {
            Ok(found) => return Ok(found),
            Err(e) => last_error = Some(e),
        }
    }
    Err(last_error.unwrap_or(EquilibriumError::NoSignChange {
        input: input.name(),
        target_omega_rad_s,
        scanned,
    }))
}

/// What a rotor released at some speed does, from the equilibria of its
/// torque curve ([`crate::steady::map::MapColumn::release`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Release {
    /// Reaches this stable autorotation ([`Equilibrium::is_autorotation`]).
    Settles(Box<Equilibrium>),
    /// Spins up past the top of the searched range (still autorotating).
    Overspeeds,
    /// Reaches a stable state that is not an autorotation: a windmilling
    /// equilibrium at high advance ratio (most of the disk in reverse flow),
    /// or a jump between flapping branches.
    Windmills(Box<Equilibrium>),
    /// Slows down with no equilibrium above the bottom of the range (or
    /// below a speed where the flapping has no periodic solution, e.g. the
    /// high-advance-ratio flap instability): it stops.
    Stops,
}

impl Release {
    /// Whether this is an autorotation (settling at μ < 1 or spinning up).
    pub fn autorotates(&self) -> bool {
        matches!(self, Release::Settles(_) | Release::Overspeeds)
    }
}

impl Equilibrium {
    /// Whether this is an autorotation in the gyroplane sense: stable, ⟨Q⟩
    /// passing smoothly through zero (not a jump between flapping branches),
    /// and μ below `max_advance_ratio`.
    pub fn is_autorotation(&self, max_advance_ratio: f64) -> bool {
        self.stability == Stability::Stable
            && matches!(self.crossing, Crossing::Root { .. })
            && self.trim.averages.mu < max_advance_ratio
    }
}
