//! The verdict on a run: safe, marginal or unsafe, and the rule that said
//! so (docs/theory.md §18.2).

use std::fmt;

use crate::model::units::{rad_s_to_rpm, rad_to_deg};

use super::monitor::{SafetyMetrics, StopKind};

/// The thresholds of the verdict's "marginal" rules and of the recovery.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyRules {
    /// A rotor speed closer to a limit than this fraction of the limit is marginal.
    pub marginal_rotor_speed_fraction: f64,
    /// A blade (or the teeter beam) closer to a stop, or to the clearance
    /// angle, than this is marginal, rad.
    pub marginal_flap_margin_rad: f64,
    /// The rotor has recovered when |Ω| is back above this fraction of its
    /// initial value.
    pub recovery_fraction: f64,
}

impl Default for SafetyRules {
    /// 5 % of a rotor-speed limit, 2° of flap, recovery to 95 %.
    fn default() -> Self {
        SafetyRules {
            marginal_rotor_speed_fraction: 0.05,
            marginal_flap_margin_rad: 2f64.to_radians(),
            recovery_fraction: 0.95,
        }
    }
}

/// The hump speed at the run's final inputs (from the torque curve at
/// those inputs held constant, docs/theory.md §8.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HumpCheck {
    /// The lowest unstable equilibrium, rad/s; `None`: none in the scanned range.
    pub hump_speed_rad_s: Option<f64>,
    /// The fastest stable equilibrium (the autorotation), rad/s; `None`:
    /// the rotor does not autorotate in the scanned range.
    pub autorotation_rad_s: Option<f64>,
    /// The scanned range of rotor speeds, rad/s.
    pub range_rad_s: (f64, f64),
}

/// How safe a run was.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum VerdictLevel {
    /// No rule fired.
    Safe,
    /// Close to a limit, or not recovered by the end of the run.
    Marginal,
    /// A limit, a stop or the clearance was reached, or the rotor cannot recover.
    Unsafe,
}

impl VerdictLevel {
    /// The word in outputs.
    pub fn name(self) -> &'static str {
        match self {
            VerdictLevel::Safe => "safe",
            VerdictLevel::Marginal => "marginal",
            VerdictLevel::Unsafe => "unsafe",
        }
    }
}

impl fmt::Display for VerdictLevel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A rule that fired.
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// What it makes the run.
    pub level: VerdictLevel,
    /// Short identifier of the rule (e.g. `stop_contact`, `below_min_rotor_speed`).
    pub rule: &'static str,
    /// What happened, in words and the user's units.
    pub text: String,
}

/// The verdict on a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// The worst level of any finding (safe when none fired).
    pub level: VerdictLevel,
    /// The first finding of that level, or what was checked when none fired.
    pub reason: String,
    /// Every rule that fired, in the order of the rules.
    pub findings: Vec<Finding>,
}

fn rpm(w: f64) -> f64 {
    rad_s_to_rpm(w)
}

fn deg(a: f64) -> f64 {
    rad_to_deg(a)
}

fn stop_words(k: StopKind) -> &'static str {
    match k {
        StopKind::FlapUp => "upper flap",
        StopKind::FlapDown => "lower flap",
        StopKind::Teeter => "teeter",
    }
}

/// The verdict on the run measured by `m`: the unsafe rules first, then
/// the marginal ones (docs/theory.md §18.2). `hump` is the hump speed at
/// the run's final inputs, if it was computed; `stopped` says why the run
/// ended before its duration, if it did.
pub fn assess(
    m: &SafetyMetrics,
    rules: &SafetyRules,
    hump: Option<&HumpCheck>,
    stopped: Option<&str>,
) -> Verdict {
    let mut f = Vec::new();
    let mut add = |level, rule, text: String| f.push(Finding { level, rule, text });
    use VerdictLevel::{Marginal, Unsafe};
    let lim = &m.limits;
    let (w_min, w_max) = (m.rotor_speed_min, m.rotor_speed_max);

    // Unsafe.
    if let Some(why) = stopped {
        add(
            Unsafe,
            "stopped",
            format!("the run stopped at t = {:.3} s: {why}", m.end_t_s),
        );
    }
    if let Some(c) = m.contacts.first() {
        add(
            Unsafe,
            "stop_contact",
            format!(
                "blade {} hit the {} stop at t = {:.3} s (ψ = {:.0}°) for {:.3} s, peak contact moment {:.0} N·m{}",
                c.blade,
                stop_words(c.stop),
                c.start_t_s,
                deg(c.start_azimuth_rad),
                c.duration_s(m.end_t_s),
                c.peak_moment_nm,
                match m.contacts.len() {
                    1 => String::new(),
                    n => format!("; {n} contacts in all"),
                }
            ),
        );
    }
    if let (Some(clear), Some((blade, low))) = (lim.clearance_flap_rad, m.lowest_aft_flap()) {
        if low.value < clear {
            add(
                Unsafe,
                "below_clearance",
                format!(
                    "blade {blade} passed over the tail (ψ = 0°) at β = {:.2}° at t = {:.3} s, below the clearance of {:.2}°",
                    deg(low.value),
                    low.t_s,
                    deg(clear)
                ),
            );
        }
    }
    if let Some(l) = lim.min_rotor_speed_rad_s {
        if w_min.value < l {
            add(
                Unsafe,
                "below_min_rotor_speed",
                format!(
                    "the rotor speed fell to {:.1} rpm at t = {:.3} s, below the minimum of {:.1} rpm ({:.3} s below it)",
                    rpm(w_min.value),
                    w_min.t_s,
                    rpm(l),
                    m.time_below_min_rotor_speed_s.unwrap_or(0.0)
                ),
            );
        }
    }
    if let Some(l) = lim.max_rotor_speed_rad_s {
        if w_max.value > l {
            add(
                Unsafe,
                "above_max_rotor_speed",
                format!(
                    "the rotor speed reached {:.1} rpm at t = {:.3} s, above the maximum of {:.1} rpm ({:.3} s above it)",
                    rpm(w_max.value),
                    w_max.t_s,
                    rpm(l),
                    m.time_above_max_rotor_speed_s.unwrap_or(0.0)
                ),
            );
        }
    }
    let final_w = m.final_rotor_speed_rad_s;
    if let Some(h) = hump {
        match (h.autorotation_rad_s, h.hump_speed_rad_s) {
            (None, _) => add(
                Unsafe,
                "no_autorotation",
                format!(
                    "the rotor has no stable autorotation at the final inputs between {:.0} and {:.0} rpm: it cannot recover without a change of inputs",
                    rpm(h.range_rad_s.0),
                    rpm(h.range_rad_s.1)
                ),
            ),
            (Some(_), Some(hump_w)) if final_w < hump_w => add(
                Unsafe,
                "no_recovery",
                format!(
                    "the rotor ended at {:.1} rpm, below the hump speed of {:.1} rpm at the final inputs: it cannot recover without a change of inputs",
                    rpm(final_w),
                    rpm(hump_w)
                ),
            ),
            _ => {}
        }
    }

    // Marginal.
    let frac = rules.marginal_rotor_speed_fraction;
    if let Some(l) = lim.min_rotor_speed_rad_s {
        let margin = w_min.value - l;
        if margin >= 0.0 && margin < frac * l {
            add(
                Marginal,
                "near_min_rotor_speed",
                format!(
                    "the rotor speed fell to {:.1} rpm at t = {:.3} s, {:.1} rpm above the minimum of {:.1} rpm (less than {:.0} % of it)",
                    rpm(w_min.value),
                    w_min.t_s,
                    rpm(margin),
                    rpm(l),
                    100.0 * frac
                ),
            );
        }
    }
    if let Some(l) = lim.max_rotor_speed_rad_s {
        let margin = l - w_max.value;
        if margin >= 0.0 && margin < frac * l {
            add(
                Marginal,
                "near_max_rotor_speed",
                format!(
                    "the rotor speed reached {:.1} rpm at t = {:.3} s, {:.1} rpm below the maximum of {:.1} rpm (less than {:.0} % of it)",
                    rpm(w_max.value),
                    w_max.t_s,
                    rpm(margin),
                    rpm(l),
                    100.0 * frac
                ),
            );
        }
    }
    let near = rules.marginal_flap_margin_rad;
    if let Some((margin, stop)) = m.stop_margin_rad() {
        if margin >= 0.0 && margin < near {
            add(
                Marginal,
                "near_stop",
                format!(
                    "the {} came within {:.2}° of the {} stop (less than {:.1}°)",
                    if stop == StopKind::Teeter {
                        "teeter beam"
                    } else {
                        "blades"
                    },
                    deg(margin),
                    stop_words(stop),
                    deg(near)
                ),
            );
        }
    }
    if let (Some(margin), Some((blade, low))) = (m.clearance_margin_rad(), m.lowest_aft_flap()) {
        if margin >= 0.0 && margin < near {
            add(
                Marginal,
                "near_clearance",
                format!(
                    "blade {blade} passed over the tail at β = {:.2}° at t = {:.3} s, {:.2}° above the clearance (less than {:.1}°)",
                    deg(low.value),
                    low.t_s,
                    deg(margin),
                    deg(near)
                ),
            );
        }
    }
    if m.recovery.recovery_time_s().is_none() {
        add(
            Marginal,
            "not_recovered",
            format!(
                "the rotor speed fell below {:.0} % of its initial {:.1} rpm at t = {:.3} s and had not recovered by the end of the run (t = {:.3} s, {:.1} rpm)",
                100.0 * rules.recovery_fraction,
                rpm(m.initial_rotor_speed_rad_s),
                m.recovery.fell_below_at_s.unwrap_or(m.end_t_s),
                m.end_t_s,
                rpm(final_w)
            ),
        );
    }
    if let Some(hump_w) = hump.and_then(|h| h.hump_speed_rad_s) {
        if w_min.value < hump_w && final_w >= hump_w {
            add(
                Marginal,
                "below_hump",
                format!(
                    "the rotor speed fell to {:.1} rpm at t = {:.3} s, below the hump speed of {:.1} rpm at the final inputs: it recovered only because the load came back in time",
                    rpm(w_min.value),
                    w_min.t_s,
                    rpm(hump_w)
                ),
            );
        }
    }

    let level = f
        .iter()
        .map(|x| x.level)
        .max()
        .unwrap_or(VerdictLevel::Safe);
    let reason = match f.iter().find(|x| x.level == level) {
        Some(x) => x.text.clone(),
        None => safe_reason(m, hump),
    };
    Verdict {
        level,
        reason,
        findings: f,
    }
}

/// What a run with no finding was checked against.
fn safe_reason(m: &SafetyMetrics, hump: Option<&HumpCheck>) -> String {
    let mut parts = vec![format!(
        "minimum rotor speed {:.1} rpm",
        rpm(m.rotor_speed_min.value)
    )];
    match m.min_rotor_speed_margin_rad_s() {
        Some(margin) => parts.push(format!("{:.1} rpm above the limit", rpm(margin))),
        None => parts.push("no rotor-speed limits configured".into()),
    }
    if let Some((margin, stop)) = m.stop_margin_rad() {
        parts.push(format!(
            "{:.2}° from the {} stop",
            deg(margin),
            stop_words(stop)
        ));
    }
    if let Some(margin) = m.clearance_margin_rad() {
        parts.push(format!("{:.2}° above the tail clearance", deg(margin)));
    }
    match hump.map(|h| h.hump_speed_rad_s) {
        Some(Some(h)) => parts.push(format!("hump speed {:.1} rpm", rpm(h))),
        Some(None) => parts.push("no hump speed in the scanned range".into()),
        None => parts.push("hump speed not checked".into()),
    }
    format!("no rule fired: {}", parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::units::rpm_to_rad_s;
    use crate::safety::monitor::{AzimuthFlap, Recovery, SafetyLimits, StopContact};
    use crate::simulate::Extreme;

    fn at(value: f64, t_s: f64) -> Extreme {
        Extreme { value, t_s }
    }

    /// A run from 380 rpm down to 340 and back to 375, flap between −2° and
    /// 8°, stops at +25°/−5°, limits 300–480 rpm (the paper's Table 1,
    /// gyroplane A).
    fn metrics() -> SafetyMetrics {
        let w = rpm_to_rad_s;
        let d = f64::to_radians;
        SafetyMetrics {
            limits: SafetyLimits {
                min_rotor_speed_rad_s: Some(w(300.0)),
                max_rotor_speed_rad_s: Some(w(480.0)),
                clearance_flap_rad: Some(d(-10.0)),
                aircraft_mass_kg: None,
            },
            flap_stops_rad: Some((d(25.0), d(-5.0))),
            teeter_stop_rad: None,
            end_t_s: 10.0,
            initial_rotor_speed_rad_s: w(380.0),
            final_rotor_speed_rad_s: w(375.0),
            final_inputs: None,
            rotor_speed_min: at(w(340.0), 4.0),
            rotor_speed_max: at(w(380.0), 0.0),
            load_factor_min: None,
            load_factor_max: None,
            revolutions: vec![],
            time_below_min_rotor_speed_s: Some(0.0),
            time_above_max_rotor_speed_s: Some(0.0),
            flap_min: vec![at(d(-2.0), 3.0); 3],
            flap_max: vec![at(d(8.0), 5.0); 3],
            teeter_min: None,
            teeter_max: None,
            azimuth_flap: vec![
                AzimuthFlap {
                    aft_min: Some(at(d(-1.5), 3.0)),
                    ..AzimuthFlap::default()
                };
                3
            ],
            contacts: vec![],
            recovery: Recovery {
                threshold_rad_s: 0.95 * w(380.0),
                fell_below_at_s: Some(2.0),
                recovered_at_s: Some(8.0),
            },
        }
    }

    fn rules_fired(v: &Verdict) -> Vec<&'static str> {
        v.findings.iter().map(|f| f.rule).collect()
    }

    #[test]
    fn a_run_inside_every_margin_is_safe_and_says_what_was_checked() {
        let v = assess(&metrics(), &SafetyRules::default(), None, None);
        assert_eq!(v.level, VerdictLevel::Safe, "{v:?}");
        assert!(v.findings.is_empty());
        // 340 − 300 rpm; 2° − (−5°) = 3° from the droop stop; −1.5° − (−10°).
        assert!(
            v.reason.contains("minimum rotor speed 340.0 rpm"),
            "{}",
            v.reason
        );
        assert!(
            v.reason.contains("40.0 rpm above the limit"),
            "{}",
            v.reason
        );
        assert!(
            v.reason.contains("3.00° from the lower flap stop"),
            "{}",
            v.reason
        );
        assert!(
            v.reason.contains("8.50° above the tail clearance"),
            "{}",
            v.reason
        );
        assert!(v.reason.contains("hump speed not checked"), "{}", v.reason);
    }

    #[test]
    fn limits_stops_and_the_hump_make_a_run_unsafe_in_rule_order() {
        let mut m = metrics();
        m.rotor_speed_min = at(rpm_to_rad_s(290.0), 4.2);
        m.time_below_min_rotor_speed_s = Some(0.75);
        m.contacts.push(StopContact {
            stop: StopKind::FlapDown,
            blade: 2,
            start_t_s: 4.5,
            end_t_s: Some(4.52),
            start_azimuth_rad: 0.1,
            peak_moment_nm: 1234.4,
            peak_angle_rad: (-5.2f64).to_radians(),
        });
        let v = assess(&m, &SafetyRules::default(), None, None);
        assert_eq!(v.level, VerdictLevel::Unsafe);
        assert_eq!(rules_fired(&v), ["stop_contact", "below_min_rotor_speed"]);
        assert!(
            v.reason
                .starts_with("blade 2 hit the lower flap stop at t = 4.500 s"),
            "{}",
            v.reason
        );
        assert!(
            v.reason
                .contains("for 0.020 s, peak contact moment 1234 N·m"),
            "{}",
            v.reason
        );
        assert!(v.findings[1].text.contains(
            "290.0 rpm at t = 4.200 s, below the minimum of 300.0 rpm (0.750 s below it)"
        ));
        // The hump speed of the final inputs above the final rotor speed.
        let m = metrics();
        let hump = HumpCheck {
            hump_speed_rad_s: Some(rpm_to_rad_s(377.0)),
            autorotation_rad_s: Some(rpm_to_rad_s(420.0)),
            range_rad_s: (rpm_to_rad_s(100.0), rpm_to_rad_s(600.0)),
        };
        let v = assess(&m, &SafetyRules::default(), Some(&hump), None);
        assert_eq!(v.level, VerdictLevel::Unsafe);
        assert_eq!(rules_fired(&v)[0], "no_recovery");
        assert!(
            v.reason
                .contains("ended at 375.0 rpm, below the hump speed of 377.0 rpm"),
            "{}",
            v.reason
        );
        // No autorotation at all at the final inputs.
        let none = HumpCheck {
            autorotation_rad_s: None,
            ..hump
        };
        let v = assess(&m, &SafetyRules::default(), Some(&none), None);
        assert_eq!(rules_fired(&v)[0], "no_autorotation");
    }

    #[test]
    fn near_limits_and_no_recovery_are_marginal() {
        let mut m = metrics();
        // 310 rpm: 10 rpm above 300, inside 5 % (15 rpm).
        m.rotor_speed_min = at(rpm_to_rad_s(310.0), 4.0);
        // 1° from the droop stop (inside 2°).
        m.flap_min[1] = at((-4.0f64).to_radians(), 3.0);
        m.recovery.recovered_at_s = None;
        let hump = HumpCheck {
            hump_speed_rad_s: Some(rpm_to_rad_s(320.0)),
            autorotation_rad_s: Some(rpm_to_rad_s(420.0)),
            range_rad_s: (rpm_to_rad_s(100.0), rpm_to_rad_s(600.0)),
        };
        let v = assess(&m, &SafetyRules::default(), Some(&hump), None);
        assert_eq!(v.level, VerdictLevel::Marginal, "{v:?}");
        assert_eq!(
            rules_fired(&v),
            [
                "near_min_rotor_speed",
                "near_stop",
                "not_recovered",
                "below_hump"
            ]
        );
        assert!(v.findings[0]
            .text
            .contains("10.0 rpm above the minimum of 300.0 rpm (less than 5 % of it)"));
        assert!(
            v.findings[1]
                .text
                .contains("within 1.00° of the lower flap stop"),
            "{}",
            v.findings[1].text
        );
        // A stopped run is unsafe whatever else it did.
        let v = assess(
            &metrics(),
            &SafetyRules::default(),
            None,
            Some("blade 1 folded"),
        );
        assert_eq!(
            (v.level, rules_fired(&v)),
            (VerdictLevel::Unsafe, vec!["stopped"])
        );
    }

    #[test]
    fn a_teetering_rotor_is_measured_from_its_teeter_stops() {
        let mut m = metrics();
        m.flap_stops_rad = None;
        m.teeter_stop_rad = Some(7f64.to_radians());
        m.teeter_min = Some(at((-5.5f64).to_radians(), 4.0));
        m.teeter_max = Some(at(6.0f64.to_radians(), 4.1));
        let (margin, stop) = m.stop_margin_rad().unwrap();
        assert_eq!(stop, StopKind::Teeter);
        assert!((margin.to_degrees() - 1.0).abs() < 1e-12);
        let v = assess(&m, &SafetyRules::default(), None, None);
        assert_eq!(rules_fired(&v), ["near_stop"]);
        assert!(
            v.reason
                .contains("the teeter beam came within 1.00° of the teeter stop"),
            "{}",
            v.reason
        );
    }
}
