//! Equilibrium maps over the shaft angle: every equilibrium rotor speed at
//! each of a list of shaft angles (the paper's Fig. 9), and the smallest
//! shaft angle at which a stable autorotation exists (its Table 3).
//!
//! At fixed V and θ0 the equilibria ⟨Q⟩(Ω; α_s) = 0 lie on curves in the
//! (α_s, Ω) plane: a stable branch (autorotation) above an unstable one (the
//! hump speed), which meet at a fold — the minimum shaft angle. Below the
//! fold no stable autorotation exists at that airspeed.

use crate::rotor_system::{Maneuver, RotorModel};
use crate::steady::equilibria::{
    hump_speed, released_to, Equilibrium, EquilibriumOptions, Release, Stability, TorqueAnalysis,
    TrimInput,
};
use crate::steady::trim::{Chord, TrimError, TrimOptions, Trimmer};
use crate::steady::SpeedRange;

/// Options of an equilibrium map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapOptions {
    /// The rotor speeds searched for equilibria, and the torque-curve points
    /// per shaft angle (uniform in Ω; at least 3 are scanned).
    pub speeds: SpeedRange,
    /// Trim options of the scan, which only needs the sign of ⟨Q⟩ away
    /// from its roots (a coarser azimuth step, a loose tolerance).
    pub scan_trim: TrimOptions,
    /// Trim options of the roots found from the scan.
    pub root_trim: TrimOptions,
    /// Gauss points (on [x_c, B], on [B, 1]) of the scan.
    pub scan_quadrature: (usize, usize),
    /// Gauss points of the roots.
    pub root_quadrature: (usize, usize),
    /// Refine each root again at `equilibrium.trim` (full accuracy; ~5× the
    /// time of the whole map).
    pub full_accuracy: bool,
    /// Options of full-accuracy equilibria.
    pub equilibrium: EquilibriumOptions,
}

impl MapOptions {
    /// Default options for the rotor speeds `speeds`: coarse scan trims (5°
    /// steps, 8 + 3 Gauss points), root trims at 3° and 12 + 4 Gauss points,
    /// no full-accuracy refinement.
    pub fn new(speeds: SpeedRange) -> MapOptions {
        let equilibrium = EquilibriumOptions::default();
        MapOptions {
            speeds,
            scan_trim: TrimOptions {
                step_rad: 5f64.to_radians(),
                tolerance: 1e-4,
                accept_tolerance: 1e-3,
                max_iterations: 12,
                max_march_revs: 5,
                ..equilibrium.trim
            },
            root_trim: TrimOptions {
                step_rad: 3f64.to_radians(),
                tolerance: 1e-6,
                accept_tolerance: 1e-5,
                max_iterations: 12,
                max_march_revs: 5,
                ..equilibrium.trim
            },
            scan_quadrature: (8, 3),
            root_quadrature: (12, 4),
            full_accuracy: false,
            equilibrium,
        }
    }

    fn scan(&self) -> Vec<f64> {
        self.speeds.with_at_least(3).speeds_rad_s()
    }
}

/// The equilibria at one shaft angle.
#[derive(Clone, Debug, PartialEq)]
pub struct MapColumn {
    /// Shaft angle of attack α_s of the column, rad (positive aft tilt).
    pub shaft_angle_rad: f64,
    /// Every equilibrium found in the range, sorted by Ω (stable and
    /// unstable, roots and jumps).
    pub equilibria: Vec<Equilibrium>,
    /// Scan points whose periodic trim failed (no periodic flapping there).
    pub failed_scan_points: usize,
}

impl MapColumn {
    /// The fastest stable autorotation ([`Equilibrium::is_autorotation`]).
    pub fn autorotation(&self, max_advance_ratio: f64) -> Option<&Equilibrium> {
        self.equilibria
            .iter()
            .filter(|e| e.is_autorotation(max_advance_ratio))
            .max_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
    }

    /// The hump speed: the lowest unstable equilibrium.
    pub fn hump(&self) -> Option<&Equilibrium> {
        hump_speed(&self.equilibria)
    }

    /// Where a rotor released at `omega0_rad_s` goes. Between neighbouring
    /// equilibria ⟨Q⟩ keeps its sign: positive above an unstable one and
    /// below a stable one, so the rotor moves to the stable equilibrium the
    /// released speed lies in the basin of (or stops, or spins up past the
    /// range).
    pub fn release(&self, omega0_rad_s: f64, max_advance_ratio: f64) -> Release {
        let below = self
            .equilibria
            .iter()
            .rev()
            .find(|e| e.omega_rad_s <= omega0_rad_s);
        let above = self
            .equilibria
            .iter()
            .find(|e| e.omega_rad_s > omega0_rad_s);
        let speeds_up = match (below, above) {
            (Some(e), _) => e.stability == Stability::Unstable,
            (None, Some(e)) => e.stability == Stability::Stable,
            (None, None) => return Release::Stops,
        };
        let target = released_to(&self.equilibria, omega0_rad_s, speeds_up);
        match target {
            Some(e) if e.is_autorotation(max_advance_ratio) => {
                Release::Settles(Box::new(e.clone()))
            }
            Some(e) => Release::Windmills(Box::new(e.clone())),
            None if speeds_up => Release::Overspeeds,
            None => Release::Stops,
        }
    }

    /// Whether this shaft angle autorotates by `criterion`, and the
    /// autorotation reached.
    pub fn autorotates(
        &self,
        criterion: Criterion,
        max_advance_ratio: f64,
    ) -> Option<&Equilibrium> {
        match criterion {
            Criterion::Exists => self.autorotation(max_advance_ratio),
            Criterion::Release { omega0_rad_s } => {
                match self.release(omega0_rad_s, max_advance_ratio) {
                    Release::Settles(e) => self
                        .equilibria
                        .iter()
                        .find(|x| x.omega_rad_s == e.omega_rad_s),
                    _ => None,
                }
            }
        }
    }
}

/// When a shaft angle counts as autorotating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Criterion {
    /// A stable autorotation ([`Equilibrium::is_autorotation`]) exists in
    /// the rotor-speed range: what a turning rotor reaches when the airspeed
    /// rises slowly from zero, for sections whose data do not depend on the
    /// Reynolds number (the equilibria then scale with V).
    Exists,
    /// The rotor spun to this speed and released at the full airspeed
    /// reaches a stable autorotation: the paper's Table 3 procedure ("the
    /// hump speed had to be greater than 800 rpm" where it failed).
    Release {
        /// Rotor speed at release, rad/s.
        omega0_rad_s: f64,
    },
}

/// What the scan found at one rotor speed, remembered for the trim at the
/// same rotor speed and the next shaft angle.
#[derive(Clone)]
enum Memory {
    /// A periodic state (and the one before, at the column before, for a
    /// linear prediction) and its Jacobian: the next trim's warm start.
    Converged {
        shaft_angle_rad: f64,
        state: Vec<f64>,
        before: Option<(f64, Vec<f64>)>,
        chord: Option<Chord>,
    },
    /// No periodic trim: the flapping diverges there (at μ > 1, nearly
    /// independent of the shaft angle), so the next shaft angles skip it.
    Failed,
}

impl Memory {
    /// The periodic state predicted at `shaft_angle_rad` (linear in α_s).
    fn predict(&self, shaft_angle_rad: f64) -> Option<Vec<f64>> {
        let Memory::Converged {
            shaft_angle_rad: a1,
            state,
            before,
            ..
        } = self
        else {
            return None;
        };
        Some(match before {
            Some((a0, s0)) if a1 != a0 => {
                let f = (shaft_angle_rad - a1) / (a1 - a0);
                state
                    .iter()
                    .zip(s0)
                    .map(|(x1, x0)| x1 + f * (x1 - x0))
                    .collect()
            }
            _ => state.clone(),
        })
    }
}

/// A scan point's ⟨Q⟩ (N·m) and periodic state.
type ScanPoint = (f64, Vec<f64>);

/// An equilibrium of the previous column(s), to predict where its branch
/// crosses the next shaft angle.
#[derive(Clone, Copy, Debug)]
struct BranchPoint {
    shaft_angle_rad: f64,
    omega_rad_s: f64,
    stable: bool,
}

/// Builds map columns one after another, each scan point warm-started from
/// the same rotor speed at the previous columns' shaft angles, each root
/// searched first near where its branch is predicted.
#[derive(Clone)]
struct ColumnScanner<'a> {
    model: &'a RotorModel,
    /// The model with the scan's quadrature.
    scan_model: &'a RotorModel,
    /// The model with the roots' quadrature.
    root_model: &'a RotorModel,
    maneuver: &'a Maneuver,
    options: MapOptions,
    omegas: Vec<f64>,
    memory: Vec<Option<Memory>>,
    /// Equilibria of the last two columns.
    branches: [Vec<BranchPoint>; 2],
    /// The Jacobians of the last column's root trims, by rotor speed.
    root_chords: Vec<(f64, Chord)>,
}

/// Half-width of the bracket around a predicted root, relative.
const PREDICTED_BRACKET: f64 = 3e-3;

impl<'a> ColumnScanner<'a> {
    fn new(
        model: &'a RotorModel,
        scan_model: &'a RotorModel,
        root_model: &'a RotorModel,
        maneuver: &'a Maneuver,
        options: &MapOptions,
    ) -> Self {
        let omegas = options.scan();
        ColumnScanner {
            model,
            scan_model,
            root_model,
            maneuver,
            options: *options,
            memory: vec![None; omegas.len()],
            omegas,
            branches: [Vec::new(), Vec::new()],
            root_chords: Vec::new(),
        }
    }

    /// Where the branch of stability `stable` that crossed the last column
    /// inside [lo, hi] crosses `shaft_angle_rad` (linear extrapolation
    /// through the last two columns).
    fn predict_root(&self, shaft_angle_rad: f64, lo: f64, hi: f64, stable: bool) -> Option<f64> {
        let last = self.branches[1]
            .iter()
            .find(|p| p.stable == stable && p.omega_rad_s >= lo && p.omega_rad_s <= hi)?;
        let before = self.branches[0]
            .iter()
            .filter(|p| p.stable == stable)
            .min_by(|a, b| {
                (a.omega_rad_s - last.omega_rad_s)
                    .abs()
                    .total_cmp(&(b.omega_rad_s - last.omega_rad_s).abs())
            });
        Some(match before {
            Some(p) if p.shaft_angle_rad != last.shaft_angle_rad => {
                let f = (shaft_angle_rad - last.shaft_angle_rad)
                    / (last.shaft_angle_rad - p.shaft_angle_rad);
                last.omega_rad_s + f * (last.omega_rad_s - p.omega_rad_s)
            }
            _ => last.omega_rad_s,
        })
    }

    /// The midpoints of the predicted roots of each pair of neighbouring
    /// equilibria of the last column, unstable below stable.
    fn hidden_pair_midpoints(&self, shaft_angle_rad: f64) -> Vec<f64> {
        let mut last = self.branches[1].clone();
        last.sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
        last.windows(2)
            .filter(|p| !p[0].stable && p[1].stable)
            .map(|p| {
                let w = |q: &BranchPoint| {
                    self.predict_root(shaft_angle_rad, q.omega_rad_s, q.omega_rad_s, q.stable)
                        .unwrap_or(q.omega_rad_s)
                };
                0.5 * (w(&p[0]) + w(&p[1]))
            })
            .collect()
    }

    /// A scan trim at scan point k, warm-started from the prediction of what
    /// the previous columns found there (then cold if that fails: the
    /// flapping may have left its branch); in the first column from the
    /// scan point above (`above`). `None` where the previous column failed,
    /// unless ⟨Q⟩ > 0 at the point above (a root then lies below it): then
    /// a brief try with `brief`, warm from that point.
    fn scan_trim(
        &self,
        trimmer: &mut Trimmer,
        brief: &mut Trimmer,
        k: usize,
        shaft_angle_rad: f64,
        above: Option<&ScanPoint>,
    ) -> Option<Result<ScanPoint, TrimError>> {
        let w = self.omegas[k];
        match &self.memory[k] {
            Some(Memory::Failed) => above
                .filter(|t| t.0 > 0.0)
                .map(|t| brief.net_torque(w, Some(&t.1))),
            Some(m @ Memory::Converged { chord, .. }) => {
                if let Some(c) = chord {
                    trimmer.set_chord(c.clone());
                }
                let guess = m.predict(shaft_angle_rad);
                Some(trimmer.net_torque_from(w, guess.as_deref()))
            }
            None => Some(trimmer.net_torque_from(w, above.map(|t| t.1.as_slice()))),
        }
    }

    /// The equilibria at `shaft_angle_rad`: a warm-started scan of ⟨Q⟩(Ω),
    /// each sign change refined by Brent's method (in a narrow bracket
    /// around the predicted root when there is one), then optionally again
    /// at full accuracy in a bracket of ±0.1 % around that root.
    fn column(&mut self, shaft_angle_rad: f64) -> Result<MapColumn, TrimError> {
        let m = TrimInput::ShaftAngle.apply(self.maneuver, shaft_angle_rad);
        let mut scan = Trimmer::new(self.scan_model, &m, self.options.scan_trim);
        let brief_options = TrimOptions {
            max_iterations: 4,
            max_march_revs: 0,
            ..self.options.scan_trim
        };
        let mut brief = Trimmer::new(self.scan_model, &m, brief_options);
        let coarse_options = EquilibriumOptions {
            trim: self.options.root_trim,
            omega_tolerance: 1e-5,
            ..self.options.equilibrium
        };
        let mut coarse = TorqueAnalysis::new(self.root_model, &m, coarse_options);
        let mut fine = TorqueAnalysis::new(self.model, &m, self.options.equilibrium);
        // Scanned from the top: the flapping is best damped at high Ω.
        let n = self.omegas.len();
        let mut curve: Vec<(f64, Option<f64>)> = vec![(0.0, None); n];
        let mut chords: Vec<Option<Chord>> = vec![None; n];
        let mut above: Option<ScanPoint> = None;
        for k in (0..n).rev() {
            let w = self.omegas[k];
            let result = self.scan_trim(&mut scan, &mut brief, k, shaft_angle_rad, above.as_ref());
            chords[k] = scan.chord().cloned();
            match result {
                Some(Ok(t)) => {
                    curve[k] = (w, Some(t.0));
                    coarse.remember_state(w, t.1.clone());
                    let before = match self.memory[k].take() {
                        Some(Memory::Converged {
                            shaft_angle_rad,
                            state,
                            ..
                        }) => Some((shaft_angle_rad, state)),
                        _ => None,
                    };
                    self.memory[k] = Some(Memory::Converged {
                        shaft_angle_rad,
                        state: t.1.clone(),
                        before,
                        chord: scan.chord().cloned(),
                    });
                    above = Some(t);
                }
                _ => {
                    curve[k] = (w, None);
                    self.memory[k] = Some(Memory::Failed);
                    above = None;
                }
            }
        }
        // Brackets of a sign change: from the scan, and around a pair of
        // roots (unstable below stable) of the last column that may now lie
        // inside one scan interval, near the fold where the pair meets: there
        // ⟨Q⟩ is positive between them (where the predicted roots' midpoint
        // is) and negative at both scan points.
        // (scan interval, (Ω, ⟨Q⟩) at the low end, at the high end)
        type Point = (f64, f64);
        let mut brackets: Vec<(usize, Point, Point)> = Vec::new();
        for (k, pair) in curve.windows(2).enumerate() {
            if let [(w0, Some(q0)), (w1, Some(q1))] = *pair {
                if q0 == 0.0 || q0.signum() != q1.signum() {
                    brackets.push((k, (w0, q0), (w1, q1)));
                }
            }
        }
        for mid in self.hidden_pair_midpoints(shaft_angle_rad) {
            let Some(k) = curve.windows(2).position(|p| p[0].0 <= mid && mid < p[1].0) else {
                continue;
            };
            let [(w0, Some(q0)), (w1, Some(q1))] = [curve[k], curve[k + 1]] else {
                continue;
            };
            if q0 < 0.0 && q1 < 0.0 && brackets.iter().all(|b| b.0 != k) {
                if let Some(c) = &chords[k] {
                    coarse.set_chord(c.clone());
                }
                if let Ok(q) = coarse.net_torque(mid) {
                    if q > 0.0 {
                        brackets.extend([(k, (w0, q0), (mid, q)), (k, (mid, q), (w1, q1))]);
                    }
                }
            }
        }
        brackets.sort_by(|a, b| a.1 .0.total_cmp(&b.1 .0));
        let mut equilibria = Vec::new();
        let mut root_chords = Vec::new();
        for (k, (w0, q0), (w1, q1)) in brackets {
            let predicted = self.predict_root(shaft_angle_rad, w0, w1, q0 > q1);
            // The chord of the root trim nearest in Ω at the last shaft
            // angle (the roots' own resolution), else the scan's.
            let target = predicted.unwrap_or(0.5 * (w0 + w1));
            let chord = self
                .root_chords
                .iter()
                .min_by(|a, b| (a.0 - target).abs().total_cmp(&(b.0 - target).abs()))
                .filter(|(w, _)| (w / target - 1.0).abs() < 0.05)
                .map(|(_, c)| c)
                .or(chords[k].as_ref());
            if let Some(c) = chord {
                coarse.set_chord(c.clone());
            }
            // The narrow bracket stays inside the scan's sign change.
            let near = predicted.and_then(|w| {
                let d = PREDICTED_BRACKET * w;
                let (lo, hi) = ((w - d).max(w0), (w + d).min(w1));
                (lo < hi)
                    .then(|| coarse.refine(lo, hi).ok().flatten())
                    .flatten()
            });
            let Some(rough) = near.or_else(|| refine_around(&mut coarse, w0, w1, &self.options))
            else {
                continue;
            };
            if let Some(c) = coarse.chord() {
                root_chords.push((rough.omega_rad_s, c.clone()));
            }
            if !self.options.full_accuracy {
                equilibria.push(rough);
                continue;
            }
            if let Some(c) = &chords[k] {
                fine.set_chord(c.clone());
            }
            let w = rough.omega_rad_s;
            fine.remember_state(w, rough.trim.state);
            let d = 1e-3 * w;
            let refined = match fine.refine((w - d).max(w0), (w + d).min(w1)) {
                Ok(Some(e)) => Some(e),
                // The full-accuracy root lies outside the narrow bracket.
                _ => refine_around(&mut fine, w0, w1, &self.options),
            };
            equilibria.extend(refined);
        }
        let points = equilibria
            .iter()
            .map(|e| BranchPoint {
                shaft_angle_rad,
                omega_rad_s: e.omega_rad_s,
                stable: e.stability == Stability::Stable,
            })
            .collect();
        self.branches.swap(0, 1);
        self.branches[1] = points;
        self.root_chords = root_chords;
        Ok(MapColumn {
            shaft_angle_rad,
            equilibria,
            failed_scan_points: curve.iter().filter(|p| p.1.is_none()).count(),
        })
    }
}

/// The root of a scan's sign change in [w0, w1] at `analysis`'s resolution.
/// That resolution is finer than the scan's, so a root just inside one end
/// can lie just outside it: then the bracket is extended by 1 % of Ω on that
/// side, within the map's rotor-speed range.
fn refine_around(
    analysis: &mut TorqueAnalysis,
    w0: f64,
    w1: f64,
    options: &MapOptions,
) -> Option<Equilibrium> {
    let extension = 0.01 * w1;
    let below = (w0 - extension).max(options.speeds.lo_rad_s());
    let above = (w1 + extension).min(options.speeds.hi_rad_s());
    [(w0, w1), (below, w0), (w1, above)]
        .into_iter()
        .filter(|(lo, hi)| *lo > 0.0 && lo < hi)
        .find_map(|(lo, hi)| analysis.refine(lo, hi).ok().flatten())
}

/// The model at the scan's and at the roots' quadrature.
fn reduced_models(model: &RotorModel, options: &MapOptions) -> (RotorModel, RotorModel) {
    let with = |(n_lift, n_tip): (usize, usize)| model.clone().with_quadrature(n_lift, n_tip);
    (with(options.scan_quadrature), with(options.root_quadrature))
}

/// The equilibria at one shaft angle (`maneuver`'s other inputs at t = 0).
pub fn map_column(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angle_rad: f64,
    options: &MapOptions,
) -> Result<MapColumn, TrimError> {
    let (scan_model, root_model) = reduced_models(model, options);
    ColumnScanner::new(model, &scan_model, &root_model, maneuver, options).column(shaft_angle_rad)
}

/// The equilibria at each shaft angle, in the order given. The columns are
/// built in that order, each warm-started from the one before (the flapping
/// follows its branch as the shaft angle changes, as in a wind tunnel run),
/// so give the angles monotonic.
pub fn shaft_angle_map(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angles_rad: &[f64],
    options: &MapOptions,
) -> Result<Vec<MapColumn>, TrimError> {
    let (scan_model, root_model) = reduced_models(model, options);
    let mut scanner = ColumnScanner::new(model, &scan_model, &root_model, maneuver, options);
    shaft_angles_rad
        .iter()
        .map(|&a| scanner.column(a))
        .collect()
}

/// The smallest shaft angle with a stable autorotation.
#[derive(Clone, Debug, PartialEq)]
pub struct MinimumAngle {
    /// The smallest autorotating shaft angle found, rad (to the bisection tolerance).
    pub shaft_angle_rad: f64,
    /// The autorotation there.
    pub equilibrium: Equilibrium,
}

/// An equilibrium map over `shaft_angles_rad` (sorted, ascending or
/// descending) and the smallest shaft angle that autorotates by `criterion`:
/// the smallest map angle that does, bisected against the map angle below
/// it to `tolerance_rad` (each bisection column warm-started from the
/// autorotating one). The minimum is `None` when no angle autorotates.
pub fn minimum_shaft_angle_map(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angles_rad: &[f64],
    criterion: Criterion,
    options: &MapOptions,
    tolerance_rad: f64,
) -> Result<(Vec<MapColumn>, Option<MinimumAngle>), TrimError> {
    let max_mu = options.equilibrium.max_autorotation_advance_ratio;
    let (_, root_model) = reduced_models(model, options);
    minimum_angle_by(
        model,
        maneuver,
        shaft_angles_rad,
        options,
        tolerance_rad,
        |column| match criterion {
            Criterion::Release { omega0_rad_s } => {
                reached_from(&root_model, maneuver, options, column, omega0_rad_s)
            }
            Criterion::Exists => Ok(column.autorotates(criterion, max_mu).cloned()),
        },
    )
}

/// The autorotation a rotor released at `omega_rad_s` (> 0; else none) reaches in `column`
/// (docs/theory.md §19, "Release check")
/// ([`MapColumn::release`]), checked against the sign of ⟨Q⟩ at the release
/// speed itself: a rotor that must speed up to its target has ⟨Q⟩ > 0
/// there, one that must slow down ⟨Q⟩ < 0. Where the scan missed a close
/// pair of equilibria between the release speed and the target (near a
/// fold the hump speed approaches the stable root) the signs disagree, and
/// the rotor goes the way its torque says: it does not reach the target.
fn reached_from(
    root_model: &RotorModel,
    maneuver: &Maneuver,
    options: &MapOptions,
    column: &MapColumn,
    omega_rad_s: f64,
) -> Result<Option<Equilibrium>, TrimError> {
    let max_mu = options.equilibrium.max_autorotation_advance_ratio;
    if omega_rad_s.is_nan() || omega_rad_s <= 0.0 {
        return Ok(None); // stopped (or turning backwards) before the release counts
    }
    let criterion = Criterion::Release {
        omega0_rad_s: omega_rad_s,
    };
    let Some(target) = column.autorotates(criterion, max_mu).cloned() else {
        return Ok(None);
    };
    if target.omega_rad_s == omega_rad_s {
        return Ok(Some(target));
    }
    let at = TrimInput::ShaftAngle.apply(maneuver, column.shaft_angle_rad);
    let equilibrium = EquilibriumOptions {
        trim: options.root_trim,
        ..options.equilibrium
    };
    // Where no periodic trim exists at the release speed (flapping without
    // a periodic state, μ > 1) the sign cannot be checked: the basins decide.
    let Ok(torque) = TorqueAnalysis::new(root_model, &at, equilibrium).net_torque(omega_rad_s)
    else {
        return Ok(Some(target));
    };
    let speeds_up = target.omega_rad_s > omega_rad_s;
    Ok((speeds_up == (torque > 0.0)).then_some(target))
}

/// The paper's Table 3 procedure as the experiment was run (docs/theory.md
/// §17): the model spun to `omega0_rad_s` in still air, the drive removed as
/// the tunnel starts, the tunnel speed rising linearly from 0 to the
/// manoeuvre's airspeed over `ramp_s`; at each shaft angle the rotor speed
/// at the end of the ramp is simulated ([`ramped_release_speed`]) and the
/// rotor then goes to the stable equilibrium of the full-speed map whose
/// basin that speed lies in. `ramp_s = 0` is [`Criterion::Release`].
/// Returns the map and the smallest shaft angle that autorotates, bisected
/// to `tolerance_rad`.
pub fn minimum_shaft_angle_ramped(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angles_rad: &[f64],
    omega0_rad_s: f64,
    ramp_s: f64,
    options: &MapOptions,
    tolerance_rad: f64,
) -> Result<(Vec<MapColumn>, Option<MinimumAngle>), TrimError> {
    let max_mu = options.equilibrium.max_autorotation_advance_ratio;
    // The ramp runs at the roots' resolution (Δψ = 3°, 12 + 4 points; the
    // scan's 5° and 8 + 3 can diverge as a slowing rotor reaches high μ).
    let (_, ramp_model) = reduced_models(model, options);
    minimum_angle_by(
        model,
        maneuver,
        shaft_angles_rad,
        options,
        tolerance_rad,
        |column| {
            if column.autorotation(max_mu).is_none() {
                return Ok(None); // nothing to reach, whatever the ramp does
            }
            let omega = ramped_release_speed(
                &ramp_model,
                maneuver,
                column.shaft_angle_rad,
                omega0_rad_s,
                ramp_s,
                options.root_trim.step_rad,
            )?;
            reached_from(&ramp_model, maneuver, options, column, omega)
        },
    )
}

/// Rotor speed at the end of a tunnel ramp, rad/s: the rotor at
/// `omega0_rad_s` with its flapping and inflow settled in still air (10
/// revolutions at fixed Ω), then free, while the air speed past the fixed
/// pivot rises linearly from 0 to `maneuver`'s airspeed over `ramp_s`
/// (shaft angle `shaft_angle_rad`, the manoeuvre's collective), integrated
/// at azimuth step `step_rad`. A rotor that stops in the ramp returns its
/// (small or negative) speed. `ramp_s ≤ 0` returns `omega0_rad_s`.
pub fn ramped_release_speed(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angle_rad: f64,
    omega0_rad_s: f64,
    ramp_s: f64,
    step_rad: f64,
) -> Result<f64, TrimError> {
    use crate::schedule::{Interpolation, Schedule};
    use crate::simulate::{simulate, InitialConditions, NullRecorder, Settle, SimulationSpec};
    if ramp_s <= 0.0 {
        return Ok(omega0_rad_s);
    }
    let steady = maneuver.inputs(0.0);
    let ramp = Maneuver {
        shaft_angle_rad: Schedule::Constant(shaft_angle_rad),
        airspeed_m_s: Schedule::Table {
            t_s: vec![0.0, ramp_s],
            values: vec![0.0, steady.airspeed_m_s],
            interpolation: Interpolation::Linear,
        },
        collective_rad: Schedule::Constant(steady.collective_rad),
        external_torque_nm: Schedule::Constant(steady.external_torque_nm),
        fixed_pivot: true,
    };
    let mut spec = SimulationSpec::for_rotor_speed(ramp_s, omega0_rad_s).with_step(step_rad);
    spec.settle = Settle::Revolutions(10);
    let init = InitialConditions::uniform(model.blades(), omega0_rad_s, 0.0);
    let summary = simulate(model, &ramp, &init, &spec, &mut NullRecorder)
        .map_err(|e| TrimError::Initial(format!("tunnel ramp: {e}")))?;
    Ok(summary.final_state[crate::rotor_system::StateLayout::OMEGA])
}

/// The smallest of `shaft_angles_rad` (from the top, columns warm-started in
/// order) that autorotates by `judge`, bisected against the next angle below
/// from clones of the scanner state.
fn minimum_angle_by(
    model: &RotorModel,
    maneuver: &Maneuver,
    shaft_angles_rad: &[f64],
    options: &MapOptions,
    tolerance_rad: f64,
    mut judge: impl FnMut(&MapColumn) -> Result<Option<Equilibrium>, TrimError>,
) -> Result<(Vec<MapColumn>, Option<MinimumAngle>), TrimError> {
    let (scan_model, root_model) = reduced_models(model, options);
    let mut scanner = ColumnScanner::new(model, &scan_model, &root_model, maneuver, options);
    let mut columns = Vec::with_capacity(shaft_angles_rad.len());
    // The scanner just after each autorotating column, to bisect from, and
    // that column's autorotation.
    let mut after = Vec::with_capacity(shaft_angles_rad.len());
    for &a in shaft_angles_rad {
        let column = scanner.column(a)?;
        let reached = judge(&column)?;
        after.push(reached.map(|e| (scanner.clone(), e)));
        columns.push(column);
    }
    let lowest = (0..columns.len())
        .filter(|&i| after[i].is_some())
        .min_by(|&i, &j| {
            columns[i]
                .shaft_angle_rad
                .total_cmp(&columns[j].shaft_angle_rad)
        });
    let Some(i) = lowest else {
        return Ok((columns, None));
    };
    let mut hi = columns[i].shaft_angle_rad;
    let below = columns
        .iter()
        .map(|c| c.shaft_angle_rad)
        .filter(|&a| a < hi)
        .max_by(f64::total_cmp);
    let (mut from, mut best) = after[i].take().expect("autorotating column");
    if let Some(mut lo) = below {
        while hi - lo > tolerance_rad {
            let mid = 0.5 * (lo + hi);
            let mut trial = from.clone();
            let column = trial.column(mid)?;
            match judge(&column)? {
                Some(e) => {
                    best = e;
                    hi = mid;
                    from = trial;
                }
                None => lo = mid,
            }
        }
    }
    let minimum = Some(MinimumAngle {
        shaft_angle_rad: hi,
        equilibrium: best,
    });
    Ok((columns, minimum))
}

/// The minimum shaft angle with a stable autorotation ([`Criterion::Exists`])
/// given a map already computed (columns sorted by angle): the first
/// autorotating column bisected against the one below it. Prefer
/// [`minimum_shaft_angle_map`], which bisects from warm starts.
pub fn minimum_autorotation_angle(
    model: &RotorModel,
    maneuver: &Maneuver,
    map: &[MapColumn],
    options: &MapOptions,
    tolerance_rad: f64,
) -> Result<Option<MinimumAngle>, TrimError> {
    let max_mu = options.equilibrium.max_autorotation_advance_ratio;
    let Some(k) = map
        .iter()
        .enumerate()
        .filter(|(_, c)| c.autorotation(max_mu).is_some())
        .min_by(|a, b| a.1.shaft_angle_rad.total_cmp(&b.1.shaft_angle_rad))
        .map(|(k, _)| k)
    else {
        return Ok(None);
    };
    let hi = map[k].shaft_angle_rad;
    let below = map
        .iter()
        .map(|c| c.shaft_angle_rad)
        .filter(|&a| a < hi)
        .max_by(f64::total_cmp);
    let angles: Vec<f64> = [hi].into_iter().chain(below).collect();
    let (_, minimum) = minimum_shaft_angle_map(
        model,
        maneuver,
        &angles,
        Criterion::Exists,
        options,
        tolerance_rad,
    )?;
    Ok(minimum)
}
