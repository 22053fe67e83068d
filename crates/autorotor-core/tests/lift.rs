//! Trim to a lift (issue 12): the shaft angle (or airspeed) at which the free
//! autorotation carries a target lift. Round trips: the lift of the free
//! autorotation at a known input, asked for, must give that input back (to
//! the root tolerance, which the lift's slope turns into a lift error), on
//! both inputs; a lift no input in the range carries is an error naming the
//! input and listing the scanned lifts.

use crate::support::*;
use autorotor_core::model::units::deg_to_rad;
use autorotor_core::rotor_system::*;
use autorotor_core::steady::equilibria::*;
use autorotor_core::steady::lift::*;
use autorotor_core::steady::SpeedRange;

fn search() -> SpeedRange {
    SpeedRange::from_rpm(300.0, 560.0, 5).unwrap()
}

fn lift_at(model: &RotorModel, man: &Maneuver) -> f64 {
    autorotation_trim(model, man, search(), EquilibriumOptions::default())
        .unwrap()
        .trim
        .averages
        .lift_n
}

/// Shaft angle: the 30 ft prototype at 36.48 m/s, θ0 = 6°; the lift of
/// α_s = 5° asked for in [2°, 8.5°] (no scan point at 5°) gives back 5° within 1e-7 rad (Brent's
/// tolerance 1e-8 rad), and the lift there within 1e-5 of the target.
#[test]
fn shaft_angle_for_a_lift_round_trips() {
    let model = prototype_model(ModelOptions::default());
    let man = Maneuver::steady(deg_to_rad(5.0), 36.48, deg_to_rad(6.0));
    let target = lift_at(&model, &man);
    let found = trim_to_lift(
        &model,
        &man,
        TrimInput::ShaftAngle,
        target,
        deg_to_rad(2.0),
        deg_to_rad(8.5),
        4,
        1e-8,
        None,
        search(),
        EquilibriumOptions::default(),
    )
    .unwrap();
    let lift = found.equilibrium.trim.averages.lift_n;
    eprintln!(
        "target {target:.2} N: α_s = {:.6}°, lift {lift:.3} N, {:.1} rpm; scanned {:?}",
        found.value.to_degrees(),
        found.equilibrium.omega_rad_s * 30.0 / std::f64::consts::PI,
        found.scanned
    );
    assert!(
        (found.value - deg_to_rad(5.0)).abs() < 1e-7,
        "α_s = {}",
        found.value
    );
    assert!(rel(lift, target) < 1e-5, "lift {lift} vs {target}");
    assert_eq!(found.equilibrium.stability, Stability::Stable);
    // The scan brackets the answer: lift rises with the shaft angle here.
    let lifts: Vec<f64> = found.scanned.iter().map(|s| s.1.unwrap()).collect();
    assert!(lifts.windows(2).all(|w| w[1] > w[0]), "{lifts:?}");
}

/// Airspeed: the same rotor at α_s = 5°; the lift at 40 m/s asked for in
/// [25, 55] m/s gives back 40 m/s within 1e-6 m/s.
#[test]
fn airspeed_for_a_lift_round_trips() {
    let model = prototype_model(ModelOptions::default());
    let man = Maneuver::steady(deg_to_rad(5.0), 40.0, deg_to_rad(6.0));
    let target = lift_at(&model, &man);
    let found = trim_to_lift(
        &model,
        &man,
        TrimInput::Airspeed,
        target,
        25.0,
        55.0,
        3,
        1e-7,
        Some(30.0),
        search(),
        EquilibriumOptions::default(),
    )
    .unwrap();
    assert!((found.value - 40.0).abs() < 1e-6, "V = {}", found.value);
}

/// A lift beyond what the range gives: an error naming the input, with the
/// scanned lifts, all below the target.
#[test]
fn unreachable_lift_is_an_error() {
    let model = prototype_model(ModelOptions::default());
    let man = Maneuver::steady(deg_to_rad(5.0), 36.48, deg_to_rad(6.0));
    let target = 3.0 * lift_at(&model, &man);
    let err = trim_to_lift(
        &model,
        &man,
        TrimInput::ShaftAngle,
        target,
        deg_to_rad(2.0),
        deg_to_rad(6.0),
        2,
        1e-8,
        None,
        search(),
        EquilibriumOptions::default(),
    )
    .unwrap_err();
    let LiftTrimError::NoSolution { input, scanned, .. } = &err else {
        panic!("{err}");
    };
    assert_eq!(*input, "shaft angle");
    assert_eq!(scanned.len(), 3);
    assert!(
        scanned.iter().all(|(_, l)| l.unwrap() < target),
        "{scanned:?}"
    );
    assert!(err.to_string().contains("shaft angle"), "{err}");
}
