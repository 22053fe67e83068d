use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::{csv, AirfoilTable, Section};
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
fn main() {
    let dir = std::path::Path::new("/work/shared/data/airfoils/sandia-sand80-2114");
    let mut polars = vec![];
    for re in ["360000", "700000", "1000000", "2000000", "5000000"] {
        polars.extend(
            csv::load_polars(
                &dir.join(format!("naca0015_Re{re}.csv")),
                Some(re.parse().unwrap()),
            )
            .unwrap(),
        );
    }
    let table = AirfoilTable::new("naca0015", polars, true).unwrap();
    let p = presets::find("prototype-30ft").unwrap();
    let model = RotorModel::new(
        p.rotor.clone(),
        AeroModel::Section(Section::Table(table)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(40.0, om0);
    spec.settle_revs = 10;
    let s = simulate(
        &model,
        &man,
        &InitialConditions::uniform(3, om0, 0.06),
        &spec,
        &mut NullRecorder,
    )
    .unwrap();
    println!(
        "sandia 0015: final rpm {:.2}",
        rad_s_to_rpm(s.final_state[1])
    );
}
