//! The numbers of a periodic trim as every steady output reports them
//! (`trim.json`, `equilibria.json`, `hump.json`, `sweep.csv`): unit-suffixed
//! names, degrees and rpm, and the readable table `trim` prints.
//!
//! Loads are revolution averages in shaft axes (lift and drag in wind axes);
//! the side force has the sign convention of `history.csv`
//! ([`crate::output::derive`]); flap harmonics are
//! blade 1's, $\beta = a_0 - a_1\cos\psi - b_1\sin\psi - a_2\cos2\psi - b_2\sin2\psi$.

use autorotor_core::model::units::{rad_s_to_rpm, rad_to_deg, rpm_to_rad_s};
use autorotor_core::rotor_system::RotorModel;
use autorotor_core::steady::equilibria::{Crossing, Equilibrium, ReleaseOutcome, Stability};
use autorotor_core::steady::trim::PeriodicTrim;
use serde::{Deserialize, Serialize};

use super::{Scan, SteadyInputs};
use crate::config::Resolved;
use crate::format::{significant as sig, user_units};

/// The first fields of every steady JSON file (`trim.json`,
/// `equilibria.json`, `hump.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Header {
    pub autorotor_version: &'static str,
    pub preset: Option<String>,
    /// The steady inputs (the manoeuvre at t = 0).
    pub inputs: SteadyInputs,
}

impl Header {
    pub fn new(res: &Resolved, inputs: SteadyInputs) -> Header {
        Header {
            autorotor_version: env!("CARGO_PKG_VERSION"),
            preset: res.preset.clone(),
            inputs,
        }
    }
}

/// The scan of `[equilibria]` in the JSON files.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ScanJson {
    pub min_rotor_speed_rpm: f64,
    pub max_rotor_speed_rpm: f64,
    pub points: usize,
    /// Scan points whose periodic trim converged.
    pub converged_points: usize,
}

impl ScanJson {
    pub fn new(scan: &Scan, converged_points: usize) -> ScanJson {
        ScanJson {
            min_rotor_speed_rpm: scan.min_rpm,
            max_rotor_speed_rpm: scan.max_rpm,
            points: scan.speeds.points(),
            converged_points,
        }
    }
}

/// One periodic trim, in user units. Every number is finite
/// ([`TrimSummary::new`] refuses a trim with a non-finite result).
///
/// Built only by [`TrimSummary::new`] from the core's [`PeriodicTrim`]: its
/// loads (`thrust_n` to `inflow_ratio`) are the trim's
/// [`RevolutionAverages`](autorotor_core::steady::trim::RevolutionAverages)
/// in the same SI units, with the side force in `history.csv`'s sign
/// convention (the rotation's lateral sign), λ named `inflow_ratio` and
/// the lift-to-drag ratio added; the rest is the trim's rotor speed (rpm
/// and rad/s), blade 1's flapping (degrees) and the solver's numbers. It is
/// not a copy of one core type but the record the steady outputs write and
/// the sweep's part files read back (serde; the core has none), so it keeps
/// its own fields.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrimSummary {
    pub rotor_speed_rpm: f64,
    pub rotor_speed_rad_s: f64,
    pub thrust_n: f64,
    pub h_force_n: f64,
    pub side_force_n: f64,
    /// Aerodynamic torque ΣQ (positive accelerating), N·m.
    pub aero_torque_nm: f64,
    /// Net torque of the rotor-speed equation (> 0: a released rotor speeds up), N·m.
    pub net_torque_nm: f64,
    pub profile_power_w: f64,
    pub lift_n: f64,
    pub drag_n: f64,
    /// None when the drag is zero.
    #[serde(deserialize_with = "crate::format::required")]
    pub lift_to_drag: Option<f64>,
    pub induced_velocity_m_s: f64,
    pub c_t: f64,
    pub c_h: f64,
    /// Required-torque coefficient −ΣQ/(ρA(ΩR)²R).
    pub c_q: f64,
    pub mu: f64,
    pub inflow_ratio: f64,
    pub a0_deg: f64,
    pub a1_deg: f64,
    pub b1_deg: f64,
    pub a2_deg: f64,
    pub b2_deg: f64,
    /// Blade 1's flap angle at ψ = 0° (downwind) and 180°.
    pub beta_psi0_deg: f64,
    pub beta_psi180_deg: f64,
    pub iterations: usize,
    /// Periodicity residual of the trim, rad.
    pub periodicity_residual_rad: f64,
    /// Revolution-mean Glauert residual relative to T/(2ρA).
    pub glauert_residual: f64,
}

/// Rotor speed in rpm, the shortest decimal that converts back to `omega_rad_s`.
pub fn rpm_of(omega_rad_s: f64) -> f64 {
    user_units(omega_rad_s, rad_s_to_rpm, rpm_to_rad_s)
}

impl TrimSummary {
    /// The summary of `t`, or why it cannot be reported.
    pub fn new(t: &PeriodicTrim, model: &RotorModel) -> Result<TrimSummary, String> {
        let a = &t.averages;
        let h = &t.harmonics;
        let s = TrimSummary {
            rotor_speed_rpm: rpm_of(t.omega_rad_s),
            rotor_speed_rad_s: t.omega_rad_s,
            thrust_n: a.thrust_n,
            h_force_n: a.h_force_n,
            side_force_n: a.side_force_n * model.rotor.rotation.lateral_sign(),
            aero_torque_nm: a.aero_torque_nm,
            net_torque_nm: a.net_torque_nm,
            profile_power_w: a.profile_power_w,
            lift_n: a.lift_n,
            drag_n: a.drag_n,
            lift_to_drag: a.lift_to_drag().filter(|v| v.is_finite()),
            induced_velocity_m_s: a.induced_velocity_m_s,
            c_t: a.c_t,
            c_h: a.c_h,
            c_q: a.c_q,
            mu: a.mu,
            inflow_ratio: a.lambda,
            a0_deg: rad_to_deg(h.a0),
            a1_deg: rad_to_deg(h.a1),
            b1_deg: rad_to_deg(h.b1),
            a2_deg: rad_to_deg(h.a2),
            b2_deg: rad_to_deg(h.b2),
            beta_psi0_deg: rad_to_deg(t.flap_at_0_rad),
            beta_psi180_deg: rad_to_deg(t.flap_at_180_rad),
            iterations: t.iterations,
            periodicity_residual_rad: t.residual,
            glauert_residual: t.glauert_residual,
        };
        if s.numbers().iter().all(|(_, v)| v.is_finite()) {
            Ok(s)
        } else {
            Err(format!(
                "the periodic trim at {} rpm has non-finite loads or flapping",
                sig(s.rotor_speed_rpm, 5)
            ))
        }
    }

    /// Every number with its name (`lift_to_drag` and `iterations` excepted).
    fn numbers(&self) -> [(&'static str, f64); 26] {
        [
            ("rotor_speed_rpm", self.rotor_speed_rpm),
            ("rotor_speed_rad_s", self.rotor_speed_rad_s),
            ("thrust_n", self.thrust_n),
            ("h_force_n", self.h_force_n),
            ("side_force_n", self.side_force_n),
            ("aero_torque_nm", self.aero_torque_nm),
            ("net_torque_nm", self.net_torque_nm),
            ("profile_power_w", self.profile_power_w),
            ("lift_n", self.lift_n),
            ("drag_n", self.drag_n),
            ("induced_velocity_m_s", self.induced_velocity_m_s),
            ("c_t", self.c_t),
            ("c_h", self.c_h),
            ("c_q", self.c_q),
            ("mu", self.mu),
            ("inflow_ratio", self.inflow_ratio),
            ("a0_deg", self.a0_deg),
            ("a1_deg", self.a1_deg),
            ("b1_deg", self.b1_deg),
            ("a2_deg", self.a2_deg),
            ("b2_deg", self.b2_deg),
            ("beta_psi0_deg", self.beta_psi0_deg),
            ("beta_psi180_deg", self.beta_psi180_deg),
            ("periodicity_residual_rad", self.periodicity_residual_rad),
            ("glauert_residual", self.glauert_residual),
            ("iterations", self.iterations as f64),
        ]
    }

    /// The readable table of `autorotor trim`.
    pub fn table(&self) -> String {
        let g = |v: f64| sig(v, 6);
        let rows: Vec<(String, String)> = vec![
            (
                "rotor speed".into(),
                format!(
                    "{} rpm ({} rad/s)",
                    g(self.rotor_speed_rpm),
                    g(self.rotor_speed_rad_s)
                ),
            ),
            (
                "thrust T, H-force, side force Y".into(),
                format!(
                    "{} N, {} N, {} N",
                    g(self.thrust_n),
                    g(self.h_force_n),
                    g(self.side_force_n)
                ),
            ),
            (
                "torque Q: aerodynamic, net".into(),
                format!(
                    "{} N·m, {} N·m",
                    g(self.aero_torque_nm),
                    g(self.net_torque_nm)
                ),
            ),
            (
                "C_T, C_H, C_Q".into(),
                format!("{}, {}, {}", g(self.c_t), g(self.c_h), g(self.c_q)),
            ),
            (
                "lift, drag, L/D".into(),
                format!(
                    "{} N, {} N, {}",
                    g(self.lift_n),
                    g(self.drag_n),
                    self.lift_to_drag.map_or("-".into(), g)
                ),
            ),
            (
                "mu, inflow_ratio, v_i".into(),
                format!(
                    "{}, {}, {} m/s",
                    g(self.mu),
                    g(self.inflow_ratio),
                    g(self.induced_velocity_m_s)
                ),
            ),
            (
                "flapping a0, a1, b1, a2, b2".into(),
                format!(
                    "{}°, {}°, {}°, {}°, {}°",
                    sig(self.a0_deg, 5),
                    sig(self.a1_deg, 5),
                    sig(self.b1_deg, 5),
                    sig(self.a2_deg, 5),
                    sig(self.b2_deg, 5)
                ),
            ),
            (
                "beta at psi = 0°, 180°".into(),
                format!(
                    "{}°, {}°",
                    sig(self.beta_psi0_deg, 5),
                    sig(self.beta_psi180_deg, 5)
                ),
            ),
            (
                "solver".into(),
                format!(
                    "{} iterations, periodicity residual {:.1e} rad, Glauert residual {:.1e}",
                    self.iterations, self.periodicity_residual_rad, self.glauert_residual
                ),
            ),
        ];
        let width = rows
            .iter()
            .map(|(k, _)| k.chars().count())
            .max()
            .unwrap_or(0);
        rows.iter()
            .map(|(k, v)| format!("  {k:<width$}  {v}\n"))
            .collect()
    }
}

/// "stable" / "unstable".
pub fn stability_name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Unstable => "unstable",
    }
}

/// Where an equilibrium is and how ⟨Q⟩ crosses zero there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Classification {
    pub rotor_speed_rpm: f64,
    pub rotor_speed_rad_s: f64,
    pub stability: &'static str,
    /// "root" (⟨Q⟩ passes through zero) or "jump" (⟨Q⟩ jumps across zero:
    /// the flapping changes branch).
    pub crossing: &'static str,
    pub torque_slope_nm_s_rad: Option<f64>,
    pub torque_jump_nm: Option<f64>,
}

impl Classification {
    pub fn new(e: &Equilibrium) -> Classification {
        let (crossing, slope, jump) = match e.crossing {
            Crossing::Root {
                torque_slope_nm_s_rad,
            } => ("root", finite(torque_slope_nm_s_rad), None),
            Crossing::Jump { jump_nm } => ("jump", None, finite(jump_nm)),
        };
        Classification {
            rotor_speed_rpm: rpm_of(e.omega_rad_s),
            rotor_speed_rad_s: e.omega_rad_s,
            stability: stability_name(e.stability),
            crossing,
            torque_slope_nm_s_rad: slope,
            torque_jump_nm: jump,
        }
    }

    /// "375.61 rpm (39.334 rad/s), stable, root with d⟨Q⟩/dΩ = −12.3 N·m·s/rad".
    pub fn describe(&self) -> String {
        let crossing = match (self.torque_slope_nm_s_rad, self.torque_jump_nm) {
            (Some(s), _) => format!("root with d⟨Q⟩/dΩ = {} N·m·s/rad", sig(s, 4)),
            (None, Some(j)) => format!(
                "⟨Q⟩ jumps by {} N·m across zero (the flapping changes branch)",
                sig(j, 4)
            ),
            (None, None) => self.crossing.to_string(),
        };
        format!(
            "{} rpm ({} rad/s), {}, {crossing}",
            sig(self.rotor_speed_rpm, 6),
            sig(self.rotor_speed_rad_s, 5),
            self.stability,
        )
    }
}

/// An equilibrium in `equilibria.json` and `hump.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EquilibriumJson {
    #[serde(flatten)]
    pub classification: Classification,
    pub trim: TrimSummary,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl EquilibriumJson {
    pub fn new(e: &Equilibrium, model: &RotorModel) -> Result<EquilibriumJson, String> {
        Ok(EquilibriumJson {
            classification: Classification::new(e),
            trim: TrimSummary::new(&e.trim, model)?,
        })
    }

    /// The classification with μ and C_T.
    pub fn describe(&self) -> String {
        format!(
            "{}; mu = {}, C_T = {}",
            self.classification.describe(),
            sig(self.trim.mu, 4),
            sig(self.trim.c_t, 4)
        )
    }
}

/// What a rotor released at the release speed does, for the JSON files.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReleaseJson {
    pub release_rotor_speed_rpm: f64,
    /// "settles", "stops", "overspeeds" or "unknown".
    pub outcome: &'static str,
    /// The stable equilibrium it settles at ("settles" only).
    pub settles_at_rpm: Option<f64>,
}

impl ReleaseJson {
    pub fn new(release_rpm: f64, o: &ReleaseOutcome) -> ReleaseJson {
        let (outcome, at) = match o {
            ReleaseOutcome::Settles { omega_rad_s } => ("settles", Some(rpm_of(*omega_rad_s))),
            ReleaseOutcome::Stops => ("stops", None),
            ReleaseOutcome::Overspeeds => ("overspeeds", None),
            ReleaseOutcome::Unknown => ("unknown", None),
        };
        ReleaseJson {
            release_rotor_speed_rpm: release_rpm,
            outcome,
            settles_at_rpm: at,
        }
    }

    /// "released at 725.76 rpm the rotor slows down to the stable autorotation at 523.4 rpm".
    /// The direction follows from the release speed and the equilibrium it
    /// reaches.
    pub fn describe(&self) -> String {
        let at = format!(
            "released at {} rpm the rotor",
            sig(self.release_rotor_speed_rpm, 6)
        );
        match (self.outcome, self.settles_at_rpm) {
            ("settles", Some(w)) => {
                let how = if w > self.release_rotor_speed_rpm {
                    "speeds up to"
                } else if w < self.release_rotor_speed_rpm {
                    "slows down to"
                } else {
                    "stays at"
                };
                format!("{at} {how} the stable autorotation at {} rpm", sig(w, 6))
            }
            ("stops", _) => format!(
                "{at} slows down with no stable equilibrium below: it stops (and may reverse)"
            ),
            ("overspeeds", _) => {
                format!("{at} speeds up beyond the top of the scanned range")
            }
            _ => format!(
                "{at}: unknown (the release speed is outside the scanned range, or its trims \
                 failed)"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use autorotor_core::aero::AeroModel;
    use autorotor_core::airfoil::Section;
    use autorotor_core::model::atmosphere::Atmosphere;
    use autorotor_core::model::presets;
    use autorotor_core::model::rotor::Rotation;
    use autorotor_core::model::units::deg_to_rad;
    use autorotor_core::rotor_system::{Maneuver, ModelOptions};
    use autorotor_core::steady::trim::{TrimOptions, Trimmer};

    /// The loads are the core's revolution averages unchanged but for the
    /// side force's sign convention; the angles are the trim's in degrees.
    #[test]
    fn loads_are_the_core_averages() {
        let p = presets::find("prototype-30ft").unwrap();
        for rotation in [Rotation::CounterClockwise, Rotation::Clockwise] {
            let mut rotor = p.rotor.clone();
            rotor.rotation = rotation;
            let model = RotorModel::new(
                rotor,
                AeroModel::Section(Section::Parametric(p.section)),
                Atmosphere::sea_level(),
                ModelOptions::default(),
            );
            let maneuver = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
            let t = Trimmer::new(&model, &maneuver, TrimOptions::default())
                .trim(rpm_to_rad_s(380.0), None)
                .unwrap();
            let s = TrimSummary::new(&t, &model).unwrap();
            let a = &t.averages;
            let loads = [
                (s.thrust_n, a.thrust_n),
                (s.h_force_n, a.h_force_n),
                (s.side_force_n, a.side_force_n * rotation.lateral_sign()),
                (s.aero_torque_nm, a.aero_torque_nm),
                (s.net_torque_nm, a.net_torque_nm),
                (s.profile_power_w, a.profile_power_w),
                (s.lift_n, a.lift_n),
                (s.drag_n, a.drag_n),
                (s.induced_velocity_m_s, a.induced_velocity_m_s),
                (s.c_t, a.c_t),
                (s.c_h, a.c_h),
                (s.c_q, a.c_q),
                (s.mu, a.mu),
                (s.inflow_ratio, a.lambda),
            ];
            for (i, (ours, core)) in loads.into_iter().enumerate() {
                assert_eq!(ours.to_bits(), core.to_bits(), "load {i}");
            }
            assert_eq!(s.lift_to_drag, a.lift_to_drag());
            assert_eq!(s.rotor_speed_rad_s, t.omega_rad_s);
            assert_eq!(s.rotor_speed_rpm, 380.0);
            assert_eq!(s.a1_deg, rad_to_deg(t.harmonics.a1));
            assert_eq!(s.beta_psi180_deg, rad_to_deg(t.flap_at_180_rad));
            assert_eq!(s.glauert_residual, t.glauert_residual);
        }
    }
}
