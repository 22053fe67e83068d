//! The PCA-2 autogiro's steady glides (Wheatley, NACA TR 475): measured rotor
//! speed, rotor lift coefficient and flapping against a rotor-alone free
//! autorotation trim at each glide's airspeed, disk angle of attack and air
//! density (docs/theory.md §16).
//!
//! **Data.** The TR 475 table (`tests/data/pca2/pca2_tr475_glides.csv` of the
//! repository, a third-party transcription; provenance and caveats in its
//! header) is compiled in ([`TR475_CSV`], `include_str!`), so the library,
//! the `reproduce` report and the tests need no file at run time and read
//! the very same bytes. Each glide is converted to SI once ([`Glide`]): the
//! air density from the specific weight, ρ = w/g; the airspeed from the
//! dynamic pressure, V = √(2q/ρ); the kinematic viscosity from the ISA
//! dynamic viscosity at the glide's pressure altitude over that density.
//!
//! **Conventions.** TR 475's α is the angle of attack of the rotor disk (the
//! plane normal to the rotor axis): μ = V cos α/(ΩR) reproduces the tabulated
//! μ, so α is our shaft angle α_s. The flapping is read as
//! β = a0 − a1 cos ψ − b1 sin ψ with ψ from downwind in the direction of
//! rotation (the data file's stated assumption), which is exactly the
//! convention of [`crate::numerics::harmonics`] (blade 1 of [`PeriodicTrim::harmonics`],
//! ψ in the direction of rotation for either sense of rotation): a1 > 0 tilts
//! the disk back, b1 > 0 tilts it towards the advancing side. So the
//! predicted harmonics are compared as they are. Rotor lift is the force
//! normal to the flight path, L = T cos α − H sin α
//! ([`crate::steady::trim::RevolutionAverages::lift_n`]); C_L = L/(q πR²).
//!
//! **The model.** [`Setup`] holds the rotor, the aerodynamic model and the
//! [`ModelOptions`] (inflow, flapping and rotor-speed equations): every model
//! variant plugs in unchanged. [`Setup::pca2`] is the `pca2` preset with its
//! shipped section. The trim is rotor-alone: the measured rotor lift is a
//! prediction, not an input, and the gravity term of the flapping equation
//! takes the shaft angle as the tilt from the vertical (level flight; in the
//! glide the shaft is tilted by the attitude, a small change of the blade
//! weight's moment, ≤ 3 % of a moment that is itself ~10 % of the coning
//! moment).
//!
//! **Collective.** The blade pitch of the PCA-2 in these flights is not
//! known to us, so it is calibrated once ([`Collective::Calibrated`]): θ0 such
//! that the model autorotates at the measured rotor speed of one glide
//! ([`CALIBRATION_RUN`]), then held for every other glide. The calibration
//! glide is reported as such, not as a validation point.
//!
//! The calibration takes the lowest θ0 in [`Setup::collective_lo_rad`],
//! [`Setup::collective_hi_rad`] that autorotates stably at the target speed.
//! At the time of writing (shipped goe429, default model with yawed flow)
//! the model's rotor speed at run 4's V and α *rises* with θ0, from 133 rpm
//! at 0° to about 173 rpm near 4°, then falls slowly (170 rpm at 8°): the
//! measured 143.6 rpm is met only at θ0 ≈ 0.44°, on the rising side, with
//! 56 % of the measured lift; the θ0 that gives the measured lift (≈ 1.8°)
//! spins the rotor about 15 % too fast. So with this section no collective
//! reconciles the measured rotor speed and lift: the model's rotor is short
//! of torque-absorbing drag (the shipped polar is a smooth, free-transition
//! NeuralFoil section, c_d ≈ 0.006 at Re 2·10⁶) or long of autorotative drive.

use crate::aero::AeroModel;
use crate::airfoil::AirfoilError;
use crate::model::atmosphere::Atmosphere;
use crate::model::presets;
use crate::model::rotor::Rotor;
use crate::model::units::{deg_to_rad, rad_to_deg, rpm_to_rad_s, G0_M_S2, M_PER_FT, N_PER_LBF};
use crate::rotor_system::{Maneuver, ModelOptions, RotorModel};
use crate::steady::equilibria::{
    autorotation_trim, solve_input_in_range, EquilibriumError, EquilibriumOptions, TrimInput,
};
use crate::steady::trim::PeriodicTrim;
use crate::steady::SpeedRange;
use std::f64::consts::PI;

/// The TR 475 glide table as shipped in the repository (with its header).
pub const TR475_CSV: &str = include_str!("../../../../tests/data/pca2/pca2_tr475_glides.csv");

/// The glide whose measured rotor speed calibrates the collective: run 4
/// (μ = 0.241), mid-way through the μ ≤ 0.45 range, with no caveat in the
/// data (α = θ − γ holds, α given, unremarkable lift) and clear of both ends
/// (run 10's α = 24.9° and the high-μ runs 1, 2).
pub const CALIBRATION_RUN: u32 = 4;

/// The goals hold for runs up to this advance ratio.
pub const GOAL_MAX_ADVANCE_RATIO: f64 = 0.45;

/// One steady glide of TR 475, in SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Glide {
    /// Run number in the TR 475 table.
    pub run: u32,
    /// Pressure altitude, m.
    pub pressure_altitude_m: f64,
    /// From the specific weight: ρ = w/g.
    pub density_kg_m3: f64,
    /// ISA dynamic viscosity at the pressure altitude over `density_kg_m3`.
    pub kinematic_viscosity_m2_s: f64,
    /// Fuselage attitude θ (None where the table has none).
    pub attitude_rad: Option<f64>,
    /// Flight-path angle γ (negative descending).
    pub flight_path_rad: f64,
    /// Rotor-disk angle of attack α (our shaft angle α_s); None for run 2.
    pub alpha_rad: Option<f64>,
    /// Dynamic pressure q, Pa.
    pub dynamic_pressure_pa: f64,
    /// Measured rotor speed Ω, rad/s.
    pub rotor_speed_rad_s: f64,
    /// Advance ratio as tabulated.
    pub mu: f64,
    /// Gross weight of the aircraft, N.
    pub weight_n: f64,
    /// Rotor lift (normal to the flight path) as tabulated, N.
    pub rotor_lift_n: f64,
    /// Lift of the fixed wing as tabulated, N.
    pub wing_lift_n: f64,
    /// Rotor lift coefficient L/(q πR²) as tabulated.
    pub c_l: f64,
    /// Measured coning $a_0$, rad.
    pub a0_rad: f64,
    /// Measured longitudinal flapping $a_1$ (> 0: disk tilted back), rad.
    pub a1_rad: f64,
    /// Measured lateral flapping $b_1$ (> 0: disk tilted to the advancing side), rad.
    pub b1_rad: f64,
}

impl Glide {
    /// True airspeed V = √(2q/ρ), m/s.
    pub fn airspeed_m_s(&self) -> f64 {
        (2.0 * self.dynamic_pressure_pa / self.density_kg_m3).sqrt()
    }

    /// μ = V cos α/(ΩR) from the measured V, α and Ω (None without α).
    pub fn mu_from_measurements(&self, radius_m: f64) -> Option<f64> {
        self.alpha_rad
            .map(|a| self.airspeed_m_s() * a.cos() / (self.rotor_speed_rad_s * radius_m))
    }

    /// Air properties of the glide.
    pub fn atmosphere(&self) -> Atmosphere {
        Atmosphere {
            density_kg_m3: self.density_kg_m3,
            kinematic_viscosity_m2_s: self.kinematic_viscosity_m2_s,
        }
    }

    /// Why the glide cannot be predicted at all (None: it can).
    pub fn exclusion(&self) -> Option<&'static str> {
        self.alpha_rad.is_none().then_some(
            "no disk angle of attack in the table (and the tabulated mu is not reproduced)",
        )
    }

    /// A caveat on the data of the glide (from the data file's header).
    pub fn caveat(&self) -> Option<&'static str> {
        match self.run {
            2 => Some("no alpha"),
            8 => Some("alpha 5.0 deg inconsistent with theta - gamma = 8.2 deg"),
            9 => Some("alpha 12.1 deg inconsistent with theta - gamma = 12.9 deg"),
            10 => Some(
                "lift doubted by a third party (2610 lb total for 2930 lb weight; \
                 but L = W cos(gamma) holds in this 26.7 deg glide); alpha 24.9 deg",
            ),
            _ => None,
        }
    }
}

fn parse_err(line: usize, msg: impl std::fmt::Display) -> String {
    format!("pca2_tr475_glides.csv line {line}: {msg}")
}

/// Parse a TR 475 glide table (the columns of [`TR475_CSV`], in any order;
/// `#` lines are comments).
pub fn parse_tr475(text: &str) -> Result<Vec<Glide>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let (_, header) = lines.next().ok_or("no header line")?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let col = |name: &str| {
        cols.iter()
            .position(|c| *c == name)
            .ok_or_else(|| format!("no column \"{name}\""))
    };
    let names = [
        "run",
        "pressure_alt_ft",
        "spec_weight_lb_ft3",
        "attitude_deg",
        "flight_path_deg",
        "alpha_deg",
        "q_lb_ft2",
        "rotor_rpm",
        "mu",
        "weight_lb",
        "wing_lift_lb",
        "rotor_lift_lb",
        "CL_rotor",
        "a0_deg",
        "a1_deg",
        "b1_deg",
    ];
    let index: Vec<usize> = names.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let lbf_per_ft2 = N_PER_LBF / (M_PER_FT * M_PER_FT);
    let mut glides = Vec::new();
    for (k, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |i: usize| -> Result<Option<f64>, String> {
            let s = fields
                .get(index[i])
                .ok_or_else(|| parse_err(k + 1, format!("no {} field", names[i])))?;
            if s.is_empty() {
                return Ok(None);
            }
            s.parse::<f64>()
                .map(Some)
                .map_err(|e| parse_err(k + 1, format!("{}: {e}", names[i])))
        };
        let need = |i: usize| -> Result<f64, String> {
            get(i)?.ok_or_else(|| parse_err(k + 1, format!("{} is empty", names[i])))
        };
        let altitude_m = need(1)? * M_PER_FT;
        // Specific weight lbf/ft³ → N/m³ → density w/g.
        let density_kg_m3 = need(2)? * N_PER_LBF / M_PER_FT.powi(3) / G0_M_S2;
        let isa = Atmosphere::isa(altitude_m);
        let dynamic_viscosity = isa.kinematic_viscosity_m2_s * isa.density_kg_m3;
        glides.push(Glide {
            run: need(0)? as u32,
            pressure_altitude_m: altitude_m,
            density_kg_m3,
            kinematic_viscosity_m2_s: dynamic_viscosity / density_kg_m3,
            attitude_rad: get(3)?.map(deg_to_rad),
            flight_path_rad: deg_to_rad(need(4)?),
            alpha_rad: get(5)?.map(deg_to_rad),
            dynamic_pressure_pa: need(6)? * lbf_per_ft2,
            rotor_speed_rad_s: rpm_to_rad_s(need(7)?),
            mu: need(8)?,
            weight_n: need(9)? * N_PER_LBF,
            wing_lift_n: need(10)? * N_PER_LBF,
            rotor_lift_n: need(11)? * N_PER_LBF,
            c_l: need(12)?,
            a0_rad: deg_to_rad(need(13)?),
            a1_rad: deg_to_rad(need(14)?),
            b1_rad: deg_to_rad(need(15)?),
        });
    }
    Ok(glides)
}

/// The shipped TR 475 glides ([`TR475_CSV`]).
pub fn tr475_glides() -> Vec<Glide> {
    parse_tr475(TR475_CSV).expect("the compiled-in TR 475 table parses")
}

/// The model judged: rotor, aerodynamics, options, and the search settings.
#[derive(Clone, Debug)]
pub struct Setup {
    /// The rotor.
    pub rotor: Rotor,
    /// Section aerodynamics.
    pub aero: AeroModel,
    /// Inflow, flapping and rotor-speed equations.
    pub options: ModelOptions,
    /// Options of the autorotation search and its trims.
    pub equilibrium: EquilibriumOptions,
    /// Radial quadrature (lift-span and tip Gauss points).
    pub quadrature: (usize, usize),
    /// The rotor speeds of the free autorotation search, and the trims of
    /// its torque scan.
    pub speeds: SpeedRange,
    /// Bottom of the collective range of the calibration, rad.
    pub collective_lo_rad: f64,
    /// Top of the collective range of the calibration, rad.
    pub collective_hi_rad: f64,
}

impl Setup {
    /// Any rotor, aerodynamic model and options; a 6-point torque scan over
    /// 80–250 rpm (80 rpm keeps μ below 0.9 in every glide but the excluded
    /// run 2, clear of the windmilling branch near μ = 1), its stable root refined to 1e-8 Ω (the default trim
    /// options: Δψ = 1°), calibration within −2°…10°.
    pub fn new(rotor: Rotor, aero: AeroModel, options: ModelOptions) -> Setup {
        Setup {
            rotor,
            aero,
            options,
            equilibrium: EquilibriumOptions {
                omega_tolerance: 1e-8,
                ..EquilibriumOptions::default()
            },
            quadrature: (
                RotorModel::DEFAULT_LIFT_POINTS,
                RotorModel::DEFAULT_TIP_POINTS,
            ),
            speeds: SpeedRange::from_rpm(80.0, 250.0, 6)
                .expect("80 to 250 rpm at 6 speeds is a range"),
            collective_lo_rad: deg_to_rad(-2.0),
            collective_hi_rad: deg_to_rad(10.0),
        }
    }

    /// The `pca2` preset with its shipped section (goe429) and `options`.
    pub fn pca2(options: ModelOptions) -> Result<Setup, AirfoilError> {
        let p = presets::find("pca2").expect("the pca2 preset exists");
        let section = p.shipped_section()?;
        Ok(Setup::new(p.rotor, AeroModel::Section(section), options))
    }

    /// The engine model in the glide's air.
    pub fn model(&self, glide: &Glide) -> RotorModel {
        RotorModel::new(
            self.rotor.clone(),
            self.aero.clone(),
            glide.atmosphere(),
            self.options,
        )
        .with_quadrature(self.quadrature.0, self.quadrature.1)
    }

    /// The glide's steady inputs at collective θ0 (None without α).
    pub fn maneuver(&self, glide: &Glide, collective_rad: f64) -> Option<Maneuver> {
        glide
            .alpha_rad
            .map(|a| Maneuver::steady(a, glide.airspeed_m_s(), collective_rad))
    }
}

/// The model's steady autorotation in one glide.
#[derive(Clone, Debug, PartialEq)]
pub struct Prediction {
    /// Predicted autorotation rotor speed Ω, rad/s.
    pub rotor_speed_rad_s: f64,
    /// Predicted advance ratio μ = V cos α_s/(ΩR), –.
    pub mu: f64,
    /// Predicted rotor lift (normal to the flight path), N.
    pub lift_n: f64,
    /// L/(q πR²) with the glide's measured q.
    pub c_l: f64,
    /// Predicted coning $a_0$ of blade 1, rad.
    pub a0_rad: f64,
    /// Predicted longitudinal flapping $a_1$, rad.
    pub a1_rad: f64,
    /// Predicted lateral flapping $b_1$, rad.
    pub b1_rad: f64,
    /// Rotor lift over rotor drag (wind axes).
    pub lift_to_drag: Option<f64>,
    /// Predicted thrust coefficient T/(ρA(ΩR)²), –.
    pub c_t: f64,
}

impl Prediction {
    fn from_trim(trim: &PeriodicTrim, glide: &Glide, disk_area_m2: f64) -> Prediction {
        let a = &trim.averages;
        Prediction {
            rotor_speed_rad_s: trim.omega_rad_s,
            mu: a.mu,
            lift_n: a.lift_n,
            c_l: a.lift_n / (glide.dynamic_pressure_pa * disk_area_m2),
            a0_rad: trim.harmonics.a0,
            a1_rad: trim.harmonics.a1,
            b1_rad: trim.harmonics.b1,
            lift_to_drag: a.lift_to_drag(),
            c_t: a.c_t,
        }
    }
}

/// Why a comparison with a glide could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValidationError {
    /// The glide lacks an input the comparison needs (its data say why).
    #[error("run {run}: {why}")]
    Unusable {
        /// TR 475 run number.
        run: u32,
        /// What is missing.
        why: String,
    },
    /// No glide of TR 475 has this run number.
    #[error("no TR 475 run {0}")]
    NoRun(u32),
    /// The model found no autorotation (or no calibrating collective).
    #[error(transparent)]
    Equilibrium(#[from] EquilibriumError),
}

/// Free autorotation trim of `setup` in `glide` at collective θ0.
pub fn predict(
    setup: &Setup,
    glide: &Glide,
    collective_rad: f64,
) -> Result<Prediction, ValidationError> {
    let man = setup
        .maneuver(glide, collective_rad)
        .ok_or_else(|| ValidationError::Unusable {
            run: glide.run,
            why: glide.exclusion().unwrap_or("no inputs").to_string(),
        })?;
    let model = setup.model(glide);
    let e = autorotation_trim(&model, &man, setup.speeds, setup.equilibrium)?;
    Ok(Prediction::from_trim(
        &e.trim,
        glide,
        setup.rotor.disk_area_m2(),
    ))
}

/// θ0 at which the model autorotates (stably) at `glide`'s measured rotor
/// speed, searched in the setup's collective range.
pub fn calibrate_collective(setup: &Setup, glide: &Glide) -> Result<f64, ValidationError> {
    let man = setup
        .maneuver(glide, 0.0)
        .ok_or_else(|| ValidationError::Unusable {
            run: glide.run,
            why: "cannot calibrate: no alpha".to_string(),
        })?;
    let model = setup.model(glide);
    solve_input_in_range(
        &model,
        &man,
        TrimInput::Collective,
        glide.rotor_speed_rad_s,
        setup.collective_lo_rad,
        setup.collective_hi_rad,
        6,
        setup.equilibrium,
    )
    .map(|found| found.value)
    .map_err(ValidationError::from)
}

/// How the collective is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Collective {
    /// Given, rad.
    Fixed(f64),
    /// Calibrated on this run's measured rotor speed.
    Calibrated {
        /// The TR 475 run number.
        run: u32,
    },
}

/// The part a glide plays in the comparison.
#[derive(Clone, Debug, PartialEq)]
pub enum Role {
    /// Its measured rotor speed set the collective: not a validation point.
    Calibration,
    /// A validation point inside the goals' range (μ ≤ 0.45).
    Validation,
    /// Predicted and reported, outside the goals' range.
    OutsideGoals,
    /// Not predicted, with the reason.
    Excluded(&'static str),
}

impl Role {
    /// The role in words, for reports.
    pub fn name(&self) -> &'static str {
        match self {
            Role::Calibration => "calibration",
            Role::Validation => "validation",
            Role::OutsideGoals => "outside the goals (mu > 0.45)",
            Role::Excluded(_) => "excluded",
        }
    }
}

/// Measured and predicted values of one glide.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The glide as measured (SI).
    pub glide: Glide,
    /// Its part in the comparison.
    pub role: Role,
    /// None when excluded; Err(message) when the trim failed.
    pub prediction: Option<Result<Prediction, String>>,
}

impl Row {
    /// The prediction, when there is one.
    pub fn predicted(&self) -> Option<&Prediction> {
        self.prediction.as_ref().and_then(|p| p.as_ref().ok())
    }

    /// Predicted rotor speed relative to the measured, %.
    pub fn rotor_speed_error_percent(&self) -> Option<f64> {
        self.predicted()
            .map(|p| 100.0 * (p.rotor_speed_rad_s / self.glide.rotor_speed_rad_s - 1.0))
    }

    /// Predicted C_L relative to the measured, %.
    pub fn c_l_error_percent(&self) -> Option<f64> {
        self.predicted()
            .map(|p| 100.0 * (p.c_l / self.glide.c_l - 1.0))
    }

    /// Predicted minus measured a0, a1, b1, deg.
    pub fn flapping_error_deg(&self) -> Option<[f64; 3]> {
        let g = &self.glide;
        self.predicted().map(|p| {
            [
                rad_to_deg(p.a0_rad - g.a0_rad),
                rad_to_deg(p.a1_rad - g.a1_rad),
                rad_to_deg(p.b1_rad - g.b1_rad),
            ]
        })
    }

    /// Predicted minus tabulated μ.
    pub fn mu_error(&self) -> Option<f64> {
        self.predicted().map(|p| p.mu - self.glide.mu)
    }
}

/// The whole comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The collective used for every glide, rad.
    pub collective_rad: f64,
    /// How the collective was chosen.
    pub collective: Collective,
    /// One row per TR 475 glide, in table order.
    pub rows: Vec<Row>,
}

impl Comparison {
    /// The validation rows (μ ≤ 0.45, not the calibration run); a row's
    /// prediction may be an `Err` when its trim failed.
    pub fn validation_rows(&self) -> impl Iterator<Item = &Row> {
        self.rows.iter().filter(|r| r.role == Role::Validation)
    }
}

/// The collective of a comparison, rad: given, or calibrated on a run.
pub fn collective_rad(setup: &Setup, collective: Collective) -> Result<f64, ValidationError> {
    match collective {
        Collective::Fixed(v) => Ok(v),
        Collective::Calibrated { run } => {
            let glides = tr475_glides();
            let g = glides
                .iter()
                .find(|g| g.run == run)
                .ok_or(ValidationError::NoRun(run))?;
            calibrate_collective(setup, g)
        }
    }
}

/// Every TR 475 glide with its role in a comparison.
pub fn tr475_roles(collective: Collective) -> Vec<(Glide, Role)> {
    let calibration_run = match collective {
        Collective::Calibrated { run } => Some(run),
        Collective::Fixed(_) => None,
    };
    tr475_glides()
        .into_iter()
        .map(|g| {
            let role = if let Some(why) = g.exclusion() {
                Role::Excluded(why)
            } else if Some(g.run) == calibration_run {
                Role::Calibration
            } else if g.mu <= GOAL_MAX_ADVANCE_RATIO {
                Role::Validation
            } else {
                Role::OutsideGoals
            };
            (g, role)
        })
        .collect()
}

/// One glide's row: the prediction at θ0 unless the glide is excluded.
pub fn compare_glide(setup: &Setup, glide: &Glide, role: &Role, collective_rad: f64) -> Row {
    let prediction = match role {
        Role::Excluded(_) => None,
        _ => Some(predict(setup, glide, collective_rad).map_err(|e| e.to_string())),
    };
    Row {
        glide: glide.clone(),
        role: role.clone(),
        prediction,
    }
}

/// Predict every TR 475 glide with `setup`; the collective fixed or
/// calibrated on one run. Glides are trimmed on up to `threads` threads
/// (interleaved; the rows come back in table order, the same on any count).
pub fn compare_tr475(
    setup: &Setup,
    collective: Collective,
    threads: usize,
) -> Result<Comparison, ValidationError> {
    let theta0 = collective_rad(setup, collective)?;
    let work = tr475_roles(collective);
    let run_one = |(g, r): &(Glide, Role)| compare_glide(setup, g, r, theta0);
    let threads = threads.clamp(1, work.len().max(1));
    let rows = if threads == 1 {
        work.iter().map(run_one).collect()
    } else {
        let mut slots: Vec<Option<Row>> = vec![None; work.len()];
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads)
                .map(|t| {
                    let work = &work;
                    let run_one = &run_one;
                    s.spawn(move || {
                        (t..work.len())
                            .step_by(threads)
                            .map(|i| (i, run_one(&work[i])))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            for h in handles {
                for (i, row) in h.join().expect("a PCA-2 trim thread panicked") {
                    slots[i] = Some(row);
                }
            }
        });
        slots
            .into_iter()
            .map(|r| r.expect("every glide done"))
            .collect()
    };
    Ok(Comparison {
        collective_rad: theta0,
        collective,
        rows,
    })
}

/// Disk area of the TR 475 rotor (R = 22.5 ft), m² (for C_L checks).
pub fn tr475_disk_area_m2() -> f64 {
    let r = 22.5 * M_PER_FT;
    PI * r * r
}
