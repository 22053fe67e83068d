use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;
struct R(Vec<(f64, f64, f64, f64)>);
impl Recorder for R {
    fn record(&mut self, r: &Record) {
        self.0.push((
            r.state[0],
            r.state[3],
            r.evaluation.total.torque_nm,
            r.evaluation.total.thrust_n,
        ));
    }
}
fn main() {
    let p = presets::find("prototype-30ft").unwrap();
    for (nl, nt) in [(8, 2), (12, 3), (16, 4), (24, 6), (40, 8), (80, 12)] {
        let model = RotorModel::new(
            p.rotor.clone(),
            AeroModel::Section(Section::Parametric(p.section)),
            Atmosphere::sea_level(),
            ModelOptions {
                rotor_speed_equation: RotorSpeedEquation::Fixed,
                ..ModelOptions::default()
            },
        )
        .with_quadrature(nl, nt);
        let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
        let om = rpm_to_rad_s(376.0);
        let mut spec = SimulationSpec::for_rotor_speed(2.0 * std::f64::consts::PI / om, om);
        spec.settle_revs = 30;
        let mut r = R(vec![]);
        simulate(
            &model,
            &man,
            &InitialConditions::uniform(3, om, 0.06),
            &spec,
            &mut r,
        )
        .unwrap();
        r.0.pop();
        let n = r.0.len() as f64;
        let q: f64 = r.0.iter().map(|x| x.2).sum::<f64>() / n;
        let t: f64 = r.0.iter().map(|x| x.3).sum::<f64>() / n;
        let h = autorotor_core::harmonics::flap_harmonics(
            &r.0.iter().map(|x| (x.0, x.1)).collect::<Vec<_>>(),
        );
        println!(
            "{nl}+{nt}: Q {q:.3} Nm  T {t:.2} N  a0 {:.5} a1 {:.5} b1 {:.5}",
            rad_to_deg(h.a0),
            rad_to_deg(h.a1),
            rad_to_deg(h.b1)
        );
    }
}
