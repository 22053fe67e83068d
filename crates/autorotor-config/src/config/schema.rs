//! The key registry: what each configuration key means (its unit, valid
//! range and default, for error messages, `--help` and docs/config.md) and
//! where its value lives in the raw configuration ([`Field`]: what an
//! override sets, and whether `sweep` can set it to a number). One table, so
//! every message describes a key the same way and adding a key is one row.

use crate::config::raw::{RawConfig, RawDip, RawSchedule, RawShape};
use crate::overrides::{kind_of, store};

/// Description of one key.
#[derive(Clone, Copy, Debug)]
pub struct KeyInfo {
    /// Dotted path (schedule sub-keys are described generically).
    pub path: &'static str,
    /// Its field of the raw configuration.
    pub field: Field,
    /// What it is.
    pub what: &'static str,
    /// Unit ("" for dimensionless, enums, integers and flags).
    pub unit: &'static str,
    /// Valid values, in words.
    pub range: &'static str,
    /// The value when the key is absent, in words.
    pub default: &'static str,
}

/// Where a key's value lives in the raw configuration ([`RawConfig`]), so
/// that an override sets it as if the file gave it
/// ([`crate::overrides::apply`]).
#[derive(Clone, Copy, Debug)]
pub enum Field {
    /// A value of the file, of the given kind: whether the raw configuration
    /// gives it, and how an override stores it.
    Value {
        kind: ValueKind,
        given: fn(&RawConfig) -> bool,
        set: fn(&mut RawConfig, &toml::Value) -> Result<(), String>,
    },
    /// A `[maneuver]` schedule: a number, or a table whose keys are
    /// [`Field::InSchedule`] (`t_s`, `values`, `interpolation`, `dip.…`).
    Schedule(fn(&mut RawConfig) -> &mut Option<RawSchedule>),
    /// A key of a schedule's table (`dip.depth`), and how an override stores it.
    InSchedule {
        kind: ValueKind,
        set: fn(&mut RawShape, &toml::Value) -> Result<(), String>,
    },
    /// A key of each table of an array (`airfoil.files.path`): set with its array.
    InArray,
}

impl Field {
    /// What the key takes (a schedule counts as a number).
    pub const fn kind(&self) -> ValueKind {
        match self {
            Field::Value { kind, .. } | Field::InSchedule { kind, .. } => *kind,
            Field::Schedule(_) => ValueKind::Number,
            Field::InArray => ValueKind::Other,
        }
    }
}

/// `(path, field)` of a raw configuration value: `at!(rotor.radius_m)`.
macro_rules! at {
    ($head:ident $(. $tail:ident)*) => {
        (
            concat!(stringify!($head) $(, ".", stringify!($tail))*),
            Field::Value {
                kind: kind_of(|c: &mut RawConfig| &mut c.$head $(.$tail)*),
                given: |c| c.$head $(.$tail)*.is_some(),
                set: |c, v| store(&mut c.$head $(.$tail)*, v),
            },
        )
    };
}

/// `(path, field)` of a `[maneuver]` schedule: `schedule!(shaft_angle_deg)`.
macro_rules! schedule {
    ($key:ident) => {
        (
            concat!("maneuver.", stringify!($key)),
            Field::Schedule(|c| &mut c.maneuver.$key),
        )
    };
}

/// `(sub-path, field)` of a key of a schedule's table: `in_shape!(t_s)`,
/// `in_shape!(dip.depth)`.
macro_rules! in_shape {
    (dip . $key:ident) => {
        (
            concat!("dip.", stringify!($key)),
            Field::InSchedule {
                kind: kind_of(|d: &mut RawDip| &mut d.$key),
                set: |s, v| store(&mut s.dip.get_or_insert_with(RawDip::default).$key, v),
            },
        )
    };
    ($key:ident) => {
        (
            stringify!($key),
            Field::InSchedule {
                kind: kind_of(|s: &mut RawShape| &mut s.$key),
                set: |s, v| store(&mut s.$key, v),
            },
        )
    };
}

const fn k(
    (path, field): (&'static str, Field),
    what: &'static str,
    unit: &'static str,
    range: &'static str,
    default: &'static str,
) -> KeyInfo {
    KeyInfo {
        path,
        field,
        what,
        unit,
        range,
        default,
    }
}

/// Every key of the configuration.
#[rustfmt::skip]
pub const KEYS: &[KeyInfo] = &[
    k(at!(preset), "rotor preset", "", "one of model-3ft, lock-townend-6ft, prototype-30ft, pca2, autogyro-8m4 (see `autorotor presets`)", "none"),
    k(at!(rotor.blades), "number of blades b", "", "an integer 1 to 20", "the preset's; required without a preset"),
    k(at!(rotor.radius_m), "rotor radius R", "m", "> 0 and < 100 m", "the preset's; required without a preset"),
    k(at!(rotor.chord_m), "blade chord c", "m", "> 0 and < rotor.radius_m", "the preset's; required without a preset"),
    k(at!(rotor.root_cutout_m), "root cutout r_c (no loads inboard)", "m", "≥ rotor.hinge_offset_m and < rotor.tip_loss · rotor.radius_m", "the preset's; required without a preset"),
    k(at!(rotor.hinge_offset_m), "flapping hinge offset e", "m", "≥ 0 and < rotor.radius_m (0 with a teetering hub)", "the preset's; required without a preset (0 with a teetering hub)"),
    k(at!(rotor.twist_deg), "linear twist θ_tw, θ(x) = θ0 + θ_tw·x", "deg", "> −90° and < 90°", "the preset's, else 0"),
    k(at!(rotor.tip_loss), "tip-loss factor B (no lift outboard of B·R)", "", "> 0 and ≤ 1", "the preset's, else 0.97"),
    k(at!(rotor.flap_inertia_kg_m2), "blade flap inertia about the hinge I_h", "kg·m²", "> 0", "the preset's; required without a preset"),
    k(at!(rotor.blade_weight_moment_nm), "blade weight moment about the hinge W·d_CM", "N·m", "≥ 0", "the preset's; required without a preset"),
    k(at!(rotor.blade_mass_kg), "blade mass M_b from hinge to tip", "kg", "≥ 0", "the preset's while I_h, R and e are the preset's, else a uniform blade 3·I_h/(R−e)²"),
    k(at!(rotor.polar_inertia_kg_m2), "rotor polar inertia I_p (hub + blades at β = 0)", "kg·m²", "at least the blades' own polar inertia b·J(0) (hub inertia ≥ 0)", "the preset's; required without a preset"),
    k(at!(rotor.pivot_distance_m), "pivot distance l below the hub", "m", "|l| < 10 · rotor.radius_m", "the preset's, else 0"),
    k(at!(rotor.rotation), "direction of rotation seen from above", "", "\"ccw\" or \"cw\"", "the preset's, else \"ccw\""),
    k(at!(rotor.flap_stops), "flap stops on or off", "", "true or false", "on when a stop key is given or the preset has stops"),
    k(at!(rotor.flap_stop_up_deg), "upper flap stop", "deg", "> 0° and ≤ 90°", "the preset's; required when the stops are on"),
    k(at!(rotor.flap_stop_down_deg), "lower (droop) flap stop", "deg", "≥ −90° and < 0°", "the preset's; required when the stops are on"),
    k(at!(rotor.flap_stop_stiffness_nm_rad), "flap-stop contact stiffness", "N·m/rad", "> 0", "the preset's, else I_h·(8·Ω0)² with Ω0 = max(|initial rotor speed|, Ω_min)"),
    k(at!(rotor.flap_stop_damping_nm_s_rad), "flap-stop contact damping", "N·m·s/rad", "≥ 0", "the preset's, else 2·0.5·I_h·8·Ω0"),
    k(at!(rotor.hub), "how the blades are held: each on its own flapping hinge, or a two-blade teetering pair (docs/theory.md §17)", "", "\"articulated\" or \"teetering\"", "the preset's (teetering for autogyro-8m4), else \"articulated\""),
    k(at!(rotor.undersling_m), "teetering hub: undersling u, the blades' root line below the teeter axis", "m", "|u| < rotor.radius_m", "the preset's, else 0"),
    k(at!(rotor.precone_deg), "teetering hub: precone β_p of each blade from the teeter beam (β_n = β_p ± β_T)", "deg", "≥ −60° and ≤ 60°", "the preset's, else 0"),
    k(at!(rotor.delta3_deg), "teetering hub: pitch–flap coupling δ3, Δθ_n = −tan δ3 · (±β_T)", "deg", "≥ −60° and ≤ 60°", "the preset's, else 0"),
    k(at!(rotor.teeter_stop_deg), "teetering hub: symmetric teeter stops at ±teeter_stop_deg", "deg", "≥ 0.5° and ≤ 90°", "the preset's, else none (the beam teeters freely)"),
    k(at!(rotor.teeter_stop_stiffness_nm_rad), "teeter-stop contact stiffness", "N·m/rad", "> 0", "the preset's, else 2·I_h·(8·Ω0)² with Ω0 = max(|initial rotor speed|, Ω_min)"),
    k(at!(rotor.teeter_stop_damping_nm_s_rad), "teeter-stop contact damping", "N·m·s/rad", "≥ 0", "the preset's, else 2·0.5·2·I_h·8·Ω0"),
    k(at!(rotor.teeter_spring_nm_rad), "teetering hub: teeter spring k_T", "N·m/rad", "≥ 0", "the preset's, else 0"),
    k(at!(rotor.teeter_damper_nm_s_rad), "teetering hub: teeter damper c_T", "N·m·s/rad", "≥ 0", "the preset's, else 0"),
    k(at!(airfoil.kind), "section model: a shipped 360° polar, the parametric section, polar files or linear aerodynamics", "", "\"shipped\", \"parametric\", \"table\" or \"linear\"", "\"shipped\" (the preset's polar) with a preset, else \"parametric\""),
    k(at!(airfoil.name), "shipped 360° polar of kind = \"shipped\" (NeuralFoil + post-stall model, Re 10⁴–10⁷)", "", "naca0012, naca0015, goe429 or naca8h12 (case, blanks, `-`, `_` and `.` ignored)", "the preset's: naca0012 (model-3ft), goe429 (lock-townend-6ft), naca0015 (prototype-30ft), goe429 (pca2), naca8h12 (autogyro-8m4); required without a preset"),
    k(at!(airfoil.surface), "surface state of the shipped polar: \"smooth\" (free transition) or \"rough\" (transition fixed at 5 % chord on both surfaces: NACA standard roughness, eroded, painted or fabric-and-wood blades; about twice the smooth c_d,min at Re 10⁶, c_l,max unchanged)", "", "\"smooth\" or \"rough\"", "the preset's: smooth (model-3ft), rough (lock-townend-6ft, prototype-30ft, pca2, autogyro-8m4); smooth without a preset"),
    k(at!(airfoil.lift_slope_per_rad), "lift-curve slope a", "1/rad", "> 0 and ≤ 20 /rad", "the preset's parametric section, else 5.73"),
    k(at!(airfoil.stall_deg), "stall angle of the parametric section", "deg", "> 0° and ≤ 90°", "the preset's parametric section, else 0.26 rad = 14.897°"),
    k(at!(airfoil.cd0), "drag polar constant term c_d0", "", "≥ 0 and ≤ 2", "the preset's parametric section, else 0.0087"),
    k(at!(airfoil.cd1_per_rad), "drag polar coefficient of |α|", "1/rad", "|c_d1| ≤ 100 /rad", "the preset's parametric section, else −0.0216"),
    k(at!(airfoil.cd2_per_rad2), "drag polar coefficient of α²", "1/rad²", "|c_d2| ≤ 100 /rad²", "the preset's parametric section, else 0.4"),
    k(at!(airfoil.cd90), "flat-plate drag coefficient at 90°", "", "≥ 0 and ≤ 10", "the preset's parametric section, else 2.0"),
    k(at!(airfoil.files), "polar files, each in any format `autorotor airfoil` reads (csv, c81, xfoil, aerodyn; by extension, else by content)", "", "a non-empty array of { path = \"…\", re = … }", "required with kind = \"table\""),
    k(("airfoil.files.path", Field::InArray), "polar file (csv, c81, xfoil or aerodyn), relative to the config file's directory", "", "an existing, readable file", "required"),
    k(("airfoil.files.re", Field::InArray), "Reynolds number of the file's polar (needed by a CSV without a `re` column and a C81 table; XFOIL and AeroDyn files carry theirs)", "", "> 0", "the file's own Reynolds numbers"),
    k(at!(airfoil.mirror), "mirror data given for 0–180° onto −180–0° (symmetric section)", "", "true or false", "false"),
    k(at!(airfoil.drag_offset), "added to the drag coefficient of a shipped or table polar at every angle and Reynolds number (the drag level: roughness, a model's low-Re drag)", "", "≥ −0.05 and ≤ 0.5", "0"),
    k(at!(airfoil.reverse_flow_fix), "linear aerodynamics: use |U_T| in reverse flow", "", "true or false", "true"),
    k(at!(atmosphere.altitude_m), "ISA altitude", "m", "−1000 m to 20000 m", "0 (ISA sea level)"),
    k(at!(atmosphere.density_kg_m3), "air density ρ", "kg/m³", "> 0 and ≤ 10 kg/m³", "ISA at altitude_m (give density and viscosity together)"),
    k(at!(atmosphere.kinematic_viscosity_m2_s), "kinematic viscosity ν", "m²/s", "> 0 and ≤ 1 m²/s", "ISA at altitude_m (give density and viscosity together)"),
    k(at!(model.flap_equation), "flapping equation of an articulated hub (a teetering hub always uses its full teeter equation, docs/theory.md §17.3: the key is accepted and has no effect there)", "", "\"full\" or \"simple\"", "\"full\""),
    k(at!(model.rotor_speed_equation), "rotor-speed equation", "", "\"full\", \"simple\" or \"fixed\"", "\"full\""),
    k(at!(model.inflow), "inflow model: uniform Pitt–Peters lag, three-state harmonic Pitt–Peters, quasi-static Glauert, Glauert with Drees' linear distribution, or prescribed", "", "\"pitt-peters\", \"pitt-peters-harmonic\", \"quasi-static\", \"drees\" or \"prescribed\"", "\"pitt-peters-harmonic\""),
    k(at!(model.induced_velocity_m_s), "prescribed induced velocity v_i, positive down (only with inflow = \"prescribed\")", "m/s", "|v_i| ≤ 1000 m/s", "0"),
    k(at!(model.kinematics), "blade kinematics", "", "\"exact\" or \"small-angle\"", "\"exact\""),
    k(at!(model.yawed_flow), "profile drag on the whole relative wind, its radial (spanwise) component included (docs/theory.md §13)", "", "true or false", "true"),
    k(at!(model.gravity), "include gravity", "", "true or false", "true"),
    k(at!(numerics.step_deg), "azimuth step Δψ per time step", "deg", "≥ 0.001° and ≤ 10°", "4; 1 when a pilot flies maneuver.load_factor (docs/theory.md §8.7)"),
    k(at!(numerics.min_rotor_speed_rpm), "Ω_min in Δt = Δψ / max(|Ω|, Ω_min)", "rpm", "> 0", "a quarter of |Ω0|, at least 1 rad/s"),
    k(at!(numerics.max_step_s), "upper bound on the time step", "s", "> 0", "step_deg / min_rotor_speed"),
    k(at!(numerics.lift_points), "Gauss points on [x_c, B]", "", "an integer 2 to 200", "22"),
    k(at!(numerics.tip_points), "Gauss points on [B, 1]", "", "an integer 0 to 50", "2"),
    k(at!(numerics.output_every_steps), "write every n-th step to history.csv", "", "an integer 1 to 1000000", "the whole number of steps nearest to 5° of azimuth, at least 1 (5 at Δψ = 1°, 1 at 4°)"),
    k(at!(numerics.settle), "how a time simulation starts from the periodic state at the initial rotor speed with the inputs frozen at t = 0: \"periodic\" (the periodic trim itself, docs/theory.md §8.1; numerics.settle_revs revolutions where it does not converge) or \"revolutions\" (run numerics.settle_revs revolutions)", "", "\"periodic\" or \"revolutions\"", "\"revolutions\" where numerics.settle_revs is given, else \"periodic\""),
    k(at!(numerics.settle_revs), "revolutions at fixed rotor speed and frozen inputs before t = 0 (numerics.settle); 0: start from the initial state as given", "", "an integer 0 to 10000", "20"),
    k(at!(initial.rotor_speed_rpm), "initial rotor speed Ω0 (give this or initial.rotor_speed_rad_s)", "rpm", "finite, with tip speed |Ω0|·R ≤ 1500 m/s", "required (this or rotor_speed_rad_s)"),
    k(at!(initial.rotor_speed_rad_s), "initial rotor speed Ω0 (give this or initial.rotor_speed_rpm)", "rad/s", "finite, with tip speed |Ω0|·R ≤ 1500 m/s", "required (this or rotor_speed_rpm)"),
    k(at!(initial.azimuth_deg), "initial azimuth of blade 1 (0° downwind)", "deg", "−360° to 360°", "0"),
    k(at!(initial.flap_deg), "initial flap angle: a number (all blades) or one per blade; a teetering hub takes only its teeter angle β_T = (β_1 − β_2)/2 from them (each blade starts at precone ± β_T: the blades' mean is not a state, and a number gives β_T = 0)", "deg", "> −90° and < 90°", "0"),
    k(at!(initial.flap_rate_deg_s), "initial flap rate: a number (all blades) or one per blade; a teetering hub takes its teeter rate (β̇_1 − β̇_2)/2 from them", "deg/s", "|β̇0| ≤ max(|Ω0|, 1 rad/s) (one radian of flap per radian of azimuth)", "0"),
    k(at!(initial.induced_velocity_m_s), "initial induced velocity", "m/s", "|v_i| ≤ 1000 m/s", "solved from Glauert at the initial state"),
    k(at!(maneuver.duration_s), "simulated time after settling", "s", "> 0 and ≤ 100000 s", "required by `simulate`; the steady commands (trim, torque-curve, hump, sweep) do not use it"),
    k(schedule!(shaft_angle_deg), "shaft angle of attack α_s(t), positive aft tilt", "deg", "≥ −45° and ≤ 45°", "required"),
    k(schedule!(airspeed_m_s), "airspeed V(t)", "m/s", "≥ 0 and ≤ 1000 m/s, and V/(|Ω0|·R) ≤ 2 at a turning initial rotor speed (the schedule's highest V)", "required"),
    k(schedule!(collective_deg), "collective pitch θ0(t)", "deg", "> −90° and < 90°", "the preset's collective; required without a preset"),
    k(schedule!(external_torque_nm), "external shaft torque Q_ext(t), prerotator > 0, friction < 0", "N·m", "|Q_ext| ≤ 1e9 N·m", "0"),
    k(schedule!(load_factor), "load factor n(t) a pilot flies (docs/theory.md §20): given, the shaft angle is the pilot's, moved from maneuver.shaft_angle_deg (then a number) by a PI loop on the rotor lift over the aircraft's weight; needs aircraft.mass_kg", "", "≥ −5 and ≤ 5", "none (the shaft angle is the schedule maneuver.shaft_angle_deg)"),
    k(at!(pilot.gain_deg), "pilot: shaft-angle command per unit load-factor error (proportional gain)", "deg", "≥ 0° and ≤ 1000°", "20"),
    k(at!(pilot.integral_deg_s), "pilot: shaft-angle command rate per unit load-factor error (integral gain)", "deg/s", "≥ 0 and ≤ 10000 °/s", "80"),
    k(at!(pilot.response_hz), "pilot: natural frequency of the shaft's (airframe's) pitch response to the command", "Hz", "> 0 and ≤ 20 Hz", "2"),
    k(at!(pilot.damping_ratio), "pilot: damping ratio of that response", "", "> 0 and ≤ 5", "0.7"),
    k(at!(pilot.feel_lag_s), "pilot: time constant of the load factor the pilot feels (filters the b/rev ripple)", "s", "> 0 and ≤ 10 s", "0.1"),
    k(at!(pilot.min_shaft_angle_deg), "pilot: the stick's forward limit of shaft angle", "deg", "≥ −45° and ≤ maneuver.shaft_angle_deg", "−30"),
    k(at!(pilot.max_shaft_angle_deg), "pilot: the stick's aft limit of shaft angle", "deg", "≥ maneuver.shaft_angle_deg and ≤ 45°", "30"),
    k(at!(pilot.flight_path), "pilot: the airspeed and flight-path angle follow the point-mass equations (rotor lift and drag, the propeller thrust held at its value at t = 0, level start), so a pushover dives and speeds up; maneuver.airspeed_m_s is then a number, the airspeed at t = 0", "", "true or false", "false"),
    k(at!(equilibria.min_rotor_speed_rpm), "lowest rotor speed of the torque-curve scan and the autorotation search", "rpm", "> 0 and < equilibria.max_rotor_speed_rpm", "10 % of |initial rotor speed|"),
    k(at!(equilibria.max_rotor_speed_rpm), "highest rotor speed of the torque-curve scan and the autorotation search", "rpm", "> equilibria.min_rotor_speed_rpm, with tip speed ≤ 1500 m/s", "2 × |initial rotor speed|, at most the tip-speed limit"),
    k(at!(equilibria.points), "rotor speeds of the scan, evenly spaced from min to max", "", "an integer 3 to 2000", "40"),
    k(at!(equilibria.release_rotor_speed_rpm), "rotor speed at which a spun-up rotor is released (hump, minimum shaft angle)", "rpm", "> 0, with tip speed ≤ 1500 m/s", "|initial rotor speed|"),
    k(at!(aircraft.mass_kg), "mass of the whole aircraft m; its weight m·g0 times the load factor is the rotor lift that `trim --load-factor` solves for", "kg", "> 0 and ≤ 100000 kg", "none (needed only by `trim --load-factor` and the load factor of a run's safety metrics)"),
    k(at!(limits.min_rotor_speed_rpm), "lowest allowed rotor speed (the paper's Table 1 \"minimum rotor rpm\": below it the blades flap too far when the load comes back); a run below it is unsafe", "rpm", "> 0, with tip speed ≤ 1500 m/s, and < limits.max_rotor_speed_rpm", "none (not checked)"),
    k(at!(limits.max_rotor_speed_rpm), "highest allowed rotor speed (Table 1 \"maximum rotor rpm\", a centrifugal-load limit); a run above it is unsafe", "rpm", "> 0, with tip speed ≤ 1500 m/s", "none (not checked)"),
    k(at!(limits.clearance_flap_deg), "lowest flap angle a blade may have as it passes ψ = 0° (downwind, over the tail and the pusher propeller) before it strikes them; negative below the hub plane", "deg", "> −90° and < 90°", "none (not checked)"),
    k(at!(safety.marginal_rotor_speed_fraction), "a run whose rotor speed comes within this fraction of a limit is marginal", "", "≥ 0 and ≤ 0.5", "0.05"),
    k(at!(safety.marginal_flap_margin_deg), "a run whose blades (or teeter beam) come within this angle of a stop, or of the clearance, is marginal", "deg", "≥ 0° and ≤ 30°", "2"),
    k(at!(safety.recovery_fraction), "the rotor has recovered when its speed is back above this fraction of the initial speed; not recovered by the end of the run is marginal", "", "> 0 and ≤ 1", "0.95"),
];

/// What kind of value a key takes (`sweep` overrides keys with numbers).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    /// A number (a schedule or per-blade key given as a number counts).
    Number,
    /// An integer.
    Integer,
    /// A string, flag, array or table.
    Other,
}

/// Sub-keys of a schedule table (`maneuver.<input>.…`).
#[rustfmt::skip]
const SCHEDULE_KEYS: &[KeyInfo] = &[
    k(in_shape!(t_s), "knot times of the table", "s", "finite and strictly increasing", "required in a table"),
    k(in_shape!(values), "values at the knots", "", "", "required in a table"),
    k(in_shape!(interpolation), "interpolation between knots", "", "\"linear\" or \"smooth\"", "\"linear\""),
    k(in_shape!(dip), "dip shape", "", "a table { base, depth, start_s, down_s, hold_s, up_s }", ""),
    k(in_shape!(dip.base), "value before and after the dip", "", "", "required"),
    k(in_shape!(dip.depth), "depth of the dip below base", "", "", "required"),
    k(in_shape!(dip.start_s), "start time of the dip", "s", "finite", "0"),
    k(in_shape!(dip.down_s), "duration of the way down", "s", "≥ 0 s, with down_s + up_s > 0", "required"),
    k(in_shape!(dip.hold_s), "duration at the bottom", "s", "≥ 0 s", "0"),
    k(in_shape!(dip.up_s), "duration of the way back up", "s", "≥ 0 s, with down_s + up_s > 0", "required"),
];

/// Strip array indices: `initial.flap_deg[2]` → `initial.flap_deg`.
fn without_indices(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut depth = 0usize;
    for c in path.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth = depth.saturating_sub(1),
            c if depth == 0 => out.push(c),
            _ => {}
        }
    }
    out
}

/// The description of a key (array indices ignored; schedule sub-keys take
/// the unit and range of their schedule where they are values).
pub fn info(path: &str) -> Option<KeyInfo> {
    let path = without_indices(path);
    if let Some(found) = KEYS.iter().find(|i| i.path == path) {
        return Some(*found);
    }
    let rest = path.strip_prefix("maneuver.")?;
    let (input, sub) = rest.split_once('.')?;
    let parent = KEYS
        .iter()
        .find(|i| i.path == format!("maneuver.{input}"))?;
    let sub_info = SCHEDULE_KEYS.iter().find(|i| i.path == sub)?;
    let mut out = *sub_info;
    if matches!(sub, "values" | "dip.base" | "dip.depth") {
        out.unit = parent.unit;
        out.range = if sub == "values" { parent.range } else { "" };
    }
    Some(out)
}

/// A key of a schedule's table split into its schedule and sub-key:
/// `maneuver.airspeed_m_s.dip.base` → (`maneuver.airspeed_m_s`, `dip.base`).
pub fn schedule_key(path: &str) -> Option<(&'static str, &str)> {
    KEYS.iter()
        .filter(|i| matches!(i.field, Field::Schedule(_)))
        .find_map(|i| Some((i.path, path.strip_prefix(i.path)?.strip_prefix('.')?)))
}

/// The field of a schedule's sub-key (`dip.base`).
pub fn schedule_field(sub: &str) -> Option<Field> {
    SCHEDULE_KEYS
        .iter()
        .find(|i| i.path == sub)
        .map(|i| i.field)
}

/// Whether `raw` (the file, overrides applied) gives the value `path`
/// (false for a path that is not a key of a value).
pub fn given(raw: &RawConfig, path: &str) -> bool {
    KEYS.iter()
        .find(|k| k.path == path)
        .is_some_and(|k| match k.field {
            Field::Value { given, .. } => given(raw),
            _ => false,
        })
}

/// The kind of value of a key written without array indices, from its
/// field's type; `None` for a key that does not exist.
pub fn value_kind(path: &str) -> Option<ValueKind> {
    if let Some(found) = KEYS.iter().find(|k| k.path == path) {
        return Some(found.field.kind());
    }
    let (_, sub) = schedule_key(path)?;
    schedule_field(sub).map(|f| f.kind())
}

/// What an array at `path` should have been, where that is a table: serde
/// would read an array there as the table's fields by position, which no
/// reader of the file could check. Arrays are values only of the keys that
/// take lists (per-blade values, schedule knots, airfoil files).
pub fn expected_table(path: &str) -> Option<String> {
    let parts: Vec<&str> = path.split('.').collect();
    match parts.as_slice() {
        [section] if *section != "preset" && !section.contains('[') => Some(format!(
            "a table (a `[{section}]` section or `{section} = {{ key = value, … }}`)"
        )),
        ["maneuver", input] if info(path).is_some() && !input.contains('[') => Some(
            "a number or a schedule table ({ t_s = […], values = […] } or { dip = { … } })".into(),
        ),
        ["maneuver", _, "dip"] => {
            Some("a table { base, depth, start_s, down_s, hold_s, up_s }".into())
        }
        ["airfoil", files] if files.starts_with("files[") => {
            Some("a table { path = \"…\", re = … }".into())
        }
        _ => None,
    }
}

/// Why a key cannot change a steady analysis's answer, for the keys whose
/// values it never reads: the steady commands hold every schedule at its
/// value at t = 0 and run no time history (`None`: the key may matter).
pub fn unseen_by_steady(path: &str) -> Option<&'static str> {
    match path {
        "maneuver.duration_s" => return Some("the steady analyses run no time history"),
        "numerics.output_every_steps" => return Some("it only thins the rows of a time history"),
        "numerics.settle_revs" | "numerics.settle" => {
            return Some("it only settles a time simulation before t = 0")
        }
        "maneuver.load_factor" => {
            return Some("a pilot flies the load factor only in a time simulation")
        }
        _ => {}
    }
    if path.starts_with("maneuver.load_factor.") {
        return Some("a pilot flies the load factor only in a time simulation");
    }
    if path.starts_with("pilot.") {
        return Some("the pilot flies only in a time simulation");
    }
    if path.starts_with("limits.") || path.starts_with("safety.") {
        return Some("only the safety verdict of a time simulation uses it");
    }
    let (_, sub) = schedule_key(path)?;
    match sub {
        "dip.base" => None,
        s if s.starts_with("dip.") || s == "t_s" || s == "interpolation" => Some(
            "the steady analyses hold each schedule at its value at t = 0, which only the \
             dip's base (or a constant) sets",
        ),
        _ => None,
    }
}

/// Every key that takes a number (for messages).
pub fn numeric_keys() -> impl Iterator<Item = &'static str> {
    KEYS.iter()
        .map(|k| k.path)
        .filter(|p| value_kind(p).is_some_and(|v| v != ValueKind::Other))
}

/// "rotor radius R, in m; valid: > 0 and < 100 m" (or a plain note for keys
/// not in the table).
pub fn describe(path: &str) -> String {
    match info(path) {
        Some(i) => {
            let mut s = format!("{path}: {}", i.what);
            if !i.unit.is_empty() {
                s.push_str(&format!(", in {}", i.unit));
            }
            if !i.range.is_empty() {
                s.push_str(&format!("; valid: {}", i.range));
            }
            if !i.default.is_empty() {
                s.push_str(&format!("; default: {}", i.default));
            }
            s
        }
        None => format!("{path}: see the key reference in `autorotor simulate --help`"),
    }
}

/// Edit distance (Levenshtein) between two short strings.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = Vec::with_capacity(b.len() + 1);
        cur.push(i + 1);
        for (j, cb) in b.iter().enumerate() {
            let sub = prev.get(j).copied().unwrap_or(0) + usize::from(ca != *cb);
            let del = prev.get(j + 1).copied().unwrap_or(0) + 1;
            let ins = cur.get(j).copied().unwrap_or(0) + 1;
            cur.push(sub.min(del).min(ins));
        }
        prev = cur;
    }
    prev.last().copied().unwrap_or(0)
}

/// The candidate closest to `word`, if it is close enough to be a typo.
pub fn closest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).max(2);
    candidates
        .into_iter()
        .map(|c| (distance(word, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Full paths of every key whose last segment is `name` (for a key put in
/// the wrong table).
pub fn paths_ending_with(name: &str) -> Vec<&'static str> {
    KEYS.iter()
        .map(|i| i.path)
        .filter(|p| p.rsplit('.').next() == Some(name) && p.contains('.'))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lookups() {
        assert_eq!(info("rotor.radius_m").unwrap().unit, "m");
        assert_eq!(info("initial.flap_deg[2]").unwrap().unit, "deg");
        let v = info("maneuver.shaft_angle_deg.values[1]").unwrap();
        assert_eq!(v.unit, "deg");
        assert_eq!(info("maneuver.airspeed_m_s.dip.down_s").unwrap().unit, "s");
        assert!(info("rotor.nope").is_none());
        assert!(describe("rotor.radius_m").contains("> 0 and < 100 m"));
    }

    #[test]
    fn suggestions() {
        assert_eq!(
            closest("radus_m", ["radius_m", "chord_m"]),
            Some("radius_m")
        );
        assert_eq!(
            closest("manoeuvre", ["maneuver", "rotor"]),
            Some("maneuver")
        );
        assert_eq!(closest("zzz", ["radius_m"]), None);
        assert_eq!(paths_ending_with("radius_m"), vec!["rotor.radius_m"]);
    }

    #[test]
    fn keys_steady_analyses_do_not_read() {
        assert!(unseen_by_steady("maneuver.shaft_angle_deg.dip.depth").is_some());
        assert!(unseen_by_steady("maneuver.airspeed_m_s.dip.up_s").is_some());
        assert!(unseen_by_steady("maneuver.duration_s").is_some());
        assert!(unseen_by_steady("maneuver.shaft_angle_deg.dip.base").is_none());
        assert!(unseen_by_steady("maneuver.shaft_angle_deg").is_none());
        assert!(unseen_by_steady("rotor.radius_m").is_none());
    }

    #[test]
    fn value_kinds() {
        // The kinds follow from the fields' types: these keys take integers,
        // these take no number, every other key a number.
        let integer = [
            "rotor.blades",
            "numerics.lift_points",
            "numerics.tip_points",
            "numerics.output_every_steps",
            "numerics.settle_revs",
            "equilibria.points",
        ];
        let other = [
            "preset",
            "rotor.rotation",
            "rotor.flap_stops",
            "rotor.hub",
            "airfoil.kind",
            "airfoil.name",
            "airfoil.surface",
            "numerics.settle",
            "airfoil.files",
            "airfoil.files.path",
            "airfoil.files.re",
            "airfoil.mirror",
            "airfoil.reverse_flow_fix",
            "model.flap_equation",
            "model.rotor_speed_equation",
            "model.inflow",
            "model.kinematics",
            "model.yawed_flow",
            "model.gravity",
            "pilot.flight_path",
        ];
        for k in KEYS {
            let expected = if integer.contains(&k.path) {
                ValueKind::Integer
            } else if other.contains(&k.path) {
                ValueKind::Other
            } else {
                ValueKind::Number
            };
            assert_eq!(value_kind(k.path), Some(expected), "{}", k.path);
        }
        for (sub, kind) in [
            ("t_s", ValueKind::Other),
            ("values", ValueKind::Other),
            ("interpolation", ValueKind::Other),
            ("dip", ValueKind::Other),
            ("dip.base", ValueKind::Number),
            ("dip.up_s", ValueKind::Number),
        ] {
            let path = format!("maneuver.airspeed_m_s.{sub}");
            assert_eq!(value_kind(&path), Some(kind), "{path}");
        }
        assert_eq!(value_kind("rotor.radius_m"), Some(ValueKind::Number));
        assert_eq!(value_kind("rotor.blades"), Some(ValueKind::Integer));
        assert_eq!(value_kind("model.inflow"), Some(ValueKind::Other));
        assert_eq!(
            value_kind("maneuver.shaft_angle_deg.dip.depth"),
            Some(ValueKind::Number)
        );
        assert_eq!(
            value_kind("maneuver.shaft_angle_deg.t_s"),
            Some(ValueKind::Other)
        );
        assert_eq!(value_kind("initial.flap_deg[1]"), None);
        assert_eq!(value_kind("rotor.nope"), None);
        assert_eq!(value_kind("maneuver.duration_s.dip.base"), None);
        assert!(numeric_keys().any(|k| k == "equilibria.points"));
        assert!(!numeric_keys().any(|k| k == "preset"));
        assert_eq!(value_kind("airfoil.name"), Some(ValueKind::Other));
    }

    /// The airfoil.name entry lists the shipped polars and each preset's.
    #[test]
    fn shipped_names_are_documented() {
        let name = info("airfoil.name").unwrap();
        for n in autorotor_core::airfoil::shipped::names() {
            assert!(name.range.contains(n), "{n}");
        }
        for p in autorotor_core::model::presets::all() {
            assert!(
                name.default.contains(&format!("{} ({})", p.polar, p.name)),
                "{}",
                p.name
            );
        }
        let preset = info("preset").unwrap();
        for n in autorotor_core::model::presets::names() {
            assert!(preset.range.contains(n), "{n}");
        }
    }

    /// Each choice's valid values, in words, are the core's names
    /// ([`Named::NAMES`](autorotor_core::Named::NAMES)), in order.
    #[test]
    fn choices_are_the_core_names() {
        use autorotor_core::Named;
        fn words(names: &[&str]) -> String {
            let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
            match quoted.split_last() {
                Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
                _ => quoted.concat(),
            }
        }
        let cases: [(&str, &[&str]); 9] = [
            (
                "rotor.rotation",
                autorotor_core::model::rotor::Rotation::NAMES,
            ),
            ("rotor.hub", autorotor_core::model::rotor::HubKind::NAMES),
            ("airfoil.surface", autorotor_core::airfoil::Surface::NAMES),
            (
                "numerics.settle",
                autorotor_core::simulate::SettleKind::NAMES,
            ),
            (
                "model.flap_equation",
                autorotor_core::rotor_system::FlapEquation::NAMES,
            ),
            (
                "model.rotor_speed_equation",
                autorotor_core::rotor_system::RotorSpeedEquation::NAMES,
            ),
            ("model.inflow", autorotor_core::inflow::InflowKind::NAMES),
            ("model.kinematics", autorotor_core::aero::Kinematics::NAMES),
            (
                "maneuver.collective_deg.interpolation",
                autorotor_core::schedule::Interpolation::NAMES,
            ),
        ];
        for (path, names) in cases {
            assert_eq!(info(path).unwrap().range, words(names), "{path}");
        }
    }
}
