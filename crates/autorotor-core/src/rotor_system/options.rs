//! Modelling options and the model fixed during a run: which flapping and
//! rotor-speed equations (docs/theory.md §3, §4), which aerodynamics and
//! inflow, and the [`RotorModel`] that holds them with the rotor, the air
//! and the blade stations.

use super::{FlapStates, StateLayout};
use crate::aero::{AeroModel, Kinematics, Stations};
use crate::inflow::InflowModel;
use crate::model::atmosphere::Atmosphere;
use crate::model::rotor::{Hub, Rotor};

/// Which flapping equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlapEquation {
    /// (F-full), exact for a rigid blade on an offset hinge.
    Full,
    /// (F-simple), the paper's Eq. 3.
    Simple,
}

/// Which rotor-speed equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RotorSpeedEquation {
    /// (R-full).
    Full,
    /// (R-simple), the paper's Eq. 4.
    Simple,
    /// Ω held constant.
    Fixed,
}

crate::names::impl_named!(FlapEquation {
    Full => "full",
    Simple => "simple",
});

crate::names::impl_named!(RotorSpeedEquation {
    Full => "full",
    Simple => "simple",
    Fixed => "fixed",
});

/// Modelling options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelOptions {
    /// Flapping equation: (F-full), the default, or (F-simple) (docs/theory.md §3).
    pub flap_equation: FlapEquation,
    /// Rotor-speed equation: (R-full), the default, (R-simple) or Ω fixed (docs/theory.md §4).
    pub rotor_speed_equation: RotorSpeedEquation,
    /// Induced-velocity model (docs/theory.md §6, §14); default three-state Pitt–Peters.
    pub inflow: InflowModel,
    /// Exact or small-angle blade kinematics (docs/theory.md §5.4); default exact.
    pub kinematics: Kinematics,
    /// Profile drag on the whole relative wind, radial component included
    /// (docs/theory.md §13); false gives the classic chordwise-only element.
    pub yawed_flow: bool,
    /// Gravitational acceleration, m/s² (standard gravity; 0 for vacuum tests).
    pub gravity_m_s2: f64,
}

impl Default for ModelOptions {
    fn default() -> Self {
        ModelOptions {
            flap_equation: FlapEquation::Full,
            rotor_speed_equation: RotorSpeedEquation::Full,
            inflow: InflowModel::PittPetersHarmonic,
            kinematics: Kinematics::Exact,
            yawed_flow: true,
            gravity_m_s2: crate::model::units::G0_M_S2,
        }
    }
}

/// Everything fixed during a run: rotor, aerodynamics, air, options, stations.
#[derive(Clone, Debug)]
pub struct RotorModel {
    /// Rotor geometry and mass properties.
    pub rotor: Rotor,
    /// Section aerodynamics (360° section data or the linear test model).
    pub aero: AeroModel,
    /// Air density and kinematic viscosity.
    pub atmosphere: Atmosphere,
    /// Which equations and models are used.
    pub options: ModelOptions,
    /// Radial quadrature stations of the blade-element integrals (docs/theory.md §8.2).
    pub stations: Stations,
}

impl RotorModel {
    /// Default number of Gauss points on $[x_c, B]$ (lift and drag); the
    /// default quadrature is 22 points there and 2 on $[B, 1]$: 24
    /// stations, three whole chunks of the vectorised loop, chosen by the
    /// accuracy criterion of docs/theory.md §8.7.
    pub const DEFAULT_LIFT_POINTS: usize = 22;
    /// Default number of Gauss points on $[B, 1]$ (drag only, outboard of
    /// the tip-loss station): the drag there is smooth, and 2 points give
    /// the same results as 12 to the digits of §8.7's table.
    pub const DEFAULT_TIP_POINTS: usize = 2;

    /// A model with the default quadrature ([`Self::DEFAULT_LIFT_POINTS`],
    /// [`Self::DEFAULT_TIP_POINTS`]).
    pub fn new(
        rotor: Rotor,
        aero: AeroModel,
        atmosphere: Atmosphere,
        options: ModelOptions,
    ) -> Self {
        let stations = Stations::new(&rotor, Self::DEFAULT_LIFT_POINTS, Self::DEFAULT_TIP_POINTS);
        RotorModel {
            rotor,
            aero,
            atmosphere,
            options,
            stations,
        }
    }

    /// Replace the radial quadrature.
    pub fn with_quadrature(mut self, n_lift: usize, n_tip: usize) -> Self {
        self.stations = Stations::new(&self.rotor, n_lift, n_tip);
        self
    }

    /// Number of blades $b$.
    pub fn blades(&self) -> usize {
        self.rotor.blades
    }

    /// Where each state lives in the state vector.
    pub fn layout(&self) -> StateLayout {
        StateLayout {
            blades: self.rotor.blades,
            flap: match &self.rotor.hub {
                Hub::Articulated => FlapStates::PerBlade,
                Hub::Teetering(t) => FlapStates::Teeter {
                    precone_rad: t.precone_rad,
                },
            },
            harmonic_inflow_states: self.options.inflow.harmonic_states(),
        }
    }

    /// Length of the state vector, 3 + 2b (a teetering hub: 3 + 2) (+ 2
    /// with harmonic inflow).
    pub fn state_len(&self) -> usize {
        self.layout().len()
    }
}
