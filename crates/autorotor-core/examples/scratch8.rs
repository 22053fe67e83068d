use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
fn main() {
    let p = presets::find("lock-townend-6ft").unwrap();
    for cd0 in [0.012, 0.016] {
        let mut sec = p.section;
        sec.cd0 = cd0;
        sec.cd1_per_rad = -0.0216;
        sec.stall_rad = 0.26;
        let model = RotorModel::new(
            p.rotor.clone(),
            AeroModel::Section(Section::Parametric(sec)),
            Atmosphere::sea_level(),
            ModelOptions::default(),
        );
        let man = Maneuver::steady(deg_to_rad(17.5), 32.0 * 0.3048, deg_to_rad(3.0));
        let mut spec = SimulationSpec::for_rotor_speed(9.0, 76.0);
        spec.settle_revs = 10;
        let s = simulate(
            &model,
            &man,
            &InitialConditions::uniform(4, 76.0, 0.05),
            &spec,
            &mut NullRecorder,
        )
        .unwrap();
        println!("6ft cd0 {cd0}: 76 -> {:.2} rad/s at 9 s", s.final_state[1]);
    }
}
