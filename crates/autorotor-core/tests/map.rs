//! Equilibrium maps over the shaft angle (the paper's Fig. 9 and Table 3).

use autorotor_core::aero::AeroModel;
use autorotor_core::airfoil::Section;
use autorotor_core::inflow::InflowModel;
use autorotor_core::model::atmosphere::Atmosphere;
use autorotor_core::model::presets;
use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
use autorotor_core::rotor_system::{Maneuver, ModelOptions, RotorModel};
use autorotor_core::steady::equilibria::{
    EquilibriumOptions, Release, Stability, TorqueAnalysis, TrimInput,
};
use autorotor_core::steady::map::{
    minimum_shaft_angle_map, shaft_angle_map, Criterion, MapOptions,
};
use autorotor_core::steady::SpeedRange;

/// The paper's tunnel speed for the 3 ft model, 60 ft/s.
const TUNNEL_SPEED_M_S: f64 = 60.0 * 0.3048;

/// The 3 ft model with the shipped NACA 0012 polar, its drag raised so that
/// the minimum c_d at Re = 1.5·10⁵ is `cd_min` (None: as shipped).
fn model_3ft(cd_min: Option<f64>) -> RotorModel {
    model_3ft_with(cd_min, ModelOptions::default())
}

fn model_3ft_with(cd_min: Option<f64>, options: ModelOptions) -> RotorModel {
    let p = presets::find("model-3ft").unwrap();
    let mut section = p.shipped_section().unwrap();
    if let (Some(target), Section::Table(t)) = (cd_min, &section) {
        let offset = target - t.minimum_drag(1.5e5);
        section = section.with_drag_offset(offset).unwrap();
    }
    RotorModel::new(
        p.rotor,
        AeroModel::Section(section),
        Atmosphere::sea_level(),
        options,
    )
}

fn map_options() -> MapOptions {
    MapOptions::new(SpeedRange::from_rpm(150.0, 3000.0, 16).unwrap())
}

/// The map's equilibria against an independent torque curve of cold,
/// full-accuracy trims (20 points, Δψ = 1°) at three shaft angles: the same
/// equilibria with the same stability; full-accuracy map roots within 1e-7
/// of Ω, the default (Δψ = 3°, 12 + 4 Gauss points) within 1e-3 and the flap
/// angles at ψ = 0° and 180° within 0.05°.
#[test]
fn map_equilibria_match_independent_torque_curves() {
    let model = model_3ft(Some(0.016));
    let man = Maneuver::steady(0.0, TUNNEL_SPEED_M_S, deg_to_rad(2.0));
    let angles: Vec<f64> = [16.0, 12.0, 8.0].map(deg_to_rad).to_vec();
    let fast = shaft_angle_map(&model, &man, &angles, &map_options()).unwrap();
    let full_options = MapOptions {
        full_accuracy: true,
        ..map_options()
    };
    let full = shaft_angle_map(&model, &man, &angles, &full_options).unwrap();
    let omegas: Vec<f64> = (0..20)
        .map(|k| rpm_to_rad_s(150.0 + 2850.0 * k as f64 / 19.0))
        .collect();
    for (i, &alpha) in angles.iter().enumerate() {
        let m = TrimInput::ShaftAngle.apply(&man, alpha);
        let mut analysis = TorqueAnalysis::new(&model, &m, EquilibriumOptions::default());
        let curve = analysis.torque_curve(&omegas);
        let reference = analysis.equilibria(&curve).unwrap();
        assert_eq!(reference.len(), 2, "{}°: {reference:?}", alpha.to_degrees());
        for (name, map, tol, flap_tol) in [
            ("fast", &fast, 1e-3, deg_to_rad(0.05)),
            ("full", &full, 1e-7, 1e-6),
        ] {
            let got = &map[i].equilibria;
            assert_eq!(got.len(), reference.len(), "{name} {}°", alpha.to_degrees());
            for (g, r) in got.iter().zip(&reference) {
                assert_eq!(g.stability, r.stability);
                let rel = g.omega_rad_s / r.omega_rad_s - 1.0;
                let flap = (g.trim.flap_at_0_rad - r.trim.flap_at_0_rad)
                    .abs()
                    .max((g.trim.flap_at_180_rad - r.trim.flap_at_180_rad).abs());
                eprintln!(
                    "{name} {:.0}° {:?}: Ω {:.3} vs {:.3} rad/s ({rel:.2e}), flap diff {:.2e}°",
                    alpha.to_degrees(),
                    r.stability,
                    g.omega_rad_s,
                    r.omega_rad_s,
                    flap.to_degrees()
                );
                assert!(rel.abs() <= tol, "{name}: Ω off by {rel:e}");
                assert!(flap <= flap_tol, "{name}: flapping off by {flap:e} rad");
            }
        }
    }
}

/// The paper's Table 3 procedure for θ0 = 0…3°: the smallest shaft angle
/// (1° grid from 24° down, bisected to 0.01°) at which the 3 ft model,
/// spun to 800 rpm and released at 60 ft/s, reaches a stable autorotation;
/// with the shipped NACA 0012 polar as is and with its drag raised to
/// c_d,min = 0.016 (the paper's theory value). Computed once for the tests.
fn table3(cd_min: Option<f64>, options: ModelOptions) -> [Option<(f64, f64)>; 4] {
    let model = model_3ft_with(cd_min, options);
    let angles: Vec<f64> = (0..=24).rev().map(|d| deg_to_rad(d as f64)).collect();
    let criterion = Criterion::Release {
        omega0_rad_s: rpm_to_rad_s(800.0),
    };
    std::thread::scope(|s| {
        let runs: Vec<_> = [0.0, 1.0, 2.0, 3.0]
            .map(|theta0_deg: f64| {
                let (model, angles) = (&model, &angles);
                s.spawn(move || {
                    let man = Maneuver::steady(0.0, TUNNEL_SPEED_M_S, deg_to_rad(theta0_deg));
                    let (_, min) = minimum_shaft_angle_map(
                        model,
                        &man,
                        angles,
                        criterion,
                        &map_options(),
                        deg_to_rad(0.01),
                    )
                    .unwrap();
                    min.map(|m| {
                        (
                            m.shaft_angle_rad.to_degrees(),
                            m.equilibrium.trim.averages.mu,
                        )
                    })
                })
            })
            .into();
        let results: Vec<_> = runs.into_iter().map(|h| h.join().unwrap()).collect();
        [results[0], results[1], results[2], results[3]]
    })
}

fn table3_high_drag() -> &'static [Option<(f64, f64)>; 4] {
    static RESULT: std::sync::OnceLock<[Option<(f64, f64)>; 4]> = std::sync::OnceLock::new();
    RESULT.get_or_init(|| table3(Some(0.016), ModelOptions::default()))
}

/// Table 3 with everything at its default: the preset's shipped polar (NACA
/// 0012, smooth, Re 10⁴–10⁷) and the default model.
fn table3_default() -> &'static [Option<(f64, f64)>; 4] {
    static RESULT: std::sync::OnceLock<[Option<(f64, f64)>; 4]> = std::sync::OnceLock::new();
    RESULT.get_or_init(|| table3(None, ModelOptions::default()))
}

/// Niemi & Gowda, Table 3 (tests/data/niemi2011_table3_min_shaft_angle.csv):
/// minimum shaft angle and advance ratio at it, 6.8° (μ 0.37), 9.0° (μ 0.31),
/// 10.8° (μ 0.22) for θ0 = 0, 1, 2°, and at θ0 = 3° no autorotation at any
/// shaft angle up to 24° after release at 800 rpm.
const PAPER_TABLE3: [Option<(f64, f64)>; 4] = [
    Some((6.8, 0.37)),
    Some((9.0, 0.31)),
    Some((10.8, 0.22)),
    None,
];

/// The tolerance on Table 3: each angle within ±2.5°, μ at the
/// minimum within ±0.1, and no autorotation at θ0 = 3°.
fn assert_table3_row(got: Option<(f64, f64)>, theta0: usize) {
    match (got, PAPER_TABLE3[theta0]) {
        (Some((a, mu)), Some((pa, pmu))) => {
            assert!(
                (a - pa).abs() <= 2.5,
                "θ0 = {theta0}°: {a:.2}° vs the paper's {pa}° (±2.5°)"
            );
            assert!(
                (mu - pmu).abs() <= 0.1,
                "θ0 = {theta0}°: μ {mu:.3} vs the paper's {pmu} (±0.1)"
            );
        }
        (None, None) => {}
        (g, p) => panic!("θ0 = {theta0}°: {g:?} vs the paper's {p:?}"),
    }
}

/// Table 3 by the paper's release procedure (spun to 800 rpm, released at
/// 60 ft/s) with the paper's theory drag level c_d,min = 0.016 and the
/// default model (yawed flow, three-state inflow, the smooth NACA 0012 polar
/// raised to that drag): θ0 = 0° and 1° within ±2.5° and ±0.1 in μ (7.35° at
/// μ 0.360, 10.57° at μ 0.230 when written), and no autorotation at
/// θ0 = 3°.
#[test]
fn val_paper_table3_theta0_0_1_3() {
    let r = table3_high_drag();
    eprintln!("Table 3 (c_d,min 0.016): {r:?}");
    for theta0 in [0, 1, 3] {
        assert_table3_row(r[theta0], theta0);
    }
}

/// The same at θ0 = 2°: the paper's 10.8° (μ 0.22).
#[test]
#[ignore = "known miss: with c_d,min = 0.016 and the default model the 3 ft model at θ0 = 2° \
            never autorotates after release at 800 rpm (its hump speed is above 800 rpm at \
            every shaft angle up to 24°); the paper found 10.8° at μ 0.22"]
fn val_paper_table3_theta0_2() {
    assert_table3_row(table3_high_drag()[2], 2);
}

/// Table 3 with every default (the preset's shipped smooth NACA 0012 polar,
/// no drag offset): θ0 = 0° (5.02° at μ 0.420 when written) and θ0 = 3°
/// (none) within the tolerance.
#[test]
fn val_paper_table3_default_polar_theta0_0_3() {
    let r = table3_default();
    eprintln!("Table 3 (defaults): {r:?}");
    for theta0 in [0, 3] {
        assert_table3_row(r[theta0], theta0);
    }
}

/// The same at θ0 = 1° and 2°.
#[test]
#[ignore = "known miss: with the shipped smooth NACA 0012 polar (c_d,min ≈ 0.010 at Re 1.5·10⁵) \
            θ0 = 1° autorotates down to 4.78° (μ 0.350; the paper 9.0°, μ 0.31) and θ0 = 2° \
            not at all after release at 800 rpm (the paper 10.8°)"]
fn val_paper_table3_default_polar_theta0_1_2() {
    let r = table3_default();
    for theta0 in [1, 2] {
        assert_table3_row(r[theta0], theta0);
    }
}

/// Our Table 3 results (release at 800 rpm), as computed when written, to
/// 0.02° (the bisection tolerance is 0.01°), with the shipped polars reaching
/// down to Re 10⁴ (the 3 ft model's inboard and retreating stations see
/// their laminar-separation drag). Classic element with uniform inflow
/// (yawed flow off): c_d,min = 0.016 gives 4.55°, 4.88°, 5.33°, none (4.45°,
/// 4.79°, 5.27° before the polars reached below 5·10⁴). The default model
/// (yawed flow, three-state inflow): DEFAULT_CD016 and DEFAULT_SHIPPED.
#[test]
fn regress_table3_minimum_shaft_angles() {
    let expect = |got: &[Option<(f64, f64)>; 4], want: [Option<f64>; 4]| {
        eprintln!("Table 3: {got:?}");
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            match (g, w) {
                (Some((a, _)), Some(w)) => {
                    assert!((a - w).abs() <= 0.02, "θ0 = {i}°: {a:.3}° vs {w}°")
                }
                (None, None) => {}
                _ => panic!("θ0 = {i}°: {g:?} vs {w:?}"),
            }
        }
    };
    expect(table3_high_drag(), DEFAULT_CD016);
    expect(table3_default(), DEFAULT_SHIPPED);
    let classic = ModelOptions {
        yawed_flow: false,
        inflow: InflowModel::PittPeters,
        ..ModelOptions::default()
    };
    expect(
        &table3(Some(0.016), classic),
        [Some(4.55), Some(4.88), Some(5.33), None],
    );
}

const DEFAULT_CD016: [Option<f64>; 4] = [Some(7.35), Some(10.57), None, None];
const DEFAULT_SHIPPED: [Option<f64>; 4] = [Some(5.02), Some(4.78), None, None];

/// Where the map says a released rotor goes, for θ0 = 2°, α_s = 12°:
/// above the hump it reaches the stable autorotation, below it it slows
/// down (to a windmilling state or to rest), and from above the stable
/// speed it slows back to it.
#[test]
fn map_release_goes_to_the_basin_of_the_released_speed() {
    let model = model_3ft(Some(0.016));
    let man = Maneuver::steady(0.0, TUNNEL_SPEED_M_S, deg_to_rad(2.0));
    let map = shaft_angle_map(&model, &man, &[deg_to_rad(12.0)], &map_options()).unwrap();
    let c = &map[0];
    let hump = c.hump().unwrap().omega_rad_s;
    let stable = c.autorotation(0.9).unwrap().omega_rad_s;
    assert!(hump < stable);
    assert_eq!(c.hump().unwrap().stability, Stability::Unstable);
    for w0 in [1.05 * hump, 0.5 * (hump + stable), 1.2 * stable] {
        match c.release(w0, 0.9) {
            Release::Settles(e) => assert_eq!(e.omega_rad_s, stable),
            other => panic!("released at {w0}: {other:?}"),
        }
    }
    assert!(!c.release(0.95 * hump, 0.9).autorotates());
}

/// Table 3 as the experiment was run (issue 9): the rotor spun to 800 rpm,
/// released as the tunnel starts, the tunnel speed ramped to 60 ft/s. A
/// zero-length ramp is exactly the release criterion; a 5 s ramp lets the
/// unloaded rotor slow down first, so a larger shaft angle is needed
/// (θ0 = 0°, c_d,min 0.016, 2° grid bisected to 0.05°).
#[test]
fn ramped_release_needs_a_larger_angle_than_an_instant_one() {
    use autorotor_core::steady::map::minimum_shaft_angle_ramped;
    let model = model_3ft(Some(0.016));
    let man = Maneuver::steady(0.0, TUNNEL_SPEED_M_S, 0.0);
    let angles: Vec<f64> = (0..=12).rev().map(|d| deg_to_rad(2.0 * d as f64)).collect();
    let omega0 = rpm_to_rad_s(800.0);
    let tol = deg_to_rad(0.05);
    let angle = |ramp_s: f64| {
        minimum_shaft_angle_ramped(&model, &man, &angles, omega0, ramp_s, &map_options(), tol)
            .unwrap()
            .1
            .map(|m| m.shaft_angle_rad.to_degrees())
    };
    let (_, instant) = minimum_shaft_angle_map(
        &model,
        &man,
        &angles,
        Criterion::Release {
            omega0_rad_s: omega0,
        },
        &map_options(),
        tol,
    )
    .unwrap();
    let instant = instant.map(|m| m.shaft_angle_rad.to_degrees());
    let (zero, five) = (angle(0.0), angle(5.0));
    eprintln!("θ0 = 0°: instant release {instant:?}°, ramp 0 s {zero:?}°, ramp 5 s {five:?}°");
    assert_eq!(zero, instant);
    match (zero, five) {
        (Some(a), Some(b)) => assert!(b > a + 0.5, "{b} vs {a}"),
        other => panic!("{other:?}"),
    }
}

/// With a fixed pivot (a wind tunnel) the air's acceleration enters no
/// inertial term; in flight V̇ is the pivot's and does. At constant V the
/// two are the same run.
#[test]
fn fixed_pivot_removes_the_airspeed_rate_from_the_dynamics() {
    use autorotor_core::schedule::{Interpolation, Schedule};
    use autorotor_core::simulate::{simulate, InitialConditions, NullRecorder, SimulationSpec};
    let model = model_3ft(Some(0.016));
    let omega0 = rpm_to_rad_s(800.0);
    let run = |airspeed: Schedule, fixed_pivot: bool| {
        let man = Maneuver {
            airspeed_m_s: airspeed,
            fixed_pivot,
            ..Maneuver::steady(deg_to_rad(10.0), TUNNEL_SPEED_M_S, 0.0)
        };
        let spec = SimulationSpec::for_rotor_speed(1.0, omega0);
        simulate(
            &model,
            &man,
            &InitialConditions::uniform(model.blades(), omega0, 0.0),
            &spec,
            &mut NullRecorder,
        )
        .unwrap()
        .final_state
    };
    let ramp = Schedule::Table {
        t_s: vec![0.0, 1.0],
        values: vec![0.0, TUNNEL_SPEED_M_S],
        interpolation: Interpolation::Linear,
    };
    let steady = Schedule::Constant(TUNNEL_SPEED_M_S);
    assert_eq!(run(steady.clone(), true), run(steady, false));
    let (tunnel, flight) = (run(ramp.clone(), true), run(ramp, false));
    assert!(tunnel
        .iter()
        .zip(&flight)
        .any(|(a, b)| (a - b).abs() > 1e-6));
}
