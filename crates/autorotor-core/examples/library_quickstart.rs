//! Using autorotor-core as a library: release the 30 ft rotor of the paper at
//! 380 rpm in steady flight (α_s = 4°, V = 36.48 m/s, θ0 = 6°) and print where
//! its rotor speed settles.
//!
//! `cargo run --release -p autorotor-core --example library_quickstart`

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::presets;
use autorotor_core::model::units::{deg_to_rad, rad_s_to_rpm, rpm_to_rad_s};
use autorotor_core::rotor_system::{Maneuver, ModelOptions, RotorModel, StateLayout};
use autorotor_core::simulate::{simulate, InitialConditions, NullRecorder, Settle, SimulationSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let preset = presets::find("prototype-30ft").ok_or("preset not found")?;
    let model = RotorModel::new(
        preset.rotor,
        AeroModel::Section(Section::Parametric(preset.section)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    let maneuver = Maneuver::steady(deg_to_rad(4.0), 36.48, preset.collective_rad);
    let omega0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(40.0, omega0);
    spec.settle = Settle::Revolutions(10);
    let init = InitialConditions::uniform(model.blades(), omega0, deg_to_rad(3.0));
    let summary = simulate(&model, &maneuver, &init, &spec, &mut NullRecorder)?;
    println!(
        "released at 380 rpm, the rotor settles at {:.1} rpm after {} steps (min {:.1}, max {:.1})",
        rad_s_to_rpm(summary.final_state[StateLayout::OMEGA]),
        summary.steps,
        rad_s_to_rpm(summary.rotor_speed_min.value),
        rad_s_to_rpm(summary.rotor_speed_max.value),
    );
    Ok(())
}
