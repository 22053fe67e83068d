//! `autorotor presets`: the rotor presets (autorotor_core::model::presets), listed
//! with their key numbers or printed as a pasteable TOML block. A preset's
//! default section is its shipped polar (`kind = "shipped"`); its parametric
//! section (`kind = "parametric"`) is the alternative.

use autorotor_core::airfoil::shipped;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::presets::{self, Preset};
use autorotor_core::model::units::rad_to_deg;

use crate::config::resolve::{parametric_cfg, rotor_cfg_from_preset};
use crate::config::resolved::{airfoil_toml, rotor_and_airfoil_toml, AirfoilCfg};
use crate::config::schema;
use crate::error::AppError;
use crate::format::{significant as sig, user_units};

/// Four significant digits without trailing zeros ("0.016", "14.9", "2").
fn short(v: f64) -> String {
    let s = sig(v, 4);
    if s.contains('.') && !s.contains(['e', 'E']) {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The preset's parametric alternative in words.
fn parametric_words(p: &Preset) -> String {
    let c = parametric_cfg(&p.section);
    format!(
        "a = {}/rad, stall {}°, c_d0 = {}, c_d1 = {}/rad, c_d2 = {}/rad², c_d90 = {}",
        short(c.lift_slope_per_rad),
        short(c.stall_deg),
        short(c.cd0),
        short(c.cd1_per_rad),
        short(c.cd2_per_rad2),
        short(c.cd90)
    )
}

/// The shipped polar's title ("NACA 0015"), or its name.
fn polar_title(p: &Preset) -> &'static str {
    shipped::title(p.polar).unwrap_or(p.polar)
}

fn describe(p: &Preset) -> String {
    let r = &p.rotor;
    let rho = Atmosphere::sea_level().density_kg_m3;
    let lock = r.lock_number(rho, p.section.lift_slope_per_rad);
    let stops = match r.flap_stops {
        Some(s) => format!(
            "flap stops {}° / {}°",
            sig(rad_to_deg(s.up_rad), 3),
            sig(rad_to_deg(s.down_rad), 3)
        ),
        None => "no flap stops".into(),
    };
    let (stops, hub) = match r.teeter() {
        None => (stops, String::new()),
        Some(t) => (
            "teetering hub".to_string(),
            format!(
                "    teetering hub: undersling u = {} m, precone {}°, delta3 {}°, {}\n",
                sig(t.undersling_m, 3),
                sig(rad_to_deg(t.precone_rad), 3),
                sig(rad_to_deg(t.delta3_rad), 3),
                match t.stops {
                    Some(s) => format!("teeter stops ±{}°", sig(rad_to_deg(s.stop_rad), 3)),
                    None => "no teeter stops".into(),
                }
            ),
        ),
    };
    format!(
        "{name:<18} {title}\n\
         {pad}blades {b}, R = {radius} m, c = {chord} m, e = {e} m, r_c = {rc} m, \
         sigma = {sigma}\n\
         {pad}I_h = {ih} kg·m², I_p = {ip} kg·m², W·d_CM = {wd} N·m, {stops}\n\
         {hub}\
         {pad}Lock number {lock} at sea level (a = {a}/rad)\n\
         {pad}section: {note}\n\
         {pad}[airfoil] default: kind = \"shipped\", name = \"{polar}\", surface = \"{surface}\" ({polar_title}, 360°, Re 10⁴–10⁷)\n\
         {pad}[airfoil] alternative: kind = \"parametric\" ({parametric})\n\
         {pad}operating point: {op}; collective {theta}°\n\
         {notes}",
        name = p.name,
        title = p.title,
        pad = "    ",
        b = r.blades,
        radius = sig(r.radius_m, 4),
        chord = sig(r.chord_m, 3),
        e = sig(r.hinge_offset_m, 3),
        rc = sig(r.root_cutout_m, 3),
        sigma = sig(r.solidity(), 3),
        ih = sig(r.flap_inertia_kg_m2, 4),
        ip = sig(r.polar_inertia_kg_m2, 4),
        wd = sig(r.blade_weight_moment_nm, 4),
        lock = sig(lock, 3),
        a = sig(p.section.lift_slope_per_rad, 3),
        stops = stops,
        hub = hub,
        note = p.section_note,
        polar = p.polar,
        polar_title = polar_title(p),
        surface = p.surface,
        parametric = parametric_words(p),
        notes = p
            .data_notes
            .iter()
            .map(|n| format!("    data: {n}\n"))
            .collect::<String>(),
        op = p.operating_point,
        theta = crate::format::csv_num(user_units(
            p.collective_rad,
            rad_to_deg,
            autorotor_core::model::units::deg_to_rad
        )),
    )
}

/// The text of `autorotor presets`.
pub fn list() -> String {
    let mut out = String::from(
        "Rotor presets (Niemi & Gowda, AIAA 2011-1191; the PCA-2 autogiro of NACA TR 434/475; the\n\
         AutoGyro 8.4 m teetering rotor of docs/research/teetering_rotors.md);\n\
         use one with `preset = \"NAME\"`, or print it as TOML with `autorotor presets --show NAME`.\n\n",
    );
    for p in presets::all() {
        out.push_str(&describe(&p));
        out.push('\n');
    }
    out
}

/// The text of `autorotor presets --show NAME`: a `[rotor]` + `[airfoil]` block
/// (the shipped polar), then the parametric alternative as a commented-out
/// `[airfoil]` table.
pub fn show(name: &str) -> Result<String, AppError> {
    let Some(p) = presets::find(name) else {
        let names = presets::names();
        let mut msg = format!(
            "unknown preset \"{name}\"; the presets are: {}",
            names.join(", ")
        );
        if let Some(s) = schema::closest(name, names.iter().copied()) {
            msg.push_str(&format!(" (did you mean \"{s}\"?)"));
        }
        return Err(AppError::Usage(msg));
    };
    let collective = user_units(
        p.collective_rad,
        rad_to_deg,
        autorotor_core::model::units::deg_to_rad,
    );
    let header = format!(
        "Preset \"{name}\": {title}\n\
         Source: {source}\n\
         Section: {note}\n\
         [airfoil] below is the default, the shipped polar {polar} ({polar_title}); the\n\
         parametric alternative is commented out at the end.\n\
         Operating point: {op}\n\
         The collective for this rotor: collective_deg = {collective} in [maneuver].\n\
         Every value is explicit: use this block instead of `preset = \"{name}\"`,\n\
         and add the [initial] and [maneuver] tables.",
        name = p.name,
        title = p.title,
        source = p.source,
        note = p.section_note,
        polar = p.polar,
        polar_title = polar_title(&p),
        op = p.operating_point,
        collective = crate::format::toml_float(collective),
    );
    let mut text = rotor_and_airfoil_toml(
        &header,
        &rotor_cfg_from_preset(&p),
        &AirfoilCfg::Shipped {
            name: p.polar.to_string(),
            surface: p.surface,
            drag_offset: 0.0,
        },
    );
    text.push_str(
        "\n# The parametric alternative (docs/theory.md §12 model): replace the [airfoil]\n\
         # table above with\n",
    );
    for line in airfoil_toml(&AirfoilCfg::Parametric(parametric_cfg(&p.section))).lines() {
        text.push_str(&format!("# {line}\n"));
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn show_parses_as_toml() {
        for name in presets::names() {
            let text = show(name).unwrap();
            let v: toml::Value = toml::from_str(&text).unwrap();
            assert!(v.get("rotor").is_some() && v.get("airfoil").is_some());
        }
        assert!(show("nope").is_err());
    }

    /// `--show` gives the shipped polar; uncommenting the alternative gives
    /// the preset's parametric section, and both resolve like the preset.
    #[test]
    fn show_resolves_to_the_presets_sections() {
        use crate::config::{load_text, Purpose};
        let rest = "\n[initial]\nrotor_speed_rpm = 400.0\n\n[maneuver]\nduration_s = 0.1\n\
                    airspeed_m_s = 20.0\nshaft_angle_deg = 8.0\ncollective_deg = 2.0\n";
        let resolve = |text: String| {
            load_text(
                "t.toml".into(),
                text,
                std::path::Path::new("."),
                Purpose::Simulate,
            )
            .unwrap()
            .resolved
        };
        for p in presets::all() {
            let text = show(p.name).unwrap();
            let shown = resolve(format!("{text}{rest}"));
            let preset = resolve(format!("preset = \"{}\"\n{rest}", p.name));
            assert_eq!(
                shown.airfoil,
                AirfoilCfg::Shipped {
                    name: p.polar.into(),
                    surface: p.surface,
                    drag_offset: 0.0,
                }
            );
            assert_eq!(shown.airfoil, preset.airfoil, "{}", p.name);
            assert_eq!(shown.rotor, preset.rotor, "{}", p.name);
            let (head, alternative) = text.split_once("\n# The parametric alternative").unwrap();
            let (_, head) = head.split_once("\n[airfoil]\n").unwrap();
            assert!(head.contains("kind = \"shipped\""), "{head}");
            let uncommented: String = alternative
                .lines()
                .skip(2)
                .map(|l| format!("{}\n", l.strip_prefix("# ").unwrap()))
                .collect();
            let rotor = text.split_once("\n[airfoil]\n").unwrap().0;
            let parametric = resolve(format!("{rotor}{uncommented}{rest}"));
            assert_eq!(
                parametric.airfoil,
                AirfoilCfg::Parametric(parametric_cfg(&p.section)),
                "{}",
                p.name
            );
        }
        assert!(list().contains("kind = \"parametric\""));
    }
}
