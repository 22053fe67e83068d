//! The loads the blades put on the hub through their flapping hinges
//! (docs/theory.md §5.7): forces and moments, in shaft axes.
//!
//! Each blade is a rigid body hinged to the hub at $e\\,\hat e_r$. With its
//! air loads, the body force $\mathbf f = -gZ_I - \dot VX_I$ (gravity and
//! the pivot's acceleration) and its own inertia (d'Alembert) it is in
//! equilibrium with the hinge, so the force the blade puts on the hub is
//! $$\mathbf F_n = \mathbf F_{A,n} + M_b\mathbf f - M_b\big(l\\,\ddot{\mathbf z}_S + e\\,\ddot{\mathbf e}_r\big) - S_\beta\\,\ddot{\hat{\mathbf b}}$$
//! (second derivatives in the pivot's non-rotating frame, so they carry
//! the shaft's pitch rate and acceleration), and the moment it puts on the
//! hub about the hub centre is
//! $$\mathbf M_n = e\\,\hat e_r\times\mathbf F_n + M_{stop}\\,\hat e_\psi + C_n\\,\hat n .$$
//! The hinge is free about its axis $\hat a = -\hat e_\psi$: about that
//! axis it passes only the flap-stop contact moment (the stop pushes the
//! blade with $M_{stop}\hat a$, the blade pushes back on the hub). About
//! the blade's own span $\hat b$ nothing acts (point masses on the span, no
//! section pitching moment). About the blade normal $\hat n$ the hinge
//! carries the lag couple $C_n$ (there is no lag hinge): the air's lag
//! moment $L_n$ plus the body force's, less the blade's in-plane inertia.
//!
//! These are output quantities: [`RotorSystem::evaluate`] computes them
//! with the other loads of a recorded instant; the right-hand side of the
//! equations of motion does not.

use super::{Inputs, RotorSystem, StateLayout};
use crate::aero::{BladeAttitude, BladeLoads};
use crate::model::rotor::Hub;
use std::ops::{Add, Mul, Sub};

/// What one blade puts on the hub through its flapping hinge
/// (docs/theory.md §5.7), in shaft axes $(x_S, y_S, z_S)$ of the direction
/// of rotation (for a clockwise rotor the $y_S$ components are those of the
/// mirrored rotor; see [`HubLoads`] for the body-axis signs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HingeLoads {
    /// Force on the hub at the hinge, $(x_S, y_S, z_S)$ components, N.
    pub force_n: [f64; 3],
    /// Moment on the hub about the hub centre, $(x_S, y_S, z_S)$
    /// components, N·m.
    pub moment_nm: [f64; 3],
    /// Flap-stop contact moment on the blade about its hinge, N·m (positive
    /// up, 0 off the stops); the hub receives its opposite about the hinge
    /// axis.
    pub stop_moment_nm: f64,
    /// Lag couple the hinge carries about the blade normal $\hat n$, N·m
    /// (positive in the direction of rotation): the air's lag moment
    /// ([`BladeLoads::lag_moment_nm`]) and the body force's, less the
    /// blade's in-plane inertia.
    pub lag_couple_nm: f64,
}

/// What all the blades together put on the hub (docs/theory.md §5.7):
/// force components in shaft axes and moments about the hub centre. The
/// hub's own weight and inertia are not included. Lateral components (the
/// side force and the rolling moment) are those of the direction of
/// rotation: for a clockwise rotor multiply by
/// [`Rotation::lateral_sign`](crate::model::rotor::Rotation::lateral_sign)
/// for body axes, as `history.csv` does.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HubLoads {
    /// Force along $+z_S$ (up the shaft), N.
    pub thrust_n: f64,
    /// Force along $x_S$ (downwind, in the hub plane), N.
    pub h_force_n: f64,
    /// Force along $y_S$ (starboard for a counter-clockwise rotor), N.
    pub side_force_n: f64,
    /// Rolling moment about the forward axis $-x_S$, positive rolling the
    /// starboard side (the advancing side of a counter-clockwise rotor)
    /// down, N·m: $-\mathbf M\cdot x_S$.
    pub roll_moment_nm: f64,
    /// Pitching moment about $y_S$, positive nose up (the sense of the
    /// shaft's pitch rate q), N·m: $\mathbf M\cdot y_S$.
    pub pitch_moment_nm: f64,
    /// Moment about $+z_S$, in the direction of rotation, N·m: by the
    /// rotor-speed equation (R-full) it is $I_{hub}\dot\Omega - Q_{ext}$,
    /// not the aerodynamic torque.
    pub yaw_moment_nm: f64,
}

impl HubLoads {
    /// The sum of the blades' hinge loads.
    pub fn of(hinges: &[HingeLoads]) -> HubLoads {
        let (mut f, mut m) = ([0.0; 3], [0.0; 3]);
        for h in hinges {
            for k in 0..3 {
                f[k] += h.force_n[k];
                m[k] += h.moment_nm[k];
            }
        }
        HubLoads {
            thrust_n: f[2],
            h_force_n: f[0],
            side_force_n: f[1],
            roll_moment_nm: -m[0],
            pitch_moment_nm: m[1],
            yaw_moment_nm: m[2],
        }
    }
}

/// A vector in shaft-axis components.
#[derive(Clone, Copy, Debug)]
pub(super) struct V3(pub f64, pub f64, pub f64);

impl V3 {
    pub(super) fn cross(self, o: V3) -> V3 {
        V3(
            self.1 * o.2 - self.2 * o.1,
            self.2 * o.0 - self.0 * o.2,
            self.0 * o.1 - self.1 * o.0,
        )
    }

    pub(super) fn dot(self, o: V3) -> f64 {
        self.0 * o.0 + self.1 * o.1 + self.2 * o.2
    }
}

impl Add for V3 {
    type Output = V3;
    fn add(self, o: V3) -> V3 {
        V3(self.0 + o.0, self.1 + o.1, self.2 + o.2)
    }
}

impl Sub for V3 {
    type Output = V3;
    fn sub(self, o: V3) -> V3 {
        V3(self.0 - o.0, self.1 - o.1, self.2 - o.2)
    }
}

impl Mul<f64> for V3 {
    type Output = V3;
    fn mul(self, k: f64) -> V3 {
        V3(self.0 * k, self.1 * k, self.2 * k)
    }
}

/// One blade's flap state and rates at an instant.
pub(super) struct BladeMotion {
    /// Azimuth ψ_n, flap angle β and flap rate β̇, with their sines and cosines.
    pub attitude: BladeAttitude,
    /// Flap acceleration β̈ from the flap equation, rad/s².
    pub beta_ddot_rad_s2: f64,
}

impl RotorSystem<'_> {
    /// Every blade's hinge loads at state `x` with inputs `u`, from the
    /// blades' air loads `blades` (docs/theory.md §5.7): the flap
    /// accelerations from the chosen flap equation and the rotor
    /// acceleration from the chosen rotor-speed equation (0 when Ω is
    /// held), as the equations of motion have them.
    pub(super) fn hinge_loads(
        &self,
        u: &Inputs,
        x: &[f64],
        blades: &[BladeLoads],
        aero_torque_nm: f64,
    ) -> Vec<HingeLoads> {
        if let Hub::Teetering(t) = &self.model.rotor.hub {
            return self.pair_hinge_loads(u, x, t, blades, aero_torque_nm);
        }
        let b = self.model.rotor.blades;
        let omega = x[StateLayout::OMEGA];
        let omega_dot = self.rotor_acceleration(u, x, aero_torque_nm);
        let psi = x[StateLayout::PSI].sin_cos();
        (0..b)
            .map(|n| {
                let attitude = self.articulated_attitude(psi, x, n);
                let loads = &blades[n];
                let motion = BladeMotion {
                    beta_ddot_rad_s2: self.flap_acceleration(
                        u,
                        omega,
                        &attitude,
                        loads.flap_moment_nm,
                    ),
                    attitude,
                };
                self.hinge_load(u, omega, omega_dot, &motion, loads)
            })
            .collect()
    }

    /// One blade's hinge loads (docs/theory.md §5.7).
    fn hinge_load(
        &self,
        u: &Inputs,
        omega: f64,
        omega_dot: f64,
        m: &BladeMotion,
        loads: &BladeLoads,
    ) -> HingeLoads {
        let r = &self.model.rotor;
        let (e, l) = (r.hinge_offset_m, r.pivot_distance_m);
        let (mass, s, ih) = (r.blade_mass_kg, self.s_beta_kg_m, r.flap_inertia_kg_m2);
        let (q, qd) = (u.shaft_rate_rad_s, u.shaft_accel_rad_s2);
        let a = &m.attitude;
        let (sp, cp) = (a.sin_psi, a.cos_psi);
        let (sb, cb) = (a.sin_beta, a.cos_beta);
        let (bd, bdd) = (a.beta_dot_rad_s, m.beta_ddot_rad_s2);

        // The blade's axes in shaft components (§2).
        let z = V3(0.0, 0.0, 1.0);
        let er = V3(cp, sp, 0.0);
        let ep = V3(-sp, cp, 0.0);
        let span = er * cb + z * sb;
        let normal = er * (-sb) + z * cb;

        // Second derivative in the pivot's non-rotating frame of a vector
        // with shaft components a, a', a'' (the shaft frame turns at q y_S):
        // ä = a'' + 2ω×a' + ω̇×a + ω×(ω×a).
        let w = V3(0.0, q, 0.0);
        let wd = V3(0.0, qd, 0.0);
        let inertial =
            |a: V3, a1: V3, a2: V3| a2 + w.cross(a1) * 2.0 + wd.cross(a) + w.cross(w.cross(a));
        let zero = V3(0.0, 0.0, 0.0);
        let z_dd = inertial(z, zero, zero);
        let er_dd = inertial(er, ep * omega, ep * omega_dot - er * (omega * omega));
        let span_d = normal * bd + ep * (omega * cb);
        let span_dd = normal * bdd - span * (bd * bd)
            + ep * (omega_dot * cb - 2.0 * omega * bd * sb)
            - er * (omega * omega * cb);
        let span_ddot = inertial(span, span_d, span_dd);

        // Body force per unit mass, −gZ_I − V̇X_I, in shaft components.
        let g = self.model.options.gravity_m_s2;
        let (sa, ca) = (u.sin_shaft_angle, u.cos_shaft_angle);
        let vd = u.airspeed_rate_m_s2;
        let f = V3(g * sa + vd * ca, 0.0, -g * ca + vd * sa);

        let air = V3(loads.h_force_n, loads.side_force_n, loads.thrust_n);
        // ∫m r̈ dϱ = M_b(l z̈ + e ë_r) + S_β b̈, with r = l z + e ê_r + ϱ b̂.
        let root_accel = z_dd * l + er_dd * e;
        let force = air + f * mass - root_accel * mass - span_ddot * s;

        let stop = r
            .flap_stops
            .map_or(0.0, |st| st.moment_nm(a.beta_rad, a.beta_dot_rad_s));
        // n̂·∫ϱ b̂×(F + m f − m a) dϱ, with n̂·(b̂×v) = v·ê_ψ.
        let lag = loads.lag_moment_nm + s * f.dot(ep) - (root_accel * s + span_ddot * ih).dot(ep);
        let moment = er.cross(force) * e + ep * stop + normal * lag;
        HingeLoads {
            force_n: [force.0, force.1, force.2],
            moment_nm: [moment.0, moment.1, moment.2],
            stop_moment_nm: stop,
            lag_couple_nm: lag,
        }
    }
}
