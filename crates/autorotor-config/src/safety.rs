//! A run's safety metrics and verdict in the user's units (docs/theory.md
//! §18): the `safety` section of `summary.json` and `safety.json`, the
//! rows of `revolutions.csv`, the hump speed at a run's final inputs, and
//! the text `autorotor safety` prints.

use autorotor_core::model::units::{rad_s_to_rpm, rad_to_deg};
use autorotor_core::rotor_system::{Inputs, Maneuver};
use autorotor_core::safety::{assess, HumpCheck, SafetyMetrics, SafetyRules, StopContact, Verdict};
use autorotor_core::schedule::Schedule;
use autorotor_core::simulate::Extreme;
use serde::Serialize;

use crate::format::csv_num;
use crate::steady::curve::CurveAnalysis;
use crate::steady::SteadySetup;

/// Columns of `revolutions.csv`: one row per complete revolution of blade 1.
pub const REVOLUTION_COLUMNS: [&str; 8] = [
    "revolution",
    "start_t_s",
    "end_t_s",
    "rotor_speed_rpm",
    "lift_n",
    "load_factor",
    "c_t",
    "mu",
];

/// The text of `revolutions.csv` (the load factor empty without an aircraft mass).
pub fn revolutions_csv(m: &SafetyMetrics) -> String {
    let mut out = REVOLUTION_COLUMNS.join(",");
    out.push('\n');
    for (k, r) in m.revolutions.iter().enumerate() {
        let cells = [
            (k + 1).to_string(),
            csv_num(r.start_t_s),
            csv_num(r.end_t_s),
            csv_num(rad_s_to_rpm(r.rotor_speed_rad_s)),
            csv_num(r.lift_n),
            r.load_factor.map(csv_num).unwrap_or_default(),
            csv_num(r.c_t),
            csv_num(r.mu),
        ];
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// The hump speed at `inputs` held constant: the torque curve of
/// `setup`'s `[equilibria]` scan at those inputs (docs/theory.md §8.4).
/// `None` when refining its equilibria failed (the verdict then says the
/// hump was not checked).
pub fn hump_at(setup: &SteadySetup, inputs: &Inputs) -> Option<HumpCheck> {
    let held = SteadySetup {
        maneuver: Maneuver {
            shaft_angle_rad: Schedule::Constant(inputs.shaft_angle_rad),
            airspeed_m_s: Schedule::Constant(inputs.airspeed_m_s),
            collective_rad: Schedule::Constant(inputs.collective_rad),
            external_torque_nm: Schedule::Constant(inputs.external_torque_nm),
            fixed_pivot: setup.maneuver.fixed_pivot,
        },
        model: setup.model.clone(),
        options: setup.options,
        scan: setup.scan.clone(),
    };
    let a = CurveAnalysis::run(&held);
    a.equilibria.as_ref().ok()?;
    Some(HumpCheck {
        hump_speed_rad_s: a.hump().map(|e| e.omega_rad_s),
        autorotation_rad_s: a.fastest_stable().map(|e| e.omega_rad_s),
        range_rad_s: (held.scan.speeds.lo_rad_s(), held.scan.speeds.hi_rad_s()),
    })
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct FindingJson {
    level: &'static str,
    rule: &'static str,
    text: String,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct LimitsJson {
    min_rotor_speed_rpm: Option<f64>,
    max_rotor_speed_rpm: Option<f64>,
    clearance_flap_deg: Option<f64>,
    aircraft_mass_kg: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct RotorSpeedJson {
    initial_rpm: f64,
    final_rpm: f64,
    min_rpm: f64,
    min_t_s: f64,
    max_rpm: f64,
    max_t_s: f64,
    /// Lowest and highest per-revolution mean; null without a complete revolution.
    revolution_mean_min_rpm: Option<f64>,
    revolution_mean_max_rpm: Option<f64>,
    /// Lowest instantaneous speed minus the minimum limit (negative: below it).
    min_margin_rpm: Option<f64>,
    /// The maximum limit minus the highest instantaneous speed.
    max_margin_rpm: Option<f64>,
    time_below_min_s: Option<f64>,
    time_above_max_s: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct LoadFactorJson {
    min: f64,
    min_t_s: f64,
    max: f64,
    max_t_s: f64,
    revolution_mean_min: Option<f64>,
    revolution_mean_max: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct RecoveryJson {
    threshold_rpm: f64,
    fell_below_at_s: Option<f64>,
    recovered_at_s: Option<f64>,
    /// From falling below to back above for good; 0: never below; null: not recovered.
    recovery_time_s: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct AzimuthFlapJson {
    blade: usize,
    /// At ψ = 0° (downwind, over the tail).
    aft_min_deg: Option<f64>,
    aft_min_t_s: Option<f64>,
    aft_max_deg: Option<f64>,
    aft_max_t_s: Option<f64>,
    /// At ψ = 180° (upwind, over the nose).
    fore_min_deg: Option<f64>,
    fore_min_t_s: Option<f64>,
    fore_max_deg: Option<f64>,
    fore_max_t_s: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct ContactJson {
    stop: &'static str,
    blade: usize,
    start_t_s: f64,
    end_t_s: Option<f64>,
    duration_s: f64,
    start_azimuth_deg: f64,
    peak_moment_nm: f64,
    peak_angle_deg: f64,
}

impl ContactJson {
    fn of(c: &StopContact, end_of_run_s: f64) -> ContactJson {
        ContactJson {
            stop: c.stop.name(),
            blade: c.blade,
            start_t_s: c.start_t_s,
            end_t_s: c.end_t_s,
            duration_s: c.duration_s(end_of_run_s),
            start_azimuth_deg: rad_to_deg(c.start_azimuth_rad),
            peak_moment_nm: c.peak_moment_nm,
            peak_angle_deg: rad_to_deg(c.peak_angle_rad),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct HumpJson {
    /// At the run's final inputs held constant; null: none in the range.
    hump_speed_rpm: Option<f64>,
    autorotation_rpm: Option<f64>,
    range_rpm: (f64, f64),
}

/// A run's safety metrics and verdict, in user units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SafetyJson {
    verdict: &'static str,
    reason: String,
    findings: Vec<FindingJson>,
    /// Whether the hump speed at the final inputs entered the verdict
    /// (`autorotor safety` computes it; `simulate` does not).
    hump_checked: bool,
    hump: Option<HumpJson>,
    limits: LimitsJson,
    rotor_speed: RotorSpeedJson,
    load_factor: Option<LoadFactorJson>,
    recovery: RecoveryJson,
    flap_at_azimuth: Vec<AzimuthFlapJson>,
    /// Closest approach to a stop (negative: beyond it) and which stop.
    stop_margin_deg: Option<f64>,
    stop_margin_stop: Option<&'static str>,
    /// Lowest flap angle at ψ = 0° minus the clearance (negative: below it).
    clearance_margin_deg: Option<f64>,
    contacts: Vec<ContactJson>,
    revolutions: usize,
}

/// The safety of a run: the metrics, the hump check if made, the verdict.
pub struct Safety {
    pub metrics: SafetyMetrics,
    pub hump: Option<HumpCheck>,
    pub verdict: Verdict,
}

impl Safety {
    /// Judge `metrics` by `rules` (with the hump check `hump`, if made; the
    /// run stopped early when `stopped` says why).
    pub fn judge(
        metrics: SafetyMetrics,
        rules: &SafetyRules,
        hump: Option<HumpCheck>,
        stopped: Option<&str>,
    ) -> Safety {
        let verdict = assess(&metrics, rules, hump.as_ref(), stopped);
        Safety {
            metrics,
            hump,
            verdict,
        }
    }

    /// The JSON record of the safety section.
    pub fn to_json(&self, hump_checked: bool) -> SafetyJson {
        let m = &self.metrics;
        let rpm = rad_s_to_rpm;
        let deg = rad_to_deg;
        let ext = |e: Option<Extreme>, f: fn(f64) -> f64| (e.map(|e| f(e.value)), e.map(|e| e.t_s));
        let flap_at_azimuth = m
            .azimuth_flap
            .iter()
            .enumerate()
            .map(|(n, a)| {
                let (aft_min_deg, aft_min_t_s) = ext(a.aft_min, deg);
                let (aft_max_deg, aft_max_t_s) = ext(a.aft_max, deg);
                let (fore_min_deg, fore_min_t_s) = ext(a.fore_min, deg);
                let (fore_max_deg, fore_max_t_s) = ext(a.fore_max, deg);
                AzimuthFlapJson {
                    blade: n + 1,
                    aft_min_deg,
                    aft_min_t_s,
                    aft_max_deg,
                    aft_max_t_s,
                    fore_min_deg,
                    fore_min_t_s,
                    fore_max_deg,
                    fore_max_t_s,
                }
            })
            .collect();
        let load_factor = match (m.load_factor_min, m.load_factor_max) {
            (Some(lo), Some(hi)) => {
                let range = m.revolution_load_factor_range();
                Some(LoadFactorJson {
                    min: lo.value,
                    min_t_s: lo.t_s,
                    max: hi.value,
                    max_t_s: hi.t_s,
                    revolution_mean_min: range.map(|r| r.0),
                    revolution_mean_max: range.map(|r| r.1),
                })
            }
            _ => None,
        };
        let stop_margin = m.stop_margin_rad();
        SafetyJson {
            verdict: self.verdict.level.name(),
            reason: self.verdict.reason.clone(),
            findings: self
                .verdict
                .findings
                .iter()
                .map(|f| FindingJson {
                    level: f.level.name(),
                    rule: f.rule,
                    text: f.text.clone(),
                })
                .collect(),
            hump_checked,
            hump: self.hump.map(|h| HumpJson {
                hump_speed_rpm: h.hump_speed_rad_s.map(rpm),
                autorotation_rpm: h.autorotation_rad_s.map(rpm),
                range_rpm: (rpm(h.range_rad_s.0), rpm(h.range_rad_s.1)),
            }),
            limits: LimitsJson {
                min_rotor_speed_rpm: m.limits.min_rotor_speed_rad_s.map(rpm),
                max_rotor_speed_rpm: m.limits.max_rotor_speed_rad_s.map(rpm),
                clearance_flap_deg: m.limits.clearance_flap_rad.map(deg),
                aircraft_mass_kg: m.limits.aircraft_mass_kg,
            },
            rotor_speed: RotorSpeedJson {
                initial_rpm: rpm(m.initial_rotor_speed_rad_s),
                final_rpm: rpm(m.final_rotor_speed_rad_s),
                min_rpm: rpm(m.rotor_speed_min.value),
                min_t_s: m.rotor_speed_min.t_s,
                max_rpm: rpm(m.rotor_speed_max.value),
                max_t_s: m.rotor_speed_max.t_s,
                revolution_mean_min_rpm: m.slowest_revolution().map(|r| rpm(r.rotor_speed_rad_s)),
                revolution_mean_max_rpm: m.fastest_revolution().map(|r| rpm(r.rotor_speed_rad_s)),
                min_margin_rpm: m.min_rotor_speed_margin_rad_s().map(rpm),
                max_margin_rpm: m.max_rotor_speed_margin_rad_s().map(rpm),
                time_below_min_s: m.time_below_min_rotor_speed_s,
                time_above_max_s: m.time_above_max_rotor_speed_s,
            },
            load_factor,
            recovery: RecoveryJson {
                threshold_rpm: rpm(m.recovery.threshold_rad_s),
                fell_below_at_s: m.recovery.fell_below_at_s,
                recovered_at_s: m.recovery.recovered_at_s,
                recovery_time_s: m.recovery.recovery_time_s(),
            },
            flap_at_azimuth,
            stop_margin_deg: stop_margin.map(|s| deg(s.0)),
            stop_margin_stop: stop_margin.map(|s| s.1.name()),
            clearance_margin_deg: m.clearance_margin_rad().map(deg),
            contacts: m
                .contacts
                .iter()
                .map(|c| ContactJson::of(c, m.end_t_s))
                .collect(),
            revolutions: m.revolutions.len(),
        }
    }

    /// The report `autorotor safety` prints: the verdict first, then the numbers.
    pub fn report_text(&self) -> String {
        let m = &self.metrics;
        let rpm = rad_s_to_rpm;
        let deg = rad_to_deg;
        let mut out = format!(
            "verdict: {} — {}\n",
            self.verdict.level.name().to_uppercase(),
            self.verdict.reason
        );
        for f in self.verdict.findings.iter().skip(1) {
            out.push_str(&format!("  also {}: {}\n", f.level.name(), f.text));
        }
        out.push_str(&format!(
            "rotor speed: {:.1} rpm at t = 0, lowest {:.1} rpm at t = {:.3} s, highest {:.1} rpm at t = {:.3} s, final {:.1} rpm\n",
            rpm(m.initial_rotor_speed_rad_s),
            rpm(m.rotor_speed_min.value),
            m.rotor_speed_min.t_s,
            rpm(m.rotor_speed_max.value),
            m.rotor_speed_max.t_s,
            rpm(m.final_rotor_speed_rad_s)
        ));
        if let (Some(lo), Some(hi)) = (m.slowest_revolution(), m.fastest_revolution()) {
            out.push_str(&format!(
                "  per-revolution means: {:.1} to {:.1} rpm over {} revolutions\n",
                rpm(lo.rotor_speed_rad_s),
                rpm(hi.rotor_speed_rad_s),
                m.revolutions.len()
            ));
        }
        let limit = |v: Option<f64>| v.map_or("none".to_string(), |w| format!("{:.1} rpm", rpm(w)));
        out.push_str(&format!(
            "  limits: minimum {}, maximum {}",
            limit(m.limits.min_rotor_speed_rad_s),
            limit(m.limits.max_rotor_speed_rad_s)
        ));
        if let Some(t) = m.time_below_min_rotor_speed_s {
            out.push_str(&format!("; {t:.3} s below the minimum"));
        }
        out.push('\n');
        match m.recovery.recovery_time_s() {
            Some(t) if m.recovery.fell_below_at_s.is_some() => out.push_str(&format!(
                "  recovery to {:.1} rpm: {t:.3} s (below from t = {:.3} s)\n",
                rpm(m.recovery.threshold_rad_s),
                m.recovery.fell_below_at_s.unwrap_or_default()
            )),
            Some(_) => out.push_str(&format!(
                "  never below {:.1} rpm\n",
                rpm(m.recovery.threshold_rad_s)
            )),
            None => out.push_str(&format!(
                "  not back above {:.1} rpm by the end of the run\n",
                rpm(m.recovery.threshold_rad_s)
            )),
        }
        if let (Some(lo), Some(hi)) = (m.load_factor_min, m.load_factor_max) {
            out.push_str(&format!(
                "load factor: {:.3} to {:.3} (instantaneous)",
                lo.value, hi.value
            ));
            if let Some((a, b)) = m.revolution_load_factor_range() {
                out.push_str(&format!(", {a:.3} to {b:.3} (per-revolution means)"));
            }
            out.push('\n');
        }
        match &self.hump {
            Some(h) => out.push_str(&format!(
                "hump speed at the final inputs: {}; autorotation {}\n",
                h.hump_speed_rad_s
                    .map_or("none in the range".into(), |w| format!("{:.1} rpm", rpm(w))),
                h.autorotation_rad_s
                    .map_or("none in the range".into(), |w| format!("{:.1} rpm", rpm(w)))
            )),
            None => out.push_str("hump speed: not checked\n"),
        }
        for (n, a) in m.azimuth_flap.iter().enumerate() {
            let e =
                |e: Option<Extreme>| e.map_or("–".into(), |e| format!("{:.2}°", deg(e.value)));
            out.push_str(&format!(
                "blade {}: flap at ψ = 0° from {} to {}, at ψ = 180° from {} to {}\n",
                n + 1,
                e(a.aft_min),
                e(a.aft_max),
                e(a.fore_min),
                e(a.fore_max)
            ));
        }
        if let Some((margin, stop)) = m.stop_margin_rad() {
            out.push_str(&format!(
                "closest to a stop: {:.2}° ({})\n",
                deg(margin),
                stop.name()
            ));
        }
        for c in &m.contacts {
            out.push_str(&format!(
                "stop contact: blade {} on the {} stop from t = {:.4} s for {:.4} s{}, peak moment {:.0} N·m, peak angle {:.2}°\n",
                c.blade,
                c.stop.name(),
                c.start_t_s,
                c.duration_s(m.end_t_s),
                if c.end_t_s.is_none() { " (still on it at the end)" } else { "" },
                c.peak_moment_nm,
                deg(c.peak_angle_rad)
            ));
        }
        out
    }
}
