//! Blade-element aerodynamics (docs/theory.md §5).
//!
//! At a station a distance $\varrho$ from the hinge of a blade at azimuth ψ with
//! flap angle β, the air velocities tangential (meeting the leading edge) and
//! perpendicular (up through the blade) are
//! $$U_T = \Omega(e+\varrho\cos\beta) + V\cos\alpha_s\sin\psi - q\sin\psi\\,(l+\varrho\sin\beta)$$
//! $$U_P = (V\sin\alpha_s - v_i)\cos\beta - V\cos\alpha_s\sin\beta\cos\psi - \varrho\dot\beta
//!        + q\cos\psi\\,(\varrho + e\cos\beta + l\sin\beta)$$
//! Both are affine in $\varrho$, which the loop exploits. The inflow angle is
//! $\phi = \operatorname{atan2}(U_P, U_T)$, the angle of attack $\alpha = \theta + \phi$,
//! lift $L\' = \tfrac12\rho U^2 c\\,c_l$ (only for $x\le B$, tip loss) and drag
//! $D\' = \tfrac12\rho U^2 c\\,c_d$ (to the tip). Resolved per unit span:
//! $F_P = L\'\cos\phi + D\'\sin\phi$ (normal to the blade, up) and
//! $F_T = L\'\sin\phi - D\'\cos\phi$ (in the direction of rotation).
//!
//! Reverse flow ($U_T<0$) and a rotor turning backwards need no special case:
//! atan2 and the 360° section data cover them. Where the chordwise wind
//! vanishes ($U = 0$) the section carries no load (a set of measure zero).
//!
//! **Yawed (radial) flow** (docs/theory.md §13, on by default): the air also
//! moves along the span at
//! $$U_R = V\cos\alpha_s\cos\beta\cos\psi + (V\sin\alpha_s - v_i)\sin\beta
//!        - q\cos\psi\\,(l\cos\beta - e\sin\beta)$$
//! (outward positive). Lift and the angle of attack follow the chordwise
//! components (independence principle); the profile drag acts along the whole
//! relative velocity $U_{tot} = \sqrt{U^2 + U_R^2}$ with magnitude
//! $\tfrac12\rho U_{tot}^2 c\\,c_d$, so its chordwise parts scale by
//! $U_{tot}/U$ and a radial force $F_R = \tfrac12\rho c\\,c_d U_{tot} U_R$ appears.
//! $F_R$ acts along the blade axis: no flap moment and no shaft torque, but it
//! adds to the thrust, H- and side forces. Off, $U_R$ is ignored (the classic
//! blade element).
//!
//! **Non-uniform inflow** (§14): the induced velocity may vary over the disk
//! as $v_i(r,\psi) = v_0 + (r/R)(v_s\sin\psi + v_c\cos\psi)$ with
//! $r = e + \varrho\cos\beta$, which keeps $U_P$ and $U_R$ affine in $\varrho$.
//!
//! Blade integrals ($d\varrho = R\\,dx$): flap moment $M_A = \int\varrho F_P\\,d\varrho$,
//! torque $Q_n = \int(e+\varrho\cos\beta)F_T\\,d\varrho$, and the blade's share of
//! thrust $\int F_P\cos\beta$, H-force $-\int(F_T\sin\psi + F_P\sin\beta\cos\psi)$,
//! side force $\int(F_T\cos\psi - F_P\sin\beta\sin\psi)$, profile power
//! $\int D\'U$ and lag moment $\int\varrho F_T\\,d\varrho$ (about the blade
//! normal at the hinge, for the hub loads of §5.7).
//!
//! The classic **linear test mode** replaces the section by
//! $F_P = \tfrac12\rho ac|U_T|(\theta U_T + U_P)$,
//! $F_T = \tfrac12\rho ac(\theta U_P|U_T| + U_P^2\\,\mathrm{sgn}\\,U_T) - \tfrac12\rho c c_{d0}U_T|U_T|$
//! (lift parts to $B$ only); without the reverse-flow fix $|U_T|\to U_T$.
//! With yawed flow (and the fix) the drag's $|U_T|$ becomes
//! $\sqrt{U_T^2+U_R^2}$ and the radial force $\tfrac12\rho cc_{d0}U_R\sqrt{U_T^2+U_R^2}$
//! is added; without the fix the mode stays the classic closed-form element
//! (signed $U_T$, no radial flow), whatever the yawed-flow option.

use crate::airfoil::{ChunkAngles, Section};
use crate::model::rotor::Rotor;
use crate::numerics::fastmath;
use crate::numerics::quadrature::gauss_legendre_on;

/// How the section forces are obtained.
#[derive(Clone, Debug)]
pub enum AeroModel {
    /// Nonlinear blade element with 360° section data (the default).
    Section(Section),
    /// Classic linear aerodynamics for closed-form oracle tests (§5).
    Linear {
        /// Section lift-curve slope $a$, 1/rad.
        lift_slope_per_rad: f64,
        /// Profile drag coefficient $c_{d0}$ (constant, acts to the tip), –.
        cd0: f64,
        /// Use |U_T| (Bailey / Gessow–Crim reverse-flow treatment).
        reverse_flow_fix: bool,
    },
}

/// Blade kinematics: exact, or the small-angle switch of §5
/// ($\cos\beta\to1$, $\sin\beta\to\beta$, $U^2\to U_T^2$) for tight oracle tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kinematics {
    /// Exact trigonometry of β and the full chordwise speed $U^2 = U_T^2 + U_P^2$.
    Exact,
    /// Small flap angles: $\cos\beta\to1$, $\sin\beta\to\beta$, $U^2\to U_T^2$.
    SmallAngle,
}

crate::names::impl_named!(Kinematics {
    Exact => "exact",
    SmallAngle => "small-angle",
});

/// Stations are processed in chunks of this many (padded with zero weights).
pub(crate) const CHUNK: usize = 8;

/// Radial stations of the blade-element integration: Gauss–Legendre on
/// $[x_c, B]$ (lift and drag) and on $[B, 1]$ (drag only), docs/theory.md §8.
/// They are stored in whole chunks for the vectorised loop (the last one
/// padded with weightless stations), so they are the crate's own;
/// [`Stations::radii_m`] gives the real stations.
#[derive(Clone, Debug)]
pub struct Stations {
    /// The stations, [`CHUNK`] at a time.
    pub(crate) chunks: Vec<StationChunk>,
}

/// [`CHUNK`] stations, one fixed-size array per quantity: the loops over a
/// chunk need no bounds checks and vectorise.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StationChunk {
    /// Distance from the hinge $\varrho = R(x-\xi)$, m.
    pub(crate) rho_m: [f64; CHUNK],
    /// Quadrature weight in $d\varrho$, m (0 for padding).
    pub(crate) weight_m: [f64; CHUNK],
    /// 1 where lift acts ($x \le B$), 0 outboard of the tip-loss station.
    pub(crate) lift_factor: [f64; CHUNK],
    /// Built-in twist at the station $\theta_{tw}x$, rad.
    pub(crate) twist_rad: [f64; CHUNK],
    /// Sine of the twist, $\sin(\theta_{tw}x)$ (so the pitch's sine and
    /// cosine need no trig call in the loop).
    pub(crate) twist_sin: [f64; CHUNK],
    /// Cosine of the twist, $\cos(\theta_{tw}x)$.
    pub(crate) twist_cos: [f64; CHUNK],
}

impl Stations {
    /// The stations' distances from the hinge ϱ, m, with their quadrature
    /// weights in dϱ, m (the padding left out).
    pub fn radii_m(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.chunks
            .iter()
            .flat_map(|c| c.rho_m.iter().zip(&c.weight_m))
            .filter(|(_, w)| **w != 0.0)
            .map(|(r, w)| (*r, *w))
    }

    /// Build the stations for a rotor with `n_lift` points on $[x_c, B]$ and
    /// `n_tip` on $[B, 1]$.
    pub fn new(rotor: &Rotor, n_lift: usize, n_tip: usize) -> Stations {
        let r = rotor.radius_m;
        let xc = rotor.root_cutout_m / r;
        let xi = rotor.hinge_offset_m / r;
        let b = rotor.tip_loss;
        // (x, weight in x, lift factor) of every real station.
        let mut points: Vec<(f64, f64, f64)> = Vec::new();
        let mut push = |n: usize, a: f64, bb: f64, lift: f64| {
            if n == 0 || bb <= a {
                return;
            }
            let (x, w) = gauss_legendre_on(n, a, bb);
            points.extend(x.into_iter().zip(w).map(|(x, w)| (x, w, lift)));
        };
        push(n_lift, xc, b, 1.0);
        push(n_tip, b, 1.0, 0.0);
        let chunks = points
            .chunks(CHUNK)
            .map(|part| {
                // Padding: weightless stations at the last real one.
                let last = part.last().map_or(0.0, |p| r * (p.0 - xi));
                let mut c = StationChunk {
                    rho_m: [last; CHUNK],
                    weight_m: [0.0; CHUNK],
                    lift_factor: [0.0; CHUNK],
                    twist_rad: [0.0; CHUNK],
                    twist_sin: [0.0; CHUNK],
                    twist_cos: [1.0; CHUNK],
                };
                for (j, &(x, w, lift)) in part.iter().enumerate() {
                    let tw = rotor.twist_rad * x;
                    c.rho_m[j] = r * (x - xi);
                    c.weight_m[j] = r * w;
                    c.lift_factor[j] = lift;
                    c.twist_rad[j] = tw;
                    c.twist_sin[j] = tw.sin();
                    c.twist_cos[j] = tw.cos();
                }
                c
            })
            .collect();
        Stations { chunks }
    }

    /// Number of stations, padding included (a multiple of the loop's chunk of 8).
    pub fn len(&self) -> usize {
        self.chunks.len() * CHUNK
    }

    /// Whether there are no stations at all.
    pub fn is_empty(&self) -> bool {
        self.chunks.is_empty()
    }
}

/// The flow a blade sees, apart from its own flap state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeFlow {
    /// Rotor speed Ω, rad/s.
    pub omega_rad_s: f64,
    /// In-plane free stream $V\cos\alpha_s$, m/s.
    pub in_plane_m_s: f64,
    /// Net axial upflow $V\sin\alpha_s - v_0$ with the uniform induced
    /// velocity $v_0$, m/s.
    pub upflow_m_s: f64,
    /// First-harmonic induced velocity at the tip, sine part $v_s$ (positive
    /// down, largest at ψ = 90°), m/s; 0 for uniform inflow.
    pub induced_sin_m_s: f64,
    /// First-harmonic induced velocity at the tip, cosine part $v_c$ (positive
    /// down, largest at ψ = 0°, downwind), m/s; 0 for uniform inflow.
    pub induced_cos_m_s: f64,
    /// Shaft pitch rate q, rad/s.
    pub shaft_rate_rad_s: f64,
    /// Collective θ0, rad.
    pub collective_rad: f64,
    /// Air density, kg/m³.
    pub density_kg_m3: f64,
    /// Kinematic viscosity, m²/s.
    pub kinematic_viscosity_m2_s: f64,
}

/// Loads on one blade, integrated along the span.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BladeLoads {
    /// Aerodynamic flap moment about the hinge $M_A$, N·m (positive up).
    pub flap_moment_nm: f64,
    /// Aerodynamic torque about the shaft $Q_n$, N·m (positive accelerating).
    pub torque_nm: f64,
    /// Force along $+z_S$, N.
    pub thrust_n: f64,
    /// In-plane force downwind ($x_S$), N.
    pub h_force_n: f64,
    /// In-plane force to starboard ($y_S$), N (for a clockwise rotor, times
    /// [`Rotation::lateral_sign`](crate::model::rotor::Rotation::lateral_sign)).
    pub side_force_n: f64,
    /// Profile power $\int D\'U_{tot}\\,d\varrho$, W.
    pub profile_power_w: f64,
    /// First moment of the thrust about the shaft $\int r\\,dF_z$ with
    /// $r = e + \varrho\cos\beta$, N·m (the forcing of harmonic inflow).
    pub thrust_moment_nm: f64,
    /// Aerodynamic lag moment about the blade normal $\hat n$ at the hinge,
    /// $L_n = \int\varrho F_T\\,d\varrho$, N·m (positive in the direction of
    /// rotation). The blade has no lag hinge, so the hub carries it
    /// (docs/theory.md §5.7); with the flap moment it is the whole moment of
    /// the blade's air loads about its hinge, $M_A\hat a + L_n\hat n$.
    pub lag_moment_nm: f64,
}

impl BladeLoads {
    /// Add another blade's loads to these, component by component.
    pub fn add(&mut self, o: &BladeLoads) {
        self.flap_moment_nm += o.flap_moment_nm;
        self.torque_nm += o.torque_nm;
        self.thrust_n += o.thrust_n;
        self.h_force_n += o.h_force_n;
        self.side_force_n += o.side_force_n;
        self.profile_power_w += o.profile_power_w;
        self.thrust_moment_nm += o.thrust_moment_nm;
        self.lag_moment_nm += o.lag_moment_nm;
    }
}

/// Where a blade's root (its flapping hinge) is and how it moves in the
/// shaft frame: fixed at $e\,e_r + l\,z_S$ for an articulated blade, moving
/// with the teeter angle for a teetering pair (docs/theory.md §17.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeRoot {
    /// Radial offset of the root from the shaft axis along $e_r$, m ($e$).
    pub offset_m: f64,
    /// Height of the root above the pivot along $z_S$, m ($l$).
    pub height_m: f64,
    /// The root's velocity relative to the shaft frame (apart from
    /// $\Omega\,e\,e_\psi$) along the blade normal $\hat n$, m/s.
    pub normal_velocity_m_s: f64,
    /// The same velocity along the span $\hat b$, m/s.
    pub span_velocity_m_s: f64,
}

impl BladeRoot {
    /// The fixed hinge of an articulated blade: $e$, $l$, at rest.
    #[inline]
    pub fn hinge(rotor: &Rotor) -> BladeRoot {
        BladeRoot {
            offset_m: rotor.hinge_offset_m,
            height_m: rotor.pivot_distance_m,
            normal_velocity_m_s: 0.0,
            span_velocity_m_s: 0.0,
        }
    }
}

/// A blade's azimuth and flap state with the sines and cosines of ψ_n and
/// β_n (docs/theory.md §3, §5): formed once per blade per evaluation and
/// shared by the air loads, the flap equation and the rotor-speed equation,
/// so that no trigonometric call is repeated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeAttitude {
    /// $\sin\psi_n$.
    pub sin_psi: f64,
    /// $\cos\psi_n$.
    pub cos_psi: f64,
    /// Flap angle $\beta_n$, rad.
    pub beta_rad: f64,
    /// $\sin\beta_n$.
    pub sin_beta: f64,
    /// $\cos\beta_n$.
    pub cos_beta: f64,
    /// Flap rate $\dot\beta_n$, rad/s.
    pub beta_dot_rad_s: f64,
}

impl BladeAttitude {
    /// The attitude of a blade whose azimuth's sine and cosine are known.
    #[inline]
    pub fn new(sin_psi: f64, cos_psi: f64, beta_rad: f64, beta_dot_rad_s: f64) -> Self {
        let (sin_beta, cos_beta) = beta_rad.sin_cos();
        BladeAttitude {
            sin_psi,
            cos_psi,
            beta_rad,
            sin_beta,
            cos_beta,
            beta_dot_rad_s,
        }
    }

    /// The attitude of a blade at azimuth `psi_rad`.
    #[inline]
    pub fn at(psi_rad: f64, beta_rad: f64, beta_dot_rad_s: f64) -> Self {
        let (sin_psi, cos_psi) = psi_rad.sin_cos();
        BladeAttitude::new(sin_psi, cos_psi, beta_rad, beta_dot_rad_s)
    }
}

/// Integrate the section loads of one blade on its flapping hinge
/// (docs/theory.md §5).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn blade_loads(
    rotor: &Rotor,
    stations: &Stations,
    aero: &AeroModel,
    kinematics: Kinematics,
    yawed_flow: bool,
    flow: &BladeFlow,
    psi_rad: f64,
    beta_rad: f64,
    beta_dot_rad_s: f64,
) -> BladeLoads {
    blade_loads_at(
        rotor,
        stations,
        aero,
        kinematics,
        yawed_flow,
        flow,
        &BladeRoot::hinge(rotor),
        psi_rad,
        beta_rad,
        beta_dot_rad_s,
    )
}

/// Integrate the section loads of one blade whose root is at `root`
/// (docs/theory.md §5, §17.4): the moments are about the root, the torque
/// about the shaft with the arm $e + \varrho\cos\beta$ of the root's offset.
/// With [`BladeRoot::hinge`] this is [`blade_loads`].
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn blade_loads_at(
    rotor: &Rotor,
    stations: &Stations,
    aero: &AeroModel,
    kinematics: Kinematics,
    yawed_flow: bool,
    flow: &BladeFlow,
    root: &BladeRoot,
    psi_rad: f64,
    beta_rad: f64,
    beta_dot_rad_s: f64,
) -> BladeLoads {
    blade_loads_of(
        rotor,
        stations,
        aero,
        kinematics,
        yawed_flow,
        flow,
        root,
        &BladeAttitude::at(psi_rad, beta_rad, beta_dot_rad_s),
    )
}

/// [`blade_loads_at`] for a blade whose attitude (with its sines and
/// cosines) is known: the form the equations of motion call.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn blade_loads_of(
    rotor: &Rotor,
    stations: &Stations,
    aero: &AeroModel,
    kinematics: Kinematics,
    yawed_flow: bool,
    flow: &BladeFlow,
    root: &BladeRoot,
    attitude: &BladeAttitude,
) -> BladeLoads {
    let (sin_b, cos_b) = match kinematics {
        Kinematics::Exact => (attitude.sin_beta, attitude.cos_beta),
        Kinematics::SmallAngle => (attitude.beta_rad, 1.0),
    };
    let (sin_p, cos_p) = (attitude.sin_psi, attitude.cos_psi);
    let beta_dot_rad_s = attitude.beta_dot_rad_s;
    let e = root.offset_m;
    let l = root.height_m;
    let q = flow.shaft_rate_rad_s;
    let om = flow.omega_rad_s;

    // Induced velocity at radius r = e + ϱcosβ: v_0 + g·r (§14).
    let g = (flow.induced_sin_m_s * sin_p + flow.induced_cos_m_s * cos_p) / rotor.radius_m;
    let upflow_hinge = flow.upflow_m_s - g * e;

    // U_T = ut0 + ϱ·ut1, U_P = up0 + ϱ·up1, U_R = ur0 + ϱ·ur1 (affine in ϱ).
    let ut0 = om * e + flow.in_plane_m_s * sin_p - q * sin_p * l;
    let ut1 = om * cos_b - q * sin_p * sin_b;
    // The root's own motion (a teetering pair) moves the air past the
    // blade the other way; exactly nothing for a fixed hinge (x − 0 = x).
    let up0 = upflow_hinge * cos_b - flow.in_plane_m_s * sin_b * cos_p
        + q * cos_p * (e * cos_b + l * sin_b)
        - root.normal_velocity_m_s;
    let up1 = -g * cos_b * cos_b - beta_dot_rad_s + q * cos_p;
    let (ur0, ur1) = if yawed_flow {
        (
            flow.in_plane_m_s * cos_b * cos_p + upflow_hinge * sin_b
                - q * cos_p * (l * cos_b - e * sin_b)
                - root.span_velocity_m_s,
            -g * cos_b * sin_b,
        )
    } else {
        (0.0, 0.0)
    };

    let half_rho_c = 0.5 * flow.density_kg_m3 * rotor.chord_m;
    let v = SpanVelocities {
        ut0,
        ut1,
        up0,
        up1,
        ur0,
        ur1,
    };
    let acc = match aero {
        AeroModel::Section(section) => {
            let run = SectionRun {
                section,
                half_rho_c,
                re_per_u: rotor.chord_m / flow.kinematic_viscosity_m2_s,
                collective_rad: flow.collective_rad,
            };
            // The kinematics switch and the radial flow are fixed for a run:
            // one loop for each, with no branch on them inside.
            match (kinematics, yawed_flow) {
                (Kinematics::Exact, true) => run.sums::<false, true>(stations, &v),
                (Kinematics::Exact, false) => run.sums::<false, false>(stations, &v),
                (Kinematics::SmallAngle, true) => run.sums::<true, true>(stations, &v),
                (Kinematics::SmallAngle, false) => run.sums::<true, false>(stations, &v),
            }
        }
        AeroModel::Linear {
            lift_slope_per_rad,
            cd0,
            reverse_flow_fix,
        } => {
            let half_rho_ac = half_rho_c * lift_slope_per_rad;
            let mut acc = SpanSums::default();
            for c in &stations.chunks {
                for j in 0..CHUNK {
                    let rho = c.rho_m[j];
                    let ut = ut0 + rho * ut1;
                    let up = up0 + rho * up1;
                    let ur = ur0 + rho * ur1;
                    let theta = flow.collective_rad + c.twist_rad[j];
                    let lift = half_rho_ac * c.lift_factor[j];
                    let (abs_ut, sgn_ut) = if *reverse_flow_fix {
                        (ut.abs(), if ut < 0.0 { -1.0 } else { 1.0 })
                    } else {
                        (ut, 1.0)
                    };
                    // Drag on |U_T|, or with yawed flow on the resultant
                    // sqrt(U_T² + U_R²). Without the reverse-flow fix the mode is
                    // the classic closed-form element (signed U_T, no radial
                    // flow): yawed flow needs the fix's |U|.
                    let drag_speed = if yawed_flow && *reverse_flow_fix {
                        (ut * ut + ur * ur).sqrt()
                    } else {
                        abs_ut
                    };
                    let ur = if yawed_flow && *reverse_flow_fix {
                        ur
                    } else {
                        0.0
                    };
                    let fp = lift * abs_ut * (theta * ut + up);
                    let ft = lift * (theta * up * abs_ut + up * up * sgn_ut)
                        - half_rho_c * cd0 * ut * drag_speed;
                    let fr = half_rho_c * cd0 * ur * drag_speed;
                    let drag_power = half_rho_c * cd0 * (ut * ut + ur * ur) * drag_speed;
                    acc.add(j, c.weight_m[j], rho, fp, ft, fr, drag_power);
                }
            }
            acc
        }
    }
    .total();

    // Moment arms: ϱ about the hinge; e + ϱcosβ about the shaft. The radial
    // force F_R acts along e_r = (cosβcosψ, cosβsinψ, sinβ): no flap moment,
    // no torque.
    let thrust = acc.fp * cos_b + acc.fr * sin_b;
    let thrust_rho = acc.fp_rho * cos_b + acc.fr_rho * sin_b;
    BladeLoads {
        flap_moment_nm: acc.fp_rho,
        torque_nm: e * acc.ft + cos_b * acc.ft_rho,
        thrust_n: thrust,
        h_force_n: -(acc.ft * sin_p + acc.fp * sin_b * cos_p) + acc.fr * cos_b * cos_p,
        side_force_n: acc.ft * cos_p - acc.fp * sin_b * sin_p + acc.fr * cos_b * sin_p,
        profile_power_w: acc.drag_power,
        thrust_moment_nm: e * thrust + cos_b * thrust_rho,
        lag_moment_nm: acc.ft_rho,
    }
}

/// The air velocities along a blade, affine in ϱ: $U_T = u_{t0} + \varrho u_{t1}$,
/// $U_P = u_{p0} + \varrho u_{p1}$, $U_R = u_{r0} + \varrho u_{r1}$ (0 without yawed flow).
#[derive(Clone, Copy)]
struct SpanVelocities {
    ut0: f64,
    ut1: f64,
    up0: f64,
    up1: f64,
    ur0: f64,
    ur1: f64,
}

/// What the section loop of one blade needs besides the stations and the velocities.
struct SectionRun<'a> {
    section: &'a Section,
    /// $\tfrac12\rho c$, kg/m².
    half_rho_c: f64,
    /// $c/\nu$: the Reynolds number per unit chordwise speed, s/m.
    re_per_u: f64,
    /// Collective θ0, rad.
    collective_rad: f64,
}

/// One chunk of stations' chordwise flow.
struct ChunkFlow {
    ut: [f64; CHUNK],
    up: [f64; CHUNK],
    u: [f64; CHUNK],
    /// $1/U$, or 0 where $U = 0$: there the section carries no load, and a
    /// zero $1/U$ zeroes every force of the station without a branch.
    inv_u: [f64; CHUNK],
}

impl SectionRun<'_> {
    /// The span sums of the section loads (docs/theory.md §5), a chunk at a
    /// time in three passes: the kinematics and angles of attack, the
    /// section coefficients, the forces. The first and last have no
    /// branches and vectorise. `SMALL`: the small-angle switch $U^2\to
    /// U_T^2$; `YAWED`: the radial flow of §13.
    // The lane index j runs over several arrays at once.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn sums<const SMALL: bool, const YAWED: bool>(
        &self,
        stations: &Stations,
        v: &SpanVelocities,
    ) -> SpanSums {
        let (sin_th0, cos_th0) = self.collective_rad.sin_cos();
        let mut acc = SpanSums::default();
        for c in &stations.chunks {
            let mut f = ChunkFlow {
                ut: [0.0; CHUNK],
                up: [0.0; CHUNK],
                u: [0.0; CHUNK],
                inv_u: [0.0; CHUNK],
            };
            let mut alpha = ChunkAngles {
                rad: [0.0; CHUNK],
                sin: [0.0; CHUNK],
                cos: [0.0; CHUNK],
            };
            let mut reynolds = [0.0; CHUNK];
            for j in 0..CHUNK {
                let rho = c.rho_m[j];
                let ut = v.ut0 + rho * v.ut1;
                let up = v.up0 + rho * v.up1;
                let u = (ut * ut + up * up).sqrt();
                let inv_u = if u == 0.0 { 0.0 } else { 1.0 / u };
                // α = θ + φ, φ = atan2(U_P, U_T); sin α, cos α by angle
                // addition with sin φ = U_P/U, cos φ = U_T/U.
                let (tw_s, tw_c) = (c.twist_sin[j], c.twist_cos[j]);
                let sin_pitch = sin_th0 * tw_c + cos_th0 * tw_s;
                let cos_pitch = cos_th0 * tw_c - sin_th0 * tw_s;
                let (sin_phi, cos_phi) = (up * inv_u, ut * inv_u);
                alpha.rad[j] =
                    self.collective_rad + c.twist_rad[j] + fastmath::atan2_branchless(up, ut);
                alpha.sin[j] = sin_pitch * cos_phi + cos_pitch * sin_phi;
                alpha.cos[j] = cos_pitch * cos_phi - sin_pitch * sin_phi;
                reynolds[j] = u * self.re_per_u;
                (f.ut[j], f.up[j], f.u[j], f.inv_u[j]) = (ut, up, u, inv_u);
            }
            let (mut cl, mut cd) = ([0.0; CHUNK], [0.0; CHUNK]);
            self.section
                .coefficients_chunk(&alpha, &reynolds, &mut cl, &mut cd);
            for j in 0..CHUNK {
                let (ut, up, u, inv_u) = (f.ut[j], f.up[j], f.u[j], f.inv_u[j]);
                let rho = c.rho_m[j];
                let cl = cl[j] * c.lift_factor[j];
                // ½ρU²c·(cl cosφ + cd sinφ) with cosφ = U_T/U, sinφ = U_P/U;
                // the drag on the whole wind U_tot = yaw·U.
                let q_over_u = self.half_rho_c * if SMALL { ut * ut * inv_u } else { u };
                // The classic element skips the radial terms entirely.
                let (u_tot, cd_yaw, fr) = if YAWED {
                    let ur = v.ur0 + rho * v.ur1;
                    let u_tot = (u * u + ur * ur).sqrt();
                    let cd_yaw = cd[j] * (u_tot * inv_u);
                    (u_tot, cd_yaw, q_over_u * cd_yaw * ur)
                } else {
                    (u, cd[j], 0.0)
                };
                let fp = q_over_u * (cl * ut + cd_yaw * up);
                let ft = q_over_u * (cl * up - cd_yaw * ut);
                let drag_power = q_over_u * cd_yaw * u_tot * u_tot;
                acc.add(j, c.weight_m[j], rho, fp, ft, fr, drag_power);
            }
        }
        acc
    }
}

/// Running span integrals ∫F_P, ∫ϱF_P, ∫F_T, ∫ϱF_T, ∫F_R, ∫ϱF_R, ∫D'U_tot,
/// one partial sum per lane of a chunk (so the loop that forms them
/// vectorises), added up by [`SpanSums::total`].
struct SpanSums {
    fp: [f64; CHUNK],
    fp_rho: [f64; CHUNK],
    ft: [f64; CHUNK],
    ft_rho: [f64; CHUNK],
    fr: [f64; CHUNK],
    fr_rho: [f64; CHUNK],
    drag_power: [f64; CHUNK],
}

impl Default for SpanSums {
    fn default() -> Self {
        SpanSums {
            fp: [0.0; CHUNK],
            fp_rho: [0.0; CHUNK],
            ft: [0.0; CHUNK],
            ft_rho: [0.0; CHUNK],
            fr: [0.0; CHUNK],
            fr_rho: [0.0; CHUNK],
            drag_power: [0.0; CHUNK],
        }
    }
}

/// The span integrals of [`SpanSums`].
struct SpanIntegrals {
    fp: f64,
    fp_rho: f64,
    ft: f64,
    ft_rho: f64,
    fr: f64,
    fr_rho: f64,
    drag_power: f64,
}

impl SpanSums {
    /// Add a station's loads, weighted, to lane `j`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn add(&mut self, j: usize, w: f64, rho: f64, fp: f64, ft: f64, fr: f64, drag_power: f64) {
        let wfp = w * fp;
        let wft = w * ft;
        let wfr = w * fr;
        self.fp[j] += wfp;
        self.fp_rho[j] += wfp * rho;
        self.ft[j] += wft;
        self.ft_rho[j] += wft * rho;
        self.fr[j] += wfr;
        self.fr_rho[j] += wfr * rho;
        self.drag_power[j] += w * drag_power;
    }

    /// The integrals: the lanes added up.
    #[inline]
    fn total(&self) -> SpanIntegrals {
        let sum = |a: &[f64; CHUNK]| a.iter().sum::<f64>();
        SpanIntegrals {
            fp: sum(&self.fp),
            fp_rho: sum(&self.fp_rho),
            ft: sum(&self.ft),
            ft_rho: sum(&self.ft_rho),
            fr: sum(&self.fr),
            fr_rho: sum(&self.fr_rho),
            drag_power: sum(&self.drag_power),
        }
    }
}
