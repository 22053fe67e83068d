use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
struct R(Vec<(f64, f64)>);
impl Recorder for R {
    fn record(&mut self, r: &Record) {
        self.0.push((r.t_s, r.state[1]));
    }
}
fn main() {
    let p = presets::find("prototype-30ft").unwrap();
    let model = RotorModel::new(
        p.rotor.clone(),
        AeroModel::Section(Section::Parametric(p.section)),
        Atmosphere::sea_level(),
        ModelOptions::default(),
    );
    let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
    let om0 = rpm_to_rad_s(380.0);
    let mut spec = SimulationSpec::for_rotor_speed(120.0, om0);
    spec.settle_revs = 10;
    let mut r = R(vec![]);
    simulate(
        &model,
        &man,
        &InitialConditions::uniform(3, om0, 0.06),
        &spec,
        &mut r,
    )
    .unwrap();
    // rev-averaged every 5 s
    for k in 0..24 {
        let t0 = 5.0 * k as f64;
        let v: Vec<f64> =
            r.0.iter()
                .filter(|(t, _)| *t >= t0 && *t < t0 + 0.158)
                .map(|x| x.1)
                .collect();
        let mx = v.iter().cloned().fold(f64::MIN, f64::max);
        let mn = v.iter().cloned().fold(f64::MAX, f64::min);
        println!(
            "t {t0:5.1} mean rpm {:.4} ripple {:.4}",
            rad_s_to_rpm(v.iter().sum::<f64>() / v.len() as f64),
            rad_s_to_rpm(mx - mn)
        );
    }
}
