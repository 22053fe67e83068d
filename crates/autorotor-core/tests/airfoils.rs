//! Airfoil data: the shipped polars against the Sandia SAND80-2114 tables (`val_*`), the
//! shipped tables' lookup properties, the generator's model against the library's
//! extension, and reader/writer round trips with real data.

use crate::support::sandia_dir;
use autorotor_core::airfoil::extend::Extension;
use autorotor_core::airfoil::{
    aerodyn, c81, csv, shipped, xfoil, AirfoilTable, ExtensionOptions, PolarAtRe, Surface,
};
use std::f64::consts::PI;

/// Section measures of one polar (α in degrees inside).
#[derive(Debug)]
struct Measures {
    /// Least-squares dcl/dα over the grid points in −4°..=4°, 1/rad.
    lift_slope_per_rad: f64,
    /// cd at α = 0 (zero lift for these symmetric sections).
    cd0: f64,
    /// Least cd over the grid points in −25°..=25°.
    cd_min: f64,
    /// cl at the stall angle.
    cl_max: f64,
    /// First local cl maximum above 0°.
    stall_deg: f64,
    cd_90: f64,
    cl_45: f64,
    cl_135: f64,
    cd_45: f64,
    cd_180: f64,
}

fn measures(table: &AirfoilTable, reynolds: f64) -> Measures {
    let p = table
        .polars()
        .iter()
        .find(|p| p.reynolds == reynolds)
        .expect("polar at this Re");
    let deg: Vec<f64> = p.alpha_rad.iter().map(|a| a.to_degrees()).collect();
    let pts: Vec<(f64, f64)> = (0..deg.len())
        .filter(|&i| deg[i].abs() <= 4.0 + 1e-9)
        .map(|i| (p.alpha_rad[i], p.cl[i]))
        .collect();
    let n = pts.len() as f64;
    let (sx, sy) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), &(x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    let i_stall = (1..deg.len() - 1)
        .find(|&i| deg[i] > 0.0 && p.cl[i] >= p.cl[i - 1] && p.cl[i] > p.cl[i + 1]);
    let stall_deg = i_stall.map(|i| deg[i]).unwrap_or(f64::NAN);
    let cl_max = i_stall.map(|i| p.cl[i]).unwrap_or(f64::NAN);
    let cd_min = (0..deg.len())
        .filter(|&i| deg[i].abs() <= 25.0 + 1e-9)
        .map(|i| p.cd[i])
        .fold(f64::INFINITY, f64::min);
    let at = |d: f64| table.coefficients(d.to_radians(), reynolds);
    Measures {
        lift_slope_per_rad: sxy / sxx,
        cd0: at(0.0).cd,
        cd_min,
        cl_max,
        stall_deg,
        cd_90: at(90.0).cd,
        cl_45: at(45.0).cl,
        cl_135: at(135.0).cl,
        cd_45: at(45.0).cd,
        cd_180: at(180.0).cd,
    }
}

/// The Sandia table of `section` at `reynolds` (0..=180°, mirrored).
fn sandia(dir: &std::path::Path, section: &str, reynolds: f64) -> AirfoilTable {
    let path = dir.join(format!("{section}_Re{}.csv", reynolds as u64));
    let polars = csv::load_polars(&path, Some(reynolds)).unwrap();
    AirfoilTable::new(section, polars, true).unwrap()
}

/// Shipped vs Sandia SAND80-2114 at the Reynolds numbers both cover. Tolerances:
///
/// - Lift slope within 10 % (Re ≥ 7·10⁵) and 15 % (Re = 3.6·10⁵): Sandia's 0–27° values
///   are an Eppler-code synthesis, linear at 0.11/deg = 6.30/rad at every Re by
///   construction; NeuralFoil (trained on XFOIL, free transition) steepens the NACA 0012
///   curve near 0° at Re < 5·10⁵ (laminar separation near the trailing edge), a
///   transitional effect XFOIL-type codes are known to show.
/// - cd at zero lift: ratio 0.7–1.1. NeuralFoil with n_crit = 9 (long laminar runs)
///   is 5–25 % below Sandia's synthesis, which corresponds to a more turbulent tunnel;
///   the band is what the two transition assumptions span, not a tuning.
/// - Stall angle 0–7° later than Sandia's: XFOIL-type codes over-predict cl_max and the
///   stall angle, Sandia's Eppler synthesis stalls early (10–16°); measurements
///   (Abbott & von Doenhoff: NACA 0012 ≈ 16° at Re 3–6·10⁶) lie between the two.
/// - Post-stall (Sandia: measured, Re-independent): cd(90°) within 0.25 (broadside
///   values of flat-plate models span 1.8, Sandia's, to 2.0–2.05, Hoerner's 2-D plate;
///   we use 2.0); at 45° and 135° our model is the flat plate, cl = cd = cd_max/2 = 1.0,
///   and flat-plate models give 0.9–1.0 (cd_max 1.8–2.0) while Sandia measured
///   1.05–1.09: cl(45°) within 0.15, cd(45°) within 15 %, cl(135°) within 0.1; cd(180°)
///   within 0.005 (our cd_min + 0.018 against Sandia's 0.025).
fn compare_with_sandia(section: &str) {
    let dir = sandia_dir();
    let ours = shipped::table(section).unwrap().unwrap();
    println!("{section}: shipped vs Sandia SAND80-2114");
    for re in [3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7] {
        let s = measures(&sandia(&dir, section, re), re);
        let o = measures(&ours, re);
        println!(
            "  Re {re:.1e}: slope {:.3} vs {:.3}/rad, cd0 {:.4} vs {:.4}, stall {:.1}° vs {:.1}°, \
             cd90 {:.3} vs {:.3}, cl45 {:.3} vs {:.3}, cd45 {:.3} vs {:.3}, cl135 {:.3} vs {:.3}, \
             cd180 {:.4} vs {:.4}",
            o.lift_slope_per_rad,
            s.lift_slope_per_rad,
            o.cd0,
            s.cd0,
            o.stall_deg,
            s.stall_deg,
            o.cd_90,
            s.cd_90,
            o.cl_45,
            s.cl_45,
            o.cd_45,
            s.cd_45,
            o.cl_135,
            s.cl_135,
            o.cd_180,
            s.cd_180
        );
        let slope_tol = if re < 5e5 { 0.15 } else { 0.10 };
        let rel = (o.lift_slope_per_rad / s.lift_slope_per_rad - 1.0).abs();
        assert!(
            rel <= slope_tol,
            "{section} Re {re}: lift slope off by {rel:.3}"
        );
        let ratio = o.cd0 / s.cd0;
        assert!(
            (0.7..=1.1).contains(&ratio),
            "{section} Re {re}: cd0 ratio {ratio:.3}"
        );
        let d_stall = o.stall_deg - s.stall_deg;
        assert!(
            (0.0..=7.0).contains(&d_stall),
            "{section} Re {re}: stall {d_stall}°"
        );
        assert!((o.cd_90 - s.cd_90).abs() <= 0.25, "{section} Re {re}: cd90");
        assert!((o.cl_45 - s.cl_45).abs() <= 0.15, "{section} Re {re}: cl45");
        assert!(
            (o.cd_45 / s.cd_45 - 1.0).abs() <= 0.15,
            "{section} Re {re}: cd45"
        );
        assert!(
            (o.cl_135 - s.cl_135).abs() <= 0.1,
            "{section} Re {re}: cl135"
        );
        assert!(
            (o.cd_180 - s.cd_180).abs() <= 0.005,
            "{section} Re {re}: cd180"
        );
    }
}

#[test]
fn val_naca0012_vs_sandia() {
    compare_with_sandia("naca0012");
}

#[test]
fn val_naca0015_vs_sandia() {
    compare_with_sandia("naca0015");
}

/// Shipped (smooth) vs Sandia SAND80-2114 at the low Reynolds numbers of the 3 ft model's
/// inboard and retreating stations, 10⁴–4·10⁴. Both sides are predictions there: Sandia's
/// 0–27° values are syntheses with the Eppler code (their 30–180° values are measured and
/// Re-independent), ours NeuralFoil (trained on XFOIL, e⁹ with n_crit = 9). Below
/// Re ≈ 5·10⁴ the laminar boundary layer separates without (or barely) reattaching, and
/// measured NACA 00xx data scatter widely with tunnel turbulence, so the two codes are
/// not expected to agree closely; the assertions state how they differ (measured with the
/// committed files, margins beyond that noted):
///
/// - c_d,min (the least cd within ±25°): ours 15–60 % above Sandia's (NACA 0012:
///   ratio 1.17 / 1.19 / 1.26 at 1e4 / 2e4 / 4e4; NACA 0015: 1.32 / 1.42 / 1.60);
///   asserted 1.0–1.7: never below, the thicker section's laminar separation costing more.
/// - Lift slope (least squares over −4°..=4°): at 4·10⁴ within −15 %…+45 % of Sandia's
///   (NACA 0012 −9 %, NACA 0015 +38 %: the separation bubble forming between 2° and 5°
///   steepens our curve there). At 1e4 and 2e4 ours is below 0.6 × Sandia's (measured
///   0.54, 0.24 for NACA 0012; 0.15, −0.11 for NACA 0015): NeuralFoil predicts the
///   small-α plateau of laminar separation (lift lost near 0°, even slightly negative for
///   the thicker section), a known low-Re non-linearity; Sandia's synthesis keeps the
///   linear slope (and its 6–12° lift even turns negative at 2·10⁴, an artefact).
/// - Stall (first cl maximum above 0°): at 2e4 and 4e4 ours 0.5–4° later than Sandia's
///   (measured 1.0–2.5°); at 1e4 ours has no maximum below 20° (cl rises gradually, as
///   it does on a flat plate), where Sandia's synthesis peaks at 3°.
fn compare_low_re_with_sandia(section: &str) {
    let dir = sandia_dir();
    let ours = shipped::table(section).unwrap().unwrap();
    println!("{section}: shipped (smooth) vs Sandia SAND80-2114, low Re");
    for re in [1e4, 2e4, 4e4] {
        let s = measures(&sandia(&dir, section, re), re);
        let o = measures(&ours, re);
        println!(
            "  Re {re:.1e}: cd_min {:.4} vs {:.4} (ratio {:.2}), slope {:.2} vs {:.2}/rad, \
             stall {:.1}° vs {:.1}°, cl_max {:.3} vs {:.3}",
            o.cd_min,
            s.cd_min,
            o.cd_min / s.cd_min,
            o.lift_slope_per_rad,
            s.lift_slope_per_rad,
            o.stall_deg,
            s.stall_deg,
            o.cl_max,
            s.cl_max
        );
        let ratio = o.cd_min / s.cd_min;
        assert!(
            (1.0..=1.7).contains(&ratio),
            "{section} Re {re}: cd_min ratio {ratio:.3}"
        );
        let slope = o.lift_slope_per_rad / s.lift_slope_per_rad;
        if re >= 4e4 {
            assert!(
                (0.85..=1.45).contains(&slope),
                "{section} Re {re}: lift slope ratio {slope:.3}"
            );
        } else {
            assert!(
                slope < 0.6,
                "{section} Re {re}: lift slope ratio {slope:.3}"
            );
        }
        if re >= 2e4 {
            let d_stall = o.stall_deg - s.stall_deg;
            assert!(
                (0.5..=4.0).contains(&d_stall),
                "{section} Re {re}: stall {d_stall}° later"
            );
        } else {
            assert!(
                o.stall_deg > 20.0 && s.stall_deg < 6.0,
                "{section} Re {re}: stall {} (Sandia {})",
                o.stall_deg,
                s.stall_deg
            );
        }
    }
}

#[test]
fn val_naca0012_low_re_vs_sandia() {
    compare_low_re_with_sandia("naca0012");
}

#[test]
fn val_naca0015_low_re_vs_sandia() {
    compare_low_re_with_sandia("naca0015");
}

/// Rough (transition fixed at 5 % chord) against smooth (free transition), every shipped
/// section. Measured with the committed files; the bands:
///
/// - Re ≥ 10⁶: rough c_d,min 1.3–2.2 × smooth (measured 1.34–2.06: the turbulent run from
///   5 % chord against NeuralFoil's long laminar runs), the ratio falling with Re as free
///   transition moves forward on the smooth section; at 2·10⁶ and 5·10⁶, within
///   0.0080–0.0115 (measured 0.0081–0.0104). NACA standard roughness gives c_d,min ≈
///   0.0100–0.0110 at Re 3–6·10⁶ for 12–15 % sections (Abbott & von Doenhoff, App. IV, as
///   we recall it); the lower bound sits 20 % under that because a trip alone misses the
///   grit's own drag (NeuralFoil's rough NACA 0012: 0.0083 at 5·10⁶), the upper bound
///   just above it. Smooth values (0.0051–0.0059) fail the band.
/// - Re ≥ 10⁶: c_l,max and the stall angle unchanged within 0.02 and 1° (measured
///   ≤ 0.011, 0.5°). Standard roughness lowers c_l,max by ≈ 0.2–0.4 in the tests; a
///   transition trip does not represent that (it comes from the grit thickening the
///   boundary layer), so the rough polars carry the drag, not the c_l,max, of a rough
///   blade. This assertion records that limitation.
/// - Re 2·10⁴–3·10⁴: tripping suppresses the laminar separation, so rough c_l,max is
///   higher (measured +0.07…+0.49) and the lift slope nearer 2π (≥ 4.5/rad; smooth
///   −0.5…6.3), the effect of turbulators on model-rotor blades. c_d,min then changes
///   little, either way: 0.9–1.25 × smooth (measured 0.94–1.19; the trip trades the
///   separation bubble's pressure drag for turbulent friction, and on NACA 0015 the trade
///   lowers the drag).
///
/// The NACA 8-H-12 (cambered, one of NACA's laminar-flow "H" rotor sections) meets the
/// Re ≥ 10⁶ bands (measured c_d,min ratio 1.89–2.10, rough c_d,min 0.0094 and 0.0080 at
/// 2·10⁶ and 5·10⁶, c_l,max within 0.019, stall within 1°) but not two claims made for the
/// thin symmetric sections, which it is exempt from:
/// - the ratio does not fall with Re (1.89, 2.04, 2.10, 1.97 at 10⁶…10⁷): its smooth
///   c_d,min keeps falling (0.0057 → 0.0036) because the laminar run stays long, which is
///   what the section was designed for, instead of transition moving forward;
/// - at Re 2·10⁴–3·10⁴ its smooth polar has no laminar-separation plateau to collapse
///   (lift slope 4.5/rad, no stall within ±25°), so the trip neither raises c_l,max nor
///   keeps c_d,min within 0.9–1.25 × (measured 0.91, 0.84); the lift slope ≥ 4.5/rad still
///   holds (5.0, 5.5).
#[test]
fn val_rough_vs_smooth() {
    for name in shipped::names() {
        let laminar_section = *name == "naca8h12";
        let smooth = shipped::table_with(name, Surface::Smooth).unwrap().unwrap();
        let rough = shipped::table_with(name, Surface::Rough).unwrap().unwrap();
        let mut last_ratio = f64::INFINITY;
        for re in SHIPPED_RE {
            let (s, r) = (measures(&smooth, re), measures(&rough, re));
            println!(
                "{name} Re {re:.1e}: cd_min {:.4} smooth, {:.4} rough; cl_max {:.3}, {:.3}; \
                 stall {:.1}°, {:.1}°; slope {:.2}, {:.2}/rad",
                s.cd_min,
                r.cd_min,
                s.cl_max,
                r.cl_max,
                s.stall_deg,
                r.stall_deg,
                s.lift_slope_per_rad,
                r.lift_slope_per_rad
            );
            if re >= 1e6 {
                let ratio = r.cd_min / s.cd_min;
                assert!(
                    (1.3..=2.2).contains(&ratio),
                    "{name} Re {re}: cd_min ratio {ratio:.3}"
                );
                assert!(
                    laminar_section || ratio < last_ratio,
                    "{name} Re {re}: the ratio should fall with Re"
                );
                last_ratio = ratio;
                if re == 2e6 || re == 5e6 {
                    assert!(
                        (0.0080..=0.0115).contains(&r.cd_min),
                        "{name} Re {re}: rough cd_min {}",
                        r.cd_min
                    );
                    assert!(s.cd_min < 0.0080, "{name} Re {re}: smooth cd_min");
                }
                assert!(
                    (r.cl_max - s.cl_max).abs() <= 0.02,
                    "{name} Re {re}: cl_max {} vs {}",
                    r.cl_max,
                    s.cl_max
                );
                assert!((r.stall_deg - s.stall_deg).abs() <= 1.0, "{name} Re {re}");
            }
            if re == 2e4 || re == 3e4 {
                assert!(r.lift_slope_per_rad >= 4.5, "{name} Re {re}: slope");
                if laminar_section {
                    continue;
                }
                assert!(r.cl_max > s.cl_max + 0.05, "{name} Re {re}: cl_max");
                let ratio = r.cd_min / s.cd_min;
                assert!(
                    (0.9..=1.25).contains(&ratio),
                    "{name} Re {re}: cd_min ratio {ratio:.3}"
                );
            }
        }
    }
}

const SHIPPED_RE: [f64; 13] = [
    1e4, 2e4, 3e4, 4e4, 5e4, 1e5, 2e5, 3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7,
];

/// Every shipped table: (name, surface, table).
fn all_shipped() -> Vec<(&'static str, Surface, AirfoilTable)> {
    let mut out = Vec::new();
    for name in shipped::names() {
        for surface in Surface::ALL {
            out.push((
                *name,
                surface,
                shipped::table_with(name, surface).unwrap().unwrap(),
            ));
        }
    }
    out
}

#[test]
fn shipped_tables_cover_circle_and_reynolds_range() {
    for (name, surface, table) in all_shipped() {
        let name = &format!("{name} {surface}");
        assert_eq!(table.reynolds_range(), (1e4, 1e7), "{name}");
        let re: Vec<f64> = table.polars().iter().map(|p| p.reynolds).collect();
        assert_eq!(re, SHIPPED_RE, "{name}");
        for p in table.polars() {
            assert_eq!(p.alpha_rad.first(), Some(&-PI));
            assert_eq!(p.alpha_rad.last(), Some(&PI));
            assert_eq!(
                p.alpha_rad.len(),
                411,
                "{name}: 0.5° within ±25°, 1° outside"
            );
            // cd ≤ cd_max + cd_180²/(4 cd_max), the peak of the reverse-flow drag just past 90°.
            assert!(p.cd.iter().all(|&c| c > 0.0 && c <= 2.0 + 1e-3), "{name}");
            assert!(p.cl.iter().all(|&c| c.abs() < 2.5), "{name}");
        }
    }
    for name in shipped::names() {
        assert!(shipped::section(name).unwrap().unwrap().uses_reynolds());
        assert!(shipped::section_with(name, Surface::Rough)
            .unwrap()
            .unwrap()
            .uses_reynolds());
    }
}

#[test]
fn shipped_grid_values_exact_at_grid_points() {
    for (name, _, table) in all_shipped() {
        for p in table.polars() {
            // α = −180° wraps to +180°, whose values are the same (checked by the seam test).
            for i in 1..p.alpha_rad.len() {
                let c = table.coefficients(p.alpha_rad[i], p.reynolds);
                assert_eq!(
                    (c.cl, c.cd, c.cm),
                    (p.cl[i], p.cd[i], p.cm[i]),
                    "{name} Re {} α {}",
                    p.reynolds,
                    p.alpha_rad[i].to_degrees()
                );
            }
        }
    }
}

#[test]
fn shipped_continuous_across_seam() {
    for (name, _, table) in all_shipped() {
        for re in [5e3, 1e4, 2.5e4, 5e4, 8e4, 3.6e5, 1.5e6, 1e7, 3e7] {
            assert_eq!(table.coefficients(PI, re), table.coefficients(-PI, re));
            let (a, b) = (
                table.coefficients(PI - 1e-9, re),
                table.coefficients(-PI + 1e-9, re),
            );
            assert!((a.cl - b.cl).abs() < 1e-6, "{name} {re}: {a:?} {b:?}");
            assert!((a.cd - b.cd).abs() < 1e-6 && (a.cm - b.cm).abs() < 1e-6);
            // And smooth there: the step across the seam is like the steps beside it.
            let step = 1f64.to_radians();
            let (l, r) = (
                table.coefficients(PI - step, re),
                table.coefficients(-PI + step, re),
            );
            assert!(
                (l.cl + r.cl).abs() < 0.05 && (l.cl - a.cl).abs() < 0.1,
                "{name}"
            );
        }
    }
}

#[test]
fn shipped_symmetric_sections_mirror() {
    for (name, _, table) in all_shipped() {
        if name == "goe429" || name == "naca8h12" {
            continue;
        }
        for p in table.polars() {
            let n = p.alpha_rad.len();
            for i in 0..n {
                let j = n - 1 - i;
                assert_eq!(p.alpha_rad[i], -p.alpha_rad[j]);
                assert_eq!((p.cl[i], p.cd[i], p.cm[i]), (-p.cl[j], p.cd[j], -p.cm[j]));
            }
        }
        for k in 0..=720 {
            let a = PI * k as f64 / 720.0 * 0.9999 + 1.3e-4;
            for re in [1e4, 2.7e4, 5e4, 2.7e5, 1e6, 7.7e6] {
                let (c, m) = (table.coefficients(a, re), table.coefficients(-a, re));
                assert!((c.cl + m.cl).abs() < 1e-12, "{name} cl at {a}");
                assert!((c.cd - m.cd).abs() < 1e-12 && (c.cm + m.cm).abs() < 1e-12);
            }
        }
    }
    // Göttingen 429 is nearly symmetric (camber ≈ 0.2 %): small zero-α lift only.
    for surface in Surface::ALL {
        let goe = shipped::table_with("goe429", surface).unwrap().unwrap();
        for re in SHIPPED_RE {
            let c0 = goe.coefficients(0.0, re);
            assert!(c0.cl.abs() < 0.05, "{surface} Re {re}: cl(0) = {}", c0.cl);
            let (p, m) = (goe.coefficients(0.1, re), goe.coefficients(-0.1, re));
            // Below 5·10⁴ the laminar separation on the smooth section amplifies the
            // camber's drag asymmetry (measured ≤ 0.0047 at ±0.1 rad, cd ≈ 0.03–0.04).
            let cd_tol = if re < 5e4 { 0.006 } else { 0.003 };
            assert!(
                (p.cl + m.cl).abs() < 0.06 && (p.cd - m.cd).abs() < cd_tol,
                "{surface} Re {re}: cl {} {}, cd {} {}",
                p.cl,
                m.cl,
                p.cd,
                m.cd
            );
        }
    }
}

/// The NACA 8-H-12 is cambered (≈ 3.5 % at 30 % chord, a slight trailing-edge reflex):
/// it lifts at α = 0 with a small negative zero-lift angle and a small pitching moment.
/// Thin-airfoil theory on the same coordinates (AeroSandbox's camber line) gives
/// α_0 = −0.69° and c_m,c/4 = +0.016; the shipped polars (Re ≥ 10⁵) give α_0 = −1.1…−2.1°
/// (−1.1…−1.2° at Re ≥ 10⁶) and c_m(0) = +0.006…+0.010 at Re ≥ 10⁶ (−0.034…+0.010
/// below). The bounds are the signs and the order of magnitude. In reverse flow the shipped 360° model ignores camber:
/// c_l(±180°) = 0 for every section (tools/polars/README.md).
#[test]
fn shipped_cambered_section_lifts_at_zero_angle() {
    for surface in Surface::ALL {
        let t = shipped::table_with("naca8h12", surface).unwrap().unwrap();
        for re in SHIPPED_RE.into_iter().filter(|&re| re >= 1e5) {
            let c0 = t.coefficients(0.0, re);
            let cm = t.coefficients(-3f64.to_radians(), re);
            // Zero-lift angle by linear interpolation between −3° and 0°.
            let alpha0_deg = -3.0 * c0.cl / (c0.cl - cm.cl);
            println!(
                "naca8h12 {surface} Re {re:.1e}: cl(0) {:.3}, alpha0 {alpha0_deg:.2}°, cm(0) {:.4}",
                c0.cl, c0.cm
            );
            assert!(c0.cl > 0.05, "{surface} Re {re}: cl(0) = {}", c0.cl);
            assert!(
                (-2.5..-0.5).contains(&alpha0_deg),
                "{surface} Re {re}: alpha0 = {alpha0_deg}°"
            );
            if re >= 1e6 {
                assert!(c0.cm.abs() < 0.03, "{surface} Re {re}: cm(0) = {}", c0.cm);
            }
            assert_eq!(t.coefficients(PI, re).cl, 0.0);
        }
    }
}

/// Stall angles recorded by the generator in the header, by Re.
fn header_stall_deg(provenance: &str) -> Vec<(f64, f64, f64)> {
    let line = provenance
        .lines()
        .find(|l| l.contains("stall angles (deg"))
        .expect("stall line");
    let list = line.split("by Re: ").nth(1).unwrap();
    list.split("; ")
        .map(|item| {
            let (re, angles) = item.split_once(": ").unwrap();
            let (n, p) = angles.split_once('/').unwrap();
            (re.parse().unwrap(), n.parse().unwrap(), p.parse().unwrap())
        })
        .collect()
}

/// The generator (Python) and `airfoil::extend` implement the same model: extending the
/// shipped data between the stall angles (unchanged NeuralFoil values) reproduces the
/// shipped values beyond the blend, to the files' 6 decimals (anchors rounded to 1e-6).
#[test]
fn shipped_post_stall_matches_library_extension() {
    let defaults = ExtensionOptions::default();
    for (name, surface, table) in all_shipped() {
        let stalls = header_stall_deg(shipped::provenance_with(name, surface).unwrap());
        assert_eq!(stalls.len(), SHIPPED_RE.len(), "{name} {surface}");
        let mut worst = 0.0f64;
        for (p, &(re, s_neg_deg, s_pos_deg)) in table.polars().iter().zip(&stalls) {
            assert_eq!(p.reynolds, re);
            // The library extends data covering at least ±5°; where a stall lies inside
            // (the smooth NACA 8-H-12 at Re 10⁴–5·10⁴: −2.5°, 1°, 1.5°) the file's blended
            // values out to ±5° fill in. They are not used beyond the blend, where the
            // values are compared, and the detection must still find the recorded angles.
            let (lo_deg, hi_deg) = (s_neg_deg.min(-5.0), s_pos_deg.max(5.0));
            let keep: Vec<usize> = (0..p.alpha_rad.len())
                .filter(|&i| {
                    let d = p.alpha_rad[i].to_degrees();
                    d >= lo_deg - 1e-9 && d <= hi_deg + 1e-9
                })
                .collect();
            let pick = |v: &[f64]| keep.iter().map(|&i| v[i]).collect::<Vec<f64>>();
            let attached = PolarAtRe {
                reynolds: re,
                alpha_rad: pick(&p.alpha_rad),
                cl: pick(&p.cl),
                cd: pick(&p.cd),
                cm: pick(&p.cm),
            };
            // The detection rule finds the recorded angles in the shipped data too.
            let detected = Extension::new(&attached, &defaults).unwrap().stall_rad();
            assert!(
                (detected.0.to_degrees() - s_neg_deg).abs() < 1e-9
                    && (detected.1.to_degrees() - s_pos_deg).abs() < 1e-9,
                "{name} Re {re}: {detected:?}"
            );
            let ext = Extension::new(&attached, &defaults).unwrap();
            let blend_deg = defaults.blend_rad.to_degrees();
            for i in 0..p.alpha_rad.len() {
                let d = p.alpha_rad[i].to_degrees();
                if d > s_pos_deg + blend_deg + 1e-9 || d < s_neg_deg - blend_deg - 1e-9 {
                    let c = ext.coefficients(p.alpha_rad[i]);
                    for (x, y) in [(c.cl, p.cl[i]), (c.cd, p.cd[i]), (c.cm, p.cm[i])] {
                        worst = worst.max((x - y).abs());
                    }
                }
            }
        }
        assert!(
            worst < 2e-5,
            "{name} {surface}: generator and library differ by {worst}"
        );
    }
}

#[test]
fn shipped_polars_round_trip_through_c81_and_aerodyn() {
    let polars = shipped::polars("goe429").unwrap().unwrap();
    // C81: one Mach column per polar would need equal grids (they are equal here); the
    // polars at 5·10⁴ and 10⁵ (index 4 and 5).
    let columns: Vec<(f64, &PolarAtRe)> = polars[4..6]
        .iter()
        .enumerate()
        .map(|(k, p)| (0.1 * k as f64, p))
        .collect();
    let text = c81::write_c81("GOE 429 (autorotor)", &columns).unwrap();
    let back = c81::parse_c81(&text, "goe429.c81").unwrap();
    let p = back.polar(Some(0.1), polars[5].reynolds).unwrap();
    AirfoilTable::new("c81", vec![p.clone()], false).unwrap();
    for i in 0..p.alpha_rad.len() {
        assert!((p.alpha_rad[i] - polars[5].alpha_rad[i]).abs() < 1e-12);
        assert!((p.cl[i] - polars[5].cl[i]).abs() <= 5e-5);
        assert!((p.cd[i] - polars[5].cd[i]).abs() <= 5e-5);
        assert!((p.cm[i] - polars[5].cm[i]).abs() <= 5e-5);
    }
    // AeroDyn: exact.
    let text = aerodyn::write_aerodyn(
        &polars,
        &shipped::provenance("goe429").unwrap().replace("# ", ""),
    );
    let back = aerodyn::parse_aerodyn(&text, "goe429.dat")
        .unwrap()
        .polars()
        .unwrap();
    assert_eq!(back.len(), SHIPPED_RE.len());
    for (a, b) in polars.iter().zip(&back) {
        assert_eq!((&a.cl, &a.cd, &a.cm), (&b.cl, &b.cd, &b.cm));
    }
    // Our CSV: exact.
    let text = csv::write_csv(&polars, &["goe429 round trip"]);
    let back = csv::parse_polars(&text, "rt.csv", None).unwrap();
    assert_eq!(back.len(), SHIPPED_RE.len());
    for (a, b) in polars.iter().zip(&back) {
        assert_eq!((&a.cl, &a.cd, &a.cm), (&b.cl, &b.cd, &b.cm));
    }
}

#[test]
fn xfoil_polar_is_refused_until_extended() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/airfoils/naca0012_re1e6.xfoil");
    let x = xfoil::load_xfoil(&path).unwrap();
    let err = AirfoilTable::new("x", vec![x.polar.clone()], false).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("-18°..=18°") && msg.contains("extend_to_360"),
        "{msg}"
    );
    let full = x.extend(&ExtensionOptions::default()).unwrap();
    let table = AirfoilTable::new("x", vec![full], false).unwrap();
    // Against the shipped NACA 0012 at the same Re (both NeuralFoil at 1 deg steps here):
    // the same model, so close everywhere (stall found on the 1° grid here).
    let ours = shipped::table("naca0012").unwrap().unwrap();
    for d in [
        -170.0, -90.0, -30.0, -5.0, 0.0, 5.0, 12.0, 30.0, 60.0, 120.0, 175.0,
    ] {
        let a = f64::to_radians(d);
        let (c, s) = (table.coefficients(a, 1e6), ours.coefficients(a, 1e6));
        assert!(
            (c.cl - s.cl).abs() < 0.03 && (c.cd - s.cd).abs() < 0.02,
            "{d}°: {c:?} {s:?}"
        );
    }
}
