//! `autorotor presets`: the paper's rotors (autorotor_core::presets), listed
//! with their key numbers or printed as a pasteable TOML block.

use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::presets::{self, Preset};
use autorotor_core::units::rad_to_deg;

use crate::config::resolve::{parametric_cfg, rotor_cfg_from_preset};
use crate::config::resolved::{rotor_and_airfoil_toml, AirfoilCfg};
use crate::config::schema;
use crate::error::AppError;
use crate::format::{significant as sig, user_units};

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
    format!(
        "{name:<18} {title}\n\
         {pad}blades {b}, R = {radius} m, c = {chord} m, e = {e} m, r_c = {rc} m, \
         sigma = {sigma}\n\
         {pad}I_h = {ih} kg·m², I_p = {ip} kg·m², W·d_CM = {wd} N·m, {stops}\n\
         {pad}Lock number {lock} at sea level (a = {a}/rad)\n\
         {pad}section: {note}\n\
         {pad}paper's operating point: {op}; collective {theta}°\n\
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
        note = p.section_note,
        notes = p
            .data_notes
            .iter()
            .map(|n| format!("    data: {n}\n"))
            .collect::<String>(),
        op = p.operating_point,
        theta = crate::format::csv_num(user_units(
            p.collective_rad,
            rad_to_deg,
            autorotor_core::units::deg_to_rad
        )),
    )
}

/// The text of `autorotor presets`.
pub fn list() -> String {
    let mut out = String::from(
        "Rotor presets (Niemi & Gowda, AIAA 2011-1191); use one with `preset = \"NAME\"`,\n\
         or print it as TOML with `autorotor presets --show NAME`.\n\n",
    );
    for p in presets::all() {
        out.push_str(&describe(&p));
        out.push('\n');
    }
    out
}

/// The text of `autorotor presets --show NAME`: a `[rotor]` + `[airfoil]` block.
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
        autorotor_core::units::deg_to_rad,
    );
    let header = format!(
        "Preset \"{name}\": {title}\n\
         Source: {source}\n\
         Section: {note}\n\
         Paper's operating point: {op}\n\
         The paper's collective for this rotor: collective_deg = {collective} in [maneuver].\n\
         Every value is explicit: use this block instead of `preset = \"{name}\"`,\n\
         and add the [initial] and [maneuver] tables.",
        name = p.name,
        title = p.title,
        source = p.source,
        note = p.section_note,
        op = p.operating_point,
        collective = crate::format::toml_float(collective),
    );
    Ok(rotor_and_airfoil_toml(
        &header,
        &rotor_cfg_from_preset(&p),
        &AirfoilCfg::Parametric(parametric_cfg(&p.section)),
    ))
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
}
