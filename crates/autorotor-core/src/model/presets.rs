//! The paper's three rotors (Niemi & Gowda Tables 2, 4, 5) in SI, following
//! docs/theory.md §11, with the flags noted there:
//!
//! - **3 ft model** (Table 2): the flap inertia's unit "slug-ft" is read as
//!   slug·ft² (dimensions and Lock number). The polar inertia is **not given**:
//!   we take the blades' own $bJ(0)$ plus 10 % for the hub (the 6 ft rotor's hub
//!   share). Flap stops at ±30° (the paper mentions 30° stops).
//! - **6 ft Lock & Townend model** (Table 4): $I_h$ is 8.5 % below the
//!   uniform-blade value from $Wd_{CM}$ (root fittings or estimates); all inputs
//!   taken as tabulated.
//! - **30 ft prototype** (Table 5): self-consistent.
//!
//! Blade masses follow the uniform-blade relation $M_b = 3I_h/L_b^2$ (they enter
//! only the small $M_be^2$ and $lM_be$ terms).
//!
//! Two more rotors are not the paper's: the **PCA-2** autogiro (`pca2`, NACA TR 434
//! and TR 475) and the **AutoGyro 8.4 m** two-blade teetering rotor of the MT-03,
//! MTOsport and Calidus light gyroplanes (`autogyro-8m4`, docs/theory.md §17's hub;
//! values and tags from docs/research/teetering_rotors.md §1).
//!
//! Sections: each preset names its **shipped polar** ([`Preset::polar`], a
//! 360° multi-Re table of [`crate::airfoil::shipped`]; [`Preset::shipped_section`]
//! loads it), the section a configuration with the preset uses by default:
//! `naca0012` (3 ft model), `goe429` (6 ft model), `naca0015` (30 ft prototype),
//! `goe429` (PCA-2), `naca8h12` (AutoGyro 8.4 m), in the surface state its real blades had ([`Preset::surface`], the reasons in its
//! `data_notes`): smooth for the 3 ft model, rough for the 6 ft model and the 30 ft
//! prototype.
//! [`Preset::section`] is the parametric alternative: a = 5.73/rad, stall 11° and
//! the paper's c_d0,min = 0.016 (3 ft), the docs/theory.md §12 polar with
//! c_d0 = 0.012 (6 ft) and the §12 NACA 0015-like polar itself (30 ft), the
//! section of §12's reference runs and of the core's tests.

use crate::airfoil::{shipped, AirfoilError, ParametricAirfoil, Section, Surface};
use crate::model::rotor::{FlapStops, Hub, Rotation, Rotor, Teeter, TeeterStops};
use crate::model::units::{
    deg_to_rad, ft_to_m, in_to_m, G0_M_S2, KG_M2_PER_SLUG_FT2, NM_PER_FT_LBF, N_PER_LBF,
};

/// A named rotor: the paper's three, the PCA-2 and a light gyroplane's teetering rotor.
#[derive(Clone, Debug)]
pub struct Preset {
    /// Short identifier, as [`find`] and configurations take it (e.g. `model-3ft`).
    pub name: &'static str,
    /// One-line description of the rotor.
    pub title: &'static str,
    /// Where the data come from (paper, table, theory-manual section).
    pub source: &'static str,
    /// Geometry and mass properties, SI.
    pub rotor: Rotor,
    /// Canonical name of the shipped polar of the rotor's section
    /// ([`crate::airfoil::shipped`]): the default section of a preset.
    pub polar: &'static str,
    /// The surface state of the real blades, hence of the shipped polar used by default
    /// (smooth: free transition; rough: transition fixed near the leading edge).
    pub surface: Surface,
    /// The parametric alternative to [`Preset::polar`] (docs/theory.md §12): the
    /// section of §12's reference runs and of the core's tests.
    pub section: ParametricAirfoil,
    /// The section in words: the shipped default and the parametric alternative.
    pub section_note: &'static str,
    /// Flags on the paper's data and how they were resolved (docs/theory.md §11).
    pub data_notes: &'static [&'static str],
    /// The collective for this rotor, rad: the paper's, or the source's nominal value
    /// (see [`Preset::data_notes`]).
    pub collective_rad: f64,
    /// Operating point in the paper (or the source), in words.
    pub operating_point: &'static str,
}

#[allow(clippy::too_many_arguments)]
fn rotor(
    blades: usize,
    radius_m: f64,
    chord_m: f64,
    root_cutout_m: f64,
    hinge_offset_m: f64,
    blade_weight_moment_nm: f64,
    flap_inertia_kg_m2: f64,
    polar_inertia_kg_m2: Option<f64>,
) -> Rotor {
    let blade_mass_kg = Rotor::uniform_blade_mass_kg(flap_inertia_kg_m2, radius_m - hinge_offset_m);
    let mut r = Rotor {
        blades,
        radius_m,
        chord_m,
        root_cutout_m,
        hinge_offset_m,
        twist_rad: 0.0,
        tip_loss: 0.97,
        flap_inertia_kg_m2,
        blade_weight_moment_nm,
        blade_mass_kg,
        polar_inertia_kg_m2: 0.0,
        pivot_distance_m: 0.0,
        flap_stops: None,
        rotation: Rotation::CounterClockwise,
        hub: crate::model::rotor::Hub::Articulated,
    };
    r.polar_inertia_kg_m2 = polar_inertia_kg_m2
        .unwrap_or_else(|| 1.10 * blades as f64 * r.blade_polar_inertia_kg_m2(0.0));
    r
}

impl Preset {
    /// The shipped polar [`Preset::polar`] in the preset's [`Preset::surface`] state as an
    /// engine section (parsed once per process, then cloned).
    pub fn shipped_section(&self) -> Result<Section, AirfoilError> {
        shipped::section_with(self.polar, self.surface).unwrap_or_else(|| {
            Err(AirfoilError::Invalid {
                source_name: format!("preset {}", self.name),
                message: format!("no shipped airfoil \"{}\"", self.polar),
            })
        })
    }
}

/// All presets, in the paper's order.
pub fn all() -> Vec<Preset> {
    let model_3ft = {
        let mut r = rotor(
            3,
            in_to_m(18.12),
            in_to_m(1.96),
            in_to_m(3.31),
            in_to_m(1.00),
            0.222 * NM_PER_FT_LBF,
            0.00588 * KG_M2_PER_SLUG_FT2,
            None,
        );
        let i_h = r.flap_inertia_kg_m2;
        r.flap_stops = Some(FlapStops {
            up_rad: deg_to_rad(30.0),
            down_rad: deg_to_rad(-30.0),
            // Contact frequency about 8× a 1200 rpm rotor speed, damping ratio 0.5.
            stiffness_nm_rad: i_h * (8.0 * 125.7f64).powi(2),
            damping_nm_s_rad: 2.0 * 0.5 * i_h * 8.0 * 125.7,
        });
        Preset {
            name: "model-3ft",
            title: "3 ft diameter wind-tunnel model, UMass Lowell (Table 2)",
            source: "Niemi & Gowda 2011, Table 2; docs/theory.md §11",
            rotor: r,
            polar: "naca0012",
            surface: Surface::Smooth,
            section: ParametricAirfoil {
                lift_slope_per_rad: 5.73,
                stall_rad: deg_to_rad(11.0),
                cd0: 0.016,
                cd1_per_rad: 0.0,
                cd2_per_rad2: 0.4,
                cd90: 2.0,
            },
            section_note: "NACA 0012 at Re 1-3e5; default: shipped NeuralFoil polar naca0012; \
                           parametric alternative: a = 5.73/rad, stall 11°, the paper's cd0,min = 0.016",
            data_notes: &[
                "Table 2 gives the flap inertia as 0.00588 \"slug-ft\": read as slug·ft² (dimensions, Lock number)",
                "polar inertia not given: blades' own b·J(0) plus 10 % for the hub (the 6 ft rotor's share)",
                "stated Lock number 2.1 needs a = 6.1/rad at sea level; with a = 5.73 it is 1.97",
                "surface: smooth (free transition). Small wind-tunnel model blades at Re 2·10⁴–2·10⁵: \
                 the finish is not stated, but at these Re only coarse grit or a trip strip (not \
                 stated either) fixes transition, so the boundary layer is laminar and separates; \
                 the paper's c_d0,min = 0.016 lies between our smooth (0.010 at 2·10⁵, 0.014 at \
                 10⁵) and rough (0.016, 0.019) values, so the state is uncertain",
            ],
            collective_rad: deg_to_rad(0.0),
            operating_point:
                "V = 60 ft/s (18.3 m/s), theta0 = 0-2 deg, shaft angle 6.8-24 deg, up to 2500 rpm",
        }
    };
    let model_6ft = Preset {
        name: "lock-townend-6ft",
        title: "6 ft diameter Lock & Townend model, R&M 1154 (Table 4)",
        source: "Niemi & Gowda 2011, Table 4; docs/theory.md §11",
        rotor: rotor(
            4,
            ft_to_m(3.0),
            in_to_m(5.36),
            in_to_m(6.0),
            in_to_m(2.0),
            2.18 * NM_PER_FT_LBF,
            0.118 * KG_M2_PER_SLUG_FT2,
            Some(0.63 * KG_M2_PER_SLUG_FT2),
        ),
        polar: "goe429",
        surface: Surface::Rough,
        section: ParametricAirfoil {
            cd0: 0.012,
            ..ParametricAirfoil::default()
        },
        section_note: "Goettingen 429 (mod.); default: shipped NeuralFoil polar goe429; \
                       parametric alternative: the docs/theory.md §12 polar with cd0 = 0.012",
        data_notes: &[
            "I_h is 8.5 % below the uniform-blade value from W·d_CM (root fittings or estimates); used as tabulated",
            "surface: rough (transition fixed near the leading edge), a judgement: 1920s wooden \
             model blades (R&M 1154) at Re ≈ 1–6·10⁵ in a tunnel of that era's turbulence; \
             docs/theory.md §12's c_d0 = 0.012 for this rotor is near our rough goe429 (0.012–0.015 \
             at Re 2–7·10⁵) and far above the smooth one (0.007–0.010); the blades' finish is \
             not recorded",
        ],
        collective_rad: deg_to_rad(3.0),
        operating_point: "V = 32 ft/s (9.75 m/s), shaft angle 17.5 deg, theta0 = 3 deg, from 76 rad/s",
    };
    let prototype_30ft = Preset {
        name: "prototype-30ft",
        title: "30 ft diameter representative full-scale gyroplane rotor (Table 5)",
        source: "Niemi & Gowda 2011, Table 5; docs/theory.md §11",
        rotor: rotor(
            3,
            ft_to_m(15.0),
            in_to_m(9.0),
            ft_to_m(1.0),
            ft_to_m(0.3),
            294.0 * NM_PER_FT_LBF,
            90.0 * KG_M2_PER_SLUG_FT2,
            Some(300.0 * KG_M2_PER_SLUG_FT2),
        ),
        polar: "naca0015",
        surface: Surface::Rough,
        section: ParametricAirfoil::default(),
        section_note: "NACA 0015; default: shipped NeuralFoil polar naca0015; parametric \
                       alternative: the §12 polar (cd = 0.0087 - 0.0216|a| + 0.4a^2)",
        data_notes: &[
            "self-consistent: uniform blade, Lock number, solidity, I_p = blades + 4 % hub",
            "C_T = 0.005 at 380 rpm means T ≈ 13.3 kN, above Table 1's gross weights: a rotor-alone condition",
            "surface: rough (transition fixed near the leading edge): full-scale gyroplane \
             blades in service (extruded aluminium, composite, or fabric-and-wood on older \
             machines) are painted, bonded and bug- or rain-eroded; NACA standard roughness is \
             the usual design assumption for rotor blades in service; at Re 1–5·10⁶ the \
             rough NACA 0015 c_d,min is 0.009–0.012, the §12 polar's 0.0087 and the smooth \
             0.0055–0.0063 below it",
        ],
        collective_rad: deg_to_rad(6.0),
        operating_point: "380 rpm, mu = 0.2, CT = 0.005, shaft angle 4 deg (V = 36.5 m/s)",
    };
    vec![model_3ft, model_6ft, prototype_30ft, pca2(), autogyro_8m4()]
}

/// The Pitcairn PCA-2 autogiro's rotor (the flight tests of NACA TR 434 and
/// TR 475; [`crate::validation::pca2`]). Third-party model inputs: Wheatley's
/// reports as keyed into a public input deck (RotaryWingSimGyro,
/// `testCases/PCA/PCA2.dat`), not checked against the reports' scans.
fn pca2() -> Preset {
    let radius_m = ft_to_m(22.5);
    let hinge_offset_m = ft_to_m(0.2813);
    let blade_weight_n = 79.0 * N_PER_LBF;
    // Blade c.g. at 0.423 R from the shaft.
    let weight_moment_nm = blade_weight_n * (0.423 * radius_m - hinge_offset_m);
    let mut r = rotor(
        4,
        radius_m,
        ft_to_m(1.725),
        ft_to_m(3.5),
        hinge_offset_m,
        weight_moment_nm,
        334.0 * KG_M2_PER_SLUG_FT2,
        None,
    );
    r.blade_mass_kg = blade_weight_n / G0_M_S2;
    // The hub's share is unknown: 10 % over the blades, as for the 3 ft model.
    r.polar_inertia_kg_m2 = 1.10 * 4.0 * r.blade_polar_inertia_kg_m2(0.0);
    Preset {
        name: "pca2",
        title: "Pitcairn PCA-2 autogiro rotor, 45 ft diameter (NACA TR 434, TR 475)",
        source: "Wheatley, NACA TR 434 and TR 475; inputs as in the RotaryWingSimGyro PCA-2 deck",
        rotor: r,
        polar: "goe429",
        surface: Surface::Rough,
        section: ParametricAirfoil {
            cd0: 0.012,
            ..ParametricAirfoil::default()
        },
        section_note: "Goettingen 429; default: shipped NeuralFoil polar goe429; parametric \
                       alternative: the docs/theory.md §12 polar with cd0 = 0.012",
        data_notes: &[
            "third-party inputs (Wheatley's reports via the RotaryWingSimGyro input deck), not checked against the report scans",
            "blade 79 lb with its c.g. at 0.423 R from the shaft: W·d_CM about the hinge; I_h = 334 slug·ft² as stated (below the uniform blade's 404)",
            "no twist; the RotaryWingSimGyro deck uses -0.95° (a blade twisting under load?): not used",
            "polar inertia unknown: 4·J(0) plus 10 % for the hub (an assumption)",
            "flap stops unknown: none modelled",
            "surface: rough (transition fixed near the leading edge): 1931 production blades built, \
             like the period's autogiro blades, of ribs and fabric on a tubular spar (our \
             recollection, not from the reports) and flown in service; NACA's full-scale \
             tunnel tests of a PCA-2 rotor (TR 515) found that the blades' protuberances alone \
             caused more than 5 % of the rotor drag",
            "collective (blade pitch) not known to us: 2° is a nominal value; the TR 475 validation calibrates it on one glide",
        ],
        collective_rad: deg_to_rad(2.0),
        operating_point: "steady glides at 4000 ft, 141-143 rpm, mu = 0.11-0.68 (TR 475)",
    }
}

/// The AutoGyro GmbH 8.4 m two-blade teetering rotor (MT-03, MTOsport, Calidus;
/// RotorSport UK licence builds), Rotor System II (red end caps), on a teetering hub
/// (docs/theory.md §17). Every value from docs/research/teetering_rotors.md §1 with its
/// tag there: [V] read in a handbook, [E] estimated (method in the data notes).
///
/// Mass properties: a uniform blade of mass $m_b$ = 13 kg from the root cutout
/// $r_0$ = 0.30 m to the tip, so $I_h = m_b(R^2 + Rr_0 + r_0^2)/3$ and
/// $S_\beta = m_b(R + r_0)/2$ about the shaft; the undersling
/// $u = (S_\beta/m_b)\sin\beta_p$ puts the coned pair's centre of mass on the teeter
/// axis (docs/theory.md §17.1).
fn autogyro_8m4() -> Preset {
    let radius_m = 4.20;
    let root_cutout_m = 0.30;
    let blade_mass_kg = 13.0;
    let precone_rad = deg_to_rad(2.4);
    let flap_inertia_kg_m2 = blade_mass_kg
        * (radius_m * radius_m + radius_m * root_cutout_m + root_cutout_m * root_cutout_m)
        / 3.0;
    let first_moment_kg_m = blade_mass_kg * (radius_m + root_cutout_m) / 2.0;
    let cg_radius_m = first_moment_kg_m / blade_mass_kg;
    // Teeter-stop contact: a contact model, not data (as the 3 ft model's flap stops):
    // frequency 8× a nominal 380 rpm (39.8 rad/s, inside the estimated 350–420 rpm)
    // on the pair's teeter inertia 2·I_h, damping ratio 0.5.
    let omega_ref_rad_s = 380.0 * std::f64::consts::PI / 30.0;
    let teeter_inertia_kg_m2 = 2.0 * flap_inertia_kg_m2;
    let rotor = Rotor {
        blades: 2,
        radius_m,
        chord_m: 0.20,
        root_cutout_m,
        hinge_offset_m: 0.0,
        twist_rad: 0.0,
        tip_loss: 0.97,
        flap_inertia_kg_m2,
        blade_weight_moment_nm: first_moment_kg_m * G0_M_S2,
        blade_mass_kg,
        polar_inertia_kg_m2: 165.0,
        pivot_distance_m: 0.0,
        flap_stops: None,
        rotation: Rotation::CounterClockwise,
        hub: Hub::Teetering(Teeter {
            undersling_m: cg_radius_m * precone_rad.sin(),
            precone_rad,
            delta3_rad: 0.0,
            stops: Some(TeeterStops {
                stop_rad: deg_to_rad(7.0),
                stiffness_nm_rad: teeter_inertia_kg_m2 * (8.0 * omega_ref_rad_s).powi(2),
                damping_nm_s_rad: 2.0 * 0.5 * teeter_inertia_kg_m2 * 8.0 * omega_ref_rad_s,
            }),
            spring_nm_rad: 0.0,
            damper_nm_s_rad: 0.0,
        }),
    };
    Preset {
        name: "autogyro-8m4",
        title:
            "AutoGyro 8.4 m two-blade teetering rotor (MT-03, MTOsport, Calidus), Rotor System II",
        source:
            "AutoGyro GmbH and RotorSport UK handbooks via docs/research/teetering_rotors.md §1 \
                 ([V] read there, [E] estimated); hub: docs/theory.md §17",
        rotor,
        polar: "naca8h12",
        surface: Surface::Rough,
        section: ParametricAirfoil::default(),
        section_note:
            "NACA 8-H-12 type, cambered [E]; default: shipped NeuralFoil polar naca8h12; \
                       parametric alternative: the symmetric §12 polar (a NACA 0015-like \
                       stand-in that ignores the camber: zero lift at 0° instead of about -1.2°)",
        data_notes: &[
            "source: docs/research/teetering_rotors.md §1 (AutoGyro GmbH and RotorSport UK \
             handbooks for the MT-03, MTOsport and Calidus); [V] = read in the handbook named \
             there, [E] = estimated",
            "b = 2 on a teetering hub [V: Calidus POH §8.15, \"teeter block\"]; R = 4.20 m \
             [V: \"Autogyro 8,4m\", RotorSport MT-03 and MTOsport handbooks; disc 55.4 m²]",
            "c = 0.20 m [E: a manufacturer figure not found in any document read]; root \
             cutout 0.30 m [E: from the hub-bar and blade-clamp layout, no dimension given]; \
             twist 0 [E: a constant-section extrusion]; tip loss 0.97 (the paper's B, as the \
             other presets)",
            "precone 2.4° per blade [V: MTOsport POH §8.15.2, \"design coning angle of 2.4deg \
             per side\"]; teeter stops ±7° [V: Calidus POH p. 8-7, \"nominal teeter angle is \
             +/-7deg\"]; their contact stiffness and damping are a contact model (8× a \
             nominal 380 rpm on 2·I_h, damping ratio 0.5), not data",
            "blade mass 13 kg [E from V: (31 kg Rotor System II [V] − about 5 kg hub bar and \
             teeter block [E]) / 2]; a uniform blade from 0.30 m to the tip: I_h = 82.3 kg·m² \
             about the teeter axis [E], W·d_CM = 286.8 N·m (c.g. at 2.25 m) [E]; Lock number \
             5.3 (sea level, a = 5.7/rad)",
            "polar inertia 165 kg·m² [E: 2·I_h plus the hub, leaving 0.7 kg·m² for the hub bar]; \
             same order as the 8.5 m Averso rotor's 210 kg·m² [V, forum]",
            "undersling u = r_cg·sin(precone) = 0.094 m [E]: the root line (hub-bar centre) \
             0.094 m below the teeter axis (u > 0 in docs/theory.md §17.1), so the coned \
             pair's centre of mass lies on the axis; the design rule of a tall teeter block \
             [2nd: rotaryforum], the measured value not found",
            "delta3 = 0 [E: a plain teeter bolt normal to the hub bar]; no teeter spring or \
             damper; direction of rotation not found (ccw assumed: only lateral outputs \
             change sign)",
            "surface: rough (transition fixed near the leading edge): painted extruded \
             aluminium blades in service, as for the 30 ft prototype; the section is NACA \
             8-H-12 type [E: the Sapa extrusion note's \"very asymmetrical profile\"; the \
             section of Bensen's metal blades and the Averso rotor], its polar our NeuralFoil \
             one (camber 3.5 %, zero lift at about -1.2°, c_m ≈ +0.007 at Re 10⁶); in reverse \
             flow the 360° model ignores the camber (c_l(180°) = 0)",
            "collective 1.5° [E]: the AutoGyro blade pitch was not found; 1.5° is the built-in \
             pitch of the Bensen B-8M's 8-H-12 blades [2nd, §3 of the research note], the only \
             such value found for a two-blade 8-H-12 rotor",
            "rotor rpm limits not found (POH Section 2 not readable); prerotation to about \
             200 rpm, take-off 250–280 rpm [V, AAIB reports; 2nd]; in flight an estimated \
             350–420 rpm [E]",
            "aircraft (not part of the preset, use [aircraft] mass_kg): MTOW 450 kg (500 kg \
             with a modification) [V: UK CAA TADS BG 01]; cruise 110–130 km/h (30–36 m/s) \
             [V: MT-03]",
        ],
        collective_rad: deg_to_rad(1.5),
        operating_point: "not published: MTOW 450 kg, cruise 30–36 m/s (MT-03), an estimated \
                          350–420 rpm",
    }
}

/// Find a preset by name.
pub fn find(name: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.name == name)
}

/// Preset names.
pub fn names() -> Vec<&'static str> {
    all().iter().map(|p| p.name).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::atmosphere::Atmosphere;

    /// docs/theory.md §11 table values (its stated precision).
    #[test]
    #[allow(clippy::approx_constant)] // 0.3010 N·m is a weight moment, not log10(2)
    fn presets_match_equations_md_section_11() {
        let rho = Atmosphere::sea_level().density_kg_m3;
        let p3 = find("model-3ft").unwrap().rotor;
        assert!((p3.radius_m - 0.4602).abs() < 1e-4);
        assert!((p3.flap_inertia_kg_m2 - 0.00797).abs() < 1e-5);
        assert!((p3.blade_weight_moment_nm - 0.3010).abs() < 1e-4);
        assert!((p3.lock_number(rho, 5.73) - 1.97).abs() < 0.01);
        assert!((p3.kappa() - 0.0978).abs() < 5e-4);
        assert!((p3.blades as f64 * p3.blade_polar_inertia_kg_m2(0.0) - 0.0289).abs() < 5e-4);
        let p6 = find("lock-townend-6ft").unwrap().rotor;
        assert!((p6.polar_inertia_kg_m2 - 0.854).abs() < 1e-3);
        assert!((p6.lock_number(rho, 5.73) - 4.18).abs() < 0.01);
        assert!((p6.kappa() - 0.0957).abs() < 5e-4);
        assert!((p6.blades as f64 * p6.blade_polar_inertia_kg_m2(0.0) - 0.770).abs() < 2e-3);
        let p30 = find("prototype-30ft").unwrap().rotor;
        assert!((p30.flap_inertia_kg_m2 - 122.0).abs() < 0.1);
        assert!((p30.polar_inertia_kg_m2 - 406.7).abs() < 0.1);
        assert!((p30.lock_number(rho, 5.73) - 5.75).abs() < 0.01);
        assert!((p30.solidity() - 0.0477).abs() < 1e-4);
        assert!((p30.kappa() - 0.0305).abs() < 2e-4);
        assert!((p30.blades as f64 * p30.blade_polar_inertia_kg_m2(0.0) - 388.8).abs() < 0.5);
        assert!((p30.blade_mass_kg - 18.23).abs() < 0.02);
        for p in all() {
            assert!(p.rotor.hub_polar_inertia_kg_m2() >= 0.0, "{}", p.name);
        }
    }

    /// The PCA-2 rotor is physically consistent: the stated I_h exceeds the
    /// blade's S_β²/M_b (radius of gyration beyond the c.g.) and lies below
    /// a uniform blade's (c.g. inboard of mid-blade); Lock number ≈ 16 in the
    /// glides' air (1.08 kg/m³, a = 5.73), ν ≈ 1.01/rev, σ ≈ 0.098.
    #[test]
    fn pca2_preset_is_consistent() {
        let p = find("pca2").unwrap();
        let r = &p.rotor;
        assert_eq!(r.blades, 4);
        assert!((r.radius_m - 6.858).abs() < 1e-3);
        assert!((r.blade_mass_kg - 35.83).abs() < 0.01);
        assert!((r.flap_inertia_kg_m2 - 452.8).abs() < 0.1);
        // W·d_CM = 79 lbf × (0.423·22.5 − 0.2813) ft = 729.7 ft·lbf.
        assert!((r.blade_weight_moment_nm / NM_PER_FT_LBF - 729.7).abs() < 0.1);
        let s = r.first_moment_kg_m();
        assert!(r.flap_inertia_kg_m2 > s * s / r.blade_mass_kg);
        assert!(r.flap_inertia_kg_m2 < r.blade_mass_kg * r.blade_length_m().powi(2) / 3.0);
        assert!((r.lock_number(1.08, 5.73) - 15.85).abs() < 0.1);
        assert!((r.flap_frequency_per_rev() - 1.0095).abs() < 5e-4);
        assert!((r.solidity() - 0.0976).abs() < 5e-4);
        assert!((r.hub_polar_inertia_kg_m2() / r.polar_inertia_kg_m2 - 0.1 / 1.1).abs() < 1e-9);
        assert_eq!(r.twist_rad, 0.0);
        assert!(r.flap_stops.is_none());
        assert_eq!(p.polar, "goe429");
    }

    /// The AutoGyro 8.4 m preset: the values of docs/research/teetering_rotors.md §1
    /// (its suggested preset: I_h ≈ 82 kg·m², I_p ≈ 165 kg·m², u ≈ 0.094 m, Lock number
    /// ≈ 5.3 with a = 5.7/rad), a valid teetering hub whose coned pair has its centre of
    /// mass on the teeter axis (docs/theory.md §17.1), σ = 0.0303.
    #[test]
    fn autogyro_preset_is_a_consistent_teetering_rotor() {
        let p = find("autogyro-8m4").unwrap();
        let r = &p.rotor;
        r.validate().unwrap();
        let t = r.teeter().expect("a teetering hub");
        assert_eq!((r.blades, r.hinge_offset_m, r.twist_rad), (2, 0.0, 0.0));
        assert_eq!((r.radius_m, r.chord_m, r.root_cutout_m), (4.2, 0.2, 0.3));
        assert_eq!(r.blade_mass_kg, 13.0);
        assert!((r.flap_inertia_kg_m2 - 82.29).abs() < 0.01);
        assert!((r.first_moment_kg_m() - 29.25).abs() < 1e-9);
        assert_eq!(r.polar_inertia_kg_m2, 165.0);
        assert!(r.hub_polar_inertia_kg_m2() > 0.0 && r.hub_polar_inertia_kg_m2() < 1.0);
        assert!((t.precone_rad.to_degrees() - 2.4).abs() < 1e-12);
        assert!((t.undersling_m - 0.0942).abs() < 1e-4);
        // The pair's c.g. along the beam normal: −u + (S_β/M_b)·sin β_p = 0.
        let cg = -t.undersling_m + r.first_moment_kg_m() / r.blade_mass_kg * t.precone_rad.sin();
        assert!(cg.abs() < 1e-15);
        assert_eq!(t.delta3_rad, 0.0);
        assert!((t.stops.unwrap().stop_rad.to_degrees() - 7.0).abs() < 1e-12);
        assert!(r.flap_stops.is_none());
        let rho = Atmosphere::sea_level().density_kg_m3;
        assert!((r.lock_number(rho, 5.7) - 5.28).abs() < 0.01);
        assert!((r.solidity() - 0.0303).abs() < 1e-4);
        assert!((r.disk_area_m2() - 55.4).abs() < 0.05);
        // Uniform blade from r_0: I_h exceeds S_β²/M_b (radius of gyration beyond the c.g.).
        let s = r.first_moment_kg_m();
        assert!(r.flap_inertia_kg_m2 > s * s / r.blade_mass_kg);
        assert!((p.collective_rad.to_degrees() - 1.5).abs() < 1e-12);
        for tag in ["[V", "[E", "teetering_rotors.md", "not found"] {
            assert!(p.data_notes.iter().any(|n| n.contains(tag)), "{tag}");
        }
    }

    #[test]
    fn presets_name_shipped_polars() {
        let polars: Vec<&str> = all().iter().map(|p| p.polar).collect();
        assert_eq!(
            polars,
            ["naca0012", "goe429", "naca0015", "goe429", "naca8h12"]
        );
        let surfaces: Vec<Surface> = all().iter().map(|p| p.surface).collect();
        assert_eq!(
            surfaces,
            [
                Surface::Smooth,
                Surface::Rough,
                Surface::Rough,
                Surface::Rough,
                Surface::Rough
            ]
        );
        for p in all() {
            assert_eq!(
                shipped::canonical_name(p.polar),
                Some(p.polar),
                "{}",
                p.name
            );
            assert!(p.section_note.contains(p.polar), "{}", p.name);
            assert!(
                p.data_notes
                    .iter()
                    .any(|n| n.starts_with(&format!("surface: {}", p.surface))),
                "{}: data_notes name the surface state",
                p.name
            );
            match p.shipped_section() {
                Ok(Section::Table(t)) => assert_eq!(
                    t.name(),
                    shipped::table_with(p.polar, p.surface)
                        .unwrap()
                        .unwrap()
                        .name(),
                    "{}",
                    p.name
                ),
                other => panic!("{}: {:?}", p.name, other.map(|s| s.describe())),
            }
        }
        let mut bad = find("prototype-30ft").unwrap();
        bad.polar = "clark-y";
        assert!(bad.shipped_section().is_err());
    }
}
