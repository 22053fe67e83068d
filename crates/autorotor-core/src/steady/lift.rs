//! Trim to a lift: the shaft angle (or the airspeed) at which the rotor's
//! free autorotation carries a given lift — the rotor of an aircraft of
//! weight W in level flight, L = n·W at load factor n (docs/theory.md §8.6).
//!
//! For each value of the adjusted input the rotor speed is free: the
//! autorotation is the fastest stable equilibrium of the torque curve
//! ([`autorotation_trim`]), and its revolution-mean rotor lift
//! $L = T\cos\alpha_s - H\sin\alpha_s$ (wind axes) is a function of the input
//! alone. The input range is scanned, and the first subinterval (from the low
//! end up) in which $L - L_{target}$ changes sign is refined by Brent's
//! method.
//!
//! A full autorotation trim scans the whole rotor-speed range with cold
//! trims; between nearby input values the equilibrium moves little, so each
//! evaluation after the first follows it from the previous one
//! ([`follow_autorotation`]: warm-started trims walked from the previous
//! speed in the direction of ⟨Q⟩ to the sign change, then refined), and
//! falls back to the full search when that walk finds no stable root. The
//! answer is checked with a full search at the value found: if the fastest
//! stable equilibrium there is not the one followed (another branch), the
//! trim reports it instead of returning a lift of the wrong branch.

use crate::numerics::roots::brent;
use crate::rotor_system::{Maneuver, RotorModel};
use crate::steady::equilibria::{
    autorotation_trim, Equilibrium, EquilibriumError, EquilibriumOptions, Stability,
    TorqueAnalysis, TrimInput,
};
use crate::steady::SpeedRange;

/// The input value at which the free autorotation carries the target lift.
#[derive(Clone, Debug, PartialEq)]
pub struct LiftTrim {
    /// The input's value, SI (rad or m/s).
    pub value: f64,
    /// The free autorotation there (its trim carries the loads).
    pub equilibrium: Equilibrium,
    /// The input values tried while bracketing and the rotor lift there, N
    /// (`None`: no stable autorotation in the search range), sorted.
    pub scanned: Vec<(f64, Option<f64>)>,
}

/// Why no input value carries the target lift.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LiftTrimError {
    /// The lift minus its target changes sign nowhere in the scanned range.
    #[error("no {input} in [{lo}, {hi}] (SI) gives an autorotation with rotor lift {target_lift_n:.1} N: lift (N) at the scanned values {}", scanned_text(.scanned))]
    NoSolution {
        /// Name of the input adjusted ([`TrimInput::name`]).
        input: &'static str,
        /// The lift sought, N.
        target_lift_n: f64,
        /// Low end of the range, SI.
        lo: f64,
        /// High end of the range, SI.
        hi: f64,
        /// The scanned values and the lift there (`None`: no autorotation).
        scanned: Vec<(f64, Option<f64>)>,
    },
    /// At the value found, the fastest stable equilibrium (a full search) is
    /// not the one followed from the scan: the lift belongs to another branch.
    #[error("{input} for rotor lift {target_lift_n:.1} N: at {value} (SI) the autorotation followed from the scan ({followed_rad_s:.4} rad/s) is not the fastest stable one ({fastest_rad_s:.4} rad/s): two branches")]
    Branches {
        /// Name of the input adjusted.
        input: &'static str,
        /// The lift sought, N.
        target_lift_n: f64,
        /// The input value found, SI.
        value: f64,
        /// Rotor speed of the followed equilibrium, rad/s.
        followed_rad_s: f64,
        /// Rotor speed of the fastest stable equilibrium, rad/s.
        fastest_rad_s: f64,
    },
    /// The lift jumps across the target: Brent's method closed in on a
    /// value where the free autorotation changes branch (its lift just below
    /// and just above differ by far more than the root tolerance allows).
    #[error("{input} for rotor lift {target_lift_n:.1} N: at {value} (SI) the free autorotation's lift jumps from {lift_lo_n:.1} N to {lift_hi_n:.1} N (a change of branch), not through the target")]
    Jump {
        /// Name of the input adjusted.
        input: &'static str,
        /// The lift sought, N.
        target_lift_n: f64,
        /// Where the jump is, SI.
        value: f64,
        /// Lift at the low end of Brent's last bracket, N.
        lift_lo_n: f64,
        /// Lift at the high end of Brent's last bracket, N.
        lift_hi_n: f64,
    },
    /// An autorotation trim inside the bracket failed, or Brent's method did
    /// not converge.
    #[error("{input} for rotor lift {target_lift_n:.1} N: {source}")]
    Refine {
        /// Name of the input adjusted.
        input: &'static str,
        /// The lift sought, N.
        target_lift_n: f64,
        /// What failed.
        source: EquilibriumError,
    },
}

fn scanned_text(scanned: &[(f64, Option<f64>)]) -> String {
    let items: Vec<String> = scanned
        .iter()
        .map(|(v, l)| match l {
            Some(l) => format!("{v:.5}: {l:.1}"),
            None => format!("{v:.5}: no autorotation"),
        })
        .collect();
    items.join(", ")
}

/// The value of `input` in [lo, hi] (SI) at which the free autorotation of
/// `model` in `maneuver` (its other inputs at t = 0) has rotor lift
/// `target_lift_n`. A bracket of the lift error is sought in steps of
/// (hi − lo)/`intervals`: from `start` (a guess inside the range, e.g. the
/// configured input) in the direction that brings the lift to the target
/// (up when it falls short: lift rises with shaft angle, airspeed and
/// collective), and, when that walk meets the end of the range or a value
/// without autorotation, from `lo` up. The bracket is refined by Brent's
/// method to `value_tolerance` (SI). At each input value the free
/// autorotation is searched in `speeds`.
#[allow(clippy::too_many_arguments)]
pub fn trim_to_lift(
    model: &RotorModel,
    maneuver: &Maneuver,
    input: TrimInput,
    target_lift_n: f64,
    lo: f64,
    hi: f64,
    intervals: usize,
    value_tolerance: f64,
    start: Option<f64>,
    speeds: SpeedRange,
    options: EquilibriumOptions,
) -> Result<LiftTrim, LiftTrimError> {
    let full = |value: f64| -> Result<Equilibrium, EquilibriumError> {
        autorotation_trim(model, &input.apply(maneuver, value), speeds, options)
    };
    // The last equilibrium found: where the next evaluation starts from.
    let mut last: Option<Equilibrium> = None;
    let mut autorotation = |value: f64| -> Result<Equilibrium, EquilibriumError> {
        let m = input.apply(maneuver, value);
        let followed = last
            .as_ref()
            .and_then(|e| follow_autorotation(model, &m, e, speeds, options));
        let e = match followed {
            Some(e) => e,
            None => full(value)?,
        };
        last = Some(e.clone());
        Ok(e)
    };
    let n = intervals.max(1);
    let step = (hi - lo) / n as f64;
    let mut scanned: Vec<(f64, Option<f64>)> = Vec::with_capacity(n + 1);
    let mut lift_at = |v: f64, scanned: &mut Vec<(f64, Option<f64>)>| {
        let lift = autorotation(v).ok().map(|e| e.trim.averages.lift_n);
        scanned.push((v, lift));
        lift
    };
    let crosses = |a: f64, b: f64| (a - target_lift_n) * (b - target_lift_n) <= 0.0;
    let mut bracket = None;
    // Walk from the guess towards the target lift.
    if let Some(start) = start.filter(|s| (lo..=hi).contains(s)) {
        if let Some(l0) = lift_at(start, &mut scanned) {
            let direction = if l0 < target_lift_n { 1.0 } else { -1.0 };
            let (mut v, mut l) = (start, l0);
            while bracket.is_none() {
                let next = (v + direction * step).clamp(lo, hi);
                if next == v {
                    break;
                }
                let Some(l_next) = lift_at(next, &mut scanned) else {
                    break;
                };
                if crosses(l, l_next) {
                    bracket = Some((v.min(next), v.max(next)));
                }
                (v, l) = (next, l_next);
            }
        }
    }
    // Otherwise scan from the low end up, stopping at the first sign change.
    if bracket.is_none() {
        let mut previous: Option<(f64, f64)> = None;
        for k in 0..=n {
            let v = lo + step * k as f64;
            let lift = lift_at(v, &mut scanned);
            if let (Some((v0, l0)), Some(l1)) = (previous, lift) {
                if crosses(l0, l1) {
                    bracket = Some((v0, v));
                    break;
                }
            }
            previous = lift.map(|l| (v, l));
        }
    }
    scanned.sort_by(|a, b| a.0.total_cmp(&b.0));
    scanned.dedup_by(|a, b| a.0 == b.0);
    let Some((v0, v1)) = bracket else {
        return Err(LiftTrimError::NoSolution {
            input: input.name(),
            target_lift_n,
            lo,
            hi,
            scanned,
        });
    };
    let refine_error = |source| LiftTrimError::Refine {
        input: input.name(),
        target_lift_n,
        source,
    };
    let mut failure = None;
    // Every evaluation (lift error by value), to tell a root from a jump
    // afterwards, and so that Brent sees the bracket's ends exactly as the
    // scan did (a followed and a fully searched autorotation agree only to
    // the trim's tolerance).
    let mut evaluated: Vec<(f64, f64)> = scanned
        .iter()
        .filter_map(|&(v, l)| l.map(|l| (v, l - target_lift_n)))
        .collect();
    let root = brent(
        |v| match evaluated.iter().find(|(x, _)| *x == v) {
            Some(&(_, error)) => error,
            None => match autorotation(v) {
                Ok(e) => {
                    let error = e.trim.averages.lift_n - target_lift_n;
                    evaluated.push((v, error));
                    error
                }
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            },
        },
        v0,
        v1,
        value_tolerance,
        100,
    );
    if let Some(e) = failure {
        return Err(refine_error(e));
    }
    let value = root
        .map_err(|reason| {
            refine_error(EquilibriumError::RootNotFound {
                what: input.name(),
                lo: v0,
                hi: v1,
                reason,
            })
        })?
        .x;
    // A root has a lift error of the order of the slope times the tolerance;
    // a jump keeps an error of the order of the lift (JUMP_RELATIVE_LIFT).
    // Brent's last bracket: the evaluations nearest the value on either
    // side of the target.
    let nearest = |above_target: bool| {
        evaluated
            .iter()
            .filter(|(_, e)| (*e >= 0.0) == above_target)
            .min_by(|a, b| (a.0 - value).abs().total_cmp(&(b.0 - value).abs()))
            .copied()
    };
    if let (Some((v_a, e_a)), Some((v_b, e_b))) = (nearest(false), nearest(true)) {
        if e_a.abs().min(e_b.abs()) > JUMP_RELATIVE_LIFT * target_lift_n.abs() {
            let ((_, lo), (_, hi)) = if v_a <= v_b {
                ((v_a, e_a), (v_b, e_b))
            } else {
                ((v_b, e_b), (v_a, e_a))
            };
            return Err(LiftTrimError::Jump {
                input: input.name(),
                target_lift_n,
                value,
                lift_lo_n: lo + target_lift_n,
                lift_hi_n: hi + target_lift_n,
            });
        }
    }
    let followed = autorotation(value).map_err(refine_error)?;
    let fastest = full(value).map_err(refine_error)?;
    let tolerance = 1e3 * options.omega_tolerance * fastest.omega_rad_s;
    if (followed.omega_rad_s - fastest.omega_rad_s).abs() > tolerance {
        return Err(LiftTrimError::Branches {
            input: input.name(),
            target_lift_n,
            value,
            followed_rad_s: followed.omega_rad_s,
            fastest_rad_s: fastest.omega_rad_s,
        });
    }
    Ok(LiftTrim {
        value,
        equilibrium: fastest,
        scanned,
    })
}

/// Largest lift error, relative to the target, of a root of the lift error
/// (at the root tolerance the error is many orders below it; a change of
/// branch leaves an error of the order of the lift itself).
const JUMP_RELATIVE_LIFT: f64 = 1e-4;

/// Relative step of the walk in [`follow_autorotation`]: under the 2 % within
/// which [`TorqueAnalysis::trim`] warm-starts from the previous trim.
const FOLLOW_STEP: f64 = 0.015;

/// The stable equilibrium of `maneuver` nearest `previous` (an equilibrium
/// of a nearby input value): ⟨Q⟩ is trimmed at the previous speed, warm from
/// its periodic state, then at steps of `FOLLOW_STEP` in the direction ⟨Q⟩
/// drives the rotor until it changes sign (at most 20 steps, inside the
/// range `speeds`), and the sign change is refined. `None` when no stable
/// root is met that way: the caller searches the whole range.
pub fn follow_autorotation(
    model: &RotorModel,
    maneuver: &Maneuver,
    previous: &Equilibrium,
    speeds: SpeedRange,
    options: EquilibriumOptions,
) -> Option<Equilibrium> {
    let mut analysis = TorqueAnalysis::new(model, maneuver, options);
    let w0 = previous.omega_rad_s;
    analysis.remember_state(w0, previous.trim.state.clone());
    let q0 = analysis.net_torque(w0).ok()?;
    let direction = if q0 > 0.0 { 1.0 } else { -1.0 };
    let (mut w, mut q) = (w0, q0);
    for _ in 0..20 {
        let next = w * (1.0 + direction * FOLLOW_STEP);
        if !speeds.contains(next) {
            return None;
        }
        let q_next = analysis.net_torque(next).ok()?;
        if q * q_next <= 0.0 {
            let (lo, hi) = if next < w { (next, w) } else { (w, next) };
            let e = analysis.refine(lo, hi).ok()??;
            return (e.stability == Stability::Stable).then_some(e);
        }
        (w, q) = (next, q_next);
    }
    None
}
