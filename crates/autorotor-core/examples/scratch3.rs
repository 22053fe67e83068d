use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
fn main() {
    let p = presets::find("prototype-30ft").unwrap();
    let mut model = RotorModel::new(
        p.rotor.clone(),
        AeroModel::Section(Section::Parametric(p.section)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    model.aero = AeroModel::Linear {
        lift_slope_per_rad: 5.73,
        cd0: 0.01,
        reverse_flow_fix: false,
    };
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    for st in [8.0, 4.0, 2.0, 1.0, 0.5, 0.25] {
        let mut spec = SimulationSpec::for_rotor_speed(1.5, om0);
        spec.step_rad = deg_to_rad(st);
        let s = simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om0, 0.06),
            &spec,
            &mut NullRecorder,
        )
        .unwrap();
        println!(
            "{st}: {:.12} {:.12} {:.12} {:.12} steps {}",
            s.final_state[1], s.final_state[3], s.final_state[6], s.final_state[2], s.steps
        );
    }
}
