use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
fn main() {
    let p = presets::find("model-3ft").unwrap();
    let model = RotorModel::new(
        p.rotor.clone(),
        AeroModel::Section(Section::Parametric(p.section)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    for (a, th) in [
        (-15.0, 0.0),
        (-15.0, 2.0),
        (5.0, 10.0),
        (8.0, 12.0),
        (-5.0, 12.0),
        (0.0, 8.0),
    ] {
        let man = Maneuver::steady(deg_to_rad(a), 18.3, deg_to_rad(th));
        let om0 = rpm_to_rad_s(800.0);
        let spec = SimulationSpec::for_rotor_speed(8.0, om0);
        let s = simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om0, 0.0),
            &spec,
            &mut NullRecorder,
        )
        .unwrap();
        println!("a {a} th {th}: min {:.1} rpm at {:.2}  max {:.1} final {:.1} flap {:.1}..{:.1} stop {}", rad_s_to_rpm(s.rotor_speed_min.value), s.rotor_speed_min.t_s, rad_s_to_rpm(s.rotor_speed_max.value), rad_s_to_rpm(s.final_state[1]), rad_to_deg(s.flap_min[0].value), rad_to_deg(s.flap_max[0].value), s.stop_contact);
    }
}
