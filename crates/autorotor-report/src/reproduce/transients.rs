//! Figs 11–14 and their sensitivity runs: time simulations of the example
//! configurations (`autorotor_core::simulate`), in parallel, and the steady
//! autorotations they start from.
//!
//! - Fig. 11: `examples/fig11.toml` as it is (the 6 ft rotor decelerating).
//! - Fig. 12: `examples/fig12.toml` released 5 % above its hump speed, which
//!   is computed here (the lowest unstable equilibrium of its torque curve).
//! - Figs 13 and 14: `examples/fig13.toml` and `fig14.toml` (the 30 ft rotor's
//!   pushovers), each also with a linear-ramp α_s(t) of the same start and
//!   durations, and with the shipped NACA 0015 polar instead of the §12
//!   parametric section: the two inputs the paper does not give.

use autorotor_core::model::units::rad_s_to_rpm;
use autorotor_core::rotor_system::StateLayout;
use autorotor_core::schedule::{Dip, Schedule};
use autorotor_core::simulate::{simulate, AzimuthCrossing, Record, Recorder, Summary};
use autorotor_core::steady::equilibria::Equilibrium;
use autorotor_core::steady::map::{shaft_angle_map, MapOptions};
use autorotor_core::steady::SpeedRange;
use rayon::prelude::*;

use super::inputs::{toml_num, Example, Input, FIG11, FIG12, FIG13, FIG14};
use crate::error::unsolved;
use crate::error::AppError;
use crate::steady::curve::CurveAnalysis;

/// Record every n-th step for the plots (10° of azimuth at the examples' 1°
/// step); the rotor-speed extremes come from every step.
const RECORD_EVERY_STEPS: usize = 10;
/// Fig. 12 starts this factor above the hump speed.
pub const FIG12_START_ABOVE_HUMP: f64 = 1.05;
/// Rotor-speed range and scan points of the steady autorotation the 30 ft
/// rotor settles to (those of `examples/autorotation.toml`), rpm.
const SETTLED_SCAN_RPM: (f64, f64, usize) = (200.0, 600.0, 21);

/// The recorded time history of one run (blade 1's flapping at ψ = 0° and
/// 180° from the azimuth crossings).
#[derive(Default)]
pub struct Trace {
    pub t_s: Vec<f64>,
    pub omega_rad_s: Vec<f64>,
    pub shaft_angle_rad: Vec<f64>,
    /// (t s, β rad) of blade 1 passing ψ = 0° (downwind).
    pub flap_0: Vec<(f64, f64)>,
    /// … and ψ = 180° (upwind).
    pub flap_180: Vec<(f64, f64)>,
}

impl Recorder for Trace {
    fn record(&mut self, r: &Record) {
        self.t_s.push(r.t_s);
        self.omega_rad_s.push(r.state[StateLayout::OMEGA]);
        self.shaft_angle_rad.push(r.inputs.shaft_angle_rad);
    }

    fn crossing(&mut self, c: &AzimuthCrossing) {
        if c.blade == 0 {
            let v = if c.azimuth_rad == 0.0 {
                &mut self.flap_0
            } else {
                &mut self.flap_180
            };
            v.push((c.t_s, c.flap_rad));
        }
    }
}

/// A finished simulation.
pub struct Run {
    pub input: Input,
    pub trace: Trace,
    pub summary: Summary,
}

impl Run {
    /// Ω at `t_s` (linear between records), rad/s.
    pub fn omega_at(&self, t_s: f64) -> f64 {
        let (t, w) = (&self.trace.t_s, &self.trace.omega_rad_s);
        let i = t.partition_point(|&x| x < t_s).clamp(1, t.len() - 1);
        let f = ((t_s - t[i - 1]) / (t[i] - t[i - 1])).clamp(0.0, 1.0);
        w[i - 1] + f * (w[i] - w[i - 1])
    }

    pub fn initial_rad_s(&self) -> f64 {
        self.trace.omega_rad_s[0]
    }

    pub fn final_rad_s(&self) -> f64 {
        *self.trace.omega_rad_s.last().expect("the first record")
    }

    /// Ω at each whole second from 0 to the end, rad/s.
    pub fn each_second_rad_s(&self) -> Vec<f64> {
        let end = self.summary.final_time_s;
        (0..=(end + 1e-9).floor() as usize)
            .map(|s| self.omega_at(s as f64))
            .collect()
    }

    pub fn min_rpm(&self) -> f64 {
        rad_s_to_rpm(self.summary.rotor_speed_min.value)
    }
}

/// Run the simulation of `input`.
pub fn run_input(input: Input) -> Result<Run, AppError> {
    let (mut setup, _) = input.run_setup()?;
    setup.spec.output_every_steps = RECORD_EVERY_STEPS;
    let mut trace = Trace::default();
    let summary = simulate(
        &setup.model,
        &setup.maneuver,
        &setup.init,
        &setup.spec,
        &mut trace,
    )
    .map_err(AppError::Simulation)?;
    Ok(Run {
        input,
        trace,
        summary,
    })
}

/// α_s(t) of a pushover.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShaftSchedule {
    /// The examples' cosine dip.
    CosineDip,
    /// Straight lines between the dip's corners (same start and durations).
    LinearRamp,
}

/// The section of a pushover.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Airfoil {
    /// The docs/theory.md §12 parametric NACA 0015-like polar the examples pin.
    Section12,
    /// The shipped NeuralFoil NACA 0015 polar (`[airfoil] kind = "shipped"`), in the
    /// 30 ft preset's surface state (rough).
    Shipped,
}

impl Airfoil {
    pub const ALL: [Airfoil; 2] = [Airfoil::Section12, Airfoil::Shipped];

    pub fn label(self) -> &'static str {
        match self {
            Airfoil::Section12 => "§12 parametric section",
            Airfoil::Shipped => "shipped NACA 0015 polar (rough)",
        }
    }

    /// The example with this section.
    fn apply(self, input: Input) -> Input {
        match self {
            Airfoil::Section12 => input,
            Airfoil::Shipped => input.with("airfoil.kind", "\"shipped\""),
        }
    }
}

/// One pushover run's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    pub schedule: ShaftSchedule,
    pub airfoil: Airfoil,
}

impl Variant {
    /// The examples as they are.
    pub const BASE: Variant = Variant {
        schedule: ShaftSchedule::CosineDip,
        airfoil: Airfoil::Section12,
    };

    /// Every variant, the base first.
    pub const ALL: [Variant; 4] = [
        Variant::BASE,
        Variant {
            schedule: ShaftSchedule::LinearRamp,
            airfoil: Airfoil::Section12,
        },
        Variant {
            schedule: ShaftSchedule::CosineDip,
            airfoil: Airfoil::Shipped,
        },
        Variant {
            schedule: ShaftSchedule::LinearRamp,
            airfoil: Airfoil::Shipped,
        },
    ];

    pub fn label(self) -> String {
        format!("{}, {}", self.schedule_label(), self.airfoil.label())
    }

    /// The shaft-angle schedule's name.
    pub fn schedule_label(self) -> &'static str {
        match self.schedule {
            ShaftSchedule::CosineDip => "cosine dip",
            ShaftSchedule::LinearRamp => "linear ramp",
        }
    }
}

/// The dip of a pushover example (its shape in degrees and seconds) and the
/// example's airspeed and collective at t = 0 (constant in both), for titles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExampleDip {
    pub airspeed_m_s: f64,
    pub collective_deg: f64,
    /// `maneuver.shaft_angle_deg`'s dip, deg and s.
    pub shape: Dip,
}

impl ExampleDip {
    /// The dip of an example's `maneuver.shaft_angle_deg`.
    fn of(example: &Example) -> Result<ExampleDip, AppError> {
        let (_, loaded) = Input::example(example).run_setup()?;
        let airspeed_m_s = loaded.resolved.maneuver.airspeed_m_s.initial();
        let collective_deg = loaded.resolved.maneuver.collective_deg.initial();
        match loaded.resolved.maneuver.shaft_angle_deg {
            Schedule::Dip(shape) => Ok(ExampleDip {
                airspeed_m_s,
                collective_deg,
                shape,
            }),
            _ => Err(AppError::Usage(format!(
                "{}: maneuver.shaft_angle_deg is not a dip",
                example.path
            ))),
        }
    }

    /// When the shaft is back at its base angle, s.
    pub fn end_s(&self) -> f64 {
        self.shape.end_s()
    }

    /// The linear ramp through the dip's corners, as a TOML schedule table.
    pub fn ramp_toml(&self) -> String {
        let d = &self.shape;
        let bottom = d.bottom();
        let mut knots = vec![(d.start_s, d.base), (d.start_s + d.down_s, bottom)];
        if d.hold_s > 0.0 {
            knots.push((d.start_s + d.down_s + d.hold_s, bottom));
        }
        knots.push((d.end_s(), d.base));
        let list = |f: fn(&(f64, f64)) -> f64| {
            knots
                .iter()
                .map(|k| toml_num(f(k)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        format!(
            "{{ t_s = [{}], values = [{}], interpolation = \"linear\" }}",
            list(|k| k.0),
            list(|k| k.1)
        )
    }
}

/// A pushover (Fig. 13 or 14) in every [`Variant`].
pub struct Pushover {
    pub example: Example,
    pub dip: ExampleDip,
    /// In the order of [`Variant::ALL`].
    pub runs: Vec<(Variant, Run)>,
}

impl Pushover {
    pub fn run(&self, v: Variant) -> &Run {
        &self
            .runs
            .iter()
            .find(|(w, _)| *w == v)
            .expect("every variant runs")
            .1
    }

    pub fn base(&self) -> &Run {
        self.run(Variant::BASE)
    }

    /// The example in variant `v`; with the shipped section it starts at that
    /// section's steady autorotation (`settled`) instead of 380 rpm.
    fn input(&self, v: Variant, settled: &Equilibrium) -> Input {
        let input = Input::example(&self.example);
        let input = match v.schedule {
            ShaftSchedule::CosineDip => input,
            ShaftSchedule::LinearRamp => {
                input.with("maneuver.shaft_angle_deg", &self.dip.ramp_toml())
            }
        };
        match v.airfoil {
            Airfoil::Section12 => input,
            Airfoil::Shipped => v.airfoil.apply(input).with(
                "initial.rotor_speed_rpm",
                &toml_num(rad_s_to_rpm(settled.omega_rad_s)),
            ),
        }
    }
}

/// Fig. 12: the hump speed and the run released above it.
pub struct Acceleration {
    pub hump: Equilibrium,
    /// The stable autorotation above it, if in the range.
    pub stable: Option<Equilibrium>,
    pub run: Run,
}

/// Everything of Figs 11–14.
pub struct Transients {
    pub fig11: Run,
    pub fig12: Acceleration,
    /// The stable autorotation at the pushovers' initial α_s (4°), per section.
    pub settled: Vec<(Airfoil, Equilibrium)>,
    pub fig13: Pushover,
    pub fig14: Pushover,
}

impl Transients {
    pub fn settled(&self, a: Airfoil) -> &Equilibrium {
        &self
            .settled
            .iter()
            .find(|(b, _)| *b == a)
            .expect("every section settles")
            .1
    }
}

/// Fig. 12: hump speed of `examples/fig12.toml`, then the run from 5 % above.
///
/// The hump speed comes from the same analysis as `autorotor hump
/// examples/fig12.toml` ([`CurveAnalysis`]: its `[equilibria]` scan, roots
/// and jumps refined independently of the scan, docs/theory.md §8.4), so the
/// two give the same value.
fn acceleration() -> Result<Acceleration, AppError> {
    let setup = Input::example(&FIG12).steady_setup()?;
    let fail = |what: String| {
        unsolved(
            format!("{}: {what}", FIG12.path),
            "`autorotor torque-curve examples/fig12.toml --out DIR` shows the scan (exit code 1)",
        )
    };
    let analysis = CurveAnalysis::run(&setup);
    if let Err(e) = &analysis.equilibria {
        return Err(fail(e.to_string()));
    }
    let max_mu = setup.options.max_autorotation_advance_ratio;
    let hump = analysis
        .hump()
        .cloned()
        .ok_or_else(|| fail("no hump speed in the [equilibria] range".into()))?;
    let stable = analysis
        .equilibria
        .iter()
        .flatten()
        .filter(|e| e.is_autorotation(max_mu))
        .max_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s))
        .cloned();
    let start = FIG12_START_ABOVE_HUMP * hump.omega_rad_s;
    let run =
        run_input(Input::example(&FIG12).with("initial.rotor_speed_rad_s", &toml_num(start)))?;
    Ok(Acceleration { hump, stable, run })
}

/// The stable autorotation of the 30 ft rotor at the pushovers' steady inputs.
fn settled(airfoil: Airfoil) -> Result<Equilibrium, AppError> {
    let setup = airfoil.apply(Input::example(&FIG13)).steady_setup()?;
    let (lo, hi, points) = SETTLED_SCAN_RPM;
    let speeds = SpeedRange::from_rpm(lo, hi, points)
        .map_err(|e| AppError::Usage(format!("the settled scan: {e}")))?;
    let options = MapOptions {
        equilibrium: setup.options,
        ..MapOptions::new(speeds)
    };
    let alpha = setup.maneuver.shaft_angle_rad.initial();
    let fail = |what: String| {
        unsolved(
            format!("{} ({}): {what}", FIG13.path, airfoil.label()),
            "`autorotor trim examples/autorotation.toml` shows the free autorotation trim \
             (exit code 1)",
        )
    };
    let column = shaft_angle_map(&setup.model, &setup.maneuver, &[alpha], &options)
        .map_err(|e| fail(e.to_string()))?
        .remove(0);
    column
        .autorotation(options.equilibrium.max_autorotation_advance_ratio)
        .cloned()
        .ok_or_else(|| fail(format!("no stable autorotation between {lo} and {hi} rpm")))
}

/// Every run, in parallel (the steady autorotations first: the shipped
/// section's pushovers start there); the results are collected in a fixed order.
pub fn run() -> Result<Transients, AppError> {
    let mut pushovers = [FIG13, FIG14]
        .iter()
        .map(|e| {
            Ok(Pushover {
                example: *e,
                dip: ExampleDip::of(e)?,
                runs: Vec::new(),
            })
        })
        .collect::<Result<Vec<_>, AppError>>()?;
    let settled_at = Airfoil::ALL
        .par_iter()
        .map(|&a| settled(a).map(|e| (a, e)))
        .collect::<Result<Vec<_>, AppError>>()?;
    let settled_for = |a: Airfoil| {
        &settled_at
            .iter()
            .find(|(b, _)| *b == a)
            .expect("every section settles")
            .1
    };
    let variants: Vec<(usize, Variant)> = (0..pushovers.len())
        .flat_map(|k| Variant::ALL.map(|v| (k, v)))
        .collect();
    let ((fig11, fig12), runs) = rayon::join(
        || rayon::join(|| run_input(Input::example(&FIG11)), acceleration),
        || {
            variants
                .par_iter()
                .map(|&(k, v)| run_input(pushovers[k].input(v, settled_for(v.airfoil))))
                .collect::<Result<Vec<Run>, AppError>>()
        },
    );
    for (&(k, v), r) in variants.iter().zip(runs?) {
        pushovers[k].runs.push((v, r));
    }
    let mut pushovers = pushovers.into_iter();
    Ok(Transients {
        fig11: fig11?,
        fig12: fig12?,
        settled: settled_at,
        fig13: pushovers.next().expect("Fig. 13"),
        fig14: pushovers.next().expect("Fig. 14"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_has_the_dips_corners() {
        let dip = ExampleDip::of(&FIG14).unwrap();
        assert_eq!(dip.end_s(), 4.5);
        assert_eq!(
            dip.ramp_toml(),
            "{ t_s = [0.5, 2.5, 4.5], values = [4.0, -4.0, 4.0], interpolation = \"linear\" }"
        );
        let p = Pushover {
            example: FIG14,
            dip,
            runs: Vec::new(),
        };
        let settled = settled(Airfoil::Shipped).unwrap();
        let input = p.input(Variant::ALL[3], &settled);
        let (setup, _) = input.run_setup().unwrap();
        assert!((setup.init.rotor_speed_rad_s - settled.omega_rad_s).abs() < 1e-9);
        let alpha = |t: f64| setup.maneuver.shaft_angle_rad.sample(t).value.to_degrees();
        assert!((alpha(1.5) - 0.0).abs() < 1e-9 && (alpha(2.5) + 4.0).abs() < 1e-9);
        let loaded = input.load(crate::config::Purpose::Simulate).unwrap();
        assert!(matches!(
            loaded.resolved.airfoil,
            crate::config::resolved::AirfoilCfg::Shipped { .. }
        ));
    }
}
