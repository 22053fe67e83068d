use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::atmosphere::Atmosphere;
use autorotor_core::dynamics::*;
use autorotor_core::presets;
use autorotor_core::simulate::*;
use autorotor_core::units::*;

struct Last(Vec<f64>, f64, f64);
impl Recorder for Last {
    fn record(&mut self, r: &Record) {
        self.0 = r.state.to_vec();
        self.1 = r.evaluation.total.thrust_n;
        self.2 = r.evaluation.glauert_residual_m2_s2;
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
    let init = InitialConditions::uniform(3, om0, deg_to_rad(3.0));
    let mut spec = SimulationSpec::for_rotor_speed(30.0, om0);
    spec.settle_revs = 20;
    let mut rec = Last(vec![], 0.0, 0.0);
    let t = std::time::Instant::now();
    let s = simulate(&model, &man, &init, &spec, &mut rec).unwrap();
    println!("wall {:?} steps {}", t.elapsed(), s.steps);
    let om = s.final_state[1];
    let ct = rec.1 / (1.225 * model.rotor.disk_area_m2() * (om * 4.572f64).powi(2));
    println!(
        "final rpm {:.2}  min {:.2} max {:.2}  CT {:.5} mu {:.4} vi {:.3} glauert {:e}",
        rad_s_to_rpm(om),
        rad_s_to_rpm(s.rotor_speed_min.value),
        rad_s_to_rpm(s.rotor_speed_max.value),
        ct,
        36.48 * deg_to_rad(4.0).cos() / (om * 4.572),
        s.final_state[2],
        rec.2
    );
    // Fig 13 like
    let mut man2 = man.clone();
    man2.shaft_angle_rad = autorotor_core::schedule::Schedule::Dip {
        base: deg_to_rad(4.0),
        depth: deg_to_rad(4.0),
        start_s: 0.0,
        down_s: 1.0,
        hold_s: 0.0,
        up_s: 1.0,
    };
    let mut spec2 = SimulationSpec::for_rotor_speed(6.0, om0);
    spec2.settle_revs = 20;
    let init2 = InitialConditions {
        rotor_speed_rad_s: om,
        ..init.clone()
    };
    let t = std::time::Instant::now();
    let s2 = simulate(&model, &man2, &init2, &spec2, &mut NullRecorder).unwrap();
    println!(
        "fig13: wall {:?} steps {} min rpm {:.2} at {:.2}s final {:.2}",
        t.elapsed(),
        s2.steps,
        rad_s_to_rpm(s2.rotor_speed_min.value),
        s2.rotor_speed_min.t_s,
        rad_s_to_rpm(s2.final_state[1])
    );
    man2.shaft_angle_rad = autorotor_core::schedule::Schedule::Dip {
        base: deg_to_rad(4.0),
        depth: deg_to_rad(8.0),
        start_s: 0.0,
        down_s: 2.0,
        hold_s: 0.0,
        up_s: 2.0,
    };
    let mut spec3 = spec2.clone();
    spec3.duration_s = 8.0;
    let s3 = simulate(&model, &man2, &init2, &spec3, &mut NullRecorder).unwrap();
    println!(
        "fig14 (4s): min rpm {:.2} at {:.2}s final {:.2}",
        rad_s_to_rpm(s3.rotor_speed_min.value),
        s3.rotor_speed_min.t_s,
        rad_s_to_rpm(s3.final_state[1])
    );
}
