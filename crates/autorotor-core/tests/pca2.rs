//! Validation against the PCA-2 autogiro's steady glides of NACA TR 475
//! (issue 9, item 5; `autorotor_core::validation::pca2`): the data's parsing
//! and conversion to SI, the goals (`val_pca2_tr475_*`; a goal the
//! model misses today is an ignored test that still asserts it, with the
//! measured numbers in its reason) and our own current results
//! (`regress_pca2_*`).
//!
//! The collective is calibrated once, on run 4's rotor speed
//! ([`CALIBRATION_RUN`]); run 4 is then no validation point. Goals: on every
//! other run with μ ≤ 0.45, rotor speed within ±5 %, C_L within ±10 %, a0, a1
//! and b1 within ±1°. The comparison is computed once for all tests.

use autorotor_core::model::units::{rad_s_to_rpm, rad_to_deg};
use autorotor_core::rotor_system::ModelOptions;
use autorotor_core::validation::pca2::*;
use std::sync::OnceLock;

/// The comparison with today's default model (shipped goe429 section).
fn comparison() -> &'static Comparison {
    static C: OnceLock<Comparison> = OnceLock::new();
    C.get_or_init(|| {
        let setup = Setup::pca2(ModelOptions::default()).unwrap();
        compare_tr475(
            &setup,
            Collective::Calibrated {
                run: CALIBRATION_RUN,
            },
            2,
        )
        .unwrap()
    })
}

/// Every validation row's error by `f`, failing with a table of all of them
/// when one exceeds `tolerance`.
fn assert_goal(what: &str, tolerance: f64, f: impl Fn(&Row) -> Option<f64>) {
    let c = comparison();
    let mut report = Vec::new();
    let mut failed = false;
    let rows: Vec<&Row> = c.validation_rows().collect();
    assert!(rows.len() >= 7, "validation rows: {}", rows.len());
    for r in rows {
        match f(r) {
            Some(e) => {
                failed |= e.is_nan() || e.abs() > tolerance;
                report.push(format!("run {}: {e:+.2}", r.glide.run));
            }
            None => {
                failed = true;
                report.push(format!(
                    "run {}: no prediction {:?}",
                    r.glide.run, r.prediction
                ));
            }
        }
    }
    assert!(
        !failed,
        "{what} outside ±{tolerance} (theta0 = {:.3}° calibrated on run {CALIBRATION_RUN}): {}",
        rad_to_deg(c.collective_rad),
        report.join(", ")
    );
}

// ---------------------------------------------------------------- the data

/// The shipped table parses to ten glides; run 2 alone lacks α; μ from
/// V = √(2q/ρ), α, Ω and R = 22.5 ft reproduces the tabulated μ within 0.003
/// (the data file's check) and C_L = L/(q πR²) the tabulated C_L within 0.3 %.
#[test]
fn pca2_tr475_data_parse_and_convert() {
    let glides = tr475_glides();
    assert_eq!(glides.len(), 10);
    assert_eq!(
        glides.iter().map(|g| g.run).collect::<Vec<_>>(),
        (1..=10).collect::<Vec<_>>()
    );
    let radius_m = 22.5 * 0.3048;
    for g in &glides {
        // 4000 ft ISA-ish air: ρ = w/g between 1.06 and 1.10 kg/m³.
        assert!(
            (1.06..1.10).contains(&g.density_kg_m3),
            "run {}: {}",
            g.run,
            g.density_kg_m3
        );
        assert!(g.kinematic_viscosity_m2_s > 1.5e-5 && g.kinematic_viscosity_m2_s < 1.7e-5);
        let c_l = g.rotor_lift_n / (g.dynamic_pressure_pa * tr475_disk_area_m2());
        assert!(
            (c_l / g.c_l - 1.0).abs() < 0.003,
            "run {}: C_L {c_l} vs {}",
            g.run,
            g.c_l
        );
        match g.mu_from_measurements(radius_m) {
            Some(mu) => assert!(
                (mu - g.mu).abs() < 0.003,
                "run {}: mu {mu} vs {}",
                g.run,
                g.mu
            ),
            None => {
                assert_eq!(g.run, 2);
                assert!(g.exclusion().is_some());
            }
        }
    }
    // Units: run 4, q = 7.12 lbf/ft² = 340.9 Pa, 143.6 rpm, a1 = 2.3°.
    let g4 = &glides[3];
    assert!((g4.dynamic_pressure_pa - 340.91).abs() < 0.05);
    assert!((rad_s_to_rpm(g4.rotor_speed_rad_s) - 143.6).abs() < 1e-9);
    assert!((rad_to_deg(g4.a1_rad) - 2.3).abs() < 1e-12);
    assert!(g4.caveat().is_none());
    // A table with a column missing or a bad number is an error, not a guess.
    assert!(parse_tr475("run,mu\n1,0.5\n").is_err());
    let bad = TR475_CSV.replace("143.6", "14x.6");
    assert!(parse_tr475(&bad).unwrap_err().contains("rotor_rpm"));
}

/// The rows' roles: run 2 excluded (no α), run 4 the calibration, run 1
/// (μ = 0.52) outside the goals, the other seven validation points; the
/// calibration reproduces run 4's rotor speed.
#[test]
fn pca2_tr475_roles_and_calibration() {
    let c = comparison();
    let role = |run: u32| c.rows.iter().find(|r| r.glide.run == run).unwrap();
    assert!(matches!(role(2).role, Role::Excluded(_)) && role(2).prediction.is_none());
    assert_eq!(role(4).role, Role::Calibration);
    assert_eq!(role(1).role, Role::OutsideGoals);
    assert_eq!(c.validation_rows().count(), 7);
    // Every glide in the goals' range (and the calibration) trims.
    for r in c
        .rows
        .iter()
        .filter(|r| matches!(r.role, Role::Validation | Role::Calibration))
    {
        assert!(
            r.predicted().is_some(),
            "run {}: {:?}",
            r.glide.run,
            r.prediction
        );
    }
    let e = role(4).rotor_speed_error_percent().unwrap();
    assert!(e.abs() < 0.05, "calibration run off by {e} %");
}

/// The flapping of the model has the data's signs (coning up, disk tilted
/// back and towards the advancing side): the harmonics' convention
/// (β = a0 − a1 cos ψ − b1 sin ψ, ψ from downwind) is the data's.
#[test]
fn pca2_tr475_flapping_signs_match_the_data_convention() {
    for r in comparison().rows.iter() {
        if let Some(p) = r.predicted() {
            assert!(
                p.a0_rad > 0.0 && p.a1_rad > 0.0 && p.b1_rad > 0.0,
                "run {}: {p:?}",
                r.glide.run
            );
            assert!(r.glide.a1_rad > 0.0 && r.glide.b1_rad > 0.0);
        }
    }
}

/// The harness judges any rotor, section and model options: run 4 with
/// quasi-static inflow and the preset's parametric section (a = 5.73/rad,
/// c_d0 = 0.012) at a fixed θ0 = 2° trims to a stable autorotation in the
/// scanned range.
#[test]
fn pca2_tr475_harness_takes_any_model_and_section() {
    use autorotor_core::aero::AeroModel;
    use autorotor_core::airfoil::Section;
    use autorotor_core::inflow::InflowModel;
    use autorotor_core::model::presets;
    let p = presets::find("pca2").unwrap();
    let options = ModelOptions {
        inflow: InflowModel::QuasiStatic,
        ..ModelOptions::default()
    };
    let setup = Setup::new(
        p.rotor.clone(),
        AeroModel::Section(Section::Parametric(p.section)),
        options,
    );
    let glides = tr475_glides();
    let g4 = glides.iter().find(|g| g.run == 4).unwrap();
    let theta0 = 2f64.to_radians();
    let a = predict(&setup, g4, theta0).unwrap();
    assert!(
        a.rotor_speed_rad_s > setup.speeds.lo_rad_s()
            && a.rotor_speed_rad_s < setup.speeds.hi_rad_s(),
        "{a:?}"
    );
    assert!(
        a.c_l > 0.0 && a.lift_to_drag.is_some_and(|ld| ld > 1.0),
        "{a:?}"
    );
    // A fixed collective: no calibration run.
    assert!(tr475_roles(Collective::Fixed(theta0))
        .iter()
        .all(|(_, r)| *r != Role::Calibration));
}

// ---------------------------------------------------------------- the goals

#[test]
#[ignore = "known miss (default model: yawed flow, three-state inflow, rough goe429; theta0 = 1.74° \
            calibrated on run 4): rpm +16.3 % (run 3), +8.6 % (5), +31.0 % (6), +13.6 % (7), \
            +3.5 % (8), +5.0 % (9), +15.2 % (10); goal ±5 %"]
fn val_pca2_tr475_rotor_speed_within_5_percent() {
    assert_goal("rotor speed error, %", 5.0, Row::rotor_speed_error_percent);
}

#[test]
#[ignore = "known miss (theta0 = 1.74° from run 4's rpm): C_L +11.1 % (run 3), -4.6 % (5), \
            +51.1 % (6), +3.2 % (7), -14.0 % (8), -10.9 % (9), +1.4 % (10); goal ±10 %"]
fn val_pca2_tr475_lift_coefficient_within_10_percent() {
    assert_goal("C_L error, %", 10.0, Row::c_l_error_percent);
}

#[test]
#[ignore = "known miss: coning a0 0.45-1.35° below the measured 5.8-7.2° (run 3 -0.78°, 5 -1.08°, \
            6 -0.45°, 7 -1.35°, 8 -1.20°, 9 -1.35°, 10 -0.95°); goal ±1°"]
fn val_pca2_tr475_coning_within_1_deg() {
    assert_goal("a0 error, deg", 1.0, |r| {
        r.flapping_error_deg().map(|e| e[0])
    });
}

#[test]
#[ignore = "known miss: a1 within 1° on runs 5, 7, 8, 9, 10 (-0.29 to -0.58°) but not on runs 3 \
            (-1.18°) and 6 (-1.91°); goal ±1°"]
fn val_pca2_tr475_longitudinal_flapping_within_1_deg() {
    assert_goal("a1 error, deg", 1.0, |r| {
        r.flapping_error_deg().map(|e| e[1])
    });
}

/// b1 within ±1° on every validation run (with the default three-state
/// inflow: 2.57-2.84° against the measured 2.57-3.54°; uniform inflow gave
/// 0.7-1.5°).
#[test]
fn val_pca2_tr475_lateral_flapping_within_1_deg() {
    assert_goal("b1 error, deg", 1.0, |r| {
        r.flapping_error_deg().map(|e| e[2])
    });
}

// ---------------------------------------------------------------- regression

/// Today's results (default model, shipped goe429, the calibrated θ0): the
/// collective to 0.02°, rotor speed to 0.5 %, C_L to 1 %, flapping to 0.05°.
/// They move when the model does; update them with the reason.
#[test]
fn regress_pca2_tr475_current_results() {
    let c = comparison();
    let theta0 = rad_to_deg(c.collective_rad);
    eprintln!("theta0 {theta0:.4}°");
    for r in &c.rows {
        if let Some(p) = r.predicted() {
            eprintln!(
                "    ({}, {:.1}, {:.4}, {:.2}, {:.2}, {:.2}),",
                r.glide.run,
                rad_s_to_rpm(p.rotor_speed_rad_s),
                p.c_l,
                rad_to_deg(p.a0_rad),
                rad_to_deg(p.a1_rad),
                rad_to_deg(p.b1_rad)
            );
        }
    }
    assert!(
        (theta0 - REGRESS_THETA0_DEG).abs() < 0.02,
        "theta0 {theta0}°"
    );
    for &(run, rpm, c_l, a0, a1, b1) in REGRESS_ROWS {
        let r = c.rows.iter().find(|r| r.glide.run == run).unwrap();
        let p = r.predicted().unwrap();
        let got = (
            rad_s_to_rpm(p.rotor_speed_rad_s),
            p.c_l,
            rad_to_deg(p.a0_rad),
            rad_to_deg(p.a1_rad),
            rad_to_deg(p.b1_rad),
        );
        let ok = (got.0 / rpm - 1.0).abs() < 0.005
            && (got.1 / c_l - 1.0).abs() < 0.01
            && (got.2 - a0).abs() < 0.05
            && (got.3 - a1).abs() < 0.05
            && (got.4 - b1).abs() < 0.05;
        assert!(ok, "run {run}: (rpm, C_L, a0, a1, b1) = {got:?}");
    }
    // Run 1 (μ = 0.52, outside the goals) autorotates too (with the
    // classic element and uniform inflow it did not above 80 rpm).
    let run1 = c.rows.iter().find(|r| r.glide.run == 1).unwrap();
    let p = run1.predicted().expect("run 1 autorotates");
    assert!(
        (rad_s_to_rpm(p.rotor_speed_rad_s) / 146.06 - 1.0).abs() < 0.005,
        "{p:?}"
    );
    assert!((p.c_l / 0.04081 - 1.0).abs() < 0.01, "{p:?}");
}

const REGRESS_THETA0_DEG: f64 = 1.7372;

/// (run, rpm, C_L, a0°, a1°, b1°) of the default model (yawed flow,
/// three-state inflow, the preset's rough goe429).
const REGRESS_ROWS: &[(u32, f64, f64, f64, f64, f64)] = &[
    (3, 165.3, 0.1326, 5.35, 1.93, 2.75),
    (4, 143.6, 0.1803, 5.46, 1.70, 2.66),
    (5, 154.6, 0.3358, 5.74, 1.26, 2.59),
    (6, 186.6, 0.1092, 5.32, 2.07, 2.84),
    (7, 160.6, 0.3479, 5.68, 1.24, 2.57),
    (8, 147.5, 0.1471, 5.29, 1.86, 2.69),
    (9, 148.4, 0.4083, 5.86, 1.14, 2.61),
    (10, 162.6, 0.8535, 6.04, 0.69, 2.84),
];
