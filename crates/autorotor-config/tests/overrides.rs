//! Overrides on the typed configuration resolve exactly as the same keys
//! written in the file: for every key a sweep can set, at values inside and
//! outside its range, the resolved configuration (or the error, but for its
//! location) is the file's.

use std::path::Path;

use autorotor_config::args::Arg;
use autorotor_config::config::schema::{self, ValueKind, KEYS};
use autorotor_config::overrides::Override;
use autorotor_config::{OverrideError, Parsed, Purpose};

/// The base, in dotted keys, so that a key is added by appending a line.
const BASE: &str = "preset = \"prototype-30ft\"\n\
                    airfoil.kind = \"parametric\"\n\
                    initial.rotor_speed_rpm = 380.0\n\
                    maneuver.airspeed_m_s = 36.48\n\
                    maneuver.shaft_angle_deg = 4.0\n\
                    maneuver.collective_deg.dip.base = 6.0\n\
                    maneuver.collective_deg.dip.depth = 1.0\n\
                    maneuver.collective_deg.dip.down_s = 1.0\n\
                    maneuver.collective_deg.dip.up_s = 1.0\n\
                    equilibria.points = 5\n";

/// The outcome but for where it points: the resolved TOML, or the key, the
/// message after its location and the help of the error.
fn outcome(r: Result<autorotor_config::Loaded, OverrideError>) -> String {
    match r {
        Ok(l) => l.resolved.to_toml(),
        Err(OverrideError::Key { key, message }) => format!("refused {key}: {message}"),
        Err(OverrideError::Config(e)) => {
            let m = &e.message;
            let key = m.split([' ', ':']).next().unwrap_or("");
            let what =
                (m.split_once("): ").or_else(|| m.split_once(": "))).map_or(m.as_str(), |(_, w)| w);
            format!("{key}: {what}\nhelp: {}", e.help.unwrap_or_default())
        }
    }
}

#[test]
fn overrides_resolve_as_the_file_would() {
    let base = Parsed::new("base.toml", BASE.to_string(), Path::new(".")).unwrap();
    let base_keys: Vec<&str> = BASE
        .lines()
        .filter_map(|l| Some(l.split_once(" = ")?.0))
        .collect();
    let schedules = ["maneuver.collective_deg", "maneuver.external_torque_nm"];
    let sub_keys = ["dip.base", "dip.depth", "dip.start_s", "dip.up_s"];
    let keys = KEYS.iter().map(|k| k.path.to_string()).chain(
        schedules
            .iter()
            .flat_map(|s| sub_keys.iter().map(move |sub| format!("{s}.{sub}"))),
    );
    let mut compared = 0;
    for key in keys {
        if !matches!(
            schema::value_kind(&key),
            Some(ValueKind::Number | ValueKind::Integer)
        ) {
            continue;
        }
        // A key inside a value the base gives (the constant shaft angle) has
        // no place in the file.
        if base_keys.iter().any(|k| key.starts_with(&format!("{k}."))) {
            continue;
        }
        for v in [0.5, 2.0, 400.0, -3.0] {
            let o = Override::number(&key, v);
            let line = format!("{key} = {}", o.value_text());
            // The key replaces what the base gives for it (a schedule's table
            // included).
            let mut text: String = BASE
                .lines()
                .filter(|l| {
                    let k = l.split(" = ").next().unwrap_or("");
                    k != key && !k.starts_with(&format!("{key}."))
                })
                .map(|l| format!("{l}\n"))
                .collect();
            text.push_str(&format!("{line}\n"));
            let in_file = Parsed::new("file.toml", text, Path::new("."))
                .map_err(OverrideError::Config)
                .and_then(|p| p.load_with(&[], Arg::Keyword("overrides"), Purpose::Steady));
            let overridden = base.load_with(&[o], Arg::Keyword("overrides"), Purpose::Steady);
            assert_eq!(outcome(overridden), outcome(in_file), "{line}");
            compared += 1;
        }
    }
    assert!(compared > 200, "{compared}");
}

/// The derived defaults follow the keys given by override: the preset's
/// blade mass only while I_h, R and e are the preset's; the flap stops'
/// contact stiffness from the initial rotor speed.
#[test]
fn derived_defaults_see_the_overridden_keys() {
    let base = Parsed::new("base.toml", BASE.to_string(), Path::new(".")).unwrap();
    let plain = base.load(Purpose::Steady).unwrap().resolved;
    let inertia = plain.rotor.flap_inertia_kg_m2 * 1.05;
    let heavier = [
        Override::number("rotor.flap_inertia_kg_m2", inertia),
        Override::number(
            "rotor.polar_inertia_kg_m2",
            plain.rotor.polar_inertia_kg_m2 * 1.5,
        ),
    ];
    let heavier = (base.load_with(&heavier, Arg::Keyword("overrides"), Purpose::Steady))
        .unwrap()
        .resolved;
    let (r, e) = (heavier.rotor.radius_m, heavier.rotor.hinge_offset_m);
    let uniform = 3.0 * inertia / ((r - e) * (r - e));
    assert!((heavier.rotor.blade_mass_kg - uniform).abs() < 1e-9 * uniform);
    assert_ne!(heavier.rotor.blade_mass_kg, plain.rotor.blade_mass_kg);
    // Flap stops given by override on the stopless 30 ft rotor: their
    // contact stiffness scales with the square of the initial rotor speed.
    let stiffness = |rpm: f64| {
        let o = [
            Override::number("rotor.flap_stop_up_deg", 20.0),
            Override::number("rotor.flap_stop_down_deg", -5.0),
            Override::number("initial.rotor_speed_rpm", rpm),
        ];
        let r = base.load_with(&o, Arg::Keyword("overrides"), Purpose::Steady);
        r.unwrap().resolved.rotor.stops.unwrap().stiffness_nm_rad
    };
    let ratio = stiffness(420.0) / stiffness(380.0);
    assert!(
        (ratio - (420.0f64 / 380.0).powi(2)).abs() < 1e-12,
        "{ratio}"
    );
}

/// A value out of range is reported at its override, naming the key and the
/// value; a file key is still reported at its line.
#[test]
fn errors_point_at_the_override_or_the_line() {
    let base = Parsed::new("base.toml", BASE.to_string(), Path::new(".")).unwrap();
    let load = |o: Override| base.load_with(&[o], Arg::Flag("--param/--values"), Purpose::Steady);
    let Err(OverrideError::Config(e)) = load(Override::number("rotor.radius_m", -1.0)) else {
        panic!("no error")
    };
    assert!(
        e.message
            .starts_with("rotor.radius_m (override): -1 m is out of range"),
        "{}",
        e.message
    );
    let src = e.source.as_ref().unwrap();
    assert_eq!(src.name(), "--param/--values");
    assert_eq!(&src.inner()[e.span.clone().unwrap()], "-1.0");
    let Err(OverrideError::Config(e)) =
        load(Override::number("equilibria.min_rotor_speed_rpm", 800.0))
    else {
        panic!("no error")
    };
    // Crossed with the default maximum (2 × 380 rpm): named as given.
    assert!(e.message.contains("800 rpm"), "{}", e.message);
    // The file's airspeed, too fast for the overridden rotor speed: at its line.
    let Err(OverrideError::Config(e)) = load(Override::number("initial.rotor_speed_rpm", 5.0))
    else {
        panic!("no error")
    };
    assert!(
        e.message
            .starts_with("maneuver.airspeed_m_s (line 4, column 25): 36.48 m/s"),
        "{}",
        e.message
    );
    assert!(
        e.message.contains("initial.rotor_speed_rpm = 5 rpm"),
        "{}",
        e.message
    );
    assert_eq!(e.source.as_ref().unwrap().name(), "base.toml");
    let Err(OverrideError::Key { key, message }) =
        load(Override::number("maneuver.airspeed_m_s.dip.base", 30.0))
    else {
        panic!("no refusal")
    };
    assert_eq!(key, "maneuver.airspeed_m_s.dip.base");
    assert!(
        message.contains("`maneuver.airspeed_m_s` is a number"),
        "{message}"
    );
}
